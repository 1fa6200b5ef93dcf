/* The limits (23.45) of the twisted cubic's frame, measured by the same
 * numerical differentiation, against the closed form of the frame:
 *   T = (1, 2t, 3t^2) / |.|,  B = (6t^2, -6t, 2) / |.|,  N = B x T,
 * whence |B - (1,0,0)| ~ 1/t and |N - (0,-1,0)| ~ sqrt(13)/(3t): the
 * observed rate of convergence is 1. */
#include <float.h>
#include <math.h>

#include "check.h"
#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"

static void exact_frame(double t, fk_vec3 *N, fk_vec3 *B) {
  fk_vec3 T, b;
  fk_vec3_unit((fk_vec3){1, 2 * t, 3 * t * t}, &T);
  fk_vec3_unit((fk_vec3){6 * t * t, -6 * t, 2}, &b);
  *B = b;
  *N = fk_vec3_cross(b, T);
}

int main(void) {
  const fk_curve *c = fk_catalog_find("twisted_cubic");
  CHECK(c->has_limit_frame);
  const fk_mat3 L = c->limit_frame;
  const fk_vec3 N_inf = {L.m[0][1], L.m[1][1], L.m[2][1]};
  const fk_vec3 B_inf = {L.m[0][2], L.m[1][2], L.m[2][2]};
  CHECK(N_inf.y == -1 && B_inf.x == 1); /* (23.45) as stated */

  double t[12];
  for (int i = 0; i < 6; i++) t[i] = -pow(10, i + 1), t[6 + i] = pow(10, i + 1);
  fk_limit_row rows[12];
  CHECK(fk_limit_table(c->alpha, NULL, 8, N_inf, B_inf, t, 12, rows) == FK_OK);
  for (int i = 0; i < 12; i++) {
    fk_vec3 N, B;
    exact_frame(t[i], &N, &B);
    /* The closed form itself, in double, is good to ~1e-16 absolute, far
     * below dN ~ 1e-6 at |t| = 1e6; the error bars must cover the
     * difference, and be small enough to show the limit: below dN / 100. */
    double dN = fk_vec3_dist(N, N_inf), dB = fk_vec3_dist(B, B_inf);
    CHECK(!rows[i].degenerate);
    CHECK_NEAR(rows[i].dN, dN, rows[i].dN_error + 4 * DBL_EPSILON);
    CHECK_NEAR(rows[i].dB, dB, rows[i].dB_error + 4 * DBL_EPSILON);
    CHECK(rows[i].dN_error < 1e-2 * dN && rows[i].dB_error < 1e-2 * dB);
    /* Rate 1 from the asymptotics above: |t| >= 100 is within 1% of it. */
    if (fabs(t[i]) >= 100) {
      CHECK_NEAR(rows[i].rate_N, 1.0, 1e-2);
      CHECK_NEAR(rows[i].rate_B, 1.0, 1e-2);
    }
  }
  CHECK(isnan(rows[0].rate_N) && isnan(rows[6].rate_N));

  /* Section 23.7: adjoining F_inf closes t -> F(t) into a loop in SO(3).
   * Its class, independently: lift the closed-form frames (T, N, B above)
   * along the same loop t = tan(s), s in (-pi/2, pi/2), from F_inf back to
   * F_inf. The numerical loop must agree, and its sampling resolve it
   * (steps far below pi/2). */
  fk_quat q_inf = fk_quat_from_mat3(L), q = q_inf;
  for (int i = 0; i <= 20000; i++) {
    fk_quat next = q_inf;
    if (i < 20000) {
      double s = -0.5 * FK_PI + FK_PI * (i + 0.5) / 20000, tt = tan(s);
      fk_vec3 Nc, Bc, Tc;
      exact_frame(tt, &Nc, &Bc);
      fk_vec3_unit((fk_vec3){1, 2 * tt, 3 * tt * tt}, &Tc);
      next = fk_quat_from_mat3(fk_mat3_from_cols(Tc, Nc, Bc));
    }
    if (fk_quat_dot(next, q) < 0) next = fk_quat_neg(next);
    q = next;
  }
  const int exact_closed = fk_lift_closed(q_inf, q);
  int closed;
  double gap;
  CHECK(fk_limit_loop_lift(c->alpha, NULL, 8, L, 4000, &closed, &gap) == FK_OK);
  CHECK(gap < 0.1);
  CHECK(closed == exact_closed);
  return fk_check_failures();
}
