/* frenetkit/frenet.h -- the Frenet frame of one sample, from a jet.
 *
 *   int fk_frenet_from_jet(const fk_jet *jet, fk_frenet *out);
 *
 * With v = |alpha'|, c = alpha' x alpha'' (section 7.3, Theorem 7.13):
 *   T = alpha' / v,  B = c / |c|,  N = B x T,
 *   curvature kappa = |c| / v^3,  torsion tau = (c . alpha''') / |c|^2,
 *   and d v / dt = (alpha' . alpha'') / v (for the arclength quadrature).
 * F = [T N B] is in SO(3) (section 23.7): B is re-orthogonalised against T
 * before N is formed, so |F^T F - I| and |det F - 1| stay within a few eps.
 *
 * Error bars. The jet's componentwise bounds e1, e2, e3 on alpha',
 * alpha'', alpha''' are carried through to first order, each error against
 * the exact vector it multiplies, with absolute values taken last
 * (|x| is the vector of absolute values, c = alpha' x alpha'', c^ = c/|c|):
 *   ec       <= e1 x |alpha''| + |alpha'| x e2, per component of c
 *   dv       <= |alpha'| . e1 / v
 *   d|c|     <= e1 . |alpha'' x c^| + e2 . |c^ x alpha'|
 *   dkappa   <= d|c| / v^3 + 3 kappa dv / v
 *   d(det)   <= e1 . |alpha'' x alpha'''| + e2 . |alpha''' x alpha'| + e3 . |c|
 *   dtau     <= d(det) / |c|^2 + 2 |tau| d|c| / |c|
 * (the triple product's three terms: what cancels inside a cross product is
 * not charged, which keeps the torsion's bar near the error when the
 * components differ in size by orders, tests/core/test_frames_property.c)
 * so they bound the true error as long as the jet's bounds do (the
 * second-order terms are smaller by another factor e / |alpha^(m)|). The
 * frame vectors get norm bounds: |dT| <= 2 |e1| / v, |dB| <= 2 |ec| / |c|,
 * |dN| <= |dB| + |dT|.
 *
 * Degenerate geometry. The frame does not exist where alpha' = 0 or kappa = 0.
 * A sample is flagged degenerate when v <= dv (the speed is zero within its
 * error) or kappa <= kappa_error (the curvature is): then N = B = 0 and
 * torsion = torsion_error = 0; T is alpha' / v when v > dv, else 0 with
 * T_error = 2 (any unit vector is within 2 of the truth). Nothing is NaN. Returns the degenerate flag (0 or 1).
 */
#ifndef FRENETKIT_FRENET_H
#define FRENETKIT_FRENET_H

#include "frenetkit/diff.h"
#include "frenetkit/types.h"

typedef struct fk_frenet {
  fk_vec3 T, N, B;
  double speed, speed_error, speed_rate; /* |alpha'|, its bound, d/dt */
  double T_error, N_error, B_error;      /* norm bounds on the vectors */
  double curvature, curvature_error;
  double torsion, torsion_error;
  int degenerate;
} fk_frenet;

int fk_frenet_from_jet(const fk_jet *jet, fk_frenet *out);

/* F = [T N B] as a matrix (columns). */
fk_mat3 fk_frenet_matrix(const fk_frenet *f);

#endif
