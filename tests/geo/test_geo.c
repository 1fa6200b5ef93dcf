/* test_geo.c -- the GeographicLib adapter (geo.h) against closed forms and
 * GeographicLib's published reference geodesics. Exit status: failures.
 *
 * Rounding scale used below: ECEF coordinates are up to a = 6.4e6 m, whose
 * ulp is 2^-30 m = 9.3e-10 m; a coordinate from ~5 rounded operations is
 * within ~5 ulps, so 1e-8 m (~10 ulps) is the tolerance of "equal to
 * rounding" for positions, and 1e-15 (~5 eps) for unit-vector components. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "frenetkit/geo/geo.h"

#define POS_TOL 1e-8   /* m: ~10 ulps of the earth's radius, see above */
#define UNIT_TOL 1e-15 /* ~5 eps on a unit vector's components */

static const double a = FK_WGS84_A, f = FK_WGS84_F;
static double deg(double x) { return x * FK_PI / 180; }

/* The textbook ECEF of (lat, lon, h), written out here independently of
 * GeographicLib: N = a / sqrt(1 - e^2 sin^2 lat). */
static fk_vec3 ecef_closed(double lat, double lon, double h) {
  double e2 = f * (2 - f), sl = sin(deg(lat)), cl = cos(deg(lat));
  double N = a / sqrt(1 - e2 * sl * sl);
  fk_vec3 x = {(N + h) * cl * cos(deg(lon)), (N + h) * cl * sin(deg(lon)),
               (N * (1 - e2) + h) * sl};
  return x;
}

static void check_vec(const char *what, fk_vec3 got, fk_vec3 want, double tol) {
  double d = fabs(got.x - want.x) + fabs(got.y - want.y) + fabs(got.z - want.z);
  if (!(d <= tol)) {
    char msg[256];
    snprintf(msg, sizeof msg, "%s: (%.17g, %.17g, %.17g) vs (%.17g, %.17g, %.17g), |d|_1 = %.3g > %.3g",
             what, got.x, got.y, got.z, want.x, want.y, want.z, d, tol);
    fk_check_fail(__FILE__, __LINE__, msg);
  }
}

static fk_vec3 col(fk_mat3 R, int j) {
  fk_vec3 c = {R.m[0][j], R.m[1][j], R.m[2][j]};
  return c;
}

static void test_ecef(void) {
  fk_vec3 x;
  /* (0, 0, 0): N = a / sqrt(1) = a exactly, cos 0 = 1: (a, 0, 0) exactly. */
  CHECK(fk_geo_ecef_forward(0, 0, 0, &x) == FK_OK);
  CHECK(x.x == a && x.y == 0 && x.z == 0);
  /* The north pole: N (1 - e^2) = a sqrt(1 - e^2) = a (1 - f) = b. */
  CHECK(fk_geo_ecef_forward(90, 0, 0, &x) == FK_OK);
  check_vec("north pole", x, (fk_vec3){0, 0, a * (1 - f)}, POS_TOL);
  CHECK(fk_geo_ecef_forward(-90, 17, 0, &x) == FK_OK);
  check_vec("south pole", x, (fk_vec3){0, 0, -a * (1 - f)}, POS_TOL);
  /* Heathrow 27L at 25 m, and a point high up in the south-west. */
  CHECK(fk_geo_ecef_forward(51.4775, -0.4614, 25, &x) == FK_OK);
  check_vec("LHR", x, ecef_closed(51.4775, -0.4614, 25), POS_TOL);
  CHECK(fk_geo_ecef_forward(-33.25, -120.5, 12000, &x) == FK_OK);
  check_vec("SW", x, ecef_closed(-33.25, -120.5, 12000), POS_TOL);
  /* Reverse: back to the geodetic coordinates. The latitude error is
   * ~POS_TOL / a rad = 1.6e-15 rad = 9e-14 deg: 1e-12 deg. */
  double lat, lon, h;
  CHECK(fk_geo_ecef_reverse(x, &lat, &lon, &h) == FK_OK);
  CHECK_NEAR(lat, -33.25, 1e-12);
  CHECK_NEAR(lon, -120.5, 1e-12);
  CHECK_NEAR(h, 12000, POS_TOL);
  /* Axes: the textbook east, north, up, and up = fk_geo_up. */
  fk_mat3 R;
  fk_vec3 up;
  double la = deg(-33.25), lo = deg(-120.5);
  CHECK(fk_geo_ecef_axes(-33.25, -120.5, &R) == FK_OK);
  check_vec("east", col(R, 0), (fk_vec3){-sin(lo), cos(lo), 0}, UNIT_TOL);
  check_vec("north", col(R, 1), (fk_vec3){-sin(la) * cos(lo), -sin(la) * sin(lo), cos(la)}, UNIT_TOL);
  check_vec("up", col(R, 2), (fk_vec3){cos(la) * cos(lo), cos(la) * sin(lo), sin(la)}, UNIT_TOL);
  CHECK(fk_geo_up(-33.25, -120.5, &up) == FK_OK);
  check_vec("fk_geo_up", up, col(R, 2), 0);
  /* The domain: latitude outside [-90, 90], non-finite input. */
  CHECK(fk_geo_ecef_forward(90.5, 0, 0, &x) == FK_EINVAL);
  CHECK(strstr(fk_geo_error(), "latitude 90.5") != NULL);
  CHECK(fk_geo_ecef_forward(0, NAN, 0, &x) == FK_EINVAL);
  CHECK(fk_geo_ecef_forward(0, 0, INFINITY, &x) == FK_EINVAL);
  CHECK(fk_geo_ecef_reverse((fk_vec3){NAN, 0, 0}, &lat, &lon, &h) == FK_EINVAL);
  CHECK(fk_geo_up(-91, 0, &up) == FK_EINVAL);
}

/* A point 1 km north of the origin along its meridian. With M(phi) = a (1 -
 * e^2) / (1 - e^2 sin^2 phi)^(3/2) the meridian radius of curvature and the
 * point at latitude phi0 + d, d = 1000 / M0 rad, the meridian's tangent at
 * phi0 + t is (north, up) = (cos t, -sin t) in the origin's frame, so
 *   n = int_0^d M cos t dt = M0 d + M0' d^2 / 2 - M0 d^3 / 6 + O(M'' d^3),
 *   u = -int_0^d M sin t dt = -M0 d^2 / 2 - M0' d^3 / 3 + O(M0 d^4),
 *   e = 0,
 * with M0' = 3 e^2 M0 sin phi cos phi / (1 - e^2 sin^2 phi). At phi0 = 51.4775
 * degrees: d = 1.57e-4, M0' d^2 / 2 = 7.7e-4 m (so n = 1000 to 1e-3 m at
 * first order), the neglected |M''| d^3 / 6 <= 6 e^2 M0 d^3 / 6 = 1.7e-7 m
 * and M0' d^3 / 3 = 8e-8 m: the second-order forms hold to 3e-7 m. */
static void test_enu(void) {
  const double lat0 = 51.4775, lon0 = -0.4614, h0 = 0;
  fk_geo_enu *e = NULL;
  CHECK(fk_geo_enu_create(lat0, lon0, h0, &e) == FK_OK);
  if (!e) return;
  double e2 = f * (2 - f), s = sin(deg(lat0)), c = cos(deg(lat0));
  double w = 1 - e2 * s * s;
  double M0 = a * (1 - e2) / (w * sqrt(w)), M1 = 3 * e2 * M0 * s * c / w;
  double d = 1000 / M0;
  fk_vec3 p;
  fk_mat3 R;
  CHECK(fk_geo_enu_forward(e, lat0 + d * 180 / FK_PI, lon0, h0, &p, &R) == FK_OK);
  CHECK_NEAR(p.y, 1000, 1e-3);
  CHECK_NEAR(p.y, M0 * d + M1 * d * d / 2 - M0 * d * d * d / 6, 3e-7);
  CHECK_NEAR(p.z, -M0 * d * d / 2, 3e-7);
  CHECK_NEAR(p.x, 0, POS_TOL);
  /* The local frame there is the origin's turned by d about east: north =
   * (0, cos d, -sin d), up = (0, sin d, cos d). */
  check_vec("axes east", col(R, 0), (fk_vec3){1, 0, 0}, UNIT_TOL);
  check_vec("axes north", col(R, 1), (fk_vec3){0, cos(d), -sin(d)}, UNIT_TOL);
  check_vec("axes up", col(R, 2), (fk_vec3){0, sin(d), cos(d)}, UNIT_TOL);
  /* 1 km east along the parallel: a circle of radius r = N0 cos phi0 about
   * the polar axis, so at longitude offset g = 1000 / r, exactly, e = r sin g
   * (and the chord's other part, r (1 - cos g), points at the axis). */
  double N0 = a / sqrt(w), r = N0 * c, g = 1000 / r;
  CHECK(fk_geo_enu_forward(e, lat0, lon0 + g * 180 / FK_PI, h0, &p, NULL) == FK_OK);
  CHECK_NEAR(p.x, r * sin(g), POS_TOL);
  CHECK_NEAR(hypot(p.y, p.z), r * (1 - cos(g)), POS_TOL);
  /* The origin: 0, with the identity as its axes. */
  CHECK(fk_geo_enu_forward(e, lat0, lon0, h0, &p, &R) == FK_OK);
  check_vec("origin", p, (fk_vec3){0, 0, 0}, POS_TOL);
  check_vec("origin east", col(R, 0), (fk_vec3){1, 0, 0}, UNIT_TOL);
  check_vec("origin up", col(R, 2), (fk_vec3){0, 0, 1}, UNIT_TOL);
  /* Reverse and the ECEF conversions agree with forward. */
  fk_vec3 q = {-12345.5, 6789.25, 3000};
  double lat, lon, h;
  fk_mat3 Rr, Rf;
  CHECK(fk_geo_enu_reverse(e, q, &lat, &lon, &h, &Rr) == FK_OK);
  CHECK(fk_geo_enu_forward(e, lat, lon, h, &p, &Rf) == FK_OK);
  check_vec("enu round trip", p, q, POS_TOL);
  for (int j = 0; j < 3; ++j) check_vec("reverse axes", col(Rr, j), col(Rf, j), UNIT_TOL);
  fk_vec3 x;
  CHECK(fk_geo_ecef_forward(lat, lon, h, &x) == FK_OK);
  check_vec("from ecef", fk_geo_enu_from_ecef(e, x), q, POS_TOL);
  check_vec("to ecef", fk_geo_enu_to_ecef(e, q), x, POS_TOL);
  CHECK(fk_geo_enu_reverse(e, (fk_vec3){0, INFINITY, 0}, &lat, &lon, &h, NULL) == FK_EINVAL);
  CHECK(isnan(fk_geo_enu_from_ecef(NULL, x).x));
  fk_geo_enu_free(e);
  fk_geo_enu_free(NULL);
  fk_geo_enu *bad = e;
  CHECK(fk_geo_enu_create(-90.0000001, 0, 0, &bad) == FK_EINVAL);
  CHECK(bad == NULL);
}

/* GeographicLib's reference geodesics (Karney's test set GeodTest.dat,
 * computed in high precision; as listed with 17 digits in GeographicLib's
 * tests/geodtest.c, testcases[0] and [1]): lat1, lon1, azi1, lat2, lon2,
 * azi2, s12. Tolerances: geodtest.c's own for the inverse problem, 1e-13
 * degrees and 1e-8 m (the documented accuracy is 15 nm). */
static const double refs[2][7] = {
    {35.60777, -139.44815, 111.098748429560326, -11.17491, -69.95921,
     129.289270889708762, 8935244.5604818305},
    {55.52454, 106.05087, 22.020059880982801, 77.03196, 197.18234,
     109.112041110671519, 4105086.1713924406}};

static void test_geodesic(void) {
  for (int i = 0; i < 2; ++i) {
    const double *r = refs[i];
    double s12, azi1, azi2;
    CHECK(fk_geo_inverse(FK_GEO_GEODESIC, r[0], r[1], r[3], r[4], &s12, &azi1, &azi2) == FK_OK);
    CHECK_NEAR(azi1, r[2], 1e-13);
    CHECK_NEAR(azi2, r[5], 1e-13);
    CHECK_NEAR(s12, r[6], 1e-8);
    /* The path reaches the end point: alpha(s12) is the ECEF of (lat2,
     * lon2, 0) to 15 nm + rounding: 2.5e-8 m. */
    fk_geo_path *p = NULL;
    CHECK(fk_geo_path_create(FK_GEO_GEODESIC, r[0], r[1], r[3], r[4], 0, NULL, &p) == FK_OK);
    if (!p) continue;
    CHECK_NEAR(fk_geo_path_length(p), r[6], 1e-8);
    double a1, a2;
    fk_geo_path_azimuths(p, &a1, &a2);
    CHECK_NEAR(a1, r[2], 1e-13);
    CHECK_NEAR(a2, r[5], 1e-13);
    fk_vec3 x2;
    CHECK(fk_geo_ecef_forward(r[3], r[4], 0, &x2) == FK_OK);
    check_vec("alpha(s12)", fk_geo_path_alpha(fk_geo_path_length(p), p), x2, 2.5e-8 * 3);
    fk_geo_path_free(p);
  }
  /* On the equator a short geodesic is the equator: 1 degree of longitude
   * is a pi / 180 = 111319.49079327357 m (rounding of 1.1e5 m: 1e-10). */
  double s12, azi1;
  CHECK(fk_geo_inverse(FK_GEO_GEODESIC, 0, 0, 0, 1, &s12, &azi1, NULL) == FK_OK);
  CHECK_NEAR(s12, a * FK_PI / 180, 1e-9);
  CHECK_NEAR(azi1, 90, 1e-13);
  /* In the start's ENU frame the path starts at 0 and follows the equator,
   * a circle of radius a: at s, exactly, e = a sin(s / a), u = -a (1 -
   * cos(s / a)) (u = -0.0784 m at s = 1 km), n = 0. ENU coordinates are
   * differences of ECEF ones, so they carry their rounding: POS_TOL. */
  fk_geo_enu *e = NULL;
  fk_geo_path *p = NULL;
  CHECK(fk_geo_enu_create(0, 0, 0, &e) == FK_OK);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 0, 0, 0, 1, 0, e, &p) == FK_OK);
  if (p) {
    check_vec("enu start", fk_geo_path_alpha(0, p), (fk_vec3){0, 0, 0}, POS_TOL);
    check_vec("enu 1 km", fk_geo_path_alpha(1000, p),
              (fk_vec3){a * sin(1000 / a), 0, -a * (1 - cos(1000 / a))}, POS_TOL);
    double lat, lon, azi;
    CHECK(fk_geo_path_position(p, 0.5 * s12, &lat, &lon, &azi) == FK_OK);
    CHECK_NEAR(lon, 0.5, 1e-13);
    CHECK_NEAR(lat, 0, 1e-13);
    CHECK_NEAR(azi, 90, 1e-13);
  }
  fk_geo_path_free(p);
  fk_geo_enu_free(e);
  /* The domain edges: refused with a message, *out NULL. */
  p = NULL;
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 10, 20, 10, 380, 0, NULL, &p) == FK_EINVAL);
  CHECK(p == NULL && strstr(fk_geo_error(), "same point") != NULL);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 90, 0, 90, 45, 0, NULL, &p) == FK_EINVAL);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 30, 20, -30, -160, 0, NULL, &p) == FK_EINVAL);
  CHECK(strstr(fk_geo_error(), "antipodal") != NULL);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 90, 0, -90, 0, 0, NULL, &p) == FK_EINVAL);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 91, 0, 0, 0, 0, NULL, &p) == FK_EINVAL);
  CHECK(strstr(fk_geo_error(), "start: latitude 91") != NULL);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 0, 0, 0, 1, 2e7, NULL, &p) == FK_EINVAL);
  CHECK(fk_geo_path_create_direct(FK_GEO_GEODESIC, 0, 0, 90, 0, 0, NULL, &p) == FK_EINVAL);
  CHECK(fk_geo_path_create_direct(FK_GEO_GEODESIC, 0, 0, NAN, 1, 0, NULL, &p) == FK_EINVAL);
  CHECK(p == NULL);
  /* A geodesic from a pole is a meridian: accepted (azimuth 180). */
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 90, 0, 45, 30, 0, NULL, &p) == FK_OK);
  fk_geo_path_free(p);
  fk_geo_path_free(NULL);
  fk_vec3 nanv = fk_geo_path_alpha(0, NULL);
  CHECK(isnan(nanv.x) && isnan(nanv.y) && isnan(nanv.z));
}

/* Rhumb lines against closed forms: along the equator the rhumb line of
 * azimuth 90 is the equator, s12 = a dlon (rad); along a meridian it is the
 * meridian, the same curve as the geodesic. */
static void test_rhumb(void) {
  double s12, azi1, azi2;
  CHECK(fk_geo_inverse(FK_GEO_RHUMB, 0, 10, 0, 100, &s12, &azi1, &azi2) == FK_OK);
  CHECK_NEAR(s12, a * deg(90), 1e-8); /* 1e7 m: ~10 ulps */
  CHECK_NEAR(azi1, 90, 1e-13);
  CHECK(azi1 == azi2);
  double g12;
  CHECK(fk_geo_inverse(FK_GEO_RHUMB, -20, 5, 70, 5, &s12, &azi1, NULL) == FK_OK);
  CHECK(fk_geo_inverse(FK_GEO_GEODESIC, -20, 5, 70, 5, &g12, NULL, NULL) == FK_OK);
  CHECK_NEAR(s12, g12, 2e-8); /* each to 15 nm: their difference to 3e-8 */
  CHECK_NEAR(azi1, 0, 1e-13);
  /* The rhumb line is longer than the geodesic off the meridians and the
   * equator (Heathrow to Narita: 11400 km against 9600, Rhumb.hpp). */
  CHECK(fk_geo_inverse(FK_GEO_RHUMB, 51.47, -0.46, 35.77, 140.39, &s12, NULL, NULL) == FK_OK);
  CHECK(fk_geo_inverse(FK_GEO_GEODESIC, 51.47, -0.46, 35.77, 140.39, &g12, NULL, NULL) == FK_OK);
  CHECK(s12 > 11.3e6 && s12 < 11.5e6 && g12 > 9.5e6 && g12 < 9.7e6);
  /* The path's positions stay on the parallel of constant azimuth 90, and
   * reach the end. */
  fk_geo_path *p = NULL;
  CHECK(fk_geo_path_create(FK_GEO_RHUMB, 0, 10, 0, 100, 0, NULL, &p) == FK_OK);
  if (p) {
    fk_vec3 x2;
    CHECK(fk_geo_ecef_forward(0, 100, 0, &x2) == FK_OK);
    check_vec("rhumb end", fk_geo_path_alpha(fk_geo_path_length(p), p), x2, 5e-8);
    fk_vec3 m = fk_geo_path_alpha(0.5 * fk_geo_path_length(p), p);
    CHECK_NEAR(m.z, 0, POS_TOL);
    CHECK_NEAR(sqrt(m.x * m.x + m.y * m.y), a, POS_TOL);
  }
  fk_geo_path_free(p);
  /* Antipodal points are fine for a rhumb line (the east-going one); a pole
   * off the meridian is not. */
  p = NULL;
  CHECK(fk_geo_path_create(FK_GEO_RHUMB, 30, 20, -30, -160, 0, NULL, &p) == FK_OK);
  fk_geo_path_free(p);
  CHECK(fk_geo_path_create(FK_GEO_RHUMB, 30, 20, 90, 50, 0, NULL, &p) == FK_EINVAL);
  CHECK(strstr(fk_geo_error(), "spiral") != NULL);
  CHECK(fk_geo_path_create(FK_GEO_RHUMB, 30, 20, 90, 20, 0, NULL, &p) == FK_OK);
  fk_geo_path_free(p);
  /* The direct problem past the pole: the rhumb line of azimuth 45 from the
   * equator reaches the pole after sqrt(2) times the quarter meridian
   * (~1.41e7 m); 2e7 m is past it. */
  CHECK(fk_geo_path_create_direct(FK_GEO_RHUMB, 0, 0, 45, 2e7, 0, NULL, &p) == FK_EINVAL);
  CHECK(strstr(fk_geo_error(), "pole") != NULL);
}

int main(void) {
  test_ecef();
  test_enu();
  test_geodesic();
  test_rhumb();
  int n = fk_check_failures();
  printf("test_geo: %d failure%s\n", n, n == 1 ? "" : "s");
  return n;
}
