/* attitude_arrays.h -- heading, pitch and roll (attitude.h: the Euler angles
 * psi, theta, phi of (23.40), in degrees) of the body frame along a curve,
 * relative to the local east-north-up frame at each sample. */
#ifndef CLI_ATTITUDE_ARRAYS_H
#define CLI_ATTITUDE_ARRAYS_H

#include "analysis.h"
#include "frenetkit/types.h"

/* The local east, north, up unit vectors at a point (the columns of axes),
 * in the curve's coordinates. Returns 0, or -1. */
typedef int (*fk_local_axes_fn)(fk_vec3 point, fk_mat3 *axes, const void *ctx);

/* fk_local_axes_fn for points in the east-north-up coordinates of an
 * origin: ctx is a const fk_geo_enu * (geo.h). */
int attitude_axes_enu(fk_vec3 point, fk_mat3 *axes, const void *enu);

/* Add heading, pitch, roll (Float64, degrees) to a->poly. The body frame
 * is [T, left, up]: the rider's (rider_arrays.h) when up and left are
 * given, else wings level (up = the local vertical made perpendicular to
 * T, so roll = 0). At gimbal lock (a vertical T) the angles are euler.h's
 * canonical ones, and without a rider frame there is no wings-level frame
 * at all: those samples get 0, 0, 0 (attitude.h). Returns 0, or -1 after a
 * message. */
int add_attitude_arrays(analysis *a, const fk_vec3 *up, const fk_vec3 *left,
                           fk_local_axes_fn axes, const void *ctx);

#endif
