/* exact_stencils.h -- the central finite-difference weights of derivatives
 * 1, 2, 3 on the unit-spaced nodes -r..r, r = 1..6, as exact rationals: an
 * independent truth for fornberg.c (tests/core/test_fornberg.c) and for the
 * noise gains of diff.c (tests/core/test_diff_noise.c).
 *
 * Derivation: w_j is the unique solution of the moment conditions
 * sum_j w_j j^k = m! [k = m], k = 0..2r (exactness on polynomials of degree
 * <= 2r), solved in rational arithmetic (sympy's finite_diff_weights; the
 * r <= 4 rows agree with Fornberg 1988, Table 1). test_fornberg checks that
 * the table as typed satisfies those conditions, so a typo cannot hide.
 *
 * Only j = 0..r is stored: w_{-j} = (-1)^m w_j (odd derivatives are odd in
 * j, even ones even). Each N.0 / D has N and D exact in double, so the
 * quotient is the rational rounded once (half an ulp). */
#ifndef FK_TEST_EXACT_STENCILS_H
#define FK_TEST_EXACT_STENCILS_H

#define FK_EXACT_MAX_R 6

typedef struct fk_exact_stencil {
  int deriv, half_width;
  double w[FK_EXACT_MAX_R + 1]; /* w[j] for node j = 0..r */
} fk_exact_stencil;

static const fk_exact_stencil fk_exact_stencils[] = {
    {1, 1, {0.0, 1.0 / 2}},
    {1, 2, {0.0, 2.0 / 3, -1.0 / 12}},
    {1, 3, {0.0, 3.0 / 4, -3.0 / 20, 1.0 / 60}},
    {1, 4, {0.0, 4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280}},
    {1, 5, {0.0, 5.0 / 6, -5.0 / 21, 5.0 / 84, -5.0 / 504, 1.0 / 1260}},
    {1, 6, {0.0, 6.0 / 7, -15.0 / 56, 5.0 / 63, -1.0 / 56, 1.0 / 385, -1.0 / 5544}},
    {2, 1, {-2.0, 1.0}},
    {2, 2, {-5.0 / 2, 4.0 / 3, -1.0 / 12}},
    {2, 3, {-49.0 / 18, 3.0 / 2, -3.0 / 20, 1.0 / 90}},
    {2, 4, {-205.0 / 72, 8.0 / 5, -1.0 / 5, 8.0 / 315, -1.0 / 560}},
    {2, 5, {-5269.0 / 1800, 5.0 / 3, -5.0 / 21, 5.0 / 126, -5.0 / 1008, 1.0 / 3150}},
    {2, 6, {-5369.0 / 1800, 12.0 / 7, -15.0 / 56, 10.0 / 189, -1.0 / 112, 2.0 / 1925,
            -1.0 / 16632}},
    {3, 2, {0.0, -1.0, 1.0 / 2}},
    {3, 3, {0.0, -13.0 / 8, 1.0, -1.0 / 8}},
    {3, 4, {0.0, -61.0 / 30, 169.0 / 120, -3.0 / 10, 7.0 / 240}},
    {3, 5, {0.0, -1669.0 / 720, 4369.0 / 2520, -541.0 / 1120, 1261.0 / 15120, -41.0 / 6048}},
    {3, 6, {0.0, -1769.0 / 700, 4469.0 / 2240, -4969.0 / 7560, 643.0 / 4200, -19.0 / 840,
            479.0 / 302400}},
};

#define FK_EXACT_STENCIL_COUNT ((int)(sizeof fk_exact_stencils / sizeof fk_exact_stencils[0]))

/* The exact stencil of derivative m on -r..r, or NULL if not tabled. */
static inline const fk_exact_stencil *fk_exact_stencil_find(int m, int r) {
  for (int i = 0; i < FK_EXACT_STENCIL_COUNT; i++)
    if (fk_exact_stencils[i].deriv == m && fk_exact_stencils[i].half_width == r)
      return &fk_exact_stencils[i];
  return 0;
}

/* Weight of node j, |j| <= r, by the symmetry above. */
static inline double fk_exact_weight(const fk_exact_stencil *s, int j) {
  const double w = s->w[j < 0 ? -j : j];
  return j < 0 && s->deriv % 2 ? -w : w;
}

#endif
