/* frenetkit/quat.h -- quaternions and the rotations they represent.
 *
 * ======================================================================
 *  STORAGE: fk_quat {a, b, c, d} is q = a + b i + c j + d k (23.15),
 *  SCALAR FIRST. Re q = a, Im q = (b, c, d) as a vector of R^3 (23.16).
 * ======================================================================
 *
 * Index
 *   fk_quat fk_quat_make(double a, double b, double c, double d);
 *   fk_quat fk_quat_from_parts(double a, fk_vec3 v);
 *   double  fk_quat_re(fk_quat q);
 *   fk_vec3 fk_quat_im(fk_quat q);
 *   fk_quat fk_quat_add(fk_quat p, fk_quat q);
 *   fk_quat fk_quat_sub(fk_quat p, fk_quat q);                     (addition)
 *   fk_quat fk_quat_scale(fk_quat q, double s);
 *   fk_quat fk_quat_neg(fk_quat q);
 *   fk_quat fk_quat_mul(fk_quat q1, fk_quat q2);
 *   fk_quat fk_quat_conj(fk_quat q);
 *   double  fk_quat_norm(fk_quat q);
 *   double  fk_quat_norm2(fk_quat q);
 *   double  fk_quat_dot(fk_quat p, fk_quat q);
 *   int     fk_quat_unit(fk_quat q, fk_quat *out);                 (addition)
 *   fk_quat fk_quat_canonical(fk_quat q);                          (addition)
 *   fk_quat fk_quat_inv(fk_quat q);
 *   fk_mat3 fk_quat_to_mat3(fk_quat q);
 *   fk_quat fk_quat_from_mat3(fk_mat3 R);
 *   fk_vec3 fk_quat_rotate(fk_quat q, fk_vec3 w);
 *   int     fk_quat_axis_angle(fk_quat q, fk_vec3 *axis, double *angle);
 *   fk_quat fk_quat_from_axis_angle(fk_vec3 axis, double angle);
 *
 * Conventions. R[q] is the rotation w -> q w conj(q) / |q|^2 of R^3 = Im H
 * (23.24), defined here for EVERY nonzero q (q and s q give the same
 * rotation for any real s != 0); for a unit q it is the chapter's R[q].
 * By Theorem 23.11, R[q] is the counterclockwise (right-hand rule)
 * rotation by 2 arccos(Re q/|q|) about Im q, and R[q1 q2] = R[q1] R[q2]
 * (23.31). q = 0 represents nothing: functions that need 1/|q| return NaN.
 *
 * Accuracy: eps = DBL_EPSILON = 2^-52. Unless stated, errors are absolute
 * for unit-size inputs.
 */
#ifndef FRENETKIT_QUAT_H
#define FRENETKIT_QUAT_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* a + b i + c j + d k. */
fk_quat fk_quat_make(double a, double b, double c, double d);

/* a + v with v = Im q (23.16). */
fk_quat fk_quat_from_parts(double a, fk_vec3 v);

/* Re q = a and Im q = (b, c, d). */
double fk_quat_re(fk_quat q);
fk_vec3 fk_quat_im(fk_quat q);

/* Componentwise p + q, p - q, s q, -q (H as the vector space R^4). */
fk_quat fk_quat_add(fk_quat p, fk_quat q);
fk_quat fk_quat_sub(fk_quat p, fk_quat q);
fk_quat fk_quat_scale(fk_quat q, double s);
fk_quat fk_quat_neg(fk_quat q);

/* The Hamilton product q1 q2 (i^2 = j^2 = k^2 = ijk = -1), written out as
 * in (23.21): Re = a1 a2 - v1.v2, Im = a1 v2 + a2 v1 + v1 x v2 (23.17).
 * Not commutative; associative up to rounding (Corollary 23.6). Each
 * component is a 4-term sum: absolute error <= 2 eps |q1| |q2|. */
fk_quat fk_quat_mul(fk_quat q1, fk_quat q2);

/* conj(q) = a - v (Definition 23.7(ii)); exact. */
fk_quat fk_quat_conj(fk_quat q);

/* |q| = sqrt(a^2 + b^2 + c^2 + d^2) (Definition 23.7(i)), relative error
 * <= 2 eps with no spurious overflow/underflow; +inf / NaN as fk_vec3_norm. */
double fk_quat_norm(fk_quat q);

/* |q|^2 as the plain sum of squares (relative error <= 2.5 eps; overflows
 * beyond |q| ~ 1e154 and underflows below ~ 1e-154: use fk_quat_norm there). */
double fk_quat_norm2(fk_quat q);

/* The R^4 inner product a1 a2 + b1 b2 + c1 c2 + d1 d2 = Re(p conj(q)).
 * For unit p, q, |dot| = |cos| of half the angle of R[p]^T R[q]. */
double fk_quat_dot(fk_quat p, fk_quat q);

/* q / |q|: writes it and returns 1 if |q| is nonzero and finite (components
 * to relative error <= 2 eps, via exact power-of-two prescaling); otherwise
 * writes 0 and returns 0. out may be NULL. */
int fk_quat_unit(fk_quat q, fk_quat *out);

/* The one of q, -q (same rotation R[q]) chosen canonically: a > 0; if
 * a == 0 (either sign of zero), the first nonzero of b, c, d is made
 * positive, and a is returned as +0. q = 0 and NaN are returned unchanged.
 * Exact (only signs change). Note the boundary case: two quaternions that
 * differ only by rounding near a = 0 can canonicalise to opposite signs;
 * compare rotations up to sign (or as matrices) there. */
fk_quat fk_quat_canonical(fk_quat q);

/* q^-1 = conj(q) / |q|^2 (Lemma 23.8(i)), computed as (conj(q)/|q|)/|q| so
 * it neither overflows nor underflows spuriously; relative error <= 3 eps
 * per component. For q = 0 returns the all-NaN quaternion (0 has no
 * inverse); infinite input gives NaN too. */
fk_quat fk_quat_inv(fk_quat q);

/* The matrix of R[q]: (23.32) divided by |q|^2, i.e.
 *   [a2+b2-c2-d2   2bc-2ad      2ac+2bd   ]
 *   [2bc+2ad       a2-b2+c2-d2  2cd-2ab   ]  / (a2+b2+c2+d2),
 *   [2bd-2ac       2ab+2cd      a2-b2-c2+d2]
 * which is a rotation for ANY nonzero q, not only unit q (Proposition 23.12
 * states it for |q| = 1). q is first scaled by an exact power of two, so no
 * overflow/underflow for any finite nonzero q. Each entry has absolute error
 * <= 4 eps; orthogonality residual and |det - 1| are ~ a few eps.
 * q = 0, or any NaN/infinite component: the all-NaN matrix. */
fk_mat3 fk_quat_to_mat3(fk_quat q);

/* The unit quaternion q with R[q] = R, the inverse of fk_quat_to_mat3 on
 * SO(3), by Shepperd's largest-pivot method: of
 *   t0 = 1 + tr R = 4a^2,        t1 = 1 + 2 R00 - tr R = 4b^2,
 *   t2 = 1 + 2 R11 - tr R = 4c^2, t3 = 1 + 2 R22 - tr R = 4d^2
 * the largest is taken, its component is sqrt(t)/2 and the other three are
 * sums or differences of symmetric off-diagonal pairs divided by 4 times it.
 * Since t0 + t1 + t2 + t3 = 4 for ANY matrix, the largest t is >= 1 and the
 * divisor is >= 2: no division by a small number, so the result is accurate
 * (absolute error ~ 2 eps per component) for every rotation, including angle
 * 0 and angle pi. The result is normalised and canonical
 * (fk_quat_canonical: a >= 0, and at a = 0, i.e. angle exactly pi, the first
 * nonzero of b, c, d positive).
 * Domain: R is assumed to be a rotation. If R is within delta of SO(3)
 * (fk_so3_residual), R[q] is within O(delta) of R. If R is far from SO(3)
 * (e.g. det R = -1, or not orthogonal) the result is still a finite unit
 * quaternion but R[q] has no useful relation to R: check fk_so3_residual
 * first. Any NaN or infinite entry gives the all-NaN quaternion. */
fk_quat fk_quat_from_mat3(fk_mat3 R);

/* R[q] w = Im(q w conj(q)) / |q|^2 (23.24), (23.26), for any nonzero q,
 * evaluated as w + 2 (a (v x w) + v x (v x w)) / |q|^2 after exact
 * power-of-two scaling of q. Absolute error <= ~6 eps |w|. q = 0 (or
 * non-finite q): all-NaN vector. */
fk_vec3 fk_quat_rotate(fk_quat q, fk_vec3 w);

/* Theorem 23.11: R[q] is the counterclockwise rotation by *angle about
 * *axis, with
 *   *angle = 2 atan2(|Im q|, Re q)   in [0, 2 pi],
 *   *axis  = Im q / |Im q|           (a unit vector).
 * For unit q, *angle = 2 arccos(Re q) exactly in exact arithmetic; the
 * atan2 form is used because arccos is ill-conditioned at Re q = +-1 (angle
 * near 0 or 2 pi), where 2 arccos loses up to half the digits. The angle is
 * accurate to ~2 eps relative for every q (unit or not); the axis to ~2 eps.
 * q and -q give angles theta and 2 pi - theta with opposite axes, the same
 * rotation.
 * Returns 1 normally. Returns 0 when Im q = 0 (the identity rotation, no
 * axis): *axis = (0, 0, 1), *angle = 0 if Re q > 0 and 2 pi if Re q < 0.
 * For q = 0 or non-finite q: returns 0, *axis = (0, 0, 1), *angle = NaN.
 * Either pointer may be NULL. */
int fk_quat_axis_angle(fk_quat q, fk_vec3 *axis, double *angle);

/* The unit quaternion cos(angle/2) + sin(angle/2) axis/|axis| ((23.34),
 * (23.38)) of the counterclockwise rotation by angle (radians, any real
 * value) about axis (any nonzero length; it is normalised). Not made
 * canonical: for angle in (pi, 3 pi) the real part is negative, so that
 * angle -> q is continuous as in (23.38). Error ~2 eps per component.
 * If axis is zero or non-finite, or angle is not finite: all-NaN. */
fk_quat fk_quat_from_axis_angle(fk_vec3 axis, double angle);

#ifdef __cplusplus
}
#endif
#endif
