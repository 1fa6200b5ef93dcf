/* test_diff_noise.c -- the noise part of diff.h's error bar, and why it has
 * the term 2 ||w_p - w_q||.
 *
 * diff.h: D_p = alpha^(m) + T_p + E_p (truncation, rounding), likewise D_q
 * at order q = p + 2. The truncation is estimated from D_p - D_q = (T_p -
 * T_q) + (E_p - E_q): with |T_q| <= |T_p| / 2,
 *   |T_p| <= 2 |T_p - T_q| <= 2 |D_p - D_q| + 2 |E_p - E_q|,
 * so the bar is 2 |D_p - D_q| + K sigma (||w_p|| + 2 ||w_p - w_q||) / h^m:
 * the second term covers E_p itself, the third the noise that the
 * truncation estimate carries. This file checks
 *   1. the bar's noise gain is ||w_p|| + 2 ||w_p - w_q||, from the exact
 *      stencils (exact_stencils.h), for every order and derivative;
 *   2. a case where the estimate's noise matters: without the term the bar
 *      is dishonest at a measurable fraction of samples, with it at none.
 *
 * Where the term matters (derived here, then measured). Take T_q = T_p / 2,
 * the edge of the assumption, and |T_p| well above the noise. Then
 * 2 (D_p - D_q) = T_p + 2 (E_p - E_q): the truncation cancels from
 * error - estimate, leaving E_p - 2 (E_p - E_q) = sum_j (2 w_q - w_p)_j e_j
 * / h^m, with standard deviation sigma ||2 w_q - w_p|| / h^m. For the third
 * derivative at order 2 (the 5- and 7-point stencils) ||2 w_q - w_p|| =
 * 2.43 ||w_p||, so a bar with only K sigma ||w_p|| (K = 6, diff.c) is
 * exceeded whenever that sum passes 6 / 2.43 = 2.47 of its standard
 * deviations: a one-sided tail of 0.68% for Gaussian noise, ~0.5% for the
 * uniform noise used here (lighter tails). With the term the bar allows K sigma
 * (||w_p|| + 2 ||w_p - w_q||) = 6 * 2.45 ||w_p|| sigma, more than the sum
 * can ever reach: uniform e_j in [-sqrt3 sigma, sqrt3 sigma] give at most
 * sqrt3 sigma sum|2 w_q - w_p| = 8.76 ||w_p|| sigma, 0.596 of it, so the bar
 * stays honest unless the pooled sigma comes out 40% low (for 64 probes
 * a chi-square tail below 1e-8); and by the triangle inequality
 * |T_p + E_p| - |T_p + 2 (E_p - E_q)| <= |E_p - 2 (E_p - E_q)| this holds
 * for every size of T_p, not only a large one. Other derivatives and orders
 * have ||2 w_q - w_p|| <= 1.7 ||w_p||: a tail of 2e-4 or less, not
 * measurable; so this test uses m = 3, p = 2.
 *
 * The curve: an odd polynomial P(t) = a t^5/120 + b t^7/5040 at t = 0, so
 * P'''(0) = 0 (the truth), and with the weights of exact_stencils.h
 * (checked below on the noiseless values)
 *   T_2 = a h^2/4 + b h^4/40,   T_4 = -7 b h^4/120;
 * a = -(17/30) b h^2 gives T_4 = T_2 / 2 = -7 b h^4/120. The noise probe
 * (the 2R-th difference, even) cancels the odd P exactly at t = 0, so the
 * pooled sigma is the noise's alone. Each sample is a fresh draw of noise
 * on the same stencil; the jets are pooled in blocks of 64 as frames.c
 * does (fk_diff_pool_noise, fk_diff_bound). */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "exact_stencils.h"
#include "frenetkit/diff.h"

#define SEED 20240611u

static int half_width_of(int m, int order) { return m == 3 ? order / 2 + 1 : order / 2; }

/* The weights of derivative m, accuracy order p, on the nodes -R..R
 * (zero-padded), from the exact table. */
static void exact_padded(int m, int order, int R, double *w) {
  const int r = half_width_of(m, order);
  const fk_exact_stencil *s = fk_exact_stencil_find(m, r);
  CHECK(s != NULL);
  for (int j = -R; j <= R; j++) w[j + R] = s && j >= -r && j <= r ? fk_exact_weight(s, j) : 0;
}

static double norm(const double *w, int n) {
  double s = 0;
  for (int j = 0; j < n; j++) s += w[j] * w[j];
  return sqrt(s);
}

/* ||w_p|| and ||w_p - w_q|| of derivative m at order p. */
static void exact_norms(int m, int order, double *np, double *nd) {
  const int R = order / 2 + 2, n = 2 * R + 1;
  double wp[2 * FK_EXACT_MAX_R + 1], wq[2 * FK_EXACT_MAX_R + 1], dw[2 * FK_EXACT_MAX_R + 1];
  exact_padded(m, order, R, wp);
  exact_padded(m, order + 2, R, wq);
  for (int j = 0; j < n; j++) dw[j] = wp[j] - wq[j];
  *np = norm(wp, n);
  *nd = norm(dw, n);
}

/* 1. With zero values (no truncation) at h = 1 and sigma = 1, err[0] = K
 * and err[m] = K gain_m: their ratio is the gain. Tolerance: the library's
 * weights are within 2 (n - 1) eps max|w| of the exact ones
 * (test_fornberg), which moves a norm over n <= 13 nodes by at most
 * sqrt(13) 24 eps ||w|| = 87 eps ||w||; the sums of squares and square
 * roots, here and in diff.c, and the bar's two products add ~20 eps:
 * 128 eps relative. Dropping the term changes the gain by 7% to 145%. */
static void test_gain_is_exact(void) {
  const fk_vec3 zero[FK_DIFF_MAX_FINE] = {{0, 0, 0}};
  for (int order = 2; order <= 8; order += 2) {
    fk_diff d;
    CHECK(fk_diff_init(&d, order) == 0);
    fk_jet jet;
    fk_diff_apply(&d, zero + 2 * fk_diff_half_width(&d), NULL, 0.0, 1.0, &jet);
    fk_diff_bound(&d, &jet, (fk_vec3){1, 1, 1}, (fk_vec3){1, 1, 1});
    for (int m = 1; m <= 3; m++) {
      double np, nd;
      exact_norms(m, order, &np, &nd);
      CHECK(jet.trunc[m].x == 0 && jet.trunc[m].y == 0 && jet.trunc[m].z == 0);
      CHECK_REL(jet.err[m].x / jet.err[0].x, np + 2 * nd, 128 * DBL_EPSILON);
      CHECK_REL(jet.err[m].z / jet.err[0].z, np + 2 * nd, 128 * DBL_EPSILON);
    }
  }
}

/* 2. The estimate's noise, as derived in the header. */
#define BLOCK 64
#define BLOCKS 1000
/* |T_p| = TAU sigma ||w_p|| / h^3: large enough that T_p + 2 (E_p - E_q)
 * never changes sign (2 (E_p - E_q) has rms 2 * 0.72 sigma ||w_p|| / h^3:
 * 11 of them), so the fraction without the term is the tail derived
 * above. */
#define TAU 16.0
/* The fraction of dishonest bars without the term: the tail derived in the
 * header, P(X > K sigma ||w_p||) with X of standard deviation
 * sigma ||2 w_q - w_p||, is 0.5 erfc(K ||w_p|| / (sqrt2 ||2 w_q - w_p||))
 * for Gaussian noise (0.68% at K = 6); the uniform noise's lighter tails
 * give less (~0.5%). Required: at least MIN_TAIL_SHARE of the Gaussian
 * figure (0.2% at K = 6, 20 binomial standard deviations below the
 * expected count at 192000 samples). K is read from the bars (err[0] =
 * K sigma), so the test follows a change of diff.c's NOISE_K; it needs
 * the tail to be measurable (>= 100 expected samples, K <~ 8.5), else the
 * premise of this case is gone and it must be derived again. */
#define MIN_TAIL_SHARE 0.3
#define MIN_EXPECTED 100.0

static double P(double a, double b, double t) {
  const double t2 = t * t, t5 = t2 * t2 * t;
  return a * t5 / 120 + b * t5 * t2 / 5040;
}

static void test_estimate_noise_needs_the_term(void) {
  const int order = 2, m = 3;
  fk_diff d;
  CHECK(fk_diff_init(&d, order) == 0);
  const int R = fk_diff_half_width(&d), n = 2 * R + 1;
  const double h = 0.125, sigma = ldexp(1.0, -20), h3 = h * h * h;
  double np, nd, nx, sx = 0; /* ||w_p||, ||w_p - w_q||, ||2 w_q - w_p||, its sum|.| */
  exact_norms(m, order, &np, &nd);
  {
    double wp[2 * FK_EXACT_MAX_R + 1], wq[2 * FK_EXACT_MAX_R + 1], x[2 * FK_EXACT_MAX_R + 1];
    exact_padded(m, order, R, wp);
    exact_padded(m, order + 2, R, wq);
    for (int j = 0; j < n; j++) {
      x[j] = 2 * wq[j] - wp[j];
      sx += fabs(x[j]);
    }
    nx = norm(x, n);
  }
  const double Tp = TAU * sigma * np / h3;
  const double b = -60 * Tp / (7 * h * h * h * h), a = -17.0 / 30 * b * h * h;

  /* the construction, on the noiseless values with the exact weights */
  {
    double wp[2 * FK_EXACT_MAX_R + 1], wq[2 * FK_EXACT_MAX_R + 1], Dp = 0, Dq = 0;
    exact_padded(m, order, R, wp);
    exact_padded(m, order + 2, R, wq);
    for (int j = -R; j <= R; j++) {
      Dp += wp[j + R] * P(a, b, j * h) / h3;
      Dq += wq[j + R] * P(a, b, j * h) / h3;
    }
    /* 7 terms of size <= 1.1 |T_p|, each value P(j h) rounded a few times:
     * ~16 eps |T_p| in all; 64 eps |T_p| */
    CHECK_NEAR(Dp, Tp, 64 * DBL_EPSILON * Tp);
    CHECK_NEAR(Dq, Tp / 2, 64 * DBL_EPSILON * Tp);
  }

  fk_rng_seed(SEED);
  const double half = sqrt(3.0) * sigma; /* uniform noise of standard deviation sigma */
  const double sgn[3] = {1, -1, 1};      /* T_p of both signs */
  size_t total = 0, dishonest = 0, dishonest_without = 0;
  double K = 0; /* err[0] / sigma: diff.c's NOISE_K */
  double worst = 0; /* largest error - estimate */
  for (int blk = 0; blk < BLOCKS; blk++) {
    fk_jet jets[BLOCK];
    for (int i = 0; i < BLOCK; i++) {
      /* the stencil's nodes and the check's midpoints (diff.h: fine nodes
       * i h / 2, even |i| <= 2 R, odd |i| <= R) */
      fk_vec3 f[FK_DIFF_MAX_FINE] = {{0, 0, 0}};
      for (int j = 0; j < 4 * R + 1; j++) {
        const int q = j - 2 * R;
        if (q % 2 && (q > R || q < -R)) continue;
        const double p = P(a, b, q * 0.5 * h);
        f[j].x = sgn[0] * p + fk_rng_uniform(-half, half);
        f[j].y = sgn[1] * p + fk_rng_uniform(-half, half);
        f[j].z = sgn[2] * p + fk_rng_uniform(-half, half);
      }
      fk_diff_apply(&d, f + 2 * R, NULL, 0.0, h, &jets[i]);
    }
    const fk_vec3 pooled = fk_diff_pool_noise(jets, BLOCK);
    const fk_vec3 pooled_half = fk_diff_pool_noise_half(jets, BLOCK);
    for (int i = 0; i < BLOCK; i++) {
      fk_diff_bound(&d, &jets[i], pooled, pooled_half);
      K = jets[i].err[0].x / pooled.x;
      const double got[3] = {jets[i].d[m].x, jets[i].d[m].y, jets[i].d[m].z};
      const double bar[3] = {jets[i].err[m].x, jets[i].err[m].y, jets[i].err[m].z};
      const double k_sigma[3] = {jets[i].err[0].x, jets[i].err[0].y, jets[i].err[0].z};
      const double est[3] = {jets[i].trunc[m].x, jets[i].trunc[m].y, jets[i].trunc[m].z};
      for (int c = 0; c < 3; c++) {
        const double err = fabs(got[c]); /* P'''(0) = 0 */
        const double without = bar[c] - k_sigma[c] * 2 * nd / h3;
        total++;
        dishonest += !(err <= bar[c]);
        dishonest_without += !(err <= without);
        worst = fmax(worst, err - est[c]);
      }
    }
  }
  const double frac = (double)dishonest_without / (double)total;
  const double gauss_tail = 0.5 * erfc(K * np / (sqrt(2.0) * nx));
  /* error - estimate in units of the noise part with the true sigma,
   * K sigma (||w_p|| + 2 ||w_p - w_q||) / h^3, is at most
   * sqrt3 sum|2 w_q - w_p| / (K (||w_p|| + 2 ||w_p - w_q||)) (header:
   * 0.596 at K = 6), plus the rounding of the sums (64 eps |T_p|, as for
   * the noiseless values): this checks D_p, D_q and the estimate
   * 2 |D_p - D_q| without the library's sigma */
  const double worst_units = worst / (K * sigma * (np + 2 * nd) / h3);
  const double worst_bound = sqrt(3.0) * sx / (K * (np + 2 * nd));
  printf("seed %u: third derivative, order 2, T_q = T_p / 2, T_p = %.0f sigma ||w_p|| / h^3\n",
         SEED, TAU);
  printf("  K = %g; bars exceeded: %zu of %zu with the term (largest error - estimate: %.3f "
         "of its noise part, derived <= %.3f), %zu (%.2f%%) without it (Gaussian tail "
         "%.2f%%)\n",
         K, dishonest, total, worst_units, worst_bound, dishonest_without, 100 * frac,
         100 * gauss_tail);
  CHECK(worst <= sqrt(3.0) * sigma * sx / h3 + 64 * DBL_EPSILON * Tp);
  CHECK(dishonest == 0);
  CHECK(gauss_tail * (double)total >= MIN_EXPECTED);
  CHECK(frac >= MIN_TAIL_SHARE * gauss_tail);
}

int main(void) {
  test_gain_is_exact();
  test_estimate_noise_needs_the_term();
  return fk_check_failures();
}
