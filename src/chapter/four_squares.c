/* lagrange.c -- integer quaternions and four squares; see
 * frenetkit/chapter/four_squares.h. */
#include "frenetkit/chapter/four_squares.h"

#include <math.h>

/* fk_four_squares_all visits the (a, b, c) allowed by a >= b >= c >= d:
 * a over ~0.5 sqrt(n) values, b over ~0.42 sqrt(n - a^2), c over ~0.29
 * sqrt(rest): ~0.06 n^(3/2) steps at worst, 6e7 for n = 10^6 (well under a
 * second); 10^6 is the bound. */
#define FK_FOUR_SQUARES_ALL_MAX 1000000LL
#define FK_ISQRT_MAX 4611686018427387904LL /* 2^62 */

fk_iquat fk_iquat_make(long long a, long long b, long long c, long long d) {
  fk_iquat q;
  q.a = a; q.b = b; q.c = c; q.d = d;
  return q;
}

fk_iquat fk_iquat_mul(fk_iquat p, fk_iquat q) {
  /* (23.21) with (a1..d1) = p, (a2..d2) = q. */
  return fk_iquat_make(p.a * q.a - p.b * q.b - p.c * q.c - p.d * q.d,
                       q.a * p.b + p.a * q.b - q.c * p.d + p.c * q.d,
                       q.a * p.c + p.a * q.c + q.b * p.d - p.b * q.d,
                       -q.b * p.c + p.b * q.c + q.a * p.d + p.a * q.d);
}

fk_iquat fk_iquat_conj(fk_iquat q) { return fk_iquat_make(q.a, -q.b, -q.c, -q.d); }

long long fk_iquat_norm2(fk_iquat q) {
  return q.a * q.a + q.b * q.b + q.c * q.c + q.d * q.d;
}

long long fk_isqrt(long long n) {
  long long r;
  if (n < 0 || n > FK_ISQRT_MAX) return -1;
  /* sqrt of the nearest double is within 1 of the true root for n < 2^62;
   * fix it up with exact comparisons (r <= 2^31, so r*r cannot overflow). */
  r = (long long)sqrt((double)n);
  while (r > 0 && r * r > n) r--;
  while ((r + 1) * (r + 1) <= n) r++;
  return r;
}

/* d with d^2 = m, d <= c, or -1. */
static long long square_le(long long m, long long c) {
  long long d = fk_isqrt(m);
  return (d * d == m && d <= c) ? d : -1;
}

/* The representations n = a^2 + b^2 + c^2 + d^2 with a >= b >= c >= d >= 0,
 * in decreasing a, b, c: the first min(count, max) go to out; the search
 * ends after `stop` of them. a >= b >= c >= d forces a^2 >= n/4,
 * b^2 >= (n - a^2)/3, c^2 >= rest/2. Returns the number found. */
static size_t search(long long n, long long (*out)[4], size_t max, size_t stop) {
  long long a, b, c, d, ra, rb, rc;
  size_t count = 0;
  for (a = fk_isqrt(n); a >= 0 && 4 * a * a >= n; a--) {
    ra = n - a * a;
    for (b = fk_isqrt(ra) < a ? fk_isqrt(ra) : a; b >= 0 && 3 * b * b >= ra; b--) {
      rb = ra - b * b;
      for (c = fk_isqrt(rb) < b ? fk_isqrt(rb) : b; c >= 0 && 2 * c * c >= rb; c--) {
        rc = rb - c * c;
        d = square_le(rc, c);
        if (d < 0) continue;
        if (count < max) {
          out[count][0] = a; out[count][1] = b;
          out[count][2] = c; out[count][3] = d;
        }
        if (++count == stop) return count;
      }
    }
  }
  return count;
}

int fk_four_squares(long long n, long long out[4]) {
  if (n < 0 || n > FK_FOUR_SQUARES_MAX) return 0;
  /* 0 is unreachable for n in the domain (Theorem 23.9) */
  return search(n, (long long (*)[4])out, 1, 1) == 1;
}

size_t fk_four_squares_all(long long n, long long (*out)[4], size_t max) {
  if (n < 0 || n > FK_FOUR_SQUARES_ALL_MAX) return 0;
  return search(n, out, max, (size_t)-1);
}
