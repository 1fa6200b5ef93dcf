/* The step search (step.h) and the check (diff.h) against exact
 * derivatives and invariances:
 *   the step does not depend on where t is (a shift by 1e4 changes it by
 *   at most two search steps, a factor 2), and scales with the parameter;
 *   a search that starts far above the curve's scale, where a sinusoid
 *   sampled near multiples of its period looks smooth (aliasing), still
 *   ends at a step whose derivatives are right within their bars;
 *   a stencil that would leave a range where alpha is undefined is made
 *   one-sided, and stays honest;
 *   a curve that is not smooth at t (|t|^(3/2) has no second derivative
 *   at 0) has no verified step: the search says so;
 *   a jet at a step far too large fails the check;
 *   the pilots (src/core/pilots.h, internal) are refined until neighbouring
 *   verified steps are within a factor 2 or two sample spacings apart.
 * Helix (cos t, sin t, t/2): alpha' = (-sin, cos, 1/2), alpha'' = (-cos,
 * -sin, 0), alpha''' = (sin, -cos, 0). */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "helix_exact.h"
#include "frenetkit/diff.h"
#include "frenetkit/step.h"
#include "../../src/core/pilots.h"


/* Every component of derivatives 1..3 within its bar. */
static int honest(const fk_jet *j, double t0) {
  for (int m = 1; m <= 3; m++) {
    const fk_vec3 w = exact(m, t0);
    if (!(fabs(j->d[m].x - w.x) <= j->err[m].x && fabs(j->d[m].y - w.y) <= j->err[m].y &&
          fabs(j->d[m].z - w.z) <= j->err[m].z))
      return 0;
  }
  return 1;
}

static void test_shift_invariant(void) {
  for (int p = 2; p <= 8; p += 2) {
    fk_diff d;
    CHECK(fk_diff_init(&d, p) == 0);
    for (int k = 0; k < 20; k++) {
      const double t = 0.3 * k + 0.1;
      fk_jet a, b;
      CHECK(fk_step_jet(&d, helix, NULL, t, 2 * FK_PI, &a) == 0);
      CHECK(fk_step_jet(&d, helix, NULL, t + 1e4, 2 * FK_PI, &b) == 0);
      CHECK(honest(&a, t));
      CHECK(honest(&b, t + 1e4));
      /* within two search steps, a factor 2: near the best step the merit
       * is flat (order 2: truncation ~ h^2 against rounding ~ h^-3 change
       * their sum by 5% per 2^(1/2)), so the noise estimates' spread, and
       * the rounding of t + j h at 1e4, may move the choice by a step */
      if (!(b.h <= 2 * a.h * (1 + 1e-12) && a.h <= 2 * b.h * (1 + 1e-12)))
        printf("order %d t %g: step %g, at t + 1e4 %g\n", p, t, a.h, b.h);
      CHECK(b.h <= 2 * a.h * (1 + 1e-12) && a.h <= 2 * b.h * (1 + 1e-12));
    }
  }
}

/* alpha(s t) has derivatives s^m alpha^(m): the step found scales as 1/s
 * (the steps searched, size / R 2^(-k/2), scale exactly). */
static double s_scale = 1;
static fk_vec3 helix_scaled(double t, const void *ctx) {
  (void)ctx;
  return exact(0, s_scale * t);
}
static void test_parameter_scaling(void) {
  fk_diff d;
  CHECK(fk_diff_init(&d, 8) == 0);
  fk_jet a, b;
  const double t = 0.7;
  s_scale = 1;
  CHECK(fk_step_jet(&d, helix_scaled, NULL, t, 2 * FK_PI, &a) == 0);
  s_scale = 1024; /* a power of 2: the nodes scale exactly too */
  CHECK(fk_step_jet(&d, helix_scaled, NULL, t / 1024, 2 * FK_PI / 1024, &b) == 0);
  CHECK_REL(b.h, a.h / 1024, 1e-12);
  CHECK_REL(b.d[1].y / 1024, a.d[1].y, 1e-9);
}

/* The pilots' first searches on ranges [0, L], L = 50 q, q = 1, 4, ...,
 * 199 (17 pilots, h_max = L / 2R, up to 1658 = 264 periods): the searches start
 * where the helix's differences are attenuated as 1/h and look straight,
 * and pass steps that are near multiples of its period, where cos at the
 * nodes t + i h / 2 looks like a slow curve at h, h / 2, h / 4, ... alike
 * (the old search took 118 at L = 1000, order 2, and 201 = 64.0 pi at L =
 * 4550, order 4: alpha' off by 0.95 with bars of 1e-11). Every search ends
 * at a step below the helix's scale, with honest derivatives. */
static void test_aliasing(void) {
  int searches = 0, dishonest = 0;
  for (int p = 2; p <= 8; p += 2) {
    fk_diff d;
    CHECK(fk_diff_init(&d, p) == 0);
    for (int q = 1; q <= 199; q += 3) {
      const double L = 50.0 * q;
      for (int k = 0; k < 17; k++) {
        const double t = L * (k + 0.5) / 17;
        fk_jet j;
        CHECK(fk_step_search(&d, helix, NULL, t, 0, L, 1, L / (2 * fk_diff_half_width(&d)), &j,
                             NULL) == 0);
        searches++;
        if (!(j.h < 0.2 && honest(&j, t))) {
          if (dishonest++ < 5) printf("order %d [0, %g] t %g: step %g dishonest\n", p, L, t, j.h);
        }
      }
    }
  }
  printf("aliasing: %d of %d searches dishonest\n", dishonest, searches);
  CHECK(dishonest == 0);
}

/* The check itself: at a step of the order of the period the jet is
 * wrong and its bar does not cover it; the check must fail. */
static void test_check_fails_far_out(void) {
  fk_diff d;
  CHECK(fk_diff_init(&d, 8) == 0);
  int caught = 0, lying = 0;
  for (int k = 0; k < 50; k++) {
    const double t = 0.37 * k, h = 1.0 + 0.05 * k;
    fk_jet j;
    CHECK(fk_diff_at(&d, helix, NULL, t, h, &j) == 0);
    if (!honest(&j, t)) {
      lying++;
      caught += !j.verified;
    }
  }
  printf("check: %d of %d dishonest jets at h ~ 1..3.5 caught\n", caught, lying);
  CHECK(lying > 0 && caught == lying);
}

/* sqrt(1 - t) is undefined past t = 1: near the end the stencil is moved
 * inside [0, 1]; derivatives -(1/2)(1-t)^(-1/2), -(1/4)(1-t)^(-3/2),
 * -(3/8)(1-t)^(-5/2). */
static fk_vec3 root(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, t * t, sqrt(1 - t)};
}
static void test_one_sided_domain(void) {
  for (int p = 2; p <= 8; p += 2) {
    fk_diff d;
    CHECK(fk_diff_init(&d, p) == 0);
    const double t = 0.9;
    fk_jet j;
    CHECK(fk_step_search(&d, root, NULL, t, 0, 0.9, 0, 0.9 / (2 * fk_diff_half_width(&d)), &j,
                         NULL) == 0);
    const double u = 1 - t, want[4] = {0, -0.5 / sqrt(u), -0.25 / (u * sqrt(u)),
                                       -0.375 / (u * u * sqrt(u))};
    for (int m = 1; m <= 3; m++) {
      CHECK_NEAR(j.d[m].z, want[m], j.err[m].z);
      CHECK(j.err[m].z <= 1e-3 * fabs(want[m])); /* and useful */
    }
  }
}

/* |t|^(3/2): alpha'' = (3/4)|t|^(-1/2) has no value at 0, so no step can
 * be verified there. */
static fk_vec3 kink(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, pow(fabs(t), 1.5), 0};
}
static void test_not_smooth(void) {
  fk_diff d;
  CHECK(fk_diff_init(&d, 4) == 0);
  fk_jet j;
  CHECK(fk_step_jet(&d, kink, NULL, 0.0, 1.0, &j) == 1);
  CHECK(!j.verified);
}

/* A bump of width w = 0.01 at t = 0 (y = 1 / (1 + (t/w)^2)) on [-1, 1]:
 * the best step is ~100 times smaller at the bump than at the ends, so the
 * 17 first pilots' steps jump by more than a factor 2 next to it, and
 * refinement must add pilots until every pair of neighbouring verified
 * pilots is within pilots.h's factor 2 (or 2 dt apart). */
static fk_vec3 bump(double t, const void *ctx) {
  (void)ctx;
  const double u = t / 0.01;
  return (fk_vec3){t, 1 / (1 + u * u), 0.1 * t * t * t};
}
static void test_pilots_refined(void) {
  fk_diff d;
  CHECK(fk_diff_init(&d, 8) == 0);
  const double t0 = -1, t1 = 1, dt = (t1 - t0) / 9999;
  fk_pilots p;
  CHECK(fk_pilots_find(&d, bump, NULL, t0, t1, &p, NULL) == FK_OK);
  const size_t first = p.n;
  CHECK(fk_pilots_refine(&d, bump, NULL, t0, t1, dt, &p, NULL) == FK_OK);
  CHECK(p.n > first);
  int apart = 0;
  for (size_t i = 0; i + 1 < p.n; i++) {
    CHECK(p.t[i] < p.t[i + 1]);
    const double a = p.h[i], b = p.h[i + 1];
    if (isnan(a) || isnan(b) || !(p.t[i + 1] - p.t[i] > 2 * dt)) continue;
    apart += a > 2 * b || b > 2 * a;
  }
  printf("pilots: %zu first, %zu refined, %d neighbours more than a factor 2 apart\n", first,
         p.n, apart);
  CHECK(apart == 0);
  fk_pilots_free(&p);
}

int main(void) {
  test_shift_invariant();
  test_parameter_scaling();
  test_aliasing();
  test_check_fails_far_out();
  test_one_sided_domain();
  test_not_smooth();
  test_pilots_refined();
  return fk_check_failures();
}
