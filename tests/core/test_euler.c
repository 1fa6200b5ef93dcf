/* test_euler.c -- fk_euler_*: the 12 sequences about moving and fixed
 * axes, round trips at random angles and random rotations, gimbal lock,
 * the aircraft (23.40) built independently from fk_quat_from_axis_angle,
 * Theorem 23.17 (i), (ii), Exercise 8, Lemma 23.18, and the rank of the
 * Jacobian of the Euler map. */
#include "frenetkit/euler.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON
#define PI 3.141592653589793238462643383279502884
#define DEG (PI / 180)

/* Reconstruction tolerance for rotations built in double: the matrices
 * have entries in error by ~6 eps, the decomposition adds ~10 eps (three
 * products of rotations and the atan2 steps); 32 eps = 7.1e-15 leaves a
 * margin. At lock the dropped entries (<= FK_EULER_LOCK_TOL = 16 eps) add
 * to it. */
#define RECON_TOL (32 * EPS)

static const char *const all_seqs[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                         "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

static double mdiff(fk_mat3 A, fk_mat3 B) { return fk_mat3_max_abs(fk_mat3_sub(A, B)); }

static double qdiff(fk_quat p, fk_quat q) { /* max component difference */
  return fmax(fmax(fabs(p.a - q.a), fabs(p.b - q.b)), fmax(fabs(p.c - q.c), fabs(p.d - q.d)));
}

static fk_vec3 axis_vec(int a) {
  return fk_vec3_make(a == 0, a == 1, a == 2);
}

/* The elementary rotation built independently of euler.c: Theorem 23.11's
 * quaternion cos(t/2) + sin(t/2) e_a through (23.32). */
static fk_mat3 ref_rot(int a, double t) {
  return fk_quat_to_mat3(fk_quat_from_axis_angle(axis_vec(a), t));
}

static fk_euler_seq seq_of(const char *s) {
  fk_euler_seq q = {{-1, -1, -1}};
  CHECK(fk_euler_seq_parse(s, &q) == 0);
  return q;
}

/* The reference matrix of the convention in euler.h. */
static fk_mat3 ref_mat(fk_euler_seq q, fk_euler_frame fr, const double ang[3]) {
  fk_mat3 A = ref_rot(q.axis[0], ang[0]), B = ref_rot(q.axis[1], ang[1]),
          C = ref_rot(q.axis[2], ang[2]);
  return fr == FK_EULER_MOVING ? fk_mat3_mul(fk_mat3_mul(A, B), C)
                               : fk_mat3_mul(fk_mat3_mul(C, B), A);
}

static int in_ranges(fk_euler_seq q, const double ang[3]) {
  int proper = fk_euler_seq_symmetric(q);
  if (!(ang[0] > -PI && ang[0] <= PI && ang[2] > -PI && ang[2] <= PI)) return 0;
  if (proper) return ang[1] >= 0 && ang[1] <= PI;
  return ang[1] >= -PI / 2 && ang[1] <= PI / 2;
}

static void test_parse(void) {
  fk_euler_seq q;
  char name[4];
  int n, proper = 0;
  for (n = 0; n < 12; n++) {
    CHECK(fk_euler_seq_parse(all_seqs[n], &q) == 0);
    fk_euler_seq_name(q, name);
    CHECK(strcmp(name, all_seqs[n]) == 0);
    proper += fk_euler_seq_symmetric(q);
  }
  CHECK(proper == 6);
  CHECK(fk_euler_seq_parse("ZyX", &q) == 0 && q.axis[0] == 2 && q.axis[1] == 1 &&
        q.axis[2] == 0);
  {
    const char *bad[] = {"", "zy", "zyxx", "xxy", "zyy", "xxx", "abc", "zy ", "z-x", NULL};
    const char *const *b;
    q.axis[0] = 7;
    for (b = bad; *b; b++) CHECK(fk_euler_seq_parse(*b, &q) == -1);
    CHECK(q.axis[0] == 7); /* untouched */
    CHECK(fk_euler_seq_parse(NULL, &q) == -1);
  }
  q.axis[0] = 0; q.axis[1] = 0; q.axis[2] = 1;
  CHECK(!fk_euler_seq_valid(q));
  fk_euler_seq_name(q, name);
  CHECK(strcmp(name, "???") == 0);
  CHECK(fk_euler_seq_symmetric(q) == -1);
}

/* to_mat3 and to_quat against the independent product, for all 24
 * conventions at random angles (any real values, not only the ranges). */
static void test_forward(void) {
  int n, s, fr;
  for (s = 0; s < 12; s++)
    for (fr = 0; fr < 2; fr++)
      for (n = 0; n < 200; n++) {
        fk_euler_seq q = seq_of(all_seqs[s]);
        double ang[3] = {fk_rng_uniform(-7, 7), fk_rng_uniform(-7, 7), fk_rng_uniform(-7, 7)};
        fk_mat3 R = fk_euler_to_mat3(q, (fk_euler_frame)fr, ang);
        fk_quat Q = fk_euler_to_quat(q, (fk_euler_frame)fr, ang);
        CHECK_NEAR(mdiff(R, ref_mat(q, (fk_euler_frame)fr, ang)), 0, 16 * EPS);
        CHECK_NEAR(mdiff(fk_quat_to_mat3(Q), R), 0, 16 * EPS);
        CHECK_NEAR(fk_quat_norm(Q), 1, 4 * EPS);
        CHECK_NEAR(fk_so3_residual(R), 0, 16 * EPS);
      }
}

/* Decompose random angles' matrices: the reconstruction matches to
 * RECON_TOL, the angles are in range, and away from lock (|cos beta| or
 * |sin beta| >= 0.1, where the angles are well-conditioned: error <= ~eps
 * / 0.1) equal the inputs. Also via the quaternion, and for arbitrary
 * rotations (random unit quaternions). */
static void test_round_trip(void) {
  int n, s, fr;
  double worst = 0;
  for (s = 0; s < 12; s++)
    for (fr = 0; fr < 2; fr++)
      for (n = 0; n < 2000; n++) {
        fk_euler_seq q = seq_of(all_seqs[s]);
        fk_euler_frame f = (fk_euler_frame)fr;
        int proper = fk_euler_seq_symmetric(q);
        double ang[3], out[3], outq[3], d;
        fk_mat3 R;
        fk_quat Q;
        ang[0] = fk_rng_uniform(-PI, PI);
        ang[1] = proper ? fk_rng_uniform(0, PI) : fk_rng_uniform(-PI / 2, PI / 2);
        ang[2] = fk_rng_uniform(-PI, PI);
        R = fk_euler_to_mat3(q, f, ang);
        CHECK(fk_euler_from_mat3(q, f, R, out) == 0);
        CHECK(in_ranges(q, out));
        d = mdiff(fk_euler_to_mat3(q, f, out), R);
        if (d > worst) worst = d;
        CHECK_NEAR(d, 0, RECON_TOL);
        if ((proper ? sin(ang[1]) : cos(ang[1])) >= 0.1) {
          CHECK_NEAR(out[0], ang[0], 1e-13);
          CHECK_NEAR(out[1], ang[1], 1e-13);
          CHECK_NEAR(out[2], ang[2], 1e-13);
        }
        Q = fk_euler_to_quat(q, f, ang);
        CHECK(fk_euler_from_quat(q, f, fk_quat_scale(Q, -3.5), outq) == 0);
        CHECK_NEAR(mdiff(fk_euler_to_mat3(q, f, outq), R), 0, RECON_TOL);
        /* arbitrary rotations */
        {
          fk_quat u = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                                   fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
          fk_mat3 P = fk_quat_to_mat3(u);
          int lock = fk_euler_from_mat3(q, f, P, out);
          CHECK(lock == 0 || lock == 1);
          CHECK(in_ranges(q, out));
          d = mdiff(fk_euler_to_mat3(q, f, out), P);
          if (d > worst) worst = d;
          CHECK_NEAR(d, 0, RECON_TOL);
        }
      }
  printf("round trips: worst reconstruction error %.3g (%.2f eps)\n", worst, worst / EPS);
}

/* At gimbal lock (beta = +-pi/2, or 0 / pi for proper sequences) the
 * canonical solution: flag 1, gamma = 0, beta exact, alpha = alpha0 +
 * s gamma0 where the third rotation has been moved through the second:
 * moving R_m(b) R_c(g) = R_f(s g) R_m(b) with s = e_f . R_m(b) e_c; fixed
 * R_c(g) R_m(b) = R_m(b) R_f(s g) with s = e_f . R_m(-b) e_c. */
static void test_gimbal_lock(void) {
  int n, s, fr, k;
  double worst = 0;
  for (s = 0; s < 12; s++)
    for (fr = 0; fr < 2; fr++)
      for (k = 0; k < 2; k++)
        for (n = 0; n < 200; n++) {
          fk_euler_seq q = seq_of(all_seqs[s]);
          fk_euler_frame f = (fk_euler_frame)fr;
          int proper = fk_euler_seq_symmetric(q);
          double lockb = proper ? (k ? PI : 0.0) : (k ? -PI / 2 : PI / 2);
          double ang[3] = {fk_rng_uniform(-PI, PI), lockb, fk_rng_uniform(-PI, PI)};
          double out[3], sgn, want, d;
          fk_mat3 R = fk_euler_to_mat3(q, f, ang);
          fk_vec3 ec = fk_mat3_mulv(ref_rot(q.axis[1], f == FK_EULER_MOVING ? lockb : -lockb),
                                    axis_vec(q.axis[2]));
          CHECK(fk_euler_from_mat3(q, f, R, out) == 1);
          CHECK(out[2] == 0 && !signbit(out[2]));
          CHECK(out[1] == lockb);
          sgn = fk_vec3_dot(ec, axis_vec(q.axis[0]));
          want = remainder(ang[0] + (sgn > 0 ? ang[2] : -ang[2]), 2 * PI);
          CHECK_NEAR(remainder(out[0] - want, 2 * PI), 0, 8 * EPS);
          d = mdiff(fk_euler_to_mat3(q, f, out), R);
          if (d > worst) worst = d;
          CHECK_NEAR(d, 0, RECON_TOL);
          /* via the quaternion: still detected (entries ~4 eps off) */
          CHECK(fk_euler_from_quat(q, f, fk_euler_to_quat(q, f, ang), out) == 1);
          CHECK(out[2] == 0 && out[1] == lockb);
          CHECK_NEAR(mdiff(fk_euler_to_mat3(q, f, out), R), 0, RECON_TOL);
          /* near lock but not at it: no flag, still exact */
          ang[1] = lockb + (proper && k == 0 ? 1e-9 : -1e-9);
          R = fk_euler_to_mat3(q, f, ang);
          CHECK(fk_euler_from_mat3(q, f, R, out) == 0);
          CHECK(in_ranges(q, out));
          CHECK_NEAR(mdiff(fk_euler_to_mat3(q, f, out), R), 0, RECON_TOL);
        }
  printf("gimbal lock: worst reconstruction error %.3g (%.2f eps)\n", worst, worst / EPS);
  /* the identity and a permutation: exact lock for proper sequences */
  {
    double out[3];
    CHECK(fk_euler_from_mat3(seq_of("zxz"), FK_EULER_MOVING, fk_mat3_identity(), out) == 1);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0);
    CHECK(fk_euler_from_mat3(seq_of("zyx"), FK_EULER_MOVING, fk_mat3_identity(), out) == 0);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0);
    /* regression: beta came out as -0 (printed "-0" by the CLI) */
    CHECK(!signbit(out[0]) && !signbit(out[1]) && !signbit(out[2]));
    CHECK(fk_euler_from_mat3(seq_of("zyx"), FK_EULER_FIXED, fk_mat3_identity(), out) == 0);
    CHECK(!signbit(out[0]) && !signbit(out[1]) && !signbit(out[2]));
  }
}

/* The aircraft (23.40): psi = 180, theta = -20, phi = -30 degrees about
 * z, y, x. Built as the text describes it, each rotation about the
 * aircraft's CURRENT axis:
 *   F1 = R[q1] with q1 = rotation by psi about e3 (the zenith);
 *   y1 = F1 e2 (the port wing after the turn), q2 = rotation by theta
 *        about y1, F2 = R[q2 q1];
 *   x2 = F2 e1 (the nose), q3 = rotation by phi about x2, F3 = R[q3 q2 q1].
 * Derivation of the nose: F1 e1 = R_z(180) e1 = -e1 (due west, heading
 * 270); the climb about the port wing y1 = -e2 by theta = -20 degrees:
 * rotating -e1 about -e2 by -20 degrees is rotating it about +e2 by +20,
 * and R_y(20) (-e1) = -(cos 20, 0, -sin 20) = (-cos 20, 0, sin 20): west,
 * and up 20 degrees. The roll about the nose leaves the nose alone.
 * Since rotating about a moving axis conjugates (y1 = F1 e2 gives
 * R_{y1}(t) = F1 R_y(t) F1^T), F3 = R_z(psi) R_y(theta) R_x(phi): moving
 * "zyx", which is Theorem 23.17(i)'s q3 q2 q1 in U_k U_j U_i. The
 * chapter's displayed R[a3 + b3 i] o R[a2 + b2 j] o R[a1 + b1 k] (a1 =
 * cos psi/2), composed as maps, is R_x(phi) R_y(theta) R_z(psi) instead:
 * fixed "zyx", whose "nose after two rotations" R_y(theta) R_z(psi) e1 =
 * (-cos 20, 0, -sin 20) points DOWN; we check both statements. */
static void test_aircraft(void) {
  double ang[3] = {180 * DEG, -20 * DEG, -30 * DEG}, out[3];
  fk_euler_seq zyx = seq_of("zyx");
  fk_quat q1 = fk_quat_from_axis_angle(fk_vec3_make(0, 0, 1), ang[0]), q2, q3, q;
  fk_vec3 y1 = fk_quat_rotate(q1, fk_vec3_make(0, 1, 0)), x2, nose;
  fk_mat3 F2, F3, P;
  q2 = fk_quat_from_axis_angle(y1, ang[1]);
  F2 = fk_quat_to_mat3(fk_quat_mul(q2, q1));
  x2 = fk_mat3_col(F2, 0);
  nose = fk_vec3_make(-cos(20 * DEG), 0, sin(20 * DEG));
  CHECK_NEAR(fk_vec3_dist(x2, nose), 0, 4 * EPS);
  CHECK_NEAR(fk_vec3_dist(y1, fk_vec3_make(0, -1, 0)), 0, 2 * EPS);
  q3 = fk_quat_from_axis_angle(x2, ang[2]);
  q = fk_quat_mul(q3, fk_quat_mul(q2, q1));
  F3 = fk_quat_to_mat3(q);
  CHECK_NEAR(mdiff(fk_euler_to_mat3(zyx, FK_EULER_MOVING, ang), F3), 0, 16 * EPS);
  CHECK_NEAR(fabs(fk_quat_dot(fk_euler_to_quat(zyx, FK_EULER_MOVING, ang), q)), 1, 4 * EPS);
  CHECK_NEAR(fk_vec3_dist(fk_mat3_col(F3, 0), nose), 0, 8 * EPS); /* roll keeps the nose */
  /* closed form of F3 = R_z(180) R_y(-20) R_x(-30): with c = cos 20,
   * s = sin 20, C = cos 30, S = sin 30, R_y(-20) = [c 0 -s; 0 1 0; s 0 c]
   * and R_x(-30) = [1 0 0; 0 C S; 0 -S C], so
   *   R_y(-20) R_x(-30) = [ c   s S  -s C ]
   *                       [ 0   C     S   ]     and R_z(180) = diag(-1, -1, 1)
   *                       [ s  -c S   c C ]     negates rows 0 and 1. */
  {
    double c = cos(20 * DEG), s = sin(20 * DEG), C = cos(30 * DEG), S = 0.5;
    fk_mat3 W = fk_mat3_from_rows(fk_vec3_make(-c, -s * S, s * C), fk_vec3_make(0, -C, -S),
                                  fk_vec3_make(s, -c * S, c * C));
    CHECK_NEAR(mdiff(F3, W), 0, 16 * EPS);
  }
  /* the decomposition gives the angles back (psi = 180 is in (-pi, pi]) */
  CHECK(fk_euler_from_mat3(zyx, FK_EULER_MOVING, F3, out) == 0);
  CHECK_NEAR(out[0], PI, 16 * EPS);
  CHECK_NEAR(out[1], -20 * DEG, 16 * EPS);
  CHECK_NEAR(out[2], -30 * DEG, 16 * EPS);
  /* the chapter's displayed composition = the fixed-axes reading */
  P = fk_mat3_mul(fk_mat3_mul(ref_rot(0, ang[2]), ref_rot(1, ang[1])), ref_rot(2, ang[0]));
  CHECK_NEAR(mdiff(fk_euler_to_mat3(zyx, FK_EULER_FIXED, ang), P), 0, 16 * EPS);
  CHECK_NEAR(fk_vec3_dist(fk_mat3_mulv(fk_mat3_mul(ref_rot(1, ang[1]), ref_rot(2, ang[0])),
                                       fk_vec3_make(1, 0, 0)),
                          fk_vec3_make(-cos(20 * DEG), 0, -sin(20 * DEG))),
             0, 4 * EPS);
  /* and fixed "zyx" with (psi, theta, phi) = moving "xyz" with (phi, theta, psi) */
  {
    double rev[3] = {ang[2], ang[1], ang[0]};
    CHECK_NEAR(mdiff(fk_euler_to_mat3(seq_of("xyz"), FK_EULER_MOVING, rev), P), 0, 16 * EPS);
  }
  /* climbing vertically (theta = -90): lock, the heading is lost */
  ang[1] = -90 * DEG;
  CHECK(fk_euler_from_mat3(zyx, FK_EULER_MOVING, fk_euler_to_mat3(zyx, FK_EULER_MOVING, ang),
                           out) == 1);
  CHECK(out[2] == 0);
  CHECK(fk_euler_jacobian_rank(zyx, FK_EULER_MOVING, ang, NULL) == 2);
}

/* Theorem 23.17 (i), (ii): factors in the right circles (exact zeros),
 * unit, product = q/|q| including the sign. */
static void test_theorem_23_17(void) {
  int n, i;
  for (n = 0; n < 5000; n++) {
    fk_quat q = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                             fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
    fk_quat f[3], p[3], u;
    if (n == 0) q = fk_quat_make(0, 0, 3, 0);          /* j: theta = pi, no lock */
    if (n == 1) q = fk_quat_make(1, 0, 1, 0);          /* theta = pi/2: lock */
    if (n == 2) q = fk_quat_make(-2, 0, 0, 0);         /* -1 */
    (void)fk_quat_unit(q, &u);
    CHECK(fk_euler_factor_kji(q, f) >= 0);
    CHECK(f[0].c == 0 && f[0].d == 0 && f[1].b == 0 && f[1].d == 0 && f[2].b == 0 &&
          f[2].c == 0);
    for (i = 0; i < 3; i++) CHECK_NEAR(fk_quat_norm(f[i]), 1, 4 * EPS);
    CHECK_NEAR(qdiff(fk_quat_mul(fk_quat_mul(f[2], f[1]), f[0]), u), 0, 16 * EPS);
    CHECK(fk_euler_factor_iji(q, p) >= 0);
    CHECK(p[0].c == 0 && p[0].d == 0 && p[1].b == 0 && p[1].d == 0 && p[2].c == 0 &&
          p[2].d == 0);
    for (i = 0; i < 3; i++) CHECK_NEAR(fk_quat_norm(p[i]), 1, 4 * EPS);
    CHECK_NEAR(qdiff(fk_quat_mul(fk_quat_mul(p[2], p[1]), p[0]), u), 0, 16 * EPS);
  }
  {
    fk_quat f[3];
    CHECK(fk_euler_factor_kji(fk_quat_make(1, 0, 1, 0), f) == 1);
    CHECK(fk_euler_factor_kji(fk_quat_make(0, 0, 0, 0), f) == -1 && isnan(f[0].a));
    CHECK(fk_euler_factor_iji(fk_quat_make(NAN, 0, 0, 0), f) == -1 && isnan(f[2].d));
  }
}

/* Exercise 8: q1 q2 with q1 in U_i, q2 in U_j has ad - bc = 0 and is
 * recovered; a q with ad - bc != 0 is not such a product. */
static void test_exercise_8(void) {
  int n;
  fk_quat f[2];
  for (n = 0; n < 5000; n++) {
    double x = fk_rng_uniform(-PI, PI), y = fk_rng_uniform(-PI, PI);
    fk_quat q1 = fk_quat_make(cos(x), sin(x), 0, 0), q2 = fk_quat_make(cos(y), 0, sin(y), 0);
    fk_quat q = fk_quat_mul(q1, q2), r;
    double defect = fk_euler_factor_ij(fk_quat_scale(q, 2.5), f);
    CHECK_NEAR(defect, 0, 4 * EPS);
    CHECK(f[0].c == 0 && f[0].d == 0 && f[1].b == 0 && f[1].d == 0);
    CHECK_NEAR(fk_quat_norm(f[0]), 1, 4 * EPS);
    CHECK_NEAR(fk_quat_norm(f[1]), 1, 4 * EPS);
    CHECK_NEAR(qdiff(fk_quat_mul(f[0], f[1]), q), 0, 8 * EPS);
    /* a general q: the defect is ad - bc of q/|q|, and when it is not 0
     * the best product of the form q1 q2 stays away from q */
    r = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                     fk_rng_uniform(-1, 1));
    defect = fk_euler_factor_ij(r, f);
    {
      double n2 = fk_quat_norm2(r);
      fk_quat u;
      CHECK_NEAR(defect, (r.a * r.d - r.b * r.c) / n2, 8 * EPS);
      (void)fk_quat_unit(r, &u);
      /* D(q) = ad - bc has gradient (d, -c, -b, a), of length |q| <= 1 on
       * the unit ball, so |D(u) - D(p)| <= |u - p|: every p = q1 q2 (D = 0)
       * is at distance >= |D(u)| from u, in particular ours. */
      if (fabs(defect) > 1e-3)
        CHECK(fk_quat_norm(fk_quat_sub(fk_quat_mul(f[0], f[1]), u)) >= 0.999 * fabs(defect));
    }
  }
  CHECK_NEAR(fk_euler_factor_ij(fk_quat_make(1, 0, 0, 1), NULL), 0.5, EPS); /* (1+k)/sqrt2 */
  CHECK(fk_euler_factor_ij(fk_quat_make(1, 1, 1, 1), f) == 0);             /* ad = bc */
  CHECK_NEAR(qdiff(fk_quat_mul(f[0], f[1]), fk_quat_make(0.5, 0.5, 0.5, 0.5)), 0, 4 * EPS);
  CHECK(fk_euler_factor_ij(fk_quat_make(0, 0, 0, -1), f) == 0); /* -k = (-i) j */
  CHECK_NEAR(qdiff(fk_quat_mul(f[0], f[1]), fk_quat_make(0, 0, 0, -1)), 0, 4 * EPS);
  CHECK(isnan(fk_euler_factor_ij(fk_quat_make(0, 0, 0, 0), f)) && isnan(f[1].a));
}

/* Lemma 23.18: the residual returned is small and is the true residual
 * (recomputed here from (23.42)); v = 0 gives a = b = c = 0 (i j k = -1). */
static void test_lemma_23_18(void) {
  int n;
  double abc[3], res, worst = 0;
  for (n = 0; n < 3000; n++) {
    double scale = n < 1000 ? 1 : n < 2000 ? 100 : 1e-3;
    fk_vec3 v = fk_vec3_make(fk_rng_uniform(-scale, scale), fk_rng_uniform(-scale, scale),
                             fk_rng_uniform(-scale, scale));
    double a, b, c, e, vn = fk_vec3_norm(v), tol = 64 * EPS * (1 + vn * vn);
    res = fk_euler_solve_im_ijk(v, abc);
    a = abc[0];
    b = abc[1];
    c = abc[2];
    e = fmax(fabs(a + b * c - v.x), fmax(fabs(-b + a * c - v.y), fabs(c + a * b - v.z)));
    CHECK_NEAR(res, 0, tol);
    CHECK_NEAR(e, 0, tol);
    CHECK_NEAR(res, e, 8 * EPS * (1 + vn * vn)); /* the estimate is the error */
    if (res / (1 + vn * vn) > worst) worst = res / (1 + vn * vn);
  }
  printf("Lemma 23.18: worst residual / (1 + |v|^2) %.3g\n", worst);
  res = fk_euler_solve_im_ijk(fk_vec3_make(0, 0, 0), abc);
  CHECK(res == 0 && abc[0] == 0 && abc[1] == 0 && abc[2] == 0);
  res = fk_euler_solve_im_ijk(fk_vec3_make(1, 2, 3), abc);
  CHECK_NEAR(res, 0, 64 * EPS * 15);
  CHECK(isnan(fk_euler_solve_im_ijk(fk_vec3_make(NAN, 0, 0), abc)) && isnan(abc[0]));
  CHECK(isnan(fk_euler_solve_im_ijk(fk_vec3_make(1e60, 0, 0), abc)));
}

/* The Jacobian of sigma: rank 3 at generic angles, 2 at lock, with
 * det(J^T J) = 8 cos^2 beta (Tait-Bryan) / 8 sin^2 beta (proper) checked
 * against the computed singular values (that is the error estimate: the
 * differences are accurate to ~3e-11). */
static void test_jacobian(void) {
  int s, fr, n;
  double sv[3];
  double zyx_generic[3] = {0.3, 0.4, -1.2}, zyx_lock[3] = {0.3, PI / 2, -1.2};
  CHECK(fk_euler_jacobian_rank(seq_of("zyx"), FK_EULER_MOVING, zyx_generic, sv) == 3);
  CHECK(fk_euler_jacobian_rank(seq_of("zyx"), FK_EULER_MOVING, zyx_lock, sv) == 2);
  CHECK(sv[2] < 1e-9 && sv[1] > 0.5);
  for (s = 0; s < 12; s++)
    for (fr = 0; fr < 2; fr++)
      for (n = 0; n < 50; n++) {
        fk_euler_seq q = seq_of(all_seqs[s]);
        int proper = fk_euler_seq_symmetric(q);
        double ang[3] = {fk_rng_uniform(-PI, PI), fk_rng_uniform(-PI, PI),
                         fk_rng_uniform(-PI, PI)};
        double w = proper ? sin(ang[1]) : cos(ang[1]);
        int rank = fk_euler_jacobian_rank(q, (fk_euler_frame)fr, ang, sv);
        CHECK(sv[0] >= sqrt(2) - 1e-9 && sv[0] <= sqrt(6) + 1e-9);
        CHECK(sv[0] >= sv[1] && sv[1] >= sv[2]);
        CHECK_NEAR(sv[0] * sv[0] * sv[1] * sv[1] * sv[2] * sv[2], 8 * w * w, 1e-9);
        if (fabs(w) > 1e-3) CHECK(rank == 3);
        ang[1] = proper ? (n % 2 ? PI : 0) : (n % 2 ? -PI / 2 : PI / 2);
        CHECK(fk_euler_jacobian_rank(q, (fk_euler_frame)fr, ang, sv) == 2);
        CHECK(sv[2] < 1e-9 && sv[1] > 0.5);
      }
  {
    fk_euler_seq bad = {{0, 0, 1}};
    CHECK(fk_euler_jacobian_rank(bad, FK_EULER_MOVING, zyx_generic, sv) == -1 && isnan(sv[0]));
  }
}

/* NaN in, NaN out; invalid sequence or frame. */
static void test_edges(void) {
  fk_euler_seq bad = {{2, 2, 0}}, zyx = seq_of("zyx");
  double ang[3] = {0.1, 0.2, 0.3}, out[3];
  fk_mat3 R = fk_mat3_identity();
  CHECK(isnan(fk_euler_to_mat3(bad, FK_EULER_MOVING, ang).m[0][0]));
  CHECK(isnan(fk_euler_to_quat(zyx, (fk_euler_frame)5, ang).a));
  CHECK(fk_euler_from_mat3(bad, FK_EULER_MOVING, R, out) == -1 && isnan(out[0]));
  R.m[1][1] = NAN;
  CHECK(fk_euler_from_mat3(zyx, FK_EULER_FIXED, R, out) == -1 && isnan(out[2]));
  CHECK(fk_euler_from_quat(zyx, FK_EULER_MOVING, fk_quat_make(0, 0, 0, 0), out) == -1);
  ang[1] = INFINITY;
  CHECK(isnan(fk_euler_to_mat3(zyx, FK_EULER_MOVING, ang).m[2][2]));
}

int main(void) {
  fk_rng_seed(0x5eed2317u);
  test_parse();
  test_forward();
  test_round_trip();
  test_gimbal_lock();
  test_aircraft();
  test_theorem_23_17();
  test_exercise_8();
  test_lemma_23_18();
  test_jacobian();
  test_edges();
  return fk_check_failures();
}
