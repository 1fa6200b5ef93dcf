/* frenetkit/surface.h -- generalised surfaces of revolution
 * x(u, v) = gamma(u) beta(v) (section 23.7), with unit normals and a flag
 * where the surface is singular, and the chapter's named surfaces.
 *
 * Index
 *   typedef fk_vec3 (*fk_surface_fn)(double u, double v, const void *ctx);
 *   fk_status fk_surface_sample(const fk_curve *gamma_alpha,
 *                               const double *gparams, double u0, double u1,
 *                               size_t nu, fk_alpha_fn beta, const void *bctx,
 *                               double v0, double v1, size_t nv,
 *                               fk_surface *out);
 *   fk_status fk_surface_sample_fn(fk_surface_fn f, const void *ctx,
 *                                  double u0, double u1, size_t nu,
 *                                  double v0, double v1, size_t nv,
 *                                  fk_surface *out);               (addition)
 *   size_t fk_surface_index(const fk_surface *s, size_t i, size_t j);
 *                                                                (addition)
 *   void   fk_surface_free(fk_surface *s);
 *   int    fk_surface_named(const char *name, fk_surface *out, size_t nu,
 *                           size_t nv);
 *   int    fk_surface_name_count(void);
 *   const char *fk_surface_name_at(int i);
 *   const char *fk_surface_summary(const char *name);           (addition)
 *
 * Grid: u_i = u0 + i (u1 - u0)/(nu - 1), v_j likewise, exact at the ends
 * (frames.h's rule). Point (u_i, v_j) is element fk_surface_index(s, i, j)
 * = i * nv + j of point, normal and singular: v varies fastest (row i is
 * the curve v -> x(u_i, v), i.e. the rotated copy gamma(u_i) beta), the
 * order the VTK writer (rotation_vtp.h) builds its quads in.
 *
 * Normals. N = x_u x x_v / |x_u x x_v|, the partial derivatives by the
 * toolkit's central differences (diff.h, order FK_SURFACE_DIFF_ORDER, step
 * fk_step_jet, error bars from the jets); no hand-written derivative.
 * For x = gamma(u) beta(v), differentiation being linear,
 *   x_u = sum_k beta_k(v) d/du[gamma(u) e_k],   x_v = gamma(u) beta'(v):
 * the three column curves u -> gamma(u) e_k = R[expA-quaternion of
 * alpha(u)] e_k are differentiated once per u, and beta once per v, so a
 * grid costs O(nu + nv) differentiations instead of O(nu nv), with exactly
 * the same result as differentiating u -> gamma(u) beta(v) directly (up to
 * rounding; tests/core/test_surface.c compares the two). fk_surface_sample_fn
 * differentiates u -> f(u, v) and v -> f(u, v) at every point.
 * Singular points: with error bars e_u >= |x_u - true x_u|, e_v likewise
 * (Euclidean norms of the jets' componentwise bounds), the cross product is
 * known to within
 *   bar = e_u |x_v| + |x_u| e_v + e_u e_v + 4 eps |x_u| |x_v|;
 * where |x_u x x_v| <= bar the normal is not determined: singular = 1 and
 * normal = (0, 0, 0). So a true singular point (x_u x x_v = 0) is always
 * flagged when the bars hold, and a flagged point is within the bars of
 * one. Elsewhere singular = 0 and |normal| = 1 to ~2 eps.
 */
#ifndef FRENETKIT_SURFACE_H
#define FRENETKIT_SURFACE_H

#include <stddef.h>

#include "frenetkit/curve.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Order 6: partial derivatives to ~1e-11 relative at the automatic step,
 * so the singular test resolves |x_u x x_v| down to ~1e-10 |x_u||x_v|;
 * order 8 buys little more and costs 2 nodes per stencil. */
#define FK_SURFACE_DIFF_ORDER 6

/* Grids of more points are refused (FK_EINVAL): 10^7 points of 49 bytes. */
#define FK_SURFACE_MAX_POINTS 10000000u

/* A chart x(u, v). */
typedef fk_vec3 (*fk_surface_fn)(double u, double v, const void *ctx);

typedef struct fk_surface {
  size_t nu, nv;
  fk_vec3 *point;          /* nu * nv: x(u_i, v_j) at i * nv + j */
  fk_vec3 *normal;         /* nu * nv: unit normal, or 0 where singular */
  double *u, *v;           /* nu and nv parameter values */
  unsigned char *singular; /* nu * nv: 1 where |x_u x x_v| <= its bar */
  size_t singular_count;   /* number of singular points */
} fk_surface;

/* x(u, v) = gamma(u) beta(v) (section 23.7) with gamma = expA[alpha],
 * alpha = gamma_alpha->alpha with gparams (NULL: defaults), a rotation
 * curve (rotation_curve.h), and beta(v) = beta(v, bctx) a space curve
 * (e.g. a catalog curve and its parameters). point = R[q(u)] beta(v) with
 * q = fk_so3_exp_quat(alpha(u)).
 * Returns FK_OK; FK_EINVAL (out or gamma_alpha or beta NULL, nu or nv < 2,
 * nu nv > FK_SURFACE_MAX_POINTS, a range not finite or not increasing, or
 * alpha leaving B3(pi) on the u grid: fk_rotcurve_check_ball); FK_ENOMEM;
 * FK_ENONFINITE (alpha or beta NaN/infinite on the grid or on a stencil).
 * On failure out is all zero and needs no free. */
fk_status fk_surface_sample(const fk_curve *gamma_alpha, const double *gparams,
                            double u0, double u1, size_t nu, fk_alpha_fn beta,
                            const void *bctx, double v0, double v1, size_t nv,
                            fk_surface *out);

/* The same for any chart f (partial derivatives by differences at every
 * point: 2 auto steps and 2 fk_diff_at, ~400 evaluations of f per point).
 * Same returns, without the ball check. */
fk_status fk_surface_sample_fn(fk_surface_fn f, const void *ctx, double u0,
                               double u1, size_t nu, double v0, double v1,
                               size_t nv, fk_surface *out);

/* i * nv + j: the element of (u_i, v_j). */
size_t fk_surface_index(const fk_surface *s, size_t i, size_t j);

/* Free the arrays; accepts NULL, a zeroed or an already freed struct. */
void fk_surface_free(fk_surface *s);

/* The chapter's surfaces, on an nu x nv grid (the ranges are choices made
 * here: the chapter does not print them):
 *   "figure_23_1"  gamma = rotation curve "figure_23_1" (rotation_curve.h),
 *                  u in [0, 2 pi]; beta(v) = (v, 0, 0), v in [-1, 1]: the
 *                  ruled surface of Figure 23.1, a segment of length 2
 *                  through the origin turned by gamma(u). Singular along
 *                  v = 0, where the whole u-line is the origin (x_u = 0).
 *   "figure_23_9"  the same gamma, u in [0, 2 pi]; beta(v) = (cos 5v,
 *                  sin 5v, 10v), v in [-pi/5, pi/5]: one full turn of the
 *                  helix, centred on the origin about which gamma turns it.
 *   "figure_23_3"  R[q] s(u, v), q = 1/sqrt2 + j/2 + k/2 (a unit quaternion:
 *                  1/2 + 1/4 + 1/4 = 1), s the sine surface (sin u, sin v,
 *                  sin(u + v)), u, v in [-pi, pi]. Singular where two of
 *                  cos u, cos v, cos(u + v) vanish.
 * Returns an fk_status: FK_EINVAL for an unknown name (or NULL), else as
 * fk_surface_sample. */
int fk_surface_named(const char *name, fk_surface *out, size_t nu, size_t nv);
int fk_surface_name_count(void);
/* NULL outside 0..count-1. */
const char *fk_surface_name_at(int i);
/* One line with the formula and ranges; NULL for an unknown name. */
const char *fk_surface_summary(const char *name);

#ifdef __cplusplus
}
#endif
#endif
