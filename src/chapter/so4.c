/* so4.c -- SO(4) from U x U (Lemma 23.19); see frenetkit/chapter/so4.h. */
#include "frenetkit/chapter/so4.h"

#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"

static fk_quat nan_quat(void) { return fk_quat_make(NAN, NAN, NAN, NAN); }

static fk_mat4 nan_mat4(void) {
  fk_mat4 M;
  int i, j;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) M.m[i][j] = NAN;
  return M;
}

static double qcomp(fk_quat q, int k) {
  return k == 0 ? q.a : k == 1 ? q.b : k == 2 ? q.c : q.d;
}

static fk_quat basis(int k) {
  return fk_quat_make(k == 0, k == 1, k == 2, k == 3);
}

fk_quat fk_so4_apply(fk_quat q1, fk_quat q2, fk_quat p) {
  fk_quat u1, u2;
  if (!fk_quat_unit(q1, &u1) || !fk_quat_unit(q2, &u2)) return nan_quat();
  return fk_quat_mul(fk_quat_mul(u1, p), fk_quat_conj(u2));
}

fk_mat4 fk_so4_from_quats(fk_quat q1, fk_quat q2) {
  fk_quat u1, u2, col;
  fk_mat4 M;
  int i, k;
  if (!fk_quat_unit(q1, &u1) || !fk_quat_unit(q2, &u2)) return nan_mat4();
  for (k = 0; k < 4; k++) {
    col = fk_quat_mul(fk_quat_mul(u1, basis(k)), fk_quat_conj(u2));
    for (i = 0; i < 4; i++) M.m[i][k] = qcomp(col, i);
  }
  return M;
}

int fk_so4_to_quats(fk_mat4 M, fk_quat *q1, fk_quat *q2) {
  fk_quat r, img, u1, u2;
  fk_mat3 R;
  int i, j;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++)
      if (!isfinite(M.m[i][j])) {
        if (q1) *q1 = nan_quat();
        if (q2) *q2 = nan_quat();
        return 0;
      }
  r = fk_quat_make(M.m[0][0], M.m[1][0], M.m[2][0], M.m[3][0]); /* M 1 */
  for (j = 0; j < 3; j++) {
    /* M(e_{j+1}) conj(r) = q1 e_{j+1} conj(q1): its imaginary part is
     * column j of R[q1]. */
    img = fk_quat_mul(fk_quat_make(M.m[0][j + 1], M.m[1][j + 1], M.m[2][j + 1],
                                   M.m[3][j + 1]),
                      fk_quat_conj(r));
    R.m[0][j] = img.b;
    R.m[1][j] = img.c;
    R.m[2][j] = img.d;
  }
  u1 = fk_quat_from_mat3(R); /* unit and canonical */
  u2 = fk_quat_mul(fk_quat_conj(r), u1);
  (void)fk_quat_unit(u2, &u2); /* |r| = 1 only to rounding */
  if (q1) *q1 = u1;
  if (q2) *q2 = u2;
  return 1;
}

fk_mat4 fk_mat4_mul(fk_mat4 A, fk_mat4 B) {
  fk_mat4 C;
  int i, j, k;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) {
      double s = 0.0;
      for (k = 0; k < 4; k++) s += A.m[i][k] * B.m[k][j];
      C.m[i][j] = s;
    }
  return C;
}

fk_quat fk_mat4_mulq(fk_mat4 A, fk_quat p) {
  double v[4];
  int i;
  for (i = 0; i < 4; i++)
    v[i] = A.m[i][0] * p.a + A.m[i][1] * p.b + A.m[i][2] * p.c + A.m[i][3] * p.d;
  return fk_quat_make(v[0], v[1], v[2], v[3]);
}

double fk_mat4_det(fk_mat4 A) {
  double det = 1.0;
  int i, j, k, p;
  for (k = 0; k < 4; k++) {
    p = k;
    for (i = k + 1; i < 4; i++)
      if (fabs(A.m[i][k]) > fabs(A.m[p][k])) p = i;
    if (p != k) {
      for (j = 0; j < 4; j++) {
        double t = A.m[k][j];
        A.m[k][j] = A.m[p][j];
        A.m[p][j] = t;
      }
      det = -det;
    }
    det *= A.m[k][k];
    if (A.m[k][k] == 0.0) return det; /* singular (or a signed zero) */
    for (i = k + 1; i < 4; i++) {
      double f = A.m[i][k] / A.m[k][k];
      for (j = k; j < 4; j++) A.m[i][j] -= f * A.m[k][j];
    }
  }
  return det;
}

double fk_mat4_orth_residual(fk_mat4 A) {
  double worst = 0.0;
  int i, j, k;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) {
      double s = 0.0, d;
      for (k = 0; k < 4; k++) s += A.m[k][i] * A.m[k][j];
      d = fabs(s - (i == j ? 1.0 : 0.0));
      if (d > worst || isnan(d)) worst = d;
    }
  return worst;
}
