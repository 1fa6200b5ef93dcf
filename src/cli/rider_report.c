/* The report's "rider" section. Every claim is made only as far as the
 * bars allow (rider.h, "Verdicts with bars"):
 *
 * JSON: vehicle (coaster, ground or aircraft: the one used), vehicle_option
 *   (as given, auto by default) and up (where the rider's up comes from:
 *   "file", "road" or "banked"). Each extreme is {value, error, sample, t,
 *   arclength, bound, could_exceed, farthest}: the value certainly reached at sample (its bar
 *   error), the farthest the true extreme can be within the bars (bound;
 *   null when a sample is unverified: unbounded), how many samples' bars
 *   reach beyond value +- error and the one reaching farthest ({sample,
 *   arclength, value, error}, or null); value and error are null when no
 *   sample is verified. weightless and each comfort limit are {certain:
 *   {samples, first_arclength}, possible: {...}}; comfort.within is true
 *   (no sample even possibly beyond), false (one certainly) or null
 *   (undecided: some possibly, none certainly), and comfort.verdict says
 *   the same in a word.
 * Summary: the vehicle and where its up comes from (and whether auto chose
 *   it); the extremes as before; a line under a component when a bar
 *   could move its extreme visibly (by half the last printed digit, RES_G
 *   below, or more), with the number of such samples and the farthest; the weightless
 *   samples (certain, possible) when there are any; the comfort verdict
 *   with certain and possible counts; the unverified samples if any. */
#include "rider_report.h"

#include <math.h>

#include "report.h"
#include "rider_arrays.h"

/* g values are printed with 3 decimals: a bar, or a possible excess of the
 * extreme, smaller than half the last digit would not change what is
 * printed, so the summary does not mention it (the JSON has all of it). */
#define RES_G 5e-4

/* The arclength of sample i, NaN (null) if there is none. */
static double arc(const fk_frames *f, size_t i) {
  return i < f->n ? f->arclength[i] : NAN;
}

static void json_extreme(FILE *o, const char *key, fk_extreme e, const double *x,
                         const double *err, const fk_frames *f) {
  fprintf(o, "\"%s\": {\"value\": ", key);
  json_num(o, e.value);
  fputs(", \"error\": ", o);
  json_num(o, e.error);
  fprintf(o, ", \"sample\": %zu, \"t\": ", e.sample);
  json_num(o, e.sample < f->n ? f->t[e.sample] : NAN);
  fputs(", \"arclength\": ", o);
  json_num(o, arc(f, e.sample));
  fputs(", \"bound\": ", o);
  json_num(o, e.bound);
  fprintf(o, ", \"could_exceed\": %zu, \"farthest\": ", e.could_exceed);
  if (e.farthest < f->n) {
    fprintf(o, "{\"sample\": %zu, \"arclength\": ", e.farthest);
    json_num(o, f->arclength[e.farthest]);
    fputs(", \"value\": ", o);
    json_num(o, x[e.farthest]);
    fputs(", \"error\": ", o);
    json_num(o, err[e.farthest]); /* null: unverified */
    fputc('}', o);
  } else {
    fputs("null", o);
  }
  fputc('}', o);
}

static void json_first(FILE *o, const char *key, size_t count, size_t first,
                       const fk_frames *f) {
  fprintf(o, "\"%s\": {\"samples\": %zu, \"first_arclength\": ", key, count);
  json_num(o, arc(f, first));
  fputc('}', o);
}

static void json_count(FILE *o, const char *key, fk_rider_count c, const fk_frames *f) {
  fprintf(o, "\"%s\": {", key);
  json_first(o, "certain", c.certain, c.first_certain, f);
  fputs(", ", o);
  json_first(o, "possible", c.possible, c.first_possible, f);
  fputc('}', o);
}

/* Where the rider's up comes from (rider_arrays.h, vehicle_kind). */
static const char *up_source(const rider_cli *r) {
  if (r->vehicle_used == VEHICLE_GROUND) return "road";
  return r->opts.up ? "file" : "banked";
}

/* within, beyond or undecided (rider.h) */
static const char *comfort_verdict(const fk_rider_summary *s) {
  if (s->over_vertical_max.certain + s->under_vertical_min.certain + s->beyond_lateral.certain)
    return "beyond";
  if (s->over_vertical_max.possible + s->under_vertical_min.possible + s->beyond_lateral.possible)
    return "undecided";
  return "within";
}

void rider_report_json(FILE *o, const void *ctx) {
  const rider_cli *r = ctx;
  const fk_rider_summary *s = &r->sum;
  const fk_frames *f = r->frames;
  static const char *names[3] = {"g_vertical", "g_lateral", "g_longitudinal"};
  const fk_extreme *ext[3][2] = {{&s->vertical_max, &s->vertical_min},
                                 {&s->lateral_max, &s->lateral_min},
                                 {&s->longitudinal_max, &s->longitudinal_min}};
  fprintf(o, "\"rider\": {\n    \"mode\": \"%s\", \"vehicle\": ", r->energy ? "energy" : "timed");
  json_str(o, vehicle_name(r->vehicle_used));
  fputs(", \"vehicle_option\": ", o);
  json_str(o, vehicle_name(r->vehicle));
  fputs(", \"up\": ", o);
  json_str(o, up_source(r));
  fputs(", \"tangent\": ", o);
  json_str(o, r->opts.front ? "file" : "fitted");
  if (r->opts.front) {
    fputs(", \"tangent_error\": ", o);
    json_num(o, r->opts.front_error);
    fprintf(o, ", \"tangent_disagreements\": %zu", r->front_disagreements);
  }
  fputs(", \"v0\": ", o);
  json_num(o, r->energy ? r->opts.v0 : NAN);
  fputs(", \"friction\": ", o); json_num(o, r->opts.friction);
  fputs(", \"drag\": ", o); json_num(o, r->opts.drag);
  fprintf(o, ", \"lift_end\": %zu, \"heartline\": ", r->opts.lift_end);
  json_num(o, r->opts.heartline);
  fputs(", \"gravity\": ", o); json_num(o, r->opts.gravity);
  fprintf(o, ",\n    \"speed_max\": {\"value\": ");
  json_num(o, s->speed_max.value);
  fprintf(o, ", \"sample\": %zu, \"t\": ", s->speed_max.sample);
  json_num(o, s->speed_max.sample < f->n ? f->t[s->speed_max.sample] : NAN);
  fputs(", \"arclength\": ", o);
  json_num(o, arc(f, s->speed_max.sample));
  fputc('}', o);
  for (int k = 0; k < 3; k++)
    for (int m = 0; m < 2; m++) {
      char key[32];
      snprintf(key, sizeof key, "%s_%s", names[k], m ? "min" : "max");
      fputs(",\n    ", o);
      json_extreme(o, key, *ext[k][m], r->g[k], r->g_error[k], f);
    }
  fputs(",\n    \"g_error_max\": ", o); json_num(o, s->max_g_error);
  fprintf(o, ", \"unverified_samples\": %zu", s->unverified);
  fprintf(o, ", \"borrowed_tangents\": %zu", s->borrowed_tangents);
  fputs(", \"duration\": ", o); json_num(o, s->duration);
  fputs(",\n    ", o);
  json_count(o, "weightless", s->weightless, f);
  fputs(",\n    \"comfort\": {\"limits\": {\"g_vertical\": [", o);
  json_num(o, FK_COMFORT_G_VERTICAL_MIN); fputs(", ", o);
  json_num(o, FK_COMFORT_G_VERTICAL_MAX); fputs("], \"g_lateral\": [", o);
  json_num(o, -FK_COMFORT_G_LATERAL_MAX); fputs(", ", o);
  json_num(o, FK_COMFORT_G_LATERAL_MAX); fputs("]},\n      ", o);
  json_count(o, "over_vertical_max", s->over_vertical_max, f);
  fputs(",\n      ", o);
  json_count(o, "under_vertical_min", s->under_vertical_min, f);
  fputs(",\n      ", o);
  json_count(o, "beyond_lateral", s->beyond_lateral, f);
  const char *v = comfort_verdict(s);
  fprintf(o, ",\n      \"within\": %s, \"verdict\": \"%s\"},\n    \"stalled\": %s",
          v[0] == 'w' ? "true" : v[0] == 'b' ? "false" : "null", v,
          s->stalled ? "true" : "false");
  if (s->stalled) {
    fputs(", \"stall\": {\"arclength\": ", o); json_num(o, s->stall_arclength);
    fputs(", \"time\": ", o); json_num(o, s->stall_time);
    fputc('}', o);
  }
  fputs("\n  }", o);
}

/* "+0.500 g (s = 52.3 m)", with its bar where it shows at 3 decimals. */
static void print_extreme(FILE *o, fk_extreme e, const fk_frames *f) {
  if (!isfinite(e.value)) {
    fputs("(no verified sample)", o);
    return;
  }
  /* a value that prints as 0 prints as +0.000, whatever its sign */
  fprintf(o, "%+.3f", fabs(e.value) < RES_G ? 0.0 : e.value);
  if (e.error >= RES_G) fprintf(o, " +- %.3f", e.error);
  fprintf(o, " g (s = %.1f m)", f->arclength[e.sample]);
}

/* The samples, of those reached (< end), whose bars reach beyond the
 * extreme's edge (value + error, sgn = +1; value - error, sgn = -1) by
 * RES_G or more: those that could move the printed extreme (unverified
 * ones always). The JSON's could_exceed counts any excess, however small,
 * which on a plateau (a constant g within rounding) is most samples. */
static size_t visible_exceed(fk_extreme e, const double *x, const double *err, size_t end,
                             double sgn) {
  const double edge = isfinite(e.value) ? sgn * e.value + e.error : -INFINITY;
  size_t k = 0;
  for (size_t i = 0; i < end; i++) {
    double reach = isfinite(x[i]) && isfinite(err[i]) && err[i] >= 0 ? sgn * x[i] + err[i]
                                                                       : INFINITY;
    k += i != e.sample && reach - edge >= RES_G;
  }
  return k;
}

/* The line under a component when a bar could move its extreme visibly. */
static void print_undecided(FILE *o, const char *which, fk_extreme e, const double *x,
                            const double *err, const fk_frames *f, size_t end, double sgn) {
  if (e.farthest >= f->n) return;
  size_t k = visible_exceed(e, x, err, end, sgn);
  if (k == 0) return;
  fprintf(o, "                  %s undecided: %zu sample%s could %s it within %s bar%s, ", which, k,
          k == 1 ? "" : "s", sgn > 0 ? "exceed" : "fall below", k == 1 ? "its" : "their",
          k == 1 ? "" : "s");
  size_t j = e.farthest;
  if (isfinite(e.bound))
    fprintf(o, "to %+.3f g (s = %.1f m: %+.3f +- %.3f g)\n", e.bound, f->arclength[j], x[j],
            err[j]);
  else
    fprintf(o, "without bound (s = %.1f m: %+.3f g, bar not finite)\n", f->arclength[j], x[j]);
}

static void print_component(FILE *o, const char *what, fk_extreme lo, fk_extreme hi,
                            const double *x, const double *err, const fk_frames *f,
                            size_t end) {
  fprintf(o, "  %-15s ", what);
  print_extreme(o, lo, f);
  fputs(" .. ", o);
  print_extreme(o, hi, f);
  fputc('\n', o);
  print_undecided(o, "min", lo, x, err, f, end, -1);
  print_undecided(o, "max", hi, x, err, f, end, 1);
}

/* The first sample of any of the counts' possible ones. */
static size_t first_possible(const fk_rider_summary *s) {
  size_t a = s->over_vertical_max.first_possible, b = s->under_vertical_min.first_possible,
         c = s->beyond_lateral.first_possible;
  return a < b ? (a < c ? a : c) : (b < c ? b : c);
}

static void print_comfort(FILE *o, const fk_rider_summary *s, const fk_frames *f) {
  const fk_rider_count *ov = &s->over_vertical_max, *un = &s->under_vertical_min,
                       *la = &s->beyond_lateral;
  const char *v = comfort_verdict(s);
  if (v[0] == 'w') {
    fputs("  comfort         within the indicative limits (vertical -1.5..+5 g, lateral +-1.5 g)\n",
          o);
    return;
  }
  if (v[0] == 'b')
    fprintf(o, "  comfort         beyond the indicative limits at %zu (vertical > +5 g), "
               "%zu (< -1.5 g), %zu (|lateral| > 1.5 g) samples for certain\n",
            ov->certain, un->certain, la->certain);
  else
    fputs("  comfort         undecided: no sample beyond the indicative limits "
          "(vertical -1.5..+5 g, lateral +-1.5 g) for certain\n", o);
  size_t first = first_possible(s);
  if (ov->possible + un->possible + la->possible)
    fprintf(o, "                  possibly beyond (a bar reaches the limit) at %zu (> +5 g), "
               "%zu (< -1.5 g), %zu (|lateral| > 1.5 g) samples, the first at s = %.1f m\n",
            ov->possible, un->possible, la->possible, f->arclength[first]);
}

void rider_report_summary(FILE *o, const void *ctx) {
  const rider_cli *r = ctx;
  const fk_rider_summary *s = &r->sum;
  const fk_frames *f = r->frames;
  fprintf(o, "  rider           %s, speed max %.3f m/s (s = %.1f m), ride %.2f s\n",
          r->energy ? "speed from energy" : "speed from the time stamps", s->speed_max.value,
          f->arclength[s->speed_max.sample < f->n ? s->speed_max.sample : 0], s->duration);
  const char *how = r->vehicle_used == VEHICLE_GROUND     ? "the horizontal road's up"
                    : r->vehicle_used == VEHICLE_AIRCRAFT ? "coordinated flight: banked for "
                                                               "zero lateral force"
                    : r->opts.up                             ? "the file's up vectors"
                                                             : "banked for zero lateral force";
  fprintf(o, "  vehicle         %s (%s; %s)\n", vehicle_name(r->vehicle_used), how,
          r->vehicle != VEHICLE_AUTO ? "--vehicle"
          : r->enu ? "auto: a geodetic track, --vehicle to change"
                   : "auto: not a geodetic track, --vehicle to change");
  if (r->opts.front) {
    fprintf(o, "  tangent         the file's front vectors (bar %.0e)", r->opts.front_error);
    if (r->front_disagreements)
      fprintf(o, "; %zu samples disagree with the fitted tangent beyond both bars, the first "
                 "at s = %.1f m\n", r->front_disagreements, f->arclength[r->front_first]);
    else
      fputs(", within the bars of the fitted tangent everywhere\n", o);
  }
  const size_t end = s->stall_sample; /* the samples reached (n if no stall) */
  print_component(o, "g vertical", s->vertical_min, s->vertical_max, r->g[0], r->g_error[0], f,
                  end);
  print_component(o, "g lateral", s->lateral_min, s->lateral_max, r->g[1], r->g_error[1], f,
                  end);
  print_component(o, "g longitudinal", s->longitudinal_min, s->longitudinal_max, r->g[2],
                  r->g_error[2], f, end);
  const fk_rider_count *w = &s->weightless;
  if (w->certain)
    fprintf(o, "  weightless      %zu samples for certain (g_vertical + bar < 0), the first at "
               "s = %.1f m\n", w->certain, f->arclength[w->first_certain]);
  if (w->possible)
    fprintf(o, "  %-15s %zu samples possibly (the bar reaches 0 g), the first at s = %.1f m\n",
            w->certain ? "" : "weightless", w->possible, f->arclength[w->first_possible]);
  print_comfort(o, s, f);
  if (s->unverified)
    fprintf(o, "  unverified      %zu samples without a finite bar: never an extreme, "
               "possible in every verdict\n", s->unverified);
  if (s->borrowed_tangents)
    fprintf(o, "  no tangent      %zu samples (stopped: the speed is zero within its bar) take the "
               "nearest sample's heading\n", s->borrowed_tangents);
  if (s->stalled)
    fprintf(o, "  stall           the train stops at s = %.3f m, t = %.3f s\n", s->stall_arclength,
            s->stall_time);
}
