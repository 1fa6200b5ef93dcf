/* test_mat3_exp.c -- fk_mat3_exp against closed forms: diagonal matrices,
 * a Jordan block (non-diagonalizable), a nilpotent matrix, Rodrigues
 * (23.13) for skew matrices, exp(A) exp(-A) = I, (23.9) det exp = exp tr,
 * and the edge cases (0, NaN, infinity). */
#include "frenetkit/chapter/mat3_exp.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/mat3.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON

static double mdiff(fk_mat3 A, fk_mat3 B) { return fk_mat3_max_abs(fk_mat3_sub(A, B)); }

/* The error of fk_mat3_exp(A[x]) against fk_so3_exp(x), derived from the
 * method (mat3_exp.h) for a skew A, whose exponentials are rotations: every
 * intermediate matrix has 2-norm 1 and entries <= 1 (eps = 2u, a 3x3
 * matrix has ||M||_2 <= ||M||_F <= 3 max|m_ij|).
 *   Taylor sum of B = A / 2^s, ||B||_2 <= ||B||_inf <= 1/2, degree 16 by
 *     Horner: its tail is ~2e-20 (header); the last step I + (B E) / 1
 *     rounds each entry ~3 times (a 3-term product, the sum with I) on
 *     entries <= e^(1/2), and each earlier step's error reaches it damped
 *     by ||B|| / k <= 1/2, so entries are within ~1.5 eps and the 2-norm
 *     error d_0 <= 4.5 eps.
 *   Squaring E <- E E: with ||E||_2 = 1 the error carried in doubles,
 *     ||(E + D)^2 - E^2|| <= 2 ||D|| (+ ||D||^2), and the product's own
 *     rounding is <= gamma_3 (|E| |E|)_ij <= 3u = 1.5 eps per entry
 *     (Cauchy-Schwarz: (|E| |E|)_ij <= 1 for orthogonal E), <= 4.5 eps in
 *     2-norm. After s squarings:
 *       d_s <= 2^s d_0 + (2^s - 1) 4.5 eps = (2^(s+1) - 1) 4.5 eps.
 *   Rodrigues' own error: <= 8 eps per entry (so3.h).
 * s = fk_mat3_exp_squarings(A) <= 4 for |x| <= pi (||A[x]||_inf, a row
 * sum, is <= sqrt2 |x| <= 4.44 <= 2^4 / 2): at most 31 * 4.5 + 8 = 148 eps,
 * 12.5 eps for s = 0. A worst case: the errors measured are ~10x
 * smaller. */
static double skew_exp_tol(int s) { return ((double)(2 << s) - 1) * 4.5 * EPS + 8 * EPS; }

static fk_mat3 rand_mat(double r) {
  fk_mat3 A;
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) A.m[i][j] = fk_rng_uniform(-r, r);
  return A;
}

int main(void) {
  int k, i, j;
  fk_mat3 A, E;
  fk_rng_seed(2309);

  /* exp 0 = I exactly; s = 0 there */
  A = fk_mat3_scale(fk_mat3_identity(), 0.0);
  CHECK(mdiff(fk_mat3_exp(A), fk_mat3_identity()) == 0.0);
  CHECK(fk_mat3_exp_squarings(A) == 0);

  /* diagonal: exp entrywise, relative 8 eps (a few roundings per squaring,
   * s <= 4 here) */
  {
    double d[3] = {-3.0, 0.25, 2.5};
    E = fk_mat3_exp(fk_mat3_diag(d[0], d[1], d[2]));
    for (i = 0; i < 3; i++) CHECK_REL(E.m[i][i], exp(d[i]), 16 * EPS);
    CHECK(E.m[0][1] == 0.0 && E.m[2][0] == 0.0);
  }

  /* Jordan block J = I + N, N^3 = 0: exp J = e (I + N + N^2/2) */
  {
    fk_mat3 J = fk_mat3_identity(), want;
    J.m[0][1] = J.m[1][2] = 1.0;
    E = fk_mat3_exp(J);
    want = fk_mat3_identity();
    want.m[0][1] = want.m[1][2] = 1.0;
    want.m[0][2] = 0.5;
    want = fk_mat3_scale(want, exp(1.0));
    CHECK_NEAR(mdiff(E, want), 0.0, 16 * EPS * exp(1.0));
    CHECK_REL(fk_mat3_det(E), exp(3.0), 16 * EPS);
  }

  /* nilpotent N (strictly upper): I + N + N^2/2 to rounding */
  {
    fk_mat3 N = fk_mat3_scale(fk_mat3_identity(), 0.0), want;
    N.m[0][1] = 3.0; N.m[1][2] = -2.0; N.m[0][2] = 5.0;
    want = fk_mat3_add(fk_mat3_add(fk_mat3_identity(), N),
                       fk_mat3_scale(fk_mat3_mul(N, N), 0.5));
    CHECK_NEAR(mdiff(fk_mat3_exp(N), want), 0.0, 64 * EPS);
  }

  /* skew: Rodrigues (23.13), |x| <= pi, within skew_exp_tol(s) */
  {
    double worst = 0, worst_tol = 0;
    for (k = 0; k < 10000; k++) {
      fk_vec3 x = fk_vec3_scale(fk_rng_unit_vec(), fk_rng_uniform(0, FK_PI));
      A = fk_so3_skew(x);
      const double d = mdiff(fk_mat3_exp(A), fk_so3_exp(x));
      const double tol = skew_exp_tol(fk_mat3_exp_squarings(A));
      CHECK_NEAR(d, 0.0, tol);
      if (d / tol > worst / (worst_tol > 0 ? worst_tol : 1)) {
        worst = d;
        worst_tol = tol;
      }
    }
    printf("exp A[x] against Rodrigues, |x| <= pi: worst %.1f eps (its bound %.1f eps)\n",
           worst / EPS, worst_tol / EPS);
  }

  /* exp(A) exp(-A) = I and (23.9), random A in [-1,1]^9 */
  for (k = 0; k < 10000; k++) {
    A = rand_mat(1.0);
    E = fk_mat3_exp(A);
    CHECK_NEAR(mdiff(fk_mat3_mul(E, fk_mat3_exp(fk_mat3_scale(A, -1.0))),
                     fk_mat3_identity()), 0.0, 256 * EPS);
    CHECK_REL(fk_mat3_det(E), exp(fk_mat3_trace(A)), 64 * EPS);
  }

  /* commuting A, 2A: exp(3A) = exp(A) exp(2A) */
  A = rand_mat(0.5);
  CHECK_NEAR(mdiff(fk_mat3_exp(fk_mat3_scale(A, 3.0)),
                   fk_mat3_mul(fk_mat3_exp(A), fk_mat3_exp(fk_mat3_scale(A, 2.0)))),
             0.0, 256 * EPS * exp(4.5));

  /* edge cases: NaN / infinity in, all-NaN out */
  A = fk_mat3_identity();
  A.m[1][2] = NAN;
  E = fk_mat3_exp(A);
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) CHECK(isnan(E.m[i][j]));
  A.m[1][2] = INFINITY;
  CHECK(isnan(fk_mat3_exp(A).m[0][0]));
  CHECK(fk_mat3_exp_squarings(A) == -1);
  /* huge norm: s capped, no hang */
  A = fk_mat3_scale(fk_mat3_identity(), 1e300);
  CHECK(fk_mat3_exp_squarings(A) > 990 && fk_mat3_exp_squarings(A) <= 1100);
  return fk_check_failures();
}
