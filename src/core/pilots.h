/* pilots.h (internal to the core) -- the step at points spread over a
 * range, for frames.c: where one step serves the whole curve, and where
 * each sample needs its own.
 *
 *   fk_status fk_pilots_find(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                            double t0, double t1, fk_pilots *p, double *bad_t);
 *   fk_status fk_pilots_refine(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                              double t0, double t1, double dt, fk_pilots *p,
 *                              double *bad_t);
 *   double    fk_pilots_step(const fk_pilots *p, double t);
 *   double    fk_pilots_step_max(const fk_pilots *p, double t);
 *   void      fk_pilots_free(fk_pilots *p);
 *
 * A pilot is fk_step_search at one point, inside [t0, t1] (a pilot never
 * evaluates alpha outside the range), from the largest stencil that fits,
 * 2 R h = t1 - t0; its step is NaN where none verified.
 */
#ifndef FRENETKIT_PILOTS_H
#define FRENETKIT_PILOTS_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/diff.h"
#include "frenetkit/status.h"

/* The first pilots: at the middles of FK_PILOTS equal parts of the range. */
#define FK_PILOTS 17

typedef struct fk_pilots {
  size_t n, cap;
  double *t, *h; /* increasing t; h NaN where no step verified */
  double h_max;
} fk_pilots;

/* The FK_PILOTS first pilots. FK_OK, FK_ENOMEM, or FK_ENONFINITE (alpha not
 * finite at a node inside the range: *bad_t). */
fk_status fk_pilots_find(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t0,
                         double t1, fk_pilots *p, double *bad_t);

/* More pilots where neighbours' steps differ by more than a factor 2 (or
 * one of them has none), halving the gap until it is two sample spacings
 * dt, up to a budget of 4096 pilots: so the steps interpolated between
 * them follow the curve's scale. Same returns. */
fk_status fk_pilots_refine(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t0,
                           double t1, double dt, fk_pilots *p, double *bad_t);

/* The step at t: the neighbouring verified pilots' steps interpolated in
 * log h, linearly in t (h_max where no pilot verified). */
double fk_pilots_step(const fk_pilots *p, double t);

/* The larger of the neighbouring verified pilots' steps (h_max if none):
 * where a search at t should start. */
double fk_pilots_step_max(const fk_pilots *p, double t);

void fk_pilots_free(fk_pilots *p);

#endif
