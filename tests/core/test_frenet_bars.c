/* frenet.h's first-order bars on curvature and torsion against brute
 * force: a jet whose derivatives are known exactly, with a bound e on only
 * one of alpha', alpha'', alpha''' at a time. Every corner of the box
 * d +- e (the extreme points of a first-order change) is evaluated by the
 * closed forms kappa = |a' x a''| / |a'|^3, tau = [a' a'' a'''] / |a' x
 * a''|^2; the largest change must be within the bar. With e = 1e-7 |d| the
 * second-order terms are ~1e-7 of the first: the bar gets a factor
 * 1 + 1e-5. Each of the three terms of d[a' a'' a'''] is needed (a bar
 * without one fails its jet). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/frenet.h"
#include "frenetkit/vec3.h"

static void closed(const fk_vec3 d[4], double *k, double *tau) {
  const fk_vec3 c = fk_vec3_cross(d[1], d[2]);
  const double v = fk_vec3_norm(d[1]), cc = fk_vec3_dot(c, c);
  *k = sqrt(cc) / (v * v * v);
  *tau = fk_vec3_dot(c, d[3]) / cc;
}

int main(void) {
  const fk_vec3 base[4] = {{0, 0, 0}, {1, 0.3, 0.2}, {0.1, 1, 0.4}, {0.2, -0.5, 1}};
  fk_rng_seed(20261217);
  for (int trial = 0; trial < 2000; trial++) { /* 2000: the bar without one term fails a few of them */
    fk_vec3 d[4];
    d[0] = base[0];
    for (int m = 1; m <= 3; m++) /* a random jet near the base one */
      d[m] = fk_vec3_add(base[m], fk_vec3_scale(fk_rng_unit_vec(), 0.5));
    double k0, t0;
    closed(d, &k0, &t0);
    for (int which = 1; which <= 3; which++) {
      fk_jet jet = {.h = 1};
      for (int m = 0; m <= 3; m++) jet.d[m] = d[m];
      const double e = 1e-7 * fk_vec3_norm(d[which]);
      jet.err[which] = (fk_vec3){e, e, e};
      fk_frenet fr;
      if (fk_frenet_from_jet(&jet, &fr) != 0) continue;
      double dk = 0, dt = 0;
      for (int corner = 0; corner < 8; corner++) {
        fk_vec3 p[4] = {d[0], d[1], d[2], d[3]};
        p[which] = fk_vec3_add(p[which], (fk_vec3){corner & 1 ? e : -e, corner & 2 ? e : -e,
                                                  corner & 4 ? e : -e});
        double k, t;
        closed(p, &k, &t);
        dk = fmax(dk, fabs(k - k0));
        dt = fmax(dt, fabs(t - t0));
      }
      if (!(dk <= fr.curvature_error * (1 + 1e-5)))
        printf("trial %d, error in derivative %d: curvature moves %.3g, bar %.3g\n", trial,
               which, dk, fr.curvature_error);
      if (!(dt <= fr.torsion_error * (1 + 1e-5)))
        printf("trial %d, error in derivative %d: torsion moves %.3g, bar %.3g\n", trial, which,
               dt, fr.torsion_error);
      CHECK(dk <= fr.curvature_error * (1 + 1e-5));
      CHECK(dt <= fr.torsion_error * (1 + 1e-5));
    }
  }
  return fk_check_failures();
}
