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
#include "outset.h"
#include "report.h"

static const char help[] =
    "usage: frenetkit analyze CURVE [-p NAME=VALUE]... [--range T0:T1] [-n SAMPLES]\n"
    "                         [--order K] [-o DIR] [--name BASE]\n"
    "                         [--tube-radius R] [--tube-sides S] [--compression C]\n"
    "\n"
    "Samples CURVE (see 'frenetkit list'), differentiates it numerically and\n"
    "writes its Frenet frames, curvature and torsion with error bars,\n"
    "quaternions and rotation vectors:\n"
    "  DIR/BASE.vtp       the polyline with its point arrays\n"
    "  DIR/BASE_tube.vtp  a tube turned by the frame, coloured by curvature\n"
    "  DIR/BASE.json      the report\n"
    "\n"
    "  -p NAME=VALUE     set a curve parameter (repeatable)\n"
    "  --range T0:T1     parameter range (default: the curve's)\n"
    "  -n SAMPLES        number of samples, 2..10000000 (default 1000)\n"
    "  --order K         difference order 2, 4, 6 or 8 (default 8)\n"
    "  -o DIR            output folder, created if missing (default output)\n"
    "  --name BASE       file name base (default: CURVE)\n"
    "  --tube-radius R   tube radius (default: 1/50 of the bounding box diagonal)\n"
    "  --tube-sides S    sides of the tube, 3..256 (default 12)\n"
    "  --compression C   none, zlib, lz4 or lzma (default lz4)\n"
    "\n"
    "exit status: 0 success, 1 failure (e.g. no Frenet frame), 2 usage error.\n";

typedef struct options {
  const fk_curve *curve;
  double params[FK_CURVE_MAX_PARAMS];
  double t0, t1;
  size_t n, sides;
  int order;
  const char *dir, *name;
  double radius; /* 0: default */
  fk_vtk_compression compression;
} options;

static int parse_param(options *o, const char *s) {
  const char *eq = strchr(s, '=');
  char name[64];
  size_t len = eq ? (size_t)(eq - s) : 0;
  if (!eq || len == 0 || len >= sizeof name) {
    fk_cli_error("-p '%s' is not of the form NAME=VALUE", s);
    return -1;
  }
  memcpy(name, s, len);
  name[len] = '\0';
  int k = fk_curve_param_index(o->curve, name);
  if (k < 0) {
    fk_cli_error("curve '%s' has no parameter '%s' (see 'frenetkit list')",
                 o->curve->name, name);
    return -1;
  }
  return fk_parse_double(s, eq + 1, &o->params[k]);
}

static int parse_options(int argc, char **argv, options *o) {
  if (argc < 2 || argv[1][0] == '-') {
    fk_cli_error("no curve given: the first argument names it (try 'frenetkit analyze --help')");
    return -1;
  }
  o->curve = fk_catalog_find(argv[1]);
  if (!o->curve) {
    fk_cli_error("unknown curve '%s' (see 'frenetkit list')", argv[1]);
    return -1;
  }
  fk_curve_default_params(o->curve, o->params);
  o->t0 = o->curve->t0;
  o->t1 = o->curve->t1;
  o->n = 1000;
  o->order = 8;
  o->dir = "output";
  o->name = o->curve->name;
  o->sides = 12;
  o->compression = FK_VTK_LZ4;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i], *v;
    size_t order;
    if (!strcmp(a, "-p")) {
      if (!(v = fk_option_value(argc, argv, &i)) || parse_param(o, v)) return -1;
    } else if (!strcmp(a, "--range")) {
      if (!(v = fk_option_value(argc, argv, &i)) ||
          fk_parse_range(a, v, &o->t0, &o->t1))
        return -1;
    } else if (!strcmp(a, "-n")) {
      if (!(v = fk_option_value(argc, argv, &i)) ||
          fk_parse_size(a, v, 2, FK_FRAMES_MAX_SAMPLES, &o->n))
        return -1;
    } else if (!strcmp(a, "--order")) {
      if (!(v = fk_option_value(argc, argv, &i)) || fk_parse_size(a, v, 2, 8, &order))
        return -1;
      if (order % 2) {
        fk_cli_error("--order '%s' is not one of 2, 4, 6, 8", v);
        return -1;
      }
      o->order = (int)order;
    } else if (!strcmp(a, "-o")) {
      if (!(v = fk_option_value(argc, argv, &i))) return -1;
      o->dir = v;
    } else if (!strcmp(a, "--name")) {
      if (!(v = fk_option_value(argc, argv, &i))) return -1;
      if (!*v || strchr(v, '/')) {
        fk_cli_error("--name '%s' must be a non-empty file name without '/'", v);
        return -1;
      }
      o->name = v;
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
    } else if (!strcmp(a, "--compression")) {
      if (!(v = fk_option_value(argc, argv, &i))) return -1;
      if (fk_vtk_compression_parse(v, &o->compression) != FK_VTK_OK) {
        fk_cli_error("--compression '%s' is not one of none, zlib, lz4, lzma", v);
        return -1;
      }
    } else {
      fk_cli_error("unknown option '%s' (try 'frenetkit analyze --help')", a);
      return -1;
    }
  }
  return 0;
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
  double d = sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                  (hi.z - lo.z) * (hi.z - lo.z));
  return d > 0 ? d / 50.0 : 1.0;
}

/* The limits table (23.45) and the loop closed by the limit frame. */
static int add_limits(const options *o, fk_report *r) {
  const fk_mat3 *L = &o->curve->limit_frame;
  fk_vec3 N_inf = {L->m[0][1], L->m[1][1], L->m[2][1]};
  fk_vec3 B_inf = {L->m[0][2], L->m[1][2], L->m[2][2]};
  double t[FK_LIMIT_ROWS];
  for (int i = 0; i < FK_LIMIT_ROWS / 2; i++) {
    t[i] = -pow(10.0, i + 1);
    t[FK_LIMIT_ROWS / 2 + i] = pow(10.0, i + 1);
  }
  /* 4000 samples of s = atan t keep consecutive frames of the twisted cubic
   * within a few degrees, far below the pi/2 where the lift is ambiguous. */
  if (fk_limit_table(o->curve->alpha, o->params, o->order, N_inf, B_inf, t,
                     FK_LIMIT_ROWS, r->limits) != FK_OK ||
      fk_limit_loop_lift(o->curve->alpha, o->params, o->order, *L, 4000,
                         &r->loop_lift_closed, &r->loop_max_gap) != FK_OK) {
    fk_cli_error("%s: the frame cannot be computed far along the curve", o->curve->name);
    return -1;
  }
  r->has_limits = 1;
  return 0;
}

int fk_cmd_analyze(int argc, char **argv) {
  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(help, stdout);
      return FK_EXIT_OK;
    }
  options o = {0};
  if (parse_options(argc, argv, &o)) return FK_EXIT_USAGE;

  /* The frames are computed straight into the curve file's buffers. */
  fk_frames f;
  fk_vtk_poly *curve_poly;
  char err[FK_PATH_MAX + 256];
  if (fk_frames_curve_poly(o.n, &curve_poly, &f, err, sizeof err) != FK_VTK_OK) {
    fk_cli_error("%s", err);
    return FK_EXIT_FAILURE;
  }
  double bad_t = 0;
  fk_status st = fk_frames_compute_into(o.curve->alpha, o.params, o.t0, o.t1,
                                        o.order, &f, &bad_t);
  int rc = FK_EXIT_FAILURE;
  fk_outset out = {0};
  if (st == FK_ENONFINITE) {
    fk_cli_error("%s is not finite at t = %.17g", o.curve->name, bad_t);
    goto done;
  }
  if (st == FK_EDEGENERATE) {
    fk_cli_error("%s has no Frenet frame: its curvature is zero (within the error "
                 "bar) at all %zu samples; nothing written", o.curve->name, o.n);
    goto done;
  }
  if (st != FK_OK) {
    fk_cli_error("%s: %s", o.curve->name, fk_status_str(st));
    goto done;
  }

  fk_report r = {.curve = o.curve, .params = o.params, .t0 = o.t0, .t1 = o.t1,
                 .frames = &f, .closure = fk_frames_closure(&f)};
  char name[3][FK_PATH_MAX];
  snprintf(name[0], sizeof name[0], "%s.vtp", o.name);
  snprintf(name[1], sizeof name[1], "%s_tube.vtp", o.name);
  snprintf(name[2], sizeof name[2], "%s.json", o.name);
  const char *curve_tmp, *tube_tmp, *json_tmp;
  if ((o.curve->has_limit_frame && add_limits(&o, &r)) ||
      fk_outset_prepare_dir(o.dir) ||
      !(curve_tmp = fk_outset_add(&out, o.dir, name[0])) ||
      !(tube_tmp = fk_outset_add(&out, o.dir, name[1])) ||
      !(json_tmp = fk_outset_add(&out, o.dir, name[2])))
    goto done;
  for (int i = 0; i < 3; i++) r.files[r.nfiles++] = out.final_path[i];
  double radius = o.radius > 0 ? o.radius : default_radius(&f);
  if (fk_vtk_poly_write(curve_poly, curve_tmp, o.compression, 0) != FK_VTK_OK) {
    fk_cli_error("%s", fk_vtk_poly_error(curve_poly));
    goto done;
  }
  if (fk_frames_write_tube(&f, radius, (int)o.sides, tube_tmp, o.compression,
                           err, sizeof err)) {
    fk_cli_error("%s", err);
    goto done;
  }
  if (fk_report_write_json(&r, json_tmp) || fk_outset_commit(&out)) goto done;
  fk_report_print_summary(&r, stdout);
  rc = FK_EXIT_OK;
done:
  fk_outset_abort(&out);
  fk_vtk_poly_free(curve_poly); /* and with it the frames */
  return rc;
}
