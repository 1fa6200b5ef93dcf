#include "rmf_arrays.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "frenetkit/checks.h"
#include "frenetkit/vec3.h"

/* The tangent has come back (a closed curve) when it is within this of the
 * start: the frames' accuracy (1e-12) times a wide margin, as for
 * FK_CLOSED_FRAME_GAP. */
#define TANGENT_CLOSED 1e-7

int add_rmf_arrays(fk_vtk_poly *poly, const fk_frames *f, rmf_summary *out,
                      const fk_vec3 **normal, const fk_vec3 **binormal) {
  const size_t n = f->n;
  double *r = fk_vtk_poly_array_f64(poly, "rmf_normal", 3);
  double *s = r ? fk_vtk_poly_array_f64(poly, "rmf_binormal", 3) : NULL;
  double *tw = s ? fk_vtk_poly_array_f64(poly, "twist", 1) : NULL;
  unsigned char *infl = tw ? fk_vtk_poly_array_u8(poly, "inflection", 1) : NULL;
  if (!infl) {
    message_error("cannot allocate the RMF arrays: %s", fk_vtk_poly_error(poly));
    return -1;
  }
  size_t first = 0;
  while (first < n && f->degenerate[first]) first++;
  /* r0: the first regular Frenet normal; without one (a track), the
   * vertical, unless the first tangent is nearly vertical itself */
  size_t tan0 = 0;
  while (tan0 + 1 < n && fk_vec3_norm(f->T[tan0]) == 0) tan0++;
  const fk_vec3 up = {0, 0, 1}, east = {1, 0, 0};
  fk_vec3 r0 = first < n ? f->N[first] : fabs(f->T[tan0].z) < 0.9 ? up : east;
  fk_vec3 *R = (fk_vec3 *)r, *S = (fk_vec3 *)s;
  if (fk_rmf_compute(f->point, f->T, n, r0, R, S) != FK_OK) {
    message_error("the rotation-minimising frame cannot be computed");
    return -1;
  }
  fk_rmf_twist(f->T, f->N, R, f->degenerate, n, tw);
  memset(infl, 0, n);
  /* count, then fetch all to mark them; the report keeps the first ones */
  out->ninflections = fk_find_inflections(f->t, f->curvature, f->curvature_error, f->N,
                                          f->degenerate, n, NULL, 0);
  fk_inflection *all = malloc((out->ninflections + 1) * sizeof *all);
  if (!all) {
    message_error("out of memory");
    return -1;
  }
  fk_find_inflections(f->t, f->curvature, f->curvature_error, f->N, f->degenerate, n, all,
                      out->ninflections);
  for (size_t k = 0; k < out->ninflections; k++) {
    for (size_t i = all[k].first; i <= all[k].last && i < n; i++) infl[i] = 1;
    if (k < REPORT_INFLECTIONS) out->inflections[k] = all[k];
  }
  free(all);
  /* an end without a tangent (speed zero within its bar: T = 0) cannot
   * tell whether the tangent comes back; two of them are not "closed" */
  out->closed = fk_vec3_norm(f->T[0]) > 0.5 && fk_vec3_norm(f->T[n - 1]) > 0.5 &&
                fk_vec3_dist(f->T[0], f->T[n - 1]) <= TANGENT_CLOSED;
  if (normal) *normal = R;
  if (binormal) *binormal = S;
  out->holonomy = out->closed ? fk_rmf_holonomy(f->T[0], R[0], f->T[n - 1], R[n - 1]) : NAN;
  return 0;
}
