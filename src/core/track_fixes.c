/* track_fixes.c -- the conventions of real position logs (merge repeated
 * fixes, drop what cannot be used, choose the parameter); the rules are
 * frenetkit/track_fixes.h's, applied in its order. */
#include "frenetkit/track_fixes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void note(fk_track_fix_event *e, long line, long ref_line) {
  if (e->count++ == 0) {
    e->line = line;
    e->ref_line = ref_line;
  }
}

/* Rule 4's "the same place" (header). */
static int same_place(fk_track_format f, fk_vec3 a, fk_vec3 b) {
  if (a.x == b.x && a.y == b.y && a.z == b.z) return 1;
  if (f != FK_TRACK_GEODETIC || a.x != b.x || a.z != b.z) return 0;
  if (fabs(a.x) == 90) return 1; /* a pole: any longitude */
  /* 10 and 370 degrees: one place. The difference is exact whenever the
   * exact one is a multiple of 360 (a representable result is not
   * rounded); otherwise it can round to one only within the longitudes'
   * own rounding (1e-13 degree near 360, nanometres), which is the same
   * place for any receiver. fmod is exact. */
  double d = a.y - b.y;
  return isfinite(d) && fmod(d, 360.0) == 0;
}

/* Rule 1: the time verdict over all fixes, into r (time, time_missing,
 * backwards, time_equal). Returns 1 if the times are usable. */
static int time_verdict(const fk_track_table *t, fk_track_fixes *r) {
  r->time_equal = NAN;
  if (!t->has_time || !t->time) {
    r->time = FK_TRACK_TIME_NONE;
    return 0;
  }
  size_t nfin = 0, prev = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < t->n; i++) {
    double ti = t->time[i];
    if (isnan(ti)) {
      note(&r->time_missing, t->line[i], 0);
      continue;
    }
    if (nfin > 0 && ti < t->time[prev]) note(&r->backwards, t->line[i], t->line[prev]);
    lo = fmin(lo, ti);
    hi = fmax(hi, ti);
    prev = i;
    nfin++;
  }
  if (nfin == 0) {
    /* No fix has a time: as if there were no column; nothing is missing
     * relative to the others. */
    r->time_missing = (fk_track_fix_event){0, 0, 0};
    r->time = FK_TRACK_TIME_NONE;
    return 0;
  }
  if (r->time_missing.count) r->time = FK_TRACK_TIME_MISSING;
  else if (nfin >= 2 && lo == hi) r->time = FK_TRACK_TIME_EQUAL;
  else if (r->backwards.count) r->time = FK_TRACK_TIME_BACKWARDS;
  else r->time = FK_TRACK_TIME_USED;
  if (nfin >= 2 && lo == hi) r->time_equal = lo;
  return r->time == FK_TRACK_TIME_USED;
}

/* The first line rule 2 blames when time was asked for but is unusable. */
static long time_fault_line(const fk_track_fixes *r) {
  switch (r->time) {
  case FK_TRACK_TIME_MISSING: return r->time_missing.line;
  case FK_TRACK_TIME_BACKWARDS: return r->backwards.line;
  default: return 0;
  }
}

static void move_row(fk_track_table *t, size_t to, size_t from) {
  if (to == from) return;
  t->p[to] = t->p[from];
  t->line[to] = t->line[from];
  if (t->time) t->time[to] = t->time[from];
  if (t->front) t->front[to] = t->front[from];
  if (t->left) t->left[to] = t->left[from];
  if (t->up) t->up[to] = t->up[from];
}

fk_status fk_track_fixes_apply(fk_track_table *t, fk_track_parameter want,
                               fk_track_fixes *r) {
  if (!r) return FK_EINVAL;
  memset(r, 0, sizeof *r);
  r->time_equal = NAN;
  if (!t || t->n == 0 || !t->p || !t->line || (int)want < FK_TRACK_PARAMETER_AUTO ||
      (int)want > FK_TRACK_PARAMETER_ARCLENGTH)
    return FK_EINVAL;
  r->n_in = t->n;
  const int timed = t->has_time && t->time;
  for (size_t i = 0; i < t->n; i++) {
    fk_vec3 p = t->p[i];
    if (!isfinite(p.x) || !isfinite(p.y) || isinf(p.z) || (timed && isinf(t->time[i]))) {
      r->bad_line = t->line[i];
      return FK_ENONFINITE;
    }
  }
  int usable = time_verdict(t, r);
  if (want == FK_TRACK_PARAMETER_TIME && !usable) {
    r->bad_line = time_fault_line(r);
    r->parameter = FK_TRACK_PARAMETER_TIME;
    return FK_EINVAL;
  }
  if (usable && want == FK_TRACK_PARAMETER_ARCLENGTH) r->time = FK_TRACK_TIME_NOT_ASKED;
  r->parameter = usable && want != FK_TRACK_PARAMETER_ARCLENGTH ? FK_TRACK_PARAMETER_TIME
                                                                : FK_TRACK_PARAMETER_ARCLENGTH;
  const int by_time = r->parameter == FK_TRACK_PARAMETER_TIME;

  /* Rule 3: heights. */
  size_t have_h = 0;
  for (size_t i = 0; i < t->n; i++) have_h += !isnan(t->p[i].z);
  if (have_h == 0) {
    r->flat = 1;
    for (size_t i = 0; i < t->n; i++) t->p[i].z = 0;
  }

  /* Rule 4 (and 3's drops), compacting in place: m rows kept so far, the
   * last of them at m - 1. */
  size_t m = 0;
  for (size_t i = 0; i < t->n; i++) {
    if (isnan(t->p[i].z)) {
      note(&r->no_height, t->line[i], 0);
      continue;
    }
    if (m > 0) {
      size_t k = m - 1;
      int place = same_place(t->format, t->p[i], t->p[k]);
      if (by_time && t->time[i] == t->time[k]) {
        note(place ? &r->repeated : &r->same_time, t->line[i], t->line[k]);
        continue;
      }
      if (!by_time && place) {
        int later = timed && !isnan(t->time[i]) && !isnan(t->time[k]) &&
                    t->time[i] != t->time[k];
        note(later ? &r->stationary : &r->repeated, t->line[i], t->line[k]);
        continue;
      }
    }
    move_row(t, m++, i);
  }
  t->n = m;
  r->n_out = m;
  if (!by_time && t->time) {
    free(t->time);
    t->time = NULL;
    t->has_time = 0;
  }
  return FK_OK;
}

fk_status fk_track_fixes_merge_zero_chords(fk_track_table *t, fk_track_fixes *r) {
  if (!t || !r) return FK_EINVAL;
  if (r->parameter == FK_TRACK_PARAMETER_TIME || t->n == 0) return FK_OK;
  size_t m = 1;
  for (size_t i = 1; i < t->n; i++) {
    fk_vec3 a = t->p[i], b = t->p[m - 1];
    if (a.x == b.x && a.y == b.y && a.z == b.z) {
      note(&r->repeated, t->line[i], t->line[m - 1]);
      continue;
    }
    move_row(t, m++, i);
  }
  t->n = m;
  r->n_out = m;
  return FK_OK;
}

int fk_track_parameter_parse(const char *s, fk_track_parameter *out) {
  static const fk_track_parameter all[] = {FK_TRACK_PARAMETER_AUTO, FK_TRACK_PARAMETER_TIME,
                                           FK_TRACK_PARAMETER_ARCLENGTH};
  if (!s || !out) return -1;
  for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
    if (strcmp(s, fk_track_parameter_name(all[k])) == 0) {
      *out = all[k];
      return 0;
    }
  return -1;
}

const char *fk_track_parameter_name(fk_track_parameter p) {
  switch (p) {
  case FK_TRACK_PARAMETER_AUTO: return "auto";
  case FK_TRACK_PARAMETER_TIME: return "time";
  case FK_TRACK_PARAMETER_ARCLENGTH: return "arclength";
  }
  return "unknown";
}

const char *fk_track_time_state_text(fk_track_time_state s) {
  switch (s) {
  case FK_TRACK_TIME_USED: return "time";
  case FK_TRACK_TIME_NONE: return "no time stamps";
  case FK_TRACK_TIME_NOT_ASKED: return "arc length asked for";
  case FK_TRACK_TIME_MISSING: return "time stamps missing on some fixes";
  case FK_TRACK_TIME_EQUAL: return "time stamps all equal";
  case FK_TRACK_TIME_BACKWARDS: return "time goes backwards";
  }
  return "unknown";
}

static double coord(fk_vec3 v, int c) { return c == 0 ? v.x : c == 1 ? v.y : v.z; }

/* 1 if coordinate c of every p[i] is a multiple of 10^-d. */
static int on_lattice(const fk_vec3 *p, size_t n, int c, int d) {
  const double scale = pow(10.0, d);
  for (size_t i = 0; i < n; i++) {
    const double x = coord(p[i], c) * scale;
    if (!(fabs(x - nearbyint(x)) <= 1e-3)) return 0;
  }
  return 1;
}

fk_vec3 fk_track_quantum(const fk_vec3 *p, size_t n) {
  double q[3] = {0, 0, 0};
  for (int c = 0; c < 3 && n > 0; c++) {
    size_t j = 1;
    while (j < n && coord(p[j], c) == coord(p[0], c)) j++;
    if (j == n) continue; /* one value: its rounding is one shift, no derivative sees it */
    for (int d = 0; d <= 12; d++)
      if (on_lattice(p, n, c, d)) {
        q[c] = pow(10.0, -d);
        break;
      }
  }
  return (fk_vec3){q[0], q[1], q[2]};
}

/* The fixes at which coordinate c moves by less than 10 quanta q. */
static int slowly_changing(const fk_track_table *tab, int c, double q) {
  size_t slow = 0;
  for (size_t i = 1; i < tab->n; i++) {
    const fk_vec3 a = tab->p[i], b = tab->p[i - 1];
    const double d = c == 0 ? a.x - b.x : c == 1 ? a.y - b.y : a.z - b.z;
    slow += fabs(d) < 10 * q;
  }
  return q > 0 && 10 * slow > tab->n;
}

fk_vec3 fk_track_slow_quantum(const fk_track_table *t, fk_vec3 q) {
  return (fk_vec3){slowly_changing(t, 0, q.x) ? q.x : 0, slowly_changing(t, 1, q.y) ? q.y : 0,
                   slowly_changing(t, 2, q.z) ? q.z : 0};
}
