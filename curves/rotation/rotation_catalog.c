/* The rotation catalog (rotation_curve.h): one entry per curves/rotation/rot_*.c. */
#include "frenetkit/rotation_curve.h"

static const fk_curve *const rotation_catalog[] = {
    &fk_rot_axis, &fk_rot_half_circle, &fk_rot_ellipse, &fk_rot_homotopy,
    &fk_rot_figure_23_1};

int fk_rotation_catalog_count(void) {
  return (int)(sizeof rotation_catalog / sizeof rotation_catalog[0]);
}

const fk_curve *fk_rotation_catalog_at(int i) {
  return (i >= 0 && i < fk_rotation_catalog_count()) ? rotation_catalog[i] : NULL;
}

const fk_curve *fk_rotation_catalog_find(const char *name) {
  return fk_curve_find(rotation_catalog, fk_rotation_catalog_count(), name);
}
