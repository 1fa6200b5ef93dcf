/* The rider's speed, time, frame and g-forces (rider.h) against closed
 * forms derived by hand. The tracks are analytic curves differentiated by
 * fk_frames_compute; the truths below use only the formulas, never the
 * program's output. Notation: g gravity, f = (a - g_vec) / g the specific
 * force in g, k2 = v^2 / (g R).
 *
 * Vertical loop (R sin th, 0, R (1 - cos th)), th from the bottom, T =
 * (cos th, 0, sin th), centre direction n_c = (-sin th, 0, cos th) = N:
 *   at constant speed v (timed), a = (v^2 / R) n_c, and z . n_c = cos th,
 *   z . T = sin th, so with up = n_c (the zero-lateral bank keeps it when
 *   k2 > 1, f_perp . n_c = k2 + cos th > 0):
 *     g_vertical = k2 + cos th (1 + k2 at the bottom, k2 - 1 at the top),
 *     g_lateral = 0, g_longitudinal = sin th (the drive holds v constant
 *     against gravity's component along T);
 *   in energy mode from v0 at the bottom, v^2 = v0^2 - 2 g R (1 - cos th)
 *     exactly, the normal part is unchanged, so g_vertical = v0^2/(g R) - 2
 *     + 3 cos th, and g_longitudinal = (dv/dt)/g + T_z = 0: gravity's
 *     component along T is exactly what accelerates the train;
 *     time(th) = integral_0^th R dphi / v(phi), by Simpson's rule here.
 * Horizontal circle (R cos wt, R sin wt, 0), a left turn at v = w R:
 *   f = k2 n_c + z is normal to T, the bank for zero lateral force puts up
 *   along it: up = (z + k2 n_c) / sqrt(1 + k2^2), tilted inward by
 *   atan(k2), which about T (forward) is the angle -atan(k2) from z
 *   (T x z points outward); g_vertical = sqrt(1 + k2^2), g_lateral = 0.
 *   With the track's up given as z (unbanked): g_vertical = 1, g_lateral =
 *   f . (z x T) = f . n_c = +k2 (the car pushes the rider inward, to his
 *   left).
 * Ballistic parabola z = -g x^2 / (2 u^2) (x = u t, z = -g t^2 / 2 in
 *   time): the free fall's own path, a = g_vec, f = 0: every component 0,
 *   so every sample possibly weightless (0 g within its bar) and none
 *   certainly (that would need g_vertical + bar < 0, rider.h).
 * Level straight (s, 0, 0):
 *   friction mu: d(v^2/2)/ds = -mu g (|f_perp| = 1), v^2 = v0^2 - 2 mu g s,
 *     t = (v0 - v) / (mu g); the train stops at s* = v0^2 / (2 mu g) at
 *     t* = v0 / (mu g); g_longitudinal = -mu, g_vertical = 1;
 *   drag k: dv/ds = -k v, v = v0 exp(-k s), t = (exp(k s) - 1) / (k v0).
 * Gaussian hill z = Hh exp(-x^2 / (2 w^2)), parameter x: with z', z'' the
 *   derivatives in x, the upward unit normal n = (-z', 0, 1)/sqrt(1+z'^2),
 *   signed curvature z'' / (1 + z'^2)^(3/2), so
 *     g_vertical = v^2 z'' / (g (1 + z'^2)^(3/2)) + 1 / sqrt(1 + z'^2),
 *   v^2 = v0^2 - 2 g (z - z0). Fast: negative at the crest (airtime) while
 *   up keeps up . z > 0. Slow: v^2 reaches 0 where z = z0 + v0^2 / (2 g),
 *   the stall.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/curve.h"
#include "frenetkit/diff.h"
#include "frenetkit/frames.h"
#include "frenetkit/frenet.h"
#include "frenetkit/rider.h"
#include "frenetkit/rmf.h"
#include "frenetkit/vec3.h"

#define G FK_STANDARD_GRAVITY
#define EPS DBL_EPSILON

/* ---- running a track ------------------------------------------------- */

typedef struct ride {
  fk_frames f;
  fk_vec3 *rmf;
  double *buf;
  fk_vec3 *vbuf;
  unsigned char *wl, *wp;
  fk_rider out;
  fk_rider_summary sum;
  fk_status st;
} ride;

static void ride_free(ride *r) {
  fk_frames_free(&r->f);
  free(r->rmf);
  free(r->buf);
  free(r->vbuf);
  free(r->wl);
  free(r->wp);
  memset(r, 0, sizeof *r);
}

/* Frames of alpha on [t0, t1] (order 8), the RMF from r0, and the rider
 * with every output array. */
static int ride_run(ride *r, fk_alpha_fn alpha, const void *ctx, double t0,
                    double t1, size_t n, fk_vec3 r0, const fk_rider_opts *o) {
  memset(r, 0, sizeof *r);
  fk_status st = fk_frames_compute(alpha, ctx, t0, t1, n, 8, &r->f, NULL);
  if (st != FK_OK && st != FK_EDEGENERATE) return 0;
  r->rmf = malloc(n * sizeof *r->rmf);
  r->buf = malloc(10 * n * sizeof *r->buf);
  r->vbuf = malloc(3 * n * sizeof *r->vbuf);
  r->wl = malloc(n);
  r->wp = malloc(n);
  if (!r->rmf || !r->buf || !r->vbuf || !r->wl || !r->wp) return 0;
  if (fk_rmf_compute(r->f.point, r->f.T, n, r0, r->rmf, NULL) != FK_OK)
    return 0;
  double *b = r->buf;
  r->out = (fk_rider){b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n,
                      b + 6 * n, b + 7 * n, b + 8 * n, r->vbuf,
                      r->vbuf + n, r->vbuf + 2 * n, b + 9 * n, r->wl, r->wp};
  r->st = fk_rider_compute(&r->f, r->rmf, o, &r->out, &r->sum);
  return 1;
}

/* The worst |got - want| / tol over a run, checked once per quantity so a
 * failure prints one line with its sample. */
typedef struct worst {
  double ratio, got, want, tol;
  size_t at;
} worst;

static void worst_add(worst *w, size_t i, double got, double want,
                      double tol) {
  double r = fabs(got - want) / tol;
  if (!(r <= w->ratio)) { /* NaN is worst */
    *w = (worst){isnan(r) ? INFINITY : r, got, want, tol, i};
  }
}

static void worst_check(const char *what, const worst *w) {
  printf("  %-34s worst |err|/tol %.3g at sample %zu\n", what, w->ratio,
         w->at);
  if (!(w->ratio <= 1)) {
    fprintf(stderr, "FAIL %s at sample %zu: got %.17g want %.17g tol %.3g\n",
            what, w->at, w->got, w->want, w->tol);
    CHECK(w->ratio <= 1);
  }
}

/* ---- curves ---------------------------------------------------------- */

typedef struct loop_ctx { double R, w; } loop_ctx;

/* The vertical loop in the x-z plane, th = w t from the bottom. */
static fk_vec3 loop_curve(double t, const void *ctx) {
  const loop_ctx *c = ctx;
  double th = c->w * t;
  return fk_vec3_make(c->R * sin(th), 0, c->R * (1 - cos(th)));
}

/* The horizontal circle, counterclockwise seen from above: a left turn. */
static fk_vec3 circle_curve(double t, const void *ctx) {
  const loop_ctx *c = ctx;
  double th = c->w * t;
  return fk_vec3_make(c->R * cos(th), c->R * sin(th), 0);
}

/* The ballistic parabola; p[0] = u, p[1] = 1 for time as parameter (x =
 * u t, z = -g t^2 / 2), 0 for x as parameter. */
static fk_vec3 parabola_curve(double t, const void *ctx) {
  const double *p = ctx;
  double x = p[1] != 0 ? p[0] * t : t;
  return fk_vec3_make(x, 0, -G * x * x / (2 * p[0] * p[0]));
}

static fk_vec3 line_curve(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t, 0, 0);
}

typedef struct hill_ctx { double H, w; } hill_ctx;

static double hill_z(const hill_ctx *c, double x, double *z1, double *z2) {
  double z = c->H * exp(-x * x / (2 * c->w * c->w)), w2 = c->w * c->w;
  if (z1) *z1 = -x / w2 * z;
  if (z2) *z2 = (x * x / (w2 * w2) - 1 / w2) * z;
  return z;
}

static fk_vec3 hill_curve(double t, const void *ctx) {
  return fk_vec3_make(t, 0, hill_z(ctx, t, NULL, NULL));
}

static const fk_vec3 ZUP = {0, 0, 1};

/* ---- the tests ------------------------------------------------------- */

/* Constant speed round a vertical loop: g_vertical = k2 + cos th. */
static void test_loop_timed(void) {
  puts("vertical loop, timed, constant speed");
  const double R = 10, v = sqrt(2 * G * R); /* k2 = 2 */
  const double k2 = v * v / (G * R);
  loop_ctx c = {R, v / R};
  fk_rider_opts o = fk_rider_opts_default();
  o.timed = 1;
  const size_t n = 1001;
  ride r;
  CHECK(ride_run(&r, loop_curve, &c, 0, 2 * FK_PI / c.w, n, ZUP, &o));
  CHECK(r.st == FK_OK);
  if (r.st != FK_OK) { ride_free(&r); return; }
  worst wv = {0}, wl = {0}, wt = {0}, wu = {0}, ws = {0};
  for (size_t i = 0; i < n; i++) {
    double th = c.w * r.f.t[i];
    /* rounding of the closed form and of th itself: a few eps of 1 + k2 */
    double rt = 8 * EPS * (1 + k2);
    worst_add(&wv, i, r.out.g_vertical[i], k2 + cos(th),
              r.out.g_vertical_error[i] + rt);
    worst_add(&wl, i, r.out.g_lateral[i], 0, r.out.g_lateral_error[i] + rt);
    worst_add(&wt, i, r.out.g_longitudinal[i], sin(th),
              r.out.g_longitudinal_error[i] + rt);
    /* up = n_c: a unit vector off by the direction error of f_perp,
     * |d f_perp| / |f_perp|, |f_perp| = k2 + cos th >= 1 */
    fk_vec3 nc = fk_vec3_make(-sin(th), 0, cos(th));
    worst_add(&wu, i, fk_vec3_dist(r.out.up[i], nc), 0,
              r.out.g_vertical_error[i] / (k2 + cos(th)) + rt);
    /* frenet.h's curvature bar contains 3 kappa dv / v: dv <= v dk/(3k) */
    worst_add(&ws, i, r.out.speed[i], v,
              v * r.f.curvature_error[i] / (3 * r.f.curvature[i]) + 4 * EPS * v);
  }
  worst_check("g_vertical = k2 + cos th", &wv);
  worst_check("g_lateral = 0", &wl);
  worst_check("g_longitudinal = sin th", &wt);
  worst_check("up = centre direction", &wu);
  worst_check("speed = v", &ws);
  CHECK_NEAR(r.out.g_vertical[0], 1 + k2, r.out.g_vertical_error[0] + 1e-15);
  CHECK_NEAR(r.out.g_vertical[500], k2 - 1, r.out.g_vertical_error[500] + 1e-15);
  /* g_vertical >= k2 - 1 = 1 with bars ~1e-9: certainly not weightless */
  CHECK(r.sum.weightless.certain == 0 && r.sum.weightless.possible == 0 && !r.sum.stalled);
  CHECK(r.sum.vertical_max.sample == 0 || r.sum.vertical_max.sample == n - 1);
  CHECK(r.sum.vertical_min.sample == 500);
  ride_free(&r);
}

/* Simpson's rule for the loop's time, integral_0^th R dphi / v(phi), with
 * m (even) panels: error ~ m^-4, 1e-12 relative at m = 20000. */
static double loop_time(double R, double v0, double th, int m) {
  double h = th / m, s = 0;
  for (int j = 0; j <= m; j++) {
    double ph = j * h, vv = sqrt(v0 * v0 - 2 * G * R * (1 - cos(ph)));
    s += (j == 0 || j == m ? 1 : (j % 2 ? 4 : 2)) * R / vv;
  }
  return s * h / 3;
}

/* The same loop in energy mode: v^2 = v0^2 - 2 g z exactly and
 * g_vertical = v0^2/(gR) - 2 + 3 cos th. */
static void test_loop_energy(void) {
  puts("vertical loop, energy mode from v0 at the bottom");
  const double R = 10, v0 = sqrt(6 * G * R); /* 7 g bottom, 1 g top */
  loop_ctx c = {R, 1};
  fk_rider_opts o = fk_rider_opts_default();
  o.v0 = v0;
  const size_t n = 1001;
  ride r;
  CHECK(ride_run(&r, loop_curve, &c, 0, 2 * FK_PI, n, ZUP, &o));
  CHECK(r.st == FK_OK);
  if (r.st != FK_OK) { ride_free(&r); return; }
  worst wv = {0}, wt = {0}, ws = {0}, wtime = {0};
  size_t over = 0;
  /* time: the interpolant of w = v^2/2 is off by <= h^2/8 |w''| = h^2 g /
   * (8 R) (w'' = -(g/R) cos(s/R)), and d(1/sqrt(2w))/dw = -(2w)^(-3/2), so
   * the time over a length L is off by <= L h^2 g / (8 R v_min^3), v_min^2
   * = v0^2 - 4 g R; plus Simpson's 1e-12 relative. */
  const double h = 2 * FK_PI * R / (double)(n - 1);
  const double vmin = sqrt(v0 * v0 - 4 * G * R);
  const double time_tol = 2 * FK_PI * R * h * h * G / (8 * R * vmin * vmin * vmin);
  for (size_t i = 0; i < n; i++) {
    double th = r.f.t[i], z = R * (1 - cos(th));
    double v2 = v0 * v0 - 2 * G * z, vv = sqrt(v2);
    double gv = v0 * v0 / (G * R) - 2 + 3 * cos(th);
    double rt = 8 * EPS * (1 + v2 / (G * R));
    worst_add(&wv, i, r.out.g_vertical[i], gv, r.out.g_vertical_error[i] + rt);
    worst_add(&wt, i, r.out.g_longitudinal[i], 0,
              r.out.g_longitudinal_error[i] + rt);
    /* v^2 from the sampled height: rounding of z (~2 eps R) and of the
     * sums (~4 eps v0^2), divided by 2 v for v */
    worst_add(&ws, i, r.out.speed[i], vv, (8 * EPS * G * R + 4 * EPS * v0 * v0) / vv);
    if (i % 50 == 0 && i > 0)
      worst_add(&wtime, i, r.out.time[i], loop_time(R, v0, th, 20000),
                time_tol + 1e-12 * r.out.time[i]);
    if (gv > FK_COMFORT_G_VERTICAL_MAX) over++;
  }
  worst_check("g_vertical = v0^2/gR - 2 + 3cos", &wv);
  worst_check("g_longitudinal = 0", &wt);
  worst_check("v^2 = v0^2 - 2 g z", &ws);
  worst_check("time = Simpson of R/v", &wtime);
  /* 7 g at the bottom is beyond the +5 g comfort limit: every sample with
   * 4 + 3 cos th > 5 (none is within its bar of 5 at this sampling), for
   * certain; nothing possibly */
  CHECK(r.sum.over_vertical_max.certain == over && over > 0);
  CHECK(r.sum.over_vertical_max.possible == 0);
  CHECK(r.sum.over_vertical_max.first_certain == 0);
  CHECK(r.sum.over_vertical_max.first_possible == n);
  CHECK_NEAR(r.sum.vertical_max.value, 7, r.sum.max_g_error + 1e-14);
  CHECK_NEAR(r.sum.vertical_min.value, 1, r.sum.max_g_error + 1e-14);
  CHECK(r.sum.vertical_min.sample == 500);
  CHECK_NEAR(r.sum.speed_max.value, v0, 1e-13 * v0);
  ride_free(&r);
}

/* The banked horizontal turn: bank -atan(k2), g_vertical sqrt(1 + k2^2). */
static void test_banked_circle(void) {
  puts("horizontal circle, banked for zero lateral force");
  const double R = 50, v = 20, k2 = v * v / (G * R);
  loop_ctx c = {R, v / R};
  fk_rider_opts o = fk_rider_opts_default();
  o.timed = 1;
  const size_t n = 501;
  ride r;
  CHECK(ride_run(&r, circle_curve, &c, 0, 2 * FK_PI / c.w, n, ZUP, &o));
  CHECK(r.st == FK_OK);
  if (r.st != FK_OK) { ride_free(&r); return; }
  worst wv = {0}, wl = {0}, wb = {0}, wu = {0};
  const double gtot = sqrt(1 + k2 * k2);
  for (size_t i = 0; i < n; i++) {
    double th = c.w * r.f.t[i];
    fk_vec3 nc = fk_vec3_make(-cos(th), -sin(th), 0);
    fk_vec3 up = fk_vec3_scale(fk_vec3_add(ZUP, fk_vec3_scale(nc, k2)), 1 / gtot);
    double e = r.out.g_vertical_error[i], rt = 8 * EPS * gtot;
    worst_add(&wv, i, r.out.g_vertical[i], gtot, e + rt);
    worst_add(&wl, i, r.out.g_lateral[i], 0, e + rt);
    /* an angle off by the direction error of f_perp, |d f| / |f| */
    worst_add(&wb, i, r.out.bank[i], -atan(k2), e / gtot + rt);
    worst_add(&wu, i, fk_vec3_dist(r.out.up[i], up), 0, e / gtot + rt);
  }
  worst_check("g_vertical = sqrt(1 + k2^2)", &wv);
  worst_check("g_lateral = 0", &wl);
  worst_check("bank = -atan(k2)", &wb);
  worst_check("up = (z + k2 n_c)/|.|", &wu);
  /* the frame is right-handed: T x left = up */
  fk_vec3 tl = fk_vec3_cross(r.f.T[7], r.out.left[7]);
  CHECK(fk_vec3_dist(tl, r.out.up[7]) < 1e-14);
  ride_free(&r);

  puts("horizontal circle, the track's up given as z (unbanked)");
  fk_vec3 *ups = malloc(n * sizeof *ups);
  CHECK(ups != NULL);
  if (!ups) return;
  fk_frames f;
  CHECK(fk_frames_compute(circle_curve, &c, 0, 2 * FK_PI / c.w, n, 8, &f,
                          NULL) == FK_OK);
  /* z plus a part along T: it must be removed, leaving up = z */
  for (size_t i = 0; i < n; i++)
    ups[i] = fk_vec3_add(ZUP, fk_vec3_scale(f.T[i], 0.3));
  o.up = ups;
  double *gv = malloc(n * sizeof *gv), *gl = malloc(n * sizeof *gl),
         *ge = malloc(n * sizeof *ge);
  fk_vec3 *upo = malloc(n * sizeof *upo);
  CHECK(gv && gl && ge && upo);
  if (gv && gl && ge && upo) {
    fk_rider out = {0};
    out.g_vertical = gv;
    out.g_lateral = gl;
    out.g_lateral_error = ge;
    out.up = upo;
    CHECK(fk_rider_compute(&f, NULL, &o, &out, NULL) == FK_OK);
    worst w1 = {0}, w2 = {0}, w3 = {0};
    for (size_t i = 0; i < n; i++) {
      /* up = z exactly up to the projection's rounding, T . z ~ 1e-16 */
      worst_add(&w1, i, fk_vec3_dist(upo[i], ZUP), 0, 1e-15);
      worst_add(&w2, i, gv[i], 1, ge[i] + 8 * EPS * gtot);
      worst_add(&w3, i, gl[i], k2, ge[i] + 8 * EPS * gtot);
    }
    worst_check("given up: up = z", &w1);
    worst_check("given up: g_vertical = 1", &w2);
    worst_check("given up: g_lateral = +k2 (left)", &w3);
    /* a bank needs the RMF to be measured from */
    out.bank = gv;
    CHECK(fk_rider_compute(&f, NULL, &o, &out, NULL) == FK_EINVAL);
    /* an up vector along T is refused and named */
    out.bank = NULL;
    ups[17] = f.T[17];
    fk_rider_summary s;
    CHECK(fk_rider_compute(&f, NULL, &o, &out, &s) == FK_EINVAL);
    CHECK(s.bad_sample == 17);
  }
  free(gv); free(gl); free(ge); free(upo); free(ups);
  fk_frames_free(&f);
}

/* Free fall along the ballistic parabola: nothing is felt. */
static void test_parabola(void) {
  for (int timed = 0; timed <= 1; timed++) {
    printf("ballistic parabola, %s\n", timed ? "timed" : "energy mode");
    const double u = 15, X = 30;
    double p[2] = {u, timed};
    fk_rider_opts o = fk_rider_opts_default();
    o.timed = timed;
    /* the free-fall speed at x = -X: (u, 0, g X / u) */
    o.v0 = sqrt(u * u + (G * X / u) * (G * X / u));
    const size_t n = 801;
    ride r;
    CHECK(ride_run(&r, parabola_curve, p, timed ? -X / u : -X,
                   timed ? X / u : X, n, ZUP, &o));
    CHECK(r.st == FK_OK);
    if (r.st != FK_OK) { ride_free(&r); continue; }
    worst wv = {0}, wl = {0}, wt = {0}, wsp = {0};
    for (size_t i = 0; i < n; i++) {
      worst_add(&wv, i, r.out.g_vertical[i], 0, r.out.g_vertical_error[i]);
      worst_add(&wl, i, r.out.g_lateral[i], 0, r.out.g_lateral_error[i]);
      worst_add(&wt, i, r.out.g_longitudinal[i], 0,
                r.out.g_longitudinal_error[i]);
      /* v^2 = u^2 + (g x / u)^2 along the free fall */
      double x = r.f.point[i].x, vv = sqrt(u * u + (G * x / u) * (G * x / u));
      double tol = timed ? vv * r.f.curvature_error[i] / (3 * r.f.curvature[i])
                         : 16 * EPS * o.v0 * o.v0 / vv;
      worst_add(&wsp, i, r.out.speed[i], vv, tol + 4 * EPS * vv);
    }
    worst_check("g_vertical = 0", &wv);
    worst_check("g_lateral = 0", &wl);
    worst_check("g_longitudinal = 0", &wt);
    worst_check("free-fall speed", &wsp);
    CHECK(r.sum.weightless.certain == 0 && r.sum.weightless.possible == n);
    size_t flagged = 0;
    for (size_t i = 0; i < n; i++) flagged += r.out.weightless[i] + !r.out.weightless_possible[i];
    CHECK(flagged == 0);
    /* the bank kept from the first sample: up closest to +z there */
    CHECK(r.out.up[0].z > 0);
    ride_free(&r);
  }
}

/* Level straight track: friction (with a stall) and drag. */
static void test_level_friction_drag(void) {
  puts("level straight track, rolling friction");
  const double mu = 0.05, L = 100;
  const size_t n = 1001; /* s_i = i / 10 m */
  fk_rider_opts o = fk_rider_opts_default();
  o.friction = mu;
  o.v0 = 10; /* stops after v0^2 / (2 mu g) = 102 m > L */
  ride r;
  CHECK(ride_run(&r, line_curve, NULL, 0, L, n, ZUP, &o));
  CHECK(r.st == FK_OK && !r.sum.stalled);
  if (r.st == FK_OK) {
    worst ws = {0}, wt = {0}, wg = {0}, wv = {0};
    for (size_t i = 0; i < n; i++) {
      double s = r.f.t[i], v2 = o.v0 * o.v0 - 2 * mu * G * s, vv = sqrt(v2);
      /* the integrand mu g is constant, so the trapezoid is exact: only
       * rounding, ~4 eps per step in D, over n steps, relative to v0^2 */
      worst_add(&ws, i, r.out.speed[i], vv, 8 * (double)n * EPS * o.v0 * o.v0 / vv);
      /* constant deceleration: 2 h / (v_i + v_{i+1}) is exact; the speeds'
       * rounding, relative 8 n eps v0^2 / v^2, carries into the time */
      worst_add(&wt, i, r.out.time[i], (o.v0 - vv) / (mu * G),
                16 * (double)n * EPS * o.v0 * o.v0 / v2 * r.out.time[i] + 1e-15);
      worst_add(&wg, i, r.out.g_longitudinal[i], -mu, 1e-14);
      worst_add(&wv, i, r.out.g_vertical[i], 1, 1e-14);
    }
    worst_check("v^2 = v0^2 - 2 mu g s", &ws);
    worst_check("t = (v0 - v) / (mu g)", &wt);
    worst_check("g_longitudinal = -mu", &wg);
    worst_check("g_vertical = 1", &wv);
  }
  ride_free(&r);

  puts("level straight track, friction, stall");
  o.v0 = 8; /* stops at s* = 64 / (2 mu g) = 65.26 m */
  CHECK(ride_run(&r, line_curve, NULL, 0, L, n, ZUP, &o));
  CHECK(r.st == FK_OK && r.sum.stalled);
  if (r.st == FK_OK && r.sum.stalled) {
    const double sstar = o.v0 * o.v0 / (2 * mu * G), tstar = o.v0 / (mu * G);
    CHECK(r.sum.stall_sample == (size_t)ceil(sstar * 10));
    CHECK_NEAR(r.sum.stall_arclength, sstar, 1e-11 * sstar);
    CHECK_NEAR(r.sum.stall_time, tstar, 1e-10 * tstar);
    CHECK_NEAR(r.sum.duration, tstar, 1e-10 * tstar);
    size_t k = r.sum.stall_sample;
    CHECK(r.out.speed[k] == 0 && r.out.speed[n - 1] == 0);
    CHECK(r.out.time[n - 1] == r.sum.stall_time);
    /* standing still: 1 g straight down into the seat, nothing else */
    CHECK_NEAR(r.out.g_vertical[n - 1], 1, 1e-15);
    CHECK_NEAR(r.out.g_longitudinal[n - 1], 0, 1e-15);
    /* the summary covers only what the train reached */
    CHECK(r.sum.speed_max.value == o.v0 && r.sum.speed_max.sample == 0);
    CHECK_NEAR(r.sum.longitudinal_min.value, -mu, 1e-14);
  }
  ride_free(&r);

  puts("level straight track, drag");
  const double k = 0.005, L2 = 200;
  const size_t n2 = 1001; /* h = 0.2 m */
  o = fk_rider_opts_default();
  o.drag = k;
  o.v0 = 30;
  CHECK(ride_run(&r, line_curve, NULL, 0, L2, n2, ZUP, &o));
  CHECK(r.st == FK_OK && !r.sum.stalled);
  if (r.st == FK_OK) {
    /* The trapezoid on w' = -2 k w multiplies w per step by (1 - kh) /
     * (1 + kh) = exp(-z + z^3/12 + O(z^5)), z = 2 k h: after length s,
     * w is off by the factor exp(2 k s (2 k h)^2 / 12), v by half of that
     * in relative terms: 2 k s (2 k h)^2 / 24. The time step 2h / (v_i +
     * v_{i+1}) against the exact (e^x - 1)/(k v_i), x = k h: 1 + tanh(x/2)
     * versus (e^x - 1)/x, relative x^2 / 6 per step, so of the total; plus
     * the speeds' relative error. Both with a factor 1.5 for the next
     * terms of the series. */
    const double h = L2 / (double)(n2 - 1), z = 2 * k * h;
    worst ws = {0}, wt = {0}, wg = {0};
    for (size_t i = 0; i < n2; i++) {
      double s = r.f.t[i], vv = o.v0 * exp(-k * s);
      double relv = 1.5 * 2 * k * s * z * z / 24 + 8 * (double)n2 * EPS;
      worst_add(&ws, i, r.out.speed[i], vv, relv * vv);
      double tt = (exp(k * s) - 1) / (k * o.v0);
      worst_add(&wt, i, r.out.time[i], tt,
                (1.5 * (k * h) * (k * h) / 6 + relv) * tt + 1e-15);
      /* f . T = -k v^2 / g */
      worst_add(&wg, i, r.out.g_longitudinal[i], -k * vv * vv / G,
                2 * relv * k * vv * vv / G + 1e-15);
    }
    worst_check("v = v0 exp(-k s)", &ws);
    worst_check("t = (e^{ks} - 1)/(k v0)", &wt);
    worst_check("g_longitudinal = -k v^2 / g", &wg);
  }
  ride_free(&r);

  puts("level straight track, chain lift then friction");
  o = fk_rider_opts_default();
  o.friction = mu;
  o.v0 = 10;
  o.lift_end = 301; /* held at v0 up to s = 30 m, released there */
  CHECK(ride_run(&r, line_curve, NULL, 0, L, n, ZUP, &o));
  CHECK(r.st == FK_OK && !r.sum.stalled);
  if (r.st == FK_OK) {
    worst ws = {0}, wt = {0};
    for (size_t i = 0; i < n; i++) {
      double s = r.f.t[i], sr = 30.0;
      double vv = s <= sr ? o.v0 : sqrt(o.v0 * o.v0 - 2 * mu * G * (s - sr));
      double tt = s <= sr ? s / o.v0 : sr / o.v0 + (o.v0 - vv) / (mu * G);
      worst_add(&ws, i, r.out.speed[i], vv, 8 * (double)n * EPS * o.v0 * o.v0 / vv);
      /* as for friction alone: exact steps, the speeds' rounding */
      worst_add(&wt, i, r.out.time[i], tt,
                16 * (double)n * EPS * o.v0 * o.v0 / (vv * vv) * tt + 1e-15);
      if (i < 300) CHECK(r.out.g_longitudinal[i] == 0);
    }
    worst_check("lift: v = v0, then friction", &ws);
    worst_check("lift: time", &wt);
  }
  ride_free(&r);
}

/* The Gaussian hill: slow (stall), fast (airtime, rider upright). */
static void test_hill(void) {
  hill_ctx c = {10, 10};
  const double X = 40;
  const size_t n = 1601;
  for (int fast = 0; fast <= 1; fast++) {
    printf("hill of %g m, %s\n", c.H, fast ? "taken fast" : "too high");
    fk_rider_opts o = fk_rider_opts_default();
    o.v0 = fast ? 20 : 12;
    ride r;
    CHECK(ride_run(&r, hill_curve, &c, -X, X, n, ZUP, &o));
    CHECK(r.st == FK_OK);
    if (r.st != FK_OK) { ride_free(&r); continue; }
    const double z0 = hill_z(&c, -X, NULL, NULL);
    size_t stall = n; /* the first sample above z0 + v0^2 / (2 g) */
    for (size_t i = 0; i < n && stall == n; i++)
      if (hill_z(&c, r.f.t[i], NULL, NULL) - z0 >= o.v0 * o.v0 / (2 * G))
        stall = i;
    CHECK(r.sum.stalled == !fast);
    CHECK(r.sum.stall_sample == stall);
    worst wv = {0};
    double upz = 1, gmin = INFINITY;
    for (size_t i = 0; i < stall; i++) {
      double z1, z2, z = hill_z(&c, r.f.t[i], &z1, &z2);
      double v2 = o.v0 * o.v0 - 2 * G * (z - z0), q = 1 + z1 * z1;
      double gv = v2 * z2 / (G * q * sqrt(q)) + 1 / sqrt(q);
      gmin = fmin(gmin, gv);
      /* the rider's bar, the T error it leaves out (slow near the stall,
       * where v^2 kappa is small, that is the larger part), rounding */
      worst_add(&wv, i, r.out.g_vertical[i], gv,
                r.out.g_vertical_error[i] + 2 * r.f.tangent_error[i] +
                    8 * EPS * (1 + v2 * fabs(z2) / G));
      upz = fmin(upz, r.out.up[i].z);
    }
    worst_check("g_vertical over the hill", &wv);
    CHECK(upz > 0.5); /* the slope is at most 31 deg: up.z >= cos 31 deg */
    if (fast) {
      /* crest: z' = 0, z'' = -H / w^2 */
      double v2 = o.v0 * o.v0 - 2 * G * (c.H - z0);
      double crest = 1 - v2 * c.H / (c.w * c.w * G);
      size_t mid = n / 2;
      CHECK(crest < 0);
      CHECK_NEAR(r.out.g_vertical[mid], crest,
                 r.out.g_vertical_error[mid] + 1e-14);
      CHECK_NEAR(r.sum.vertical_min.value, gmin, r.sum.max_g_error + 1e-14);
      printf("  crest %.6f g (closed form %.6f)\n", r.out.g_vertical[mid], crest);
    } else {
      CHECK(r.out.speed[stall] == 0 && r.out.speed[n - 1] == 0);
      CHECK(r.sum.stall_time > r.out.time[stall - 1]);
      CHECK(r.out.time[n - 1] == r.sum.stall_time);
    }
    ride_free(&r);
  }
}

/* The heartline on a vertical loop: the heart at H along up = n_c, i.e.
 * on the circle of radius R - H about the same centre, at the same angle.
 * Timed (constant track speed v): the heart moves at v (R - H) / R, its
 * acceleration (v / R)^2 (R - H) towards the centre, so g_vertical =
 * (v/R)^2 (R - H) / g + cos th, g_longitudinal = sin th, g_lateral = 0.
 * Energy mode: the angle th(time) is the track's, dth/dtime = v / R with
 * v^2 = v0^2 - 2 g R (1 - cos th); the heart's acceleration is (R - H)
 * times the track point's angular terms: centripetal (v/R)^2 (R - H),
 * tangential (R - H) d^2th/dtime^2 = (R - H) (dv/dtime) / R = -(R - H)
 * g sin th / R. So g_vertical = (v/R)^2 (R - H)/g + cos th and
 * g_longitudinal = sin th (1 - (R - H) / R) = sin th H / R. */
static void test_heartline(void) {
  const double R = 10, H = 1.2;
  for (int timed = 1; timed >= 0; timed--) {
    printf("heartline %.1f m on the vertical loop, %s\n", H,
           timed ? "timed" : "energy mode");
    const double v = sqrt(2 * G * R), v0 = sqrt(6 * G * R);
    loop_ctx c = {R, timed ? v / R : 1};
    fk_rider_opts o = fk_rider_opts_default();
    o.timed = timed;
    o.v0 = v0;
    o.heartline = H;
    const size_t n = 1001;
    ride r;
    CHECK(ride_run(&r, loop_curve, &c, 0, 2 * FK_PI / c.w, n, ZUP, &o));
    CHECK(r.st == FK_OK);
    if (r.st != FK_OK) { ride_free(&r); continue; }
    worst wv = {0}, wl = {0}, wt = {0};
    for (size_t i = 0; i < n; i++) {
      double th = c.w * r.f.t[i];
      double vv = timed ? v : sqrt(v0 * v0 - 2 * G * R * (1 - cos(th)));
      double gv = (vv / R) * (vv / R) * (R - H) / G + cos(th);
      double gt = timed ? sin(th) : sin(th) * H / R;
      double rt = 8 * EPS * (1 + vv * vv / (G * R));
      worst_add(&wv, i, r.out.g_vertical[i], gv, r.out.g_vertical_error[i] + rt);
      worst_add(&wl, i, r.out.g_lateral[i], 0, r.out.g_lateral_error[i] + rt);
      worst_add(&wt, i, r.out.g_longitudinal[i], gt,
                r.out.g_longitudinal_error[i] + rt);
    }
    worst_check("heart g_vertical", &wv);
    worst_check("heart g_lateral = 0", &wl);
    worst_check("heart g_longitudinal", &wt);
    ride_free(&r);
  }
}

/* ---- the sample coaster (curves/space/coaster.c) ----------------------------
 * Its formula with hand-written derivatives, for the defaults H = 40,
 * R = 12, C = 4, D = 4 (the replica is checked against the catalog's alpha
 * first, so a change there cannot pass unnoticed):
 *   z_b = 1 + sum_k ds_k w_k sp((t - t_k)/w_k), sp(x) = log(1 + e^x):
 *     z_b' = sum ds_k sig(x_k), z_b'' = sum ds_k sig (1 - sig) / w_k;
 *   S(u) = 1/(1 + e^a), a = 1/u - 1/(1-u): S_u = S (1-S) q, q = 1/u^2 +
 *     1/(1-u)^2, S_uu = (1 - 2S) S_u q + S (1-S) q', q' = -2/u^3 +
 *     2/(1-u)^3; theta = 2 pi S((t - La)/Lw), phi likewise;
 *   x = t + R sin th, y = D S_loop + C sin ph,
 *   z = z_b + R (1 - cos th) + C (1 - cos ph), differentiated termwise.
 * With a chain lift at v0 to the crest sample c (the highest), frictionless:
 *   v^2 = v0^2 + 2 g (z_c - z) after it (so at the bottom of the drop
 *   sqrt(v0^2 + 2 g drop)), v = v0 on the lift; the specific force's normal
 *   part is f_perp = v^2 kN / g + z - T_z T with T = alpha'/|alpha'|,
 *   kN = (alpha'' - (alpha'' . T) T) / |alpha'|^2, and with the bank for
 *   zero lateral force |g_vertical| = |f_perp|, g_lateral = 0; at the loop's
 *   top (T horizontal, kN vertical downwards) g_vertical = v^2 k / g - 1.
 */
#define TAN30 0.57735026918962576
#define TAN60 1.7320508075688772

typedef struct coaster_layout {
  double tk[3], dk[3], wk[3], la, lw, ca, cw;
} coaster_layout;

static coaster_layout coaster_defaults(void) {
  const double H = 40, W = 6, lift = 20;
  const double crest = lift + H / TAN30 + W * log(3) +
                       (TAN30 + TAN60) * W * log(4.0 / 3) / TAN30;
  const double foot = crest + (crest - lift) * TAN30 / TAN60;
  coaster_layout L = {{lift, crest, foot},
                      {TAN30, -(TAN30 + TAN60), TAN60},
                      {3, 6, 7},
                      foot + 25, 3.5 * 12, 0, 30 * 4};
  L.ca = L.la + L.lw + 30;
  return L;
}

/* S and its first two derivatives in t, for the window [a, a + l]. */
static void step3(double t, double a, double l, double s[3]) {
  double u = (t - a) / l;
  if (u <= 0 || u >= 1) {
    s[0] = u <= 0 ? 0 : 1;
    s[1] = s[2] = 0;
    return;
  }
  double e = 1 / u - 1 / (1 - u), S = e > 700 ? 0 : 1 / (1 + exp(e));
  double q = 1 / (u * u) + 1 / ((1 - u) * (1 - u));
  double dq = -2 / (u * u * u) + 2 / ((1 - u) * (1 - u) * (1 - u));
  double su = S * (1 - S) * q, suu = (1 - 2 * S) * su * q + S * (1 - S) * dq;
  s[0] = S;
  s[1] = su / l;
  s[2] = suu / (l * l);
}

static void coaster_jet(const coaster_layout *L, double t, fk_vec3 d[3]) {
  const double R = 12, C = 4, D = 4;
  double zb = 1, zb1 = 0, zb2 = 0;
  for (int k = 0; k < 3; k++) {
    double x = (t - L->tk[k]) / L->wk[k], sg = 1 / (1 + exp(-x));
    zb += L->dk[k] * L->wk[k] * (fmax(x, 0) + log1p(exp(-fabs(x))));
    zb1 += L->dk[k] * sg;
    zb2 += L->dk[k] * sg * (1 - sg) / L->wk[k];
  }
  double sl[3], sc[3];
  step3(t, L->la, L->lw, sl);
  step3(t, L->ca, L->cw, sc);
  double th = 2 * FK_PI * sl[0], th1 = 2 * FK_PI * sl[1], th2 = 2 * FK_PI * sl[2];
  double ph = 2 * FK_PI * sc[0], ph1 = 2 * FK_PI * sc[1], ph2 = 2 * FK_PI * sc[2];
  d[0] = fk_vec3_make(t + R * sin(th), D * sl[0] + C * sin(ph),
                      zb + R * (1 - cos(th)) + C * (1 - cos(ph)));
  d[1] = fk_vec3_make(1 + R * cos(th) * th1, D * sl[1] + C * cos(ph) * ph1,
                      zb1 + R * sin(th) * th1 + C * sin(ph) * ph1);
  d[2] = fk_vec3_make(-R * sin(th) * th1 * th1 + R * cos(th) * th2,
                      D * sl[2] - C * sin(ph) * ph1 * ph1 + C * cos(ph) * ph2,
                      zb2 + R * (cos(th) * th1 * th1 + sin(th) * th2) +
                          C * (cos(ph) * ph1 * ph1 + sin(ph) * ph2));
}

static void test_coaster(void) {
  puts("the sample coaster: chain lift to the crest, frictionless");
  const fk_curve *c = fk_catalog_find("coaster");
  CHECK(c != NULL);
  if (!c) return;
  double p[FK_CURVE_MAX_PARAMS];
  fk_curve_default_params(c, p);
  const coaster_layout L = coaster_defaults();
  const size_t n = 2000;
  fk_frames f;
  fk_status st = fk_frames_compute(c->alpha, p, c->t0, c->t1, n, 8, &f, NULL);
  CHECK(st == FK_OK);
  if (st != FK_OK) return;
  /* the replica is the catalog's curve: both are sums of a few terms of
   * size <= 60 m, rounded to ~1e-14 m each */
  worst wr = {0};
  size_t crest = 0;
  for (size_t i = 0; i < n; i++) {
    fk_vec3 d[3];
    coaster_jet(&L, f.t[i], d);
    worst_add(&wr, i, fk_vec3_dist(d[0], f.point[i]), 0, 1e-12);
    if (f.point[i].z > f.point[crest].z) crest = i;
  }
  worst_check("replica = catalog coaster", &wr);
  fk_vec3 *rmf = malloc(n * sizeof *rmf);
  double *buf = malloc(6 * n * sizeof *buf);
  fk_vec3 *up = malloc(n * sizeof *up);
  CHECK(rmf && buf && up);
  if (rmf && buf && up) {
    CHECK(fk_rmf_compute(f.point, f.T, n, ZUP, rmf, NULL) == FK_OK);
    fk_rider out = {0};
    out.speed = buf;
    out.g_vertical = buf + n;
    out.g_lateral = buf + 2 * n;
    out.g_longitudinal = buf + 3 * n;
    out.g_vertical_error = buf + 4 * n;
    out.time = buf + 5 * n;
    out.up = up;
    fk_rider_opts o = fk_rider_opts_default();
    o.v0 = 3;
    o.lift_end = crest + 1;
    fk_rider_summary s;
    CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_OK);
    CHECK(!s.stalled);
    const double zc = f.point[crest].z, v0 = o.v0;
    worst wv = {0}, wl = {0}, ws = {0};
    size_t bottom = crest, top = n;
    for (size_t i = 0; i < n; i++) {
      fk_vec3 d[3], T;
      coaster_jet(&L, f.t[i], d);
      double sp = fk_vec3_norm(d[1]);
      fk_vec3_unit(d[1], &T);
      fk_vec3 kn = fk_vec3_scale(
          fk_vec3_sub(d[2], fk_vec3_scale(T, fk_vec3_dot(d[2], T))), 1 / (sp * sp));
      double v2 = i <= crest ? v0 * v0 : v0 * v0 + 2 * G * (zc - d[0].z);
      fk_vec3 fp = fk_vec3_add(fk_vec3_scale(kn, v2 / G),
                               fk_vec3_sub(ZUP, fk_vec3_scale(T, T.z)));
      double fpn = fk_vec3_norm(fp), e = out.g_vertical_error[i];
      double rt = 16 * EPS * (1 + v2 * fk_vec3_norm(kn) / G);
      worst_add(&wv, i, fabs(out.g_vertical[i]), fpn, e + rt);
      worst_add(&wl, i, out.g_lateral[i], 0, e + rt);
      /* v^2 from heights: the replica's agree to 1e-12 m (checked above),
       * 2 g 1e-12 in v^2, plus the rounding of the sums, 8 eps of the
       * largest term; over 2 v for v */
      worst_add(&ws, i, out.speed[i], sqrt(v2),
                (2 * G * 1e-12 + 8 * EPS * (v0 * v0 + 2 * G * zc)) / (2 * sqrt(v2)));
      if (i > crest && f.t[i] < L.la && f.point[i].z < f.point[bottom].z) bottom = i;
      if (f.t[i] > L.la && f.t[i] < L.la + L.lw &&
          (top == n || f.point[i].z > f.point[top].z))
        top = i;
    }
    worst_check("|g_vertical| = |f_perp| by hand", &wv);
    worst_check("g_lateral = 0", &wl);
    worst_check("v^2 = v0^2 + 2 g (z_crest - z)", &ws);
    double vb = sqrt(v0 * v0 + 2 * G * (zc - f.point[bottom].z));
    CHECK_NEAR(out.speed[bottom], vb, 1e-12 * vb);
    CHECK(top < n);
    if (top == n) top = 0;
    /* the loop's top, by hand: kappa = |alpha' x alpha''| / |alpha'|^3 */
    fk_vec3 d[3];
    coaster_jet(&L, f.t[top], d);
    double sp = fk_vec3_norm(d[1]);
    double kap = fk_vec3_norm(fk_vec3_cross(d[1], d[2])) / (sp * sp * sp);
    double vt2 = v0 * v0 + 2 * G * (zc - d[0].z);
    double gtop = vt2 * kap / G - 1;
    /* the top sample is within half a sample of theta = pi, where T is
     * horizontal: T_z there is ~ the step in theta, ~0.02, so the formula
     * v^2 k / g - 1 (for T exactly horizontal) holds to ~T_z^2 / 2 */
    double Tz = d[1].z / sp;
    CHECK_NEAR(out.g_vertical[top], gtop, out.g_vertical_error[top] + Tz * Tz);
    CHECK(out.up[top].z < -0.99); /* the rider is upside down, upright */
    printf("  crest z %.3f m at t %.2f; bottom of the drop z %.3f m: v = %.3f m/s "
           "(sqrt(v0^2 + 2 g drop) = %.3f)\n",
           zc, f.t[crest], f.point[bottom].z, out.speed[bottom], vb);
    printf("  loop top z %.3f m: v = %.3f m/s, kappa %.5f 1/m (radius %.2f m), "
           "g_vertical %.4f (by hand %.4f)\n",
           d[0].z, out.speed[top], kap, 1 / kap, out.g_vertical[top], gtop);
    printf("  g_vertical %.3f .. %.3f (samples %zu, %zu), |g_lateral| <= %.2g, "
           "g_longitudinal %.3f .. %.3f, vmax %.2f m/s, %.1f s\n",
           s.vertical_min.value, s.vertical_max.value, s.vertical_min.sample,
           s.vertical_max.sample, fmax(fabs(s.lateral_min.value), fabs(s.lateral_max.value)),
           s.longitudinal_min.value, s.longitudinal_max.value, s.speed_max.value, s.duration);
    /* the defaults stay inside the indicative comfort limits (the closed
     * form above): no sample may be beyond them for certain */
    CHECK(s.over_vertical_max.certain == 0 && s.under_vertical_min.certain == 0 &&
          s.beyond_lateral.certain == 0 && s.weightless.certain == 0);
  }
  free(rmf);
  free(buf);
  free(up);
  fk_frames_free(&f);
}

/* Bad arguments are refused, each with its status. */
/* Given tangents (rider.h): on the vertical loop at constant v0 (energy,
 * held by a lift over the whole run so dv/dt = 0), g_longitudinal = T_z of
 * the tangents used. The exact tangents give what the fitted ones give;
 * tangents pitched by d = 1e-3 rad give g_longitudinal = sin(th + d) with
 * the bar front_error, and disagree with the fit at every sample where
 * front_error < d (|front - T| = 2 sin(d/2) = d to 4e-8 relative). */
static void test_given_front(void) {
  puts("given tangents");
  loop_ctx c = {10, 1};
  const size_t n = 201;
  const double d = 1e-3;
  ride a, b;
  fk_rider_opts o = fk_rider_opts_default();
  o.v0 = 5;
  o.lift_end = n;
  CHECK(ride_run(&a, loop_curve, &c, 0, 2, n, ZUP, &o) && a.st == FK_OK);
  fk_vec3 *front = malloc(n * sizeof *front);
  CHECK(front != NULL);
  if (!front || a.st != FK_OK) { free(front); ride_free(&a); return; }
  for (size_t i = 0; i < n; i++) {
    const double th = c.w * a.f.t[i] + d; /* loop_curve's T is (cos, 0, sin) */
    front[i] = fk_vec3_make(3 * cos(th), 0, 3 * sin(th)); /* not unit: normalised */
  }
  o.front = front;
  o.front_error = 1e-9;
  CHECK(ride_run(&b, loop_curve, &c, 0, 2, n, ZUP, &o) && b.st == FK_OK);
  worst w = {0};
  for (size_t i = 0; i < n && b.st == FK_OK; i++) {
    const double want = sin(c.w * a.f.t[i] + d);
    worst_add(&w, i, b.out.g_longitudinal[i], want, 8 * EPS);
    CHECK(b.out.g_longitudinal_error[i] <= 1e-9 + 1e-14);
    CHECK(fabs(a.out.g_longitudinal[i] - sin(c.w * a.f.t[i])) <=
          a.out.g_longitudinal_error[i]);
  }
  worst_check("g_longitudinal = the given tangent's T_z", &w);
  size_t first = 0;
  CHECK(fk_rider_front_disagreements(&a.f, front, 1e-4, &first) == n && first == 0);
  CHECK(fk_rider_front_disagreements(&a.f, front, 1e-2, &first) == 0 && first == n);
  CHECK(fk_rider_front_disagreements(&a.f, NULL, 1e-2, &first) == 0);
  ride_free(&b);
  /* bad given tangents: a bar that is not one, a vector with no direction */
  fk_rider_opts e = o;
  e.front_error = -1;
  CHECK(fk_rider_compute(&a.f, a.rmf, &e, &a.out, &a.sum) == FK_EINVAL);
  e.front_error = NAN;
  CHECK(fk_rider_compute(&a.f, a.rmf, &e, &a.out, &a.sum) == FK_EINVAL);
  e.front_error = 0;
  front[7] = fk_vec3_make(0, 0, 0);
  CHECK(fk_rider_compute(&a.f, a.rmf, &e, &a.out, &a.sum) == FK_ENONFINITE);
  CHECK(a.sum.bad_sample == 7);
  free(front);
  ride_free(&a);
}

static void test_errors(void) {
  puts("argument checks");
  loop_ctx c = {10, 1};
  fk_frames f;
  const size_t n = 101;
  CHECK(fk_frames_compute(loop_curve, &c, 0, 1, n, 8, &f, NULL) == FK_OK);
  fk_vec3 *rmf = malloc(n * sizeof *rmf);
  double *sp = malloc(n * sizeof *sp);
  CHECK(rmf && sp);
  if (!rmf || !sp) { free(rmf); free(sp); fk_frames_free(&f); return; }
  CHECK(fk_rmf_compute(f.point, f.T, n, ZUP, rmf, NULL) == FK_OK);
  fk_rider out = {0};
  out.speed = sp;
  fk_rider_opts o = fk_rider_opts_default();
  o.v0 = 20;
  CHECK(fk_rider_compute(&f, rmf, &o, &out, NULL) == FK_OK);
  CHECK(fk_rider_compute(NULL, rmf, &o, &out, NULL) == FK_EINVAL);
  CHECK(fk_rider_compute(&f, rmf, NULL, &out, NULL) == FK_EINVAL);
  CHECK(fk_rider_compute(&f, rmf, &o, NULL, NULL) == FK_EINVAL);
  CHECK(fk_rider_compute(&f, NULL, &o, &out, NULL) == FK_EINVAL);
  fk_rider_opts b;
  b = o; b.gravity = 0;         CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.gravity = NAN;       CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.v0 = -1;             CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.friction = -0.1;     CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.drag = INFINITY;     CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.heartline = NAN;     CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.lift_end = n + 1;    CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.lift_end = 5; b.v0 = 0; CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.timed = 1; b.friction = 0.01; CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  b = o; b.timed = 1; b.lift_end = 3;    CHECK(fk_rider_compute(&f, rmf, &b, &out, NULL) == FK_EINVAL);
  /* a sample without a tangent (a stop) takes the nearest one's, the
   * earlier on a tie; with none at all there is nothing to take */
  fk_vec3 keep = f.T[40];
  f.T[40] = fk_vec3_make(0, 0, 0);
  fk_rider_summary s;
  CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_OK);
  CHECK(s.borrowed_tangents == 1);
  double *gl = calloc(3 * n, sizeof *gl);
  fk_rider with_g = out;
  with_g.g_vertical = gl;
  with_g.g_longitudinal = gl + n;
  with_g.g_longitudinal_error = gl + 2 * n;
  CHECK(fk_rider_compute(&f, rmf, &o, &with_g, &s) == FK_OK);
  CHECK(isfinite(gl[n + 40]) && isfinite(gl[40]));
  CHECK(isfinite(gl[2 * n + 40]));
  free(gl);
  fk_vec3 *none = calloc(n, sizeof *none), *kept = f.T;
  f.T = none; /* no sample has one */
  CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_EDEGENERATE);
  f.T = kept;
  free(none);
  f.T[40] = keep;
  f.point[41].z = NAN;
  CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_ENONFINITE);
  CHECK(s.bad_sample == 41);
  free(rmf);
  free(sp);
  fk_frames_free(&f);
}

int main(void) {
  test_loop_timed();
  test_loop_energy();
  test_banked_circle();
  test_parabola();
  test_level_friction_drag();
  test_hill();
  test_heartline();
  test_coaster();
  test_given_front();
  test_errors();
  return fk_check_failures();
}
