/* exact_frames.c -- closed-form frames of the catalog's curves, from their
 * derivatives derived by hand, and the a priori accuracy of the library's
 * numerical frames there (claims.h explains the constants). */
#include <math.h>

#include "frenetkit/vec3.h"
#include "claims.h"

int vexact_from(fk_vec3 d1, fk_vec3 d2, fk_vec3 d3, vexact *e) {
  const double r = VACC_D12, r3 = VACC_D3;
  fk_vec3 c = fk_vec3_cross(d1, d2);
  double v = fk_vec3_norm(d1), nc = fk_vec3_norm(c), s;
  e->d1 = d1;
  e->d2 = d2;
  e->d3 = d3;
  if (!(nc > 0.0) || !(v > 0.0)) return -1;
  (void)fk_vec3_unit(d1, &e->T);
  e->B = fk_vec3_scale(c, 1.0 / nc);
  e->N = fk_vec3_cross(e->B, e->T);
  e->speed = v;
  e->curvature = nc / (v * v * v);
  e->torsion = fk_vec3_dot(c, d3) / (nc * nc);
  s = e->sigma = v * fk_vec3_norm(d2) / nc;
  e->T_tol = 2.0 * r;
  e->B_tol = 4.0 * r * s;
  e->N_tol = e->T_tol + e->B_tol;
  e->F_tol = sqrt(e->T_tol * e->T_tol + e->N_tol * e->N_tol + e->B_tol * e->B_tol);
  e->speed_tol = r * v;
  e->curvature_tol = r * e->curvature * (2.0 * s + 3.0);
  e->torsion_tol = r3 * (1.0 + 2.0 * s) * fk_vec3_norm(d3) / nc + 4.0 * r * s * fabs(e->torsion);
  e->closed = VACC_CLOSED * (1.0 + s);
  return 0;
}

/* helix[a, b, c](t) = (a cos t, b sin t, c t) */
int vexact_helix(const double *p, double t, vexact *e) {
  const double a = p[0], b = p[1], c = p[2], ct = cos(t), st = sin(t);
  return vexact_from(fk_vec3_make(-a * st, b * ct, c), fk_vec3_make(-a * ct, -b * st, 0.0),
                        fk_vec3_make(a * st, -b * ct, 0.0), e);
}

/* twisted_cubic(t) = (t, t^2, t^3), (23.44) */
int vexact_twisted_cubic(double t, vexact *e) {
  return vexact_from(fk_vec3_make(1.0, 2.0 * t, 3.0 * t * t), fk_vec3_make(0.0, 2.0, 6.0 * t),
                        fk_vec3_make(0.0, 0.0, 6.0), e);
}

/* viviani[a](t) = a (1 + cos t, sin t, 2 sin(t/2)) */
int vexact_viviani(double a, double t, vexact *e) {
  const double ct = cos(t), st = sin(t), ch = cos(0.5 * t), sh = sin(0.5 * t);
  return vexact_from(fk_vec3_make(-a * st, a * ct, a * ch),
                        fk_vec3_make(-a * ct, -a * st, -0.5 * a * sh),
                        fk_vec3_make(a * st, -a * ct, -0.25 * a * ch), e);
}

double vframe_dist(const fk_frenet *f, const vexact *e) {
  double dT = fk_vec3_dist(f->T, e->T), dN = fk_vec3_dist(f->N, e->N);
  double dB = fk_vec3_dist(f->B, e->B);
  return sqrt(dT * dT + dN * dN + dB * dB);
}
