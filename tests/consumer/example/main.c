/* A program outside the project, built against an installed frenetkit.
 *
 * Closed form: i j = k (Hamilton), and k = cos(pi/2) + sin(pi/2) z is the
 * rotation by pi about z, whose matrix is diag(-1, -1, 1). All inputs and
 * results are small integers, so any correct evaluation is exact; the
 * tolerance only allows for an implementation that divides by |q|^2 = 1.
 * Exit status: the number of mismatches.
 */
#include <frenetkit/types.h>
#include <frenetkit/quat.h>

#include <float.h>
#include <math.h>
#include <stdio.h>

/* Four ulps of 1: a few roundings in entries of size 1. */
static const double TOL = 4 * DBL_EPSILON;

static int check(const char *what, double got, double want)
{
  if (fabs(got - want) <= TOL) return 0;
  fprintf(stderr, "consumer: %s = %.17g, expected %.17g\n", what, got, want);
  return 1;
}

int main(void)
{
  const fk_quat i = {0, 1, 0, 0}, j = {0, 0, 1, 0};
  const fk_quat k = fk_quat_mul(i, j);
  const fk_mat3 r = fk_quat_to_mat3(k);
  static const double want[3][3] = {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  char name[16];
  int fails = 0;

  fails += check("(ij).a", k.a, 0);
  fails += check("(ij).b", k.b, 0);
  fails += check("(ij).c", k.c, 0);
  fails += check("(ij).d", k.d, 1);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      snprintf(name, sizeof name, "R(k)[%d][%d]", row, col);
      fails += check(name, r.m[row][col], want[row][col]);
    }
  printf("consumer: %d failures\n", fails);
  return fails;
}
