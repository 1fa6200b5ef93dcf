#include "frenetkit/vtk/frames_vtp.h"

#include <float.h>
#include <stddef.h>
#include <string.h>

#include "frenetkit/tube.h"
#include "frenetkit/vec3.h"
#include "vtp_util.h"

/* The curve file's point arrays: name, components, and where fk_frames
 * keeps them. */
typedef struct array_slot { const char *name; int ncomp; size_t offset; } array_slot;
#define SLOT(name, ncomp, field) {name, ncomp, offsetof(fk_frames, field)}
static const array_slot curve_arrays[] = {
    SLOT("t", 1, t), SLOT("T", 3, T), SLOT("N", 3, N), SLOT("B", 3, B),
    SLOT("curvature", 1, curvature), SLOT("torsion", 1, torsion),
    SLOT("curvature_error", 1, curvature_error),
    SLOT("torsion_error", 1, torsion_error), SLOT("speed", 1, speed),
    SLOT("arclength", 1, arclength), SLOT("speed_rate", 1, speed_rate),
    SLOT("tangent_error", 1, tangent_error), SLOT("frame_error", 1, frame_error),
    SLOT("quaternion", 4, quaternion),
    SLOT("rotation_vector", 3, rotation_vector), SLOT("darboux", 3, darboux),
    SLOT("half_span", 1, half_span), SLOT("curvature_vector", 3, curvature_vector)};
#define NSLOTS (sizeof curve_arrays / sizeof curve_arrays[0])

static void **slot_of(fk_frames *f, const array_slot *s) {
  return (void **)((char *)f + s->offset);
}

fk_vtk_status fk_frames_curve_poly(size_t n, fk_vtk_poly **poly, fk_frames *view,
                                   char *err, size_t errlen) {
  const char *where = "the curve's polydata";
  fk_vtk_poly *p = fk_vtk_poly_create();
  *poly = NULL;
  memset(view, 0, sizeof *view);
  view->n = n;
  double *xyz = p ? fk_vtk_poly_points(p, n) : NULL;
  if (!xyz) return fk_vtp_fail(p, err, errlen, where, "cannot allocate the points");
  view->point = (fk_vec3 *)xyz;
  int64_t *off, *conn;
  if (fk_vtk_poly_cells(p, FK_VTK_LINES, 1, n, &off, &conn) != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, where, "cannot allocate the polyline");
  off[0] = 0;
  off[1] = (int64_t)n;
  for (size_t i = 0; i < n; i++) conn[i] = (int64_t)i;
  for (size_t k = 0; k < NSLOTS; k++) {
    double *a = fk_vtk_poly_array_f64(p, curve_arrays[k].name, curve_arrays[k].ncomp);
    if (!a) return fk_vtp_fail(p, err, errlen, where, "cannot allocate a point array");
    *slot_of(view, &curve_arrays[k]) = a;
  }
  view->degenerate = fk_vtk_poly_array_u8(p, "degenerate", 1);
  view->unverified = fk_vtk_poly_array_u8(p, "unverified", 1);
  if (!view->degenerate || !view->unverified)
    return fk_vtp_fail(p, err, errlen, where, "cannot allocate a point array");
  if (fk_vtk_poly_set_normals(p, "N") != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, where, "cannot set the normals");
  *poly = p;
  return FK_VTK_OK;
}

fk_vtk_status fk_frames_write_tube(const fk_frames *f, double radius,
                                   int sides, const char *path,
                                   fk_vtk_compression c, char *err,
                                   size_t errlen) {
  const size_t n = f->n, S = (size_t)sides;
  /* The tube is single precision (tube.h): refuse, rather than write
   * infinities, a curve whose coordinates a float cannot hold. */
  for (size_t i = 0; i < n; i++)
    if (fk_vec3_max_abs(f->point[i]) + radius > FLT_MAX)
      return fk_vtp_fail(NULL, err, errlen, path,
                         "the curve's coordinates exceed single precision (3.4e38), "
                         "which the tube uses");
  fk_vtk_poly *p = fk_vtk_poly_create();
  float *xyz = p ? fk_vtk_poly_points_f32(p, n * S) : NULL;
  float *nrm = xyz ? fk_vtk_poly_array_f32(p, "Normals", 3) : NULL;
  if (!nrm) return fk_vtp_fail(p, err, errlen, path, "cannot allocate the tube");
  if (fk_tube_fill(f->point, f->N, f->B, f->degenerate, n, radius, sides, xyz,
                   nrm) != 0)
    return fk_vtp_fail(p, err, errlen, path, "no frame to sweep the tube with");
  int64_t *off, *conn;
  if (fk_vtk_poly_cells(p, FK_VTK_STRIPS, S, 2 * n * S, &off, &conn) !=
      FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot allocate the strips");
  fk_tube_strips(n, sides, off, conn);

  const struct { const char *name; const double *data; } scalars[] = {
      {"t", f->t}, {"curvature", f->curvature}, {"torsion", f->torsion},
      {"curvature_error", f->curvature_error},
      {"torsion_error", f->torsion_error}, {"speed", f->speed},
      {"arclength", f->arclength}};
  for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; k++) {
    float *dst = fk_vtk_poly_array_f32(p, scalars[k].name, 1);
    if (!dst) return fk_vtp_fail(p, err, errlen, path, "cannot allocate a tube array");
    for (size_t i = 0; i < n; i++)
      for (size_t s = 0; s < S; s++) dst[i * S + s] = (float)scalars[k].data[i];
  }
  if (fk_vtk_poly_set_normals(p, "Normals") != FK_VTK_OK ||
      fk_vtk_poly_set_scalars(p, "curvature") != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot set the active arrays");
  return fk_vtp_write(p, path, c, err, errlen);
}
