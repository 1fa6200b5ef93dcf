/* test_frames_threads.c -- the quaternion lift of fk_frames_compute does not
 * depend on how the samples are split among threads.
 *
 * frames.c sweeps contiguous chunks of >= 20000 samples, one per thread;
 * each chunk's lift is sign-continuous within the chunk, and join_lifts
 * makes chunk c continue chunk c - 1. Without the join a chunk starts from
 * fk_quat_from_mat3's canonical sign (a >= 0) wherever it happens to begin.
 *
 * Truth (derived by hand, section 23.7 and Exercise 12). The circular helix
 * (a cos t, a sin t, c t) has T = (-sin t, cos t, c/a) a/s, N = (-cos t,
 * -sin t, 0), s = sqrt(a^2 + c^2), so its frame is F(t) = R_z(t) F(0), and
 * F(0) = [T0 N0 B0] with T0 = (0, cos th, sin th), N0 = -e1, B0 = (0,
 * -sin th, cos th), th = atan2(c, a): F(0) = R_x(th) R_z(pi/2). With
 * R[p q] = R[p] R[q] the continuous lift is
 *   q(t) = (cos t/2, 0, 0, sin t/2) (cos th/2, sin th/2, 0, 0)
 *          (cos pi/4, 0, 0, sin pi/4)
 *        = (cos(th/2) cos(phi), sin(th/2) sin(phi), -sin(th/2) cos(phi),
 *           cos(th/2) sin(phi)),   phi = t/2 + pi/4,
 * whose first component is >= 0 at t = 0 (frames.h: q_0 with a >= 0) and
 * changes sign at t = pi/2. Over one period the lift ends at
 * q(2 pi) = -q(0) (the frame closes, the lift does not); over two it
 * closes, q(4 pi) = q(0). Every chunk boundary of 2 or 3 threads lies past
 * t = pi/2, where the lift has a < 0, so an unjoined chunk starts with the
 * wrong sign. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/quat.h"
#include "frenetkit/threads.h"

#define SAMPLES 100000 /* 5 chunks' worth: 2 and 3 threads both split it */
#define ORDER 8

/* The number of threads fk_frames_compute uses (threads.h). */
static void use_threads(int n) {
  fk_threads_set(n);
  CHECK(fk_threads() == n);
}

static void use_default_threads(void) { fk_threads_set(1); }

/* The closed-form lift above, for the helix with radius a and rise c. */
static fk_quat helix_lift(double a, double c, double t) {
  const double th = atan2(c, a), phi = 0.5 * t + 0.25 * FK_PI;
  return fk_quat_make(cos(0.5 * th) * cos(phi), sin(0.5 * th) * sin(phi),
                      -sin(0.5 * th) * cos(phi), cos(0.5 * th) * sin(phi));
}

static double quat_dist(fk_quat p, fk_quat q) { return fk_quat_norm(fk_quat_sub(p, q)); }

/* A bound on |q_i - q(t_i)| from the frame's error: a frame off by a
 * rotation of angle phi has its quaternion off by 2 sin(phi/4) <= phi/2,
 * and ||F' - F||_F = 2 sqrt2 sin(phi/2), so |dq| <~ ||dF||_F / (2 sqrt2)
 * <= sqrt(te^2 + 2 fe^2) / (2 sqrt2) with the frame's bars te >= |dT|,
 * fe >= |dN|, |dB|; plus the rounding of fk_quat_from_mat3 and of the
 * closed form, a few eps each (16 eps). The sign is what is tested: a
 * flipped q is 2 away, so this bound must stay below 1 (checked). */
static double lift_tol(const fk_frames *f, size_t i) {
  const double te = f->tangent_error[i], fe = f->frame_error[i];
  return sqrt(te * te + 2 * fe * fe) / (2 * sqrt(2.0)) + 16 * DBL_EPSILON;
}

/* Sign continuity along the samples (frames.h): q_i . q_{i+1} >= 0 for
 * consecutive regular samples. Returns the number of violations. */
static size_t sign_breaks(const fk_frames *f) {
  size_t bad = 0, last = f->n;
  for (size_t i = 0; i < f->n; i++) {
    if (f->degenerate[i]) continue;
    if (last < f->n && fk_quat_dot(f->quaternion[last], f->quaternion[i]) < 0) {
      if (!bad) printf("  first sign break between samples %zu and %zu\n", last, i);
      bad++;
    }
    last = i;
  }
  return bad;
}

/* Every sample against the closed-form lift; returns the worst distance. */
static double against_lift(const fk_frames *f, double a, double c) {
  double worst = 0, worst_tol = 0;
  size_t bad = 0;
  for (size_t i = 0; i < f->n; i++) {
    const double d = quat_dist(f->quaternion[i], helix_lift(a, c, f->t[i]));
    const double tol = lift_tol(f, i);
    if (!(d <= tol)) {
      if (!bad) CHECK_NEAR(d, 0.0, tol);
      bad++;
    }
    worst = fmax(worst, d);
    worst_tol = fmax(worst_tol, tol);
  }
  if (bad) printf("  %zu samples off the closed-form lift\n", bad);
  CHECK(bad == 0);
  CHECK(worst_tol < 1.0); /* else a flipped sign could pass */
  return worst;
}

/* Two results identical sample by sample (frames.h: the result does not
 * depend on the number of threads; chunks start on the 64-sample blocks
 * over which the noise is pooled, so even the bars agree bit for bit). */
static void check_identical(const fk_frames *x, const fk_frames *y, int threads) {
  size_t first = x->n;
  for (size_t i = 0; i < x->n && first == x->n; i++) {
    const fk_quat p = x->quaternion[i], q = y->quaternion[i];
    if (p.a != q.a || p.b != q.b || p.c != q.c || p.d != q.d ||
        x->curvature[i] != y->curvature[i] || x->torsion[i] != y->torsion[i] ||
        x->curvature_error[i] != y->curvature_error[i] ||
        x->torsion_error[i] != y->torsion_error[i] ||
        x->rotation_vector[i].x != y->rotation_vector[i].x ||
        x->rotation_vector[i].y != y->rotation_vector[i].y ||
        x->rotation_vector[i].z != y->rotation_vector[i].z)
      first = i;
  }
  if (first < x->n)
    printf("  %d threads: first difference from 1 thread at sample %zu (t = %.17g)\n",
           threads, first, x->t[first]);
  CHECK(first == x->n);
  CHECK(x->degenerate_count == y->degenerate_count);
}

/* The helix over `turns` periods with 1, 2 and 3 threads. */
static void test_helix_lift(int turns) {
  const fk_curve *cv = fk_catalog_find("helix");
  double p[FK_CURVE_MAX_PARAMS];
  fk_curve_default_params(cv, p);
  const double a = p[0], c = p[2];
  CHECK(p[0] == p[1]); /* the closed form is for the circular helix */
  const double t1 = 2 * FK_PI * turns;
  fk_frames one, many;
  use_threads(1);
  CHECK(fk_frames_compute(cv->alpha, p, 0, t1, SAMPLES, ORDER, &one, NULL) == FK_OK);
  CHECK(sign_breaks(&one) == 0);
  const double e1 = against_lift(&one, a, c);
  /* the ends: q(0) with a >= 0, and q(2 pi turns) = (-1)^turns q(0) */
  const fk_quat q0 = one.quaternion[0], qn = one.quaternion[one.n - 1];
  const double sign = turns % 2 ? -1.0 : 1.0;
  CHECK(q0.a >= 0);
  CHECK_NEAR(quat_dist(qn, fk_quat_scale(q0, sign)), 0.0, lift_tol(&one, 0) + lift_tol(&one, one.n - 1));
  printf("helix, %d turn(s), 1 thread: max |q - q(t)| = %.2e, q_end . q_0 = %.17g\n", turns,
         e1, fk_quat_dot(qn, q0));
  for (int threads = 2; threads <= 3; threads++) {
    use_threads(threads);
    CHECK(fk_frames_compute(cv->alpha, p, 0, t1, SAMPLES, ORDER, &many, NULL) == FK_OK);
    const size_t breaks = sign_breaks(&many);
    if (breaks) printf("  %d threads: %zu sign breaks\n", threads, breaks);
    CHECK(breaks == 0);
    against_lift(&many, a, c);
    check_identical(&one, &many, threads);
    fk_frames_free(&many);
  }
  fk_frames_free(&one);
  use_default_threads();
}

int main(void) {
  test_helix_lift(1); /* the lift ends at -q: Exercise 12's odd class */
  test_helix_lift(2); /* and closes after two turns */
  return fk_check_failures();
}
