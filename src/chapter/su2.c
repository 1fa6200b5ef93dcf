/* su2.c -- SU(2) and the unit quaternions; see frenetkit/chapter/su2.h. */
#include "frenetkit/chapter/su2.h"

#include <math.h>

fk_cplx fk_cplx_make(double re, double im) {
  fk_cplx z;
  z.re = re;
  z.im = im;
  return z;
}

static fk_cplx cadd(fk_cplx x, fk_cplx y) { return fk_cplx_make(x.re + y.re, x.im + y.im); }
static fk_cplx csub(fk_cplx x, fk_cplx y) { return fk_cplx_make(x.re - y.re, x.im - y.im); }
static fk_cplx cmul(fk_cplx x, fk_cplx y) {
  return fk_cplx_make(x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re);
}
static fk_cplx cconj(fk_cplx x) { return fk_cplx_make(x.re, -x.im); }
static double cabs_(fk_cplx x) { return hypot(x.re, x.im); }

static double worse(double worst, double d) { return (d > worst || isnan(d)) ? d : worst; }

fk_mat2c fk_su2_from_quat(fk_quat q) {
  fk_mat2c A;
  A.m[0][0] = fk_cplx_make(q.a, q.b);
  A.m[0][1] = fk_cplx_make(q.c, q.d);
  A.m[1][0] = fk_cplx_make(-q.c, q.d);
  A.m[1][1] = fk_cplx_make(q.a, -q.b);
  return A;
}

fk_quat fk_su2_to_quat(fk_mat2c A) {
  fk_quat q;
  q.a = A.m[0][0].re;
  q.b = A.m[0][0].im;
  q.c = A.m[0][1].re;
  q.d = A.m[0][1].im;
  return q;
}

fk_mat2c fk_mat2c_mul(fk_mat2c A, fk_mat2c B) {
  fk_mat2c C;
  int i, j;
  for (i = 0; i < 2; i++)
    for (j = 0; j < 2; j++)
      C.m[i][j] = cadd(cmul(A.m[i][0], B.m[0][j]), cmul(A.m[i][1], B.m[1][j]));
  return C;
}

fk_mat2c fk_mat2c_adjoint(fk_mat2c A) {
  fk_mat2c C;
  int i, j;
  for (i = 0; i < 2; i++)
    for (j = 0; j < 2; j++) C.m[i][j] = cconj(A.m[j][i]);
  return C;
}

fk_cplx fk_mat2c_det(fk_mat2c A) {
  return csub(cmul(A.m[0][0], A.m[1][1]), cmul(A.m[0][1], A.m[1][0]));
}

double fk_mat2c_unitary_residual(fk_mat2c A) {
  fk_mat2c P = fk_mat2c_mul(fk_mat2c_adjoint(A), A);
  double worst = 0.0;
  int i, j;
  for (i = 0; i < 2; i++)
    for (j = 0; j < 2; j++)
      worst = worse(worst, cabs_(csub(P.m[i][j], fk_cplx_make(i == j, 0.0))));
  return worst;
}

double fk_su2_residual(fk_mat2c A) {
  double worst = fk_mat2c_unitary_residual(A);
  worst = worse(worst, cabs_(csub(fk_mat2c_det(A), fk_cplx_make(1.0, 0.0))));
  worst = worse(worst, cabs_(cadd(A.m[1][0], cconj(A.m[0][1]))));
  worst = worse(worst, cabs_(csub(A.m[1][1], cconj(A.m[0][0]))));
  return worst;
}
