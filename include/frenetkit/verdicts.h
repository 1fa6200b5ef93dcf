/* frenetkit/verdicts.h -- claims about sampled values that carry error
 * bars, only as far as the bars allow: the extremes a set of samples
 * certainly reaches, and whether a value lies beyond a limit.
 *
 *   fk_extreme fk_extreme_max(const double *x, const double *e, size_t n,
 *                             const unsigned char *skip);
 *   fk_extreme fk_extreme_min(...same...);
 *   fk_verdict fk_verdict_beyond(double x, double e, double limit, int above);
 *
 * A sample is verified when its value x and its bar e are finite and
 * e >= 0; an unverified one (e = +inf or NaN, as the frames give where they
 * cannot vouch for a sample) is never an extreme and never a certain
 * verdict, only a possible one.
 */
#ifndef FRENETKIT_VERDICTS_H
#define FRENETKIT_VERDICTS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The most extreme of x[i], i < n, skip[i] == 0 (skip may be NULL), with
 * bars e[i], in the sense that can be vouched for. For the largest:
 *   sample = the verified i with the largest x - e (the first if several):
 *     its value is certainly attained to within its own bar;
 *   value, error = x[sample], e[sample];
 *   bound = the largest x + e over all samples considered (+inf if any is
 *     unverified): the true maximum over the samples lies in
 *     [value - error, bound] whenever the bars are honest;
 *   could_exceed = the samples with x + e > value + error (unverified ones
 *     included): those whose bars let them exceed the reported extreme by
 *     more than its own bar, e.g. a sample with a larger x whose bar is
 *     larger than its margin over the others; farthest = the one reaching
 *     highest (the first if several), n if none.
 * The extreme is decided (the true maximum within value +- error) when
 * could_exceed == 0. fk_extreme_min is the same with the signs reversed
 * (smallest x + e; bound the smallest x - e, -inf if any is unverified).
 * With no verified sample: value = error = NaN, sample = n, bound = +-inf
 * (NaN if no sample is considered at all). */
typedef struct fk_extreme {
  double value, error;
  size_t sample;
  double bound;
  size_t could_exceed;
  size_t farthest;
} fk_extreme;

fk_extreme fk_extreme_max(const double *x, const double *e, size_t n,
                          const unsigned char *skip);
fk_extreme fk_extreme_min(const double *x, const double *e, size_t n,
                          const unsigned char *skip);

/* Whether x, with bar e, lies beyond a limit: above it (above = 1) or
 * below it (above = 0). FK_VERDICT_CERTAIN when beyond by more than the
 * bar (x - e > limit; below: x + e < limit), FK_VERDICT_NO when on the
 * near side by at least the bar (x + e <= limit; below: x - e >= limit),
 * else FK_VERDICT_POSSIBLE (within its bar of the limit, or unverified). */
typedef enum fk_verdict {
  FK_VERDICT_NO = 0,
  FK_VERDICT_POSSIBLE = 1,
  FK_VERDICT_CERTAIN = 2
} fk_verdict;

fk_verdict fk_verdict_beyond(double x, double e, double limit, int above);

#ifdef __cplusplus
}
#endif

#endif
