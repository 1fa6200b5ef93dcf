/* viviani[a](t) = a (1 + cos t, sin t, 2 sin(t/2)): the intersection of the
 * sphere of radius 2a about the origin with the cylinder of radius a about
 * (a, 0, z); closed with period 4 pi. Its tangent is (23.46), Figure 23.8. */
#include <math.h>
#include "frenetkit/curve.h"

static fk_vec3 viviani(double t, const void *ctx) {
  const double a = *(const double *)ctx;
  return (fk_vec3){a * (1.0 + cos(t)), a * sin(t), 2.0 * a * sin(0.5 * t)};
}

const fk_curve fk_curve_viviani = {
    .name = "viviani",
    .summary = "viviani[a](t) = a (1 + cos t, sin t, 2 sin(t/2)), (23.46)",
    .nparams = 1,
    .params = {{"a", 1.0, "radius of the cylinder (sphere radius 2a)"}},
    .t0 = 0.0,
    .t1 = 4.0 * FK_PI,
    .periodicity = FK_CURVE_PERIODIC,
    .period = 4.0 * FK_PI,
    .alpha = viviani,
};
