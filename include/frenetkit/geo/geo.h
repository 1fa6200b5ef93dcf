/* frenetkit/geo/geo.h -- paths on the WGS84 ellipsoid (geodesics, rhumb lines)
 * as curves alpha(s), and the frames they are seen in (earth-centred, local
 * east-north-up). Adapter over GeographicLib (C++, Karney; Debian:
 * libgeographiclib-dev): frenetkit::frenetkit_geo.
 *
 * Index
 *   fk_status fk_geo_ecef_forward(double lat, double lon, double h, fk_vec3 *xyz);
 *   fk_status fk_geo_ecef_reverse(fk_vec3 xyz, double *lat, double *lon, double *h);
 *   fk_status fk_geo_ecef_axes(double lat, double lon, fk_mat3 *axes);
 *   fk_status fk_geo_up(double lat, double lon, fk_vec3 *up);
 *   fk_status fk_geo_enu_create(double lat0, double lon0, double h0, fk_geo_enu **out);
 *   void      fk_geo_enu_free(fk_geo_enu *e);
 *   fk_status fk_geo_enu_forward(const fk_geo_enu *e, double lat, double lon,
 *                                double h, fk_vec3 *enu, fk_mat3 *axes);
 *   fk_status fk_geo_enu_reverse(const fk_geo_enu *e, fk_vec3 enu, double *lat,
 *                                double *lon, double *h, fk_mat3 *axes);
 *   fk_vec3   fk_geo_enu_from_ecef(const fk_geo_enu *e, fk_vec3 xyz);
 *   fk_vec3   fk_geo_enu_to_ecef(const fk_geo_enu *e, fk_vec3 enu);
 *   fk_status fk_geo_inverse(fk_geo_kind kind, double lat1, double lon1,
 *                            double lat2, double lon2, double *s12,
 *                            double *azi1, double *azi2);
 *   fk_status fk_geo_path_create(fk_geo_kind kind, double lat1, double lon1,
 *                                double lat2, double lon2, double h,
 *                                const fk_geo_enu *frame, fk_geo_path **out);
 *   fk_status fk_geo_path_create_direct(fk_geo_kind kind, double lat1,
 *                                       double lon1, double azi1, double length,
 *                                       double h, const fk_geo_enu *frame,
 *                                       fk_geo_path **out);
 *   void      fk_geo_path_free(fk_geo_path *p);
 *   fk_vec3   fk_geo_path_alpha(double s, const void *path);     an fk_alpha_fn
 *   double    fk_geo_path_length(const fk_geo_path *p);
 *   void      fk_geo_path_azimuths(const fk_geo_path *p, double *azi1, double *azi2);
 *   fk_status fk_geo_path_position(const fk_geo_path *p, double s, double *lat,
 *                                  double *lon, double *azi);
 *   fk_status fk_geo_path_local_axes(const fk_geo_path *p, fk_vec3 point, fk_mat3 *axes);
 *   const char *fk_geo_error(void);
 *
 * UNITS AND FRAMES. Angles in degrees: latitude in [-90, 90] (anything else,
 * and any non-finite input, is FK_EINVAL), longitude any finite value,
 * azimuths clockwise from north in (-180, 180]. Lengths and heights in
 * metres, heights above the ellipsoid. The ellipsoid is WGS84: a =
 * FK_WGS84_A, f = FK_WGS84_F, b = a (1 - f). ECEF is GeographicLib's
 * Geocentric: x through (0, 0), z through the north pole. ENU ("local
 * cartesian", GeographicLib's LocalCartesian) is the frame at an origin
 * (lat0, lon0, h0): x east, y north, z up along the ellipsoid normal, origin
 * at 0. A matrix `axes` has as its COLUMNS the east, north and up unit
 * vectors of the local frame at a point, expressed in the frame the
 * function works in (ECEF, or the origin's ENU): v_frame = axes v_local.
 * At a pole east and north are those of the meridian lon (GeographicLib's
 * convention: the pole is the limit along that meridian).
 *
 * ACCURACY. Geocentric and LocalCartesian: a few rounding errors of the
 * coordinates (~1e-9 m at the earth's radius); their reverse (Vermeille's
 * closed form with Karney's changes, Geocentric.hpp) errs by at most 7 nm
 * within 5000 km of the ellipsoid's surface. Geodesics: GeographicLib's
 * documented 15 nm (Geodesic.hpp; Karney 2013, sec. 9) in position for any
 * pair of points, 1e-13 degrees ~ 15 nm / s12 in azimuth. Rhumb lines: the
 * "exact" mode (divided differences of the elliptic integrals by addition
 * theorems), accurate to round-off (a few nm); the tests check the closed
 * forms on the equator and the meridian.
 *
 * ERRORS. Every function that returns fk_status leaves a one-line message
 * for fk_geo_error() when it fails (per thread: the message of the calling
 * thread's last failure). No C++ exception crosses this header: each
 * GeographicLib call is wrapped, std::bad_alloc becomes FK_ENOMEM and any
 * other exception FK_EINVAL with its what().
 *
 * THREADS. Paths and ENU frames are read-only after creation (GeographicLib's
 * GeodesicLine, RhumbLine, LocalCartesian and Geocentric have only const
 * methods and no mutable state, checked in its 2.1 headers), so every
 * function here may be called from several threads at once on the same
 * object, as fk_frames_compute does with fk_geo_path_alpha.
 *
 * Example (the geodesic JFK -> LHR, analysed as a curve of arclength):
 *
 *   fk_geo_path *p;
 *   if (fk_geo_path_create(FK_GEO_GEODESIC, 40.6, -73.8, 51.6, -0.5, 0, NULL,
 *                          &p) != FK_OK)
 *     fprintf(stderr, "%s\n", fk_geo_error());
 *   fk_frames f;
 *   fk_frames_compute(fk_geo_path_alpha, p, 0, fk_geo_path_length(p), 1000,
 *                     8, &f, NULL);      f.N[i] = -(ellipsoid normal) there
 *   fk_geo_path_free(p);
 */
#ifndef FRENETKIT_GEO_H
#define FRENETKIT_GEO_H

#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* WGS84 (NIMA TR8350.2): a exactly, f = 1 / 298.257223563. */
#define FK_WGS84_A 6378137.0
#define FK_WGS84_F (1.0 / 298.257223563)

typedef enum fk_geo_kind {
  FK_GEO_GEODESIC = 0, /* the shortest path (GeographicLib Geodesic) */
  FK_GEO_RHUMB = 1     /* constant azimuth, a loxodrome (GeographicLib Rhumb) */
} fk_geo_kind;

typedef struct fk_geo_enu fk_geo_enu;   /* a local east-north-up frame */
typedef struct fk_geo_path fk_geo_path; /* a geodesic or rhumb line at height h */

/* ---- earth-centred coordinates --------------------------------------------- */

/* The ECEF point of geodetic (lat, lon, h): ((N + h) cos lat cos lon,
 * (N + h) cos lat sin lon, (N (1 - e^2) + h) sin lat), N = a / sqrt(1 - e^2
 * sin^2 lat). So (0, 0, 0) -> (a, 0, 0) exactly and (90, *, 0) -> (0, 0, b)
 * to rounding. */
fk_status fk_geo_ecef_forward(double lat, double lon, double h, fk_vec3 *xyz);

/* Geodetic (lat, lon, h) of an ECEF point (any finite point; lon in
 * [-180, 180]; on the polar axis lon = 0; at the centre lat = 90 and
 * h = -b, GeographicLib's choice). Any output may be NULL. */
fk_status fk_geo_ecef_reverse(fk_vec3 xyz, double *lat, double *lon, double *h);

/* The local east, north, up unit vectors at (lat, lon) as the columns of
 * axes, in ECEF: east (-sin lon, cos lon, 0), north (-sin lat cos lon,
 * -sin lat sin lon, cos lat), up (cos lat cos lon, cos lat sin lon, sin lat).
 * Independent of the height. */
fk_status fk_geo_ecef_axes(double lat, double lon, fk_mat3 *axes);

/* The ellipsoid's outward unit normal at geodetic (lat, lon), in ECEF: the
 * third column above (geodetic latitude is the normal's elevation). */
fk_status fk_geo_up(double lat, double lon, fk_vec3 *up);

/* ---- local east-north-up -------------------------------------------------- */

/* The ENU frame with origin (lat0, lon0, h0). *out is NULL on failure. */
fk_status fk_geo_enu_create(double lat0, double lon0, double h0, fk_geo_enu **out);

/* Accepts NULL. */
void fk_geo_enu_free(fk_geo_enu *e);

/* (lat, lon, h) -> (e, n, u) in the frame of e (GeographicLib
 * LocalCartesian::Forward); axes (may be NULL, as may enu): the local frame
 * at the point, in e's coordinates. A point 1 km north of the origin on its
 * meridian has n = 1000 - O(1e-3) m and u = -1000^2 / (2 M) (M the
 * meridian radius of curvature), as test_geo checks. */
fk_status fk_geo_enu_forward(const fk_geo_enu *e, double lat, double lon,
                             double h, fk_vec3 *enu, fk_mat3 *axes);

/* (e, n, u) in the frame of e -> geodetic (lat, lon, h) and the local frame
 * there (LocalCartesian::Reverse). Any output may be NULL. FK_EINVAL for a
 * non-finite point. */
fk_status fk_geo_enu_reverse(const fk_geo_enu *e, fk_vec3 enu, double *lat,
                             double *lon, double *h, fk_mat3 *axes);

/* An ECEF point in e's coordinates and back: R^T (x - x0) and x0 + R v,
 * with R = fk_geo_ecef_axes at the origin and x0 its ECEF point (rounding:
 * a few ulps of |x|). A NaN point (or e == NULL) gives NaN. Vectors (not
 * points) are turned with R alone: use fk_geo_ecef_axes. */
fk_vec3 fk_geo_enu_from_ecef(const fk_geo_enu *e, fk_vec3 xyz);
fk_vec3 fk_geo_enu_to_ecef(const fk_geo_enu *e, fk_vec3 enu);

/* ---- geodesics and rhumb lines -------------------------------------------- */

/* The inverse problem on the ellipsoid (heights play no part): length s12
 * (m) and the azimuths at both ends (degrees; for a rhumb line azi1 = azi2).
 * Any output may be NULL. Geodesic: the shortest one; for antipodal points
 * (and opposite poles) there are infinitely many and GeographicLib returns
 * one of them (this function does not refuse them; fk_geo_path_create
 * does). Rhumb: the shortest rhumb line (at most half way round in
 * longitude; on opposite meridians the east-going one); a pole is treated
 * as a point a tiny distance away from it on the given meridian, so a
 * rhumb line to a pole at another longitude spirals round it. */
fk_status fk_geo_inverse(fk_geo_kind kind, double lat1, double lon1,
                         double lat2, double lon2, double *s12, double *azi1,
                         double *azi2);

/* The path from (lat1, lon1) to (lat2, lon2) at constant height h (m, above
 * the ellipsoid; |h| < 1e7), parametrised by the distance s (m) travelled
 * along the path ON THE ELLIPSOID from the start: point(s) = the point at
 * height h above GeographicLib's GeodesicLine::Position(s) (or
 * RhumbLine::Position(s)). So at h = 0 s is the arclength; at h != 0 the
 * speed |alpha'(s)| is 1 + O(h / R). Positions are in ECEF when frame is
 * NULL, otherwise in the ENU coordinates of frame (copied: frame may be
 * freed afterwards); to have them in the start point's ENU frame pass
 * fk_geo_enu_create(lat1, lon1, h). Refused (FK_EINVAL, message naming the
 * reason): a latitude outside [-90, 90], non-finite input, coincident
 * points (s12 = 0: no direction), a geodesic between antipodal points
 * (lat2 = -lat1, lon2 = lon1 + 180 mod 360: no unique geodesic), a rhumb
 * line with one end at a pole that is not a meridian (it would spiral
 * infinitely often round the pole). *out is NULL on failure. */
fk_status fk_geo_path_create(fk_geo_kind kind, double lat1, double lon1,
                             double lat2, double lon2, double h,
                             const fk_geo_enu *frame, fk_geo_path **out);

/* The same from a start, an azimuth azi1 (degrees) and a length > 0 (m,
 * finite): the direct problem. A geodesic may go round the earth more than
 * once (no limit on length); a rhumb line that would pass through a pole
 * (|latitude| reaches 90 before length) is refused. */
fk_status fk_geo_path_create_direct(fk_geo_kind kind, double lat1, double lon1,
                                    double azi1, double length, double h,
                                    const fk_geo_enu *frame, fk_geo_path **out);

/* Accepts NULL. */
void fk_geo_path_free(fk_geo_path *p);

/* alpha(s) of the path (ctx: const fk_geo_path *), computed by GeographicLib
 * at every call, for any finite s (the line continues past both ends, as
 * the stencils of fk_frames_compute need). Thread-safe. Accuracy: 15 nm
 * (geodesic) and a few nm (rhumb) plus the rounding of the ECEF or ENU
 * conversion (~1e-9 m); the positions are smooth in s (no interpolation),
 * so numerical derivatives of them are GeographicLib's own. NaN components
 * for path == NULL, non-finite s, or a rhumb line past a pole.
 * Differentiated by fk_frames_compute over [0, length] (8th order), the
 * frame is good to ~1e-12 rad and T, N lie within their bars (measured:
 * tests/geo/test_geo_frames.c) except near s = 0: diff.h clamps a pilot's
 * scale to 1e3 max(1, |s|) m, so the samples within ~6 km of the start get
 * a ~56 m step (the whole path then FK_STEP_PER_SAMPLE) and errors ~1e-5
 * rad, still inside their own bars. */
fk_vec3 fk_geo_path_alpha(double s, const void *path);

/* The length (m) on the ellipsoid from start to end; 0 for NULL. */
double fk_geo_path_length(const fk_geo_path *p);

/* The azimuths (degrees) at the start and the end (equal for a rhumb line).
 * Either output may be NULL. */
void fk_geo_path_azimuths(const fk_geo_path *p, double *azi1, double *azi2);

/* Geodetic latitude, longitude and the path's azimuth at s (any output may
 * be NULL; the height is the path's h). */
fk_status fk_geo_path_position(const fk_geo_path *p, double s, double *lat,
                               double *lon, double *azi);

/* The local east-north-up axes (columns) at a point given in the path's
 * coordinates (ECEF or its ENU frame), in those coordinates: for heading,
 * pitch and roll relative to the local vertical at each sample. The point
 * need not lie on the path (any finite point; GeographicLib's reverse
 * conversion gives its geodetic position). */
fk_status fk_geo_path_local_axes(const fk_geo_path *p, fk_vec3 point, fk_mat3 *axes);

/* The calling thread's last failure message ("" if none); never NULL. */
const char *fk_geo_error(void);

#ifdef __cplusplus
}
#endif
#endif
