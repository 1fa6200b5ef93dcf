#include "frenetkit/checks.h"

#include <math.h>

#include "frenetkit/diff.h"
#include "frenetkit/frenet.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/step.h"
#include "frenetkit/vec3.h"

fk_closure fk_frames_closure(const fk_frames *f) {
  fk_closure c = {0};
  const size_t a = 0, b = f->n - 1;
  c.point_gap = fk_vec3_sub(f->point[b], f->point[a]);
  if (f->degenerate[a] || f->degenerate[b]) return c;
  c.frame_defined = 1;
  fk_mat3 Fa = fk_mat3_from_cols(f->T[a], f->N[a], f->B[a]);
  fk_mat3 Fb = fk_mat3_from_cols(f->T[b], f->N[b], f->B[b]);
  c.frame_gap = fk_mat3_norm(fk_mat3_sub(Fb, Fa));
  c.rotation_closed = c.frame_gap <= FK_CLOSED_FRAME_GAP;
  c.max_step = fk_lift_max_step(f->quaternion, f->n);
  c.max_turn = fk_lift_max_turn(f);
  c.lift_defined = c.max_step < 0.5 * FK_PI && c.max_turn < FK_LIFT_TURN_MAX;
  c.lift_closed = c.rotation_closed && c.lift_defined &&
                  fk_lift_closed(f->quaternion[a], f->quaternion[b]);
  return c;
}

/* Angle of the rotation taking q1 to q2 (both unit): 2 acos|q1 . q2|, in
 * the stable atan2 form. */
static double rotation_angle(fk_quat q1, fk_quat q2) {
  fk_quat r = fk_quat_mul(fk_quat_conj(q1), q2);
  return 2.0 * atan2(fk_vec3_norm(fk_quat_im(r)), fabs(r.a));
}

double fk_lift_max_step(const fk_quat *q, size_t n) {
  double m = 0.0;
  size_t last = n;
  for (size_t i = 0; i < n; i++) {
    if (fk_quat_norm2(q[i]) == 0) continue;
    if (last < n) {
      double a = rotation_angle(q[last], q[i]);
      m = a > m ? a : m;
    }
    last = i;
  }
  return m;
}

/* The frame's angular speed per unit length with its bar (checks.h); +inf
 * where it is not finite. */
static double turn_rate(const fk_frames *f, size_t i) {
  double w = fk_vec3_norm(f->darboux[i]) +
             hypot(f->torsion_error[i], f->curvature_error[i]);
  return isfinite(w) ? w : INFINITY;
}

double fk_lift_max_turn(const fk_frames *f) {
  double m = 0.0, w_last = 0.0;
  size_t last = f->n;
  for (size_t i = 0; i < f->n; i++) {
    if (f->degenerate[i]) continue;
    double w = turn_rate(f, i);
    if (last < f->n) {
      double a = fmax(w, w_last) * (f->arclength[i] - f->arclength[last]);
      if (!(a <= m)) m = isnan(a) ? INFINITY : a; /* NaN (inf * 0): unknown */
    }
    last = i;
    w_last = w;
  }
  return m;
}

int fk_lift_closed(fk_quat q_first, fk_quat q_last) {
  return fk_quat_dot(q_first, q_last) > 0.0;
}

/* The frame at t, by the toolkit's differentiation with its own verified
 * step (step.h). The limits are at |t| -> infinity, so the part of the
 * curve that matters near t has the size |t| (at least 1). A jet that no
 * step verifies gets infinite bars. */
static fk_status frame_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
                          double t, fk_frenet *fr, fk_jet *jet) {
  const int rc = fk_step_jet(d, alpha, ctx, t, fabs(t) > 1 ? fabs(t) : 1, jet);
  if (rc < 0) return FK_ENONFINITE;
  fk_frenet_from_jet(jet, fr);
  if (rc > 0) fr->N_error = fr->B_error = fr->T_error = INFINITY;
  return FK_OK;
}

fk_status fk_limit_table(fk_alpha_fn alpha, const void *ctx, int order,
                         fk_vec3 N_inf, fk_vec3 B_inf, const double *t,
                         size_t n, fk_limit_row *rows) {
  fk_diff d;
  if (fk_diff_init(&d, order) != 0) return FK_EINVAL;
  for (size_t i = 0; i < n; i++) {
    fk_frenet fr;
    fk_jet jet;
    fk_status st = frame_at(&d, alpha, ctx, t[i], &fr, &jet);
    if (st != FK_OK) return st;
    fk_limit_row r = {.t = t[i], .rate_N = NAN, .rate_B = NAN,
                      .degenerate = fr.degenerate};
    if (!fr.degenerate) {
      r.dN = fk_vec3_dist(fr.N, N_inf);
      r.dB = fk_vec3_dist(fr.B, B_inf);
      r.dN_error = fr.N_error;
      r.dB_error = fr.B_error;
    }
    if (i > 0 && (t[i] > 0) == (t[i - 1] > 0) && !fr.degenerate &&
        !rows[i - 1].degenerate) {
      double lt = log(fabs(t[i]) / fabs(t[i - 1]));
      r.rate_N = -log(r.dN / rows[i - 1].dN) / lt;
      r.rate_B = -log(r.dB / rows[i - 1].dB) / lt;
    }
    rows[i] = r;
  }
  return FK_OK;
}

fk_status fk_limit_loop_lift(fk_alpha_fn alpha, const void *ctx, int order,
                             fk_mat3 F_inf, size_t n, int *closed,
                             double *max_gap) {
  fk_diff d;
  if (fk_diff_init(&d, order) != 0 || n < 2) return FK_EINVAL;
  const fk_quat q_inf = fk_quat_from_mat3(F_inf);
  const double ds = FK_PI / (double)n; /* the loop parameter s's step */
  fk_quat q = q_inf;
  double gap = 0.0, turn = 0.0, w_last = 0.0;
  for (size_t i = 0; i <= n; i++) {
    fk_quat next = q_inf; /* i == n: the join back to F_inf at +infinity */
    double w = w_last;    /* the joins take the interior end's rate */
    if (i < n) {
      double s = -0.5 * FK_PI + ds * ((double)i + 0.5), t = tan(s);
      fk_frenet fr;
      fk_jet jet;
      fk_status st = frame_at(&d, alpha, ctx, t, &fr, &jet);
      if (st != FK_OK) return st;
      if (fr.degenerate) return FK_EDEGENERATE;
      next = fk_quat_from_mat3(fk_frenet_matrix(&fr));
      /* |omega| per unit s: (|omega| + its bar) v dt/ds, dt/ds = 1 + t^2 */
      w = (hypot(fr.torsion, fr.curvature) + hypot(fr.torsion_error, fr.curvature_error)) *
          fr.speed * (1 + t * t);
      if (!isfinite(w)) w = INFINITY; /* unverified: the turn is unknown */
      if (i == 0) w_last = w;
    }
    /* the first join spans half a step, as does the last */
    double a_turn = fmax(w, w_last) * (i == 0 || i == n ? 0.5 * ds : ds);
    if (!(a_turn <= turn)) turn = isnan(a_turn) ? INFINITY : a_turn;
    w_last = w;
    if (fk_quat_dot(next, q) < 0.0) next = fk_quat_neg(next);
    double a = rotation_angle(q, next);
    gap = a > gap ? a : gap;
    q = next;
  }
  *closed = gap < 0.5 * FK_PI && turn < FK_LIFT_TURN_MAX ? fk_lift_closed(q_inf, q) : -1;
  *max_gap = gap;
  return FK_OK;
}
