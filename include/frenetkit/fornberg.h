/* frenetkit/fornberg.h -- finite-difference weights by Fornberg's algorithm.
 *
 *   int fk_fornberg_weights(double x0, const double *x, int n, int m, double *w);
 *   int fk_fornberg_table(double x0, const double *x, int n, int mmax,
 *                         fk_fornberg_row *c, int snap, fk_fornberg_row *s);
 *   int fk_central_weights(int deriv, int half_width, double *w);
 *
 * B. Fornberg, "Generation of finite difference formulas on arbitrarily spaced
 * grids", Math. Comp. 51 (1988) 699-706. The weights are generated, never
 * typed in, so any order and any (also non-uniform) stencil is available.
 */
#ifndef FRENETKIT_FORNBERG_H
#define FRENETKIT_FORNBERG_H

/* Largest derivative and stencil handled: enough for order 10 third
 * derivatives (13 points) with room to spare. */
#define FK_FORNBERG_MAX_POINTS 32
#define FK_FORNBERG_MAX_DERIV 6

/* Weights w[0..n-1] with f^(m)(x0) ~ sum_j w[j] f(x[j]), exact for every
 * polynomial of degree < n. Nodes must be distinct; they need not be ordered
 * or uniform. Returns 0 on success, -1 if n < m+1, n > FK_FORNBERG_MAX_POINTS,
 * m > FK_FORNBERG_MAX_DERIV or two nodes coincide (w untouched).
 * Accuracy: the recurrence is stable; for the uniform stencils used here the
 * weights are exact to a few ulps (tested against the closed-form weights). */
int fk_fornberg_weights(double x0, const double *x, int n, int m, double *w);

/* The whole table of the recurrence (the one implementation, also of
 * fk_fornberg_weights): c[j][k], the weight of node j for the derivative
 * k = 0..mmax at x0 of the interpolant on x[0..n). The nodes are added one
 * at a time in the order given, so after node snap (0 <= snap < n; -1 for
 * none) s[0..snap] (if s is not NULL) gets the weights of the interpolant on
 * x[0..snap]: with the nodes taken by distance from x0, one pass gives two
 * degrees. Returns 0; 1 when the table is filled but not to be trusted
 * (a product of spacings over- or underflowed, or a weight is not finite:
 * spacings far from 1, such as offsets of 1e60); -1 for n outside [1,
 * FK_FORNBERG_MAX_POINTS], mmax outside [0, FK_FORNBERG_MAX_DERIV] or two
 * coinciding nodes (c untouched past the first rows). fk_fornberg_weights
 * returns the weights also in the case 1. */
typedef double fk_fornberg_row[FK_FORNBERG_MAX_DERIV + 1];
int fk_fornberg_table(double x0, const double *x, int n, int mmax, fk_fornberg_row *c, int snap,
                      fk_fornberg_row *s);

/* Central weights for the unit-spaced stencil -r..r (2r+1 points), for the
 * derivative `deriv`: w[j + r] multiplies f(x0 + j h), and the result is to
 * be divided by h^deriv. Accuracy order 2r+1-deriv rounded down to even
 * (2r for deriv 1, 2; 2r-2 for deriv 3). Same error returns as above. */
int fk_central_weights(int deriv, int half_width, double *w);

#endif
