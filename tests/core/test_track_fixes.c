/* test_track_fixes.c -- the conventions of real logs (track_fixes.h): each
 * rule on a table built by hand, with the counts, the lines and the rows
 * that must remain; the time verdict's every state; the edge cases (a pole,
 * longitudes 360 apart, no heights, one fix, bad values); and a property:
 * a clean log with repeated and same-time fixes inserted at random (fixed,
 * printed seed) must come back as the clean log, row for row.
 *
 * Truths: the rows a rule must keep and the counts it must report are
 * written out by hand from the header's rules, not computed by the module. */
#include "frenetkit/track_fixes.h"
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A table of n rows on lines 2, 3, ...: time[i] (NULL: no column) and
 * p[i], malloc'd so fk_track_table_free releases it. */
static fk_track_table make(fk_track_format f, size_t n, const double *time,
                           const fk_vec3 *p) {
  fk_track_table t = {0};
  t.format = f;
  t.n = n;
  t.p = malloc(n * sizeof *t.p);
  t.line = malloc(n * sizeof *t.line);
  if (!t.p || !t.line) abort();
  memcpy(t.p, p, n * sizeof *p);
  for (size_t i = 0; i < n; i++) t.line[i] = (long)i + 2;
  if (time) {
    t.has_time = 1;
    t.time = malloc(n * sizeof *t.time);
    if (!t.time) abort();
    memcpy(t.time, time, n * sizeof *time);
  }
  return t;
}

static int event(fk_track_fix_event e, size_t count, long line, long ref) {
  return e.count == count && e.line == line && e.ref_line == ref;
}

static int nothing_done(const fk_track_fixes *r) {
  return r->repeated.count == 0 && r->stationary.count == 0 && r->same_time.count == 0 &&
         r->no_height.count == 0 && !r->flat && r->time_missing.count == 0 &&
         r->backwards.count == 0;
}

static const fk_vec3 A = {0, 0, 0}, B = {1, 0, 0}, C = {2, 1, 0}, D = {3, 3, 1}, E = {4, 6, 2};

static void test_clean_log(void) {
  double tm[] = {0, 1, 2.5, 3};
  fk_vec3 p[] = {A, B, C, D};
  fk_track_table t = make(FK_TRACK_XYZ, 4, tm, p);
  fk_track_fixes r;
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_TIME && r.time == FK_TRACK_TIME_USED);
  CHECK(r.n_in == 4 && r.n_out == 4 && t.n == 4 && t.has_time && t.time);
  CHECK(nothing_done(&r) && isnan(r.time_equal));
  CHECK(t.time[2] == 2.5 && t.p[3].y == 3 && t.line[3] == 5);
  fk_track_table_free(&t);
  /* One fix: kept, the time is usable (nothing contradicts it). */
  t = make(FK_TRACK_XYZ, 1, tm, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_TIME && t.n == 1);
  fk_track_table_free(&t);
}

static void test_repeated_and_same_time(void) {
  /* lines 2..8: A0 B1 B1 B1 C2 D2 E3: two repeats of line 3 merged, D at
   * C's time dropped. */
  double tm[] = {0, 1, 1, 1, 2, 2, 3};
  fk_vec3 p[] = {A, B, B, B, C, D, E};
  fk_track_table t = make(FK_TRACK_XYZ, 7, tm, p);
  fk_track_fixes r;
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_TIME && r.time == FK_TRACK_TIME_USED);
  CHECK(event(r.repeated, 2, 4, 3));
  CHECK(event(r.same_time, 1, 7, 6));
  CHECK(r.n_out == 4 && t.n == 4);
  CHECK(t.line[0] == 2 && t.line[1] == 3 && t.line[2] == 6 && t.line[3] == 8);
  CHECK(t.time[1] == 1 && t.time[2] == 2 && t.time[3] == 3);
  CHECK(t.p[2].x == C.x && t.p[3].x == E.x);
  fk_track_table_free(&t);

  /* A stop (the same place at later times) is kept under time: the frames
   * flag it, not this module. */
  double ts[] = {0, 1, 2, 3};
  fk_vec3 ps[] = {A, B, B, C};
  t = make(FK_TRACK_XYZ, 4, ts, ps);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_TIME, &r) == FK_OK);
  CHECK(t.n == 4 && nothing_done(&r));
  fk_track_table_free(&t);

  /* The same stop under the arc length: merged as stationary. */
  t = make(FK_TRACK_XYZ, 4, ts, ps);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_ARCLENGTH, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_ARCLENGTH && r.time == FK_TRACK_TIME_NOT_ASKED);
  CHECK(event(r.stationary, 1, 4, 3) && r.repeated.count == 0);
  CHECK(t.n == 3 && !t.has_time && t.time == NULL && t.line[2] == 5);
  fk_track_table_free(&t);

  /* No time column: the same place is a repeat, merged; -0 is 0. */
  fk_vec3 pn[] = {A, B, B, A, C};
  t = make(FK_TRACK_XYZ, 5, NULL, pn);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_ARCLENGTH && r.time == FK_TRACK_TIME_NONE);
  CHECK(event(r.repeated, 1, 4, 3) && t.n == 4);
  fk_track_table_free(&t);
  fk_vec3 pz[] = {{0, 1, 2}, {-0.0, 1, 2}, B};
  t = make(FK_TRACK_XYZ, 3, NULL, pz);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(event(r.repeated, 1, 3, 2) && t.n == 2);
  fk_track_table_free(&t);
  /* A point may come back later (a closed track): only neighbours count. */
  fk_vec3 pc[] = {A, B, A};
  t = make(FK_TRACK_XYZ, 3, NULL, pc);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(t.n == 3 && nothing_done(&r));
  fk_track_table_free(&t);
}

static void test_time_verdicts(void) {
  fk_vec3 p[] = {A, B, C, D, E};
  fk_track_fixes r;
  /* Backwards at line 5 (1.5 after 2 on line 4): the arc length, the time
   * column dropped; asked for explicitly, an error naming line 5 with the
   * table untouched. */
  double tb[] = {0, 1, 2, 1.5, 3};
  fk_track_table t = make(FK_TRACK_XYZ, 5, tb, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_TIME, &r) == FK_EINVAL);
  CHECK(r.time == FK_TRACK_TIME_BACKWARDS && r.bad_line == 5 && event(r.backwards, 1, 5, 4));
  CHECK(t.n == 5 && t.time && t.time[3] == 1.5);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_ARCLENGTH && r.time == FK_TRACK_TIME_BACKWARDS);
  CHECK(event(r.backwards, 1, 5, 4) && t.n == 5 && !t.has_time && !t.time);
  fk_track_table_free(&t);
  /* Two backward steps: counted, the first named. */
  double tb2[] = {5, 4, 6, 7, 1};
  t = make(FK_TRACK_XYZ, 5, tb2, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(event(r.backwards, 2, 3, 2));
  fk_track_table_free(&t);

  /* A placeholder date on every fix: EQUAL, the value kept; the same place
   * twice is a repeat (equal times), and nothing is dropped as "same time,
   * another place". */
  double te[] = {1.7e9, 1.7e9, 1.7e9, 1.7e9, 1.7e9};
  fk_vec3 pe[] = {A, B, B, C, D};
  t = make(FK_TRACK_GEODETIC, 5, te, pe);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_ARCLENGTH && r.time == FK_TRACK_TIME_EQUAL);
  CHECK(r.time_equal == 1.7e9 && event(r.repeated, 1, 4, 3) && r.same_time.count == 0);
  CHECK(t.n == 4 && !t.time);
  fk_track_table_free(&t);
  t = make(FK_TRACK_GEODETIC, 5, te, pe);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_TIME, &r) == FK_EINVAL);
  CHECK(r.time == FK_TRACK_TIME_EQUAL && r.bad_line == 0 && t.n == 5);
  fk_track_table_free(&t);

  /* Missing on lines 3 and 5 (joined tracks): MISSING outranks the
   * backward step also there; both counted. */
  double tm[] = {0, NAN, 2, NAN, 1};
  t = make(FK_TRACK_GEODETIC, 5, tm, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_TIME, &r) == FK_EINVAL);
  CHECK(r.time == FK_TRACK_TIME_MISSING && r.bad_line == 3);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.time == FK_TRACK_TIME_MISSING && event(r.time_missing, 2, 3, 0));
  CHECK(event(r.backwards, 1, 6, 4) && r.parameter == FK_TRACK_PARAMETER_ARCLENGTH);
  CHECK(t.n == 5);
  fk_track_table_free(&t);

  /* No fix has a time: NONE, nothing "missing". */
  double tn[] = {NAN, NAN, NAN};
  t = make(FK_TRACK_GEODETIC, 3, tn, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.time == FK_TRACK_TIME_NONE && r.time_missing.count == 0 && !t.time);
  fk_track_table_free(&t);
  t = make(FK_TRACK_XYZ, 3, NULL, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_TIME, &r) == FK_EINVAL);
  CHECK(r.time == FK_TRACK_TIME_NONE && r.bad_line == 0);
  fk_track_table_free(&t);
}

static void test_heights(void) {
  /* Lines 3 and 6 have no height: dropped, the first named; the time
   * verdict is over all rows (they have times). */
  double tm[] = {0, 1, 2, 3, 4, 5};
  fk_vec3 p[] = {{47, 8, 400}, {47.001, 8, NAN}, {47.002, 8, 402},
                 {47.003, 8, 403}, {47.004, 8, NAN}, {47.005, 8, 405}};
  fk_track_table t = make(FK_TRACK_GEODETIC, 6, tm, p);
  fk_track_fixes r;
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(event(r.no_height, 2, 3, 0) && !r.flat && t.n == 4);
  CHECK(t.line[1] == 4 && t.p[1].z == 402 && t.time[3] == 5);
  fk_track_table_free(&t);
  /* A repeat across a dropped fix: compared with the previous fix kept. */
  fk_vec3 pr[] = {{47, 8, 400}, {47.001, 8, 401}, {47.002, 8, NAN}, {47.001, 8, 401}};
  double tr[] = {0, 1, 1, 1};
  t = make(FK_TRACK_GEODETIC, 4, tr, pr);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(event(r.no_height, 1, 4, 0) && event(r.repeated, 1, 5, 3) && t.n == 2);
  fk_track_table_free(&t);
  /* No heights at all: a flat track, h = 0, nothing dropped. */
  fk_vec3 pf[] = {{47, 8, NAN}, {47.001, 8, NAN}, {47.002, 8.001, NAN}};
  t = make(FK_TRACK_GEODETIC, 3, NULL, pf);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.flat && r.no_height.count == 0 && t.n == 3);
  CHECK(t.p[0].z == 0 && t.p[2].z == 0 && !signbit(t.p[1].z));
  fk_track_table_free(&t);
}

static void test_geodetic_places(void) {
  fk_track_fixes r;
  /* At a pole every longitude is one place; 10 and 370 degrees are one
   * place; 10 and 190 are not. */
  fk_vec3 p[] = {{90, 0, 5}, {90, 45, 5}, {89, 10, 5}, {89, 370, 5}, {89, 190, 5},
                 {89, -170, 6}};
  fk_track_table t = make(FK_TRACK_GEODETIC, 6, NULL, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(event(r.repeated, 2, 3, 2) && t.n == 4);
  CHECK(t.line[1] == 4 && t.line[2] == 6 && t.line[3] == 7);
  fk_track_table_free(&t);
  /* The same in xyz is no longitude: 10 and 370 differ. */
  t = make(FK_TRACK_XYZ, 6, NULL, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.repeated.count == 0 && t.n == 6);
  fk_track_table_free(&t);
}

static void test_nl2_columns(void) {
  /* Every column moves with its row. */
  fk_vec3 p[] = {A, A, B};
  fk_track_table t = make(FK_TRACK_NL2, 3, NULL, p);
  fk_vec3 fr[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.front = malloc(sizeof fr);
  t.left = malloc(sizeof fr);
  t.up = malloc(sizeof fr);
  if (!t.front || !t.left || !t.up) abort();
  memcpy(t.front, fr, sizeof fr);
  memcpy(t.left, fr, sizeof fr);
  memcpy(t.up, fr, sizeof fr);
  fk_track_fixes r;
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(t.n == 2 && event(r.repeated, 1, 3, 2));
  CHECK(t.front[1].z == 1 && t.left[1].z == 1 && t.up[1].z == 1 && t.up[0].x == 1);
  fk_track_table_free(&t);
}

static void test_zero_chords(void) {
  fk_vec3 p[] = {A, B, B, C};
  fk_track_table t = make(FK_TRACK_XYZ, 4, NULL, p);
  fk_track_fixes r = {0};
  r.parameter = FK_TRACK_PARAMETER_ARCLENGTH;
  r.n_out = 4;
  CHECK(fk_track_fixes_merge_zero_chords(&t, &r) == FK_OK);
  CHECK(t.n == 3 && r.n_out == 3 && event(r.repeated, 1, 4, 3) && t.line[2] == 5);
  fk_track_table_free(&t);
  /* Under time: equal positions are a stop, kept. */
  double tm[] = {0, 1, 2, 3};
  t = make(FK_TRACK_XYZ, 4, tm, p);
  r = (fk_track_fixes){0};
  r.parameter = FK_TRACK_PARAMETER_TIME;
  CHECK(fk_track_fixes_merge_zero_chords(&t, &r) == FK_OK && t.n == 4);
  CHECK(fk_track_fixes_merge_zero_chords(NULL, &r) == FK_EINVAL);
  CHECK(fk_track_fixes_merge_zero_chords(&t, NULL) == FK_EINVAL);
  fk_track_table_free(&t);
}

static void test_bad_arguments(void) {
  fk_track_fixes r;
  fk_vec3 p[] = {A, {NAN, 0, 0}, B};
  fk_track_table t = make(FK_TRACK_XYZ, 3, NULL, p);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_ENONFINITE);
  CHECK(r.bad_line == 3 && t.n == 3);
  t.p[1] = (fk_vec3){0, 0, INFINITY};
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_ENONFINITE);
  CHECK(r.bad_line == 3);
  fk_track_table_free(&t);
  double tm[] = {0, INFINITY, 2};
  fk_vec3 q[] = {A, B, C};
  t = make(FK_TRACK_XYZ, 3, tm, q);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, &r) == FK_ENONFINITE);
  CHECK(r.bad_line == 3);
  CHECK(fk_track_fixes_apply(&t, (fk_track_parameter)7, &r) == FK_EINVAL);
  CHECK(fk_track_fixes_apply(NULL, FK_TRACK_PARAMETER_AUTO, &r) == FK_EINVAL);
  CHECK(fk_track_fixes_apply(&t, FK_TRACK_PARAMETER_AUTO, NULL) == FK_EINVAL);
  fk_track_table_free(&t);
  fk_track_table empty = {0};
  CHECK(fk_track_fixes_apply(&empty, FK_TRACK_PARAMETER_AUTO, &r) == FK_EINVAL);
}

static void test_names(void) {
  fk_track_parameter p = FK_TRACK_PARAMETER_TIME;
  CHECK(fk_track_parameter_parse("auto", &p) == 0 && p == FK_TRACK_PARAMETER_AUTO);
  CHECK(fk_track_parameter_parse("arclength", &p) == 0 && p == FK_TRACK_PARAMETER_ARCLENGTH);
  CHECK(fk_track_parameter_parse("time", &p) == 0 && p == FK_TRACK_PARAMETER_TIME);
  CHECK(fk_track_parameter_parse("Time", &p) == -1 && p == FK_TRACK_PARAMETER_TIME);
  CHECK(fk_track_parameter_parse(NULL, &p) == -1);
  CHECK(strcmp(fk_track_parameter_name((fk_track_parameter)9), "unknown") == 0);
  CHECK(strcmp(fk_track_time_state_text(FK_TRACK_TIME_EQUAL), "time stamps all equal") == 0);
  CHECK(strcmp(fk_track_time_state_text((fk_track_time_state)99), "unknown") == 0);
}

/* The property: a clean log (times strictly increasing, every neighbour a
 * different place) with repeats (same time and place) and same-time fixes
 * elsewhere inserted after random rows comes back as the clean log, and
 * the counts are the numbers inserted. Seed printed. */
static void test_random_insertions(void) {
  fk_rng_seed(20261011);
  enum { N = 2000 };
  static double t0[N], tm[3 * N];
  static fk_vec3 p0[N], pm[3 * N];
  static long src[3 * N];
  double t = 0;
  for (size_t i = 0; i < N; i++) {
    t += fk_rng_uniform(0.2, 3.0);
    t0[i] = t;
    p0[i] = (fk_vec3){fk_rng_uniform(-1e3, 1e3), fk_rng_uniform(-1e3, 1e3), fk_rng_uniform(0, 50)};
  }
  size_t n = 0, reps = 0, same = 0;
  for (size_t i = 0; i < N; i++) {
    tm[n] = t0[i], pm[n] = p0[i], src[n++] = (long)i;
    double u = fk_rng_uniform(0, 1);
    if (u < 0.1) { /* written twice or three times */
      int k = u < 0.02 ? 2 : 1;
      for (int j = 0; j < k; j++) tm[n] = t0[i], pm[n] = p0[i], src[n++] = -1, reps++;
    } else if (u < 0.15) { /* the same time, elsewhere */
      tm[n] = t0[i], pm[n] = (fk_vec3){p0[i].x + 1, p0[i].y, p0[i].z}, src[n++] = -1, same++;
    }
  }
  fk_track_table tab = make(FK_TRACK_XYZ, n, tm, pm);
  fk_track_fixes r;
  CHECK(fk_track_fixes_apply(&tab, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK);
  CHECK(r.parameter == FK_TRACK_PARAMETER_TIME && r.n_in == n && tab.n == N);
  CHECK(r.repeated.count == reps && r.same_time.count == same);
  int rows_ok = tab.n == N;
  for (size_t i = 0; rows_ok && i < N; i++)
    rows_ok = tab.time[i] == t0[i] && tab.p[i].x == p0[i].x && tab.p[i].y == p0[i].y &&
              tab.p[i].z == p0[i].z && (i == 0 || tab.time[i] > tab.time[i - 1]);
  CHECK(rows_ok);
  /* The lines kept are those of the clean rows. */
  size_t j = 0;
  int lines_ok = 1;
  for (size_t i = 0; i < n && j < tab.n; i++)
    if (src[i] >= 0) lines_ok &= tab.line[j++] == (long)i + 2;
  CHECK(lines_ok && j == N);
  fk_track_table_free(&tab);
}

int main(void) {
  test_clean_log();
  test_repeated_and_same_time();
  test_time_verdicts();
  test_heights();
  test_geodetic_places();
  test_nl2_columns();
  test_zero_chords();
  test_bad_arguments();
  test_names();
  test_random_insertions();
  return fk_check_failures();
}
