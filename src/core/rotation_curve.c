/* rotation_curve.c -- rotation curves, their lifts, the ball and the
 * stereographic pictures (rotation_curve.h). */
#include "frenetkit/rotation_curve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/checks.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"
#include "frenetkit/vec3.h"

static int range_ok(double t0, double t1, size_t n) {
  return n >= 2 && n <= FK_ROTCURVE_MAX_SAMPLES && isfinite(t0) && isfinite(t1) &&
         t0 < t1;
}

static const double *params_or_defaults(const fk_curve *c, const double *params,
                                        double *buf) {
  if (params) return params;
  fk_curve_default_params(c, buf);
  return buf;
}

fk_status fk_rotcurve_check_ball(const fk_curve *c, const double *params,
                                 double t0, double t1, size_t n,
                                 double *max_norm) {
  if (max_norm) *max_norm = NAN;
  if (c == NULL || c->alpha == NULL || !range_ok(t0, t1, n)) return FK_EINVAL;
  double buf[FK_CURVE_MAX_PARAMS];
  const double *p = params_or_defaults(c, params, buf);
  double m = 0.0;
  for (size_t i = 0; i < n; i++) {
    fk_vec3 a = c->alpha(fk_curve_sample_t(t0, t1, (long)n, (long)i), p);
    if (!fk_vec3_isfinite(a)) return FK_ENONFINITE;
    double r = fk_vec3_norm(a);
    if (r > m) m = r;
  }
  if (max_norm) *max_norm = m;
  return m <= FK_PI * (1.0 + FK_BALL_REL_TOL) ? FK_OK : FK_EINVAL;
}

void fk_rotcurve_free(fk_rotcurve *r) {
  if (r == NULL) return;
  free(r->t);
  free(r->q);
  free(r->x);
  memset(r, 0, sizeof *r);
}

/* The angle, in [0, pi], of the rotation R[p]^T R[q] for unit p, q with
 * p . q >= 0: 4 atan2(|q - p|, |q + p|) (the half-angle on S3 is
 * 2 atan2(|q-p|, |q+p|); no arccos, so small steps keep their digits). */
static double step_angle(fk_quat p, fk_quat q) {
  return 4.0 * atan2(fk_quat_norm(fk_quat_sub(q, p)), fk_quat_norm(fk_quat_add(q, p)));
}

fk_status fk_rotcurve_sample(fk_alpha_fn alpha, const void *ctx, double t0,
                             double t1, size_t n, fk_rotcurve *out) {
  if (out == NULL) return FK_EINVAL;
  memset(out, 0, sizeof *out);
  if (alpha == NULL || !range_ok(t0, t1, n)) return FK_EINVAL;
  fk_rotcurve r = {.n = n};
  r.t = malloc(n * sizeof *r.t);
  r.q = malloc(n * sizeof *r.q);
  r.x = malloc(n * sizeof *r.x);
  if (!r.t || !r.q || !r.x) {
    fk_rotcurve_free(&r);
    return FK_ENOMEM;
  }
  double max_step = 0.0;
  for (size_t i = 0; i < n; i++) {
    double t = fk_curve_sample_t(t0, t1, (long)n, (long)i);
    fk_vec3 a = alpha(t, ctx);
    if (!fk_vec3_isfinite(a)) {
      fk_rotcurve_free(&r);
      return FK_ENONFINITE;
    }
    fk_quat q = fk_so3_exp_quat(a);
    if (i > 0) {
      if (fk_quat_dot(q, r.q[i - 1]) < 0.0) q = fk_quat_neg(q);
      double s = step_angle(r.q[i - 1], q);
      if (s > max_step) max_step = s;
    }
    fk_vec3 x = fk_quat_to_rotvec(q);
    /* On the boundary band +-x are the same rotation: keep x continuous. */
    if (i > 0 && fk_vec3_norm(x) >= FK_PI - FK_ROTVEC_BOUNDARY_BAND &&
        fk_vec3_dist(fk_vec3_neg(x), r.x[i - 1]) < fk_vec3_dist(x, r.x[i - 1]))
      x = fk_vec3_neg(x);
    r.t[i] = t;
    r.q[i] = q;
    r.x[i] = x;
  }
  r.max_step_angle = max_step;
  *out = r;
  return FK_OK;
}

fk_status fk_rotcurve_sample_curve(const fk_curve *c, const double *params,
                                   double t0, double t1, size_t n,
                                   fk_rotcurve *out) {
  if (out) memset(out, 0, sizeof *out);
  fk_status s = fk_rotcurve_check_ball(c, params, t0, t1, n, NULL);
  if (s != FK_OK) return s;
  double buf[FK_CURVE_MAX_PARAMS];
  return fk_rotcurve_sample(c->alpha, params_or_defaults(c, params, buf), t0, t1,
                            n, out);
}

int fk_rotcurve_closed(const fk_rotcurve *r, double tol) {
  if (r == NULL || r->n < 1 || r->q == NULL) return 0;
  fk_quat a = r->q[0], b = r->q[r->n - 1];
  double dm = fk_quat_norm(fk_quat_sub(b, a)), dp = fk_quat_norm(fk_quat_add(b, a));
  return (dm < dp ? dm : dp) <= tol;
}

int fk_rotcurve_lift_closed(const fk_rotcurve *r) {
  if (r == NULL || r->n < 1 || r->q == NULL) return 0;
  return fk_lift_closed(r->q[0], r->q[r->n - 1]);
}

size_t fk_rotcurve_segments(const fk_vec3 *x, size_t n, size_t *starts,
                          size_t max_segments) {
  if (x == NULL || n == 0) return 0;
  size_t count = 1;
  if (starts && max_segments > 0) starts[0] = 0;
  fk_quat prev = fk_so3_exp_quat(x[0]);
  for (size_t i = 1; i < n; i++) {
    fk_quat e = fk_so3_exp_quat(x[i]);
    if (fk_quat_dot(prev, e) < 0.0) {
      if (starts && count < max_segments) starts[count] = i;
      count++;
    }
    prev = e;
  }
  return count;
}

/* conj(p/|p|) q/|q|, or NaN if either is zero or not finite. */
static int relative(fk_quat q, fk_quat pole, fk_quat *r) {
  fk_quat qu, pu;
  if (!fk_quat_unit(q, &qu) || !fk_quat_unit(pole, &pu)) return 0;
  *r = fk_quat_mul(fk_quat_conj(pu), qu);
  return 1;
}

fk_vec3 fk_rotcurve_stereo_project(fk_quat q, fk_quat pole) {
  fk_quat r;
  if (!relative(q, pole, &r)) return fk_vec3_make(NAN, NAN, NAN);
  fk_vec3 v = fk_quat_im(r);
  double v2 = fk_vec3_dot(v, v);
  if (r.a > 0.0) {
    /* 1 - a = |v|^2 / (1 + a) for |r| = 1: no cancellation near the pole. */
    if (v2 == 0.0) return fk_vec3_make(INFINITY, INFINITY, INFINITY);
    return fk_vec3_scale(v, (1.0 + r.a) / v2);
  }
  return fk_vec3_scale(v, 1.0 / (1.0 - r.a));
}

fk_quat fk_rotcurve_stereo_unproject(fk_vec3 y, fk_quat pole) {
  fk_quat pu, r;
  if (!fk_quat_unit(pole, &pu) || isnan(y.x) || isnan(y.y) || isnan(y.z))
    return fk_quat_make(NAN, NAN, NAN, NAN);
  if (!fk_vec3_isfinite(y)) return pu; /* the point at infinity */
  double s = fk_vec3_norm(y);
  if (s <= 1.0) {
    double s2 = s * s;
    r = fk_quat_from_parts((s2 - 1.0) / (s2 + 1.0), fk_vec3_scale(y, 2.0 / (s2 + 1.0)));
  } else {
    double w = 1.0 / s, w2 = w * w; /* no overflow of |y|^2 */
    r = fk_quat_from_parts((1.0 - w2) / (1.0 + w2),
                           fk_vec3_scale(fk_vec3_scale(y, w), 2.0 * w / (1.0 + w2)));
  }
  return fk_quat_mul(pu, r);
}

/* The 120 unit icosians (vertices of the 600-cell), generated in a fixed
 * order: 8, 16, then 96 (even permutations of (phi, 1, 1/phi, 0)/2 with all
 * signs of the nonzero entries). */
static int icosian(int k, fk_quat *out) {
  double c[4] = {0, 0, 0, 0};
  if (k < 8) {
    c[k / 2] = (k % 2) ? -1.0 : 1.0;
  } else if (k < 24) {
    int m = k - 8;
    for (int j = 0; j < 4; j++) c[j] = (m >> j) & 1 ? -0.5 : 0.5;
  } else if (k < 120) {
    static const int even_perm[12][4] = {
        {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2},
        {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0},
        {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
    const double phi = 1.6180339887498948482; /* (1 + sqrt 5) / 2 */
    const double base[3] = {0.5 * phi, 0.5, 0.5 / phi};
    int m = k - 24, p = m / 8, sg = m % 8;
    for (int j = 0; j < 3; j++)
      c[even_perm[p][j]] = (sg >> j) & 1 ? -base[j] : base[j];
    /* the fourth entry, even_perm[p][3], stays 0 */
  } else {
    return 0;
  }
  *out = fk_quat_make(c[0], c[1], c[2], c[3]);
  return 1;
}

fk_quat fk_rotcurve_stereo_pole(const fk_quat *q, size_t n) {
  fk_quat best = fk_quat_make(1, 0, 0, 0);
  if (q == NULL || n == 0) return best;
  double best_worst = INFINITY; /* minimise the largest cos(angle) */
  fk_quat cand;
  for (int k = 0; icosian(k, &cand); k++) {
    double worst = -INFINITY;
    for (size_t i = 0; i < n; i++) {
      double m = fk_quat_norm(q[i]);
      if (!(m > 0.0) || !isfinite(m)) continue;
      double c = fk_quat_dot(cand, q[i]) / m;
      if (c > worst) worst = c;
      if (worst >= best_worst) break; /* cannot beat the best any more */
    }
    if (worst < best_worst) {
      best_worst = worst;
      best = cand;
    }
  }
  return best;
}

fk_vec3 fk_rotcurve_column(fk_quat q, int j) {
  if (j < 0 || j > 2) return fk_vec3_make(NAN, NAN, NAN);
  fk_vec3 e = fk_vec3_make(j == 0, j == 1, j == 2);
  return fk_quat_rotate(q, e);
}
