/* verdicts.c -- extremes and verdicts with bars (verdicts.h). */
#include "frenetkit/verdicts.h"

#include <math.h>

static int verified(double x, double e) { return isfinite(x) && isfinite(e) && e >= 0; }

/* The largest of sgn x (sgn = +-1): see fk_extreme_max. */
static fk_extreme extreme(const double *x, const double *e, size_t n,
                          const unsigned char *skip, double sgn) {
  fk_extreme r = {NAN, NAN, n, NAN, 0, n};
  double best = -INFINITY, reach = -INFINITY;
  size_t considered = 0;
  for (size_t i = 0; i < n; i++) {
    if (skip && skip[i]) continue;
    considered++;
    double y = sgn * x[i];
    if (verified(x[i], e[i]) && (r.sample == n || y - e[i] > best)) {
      best = y - e[i];
      r.sample = i;
    }
    double up = verified(x[i], e[i]) ? y + e[i] : INFINITY;
    reach = up > reach ? up : reach;
  }
  if (considered) r.bound = sgn * reach;
  if (r.sample == n) return r;
  r.value = x[r.sample];
  r.error = e[r.sample];
  const double top = sgn * r.value + r.error;
  double far = top;
  for (size_t i = 0; i < n; i++) {
    if ((skip && skip[i]) || i == r.sample) continue;
    double up = verified(x[i], e[i]) ? sgn * x[i] + e[i] : INFINITY;
    if (up > top) {
      r.could_exceed++;
      if (up > far) {
        far = up;
        r.farthest = i;
      }
    }
  }
  return r;
}

fk_extreme fk_extreme_max(const double *x, const double *e, size_t n,
                          const unsigned char *skip) {
  return extreme(x, e, n, skip, 1.0);
}

fk_extreme fk_extreme_min(const double *x, const double *e, size_t n,
                          const unsigned char *skip) {
  return extreme(x, e, n, skip, -1.0);
}

fk_verdict fk_verdict_beyond(double x, double e, double limit, int above) {
  if (!verified(x, e)) return FK_VERDICT_POSSIBLE;
  const double y = above ? x - limit : limit - x; /* > 0: beyond */
  if (y > e) return FK_VERDICT_CERTAIN;
  if (y <= -e) return FK_VERDICT_NO;
  return FK_VERDICT_POSSIBLE;
}
