#include "analysis.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "csv_table.h"
#include "frenetkit/checks.h"
#include "frenetkit/vtk/frames_vtp.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/tube.h"
#include "frenetkit/vec3.h"
#include "output_set.h"
#include "rotation_files.h"
#include "scene.h"

const char analysis_options_help[] =
    "  --order K         difference order 2, 4, 6 or 8 (track: or auto)\n"
    "  --tube-radius R   tube radius (default: 1/50 of the bounding box diagonal)\n"
    "  --tube-sides S    sides of the tube, 3..256 (default 12)\n"
    "  --csv             also write DIR/BASE.csv, one row per sample\n";

void analysis_options_init(analysis_options *o, int default_order) {
  *o = (analysis_options){.order = default_order, .tube_sides = 12,
                              .auto_order = default_order == FK_SAMPLE_ORDER_AUTO};
}

int analysis_option(analysis_options *o, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (!strcmp(a, "--order")) {
    size_t order;
    if (!(v = option_value(argc, argv, i))) return -1;
    if (o->auto_order && !strcmp(v, "auto")) {
      o->order = FK_SAMPLE_ORDER_AUTO;
      return 1;
    }
    if (parse_size(a, v, 2, 8, &order)) return -1;
    if (order % 2) {
      message_error("--order '%s' is not one of %s2, 4, 6, 8", v, o->auto_order ? "auto, " : "");
      return -1;
    }
    o->order = (int)order;
    return 1;
  }
  if (!strcmp(a, "--tube-radius")) {
    if (!(v = option_value(argc, argv, i)) || parse_double(a, v, &o->tube_radius))
      return -1;
    if (!(o->tube_radius > 0)) {
      message_error("--tube-radius '%s' must be positive", v);
      return -1;
    }
    return 1;
  }
  if (!strcmp(a, "--tube-sides")) {
    return (v = option_value(argc, argv, i)) &&
                   !parse_size(a, v, FK_TUBE_MIN_SIDES, FK_TUBE_MAX_SIDES, &o->tube_sides)
               ? 1 : -1;
  }
  if (!strcmp(a, "--csv")) {
    o->csv = 1;
    return 1;
  }
  return 0;
}

int analysis_begin(analysis *a, size_t n) {
  char err[OUT_PATH_MAX + 256];
  memset(a, 0, sizeof *a);
  if (fk_frames_curve_poly(n, &a->poly, &a->frames, err, sizeof err) != FK_VTK_OK) {
    message_error("%s", err);
    return -1;
  }
  progress_init(&a->progress, n);
  progress_stage(&a->progress, "frames", 0);
  a->frames.progress = progress_show;
  a->frames.progress_ctx = &a->progress;
  return 0;
}

int analysis_add_rmf(analysis *a) {
  return add_rmf_arrays(a->poly, &a->frames, &a->rmf, &a->rmf_normal, &a->rmf_binormal);
}

void analysis_free(analysis *a) {
  progress_done(&a->progress);
  fk_vtk_poly_free(a->poly);
  a->poly = NULL;
}

int analysis_status_error(fk_status st, const char *what, double bad_t, size_t n) {
  if (st == FK_ENONFINITE)
    message_error("%s is not finite at t = %.17g", what, bad_t);
  else if (st == FK_EDEGENERATE)
    message_error("%s has no Frenet frame: its curvature (or speed) is zero within the "
                 "error bar at all %zu samples; nothing written", what, n);
  else
    message_error("%s: %s", what, fk_status_str(st));
  return -1;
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

/* Stage DIR/BASE + suffix; NULL after a message. */
static const char *stage(output_set *set, const output_options *out, const char *suffix) {
  char file[OUT_PATH_MAX];
  if ((size_t)snprintf(file, sizeof file, "%s%s", out->name, suffix) >= sizeof file) {
    message_error("--name '%s' is too long", out->name);
    return NULL;
  }
  return output_set_add(set, out->dir, file);
}

int analysis_write(analysis *a, const output_options *out,
                      const analysis_options *o) {
  fk_frames *f = &a->frames;
  analysis_report *r = &a->report;
  output_set set = {0};
  char err[OUT_PATH_MAX + 256];
  int rc = -1;
  r->frames = f;
  r->closure = fk_frames_closure(f);
  r->rmf = &a->rmf;
  r->nfiles = 0;
  const char *curve_tmp, *tube_tmp, *json_tmp, *csv_tmp = NULL, *scene_tmp;
  if (output_set_prepare_dir(out->dir) || !(curve_tmp = stage(&set, out, ".vtp")) ||
      !(tube_tmp = stage(&set, out, "_tube.vtp")) || !(json_tmp = stage(&set, out, ".json")) ||
      (o->csv && !(csv_tmp = stage(&set, out, ".csv"))) ||
      !(scene_tmp = stage(&set, out, "_scene.py")))
    goto done;
  if (scene_write(scene_tmp, out->name, err, sizeof err)) {
    output_set_error(&set, err);
    goto done;
  }
  progress_stage(&a->progress, "writing", 0);
  if (fk_vtk_poly_write(a->poly, curve_tmp, out->compression, 0) != FK_VTK_OK) {
    output_set_error(&set, fk_vtk_poly_error(a->poly));
    goto done;
  }
  progress_stage(&a->progress, "writing", 0.3);
  double radius = o->tube_radius > 0 ? o->tube_radius : default_radius(f);
  /* A track with no Frenet frame anywhere (a straight road; noise that
   * hides every turn) is swept with its rotation-minimising frame, which
   * every sample with a tangent has. */
  fk_frames rmf_view = *f;
  if (f->degenerate_count == f->n && a->rmf_normal && a->rmf_binormal) {
    rmf_view.N = (fk_vec3 *)a->rmf_normal;
    rmf_view.B = (fk_vec3 *)a->rmf_binormal;
    rmf_view.degenerate = NULL;
  }
  if (fk_frames_write_tube(&rmf_view, radius, (int)o->tube_sides, tube_tmp, out->compression,
                           err, sizeof err)) {
    output_set_error(&set, err);
    goto done;
  }
  progress_stage(&a->progress, "writing", 0.6);
  if ((csv_tmp && csv_table_write(a->poly, csv_tmp)) ||
      write_rotation_files(&set, out->dir, out->name, f->quaternion, f->t, f->n,
                              out->compression))
    goto done;
  for (int i = 0; i < set.n; i++) r->files[r->nfiles++] = set.final_path[i];
  if (report_write_json(r, json_tmp) || output_set_commit(&set)) goto done;
  progress_done(&a->progress);
  report_print_summary(r, stdout);
  rc = 0;
done:
  output_set_abort(&set);
  return rc;
}
