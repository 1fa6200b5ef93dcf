/* frenetkit/chapter/so4.h -- rotations of R^4 = H from pairs of unit quaternions
 * (Lemma 23.19, section 23.7).
 *
 * Index
 *   fk_quat fk_so4_apply(fk_quat q1, fk_quat q2, fk_quat p);
 *   fk_mat4 fk_so4_from_quats(fk_quat q1, fk_quat q2);
 *   int     fk_so4_to_quats(fk_mat4 M, fk_quat *q1, fk_quat *q2);
 *   fk_mat4 fk_mat4_mul(fk_mat4 A, fk_mat4 B);
 *   fk_quat fk_mat4_mulq(fk_mat4 A, fk_quat p);
 *   double  fk_mat4_det(fk_mat4 A);
 *   double  fk_mat4_orth_residual(fk_mat4 A);
 *
 * The map. (23.47) is p -> q1 p conj(q2): the bar over q2 is in the book but
 * is easily lost (it is missing from some text extractions, as are the bars
 * of (23.24)). The bar is what makes the statements that follow the lemma
 * true: (q, q) fixes 1 (q 1 conj(q) = 1), so that it "really maps to SO(3)",
 * and (q1, q2) -> M is a homomorphism U x U -> SO(4),
 * M(q1 r1, q2 r2) = M(q1, q2) M(r1, r2); without the bar, (q, q) sends 1 to
 * q^2, and the second factor reverses products. Its kernel is {(1,1),(-1,-1)}:
 * exactly (q1, q2) and (-q1, -q2) give the same rotation.
 *
 * Coordinates: a quaternion p = a + b i + c j + d k is the column
 * (a, b, c, d) of R^4 (the basis 1, i, j, k), scalar first as in quat.h.
 * fk_mat4 is row-major like fk_mat3.
 *
 * Accuracy: eps = DBL_EPSILON. Each entry of fk_so4_from_quats has absolute
 * error <= ~6 eps (two Hamilton products of unit quaternions, 2 eps each,
 * and the normalisation).
 */
#ifndef FRENETKIT_SO4_H
#define FRENETKIT_SO4_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fk_mat4 { double m[4][4]; } fk_mat4;

/* q1 p conj(q2) / (|q1| |q2|), (23.47): for unit q1, q2 the chapter's map;
 * any nonzero q1, q2 are accepted (normalised first, so |result| = |p| for
 * every nonzero pair). q1 or q2 zero or non-finite: all-NaN. */
fk_quat fk_so4_apply(fk_quat q1, fk_quat q2, fk_quat p);

/* The matrix of p -> fk_so4_apply(q1, q2, p) on (1, i, j, k): column k is
 * the image of the k-th basis quaternion. In SO(4) (orthogonality residual
 * and |det - 1| ~ a few eps). Zero or non-finite q1, q2: all-NaN. */
fk_mat4 fk_so4_from_quats(fk_quat q1, fk_quat q2);

/* The inverse up to sign: unit q1, q2 with fk_so4_from_quats(q1, q2) = M,
 * q1 canonical (fk_quat_canonical); the only other pair is (-q1, -q2).
 * Method: r = M 1 = q1 conj(q2); p -> M(p) conj(r) = q1 p conj(q1) is R[q1]
 * on Im H, so q1 = fk_quat_from_mat3 of that 3x3 block (Shepperd, accurate
 * for every rotation), and q2 = conj(r) q1. Error ~10 eps per component for
 * M in SO(4) to rounding. Returns 1; returns 0 with all-NaN outputs if M
 * has a non-finite entry. If M is far from SO(4) the result is meaningless
 * (check fk_mat4_orth_residual and fk_mat4_det first). Either pointer may
 * be NULL. */
int fk_so4_to_quats(fk_mat4 M, fk_quat *q1, fk_quat *q2);

/* A B (B applied first), and A p with p as the column (a, b, c, d). */
fk_mat4 fk_mat4_mul(fk_mat4 A, fk_mat4 B);
fk_quat fk_mat4_mulq(fk_mat4 A, fk_quat p);

/* det A by Gaussian elimination with partial pivoting; for an orthogonal
 * A the error is ~ a few eps (backward stable, |A| = 1). */
double fk_mat4_det(fk_mat4 A);

/* max_ij |(A^T A - I)_ij|; NaN if any entry is NaN. */
double fk_mat4_orth_residual(fk_mat4 A);

#ifdef __cplusplus
}
#endif
#endif
