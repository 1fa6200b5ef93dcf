/* vec3.c -- vectors of R^3; see frenetkit/vec3.h for the contract. */
#include "frenetkit/vec3.h"

#include <math.h>

fk_vec3 fk_vec3_make(double x, double y, double z) {
  fk_vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

fk_vec3 fk_vec3_add(fk_vec3 a, fk_vec3 b) {
  return fk_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

fk_vec3 fk_vec3_sub(fk_vec3 a, fk_vec3 b) {
  return fk_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

fk_vec3 fk_vec3_scale(fk_vec3 v, double s) {
  return fk_vec3_make(s * v.x, s * v.y, s * v.z);
}

fk_vec3 fk_vec3_neg(fk_vec3 v) { return fk_vec3_make(-v.x, -v.y, -v.z); }

double fk_vec3_dot(fk_vec3 a, fk_vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

fk_vec3 fk_vec3_cross(fk_vec3 a, fk_vec3 b) {
  return fk_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
                      a.x * b.y - a.y * b.x);
}

double fk_vec3_max_abs(fk_vec3 v) {
  double m = fabs(v.x), t;
  t = fabs(v.y);
  if (t > m || isnan(t)) m = t;
  t = fabs(v.z);
  if (t > m || isnan(t)) m = t;
  if (isnan(v.x) || isnan(v.y) || isnan(v.z)) return NAN;
  return m;
}

/* When the largest component lies in [2^-500, 2^500] its square lies in
 * [2^-1000, 2^1000]: the sum of three squares (<= 3 * 2^1000) cannot
 * overflow DBL_MAX ~ 2^1024, and the largest square is normal (DBL_MIN =
 * 2^-1022), so squares of smaller components that underflow change the sum
 * by < 2^-1074 / 2^-1000 = 2^-74 relative. Outside this range the vector is
 * scaled by an exact power of two first. */
#define FK_VEC3_SAFE_MAX 0x1p500
#define FK_VEC3_SAFE_MIN 0x1p-500

double fk_vec3_norm(fk_vec3 v) {
  double m = fk_vec3_max_abs(v);
  int e;
  if (isnan(m)) return NAN;
  if (isinf(m)) return INFINITY;
  if (m == 0) return 0.0;
  if (m >= FK_VEC3_SAFE_MIN && m <= FK_VEC3_SAFE_MAX)
    return sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  (void)frexp(m, &e); /* m = f 2^e, f in [0.5, 1) */
  v = fk_vec3_make(ldexp(v.x, -e), ldexp(v.y, -e), ldexp(v.z, -e));
  return ldexp(sqrt(v.x * v.x + v.y * v.y + v.z * v.z), e);
}

double fk_vec3_dist(fk_vec3 a, fk_vec3 b) {
  return fk_vec3_norm(fk_vec3_sub(a, b));
}

int fk_vec3_unit(fk_vec3 v, fk_vec3 *out) {
  double m = fk_vec3_max_abs(v), n;
  int e;
  if (!(m > 0) || isinf(m)) { /* zero, NaN or infinite */
    if (out) *out = fk_vec3_make(0.0, 0.0, 0.0);
    return 0;
  }
  if (m >= FK_VEC3_SAFE_MIN && m <= FK_VEC3_SAFE_MAX) { /* no scaling needed */
    n = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (out) *out = fk_vec3_make(v.x / n, v.y / n, v.z / n);
    return 1;
  }
  (void)frexp(m, &e);
  /* Exact scaling (a component may lose bits only if it is < 2^-1074 times
   * the largest, i.e. negligible): the scaled vector has max in [0.5, 1). */
  v = fk_vec3_make(ldexp(v.x, -e), ldexp(v.y, -e), ldexp(v.z, -e));
  n = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (out) *out = fk_vec3_make(v.x / n, v.y / n, v.z / n);
  return 1;
}

int fk_vec3_isfinite(fk_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }
