/* test_so4.c -- Lemma 23.19: p -> q1 p conj(q2) preserves the norm, its
 * matrix is in SO(4), (q1, q2) -> M is a homomorphism, (q, q) fixes 1,
 * exactly +-(q1, q2) give M (fk_so4_to_quats), closed forms for the basis
 * (left multiplication by i), the 4x4 determinant, and NaN/zero input. */
#include "frenetkit/chapter/so4.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/quat.h"

#define EPS DBL_EPSILON

static fk_quat rand_unit(void) {
  fk_quat q;
  do q = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                      fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
  while (!(fk_quat_norm(q) > 0.1));
  (void)fk_quat_unit(q, &q);
  return q;
}

static double qd(fk_quat p, fk_quat q) { return fk_quat_norm(fk_quat_sub(p, q)); }

static double m4d(fk_mat4 A, fk_mat4 B) {
  double w = 0;
  int i, j;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++)
      if (fabs(A.m[i][j] - B.m[i][j]) > w) w = fabs(A.m[i][j] - B.m[i][j]);
  return w;
}

int main(void) {
  int k;
  fk_rng_seed(2319);
  /* left multiplication by i: 1 -> i, i -> -1, j -> k, k -> -j */
  {
    fk_mat4 L = fk_so4_from_quats(fk_quat_make(0, 1, 0, 0), fk_quat_make(1, 0, 0, 0));
    static const double want[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, -1}, {0, 0, 1, 0}};
    int i, j;
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) CHECK(L.m[i][j] == want[i][j]);
    CHECK(fk_mat4_det(L) == 1.0);
  }
  for (k = 0; k < 10000; k++) {
    fk_quat q1 = rand_unit(), q2 = rand_unit(), r1 = rand_unit(), r2 = rand_unit();
    fk_quat p = fk_quat_make(fk_rng_uniform(-2, 2), fk_rng_uniform(-2, 2),
                             fk_rng_uniform(-2, 2), fk_rng_uniform(-2, 2));
    fk_mat4 M = fk_so4_from_quats(q1, q2), N = fk_so4_from_quats(r1, r2);
    fk_quat s1, s2, img = fk_so4_apply(q1, q2, p);
    CHECK_REL(fk_quat_norm(img), fk_quat_norm(p), 8 * EPS);
    CHECK_NEAR(qd(fk_mat4_mulq(M, p), img), 0.0, 16 * EPS * fk_quat_norm(p));
    CHECK_NEAR(fk_mat4_orth_residual(M), 0.0, 16 * EPS);
    CHECK_NEAR(fk_mat4_det(M), 1.0, 16 * EPS);
    CHECK_NEAR(m4d(fk_so4_from_quats(fk_quat_mul(q1, r1), fk_quat_mul(q2, r2)),
                   fk_mat4_mul(M, N)), 0.0, 24 * EPS);
    CHECK(m4d(fk_so4_from_quats(fk_quat_neg(q1), fk_quat_neg(q2)), M) == 0.0);
    /* (q, q) fixes 1 */
    CHECK_NEAR(qd(fk_so4_apply(q1, q1, fk_quat_make(1, 0, 0, 0)), fk_quat_make(1, 0, 0, 0)),
               0.0, 8 * EPS);
    /* inverse up to sign */
    CHECK(fk_so4_to_quats(M, &s1, &s2) == 1);
    if (fk_quat_dot(s1, q1) < 0) { s1 = fk_quat_neg(s1); s2 = fk_quat_neg(s2); }
    CHECK_NEAR(qd(s1, q1), 0.0, 32 * EPS);
    CHECK_NEAR(qd(s2, q2), 0.0, 32 * EPS);
  }
  /* non-unit pairs are normalised */
  CHECK_REL(fk_quat_norm(fk_so4_apply(fk_quat_make(2, 0, 0, 0), fk_quat_make(0, 0, 3, 0),
                                      fk_quat_make(1, 1, 1, 1))), 2.0, 4 * EPS);
  /* zero and NaN: NaN out */
  CHECK(isnan(fk_so4_from_quats(fk_quat_make(0, 0, 0, 0), fk_quat_make(1, 0, 0, 0)).m[0][0]));
  CHECK(isnan(fk_so4_apply(fk_quat_make(1, 0, 0, 0), fk_quat_make(NAN, 0, 0, 0),
                           fk_quat_make(1, 0, 0, 0)).a));
  {
    fk_mat4 M = fk_so4_from_quats(rand_unit(), rand_unit());
    fk_quat s1, s2;
    M.m[2][3] = NAN;
    CHECK(fk_so4_to_quats(M, &s1, &s2) == 0 && isnan(s1.a) && isnan(s2.d));
    CHECK(isnan(fk_mat4_orth_residual(M)));
  }
  /* det of a diagonal and of a swap */
  {
    fk_mat4 D = {{{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 0.5}}};
    fk_mat4 S = {{{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    CHECK(fk_mat4_det(D) == -3.0);
    CHECK(fk_mat4_det(S) == -1.0);
  }
  return fk_check_failures();
}
