#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"

#include "analysis.h"
#include "curve_options.h"
#include "rider_arrays.h"

static const char help_head[] =
    "usage: frenetkit analyze CURVE [-p NAME=VALUE]... [--range T0:T1] [-n SAMPLES]\n"
    "       frenetkit analyze FILE.fkc [...]   (a curve file: curves/examples/)\n"
    "       frenetkit analyze expr --x X --y Y --z Z --range T0:T1 [-p NAME=VALUE]... [...]\n"
    "                         [--order K] [-o DIR] [--name BASE] [--csv]\n"
    "                         [--tube-radius R] [--tube-sides S] [--compression C]\n"
    "\n"
    "Samples CURVE (see 'frenetkit list'), differentiates it numerically and\n"
    "writes its Frenet frames, curvature and torsion with error bars,\n"
    "quaternions and rotation vectors, and its Frenet rotation curve:\n"
    "  DIR/BASE.vtp          the polyline with its point arrays\n"
    "  DIR/BASE_tube.vtp     a tube turned by the frame, coloured by curvature\n"
    "  DIR/BASE.json         the report\n"
    "  DIR/BASE_columns.vtp  the T, N, B indicatrices on the unit sphere\n"
    "  DIR/BASE_ball.vtp     the rotation vectors in B3(pi) (BASE_sphere.vtp: its boundary)\n"
    "  DIR/BASE_lift.vtp     the quaternion lift, projected from S3 to R3\n"
    "  DIR/BASE_frame.vtp    the frame as glyph-ready point data\n"
    "  DIR/BASE.csv          with --csv: the curve's arrays, one row per sample\n"
    "\n";
static const char help_tail[] =
    "\n"
    "--order defaults to 8. With --speed the curve is taken as a track in metres,\n"
    "z up, and the curve file gets the rider's arrays (g_vertical, g_lateral, ...).\n"
    "\n"
    "exit status: 0 success, 1 failure (e.g. no Frenet frame), 2 usage error.\n";

typedef struct options {
  curve_options c;
  analysis_options a;
  rider_cli rider;
} options;

static int parse_options(int argc, char **argv, options *o) {
  if (curve_options_init(&o->c, argc, argv, fk_catalog_find, "frenetkit list", 1)) return -1;
  analysis_options_init(&o->a, 8);
  rider_cli_init(&o->rider);
  for (int i = 2; i < argc; i++) {
    int used = curve_option(&o->c, argc, argv, &i);
    if (!used) used = analysis_option(&o->a, argc, argv, &i);
    if (!used) used = rider_option(&o->rider, argc, argv, &i);
    if (used < 0) return -1;
    if (!used) {
      message_error("unknown option '%s' (try 'frenetkit analyze --help')", argv[i]);
      return -1;
    }
  }
  if (rider_options_check(&o->rider, 0)) return -1;
  return curve_options_finish(&o->c);
}

/* The limits table (23.45) and the loop closed by the limit frame. */
static int add_limits(const options *o, analysis_report *r) {
  const fk_mat3 *L = &o->c.curve->limit_frame;
  fk_vec3 N_inf = {L->m[0][1], L->m[1][1], L->m[2][1]};
  fk_vec3 B_inf = {L->m[0][2], L->m[1][2], L->m[2][2]};
  double t[LIMIT_ROWS];
  for (int i = 0; i < LIMIT_ROWS / 2; i++) {
    t[i] = -pow(10.0, i + 1);
    t[LIMIT_ROWS / 2 + i] = pow(10.0, i + 1);
  }
  /* 4000 samples of s = atan t keep consecutive frames of the twisted cubic
   * within a few degrees, far below the pi/2 where the lift is ambiguous. */
  if (fk_limit_table(o->c.curve->alpha, o->c.ctx, o->a.order, N_inf, B_inf, t,
                     LIMIT_ROWS, r->limits) != FK_OK ||
      fk_limit_loop_lift(o->c.curve->alpha, o->c.ctx, o->a.order, *L, 4000,
                         &r->loop_lift_closed, &r->loop_max_gap) != FK_OK) {
    message_error("%s: the frame cannot be computed far along the curve", o->c.curve->name);
    return -1;
  }
  r->has_limits = 1;
  return 0;
}

int cmd_analyze(int argc, char **argv) {
  if (cli_wants_help(argc, argv)) {
    fputs(help_head, stdout);
    fputs(curve_options_help, stdout);
    fputs(output_options_help, stdout);
    fputs(analysis_options_help, stdout);
    fputs(rider_options_help, stdout);
    fputs(help_tail, stdout);
    return CLI_EXIT_OK;
  }
  options o = {0};
  if (parse_options(argc, argv, &o)) {
    curve_options_free(&o.c);
    return CLI_EXIT_USAGE;
  }
  int rc = CLI_EXIT_FAILURE;
  analysis a;
  if (analysis_begin(&a, o.c.n)) goto done;
  double bad_t = 0;
  fk_status st = fk_frames_compute_into(o.c.curve->alpha, o.c.ctx, o.c.t0, o.c.t1,
                                        o.a.order, &a.frames, &bad_t);
  if (st != FK_OK) {
    analysis_status_error(st, o.c.curve->name, bad_t, o.c.n);
    goto done;
  }
  a.report.curve = o.c.curve;
  a.report.params = o.c.params;
  a.report.t0 = o.c.t0;
  a.report.t1 = o.c.t1;
  if (analysis_add_rmf(&a) || (o.c.curve->has_limit_frame && add_limits(&o, &a.report)) ||
      (rider_wanted(&o.rider, 0) && add_rider_arrays(&a, &o.rider, 0, NULL)) ||
      analysis_write(&a, &o.c.out, &o.a))
    goto done;
  rc = CLI_EXIT_OK;
done:
  analysis_free(&a);
  curve_options_free(&o.c);
  return rc;
}
