/* frenetkit/attitude.h -- heading, pitch and roll of a body frame (an
 * aircraft, a coaster car) relative to the local east-north-up frame, as
 * the Euler angles of the chapter's aircraft (23.40).
 *
 * Index
 *   typedef struct fk_attitude fk_attitude;
 *   int fk_attitude_from_frame(fk_vec3 nose, fk_vec3 left, fk_vec3 up,
 *                              fk_attitude *out);
 *   fk_status fk_attitude_along(const fk_vec3 *nose, const fk_vec3 *left,
 *                               const fk_vec3 *up, size_t n, double *psi,
 *                               double *theta, double *phi,
 *                               unsigned char *lock);
 *   double fk_attitude_compass_deg(double psi);
 *   int fk_attitude_wings_level(fk_vec3 nose, fk_vec3 *left, fk_vec3 *up);
 *
 * ======================================================================
 *  CONVENTION (section 23.6). The reference frame F0 is x east, y north,
 *  z up (zenith); the body frame F3 has x along the nose, y along the
 *  left (port) wing, z up out of the cockpit. F3 = R_z(psi) R_y(theta)
 *  R_x(phi), rotations about MOVING axes (euler.h, sequence "zyx",
 *  FK_EULER_MOVING): first the heading psi about z, then theta about the
 *  new y (the left wing), then phi about the nose. Hence
 *    nose = (cos psi cos theta, sin psi cos theta, -sin theta),
 *  and, as in the chapter: on runway 27L (heading 270, due west) psi = 180
 *  deg; climbing at 20 degrees is theta = -20 deg (a positive rotation
 *  about the left wing puts the nose DOWN); banking left (left wing down)
 *  is phi = -30 deg.
 *  Aviation's own angles (north-east-down reference, x nose, y right wing,
 *  z down) are the same rotation: compass heading = 90 deg - psi (clockwise
 *  from north, fk_attitude_compass_deg), pitch = -theta (nose up
 *  positive), roll = phi (left wing down negative).
 *  Ranges (euler.h): psi, phi in (-pi, pi], theta in [-pi/2, pi/2].
 * ======================================================================
 *
 * Gimbal lock: nose vertical (cos theta <= FK_EULER_LOCK_TOL), where only
 * psi - phi (nose up) or psi + phi (nose down) is determined: reported as
 * euler.h does (flag 1), with its canonical solution phi = 0 and the whole
 * rotation about z in psi. Near lock psi and phi are ill-conditioned
 * (error ~ eps / cos theta) while the frame they rebuild is not.
 *
 * Accuracy: the angles are those of fk_euler_from_mat3 of the matrix with
 * columns [nose, left, up], accurate to ~4 eps where well-conditioned, plus
 * the input's own error: a frame that is off by delta radians gives angles
 * off by ~delta / cos(theta) (psi, phi) and ~delta (theta).
 */
#ifndef FRENETKIT_ATTITUDE_H
#define FRENETKIT_ATTITUDE_H

#include <stddef.h>

#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A frame [nose, left, up] is accepted as a rotation when
 * fk_so3_residual of its matrix (max |F^T F - I| and |det F - 1|) is at
 * most this: 1e-9. Why: frames computed from numerical derivatives
 * (frames.h, rider.h) are orthonormalised to ~1e-15, so anything near
 * 1e-9 is a mistake (a non-unit or non-perpendicular input), while the
 * angles of a frame off by delta are off by ~delta, which at 1e-9 rad is
 * far below any instrument. */
#define FK_ATTITUDE_ORTH_TOL 1e-9

typedef struct fk_attitude {
  double psi, theta, phi; /* rad, (23.40), ranges above */
  int gimbal_lock;        /* 1 at lock (canonical phi = 0), else 0 */
} fk_attitude;

/* The attitude of the body frame whose nose, left wing and up vectors are
 * given in east-north-up coordinates (unit, mutually perpendicular,
 * right-handed: nose x left = up, within FK_ATTITUDE_ORTH_TOL). Returns 0,
 * or 1 at gimbal lock (out filled in either case), or -1 (out all NaN,
 * gimbal_lock 0) if a component is not finite or the frame is not a
 * rotation within the tolerance (e.g. left-handed, or a zero vector). */
int fk_attitude_from_frame(fk_vec3 nose, fk_vec3 left, fk_vec3 up,
                           fk_attitude *out);

/* The same for n frames (e.g. T, left, up of rider.h, or the Frenet T, N,
 * B of a flight path), writing psi[i], theta[i], phi[i] (rad) and lock[i]
 * (1 at gimbal lock, else 0); any output may be NULL. A frame that is not
 * a rotation within FK_ATTITUDE_ORTH_TOL, or has a non-finite component,
 * gets angles 0 flagged by lock[i] = 2 (never NaN),
 * and the other samples are still filled in. Returns FK_OK, FK_EINVAL
 * (n = 0 or an input NULL; nothing written), or FK_EDEGENERATE (at least
 * one frame was bad; lock names them). */
fk_status fk_attitude_along(const fk_vec3 *nose, const fk_vec3 *left,
                            const fk_vec3 *up, size_t n, double *psi,
                            double *theta, double *phi, unsigned char *lock);

/* The compass heading of psi, in degrees clockwise from north, in
 * [0, 360): 90 - psi (deg), reduced. psi = pi gives 270 (runway 27L).
 * NaN for non-finite psi. */
double fk_attitude_compass_deg(double psi);

/* The wings-level body frame of a nose direction (unit, east-north-up):
 * up = the vertical (0, 0, 1) without its nose part, normalised, and
 * left = up x nose, so the roll is 0 (section 23.6's frame of a path
 * flown without bank). Returns 0, or -1 where the nose is vertical (no
 * wings-level frame: *up and *left are 0, and fk_attitude_along flags
 * such a frame). */
int fk_attitude_wings_level(fk_vec3 nose, fk_vec3 *left, fk_vec3 *up);

#ifdef __cplusplus
}
#endif
#endif
