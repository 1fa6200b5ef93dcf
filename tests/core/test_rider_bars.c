/* The rider's verdicts with bars (rider.h, "Verdicts with bars"; checks.h,
 * fk_extreme, fk_verdict_beyond) against answers worked out by hand.
 *
 * Synthetic frames, values and bars set by hand. Timed, the track's up
 *   given as z, T = x everywhere, speed v = sqrt(g) (so v^2 / g = 1),
 *   principal normal N = (0, n_y, n_z) with curvature kappa, speed_rate
 *   a: the specific force is f = (a / g) T + kappa N + z, so
 *     g_vertical = 1 + kappa n_z, g_lateral = f . (z x x) = kappa n_y,
 *     g_longitudinal = a / g;
 *   with tangent_error = frame_error = 0 and curvature_error dk the bar
 *   of all three is (5/3) dk + 16 eps (1 + kappa) (rider.h: c = 5/3 when
 *   timed), so dk = 0.6 b gives the bar b to ~1e-14. Sample 6 has dk =
 *   +inf, sample 8 tangent_error = NaN: both unverified.
 *
 * A straight chain lift at 30 degrees, (t cos 30, 0, t sin 30), the train
 *   held at v0 (lift_end = n): a = 0, f = z, so g_longitudinal = T_z =
 *   sin 30 = 1/2 exactly, g_vertical = |z - T_z T| = cos 30 (the bank
 *   puts up along f_perp), g_lateral = 0: never weightless, within every
 *   comfort limit. Then the reproducer of the sample coaster's sample 133
 *   (the bug 'coaster chain lift sample 133', whose CLI test is
 *   tests/cli/test_cmd_ride_chain_lift_g_within_bars.py): one sample's tangent
 *   pitched to 33.1 degrees with the bars the frames gave it there
 *   (tangent_error = frame_error = 1.78, curvature_error 0.048). Its
 *   g_longitudinal is then sin 33.1 = 0.546 and its g_vertical cos 33.1 =
 *   0.838 with a bar of 2 x 1.78 + ...: neither may set an extreme or a
 *   verdict for certain; both must show as undecided / possible. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/checks.h"
#include "frenetkit/verdicts.h"
#include "frenetkit/frames.h"
#include "frenetkit/rider.h"
#include "frenetkit/rmf.h"
#include "frenetkit/vec3.h"

#define G FK_STANDARD_GRAVITY
#define EPS DBL_EPSILON
#define NS 9

/* Comparisons of values set by hand: the computed g carry a few eps of 6 */
#define HAND_TOL 1e-13

/* Frames of NS samples from the table (see the top of the file). */
typedef struct synth {
  double t[NS], k[NS], dk[NS], dT[NS], dN[NS], sp[NS], spr[NS], s[NS];
  fk_vec3 p[NS], T[NS], N[NS], up[NS];
  unsigned char deg[NS];
  fk_frames f;
} synth;

static const double GV[NS] = {1.0, 4.0, 6.0, 5.5, -0.5, 0.05, 1.0, -2.0, 1.0};
static const double GL[NS] = {0.0, 1.6, 0.0, 0.0, 0.0, -1.55, 0.0, 0.0, 0.0};
static const double GT[NS] = {0.0, 0.3, 0.9, 0.2, 0.0, 0.1, 0.5, -0.4, 0.0};
static const double BAR[NS] = {0.01, 0.01, 3.0, 0.1, 0.1, 0.1, 0.1, 0.2, 0.1};

static void synth_init(synth *y) {
  memset(y, 0, sizeof *y);
  for (int i = 0; i < NS; i++) {
    y->t[i] = y->s[i] = i;
    y->p[i] = fk_vec3_make(i, 0, 0);
    y->T[i] = fk_vec3_make(1, 0, 0);
    y->up[i] = fk_vec3_make(0, 0, 1);
    y->k[i] = hypot(GV[i] - 1, GL[i]);
    y->N[i] = y->k[i] > 0 ? fk_vec3_make(0, GL[i] / y->k[i], (GV[i] - 1) / y->k[i])
                          : fk_vec3_make(0, 0, 1);
    y->dk[i] = 0.6 * BAR[i];
    y->sp[i] = sqrt(G);
    y->spr[i] = GT[i] * G;
  }
  y->dk[6] = INFINITY;
  y->dT[8] = NAN;
  fk_frames *f = &y->f;
  f->n = NS;
  f->order = 8;
  f->t = y->t;
  f->point = y->p;
  f->T = y->T;
  f->N = y->N;
  f->curvature = y->k;
  f->curvature_error = y->dk;
  f->tangent_error = y->dT;
  f->frame_error = y->dN;
  f->speed = y->sp;
  f->speed_rate = y->spr;
  f->arclength = y->s;
  f->degenerate = y->deg;
}

static void check_extreme(const char *what, fk_extreme e, size_t sample, size_t could,
                          size_t farthest, double bound) {
  printf("  %-18s sample %zu (want %zu), could_exceed %zu (%zu), farthest %zu (%zu)\n", what,
         e.sample, sample, e.could_exceed, could, e.farthest, farthest);
  CHECK(e.sample == sample && e.could_exceed == could && e.farthest == farthest);
  CHECK(e.bound == bound);
}

static void check_count(const char *what, fk_rider_count c, size_t certain, size_t first_c,
                        size_t possible, size_t first_p) {
  printf("  %-18s certain %zu (want %zu, first %zu), possible %zu (want %zu, first %zu)\n",
         what, c.certain, certain, c.first_certain, c.possible, possible, c.first_possible);
  CHECK(c.certain == certain && c.first_certain == first_c);
  CHECK(c.possible == possible && c.first_possible == first_p);
}

/* The table:
 *   i    gv     gl     gt    bar
 *   0    1.0    0      0     0.01
 *   1    4.0    1.6    0.3   0.01   lateral certainly beyond 1.5
 *   2    6.0    0      0.9   3.0    largest gv, gt, but bar > margin
 *   3    5.5    0      0.2   0.1    certainly over +5 g
 *   4   -0.5    0      0     0.1    certainly weightless
 *   5    0.05  -1.55   0.1   0.1    possibly weightless, lateral
 *   6    1.0    0      0.5   inf    unverified (curvature_error)
 *   7   -2.0    0     -0.4   0.2    certainly weightless, under -1.5 g
 *   8    1.0    0      0     NaN    unverified (tangent_error)
 * Extremes (largest x - e for a max, smallest x + e for a min):
 *   gv max 3 (5.4); beyond 5.6: 2 (9.0), 6, 8 -> 3, farthest 6, +inf
 *   gv min 7 (-1.8); below -2.2: 6, 8 (2 reaches only 3.0) -> 2
 *   gl max 1 (1.59); beyond 1.61: 2 (3.0), 6, 8 -> 3
 *   gl min 5 (-1.45); below -1.65: 2 (-3.0), 6, 8 -> 3
 *   gt max 1 (0.29); beyond 0.31: 2 (3.9), 6, 8 -> 3
 *   gt min 7 (-0.2); below -0.6: 2 (-2.1), 6, 8 -> 3
 * Verdicts:
 *   weightless (gv + e < 0): 4, 7 certain; 5 (0.05 - 0.1 < 0 <= 0.15), 6,
 *     8 possible
 *   over +5: 3 certain (5.4 > 5); 2 (3.0 .. 9.0), 6, 8 possible
 *   under -1.5: 7 certain (-1.8); 6, 8 possible (4 reaches only -0.6)
 *   |lateral| > 1.5: 1 certain (1.59); 2 (up to 3.0), 5 (1.45 .. 1.65),
 *     6, 8 possible */
static void test_synthetic(void) {
  puts("synthetic frames, values and bars by hand");
  synth y;
  synth_init(&y);
  double gv[NS], gl[NS], gt[NS], ev[NS], el[NS], et[NS];
  unsigned char wl[NS], wp[NS];
  fk_rider out = {0};
  out.g_vertical = gv;
  out.g_lateral = gl;
  out.g_longitudinal = gt;
  out.g_vertical_error = ev;
  out.g_lateral_error = el;
  out.g_longitudinal_error = et;
  out.weightless = wl;
  out.weightless_possible = wp;
  fk_rider_opts o = fk_rider_opts_default();
  o.timed = 1;
  o.up = y.up;
  fk_rider_summary s;
  CHECK(fk_rider_compute(&y.f, NULL, &o, &out, &s) == FK_OK);
  for (int i = 0; i < NS; i++) {
    CHECK_NEAR(gv[i], GV[i], HAND_TOL);
    CHECK_NEAR(gl[i], GL[i], HAND_TOL);
    CHECK_NEAR(gt[i], GT[i], HAND_TOL);
    if (i == 6 || i == 8) {
      CHECK(ev[i] == INFINITY && el[i] == INFINITY && et[i] == INFINITY);
    } else {
      CHECK_NEAR(ev[i], BAR[i], HAND_TOL);
      CHECK(el[i] == ev[i] && et[i] == ev[i]);
    }
    CHECK(wl[i] == (i == 4 || i == 7));
    CHECK(wp[i] == (i == 5 || i == 6 || i == 8));
  }
  check_extreme("g_vertical max", s.vertical_max, 3, 3, 6, INFINITY);
  check_extreme("g_vertical min", s.vertical_min, 7, 2, 6, -INFINITY);
  check_extreme("g_lateral max", s.lateral_max, 1, 3, 6, INFINITY);
  check_extreme("g_lateral min", s.lateral_min, 5, 3, 6, -INFINITY);
  check_extreme("g_longitudinal max", s.longitudinal_max, 1, 3, 6, INFINITY);
  check_extreme("g_longitudinal min", s.longitudinal_min, 7, 3, 6, -INFINITY);
  CHECK_NEAR(s.vertical_max.value, 5.5, HAND_TOL);
  CHECK_NEAR(s.vertical_max.error, 0.1, HAND_TOL);
  check_count("weightless", s.weightless, 2, 4, 3, 5);
  check_count("over +5 g", s.over_vertical_max, 1, 3, 3, 2);
  check_count("under -1.5 g", s.under_vertical_min, 1, 7, 2, 6);
  check_count("|lateral| > 1.5 g", s.beyond_lateral, 1, 1, 4, 2);
  CHECK(s.unverified == 2 && s.max_g_error == INFINITY);

  /* Without the unverified samples (bars made finite and large), the
   * bounds are finite: gv max could reach sample 2's 6 + 3 = 9. */
  y.dk[6] = 0.6 * 0.1;
  y.dT[8] = 0;
  CHECK(fk_rider_compute(&y.f, NULL, &o, &out, &s) == FK_OK);
  check_extreme("g_vertical max", s.vertical_max, 3, 1, 2, GV[2] + ev[2]);
  CHECK_NEAR(s.vertical_max.bound, 9.0, HAND_TOL);
  CHECK(s.unverified == 0 && s.weightless.possible == 1);
}

/* (t cos 30, 0, t sin 30): the chain lift's straight incline. */
static fk_vec3 incline(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t * sqrt(3.0) / 2, 0, t / 2);
}

static void test_chain_lift(void) {
  puts("straight chain lift at 30 degrees; one sample pitched to 33.1 degrees");
  const size_t n = 201, bad = 133;
  fk_frames f;
  fk_status st = fk_frames_compute(incline, NULL, 0, 100, n, 8, &f, NULL);
  CHECK(st == FK_OK || st == FK_EDEGENERATE); /* straight: no Frenet frame */
  fk_vec3 *rmf = malloc(n * sizeof *rmf);
  double *buf = malloc(6 * n * sizeof *buf);
  unsigned char *wl = malloc(n), *wp = malloc(n);
  CHECK(rmf && buf && wl && wp);
  if (!rmf || !buf || !wl || !wp) goto done;
  CHECK(fk_rmf_compute(f.point, f.T, n, fk_vec3_make(0, 0, 1), rmf, NULL) == FK_OK);
  fk_rider out = {0};
  out.g_vertical = buf;
  out.g_lateral = buf + n;
  out.g_longitudinal = buf + 2 * n;
  out.g_vertical_error = buf + 3 * n;
  out.g_longitudinal_error = buf + 4 * n;
  out.weightless = wl;
  out.weightless_possible = wp;
  fk_rider_opts o = fk_rider_opts_default();
  o.v0 = 3;
  o.lift_end = n;
  fk_rider_summary s;
  for (int corrupt = 0; corrupt <= 1; corrupt++) {
    if (corrupt) {
      /* the core's sample 133: T pitched by 3.1 degrees, with its bars */
      const double a = 33.1 * FK_PI / 180;
      f.T[bad] = fk_vec3_make(cos(a), 0, sin(a));
      f.tangent_error[bad] = f.frame_error[bad] = 1.78;
      f.curvature_error[bad] = 0.048;
      rmf[bad] = fk_vec3_make(-sin(a), 0, cos(a));
    }
    CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_OK);
    const double *gv = out.g_vertical, *gt = out.g_longitudinal;
    const double *ev = out.g_vertical_error, *et = out.g_longitudinal_error;
    size_t wrong = 0;
    for (size_t i = 0; i < n; i++) {
      /* the truth: 1/2 and cos 30, within each sample's own bar (+ the
       * closed forms' rounding, a few eps); held on the lift, T_z is not
       * cancelled, so the longitudinal bar must carry T's error */
      wrong += !(fabs(gt[i] - 0.5) <= et[i] + 4 * EPS);
      wrong += !(fabs(gv[i] - sqrt(3.0) / 2) <= ev[i] + 4 * EPS);
      wrong += wl[i]; /* never weightless for certain */
    }
    CHECK(wrong == 0);
    /* the extreme is a good sample's 1/2, never the 0.546 */
    CHECK_NEAR(s.longitudinal_max.value, 0.5, s.longitudinal_max.error + 4 * EPS);
    CHECK(s.longitudinal_max.sample != bad && s.longitudinal_max.error < 1e-12);
    CHECK(s.weightless.certain == 0);
    CHECK(s.over_vertical_max.certain + s.under_vertical_min.certain + s.beyond_lateral.certain ==
          0);
    if (!corrupt) {
      /* an exact line: the frames' bars are rounding, nothing undecided
       * beyond rounding, nothing possible */
      CHECK(s.weightless.possible == 0 && s.under_vertical_min.possible == 0 &&
            s.beyond_lateral.possible == 0);
      continue;
    }
    printf("  sample %zu: g_longitudinal %.4f +- %.3f, g_vertical %.4f +- %.3f; max %.4f at "
           "%zu, bound %.3f\n",
           bad, gt[bad], et[bad], gv[bad], ev[bad], s.longitudinal_max.value,
           s.longitudinal_max.sample, s.longitudinal_max.bound);
    CHECK_NEAR(gt[bad], sin(33.1 * FK_PI / 180), 4 * EPS);
    /* the bad sample is what could exceed the extreme, as far as its bar */
    CHECK(s.longitudinal_max.could_exceed >= 1 && s.longitudinal_max.farthest == bad);
    CHECK_NEAR(s.longitudinal_max.bound, gt[bad] + et[bad], 4 * EPS);
    CHECK(s.vertical_min.farthest == bad && s.vertical_min.bound < 0);
    /* cos 33.1 - 2 x 1.78 < -1.5, and 0 +- 3.56 reaches 1.5: possible */
    CHECK(s.weightless.possible == 1 && s.weightless.first_possible == bad && wp[bad]);
    CHECK(s.under_vertical_min.possible == 1 && s.beyond_lateral.possible == 1);
    CHECK(s.over_vertical_max.possible == 0); /* 0.838 + 3.57 < 5 */
  }
done:
  free(rmf);
  free(buf);
  free(wl);
  free(wp);
  fk_frames_free(&f);
}

/* 0 x inf: a bar that does not act is not carried. A level straight
 * track, energy mode, no friction, with an unverified frame_error where
 * kappa = 0: the bar of f_perp has kappa dN with kappa = 0 (no part), and
 * g_longitudinal = -mu |f_perp| with mu = 0 carries none of f_perp's. */
static fk_vec3 level(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t, 0, 0);
}

static void test_zero_times_infinity(void) {
  puts("an unverified bar that does not act");
  const size_t n = 50;
  fk_frames f;
  fk_status st = fk_frames_compute(level, NULL, 0, 10, n, 8, &f, NULL);
  CHECK(st == FK_OK || st == FK_EDEGENERATE);
  fk_vec3 *rmf = malloc(n * sizeof *rmf);
  double *buf = malloc(3 * n * sizeof *buf);
  CHECK(rmf && buf);
  if (rmf && buf) {
    CHECK(fk_rmf_compute(f.point, f.T, n, fk_vec3_make(0, 0, 1), rmf, NULL) == FK_OK);
    f.frame_error[7] = INFINITY; /* kappa = 0 on a line */
    f.curvature[7] = 0;
    fk_rider out = {0};
    out.g_vertical = buf;
    out.g_vertical_error = buf + n;
    out.g_longitudinal_error = buf + 2 * n;
    fk_rider_opts o = fk_rider_opts_default();
    o.v0 = 5;
    fk_rider_summary s;
    CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_OK);
    CHECK(isfinite(buf[n + 7]) && isfinite(buf[2 * n + 7]) && s.unverified == 0);
    /* the curvature's bar does act (v^2 dk): unverified */
    f.curvature_error[9] = NAN;
    CHECK(fk_rider_compute(&f, rmf, &o, &out, &s) == FK_OK);
    CHECK(buf[n + 9] == INFINITY && isfinite(buf[2 * n + 9]) && s.unverified == 1);
    CHECK(s.vertical_max.sample != 9 && s.vertical_min.sample != 9);
    CHECK(s.vertical_max.could_exceed >= 1 && s.vertical_max.bound == INFINITY);
  }
  free(rmf);
  free(buf);
  fk_frames_free(&f);
}

int main(void) {
  test_synthetic();
  test_chain_lift();
  test_zero_times_infinity();
  return fk_check_failures();
}
