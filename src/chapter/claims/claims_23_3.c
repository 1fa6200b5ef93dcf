/* claims_23_3.c -- section 23.3, unit quaternions and rotations:
 * Lemma 23.10, Theorem 23.11, (23.31), Proposition 23.12, Corollary 23.13. */
#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* Lemma 23.10: for unit q and imaginary w, p = q w conj(q) (two Hamilton
 * products) is imaginary, |p| = |w|, and w -> p is orthogonal (its matrix,
 * columns p(i), p(j), p(k), has A^T A = I). */
static void lemma_23_10(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double re = 0.0, norm = 0.0, orth = 0.0;
  vrng_init(&g, ctx, "Lemma 23.10");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g);
    fk_vec3 w = vrng_unit_vec(&g), col[3];
    fk_quat p = fk_quat_mul(fk_quat_mul(q, fk_quat_from_parts(0, w)), fk_quat_conj(q));
    int j;
    re = vmax(re, fabs(p.a));
    norm = vmax(norm, fabs(fk_quat_norm(p) - 1.0));
    for (j = 0; j < 3; j++) {
      fk_quat e = fk_quat_make(0, j == 0, j == 1, j == 2);
      col[j] = fk_quat_im(fk_quat_mul(fk_quat_mul(q, e), fk_quat_conj(q)));
    }
    orth = vmax(orth, fk_mat3_orth_residual(fk_mat3_from_cols(col[0], col[1], col[2])));
  }
  r->value = vmax(vmax(re, norm), orth);
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: q w conj(q) is two products of unit quaternions, 4 eps "
              "per component; |p| adds 2 eps; A^T A - I doubles the columns' "
              "error (8 eps) and adds a 3-term sum (2 eps): 10 eps, rounded up");
  vnote(r, "max |Re p| = %.3g, max ||p| - |w|| = %.3g, max |A^T A - I| = %.3g", re,
           norm, orth);
}

/* Theorem 23.11: with theta = 2 arccos(Re q) (= 2 atan2(|v|, a) for unit q,
 * the stable form), w3 = v/|v|, w1 perpendicular, w2 = w3 w1 = w3 x w1:
 * R[q] w3 = w3 (23.27), R[q] w1 = w1 cos theta + w2 sin theta (23.28),
 * R[q] w2 = w2 cos theta - w1 sin theta (23.29): the counterclockwise
 * rotation about Im q. R[q] is fk_quat_rotate, (23.26). */
static void thm_23_11(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Thm 23.11");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g);
    fk_vec3 v = fk_quat_im(q), w1, w2, w3, e;
    double theta = 2.0 * atan2(fk_vec3_norm(v), q.a), c = cos(theta), s = sin(theta);
    if (!fk_vec3_unit(v, &w3)) continue; /* q = +-1: the identity, no axis */
    e = fabs(w3.x) < 0.5 ? fk_vec3_make(1, 0, 0) : fk_vec3_make(0, 1, 0);
    (void)fk_vec3_unit(fk_vec3_cross(w3, e), &w1);
    w2 = fk_quat_im(fk_quat_mul(fk_quat_from_parts(0, w3), fk_quat_from_parts(0, w1)));
    worst = vmax(worst, fk_vec3_dist(fk_quat_rotate(q, w3), w3));
    worst = vmax(worst, fk_vec3_dist(fk_quat_rotate(q, w1),
                                        fk_vec3_add(fk_vec3_scale(w1, c), fk_vec3_scale(w2, s))));
    worst = vmax(worst, fk_vec3_dist(fk_quat_rotate(q, w2),
                                        fk_vec3_sub(fk_vec3_scale(w2, c), fk_vec3_scale(w1, s))));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: R[q] w 6 eps |w| (quat.h); the basis 2 eps; theta by "
              "atan2 2 eps relative (2 arccos would lose half the digits near "
              "Re q = +-1), cos/sin 1 eps: 11 eps, rounded up");
}

/* (23.31): R[q1 q2] = R[q1] R[q2] as matrices. */
static void eq_23_31(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "(23.31)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g);
    worst = vmax(worst, vmdiff(fk_quat_to_mat3(fk_quat_mul(q1, q2)),
                                     fk_mat3_mul(fk_quat_to_mat3(q1), fk_quat_to_mat3(q2))));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: the product q1 q2 2 eps (x 4 through the quadratic "
              "entries = 8 eps), each R[q] 4 eps, the matrix product 2 eps plus "
              "2 x 4 eps carried: 8 + 4 + 10 = 22 eps worst, first-order "
              "estimate 16 eps (the errors are not aligned)");
}

/* Proposition 23.12: (23.32) is the matrix of R[q]: its columns are
 * R[q] e1, R[q] e2, R[q] e3 computed by (23.26) (fk_quat_rotate, a
 * different formula), and its entries are the chapter's expressions. */
static void prop_23_12(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, formula = 0.0;
  vrng_init(&g, ctx, "Prop 23.12");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g);
    fk_mat3 R = fk_quat_to_mat3(q), M;
    double a = q.a, b = q.b, c = q.c, d = q.d;
    int j;
    for (j = 0; j < 3; j++)
      worst = vmax(worst, fk_vec3_dist(fk_mat3_col(R, j),
                                          fk_quat_rotate(q, fk_vec3_make(j == 0, j == 1, j == 2))));
    /* (23.32) as printed, the independent truth */
    M.m[0][0] = a * a + b * b - c * c - d * d;
    M.m[0][1] = 2 * b * c - 2 * a * d;
    M.m[0][2] = 2 * a * c + 2 * b * d;
    M.m[1][0] = 2 * b * c + 2 * a * d;
    M.m[1][1] = a * a - b * b + c * c - d * d;
    M.m[1][2] = 2 * c * d - 2 * a * b;
    M.m[2][0] = 2 * b * d - 2 * a * c;
    M.m[2][1] = 2 * a * b + 2 * c * d;
    M.m[2][2] = a * a - b * b - c * c + d * d;
    formula = vmax(formula, vmdiff(R, M));
  }
  r->value = vmax(worst, formula);
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: (23.32) 4 eps per entry (quat.h), (23.26) 6 eps, and the "
              "literal (23.32) 4 eps: 10 eps between any two, rounded up");
  vnote(r, "columns vs (23.26): %.3g; entries vs (23.32) as printed: %.3g", worst,
           formula);
}

static void prop_23_12_det(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Prop 23.12 (det)");
  for (k = 0; k < ctx->trials; k++)
    worst = vmax(worst, fabs(fk_mat3_det(fk_quat_to_mat3(vrng_unit_quat(&g))) - 1.0));
  r->value = worst;
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: entries 4 eps, det of a matrix with unit rows triples "
              "a relative perturbation (12 eps) and adds its own rounding, "
              "<= 26 eps by mat3.h's bound (~5 in practice)");
}

/* Corollary 23.13: q1 = cos(t1/2) + sin(t1/2) v1, q2 = cos(t2/2) + sin(t2/2) v2
 * with v1 . v2 = 0 (any orthonormal pair, not only i, j): q1 q2 is the
 * rotation by theta with cos(theta/2) = cos(t1/2) cos(t2/2), about
 * s1 c2 v1 + c1 s2 v2 + s1 s2 v1 x v2 (i, j, k in the chapter's frame). The
 * library gives the angle and axis (fk_quat_axis_angle). */
static void cor_23_13(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Cor 23.13");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 v1 = vrng_unit_vec(&g), v2, v3, axis, want;
    double t1 = vrng_uniform(&g, 0, 2 * FK_PI), t2 = vrng_uniform(&g, 0, 2 * FK_PI);
    double c1 = cos(t1 / 2), s1 = sin(t1 / 2), c2 = cos(t2 / 2), s2 = sin(t2 / 2);
    double theta, n;
    (void)fk_vec3_unit(fk_vec3_cross(v1, vrng_unit_vec(&g)), &v2);
    v3 = fk_vec3_cross(v1, v2);
    fk_quat q = fk_quat_mul(fk_quat_from_axis_angle(v1, t1), fk_quat_from_axis_angle(v2, t2));
    if (!fk_quat_axis_angle(q, &axis, &theta)) continue;
    worst = vmax(worst, fabs(cos(theta / 2) - c1 * c2));
    want = fk_vec3_add(fk_vec3_add(fk_vec3_scale(v1, s1 * c2), fk_vec3_scale(v2, c1 * s2)),
                       fk_vec3_scale(v3, s1 * s2));
    n = fk_vec3_norm(want); /* = sin(theta/2) */
    /* n axis = Im(q1 q2) in exact arithmetic: the axis (error ~eps/n) is
     * compared after scaling by n, which also checks its sign */
    worst = vmax(worst, fk_vec3_dist(fk_vec3_scale(axis, n), want));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: the product 2 eps, the half-angle cos/sin 1 eps each, "
              "the axis from axis_angle 2 eps (quat.h) compared as "
              "sin(theta/2) axis, so that its eps/sin(theta/2) conditioning is "
              "scaled out: ~8 eps, doubled");
}

const vcheck verify_23_3[] = {
    {"Lemma 23.10", "w -> q w conj(q) is an orthogonal map of Im H", 1, lemma_23_10},
    {"Thm 23.11", "R[q] = rotation by 2 arccos(Re q) about Im q, counterclockwise", 1,
     thm_23_11},
    {"(23.31)", "R[q1 q2] = R[q1] R[q2]", 1, eq_23_31},
    {"Prop 23.12", "R[q] has the matrix (23.32)", 1, prop_23_12},
    {"Prop 23.12 (det)", "det (23.32) = 1", 1, prop_23_12_det},
    {"Cor 23.13", "orthogonal axes: cos(theta/2) = c1 c2, axis (s1c2, c1s2, s1s2)", 1,
     cor_23_13},
};
const size_t verify_23_3_n = sizeof verify_23_3 / sizeof verify_23_3[0];
