/* frenetkit/vec3.h -- vectors of R^3.
 *
 * Index
 *   fk_vec3 fk_vec3_make(double x, double y, double z);
 *   fk_vec3 fk_vec3_add(fk_vec3 a, fk_vec3 b);
 *   fk_vec3 fk_vec3_sub(fk_vec3 a, fk_vec3 b);
 *   fk_vec3 fk_vec3_scale(fk_vec3 v, double s);
 *   fk_vec3 fk_vec3_neg(fk_vec3 v);
 *   double  fk_vec3_dot(fk_vec3 a, fk_vec3 b);
 *   fk_vec3 fk_vec3_cross(fk_vec3 a, fk_vec3 b);
 *   double  fk_vec3_norm(fk_vec3 v);
 *   double  fk_vec3_dist(fk_vec3 a, fk_vec3 b);
 *   int     fk_vec3_unit(fk_vec3 v, fk_vec3 *out);
 *   double  fk_vec3_max_abs(fk_vec3 v);                       (addition)
 *   int     fk_vec3_isfinite(fk_vec3 v);                      (addition)
 *
 * Accuracy: eps below is DBL_EPSILON = 2^-52 (twice the unit roundoff).
 * add, sub, neg, scale are correctly rounded per component. dot and cross
 * are the textbook sums, with absolute error <= 2 eps |a||b| (dot) and
 * <= eps |a||b| per component (cross); there is no compensated summation,
 * so a nearly orthogonal dot product, or a cross product of nearly parallel
 * vectors, has only that absolute accuracy.
 * NaN and infinities propagate in the IEEE way unless stated otherwise.
 */
#ifndef FRENETKIT_VEC3_H
#define FRENETKIT_VEC3_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The vector (x, y, z). */
fk_vec3 fk_vec3_make(double x, double y, double z);

/* a + b, a - b, s v, -v, component by component (exact up to one rounding). */
fk_vec3 fk_vec3_add(fk_vec3 a, fk_vec3 b);
fk_vec3 fk_vec3_sub(fk_vec3 a, fk_vec3 b);
fk_vec3 fk_vec3_scale(fk_vec3 v, double s);
fk_vec3 fk_vec3_neg(fk_vec3 v);

/* The Euclidean inner product a . b. */
double fk_vec3_dot(fk_vec3 a, fk_vec3 b);

/* The cross product a x b: (a_y b_z - a_z b_y, a_z b_x - a_x b_z,
 * a_x b_y - a_y b_x), so that e1 x e2 = e3 and A[a] b = a x b (23.11). */
fk_vec3 fk_vec3_cross(fk_vec3 a, fk_vec3 b);

/* The Euclidean norm |v| (written |v| in the chapter, Definition 23.7).
 * Relative error <= 2 eps for every finite v: the sum of squares is scaled
 * by a power of two when it would overflow or underflow, so |(1e200,0,0)| =
 * 1e200 and |(1e-310,0,0)| = 1e-310. Returns +inf if a component is
 * infinite and none is NaN, and NaN if a component is NaN. */
double fk_vec3_norm(fk_vec3 v);

/* |a - b|, the distance between two points (fk_vec3_norm of the computed
 * difference; the difference itself is rounded once per component). */
double fk_vec3_dist(fk_vec3 a, fk_vec3 b);

/* The unit vector v / |v|. If |v| is nonzero and finite, writes it to *out
 * and returns 1; the result has |out| = 1 to within 2 eps and each component
 * has relative error <= 2 eps (v is first scaled by an exact power of two,
 * so subnormal and huge v are fine). If v = 0, or a component is infinite or
 * NaN, writes the zero vector and returns 0: a direction is never invented.
 * out may be NULL (then only the flag is returned). */
int fk_vec3_unit(fk_vec3 v, fk_vec3 *out);

/* max(|x|, |y|, |z|); NaN if any component is NaN. */
double fk_vec3_max_abs(fk_vec3 v);

/* 1 if every component is finite (neither infinite nor NaN), else 0. */
int fk_vec3_isfinite(fk_vec3 v);

#ifdef __cplusplus
}
#endif
#endif
