/* frenetkit/chapter/su2.h -- complex 2x2 matrices, U(2) and SU(2), and the
 * isomorphism SU(2) = U of Exercises 6 and 7.
 *
 * Index
 *   fk_cplx  fk_cplx_make(double re, double im);
 *   fk_mat2c fk_su2_from_quat(fk_quat q);
 *   fk_quat  fk_su2_to_quat(fk_mat2c A);
 *   fk_mat2c fk_mat2c_mul(fk_mat2c A, fk_mat2c B);
 *   fk_mat2c fk_mat2c_adjoint(fk_mat2c A);
 *   fk_cplx  fk_mat2c_det(fk_mat2c A);
 *   double   fk_mat2c_unitary_residual(fk_mat2c A);
 *   double   fk_su2_residual(fk_mat2c A);
 *
 * The correspondence. q = a + b i + c j + d k = alpha + beta j with
 * alpha = a + b i, beta = c + d i (complex numbers in the plane <1, i>) is
 *   [  alpha        beta     ]   [  a + b i    c + d i ]
 *   [ -conj(beta)  conj(alpha)] = [ -c + d i    a - b i ],
 * the form of Exercise 7 (the text's bars over the second row are lost in
 * some extractions). It is a homomorphism of algebras (i, j, k go to
 * [[i,0],[0,-i]], [[0,1],[-1,0]], [[0,i],[i,0]], which multiply like i, j,
 * k), so M(p q) = M(p) M(q), det M(q) = |q|^2, and U -> SU(2) is a group
 * isomorphism. Exact: only signs and copies.
 *
 * Accuracy: eps = DBL_EPSILON. Products and determinants of complex
 * entries are plain sums: absolute error <= ~4 eps for unit-size entries.
 */
#ifndef FRENETKIT_SU2_H
#define FRENETKIT_SU2_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A complex number as two doubles (no <complex.h> in the interface, so the
 * header also serves C++ and C compilers without complex support). */
typedef struct fk_cplx { double re, im; } fk_cplx;
/* A complex 2x2 matrix, row-major: m[row][col]. */
typedef struct fk_mat2c { fk_cplx m[2][2]; } fk_mat2c;

fk_cplx fk_cplx_make(double re, double im);

/* The matrix above, for any q (unit q gives SU(2); in general
 * det = |q|^2). Exact. */
fk_mat2c fk_su2_from_quat(fk_quat q);

/* Its inverse on matrices of that form: q = (Re A00, Im A00, Re A01,
 * Im A01), read off the first row. Exact. For a matrix not of the form
 * [[alpha, beta], [-conj(beta), conj(alpha)]] the second row is ignored:
 * check fk_su2_residual first. */
fk_quat fk_su2_to_quat(fk_mat2c A);

/* A B; the conjugate transpose A* (written conj(A)^T in Exercise 6);
 * det A = A00 A11 - A01 A10. */
fk_mat2c fk_mat2c_mul(fk_mat2c A, fk_mat2c B);
fk_mat2c fk_mat2c_adjoint(fk_mat2c A);
fk_cplx fk_mat2c_det(fk_mat2c A);

/* max over entries of |(A* A - I)_ij| (modulus): 0 for unitary A up to
 * rounding; NaN if an entry is NaN. */
double fk_mat2c_unitary_residual(fk_mat2c A);

/* How far A is from SU(2): the largest of the unitary residual,
 * |det A - 1| and the form defect max(|A10 + conj(A01)|, |A11 - conj(A00)|)
 * (Exercise 6: unitary with det 1 forces that form). NaN propagates. */
double fk_su2_residual(fk_mat2c A);

#ifdef __cplusplus
}
#endif
#endif
