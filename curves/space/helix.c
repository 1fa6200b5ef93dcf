/* helix[a,b,c](t) = (a cos t, b sin t, c t): sections 7.3 and 23.7.
 * The curve is translated by (0, 0, 2 pi c) after one turn while its Frenet
 * frame returns to itself: a closed rotation curve from an open curve. */
#include <math.h>
#include "frenetkit/curve.h"

static fk_vec3 helix(double t, const void *ctx) {
  const double *p = ctx;
  return (fk_vec3){p[0] * cos(t), p[1] * sin(t), p[2] * t};
}

const fk_curve fk_curve_helix = {
    .name = "helix",
    .summary = "helix[a,b,c](t) = (a cos t, b sin t, c t), section 23.7",
    .nparams = 3,
    .params = {{"a", 1.0, "x semi-axis"},
               {"b", 1.0, "y semi-axis (a = b: circular helix)"},
               {"c", 0.5, "rise per radian"}},
    .t0 = 0.0,
    .t1 = 2.0 * FK_PI,
    .periodicity = FK_FRAME_PERIODIC,
    .period = 2.0 * FK_PI,
    .alpha = helix,
};
