/* frenetkit/ground.h -- what a ground vehicle's track (a car, a bike, a
 * train, a runner) says about the trip: speed, grade, the tightest turn and
 * the stops, every value with its error bar, each claim only as far as the
 * bars allow (verdicts.h, fk_extreme; rider.h, "Verdicts with bars").
 *
 * Index
 *   typedef struct fk_ground fk_ground;
 *   fk_status fk_ground_compute(const fk_frames *f, const double *speed,
 *                               const fk_rider_opts *o, size_t stall_sample,
 *                               fk_ground *out);
 *   int fk_ground_has_tangent(const fk_frames *f, size_t i);
 *
 * Definitions (f the track's frames; samples at and past stall_sample, in
 * energy mode, are not reached and take no part):
 *   moving sample: one whose frame has its own tangent, |T| > 0.5 (frenet.h
 *     sets T = 0 where the speed is zero within its bar; rider.h lets such
 *     a sample borrow a neighbour's heading, which is not a measurement).
 *   speed: the rider's v (m/s, rider.h's speed array). Its bar, timed: v tangent_error / 2, a
 *     bound on frenet.h's dv = (|alpha'| / v) . e1 <= |e1| since
 *     tangent_error = 2 |e1| / v; energy mode without friction or drag: the
 *     rounding of rider.h, 4 eps (v0^2 + 2 g |z - z_release|) / v; with
 *     friction or drag the O(h^2) integration error has no bar, so the
 *     speeds are not reported (null). max: fk_extreme_max over the moving
 *     samples; mean: the arithmetic mean of v over the moving samples (the
 *     time average while moving when the samples are equally spaced in
 *     time), its bar the mean of their bars.
 *   grade (percent): 100 T_z / sqrt(T_x^2 + T_y^2) = 100 tan(elevation)
 *     relative to the horizontal of the frames' z, which is the vertical
 *     of gravity in rider.h (for a geodetic track the ENU origin's: the
 *     local vertical turns from it by 1.6e-4 rad per km, not in the bar).
 *     Its bar is exact, not first order: a unit T within tangent_error d
 *     of the true one is within theta = 2 asin(d / 2) of it in angle, so
 *     the true elevation is within theta of e and the true grade within
 *     [tan(e - theta), tan(e + theta)]; +inf (unverified) when |e| + theta
 *     >= 90 degrees (the track may be vertical) or d is not finite. max
 *     (the steepest climb) and min (the steepest descent, negative) are
 *     fk_extreme over the moving samples.
 *   tightest radius: 1/kappa at the sample with the largest kappa -
 *     curvature_error (fk_extreme_max) among the moving samples whose
 *     curvature is resolved, kappa > curvature_error (the others say
 *     nothing of their radius). Its bar dk / (kappa (kappa - dk)) covers
 *     [1/(kappa + dk), 1/(kappa - dk)], also given; smallest_possible =
 *     1 / bound, the tightest radius any resolved sample's bar allows.
 */
#ifndef FRENETKIT_GROUND_H
#define FRENETKIT_GROUND_H

#include <stddef.h>

#include "frenetkit/verdicts.h"
#include "frenetkit/frames.h"
#include "frenetkit/rider.h"
#include "frenetkit/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fk_ground {
  size_t reached;           /* samples reached (< stall_sample) */
  size_t moving;            /* moving samples among them */
  int speed_has_bar;        /* 0: energy mode with friction or drag */
  fk_extreme speed_max;     /* m/s, over the moving samples */
  double speed_mean, speed_mean_error; /* m/s; NaN if none moves */
  fk_extreme grade_max, grade_min; /* percent */
  size_t resolved;          /* moving samples with kappa > curvature_error */
  fk_extreme curvature_max; /* 1/m, over the resolved samples */
  size_t stops;             /* the number of stops (runs) */
} fk_ground;

/* Fill out from the frames f (n samples), the rider's speed v[0..n) and the
 * rider's options o (rider.h: timed, friction, drag, v0, gravity,
 * lift_end), with the samples [stall_sample, n) not reached (n if the
 * train does not stall). FK_OK, FK_EINVAL (a NULL argument, n = 0), FK_ENOMEM. */
fk_status fk_ground_compute(const fk_frames *f, const double *speed, const fk_rider_opts *o,
                            size_t stall_sample, fk_ground *out);

/* 1 where sample i is moving: its frame has its own tangent, |T| > 0.5. */
int fk_ground_has_tangent(const fk_frames *f, size_t i);

#ifdef __cplusplus
}
#endif

#endif
