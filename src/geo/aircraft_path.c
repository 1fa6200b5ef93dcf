/* aircraft_path.c -- the flight of section 23.6 (aircraft_path.h). */
#include "frenetkit/geo/aircraft_path.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

enum {
  RUNWAY = FK_AIRCRAFT_RUNWAY, PULL_UP, CLIMB, ROLL_IN, TURN, ROLL_OUT, LEVEL_OFF, JOIN, CRUISE
};

static const double deg = FK_PI / 180;
/* Durations (s) of the transitions: gentle enough for an airliner (the
 * pull-up's largest load, v gamma' = v 0.35 * 2.46 / 15 = 4.6 m/s^2 at 80
 * m/s, is 0.47 g; the roll-in's largest roll rate 30 * 2.46 / 5 = 15 deg/s),
 * long against the sample spacing. 2.46 = max S' = 315/128. */
static const double T_PULL_UP = 15, T_ROLL = 5, T_LEVEL_OFF = 15, T_JOIN = 30;
static const double X_START = 1500, X_PULL_UP = -1000; /* m along the runway */
static const double FT_2000 = 609.6;                  /* 2000 ft, m */

/* The C^4 smoothstep and its integral from 0. */
static double S9(double x) {
  double x2 = x * x, x5 = x2 * x2 * x;
  return x5 * (126 + x * (-420 + x * (540 + x * (-315 + x * 70))));
}
static double I9(double x) {
  double x3 = x * x * x, x6 = x3 * x3;
  return x6 * (21 + x * (-60 + x * (67.5 + x * (-35 + x * 7))));
}

/* Gauss-Legendre nodes and weights (Newton on P_n from Chebyshev guesses). */
static void gauss_legendre(int n, double *x, double *w) {
  for (int i = 0; i < (n + 1) / 2; i++) {
    double z = cos(FK_PI * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; it++) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; k++) {
        double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      double dz = p1 / dp;
      z -= dz;
      if (fabs(dz) < 1e-16) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
  }
}

static double seg_x(const fk_aircraft_path *a, int k, double t) {
  return (t - a->seg[k].t0) / (a->seg[k].t1 - a->seg[k].t0);
}

/* The heading on segment k (given, not looked up: the segments after k may
 * not be built yet). */
static double psi_at(const fk_aircraft_path *a, int k, double t) {
  double psi_d = FK_PI + a->omega * T_ROLL / 2;
  switch (k) {
  case ROLL_IN: return FK_PI + a->omega * T_ROLL * I9(seg_x(a, k, t));
  case TURN: return psi_d + a->omega * (t - a->seg[k].t0);
  case ROLL_OUT: {
    double x = seg_x(a, k, t);
    return a->psi_course - a->omega * T_ROLL / 2 + a->omega * T_ROLL * (x - I9(x));
  }
  default: return k < ROLL_IN ? FK_PI : a->psi_course;
  }
}

double fk_aircraft_psi(const fk_aircraft_path *a, double t) {
  return psi_at(a, fk_aircraft_segment_at(a, t), t);
}

static double gamma_at(const fk_aircraft_path *a, int k, double t) {
  switch (k) {
  case RUNWAY: return 0;
  case PULL_UP: return a->gamma_c * S9(seg_x(a, k, t));
  case LEVEL_OFF: return a->gamma_c * (1 - S9(seg_x(a, k, t)));
  default: return k < LEVEL_OFF ? a->gamma_c : 0;
  }
}

static fk_vec3 velocity(const fk_aircraft_path *a, int k, double t) {
  double g = gamma_at(a, k, t), p = psi_at(a, k, t);
  return fk_vec3_make(a->v * cos(g) * cos(p), a->v * cos(g) * sin(p), a->v * sin(g));
}

/* The position on flat segment k (RUNWAY..LEVEL_OFF) at t, and on the level
 * line after it (k = JOIN): closed forms where the velocity is constant or
 * turns uniformly, else start + the Gauss-Legendre quadrature of the
 * velocity over [t0, t] (32 nodes: exact for polynomials of degree 63; the
 * integrands are entire functions varying by <= 0.35 rad over the
 * interval, so the rule's error is below rounding). */
static fk_vec3 flat_position(const fk_aircraft_path *a, int k, double t) {
  const double t0 = a->seg[k].t0, tau = t - t0, v = a->v;
  const fk_vec3 p0 = a->start[k];
  switch (k) {
  case RUNWAY: return fk_vec3_make(p0.x - v * tau, p0.y, p0.z);
  case CLIMB:
    return fk_vec3_make(p0.x - v * cos(a->gamma_c) * tau, p0.y, p0.z + v * sin(a->gamma_c) * tau);
  case TURN: {
    /* the centre is r to the left of the heading at t0 */
    double psi0 = psi_at(a, TURN, t0), psi = psi0 + a->omega * tau;
    double cx = p0.x - a->radius * sin(psi0), cy = p0.y + a->radius * cos(psi0);
    return fk_vec3_make(cx + a->radius * sin(psi), cy - a->radius * cos(psi),
                        p0.z + v * sin(a->gamma_c) * tau);
  }
  case JOIN:
    return fk_vec3_make(p0.x + v * cos(a->psi_course) * tau, p0.y + v * sin(a->psi_course) * tau,
                        p0.z);
  default: {
    fk_vec3 s = {0, 0, 0};
    for (int i = 0; i < 32; i++) {
      fk_vec3 u = velocity(a, k, t0 + tau * (a->gl_x[i] + 1) / 2);
      s = fk_vec3_add(s, fk_vec3_scale(u, a->gl_w[i]));
    }
    return fk_vec3_add(p0, fk_vec3_scale(s, tau / 2));
  }
  }
}

int fk_aircraft_segment_at(const fk_aircraft_path *a, double t) {
  int k = 0;
  while (k + 1 < FK_AIRCRAFT_SEGMENTS && t >= a->seg[k + 1].t0) k++;
  return k;
}

fk_vec3 fk_aircraft_alpha(double t, const void *ctx) {
  const fk_aircraft_path *a = ctx;
  int k = fk_aircraft_segment_at(a, t);
  if (k < JOIN) return flat_position(a, k, t);
  double tau = t - a->seg[JOIN].t0;
  fk_vec3 geo = fk_geo_path_alpha(a->v * tau, a->cruise);
  if (k == CRUISE) return geo;
  fk_vec3 flat = flat_position(a, JOIN, t);
  return fk_vec3_add(flat, fk_vec3_scale(fk_vec3_sub(geo, flat), S9(tau / T_JOIN)));
}

static void set_seg(fk_aircraft_path *a, int k, const char *name, double t0, double t1,
                    double psi, double theta, double phi) {
  a->seg[k] = (fk_aircraft_segment){name, t0, t1, psi, theta, phi};
  if (k > 0) a->start[k] = flat_position(a, k - 1, t0);
}

/* The segments from the roll-in on, for the course psi_course. */
static void build_turn(fk_aircraft_path *a) {
  const double nan = NAN;
  double t = a->seg[CLIMB].t1;
  double t_turn = (a->psi_course - FK_PI) / a->omega - T_ROLL;
  set_seg(a, ROLL_IN, "roll-in", t, t + T_ROLL, nan, -20, nan);
  t += T_ROLL;
  set_seg(a, TURN, "turn", t, t + t_turn, nan, -20, -30);
  t += t_turn;
  set_seg(a, ROLL_OUT, "roll-out", t, t + T_ROLL, nan, -20, nan);
  t += T_ROLL;
  set_seg(a, LEVEL_OFF, "level-off", t, t + T_LEVEL_OFF, a->psi_course / deg, nan, 0);
  t += T_LEVEL_OFF;
  a->seg[JOIN].t0 = t;
  a->start[JOIN] = flat_position(a, LEVEL_OFF, t);
}

/* A heading in (pi, 3 pi]: the left turn from psi = pi goes the short way
 * round only if the course lies left of the runway heading; else further. */
static double left_of_pi(double psi) {
  double r = fmod(psi - FK_PI, 2 * FK_PI);
  if (r <= 0) r += 2 * FK_PI;
  return FK_PI + r;
}

int fk_aircraft_path_init(fk_aircraft_path *a, double v, double g, char *err, size_t errlen) {
  memset(a, 0, sizeof *a);
  if (!(v >= FK_AIRCRAFT_SPEED_MIN && v <= FK_AIRCRAFT_SPEED_MAX) || !(g > 0 && isfinite(g))) {
    snprintf(err, errlen, "speed %.17g m/s is outside [%g, %g]", v, FK_AIRCRAFT_SPEED_MIN,
             FK_AIRCRAFT_SPEED_MAX);
    return -1;
  }
  gauss_legendre(32, a->gl_x, a->gl_w);
  a->v = v;
  a->g = g;
  a->gamma_c = 20 * deg;
  a->omega = g * tan(30 * deg) / v;
  a->radius = v * v * cos(a->gamma_c) / (g * tan(30 * deg));
  double lat0 = (FK_LHR_27L_LAT + FK_LHR_09R_LAT) / 2, lon0 = (FK_LHR_27L_LON + FK_LHR_09R_LON) / 2;
  if (fk_geo_enu_create(lat0, lon0, 0, &a->runway) != FK_OK) {
    snprintf(err, errlen, "the runway frame: %s", fk_geo_error());
    return -1;
  }
  const double nan = NAN;
  double t = 0, t1 = (X_START - X_PULL_UP) / v;
  a->start[RUNWAY] = fk_vec3_make(X_START, 0, 0);
  set_seg(a, RUNWAY, "runway", t, t1, 180, 0, 0);
  set_seg(a, PULL_UP, "pull-up", t1, t1 + T_PULL_UP, 180, nan, 0);
  t = t1 + T_PULL_UP;
  a->seg[CLIMB] = (fk_aircraft_segment){"climb", t, t, 180, -20, 0};
  a->start[CLIMB] = flat_position(a, PULL_UP, t);
  a->seg[CLIMB].t1 = t + (FT_2000 - a->start[CLIMB].z) / (v * sin(a->gamma_c));
  /* The course: psi_course -> roll-out point -> geodesic azimuth to Paris
   * there, seen in F0 -> psi_course. The roll-out point moves by ~r per
   * radian of course, the course by that over the 340 km to Paris: a
   * contraction by ~r / 340 km < 0.01, so a few steps reach rounding. */
  double azi0;
  if (fk_geo_inverse(FK_GEO_GEODESIC, lat0, lon0, FK_PARIS_LAT, FK_PARIS_LON, NULL, &azi0, NULL) !=
      FK_OK) {
    snprintf(err, errlen, "the course to Paris: %s", fk_geo_error());
    return -1;
  }
  a->psi_course = left_of_pi((90 - azi0) * deg);
  double lat = 0, lon = 0, h = 0, azi = 0, dist = 0;
  for (a->iterations = 1; a->iterations <= 60; a->iterations++) {
    if (a->psi_course - FK_PI <= a->omega * T_ROLL) {
      snprintf(err, errlen, "at %.17g m/s the roll-in and roll-out alone turn past the course "
               "to Paris", v);
      return -1;
    }
    build_turn(a);
    fk_mat3 R;
    if (fk_geo_enu_reverse(a->runway, a->start[JOIN], &lat, &lon, &h, &R) != FK_OK ||
        fk_geo_inverse(FK_GEO_GEODESIC, lat, lon, FK_PARIS_LAT, FK_PARIS_LON, &dist, &azi, NULL) !=
            FK_OK) {
      snprintf(err, errlen, "the course to Paris: %s", fk_geo_error());
      return -1;
    }
    fk_vec3 d = fk_mat3_mulv(R, fk_vec3_make(sin(azi * deg), cos(azi * deg), 0));
    double next = left_of_pi(atan2(d.y, d.x));
    double step = fabs(next - a->psi_course);
    a->psi_course = next;
    if (step <= 4e-16 * FK_PI) break; /* a few ulps of the angle */
  }
  build_turn(a);
  a->cruise_height = h;
  a->cruise_azimuth = azi;
  a->cruise_length = dist;
  if (fk_geo_path_create_direct(FK_GEO_GEODESIC, lat, lon, azi, dist, h, a->runway, &a->cruise) !=
      FK_OK) {
    snprintf(err, errlen, "the cruise: %s", fk_geo_error());
    return -1;
  }
  t = a->seg[JOIN].t0;
  a->t_end = t + dist / v;
  a->seg[JOIN] = (fk_aircraft_segment){"join", t, t + T_JOIN, nan, nan, nan};
  /* level at constant height: pitch 0 in the LOCAL frame (in F0 the
   * earth's curvature tilts it by the distance over the radius) */
  a->seg[CRUISE] = (fk_aircraft_segment){"cruise", t + T_JOIN, a->t_end, nan, 0, nan};
  a->start[CRUISE] = fk_aircraft_alpha(t + T_JOIN, a);
  return 0;
}

void fk_aircraft_path_free(fk_aircraft_path *a) {
  fk_geo_path_free(a->cruise);
  fk_geo_enu_free(a->runway);
  a->cruise = NULL;
  a->runway = NULL;
}
