/* frenetkit/rotation_curve.h -- rotation curves gamma(t) = expA[alpha(t)]
 * (section 23.5, Definition 23.16), their lifts to the unit quaternions,
 * the ball picture B3(pi) and the stereographic picture of S3.
 *
 * Index
 *   const fk_curve *fk_rotcurve_catalog_find(const char *name);
 *   int             fk_rotcurve_catalog_count(void);
 *   const fk_curve *fk_rotcurve_catalog_at(int i);
 *   fk_status fk_rotcurve_check_ball(const fk_curve *c, const double *params,
 *                                    double t0, double t1, size_t n,
 *                                    double *max_norm);
 *   fk_status fk_rotcurve_sample(fk_alpha_fn alpha, const void *ctx,
 *                                double t0, double t1, size_t n,
 *                                fk_rotcurve *out);
 *   fk_status fk_rotcurve_sample_curve(const fk_curve *c,
 *                                      const double *params, double t0,
 *                                      double t1, size_t n,
 *                                      fk_rotcurve *out);          (addition)
 *   void      fk_rotcurve_free(fk_rotcurve *r);
 *   int       fk_rotcurve_closed(const fk_rotcurve *r, double tol);
 *   int       fk_rotcurve_lift_closed(const fk_rotcurve *r);    (addition)
 *   size_t    fk_rotcurve_segments(const fk_vec3 *x, size_t n, size_t *starts,
 *                                size_t max_segments);
 *   fk_vec3   fk_rotcurve_stereo_project(fk_quat q, fk_quat pole);
 *   fk_quat   fk_rotcurve_stereo_unproject(fk_vec3 y, fk_quat pole);
 *   fk_quat   fk_rotcurve_stereo_pole(const fk_quat *q, size_t n);
 *   fk_vec3   fk_rotcurve_column(fk_quat q, int j);
 *
 * A rotation curve is described by the curve alpha in the ball B3(pi) that
 * defines it, as an fk_curve (curve.h): alpha(t) is a rotation vector (axis
 * alpha/|alpha|, angle |alpha| counterclockwise) and gamma(t) = expA[alpha(t)]
 * (so3.h). Each family of the rotation catalog is one file curves/rot_NAME.c
 * defining `const fk_curve fk_rotcurve_NAME`; its ctx is a `const double *` of its
 * parameters in declaration order, as for the curve catalog. The
 * periodicity fields of those fk_curve describe alpha, as curve.h says; the
 * rotation curve gamma can close sooner (example (i)'s alpha(t) = t u is not
 * periodic, yet gamma(t + 2 pi) = gamma(t)): fk_rotcurve_closed measures
 * gamma itself.
 *
 * The families (defaults in brackets; t range is the default range):
 *   "axis"        example (i): alpha(t) = t u, t in [-pi, pi], params
 *                 ux, uy, uz [0, 0, 1], normalised inside (u = 0: NaN).
 *                 Its quaternion is (23.38) cos(t/2) + u sin(t/2).
 *   "half_circle" example (ii): beta(t) = pi (u1 cos(t/2) + u2 sin(t/2)),
 *                 t in [-pi, pi], params u1x u1y u1z [1 0 0], u2x u2y u2z
 *                 [0 1 0]; u1 is normalised and u2 is made orthonormal to it
 *                 by Gram-Schmidt (u1 = 0 or u2 parallel to u1: NaN). Lies
 *                 on the boundary sphere S2(pi); delta(t) = R[u1] gamma(t)
 *                 with gamma example (i) for u = u2 x u1.
 *   "ellipse"     (23.39): alpha[a,b](t) = pi (0, a cos t, b sin t),
 *                 t in [-pi, pi], params a [0.9], b [0.27]; in B3(pi) iff
 *                 max(a, b) <= 1.
 *   "homotopy"    Figure 23.6's gamma[a] = expA[alpha[a,a]], t in [0, 2 pi],
 *                 param a [1]: gamma[1] is two full turns about e1 (lift
 *                 closed, null-homotopic), gamma[0] the identity curve.
 *   "figure_23_1" gamma(u) = expA[(0, 9/10 cos u, 27/100 sin u)] (section
 *                 23.7, no factor pi), u in [0, 2 pi], no params.
 *
 * Accuracy: eps = DBL_EPSILON = 2^-52; quaternions to ~2 eps per component
 * (fk_so3_exp_quat).
 */
#ifndef FRENETKIT_ROTATION_CURVE_H
#define FRENETKIT_ROTATION_CURVE_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Samples beyond this are refused (FK_EINVAL), as in frames.h: a sample is
 * 64 bytes, so this is 640 MB. */
#define FK_ROTCURVE_MAX_SAMPLES 10000000u

/* |alpha| may exceed pi by this relative amount and still count as in the
 * closed ball: example (ii) lies on S2(pi), and pi (u1 cos + u2 sin) has
 * norm pi (1 +- 2 eps) after rounding; 8 eps leaves a factor 4. */
#define FK_BALL_REL_TOL (8.0 * 2.220446049250313e-16)

/* The families, one per curves/rot_NAME.c (also reachable by name). */
extern const fk_curve fk_rotcurve_axis, fk_rotcurve_half_circle, fk_rotcurve_ellipse,
    fk_rotcurve_homotopy, fk_rotcurve_figure_23_1;

/* The rotation catalog, by name: NULL if no family has that name. */
const fk_curve *fk_rotcurve_catalog_find(const char *name);
int fk_rotcurve_catalog_count(void);
const fk_curve *fk_rotcurve_catalog_at(int i);

/* Whether alpha = c->alpha (with params, NULL for the defaults) lies in the
 * closed ball B3(pi), as Definition 23.16 requires, on the n samples
 * t_i = t0 + i (t1 - t0)/(n - 1) (exact at both ends, as frames.h):
 * FK_OK if max |alpha(t_i)| <= pi (1 + FK_BALL_REL_TOL), else FK_EINVAL.
 * *max_norm (may be NULL) gets max |alpha(t_i)| in either case. Other
 * returns: FK_EINVAL for c == NULL, n < 2, n > FK_ROTCURVE_MAX_SAMPLES,
 * !(t0 < t1) or a bound not finite (*max_norm then NaN); FK_ENONFINITE if
 * alpha is NaN or infinite at a sample (*max_norm NaN). Only samples are
 * checked: between them the curve may leave the ball. */
fk_status fk_rotcurve_check_ball(const fk_curve *c, const double *params,
                                 double t0, double t1, size_t n,
                                 double *max_norm);

/* A sampled rotation curve. Arrays of n. */
typedef struct fk_rotcurve {
  size_t n;
  double *t;  /* t_i, as frames.h: t0 + i (t1 - t0)/(n - 1), exact ends */
  fk_quat *q; /* the sign-continuous lift of gamma(t_i) to unit quaternions */
  fk_vec3 *x; /* the rotation vector of gamma(t_i) in B3(pi) */
  /* (addition) the largest rotation angle, radians in [0, pi], between
   * consecutive samples, R[q_(i-1)]^T R[q_i]: the lift and the segments
   * are meaningful only when it is well below pi (say < pi/4). */
  double max_step_angle;
} fk_rotcurve;

/* Sample gamma(t) = expA[alpha(t)] (Definition 23.16) at n points t_i:
 *   q_i = fk_so3_exp_quat(alpha(t_i)), the unit quaternion (23.36), negated
 *         where needed so that q_i . q_(i-1) >= 0 (q_0 as (23.36) gives it:
 *         Re q_0 = cos(|alpha|/2) >= 0 in the ball). This lift is what tells
 *         the two homotopy classes of a closed rotation curve apart: it
 *         returns to q_0 iff the loop is null-homotopic (section 23.5).
 *   x_i = fk_quat_to_rotvec(q_i), the rotation vector in B3(pi), except on
 *         the boundary band: where |x_i| >= pi - FK_ROTVEC_BOUNDARY_BAND the
 *         two vectors +-x_i are the same rotation (to the band) and the one
 *         nearer x_(i-1) is taken, so that a curve lying ON S2(pi), like
 *         example (ii), gives a continuous x rather than one flipping between
 *         antipodes with the rounding of Re q ~ 1e-17.
 * alpha need not lie in B3(pi) (expA is defined everywhere; check first
 * with fk_rotcurve_check_ball where the definition matters).
 * Returns FK_OK; FK_EINVAL (out NULL, n < 2, n > FK_ROTCURVE_MAX_SAMPLES,
 * !(t0 < t1), a bound not finite); FK_ENOMEM; FK_ENONFINITE (alpha NaN or
 * infinite at a sample). On failure out is all zero and needs no free. */
fk_status fk_rotcurve_sample(fk_alpha_fn alpha, const void *ctx, double t0,
                             double t1, size_t n, fk_rotcurve *out);

/* pi - |x| below which x is "on the boundary sphere": the rotation vector
 * of a q with |Re q| = delta has |x| = pi - 2 delta + O(delta^3), and
 * Re q of a point of S2(pi) is cos(pi/2) ~ 6e-17 plus ~2 eps of rounding:
 * 1e-13 is ~ 200 times that and still far below any sample spacing used. */
#define FK_ROTVEC_BOUNDARY_BAND 1e-13

/* (addition) fk_rotcurve_check_ball, then fk_rotcurve_sample of c->alpha
 * with params (NULL: defaults). Same returns. */
fk_status fk_rotcurve_sample_curve(const fk_curve *c, const double *params,
                                   double t0, double t1, size_t n,
                                   fk_rotcurve *out);

/* Free the arrays; accepts NULL, a zeroed or an already freed struct. */
void fk_rotcurve_free(fk_rotcurve *r);

/* 1 if gamma(t_last) = gamma(t_first) as rotations: min(|q_last - q_first|,
 * |q_last + q_first|) <= tol (R^4 norm; for unit quaternions this is
 * 2 sin(theta/4) ~ theta/2 for the angle theta between the rotations).
 * 0 otherwise, and for r == NULL or n < 1. Then fk_lift_closed (checks.h)
 * of (q_first, q_last) gives the homotopy class. */
int fk_rotcurve_closed(const fk_rotcurve *r, double tol);

/* (addition) fk_lift_closed(q[0], q[n-1]): 1 if the lift returns to q_0
 * (null-homotopic loop, when the curve is closed), 0 if it ends at -q_0 or
 * r is empty. */
int fk_rotcurve_lift_closed(const fk_rotcurve *r);

/* Split the ball picture x[0..n-1] (rotation vectors in B3(pi)) into
 * continuous pieces. A piece ends between i - 1 and i where the curve
 * passes through the boundary sphere S2(pi) to the antipodal point:
 *     e(x_(i-1)) . e(x_i) < 0,   e(x) = fk_so3_exp_quat(x),
 * e(x) being the quaternion (23.36) with Re e >= 0 (the hemisphere of S3
 * that the ball parametrises; S2(pi) is its equator Re = 0). The hemisphere
 * is geodesically convex, so if both e's are in it with a positive dot
 * product the short arc between them stays inside: no boundary crossing;
 * if the dot is negative the lift continues with -e(x_i), across the
 * equator. No threshold on "near pi" is needed: a passage through the
 * origin (example (i) at t = 0, x . x' < 0 with small x) gives a dot
 * cos(|x - x'|/2) ~ 1, and a curve moving ALONG S2(pi) (example (ii), as
 * sampled by fk_rotcurve_sample) gives dot ~ cos(step) > 0: one piece. The
 * test is exact for the geodesic interpolation between samples, i.e.
 * right when consecutive rotations are less than pi apart
 * (max_step_angle).
 * Writes the start index of each piece to starts[0..] (starts[0] = 0; piece
 * k is [starts[k], starts[k+1]), the last one ends at n), at most
 * max_segments of them (starts may be NULL with max_segments 0 to count),
 * and returns the number of pieces, which may exceed max_segments. n = 0:
 * 0 pieces. NaN x: compares false, so no split there. */
size_t fk_rotcurve_segments(const fk_vec3 *x, size_t n, size_t *starts,
                          size_t max_segments);

/* Stereographic projection of S3 from pole onto the hyperplane pole-perp
 * through the origin, in the orthonormal basis (pole i, pole j, pole k) of
 * that hyperplane (left multiplication by a unit quaternion is an isometry
 * of R^4 taking (1, i, j, k) to (pole, pole i, pole j, pole k): the basis is
 * deterministic and depends continuously on the pole, with no case split).
 * With r = conj(pole) q (both first divided by their norms: any nonzero q,
 * pole are accepted),
 *     y = Im r / (1 - Re r),
 * the projection from 1 of r; 1 - Re r is evaluated as |Im r|^2/(1 + Re r)
 * when Re r > 0, without cancellation near the pole. So -pole maps to the
 * origin, the great 2-sphere orthogonal to pole to the unit sphere, and a
 * point at angle phi from pole to |y| = cot(phi/2). Conformal, with scale
 * factor 1/(1 - Re r) (so distances near -pole are halved).
 * q = +pole (the point at infinity): all +inf. q or pole zero or
 * non-finite: all-NaN. Accuracy ~ (4 + 2 |y|) eps relative in |y|. */
fk_vec3 fk_rotcurve_stereo_project(fk_quat q, fk_quat pole);

/* The inverse: the unit q with fk_rotcurve_stereo_project(q, pole) = y:
 *     r = ((|y|^2 - 1) + 2 y) / (|y|^2 + 1),   q = pole r
 * (evaluated with 1/|y| when |y| > 1, so huge y give q -> pole without
 * overflow; an infinite component gives pole/|pole|). pole zero or
 * non-finite, or y NaN: all-NaN. */
fk_quat fk_rotcurve_stereo_unproject(fk_vec3 y, fk_quat pole);

/* A pole from which the lift q[0..n-1] looks bounded: the candidate
 * maximising the smallest angle to the (normalised) q_i, among the 120
 * vertices of the regular 600-cell (the unit icosians: 8 of the form
 * (+-1, 0, 0, 0), 16 (+-1/2, +-1/2, +-1/2, +-1/2), 96 even permutations of
 * (+-phi, +-1, +-1/phi, 0)/2; neighbours 36 degrees apart, and every
 * point of S3 within 22.24 degrees of one, the angular circumradius of a
 * tetrahedral cell), in that fixed order, first one on ties. So a single
 * point q gets a pole at least 157.76 degrees from it, and a lift confined
 * to a cap of radius rho one at least 157.76 - rho from all of it.
 * Only the q_i count, not -q_i: a lift that ends at -q_0 stays an open
 * curve in the picture, a closed lift a closed one. Non-finite or zero q_i
 * are skipped; n = 0 (or q NULL) gives 1 (the first candidate). */
fk_quat fk_rotcurve_stereo_pole(const fk_quat *q, size_t n);

/* R[q] e_(j+1), the (j+1)-th column c_(j+1) of (23.32) (section 23.5:
 * the traces on the unit sphere of Figure 23.5), j = 0, 1, 2 as in
 * fk_mat3_col; fk_quat_rotate, so any nonzero q. Other j, or q = 0: NaN. */
fk_vec3 fk_rotcurve_column(fk_quat q, int j);

#ifdef __cplusplus
}
#endif
#endif
