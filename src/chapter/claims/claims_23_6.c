/* claims_23_6.c -- section 23.6, Euler angles: the aircraft (23.40),
 * Theorem 23.17 (i) and (ii), Lemma 23.18, and the claim after it that
 * sigma(psi, pi/2, phi) is a curve, not a surface (gimbal lock). Exercise 8
 * (the factorisation q = q1 q2, U_i U_j) is with the exercises in
 * claims_23_8.c. */
#include <math.h>

#include "frenetkit/euler.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"
#include "claims.h"

#define DEG (FK_PI / 180.0)

static fk_euler_seq seq_zyx(void) {
  fk_euler_seq s = {{2, 1, 0}};
  return s;
}

/* How far f is from the circle U_v of (23.41), v = i, j or k (axis 1, 2,
 * 3): the two components off <1, v> (the library writes exact zeros
 * there) and | |f| - 1 |. */
static double circle_defect(fk_quat f, int axis) {
  const double comp[4] = {f.a, f.b, f.c, f.d};
  double worst = fabs(fk_quat_norm(f) - 1.0);
  int m;
  for (m = 1; m < 4; m++)
    if (m != axis) worst = vmax(worst, fabs(comp[m]));
  return worst;
}

/* Rotations at gimbal lock (theta = +-pi/2 in moving zyx) added to the
 * random ones in Theorem 23.17(i): there the factorisation is not unique
 * and the library takes its canonical branch. */
#define LOCK_TRIALS 8

/* (23.40): psi = 180, theta = -20, phi = -30 degrees about z, y, x, each
 * about the aircraft's CURRENT axis. Built as the text describes, with
 * fk_quat_from_axis_angle: q1 = psi about e3; y1 = R[q1] e2 (the port wing
 * after the turn), q2 = theta about y1; x2 = R[q2 q1] e1 (the nose),
 * q3 = phi about x2; F3 = R[q3 q2 q1]. The claims: F3 = fk_euler_to_mat3
 * (moving "zyx", the angles in that order); fk_euler_from_mat3 gives the
 * angles back (psi modulo 2 pi: 180 degrees is on the range's edge); the
 * nose after the first two rotations points west and up 20 degrees.
 * Derivation of the nose: R_z(180) e1 = -e1 (west, heading 270); the
 * climb about the port wing y1 = -e2 by -20 degrees is +20 degrees about
 * +e2, and R_y(20)(-e1) = (-cos 20, 0, sin 20). The roll about the nose
 * leaves it alone, so F3 e1 is the same vector. */
static void eq_23_40(const vctx *ctx, vresult *r) {
  const double ang[3] = {180 * DEG, -20 * DEG, -30 * DEG};
  const fk_vec3 nose = fk_vec3_make(-cos(20 * DEG), 0.0, sin(20 * DEG));
  fk_quat q1 = fk_quat_from_axis_angle(fk_vec3_make(0, 0, 1), ang[0]), q2, q3;
  fk_vec3 y1 = fk_quat_rotate(q1, fk_vec3_make(0, 1, 0)), x2;
  fk_mat3 F3, E;
  double back[3], dmat, dang = 0.0, dnose;
  int i, lock;
  (void)ctx;
  q2 = fk_quat_from_axis_angle(y1, ang[1]);
  x2 = fk_quat_rotate(fk_quat_mul(q2, q1), fk_vec3_make(1, 0, 0));
  q3 = fk_quat_from_axis_angle(x2, ang[2]);
  F3 = fk_quat_to_mat3(fk_quat_mul(q3, fk_quat_mul(q2, q1)));
  E = fk_euler_to_mat3(seq_zyx(), FK_EULER_MOVING, ang);
  dmat = vmdiff(E, F3);
  lock = fk_euler_from_mat3(seq_zyx(), FK_EULER_MOVING, F3, back);
  for (i = 0; i < 3; i++) dang = vmax(dang, fabs(remainder(back[i] - ang[i], 2 * FK_PI)));
  if (lock != 0) dang = NAN; /* theta = -20 degrees is far from lock */
  dnose = vmax(fk_vec3_dist(x2, nose), fk_vec3_dist(fk_mat3_col(F3, 0), nose));
  r->value = vmax(vmax(dmat, dang), dnose);
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: each factor from (23.34) 2 eps per component, two "
              "quaternion products 2 eps each and R[q] 4 eps per entry: ~10 "
              "eps against fk_euler_to_mat3's ~6 eps per entry; the angles "
              "(cos theta = 0.94, well-conditioned) ~4 eps (euler.h); the "
              "nose two rotations of e1, ~4 eps");
  vnote(r, "|to_mat3 - built| %.3g, angles back %.3g rad (psi %.17g deg, "
              "theta %.17g, phi %.17g); nose after two rotations (%.6f, %.6f, "
              "%.6f): west, elevation %.6f deg",
           dmat, dang, back[0] / DEG, back[1] / DEG, back[2] / DEG, x2.x, x2.y, x2.z,
           asin(x2.z) / DEG);
}

/* Theorem 23.17 (i): a unit q is q3 q2 q1 with q1 in U_i, q2 in U_j,
 * q3 in U_k (fk_euler_factor_kji); random unit q and LOCK_TRIALS
 * rotations at gimbal lock. Measured: each factor's distance from its
 * circle, and |q3 q2 q1 - q| per component (with the sign of q). */
static void thm_23_17_i(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double circ = 0.0, prod = 0.0;
  vrng_init(&g, ctx, "Thm 23.17(i)");
  for (k = 0; k < ctx->trials + LOCK_TRIALS; k++) {
    fk_quat q, f[3];
    if (k < ctx->trials) {
      q = vrng_unit_quat(&g);
    } else {
      double a[3];
      a[0] = vrng_uniform(&g, -FK_PI, FK_PI);
      a[1] = (k % 2 ? 0.5 : -0.5) * FK_PI;
      a[2] = vrng_uniform(&g, -FK_PI, FK_PI);
      q = fk_euler_to_quat(seq_zyx(), FK_EULER_MOVING, a);
    }
    if (fk_euler_factor_kji(q, f) < 0) {
      r->error = 1;
      vnote(r, "fk_euler_factor_kji refused a unit quaternion");
      return;
    }
    circ = vmax(circ, vmax(vmax(circle_defect(f[0], 1), circle_defect(f[1], 2)),
                                 circle_defect(f[2], 3)));
    prod = vmax(prod, vqdiff(fk_quat_mul(f[2], fk_quat_mul(f[1], f[0])), q));
  }
  r->value = vmax(circ, prod);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: the angles reconstruct R to ~10 eps away from lock and "
              "FK_EULER_LOCK_TOL + 10 eps = 26 eps at it (euler.h); a unit "
              "quaternion moves by about half its rotation's entry error, "
              "<= 13 eps; cos/sin of the half angles 1 eps each; two products "
              "2 eps each: ~18 eps, rounded up");
  vnote(r, "%zu random unit q + %d at gimbal lock: max distance of a factor "
              "from its circle %.3g, max |q3 q2 q1 - q| %.3g",
           ctx->trials, LOCK_TRIALS, circ, prod);
}

/* Theorem 23.17 (ii): q = p3 p2 p1 with p1, p3 in U_i and p2 in U_j
 * (fk_euler_factor_iji); random unit q. */
static void thm_23_17_ii(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double circ = 0.0, prod = 0.0;
  vrng_init(&g, ctx, "Thm 23.17(ii)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g), p[3];
    if (fk_euler_factor_iji(q, p) < 0) {
      r->error = 1;
      vnote(r, "fk_euler_factor_iji refused a unit quaternion");
      return;
    }
    circ = vmax(circ, vmax(vmax(circle_defect(p[0], 1), circle_defect(p[1], 2)),
                                 circle_defect(p[2], 1)));
    prod = vmax(prod, vqdiff(fk_quat_mul(p[2], fk_quat_mul(p[1], p[0])), q));
  }
  r->value = vmax(circ, prod);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: as Thm 23.17(i) (the same decomposition for the proper "
              "sequence xyx, whose lock is at sin(beta) = 0)");
  vnote(r, "max distance of a factor from its circle %.3g, max |p3 p2 p1 - q| %.3g",
           circ, prod);
}

/* Lemma 23.18: fk_euler_solve_im_ijk(v) gives a, b, c. Checked against
 * the chapter's own route: the expansion (23.42) a + bc = r, -b + ac = s,
 * c + ab = t (residual of each equation), and Im[(a + i)(b + j)(c + k)]
 * = v by fk_quat_mul. Derivation of the scale: with b, c from the last two
 * equations, the first one's residual is p(a)/(1 + a^2)^2, p the quintic;
 * a is a root to an adjacent double, and p at a double has rounding error
 * ~10 eps sum_k |p_k a^k| <~ 10 eps (1 + |a|)^5 (1 + |v|)^2, so the
 * residual is <~ 10 eps (1 + |a|)(1 + |v|)^2 times a small constant.
 * Each trial's residual is divided by that scale, s = (1 + |a|)(1 + |v|)^2. */
static void lemma_23_18(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, raw = 0.0, est = 0.0;
  vrng_init(&g, ctx, "Lemma 23.18");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 v = vrng_vec(&g, 0.0, 10.0), im;
    double abc[3], a, b, c, res, mine, s;
    res = fk_euler_solve_im_ijk(v, abc);
    a = abc[0];
    b = abc[1];
    c = abc[2];
    im = fk_quat_im(fk_quat_mul(fk_quat_mul(fk_quat_make(a, 1, 0, 0), fk_quat_make(b, 0, 1, 0)),
                                fk_quat_make(c, 0, 0, 1)));
    mine = fk_vec3_max_abs(fk_vec3_sub(im, v));
    mine = vmax(mine, fabs(a + b * c - v.x));
    mine = vmax(mine, fabs(-b + a * c - v.y));
    mine = vmax(mine, fabs(c + a * b - v.z));
    s = (1.0 + fabs(a)) * (1.0 + fk_vec3_norm(v)) * (1.0 + fk_vec3_norm(v));
    worst = vmax(worst, mine / s);
    raw = vmax(raw, mine);
    est = vmax(est, fabs(res - fk_vec3_max_abs(fk_vec3_sub(im, v))));
  }
  r->value = worst;
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps per unit of s = (1 + |a|)(1 + |v|)^2: the first equation's "
              "residual is p(a)/(1 + a^2)^2 with p(a) ~10 eps (1 + |a|)^5 "
              "(1 + |v|)^2 from rounding at a double root, (1 + a^2)^2 >= "
              "(1 + |a|)^4 / 4 gives ~40 eps s at worst; the other two "
              "equations hold to 2 eps of their terms by construction");
  vnote(r, "|v| <= 10: max raw residual %.3g; the library's own residual "
              "estimate matches the fk_quat_mul one to %.3g",
           raw, est);
}

/* Section 23.6, after (23.42): sigma(psi, theta, phi) = F3 is not regular:
 * sigma(psi, pi/2, phi) is a curve, not a surface. fk_euler_jacobian_rank
 * must say rank 2 at theta = pi/2 and 3 at generic theta. Quantitatively,
 * derived here: d sigma / d angle_m = A[w_m] sigma with w_m the m-th
 * rotation axis in space (w1 = e3, w2 = R_z(psi) e2, w3 = R_z(psi)
 * R_y(theta) e1), and <A[w] R, A[w'] R>_F = tr(A[w]^T A[w']) = 2 w . w',
 * so J^T J = 2 W^T W and det(J^T J) = 8 det(W)^2 = 8 cos^2(theta): the
 * product of the singular values is 2 sqrt(2) |cos theta|. Value: max over
 * the random (psi, phi) and theta (at pi/2 and uniform in [-1.4, 1.4]) of
 * |sv0 sv1 sv2 - 2 sqrt(2) |cos theta||; a wrong rank counts as NaN,
 * which fails. */
static void sec_23_6_gimbal(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, lock_ratio = 0.0, generic_min = INFINITY;
  int wrong = 0;
  vrng_init(&g, ctx, "Sec 23.6 gimbal lock");
  for (k = 0; k < 2 * ctx->trials; k++) {
    double a[3], sv[3];
    int at_lock = (int)(k % 2 == 0), rank;
    a[0] = vrng_uniform(&g, -FK_PI, FK_PI);
    a[1] = at_lock ? 0.5 * FK_PI : vrng_uniform(&g, -1.4, 1.4);
    a[2] = vrng_uniform(&g, -FK_PI, FK_PI);
    rank = fk_euler_jacobian_rank(seq_zyx(), FK_EULER_MOVING, a, sv);
    if (rank != (at_lock ? 2 : 3)) {
      wrong++;
      worst = NAN;
    }
    worst = vmax(worst, fabs(sv[0] * sv[1] * sv[2] - 2.0 * sqrt(2.0) * fabs(cos(a[1]))));
    if (at_lock) lock_ratio = vmax(lock_ratio, sv[2] / sv[0]);
    else if (sv[2] / sv[0] < generic_min) generic_min = sv[2] / sv[0];
  }
  r->value = worst;
  r->tolerance = 1e-9;
  vjust(r, "1e-9: the Jacobian's entries are central differences with "
              "error ~3e-11 (euler.h), so each singular value moves by at most "
              "|dJ|_F <= sqrt(27) 3e-11 = 1.6e-10; the product's derivative is "
              "<= sv0^2 <= 6: ~1e-9");
  vnote(r, "%zu at theta = pi/2 (rank 2), %zu generic (rank 3); wrong ranks "
              "%d; smallest/largest singular value: <= %.3g at lock, >= %.3g "
              "generic",
           ctx->trials, ctx->trials, wrong, lock_ratio, generic_min);
}

const vcheck verify_23_6[] = {
    {"(23.40)", "aircraft zyx: moving-axis product, angles back, nose W up 20",
     0, eq_23_40},
    {"Thm 23.17(i)", "unit q = q3 q2 q1, q1 in U_i, q2 in U_j, q3 in U_k", 1, thm_23_17_i},
    {"Thm 23.17(ii)", "unit q = p3 p2 p1, p1 in U_i, p2 in U_j, p3 in U_i", 1, thm_23_17_ii},
    {"Lemma 23.18", "the quintic's root a gives Im[(a+i)(b+j)(c+k)] = v", 1, lemma_23_18},
    {"Sec 23.6 gimbal lock", "sigma(psi, pi/2, phi) is a curve: Jacobian rank 2, else 3", 1,
     sec_23_6_gimbal},
};
const size_t verify_23_6_n = sizeof verify_23_6 / sizeof verify_23_6[0];
