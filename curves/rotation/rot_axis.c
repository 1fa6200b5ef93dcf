/* Example (i) of section 23.5: alpha(t) = t u, -pi <= t <= pi, a diameter of
 * B3(pi); gamma(t) = expA[t u] is the rotation by t about u, and its unit
 * quaternion is (23.38) cos(t/2) + u sin(t/2). gamma is closed (expA[-pi u]
 * = expA[pi u]) but its lift ends at -q: one full turn, not null-homotopic.
 * u = (ux, uy, uz) is normalised here; u = 0 gives NaN (no axis). */
#include <math.h>
#include "frenetkit/rotation_curve.h"
#include "frenetkit/vec3.h"

static fk_vec3 rot_axis(double t, const void *ctx) {
  const double *p = ctx;
  fk_vec3 u;
  if (!fk_vec3_unit(fk_vec3_make(p[0], p[1], p[2]), &u))
    return fk_vec3_make(NAN, NAN, NAN);
  return fk_vec3_scale(u, t);
}

const fk_curve fk_rotcurve_axis = {
    .name = "axis",
    .summary = "example (i): alpha(t) = t u, u normalised; gamma = rotation by t "
               "about u, quaternion (23.38)",
    .nparams = 3,
    .params = {{"ux", 0.0, "axis x (normalised inside)"},
               {"uy", 0.0, "axis y"},
               {"uz", 1.0, "axis z"}},
    .t0 = -FK_PI,
    .t1 = FK_PI,
    .periodicity = FK_APERIODIC,
    .period = 0.0,
    .alpha = rot_axis,
};
