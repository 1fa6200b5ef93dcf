/* The rotation-minimising frame by double reflection (Wang, Juttler, Zheng
 * and Liu 2008), its holonomy, its twist against the Frenet frame, and the
 * inflections of a sampled curve. See rmf.h. */
#include "frenetkit/rmf.h"

#include <float.h>
#include <math.h>

#include "frenetkit/vec3.h"

/* Two points closer than this many eps relative to their size are the same
 * point: their difference is then made of rounding errors (each component
 * of x_{i+1} - x_i is rounded once, and the points themselves carry half an
 * ulp each), so the chord's direction means nothing. */
#define COINCIDENT_EPS 4.0
/* |v2| below this many eps: t_{i+1} and the reflected tangent tL are unit
 * vectors to ~2 eps each (normalisation), tL has ~3 eps more from the
 * reflection, so two equal ones differ by up to ~10 eps; 32 eps leaves a
 * factor of 3 above that. */
#define C2_EPS 32.0
/* r0 parallel to t0: its normal part is rounding noise when it is below a
 * few eps |r0| (the projection r0 - (r0.t0) t0 cancels to ~4 eps |r0|). */
#define PARALLEL_EPS 16.0
/* 1 + a.b below this: the smallest rotation taking a to b (unit) has an
 * axis k = a x b with |k|^2 = (1 - a.b)(1 + a.b), known to ~eps absolutely;
 * k k / (1 + a.b) then has an error ~ eps / sqrt(1 + a.b) <= 1e-12. */
#define ANTIPARALLEL_TOL 1e-8

static int is_zero3(fk_vec3 v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

/* Reflection of v in the plane normal to the unit vector u. */
static fk_vec3 reflect(fk_vec3 v, fk_vec3 u) {
  return fk_vec3_sub(v, fk_vec3_scale(u, 2.0 * fk_vec3_dot(u, v)));
}

/* v with its component along the unit t removed, normalised, into *out;
 * 0 (and *out = 0) if nothing is left. */
static int perp_unit(fk_vec3 v, fk_vec3 t, fk_vec3 *out) {
  return fk_vec3_unit(fk_vec3_sub(v, fk_vec3_scale(t, fk_vec3_dot(v, t))), out);
}

/* The smallest rotation taking the unit a to the unit b, applied to v:
 * v + k x v + k x (k x v) / (1 + a.b), k = a x b (Rodrigues' formula with
 * sin = |k|, 1 - cos = |k|^2 / (1 + cos)); the identity when a = b. Returns
 * 0 without writing when a and b are (nearly) opposite. */
static int min_rotate(fk_vec3 a, fk_vec3 b, fk_vec3 v, fk_vec3 *out) {
  const double c1 = 1.0 + fk_vec3_dot(a, b);
  if (!(c1 > ANTIPARALLEL_TOL)) return 0;
  const fk_vec3 k = fk_vec3_cross(a, b);
  const fk_vec3 kv = fk_vec3_cross(k, v);
  *out = fk_vec3_add(fk_vec3_add(v, kv), fk_vec3_scale(fk_vec3_cross(k, kv), 1.0 / c1));
  return 1;
}

/* Some unit vector normal to the unit t: only for input that defeats
 * every other rule (it cannot arise from reflections in exact arithmetic). */
static fk_vec3 any_normal(fk_vec3 t) {
  const double ax = fabs(t.x), ay = fabs(t.y), az = fabs(t.z);
  fk_vec3 e = {0, 0, 0};
  if (ax <= ay && ax <= az) e.x = 1;
  else if (ay <= az) e.y = 1;
  else e.z = 1;
  fk_vec3 r;
  fk_vec3_unit(fk_vec3_cross(t, e), &r);
  return r;
}

static int coincident(fk_vec3 a, fk_vec3 b, fk_vec3 d) {
  const double size = fmax(fk_vec3_max_abs(a), fk_vec3_max_abs(b));
  return fk_vec3_max_abs(d) <= COINCIDENT_EPS * DBL_EPSILON * size;
}

fk_status fk_rmf_compute(const fk_vec3 *point, const fk_vec3 *T, size_t n,
                         fk_vec3 r0, fk_vec3 *r_out, fk_vec3 *s_out) {
  if (n == 0 || !point || !T || !r_out || !fk_vec3_isfinite(r0)) return FK_EINVAL;
  size_t first = n; /* the first sample with a tangent */
  for (size_t i = 0; i < n; i++) {
    if (!fk_vec3_isfinite(point[i]) || !fk_vec3_isfinite(T[i])) return FK_ENONFINITE;
    if (first == n && !is_zero3(T[i])) first = i;
  }
  if (first == n) return FK_EDEGENERATE;

  fk_vec3 t, r;
  fk_vec3_unit(T[first], &t);
  const double r0n = fk_vec3_norm(r0);
  {
    const fk_vec3 rp = fk_vec3_sub(r0, fk_vec3_scale(t, fk_vec3_dot(r0, t)));
    if (!(fk_vec3_norm(rp) > PARALLEL_EPS * DBL_EPSILON * r0n)) return FK_EINVAL;
    fk_vec3_unit(rp, &r);
  }
  r_out[0] = r;
  if (s_out) s_out[0] = fk_vec3_cross(t, r);
  for (size_t i = 0; i + 1 < n; i++) {
    fk_vec3 tn; /* the tangent of sample i + 1: its own, or t carried on */
    if (!fk_vec3_unit(T[i + 1], &tn)) tn = t;
    const fk_vec3 v1 = fk_vec3_sub(point[i + 1], point[i]);
    fk_vec3 rn;
    if (coincident(point[i], point[i + 1], v1)) {
      if (!min_rotate(t, tn, r, &rn)) rn = r;
    } else {
      fk_vec3 u1;
      fk_vec3_unit(v1, &u1);
      const fk_vec3 rL = reflect(r, u1), tL = reflect(t, u1);
      const fk_vec3 v2 = fk_vec3_sub(tn, tL);
      fk_vec3 u2;
      if (fk_vec3_max_abs(v2) > C2_EPS * DBL_EPSILON && fk_vec3_unit(v2, &u2))
        rn = reflect(rL, u2);
      else
        rn = rL;
    }
    if (!perp_unit(rn, tn, &r)) r = any_normal(tn);
    t = tn;
    r_out[i + 1] = r;
    if (s_out) s_out[i + 1] = fk_vec3_cross(t, r);
  }
  return FK_OK;
}

double fk_rmf_holonomy(fk_vec3 T0, fk_vec3 r0, fk_vec3 Tn, fk_vec3 rn) {
  fk_vec3 t0, tn, a, b;
  if (!fk_vec3_isfinite(r0) || !fk_vec3_isfinite(rn) || !fk_vec3_unit(T0, &t0) || !fk_vec3_unit(Tn, &tn))
    return NAN;
  if (!min_rotate(tn, t0, rn, &rn)) return NAN;
  /* the parts normal to t0, with fk_rmf_compute's rule for "parallel" */
  const fk_vec3 p0 = fk_vec3_sub(r0, fk_vec3_scale(t0, fk_vec3_dot(r0, t0)));
  const fk_vec3 pn = fk_vec3_sub(rn, fk_vec3_scale(t0, fk_vec3_dot(rn, t0)));
  if (!(fk_vec3_norm(p0) > PARALLEL_EPS * DBL_EPSILON * fk_vec3_norm(r0)) ||
      !(fk_vec3_norm(pn) > PARALLEL_EPS * DBL_EPSILON * fk_vec3_norm(rn)))
    return NAN;
  fk_vec3_unit(p0, &a);
  fk_vec3_unit(pn, &b);
  const double ang = atan2(fk_vec3_dot(t0, fk_vec3_cross(a, b)), fk_vec3_dot(a, b));
  return ang <= -FK_PI ? FK_PI : ang;
}

void fk_rmf_twist(const fk_vec3 *T, const fk_vec3 *N, const fk_vec3 *r,
                  const unsigned char *degenerate, size_t n, double *twist) {
  if (!T || !N || !r || !twist) return;
  const double two_pi = 2.0 * FK_PI;
  int have_prev = 0;
  double prev = 0.0;
  for (size_t i = 0; i < n; i++) {
    fk_vec3 t;
    if ((degenerate && degenerate[i]) || is_zero3(N[i]) || is_zero3(r[i]) ||
        !fk_vec3_unit(T[i], &t)) {
      twist[i] = 0.0;
      continue;
    }
    double th = atan2(fk_vec3_dot(t, fk_vec3_cross(r[i], N[i])), fk_vec3_dot(r[i], N[i]));
    if (!have_prev) {
      if (th <= -FK_PI) th = FK_PI;
    } else {
      /* into (prev - pi, prev + pi]: k = floor(d + 1/2) gives
       * th + 2 pi k - prev = 2 pi (k - d) in (-pi, pi], so an exact half
       * turn (a sampled flip) goes to +pi */
      th += two_pi * floor((prev - th) / two_pi + 0.5);
    }
    twist[i] = th;
    prev = th;
    have_prev = 1;
  }
}

static int missing(const double *curvature, const double *curvature_error,
                   const fk_vec3 *N, const unsigned char *degenerate, size_t i) {
  if (degenerate && degenerate[i]) return 1;
  if (is_zero3(N[i])) return 1;
  if (curvature) {
    const double e = curvature_error ? curvature_error[i] : 0.0;
    if (!(curvature[i] > e)) return 1;
  }
  return 0;
}

static void emit(fk_inflection *out, size_t max, size_t *count, fk_inflection x) {
  if (*count < max) out[*count] = x;
  (*count)++;
}

size_t fk_find_inflections(const double *t, const double *curvature,
                           const double *curvature_error, const fk_vec3 *N,
                           const unsigned char *degenerate, size_t n,
                           fk_inflection *out, size_t max) {
  if (!t || !N || n == 0) return 0;
  if (!out) max = 0;
  size_t count = 0;
  size_t i = 0;
  while (i < n) {
    if (missing(curvature, curvature_error, N, degenerate, i)) {
      const size_t first = i;
      while (i < n && missing(curvature, curvature_error, N, degenerate, i)) i++;
      const size_t last = i - 1;
      fk_inflection x;
      x.first = first;
      x.last = last;
      x.t = first == last ? t[first] : 0.5 * (t[first] + t[last]);
      if (first == 0 || last == n - 1)
        x.flip = -1;
      else
        x.flip = fk_vec3_dot(N[first - 1], N[last + 1]) < 0.0 ? 1 : 0;
      emit(out, max, &count, x);
      continue;
    }
    if (i > 0 && !missing(curvature, curvature_error, N, degenerate, i - 1) &&
        fk_vec3_dot(N[i - 1], N[i]) < 0.0) {
      fk_inflection x;
      x.first = i - 1;
      x.last = i;
      x.flip = 1;
      x.t = 0.5 * (t[i - 1] + t[i]);
      if (curvature) {
        const double k0 = curvature[i - 1], k1 = curvature[i];
        if (k0 + k1 > 0.0) x.t = t[i - 1] + (t[i] - t[i - 1]) * (k0 / (k0 + k1));
      }
      emit(out, max, &count, x);
    }
    i++;
  }
  return count;
}
