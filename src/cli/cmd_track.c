/* frenetkit track: a measured or designed track (a table of points or a GPX
 * file) into frames, curvature and torsion with error bars, and the rider's
 * g-forces.
 *
 * The steps, one file: read (track_input.h: a table, or each GPX segment
 * its own table), clean each table (track_fixes.h: repeated fixes merged,
 * unusable ones dropped, the parameter chosen), convert geodetic positions
 * to east-north-up metres at one origin for the whole file, differentiate,
 * add the rider's and the attitude's arrays, and only when every curve has
 * been computed, write them: NAME for the first curve, NAME_2, NAME_3, ...
 * for the further GPX segments, each its own set of files and report. A
 * bad input therefore writes nothing.
 *
 * The report's "track" section (JSON): format ("xyz", "geodetic", "nl2" or
 * "gpx"), points (after cleaning), points_read, parameter ("time",
 * "chord_length": the chords of the points, or "fitted_chord_length": the
 * chords of the first fit's positions, see fit() below), parameter_asked,
 * time_stamps (track_fixes.h's time state in words), half_window,
 * smoothed, noise, origin (geodetic), gpx {version, segment, segments,
 * kind, track, trkseg, name} (GPX), fixes {repeated, stationary,
 * same_time, no_height, time_missing, time_backwards: {count, first_line,
 * ref_line}, flat, time_equal}, and the loop (see close_track below):
 * closed, closed_by ("option", "auto" or null), last_repeats_first,
 * ends_apart, ends_noise_bound, median_chord (metres) and period (units of
 * the parameter; null when open). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "analysis.h"
#include "args.h"
#include "attitude_arrays.h"
#include "commands.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/track_fit.h"
#include "frenetkit/track_fixes.h"
#include "frenetkit/track_loop.h"
#include "frenetkit/io/track_table.h"
#include "frenetkit/vec3.h"
#include "rider_arrays.h"
#include "track_input.h"

static const char help_head[] =
    "usage: frenetkit track FILE [--format auto|xyz|geodetic|nl2|gpx] [--origin LAT,LON,H]\n"
    "                       [--parameter auto|time|arclength] [--smooth auto|none|K]\n"
    "                       [--order K] [--closed | --open] [--speed V0 ...] [-o DIR]\n"
    "                       [--name BASE] [--csv] [...]\n"
    "\n"
    "Reads a track, a table of points or a GPX file, differentiates the samples\n"
    "(non-uniform differences, or least-squares fits for noisy data, with error\n"
    "bars) and writes the same files as 'frenetkit analyze', plus the rider's\n"
    "g-forces when the parameter is the time or --speed is given.\n"
    "  xyz       header x,y,z or t,x,y,z (metres, seconds)\n"
    "  geodetic  header lat,lon,h or time,lat,lon,h (degrees, metres), taken to\n"
    "            east-north-up metres at --origin (default: the first point),\n"
    "            with heading, pitch and roll arrays (the Euler angles of (23.40))\n"
    "  nl2       the track spline NoLimits 2 exports (position, front, left, up)\n"
    "  gpx       GPX 1.0 or 1.1 (trk/trkseg/trkpt, rte/rtept; lat, lon, ele, time),\n"
    "            recognised by its content whatever the file's name; read as\n"
    "            geodetic. Each segment is its own curve: NAME, NAME_2, NAME_3 ...,\n"
    "            each its own files and report, all at one origin\n"
    "Real logs are cleaned first, and the report says what was done: a fix that\n"
    "repeats the one before (the same time and place) is merged; one at the same\n"
    "time in another place is dropped; points without a height are dropped (none\n"
    "has one: a flat track, h = 0). Time stamps that are all equal, missing on\n"
    "some fixes or going backwards make the parameter the arc length.\n"
    "\n"
    "  --format F        the file's format (default auto: GPX by its content, else\n"
    "                    the table's header)\n"
    "  --origin LAT,LON,H  geodetic: the east-north-up origin\n"
    "  --parameter P     auto (default: the time where it is usable, else the arc\n"
    "                    length), time (refused where unusable), or arclength. The\n"
    "                    arc length: consecutive fixes at one place merged, a fit on\n"
    "                    the chord length of the points, then, where it smoothed,\n"
    "                    the final fit on the chord length of its fitted positions\n"
    "                    (the noise is in the points' chords, not the fitted curve's)\n"
    "  --smooth S        auto (default: a window chosen from the data), none (the\n"
    "                    fewest samples the order needs: clean data), or K samples\n"
    "                    each side (a least-squares fit)\n"
    "  --closed          a closed circuit: the first fix follows the last, every fit\n"
    "                    is centred, wrapping around the ends (none is one-sided),\n"
    "                    and the closure, the lift and the RMF holonomy are reported.\n"
    "                    Without it, a track whose last fix repeats the first within\n"
    "                    the noise is taken as closed, and the summary says so\n"
    "  --open            never closed, even where the last fix repeats the first\n";
static const char help_tail[] =
    "\n"
    "--order auto (the default, but 2 for GPS logs: roads and speed profiles are\n"
    "only twice differentiable at their joins) lets each sample take the order\n"
    "(2, 4, 6 or 8; fits of degree order + 2) with the smallest bar: on clean data\n"
    "a high order with a narrow window, on noisy data a low order with a wide one.\n"
    "exit status: 0 success, 1 failure (a bad file: FILE:LINE: what is wrong;\n"
    "nothing written), 2 usage error.\n";

typedef struct options {
  const char *path;
  fk_track_format format;
  int gpx; /* --format gpx */
  fk_track_parameter parameter;
  int have_origin;
  int order_given; /* --order given: else auto, order 2 for GPS logs */
  int closed;      /* 1 --closed, -1 --open, 0 (default) closed if the ends repeat */
  double origin[3];
  long half_window; /* --smooth (sample_diff.h); the order is a.order */
  output_options out;
  analysis_options a;
  rider_cli rider;
  char base[256];
} options;

/* One curve: the table file's, or one GPX segment's. Never moved once
 * begun (the analysis points into itself). */
typedef struct track_curve {
  const options *o;
  const track_input *in;
  size_t index;
  fk_track_table tab;
  fk_track_fixes fixes;
  fk_track_fit fit;      /* the parameter fitted on (track_fit.h) */
  char name[300];        /* the output base */
  char what[400];        /* track_input's description; "" for a table */
  char label[OUT_PATH_MAX + 64]; /* messages: FILE, or FILE:LINE: segment K of N */
  output_options out;
  analysis a;
  fk_curve curve;
  rider_cli rider;
  fk_sample_info info;
  fk_sample_opts smooth; /* the options' window and order, the curve's rounding */
  fk_vec3 quantum;       /* the printed quantum of the coordinates as read */
  double time_origin;    /* the first fix's time (s since 1970) that t counts
                            from, for date-time stamps; NaN: t as read */
  double origin[3];
  /* the loop (close_track) */
  int closed;            /* fitted as one period of a closed curve */
  const char *closed_by; /* "option" (--closed), "auto", or NULL (open) */
  int appended;          /* the first fix was appended after the last */
  fk_track_ends ends;    /* before closing, metres (track_loop.h) */
} track_curve;

/* The file's name without folders and extension: the default base name. */
static void base_name(const char *path, char *out, size_t len) {
  const char *slash = strrchr(path, '/');
  snprintf(out, len, "%s", slash ? slash + 1 : path);
  char *dot = strrchr(out, '.');
  if (dot && dot != out) *dot = '\0';
}

static int parse_smooth(const char *v, long *half_window) {
  size_t k;
  if (!strcmp(v, "auto")) *half_window = FK_SAMPLE_WINDOW_AUTO;
  else if (!strcmp(v, "none")) *half_window = FK_SAMPLE_WINDOW_NONE;
  else if (!parse_size("--smooth", v, 1, 1000000, &k)) *half_window = (long)k;
  else return -1;
  return 0;
}

static int parse_options(int argc, char **argv, options *o) {
  if (argc < 2 || argv[1][0] == '-') {
    message_error("no track given: the first argument is its file (try 'frenetkit track --help')");
    return -1;
  }
  o->path = argv[1];
  base_name(o->path, o->base, sizeof o->base);
  output_options_init(&o->out, o->base);
  analysis_options_init(&o->a, FK_SAMPLE_ORDER_AUTO);
  rider_cli_init(&o->rider);
  o->half_window = FK_SAMPLE_WINDOW_AUTO;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i], *v;
    if (!strcmp(a, "--order")) o->order_given = 1;
    int used = output_option(&o->out, argc, argv, &i);
    if (!used) used = analysis_option(&o->a, argc, argv, &i);
    if (!used) used = rider_option(&o->rider, argc, argv, &i);
    if (used < 0) return -1;
    if (used) continue;
    if (!strcmp(a, "--format")) {
      if (!(v = option_value(argc, argv, &i))) return -1;
      /* gpx is the CLI's: track_table.h reads tables only (track_input.h). */
      o->gpx = !strcmp(v, "gpx");
      if (o->gpx) o->format = FK_TRACK_AUTO;
      else if (fk_track_format_parse(v, &o->format)) {
        message_error("--format '%s' is not one of auto, xyz, geodetic, nl2, gpx", v);
        return -1;
      }
    } else if (!strcmp(a, "--origin")) {
      if (!(v = option_value(argc, argv, &i)) || cli_parse_list(a, v, o->origin, 3))
        return -1;
      if (!(fabs(o->origin[0]) <= 90)) {
        message_error("--origin '%s': latitude %g is outside [-90, 90]", v, o->origin[0]);
        return -1;
      }
      o->have_origin = 1;
    } else if (!strcmp(a, "--parameter")) {
      if (!(v = option_value(argc, argv, &i))) return -1;
      if (fk_track_parameter_parse(v, &o->parameter)) {
        message_error("--parameter '%s' is not one of auto, time, arclength", v);
        return -1;
      }
    } else if (!strcmp(a, "--closed") || !strcmp(a, "--open")) {
      const int want = a[2] == 'c' ? 1 : -1;
      if (o->closed == -want) {
        message_error("--closed and --open exclude each other");
        return -1;
      }
      o->closed = want;
    } else if (!strcmp(a, "--smooth")) {
      if (!(v = option_value(argc, argv, &i)) || parse_smooth(v, &o->half_window)) {
        if (v) message_error("--smooth '%s' is not auto, none or a number of samples", v);
        return -1;
      }
    } else {
      message_error("unknown option '%s' (try 'frenetkit track --help')", a);
      return -1;
    }
  }
  /* what needs --speed whatever the table; the rest once it is read */
  return rider_options_check(&o->rider, 1);
}

/* A time stamp at or above this (1973-03-03) is taken as a date-time,
 * seconds since 1970, rather than a clock of the user's that starts near 0. */
#define DATE_TIME_MIN 1e8

/* "2026-05-01T10:00:00Z" for seconds since 1970, with the milliseconds
 * ("...:00.012Z") if ms. */
static void iso_utc(double v, int ms, char *buf, size_t len) {
  const double whole = floor(v);
  const time_t sec = (time_t)whole;
  struct tm *g = gmtime(&sec);
  char date[32] = "?";
  if (g) strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", g);
  if (ms) snprintf(buf, len, "%s.%03dZ", date, (int)fmin(999, floor((v - whole) * 1000 + 0.5)));
  else snprintf(buf, len, "%sZ", date);
}

/* "time stamps ..." of a time state, for messages and the summary. */
static void time_reason(const fk_track_fixes *r, char *buf, size_t len) {
  switch (r->time) {
  case FK_TRACK_TIME_EQUAL: {
    double v = r->time_equal;
    char iso[40] = "";
    /* Seconds since 1970 (track_table.h): shown as a date when they look
     * like one (1990 .. 2200), since a placeholder date is the usual cause. */
    if (v >= 631152000.0 && v < 7258118400.0) {
      char date[32];
      iso_utc(v, 0, date, sizeof date);
      snprintf(iso, sizeof iso, " (%s)", date);
    }
    snprintf(buf, len, "the time stamps are all equal, %.17g s%s: they carry no information",
             v, iso);
    break;
  }
  case FK_TRACK_TIME_MISSING:
    snprintf(buf, len, "%zu fix%s no time stamp (first line %ld)", r->time_missing.count,
             r->time_missing.count == 1 ? " has" : "es have", r->time_missing.line);
    break;
  case FK_TRACK_TIME_BACKWARDS:
    snprintf(buf, len, "the time goes backwards at %zu fix%s (first line %ld, before line %ld's time)",
             r->backwards.count, r->backwards.count == 1 ? "" : "es", r->backwards.line,
             r->backwards.ref_line);
    break;
  case FK_TRACK_TIME_NOT_ASKED:
    snprintf(buf, len, "--parameter arclength: the time stamps are set aside");
    break;
  default: snprintf(buf, len, "%s", fk_track_time_state_text(r->time)); break;
  }
}

/* The rules of track_fixes.h on c->tab. 0, or -1 after a message. */
static int clean(track_curve *c) {
  const char *path = c->o->path;
  fk_status st = fk_track_fixes_apply(&c->tab, c->o->parameter, &c->fixes);
  if (st == FK_ENONFINITE) {
    message_error("%s:%ld: a coordinate or time is not finite", path, c->fixes.bad_line);
    return -1;
  }
  if (st != FK_OK) {
    char why[256];
    time_reason(&c->fixes, why, sizeof why);
    if (c->fixes.bad_line > 0)
      message_error("%s:%ld: --parameter time: %s", path, c->fixes.bad_line, why);
    else
      message_error("%s: --parameter time: %s", c->label, why);
    return -1;
  }
  return 0;
}

/* Enough points for the window, after cleaning (and merging zero chords);
 * a closed track's last sample, the first's repeat, is not one of them. */
static int enough(const track_curve *c, size_t min_points) {
  const size_t n = c->tab.n - (c->closed && c->tab.n ? 1 : 0);
  if (n >= min_points) return 0;
  message_error("%s: %zu point%s%s, at least %zu needed", c->label, n, n == 1 ? "" : "s",
               c->fixes.n_in > n ? " left after merging and dropping" : "", min_points);
  return -1;
}

/* The origin: --origin, else the first fix of the file's first curve. */
static int make_enu(const options *o, const fk_track_table *first, fk_geo_enu **enu,
                    double *origin) {
  origin[0] = o->have_origin ? o->origin[0] : first->p[0].x;
  origin[1] = o->have_origin ? o->origin[1] : first->p[0].y;
  origin[2] = o->have_origin ? o->origin[2] : first->p[0].z;
  if (fk_geo_enu_create(origin[0], origin[1], origin[2], enu) != FK_OK) {
    message_error("--origin: %s", fk_geo_error());
    return -1;
  }
  return 0;
}

/* Geodetic rows (lat, lon, h) to east-north-up metres. */
static int to_enu(const char *path, const fk_geo_enu *enu, fk_track_table *tab) {
  for (size_t i = 0; i < tab->n; i++) {
    fk_vec3 g = tab->p[i];
    if (fk_geo_enu_forward(enu, g.x, g.y, g.z, &tab->p[i], NULL) != FK_OK) {
      message_error("%s:%ld: %s", path, tab->line[i], fk_geo_error());
      return -1;
    }
  }
  return 0;
}

/* The rounding bound of a GPS log's coordinates (fk_sample_opts'
 * half_quantum): half the quantum of the coordinates as read (lat, lon to
 * 1e-6 or 1e-8 degrees, heights to 1 m or 1 cm), where they change slowly
 * (fk_track_slow_quantum; elsewhere the rounding errors of successive fixes are
 * independent, and the measured noise covers them as it covers the
 * rounding of every table), through the map to east-north-up metres: its
 * Jacobian at the first fix, by differences of one quantum (the map is
 * linear to ~1e-9 over that, and its Jacobian changes by ~1.6e-4 per km
 * across the track, which the bound's 1% margin covers). Tables of x, y, z
 * are not given one: their printed digits may be exact (integers of a
 * designed curve), and the measured noise covers their rounding. */
static int rounding_bound(const fk_geo_enu *enu, const fk_track_table *tab, fk_vec3 q,
                          fk_vec3 *half) {
  *half = (fk_vec3){0, 0, 0};
  if (!enu) return 0;
  q = fk_track_slow_quantum(tab, q);
  const fk_vec3 g = tab->p[0], step[3] = {{q.x, 0, 0}, {0, q.y, 0}, {0, 0, q.z}};
  fk_vec3 e0, e, sum = {0, 0, 0};
  if (fk_geo_enu_forward(enu, g.x, g.y, g.z, &e0, NULL) != FK_OK) return -1;
  for (int k = 0; k < 3; k++) {
    const fk_vec3 h = fk_vec3_add(g, step[k]);
    if (fk_geo_enu_forward(enu, h.x, h.y, h.z, &e, NULL) != FK_OK) return -1;
    const fk_vec3 d = fk_vec3_sub(e, e0);
    sum = fk_vec3_add(sum, (fk_vec3){fabs(d.x), fabs(d.y), fabs(d.z)});
  }
  *half = fk_vec3_scale(sum, 0.5 * 1.01);
  return 0;
}

/* ---- closed circuits -------------------------------------------------------- */

/* Whether the track is a closed circuit (after cleaning and the conversion
 * to metres): --closed, or (without --open) a last fix that repeats the
 * first within the noise (track_loop.h), and if so its loop closed in the
 * table. 0, or -1 after a message. */
static int close_track(track_curve *c, size_t min_points) {
  if (c->tab.n < min_points) return 0; /* enough() says so */
  const int timed = c->fixes.parameter == FK_TRACK_PARAMETER_TIME;
  if (fk_track_ends_measure(&c->tab, timed, c->smooth.half_quantum, &c->ends) != FK_OK) {
    message_error("out of memory");
    return -1;
  }
  c->closed = c->o->closed > 0 || (c->o->closed == 0 && c->ends.last_repeats);
  c->closed_by = !c->closed ? NULL : c->o->closed > 0 ? "option" : "auto";
  if (!c->closed) return 0;
  c->appended = !c->ends.last_repeats;
  if (fk_track_loop_close(&c->tab, &c->ends) != FK_OK) {
    message_error("out of memory");
    return -1;
  }
  return 0;
}

static int fit_error(const track_curve *c, fk_status st, size_t min_points) {
  const char *path = c->o->path;
  size_t i = c->info.bad_index, n = c->tab.n;
  if (st == FK_EINVAL && i < n)
    message_error("%s:%ld: the parameter does not increase", path, c->tab.line[i]);
  else if (st == FK_EINVAL)
    message_error("%s: %zu points are too few for the window (at least %zu)", c->label, n,
                 min_points);
  else if (st == FK_ENONFINITE && i < n)
    message_error("%s:%ld: not finite", path, c->tab.line[i]);
  else
    analysis_status_error(st, c->label, 0, n);
  return -1;
}

/* The frames of c on its time or arc length (track_fit.h). 0, or -1 after
 * a message. */
static int fit(track_curve *c, size_t min_points) {
  const fk_track_table *tab = &c->tab;
  const int timed = c->fixes.parameter == FK_TRACK_PARAMETER_TIME;
  /* Date-time stamps (seconds since 1970, ~1.8e9 in 2026) count from the
   * first fix, which the report names: t = 12.4 s reads better than
   * t = 1777629612.4, and the differences are exact (Sterbenz). */
  c->time_origin = timed && tab->time[0] >= DATE_TIME_MIN ? tab->time[0] : NAN;
  c->smooth.closed = c->closed;
  fk_status st = fk_track_frames(tab, timed, c->time_origin, &c->smooth, &c->a.frames, &c->info,
                                 &c->fit);
  /* No sample with a frame (a straight road, or noise that hides every
   * turn) is not a refusal: the tangents, speeds, stops and bars are still
   * what the data say, and the report says that no curvature is resolved. */
  if (st == FK_OK || st == FK_EDEGENERATE) return 0;
  const size_t bad = c->fit.bad_chord;
  if (st == FK_EINVAL && bad < tab->n) {
    message_error("%s:%ld: the chord from line %ld is too short to advance the arc length "
                  "(%.3g m at %.17g m)", c->o->path, tab->line[bad], tab->line[bad - 1],
                  fk_vec3_dist(tab->p[bad], tab->p[bad - 1]), c->fit.bad_chord_at);
    return -1;
  }
  return fit_error(c, st, min_points);
}

/* ---- the report's "track" section ----------------------------------------- */

static void json_event(FILE *f, const char *key, fk_track_fix_event e) {
  fprintf(f, "\"%s\": {\"count\": %zu, \"first_line\": ", key, e.count);
  if (e.count) fprintf(f, "%ld", e.line);
  else fputs("null", f);
  fputs(", \"ref_line\": ", f);
  if (e.count && e.ref_line > 0) fprintf(f, "%ld", e.ref_line);
  else fputs("null", f);
  fputc('}', f);
}

static const char *format_name(const track_curve *c) {
  return c->in->gpx ? "gpx" : fk_track_format_name(c->tab.format);
}

static void track_json(FILE *f, const void *ctx) {
  const track_curve *c = ctx;
  const fk_track_fixes *r = &c->fixes;
  fprintf(f, "\"track\": {\"format\": \"%s\", \"points\": %zu, \"points_read\": %zu, ",
          format_name(c), c->tab.n - (size_t)c->appended, r->n_in);
  fprintf(f, "\"parameter\": \"%s\", \"parameter_asked\": \"%s\", \"time_stamps\": ",
          fk_track_fit_parameter_name(c->fit.parameter), fk_track_parameter_name(c->o->parameter));
  json_str(f, fk_track_time_state_text(r->time));
  if (c->smooth.order == FK_SAMPLE_ORDER_AUTO) fputs(", \"order\": \"auto\"", f);
  else fprintf(f, ", \"order\": %d", c->smooth.order);
  fprintf(f, ", \"orders_used\": {\"2\": %zu, \"4\": %zu, \"6\": %zu, \"8\": %zu}",
          c->info.order_count[1], c->info.order_count[2], c->info.order_count[3],
          c->info.order_count[4]);
  fprintf(f, ", \"half_window\": %ld, \"smoothed\": %s, \"noise\": ", c->info.half_window,
          c->info.smoothed ? "true" : "false");
  json_vec(f, c->info.noise);
  fputs(", \"time_origin\": ", f);
  if (isnan(c->time_origin)) {
    fputs("null", f);
  } else {
    char iso[64];
    iso_utc(c->time_origin, 1, iso, sizeof iso);
    fprintf(f, "{\"seconds\": %.17g, \"utc\": \"%s\"}", c->time_origin, iso);
  }
  fputs(", \"quantum\": ", f);
  json_vec(f, c->quantum);
  fputs(", \"rounding\": ", f);
  json_vec(f, c->smooth.half_quantum);
  if (c->tab.format == FK_TRACK_GEODETIC) {
    fputs(", \"origin\": ", f);
    json_vec(f, (fk_vec3){c->origin[0], c->origin[1], c->origin[2]});
  }
  if (c->in->gpx) {
    const track_piece *p = &c->in->piece[c->index];
    fprintf(f, ", \"gpx\": {\"version\": \"%s\", \"segment\": %zu, \"segments\": %zu, "
               "\"kind\": \"%s\", \"track\": %zu, \"trkseg\": ",
            c->in->gpx_version == 11 ? "1.1" : c->in->gpx_version == 10 ? "1.0" : "",
            c->index + 1, c->in->n, p->kind == FK_GPX_ROUTE ? "rte" : "trk", p->track + 1);
    if (p->kind == FK_GPX_TRACK) fprintf(f, "%zu", p->part + 1);
    else fputs("null", f);
    fputs(", \"name\": ", f);
    if (p->name) json_str(f, p->name);
    else fputs("null", f);
    fputc('}', f);
  }
  fprintf(f, ", \"closed\": %s, \"closed_by\": ", c->closed ? "true" : "false");
  if (c->closed_by) json_str(f, c->closed_by);
  else fputs("null", f);
  fprintf(f, ", \"last_repeats_first\": %s, \"ends_apart\": ",
          c->ends.last_repeats ? "true" : "false");
  json_num(f, c->ends.apart);
  fputs(", \"ends_noise_bound\": ", f);
  json_num(f, c->ends.noise);
  fputs(", \"median_chord\": ", f);
  json_num(f, c->ends.median_chord);
  fputs(", \"period\": ", f);
  if (c->closed) json_num(f, c->smooth.period);
  else fputs("null", f);
  fputs(", \"fixes\": {", f);
  json_event(f, "repeated", r->repeated);
  fputs(", ", f);
  json_event(f, "stationary", r->stationary);
  fputs(", ", f);
  json_event(f, "same_time", r->same_time);
  fputs(", ", f);
  json_event(f, "no_height", r->no_height);
  fputs(", ", f);
  json_event(f, "time_missing", r->time_missing);
  fputs(", ", f);
  json_event(f, "time_backwards", r->backwards);
  fprintf(f, ", \"flat\": %s, \"time_equal\": ", r->flat ? "true" : "false");
  json_num(f, r->time_equal);
  fputs("}}", f);
}

static const char *param_words(fk_track_fit_parameter p) {
  return p == FK_TRACK_FIT_TIME                    ? "time"
         : p == FK_TRACK_FIT_FITTED_CHORD_LENGTH ? "arc length (of the fitted curve)"
                                                  : "arc length (chords of the points)";
}

/* "N fix(es) ... (first line L[, ... line M])" */
static void summary_event(FILE *f, int *first, const char *what_one, const char *what_many,
                          fk_track_fix_event e, const char *ref) {
  if (!e.count) return;
  fprintf(f, "  %-16s%zu %s (first line %ld", *first ? "fixes" : "", e.count,
          e.count == 1 ? what_one : what_many, e.line);
  if (ref && e.ref_line > 0) fprintf(f, ", %s line %ld", ref, e.ref_line);
  fputs(")\n", f);
  *first = 0;
}

/* The loop's line (close_track): how it was closed, or why not. */
static void closed_summary(FILE *f, const track_curve *c) {
  const double gap = c->ends.apart, bound = c->ends.noise;
  const double steps = c->ends.median_chord > 0 ? gap / c->ends.median_chord : 0;
  const char *head = "  closed          ", *more = "\n                  ";
  if (!c->closed) {
    if (c->ends.last_repeats)
      fprintf(f, "%sno (--open), though the last fix repeats the first within the%s"
                 "noise (%.3g m apart, within %.3g m)\n", head, more, gap, bound);
    return;
  }
  if (c->ends.last_repeats && !strcmp(c->closed_by, "auto"))
    fprintf(f, "%sthe last fix repeats the first within the noise (%.3g m apart,%s"
               "within %.3g m): taken as closed, every fit wraps around the ends%s"
               "(--open fits it open)\n", head, gap, more, bound, more);
  else if (c->ends.last_repeats)
    fprintf(f, "%s--closed; the last fix repeats the first within the noise (%.3g m%s"
               "apart, within %.3g m): it closes the loop\n", head, gap, more, bound);
  else if (steps <= FK_TRACK_ENDS_FAR_STEPS)
    fprintf(f, "%s--closed: the ends are %.3g m apart (%.2g median steps); the first%s"
               "fix is repeated after the last to close the loop\n", head, gap, steps, more);
  else
    fprintf(f, "%s--closed, but the ends are %.3g m apart (%.3g median steps; the%s"
               "noise explains %.3g m): the loop is closed by a jump of that length,%s"
               "which the fits near the ends wrap across\n", head, gap, steps, more, bound, more);
}

static void track_summary(FILE *f, const void *ctx) {
  const track_curve *c = ctx;
  const fk_track_fixes *r = &c->fixes;
  const size_t fixes = c->tab.n - (size_t)c->appended; /* the closing repeat is no fix */
  char n_text[64];
  if (r->n_in != fixes) snprintf(n_text, sizeof n_text, "%zu of %zu", fixes, r->n_in);
  else snprintf(n_text, sizeof n_text, "%zu", fixes);
  fprintf(f, "  track           %s: %s points (%s), parameter %s, window %ld samples%s,\n"
             "                  noise (%.3g, %.3g, %.3g)\n",
          c->o->path, n_text, c->what[0] ? c->what : format_name(c),
          param_words(c->fit.parameter), 2 * c->info.half_window + 1,
          c->info.smoothed ? " (least squares)" : "", c->info.noise.x, c->info.noise.y,
          c->info.noise.z);
  closed_summary(f, c);
  if (c->a.frames.degenerate_count == c->a.frames.n)
    fputs("  frames          none: the curvature is zero within its bar at every sample (a\n"
          "                  straight track, or noise that hides every turn); the tangents,\n"
          "                  speeds and what follows from them are still given, the rotation\n"
          "                  files are empty and the tube follows the rotation-minimising frame\n",
          f);
  if (!isnan(c->time_origin)) {
    char iso[64];
    iso_utc(c->time_origin, 1, iso, sizeof iso);
    fprintf(f, "  time            t in seconds from %s (the first fix)\n", iso);
  }
  const fk_vec3 q = c->quantum, hq = c->smooth.half_quantum;
  if (hq.x > 0 || hq.y > 0 || hq.z > 0)
    fprintf(f, "  rounding        printed to (%.3g, %.3g, %.3g), slowly changing: each fit "
               "bounded for +-(%.3g, %.3g, %.3g) m of it\n", q.x, q.y, q.z, hq.x, hq.y, hq.z);
  if (c->smooth.order == FK_SAMPLE_ORDER_AUTO)
    fprintf(f, "  orders          chosen per sample: 2 at %zu, 4 at %zu, 6 at %zu, 8 at %zu\n",
            c->info.order_count[1], c->info.order_count[2], c->info.order_count[3],
            c->info.order_count[4]);
  int first = 1;
  summary_event(f, &first, "repeated fix merged", "repeated fixes merged", r->repeated,
                "the same as");
  summary_event(f, &first, "fix at one place merged (zero chord)",
                "fixes at one place merged (zero chord)", r->stationary, "the place of");
  summary_event(f, &first, "fix at the time of another, elsewhere, dropped",
                "fixes at the time of another, elsewhere, dropped", r->same_time, "the time of");
  summary_event(f, &first, "fix without a height dropped", "fixes without a height dropped",
                r->no_height, NULL);
  if (r->flat) fprintf(f, "  %-16sno heights: a flat track (h = 0)\n", first ? "fixes" : "");
  if (r->time != FK_TRACK_TIME_USED && r->time != FK_TRACK_TIME_NONE) {
    char why[256];
    time_reason(r, why, sizeof why);
    fprintf(f, "  parameter       the arc length: %s\n", why);
  }
  if (c->fit.fitted_fault < c->tab.n)
    fprintf(f, "  parameter       the chords of the points: the fitted curve's chord is zero at "
               "line %ld\n", c->tab.line[c->fit.fitted_fault]);
}

/* ---- the command ------------------------------------------------------------ */

/* Frames, report sections and arrays of one curve (not yet written). */
static int analyse(track_curve *c, const fk_geo_enu *enu, size_t min_points) {
  const int timed = c->fixes.parameter == FK_TRACK_PARAMETER_TIME;
  if (analysis_begin(&c->a, c->tab.n) || fit(c, min_points)) return -1;
  /* a closed track's frames close (its last sample repeats the first):
   * periodic, so the report gives the closure */
  c->curve = (fk_curve){.name = c->name, .summary = c->o->path,
                        .periodicity = c->closed ? FK_CURVE_PERIODIC : FK_APERIODIC,
                        .period = c->closed ? c->smooth.period : 0};
  c->a.report.curve = &c->curve;
  c->a.report.source = c->o->path;
  c->a.report.t0 = c->a.frames.t[0];
  c->a.report.t1 = c->a.frames.t[c->tab.n - 1];
  /* rider.h, "Given tangents": a designed track's Front vectors are exact to
   * their digits, where the fitted tangent carries the fit's bias */
  c->rider.opts.front = c->tab.front;
  c->rider.opts.front_error = FK_NL2_FRONT_ERROR;
  if (report_add_section(&c->a.report, (report_section){track_json, track_summary, c}) ||
      analysis_add_rmf(&c->a) ||
      (rider_wanted(&c->rider, timed) &&
       add_rider_arrays(&c->a, &c->rider, timed, c->tab.up)) ||
      (enu && add_attitude_arrays(&c->a, c->rider.up, c->rider.left, attitude_axes_enu,
                                     enu)))
    return -1;
  return 0;
}

int cmd_track(int argc, char **argv) {
  if (cli_wants_help(argc, argv)) {
    fputs(help_head, stdout);
    fputs(output_options_help, stdout);
    fputs(analysis_options_help, stdout);
    fputs(rider_options_help, stdout);
    fputs(help_tail, stdout);
    return CLI_EXIT_OK;
  }
  options o = {0};
  if (parse_options(argc, argv, &o)) return CLI_EXIT_USAGE;

  int rc = CLI_EXIT_FAILURE;
  track_input in = {0};
  track_curve *cs = NULL;
  size_t nc = 0;
  fk_geo_enu *enu = NULL;
  double origin[3] = {0, 0, 0};
  size_t min_points = fk_sample_min_points(&(fk_sample_opts){.order = o.a.order,
                                                              .half_window = o.half_window});
  if (track_input_read(o.path, o.gpx, o.format, min_points, &in)) goto done;
  if (!(cs = calloc(in.n, sizeof *cs))) {
    message_error("out of memory");
    goto done;
  }
  /* Read and clean every curve before any is computed: a bad fix anywhere
   * refuses the file. */
  for (; nc < in.n; nc++) {
    track_curve *c = &cs[nc];
    c->o = &o;
    c->in = &in;
    c->index = nc;
    c->tab = in.piece[nc].tab; /* taken over */
    memset(&in.piece[nc].tab, 0, sizeof in.piece[nc].tab);
    track_piece_describe(&in, nc, c->what, sizeof c->what);
    if (nc == 0) snprintf(c->name, sizeof c->name, "%s", o.out.name);
    else snprintf(c->name, sizeof c->name, "%s_%zu", o.out.name, nc + 1);
    c->out = o.out;
    c->out.name = c->name;
    if (in.n > 1)
      snprintf(c->label, sizeof c->label, "%s:%ld: segment %zu of %zu", o.path, c->tab.line[0],
               nc + 1, in.n);
    else
      snprintf(c->label, sizeof c->label, "%s", o.path);
    if (clean(c)) {
      nc++;
      goto done;
    }
  }
  if (cs[0].tab.format == FK_TRACK_GEODETIC && make_enu(&o, &cs[0].tab, &enu, origin))
    goto done;
  o.rider.enu = enu;
  for (size_t k = 0; k < nc; k++) {
    track_curve *c = &cs[k];
    memcpy(c->origin, origin, sizeof origin);
    c->quantum = fk_track_quantum(c->tab.p, c->tab.n);
    /* GPS logs: roads and speed profiles are twice differentiable at their
     * joins only, where the higher orders' bias bounds do not hold */
    c->smooth = (fk_sample_opts){.order = !o.order_given && enu ? 2 : o.a.order,
                                 .half_window = o.half_window};
    if (c->tab.n && rounding_bound(enu, &c->tab, c->quantum, &c->smooth.half_quantum)) {
      message_error("%s:%ld: %s", o.path, c->tab.line[0], fk_geo_error());
      goto done;
    }
    if ((enu && to_enu(o.path, enu, &c->tab)) ||
        fk_track_fixes_merge_zero_chords(&c->tab, &c->fixes) != FK_OK ||
        close_track(c, min_points) || enough(c, min_points) ||
        rider_options_check(&o.rider, c->fixes.parameter == FK_TRACK_PARAMETER_TIME))
      goto done;
    c->rider = o.rider; /* each curve its own rider (it outlives the report) */
  }
  for (size_t k = 0; k < nc; k++)
    if (analyse(&cs[k], enu, min_points)) goto done;
  /* Each curve's set is all or nothing (output_set.h); a write that fails
   * after an earlier curve was written leaves that one, named on stdout. */
  for (size_t k = 0; k < nc; k++)
    if (analysis_write(&cs[k].a, &cs[k].out, &o.a)) goto done;
  rc = CLI_EXIT_OK;
done:
  for (size_t k = 0; k < nc; k++) {
    analysis_free(&cs[k].a);
    fk_track_table_free(&cs[k].tab);
  }
  free(cs);
  fk_geo_enu_free(enu);
  track_input_free(&in);
  return rc;
}
