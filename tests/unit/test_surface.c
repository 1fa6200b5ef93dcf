/* test_surface.c -- x(u, v) = gamma(u) beta(v) and the named surfaces of
 * section 23.7, against closed forms: rotations keep |beta(v)|, the sine
 * surface's tangents by hand, tangents by fine differences of the chart. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/so3.h"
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
  return fk_quat_rotate(fk_so3_exp_quat(fk_rot_figure_23_1.alpha(u, NULL)),
                        helix_5_10(v, NULL));
}

/* |N . t| for the unit tangents t by central differences of the chart with
 * step 1e-6 (error ~ 1e-12 truncation + 1e-10 rounding). */
static double normal_vs_tangents(const fk_surface *s, fk_vec3 (*chart)(double, double)) {
  double worst = 0;
  const double d = 1e-6;
  for (size_t j = 0; j < s->nv; j++)
    for (size_t i = 0; i < s->nu; i++) {
      size_t k = fk_surface_index(s, i, j);
      if (s->singular[k]) continue;
      double u = s->u[i], v = s->v[j];
      fk_vec3 tu, tv;
      fk_vec3_unit(fk_vec3_sub(chart(u + d, v), chart(u - d, v)), &tu);
      fk_vec3_unit(fk_vec3_sub(chart(u, v + d), chart(u, v - d)), &tv);
      double a = fabs(fk_vec3_dot(s->normal[k], tu)), b = fabs(fk_vec3_dot(s->normal[k], tv));
      if (a > worst) worst = a;
      if (b > worst) worst = b;
      CHECK_NEAR(fk_vec3_norm(s->normal[k]), 1, 4 * EPS);
    }
  return worst;
}

static fk_vec3 chart_23_1(double u, double v) {
  return chart_by_matrix(&fk_rot_figure_23_1, line_x, u, v);
}
static fk_vec3 chart_23_9m(double u, double v) {
  return chart_by_matrix(&fk_rot_figure_23_1, helix_5_10, u, v);
}

static const fk_quat Q23_3 = {0.70710678118654752440, 0, 0.5, 0.5};

static fk_vec3 sine(double u, double v) { return fk_vec3_make(sin(u), sin(v), sin(u + v)); }

static fk_vec3 chart_23_3(double u, double v) {
  return fk_mat3_mulv(fk_quat_to_mat3(Q23_3), sine(u, v));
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
  CHECK(fk_surface_sample(&fk_rot_ellipse, out, -FK_PI, FK_PI, 11, line_x, NULL, -1, 1, 5,
                          &s) == FK_EINVAL);
  CHECK(s.point == NULL && s.nu == 0);
  CHECK(fk_surface_sample(&fk_rot_ellipse, NULL, -FK_PI, FK_PI, 11, bad_beta, NULL, -1, 1,
                          5, &s) == FK_ENONFINITE);
  CHECK(s.point == NULL);
  CHECK(fk_surface_sample(&fk_rot_ellipse, NULL, 1, 1, 11, line_x, NULL, -1, 1, 5, &s) ==
        FK_EINVAL);
  CHECK(fk_surface_sample(NULL, NULL, 0, 1, 11, line_x, NULL, -1, 1, 5, &s) == FK_EINVAL);
  CHECK(fk_surface_sample(&fk_rot_ellipse, NULL, 0, 1, 11, NULL, NULL, -1, 1, 5, &s) ==
        FK_EINVAL);
  CHECK(fk_surface_sample_fn(NULL, NULL, 0, 1, 11, -1, 1, 5, &s) == FK_EINVAL);
  fk_surface_free(&s);
  fk_surface_free(NULL);
}

/* Figure 23.1: |x(u, v)| = |v| (a rotation of (v, 0, 0)); x_v = gamma(u) e1
 * is a ruling, orthogonal to N; singular exactly along v = 0. */
static void test_figure_23_1(void) {
  fk_surface s;
  const size_t nu = 121, nv = 21;
  CHECK(fk_surface_named("figure_23_1", &s, nu, nv) == FK_OK);
  CHECK(s.nu == nu && s.nv == nv && s.u[0] == 0 && s.u[nu - 1] == 2 * FK_PI);
  CHECK(s.v[0] == -1 && s.v[nv - 1] == 1 && s.v[10] == 0);
  double e = 0;
  for (size_t j = 0; j < nv; j++)
    for (size_t i = 0; i < nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      CHECK(k == i * nv + j);
      double d = fabs(fk_vec3_norm(s.point[k]) - fabs(s.v[j]));
      if (d > e) e = d;
      d = fk_vec3_dist(s.point[k], chart_23_1(s.u[i], s.v[j]));
      CHECK_NEAR(d, 0, 8 * EPS);
      CHECK(s.singular[k] == (j == 10));
      if (!s.singular[k])
        CHECK_NEAR(fk_vec3_dot(s.normal[k], chart_23_1(s.u[i], 1)), 0, 1e-9);
      else
        CHECK(fk_vec3_norm(s.normal[k]) == 0);
    }
  CHECK_NEAR(e, 0, 4 * EPS);
  CHECK(s.singular_count == nu);
  CHECK_NEAR(normal_vs_tangents(&s, chart_23_1), 0, 1e-8);
  fk_surface_free(&s);
  fk_surface_free(&s);
}

/* Figure 23.9: |x|^2 = |beta(v)|^2 = 1 + 100 v^2; and the O(nu + nv) column
 * route of fk_surface_sample agrees with differentiating the chart at every
 * point (fk_surface_sample_fn). */
static void test_figure_23_9(void) {
  fk_surface s, g;
  const size_t nu = 41, nv = 33;
  CHECK(fk_surface_named("figure_23_9", &s, nu, nv) == FK_OK);
  CHECK(fk_surface_sample_fn(chart_23_9, NULL, 0, 2 * FK_PI, nu, -FK_PI / 5, FK_PI / 5, nv,
                             &g) == FK_OK);
  double dn = 0;
  for (size_t j = 0; j < nv; j++)
    for (size_t i = 0; i < nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      CHECK_REL(fk_vec3_norm(s.point[k]), sqrt(1 + 100 * s.v[j] * s.v[j]), 4 * EPS);
      CHECK_NEAR(fk_vec3_dist(s.point[k], g.point[k]), 0, 0);
      CHECK(s.singular[k] == g.singular[k]);
      double d = fk_vec3_dist(s.normal[k], g.normal[k]);
      if (d > dn) dn = d;
    }
  CHECK_NEAR(dn, 0, 1e-9);
  CHECK(s.singular_count == 0);
  CHECK_NEAR(normal_vs_tangents(&s, chart_23_9m), 0, 1e-8);
  fk_surface_free(&s);
  fk_surface_free(&g);
}

/* Figure 23.3: the points are R[q] (sin u, sin v, sin(u+v)); the tangents
 * by hand are R[q] (cos u, 0, cos(u+v)) and R[q] (0, cos v, cos(u+v)), so
 * the normal is R[q] (-cos v cos(u+v), -cos u cos(u+v), cos u cos v) /|.|,
 * which vanishes where two of cos u, cos v, cos(u+v) do: on the grid of
 * step pi/4 over [-pi, pi]^2, at (+-pi/2, +-pi/2) (4 points), (+-pi/2, 0),
 * (+-pi/2, +-pi) (6) and (0, +-pi/2), (+-pi, +-pi/2) (6): 16. */
static void test_figure_23_3(void) {
  fk_surface s;
  const size_t n = 9; /* nodes -pi, -3pi/4, ..., pi: all exact */
  CHECK(fk_surface_named("figure_23_3", &s, n, n) == FK_OK);
  fk_mat3 R = fk_quat_to_mat3(Q23_3);
  CHECK(fk_so3_residual(R) < 8 * EPS);
  size_t want_singular = 0;
  double en = 0;
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i < n; i++) {
      size_t k = fk_surface_index(&s, i, j);
      double u = s.u[i], v = s.v[j];
      CHECK_NEAR(u, -FK_PI + (double)i * FK_PI / 4, 0);
      CHECK_NEAR(fk_vec3_dist(s.point[k], fk_mat3_mulv(R, sine(u, v))), 0, 8 * EPS);
      fk_vec3 nn = fk_mat3_mulv(R, fk_vec3_make(-cos(v) * cos(u + v), -cos(u) * cos(u + v),
                                                cos(u) * cos(v)));
      int sing = fk_vec3_norm(nn) < 1e-12;
      want_singular += (size_t)sing;
      CHECK(s.singular[k] == sing);
      if (!sing) {
        fk_vec3 nu;
        fk_vec3_unit(nn, &nu);
        double d = fk_vec3_dist(s.normal[k], nu);
        if (d > en) en = d;
      }
    }
  CHECK(want_singular == 16 && s.singular_count == want_singular);
  CHECK_NEAR(en, 0, 1e-9);
  fk_surface_free(&s);
  /* a finer grid: normals against the chart's tangents */
  CHECK(fk_surface_named("figure_23_3", &s, 64, 48) == FK_OK);
  CHECK_NEAR(normal_vs_tangents(&s, chart_23_3), 0, 1e-8);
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
  CHECK(fk_surface_sample(&fk_rot_ellipse, ab, -FK_PI, FK_PI, 31, scaled_line, dir, 0, 1, 7,
                          &s) == FK_OK);
  for (size_t j = 0; j < s.nv; j++)
    for (size_t i = 0; i < s.nu; i++) {
      size_t k = fk_surface_index(&s, i, j);
      fk_vec3 a = fk_rot_ellipse.alpha(s.u[i], ab);
      fk_vec3 want = fk_mat3_mulv(fk_so3_exp(a), fk_vec3_make(0, 2 * s.v[j], 0));
      CHECK_NEAR(fk_vec3_dist(s.point[k], want), 0, 16 * EPS);
      CHECK(s.singular[k] == (j == 0)); /* beta(0) = 0: x_u = 0 */
    }
  fk_surface_free(&s);
}

int main(void) {
  test_names();
  test_errors();
  test_figure_23_1();
  test_figure_23_9();
  test_figure_23_3();
  test_params();
  return fk_check_failures();
}
