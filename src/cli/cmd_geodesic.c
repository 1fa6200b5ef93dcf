/* frenetkit geodesic / rhumb: a path on the WGS84 ellipsoid (geo.h) analysed
 * as a curve of the distance s travelled, with heading, pitch and roll, and
 * the path's defining property measured: a geodesic's principal normal is
 * the ellipsoid's inward normal, a rhumb line's azimuth is constant. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"
#include "args.h"
#include "attitude_arrays.h"
#include "commands.h"
#include "frenetkit/frames.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

static const char help_fmt[] =
    "usage: frenetkit %s --from LAT,LON --to LAT,LON [--height H] [--frame ecef|enu]\n"
    "                        [-n SAMPLES] [--order K] [-o DIR] [--name BASE]\n"
    "                        [--compression C] [--csv] [--tube-radius R] [--tube-sides S]\n"
    "\n"
    "The %s from --from to --to on the WGS84 ellipsoid (GeographicLib),\n"
    "at constant height H above it, as a curve of the distance s (m) travelled on\n"
    "the ellipsoid, differentiated numerically from GeographicLib's positions.\n"
    "Writes the same files as 'frenetkit analyze', with the point arrays heading,\n"
    "pitch, roll (degrees: the Euler angles psi, theta, phi of (23.40) of the frame\n"
    "[T, left, up] in the local east-north-up frame, wings level) and %s,\n"
    "and in DIR/BASE.json the length, the azimuths and %s.\n"
    "\n"
    "  --from LAT,LON    start, degrees (latitude in [-90, 90])\n"
    "  --to LAT,LON      end\n"
    "  --height H        metres above the ellipsoid, |H| < 1e7 (default 0)\n"
    "  --frame F         coordinates: enu, east-north-up at the start at height H\n"
    "                    (default), or ecef (earth-centred)\n"
    "  -n SAMPLES        2 .. 10^7 (default 1000)\n";
static const char help_tail[] =
    "  (--order: default 8)\n"
    "\n"
    "exit status: 0 success, 1 failure, 2 usage error (including coincident points,\n"
    "antipodal points for a geodesic, a rhumb line to a pole off its meridian).\n";

typedef struct options {
  fk_geo_kind kind;
  const char *from_s, *to_s;
  double from[2], to[2], height;
  int ecef;
  size_t n;
  output_options out;
  analysis_options a;
} options;

/* What was measured along the path: the geodesic's normal angle (rad) or
 * the rhumb line's azimuth deviation (deg), its largest value, where, and
 * frenet.h's bound on it there. */
typedef struct measured {
  const options *o;
  double length, azi1, azi2;
  double max, at_s, bound;
} measured;

static const char *kind_word(fk_geo_kind k) { return k == FK_GEO_RHUMB ? "rhumb" : "geodesic"; }

static int parse_point(const char *opt, const char *s, double ll[2]) {
  if (cli_parse_list(opt, s, ll, 2)) return -1;
  if (ll[0] < -90 || ll[0] > 90) {
    message_error("%s '%s': latitude %.17g is outside [-90, 90]", opt, s, ll[0]);
    return -1;
  }
  return 0;
}

static int parse_options(int argc, char **argv, options *o) {
  output_options_init(&o->out, kind_word(o->kind));
  analysis_options_init(&o->a, 8);
  o->n = 1000;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int used = output_option(&o->out, argc, argv, &i);
    if (!used) used = analysis_option(&o->a, argc, argv, &i);
    if (used < 0) return -1;
    if (used) continue;
    if (!strcmp(a, "--from") || !strcmp(a, "--to")) {
      int from = !strcmp(a, "--from");
      if (!(v = option_value(argc, argv, &i)) || parse_point(a, v, from ? o->from : o->to))
        return -1;
      *(from ? &o->from_s : &o->to_s) = v;
    } else if (!strcmp(a, "--height")) {
      if (!(v = option_value(argc, argv, &i)) || parse_double(a, v, &o->height)) return -1;
      if (!(fabs(o->height) < 1e7)) {
        message_error("--height '%s' is not below 1e7 m in size", v);
        return -1;
      }
    } else if (!strcmp(a, "--frame")) {
      if (!(v = option_value(argc, argv, &i))) return -1;
      if (strcmp(v, "ecef") && strcmp(v, "enu")) {
        message_error("--frame '%s' is not ecef or enu", v);
        return -1;
      }
      o->ecef = !strcmp(v, "ecef");
    } else if (!strcmp(a, "-n")) {
      if (!(v = option_value(argc, argv, &i)) ||
          parse_size(a, v, 2, FK_FRAMES_MAX_SAMPLES, &o->n))
        return -1;
    } else {
      message_error("unknown option '%s' (try 'frenetkit %s --help')", a, kind_word(o->kind));
      return -1;
    }
  }
  if (!o->from_s || !o->to_s) {
    message_error("%s is missing (try 'frenetkit %s --help')", o->from_s ? "--to" : "--from",
                 kind_word(o->kind));
    return -1;
  }
  return 0;
}

static int path_axes(fk_vec3 point, fk_mat3 *axes, const void *path) {
  return fk_geo_path_local_axes(path, point, axes) == FK_OK ? 0 : -1;
}

static fk_vec3 col(fk_mat3 R, int j) { return fk_vec3_make(R.m[0][j], R.m[1][j], R.m[2][j]); }

/* The defining property at every sample, as a point array, and its worst
 * case with the bound there: geodesic, the angle (rad) between N and minus
 * the local up (regular samples; 0 where degenerate); rhumb, |azimuth of T
 * in the local frame - the line's azimuth| (deg). */
static int measure(analysis *a, const fk_geo_path *p, measured *m) {
  const fk_frames *f = &a->frames;
  int geodesic = m->o->kind == FK_GEO_GEODESIC;
  double *dev = fk_vtk_poly_array_f64(a->poly, geodesic ? "normal_angle" : "azimuth_deviation", 1);
  if (!dev) {
    message_error("cannot allocate the %s array", geodesic ? "normal_angle" : "azimuth_deviation");
    return -1;
  }
  size_t worst = f->n;
  m->max = 0;
  for (size_t i = 0; i < f->n; i++) {
    fk_mat3 R;
    dev[i] = 0;
    if (fk_geo_path_local_axes(p, f->point[i], &R) != FK_OK) {
      message_error("no local vertical at sample %zu: %s", i, fk_geo_error());
      return -1;
    }
    if (geodesic) {
      if (f->degenerate[i]) continue;
      fk_vec3 down = fk_vec3_neg(col(R, 2));
      dev[i] = atan2(fk_vec3_norm(fk_vec3_cross(f->N[i], down)), fk_vec3_dot(f->N[i], down));
    } else {
      double e = fk_vec3_dot(f->T[i], col(R, 0)), n = fk_vec3_dot(f->T[i], col(R, 1));
      dev[i] = fabs(remainder(atan2(e, n) * 180 / FK_PI - m->azi1, 360.0));
    }
    if (worst == f->n || dev[i] > m->max) {
      m->max = dev[i];
      worst = i;
    }
  }
  m->at_s = m->bound = NAN;
  if (worst < f->n) {
    m->at_s = f->t[worst];
    if (geodesic) {
      m->bound = f->frame_error[worst];
    } else { /* the horizontal direction of T: |dT| over its horizontal length */
      fk_mat3 R;
      fk_geo_path_local_axes(p, f->point[worst], &R);
      double th = hypot(fk_vec3_dot(f->T[worst], col(R, 0)), fk_vec3_dot(f->T[worst], col(R, 1)));
      m->bound = f->tangent_error[worst] / th * 180 / FK_PI;
    }
  }
  return 0;
}

static void section_json(FILE *o, const void *ctx) {
  const measured *m = ctx;
  const options *op = m->o;
  fprintf(o, "\"from\": [%.17g, %.17g],\n  \"to\": [%.17g, %.17g],\n  \"height\": ", op->from[0],
          op->from[1], op->to[0], op->to[1]);
  json_num(o, op->height);
  fprintf(o, ",\n  \"frame\": \"%s\",\n  \"length\": ", op->ecef ? "ecef" : "enu");
  json_num(o, m->length);
  fputs(",\n  \"azimuths\": [", o);
  json_num(o, m->azi1);
  fputs(", ", o);
  json_num(o, m->azi2);
  fprintf(o, "],\n  \"%s\": {\"value\": ",
          op->kind == FK_GEO_GEODESIC ? "normal_angle_max" : "azimuth_deviation_max");
  json_num(o, m->max);
  fputs(", \"s\": ", o);
  json_num(o, m->at_s);
  fputs(", \"bound\": ", o);
  json_num(o, m->bound);
  fputs("}", o);
}

static void section_summary(FILE *o, const void *ctx) {
  const measured *m = ctx;
  fprintf(o, "  %-10s %.10g m, azimuth %.12g -> %.12g deg\n", kind_word(m->o->kind), m->length,
          m->azi1, m->azi2);
  if (m->o->kind == FK_GEO_GEODESIC)
    fprintf(o, "  N vs -up   max angle %.3g rad at s = %.6g (bound there %.2g)\n", m->max,
            m->at_s, m->bound);
  else
    fprintf(o, "  azimuth    max deviation of T %.3g deg at s = %.6g (bound there %.2g)\n",
            m->max, m->at_s, m->bound);
}

static int run(fk_geo_kind kind, int argc, char **argv) {
  if (cli_wants_help(argc, argv)) {
    int g = kind == FK_GEO_GEODESIC;
    printf(help_fmt, g ? "geodesic" : "rhumb   ", g ? "geodesic" : "rhumb line (constant azimuth)",
           g ? "normal_angle (rad, between N and the inward ellipsoid normal:\n"
               "0 on a geodesic at height 0, O(e^2 H / R) at height H)"
             : "azimuth_deviation (deg, T's azimuth minus the line's: 0 at height 0)",
           g ? "the largest normal angle" : "the largest azimuth deviation");
    fputs(output_options_help, stdout);
    fputs(analysis_options_help, stdout);
    fputs(help_tail, stdout);
    return CLI_EXIT_OK;
  }
  options o = {.kind = kind};
  if (parse_options(argc, argv, &o)) return CLI_EXIT_USAGE;
  fk_geo_enu *enu = NULL;
  fk_geo_path *path = NULL;
  if ((!o.ecef && fk_geo_enu_create(o.from[0], o.from[1], o.height, &enu) != FK_OK) ||
      fk_geo_path_create(kind, o.from[0], o.from[1], o.to[0], o.to[1], o.height, enu, &path) !=
          FK_OK) {
    message_error("--from '%s' --to '%s': %s", o.from_s, o.to_s, fk_geo_error());
    fk_geo_enu_free(enu);
    return CLI_EXIT_USAGE;
  }
  fk_geo_enu_free(enu); /* the path keeps its own copy */
  measured m = {.o = &o, .length = fk_geo_path_length(path)};
  fk_geo_path_azimuths(path, &m.azi1, &m.azi2);
  char summary[160];
  snprintf(summary, sizeof summary, "the %s (%.9g, %.9g) -> (%.9g, %.9g) at height %g m",
           kind == FK_GEO_GEODESIC ? "geodesic" : "rhumb line", o.from[0], o.from[1], o.to[0],
           o.to[1], o.height);
  fk_curve curve = {.name = kind_word(kind), .summary = summary, .t0 = 0, .t1 = m.length,
                    .alpha = fk_geo_path_alpha};
  int rc = CLI_EXIT_FAILURE;
  analysis a;
  if (analysis_begin(&a, o.n)) goto done;
  double bad_t = 0;
  fk_status st = fk_frames_compute_into(fk_geo_path_alpha, path, 0, m.length, o.a.order,
                                        &a.frames, &bad_t);
  if (st != FK_OK) {
    analysis_status_error(st, curve.name, bad_t, o.n);
    goto done;
  }
  a.report.curve = &curve;
  a.report.t0 = 0;
  a.report.t1 = m.length;
  if (report_add_section(&a.report, (report_section){section_json, section_summary, &m}) ||
      analysis_add_rmf(&a) || add_attitude_arrays(&a, NULL, NULL, path_axes, path) ||
      measure(&a, path, &m) || analysis_write(&a, &o.out, &o.a))
    goto done;
  rc = CLI_EXIT_OK;
done:
  analysis_free(&a);
  fk_geo_path_free(path);
  return rc;
}

int cmd_geodesic(int argc, char **argv) { return run(FK_GEO_GEODESIC, argc, argv); }
int cmd_rhumb(int argc, char **argv) { return run(FK_GEO_RHUMB, argc, argv); }
