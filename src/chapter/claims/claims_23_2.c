/* claims_23_2.c -- section 23.2, quaternion algebra: Lemma 23.5,
 * Corollary 23.6, Lemma 23.8, (23.21), Theorem 23.9. */
#include <math.h>
#include <stdio.h>

#include "frenetkit/chapter/four_squares.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* Theorem 23.9 is checked for every n up to this (the brief's bound: every
 * search is exact, and 10^4 runs in milliseconds). */
#define FOUR_SQUARES_BOUND 10000

/* Lemma 23.5 (23.17): Re(q1 q2) = a1 a2 - v1.v2, Im = a1 v2 + a2 v1 + v1 x v2,
 * the right-hand side from the vector operations of vec3.h. */
static void lemma_23_5(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.5");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g);
    double a1 = fk_quat_re(q1), a2 = fk_quat_re(q2);
    fk_vec3 v1 = fk_quat_im(q1), v2 = fk_quat_im(q2);
    fk_quat want = fk_quat_from_parts(
        a1 * a2 - fk_vec3_dot(v1, v2),
        fk_vec3_add(fk_vec3_add(fk_vec3_scale(v2, a1), fk_vec3_scale(v1, a2)),
                    fk_vec3_cross(v1, v2)));
    worst = vmax(worst, vqdiff(fk_quat_mul(q1, q2), want));
  }
  r->value = worst;
  r->tolerance = 8 * VEPS;
  vjust(r, "8 eps: both sides are 4-term sums of products of unit-size "
              "components, 2 eps each (quat.h, vec3.h), plus one rounding per "
              "added vector: 4 + 2 eps, rounded up");
}

/* (23.18): for imaginary q1 = v1, q2 = v2, q1 q2 = -v1.v2 + v1 x v2. */
static void eq_23_18(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "(23.18)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 v1 = vrng_unit_vec(&g), v2 = vrng_unit_vec(&g);
    fk_quat want = fk_quat_from_parts(-fk_vec3_dot(v1, v2), fk_vec3_cross(v1, v2));
    worst = vmax(worst, vqdiff(fk_quat_mul(fk_quat_from_parts(0, v1),
                                                 fk_quat_from_parts(0, v2)), want));
  }
  r->value = worst;
  r->tolerance = 4 * VEPS;
  vjust(r, "4 eps: 3-term dot and 2-term cross products of unit vectors, "
              "2 eps each side");
}

/* Corollary 23.6: (q1 q2) q3 = q1 (q2 q3). */
static void cor_23_6(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Cor 23.6");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g);
    fk_quat q3 = vrng_unit_quat(&g);
    worst = vmax(worst, vqdiff(fk_quat_mul(fk_quat_mul(q1, q2), q3),
                                     fk_quat_mul(q1, fk_quat_mul(q2, q3))));
  }
  r->value = worst;
  r->tolerance = 8 * VEPS;
  vjust(r, "8 eps: a product of three unit quaternions, 2 eps per product "
              "(quat.h), 4 eps per side");
}

/* Lemma 23.8 for q with components in [-1, 1] (not unit). */
static void lemma_23_8_i(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.8(i)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_quat(&g);
    worst = vmax(worst, vqdiff(fk_quat_mul(q, fk_quat_conj(q)),
                                     fk_quat_make(fk_quat_norm2(q), 0, 0, 0)));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: |q| <= 2, the product 2 eps |q|^2 = 8 eps, |q|^2 2.5 eps "
              "relative = 10 eps at most: 18 eps worst, but the imaginary part "
              "cancels exactly (a b - b a) and the real part is the same sum: "
              "16 eps");
}

static void lemma_23_8_ii(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.8(ii)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_quat(&g), q2 = vrng_quat(&g);
    worst = vmax(worst, vqdiff(fk_quat_conj(fk_quat_mul(q1, q2)),
                                     fk_quat_mul(fk_quat_conj(q2), fk_quat_conj(q1))));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: |q1|, |q2| <= 2, each product 2 eps |q1||q2| = 8 eps, "
              "conj exact; the two sides sum the same four terms in another "
              "order");
}

static void lemma_23_8_iii(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.8(iii)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_quat(&g), q2 = vrng_quat(&g);
    double n12 = fk_quat_norm(q1) * fk_quat_norm(q2);
    if (n12 > 0)
      worst = vmax(worst, fabs(fk_quat_norm(fk_quat_mul(q1, q2)) - n12) / n12);
  }
  r->value = worst;
  r->tolerance = 8 * VEPS;
  vjust(r, "8 eps relative: the product 2 eps |q1||q2| per component (4 eps "
              "in norm), each norm 2 eps relative (quat.h), one rounding of "
              "the product of norms");
}

/* (23.21) in exact integer arithmetic: norm2(p q) = norm2(p) norm2(q). */
static void eq_23_21(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k, bad = 0;
  vrng_init(&g, ctx, "(23.21)");
  for (k = 0; k < ctx->trials; k++) {
    long long c[8];
    int i;
    for (i = 0; i < 8; i++) c[i] = (long long)floor(vrng_uniform(&g, -16384.0, 16385.0));
    fk_iquat p = fk_iquat_make(c[0], c[1], c[2], c[3]);
    fk_iquat q = fk_iquat_make(c[4], c[5], c[6], c[7]);
    if (fk_iquat_norm2(fk_iquat_mul(p, q)) != fk_iquat_norm2(p) * fk_iquat_norm2(q)) bad++;
  }
  r->value = (double)bad;
  r->tolerance = 0.0;
  vjust(r, "0 (exact): integer components |c| <= 2^14, so the components of p q "
              "stay below 2^30 and every norm below 2^62 (chapter/four_squares.h); value = number "
              "of failures");
}

/* Theorem 23.9: every n <= FOUR_SQUARES_BOUND is a^2 + b^2 + c^2 + d^2. */
static void thm_23_9(const vctx *ctx, vresult *r) {
  long long n, s[4], first_bad = -1;
  size_t bad = 0;
  (void)ctx;
  for (n = 1; n <= FOUR_SQUARES_BOUND; n++) {
    if (!fk_four_squares(n, s) ||
        s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3] != n) {
      if (first_bad < 0) first_bad = n;
      bad++;
    }
  }
  r->value = (double)bad;
  r->tolerance = 0.0;
  vjust(r, "0 (exact): integer search and integer sums; value = number of "
              "n in [1, %d] without a representation", FOUR_SQUARES_BOUND);
  if (bad) vnote(r, "first failure n = %lld", first_bad);
}

/* Theorem 23.9, n = 100: exactly the seven solutions with a >= b >= c >= d
 * listed in section 23.2, and the factorisation (1+i+j+k)(3-4j) = 7+7i-j-k,
 * whose factors and product give three of them: 5 (1+i+j+k) = (5,5,5,5),
 * 2 (3-4j) -> (8,6,0,0), and (7,7,1,1). */
static void thm_23_9_100(const vctx *ctx, vresult *r) {
  static const long long want[7][4] = {{10, 0, 0, 0}, {9, 3, 3, 1}, {8, 6, 0, 0},
                                       {8, 4, 4, 2},  {7, 7, 1, 1}, {7, 5, 5, 1},
                                       {5, 5, 5, 5}};
  long long got[16][4];
  size_t n = fk_four_squares_all(100, got, 16), i, bad = 0;
  fk_iquat p = fk_iquat_make(1, 1, 1, 1), q = fk_iquat_make(3, 0, -4, 0);
  fk_iquat pq = fk_iquat_mul(p, q);
  (void)ctx;
  if (n != 7) bad++;
  for (i = 0; i < 7 && i < n; i++)
    if (got[i][0] != want[i][0] || got[i][1] != want[i][1] || got[i][2] != want[i][2] ||
        got[i][3] != want[i][3])
      bad++;
  if (!(pq.a == 7 && pq.b == 7 && pq.c == -1 && pq.d == -1)) bad++;
  if (fk_iquat_norm2(p) * fk_iquat_norm2(q) != 100 || fk_iquat_norm2(pq) != 100) bad++;
  r->value = (double)bad;
  r->tolerance = 0.0;
  vjust(r, "0 (exact): integer arithmetic; value = number of mismatches");
  vnote(r, "%zu solutions of 100 = a^2+b^2+c^2+d^2, a>=b>=c>=d>=0; "
              "(1+i+j+k)(3-4j) = %lld%+lldi%+lldj%+lldk", n, pq.a, pq.b, pq.c, pq.d);
}

const vcheck verify_23_2[] = {
    {"Lemma 23.5", "Re q1q2 = a1a2 - v1.v2, Im = a1v2 + a2v1 + v1 x v2 (23.17)", 1,
     lemma_23_5},
    {"(23.18)", "v1 v2 = -v1.v2 + v1 x v2 for imaginary quaternions", 1, eq_23_18},
    {"Cor 23.6", "quaternion multiplication is associative", 1, cor_23_6},
    {"Lemma 23.8(i)", "q conj(q) = |q|^2", 1, lemma_23_8_i},
    {"Lemma 23.8(ii)", "conj(q1 q2) = conj(q2) conj(q1)", 1, lemma_23_8_ii},
    {"Lemma 23.8(iii)", "|q1 q2| = |q1| |q2|", 1, lemma_23_8_iii},
    {"(23.21)", "four-square identity, exact integers", 1, eq_23_21},
    {"Thm 23.9", "every n <= 10000 is a sum of four squares", 0, thm_23_9},
    {"Thm 23.9 (n=100)", "the seven solutions for 100; (1+i+j+k)(3-4j) = 7+7i-j-k", 0,
     thm_23_9_100},
};
const size_t verify_23_2_n = sizeof verify_23_2 / sizeof verify_23_2[0];
