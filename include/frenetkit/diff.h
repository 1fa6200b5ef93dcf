/* frenetkit/diff.h -- alpha', alpha'', alpha''' by central differences, with
 * an error bound whose own assumption is checked at every jet.
 *
 *   int    fk_diff_init(fk_diff *d, int order);
 *   int    fk_diff_half_width(const fk_diff *d);
 *   void   fk_diff_apply(const fk_diff *d, const fk_vec3 *fine,
 *                        const double *fine_error, double t, double h,
 *                        fk_jet *out);
 *   int    fk_diff_eval(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                       double t, double h, double lo, double hi,
 *                       fk_vec3 *fine, double *fine_error, double *bad_t);
 *   void   fk_diff_bound(const fk_diff *d, fk_jet *jet, fk_vec3 sigma,
 *                        fk_vec3 sigma_half);
 *   fk_vec3 fk_diff_pool_noise(const fk_jet *jets, size_t n);
 *   fk_vec3 fk_diff_pool_noise_half(const fk_jet *jets, size_t n);
 *   fk_vec3 fk_diff_pool_two(fk_vec3 a, size_t na, fk_vec3 b, size_t nb);
 *   int    fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                     double t, double h, fk_jet *out);
 *   int    fk_diff_at_in(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                        double t, double h, double lo, double hi,
 *                        int inside, fk_jet *out, double *bad_t);
 *
 * Method. Derivative m (1, 2, 3) of accuracy order p (2, 4, 6, 8) is the
 * central difference D_p on the nodes t + j h with Fornberg's weights (p + 1
 * nodes for m = 1, 2; p + 3 for m = 3). Its error has two parts:
 *   truncation T_p ~ C h^p |alpha^(p+m)|, estimated from D_q, the same
 *            derivative one order higher (q = p + 2): with |T_q| <= |T_p|/2,
 *            true in the asymptotic range (T_q/T_p = O(h^2/L^2)),
 *            |T_p| <= 2 |D_p - D_q| + 2 |E_p - E_q|. The factor 2 is not
 *            decoration: on the helix the next truncation term has the
 *            opposite sign and without it the bound of order 2 falls below
 *            the true error.
 *   rounding E = sum_j w_j e_j / h^m, from the errors e_j of the values
 *            alpha(t + j h). The rounding of the nodes themselves is known
 *            and removed (fk_diff_apply); the function's own rounding is
 *            measured, not assumed: the 2R-th difference of the stencil
 *            values, sum_j (-1)^j C(2R, R+j) alpha(t + j h), is noise alone
 *            at the steps used, so |it| / ||C|| is a sample of the values'
 *            standard deviation sigma. Pooled (root mean square, in absolute
 *            terms) over 64 neighbouring samples, or 16 shifted stencils at
 *            a single point, sigma gives
 *            |E_p| + 2 |E_p - E_q| <= K sigma (||w_p|| + 2 ||w_p - w_q||) / h^m
 *            with K = 6 (diff.c explains the number).
 * So the bound, per component, is
 *   |D_p - alpha^(m)| <= 2 |D_p - D_q| + K sigma (||w_p|| + 2||w_p - w_q||) / h^m.
 *
 * The check. The truncation estimate 2 |D_p - D_q| is right only in the
 * asymptotic range, and far outside it (a step much longer than the scale
 * on which the curve changes, a stencil across a join it cannot resolve)
 * D_p and D_q are wrong together and their difference says nothing. So the
 * range is verified at every jet, by the step the way Richardson
 * extrapolation does: the same differences are also taken at h/2 (on the
 * stencil's midpoints), with their own bar, and the jet is verified when,
 * for m = 1, 2, 3 and every component,
 *   |D_p(h) - D_p(h/2)| <= bar(h) + bar(h/2).
 * Both bars honest implies this. In the asymptotic range T_p(h/2) ~
 * 2^-p T_p(h), so the left side is ~ |T_p(h)| and the check fails exactly
 * when bar(h) falls short of the truncation it claims to bound; the
 * rounding parts are in both bars, so no separate noise model is needed.
 * And the noise measured by the probe must be noise: the probe at h/2
 * (noise does not change with the step, a probe that sees the curve itself
 * falls as h^2R) may not be 4 times smaller than the one at h, where the
 * probe is above the values' own rounding (4 eps |alpha|). A jet that
 * fails has no trustworthy bar: the step must shrink (step.h does that).
 *
 * Measured: the true error is below the bound at every sample of the random
 * curve family of tests/core/test_frames_property.c and of 10^5 samples per
 * catalog curve and order (tests/core/test_frames.c); README, Accuracy.
 */
#ifndef FRENETKIT_DIFF_H
#define FRENETKIT_DIFF_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/types.h"

#define FK_DIFF_MAX_HALF_WIDTH 6 /* order 8 + estimate at order 10, m = 3 */
/* Fine nodes t + i h / 2, |i| <= 2 R: the stencil and its midpoints. */
#define FK_DIFF_MAX_FINE (4 * FK_DIFF_MAX_HALF_WIDTH + 1)

typedef struct fk_diff {
  int order;      /* p */
  int half_width; /* R: nodes t + j h, |j| <= R, for order p + 2, m = 3 */
  /* w[m-1][k][j + R]: derivative m, order p + 2k, node j (zero-padded) */
  double w[3][2][2 * FK_DIFF_MAX_HALF_WIDTH + 1];
  double noise_gain[3]; /* ||w_p|| + 2 ||w_p - w_q|| per derivative */
  double reach[3];      /* max over p, q of sum_j |w_j| |j|: the scale of the
                           arithmetic's rounding (diff.c, ARITH) */
  double probe_norm;    /* ||the 2R-th difference's coefficients|| */
  /* pack[j]: for node j >= 0, w of (m, order) = (1,p) (1,q) (2,p) (2,q)
   * (3,p) (3,q), then the 2R-th difference's coefficient */
  double pack[FK_DIFF_MAX_HALF_WIDTH + 1][7];
} fk_diff;

/* A jet: alpha and its first three derivatives at t, with error bounds
 * per component: |d[m].x - alpha^(m)_x(t)| <= err[m].x, and so on, m = 1..3;
 * err[0] bounds the rounding of alpha(t) itself. Componentwise, because the
 * components of a curve can differ in size by many orders (the twisted
 * cubic at t = 100: 10^2, 10^4, 10^6), and a norm bound would charge the
 * rounding of the largest to all of them. trunc, half, half_trunc and the
 * noise samples are what err and verified are made of (fk_diff_bound);
 * gain is the stencil's own (a one-sided stencil's differs from d's). */
typedef struct fk_jet {
  double t, h;
  fk_vec3 d[4];
  fk_vec3 err[4];
  fk_vec3 trunc[4]; /* 2 |D_p - D_q|, m = 1..3 */
  fk_vec3 half[4];       /* D_p at h / 2, m = 1..3 */
  fk_vec3 half_trunc[4]; /* 2 |D_p - D_q| at h / 2 */
  fk_vec3 arith[4], half_arith[4]; /* the arithmetic's rounding at h, h / 2 */
  fk_vec3 noise;    /* one sample of sigma, the values' rounding noise */
  fk_vec3 noise_half; /* the same sample at h / 2 (the fine nodes) */
  fk_vec3 size;     /* max |alpha| over the stencil, per component */
  double gain[4];   /* ||w_p|| + 2 ||w_p - w_q||, in units of h^-m, m = 1..3 */
  int verified;     /* fk_diff_bound: the check passed at every m */
} fk_jet;

/* Prepare the weights of order 2, 4, 6 or 8. Returns 0, or -1 for any other
 * order (d untouched). */
int fk_diff_init(fk_diff *d, int order);

/* R: alpha is needed at t + j h for |j| <= R, and at the midpoints
 * t + i h / 2 for odd |i| <= R (the check's half step). */
int fk_diff_half_width(const fk_diff *d);

/* The jet from values already evaluated on the fine nodes: fine[i] =
 * alpha(t_i) for even i, |i| <= 2R, and odd i, |i| <= R (fine points
 * at the centre, index 0; other entries are not read), at nodes t_i = t + i h / 2 + fine_error[i]: the
 * rounding of the nodes, removed to first order (NULL: exact nodes). h > 0
 * and finite (not checked: the caller chose it). No evaluation of alpha.
 * err and verified are NOT set: pool the noise of several jets
 * (fk_diff_pool_noise), or of this one alone, and call fk_diff_bound. */
void fk_diff_apply(const fk_diff *d, const fk_vec3 *fine, const double *fine_error,
                   double t, double h, fk_jet *out);

/* The values fk_diff_apply needs at t with step h, evaluated: fine[i] and
 * fine_error[i] for the fine nodes it reads (fine and fine_error point at
 * index 0 of arrays of 4 R + 1). Returns 0; 1 if alpha is not finite at a
 * node outside [lo, hi] (the stencil must be one-sided: fk_diff_at_in); -1
 * if at a node inside (*bad_t, if not NULL, gets it). */
int fk_diff_eval(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                 double h, double lo, double hi, fk_vec3 *fine, double *fine_error,
                 double *bad_t);

/* Set jet->err from a noise level sigma >= 0 (per component), normally
 * fk_diff_pool_noise of the jet and its neighbours, and jet->verified from
 * the check above and from sigma_half (fk_diff_pool_noise_half of the same
 * jets): sigma may be at most 4 sigma_half, since noise does not change
 * with the step while a probe that sees the curve falls as h^2R. d may be
 * NULL: the gains travel with the jet. */
void fk_diff_bound(const fk_diff *d, fk_jet *jet, fk_vec3 sigma, fk_vec3 sigma_half);

/* The root mean square of the jets' noise samples (noise, noise_half), per
 * component (scaled: no overflow for any finite noise); 0 for n = 0. */
fk_vec3 fk_diff_pool_noise(const fk_jet *jets, size_t n);
fk_vec3 fk_diff_pool_noise_half(const fk_jet *jets, size_t n);

/* The pooled level of two groups: the root mean square of na values whose
 * rms is a and nb values whose rms is b, per component. */
fk_vec3 fk_diff_pool_two(fk_vec3 a, size_t na, fk_vec3 b, size_t nb);

/* The jet at t with step h from alpha itself, with the noise pooled over 16
 * stencils shifted by fractions of h (about 16 (3R) evaluations), bounded
 * and checked. The stencil is central where alpha is finite on it. Where a
 * node outside [lo, hi] gives a value that is not finite (alpha undefined
 * just past the range), or when `inside` is set, it is moved into [lo, hi]
 * instead (one-sided: Fornberg's weights on the nodes that are there, same
 * orders, the same check); it needs 2 R h <= hi - lo.
 * Returns 0, or -1 if alpha is not finite at a node inside [lo, hi] (*bad_t,
 * if not NULL, gets that node) or the stencil does not fit (*bad_t = t);
 * out is then undefined. lo = -inf, hi = +inf: no range. */
int fk_diff_at_in(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                  double h, double lo, double hi, int inside, fk_jet *out,
                  double *bad_t);

/* fk_diff_at_in with no range. */
int fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
               double h, fk_jet *out);

#endif
