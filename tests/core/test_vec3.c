/* test_vec3.c -- fk_vec3_*: exact small-integer cases, norm without
 * overflow/underflow, the degenerate-unit policy, random identities. */
#include "frenetkit/vec3.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"

#define EPS DBL_EPSILON /* 2^-52, twice the unit roundoff u */

static fk_vec3 rand_vec(double lo, double hi) {
  double x = fk_rng_uniform(lo, hi), y = fk_rng_uniform(lo, hi);
  return fk_vec3_make(x, y, fk_rng_uniform(lo, hi));
}

static void test_exact_ops(void) {
  fk_vec3 a = fk_vec3_make(1, -2, 3), b = fk_vec3_make(4, 5, -6), c;
  c = fk_vec3_add(a, b);
  CHECK(c.x == 5 && c.y == 3 && c.z == -3);
  c = fk_vec3_sub(a, b);
  CHECK(c.x == -3 && c.y == -7 && c.z == 9);
  c = fk_vec3_scale(a, -2);
  CHECK(c.x == -2 && c.y == 4 && c.z == -6);
  c = fk_vec3_neg(a);
  CHECK(c.x == -1 && c.y == 2 && c.z == -3);
  CHECK(fk_vec3_dot(a, b) == 4 - 10 - 18);
  /* (-2)(-6) - 3*5 = -3, 3*4 - 1*(-6) = 18, 1*5 - (-2)*4 = 13 */
  c = fk_vec3_cross(a, b);
  CHECK(c.x == -3 && c.y == 18 && c.z == 13);
  CHECK(fk_vec3_max_abs(b) == 6);
  CHECK(isnan(fk_vec3_max_abs(fk_vec3_make(1, NAN, 2))));
  CHECK(fk_vec3_isfinite(fk_vec3_make(-DBL_MAX, 0, DBL_TRUE_MIN)));
  CHECK(!fk_vec3_isfinite(fk_vec3_make(1, 2, INFINITY)));
  CHECK(!fk_vec3_isfinite(fk_vec3_make(NAN, 2, 3)));
  CHECK(!fk_vec3_isfinite(fk_vec3_make(1, -INFINITY, 3)));
}

/* e1 x e2 = e3 and cyclically: the orientation convention of (23.12). */
static void test_cross_basis(void) {
  fk_vec3 e1 = fk_vec3_make(1, 0, 0), e2 = fk_vec3_make(0, 1, 0),
          e3 = fk_vec3_make(0, 0, 1), c;
  c = fk_vec3_cross(e1, e2);
  CHECK(c.x == 0 && c.y == 0 && c.z == 1);
  c = fk_vec3_cross(e2, e3);
  CHECK(c.x == 1 && c.y == 0 && c.z == 0);
  c = fk_vec3_cross(e3, e1);
  CHECK(c.x == 0 && c.y == 1 && c.z == 0);
  c = fk_vec3_cross(e2, e1);
  CHECK(c.z == -1);
}

static void test_norm(void) {
  /* 3-4-12-13 triangle: every step exact. */
  CHECK(fk_vec3_norm(fk_vec3_make(3, 4, 12)) == 13);
  CHECK(fk_vec3_norm(fk_vec3_make(0, 0, 0)) == 0);
  CHECK(fk_vec3_dist(fk_vec3_make(1, 1, 1), fk_vec3_make(4, 5, 13)) == 13);
  /* (3,4,12) * 2^k is exact for these k, so the norm 13 * 2^k is exact:
   * naive sqrt(x^2+y^2+z^2) would give inf (k = 1000) or 0 (k = -1070, the
   * components are subnormal). */
  CHECK(fk_vec3_norm(fk_vec3_make(0x3p1000, 0x4p1000, 0xCp1000)) ==
        0xDp1000);
  CHECK(fk_vec3_norm(fk_vec3_make(0x3p-1070, 0x4p-1070, 0xCp-1070)) ==
        0xDp-1070);
  CHECK(fk_vec3_norm(fk_vec3_make(-3, 0, 4)) == 5);
  CHECK(isinf(fk_vec3_norm(fk_vec3_make(1, -INFINITY, 0))));
  CHECK(isnan(fk_vec3_norm(fk_vec3_make(INFINITY, NAN, 0))));
  CHECK(isnan(fk_vec3_norm(fk_vec3_make(0, 0, NAN))));
}

/* The degenerate-unit policy: zero, NaN and infinite vectors give flag 0
 * and the zero vector, never an invented direction. */
static void test_unit_degenerate(void) {
  fk_vec3 u = fk_vec3_make(7, 7, 7);
  CHECK(fk_vec3_unit(fk_vec3_make(0, 0, 0), &u) == 0);
  CHECK(u.x == 0 && u.y == 0 && u.z == 0);
  u = fk_vec3_make(7, 7, 7);
  CHECK(fk_vec3_unit(fk_vec3_make(-0.0, 0, -0.0), &u) == 0);
  CHECK(u.x == 0 && u.y == 0 && u.z == 0);
  u = fk_vec3_make(7, 7, 7);
  CHECK(fk_vec3_unit(fk_vec3_make(1, NAN, 0), &u) == 0);
  CHECK(u.x == 0 && u.y == 0 && u.z == 0);
  CHECK(fk_vec3_unit(fk_vec3_make(INFINITY, 0, 0), &u) == 0);
  CHECK(u.x == 0 && u.y == 0 && u.z == 0);
  CHECK(fk_vec3_unit(fk_vec3_make(1, 0, 0), NULL) == 1);
  /* The smallest subnormal still has a direction, and exactly so. */
  CHECK(fk_vec3_unit(fk_vec3_make(0, -0x1p-1074, 0), &u) == 1);
  CHECK(u.x == 0 && u.y == -1 && u.z == 0);
  CHECK(fk_vec3_unit(fk_vec3_make(0x3p-1070, 0, 0x4p-1070), &u) == 1);
  CHECK(u.x == 0.6 && u.y == 0 && u.z == 0.8);
  CHECK(fk_vec3_unit(fk_vec3_make(0x3p1020, 0x4p1020, 0), &u) == 1);
  CHECK(u.x == 0.6 && u.y == 0.8 && u.z == 0);
}

static void test_random_identities(void) {
  int i;
  double worst_unit = 0;
  fk_rng_seed(20240601u);
  for (i = 0; i < 10000; i++) {
    double s = pow(10.0, fk_rng_uniform(-200, 200));
    fk_vec3 a = rand_vec(-1, 1), b = rand_vec(-1, 1), c, u, as;
    double na = fk_vec3_norm(a), nb = fk_vec3_norm(b), dab = fk_vec3_dot(a, b);
    c = fk_vec3_cross(a, b);
    /* a . (a x b) = 0: each component of c has error <= eps|a||b| (two
     * products and a difference, gamma_2 ~ eps), and the dot adds
     * 2 eps |a||c| <= 2 eps |a|^2|b|; in total <= (sqrt(3) + 2) eps
     * |a|^2|b| < 4 eps |a|^2 |b|. */
    CHECK_NEAR(fk_vec3_dot(a, c), 0.0, 4 * EPS * na * na * nb);
    CHECK_NEAR(fk_vec3_dot(b, c), 0.0, 4 * EPS * na * nb * nb);
    /* Lagrange: |a x b|^2 + (a.b)^2 = |a|^2 |b|^2. Each of the three
     * squared quantities carries <= ~3 eps relative error (a norm squared
     * to 2 eps plus the square), and they are <= |a|^2|b|^2, so the
     * difference is <= 8 eps |a|^2 |b|^2. */
    CHECK_NEAR(fk_vec3_dot(c, c) + dab * dab, na * na * nb * nb,
               8 * EPS * na * na * nb * nb);
    /* unit(s a) is |s a|-independent and parallel to a; |u| = 1 to 2 eps
     * (components 2 eps relative, see the header), cross with a is
     * <= (2 + 1) eps |a| per component. */
    as = fk_vec3_scale(a, s);
    CHECK(fk_vec3_unit(as, &u) == 1);
    CHECK_NEAR(fk_vec3_norm(u), 1.0, 2 * EPS);
    if (fabs(fk_vec3_norm(u) - 1) > worst_unit)
      worst_unit = fabs(fk_vec3_norm(u) - 1);
    c = fk_vec3_cross(u, a);
    CHECK_NEAR(fk_vec3_norm(c), 0.0, 4 * EPS * na);
    CHECK(fk_vec3_dot(u, a) > 0);
    /* The norm of s a equals s |a| to 2 eps (norm) + 1 eps (scale) each. */
    CHECK_REL(fk_vec3_norm(as), s * na, 4 * EPS);
  }
  printf("vec3: worst ||unit(v)| - 1| = %.3g (eps = %.3g)\n", worst_unit, EPS);
}

int main(void) {
  test_exact_ops();
  test_cross_basis();
  test_norm();
  test_unit_degenerate();
  test_random_identities();
  return fk_check_failures();
}
