/* Heading, pitch and roll of a body frame as the Euler angles of (23.40),
 * by euler.h's moving "zyx" decomposition. See attitude.h. */
#include "frenetkit/attitude.h"

#include <math.h>

#include "frenetkit/euler.h"
#include "frenetkit/mat3.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"

int fk_attitude_from_frame(fk_vec3 nose, fk_vec3 left, fk_vec3 up,
                           fk_attitude *out) {
  const fk_euler_seq zyx = {{2, 1, 0}};
  fk_attitude a = {NAN, NAN, NAN, 0};
  int rc = -1;
  if (fk_vec3_isfinite(nose) && fk_vec3_isfinite(left) && fk_vec3_isfinite(up)) {
    /* columns = the body axes in F0: the matrix of F3 (euler.h) */
    fk_mat3 R = fk_mat3_from_cols(nose, left, up);
    if (fk_so3_residual(R) <= FK_ATTITUDE_ORTH_TOL) {
      double ang[3];
      rc = fk_euler_from_mat3(zyx, FK_EULER_MOVING, R, ang);
      if (rc >= 0) {
        a.psi = ang[0];
        a.theta = ang[1];
        a.phi = ang[2];
        a.gimbal_lock = rc;
      }
    }
  }
  if (out) *out = a;
  return rc;
}

fk_status fk_attitude_along(const fk_vec3 *nose, const fk_vec3 *left,
                            const fk_vec3 *up, size_t n, double *psi,
                            double *theta, double *phi, unsigned char *lock) {
  if (n == 0 || !nose || !left || !up) return FK_EINVAL;
  fk_status st = FK_OK;
  for (size_t i = 0; i < n; i++) {
    fk_attitude a;
    int rc = fk_attitude_from_frame(nose[i], left[i], up[i], &a);
    if (rc < 0) {
      a.psi = a.theta = a.phi = 0.0;
      st = FK_EDEGENERATE;
    }
    if (psi) psi[i] = a.psi;
    if (theta) theta[i] = a.theta;
    if (phi) phi[i] = a.phi;
    if (lock) lock[i] = (unsigned char)(rc < 0 ? 2 : rc);
  }
  return st;
}

double fk_attitude_compass_deg(double psi) {
  if (!isfinite(psi)) return NAN;
  /* 90 - psi in degrees, reduced to [0, 360); fmod keeps it exact for the
   * multiples of 90 that psi = k pi / 2 round to. */
  double h = fmod(90.0 - psi * (180.0 / FK_PI), 360.0);
  if (h < 0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return h;
}

int fk_attitude_wings_level(fk_vec3 nose, fk_vec3 *left, fk_vec3 *up) {
  const fk_vec3 z = {0, 0, 1};
  if (!fk_vec3_unit(fk_vec3_sub(z, fk_vec3_scale(nose, nose.z)), up)) {
    *up = *left = (fk_vec3){0, 0, 0};
    return -1;
  }
  *left = fk_vec3_cross(*up, nose);
  return 0;
}
