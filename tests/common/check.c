#include "check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "frenetkit/frames.h"
#include "frenetkit/threads.h"

#include "frenetkit/vec3.h"

static int failures;
static uint64_t rng_state;

int fk_check_failures(void) {
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures;
}

void fk_check_fail(const char *file, int line, const char *what) {
  fprintf(stderr, "%s:%d: FAIL %s\n", file, line, what);
  failures++;
}

void fk_check_near(const char *file, int line, const char *expr, double got,
                   double want, double tol) {
  if (fabs(got - want) <= tol) return; /* false for NaN */
  fprintf(stderr, "%s:%d: FAIL %s = %.17g, want %.17g (|diff| %.3g > tol %.3g)\n",
          file, line, expr, got, want, fabs(got - want), tol);
  failures++;
}

void fk_check_rel(const char *file, int line, const char *expr, double got,
                  double want, double rel) {
  fk_check_near(file, line, expr, got, want, rel * fabs(want));
}

void fk_rng_seed(uint64_t seed) {
  rng_state = seed;
  printf("random seed %llu\n", (unsigned long long)seed);
}

static uint64_t splitmix64(void) {
  uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double fk_rng_uniform(double lo, double hi) {
  return lo + (hi - lo) * (double)(splitmix64() >> 11) * 0x1.0p-53;
}

fk_vec3 fk_rng_unit_vec(void) {
  fk_vec3 v, u;
  do v = fk_vec3_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
  while (!(fk_vec3_norm(v) > 0.1 && fk_vec3_norm(v) <= 1));
  (void)fk_vec3_unit(v, &u);
  return u;
}

void fk_check_threads_agree(const double *t, const fk_vec3 *p, size_t n,
                            const struct fk_sample_opts *o) {
  fk_frames a, b;
  fk_threads_set(1);
  CHECK(fk_frames_from_samples(t, p, n, o, &a, NULL) == FK_OK);
  fk_threads_set(2);
  CHECK(fk_frames_from_samples(t, p, n, o, &b, NULL) == FK_OK);
  fk_threads_set(1);
  const size_t m = a.n < b.n ? a.n : b.n;
  CHECK(a.n == b.n);
  CHECK(memcmp(a.point, b.point, m * sizeof *a.point) == 0);
  CHECK(memcmp(a.curvature, b.curvature, m * sizeof *a.curvature) == 0);
  CHECK(memcmp(a.torsion_error, b.torsion_error, m * sizeof *a.torsion_error) == 0);
  CHECK(memcmp(a.quaternion, b.quaternion, m * sizeof *a.quaternion) == 0);
  CHECK(memcmp(a.arclength, b.arclength, m * sizeof *a.arclength) == 0);
  CHECK(memcmp(a.degenerate, b.degenerate, m) == 0);
  fk_frames_free(&a);
  fk_frames_free(&b);
}
