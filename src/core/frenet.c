#include "frenetkit/frenet.h"

#include <math.h>

#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

static fk_vec3 vabs(fk_vec3 v) { return (fk_vec3){fabs(v.x), fabs(v.y), fabs(v.z)}; }

/* |v| the quick way, falling back on the scaled fk_vec3_norm only where the
 * squares would overflow or underflow (the result is then not normal). */
static double norm(fk_vec3 v) {
  double n = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return isnormal(n) && n < 0x1p500 && n > 0x1p-500 ? n : fk_vec3_norm(v);
}

/* Componentwise bound on the error of a x b from bounds ea, eb on a, b:
 * |d(a_y b_z - a_z b_y)| <= ea_y |b_z| + |a_y| eb_z + ea_z |b_y| + |a_z| eb_y. */
static fk_vec3 cross_error(fk_vec3 a, fk_vec3 ea, fk_vec3 b, fk_vec3 eb) {
  fk_vec3 A = vabs(a), B = vabs(b);
  return (fk_vec3){ea.y * B.z + A.y * eb.z + ea.z * B.y + A.z * eb.y,
                   ea.z * B.x + A.z * eb.x + ea.x * B.z + A.x * eb.z,
                   ea.x * B.y + A.x * eb.y + ea.y * B.x + A.y * eb.x};
}

int fk_frenet_from_jet(const fk_jet *jet, fk_frenet *out) {
  const fk_vec3 d1 = jet->d[1], d2 = jet->d[2], d3 = jet->d[3];
  const fk_vec3 e1 = jet->err[1], e2 = jet->err[2], e3 = jet->err[3];
  const fk_vec3 zero = {0, 0, 0};
  fk_frenet f = {.T = zero, .N = zero, .B = zero};

  f.speed = norm(d1);
  /* d|alpha'| <= sum |alpha'_i| e1_i / |alpha'| (and <= |e1| when 0) */
  f.speed_error = f.speed > 0 ? fk_vec3_dot(fk_vec3_scale(vabs(d1), 1.0 / f.speed), e1) : norm(e1);
  if (!(f.speed > f.speed_error)) { /* alpha' = 0 within its error: no tangent */
    f.degenerate = 1;
    f.T_error = 2.0; /* T unknown: the largest distance of two unit vectors */
    *out = f;
    return 1;
  }
  const double v = f.speed;
  f.T = fk_vec3_scale(d1, 1.0 / v);
  f.T_error = 2.0 * norm(e1) / v;
  f.speed_rate = fk_vec3_dot(d1, d2) / v;

  const fk_vec3 c = fk_vec3_cross(d1, d2), ec = cross_error(d1, e1, d2, e2);
  const double cn = norm(c);
  /* (|c| / cn) . ec rather than |c| . ec / cn: the product can overflow
   * where the quotient cannot */
  /* d|c| = c^ . dc = dalpha' . (alpha'' x c^) + dalpha'' . (c^ x alpha'): each
   * error against the exact vector it multiplies, so what cancels inside
   * the cross products is not charged (per component |c^ . ec| would) */
  const fk_vec3 ch = cn > 0 ? fk_vec3_scale(c, 1.0 / cn) : (fk_vec3){0, 0, 0};
  const double dcn = cn > 0 ? fk_vec3_dot(e1, vabs(fk_vec3_cross(d2, ch))) +
                                  fk_vec3_dot(e2, vabs(fk_vec3_cross(ch, d1)))
                            : norm(ec);
  /* divided one factor at a time: v^3 overflows for |alpha'| > 1e102 while
   * kappa itself is representable (the twisted cubic at t = 1e60) */
  f.curvature = cn / v / v / v;
  f.curvature_error = dcn / v / v / v + 3.0 * f.curvature * f.speed_error / v;
  if (!(f.curvature > f.curvature_error)) { /* kappa = 0 within its error */
    f.degenerate = 1;
    *out = f;
    return 1;
  }

  fk_vec3 B = fk_vec3_scale(c, 1.0 / cn);
  /* B is perpendicular to T only up to rounding; remove the residue so that
   * F is orthonormal to a few eps rather than to the cancellation in c. */
  B = fk_vec3_sub(B, fk_vec3_scale(f.T, fk_vec3_dot(B, f.T)));
  f.B = fk_vec3_scale(B, 1.0 / norm(B));
  f.N = fk_vec3_cross(f.B, f.T);
  f.B_error = 2.0 * norm(ec) / cn;
  f.N_error = f.B_error + f.T_error;

  /* det = [alpha' alpha'' alpha''']: to first order d(det) = dalpha' .
   * (alpha'' x alpha''') + dalpha'' . (alpha''' x alpha') + dalpha''' . c */
  const double det = fk_vec3_dot(c, d3);
  f.torsion = det / cn / cn;
  const double ddet = fk_vec3_dot(e1, vabs(fk_vec3_cross(d2, d3))) +
                      fk_vec3_dot(e2, vabs(fk_vec3_cross(d3, d1))) + fk_vec3_dot(e3, vabs(c));
  f.torsion_error = ddet / cn / cn + 2.0 * fabs(f.torsion) * dcn / cn;
  *out = f;
  return 0;
}

fk_mat3 fk_frenet_matrix(const fk_frenet *f) {
  return fk_mat3_from_cols(f->T, f->N, f->B);
}
