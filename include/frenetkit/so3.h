/* frenetkit/so3.h -- the rotation group SO(3): skew matrices, the
 * exponential map (Theorem 23.4) and its inverse on the ball B3(pi).
 *
 * Index
 *   fk_mat3 fk_so3_skew(fk_vec3 x);
 *   fk_vec3 fk_so3_unskew(fk_mat3 A);
 *   fk_mat3 fk_so3_exp(fk_vec3 x);
 *   fk_quat fk_so3_exp_quat(fk_vec3 x);
 *   fk_vec3 fk_quat_to_rotvec(fk_quat q);
 *   fk_vec3 fk_so3_log(fk_mat3 R);
 *   double  fk_so3_residual(fk_mat3 R);
 *   double  fk_so3_sinc(double t);                                 (addition)
 *
 * A "rotation vector" x in R^3 stands for the counterclockwise rotation by
 * |x| radians about x (Section 23.4); its matrix is expA[x]
 * (Corollary 23.14) and its unit quaternion is (23.36). Every rotation has
 * exactly one rotation vector in the closed ball B3(pi) (23.33), except the
 * rotations by pi, which have two (x and -x); this library then returns
 * the canonical one, whose first nonzero component is positive.
 *
 * Accuracy: eps = DBL_EPSILON = 2^-52. Quaternion functions are in quat.h.
 */
#ifndef FRENETKIT_SO3_H
#define FRENETKIT_SO3_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The skew-symmetric matrix A[x] of (23.10):
 *   [ 0  -z   y ]
 *   [ z   0  -x ]      so that A[x] w = x cross w  (23.11). Exact.
 *   [-y   x   0 ] */
fk_mat3 fk_so3_skew(fk_vec3 x);

/* The inverse of fk_so3_skew on the skew part of A: the x with
 * A[x] = (A - A^T)/2, i.e. x = ((A21-A12)/2, (A02-A20)/2, (A10-A01)/2).
 * The symmetric part of A is ignored; unskew(skew(x)) = x exactly. For a
 * rotation P by theta about the unit u it returns sin(theta) u, since
 * P - P^T = A[2 sin(theta) u] (Exercise 4). */
fk_vec3 fk_so3_unskew(fk_mat3 A);

/* expA[x], the exponential (23.8) of A[x], by Rodrigues' formula (23.13):
 *   I + (sin l / l) A[x] + ((1 - cos l) / l^2) A[x]^2,   l = |x|,
 * i.e. the counterclockwise rotation by l about x (Theorem 23.4(ii)).
 * Valid for every finite x, also |x| > pi (still the rotation by |x|).
 * Stable forms: for l <= 1, sin l / l = fk_so3_sinc(l) and
 * (1 - cos l)/l^2 = 0.5 sinc(l/2)^2, so there is no cancellation and no
 * 0/0; x = 0 gives I exactly, and |x| = 1e-300 gives I + A[x] exactly. For
 * l > 1 the equivalent I + sin l A[u] + 2 sin^2(l/2) A[u]^2, u = x/l, is
 * used (no overflow for huge x). Each entry has absolute error <= 8 eps
 * (measured: 4.5 eps worst against the power series for |x| <= pi; for small
 * |x| the skew part, i.e. (sin l / l) x, is accurate to ~2 eps RELATIVE to
 * |x|); the orthogonality residual and |det - 1| reach ~10 eps near
 * |x| = pi, where the A^2 coefficient is ~2 (the quaternion route
 * fk_quat_to_mat3(fk_so3_exp_quat(x)) gives ~4 eps there). The angle l is
 * used as given (sin and cos of a huge l are exact for that double, but
 * the double itself is then only a rough angle). Non-finite x: all-NaN. */
fk_mat3 fk_so3_exp(fk_vec3 x);

/* The unit quaternion (23.36) of the same rotation,
 *   cos(l/2) + (sin(l/2)/l) x,   l = |x|,
 * so fk_quat_to_mat3(fk_so3_exp_quat(x)) = fk_so3_exp(x) to ~8 eps. Not
 * canonicalised: for |x| in (pi, 3 pi) the real part is negative, which
 * keeps t -> exp_quat(t x) continuous (23.38). Error ~2 eps per component.
 * Non-finite x: all-NaN. */
fk_quat fk_so3_exp_quat(fk_vec3 x);

/* The rotation vector of R[q]: the x in B3(pi) with
 * exp_quat(x) = +-q/|q| (Corollary 23.14), for any nonzero q:
 *   x = 2 atan2(|v|, |a|) sign(a) v/|v|,   q = a + v,
 * which is accurate (~3 eps relative) for small |v| as well as near pi,
 * unlike 2 arccos. Cases: v = 0 gives x = 0; a = 0 (either sign of zero;
 * the rotation by exactly pi) gives |x| = pi with the canonical sign (first
 * nonzero component positive). Near the boundary the choice follows the
 * sign of a, so a q with |a| ~ eps may give either of the two (equivalent)
 * vectors of length ~pi. q = 0 or non-finite q: all-NaN. */
fk_vec3 fk_quat_to_rotvec(fk_quat q);

/* log: SO(3) -> B3(pi), the inverse of fk_so3_exp on the ball: computed as
 * fk_quat_to_rotvec(fk_quat_from_mat3(R)), so it is accurate for every
 * rotation, including angle 0 (relative accuracy ~10 eps for small |x|,
 * because the skew part of R carries x to relative precision) and angle pi
 * (absolute error ~10 eps; the rotations by exactly pi, such as
 * diag(1,-1,-1), give the canonical one of +-x). For R = exp(x) with |x|
 * within a few eps of pi, the result may be the other vector -x' of
 * length ~pi: both represent R. Domain and non-rotation input: as
 * fk_quat_from_mat3 (NaN in, NaN out; a non-rotation gives a meaningless
 * vector in B3(pi) -- check fk_so3_residual). */
fk_vec3 fk_so3_log(fk_mat3 R);

/* How far R is from SO(3): max(fk_mat3_orth_residual(R), |det R - 1|).
 * A rotation computed in double has residual ~ a few eps; the identity and
 * signed permutation matrices of det 1 have 0. NaN if R has a NaN. */
double fk_so3_residual(fk_mat3 R);

/* sin(t)/t, with value 1 at t = 0: for |t| < 1e-3 the series
 * 1 - t^2/6 + t^4/120 (truncation error t^6/5040 < 2e-22, far below
 * eps/2), otherwise sin(t)/t (sin is accurate to < 1 ulp and t is exact, so
 * ~1.5 ulp). Relative error <= ~2 eps for all finite t. */
double fk_so3_sinc(double t);

#ifdef __cplusplus
}
#endif
#endif
