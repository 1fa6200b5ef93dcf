/* helix_exact.h -- the circular helix (cos t, sin t, t/2) and its exact
 * derivatives, for the tests of the differences (test_diff.c, test_step.c):
 * alpha' = (-sin, cos, 1/2), alpha'' = (-cos, -sin, 0), alpha''' = (sin,
 * -cos, 0); kappa = 0.8, tau = 0.4. */
#ifndef FK_TEST_HELIX_EXACT_H
#define FK_TEST_HELIX_EXACT_H
#include <math.h>

#include "frenetkit/types.h"

static inline fk_vec3 exact(int m, double t) {
  switch (m) {
  case 0: return (fk_vec3){cos(t), sin(t), 0.5 * t};
  case 1: return (fk_vec3){-sin(t), cos(t), 0.5};
  case 2: return (fk_vec3){-cos(t), -sin(t), 0};
  default: return (fk_vec3){sin(t), -cos(t), 0};
  }
}

static inline fk_vec3 helix(double t, const void *ctx) {
  (void)ctx;
  return exact(0, t);
}
#endif
