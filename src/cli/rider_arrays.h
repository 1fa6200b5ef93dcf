/* rider_arrays.h -- rider physics (rider.h) on the command line: the
 * options, the point arrays of the curve file and the report's "rider"
 * section (and, for a ground vehicle, "ground"), shared by analyze and
 * track. */
#ifndef CLI_RIDER_ARRAYS_H
#define CLI_RIDER_ARRAYS_H

#include "analysis.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/rider.h"
#include "ground_report.h"

/* --vehicle: which way is the rider's up (rider.h, "The rider's frame").
 *   coaster   the file's up vectors where it has them (NoLimits 2), else
 *             banked for zero lateral force;
 *   ground    the horizontal road's up: (0, 0, 1) made perpendicular to T
 *             (cars, bikes, trains, runners: a flat turn is felt as lateral
 *             g = v^2 kappa / g); refused where T is vertical (rider.h: an
 *             up parallel to T), with a message naming the sample. rider.h
 *             takes a given up as exact; this one turns with T's error dT,
 *             which moves g_vertical by up to |f_perp| dT |T_z| / |T_h| and
 *             g_lateral by that over |T_h| to first order (0 on a level
 *             road, 6 % of |f_perp| dT on a 6 % grade): a term their bars
 *             do not include;
 *   aircraft  coordinated flight (section 23.6): banked for zero lateral
 *             force, the file's up vectors ignored;
 *   auto      ground on a geodetic track (enu given), else coaster. */
typedef enum vehicle_kind {
  VEHICLE_AUTO = 0,
  VEHICLE_COASTER,
  VEHICLE_GROUND,
  VEHICLE_AIRCRAFT
} vehicle_kind;

/* "auto", "coaster", "ground", "aircraft"; "?" for anything else. */
const char *vehicle_name(vehicle_kind v);

typedef struct rider_cli {
  int energy;         /* --speed given: speed from energy */
  int lift;           /* --lift: a chain up to the highest point */
  vehicle_kind vehicle; /* --vehicle, VEHICLE_AUTO by default */
  fk_rider_opts opts;
  /* set by the command before add_rider_arrays: the east-north-up frame
     of a geodetic track (NULL otherwise); picks ground under auto and gives
     the ground report its latitudes and longitudes. Not owned. */
  const fk_geo_enu *enu;
  /* after add_rider_arrays: */
  vehicle_kind vehicle_used; /* never auto */
  size_t front_disagreements, front_first; /* opts.front against the fit's T
                                              (fk_rider_front_disagreements) */
  fk_rider_summary sum;
  const fk_frames *frames;
  const fk_vec3 *up, *left; /* the rider's frame, in the polydata */
  const double *speed;      /* the rider's speed (m/s), in the polydata */
  const double *g[3], *g_error[3]; /* vertical, lateral, longitudinal */
  ground_report ground;  /* vehicle_used == VEHICLE_GROUND */
} rider_cli;

void rider_cli_init(rider_cli *r);
/* --speed V0, --friction MU, --drag K, --lift, --heartline H, --gravity G,
 * --vehicle V: 1 if argv[*i] is one (consumed), 0 if not, -1 after a
 * message (one line naming the option and the bad value). */
int rider_option(rider_cli *r, int argc, char **argv, int *i);
/* After the options: -1 after a message if they do not fit together
 * (friction, drag, lift without --speed; heartline, gravity or a vehicle
 * without --speed or time stamps, ...). timed_input: the
 * curve's parameter is time (a track with time stamps). */
int rider_options_check(const rider_cli *r, int timed_input);
extern const char rider_options_help[];

/* Physics wanted: --speed given, or the parameter is time. */
int rider_wanted(const rider_cli *r, int timed_input);

/* Compute the rider's speed, time, frame and g-forces on a's frames (after
 * analysis_add_rmf), add the arrays rider_speed, rider_time, g_vertical,
 * g_lateral, g_longitudinal, g_vertical_error, g_lateral_error,
 * g_longitudinal_error, rider_up, rider_left, weightless, weightless_possible
 * to a->poly, and the report section "rider" (rider_report.h), and for a
 * ground vehicle "ground" (ground_report.h). up: the track's own up vectors
 * or NULL; used by the coaster only. r->opts.front (with front_error), if
 * the command set it: the track's own tangents, for every vehicle (rider.h,
 * "Given tangents"). r->enu as above. r must outlive the
 * report. Returns 0, or -1 after a message (for a ground vehicle on a
 * vertical tangent, one naming the sample). */
int add_rider_arrays(analysis *a, rider_cli *r, int timed, const fk_vec3 *up);

#endif
