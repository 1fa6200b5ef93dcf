/* The rotation catalog (rotation_curve.h): one entry per curves/rot_*.c. */
#include <string.h>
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
  if (name == NULL) return NULL;
  for (int i = 0; i < fk_rotation_catalog_count(); i++)
    if (strcmp(rotation_catalog[i]->name, name) == 0) return rotation_catalog[i];
  return NULL;
}
