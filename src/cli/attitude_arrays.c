#include "attitude_arrays.h"

#include <stdlib.h>

#include "args.h"
#include "frenetkit/attitude.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

int attitude_axes_enu(fk_vec3 point, fk_mat3 *axes, const void *enu) {
  return fk_geo_enu_reverse(enu, point, NULL, NULL, NULL, axes) == FK_OK ? 0 : -1;
}

/* v in the local frame whose axes are the columns of A: A^T v. */
static fk_vec3 to_local(const fk_mat3 *A, fk_vec3 v) {
  return fk_mat3_mulv(fk_mat3_transpose(*A), v);
}

int add_attitude_arrays(analysis *a, const fk_vec3 *up, const fk_vec3 *left,
                           fk_local_axes_fn axes, const void *ctx) {
  const fk_frames *f = &a->frames;
  const size_t n = f->n;
  double *psi = fk_vtk_poly_array_f64(a->poly, "heading", 1);
  double *theta = psi ? fk_vtk_poly_array_f64(a->poly, "pitch", 1) : NULL;
  double *phi = theta ? fk_vtk_poly_array_f64(a->poly, "roll", 1) : NULL;
  fk_vec3 *body = phi ? malloc(3 * n * sizeof *body) : NULL;
  unsigned char *lock = body ? malloc(n) : NULL;
  if (!lock) {
    message_error("cannot allocate the attitude arrays");
    free(body);
    return -1;
  }
  fk_vec3 *nose = body, *lw = body + n, *uw = body + 2 * n;
  for (size_t i = 0; i < n; i++) {
    fk_mat3 A;
    if (axes(f->point[i], &A, ctx)) {
      message_error("no local vertical at sample %zu", i);
      free(body);
      free(lock);
      return -1;
    }
    nose[i] = to_local(&A, f->T[i]);
    if (up && left) {
      uw[i] = to_local(&A, up[i]);
      lw[i] = to_local(&A, left[i]);
    } else { /* a vertical nose has no wings-level frame: 0, flagged below */
      fk_attitude_wings_level(nose[i], &lw[i], &uw[i]);
    }
  }
  /* FK_EDEGENERATE: some frames are not rotations (a vertical T without a
   * rider frame); they are flagged in lock and get angles 0. */
  fk_status st = fk_attitude_along(nose, lw, uw, n, psi, theta, phi, lock);
  free(body);
  free(lock);
  if (st != FK_OK && st != FK_EDEGENERATE) {
    message_error("attitude: %s", fk_status_str(st));
    return -1;
  }
  const double deg = 180.0 / FK_PI;
  for (size_t i = 0; i < n; i++) {
    psi[i] *= deg;
    theta[i] *= deg;
    phi[i] *= deg;
  }
  return 0;
}
