/* frenetkit/checks.h -- what the chapter claims about a curve's frames,
 * measured.
 *
 *   fk_closure fk_frames_closure(const fk_frames *f);
 *   int fk_lift_closed(fk_quat q_first, fk_quat q_last);
 *   double fk_lift_max_step(const fk_quat *q, size_t n);
 *   fk_status fk_limit_table(fk_alpha_fn alpha, const void *ctx, int order,
 *                            fk_vec3 N_inf, fk_vec3 B_inf, const double *t,
 *                            size_t n, fk_limit_row *rows);
 *   fk_status fk_limit_loop_lift(fk_alpha_fn alpha, const void *ctx, int order,
 *                                fk_mat3 F_inf, size_t n, int *closed,
 *                                double *max_gap);
 */
#ifndef FRENETKIT_CHECKS_H
#define FRENETKIT_CHECKS_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

/* A rotation curve counts as closed when its frame gap is below this:
 * five orders above the ~1e-12 accuracy of the frames at the default
 * order, and far below any gap a plot would show. */
#define FK_CLOSED_FRAME_GAP 1e-7

typedef struct fk_closure {
  int frame_defined;  /* both end frames exist (neither end degenerate) */
  double frame_gap;   /* |F(t1) - F(t0)|, Frobenius norm; 0 if undefined */
  fk_vec3 point_gap;  /* alpha(t1) - alpha(t0) */
  int rotation_closed; /* frame_gap <= FK_CLOSED_FRAME_GAP */
  double max_step;    /* largest rotation angle between consecutive regular
                         frames (radians) */
  int lift_defined;   /* max_step < pi/2: consecutive samples are close
                         enough for the sign-continuous lift to follow the
                         frame (a jump, as across an inflection between
                         samples, or too few samples, makes it meaningless) */
  int lift_closed;    /* for closed rotation curves with a defined lift:
                         q(t1) = +q(t0), i.e. the loop is null-homotopic in
                         SO(3) (section 23.5); 0 otherwise */
} fk_closure;

/* The largest rotation angle between consecutive nonzero quaternions of
 * q[0..n-1] (zeros, the degenerate samples, are skipped): 2 atan2(|Im r|,
 * |Re r|) with r = conj(q_i) q_j, accurate to a few eps. 0 if fewer than
 * two are nonzero. */
double fk_lift_max_step(const fk_quat *q, size_t n);

/* Closure of the sampled curve (f->n >= 2): for a periodic curve sampled
 * over whole periods the frame gap is ~0 while the point gap is the
 * translation (the helix: (0, 0, 2 pi c), section 23.7). */
fk_closure fk_frames_closure(const fk_frames *f);

/* 1 if the sign-continuous lift returns to its start (q_last . q_first > 0),
 * 0 if it ends at the antipode. The two quaternions must be lifts of the
 * same rotation (a closed rotation curve); then the dot product is +-1. */
int fk_lift_closed(fk_quat q_first, fk_quat q_last);

/* One row of the limits table (23.45): the frame at t by the same
 * numerical differentiation as everywhere (step fk_diff_auto_step at t). */
typedef struct fk_limit_row {
  double t;
  double dN, dB;          /* |N(t) - N_inf|, |B(t) - B_inf| */
  double dN_error, dB_error; /* bounds from the jet's error bars */
  double rate_N, rate_B;  /* -log(dN_i / dN_{i-1}) / log(|t_i| / |t_{i-1}|):
                             the observed order of convergence (NaN for the
                             first row of each sign) */
  int degenerate;
} fk_limit_row;

/* rows[i] for t[i], i < n (t[i] != 0: the limits are as t -> +-infinity).
 * Rows with the same sign of t as the previous one get a rate (infinite if
 * a distance is exactly 0). Returns FK_EINVAL for a bad order, FK_ENONFINITE
 * if alpha is not finite near some t. */
fk_status fk_limit_table(fk_alpha_fn alpha, const void *ctx, int order,
                         fk_vec3 N_inf, fk_vec3 B_inf, const double *t,
                         size_t n, fk_limit_row *rows);

/* The rotation curve t -> F(t), t in R, closed by adjoining F_inf at t = +-inf
 * (section 23.7): sampled at t = tan(s), s in (-pi/2, pi/2) on n interior
 * points, each end joined to F_inf. *closed = 1 if its sign-continuous lift
 * closes (null-homotopic loop), 0 if it ends at -q. *max_gap is the largest
 * angle (radians) between consecutive rotations, including the joins to
 * F_inf: the lift is only meaningful when it is well below pi/2. Returns
 * FK_OK, FK_EINVAL (bad order, n < 2), FK_ENONFINITE (alpha not finite on
 * some stencil), FK_EDEGENERATE (a sample with no frame). */
fk_status fk_limit_loop_lift(fk_alpha_fn alpha, const void *ctx, int order,
                             fk_mat3 F_inf, size_t n, int *closed,
                             double *max_gap);

#endif
