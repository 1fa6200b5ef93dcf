#include "frenetkit/frames_vtp.h"

#include <stdio.h>
#include <string.h>

#include "frenetkit/tube.h"

static fk_vtk_status fail(fk_vtk_poly *p, char *err, size_t errlen,
                          const char *path, const char *what) {
  fk_vtk_status s = p ? fk_vtk_poly_status(p) : FK_VTK_ENOMEM;
  if (s == FK_VTK_OK) s = FK_VTK_EINVAL;
  snprintf(err, errlen, "%s: %s%s%s", path, what, p ? ": " : "",
           p ? fk_vtk_poly_error(p) : "");
  fk_vtk_poly_free(p);
  return s;
}

static int copy_f64(fk_vtk_poly *p, const char *name, const void *src,
                    int ncomp, size_t n) {
  double *dst = fk_vtk_poly_array_f64(p, name, ncomp);
  if (!dst) return -1;
  memcpy(dst, src, (size_t)ncomp * n * sizeof *dst);
  return 0;
}

fk_vtk_status fk_frames_write_curve(const fk_frames *f, const char *path,
                                    fk_vtk_compression c, char *err,
                                    size_t errlen) {
  const size_t n = f->n;
  fk_vtk_poly *p = fk_vtk_poly_create();
  double *xyz = p ? fk_vtk_poly_points(p, n) : NULL;
  if (!xyz) return fail(p, err, errlen, path, "cannot allocate the points");
  memcpy(xyz, f->point, 3 * n * sizeof *xyz);
  int64_t *off, *conn;
  if (fk_vtk_poly_cells(p, FK_VTK_LINES, 1, n, &off, &conn) != FK_VTK_OK)
    return fail(p, err, errlen, path, "cannot allocate the polyline");
  off[0] = 0;
  off[1] = (int64_t)n;
  for (size_t i = 0; i < n; i++) conn[i] = (int64_t)i;

  const struct { const char *name; const void *data; int ncomp; } arrays[] = {
      {"t", f->t, 1}, {"T", f->T, 3}, {"N", f->N, 3}, {"B", f->B, 3},
      {"curvature", f->curvature, 1}, {"torsion", f->torsion, 1},
      {"curvature_error", f->curvature_error, 1},
      {"torsion_error", f->torsion_error, 1}, {"speed", f->speed, 1},
      {"arclength", f->arclength, 1}, {"quaternion", f->quaternion, 4},
      {"rotation_vector", f->rotation_vector, 3}};
  for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++)
    if (copy_f64(p, arrays[k].name, arrays[k].data, arrays[k].ncomp, n))
      return fail(p, err, errlen, path, "cannot allocate a point array");
  unsigned char *deg = fk_vtk_poly_array_u8(p, "degenerate", 1);
  if (!deg) return fail(p, err, errlen, path, "cannot allocate a point array");
  memcpy(deg, f->degenerate, n);
  if (fk_vtk_poly_set_normals(p, "N") != FK_VTK_OK ||
      fk_vtk_poly_write(p, path, c, 0) != FK_VTK_OK)
    return fail(p, err, errlen, path, "cannot write");
  fk_vtk_poly_free(p);
  return FK_VTK_OK;
}

fk_vtk_status fk_frames_write_tube(const fk_frames *f, double radius,
                                   int sides, const char *path,
                                   fk_vtk_compression c, char *err,
                                   size_t errlen) {
  const size_t n = f->n, S = (size_t)sides;
  fk_vtk_poly *p = fk_vtk_poly_create();
  float *xyz = p ? fk_vtk_poly_points_f32(p, n * S) : NULL;
  float *nrm = xyz ? fk_vtk_poly_array_f32(p, "Normals", 3) : NULL;
  if (!nrm) return fail(p, err, errlen, path, "cannot allocate the tube");
  if (fk_tube_fill(f->point, f->N, f->B, f->degenerate, n, radius, sides, xyz,
                   nrm) != 0)
    return fail(p, err, errlen, path, "no frame to sweep the tube with");
  int64_t *off, *conn;
  if (fk_vtk_poly_cells(p, FK_VTK_STRIPS, S, 2 * n * S, &off, &conn) !=
      FK_VTK_OK)
    return fail(p, err, errlen, path, "cannot allocate the strips");
  fk_tube_strips(n, sides, off, conn);

  const struct { const char *name; const double *data; } scalars[] = {
      {"t", f->t}, {"curvature", f->curvature}, {"torsion", f->torsion},
      {"curvature_error", f->curvature_error},
      {"torsion_error", f->torsion_error}, {"speed", f->speed},
      {"arclength", f->arclength}};
  for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; k++) {
    float *dst = fk_vtk_poly_array_f32(p, scalars[k].name, 1);
    if (!dst) return fail(p, err, errlen, path, "cannot allocate a tube array");
    for (size_t i = 0; i < n; i++)
      for (size_t s = 0; s < S; s++) dst[i * S + s] = (float)scalars[k].data[i];
  }
  if (fk_vtk_poly_set_normals(p, "Normals") != FK_VTK_OK ||
      fk_vtk_poly_set_scalars(p, "curvature") != FK_VTK_OK ||
      fk_vtk_poly_write(p, path, c, 0) != FK_VTK_OK)
    return fail(p, err, errlen, path, "cannot write");
  fk_vtk_poly_free(p);
  return FK_VTK_OK;
}
