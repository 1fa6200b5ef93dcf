/* args.h -- strict parsing of command-line values. Each returns 0, or -1
 * after printing "frenetkit CMD: OPTION 'VALUE' <what is wrong>" to stderr. */
#ifndef CLI_ARGS_H
#define CLI_ARGS_H

#include <stddef.h>

#include "message.h" /* message_error: every refusal's one line */

/* Exit statuses of every command (zstd's convention). */
enum { CLI_EXIT_OK = 0, CLI_EXIT_FAILURE = 1, CLI_EXIT_USAGE = 2 };

/* 1 if an argument after the command is --help or -h. */
int cli_wants_help(int argc, char **argv);


/* A finite double: no trailing text, no NaN, no infinity, no overflow. */
int parse_double(const char *opt, const char *s, double *out);
/* A whole number in [lo, hi]. */
int parse_size(const char *opt, const char *s, size_t lo, size_t hi,
                  size_t *out);
/* "T0:T1" with T0 < T1, both finite. */
int parse_range(const char *opt, const char *s, double *t0, double *t1);
/* Exactly n comma-separated finite numbers "x1,...,xn" into out; the
 * message names opt, the whole value and the bad piece. */
int cli_parse_list(const char *opt, const char *s, double *out, int n);
/* The value of an option that takes one: argv[*i + 1], advancing *i; NULL
 * (and a message) when it is missing. */
const char *option_value(int argc, char **argv, int *i);

#endif
