/* check.h -- the tiny assertion kit of the unit tests.
 * A test program calls the CHECK macros, then returns fk_check_failures(),
 * so its exit status is its number of failures. Every failure prints the
 * file, line, the values compared and the tolerance. */
#ifndef FK_TEST_CHECK_H
#define FK_TEST_CHECK_H
#include <stddef.h>
#include <stdint.h>

#include "frenetkit/types.h"

int fk_check_failures(void);
void fk_check_fail(const char *file, int line, const char *what);
/* |got - want| <= tol, with a message naming the expression. NaN fails. */
void fk_check_near(const char *file, int line, const char *expr, double got,
                   double want, double tol);
/* |got - want| <= rel * |want| */
void fk_check_rel(const char *file, int line, const char *expr, double got,
                  double want, double rel);

#define CHECK(cond) \
  do { if (!(cond)) fk_check_fail(__FILE__, __LINE__, #cond); } while (0)
#define CHECK_NEAR(got, want, tol) \
  fk_check_near(__FILE__, __LINE__, #got, (got), (want), (tol))
#define CHECK_REL(got, want, rel) \
  fk_check_rel(__FILE__, __LINE__, #got, (got), (want), (rel))

/* The frames of a sampled track (frames.h) with 1 thread and with 2 are the
 * same bits: points, curvature, torsion bars, quaternions, arclength and
 * the degenerate flags (n >= 40000 makes two chunks). CHECKs each. */
struct fk_sample_opts;
void fk_check_threads_agree(const double *t, const fk_vec3 *p, size_t n,
                            const struct fk_sample_opts *o);

/* A reproducible generator (splitmix64) for random tests: the seed is
 * printed by fk_rng_seed so a failure can be replayed. */
void fk_rng_seed(uint64_t seed);
double fk_rng_uniform(double lo, double hi);
/* A unit vector, uniform in direction (rejection from the cube). */
fk_vec3 fk_rng_unit_vec(void);
#endif
