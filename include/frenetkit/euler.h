/* frenetkit/euler.h -- Euler angles (Section 23.6): the 12 axis sequences,
 * about moving or fixed axes, to and from matrices and quaternions; the
 * factorisations of Theorem 23.17, Exercise 8 and Lemma 23.18; the rank of
 * the Jacobian of the Euler map (gimbal lock).
 *
 * Index
 *   int     fk_euler_seq_parse(const char *s, fk_euler_seq *out);
 *   void    fk_euler_seq_name(fk_euler_seq seq, char out[4]);
 *   int     fk_euler_seq_valid(fk_euler_seq seq);
 *   int     fk_euler_seq_symmetric(fk_euler_seq seq);
 *   fk_mat3 fk_euler_to_mat3(fk_euler_seq seq, fk_euler_frame frame,
 *                            const double ang[3]);
 *   fk_quat fk_euler_to_quat(fk_euler_seq seq, fk_euler_frame frame,
 *                            const double ang[3]);
 *   int     fk_euler_from_mat3(fk_euler_seq seq, fk_euler_frame frame,
 *                              fk_mat3 R, double ang[3]);
 *   int     fk_euler_from_quat(fk_euler_seq seq, fk_euler_frame frame,
 *                              fk_quat q, double ang[3]);
 *   int     fk_euler_jacobian_rank(fk_euler_seq seq, fk_euler_frame frame,
 *                                  const double ang[3], double sv[3]);
 *   int     fk_euler_factor_kji(fk_quat q, fk_quat f[3]);      Thm 23.17(i)
 *   int     fk_euler_factor_iji(fk_quat q, fk_quat p[3]);      Thm 23.17(ii)
 *   double  fk_euler_factor_ij(fk_quat q, fk_quat f[2]);       Exercise 8
 *   double  fk_euler_solve_im_ijk(fk_vec3 v, double abc[3]);   Lemma 23.18
 *
 * ======================================================================
 *  CONVENTION. A sequence "fmc" (f, m, c each x, y or z, m != f, m != c)
 *  and angles ang = {alpha, beta, gamma} IN THE ORDER OF THE SEQUENCE
 *  (radians) mean: rotate by alpha about f, then by beta about m, then by
 *  gamma about c, each counterclockwise (right-hand rule), and
 *    FK_EULER_MOVING (default): each axis is the body's CURRENT axis, as
 *      in the chapter's aircraft (F1 rotated "about its y-axis"):
 *        R = R_f(alpha) R_m(beta) R_c(gamma);
 *    FK_EULER_FIXED: each axis is an axis of the fixed frame F0:
 *        R = R_c(gamma) R_m(beta) R_f(alpha).
 *  R_x(t) is the rotation by t about e1 (Section 23.1), and R has as its
 *  columns the rotated frame F3 expressed in F0. So "zyx" moving with
 *  (psi, theta, phi) is the aircraft (23.40), F3 = R_z(psi) R_y(theta)
 *  R_x(phi), whose quaternion is q3 q2 q1 with q3 in U_k, q2 in U_j,
 *  q1 in U_i as in Theorem 23.17(i). The chapter's displayed composition
 *  R[a3 + b3 i] o R[a2 + b2 j] o R[a1 + b1 k] with a1 = cos(psi/2), read
 *  with o as composition of maps, is R_x(phi) R_y(theta) R_z(psi): that is
 *  the FIXED-axes reading of "zyx" (and it points the nose DOWN 20 degrees,
 *  contrary to the text; the moving reading points it up, see
 *  tests/core/test_euler.c).
 *  A fixed-axes sequence "fmc" is the moving sequence "cmf" with the
 *  angles reversed; both are offered so that the angles keep the order
 *  in which the rotations are performed.
 * ======================================================================
 *
 * Ranges returned by the decompositions (radians): alpha, gamma in
 * (-pi, pi]; beta in [-pi/2, pi/2] for the six sequences with three
 * different axes ("Tait-Bryan": xyz, xzy, yxz, yzx, zxy, zyx) and in
 * [0, pi] for the six with first = third ("proper Euler": xyx, xzx, yxy,
 * yzy, zxz, zyz). Every rotation has such angles (Euler's theorem, Theorem
 * 23.17); they are unique except at gimbal lock: cos(beta) = 0
 * (Tait-Bryan) or sin(beta) = 0 (proper), where only alpha + gamma or
 * alpha - gamma is determined (the aircraft climbing vertically).
 *
 * Gimbal lock policy: a decomposition reports lock (returns 1) when
 * cos(beta) (resp. sin(beta)), computed as the length of two entries of
 * one row of R, is <= FK_EULER_LOCK_TOL. It then returns the canonical
 * solution gamma = 0, beta = exactly +-pi/2 (resp. 0 or pi, as the double
 * nearest), and alpha carrying the whole remaining rotation. Away from
 * lock (even at cos(beta) = 1e-14) the three angles are computed by
 * atan2 forms, so the reconstruction fk_euler_to_mat3(ang) matches R to a
 * few eps everywhere; the individual angles alpha, gamma are then
 * ill-conditioned (error ~ eps / cos(beta)), as they must be.
 *
 * Accuracy (eps = DBL_EPSILON = 2^-52), for R within a few eps of SO(3):
 * max |to_mat3(from_mat3(R)) - R| <= ~10 eps away from lock, and
 * <= FK_EULER_LOCK_TOL + ~10 eps at lock (measured in test_euler: worst
 * 4.75 eps = 1.05e-15 over random angles and rotations, 1.25 eps at lock). Angles are accurate to ~4 eps where
 * they are well-conditioned.
 */
#ifndef FRENETKIT_EULER_H
#define FRENETKIT_EULER_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An axis sequence: axis[0], axis[1], axis[2] in {0, 1, 2} = {x, y, z},
 * in the order the rotations are performed; axis[1] differs from both
 * neighbours. */
typedef struct fk_euler_seq { int axis[3]; } fk_euler_seq;

/* Moving (intrinsic, body) or fixed (extrinsic, space) axes; see above. */
typedef enum fk_euler_frame { FK_EULER_MOVING = 0, FK_EULER_FIXED = 1 } fk_euler_frame;

/* Gimbal-lock threshold on cos(beta) (Tait-Bryan) or sin(beta) (proper),
 * = 16 eps. Why: a rotation matrix rounded to double has entries in error
 * by up to ~4 eps each (fk_quat_to_mat3), and the matrix of exact lock
 * built from the double nearest pi/2 has cos(beta) = 6.1e-17 plus that
 * rounding, so ~8 eps of "cos(beta)" is noise; 16 eps leaves a factor 2.
 * Forcing gamma = 0 changes the reconstruction by at most this amount
 * (the two entries that were dropped), which keeps it at ~1e-15. */
#define FK_EULER_LOCK_TOL 3.5527136788005009e-15

/* Parse "zyx", "XYX", ... (3 letters x/y/z, case-insensitive, middle
 * letter different from both neighbours: the 12 sequences). Returns 0 and
 * writes *out, or -1 (out untouched) for anything else (NULL, wrong
 * length, other letters, "xxy", "zyy"). */
int fk_euler_seq_parse(const char *s, fk_euler_seq *out);

/* The lowercase name, e.g. "zyx", NUL-terminated; "???" if invalid. */
void fk_euler_seq_name(fk_euler_seq seq, char out[4]);

/* 1 if seq is one of the 12 sequences, else 0. */
int fk_euler_seq_valid(fk_euler_seq seq);

/* 1 for first == third ("proper Euler", e.g. zxz), 0 for three different
 * axes; -1 if seq is invalid. */
int fk_euler_seq_symmetric(fk_euler_seq seq);

/* The rotation matrix of the angles (the product above of three
 * elementary rotations, each built from sin/cos of the angle, so each
 * entry has absolute error <= ~6 eps). Any finite angles (no range
 * restriction). Invalid seq or frame, or a non-finite angle: all-NaN. */
fk_mat3 fk_euler_to_mat3(fk_euler_seq seq, fk_euler_frame frame,
                         const double ang[3]);

/* The unit quaternion of the same rotation, the product (in the order of
 * the matrix product) of cos(t/2) + sin(t/2) e for each axis e: e.g.
 * moving zyx gives q_z(psi) q_y(theta) q_x(phi) = q3 q2 q1 (Theorem
 * 23.17(i)). Not canonicalised (continuous in the angles, (23.38)).
 * fk_quat_to_mat3 of it equals fk_euler_to_mat3 to ~8 eps. Error ~3 eps
 * per component. Invalid seq/frame or non-finite angle: all-NaN. */
fk_quat fk_euler_to_quat(fk_euler_seq seq, fk_euler_frame frame,
                         const double ang[3]);

/* Decompose the rotation R into angles in the ranges above, writing them
 * to ang[3]. Returns 1 at gimbal lock (canonical solution, see above), 0
 * otherwise, and -1 (ang all NaN) if seq/frame is invalid or R has a NaN
 * or infinite entry.
 * Method, for moving "fmc": gamma is the angle that rotates row f of R,
 * about c, onto the plane where row f of R_f R_m lies (atan2 of two
 * entries; gamma = 0 at lock); beta = atan2 of two entries of row f of
 * R R_c(-gamma); alpha = atan2 of the 2x2 block of
 * M = R R_c(-gamma) R_m(-beta), using both columns. Each step uses the
 * previous angles as computed, so errors do not accumulate in the
 * reconstruction. Fixed "fmc" is the moving decomposition of R^T with the
 * same sequence, negated (then brought back into range), so that at lock
 * it is again the third angle that is 0.
 * Domain: R a rotation. For R within delta of SO(3) the reconstruction is
 * within ~delta of R; for R far from SO(3) the angles are finite but
 * meaningless (check fk_so3_residual first, as the CLI does). */
int fk_euler_from_mat3(fk_euler_seq seq, fk_euler_frame frame, fk_mat3 R,
                       double ang[3]);

/* The same for R[q] (any nonzero q: q / |q| is used), via fk_quat_to_mat3
 * (so lock detection sees entries with ~4 eps error, within the
 * tolerance's allowance). q = 0 or non-finite: returns -1, ang all NaN. */
int fk_euler_from_quat(fk_euler_seq seq, fk_euler_frame frame, fk_quat q,
                       double ang[3]);

/* The rank of the Jacobian of sigma: (alpha, beta, gamma) -> R in R^9 at
 * ang (the chapter's claim after (23.42): sigma(psi, pi/2, phi) is a curve,
 * not a surface). The 9x3 Jacobian is taken by central differences with
 * step h = 2^-17 ~ 7.6e-6 ~ eps^(1/3) (truncation h^2/6 |R'''| ~ 1e-11,
 * rounding ~6 eps / h ~ 2e-11: total ~3e-11 per entry); its singular
 * values (one-sided Jacobi, accurate to ~eps relative to the largest) are
 * written in decreasing order to sv (may be NULL). Exactly, the Gram
 * matrix J^T J is 2 W^T W, W = the three rotation axes in space, so the
 * singular values are sqrt(2) times those of W, det(J^T J) = 8 cos^2(beta)
 * (Tait-Bryan) or 8 sin^2(beta) (proper), and the largest is between
 * sqrt(2) and sqrt(6). Rank = the number of singular values >
 * 1e-8 * sv[0]: 1e-8 is ~300 times the difference error above and far
 * below what a real Euler rig can resolve, so rank 2 is reported exactly
 * when |cos beta| (resp. |sin beta|) <~ 1e-8. Returns -1 (sv NaN) for an
 * invalid seq/frame or non-finite angles. */
int fk_euler_jacobian_rank(fk_euler_seq seq, fk_euler_frame frame,
                           const double ang[3], double sv[3]);

/* Theorem 23.17(i): for q != 0, unit quaternions f[0] = q1 in U_i,
 * f[1] = q2 in U_j, f[2] = q3 in U_k (U_v = {a + b v : a^2 + b^2 = 1},
 * (23.41)) with q3 q2 q1 = q / |q| (exactly the sign of q, not only the
 * rotation: q1 is negated if needed). This is the moving "zyx"
 * decomposition of R[q] in quaternion form: q3 = q_z(psi), q2 = q_y(theta),
 * q1 = q_x(phi). Returns the lock flag of fk_euler_from_quat (at lock the
 * factorisation is not unique and q1 = +-1); -1 with all-NaN factors for
 * q = 0 or non-finite q. |q3 q2 q1 - q/|q|| <= ~1e-15. */
int fk_euler_factor_kji(fk_quat q, fk_quat f[3]);

/* Theorem 23.17(ii): p[0] = p1 in U_i, p[1] = p2 in U_j, p[2] = p3 in U_i
 * with p3 p2 p1 = q / |q| (the moving "xyx" decomposition). Returns and
 * edge cases as fk_euler_factor_kji. */
int fk_euler_factor_iji(fk_quat q, fk_quat p[3]);

/* Exercise 8: a unit q = a + bi + cj + dk is q1 q2 with q1 in U_i, q2 in
 * U_j iff ad - bc = 0 (since (x + yi)(z + wj) = xz + yz i + xw j + yw k).
 * Returns the defect (ad - bc) / |q|^2 (in [-1/2, 1/2]; 0 iff q/|q|
 * factors) and writes to f[0] in U_i, f[1] in U_j the factorisation of the
 * rank-one part: (z, w) = the longer of the rows (a, c), (b, d) normalised,
 * (x, y) the projections on it, normalised. When the defect is 0 (to
 * rounding), f[0] f[1] = q / |q| to ~4 eps; otherwise f[0] f[1] is a unit
 * quaternion at distance ~|defect| from q/|q| (a best-effort factor, not a
 * factorisation). f may be NULL. q = 0 or non-finite: returns NaN, f NaN. */
double fk_euler_factor_ij(fk_quat q, fk_quat f[2]);

/* Lemma 23.18: given v = r i + s j + t k, real a, b, c with
 * Im[(a + i)(b + j)(c + k)] = v, by the chapter's route: a is a real root
 * of the quintic
 *   a^5 - r a^4 + 2 a^3 + (st - 2r) a^2 + (t^2 - s^2 + 1) a - r - st = 0
 * (odd degree, so one exists; found by bisection on [-B, B], B = 1 + the
 * Fujiwara root bound, down to adjacent doubles: deterministic, and when
 * there are several real roots it is the one the bisection lands on), then
 * c = (a s + t)/(1 + a^2) and b = a c - s from (23.42). Writes abc[3] and
 * returns the residual max_i |Im[(a + i)(b + j)(c + k)] - v|_i, computed
 * with fk_quat_mul: an a-posteriori error estimate (GSL style), ~1e-15
 * (1 + |v|^2) in practice. Domain: finite v with |v| <= 1e50 (beyond,
 * a^5 may overflow); otherwise returns NaN, abc NaN. */
double fk_euler_solve_im_ijk(fk_vec3 v, double abc[3]);

#ifdef __cplusplus
}
#endif
#endif
