/* frenetkit aircraft: the flight of section 23.6 (aircraft_path.h), its
 * frames, the coordinated-flight (zero lateral force) body frame from the
 * rider physics, heading, pitch and roll, and on each segment of constant
 * angles the largest deviation from (23.40). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/geo/aircraft_path.h"
#include "analysis.h"
#include "args.h"
#include "attitude_arrays.h"
#include "commands.h"
#include "frenetkit/attitude.h"
#include "frenetkit/frames.h"
#include "frenetkit/geo/geo.h"
#include "frenetkit/rider.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"
#include "frenetkit/vtk/poly_read.h"
#include "rider_arrays.h"

static const char help_head[] =
    "usage: frenetkit aircraft [--speed V] [-n SAMPLES] [--order K] [-o DIR] [--name BASE]\n"
    "                          [--compression C] [--csv] [--tube-radius R] [--tube-sides S]\n"
    "\n"
    "The aircraft of section 23.6: take-off from runway 27L at London Heathrow\n"
    "(heading 270: psi = 180 deg, x east, y north, z up at the runway's centre),\n"
    "a pull-up to a 20 degree climb (theta = -20), at 2000 ft a left turn banked\n"
    "at phi = -30 (radius v^2 cos 20 / (g tan 30) for zero lateral force), a\n"
    "roll-out on the geodesic course to Paris, a level-off, and the geodesic to\n"
    "Paris at constant height (GeographicLib). Constant speed V; the curve is C^4\n"
    "in time at every junction. It is sampled at SAMPLES times and differentiated\n"
    "as exact samples (no smoothing); the body frame [T, left, up] is the\n"
    "coordinated-flight frame (zero lateral force, gravity along -z of the runway\n"
    "frame F0). Writes the files of 'frenetkit analyze' with the rider arrays and\n"
    "heading, pitch, roll (degrees, (23.40) relative to the local east-north-up\n"
    "frame at each sample), and in DIR/BASE.json the segments with their constant\n"
    "angles and the largest deviation from them on each segment's interior.\n"
    "\n"
    "  --speed V         m/s, 30 .. 150 (default 80)\n"
    "  -n SAMPLES        100 .. 10^7 (default 20000)\n";
static const char help_tail[] =
    "  (--order: default 8)\n"
    "\n"
    "exit status: 0 success, 1 failure, 2 usage error.\n";

typedef struct options {
  double speed;
  size_t n;
  output_options out;
  analysis_options a;
} options;

/* One segment's measured attitude: the largest |angle - (23.40)| (deg) in
 * the runway frame F0 and in the local east-north-up frame, over the
 * interior samples, and the largest rotation angle delta (deg) between F0
 * and the local frame (tilt of the vertical and convergence of the
 * meridians). To first order the local angles differ from F0's by at most
 * delta / cos(theta) (psi), delta (theta) and delta (1 + |tan theta|) (phi):
 * the zyx rates for an angular velocity of size delta. */
typedef struct seg_result {
  size_t samples;
  double dev[3], dev_local[3], rotation;
} seg_result;

typedef struct report_ctx {
  const fk_aircraft_path *path;
  seg_result seg[FK_AIRCRAFT_SEGMENTS];
  long half_window;
  fk_vec3 end;          /* the last sample, F0 */
  double end_lat, end_lon, end_h, end_distance;
} report_ctx;

static int parse_options(int argc, char **argv, options *o) {
  output_options_init(&o->out, "aircraft");
  analysis_options_init(&o->a, 8);
  o->speed = 80;
  o->n = 20000;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int used = output_option(&o->out, argc, argv, &i);
    if (!used) used = analysis_option(&o->a, argc, argv, &i);
    if (used < 0) return -1;
    if (used) continue;
    if (!strcmp(a, "--speed")) {
      if (!(v = option_value(argc, argv, &i)) || parse_double(a, v, &o->speed)) return -1;
      if (!(o->speed >= FK_AIRCRAFT_SPEED_MIN && o->speed <= FK_AIRCRAFT_SPEED_MAX)) {
        message_error("--speed '%s' is outside [%g, %g] m/s", v, FK_AIRCRAFT_SPEED_MIN,
                     FK_AIRCRAFT_SPEED_MAX);
        return -1;
      }
    } else if (!strcmp(a, "-n")) {
      /* 100: the interior of the shortest constant segment (the turn, ~26 s
       * of ~4500 s at 80 m/s) then still holds samples beyond the windows */
      if (!(v = option_value(argc, argv, &i)) ||
          parse_size(a, v, 100, FK_FRAMES_MAX_SAMPLES, &o->n))
        return -1;
    } else {
      message_error("unknown option '%s' (try 'frenetkit aircraft --help')", a);
      return -1;
    }
  }
  return 0;
}

static double wrap180(double x) {
  double r = remainder(x, 360.0);
  return r == -180 ? 180 : r;
}

static void max_dev(double *dev, int j, double got, double want) {
  if (isnan(want)) return;
  double d = fabs(wrap180(got - want));
  if (d > dev[j]) dev[j] = d;
}

/* The deviations on each segment's interior: the samples whose difference
 * window (the half window each side, plus one) lies inside the segment, so
 * that no stencil straddles a junction. */
static int measure(const analysis *a, const fk_aircraft_path *p, const fk_vec3 *up,
                   const fk_vec3 *left, report_ctx *r) {
  const fk_frames *f = &a->frames;
  const double *heading = NULL, *pitch = NULL, *roll = NULL;
  for (size_t k = 0; k < fk_vtk_poly_array_count(a->poly); k++) {
    const char *name;
    const void *data;
    fk_vtk_poly_array_info(a->poly, k, &name, NULL, NULL, &data);
    if (!strcmp(name, "heading")) heading = data;
    if (!strcmp(name, "pitch")) pitch = data;
    if (!strcmp(name, "roll")) roll = data;
  }
  if (!heading || !pitch || !roll) {
    message_error("internal: no attitude arrays");
    return -1;
  }
  const double dt = f->t[1] - f->t[0], margin = (double)(r->half_window + 1) * dt;
  const double deg = 180 / FK_PI;
  for (size_t i = 0; i < f->n; i++) {
    int k = fk_aircraft_segment_at(p, f->t[i]);
    const fk_aircraft_segment *s = &p->seg[k];
    if (f->t[i] < s->t0 + margin || f->t[i] > s->t1 - margin) continue;
    fk_attitude at;
    if (fk_attitude_from_frame(f->T[i], left[i], up[i], &at) < 0) {
      message_error("the body frame at t = %.17g is not a rotation", f->t[i]);
      return -1;
    }
    fk_mat3 R;
    if (fk_geo_enu_reverse(p->runway, f->point[i], NULL, NULL, NULL, &R) != FK_OK) {
      message_error("no local vertical at t = %.17g: %s", f->t[i], fk_geo_error());
      return -1;
    }
    seg_result *g = &r->seg[k];
    double psi = k == FK_AIRCRAFT_TURN /* its prescribed heading */ ? fk_aircraft_psi(p, f->t[i]) * deg
                                                              : s->psi;
    max_dev(g->dev, 0, at.psi * deg, psi);
    max_dev(g->dev, 1, at.theta * deg, s->theta);
    max_dev(g->dev, 2, at.phi * deg, s->phi);
    max_dev(g->dev_local, 0, heading[i], psi);
    max_dev(g->dev_local, 1, pitch[i], s->theta);
    max_dev(g->dev_local, 2, roll[i], s->phi);
    /* the angle of the rotation R from F0 to the local frame */
    double rot = fk_vec3_norm(fk_so3_log(R)) * deg;
    if (rot > g->rotation) g->rotation = rot;
    g->samples++;
  }
  for (int k = 0; k < FK_AIRCRAFT_SEGMENTS; k++)
    if (!r->seg[k].samples && !isnan(p->seg[k].phi)) {
      /* interior samples need dt <= T / (2 (half window + 1) + 1) */
      double need = p->t_end * (double)(2 * r->half_window + 3) / (p->seg[k].t1 - p->seg[k].t0);
      message_error("-n %zu leaves no sample inside the %s segment (%.4g s long): use -n %.0f or "
                   "more", f->n, p->seg[k].name, p->seg[k].t1 - p->seg[k].t0, ceil(need) + 1);
      return -1;
    }
  r->end = f->point[f->n - 1];
  if (fk_geo_enu_reverse(p->runway, r->end, &r->end_lat, &r->end_lon, &r->end_h, NULL) != FK_OK ||
      fk_geo_inverse(FK_GEO_GEODESIC, r->end_lat, r->end_lon, FK_PARIS_LAT, FK_PARIS_LON,
                     &r->end_distance, NULL, NULL) != FK_OK) {
    message_error("the end point: %s", fk_geo_error());
    return -1;
  }
  return 0;
}

static void json_angles(FILE *o, const double *v) {
  fputc('[', o);
  for (int j = 0; j < 3; j++) {
    if (j) fputs(", ", o);
    json_num(o, v[j]); /* NaN: null, "varies" */
  }
  fputc(']', o);
}

static void section_json(FILE *o, const void *ctx) {
  const report_ctx *r = ctx;
  const fk_aircraft_path *p = r->path;
  fprintf(o, "\"aircraft\": {\"speed\": %.17g, \"gravity\": %.17g, \"turn_radius\": %.17g, "
             "\"turn_rate\": %.17g,\n    \"course\": %.17g, \"course_iterations\": %d, "
             "\"half_window\": %ld,\n",
          p->v, p->g, p->radius, p->omega, p->psi_course * 180 / FK_PI, p->iterations,
          r->half_window);
  fprintf(o, "    \"runway\": {\"lat\": %.17g, \"lon\": %.17g, \"h\": 0},\n",
          (FK_LHR_27L_LAT + FK_LHR_09R_LAT) / 2, (FK_LHR_27L_LON + FK_LHR_09R_LON) / 2);
  fprintf(o, "    \"paris\": {\"lat\": %.17g, \"lon\": %.17g},\n", FK_PARIS_LAT, FK_PARIS_LON);
  fprintf(o, "    \"cruise\": {\"height\": %.17g, \"azimuth\": %.17g, \"length\": %.17g},\n",
          p->cruise_height, p->cruise_azimuth, p->cruise_length);
  fprintf(o, "    \"end\": {\"t\": %.17g, \"point\": ", p->t_end);
  json_vec(o, r->end);
  fprintf(o, ", \"lat\": %.17g, \"lon\": %.17g, \"h\": %.17g, \"distance_to_paris\": %.17g},\n",
          r->end_lat, r->end_lon, r->end_h, r->end_distance);
  fputs("    \"segments\": [", o);
  for (int k = 0; k < FK_AIRCRAFT_SEGMENTS; k++) {
    const fk_aircraft_segment *s = &p->seg[k];
    const seg_result *g = &r->seg[k];
    double want[3] = {s->psi, s->theta, s->phi};
    if (k == FK_AIRCRAFT_TURN) want[0] = NAN;
    fprintf(o, "%s\n      {\"name\": \"%s\", \"t0\": %.17g, \"t1\": %.17g, \"start\": ", k ? "," : "",
            s->name, s->t0, s->t1);
    json_vec(o, p->start[k]);
    fputs(", \"angles\": ", o);
    json_angles(o, want);
    fprintf(o, ",%s \"interior_samples\": %zu", k == FK_AIRCRAFT_TURN ? " \"heading\": \"prescribed\"," : "",
            g->samples);
    /* the deviations of the angles that are fixed (or prescribed) */
    double d[3], dl[3];
    for (int j = 0; j < 3; j++) {
      int fixed = !isnan(want[j]) || (k == FK_AIRCRAFT_TURN && j == 0);
      d[j] = fixed && g->samples ? g->dev[j] : NAN;
      dl[j] = fixed && g->samples ? g->dev_local[j] : NAN;
    }
    fputs(",\n       \"max_deviation\": ", o);
    json_angles(o, d);
    fputs(", \"max_deviation_local\": ", o);
    json_angles(o, dl);
    fputs(", \"frame_rotation_max\": ", o);
    json_num(o, g->samples ? g->rotation : NAN);
    fputc('}', o);
  }
  fputs("\n    ]}", o);
}

static void section_summary(FILE *o, const void *ctx) {
  const report_ctx *r = ctx;
  const fk_aircraft_path *p = r->path;
  fprintf(o, "  aircraft   %g m/s, turn radius %.6g m, course %.9g deg (psi), cruise at %.6g m\n",
          p->v, p->radius, p->psi_course * 180 / FK_PI, p->cruise_height);
  fprintf(o, "  (23.40)    segment      max |dpsi| max |dtheta|   max |dphi|  (deg, in F0)\n");
  for (int k = 0; k < FK_AIRCRAFT_SEGMENTS; k++) {
    const fk_aircraft_segment *s = &p->seg[k];
    const seg_result *g = &r->seg[k];
    if (!g->samples || (isnan(s->psi) && isnan(s->theta) && isnan(s->phi))) continue;
    double want[3] = {k == FK_AIRCRAFT_TURN ? 0 : s->psi, s->theta, s->phi};
    /* the cruise is level in the LOCAL frame (in F0 it pitches down by
     * the distance over the earth's radius) */
    int local = k == FK_AIRCRAFT_CRUISE;
    fprintf(o, "             %-10s", s->name);
    for (int j = 0; j < 3; j++)
      if (isnan(want[j]))
        fprintf(o, " %12s", "-");
      else
        fprintf(o, " %12.2e", local ? g->dev_local[j] : g->dev[j]);
    fputs(local ? "  (local frame)\n" : "\n", o);
  }
  fprintf(o, "  end        %.3g m from Paris at height %.6g m\n", r->end_distance, r->end_h);
}

int cmd_aircraft(int argc, char **argv) {
  if (cli_wants_help(argc, argv)) {
    fputs(help_head, stdout);
    fputs(output_options_help, stdout);
    fputs(analysis_options_help, stdout);
    fputs(help_tail, stdout);
    return CLI_EXIT_OK;
  }
  options o;
  if (parse_options(argc, argv, &o)) return CLI_EXIT_USAGE;
  fk_aircraft_path path;
  report_ctx rep = {0};
  char err[256];
  if (fk_aircraft_path_init(&path, o.speed, FK_STANDARD_GRAVITY, err, sizeof err)) {
    message_error("%s", err);
    fk_aircraft_path_free(&path);
    return CLI_EXIT_FAILURE;
  }
  int rc = CLI_EXIT_FAILURE;
  analysis a;
  double *t = malloc(o.n * sizeof *t);
  fk_vec3 *p = malloc(o.n * sizeof *p);
  rider_cli rider;
  rider_cli_init(&rider);
  if (!t || !p) {
    message_error("cannot allocate %zu samples", o.n);
    memset(&a, 0, sizeof a);
    goto done;
  }
  if (analysis_begin(&a, o.n)) goto done;
  for (size_t i = 0; i < o.n; i++) {
    t[i] = fk_curve_sample_t(0, path.t_end, (long)o.n, (long)i);
    p[i] = fk_aircraft_alpha(t[i], &path);
  }
  /* Exact samples: the interpolating differences (no smoothing window). */
  fk_sample_opts so = {.order = o.a.order, .half_window = FK_SAMPLE_WINDOW_NONE};
  fk_sample_info info;
  fk_status st = fk_frames_from_samples_into(t, p, &so, &a.frames, &info);
  if (st != FK_OK) {
    analysis_status_error(st, "aircraft", info.bad_index < o.n ? t[info.bad_index] : 0, o.n);
    goto done;
  }
  rep.path = &path;
  rep.half_window = info.half_window;
  fk_curve curve = {.name = "aircraft",
                    .summary = "the aircraft of section 23.6, Heathrow 27L to Paris",
                    .t0 = 0, .t1 = path.t_end, .alpha = fk_aircraft_alpha};
  a.report.curve = &curve;
  a.report.t0 = 0;
  a.report.t1 = path.t_end;
  if (report_add_section(&a.report,
                            (report_section){section_json, section_summary, &rep}) ||
      analysis_add_rmf(&a) || add_rider_arrays(&a, &rider, 1, NULL) ||
      add_attitude_arrays(&a, rider.up, rider.left, attitude_axes_enu, path.runway) ||
      measure(&a, &path, rider.up, rider.left, &rep) || analysis_write(&a, &o.out, &o.a))
    goto done;
  rc = CLI_EXIT_OK;
done:
  analysis_free(&a);
  free(t);
  free(p);
  fk_aircraft_path_free(&path);
  return rc;
}
