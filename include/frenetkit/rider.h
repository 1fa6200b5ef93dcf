/* frenetkit/rider.h -- what a rider feels along a track: speed, time, and
 * the specific force ("g-force") in the rider's own frame, with the comfort
 * limits commonly used for amusement rides.
 *
 * Index
 *   #define FK_STANDARD_GRAVITY 9.80665
 *   #define FK_COMFORT_G_VERTICAL_MAX, _VERTICAL_MIN, _LATERAL_MAX
 *   typedef struct fk_rider_opts fk_rider_opts;
 *   fk_rider_opts fk_rider_opts_default(void);
 *   typedef struct fk_rider fk_rider;            caller-owned output arrays
 *   typedef struct fk_rider_summary fk_rider_summary;
 *   fk_status fk_rider_compute(const fk_frames *f, const fk_vec3 *rmf_normal,
 *                              const fk_rider_opts *o, fk_rider *out,
 *                              fk_rider_summary *sum);
 *   size_t fk_rider_front_disagreements(const fk_frames *f,
 *                                       const fk_vec3 *front,
 *                                       double front_error, size_t *first);
 *
 * ======================================================================
 *  CONVENTIONS. Metres, seconds, radians; world z up, gravity g along -z,
 *  g_vec = (0, 0, -g). The track is the curve of the frames f (frames.h):
 *  its point, unit tangent T, curvature kappa, principal normal N, speed
 *  |d point / dt|, speed_rate, arclength s.
 *
 *  Speed. Either the frames' parameter t is time (o->timed = 1): v =
 *  f->speed (0 where the speed is zero within its bar: no tangent, a
 *  stop), dv/dt = f->speed_rate (and at a degenerate sample the normal
 *  acceleration is v^2 f->curvature_vector where the frames keep it, a
 *  measured track's best estimate, with the same bar as 0 would have). Or (o->timed = 0, "energy mode") the
 *  train runs along the track under gravity, rolling friction and drag:
 *    d(v^2/2)/ds = -g dz/ds - mu g |f_perp| - k v^2,
 *  mu = o->friction (the friction force is mu times the normal force the
 *  track exerts, g |f_perp| per unit mass), k = o->drag (1/m: a
 *  deceleration k v^2). Samples [0, o->lift_end) are a chain lift: v =
 *  o->v0 there, dv/dt = 0 (the chain supplies the force); the train is
 *  released at sample r = max(lift_end, 1) - 1 with speed v0 and then
 *    v_i^2 = v0^2 - 2 g (z_i - z_r) - 2 D_i,
 *  D the energy per unit mass lost to friction and drag, dD/ds = mu g
 *  |f_perp| + k v^2, D_r = 0. With mu = k = 0, D = 0 exactly: the speed is
 *  v^2 = v0^2 - 2 g (z - z_r) from the sampled heights themselves, exact to
 *  rounding (no integral of dz/ds). Otherwise D is integrated in s by the
 *  implicit trapezoid rule (the friction term, which depends on v^2
 *  through f_perp, by fixed-point iteration; the drag term solved exactly
 *  within the step): second order, local error ~ h^3/12 D''' per step of
 *  arclength h, so the relative error of v^2 is ~ (2 k h)^2 k s / 6 for
 *  drag over a length s and 0 (to rounding) for friction on a straight
 *  level track, where the integrand is constant. dv/dt = d(v^2/2)/ds =
 *  -g T_z - mu g |f_perp| - k v^2.
 *
 *  Time. time[i] = the time from sample 0, integral of ds / v. Between two
 *  samples v^2 is taken linear in s (the motion of constant acceleration),
 *  for which the integral is exactly 2 h / (v_i + v_{i+1}): finite when one
 *  end has v = 0 (the 1/sqrt singularity of 1/v at a stop is integrated
 *  exactly), where the trapezoid rule in 1/v would be infinite or badly
 *  wrong. Second order otherwise (relative error ~ (k h)^2 / 6 for drag).
 *  Timed mode: time[i] = t_i - t_0.
 *
 *  Stall. In energy mode, if v^2 <= 0 at a sample i > r (the train cannot
 *  get there), the train stops at the point s* between samples i-1 and i
 *  where the linear interpolant of v^2 is 0, at time t* = time[i-1] + 2
 *  (s* - s_{i-1}) / v_{i-1}; the summary reports stalled = 1, stall_sample
 *  = i, s*, t*. From sample i on, the arrays describe a train standing
 *  still there (as if held by brakes; it would in fact roll back, which is
 *  not modelled): speed = 0, dv/dt = 0, time = t*, the g-forces of rest
 *  (f = (0, 0, 1)) in the rider's frame. The summary's extremes and comfort
 *  counts cover only samples < stall_sample.
 *
 *  Specific force, in units of g: f = (a - g_vec) / g with the
 *  acceleration a = dv/dt T + v^2 kappa N (kappa N = 0 at degenerate
 *  samples: a straight track); a rider at rest on level ground feels
 *  f = (0, 0, 1). It is the force the seat and restraints exert on the
 *  rider per unit weight. f_perp = f - (f . T) T.
 *
 *  The rider's frame [T, left, up], right-handed (T x left = up):
 *    o->up given (e.g. the up vectors of a NoLimits 2 export): up_i is
 *      o->up[i] made exactly perpendicular to T_i (its T component removed,
 *      then normalised), left = up x T.
 *    else: the rotation-minimising frame (rmf_normal r_i, from
 *      fk_rmf_compute(f->point, f->T, ...); s_i = T_i x r_i) turned about
 *      T by the bank angle beta_i, up = cos(beta) r + sin(beta) s, chosen
 *      for zero lateral force: up along +-f_perp. The sign is continuous
 *      along the track (|beta_i - beta_{i-1}| <= pi/2, beta unwrapped), so
 *      a crest taken fast gives negative vertical g (airtime) instead of
 *      turning the rider over. At the first sample the sign gives
 *      up . z >= 0 (or up . r_0 > 0 if that is 0). Where |f_perp| <= its
 *      error bar (below; always where the bar is not finite) the direction
 *      of f_perp is noise: the previous sample's bank is kept (at the
 *      first sample, the bank that puts up closest to +z, or beta = 0 if T
 *      is vertical). beta is the right-handed angle
 *      about T: an inward bank in a LEFT turn is negative, as the chapter's
 *      roll phi = -30 deg is "banking left" (attitude.h).
 *
 *  Components, in g: g_vertical = f . up (positive pushes the rider into
 *  the seat), g_lateral = f . left (positive: the car pushes the rider to
 *  his LEFT, i.e. he feels thrown to the right, as in an unbanked left
 *  turn), g_longitudinal = f . T (positive: pushed forward by the seat
 *  back, as when accelerating).
 *
 *  Given tangents (o->front != NULL): the rider's direction T_i is
 *  o->front[i] normalised, with the bar o->front_error in place of the
 *  frames' tangent_error, everywhere the rider uses T: the pitch T_z of
 *  the energy equation, the projection of gravity, the rider's frame
 *  [T, left, up] and g_longitudinal = f . T. The acceleration keeps the
 *  frames' kappa N (perpendicular to the fitted T, which agrees with
 *  front within tangent_error + front_error on a consistent file). A
 *  designed track's tangents are exact to their printed digits, where a
 *  fitted tangent carries the fit's bias: on a lift (held, g_longitudinal
 *  = T_z) the bar falls from the fit's ~1e-2 near an arc's ends to
 *  front_error. fk_rider_front_disagreements counts the samples where the
 *  given and the fitted tangents disagree beyond both bars.
 *
 *  Heartline (o->heartline = H != 0): the forces at the rider's heart, the
 *  point p + H up, rather than at the track. That curve is differentiated
 *  as sampled data (fk_frames_from_samples, frames.h) in the track's
 *  parameter t, giving its speed S_h, speed_rate S_h', T_h, kappa_h, N_h.
 *  With sigma = dt/dtime = v / f->speed (1 when timed) the heart's
 *  velocity is sigma S_h T_h and its acceleration
 *    a_h = [S_h (dv/dt - sigma^2 S') / S + sigma^2 S_h'] T_h
 *          + (sigma S_h)^2 kappa_h N_h,     S = f->speed, S' = speed_rate,
 *  (d/dtime of sigma S_h, written so that it stays finite as v -> 0). The
 *  g components are then those of (a_h - g_vec) / g in the same rider
 *  frame. The heartline is differentiated at the frames' order with no
 *  smoothing (FK_SAMPLE_WINDOW_NONE: the samples are clean), which needs
 *  n >= fk_sample_min_points (28 at order 8). The bank is still chosen
 *  for zero lateral force at the track, so a heartline run can show
 *  lateral g where the bank rolls quickly; where a stretch of free fall
 *  (f_perp within its bar) ends and the bank snaps to the new direction of
 *  f_perp, the heartline has a
 *  kink and its forces there are not meaningful (keep H = 0 on such
 *  tracks, or give the up vectors).
 *
 *  Error bars (in g), to first order from the frames' own bars:
 *  curvature_error dk, frame_error dN (on |dN|) and tangent_error dT (on
 *  |dT|). The acceleration a = a_t T + v^2 kappa N errs by at most
 *  v^2 (c dk + kappa dN) + |a_t| dT, and the projection of gravity
 *  z - (z . T) T by 2 dT, so the bar on f_perp is
 *    (c v^2 dk + v^2 kappa dN + |a_t| dT) / g + 2 dT
 *    + 16 eps (1 + v^2 kappa / g) of rounding (four operations on vectors
 *      of that size, 4 eps each),
 *  c = 1 in energy mode (v^2 is exact when mu = k = 0); c = 5/3 when timed
 *  (v = f->speed has an error dv that frenet.h's curvature bar contains
 *  as 3 kappa dv / v, so the 2 v kappa dv of v^2 kappa is <= (2/3) v^2 dk).
 *  The same bar is reported for g_vertical and g_lateral (it bounds the
 *  error of each component of f_perp in a fixed frame) and, when timed,
 *  for g_longitudinal (speed_rate = alpha' . alpha'' / v errs like the
 *  normal part). In energy mode T_z cancels exactly from g_longitudinal =
 *  -mu |f_perp| - k v^2 / g, whose bar is mu times that of f_perp plus
 *  rounding; but where the train is held (on the chain lift, and standing
 *  after a stall) dv/dt = 0 and g_longitudinal = T_z, whose bar is dT plus
 *  rounding. Not included: the O(h^2) integration error of friction and
 *  drag. With the heartline: the same form with the heartline frames' own
 *  bars and speed (c = 5/3).
 *  Unverified samples: where an input bar is +inf or NaN (the frames
 *  cannot vouch for the sample) every bar it enters is +inf; a term whose
 *  factor is exactly 0 (no speed, no friction) takes no part.
 *
 *  Verdicts with bars. No claim of the summary rests on a value whose bar
 *  could overturn it (verdicts.h, fk_extreme and fk_verdict_beyond):
 *    extremes: the reported maximum of a g component is the sample with
 *      the largest g - e, the value that is certainly reached; the true
 *      maximum over the samples lies in [value - error, bound], bound the
 *      largest g + e (+inf with an unverified sample); could_exceed counts
 *      the samples whose bars reach beyond value + error, such as one
 *      with a larger g whose bar is larger than its margin over the
 *      others (it is left out of the extreme, and named as farthest when it
 *      reaches highest). The extreme is decided when could_exceed is 0.
 *      Minima likewise. An unverified sample is never an extreme.
 *    weightless: g_vertical < 0, the seat does not push the rider up (he
 *      floats, or the restraint holds him down). Certain where g_vertical
 *      + e < 0 (weightless[i] = 1); possible where the bar reaches 0,
 *      g_vertical - e < 0 <= g_vertical + e, or the sample is unverified
 *      (weightless_possible[i] = 1). Free fall, exactly 0 g, is possible,
 *      never certain: an equality cannot be decided by a bar.
 *    comfort: a sample is certainly beyond a limit when beyond it by more
 *      than its bar (g_vertical - e > +5, g_vertical + e < -1.5,
 *      |g_lateral| - e > 1.5), possibly when its bar reaches the limit or
 *      it is unverified; the two are counted apart, with the first of
 *      each. The ride is within the limits when no sample is even possibly
 *      beyond them, beyond them when one is certainly, else undecided.
 * ======================================================================
 */
#ifndef FRENETKIT_RIDER_H
#define FRENETKIT_RIDER_H

#include <stddef.h>

#include "frenetkit/verdicts.h"
#include "frenetkit/frames.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Standard gravity, m/s^2 (CGPM 1901, exact by definition). */
#define FK_STANDARD_GRAVITY 9.80665

/* Indicative comfort limits on the sustained specific force, in g. Such
 * numbers come from the acceleration envelopes of the ride-design standards
 * ASTM F2291 (USA) and EN 13814 (Europe), which depend on the duration of
 * the acceleration, its onset rate and the restraint; these three are a
 * common simplification of them (brief peaks beyond them are allowed by
 * the standards, sustained values are not): vertical between -1.5 g and
 * +5 g, lateral within +-1.5 g. They are not a substitute for the
 * standards. */
#define FK_COMFORT_G_VERTICAL_MAX 5.0
#define FK_COMFORT_G_VERTICAL_MIN (-1.5)
#define FK_COMFORT_G_LATERAL_MAX 1.5

typedef struct fk_rider_opts {
  double gravity;     /* g, m/s^2, finite and > 0 */
  int timed;          /* 1: the frames' parameter is time (s); 0: energy */
  double v0;          /* energy mode: speed at release, m/s, >= 0 (ignored
                         when timed) */
  double friction;    /* mu >= 0, dimensionless; 0 when timed */
  double drag;        /* k >= 0, 1/m; 0 when timed */
  size_t lift_end;    /* samples [0, lift_end) held at v0; <= n; 0 when
                         timed; lift_end >= 2 needs v0 > 0 */
  double heartline;   /* H, m, finite: the heart at p + H up; 0 = track */
  const fk_vec3 *up;  /* n track up vectors, or NULL: bank for zero lateral
                         force on the RMF (then rmf_normal is needed) */
  const fk_vec3 *front; /* n track tangents given with the track (e.g. the
                           Front vectors of a NoLimits 2 export), or NULL:
                           the frames' fitted T ("Given tangents" above) */
  double front_error;   /* the bar on |front_i - true T_i| (after
                           normalising), finite, >= 0; used with front */
} fk_rider_opts;

/* gravity = FK_STANDARD_GRAVITY, energy mode, everything else 0/NULL. */
fk_rider_opts fk_rider_opts_default(void);

/* Output arrays of n elements each, owned by the caller; any may be NULL
 * (not computed, or computed in scratch space when needed). */
typedef struct fk_rider {
  double *speed;          /* v, m/s */
  double *accel;          /* dv/dt, m/s^2 */
  double *time;           /* s, from sample 0 */
  double *g_vertical, *g_lateral, *g_longitudinal;            /* in g */
  double *g_vertical_error, *g_lateral_error, *g_longitudinal_error;
  fk_vec3 *force;         /* f in world coordinates, in g (at the heart
                             when heartline != 0) */
  fk_vec3 *up, *left;     /* the rider's frame with the track's T */
  double *bank;           /* beta, rad, unwrapped: the angle about T from
                             rmf_normal to up; needs rmf_normal */
  unsigned char *weightless; /* 1 where certainly weightless:
                                g_vertical + its bar < 0 (above) */
  unsigned char *weightless_possible; /* 1 where possibly: the bar reaches
                                         0 g, or the sample is unverified */
} fk_rider;

/* Samples for which a claim is certain, and for which it is possible (its
 * bar reaches the limit, or the sample is unverified; not counted as
 * certain), and the first of each (n if none). */
typedef struct fk_rider_count {
  size_t certain, possible;
  size_t first_certain, first_possible;
} fk_rider_count;

typedef struct fk_rider_summary {
  /* over the samples the train reaches (< stall_sample if stalled); the
     extremes as fk_extreme (verdicts.h, "Verdicts with bars" above), sample
     = n if none is verified */
  fk_extreme vertical_max, vertical_min;
  fk_extreme lateral_max, lateral_min;
  fk_extreme longitudinal_max, longitudinal_min;
  fk_extreme speed_max;   /* no bar: error 0, bound = value */
  double duration;        /* time at the last sample reached (or t*) */
  fk_rider_count weightless;
  /* beyond the comfort limits: g_vertical > FK_COMFORT_G_VERTICAL_MAX,
     < FK_COMFORT_G_VERTICAL_MIN, |g_lateral| > FK_COMFORT_G_LATERAL_MAX */
  fk_rider_count over_vertical_max, under_vertical_min, beyond_lateral;
  size_t unverified;      /* samples with a bar not finite */
  double max_g_error;     /* the largest g_vertical_error (+inf if one is
                             not finite) */
  /* stall (energy mode) */
  int stalled;
  size_t stall_sample;    /* first sample not reached; n if not stalled */
  double stall_arclength; /* s* (m from sample 0); 0 if not stalled */
  double stall_time;      /* t* (s); 0 if not stalled */
  size_t bad_sample;      /* on failure, the offending sample; else n */
  size_t borrowed_tangents; /* samples without a tangent (stops) that took
                               the nearest one's (see fk_rider_compute) */
} fk_rider_summary;

/* The rider's speed, time, frame and g-forces along the track f (see the
 * conventions above); sum may be NULL.
 *
 * Domain: f from fk_frames_compute or fk_frames_compute_into (also when it
 * returned FK_EDEGENERATE, e.g. a straight track: its frames are filled
 * in; its bars may be +inf or NaN), n >= 2. A sample without a tangent
 * (T = 0: a timed track that stops, alpha' = 0, has no direction there)
 * takes the nearest sample's, the earlier on a tie (a vehicle at rest
 * keeps the heading it stopped with), with tangent_error 2, so its bars
 * say the direction is unknown; sum->borrowed_tangents counts them; at
 * least one sample needs a tangent. rmf_normal: n vectors, needed
 * when o->up is NULL (else may be NULL), not parallel to T_i; o->up[i] not
 * parallel to T_i. Heartline: n >= fk_sample_min_points (sample_diff.h).
 *
 * Accuracy: see "Error bars" above; frictionless energy mode speeds are
 * exact to rounding, ~4 eps (v0^2 + 2 g |dz|) / v in v.
 *
 * Returns FK_OK, or FK_EINVAL (NULL f, o or out, n < 2, gravity not finite
 * and positive, v0, friction, drag < 0 or not finite, heartline not finite,
 * lift_end > n, lift_end >= 2 with v0 = 0, timed with friction, drag or
 * lift_end nonzero, front_error not finite or < 0 with front given,
 * rmf_normal NULL with o->up NULL, bank wanted without rmf_normal, an up
 * or rmf vector parallel to T, too few samples for the heartline), FK_EDEGENERATE (no sample has a tangent), FK_ENOMEM,
 * FK_ENONFINITE (a non-finite input value other than a bar, or a given
 * front vector that is not finite or shorter than 0.5);
 * sum->bad_sample names the sample behind an FK_EDEGENERATE, an up vector
 * parallel to T or a non-finite value. On failure the output arrays'
 * contents are undefined. */
fk_status fk_rider_compute(const fk_frames *f, const fk_vec3 *rmf_normal,
                           const fk_rider_opts *o, fk_rider *out,
                           fk_rider_summary *sum);

/* The samples where the given tangents front (n vectors, normalised here)
 * and the frames' fitted T disagree beyond both bars: |front_i/|front_i| -
 * T_i| > tangent_error_i + front_error (samples without a tangent, T = 0,
 * and those with a bar not finite are not counted). *first (may be NULL):
 * the first such sample, or n. A count > 0 says the file's tangents are
 * not those of its points (an edited file, or a fit whose bar is short);
 * 0 with f or front NULL. */
size_t fk_rider_front_disagreements(const fk_frames *f, const fk_vec3 *front,
                                    double front_error, size_t *first);

#ifdef __cplusplus
}
#endif
#endif
