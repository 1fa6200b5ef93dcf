/* track_fit.c -- a measured track's frames on its time or arc length
 * (track_fit.h). */
#include "frenetkit/track_fit.h"

#include <math.h>
#include <stdlib.h>

#include "frenetkit/vec3.h"

const char *fk_track_fit_parameter_name(fk_track_fit_parameter p) {
  switch (p) {
  case FK_TRACK_FIT_TIME: return "time";
  case FK_TRACK_FIT_CHORD_LENGTH: return "chord_length";
  case FK_TRACK_FIT_FITTED_CHORD_LENGTH: return "fitted_chord_length";
  }
  return "unknown";
}

size_t fk_track_chord_length(const fk_vec3 *p, size_t n, double *t) {
  if (n) t[0] = 0;
  for (size_t i = 1; i < n; i++) {
    t[i] = t[i - 1] + fk_vec3_dist(p[i], p[i - 1]);
    if (!(t[i] > t[i - 1])) return i;
  }
  return 0;
}

fk_status fk_track_frames(const fk_track_table *tab, int timed, double time_origin,
                          fk_sample_opts *o, fk_frames *out, fk_sample_info *info,
                          fk_track_fit *fit) {
  if (!tab || !o || !out || !fit || tab->n < 1 || (timed && !tab->time)) return FK_EINVAL;
  const size_t n = tab->n;
  fit->bad_chord = fit->fitted_fault = n;
  double *t = malloc(n * sizeof *t), *t2 = NULL;
  if (!t) return FK_ENOMEM;
  fk_status st = FK_OK;
  if (timed) {
    for (size_t i = 0; i < n; i++) t[i] = isnan(time_origin) ? tab->time[i] : tab->time[i] - time_origin;
    fit->parameter = FK_TRACK_FIT_TIME;
  } else {
    const size_t bad = fk_track_chord_length(tab->p, n, t);
    fit->parameter = FK_TRACK_FIT_CHORD_LENGTH;
    if (bad) {
      fit->bad_chord = bad;
      fit->bad_chord_at = t[bad - 1];
      st = FK_EINVAL;
    }
  }
  if (st == FK_OK) {
    /* closed: the last sample is the first's repeat, one period on, and
     * the period is exactly the span the fit sees */
    o->period = o->closed ? t[n - 1] - t[0] : 0;
    st = fk_frames_from_samples_into(t, tab->p, o, out, info);
  }
  if ((st == FK_OK || st == FK_EDEGENERATE) && !timed && info && info->smoothed) {
    if (!(t2 = malloc(n * sizeof *t2))) {
      st = FK_ENOMEM;
    } else {
      const size_t bad = fk_track_chord_length(out->point, n, t2);
      if (bad) {
        fit->fitted_fault = bad; /* keep the first fit */
      } else {
        fit->parameter = FK_TRACK_FIT_FITTED_CHORD_LENGTH;
        if (o->closed) o->period = t2[n - 1] - t2[0];
        st = fk_frames_from_samples_into(t2, tab->p, o, out, info);
      }
    }
  }
  free(t);
  free(t2);
  return st;
}
