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
 * and checked (diff.h: the half-step Richardson check); among the steps
 * that are verified together with the next verified one, at most two
 * search steps smaller, and agree with it within their bars (two
 * independent passes, so a step far outside the asymptotic range whose
 * values happen to look smooth does not choose it), the one with the
 * smallest merit is taken. The search stops 6 steps (a factor 8) past the best, or once the
 * merit has grown 100 times over it (rounding dominates from there on), or
 * where the stencil's nodes would no longer be resolved (h below 2^11 ulps
 * of t).
 * So the step depends on the curve near t only: it does not change when
 * the parameter is shifted (apart from the rounding of t + j h, which is in
 * the bars), it scales with the parameter, it does not change under a
 * rotation, translation or scaling of space, and it is set by whatever
 * changes fastest, since that is what dominates the bars.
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
