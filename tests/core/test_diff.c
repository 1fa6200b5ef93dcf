/* Central differences and their error bounds against exact derivatives.
 * Helix (cos t, sin t, t/2): alpha' = (-sin, cos, 1/2), alpha'' = (-cos,
 * -sin, 0), alpha''' = (sin, -cos, 0). The bounds must cover the true error
 * in every component (honest) and stay within USEFUL of the worst true
 * error (useful). USEFUL from diff.h's bound: the truncation part is
 * 2 |D_p - D_q| ~ 2 |T_p|; the rounding part is K sigma (||w_p|| + 2
 * ||w_p - w_q||) <= 6 * 3 ||w_p|| sigma, 18 times the rms rounding of D_p,
 * while the worst of 500 normal errors is ~3 rms: so the largest bar is at
 * most ~6 times the largest error where rounding dominates, 2 (plus the
 * next order) where truncation does. 100 leaves a factor 16 for the
 * arithmetic's own term (ARITH, a worst case) and for components whose
 * true error happens to be small at every sample. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "helix_exact.h"
#include "frenetkit/curve.h"
#include "frenetkit/diff.h"
#include "frenetkit/frames.h"
#include "frenetkit/frenet.h"
#include "frenetkit/step.h"

#define USEFUL 100.0


static void check_component(double got, double want, double bound, double *worst,
                            double *worst_bound) {
  double e = fabs(got - want);
  if (!(e <= bound)) CHECK_NEAR(got, want, bound);
  if (e > *worst) *worst = e;
  if (bound > *worst_bound) *worst_bound = bound;
}

/* Every order, at its own step, over two periods of samples. */
static void test_bounds_cover_helix(void) {
  for (int p = 2; p <= 8; p += 2) {
    fk_diff d;
    CHECK(fk_diff_init(&d, p) == 0);
    CHECK(fk_diff_half_width(&d) == p / 2 + 2);
    double worst[4] = {0}, bound[4] = {0};
    for (int i = 0; i < 500; i++) {
      double t = -6.0 + 12.0 * i / 499;
      fk_jet j;
      CHECK(fk_step_jet(&d, helix, NULL, t, 2 * FK_PI, &j) == 0);
      for (int m = 1; m <= 3; m++) {
        fk_vec3 w = exact(m, t);
        check_component(j.d[m].x, w.x, j.err[m].x, &worst[m], &bound[m]);
        check_component(j.d[m].y, w.y, j.err[m].y, &worst[m], &bound[m]);
        check_component(j.d[m].z, w.z, j.err[m].z, &worst[m], &bound[m]);
      }
    }
    printf("order %d: worst error (bound) d1 %.1e (%.1e) d2 %.1e (%.1e) d3 %.1e (%.1e)\n", p,
           worst[1], bound[1], worst[2], bound[2], worst[3], bound[3]);
    for (int m = 1; m <= 3; m++) CHECK(bound[m] <= USEFUL * worst[m]);
  }
}

/* A cubic is differentiated exactly by order >= 4 (the truncation terms
 * involve alpha^(5) and up), so only rounding is left, and order 2's
 * truncation error of alpha' is exactly h^2 alpha''' / 6. */
static fk_vec3 cubic(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, t * t, t * t * t};
}
static void test_cubic_exactness(void) {
  fk_diff d;
  fk_jet j;
  const double t = 0.7, h = 0.1;
  CHECK(fk_diff_init(&d, 4) == 0);
  CHECK(fk_diff_at(&d, cubic, NULL, t, h, &j) == 0);
  /* values ~1, weights summing to ~S_m: rounding ~ 100 eps / h^m */
  CHECK_NEAR(j.d[1].z, 3 * t * t, 100 * DBL_EPSILON / h);
  CHECK_NEAR(j.d[2].z, 6 * t, 100 * DBL_EPSILON / (h * h));
  CHECK_NEAR(j.d[3].z, 6.0, 100 * DBL_EPSILON / (h * h * h));
  CHECK(fk_diff_init(&d, 2) == 0);
  CHECK(fk_diff_at(&d, cubic, NULL, t, h, &j) == 0);
  CHECK_NEAR(j.d[1].z, 3 * t * t + h * h, 100 * DBL_EPSILON / h);
  CHECK(fabs(j.d[1].z - 3 * t * t) <= j.err[1].z);
}

/* The measurement: differences on the sampling grid itself (h =
 * 2 pi / 10^6) leave torsion worse than 1e-3 at order 8, while the step
 * chosen independently of the sampling reaches ~1e-12. The bars stay
 * honest in both cases. */
static void test_fine_grid_is_bad_and_bars_say_so(void) {
  fk_diff d;
  fk_jet j;
  fk_frenet f;
  CHECK(fk_diff_init(&d, 8) == 0);
  const double tau = 0.4, t = 1.0; /* c / (a^2 + c^2) with a = 1, c = 1/2 */
  CHECK(fk_diff_at(&d, helix, NULL, t, 2 * FK_PI / 1e6, &j) == 0);
  fk_frenet_from_jet(&j, &f);
  CHECK(fabs(f.torsion - tau) > 1e-3);
  CHECK(fabs(f.torsion - tau) <= f.torsion_error);
  CHECK(fk_step_jet(&d, helix, NULL, t, 2 * FK_PI, &j) == 0);
  fk_frenet_from_jet(&j, &f);
  CHECK(fabs(f.torsion - tau) < 1e-11);
}

/* The step depends on the curve, not on the number of samples: 10^3 and
 * 10^5 samples of the helix use the same step up to the grid rounding
 * (within 1/8), and keep the 1e-9. */
static void test_step_independent_of_sampling(void) {
  double p[3] = {1, 1, 0.5};
  const fk_curve *c = fk_catalog_find("helix");
  fk_frames a, b;
  CHECK(fk_frames_compute(c->alpha, p, 0, 2 * FK_PI, 1000, 8, &a, NULL) == FK_OK);
  CHECK(fk_frames_compute(c->alpha, p, 0, 2 * FK_PI, 100000, 8, &b, NULL) == FK_OK);
  CHECK(fabs(a.step - b.step) <= 0.125 * a.step);
  for (size_t i = 0; i < b.n; i++) {
    if (!(fabs(b.torsion[i] - 0.4) <= 0.4e-9)) {
      CHECK_NEAR(b.torsion[i], 0.4, 0.4e-9);
      break;
    }
  }
  fk_frames_free(&a);
  fk_frames_free(&b);
}

/* Bad orders are refused. */
static void test_edges(void) {
  fk_diff d;
  CHECK(fk_diff_init(&d, 3) == -1 && fk_diff_init(&d, 10) == -1 && fk_diff_init(&d, 0) == -1);
}

int main(void) {
  test_bounds_cover_helix();
  test_cubic_exactness();
  test_fine_grid_is_bad_and_bars_say_so();
  test_step_independent_of_sampling();
  test_edges();
  return fk_check_failures();
}
