/* Example (ii) of section 23.5: beta(t) = pi (u1 cos(t/2) + u2 sin(t/2)),
 * -pi <= t <= pi, half a great circle on the boundary S2(pi) of B3(pi);
 * every delta(t) = expA[beta(t)] is a rotation by 180 degrees, and
 * delta(t) = R[u1] gamma(t) with gamma example (i) for u = u2 x u1.
 * u1 = (u1x, u1y, u1z) is normalised and u2 made orthonormal to it by
 * Gram-Schmidt (u2 - (u2.u1) u1, normalised); u1 = 0, or u2 parallel to u1,
 * gives NaN. beta(t + 4 pi) = beta(t); delta has period 2 pi. */
#include <math.h>
#include "frenetkit/rotation_curve.h"
#include "frenetkit/vec3.h"

static fk_vec3 rot_half_circle(double t, const void *ctx) {
  const double *p = ctx;
  fk_vec3 u1, u2;
  fk_vec3 w2 = fk_vec3_make(p[3], p[4], p[5]);
  if (!fk_vec3_unit(fk_vec3_make(p[0], p[1], p[2]), &u1) ||
      !fk_vec3_unit(fk_vec3_sub(w2, fk_vec3_scale(u1, fk_vec3_dot(w2, u1))), &u2))
    return fk_vec3_make(NAN, NAN, NAN);
  return fk_vec3_scale(
      fk_vec3_add(fk_vec3_scale(u1, cos(0.5 * t)), fk_vec3_scale(u2, sin(0.5 * t))),
      FK_PI);
}

const fk_curve fk_rotcurve_half_circle = {
    .name = "half_circle",
    .summary = "example (ii): beta(t) = pi (u1 cos(t/2) + u2 sin(t/2)), on S2(pi); "
               "delta = R[u1] gamma",
    .nparams = 6,
    .params = {{"u1x", 1.0, "u1 x (u1 is normalised)"},
               {"u1y", 0.0, "u1 y"},
               {"u1z", 0.0, "u1 z"},
               {"u2x", 0.0, "u2 x (made orthonormal to u1)"},
               {"u2y", 1.0, "u2 y"},
               {"u2z", 0.0, "u2 z"}},
    .t0 = -FK_PI,
    .t1 = FK_PI,
    .periodicity = FK_CURVE_PERIODIC,
    .period = 4.0 * FK_PI,
    .alpha = rot_half_circle,
};
