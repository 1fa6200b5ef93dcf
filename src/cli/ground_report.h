/* ground_report.h -- the report's "ground" section: what a ground vehicle's
 * track (a car, a bike, a train, a runner: --vehicle ground, the default on
 * geodetic tracks) says about the trip, every value with its error bar or
 * not at all, each claim only as far as the bars allow (checks.h,
 * fk_extreme; rider.h, "Verdicts with bars").
 *
 * Index
 *   typedef struct fk_ground_report fk_ground_report;
 *   int  fk_ground_report_compute(const struct fk_rider_cli *r, fk_ground_report *g);
 *   void fk_ground_report_json(FILE *o, const void *ctx);
 *   void fk_ground_report_summary(FILE *o, const void *ctx);
 *
 * Definitions (f the track's frames, r->frames; samples past a stall, in
 * energy mode, are not reached and take no part):
 *   moving sample: one whose frame has its own tangent, |T| > 0.5 (frenet.h
 *     sets T = 0 where the speed is zero within its bar; rider.h lets such
 *     a sample borrow a neighbour's heading, which is not a measurement).
 *   speed: the rider's v (m/s). Its bar, timed: v tangent_error / 2, a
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
 *   lateral and longitudinal g: the larger in magnitude of the rider's
 *     max and min (rider.h's extremes, with their bars): the one whose
 *     certain magnitude (|value| - error) is larger; decided when no
 *     sample's bar reaches beyond |value| + error on either side.
 *   stops: the maximal runs of consecutive samples that are not moving
 *     (the speed is zero within its bar; rider.h's borrowed_tangents). The
 *     run's first and last samples a <= b lie inside the stop, their
 *     neighbours outside it, so the stop began in (t_{a-1}, t_a] and lasted
 *     between t_b - t_a and t_{b+1} - t_{a-1} (the track's ends where a = 0
 *     or b = n - 1: then at_start / at_end, and the log saw only part of
 *     it); start and duration are the middles of those intervals with half
 *     their widths as bars. Note that the speed is zero WITHIN ITS BAR: a
 *     crawl slower than the bar is a stop here, so a stop's duration
 *     includes the last and first moments of the ramps around a dwell.
 *   positions (lat, lon, degrees): of the frames' (fitted) point, by
 *     fk_geo_enu_reverse, for a geodetic track only (else null); their
 *     accuracy is that of the fit (the track section's noise), no bar. */
#ifndef FK_CLI_GROUND_REPORT_H
#define FK_CLI_GROUND_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "frenetkit/checks.h"

struct fk_rider_cli; /* rider_arrays.h */

typedef struct fk_ground_report {
  const struct fk_rider_cli *r;
  size_t reached;           /* samples reached (< stall_sample) */
  size_t moving;            /* moving samples among them */
  int speed_has_bar;        /* 0: energy mode with friction or drag */
  fk_extreme speed_max;     /* m/s, over the moving samples */
  double speed_mean, speed_mean_error; /* m/s; NaN if none moves */
  fk_extreme grade_max, grade_min; /* percent */
  size_t resolved;          /* moving samples with kappa > curvature_error */
  fk_extreme curvature_max; /* 1/m, over the resolved samples */
  size_t stops;             /* the number of stops (runs) */
} fk_ground_report;

/* Fill g from r after fk_add_rider_arrays has computed the rider (r->frames,
 * r->speed, r->g, r->g_error, r->sum, r->opts, r->enu); g keeps r, which
 * must outlive it. Returns 0, or -1 after a message (out of memory). */
int fk_ground_report_compute(const struct fk_rider_cli *r, fk_ground_report *g);

/* The section "ground" (ctx: the fk_ground_report): JSON members
 *   speed {max: {value, error, bound, could_exceed, where}, mean: {value,
 *     error}, moving_samples, has_bar}, grade_percent {max, min: as
 *     speed's max},
 *   tightest_radius {radius, error, range, curvature, curvature_error,
 *     smallest_possible, could_be_tighter, resolved_samples, where},
 *   lateral_g, longitudinal_g {value, error, bound, decided, where},
 *   stops [{first_sample, last_sample, t_first, t_last, start: {value,
 *     error}, duration: {value, error}, at_start, at_end, arclength, lat,
 *     lon}],
 * where = sample, t, arclength, lat, lon; a value with no verified sample,
 * and its error, are null. The summary: a line each for speed, grade,
 * tightest turn, lateral and longitudinal g, and the stops (the first 10;
 * all are in the JSON). */
void fk_ground_report_json(FILE *o, const void *ctx);
void fk_ground_report_summary(FILE *o, const void *ctx);

#endif
