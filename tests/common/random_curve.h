/* random_curve.h -- random smooth space curves with exact derivatives, their
 * transformed copies, and the closed-form truth of their Frenet apparatus
 * with a bound on the truth's own rounding. For property tests of
 * fk_frames_compute (test_frames_property.c); every function is static
 * inline so that a test may include this header and use any part of it.
 *
 *   void    rc_random_curve(rc_curve *c);               (draws from check.h's rng)
 *   fk_vec3 rc_alpha(double t, const void *rc_curve);   an fk_alpha_fn
 *   void    rc_jet_of(double t, double dt, const void *rc_curve, rc_jet *out);
 *   void    rc_print_curve(const rc_curve *c);          its terms, to reproduce it
 *   void    rc_rotation(fk_vec3 axis, double angle, fk_mat3 *R);
 *   fk_vec3 rc_copy_alpha(double u, const void *rc_copy); the transformed copy
 *   void    rc_copy_truth(const rc_copy *cp, double u, rc_truth *out, double *t_orig,
 *                         rc_jet *base);
 *   void    rc_truth_of(const rc_jet *j, rc_truth *out);
 *
 * The family. Each component x_k(t) is a sum of at most RC_MAX_TERMS terms:
 *   a sin(w t + phi)  (RC_SIN)   or   a t^deg, deg 0..3  (RC_POLY),
 * whose derivatives of every order are written down exactly:
 *   d^m/dt^m a sin(w t + phi) = a w^m sin(w t + phi + m pi/2),
 *   d^m/dt^m a t^k = a k!/(k-m)! t^(k-m)  (0 for m > k).
 *
 * A copy of a base curve alpha (any rc_def: the family or a hand-written
 * curve) under a transform (b, s, R, lambda, c) is
 *   beta(u) = c + lambda R alpha((u - b) / s),
 * u = s t + b: a shift of the parameter by b, a scaling by s (s < 0
 * reverses the direction), a rotation R, a scaling of space by lambda
 * (lambda < 0 composes a reflection) and a translation c. Its derivatives
 * are beta^(m)(u) = (lambda / s^m) R alpha^(m)(t), so (section 7.3)
 *   kappa_beta(u) = kappa_alpha(t) / |lambda|,  tau_beta(u) = tau_alpha(t) / lambda,
 * T_beta = sgn(lambda s) R T, N_beta = sgn(lambda) R N, B_beta = sgn(s) R B.
 * The truth of a copy is nevertheless computed from the copy's own
 * derivatives (with R as rounded, not as an ideal rotation), so that it is
 * the exact curvature of the function the core is given; the invariances
 * are what the test checks across copies.
 *
 * The truth's rounding. Every derivative is returned with a componentwise
 * bound e[m] on its rounding (the libm's sin/cos within 1 ulp, the phase
 * w t + phi rounded twice, products and sums with the standard gamma_n
 * bounds), including the error dt of the parameter t itself (a copy's t is
 * (u - b) / s rounded). rc_truth_of carries these to kappa, tau, T, N, B
 * to first order with every term's absolute value, the same propagation as
 * frenet.h's but applied to the truth; it adds the rounding that computing
 * the quantity from exact derivatives costs any implementation (a few eps
 * of kappa; for tau, of |alpha'''| / |alpha' x alpha''|, which is what
 * the dot product c . alpha''' rounds to in a generic frame). The result is
 * 1e-15..1e-12 relative on the family, up to ~1e-9 for a torsion where the
 * curvature is small (tau is ill-conditioned there): far below what a
 * differentiation in double can reach, so it does not excuse a lying bar.
 * test_frames_property.c prints the largest, and counts the samples whose
 * verdict it decided (none, on the core of this writing).
 */
#ifndef FK_TEST_RANDOM_CURVE_H
#define FK_TEST_RANDOM_CURVE_H

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/curve.h"
#include "frenetkit/types.h"
#include "frenetkit/vec3.h"

#define RC_EPS DBL_EPSILON /* 2^-52: twice the unit roundoff */
#define RC_MAX_TERMS 6

enum { RC_SIN = 0, RC_POLY = 1 };

typedef struct rc_term {
  int kind;
  double a, w, phi; /* RC_SIN: a sin(w t + phi); RC_POLY: a t^deg */
  int deg;
} rc_term;

typedef struct rc_curve {
  int nterm[3];
  rc_term term[3][RC_MAX_TERMS];
  double t0, t1; /* its range */
  const char *tag; /* what kind of member it is, for the report */
} rc_curve;

/* alpha^(m)(t), m = 0..4, with componentwise rounding bounds. */
typedef struct rc_jet {
  fk_vec3 d[5], e[5];
} rc_jet;

/* A base curve: its alpha, and its exact jet at t given that t itself is
 * off by at most dt. */
typedef struct rc_def {
  const char *name;
  fk_alpha_fn alpha;
  void (*jet)(double t, double dt, const void *ctx, rc_jet *out);
  const void *ctx;
} rc_def;

typedef struct rc_xform {
  const char *kind;
  int identity; /* beta = alpha exactly: no arithmetic on t or the point */
  double b, s;  /* u = s t + b */
  fk_mat3 R;
  double lambda;
  fk_vec3 c;
} rc_xform;

typedef struct rc_copy {
  const rc_def *base;
  const rc_xform *x;
} rc_copy;

/* The Frenet apparatus from exact derivatives, with the truth's rounding
 * bounds, and the two quantities the test's exclusion is defined by. */
typedef struct rc_truth {
  double kappa, tau, e_kappa, e_tau;
  fk_vec3 T, N, B;
  double e_T, e_F; /* norm bounds on T and on N, B */
  double sin_theta; /* |a' x a''| / (|a'| |a''|) */
  double speed;
} rc_truth;

static inline fk_vec3 rc_abs3(fk_vec3 v) { return fk_vec3_make(fabs(v.x), fabs(v.y), fabs(v.z)); }

/* The componentwise first-order bound of a cross product's change:
 * |a| x |b| with every product taken positive. */
static inline fk_vec3 rc_cross_abs(fk_vec3 a, fk_vec3 b) {
  a = rc_abs3(a);
  b = rc_abs3(b);
  return fk_vec3_make(a.y * b.z + a.z * b.y, a.z * b.x + a.x * b.z, a.x * b.y + a.y * b.x);
}

static inline double rc_comp(fk_vec3 v, int k) { return k == 0 ? v.x : k == 1 ? v.y : v.z; }
static inline void rc_set(fk_vec3 *v, int k, double x) {
  if (k == 0) v->x = x;
  else if (k == 1) v->y = x;
  else v->z = x;
}

static inline double rc_pow_int(double t, int k) {
  double p = 1;
  for (int i = 0; i < k; i++) p *= t;
  return p;
}

/* k! / (k - m)!, 0 for m > k. */
static inline double rc_falling(int k, int m) {
  if (m > k) return 0;
  double f = 1;
  for (int i = 0; i < m; i++) f *= k - i;
  return f;
}

static inline double rc_term_value(const rc_term *q, double t) {
  return q->kind == RC_SIN ? q->a * sin(q->w * t + q->phi) : q->a * rc_pow_int(t, q->deg);
}

static inline fk_vec3 rc_alpha(double t, const void *ctx) {
  const rc_curve *c = ctx;
  double x[3];
  for (int k = 0; k < 3; k++) {
    x[k] = 0;
    for (int j = 0; j < c->nterm[k]; j++) x[k] += rc_term_value(&c->term[k][j], t);
  }
  return fk_vec3_make(x[0], x[1], x[2]);
}

/* One component's derivatives 0..4 and their rounding bounds. */
static inline void rc_component_jet(const rc_term *q, int nq, double t, double dt, double d[5],
                                    double e[5]) {
  double sum_abs[5] = {0, 0, 0, 0, 0};
  for (int m = 0; m < 5; m++) d[m] = e[m] = 0;
  for (int j = 0; j < nq; j++, q++) {
    if (q->kind == RC_SIN) {
      const double wt = q->w * t, th = wt + q->phi;
      /* theta = fl(fl(w t) + phi) is within u|w t| + u|theta| <= eps (|w t|
       * + |phi|) of w t + phi (u = eps / 2), and t itself within dt. */
      const double dth = RC_EPS * (fabs(wt) + fabs(q->phi)) + fabs(q->w) * dt;
      const double s = sin(th), c = cos(th);
      const double S[5] = {s, c, -s, -c, s};
      double wm = 1;
      for (int m = 0; m < 5; m++, wm *= q->w) {
        const double val = q->a * wm * S[m], mag = fabs(q->a * wm);
        d[m] += val;
        sum_abs[m] += fabs(val);
        /* the phase error moves the term by at most |a w^m| dth; sin/cos
         * within 1 ulp (eps); w^m and the two products: m + 1 roundings */
        e[m] += mag * (dth + RC_EPS * (1 + 0.5 * (m + 1)));
      }
    } else {
      for (int m = 0; m < 5; m++) {
        const double val = q->a * rc_falling(q->deg, m) * rc_pow_int(t, q->deg - m);
        d[m] += val;
        sum_abs[m] += fabs(val);
        /* at most deg + 1 <= 4 roundings (u each), and t's error times the
         * next derivative */
        e[m] += 2 * RC_EPS * fabs(val);
        if (m + 1 <= q->deg)
          e[m] += fabs(q->a * rc_falling(q->deg, m + 1) * rc_pow_int(t, q->deg - m - 1)) * dt;
      }
    }
  }
  /* summing nq terms: gamma_(nq-1) sum |terms| <= nq u sum |terms| */
  for (int m = 0; m < 5; m++) e[m] += 0.5 * RC_EPS * nq * sum_abs[m];
}

static inline void rc_jet_of(double t, double dt, const void *ctx, rc_jet *out) {
  const rc_curve *c = ctx;
  for (int k = 0; k < 3; k++) {
    double d[5], e[5];
    rc_component_jet(c->term[k], c->nterm[k], t, dt, d, e);
    for (int m = 0; m < 5; m++) {
      rc_set(&out->d[m], k, d[m]);
      rc_set(&out->e[m], k, e[m]);
    }
  }
}

static inline void rc_print_curve(const rc_curve *c) {
  printf("    range [%.17g, %.17g] (%s)\n", c->t0, c->t1, c->tag);
  for (int k = 0; k < 3; k++) {
    printf("    %c(t) =", "xyz"[k]);
    if (!c->nterm[k]) printf(" 0");
    for (int j = 0; j < c->nterm[k]; j++) {
      const rc_term *q = &c->term[k][j];
      if (q->kind == RC_SIN) printf(" %+.17g sin(%.17g t %+.17g)", q->a, q->w, q->phi);
      else printf(" %+.17g t^%d", q->a, q->deg);
    }
    printf("\n");
  }
}

/* log-uniform in [lo, hi], lo > 0 */
static inline double rc_log_uniform(double lo, double hi) {
  return exp(fk_rng_uniform(log(lo), log(hi)));
}
static inline double rc_sign(double p_negative) {
  return fk_rng_uniform(0, 1) < p_negative ? -1.0 : 1.0;
}

static inline void rc_add(rc_curve *c, int k, rc_term q) {
  if (c->nterm[k] < RC_MAX_TERMS) c->term[k][c->nterm[k]++] = q;
}

/* A random member: in each component one or two slow sines (|a| in [0.2,
 * 2], w in [0.3, 3], log-uniform: scales of 0.3 to 3), a constant and
 * polynomial terms of degree 1..3 with probability 1/2 each (coefficients
 * in [-1, 1]); with probability 0.15 a fast sine w in [10, 50] of
 * amplitude 1e-3..1 in one component (a ripple or a dominant fast
 * oscillation), and with probability 0.15 a linear term of slope
 * +-1e2..1e4 in one component (mixed scale: one component ~1e4 t, the
 * others O(1)). Range: t0 in [-3, 2], length 1..6 log-uniform. */
static inline void rc_random_curve(rc_curve *c) {
  *c = (rc_curve){.tag = "random"};
  for (int k = 0; k < 3; k++) {
    const int nsin = fk_rng_uniform(0, 1) < 0.5 ? 1 : 2;
    for (int j = 0; j < nsin; j++)
      rc_add(c, k, (rc_term){.kind = RC_SIN, .a = rc_sign(0.5) * rc_log_uniform(0.2, 2),
                             .w = rc_log_uniform(0.3, 3), .phi = fk_rng_uniform(0, 2 * FK_PI)});
    for (int deg = 0; deg <= 3; deg++)
      if (fk_rng_uniform(0, 1) < 0.5)
        rc_add(c, k, (rc_term){.kind = RC_POLY, .a = fk_rng_uniform(-1, 1), .deg = deg});
  }
  if (fk_rng_uniform(0, 1) < 0.15) {
    const int k = (int)fk_rng_uniform(0, 2.999);
    rc_add(c, k, (rc_term){.kind = RC_SIN, .a = rc_sign(0.5) * rc_log_uniform(1e-3, 1),
                           .w = rc_log_uniform(10, 50), .phi = fk_rng_uniform(0, 2 * FK_PI)});
    c->tag = "random, fast term";
  }
  if (fk_rng_uniform(0, 1) < 0.15) {
    const int k = (int)fk_rng_uniform(0, 2.999);
    rc_add(c, k,
           (rc_term){.kind = RC_POLY, .a = rc_sign(0.5) * rc_log_uniform(1e2, 1e4), .deg = 1});
    c->tag = "random, mixed scale";
  }
  c->t0 = fk_rng_uniform(-3, 2);
  c->t1 = c->t0 + rc_log_uniform(1, 6);
}

/* Rodrigues: R = cos(a) I + (1 - cos a) k k^T + sin(a) [k]x, k a unit axis. */
static inline void rc_rotation(fk_vec3 k, double angle, fk_mat3 *R) {
  const double c = cos(angle), s = sin(angle), v = 1 - c;
  const double kk[3] = {k.x, k.y, k.z};
  const double cross[3][3] = {{0, -k.z, k.y}, {k.z, 0, -k.x}, {-k.y, k.x, 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R->m[i][j] = (i == j ? c : 0) + v * kk[i] * kk[j] + s * cross[i][j];
}

static inline fk_vec3 rc_mat_apply(const fk_mat3 *R, fk_vec3 p) {
  return fk_vec3_make(R->m[0][0] * p.x + R->m[0][1] * p.y + R->m[0][2] * p.z,
                      R->m[1][0] * p.x + R->m[1][1] * p.y + R->m[1][2] * p.z,
                      R->m[2][0] * p.x + R->m[2][1] * p.y + R->m[2][2] * p.z);
}

static inline fk_vec3 rc_mat_apply_abs(const fk_mat3 *R, fk_vec3 p) {
  p = rc_abs3(p);
  return fk_vec3_make(fabs(R->m[0][0]) * p.x + fabs(R->m[0][1]) * p.y + fabs(R->m[0][2]) * p.z,
                      fabs(R->m[1][0]) * p.x + fabs(R->m[1][1]) * p.y + fabs(R->m[1][2]) * p.z,
                      fabs(R->m[2][0]) * p.x + fabs(R->m[2][1]) * p.y + fabs(R->m[2][2]) * p.z);
}

static inline rc_xform rc_identity(void) {
  rc_xform x = {.kind = "identity", .identity = 1, .b = 0, .s = 1, .lambda = 1};
  for (int i = 0; i < 3; i++) x.R.m[i][i] = 1;
  return x;
}

/* The copy's parameter t of the base curve at u: (u - b) / s rounded twice,
 * so within u|u - b| / |s| + u |t| <= eps |t| (to first order) of the
 * exact one (u - b is rounded relative to itself, not to |u|: a shift by
 * 1e4 costs nothing here). */
static inline double rc_copy_t(const rc_xform *x, double u) {
  return x->identity ? u : (u - x->b) / x->s;
}

static inline fk_vec3 rc_copy_alpha(double u, const void *ctx) {
  const rc_copy *cp = ctx;
  const rc_xform *x = cp->x;
  const fk_vec3 p = cp->base->alpha(rc_copy_t(x, u), cp->base->ctx);
  if (x->identity) return p;
  return fk_vec3_add(x->c, fk_vec3_scale(rc_mat_apply(&x->R, p), x->lambda));
}

static inline void rc_truth_of(const rc_jet *j, rc_truth *o) {
  const fk_vec3 D1 = j->d[1], D2 = j->d[2], D3 = j->d[3];
  const fk_vec3 E1 = j->e[1], E2 = j->e[2], E3 = j->e[3];
  const double v = fk_vec3_norm(D1);
  const fk_vec3 c = fk_vec3_cross(D1, D2);
  const double cn = fk_vec3_norm(c);
  /* c's error: the derivatives' (first order), plus its own rounding
   * (each component a difference of two products: <= eps (|p| + |q|)) */
  const fk_vec3 ec = fk_vec3_add(fk_vec3_add(rc_cross_abs(E1, D2), rc_cross_abs(D1, E2)),
                                 fk_vec3_scale(rc_cross_abs(D1, D2), RC_EPS));
  const double dv = fk_vec3_dot(rc_abs3(D1), E1) / v + RC_EPS * v;
  const double dc = fk_vec3_dot(rc_abs3(c), ec) / cn + RC_EPS * cn;
  o->speed = v;
  o->sin_theta = cn / (v * fk_vec3_norm(D2));
  o->kappa = cn / (v * v * v);
  /* v^3 and the quotient: 3 roundings, 4 eps kappa with the norm's */
  o->e_kappa = dc / (v * v * v) + 3 * o->kappa * dv / v + 4 * RC_EPS * o->kappa;
  const double det = fk_vec3_dot(c, D3);
  const double edet = fk_vec3_dot(rc_abs3(c), E3) + fk_vec3_dot(rc_abs3(D3), ec) +
                      2 * RC_EPS * fk_vec3_dot(rc_abs3(c), rc_abs3(D3));
  o->tau = det / (cn * cn);
  o->e_tau = edet / (cn * cn) + 2 * fabs(o->tau) * dc / cn + 3 * RC_EPS * fabs(o->tau) +
             4 * RC_EPS * fk_vec3_norm(D3) / cn;
  o->T = fk_vec3_scale(D1, 1 / v);
  o->B = fk_vec3_scale(c, 1 / cn);
  o->N = fk_vec3_cross(o->B, o->T);
  /* |dT| <= |E1| / v + |D1| dv / v^2; |dB| likewise from c; N = B x T */
  o->e_T = fk_vec3_norm(E1) / v + dv / v + 4 * RC_EPS;
  const double eB = fk_vec3_norm(ec) / cn + dc / cn + 4 * RC_EPS;
  o->e_F = eB + o->e_T + 4 * RC_EPS;
}

/* The truth of the copy at u, from the copy's own derivatives
 * (lambda / s^m) R alpha^(m)(t): out, the base curve's parameter t and,
 * if base is not NULL, the base jet (for what is invariant: the
 * exclusion). */
static inline void rc_copy_truth(const rc_copy *cp, double u, rc_truth *out, double *t_orig,
                                 rc_jet *base) {
  const rc_xform *x = cp->x;
  const double t = rc_copy_t(x, u);
  rc_jet j;
  cp->base->jet(t, x->identity ? 0.0 : 2 * RC_EPS * fabs(t), cp->base->ctx, &j);
  if (base) *base = j;
  if (t_orig) *t_orig = t;
  if (!x->identity) {
    double k = x->lambda;
    for (int m = 1; m <= 4; m++) {
      k /= x->s;
      /* R d: gamma_3 <= 2 eps of sum |R||d| per component, plus R's image
       * of d's own bound; k = lambda / s^m and the product: m + 1
       * roundings, <= 3 eps for m <= 4 */
      const fk_vec3 Rd = rc_mat_apply(&x->R, j.d[m]);
      const fk_vec3 eRd = fk_vec3_add(rc_mat_apply_abs(&x->R, j.e[m]),
                                      fk_vec3_scale(rc_mat_apply_abs(&x->R, j.d[m]), 2 * RC_EPS));
      j.d[m] = fk_vec3_scale(Rd, k);
      j.e[m] = fk_vec3_add(fk_vec3_scale(eRd, fabs(k)), fk_vec3_scale(rc_abs3(j.d[m]), 3 * RC_EPS));
    }
  }
  rc_truth_of(&j, out);
}

#endif
