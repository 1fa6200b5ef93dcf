/* so3.c -- skew matrices, exp and log of SO(3); see frenetkit/so3.h. */
#include "frenetkit/so3.h"

#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"

/* Below this |t| the sinc series 1 - t^2/6 + t^4/120 is used: its first
 * omitted term t^6/5040 is < 1e-18/5040 = 2e-22 there, negligible against
 * eps/2 = 1.1e-16, so the series is correctly rounded up to ~1 ulp of
 * arithmetic. Above it sin(t)/t has no cancellation (t exact, sin < 1 ulp).
 * The value is not critical; it only has to keep t = 0 out of sin(t)/t. */
#define FK_SINC_SERIES_MAX 1e-3

/* exp switches from the sinc form (coefficients applied to x itself) to
 * the unit-axis form at |x| = 1: below, x/|x| is avoided (it would be 0/0
 * at x = 0); above, the axis form cannot overflow for huge x, and x/l is
 * one correctly rounded division. Both forms are accurate on both sides,
 * so the switch point is not critical. */
#define FK_EXP_AXIS_FORM_MIN 1.0

double fk_so3_sinc(double t) {
  double t2;
  if (fabs(t) < FK_SINC_SERIES_MAX) {
    t2 = t * t;
    return 1.0 + t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0));
  }
  return sin(t) / t;
}

fk_mat3 fk_so3_skew(fk_vec3 x) {
  fk_mat3 A;
  A.m[0][0] = 0.0;  A.m[0][1] = -x.z; A.m[0][2] = x.y;
  A.m[1][0] = x.z;  A.m[1][1] = 0.0;  A.m[1][2] = -x.x;
  A.m[2][0] = -x.y; A.m[2][1] = x.x;  A.m[2][2] = 0.0;
  return A;
}

fk_vec3 fk_so3_unskew(fk_mat3 A) {
  return fk_vec3_make(0.5 * (A.m[2][1] - A.m[1][2]),
                      0.5 * (A.m[0][2] - A.m[2][0]),
                      0.5 * (A.m[1][0] - A.m[0][1]));
}

fk_mat3 fk_so3_exp(fk_vec3 x) {
  fk_mat3 R;
  fk_vec3 w;
  double l = fk_vec3_norm(x), c1, c2, h, s;
  if (!isfinite(l)) {
    int i, j;
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) R.m[i][j] = NAN;
    return R;
  }
  if (l <= FK_EXP_AXIS_FORM_MIN) {
    /* (23.13) with sin l / l and (1 - cos l)/l^2 = 0.5 sinc(l/2)^2. */
    w = x;
    c1 = fk_so3_sinc(l);
    s = fk_so3_sinc(0.5 * l);
    c2 = 0.5 * s * s;
  } else {
    /* Same formula with A[x] = l A[u]: sin l A[u] + (1 - cos l) A[u]^2,
     * 1 - cos l = 2 sin^2(l/2). */
    w = fk_vec3_make(x.x / l, x.y / l, x.z / l);
    c1 = sin(l);
    h = sin(0.5 * l);
    c2 = 2 * h * h;
  }
  /* I + c1 A[w] + c2 A[w]^2 with A[w]^2 = w w^T - |w|^2 I (Exercise 1). */
  R.m[0][0] = 1.0 - c2 * (w.y * w.y + w.z * w.z);
  R.m[1][1] = 1.0 - c2 * (w.x * w.x + w.z * w.z);
  R.m[2][2] = 1.0 - c2 * (w.x * w.x + w.y * w.y);
  R.m[0][1] = c2 * (w.x * w.y) - c1 * w.z;
  R.m[1][0] = c2 * (w.x * w.y) + c1 * w.z;
  R.m[0][2] = c2 * (w.x * w.z) + c1 * w.y;
  R.m[2][0] = c2 * (w.x * w.z) - c1 * w.y;
  R.m[1][2] = c2 * (w.y * w.z) - c1 * w.x;
  R.m[2][1] = c2 * (w.y * w.z) + c1 * w.x;
  return R;
}

fk_quat fk_so3_exp_quat(fk_vec3 x) {
  double l = fk_vec3_norm(x), h = 0.5 * l, s;
  if (!isfinite(l)) return fk_quat_make(NAN, NAN, NAN, NAN);
  if (l <= FK_EXP_AXIS_FORM_MIN) {
    s = 0.5 * fk_so3_sinc(h); /* sin(l/2)/l */
    return fk_quat_make(cos(h), s * x.x, s * x.y, s * x.z);
  }
  s = sin(h);
  return fk_quat_make(cos(h), s * (x.x / l), s * (x.y / l), s * (x.z / l));
}

fk_vec3 fk_quat_to_rotvec(fk_quat q) {
  fk_vec3 v = fk_quat_im(q), u;
  double n, th;
  if (!isfinite(q.a) || !isfinite(q.b) || !isfinite(q.c) || !isfinite(q.d) ||
      (q.a == 0 && q.b == 0 && q.c == 0 && q.d == 0))
    return fk_vec3_make(NAN, NAN, NAN);
  n = fk_vec3_norm(v);
  if (n == 0) return fk_vec3_make(0.0, 0.0, 0.0); /* q real: identity */
  th = 2 * atan2(n, fabs(q.a)); /* in (0, pi] */
  u = fk_vec3_scale(v, 1.0 / n); /* n > 0 is finite: no need to rescale */
  if (q.a < 0) {
    u = fk_vec3_neg(u);
  } else if (q.a == 0) {
    /* Rotation by exactly pi: x and -x both qualify; take the one whose
     * first nonzero component is positive. */
    int flip = u.x != 0 ? u.x < 0 : (u.y != 0 ? u.y < 0 : u.z < 0);
    if (flip) u = fk_vec3_neg(u);
  }
  return fk_vec3_scale(u, th);
}

fk_vec3 fk_so3_log(fk_mat3 R) {
  return fk_quat_to_rotvec(fk_quat_from_mat3(R));
}

double fk_so3_residual(fk_mat3 R) {
  double o = fk_mat3_orth_residual(R), d = fabs(fk_mat3_det(R) - 1.0);
  if (isnan(o) || isnan(d)) return NAN;
  return o > d ? o : d;
}
