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
 * the trapezoid rule with m nodes (periodic: geometric convergence). */
static double minus_total_torsion(jet_fn jet, const double *p, double period, size_t m,
                                  double *total, double *kappa_min) {
  double sum = 0.0, kmin = INFINITY;
  for (size_t j = 0; j < m; j++) {
    fk_vec3 x, T, N;
    double k, tau, v;
    unsigned char deg;
    frame_at(jet, p, period * (double)j / (double)m, &x, &T, &N, &k, &tau, &v, &deg);
    sum += tau * v;
    kmin = fmin(kmin, k);
  }
  const double I = sum * period / (double)m;
  if (total) *total = I;
  if (kappa_min) *kappa_min = kmin;
  double h = fmod(-I, 2 * FK_PI);
  if (h > FK_PI) h -= 2 * FK_PI;
  if (h <= -FK_PI) h += 2 * FK_PI;
  return h;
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

static void test_closed(const char *name, jet_fn jet, const double *p, double period,
                        double t0, double tol_4000, int check_order) {
  double total, kmin, total_half;
  const double want = minus_total_torsion(jet, p, period, 20000, &total, &kmin);
  minus_total_torsion(jet, p, period, 10000, &total_half, NULL);
  printf("%s: total torsion %.17g (%.1e from half the nodes), min kappa %.3g, "
         "holonomy %.17g\n",
         name, total, fabs(total - total_half), kmin, want);
  CHECK(kmin > 0.0); /* the Frenet frame exists all the way round */
  CHECK(fabs(total - total_half) <= 1e-12);
  const double e1 = fabs(ang_diff(holonomy_of(jet, p, t0, period, 2000), want));
  const double e2 = fabs(ang_diff(holonomy_of(jet, p, t0, period, 4000), want));
  printf("%s: holonomy error %.3e (n = 2000), %.3e (n = 4000)\n", name, e1, e2);
  CHECK(e2 <= tol_4000);
  CHECK(e1 <= 20 * tol_4000);
  if (check_order) CHECK(e1 / e2 > 12 && e1 / e2 < 20); /* fourth order */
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
    double d = 0;
    for (size_t i = 0; i < S.n; i++) d = fmax(d, fk_vec3_dist(r[i], S.r[i]));
    CHECK(d <= 1e-14);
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
    CHECK(fk_vec3_dist(r[200], S.r[199]) <= 1e-14);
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
   * zeros take the first tangent. The frame stays orthonormal and close to
   * the one with every tangent: the carried tangent is off by ~kappa h
   * (h = 0.035 here, kappa = 0.8), so the error is first order near the gap
   * (measured 4.7e-3, from the two leading zeros) instead of h^4. */
  {
    fk_vec3 T2[200];
    for (size_t i = 0; i < 200; i++) T2[i] = S.T[i];
    T2[0] = T2[1] = T2[100] = (fk_vec3){0, 0, 0};
    CHECK(fk_rmf_compute(S.x, T2, 200, S.N[0], r, s) == FK_OK);
    CHECK(fk_vec3_dot(r[0], S.T[2]) <= 2 * DBL_EPSILON);
    CHECK(fk_vec3_dist(r[100], r[99]) <= 1e-14 + fk_vec3_dist(S.r[100], S.r[99]));
    double d = 0, o = 0;
    for (size_t i = 2; i < 200; i++) {
      d = fmax(d, fk_vec3_dist(r[i], S.r[i]));
      if (i != 100) o = fmax(o, fabs(fk_vec3_dot(r[i], S.T[i])));
    }
    printf("zero tangents at samples 0, 1, 100: max |r - r_full| = %.2e\n", d);
    CHECK(o <= 4 * DBL_EPSILON);
    CHECK(d <= 1e-2);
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
    /* an end tangent off by 1e-4 rad about x: ra carried with it moves the
     * angle by O(1e-8) only */
    const double d = 1e-4;
    const fk_vec3 zt = {0, -sin(d), cos(d)};
    const fk_vec3 rt = {cos(a), sin(a) * cos(d), sin(a) * sin(d)}; /* ra turned with z */
    CHECK_NEAR(fk_rmf_holonomy(z, x, zt, rt), a, 1e-8);
  }
  /* twist: NULL-safe, zeros where degenerate */
  {
    double tw[3] = {5, 5, 5};
    fk_rmf_twist(NULL, S.N, S.r, NULL, 3, tw);
    CHECK(tw[0] == 5);
    unsigned char deg[3] = {0, 1, 0};
    fk_rmf_twist(S.T, S.N, S.r, deg, 3, tw);
    CHECK(tw[1] == 0.0 && fabs(tw[0]) <= 1e-15 && fabs(tw[2]) < 0.1);
  }
  samples_free(&S);
}

/* ---- the pipeline: fk_frames_compute's output ---------------------------- */

static void test_pipeline(void) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[FK_CURVE_MAX_PARAMS];
  fk_curve_default_params(c, p);
  const double a = p[0], cc = p[2], tau = cc / (a * a + cc * cc);
  fk_frames f;
  CHECK(fk_frames_compute(c->alpha, p, 0, 4 * FK_PI, 4000, 8, &f, NULL) == FK_OK);
  fk_vec3 *r = malloc(f.n * sizeof *r);
  double *tw = malloc(f.n * sizeof *tw);
  CHECK(fk_rmf_compute(f.point, f.T, f.n, f.N[0], r, NULL) == FK_OK);
  fk_rmf_twist(f.T, f.N, r, f.degenerate, f.n, tw);
  const double slope = (tw[f.n - 1] - tw[0]) / (f.arclength[f.n - 1] - f.arclength[0]);
  printf("pipeline helix: twist slope %.17g (tau %.17g)\n", slope, tau);
  CHECK_NEAR(slope, tau, 1e-6);
  fk_inflection inf[1];
  CHECK(fk_find_inflections(f.t, f.curvature, f.curvature_error, f.N, f.degenerate, f.n, inf,
                            1) == 0);
  free(r); free(tw);
  fk_frames_free(&f);

  c = fk_catalog_find("viviani");
  fk_curve_default_params(c, p);
  CHECK(fk_frames_compute(c->alpha, p, 0, 4 * FK_PI, 4000, 8, &f, NULL) == FK_OK);
  r = malloc(f.n * sizeof *r);
  CHECK(fk_rmf_compute(f.point, f.T, f.n, f.N[0], r, NULL) == FK_OK);
  const double h = fk_rmf_holonomy(f.T[0], r[0], f.T[f.n - 1], r[f.n - 1]);
  printf("pipeline viviani: holonomy %.3e\n", h);
  CHECK_NEAR(h, 0.0, 1e-6);
  CHECK(fk_find_inflections(f.t, f.curvature, f.curvature_error, f.N, f.degenerate, f.n, inf,
                            1) == 0);
  free(r);
  fk_frames_free(&f);
}

int main(void) {
  test_circle();
  test_helix();
  const double pv[1] = {1.0};
  /* Viviani: the computed holonomy is 0 to rounding at n = 2000 and 4000
   * (measured 1e-15 to 4e-15), also when the samples start at t = 1, off
   * the curve's symmetry about t = 0, so the truncation error does not
   * show and no order can be checked there; tolerance 1e-13, ~25x.
   * The trefoil: 4.6e-12 and 2.9e-13 measured, a ratio of 15.9;
   * tolerance 1e-11, ~30x. */
  test_closed("viviani", viviani_jet, pv, 4 * FK_PI, 0, 1e-13, 0);
  test_closed("viviani from t = 1", viviani_jet, pv, 4 * FK_PI, 1, 1e-13, 0);
  test_closed("trefoil", trefoil_jet, NULL, 2 * FK_PI, 0, 1e-11, 1);
  test_rmf_across_inflection();
  test_inflections();
  test_edges();
  test_pipeline();
  return fk_check_failures();
}
