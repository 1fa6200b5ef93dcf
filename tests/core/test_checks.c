/* checks.h against closed forms.
 *
 * The limits (23.45) of the twisted cubic's frame, measured by the same
 * numerical differentiation, against the closed form of the frame:
 *   T = (1, 2t, 3t^2) / |.|,  B = (6t^2, -6t, 2) / |.|,  N = B x T,
 * whence |B - (1,0,0)| ~ 1/t and |N - (0,-1,0)| ~ sqrt(13)/(3t): the
 * observed rate of convergence is 1.
 *
 * Whether the samples decide the homotopy class (fk_lift_max_turn):
 *   the circular helix (cos t, sin t, c t) over k turns, n samples: its
 *   frame turns about the axis at 1/w per unit length, w = sqrt(1 + c^2),
 *   so by exactly 2 pi k / (n - 1) between samples; F(t) = R_z(t) F(0),
 *   q(t) = (cos t/2 + k sin t/2) q(0): the lift ends at (-1)^k q(0).
 *   Decided iff 2 pi k / (n - 1) < FK_LIFT_TURN_MAX = pi/2, i.e.
 *   n - 1 > 4 k: one turn needs n >= 6. Two samples over one turn (frames
 *   equal, step 0) are the reproducer of the helix's wrong class.
 *   Viviani's curve over [0, 4 pi]: its class from the closed-form frames
 *   lifted densely; its total turn, integral |omega| ds, by Simpson's rule
 *   on the closed-form kappa, tau.
 *
 * Extremes and verdicts with bars: hand-set values and bars, the answers
 * worked out by hand beside each case. */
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

static void exact_frame(double t, fk_vec3 *N, fk_vec3 *B) {
  fk_vec3 T, b;
  fk_vec3_unit((fk_vec3){1, 2 * t, 3 * t * t}, &T);
  fk_vec3_unit((fk_vec3){6 * t * t, -6 * t, 2}, &b);
  *B = b;
  *N = fk_vec3_cross(b, T);
}

static void test_limits(void) {
  puts("twisted cubic: the limits (23.45) and the loop with F_inf adjoined");
  const fk_curve *c = fk_catalog_find("twisted_cubic");
  CHECK(c->has_limit_frame);
  const fk_mat3 L = c->limit_frame;
  const fk_vec3 N_inf = {L.m[0][1], L.m[1][1], L.m[2][1]};
  const fk_vec3 B_inf = {L.m[0][2], L.m[1][2], L.m[2][2]};
  CHECK(N_inf.y == -1 && B_inf.x == 1); /* (23.45) as stated */

  double t[12];
  for (int i = 0; i < 6; i++) t[i] = -pow(10, i + 1), t[6 + i] = pow(10, i + 1);
  fk_limit_row rows[12];
  CHECK(fk_limit_table(c->alpha, NULL, 8, N_inf, B_inf, t, 12, rows) == FK_OK);
  for (int i = 0; i < 12; i++) {
    fk_vec3 N, B;
    exact_frame(t[i], &N, &B);
    /* The closed form itself, in double, is good to ~1e-16 absolute, far
     * below dN ~ 1e-6 at |t| = 1e6; the error bars must cover the
     * difference, and be small enough to show the limit: below dN / 100. */
    double dN = fk_vec3_dist(N, N_inf), dB = fk_vec3_dist(B, B_inf);
    CHECK(!rows[i].degenerate);
    CHECK_NEAR(rows[i].dN, dN, rows[i].dN_error + 4 * DBL_EPSILON);
    CHECK_NEAR(rows[i].dB, dB, rows[i].dB_error + 4 * DBL_EPSILON);
    CHECK(rows[i].dN_error < 1e-2 * dN && rows[i].dB_error < 1e-2 * dB);
    /* Rate 1 from the asymptotics above: |t| >= 100 is within 1% of it. */
    if (fabs(t[i]) >= 100) {
      CHECK_NEAR(rows[i].rate_N, 1.0, 1e-2);
      CHECK_NEAR(rows[i].rate_B, 1.0, 1e-2);
    }
  }
  CHECK(isnan(rows[0].rate_N) && isnan(rows[6].rate_N));

  /* Section 23.7: adjoining F_inf closes t -> F(t) into a loop in SO(3).
   * Its class, independently: lift the closed-form frames (T, N, B above)
   * along the same loop t = tan(s), s in (-pi/2, pi/2), from F_inf back to
   * F_inf. The numerical loop must agree, and its sampling resolve it
   * (steps far below pi/2). */
  fk_quat q_inf = fk_quat_from_mat3(L), q = q_inf;
  for (int i = 0; i <= 20000; i++) {
    fk_quat next = q_inf;
    if (i < 20000) {
      double s = -0.5 * FK_PI + FK_PI * (i + 0.5) / 20000, tt = tan(s);
      fk_vec3 Nc, Bc, Tc;
      exact_frame(tt, &Nc, &Bc);
      fk_vec3_unit((fk_vec3){1, 2 * tt, 3 * tt * tt}, &Tc);
      next = fk_quat_from_mat3(fk_mat3_from_cols(Tc, Nc, Bc));
    }
    if (fk_quat_dot(next, q) < 0) next = fk_quat_neg(next);
    q = next;
  }
  const int exact_closed = fk_lift_closed(q_inf, q);
  int closed;
  double gap;
  CHECK(fk_limit_loop_lift(c->alpha, NULL, 8, L, 4000, &closed, &gap) == FK_OK);
  CHECK(gap < 0.1);
  CHECK(closed == exact_closed);
  /* Two interior samples, t = tan(+-pi/4) = +-1: there kappa = sqrt(76) /
   * 14^1.5 = 0.166, tau = 12/76 = 0.158, v = sqrt(14), dt/ds = 2, so the
   * frame turns at ~1.72 rad per unit s, over steps of pi/2: ~2.7 rad,
   * beyond FK_LIFT_TURN_MAX: no class. */
  CHECK(fk_limit_loop_lift(c->alpha, NULL, 8, L, 2, &closed, &gap) == FK_OK);
  CHECK(closed == -1);
}


/* The helix (a = b = 1, c = 0.5) over `turns` turns at n samples; *want
 * gets the closed-form turn between samples, 2 pi turns / (n - 1). */
static fk_closure helix_closure(int turns, size_t n, double *want) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[3] = {1, 1, 0.5};
  fk_frames f;
  fk_closure cl = {0};
  *want = 2 * FK_PI * turns / (double)(n - 1);
  if (fk_frames_compute(c->alpha, p, 0, 2 * FK_PI * turns, n, 8, &f, NULL) != FK_OK) {
    CHECK(!"helix frames");
    return cl;
  }
  cl = fk_frames_closure(&f);
  fk_frames_free(&f);
  return cl;
}

/* Includes the reproducer of the bug 'helix two samples homotopy' (its CLI
 * test is tests/cli/test_cmd_analyze_coarse_lift_undecided.py): analyze
 * helix -n 2 said "closes: null-homotopic" (its two frames are equal, a
 * step of 0), where one turn ends at -q and 2 samples cannot tell. */
static void test_helix_lift_decided(void) {
  puts("helix: the homotopy class only where the samples follow the frame");
  static const struct { int turns; size_t n; int decided; } cases[] = {
      {1, 2, 0}, {1, 3, 0}, {1, 4, 0}, /* 2 pi, pi, 2.09 (n = 5: pi/2, the edge) */
      {1, 6, 1}, {1, 8, 1}, {1, 100, 1},          /* 1.26, 0.90, 0.063 */
      {2, 3, 0}, {3, 4, 0}, /* samples a whole turn apart: equal frames */
      {3, 100, 1},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    double want = 0;
    fk_closure cl = helix_closure(cases[k].turns, cases[k].n, &want);
    printf("  %d turn(s), n = %3zu: max step %.3g, max turn %.3g (closed form %.3g), %s\n",
           cases[k].turns, cases[k].n, cl.max_step, cl.max_turn, want,
           cl.lift_defined ? (cl.lift_closed ? "closes" : "ends at -q") : "undecided");
    /* The estimate is exact for the helix (a constant rate) up to the
     * rate's bars (~1e-11 per unit length) times the length (<= 21) and
     * the arclength's error (~1e-11): 1e-9. */
    CHECK_NEAR(cl.max_turn, want, 1e-9);
    CHECK(cl.rotation_closed);
    CHECK(cl.lift_defined == cases[k].decided);
    /* decided: (-1)^turns q(0); undecided: no class */
    CHECK(cl.lift_closed == (cases[k].decided && cases[k].turns % 2 == 0));
  }
}

/* Viviani's curve, a = 1: alpha' = (-sin t, cos t, cos(t/2)), alpha'' =
 * (-cos t, -sin t, -sin(t/2)/2), alpha''' = (sin t, -cos t, -cos(t/2)/4). */
static void viviani_jet(double t, fk_vec3 d[3]) {
  d[0] = (fk_vec3){-sin(t), cos(t), cos(0.5 * t)};
  d[1] = (fk_vec3){-cos(t), -sin(t), -0.5 * sin(0.5 * t)};
  d[2] = (fk_vec3){sin(t), -cos(t), -0.25 * cos(0.5 * t)};
}

static fk_quat viviani_q(double t) {
  fk_vec3 d[3], T, B;
  viviani_jet(t, d);
  fk_vec3_unit(d[0], &T);
  fk_vec3_unit(fk_vec3_cross(d[0], d[1]), &B);
  return fk_quat_from_mat3(fk_mat3_from_cols(T, fk_vec3_cross(B, T), B));
}

/* The frame's angular speed per unit t: sqrt(kappa^2 + tau^2) |alpha'|. */
static double viviani_rate(double t) {
  fk_vec3 d[3];
  viviani_jet(t, d);
  fk_vec3 c = fk_vec3_cross(d[0], d[1]);
  double v = fk_vec3_norm(d[0]), cc = fk_vec3_dot(c, c);
  double kap = sqrt(cc) / (v * v * v), tau = fk_vec3_dot(c, d[2]) / cc;
  return hypot(kap, tau) * v;
}

static void test_viviani_lift(void) {
  puts("Viviani's curve: its class where decided, none from too few samples");
  /* closed form: the lift of the exact frames over 20000 steps of 4 pi /
   * 20000 (each turns the frame < 0.01 rad, far below pi/2) */
  fk_quat q0 = viviani_q(0), q = q0;
  for (int i = 1; i <= 20000; i++) {
    fk_quat next = viviani_q(4 * FK_PI * i / 20000.0);
    if (fk_quat_dot(next, q) < 0) next = fk_quat_neg(next);
    q = next;
  }
  const int exact_closed = fk_lift_closed(q0, q);
  /* the total turn, Simpson on 2000 panels of a smooth periodic integrand
   * (far more accurate than the factor 1.7 used below) */
  double total = 0, h = 4 * FK_PI / 2000;
  for (int j = 0; j <= 2000; j++)
    total += (j == 0 || j == 2000 ? 1 : (j % 2 ? 4 : 2)) * viviani_rate(j * h);
  total *= h / 3;
  printf("  closed form: lift %s, total turn %.4f rad\n",
         exact_closed ? "closes" : "ends at -q", total);
  const fk_curve *c = fk_catalog_find("viviani");
  double a = 1;
  static const size_t ns[] = {2, 3, 5, 1000};
  for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
    fk_frames f;
    if (fk_frames_compute(c->alpha, &a, 0, 4 * FK_PI, ns[k], 8, &f, NULL) != FK_OK) {
      CHECK(!"viviani frames");
      continue;
    }
    fk_closure cl = fk_frames_closure(&f);
    const double mean = total / (double)(ns[k] - 1);
    printf("  n = %4zu: mean turn per step %.3g, max turn %.3g: %s\n", ns[k], mean,
           cl.max_turn, cl.lift_defined ? (cl.lift_closed ? "closes" : "ends at -q")
                                        : "undecided");
    CHECK(cl.rotation_closed);
    if (ns[k] <= 5) {
      /* on average each step turns the frame by 1.7 x the limit or more:
       * the samples cannot follow it, whatever the estimate's details */
      CHECK(mean >= 1.7 * FK_LIFT_TURN_MAX);
      CHECK(!cl.lift_defined && !cl.lift_closed);
    } else {
      CHECK(cl.lift_defined && cl.lift_closed == exact_closed);
    }
    fk_frames_free(&f);
  }
}

int main(void) {
  test_limits();
  test_helix_lift_decided();
  test_viviani_lift();
  return fk_check_failures();
}
