/* Heading, pitch and roll (attitude.h) against closed forms.
 *
 * The frame of angles (psi, theta, phi), F3 = R_z(psi) R_y(theta) R_x(phi)
 * (moving zyx, (23.40)), multiplied out by hand, c = cos, s = sin:
 *   nose = (c psi c th, s psi c th, -s th)
 *   left = (c psi s th s phi - s psi c phi, s psi s th s phi + c psi c phi,
 *           c th s phi)
 *   up   = (c psi s th c phi + s psi s phi, s psi s th c phi - c psi s phi,
 *           c th c phi)
 * The chapter's aircraft (section 23.6): psi = 180 deg (runway 27L, due
 * west, compass 270), theta = -20 deg (climbing: nose = (-cos 20, 0,
 * sin 20), up and west), phi = -30 deg (banking left: the left wing, which
 * points south, dips: left.z = -cos 20 sin 30 < 0).
 *
 * The climbing banked turn: the helix (r cos wt, r sin wt, v sin(gam) t),
 * w = v cos(gam) / r, flown at speed v and climb angle gam. Its
 * acceleration is horizontal, (v cos gam)^2 / r towards the axis, normal to
 * T. With T = cos(gam) u + sin(gam) z (u the horizontal tangent) and the
 * unbanked up U0 = -sin(gam) u + cos(gam) z, z = sin(gam) T + cos(gam) U0,
 * so f_perp = (a / g) n + cos(gam) U0 (n the inward normal = the unbanked
 * left wing in a left turn). The bank for zero lateral force puts up along
 * f_perp; with up = cos(phi) U0 - sin(phi) n (R_x(phi) applied to the
 * frame [T, n, U0] after heading and pitch), tan(-phi) = (a / g) /
 * cos(gam) = v^2 cos(gam) / (r g). So r = v^2 cos(20 deg) / (g tan 30 deg)
 * gives phi = -30 deg, theta = -20 deg, and psi = w t + 90 deg (the
 * heading of the tangent of a counterclockwise circle).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "frenetkit/attitude.h"
#include "frenetkit/euler.h"
#include "frenetkit/frames.h"
#include "frenetkit/rider.h"
#include "frenetkit/rmf.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON
#define DEG (FK_PI / 180)

static void frame_of(double psi, double th, double phi, fk_vec3 *nose,
                     fk_vec3 *left, fk_vec3 *up) {
  double cp = cos(psi), sp = sin(psi), ct = cos(th), st = sin(th);
  double cf = cos(phi), sf = sin(phi);
  *nose = fk_vec3_make(cp * ct, sp * ct, -st);
  *left = fk_vec3_make(cp * st * sf - sp * cf, sp * st * sf + cp * cf, ct * sf);
  *up = fk_vec3_make(cp * st * cf + sp * sf, sp * st * cf - cp * sf, ct * cf);
}

/* a - b reduced to (-pi, pi]: angles that differ by 2 pi are equal. */
static double angle_diff(double a, double b) {
  double d = fmod(a - b, 2 * FK_PI);
  if (d > FK_PI) d -= 2 * FK_PI;
  if (d <= -FK_PI) d += 2 * FK_PI;
  return d;
}

static void test_aircraft(void) {
  puts("the aircraft of (23.40)");
  fk_vec3 nose, left, up;
  frame_of(180 * DEG, -20 * DEG, -30 * DEG, &nose, &left, &up);
  /* the hand-derived directions: west and up, south and down */
  CHECK(fk_vec3_dist(nose, fk_vec3_make(-cos(20 * DEG), 0, sin(20 * DEG))) < 1e-15);
  CHECK(left.y < -0.8 && left.z < 0);
  CHECK_NEAR(left.z, -cos(20 * DEG) * sin(30 * DEG), 4 * EPS);
  fk_attitude a;
  CHECK(fk_attitude_from_frame(nose, left, up, &a) == 0);
  /* the inputs are rounded to ~eps, the angles well-conditioned: 8 eps */
  CHECK_NEAR(angle_diff(a.psi, FK_PI), 0, 8 * EPS);
  CHECK_NEAR(a.theta, -20 * DEG, 8 * EPS);
  CHECK_NEAR(a.phi, -30 * DEG, 8 * EPS);
  CHECK(a.gimbal_lock == 0);
  /* the compass: 90 - 180 = -90 = 270 deg; to rounding of psi (~eps pi) */
  CHECK_NEAR(fk_attitude_compass_deg(a.psi), 270, 1e-12);
  CHECK_NEAR(fk_attitude_compass_deg(0), 90, 0);
  CHECK_NEAR(fk_attitude_compass_deg(FK_PI / 2), 0, 1e-13);
  CHECK_NEAR(fk_attitude_compass_deg(-FK_PI / 2), 180, 1e-13);
  CHECK(isnan(fk_attitude_compass_deg(NAN)));
}

static void test_random_round_trip(void) {
  puts("random attitudes round trip");
  fk_rng_seed(0xa77u);
  double worst = 0;
  for (int k = 0; k < 20000; k++) {
    double psi = fk_rng_uniform(-FK_PI, FK_PI);
    double th = fk_rng_uniform(-1.5, 1.5);
    double phi = fk_rng_uniform(-FK_PI, FK_PI);
    fk_vec3 nose, left, up;
    frame_of(psi, th, phi, &nose, &left, &up);
    fk_attitude a;
    int rc = fk_attitude_from_frame(nose, left, up, &a);
    /* euler.h: ~4 eps where well-conditioned; psi and phi carry
     * eps / cos(theta) near lock; the frame itself has ~4 eps: 32 eps /
     * cos(theta) covers both */
    double tol = 32 * EPS / cos(th);
    double e = fmax(fabs(angle_diff(a.psi, psi)),
                    fmax(fabs(a.theta - th), fabs(angle_diff(a.phi, phi))));
    if (rc != 0 || !(e <= tol)) {
      fprintf(stderr, "round trip (%.17g, %.17g, %.17g): rc %d err %.3g\n",
              psi, th, phi, rc, e);
      CHECK(0);
      break;
    }
    worst = fmax(worst, e * cos(th) / EPS);
  }
  printf("  worst |angle error| cos(theta) = %.2f eps\n", worst);
}

static void test_lock_and_bad_frames(void) {
  puts("gimbal lock and frames that are not rotations");
  /* nose straight up: theta = -90 deg, only psi - phi determined; with
   * left = north, up = nose x left = west */
  fk_vec3 nose = {0, 0, 1}, left = {0, 1, 0}, up = {-1, 0, 0};
  fk_attitude a;
  CHECK(fk_attitude_from_frame(nose, left, up, &a) == 1);
  CHECK(a.gimbal_lock == 1 && a.phi == 0);
  CHECK_NEAR(a.theta, -FK_PI / 2, 0);
  /* the canonical solution rebuilds the frame: with phi = 0, left =
   * (-sin psi, cos psi, 0) is north for psi = 0 */
  fk_vec3 n2, l2, u2;
  frame_of(a.psi, a.theta, a.phi, &n2, &l2, &u2);
  CHECK(fk_vec3_dist(l2, left) < 1e-15 && fk_vec3_dist(u2, up) < 1e-15);
  CHECK_NEAR(a.psi, 0, 4 * EPS);
  /* left-handed, not unit, NaN: refused with NaN angles */
  CHECK(fk_attitude_from_frame((fk_vec3){1, 0, 0}, (fk_vec3){0, 1, 0},
                               (fk_vec3){0, 0, -1}, &a) == -1);
  CHECK(isnan(a.psi) && isnan(a.theta) && isnan(a.phi));
  CHECK(fk_attitude_from_frame((fk_vec3){2, 0, 0}, (fk_vec3){0, 1, 0},
                               (fk_vec3){0, 0, 1}, &a) == -1);
  CHECK(fk_attitude_from_frame((fk_vec3){NAN, 0, 0}, (fk_vec3){0, 1, 0},
                               (fk_vec3){0, 0, 1}, &a) == -1);
  /* a frame 1e-10 off a rotation is accepted (below FK_ATTITUDE_ORTH_TOL) */
  CHECK(fk_attitude_from_frame((fk_vec3){1 + 1e-10, 0, 0}, (fk_vec3){0, 1, 0},
                               (fk_vec3){0, 0, 1}, &a) == 0);
  /* along: the bad frame is flagged 2, angles 0, the others filled in */
  fk_vec3 N[3] = {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  fk_vec3 L[3] = {{0, 1, 0}, {0, 1, 0}, {-1, 0, 0}};
  fk_vec3 U[3] = {{0, 0, 1}, {0, 0, -1}, {0, 0, 1}};
  double psi[3], th[3], phi[3];
  unsigned char lock[3];
  CHECK(fk_attitude_along(N, L, U, 3, psi, th, phi, lock) == FK_EDEGENERATE);
  CHECK(lock[0] == 0 && lock[1] == 2 && lock[2] == 0);
  CHECK(psi[1] == 0 && th[1] == 0 && phi[1] == 0);
  CHECK_NEAR(psi[2], FK_PI / 2, 4 * EPS);
  CHECK(fk_attitude_along(N, L, U, 0, psi, th, phi, lock) == FK_EINVAL);
  CHECK(fk_attitude_along(N, NULL, U, 3, psi, th, phi, lock) == FK_EINVAL);
  CHECK(fk_attitude_along(N, L, U, 1, NULL, NULL, NULL, NULL) == FK_OK);
}

typedef struct helix_ctx { double r, w, climb; } helix_ctx;

static fk_vec3 climbing_turn(double t, const void *ctx) {
  const helix_ctx *c = ctx;
  return fk_vec3_make(c->r * cos(c->w * t), c->r * sin(c->w * t), c->climb * t);
}

static void test_banked_climbing_turn(void) {
  puts("climbing banked turn: theta = -20 deg, phi = -30 deg");
  const double v = 60, gam = 20 * DEG, g = FK_STANDARD_GRAVITY;
  const double r = v * v * cos(gam) / (g * tan(30 * DEG));
  helix_ctx c = {r, v * cos(gam) / r, v * sin(gam)};
  const size_t n = 721;
  const double t1 = 2 * 2 * FK_PI / c.w; /* two turns */
  fk_frames f;
  CHECK(fk_frames_compute(climbing_turn, &c, 0, t1, n, 8, &f, NULL) == FK_OK);
  fk_vec3 *rmf = malloc(n * sizeof *rmf), *up = malloc(n * sizeof *up),
          *left = malloc(n * sizeof *left);
  double *gv = malloc(n * sizeof *gv), *ge = malloc(n * sizeof *ge);
  double *psi = malloc(n * sizeof *psi), *th = malloc(n * sizeof *th),
         *phi = malloc(n * sizeof *phi);
  unsigned char *lock = malloc(n);
  if (!rmf || !up || !left || !gv || !ge || !psi || !th || !phi || !lock) {
    CHECK(0);
  } else {
    CHECK(fk_rmf_compute(f.point, f.T, n, (fk_vec3){0, 0, 1}, rmf, NULL) == FK_OK);
    fk_rider_opts o = fk_rider_opts_default();
    o.timed = 1;
    fk_rider out = {0};
    out.up = up;
    out.left = left;
    out.g_vertical = gv;
    out.g_vertical_error = ge;
    CHECK(fk_rider_compute(&f, rmf, &o, &out, NULL) == FK_OK);
    CHECK(fk_attitude_along(f.T, left, up, n, psi, th, phi, lock) == FK_OK);
    /* Tolerance, per sample: theta = -asin(T_z) and psi = atan2(T_y, T_x)
     * move by |dT| / cos(theta); phi by the direction error of up,
     * |d f_perp| / |f_perp| (g_vertical_error / g_vertical), plus |dT|,
     * over cos(theta). |dT| ~ dk / kappa as rider.h estimates it. */
    double worst = 0;
    size_t at = 0;
    for (size_t i = 0; i < n; i++) {
      double dT = f.curvature_error[i] / f.curvature[i];
      double tol = (ge[i] / gv[i] + 2 * dT) / cos(gam) + 16 * EPS;
      double want_psi = c.w * f.t[i] + FK_PI / 2;
      double e = fmax(fabs(angle_diff(psi[i], want_psi)),
                      fmax(fabs(th[i] + gam), fabs(phi[i] + 30 * DEG)));
      if (!(e / tol <= worst)) {
        worst = e / tol;
        at = i;
      }
      if (lock[i] != 0) CHECK(lock[i] == 0);
    }
    printf("  worst |err|/tol %.3g at sample %zu (theta %.15f deg, phi %.15f deg)\n",
           worst, at, th[at] / DEG, phi[at] / DEG);
    CHECK(worst <= 1);
    /* the load factor of a 30 deg bank: g_vertical = cos(gam) / cos 30 */
    CHECK_NEAR(gv[n / 3], cos(gam) / cos(30 * DEG), ge[n / 3] + 1e-14);
  }
  free(rmf); free(up); free(left); free(gv); free(ge);
  free(psi); free(th); free(phi); free(lock);
  fk_frames_free(&f);
}

/* The wings-level frame of a climbing, turning nose: left horizontal,
 * nose x left = up, up above the horizon, and the attitude's roll 0 (to
 * rounding: a few eps); a vertical nose has none. */
static void test_wings_level(void) {
  puts("wings level");
  fk_rng_seed(20261222);
  for (int k = 0; k < 1000; k++) {
    const double a = fk_rng_uniform(-FK_PI, FK_PI), th = fk_rng_uniform(-1.5, 1.5);
    const fk_vec3 nose = fk_vec3_make(cos(th) * cos(a), cos(th) * sin(a), sin(th));
    fk_vec3 left, up;
    CHECK(fk_attitude_wings_level(nose, &left, &up) == 0);
    CHECK_NEAR(left.z, 0, 4 * DBL_EPSILON);
    CHECK(up.z > 0);
    CHECK_NEAR(fk_vec3_dist(fk_vec3_cross(nose, left), up), 0, 8 * DBL_EPSILON);
    fk_attitude at;
    CHECK(fk_attitude_from_frame(nose, left, up, &at) == 0);
    CHECK_NEAR(at.phi, 0, 16 * DBL_EPSILON);
    CHECK_NEAR(at.theta, -th, 16 * DBL_EPSILON); /* (23.40): a climb is theta < 0 */
  }
  fk_vec3 left, up;
  CHECK(fk_attitude_wings_level(fk_vec3_make(0, 0, -1), &left, &up) == -1);
  CHECK(fk_vec3_norm(left) == 0 && fk_vec3_norm(up) == 0);
}

int main(void) {
  test_wings_level();
  test_aircraft();
  test_random_round_trip();
  test_lock_and_bad_frames();
  test_banked_climbing_turn();
  return fk_check_failures();
}
