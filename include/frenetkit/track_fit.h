/* frenetkit/track_fit.h -- the frames of a measured track on its own
 * parameter: its time, or its arc length, which noisy points do not give
 * directly.
 *
 * Index
 *   typedef enum fk_track_fit_parameter fk_track_fit_parameter;
 *   typedef struct fk_track_fit fk_track_fit;
 *   size_t fk_track_chord_length(const fk_vec3 *p, size_t n, double *t);
 *   fk_status fk_track_frames(const fk_track_table *tab, int timed,
 *                             double time_origin, fk_sample_opts *o,
 *                             fk_frames *out, fk_sample_info *info,
 *                             fk_track_fit *fit);
 *
 * Arc length. The first fit is on the chord length of the points; where it
 * smoothed (info->smoothed), the final fit is on the chord length of its
 * fitted positions. The noise of the points is in their chords (a chord of
 * noisy points is longer than the curve's by ~sigma^2 / h and jitters by
 * ~sigma), not in the smooth curve's, and a parameter with the noise in it
 * moves the points along the curve (sample_diff.h, "Parameter"). The chord
 * of the fitted positions is the arc length to O(h^2 kappa^2) relative,
 * which no frame depends on (they are invariant under a change of
 * parameter); only its smoothness matters. Without smoothing the fitted
 * positions are the points to rounding, and the second fit would be the
 * first.
 */
#ifndef FRENETKIT_TRACK_FIT_H
#define FRENETKIT_TRACK_FIT_H

#include <stddef.h>

#include "frenetkit/frames.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/status.h"
#include "frenetkit/track.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fk_track_fit_parameter {
  FK_TRACK_FIT_TIME = 0,          /* the time column, from time_origin */
  FK_TRACK_FIT_CHORD_LENGTH,      /* the chords of the points */
  FK_TRACK_FIT_FITTED_CHORD_LENGTH /* the chords of the first fit's positions */
} fk_track_fit_parameter;

typedef struct fk_track_fit {
  fk_track_fit_parameter parameter; /* what the frames' t is */
  size_t bad_chord;   /* < n: the first point whose chord does not advance
                         the chord length (then FK_EINVAL, nothing fitted) */
  double bad_chord_at; /* the chord length before it */
  size_t fitted_fault; /* < n: the first fitted position whose chord is zero
                          (the first fit is kept: chord length) */
} fk_track_fit;

/* "time", "chord_length", "fitted_chord_length"; "unknown" else. */
const char *fk_track_fit_parameter_name(fk_track_fit_parameter p);

/* t[i] = the cumulative chord length of p from t[0] = 0 (p: n >= 1
 * points). Returns 0, or the first i >= 1 whose chord does not advance it
 * (a zero chord: then it cannot be a parameter; t is filled up to i). */
size_t fk_track_chord_length(const fk_vec3 *p, size_t n, double *t);

/* The frames of tab's points (fk_frames_from_samples_into into out, which
 * must hold tab->n samples) on their time (timed = 1: t = time - time_origin,
 * time_origin finite or NaN for 0) or their arc length as above. With
 * o->closed, o->period is set here to the span of the parameter (the last
 * row is the first's repeat, track_loop.h). Returns what
 * fk_frames_from_samples_into returns (FK_EDEGENERATE: no sample has a
 * frame; the rest are filled in), FK_EINVAL with fit->bad_chord < n for a
 * zero chord, FK_ENOMEM. fit->parameter and fit->fitted_fault say which
 * parameter was used. */
fk_status fk_track_frames(const fk_track_table *tab, int timed, double time_origin,
                          fk_sample_opts *o, fk_frames *out, fk_sample_info *info,
                          fk_track_fit *fit);

#ifdef __cplusplus
}
#endif

#endif
