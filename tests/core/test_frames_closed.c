/* Closed tracks (fk_sample_opts.closed, frames.h): fk_frames_from_samples
 * on one period of a closed curve, every window centred by wrapping
 * around the ends.
 *
 * Curves, with their closed forms (kappa = |a' x a''| / |a'|^3, tau =
 * (a' x a'') . a''' / |a' x a''|^2 from the derivatives written out by
 * hand below):
 *   Viviani's curve (1 + cos t, sin t, 2 sin(t/2)), period 4 pi;
 *   the trefoil knot (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t),
 *   period 2 pi (its curvature varies by a factor 3.8 along the loop; the
 *   torsion of both changes sign, so its errors are measured against its
 *   largest value);
 *   an ellipse (2 cos t, sin t, 0), period 2 pi, for the lift (below).
 * Sampled at n points of one period, t_i = t0 + (i + u_i) P / n, u_i
 * uniform in [-J, J] (J = 0 or 0.3, every sample, the first too: a closed
 * track has no special sample), t0 = 0.7 (the seam at no special point),
 * quantised to 1e-9 (clean) or with Gaussian noise sigma = 1e-4 per
 * component (fixed, printed seed).
 *
 * What is checked:
 *   honest: every sample's curvature and torsion within its bar, the first
 *     and last included, and a frame at every sample;
 *   no ends: the worst error over the END_FRACTION of the samples at each
 *     end is no worse than ENDS_VS_MIDDLE times the worst over the same
 *     number of samples anywhere else on the loop (each stretch of that
 *     length compared, so the test does not depend on where the curve is
 *     hardest); the open fit of the same samples, whose end windows are
 *     one-sided, is worse at the ends than the closed one by OPEN_VS_CLOSED
 *     at least;
 *   a cyclic shift: the same samples started elsewhere (sample s first,
 *     the ones before it moved one period on) give at each point values
 *     that agree within the two bars (the largest disagreement in units of
 *     them is printed: 0.1 to 0.3), and fitted points within the noise;
 *   the repeat: n + 1 samples, the last the first one period on, give
 *     samples 0..n-1 bit for bit the n-sample fit's, and the last
 *     sample's values are sample 0's (the polyline and the frames close
 *     exactly), the lift continues into it and returns to +q_0 or -q_0 as
 *     the exact frames' lift does (2^14 exact frames: +q for Viviani's
 *     curve and the trefoil, -q for the ellipse), the arclength to the last
 *     is the loop's length (by composite Simpson on the exact speed, 2^16
 *     panels, independent of the program);
 *   the chord length as the parameter (the period the chords' sum with the
 *     closing chord): the curvature within its bars;
 *   bad input: the statuses and indices of frames.h; threads change no
 *     bit. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/frames.h"
#include "frenetkit/threads.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"

#define SEED 20260701u
#define QUANTUM 1e-9
#define SIGMA 1e-4
#define T0 0.7
/* The ends: 5% of the samples at each (100 of 2000): wider than the
 * widest window AUTO takes on these tracks (k <= 60 measured at sigma
 * 1e-4), so an open fit's one-sided windows all lie inside. */
#define END_FRACTION 0.05
/* The closed fit's ends are a stretch of the loop like any other: their
 * worst error is no worse than the worst over the loop's other stretches
 * of that length, up to the spread of a worst value between stretches
 * (measured here: the ends' worst is at most 1.13 times the other
 * stretches' worst, over the 8 tracks and both quantities); 2 leaves room. */
#define ENDS_VS_MIDDLE 2.0
/* The open fit's worst end error over the closed fit's: its end windows
 * are one-sided, with a larger noise gain and a larger truncation for the
 * same width, and AUTO narrows them. Measured 2.9 to 150 over the 8
 * tracks and both quantities (the printout); 2 fails a closed fit that
 * is no better than the open one at its ends (a ratio of 1: the same
 * windows). */
#define OPEN_VS_CLOSED 2.0

typedef struct curve {
  const char *name;
  double period;
  void (*jet)(double t, fk_vec3 d[4]); /* alpha, alpha', alpha'', alpha''' */
} curve;

static void viviani(double t, fk_vec3 d[4]) {
  d[0] = (fk_vec3){1 + cos(t), sin(t), 2 * sin(t / 2)};
  d[1] = (fk_vec3){-sin(t), cos(t), cos(t / 2)};
  d[2] = (fk_vec3){-cos(t), -sin(t), -sin(t / 2) / 2};
  d[3] = (fk_vec3){sin(t), -cos(t), -cos(t / 2) / 4};
}
static void trefoil(double t, fk_vec3 d[4]) {
  d[0] = (fk_vec3){sin(t) + 2 * sin(2 * t), cos(t) - 2 * cos(2 * t), -sin(3 * t)};
  d[1] = (fk_vec3){cos(t) + 4 * cos(2 * t), -sin(t) + 4 * sin(2 * t), -3 * cos(3 * t)};
  d[2] = (fk_vec3){-sin(t) - 8 * sin(2 * t), -cos(t) + 8 * cos(2 * t), 9 * sin(3 * t)};
  d[3] = (fk_vec3){-cos(t) - 16 * cos(2 * t), sin(t) - 16 * sin(2 * t), 27 * cos(3 * t)};
}
/* an ellipse, planar: its frame turns once about B, so its lift ends at
 * -q_0 (the odd class), where the two curves above close */
static void ellipse(double t, fk_vec3 d[4]) {
  d[0] = (fk_vec3){2 * cos(t), sin(t), 0};
  d[1] = (fk_vec3){-2 * sin(t), cos(t), 0};
  d[2] = (fk_vec3){-2 * cos(t), -sin(t), 0};
  d[3] = (fk_vec3){2 * sin(t), -cos(t), 0};
}
static const curve VIVIANI = {"viviani", 4 * FK_PI, viviani};
static const curve ELLIPSE = {"ellipse", 2 * FK_PI, ellipse};
static const curve TREFOIL = {"trefoil", 2 * FK_PI, trefoil};

static void truth(const curve *c, double t, double *kappa, double *tau) {
  fk_vec3 d[4];
  c->jet(t, d);
  const fk_vec3 x = fk_vec3_cross(d[1], d[2]);
  const double v = fk_vec3_norm(d[1]), xx = fk_vec3_dot(x, x);
  *kappa = sqrt(xx) / (v * v * v);
  *tau = fk_vec3_dot(x, d[3]) / xx;
}

/* The loop's length: composite Simpson on |alpha'| over one period,
 * 2^16 panels (the speed is smooth and periodic: the error is far below
 * the 1e-9 asked). */
static double loop_length(const curve *c) {
  const int m = 1 << 16;
  const double h = c->period / m;
  double s = 0;
  for (int j = 0; j <= m; j++) {
    fk_vec3 d[4];
    c->jet(T0 + j * h, d);
    const double w = j == 0 || j == m ? 1 : j % 2 ? 4 : 2;
    s += w * fk_vec3_norm(d[1]);
  }
  return s * h / 3;
}

/* Whether the Frenet frame's sign-continuous quaternion lift returns to
 * +q after one period (section 23.5: the loop's homotopy class), from the
 * exact frames at 2^14 points of the period (the frame turns by well
 * under pi/2 between them: |darboux| |alpha'| <= ~5 over steps of
 * 4 pi / 2^14). */
static int lift_closes(const curve *c) {
  const int m = 1 << 14;
  fk_quat q0 = {0, 0, 0, 0}, last = q0;
  for (int j = 0; j <= m; j++) {
    fk_vec3 d[4], T, B;
    c->jet(T0 + c->period * j / m, d);
    CHECK(fk_vec3_unit(d[1], &T) && fk_vec3_unit(fk_vec3_cross(d[1], d[2]), &B));
    const fk_vec3 N = fk_vec3_cross(B, T);
    fk_quat q = fk_quat_from_mat3(fk_mat3_from_cols(T, N, B));
    if (j && fk_quat_dot(q, last) < 0) q = fk_quat_neg(q);
    if (!j) q0 = q;
    last = q;
  }
  return fk_quat_dot(last, q0) > 0;
}

static double gauss(void) {
  const double u = fk_rng_uniform(DBL_MIN, 1.0), v = fk_rng_uniform(0.0, 1.0);
  return sqrt(-2.0 * log(u)) * cos(2.0 * FK_PI * v);
}

/* n samples of one period and, at [n], the first one period on (t[n] =
 * t[0] + P, p[n] = p[0]) for the repeat test. */
typedef struct track {
  size_t n;
  double *t;
  fk_vec3 *p;
} track;

static track make(const curve *c, size_t n, double jitter, double sigma) {
  track k = {n, malloc((n + 1) * sizeof(double)), malloc((n + 1) * sizeof(fk_vec3))};
  const double dt = c->period / (double)n;
  for (size_t i = 0; i < n; i++) {
    k.t[i] = T0 + ((double)i + fk_rng_uniform(-jitter, jitter)) * dt;
    fk_vec3 d[4];
    c->jet(k.t[i], d);
    fk_vec3 a = d[0];
    if (sigma > 0) {
      a.x += sigma * gauss(); a.y += sigma * gauss(); a.z += sigma * gauss();
    } else {
      a.x = round(a.x / QUANTUM) * QUANTUM;
      a.y = round(a.y / QUANTUM) * QUANTUM;
      a.z = round(a.z / QUANTUM) * QUANTUM;
    }
    k.p[i] = a;
  }
  k.t[n] = k.t[0] + c->period;
  k.p[n] = k.p[0];
  return k;
}
static void drop(track *k) { free(k->t); free(k->p); }

static fk_sample_opts opts(int order, long hw, int closed, double period) {
  return (fk_sample_opts){.order = order, .half_window = hw, .closed = closed, .period = period};
}

/* The largest |tau| over the loop (a dense sampling of the closed form,
 * 2^14 points: the torsion's scale, by which its errors are measured, as
 * it changes sign on both curves). */
static double tau_scale(const curve *c) {
  double m = 0;
  for (int j = 0; j < 1 << 14; j++) {
    double kap, tau;
    truth(c, T0 + c->period * j / (1 << 14), &kap, &tau);
    m = fmax(m, fabs(tau));
  }
  return m;
}

typedef struct ends {
  double end[2], middle[2]; /* curvature, torsion: the worst at the ends;
                               the worst other stretch's worst */
  size_t outside;           /* values outside their bars (no frame counts) */
} ends;

/* The errors of the curvature relative to the truth (which is >= 0.2 on
 * both curves) and of the torsion relative to its scale: the worst over
 * the END_FRACTION of the samples at each end (one stretch of 2 E samples
 * across the seam), and the largest worst over the loop's other stretches
 * of that length. Counts the values outside their bars. */
static ends end_errors(const curve *c, const fk_frames *f) {
  const size_t n = f->n, E = (size_t)(END_FRACTION * (double)n);
  const double ts = tau_scale(c);
  double *e = malloc(2 * n * sizeof *e);
  ends r = {{0, 0}, {0, 0}, 0};
  for (size_t i = 0; i < n; i++) {
    double kap, tau;
    truth(c, f->t[i], &kap, &tau);
    const double dk = fabs(f->curvature[i] - kap), dt = fabs(f->torsion[i] - tau);
    r.outside += f->degenerate[i] || !(dk <= f->curvature_error[i]) ||
                 !(dt <= f->torsion_error[i]);
    e[2 * i] = f->degenerate[i] ? INFINITY : dk / kap;
    e[2 * i + 1] = f->degenerate[i] ? INFINITY : dt / ts;
  }
  for (int q = 0; q < 2; q++) {
    for (size_t i = 0; i < n; i++)
      if (i < E || i + E >= n) r.end[q] = fmax(r.end[q], e[2 * i + q]);
    for (size_t a = E; a + 2 * E <= n - E; a += 2 * E) {
      double w = 0;
      for (size_t i = a; i < a + 2 * E; i++) w = fmax(w, e[2 * i + q]);
      r.middle[q] = fmax(r.middle[q], w);
    }
  }
  free(e);
  return r;
}

/* Closed against open on one track: honest everywhere, no ends, better
 * than open at the ends. */
static void test_ends(const curve *c, double jitter, double sigma, int order) {
  const size_t n = 2000;
  track k = make(c, n, jitter, sigma);
  fk_frames fc, fo;
  fk_sample_info ic, io;
  fk_sample_opts oc = opts(order, FK_SAMPLE_WINDOW_AUTO, 1, c->period);
  fk_sample_opts oo = opts(order, FK_SAMPLE_WINDOW_AUTO, 0, 0);
  CHECK(fk_frames_from_samples(k.t, k.p, n, &oc, &fc, &ic) == FK_OK);
  CHECK(fk_frames_from_samples(k.t, k.p, n, &oo, &fo, &io) == FK_OK);
  const ends rc = end_errors(c, &fc), ro = end_errors(c, &fo);
  printf("%-8s %s %s o%d (closed k %ld..%ld)\n", c->name, jitter > 0 ? "jittered" : "uniform ",
         sigma > 0 ? "noisy" : "clean", order, ic.half_window_min, ic.half_window_max);
  for (int q = 0; q < 2; q++)
    printf("  %s  closed: ends %.2e, worst other stretch %.2e  open: ends %.2e, %.2e  "
           "open/closed at the ends %.1f\n", q ? "torsion  " : "curvature", rc.end[q],
           rc.middle[q], ro.end[q], ro.middle[q], ro.end[q] / rc.end[q]);
  printf("  outside their bars: closed %zu, open %zu\n", rc.outside, ro.outside);
  CHECK(rc.outside == 0);
  CHECK(fc.degenerate_count == 0);
  for (int q = 0; q < 2; q++) {
    CHECK(rc.end[q] <= ENDS_VS_MIDDLE * rc.middle[q]);
    CHECK(ro.end[q] >= OPEN_VS_CLOSED * rc.end[q]);
  }
  /* the widest window, inside the ends the test compares */
  CHECK((double)ic.half_window_max <= END_FRACTION * (double)n);
  fk_frames_free(&fc);
  fk_frames_free(&fo);
  drop(&k);
}

/* The same samples started at sample s: values at each point agree within
 * the two bars, and the worst disagreement relative to them is printed. */
static void test_shift(const curve *c, double jitter, double sigma, size_t s) {
  const size_t n = 2000;
  track k = make(c, n, jitter, sigma);
  track r = {n, malloc(n * sizeof(double)), malloc(n * sizeof(fk_vec3))};
  for (size_t j = 0; j < n; j++) {
    const size_t i = (j + s) % n;
    r.t[j] = j + s < n ? k.t[i] : k.t[i] + c->period;
    r.p[j] = k.p[i];
  }
  fk_frames a, b;
  fk_sample_opts o = opts(FK_SAMPLE_ORDER_AUTO, FK_SAMPLE_WINDOW_AUTO, 1, c->period);
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &a, NULL) == FK_OK);
  CHECK(fk_frames_from_samples(r.t, r.p, n, &o, &b, NULL) == FK_OK);
  size_t bad = 0;
  double worst = 0;
  for (size_t j = 0; j < n; j++) {
    const size_t i = (j + s) % n;
    const double ek = a.curvature_error[i] + b.curvature_error[j];
    const double et = a.torsion_error[i] + b.torsion_error[j];
    const double dk = fabs(a.curvature[i] - b.curvature[j]);
    const double dt = fabs(a.torsion[i] - b.torsion[j]);
    const double dp = fk_vec3_dist(a.point[i], b.point[j]);
    bad += !(dk <= ek) + !(dt <= et) + (a.degenerate[i] != b.degenerate[j]);
    worst = fmax(worst, fmax(dk / ek, dt / et));
    CHECK(dp <= 8 * (sigma > 0 ? sigma : QUANTUM)); /* the fitted points: within the noise */
  }
  printf("%-8s %s %s shift %4zu: disagreement <= %.2f of the two bars, outside %zu\n",
         c->name, jitter > 0 ? "jittered" : "uniform ", sigma > 0 ? "noisy" : "clean", s, worst,
         bad);
  CHECK(bad == 0);
  fk_frames_free(&a);
  fk_frames_free(&b);
  drop(&k);
  drop(&r);
}

/* n + 1 samples, the last repeating the first one period on. */
static void test_repeat(const curve *c, double sigma) {
  const size_t n = 2000;
  track k = make(c, n, 0.3, sigma);
  fk_frames a, b;
  fk_sample_opts o = opts(FK_SAMPLE_ORDER_AUTO, FK_SAMPLE_WINDOW_AUTO, 1, c->period);
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &a, NULL) == FK_OK);
  o.period = k.t[n] - k.t[0]; /* the span, exactly: the repeat */
  CHECK(fk_frames_from_samples(k.t, k.p, n + 1, &o, &b, NULL) == FK_OK);
  CHECK(b.n == n + 1);
  CHECK(memcmp(a.curvature, b.curvature, n * sizeof *a.curvature) == 0);
  CHECK(memcmp(a.torsion_error, b.torsion_error, n * sizeof *a.torsion_error) == 0);
  CHECK(memcmp(a.quaternion, b.quaternion, n * sizeof *a.quaternion) == 0);
  CHECK(memcmp(a.point, b.point, n * sizeof *a.point) == 0);
  CHECK(b.t[n] == k.t[n]);
  CHECK(b.curvature[n] == b.curvature[0] && b.torsion[n] == b.torsion[0]);
  CHECK(b.point[n].x == b.point[0].x && b.point[n].y == b.point[0].y &&
        b.point[n].z == b.point[0].z);
  CHECK(b.T[n].x == b.T[0].x && b.N[n].y == b.N[0].y && b.B[n].z == b.B[0].z);
  /* the lift: sign-continuous into the repeat, which is +-q_0 */
  const double dot = fk_quat_dot(b.quaternion[n], b.quaternion[0]);
  CHECK(fabs(dot) == 1.0 || fabs(fabs(dot) - 1.0) <= 4 * DBL_EPSILON);
  CHECK(fk_quat_dot(b.quaternion[n], b.quaternion[n - 1]) >= 0);
  const double L = loop_length(c), s = b.arclength[n];
  printf("%-8s repeat %s: lift q_n . q_0 = %+.0f, arclength %.12g, loop %.12g (rel %.1e)\n",
         c->name, sigma > 0 ? "noisy" : "clean", dot, s, L, fabs(s - L) / L);
  /* clean: the fitted speed's own error, ~1e-8 relative here (the
   * quadrature's h^4 v''''/720 is ~1e-12), so 1e-7, while a closing step
   * left out would miss h v, 5e-4 of L; noisy: the speed's noise through
   * the windows' gains, measured 1.6e-4 and 4.3e-5 of L, asked 1e-3 */
  CHECK(fabs(s - L) <= (sigma > 0 ? 1e-3 : 1e-7) * L);
  CHECK((dot > 0) == lift_closes(c));
  fk_frames_free(&a);
  fk_frames_free(&b);
  drop(&k);
}

/* The chord length as the parameter (the CLI's without times): the period
 * is the chords' sum with the closing chord. */
static void test_chord(const curve *c) {
  const size_t n = 2000;
  track k = make(c, n, 0.3, 0.0);
  double *u = malloc((n + 1) * sizeof *u); /* the curve's own t, for the truth */
  memcpy(u, k.t, (n + 1) * sizeof *u);
  k.t[0] = 0;
  for (size_t i = 1; i <= n; i++) k.t[i] = k.t[i - 1] + fk_vec3_dist(k.p[i], k.p[i - 1]);
  fk_frames f;
  fk_sample_opts o = opts(FK_SAMPLE_ORDER_AUTO, FK_SAMPLE_WINDOW_AUTO, 1, k.t[n]);
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, NULL) == FK_OK);
  size_t bad = 0;
  double worst = 0;
  for (size_t i = 0; i < n; i++) {
    double kap, tau;
    truth(c, u[i], &kap, &tau);
    const double dk = fabs(f.curvature[i] - kap); /* invariant under the parameter */
    bad += !(dk <= f.curvature_error[i]) + f.degenerate[i];
    worst = fmax(worst, dk / kap);
  }
  printf("%-8s chord parameter: worst curvature error %.2e, outside %zu\n", c->name, worst, bad);
  CHECK(bad == 0);
  fk_frames_free(&f);
  free(u);
  drop(&k);
}

static void test_bad_input(void) {
  const size_t n = 200;
  track k = make(&TREFOIL, n, 0.0, 0.0);
  fk_frames f;
  fk_sample_info info;
  const double span = k.t[n - 1] - k.t[0];
  fk_sample_opts o = opts(8, FK_SAMPLE_WINDOW_NONE, 1, span); /* not the repeat: p differs */
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL);
  CHECK(info.bad_index == n - 1 && f.t == NULL);
  o.period = span * (1 - 1e-6); /* shorter than the span */
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL);
  CHECK(info.bad_index == n);
  o.period = NAN;
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL && info.bad_index == n);
  o.period = INFINITY;
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL);
  o.period = -1;
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL);
  o = opts(8, FK_SAMPLE_WINDOW_NONE, 2, TREFOIL.period); /* closed is 0 or 1 */
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_EINVAL);
  /* a non-finite sample is reported as for an open track, before the period */
  o.closed = 1;
  k.p[17].z = NAN;
  CHECK(fk_frames_from_samples(k.t, k.p, n, &o, &f, &info) == FK_ENONFINITE);
  CHECK(info.bad_index == 17);
  k.p[17].z = 0;
  /* the fewest samples: the minimum open; with the repeat, one more */
  const size_t need = fk_sample_min_points(&o);
  track m = make(&TREFOIL, need, 0.0, 0.0);
  o.period = TREFOIL.period;
  CHECK(fk_frames_from_samples(m.t, m.p, need, &o, &f, &info) == FK_OK);
  fk_frames_free(&f);
  CHECK(fk_frames_from_samples(m.t, m.p, need - 1, &o, &f, &info) == FK_EINVAL);
  m.p[need - 1] = m.p[0];
  o.period = m.t[need - 1] - m.t[0];
  CHECK(fk_frames_from_samples(m.t, m.p, need, &o, &f, &info) == FK_EINVAL);
  CHECK(info.bad_index == need);
  drop(&m);
  /* a period whose gap the rounding of t loses: the extension does not
   * increase */
  track g = make(&TREFOIL, n, 0.0, 0.0);
  for (size_t i = 0; i < n; i++) g.t[i] = 1e12 + (double)i * 1e-3;
  o.period = (g.t[n - 1] - g.t[0]) * (1 + 1e-15);
  CHECK(o.period > g.t[n - 1] - g.t[0]);
  CHECK(fk_frames_from_samples(g.t, g.p, n, &o, &f, &info) == FK_EINVAL);
  CHECK(info.bad_index == n);
  drop(&g);
  drop(&k);
}

/* The same bits with 1 and 2 threads (50000 samples: two chunks), as for
 * open tracks (test_frames_samples.c). */
static void test_threads(void) {
  track k = make(&TREFOIL, 50000, 0.3, 0.0);
  fk_sample_opts o = opts(8, FK_SAMPLE_WINDOW_NONE, 1, TREFOIL.period);
  fk_check_threads_agree(k.t, k.p, k.n, &o);
  drop(&k);
}

int main(void) {
  fk_rng_seed(SEED);
  const curve *cs[2] = {&VIVIANI, &TREFOIL};
  for (int ci = 0; ci < 2; ci++) {
    for (int v = 0; v < 4; v++) {
      const double jitter = v % 2 ? 0.3 : 0.0, sigma = v >= 2 ? SIGMA : 0.0;
      test_ends(cs[ci], jitter, sigma, v >= 2 ? 4 : 8);
    }
    test_shift(cs[ci], 0.3, 0.0, 667);
    test_shift(cs[ci], 0.3, SIGMA, 1333);
    test_repeat(cs[ci], 0.0);
    test_repeat(cs[ci], SIGMA);
    test_chord(cs[ci]);
  }
  test_repeat(&ELLIPSE, 0.0);
  test_bad_input();
  test_threads();
  return fk_check_failures();
}
