#include "report.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "message.h"
#include "frenetkit/verdicts.h"
#include "json.h"

/* The range of a value with bars over the regular samples: the extremes
 * that the bars cannot overturn (verdicts.h, fk_extreme: min and max are
 * values certainly reached, the true extremes lie within [lo.bound,
 * lo.value + lo.error] and [hi.value - hi.error, hi.bound]), the largest
 * finite bar, and the samples whose bar is not finite (never an extreme). */
typedef struct range {
  fk_extreme lo, hi;
  double max_error;
  size_t unverified;
} range;

static range regular_range(const fk_frames *f, const double *v, const double *e) {
  range r = {fk_extreme_min(v, e, f->n, f->degenerate), fk_extreme_max(v, e, f->n, f->degenerate),
             0.0, 0};
  for (size_t i = 0; i < f->n; i++) {
    if (f->degenerate[i]) continue;
    if (isfinite(e[i]) && isfinite(v[i])) r.max_error = e[i] > r.max_error ? e[i] : r.max_error;
    else r.unverified++;
  }
  return r;
}

/* min, max, max_error (null where no regular sample is verified), the
 * bounds of the true extremes (null: unbounded, an unverified sample) and
 * the number of unverified samples. */
static void range_obj(FILE *o, const char *key, range r) {
  fprintf(o, "  \"%s\": {\"min\": ", key); json_num(o, r.lo.value);
  fputs(", \"max\": ", o); json_num(o, r.hi.value);
  fputs(", \"max_error\": ", o); json_num(o, isfinite(r.hi.value) ? r.max_error : NAN);
  fputs(", \"min_bound\": ", o); json_num(o, r.lo.bound);
  fputs(", \"max_bound\": ", o); json_num(o, r.hi.bound);
  fprintf(o, ", \"unverified\": %zu},\n", r.unverified);
}

static const char *step_mode_name(fk_step_mode m) {
  return m == FK_STEP_GRID     ? "grid"
         : m == FK_STEP_DIRECT ? "direct"
         : m == FK_STEP_WINDOW ? "window"
                               : "per_sample";
}

int report_add_section(analysis_report *r, report_section s) {
  if (r->nsections == REPORT_SECTIONS) {
    message_error("internal: more than %d report sections", REPORT_SECTIONS);
    return -1;
  }
  r->sections[r->nsections++] = s;
  return 0;
}

int report_write_json(const analysis_report *r, const char *path) {
  FILE *o = fopen(path, "w");
  if (!o) {
    message_error("cannot create '%s': %s", path, strerror(errno));
    return -1;
  }
  const fk_frames *f = r->frames;
  fputs("{\n  \"curve\": ", o);
  json_str(o, r->curve->name);
  if (r->source) {
    fputs(",\n  \"source\": ", o);
    json_str(o, r->source);
  }
  fputs(",\n  \"params\": {", o);
  for (int i = 0; i < r->curve->nparams; i++) {
    fprintf(o, "%s\"%s\": ", i ? ", " : "", r->curve->params[i].name);
    json_num(o, r->params[i]);
  }
  fputs("},\n  \"range\": [", o); json_num(o, r->t0); fputs(", ", o); json_num(o, r->t1);
  fprintf(o, "],\n  \"samples\": %zu,\n  \"order\": %d,\n  \"step\": ", f->n, f->order);
  json_num(o, f->step);
  fprintf(o, ",\n  \"step_mode\": \"%s\",\n", step_mode_name(f->step_mode));
  range_obj(o, "curvature", regular_range(f, f->curvature, f->curvature_error));
  range_obj(o, "torsion", regular_range(f, f->torsion, f->torsion_error));
  fputs("  \"so3_residual_max\": ", o); json_num(o, f->so3_residual_max);
  fputs(",\n  \"closure\": {\"frame_gap\": ", o);
  if (r->closure.frame_defined) json_num(o, r->closure.frame_gap); else fputs("null", o);
  fputs(", \"point_gap\": ", o); json_vec(o, r->closure.point_gap);
  fprintf(o, ", \"rotation_closed\": %s},\n", r->closure.rotation_closed ? "true" : "false");
  fputs("  \"max_step_angle\": ", o);
  json_num(o, r->closure.max_step);
  /* null when infinite: a bar is not finite, the turn is unknown */
  fputs(",\n  \"max_turn_between_samples\": ", o);
  json_num(o, r->closure.max_turn);
  fprintf(o, ",\n  \"lift_closed\": %s,\n",
          !r->closure.rotation_closed || !r->closure.lift_defined ? "null"
          : r->closure.lift_closed                                 ? "true"
                                                                   : "false");
  fprintf(o, "  \"degenerate_samples\": %zu,\n  \"unverified_samples\": %zu", f->degenerate_count,
          f->unverified_count);
  if (r->rmf) {
    fputs(",\n  \"rmf\": {\"holonomy\": ", o);
    json_num(o, r->rmf->holonomy); /* null where the tangent does not return */
    fprintf(o, "},\n  \"inflections\": {\"count\": %zu, \"list\": [", r->rmf->ninflections);
    for (size_t k = 0; k < r->rmf->ninflections && k < REPORT_INFLECTIONS; k++) {
      const fk_inflection *w = &r->rmf->inflections[k];
      fprintf(o, "%s{\"t\": ", k ? ", " : "");
      json_num(o, w->t);
      fprintf(o, ", \"first\": %zu, \"last\": %zu, \"kind\": \"%s\"}", w->first, w->last,
              w->flip > 0 ? "flip" : w->flip == 0 ? "touch" : "end");
    }
    fputs("]}", o);
  }
  if (r->has_limits) {
    const fk_mat3 *L = &r->curve->limit_frame;
    fputs(",\n  \"limits\": {\n    \"N\": ", o);
    json_vec(o, (fk_vec3){L->m[0][1], L->m[1][1], L->m[2][1]});
    fputs(",\n    \"B\": ", o);
    json_vec(o, (fk_vec3){L->m[0][2], L->m[1][2], L->m[2][2]});
    fputs(",\n    \"table\": [\n", o);
    for (int i = 0; i < LIMIT_ROWS; i++) {
      const fk_limit_row *w = &r->limits[i];
      fputs("      {\"t\": ", o); json_num(o, w->t);
      fputs(", \"dN\": ", o); json_num(o, w->dN);
      fputs(", \"dB\": ", o); json_num(o, w->dB);
      fputs(", \"dN_error\": ", o); json_num(o, w->dN_error);
      fputs(", \"dB_error\": ", o); json_num(o, w->dB_error);
      fputs(", \"rate_N\": ", o); json_num(o, w->rate_N);
      fputs(", \"rate_B\": ", o); json_num(o, w->rate_B);
      fprintf(o, "}%s\n", i + 1 < LIMIT_ROWS ? "," : "");
    }
    fprintf(o, "    ],\n    \"closed_loop_lift_closed\": %s,\n    \"closed_loop_max_step\": ",
            r->loop_lift_closed < 0 ? "null" : r->loop_lift_closed ? "true" : "false");
    json_num(o, r->loop_max_gap);
    fputs("\n  }", o);
  }
  for (int k = 0; k < r->nsections; k++) {
    fputs(",\n  ", o);
    r->sections[k].json(o, r->sections[k].ctx);
  }
  fputs(",\n  \"files\": [", o);
  for (int i = 0; i < r->nfiles; i++) {
    if (i) fputs(", ", o);
    json_str(o, r->files[i]);
  }
  fputs("]\n}\n", o);
  int bad = ferror(o);
  if (fclose(o) != 0 || bad) {
    message_error("cannot write '%s'", path);
    return -1;
  }
  return 0;
}

/* An observed rate, or a dash for the first row of each sign. */
static void rate(FILE *out, double v) {
  if (isnan(v)) fputs("    -", out);
  else fprintf(out, "%5.2f", v);
}

/* Why the homotopy class is not given (checks.h, lift_defined): the frame
 * turns too far between samples by its own angular velocity (too few
 * samples), or consecutive frames differ by more than it explains (the
 * frame jumps, as across an inflection between samples). */
static void lift_undecided(FILE *out, const fk_closure *c) {
  if (!(c->max_turn < FK_LIFT_TURN_MAX) && isfinite(c->max_turn))
    fprintf(out, "  lift       undecided: too few samples to follow the frame: it turns up to "
                 "%.3g rad between samples (the lift needs < pi/2)\n", c->max_turn);
  else if (!(c->max_turn < FK_LIFT_TURN_MAX))
    fputs("  lift       undecided: the frame's turn between samples is unknown "
          "(a curvature or torsion bar is not finite)\n", out);
  else
    fprintf(out, "  lift       undecided: consecutive frames differ by up to %.3g rad "
                 "(>= pi/2): the frame jumps, as across an inflection between samples\n",
            c->max_step);
}

/* "  curvature  MIN .. MAX  (error <= E)", and under it what the bars
 * leave open: a sample whose bar lets the true extreme lie beyond the
 * printed one by visibly more than E (a larger value with a larger bar),
 * and the unverified samples left out. Visibly: by more than E's own
 * printed precision (2 digits: 5% of E) and the values' (12 digits: 5e-13
 * relative), so that a plateau, equal values within rounding whose bars
 * differ, is not reported as undecided. */
static void print_range(FILE *out, const char *what, range g, const fk_frames *f) {
  if (!isfinite(g.lo.value)) {
    fprintf(out, "  %-10s no verified regular sample\n", what);
    return;
  }
  fprintf(out, "  %-10s %.12g .. %.12g  (error <= %.2g)\n", what, g.lo.value, g.hi.value,
          g.max_error);
  const fk_extreme *e[2] = {&g.lo, &g.hi};
  for (int k = 0; k < 2; k++) {
    const double sgn = k ? 1 : -1, edge = e[k]->value + sgn * g.max_error;
    const double visible = fmax(0.05 * g.max_error, 5e-13 * fabs(e[k]->value));
    if (!(sgn * (e[k]->bound - edge) > visible) || e[k]->farthest >= f->n) continue;
    if (isfinite(e[k]->bound))
      fprintf(out, "             %s undecided: a bar lets it reach %.6g (t = %.6g)\n",
              k ? "max" : "min", e[k]->bound, f->t[e[k]->farthest]);
  }
  if (g.unverified)
    fprintf(out, "             %zu regular samples without a finite bar, left out "
                 "(the first at t = %.6g)\n", g.unverified, f->t[g.hi.farthest < f->n
                                                                  ? g.hi.farthest : 0]);
}

void report_print_summary(const analysis_report *r, FILE *out) {
  const fk_frames *f = r->frames;
  fprintf(out, "%s on [%.17g, %.17g]: %zu samples, order %d, step %.3g (%s)\n",
          r->curve->name, r->t0, r->t1, f->n, f->order, f->step,
          step_mode_name(f->step_mode));
  print_range(out, "curvature", regular_range(f, f->curvature, f->curvature_error), f);
  print_range(out, "torsion", regular_range(f, f->torsion, f->torsion_error), f);
  fprintf(out, "  SO(3) residual max %.2g\n", f->so3_residual_max);
  if (r->closure.frame_defined &&
      (r->curve->periodicity != FK_APERIODIC || r->closure.rotation_closed))
    fprintf(out, "  closure    frame gap %.3g, point gap (%.6g, %.6g, %.6g)\n",
            r->closure.frame_gap, r->closure.point_gap.x, r->closure.point_gap.y,
            r->closure.point_gap.z);
  if (r->closure.rotation_closed && !r->closure.lift_defined)
    lift_undecided(out, &r->closure);
  else if (r->closure.rotation_closed)
    fprintf(out, "  lift       %s\n", r->closure.lift_closed
                ? "closes: the rotation curve is null-homotopic"
                : "ends at -q: the rotation curve is not null-homotopic");
  fprintf(out, "  degenerate samples %zu\n", f->degenerate_count);
  if (f->unverified_count) /* diff.h's check failed at every step tried there */
    fprintf(out, "  unverified %zu samples: no difference step could be verified there; their "
                 "bars are infinite (array unverified)\n", f->unverified_count);
  if (r->rmf) {
    if (r->rmf->closed)
      fprintf(out, "  RMF        holonomy %.12g rad\n", r->rmf->holonomy);
    fprintf(out, "  inflections %zu", r->rmf->ninflections);
    for (size_t i = 0; i < r->rmf->ninflections && i < 8; i++)
      fprintf(out, "%s%s at t = %.6g", i ? ", " : ": ",
              r->rmf->inflections[i].flip > 0 ? "flip" : "touch", r->rmf->inflections[i].t);
    fputc('\n', out);
  }
  if (r->has_limits) {
    fputs("  limits (23.45):      t        |N - N_inf|   rate   |B - B_inf|   rate\n", out);
    for (int i = 0; i < LIMIT_ROWS; i++) {
      const fk_limit_row *w = &r->limits[i];
      fprintf(out, "    %22.0f  %11.4e  ", w->t, w->dN);
      rate(out, w->rate_N);
      fprintf(out, "  %11.4e  ", w->dB);
      rate(out, w->rate_B);
      fputc('\n', out);
    }
    fprintf(out, "  closed with the limit frame: lift %s\n",
            r->loop_lift_closed < 0  ? "undecided (too few samples to follow the frame)"
            : r->loop_lift_closed ? "closes"
                                  : "ends at -q");
  }
  for (int s = 0; s < r->nsections; s++)
    if (r->sections[s].summary) r->sections[s].summary(out, r->sections[s].ctx);
  for (int i = 0; i < r->nfiles; i++) fprintf(out, "  wrote %s\n", r->files[i]);
}
