/* frenetkit rotation-curve: gamma(t) = expA[alpha(t)] (Definition 23.16)
 * for a curve alpha in B3(pi) from the rotation catalog. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "json.h"
#include "commands.h"
#include "curve_options.h"
#include "frenetkit/checks.h"
#include "frenetkit/rotation_curve.h"
#include "output_set.h"
#include "rotation_files.h"

static const char help[] =
    "usage: frenetkit rotation-curve NAME [-p NAME=VALUE]... [--range T0:T1] [-n SAMPLES]\n"
    "                                [-o DIR] [--name BASE] [--compression C] [--list]\n"
    "\n"
    "The rotation curve gamma(t) = expA[alpha(t)] of a curve alpha in the ball\n"
    "B3(pi) (Definition 23.16), written as\n"
    "  DIR/BASE_columns.vtp  the columns gamma(t) e1, e2, e3 on the unit sphere\n"
    "  DIR/BASE_ball.vtp     alpha(t) in B3(pi), a cell per piece between passages\n"
    "                        through the boundary (BASE_sphere.vtp: the boundary)\n"
    "  DIR/BASE_lift.vtp     the quaternion lift, projected from S3 to R3\n"
    "  DIR/BASE_frame.vtp    the rotating frame as glyph-ready point data\n"
    "  DIR/BASE_rotation.json  closed or not, and the homotopy class of the loop\n"
    "\n";
static const char help_tail[] =
    "  --list            the rotation curves by name, with parameters and ranges\n"
    "\n"
    "exit status: 0 success, 1 failure, 2 usage error (including an alpha that\n"
    "leaves B3(pi)).\n";

static void list(void) {
  for (int i = 0; i < fk_rotcurve_catalog_count(); i++) {
    const fk_curve *c = fk_rotcurve_catalog_at(i);
    printf("%s\n  %s\n  range %.17g:%.17g\n", c->name, c->summary, c->t0, c->t1);
    for (int k = 0; k < c->nparams; k++)
      printf("  -p %s=%g  %s\n", c->params[k].name, c->params[k].value, c->params[k].doc);
  }
}

/* Closed when gamma(t1) = gamma(t0): 1e-12 is ~5000 eps, far above the
 * rounding of expA (a few eps) and far below any visible gap. */
#define CLOSED_TOL 1e-12

static int write_json(const char *path, const curve_options *o, const fk_rotcurve *r,
                      int closed, int lift_defined, double max_norm, const output_set *out) {
  FILE *f = fopen(path, "w");
  if (!f) {
    message_error("cannot create '%s': %s", path, strerror(errno));
    return -1;
  }
  fputs("{\n  \"curve\": ", f);
  json_str(f, o->curve->name);
  fputs(",\n  \"params\": {", f);
  for (int i = 0; i < o->curve->nparams; i++) {
    fputs(i ? ", " : "", f);
    json_str(f, o->curve->params[i].name);
    fputs(": ", f);
    json_num(f, o->params[i]);
  }
  fputs("},\n  \"range\": [", f);
  json_num(f, o->t0);
  fputs(", ", f);
  json_num(f, o->t1);
  fprintf(f, "],\n  \"samples\": %zu,\n  \"max_norm\": ", r->n);
  json_num(f, max_norm);
  fputs(",\n  \"max_step_angle\": ", f);
  json_num(f, r->max_step_angle);
  fputs(",\n", f);
  fprintf(f, "  \"closed\": %s,\n  \"lift_closed\": %s,\n", closed ? "true" : "false",
          !closed || !lift_defined ? "null"
          : fk_lift_closed(r->q[0], r->q[r->n - 1]) ? "true" : "false");
  fputs("  \"files\": [", f);
  for (int i = 0; i < out->n; i++) {
    fputs(i ? ", " : "", f);
    json_str(f, out->final_path[i]); /* a folder may be named q"x */
  }
  fputs("]\n}\n", f);
  int bad = ferror(f);
  if (fclose(f) != 0 || bad) {
    message_error("cannot write '%s'", path);
    return -1;
  }
  return 0;
}

int cmd_rotation_curve(int argc, char **argv) {
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(help, stdout);
      fputs(curve_options_help, stdout);
      fputs(output_options_help, stdout);
      fputs(help_tail, stdout);
      return CLI_EXIT_OK;
    }
    if (!strcmp(argv[i], "--list")) {
      list();
      return CLI_EXIT_OK;
    }
  }
  curve_options o;
  if (curve_options_init(&o, argc, argv, fk_rotcurve_catalog_find,
                            "frenetkit rotation-curve --list", 0))
    return CLI_EXIT_USAGE;
  for (int i = 2; i < argc; i++) {
    int shared = curve_option(&o, argc, argv, &i);
    if (shared < 0) return CLI_EXIT_USAGE;
    if (shared == 0) {
      message_error("unknown option '%s' (try 'frenetkit rotation-curve --help')", argv[i]);
      return CLI_EXIT_USAGE;
    }
  }
  double max_norm;
  if (fk_rotcurve_check_ball(o.curve, o.params, o.t0, o.t1, o.n, &max_norm) != FK_OK) {
    if (isfinite(max_norm))
      message_error("%s leaves the ball B3(pi): |alpha| reaches %.6g > pi on [%.17g, %.17g]",
                   o.curve->name, max_norm, o.t0, o.t1);
    else
      message_error("%s is not finite with these parameters on [%.17g, %.17g]", o.curve->name,
                   o.t0, o.t1);
    return CLI_EXIT_USAGE;
  }
  fk_rotcurve r;
  fk_status st = fk_rotcurve_sample(o.curve->alpha, o.params, o.t0, o.t1, o.n, &r);
  if (st != FK_OK) {
    message_error("%s: %s", o.curve->name, fk_status_str(st));
    return CLI_EXIT_FAILURE;
  }
  const int closed = fk_rotcurve_closed(&r, CLOSED_TOL);
  /* The lift follows gamma only while consecutive samples turn by less
   * than pi/2; beyond that its class says nothing. */
  const int lift_defined = r.max_step_angle < 0.5 * FK_PI;
  output_set out = {0};
  char name[OUT_PATH_MAX];
  const char *json_tmp;
  int rc = CLI_EXIT_FAILURE;
  if (output_set_prepare_dir(o.out.dir) ||
      write_rotation_files(&out, o.out.dir, o.out.name, r.q, r.t, r.n, o.out.compression))
    goto done;
  snprintf(name, sizeof name, "%s_rotation.json", o.out.name);
  if (!(json_tmp = output_set_add(&out, o.out.dir, name)) ||
      write_json(json_tmp, &o, &r, closed, lift_defined, max_norm, &out))
    goto done;
  const int nfiles = out.n;
  if (output_set_commit(&out)) goto done;
  printf("%s on [%.17g, %.17g]: %zu samples, max |alpha| %.6g\n", o.curve->name, o.t0, o.t1,
         r.n, max_norm);
  if (closed && !lift_defined)
    printf("  closed; homotopy class undetermined: consecutive samples turn by up to "
           "%.3g rad (>= pi/2), use more samples\n", r.max_step_angle);
  else if (closed)
    printf("  closed: the lift %s\n", fk_lift_closed(r.q[0], r.q[r.n - 1])
                                          ? "closes (null-homotopic loop)"
                                          : "ends at -q (not null-homotopic)");
  else
    printf("  not closed: gamma(t1) != gamma(t0)\n");
  for (int i = 0; i < nfiles; i++) printf("  wrote %s\n", out.final_path[i]);
  rc = CLI_EXIT_OK;
done:
  output_set_abort(&out);
  fk_rotcurve_free(&r);
  return rc;
}
