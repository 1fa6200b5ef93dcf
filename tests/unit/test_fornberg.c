/* Fornberg weights against the closed-form stencils and against exactness
 * on polynomials (the defining property). */
#include <float.h>
#include <math.h>

#include "check.h"
#include "frenetkit/fornberg.h"

/* Weights are rational numbers of size <= ~2 computed in a handful of
 * operations each: a few eps. */
#define WEIGHT_TOL (8 * DBL_EPSILON)

static void expect(int deriv, int r, const double *want) {
  double w[FK_FORNBERG_MAX_POINTS];
  CHECK(fk_central_weights(deriv, r, w) == 0);
  for (int j = 0; j < 2 * r + 1; j++) CHECK_NEAR(w[j], want[j], WEIGHT_TOL);
}

int main(void) {
  expect(1, 1, (double[]){-0.5, 0, 0.5});
  expect(1, 2, (double[]){1.0 / 12, -2.0 / 3, 0, 2.0 / 3, -1.0 / 12});
  expect(2, 1, (double[]){1, -2, 1});
  expect(2, 2, (double[]){-1.0 / 12, 4.0 / 3, -5.0 / 2, 4.0 / 3, -1.0 / 12});
  expect(3, 2, (double[]){-0.5, 1, 0, -1, 0.5});
  expect(1, 4, (double[]){1.0 / 280, -4.0 / 105, 1.0 / 5, -4.0 / 5, 0, 4.0 / 5,
                          -1.0 / 5, 4.0 / 105, -1.0 / 280});

  /* Non-uniform nodes: n weights differentiate every polynomial of degree
   * < n exactly. p(x) = (x - 0.3)^k, k < n, derivative m at x0 = 0.1. The
   * sums have terms up to ~1e3 here (nodes 0.07 apart), so allow 1e3 eps
   * relative to the largest term, scaled by the size of the result. */
  const double x[] = {-0.2, -0.11, 0.0, 0.07, 0.2, 0.26, 0.4};
  const int n = 7;
  for (int m = 1; m <= 3; m++) {
    double w[FK_FORNBERG_MAX_POINTS];
    CHECK(fk_fornberg_weights(0.1, x, n, m, w) == 0);
    for (int k = 0; k < n; k++) {
      double got = 0, scale = 0;
      for (int j = 0; j < n; j++) {
        got += w[j] * pow(x[j] - 0.3, k);
        scale += fabs(w[j]);
      }
      double want = 0; /* d^m/dx^m (x - 0.3)^k at 0.1 */
      if (k >= m) {
        want = 1;
        for (int i = 0; i < m; i++) want *= k - i;
        want *= pow(0.1 - 0.3, k - m);
      }
      CHECK_NEAR(got, want, 1e3 * DBL_EPSILON * (scale + fabs(want)));
    }
  }

  /* Edge cases: too few nodes, coincident nodes. */
  double w[FK_FORNBERG_MAX_POINTS];
  CHECK(fk_fornberg_weights(0, x, 2, 3, w) == -1);
  const double dup[] = {0, 1, 1};
  CHECK(fk_fornberg_weights(0, dup, 3, 1, w) == -1);
  CHECK(fk_central_weights(1, 20, w) == -1);
  return fk_check_failures();
}
