/* frenetkit/sample_diff.h -- alpha', alpha'', alpha''' of a sampled track
 * (points p_i at parameters t_i, non-uniform, possibly noisy), with error
 * bounds: the jets that fk_frames_from_samples (frames.h) turns into frames.
 *
 *   size_t    fk_sample_min_points(const fk_sample_opts *o);
 *   long      fk_sample_min_half_window(int order);
 *   long      fk_sample_stride(long k);
 *   int       fk_sample_weights(const double *t, size_t nn, double t0,
 *                               int degree, int m, double *w);
 *   size_t    fk_sample_work_doubles(long k);
 *   void      fk_sample_window(size_t n, size_t i, long k, size_t *lo, size_t *nn);
 *   fk_vec3   fk_sample_probe(const double *t, const fk_vec3 *p, size_t n,
 *                             size_t i, int order);
 *   int       fk_sample_jet_at(const double *t, const fk_vec3 *p, size_t n,
 *                              size_t i, int order, long k, double *work,
 *                              fk_sample_jet *out);
 *   void      fk_sample_bound(fk_sample_jet *sj, fk_vec3 sigma);
 *   void      fk_sample_bound_wide(fk_sample_jet *sj, const fk_sample_jet *wide,
 *                                  int nwide, fk_vec3 sigma, int order);
 *   double    fk_sample_score(const fk_sample_jet *sj);
 *   fk_sample_search *fk_sample_search_new(size_t n, int order);
 *   void      fk_sample_search_free(fk_sample_search *s);
 *   void      fk_sample_search_quantum(fk_sample_search *s, fk_vec3 half_quantum);
 *   int       fk_sample_best_jet(fk_sample_search *s, const double *t,
 *                                const fk_vec3 *p, size_t n, size_t i,
 *                                fk_vec3 sigma, fk_sample_jet *out, long *k_used);
 *   void      fk_sample_pool_noise(const double *t, const fk_vec3 *p, size_t n,
 *                                  int order, fk_vec3 *block_sigma, fk_vec3 *overall);
 *
 * Method. Order p (2, 4, 6, 8) fits polynomials of degree g = p + 2, so the
 * third derivative (what torsion needs) has truncation O(H^p) over a window
 * of half-span H (the first two are better by H and H^2). At sample i the
 * window is the 2k + 1 consecutive samples centred on i, shifted inwards at
 * the ends (never past them), on the actual t values. Per component, the
 * least-squares polynomial of degree g in u = (t - t_mid) / s (t_mid, s:
 * the window's midpoint and half-span, so |u| <= 1) is formed from the
 * discrete orthonormal polynomials of the window's nodes (Stieltjes'
 * three-term recurrence, O(k g), for windows of at least 3 (g + 3) nodes;
 * Arnoldi, O(k g^2), below, where the recurrence loses orthogonality; no
 * normal equations, no Vandermonde matrix): the weights w_j of
 * alpha^(m)(t_i) ~ sum_j w_j p_j are computed once per window, for the
 * point t_i and m = 0..3 only, the degree g weights as a by-product of the
 * degree g + 2 ones (the basis extends), and applied to x, y and z. d[m]
 * is the fit's derivative at t_i, d[0] its value (the fitted position).
 *   Reuse: the weights depend only on the nodes' positions relative to t_i
 *            in units of the half-span, v_j. A window whose v_j are within
 *            1e-9 of the previous window's (uniform time stamps, whose
 *            differences round differently by ~eps |t| / s) takes its
 *            weights: they are exact for nodes moved by at most s dv, so
 *            each p_j stands for the curve at a node off by s dv, an error
 *            of at most |alpha'| s dv, |alpha'| over the window bounded by
 *            twice its Taylor polynomial from the jet; carried by the
 *            weights' 1-norms (||w_g||_1 + 2 ||w_g - w_q||_1), it is added
 *            to trunc. (At t ~ 3e3, s ~ 0.3: dv ~ 2e-12, a few % of the bar
 *            of 1e-9 quantised data.) Per sample this leaves the O(k)
 *            application of the weights.
 *   Wide windows: more than FK_SAMPLE_MAX_HALF_NODES each side take every
 *            r-th sample (fk_sample_stride): the cost stays bounded, the
 *            fit is still a least-squares fit on actual samples (exact for
 *            degree g, its noise gain the actual weights'), sqrt(r) noisier
 *            than all samples would be.
 *   Truncation, as in diff.h: the same fit at degree g + 2 on the same
 *            window, D_q; trunc = 2 |D_g - D_q|, valid in the asymptotic
 *            range (|T_q| <= |T_g| / 2), which AUTO stays inside (below).
 *            It needs g + 3 nodes: the minimal window is k_min = g/2 + 1
 *            each side. With FK_SAMPLE_WINDOW_NONE the degree-g estimate is
 *            the interpolant on the g + 1 nodes nearest t_i (no smoothing:
 *            the non-uniform analogue of diff.h's central differences), D_q
 *            the interpolant on all g + 3: both from one pass of Fornberg's
 *            recurrence over the nodes taken by distance from t_i (it adds
 *            one node at a time), O(g^2), no basis.
 *   Noise:   measured, not assumed. The highest divided difference on g + 3
 *            consecutive nodes, c_j = 1 / prod_{l != j} (t_j - t_l), vanishes
 *            on polynomials of degree <= g + 1; for values with independent
 *            errors of deviation sigma, |sum c_j p_j| / ||c||_2 is a sample of
 *            sigma (fk_sample_probe). Pooled (rms) over blocks of 64 samples
 *            as in frames.h, it bounds the noise part per component:
 *            K sigma (||w_g|| + 2 ||w_g - w_q||), K = 6 (diff.c explains
 *            the number), plus an eps floor for the fit's own arithmetic.
 *            On clean decimal data it measures the quantisation of the
 *            printed digits; on noisy data the noise; on coarse smooth data
 *            its own truncation (h^(g+2) alpha^(g+2)) adds to it, which only
 *            makes the bars conservative.
 * Bound per component and derivative m = 0..3 (fk_sample_bound):
 *   |D_g - alpha^(m)| <= 2 |D_g - D_q| + K sigma (||w_g|| + 2 ||w_g - w_q||).
 *
 * Window (FK_SAMPLE_WINDOW_AUTO: fk_sample_best_jet, each sample its own).
 * Candidates: NONE (the interpolant, bounded as above), then k = k_min
 * growing by sqrt(2), while 2k + 1 <= n (the cost per window is bounded
 * by FK_SAMPLE_MAX_HALF_NODES, and on uniform stamps by the reuse). A
 * least-squares candidate's bias is bounded from the next
 * FK_SAMPLE_MAX_WIDE candidates, H_q = rho_q H (fk_sample_bound_wide):
 * in the asymptotic range the bias grows as T(rho H) ~ rho^p T(H), so
 * |T(H)| <= |T(rho H) - T(H)| / (rho^p - 1), and |T(rho H) - T(H)| <=
 * |D_H - D_rhoH| + K s sqrt(||w_H||^2 - ||w_rhoH||^2) (nested windows of
 * one degree: by Gauss-Markov the difference of the two fits is
 * uncorrelated with the wider, the best linear unbiased one; strided
 * windows, which are not nested, pay K s (||w_H|| + ||w_rhoH||)). The
 * degree g + 2 reference is not needed, and its noise, 2 ||w_g - w_q|| ~
 * 5 ||w_g||, is not paid.
 * p is the theory's g + 1 - m unless the data show less: the growth of
 * consecutive differences along the chain (lower bound over upper) gives
 * an exponent, clamped below by the C2 floor (a track of clothoids: the
 * third derivative jumps at the joins; p = 3 - m for m <= 1, else 1); a
 * growth faster than the theory allows is taken as no power law (a bias
 * that changes sign between the widths) and gets the floor; a growth the
 * noise hides keeps the theory's p (the bias is then within the noise).
 * The largest bound over the wider windows is taken (a coincidence at one
 * width cannot hide the bias from all), and at least what the fit two
 * degrees higher on the same window proves, 2 |D_g - D_q| less its noise
 * K s 2 ||w_g - w_q|| (0 on noisy data; on clean data with randomly spaced
 * stamps a window lopsided about its sample keeps one error over several
 * widths, which the wider windows cannot see). Then the bar must agree with every
 * narrower candidate already bounded, NONE always among them: where |D -
 * D_j| > err + err_j the truth is provably outside, and err becomes |D -
 * D_j| + err_j (this catches a fit across a join, whose error kernel is
 * not monotone in H). A candidate whose half-span exceeds
 * FK_SAMPLE_SPAN_CAP L (orders 6, 8) or FK_SAMPLE_SPAN_CAP_LOW L (orders
 * 2, 4), L = |alpha'| / max(|alpha''|, sqrt(|alpha'| |alpha'''|)) from the
 * widest jet's derivatives less their noise (what the noise cannot
 * explain), is not bounded (outside the asymptotic range); L is the shortest that
 * any of the window and its FK_SAMPLE_MAX_WIDE wider ones shows, so a
 * window that would reach a turn the wider ones see is not bounded from
 * them either (a straight beside a turn: the wider windows all hold the
 * turn, are biased alike and their differences stay small, so the bias
 * bound alone would be a tight wrong bar). The candidate
 * with the smallest fk_sample_score wins: the relative bar of the
 * curvature plus that of the torsion (capped at 1), a finite rank for
 * samples without a frame (the relative curvature bar capped at 4, plus 4
 * times the relative speed bar: where the curvature is hopeless, on a
 * straight, the speed decides), so noisy stretches widen the window until
 * the curvature is resolved and clean ones keep the narrow windows. The search
 * stops 3 candidates past the best (8 while none has a frame), prunes a
 * candidate whose score against its next neighbour alone cannot win, and
 * starts 2 candidates below the previous sample's choice except at every
 * 16th sample (the choice changes slowly; the result does not depend on
 * the threads). Measured on the noisy helices of test_frames_samples.c:
 * bars 2.5x tighter than the same-window bound at the same k, every
 * interior sample with a frame (the one window per track of before left
 * 4% without); cost ~15-25 us a sample (10-20 windows), against ~2.5 us
 * for one fixed window.
 *
 * Parameter. Gaussian noise is independent between samples only if t is
 * time. With the chord-length parameter (the CLI's default without
 * times), t_j carries the noise too: to first order the tangential part of
 * a point's error moves t_j along the curve instead of moving the point off
 * it, and the probe and the fit see only the normal part (2 of 3 dof).
 * Tested: the bars still cover (tests/core/test_frames_samples.c).
 *
 * Cost per sample: NONE O(g^2) (Fornberg, probe); least squares O(k g)
 * (Stieltjes, k <= FK_SAMPLE_MAX_HALF_NODES nodes each side), or O(k) when
 * the weights are reused. Scratch fk_sample_work_doubles(k) doubles per
 * thread, zeroed before first use (it holds the reused weights). Measured
 * (2 threads, 10^6 samples, clean helix): NONE order 8 0.7-1.3 us a
 * sample, AUTO order 8 (k = 107) ~2.5 us (README).
 */
#ifndef FRENETKIT_SAMPLE_DIFF_H
#define FRENETKIT_SAMPLE_DIFF_H

#include <stddef.h>

#include "frenetkit/diff.h"
#include "frenetkit/types.h"

#define FK_SAMPLE_WINDOW_AUTO 0    /* chosen from the data */
#define FK_SAMPLE_WINDOW_NONE (-1) /* no smoothing: the fewest nodes the order needs */

/* The most nodes a window has each side: a wider half window k takes
 * every r-th sample, r = fk_sample_stride(k) (see Window above). */
#define FK_SAMPLE_MAX_HALF_NODES 256
/* AUTO's windows reach at most this many L each side of the sample (see
 * Window above). */
#define FK_SAMPLE_SPAN_CAP 0.35     /* orders 6 and 8 */
#define FK_SAMPLE_SPAN_CAP_LOW 0.6  /* orders 2 and 4 */
/* The largest fit degree (order 8: g + 2 = 12). */
#define FK_SAMPLE_MAX_DEGREE 12
/* K: the noise is bounded by K measured standard deviations (diff.c's
 * NOISE_K explains the number). */
#define FK_SAMPLE_NOISE_K 6.0
/* The most wider windows fk_sample_bound_wide compares a window with. */
#define FK_SAMPLE_MAX_WIDE 3

/* fk_sample_opts.order: every order (2, 4, 6, 8) that the track and the
 * window allow, each sample taking the one whose fk_sample_score is
 * smallest (fk_frames_from_samples). */
#define FK_SAMPLE_ORDER_AUTO 0

typedef struct fk_sample_opts {
  int order;        /* 2, 4, 6 or 8, or FK_SAMPLE_ORDER_AUTO */
  long half_window; /* FK_SAMPLE_WINDOW_AUTO, FK_SAMPLE_WINDOW_NONE, or k >= 1
                       samples each side (given by the user) */
  fk_vec3 half_quantum; /* per component, >= 0: the most by which the data's
                           rounding (printed decimals) can move a value, or
                           0 if unknown. Rounding of a slowly changing value
                           (heights to 1 cm on a gentle grade) is not white
                           noise: its errors are alike over many samples, so
                           each fit's noise is also bounded by half_quantum
                           ||w||_1, whichever is larger (Bound, below). */
  int closed;    /* 0: an open track (the windows shift inwards at its ends);
                    1: one period of a closed curve, alpha(t + period) =
                    alpha(t): every window is centred, wrapping around the
                    ends (fk_frames_from_samples in frames.h) */
  double period; /* closed = 1: the parameter's period P, finite, with
                    t[0] + P where sample n would be (at p[0]): P >
                    t[n-1] - t[0], or P = t[n-1] - t[0] exactly when the
                    last sample repeats the first (p[n-1] = p[0]) to close
                    the polyline. Units of t (time, or the loop's length
                    for a chord-length parameter). Ignored when open. */
} fk_sample_opts;

typedef struct fk_sample_info {
  long half_window;  /* the one used (as given; the minimal one for NONE;
                        AUTO: the median of the samples' choices) */
  long half_window_min, half_window_max; /* the range of the samples' windows */
  int smoothed;      /* 1 if some sample's fit is a least-squares one (more
                        nodes than the degree needs) */
  fk_vec3 noise;     /* the measured noise level of the positions (rms, per
                        component; with FK_SAMPLE_ORDER_AUTO by the lowest
                        order's probe, the one the data's smoothness
                        affects least) */
  size_t order_count[5]; /* samples that used order 2 j at [j], j = 1..4 */
  size_t bad_index;  /* on FK_EINVAL / FK_ENONFINITE: the sample at fault
                        (non-finite, or t not increasing); n if the fault is
                        the options or the count */
} fk_sample_info;

/* A jet (diff.h: d, trunc, noise = this sample's probe; err once bounded)
 * with the window's noise gains ||w_g|| + 2 ||w_g - w_q|| per derivative
 * m = 0..3 (in units of 1 / t^m), which fk_sample_bound needs. */
typedef struct fk_sample_jet {
  fk_jet jet;
  double gain[4];
  double fit_gain[4]; /* ||w_g|| alone: the fit's own noise gain */
  fk_vec3 reuse[4];   /* the part of trunc a reused window's node mismatch
                         adds (0 when the weights were made afresh) */
  fk_vec3 floor;      /* the least sigma charged: the fit's own rounding */
  double l1[4];       /* ||w_g||_1 + 2 ||w_g - w_q||_1: gain's 1-norm twin */
  double fit_l1[4];   /* ||w_g||_1 */
  fk_vec3 half_quantum; /* the data's rounding bound (fk_sample_opts); set by
                           the caller after the fit, 0 from it */
  long stride;        /* the window's stride r (fk_sample_stride): 1 takes
                         every sample, so a wider such window holds every
                         node of a narrower one */
} fk_sample_jet;

/* The fewest samples a track needs for order o: the minimal window, g + 3
 * nodes, plus 15, so that the noise is pooled over at least 16 distinct
 * probes (as fk_diff_at pools 16 stencils), and a given half window's
 * 2k + 1 if larger. FK_SAMPLE_ORDER_AUTO: the least over the orders it
 * may use (order 2's, or the lowest order whose k_min a given half
 * window reaches). 0 for an invalid o (bad order or half_window). */
size_t fk_sample_min_points(const fk_sample_opts *o);

/* k_min = (order + 4) / 2: the fewest samples each side for the fit of
 * degree g + 2 = order + 4 that the truncation estimate needs. -1 for an
 * order other than 2, 4, 6, 8. */
long fk_sample_min_half_window(int order);

/* Scratch doubles fk_sample_jet_at needs for half window k. */
size_t fk_sample_work_doubles(long k);

/* Weights of the least-squares polynomial of degree `degree` on the nodes
 * t[0..nn) (strictly increasing, finite; nn >= degree + 1; degree <=
 * FK_SAMPLE_MAX_DEGREE + 2), for its m-th derivative (0..3) at t0:
 * f^(m)(t0) ~ sum_j w[j] f(t[j]), exact for polynomials of degree <=
 * `degree` to rounding (a few eps of sum_j |w_j| |f_j| for the nodes used
 * here; tested). nn = degree + 1 is interpolation (Fornberg's weights).
 * Returns 0, or -1 on bad arguments (w untouched). Scratch is allocated. */
int fk_sample_weights(const double *t, size_t nn, double t0, int degree, int m, double *w);

/* The stride of half window k >= 1: 1 up to FK_SAMPLE_MAX_HALF_NODES,
 * else ceil(k / FK_SAMPLE_MAX_HALF_NODES). */
long fk_sample_stride(long k);

/* The window of sample i for half window k in a track of n >= 2k + 1
 * samples: the *nn = 2 (k / r) + 1 nodes *lo + r j, j < *nn, r =
 * fk_sample_stride(k) (for k <= FK_SAMPLE_MAX_HALF_NODES the 2k + 1
 * consecutive samples [*lo, *lo + *nn)), centred on i, shifted inwards at
 * the ends. */
void fk_sample_window(size_t n, size_t i, long k, size_t *lo, size_t *nn);

/* One sample of the positions' noise deviation at sample i, per component:
 * the highest divided difference on the g + 3 samples of i's minimal
 * window, normalised by the 2-norm of its coefficients. n >= g + 3, data
 * finite, t increasing (not checked). */
fk_vec3 fk_sample_probe(const double *t, const fk_vec3 *p, size_t n, size_t i, int order);

/* The jet at sample i with half window k (k = FK_SAMPLE_WINDOW_NONE: the
 * minimal window, interpolation; else k >= k_min, least squares): d[0..3],
 * trunc[0..3], gain, jet.t = t[i], jet.h = the window's half-span,
 * jet.noise = fk_sample_probe at i. err is NOT set (fk_sample_bound). work:
 * fk_sample_work_doubles(k) doubles, zeroed (calloc) before the first call
 * and then kept between calls: it caches the last window's weights, which
 * the next window reuses if its nodes match (any track, order or k: the
 * cache records what it holds). n >= 2k + 1 (not checked). Returns 0,
 * or -1 if the window's nodes are too close for the fit (not seen for
 * strictly increasing t; the sample is then to be flagged degenerate). */
int fk_sample_jet_at(const double *t, const fk_vec3 *p, size_t n, size_t i, int order,
                     long k, double *work, fk_sample_jet *out);

/* Set err[0..3] from the pooled noise sigma >= 0 (per component):
 * trunc + max(K max(sigma, floor) gain, half_quantum l1), the floor being
 * the fit's own rounding (a few eps of the window's spread of values). */
void fk_sample_bound(fk_sample_jet *sj, fk_vec3 sigma);

/* Set err[0..3] of sj (half-span H) from the jets wide[0..nwide) of wider
 * windows at the same sample (half-spans rho H, rho > 1; see Window
 * above): per component and m, the largest over the wide jets of
 *   2 (|D_H - D_rhoH| + K s ||w_H|| + K s ||w_rhoH||) / (rho^(g+1-m) - 1),
 * plus K s ||w_H||; s = max(sigma, floor), g = order + 2, ||w|| the fits'
 * own gains (fit_gain); the reuse mismatch of every window is added as in
 * fk_sample_bound. */
void fk_sample_bound_wide(fk_sample_jet *sj, const fk_sample_jet *wide, int nwide,
                          fk_vec3 sigma, int order);

/* How well a bounded jet resolves the frame, smaller is better (AUTO's
 * ranking): kappa_err / kappa + min(tau_err / |tau|, 1) where the frame
 * exists; else 1e3 + kappa_err / kappa (no curvature), or 1e6 +
 * speed_err / speed (no tangent), each capped, so that every jet has a
 * finite rank. */
double fk_sample_score(const fk_sample_jet *sj);

/* AUTO's per-sample search (see Window above): the candidates' weight
 * caches for a track of n samples and this order. One per thread. NULL
 * for a bad order, n below the minimal window, or no memory. */
typedef struct fk_sample_search fk_sample_search;
fk_sample_search *fk_sample_search_new(size_t n, int order);
void fk_sample_search_free(fk_sample_search *s); /* NULL: no-op */
/* The data's rounding bound for every jet the search makes (fk_sample_opts
 * half_quantum; 0 until set). */
void fk_sample_search_quantum(fk_sample_search *s, fk_vec3 half_quantum);

/* The bounded jet of sample i with the best score among the candidates
 * (see Window above), sigma the noise pooled around i; *k_used gets its
 * half window (FK_SAMPLE_WINDOW_NONE for interpolation). Returns 0, or -1
 * if no candidate's nodes carry the fit (*out untouched). */
int fk_sample_best_jet(fk_sample_search *s, const double *t, const fk_vec3 *p, size_t n,
                       size_t i, fk_vec3 sigma, fk_sample_jet *out, long *k_used);

/* The noise sigma of each block of 64 samples [64 b, 64 b + 64): the rms of
 * its probes (fk_sample_probe), a short last block (under 32) pooled with
 * the one before; block_sigma has ceil(n / 64) entries. *overall (if not
 * NULL) gets the rms over the whole track. Depends on the data only (not
 * on threads). n >= fk_sample_min_points. */
void fk_sample_pool_noise(const double *t, const fk_vec3 *p, size_t n, int order,
                          fk_vec3 *block_sigma, fk_vec3 *overall);

#endif
