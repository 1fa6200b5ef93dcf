/* surface.c -- x(u, v) = gamma(u) beta(v) and other charts, with normals
 * from numerically differentiated tangents (surface.h). */
#include "frenetkit/surface.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/diff.h"
#include "frenetkit/quat.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/so3.h"
#include "frenetkit/step.h"
#include "frenetkit/vec3.h"

static int range_ok(double a, double b) { return isfinite(a) && isfinite(b) && a < b; }

static fk_vec3 vec_abs(fk_vec3 v) { return fk_vec3_make(fabs(v.x), fabs(v.y), fabs(v.z)); }

size_t fk_surface_index(const fk_surface *s, size_t i, size_t j) { return i * s->nv + j; }

void fk_surface_free(fk_surface *s) {
  if (s == NULL) return;
  free(s->point);
  free(s->normal);
  free(s->u);
  free(s->v);
  free(s->singular);
  memset(s, 0, sizeof *s);
}

/* Allocate and fill the parameter grids. */
static fk_status surface_alloc(size_t nu, size_t nv, double u0, double u1, double v0,
                               double v1, fk_surface *s) {
  memset(s, 0, sizeof *s);
  if (nu < 2 || nv < 2 || nu > FK_SURFACE_MAX_POINTS / nv || !range_ok(u0, u1) ||
      !range_ok(v0, v1))
    return FK_EINVAL;
  size_t m = nu * nv;
  s->nu = nu;
  s->nv = nv;
  s->point = malloc(m * sizeof *s->point);
  s->normal = malloc(m * sizeof *s->normal);
  s->u = malloc(nu * sizeof *s->u);
  s->v = malloc(nv * sizeof *s->v);
  s->singular = malloc(m);
  if (!s->point || !s->normal || !s->u || !s->v || !s->singular) {
    fk_surface_free(s);
    return FK_ENOMEM;
  }
  for (size_t i = 0; i < nu; i++) s->u[i] = fk_curve_sample_t(u0, u1, (long)nu, (long)i);
  for (size_t j = 0; j < nv; j++) s->v[j] = fk_curve_sample_t(v0, v1, (long)nv, (long)j);
  return FK_OK;
}

/* The normal at element k from the tangents and their error bars
 * (Euclidean norms): surface.h explains the bar. */
static void finish(fk_surface *s, size_t k, fk_vec3 xu, double eu, fk_vec3 xv,
                   double ev) {
  fk_vec3 n = fk_vec3_cross(xu, xv);
  double nu = fk_vec3_norm(xu), nv = fk_vec3_norm(xv), nn = fk_vec3_norm(n);
  double bar = eu * nv + nu * ev + eu * ev + 4.0 * DBL_EPSILON * nu * nv;
  if (nn > bar) {
    s->normal[k] = fk_vec3_scale(n, 1.0 / nn);
    s->singular[k] = 0;
  } else {
    s->normal[k] = fk_vec3_make(0, 0, 0);
    s->singular[k] = 1;
    s->singular_count++;
  }
}

/* The first derivative of alpha at t with its bar; 0, or -1 if not finite. */
static int deriv1(const fk_diff *d, fk_alpha_fn f, const void *ctx, double t,
                  fk_vec3 *df, fk_vec3 *err) {
  fk_jet jet;
  const int rc = fk_step_jet(d, f, ctx, t, fabs(t) > 1 ? fabs(t) : 1, &jet);
  if (rc < 0) return -1;
  if (rc > 0) jet.err[1] = (fk_vec3){INFINITY, INFINITY, INFINITY}; /* unverified */
  *df = jet.d[1];
  *err = jet.err[1];
  return 0;
}

/* u -> gamma(u) e_k: a column of the rotation curve, as a space curve. */
typedef struct column_ctx {
  fk_alpha_fn alpha;
  const void *params;
  int k;
} column_ctx;

static fk_vec3 column_curve(double u, const void *ctx) {
  const column_ctx *c = ctx;
  return fk_rotcurve_column(fk_so3_exp_quat(c->alpha(u, c->params)), c->k);
}

fk_status fk_surface_sample(const fk_curve *gamma_alpha, const double *gparams,
                            double u0, double u1, size_t nu, fk_alpha_fn beta,
                            const void *bctx, double v0, double v1, size_t nv,
                            fk_surface *out) {
  if (out == NULL) return FK_EINVAL;
  memset(out, 0, sizeof *out);
  if (gamma_alpha == NULL || gamma_alpha->alpha == NULL || beta == NULL)
    return FK_EINVAL;
  double pbuf[FK_CURVE_MAX_PARAMS];
  const double *p = gparams;
  if (p == NULL) {
    fk_curve_default_params(gamma_alpha, pbuf);
    p = pbuf;
  }
  fk_status st = surface_alloc(nu, nv, u0, u1, v0, v1, out);
  if (st != FK_OK) return st;
  st = fk_rotcurve_check_ball(gamma_alpha, p, u0, u1, nu, NULL);
  if (st != FK_OK) {
    fk_surface_free(out);
    return st;
  }
  fk_diff d;
  fk_diff_init(&d, FK_SURFACE_DIFF_ORDER);
  /* beta, beta' and its bar at every v_j. */
  fk_vec3 *b = malloc(nv * sizeof *b), *db = malloc(nv * sizeof *db);
  double *eb = malloc(nv * sizeof *eb);
  if (!b || !db || !eb) {
    st = FK_ENOMEM;
    goto done;
  }
  for (size_t j = 0; j < nv; j++) {
    fk_vec3 e;
    b[j] = beta(out->v[j], bctx);
    if (!fk_vec3_isfinite(b[j]) || deriv1(&d, beta, bctx, out->v[j], &db[j], &e) != 0) {
      st = FK_ENONFINITE;
      goto done;
    }
    eb[j] = fk_vec3_norm(e);
  }
  for (size_t i = 0; i < nu; i++) {
    fk_quat q = fk_so3_exp_quat(gamma_alpha->alpha(out->u[i], p));
    fk_vec3 dc[3], ec[3];
    for (int k = 0; k < 3; k++) {
      column_ctx cc = {gamma_alpha->alpha, p, k};
      if (deriv1(&d, column_curve, &cc, out->u[i], &dc[k], &ec[k]) != 0) {
        st = FK_ENONFINITE;
        goto done;
      }
    }
    for (size_t j = 0; j < nv; j++) {
      size_t idx = fk_surface_index(out, i, j);
      const double bk[3] = {b[j].x, b[j].y, b[j].z};
      fk_vec3 xu = fk_vec3_make(0, 0, 0), eu = fk_vec3_make(0, 0, 0);
      for (int k = 0; k < 3; k++) {
        xu = fk_vec3_add(xu, fk_vec3_scale(dc[k], bk[k]));
        /* the columns' bars, plus the rounding of the 3-term sum */
        eu = fk_vec3_add(eu, fk_vec3_scale(fk_vec3_add(ec[k], fk_vec3_scale(
                                               vec_abs(dc[k]), 2.0 * DBL_EPSILON)),
                                           fabs(bk[k])));
      }
      fk_vec3 xv = fk_quat_rotate(q, db[j]);
      /* beta's bar is rotated (norm kept), plus the rotation's ~6 eps */
      double ev = eb[j] + 8.0 * DBL_EPSILON * fk_vec3_norm(db[j]);
      out->point[idx] = fk_quat_rotate(q, b[j]);
      finish(out, idx, xu, fk_vec3_norm(eu), xv, ev);
    }
  }
done:
  free(b);
  free(db);
  free(eb);
  if (st != FK_OK) fk_surface_free(out);
  return st;
}

/* A chart with one parameter fixed, as a space curve of the other. */
typedef struct slice_ctx {
  fk_surface_fn f;
  const void *ctx;
  double fixed;
} slice_ctx;

static fk_vec3 slice_u(double u, const void *ctx) {
  const slice_ctx *s = ctx;
  return s->f(u, s->fixed, s->ctx);
}

static fk_vec3 slice_v(double v, const void *ctx) {
  const slice_ctx *s = ctx;
  return s->f(s->fixed, v, s->ctx);
}

fk_status fk_surface_sample_fn(fk_surface_fn f, const void *ctx, double u0,
                               double u1, size_t nu, double v0, double v1,
                               size_t nv, fk_surface *out) {
  if (out == NULL) return FK_EINVAL;
  memset(out, 0, sizeof *out);
  if (f == NULL) return FK_EINVAL;
  fk_status st = surface_alloc(nu, nv, u0, u1, v0, v1, out);
  if (st != FK_OK) return st;
  fk_diff d;
  fk_diff_init(&d, FK_SURFACE_DIFF_ORDER);
  for (size_t i = 0; i < nu; i++) {
    for (size_t j = 0; j < nv; j++) {
      size_t idx = fk_surface_index(out, i, j);
      double u = out->u[i], v = out->v[j];
      fk_vec3 x = f(u, v, ctx), xu, xv, eu, ev;
      slice_ctx su = {f, ctx, v}, sv = {f, ctx, u};
      if (!fk_vec3_isfinite(x) || deriv1(&d, slice_u, &su, u, &xu, &eu) != 0 ||
          deriv1(&d, slice_v, &sv, v, &xv, &ev) != 0) {
        fk_surface_free(out);
        return FK_ENONFINITE;
      }
      out->point[idx] = x;
      finish(out, idx, xu, fk_vec3_norm(eu), xv, fk_vec3_norm(ev));
    }
  }
  return FK_OK;
}

/* ---- the named surfaces --------------------------------------------------- */

static fk_vec3 line_x(double v, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(v, 0.0, 0.0);
}

static fk_vec3 helix_5_10(double v, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(cos(5.0 * v), sin(5.0 * v), 10.0 * v);
}

/* R[1/sqrt2 + j/2 + k/2] (sin u, sin v, sin(u + v)) (Figure 23.3). */
static fk_vec3 rotated_sine(double u, double v, const void *ctx) {
  (void)ctx;
  const fk_quat q = {0.70710678118654752440, 0.0, 0.5, 0.5};
  return fk_quat_rotate(q, fk_vec3_make(sin(u), sin(v), sin(u + v)));
}

static int build_figure_23_1(fk_surface *out, size_t nu, size_t nv) {
  return fk_surface_sample(&fk_rotcurve_figure_23_1, NULL, 0.0, 2.0 * FK_PI, nu, line_x,
                           NULL, -1.0, 1.0, nv, out);
}

static int build_figure_23_9(fk_surface *out, size_t nu, size_t nv) {
  return fk_surface_sample(&fk_rotcurve_figure_23_1, NULL, 0.0, 2.0 * FK_PI, nu,
                           helix_5_10, NULL, -FK_PI / 5.0, FK_PI / 5.0, nv, out);
}

static int build_figure_23_3(fk_surface *out, size_t nu, size_t nv) {
  return fk_surface_sample_fn(rotated_sine, NULL, -FK_PI, FK_PI, nu, -FK_PI, FK_PI,
                              nv, out);
}

typedef struct named_surface {
  const char *name, *summary;
  int (*build)(fk_surface *out, size_t nu, size_t nv);
} named_surface;

static const named_surface named[] = {
    {"figure_23_1",
     "Figure 23.1: expA[(0, 9/10 cos u, 27/100 sin u)] (v, 0, 0), u in [0, 2 pi], "
     "v in [-1, 1]",
     build_figure_23_1},
    {"figure_23_9",
     "Figure 23.9: expA[(0, 9/10 cos u, 27/100 sin u)] (cos 5v, sin 5v, 10v), "
     "u in [0, 2 pi], v in [-pi/5, pi/5]",
     build_figure_23_9},
    {"figure_23_3",
     "Figure 23.3: R[1/sqrt2 + j/2 + k/2] (sin u, sin v, sin(u+v)), u, v in [-pi, pi]",
     build_figure_23_3},
};

int fk_surface_name_count(void) { return (int)(sizeof named / sizeof named[0]); }

const char *fk_surface_name_at(int i) {
  return (i >= 0 && i < fk_surface_name_count()) ? named[i].name : NULL;
}

static const named_surface *find_named(const char *name) {
  if (name == NULL) return NULL;
  for (int i = 0; i < fk_surface_name_count(); i++)
    if (strcmp(named[i].name, name) == 0) return &named[i];
  return NULL;
}

const char *fk_surface_summary(const char *name) {
  const named_surface *s = find_named(name);
  return s ? s->summary : NULL;
}

int fk_surface_named(const char *name, fk_surface *out, size_t nu, size_t nv) {
  if (out) memset(out, 0, sizeof *out);
  const named_surface *s = find_named(name);
  if (s == NULL || out == NULL) return FK_EINVAL;
  return s->build(out, nu, nv);
}
