/* The window fits of sample_diff.h against independent truths:
 *   exactness: the least-squares weights of degree d reproduce the value
 *     and first three derivatives of every polynomial of degree <= d (on
 *     uniform and jittered nodes, centred and at the end), to the rounding
 *     bound derived below;
 *   the truncation estimate: on a polynomial of degree g + 1 the fit of
 *     degree g + 2 is exact, so 2 |D_g - D_q| = 2 |D_g - truth| covers the
 *     error (an identity, up to rounding, which the floor covers);
 *   the noise probe: E[(c . e)^2] = sigma^2 |c|^2 for independent errors of
 *     deviation sigma, whatever the nodes, so the rms of the normalised
 *     probes is sigma; and the probe vanishes on polynomials of degree
 *     <= g + 1;
 *   the sizes: k_min = (order + 4) / 2, min points 2 k_min + 1 + 15. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "frenetkit/sample_diff.h"

#define SEED 20240611u
#define MAXN 64

/* f(t) = sum_k a_k u^k, u = (t - tc) / S, and its m-th derivative in t. */
static double poly(const double *a, int deg, double tc, double S, double t, int m) {
  const double u = (t - tc) / S;
  double r = 0.0;
  for (int k = deg; k >= m; k--) {
    double f = 1.0; /* k! / (k - m)! */
    for (int l = 0; l < m; l++) f *= (double)(k - l);
    r = r * u + a[k] * f;
  }
  return r / pow(S, m);
}

static void nodes(double *t, int nn, double jitter) {
  for (int j = 0; j < nn; j++)
    t[j] = 0.3 + 0.01 * (j + (j > 0 && j < nn - 1 ? fk_rng_uniform(-jitter, jitter) : 0.0));
}

/* Rounding bound: sum_j w_j f_j computed with weights w_j(1 + d_j), values
 * f_j(1 + e_j), |e_j| <= eps/2, summed in nn steps, errs by at most
 * (|d|max + (nn + 1) eps) sum |w_j f_j|. The weights come out of deg
 * steps of a three-term recurrence, each re-orthogonalised and so
 * contributing a few eps: |d| <= 4 deg eps covers it (measured: the
 * largest error below is 0.22 of this bound over all cases, with
 * the Arnoldi basis for small windows; Stieltjes' recurrence alone gave
 * 28x at interpolation, which is why sample_diff.c switches). */
static void test_exactness(void) {
  int cases = 0;
  double worst = 0.0;
  for (int deg = 4; deg <= FK_SAMPLE_MAX_DEGREE + 2; deg += 2) {
    const int sizes[3] = {deg + 1, deg + 3, 41};
    for (int si = 0; si < 3; si++)
      for (int jit = 0; jit < 2; jit++) {
        const int nn = sizes[si];
        double t[MAXN], w[4][MAXN], a[FK_SAMPLE_MAX_DEGREE + 3];
        nodes(t, nn, jit ? 0.4 : 0.0);
        for (int k = 0; k <= deg; k++) a[k] = fk_rng_uniform(-1, 1);
        const double tc = t[nn / 2], S = 0.5 * (t[nn - 1] - t[0]);
        const double t0s[2] = {t[nn / 2], t[0]};
        for (int e = 0; e < 2; e++)
          for (int m = 0; m <= 3; m++) {
            CHECK(fk_sample_weights(t, (size_t)nn, t0s[e], deg, m, w[m]) == 0);
            double sum = 0.0, abs_sum = 0.0;
            for (int j = 0; j < nn; j++) {
              const double f = poly(a, deg, tc, S, t[j], 0);
              sum += w[m][j] * f;
              abs_sum += fabs(w[m][j] * f);
            }
            const double truth = poly(a, deg, tc, S, t0s[e], m);
            const double tol = (4.0 * deg + nn + 1) * DBL_EPSILON * abs_sum;
            CHECK_NEAR(sum, truth, tol);
            worst = fmax(worst, fabs(sum - truth) / tol);
            cases++;
          }
      }
  }
  printf("exactness: %d cases, largest error %.2f of its rounding bound\n", cases, worst);
}

/* Degree deg + 1 data is NOT reproduced (the fit's error is real) but the
 * weights of degree deg + 1 on the same nodes are: a positive control that
 * the check above can fail. */
static void test_exactness_can_fail(void) {
  double t[13], w[13], a[12];
  nodes(t, 13, 0.0);
  for (int k = 0; k <= 11; k++) a[k] = 1.0;
  CHECK(fk_sample_weights(t, 13, t[6], 10, 3, w) == 0);
  double sum = 0.0;
  for (int j = 0; j < 13; j++) sum += w[j] * poly(a, 11, t[6], 0.06, t[j], 0);
  /* u^11's third derivative at the centre is 0 by symmetry; odd degree 11
   * projects onto odd degrees <= 10 with a nonzero third derivative */
  CHECK(fabs(sum - poly(a, 11, t[6], 0.06, t[6], 3)) > 1e3 * DBL_EPSILON * fabs(sum));
}

/* Degree g + 1 data: D_q is exact, so trunc = 2 |D_g - truth|. */
static void test_truncation_identity(void) {
  for (int order = 2; order <= 8; order += 2) {
    const int g = order + 2;
    enum { N = 80 };
    double t[N], a[FK_SAMPLE_MAX_DEGREE + 3];
    fk_vec3 p[N];
    for (int k = 0; k <= g + 1; k++) a[k] = fk_rng_uniform(-1, 1);
    for (int j = 0; j < N; j++) t[j] = 0.01 * (j + fk_rng_uniform(-0.3, 0.3));
    const double tc = t[N / 2], S = 0.3;
    for (int j = 0; j < N; j++) {
      const double f = poly(a, g + 1, tc, S, t[j], 0);
      p[j] = (fk_vec3){f, -2.0 * f, 0.5 * f};
    }
    const long ks[2] = {FK_SAMPLE_WINDOW_NONE, 2 * fk_sample_min_half_window(order)};
    double *work = calloc(fk_sample_work_doubles(ks[1]), sizeof *work);
    for (int q = 0; q < 2; q++)
      for (size_t i = 0; i < N; i += 7) {
        fk_sample_jet sj;
        CHECK(fk_sample_jet_at(t, p, N, i, order, ks[q], work, &sj) == 0);
        fk_sample_bound(&sj, (fk_vec3){0, 0, 0});
        for (int m = 0; m <= 3; m++) {
          const double truth = poly(a, g + 1, tc, S, t[i], m);
          CHECK(fabs(sj.jet.d[m].x - truth) <= sj.jet.err[m].x);
          CHECK(fabs(sj.jet.d[m].y + 2.0 * truth) <= sj.jet.err[m].y);
          /* and the bar is the truncation, not slack: within 2x + floor */
          CHECK(sj.jet.err[m].x <= 2.0 * fabs(sj.jet.d[m].x - truth) + 6.0 * sj.gain[m] * sj.floor.x * 2);
        }
      }
    free(work);
  }
}

static double gauss(void) {
  const double u = fk_rng_uniform(DBL_MIN, 1.0), v = fk_rng_uniform(0.0, 1.0);
  return sqrt(-2.0 * log(u)) * cos(2.0 * FK_PI * v);
}

/* The probe's rms is sigma: 20000 probes, overlapping ones correlated
 * (neighbours share g + 2 of g + 3 nodes), about 0.23 n independent ones
 * for order 8 (the 12th difference's spectrum sin^24(w/2): (int s^24)^2 /
 * (2 pi int s^48) = 0.23), so the rms's relative deviation is
 * 1/sqrt(2 * 4600) = 1%: 10% is 10 deviations. The helix's own 12th
 * difference at spacing 3e-4 is ~1e-42, nothing. */
static void test_probe(void) {
  enum { N = 20000 };
  double *t = malloc(N * sizeof *t);
  fk_vec3 *p = malloc(N * sizeof *p);
  const double sigma = 1e-3;
  for (int order = 2; order <= 8; order += 6) {
    for (int i = 0; i < N; i++) {
      t[i] = 3e-4 * (i + fk_rng_uniform(-0.4, 0.4));
      p[i] = (fk_vec3){cos(t[i]) + sigma * gauss(), sin(t[i]) + sigma * gauss(),
                       0.5 * t[i] + sigma * gauss()};
    }
    double s[3] = {0, 0, 0};
    for (int i = 0; i < N; i++) {
      fk_vec3 e = fk_sample_probe(t, p, N, (size_t)i, order);
      s[0] += e.x * e.x; s[1] += e.y * e.y; s[2] += e.z * e.z;
    }
    for (int c = 0; c < 3; c++) CHECK_REL(sqrt(s[c] / N), sigma, 0.1);
  }
  /* degree g + 1 = 11 (order 8): the probe is rounding only, below
   * (g + 3) eps sum |c_j| |p_j - p_0| <= 13 eps sqrt(13) max|p_j - p_0| */
  double a[12];
  for (int k = 0; k <= 11; k++) a[k] = fk_rng_uniform(-1, 1);
  for (int i = 0; i < 100; i++) {
    t[i] = 0.01 * (i + fk_rng_uniform(-0.4, 0.4));
    const double f = poly(a, 11, 0.5, 0.5, t[i], 0);
    p[i] = (fk_vec3){f, f, f};
  }
  for (size_t i = 0; i < 100; i++) {
    fk_vec3 e = fk_sample_probe(t, p, 100, i, 8);
    CHECK(e.x <= 13 * DBL_EPSILON * sqrt(13.0) * 4.0);
  }
  free(t);
  free(p);
}

static void test_sizes(void) {
  for (int order = 2; order <= 8; order += 2) {
    const long kmin = (order + 4) / 2;
    CHECK(fk_sample_min_half_window(order) == kmin);
    fk_sample_opts o = {.order = order, .half_window = FK_SAMPLE_WINDOW_NONE};
    CHECK(fk_sample_min_points(&o) == (size_t)(2 * kmin + 1 + 15));
    o.half_window = FK_SAMPLE_WINDOW_AUTO;
    CHECK(fk_sample_min_points(&o) == (size_t)(2 * kmin + 1 + 15));
    o.half_window = 40;
    CHECK(fk_sample_min_points(&o) == 81);
    o.half_window = kmin - 1; /* too narrow for the estimate */
    CHECK(fk_sample_min_points(&o) == 0);
  }
  fk_sample_opts bad = {.order = 5, .half_window = FK_SAMPLE_WINDOW_NONE};
  CHECK(fk_sample_min_points(&bad) == 0);
  CHECK(fk_sample_min_half_window(3) == -1);
  double t[4] = {0, 1, 1, 2}, w[4];
  CHECK(fk_sample_weights(t, 4, 0.5, 2, 1, w) == -1); /* repeated node */
  t[2] = 1.5;
  CHECK(fk_sample_weights(t, 4, 0.5, 4, 1, w) == -1); /* too few nodes */
  CHECK(fk_sample_weights(t, 4, 0.5, 3, 4, w) == -1); /* m > 3 */
  CHECK(fk_sample_weights(t, 4, 0.5, 3, 1, w) == 0);
  size_t lo, nn;
  fk_sample_window(100, 2, 5, &lo, &nn);
  CHECK(lo == 0 && nn == 11);
  fk_sample_window(100, 50, 5, &lo, &nn);
  CHECK(lo == 45);
  fk_sample_window(100, 98, 5, &lo, &nn);
  CHECK(lo == 89);
  /* wide windows: every r-th sample, r = ceil(k / 256), k / r nodes each
   * side, centred and shifted inwards alike */
  CHECK(fk_sample_stride(FK_SAMPLE_MAX_HALF_NODES) == 1);
  CHECK(fk_sample_stride(FK_SAMPLE_MAX_HALF_NODES + 1) == 2);
  CHECK(fk_sample_stride(600) == 3);
  fk_sample_window(10000, 5000, 600, &lo, &nn);
  CHECK(lo == 4400 && nn == 401);
  fk_sample_window(10000, 9990, 600, &lo, &nn);
  CHECK(lo == 9999 - 1200 && nn == 401);
}

int main(void) {
  fk_rng_seed(SEED);
  test_exactness();
  test_exactness_can_fail();
  test_truncation_identity();
  test_probe();
  test_sizes();
  return fk_check_failures();
}
