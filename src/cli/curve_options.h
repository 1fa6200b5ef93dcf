/* curve_options.h -- the options every curve command shares: the curve and
 * its parameters, the range and samples, where the files go. */
#ifndef CLI_CURVE_OPTIONS_H
#define CLI_CURVE_OPTIONS_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/expr/expr_curve.h"
#include "output_options.h"

typedef struct curve_options {
  const fk_curve *curve;
  const void *ctx; /* alpha's context: params, or the formula curve */
  double params[FK_CURVE_MAX_PARAMS];
  double t0, t1;
  size_t n;
  output_options out; /* -o, --name (default: the curve's), --compression */
  /* formulas: `expr --x X --y Y --z Z` or a curve file FILE.fkc */
  fk_expr_curve *expr;
  fk_curve expr_curve;
  int expr_mode, range_given;
  const char *formula[3];
} curve_options;

/* argv[1] names the curve, looked up with find (the catalog to use); the
 * options take the curve's defaults, 1000 samples, folder "output", name =
 * the curve's, lz4. With allow_formulas, argv[1] may also be a curve file
 * (ending in .fkc, curves/examples/README.md) or "expr" (formulas given by
 * --x, --y, --z and -p NAME=VALUE defining parameters; --range required).
 * Returns 0, or -1 after a message. `list_hint` is the command that lists
 * the curves, for the message. */
int curve_options_init(curve_options *o, int argc, char **argv,
                          const fk_curve *(*find)(const char *), const char *list_hint,
                          int allow_formulas);

/* If argv[*i] is one of -p NAME=VALUE, --range T0:T1, -n SAMPLES, -o DIR,
 * and the output options (output_options.h), consume it (and its value) and return 1;
 * return 0 if it is none of them, -1 after a message if its value is bad. */
int curve_option(curve_options *o, int argc, char **argv, int *i);

/* After the options: build a formula curve (expr mode) and bind the
 * parameters. Returns 0, or -1 after a message (e.g. "frenetkit analyze:
 * y:3: Unexpected operator"). */
int curve_options_finish(curve_options *o);

/* Free what init / finish made (the formula curve). */
void curve_options_free(curve_options *o);

/* The help lines for those options (without the output options'). */
extern const char curve_options_help[];

#endif
