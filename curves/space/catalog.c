/* The catalog: one entry per file in this folder. */
#include <stddef.h>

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
  return fk_curve_find(catalog, fk_catalog_count(), name);
}
