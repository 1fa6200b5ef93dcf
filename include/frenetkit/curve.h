/* frenetkit/curve.h -- a space curve alpha: R -> R^3, as data.
 *
 *   typedef fk_vec3 (*fk_alpha_fn)(double t, const void *ctx);
 *   typedef struct fk_curve fk_curve;                 a self-describing definition
 *   const fk_curve *fk_catalog_find(const char *name);
 *   int fk_catalog_count(void);  const fk_curve *fk_catalog_at(int i);
 *   const fk_curve *fk_curve_find(const fk_curve *const *list, int n,
 *                                 const char *name);
 *   int fk_curve_param_index(const fk_curve *c, const char *name);
 *   void fk_curve_default_params(const fk_curve *c, double *p);
 *   double fk_curve_sample_t(double t0, double t1, long n, long i);
 *
 * A curve gives alpha(t) and nothing else: no hand-written derivatives. The
 * toolkit differentiates numerically (diff.h). Each catalog curve lives in
 * its own file under curves/space/ (the rotation curves: curves/rotation/);
 * what they share is src/core/curve.c.
 */
#ifndef FRENETKIT_CURVE_H
#define FRENETKIT_CURVE_H

#include "frenetkit/types.h"

/* alpha(t). ctx is the curve's context: for catalog curves, a
 * `const double *` holding its parameters in declaration order. */
typedef fk_vec3 (*fk_alpha_fn)(double t, const void *ctx);

#define FK_CURVE_MAX_PARAMS 8

typedef struct fk_param {
  const char *name;
  double value; /* default */
  const char *doc;
} fk_param;

/* What repeats after one period P (period == 0: nothing). */
typedef enum fk_periodicity {
  FK_APERIODIC = 0,
  FK_CURVE_PERIODIC, /* alpha(t + P) = alpha(t): the curve and its frame close */
  FK_FRAME_PERIODIC  /* alpha(t + P) = alpha(t) + const: only the frame closes
                        (the helix, section 23.7) */
} fk_periodicity;

typedef struct fk_curve {
  const char *name;
  const char *summary; /* one line, with the formula */
  int nparams;
  fk_param params[FK_CURVE_MAX_PARAMS];
  double t0, t1; /* default range */
  fk_periodicity periodicity;
  double period;
  /* The frame's limit [T N B] as t -> +-infinity, where the chapter states
   * one ((23.45) for the twisted cubic); has_limit_frame = 0 otherwise. */
  int has_limit_frame;
  fk_mat3 limit_frame;
  fk_alpha_fn alpha;
} fk_curve;

/* The catalog: NULL / -1 if no curve or parameter has that name. */
const fk_curve *fk_catalog_find(const char *name);
int fk_catalog_count(void);
const fk_curve *fk_catalog_at(int i);
/* The curve named name among list[0..n), or NULL (also for a NULL list or
 * name): the lookup of both catalogs (fk_catalog_find,
 * fk_rotcurve_catalog_find in rotation_curve.h). */
const fk_curve *fk_curve_find(const fk_curve *const *list, int n, const char *name);
int fk_curve_param_index(const fk_curve *c, const char *name);
/* p[0..nparams-1] = the defaults. */
void fk_curve_default_params(const fk_curve *c, double *p);

/* Sample i of n >= 2 on [t0, t1]: t0 + i (t1 - t0) / (n - 1), computed from
 * the nearer end so that i = 0 and i = n - 1 give t0 and t1 exactly (closure
 * checks compare the ends); i may lie outside 0..n-1 (a grid extended past
 * the ends). Rounding: half an ulp of the result plus one of the step. */
double fk_curve_sample_t(double t0, double t1, long n, long i);

#endif
