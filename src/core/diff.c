#include "frenetkit/diff.h"

#include <float.h>
#include <math.h>

#include "frenetkit/fornberg.h"
#include "frenetkit/vec3.h"

/* u: the relative rounding of one evaluated value, alpha to about an ulp
 * (cos, sin and the products of the catalog are within 1 ulp) plus the
 * rounding of the weighted sums: 2 eps. */
#define FK_DIFF_U (2.0 * DBL_EPSILON)

/* A node t + j h is rounded by at most half an ulp, eps/2 |t + j h|,
 * which moves alpha by |alpha'| eps/2 |t + j h|: with u = 2 eps that is
 * u/4 of |alpha'| |t + j h|. */
#define NODE_ROUNDING 0.25

/* c_p: step = c_p L. Measured as the step minimising the larger of the
 * relative curvature and torsion errors on the circular helix (L = 1),
 * checked on the twisted cubic and Viviani's curve (see the README's
 * accuracy table and tests/unit/test_diff.c). Index p / 2 - 1. */
static const double step_constant[4] = {1.0e-3, 1.0e-2, 3.2e-2, 5.6e-2};

static fk_vec3 vabs(fk_vec3 v) { return (fk_vec3){fabs(v.x), fabs(v.y), fabs(v.z)}; }
static fk_vec3 vmax(fk_vec3 a, fk_vec3 b) {
  /* not fmax(): a libm call in the hot loop; NaN cannot reach here */
  return (fk_vec3){a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
}

static int half_width_of(int deriv, int order) {
  return deriv == 3 ? order / 2 + 1 : order / 2;
}

int fk_diff_init(fk_diff *d, int order) {
  if (order != 2 && order != 4 && order != 6 && order != 8) return -1;
  fk_diff tmp = {.order = order, .half_width = order / 2 + 2};
  const int R = tmp.half_width;
  for (int m = 1; m <= 3; m++)
    for (int k = 0; k < 2; k++) {
      int r = half_width_of(m, order + 2 * k);
      double w[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
      if (fk_central_weights(m, r, w) != 0) return -1;
      double s = 0.0;
      for (int j = -r; j <= r; j++) {
        tmp.w[m - 1][k][j + R] = w[j + r];
        s += fabs(w[j + r]);
      }
      tmp.wsum[m - 1][k] = s;
    }
  *d = tmp;
  return 0;
}

int fk_diff_half_width(const fk_diff *d) { return d->half_width; }

void fk_diff_apply(const fk_diff *d, const fk_vec3 *centre, long stride,
                   double t, double h, fk_jet *out) {
  const int R = d->half_width;
  /* One pass over the symmetric pairs: odd derivatives need only the
   * differences f(t + jh) - f(t - jh), even ones the sums, which halves
   * the multiplications; all six (derivative, order) results at once. */
  const fk_vec3 f0 = centre[0];
  fk_vec3 big = vabs(f0);
  double a[3][2][3]; /* [derivative][order][component], unscaled */
  for (int k = 0; k < 2; k++) {
    const double w0 = d->w[1][k][R];
    a[0][k][0] = a[0][k][1] = a[0][k][2] = 0.0;
    a[2][k][0] = a[2][k][1] = a[2][k][2] = 0.0;
    a[1][k][0] = w0 * f0.x;
    a[1][k][1] = w0 * f0.y;
    a[1][k][2] = w0 * f0.z;
  }
  for (int j = 1; j <= R; j++) {
    const fk_vec3 p = centre[j * stride], m = centre[-j * stride];
    const double s[3] = {p.x + m.x, p.y + m.y, p.z + m.z};
    const double q[3] = {p.x - m.x, p.y - m.y, p.z - m.z};
    big = vmax(big, vmax(vabs(p), vabs(m)));
    for (int k = 0; k < 2; k++) {
      const double w1 = d->w[0][k][R + j], w2 = d->w[1][k][R + j],
                   w3 = d->w[2][k][R + j];
      for (int c = 0; c < 3; c++) {
        a[0][k][c] += w1 * q[c];
        a[1][k][c] += w2 * s[c];
        a[2][k][c] += w3 * q[c];
      }
    }
  }

  out->t = t;
  out->h = h;
  out->d[0] = f0;
  out->err[0] = fk_vec3_scale(vabs(f0), FK_DIFF_U);
  /* F, per component: the values on the stencil plus the rounding of the
   * nodes t + j h, which moves alpha by up to |alpha'| eps/2 |t + j h|. */
  const double reach = fabs(t) + R * h, inv_h = 1.0 / h;
  const fk_vec3 D1 = {a[0][0][0], a[0][0][1], a[0][0][2]};
  const fk_vec3 F = fk_vec3_add(big, fk_vec3_scale(vabs(D1), NODE_ROUNDING * reach * inv_h));
  double scale = 1.0;
  for (int m = 1; m <= 3; m++) {
    scale *= inv_h;
    const double *p = a[m - 1][0], *q = a[m - 1][1];
    /* 2 |D_p - D_q| + 3 R_p + 2 R_q: see diff.h */
    const double round = FK_DIFF_U * (3.0 * d->wsum[m - 1][0] + 2.0 * d->wsum[m - 1][1]) * scale;
    const double dif = 2.0 * scale;
    out->d[m] = (fk_vec3){p[0] * scale, p[1] * scale, p[2] * scale};
    out->err[m] = (fk_vec3){fabs(p[0] - q[0]) * dif + F.x * round,
                            fabs(p[1] - q[1]) * dif + F.y * round,
                            fabs(p[2] - q[2]) * dif + F.z * round};
  }
}

int fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
               double h, fk_jet *out) {
  fk_vec3 f[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
  const int R = d->half_width;
  for (int j = -R; j <= R; j++) {
    f[j + R] = alpha(t + j * h, ctx);
    if (!isfinite(f[j + R].x) || !isfinite(f[j + R].y) || !isfinite(f[j + R].z))
      return -1;
  }
  fk_diff_apply(d, f + R, 1, t, h, out);
  return 0;
}

double fk_diff_scale(const fk_jet *pilot, double t) {
  double v1 = fk_vec3_norm(pilot->d[1]);
  double v2 = fk_vec3_norm(pilot->d[2]);
  double v3 = sqrt(v1 * fk_vec3_norm(pilot->d[3]));
  double den = v2 > v3 ? v2 : v3;
  double s = fabs(t) > 1.0 ? fabs(t) : 1.0;
  double lo = 1e-3 * s, hi = 1e3 * s;
  if (!(den > 0.0)) return v1 > 0.0 ? hi : lo;
  double L = v1 / den;
  return L < lo ? lo : (L > hi ? hi : L);
}

double fk_diff_step(const fk_diff *d, double scale) {
  return step_constant[d->order / 2 - 1] * scale;
}

double fk_diff_auto_step(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
                         double t) {
  fk_jet pilot;
  double s = fabs(t) > 1.0 ? fabs(t) : 1.0;
  if (fk_diff_at(d, alpha, ctx, t, fk_diff_step(d, s), &pilot) != 0) return NAN;
  return fk_diff_step(d, fk_diff_scale(&pilot, t));
}
