/* aircraft_path.h -- the flight of section 23.6 as a smooth curve of time:
 * take-off from runway 27L at London Heathrow (heading 270, psi = 180 deg
 * with x east, y north, z up), a pull-up to a 20 degree climb (theta = -20),
 * at 2000 ft a roll-in to a climbing left turn banked at phi = -30 deg, a
 * roll-out on the geodesic course to Paris, a level-off, and the geodesic
 * to Paris at constant height.
 *
 * Coordinates: F0 of the chapter, the east-north-up frame (geo.h) at the
 * centre of runway 09R/27L at height 0 on the WGS84 ellipsoid (the ground
 * is taken as the ellipsoid: the airport's 25 m elevation and the geoid are
 * left out). Time t in seconds, t = 0 at the start of the take-off roll;
 * constant speed v (m/s) throughout ("as the aircraft passes by on its
 * take-off run"): on the cruise the speed is v on the ellipsoid, v (1 +
 * h / rho) at the height h.
 *
 * Segments (times in aircraft_path.seg), each a closed form or a quadrature
 * of the velocity v (cos gamma cos psi, cos gamma sin psi, sin gamma) with
 * the flight-path angle gamma = -theta and the heading psi:
 *   runway     psi = 180, gamma = 0: a straight line along -x, from x = 1500 m
 *   pull-up    gamma = 20 S(x) deg, S the C^4 smoothstep 126x^5 - 420x^6 +
 *              540x^7 - 315x^8 + 70x^9 (S', ..., S'''' vanish at 0 and 1)
 *   climb      gamma = 20 deg, psi = 180, up to z = 2000 ft = 609.6 m
 *   roll-in    psi' = omega S(x): the bank for zero lateral force rises with
 *              the turn rate, tan phi = v psi' / g
 *   turn       psi' = omega, a helix of horizontal radius r = v^2 cos(gamma) /
 *              (g tan 30 deg), so that zero lateral force is phi = -30 deg
 *              (omega = g tan 30 / v)
 *   roll-out   psi' = omega (1 - S(x)), ending on the course to Paris (the
 *              geodesic azimuth at the roll-out point, found by fixed-point
 *              iteration, since that point depends on the course)
 *   level-off  gamma = 20 (1 - S(x)) deg
 *   join       the straight level line blended into the geodesic by S: C^4
 *   cruise     the geodesic to Paris at the level-off height (GeographicLib):
 *              pitch 0 relative to the LOCAL east-north-up frame
 * The curve is C^4 in t at every junction (velocity C^3), analytic inside
 * each segment, and continues past both ends (the runway line before t = 0,
 * the geodesic beyond Paris).
 */
#ifndef FK_CLI_AIRCRAFT_PATH_H
#define FK_CLI_AIRCRAFT_PATH_H

#include <stddef.h>

#include "frenetkit/geo/geo.h"
#include "frenetkit/types.h"

/* Runway 09R/27L, its two ends (FAA-style airport data for EGLL, as quoted
 * in the NYCAviation LHR spotting guide: 27L 51.464953 N 0.434078 W, 09R
 * 51.464939 N 0.486772 W); F0's origin is their midpoint. */
#define FK_LHR_27L_LAT 51.464953
#define FK_LHR_27L_LON (-0.434078)
#define FK_LHR_09R_LAT 51.464939
#define FK_LHR_09R_LON (-0.486772)
/* Paris: the coordinates commonly given for the city (Wikipedia's "Paris":
 * 48 deg 51' 24" N, 2 deg 21' 08" E, beside the Hotel de Ville). */
#define FK_PARIS_LAT 48.8566
#define FK_PARIS_LON 2.3522

#define FK_AIRCRAFT_SEGMENTS 9
/* The segments, in order (aircraft_path.seg[k]). */
enum {
  FK_AIRCRAFT_RUNWAY, FK_AIRCRAFT_PULL_UP, FK_AIRCRAFT_CLIMB, FK_AIRCRAFT_ROLL_IN,
  FK_AIRCRAFT_TURN, FK_AIRCRAFT_ROLL_OUT, FK_AIRCRAFT_LEVEL_OFF, FK_AIRCRAFT_JOIN,
  FK_AIRCRAFT_CRUISE
};

/* Speeds accepted (m/s). Above 150 the 15 s pull-up alone would climb past
 * 2000 ft; below 30 the roll-in and roll-out alone (5 s each at the turn
 * rate g tan 30 / v) would turn further than the course change. */
#define FK_AIRCRAFT_SPEED_MIN 30.0
#define FK_AIRCRAFT_SPEED_MAX 150.0

typedef struct fk_aircraft_segment {
  const char *name;
  double t0, t1;           /* s */
  double psi, theta, phi;  /* the constant angles (23.40), degrees; NaN where
                              the angle varies along the segment */
} fk_aircraft_segment;

typedef struct fk_aircraft_path {
  double v, g;                 /* m/s, m/s^2 */
  double gamma_c;              /* the climb angle, rad (20 deg) */
  double omega, radius;        /* turn rate (rad/s), horizontal radius (m) */
  double psi_course;           /* the heading after roll-out, rad, in F0 */
  double cruise_height;        /* m above the ellipsoid */
  double cruise_azimuth;       /* degrees clockwise from north, at its start */
  double cruise_length;        /* m on the ellipsoid, to Paris */
  double t_end;                /* s: above Paris */
  fk_geo_enu *runway;          /* F0 */
  fk_geo_path *cruise;         /* in F0 coordinates */
  fk_aircraft_segment seg[FK_AIRCRAFT_SEGMENTS];
  fk_vec3 start[FK_AIRCRAFT_SEGMENTS]; /* position at each segment's t0 */
  int iterations;              /* of the course fixed point */
  double gl_x[32], gl_w[32];   /* Gauss-Legendre nodes and weights on [-1, 1] */
} fk_aircraft_path;

/* Build the flight for speed v (FK_AIRCRAFT_SPEED_MIN..MAX) and gravity g.
 * Returns 0, or -1 with a message in err. */
int fk_aircraft_path_init(fk_aircraft_path *a, double v, double g, char *err, size_t errlen);
void fk_aircraft_path_free(fk_aircraft_path *a);

/* alpha(t) in F0 (ctx: const fk_aircraft_path *); thread-safe. */
fk_vec3 fk_aircraft_alpha(double t, const void *ctx);

/* The segment holding t (the last one whose t0 <= t; 0 before the start). */
int fk_aircraft_segment_at(const fk_aircraft_path *a, double t);

/* The heading psi (rad) the construction prescribes at t, in F0. */
double fk_aircraft_psi(const fk_aircraft_path *a, double t);

#endif
