/* The ellipses (23.39): alpha[a,b](t) = pi (0, a cos t, b sin t),
 * -pi <= t <= pi, in the plane x = 0 of B3(pi), which requires
 * a^2 cos^2 t + b^2 sin^2 t <= 1, i.e. max(a, b) <= 1. Both alpha and
 * gamma = expA[alpha] are closed. Defaults a = 0.9, b = 0.27: Figure 23.1's
 * proportions (section 23.7) with the factor pi of (23.39). */
#include <math.h>
#include "frenetkit/rotation_curve.h"

static fk_vec3 rot_ellipse(double t, const void *ctx) {
  const double *p = ctx;
  return (fk_vec3){0.0, FK_PI * p[0] * cos(t), FK_PI * p[1] * sin(t)};
}

const fk_curve fk_rotcurve_ellipse = {
    .name = "ellipse",
    .summary = "(23.39): alpha[a,b](t) = pi (0, a cos t, b sin t), max(a,b) <= 1",
    .nparams = 2,
    .params = {{"a", 0.9, "semi-axis along e2, in units of pi"},
               {"b", 0.27, "semi-axis along e3, in units of pi"}},
    .t0 = -FK_PI,
    .t1 = FK_PI,
    .periodicity = FK_CURVE_PERIODIC,
    .period = 2.0 * FK_PI,
    .alpha = rot_ellipse,
};
