/* test_track_loop.c -- closed circuits (track_loop.h) and the chord length
 * of track_fit.h, on exact polygons whose answers are closed forms.
 *
 * A circle of radius R sampled at n equal angles 2 pi i / n has every
 * chord 2 R sin(pi / n), so the median chord is that; its last sample is
 * one chord from the first (not a repeat: the half-chord rule), and the
 * same circle with the first sample repeated at the end has the ends 0
 * apart (a repeat). Exact samples have no noise: the bound is the rounding
 * term 2 |half_quantum| plus the probes' measure of rounding, ~1e-13 R. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/track_fit.h"
#include "frenetkit/track_loop.h"
#include "frenetkit/types.h"
#include "frenetkit/vec3.h"

#define R 50.0
#define N 200

static fk_track_table circle(size_t n, int repeat, int timed) {
  fk_track_table t = {0};
  t.format = FK_TRACK_XYZ;
  t.n = n + (size_t)repeat;
  t.p = malloc(t.n * sizeof *t.p);
  t.line = malloc(t.n * sizeof *t.line);
  t.time = timed ? malloc(t.n * sizeof *t.time) : NULL;
  t.has_time = timed;
  for (size_t i = 0; i < t.n; i++) {
    const double a = 2 * FK_PI * (double)i / (double)n;
    t.p[i] = fk_vec3_make(R * cos(a), R * sin(a), 0);
    t.line[i] = (long)i + 2;
    if (timed) t.time[i] = 0.5 * (double)i;
  }
  if (repeat) t.p[n] = t.p[0];
  return t;
}

static void test_ends(void) {
  puts("ends of a circle");
  const double chord = 2 * R * sin(FK_PI / N);
  fk_track_ends e;
  fk_track_table open = circle(N, 0, 1), rep = circle(N, 1, 1);
  CHECK(fk_track_ends_measure(&open, 1, fk_vec3_make(0, 0, 0), &e) == FK_OK);
  CHECK_NEAR(e.median_chord, chord, 1e-12 * chord);
  CHECK_NEAR(e.apart, chord, 1e-12 * chord);
  CHECK_NEAR(e.median_dt, 0.5, 0);
  CHECK(e.noise < 1e-9 * R); /* rounding only */
  CHECK(!e.last_repeats);
  /* closing appends the first fix, one median time step after the last */
  CHECK(fk_track_loop_close(&open, &e) == FK_OK);
  CHECK(open.n == N + 1 && open.time[N] == open.time[N - 1] + 0.5);
  CHECK(memcmp(&open.p[N], &open.p[0], sizeof open.p[0]) == 0 && open.line[N] == open.line[0]);
  CHECK(fk_track_ends_measure(&rep, 1, fk_vec3_make(0, 0, 0), &e) == FK_OK);
  CHECK(e.apart == 0 && e.last_repeats);
  /* a repeat off by less than the rounding bound is still one */
  rep.p[N].x += 1e-3;
  CHECK(fk_track_ends_measure(&rep, 0, fk_vec3_make(1e-3, 1e-3, 1e-3), &e) == FK_OK);
  CHECK(e.last_repeats && e.median_dt == 0);
  CHECK(fk_track_loop_close(&rep, &e) == FK_OK);
  CHECK(rep.n == N + 1 && rep.p[N].x == rep.p[0].x);
  CHECK(fk_track_ends_measure(NULL, 0, fk_vec3_make(0, 0, 0), &e) == FK_EINVAL);
  fk_track_table_free(&open);
  fk_track_table_free(&rep);
}

static void test_chord_length(void) {
  puts("chord length");
  const fk_vec3 p[4] = {{0, 0, 0}, {3, 4, 0}, {3, 4, 0}, {6, 8, 0}};
  double t[4];
  CHECK(fk_track_chord_length(p, 2, t) == 0 && t[0] == 0 && t[1] == 5);
  CHECK(fk_track_chord_length(p, 4, t) == 2); /* the repeated point */
  CHECK(strcmp(fk_track_fit_parameter_name(FK_TRACK_FIT_FITTED_CHORD_LENGTH),
               "fitted_chord_length") == 0);
}

int main(void) {
  test_ends();
  test_chord_length();
  return fk_check_failures();
}
