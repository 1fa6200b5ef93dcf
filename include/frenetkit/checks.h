/* frenetkit/checks.h -- what the chapter claims about a curve's frames,
 * measured: closure, the lift's class, the limits (23.45). (Verdicts on
 * values with error bars: verdicts.h.)
 *
 *   fk_closure fk_frames_closure(const fk_frames *f);
 *   int fk_lift_closed(fk_quat q_first, fk_quat q_last);
 *   double fk_lift_max_step(const fk_quat *q, size_t n);
 *   double fk_lift_max_turn(const fk_frames *f);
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

/* The largest turn of the frame between consecutive samples, estimated
 * from its angular velocity (fk_lift_max_turn), for which the
 * sign-continuous lift is trusted: pi/2 rad.
 * Exact condition: the lift takes q_{i+1} or -q_{i+1}, whichever has
 * q_i . q_{i+1} >= 0. Along the curve the unit quaternion moves on S3 at
 * half the frame's angular speed, so if the frame turns through a total
 * angle Phi = integral |omega| ds between the samples (Phi >= the angle of
 * R_i^T R_{i+1}), the continued quaternion is within Phi/2 of q_i on S3 and
 * q_i . q~_{i+1} >= cos(Phi/2): the sign test picks q~_{i+1} whenever
 * Phi < pi. Margin: Phi is estimated as the larger endpoint rate times the
 * arclength between the samples (plus the rates' bars); halving the exact
 * pi tolerates a rate up to twice the larger endpoint rate in between, and
 * keeps |q_i . q_{i+1}| >= cos(pi/4) = 0.71, so the sign is not decided by
 * the quaternions' own errors (~ frame_error, far smaller). */
#define FK_LIFT_TURN_MAX (0.5 * FK_PI)

typedef struct fk_closure {
  int frame_defined;  /* both end frames exist (neither end degenerate) */
  double frame_gap;   /* |F(t1) - F(t0)|, Frobenius norm; 0 if undefined */
  fk_vec3 point_gap;  /* alpha(t1) - alpha(t0) */
  int rotation_closed; /* frame_gap <= FK_CLOSED_FRAME_GAP */
  double max_step;    /* largest rotation angle between consecutive regular
                         frames (radians) */
  double max_turn;    /* fk_lift_max_turn: how far the frame turns between
                         consecutive regular samples, from its angular
                         velocity (+inf where a bar is not finite) */
  int lift_defined;   /* max_step < pi/2 and max_turn < FK_LIFT_TURN_MAX:
                         consecutive samples are close enough for the
                         sign-continuous lift to follow the frame. A jump,
                         as across an inflection between samples, shows in
                         max_step; too few samples, e.g. two samples one
                         full turn apart whose frames are equal, only in
                         max_turn */
  int lift_closed;    /* for closed rotation curves with a defined lift:
                         q(t1) = +q(t0), i.e. the loop is null-homotopic in
                         SO(3) (section 23.5); 0 otherwise */
} fk_closure;

/* The largest rotation angle between consecutive nonzero quaternions of
 * q[0..n-1] (zeros, the degenerate samples, are skipped): 2 atan2(|Im r|,
 * |Re r|) with r = conj(q_i) q_j, accurate to a few eps. 0 if fewer than
 * two are nonzero. */
double fk_lift_max_step(const fk_quat *q, size_t n);

/* Between consecutive regular samples i < j (degenerate ones skipped) the
 * frame turns through about max(w_i, w_j) (s_j - s_i), with s the
 * arclength and w = |darboux| + hypot(torsion_error, curvature_error) the
 * angular speed per unit length with its bar (|tau T + kappa B| =
 * sqrt(tau^2 + kappa^2), so its error is at most hypot of theirs). Returns
 * the largest such turn, radians; +inf if a bar or value is not finite (an
 * unverified sample: the turn is unknown); 0 with fewer than two regular
 * samples. An estimate, not a bound: FK_LIFT_TURN_MAX leaves the margin.
 * Needs f->darboux, arclength, curvature_error, torsion_error, degenerate. */
double fk_lift_max_turn(const fk_frames *f);

/* Closure of the sampled curve (f->n >= 2): for a periodic curve sampled
 * over whole periods the frame gap is ~0 while the point gap is the
 * translation (the helix: (0, 0, 2 pi c), section 23.7). */
fk_closure fk_frames_closure(const fk_frames *f);

/* 1 if the sign-continuous lift returns to its start (q_last . q_first > 0),
 * 0 if it ends at the antipode. The two quaternions must be lifts of the
 * same rotation (a closed rotation curve); then the dot product is +-1. */
int fk_lift_closed(fk_quat q_first, fk_quat q_last);

/* One row of the limits table (23.45): the frame at t by the same
 * numerical differentiation as everywhere (fk_step_jet at t, of size |t|). */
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
 * F_inf. *closed = -1 (undecided) where the samples cannot follow the
 * frame: a step of pi/2 or more, or a turn estimated from the angular
 * velocity, |omega| v dt/ds per unit s, as in fk_lift_max_turn (the joins
 * to F_inf with the interior end's rate), of FK_LIFT_TURN_MAX or more.
 * Returns
 * FK_OK, FK_EINVAL (bad order, n < 2), FK_ENONFINITE (alpha not finite on
 * some stencil), FK_EDEGENERATE (a sample with no frame). */
fk_status fk_limit_loop_lift(fk_alpha_fn alpha, const void *ctx, int order,
                             fk_mat3 F_inf, size_t n, int *closed,
                             double *max_gap);

#endif
