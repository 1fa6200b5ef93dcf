/* Properties of fk_frames_compute over many random smooth curves, and one
 * reproducer per known bar-lying bug. Public API only (fk_frames_compute and
 * the fields of fk_frames), so it keeps working while the core changes.
 *
 * The curves (random_curve.h): each component a sum of slow sines (w in
 * [0.3, 3]), sometimes a fast one (w up to 50), polynomial terms of degree
 * <= 3, sometimes a linear term of slope up to 1e4 (mixed scale); plus two
 * fixed members, a fast helix (cos 50t, sin 50t, t) and a slow circle of
 * radius 1000 at unit speed. All derivatives are exact closed forms, so the
 * truth is kappa = |a' x a''| / |a'|^3, tau = (a' x a'') . a''' / |a' x a''|^2
 * (section 7.3), each with a bound on its own rounding (random_curve.h)
 * that is added to every tolerance; the number of samples whose verdict
 * that allowance decided is printed (it should be 0).
 *
 * Each curve is run as itself and as five transformed copies beta(u) =
 * c + lambda R alpha((u - b) / s) (random_curve.h):
 *   shift   u = t + b, |b| log-uniform in [1, 1e4], either sign;
 *   pscale  u = s t, |s| log-uniform in [1e-2, 1e2] (faster and slower
 *           curves), reversed (s < 0) with probability 1/4;
 *   rigid   a random rotation and a translation of 1e-2..1e6 (log-uniform):
 *           coordinates up to 1e6 times the curve's own size;
 *   lambda  space scaled by 1e-6..1e-5 (even curves) or 1e5..1e6 (odd),
 *           with a reflection (lambda < 0) with probability 1/4;
 *   all     all of the above at once.
 * kappa and tau are invariant under the shift, the scaling of t and the rigid
 * motion, and scale as 1/|lambda| and 1/lambda under the scaling of space.
 *
 * At every sample, for orders 2, 4, 6, 8:
 *   (a) honesty: |kappa - kappa_true| <= curvature_error (+ the truth's own
 *       rounding bound), the same for torsion, and |T - T_true| <=
 *       tangent_error, |N - N_true|, |B - B_true| <= frame_error;
 *   (b) usefulness, per run: the largest bar over the curve is at most
 *       USEFUL_RATIO times the largest true error (the error floored at the
 *       truth's rounding bound, so an exact answer does not make the ratio
 *       infinite);
 *   (c) agreement: a copy's |lambda| kappa (lambda tau) at a sample and the
 *       original's at the corresponding sample differ by at most the sum of
 *       their bars, plus the difference of the truth at the two points (the
 *       samples of a copy map back onto the original's only to rounding:
 *       ulp(1e4) / s in t).
 * A bar of +infinity (a sample the core could not verify) is honest but
 * useless: it is counted and reported separately, left out of (b) and (c),
 * and its fraction may not exceed MAX_UNVERIFIED_FRACTION. A degenerate flag
 * on a sample that is not excluded (below) is a failure: there the frame
 * exists and is well conditioned.
 *
 * Excluded samples. Where the curve is nearly straight (sin theta = |a' x
 * a''| / (|a'| |a''|) small) or nearly stops (|a'| small), the truth itself
 * is ill-conditioned: kappa's relative condition number for relative errors
 * in a', a'' is 2 / sin theta + 3, and an error e1 of a' (set by the curve's
 * size, ~ |a'|_max times the relative accuracy) moves kappa by 3 e1 / |a'|.
 * The noisiest runs here (order 2, a unit curve translated by 1e6, values
 * rounded to eps 1e6 ~ 2e-10 of the curve) differentiate twice to a
 * relative ~sqrt(2e-10) ~ 1.5e-5. Excluding sin theta < 1e-3 and |a'| <
 * 1e-3 max|a'| (over the original's samples) keeps the relative curvature
 * error below ~2e3 x 1.5e-5 = 3e-2, so the second-order terms that
 * first-order propagation drops (the core's bars, frenet.h, and this
 * test's truth bounds are both first order) are at most ~3% of a bar,
 * inside the bars' factor 2 (diff.h). Below that an honest method may
 * refuse (flag degenerate) or have bars whose first-order form is no
 * bound; that is the problem's conditioning, not the method's fault. Both
 * are rare in this family (a space curve meets sin theta = 0 in
 * codimension 2, |a'| = 0 in codimension 3); the count is printed.
 *
 * Knobs (compile-time): FK_PROPERTY_SEED, MAX_UNVERIFIED_FRACTION, and two
 * mutants of the test's own reading of the results, to show that it cannot
 * pass vacuously: -DFK_PROPERTY_MUTANT_BAR_SCALE=0.01 (bars deflated) and
 * -DFK_PROPERTY_MUTANT_KAPPA_REL=1e-6 (curvature perturbed) must fail.
 * At run time, FK_PROPERTY_DUMP="order curve copy" (copy 0 = the original,
 * 1..5 as listed above) prints that run's step and every sample, to replay
 * a failure; the parameters of every failing curve and its copies are
 * printed to 17 digits.
 *
 * The exit status is the number of failed properties (one per run and
 * property, not per sample), capped at 255: a status is 8 bits, and 256
 * failures would otherwise exit 0. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "frenetkit/frames.h"
#include "frenetkit/status.h"
#include "frenetkit/vec3.h"
#include "random_curve.h"

#ifndef FK_PROPERTY_SEED
#define FK_PROPERTY_SEED 20250611ull
#endif
/* Smooth curves on ranges where they are analytic: every sample can and
 * should be verified. */
#ifndef MAX_UNVERIFIED_FRACTION
#define MAX_UNVERIFIED_FRACTION 0.0
#endif
/* (b): the documented factor. diff.h's bars are 6 sigma of the measured
 * noise plus twice the truncation estimate, and the largest true error
 * over 500-2000 samples reaches ~3.5 sigma: a tight bar is a few times the
 * error (diff.h: 2-15x for curvature, 4-75x for torsion; the median run
 * here is 5-14x). 100 leaves an order of magnitude for the first-order
 * propagation's absolute values (frenet.h) and fails a bar that has lost
 * touch with the error. */
#define USEFUL_RATIO 100.0
/* The torsion's bar adds three triple-product terms (frenet.h), each a
 * 6-sigma bound or the arithmetic's worst case (diff.c, ARITH: 8 eps where
 * a typical sum of 7 products is off by ~3 eps), and divides by |c|^2: so
 * 3 more for the terms and ~3 for the arithmetic over curvature's factor.
 * Measured on this family: worst 233 (fast and mixed-scale curves under the
 * combined transform), median 7-8 (README, Error bars). */
#define USEFUL_RATIO_TORSION 300.0
/* The exclusion, derived above. */
#define SIN_THETA_MIN 1e-3
#define SPEED_MIN_FRACTION 1e-3

#define N_FIXED 2
/* Under the sanitizers (a Debug build 10-20 times slower) a sixth of the
 * family still runs every path; the statistics are the plain build's. */
#ifndef N_RANDOM
#define N_RANDOM 40
#endif
#define N_CURVES (N_FIXED + N_RANDOM)
#define N_COPIES 6 /* the original and five transforms */

/* ---------------------------------------------------------------------- */
/* Reading the core's results: the only place that touches fk_frames'
 * per-sample values, so that the mutants act on everything. */

typedef struct got {
  double k, ek, tau, etau, eT, eF;
  fk_vec3 T, N, B;
  int degenerate;
} got;

static got read_sample(const fk_frames *f, size_t i) {
  got g = {f->curvature[i], f->curvature_error[i], f->torsion[i], f->torsion_error[i],
           f->tangent_error[i], f->frame_error[i], f->T[i], f->N[i], f->B[i], f->degenerate[i]};
#ifdef FK_PROPERTY_MUTANT_BAR_SCALE
  g.ek *= FK_PROPERTY_MUTANT_BAR_SCALE;
  g.etau *= FK_PROPERTY_MUTANT_BAR_SCALE;
#endif
#ifdef FK_PROPERTY_MUTANT_KAPPA_REL
  g.k *= 1 + FK_PROPERTY_MUTANT_KAPPA_REL;
#endif
  return g;
}

/* An infinite bar: the core says it could not verify the sample. */
static int unverified_bar(double bar) { return isinf(bar) && bar > 0; }

/* ---------------------------------------------------------------------- */
/* Per-run statistics of one quantity. */

typedef struct qstat {
  size_t checked, inside, unverified;
  double max_bar, max_err; /* finite bars; errors floored at the truth's bound */
  double worst_lie;        /* max err / (bar + truth error) */
  double truth_rel;        /* max truth error / (|true| + the curve's kappa) */
  size_t rescued;          /* inside only thanks to the truth's rounding allowance */
  double lie_t, lie_got, lie_want, lie_bar;
} qstat;

static void q_add(qstat *q, double t, double got_v, double want, double bar, double truth_err,
                  double scale) {
  q->checked++;
  q->truth_rel = fmax(q->truth_rel, truth_err / (fabs(want) + scale));
  const double err = fabs(got_v - want);
  if (unverified_bar(bar) && !isnan(got_v)) {
    q->unverified++;
    q->inside++;
    return;
  }
  if (err <= bar + truth_err) q->inside++; /* false for NaN */
  if (err <= bar + truth_err && !(err <= bar)) q->rescued++;
  double lie = err / (bar + truth_err);
  if (isnan(lie)) lie = INFINITY;
  if (lie > q->worst_lie || q->checked == 1) {
    q->worst_lie = lie;
    q->lie_t = t;
    q->lie_got = got_v;
    q->lie_want = want;
    q->lie_bar = bar;
  }
  if (bar > q->max_bar) q->max_bar = bar;
  if (fmax(err, truth_err) > q->max_err) q->max_err = fmax(err, truth_err);
}

static double q_coverage(const qstat *q) {
  return q->checked ? (double)q->inside / (double)q->checked : 1.0;
}

/* largest bar / largest error; 0 if nothing was verified or every bar is 0 */
static double q_tightness(const qstat *q) {
  if (q->checked == q->unverified || q->max_bar == 0) return 0;
  return q->max_bar / q->max_err;
}

typedef struct run_stats {
  fk_status status;
  double bad_t;
  int bad_t_finite; /* FK_ENONFINITE, yet alpha(bad_t) is finite */
  size_t n, excluded, unverified, degenerate;
  qstat k, tau, T, F;
} run_stats;

/* What a run leaves for the agreement check (c). */
typedef struct run_keep {
  fk_frames f;
  rc_truth *truth;
  unsigned char *excluded;
} run_keep;

static void keep_free(run_keep *r) {
  fk_frames_free(&r->f);
  free(r->truth);
  free(r->excluded);
  memset(r, 0, sizeof *r);
}

static int dump_run; /* set for the run FK_PROPERTY_DUMP names */

/* Run fk_frames_compute on the copy of base under x over [u0, u1] and check
 * every sample against the truth. v_ref: the original's largest speed, for
 * the exclusion. */
static void run_case(const rc_def *base, const rc_xform *x, double u0, double u1, size_t n,
                     int order, double v_ref, run_stats *st, run_keep *keep) {
  memset(st, 0, sizeof *st);
  memset(keep, 0, sizeof *keep);
  const rc_copy cp = {base, x};
  fk_alpha_fn alpha = x->identity ? base->alpha : rc_copy_alpha;
  const void *ctx = x->identity ? base->ctx : (const void *)&cp;
  st->bad_t = NAN;
  st->status = fk_frames_compute(alpha, ctx, u0, u1, n, order, &keep->f, &st->bad_t);
  if (st->status == FK_ENONFINITE) {
    /* frames.h: bad_t is where alpha was NaN or infinite */
    const fk_vec3 p = alpha(st->bad_t, ctx);
    st->bad_t_finite = isfinite(p.x) && isfinite(p.y) && isfinite(p.z);
  }
  if (st->status != FK_OK && st->status != FK_EDEGENERATE) return;
  fk_frames *f = &keep->f;
  st->n = f->n;
  if (dump_run)
    printf("dump: step %.17g, step mode %d, stride %zu; columns t, kappa, true, bar, |err|,"
           " tau, true, bar, |err|, degenerate (excluded samples left out)\n",
           f->step, (int)f->step_mode, f->grid_stride);
  keep->truth = calloc(f->n, sizeof *keep->truth);
  keep->excluded = calloc(f->n, 1);
  if (!keep->truth || !keep->excluded) {
    fprintf(stderr, "out of memory\n");
    exit(255);
  }
  for (size_t i = 0; i < f->n; i++) {
    rc_truth tr;
    rc_jet bj;
    double t;
    rc_copy_truth(&cp, f->t[i], &tr, &t, &bj);
    keep->truth[i] = tr;
    /* the exclusion from the base curve's own derivatives: invariant */
    const fk_vec3 c = fk_vec3_cross(bj.d[1], bj.d[2]);
    const double v = fk_vec3_norm(bj.d[1]);
    const double sin_theta = fk_vec3_norm(c) / (v * fk_vec3_norm(bj.d[2]));
    if (!(sin_theta >= SIN_THETA_MIN) || !(v >= SPEED_MIN_FRACTION * v_ref)) {
      keep->excluded[i] = 1;
      st->excluded++;
      continue;
    }
    const got g = read_sample(f, i);
    if (dump_run)
      printf("dump %.17g %.10e %.10e %.3e %.3e %.10e %.10e %.3e %.3e %d\n", f->t[i], g.k,
             tr.kappa, g.ek, fabs(g.k - tr.kappa), g.tau, tr.tau, g.etau, fabs(g.tau - tr.tau),
             g.degenerate);
    if (unverified_bar(g.ek) || unverified_bar(g.etau)) st->unverified++;
    q_add(&st->k, f->t[i], g.k, tr.kappa, g.ek, tr.e_kappa, tr.kappa);
    q_add(&st->T, f->t[i], fk_vec3_dist(g.T, tr.T), 0, g.eT, tr.e_T, 1);
    if (g.degenerate) {
      st->degenerate++;
      continue;
    }
    q_add(&st->tau, f->t[i], g.tau, tr.tau, g.etau, tr.e_tau, tr.kappa);
    q_add(&st->F, f->t[i], fmax(fk_vec3_dist(g.N, tr.N), fk_vec3_dist(g.B, tr.B)), 0, g.eF,
          tr.e_F, 1);
  }
}

/* The verdicts of one run: one failure per failed property, each message
 * naming the run. Returns the number of failures. */
static int judge_run(const char *who, const run_stats *st) {
  char msg[512];
  int fails = 0;
  if (st->status != FK_OK) {
    snprintf(msg, sizeof msg, "%s: fk_frames_compute returned %s (bad_t %.17g)", who,
             fk_status_str(st->status), st->bad_t);
    fk_check_fail(__FILE__, __LINE__, msg);
    fails++;
    if (st->bad_t_finite) {
      snprintf(msg, sizeof msg, "%s: bad_t %.17g is not where alpha is NaN or infinite", who,
               st->bad_t);
      fk_check_fail(__FILE__, __LINE__, msg);
      fails++;
    }
    if (st->status != FK_EDEGENERATE) return fails;
  }
  const struct { const char *name; const qstat *q; double useful; } Q[4] = {
      {"curvature", &st->k, USEFUL_RATIO},
      {"torsion", &st->tau, USEFUL_RATIO_TORSION},
      {"T", &st->T, 0},
      {"N,B", &st->F, 0}};
  for (int j = 0; j < 4; j++) {
    const qstat *q = Q[j].q;
    if (q->inside < q->checked) {
      snprintf(msg, sizeof msg,
               "%s: %s outside its bar at %zu of %zu samples (coverage %.4f); worst at t = %.17g:"
               " got %.17g, true %.17g, bar %.3g, error %.3g = %.3g x (bar + truth's rounding)",
               who, Q[j].name, q->checked - q->inside, q->checked, q_coverage(q), q->lie_t,
               q->lie_got, q->lie_want, q->lie_bar, fabs(q->lie_got - q->lie_want), q->worst_lie);
      fk_check_fail(__FILE__, __LINE__, msg);
      fails++;
    }
    if (Q[j].useful > 0 && q_tightness(q) > Q[j].useful) {
      snprintf(msg, sizeof msg,
               "%s: %s bars useless: largest bar %.3g is %.3g x the largest true error %.3g"
               " (limit %g)",
               who, Q[j].name, q->max_bar, q_tightness(q), q->max_err, Q[j].useful);
      fk_check_fail(__FILE__, __LINE__, msg);
      fails++;
    }
  }
  const size_t used = st->n - st->excluded;
  if ((double)st->unverified > MAX_UNVERIFIED_FRACTION * (double)used) {
    snprintf(msg, sizeof msg, "%s: %zu of %zu samples unverified (infinite bar), allowed %g", who,
             st->unverified, used, MAX_UNVERIFIED_FRACTION);
    fk_check_fail(__FILE__, __LINE__, msg);
    fails++;
  }
  if (st->degenerate) {
    snprintf(msg, sizeof msg,
             "%s: %zu samples flagged degenerate where the frame exists and is well"
             " conditioned (sin theta >= %g, speed >= %g of the largest)",
             who, st->degenerate, SIN_THETA_MIN, SPEED_MIN_FRACTION);
    fk_check_fail(__FILE__, __LINE__, msg);
    fails++;
  }
  return fails;
}

/* ---------------------------------------------------------------------- */
/* (c) agreement of a copy with the original. When (a) holds for both runs
 * and the truth is right, (c) follows; it is checked anyway because it is
 * what a user sees (two descriptions of one curve, two answers), and
 * because it does not rest on the closed form being the right one: the
 * truth enters only as the difference between two nearby points of the
 * same smooth function, which a wrong closed form of the right
 * smoothness would give too. */

typedef struct agree_stats {
  size_t checked, k_bad, tau_bad;
  double worst_k, worst_tau; /* max |difference| / tolerance */
} agree_stats;

static void agree(const run_keep *o, const run_keep *c, const rc_xform *x, agree_stats *a) {
  memset(a, 0, sizeof *a);
  const size_t n = o->f.n;
  if (c->f.n != n || !o->truth || !c->truth) return;
  const double L = fabs(x->lambda);
  for (size_t i = 0; i < n; i++) {
    const size_t j = x->s > 0 ? i : n - 1 - i;
    if (o->excluded[j] || c->excluded[i]) continue;
    const got go = read_sample(&o->f, j), gc = read_sample(&c->f, i);
    if (unverified_bar(go.ek) || unverified_bar(gc.ek)) continue;
    const rc_truth *to = &o->truth[j], *tc = &c->truth[i];
    a->checked++;
    /* |lambda| kappa_copy and kappa_orig: each within its bar of its
     * truth; the truths differ by what the two points' truths differ by
     * (computed, with their rounding); the two products round by eps. */
    const double kc = gc.k * L;
    const double tol_k = L * (gc.ek + tc->e_kappa) + go.ek + to->e_kappa +
                         fabs(tc->kappa * L - to->kappa) + 2 * RC_EPS * (fabs(kc) + fabs(go.k));
    const double dk = fabs(kc - go.k) / tol_k;
    if (!(dk <= 1)) a->k_bad++;
    if (!(dk <= a->worst_k)) a->worst_k = isnan(dk) ? INFINITY : dk;
    if (go.degenerate || gc.degenerate || unverified_bar(go.etau) || unverified_bar(gc.etau))
      continue;
    const double tcv = gc.tau * x->lambda;
    const double tol_t = L * (gc.etau + tc->e_tau) + go.etau + to->e_tau +
                         fabs(tc->tau * x->lambda - to->tau) +
                         2 * RC_EPS * (fabs(tcv) + fabs(go.tau));
    const double dt = fabs(tcv - go.tau) / tol_t;
    if (!(dt <= 1)) a->tau_bad++;
    if (!(dt <= a->worst_tau)) a->worst_tau = isnan(dt) ? INFINITY : dt;
  }
}

/* ---------------------------------------------------------------------- */
/* The property test. */

static void print_xform(const rc_xform *x) {
  if (x->identity) {
    printf("identity");
    return;
  }
  printf("%s: b %.17g, s %.17g, lambda %.17g, c (%.17g, %.17g, %.17g), R rows", x->kind, x->b, x->s,
         x->lambda, x->c.x, x->c.y, x->c.z);
  for (int i = 0; i < 3; i++)
    printf(" (%.17g, %.17g, %.17g)", x->R.m[i][0], x->R.m[i][1], x->R.m[i][2]);
}

static void random_rotation(fk_mat3 *R) {
  rc_rotation(fk_rng_unit_vec(), fk_rng_uniform(0, 2 * FK_PI), R);
}

static void make_copies(int index, rc_xform x[N_COPIES]) {
  for (int k = 0; k < N_COPIES; k++) x[k] = rc_identity();
  x[0].kind = "original";
  x[1].kind = "shift";
  x[1].b = rc_sign(0.5) * rc_log_uniform(1, 1e4);
  x[2].kind = "pscale";
  x[2].s = rc_sign(0.25) * rc_log_uniform(1e-2, 1e2);
  x[3].kind = "rigid";
  random_rotation(&x[3].R);
  x[3].c = fk_vec3_scale(fk_rng_unit_vec(), rc_log_uniform(1e-2, 1e6));
  x[4].kind = "lambda";
  x[4].lambda = rc_sign(0.25) * (index % 2 ? rc_log_uniform(1e5, 1e6) : rc_log_uniform(1e-6, 1e-5));
  x[5].kind = "all";
  x[5].b = rc_sign(0.5) * rc_log_uniform(1, 1e4);
  x[5].s = rc_sign(0.25) * rc_log_uniform(1e-2, 1e2);
  random_rotation(&x[5].R);
  x[5].lambda = rc_sign(0.25) * rc_log_uniform(1e-6, 1e6);
  x[5].c = fk_vec3_scale(fk_rng_unit_vec(), fabs(x[5].lambda) * rc_log_uniform(1e-2, 1e3));
  for (int k = 1; k < N_COPIES; k++) x[k].identity = 0;
}

static void fixed_curves(rc_curve *c) {
  /* fast: (cos 50t, sin 50t, t); kappa = 2500/2501, tau = 50/2501 */
  c[0] = (rc_curve){.tag = "fixed: fast helix (cos 50t, sin 50t, t)", .t0 = 0, .t1 = 2};
  rc_add(&c[0], 0, (rc_term){.kind = RC_SIN, .a = 1, .w = 50, .phi = FK_PI / 2});
  rc_add(&c[0], 1, (rc_term){.kind = RC_SIN, .a = 1, .w = 50, .phi = 0});
  rc_add(&c[0], 2, (rc_term){.kind = RC_POLY, .a = 1, .deg = 1});
  /* slow: a circle of radius 1000 at unit speed; kappa = 1e-3, tau = 0 */
  c[1] = (rc_curve){.tag = "fixed: slow circle radius 1000, unit speed", .t0 = -500, .t1 = 1500};
  rc_add(&c[1], 0, (rc_term){.kind = RC_SIN, .a = 1000, .w = 1e-3, .phi = FK_PI / 2});
  rc_add(&c[1], 1, (rc_term){.kind = RC_SIN, .a = 1000, .w = 1e-3, .phi = 0});
}

typedef struct order_summary {
  size_t runs, failed_runs, samples, excluded, unverified, degenerate, status_fail;
  size_t dishonest_runs, useless_runs, disagree_runs;
  double cov_k, cov_tau, cov_T, cov_F; /* worst (smallest) */
  double tight_k, tight_tau;           /* worst (largest) */
  double lie_k, lie_tau;               /* worst err / bar */
  double truth_rel;                    /* the truth's largest relative rounding bound */
  size_t rescued;                      /* samples inside only thanks to it */
  size_t nt;                           /* tightness of each run, for the median */
  double tk[N_CURVES * N_COPIES], tt[N_CURVES * N_COPIES];
  char where_cov_k[64], where_cov_tau[64], where_tight_k[64], where_tight_tau[64];
} order_summary;

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}
static double median(double *v, size_t n) {
  if (!n) return 0;
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

typedef struct kind_count { size_t runs, dishonest, useless, status; } kind_count;

/* The truth machinery (random_curve.h) against a hand closed form at one
 * point, within the truth's own rounding bound; returns that truth. */
static rc_truth truth_matches(const rc_jet *j, double kappa, double tau) {
  rc_truth tr;
  rc_truth_of(j, &tr);
  CHECK_NEAR(tr.kappa, kappa, tr.e_kappa);
  CHECK_NEAR(tr.tau, tau, tr.e_tau);
  return tr;
}

static void test_random_curves(void) {
  fk_rng_seed(FK_PROPERTY_SEED);
  static rc_curve curves[N_CURVES];
  static rc_xform xf[N_CURVES][N_COPIES];
  static size_t nsamp[N_CURVES];
  static double vref[N_CURVES];
  static int printed[N_CURVES];
  fixed_curves(curves);
  for (int c = N_FIXED; c < N_CURVES; c++) rc_random_curve(&curves[c]);
  for (int c = 0; c < N_CURVES; c++) {
    make_copies(c, xf[c]);
    nsamp[c] = (size_t)floor(rc_log_uniform(500, 2000));
    /* the original's largest speed over its samples, for the exclusion */
    vref[c] = 0;
    for (size_t i = 0; i < nsamp[c]; i++) {
      rc_jet j;
      rc_jet_of(fk_curve_sample_t(curves[c].t0, curves[c].t1, (long)nsamp[c], (long)i), 0,
                &curves[c], &j);
      vref[c] = fmax(vref[c], fk_vec3_norm(j.d[1]));
    }
  }
  /* self-check of the truth machinery against the fixed members' hand
   * closed forms, to the truth's own bound (which must itself be small) */
  {
    rc_jet j;
    rc_jet_of(0.3, 0, &curves[0], &j);
    const rc_truth tr = truth_matches(&j, 2500.0 / 2501.0, 50.0 / 2501.0);
    CHECK(tr.e_kappa <= 1e-13 && tr.e_tau <= 1e-13);
    rc_jet_of(700, 0, &curves[1], &j);
    truth_matches(&j, 1e-3, 0);
  }
  /* FK_PROPERTY_DUMP="order curve copy" (copy 0..5 as in make_copies)
   * prints that run's samples, for replaying a failure. */
  int dump[3] = {-1, -1, -1};
  const char *dump_env = getenv("FK_PROPERTY_DUMP");
  if (dump_env && sscanf(dump_env, "%d %d %d", &dump[0], &dump[1], &dump[2]) != 3) dump[0] = -1;
  const int orders[4] = {2, 4, 6, 8};
  kind_count kinds[N_COPIES] = {{0}};
  for (int oi = 0; oi < 4; oi++) {
    const int order = orders[oi];
    order_summary S = {.cov_k = 1, .cov_tau = 1, .cov_T = 1, .cov_F = 1};
    strcpy(S.where_cov_k, "-");
    strcpy(S.where_cov_tau, "-");
    strcpy(S.where_tight_k, "-");
    strcpy(S.where_tight_tau, "-");
    for (int c = 0; c < N_CURVES; c++) {
      const rc_def def = {"random", rc_alpha, rc_jet_of, &curves[c]};
      run_keep orig = {0};
      for (int k = 0; k < N_COPIES; k++) {
        const rc_xform *x = &xf[c][k];
        double u0 = x->s * curves[c].t0 + x->b, u1 = x->s * curves[c].t1 + x->b;
        if (x->identity) {
          u0 = curves[c].t0;
          u1 = curves[c].t1;
        }
        if (u0 > u1) {
          const double tmp = u0;
          u0 = u1;
          u1 = tmp;
        }
        run_stats st;
        run_keep keep;
        dump_run = dump[0] == order && dump[1] == c && dump[2] == k;
        run_case(&def, x, u0, u1, nsamp[c], order, vref[c], &st, &keep);
        dump_run = 0;
        char who[160];
        snprintf(who, sizeof who, "order %d curve %d (%s) %s n %zu on [%.17g, %.17g]", order, c,
                 curves[c].tag, x->kind, nsamp[c], u0, u1);
        int fails = judge_run(who, &st);
        S.runs++;
        kinds[k].runs++;
        S.samples += st.n;
        S.excluded += st.excluded;
        S.unverified += st.unverified;
        S.degenerate += st.degenerate;
        if (st.status != FK_OK) {
          S.status_fail++;
          kinds[k].status++;
        }
        const int dishonest = st.k.inside < st.k.checked || st.tau.inside < st.tau.checked;
        const int useless =
            q_tightness(&st.k) > USEFUL_RATIO || q_tightness(&st.tau) > USEFUL_RATIO_TORSION;
        S.dishonest_runs += (size_t)dishonest;
        S.useless_runs += (size_t)useless;
        kinds[k].dishonest += (size_t)dishonest;
        kinds[k].useless += (size_t)useless;
#define WORST(field, val, cmp, where)                                      \
  if ((val)cmp S.field) {                                                  \
    S.field = (val);                                                       \
    snprintf(S.where, sizeof S.where, "curve %d %s", c, x->kind);          \
  }
        if (st.status == FK_OK || st.status == FK_EDEGENERATE) {
          WORST(cov_k, q_coverage(&st.k), <, where_cov_k)
          WORST(cov_tau, q_coverage(&st.tau), <, where_cov_tau)
          WORST(tight_k, q_tightness(&st.k), >, where_tight_k)
          WORST(tight_tau, q_tightness(&st.tau), >, where_tight_tau)
          S.cov_T = fmin(S.cov_T, q_coverage(&st.T));
          S.cov_F = fmin(S.cov_F, q_coverage(&st.F));
          S.lie_k = fmax(S.lie_k, st.k.worst_lie);
          S.truth_rel = fmax(S.truth_rel, fmax(st.k.truth_rel, st.tau.truth_rel));
          S.rescued += st.k.rescued + st.tau.rescued + st.T.rescued + st.F.rescued;
          S.tk[S.nt] = q_tightness(&st.k);
          S.tt[S.nt++] = q_tightness(&st.tau);
          S.lie_tau = fmax(S.lie_tau, st.tau.worst_lie);
        }
#undef WORST
        if (k == 0) {
          orig = keep;
        } else {
          agree_stats a;
          agree(&orig, &keep, x, &a);
          if (a.k_bad || a.tau_bad) {
            char msg[400];
            snprintf(msg, sizeof msg,
                     "%s: disagrees with the original at %zu (curvature) and %zu (torsion) of %zu"
                     " samples; worst |difference| = %.3g and %.3g x (the two bars + the truths'"
                     " difference)",
                     who, a.k_bad, a.tau_bad, a.checked, a.worst_k, a.worst_tau);
            fk_check_fail(__FILE__, __LINE__, msg);
            fails++;
            S.disagree_runs++;
          }
          keep_free(&keep);
        }
        if (fails) {
          S.failed_runs++;
          if (!printed[c]) {
            printed[c] = 1;
            printf("  curve %d, to reproduce (seed %llu; copies as u = s t + b, beta = c + lambda"
                   " R alpha):\n",
                   c, (unsigned long long)FK_PROPERTY_SEED);
            rc_print_curve(&curves[c]);
            for (int q = 1; q < N_COPIES; q++) {
              printf("    copy ");
              print_xform(&xf[c][q]);
              printf("\n");
            }
          }
        }
      }
      keep_free(&orig);
    }
    printf("order %d: %zu runs, %zu samples (%zu excluded as ill-conditioned, %zu unverified,"
           " %zu degenerate), %zu runs failing (%zu status, %zu dishonest, %zu useless,"
           " %zu disagreeing)\n",
           order, S.runs, S.samples, S.excluded, S.unverified, S.degenerate, S.failed_runs,
           S.status_fail, S.dishonest_runs, S.useless_runs, S.disagree_runs);
    printf("  worst coverage: curvature %.4f (%s), torsion %.4f (%s), T %.4f, N,B %.4f"
           " (must be 1)\n",
           S.cov_k, S.where_cov_k, S.cov_tau, S.where_cov_tau, S.cov_T, S.cov_F);
    printf("  worst tightness (largest bar / largest error): curvature %.3g (%s, limit %g),"
           " torsion %.3g (%s, limit %g)\n",
           S.tight_k, S.where_tight_k, USEFUL_RATIO, S.tight_tau, S.where_tight_tau,
           USEFUL_RATIO_TORSION);
    printf("  median tightness: curvature %.3g, torsion %.3g\n", median(S.tk, S.nt),
           median(S.tt, S.nt));
    printf("  worst error / bar: curvature %.3g, torsion %.3g (must be <= 1)\n", S.lie_k,
           S.lie_tau);
    printf("  the truth's own rounding bound: at most %.2g relative; %zu samples inside only"
           " thanks to it\n",
           S.truth_rel, S.rescued);
  }
  printf("per transform, over all orders (runs: status failures, dishonest, useless):\n");
  for (int k = 0; k < N_COPIES; k++)
    printf("  %-8s %4zu runs: %4zu status, %4zu dishonest, %4zu useless\n", xf[0][k].kind,
           kinds[k].runs, kinds[k].status, kinds[k].dishonest, kinds[k].useless);
  printf("random seed was %llu\n", (unsigned long long)FK_PROPERTY_SEED);
}

/* ---------------------------------------------------------------------- */
/* Reproducers: hand-written curves with hand-derived derivatives. The bound
 * on each derivative's rounding: the libm within 1 ulp, and a few
 * roundings of u = eps/2 each; written beside each. */

/* (cos t, sin t, t/2): kappa = 1 / (1 + 1/4) = 0.8, tau = 0.5 / 1.25 = 0.4. */
static fk_vec3 helix_alpha(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(cos(t), sin(t), 0.5 * t);
}
static void helix_jet(double t, double dt, const void *ctx, rc_jet *o) {
  (void)ctx;
  const double c = cos(t), s = sin(t);
  o->d[0] = fk_vec3_make(c, s, 0.5 * t);
  o->d[1] = fk_vec3_make(-s, c, 0.5);
  o->d[2] = fk_vec3_make(-c, -s, 0);
  o->d[3] = fk_vec3_make(s, -c, 0);
  o->d[4] = fk_vec3_make(c, s, 0);
  /* cos, sin within 1 ulp (<= eps), t's error times the next derivative
   * (<= 1); z' = 1/2 exact */
  for (int m = 0; m < 5; m++) o->e[m] = fk_vec3_make(RC_EPS + dt, RC_EPS + dt, m ? 0 : RC_EPS);
}

/* (1e4 t, cos t, sin t): a helix of radius 1 and rise 1e4 per radian:
 * alpha' x alpha'' = (1, 1e4 sin t, -1e4 cos t), |alpha'|^2 = 1 + 1e8, so
 * kappa = 1 / (1 + 1e8) ~ 1e-8 and tau = 1e4 / (1 + 1e8) ~ 1e-4. */
static fk_vec3 mixed_alpha(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(1e4 * t, cos(t), sin(t));
}
static void mixed_jet(double t, double dt, const void *ctx, rc_jet *o) {
  (void)ctx;
  const double c = cos(t), s = sin(t);
  o->d[0] = fk_vec3_make(1e4 * t, c, s);
  o->d[1] = fk_vec3_make(1e4, -s, c);
  o->d[2] = fk_vec3_make(0, -c, -s);
  o->d[3] = fk_vec3_make(0, s, -c);
  o->d[4] = fk_vec3_make(0, c, s);
  for (int m = 0; m < 5; m++) o->e[m] = fk_vec3_make(0, RC_EPS + dt, RC_EPS + dt);
}

/* (t, t^2, sqrt(1 - t)), r = 1 - t: z' = -r^(-1/2)/2, z'' = -r^(-3/2)/4,
 * z''' = -3 r^(-5/2)/8, z'''' = -15 r^(-7/2)/16. NaN for t > 1, as sqrt. */
static fk_vec3 sqrt_alpha(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t, t * t, sqrt(1 - t));
}
static void sqrt_jet(double t, double dt, const void *ctx, rc_jet *o) {
  (void)ctx;
  const double r = 1 - t, q = sqrt(r);
  const double z[5] = {q, -0.5 / q, -0.25 / (r * q), -0.375 / (r * r * q),
                       -0.9375 / (r * r * r * q)};
  const double y[5] = {t * t, 2 * t, 2, 0, 0};
  const double x[5] = {t, 1, 0, 0, 0};
  for (int m = 0; m < 5; m++) {
    o->d[m] = fk_vec3_make(x[m], y[m], z[m]);
    /* r = fl(1 - t) is within u r of 1 - t, amplified by the power (<= 7/2
     * at m = 4) to 3.5 u; at most 5 more roundings: 8 eps is safe. The
     * next derivative times dt for t's own error. */
    const double znext = m < 4 ? fabs(z[m + 1]) : fabs(z[4]) * 3.5 / r;
    o->e[m] = fk_vec3_make(0, RC_EPS * fabs(y[m]) + (m < 2 ? 2 : 0) * dt,
                           8 * RC_EPS * fabs(z[m]) + znext * dt);
  }
}

/* (t, ln t, t^2): y' = 1/t, y'' = -1/t^2, y''' = 2/t^3, y'''' = -6/t^4.
 * NaN for t < 0 and -inf at 0, as log. */
static fk_vec3 log_alpha(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t, log(t), t * t);
}
static void log_jet(double t, double dt, const void *ctx, rc_jet *o) {
  (void)ctx;
  const double i = 1 / t;
  const double y[5] = {log(t), i, -i * i, 2 * i * i * i, -6 * i * i * i * i};
  const double z[5] = {t * t, 2 * t, 2, 0, 0};
  const double x[5] = {t, 1, 0, 0, 0};
  for (int m = 0; m < 5; m++) {
    o->d[m] = fk_vec3_make(x[m], y[m], z[m]);
    /* 1/t and its powers: at most 5 roundings (4 eps with margin);
     * the next derivative times dt */
    const double ynext = m < 4 ? fabs(y[m + 1]) : 24 * fabs(i * y[4]) / 6;
    o->e[m] = fk_vec3_make(0, 4 * RC_EPS * fabs(y[m]) + ynext * dt,
                           RC_EPS * fabs(z[m]) + (m < 2 ? 2 : 0) * dt);
  }
}

/* (t, asin t, t^2), r = 1 - t^2 = (1 - t)(1 + t): y' = r^(-1/2),
 * y'' = t r^(-3/2), y''' = (1 + 2t^2) r^(-5/2), y'''' = (9t + 6t^3) r^(-7/2)
 * (each the derivative of the one before: d/dt t r^(-3/2) = r^(-5/2)
 * (r + 3t^2), d/dt (1 + 2t^2) r^(-5/2) = r^(-7/2) (4t r + 5t (1 + 2t^2))).
 * NaN for |t| > 1, as asin. */
static fk_vec3 asin_alpha(double t, const void *ctx) {
  (void)ctx;
  return fk_vec3_make(t, asin(t), t * t);
}
static void asin_jet(double t, double dt, const void *ctx, rc_jet *o) {
  (void)ctx;
  const double r = (1 - t) * (1 + t), q = sqrt(r);
  const double y[5] = {asin(t), 1 / q, t / (r * q), (1 + 2 * t * t) / (r * r * q),
                       (9 * t + 6 * t * t * t) / (r * r * r * q)};
  const double z[5] = {t * t, 2 * t, 2, 0, 0};
  const double x[5] = {t, 1, 0, 0, 0};
  for (int m = 0; m < 5; m++) {
    o->d[m] = fk_vec3_make(x[m], y[m], z[m]);
    /* r as (1 - t)(1 + t): relative error <= 3u (no cancellation),
     * amplified by the power (<= 7/2) to ~11u, plus <= 8 roundings of
     * the rest: 16 eps is safe. The next derivative times dt (for m = 4
     * a crude 10 / r times y'''', never used: dt = 0 here). */
    const double ynext = m < 4 ? fabs(y[m + 1]) : 10 * fabs(y[4]) / r;
    o->e[m] = fk_vec3_make(0, 16 * RC_EPS * fabs(y[m]) + ynext * dt,
                           RC_EPS * fabs(z[m]) + (m < 2 ? 2 : 0) * dt);
  }
}

/* One reproducer run: the generic checks (status, honesty, usefulness,
 * all verified, no false degenerate flags), plus, if rel_bar > 0, every
 * bar below rel_bar times its quantity. Returns the run's statistics. */
static run_stats check_single(const char *bug, const rc_def *def, double t0, double t1, size_t n,
                              int order, double rel_bar) {
  const rc_xform id = rc_identity();
  /* the largest speed over the samples, for the exclusion (none of these
   * curves comes near it: their speed is >= 1 everywhere) */
  double v_ref = 0;
  for (size_t i = 0; i < n; i++) {
    rc_jet j;
    def->jet(fk_curve_sample_t(t0, t1, (long)n, (long)i), 0, def->ctx, &j);
    v_ref = fmax(v_ref, fk_vec3_norm(j.d[1]));
  }
  run_stats st;
  run_keep keep;
  run_case(def, &id, t0, t1, n, order, v_ref, &st, &keep);
  char who[160];
  snprintf(who, sizeof who, "%s (order %d, n %zu, [%.17g, %.17g])", bug, order, n, t0, t1);
  judge_run(who, &st);
  if (rel_bar > 0 && keep.truth) {
    size_t wide = 0;
    double worst = 0;
    for (size_t i = 0; i < keep.f.n; i++) {
      const got g = read_sample(&keep.f, i);
      const double rk = g.ek / fabs(keep.truth[i].kappa), rt = g.etau / fabs(keep.truth[i].tau);
      worst = fmax(worst, fmax(rk, rt));
      wide += !(rk <= rel_bar && rt <= rel_bar);
    }
    if (wide) {
      char msg[300];
      snprintf(msg, sizeof msg, "%s: %zu samples with a bar above %g relative (largest %.3g)", who,
               wide, rel_bar, worst);
      fk_check_fail(__FILE__, __LINE__, msg);
    }
  }
  if (st.status != FK_OK && st.status != FK_EDEGENERATE)
    printf("%s order %d: status %s (bad_t %.17g), no samples\n", bug, order,
           fk_status_str(st.status), st.bad_t);
  else
    printf("%s order %d: status %s; curvature coverage %.4f, tightness %.3g, worst error/bar"
           " %.3g; torsion coverage %.4f, tightness %.3g, worst error/bar %.3g\n",
           bug, order, fk_status_str(st.status), q_coverage(&st.k), q_tightness(&st.k),
           st.k.worst_lie, q_coverage(&st.tau), q_tightness(&st.tau), st.tau.worst_lie);
  keep_free(&keep);
  return st;
}

/* `frenetkit analyze helix --range 10000:10006.28` gave curvature 2.4e-5
 * with bar 2.7e-6 (truth 0.8): the step was c_p max(1, |t|), ~1e4 times the
 * curve's scale. At t ~ 1e4, cos and sin are evaluated at exact double
 * arguments, so the values are as good as at t = 0, where order 8 gives
 * ~1e-12 (test_frames.c); the nodes t + j h are rounded to ulp(1e4) =
 * 1.8e-12, which even if not removed (diff.h removes it) moves a
 * derivative by ~1e-12 / h ~ 1e-10 relative. 1e-6 leaves four orders. */
static void regression_helix_shifted_to_1e4(void) {
  const rc_def def = {"helix", helix_alpha, helix_jet, NULL};
  rc_jet j;
  helix_jet(10003, 0, NULL, &j);
  truth_matches(&j, 0.8, 0.4);
  check_single("regression_helix_shifted_to_1e4", &def, 10000, 10000 + 2 * FK_PI, 1000, 8, 1e-6);
}

/* (1e4 t, cos t, sin t) on [0, 2] gave curvature 1.49e-10 with bar 4.1e-14
 * (truth 1.0e-8): the pilot's scale |a'| / sqrt(|a'| |a'''|) = 100 comes
 * from the linear component, whose second and third derivatives vanish,
 * while y and z change on a scale of 1. The information is all in y and z
 * (the linear x is exact), so the bars can be as tight as the helix's;
 * 1e-6 relative, as above. Every order. */
static void regression_mixed_scale_10000t(void) {
  const rc_def def = {"mixed", mixed_alpha, mixed_jet, NULL};
  rc_jet j;
  mixed_jet(1.3, 0, NULL, &j);
  truth_matches(&j, 1 / (1 + 1e8), 1e4 / (1 + 1e8));
  for (int order = 2; order <= 8; order += 2)
    check_single("regression_mixed_scale_10000t", &def, 0, 2, 1000, order, order == 8 ? 1e-6 : 0);
}

/* The helix on [0, 600] with 60000 samples had 25768 samples outside their
 * own bar (order 8, the CLI's default): every one must be inside. */
static void regression_helix_0_600_60000(void) {
  const rc_def def = {"helix", helix_alpha, helix_jet, NULL};
  check_single("regression_helix_0_600_60000", &def, 0, 600, 60000, 8, 0);
}

/* Curves defined only on part of the line: the core evaluated alpha at
 * steps c_p max(1, |t|) around the pilot points, past the end of the
 * domain, and failed with FK_ENONFINITE. Each is analytic on its range,
 * with the nearest singularity at distance >= 0.1 (sqrt, asin) or 0.01
 * (log, at t = 0.01), so stencils that fit are available everywhere and
 * every sample can be verified. Every order, 1000 samples. */
static void regression_sqrt_one_minus_t_domain(void) {
  const rc_def def = {"sqrt", sqrt_alpha, sqrt_jet, NULL};
  CHECK(isnan(sqrt_alpha(1.01, NULL).z)); /* the domain is the curve's */
  for (int order = 2; order <= 8; order += 2)
    check_single("regression_sqrt_one_minus_t_domain", &def, 0, 0.9, 1000, order, 0);
}

static void regression_log_t_domain(void) {
  const rc_def def = {"log", log_alpha, log_jet, NULL};
  CHECK(isnan(log_alpha(-0.01, NULL).y));
  for (int order = 2; order <= 8; order += 2)
    check_single("regression_log_t_domain", &def, 0.01, 1, 1000, order, 0);
}

static void regression_asin_domain(void) {
  const rc_def def = {"asin", asin_alpha, asin_jet, NULL};
  CHECK(isnan(asin_alpha(1.01, NULL).y));
  for (int order = 2; order <= 8; order += 2)
    check_single("regression_asin_domain", &def, -0.9, 0.9, 1000, order, 0);
}

int main(void) {
  regression_helix_shifted_to_1e4();
  regression_mixed_scale_10000t();
  regression_helix_0_600_60000();
  regression_sqrt_one_minus_t_domain();
  regression_log_t_domain();
  regression_asin_domain();
  test_random_curves();
  const int failures = fk_check_failures();
  return failures > 255 ? 255 : failures;
}
