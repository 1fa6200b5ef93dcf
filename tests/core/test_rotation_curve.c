/* test_rotation_curve.c -- rotation curves (section 23.5), the ball picture
 * and the stereographic projection, against closed forms from the chapter. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "frenetkit/checks.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON

static double quat_dist(fk_quat p, fk_quat q) { return fk_quat_norm(fk_quat_sub(p, q)); }

static double mat_dist(fk_mat3 A, fk_mat3 B) { return fk_mat3_max_abs(fk_mat3_sub(A, B)); }

static fk_rotcurve sample_family(const char *name, const double *params, double t0,
                                 double t1, size_t n) {
  fk_rotcurve r;
  const fk_curve *c = fk_rotcurve_catalog_find(name);
  CHECK(c != NULL);
  fk_status s = fk_rotcurve_sample_curve(c, params, t0, t1, n, &r);
  CHECK(s == FK_OK);
  return r;
}

static void test_catalog(void) {
  CHECK(fk_rotcurve_catalog_count() == 5);
  const char *names[] = {"axis", "half_circle", "ellipse", "homotopy", "figure_23_1"};
  for (int i = 0; i < 5; i++) {
    const fk_curve *c = fk_rotcurve_catalog_find(names[i]);
    CHECK(c != NULL && c == fk_rotcurve_catalog_at(i) && strcmp(c->name, names[i]) == 0);
    /* every family's default range lies in B3(pi) (Definition 23.16) */
    double m = -1;
    CHECK(fk_rotcurve_check_ball(c, NULL, c->t0, c->t1, 1001, &m) == FK_OK);
    CHECK(m > 0 && m <= FK_PI * (1 + FK_BALL_REL_TOL));
  }
  CHECK(fk_rotcurve_catalog_find("nope") == NULL);
  CHECK(fk_rotcurve_catalog_find(NULL) == NULL);
  CHECK(fk_rotcurve_catalog_at(-1) == NULL && fk_rotcurve_catalog_at(5) == NULL);
  CHECK(&fk_rotcurve_axis == fk_rotcurve_catalog_find("axis"));
}

static void test_check_ball(void) {
  double m;
  /* (23.39) needs max(a, b) <= 1: a = 1.1 leaves the ball at t = 0 */
  const double out[2] = {1.1, 0.5};
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_ellipse, out, -FK_PI, FK_PI, 101, &m) == FK_EINVAL);
  CHECK_REL(m, 1.1 * FK_PI, 4 * EPS);
  const double edge[2] = {1.0, 1.0};
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_ellipse, edge, -FK_PI, FK_PI, 101, &m) == FK_OK);
  CHECK_REL(m, FK_PI, 4 * EPS);
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_figure_23_1, NULL, 0, 2 * FK_PI, 101, &m) == FK_OK);
  CHECK_REL(m, 0.9, 4 * EPS); /* no factor pi in Figure 23.1 */
  /* axis beyond [-pi, pi] leaves the ball */
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_axis, NULL, 0, 3.2, 11, &m) == FK_EINVAL);
  /* bad arguments and a zero axis */
  CHECK(fk_rotcurve_check_ball(NULL, NULL, 0, 1, 11, &m) == FK_EINVAL);
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_axis, NULL, 1, 1, 11, &m) == FK_EINVAL);
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_axis, NULL, 0, 1, 1, &m) == FK_EINVAL);
  CHECK(isnan(m));
  const double zero[3] = {0, 0, 0};
  CHECK(fk_rotcurve_check_ball(&fk_rotcurve_axis, zero, 0, 1, 11, &m) == FK_ENONFINITE);
  fk_rotcurve r;
  CHECK(fk_rotcurve_sample_curve(&fk_rotcurve_axis, zero, 0, 1, 11, &r) == FK_ENONFINITE);
  CHECK(r.n == 0 && r.q == NULL);
  CHECK(fk_rotcurve_sample_curve(&fk_rotcurve_ellipse, out, 0, 1, 11, &r) == FK_EINVAL);
  CHECK(fk_rotcurve_sample(fk_rotcurve_axis.alpha, zero, 0, 1, 11, &r) == FK_ENONFINITE);
  CHECK(fk_rotcurve_sample(fk_rotcurve_axis.alpha, NULL, 0, NAN, 11, &r) == FK_EINVAL);
  CHECK(fk_rotcurve_sample(NULL, NULL, 0, 1, 11, &r) == FK_EINVAL);
  fk_rotcurve_free(&r);
  fk_rotcurve_free(NULL);
}

/* Example (i): q(t) = cos(t/2) + u sin(t/2) exactly (23.38); gamma is closed
 * (expA[-pi u] = expA[pi u]) but one full turn: the lift ends at -q. */
static void test_axis(void) {
  for (int trial = 0; trial < 4; trial++) {
    fk_vec3 u = trial == 0 ? fk_vec3_make(0, 0, 1) : fk_rng_unit_vec();
    const double p[3] = {3 * u.x, 3 * u.y, 3 * u.z}; /* normalised inside */
    const size_t n = 2001;
    fk_rotcurve r = sample_family("axis", p, -FK_PI, FK_PI, n);
    double eq = 0, ex = 0;
    for (size_t i = 0; i < n; i++) {
      double t = r.t[i];
      fk_quat want = fk_quat_from_parts(cos(t / 2), fk_vec3_scale(u, sin(t / 2)));
      double d = quat_dist(r.q[i], want);
      if (d > eq) eq = d;
      d = fk_vec3_dist(r.x[i], fk_vec3_scale(u, t));
      if (d > ex) ex = d;
    }
    CHECK_NEAR(eq, 0, 6 * EPS);
    CHECK_NEAR(ex, 0, 16 * EPS); /* x_i = t_i u: the diameter, ends included */
    CHECK(r.t[0] == -FK_PI && r.t[n - 1] == FK_PI);
    CHECK(fk_rotcurve_closed(&r, 1e-14));
    CHECK(!fk_rotcurve_lift_closed(&r));
    CHECK(!fk_lift_closed(r.q[0], r.q[n - 1]));
    /* a diameter: the pass through the origin (x . x' < 0, both small) is no
     * jump; the only identification is at the ends, which is no interior
     * jump either */
    size_t starts[4];
    CHECK(fk_rotcurve_segments(r.x, n, starts, 4) == 1 && starts[0] == 0);
    CHECK_NEAR(r.max_step_angle, 2 * FK_PI / (double)(n - 1), 1e-12);
    /* columns: c_(j+1) = R[q] e_(j+1), and c1 x c2 = c3 (23.37) */
    for (size_t i = 0; i < n; i += 97) {
      fk_mat3 R = fk_quat_to_mat3(r.q[i]);
      for (int j = 0; j < 3; j++)
        CHECK_NEAR(fk_vec3_dist(fk_rotcurve_column(r.q[i], j), fk_mat3_col(R, j)), 0, 8 * EPS);
      fk_vec3 c3 = fk_vec3_cross(fk_rotcurve_column(r.q[i], 0), fk_rotcurve_column(r.q[i], 1));
      CHECK_NEAR(fk_vec3_dist(c3, fk_rotcurve_column(r.q[i], 2)), 0, 16 * EPS);
      if (trial == 0) /* rotation by t about e3 */
        CHECK_NEAR(fk_vec3_dist(fk_rotcurve_column(r.q[i], 0),
                                fk_vec3_make(cos(r.t[i]), sin(r.t[i]), 0)), 0, 8 * EPS);
    }
    fk_rotcurve_free(&r);
    fk_rotcurve_free(&r); /* twice is fine */
  }
  CHECK(isnan(fk_rotcurve_column(fk_quat_make(1, 0, 0, 0), 3).x));
  CHECK(isnan(fk_rotcurve_column(fk_quat_make(1, 0, 0, 0), -1).y));
  /* not closed over part of the range */
  fk_rotcurve r = sample_family("axis", NULL, -FK_PI, FK_PI / 2, 101);
  CHECK(!fk_rotcurve_closed(&r, 1e-6));
  fk_rotcurve_free(&r);
  CHECK(!fk_rotcurve_closed(NULL, 1) && !fk_rotcurve_lift_closed(NULL));
}

/* Example (ii): delta(t) = R[u1] gamma(t) with gamma example (i) for
 * u = u2 x u1 (conj(u1) (u1 cos + u2 sin) = cos - (u1 x u2) sin); closed, and
 * in the same class as (i). On S2(pi) the sampled x must be continuous.
 *
 * Tolerances, from the rounding of each route (eps = DBL_EPSILON = 2u; a
 * libm cos, sin or atan2 within 1 ulp; entries of rotations <= 1):
 *   input: the identities hold for orthonormal u1, u2. The vectors given
 *     are so to d_in = |u1.u2| + ||u1| - 1| + ||u2| - 1|, computed here
 *     (Gram-Schmidt loses accuracy as w nears u1: up to ~15 eps over
 *     random w). |beta| = pi sqrt(1 + 2 cs u1.u2 + ...) then differs from
 *     pi by <= pi d_in, and beta itself is formed (cos, sin, two products,
 *     a sum, the factor pi, the norm) to <= 4 eps relative:
 *       | |beta| - FK_PI | <= pi (d_in + 4 eps) = pi d_in + 12.6 eps;
 *   trace R[q] = 4 a^2 / |q|^2 - 1 with a = cos(|beta|/2) ~ 1e-15, so only
 *     rounding: each diagonal entry of (23.32) has <= 9 u (four squares,
 *     three sums, the quotient, and |q|^2's own 4 u), their sum 2 u more:
 *     3 * 9 u + 2 u = 29 u < TRACE_TOL = 16 eps;
 *   delta against R[u1] expA[t u] (Rodrigues, (23.13)): q = expA-quaternion
 *     of beta to ~4 u per component, R[q]'s entries (products of two
 *     components, x 4) then ~16 u + 9 u of their own; each Rodrigues matrix
 *     ~6 u per entry, their product adds 3 u and carries each factor's
 *     error times a unit row: 2 sqrt3 6 u + 3 u ~ 24 u; and an angle or
 *     axis off by pi d_in moves a rotation by <= 2 pi d_in:
 *       <= 2 pi d_in + 49 u  ->  2 pi d_in + MATRIX_TOL (32 eps);
 *   | |x| - FK_PI |: x = log of q has |x| = 2 atan2(|Im q|, |a|) = pi -
 *     | |beta| - pi | to first order (a rotation by pi + e is one by pi - e),
 *     plus atan2 and the doubling (2 eps) and |pi - FK_PI| (0.55 eps):
 *       <= pi d_in + 15.2 eps  ->  pi d_in + NORM_TOL (16 eps);
 *   |x - s beta|: where |beta| > pi, x is beta's antipode shortened to
 *     2 pi - |beta|, so the norms differ by 2 | |beta| - pi |, plus the
 *     axis's rounding (pi 2 u) and this test's own beta (4 eps relative,
 *     12.6 eps): 2 (pi d_in + 12.6 eps) + 2 eps + 3.2 eps + 12.6 eps
 *       <= 2 pi d_in + COPY_TOL (48 eps).
 * Measured over 3000 random pairs: at most 1.5 eps, 9, 11 and 26 eps above
 * the d_in terms. */
#define TRACE_TOL (16 * EPS)
#define MATRIX_TOL (32 * EPS)
#define NORM_TOL (16 * EPS)
#define COPY_TOL (48 * EPS)
static void test_half_circle(void) {
  for (int trial = 0; trial < 4; trial++) {
    fk_vec3 u1 = trial == 0 ? fk_vec3_make(1, 0, 0) : fk_rng_unit_vec();
    fk_vec3 w = trial == 0 ? fk_vec3_make(0, 1, 0) : fk_rng_unit_vec();
    fk_vec3 u2;
    fk_vec3_unit(fk_vec3_sub(w, fk_vec3_scale(u1, fk_vec3_dot(w, u1))), &u2);
    const double p[6] = {2 * u1.x, 2 * u1.y, 2 * u1.z, w.x, w.y, w.z};
    const size_t n = 1001;
    fk_rotcurve r = sample_family("half_circle", p, -FK_PI, FK_PI, n);
    fk_mat3 Ru1 = fk_so3_exp(fk_vec3_scale(u1, FK_PI));
    fk_vec3 u = fk_vec3_cross(u2, u1);
    const double d_in = fabs(fk_vec3_dot(u1, u2)) + fabs(fk_vec3_norm(u1) - 1) +
                        fabs(fk_vec3_norm(u2) - 1);
    double em = 0, enorm = 0, ecopy = 0, jump = 0;
    /* x_i = s beta(t_i) with ONE sign s: not flipping between antipodes */
    double s = fk_vec3_dot(r.x[0], fk_vec3_scale(u2, -FK_PI)) > 0 ? 1.0 : -1.0;
    for (size_t i = 0; i < n; i++) {
      double t = r.t[i];
      fk_mat3 delta = fk_quat_to_mat3(r.q[i]);
      fk_mat3 want = fk_mat3_mul(Ru1, fk_so3_exp(fk_vec3_scale(u, t)));
      double d = mat_dist(delta, want);
      if (d > em) em = d;
      d = fabs(fk_vec3_norm(r.x[i]) - FK_PI);
      if (d > enorm) enorm = d;
      fk_vec3 beta = fk_vec3_scale(
          fk_vec3_add(fk_vec3_scale(u1, cos(t / 2)), fk_vec3_scale(u2, sin(t / 2))), FK_PI);
      d = fk_vec3_dist(r.x[i], fk_vec3_scale(beta, s));
      if (d > ecopy) ecopy = d;
      if (i > 0 && (d = fk_vec3_dist(r.x[i], r.x[i - 1])) > jump) jump = d;
      /* every delta(t) is a rotation by 180 degrees: tr = -1 (23.6) */
      CHECK_NEAR(fk_mat3_trace(delta), -1, TRACE_TOL);
    }
    CHECK_NEAR(em, 0, 2 * FK_PI * d_in + MATRIX_TOL);
    CHECK_NEAR(enorm, 0, FK_PI * d_in + NORM_TOL);
    CHECK_NEAR(ecopy, 0, 2 * FK_PI * d_in + COPY_TOL);
    CHECK(jump <= FK_PI * FK_PI / (double)(n - 1)); /* chord <= arc pi dt / 2 */
    CHECK(fk_rotcurve_closed(&r, 1e-14));
    CHECK(!fk_rotcurve_lift_closed(&r)); /* same class as example (i) */
    /* along the boundary sphere: one piece (no antipodal jump anywhere) */
    CHECK(fk_rotcurve_segments(r.x, n, NULL, 0) == 1);
    fk_rotcurve_free(&r);
  }
}

/* gamma[1] over [0, 2 pi]: two full turns about e1 (conj(j) q(t) =
 * cos t - i sin t), lift closed; over [0, pi]: one turn, lift ends at -q. */
static void test_homotopy_turns(void) {
  const size_t n = 1001;
  fk_rotcurve r = sample_family("homotopy", NULL, 0, 2 * FK_PI, n);
  double s = r.q[0].c > 0 ? 1.0 : -1.0, e = 0;
  for (size_t i = 0; i < n; i++) {
    fk_quat rel = fk_quat_mul(fk_quat_conj(fk_quat_make(0, 0, 1, 0)), r.q[i]);
    fk_quat want = fk_quat_make(s * cos(r.t[i]), -s * sin(r.t[i]), 0, 0);
    double d = quat_dist(rel, want);
    if (d > e) e = d;
  }
  CHECK_NEAR(e, 0, 1e-14);
  CHECK(fk_rotcurve_closed(&r, 1e-14));
  CHECK(fk_rotcurve_lift_closed(&r));
  CHECK(fk_rotcurve_segments(r.x, n, NULL, 0) == 1);
  fk_rotcurve_free(&r);

  r = sample_family("homotopy", NULL, 0, FK_PI, n);
  CHECK(fk_rotcurve_closed(&r, 1e-14)); /* expA[(0,-pi,0)] = expA[(0,pi,0)] */
  CHECK(!fk_rotcurve_lift_closed(&r));
  fk_rotcurve_free(&r);
}

/* gamma[n/17], n = 1..17: all closed with closed lifts (the class of the
 * identity curve gamma[0]), and a -> gamma[a] continuous:
 * |d q / d a| = pi/2 |w| = pi/2 for q = cos(pi a/2) + sin(pi a/2) w, so
 * consecutive members are within pi/34 in sup norm. */
static void test_homotopy_family(void) {
  const size_t n = 513;
  fk_rotcurve prev = {0};
  for (int k = 1; k <= 17; k++) {
    const double a = k / 17.0;
    fk_rotcurve r = sample_family("homotopy", &a, 0, 2 * FK_PI, n);
    CHECK(fk_rotcurve_closed(&r, 1e-14));
    CHECK(fk_rotcurve_lift_closed(&r));
    CHECK(fk_rotcurve_segments(r.x, n, NULL, 0) == 1);
    if (k > 1) {
      double sup = 0;
      for (size_t i = 0; i < n; i++) {
        double d = quat_dist(r.q[i], prev.q[i]);
        if (d > sup) sup = d;
      }
      CHECK(sup > 0 && sup <= FK_PI / 34 * (1 + 1e-12));
    }
    fk_rotcurve_free(&prev);
    prev = r;
  }
  fk_rotcurve_free(&prev);
}

static void test_ellipses(void) {
  const double ab[][2] = {{0.9, 0.27}, {0.5, 0.5}, {1.0, 0.3}, {0.2, 1.0}};
  for (int k = 0; k < 4; k++) {
    fk_rotcurve r = sample_family("ellipse", ab[k], -FK_PI, FK_PI, 801);
    CHECK(fk_rotcurve_closed(&r, 1e-14));
    CHECK(fk_rotcurve_lift_closed(&r)); /* null-homotopic: alpha is a loop */
    CHECK(r.max_step_angle < 0.1);
    fk_rotcurve_free(&r);
  }
  fk_rotcurve r = sample_family("figure_23_1", NULL, 0, 2 * FK_PI, 801);
  CHECK(fk_rotcurve_closed(&r, 1e-14) && fk_rotcurve_lift_closed(&r));
  CHECK(fk_rotcurve_segments(r.x, r.n, NULL, 0) == 1);
  fk_rotcurve_free(&r);
}

/* A curve that really passes through S2(pi): alpha(t) = t e3 on [0, 2.5 pi]
 * (outside the ball, which sample accepts) has x jump from ~pi e3 to
 * ~-pi e3 once, at the first t_i > pi. */
static void test_segments_crossing(void) {
  const size_t n = 1000; /* t_i = pi would be i = 399.6: not a sample */
  fk_rotcurve r;
  static const double e3[3] = {0, 0, 1};
  CHECK(fk_rotcurve_sample(fk_rotcurve_axis.alpha, e3, 0, 2.5 * FK_PI, n, &r) == FK_OK);
  size_t starts[3] = {99, 99, 99};
  CHECK(fk_rotcurve_segments(r.x, n, starts, 3) == 2);
  CHECK(starts[0] == 0 && starts[1] == 400 && starts[2] == 99);
  CHECK(r.t[399] < FK_PI && r.t[400] > FK_PI);
  CHECK(fk_vec3_norm(fk_vec3_add(r.x[399], r.x[400])) < 0.02);
  /* max_segments smaller than the count: the count is still returned */
  starts[1] = 99;
  CHECK(fk_rotcurve_segments(r.x, n, starts, 1) == 2 && starts[1] == 99);
  CHECK(fk_rotcurve_segments(r.x, 0, starts, 3) == 0);
  fk_rotcurve_free(&r);
  /* three crossings: alpha = t e3 on [0, 6.5 pi] crosses at pi, 3 pi, 5 pi */
  CHECK(fk_rotcurve_sample(fk_rotcurve_axis.alpha, e3, 0, 6.5 * FK_PI, 3001, &r) == FK_OK);
  CHECK(fk_rotcurve_segments(r.x, r.n, NULL, 0) == 4);
  fk_rotcurve_free(&r);
}

static fk_quat rand_unit_quat(void) {
  fk_quat q;
  do {
    q = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                     fk_rng_uniform(-1, 1));
  } while (fk_quat_norm(q) > 1 || fk_quat_norm(q) < 0.1);
  fk_quat_unit(q, &q);
  return q;
}

/* A unit tangent at q (orthogonal to q in R^4). */
static fk_quat rand_tangent(fk_quat q) {
  fk_quat t = rand_unit_quat();
  t = fk_quat_sub(t, fk_quat_scale(q, fk_quat_dot(t, q)));
  fk_quat_unit(t, &t);
  return t;
}

static double angle3(fk_vec3 a, fk_vec3 b) {
  return atan2(fk_vec3_norm(fk_vec3_cross(a, b)), fk_vec3_dot(a, b));
}

static void test_stereo(void) {
  for (int trial = 0; trial < 200; trial++) {
    fk_quat p = rand_unit_quat(), q = rand_unit_quat();
    /* the antipode of the pole goes to the origin */
    CHECK_NEAR(fk_vec3_norm(fk_rotcurve_stereo_project(fk_quat_neg(p), p)), 0, 4 * EPS);
    /* round trips */
    fk_vec3 y = fk_rotcurve_stereo_project(q, p);
    CHECK_NEAR(quat_dist(fk_rotcurve_stereo_unproject(y, p), q), 0, 1e-14 * (1 + fk_vec3_norm(y)));
    fk_vec3 z = fk_vec3_scale(fk_rng_unit_vec(), pow(10.0, fk_rng_uniform(-6, 6)));
    /* absolute error ~ eps near the origin (q's rounding), relative
     * ~ eps |z| far out (q - pole ~ 1/|z| carries q's rounding) */
    double zn = fk_vec3_norm(z);
    CHECK_NEAR(fk_vec3_dist(fk_rotcurve_stereo_project(fk_rotcurve_stereo_unproject(z, p), p), z), 0,
               8 * EPS * (1 + zn) * (1 + zn));
    /* non-unit input is normalised */
    CHECK_NEAR(fk_vec3_dist(fk_rotcurve_stereo_project(fk_quat_scale(q, 3), fk_quat_scale(p, 0.5)), y),
               0, 1e-14 * (1 + fk_vec3_norm(y)) * (1 + fk_vec3_norm(y)));
    /* a point at angle phi from the pole goes to |y| = cot(phi/2) */
    double phi = 2 * atan2(quat_dist(q, p), fk_quat_norm(fk_quat_add(q, p)));
    CHECK_REL(fk_vec3_norm(y), 1 / tan(phi / 2), 1e-13);
    /* a great circle through the pole maps to a line (through the origin) */
    fk_quat w = rand_tangent(p);
    fk_vec3 dir = fk_rotcurve_stereo_project(w, p); /* s = pi/2: on the unit sphere */
    CHECK_NEAR(fk_vec3_norm(dir), 1, 1e-14);
    for (int k = 1; k < 12; k++) {
      double s = 0.5 * k;
      fk_vec3 ys = fk_rotcurve_stereo_project(
          fk_quat_add(fk_quat_scale(p, cos(s)), fk_quat_scale(w, sin(s))), p);
      CHECK_NEAR(fk_vec3_norm(fk_vec3_cross(ys, dir)), 0, 1e-14 * (1 + fk_vec3_norm(ys)));
      CHECK_REL(fk_vec3_dot(ys, dir), 1 / tan(s / 2), 1e-13);
    }
    /* conformal: angles kept, one stretching factor 1/(1 - q.p) in all
     * directions; central differences of step 1e-5 (error ~1e-10) */
    fk_quat t1 = rand_tangent(q), t2 = rand_tangent(q);
    const double h = 1e-5;
    fk_vec3 d[2];
    fk_quat ts[2] = {t1, t2};
    for (int k = 0; k < 2; k++) {
      fk_quat qp = fk_quat_add(fk_quat_scale(q, cos(h)), fk_quat_scale(ts[k], sin(h)));
      fk_quat qm = fk_quat_add(fk_quat_scale(q, cos(h)), fk_quat_scale(ts[k], -sin(h)));
      d[k] = fk_vec3_scale(fk_vec3_sub(fk_rotcurve_stereo_project(qp, p), fk_rotcurve_stereo_project(qm, p)),
                           0.5 / h);
    }
    double scale = 1 / (1 - fk_quat_dot(q, p));
    if (scale < 1e3) {
      double a4 = atan2(fk_quat_norm(fk_quat_sub(t1, fk_quat_scale(t2, fk_quat_dot(t1, t2)))),
                        fk_quat_dot(t1, t2));
      CHECK_NEAR(angle3(d[0], d[1]), a4, 1e-7);
      CHECK_REL(fk_vec3_norm(d[0]), scale, 1e-7);
      CHECK_REL(fk_vec3_norm(d[1]), scale, 1e-7);
    }
  }
  /* pole = 1: y = Im q / (1 - Re q), the basis (i, j, k) */
  fk_quat q = fk_quat_make(0.5, 0.5, -0.5, 0.5);
  fk_vec3 y = fk_rotcurve_stereo_project(q, fk_quat_make(1, 0, 0, 0));
  CHECK_NEAR(fk_vec3_dist(y, fk_vec3_make(1, -1, 1)), 0, 2 * EPS);
  /* pole = j: basis (j i, j j, j k) = (-k, -1, i) */
  y = fk_rotcurve_stereo_project(fk_quat_make(0, 0, 0, -1), fk_quat_make(0, 0, 1, 0));
  CHECK_NEAR(fk_vec3_dist(y, fk_vec3_make(1, 0, 0)), 0, 2 * EPS);
  /* edges: the pole itself is the point at infinity; zero is nothing */
  y = fk_rotcurve_stereo_project(fk_quat_make(0, 1, 0, 0), fk_quat_make(0, 2, 0, 0));
  CHECK(isinf(y.x) && y.x > 0 && isinf(y.y) && isinf(y.z));
  CHECK(isnan(fk_rotcurve_stereo_project(fk_quat_make(0, 0, 0, 0), q).x));
  CHECK(isnan(fk_rotcurve_stereo_project(q, fk_quat_make(0, 0, 0, 0)).x));
  CHECK(isnan(fk_rotcurve_stereo_unproject(fk_vec3_make(NAN, 0, 0), q).a));
  CHECK_NEAR(quat_dist(fk_rotcurve_stereo_unproject(fk_vec3_make(INFINITY, 0, 0), q), q), 0, 0);
  CHECK_NEAR(quat_dist(fk_rotcurve_stereo_unproject(fk_vec3_make(1e300, 0, 0), q), q), 0, 2 * EPS);
}

/* The smallest angle between pole and the q_i. */
static double min_angle(fk_quat pole, const fk_quat *q, size_t n) {
  double m = INFINITY;
  for (size_t i = 0; i < n; i++) {
    double a = 2 * atan2(quat_dist(q[i], pole), fk_quat_norm(fk_quat_add(q[i], pole)));
    if (a < m) m = a;
  }
  return m;
}

static void test_pole(void) {
  CHECK(quat_dist(fk_rotcurve_stereo_pole(NULL, 0), fk_quat_make(1, 0, 0, 0)) == 0);
  /* a single point: the best of the 600-cell's vertices is within 22.24
   * degrees of its antipode */
  const double deg = FK_PI / 180;
  for (int trial = 0; trial < 200; trial++) {
    fk_quat q = rand_unit_quat();
    fk_quat p = fk_rotcurve_stereo_pole(&q, 1);
    CHECK_NEAR(fk_quat_norm(p), 1, 2 * EPS);
    CHECK(min_angle(p, &q, 1) >= (180 - 22.2388) * deg);
  }
  /* a lift that ends at -q_0 (gamma[1] on [0, pi], one turn) shows open, a
   * closed lift (on [0, 2 pi], two turns) closed; both bounded */
  fk_rotcurve r = sample_family("homotopy", NULL, 0, FK_PI, 801);
  fk_quat p = fk_rotcurve_stereo_pole(r.q, r.n);
  double m = min_angle(p, r.q, r.n);
  CHECK(m > 0.5);
  fk_vec3 y0 = fk_rotcurve_stereo_project(r.q[0], p), y1 = fk_rotcurve_stereo_project(r.q[r.n - 1], p);
  CHECK(fk_vec3_dist(y0, y1) > 0.5);
  for (size_t i = 0; i < r.n; i++)
    CHECK(fk_vec3_norm(fk_rotcurve_stereo_project(r.q[i], p)) <= 1 / tan(m / 2) * (1 + 1e-12));
  fk_rotcurve_free(&r);
  r = sample_family("homotopy", NULL, 0, 2 * FK_PI, 801);
  p = fk_rotcurve_stereo_pole(r.q, r.n);
  CHECK(min_angle(p, r.q, r.n) > 0.5);
  CHECK_NEAR(fk_vec3_dist(fk_rotcurve_stereo_project(r.q[0], p), fk_rotcurve_stereo_project(r.q[r.n - 1], p)),
             0, 1e-13);
  fk_rotcurve_free(&r);
  /* the one-turn lift of example (i), half a great circle from -u to u
   * through 1: every point of the great circle's orthogonal complement is
   * pi/2 from all of it, so the best candidate is within 22.24 degrees of
   * that: > pi/2 - 0.39 */
  r = sample_family("axis", NULL, -FK_PI, FK_PI, 801);
  p = fk_rotcurve_stereo_pole(r.q, r.n);
  CHECK(min_angle(p, r.q, r.n) > 1.0);
  fk_rotcurve_free(&r);
}

/* Regression, boundary_rounding_flips: on S2(pi) Re q = cos(|alpha|/2) is
 * +-1e-16 depending on the rounding of |alpha|, and fk_quat_to_rotvec of
 * the lift alone flipped x between antipodes (272 flips, 273 pieces for
 * example (ii) at n = 1001, 241 pieces for gamma[1]). The sampler keeps
 * x continuous inside FK_ROTVEC_BOUNDARY_BAND. */
static void test_regression_boundary_rounding_flips(void) {
  const char *names[] = {"half_circle", "homotopy"};
  for (int k = 0; k < 2; k++) {
    const fk_curve *c = fk_rotcurve_catalog_find(names[k]);
    fk_rotcurve r = sample_family(names[k], NULL, c->t0, c->t1, 1001);
    int flips = 0;
    for (size_t i = 1; i < r.n; i++) flips += fk_vec3_dot(r.x[i], r.x[i - 1]) <= 0;
    CHECK(flips == 0);
    CHECK(fk_rotcurve_segments(r.x, r.n, NULL, 0) == 1);
    fk_rotcurve_free(&r);
  }
}

int main(void) {
  fk_rng_seed(20230523u);
  test_catalog();
  test_check_ball();
  test_axis();
  test_half_circle();
  test_homotopy_turns();
  test_homotopy_family();
  test_ellipses();
  test_segments_crossing();
  test_stereo();
  test_pole();
  test_regression_boundary_rounding_flips();
  return fk_check_failures();
}
