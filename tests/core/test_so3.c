/* test_so3.c -- fk_so3_*: A[x] (23.10)-(23.11), Exercises 1, 4, 5,
 * Rodrigues (23.13) against the power series (23.8), Lemma 23.3 and
 * (23.9), Theorem 23.4, Corollary 23.14, (23.36) and the log round trips,
 * including |x| near and at pi. */
#include "frenetkit/so3.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON /* 2^-52, twice the unit roundoff */
#define PI 3.141592653589793238462643383279502884

static double mdiff(fk_mat3 A, fk_mat3 B) {
  return fk_mat3_max_abs(fk_mat3_sub(A, B));
}


static fk_vec3 rand_vec(double lo, double hi) {
  return fk_vec3_make(fk_rng_uniform(lo, hi), fk_rng_uniform(lo, hi),
                      fk_rng_uniform(lo, hi));
}

/* The power series (23.8) of A[x], summed in long double until the terms
 * no longer change the sum: the independent reference for (23.13). */
static fk_mat3 exp_series(fk_vec3 x, int *nterms) {
  long double A[3][3] = {{0, -(long double)x.z, x.y},
                         {x.z, 0, -(long double)x.x},
                         {-(long double)x.y, x.x, 0}};
  long double S[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  long double T[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, U[3][3], mx;
  fk_mat3 R;
  int i, j, k, n;
  for (n = 1; n < 400; n++) {
    mx = 0;
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) {
        U[i][j] = 0;
        for (k = 0; k < 3; k++) U[i][j] += T[i][k] * A[k][j];
        U[i][j] /= n;
      }
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) {
        T[i][j] = U[i][j];
        S[i][j] += T[i][j];
        if (fabsl(T[i][j]) > mx) mx = fabsl(T[i][j]);
      }
    if (mx == 0 || (n > 3 && mx < LDBL_EPSILON * LDBL_EPSILON)) break;
  }
  if (nterms) *nterms = n;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) R.m[i][j] = (double)S[i][j];
  return R;
}

/* Tolerance of fk_so3_exp against the series at l = |x|.
 * fk_so3_exp: a diagonal entry 1 - c2 (w_y^2 + w_z^2) has a term <= 2
 *   carrying ~6.5 u (c2 from sin, a division, a square; the sum of two
 *   squares; the product) plus the subtraction: <= 14 u = 7 eps; an
 *   off-diagonal c2 w_x w_y +- c1 w_z has two terms <= 1 with ~5.5 u and
 *   ~2.5 u: <= 4.5 eps. So 8 eps.
 * The series in long double (unit roundoff LDBL_EPSILON/2): the k-th term
 *   l^k/k! A-hat^k carries ~3k rounding errors, the summation ~N more, for
 *   a total <= (3 l + N) LDBL_EPSILON e^l with N <= 60 terms. On x86-64
 *   long double this is ~1e-17 at l = pi; where long double is double it
 *   dominates (e^pi ~ 23), and the tolerance grows with it, honestly. */
static double exp_tol(double l) {
  return 8 * EPS + (3 * l + 60) * (double)LDBL_EPSILON * exp(l);
}

static void test_skew(void) {
  fk_vec3 x = fk_vec3_make(1, 2, 3), w = fk_vec3_make(-4, 5, 0.5), c, y;
  fk_mat3 A = fk_so3_skew(x);
  int n;
  /* (23.10) */
  CHECK(A.m[0][0] == 0 && A.m[0][1] == -3 && A.m[0][2] == 2);
  CHECK(A.m[1][0] == 3 && A.m[1][1] == 0 && A.m[1][2] == -1);
  CHECK(A.m[2][0] == -2 && A.m[2][1] == 1 && A.m[2][2] == 0);
  /* (23.11) exactly for these integers */
  c = fk_mat3_mulv(A, w);
  y = fk_vec3_cross(x, w);
  CHECK(c.x == y.x && c.y == y.y && c.z == y.z);
  y = fk_so3_unskew(A);
  CHECK(y.x == 1 && y.y == 2 && y.z == 3);
  /* the symmetric part is ignored */
  y = fk_so3_unskew(fk_mat3_add(A, fk_mat3_outer(x, x)));
  CHECK(y.x == 1 && y.y == 2 && y.z == 3);
  for (n = 0; n < 10000; n++) {
    fk_vec3 a = rand_vec(-2, 2), b = rand_vec(-2, 2);
    fk_mat3 X = fk_so3_skew(a), Y = fk_so3_skew(b), X2, X3, L;
    double na = fk_vec3_norm(a), nb = fk_vec3_norm(b);
    y = fk_so3_unskew(X);
    CHECK(y.x == a.x && y.y == a.y && y.z == a.z);
    /* (23.11): A[a] b and a x b use the same two products per component
     * (plus an exact 0 term); allow the cross product's eps |a||b|. */
    CHECK_NEAR(fk_vec3_dist(fk_mat3_mulv(X, b), fk_vec3_cross(a, b)), 0.0,
               EPS * na * nb);
    /* Exercise 1(b): A^2 = x x^T - |x|^2 I. Entries of X X are 2-product
     * sums (error <= eps |x|^2), the right side has |x|^2 to 2 eps and
     * one subtraction: 4 eps |x|^2. */
    X2 = fk_mat3_mul(X, X);
    L = fk_mat3_sub(fk_mat3_outer(a, a),
                    fk_mat3_scale(fk_mat3_identity(), fk_vec3_dot(a, a)));
    CHECK_NEAR(mdiff(X2, L), 0.0, 4 * EPS * na * na);
    /* Exercise 1(a): A^3 = -|x|^2 A. X^3 = X2 X: X2's error (eps |x|^2
     * per entry, a row of it <= sqrt(3) eps |x|^2) times a column of X
     * (<= |x|) plus the 2-product rounding: <= 3 eps |x|^3; the right side
     * 2 eps |x|^3: 6 eps |x|^3. */
    X3 = fk_mat3_mul(X2, X);
    CHECK_NEAR(mdiff(X3, fk_mat3_scale(X, -fk_vec3_dot(a, a))), 0.0,
               6 * EPS * na * na * na);
    /* Exercise 5: XY - YX = A[x cross y]. Each entry of XY, YX is a sum
     * of <= 2 products (eps |x||y|), the difference adds 0.5 eps, the
     * cross product eps |x||y|: 4 eps |x||y|. */
    L = fk_mat3_sub(fk_mat3_mul(X, Y), fk_mat3_mul(Y, X));
    CHECK_NEAR(mdiff(L, fk_so3_skew(fk_vec3_cross(a, b))), 0.0,
               4 * EPS * na * nb);
  }
}

static void test_sinc(void) {
  int n;
  double t;
  CHECK(fk_so3_sinc(0.0) == 1);
  CHECK(fk_so3_sinc(-0.0) == 1);
  CHECK(fk_so3_sinc(1e-300) == 1);
  for (n = 0; n < 10000; n++) {
    /* log-uniform in [1e-8, 10], and densely around the series switch */
    if (n % 2) t = pow(10.0, fk_rng_uniform(-8, 1));
    else t = 1e-3 * (1 + fk_rng_uniform(-1e-3, 1e-3));
    /* sin is < 1 ulp in libm, t exact, one division: 1.5 ulp <= 2 eps
     * relative, also for the series (see so3.c); the long double
     * reference adds LDBL_EPSILON. */
    CHECK_REL(fk_so3_sinc(t), (double)(sinl((long double)t) / t),
              2 * EPS + 2 * (double)LDBL_EPSILON);
    CHECK(fk_so3_sinc(-t) == fk_so3_sinc(t));
  }
}

/* (23.13) against (23.8). */
static void test_exp_series(void) {
  int n, nt;
  double worst = 0, worst_rel = 0;
  fk_vec3 x;
  fk_mat3 R, S;
  /* x = 0: exp 0 = I exactly */
  R = fk_so3_exp(fk_vec3_make(0, 0, 0));
  CHECK(mdiff(R, fk_mat3_identity()) == 0);
  /* |x| = 1e-300: I + A[x] to the last bit (A^2 ~ 1e-600 underflows),
   * which is also what the long double series rounds to. */
  x = fk_vec3_make(6e-301, -8e-301, 0);
  R = fk_so3_exp(x);
  CHECK(mdiff(R, fk_mat3_add(fk_mat3_identity(), fk_so3_skew(x))) == 0);
  S = exp_series(x, NULL);
  CHECK(mdiff(R, S) == 0);
  /* |x| = 1e-8: entries exact to 8 eps absolute, and the skew part (the
   * first-order term, ~1e-8) to 4 eps relative: c1 x has ~3 u and the
   * unskew subtraction of two entries whose c2 terms cancel exactly adds
   * ~1 u; plus the series error. */
  x = fk_vec3_make(6e-9, 0, -8e-9);
  R = fk_so3_exp(x);
  S = exp_series(x, NULL);
  CHECK_NEAR(mdiff(R, S), 0.0, exp_tol(1e-8));
  CHECK_NEAR(fk_vec3_dist(fk_so3_unskew(R), fk_so3_unskew(S)), 0.0,
             4 * EPS * 1e-8);
  for (n = 0; n < 20000; n++) {
    double l, d, dr;
    if (n % 10 == 0) l = fk_rng_uniform(PI, 5.0); /* beyond pi, still valid */
    else l = pow(10.0, fk_rng_uniform(-10, log10(PI)));
    x = fk_vec3_scale(fk_rng_unit_vec(), l);
    l = fk_vec3_norm(x);
    R = fk_so3_exp(x);
    S = exp_series(x, &nt);
    CHECK(nt < 60); /* the term count assumed in exp_tol */
    d = mdiff(R, S);
    CHECK_NEAR(d, 0.0, exp_tol(l));
    if (l <= PI && d > worst) worst = d;
    /* skew part relative to |x| (matters for small |x|): 4 eps |x| plus
     * the series error */
    dr = fk_vec3_dist(fk_so3_unskew(R), fk_so3_unskew(S));
    CHECK_NEAR(dr, 0.0, 4 * EPS * l + exp_tol(l) - 8 * EPS);
    if (l <= PI && dr / l > worst_rel) worst_rel = dr / l;
  }
  printf("so3: exp (23.13) vs series (23.8), |x| <= pi: worst entry error %.3g "
         "(%.2f eps), worst skew-part error / |x| %.3g\n",
         worst, worst / EPS, worst_rel);
}

/* Lemma 23.3, (23.9), Theorem 23.4, (23.4), Corollary 23.14, (23.36). */
/* With exp's entry errors E <= 8 eps (see exp_tol): R^T R - I has the
 * first-order part R^T E + E^T R, entries <= 2 |col| |E col| <=
 * 2 sqrt(3) 8 eps ~ 28 eps, plus 2 eps of evaluation: 32 eps. det - 1 is
 * ~ tr(adj(R) E) <= |R|_F |E|_F = sqrt(3) * 3 * 8 eps ~ 42 eps plus the
 * evaluation (<= 26 eps, mat3.h): 72 eps. These are worst cases with all
 * errors aligned; the measured values are printed (~10 eps near pi, where
 * the A^2 coefficient is ~2). */
#define ORTH_TOL (32 * EPS)
#define DET_TOL (72 * EPS)
/* R[q] from an independently built (23.34) vs exp: exp has 8 eps, the
 * quaternion ~2 eps per component (|dq| <= 4 eps) moved by dR/dq <= 4:
 * 16 eps, plus 2.5 eps of (23.32): ~27 eps; 32 eps. */
#define COR_TOL (32 * EPS)
static void test_exp_properties(void) {
  int n;
  double worst_res = 0;
  for (n = 0; n < 10000; n++) {
    double l = fk_rng_uniform(0, PI), lx, res;
    fk_vec3 u = fk_rng_unit_vec(), x = fk_vec3_scale(u, l), y;
    fk_mat3 R = fk_so3_exp(x), Q;
    fk_quat q, qe;
    lx = sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
    res = fk_so3_residual(R);
    CHECK_NEAR(fk_mat3_orth_residual(R), 0.0, ORTH_TOL);
    /* (23.9): det exp A = exp tr A = exp 0 = 1 */
    CHECK_NEAR(fk_mat3_det(R), exp(fk_mat3_trace(fk_so3_skew(x))), DET_TOL);
    if (res > worst_res) worst_res = res;
    /* Theorem 23.4(ii): axis x fixed (R x error ~ (8 sqrt3 + 1.5) eps |x|),
     * angle from (23.6) (three entries and two additions: 26 eps; cos: 1) */
    CHECK_NEAR(fk_vec3_dist(fk_mat3_mulv(R, x), x), 0.0, 16 * EPS * l);
    CHECK_NEAR(fk_mat3_trace(R), 1 + 2 * cos(lx), 28 * EPS);
    /* Corollary 23.14 with (23.34) built here */
    q = fk_quat_from_parts(cos(lx / 2), fk_vec3_scale(x, sin(lx / 2) / lx));
    if (lx > 0) CHECK_NEAR(mdiff(fk_quat_to_mat3(q), R), 0.0, COR_TOL);
    /* (23.36): exp_quat; components 2 eps each side -> 4 eps */
    qe = fk_so3_exp_quat(x);
    if (lx > 0) {
      CHECK_NEAR(fabs(qe.a - q.a), 0.0, 4 * EPS);
      CHECK_NEAR(fk_vec3_dist(fk_quat_im(qe), fk_quat_im(q)), 0.0, 4 * EPS);
    }
    CHECK_NEAR(mdiff(fk_quat_to_mat3(qe), R), 0.0, COR_TOL);
    /* and from_axis_angle (23.38) with the same angle */
    Q = fk_quat_to_mat3(fk_quat_from_axis_angle(u, l));
    CHECK_NEAR(mdiff(Q, R), 0.0, COR_TOL);
    /* (23.4): exp(l e3) = R_l; entries cos, sin: exp's 8 eps + 1 ulp */
    R = fk_so3_exp(fk_vec3_make(0, 0, l));
    CHECK_NEAR(R.m[0][0], cos(l), 8 * EPS);
    CHECK_NEAR(R.m[0][1], -sin(l), 8 * EPS);
    CHECK_NEAR(R.m[1][0], sin(l), 8 * EPS);
    CHECK_NEAR(R.m[1][1], cos(l), 8 * EPS);
    CHECK(R.m[2][2] == 1 && R.m[0][2] == 0 && R.m[2][0] == 0);
    /* Exercise 4: P - P^T = A[2 sin(l) u], i.e. unskew(P) = sin(l) u;
     * two entries with 8 eps each, halved: 8 eps */
    R = fk_so3_exp(x);
    y = fk_so3_unskew(R);
    CHECK_NEAR(fk_vec3_dist(y, fk_vec3_scale(u, sin(l))), 0.0, 8 * EPS);
  }
  printf("so3: worst fk_so3_residual(exp x) = %.3g\n", worst_res);
}

/* |x| > pi is still the rotation by |x|: exp(l u) = exp((l - 2 pi) u).
 * Rounding of l - 2 pi (2 pi rounded: ~1 ulp of 2 pi = 4 eps absolute)
 * moves the rotation by that angle: 4 eps; each exp 8 eps: 20 eps; the
 * form switch is irrelevant. For l = 1e200 we compare with (23.38) at the
 * same double l (sin and cos reduce the argument exactly): 32 eps as
 * COR_TOL, plus the residual. */
static void test_exp_large(void) {
  int n;
  fk_mat3 R, S;
  for (n = 0; n < 2000; n++) {
    double l = fk_rng_uniform(PI, 3 * PI);
    fk_vec3 u = fk_rng_unit_vec(), y;
    R = fk_so3_exp(fk_vec3_scale(u, l));
    S = fk_so3_exp(fk_vec3_scale(u, l - 2 * PI));
    CHECK_NEAR(mdiff(R, S), 0.0, 20 * EPS);
    /* and its log is the equivalent vector (l - 2 pi) u, |.| < pi, or the
     * canonical (l' u) near l = 2 pi +- pi boundaries excluded here */
    if (fabs(l - 2 * PI) < PI - 1e-6) {
      y = fk_so3_log(R);
      CHECK_NEAR(fk_vec3_dist(y, fk_vec3_scale(u, l - 2 * PI)), 0.0,
                 1e-14 * PI);
    }
  }
  {
    fk_vec3 u = fk_vec3_make(0.6, 0, 0.8);
    R = fk_so3_exp(fk_vec3_scale(u, 1e200));
    S = fk_quat_to_mat3(fk_quat_from_axis_angle(u, 1e200));
    CHECK_NEAR(mdiff(R, S), 0.0, COR_TOL);
    CHECK_NEAR(fk_so3_residual(R), 0.0, DET_TOL);
    R = fk_so3_exp(fk_vec3_make(INFINITY, 0, 0));
    CHECK(isnan(R.m[0][0]) && isnan(R.m[2][1]));
    R = fk_so3_exp(fk_vec3_make(0, NAN, 0));
    CHECK(isnan(R.m[1][1]));
    CHECK(isnan(fk_so3_exp_quat(fk_vec3_make(NAN, 0, 0)).a));
  }
  /* Definition 23.16(i): exp(pi u) = exp(-pi u), the closed diameter */
  {
    fk_vec3 u = fk_rng_unit_vec();
    CHECK_NEAR(mdiff(fk_so3_exp(fk_vec3_scale(u, PI)),
                     fk_so3_exp(fk_vec3_scale(u, -PI))), 0.0, 16 * EPS);
  }
}

/* Rotation vector from a quaternion: Corollary 23.14 backwards.
 * exp_quat has ~2-3 u per component (relative to |x| for the imaginary
 * part); to_rotvec adds |v| (1.5 eps), atan2 (1 ulp), the unit (2 eps),
 * the scaling: <= 6 eps relative; 8 eps. */
#define ROTVEC_TOL (8 * EPS)
static void test_to_rotvec(void) {
  int n;
  fk_vec3 y;
  for (n = 0; n < 10000; n++) {
    double l = n % 2 ? fk_rng_uniform(0, PI - 1e-6)
                     : pow(10.0, fk_rng_uniform(-300, 0));
    fk_vec3 x = fk_vec3_scale(fk_rng_unit_vec(), l);
    fk_quat q = fk_so3_exp_quat(x);
    l = fk_vec3_norm(x);
    CHECK_NEAR(fk_vec3_dist(fk_quat_to_rotvec(q), x), 0.0, ROTVEC_TOL * l);
    /* -q (a < 0) and non-unit multiples give the same vector: the scaling
     * by -3 adds one rounding per component */
    CHECK_NEAR(fk_vec3_dist(fk_quat_to_rotvec(fk_quat_scale(q, -3)), x), 0.0,
               (ROTVEC_TOL + 2 * EPS) * l);
  }
  y = fk_quat_to_rotvec(fk_quat_make(-1, 0, 0, 0));
  CHECK(y.x == 0 && y.y == 0 && y.z == 0);
  y = fk_quat_to_rotvec(fk_quat_make(0, 0, 0, 0));
  CHECK(isnan(y.x) && isnan(y.y) && isnan(y.z));
  y = fk_quat_to_rotvec(fk_quat_make(1, INFINITY, 0, 0));
  CHECK(isnan(y.x));
  /* a = 0: |x| = pi, canonical sign (first nonzero component > 0) */
  y = fk_quat_to_rotvec(fk_quat_make(0, -1, 0, 0));
  CHECK(y.x == PI && y.y == 0 && y.z == 0);
  y = fk_quat_to_rotvec(fk_quat_make(-0.0, 0, -2, 0));
  CHECK(y.x == 0 && y.y == PI && y.z == 0);
  y = fk_quat_to_rotvec(fk_quat_make(0, 0, 3, -4));
  CHECK_NEAR(y.y, 0.6 * PI, 2 * EPS * PI);
  CHECK_NEAR(y.z, -0.8 * PI, 2 * EPS * PI);
  y = fk_quat_to_rotvec(fk_quat_make(0, 0, -3, 4));
  CHECK(y.y > 0 && y.z < 0);
  /* tiny imaginary part: the angle 2 atan2(1e-160, 1) = 2e-160, which
   * 2 arccos would lose entirely */
  y = fk_quat_to_rotvec(fk_quat_make(1, 0, 1e-160, 0));
  CHECK_REL(y.y, 2e-160, 2 * EPS);
}

/* The log round trips.
 * LOG_TOL (x -> exp -> log, relative to |x|): exp's entries carry <= 8 eps
 * (and for small |x| the skew part, from which log reads x, carries
 * <= 4 eps |x|, see test_exp_series); Shepperd adds ~4 eps per component
 * and to_rotvec ~6 eps relative. The differential of log at exp(x),
 * restricted to skew perturbations, has norm (l/2)/sin(l/2) <= pi/2
 * (the worst at l = pi), and perturbations along R's symmetric part do not
 * enter to first order. So |dx| <= pi/2 * 8 eps + 4 + 6 eps ~ 23 eps
 * absolute for |x| ~ 1..pi and ~ 14 eps |x| for small |x|. We test
 * |log(exp x) - x| <= 1e-14 max(|x|, 1e-300) (45 eps relative, the module's
 * promise) and print the worst.
 * MATRIX (R -> log -> exp): as MTOL in test_quat, plus exp's 8 eps: 1e-14. */
#define LOG_TOL 1e-14
#define MATRIX_TOL 1e-14
static double log_err(fk_vec3 x, double *rel) {
  fk_vec3 y = fk_so3_log(fk_so3_exp(x));
  double d = fk_vec3_dist(y, x), l = fk_vec3_norm(x);
  *rel = d / (l > 1e-300 ? l : 1e-300);
  return d;
}

static void test_log(void) {
  int n, k;
  double worst_rel = 0, worst_pi = 0, worst_m = 0, rel;
  const double deltas[] = {1e-9, 1e-10, 1e-12, 1e-13};
  fk_vec3 y;
  fk_mat3 P;
  for (n = 0; n < 100000; n++) {
    double l = n % 2 ? fk_rng_uniform(0, PI)
                     : pow(10.0, fk_rng_uniform(-300, log10(PI)));
    fk_vec3 x = fk_vec3_scale(fk_rng_unit_vec(), l);
    (void)log_err(x, &rel);
    CHECK_NEAR(rel, 0.0, LOG_TOL);
    if (rel > worst_rel) worst_rel = rel;
  }
  /* angle within 1e-9 of pi: a = sin(delta/2) >= 5e-14, far above its
   * rounding error (~1e-15), so log returns x itself, not -x */
  for (n = 0; n < 4000; n++) {
    fk_vec3 x;
    k = n % 4;
    x = fk_vec3_scale(fk_rng_unit_vec(), PI - deltas[k] * fk_rng_uniform(1, 2));
    (void)log_err(x, &rel);
    CHECK_NEAR(rel, 0.0, LOG_TOL);
    if (rel > worst_pi) worst_pi = rel;
  }
  /* |x| = pi (the double nearest pi): x and -x are the same rotation up
   * to rounding; accept either, and the result must lie in B3(pi) up to
   * the 2 eps of its unit vector */
  for (n = 0; n < 4000; n++) {
    fk_vec3 x = fk_vec3_scale(fk_rng_unit_vec(), PI);
    double d1, d2;
    y = fk_so3_log(fk_so3_exp(x));
    d1 = fk_vec3_dist(y, x);
    d2 = fk_vec3_dist(y, fk_vec3_neg(x));
    CHECK_NEAR(d1 < d2 ? d1 : d2, 0.0, LOG_TOL * PI);
    if ((d1 < d2 ? d1 : d2) / PI > worst_pi) worst_pi = (d1 < d2 ? d1 : d2) / PI;
    CHECK(fk_vec3_norm(y) <= PI * (1 + 2 * EPS));
  }
  /* exact rotations by 0 and pi */
  y = fk_so3_log(fk_mat3_identity());
  CHECK(y.x == 0 && y.y == 0 && y.z == 0);
  y = fk_so3_log(fk_mat3_diag(1, -1, -1));
  CHECK(y.x == PI && y.y == 0 && y.z == 0);
  y = fk_so3_log(fk_mat3_diag(-1, 1, -1));
  CHECK(y.x == 0 && y.y == PI && y.z == 0);
  y = fk_so3_log(fk_mat3_diag(-1, -1, 1));
  CHECK(y.x == 0 && y.y == 0 && y.z == PI);
  P = fk_mat3_from_rows(fk_vec3_make(0, -1, 0), fk_vec3_make(-1, 0, 0),
                        fk_vec3_make(0, 0, -1)); /* pi about (1,-1,0) */
  y = fk_so3_log(P);
  CHECK_NEAR(y.x, PI * sqrt(0.5), 3 * EPS * PI);
  CHECK_NEAR(y.y, -PI * sqrt(0.5), 3 * EPS * PI);
  CHECK(y.z == 0);
  y = fk_so3_log(fk_mat3_diag(1, NAN, 1));
  CHECK(isnan(y.x) && isnan(y.y) && isnan(y.z));
  /* R -> log -> exp on random rotations, including near pi */
  for (n = 0; n < 20000; n++) {
    fk_quat q = fk_quat_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                             fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1));
    fk_mat3 R, R2;
    double d;
    if (n % 3 == 0) q.a = fk_rng_uniform(-1e-9, 1e-9);
    if (fk_quat_norm(q) < 0.1) continue;
    R = fk_quat_to_mat3(q);
    R2 = fk_so3_exp(fk_so3_log(R));
    d = mdiff(R, R2);
    CHECK_NEAR(d, 0.0, MATRIX_TOL);
    if (d > worst_m) worst_m = d;
  }
  printf("so3: x -> exp -> log worst relative error %.3g (%.2f eps); "
         "|x| within 1e-9 of pi and = pi: %.3g (%.2f eps); "
         "R -> log -> exp worst %.3g (%.2f eps)\n",
         worst_rel, worst_rel / EPS, worst_pi, worst_pi / EPS, worst_m,
         worst_m / EPS);
}

static void test_residual(void) {
  fk_mat3 R = fk_mat3_identity();
  CHECK(fk_so3_residual(R) == 0);
  CHECK(fk_so3_residual(fk_mat3_diag(1, -1, -1)) == 0);
  CHECK(fk_so3_residual(fk_mat3_diag(-1, -1, -1)) == 2); /* det -1 */
  CHECK(fk_so3_residual(fk_mat3_diag(2, 2, 2)) == 7);    /* det 8 */
  R.m[0][1] = NAN;
  CHECK(isnan(fk_so3_residual(R)));
}

int main(void) {
  fk_rng_seed(2323u);
  test_skew();
  test_sinc();
  test_exp_series();
  test_exp_properties();
  test_exp_large();
  test_to_rotvec();
  test_log();
  test_residual();
  return fk_check_failures();
}
