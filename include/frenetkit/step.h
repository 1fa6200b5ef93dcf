/* frenetkit/step.h -- the difference step: found from the curve's own
 * behaviour near a point, and verified.
 *
 *   double fk_step_merit(const fk_jet *jet);
 *   int    fk_step_search(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                         double t, double lo, double hi, int inside,
 *                         double h_max, fk_jet *out, double *bad_t);
 *   int    fk_step_jet(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
 *                      double t, double size, fk_jet *out);
 *
 * The step is not assumed from a length scale: it is searched. The steps
 * h_k = h_max 2^(-k/2), k = 0, 1, ..., are tried in turn, each jet bounded
 * and checked (diff.h: the half-step Richardson check). A step is a
 * candidate when it is verified, the next verified step is at most two
 * search steps smaller (a pair: the asymptotic range goes on below it), and
 * its jet is confirmed at h 2^(-1/4), a step off the grid of the others:
 * the jet there is verified and agrees with it within both bars (a
 * sinusoid sampled near multiples of its period looks smooth at h, h / 2,
 * h / 4, ... alike, so the check alone cannot see that aliasing). Among the candidates the smallest merit is
 * taken. The search stops past the best at a verified step whose bars are
 * rounding alone and whose merit is worse; or 2^12 below the best (2^40
 * when the best has no frame: a step far above the curve's scale makes
 * the curve look straight); or where the stencil's nodes would no longer
 * be resolved (h below 2^11 ulps of t).
 * So the step depends on the curve near t only: it does not change when
 * the parameter is shifted (apart from the rounding of t + j h, which is in
 * the bars), it scales with the parameter, it does not change under a
 * rotation, translation or scaling of space, and it is set by whatever
 * changes fastest, since that is what dominates the bars.
 *
 * Limit: at a point where alpha is continuous but not differentiable in a
 * self-similar way (sign(t) |t|^a at t = 0, a < 1.2), the differences scale
 * as h^a, the check's noise probe reads that as noise, and a verified jet
 * with finite bars comes out (docs/mutants.md). A singularity that is not
 * self-similar (|t|^(3/2) at 0) gets no verified step.
 */
#ifndef FRENETKIT_STEP_H
#define FRENETKIT_STEP_H

#include "frenetkit/curve.h"
#include "frenetkit/diff.h"

/* What the search minimises: the larger of the relative curvature and
 * torsion bars, max(dkappa / kappa, dtau / max(|tau|, kappa)) (a plane
 * curve's torsion is measured against its curvature, so tau = 0 does not
 * make every step infinitely bad), from fk_frenet_from_jet: below 1. Where
 * the jet has no frame (kappa within its bar: a straight piece, or a step
 * too small), 1 + the relative bar of alpha', |e1| / |alpha'|, so any step
 * with a frame is better; 3 where alpha' = 0 (a cusp: no step is better
 * than another for a frame that does not exist). +infinity for a jet that
 * is not verified. */
double fk_step_merit(const fk_jet *jet);

/* The best verified jet at t over the steps h_max 2^(-k/2) (above), each by
 * fk_diff_at_in(d, alpha, ctx, t, h, lo, hi, inside, ...): so alpha is
 * evaluated inside [lo, hi] when `inside`, and elsewhere only where it is
 * finite. h_max > 0, with 2 R h_max <= hi - lo where the stencils must fit.
 * Returns 0 (out verified, out->h its step), 1 (no step verified: out is
 * the jet of the smallest step tried, with verified = 0; its bars are not
 * to be trusted) or -1 (alpha not finite at a node inside [lo, hi]: *bad_t,
 * if not NULL, gets it; out undefined). */
int fk_step_search(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                   double lo, double hi, int inside, double h_max, fk_jet *out,
                   double *bad_t);

/* A single point with no range: fk_step_search from h_max = size / R, where
 * size > 0 is the caller's scale of the parameter near t (the length of the
 * piece of curve around t that matters, e.g. |t| for a limit t -> infinity).
 * A size larger than needed costs only search steps; one smaller than the
 * best step caps the step (the bars stay honest). Same returns. */
int fk_step_jet(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                double size, fk_jet *out);

#endif
