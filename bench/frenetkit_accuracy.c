/* make bench (accuracy part): for each difference order, the worst error of
 * curvature and torsion over the chapter's three curves against their closed
 * forms, and how far the error bars are above the true errors. The closed
 * forms are those of tests/core/test_frames.c (derivatives by hand). */
#include <math.h>
#include <stdio.h>

#include "frenetkit/curve.h"
#include "frenetkit/frames.h"

typedef void (*derivs_fn)(double t, double d[3][3]);

static void helix(double t, double d[3][3]) {
  double v[3][3] = {{-sin(t), cos(t), 0.5}, {-cos(t), -sin(t), 0}, {sin(t), -cos(t), 0}};
  for (int i = 0; i < 9; i++) d[i / 3][i % 3] = v[i / 3][i % 3];
}
static void cubic(double t, double d[3][3]) {
  double v[3][3] = {{1, 2 * t, 3 * t * t}, {0, 2, 6 * t}, {0, 0, 6}};
  for (int i = 0; i < 9; i++) d[i / 3][i % 3] = v[i / 3][i % 3];
}
static void viviani(double t, double d[3][3]) {
  double v[3][3] = {{-sin(t), cos(t), cos(t / 2)},
                    {-cos(t), -sin(t), -sin(t / 2) / 2},
                    {sin(t), -cos(t), -cos(t / 2) / 4}};
  for (int i = 0; i < 9; i++) d[i / 3][i % 3] = v[i / 3][i % 3];
}

static void exact(derivs_fn f, double t, double *k, double *tau) {
  double d[3][3];
  f(t, d);
  double c[3] = {d[0][1] * d[1][2] - d[0][2] * d[1][1], d[0][2] * d[1][0] - d[0][0] * d[1][2],
                 d[0][0] * d[1][1] - d[0][1] * d[1][0]};
  double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  double v = sqrt(d[0][0] * d[0][0] + d[0][1] * d[0][1] + d[0][2] * d[0][2]);
  *k = sqrt(cc) / (v * v * v);
  *tau = (c[0] * d[2][0] + c[1] * d[2][1] + c[2] * d[2][2]) / cc;
}

int main(void) {
  const struct { const char *name; double t0, t1; derivs_fn f; } cases[] = {
      {"helix", 0, 2 * FK_PI, helix},
      {"twisted_cubic", -3, 3, cubic},
      {"viviani", 0, 4 * FK_PI, viviani}};
  printf("accuracy, 1000 samples, relative to max |kappa|, max |tau| of each curve\n");
  printf("order  curve          step     curvature  (bar/true)  torsion    (bar/true)\n");
  for (int order = 2; order <= 8; order += 2)
    for (int c = 0; c < 3; c++) {
      const fk_curve *cv = fk_catalog_find(cases[c].name);
      double p[FK_CURVE_MAX_PARAMS];
      fk_curve_default_params(cv, p);
      fk_frames f;
      if (fk_frames_compute(cv->alpha, p, cases[c].t0, cases[c].t1, 1000, order, &f, NULL))
        return 1;
      double ek = 0, et = 0, bk = 0, bt = 0, mk = 0, mt = 0;
      for (size_t i = 0; i < f.n; i++) {
        double k, tau;
        exact(cases[c].f, f.t[i], &k, &tau);
        mk = fmax(mk, k);
        mt = fmax(mt, fabs(tau));
        ek = fmax(ek, fabs(f.curvature[i] - k));
        et = fmax(et, fabs(f.torsion[i] - tau));
        bk = fmax(bk, f.curvature_error[i]);
        bt = fmax(bt, f.torsion_error[i]);
      }
      printf("%5d  %-13s %7.4f   %9.1e  (%6.1f)     %9.1e  (%6.1f)\n", order, cases[c].name,
             f.step, ek / mk, bk / ek, et / mt, bt / et);
      fk_frames_free(&f);
    }
  return 0;
}
