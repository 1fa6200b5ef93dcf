/* rider_arrays.h -- rider physics (rider.h) on the command line: the
 * options, the point arrays of the curve file and the report's "rider"
 * section, shared by analyze and track. */
#ifndef FK_CLI_RIDER_ARRAYS_H
#define FK_CLI_RIDER_ARRAYS_H

#include "analysis.h"
#include "frenetkit/rider.h"

typedef struct fk_rider_cli {
  int energy;         /* --speed given: speed from energy */
  int lift;           /* --lift: a chain up to the highest point */
  fk_rider_opts opts;
  /* after fk_add_rider_arrays: */
  fk_rider_summary sum;
  const fk_frames *frames;
  const fk_vec3 *up, *left; /* the rider's frame, in the polydata */
  const double *g[3], *g_error[3]; /* vertical, lateral, longitudinal */
} fk_rider_cli;

void fk_rider_cli_init(fk_rider_cli *r);
/* --speed V0, --friction MU, --drag K, --lift, --heartline H, --gravity G:
 * 1 if argv[*i] is one (consumed), 0 if not, -1 after a message. */
int fk_rider_option(fk_rider_cli *r, int argc, char **argv, int *i);
/* After the options: -1 after a message if they do not fit together
 * (friction, drag, lift or heartline without --speed, ...). timed_input: the
 * curve's parameter is time (a track with time stamps). */
int fk_rider_options_check(const fk_rider_cli *r, int timed_input);
extern const char fk_rider_options_help[];

/* Physics wanted: --speed given, or the parameter is time. */
int fk_rider_wanted(const fk_rider_cli *r, int timed_input);

/* Compute the rider's speed, time, frame and g-forces on a's frames (after
 * fk_analysis_add_rmf), add the arrays rider_speed, rider_time, g_vertical,
 * g_lateral, g_longitudinal, g_vertical_error, g_lateral_error,
 * g_longitudinal_error, rider_up, rider_left, weightless, weightless_possible
 * to a->poly, and the report section "rider" (rider_report.h). up: the track's own up vectors or NULL.
 * r must outlive the report. Returns 0, or -1 after a message. */
int fk_add_rider_arrays(fk_analysis *a, fk_rider_cli *r, int timed, const fk_vec3 *up);

#endif
