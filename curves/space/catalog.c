/* The catalog: one entry per file in this folder. */
#include <string.h>
#include "frenetkit/curve.h"

extern const fk_curve fk_curve_helix, fk_curve_twisted_cubic, fk_curve_viviani,
    fk_curve_line, fk_curve_coaster;

static const fk_curve *const catalog[] = {
    &fk_curve_helix, &fk_curve_twisted_cubic, &fk_curve_viviani, &fk_curve_line,
    &fk_curve_coaster};

int fk_catalog_count(void) { return (int)(sizeof catalog / sizeof catalog[0]); }

const fk_curve *fk_catalog_at(int i) {
  return (i >= 0 && i < fk_catalog_count()) ? catalog[i] : NULL;
}

const fk_curve *fk_catalog_find(const char *name) {
  for (int i = 0; i < fk_catalog_count(); i++)
    if (strcmp(catalog[i]->name, name) == 0) return catalog[i];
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
