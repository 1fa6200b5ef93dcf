#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/frames_vtp.h"
#include "frenetkit/tube.h"
#include "frenetkit/vec3.h"
#include "curve_options.h"
#include "outset.h"
#include "rotation_files.h"
#include "report.h"

static const char help_head[] =
    "usage: frenetkit analyze CURVE [-p NAME=VALUE]... [--range T0:T1] [-n SAMPLES]\n"
    "       frenetkit analyze FILE.fkc [...]   (a curve file: curves/examples/)\n"
    "       frenetkit analyze expr --x X --y Y --z Z --range T0:T1 [-p NAME=VALUE]... [...]\n"
    "                         [--order K] [-o DIR] [--name BASE]\n"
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
    "\n";
static const char help_tail[] =
    "  --order K         difference order 2, 4, 6 or 8 (default 8)\n"
    "  --tube-radius R   tube radius (default: 1/50 of the bounding box diagonal)\n"
    "  --tube-sides S    sides of the tube, 3..256 (default 12)\n"
    "\n"
    "exit status: 0 success, 1 failure (e.g. no Frenet frame), 2 usage error.\n";

typedef struct options {
  fk_curve_options c;
  size_t sides;
  int order;
  double radius; /* 0: default */
} options;

static int parse_options(int argc, char **argv, options *o) {
  if (fk_curve_options_init(&o->c, argc, argv, fk_catalog_find, "frenetkit list", 1)) return -1;
  o->order = 8;
  o->sides = 12;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i], *v;
    size_t order;
    int shared = fk_curve_option(&o->c, argc, argv, &i);
    if (shared) {
      if (shared < 0) return -1;
    } else if (!strcmp(a, "--order")) {
      if (!(v = fk_option_value(argc, argv, &i)) || fk_parse_size(a, v, 2, 8, &order))
        return -1;
      if (order % 2) {
        fk_cli_error("--order '%s' is not one of 2, 4, 6, 8", v);
        return -1;
      }
      o->order = (int)order;
    } else if (!strcmp(a, "--tube-radius")) {
      if (!(v = fk_option_value(argc, argv, &i)) || fk_parse_double(a, v, &o->radius))
        return -1;
      if (!(o->radius > 0)) {
        fk_cli_error("--tube-radius '%s' must be positive", v);
        return -1;
      }
    } else if (!strcmp(a, "--tube-sides")) {
      if (!(v = fk_option_value(argc, argv, &i)) ||
          fk_parse_size(a, v, FK_TUBE_MIN_SIDES, FK_TUBE_MAX_SIDES, &o->sides))
        return -1;
    } else {
      fk_cli_error("unknown option '%s' (try 'frenetkit analyze --help')", a);
      return -1;
    }
  }
  return fk_curve_options_finish(&o->c);
}

/* 1/50 of the bounding box's diagonal: thin enough to follow the curve,
 * thick enough to show the frame's twist. */
static double default_radius(const fk_frames *f) {
  fk_vec3 lo = f->point[0], hi = f->point[0];
  for (size_t i = 1; i < f->n; i++) {
    fk_vec3 p = f->point[i];
    lo.x = fmin(lo.x, p.x); lo.y = fmin(lo.y, p.y); lo.z = fmin(lo.z, p.z);
    hi.x = fmax(hi.x, p.x); hi.y = fmax(hi.y, p.y); hi.z = fmax(hi.z, p.z);
  }
  double d = fk_vec3_dist(hi, lo); /* scaled: no overflow */
  return d > 0 ? d / 50.0 : 1.0;
}

/* The limits table (23.45) and the loop closed by the limit frame. */
static int add_limits(const options *o, fk_report *r) {
  const fk_mat3 *L = &o->c.curve->limit_frame;
  fk_vec3 N_inf = {L->m[0][1], L->m[1][1], L->m[2][1]};
  fk_vec3 B_inf = {L->m[0][2], L->m[1][2], L->m[2][2]};
  double t[FK_LIMIT_ROWS];
  for (int i = 0; i < FK_LIMIT_ROWS / 2; i++) {
    t[i] = -pow(10.0, i + 1);
    t[FK_LIMIT_ROWS / 2 + i] = pow(10.0, i + 1);
  }
  /* 4000 samples of s = atan t keep consecutive frames of the twisted cubic
   * within a few degrees, far below the pi/2 where the lift is ambiguous. */
  if (fk_limit_table(o->c.curve->alpha, o->c.ctx, o->order, N_inf, B_inf, t,
                     FK_LIMIT_ROWS, r->limits) != FK_OK ||
      fk_limit_loop_lift(o->c.curve->alpha, o->c.ctx, o->order, *L, 4000,
                         &r->loop_lift_closed, &r->loop_max_gap) != FK_OK) {
    fk_cli_error("%s: the frame cannot be computed far along the curve", o->c.curve->name);
    return -1;
  }
  r->has_limits = 1;
  return 0;
}

int fk_cmd_analyze(int argc, char **argv) {
  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(help_head, stdout);
      fputs(fk_curve_options_help, stdout);
      fputs(help_tail, stdout);
      return FK_EXIT_OK;
    }
  options o = {0};
  if (parse_options(argc, argv, &o)) {
    fk_curve_options_free(&o.c);
    return FK_EXIT_USAGE;
  }

  /* The frames are computed straight into the curve file's buffers. */
  fk_frames f;
  fk_vtk_poly *curve_poly;
  char err[FK_PATH_MAX + 256];
  if (fk_frames_curve_poly(o.c.n, &curve_poly, &f, err, sizeof err) != FK_VTK_OK) {
    fk_cli_error("%s", err);
    fk_curve_options_free(&o.c);
    return FK_EXIT_FAILURE;
  }
  double bad_t = 0;
  fk_status st = fk_frames_compute_into(o.c.curve->alpha, o.c.ctx, o.c.t0, o.c.t1,
                                        o.order, &f, &bad_t);
  int rc = FK_EXIT_FAILURE;
  fk_outset out = {0};
  if (st == FK_ENONFINITE) {
    fk_cli_error("%s is not finite at t = %.17g", o.c.curve->name, bad_t);
    goto done;
  }
  if (st == FK_EDEGENERATE) {
    fk_cli_error("%s has no Frenet frame: its curvature (or speed) is zero within the "
                 "error bar at all %zu samples; nothing written", o.c.curve->name, o.c.n);
    goto done;
  }
  if (st != FK_OK) {
    fk_cli_error("%s: %s", o.c.curve->name, fk_status_str(st));
    goto done;
  }

  fk_rmf_summary rmf;
  if (fk_add_rmf_arrays(curve_poly, &f, &rmf)) goto done;
  fk_report r = {.curve = o.c.curve, .params = o.c.params, .t0 = o.c.t0, .t1 = o.c.t1,
                 .frames = &f, .closure = fk_frames_closure(&f), .rmf = &rmf};
  char name[3][FK_PATH_MAX];
  snprintf(name[0], sizeof name[0], "%s.vtp", o.c.name);
  snprintf(name[1], sizeof name[1], "%s_tube.vtp", o.c.name);
  snprintf(name[2], sizeof name[2], "%s.json", o.c.name);
  const char *curve_tmp, *tube_tmp, *json_tmp;
  if ((o.c.curve->has_limit_frame && add_limits(&o, &r)) ||
      fk_outset_prepare_dir(o.c.dir) ||
      !(curve_tmp = fk_outset_add(&out, o.c.dir, name[0])) ||
      !(tube_tmp = fk_outset_add(&out, o.c.dir, name[1])) ||
      !(json_tmp = fk_outset_add(&out, o.c.dir, name[2])))
    goto done;
  for (int i = 0; i < 3; i++) r.files[r.nfiles++] = out.final_path[i];
  double radius = o.radius > 0 ? o.radius : default_radius(&f);
  if (fk_vtk_poly_write(curve_poly, curve_tmp, o.c.compression, 0) != FK_VTK_OK) {
    fk_outset_error(&out, fk_vtk_poly_error(curve_poly));
    goto done;
  }
  if (fk_frames_write_tube(&f, radius, (int)o.sides, tube_tmp, o.c.compression,
                           err, sizeof err)) {
    fk_outset_error(&out, err);
    goto done;
  }
  if (fk_write_rotation_files(&out, o.c.dir, o.c.name, f.quaternion, f.t, f.n,
                              o.c.compression))
    goto done;
  for (int i = 3; i < out.n; i++) r.files[r.nfiles++] = out.final_path[i];
  if (fk_report_write_json(&r, json_tmp) || fk_outset_commit(&out)) goto done;
  fk_report_print_summary(&r, stdout);
  rc = FK_EXIT_OK;
done:
  fk_outset_abort(&out);
  fk_vtk_poly_free(curve_poly); /* and with it the frames */
  fk_curve_options_free(&o.c);
  return rc;
}
