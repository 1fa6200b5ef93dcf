/* ground_report.h -- the report's "ground" section: what a ground vehicle's
 * track (a car, a bike, a train, a runner: --vehicle ground, the default on
 * geodetic tracks) says about the trip, every value with its error bar or
 * not at all, each claim only as far as the bars allow (verdicts.h,
 * fk_extreme; rider.h, "Verdicts with bars").
 *
 * Index
 *   typedef struct ground_report ground_report;
 *   int  ground_report_compute(const struct rider_cli *r, ground_report *g);
 *   void ground_report_json(FILE *o, const void *ctx);
 *   void ground_report_summary(FILE *o, const void *ctx);
 *
 * Definitions: speed, grade, tightest radius and stops are frenetkit/
 * ground.h's (fk_ground_compute); further:
 *   lateral and longitudinal g: the larger in magnitude of the rider's
 *     max and min (rider.h's extremes, with their bars): the one whose
 *     certain magnitude (|value| - error) is larger; decided when no
 *     sample's bar reaches beyond |value| + error on either side.
 *   stops: the maximal runs (ground.h) of consecutive samples that are not moving. The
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
#ifndef CLI_GROUND_REPORT_H
#define CLI_GROUND_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "frenetkit/verdicts.h"
#include "frenetkit/ground.h"

struct rider_cli; /* rider_arrays.h */

typedef struct ground_report {
  const struct rider_cli *r;
  fk_ground g; /* ground.h */
} ground_report;

/* Fill g from r after add_rider_arrays has computed the rider (r->frames,
 * r->speed, r->g, r->g_error, r->sum, r->opts, r->enu); g keeps r, which
 * must outlive it. Returns 0, or -1 after a message (out of memory). */
int ground_report_compute(const struct rider_cli *r, ground_report *g);

/* The section "ground" (ctx: the ground_report): JSON members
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
void ground_report_json(FILE *o, const void *ctx);
void ground_report_summary(FILE *o, const void *ctx);

#endif
