/* The rotation catalog (rotation_curve.h): one entry per curves/rotation/rot_*.c. */
#include "frenetkit/rotation_curve.h"

static const fk_curve *const rotation_catalog[] = {
    &fk_rotcurve_axis, &fk_rotcurve_half_circle, &fk_rotcurve_ellipse, &fk_rotcurve_homotopy,
    &fk_rotcurve_figure_23_1};

int fk_rotcurve_catalog_count(void) {
  return (int)(sizeof rotation_catalog / sizeof rotation_catalog[0]);
}

const fk_curve *fk_rotcurve_catalog_at(int i) {
  return (i >= 0 && i < fk_rotcurve_catalog_count()) ? rotation_catalog[i] : NULL;
}

const fk_curve *fk_rotcurve_catalog_find(const char *name) {
  return fk_curve_find(rotation_catalog, fk_rotcurve_catalog_count(), name);
}
