/* frenetkit/track_loop.h -- whether a measured track is a closed circuit,
 * and its loop closed in the table, so that frames.h's closed fit
 * (fk_sample_opts.closed) takes it as one period.
 *
 * Index
 *   typedef struct fk_track_ends fk_track_ends;
 *   fk_status fk_track_ends_measure(const fk_track_table *t, int timed,
 *                                   fk_vec3 half_quantum, fk_track_ends *e);
 *   fk_status fk_track_loop_close(fk_track_table *t, const fk_track_ends *e);
 *
 * "The last fix repeats the first within the noise" when |p_last -
 * p_first| is at most FK_TRACK_ENDS_NOISE_K times the deviation of the
 * difference of two independent fixes, sqrt(|sigma_first|^2 +
 * |sigma_last|^2), sigma the noise measured per component over the first
 * and the last 64 fixes (sample_diff.h's probes at order 2, the least
 * affected by the track's own shape), plus twice the rounding bound (each
 * end may be off by it), AND at most FK_TRACK_ENDS_CHORDS median chords.
 * K = 4: for Gaussian noise alike in the components, |d|^2 over that
 * variance is chi-square with 3 degrees of freedom divided by 3, which
 * exceeds K^2 = 16 with probability 2e-10; that leaves room for the noise
 * level's own error (~10% from 64 probes) and for a receiver's bias
 * drifting between the start and the finish. Half a chord: a last fix
 * nearer the first than half a step is where the first is, not where the
 * sample after the last would be (a step on); without it a genuine last
 * sample a step before the start is taken for a repeat wherever the noise
 * bound exceeds a step (tests/cli/test_cmd_track_closed.py's loop: 0.3 m of
 * noise, the last fix 2.0 m before the first, the bound 2.7 m), and moving
 * it onto the first would fold two steps into one.
 *
 * Closing (fk_track_loop_close): a closed track ends with the first fix
 * again, one period on, which the closed fit takes as the repeat of sample
 * 0 (the polyline, the frames and the lift close):
 *   - the last fix repeats the first: it becomes the repeat, at its own
 *     time (the time the loop took), with the first fix's position exactly;
 *   - else the first fix is appended after the last, at the last time plus
 *     the median time step (the receiver's rate), its line the first's.
 * The front, left and up vectors (NoLimits 2) follow the positions.
 */
#ifndef FRENETKIT_TRACK_LOOP_H
#define FRENETKIT_TRACK_LOOP_H

#include "frenetkit/status.h"
#include "frenetkit/track.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FK_TRACK_ENDS_NOISE_K 4.0
#define FK_TRACK_ENDS_CHORDS 0.5
/* Ends further apart than this many median chords: closing them is a jump
 * (a step up to 3 times the usual one is a speed change or a dropped fix),
 * which a report should say. */
#define FK_TRACK_ENDS_FAR_STEPS 3.0

typedef struct fk_track_ends {
  double apart;        /* |p_last - p_first|, in the table's units */
  double noise;        /* the bound it is held against (above) */
  double median_chord; /* of the fixes' chords */
  double median_dt;    /* of the positive time steps (0 if untimed) */
  int last_repeats;    /* apart <= noise and <= FK_TRACK_ENDS_CHORDS chords */
} fk_track_ends;

/* The ends of t (n >= 2 rows, positions in metres after any conversion):
 * how far apart, against what noise, whether the last repeats the first.
 * timed: the time column is the parameter (its steps give median_dt and
 * the probes' parameter), else the chord length. half_quantum: the
 * rounding bound of the coordinates (fk_sample_opts.half_quantum), 0 if
 * none. The noise is measured only where the parameter increases (else it
 * is the rounding term alone). FK_OK, FK_EINVAL (t or e NULL, n < 2),
 * FK_ENOMEM. */
fk_status fk_track_ends_measure(const fk_track_table *t, int timed, fk_vec3 half_quantum,
                                fk_track_ends *e);

/* Close the loop of t as described above, from e (fk_track_ends_measure of
 * the same t): the last row becomes the first's repeat if e->last_repeats,
 * else a row is appended (t->n grows by one). FK_OK, FK_EINVAL (NULL),
 * FK_ENOMEM (then t is unchanged but may hold larger arrays). */
fk_status fk_track_loop_close(fk_track_table *t, const fk_track_ends *e);

#ifdef __cplusplus
}
#endif

#endif
