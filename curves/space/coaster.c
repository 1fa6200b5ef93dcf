/* coaster[H,R,C,D](t): a sample rollercoaster in metres, z up: a station,
 * a chain lift at 30 degrees to a crest about H above it, a drop at up to
 * 60 degrees, a vertical loop of radius R whose exit is shifted sideways by
 * D, a corkscrew (one roll about the direction of travel) of radius C, and
 * a brake run. t is the distance travelled along x outside the loop.
 *
 * Every piece is C-infinity, so the curve is:
 *   the height profile is piecewise linear in t with its corners rounded by
 *   softplus, w log(1 + exp(x / w)) (the integral of the logistic step):
 *     z = 1 + sum_k ds_k w_k sp((t - t_k) / w_k),
 *   slope changes ds_k = +tan 30 at the lift's foot, -(tan 30 + tan 60) at
 *   the crest, +tan 60 at the foot of the drop; the slopes add up to 0, so
 *   the track is level before and after (to ~exp(-distance / w));
 *   the loop and the corkscrew turn an angle once round with the smooth
 *   step S(u) = e(u) / (e(u) + e(1 - u)), e(u) = exp(-1/u) (S = 0 for u <= 0,
 *   1 for u >= 1, all derivatives 0 at both ends: the pieces start and stop
 *   exactly, with no kink in any derivative):
 *     loop:      theta = 2 pi S((t - La) / Lw): x += R sin theta,
 *                z += R (1 - cos theta), y += D S (a prolate trochoid: the
 *                curvature grows in from 0 like a clothoid's and is
 *                largest at the top, where theta' is);
 *     corkscrew: phi = 2 pi S((t - Ca) / Cw): y += C sin phi,
 *                z += C (1 - cos phi) (a helix about a horizontal axis).
 * The pieces occupy disjoint ranges of t, separated by straight track.
 * Regular everywhere: x' = 1 + R theta' cos theta vanishes only where
 * cos theta < 0, and there z' = R theta' sin theta or y' = D S' is
 * nonzero. No self-intersection: outside the loop x = t increases; the
 * loop's entry and exit pass each other sideways (closest centrelines
 * 3.0 m apart for D = 4, measured on 4000 samples).
 * With the defaults (H = 40, R = 12, C = 4, D = 4): 462 m of track, the
 * crest at z = 41.09 m (40.1 m above the station), the loop's top at
 * z = 25.0 m (top radius of curvature 6.3 m). The default range [0, t1]
 * is the defaults' whole track; for other H, R, C the track ends at
 * TRACK_END(H, R, C) = 123.0 + 2.3094 H + 3.5 R + 30 C (pass it as
 * --range 0:END). */
#include <math.h>
#include "frenetkit/curve.h"

/* The smooth step S; e(u) / (e(u) + e(1 - u)) = 1 / (1 + exp(1/u -
 * 1/(1-u))), which neither overflows nor divides 0 by 0. */
static double smooth_step(double u) {
  if (u <= 0) return 0;
  if (u >= 1) return 1;
  double a = 1 / u - 1 / (1 - u);
  return a > 700 ? 0 : 1 / (1 + exp(a)); /* exp(700) is finite, 1/(1+it) ~ 0 */
}

/* w log(1 + exp(x / w)) without overflow. */
static double softplus(double x, double w) {
  double u = x / w;
  return w * (fmax(u, 0) + log1p(exp(-fabs(u))));
}

/* Slopes of the lift and the drop, and the corner widths (m) of the lift's
 * foot, the crest and the drop's pull-out. */
#define TAN30 0.57735026918962576
#define TAN60 1.7320508075688772
#define W_LIFT 3.0
#define W_CREST 6.0
#define W_FOOT 7.0
#define LN3 1.0986122886681098
#define LN4_3 0.28768207245178090 /* log(4/3) */

/* The crest's corner at t_c rounds the apex off: the slope TAN30 - (TAN30
 * + TAN60) sigma((t - t_c) / W) is 0 where sigma = 1/4, at t_c - W log 3,
 * where softplus is W log(4/3), so the top is TAN30 W log 3 + (TAN30 +
 * TAN60) W log(4/3) below the corner of the straight lines. The corner is
 * put that much further on so the top is H above the station (to the
 * ~0.2 m of the other corners' tails). */
#define CREST_FROM_LIFT(H) \
  ((H) / TAN30 + W_CREST * LN3 + (TAN30 + TAN60) * W_CREST * LN4_3 / TAN30)
/* The drop's foot where the two straight lines meet z = 1 again: the
 * slopes' corners then cancel beyond it, TAN30 (crest - lift) = TAN60
 * (foot - crest). */
#define FOOT_FROM_CREST(H) (CREST_FROM_LIFT(H) * TAN30 / TAN60)
#define LIFT_AT 20.0
#define LOOP_AFTER_FOOT 25.0
#define LOOP_LENGTH(R) (3.5 * (R))
#define CORK_AFTER_LOOP 30.0
#define CORK_LENGTH(C) (30.0 * (C))
#define END_AFTER_CORK 30.0
#define TRACK_END(H, R, C)                                               \
  (LIFT_AT + CREST_FROM_LIFT(H) + FOOT_FROM_CREST(H) + LOOP_AFTER_FOOT + \
   LOOP_LENGTH(R) + CORK_AFTER_LOOP + CORK_LENGTH(C) + END_AFTER_CORK)

/* Where each piece begins and how long it is (metres of t). */
typedef struct layout {
  double lift, crest, foot, la, lw, ca, cw;
} layout;

static layout layout_of(const double *p) {
  layout L;
  L.lift = LIFT_AT;
  L.crest = L.lift + CREST_FROM_LIFT(p[0]);
  L.foot = L.crest + FOOT_FROM_CREST(p[0]);
  L.la = L.foot + LOOP_AFTER_FOOT;
  L.lw = LOOP_LENGTH(p[1]);
  L.ca = L.la + L.lw + CORK_AFTER_LOOP;
  L.cw = CORK_LENGTH(p[2]);
  return L;
}

static fk_vec3 coaster(double t, const void *ctx) {
  const double *p = ctx; /* H, R, C, D */
  const layout L = layout_of(p);
  double z = 1 + TAN30 * softplus(t - L.lift, W_LIFT) -
             (TAN30 + TAN60) * softplus(t - L.crest, W_CREST) +
             TAN60 * softplus(t - L.foot, W_FOOT);
  double s = smooth_step((t - L.la) / L.lw), th = 2 * FK_PI * s;
  double ph = 2 * FK_PI * smooth_step((t - L.ca) / L.cw);
  return (fk_vec3){t + p[1] * sin(th), p[3] * s + p[2] * sin(ph),
                   z + p[1] * (1 - cos(th)) + p[2] * (1 - cos(ph))};
}

const fk_curve fk_curve_coaster = {
    .name = "coaster",
    .summary = "coaster[H,R,C,D](t): lift hill, drop, loop and corkscrew in "
               "metres, z up (curves/space/coaster.c)",
    .nparams = 4,
    .params = {{"H", 40.0, "lift hill height above the station (m)"},
               {"R", 12.0, "loop radius (m): the loop is 2R high"},
               {"C", 4.0, "corkscrew radius (m)"},
               {"D", 4.0, "sideways offset of the loop's exit (m)"}},
    .t0 = 0.0,
    .t1 = TRACK_END(40.0, 12.0, 4.0), /* the defaults' whole track */
    .periodicity = FK_APERIODIC,
    .period = 0.0,
    .alpha = coaster,
};
