/* frenetkit/chapter/mat3_exp.h -- the exponential (23.8) of an arbitrary real 3x3
 * matrix (not only a skew one: for A[x] use fk_so3_exp, Rodrigues' closed
 * form (23.13), which is faster and more accurate).
 *
 * Index
 *   fk_mat3 fk_mat3_exp(fk_mat3 A);
 *   int     fk_mat3_exp_squarings(fk_mat3 A);
 *
 * Method: scaling and squaring. A is divided by 2^s, s the least with
 * ||A||_inf / 2^s <= 1/2 (an exact scaling), exp of B = A / 2^s is its Taylor
 * series to degree 16, and the result is squared s times. Truncation: the
 * first omitted term is bounded by ||B||^17 / 17! * (1/(1 - ||B||/18)) <=
 * 2^-17 / 3.6e14 * 1.03 ~ 2.1e-20 relative to exp||B|| >= 1/e: far below eps.
 *
 * Accuracy (eps = DBL_EPSILON = 2^-52): the Taylor sum has relative error
 * ~3 eps in norm; each squaring at most doubles the relative error and adds
 * ~3 eps, so the normwise relative error is bounded by ~3 (2^s+1) eps times
 * the condition of exp at A, which for a normal A (or a mildly non-normal
 * one) is ~ ||A||. Measured on 10^5 matrices with entries in [-1, 1]
 * (||A||_inf <= 3, s <= 3): |det exp A / exp tr A - 1| <= 30 eps, entries of
 * exp A[x] against (23.13) within 12 eps for |x| <= pi (tests/core/
 * test_mat3_exp.c).
 * Edge cases: exp 0 = I exactly; a nilpotent A gives its finite series to
 * rounding; A with a NaN or infinite entry gives the all-NaN matrix; exp A
 * overflows to infinities (no error flag) once ||A|| exceeds ~709, and the
 * number of squarings is capped at 1100 (||A|| <= DBL_MAX needs <= 1025).
 */
#ifndef FRENETKIT_MAT3_EXP_H
#define FRENETKIT_MAT3_EXP_H

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* exp A = sum_k A^k / k! (23.8), by scaling and squaring; see above. */
fk_mat3 fk_mat3_exp(fk_mat3 A);

/* The s used by fk_mat3_exp for A (0 if ||A||_inf <= 1/2; -1 for a
 * non-finite A): exposed so that a caller can bound the rounding. */
int fk_mat3_exp_squarings(fk_mat3 A);

#ifdef __cplusplus
}
#endif
#endif
