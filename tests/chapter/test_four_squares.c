/* test_lagrange.c -- exact integer quaternions and Theorem 23.9: every
 * n <= 10^5 is a sum of four squares, the seven representations of 100
 * (section 23.2), the factorisation (1+i+j+k)(3-4j) = 7+7i-j-k, the norm
 * identity (23.21), isqrt at the edges, and the domain refusals. */
#include "frenetkit/chapter/four_squares.h"

#include <stdio.h>

#include "check.h"

static long long rint_(long long lo, long long hi) {
  return lo + (long long)fk_rng_uniform(0.0, (double)(hi - lo + 1));
}

int main(void) {
  long long n, r[4], all[16][4];
  int k;
  fk_rng_seed(239);

  for (n = 0; n <= 100000; n++) {
    if (!fk_four_squares(n, r)) {
      CHECK(!"no representation");
      printf("n = %lld\n", n);
      break;
    }
    CHECK(r[0] >= r[1] && r[1] >= r[2] && r[2] >= r[3] && r[3] >= 0);
    CHECK(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3] == n);
  }
  CHECK(fk_four_squares(FK_FOUR_SQUARES_MAX, r) == 1);
  CHECK(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3] == FK_FOUR_SQUARES_MAX);
  CHECK(fk_four_squares(FK_FOUR_SQUARES_MAX - 1, r) == 1);
  CHECK(fk_four_squares(-1, r) == 0);
  CHECK(fk_four_squares(FK_FOUR_SQUARES_MAX + 1, r) == 0);
  CHECK(fk_four_squares(7, r) == 1 && r[0] == 2 && r[1] == 1 && r[2] == 1 && r[3] == 1);

  {
    static const long long want[7][4] = {{10, 0, 0, 0}, {9, 3, 3, 1}, {8, 6, 0, 0},
                                         {8, 4, 4, 2},  {7, 7, 1, 1}, {7, 5, 5, 1},
                                         {5, 5, 5, 5}};
    size_t cnt = fk_four_squares_all(100, all, 16), i;
    CHECK(cnt == 7);
    for (i = 0; i < 7 && i < cnt; i++)
      CHECK(all[i][0] == want[i][0] && all[i][1] == want[i][1] &&
            all[i][2] == want[i][2] && all[i][3] == want[i][3]);
    CHECK(fk_four_squares_all(100, NULL, 0) == 7); /* counting only */
    CHECK(fk_four_squares_all(0, all, 16) == 1 && all[0][0] == 0);
    CHECK(fk_four_squares_all(1000001, all, 16) == 0);
    CHECK(fk_four_squares_all(1000000, NULL, 0) > 0);
  }

  {
    fk_iquat p = fk_iquat_make(1, 1, 1, 1), q = fk_iquat_make(3, 0, -4, 0);
    fk_iquat pq = fk_iquat_mul(p, q);
    CHECK(pq.a == 7 && pq.b == 7 && pq.c == -1 && pq.d == -1);
    CHECK(fk_iquat_norm2(pq) == 100);
    /* i j = k, j i = -k, i^2 = -1 */
    fk_iquat i = fk_iquat_make(0, 1, 0, 0), j = fk_iquat_make(0, 0, 1, 0);
    CHECK(fk_iquat_mul(i, j).d == 1 && fk_iquat_mul(j, i).d == -1);
    CHECK(fk_iquat_mul(i, i).a == -1);
    CHECK(fk_iquat_conj(p).b == -1 && fk_iquat_conj(p).a == 1);
  }

  for (k = 0; k < 100000; k++) { /* (23.21), components up to 2^14 (chapter/four_squares.h) */
    fk_iquat p = fk_iquat_make(rint_(-16384, 16384), rint_(-16384, 16384),
                               rint_(-16384, 16384), rint_(-16384, 16384));
    fk_iquat q = fk_iquat_make(rint_(-16384, 16384), rint_(-16384, 16384),
                               rint_(-16384, 16384), rint_(-16384, 16384));
    CHECK(fk_iquat_norm2(fk_iquat_mul(p, q)) == fk_iquat_norm2(p) * fk_iquat_norm2(q));
  }

  CHECK(fk_isqrt(0) == 0 && fk_isqrt(1) == 1 && fk_isqrt(3) == 1 && fk_isqrt(4) == 2);
  CHECK(fk_isqrt(-5) == -1);
  CHECK(fk_isqrt(4611686018427387904LL) == 2147483648LL);
  CHECK(fk_isqrt(4611686014132420608LL) == 2147483646LL); /* (2^31-1)^2 - 1 */
  CHECK(fk_isqrt(4611686014132420609LL) == 2147483647LL); /* (2^31-1)^2 */
  return fk_check_failures();
}
