/* The rotation-minimising frame, its holonomy and twist, and inflections,
 * against truths derived by hand. Every curve here is given with its exact
 * derivatives alpha', alpha'', alpha''' (closed forms, not the library's
 * numerical differentiation), from which
 *   T = alpha'/|alpha'|, B = c/|c| with c = alpha' x alpha'', N = B x T,
 *   kappa = |c| / |alpha'|^3, tau = (c . alpha''') / |c|^2.
 * Truths used:
 *   planar curves: reflections in vectors of the plane fix its normal, so
 *     with r0 = the plane's normal r stays it, to rounding; with r0 in the
 *     plane, r = the in-plane normal J T with one sign throughout (also
 *     across an inflection, where N flips);
 *   the circular helix (a cos t, a sin t, c t): the angle theta from r to N
 *     about T has d theta / ds = tau = c / (a^2 + c^2) (rmf.h: N' = tau B
 *     + ..., r' || T), s = t sqrt(a^2 + c^2), so theta = tau s exactly when
 *     r0 = N(0);
 *   a closed curve whose Frenet frame exists everywhere: holonomy =
 *     -(integral of tau ds) mod 2 pi; the integral is computed here by the
 *     trapezoid rule on the periodic integrand tau |alpha'|, which converges
 *     geometrically (checked by halving the number of nodes). Viviani's
 *     curve lies on a sphere, so its total torsion is 0 (a theorem of
 *     Segre: every closed spherical curve has total torsion 0) -- checked
 *     by the quadrature as well; the trefoil (sin t + 2 sin 2t,
 *     cos t - 2 cos 2t, -sin 3t) gives a nonzero angle;
 *   (t, t^3, 0): c = (0, 0, 6t), N = sign(t) (-3t^2, 1, 0)/|.|, so N flips
 *     at 0 (odd order); (t, t^4, 0): c = (0, 0, 12 t^2) >= 0, N =
 *     (-4t^3, 1, 0)/|.| on both sides: a touch (even order). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "exact_stencils.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/rmf.h"
#include "frenetkit/vec3.h"

typedef void (*jet_fn)(double t, const double *p, fk_vec3 d[4]);

/* Samples of a curve from its exact jet. */
typedef struct samples {
  size_t n;
  double *t, *kappa, *tau, *speed;
  fk_vec3 *x, *T, *N, *r, *s;
  unsigned char *deg;
  double *twist;
} samples;

static void samples_free(samples *S) {
  free(S->t); free(S->kappa); free(S->tau); free(S->speed); free(S->x);
  free(S->T); free(S->N); free(S->r); free(S->s); free(S->deg); free(S->twist);
}

static void frame_at(jet_fn jet, const double *p, double t, fk_vec3 *x, fk_vec3 *T,
                     fk_vec3 *N, double *kappa, double *tau, double *speed,
                     unsigned char *deg) {
  fk_vec3 d[4];
  jet(t, p, d);
  const fk_vec3 c = fk_vec3_cross(d[1], d[2]);
  const double v = fk_vec3_norm(d[1]), cn = fk_vec3_norm(c);
  *x = d[0];
  fk_vec3_unit(d[1], T);
  *speed = v;
  *kappa = cn / (v * v * v);
  if (cn == 0.0) {
    *N = (fk_vec3){0, 0, 0};
    *tau = 0.0;
    *deg = 1;
  } else {
    fk_vec3 B;
    fk_vec3_unit(c, &B);
    *N = fk_vec3_cross(B, *T);
    *tau = fk_vec3_dot(c, d[3]) / (cn * cn);
    *deg = 0;
  }
}

/* n samples t_i = t0 + (t1 - t0) i / (n - 1), with t_{n-1} = t1 exactly. */
static samples sample(jet_fn jet, const double *p, double t0, double t1, size_t n) {
  samples S;
  S.n = n;
  S.t = malloc(n * sizeof *S.t);
  S.kappa = malloc(n * sizeof *S.kappa);
  S.tau = malloc(n * sizeof *S.tau);
  S.speed = malloc(n * sizeof *S.speed);
  S.x = malloc(n * sizeof *S.x);
  S.T = malloc(n * sizeof *S.T);
  S.N = malloc(n * sizeof *S.N);
  S.r = malloc(n * sizeof *S.r);
  S.s = malloc(n * sizeof *S.s);
  S.deg = malloc(n * sizeof *S.deg);
  S.twist = malloc(n * sizeof *S.twist);
  for (size_t i = 0; i < n; i++) {
    S.t[i] = fk_curve_sample_t(t0, t1, (long)n, (long)i);
    frame_at(jet, p, S.t[i], &S.x[i], &S.T[i], &S.N[i], &S.kappa[i], &S.tau[i],
             &S.speed[i], &S.deg[i]);
  }
  return S;
}

/* ---- the curves, with exact derivatives ---------------------------------- */

/* helix (a cos t, a sin t, c t); p = {a, c} */
static void helix_jet(double t, const double *p, fk_vec3 d[4]) {
  const double a = p[0], c = p[1], C = cos(t), S = sin(t);
  d[0] = (fk_vec3){a * C, a * S, c * t};
  d[1] = (fk_vec3){-a * S, a * C, c};
  d[2] = (fk_vec3){-a * C, -a * S, 0};
  d[3] = (fk_vec3){a * S, -a * C, 0};
}

/* Viviani a (1 + cos t, sin t, 2 sin(t/2)); p = {a} */
static void viviani_jet(double t, const double *p, fk_vec3 d[4]) {
  const double a = p[0], C = cos(t), S = sin(t), c2 = cos(0.5 * t), s2 = sin(0.5 * t);
  d[0] = (fk_vec3){a * (1 + C), a * S, 2 * a * s2};
  d[1] = (fk_vec3){-a * S, a * C, a * c2};
  d[2] = (fk_vec3){-a * C, -a * S, -0.5 * a * s2};
  d[3] = (fk_vec3){a * S, -a * C, -0.25 * a * c2};
}

/* trefoil (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t) */
static void trefoil_jet(double t, const double *p, fk_vec3 d[4]) {
  (void)p;
  const double s1 = sin(t), c1 = cos(t), s2 = sin(2 * t), c2 = cos(2 * t);
  const double s3 = sin(3 * t), c3 = cos(3 * t);
  d[0] = (fk_vec3){s1 + 2 * s2, c1 - 2 * c2, -s3};
  d[1] = (fk_vec3){c1 + 4 * c2, -s1 + 4 * s2, -3 * c3};
  d[2] = (fk_vec3){-s1 - 8 * s2, -c1 + 8 * c2, 9 * s3};
  d[3] = (fk_vec3){-c1 - 16 * c2, s1 - 16 * s2, 27 * c3};
}

/* (t, t^m, 0); p = {m} with m = 3 or 4 */
static void power_jet(double t, const double *p, fk_vec3 d[4]) {
  const double m = p[0];
  d[0] = (fk_vec3){t, pow(t, m), 0};
  d[1] = (fk_vec3){1, m * pow(t, m - 1), 0};
  d[2] = (fk_vec3){0, m * (m - 1) * pow(t, m - 2), 0};
  d[3] = (fk_vec3){0, m * (m - 1) * (m - 2) * pow(t, m - 3), 0};
}

/* circle of radius p[0] in the xy plane */
static void circle_jet(double t, const double *p, fk_vec3 d[4]) {
  const double R = p[0], C = cos(t), S = sin(t);
  d[0] = (fk_vec3){R * C, R * S, 0};
  d[1] = (fk_vec3){-R * S, R * C, 0};
  d[2] = (fk_vec3){-R * C, -R * S, 0};
  d[3] = (fk_vec3){R * S, -R * C, 0};
}

/* -(integral of tau |alpha'| dt over one period) mod 2 pi into (-pi, pi], by
 * the trapezoid rule with m nodes (periodic: geometric convergence), summed
 * with compensation so that its rounding is that of the terms: each
 * tau |alpha'| from the exact jet is within ~10 u of its value (a cross
 * product, two norms, a dot product, a quotient), plus 2 u of the
 * compensated sum: *rounding = 12 u (period / m) sum |tau v|. */
static double minus_total_torsion(jet_fn jet, const double *p, double period, size_t m,
                                  double *total, double *kappa_min, double *rounding) {
  double sum = 0.0, comp = 0.0, abs_sum = 0.0, kmin = INFINITY;
  for (size_t j = 0; j < m; j++) {
    fk_vec3 x, T, N;
    double k, tau, v;
    unsigned char deg;
    frame_at(jet, p, period * (double)j / (double)m, &x, &T, &N, &k, &tau, &v, &deg);
    const double y = tau * v - comp, t = sum + y; /* Kahan */
    comp = (t - sum) - y;
    sum = t;
    abs_sum += fabs(tau * v);
    kmin = fmin(kmin, k);
  }
  const double I = sum * period / (double)m;
  if (total) *total = I;
  if (kappa_min) *kappa_min = kmin;
  if (rounding) *rounding = 6 * DBL_EPSILON * abs_sum * period / (double)m;
  double h = fmod(-I, 2 * FK_PI);
  if (h > FK_PI) h -= 2 * FK_PI;
  if (h <= -FK_PI) h += 2 * FK_PI;
  return h;
}

/* ---- the double reflection's error, derived ---------------------------------
 * Truncation. One step of arclength h from exact points and tangents at s
 * and s + h (the Frenet-Serret expansion at s, in sympy) turns the double
 * reflection's r about T(s + h), relative to the exact RMF transport, by
 *   delta = c5(s) h^5 + c5'(s) h^6 / 2 + O(h^7),
 *   c5 = -(kappa^2 tau^3 + kappa kappa' tau' - kappa kappa'' tau
 *          + 2 kappa'^2 tau) / 720                        (' = d/ds),
 * that is by c5 at the step's midpoint, to O(h^7) (a 40-digit computation
 * on the helix kappa = 1, tau = 1/2 gives delta / h^5 = -1/5760, as the
 * formula). Summed over the steps, the r of a sampled curve, and so its
 * holonomy and twist, are off by
 *   E(n) = sum_i c5(mid_i) h_i^5,   h_i = arclength of step i,
 * up to a relative O(h^2 / l^2) (l: 1 / max(kappa, |tau|)): fourth order,
 * with the constant from the curve's own derivatives. On the circular
 * helix c5 = -kappa^2 tau^3 / 720 at every step; on Viviani's curve the
 * sum vanishes (sum of c5 |alpha'|^5 over the period: 1e-42 in 30 digits).
 * Rounding. A step rounds r some 16 times (two reflections of a dot
 * product, a scaling and a difference each; the projection and the
 * normalisation), each by <= u relative, which turns r about T by as much;
 * taken as independent (std u / sqrt3 each) a step's turn has std
 * sqrt(16 / 3) u = 1.2 eps, n steps sqrt(n) 1.2 eps; RMF_ROUNDING allows
 * 6 standard deviations of 2 eps per step. (The worst case, 16 u n, is 80x
 * more at n = 4000 and not what rounding does; the chords' own errors,
 * eps |x| / h in direction, move a step's turn by O(h) times that.) */
#define RMF_REL_REMAINDER 0.05 /* the O(h^2 / l^2) above: checked <= 1/10 of it */
static double rmf_rounding(size_t n) { return 6.0 * sqrt((double)n) * 2 * DBL_EPSILON; }

/* kappa, tau, |alpha'| and d|alpha'|/dt at t from the exact jet. */
static void frenet_scalars(jet_fn jet, const double *p, double t, double *k, double *tau,
                           double *v, double *vt) {
  fk_vec3 d[4];
  jet(t, p, d);
  const fk_vec3 c = fk_vec3_cross(d[1], d[2]);
  const double cn = fk_vec3_norm(c);
  *v = fk_vec3_norm(d[1]);
  *k = cn / (*v * *v * *v);
  *tau = fk_vec3_dot(c, d[3]) / (cn * cn);
  *vt = fk_vec3_dot(d[1], d[2]) / *v;
}

/* c5 at t. kappa' , kappa'' and tau' from the closed-form kappa(t), tau(t)
 * by this file's own central differences (exact_stencils.h, order 8, step
 * 1/64): truncation ~h^8 |f^(9)| / 630 = 4e-18 |f^(9)|, rounding ~eps
 * S_2 / h^2 = 6e-12 relative -- c5 is needed to ~1e-3. d/ds = (1/v) d/dt, so kappa'' =
 * (kappa_tt - kappa_t v_t / v) / v^2. */
#define C5_STEP (1.0 / 64)
static double c5_at(jet_fn jet, const double *p, double t) {
  const fk_exact_stencil *w1 = fk_exact_stencil_find(1, 4), *w2 = fk_exact_stencil_find(2, 4);
  double kt = 0, ktt = 0, taut = 0, k, tau, v, vt;
  for (int j = -4; j <= 4; j++) {
    double kj, tj, vj, vtj;
    frenet_scalars(jet, p, t + j * C5_STEP, &kj, &tj, &vj, &vtj);
    kt += fk_exact_weight(w1, j) * kj / C5_STEP;
    ktt += fk_exact_weight(w2, j) * kj / (C5_STEP * C5_STEP);
    taut += fk_exact_weight(w1, j) * tj / C5_STEP;
  }
  frenet_scalars(jet, p, t, &k, &tau, &v, &vt);
  const double k1 = kt / v, t1 = taut / v, k2 = (ktt - kt * vt / v) / (v * v);
  return -(k * k * tau * tau * tau + k * k1 * t1 - k * k2 * tau + 2 * k1 * k1 * tau) / 720;
}

/* E(n) for the n samples of [t0, t1], h_i = |alpha'(mid)| dt (midpoint:
 * relative O(dt^2)); *scale gets max h_i max(kappa, |tau|), for the
 * remainder's check. */
static double dr_truncation(jet_fn jet, const double *p, double t0, double t1, size_t n,
                            double *scale) {
  const double dt = (t1 - t0) / (double)(n - 1);
  double E = 0;
  *scale = 0;
  for (size_t i = 0; i + 1 < n; i++) {
    const double tm = t0 + ((double)i + 0.5) * dt;
    double k, tau, v, vt;
    frenet_scalars(jet, p, tm, &k, &tau, &v, &vt);
    const double h = v * dt, h2 = h * h;
    E += c5_at(jet, p, tm) * h2 * h2 * h;
    *scale = fmax(*scale, h * fmax(k, fabs(tau)));
  }
  return E;
}

static double ang_diff(double a, double b) {
  double d = fmod(a - b, 2 * FK_PI);
  if (d > FK_PI) d -= 2 * FK_PI;
  if (d < -FK_PI) d += 2 * FK_PI;
  return d;
}

/* ---- planar curves ------------------------------------------------------- */

static void test_circle(void) {
  const double p[1] = {2.0};
  samples S = sample(circle_jet, p, 0, 2 * FK_PI, 1000);
  /* r0 = the plane's normal: fixed by every reflection */
  CHECK(fk_rmf_compute(S.x, S.T, S.n, (fk_vec3){0, 0, 1}, S.r, S.s) == FK_OK);
  double dz = 0, dsb = 0;
  for (size_t i = 0; i < S.n; i++) {
    dz = fmax(dz, fk_vec3_dist(S.r[i], (fk_vec3){0, 0, 1}));
    dsb = fmax(dsb, fk_vec3_dist(S.s[i], fk_vec3_cross(S.T[i], S.r[i])));
  }
  printf("circle, r0 = e_z: max |r - e_z| = %.2e\n", dz);
  CHECK(dz <= 8 * DBL_EPSILON);
  CHECK(dsb == 0.0);
  double h = fk_rmf_holonomy(S.T[0], S.r[0], S.T[S.n - 1], S.r[S.n - 1]);
  CHECK_NEAR(h, 0.0, 1e-14);
  /* r0 = N(0), in the plane: r = N (the in-plane normal) at every sample */
  CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], S.r, NULL) == FK_OK);
  double dn = 0;
  for (size_t i = 0; i < S.n; i++) dn = fmax(dn, fk_vec3_dist(S.r[i], S.N[i]));
  printf("circle, r0 = N(0): max |r - N| = %.2e\n", dn);
  CHECK(dn <= 1e-13); /* rounding, a random walk over 1000 steps */
  h = fk_rmf_holonomy(S.T[0], S.r[0], S.T[S.n - 1], S.r[S.n - 1]);
  CHECK_NEAR(h, 0.0, 1e-13);
  fk_rmf_twist(S.T, S.N, S.r, S.deg, S.n, S.twist);
  double tw = 0;
  for (size_t i = 0; i < S.n; i++) tw = fmax(tw, fabs(S.twist[i]));
  CHECK(tw <= 1e-13); /* a planar curve has tau = 0 */
  samples_free(&S);
}

/* ---- the circular helix: theta = tau s ----------------------------------- */

static double helix_twist_error(size_t n, double *slope) {
  const double p[2] = {1.0, 0.5}, w = sqrt(1.25), tau = 0.5 / 1.25;
  samples S = sample(helix_jet, p, 0, 4 * FK_PI, n);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], S.r, S.s) == FK_OK);
  fk_rmf_twist(S.T, S.N, S.r, S.deg, S.n, S.twist);
  double err = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, orth = 0;
  for (size_t i = 0; i < S.n; i++) {
    const double s = w * S.t[i];
    err = fmax(err, fabs(S.twist[i] - tau * s));
    sx += s; sy += S.twist[i]; sxx += s * s; sxy += s * S.twist[i];
    orth = fmax(orth, fabs(fk_vec3_dot(S.r[i], S.T[i])) + fabs(fk_vec3_norm(S.r[i]) - 1) +
                          fabs(fk_vec3_norm(S.s[i]) - 1));
  }
  CHECK(orth <= 8 * DBL_EPSILON);
  const double nn = (double)n;
  if (slope) *slope = (nn * sxy - sx * sy) / (nn * sxx - sx * sx);
  samples_free(&S);
  return err;
}

static void test_helix(void) {
  const double tau = 0.5 / 1.25;
  double slope;
  const double e = helix_twist_error(10000, &slope);
  printf("helix n = 10000: slope %.17g (tau %.17g), max |theta - tau s| = %.2e\n", slope, tau,
         e);
  CHECK_NEAR(slope, tau, 1e-6);
  CHECK(e <= 1e-10);
  /* fourth order: the error drops by 2^4 = 16 per doubling of n (n small
   * enough that rounding, ~1e-15 sqrt(n), stays far below it) */
  double prev = helix_twist_error(50, NULL);
  for (size_t n = 100; n <= 800; n *= 2) {
    const double cur = helix_twist_error(n, NULL);
    printf("helix n = %4zu: error %.3e, ratio %.2f\n", n, cur, prev / cur);
    CHECK(prev / cur > 14.0 && prev / cur < 18.0);
    prev = cur;
  }
}

/* ---- holonomy of closed curves -------------------------------------------- */

static double holonomy_of(jet_fn jet, const double *p, double t0, double period, size_t n) {
  samples S = sample(jet, p, t0, t0 + period, n);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], S.r, S.s) == FK_OK);
  const double h = fk_rmf_holonomy(S.T[0], S.r[0], S.T[S.n - 1], S.r[S.n - 1]);
  samples_free(&S);
  return h;
}

/* The holonomy of n samples against -(total torsion): off by E(n) (the
 * derived truncation) to within RMF_REL_REMAINDER |E(n)|, the rounding of
 * n steps, that of -(total torsion) and fk_rmf_holonomy's few eps. */
static void test_closed(const char *name, jet_fn jet, const double *p, double period,
                        double t0) {
  double total, kmin, total_half, want_round, half_round;
  const double want = minus_total_torsion(jet, p, period, 20000, &total, &kmin, &want_round);
  minus_total_torsion(jet, p, period, 10000, &total_half, NULL, &half_round);
  printf("%s: total torsion %.17g (%.1e from half the nodes), min kappa %.3g, "
         "holonomy %.17g\n",
         name, total, fabs(total - total_half), kmin, want);
  CHECK(kmin > 0.0); /* the Frenet frame exists all the way round */
  /* the trapezoid rule on an entire periodic integrand: 10^4 nodes are
   * exact but for rounding, so the two sums differ by their rounding */
  CHECK_NEAR(total, total_half, want_round + half_round);
  for (size_t n = 1000; n <= 4000; n *= 2) {
    double scale;
    const double e = ang_diff(holonomy_of(jet, p, t0, period, n), want);
    const double E = dr_truncation(jet, p, t0, t0 + period, n, &scale);
    const double tol = RMF_REL_REMAINDER * fabs(E) + rmf_rounding(n) + want_round +
                       8 * DBL_EPSILON;
    printf("%s: n = %zu: holonomy error %.4e, derived %.4e (bound on the difference %.1e)\n",
           name, n, e, E, tol);
    CHECK(scale * scale <= 0.1 * RMF_REL_REMAINDER); /* the remainder's premise */
    CHECK_NEAR(e, E, tol);
  }
}

/* ---- RMF and twist across an inflection ----------------------------------- */

/* n samples of (t, t^m, 0) on [-1, 1], symmetric about 0: t_i = (2i - (n-1))
 * / (n-1), so 0 is a sample (exactly) iff n is odd. */
static samples power_samples(double m, size_t n) {
  const double p[1] = {m};
  samples S = sample(power_jet, p, -1, 1, n);
  for (size_t i = 0; i < n; i++) {
    S.t[i] = (double)(2 * (long)i - (long)(n - 1)) / (double)(n - 1);
    frame_at(power_jet, p, S.t[i], &S.x[i], &S.T[i], &S.N[i], &S.kappa[i], &S.tau[i],
             &S.speed[i], &S.deg[i]);
  }
  return S;
}

static void test_rmf_across_inflection(void) {
  for (size_t n = 200; n <= 201; n++) {
    samples S = power_samples(3, n);
    /* r0 = the in-plane normal on the t < 0 side */
    CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], S.r, S.s) == FK_OK);
    double dev = 0, minstep = 1, sz = 0;
    int n_pos = 0, n_neg = 0;
    for (size_t i = 0; i < S.n; i++) {
      const fk_vec3 JT = {-S.T[i].y, S.T[i].x, 0};
      const fk_vec3 want = fk_vec3_scale(JT, fk_vec3_dot(S.N[0], (fk_vec3){-S.T[0].y, S.T[0].x, 0}));
      dev = fmax(dev, fk_vec3_dist(S.r[i], want));
      sz = fmax(sz, fabs(fk_vec3_dot(S.s[i], (fk_vec3){0, 0, 1})) - 1);
      if (i + 1 < S.n) minstep = fmin(minstep, fk_vec3_dot(S.r[i], S.r[i + 1]));
      if (!S.deg[i]) {
        if (fk_vec3_dot(S.r[i], S.N[i]) > 0) n_pos++;
        else n_neg++;
      }
    }
    printf("(t, t^3) n = %zu: max |r - J T| = %.2e, min r_i . r_i+1 = %.17g\n", n, dev, minstep);
    CHECK(dev <= 1e-14);
    CHECK(minstep > 0.99);
    CHECK(sz <= 4 * DBL_EPSILON); /* s = +-e_z throughout */
    CHECK(n_pos == 100 && n_neg == 100); /* N flips, r does not */
    /* twist: 0 before the flip, pi after it (unwrapped to +pi), 0 at t = 0 */
    fk_rmf_twist(S.T, S.N, S.r, S.deg, S.n, S.twist);
    CHECK_NEAR(S.twist[0], 0.0, 1e-14);
    CHECK_NEAR(S.twist[S.n - 1], FK_PI, 1e-13);
    if (n % 2) CHECK(S.twist[n / 2] == 0.0 && S.deg[n / 2]);
    samples_free(&S);
  }
}

/* ---- inflections -------------------------------------------------------- */

static void test_inflections(void) {
  fk_inflection inf[4];
  /* (t, t^3, 0), 0 not sampled: one flip between the middle two samples */
  {
    samples S = power_samples(3, 200);
    size_t k = fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4);
    CHECK(k == 1);
    CHECK(inf[0].first == 99 && inf[0].last == 100 && inf[0].flip == 1);
    CHECK_NEAR(inf[0].t, 0.0, 4 * DBL_EPSILON);
    /* counting only */
    CHECK(fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, NULL, 0) == 1);
    /* without curvature: the midpoint, also 0 here */
    k = fk_find_inflections(S.t, NULL, NULL, S.N, NULL, S.n, inf, 4);
    CHECK(k == 1 && inf[0].flip == 1 && fabs(inf[0].t) <= 4 * DBL_EPSILON);
    samples_free(&S);
  }
  /* an asymmetric grid: the interpolated zero of the signed curvature
   * kappa ~ 6|t| is exact for a linear kappa, so within O(h^3) of 0 */
  {
    const double p[1] = {3};
    samples S = sample(power_jet, p, -1, 1.3, 300);
    size_t k = fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4);
    CHECK(k == 1 && inf[0].flip == 1 && inf[0].last == inf[0].first + 1);
    CHECK(S.t[inf[0].first] < 0 && S.t[inf[0].last] > 0);
    printf("(t, t^3) asymmetric grid: t estimate %.3e (h = %.3e)\n", inf[0].t,
           S.t[1] - S.t[0]);
    CHECK_NEAR(inf[0].t, 0.0, 1e-6);
    samples_free(&S);
  }
  /* (t, t^3, 0), 0 sampled: one degenerate span, a flip */
  {
    samples S = power_samples(3, 201);
    CHECK(S.deg[100] && S.t[100] == 0.0);
    size_t k = fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4);
    CHECK(k == 1);
    CHECK(inf[0].first == 100 && inf[0].last == 100 && inf[0].flip == 1 && inf[0].t == 0.0);
    /* error bars that cover the three middle samples: still one span */
    double *err = calloc(S.n, sizeof *err);
    for (size_t i = 99; i <= 101; i++) err[i] = 2 * S.kappa[i] + 1e-300;
    k = fk_find_inflections(S.t, S.kappa, err, S.N, NULL, S.n, inf, 4);
    CHECK(k == 1 && inf[0].first == 99 && inf[0].last == 101 && inf[0].flip == 1);
    CHECK(inf[0].t == 0.0);
    free(err);
    samples_free(&S);
  }
  /* (t, t^4, 0), 0 sampled: a touch */
  {
    samples S = power_samples(4, 201);
    CHECK(S.deg[100]);
    size_t k = fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4);
    CHECK(k == 1 && inf[0].first == 100 && inf[0].last == 100 && inf[0].flip == 0);
    samples_free(&S);
  }
  /* (t, t^4, 0), 0 not sampled: nothing (rmf.h: invisible, and harmless) */
  {
    samples S = power_samples(4, 200);
    CHECK(fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4) == 0);
    samples_free(&S);
  }
  /* a helix: none */
  {
    const double p[2] = {1.0, 0.5};
    samples S = sample(helix_jet, p, 0, 4 * FK_PI, 1000);
    CHECK(fk_find_inflections(S.t, S.kappa, NULL, S.N, S.deg, S.n, inf, 4) == 0);
    samples_free(&S);
  }
  /* a straight segment: one span over everything, flip undetermined */
  {
    fk_vec3 N[5] = {{0, 0, 0}};
    double t[5] = {0, 1, 2, 3, 4}, k[5] = {0};
    size_t c = fk_find_inflections(t, k, NULL, N, NULL, 5, inf, 4);
    CHECK(c == 1 && inf[0].first == 0 && inf[0].last == 4 && inf[0].flip == -1);
    CHECK(inf[0].t == 2.0);
  }
  /* (t, t^3, 0) on [-1, 1] three times over: more than max are counted */
  {
    samples S = power_samples(3, 200);
    const size_t n3 = 600;
    double *t = malloc(n3 * sizeof *t), *k = malloc(n3 * sizeof *k);
    fk_vec3 *N = malloc(n3 * sizeof *N);
    for (size_t i = 0; i < n3; i++) {
      const size_t j = i % 200;
      t[i] = (double)i;
      k[i] = S.kappa[j];
      N[i] = (i / 200) % 2 ? fk_vec3_neg(S.N[j]) : S.N[j];
    }
    /* flips at 99|100, 299|300, 499|500; at the joins 199|200 and 399|400
     * N(1) of one copy meets N(-1) of the next, the same up to the copy's
     * sign, and the copies alternate in sign: no flip there */
    size_t c = fk_find_inflections(t, k, NULL, N, NULL, n3, inf, 2);
    CHECK(c == 3);
    CHECK(inf[0].first == 99 && inf[1].first == 299);
    free(t); free(k); free(N);
    samples_free(&S);
  }
  CHECK(fk_find_inflections(NULL, NULL, NULL, NULL, NULL, 5, inf, 4) == 0);
}

/* ---- the helix (cos t, sin t, t/2) in closed form, and one reference step --- */

#define HELIX_W 1.1180339887498948482 /* |alpha'| = sqrt(1 + 1/4) */
#define HELIX_KAPPA 0.8               /* 1 / 1.25 */
#define HELIX_TAU 0.4                 /* 0.5 / 1.25 */

static fk_vec3 helix_T(double t) { return fk_vec3_scale((fk_vec3){-sin(t), cos(t), 0.5}, 1 / HELIX_W); }
static fk_vec3 helix_N(double t) { return (fk_vec3){-cos(t), -sin(t), 0}; }
/* The exact RMF from r(0) = N(0): its angle to N about T is theta = tau s
 * (rmf.h), so r = cos(tau s) N - sin(tau s) B, s = |alpha'| t. */
static fk_vec3 helix_rmf(double t) {
  const double th = HELIX_TAU * HELIX_W * t;
  const fk_vec3 T = helix_T(t), N = helix_N(t), B = fk_vec3_cross(T, N);
  return fk_vec3_sub(fk_vec3_scale(N, cos(th)), fk_vec3_scale(B, sin(th)));
}

/* The signed angle from a to b about the unit T. */
static double angle_about(fk_vec3 T, fk_vec3 a, fk_vec3 b) {
  return atan2(fk_vec3_dot(T, fk_vec3_cross(a, b)), fk_vec3_dot(a, b));
}

/* v turned by phi about the unit axis k (Rodrigues). */
static fk_vec3 turn_about(fk_vec3 k, double phi, fk_vec3 v) {
  return fk_vec3_add(fk_vec3_add(fk_vec3_scale(v, cos(phi)), fk_vec3_scale(fk_vec3_cross(k, v), sin(phi))),
                     fk_vec3_scale(k, fk_vec3_dot(k, v) * (1 - cos(phi))));
}

/* One double-reflection step as Wang, Juttler, Zheng and Liu (2008) write
 * it, with unnormalised reflection vectors: written here independently of
 * rmf.c, as a reference. */
static fk_vec3 reference_step(fk_vec3 x0, fk_vec3 x1, fk_vec3 t0, fk_vec3 t1, fk_vec3 r0) {
  const fk_vec3 v1 = fk_vec3_sub(x1, x0);
  const double c1 = fk_vec3_dot(v1, v1);
  const fk_vec3 rL = fk_vec3_sub(r0, fk_vec3_scale(v1, 2 / c1 * fk_vec3_dot(v1, r0)));
  const fk_vec3 tL = fk_vec3_sub(t0, fk_vec3_scale(v1, 2 / c1 * fk_vec3_dot(v1, t0)));
  const fk_vec3 v2 = fk_vec3_sub(t1, tL);
  const double c2 = fk_vec3_dot(v2, v2);
  return fk_vec3_sub(rL, fk_vec3_scale(v2, 2 / c2 * fk_vec3_dot(v2, rL)));
}

/* The helix's RMF truncation after m steps of arclength h: m |c5| h^5,
 * c5 = -kappa^2 tau^3 / 720 (the derivation above; kappa, tau constant). */
static double helix_dr_truncation(size_t m, double h) {
  return (double)m * HELIX_KAPPA * HELIX_KAPPA * HELIX_TAU * HELIX_TAU * HELIX_TAU / 720 *
         h * h * h * h * h;
}

/* ---- edge behaviour ------------------------------------------------------- */

static void test_edges(void) {
  const double p[2] = {1.0, 0.5};
  samples S = sample(helix_jet, p, 0, 2 * FK_PI, 200);
  fk_vec3 r[202], s[202];
  /* bad arguments write nothing */
  r[0] = (fk_vec3){7, 7, 7};
  CHECK(fk_rmf_compute(S.x, S.T, 0, S.N[0], r, s) == FK_EINVAL);
  CHECK(fk_rmf_compute(NULL, S.T, S.n, S.N[0], r, s) == FK_EINVAL);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], NULL, s) == FK_EINVAL);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, fk_vec3_scale(S.T[0], 3.0), r, s) == FK_EINVAL);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, (fk_vec3){0, 0, 0}, r, s) == FK_EINVAL);
  CHECK(fk_rmf_compute(S.x, S.T, S.n, (fk_vec3){NAN, 0, 0}, r, s) == FK_EINVAL);
  CHECK(r[0].x == 7);
  {
    fk_vec3 x[3] = {{0, 0, 0}, {1, 0, 0}, {2, NAN, 0}}, T[3] = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    CHECK(fk_rmf_compute(x, T, 3, (fk_vec3){0, 1, 0}, r, s) == FK_ENONFINITE);
    fk_vec3 Z[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    x[2].y = 0;
    CHECK(fk_rmf_compute(x, Z, 3, (fk_vec3){0, 1, 0}, r, s) == FK_EDEGENERATE);
    CHECK(r[0].x == 7);
    /* one sample */
    CHECK(fk_rmf_compute(x, T, 1, (fk_vec3){5, 2, 0}, r, NULL) == FK_OK);
    CHECK(r[0].x == 0 && r[0].y == 1 && r[0].z == 0);
    /* a straight line: r is carried unchanged */
    CHECK(fk_rmf_compute(x, T, 3, (fk_vec3){0, 0.6, 0.8}, r, s) == FK_OK);
    CHECK(fk_vec3_dist(r[2], (fk_vec3){0, 0.6, 0.8}) <= 2 * DBL_EPSILON);
  }
  /* r0 neither unit nor normal to T0; T not unit: the same frame */
  CHECK(fk_rmf_compute(S.x, S.T, S.n, S.N[0], S.r, S.s) == FK_OK);
  {
    fk_vec3 *T3 = malloc(S.n * sizeof *T3);
    for (size_t i = 0; i < S.n; i++) T3[i] = fk_vec3_scale(S.T[i], 1.0 + (double)i);
    const fk_vec3 r0 = fk_vec3_add(fk_vec3_scale(S.N[0], 4.0), fk_vec3_scale(S.T[0], -2.5));
    CHECK(fk_rmf_compute(S.x, T3, S.n, r0, r, s) == FK_OK);
    /* the same steps on tangents normalised from other lengths (~u
     * apart) and an r0 projected from another vector: rounding apart,
     * RMF_ROUNDING over the samples */
    double d = 0;
    for (size_t i = 0; i < S.n; i++) d = fmax(d, fk_vec3_dist(r[i], S.r[i]));
    CHECK(d <= rmf_rounding(S.n));
    free(T3);
  }
  /* a repeated sample (c1 = 0) changes nothing: the tangents agree there */
  {
    fk_vec3 x2[201], T2[201];
    for (size_t i = 0, j = 0; i < 200; i++) {
      x2[j] = S.x[i]; T2[j++] = S.T[i];
      if (i == 77) { x2[j] = S.x[i]; T2[j++] = S.T[i]; }
    }
    CHECK(fk_rmf_compute(x2, T2, 201, S.N[0], r, s) == FK_OK);
    CHECK(fk_vec3_dist(r[77], r[78]) <= 2 * DBL_EPSILON); /* renormalised */
    CHECK(fk_vec3_dist(r[200], S.r[199]) <= rmf_rounding(201));
  }
  /* a coincident point where the tangent turns (a corner): carried by the
   * smallest rotation, so r stays normal to the new tangent and unit */
  {
    fk_vec3 x[3] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    fk_vec3 T[3] = {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK(fk_rmf_compute(x, T, 3, (fk_vec3){0, 1, 0}, r, s) == FK_OK);
    CHECK(fk_vec3_dist(r[2], (fk_vec3){-1, 0, 0}) <= 2 * DBL_EPSILON);
    CHECK(fk_vec3_dist(s[2], (fk_vec3){0, 0, 1}) <= 2 * DBL_EPSILON);
    /* turning back on itself (T -> -T in place): only projected */
    T[2] = (fk_vec3){-1, 0, 0};
    CHECK(fk_rmf_compute(x, T, 3, (fk_vec3){0, 1, 0}, r, s) == FK_OK);
    CHECK(fk_vec3_dist(r[2], (fk_vec3){0, 1, 0}) == 0.0);
  }
  /* zero tangents (alpha' = 0): carried from the sample before; leading
   * zeros take the first tangent. What that does, derived:
   *   a step whose two tangents are equal is the identity: v2 = t - tL =
   *     2 (u1.t) u1, so the second reflection undoes the first;
   *   so r[0] = r[1] = r[2] = P, N(0) projected normal to T(2); the full
   *     run has r_full[2] = the RMF from N(0), which the closed form gives
   *     to within the truncation; they differ by psi_lead about T(2), and
   *     both are carried by the same steps to sample 99, which keep the
   *     angle (a rotation taking T_i to T_i+1 conjugates one about T_i
   *     into the same about T_i+1): |r - r_full| = 2 |sin(psi_lead / 2)|;
   *   r[100] = r[99] (an identity step), against r_full[100] (normal to
   *     T100, not T99: the largest difference, ~kappa h |r . N|);
   *   r[101] = one step from (x100, T99) to (x101, T101) (reference_step),
   *     off r_full[101] by psi_after, kept to the end.
   * The closed form stands in for r_full up to the full run's truncation,
   * 199 |c5| h^5 = 6e-10 (helix_dr_truncation), twice (prediction and
   * run), and both for rounding (RMF_ROUNDING, 16 eps for the steps and
   * angles here). Orthogonality: r is projected normal to its tangent and
   * normalised, so r . T is that projection's residual and the norms'
   * rounding (~4 u) and T's own (2 u): 4 eps. */
  {
    fk_vec3 T2[200];
    for (size_t i = 0; i < 200; i++) T2[i] = S.T[i];
    T2[0] = T2[1] = T2[100] = (fk_vec3){0, 0, 0};
    CHECK(fk_rmf_compute(S.x, T2, 200, S.N[0], r, s) == FK_OK);
    CHECK(fabs(fk_vec3_dot(r[0], S.T[2])) <= 4 * DBL_EPSILON);
    /* the identity step: two reflections in u1 (2 x 6 u) and the
     * projection and normalisation (8 u): 10 eps */
    CHECK(fk_vec3_dist(r[100], r[99]) <= 10 * DBL_EPSILON);
    fk_vec3 P;
    fk_vec3_unit(fk_vec3_sub(S.N[0], fk_vec3_scale(S.T[2], fk_vec3_dot(S.N[0], S.T[2]))), &P);
    const double psi_lead = angle_about(S.T[2], helix_rmf(S.t[2]), P);
    const fk_vec3 r99 = turn_about(S.T[99], psi_lead, helix_rmf(S.t[99]));
    const fk_vec3 r101 = reference_step(S.x[100], S.x[101], S.T[99], S.T[101], r99);
    const double psi_after = angle_about(S.T[101], helix_rmf(S.t[101]), r101);
    const double tol = 2 * helix_dr_truncation(199, HELIX_W * (S.t[1] - S.t[0])) +
                       rmf_rounding(200) + 16 * DBL_EPSILON;
    double d = 0, o = 0;
    size_t bad = 0;
    for (size_t i = 2; i < 200; i++) {
      const double got = fk_vec3_dist(r[i], S.r[i]);
      const double want = i < 100 ? 2 * fabs(sin(psi_lead / 2))
                          : i == 100 ? fk_vec3_dist(r99, helix_rmf(S.t[100]))
                                     : 2 * fabs(sin(psi_after / 2));
      if (!(fabs(got - want) <= tol)) {
        if (!bad) CHECK_NEAR(got, want, tol);
        bad++;
      }
      d = fmax(d, got);
      if (i != 100) o = fmax(o, fabs(fk_vec3_dot(r[i], S.T[i])));
    }
    printf("zero tangents at samples 0, 1, 100: |r - r_full| as derived at every sample "
           "(psi_lead %.3e, psi_after %.3e, the largest %.3e at sample 100, whose r is still "
           "normal to T99; bound on the difference %.1e)\n", psi_lead, psi_after, d, tol);
    CHECK(bad == 0);
    CHECK(o <= 4 * DBL_EPSILON);
  }
  /* holonomy */
  {
    const fk_vec3 z = {0, 0, 2}, x = {3, 0, 0};
    const double a = 0.3;
    const fk_vec3 ra = {cos(a), sin(a), 0}, rb = {cos(a), -sin(a), 5};
    CHECK_NEAR(fk_rmf_holonomy(z, x, z, ra), a, 2 * DBL_EPSILON);
    CHECK_NEAR(fk_rmf_holonomy(z, x, z, rb), -a, 2 * DBL_EPSILON);
    CHECK(fk_rmf_holonomy(z, x, z, fk_vec3_neg(x)) == FK_PI);
    CHECK(fk_rmf_holonomy(z, x, z, (fk_vec3){-1, -0.0, 0}) == FK_PI);
    CHECK(isnan(fk_rmf_holonomy(z, (fk_vec3){0, 0, 0}, z, x)));
    CHECK(isnan(fk_rmf_holonomy(z, x, z, z)));
    CHECK(isnan(fk_rmf_holonomy(z, x, fk_vec3_neg(z), x)));
    CHECK(isnan(fk_rmf_holonomy((fk_vec3){0, 0, 0}, x, z, x)));
    /* an end tangent off by d = 1e-4 rad about x. rt is ra turned with
     * the tangent (R_x(d)), and the smallest rotation taking zt back to z
     * is R_x(-d): carried back exactly, so the angle is a but for
     * rounding (cos d, sin d and the products: ~3 u per component; the
     * carrying, with k = zt x z of size d: ~3 u; atan2: 1 ulp): 4 eps. An
     * rn left where it is, ra itself, is carried to R_x(-d) ra =
     * (cos a, sin a cos d, -sin a sin d), whose part normal to z makes the
     * angle atan2(sin a cos d, cos a) = a - O(d^2) (rmf.h's O(delta^2)). */
    const double d = 1e-4;
    const fk_vec3 zt = {0, -sin(d), cos(d)};
    const fk_vec3 rt = {cos(a), sin(a) * cos(d), sin(a) * sin(d)}; /* ra turned with z */
    CHECK_NEAR(fk_rmf_holonomy(z, x, zt, rt), a, 4 * DBL_EPSILON);
    CHECK_NEAR(fk_rmf_holonomy(z, x, zt, ra), atan2(sin(a) * cos(d), cos(a)), 4 * DBL_EPSILON);
  }
  /* twist: NULL-safe, zeros where degenerate */
  {
    double tw[3] = {5, 5, 5};
    fk_rmf_twist(NULL, S.N, S.r, NULL, 3, tw);
    CHECK(tw[0] == 5);
    unsigned char deg[3] = {0, 1, 0};
    fk_rmf_twist(S.T, S.N, S.r, deg, 3, tw);
    /* theta_0: r[0] is N(0) projected and normalised (N(0) . T(0) ~ u): a
     * few u from N(0), and atan2 of it: 4 eps. theta_2 = tau s(t_2) (the
     * helix) to two steps' truncation, their rounding and the angle's. */
    CHECK(tw[1] == 0.0);
    CHECK_NEAR(tw[0], 0.0, 4 * DBL_EPSILON);
    CHECK_NEAR(tw[2], HELIX_TAU * HELIX_W * S.t[2],
               helix_dr_truncation(2, HELIX_W * S.t[1]) + rmf_rounding(2) + 4 * DBL_EPSILON);
  }
  samples_free(&S);
}

/* ---- the pipeline: fk_frames_compute's output ---------------------------- */

/* What the RMF of computed frames can be off by, in angle about T, at the
 * end of n samples, beyond its own truncation and rounding: the start r0 =
 * N[0] is off by the frame's bars at 0 (fe0 + te0); a tangent off by dT at
 * an inner sample changes the turn of its two steps by the area it adds
 * to the tangents' path on the sphere, <= |dT| kappa (2 h), so all of them
 * by <= 2 max te integral kappa ds; the end tangent's own error tilts r
 * by <= te_end. The frames' bars (frame_error >= |dN|, |dB|,
 * tangent_error >= |dT|, checked honest in test_frames) are the inputs'
 * error bounds here. */
static double rmf_input_error(const fk_frames *f, double kappa_length) {
  double te = 0;
  for (size_t i = 0; i < f->n; i++) te = fmax(te, f->tangent_error[i]);
  return f->frame_error[0] + f->tangent_error[0] + 2 * te * kappa_length +
         f->tangent_error[f->n - 1];
}

/* integral of kappa ds over [t0, t1] from the exact jet (midpoints). */
static double kappa_length(jet_fn jet, const double *p, double t0, double t1, size_t m) {
  double sum = 0;
  for (size_t i = 0; i < m; i++) {
    double k, tau, v, vt;
    frenet_scalars(jet, p, t0 + (t1 - t0) * ((double)i + 0.5) / (double)m, &k, &tau, &v, &vt);
    sum += k * v;
  }
  return sum * (t1 - t0) / (double)m;
}

static void test_pipeline(void) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[FK_CURVE_MAX_PARAMS];
  fk_curve_default_params(c, p);
  const double a = p[0], cc = p[2], tau = cc / (a * a + cc * cc), w = sqrt(a * a + cc * cc);
  CHECK(a == 1 && p[1] == 1 && cc == 0.5); /* the closed forms above */
  fk_frames f;
  const size_t n = 4000;
  CHECK(fk_frames_compute(c->alpha, p, 0, 4 * FK_PI, n, 8, &f, NULL) == FK_OK);
  fk_vec3 *r = malloc(f.n * sizeof *r);
  double *tw = malloc(f.n * sizeof *tw);
  CHECK(fk_rmf_compute(f.point, f.T, f.n, f.N[0], r, NULL) == FK_OK);
  fk_rmf_twist(f.T, f.N, r, f.degenerate, f.n, tw);
  /* theta = tau s: the slope over the exact arclength s = |alpha'| t; each
   * end's theta is off by N's bar and r's error (rmf_input_error, the
   * truncation, the rounding) */
  const double len = w * (f.t[f.n - 1] - f.t[0]);
  const double slope = (tw[f.n - 1] - tw[0]) / len;
  const double tol = (f.frame_error[0] + f.frame_error[f.n - 1] +
                      rmf_input_error(&f, HELIX_KAPPA * len) +
                      helix_dr_truncation(n - 1, w * (f.t[1] - f.t[0])) + rmf_rounding(n) +
                      8 * DBL_EPSILON) / len;
  printf("pipeline helix: twist slope %.17g (tau %.17g; bound %.1e)\n", slope, tau, tol);
  CHECK_NEAR(slope, tau, tol);
  fk_inflection inf[1];
  CHECK(fk_find_inflections(f.t, f.curvature, f.curvature_error, f.N, f.degenerate, f.n, inf,
                            1) == 0);
  free(r); free(tw);
  fk_frames_free(&f);

  c = fk_catalog_find("viviani");
  fk_curve_default_params(c, p);
  CHECK(p[0] == 1); /* viviani_jet's a */
  CHECK(fk_frames_compute(c->alpha, p, 0, 4 * FK_PI, n, 8, &f, NULL) == FK_OK);
  r = malloc(f.n * sizeof *r);
  CHECK(fk_rmf_compute(f.point, f.T, f.n, f.N[0], r, NULL) == FK_OK);
  const double h = fk_rmf_holonomy(f.T[0], r[0], f.T[f.n - 1], r[f.n - 1]);
  double scale;
  const double E = dr_truncation(viviani_jet, p, 0, 4 * FK_PI, n, &scale);
  const double htol = fabs(E) * (1 + RMF_REL_REMAINDER) +
                      rmf_input_error(&f, kappa_length(viviani_jet, p, 0, 4 * FK_PI, 4000)) +
                      rmf_rounding(n) + 8 * DBL_EPSILON;
  printf("pipeline viviani: holonomy %.3e (bound %.1e)\n", h, htol);
  CHECK_NEAR(h, 0.0, htol);
  CHECK(fk_find_inflections(f.t, f.curvature, f.curvature_error, f.N, f.degenerate, f.n, inf,
                            1) == 0);
  free(r);
  fk_frames_free(&f);
}

int main(void) {
  test_circle();
  test_helix();
  const double pv[1] = {1.0};
  /* Viviani's holonomy is 0 and so is its derived truncation (also from
   * t = 1, off the curve's symmetry about t = 0): rounding alone. The
   * trefoil's is not: its error is the derived E(n), 4th order. */
  test_closed("viviani", viviani_jet, pv, 4 * FK_PI, 0);
  test_closed("viviani from t = 1", viviani_jet, pv, 4 * FK_PI, 1);
  test_closed("trefoil", trefoil_jet, NULL, 2 * FK_PI, 0);
  test_rmf_across_inflection();
  test_inflections();
  test_edges();
  test_pipeline();
  return fk_check_failures();
}
