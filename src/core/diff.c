#include "frenetkit/diff.h"

#include <float.h>
#include <math.h>

#include "frenetkit/fornberg.h"
#include "frenetkit/vec3.h"

/* K: the rounding bound is K standard deviations of the measured noise.
 * A weighted sum of bounded rounding errors cannot exceed sum|w| / rms(w)
 * ~ 3.6 of its own standard deviations (uniform errors, third derivative
 * of order 8); 6 leaves room for the pooled estimate to be 40% low, a
 * 4.5-sigma event for 64 samples. Checked on 10^5 samples of each catalog
 * curve at every order (tests/core/test_frames.c). */
#define NOISE_K 6.0

/* NOISE_RATIO: the pooled probe at h may be at most this many times the
 * one at h / 2. Noise gives a ratio near 1 (of two rms of 16 or more
 * half-normal samples: above 4 with probability ~1e-6), a probe that sees
 * the curve itself 2^2R >= 64. But rounding is relative: a component that
 * passes through 0 has less of it on the narrower stencil, so the ratio is
 * only read where the probe is above the values' own rounding,
 * NOISE_FLOOR eps max|f| (a uniform rounding error of half an ulp has a
 * standard deviation of 0.29 ulp <= 0.29 eps |f|; 4 is a margin). */
#define NOISE_RATIO 2.0
#define NOISE_FLOOR (4.0 * DBL_EPSILON)

/* ARITH: the rounding of the arithmetic itself, which values that are
 * exact (a linear component at nodes that are) leave as the only error:
 * each difference is summed as sum_j w_j (f_j - f_0) (Sterbenz: f_j - f_0
 * exact for nearby values), every term |w_j| |f_j - f_0| <= |w_j| |j| h
 * times the largest slope, and a sum of n <= 7 such products with rounded
 * weights is within gamma_(n+1) = 8 eps of their absolute sum. */
#define ARITH (8.0 * DBL_EPSILON)

/* HALF_TRUNC: the truncation estimate at h / 2 may be at most this
 * fraction of the one at h (plus the rounding of both); the order predicts
 * 2^-p <= 1/4. */
#define HALF_TRUNC 0.5

/* Probes for a single point (fk_diff_at_in): stencils shifted by a fraction
 * of h, whose rounding differs while the truncation does not. */
#define PROBES 16

static int half_width_of(int deriv, int order) {
  return deriv == 3 ? order / 2 + 1 : order / 2;
}

static double norm2(const double *x, int n) {
  double s = 0;
  for (int i = 0; i < n; i++) s += x[i] * x[i];
  return sqrt(s);
}

int fk_diff_init(fk_diff *d, int order) {
  if (order != 2 && order != 4 && order != 6 && order != 8) return -1;
  fk_diff tmp = {.order = order, .half_width = order / 2 + 2};
  const int R = tmp.half_width;
  for (int m = 1; m <= 3; m++) {
    for (int k = 0; k < 2; k++) {
      int r = half_width_of(m, order + 2 * k);
      double w[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
      if (fk_central_weights(m, r, w) != 0) return -1;
      for (int j = -r; j <= r; j++) tmp.w[m - 1][k][j + R] = w[j + r];
    }
    double s2 = 0, d2 = 0;
    for (int j = 0; j <= 2 * R; j++) {
      double wp = tmp.w[m - 1][0][j], wq = tmp.w[m - 1][1][j];
      s2 += wp * wp;
      d2 += (wp - wq) * (wp - wq);
    }
    tmp.noise_gain[m - 1] = sqrt(s2) + 2.0 * sqrt(d2);
    for (int k = 0; k < 2; k++) {
      double a = 0;
      for (int j = -R; j <= R; j++) a += fabs(tmp.w[m - 1][k][j + R]) * (j < 0 ? -j : j);
      if (a > tmp.reach[m - 1]) tmp.reach[m - 1] = a;
    }
  }
  /* The 2R-th difference: (-1)^j C(2R, R + j), j = -R..R. */
  double b2 = 0, c = 1, probe[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
  for (int j = 0; j <= 2 * R; j++) {
    probe[j] = (j % 2 ? -c : c);
    b2 += c * c;
    c = c * (2 * R - j) / (j + 1);
  }
  tmp.probe_norm = sqrt(b2);
  for (int j = 0; j <= R; j++) { /* the hot loop's layout: node j >= 0 */
    for (int m = 0; m < 3; m++)
      for (int k = 0; k < 2; k++) tmp.pack[j][2 * m + k] = tmp.w[m][k][R + j];
    tmp.pack[j][6] = probe[R + j];
  }
  *d = tmp;
  return 0;
}

int fk_diff_half_width(const fk_diff *d) { return d->half_width; }

/* The sums of one stencil, unscaled: a[m][k][c] for derivative m + 1,
 * order p + 2k, component c, and the 2R-th difference nu[c]. */
typedef struct stencil_sums {
  double a[3][2][3];
  double nu[3];
} stencil_sums;

/* The nodes are t + j h rounded: alpha was evaluated at t + j h + e_j, and
 * e_j (half an ulp of t, pseudo-random in j but not independent: on some
 * stencils it has the shape of j^3 and passes through every difference as a
 * fake third derivative, invisible to the noise probe) moves the values by
 * alpha'(t + j h) e_j. Remove that: with alpha'(t + j h) ~ D1 + D2 j h +
 * D3 (j h)^2 / 2, subtract sum_j w_j e_j alpha'(t + j h) from each unscaled
 * sum (and from the probe). What is left is O((j h)^3 |alpha^(4)| e_j); the
 * second-order term matters far from t = 0 (at t = 1e4, e_j ~ 1e-12, and
 * (j h)^2 / 2 ~ 0.3 at order 8's steps: without it the probe sees 1e-13 of
 * node rounding where the values' own noise is 1e-16). The weights'
 * symmetry halves the sums: with e+_j = e_j + e_-j and e-_j = e_j - e_-j
 * (j >= 1), an odd stencil has sum w e = sum w_j e-_j and sum w e j =
 * sum w_j j e+_j, an even one the reverse (its centre has e_0 = 0: the node
 * t itself is exact). */
static void remove_node_error(const fk_diff *d, const double *e, int stride, double h,
                              stencil_sums *s) {
  double s0[7] = {0}, s1[7] = {0}, s2[7] = {0}; /* sum w e j^k per packed stencil */
  for (int j = 1; j <= d->half_width; j++) {
    const double ep = e[j * stride] + e[-j * stride], em = e[j * stride] - e[-j * stride];
    const double *W = d->pack[j];
    for (int k = 0; k < 7; k++) { /* pack's order: odd, odd, even, even, odd, odd, even */
      const int odd = k == 0 || k == 1 || k == 4 || k == 5;
      s0[k] += W[k] * (odd ? em : ep);
      s1[k] += W[k] * j * (odd ? ep : em);
      s2[k] += W[k] * j * j * (odd ? em : ep);
    }
  }
  for (int c = 0; c < 3; c++) {
    const double D1 = s->a[0][0][c] / h, D2 = s->a[1][0][c] / (h * h),
                 D3 = s->a[2][0][c] / (h * h * h);
    for (int k = 0; k < 7; k++) {
      const double corr = s0[k] * D1 + s1[k] * h * D2 + s2[k] * h * h * 0.5 * D3;
      if (k < 6) s->a[k / 2][k % 2][c] -= corr;
      else s->nu[c] -= corr;
    }
  }
}

/* The stencil on the values f[j * stride], |j| <= R, at step h: stride 2
 * is the jet's own (the even fine nodes), stride 1 the check's half step
 * (the same weights on the nodes t + i h / 2). One pass over the symmetric
 * pairs: odd derivatives need only the differences f(t + jh) - f(t - jh),
 * even ones (and the noise probe) the sums, which halves the
 * multiplications; the even sums are taken as sum_j w_j (f_j - f_0) (their
 * weights sum to 0), so they do not carry the size of f (ARITH). */
static void stencil(const fk_diff *d, const fk_vec3 *f, const double *e, int stride, double h,
                    stencil_sums *s) {
  const fk_vec3 f0 = f[0];
  double a[7][3] = {{0}};
  for (int j = 1; j <= d->half_width; j++) {
    const fk_vec3 p = f[j * stride], m = f[-j * stride];
    const double *W = d->pack[j];
    const double q[3] = {p.x - m.x, p.y - m.y, p.z - m.z};
    const double u[3] = {(p.x - f0.x) + (m.x - f0.x), (p.y - f0.y) + (m.y - f0.y),
                         (p.z - f0.z) + (m.z - f0.z)};
    for (int c = 0; c < 3; c++) {
      a[0][c] += W[0] * q[c]; a[1][c] += W[1] * q[c];
      a[2][c] += W[2] * u[c]; a[3][c] += W[3] * u[c];
      a[4][c] += W[4] * q[c]; a[5][c] += W[5] * q[c];
      a[6][c] += W[6] * u[c];
    }
  }
  for (int c = 0; c < 3; c++) {
    for (int k = 0; k < 6; k++) s->a[k / 2][k % 2][c] = a[k][c];
    s->nu[c] = a[6][c];
  }
  if (e) remove_node_error(d, e, stride, h, s);
}

/* The arithmetic's rounding (ARITH) at h and h / 2, from the stencils'
 * reach sum |w_j| |x_j| (central: of the unit stencil, so times h^(1-m),
 * hm[m] = h^(1-m); one-sided: absolute, hm = NULL) and the largest slope
 * over a stencil of half-width w, |D1| + w |D2| + w^2 |D3| / 2, per
 * component. */
static void set_arith(fk_jet *j, double w, const double reach[3], const double half_reach[3],
                      const double *hm) {
  const fk_vec3 s1 = j->d[1], s2 = j->d[2], s3 = j->d[3];
  const fk_vec3 slope = {fabs(s1.x) + w * fabs(s2.x) + 0.5 * w * w * fabs(s3.x),
                         fabs(s1.y) + w * fabs(s2.y) + 0.5 * w * w * fabs(s3.y),
                         fabs(s1.z) + w * fabs(s2.z) + 0.5 * w * w * fabs(s3.z)};
  for (int m = 1; m <= 3; m++) {
    const double a = hm ? hm[m] : 1, b = hm ? hm[m] * ldexp(1.0, m - 1) : 1;
    j->arith[m] = fk_vec3_scale(slope, ARITH * reach[m - 1] * a);
    j->half_arith[m] = fk_vec3_scale(slope, ARITH * half_reach[m - 1] * b);
  }
}

static double amax(double a, double b) { return fabs(b) > a ? fabs(b) : a; }

void fk_diff_apply(const fk_diff *d, const fk_vec3 *fine, const double *fine_error,
                   double t, double h, fk_jet *out) {
  const int R = d->half_width;
  stencil_sums s, hs;
  stencil(d, fine, fine_error, 2, h, &s);
  stencil(d, fine, fine_error, 1, 0.5 * h, &hs);
  out->t = t;
  out->h = h;
  out->d[0] = fine[0];
  /* One sample of the rounding noise of the values, per component, at h
   * and at h / 2. */
  const double nb = 1.0 / d->probe_norm;
  out->noise = (fk_vec3){fabs(s.nu[0]) * nb, fabs(s.nu[1]) * nb, fabs(s.nu[2]) * nb};
  out->noise_half = (fk_vec3){fabs(hs.nu[0]) * nb, fabs(hs.nu[1]) * nb, fabs(hs.nu[2]) * nb};
  fk_vec3 size = {0, 0, 0};
  for (int j = -R; j <= R; j++) {
    const fk_vec3 v = fine[2 * j];
    size = (fk_vec3){amax(size.x, v.x), amax(size.y, v.y), amax(size.z, v.z)};
  }
  out->size = size;
  const double inv_h = 1.0 / h, hm[4] = {1, 1, inv_h, inv_h * inv_h};
  double scale = 1.0;
  for (int m = 0; m < 3; m++) {
    scale *= inv_h;
    const double *p = s.a[m][0], *q = s.a[m][1], *hp = hs.a[m][0], *hq = hs.a[m][1];
    const double hsc = ldexp(scale, m + 1); /* (2 / h)^(m + 1) */
    out->d[m + 1] = (fk_vec3){p[0] * scale, p[1] * scale, p[2] * scale};
    out->trunc[m + 1] = (fk_vec3){2 * scale * fabs(p[0] - q[0]), 2 * scale * fabs(p[1] - q[1]),
                                  2 * scale * fabs(p[2] - q[2])};
    out->half[m + 1] = (fk_vec3){hp[0] * hsc, hp[1] * hsc, hp[2] * hsc};
    out->half_trunc[m + 1] = (fk_vec3){2 * hsc * fabs(hp[0] - hq[0]), 2 * hsc * fabs(hp[1] - hq[1]),
                                       2 * hsc * fabs(hp[2] - hq[2])};
    out->gain[m + 1] = d->noise_gain[m];
  }
  set_arith(out, R * h, d->reach, d->reach, hm);
}

void fk_diff_bound(const fk_diff *d, fk_jet *jet, fk_vec3 sigma, fk_vec3 sigma_half) {
  (void)d; /* the gains travel with the jet */
  double hm = 1.0;
  jet->err[0] = fk_vec3_scale(sigma, NOISE_K);
  /* the probe is noise, not the curve: it does not fall with the step */
  const fk_vec3 floor = fk_vec3_scale(jet->size, NOISE_FLOOR);
  jet->verified = !(sigma.x > NOISE_RATIO * sigma_half.x && sigma.x > floor.x) &&
                  !(sigma.y > NOISE_RATIO * sigma_half.y && sigma.y > floor.y) &&
                  !(sigma.z > NOISE_RATIO * sigma_half.z && sigma.z > floor.z);
  for (int m = 1; m <= 3; m++) {
    hm *= jet->h;
    const fk_vec3 noise = fk_vec3_scale(sigma, NOISE_K * jet->gain[m] / hm);
    jet->err[m] = fk_vec3_add(fk_vec3_add(jet->trunc[m], noise), jet->arith[m]);
    /* the check: the jet at h / 2 (noise 2^m times larger) within the sum
     * of the two bars */
    const fk_vec3 half_err = fk_vec3_add(fk_vec3_add(jet->half_trunc[m], jet->half_arith[m]),
                                         fk_vec3_scale(noise, ldexp(1.0, m)));
    const fk_vec3 tol = fk_vec3_add(jet->err[m], half_err);
    /* and the truncation falls with the step as its order says, 2^-p,
     * here with a factor 2^(p-1) to spare: a bar that does not fall (a
     * singularity at t, where every step's error is self-similar) is not a
     * truncation error of order p */
    if (!(fk_vec3_norm(jet->half_trunc[m]) <=
          HALF_TRUNC * fk_vec3_norm(jet->trunc[m]) + fk_vec3_norm(half_err) -
              fk_vec3_norm(jet->half_trunc[m])))
      jet->verified = 0;
    const fk_vec3 gap = fk_vec3_sub(jet->d[m], jet->half[m]);
    if (!(fabs(gap.x) <= tol.x && fabs(gap.y) <= tol.y && fabs(gap.z) <= tol.z))
      jet->verified = 0;
  }
}

/* Root mean square of n values, scaled by their largest so the squares
 * cannot overflow (the noise of a value near 1e183 squares to infinity). */
static double rms(const double *x, size_t stride, size_t n) {
  double m = 0, s = 0;
  for (size_t i = 0; i < n; i++) m = x[i * stride] > m ? x[i * stride] : m;
  if (!(m > 0) || !isfinite(m)) return m;
  for (size_t i = 0; i < n; i++) s += (x[i * stride] / m) * (x[i * stride] / m);
  return m * sqrt(s / (double)n);
}

static fk_vec3 pool(const fk_vec3 *first, size_t n) {
  const size_t stride = sizeof(fk_jet) / sizeof(double);
  return (fk_vec3){rms(&first->x, stride, n), rms(&first->y, stride, n), rms(&first->z, stride, n)};
}

fk_vec3 fk_diff_pool_noise(const fk_jet *jets, size_t n) { return pool(&jets[0].noise, n); }

fk_vec3 fk_diff_pool_noise_half(const fk_jet *jets, size_t n) {
  return pool(&jets[0].noise_half, n);
}

fk_vec3 fk_diff_pool_two(fk_vec3 a, size_t na, fk_vec3 b, size_t nb) {
  const double w[2] = {(double)na, (double)nb};
  double r[3];
  const double *pa = &a.x, *pb = &b.x;
  for (int c = 0; c < 3; c++) {
    const double m = pa[c] > pb[c] ? pa[c] : pb[c];
    r[c] = m > 0 ? m * sqrt((w[0] * (pa[c] / m) * (pa[c] / m) + w[1] * (pb[c] / m) * (pb[c] / m)) /
                            (w[0] + w[1]))
                 : m;
  }
  return (fk_vec3){r[0], r[1], r[2]};
}

/* The single-point evaluation (fk_diff_at_in): alpha at a node, with the
 * range rule. Returns 0 (finite), 1 (not finite outside [lo, hi]: the
 * stencil must move inside) or -1 (not finite inside: *bad gets it). */
typedef struct point_eval {
  fk_alpha_fn alpha;
  const void *ctx;
  double lo, hi;
  double bad_t;
} point_eval;

static int eval_node(point_eval *pe, double x, fk_vec3 *f) {
  *f = pe->alpha(x, pe->ctx);
  if (fk_vec3_isfinite(*f)) return 0;
  if (x >= pe->lo && x <= pe->hi) {
    pe->bad_t = x;
    return -1;
  }
  return 1;
}

/* The central stencil's fine values at t (and their node errors). */
static int central_values(const fk_diff *d, point_eval *pe, double t, double h, fk_vec3 *f,
                          double *e) {
  const int R = d->half_width;
  for (int i = -2 * R; i <= 2 * R; i++) {
    if (i % 2 && (i > R || i < -R)) continue;
    const double node = t + i * 0.5 * h;
    e[i] = (node - t) - i * 0.5 * h; /* node - t is exact (Sterbenz) */
    const int rc = eval_node(pe, node, &f[i]);
    if (rc) return rc;
  }
  return 0;
}

int fk_diff_eval(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                 double h, double lo, double hi, fk_vec3 *f, double *e, double *bad_t) {
  point_eval pe = {.alpha = alpha, .ctx = ctx, .lo = lo, .hi = hi, .bad_t = t};
  const int rc = central_values(d, &pe, t, h, f, e);
  if (rc < 0 && bad_t) *bad_t = pe.bad_t;
  return rc;
}

/* One noise sample at t' = t + dt with step h and one with h / 2: the 2R-th
 * differences, no jet, the rounding of the nodes removed as above with the
 * derivatives of the jet at t (slope f'(t' + x) ~ D1 + D2 y + D3 y^2 / 2,
 * y = t' + x - t). */
static int probe_at(const fk_diff *d, point_eval *pe, const fk_jet *at, double dt, double h,
                    fk_vec3 *noise, fk_vec3 *noise_half) {
  const int R = d->half_width;
  const double t = at->t, tp = t + dt, y0 = tp - t;
  double nu[3] = {0, 0, 0}, nh[3] = {0, 0, 0};
  fk_vec3 f0 = {0, 0, 0};
  for (int i = -2 * R; i <= 2 * R; i++) {
    if (i % 2 && (i > R || i < -R)) continue;
    fk_vec3 f;
    const double node = tp + i * 0.5 * h, x = i * 0.5 * h;
    const int rc = eval_node(pe, node, &f);
    if (rc) return rc;
    const double e = (node - tp) - x, y = y0 + x;
    const fk_vec3 slope = {at->d[1].x + at->d[2].x * y + at->d[3].x * y * y * 0.5,
                           at->d[1].y + at->d[2].y * y + at->d[3].y * y * y * 0.5,
                           at->d[1].z + at->d[2].z * y + at->d[3].z * y * y * 0.5};
    f = fk_vec3_sub(f, fk_vec3_scale(slope, e)); /* the value at the ideal node */
    if (i == -2 * R) f0 = f; /* differences from one value (ARITH) */
    f = fk_vec3_sub(f, f0);
    if (i % 2 == 0) {
      const double c = d->pack[i < 0 ? -i / 2 : i / 2][6];
      nu[0] += c * f.x, nu[1] += c * f.y, nu[2] += c * f.z;
    }
    if (i >= -R && i <= R) {
      const double c = d->pack[i < 0 ? -i : i][6];
      nh[0] += c * f.x, nh[1] += c * f.y, nh[2] += c * f.z;
    }
  }
  const double nb = 1.0 / d->probe_norm;
  *noise = (fk_vec3){fabs(nu[0]) * nb, fabs(nu[1]) * nb, fabs(nu[2]) * nb};
  *noise_half = (fk_vec3){fabs(nh[0]) * nb, fabs(nh[1]) * nb, fabs(nh[2]) * nb};
  return 0;
}

/* Weights of derivative m on the `use` nodes of x[0..n-1] nearest 0 (the
 * jet's point), scattered into w (zero elsewhere). Returns 0, or -1. */
static int nearest_weights(const double *x, int n, int use, int m, double *w) {
  int idx[FK_DIFF_MAX_FINE];
  double xs[FK_DIFF_MAX_FINE], ws[FK_DIFF_MAX_FINE];
  for (int i = 0; i < n; i++) idx[i] = i, w[i] = 0;
  for (int i = 1; i < n; i++) /* insertion sort by distance: n <= 25 */
    for (int k = i; k > 0 && fabs(x[idx[k]]) < fabs(x[idx[k - 1]]); k--) {
      int s = idx[k];
      idx[k] = idx[k - 1];
      idx[k - 1] = s;
    }
  for (int i = 0; i < use; i++) xs[i] = x[idx[i]];
  if (fk_fornberg_weights(0.0, xs, use, m, ws) != 0) return -1;
  for (int i = 0; i < use; i++) w[idx[i]] = ws[i];
  return 0;
}

/* The jet at t from a stencil inside [lo, hi]: the 2R + 1 nodes t + (j + s) h
 * with the integer shift s nearest 0 that fits, or, where none fits, the
 * 2R + 1 nodes from the nearer end; and their midpoints. Fornberg's weights
 * on the exact offsets (so no node error to remove): order p on the p + m
 * nodes nearest t, order p + 2 on p + m + 2, the half step on the p + m
 * nearest fine nodes. */
static int one_sided(const fk_diff *d, point_eval *pe, double t, double h, fk_jet *out) {
  const int R = d->half_width, nm = 2 * R + 1, nf = 4 * R + 1, p = d->order;
  const double lo = pe->lo, hi = pe->hi;
  const double smin = ceil((lo - t) / h) + R, smax = floor((hi - t) / h) - R;
  double base, ideal; /* node 0, and its offset from t before rounding */
  if (smin <= smax) {
    ideal = ((smin > 0 ? smin : (smax < 0 ? smax : 0)) - R) * h;
    base = t + ideal;
  } else if (2 * R * h <= (hi - lo) * (1 + 4 * DBL_EPSILON)) { /* h_max: exactly */
    base = t - lo < hi - t ? lo : hi - 2 * R * h;
    ideal = base - t;
  } else {
    pe->bad_t = t;
    return -1;
  }
  double x[FK_DIFF_MAX_FINE];
  fk_vec3 f[FK_DIFF_MAX_FINE];
  int at_t = -1;
  for (int i = 0; i < nf; i++) {
    double node = base + 0.5 * i * h;
    node = node < lo ? lo : (node > hi ? hi : node); /* rounding past an end */
    x[i] = node - t;
    if (x[i] == 0) at_t = i;
    if (eval_node(pe, node, &f[i]) != 0) {
      if (!(pe->bad_t >= lo)) pe->bad_t = node;
      return -1;
    }
  }
  if (at_t >= 0) out->d[0] = f[at_t];
  else if (eval_node(pe, t, &out->d[0]) != 0) return -1;
  out->size = (fk_vec3){0, 0, 0};
  for (int i = 0; i < nf; i++)
    out->size = (fk_vec3){fmax(out->size.x, fabs(f[i].x)), fmax(out->size.y, fabs(f[i].y)),
                          fmax(out->size.z, fabs(f[i].z))};
  double eps[FK_DIFF_MAX_FINE]; /* each node's rounding: x_i - (ideal + i h / 2) */
  for (int i = 0; i < nf; i++) eps[i] = x[i] - (ideal + 0.5 * i * h);
  double xm[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
  for (int j = 0; j < nm; j++) xm[j] = x[2 * j];
  double nu[3] = {0, 0, 0}, nh[3] = {0, 0, 0}; /* nh: on the fine nodes R..3R, at h / 2 */
  for (int i = 0; i <= 2 * R; i++) {
    const double c = d->pack[i < R ? R - i : i - R][6];
    const fk_vec3 a = fk_vec3_sub(f[2 * i], f[0]), b = fk_vec3_sub(f[R + i], f[0]);
    nu[0] += c * a.x, nu[1] += c * a.y, nu[2] += c * a.z;
    nh[0] += c * b.x, nh[1] += c * b.y, nh[2] += c * b.z;
  }
  const double nb = 1.0 / d->probe_norm;
  out->t = t;
  out->h = h;
  double reach[3] = {0, 0, 0}, half_reach[3] = {0, 0, 0};
  for (int m = 1; m <= 3; m++) {
    double wp[2 * FK_DIFF_MAX_HALF_WIDTH + 1], wq[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
    double hp[FK_DIFF_MAX_FINE], hq[FK_DIFF_MAX_FINE];
    if (nearest_weights(xm, nm, p + m, m, wp) != 0 ||
        nearest_weights(xm, nm, p + m + 2, m, wq) != 0 ||
        nearest_weights(x, nf, p + m, m, hp) != 0 || nearest_weights(x, nf, p + m + 2, m, hq) != 0)
      return -1;
    fk_vec3 D = {0, 0, 0}, Q = {0, 0, 0}, H = {0, 0, 0}, HQ = {0, 0, 0};
    for (int j = 0; j < nm; j++) { /* weights summing to 0: f - f(t) (ARITH) */
      const fk_vec3 v = fk_vec3_sub(f[2 * j], out->d[0]);
      D = fk_vec3_add(D, fk_vec3_scale(v, wp[j]));
      Q = fk_vec3_add(Q, fk_vec3_scale(v, wq[j]));
      reach[m - 1] += fmax(fabs(wp[j]), fabs(wq[j])) * fabs(xm[j]);
    }
    for (int i = 0; i < nf; i++) {
      const fk_vec3 v = fk_vec3_sub(f[i], out->d[0]);
      H = fk_vec3_add(H, fk_vec3_scale(v, hp[i]));
      HQ = fk_vec3_add(HQ, fk_vec3_scale(v, hq[i]));
      half_reach[m - 1] += fmax(fabs(hp[i]), fabs(hq[i])) * fabs(x[i]);
    }
    const fk_vec3 e = fk_vec3_sub(D, Q), eh = fk_vec3_sub(H, HQ);
    out->d[m] = D;
    out->trunc[m] = (fk_vec3){2 * fabs(e.x), 2 * fabs(e.y), 2 * fabs(e.z)};
    out->half[m] = H;
    out->half_trunc[m] = (fk_vec3){2 * fabs(eh.x), 2 * fabs(eh.y), 2 * fabs(eh.z)};
    /* the gain in units of h^-m, as the central stencil's */
    const double hm = pow(h, m);
    double wpu[2 * FK_DIFF_MAX_HALF_WIDTH + 1], dq[2 * FK_DIFF_MAX_HALF_WIDTH + 1];
    for (int j = 0; j < nm; j++) {
      wpu[j] = wp[j] * hm;
      dq[j] = (wp[j] - wq[j]) * hm;
    }
    out->gain[m] = norm2(wpu, nm) + 2.0 * norm2(dq, nm);
  }
  set_arith(out, 2 * R * h, reach, half_reach, NULL);
  /* The probes assume equally spaced nodes: remove the rounding of the
   * nodes from them to first order, as fk_diff_apply does. */
  const double D1[3] = {out->d[1].x, out->d[1].y, out->d[1].z};
  const double D2[3] = {out->d[2].x, out->d[2].y, out->d[2].z};
  for (int i = 0; i <= 2 * R; i++) {
    const double c = d->pack[i < R ? R - i : i - R][6];
    for (int k = 0; k < 3; k++) {
      nu[k] -= c * eps[2 * i] * (D1[k] + D2[k] * x[2 * i]);
      nh[k] -= c * eps[R + i] * (D1[k] + D2[k] * x[R + i]);
    }
  }
  out->noise = (fk_vec3){fabs(nu[0]) * nb, fabs(nu[1]) * nb, fabs(nu[2]) * nb};
  out->noise_half = (fk_vec3){fabs(nh[0]) * nb, fabs(nh[1]) * nb, fabs(nh[2]) * nb};
  return 0;
}

int fk_diff_at_in(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
                  double h, double lo, double hi, int inside, fk_jet *out,
                  double *bad_t) {
  point_eval pe = {.alpha = alpha, .ctx = ctx, .lo = lo, .hi = hi, .bad_t = t};
  fk_vec3 fbuf[FK_DIFF_MAX_FINE];
  double ebuf[FK_DIFF_MAX_FINE];
  const int R = d->half_width;
  fk_vec3 *f = fbuf + 2 * R;
  double *e = ebuf + 2 * R;
  /* central where it fits in the range, or may leave it */
  const int fits = t - R * h >= lo && t + R * h <= hi;
  int rc = inside && !fits ? 1 : central_values(d, &pe, t, h, f, e);
  const int central = rc == 0;
  if (central) fk_diff_apply(d, f, e, t, h, out);
  else if (rc > 0) rc = one_sided(d, &pe, t, h, out);
  if (rc < 0) {
    if (bad_t) *bad_t = pe.bad_t;
    return -1;
  }
  /* fresh rounding: the same stencil shifted by fractions of h (inward,
   * for a one-sided one, where it fits) */
  fk_jet pool[PROBES];
  size_t np = 0;
  pool[np++] = *out;
  for (int s = 1; s < PROBES; s++) {
    const double dt = h * s / (2.0 * PROBES);
    int r;
    if (central) {
      r = probe_at(d, &pe, out, dt, h, &pool[np].noise, &pool[np].noise_half);
      if (r < 0) {
        if (bad_t) *bad_t = pe.bad_t;
        return -1;
      }
    } else {
      point_eval q = pe;
      r = one_sided(d, &q, t + (t - lo < hi - t ? dt : -dt), h, &pool[np]);
    }
    if (r == 0) np++;
  }
  fk_diff_bound(d, out, fk_diff_pool_noise(pool, np), fk_diff_pool_noise_half(pool, np));
  return 0;
}

int fk_diff_at(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t,
               double h, fk_jet *out) {
  return fk_diff_at_in(d, alpha, ctx, t, h, -INFINITY, INFINITY, 0, out, NULL);
}
