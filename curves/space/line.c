/* line(t) = p + t u: a straight line, the curve with no Frenet frame
 * (curvature 0 everywhere). Kept in the catalog as the test case of
 * degenerate geometry: analyze refuses it. */
#include "frenetkit/curve.h"

static fk_vec3 line(double t, const void *ctx) {
  const double *p = ctx;
  return (fk_vec3){p[0] + t * p[3], p[1] + t * p[4], p[2] + t * p[5]};
}

const fk_curve fk_curve_line = {
    .name = "line",
    .summary = "line(t) = (x0, y0, z0) + t (ux, uy, uz): no Frenet frame",
    .nparams = 6,
    .params = {{"x0", 0.0, "point at t = 0"},
               {"y0", 0.0, "point at t = 0"},
               {"z0", 0.0, "point at t = 0"},
               {"ux", 1.0, "direction"},
               {"uy", 2.0, "direction"},
               {"uz", 3.0, "direction"}},
    .t0 = -1.0,
    .t1 = 1.0,
    .periodicity = FK_APERIODIC,
    .alpha = line,
};
