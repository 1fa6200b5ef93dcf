/* common.c -- the helpers of claims.h: a reproducible random stream and
 * NaN-safe comparisons. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "frenetkit/diff.h"
#include "frenetkit/frenet.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/step.h"
#include "frenetkit/vec3.h"
#include "claims.h"

#define FNV_OFFSET 1469598103934665603ull
#define FNV_PRIME 1099511628211ull

static uint64_t next(vrng *g) { /* splitmix64 */
  uint64_t z = (g->state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  if (g->record) {
    g->record->digest = (g->record->digest ^ z) * FNV_PRIME;
    g->record->draws++;
  }
  return z;
}

void vrng_init(vrng *g, const vctx *ctx, const char *id) {
  uint64_t h = FNV_OFFSET; /* FNV-1a of the id */
  for (; *id; id++) h = (h ^ (unsigned char)*id) * FNV_PRIME;
  g->state = ctx->seed ^ h;
  g->record = ctx->stream;
}

void vstream_reset(vstream *s) {
  s->digest = FNV_OFFSET;
  s->draws = 0;
}

double vrng_uniform(vrng *g, double lo, double hi) {
  return lo + (hi - lo) * (double)(next(g) >> 11) * 0x1.0p-53;
}

fk_vec3 vrng_unit_vec(vrng *g) {
  fk_vec3 v, u;
  do v = fk_vec3_make(vrng_uniform(g, -1, 1), vrng_uniform(g, -1, 1),
                      vrng_uniform(g, -1, 1));
  while (!(fk_vec3_norm(v) > 0.1 && fk_vec3_norm(v) <= 1.0));
  (void)fk_vec3_unit(v, &u);
  return u;
}

fk_vec3 vrng_vec(vrng *g, double lo, double hi) {
  return fk_vec3_scale(vrng_unit_vec(g), vrng_uniform(g, lo, hi));
}

fk_quat vrng_quat(vrng *g) {
  double a = vrng_uniform(g, -1, 1), b = vrng_uniform(g, -1, 1);
  double c = vrng_uniform(g, -1, 1);
  return fk_quat_make(a, b, c, vrng_uniform(g, -1, 1));
}

fk_quat vrng_unit_quat(vrng *g) {
  fk_quat q;
  do q = vrng_quat(g);
  while (!(fk_quat_norm(q) > 0.1 && fk_quat_norm(q) <= 1.0));
  (void)fk_quat_unit(q, &q);
  return q;
}

double vmax(double worst, double d) {
  if (isnan(worst)) return worst;
  return (d > worst || isnan(d)) ? d : worst;
}

double vqdiff(fk_quat p, fk_quat q) {
  double w = fabs(p.a - q.a);
  w = vmax(w, fabs(p.b - q.b));
  w = vmax(w, fabs(p.c - q.c));
  return vmax(w, fabs(p.d - q.d));
}

double vmdiff(fk_mat3 A, fk_mat3 B) { return fk_mat3_max_abs(fk_mat3_sub(A, B)); }

void vjust(vresult *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->justification, sizeof r->justification, fmt, ap);
  va_end(ap);
}

void vnote(vresult *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->note, sizeof r->note, fmt, ap);
  va_end(ap);
}

int vframe_at(fk_alpha_fn alpha, const void *ctx, double t, fk_frenet *fr) {
  fk_diff d;
  fk_jet jet;
  if (fk_diff_init(&d, 8) != 0) return -1;
  /* the verified step (step.h) of a curve whose scale near t is at most
   * max(1, |t|) */
  if (fk_step_jet(&d, alpha, ctx, t, fabs(t) > 1 ? fabs(t) : 1, &jet) != 0) return -1;
  return fk_frenet_from_jet(&jet, fr) ? -1 : 0;
}

double vframe_error(const fk_frenet *fr) {
  return sqrt(fr->T_error * fr->T_error + fr->N_error * fr->N_error +
              fr->B_error * fr->B_error);
}

void vbar(vresult *r, double bar, double bar_limit, double bar_ratio) {
  r->has_bar = 1;
  r->bar = bar;
  r->bar_limit = bar_limit;
  r->bar_ratio = bar_ratio;
}
