/* The report's "ground" section; the definitions and bars are in
 * ground_report.h. */
#include "ground_report.h"

#include <math.h>
#include <stdlib.h>

#include "args.h"
#include "frenetkit/vec3.h"
#include "report.h"
#include "rider_arrays.h"

/* The summary prints the stops one a line, at most this many (a trip
 * through town can have dozens; the JSON lists them all). */
#define MAX_STOP_LINES 10

/* The summary's resolutions: g to 3 decimals, speeds to 3 (m/s), grades to
 * 2 (percent), radii to 1 (m). A bar, or a possible excess of an extreme,
 * below half the last digit would not change what is printed, so the
 * summary leaves it out (the JSON has all of it), as rider_report.c does. */
#define DEC_G 3
#define DEC_SPEED 3
#define DEC_GRADE 2
#define DEC_RADIUS 1

int ground_report_compute(const struct rider_cli *r, ground_report *g) {
  *g = (ground_report){.r = r};
  if (fk_ground_compute(r->frames, r->speed, &r->opts, r->sum.stall_sample, &g->g) != FK_OK) {
    message_error("out of memory for the ground report");
    return -1;
  }
  return 0;
}

/* ---- where ------------------------------------------------------------- */

/* Latitude and longitude of sample i's (fitted) point; NaN without an ENU
 * frame (not a geodetic track), for i out of range or if GeographicLib
 * refuses the point. */
static void lat_lon(const struct rider_cli *r, size_t i, double *lat, double *lon) {
  *lat = *lon = NAN;
  if (!r->enu || i >= r->frames->n ||
      fk_geo_enu_reverse(r->enu, r->frames->point[i], lat, lon, NULL, NULL) != FK_OK)
    *lat = *lon = NAN;
}

/* "sample": i, "t", "arclength", "lat", "lon" (null where there is none). */
static void json_where(FILE *o, const struct rider_cli *r, size_t i) {
  const fk_frames *f = r->frames;
  double lat, lon;
  lat_lon(r, i, &lat, &lon);
  if (i < f->n) fprintf(o, "\"sample\": %zu", i);
  else fputs("\"sample\": null", o);
  fputs(", \"t\": ", o); json_num(o, i < f->n ? f->t[i] : NAN);
  fputs(", \"arclength\": ", o); json_num(o, i < f->n ? f->arclength[i] : NAN);
  fputs(", \"lat\": ", o); json_num(o, lat);
  fputs(", \"lon\": ", o); json_num(o, lon);
}

/* " at t = 12.30 s, s = 456.7 m (47.376900, 8.541700)"; the time only
 * when the parameter is time, the position only on a geodetic track. */
static void print_where(FILE *o, const struct rider_cli *r, size_t i) {
  const fk_frames *f = r->frames;
  double lat, lon;
  if (i >= f->n) return;
  if (r->opts.timed) fprintf(o, " at t = %.2f s, s = %.1f m", f->t[i], f->arclength[i]);
  else fprintf(o, " at s = %.1f m", f->arclength[i]);
  lat_lon(r, i, &lat, &lon);
  if (isfinite(lat)) fprintf(o, " (%.6f, %.6f)", lat, lon);
}

/* ---- values with bars -------------------------------------------------- */

static void json_extreme(FILE *o, const char *key, fk_extreme x, const struct rider_cli *r) {
  fprintf(o, "\"%s\": {\"value\": ", key);
  json_num(o, x.value);
  fputs(", \"error\": ", o); json_num(o, x.error);
  fputs(", \"bound\": ", o); json_num(o, x.bound);
  fprintf(o, ", \"could_exceed\": %zu, ", x.could_exceed);
  json_where(o, r, x.sample);
  fputc('}', o);
}

/* The larger in magnitude of a component's max and min (ground_report.h). */
typedef struct largest {
  fk_extreme x;  /* the chosen extreme */
  double bound;  /* the largest magnitude any bar allows */
  int decided;
  size_t farthest; /* the sample reaching bound, n if none */
} largest;

static largest largest_of(fk_extreme hi, fk_extreme lo) {
  const double mh = isfinite(hi.value) ? hi.value - hi.error : -INFINITY;
  const double ml = isfinite(lo.value) ? -(lo.value + lo.error) : -INFINITY;
  largest l = {mh >= ml ? hi : lo, fmax(hi.bound, -lo.bound), 0, 0};
  l.decided = isfinite(l.x.value) && l.bound <= fabs(l.x.value) + l.x.error;
  /* the sample whose bar reaches farthest, on the side that does */
  l.farthest = hi.bound >= -lo.bound ? hi.farthest : lo.farthest;
  return l;
}

static void json_largest(FILE *o, const char *key, largest l, const struct rider_cli *r) {
  fprintf(o, "\"%s\": {\"value\": ", key);
  json_num(o, l.x.value);
  fputs(", \"error\": ", o); json_num(o, l.x.error);
  fputs(", \"bound\": ", o); json_num(o, l.bound); /* null: unbounded */
  fprintf(o, ", \"decided\": %s, ", l.decided ? "true" : "false");
  json_where(o, r, l.x.sample);
  fputc('}', o);
}

/* Half the last digit at d decimals. */
static double res_of(int d) {
  return 0.5 * pow(10, -d);
}

/* "12.345 +- 0.012" with d decimals, the bar only where it shows at d
 * decimals (half the last digit or more); "+- inf" where it is not finite. */
static void print_bar(FILE *o, double v, double e, int d, int sign) {
  const double res = res_of(d);
  fprintf(o, sign ? "%+.*f" : "%.*f", d, fabs(v) < res ? 0.0 : v);
  if (!isfinite(e)) fputs(" +- inf", o);
  else if (e >= res) fprintf(o, " +- %.*f", d, e);
}

/* ---- stops ------------------------------------------------------------- */

typedef struct stop {
  size_t a, b;                  /* first and last sample of the run */
  double start, start_err, dur, dur_err;
} stop;

/* The next stop at or after sample *from among the reached ones; 1 and *s,
 * with *from past it, or 0 if there is none. */
static int next_stop(const ground_report *g, size_t *from, stop *s) {
  const fk_frames *f = g->r->frames;
  size_t i = *from;
  while (i < g->g.reached && fk_ground_has_tangent(f, i)) i++;
  if (i >= g->g.reached) return 0;
  size_t b = i;
  while (b + 1 < g->g.reached && !fk_ground_has_tangent(f, b + 1)) b++;
  s->a = i;
  s->b = b;
  /* began in (t_{a-1}, t_a], lasted between t_b - t_a and t_{b+1} - t_{a-1} */
  const double before = i > 0 ? f->t[i - 1] : f->t[i];
  const double after = b + 1 < f->n ? f->t[b + 1] : f->t[b];
  const double lo = f->t[b] - f->t[i], hi = after - before;
  /* at the start of the log the stop began before it: unknown (null) */
  s->start = i > 0 ? (before + f->t[i]) / 2 : NAN;
  s->start_err = i > 0 ? (f->t[i] - before) / 2 : NAN;
  s->dur = (lo + hi) / 2;
  s->dur_err = (hi - lo) / 2;
  *from = b + 1;
  return 1;
}

static void json_stops(FILE *o, const ground_report *g) {
  const fk_frames *f = g->r->frames;
  fputs("\"stops\": [", o);
  size_t from = 0;
  stop s;
  for (int k = 0; next_stop(g, &from, &s); k++) {
    double lat, lon;
    lat_lon(g->r, (s.a + s.b) / 2, &lat, &lon);
    fprintf(o, "%s\n      {\"first_sample\": %zu, \"last_sample\": %zu, \"t_first\": ",
            k ? "," : "", s.a, s.b);
    json_num(o, f->t[s.a]);
    fputs(", \"t_last\": ", o); json_num(o, f->t[s.b]);
    fputs(", \"start\": {\"value\": ", o); json_num(o, s.start);
    fputs(", \"error\": ", o); json_num(o, s.start_err);
    fputs("}, \"duration\": {\"value\": ", o); json_num(o, s.dur);
    fputs(", \"error\": ", o); json_num(o, s.dur_err);
    fprintf(o, "}, \"at_start\": %s, \"at_end\": %s, \"arclength\": ",
            s.a == 0 ? "true" : "false", s.b + 1 == f->n ? "true" : "false");
    json_num(o, f->arclength[s.a]);
    fputs(", \"lat\": ", o); json_num(o, lat);
    fputs(", \"lon\": ", o); json_num(o, lon);
    fputc('}', o);
  }
  fputs(g->g.stops ? "\n    ]" : "]", o);
}

/* ---- the section ------------------------------------------------------- */

void ground_report_json(FILE *o, const void *ctx) {
  const ground_report *g = ctx;
  const struct rider_cli *r = g->r;
  const fk_extreme k = g->g.curvature_max;
  const int have = isfinite(k.value);
  const double R = have ? 1 / k.value : NAN;
  fputs("\"ground\": {\n    \"speed\": {", o);
  json_extreme(o, "max", g->g.speed_max, r);
  fputs(", \"mean\": {\"value\": ", o); json_num(o, g->g.speed_mean);
  fputs(", \"error\": ", o); json_num(o, g->g.speed_mean_error);
  fprintf(o, "}, \"moving_samples\": %zu, \"has_bar\": %s},\n    \"grade_percent\": {",
          g->g.moving, g->g.speed_has_bar ? "true" : "false");
  json_extreme(o, "max", g->g.grade_max, r);
  fputs(", ", o);
  json_extreme(o, "min", g->g.grade_min, r);
  fputs("},\n    \"tightest_radius\": {\"radius\": ", o);
  json_num(o, R);
  fputs(", \"error\": ", o);
  json_num(o, have ? k.error / (k.value * (k.value - k.error)) : NAN);
  fputs(", \"range\": [", o);
  json_num(o, have ? 1 / (k.value + k.error) : NAN);
  fputs(", ", o);
  json_num(o, have ? 1 / (k.value - k.error) : NAN);
  fputs("], \"curvature\": ", o); json_num(o, k.value);
  fputs(", \"curvature_error\": ", o); json_num(o, k.error);
  fputs(", \"smallest_possible\": ", o);
  json_num(o, have ? 1 / k.bound : NAN); /* bound finite: resolved samples only */
  fprintf(o, ", \"could_be_tighter\": %zu, \"resolved_samples\": %zu, ", k.could_exceed,
          g->g.resolved);
  json_where(o, r, k.sample);
  fputs("},\n    ", o);
  json_largest(o, "lateral_g", largest_of(r->sum.lateral_max, r->sum.lateral_min), r);
  fputs(",\n    ", o);
  json_largest(o, "longitudinal_g",
               largest_of(r->sum.longitudinal_max, r->sum.longitudinal_min), r);
  fputs(",\n    ", o);
  json_stops(o, g);
  fputs("\n  }", o);
}

static void print_largest(FILE *o, const char *what, largest l, const char *pos,
                          const char *neg, const struct rider_cli *r) {
  const fk_frames *f = r->frames;
  fprintf(o, "  %-15s ", what);
  if (!isfinite(l.x.value)) {
    fputs("(no verified sample)\n", o);
    return;
  }
  print_bar(o, l.x.value, l.x.error, DEC_G, 1);
  fputs(" g", o);
  /* a direction only where the bar decides the sign */
  if (fabs(l.x.value) > l.x.error && fabs(l.x.value) >= res_of(DEC_G))
    fprintf(o, " (%s)", l.x.value > 0 ? pos : neg);
  print_where(o, r, l.x.sample);
  fputc('\n', o);
  if (l.decided || !(l.bound - (fabs(l.x.value) + l.x.error) >= res_of(DEC_G))) return;
  const size_t j = l.farthest;
  const int at_stop = j < f->n && !fk_ground_has_tangent(f, j);
  fputs("                  undecided: ", o);
  if (at_stop) fputs("at a stop the heading is unknown (borrowed), and ", o);
  if (isfinite(l.bound)) fprintf(o, "a bar reaches %.3f g", l.bound);
  else fputs("a sample without a finite bar could be larger", o);
  if (j < f->n) fprintf(o, " (s = %.1f m)", f->arclength[j]);
  fputc('\n', o);
}

/* The steepest climb (sgn = +1) or descent (-1); "none" where no bar
 * reaches that side of level. */
static void print_grade(FILE *o, const char *what, fk_extreme x, double sgn,
                        const struct rider_cli *r) {
  fprintf(o, "%s ", what);
  if (!isfinite(x.value)) {
    fputs("(no verified sample)", o);
  } else if (!(sgn * x.bound > 0)) {
    fputs(sgn > 0 ? "none (level or down everywhere within the bars)"
                  : "none (level or up everywhere within the bars)", o);
  } else {
    print_bar(o, x.value, x.error, DEC_GRADE, 1);
    fputs(" %", o);
    if (x.sample < r->frames->n) fprintf(o, " (s = %.1f m)", r->frames->arclength[x.sample]);
    if (!isfinite(x.bound))
      fputs(", a bar is unbounded", o);
    else if (sgn * x.bound - (sgn * x.value + x.error) >= res_of(DEC_GRADE))
      fprintf(o, ", bars reach %+.2f %%", x.bound);
  }
}

void ground_report_summary(FILE *o, const void *ctx) {
  const ground_report *g = ctx;
  const struct rider_cli *r = g->r;
  const fk_frames *f = r->frames;
  fputs("  speed           ", o);
  if (!g->g.moving) {
    fputs("no moving sample (the speed is zero within its bar everywhere)\n", o);
  } else if (!g->g.speed_has_bar) {
    fputs("not reported: friction and drag integrate with an error that has no bar\n", o);
  } else if (!isfinite(g->g.speed_max.value)) {
    fputs("(no verified sample)\n", o);
  } else {
    const fk_extreme x = g->g.speed_max;
    fputs("max ", o);
    print_bar(o, x.value, x.error, DEC_SPEED, 0);
    fprintf(o, " m/s (s = %.1f m", f->arclength[x.sample]);
    if (x.bound - (x.value + x.error) >= res_of(DEC_SPEED))
      fprintf(o, isfinite(x.bound) ? "; bars reach %.3f" : "; a bar is not finite", x.bound);
    fputs("), mean ", o);
    print_bar(o, g->g.speed_mean, g->g.speed_mean_error, DEC_SPEED, 0);
    fprintf(o, " m/s over %zu moving samples\n", g->g.moving);
  }
  if (g->g.moving) {
    fputs("  grade          ", o);
    print_grade(o, " steepest climb", g->g.grade_max, 1, r);
    print_grade(o, "; steepest descent", g->g.grade_min, -1, r);
    fputc('\n', o);
  }
  const fk_extreme k = g->g.curvature_max;
  fputs("  tightest turn   ", o);
  if (!isfinite(k.value)) {
    fputs("none: no moving sample's curvature is resolved by its bar (straight, or noise)\n", o);
  } else {
    fputs("R = ", o);
    const double R = 1 / k.value, dR = k.error / (k.value * (k.value - k.error));
    print_bar(o, R, dR, DEC_RADIUS, 0);
    fputs(" m", o);
    print_where(o, r, k.sample);
    fputc('\n', o);
    if (k.could_exceed && (R - dR) - 1 / k.bound >= res_of(DEC_RADIUS))
      fprintf(o, "                  %zu of %zu resolved samples could be tighter within their "
                 "bars, down to R = %.1f m\n", k.could_exceed, g->g.resolved, 1 / k.bound);
  }
  print_largest(o, "lateral g", largest_of(r->sum.lateral_max, r->sum.lateral_min),
                "turning left", "turning right", r);
  print_largest(o, "longitudinal g",
                largest_of(r->sum.longitudinal_max, r->sum.longitudinal_min),
                "accelerating or climbing", "braking or descending", r);
  if (!g->g.stops) {
    fputs("  stops           none (nowhere is the speed zero within its bar)\n", o);
    return;
  }
  fprintf(o, "  stops           %zu (the speed zero within its bar):\n", g->g.stops);
  size_t from = 0;
  stop s;
  for (int line = 0; next_stop(g, &from, &s); line++) {
    if (line == MAX_STOP_LINES) {
      fprintf(o, "                  ... %zu more in the JSON report\n", g->g.stops - MAX_STOP_LINES);
      break;
    }
    double lat, lon;
    lat_lon(r, (s.a + s.b) / 2, &lat, &lon);
    if (s.a == 0)
      fputs("                  from the start of the log for ", o);
    else
      fprintf(o, "                  t = %.2f +- %.2f s for ", s.start, s.start_err);
    print_bar(o, s.dur, s.dur_err, 2, 0); /* seconds, to 10 ms */
    fprintf(o, " s%s, samples %zu..%zu, s = %.1f m",
            s.b + 1 == f->n ? " (to the end of the log)" : "", s.a, s.b, f->arclength[s.a]);
    if (isfinite(lat)) fprintf(o, " (%.6f, %.6f)", lat, lon);
    fputc('\n', o);
  }
}
