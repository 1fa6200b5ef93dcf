/* claims_23_5.c -- section 23.5, rotation curves: (23.37) and
 * Proposition 23.15. (Definition 23.16 and the curves (23.38), (23.39)
 * wait for rotation_curve.h.) */
#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"
#include "verify.h"

/* (23.37): the columns of (23.32) satisfy c1 x c2 = c3. */
static void eq_23_37(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double worst = 0.0;
  fk_vrng_init(&g, ctx, "(23.37)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 R = fk_quat_to_mat3(fk_vrng_unit_quat(&g));
    worst = fk_vmax(worst, fk_vec3_dist(fk_vec3_cross(fk_mat3_col(R, 0), fk_mat3_col(R, 1)),
                                        fk_mat3_col(R, 2)));
  }
  r->value = worst;
  r->tolerance = 16 * FK_VEPS;
  fk_vjust(r, "16 eps: entries 4 eps, the cross product of unit columns 2 x 4 "
              "eps carried + 1 eps of its own, c3 4 eps: 13 eps, rounded up");
}

/* Proposition 23.15: R -> (c1, c2) maps SO(3) to the unit tangent bundle
 * {(u, w) : |u| = |w| = 1, u . w = 0} of S^2, and (u, w) -> [u w u x w]
 * maps back: both round trips are the identity. */
static void prop_23_15(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double bundle = 0.0, there = 0.0, back = 0.0;
  fk_vrng_init(&g, ctx, "Prop 23.15");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 R = fk_quat_to_mat3(fk_vrng_unit_quat(&g)), S;
    fk_vec3 u = fk_mat3_col(R, 0), w = fk_mat3_col(R, 1), u2, w2;
    /* the image is in the bundle */
    bundle = fk_vmax(bundle, fabs(fk_vec3_norm(u) - 1.0));
    bundle = fk_vmax(bundle, fabs(fk_vec3_norm(w) - 1.0));
    bundle = fk_vmax(bundle, fabs(fk_vec3_dot(u, w)));
    /* SO(3) -> bundle -> SO(3) */
    there = fk_vmax(there, fk_vmdiff(fk_mat3_from_cols(u, w, fk_vec3_cross(u, w)), R));
    /* bundle -> SO(3) -> bundle, from a random point of the bundle */
    u2 = fk_vrng_unit_vec(&g);
    (void)fk_vec3_unit(fk_vec3_cross(u2, fk_vrng_unit_vec(&g)), &w2);
    S = fk_mat3_from_cols(u2, w2, fk_vec3_cross(u2, w2));
    back = fk_vmax(back, fk_so3_residual(S));
    back = fk_vmax(back, fk_vec3_dist(fk_mat3_col(S, 0), u2) + fk_vec3_dist(fk_mat3_col(S, 1), w2));
  }
  r->value = fk_vmax(fk_vmax(bundle, there), back);
  r->tolerance = 32 * FK_VEPS;
  fk_vjust(r, "32 eps: the columns of R[q] 4 eps each, so norms and u . w "
              "8 eps, the third column 13 eps (as (23.37)); the residual of "
              "[u w u x w] for u, w orthonormal to 2 eps: ~10 eps, plus "
              "det's 26 eps bound (mat3.h): 32 eps");
  fk_vnote(r, "in the bundle: %.3g; SO(3) round trip %.3g; bundle round trip "
              "(SO(3) residual / column match) %.3g", bundle, there, back);
}

const fk_vcheck fk_verify_23_5[] = {
    {"(23.37)", "columns of R[q]: c1 x c2 = c3", 1, eq_23_37},
    {"Prop 23.15", "SO(3) <-> unit tangent bundle of S^2, both round trips", 1, prop_23_15},
};
const size_t fk_verify_23_5_n = sizeof fk_verify_23_5 / sizeof fk_verify_23_5[0];
