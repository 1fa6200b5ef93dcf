/* test_quat.c -- fk_quat_*: Hamilton's rules, Lemmas 23.5 and 23.8,
 * Corollary 23.6, (23.21), (23.32) for unit and non-unit q, the
 * homomorphism (23.31), Theorem 23.11, Corollary 23.13 and the
 * matrix -> quaternion -> matrix round trip, including angle pi. */
#include "frenetkit/quat.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON /* 2^-52, twice the unit roundoff */
#define PI 3.141592653589793238462643383279502884

static fk_quat rand_quat(void) {
  double a = fk_rng_uniform(-1, 1), b = fk_rng_uniform(-1, 1);
  double c = fk_rng_uniform(-1, 1);
  return fk_quat_make(a, b, c, fk_rng_uniform(-1, 1));
}

static fk_quat rand_unit_quat(void) {
  fk_quat q;
  do q = rand_quat();
  while (!(fk_quat_norm(q) > 0.1)); /* keep the normalisation harmless */
  (void)fk_quat_unit(q, &q);
  return q;
}


static double qdiff(fk_quat p, fk_quat q) { /* max component difference */
  double d = fabs(p.a - q.a), t;
  t = fabs(p.b - q.b); if (t > d || isnan(t)) d = t;
  t = fabs(p.c - q.c); if (t > d || isnan(t)) d = t;
  t = fabs(p.d - q.d); if (t > d || isnan(t)) d = t;
  return d;
}

static double mdiff(fk_mat3 A, fk_mat3 B) {
  return fk_mat3_max_abs(fk_mat3_sub(A, B));
}

static int qeq(fk_quat p, double a, double b, double c, double d) {
  return p.a == a && p.b == b && p.c == c && p.d == d;
}

static int all_nan_q(fk_quat q) {
  return isnan(q.a) && isnan(q.b) && isnan(q.c) && isnan(q.d);
}

static int all_nan_m(fk_mat3 A) {
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      if (!isnan(A.m[i][j])) return 0;
  return 1;
}

/* Hamilton's i^2 = j^2 = k^2 = ijk = -1 and its consequences; exact. */
static void test_hamilton(void) {
  fk_quat one = fk_quat_make(1, 0, 0, 0), i = fk_quat_make(0, 1, 0, 0),
          j = fk_quat_make(0, 0, 1, 0), k = fk_quat_make(0, 0, 0, 1);
  CHECK(qeq(fk_quat_mul(i, i), -1, 0, 0, 0));
  CHECK(qeq(fk_quat_mul(j, j), -1, 0, 0, 0));
  CHECK(qeq(fk_quat_mul(k, k), -1, 0, 0, 0));
  CHECK(qeq(fk_quat_mul(fk_quat_mul(i, j), k), -1, 0, 0, 0));
  CHECK(qeq(fk_quat_mul(i, j), 0, 0, 0, 1));
  CHECK(qeq(fk_quat_mul(j, i), 0, 0, 0, -1));
  CHECK(qeq(fk_quat_mul(j, k), 0, 1, 0, 0));
  CHECK(qeq(fk_quat_mul(k, i), 0, 0, 1, 0));
  CHECK(qeq(fk_quat_mul(one, k), 0, 0, 0, 1));
  /* -i = j^2 i = j(ji) = -jk, the chapter's example */
  CHECK(qeq(fk_quat_mul(j, fk_quat_mul(j, i)), 0, -1, 0, 0));
  /* (1 + i + j + k)(3 - 4j) = 7 + 7i - j - k, from Section 23.2 */
  CHECK(qeq(fk_quat_mul(fk_quat_make(1, 1, 1, 1), fk_quat_make(3, 0, -4, 0)),
            7, 7, -1, -1));
  CHECK(qeq(fk_quat_from_parts(2, fk_vec3_make(3, 4, 5)), 2, 3, 4, 5));
  CHECK(fk_quat_re(fk_quat_make(2, 3, 4, 5)) == 2);
  CHECK(fk_quat_im(fk_quat_make(2, 3, 4, 5)).z == 5);
  CHECK(qeq(fk_quat_conj(fk_quat_make(2, 3, -4, 5)), 2, -3, 4, -5));
  CHECK(qeq(fk_quat_add(fk_quat_make(1, 2, 3, 4), fk_quat_make(4, 3, 2, 1)),
            5, 5, 5, 5));
  CHECK(qeq(fk_quat_sub(fk_quat_make(1, 2, 3, 4), fk_quat_make(4, 3, 2, 1)),
            -3, -1, 1, 3));
  CHECK(qeq(fk_quat_scale(fk_quat_make(1, 2, 3, 4), -2), -2, -4, -6, -8));
  CHECK(qeq(fk_quat_neg(fk_quat_make(1, -2, 3, 4)), -1, 2, -3, -4));
  CHECK(fk_quat_dot(fk_quat_make(1, 2, 3, 4), fk_quat_make(4, 3, 2, 1)) == 20);
  CHECK(fk_quat_norm2(fk_quat_make(1, 2, 2, 4)) == 25);
  CHECK(fk_quat_norm(fk_quat_make(1, 2, 2, 4)) == 5);
  /* power-of-two multiples of (1,2,2,4): exact, no overflow/underflow */
  CHECK(fk_quat_norm(fk_quat_make(0x1p1020, 0x2p1020, 0x2p1020, 0x4p1020)) ==
        0x5p1020);
  CHECK(fk_quat_norm(fk_quat_make(0x1p-1070, 0x2p-1070, 0x2p-1070,
                                  0x4p-1070)) == 0x5p-1070);
  CHECK(isnan(fk_quat_norm(fk_quat_make(0, NAN, 0, 0))));
  CHECK(isinf(fk_quat_norm(fk_quat_make(0, 0, -INFINITY, 0))));
}

/* Four-square identity (23.21): integer components < 2^12 make every
 * product and sum exact, so |q1 q2|^2 = |q1|^2 |q2|^2 holds exactly. */
static void test_four_squares(void) {
  int n;
  for (n = 0; n < 1000; n++) {
    fk_quat p = fk_quat_make(floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)));
    fk_quat q = fk_quat_make(floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)),
                             floor(fk_rng_uniform(-4096, 4096)));
    CHECK(fk_quat_norm2(fk_quat_mul(p, q)) ==
          fk_quat_norm2(p) * fk_quat_norm2(q));
  }
}

/* Each component of a product is a signed sum of 4 products pairing the
 * components of q1 with a permutation of those of q2, so its absolute
 * error is <= gamma_4 * sum|products| <= 4u |q1||q2| = 2 eps |q1||q2|
 * (Cauchy-Schwarz). Two evaluations of the same exact value therefore
 * differ by <= 4 eps |q1||q2|. */
#define PROD_TOL (4 * EPS)
static void test_lemmas(void) {
  int n;
  for (n = 0; n < 10000; n++) {
    fk_quat p = rand_quat(), q = rand_quat(), r = rand_quat(), pq, lhs, rhs;
    fk_vec3 v1 = fk_quat_im(p), v2 = fk_quat_im(q), im;
    double np = fk_quat_norm(p), nq = fk_quat_norm(q), nr = fk_quat_norm(r);
    pq = fk_quat_mul(p, q);
    /* Lemma 23.5 (23.17), evaluated independently with vector operations */
    im = fk_vec3_add(fk_vec3_add(fk_vec3_scale(v2, p.a), fk_vec3_scale(v1, q.a)),
                     fk_vec3_cross(v1, v2));
    CHECK_NEAR(pq.a, p.a * q.a - fk_vec3_dot(v1, v2), PROD_TOL * np * nq);
    CHECK_NEAR(pq.b, im.x, PROD_TOL * np * nq);
    CHECK_NEAR(pq.c, im.y, PROD_TOL * np * nq);
    CHECK_NEAR(pq.d, im.z, PROD_TOL * np * nq);
    /* (23.18): imaginary times imaginary = -v1.v2 + v1 x v2 */
    lhs = fk_quat_mul(fk_quat_from_parts(0, v1), fk_quat_from_parts(0, v2));
    CHECK_NEAR(lhs.a, -fk_vec3_dot(v1, v2), PROD_TOL * np * nq);
    CHECK_NEAR(lhs.d, fk_vec3_cross(v1, v2).z, PROD_TOL * np * nq);
    /* Corollary 23.6, associativity. Per component the first product has
     * error <= 2 eps|p||q|, i.e. <= 4 eps|p||q| in the 4-norm, which the
     * second product multiplies by |r|; the second product adds
     * 2 eps |pq||r|. Each side <= 6 eps |p||q||r|, the difference <= 12. */
    lhs = fk_quat_mul(pq, r);
    rhs = fk_quat_mul(p, fk_quat_mul(q, r));
    CHECK_NEAR(qdiff(lhs, rhs), 0.0, 12 * EPS * np * nq * nr);
    /* Lemma 23.8 (i): q conj(q) = |q|^2 (real). The imaginary parts are
     * sums of exactly cancelling products, the real part is the sum of
     * squares: allow the norm2 rounding 2.5 u ~ 2 eps |q|^2. */
    lhs = fk_quat_mul(q, fk_quat_conj(q));
    CHECK_NEAR(lhs.a, fk_quat_norm2(q), 2 * EPS * nq * nq);
    CHECK_NEAR(fk_vec3_norm(fk_quat_im(lhs)), 0.0, 2 * EPS * nq * nq);
    /* (ii) conj(q1 q2) = conj(q2) conj(q1): two products, PROD_TOL */
    CHECK_NEAR(qdiff(fk_quat_conj(pq),
                     fk_quat_mul(fk_quat_conj(q), fk_quat_conj(p))),
               0.0, PROD_TOL * np * nq);
    /* (iii) |q1 q2| = |q1||q2|: product error <= 4 eps |p||q| (4-norm),
     * three norms/products at ~1.5 eps each: 6 eps relative. */
    CHECK_REL(fk_quat_norm(pq), np * nq, 6 * EPS);
    /* The inverse: q q^-1 = 1. inv has <= 3 eps relative error per
     * component (|inv| = 1/|q|), i.e. <= 6 eps |q^-1| in the 4-norm; the
     * product multiplies by |q| and adds 2 eps: 8 eps. */
    lhs = fk_quat_mul(q, fk_quat_inv(q));
    CHECK_NEAR(qdiff(lhs, fk_quat_make(1, 0, 0, 0)), 0.0, 8 * EPS);
    lhs = fk_quat_mul(fk_quat_inv(q), q);
    CHECK_NEAR(qdiff(lhs, fk_quat_make(1, 0, 0, 0)), 0.0, 8 * EPS);
  }
}

static void test_inverse_edges(void) {
  fk_quat q = fk_quat_make(1, 2, 2, 4), r;
  CHECK(all_nan_q(fk_quat_inv(fk_quat_make(0, 0, 0, 0))));
  CHECK(all_nan_q(fk_quat_inv(fk_quat_make(-0.0, 0, -0.0, 0))));
  CHECK(all_nan_q(fk_quat_inv(fk_quat_make(INFINITY, 0, 0, 0))));
  CHECK(all_nan_q(fk_quat_inv(fk_quat_make(NAN, 0, 0, 0))));
  /* (1,2,2,4)^-1 = (1,-2,-2,-4)/25, to 3 eps relative per component */
  r = fk_quat_inv(q);
  CHECK_REL(r.a, 1.0 / 25, 3 * EPS);
  CHECK_REL(r.d, -4.0 / 25, 3 * EPS);
  /* no overflow at |q| = 5e-300 (|q|^2 would underflow to 0) nor at
   * |q| = 5e300 (|q|^2 = inf) */
  r = fk_quat_inv(fk_quat_scale(q, 1e-300));
  CHECK_REL(r.b, -2.0 / 25 * 1e300, 4 * EPS);
  r = fk_quat_inv(fk_quat_scale(q, 1e300));
  CHECK_REL(r.c, -2.0 / 25 * 1e-300, 4 * EPS);
  CHECK(fk_quat_unit(fk_quat_make(0, 0, 0, 0), &r) == 0);
  CHECK(qeq(r, 0, 0, 0, 0));
  CHECK(fk_quat_unit(fk_quat_make(0, 0, NAN, 0), &r) == 0);
  CHECK(fk_quat_unit(fk_quat_make(0x1p-1070, 0x2p-1070, 0x2p-1070, 0x4p-1070),
                     &r) == 1);
  CHECK(qeq(r, 0.2, 0.4, 0.4, 0.8));
}

static void test_canonical(void) {
  fk_quat q;
  CHECK(qeq(fk_quat_canonical(fk_quat_make(-1, 2, -3, 4)), 1, -2, 3, -4));
  CHECK(qeq(fk_quat_canonical(fk_quat_make(1, -2, -3, 4)), 1, -2, -3, 4));
  q = fk_quat_canonical(fk_quat_make(-0.0, -1, 2, 0));
  CHECK(qeq(q, 0, 1, -2, -0.0) && !signbit(q.a));
  CHECK(qeq(fk_quat_canonical(fk_quat_make(0, 0, -2, 5)), 0, 0, 2, -5));
  CHECK(qeq(fk_quat_canonical(fk_quat_make(0, 0, 0, -3)), 0, 0, 0, 3));
  CHECK(qeq(fk_quat_canonical(fk_quat_make(0, 0, 0, 0)), 0, 0, 0, 0));
}

/* Exact cases of (23.32), including non-unit q (the |q|^2 division). */
static void test_to_mat3_exact(void) {
  fk_mat3 R;
  /* q = 1 + i + j + k (|q|^2 = 4): rotation by 2 pi/3 about (1,1,1),
   * the cyclic permutation e1 -> e2 -> e3 -> e1; every step is exact. */
  R = fk_quat_to_mat3(fk_quat_make(1, 1, 1, 1));
  CHECK(R.m[0][0] == 0 && R.m[0][1] == 0 && R.m[0][2] == 1);
  CHECK(R.m[1][0] == 1 && R.m[1][1] == 0 && R.m[1][2] == 0);
  CHECK(R.m[2][0] == 0 && R.m[2][1] == 1 && R.m[2][2] == 0);
  R = fk_quat_to_mat3(fk_quat_make(3, 0, 0, 0));
  CHECK(mdiff(R, fk_mat3_identity()) == 0);
  R = fk_quat_to_mat3(fk_quat_make(0, 3, 0, 0)); /* pi about x */
  CHECK(mdiff(R, fk_mat3_diag(1, -1, -1)) == 0);
  R = fk_quat_to_mat3(fk_quat_make(0, 0, -7, 0)); /* pi about y */
  CHECK(mdiff(R, fk_mat3_diag(-1, 1, -1)) == 0);
  /* huge and tiny q: prescaling keeps this exact */
  R = fk_quat_to_mat3(fk_quat_make(0x1p1023, 0x1p1023, 0x1p1023, 0x1p1023));
  CHECK(R.m[0][2] == 1 && R.m[1][0] == 1 && R.m[2][1] == 1 && R.m[0][0] == 0);
  R = fk_quat_to_mat3(fk_quat_make(0x1p-1074, 0x1p-1074, 0x1p-1074,
                                   0x1p-1074));
  CHECK(R.m[0][2] == 1 && R.m[1][0] == 1 && R.m[2][1] == 1 && R.m[0][0] == 0);
  /* q = 0 and non-finite q have no rotation */
  CHECK(all_nan_m(fk_quat_to_mat3(fk_quat_make(0, 0, 0, 0))));
  CHECK(all_nan_m(fk_quat_to_mat3(fk_quat_make(1, NAN, 0, 0))));
  CHECK(all_nan_m(fk_quat_to_mat3(fk_quat_make(1, 0, INFINITY, 0))));
  {
    fk_vec3 w = fk_quat_rotate(fk_quat_make(0, 0, 0, 0), fk_vec3_make(1, 0, 0));
    CHECK(isnan(w.x) && isnan(w.y) && isnan(w.z));
  }
}

/* Tolerances for R[q] (derivations):
 * ENTRY: an entry of (23.32)/|q|^2 is a 4-term (or 2-product) numerator
 *   of size <= |q|^2 with error <= 3.5 u |q|^2, and a division (u): <= 5 u
 *   = 2.5 eps. We use 3 eps for entry-vs-closed-form comparisons.
 * ORTH: R^T R - I with R = exact + E, |E_ij| <= 2.5 eps: the first-order
 *   term R^T E + E^T R has entries <= 2 |col| |E col| <= 2 sqrt(3) 2.5 eps
 *   ~ 8.7 eps; the 3-term dot products add 1.5 eps and the -1 0.5 eps:
 *   ~ 11 eps; 12 eps.
 * DET: det(exact + E) - 1 ~ tr(adj(R) E) <= |R|_F |E|_F = sqrt(3) * 3 *
 *   2.5 eps ~ 13 eps, plus the evaluation, <= 5 eps * 3^(3/2) ~ 26 eps in
 *   the worst case: 40 eps.
 * HOMO: R[pq] vs R[p]R[q]. |pq| has error <= 4 eps |p||q| (4-norm), and
 *   dR/dq has norm <= 4/|q|, so R[pq] is off by <= 16 eps + 2.5 eps; the
 *   product R[p]R[q] of matrices with entry errors 2.5 eps is off by
 *   <= 2 sqrt(3) 2.5 eps + 1.5 eps ~ 10 eps. Sum ~ 29 eps; 32 eps. */
#define ENTRY_TOL (3 * EPS)
#define ORTH_TOL (12 * EPS)
#define DET_TOL (40 * EPS)
#define HOMO_TOL (32 * EPS)
static void test_to_mat3_random(void) {
  int n;
  double worst_orth = 0, worst_det = 0, worst_homo = 0;
  for (n = 0; n < 10000; n++) {
    fk_quat p = rand_quat(), q = rand_quat(), u;
    double s = pow(10.0, fk_rng_uniform(-150, 150));
    fk_mat3 Rp = fk_quat_to_mat3(p), Rq = fk_quat_to_mat3(q), Ru;
    fk_vec3 w = fk_vec3_make(fk_rng_uniform(-1, 1), fk_rng_uniform(-1, 1),
                             fk_rng_uniform(-1, 1)), x, y;
    double o = fk_mat3_orth_residual(Rq), dd = fabs(fk_mat3_det(Rq) - 1), h;
    if (fk_quat_norm(q) < 1e-3) continue;
    CHECK_NEAR(o, 0.0, ORTH_TOL);
    CHECK_NEAR(dd, 0.0, DET_TOL);
    if (o > worst_orth) worst_orth = o;
    if (dd > worst_det) worst_det = dd;
    /* non-unit q: R[q] = R[q/|q|] = R[s q]. q/|q| has 2 eps relative error
     * per component, moving R by <= 4 * 2 * 2 eps; both sides have 2.5 eps
     * entry errors: <= 21 eps; HOMO_TOL covers it. */
    (void)fk_quat_unit(q, &u);
    Ru = fk_quat_to_mat3(u);
    CHECK_NEAR(mdiff(Ru, Rq), 0.0, HOMO_TOL);
    CHECK_NEAR(mdiff(fk_quat_to_mat3(fk_quat_scale(q, s)), Rq), 0.0, HOMO_TOL);
    /* against the closed form for a unit q: entry (0,1) = 2bc - 2ad */
    CHECK_NEAR(Ru.m[0][1], 2 * u.b * u.c - 2 * u.a * u.d, ENTRY_TOL);
    CHECK_NEAR(Ru.m[2][2], u.a * u.a - u.b * u.b - u.c * u.c + u.d * u.d,
               ENTRY_TOL);
    /* homomorphism (23.31) */
    if (fk_quat_norm(p) < 1e-3) continue;
    h = mdiff(fk_quat_to_mat3(fk_quat_mul(p, q)), fk_mat3_mul(Rp, Rq));
    CHECK_NEAR(h, 0.0, HOMO_TOL);
    if (h > worst_homo) worst_homo = h;
    /* rotate = Im(q w conj q)/|q|^2 (23.24) by quaternion products, and
     * = R[q] w. Each side is a few products of unit-scale quantities:
     * the product route has 2 products (2 eps|.||.| each, i.e. 4 eps in
     * 4-norm) and a division; rotate has <= 6 eps; R[q] w has 2.5 eps
     * sqrt(3) + 1.5 eps ~ 6 eps. Tolerance 16 eps |w|. */
    x = fk_quat_rotate(q, w);
    y = fk_quat_im(fk_quat_mul(fk_quat_mul(q, fk_quat_from_parts(0, w)),
                               fk_quat_conj(q)));
    y = fk_vec3_scale(y, 1 / fk_quat_norm2(q));
    CHECK_NEAR(fk_vec3_dist(x, y), 0.0, 16 * EPS * fk_vec3_norm(w));
    CHECK_NEAR(fk_vec3_dist(x, fk_mat3_mulv(Rq, w)), 0.0,
               16 * EPS * fk_vec3_norm(w));
  }
  printf("quat: worst orth residual of R[q] %.3g, |det R[q] - 1| %.3g, "
         "homomorphism (23.31) %.3g\n", worst_orth, worst_det, worst_homo);
}

/* Theorem 23.11 for random unit q. */
static void test_theorem_23_11(void) {
  int n;
  for (n = 0; n < 10000; n++) {
    fk_quat q = rand_unit_quat(), qn;
    fk_mat3 R = fk_quat_to_mat3(q);
    fk_vec3 v = fk_quat_im(q), ax, ax2, w1, w2, w3, r1, r2;
    double th, th2, c, s, nv = fk_vec3_norm(v);
    if (nv < 1e-3) continue;
    CHECK(fk_quat_axis_angle(q, &ax, &th) == 1);
    /* angle = 2 arccos(Re q). q is unit only to |q| - 1 <= 2 eps, and
     * atan2(|v|, a) = arccos(a/|q|), so the two differ by the change of
     * arccos under a relative 2 eps change of a: 2 * 2 eps |a| /
     * sqrt(1 - a^2), plus ~2 eps of evaluation each: tolerance
     * 4 eps (1 + 1/sqrt(1 - a^2)). */
    CHECK_NEAR(th, 2 * acos(q.a), 4 * EPS * (1 + 1 / sqrt(1 - q.a * q.a)));
    /* the axis Im q is fixed: R v = v (R v has error ~6 eps |v|) */
    CHECK_NEAR(fk_vec3_dist(fk_mat3_mulv(R, v), v), 0.0, 8 * EPS);
    CHECK_NEAR(fk_vec3_dist(fk_vec3_scale(ax, nv), v), 0.0, 4 * EPS);
    /* (23.6) tr R = 1 + 2 cos theta: trace adds 1 eps to three entries
     * of 2.5 eps; cos(theta) of the computed angle adds ~2 eps: 12 eps */
    CHECK_NEAR(fk_mat3_trace(R), 1 + 2 * cos(th), 12 * EPS);
    /* counterclockwise, (23.28)-(23.29), with w2 = w3 w1 = w3 x w1 */
    w3 = ax;
    (void)fk_vec3_unit(fk_vec3_cross(w3, fk_vec3_make(0.6, -0.48, 0.64)), &w1);
    w2 = fk_vec3_cross(w3, w1);
    c = cos(th), s = sin(th);
    r1 = fk_mat3_mulv(R, w1);
    r2 = fk_mat3_mulv(R, w2);
    /* R w has error ~6 eps; w1, w2 and the rhs ~4 eps: 12 eps */
    CHECK_NEAR(fk_vec3_dist(r1, fk_vec3_add(fk_vec3_scale(w1, c),
                                            fk_vec3_scale(w2, s))), 0.0,
               12 * EPS);
    CHECK_NEAR(fk_vec3_dist(r2, fk_vec3_sub(fk_vec3_scale(w2, c),
                                            fk_vec3_scale(w1, s))), 0.0,
               12 * EPS);
    /* -q: angle 2 pi - theta about -axis, same rotation */
    qn = fk_quat_neg(q);
    CHECK(fk_quat_axis_angle(qn, &ax2, &th2) == 1);
    CHECK_NEAR(th + th2, 2 * PI, 4 * EPS * 2 * PI);
    CHECK_NEAR(fk_vec3_dist(ax, fk_vec3_neg(ax2)), 0.0, 0.0);
    /* a non-unit multiple has the same axis and angle */
    CHECK(fk_quat_axis_angle(fk_quat_scale(q, 1e-200), &ax2, &th2) == 1);
    CHECK_NEAR(th2, th, 4 * EPS * th);
    /* from_axis_angle inverts axis_angle (23.38): sin/cos of th/2 have
     * ~1 ulp, th itself ~2 eps relative: 4 eps per component, and the
     * quaternion is q itself (a > -1 for th < 2 pi, no sign flip) */
    CHECK_NEAR(qdiff(fk_quat_from_axis_angle(ax, th), q), 0.0, 4 * EPS * PI);
  }
}

static void test_axis_angle_edges(void) {
  fk_vec3 ax;
  double th;
  fk_quat q;
  CHECK(fk_quat_axis_angle(fk_quat_make(1, 0, 0, 0), &ax, &th) == 0);
  CHECK(ax.x == 0 && ax.y == 0 && ax.z == 1 && th == 0);
  CHECK(fk_quat_axis_angle(fk_quat_make(-2, 0, 0, 0), &ax, &th) == 0);
  CHECK(th == 2 * PI);
  CHECK(fk_quat_axis_angle(fk_quat_make(0, 0, 0, 0), &ax, &th) == 0);
  CHECK(isnan(th) && ax.z == 1);
  CHECK(fk_quat_axis_angle(fk_quat_make(NAN, 1, 0, 0), NULL, &th) == 0);
  CHECK(isnan(th));
  CHECK(fk_quat_axis_angle(fk_quat_make(0, 0, 5, 0), &ax, NULL) == 1);
  CHECK(ax.y == 1);
  /* a = 0: exactly pi */
  CHECK(fk_quat_axis_angle(fk_quat_make(0, 0, -5, 0), &ax, &th) == 1);
  CHECK(th == PI && ax.y == -1);
  /* tiny angle: 2 arccos(1) would say 0; atan2 keeps full precision:
   * q = 1 + 1e-10 k is the rotation by 2 atan(1e-10) = 2e-10 (1 - 1e-20/3) */
  CHECK(fk_quat_axis_angle(fk_quat_make(1, 0, 0, 1e-10), &ax, &th) == 1);
  CHECK_REL(th, 2e-10, 2 * EPS);
  CHECK(2 * acos(1.0) == 0); /* what the arccos form would have returned */
  /* from_axis_angle bad input */
  CHECK(all_nan_q(fk_quat_from_axis_angle(fk_vec3_make(0, 0, 0), 1)));
  CHECK(all_nan_q(fk_quat_from_axis_angle(fk_vec3_make(1, 0, 0), INFINITY)));
  CHECK(all_nan_q(fk_quat_from_axis_angle(fk_vec3_make(1, NAN, 0), 1)));
  /* (23.38) with a non-unit axis; angle 3 pi/2 > pi gives a < 0 */
  q = fk_quat_from_axis_angle(fk_vec3_make(0, 0, 2), 1.5 * PI);
  CHECK_NEAR(q.a, -sqrt(0.5), 2 * EPS);
  CHECK_NEAR(q.d, sqrt(0.5), 2 * EPS);
}

/* Corollary 23.13: for orthogonal axes, R[q1 q2] is the rotation by theta
 * with cos(theta/2) = cos(t1/2) cos(t2/2), about
 * s1 c2 v1 + c1 s2 v2 + s1 s2 v1 x v2. First with v1 = e1, v2 = e2 (the
 * corollary's own setting), then a random orthonormal pair. The product
 * has <= 4 eps (4-norm) error, axis_angle adds ~2 eps, the closed form
 * ~2 eps: 8 eps on the axis and on cos(theta/2); the angle itself is
 * compared through cos(theta/2) to avoid arccos' ill-conditioning. */
#define COR_TOL (8 * EPS)
static void test_corollary_23_13(void) {
  int n;
  for (n = 0; n < 2000; n++) {
    double t1 = fk_rng_uniform(0.01, 2 * PI - 0.01);
    double t2 = fk_rng_uniform(0.01, 2 * PI - 0.01);
    double c1 = cos(t1 / 2), s1 = sin(t1 / 2), c2 = cos(t2 / 2),
           s2 = sin(t2 / 2), th;
    fk_vec3 v1, v2, ax, want, wu;
    fk_quat q12;
    if (n % 2 == 0) {
      v1 = fk_vec3_make(1, 0, 0);
      v2 = fk_vec3_make(0, 1, 0);
    } else {
      v1 = fk_rng_unit_vec();
      (void)fk_vec3_unit(fk_vec3_cross(v1, fk_rng_unit_vec()), &v2);
    }
    q12 = fk_quat_mul(fk_quat_from_axis_angle(v1, t1),
                      fk_quat_from_axis_angle(v2, t2));
    CHECK(fk_quat_axis_angle(q12, &ax, &th) == 1);
    CHECK_NEAR(cos(th / 2), c1 * c2, COR_TOL);
    want = fk_vec3_add(fk_vec3_add(fk_vec3_scale(v1, s1 * c2),
                                   fk_vec3_scale(v2, c1 * s2)),
                       fk_vec3_scale(fk_vec3_cross(v1, v2), s1 * s2));
    (void)fk_vec3_unit(want, &wu);
    /* the axis direction is ill-determined only if sin(theta/2) is tiny;
     * t1, t2 >= 0.01 keep sin(theta/2) >= ~0.005, so scale by it */
    CHECK_NEAR(fk_vec3_dist(ax, wu), 0.0, COR_TOL / sin(th / 2));
  }
}

/* Shepperd: the matrix -> quaternion -> matrix round trip.
 * QTOL (quaternion vs canonical(q)): R has entry errors <= 2.5 eps; the
 * pivot t (3 entries + 1) is off by <= 4 * 2.5 eps + 1.5 eps ~ 11.5 eps
 * and p = sqrt(t)/2 by <= 11.5 eps / (4 * 2 p) <= 1.5 eps (p >= 1/2);
 * the other components are (R_ij +- R_ji)/(4p) with <= (5 eps + 0.5 eps)
 * / (4p) + relative error of p and the division ~ 4 eps; normalising adds
 * 2 eps: <= 6 eps per component; 8 eps.
 * MTOL (R -> q -> R): q is off by <= 8 eps per component, <= 16 eps in
 * the 4-norm; R[q] moves by <= 4 |dq| = 64 eps in the worst case, plus
 * 2.5 eps of re-evaluation. That worst case assumes all errors align;
 * the errors of R's entries from which q is computed cancel to first
 * order in R[q(R)] for a true rotation (R -> q -> R is the identity on
 * SO(3)), so the realistic bound is ~2 * 2.5 eps (the two evaluations of
 * (23.32)) + the off-manifold part of R's error (ORTH_TOL ~ 12 eps, which
 * the projection onto SO(3) removes): ~ 20 eps. We test at 1e-14 ~ 45 eps
 * (the figure the module promises) and print the measured worst. */
#define QTOL (8 * EPS)
#define MTOL 1e-14
static void test_from_mat3(void) {
  int n;
  double worst_m = 0, worst_q = 0;
  for (n = 0; n < 100000; n++) {
    fk_quat q = rand_unit_quat(), q2, qc;
    fk_mat3 R, R2;
    double dm, dq;
    if (n % 4 == 1) { /* near pi: a tiny (angle within 2e-9 of pi) */
      q.a = fk_rng_uniform(-1e-9, 1e-9);
      (void)fk_quat_unit(q, &q);
    } else if (n % 4 == 2) { /* near 0: v tiny */
      double s = pow(10.0, fk_rng_uniform(-12, -4));
      q = fk_quat_make(q.a, s * q.b, s * q.c, s * q.d);
      (void)fk_quat_unit(q, &q);
    }
    R = fk_quat_to_mat3(q);
    q2 = fk_quat_from_mat3(R);
    R2 = fk_quat_to_mat3(q2);
    CHECK(q2.a >= 0);
    CHECK_NEAR(fk_quat_norm(q2), 1.0, 2 * EPS);
    qc = fk_quat_canonical(q);
    /* up to sign: at |a| ~ eps the canonical sign is ill-determined */
    dq = qdiff(q2, qc);
    if (qdiff(q2, fk_quat_neg(qc)) < dq) dq = qdiff(q2, fk_quat_neg(qc));
    dm = mdiff(R2, R);
    CHECK_NEAR(dq, 0.0, QTOL);
    CHECK_NEAR(dm, 0.0, MTOL);
    if (dq > worst_q) worst_q = dq;
    if (dm > worst_m) worst_m = dm;
  }
  printf("quat: round trip q -> R -> q worst %.3g (%.2f eps), "
         "R -> q -> R worst %.3g (%.2f eps)\n",
         worst_q, worst_q / EPS, worst_m, worst_m / EPS);
}

/* Rotations by exactly 0 and pi, where a or the axis is degenerate. */
static void test_from_mat3_exact(void) {
  fk_quat q;
  fk_mat3 P;
  double h = sqrt(0.5);
  CHECK(qeq(fk_quat_from_mat3(fk_mat3_identity()), 1, 0, 0, 0));
  q = fk_quat_from_mat3(fk_mat3_diag(1, -1, -1));
  CHECK(qeq(q, 0, 1, 0, 0) && !signbit(q.a));
  CHECK(qeq(fk_quat_from_mat3(fk_mat3_diag(-1, 1, -1)), 0, 0, 1, 0));
  CHECK(qeq(fk_quat_from_mat3(fk_mat3_diag(-1, -1, 1)), 0, 0, 0, 1));
  /* pi about (1, -1, 0)/sqrt2: R = 2 n n^T - I; q = (0, h, -h, 0) up to
   * the rounding of h = sqrt(2)/2 (1 ulp of sqrt, then the normalisation:
   * 2 eps) -- canonical sign makes b > 0. */
  P = fk_mat3_from_rows(fk_vec3_make(0, -1, 0), fk_vec3_make(-1, 0, 0),
                        fk_vec3_make(0, 0, -1));
  q = fk_quat_from_mat3(P);
  CHECK(q.a == 0 && q.d == 0);
  CHECK_NEAR(q.b, h, 2 * EPS);
  CHECK_NEAR(q.c, -h, 2 * EPS);
  /* the cyclic permutation: R[1 + i + j + k] */
  P = fk_mat3_from_rows(fk_vec3_make(0, 0, 1), fk_vec3_make(1, 0, 0),
                        fk_vec3_make(0, 1, 0));
  CHECK(qeq(fk_quat_from_mat3(P), 0.5, 0.5, 0.5, 0.5));
  /* non-finite input */
  P.m[1][2] = NAN;
  CHECK(all_nan_q(fk_quat_from_mat3(P)));
  P.m[1][2] = INFINITY;
  CHECK(all_nan_q(fk_quat_from_mat3(P)));
  /* not a rotation (det = -1): documented to give a finite unit
   * quaternion that does not represent the matrix */
  q = fk_quat_from_mat3(fk_mat3_diag(-1, -1, -1));
  CHECK(isfinite(q.a) && isfinite(q.b) && isfinite(q.c) && isfinite(q.d));
  CHECK_NEAR(fk_quat_norm(q), 1.0, 2 * EPS);
  CHECK(mdiff(fk_quat_to_mat3(q), fk_mat3_diag(-1, -1, -1)) >= 1);
  q = fk_quat_from_mat3(fk_mat3_diag(0, 0, 0));
  CHECK_NEAR(fk_quat_norm(q), 1.0, 2 * EPS);
}

int main(void) {
  fk_rng_seed(0x5eed2311u);
  test_hamilton();
  test_four_squares();
  test_lemmas();
  test_inverse_edges();
  test_canonical();
  test_to_mat3_exact();
  test_to_mat3_random();
  test_theorem_23_11();
  test_axis_angle_edges();
  test_corollary_23_13();
  test_from_mat3();
  test_from_mat3_exact();
  return fk_check_failures();
}
