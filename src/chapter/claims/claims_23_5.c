/* claims_23_5.c -- section 23.5, rotation curves: (23.37), Proposition
 * 23.15, Definition 23.16's examples (i) and (ii), the quaternion (23.38),
 * the ellipses (23.39) and the homotopy of Figure 23.6, the last ones
 * through the rotation catalog (rotation_curve.h). */
#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* (23.37): the columns of (23.32) satisfy c1 x c2 = c3. */
static void eq_23_37(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "(23.37)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 R = fk_quat_to_mat3(vrng_unit_quat(&g));
    worst = vmax(worst, fk_vec3_dist(fk_vec3_cross(fk_mat3_col(R, 0), fk_mat3_col(R, 1)),
                                        fk_mat3_col(R, 2)));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: entries 4 eps, the cross product of unit columns 2 x 4 "
              "eps carried + 1 eps of its own, c3 4 eps: 13 eps, rounded up");
}

/* Proposition 23.15: R -> (c1, c2) maps SO(3) to the unit tangent bundle
 * {(u, w) : |u| = |w| = 1, u . w = 0} of S^2, and (u, w) -> [u w u x w]
 * maps back: both round trips are the identity. */
static void prop_23_15(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double bundle = 0.0, there = 0.0, back = 0.0;
  vrng_init(&g, ctx, "Prop 23.15");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 R = fk_quat_to_mat3(vrng_unit_quat(&g)), S;
    fk_vec3 u = fk_mat3_col(R, 0), w = fk_mat3_col(R, 1), u2, w2;
    /* the image is in the bundle */
    bundle = vmax(bundle, fabs(fk_vec3_norm(u) - 1.0));
    bundle = vmax(bundle, fabs(fk_vec3_norm(w) - 1.0));
    bundle = vmax(bundle, fabs(fk_vec3_dot(u, w)));
    /* SO(3) -> bundle -> SO(3) */
    there = vmax(there, vmdiff(fk_mat3_from_cols(u, w, fk_vec3_cross(u, w)), R));
    /* bundle -> SO(3) -> bundle, from a random point of the bundle */
    u2 = vrng_unit_vec(&g);
    (void)fk_vec3_unit(fk_vec3_cross(u2, vrng_unit_vec(&g)), &w2);
    S = fk_mat3_from_cols(u2, w2, fk_vec3_cross(u2, w2));
    back = vmax(back, fk_so3_residual(S));
    back = vmax(back, fk_vec3_dist(fk_mat3_col(S, 0), u2) + fk_vec3_dist(fk_mat3_col(S, 1), w2));
  }
  r->value = vmax(vmax(bundle, there), back);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: the columns of R[q] 4 eps each, so norms and u . w "
              "8 eps, the third column 13 eps (as (23.37)); the residual of "
              "[u w u x w] for u, w orthonormal to 2 eps: ~10 eps, plus "
              "det's 26 eps bound (mat3.h): 32 eps");
  vnote(r, "in the bundle: %.3g; SO(3) round trip %.3g; bundle round trip "
              "(SO(3) residual / column match) %.3g", bundle, there, back);
}

/* Samples per rotation curve: consecutive rotations of the curves below
 * are then <= 4 pi / (ROT_SAMPLES - 1) ~ 0.012 rad apart, far inside the
 * pi/4 where the sign-continuous lift is unambiguous (rotation_curve.h). */
#define ROT_SAMPLES 1025
/* The lift is trusted only while consecutive rotations are this close. */
#define MAX_STEP (FK_PI / 4)
/* Closedness tolerance for fk_rotcurve_closed (R^4 distance of the end
 * quaternions up to sign): each end is fk_so3_exp_quat, 2 eps per
 * component, of alpha(t) whose two ends differ by at most pi |sin(fl(pi))|
 * ~ 4e-16 ~ 2 eps per component (alpha(+-pi) of (23.39), example (i)'s
 * +-pi u), halved through exp: ~8 eps in the 4-norm; 16 eps. */
#define CLOSED_TOL (16 * VEPS)
/* Figure 23.6's 18 members gamma[1 - n/17], n = 0..17. */
#define HOMOTOPY_STEPS 17

/* Sample the catalog family name with params p (NULL: defaults) over
 * [t0, t1]; 0 on success, else -1 with r->error set. */
static int sample(const char *name, const double *p, double t0, double t1, fk_rotcurve *out,
                  vresult *r) {
  const fk_curve *c = fk_rotcurve_catalog_find(name);
  if (!c || fk_rotcurve_sample_curve(c, p, t0, t1, ROT_SAMPLES, out) != FK_OK) {
    r->error = 1;
    vnote(r, "the rotation catalog's \"%s\" could not be sampled", name);
    return -1;
  }
  return 0;
}

/* The end gap up to sign: min(|q_last - q_first|, |q_last + q_first|). */
static double end_gap(const fk_rotcurve *c) {
  fk_quat a = c->q[0], b = c->q[c->n - 1];
  double m = fk_quat_norm(fk_quat_sub(b, a)), p = fk_quat_norm(fk_quat_add(b, a));
  return m < p ? m : p;
}

/* Definition 23.16, example (i): alpha(t) = t u, -pi <= t <= pi, a
 * diameter of B3(pi); gamma is closed since expA[-pi u] = expA[pi u], and
 * the lift ends at -q (q(pi) = u = -q(-pi) by (23.38)): a loop that is
 * not null-homotopic. Random unit u. Value: the end gap up to sign
 * (fk_rotcurve_closed's measure); a trial where fk_rotcurve_closed says
 * "open", fk_rotcurve_lift_closed says "closes", or the sampling is too
 * coarse for the lift counts as NaN, which fails. */
static void def_23_16_i(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, lift_gap = 0.0;
  vrng_init(&g, ctx, "Def 23.16(i)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 u = vrng_unit_vec(&g);
    const double p[3] = {u.x, u.y, u.z};
    fk_rotcurve c;
    if (sample("axis", p, -FK_PI, FK_PI, &c, r)) return;
    worst = vmax(worst, end_gap(&c));
    lift_gap = vmax(lift_gap, fk_quat_norm(fk_quat_add(c.q[c.n - 1], c.q[0])));
    if (!fk_rotcurve_closed(&c, CLOSED_TOL) || fk_rotcurve_lift_closed(&c) ||
        !(c.max_step_angle < MAX_STEP))
      worst = NAN;
    fk_rotcurve_free(&c);
  }
  r->value = worst;
  r->tolerance = CLOSED_TOL;
  vjust(r, "16 eps: CLOSED_TOL, the ends' 2 eps per component from expA plus "
              "the 2 eps by which fl(pi) u and -fl(pi) u rotate differently, ~8 eps "
              "in the 4-norm, doubled");
  vnote(r, "%zu random axes u, %d samples on [-pi, pi]: closed, lift ends at "
              "-q (max |q_last + q_first| = %.3g): not null-homotopic",
           ctx->trials, ROT_SAMPLES, lift_gap);
}

/* Definition 23.16, example (ii): beta(t) = pi (u1 cos(t/2) + u2 sin(t/2))
 * on the boundary S2(pi) gives a closed curve delta of 180-degree
 * rotations, and delta(t) = R[u1] gamma(t), gamma example (i) for
 * u = u2 x u1: as quaternions, u1 (cos(t/2) + u sin(t/2)) = u1 cos(t/2) +
 * (u1 x u) sin(t/2) (u1 . u = 0), and u1 x (u2 x u1) = u2. (The chapter
 * writes u = u1 u2 = u1 x u2; with that u it is the right translation,
 * delta(t) = gamma(t) R[u1], since (u1 x u2) x u1 = u2. Both are measured.)
 * Random orthonormal u1, u2. Value: max over samples of the matrix
 * differences and the end gap; "open" or a coarse lift counts as NaN. */
static void def_23_16_ii(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k, i;
  double left = 0.0, right = 0.0, gap = 0.0, angle = 0.0;
  int bad = 0;
  vrng_init(&g, ctx, "Def 23.16(ii)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 u1 = vrng_unit_vec(&g), u2, ul, ur;
    fk_rotcurve d, gl, gr;
    fk_mat3 R1;
    (void)fk_vec3_unit(fk_vec3_cross(u1, vrng_unit_vec(&g)), &u2);
    ul = fk_vec3_cross(u2, u1);
    ur = fk_vec3_cross(u1, u2);
    {
      const double pd[6] = {u1.x, u1.y, u1.z, u2.x, u2.y, u2.z};
      const double pl[3] = {ul.x, ul.y, ul.z}, pr[3] = {ur.x, ur.y, ur.z};
      if (sample("half_circle", pd, -FK_PI, FK_PI, &d, r)) return;
      if (sample("axis", pl, -FK_PI, FK_PI, &gl, r)) {
        fk_rotcurve_free(&d);
        return;
      }
      if (sample("axis", pr, -FK_PI, FK_PI, &gr, r)) {
        fk_rotcurve_free(&d);
        fk_rotcurve_free(&gl);
        return;
      }
    }
    R1 = fk_quat_to_mat3(fk_quat_from_parts(0.0, u1));
    for (i = 0; i < d.n; i++) {
      fk_mat3 D = fk_quat_to_mat3(d.q[i]);
      fk_vec3 ax;
      double th;
      left = vmax(left, vmdiff(D, fk_mat3_mul(R1, fk_quat_to_mat3(gl.q[i]))));
      right = vmax(right, vmdiff(D, fk_mat3_mul(fk_quat_to_mat3(gr.q[i]), R1)));
      if (fk_quat_axis_angle(d.q[i], &ax, &th)) angle = vmax(angle, fabs(fabs(th) - FK_PI));
    }
    gap = vmax(gap, end_gap(&d));
    if (!fk_rotcurve_closed(&d, CLOSED_TOL) || !(d.max_step_angle < MAX_STEP)) bad++;
    fk_rotcurve_free(&d);
    fk_rotcurve_free(&gl);
    fk_rotcurve_free(&gr);
  }
  r->value = bad ? NAN : vmax(vmax(left, right), gap);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: R[q] 4 eps per entry on each side; the product R[u1] "
              "R[q] adds 3 x 4 eps carried + 2 eps; the axes u2 x u1 (2 eps) and "
              "the library's re-normalisation (2 eps) move q by ~4 eps: ~26 eps; "
              "the end gap is CLOSED_TOL = 16 eps");
  vnote(r, "%zu random orthonormal (u1, u2): |delta - R[u1] gamma_(u2 x u1)| %.3g, "
              "|delta - gamma_(u1 u2) R[u1]| %.3g, end gap %.3g, every delta(t) a "
              "half turn to %.3g rad; not closed or coarse: %d",
           ctx->trials, left, right, gap, angle, bad);
}

/* (23.38): the lift of example (i) is q(t) = cos(t/2) + u sin(t/2), the
 * closed form evaluated here (t_i as the sampler makes them), against the
 * sampled lift q_i (whose start, Re q_0 = cos(pi/2) > 0, fixes the sign:
 * +1). Random unit u. */
static void eq_23_38(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k, i;
  double worst = 0.0;
  vrng_init(&g, ctx, "(23.38)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 u = vrng_unit_vec(&g);
    const double p[3] = {u.x, u.y, u.z};
    fk_rotcurve c;
    if (sample("axis", p, -FK_PI, FK_PI, &c, r)) return;
    for (i = 0; i < c.n; i++) {
      double h = 0.5 * c.t[i];
      fk_quat closed = fk_quat_from_parts(cos(h), fk_vec3_scale(u, sin(h)));
      worst = vmax(worst, vqdiff(c.q[i], closed));
    }
    fk_rotcurve_free(&c);
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: expA's quaternion 2 eps per component; |t u| differs "
              "from |t| by ~2 eps relative, so cos(|t|/2) moves by pi/2 x 2 eps "
              "~ 3 eps; u normalised again inside (1 eps); the closed form's "
              "cos, sin and product 2 eps: ~8 eps, doubled");
  vnote(r, "%zu random axes, %d samples each on [-pi, pi]", ctx->trials, ROT_SAMPLES);
}

/* (23.39): gamma = expA[alpha[a, b]], alpha[a, b](t) = pi (0, a cos t,
 * b sin t), is closed and alpha stays in B3(pi) when a^2 cos^2 t + b^2
 * sin^2 t <= 1, i.e. max(a, b) <= 1. Random a, b in (0, 1] and the
 * catalog's defaults (0.9, 0.27). Value: the end gap, and the ball excess
 * max |alpha| / pi - 1 where positive (fk_rotcurve_check_ball's max norm);
 * "open", outside the ball, or a lift that does not close counts as NaN.
 * The class, derived: the lift is (23.34)/(23.36), q(t) = cos(|alpha|/2) +
 * sin(|alpha|/2) alpha/|alpha|, a continuous function of alpha on the whole
 * closed ball (the identification of antipodes happens in SO(3), not in
 * H), so for the 2 pi-periodic alpha it is 2 pi-periodic: the lift closes
 * and every such loop is null-homotopic. */
static void eq_23_39(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double gap = 0.0, excess = 0.0;
  int lift_open = 0, bad = 0;
  vrng_init(&g, ctx, "(23.39)");
  for (k = 0; k <= ctx->trials; k++) {
    double p[2] = {0.9, 0.27}, mx = NAN;
    const fk_curve *e = fk_rotcurve_catalog_find("ellipse");
    fk_rotcurve c;
    if (k > 0) {
      p[0] = vrng_uniform(&g, 0x1p-20, 1.0);
      p[1] = vrng_uniform(&g, 0x1p-20, 1.0);
    }
    if (!e || fk_rotcurve_check_ball(e, p, -FK_PI, FK_PI, ROT_SAMPLES, &mx) != FK_OK) bad++;
    excess = vmax(excess, fmax(mx / FK_PI - 1.0, 0.0));
    if (sample("ellipse", p, -FK_PI, FK_PI, &c, r)) return;
    gap = vmax(gap, end_gap(&c));
    if (!fk_rotcurve_closed(&c, CLOSED_TOL) || !(c.max_step_angle < MAX_STEP)) bad++;
    if (!fk_rotcurve_lift_closed(&c)) lift_open++;
    fk_rotcurve_free(&c);
  }
  r->value = (bad || lift_open) ? NAN : vmax(gap, excess);
  r->tolerance = CLOSED_TOL;
  vjust(r, "16 eps: CLOSED_TOL (the ends alpha(+-pi) differ by 2 pi b "
              "sin(fl(pi)) ~ 3.5 eps, halved through expA, plus 2 eps per "
              "component on each end, doubled); the ball excess is 0 for "
              "max(a, b) < 1 (FK_BALL_REL_TOL = 8 eps would cover a = 1)");
  vnote(r, "%zu random (a, b) in (0, 1]^2 + the defaults (0.9, 0.27): end gap "
              "%.3g, max |alpha|/pi - 1 above 0: %.3g; lifts that end at -q: %d "
              "(must be 0: null-homotopic loops, derived)",
           ctx->trials, gap, excess, lift_open);
}

/* Figure 23.6, the ends of the homotopy gamma[a](t) = expA[pi a (0, cos t,
 * sin t)], t in [0, 2 pi]: gamma[1] is two turns about e1 and gamma[0]
 * the identity curve. Derivation: pi (0, cos t, sin t) has |.| = pi, so
 * its quaternion (23.36) is the unit imaginary j cos t + k sin t =
 * (cos t + i sin t) j, and gamma[1](t) gamma[1](0)^-1 = R[cos t + i sin t],
 * the rotation by 2t about e1: 4 pi over [0, 2 pi]. Measured with the
 * sign-continuous lift, so the sign counts too: q_i conj(q_0) against
 * cos t_i + i sin t_i; and for gamma[0], q_i against 1. */
static void fig_23_6_ends(const vctx *ctx, vresult *r) {
  const double one = 1.0, zero = 0.0;
  fk_rotcurve c1, c0;
  double turns = 0.0, ident = 0.0;
  size_t i;
  (void)ctx;
  if (sample("homotopy", &one, 0.0, 2 * FK_PI, &c1, r)) return;
  if (sample("homotopy", &zero, 0.0, 2 * FK_PI, &c0, r)) {
    fk_rotcurve_free(&c1);
    return;
  }
  for (i = 0; i < c1.n; i++)
    turns = vmax(turns, vqdiff(fk_quat_mul(c1.q[i], fk_quat_conj(c1.q[0])),
                                     fk_quat_make(cos(c1.t[i]), sin(c1.t[i]), 0, 0)));
  for (i = 0; i < c0.n; i++) ident = vmax(ident, vqdiff(c0.q[i], fk_quat_make(1, 0, 0, 0)));
  r->value = vmax(turns, ident);
  if (!(c1.max_step_angle < MAX_STEP)) r->value = NAN;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: the lift's components 2 eps (expA) and the product with "
              "conj(q_0) 2 eps more; the closed form's cos, sin 1 eps; the "
              "argument t_i = 2 pi i/(n - 1) as the sampler rounds it, ~2 eps "
              "relative in t, i.e. 4 pi x 2 eps ~ 6 eps at t = 2 pi: ~11 eps, "
              "rounded up; gamma[0] is exactly 1");
  vnote(r, "gamma[1]: |q(t) conj(q(0)) - (cos t + i sin t)| %.3g (rotation by 2t "
              "about e1: two turns, lift %s); gamma[0]: |q - 1| %.3g",
           turns, fk_rotcurve_lift_closed(&c1) ? "closed" : "ends at -q", ident);
  fk_rotcurve_free(&c1);
  fk_rotcurve_free(&c0);
}

/* Figure 23.6, continuity: consecutive members gamma[a], gamma[a'], a - a'
 * = 1/17, are uniformly close. Derivation of the exact distance: alpha[a](t)
 * and alpha[a'](t) lie on one ray from the origin, so the two rotations
 * share an axis and differ by the angle pi/17; their quaternions differ by
 * 2 sin(pi/68) (up to sign) at every t. Value: how far the measured
 * distance, over t and the 17 pairs, is from that, either way (it is linear
 * in the step, so the family is continuous, indeed Lipschitz in a). */
static void fig_23_6_continuity(const vctx *ctx, vresult *r) {
  fk_rotcurve prev, cur;
  double sup = 0.0, inf = INFINITY, exact = 2.0 * sin(FK_PI / 68.0);
  int n;
  size_t i;
  (void)ctx;
  for (n = 0; n <= HOMOTOPY_STEPS; n++) {
    const double a = 1.0 - (double)n / HOMOTOPY_STEPS;
    if (sample("homotopy", &a, 0.0, 2 * FK_PI, &cur, r)) {
      if (n) fk_rotcurve_free(&prev);
      return;
    }
    if (n) {
      for (i = 0; i < cur.n; i++) {
        double m = fk_quat_norm(fk_quat_sub(cur.q[i], prev.q[i]));
        double p = fk_quat_norm(fk_quat_add(cur.q[i], prev.q[i]));
        double d = m < p ? m : p;
        sup = vmax(sup, d);
        if (d < inf) inf = d;
      }
      fk_rotcurve_free(&prev);
    }
    prev = cur;
  }
  fk_rotcurve_free(&prev);
  r->value = vmax(sup - exact, exact - inf);
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps from the exact distance 2 sin(pi/68) derived in the check "
              "(common axis, angle difference pi/17), both ways (the sup for "
              "continuity, the inf so that equal members cannot pass): 2 x 2 eps "
              "per component of the two quaternions and the differencing, doubled");
  vnote(r, "%d pairs, %d samples: sup over t of the distance up to sign %.17g, "
              "inf %.17g, exact 2 sin(pi/68) = %.17g",
           HOMOTOPY_STEPS, ROT_SAMPLES, sup, inf, exact);
}

/* Figure 23.6, the homotopy class is constant along the family: every
 * gamma[1 - n/17] over [0, 2 pi] is closed and its lift closes. The known
 * answer, derived (not taken from the library's verdict on gamma[0]): the
 * lift of gamma[a] is (23.34) of pi a (0, cos t, sin t), q(t) = cos(pi a/2)
 * + sin(pi a/2) (j cos t + k sin t), continuous in t and 2 pi-periodic:
 * q(2 pi) = q(0) for every a (gamma[1]: q = j cos t + k sin t, two turns;
 * gamma[0]: q = 1). So every member is null-homotopic, as the chapter says
 * (a homotopy from the two-turns curve to the identity). Value: the number
 * of members that are open, whose lift does not close, or are too coarsely
 * sampled for the lift; exact, tolerance 0. */
#define FIG_23_6_LIFT_CLOSES 1 /* the derived class of every member */
static void fig_23_6_class(const vctx *ctx, vresult *r) {
  int n, bad = 0, gamma0 = -1;
  double gap = 0.0;
  (void)ctx;
  for (n = HOMOTOPY_STEPS; n >= 0; n--) {
    const double a = 1.0 - (double)n / HOMOTOPY_STEPS;
    fk_rotcurve c;
    int cls;
    if (sample("homotopy", &a, 0.0, 2 * FK_PI, &c, r)) return;
    cls = fk_rotcurve_lift_closed(&c);
    if (n == HOMOTOPY_STEPS) gamma0 = cls;
    if (!fk_rotcurve_closed(&c, CLOSED_TOL) || cls != FIG_23_6_LIFT_CLOSES ||
        !(c.max_step_angle < MAX_STEP))
      bad++;
    gap = vmax(gap, fk_quat_norm(fk_quat_sub(c.q[c.n - 1], c.q[0])));
    fk_rotcurve_free(&c);
  }
  r->value = bad;
  r->tolerance = 0;
  vjust(r, "0 (exact): a count of members against the derived class (every "
              "lift closes); the classification compares the ends of a lift "
              "whose steps are <= 0.012 rad, so it is unambiguous");
  vnote(r, "%d members gamma[1 - n/17] on [0, 2 pi]: gamma[0]'s lift %s; max "
              "|q_last - q_first| over the family %.3g",
           HOMOTOPY_STEPS + 1, gamma0 == 1 ? "closes (null-homotopic)" : "ends at -q", gap);
}

/* Figure 23.6's last claim: gamma[1] over [0, pi] is closed (the rotation
 * by 2t about e1 returns at t = pi) but is a single turn, whose lift
 * (cos t + i sin t) j ends at -q(0): no homotopy to the identity; over
 * [0, 2 pi] the lift closes. Value: |q(pi) + q(0)| on [0, pi] and
 * |q(2 pi) - q(0)| on [0, 2 pi], the signed end gaps; a wrong verdict of
 * fk_rotcurve_closed / fk_rotcurve_lift_closed counts as NaN. */
static void fig_23_6_one_turn(const vctx *ctx, vresult *r) {
  const double one = 1.0;
  fk_rotcurve h, f;
  double dh, df;
  int ok;
  (void)ctx;
  if (sample("homotopy", &one, 0.0, FK_PI, &h, r)) return;
  if (sample("homotopy", &one, 0.0, 2 * FK_PI, &f, r)) {
    fk_rotcurve_free(&h);
    return;
  }
  dh = fk_quat_norm(fk_quat_add(h.q[h.n - 1], h.q[0]));
  df = fk_quat_norm(fk_quat_sub(f.q[f.n - 1], f.q[0]));
  ok = fk_rotcurve_closed(&h, CLOSED_TOL) && !fk_rotcurve_lift_closed(&h) &&
       fk_rotcurve_closed(&f, CLOSED_TOL) && fk_rotcurve_lift_closed(&f) &&
       h.max_step_angle < MAX_STEP && f.max_step_angle < MAX_STEP;
  r->value = ok ? vmax(dh, df) : NAN;
  r->tolerance = CLOSED_TOL;
  vjust(r, "16 eps: CLOSED_TOL; the ends are (23.36) of pi (0, 1, 0) and "
              "pi (0, cos t1, sin t1), t1 = fl(pi) or fl(2 pi), 2 eps per "
              "component each plus sin(fl(pi)) ~ 1e-16");
  vnote(r, "[0, pi]: |q(pi) + q(0)| = %.3g, lift %s; [0, 2 pi]: |q(2 pi) - q(0)| "
              "= %.3g, lift %s",
           dh, fk_rotcurve_lift_closed(&h) ? "closes" : "ends at -q (one turn)", df,
           fk_rotcurve_lift_closed(&f) ? "closes (two turns)" : "ends at -q");
  fk_rotcurve_free(&h);
  fk_rotcurve_free(&f);
}

const vcheck verify_23_5[] = {
    {"(23.37)", "columns of R[q]: c1 x c2 = c3", 1, eq_23_37},
    {"Prop 23.15", "SO(3) <-> unit tangent bundle of S^2, both round trips", 1, prop_23_15},
    {"Def 23.16(i)", "example (i), alpha = t u: closed, lift ends at -q", 1, def_23_16_i},
    {"Def 23.16(ii)", "example (ii): closed, delta(t) = R[u1] gamma(t)", 1, def_23_16_ii},
    {"(23.38)", "example (i)'s quaternion is cos(t/2) + u sin(t/2)", 1, eq_23_38},
    {"(23.39)", "the ellipses alpha[a,b]: in B3(pi), gamma closed", 1, eq_23_39},
    {"Fig 23.6 (ends)", "gamma[1] = two turns about e1, gamma[0] = identity", 0, fig_23_6_ends},
    {"Fig 23.6 (continuity)", "gamma[1 - n/17]: consecutive members 2 sin(pi/68) apart", 0,
     fig_23_6_continuity},
    {"Fig 23.6 (class)", "every gamma[1 - n/17] closed, lift closes (null-homotopic)", 0,
     fig_23_6_class},
    {"Fig 23.6 (one turn)", "gamma[1] on [0, pi]: lift ends at -q; on [0, 2 pi]: closes", 0,
     fig_23_6_one_turn},
};
const size_t verify_23_5_n = sizeof verify_23_5 / sizeof verify_23_5[0];
