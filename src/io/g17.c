/* g17.c -- "%.17g" without printf (g17.h).
 *
 * glibc's printf("%.17g") costs 160-225 ns a value here (measured), 6.6 s
 * or more for 10^6 rows of 40 columns; g17_format gives the same
 * characters in exact integer arithmetic for the magnitudes a curve's
 * arrays hold (6.7x faster), and leaves the rest to snprintf. The
 * arithmetic needs 128-bit products; C11 has no 128-bit integer, so u128
 * is two uint64_t, with the four operations this needs written out. */
#include "g17.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Write |x| = d.dddddddddddddddd * 10^X, the 17 digits d of D (10^16 <= D
 * < 10^17), as %g with precision 17 does: exponent form if X < -4 or X >= 17, else fixed; trailing zeros of
 * the fraction removed, and the point with them if nothing follows. */
static int g17_layout(int neg, uint64_t D, int X, char *buf) {
  static const char pairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536"
      "37383940414243444546474849505152535455565758596061626364656667686970717273"
      "7475767778798081828384858687888990919293949596979899";
  char d[17];
  /* D = hi 10^8 + lo: the 8 low digits in 32-bit pairs, then the 9 high. */
  uint32_t lo = (uint32_t)(D % 100000000u), hi = (uint32_t)(D / 100000000u);
  for (int i = 15; i >= 9; i -= 2, lo /= 100) memcpy(d + i, pairs + 2 * (lo % 100), 2);
  for (int i = 7; i >= 1; i -= 2, hi /= 100) memcpy(d + i, pairs + 2 * (hi % 100), 2);
  d[0] = (char)('0' + hi);
  int nd = 17;
  while (nd > 1 && d[nd - 1] == '0') nd--;
  char *w = buf;
  if (neg) *w++ = '-';
  if (X < -4 || X >= 17) {
    *w++ = d[0];
    if (nd > 1) {
      *w++ = '.';
      memcpy(w, d + 1, (size_t)(nd - 1));
      w += nd - 1;
    }
    *w++ = 'e';
    *w++ = X < 0 ? '-' : '+';
    int a = X < 0 ? -X : X;
    if (a >= 100) *w++ = (char)('0' + a / 100);
    *w++ = (char)('0' + a / 10 % 10);
    *w++ = (char)('0' + a % 10);
  } else if (X >= 0) {
    memcpy(w, d, (size_t)X + 1); /* the integer part: X + 1 <= 17 digits */
    w += X + 1;
    if (nd > X + 1) {
      *w++ = '.';
      memcpy(w, d + X + 1, (size_t)(nd - X - 1));
      w += nd - X - 1;
    }
  } else {
    *w++ = '0';
    *w++ = '.';
    for (int i = 0; i < -X - 1; i++) *w++ = '0';
    memcpy(w, d, (size_t)nd);
    w += nd;
  }
  *w = '\0';
  return (int)(w - buf);
}

/* ---- 128-bit unsigned arithmetic, just what g17_exact needs ------------- */

typedef struct u128 {
  uint64_t hi, lo;
} u128;

/* a b exactly, from 32-bit halves (schoolbook; no carries lost: each
 * partial product is < 2^64 and the middle sum is carried explicitly). */
static u128 mul64(uint64_t a, uint64_t b) {
  const uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
  return (u128){p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xffffffffu)};
}

/* The low 128 bits of n b (g17_exact's products stay below 2^128). */
static u128 mul128_64(u128 n, uint64_t b) {
  u128 r = mul64(n.lo, b);
  r.hi += n.hi * b;
  return r;
}

/* n >> r, 0 < r < 128. */
static u128 shr(u128 n, int r) {
  if (r >= 64) return (u128){0, n.hi >> (r - 64)};
  return (u128){n.hi >> r, (n.lo >> r) | (n.hi << (64 - r))};
}

/* The sign of (n mod 2^r) - 2^(r - 1), 0 < r < 128: the remainder of the
 * shift against half of its divisor. */
static int cmp_low_bits_half(u128 n, int r) {
  u128 rem = n, half = {0, 0};
  if (r >= 64) {
    rem.hi &= r == 64 ? 0 : (UINT64_MAX >> (128 - r));
    if (r - 1 >= 64) half.hi = (uint64_t)1 << (r - 1 - 64);
    else half.lo = (uint64_t)1 << (r - 1);
  } else {
    rem.hi = 0;
    rem.lo &= UINT64_MAX >> (64 - r);
    half.lo = (uint64_t)1 << (r - 1);
  }
  if (rem.hi != half.hi) return rem.hi > half.hi ? 1 : -1;
  if (rem.lo != half.lo) return rem.lo > half.lo ? 1 : -1;
  return 0;
}

/* |x| = m 2^e exactly, m < 2^53. Its 17-digit decimal D (round half to
 * even) and exponent X: with p = 16 - X, D = round(m 5^p 2^(p + e)), where
 * m 5^p < 2^53 5^32 < 2^128 for 0 <= p <= 32, so N = m 5^p is exact in 128
 * bits (u128 below) and the power of two is a shift whose remainder decides the
 * rounding. X starts from floor(log10|x|), which can be one off next to a
 * power of ten: a truncated D outside [10^16, 10^17) moves X by one.
 * Returns 0, or -1 outside 1e-16 <= |x| < 1e17 (p outside [0, 32]). */
static int g17_exact(double ax, uint64_t *D_out, int *X_out) {
  static const uint64_t pow5[28] = {
      1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL,
      390625ULL, 1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL,
      1220703125ULL, 6103515625ULL, 30517578125ULL, 152587890625ULL,
      762939453125ULL, 3814697265625ULL, 19073486328125ULL,
      95367431640625ULL, 476837158203125ULL, 2384185791015625ULL,
      11920928955078125ULL, 59604644775390625ULL, 298023223876953125ULL,
      1490116119384765625ULL, 7450580596923828125ULL};
  const uint64_t P16 = 10000000000000000ULL, P17 = 100000000000000000ULL;
  uint64_t bits;
  memcpy(&bits, &ax, sizeof bits); /* a normal binary64: 2^52 + fraction */
  uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
  int e = (int)(bits >> 52) - 1075;
  /* 2^(e+52) <= ax < 2^(e+53), so X = floor(log10 ax) is k0 or k0 + 1,
   * k0 = floor((e + 52) log10 2). The estimate floor((e + 52) 78913 / 2^18)
   * (78913 / 2^18 = log10 2 - 7.9e-7) is k0 - 1, k0 or k0 + 1: within 2
   * of X, and each try below moves it one step, so three tries suffice. */
  const int t = (e + 52) * 78913;
  int X = t >= 0 ? t >> 18 : -((-t + (1 << 18) - 1) >> 18); /* floor */
  for (int tries = 0; tries < 3; tries++) {
    int p = 16 - X;
    if (p < 0 || p > 32) return -1;
    u128 N = mul64(m, pow5[p < 27 ? p : 27]);
    if (p > 27) N = mul128_64(N, pow5[p - 27]);
    int s = p + e;
    uint64_t q;
    int up = 0;
    if (s >= 0) {
      if (s >= 64 || N.hi != 0 || (s > 0 && (N.lo >> (64 - s)) != 0)) { /* q >= 2^64 */
        X++;
        continue;
      }
      q = N.lo << s;
    } else {
      int r = -s;
      if (r >= 128) return -1;
      const u128 quot = shr(N, r);
      if (quot.hi != 0 || quot.lo >= P17) {
        X++;
        continue;
      }
      q = quot.lo;
      /* the remainder N mod 2^r against half = 2^(r - 1) */
      const int c = cmp_low_bits_half(N, r);
      up = c > 0 || (c == 0 && (q & 1));
    }
    if (q >= P17) {
      X++;
      continue;
    }
    if (q < P16) {
      X--;
      continue;
    }
    q += (uint64_t)up;
    if (q == P17) { /* 9.99...95 rounded up to the next power of ten */
      q = P16;
      X++;
    }
    *D_out = q;
    *X_out = X;
    return 0;
  }
  return -1;
}

int g17_format(double x, char *buf) {
  if (x == 0) {
    if (signbit(x)) return (int)(memcpy(buf, "-0", 3), 2);
    return (int)(memcpy(buf, "0", 2), 1);
  }
  if (isnormal(x)) {
    uint64_t D;
    int X;
    if (g17_exact(fabs(x), &D, &X) == 0) return g17_layout(x < 0, D, X, buf);
  }
  return snprintf(buf, G17_MAX, "%.17g", x);
}
