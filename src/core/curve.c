/* curve.c -- what every curve of a catalog shares (curve.h): lookup by
 * name, its parameters, the sample grid. */
#include "frenetkit/curve.h"

#include <string.h>

const fk_curve *fk_curve_find(const fk_curve *const *list, int n, const char *name) {
  if (!list || !name) return NULL;
  for (int i = 0; i < n; i++)
    if (strcmp(list[i]->name, name) == 0) return list[i];
  return NULL;
}

int fk_curve_param_index(const fk_curve *c, const char *name) {
  for (int i = 0; i < c->nparams; i++)
    if (strcmp(c->params[i].name, name) == 0) return i;
  return -1;
}

void fk_curve_default_params(const fk_curve *c, double *p) {
  for (int i = 0; i < c->nparams; i++) p[i] = c->params[i].value;
}

double fk_curve_sample_t(double t0, double t1, long n, long i) {
  double dt = (t1 - t0) / (double)(n - 1);
  return 2 * i <= n - 1 ? t0 + (double)i * dt : t1 - (double)(n - 1 - i) * dt;
}
