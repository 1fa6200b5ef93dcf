/* test_geo_frames.c -- Frenet frames of GeographicLib's paths (geo.h +
 * frames.h) against the defining properties of the paths:
 *   a geodesic's acceleration is normal to the surface, so along a geodesic
 *   at height 0 the Frenet normal N is minus the ellipsoid's normal (it
 *   points into the convex ellipsoid), and T's azimuth is GeographicLib's
 *   azimuth at s;
 *   a rhumb line's azimuth is constant, so T seen in the local east-north-up
 *   frame at each sample has the rhumb line's azimuth and no vertical part.
 * Both in ECEF and in the start point's ENU coordinates.
 *
 * Tolerances. fk_frames keeps frenet.h's norm bounds on T and N at every
 * sample (tangent_error, frame_error), first-order bounds on |dT| and |dN|;
 * an angle between unit vectors is <= the norm of their difference, so
 * these bound the angles. Added to each bar:
 * 1e-14 for the reference direction, the ellipsoid normal or local axes at
 * the sample point from GeographicLib (unit vectors to ~5 eps = 1e-15 each,
 * and the point's own rounding of ~1e-9 m moves them by 1e-9 / 6.4e6 =
 * 1.6e-16 rad), and GeographicLib's positional error (15 nm), which is
 * smooth on the path's scale L ~ 6e6 m and so bends it by ~1.5e-8 / L^2 =
 * 4e-22 m^-1 against a curvature of 1.6e-7 m^-1: 3e-15 rad. */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/diff.h"
#include "frenetkit/frames.h"
#include "frenetkit/frenet.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/vec3.h"

#define DIR_TOL 1e-14 /* rad: the reference direction's own error, see above */

static fk_vec3 col(fk_mat3 R, int j) {
  fk_vec3 c = {R.m[0][j], R.m[1][j], R.m[2][j]};
  return c;
}

/* The angle between unit vectors u and v (|u x v| with the sign of u . v
 * taken into account), in radians. */
static double angle(fk_vec3 u, fk_vec3 v) {
  return atan2(fk_vec3_norm(fk_vec3_cross(u, v)), fk_vec3_dot(u, v));
}

/* Degrees in (-180, 180]. */
static double wrap180(double x) {
  double r = remainder(x, 360.0);
  return r == -180 ? 180 : r;
}

static const double rad2deg = 180 / FK_PI;

/* The frenet.h bars at sample i of f, as fk_frames keeps them. */
static int bars_at(const fk_frames *f, size_t i, fk_frenet *fr) {
  fr->T = f->T[i];
  fr->N = f->N[i];
  fr->T_error = f->tangent_error[i];
  fr->N_error = f->frame_error[i];
  fr->degenerate = f->degenerate[i];
  return isfinite(fr->T_error) && isfinite(fr->N_error) ? 0 : -1;
}

/* Run fk_frames_compute on p over [0, length]; 0 on success. */
static int frames_of(fk_geo_path *p, size_t n, fk_frames *f) {
  fk_status s = fk_frames_compute(fk_geo_path_alpha, p, 0, fk_geo_path_length(p), n, 8, f, NULL);
  if (s != FK_OK) {
    fk_check_fail(__FILE__, __LINE__, fk_status_str(s));
    return -1;
  }
  CHECK(f->degenerate_count == 0);
  return 0;
}

/* A geodesic at height 0: N = -up, T's azimuth = GeographicLib's. */
static void geodesic_normal(const char *name, double lat1, double lon1,
                            double lat2, double lon2, int enu) {
  fk_geo_enu *e = NULL;
  fk_geo_path *p = NULL;
  if (enu) CHECK(fk_geo_enu_create(lat1, lon1, 0, &e) == FK_OK);
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, lat1, lon1, lat2, lon2, 0, e, &p) == FK_OK);
  fk_geo_enu_free(e);
  fk_frames f;
  if (!p || frames_of(p, 201, &f) != 0) {
    fk_geo_path_free(p);
    return;
  }
  double worst = 0, worst_bar = 0, worst_az = 0, worst_az_bar = 0, ratio = 0, az_ratio = 0;
  for (size_t i = 0; i < f.n; i += 5) {
    fk_frenet fr;
    fk_mat3 R;
    if (bars_at(&f, i, &fr) != 0 || fr.degenerate) {
      CHECK(!"jet at a geodesic sample");
      continue;
    }
    CHECK(fk_geo_path_local_axes(p, f.point[i], &R) == FK_OK);
    double ang = angle(f.N[i], fk_vec3_neg(col(R, 2)));
    double bar = fr.N_error + DIR_TOL;
    if (!(ang <= bar)) {
      char msg[200];
      snprintf(msg, sizeof msg, "%s: sample %zu: angle(N, -up) %.3g > bar %.3g", name, i, ang, bar);
      fk_check_fail(__FILE__, __LINE__, msg);
    }
    if (ang > worst) worst = ang;
    if (bar > worst_bar) worst_bar = bar;
    if (ang / bar > ratio) ratio = ang / bar;
    /* T's azimuth in the local frame against the geodesic's azimuth at s:
     * the horizontal direction of T has angle error <= T_error / |T_h|. */
    fk_vec3 t = {fk_vec3_dot(f.T[i], col(R, 0)), fk_vec3_dot(f.T[i], col(R, 1)),
                 fk_vec3_dot(f.T[i], col(R, 2))};
    double th = hypot(t.x, t.y), azi;
    CHECK(fk_geo_path_position(p, f.t[i], NULL, NULL, &azi) == FK_OK);
    double daz = fabs(wrap180(atan2(t.x, t.y) * rad2deg - azi));
    double az_bar = (fr.T_error / th + DIR_TOL) * rad2deg;
    CHECK(daz <= az_bar);
    CHECK(fabs(t.z) <= fr.T_error + DIR_TOL); /* tangent to the surface */
    if (daz > worst_az) worst_az = daz;
    if (az_bar > worst_az_bar) worst_az_bar = az_bar;
    if (daz / az_bar > az_ratio) az_ratio = daz / az_bar;
  }
  printf("%s: max angle(N, -up) %.3g rad (max bar %.3g, max angle/bar %.3g); "
         "max |azimuth(T) - azi(s)| %.3g deg (max bar %.3g, max ratio %.3g)\n",
         name, worst, worst_bar, ratio, worst_az, worst_az_bar, az_ratio);
  fk_frames_free(&f);
  fk_geo_path_free(p);
}

/* A rhumb line at height 0: T's azimuth in the local frame is constant. */
static void rhumb_heading(const char *name, double lat1, double lon1,
                          double lat2, double lon2, int enu) {
  fk_geo_enu *e = NULL;
  fk_geo_path *p = NULL;
  if (enu) CHECK(fk_geo_enu_create(lat1, lon1, 0, &e) == FK_OK);
  CHECK(fk_geo_path_create(FK_GEO_RHUMB, lat1, lon1, lat2, lon2, 0, e, &p) == FK_OK);
  fk_geo_enu_free(e);
  fk_frames f;
  if (!p || frames_of(p, 201, &f) != 0) {
    fk_geo_path_free(p);
    return;
  }
  double azi1, azi2;
  fk_geo_path_azimuths(p, &azi1, &azi2);
  CHECK(azi1 == azi2);
  double worst = 0, worst_bar = 0, ratio = 0;
  for (size_t i = 0; i < f.n; i += 5) {
    fk_frenet fr;
    fk_mat3 R;
    if (bars_at(&f, i, &fr) != 0) {
      CHECK(!"jet at a rhumb sample");
      continue;
    }
    CHECK(fk_geo_path_local_axes(p, f.point[i], &R) == FK_OK);
    fk_vec3 t = {fk_vec3_dot(f.T[i], col(R, 0)), fk_vec3_dot(f.T[i], col(R, 1)),
                 fk_vec3_dot(f.T[i], col(R, 2))};
    double th = hypot(t.x, t.y);
    double daz = fabs(wrap180(atan2(t.x, t.y) * rad2deg - azi1));
    double bar = (fr.T_error / th + DIR_TOL) * rad2deg;
    if (!(daz <= bar)) {
      char msg[200];
      snprintf(msg, sizeof msg, "%s: sample %zu: |azimuth(T) - %.17g| = %.3g > bar %.3g deg",
               name, i, azi1, daz, bar);
      fk_check_fail(__FILE__, __LINE__, msg);
    }
    CHECK(fabs(t.z) <= fr.T_error + DIR_TOL);
    if (daz > worst) worst = daz;
    if (bar > worst_bar) worst_bar = bar;
    if (daz / bar > ratio) ratio = daz / bar;
  }
  printf("%s: azimuth %.12g, max |azimuth(T) - azimuth| %.3g deg (max bar %.3g, max ratio %.3g)\n",
         name, azi1, worst, worst_bar, ratio);
  fk_frames_free(&f);
  fk_geo_path_free(p);
}

/* fk_frames_compute calls alpha from 2 threads for >= 40000 samples; the
 * result must be the same, bit for bit, as with 1 (frames.h), which it can
 * only be if concurrent fk_geo_path_alpha calls do not disturb each other. */
static void threads_agree(void) {
  fk_geo_path *p = NULL;
  CHECK(fk_geo_path_create(FK_GEO_GEODESIC, 40.6, -73.8, 51.6, -0.5, 0, NULL, &p) == FK_OK);
  if (!p) return;
  fk_frames f1, f2;
  setenv("FRENETKIT_THREADS", "1", 1);
  int ok1 = frames_of(p, 40000, &f1) == 0;
  setenv("FRENETKIT_THREADS", "2", 1);
  int ok2 = frames_of(p, 40000, &f2) == 0;
  if (ok1 && ok2) {
    CHECK(memcmp(f1.N, f2.N, f1.n * sizeof *f1.N) == 0);
    CHECK(memcmp(f1.curvature_error, f2.curvature_error, f1.n * sizeof(double)) == 0);
  }
  if (ok1) fk_frames_free(&f1);
  if (ok2) fk_frames_free(&f2);
  fk_geo_path_free(p);
}

int main(void) {
  /* JFK -> LHR (GeographicLib's example), and one across the equator. */
  geodesic_normal("geodesic JFK-LHR ecef", 40.6, -73.8, 51.6, -0.5, 0);
  geodesic_normal("geodesic JFK-LHR enu", 40.6, -73.8, 51.6, -0.5, 1);
  geodesic_normal("geodesic 35.6,-139.4 -> -11.2,-70.0 ecef", 35.60777, -139.44815, -11.17491, -69.95921, 0);
  /* Rhumb lines: LHR -> Narita (11400 km), and a short one south-east. */
  rhumb_heading("rhumb LHR-NRT ecef", 51.47, -0.46, 35.77, 140.39, 0);
  rhumb_heading("rhumb LHR-NRT enu", 51.47, -0.46, 35.77, 140.39, 1);
  rhumb_heading("rhumb LHR-CDG enu", 51.4775, -0.4614, 49.0097, 2.5479, 1);
  threads_agree();
  int n = fk_check_failures();
  printf("test_geo_frames: %d failure%s\n", n, n == 1 ? "" : "s");
  return n;
}
