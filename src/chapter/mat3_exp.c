/* mat3_exp.c -- exp of a general 3x3 matrix; see frenetkit/chapter/mat3_exp.h. */
#include "frenetkit/chapter/mat3_exp.h"

#include <math.h>

#include "frenetkit/mat3.h"

/* Taylor degree: with ||B|| <= 1/2 the tail after degree 16 is ~2e-20
 * relative (header), 1e4 times below eps. */
#define FK_EXP_TAYLOR_DEGREE 16
/* ||A||_inf / 2^s <= 1/2: the radius where degree 16 is more than enough. */
#define FK_EXP_SCALED_NORM 0.5
/* No finite double needs more than 1025 halvings to reach 1/2. */
#define FK_EXP_MAX_SQUARINGS 1100

static double norm_inf(fk_mat3 A) { /* max row sum; NaN propagates */
  double best = 0.0;
  int i;
  for (i = 0; i < 3; i++) {
    double r = fabs(A.m[i][0]) + fabs(A.m[i][1]) + fabs(A.m[i][2]);
    if (r > best || isnan(r)) best = r;
  }
  return best;
}

int fk_mat3_exp_squarings(fk_mat3 A) {
  double n = norm_inf(A);
  int s = 0;
  if (!isfinite(n)) return -1;
  while (n > FK_EXP_SCALED_NORM && s < FK_EXP_MAX_SQUARINGS) {
    n *= 0.5; /* exact */
    s++;
  }
  return s;
}

fk_mat3 fk_mat3_exp(fk_mat3 A) {
  int s = fk_mat3_exp_squarings(A), k;
  fk_mat3 B, E, term;
  if (s < 0) {
    int i, j;
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) E.m[i][j] = NAN;
    return E;
  }
  B = fk_mat3_scale(A, ldexp(1.0, -s)); /* exact: a power of two */
  /* Horner form I + B (I + B/2 (I + B/3 (... (I + B/16)))), which sums the
   * small terms first. */
  E = fk_mat3_identity();
  for (k = FK_EXP_TAYLOR_DEGREE; k >= 1; k--) {
    term = fk_mat3_scale(fk_mat3_mul(B, E), 1.0 / (double)k);
    E = fk_mat3_add(fk_mat3_identity(), term);
  }
  for (k = 0; k < s; k++) E = fk_mat3_mul(E, E);
  return E;
}
