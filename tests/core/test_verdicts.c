/* test_verdicts.c -- extremes and verdicts on values with bars
 * (verdicts.h), on small samples whose answers are worked out by hand. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/verdicts.h"

/* Extremes with bars, x and e set by hand:
 *   i      0    1     2    3    4    5
 *   x     1.0  3.0   2.9  2.0  5.0  2.95
 *   e     0.1  0.05  0.2  0.1  4.0  +inf (unverified)
 *   x-e   0.9  2.95  2.7  1.9  1.0   -
 *   x+e   1.1  3.05  3.1  2.1  9.0  +inf
 * max: the largest certain value is sample 1's 3.0 +- 0.05. Sample 4 has
 *   the largest x, but its bar (4.0) exceeds its margin over the others
 *   (5.0 - 3.0): it is left out, and counted with 2 (reaches 3.1) and 5
 *   (unverified): 3 could exceed 3.05, the farthest 5, bound +inf; without
 *   sample 5: 2 of them, the farthest 4, bound 9.0.
 * min: sample 0's 1.0 +- 0.1 (the smallest x + e); only 5 reaches below
 *   0.9; without it decided, bound 0.9. */
static void test_extremes(void) {
  puts("extremes with bars, by hand");
  const double x[6] = {1.0, 3.0, 2.9, 2.0, 5.0, 2.95};
  const double e[6] = {0.1, 0.05, 0.2, 0.1, 4.0, INFINITY};
  const unsigned char skip5[6] = {0, 0, 0, 0, 0, 1};
  fk_extreme m = fk_extreme_max(x, e, 6, NULL);
  CHECK(m.sample == 1 && m.value == 3.0 && m.error == 0.05);
  CHECK(m.bound == INFINITY && m.could_exceed == 3 && m.farthest == 5);
  m = fk_extreme_max(x, e, 6, skip5);
  CHECK(m.sample == 1 && m.bound == 9.0 && m.could_exceed == 2 && m.farthest == 4);
  m = fk_extreme_min(x, e, 6, NULL);
  CHECK(m.sample == 0 && m.value == 1.0 && m.error == 0.1);
  CHECK(m.bound == -INFINITY && m.could_exceed == 1 && m.farthest == 5);
  m = fk_extreme_min(x, e, 6, skip5);
  CHECK(m.sample == 0 && m.bound == 0.9 && m.could_exceed == 0 && m.farthest == 6);
  /* a NaN bar, a NaN value: unverified, as +inf */
  const double xn[3] = {1.0, NAN, 0.5}, en[3] = {NAN, 0.1, 0.1};
  m = fk_extreme_max(xn, en, 3, NULL);
  CHECK(m.sample == 2 && m.value == 0.5 && m.bound == INFINITY && m.could_exceed == 2);
  /* equal values and bars: the first, decided */
  const double x2[2] = {2, 2}, e2[2] = {0.1, 0.1};
  m = fk_extreme_max(x2, e2, 2, NULL);
  CHECK(m.sample == 0 && m.could_exceed == 0 && m.bound == 2.1);
  /* nothing verified: no value, unbounded; nothing at all: no bound */
  m = fk_extreme_max(xn + 1, en + 1, 1, NULL);
  CHECK(m.sample == 1 && isnan(m.value) && m.bound == INFINITY);
  m = fk_extreme_min(x, e, 0, NULL);
  CHECK(m.sample == 0 && isnan(m.value) && isnan(m.bound));
}

/* Verdicts: certain when beyond the limit by more than the bar, possible
 * within it (or unverified), no when on the near side by at least it. */
static void test_verdicts(void) {
  puts("verdicts with bars, by hand");
  CHECK(fk_verdict_beyond(5.2, 0.1, 5, 1) == FK_VERDICT_CERTAIN);
  CHECK(fk_verdict_beyond(5.05, 0.1, 5, 1) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(4.95, 0.1, 5, 1) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(4.8, 0.1, 5, 1) == FK_VERDICT_NO);
  CHECK(fk_verdict_beyond(-1.7, 0.1, -1.5, 0) == FK_VERDICT_CERTAIN);
  CHECK(fk_verdict_beyond(-1.45, 0.1, -1.5, 0) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(-1.2, 0.1, -1.5, 0) == FK_VERDICT_NO);
  /* below 0 (weightless): 0 within its bar is possible, never certain;
   * sample 133 of the coaster's lift (0.838 +- 3.6 g) likewise */
  CHECK(fk_verdict_beyond(0, 1e-9, 0, 0) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(0.838, 3.6, 0, 0) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(-0.2, 0.1, 0, 0) == FK_VERDICT_CERTAIN);
  /* unverified (or a negative bar): never certain, never certainly not */
  CHECK(fk_verdict_beyond(10, INFINITY, 5, 1) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(0, NAN, 5, 1) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(NAN, 0.1, 5, 1) == FK_VERDICT_POSSIBLE);
  CHECK(fk_verdict_beyond(1, -0.1, 5, 1) == FK_VERDICT_POSSIBLE);
}

int main(void) {
  test_extremes();
  test_verdicts();
  return fk_check_failures();
}
