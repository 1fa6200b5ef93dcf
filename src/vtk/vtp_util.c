/* vtp_util.c -- what the .vtp writers built on the adapter share
 * (vtp_util.h): frames_vtp.c and rotation_vtp.c both report their failures
 * and write their files through these, so that neither calls the other. */
#include "vtp_util.h"

#include <stdio.h>

fk_vtk_status fk_vtp_fail(fk_vtk_poly *p, char *err, size_t errlen, const char *where,
                          const char *what) {
  fk_vtk_status s = p ? fk_vtk_poly_status(p) : FK_VTK_ENOMEM;
  if (s == FK_VTK_OK) s = FK_VTK_EINVAL;
  snprintf(err, errlen, "%s: %s%s%s", where, what, p ? ": " : "",
           p ? fk_vtk_poly_error(p) : "");
  fk_vtk_poly_free(p);
  return s;
}

fk_vtk_status fk_vtp_write(fk_vtk_poly *p, const char *path, fk_vtk_compression c,
                           char *err, size_t errlen) {
  if (fk_vtk_poly_write(p, path, c, 0) != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot write");
  fk_vtk_poly_free(p);
  return FK_VTK_OK;
}
