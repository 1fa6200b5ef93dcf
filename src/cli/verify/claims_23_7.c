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
#include "frenetkit/so4.h"
#include "frenetkit/vec3.h"
#include "verify.h"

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

/* Section 23.7: the helix's frame closes, F(2 pi) = F(0), although the
 * curve does not (it rises 2 pi c). */
static void sec_23_7_helix(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS];
  const fk_curve *c = curve("helix", p);
  fk_frenet f0, f1;
  fk_frames fr;
  (void)ctx;
  if (!c || fk_vframe_at(c->alpha, p, 0.0, &f0) || fk_vframe_at(c->alpha, p, 2 * FK_PI, &f1)) {
    r->error = 1;
    fk_vnote(r, "the helix's frame could not be computed");
    return;
  }
  r->value = fk_mat3_norm(fk_mat3_sub(fk_frenet_matrix(&f1), fk_frenet_matrix(&f0)));
  r->tolerance = fk_vframe_error(&f0) + fk_vframe_error(&f1);
  fk_vjust(r, "the sum of the two frames' error bars (frenet.h, from the jets' "
              "measured truncation and rounding)");
  if (fk_frames_compute(c->alpha, p, 0.0, 2 * FK_PI, 1001, 8, &fr, NULL) == FK_OK) {
    fk_closure cl = fk_frames_closure(&fr);
    fk_vnote(r, "helix a=%g b=%g c=%g over [0, 2 pi]: point gap z = %.6g (2 pi c); "
                "sampled frame gap %.3g; quaternion lift %s",
             p[0], p[1], p[2], cl.point_gap.z, cl.frame_gap,
             cl.lift_closed ? "closes (null-homotopic loop)" : "ends at -q (not null-homotopic)");
    fk_frames_free(&fr);
  }
}

/* (23.45), Exercise 10: from alpha' x alpha'' = (6t^2, -6t, 2) and
 * T ~ (0, 2/(3t), 1): |B - B_inf| = 1/|t| + O(t^-3), |N - N_inf| =
 * (sqrt(13)/3)/|t| + O(t^-2), so |t| |B - B_inf| -> 1 and
 * |t| |N - N_inf| -> sqrt(13)/3 (derived here; the limits themselves are
 * the catalog's limit_frame). Measured at t = +-10^6 by fk_limit_table. */
static void eq_23_45(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS];
  const fk_curve *c = curve("twisted_cubic", p);
  const double t[2] = {-LIMIT_T, LIMIT_T}, cN = sqrt(13.0) / 3.0;
  fk_limit_row rows[2];
  double worst = 0.0, tol = 0.0;
  int i;
  (void)ctx;
  if (!c || fk_limit_table(c->alpha, p, 8, fk_mat3_col(c->limit_frame, 1),
                           fk_mat3_col(c->limit_frame, 2), t, 2, rows) != FK_OK ||
      rows[0].degenerate || rows[1].degenerate) {
    r->error = 1;
    fk_vnote(r, "fk_limit_table failed");
    return;
  }
  for (i = 0; i < 2; i++) {
    worst = fk_vmax(worst, fabs(LIMIT_T * rows[i].dN - cN));
    worst = fk_vmax(worst, fabs(LIMIT_T * rows[i].dB - 1.0));
    tol = fk_vmax(tol, LIMIT_T * fk_vmax(rows[i].dN_error, rows[i].dB_error));
  }
  r->value = worst;
  r->tolerance = tol + 1.0 / LIMIT_T;
  fk_vjust(r, "|t| x the frame's error bar at |t| = 1e6 (fk_limit_table) + "
              "1/|t| for the next-order term (measured ~0.3/t^2 at |t| >= 10)");
  fk_vnote(r, "t = -1e6: |N - N_inf| = %.6g, |B - B_inf| = %.6g; t = 1e6: %.6g, %.6g "
              "(limits N -> (0,-1,0), B -> (1,0,0))",
           rows[0].dN, rows[0].dB, rows[1].dN, rows[1].dB);
}

/* Exercise 10 / section 23.7: adjoining F_inf makes t -> F(t), t in R, a
 * closed curve in SO(3). fk_limit_loop_lift follows it at t = tan s; the
 * check is that the sampling resolves it (the sign-continuous lift is
 * only meaningful when consecutive rotations are well within pi/2), and
 * the note reports its homotopy class. */
static void ex_10(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], gap = NAN;
  const fk_curve *c = curve("twisted_cubic", p);
  int closed = 0;
  (void)ctx;
  if (!c || fk_limit_loop_lift(c->alpha, p, 8, c->limit_frame, LOOP_SAMPLES, &closed, &gap) !=
                FK_OK) {
    r->error = 1;
    fk_vnote(r, "fk_limit_loop_lift failed");
    return;
  }
  r->value = gap;
  r->tolerance = 0.1;
  fk_vjust(r, "0.1 rad: the lift picks the nearer of +-q, which is unambiguous "
              "while each step is < pi/2 (1.57 rad); 0.1 keeps a factor 15");
  fk_vnote(r, "%d samples; the loop's quaternion lift %s", LOOP_SAMPLES,
           closed ? "closes: the loop is null-homotopic in SO(3)"
                  : "ends at -q: the loop is not null-homotopic in SO(3)");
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

static void eq_23_46(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], worst = 0.0, err = 0.0, printed = 0.0;
  double bar_lo = INFINITY, bar_hi = 0.0;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    double t = viviani_t(i), d, bar;
    fk_frenet f;
    if (fk_vframe_at(c->alpha, p, t, &f)) {
      r->error = 1;
      fk_vnote(r, "Viviani's frame failed at t = %.17g", t);
      return;
    }
    d = fk_vec3_dist(f.T, viviani_T(t, -1.0));
    bar = f.T_error + 8 * FK_VEPS;
    worst = fk_vmax(worst, d / bar);
    err = fk_vmax(err, d);
    printed = fk_vmax(printed, fk_vec3_dist(f.T, viviani_T(t, 1.0)));
    bar_lo = fmin(bar_lo, bar);
    bar_hi = fmax(bar_hi, bar);
  }
  r->value = worst;
  r->tolerance = 1.0;
  fk_vjust(r, "value = max over %d samples of |T - T_closed| / bar, bar = the "
              "frame's T_error (frenet.h, |dT| <= 2|e1|/v) + 8 eps for the "
              "closed form (sqrt, cos, sin, a division: ~5 roundings)",
           VIVIANI_SAMPLES);
  fk_vnote(r, "max |T - T_closed| = %.3g (bars %.2g..%.2g); closed form with "
              "-sin t, the derivative of 1 + cos t: with the chapter's printed "
              "+sin t the error would be %.3g", err, bar_lo, bar_hi, printed);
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
  for (i = 0; i < n; i++) spread = fk_vmax(spread, fabs(hypot(x[i] - *cx, y[i] - *cy) - *rad));
  return spread;
}

/* Exercise 9: the projection of T on the xy-plane is not a circle. The
 * projection of the closed form, sqrt2/sqrt(3 + cos t) (-sin t, cos t), runs
 * from (0, 1/sqrt2) at t = 0 to (0, -1) at t = pi: close to a circle about
 * (0, -0.15), so the test is the radial spread of the best-fit circle,
 * measured on the numerical frames (and, in the note, on the closed form). */
static void ex_9(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], x[VIVIANI_SAMPLES], y[VIVIANI_SAMPLES];
  double xc[VIVIANI_SAMPLES], yc[VIVIANI_SAMPLES], cx, cy, rad, cx2, cy2, rad2, closed;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    fk_frenet f;
    fk_vec3 T = viviani_T(viviani_t(i), -1.0);
    if (fk_vframe_at(c->alpha, p, viviani_t(i), &f)) {
      r->error = 1;
      return;
    }
    x[i] = f.T.x;
    y[i] = f.T.y;
    xc[i] = T.x;
    yc[i] = T.y;
  }
  r->value = circle_spread(x, y, VIVIANI_SAMPLES, &cx, &cy, &rad);
  closed = circle_spread(xc, yc, VIVIANI_SAMPLES, &cx2, &cy2, &rad2);
  r->tolerance = 1e-3;
  r->rel = FK_VREL_GE;
  fk_vjust(r, "must EXCEED 1e-3: for a circle the spread would be the frames' "
              "error (~1e-12, the T bars of (23.46)) plus the fit's rounding "
              "(~1e-15 for unit-size points): 1e-3 is nine orders above that");
  fk_vnote(r, "best-fit circle centre (%.3g, %.3g), radius %.6g; the closed form's "
              "projection gives spread %.6g", cx, cy, rad, closed);
}

/* Exercise 9, N and B: the closed forms above against the frames. */
static void ex_9_nb(const fk_vctx *ctx, fk_vresult *r) {
  double p[FK_CURVE_MAX_PARAMS], worst = 0.0, err = 0.0;
  const fk_curve *c = curve("viviani", p);
  int i;
  (void)ctx;
  p[0] = 1.0;
  for (i = 0; i < VIVIANI_SAMPLES && c; i++) {
    double t = viviani_t(i), dB, dN;
    fk_frenet f;
    fk_vec3 B = viviani_B(t), N = fk_vec3_cross(B, viviani_T(t, -1.0));
    if (fk_vframe_at(c->alpha, p, t, &f)) {
      r->error = 1;
      return;
    }
    dB = fk_vec3_dist(f.B, B);
    dN = fk_vec3_dist(f.N, N);
    worst = fk_vmax(worst, dB / (f.B_error + 16 * FK_VEPS));
    worst = fk_vmax(worst, dN / (f.N_error + 16 * FK_VEPS));
    err = fk_vmax(err, fk_vmax(dB, dN));
  }
  r->value = worst;
  r->tolerance = 1.0;
  fk_vjust(r, "value = max over %d samples of |B - B_closed| / bar and "
              "|N - N_closed| / bar, bar = the frame's B_error or N_error "
              "(frenet.h) + 16 eps for the closed forms (a normalisation and a "
              "cross product after ~8 roundings)", VIVIANI_SAMPLES);
  fk_vnote(r, "B = ((3/2) sin s - sin^3 s, -cos^3 s, 1)/|.|, s = t/2, N = B x T; "
              "max error %.3g", err);
}

/* ---- Lemma 23.19: rotations of R^4 ------------------------------------ */

static void lemma_23_19(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double worst = 0.0;
  fk_vrng_init(&g, ctx, "Lemma 23.19");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = fk_vrng_unit_quat(&g), q2 = fk_vrng_unit_quat(&g), p = fk_vrng_quat(&g);
    double np = fk_quat_norm(p);
    if (np > 0) worst = fk_vmax(worst, fabs(fk_quat_norm(fk_so4_apply(q1, q2, p)) - np) / np);
  }
  r->value = worst;
  r->tolerance = 16 * FK_VEPS;
  fk_vjust(r, "16 eps relative: two products, 2 eps |.||.| each (4 eps), the "
              "normalisations of q1, q2 2 eps each, the two norms 2 eps each: "
              "12 eps, rounded up");
}

static void lemma_23_19_so4(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double orth = 0.0, det = 0.0;
  fk_vrng_init(&g, ctx, "Lemma 23.19 (SO(4))");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat4 M = fk_so4_from_quats(fk_vrng_unit_quat(&g), fk_vrng_unit_quat(&g));
    orth = fk_vmax(orth, fk_mat4_orth_residual(M));
    det = fk_vmax(det, fabs(fk_mat4_det(M) - 1.0));
  }
  r->value = fk_vmax(orth, det);
  r->tolerance = 32 * FK_VEPS;
  fk_vjust(r, "32 eps: entries 6 eps (so4.h); M^T M - I doubles that and adds a "
              "4-term sum (14 eps); det by pivoted elimination of an orthogonal "
              "matrix is backward stable, 4 x 6 eps carried + ~4 eps: 28 eps");
  fk_vnote(r, "max |M^T M - I| = %.3g, max |det M - 1| = %.3g", orth, det);
}

/* U x U -> SO(4) is a homomorphism -- with the bar: p -> q1 p conj(q2). */
static void eq_23_47_hom(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double worst = 0.0, unbarred = 0.0;
  fk_vrng_init(&g, ctx, "(23.47) hom");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = fk_vrng_unit_quat(&g), q2 = fk_vrng_unit_quat(&g);
    fk_quat r1 = fk_vrng_unit_quat(&g), r2 = fk_vrng_unit_quat(&g);
    fk_mat4 A = fk_so4_from_quats(fk_quat_mul(q1, r1), fk_quat_mul(q2, r2));
    fk_mat4 B = fk_mat4_mul(fk_so4_from_quats(q1, q2), fk_so4_from_quats(r1, r2));
    fk_quat one = fk_quat_make(1, 0, 0, 0);
    int i, j;
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) worst = fk_vmax(worst, fabs(A.m[i][j] - B.m[i][j]));
    /* the text-extraction reading p -> q1 p q2: (q, q) sends 1 to q^2 */
    unbarred = fk_vmax(unbarred, fk_quat_norm(fk_quat_sub(
                                     fk_quat_mul(fk_quat_mul(q1, one), q1), one)));
  }
  r->value = worst;
  r->tolerance = 32 * FK_VEPS;
  fk_vjust(r, "32 eps: each side's entries 6 eps (plus the products q1 r1, "
              "q2 r2, 2 eps each, x 2 through the bilinear map), the 4x4 product "
              "2 eps + 2 x 6 carried: 18 + 8 eps, rounded up");
  fk_vnote(r, "the map is p -> q1 p conj(q2) (the bar over q2 is lost in the "
              "extracted text); without it (q, q) would move 1 by up to %.3g, "
              "and the statement that (q, q) fixes 1 would fail", unbarred);
}

/* Exactly two elements of U x U give each rotation: fk_so4_to_quats
 * recovers +-(q1, q2), and (-q1, -q2) gives the same matrix. */
static void lemma_23_19_two(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double worst = 0.0, neg = 0.0;
  fk_vrng_init(&g, ctx, "Lemma 23.19 (2:1)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q1 = fk_vrng_unit_quat(&g), q2 = fk_vrng_unit_quat(&g), s1, s2;
    fk_mat4 M = fk_so4_from_quats(q1, q2), Mn = fk_so4_from_quats(fk_quat_neg(q1), fk_quat_neg(q2));
    int i, j;
    (void)fk_so4_to_quats(M, &s1, &s2);
    if (fk_quat_dot(s1, q1) < 0) {
      s1 = fk_quat_neg(s1);
      s2 = fk_quat_neg(s2);
    }
    worst = fk_vmax(worst, fk_vmax(fk_vqdiff(s1, q1), fk_vqdiff(s2, q2)));
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) neg = fk_vmax(neg, fabs(M.m[i][j] - Mn.m[i][j]));
  }
  r->value = fk_vmax(worst, neg);
  r->tolerance = 32 * FK_VEPS;
  fk_vjust(r, "32 eps: M 6 eps per entry; the 3x3 block M(e) conj(r) 2 + 2 x 6 "
              "eps, Shepperd's method ~2 eps plus the block's error (quat.h), "
              "q2 = conj(r) q1 another product: ~24 eps. (-q1, -q2) gives M "
              "exactly: the signs cancel in every product");
  fk_vnote(r, "recovered pair vs +-(q1, q2): %.3g; |M(-q1,-q2) - M(q1,q2)| = %.3g", worst,
           neg);
}

/* Elements (q, q) fix 1 and act on Im H as R[q]. */
static void lemma_23_19_qq(const fk_vctx *ctx, fk_vresult *r) {
  fk_vrng g;
  size_t k;
  double worst = 0.0;
  fk_vrng_init(&g, ctx, "Lemma 23.19 (q,q)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = fk_vrng_unit_quat(&g);
    fk_mat4 M = fk_so4_from_quats(q, q);
    fk_mat3 R = fk_quat_to_mat3(q);
    int i, j;
    for (i = 0; i < 4; i++) { /* column 0 and row 0 are those of the identity */
      worst = fk_vmax(worst, fabs(M.m[i][0] - (i == 0)));
      worst = fk_vmax(worst, fabs(M.m[0][i] - (i == 0)));
    }
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) worst = fk_vmax(worst, fabs(M.m[i + 1][j + 1] - R.m[i][j]));
  }
  r->value = worst;
  r->tolerance = 16 * FK_VEPS;
  fk_vjust(r, "16 eps: M's entries 6 eps (so4.h), R[q]'s 4 eps (quat.h): "
              "10 eps, rounded up");
}

const fk_vcheck fk_verify_23_7[] = {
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
const size_t fk_verify_23_7_n = sizeof fk_verify_23_7 / sizeof fk_verify_23_7[0];
