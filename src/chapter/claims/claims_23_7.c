/* claims_23_7.c -- section 23.7, further topics: the helix's closed
 * rotation curve, the twisted cubic's limits (23.45) and closed loop
 * (Exercise 10), Viviani's tangent (23.46) and Exercise 9, and rotations
 * of R^4 (Lemma 23.19, (23.47)). */
#include <math.h>
#include <stdio.h>

#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/frenet.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/chapter/so4.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* Samples of Viviani's curve over one period [0, 4 pi): enough to see the
 * whole of T, N, B; each is a single-point frame with its own error bars. */
#define VIVIANI_SAMPLES 256
/* (23.45) is measured at |t| = 10^6, as the brief asks, where the frame is
 * 10^-6 from its limit and the next-order term ~0.3/t^2 is 10^-12. */
#define LIMIT_T 1e6
/* Points of the closed loop of Exercise 10 (checks.h samples t = tan s). */
#define LOOP_SAMPLES 4096

static const fk_curve *curve(const char *name, double *params) {
  const fk_curve *c = fk_catalog_find(name);
  if (c) fk_curve_default_params(c, params);
  return c;
}

static fk_mat3 exact_matrix(const vexact *e) { return fk_mat3_from_cols(e->T, e->N, e->B); }

/* Section 23.7: the helix's frame closes, F(2 pi) = F(0), although the
 * curve does not (it rises 2 pi c). Graded against the closed form
 * (vexact_helix: T, N, B from alpha', alpha'' by hand, Theorem 7.13) at
 * both ends, not against the frames' own bars: each end's frame must be
 * within F_tol of it, so also det F = 1 (a frame with det -1, N = T x B,
 * is 2 away from it; its gap F(2 pi) - F(0) would still be ~0), and the
 * gap within the two ends' F_tol plus the closed forms' own gap (sin and
 * cos at fl(2 pi), ~1e-16). det(F_c + E) = 1 + tr(F_c^T E) + O(E^2), so
 * |det F - 1| <= sqrt3 |E| <= 2 (F_tol + closed): one tolerance covers the
 * four measures. The class of the loop, derived for the circular helix
 * (a = b, the default): F(t) = R_z(t) F(0) (T, N turn about e3 at unit
 * rate, B = (c sin t, -c cos t, a)/|.| with them), one full turn, whose
 * lift (cos(t/2) + k sin(t/2)) q(0) ends at -q(0): not null-homotopic. A
 * sampled frame curve (fk_frames_compute) that says otherwise, or whose
 * lift is not defined, makes the value NaN. */
static void sec_23_7_helix(const vctx *ctx, vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], dist = 0.0, det = 0.0, ftol = 0.0, bar = 0.0, ratio = 0.0;
  const double ends[2] = {0.0, 2 * FK_PI};
  const fk_curve *c = curve("helix", p);
  fk_frenet f[2];
  vexact e[2];
  fk_frames fr;
  double gap, closed_gap;
  int i;
  (void)ctx;
  for (i = 0; i < 2; i++) {
    if (!c || vframe_at(c->alpha, p, ends[i], &f[i]) || vexact_helix(p, ends[i], &e[i])) {
      r->error = 1;
      vnote(r, "the helix's frame could not be computed");
      return;
    }
    dist = vmax(dist, vframe_dist(&f[i], &e[i]));
    det = vmax(det, fabs(fk_mat3_det(fk_frenet_matrix(&f[i])) - 1.0));
    ftol = vmax(ftol, e[i].F_tol + e[i].closed);
    bar = vmax(bar, vframe_error(&f[i]));
    ratio = vmax(ratio, vframe_dist(&f[i], &e[i]) / (vframe_error(&f[i]) + e[i].closed));
  }
  gap = fk_mat3_norm(fk_mat3_sub(fk_frenet_matrix(&f[1]), fk_frenet_matrix(&f[0])));
  closed_gap = fk_mat3_norm(fk_mat3_sub(exact_matrix(&e[1]), exact_matrix(&e[0])));
  r->value = vmax(vmax(gap, dist), det);
  r->tolerance = 2.0 * ftol + closed_gap;
  vjust(r, "2 (F_tol + closed) + the closed forms' gap %.2g: F_tol = %.2g, the a priori "
              "error of the order-8 frame (claims.h: |dT| <= 2 r, |dB| <= 4 r sigma, "
              "r = %g, sigma = 1 on the circular helix), closed = %.2g the closed "
              "form's rounding; bounds |F(2pi) - F(0)|, |F - F_closed| and |det F - 1|",
           closed_gap, e[0].F_tol, VACC_D12, e[0].closed);
  vbar(r, 2.0 * bar, r->tolerance, vmax(ratio, gap / (2.0 * bar + closed_gap)));
  if (fk_frames_compute(c->alpha, p, 0.0, 2 * FK_PI, 1001, 8, &fr, NULL) != FK_OK) {
    r->value = NAN;
    vnote(r, "the helix's sampled frames could not be computed");
  } else {
    fk_closure cl = fk_frames_closure(&fr);
    if (p[0] == p[1] && (!cl.lift_defined || cl.lift_closed)) r->value = NAN;
    vnote(r, "helix a=%g b=%g c=%g: |F(2pi) - F(0)| = %.3g, max |F - F_closed| = %.3g, "
                "max |det F - 1| = %.3g; point gap z = %.6g (2 pi c); sampled frame gap "
                "%.3g; quaternion lift %s",
             p[0], p[1], p[2], gap, dist, det, cl.point_gap.z, cl.frame_gap,
             cl.lift_closed ? "closes (null-homotopic: wrong, one turn)"
                            : "ends at -q (one turn, not null-homotopic, as derived)");
    fk_frames_free(&fr);
  }
}

/* (23.45), Exercise 10, with the chapter's limits N_inf = (0, -1, 0),
 * B_inf = (1, 0, 0) (as printed, not the catalog's limit_frame). Derived
 * (series in 1/t of the closed forms T ~ (1, 2t, 3t^2), B ~ (6t^2, -6t, 2),
 * by sympy): |t| |B - B_inf| = 1 - (23/72) t^-2 + O(t^-4) and |t| |N -
 * N_inf| = sqrt(13)/3 - (73 sqrt(13)/936) t^-2 + O(t^-4): the distances
 * fall as 1/|t| with those constants, and at |t| = 1e6 the next term is
 * <= 0.33/t^2 = 3.3e-13. closed_dist gives those distances in double, for
 * the bars' honesty.
 * The numerical error, by its own analysis (the norm model of claims.h
 * does not apply: the components differ by 12 orders). Each component of
 * alpha^(m) is a monomial of degree <= 3, which order-8 differences
 * reproduce without truncation; what is left is rounding, at most
 * ||w_m||_1 3u |t|^n / h^m, relative to n!/(n-m)! |t|^(n-m): with the step a
 * balanced one, h = 0.056 L, L = |t|/2 (fk_diff_scale of the cubic at large
 * t), within a factor 2 (h >= 0.014 |t|), the worst (m = n = 3) is
 * 9.25 x 3u / (0.014^3 x 6) = 1.9e-10 and the rest <= 6e-12 (alpha''_x = 0
 * has absolute error 1e-11/|t|, 5e-12 relative once multiplied into c_y).
 * B - B_inf is dominated by B_y = c_y/|c| ~ -1/t: relative error <= that
 * of c_y (7e-12) and of |c| (3 x 7e-12, c_x cancels 12t^2 - 6t^2), and N
 * adds T_y's and a cancellation factor <= 3: |d - d_exact| / d <= 2e-10;
 * DIST_REL = 1e-9 leaves a factor 5. The library's bars on these are norm
 * bars (|dN| <= |dT| + |dB|, frenet.h), which from derivatives accurate to
 * VACC_D12 componentwise are at most 2 r + 12 r (|ec| <= 36 r t^2,
 * |c| = 6t^2): 14 r, not relative to the 1e-6 distances. */
#define NEXT_ORDER 0.33
#define DIST_REL 1e-9
static double closed_dist(double t, int which_b) {
  vexact e;
  const fk_vec3 N_inf = fk_vec3_make(0, -1, 0), B_inf = fk_vec3_make(1, 0, 0);
  if (vexact_twisted_cubic(t, &e)) return NAN;
  return which_b ? fk_vec3_dist(e.B, B_inf) : fk_vec3_dist(e.N, N_inf);
}

static void eq_23_45(const vctx *ctx, vresult *r) {
  double p[FK_CURVE_MAX_PARAMS];
  const fk_curve *c = curve("twisted_cubic", p);
  const double t[2] = {-LIMIT_T, LIMIT_T}, cN = sqrt(13.0) / 3.0;
  const fk_vec3 N_inf = fk_vec3_make(0, -1, 0), B_inf = fk_vec3_make(1, 0, 0);
  fk_limit_row rows[2];
  double worst = 0.0, bar = 0.0, ratio = 0.0;
  int i;
  (void)ctx;
  if (!c || fk_limit_table(c->alpha, p, 8, N_inf, B_inf, t, 2, rows) != FK_OK ||
      rows[0].degenerate || rows[1].degenerate) {
    r->error = 1;
    vnote(r, "fk_limit_table failed");
    return;
  }
  for (i = 0; i < 2; i++) {
    double eN = closed_dist(t[i], 0), eB = closed_dist(t[i], 1);
    worst = vmax(worst, fabs(LIMIT_T * rows[i].dN - cN));
    worst = vmax(worst, fabs(LIMIT_T * rows[i].dB - 1.0));
    bar = vmax(bar, LIMIT_T * vmax(rows[i].dN_error, rows[i].dB_error));
    /* the closed distances are good to ~4 eps relative */
    ratio = vmax(ratio, fabs(rows[i].dN - eN) / (rows[i].dN_error + 4 * VEPS * eN));
    ratio = vmax(ratio, fabs(rows[i].dB - eB) / (rows[i].dB_error + 4 * VEPS * eB));
  }
  r->value = worst;
  r->tolerance = NEXT_ORDER / (LIMIT_T * LIMIT_T) + DIST_REL * cN;
  vjust(r, "0.33/t^2 + 1e-9 sqrt(13)/3 at |t| = 1e6: the next-order term of "
              "the series (derived, 23/72 and 73 sqrt13/936) and the distances' "
              "rounding-only error, <= 2e-10 relative (the cubic has no truncation "
              "at order 8; derived in the check), x 5");
  vbar(r, bar, LIMIT_T * 2.0 * 14.0 * VACC_D12, ratio);
  vnote(r, "t = -1e6: |N - N_inf| = %.6g, |B - B_inf| = %.6g; t = 1e6: %.6g, %.6g; "
              "bar limit |t| x 2 x 14 r: the norm bars from derivatives accurate "
              "to r = %g, doubled",
           rows[0].dN, rows[0].dB, rows[1].dN, rows[1].dB, VACC_D12);
}

/* Exercise 10 / section 23.7: adjoining F_inf makes t -> F(t), t in R, a
 * closed curve in SO(3). Its class, derived: with S = diag(1, -1, 1),
 * T(-t) = S T(t) and B(-t) = S B(t) (the closed forms), so N(-t) =
 * S B x S T = det(S) S (B x T) = -S N(t) and F(-t) = S F(t) S = R[j] F(t)
 * R[j] (S = -R[j], R[j] the half turn about e2). F(0) = I has the lift 1,
 * so by continuity the lift on t <= 0 is q(-t) = j q(t) j^-1. F_inf, the
 * half turn about (1, 0, 1)/sqrt2, has the lift q(+inf) = +-(i + k)/sqrt2,
 * and j (i + k) j^-1 = -(i + k): q(-inf) = -q(+inf). The lift from -inf to
 * +inf ends at minus its start: the loop is NOT null-homotopic (a single
 * turn's class). The check is the library's verdict against that, with the
 * loop resolved (steps well inside the pi/2 where the nearer-sign lift is
 * unambiguous). */
#define LOOP_MAX_STEP (FK_PI / 4)
static void ex_10(const vctx *ctx, vresult *r) {
  static const fk_mat3 F_inf = {{{0, 0, 1}, {0, -1, 0}, {1, 0, 0}}}; /* section 23.7 */
  double p[FK_CURVE_MAX_PARAMS], gap = NAN;
  const fk_curve *c = curve("twisted_cubic", p);
  int closed = -1;
  (void)ctx;
  if (!c || fk_limit_loop_lift(c->alpha, p, 8, F_inf, LOOP_SAMPLES, &closed, &gap) != FK_OK) {
    r->error = 1;
    vnote(r, "fk_limit_loop_lift failed");
    return;
  }
  r->value = (closed != 0) + !(gap < LOOP_MAX_STEP);
  r->tolerance = 0;
  vjust(r, "0 (exact): value = [the lift closes, against the derived class: it "
              "ends at -q] + [a step >= pi/4 rad, too coarse for the lift]");
  vnote(r, "%d samples, largest step %.3g rad; the loop's quaternion lift %s",
           LOOP_SAMPLES, gap,
           closed ? "closes: null-homotopic (the derivation says it is not)"
                  : "ends at -q: not null-homotopic in SO(3), as derived");
}

/* Viviani's curve a = 1: alpha' = (-sin t, cos t, cos(t/2)), |alpha'|^2 =
 * (3 + cos t)/2, so T = sqrt(2)/sqrt(3 + cos t) (-sin t, cos t, cos(t/2)).
 * The chapter's (23.46) prints +sin t; the derivative of 1 + cos t is
 * -sin t, and that sign is the one checked. */
static fk_vec3 viviani_T(double t, double sign) {
  return fk_vec3_scale(fk_vec3_make(sign * sin(t), cos(t), cos(0.5 * t)),
                       sqrt(2.0) / sqrt(3.0 + cos(t)));
}

/* Exercise 9's "analogous expressions": alpha' x alpha'' =
 * ((3/2) sin s - sin^3 s, -cos^3 s, 1), s = t/2 (derived here), so
 * B = that / |that| and N = B x T. */
static fk_vec3 viviani_B(double t) {
  double s = 0.5 * t, ss = sin(s), cs = cos(s);
  fk_vec3 b;
  (void)fk_vec3_unit(fk_vec3_make(1.5 * ss - ss * ss * ss, -cs * cs * cs, 1.0), &b);
  return b;
}

static double viviani_t(int i) { return 4.0 * FK_PI * (double)i / VIVIANI_SAMPLES; }

/* The rounding of viviani_T: sqrt, cos, sin, a division, ~5 roundings. */
#define VIVIANI_T_ROUNDING (8 * VEPS)

/* (23.46) against the library's frames at VIVIANI_SAMPLES points: value
 * = max |T - T_(23.46)|, graded by the a priori accuracy of the order-8
 * frame (claims.h), not by the frame's bar; the bar is reported and tested
 * on its own (honest: the error never exceeds it; informative: below the
 * tolerance). */
static void eq_23_46(const vctx *ctx, vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], err = 0.0, printed = 0.0, tol = INFINITY;
  double bar = 0.0, ratio = 0.0;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    double t = viviani_t(i), d;
    fk_frenet f;
    vexact e;
    if (vframe_at(c->alpha, p, t, &f) || vexact_viviani(1.0, t, &e)) {
      r->error = 1;
      vnote(r, "Viviani's frame failed at t = %.17g", t);
      return;
    }
    d = fk_vec3_dist(f.T, viviani_T(t, -1.0));
    err = vmax(err, d);
    tol = fmin(tol, e.T_tol + VIVIANI_T_ROUNDING);
    bar = vmax(bar, f.T_error);
    ratio = vmax(ratio, d / (f.T_error + VIVIANI_T_ROUNDING));
    printed = vmax(printed, fk_vec3_dist(f.T, viviani_T(t, 1.0)));
  }
  if (!c) r->error = 1;
  r->value = err;
  r->tolerance = tol;
  vjust(r, "2 r + 8 eps: the order-8 frame's |dT| <= 2 |e1|/v <= 2 r, r = %g the "
              "relative accuracy of alpha' at a balanced step (claims.h), and 8 eps "
              "for (23.46) itself (sqrt, cos, sin, a division: ~5 roundings)",
           VACC_D12);
  vbar(r, bar, tol, ratio);
  vnote(r, "%d samples; closed form with -sin t, the derivative of 1 + cos t: with "
              "the chapter's printed +sin t the error would be %.3g", VIVIANI_SAMPLES, printed);
}

/* The best-fit circle of n points (algebraic least squares
 * x^2 + y^2 + D x + E y + F = 0, normal equations by Cramer's rule with
 * fk_mat3_det): its centre, radius, and the radial spread
 * max | |P - c| - r |. */
static double circle_spread(const double *x, const double *y, int n, double *cx,
                            double *cy, double *rad) {
  double S[3][3] = {{0}}, v[3] = {0}, det, sol[3], spread = 0.0;
  fk_mat3 M;
  int i, j, k;
  for (i = 0; i < n; i++) {
    double row[3] = {x[i], y[i], 1.0}, rhs = -(x[i] * x[i] + y[i] * y[i]);
    for (j = 0; j < 3; j++) {
      v[j] += row[j] * rhs;
      for (k = 0; k < 3; k++) S[j][k] += row[j] * row[k];
    }
  }
  for (j = 0; j < 3; j++)
    for (k = 0; k < 3; k++) M.m[j][k] = S[j][k];
  det = fk_mat3_det(M);
  for (j = 0; j < 3; j++) { /* Cramer: column j replaced by v */
    fk_mat3 Mj = M;
    for (k = 0; k < 3; k++) Mj.m[k][j] = v[k];
    sol[j] = fk_mat3_det(Mj) / det;
  }
  *cx = -0.5 * sol[0];
  *cy = -0.5 * sol[1];
  *rad = sqrt(*cx * *cx + *cy * *cy - sol[2]);
  for (i = 0; i < n; i++) spread = vmax(spread, fabs(hypot(x[i] - *cx, y[i] - *cy) - *rad));
  return spread;
}

/* Exercise 9: the projection of T on the xy-plane is not a circle. The
 * projection of the closed form, sqrt2/sqrt(3 + cos t) (-sin t, cos t), runs
 * from (0, 1/sqrt2) at t = 0 to (0, -1) at t = pi: close to a circle about
 * (0, -0.15), so the test is the radial spread of the best-fit circle,
 * measured on the numerical frames. Those must be the curve (23.46): a
 * sample further from it than the a priori 2 r + 8 eps (see (23.46))
 * makes the value NaN, so a wrong T that happens not to be a circle
 * cannot pass. */
static void ex_9(const vctx *ctx, vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], x[VIVIANI_SAMPLES], y[VIVIANI_SAMPLES];
  double xc[VIVIANI_SAMPLES], yc[VIVIANI_SAMPLES], cx, cy, rad, cx2, cy2, rad2, closed;
  double off = 0.0, tol = INFINITY, bar = 0.0;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    fk_frenet f;
    vexact e;
    fk_vec3 T = viviani_T(viviani_t(i), -1.0);
    if (vframe_at(c->alpha, p, viviani_t(i), &f) || vexact_viviani(1.0, viviani_t(i), &e)) {
      r->error = 1;
      return;
    }
    x[i] = f.T.x;
    y[i] = f.T.y;
    xc[i] = T.x;
    yc[i] = T.y;
    off = vmax(off, hypot(f.T.x - T.x, f.T.y - T.y));
    tol = fmin(tol, e.T_tol + VIVIANI_T_ROUNDING);
    bar = vmax(bar, f.T_error);
  }
  if (!c) r->error = 1;
  r->value = circle_spread(x, y, VIVIANI_SAMPLES, &cx, &cy, &rad);
  if (!(off <= tol)) r->value = NAN;
  closed = circle_spread(xc, yc, VIVIANI_SAMPLES, &cx2, &cy2, &rad2);
  r->tolerance = 1e-3;
  r->rel = VREL_GE;
  vjust(r, "must EXCEED 1e-3: for a circle the spread would be the frames' "
              "error (<= 2 r = %.1g a priori, claims.h) plus the fit's rounding "
              "(~1e-15 for unit-size points): 1e-3 is six orders above that; the "
              "points must be (23.46)'s to 2 r + 8 eps", 2 * VACC_D12);
  vnote(r, "best-fit circle centre (%.3g, %.3g), radius %.6g; the closed form's "
              "projection gives spread %.6g; max |T_xy - (23.46)_xy| = %.3g (<= %.2g "
              "required); the library's T bars up to %.2g",
           cx, cy, rad, closed, off, tol, bar);
}

/* Exercise 9, N and B: the closed forms above against the frames, each
 * graded by its a priori accuracy (claims.h: |dB| <= 4 r sigma, |dN| <=
 * 2 r + 4 r sigma, sigma = |alpha'| |alpha''| / |c| <= 1.02 on Viviani's
 * curve) plus the closed forms' rounding (16 eps: a normalisation and a
 * cross product after ~8 roundings). The bound differs from sample to
 * sample (sigma), so the value is the worst ratio error / bound. */
#define VIVIANI_NB_ROUNDING (16 * VEPS)
static void ex_9_nb(const vctx *ctx, vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], worst = 0.0, err = 0.0, bar = 0.0, ratio = 0.0;
  double tlo = INFINITY, thi = 0.0;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    double t = viviani_t(i), dB, dN, tB, tN;
    fk_frenet f;
    vexact e;
    fk_vec3 B = viviani_B(t), N = fk_vec3_cross(B, viviani_T(t, -1.0));
    if (vframe_at(c->alpha, p, t, &f) || vexact_viviani(1.0, t, &e)) {
      r->error = 1;
      return;
    }
    dB = fk_vec3_dist(f.B, B);
    dN = fk_vec3_dist(f.N, N);
    tB = e.B_tol + VIVIANI_NB_ROUNDING;
    tN = e.N_tol + VIVIANI_NB_ROUNDING;
    worst = vmax(worst, vmax(dB / tB, dN / tN));
    err = vmax(err, vmax(dB, dN));
    tlo = fmin(tlo, tB);
    thi = fmax(thi, tN);
    bar = vmax(bar, vmax(f.B_error / tB, f.N_error / tN));
    ratio = vmax(ratio, vmax(dB / (f.B_error + VIVIANI_NB_ROUNDING),
                                   dN / (f.N_error + VIVIANI_NB_ROUNDING)));
  }
  if (!c) r->error = 1;
  r->value = worst;
  r->tolerance = 1.0;
  vjust(r, "value = max over %d samples of |B - B_closed| / (4 r sigma + 16 eps) and "
              "|N - N_closed| / (2 r + 4 r sigma + 16 eps), r = %g (claims.h): the a "
              "priori accuracy of the order-8 frame, not its bar", VIVIANI_SAMPLES,
           VACC_D12);
  vbar(r, bar, 1.0, ratio);
  vnote(r, "B = ((3/2) sin s - sin^3 s, -cos^3 s, 1)/|.|, s = t/2, N = B x T; "
              "max error %.3g, bounds %.2g..%.2g; bar in units of the bound", err, tlo, thi);
}

/* ---- Lemma 23.19: rotations of R^4 ------------------------------------ */

static void lemma_23_19(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.19");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g), p = vrng_quat(&g);
    double np = fk_quat_norm(p);
    if (np > 0) worst = vmax(worst, fabs(fk_quat_norm(fk_so4_apply(q1, q2, p)) - np) / np);
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps relative: two products, 2 eps |.||.| each (4 eps), the "
              "normalisations of q1, q2 2 eps each, the two norms 2 eps each: "
              "12 eps, rounded up");
}

static void lemma_23_19_so4(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double orth = 0.0, det = 0.0;
  vrng_init(&g, ctx, "Lemma 23.19 (SO(4))");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat4 M = fk_so4_from_quats(vrng_unit_quat(&g), vrng_unit_quat(&g));
    orth = vmax(orth, fk_mat4_orth_residual(M));
    det = vmax(det, fabs(fk_mat4_det(M) - 1.0));
  }
  r->value = vmax(orth, det);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: entries 6 eps (so4.h); M^T M - I doubles that and adds a "
              "4-term sum (14 eps); det by pivoted elimination of an orthogonal "
              "matrix is backward stable, 4 x 6 eps carried + ~4 eps: 28 eps");
  vnote(r, "max |M^T M - I| = %.3g, max |det M - 1| = %.3g", orth, det);
}

/* U x U -> SO(4) is a homomorphism -- with the bar: p -> q1 p conj(q2). */
static void eq_23_47_hom(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, unbarred = 0.0;
  vrng_init(&g, ctx, "(23.47) hom");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g);
    fk_quat r1 = vrng_unit_quat(&g), r2 = vrng_unit_quat(&g);
    fk_mat4 A = fk_so4_from_quats(fk_quat_mul(q1, r1), fk_quat_mul(q2, r2));
    fk_mat4 B = fk_mat4_mul(fk_so4_from_quats(q1, q2), fk_so4_from_quats(r1, r2));
    fk_quat one = fk_quat_make(1, 0, 0, 0);
    int i, j;
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) worst = vmax(worst, fabs(A.m[i][j] - B.m[i][j]));
    /* the text-extraction reading p -> q1 p q2: (q, q) sends 1 to q^2 */
    unbarred = vmax(unbarred, fk_quat_norm(fk_quat_sub(
                                     fk_quat_mul(fk_quat_mul(q1, one), q1), one)));
  }
  r->value = worst;
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: each side's entries 6 eps (plus the products q1 r1, "
              "q2 r2, 2 eps each, x 2 through the bilinear map), the 4x4 product "
              "2 eps + 2 x 6 carried: 18 + 8 eps, rounded up");
  vnote(r, "the map is p -> q1 p conj(q2) (the bar over q2 is lost in the "
              "extracted text); without it (q, q) would move 1 by up to %.3g, "
              "and the statement that (q, q) fixes 1 would fail", unbarred);
}

/* Exactly two elements of U x U give each rotation: fk_so4_to_quats
 * recovers +-(q1, q2), and (-q1, -q2) gives the same matrix. */
static void lemma_23_19_two(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, neg = 0.0;
  vrng_init(&g, ctx, "Lemma 23.19 (2:1)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = vrng_unit_quat(&g), q2 = vrng_unit_quat(&g), s1, s2;
    fk_mat4 M = fk_so4_from_quats(q1, q2), Mn = fk_so4_from_quats(fk_quat_neg(q1), fk_quat_neg(q2));
    int i, j;
    (void)fk_so4_to_quats(M, &s1, &s2);
    if (fk_quat_dot(s1, q1) < 0) {
      s1 = fk_quat_neg(s1);
      s2 = fk_quat_neg(s2);
    }
    worst = vmax(worst, vmax(vqdiff(s1, q1), vqdiff(s2, q2)));
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) neg = vmax(neg, fabs(M.m[i][j] - Mn.m[i][j]));
  }
  r->value = vmax(worst, neg);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: M 6 eps per entry; the 3x3 block M(e) conj(r) 2 + 2 x 6 "
              "eps, Shepperd's method ~2 eps plus the block's error (quat.h), "
              "q2 = conj(r) q1 another product: ~24 eps. (-q1, -q2) gives M "
              "exactly: the signs cancel in every product");
  vnote(r, "recovered pair vs +-(q1, q2): %.3g; |M(-q1,-q2) - M(q1,q2)| = %.3g", worst,
           neg);
}

/* Elements (q, q) fix 1 and act on Im H as R[q]. */
static void lemma_23_19_qq(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Lemma 23.19 (q,q)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g);
    fk_mat4 M = fk_so4_from_quats(q, q);
    fk_mat3 R = fk_quat_to_mat3(q);
    int i, j;
    for (i = 0; i < 4; i++) { /* column 0 and row 0 are those of the identity */
      worst = vmax(worst, fabs(M.m[i][0] - (i == 0)));
      worst = vmax(worst, fabs(M.m[0][i] - (i == 0)));
    }
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) worst = vmax(worst, fabs(M.m[i + 1][j + 1] - R.m[i][j]));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: M's entries 6 eps (so4.h), R[q]'s 4 eps (quat.h): "
              "10 eps, rounded up");
}

const vcheck verify_23_7[] = {
    {"Sec 23.7 helix", "the helix's frame closes: F(2 pi) = F(0)", 0, sec_23_7_helix},
    {"(23.45)", "twisted cubic: N -> (0,-1,0), B -> (1,0,0), at rate 1/|t|", 0,
     eq_23_45},
    {"Ex 10", "F_inf closes the twisted cubic's rotation curve (resolved)", 0,
     ex_10},
    {"(23.46)", "Viviani: T = sqrt2/sqrt(3+cos t) (-sin t, cos t, cos t/2)", 0, eq_23_46},
    {"Ex 9", "the xy-projection of Viviani's T is not a circle", 0, ex_9},
    {"Ex 9 (N, B)", "Viviani: closed forms of N and B", 0, ex_9_nb},
    {"Lemma 23.19", "|q1 p conj(q2)| = |p|", 1, lemma_23_19},
    {"Lemma 23.19 (SO(4))", "p -> q1 p conj(q2) has a matrix in SO(4)", 1, lemma_23_19_so4},
    {"(23.47) hom", "U x U -> SO(4) is a homomorphism", 1, eq_23_47_hom},
    {"Lemma 23.19 (2:1)", "exactly (q1,q2) and (-q1,-q2) give the same rotation", 1,
     lemma_23_19_two},
    {"Lemma 23.19 (q,q)", "(q, q) fixes 1 and acts on Im H as R[q]", 1, lemma_23_19_qq},
};
const size_t verify_23_7_n = sizeof verify_23_7 / sizeof verify_23_7[0];
