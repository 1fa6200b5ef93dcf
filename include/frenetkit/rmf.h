/* frenetkit/rmf.h -- the rotation-minimising frame (RMF) beside the Frenet
 * frame, its closure defect on closed curves, the twist between the two, and
 * the inflections where the Frenet normal flips.
 *
 * Index
 *   fk_status fk_rmf_compute(const fk_vec3 *point, const fk_vec3 *T, size_t n,
 *                            fk_vec3 r0, fk_vec3 *r_out, fk_vec3 *s_out);
 *   double fk_rmf_holonomy(fk_vec3 T0, fk_vec3 r0, fk_vec3 Tn, fk_vec3 rn);
 *   void fk_rmf_twist(const fk_vec3 *T, const fk_vec3 *N, const fk_vec3 *r,
 *                     const unsigned char *degenerate, size_t n,
 *                     double *twist);
 *   typedef struct fk_inflection fk_inflection;
 *   size_t fk_find_inflections(const double *t, const double *curvature,
 *                              const double *curvature_error,
 *                              const fk_vec3 *N,
 *                              const unsigned char *degenerate, size_t n,
 *                              fk_inflection *out, size_t max);
 *
 * A rotation-minimising frame [T r s] along a curve has a normal r that does
 * not turn about the tangent: r' is parallel to T (' = d/ds), so its angular
 * velocity is kappa B, against the Frenet frame's Darboux vector
 * tau T + kappa B (frames.h). It exists wherever T does -- also across an
 * inflection (kappa = 0), where the Frenet normal N is undefined and in
 * general flips -- and is unique once r0 is chosen. Along the curve
 *   N = cos(theta) r + sin(theta) s,   d theta / ds = tau,
 * so the angle theta from r to N grows at +tau per unit arclength: seen
 * from the Frenet frame, the RMF turns about T at -tau (fk_rmf_twist).
 * On a closed curve the RMF need not close: r at the end is r0 turned about
 * T0 by the holonomy angle, -(integral of tau ds) mod 2 pi when the Frenet
 * frame exists all the way round (fk_rmf_holonomy); for a closed curve on
 * a sphere (Viviani's) that integral is 0, so the RMF closes.
 *
 * In the pipeline: fk_frames_compute, then fk_rmf_compute(f.point, f.T, ...)
 * for the frame a track or a tube should use, fk_rmf_twist(f.T, f.N, r,
 * f.degenerate, ...) for how far the Frenet frame has wound round it, and
 * fk_find_inflections(f.t, f.curvature, f.curvature_error, f.N,
 * f.degenerate, ...) for the places where the Frenet frame jumps.
 *
 * Accuracy: eps = DBL_EPSILON = 2^-52.
 */
#ifndef FRENETKIT_RMF_H
#define FRENETKIT_RMF_H

#include <stddef.h>

#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The RMF on the samples x_i = point[i] with tangents t_i = T[i], by the
 * double reflection method (Wang, Juttler, Zheng and Liu, "Computation of
 * rotation minimizing frames", ACM TOG 27(1), 2008, Algorithm 1): for each
 * step i -> i + 1
 *   v1 = x_{i+1} - x_i,  rL = r_i - 2 (v1.r_i / v1.v1) v1,
 *                        tL = t_i - 2 (v1.t_i / v1.v1) v1,
 *   v2 = t_{i+1} - tL,   r_{i+1} = rL - 2 (v2.rL / v2.v2) v2,
 * (each reflection is applied with the unit vector v / |v|, so there is
 * no overflow or underflow in v.v); then s_i = t_i x r_i. Writes r_i to
 * r_out[i] (the 'rmf_normal') and s_i to s_out[i] (the 'rmf_binormal')
 * for i < n; s_out may be NULL.
 *
 * Domain: n >= 1 points (any spacing; they need not be equally spaced) and
 * tangents. The tangents need not be unit: each nonzero T[i] is normalised
 * first. r0 is any vector not parallel to T[0]: its component along T[0]
 * is removed and the rest normalised, so r_out[0] is the unit vector of
 * r0 - (r0.t0) t0.
 *
 * Accuracy: the method is fourth order. For samples of a smooth curve
 * with spacing h in arclength, each step is exact to O(h^5) and r_i is
 * within C h^4 of the true RMF over a fixed length (measured in
 * tests/core/test_rmf.c: the circular helix a = 1, c = 1/2 over two turns,
 * angle error 3.2e-7 at n = 100, 1.2e-9 at n = 400, 1/16 per doubling,
 * 4e-15 at n = 10000; the trefoil's holonomy, 2.9e-13 at n = 4000). A planar curve keeps r = the
 * plane's normal, or r = the in-plane normal J T, to rounding: reflections
 * in vectors of the plane fix its normal. Each step re-orthogonalises r
 * against t_{i+1} and renormalises it, so |r| = 1 and r.T = 0 to a few eps
 * at every sample, however long the curve; the rounding error of the angle
 * grows like a random walk, ~eps sqrt(n).
 *
 * Edge behaviour:
 *   T[i] = 0 (alpha' = 0 within its error: fk_frames leaves T zero there):
 *     the sample takes the tangent of the nearest earlier sample that has
 *     one (of the first sample with one, for samples before it), and r_i,
 *     s_i are those of that tangent; the next regular sample is reached by
 *     the usual double reflection, so a cusp where the tangent reverses is
 *     crossed without a jump in r.
 *   Coincident points, |x_{i+1} - x_i| <= 4 eps max|components of x_i,
 *     x_{i+1}| (c1 = 0, or a chord whose direction is rounding noise):
 *     the first reflection is skipped and r is carried over by the
 *     smallest rotation taking t_i to t_{i+1} (the identity when the
 *     tangents agree; to first order the projection of r_i onto the plane
 *     normal to t_{i+1}, renormalised). If t_{i+1} = -t_i to within
 *     1e-8 in 1 + t_i.t_{i+1}, that rotation has no axis and r_i is only
 *     projected (it is already normal to t_{i+1} there).
 *   c2 = 0, |v2| <= 32 eps (the reflected tangent already is t_{i+1}, to
 *     rounding, so v2's direction is noise): the second reflection is
 *     skipped, r_{i+1} = rL. With distinct points this happens only when
 *     the tangent turns by about pi relative to the chord between two
 *     samples: the sampling is far too coarse and no frame transfer is
 *     meaningful there.
 *
 * Returns FK_OK, or (and then writes nothing): FK_EINVAL (n = 0, point, T
 * or r_out NULL, r0 not finite, or r0 parallel to the first tangent: its
 * part normal to it is <= 16 eps |r0|, or zero), FK_ENONFINITE (a point or
 * a tangent has a NaN or infinite component), FK_EDEGENERATE (every T[i] is
 * zero: there is no tangent to build a frame on). */
fk_status fk_rmf_compute(const fk_vec3 *point, const fk_vec3 *T, size_t n,
                         fk_vec3 r0, fk_vec3 *r_out, fk_vec3 *s_out);

/* The closure defect of the RMF on a closed curve: the signed angle, in
 * (-pi, pi], from r0 to rn about T0 (counterclockwise seen from the tip of
 * T0), i.e. atan2(T0 . (r0 x rn), r0 . rn). For a closed curve whose
 * Frenet frame exists everywhere it equals -(integral of tau ds) mod 2 pi;
 * it is 0 for every closed planar curve and for every closed curve on a
 * sphere.
 *
 * Domain: nonzero finite vectors, r0 not parallel to T0; none need be unit.
 * Tn is the tangent at the end, normally equal to T0 (the curve closes
 * with its tangent). If it is not, rn is first carried to T0 by the
 * smallest rotation taking Tn to T0, so a closure gap of the tangent of
 * delta radians (from a sampled end) changes the result by O(delta^2), not
 * O(delta). The components of r0 and rn along T0 are ignored.
 *
 * Accuracy: a few eps in the angle for the given vectors; the error of a
 * holonomy from fk_rmf_compute is that of its r (fourth order in the
 * spacing).
 *
 * Edge behaviour: -pi is returned as +pi. NaN if a vector is zero or not
 * finite, if r0 or rn is parallel to T0, or if Tn is opposite to T0
 * (1 + Tn.T0 <= 1e-8 for the unit vectors: not a closed curve, and no
 * smallest rotation). */
double fk_rmf_holonomy(fk_vec3 T0, fk_vec3 r0, fk_vec3 Tn, fk_vec3 rn);

/* twist[i] = theta_i, the signed angle from the RMF normal r[i] to the
 * Frenet normal N[i] about T[i] (counterclockwise seen from the tip of T):
 * atan2(T . (r x N), r . N), with T normalised first. theta_0 (the first
 * regular sample's) is in (-pi, pi]; each later regular theta is moved by a
 * multiple of 2 pi to lie within pi of the previous regular one, so the
 * array is continuous along the curve and its slope per unit arclength is
 * the torsion tau (a circular helix: theta = tau s + theta_0,
 * tau = c / (a^2 + c^2)). The RMF's angle relative to the Frenet frame is
 * -theta.
 *
 * Domain: arrays of n; degenerate may be NULL (no flags). Units: radians.
 * Accuracy: a few eps per sample for the given vectors.
 *
 * Edge behaviour: twist[i] = 0 where degenerate[i] is set or T[i], N[i] or
 * r[i] is zero (no Frenet normal, or no frame); those samples are skipped by
 * the unwrapping. Across an inflection the Frenet normal flips and theta
 * jumps by pi: an exact half turn goes to +pi, since each angle is put in
 * (prev - pi, prev + pi]; r does not jump. Nothing is written when n = 0 or a pointer (other than
 * degenerate) is NULL. */
void fk_rmf_twist(const fk_vec3 *T, const fk_vec3 *N, const fk_vec3 *r,
                  const unsigned char *degenerate, size_t n, double *twist);

/* One inflection (or straight stretch) of a sampled curve.
 *   first, last: for a span, the first and last of the consecutive samples
 *     where the Frenet frame is missing (first <= last); for an inflection
 *     that fell between samples, the two regular samples that bracket it
 *     (last = first + 1, neither missing).
 *   t: an estimate of its parameter.
 *   flip: 1 if the Frenet normals on the two sides point opposite ways
 *     (N_a . N_b < 0: a zero of odd order of the signed curvature, such as
 *     (t, t^3, 0) at 0), 0 if the same way (even order: a touch, such as
 *     (t, t^4, 0) at 0, where kappa has a double zero and N does not
 *     flip), -1 if the span reaches the first or the last sample so one
 *     side is missing (a curve that starts or ends straight, or is straight
 *     throughout). */
typedef struct fk_inflection {
  size_t first, last;
  double t;
  int flip;
} fk_inflection;

/* The inflections of a sampled curve, in the order of the samples.
 * A sample is "missing" its Frenet frame when degenerate[i] is set, or
 * kappa_i <= its error bar (!(curvature[i] > curvature_error[i]): NaN
 * counts as missing), or N[i] = 0. Reported are:
 *   every maximal span of consecutive missing samples, with
 *     flip = (N_{first-1} . N_{last+1} < 0) and t the middle of the span,
 *     (t[first] + t[last]) / 2 (exact for a single sample);
 *   every pair of consecutive regular samples with N_i . N_{i+1} < 0 (the
 *     normal turned by more than pi/2 between them: the curvature's zero
 *     fell between the samples), with flip = 1 and t the zero of the
 *     signed curvature interpolated linearly, kappa taken positive at i and
 *     negative at i + 1: t_i + (t_{i+1} - t_i) kappa_i / (kappa_i +
 *     kappa_{i+1}) (the midpoint if curvature is NULL). For (t, t^3, 0)
 *     sampled symmetrically about 0 this gives 0 to rounding.
 *
 * Domain: arrays of n; t and N are required; curvature, curvature_error
 * (NULL: bars of 0) and degenerate (NULL: no flags) may be NULL. t must
 * increase along the samples. Writes the first min(count, max) results to
 * out (out may be NULL if max = 0) and returns the total count, like
 * snprintf: call with max = 0 to size the array. Returns 0 if t or N is
 * NULL or n = 0.
 *
 * Limits, documented rather than guessed at:
 *   an even-order zero of kappa between two samples is not reported: kappa
 *     stays above its bar at the samples and N does not turn, so nothing
 *     in the samples shows it (and neither frame misbehaves there);
 *   an odd-order zero with kappa inside its error bar on one sample or
 *     more is a span, as above, with flip = 1;
 *   a Frenet normal that turns by more than pi/2 between regular samples
 *     for another reason (a torsion so large that the sampling cannot
 *     follow it) is indistinguishable here from an inflection between
 *     samples and is reported as one: sample finer where it matters;
 *   several zeros of kappa between two samples are seen only by their net
 *     effect (an odd number as a flip, an even number not at all). */
size_t fk_find_inflections(const double *t, const double *curvature,
                           const double *curvature_error, const fk_vec3 *N,
                           const unsigned char *degenerate, size_t n,
                           fk_inflection *out, size_t max);

#ifdef __cplusplus
}
#endif
#endif
