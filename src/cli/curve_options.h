/* curve_options.h -- the options every curve command shares: the curve and
 * its parameters, the range and samples, where the files go. */
#ifndef FK_CLI_CURVE_OPTIONS_H
#define FK_CLI_CURVE_OPTIONS_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/vtk_writer.h"

typedef struct fk_curve_options {
  const fk_curve *curve;
  double params[FK_CURVE_MAX_PARAMS];
  double t0, t1;
  size_t n;
  const char *dir, *name;
  fk_vtk_compression compression;
} fk_curve_options;

/* argv[1] names the curve, looked up with find (the catalog to use); the
 * options take the curve's defaults, 1000 samples, folder "output", name =
 * the curve's, lz4. Returns 0, or -1 after a message. `list_hint` is the
 * command that lists the curves, for the message. */
int fk_curve_options_init(fk_curve_options *o, int argc, char **argv,
                          const fk_curve *(*find)(const char *), const char *list_hint);

/* If argv[*i] is one of -p NAME=VALUE, --range T0:T1, -n SAMPLES, -o DIR,
 * --name BASE, --compression C, consume it (and its value) and return 1;
 * return 0 if it is none of them, -1 after a message if its value is bad. */
int fk_curve_option(fk_curve_options *o, int argc, char **argv, int *i);

/* The help lines for those options. */
extern const char fk_curve_options_help[];

#endif
