/* test_surface.c -- x(u, v) = gamma(u) beta(v) and the named surfaces of
 * section 23.7, against closed forms: rotations keep |beta(v)|, the sine
 * surface's tangents by hand, tangents by fine differences of the chart.
 * Every tolerance is a bound derived from the rounding and truncation of
 * the routes compared (section "what the differences can be off by"). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "exact_stencils.h"
#include "frenetkit/diff.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/so3.h"
#include "frenetkit/step.h"
#include "frenetkit/surface.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON

static fk_vec3 line_x(double v, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(v, 0, 0);
}

static fk_vec3 helix_5_10(double v, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(cos(5 * v), sin(5 * v), 10 * v);
}

static fk_vec3 bad_beta(double v, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(v > 0.5 ? NAN : v, 0, 0);
}

/* gamma(u) beta(v) evaluated independently of surface.c: the matrix
 * expA (Rodrigues, fk_so3_exp) instead of the quaternion rotation. */
static fk_vec3 chart_by_matrix(const fk_curve *g, fk_alpha_fn beta, double u, double v) {
  return fk_mat3_mulv(fk_so3_exp(g->alpha(u, NULL)), beta(v, NULL));
}

/* The chart as an fk_surface_fn: gamma = Figure 23.1's curve, beta = helix. */
static fk_vec3 chart_23_9(double u, double v, const void *ctx) {
  (void)ctx;
  return fk_quat_rotate(fk_so3_exp_quat(fk_rotcurve_figure_23_1.alpha(u, NULL)),
                        helix_5_10(v, NULL));
}

static fk_vec3 chart_23_1(double u, double v) {
  return chart_by_matrix(&fk_rotcurve_figure_23_1, line_x, u, v);
}
static fk_vec3 chart_23_9m(double u, double v) {
  return chart_by_matrix(&fk_rotcurve_figure_23_1, helix_5_10, u, v);
}

static const fk_quat Q23_3 = {0.70710678118654752440, 0, 0.5, 0.5};

static fk_vec3 sine(double u, double v) { return fk_vec3_make(sin(u), sin(v), sin(u + v)); }

static fk_vec3 chart_23_3(double u, double v) {
  return fk_mat3_mulv(fk_quat_to_mat3(Q23_3), sine(u, v));
}

/* surface.c's own chart of Figure 23.3, for its steps */
static fk_vec3 rotated_sine(double u, double v, const void *ctx) {
  (void)ctx;
  return fk_quat_rotate(Q23_3, sine(u, v));
}

/* ---- what the differences can be off by -----------------------------------
 * surface.c takes each tangent as D_h f = (1/h) sum_j w_j f(t + j h), the
 * first-derivative stencil of order p = FK_SURFACE_DIFF_ORDER on -r..r
 * (r = p/2; the weights from exact_stencils.h), at h = the library's step of
 * the curve differentiated; the steps are recomputed here from the same
 * functions. Errors are vector norms; eps = 2u. */

static fk_diff g_diff;              /* the surface's differentiator */
static const fk_exact_stencil *g_w; /* its weights */
static double g_sum_w;              /* sum_j |w_j| (11/6 at order 6) */

/* Rounding of D_h: values with errors <= ef and size <= F give
 * |sum_j w_j e_j| <= S ef (S = sum |w_j|), and the sum's own arithmetic
 * (per symmetric pair a difference, a product, an accumulation: 3 u
 * relative to S F) adds S 2 eps F; all divided by h. The rounding of the
 * nodes is removed by diff.c to first order (diff.h). */
static double d_rounding(double ef, double F, double h) {
  return g_sum_w * (ef + 2 * EPS * F) / h;
}

/* On a sinusoid the stencil is exact up to a factor: with odd weights,
 * D_h sin(w t + c) = s(w h) d/dt sin(w t + c), s(x) = sum_j w_j sin(j x) / x.
 * |s(x) - 1|, plus 8 eps for rounding (terms <= S in size). */
static double sinusoid_factor_error(double x) {
  double sum = 0;
  for (int j = 1; j <= g_w->half_width; j++) sum += 2 * g_w->w[j] * sin(j * x);
  return fabs(sum / x - 1) + 8 * EPS;
}

/* Figure 23.1's rotation curve as a Fourier series. alpha(u) = cos u A1 +
 * sin u A2 (A1 = 0.9 A[e2], A2 = 0.27 A[e3]) is a trigonometric polynomial
 * of degree 1, so gamma(u) = expA[alpha(u)] = sum_n G_n e^(i n u) with
 * |G_n| <~ (0.47)^n / n! (1e-25 at n = 20): the DFT of 64 samples gives the
 * G_n to rounding (~2 eps each; aliasing from |n| >= 64 is below 1e-100).
 * On e^(i n u) a central stencil is again exact up to a factor, so the
 * truncation error of D_h on u -> gamma(u) b is bounded by
 *   sum_(n != 0) |n| |s(n h) - 1| |G_n b| = 2 sum_(n > 0) ...  (G_-n = conj G_n),
 * and that of the chart's plain central difference (f(u + d) - f(u - d)) /
 * 2d by 2 sum_(n > 0) n |1 - sin(n d) / (n d)| |G_n b|: the truncation
 * orders of the chapter's methods, with the curve's own derivatives. */
#define GAMMA_SAMPLES 64
#define GAMMA_MODES 24
static double g_re[GAMMA_MODES + 1][3][3], g_im[GAMMA_MODES + 1][3][3];

static void gamma_fourier(void) {
  memset(g_re, 0, sizeof g_re);
  memset(g_im, 0, sizeof g_im);
  for (int m = 0; m < GAMMA_SAMPLES; m++) {
    const double u = 2 * FK_PI * m / GAMMA_SAMPLES;
    const fk_mat3 G = fk_so3_exp(fk_rotcurve_figure_23_1.alpha(u, NULL));
    for (int n = 0; n <= GAMMA_MODES; n++)
      for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) {
          g_re[n][i][k] += G.m[i][k] * cos(n * u) / GAMMA_SAMPLES;
          g_im[n][i][k] -= G.m[i][k] * sin(n * u) / GAMMA_SAMPLES;
        }
  }
}

/* |G_n b| (a complex vector), plus the DFT's rounding (2 eps per entry). */
static double coef_norm(int n, fk_vec3 b) {
  const double bb[3] = {b.x, b.y, b.z};
  double s2 = 0;
  for (int i = 0; i < 3; i++) {
    double re = 0, im = 0;
    for (int k = 0; k < 3; k++) {
      re += g_re[n][i][k] * bb[k];
      im += g_im[n][i][k] * bb[k];
    }
    s2 += re * re + im * im;
  }
  return sqrt(s2) + 2 * EPS * (fabs(b.x) + fabs(b.y) + fabs(b.z));
}

/* Truncation of surface.c's D_h on u -> gamma(u) b. */
static double gamma_d_truncation(double h, fk_vec3 b) {
  double t = 0;
  for (int n = 1; n <= GAMMA_MODES; n++) t += 2 * n * sinusoid_factor_error(n * h) * coef_norm(n, b);
  return t;
}

/* Truncation of the plain central difference of step d on u -> gamma(u) b
 * (1 - sinc x <= x^2 / 6). */
static double gamma_fd_truncation(double d, fk_vec3 b) {
  double t = 0;
  for (int n = 1; n <= GAMMA_MODES; n++) t += 2 * n * (n * d) * (n * d) / 6 * coef_norm(n, b);
  return t;
}

/* Rounding of the values: fk_quat_rotate is within 6 eps |w| (quat.h) and
 * the expA-quaternion of alpha within ~2 eps per component, which turns
 * the rotation by <= 8 eps: 14 eps |b| for gamma(u) b by quaternions. The
 * matrix route: fk_so3_exp's entries within 8 eps (so3.h), so 24 eps in
 * 2-norm, the product's 3-term sums 2.6 eps: 27 eps |b|. beta's own
 * rounding (cos, sin within an ulp, 10 v one rounding): 2 eps |beta|. */
#define QUAT_ROUTE_EPS (14 * EPS)
#define MATRIX_ROUTE_EPS (27 * EPS)
#define BETA_EPS (2 * EPS)

/* The step surface.c's deriv1 takes at t: fk_step_jet of size max(1, |t|). */
static double library_step(fk_alpha_fn f, const void *ctx, double t) {
  fk_jet j;
  return fk_step_jet(&g_diff, f, ctx, t, fabs(t) > 1 ? fabs(t) : 1, &j) >= 0 ? j.h : NAN;
}

/* u -> gamma(u) e_k, surface.c's column curve, for its step. */
typedef struct column_ctx { int k; } column_ctx;
static fk_vec3 column_curve(double u, const void *ctx) {
  const column_ctx *c = ctx;
  return fk_rotcurve_column(fk_so3_exp_quat(fk_rotcurve_figure_23_1.alpha(u, NULL)), c->k);
}
static double column_step(double u, int k) {
  const column_ctx c = {k};
  return library_step(column_curve, &c, u);
}

/* A chart with one parameter fixed, as surface.c's slices, for their steps. */
typedef struct slice_ctx { fk_surface_fn f; double fixed; } slice_ctx;
static fk_vec3 slice_u(double u, const void *ctx) {
  const slice_ctx *s = ctx;
  return s->f(u, s->fixed, NULL);
}
static fk_vec3 slice_v(double v, const void *ctx) {
  const slice_ctx *s = ctx;
  return s->f(s->fixed, v, NULL);
}
static double slice_u_step(fk_surface_fn f, double u, double v) {
  const slice_ctx c = {f, v};
  return library_step(slice_u, &c, u);
}
static double slice_v_step(fk_surface_fn f, double u, double v) {
  const slice_ctx c = {f, u};
  return library_step(slice_v, &c, v);
}

/* The normal from tangents with errors <= eu, ev: n' - n = du x xv' +
 * xu x dv, so |n' - n| <= eu (|xv| + ev) + |xu| ev, and |a/|a| - b/|b|| <=
 * 2 |a - b| / |b|; plus the cross product's and the normalisation's
 * rounding (4 eps). First order in the magnitudes of xu, xv, which are
 * taken from the chart's differences (within 1e-8 of the true ones). */
static double normal_error(fk_vec3 xu, double eu, fk_vec3 xv, double ev) {
  const double n = fk_vec3_norm(fk_vec3_cross(xu, xv));
  return 2 * (eu * (fk_vec3_norm(xv) + ev) + fk_vec3_norm(xu) * ev) / n + 4 * EPS;
}

/* The bounds on a route's tangents at grid point (i, j). */
typedef struct tangent_err { double eu, ev; } tangent_err;
typedef tangent_err (*route_err_fn)(const fk_surface *s, size_t i, size_t j);

/* The chart's plain central differences of step d = 1e-6, an independent
 * truth for the tangents: per parameter, |x_fd - x_u| <= truncation + e_c /
 * d (e_c the chart's rounding); its unit vector is then within 2 |x_fd -
 * x_u| / |x_fd| of the true one (the nodes u +- d are rounded, which moves
 * x_fd along x_u, not its direction, to first order). */
#define FD_STEP 1e-6
typedef struct fd_truth {
  fk_vec3 (*chart)(double, double);
  double (*err_u)(double u, double v); /* bound on |x_fd - x_u| */
  double (*err_v)(double u, double v);
} fd_truth;

/* |N . t| <= |N - N_true| + |t - t_true| for the chart's unit tangents t
 * at every regular point, with the library's normal error from its
 * route's tangent bounds. Returns the worst |N . t| / bound. */
static double normal_vs_tangents(const fk_surface *s, route_err_fn route, fd_truth fd,
                                 double *tol_max) {
  double worst = 0;
  *tol_max = 0;
  const double d = FD_STEP;
  size_t bad = 0;
  for (size_t j = 0; j < s->nv; j++)
    for (size_t i = 0; i < s->nu; i++) {
      size_t k = fk_surface_index(s, i, j);
      if (s->singular[k]) continue;
      double u = s->u[i], v = s->v[j];
      fk_vec3 xu = fk_vec3_scale(fk_vec3_sub(fd.chart(u + d, v), fd.chart(u - d, v)), 0.5 / d);
      fk_vec3 xv = fk_vec3_scale(fk_vec3_sub(fd.chart(u, v + d), fd.chart(u, v - d)), 0.5 / d);
      fk_vec3 tu, tv;
      fk_vec3_unit(xu, &tu);
      fk_vec3_unit(xv, &tv);
      const tangent_err e = route(s, i, j);
      const double eN = normal_error(xu, e.eu, xv, e.ev);
      const double tol_u = eN + 2 * fd.err_u(u, v) / fk_vec3_norm(xu) + 2 * EPS;
      const double tol_v = eN + 2 * fd.err_v(u, v) / fk_vec3_norm(xv) + 2 * EPS;
      const double a = fabs(fk_vec3_dot(s->normal[k], tu)), b = fabs(fk_vec3_dot(s->normal[k], tv));
      if (!(a <= tol_u) || !(b <= tol_v)) {
        if (!bad) printf("  (u, v) = (%g, %g): |N . t_u| = %.2e (bound %.2e), |N . t_v| = %.2e "
                         "(bound %.2e)\n", u, v, a, tol_u, b, tol_v);
        bad++;
      }
      worst = fmax(worst, fmax(a / tol_u, b / tol_v));
      *tol_max = fmax(*tol_max, fmax(tol_u, tol_v));
      /* |normal| = 1: two roundings of the normalisation and the norm */
      CHECK_NEAR(fk_vec3_norm(s->normal[k]), 1, 2 * EPS);
    }
  CHECK(bad == 0);
  return worst;
}

static void test_names(void) {
  CHECK(fk_surface_name_count() == 3);
  const char *want[] = {"figure_23_1", "figure_23_9", "figure_23_3"};
  for (int i = 0; i < 3; i++) {
    CHECK(strcmp(fk_surface_name_at(i), want[i]) == 0);
    CHECK(fk_surface_summary(want[i]) != NULL);
  }
  CHECK(fk_surface_name_at(3) == NULL && fk_surface_name_at(-1) == NULL);
  CHECK(fk_surface_summary("nope") == NULL);
  fk_surface s;
  CHECK(fk_surface_named("nope", &s, 5, 5) == FK_EINVAL && s.point == NULL);
  CHECK(fk_surface_named(NULL, &s, 5, 5) == FK_EINVAL);
  CHECK(fk_surface_named("figure_23_1", &s, 1, 5) == FK_EINVAL && s.point == NULL);
  CHECK(fk_surface_named("figure_23_1", &s, 5, 1) == FK_EINVAL);
  CHECK(fk_surface_named("figure_23_1", NULL, 5, 5) == FK_EINVAL);
  CHECK(fk_surface_named("figure_23_3", &s, 100000, 100001) == FK_EINVAL);
}

static void test_errors(void) {
  fk_surface s;
  const double out[2] = {1.1, 0.5}; /* leaves B3(pi): refused */
  CHECK(fk_surface_sample(&fk_rotcurve_ellipse, out, -FK_PI, FK_PI, 11, line_x, NULL, -1, 1, 5,
                          &s) == FK_EINVAL);
  CHECK(s.point == NULL && s.nu == 0);
  CHECK(fk_surface_sample(&fk_rotcurve_ellipse, NULL, -FK_PI, FK_PI, 11, bad_beta, NULL, -1, 1,
                          5, &s) == FK_ENONFINITE);
  CHECK(s.point == NULL);
  CHECK(fk_surface_sample(&fk_rotcurve_ellipse, NULL, 1, 1, 11, line_x, NULL, -1, 1, 5, &s) ==
        FK_EINVAL);
  CHECK(fk_surface_sample(NULL, NULL, 0, 1, 11, line_x, NULL, -1, 1, 5, &s) == FK_EINVAL);
  CHECK(fk_surface_sample(&fk_rotcurve_ellipse, NULL, 0, 1, 11, NULL, NULL, -1, 1, 5, &s) ==
        FK_EINVAL);
  CHECK(fk_surface_sample_fn(NULL, NULL, 0, 1, 11, -1, 1, 5, &s) == FK_EINVAL);
  fk_surface_free(&s);
  fk_surface_free(NULL);
}

/* ---- the route bounds of each named surface ------------------------------ */

/* fk_surface_sample's column route (surface.c): x_u = sum_k beta_k D[c_k]
 * with c_k(u) = gamma(u) e_k, each at its own step; x_v = R[q(u)] D[beta].
 * The sum over k rounds by <= 2 eps sum_k |beta_k| |c_k'| (|c_k'| <=
 * 2 sum_n n |G_n e_k|). */
static double column_route_eu(double u, fk_vec3 b) {
  const double bk[3] = {b.x, b.y, b.z};
  double e = 0;
  for (int k = 0; k < 3; k++) {
    if (bk[k] == 0) continue; /* an exact zero times the column: exactly 0 */
    const fk_vec3 ek = fk_vec3_make(k == 0, k == 1, k == 2);
    const double h = column_step(u, k);
    double ck1 = 0;
    for (int n = 1; n <= GAMMA_MODES; n++) ck1 += 2 * n * coef_norm(n, ek);
    e += fabs(bk[k]) * (gamma_d_truncation(h, ek) + d_rounding(QUAT_ROUTE_EPS, 1, h) +
                        2 * EPS * ck1);
  }
  return e;
}

/* Figure 23.1 (column route, beta = (v, 0, 0)). x_v = R[q] D[line]: the
 * stencil is exact on a line; the line's step is c_6 1e3 = 32 (diff.h: a
 * straight line's scale is clamped to 1e3), so the nodes reach |v| + 3 h
 * and the sum rounds by S 2 eps (|v| + 3 h) / h <= 11 eps; the rotation
 * adds 14 eps. */
#define LINE_XV_ERR (25 * EPS)
static tangent_err route_23_1(const fk_surface *s, size_t i, size_t j) {
  return (tangent_err){column_route_eu(s->u[i], line_x(s->v[j], NULL)), LINE_XV_ERR};
}

/* beta = helix_5_10 = (cos 5v, sin 5v, 10 v): D_h is exact on 10 v and
 * scales the sinusoids by s(5 h), an error of 5 |s(5 h) - 1| in beta'; its
 * values, of size <= |beta(v)| + 3 h |beta'|max, are rounded by BETA_EPS. */
static double helix_d_err(double v, double h) {
  const double F = sqrt(1 + 100 * (fabs(v) + 3 * h) * (fabs(v) + 3 * h));
  return 5 * sinusoid_factor_error(5 * h) + d_rounding(BETA_EPS * F, F, h);
}
static double helix_speed(double v) { (void)v; return sqrt(125.0); }

/* Figure 23.9, column route. */
static tangent_err route_23_9_columns(const fk_surface *s, size_t i, size_t j) {
  const double v = s->v[j], h = library_step(helix_5_10, NULL, v);
  return (tangent_err){column_route_eu(s->u[i], helix_5_10(v, NULL)),
                       helix_d_err(v, h) + QUAT_ROUTE_EPS * helix_speed(v)};
}

/* Figure 23.9 by fk_surface_sample_fn on chart_23_9: the u-slice is
 * u -> gamma(u) beta(v) by quaternions, the v-slice v -> R[q] beta(v). */
static tangent_err route_23_9_chart(const fk_surface *s, size_t i, size_t j) {
  const double u = s->u[i], v = s->v[j];
  const fk_vec3 b = helix_5_10(v, NULL);
  const double nb = fk_vec3_norm(b);
  const double hu = slice_u_step(chart_23_9, u, v), hv = slice_v_step(chart_23_9, u, v);
  return (tangent_err){gamma_d_truncation(hu, b) + d_rounding(QUAT_ROUTE_EPS * nb, nb, hu),
                       helix_d_err(v, hv) + 6 * EPS * helix_speed(v) +
                           QUAT_ROUTE_EPS * helix_speed(v)};
}

/* Figure 23.3 by fk_surface_sample_fn on R[q] (sin u, sin v, sin(u + v)):
 * each slice is a constant plus sinusoids of frequency 1, so D_h gives
 * s(h) times the true tangent (the constant's differences vanish): a
 * positive factor, which leaves the normal's direction alone. What is left
 * is rounding: values of size <= sqrt3 within 6 eps |w| (the rotation) +
 * eps |w| (the sines). */
static tangent_err route_23_3(const fk_surface *s, size_t i, size_t j) {
  const double u = s->u[i], v = s->v[j], F = sqrt(3.0);
  const double hu = slice_u_step(rotated_sine, u, v), hv = slice_v_step(rotated_sine, u, v);
  return (tangent_err){d_rounding(7 * EPS * F, F, hu), d_rounding(7 * EPS * F, F, hv)};
}

/* The plain differences' own error bounds (FD_STEP), per chart. */
static double fd_err_23_1_u(double u, double v) {
  (void)u;
  const fk_vec3 b = line_x(v, NULL);
  return gamma_fd_truncation(FD_STEP, b) + MATRIX_ROUTE_EPS * fk_vec3_norm(b) / FD_STEP;
}
static double fd_err_23_1_v(double u, double v) { /* exact on a line */
  (void)u;
  return MATRIX_ROUTE_EPS * (fabs(v) + FD_STEP) / FD_STEP;
}
static double fd_err_23_9_u(double u, double v) {
  (void)u;
  const fk_vec3 b = helix_5_10(v, NULL);
  return gamma_fd_truncation(FD_STEP, b) + MATRIX_ROUTE_EPS * fk_vec3_norm(b) / FD_STEP;
}
static double fd_err_23_9_v(double u, double v) { /* the sinusoids: 5 (5 d)^2 / 6 */
  (void)u;
  const double d = FD_STEP;
  return 5 * (5 * d) * (5 * d) / 6 +
         MATRIX_ROUTE_EPS * fk_vec3_norm(helix_5_10(fabs(v) + d, NULL)) / d;
}
/* the sine chart by matrix: R[q]'s entries within 9 u, 13.5 eps in 2-norm,
 * the product 2.6 eps, the sines 1: 17 eps |w|; third derivatives <= sqrt2 */
static double fd_err_23_3(double u, double v) {
  (void)u;
  (void)v;
  const double d = FD_STEP;
  return sqrt(2.0) * d * d / 6 + 17 * EPS * sqrt(3.0) / d;
}

/* Figure 23.1: |x(u, v)| = |v| (a rotation of (v, 0, 0)); x_v = gamma(u) e1
 * is a ruling, orthogonal to N; singular exactly along v = 0.
 * Tolerances: the point by quaternion against the chart by matrix, within
 * (6 + 8) eps |v| and 27 eps |v| (QUAT_ROUTE_EPS, MATRIX_ROUTE_EPS):
 * 41 eps |v|; |x| = |v| to the rotation's 6 eps |v| plus the norm's eps:
 * 7 eps |v| (a rotation is exactly norm-preserving for the rounded q: R[q]
 * divides by |q|^2). N . ruling: (x_u x x_v) . x_v,true = (x_u x dx_v) .
 * x_v,true whatever x_u is, so N . ruling <= |dx_v| (LINE_XV_ERR, 25 eps)
 * plus the normal's rounding (4 eps), the dot product's (1.5 eps) and the
 * ruling's own by matrix (27 eps): RULING_TOL = 58 eps. */
#define RULING_TOL (58 * EPS)
static void test_figure_23_1(void) {
  fk_surface s;
  const size_t nu = 121, nv = 21;
  CHECK(fk_surface_named("figure_23_1", &s, nu, nv) == FK_OK);
  CHECK(s.nu == nu && s.nv == nv && s.u[0] == 0 && s.u[nu - 1] == 2 * FK_PI);
  CHECK(s.v[0] == -1 && s.v[nv - 1] == 1 && s.v[10] == 0);
  double ruling = 0;
  for (size_t j = 0; j < nv; j++)
    for (size_t i = 0; i < nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      const double v = fabs(s.v[j]);
      CHECK(k == i * nv + j);
      CHECK_NEAR(fk_vec3_norm(s.point[k]), v, 7 * EPS * v);
      CHECK_NEAR(fk_vec3_dist(s.point[k], chart_23_1(s.u[i], s.v[j])), 0, 41 * EPS * v);
      CHECK(s.singular[k] == (j == 10));
      if (!s.singular[k]) {
        const double r = fabs(fk_vec3_dot(s.normal[k], chart_23_1(s.u[i], 1)));
        CHECK_NEAR(r, 0, RULING_TOL);
        ruling = fmax(ruling, r);
      } else {
        CHECK(fk_vec3_norm(s.normal[k]) == 0);
      }
    }
  CHECK(s.singular_count == nu);
  const fd_truth fd = {chart_23_1, fd_err_23_1_u, fd_err_23_1_v};
  double tmax;
  const double w = normal_vs_tangents(&s, route_23_1, fd, &tmax);
  printf("figure 23.1: N . ruling <= %.1f eps (bound %.0f); N . tangents <= %.2f of the bound "
         "(bounds <= %.1e)\n", ruling / EPS, RULING_TOL / EPS, w, tmax);
  fk_surface_free(&s);
  fk_surface_free(&s);
}

/* Figure 23.9: |x|^2 = |beta(v)|^2 = 1 + 100 v^2; and the O(nu + nv) column
 * route of fk_surface_sample agrees with differentiating the chart at every
 * point (fk_surface_sample_fn). Tolerances: |x| / |beta| - 1 within the
 * rotation's 6 eps, beta's 2 eps (BETA_EPS) and the norms' and the square
 * root's rounding (2 eps): 10 eps. The points of both routes are the same
 * operations on the same numbers: equal. The normals: each within its
 * route's bound (normal_error), so within their sum of each other. */
static void test_figure_23_9(void) {
  fk_surface s, g;
  const size_t nu = 41, nv = 33;
  CHECK(fk_surface_named("figure_23_9", &s, nu, nv) == FK_OK);
  CHECK(fk_surface_sample_fn(chart_23_9, NULL, 0, 2 * FK_PI, nu, -FK_PI / 5, FK_PI / 5, nv,
                             &g) == FK_OK);
  double worst = 0, tol_max = 0;
  for (size_t j = 0; j < nv; j++)
    for (size_t i = 0; i < nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      CHECK_REL(fk_vec3_norm(s.point[k]), sqrt(1 + 100 * s.v[j] * s.v[j]), 10 * EPS);
      CHECK(fk_vec3_dist(s.point[k], g.point[k]) == 0);
      CHECK(s.singular[k] == g.singular[k]);
      const double u = s.u[i], v = s.v[j], d = FD_STEP;
      const fk_vec3 xu = fk_vec3_scale(fk_vec3_sub(chart_23_9m(u + d, v), chart_23_9m(u - d, v)), 0.5 / d);
      const fk_vec3 xv = fk_vec3_scale(fk_vec3_sub(chart_23_9m(u, v + d), chart_23_9m(u, v - d)), 0.5 / d);
      const tangent_err es = route_23_9_columns(&s, i, j), eg = route_23_9_chart(&g, i, j);
      const double tol = normal_error(xu, es.eu, xv, es.ev) + normal_error(xu, eg.eu, xv, eg.ev);
      const double dn = fk_vec3_dist(s.normal[k], g.normal[k]);
      CHECK_NEAR(dn, 0, tol);
      worst = fmax(worst, dn / tol);
      tol_max = fmax(tol_max, tol);
    }
  CHECK(s.singular_count == 0);
  const fd_truth fd = {chart_23_9m, fd_err_23_9_u, fd_err_23_9_v};
  double tmax;
  const double w = normal_vs_tangents(&s, route_23_9_columns, fd, &tmax);
  printf("figure 23.9: the two routes' normals within %.2f of their bound (bounds <= %.1e); "
         "N . tangents <= %.2f of the bound (bounds <= %.1e)\n", worst, tol_max, w, tmax);
  fk_surface_free(&s);
  fk_surface_free(&g);
}

/* Figure 23.3: the points are R[q] (sin u, sin v, sin(u+v)); the tangents
 * by hand are R[q] (cos u, 0, cos(u+v)) and R[q] (0, cos v, cos(u+v)), so
 * the normal is R[q] (-cos v cos(u+v), -cos u cos(u+v), cos u cos v) /|.|,
 * which vanishes where two of cos u, cos v, cos(u+v) do: on the grid of
 * step pi/4 over [-pi, pi]^2, at (+-pi/2, +-pi/2) (4 points), (+-pi/2, 0),
 * (+-pi/2, +-pi) (6) and (0, +-pi/2), (+-pi, +-pi/2) (6): 16.
 * Tolerances: R[q]'s residual: entries within 9 u (four squares, three
 * sums, a quotient, |q|^2's own 4 u), so columns' dot products within
 * 2 sqrt3 9 u + 3 u and the determinant (cofactors = R) within
 * ||R||_F ||dR||_F + 8 u = 47 u + 8 u: 32 eps. The point: the rotation's
 * 6 eps |w| against the matrix route's 17 eps |w|: 23 eps |w|. The hand
 * normal: on this grid each cosine is 0 (cos(pi/2) = 6e-17), +-1/sqrt2 or
 * +-1, so |nn| is either <= 2 * 6e-17 (two factors vanish) or >= 1/2:
 * any threshold between tells them apart (1e-12). Its direction: the
 * cosines' and products' rounding (3 eps relative) and R[q] (17 eps), so
 * within 2 (3 + 17) eps = 40 eps; the library's within normal_error of
 * route_23_3. */
#define NN_ZERO 1e-12
#define HAND_NORMAL_ERR (40 * EPS)
static void test_figure_23_3(void) {
  fk_surface s;
  const size_t n = 9; /* nodes -pi, -3pi/4, ..., pi: all exact */
  CHECK(fk_surface_named("figure_23_3", &s, n, n) == FK_OK);
  fk_mat3 R = fk_quat_to_mat3(Q23_3);
  CHECK(fk_so3_residual(R) <= 32 * EPS);
  size_t want_singular = 0;
  double worst = 0, tol_max = 0;
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i < n; i++) {
      size_t k = fk_surface_index(&s, i, j);
      double u = s.u[i], v = s.v[j];
      CHECK_NEAR(u, -FK_PI + (double)i * FK_PI / 4, 0);
      const fk_vec3 w = sine(u, v);
      CHECK_NEAR(fk_vec3_dist(s.point[k], fk_mat3_mulv(R, w)), 0, 23 * EPS * fk_vec3_norm(w));
      fk_vec3 nn = fk_mat3_mulv(R, fk_vec3_make(-cos(v) * cos(u + v), -cos(u) * cos(u + v),
                                                cos(u) * cos(v)));
      int sing = fk_vec3_norm(nn) < NN_ZERO;
      want_singular += (size_t)sing;
      CHECK(s.singular[k] == sing);
      if (!sing) {
        fk_vec3 nu;
        fk_vec3_unit(nn, &nu);
        const fk_vec3 xu = fk_mat3_mulv(R, fk_vec3_make(cos(u), 0, cos(u + v)));
        const fk_vec3 xv = fk_mat3_mulv(R, fk_vec3_make(0, cos(v), cos(u + v)));
        const tangent_err e = route_23_3(&s, i, j);
        const double tol = normal_error(xu, e.eu, xv, e.ev) + HAND_NORMAL_ERR;
        const double d = fk_vec3_dist(s.normal[k], nu);
        CHECK_NEAR(d, 0, tol);
        worst = fmax(worst, d / tol);
        tol_max = fmax(tol_max, tol);
      }
    }
  CHECK(want_singular == 16 && s.singular_count == want_singular);
  fk_surface_free(&s);
  /* a finer grid: normals against the chart's tangents */
  CHECK(fk_surface_named("figure_23_3", &s, 64, 48) == FK_OK);
  const fd_truth fd = {chart_23_3, fd_err_23_3, fd_err_23_3};
  double tmax;
  const double w = normal_vs_tangents(&s, route_23_3, fd, &tmax);
  printf("figure 23.3: normals within %.2f of their bound on the exact grid (bounds <= %.1e); "
         "N . tangents <= %.2f of the bound (bounds <= %.1e)\n", worst, tol_max, w, tmax);
  fk_surface_free(&s);
}

/* A rotation curve from the catalog with a catalog-style beta: the ellipse
 * (23.39) at its defaults turning the helix; checks gparams and bctx. */
static fk_vec3 scaled_line(double v, const void *ctx) {
  const double *c = ctx;
  return fk_vec3_make(c[0] * v, c[1] * v, c[2] * v);
}

static void test_params(void) {
  fk_surface s;
  const double ab[2] = {0.5, 0.25}, dir[3] = {0, 2, 0};
  CHECK(fk_surface_sample(&fk_rotcurve_ellipse, ab, -FK_PI, FK_PI, 31, scaled_line, dir, 0, 1, 7,
                          &s) == FK_OK);
  for (size_t j = 0; j < s.nv; j++)
    for (size_t i = 0; i < s.nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      fk_vec3 a = fk_rotcurve_ellipse.alpha(s.u[i], ab);
      fk_vec3 want = fk_mat3_mulv(fk_so3_exp(a), fk_vec3_make(0, 2 * s.v[j], 0));
      CHECK_NEAR(fk_vec3_dist(s.point[k], want), 0, 16 * EPS);
      CHECK(s.singular[k] == (j == 0)); /* beta(0) = 0: x_u = 0 */
    }
  fk_surface_free(&s);
}

int main(void) {
  CHECK(fk_diff_init(&g_diff, FK_SURFACE_DIFF_ORDER) == 0);
  g_w = fk_exact_stencil_find(1, FK_SURFACE_DIFF_ORDER / 2);
  CHECK(g_w != NULL);
  if (!g_w) return fk_check_failures();
  for (int j = -g_w->half_width; j <= g_w->half_width; j++) g_sum_w += fabs(fk_exact_weight(g_w, j));
  gamma_fourier();
  test_names();
  test_errors();
  test_figure_23_1();
  test_figure_23_9();
  test_figure_23_3();
  test_params();
  return fk_check_failures();
}
