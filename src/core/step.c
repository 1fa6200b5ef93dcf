#include "frenetkit/step.h"

#include <float.h>
#include <math.h>

#include "frenetkit/frenet.h"
#include "frenetkit/vec3.h"

/* The search stops past the best at a verified step whose bars are
 * rounding alone, the truncation part below 1/ROUNDING_ONLY of the
 * rounding part at every m: from there on a smaller step can remove only
 * 1/100 of the bar. (A polynomial's truncation is 0 at every step, but its
 * rounding falls with the step where the values shrink: so only past the
 * best.) */
#define ROUNDING_ONLY 100.0
/* ... or, where the rounding cannot be told apart, 2^12 below the best:
 * at order 2 the truncation part falls by 2^24 over that. */
#define FAR_BELOW 0x1p-12
/* A best without a frame (kappa within its bar) may be a step far above
 * the curve's scale, where every difference is attenuated as 1/h and the
 * curve looks straight: the helix on [0, 1000], order 2, at h = 118, whose
 * frame shows only below h = 5e-3, 2^14.5 lower. Such a best stops the
 * search only 2^40 below it (a curve 10^12 times smaller than the first
 * step); a truly straight piece pays 80 steps for it. */
#define FAR_BELOW_NO_FRAME 0x1p-40
/* The step that confirms a candidate off its grid (off_grid): 2^(-1/4). */
#define OFF_GRID 0.8408964152537145
/* Nodes t + i h / 2 are resolved while h is above 2^11 ulps of t: below, the
 * rounding of the nodes is more than 1/1000 of their spacing. */
#define MIN_STEP_ULPS 2048.0
/* From h_max down to the smallest resolvable step of a double: 2 * 1100. */
#define MAX_STEPS 2200

/* Two jets' derivatives agree within the sum of their bars. */
static int agree(const fk_jet *a, const fk_jet *b) {
  for (int m = 1; m <= 3; m++) {
    const fk_vec3 d = fk_vec3_sub(a->d[m], b->d[m]), s = fk_vec3_add(a->err[m], b->err[m]);
    if (!(fabs(d.x) <= s.x && fabs(d.y) <= s.y && fabs(d.z) <= s.z)) return 0;
  }
  return 1;
}

static int rounding_only(const fk_jet *j) {
  for (int m = 1; m <= 3; m++) {
    const double tr = fk_vec3_norm(j->trunc[m]);
    if (!(ROUNDING_ONLY * tr <= fk_vec3_norm(fk_vec3_sub(j->err[m], j->trunc[m])))) return 0;
  }
  return 1;
}

double fk_step_merit(const fk_jet *jet) {
  if (!jet->verified) return INFINITY;
  fk_frenet fr;
  if (fk_frenet_from_jet(jet, &fr) == 0) {
    const double k = fr.curvature, tau = fabs(fr.torsion);
    const double mk = fr.curvature_error / k, mt = fr.torsion_error / (tau > k ? tau : k);
    return mk > mt ? mk : mt;
  }
  /* no frame at this step: worse than any step with one (whose merit is
   * below 1, kappa being above its bar), ranked by the tangent */
  const double v = fk_vec3_norm(jet->d[1]);
  return v > 0 ? 1.0 + fk_vec3_norm(jet->err[1]) / v : 3.0;
}

/* A candidate's jet confirmed at a step off its grid, h OFF_GRID. The
 * candidate was checked against h / 2 and its pair against h / 2^(1/2) or
 * h / 2; a sinusoid sampled near multiples of its period looks smooth at
 * all of those (the helix on [0, 4550], order 4, at h = 201.08 = 64.0 pi:
 * alpha' off by 0.95 with bars of 1e-11), but not at nodes t + i h OFF_GRID
 * / 2 unless the period also divides those. There the jet must be verified
 * and agree with the candidate within both bars. Returns 1 (confirmed), 0,
 * or -1 (alpha not finite at a node inside the range). */
static int off_grid(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, const fk_jet *cand,
                    double lo, double hi, int inside, double *bad_t) {
  fk_jet j;
  if (fk_diff_at_in(d, alpha, ctx, cand->t, cand->h * OFF_GRID, lo, hi, inside, &j, bad_t) != 0)
    return -1;
  return j.verified && agree(cand, &j);
}

int fk_step_search(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                   double lo, double hi, int inside, double h_max, fk_jet *out,
                   double *bad_t) {
  const double h_min = MIN_STEP_ULPS * nextafter(fabs(t), INFINITY) * DBL_EPSILON;
  fk_jet prev, last, best; /* the previous jet, the last verified one */
  double last_merit = INFINITY, best_merit = INFINITY;
  int k_last = -1, k_best = -1;
  for (int k = 0; k < MAX_STEPS; k++) {
    const double h = h_max * pow(2.0, -0.5 * k);
    if (k > 0 && !(h >= h_min)) break;
    fk_jet jet;
    if (fk_diff_at_in(d, alpha, ctx, t, h, lo, hi, inside, &jet, bad_t) != 0) return -1;
    const double merit = fk_step_merit(&jet);
    if (jet.verified) {
      /* the larger step of a verified pair is a candidate, once confirmed
       * off the grid (the pair may skip one step: rounding that the probe
       * cannot see, as of a linear component at nodes whose spacing has
       * few bits, fails every other step's check) */
      if (k_last >= 0 && k - k_last <= 2 && last_merit < best_merit) {
        const int off = off_grid(d, alpha, ctx, &last, lo, hi, inside, bad_t);
        if (off < 0) return -1;
        if (off) {
          best = last;
          best_merit = last_merit;
          k_best = k_last;
        }
      }
      last = jet;
      last_merit = merit;
      k_last = k;
    }
    prev = jet;
    if (k_best >= 0 && jet.verified && rounding_only(&jet) && merit > best_merit) break;
    if (k_best >= 0 && h < best.h * (best_merit < 1 ? FAR_BELOW : FAR_BELOW_NO_FRAME)) break;
  }
  if (k_best >= 0) {
    *out = best;
    return 0;
  }
  *out = prev;
  return 1;
}

int fk_step_jet(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                double size, fk_jet *out) {
  return fk_step_search(d, alpha, ctx, t, -INFINITY, INFINITY, 0,
                        size / fk_diff_half_width(d), out, NULL);
}
