/* Fornberg weights against the exact central stencils (exact_stencils.h,
 * r = 1..6: orders up to 12 for derivatives 1 and 2, up to 10 for the third,
 * which covers every stencil of diff.c's orders 2..8 and their estimates at
 * order p + 2), and against exactness on polynomials on non-uniform nodes
 * (the defining property). */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "exact_stencils.h"
#include "frenetkit/fornberg.h"

/* The recurrence's rounding, to first order. On the integer nodes -r..r
 * with x0 = 0 every node difference (c3, c4, c5) and every product of them
 * (c1, c2 <= (2r)! = 12! < 2^53) is an exact integer, so rounding enters
 * only in the updates c <- (c4 c - k c') / c3 and the new node's
 * c1 (k c' - c5 c) / c2: at most 4 roundings (two products, a difference, a
 * quotient), each of relative size u = eps/2. A weight passes through at
 * most n - 1 of them (one per later node), so
 *   |w_computed - w_exact| <= 4 (n - 1) u max|w| = 2 (n - 1) eps max|w|,
 * measured against the largest weight of the stencil because the centre
 * weight of an odd derivative is exactly 0 and is computed as a difference
 * of terms of that size. The exact weight itself is rounded once (half an
 * ulp, inside the bound). This is a first-order model: the recurrence
 * passes through the weights of one-sided sub-stencils (nodes -r..-r+i),
 * up to 25x larger than the final ones for r = 6, and the model assumes
 * their rounding cancels as the exact values do. Measured on these
 * stencils: at most 16 eps max|w| (raw fk_fornberg_weights, m = 3, r = 6)
 * against the bound's 24; 3.4 after fk_central_weights' symmetrisation. */
static double stencil_tol(int n, double max_w) { return 2.0 * (n - 1) * DBL_EPSILON * max_w; }

/* The table as typed satisfies the moment conditions sum_j w_j j^k =
 * m! [k = m], k = 0..2r: a typo in any weight (>= 1e-5 relative for these
 * denominators) breaks one by far more than the rounding of the sum, which
 * is at most (n + 1) eps sum_j |w_j| |j|^k (each w_j rounded once, j^k <=
 * 6^12 < 2^53 exact, one rounding per product and per addition). */
static void test_table_is_exact(void) {
  for (int s = 0; s < FK_EXACT_STENCIL_COUNT; s++) {
    const fk_exact_stencil *e = &fk_exact_stencils[s];
    const int m = e->deriv, r = e->half_width, n = 2 * r + 1;
    for (int k = 0; k <= 2 * r; k++) {
      double sum = 0, mag = 0;
      for (int j = -r; j <= r; j++) {
        double jk = 1; /* j^k, exact */
        for (int i = 0; i < k; i++) jk *= j;
        const double term = fk_exact_weight(e, j) * jk;
        sum += term;
        mag += fabs(term);
      }
      const double want = k == m ? (m == 1 ? 1 : m == 2 ? 2 : 6) : 0;
      CHECK_NEAR(sum, want, (n + 1) * DBL_EPSILON * mag);
    }
  }
}

/* fk_central_weights (symmetrised) and fk_fornberg_weights (raw, on the
 * same nodes) against every tabled stencil. */
static void test_central_stencils(void) {
  for (int s = 0; s < FK_EXACT_STENCIL_COUNT; s++) {
    const fk_exact_stencil *e = &fk_exact_stencils[s];
    const int m = e->deriv, r = e->half_width, n = 2 * r + 1;
    double x[FK_FORNBERG_MAX_POINTS], wc[FK_FORNBERG_MAX_POINTS], wf[FK_FORNBERG_MAX_POINTS];
    for (int j = 0; j < n; j++) x[j] = j - r;
    CHECK(fk_central_weights(m, r, wc) == 0);
    CHECK(fk_fornberg_weights(0.0, x, n, m, wf) == 0);
    double max_w = 0, worst_c = 0, worst_f = 0;
    for (int j = -r; j <= r; j++) max_w = fmax(max_w, fabs(fk_exact_weight(e, j)));
    const double tol = stencil_tol(n, max_w);
    for (int j = -r; j <= r; j++) {
      const double want = fk_exact_weight(e, j);
      CHECK_NEAR(wc[j + r], want, tol);
      CHECK_NEAR(wf[j + r], want, tol);
      worst_c = fmax(worst_c, fabs(wc[j + r] - want));
      worst_f = fmax(worst_f, fabs(wf[j + r] - want));
    }
    /* fk_central_weights imposes the symmetry exactly (fornberg.h) */
    for (int j = 1; j <= r; j++)
      CHECK(wc[r + j] == (m % 2 ? -wc[r - j] : wc[r - j]));
    if (m % 2) CHECK(wc[r] == 0.0);
    if (r >= 5)
      printf("m = %d, r = %d: error %.1f (central), %.1f (raw) eps max|w|, bound %.0f\n", m, r,
             worst_c / (DBL_EPSILON * max_w), worst_f / (DBL_EPSILON * max_w),
             tol / (DBL_EPSILON * max_w));
  }
}

/* Non-uniform nodes (the defining property) and the edge cases. */
static void test_nonuniform_and_edges(void) {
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
}

int main(void) {
  test_table_is_exact();
  test_central_stencils();
  test_nonuniform_and_edges();
  return fk_check_failures();
}
