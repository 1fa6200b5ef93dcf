/* twisted_cubic(t) = (t, t^2, t^3), (23.44). Its frame tends to the limits
 * (23.45) as t -> +-infinity, which closes the rotation curve. */
#include "frenetkit/curve.h"

static fk_vec3 twisted_cubic(double t, const void *ctx) {
  (void)ctx;
  return (fk_vec3){t, t * t, t * t * t};
}

const fk_curve fk_curve_twisted_cubic = {
    .name = "twisted_cubic",
    .summary = "twisted_cubic(t) = (t, t^2, t^3), (23.44)",
    .nparams = 0,
    .t0 = -2.0,
    .t1 = 2.0,
    .periodicity = FK_APERIODIC,
    /* (23.45): T -> (0,0,1), N -> (0,-1,0), B -> (1,0,0) as t -> +-inf;
     * the columns of the matrix adjoined in section 23.7. */
    .has_limit_frame = 1,
    .limit_frame = {{{0, 0, 1}, {0, -1, 0}, {1, 0, 0}}},
    .alpha = twisted_cubic,
};
