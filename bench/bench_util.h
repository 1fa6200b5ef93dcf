/* bench_util.h -- the clock and the median the benchmarks share. */
#ifndef FK_BENCH_UTIL_H
#define FK_BENCH_UTIL_H

#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "frenetkit/threads.h"

static inline double bench_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int bench_cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of v[0..n-1] (sorts v). */
static inline double bench_median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, bench_cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The frames' threads as the command line takes them (threads.h):
 * FRENETKIT_THREADS if set, else the online processors. */
static inline void bench_use_threads(void) {
  const char *env = getenv("FRENETKIT_THREADS");
  long t = env ? strtol(env, NULL, 10) : sysconf(_SC_NPROCESSORS_ONLN);
  fk_threads_set(t < 1 ? 1 : t > FK_THREADS_MAX ? FK_THREADS_MAX : (int)t);
}

#endif
