/* frenetkit/chapter/four_squares.h -- integer quaternions and Lagrange's four-square
 * theorem (Theorem 23.9), in exact integer arithmetic.
 *
 * Index
 *   fk_iquat  fk_iquat_make(long long a, long long b, long long c, long long d);
 *   fk_iquat  fk_iquat_mul(fk_iquat p, fk_iquat q);
 *   fk_iquat  fk_iquat_conj(fk_iquat q);
 *   long long fk_iquat_norm2(fk_iquat q);
 *   long long fk_isqrt(long long n);
 *   int       fk_four_squares(long long n, long long out[4]);
 *   size_t    fk_four_squares_all(long long n, long long (*out)[4], size_t max);
 *
 * ======================================================================
 *  STORAGE: fk_iquat {a, b, c, d} is a + b i + c j + d k, SCALAR FIRST,
 *  as fk_quat (quat.h).
 * ======================================================================
 * Everything is exact: no floating point. Domains are stated so that no
 * intermediate overflows a 64-bit long long (C11 guarantees >= 64 bits).
 */
#ifndef FRENETKIT_LAGRANGE_H
#define FRENETKIT_LAGRANGE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fk_iquat { long long a, b, c, d; } fk_iquat;

/* fk_four_squares accepts 0 <= n <= FK_FOUR_SQUARES_MAX = 10^12: the search
 * starts at a = isqrt(n), where n - a^2 <= 2 sqrt(n), so the b and c loops
 * are ~10^3 long and a needs only a few values (most integers are sums of
 * three squares). */
#define FK_FOUR_SQUARES_MAX 1000000000000LL

/* a + b i + c j + d k. */
fk_iquat fk_iquat_make(long long a, long long b, long long c, long long d);

/* The Hamilton product p q, written out as in (23.21). Exact when every
 * component of p and q is at most 2^30 in absolute value (each of the four
 * products per component is then < 2^60, their sum < 2^62); larger inputs
 * overflow (undefined behaviour in C: the caller must stay in the domain). */
fk_iquat fk_iquat_mul(fk_iquat p, fk_iquat q);

/* a - b i - c j - d k (Definition 23.7(ii)). */
fk_iquat fk_iquat_conj(fk_iquat q);

/* |q|^2 = a^2 + b^2 + c^2 + d^2, exact for components up to 2^30. By
 * (23.21), norm2(p q) = norm2(p) norm2(q): both sides are exact for
 * components of p and q up to 2^14 (those of p q are then below 2^30, and
 * every square sum below 2^62). Regression: components up to 2^15 made
 * norm2(p q) overflow (found by UBSan in verify's (23.21)). */
long long fk_iquat_norm2(fk_iquat q);

/* floor(sqrt(n)) exactly, for 0 <= n <= 2^62 (a double estimate corrected
 * by integer comparisons); -1 for n < 0. */
long long fk_isqrt(long long n);

/* One representation n = a^2 + b^2 + c^2 + d^2 with a >= b >= c >= d >= 0
 * (Theorem 23.9, (23.22)): the lexicographically largest (a as large as
 * possible, then b, then c). Returns 1 and writes out[0..3] = a, b, c, d;
 * n = 0 gives (0, 0, 0, 0). Returns 0 (out untouched) when n < 0 or
 * n > FK_FOUR_SQUARES_MAX -- never because no representation exists:
 * Lagrange's theorem says one always does, and a return of 0 for n in the
 * domain would be a counterexample (tests/chapter/test_four_squares.c checks every
 * n <= 10^5). */
int fk_four_squares(long long n, long long out[4]);

/* All representations n = a^2 + b^2 + c^2 + d^2 with a >= b >= c >= d >= 0,
 * in decreasing lexicographic order: the first min(count, max) go to out
 * (out may be NULL when max = 0), and the count is returned. For n = 100:
 * (10,0,0,0), (9,3,3,1), (8,6,0,0), (8,4,4,2), (7,7,1,1), (7,5,5,1),
 * (5,5,5,5) -- the seven of section 23.2. Domain 0 <= n <= 10^6 (the
 * search is O(n^(3/2)), ~6e7 steps at 10^6); outside it returns 0. */
size_t fk_four_squares_all(long long n, long long (*out)[4], size_t max);

#ifdef __cplusplus
}
#endif
#endif
