/* Sampled frames against closed forms derived by hand (section 7.3):
 *   circular helix (a cos t, a sin t, c t): kappa = a / (a^2 + c^2),
 *     tau = c / (a^2 + c^2), speed sqrt(a^2 + c^2), s = t sqrt(a^2 + c^2);
 *   twisted cubic (t, t^2, t^3): alpha' x alpha'' = (6t^2, -6t, 2), so
 *     kappa = 2 sqrt(9t^4 + 9t^2 + 1) / (1 + 4t^2 + 9t^4)^(3/2),
 *     tau = 12 / |alpha' x alpha''|^2 = 3 / (9t^4 + 9t^2 + 1);
 *   Viviani a (1 + cos t, sin t, 2 sin(t/2)): alpha' = a (-sin t, cos t,
 *     cos(t/2)), |alpha'| = a sqrt((3 + cos t) / 2), so
 *     T = sqrt2 / sqrt(3 + cos t) (-sin t, cos t, cos(t/2)). The chapter's
 *     (23.46) prints +sin t in the first component; differentiating the
 *     chapter's own parametrisation gives -sin t, which is what is tested
 *     (|T_x| and the other two components agree with (23.46) as printed).
 * Every sample's error bar must cover the true error (honest), and the
 * largest bar may not exceed the largest true error by more than 1e3
 * (useful: measured 2-15x for curvature, 4-75x for torsion, README
 * "Accuracy"; 1e3 leaves room for curves and orders not measured there,
 * and fails a bound that went back to assuming the worst case, 150-700x). */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"

#define USEFUL_RATIO 1e3

typedef struct errs { double k, t, kbar, tbar; } errs;

/* Check every regular sample's curvature and torsion against the truth,
 * with honesty of the bars; return the worst relative errors. */
static errs check_against(const fk_frames *f, void (*truth)(double, double *, double *)) {
  errs e = {0};
  for (size_t i = 0; i < f->n; i++) {
    if (f->degenerate[i]) continue;
    double k, tau;
    truth(f->t[i], &k, &tau);
    double dk = fabs(f->curvature[i] - k), dt = fabs(f->torsion[i] - tau);
    if (!(dk <= f->curvature_error[i])) {
      CHECK_NEAR(f->curvature[i], k, f->curvature_error[i]);
    }
    if (!(dt <= f->torsion_error[i])) {
      CHECK_NEAR(f->torsion[i], tau, f->torsion_error[i]);
    }
    e.k = fmax(e.k, dk / k);
    e.t = fmax(e.t, dt / fabs(tau));
    e.kbar = fmax(e.kbar, f->curvature_error[i] / k);
    e.tbar = fmax(e.tbar, f->torsion_error[i] / fabs(tau));
  }
  printf("relative error: curvature %.2e (bar %.2e), torsion %.2e (bar %.2e)\n", e.k, e.kbar,
         e.t, e.tbar);
  CHECK(e.kbar <= USEFUL_RATIO * fmax(e.k, DBL_EPSILON));
  CHECK(e.tbar <= USEFUL_RATIO * fmax(e.t, DBL_EPSILON));
  return e;
}

static double A = 1.0, C = 0.5;
static void helix_truth(double t, double *k, double *tau) {
  (void)t;
  *k = A / (A * A + C * C);
  *tau = C / (A * A + C * C);
}
static void cubic_truth(double t, double *k, double *tau) {
  double q = 9 * t * t * t * t + 9 * t * t + 1;
  *k = 2 * sqrt(q) / pow(1 + 4 * t * t + 9 * t * t * t * t, 1.5);
  *tau = 3 / q;
}
/* Viviani a = 1 from its derivatives (-sin t, cos t, cos(t/2)), (-cos t,
 * -sin t, -sin(t/2)/2), (sin t, -cos t, -cos(t/2)/4). */
static void viviani_truth(double t, double *k, double *tau) {
  fk_vec3 d1 = {-sin(t), cos(t), cos(t / 2)}, d2 = {-cos(t), -sin(t), -sin(t / 2) / 2},
          d3 = {sin(t), -cos(t), -cos(t / 2) / 4};
  fk_vec3 c = fk_vec3_cross(d1, d2);
  double v = fk_vec3_norm(d1), cc = fk_vec3_dot(c, c);
  *k = sqrt(cc) / (v * v * v);
  *tau = fk_vec3_dot(c, d3) / cc;
}

/* Honesty at scale: 10^5 samples of each curve at every order, no sample's
 * true error above its bar (the noise-based bound of diff.h is a
 * 6-sigma bound: a violation here would show it too small). */
static void test_honest_everywhere(void) {
  struct { const char *name; double t0, t1; void (*truth)(double, double *, double *); } c[] = {
      {"helix", 0, 2 * FK_PI, helix_truth}, {"twisted_cubic", -3, 3, cubic_truth},
      {"viviani", 0, 4 * FK_PI, viviani_truth}};
  for (int order = 2; order <= 8; order += 2)
    for (int k = 0; k < 3; k++) {
      const fk_curve *cv = fk_catalog_find(c[k].name);
      double p[FK_CURVE_MAX_PARAMS];
      fk_curve_default_params(cv, p);
      fk_frames f;
      CHECK(fk_frames_compute(cv->alpha, p, c[k].t0, c[k].t1, 100000, order, &f, NULL) == FK_OK);
      size_t bad = 0;
      for (size_t i = 0; i < f.n; i++) {
        double kap, tau;
        c[k].truth(f.t[i], &kap, &tau);
        bad += !(fabs(f.curvature[i] - kap) <= f.curvature_error[i]);
        bad += !(fabs(f.torsion[i] - tau) <= f.torsion_error[i]);
      }
      if (bad) printf("order %d %s: %zu samples outside their bars\n", order, c[k].name, bad);
      CHECK(bad == 0);
      fk_frames_free(&f);
    }
}

/* The frame at every regular sample is in SO(3) to 1e-12 (issue's bound;
 * the computation is orthonormal to a few eps). */
static void check_so3(const fk_frames *f) {
  CHECK(f->so3_residual_max <= 1e-12);
  for (size_t i = 0; i < f->n; i++) {
    if (f->degenerate[i]) continue;
    fk_mat3 F = fk_mat3_from_cols(f->T[i], f->N[i], f->B[i]);
    CHECK_NEAR(fk_mat3_det(F), 1.0, 1e-12);
    /* R[q] (23.32) reproduces F: q is F's quaternion to a few eps. */
    CHECK(fk_mat3_max_abs(fk_mat3_sub(fk_quat_to_mat3(f->quaternion[i]), F)) <= 1e-12);
    CHECK(fk_vec3_norm(f->rotation_vector[i]) <= FK_PI * (1 + 4 * DBL_EPSILON));
    if (i > 0 && !f->degenerate[i - 1])
      CHECK(fk_quat_dot(f->quaternion[i], f->quaternion[i - 1]) >= 0);
  }
}

static void test_helix(void) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[3] = {A, A, C};
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, p, 0, 2 * FK_PI, 1000, 8, &f, NULL) == FK_OK);
  CHECK(f.step_mode == FK_STEP_GRID);
  errs e = check_against(&f, helix_truth);
  /* Issue: relative 1e-9 or better; measured ~2e-12 at order 8. */
  CHECK(e.k <= 1e-9 && e.t <= 1e-9);
  check_so3(&f);
  double w = sqrt(A * A + C * C);
  for (size_t i = 0; i < f.n; i++) {
    /* Darboux vector tau T + kappa B = (c T + a B) / w^2 = (0, 0, 1/w): the
     * circular helix's frame turns about its axis at 1/w per unit length. */
    /* Its error is at most tau's and kappa's bars (T, B unit to 1e-15),
     * plus their frames' error times kappa + tau ~1e-12. */
    double bar = f.torsion_error[i] + f.curvature_error[i] + 1e-12;
    CHECK_NEAR(f.darboux[i].x, 0, bar);
    CHECK_NEAR(f.darboux[i].y, 0, bar);
    CHECK_NEAR(f.darboux[i].z, 1 / w, bar);
    CHECK_REL(f.speed[i], w, 1e-12);
    /* arclength: exact integrand, so only the speed's 1e-12 error, summed */
    CHECK_NEAR(f.arclength[i], w * f.t[i], 1e-11);
  }
  /* Section 23.7: the frame closes, the curve is translated by 2 pi c. */
  fk_closure cl = fk_frames_closure(&f);
  CHECK(cl.frame_defined && cl.rotation_closed);
  CHECK(cl.frame_gap <= 1e-10);
  CHECK_NEAR(cl.point_gap.x, 0, 1e-12);
  CHECK_NEAR(cl.point_gap.y, 0, 1e-12);
  CHECK_NEAR(cl.point_gap.z, 2 * FK_PI * C, 1e-12);
  /* F(t) = R_z(t) F(0), so q(t) = (cos t/2 + k sin t/2) q(0): one turn ends
   * at -q(0) (the non-trivial class), two turns at +q(0). */
  CHECK(cl.lift_closed == 0);
  fk_frames_free(&f);
  CHECK(fk_frames_compute(c->alpha, p, 0, 4 * FK_PI, 1000, 8, &f, NULL) == FK_OK);
  cl = fk_frames_closure(&f);
  CHECK(cl.rotation_closed && cl.lift_closed == 1);
  fk_frames_free(&f);
}

/* The frame's own bars, tangent_error and frame_error, against the closed
 * forms: the helix's T = (-a sin t, a cos t, c)/w, N = (-cos t, -sin t, 0),
 * B = (c sin t, -c cos t, a)/w; Viviani's from its derivatives (above) as
 * T = d1/|d1|, B = d1 x d2/|d1 x d2|, N = B x T. Honest at every sample of
 * 10^4 for every order, and useful (the largest bar within USEFUL_RATIO of
 * the largest error, as for curvature). */
static void true_frame(int viviani, double t, fk_vec3 *T, fk_vec3 *N, fk_vec3 *B) {
  double w = sqrt(A * A + C * C);
  if (!viviani) {
    *T = (fk_vec3){-A * sin(t) / w, A * cos(t) / w, C / w};
    *N = (fk_vec3){-cos(t), -sin(t), 0};
    *B = (fk_vec3){C * sin(t) / w, -C * cos(t) / w, A / w};
    return;
  }
  fk_vec3 d1 = {-sin(t), cos(t), cos(t / 2)}, d2 = {-cos(t), -sin(t), -sin(t / 2) / 2};
  fk_vec3_unit(d1, T);
  fk_vec3_unit(fk_vec3_cross(d1, d2), B);
  *N = fk_vec3_cross(*B, *T);
}

static void test_frame_bars(void) {
  const char *names[2] = {"helix", "viviani"};
  for (int v = 0; v < 2; v++) {
    const fk_curve *c = fk_catalog_find(names[v]);
    double p[3] = {A, A, C};
    if (v) p[0] = 1;
    for (int order = 2; order <= 8; order += 2) {
      fk_frames f;
      CHECK(fk_frames_compute(c->alpha, p, c->t0, c->t1, 10000, order, &f, NULL) == FK_OK);
      double eT = 0, eF = 0, bT = 0, bF = 0;
      for (size_t i = 0; i < f.n; i++) {
        if (f.degenerate[i]) continue;
        fk_vec3 T, N, B;
        true_frame(v, f.t[i], &T, &N, &B);
        double dT = fk_vec3_dist(f.T[i], T);
        double dF = fmax(fk_vec3_dist(f.N[i], N), fk_vec3_dist(f.B[i], B));
        if (!(dT <= f.tangent_error[i])) CHECK_NEAR(dT, 0, f.tangent_error[i]);
        if (!(dF <= f.frame_error[i])) CHECK_NEAR(dF, 0, f.frame_error[i]);
        eT = fmax(eT, dT); eF = fmax(eF, dF);
        bT = fmax(bT, f.tangent_error[i]); bF = fmax(bF, f.frame_error[i]);
      }
      printf("%s order %d: |dT| %.2e (bar %.2e), |dN|, |dB| %.2e (bar %.2e)\n", names[v], order,
             eT, bT, eF, bF);
      CHECK(bT <= USEFUL_RATIO * fmax(eT, DBL_EPSILON));
      CHECK(bF <= USEFUL_RATIO * fmax(eF, DBL_EPSILON));
      fk_frames_free(&f);
    }
  }
}

static void test_twisted_cubic(void) {
  const fk_curve *c = fk_catalog_find("twisted_cubic");
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, NULL, -3, 3, 1000, 8, &f, NULL) == FK_OK);
  errs e = check_against(&f, cubic_truth);
  CHECK(e.k <= 1e-8 && e.t <= 1e-8); /* issue: 1e-8 on [-3, 3] */
  check_so3(&f);
  fk_frames_free(&f);
  /* A range whose scale varies a thousandfold (the curvature falls to
   * ~2e-9 at |t| = 100) stays accurate. At order 2, whose truncation sees
   * alpha''' != 0, the best step varies with it and each sample gets its
   * own; at order 8 the cubic is differentiated exactly, only rounding is
   * left and one step serves. */
  CHECK(fk_frames_compute(c->alpha, NULL, -100, 100, 400, 2, &f, NULL) == FK_OK);
  CHECK(f.step_mode == FK_STEP_PER_SAMPLE);
  e = check_against(&f, cubic_truth);
  CHECK(e.k <= 1e-5 && e.t <= 1e-5); /* order 2: ~(h / L)^2 at h ~ 1e-3 L */
  fk_frames_free(&f);
  CHECK(fk_frames_compute(c->alpha, NULL, -100, 100, 400, 8, &f, NULL) == FK_OK);
  e = check_against(&f, cubic_truth);
  CHECK(e.k <= 1e-8 && e.t <= 1e-8);
  fk_frames_free(&f);
}

/* Regression (v^3 overflowed): at t ~ 1e60 the cubic's kappa ~ 1e-244 is
 * a normal double and must come out, not a "zero curvature" refusal. The
 * closed form is evaluated as 2 sqrt(q) / p / sqrt(p) for the same reason. */
static void test_twisted_cubic_far_out(void) {
  const fk_curve *c = fk_catalog_find("twisted_cubic");
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, NULL, 1e60, 1e61, 10, 8, &f, NULL) == FK_OK);
  for (size_t i = 0; i < f.n; i++) {
    double t = f.t[i], t2 = t * t, q = 9 * t2 * t2 + 9 * t2 + 1, p = 1 + 4 * t2 + 9 * t2 * t2;
    CHECK(!f.degenerate[i]);
    CHECK_REL(f.curvature[i], 2 * sqrt(q) / p / sqrt(p), 1e-8);
  }
  fk_frames_free(&f);
}

static void test_viviani(void) {
  const fk_curve *c = fk_catalog_find("viviani");
  double a = 1.0;
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, &a, 0, 4 * FK_PI, 1000, 8, &f, NULL) == FK_OK);
  /* (23.46), sign as derived, to the 1e-10, which the analysis
   * gives for any step up to 0.1: order 8's truncation of alpha' is
   * (4!)^2 / 9! h^8 |alpha^(9)| = 1.6e-3 h^8 |alpha^(9)| with |alpha^(9)| <=
   * 2^(1/2) (components of frequency 1, 1, 1/2), and |dT| <= 2 |e1| / |alpha'|
   * with |alpha'| >= 1: 4.5e-11 at h = 0.1; rounding adds eps / h ~ 1e-14 */
  CHECK(f.step <= 0.1);
  for (size_t i = 0; i < f.n; i++) {
    double t = f.t[i], s = sqrt(2.0) / sqrt(3 + cos(t));
    CHECK_NEAR(f.T[i].x, -s * sin(t), 1e-10);
    CHECK_NEAR(f.T[i].y, s * cos(t), 1e-10);
    CHECK_NEAR(f.T[i].z, s * cos(0.5 * t), 1e-10);
  }
  check_so3(&f);
  fk_closure cl = fk_frames_closure(&f);
  CHECK(cl.rotation_closed && cl.frame_gap <= 1e-10);
  CHECK(fk_vec3_norm(cl.point_gap) <= 1e-12);
  CHECK(f.degenerate_count == 0);
  fk_frames_free(&f);
}

/* Degenerate geometry: flagged, counted, no NaN; a line is refused. */
static fk_vec3 inflected(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, t * t * t, 0};
}
static fk_vec3 cusp(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t * t, t * t * t, 0};
}
static void test_degenerate(void) {
  fk_frames f;
  const fk_curve *line = fk_catalog_find("line");
  double p[6];
  fk_curve_default_params(line, p);
  CHECK(fk_frames_compute(line->alpha, p, -1, 1, 50, 8, &f, NULL) == FK_EDEGENERATE);
  CHECK(f.degenerate_count == 50);
  for (size_t i = 0; i < f.n; i++)
    CHECK(isfinite(f.curvature[i]) && isfinite(f.torsion[i]) && f.N[i].x == 0);
  fk_frames_free(&f);
  /* (t, t^3, 0): kappa = 6|t| / (1 + 9t^4)^(3/2) vanishes at t = 0 only. */
  CHECK(fk_frames_compute(inflected, NULL, -1, 1, 21, 8, &f, NULL) == FK_OK);
  CHECK(f.degenerate_count == 1 && f.degenerate[10] == 1);
  CHECK(f.quaternion[10].a == 0 && f.rotation_vector[10].x == 0);
  check_so3(&f);
  fk_frames_free(&f);
  /* (t^2, t^3, 0): alpha'(0) = 0, no tangent. */
  CHECK(fk_frames_compute(cusp, NULL, -1, 1, 21, 8, &f, NULL) == FK_OK);
  CHECK(f.degenerate[10] == 1 && f.T[10].x == 0);
  fk_frames_free(&f);
}

/* Arclength with a varying speed: the parabola (t, t^2, 0) has
 * s(t) = t sqrt(1 + 4t^2) / 2 + asinh(2t) / 4. Fourth-order quadrature at
 * dt = 2e-3: error ~ dt^4 / 720 |v''''| (b - a) ~ 1e-13, plus the speed's
 * ~1e-12. */
static fk_vec3 parabola(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, t * t, 0};
}
static double parabola_s(double t) { return t * sqrt(1 + 4 * t * t) / 2 + asinh(2 * t) / 4; }
static void test_arclength(void) {
  fk_frames f;
  CHECK(fk_frames_compute(parabola, NULL, -1, 1, 1001, 8, &f, NULL) == FK_OK);
  for (size_t i = 0; i < f.n; i++)
    CHECK_NEAR(f.arclength[i], parabola_s(f.t[i]) - parabola_s(-1), 1e-10);
  fk_frames_free(&f);
}

/* Bad arguments are refused, not clamped. */
static void test_bad_arguments(void) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[3] = {1, 1, 0.5};
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, p, 0, 1, 1, 8, &f, NULL) == FK_EINVAL);
  CHECK(fk_frames_compute(c->alpha, p, 1, 0, 10, 8, &f, NULL) == FK_EINVAL);
  CHECK(fk_frames_compute(c->alpha, p, 0, INFINITY, 10, 8, &f, NULL) == FK_EINVAL);
  CHECK(fk_frames_compute(c->alpha, p, 0, 1, 10, 5, &f, NULL) == FK_EINVAL);
  CHECK(f.t == NULL);
}

int main(void) {
  test_helix();
  test_frame_bars();
  test_twisted_cubic();
  test_twisted_cubic_far_out();
  test_viviani();
  test_degenerate();
  test_arclength();
  test_bad_arguments();
  test_honest_everywhere();
  return fk_check_failures();
}
