/* frenet.h: fk_frenet_from_jet and fk_frenet_matrix against truths derived
 * here, never against the library's own formulas.
 *
 * (1) Closed forms. The helix (a cos t, a sin t, c t), a = 2, c = 3/2,
 *     w = |alpha'| = sqrt(a^2 + c^2) = 5/2:
 *       T = (-a sin t, a cos t, c) / w,  N = (-cos t, -sin t, 0),
 *       B = (c sin t, -c cos t, a) / w,
 *       kappa = a / w^2 = 0.32, tau = c / w^2 = 0.24, dv/dt = 0.
 *     The twisted cubic (t, t^2, t^3): alpha' = (1, 2t, 3t^2), alpha'' =
 *     (0, 2, 6t), alpha''' = (0, 0, 6), alpha' x alpha'' = 2 (3t^2, -3t, 1);
 *     with q = 9t^4 + 9t^2 + 1 and v^2 = 1 + 4t^2 + 9t^4:
 *       T = alpha' / v,  B = (3t^2, -3t, 1) / sqrt(q),
 *       N = B x T = (-9t^3 - 2t, 1 - 9t^4, 6t^3 + 3t) / (v sqrt(q)),
 *       kappa = 2 sqrt(q) / v^3,  tau = 12 / (4 q) = 3 / q,
 *       dv/dt = d sqrt(1 + 4t^2 + 9t^4)/dt = (4t + 18t^3) / v,
 *     at t in {0, 0.5, -1.3, 3, 10} and at t = 1e60, where kappa ~ 2e-241
 *     is representable though v^3 ~ 2.7e361 is not (the CLI's side of that
 *     bug is tests/cli/test_cmd_analyze_tube_exceeds_single_precision.py).
 *     With exact jets (err = 0) every bar is exactly 0, and F =
 *     fk_frenet_matrix has the columns T, N, B and is in SO(3) to a few eps.
 * (2) The error bars against the true error. Jets of the helix and of the
 *     cubic at random t, each derivative perturbed by a known delta_m with
 *     |delta_m,i| <= e_m,i (the jet's err), e_m,i = rho |alpha^(m)| f_i,
 *     rho log-uniform in [1e-9, 1e-6], f_i uniform in [0.1, 1]; 64 random
 *     perturbations per jet (uniform in the box, half of them at corners).
 *     Every bar (speed, T, N, B, curvature, torsion) must cover the true
 *     error of every perturbation, and be at most RATIO_MAX = 100 times the
 *     largest true error over the family. The worst ratios are printed.
 * (3) Degenerate jets as the header documents them: a straight jet
 *     (alpha'' parallel to alpha', or zero, or within its error of a line)
 *     is degenerate with N = B = 0, torsion = torsion_error = 0 and T =
 *     alpha' / v; a zero speed (exactly, or within its error) gives no
 *     tangent: T = 0 with T_error = 2. Nothing is NaN.
 *
 * Units of rounding: u = 2^-53 (a rounded operation's relative error),
 * eps = 2u = DBL_EPSILON. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "frenetkit/frenet.h"
#include "frenetkit/mat3.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON

/* Closed-form relative accuracy of kappa, tau, speed and speed_rate on the
 * exact jets, budgeted in u (worst case: the cubic; the helix has fewer).
 * The jet's components carry <= 2 roundings (3 * (t * t)); sin and cos are
 * faithful (< 1 ulp <= 2u), so the helix's jet is a helix of radius a (1 +
 * d), |d| <= 2u, which moves kappa and tau by <= 3 |d| = 6u. In the cubic,
 * c = alpha' x alpha'' needs only c_x = 12t^2 - 6t^2 (cancellation 2): its
 * terms carry <= 4u each, so c_x <= (12 + 6) 4u / 6 + u = 13u, |c| <= 15u
 * (squares, sum, sqrt); v <= 2u + 3u = 5u; kappa = |c| / v / v / v <= 15u +
 * 3 * 5u + 3u = 33u; tau = det / |c| / |c|, det = 12 exactly (c_z = 2 and
 * alpha''' = (0, 0, 6)): <= 2 * 15u + 2u = 32u. The truth's own evaluation
 * adds as much again: 66u = 33 eps. Twice that: */
#define REL_TOL (64 * EPS)
/* T, N, B: T = alpha' / v <= 5u + 2u per component; B = c / |c| (15u +
 * 2u), less its component along T, renormalised (+ ~6u); N = B x T (+
 * 3u of the cross product, + T's and B's): <= ~40u in norm, the truth's
 * closed forms ~ as much: 80u = 40 eps; with margin: */
#define VEC_TOL (64 * EPS)
/* F^T F - I and det F - 1: T and B are unit to ~3u (a norm and a
 * division), B is made perpendicular to T to ~3u, N = B x T is then unit
 * and perpendicular to ~6u: each entry of F^T F - I <= ~12u = 6 eps, and
 * det F = B . (T x N) <= ~ 3 * 6u + 3u. The header promises "a few eps": */
#define SO3_TOL (8 * EPS)

/* The bars are first order. The second-order remainder of kappa (tau)
 * is a sum of products of two relative first-order changes, each at most
 * rho / sin(theta), with coefficients at most 6 (= (-3)(-4)/2 from v^-3;
 * |c|^-2 gives 3); on these jets sin(theta) = |c| / (|alpha'| |alpha''|)
 * >= 0.17 for the cubic at |t| <= 2 (it falls with |t|: 0.174 at t = 2)
 * and 1 for the helix: the remainder is at most 6 * 2 * rho / 0.17 < 100
 * rho of the bar. A bar covers the true
 * error if err <= bar (1 + 100 rho) + the computation's own rounding
 * (REL_TOL |value|, which the bars do not claim to include). */
#define SECOND_ORDER 100.0
#define RATIO_MAX 100.0
#define N_JETS 400
#define N_PERTURB 64

static fk_vec3 v3(double x, double y, double z) { return (fk_vec3){x, y, z}; }
static double dist(fk_vec3 a, fk_vec3 b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return sqrt(dx * dx + dy * dy + dz * dz);
}
static int finite3(fk_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }
static int all_finite(const fk_frenet *f) {
  return finite3(f->T) && finite3(f->N) && finite3(f->B) && isfinite(f->speed) &&
         isfinite(f->speed_error) && isfinite(f->speed_rate) && isfinite(f->T_error) &&
         isfinite(f->N_error) && isfinite(f->B_error) && isfinite(f->curvature) &&
         isfinite(f->curvature_error) && isfinite(f->torsion) && isfinite(f->torsion_error);
}

/* The truth of one jet: the closed forms above. */
typedef struct truth {
  fk_vec3 d[4];
  fk_vec3 T, N, B;
  double speed, speed_rate, kappa, tau;
} truth;

static const double HA = 2.0, HC = 1.5, HW = 2.5; /* helix a, c, w = sqrt(a^2 + c^2) */

static truth helix_truth(double t) {
  const double s = sin(t), c = cos(t);
  truth h = {.d = {v3(HA * c, HA * s, HC * t), v3(-HA * s, HA * c, HC), v3(-HA * c, -HA * s, 0),
                   v3(HA * s, -HA * c, 0)}};
  h.T = v3(-HA * s / HW, HA * c / HW, HC / HW);
  h.N = v3(-c, -s, 0);
  h.B = v3(HC * s / HW, -HC * c / HW, HA / HW);
  h.speed = HW;
  h.speed_rate = 0;
  h.kappa = HA / (HW * HW);
  h.tau = HC / (HW * HW);
  return h;
}

static truth cubic_truth(double t) {
  truth k = {.d = {v3(t, t * t, t * t * t), v3(1, 2 * t, 3 * t * t), v3(0, 2, 6 * t),
                   v3(0, 0, 6)}};
  const double t2 = t * t, t4 = t2 * t2;
  const double q = 9 * t4 + 9 * t2 + 1, sq = sqrt(q);
  const double v = sqrt(1 + 4 * t2 + 9 * t4);
  k.T = v3(1 / v, 2 * t / v, 3 * t2 / v);
  k.B = v3(3 * t2 / sq, -3 * t / sq, 1 / sq);
  k.N = v3((-9 * t2 * t - 2 * t) / v / sq, (1 - 9 * t4) / v / sq, (6 * t2 * t + 3 * t) / v / sq);
  k.speed = v;
  k.speed_rate = (4 * t + 18 * t2 * t) / v;
  k.kappa = 2 * sq / v / v / v; /* one factor at a time: v^3 overflows at t = 1e60 */
  k.tau = 3 / q;
  return k;
}

static fk_jet exact_jet(const truth *x) {
  fk_jet j = {.h = 1};
  for (int m = 0; m <= 3; m++) j.d[m] = x->d[m];
  return j;
}

/* (1) */
static void check_closed(const char *what, double t, const truth *x) {
  const fk_jet jet = exact_jet(x);
  fk_frenet f;
  const int deg = fk_frenet_from_jet(&jet, &f);
  printf("%s at t = %g: kappa %.17g (closed form %.17g), tau %.17g (%.17g)\n", what, t,
         f.curvature, x->kappa, f.torsion, x->tau);
  CHECK(deg == 0 && f.degenerate == 0);
  CHECK_REL(f.curvature, x->kappa, REL_TOL);
  CHECK_REL(f.torsion, x->tau, REL_TOL);
  CHECK_REL(f.speed, x->speed, REL_TOL);
  /* dv/dt: relative to |alpha''| (the helix's is 0: the two products of
   * alpha' . alpha'' cancel to their rounding, <= 2u a^2 each) */
  CHECK_NEAR(f.speed_rate, x->speed_rate, REL_TOL * fk_vec3_norm(x->d[2]));
  CHECK(dist(f.T, x->T) <= VEC_TOL);
  CHECK(dist(f.N, x->N) <= VEC_TOL);
  CHECK(dist(f.B, x->B) <= VEC_TOL);
  /* exact jets: bounds of zero errors are zero */
  CHECK(f.speed_error == 0 && f.T_error == 0 && f.N_error == 0 && f.B_error == 0);
  CHECK(f.curvature_error == 0 && f.torsion_error == 0);
  /* F = [T N B] by columns, in SO(3) */
  const fk_mat3 F = fk_frenet_matrix(&f);
  const fk_vec3 col[3] = {f.T, f.N, f.B};
  for (int j = 0; j < 3; j++) {
    CHECK(F.m[0][j] == col[j].x && F.m[1][j] == col[j].y && F.m[2][j] == col[j].z);
    for (int k = 0; k < 3; k++) {
      const double g = F.m[0][j] * F.m[0][k] + F.m[1][j] * F.m[1][k] + F.m[2][j] * F.m[2][k];
      CHECK_NEAR(g, j == k ? 1.0 : 0.0, SO3_TOL);
    }
  }
  const double det = F.m[0][0] * (F.m[1][1] * F.m[2][2] - F.m[1][2] * F.m[2][1]) -
                     F.m[0][1] * (F.m[1][0] * F.m[2][2] - F.m[1][2] * F.m[2][0]) +
                     F.m[0][2] * (F.m[1][0] * F.m[2][1] - F.m[1][1] * F.m[2][0]);
  CHECK_NEAR(det, 1.0, SO3_TOL);
}

/* (2) the largest ratios seen, over all jets */
static double worst_cover[6], worst_ratio[6];
static const char *const BAR_NAME[6] = {"speed", "T", "N", "B", "curvature", "torsion"};

static void check_bars(const char *what, double t, const truth *x) {
  const double rho = exp(fk_rng_uniform(log(1e-9), log(1e-6)));
  fk_jet jet = exact_jet(x);
  for (int m = 1; m <= 3; m++) {
    const double s = rho * fk_vec3_norm(x->d[m]);
    jet.err[m] = v3(s * fk_rng_uniform(0.1, 1), s * fk_rng_uniform(0.1, 1),
                    s * fk_rng_uniform(0.1, 1));
  }
  double maxerr[6] = {0}, bar[6] = {0};
  for (int p = 0; p < N_PERTURB; p++) {
    fk_jet pj = jet;
    for (int m = 1; m <= 3; m++) {
      const fk_vec3 e = jet.err[m];
      double r[3];
      for (int i = 0; i < 3; i++) /* even p: a corner; odd p: inside the box */
        r[i] = p % 2 == 0 ? (fk_rng_uniform(-1, 1) < 0 ? -1.0 : 1.0) : fk_rng_uniform(-1, 1);
      pj.d[m] = fk_vec3_add(x->d[m], v3(r[0] * e.x, r[1] * e.y, r[2] * e.z));
    }
    fk_frenet f;
    if (fk_frenet_from_jet(&pj, &f) != 0) {
      fk_check_fail(__FILE__, __LINE__, "a perturbed jet of a curved curve is degenerate");
      printf("  %s at t = %.17g, rho %.3g\n", what, t, rho);
      return;
    }
    const double err[6] = {fabs(f.speed - x->speed),   dist(f.T, x->T),
                           dist(f.N, x->N),            dist(f.B, x->B),
                           fabs(f.curvature - x->kappa), fabs(f.torsion - x->tau)};
    const double val[6] = {x->speed, 1, 1, 1, x->kappa, fabs(x->tau)};
    const double b[6] = {f.speed_error, f.T_error, f.N_error, f.B_error, f.curvature_error,
                         f.torsion_error};
    for (int k = 0; k < 6; k++) {
      /* the bar is the perturbed jet's (it is what a user gets); the
       * perturbed and exact jets' bars differ by O(rho) of themselves */
      const double allowed = b[k] * (1 + SECOND_ORDER * rho) + (k >= 1 && k <= 3 ? VEC_TOL : REL_TOL * val[k]);
      if (!(err[k] <= allowed)) {
        printf("  %s at t = %.17g, rho %.3g: %s error %.3g beyond its bar %.3g\n", what, t, rho,
               BAR_NAME[k], err[k], b[k]);
        fk_check_fail(__FILE__, __LINE__, "a bar below the true error");
      }
      if (b[k] > 0) worst_cover[k] = fmax(worst_cover[k], err[k] / b[k]);
      maxerr[k] = fmax(maxerr[k], err[k]);
      bar[k] = fmax(bar[k], b[k]);
    }
  }
  for (int k = 0; k < 6; k++) {
    const double ratio = bar[k] / maxerr[k]; /* maxerr >= rho * 1e-2 of the value: > 0 */
    worst_ratio[k] = fmax(worst_ratio[k], ratio);
    if (!(ratio <= RATIO_MAX)) {
      printf("  %s at t = %.17g, rho %.3g: %s bar %.3g is %.3g times the largest error %.3g\n",
             what, t, rho, BAR_NAME[k], bar[k], ratio, maxerr[k]);
      fk_check_fail(__FILE__, __LINE__, "a bar more than RATIO_MAX times the true error");
    }
  }
}

/* (3) */
static void check_straight(const char *what, fk_jet jet) {
  fk_frenet f;
  const int deg = fk_frenet_from_jet(&jet, &f);
  const double v = sqrt(fk_vec3_dot(jet.d[1], jet.d[1]));
  printf("straight (%s): degenerate %d, kappa %g, bar %g\n", what, deg, f.curvature,
         f.curvature_error);
  CHECK(deg == 1 && f.degenerate == 1);
  CHECK(all_finite(&f));
  CHECK(f.N.x == 0 && f.N.y == 0 && f.N.z == 0 && f.B.x == 0 && f.B.y == 0 && f.B.z == 0);
  CHECK(f.torsion == 0 && f.torsion_error == 0);
  CHECK(f.curvature <= f.curvature_error); /* kappa = 0 within its error */
  /* the tangent exists: T = alpha' / v (two roundings: the norm's 3u, the
   * division's u) */
  CHECK(f.speed > f.speed_error);
  CHECK(dist(f.T, fk_vec3_scale(jet.d[1], 1 / v)) <= 8 * EPS);
  CHECK(f.T_error < 2);
}

static void check_no_tangent(const char *what, fk_jet jet) {
  fk_frenet f;
  const int deg = fk_frenet_from_jet(&jet, &f);
  printf("no tangent (%s): degenerate %d, speed %g, bar %g\n", what, deg, f.speed,
         f.speed_error);
  CHECK(deg == 1 && f.degenerate == 1);
  CHECK(all_finite(&f));
  CHECK(f.speed <= f.speed_error);
  CHECK(f.T.x == 0 && f.T.y == 0 && f.T.z == 0 && f.T_error == 2);
  CHECK(f.N.x == 0 && f.N.y == 0 && f.N.z == 0 && f.B.x == 0 && f.B.y == 0 && f.B.z == 0);
  CHECK(f.torsion == 0 && f.torsion_error == 0);
}

int main(void) {
  /* (1) */
  for (double t = -3; t <= 3; t += 0.75) {
    const truth h = helix_truth(t);
    check_closed("helix", t, &h);
  }
  const double ts[] = {0, 0.5, -1.3, 3, 10, 1e60};
  for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) {
    const truth k = cubic_truth(ts[i]);
    check_closed("twisted cubic", ts[i], &k);
  }

  /* (2) */
  fk_rng_seed(20240611);
  for (int n = 0; n < N_JETS; n++) {
    const double t = fk_rng_uniform(-2, 2);
    const truth x = n % 2 ? cubic_truth(t) : helix_truth(3 * t);
    check_bars(n % 2 ? "twisted cubic" : "helix", t, &x);
  }
  for (int k = 0; k < 6; k++)
    printf("%-9s bar: worst true error / bar %.6f (<= 1), worst bar / largest true error "
           "%.2f (<= %g)\n",
           BAR_NAME[k], worst_cover[k], worst_ratio[k], RATIO_MAX);

  /* (3) straight: alpha'' parallel to alpha' (2 alpha', so alpha' x
   * alpha'' = 0 exactly), alpha'' = 0, and alpha'' within its error of 0
   * (kappa 1e-12 |alpha'|... below its bar) */
  fk_jet s = {.h = 1, .d = {v3(0, 0, 0), v3(1, 2, 3), v3(2, 4, 6), v3(1, 0, 0)}};
  check_straight("alpha'' = 2 alpha'", s);
  s.d[2] = v3(0, 0, 0);
  check_straight("alpha'' = 0", s);
  s.d[2] = v3(3e-12, 0, -1e-12); /* perpendicular to (1, 2, 3), |.| ~ 3e-12 */
  s.err[2] = v3(1e-10, 1e-10, 1e-10);
  check_straight("alpha'' within its error of 0", s);
  /* no tangent: alpha' = 0, and alpha' within its error of 0 */
  fk_jet z = {.h = 1, .d = {v3(0, 0, 0), v3(0, 0, 0), v3(0, 1, 0), v3(0, 0, 1)}};
  check_no_tangent("alpha' = 0", z);
  z.d[1] = v3(1e-9, 0, 0);
  z.err[1] = v3(1e-8, 1e-8, 1e-8);
  check_no_tangent("alpha' within its error of 0", z);
  return fk_check_failures();
}
