/* frenetkit/tube.h -- a tube swept along a curve by its frame.
 *
 *   int  fk_tube_fill(const fk_vec3 *point, const fk_vec3 *N, const fk_vec3 *B,
 *                     const unsigned char *degenerate, size_t n, double radius,
 *                     int sides, float *xyz, float *normals);
 *   void fk_tube_strips(size_t n, int sides, int64_t *offsets, int64_t *conn);
 *
 * Ring i, side k is point_i + radius (cos th_k N_i + sin th_k B_i), with
 * th_k = 2 pi k / sides: the cross-section turns with (N, B), so the frame's
 * twist is visible on the surface. Its outward normal is the unit radial
 * direction cos th_k N_i + sin th_k B_i, exact for a tube of small radius.
 * Single precision: the tube is for the eye (a float's 6e-8 relative
 * rounding is far below a pixel), and it halves the largest output.
 */
#ifndef FRENETKIT_TUBE_H
#define FRENETKIT_TUBE_H

#include <stddef.h>
#include <stdint.h>

#include "frenetkit/types.h"

#define FK_TUBE_MIN_SIDES 3
#define FK_TUBE_MAX_SIDES 256

/* Fill xyz and normals (3 n sides floats each). Where degenerate[i] is set
 * (no frame) the nearest earlier regular frame is used, or the first
 * regular one for a leading run, so the tube stays closed; degenerate may be
 * NULL. Returns 0, or -1 if sides is outside [FK_TUBE_MIN_SIDES,
 * FK_TUBE_MAX_SIDES], radius is not positive and finite, or no sample has a
 * frame. */
int fk_tube_fill(const fk_vec3 *point, const fk_vec3 *N, const fk_vec3 *B,
                 const unsigned char *degenerate, size_t n, double radius,
                 int sides, float *xyz, float *normals);

/* The tube as `sides` triangle strips along the curve, strip k joining
 * sides k and k+1 (mod sides): offsets has sides + 1 entries, conn
 * 2 n sides. */
void fk_tube_strips(size_t n, int sides, int64_t *offsets, int64_t *conn);

#endif
