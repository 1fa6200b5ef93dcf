/* The rotation curve of Figure 23.1 (section 23.7):
 * gamma(u) = expA[(0, 9/10 cos u, 27/100 sin u)], 0 <= u <= 2 pi, in the
 * notation of (23.10), with NO factor pi (unlike (23.39)): rotations by at
 * most 0.9 rad about axes in the plane x = 0. */
#include <math.h>
#include "frenetkit/rotation_curve.h"

static fk_vec3 rot_figure_23_1(double u, const void *ctx) {
  (void)ctx;
  return (fk_vec3){0.0, 0.9 * cos(u), 0.27 * sin(u)};
}

const fk_curve fk_rotcurve_figure_23_1 = {
    .name = "figure_23_1",
    .summary = "Figure 23.1: gamma(u) = expA[(0, 9/10 cos u, 27/100 sin u)]",
    .nparams = 0,
    .t0 = 0.0,
    .t1 = 2.0 * FK_PI,
    .periodicity = FK_CURVE_PERIODIC,
    .period = 2.0 * FK_PI,
    .alpha = rot_figure_23_1,
};
