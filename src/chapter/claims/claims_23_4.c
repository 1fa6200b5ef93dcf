/* claims_23_4.c -- section 23.4, imaginary quaternions and rotations:
 * Corollary 23.14 and the ambiguity at |x| = pi. */
#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/chapter/mat3_exp.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* Corollary 23.14: for x in B3(pi), the rotation R[q] with q from (23.34)
 * (cos(l/2) + sin(l/2) x/l, built by fk_quat_from_axis_angle) equals
 * expA[x] as the series (23.8) (fk_mat3_exp of A[x]): two independent
 * routes. */
static void cor_23_14(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Cor 23.14");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 1e-3, FK_PI);
    fk_mat3 Rq = fk_quat_to_mat3(fk_quat_from_axis_angle(x, fk_vec3_norm(x)));
    worst = vmax(worst, vmdiff(Rq, fk_mat3_exp(fk_so3_skew(x))));
  }
  r->value = worst;
  r->tolerance = 64 * VEPS;
  vjust(r, "64 eps: (23.34) 2 eps per component, x 4 through (23.32) = 8 "
              "eps, plus (23.32)'s own 4 eps; the series, |A|_inf <= 4.5, s <= 4 "
              "squarings, 3 (2^4 + 1) = 51 eps: 63 eps");
}

/* Section 23.4: at |x| = pi, x and -x give the same rotation (and only
 * there: the map B3(pi) -> SO(3) is otherwise injective, checked by the
 * log round trip exp -> log = identity inside the ball). */
static void sec_23_4_antipodes(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double same = 0.0, round = 0.0;
  vrng_init(&g, ctx, "Sec 23.4 antipodes");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 u = vrng_unit_vec(&g), x = vrng_vec(&g, 0.0, 3.0);
    same = vmax(same, vmdiff(fk_so3_exp(fk_vec3_scale(u, FK_PI)),
                                   fk_so3_exp(fk_vec3_scale(u, -FK_PI))));
    round = vmax(round, fk_vec3_dist(fk_so3_log(fk_so3_exp(x)), x));
  }
  r->value = vmax(same, round);
  r->tolerance = 64 * VEPS;
  vjust(r, "64 eps: exp 8 eps per entry (so3.h) on each side; the log round "
              "trip for |x| <= 3: log of a rotation within 8 eps is within "
              "8 eps / sin(|x|/2)-ish of x, i.e. 8 eps x (1/sin(1.5) ~ 1) plus "
              "log's own 10 eps, x 3 for |x| ~ 3: 54 eps");
  vnote(r, "max |exp(pi u) - exp(-pi u)| = %.3g; max |log exp x - x|, |x| <= 3: %.3g",
           same, round);
}

const vcheck verify_23_4[] = {
    {"Cor 23.14", "R[q] with q from (23.34) equals exp A[x] on B3(pi)", 1, cor_23_14},
    {"Sec 23.4 antipodes", "x, -x give the same rotation iff |x| = pi", 1,
     sec_23_4_antipodes},
};
const size_t verify_23_4_n = sizeof verify_23_4 / sizeof verify_23_4[0];
