/* frenetkit/diff.h -- alpha', alpha'', alpha''' by central differences, with
 * an error bound.
 *
 *   int    fk_diff_init(fk_diff *d, int order);
 *   int    fk_diff_half_width(const fk_diff *d);
 *   void   fk_diff_apply(const fk_diff *d, const fk_vec3 *centre, long stride,
 *                        double t, double h, fk_jet *out);
 *   int    fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                     double t, double h, fk_jet *out);
 *   double fk_diff_scale(const fk_jet *pilot, double t);
 *   double fk_diff_step(const fk_diff *d, double scale);
 *   double fk_diff_auto_step(const fk_diff *d, fk_alpha_fn alpha,
 *                            const void *ctx, double t);
 *
 * Method. Derivative m (1, 2, 3) of accuracy order p (2, 4, 6, 8) is the
 * central difference on the nodes t + j h with Fornberg's weights (p + 1
 * nodes for m = 1, 2; p + 3 for m = 3). Its error has two parts:
 *   truncation  ~ C h^p |alpha^(p+m)|, estimated by |D_p - D_(p+2)|, the
 *               difference from the same derivative one order higher (that
 *               one's own truncation error is smaller by O(h^2/L^2));
 *   rounding    <= u F S_m / h^m, where S_m is the sum of |weights|, F bounds
 *               |alpha| on the stencil plus |t| |alpha'| / 4 (the rounding
 *               of the nodes themselves) and u = 2 eps (alpha to about an
 *               ulp, plus the sums); all per component.
 * The reported value is D_p. With D_p = x + T_p + E_p and D_q = x + T_q + E_q
 * (q = p + 2; truncation T, rounding |E| <= R) and |T_q| <= |T_p| / 2, which
 * holds in the asymptotic range where the step is chosen (T_q / T_p =
 * O(h^2 / L^2)), |T_p| <= |D_p - D_q| + |T_q| + R_p + R_q gives
 *   |D_p - x| <= 2 |D_p - D_q| + 3 R_p + 2 R_q,
 * the bound reported, per component. The factor 2 is not decoration: on
 * the helix the next truncation term has the opposite sign, and without it
 * the bound of order 2 falls below the true error. The rounding bound is a
 * worst case: where it dominates (third derivatives at the optimal step)
 * it is 10-100x the actual rounding error.
 *
 * Step. The error is smallest where truncation and rounding balance, at
 * h ~ L eps^(1/(p+m)) for a curve whose derivatives scale with a length L
 * (|alpha^(k)| ~ |alpha'| / L^(k-1)). fk_diff_scale estimates L from a pilot
 * jet, fk_diff_step returns c_p L with constants c_p measured on the helix,
 * twisted cubic and Viviani's curve (README, "Accuracy"). The step never
 * depends on the spacing of the samples.
 */
#ifndef FRENETKIT_DIFF_H
#define FRENETKIT_DIFF_H

#include "frenetkit/curve.h"
#include "frenetkit/types.h"

#define FK_DIFF_MAX_HALF_WIDTH 6 /* order 8 + estimate at order 10, m = 3 */

typedef struct fk_diff {
  int order;      /* p */
  int half_width; /* R: nodes t + j h, |j| <= R, for order p + 2, m = 3 */
  /* w[m-1][k][j + R]: derivative m, order p + 2k, node j (zero-padded) */
  double w[3][2][2 * FK_DIFF_MAX_HALF_WIDTH + 1];
  double wsum[3][2]; /* S_m: sum of |w| for each derivative and order */
} fk_diff;

/* A jet: alpha and its first three derivatives at t, with error bounds
 * per component: |d[m].x - alpha^(m)_x(t)| <= err[m].x, and so on, m = 1..3;
 * err[0] is the rounding of alpha(t) itself. Componentwise, because the
 * components of a curve can differ in size by many orders (the twisted
 * cubic at t = 100: 10^2, 10^4, 10^6), and a norm bound would charge the
 * rounding of the largest to all of them. */
typedef struct fk_jet {
  double t, h;
  fk_vec3 d[4];
  fk_vec3 err[4];
} fk_jet;

/* Prepare the weights of order 2, 4, 6 or 8. Returns 0, or -1 for any other
 * order (d untouched). */
int fk_diff_init(fk_diff *d, int order);

/* R: alpha is needed at t + j h for |j| <= R. */
int fk_diff_half_width(const fk_diff *d);

/* The jet from values already evaluated: centre[j * stride] = alpha(t + j h)
 * for |j| <= R (stride lets every stencil node be a sample of a uniform
 * grid). h > 0. No evaluation of alpha. */
void fk_diff_apply(const fk_diff *d, const fk_vec3 *centre, long stride,
                   double t, double h, fk_jet *out);

/* Evaluate alpha on the stencil and apply. Returns 0, or -1 if a value is
 * NaN or infinite (out is then undefined). */
int fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
               double h, fk_jet *out);

/* The length L over which the curve changes, from a pilot jet:
 * |alpha'| / max(|alpha''|, sqrt(|alpha'| |alpha'''|)). Clamped to
 * [1e-3 s, 1e3 s], s = max(1, |t|), which also covers the edge cases
 * alpha' = 0 (L = 0) and a straight line (L = infinity). */
double fk_diff_scale(const fk_jet *pilot, double t);

/* The step c_p L for a curve of scale L. */
double fk_diff_step(const fk_diff *d, double scale);

/* The step for a single point t: a pilot jet at step c_p max(1, |t|) gives
 * L, then c_p L. Two stencil evaluations. Returns NaN if alpha is not
 * finite on the pilot stencil. */
double fk_diff_auto_step(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
                         double t);

#endif
