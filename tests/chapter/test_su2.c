/* test_su2.c -- Exercises 6 and 7: i, j, k go to the Pauli-type matrices
 * and multiply like i, j, k; M(p q) = M(p) M(q); det M(q) = |q|^2; unit q
 * gives SU(2) and the round trip is exact; products and adjoints of SU(2)
 * stay in SU(2); a unitary matrix with det != 1 is detected. */
#include "frenetkit/chapter/su2.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/quat.h"

#define EPS DBL_EPSILON

static fk_quat rand_q(void) {
  return fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                      fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
}

static double m2d(fk_mat2c A, fk_mat2c B) {
  double w = 0;
  int i, j;
  for (i = 0; i < 2; i++)
    for (j = 0; j < 2; j++) {
      double d = hypot(A.m[i][j].re - B.m[i][j].re, A.m[i][j].im - B.m[i][j].im);
      if (d > w) w = d;
    }
  return w;
}

int main(void) {
  int k;
  fk_mat2c I = fk_su2_from_quat(fk_quat_make(0, 1, 0, 0));
  fk_mat2c J = fk_su2_from_quat(fk_quat_make(0, 0, 1, 0));
  fk_mat2c K = fk_su2_from_quat(fk_quat_make(0, 0, 0, 1));
  fk_mat2c minus1 = fk_su2_from_quat(fk_quat_make(-1, 0, 0, 0));
  fk_rng_seed(237);
  /* closed forms of i, j, k and Hamilton's rules, exactly */
  CHECK(I.m[0][0].im == 1 && I.m[1][1].im == -1 && I.m[0][1].re == 0);
  CHECK(J.m[0][1].re == 1 && J.m[1][0].re == -1);
  CHECK(K.m[0][1].im == 1 && K.m[1][0].im == 1);
  CHECK(m2d(fk_mat2c_mul(I, I), minus1) == 0 && m2d(fk_mat2c_mul(J, J), minus1) == 0);
  CHECK(m2d(fk_mat2c_mul(K, K), minus1) == 0);
  CHECK(m2d(fk_mat2c_mul(fk_mat2c_mul(I, J), K), minus1) == 0);
  CHECK(m2d(fk_mat2c_mul(I, J), K) == 0);
  for (k = 0; k < 10000; k++) {
    fk_quat p = rand_q(), q = rand_q(), u;
    fk_mat2c P = fk_su2_from_quat(p), Q = fk_su2_from_quat(q);
    fk_cplx det = fk_mat2c_det(P);
    CHECK_NEAR(m2d(fk_su2_from_quat(fk_quat_mul(p, q)), fk_mat2c_mul(P, Q)), 0.0, 8 * EPS);
    CHECK_NEAR(det.re, fk_quat_norm2(p), 4 * EPS);
    CHECK(det.im == 0.0);
    q = fk_su2_to_quat(P);
    CHECK(q.a == p.a && q.b == p.b && q.c == p.c && q.d == p.d);
    (void)fk_quat_unit(p, &u);
    P = fk_su2_from_quat(u);
    CHECK_NEAR(fk_su2_residual(P), 0.0, 8 * EPS);
    CHECK_NEAR(fk_su2_residual(fk_mat2c_mul(P, P)), 0.0, 16 * EPS);
    CHECK_NEAR(m2d(fk_mat2c_mul(fk_mat2c_adjoint(P), P), fk_su2_from_quat(fk_quat_make(1, 0, 0, 0))),
               0.0, 8 * EPS);
  }
  /* diag(i, i) is unitary with det -1: unitary residual 0, SU(2) residual 2 */
  {
    fk_mat2c D;
    D.m[0][0] = fk_cplx_make(0, 1); D.m[0][1] = fk_cplx_make(0, 0);
    D.m[1][0] = fk_cplx_make(0, 0); D.m[1][1] = fk_cplx_make(0, 1);
    CHECK(fk_mat2c_unitary_residual(D) == 0.0);
    CHECK_NEAR(fk_su2_residual(D), 2.0, 4 * EPS);
    D.m[0][1].re = NAN;
    CHECK(isnan(fk_su2_residual(D)));
  }
  return fk_check_failures();
}
