#include "frenetkit/fornberg.h"

#include <math.h>
#include <string.h>

int fk_fornberg_table(double x0, const double *x, int n, int mmax, fk_fornberg_row *c, int snap,
                      fk_fornberg_row *s) {
  if (n < 1 || n > FK_FORNBERG_MAX_POINTS || mmax < 0 || mmax > FK_FORNBERG_MAX_DERIV) return -1;
  /* c[j][k]: weight of node j for derivative k, built up node by node
   * (Fornberg 1988, Table 1, with the memory layout of his 1998 SIAM note). */
  memset(c, 0, (size_t)n * sizeof *c);
  double c1 = 1.0, c4 = x[0] - x0;
  int scaled = 1;
  c[0][0] = 1.0;
  if (snap == 0 && s) memcpy(s, c, sizeof *c);
  for (int i = 1; i < n; i++) {
    int mn = i < mmax ? i : mmax;
    double c2 = 1.0, c5 = c4;
    c4 = x[i] - x0;
    for (int j = 0; j < i; j++) {
      double c3 = x[i] - x[j];
      if (c3 == 0.0) return -1;
      c2 *= c3;
      if (j == i - 1) {
        for (int k = mn; k >= 1; k--)
          c[i][k] = c1 * (k * c[i - 1][k - 1] - c5 * c[i - 1][k]) / c2;
        c[i][0] = -c1 * c5 * c[i - 1][0] / c2;
      }
      for (int k = mn; k >= 1; k--)
        c[j][k] = (c4 * c[j][k] - k * c[j][k - 1]) / c3;
      c[j][0] = c4 * c[j][0] / c3;
    }
    c1 = c2;
    scaled = scaled && isnormal(c1); /* else spacings far from 1: the weights lose accuracy */
    if (i == snap && s) memcpy(s, c, (size_t)(i + 1) * sizeof *c);
  }
  for (int j = 0; j < n; j++)
    for (int k = 0; k <= mmax; k++)
      if (!isfinite(c[j][k])) return 1;
  return scaled ? 0 : 1;
}

int fk_fornberg_weights(double x0, const double *x, int n, int m, double *w) {
  if (n < m + 1 || n > FK_FORNBERG_MAX_POINTS || m < 0 || m > FK_FORNBERG_MAX_DERIV)
    return -1;
  fk_fornberg_row c[FK_FORNBERG_MAX_POINTS];
  /* 1 (products of the spacings out of range) still gives the weights, as
   * they are: the caller's bars judge them */
  if (fk_fornberg_table(x0, x, n, m, c, -1, NULL) < 0) return -1;
  for (int j = 0; j < n; j++) w[j] = c[j][m];
  return 0;
}

int fk_central_weights(int deriv, int half_width, double *w) {
  double x[FK_FORNBERG_MAX_POINTS];
  int n = 2 * half_width + 1;
  if (half_width < 0 || n > FK_FORNBERG_MAX_POINTS) return -1;
  for (int j = 0; j < n; j++) x[j] = (double)(j - half_width);
  int rc = fk_fornberg_weights(0.0, x, n, deriv, w);
  if (rc == 0) {
    /* Exact symmetry: odd derivatives have w[-j] = -w[j] and a zero centre,
     * even ones w[-j] = w[j]; impose it so the stencils cancel exactly. */
    double sgn = (deriv % 2) ? -1.0 : 1.0;
    for (int j = 1; j <= half_width; j++) {
      double avg = 0.5 * (w[half_width + j] + sgn * w[half_width - j]);
      w[half_width + j] = avg;
      w[half_width - j] = sgn * avg;
    }
    if (deriv % 2) w[half_width] = 0.0;
  }
  return rc;
}
