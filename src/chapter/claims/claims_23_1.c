/* claims_23_1.c -- section 23.1, orthogonal matrices: Lemma 23.2, (23.6),
 * (23.9), Lemma 23.3, Theorem 23.4. */
#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/chapter/mat3_exp.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* A random rotation: R[q] for q uniform on S^3, so uniform on SO(3). */
static fk_mat3 rand_rotation(vrng *g, fk_quat *q) {
  fk_quat u = vrng_unit_quat(g);
  if (q) *q = u;
  return fk_quat_to_mat3(u);
}

/* A unit vector perpendicular to the unit u: u x e, e the basis vector
 * least aligned with u (so |u x e| >= sqrt(2/3)). */
static fk_vec3 perpendicular(fk_vec3 u) {
  fk_vec3 e = fk_vec3_make(1, 0, 0), w;
  if (fabs(u.y) <= fabs(u.x) && fabs(u.y) <= fabs(u.z)) e = fk_vec3_make(0, 1, 0);
  else if (fabs(u.z) <= fabs(u.x)) e = fk_vec3_make(0, 0, 1);
  (void)fk_vec3_unit(fk_vec3_cross(u, e), &w);
  return w;
}

/* (23.4) */
static fk_mat3 R_theta(double theta) {
  fk_mat3 R = fk_mat3_identity();
  R.m[0][0] = cos(theta); R.m[0][1] = -sin(theta);
  R.m[1][0] = sin(theta); R.m[1][1] = cos(theta);
  return R;
}

/* Lemma 23.2: for A in SO(3) the axis w3 (the eigenvector of eigenvalue 1,
 * from fk_so3_log) completed to a positive orthonormal basis P = [w1 w2 w3]
 * gives P^T A P = R_theta, theta = |log A|, and tr A = 1 + 2 cos theta
 * (23.6). */
static void lemma_23_2(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, tr_worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.2");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 A = rand_rotation(&g, NULL), P;
    fk_vec3 x = fk_so3_log(A), w1, w2, w3;
    double theta = fk_vec3_norm(x);
    if (!fk_vec3_unit(x, &w3)) w3 = fk_vec3_make(0, 0, 1); /* A = I: any axis */
    w1 = perpendicular(w3);
    w2 = fk_vec3_cross(w3, w1);
    P = fk_mat3_from_cols(w1, w2, w3);
    worst = vmax(worst, vmdiff(fk_mat3_mul(fk_mat3_transpose(P), fk_mat3_mul(A, P)),
                                     R_theta(theta)));
    tr_worst = vmax(tr_worst, fabs(fk_mat3_trace(A) - (1.0 + 2.0 * cos(theta))));
  }
  r->value = vmax(worst, tr_worst);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: entries of R[q] 4 eps, axis and angle from log 10 eps "
              "(so3.h), two products with the orthonormal P 2 eps each, "
              "R_theta 1 eps: 21 eps, rounded up");
  vnote(r, "max |P^T A P - R_theta| = %.3g, max |tr A - (1 + 2 cos theta)| "
              "(23.6) = %.3g", worst, tr_worst);
}

/* (23.9) det exp A = exp tr A, for general (non-skew, non-normal) A with
 * entries uniform in [-1, 1], exp by fk_mat3_exp (scaling and squaring). */
static void eq_23_9(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "(23.9)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 A;
    int i, j;
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) A.m[i][j] = vrng_uniform(&g, -1, 1);
    worst = vmax(worst, fabs(fk_mat3_det(fk_mat3_exp(A)) / exp(fk_mat3_trace(A)) - 1.0));
  }
  r->value = worst;
  r->tolerance = 128 * VEPS;
  vjust(r, "128 eps relative: |A|_inf <= 3 needs s <= 3 squarings, so exp A "
              "is within 3 (2^3 + 1) = 27 eps normwise (mat3_exp.h); det "
              "triples a relative perturbation (81 eps) and adds its own 26 "
              "eps (mat3.h); exp(tr A) 1 eps: 108 eps, rounded up");
}

/* (23.9) on the chapter's hard case, a matrix that is not diagonalizable:
 * the Jordan block J = I + N (N^3 = 0), exp J = e (I + N + N^2/2) exactly,
 * det = e^3. */
static void eq_23_9_jordan(const vctx *ctx, vresult *r) {
  fk_mat3 J = fk_mat3_identity(), E, want = fk_mat3_identity();
  double e = exp(1.0), det_err;
  (void)ctx;
  J.m[0][1] = J.m[1][2] = 1.0;
  want.m[0][1] = want.m[1][2] = 1.0;
  want.m[0][2] = 0.5;
  want = fk_mat3_scale(want, e);
  E = fk_mat3_exp(J);
  det_err = fabs(fk_mat3_det(E) / exp(3.0) - 1.0);
  r->value = vmax(det_err, vmdiff(E, want) / e);
  r->tolerance = 64 * VEPS;
  vjust(r, "64 eps relative: |J|_inf = 2, s = 2 squarings, exp J within "
              "3 (2^2 + 1) = 15 eps normwise; det of the triangular result 3 x 15 "
              "+ 5 eps (one nonzero Leibniz term)");
  vnote(r, "|det exp J / e^3 - 1| = %.3g; max |exp J - e (I + N + N^2/2)| / e = %.3g",
           det_err, vmdiff(E, want) / e);
}

/* Lemma 23.3: exp of a skew matrix, by the series (23.8) itself
 * (fk_mat3_exp, not Rodrigues), is in SO(3). */
static void lemma_23_3(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.3");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 0.0, 2.0 * FK_PI);
    worst = vmax(worst, fk_so3_residual(fk_mat3_exp(fk_so3_skew(x))));
  }
  r->value = worst;
  r->tolerance = 256 * VEPS;
  vjust(r, "256 eps: |A[x]|_inf <= sqrt(2) |x| <= 8.9 for |x| <= 2 pi needs "
              "s <= 5 squarings, so exp A is within 3 (2^5 + 1) = 99 eps "
              "normwise; A^T A - I doubles it, det triples it (+26 eps): "
              "<= 323 eps in the worst case of the bound, 256 covers the "
              "first-order sum 2 x 99 + 26 + margin");
}

/* Theorem 23.4(i), (23.13): Rodrigues' formula (fk_so3_exp) equals the
 * exponential series (fk_mat3_exp of A[x]). */
static void thm_23_4_i(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Thm 23.4(i)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 0.0, FK_PI);
    worst = vmax(worst, vmdiff(fk_so3_exp(x), fk_mat3_exp(fk_so3_skew(x))));
  }
  r->value = worst;
  r->tolerance = 64 * VEPS;
  vjust(r, "64 eps: (23.13) 8 eps per entry (so3.h); the series, |A|_inf <= "
              "4.5 for |x| <= pi, s <= 4 squarings, 3 (2^4 + 1) = 51 eps: 59 eps");
}

/* Theorem 23.4(ii) (proved by Corollary 23.14): every P in SO(3) is
 * expA[x] with x in B3(pi) -- x = log P -- and x is its axis: P x = x. */
static void thm_23_4_ii(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, axis = 0.0, outside = 0.0;
  vrng_init(&g, ctx, "Thm 23.4(ii)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 P = rand_rotation(&g, NULL);
    fk_vec3 x = fk_so3_log(P);
    double l = fk_vec3_norm(x);
    worst = vmax(worst, vmdiff(fk_so3_exp(x), P));
    if (l > 0) axis = vmax(axis, fk_vec3_dist(fk_mat3_mulv(P, x), x) / l);
    if (l > FK_PI) outside = vmax(outside, l - FK_PI);
  }
  r->value = vmax(vmax(worst, axis), outside);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: R[q] 4 eps, log 10 eps (so3.h), exp 8 eps per entry, "
              "P x 2 eps relative: 24 eps, rounded up");
  vnote(r, "max |exp A[log P] - P| = %.3g, max |P x - x|/|x| = %.3g, "
              "max (|x| - pi)+ = %.3g", worst, axis, outside);
}

const vcheck verify_23_1[] = {
    {"Lemma 23.2", "A in SO(3) is P R_theta P^-1; tr A = 1 + 2 cos theta (23.6)", 1,
     lemma_23_2},
    {"(23.9)", "det exp A = exp tr A, general 3x3 A", 1, eq_23_9},
    {"(23.9) Jordan", "det exp A = exp tr A for a non-diagonalizable A", 0, eq_23_9_jordan},
    {"Lemma 23.3", "exp of a skew matrix is in SO(3)", 1, lemma_23_3},
    {"Thm 23.4(i)", "exp A[x] = I + sin l/l A + (1 - cos l)/l^2 A^2 (23.13)", 1, thm_23_4_i},
    {"Thm 23.4(ii)", "every rotation is exp A[x], x in B3(pi), axis x", 1, thm_23_4_ii},
};
const size_t verify_23_1_n = sizeof verify_23_1 / sizeof verify_23_1[0];
