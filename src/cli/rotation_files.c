#include "rotation_files.h"

#include <stdio.h>
#include <stdlib.h>

#include "message.h"
#include "frenetkit/quat.h"
#include "frenetkit/vtk/rotation_vtp.h"
#include "frenetkit/so3.h"

/* An empty polydata (no points, no cells) at path. */
static int write_empty(const char *path, fk_vtk_compression c, char *err, size_t errlen) {
  fk_vtk_poly *p = fk_vtk_poly_create();
  if (!p || fk_vtk_poly_write(p, path, c, 0) != FK_VTK_OK) {
    snprintf(err, errlen, "%s: %s", path, p ? fk_vtk_poly_error(p) : "out of memory");
    fk_vtk_poly_free(p);
    return -1;
  }
  fk_vtk_poly_free(p);
  return 0;
}

int write_rotation_files(output_set *o, const char *dir, const char *base,
                            const fk_quat *q, const double *t, size_t n,
                            fk_vtk_compression c) {
  static const char *const suffix[] = {"columns", "ball", "sphere", "lift", "frame"};
  const char *tmp[5];
  char name[OUT_PATH_MAX], err[OUT_PATH_MAX + 256];
  for (int k = 0; k < 5; k++) {
    snprintf(name, sizeof name, "%s_%s.vtp", base, suffix[k]);
    if (!(tmp[k] = output_set_add(o, dir, name))) return -1;
  }
  /* The ball takes the rotation vectors of the samples that have one. */
  fk_vec3 *x = malloc((n ? n : 1) * sizeof *x);
  double *tx = malloc((n ? n : 1) * sizeof *tx);
  size_t m = 0;
  for (size_t i = 0; x && tx && i < n; i++)
    if (fk_quat_norm2(q[i]) > 0) {
      x[m] = fk_quat_to_rotvec(q[i]);
      tx[m++] = t[i];
    }
  int bad = !x || !tx;
  if (bad) snprintf(err, sizeof err, "out of memory");
  if (!bad && m == 0) { /* no rotation anywhere: empty files, the sphere as always */
    free(x);
    free(tx);
    for (int k = 0; k < 5; k++)
      if (k == 2 ? fk_rotation_write_sphere(FK_PI, tmp[2], c, err, sizeof err) != FK_VTK_OK
                 : write_empty(tmp[k], c, err, sizeof err) != 0) {
        output_set_error(o, err);
        return -1;
      }
    return 0;
  }
  bad = bad || fk_rotation_write_columns(q, t, n, tmp[0], c, err, sizeof err) ||
        fk_rotation_write_ball(x, tx, m, tmp[1], c, err, sizeof err) ||
        fk_rotation_write_sphere(FK_PI, tmp[2], c, err, sizeof err) ||
        fk_rotation_write_lift(q, t, n, tmp[3], c, err, sizeof err) ||
        fk_rotation_write_frame(q, t, n, tmp[4], c, err, sizeof err);
  free(x);
  free(tx);
  if (bad) output_set_error(o, err);
  return bad ? -1 : 0;
}
