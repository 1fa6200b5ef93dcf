/* frenetkit/frames.h -- a curve sampled into Frenet frames, quaternions and
 * rotation vectors.
 *
 *   fk_status fk_frames_compute(fk_alpha_fn alpha, const void *ctx,
 *                               double t0, double t1, size_t n, int order,
 *                               fk_frames *out);
 *   fk_status fk_frames_compute_into(fk_alpha_fn alpha, const void *ctx,
 *                                    double t0, double t1, int order,
 *                                    fk_frames *out, double *bad_t);
 *   fk_status fk_frames_from_samples(const double *t, const fk_vec3 *p, size_t n,
 *                                    const fk_sample_opts *o, fk_frames *out,
 *                                    fk_sample_info *info);
 *   fk_status fk_frames_from_samples_into(const double *t, const fk_vec3 *p,
 *                                         const fk_sample_opts *o, fk_frames *out,
 *                                         fk_sample_info *info);
 *   void fk_frames_free(fk_frames *f);
 *
 * Samples t_i = t0 + i (t1 - t0) / (n - 1), i = 0..n-1. At each:
 *   alpha and its derivatives (diff.h, order `order`), the frame and its
 *   curvature and torsion with error bars (frenet.h);
 *   the speed and the arclength s(t_i), a quadrature of the speed: the
 *   trapezoid rule with the end correction from the speed's derivative,
 *   h/2 (v0 + v1) + h^2/12 (v0' - v1'), fourth order (error ~ h^4/720 v'''')
 *   and not a sum of chord lengths;
 *   q_i, the unit quaternion of F_i (fk_quat_from_mat3), made sign-continuous
 *   along the curve: q_i . q_j >= 0 for consecutive regular samples j < i,
 *   q_0 with a >= 0; this lift is what tells the two homotopy classes of a
 *   closed rotation curve apart (section 23.5, Exercise 12);
 *   the rotation vector x_i = log F_i in B3(pi) (Corollary 23.14).
 * Degenerate samples (frenet.h) carry zeros in N, B, quaternion, rotation
 * vector, Darboux vector and torsion, and degenerate = 1; the lift skips
 * them.
 *
 * Step (step.h, pilots.h): 17 pilots at the middles of equal parts of
 * [t0, t1] each search for their best verified step, evaluating alpha only
 * inside [t0, t1]. Where their steps agree within a factor 4, one step h
 * serves the whole curve: their lower quartile (a smaller step costs only
 * rounding). When h is at least seven sample spacings it is rounded to a
 * whole, even number k of spacings (within 1/7) and alpha is evaluated once
 * per sample, on the samples extended by R k past each end (R =
 * fk_diff_half_width), kept in a ring of 2 R k + 1: the stencils and the
 * check's midpoints then consist of samples. Otherwise alpha is evaluated on
 * each stencil. Where the pilots disagree (a curve whose scale varies, the
 * twisted cubic over a wide range), more pilots are placed where neighbours
 * differ by more than a factor 2, and every sample searches its own step
 * from above its neighbouring pilots'. Either way the step does not depend
 * on n, nor on where t is: it is found, not assumed from a length scale.
 *
 * Verification: every sample's jet passes diff.h's check, or its step
 * shrinks (fk_step_search from h / 2^(1/2)); a sample where no step
 * verifies keeps its best attempt's values with unverified = 1 and
 * curvature_error, torsion_error, tangent_error and frame_error = +inf.
 *
 * Where alpha is evaluated: on [t0 - R h, t1 + R h] (and at the midpoints
 * of the stencils). Where alpha is not finite at a node past an end (a
 * formula defined on [t0, t1] only, sqrt(1 - t) on [0, 1]), the stencils of
 * the samples near that end are made one-sided, inside [t0, t1]. alpha must
 * be finite on [t0, t1] itself: FK_ENONFINITE otherwise, with the t inside
 * the range where it is not.
 *
 * Threads: the samples are split into contiguous chunks, one per thread
 * of fk_threads() (threads.h: 1 unless the program sets more), at least
 * 20000 samples each; alpha must then be safe to call from several
 * threads at once (the catalog's are). The lifts of the chunks are joined
 * afterwards, so the result does not depend on the number of threads.
 */
#ifndef FRENETKIT_FRAMES_H
#define FRENETKIT_FRAMES_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

/* A sample costs ~210 bytes of frames, and ~620 more as a 12-sided tube:
 * 10^7 samples fit in 10 GB; more is refused rather than left to swap. */
#define FK_FRAMES_MAX_SAMPLES 10000000u

typedef enum fk_step_mode {
  FK_STEP_GRID,      /* one h, stencils on the (extended) sample grid */
  FK_STEP_DIRECT,    /* one h, alpha evaluated on each stencil */
  FK_STEP_PER_SAMPLE, /* fk_step_search at every sample */
  FK_STEP_WINDOW      /* a sampled track (fk_frames_from_samples): fits on
                         windows of 2k + 1 samples */
} fk_step_mode;

typedef struct fk_frames {
  size_t n;
  int order;
  fk_step_mode step_mode;
  double step;        /* h; the one at the middle for FK_STEP_PER_SAMPLE; for
                         FK_STEP_WINDOW the middle window's half-span */
  size_t grid_stride; /* k for FK_STEP_GRID and FK_STEP_WINDOW, else 0 */
  /* per sample (arrays of n) */
  double *t;
  fk_vec3 *point, *T, *N, *B;
  double *curvature, *torsion, *curvature_error, *torsion_error;
  double *speed, *arclength;
  double *speed_rate; /* d|alpha'|/dt: with speed, T, N and curvature it gives
                         alpha'' = speed_rate T + speed^2 curvature N */
  double *tangent_error, *frame_error; /* bounds on |dT| and on |dN|, |dB|
                                          (frenet.h's T_error and N_error;
                                          frame_error = tangent_error where
                                          degenerate) */
  fk_quat *quaternion;
  fk_vec3 *rotation_vector;
  fk_vec3 *darboux; /* tau T + kappa B: the frame's angular velocity per unit
                       arclength (T' = w x T, N' = w x N, B' = w x B with ' =
                       d/ds); Exercise 11's x = (tau, 0, kappa) v is v times it
                       in the frame's own coordinates */
  unsigned char *degenerate;
  unsigned char *unverified; /* 1 where no step passed the check (diff.h):
                                curvature_error, torsion_error, tangent_error
                                and frame_error are then +infinity */
  double *half_span; /* the jet's h: the step (curves), or the half-span of
                        the sample's window in parameter units (tracks) */
  fk_vec3 *curvature_vector; /* kappa N = dT/ds, (alpha' x alpha'') x alpha' /
                        |alpha'|^4, wherever T exists (0 where it does not),
                        also at degenerate samples: there its direction is
                        noise and its length within curvature_error of the
                        truth (frenet.h's bar bounds |d(alpha' x alpha'')|),
                        which is what a rider's normal acceleration v^2
                        kappa N needs on a measured track. NULL: not kept
                        (callers' own arrays, fk_frames_compute_into) */
  /* summary */
  size_t degenerate_count, unverified_count;
  double so3_residual_max; /* max over regular samples of fk_so3_residual */
  /* Optional, set by the caller of fk_frames_compute_into or
   * fk_frames_from_samples_into (NULL: none): called now and then (every
   * 64 samples of the first thread's share) from the calling thread with
   * the fraction of the samples done, 0..1, and progress_ctx. */
  void (*progress)(double fraction, void *ctx);
  void *progress_ctx;
} fk_frames;

/* Returns FK_OK, or: FK_EINVAL (n < 2, n > FK_FRAMES_MAX_SAMPLES, t0 >= t1,
 * a bound not finite, order not 2/4/6/8), FK_ENOMEM, FK_ENONFINITE (alpha is
 * NaN or infinite at some node: *bad_t, if not NULL, gets that t),
 * FK_EDEGENERATE (no sample has a frame: the frames are still filled in, so
 * the caller may report them). On failure other than FK_EDEGENERATE, out is
 * left empty (all NULL) and needs no free. */
fk_status fk_frames_compute(fk_alpha_fn alpha, const void *ctx, double t0,
                            double t1, size_t n, int order, fk_frames *out,
                            double *bad_t);

/* The same into arrays the caller owns: out->n and every array of out
 * (n elements each) must be set; the summary fields are filled in. This
 * lets the arrays be the output file's own buffers (frames_vtp.h), so
 * nothing is copied. Same returns; on failure the arrays' contents are
 * undefined. */
fk_status fk_frames_compute_into(fk_alpha_fn alpha, const void *ctx, double t0,
                                 double t1, int order, fk_frames *out,
                                 double *bad_t);

/* Frames of a sampled track: points p[i] at parameters t[i], i < n, t
 * strictly increasing (time, or the cumulative chord length of the points;
 * any units, non-uniform spacing), each sample's jet from the window fit of
 * sample_diff.h (order o->order, window o->half_window: AUTO, NONE or a
 * given k; with o->order FK_SAMPLE_ORDER_AUTO each sample takes the order
 * of 2, 4, 6, 8 whose window gives the smallest fk_sample_score, each
 * order's noise pooled by its own probe; out->order is then the order
 * most samples took, info->order_count how many took each, and the cost
 * is the sum of the orders'), then exactly as fk_frames_compute: frame, curvature, torsion
 * and their bars (frenet.h), speed, speed_rate and arclength (the same
 * quadrature, on the given t), the sign-continuous quaternion lift,
 * rotation vector, Darboux vector, degenerate flags; so every consumer of
 * fk_frames works unchanged. out->t is the given t; out->point is the
 * fitted position (the jet's d[0]): for clean data the data to within the
 * bar err[0] (rounding), for smoothed data the smoothed curve the frames
 * belong to. out->step is the median half-span of the windows (in units
 * of t), step_mode FK_STEP_DIRECT, grid_stride the half window used.
 * Accuracy: the bars cover the true error as in diff.h (measured on the
 * helix, twisted cubic and Viviani's curve, uniform and jittered, clean,
 * quantised and noisy: tests/core/test_frames_samples.c, README).
 * Threads as fk_frames_compute (chunks of whole 64-sample blocks): the
 * result does not depend on their number.
 * Closed tracks (o->closed = 1, o->period = P): the samples are one period
 * of a closed curve, alpha(t + P) = alpha(t), sample n standing at t[0] + P
 * at p[0]. Every sample's window is centred: the fit runs on the periodic
 * extension (the last m samples moved to t - P before the first, the
 * first m to t + P after the last, more than once round if m exceeds n;
 * m the widest half window any candidate takes, (n - 1) / 2 for AUTO, so
 * that no window holds a sample twice: a window is at most the n samples
 * of one period, as on an open track; before the first sample m is
 * rounded up to a multiple of 64, keeping the blocks and the threads'
 * independence), the noise pooled over its blocks of 64; out keeps the n
 * samples' results. There are no ends: no one-sided window, the first and
 * last samples bounded like any other (tests/core/test_frames_closed.c:
 * Viviani's curve and the trefoil, clean and noisy, every sample within
 * its bar, the ends no worse than the rest and 2.9 to 150 times better than
 * an open fit's; the same values, within the bars, whichever sample
 * comes first). The arclength is integrated over the n samples, from
 * s(t[0]) = 0. To close the polyline, end the track with its first sample
 * again: t[n-1] = t[0] + P exactly (P = t[n-1] - t[0]) and p[n-1] = p[0];
 * that sample is then not fitted but gets sample 0's results (position,
 * frame, curvature, torsion, bars), with its quaternion continuing the lift
 * (+-q_0: whether the lift closes is the loop's homotopy class, section
 * 23.5) and the arclength there the loop's length, so that the closure
 * (checks.h) is exact and the RMF's holonomy (rmf.h) is defined; the
 * other n - 1 samples must be at least fk_sample_min_points(o). Open
 * tracks (o->closed = 0) ignore o->period.
 * Returns FK_OK, or: FK_EINVAL (o invalid, n < fk_sample_min_points(o) or
 * n > FK_FRAMES_MAX_SAMPLES, t not strictly increasing: info->bad_index is
 * the first i with t[i] <= t[i-1], or n for the options/count; closed not
 * 0 or 1; closed with a period not finite and positive, or P < t[n-1] -
 * t[0], or a gap P - (t[n-1] - t[0]) lost in the rounding of t: bad_index
 * n; P = t[n-1] - t[0] with p[n-1] != p[0]: bad_index n - 1),
 * FK_ENONFINITE (t[i] or p[i] NaN or infinite: info->bad_index = i; the
 * first fault in index order wins), FK_ENOMEM, FK_EDEGENERATE (no sample
 * has a frame, e.g. a straight track: the frames are still filled in).
 * info may be NULL; on FK_OK / FK_EDEGENERATE it gets the window used and
 * the measured noise. On failure other than FK_EDEGENERATE, out is left
 * empty (all NULL) and needs no free. */
fk_status fk_frames_from_samples(const double *t, const fk_vec3 *p, size_t n,
                                 const fk_sample_opts *o, fk_frames *out,
                                 fk_sample_info *info);

/* The same into arrays the caller owns (as fk_frames_compute_into: out->n
 * and every array set); same returns, on failure the arrays' contents are
 * undefined. */
fk_status fk_frames_from_samples_into(const double *t, const fk_vec3 *p,
                                      const fk_sample_opts *o, fk_frames *out,
                                      fk_sample_info *info);

/* Free the arrays of frames made by fk_frames_compute (not those of
 * fk_frames_compute_into, which belong to the caller); accepts a zeroed or
 * already freed struct. */
void fk_frames_free(fk_frames *f);

#endif
