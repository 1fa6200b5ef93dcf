/* claims_23_8.c -- section 23.8, the exercises with numerical content:
 * 1-8, 11, 12 (9 and 10 are with section 23.7's curves). */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "frenetkit/curve.h"
#include "frenetkit/euler.h"
#include "frenetkit/frenet.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/chapter/su2.h"
#include "frenetkit/vec3.h"
#include "claims.h"

/* Sample points per curve for Exercise 11. */
#define EX11_SAMPLES 24

/* Ex 1(a): A^3 = -|x|^2 A; (b): A^2 = x x^T - |x|^2 I, A = A[x], |x| <= 2. */
static void ex_1a(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 1(a)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 0.0, 2.0);
    fk_mat3 A = fk_so3_skew(x);
    double n2 = fk_vec3_dot(x, x);
    worst = vmax(worst, vmdiff(fk_mat3_mul(A, fk_mat3_mul(A, A)), fk_mat3_scale(A, -n2)));
  }
  r->value = worst;
  r->tolerance = 64 * VEPS;
  vjust(r, "64 eps: |x| <= 2, entries of A^3 are ~|x|^3 = 8 in size; two "
              "products 2 eps relative each (4 eps x 8 = 32 eps), |x|^2 A 2 eps x 8: "
              "48 eps, rounded up");
}

static void ex_1b(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 1(b)");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 0.0, 2.0);
    fk_mat3 A = fk_so3_skew(x);
    fk_mat3 want = fk_mat3_sub(fk_mat3_outer(x, x),
                               fk_mat3_scale(fk_mat3_identity(), fk_vec3_dot(x, x)));
    worst = vmax(worst, vmdiff(fk_mat3_mul(A, A), want));
  }
  r->value = worst;
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: entries ~|x|^2 = 4; A^2 2 eps relative, x x^T - |x|^2 I "
              "3 eps relative: 20 eps, rounded up");
}

/* Ex 2: p q - q p = 2 Im p x Im q (from (23.17)), so p q = q p iff the
 * imaginary parts are parallel; checked as | |pq - qp| - 2 |v1 x v2| |, and
 * on parallel pairs q = b + s v1, where the commutator must vanish. */
static void ex_2(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, par = 0.0;
  vrng_init(&g, ctx, "Ex 2");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat p = vrng_unit_quat(&g), q = vrng_unit_quat(&g), qp;
    fk_vec3 c = fk_vec3_cross(fk_quat_im(p), fk_quat_im(q));
    worst = vmax(worst, fabs(fk_quat_norm(fk_quat_sub(fk_quat_mul(p, q), fk_quat_mul(q, p))) -
                                2.0 * fk_vec3_norm(c)));
    qp = fk_quat_from_parts(vrng_uniform(&g, -1, 1),
                            fk_vec3_scale(fk_quat_im(p), vrng_uniform(&g, -1, 1)));
    par = vmax(par, fk_quat_norm(fk_quat_sub(fk_quat_mul(p, qp), fk_quat_mul(qp, p))));
  }
  r->value = vmax(worst, par);
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: two unit products 2 eps per component each (8 eps in norm "
              "for the difference), the cross product 1 eps per component, "
              "norms 2 eps: ~12 eps, rounded up");
  vnote(r, "general pairs: %.3g; parallel imaginary parts: |pq - qp| <= %.3g", worst,
           par);
}

/* Ex 3: Q8 = {+-1, +-i, +-j, +-k} is a group: closed under products, with
 * identity and inverses -- exactly (the products are 0 and +-1). */
static void ex_3(const vctx *ctx, vresult *r) {
  fk_quat Q[8];
  int i, j, k, bad = 0;
  (void)ctx;
  for (i = 0; i < 4; i++) {
    Q[i] = fk_quat_make(i == 0, i == 1, i == 2, i == 3);
    Q[i + 4] = fk_quat_neg(Q[i]);
  }
  for (i = 0; i < 8; i++) {
    int has_inverse = 0;
    for (j = 0; j < 8; j++) {
      fk_quat p = fk_quat_mul(Q[i], Q[j]);
      int found = 0;
      for (k = 0; k < 8; k++)
        if (vqdiff(p, Q[k]) == 0.0) found = 1;
      if (!found) bad++;
      if (vqdiff(p, Q[0]) == 0.0) has_inverse = 1;
    }
    if (!has_inverse) bad++;
  }
  r->value = bad;
  r->tolerance = 0;
  vjust(r, "0 (exact): products of 0 and +-1 are exact; value = number of "
              "missing products or inverses");
}

/* Ex 4: P in SO(3), P^2 != I: A[x] = P - P^T gives x = 2 sin(theta) u, an
 * axis (P x = x). P = exp(theta u), theta in [0.01, pi - 0.01]. */
static void ex_4(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, fixed = 0.0;
  vrng_init(&g, ctx, "Ex 4");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 u = vrng_unit_vec(&g);
    double theta = vrng_uniform(&g, 0.01, FK_PI - 0.01);
    fk_mat3 P = fk_so3_exp(fk_vec3_scale(u, theta));
    fk_vec3 x = fk_so3_unskew(fk_mat3_sub(P, fk_mat3_transpose(P)));
    worst = vmax(worst, fk_vec3_dist(x, fk_vec3_scale(u, 2.0 * sin(theta))));
    fixed = vmax(fixed, fk_vec3_dist(fk_mat3_mulv(P, x), x));
  }
  r->value = vmax(worst, fixed);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: P's entries 8 eps (so3.h), P - P^T 16 eps + 1, the "
              "closed form 2 sin(theta) u 2 eps; P x - x 2 x 8 eps |x| (|x| <= 2): "
              "~19 eps, rounded up");
}

/* Ex 5: [A[x], A[y]] = A[x x y], and the Jacobi identity. */
static fk_mat3 bracket(fk_mat3 X, fk_mat3 Y) {
  return fk_mat3_sub(fk_mat3_mul(X, Y), fk_mat3_mul(Y, X));
}

static void ex_5(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, skew = 0.0;
  vrng_init(&g, ctx, "Ex 5");
  for (k = 0; k < ctx->trials; k++) {
    fk_vec3 x = vrng_vec(&g, 0, 1), y = vrng_vec(&g, 0, 1);
    fk_mat3 C = bracket(fk_so3_skew(x), fk_so3_skew(y));
    worst = vmax(worst, vmdiff(C, fk_so3_skew(fk_vec3_cross(x, y))));
    skew = vmax(skew, vmdiff(C, fk_mat3_scale(fk_mat3_transpose(C), -1.0)));
  }
  r->value = vmax(worst, skew);
  r->tolerance = 8 * VEPS;
  vjust(r, "8 eps: |x|, |y| <= 1; XY and YX 2 eps each, their difference 1 "
              "more, x x y 1 eps: 6 eps, rounded up");
  vnote(r, "|[X,Y] - A[x x y]| = %.3g; |[X,Y] + [X,Y]^T| = %.3g", worst, skew);
}

static void ex_5_jacobi(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 5 (Jacobi)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat3 X = fk_so3_skew(vrng_vec(&g, 0, 1)), Y = fk_so3_skew(vrng_vec(&g, 0, 1));
    fk_mat3 Z = fk_so3_skew(vrng_vec(&g, 0, 1));
    fk_mat3 J = fk_mat3_add(fk_mat3_add(bracket(X, bracket(Y, Z)), bracket(Y, bracket(Z, X))),
                            bracket(Z, bracket(X, Y)));
    worst = vmax(worst, fk_mat3_max_abs(J));
  }
  r->value = worst;
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: three double brackets of unit-size skew matrices, each "
              "~4 x 2 eps + 2, summed: ~30 eps");
}

/* Ex 6: A with conj(A)^T A = I has |det A| = 1, and if det A = 1 then
 * gamma = -conj(beta), delta = conj(alpha). Random unitary A: Gram-Schmidt
 * twice on two random complex columns (the input); the claims are measured with
 * su2.h. */
static fk_mat2c rand_unitary(vrng *g) {
  double complex a, b, c, d, dot;
  double n;
  fk_mat2c A;
  a = vrng_uniform(g, -1, 1) + I * vrng_uniform(g, -1, 1);
  b = vrng_uniform(g, -1, 1) + I * vrng_uniform(g, -1, 1);
  c = vrng_uniform(g, -1, 1) + I * vrng_uniform(g, -1, 1);
  d = vrng_uniform(g, -1, 1) + I * vrng_uniform(g, -1, 1);
  n = sqrt(creal(a * conj(a) + b * conj(b)));
  a /= n; b /= n;
  for (int pass = 0; pass < 2; pass++) { /* Gram-Schmidt twice: "twice is
                                           * enough" for orthogonality to eps */
    dot = conj(a) * c + conj(b) * d;
    c -= dot * a; d -= dot * b;
    n = sqrt(creal(c * conj(c) + d * conj(d)));
    c /= n; d /= n;
  }
  A.m[0][0] = fk_cplx_make(creal(a), cimag(a)); A.m[0][1] = fk_cplx_make(creal(c), cimag(c));
  A.m[1][0] = fk_cplx_make(creal(b), cimag(b)); A.m[1][1] = fk_cplx_make(creal(d), cimag(d));
  return A;
}

static void ex_6(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double modulus = 0.0, form = 0.0;
  vrng_init(&g, ctx, "Ex 6");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat2c A = rand_unitary(&g);
    fk_cplx det = fk_mat2c_det(A);
    double complex w = 1.0 / (det.re + I * det.im); /* column 2 / det: det -> 1 */
    double complex a01 = (A.m[0][1].re + I * A.m[0][1].im) * w;
    double complex a11 = (A.m[1][1].re + I * A.m[1][1].im) * w;
    modulus = vmax(modulus, fabs(hypot(det.re, det.im) - 1.0));
    A.m[0][1] = fk_cplx_make(creal(a01), cimag(a01));
    A.m[1][1] = fk_cplx_make(creal(a11), cimag(a11));
    form = vmax(form, fk_su2_residual(A)); /* det 1 => gamma = -conj(beta), ... */
  }
  r->value = vmax(modulus, form);
  r->tolerance = 32 * VEPS;
  vjust(r, "32 eps: Gram-Schmidt (twice) leaves A unitary to ~4 eps, det 4 eps, |det| "
              "1 eps; rescaling a column by 1/det 3 eps; the SU(2) residual's "
              "products 4 eps: ~20 eps, rounded up");
  vnote(r, "max ||det A| - 1| = %.3g; after det -> 1, max SU(2) form defect = %.3g",
           modulus, form);
}

/* Ex 7: SU(2) is a group (products and inverses = adjoints stay in it) and
 * q -> [[alpha, beta], [-conj(beta), conj(alpha)]] is a bijection U ->
 * SU(2) (round trip exact), indeed an isomorphism: M(p q) = M(p) M(q). */
static void ex_7_group(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 7 (group)");
  for (k = 0; k < ctx->trials; k++) {
    fk_mat2c A = fk_su2_from_quat(vrng_unit_quat(&g));
    fk_mat2c B = fk_su2_from_quat(vrng_unit_quat(&g));
    worst = vmax(worst, fk_su2_residual(fk_mat2c_mul(A, B)));
    worst = vmax(worst, fk_su2_residual(fk_mat2c_adjoint(A)));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: unit quaternions are unit to 2 eps, the product 4 eps per "
              "entry, the residual's own products 4 eps: 10 eps, rounded up");
}

static void ex_7_bijection(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double round = 0.0, hom = 0.0;
  vrng_init(&g, ctx, "Ex 7 (bijection)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat p = vrng_unit_quat(&g), q = vrng_unit_quat(&g);
    fk_mat2c P = fk_su2_from_quat(p), Q = fk_su2_from_quat(q);
    fk_quat back = fk_su2_to_quat(fk_mat2c_mul(P, Q));
    round = vmax(round, vqdiff(fk_su2_to_quat(P), p));
    hom = vmax(hom, vqdiff(back, fk_quat_mul(p, q)));
  }
  r->value = vmax(round, hom);
  r->tolerance = 8 * VEPS;
  vjust(r, "8 eps: the round trip is exact (copies and signs); M(p) M(q) and "
              "p q are the same 4-term sums up to order, 2 eps each");
  vnote(r, "round trip %.3g (exact); M(p) M(q) vs M(p q): %.3g", round, hom);
}

/* Ex 8, the "only if" half: q = q1 q2 with q1 in U_i, q2 in U_j has
 * a d - b c = 0, measured by hand and by fk_euler_factor_ij's defect
 * (ad - bc)/|q|^2. The converse is "Ex 8 (if)". */
static void ex_8(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0, lib = 0.0;
  vrng_init(&g, ctx, "Ex 8 (only if)");
  for (k = 0; k < ctx->trials; k++) {
    double t1 = vrng_uniform(&g, 0, 2 * FK_PI), t2 = vrng_uniform(&g, 0, 2 * FK_PI);
    fk_quat q = fk_quat_mul(fk_quat_make(cos(t1), sin(t1), 0, 0),
                            fk_quat_make(cos(t2), 0, sin(t2), 0));
    worst = vmax(worst, fabs(q.a * q.d - q.b * q.c));
    lib = vmax(lib, fabs(fk_euler_factor_ij(q, NULL)));
  }
  r->value = vmax(worst, lib);
  r->tolerance = 4 * VEPS;
  vjust(r, "4 eps: each component of q1 q2 is a single product (the other "
              "terms are exact zeros), so a d and b c are equal products of four "
              "numbers in another order: ~2 eps; divided by |q|^2 = 1 +- 2 eps");
  vnote(r, "max |ad - bc| by hand %.3g; fk_euler_factor_ij's defect %.3g", worst, lib);
}

/* Ex 8, the "if" half: a unit q with ad - bc = 0 is q1 q2 with q1 in U_i,
 * q2 in U_j (fk_euler_factor_ij). Inputs with ad = bc built without the
 * product: random a, b, c (|a| >= 0.1), d = bc/a, normalised; plus the
 * edge cases 1, i, j, k, -1, j + k (a = b = 0) and (1 + i)(1 + j)/2.
 * Measured: the reported defect, each factor's distance from its circle
 * (off components, | |f| - 1 |) and |q1 q2 - q| per component. And, for
 * contrast, random q with |ad - bc| >= 0.1 (which by the "only if" half
 * have no such factorisation): the library's defect must be their
 * (ad - bc)/|q|^2, not 0 (reported in the note, part of the value). */
static void ex_8_if(const vctx *ctx, vresult *r) {
  static const double edge[7][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1},
                                    {-1, 0, 0, 0}, {0, 0, 0.6, 0.8}, {0.5, 0.5, 0.5, 0.5}};
  vrng g;
  size_t k;
  double defect = 0.0, circ = 0.0, prod = 0.0, contrast = 0.0;
  vrng_init(&g, ctx, "Ex 8 (if)");
  for (k = 0; k < ctx->trials + 7; k++) {
    fk_quat q, f[2], p;
    double d;
    if (k < 7) {
      q = fk_quat_make(edge[k][0], edge[k][1], edge[k][2], edge[k][3]);
    } else {
      double a, b, c;
      do a = vrng_uniform(&g, -1, 1);
      while (fabs(a) < 0.1);
      b = vrng_uniform(&g, -1, 1);
      c = vrng_uniform(&g, -1, 1);
      (void)fk_quat_unit(fk_quat_make(a, b, c, b * c / a), &q);
    }
    d = fk_euler_factor_ij(q, f);
    defect = vmax(defect, fabs(d));
    circ = vmax(circ, vmax(fabs(f[0].c), fabs(f[0].d)));
    circ = vmax(circ, vmax(fabs(f[1].b), fabs(f[1].d)));
    circ = vmax(circ, vmax(fabs(fk_quat_norm(f[0]) - 1), fabs(fk_quat_norm(f[1]) - 1)));
    prod = vmax(prod, vqdiff(fk_quat_mul(f[0], f[1]), q));
    /* contrast: a generic q is not such a product */
    do p = vrng_unit_quat(&g);
    while (fabs(p.a * p.d - p.b * p.c) < 0.1);
    contrast = vmax(contrast, fabs(fk_euler_factor_ij(p, NULL) - (p.a * p.d - p.b * p.c)));
  }
  r->value = vmax(vmax(defect, circ), vmax(prod, contrast));
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: the inputs have ad - bc ~2 eps after d = bc/a and the "
              "normalisation (2 eps), so q is within ~2 eps of a factorable "
              "one; the factors are normalised rows (2 eps), the product "
              "~4 eps (euler.h), together ~8 eps, doubled; the off components "
              "are exact zeros");
  vnote(r, "%zu random + 7 edge cases: max |defect| %.3g, factor off its "
              "circle %.3g, |q1 q2 - q| %.3g; generic q (|ad - bc| >= 0.1): "
              "library defect vs (ad - bc) %.3g",
           ctx->trials, defect, circ, prod, contrast);
}

/* Ex 11: gamma' = gamma A[x], gamma = F = [T N B], from the frame curve
 * itself: F'(t) by the 4th-order central difference D4 of the library's
 * frames F(t +- h), F(t +- 2h) (each fk_frenet at its own point), against
 * F A[x] with the library's kappa, tau, v.
 * Derivation: with T' = v kappa N, N' = -v kappa T + v tau B, B' = -v tau N
 * (Theorem 7.13; frenetkit's tau = (c . alpha''')/|c|^2, positive on a
 * right-handed helix), F A[x] e_j = F (x x e_j) gives x = (tau, 0, kappa) v.
 * The exercise prints (-tau, 0, kappa) v, which matches the opposite sign
 * convention for torsion; the check uses the derivation's sign and reports
 * the printed one's residual.
 * The tolerance, per point, a priori (closed forms and claims.h's accuracy
 * model; the library's bars are only reported):
 *   truncation of D4, h^4/30 |F^(5)|: <= 2 |D4 - D6| applied to the CLOSED
 *     -form frames (D6 errs by h^6/140 |F^(7)|, at most half of D4's while
 *     h times the frame's angular speed is <= 1: 0.01, 0.0036, 0.02 here;
 *     on closed forms the differences' rounding is ~1e-13);
 *   rounding of D4: (sum |w4| = 1.5) max F_tol / h, F_tol the a priori
 *     error of each frame;
 *   F A[x]: |dF A[x]| <= F_tol |x| and |F A[dx]| = sqrt2 |dx|, |dx| <=
 *     v (dkappa + dtau) + (kappa + |tau|) dv from the a priori bounds. */
static fk_mat3 frame_of(const vexact *e) { return fk_mat3_from_cols(e->T, e->N, e->B); }

static int exact_at(const char *name, const double *p, double t, vexact *e) {
  if (!strcmp(name, "helix")) return vexact_helix(p, t, e);
  if (!strcmp(name, "twisted_cubic")) return vexact_twisted_cubic(t, e);
  if (!strcmp(name, "viviani")) return vexact_viviani(p[0], t, e);
  return -1;
}

static double ex11_residual(const fk_frenet *f, const fk_mat3 *D, double tau_sign) {
  fk_vec3 x = fk_vec3_scale(fk_vec3_make(tau_sign * f->torsion, 0.0, f->curvature), f->speed);
  return fk_mat3_norm(fk_mat3_sub(*D, fk_mat3_mul(fk_frenet_matrix(f), fk_so3_skew(x))));
}

/* sum_j w[j] M_j / h over the 7 nodes t + (j - 3) h */
static fk_mat3 difference(const double w[7], const fk_mat3 M[7], double h) {
  fk_mat3 D = fk_mat3_scale(fk_mat3_identity(), 0.0);
  int j;
  for (j = 0; j < 7; j++) D = fk_mat3_add(D, fk_mat3_scale(M[j], w[j] / h));
  return D;
}

static void ex_11_curve(const char *name, double t0, double t1, double h, vresult *r) {
  static const double w4[7] = {0, 1.0 / 12, -8.0 / 12, 0, 8.0 / 12, -1.0 / 12, 0};
  static const double w6[7] = {-1.0 / 60, 9.0 / 60, -45.0 / 60, 0, 45.0 / 60, -9.0 / 60, 1.0 / 60};
  const fk_curve *c = fk_catalog_find(name);
  double p[FK_CURVE_MAX_PARAMS], worst = 0.0, err = 0.0, printed = 0.0, bar = 0.0, ratio = 0.0;
  double blo = INFINITY, bhi = 0.0;
  int i, j;
  if (!c) {
    r->error = 1;
    return;
  }
  fk_curve_default_params(c, p);
  for (i = 0; i < EX11_SAMPLES; i++) {
    double t = t0 + (t1 - t0) * ((double)i + 0.5) / EX11_SAMPLES;
    fk_frenet f[7];
    vexact e[7];
    fk_mat3 F[7], Fc[7], D4;
    double eF = 0.0, Ftol = 0.0, trunc, dx, ex, budget, barbound, res, xn;
    for (j = 0; j < 7; j++) {
      if (exact_at(name, p, t + (j - 3) * h, &e[j])) {
        r->error = 1;
        vnote(r, "%s: no closed-form frame at t = %.17g", name, t + (j - 3) * h);
        return;
      }
      Fc[j] = F[j] = frame_of(&e[j]);
      if (j == 0 || j == 6) continue; /* D4 takes the library's frames, j = 1..5 */
      if (vframe_at(c->alpha, p, t + (j - 3) * h, &f[j])) {
        r->error = 1;
        vnote(r, "%s: no frame at t = %.17g", name, t + (j - 3) * h);
        return;
      }
      F[j] = fk_frenet_matrix(&f[j]);
      eF = vmax(eF, vframe_error(&f[j]));
      Ftol = vmax(Ftol, e[j].F_tol + e[j].closed);
    }
    D4 = difference(w4, F, h);
    trunc = 2.0 * fk_mat3_norm(fk_mat3_sub(difference(w4, Fc, h), difference(w6, Fc, h)));
    xn = e[3].speed * hypot(e[3].curvature, e[3].torsion);
    dx = e[3].speed * (e[3].curvature_tol + e[3].torsion_tol) +
         (e[3].curvature + fabs(e[3].torsion)) * e[3].speed_tol;
    budget = trunc + 1.5 * Ftol / h + Ftol * xn + sqrt(2.0) * dx;
    /* the same budget from the library's own bars (reported, tested apart) */
    ex = f[3].speed * (f[3].curvature_error + f[3].torsion_error) +
         (f[3].curvature + fabs(f[3].torsion)) * f[3].speed_error;
    barbound = 1.5 * eF / h + eF * xn + sqrt(2.0) * ex;
    res = ex11_residual(&f[3], &D4, 1.0);
    worst = vmax(worst, res / budget);
    err = vmax(err, res);
    bar = vmax(bar, barbound / budget);
    ratio = vmax(ratio, res / (barbound + trunc));
    blo = fmin(blo, budget);
    bhi = fmax(bhi, budget);
    printed = vmax(printed, ex11_residual(&f[3], &D4, -1.0));
  }
  r->value = worst;
  r->tolerance = 1.0;
  vjust(r, "value = max over %d points of |D4 F - F A[x]| / budget, budget (a "
              "priori, h = %g) = D4's truncation 2 |D4 - D6| on the closed-form frames "
              "+ D4's rounding 1.5 F_tol/h + F_tol |x| + sqrt2 |dx|, F_tol and dx from "
              "the accuracy model of claims.h (r = %g, r3 = %g)",
           EX11_SAMPLES, h, VACC_D12, VACC_D3);
  vbar(r, bar, 1.0, ratio);
  vnote(r, "%s on [%g, %g]: max |F' - F A[x]| = %.3g with x = (tau, 0, kappa) v "
              "(budgets %.2g..%.2g); with the printed (-tau, 0, kappa) v: %.3g; bar = the "
              "budget from the library's bars, in units of the budget",
           name, t0, t1, err, blo, bhi, printed);
}

static void ex_11_helix(const vctx *ctx, vresult *r) {
  (void)ctx;
  ex_11_curve("helix", 0.0, 2 * FK_PI, 1e-2, r);
}
static void ex_11_cubic(const vctx *ctx, vresult *r) {
  (void)ctx;
  ex_11_curve("twisted_cubic", -2.0, 2.0, 1e-3, r);
}
static void ex_11_viviani(const vctx *ctx, vresult *r) {
  (void)ctx;
  ex_11_curve("viviani", 0.0, 4 * FK_PI, 1e-2, r);
}

/* Ex 12: SO(3) <-> RP^3: q and -q give the same R[q] (exactly: every entry
 * of (23.32) is a product of two components), and R[q] determines q up to
 * sign (fk_quat_from_mat3 returns +-q). */
static void ex_12_sign(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 12 (q, -q)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g);
    worst = vmax(worst, vmdiff(fk_quat_to_mat3(q), fk_quat_to_mat3(fk_quat_neg(q))));
  }
  r->value = worst;
  r->tolerance = 0.0;
  vjust(r, "0 (exact): negating q changes no product of two components, and "
              "the power-of-two prescaling is the same");
}

static void ex_12_injective(const vctx *ctx, vresult *r) {
  vrng g;
  size_t k;
  double worst = 0.0;
  vrng_init(&g, ctx, "Ex 12 (injective)");
  for (k = 0; k < ctx->trials; k++) {
    fk_quat q = vrng_unit_quat(&g), p = fk_quat_from_mat3(fk_quat_to_mat3(q));
    worst = vmax(worst, fmin(vqdiff(p, q), vqdiff(p, fk_quat_neg(q))));
  }
  r->value = worst;
  r->tolerance = 16 * VEPS;
  vjust(r, "16 eps: R[q] 4 eps per entry; Shepperd's largest pivot divides "
              "by >= 2 (quat.h), ~2 eps + the entries' 4 eps / 2 per component, "
              "and the normalisation 2 eps: ~8 eps, doubled");
}

const vcheck verify_23_8[] = {
    {"Ex 1(a)", "A[x]^3 = -|x|^2 A[x]", 1, ex_1a},
    {"Ex 1(b)", "A[x]^2 = x x^T - |x|^2 I", 1, ex_1b},
    {"Ex 2", "pq - qp = 2 Im p x Im q: commute iff parallel", 1, ex_2},
    {"Ex 3", "Q8 = {+-1, +-i, +-j, +-k} is a group", 0, ex_3},
    {"Ex 4", "A[x] = P - P^T gives the axis of P", 1, ex_4},
    {"Ex 5", "[A[x], A[y]] = A[x x y], skew", 1, ex_5},
    {"Ex 5 (Jacobi)", "Jacobi identity for skew 3x3 matrices", 1, ex_5_jacobi},
    {"Ex 6", "unitary 2x2: |det| = 1; det 1 gives [[a, b], [-b*, a*]]", 1, ex_6},
    {"Ex 7 (group)", "SU(2) is closed under products and inverses", 1, ex_7_group},
    {"Ex 7 (bijection)", "SU(2) <-> U, bijective and multiplicative", 1, ex_7_bijection},
    {"Ex 8 (if)", "ad - bc = 0 gives q = q1 q2, q1 in U_i, q2 in U_j", 1, ex_8_if},
    {"Ex 8 (only if)", "q1 q2 with q1 in U_i, q2 in U_j has ad - bc = 0", 1, ex_8},
    {"Ex 11 (helix)", "F' = F A[x], x = (tau, 0, kappa) v, along the helix", 0, ex_11_helix},
    {"Ex 11 (twisted cubic)", "F' = F A[x] along the twisted cubic", 0, ex_11_cubic},
    {"Ex 11 (Viviani)", "F' = F A[x] along Viviani's curve", 0, ex_11_viviani},
    {"Ex 12 (q, -q)", "q and -q give the same R[q]", 1, ex_12_sign},
    {"Ex 12 (injective)", "R[q] determines q up to sign", 1, ex_12_injective},
};
const size_t fk_verify_23_8_n = sizeof verify_23_8 / sizeof verify_23_8[0];
