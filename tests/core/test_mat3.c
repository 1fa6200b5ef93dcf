/* test_mat3.c -- fk_mat3_*: exact integer cases, (23.4) and (23.6),
 * NaN propagation, the orthogonality residual. */
#include "frenetkit/mat3.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON /* 2^-52 */

static int mat_eq(fk_mat3 A, fk_mat3 B) {
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      if (A.m[i][j] != B.m[i][j]) return 0;
  return 1;
}

/* R_theta of (23.4). */
static fk_mat3 rot_z(double t) {
  fk_mat3 R = fk_mat3_identity();
  R.m[0][0] = cos(t);
  R.m[0][1] = -sin(t);
  R.m[1][0] = sin(t);
  R.m[1][1] = cos(t);
  return R;
}

static fk_mat3 rand_int_mat(void) {
  fk_mat3 A;
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) A.m[i][j] = floor(fk_rng_uniform(-50, 50));
  return A;
}

static void test_construct(void) {
  fk_vec3 c0 = fk_vec3_make(1, 2, 3), c1 = fk_vec3_make(4, 5, 6),
          c2 = fk_vec3_make(7, 8, 9), v;
  fk_mat3 A = fk_mat3_from_cols(c0, c1, c2), B;
  CHECK(A.m[0][0] == 1 && A.m[1][0] == 2 && A.m[2][0] == 3);
  CHECK(A.m[0][1] == 4 && A.m[0][2] == 7 && A.m[2][2] == 9);
  v = fk_mat3_col(A, 1);
  CHECK(v.x == 4 && v.y == 5 && v.z == 6);
  v = fk_mat3_row(A, 2);
  CHECK(v.x == 3 && v.y == 6 && v.z == 9);
  v = fk_mat3_col(A, 3);
  CHECK(isnan(v.x) && isnan(v.y) && isnan(v.z));
  v = fk_mat3_row(A, -1);
  CHECK(isnan(v.x));
  B = fk_mat3_from_rows(c0, c1, c2);
  CHECK(mat_eq(B, fk_mat3_transpose(A)));
  CHECK(mat_eq(fk_mat3_transpose(fk_mat3_transpose(A)), A));
  B = fk_mat3_outer(c0, c1); /* entry (i,j) = c0_i c1_j */
  CHECK(B.m[0][0] == 4 && B.m[0][2] == 6 && B.m[2][0] == 12 && B.m[1][1] == 10);
  B = fk_mat3_diag(2, 3, 4);
  CHECK(B.m[0][0] == 2 && B.m[1][1] == 3 && B.m[2][2] == 4 && B.m[0][1] == 0);
  CHECK(fk_mat3_trace(A) == 15);
  CHECK(fk_mat3_det(A) == 0); /* rows in arithmetic progression */
  CHECK(fk_mat3_det(fk_mat3_identity()) == 1);
  CHECK(fk_mat3_det(B) == 24);
  /* sum of squares 1..9 = 285 */
  CHECK_REL(fk_mat3_norm(A), sqrt(285.0), EPS);
  CHECK(fk_mat3_norm(fk_mat3_scale(fk_mat3_identity(), 0x1p1020)) ==
        sqrt(3.0) * 0x1p1020);
  CHECK(fk_mat3_norm(fk_mat3_scale(fk_mat3_identity(), 0x1p-1060)) ==
        sqrt(3.0) * 0x1p-1060);
  CHECK(fk_mat3_max_abs(fk_mat3_scale(A, -1)) == 9);
  B = A;
  B.m[2][1] = NAN;
  CHECK(isnan(fk_mat3_max_abs(B)));
  CHECK(isnan(fk_mat3_norm(B)));
  CHECK(isnan(fk_mat3_orth_residual(B)));
  B = fk_mat3_add(A, fk_mat3_identity());
  CHECK(B.m[0][0] == 2 && B.m[0][1] == 4);
  CHECK(mat_eq(fk_mat3_sub(B, fk_mat3_identity()), A));
  v = fk_mat3_mulv(A, fk_vec3_make(1, -1, 2)); /* = c0 - c1 + 2 c2 */
  CHECK(v.x == 11 && v.y == 13 && v.z == 15);
}

/* Small-integer matrices: every product and determinant is exact, so
 * associativity (23.2), det(AB) = det A det B, (AB)^T = B^T A^T and the
 * column picture of A v hold exactly. */
static void test_integer_identities(void) {
  int n;
  for (n = 0; n < 1000; n++) {
    fk_mat3 A = rand_int_mat(), B = rand_int_mat(), C = rand_int_mat();
    fk_mat3 AB = fk_mat3_mul(A, B);
    fk_vec3 v = fk_vec3_make(floor(fk_rng_uniform(-9, 9)), 1, -2), w, z;
    CHECK(mat_eq(fk_mat3_mul(AB, C), fk_mat3_mul(A, fk_mat3_mul(B, C))));
    /* |entries| <= 50 so |det| <= 6 * 50^3 < 2^20 and det(AB) < 2^40:
     * all exact in double. */
    CHECK(fk_mat3_det(AB) == fk_mat3_det(A) * fk_mat3_det(B));
    CHECK(mat_eq(fk_mat3_transpose(AB),
                 fk_mat3_mul(fk_mat3_transpose(B), fk_mat3_transpose(A))));
    w = fk_mat3_mulv(A, v);
    z = fk_vec3_add(fk_vec3_add(fk_vec3_scale(fk_mat3_col(A, 0), v.x),
                                fk_vec3_scale(fk_mat3_col(A, 1), v.y)),
                    fk_vec3_scale(fk_mat3_col(A, 2), v.z));
    CHECK(w.x == z.x && w.y == z.y && w.z == z.z);
    CHECK(fk_mat3_trace(AB) == fk_mat3_trace(fk_mat3_mul(B, A)));
  }
}

/* (23.4) is orthogonal with det 1 and trace 1 + 2 cos theta (23.6).
 * Entries of R_theta are cos, sin rounded (<= 1 ulp from libm ~ eps/2 +
 * eps/2); an entry of R^T R - I is a 2-term sum of products of such
 * entries: <= 2 * (2 * eps) + eps = 5 eps; we allow 6 eps. det: 5 eps times
 * the Leibniz absolute sum (<= 2 for R_theta) plus the entry errors
 * (<= 2 eps): 12 eps. The trace has one rounding beyond the entries: 3 eps. */
#define ORTH_TOL_RZ (6 * EPS)
#define DET_TOL_RZ (12 * EPS)
#define TRACE_TOL_RZ (3 * EPS)
static void test_rotation_z(void) {
  int n;
  double worst = 0;
  for (n = 0; n < 1000; n++) {
    double t = fk_rng_uniform(0, 2 * 3.141592653589793);
    fk_mat3 R = rot_z(t);
    double o = fk_mat3_orth_residual(R);
    CHECK_NEAR(o, 0.0, ORTH_TOL_RZ);
    if (o > worst) worst = o;
    CHECK_NEAR(fk_mat3_det(R), 1.0, DET_TOL_RZ);
    CHECK_NEAR(fk_mat3_trace(R), 1 + 2 * cos(t), TRACE_TOL_RZ);
  }
  printf("mat3: worst orth residual of (23.4) = %.3g\n", worst);
  CHECK(fk_mat3_orth_residual(fk_mat3_identity()) == 0);
  CHECK(fk_mat3_orth_residual(fk_mat3_diag(1, -1, -1)) == 0);
  CHECK(fk_mat3_orth_residual(fk_mat3_diag(2, 1, 1)) == 3);
}

int main(void) {
  fk_rng_seed(1234567u);
  test_construct();
  test_integer_identities();
  test_rotation_z();
  return fk_check_failures();
}
