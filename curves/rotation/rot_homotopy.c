/* Figure 23.6's family gamma[a](t) = expA[alpha[a,a](t)], 0 <= t <= 2 pi,
 * alpha[a,a](t) = pi a (0, cos t, sin t) (23.39). gamma[1] runs along a
 * great circle of S2(pi): two full turns (720 degrees) about e1, whose lift
 * closes (null-homotopic); gamma[0] is the identity curve; a -> gamma[1-a]
 * is a homotopy between them. Over 0 <= t <= pi, gamma[1] is a single turn
 * and its lift ends at -q. In B3(pi) iff 0 <= |a| <= 1. */
#include <math.h>
#include "frenetkit/rotation_curve.h"

static fk_vec3 rot_homotopy(double t, const void *ctx) {
  const double *p = ctx;
  double r = FK_PI * p[0];
  return (fk_vec3){0.0, r * cos(t), r * sin(t)};
}

const fk_curve fk_rotcurve_homotopy = {
    .name = "homotopy",
    .summary = "Figure 23.6: gamma[a] = expA[pi a (0, cos t, sin t)], t in [0, 2 pi]",
    .nparams = 1,
    .params = {{"a", 1.0, "radius in units of pi, 0..1 (1: two turns, 0: identity)"}},
    .t0 = 0.0,
    .t1 = 2.0 * FK_PI,
    .periodicity = FK_CURVE_PERIODIC,
    .period = 2.0 * FK_PI,
    .alpha = rot_homotopy,
};
