#include "frenetkit/frames.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifndef __STDC_NO_THREADS__
#include <threads.h>
#endif

#include "frenetkit/diff.h"
#include "frenetkit/frenet.h"
#include "frenetkit/quat.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/so3.h"
#include "frenetkit/step.h"
#include "frenetkit/threads.h"
#include "frenetkit/vec3.h"
#include "pilots.h"

/* Pilot steps further apart than this ratio mean the curve's scale varies
 * along the range, and one step would be far from optimal somewhere. */
#define MAX_PILOT_RATIO 4.0
/* Per-sample mode searches each sample's step from this many times the
 * larger of its neighbouring pilots' steps: between pilots within a factor
 * 2 of each other (pilots.c) the best step is within that, and where the
 * pilots could not be refined (a special point: the cubic's t = 0 has a
 * best step 1e6 times its neighbours') the larger is the safe start. */
#define PER_SAMPLE_START 4.0
/* The grid stride k is even (the check's half step is then a sample too):
 * k = 2 round(h / (2 dt)) >= 8 means h / dt >= 7, so the rounded step k dt
 * is within 1 / 7 of the chosen one. */
#define MIN_GRID_STRIDE 8

void fk_frames_free(fk_frames *f) {
  if (!f) return;
  free(f->t); free(f->point); free(f->T); free(f->N); free(f->B);
  free(f->curvature); free(f->torsion); free(f->curvature_error);
  free(f->torsion_error); free(f->speed); free(f->arclength); free(f->speed_rate);
  free(f->tangent_error); free(f->frame_error);
  free(f->quaternion); free(f->rotation_vector); free(f->darboux);
  free(f->degenerate); free(f->unverified); free(f->half_span); free(f->curvature_vector);
  memset(f, 0, sizeof *f);
}

static int frames_alloc(fk_frames *f, size_t n) {
  memset(f, 0, sizeof *f);
  f->n = n;
  f->t = malloc(n * sizeof *f->t);
  f->point = malloc(n * sizeof *f->point);
  f->T = malloc(n * sizeof *f->T);
  f->N = malloc(n * sizeof *f->N);
  f->B = malloc(n * sizeof *f->B);
  f->curvature = malloc(n * sizeof *f->curvature);
  f->torsion = malloc(n * sizeof *f->torsion);
  f->curvature_error = malloc(n * sizeof *f->curvature_error);
  f->torsion_error = malloc(n * sizeof *f->torsion_error);
  f->speed = malloc(n * sizeof *f->speed);
  f->arclength = malloc(n * sizeof *f->arclength);
  f->speed_rate = malloc(n * sizeof *f->speed_rate);
  f->tangent_error = malloc(n * sizeof *f->tangent_error);
  f->frame_error = malloc(n * sizeof *f->frame_error);
  f->quaternion = malloc(n * sizeof *f->quaternion);
  f->rotation_vector = malloc(n * sizeof *f->rotation_vector);
  f->darboux = malloc(n * sizeof *f->darboux);
  f->degenerate = malloc(n * sizeof *f->degenerate);
  f->unverified = malloc(n * sizeof *f->unverified);
  f->half_span = malloc(n * sizeof *f->half_span);
  f->curvature_vector = malloc(n * sizeof *f->curvature_vector);
  if (f->unverified && f->half_span && f->curvature_vector && f->t && f->point && f->T && f->N && f->B && f->curvature && f->torsion &&
      f->curvature_error && f->torsion_error && f->speed && f->arclength && f->speed_rate &&
      f->tangent_error && f->frame_error &&
      f->quaternion && f->rotation_vector && f->darboux && f->degenerate)
    return 0;
  fk_frames_free(f);
  return -1;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* s(t_i) from the speed v and its rate v'. */
static void integrate_arclength(fk_frames *f) {
  f->arclength[0] = 0.0;
  for (size_t i = 1; i < f->n; i++) {
    double h = f->t[i] - f->t[i - 1];
    f->arclength[i] = f->arclength[i - 1] +
                      0.5 * h * (f->speed[i - 1] + f->speed[i]) +
                      h * h / 12.0 * (f->speed_rate[i - 1] - f->speed_rate[i]);
  }
}

/* The step: the lower quartile of the first pilots' steps (pilots.h; a
 * step smaller than needed costs only rounding, one too large somewhere is
 * caught by the check and shrunk there, at a price); per-sample steps from
 * refined pilots if they disagree by more than MAX_PILOT_RATIO (or none
 * verified); a whole, even number k of sample spacings when that is close. */
static fk_status choose_step(const fk_diff *d, fk_alpha_fn alpha, const void *ctx,
                             double t0, double t1, size_t n, fk_frames *out, fk_pilots *p,
                             double *bad_t) {
  fk_status st = fk_pilots_find(d, alpha, ctx, t0, t1, p, bad_t);
  if (st != FK_OK) return st;
  double ok[FK_PILOTS];
  int nok = 0;
  for (size_t j = 0; j < p->n; j++)
    if (!isnan(p->h[j])) ok[nok++] = p->h[j];
  const double dt = (t1 - t0) / (double)(n - 1);
  out->grid_stride = 0;
  if (nok > 0) qsort(ok, (size_t)nok, sizeof ok[0], cmp_double);
  if (nok == 0 || ok[nok - 1] > MAX_PILOT_RATIO * ok[0]) {
    out->step_mode = FK_STEP_PER_SAMPLE;
    st = fk_pilots_refine(d, alpha, ctx, t0, t1, dt, p, bad_t);
    out->step = fk_pilots_step(p, 0.5 * (t0 + t1));
    return st;
  }
  out->step = ok[nok / 4];
  out->step_mode = FK_STEP_DIRECT;
  const double k = 2 * floor(out->step / (2 * dt) + 0.5);
  /* Each chunk of the grid evaluates alpha 2 R k times past its ends:
   * allow that up to twice the number of samples. */
  if (k >= MIN_GRID_STRIDE && k * fk_diff_half_width(d) <= (double)n) {
    out->step_mode = FK_STEP_GRID;
    out->grid_stride = (size_t)k;
    out->step = k * dt;
  }
  return FK_OK;
}

/* A sampled track (fk_frames_from_samples): its data, window and noise.
 * Out's sample i is sample i + offset of t, p: offset 0 for an open track;
 * for a closed one (fk_sample_opts.closed) t, p are the periodic extension
 * (pad_periodic) and offset is the padding before the track's first
 * sample. */
typedef struct sample_src {
  const double *t;
  const fk_vec3 *p;
  size_t n;        /* samples in t, p */
  size_t n_window; /* the windows are at most this many samples (2k + 1 <=
                      n_window): the track's own, so that a closed track's
                      window never holds a sample twice */
  long offset;     /* a multiple of BLOCK (see pad_periodic) */
  int norders, orders[4]; /* the orders tried (one unless FK_SAMPLE_ORDER_AUTO) */
  long k; /* half window, FK_SAMPLE_WINDOW_NONE or FK_SAMPLE_WINDOW_AUTO */
  const fk_vec3 *block_sigma[4]; /* fk_sample_pool_noise's, per 64 samples, per order */
  long *k_used;                  /* each sample's half window (AUTO's choice) */
  signed char *order_used;       /* each sample's order */
  fk_vec3 half_quantum;          /* fk_sample_opts' */
} sample_src;

/* One contiguous chunk [i0, i1) of the samples, swept by one thread. Its
 * lift is sign-continuous within the chunk; the chunks are joined after.
 * Either a curve (d, alpha, ctx, t0, t1) or a track (src). */
typedef struct chunk {
  const sample_src *src;
  const fk_diff *d;
  const fk_pilots *pilots; /* per-sample mode's steps */
  fk_alpha_fn alpha;
  const void *ctx;
  double t0, t1;
  fk_frames *out;
  long i0, i1;
  /* results */
  fk_status status;
  double bad_t;
  size_t degenerate_count, unverified_count;
  double so3_residual_max;
  int reports; /* the chunk the calling thread sweeps: it reports progress */
} chunk;

/* kappa N = dT/ds = ((alpha' x alpha'') x alpha') / |alpha'|^4 wherever
 * there is a tangent, also where kappa is zero within its bar (frames.h);
 * divided one factor at a time, as frenet.c's curvature. */
static fk_vec3 curvature_vector(const fk_jet *jet, const fk_frenet *fr) {
  const double v = fr->speed;
  if (!(v > fr->speed_error)) return (fk_vec3){0, 0, 0};
  const fk_vec3 c = fk_vec3_cross(jet->d[1], jet->d[2]);
  return fk_vec3_scale(fk_vec3_scale(fk_vec3_cross(c, jet->d[1]), 1.0 / v / v), 1.0 / v / v);
}

/* Store sample i from its jet. */
static void store(chunk *c, long i, const fk_jet *jet, fk_quat *last_q,
                  int *have_last) {
  fk_frames *f = c->out;
  fk_frenet fr;
  fk_frenet_from_jet(jet, &fr);
  if (!jet->verified) { /* no step passed the check: the bars say so */
    fr.curvature_error = fr.torsion_error = fr.T_error = fr.N_error = INFINITY;
    c->unverified_count++;
  }
  const fk_vec3 zero = {0, 0, 0};
  f->t[i] = jet->t;
  f->point[i] = jet->d[0];
  f->T[i] = fr.T;
  f->N[i] = fr.N;
  f->B[i] = fr.B;
  f->curvature[i] = fr.curvature;
  f->curvature_error[i] = fr.curvature_error;
  f->torsion[i] = fr.torsion;
  f->torsion_error[i] = fr.torsion_error;
  f->speed[i] = fr.speed;
  f->speed_rate[i] = fr.speed_rate;
  f->tangent_error[i] = fr.T_error;
  f->frame_error[i] = fr.degenerate ? fr.T_error : fr.N_error;
  f->degenerate[i] = (unsigned char)fr.degenerate;
  f->unverified[i] = (unsigned char)!jet->verified;
  f->half_span[i] = jet->h;
  if (f->curvature_vector) f->curvature_vector[i] = curvature_vector(jet, &fr);
  if (fr.degenerate) {
    c->degenerate_count++;
    f->quaternion[i] = (fk_quat){0, 0, 0, 0};
    f->rotation_vector[i] = zero;
    f->darboux[i] = zero;
    return;
  }
  fk_mat3 F = fk_frenet_matrix(&fr);
  double res = fk_so3_residual(F);
  if (res > c->so3_residual_max) c->so3_residual_max = res;
  fk_quat q = fk_quat_from_mat3(F);
  if (*have_last && fk_quat_dot(q, *last_q) < 0.0) q = fk_quat_neg(q);
  f->quaternion[i] = q;
  f->rotation_vector[i] = fk_quat_to_rotvec(q);
  f->darboux[i] = fk_vec3_add(fk_vec3_scale(fr.T, fr.torsion), fk_vec3_scale(fr.B, fr.curvature));
  *last_q = q;
  *have_last = 1;
}

static fk_status not_finite(chunk *c, double t) {
  c->bad_t = t;
  return FK_ENONFINITE;
}

/* A jet that failed the check (diff.h) at the sweep's step: the step
 * shrinks (fk_step_search from h / 2^(1/2), alpha evaluated where it is
 * finite), and where no step verifies the jet stays unverified (store()
 * gives it infinite bars). */
static fk_status recover(chunk *c, fk_jet *jet) {
  fk_jet better;
  const double t = jet->t;
  const int rc = fk_step_search(c->d, c->alpha, c->ctx, t, c->t0, c->t1, 0,
                                jet->h * sqrt(0.5), &better, &c->bad_t);
  if (rc < 0) return FK_ENONFINITE;
  *jet = better;
  jet->t = t;
  return FK_OK;
}

/* Jets are finished in blocks of consecutive samples: the rounding noise
 * of the values is pooled over the block (fk_diff_pool_noise), which is
 * what makes the error bars both safe and tight (diff.h). 64 samples give
 * the pooled level to ~10%; a short last block is pooled with the one
 * before it. A jet made on its own (one-sided, or with its own step) is
 * already bounded: `local`. */
#define BLOCK 64
typedef struct block {
  chunk *c;
  long i0; /* sample of jets[0] */
  int n;
  fk_jet jets[BLOCK];
  unsigned char local[BLOCK];
  fk_vec3 prev, prev_half; /* the previous block's pooled noise */
  int prev_n;
  fk_quat last_q;
  int have_last;
} block;

static fk_status block_flush(block *b) {
  const fk_vec3 own = fk_diff_pool_noise(b->jets, (size_t)b->n);
  const fk_vec3 own_half = fk_diff_pool_noise_half(b->jets, (size_t)b->n);
  const int join = b->n < BLOCK / 2 && b->prev_n;
  const size_t n = (size_t)b->n, pn = (size_t)b->prev_n;
  const fk_vec3 noise = join ? fk_diff_pool_two(own, n, b->prev, pn) : own;
  const fk_vec3 noise_half = join ? fk_diff_pool_two(own_half, n, b->prev_half, pn) : own_half;
  chunk *c = b->c;
  for (int j = 0; j < b->n; j++) {
    fk_jet *jet = &b->jets[j];
    if (!b->local[j]) {
      fk_diff_bound(c->d, jet, noise, noise_half);
      if (!jet->verified && recover(c, jet) != FK_OK) return FK_ENONFINITE;
    }
    store(c, b->i0 + j, jet, &b->last_q, &b->have_last);
  }
  b->prev = own;
  b->prev_half = own_half;
  b->prev_n = b->n;
  b->i0 += b->n;
  b->n = 0;
  if (c->reports && c->out->progress)
    c->out->progress((double)(b->i0 - c->i0) / (double)(c->i1 - c->i0), c->out->progress_ctx);
  return FK_OK;
}

/* The slot for the next sample's jet (local or not), finishing the block
 * when full; NULL if finishing it failed. */
static fk_jet *block_next(block *b, int local) {
  if (b->n == BLOCK && block_flush(b) != FK_OK) return NULL;
  b->local[b->n] = (unsigned char)local;
  return &b->jets[b->n++];
}

/* A sample whose central stencil is not all finite: alpha is undefined
 * just past an end, and the stencil moves inside [t0, t1] (fk_diff_at_in),
 * then is checked like any other. */
static fk_status local_jet(chunk *c, double t, double h, fk_jet *jet) {
  if (fk_diff_at_in(c->d, c->alpha, c->ctx, t, h, c->t0, c->t1, 0, jet, &c->bad_t) != 0)
    return FK_ENONFINITE;
  return jet->verified ? FK_OK : recover(c, jet);
}

/* A sample of grid mode's ring (sweep_grid). */
typedef struct ring_node {
  fk_vec3 f;
  double t;
  int missing;
} ring_node;

/* Sample s of n, which may lie past an end, into x: a value that is not
 * finite is missing there, and not finite at a sample of [t0, t1]. */
static fk_status fill_node(chunk *c, long n, long s, ring_node *x) {
  x->t = fk_curve_sample_t(c->t0, c->t1, n, s);
  x->f = c->alpha(x->t, c->ctx);
  x->missing = !fk_vec3_isfinite(x->f);
  return x->missing && s >= 0 && s < n ? not_finite(c, x->t) : FK_OK;
}

/* Grid mode: alpha once per sample, kept in a ring of the 2 R k + 1 samples
 * that the current stencil spans (a few MB even at 10^7 samples), so the
 * stencils (and the check's midpoints, k being even) are samples and no
 * evaluation is repeated. A sample past an end where alpha is not finite is
 * marked missing, and the stencils that need it are made one-sided. */
static fk_status sweep_grid(chunk *c) {
  const fk_diff *d = c->d;
  const long R = fk_diff_half_width(d), k = (long)c->out->grid_stride, k2 = k / 2;
  const long n = (long)c->out->n, W = 2 * R * k + 1;
  const double h = c->out->step;
  ring_node *ring = malloc((size_t)W * sizeof *ring);
  if (!ring) return FK_ENOMEM;
  fk_status st = FK_OK;
  /* Ring slot of sample s: (s - i0 + R k) mod W. */
  for (long s = c->i0 - R * k; s < c->i0 + R * k + 1 && st == FK_OK; s++)
    st = fill_node(c, n, s, &ring[s - c->i0 + R * k]);
  block b = {.c = c, .i0 = c->i0};
  for (long i = c->i0; i < c->i1 && st == FK_OK; i++) {
    const long centre = (i - c->i0 + R * k) % W; /* slot of sample i */
    if (i > c->i0) { /* sample i + R k replaces i - 1 - R k */
      st = fill_node(c, n, i + R * k, &ring[(i - c->i0 + 2 * R * k) % W]);
      if (st != FK_OK) break;
    }
    fk_vec3 fbuf[FK_DIFF_MAX_FINE];
    double ebuf[FK_DIFF_MAX_FINE];
    fk_vec3 *f = fbuf + 2 * R;
    double *e = ebuf + 2 * R;
    const double t = ring[centre].t;
    int missing = 0;
    for (long q = -2 * R; q <= 2 * R; q++) {
      if (q % 2 && (q > R || q < -R)) continue;
      long slot = centre + q * k2;
      slot = slot < 0 ? slot + W : (slot >= W ? slot - W : slot);
      f[q] = ring[slot].f;
      missing |= ring[slot].missing;
      /* the sample's offset from the ideal node t + q h / 2 */
      e[q] = (ring[slot].t - t) - (double)q * 0.5 * h;
    }
    fk_jet *jet = block_next(&b, missing);
    if (!jet) st = FK_ENONFINITE;
    else if (missing) st = local_jet(c, t, h, jet);
    else fk_diff_apply(d, f, e, t, h, jet);
  }
  if (st == FK_OK) st = block_flush(&b);
  free(ring);
  return st;
}

/* Direct and per-sample modes: alpha evaluated on each stencil. Where the
 * step changes from sample to sample, so may the size of the values, and
 * the noise is pooled at each sample over shifted stencils (fk_diff_at_in);
 * likewise when there are too few samples to pool. */
static fk_status sweep_direct(chunk *c) {
  const long n = (long)c->out->n, R = fk_diff_half_width(c->d);
  const int per_sample = c->out->step_mode == FK_STEP_PER_SAMPLE;
  const int local = per_sample || n < BLOCK;
  block b = {.c = c, .i0 = c->i0};
  for (long i = c->i0; i < c->i1; i++) {
    const double t = fk_curve_sample_t(c->t0, c->t1, n, i);
    const double h = c->out->step;
    fk_vec3 fbuf[FK_DIFF_MAX_FINE];
    double ebuf[FK_DIFF_MAX_FINE];
    const int rc = local ? 1 : fk_diff_eval(c->d, c->alpha, c->ctx, t, h, c->t0, c->t1,
                                             fbuf + 2 * R, ebuf + 2 * R, &c->bad_t);
    if (rc < 0) return FK_ENONFINITE;
    fk_jet *jet = block_next(&b, rc > 0);
    if (!jet) return FK_ENONFINITE;
    if (per_sample) { /* a search of its own, from above its pilots' steps */
      const double start = PER_SAMPLE_START * fk_pilots_step_max(c->pilots, t);
      if (fk_step_search(c->d, c->alpha, c->ctx, t, c->t0, c->t1, 0,
                         fmin(start, c->pilots->h_max), jet, &c->bad_t) < 0)
        return FK_ENONFINITE;
      jet->t = t;
    } else if (rc > 0) {
      fk_status st = local_jet(c, t, h, jet);
      if (st != FK_OK) return st;
    } else {
      fk_diff_apply(c->d, fbuf + 2 * R, ebuf + 2 * R, t, h, jet);
    }
  }
  return block_flush(&b);
}

/* With several orders, every ORDER_GROUP-th sample tries them all and the
 * samples up to the next such one keep the winner: the best order changes
 * slowly along a track (with the data's smoothness and noise), and the
 * cost stays near one order's. A divisor of 64, so the choice does not
 * depend on the threads (chunks start at multiples of 64). */
#define ORDER_GROUP 16

/* A track: each sample's jet from its window (sample_diff.h), bounded
 * with the noise pooled over its 64-sample block; AUTO searches each
 * sample's window (fk_sample_best_jet), and with several orders the one
 * with the smallest fk_sample_score wins (ORDER_GROUP). A window whose nodes cannot
 * carry the fit leaves a zero jet, which frenet.h flags degenerate. Each
 * thread's weight caches start empty (zeroed). */
static fk_status sweep_samples(chunk *c) {
  const sample_src *s = c->src;
  const size_t n = s->n;
  const int search = s->k == FK_SAMPLE_WINDOW_AUTO;
  fk_sample_search *ss[4] = {NULL};
  double *work[4] = {NULL};
  fk_status st = FK_OK;
  for (int q = 0; q < s->norders && st == FK_OK; q++) {
    if (search)
      st = (ss[q] = fk_sample_search_new(s->n_window, s->orders[q])) ? FK_OK : FK_ENOMEM;
    if (ss[q]) fk_sample_search_quantum(ss[q], s->half_quantum);
    else st = (work[q] = calloc(fk_sample_work_doubles(s->k), sizeof(double))) ? FK_OK : FK_ENOMEM;
  }
  fk_quat last_q = {0, 0, 0, 0};
  int have_last = 0, cur = 0; /* the order (index) the last full choice took */
  for (long i = c->i0; i < c->i1 && st == FK_OK; i++) {
    fk_sample_jet sj, cand;
    long k = s->k;
    int order = s->orders[cur], found = 0;
    double best = INFINITY;
    const int all = i % ORDER_GROUP == 0;
    /* the sample in t, p; offset being a multiple of BLOCK, the padded
     * index keeps i's place in its block and in the window search's
     * groups of 16, so the result still does not depend on the threads */
    const size_t ip = (size_t)(i + s->offset);
    for (int q = all ? 0 : cur; q < (all ? s->norders : cur + 1); q++) {
      const fk_vec3 sigma = s->block_sigma[q][ip / BLOCK];
      long kq = s->k;
      int rc;
      if (search) {
        rc = fk_sample_best_jet(ss[q], s->t, s->p, n, ip, sigma, &cand, &kq);
      } else {
        rc = fk_sample_jet_at(s->t, s->p, n, ip, s->orders[q], s->k, work[q], &cand);
        cand.half_quantum = s->half_quantum;
        if (rc == 0) fk_sample_bound(&cand, sigma);
      }
      /* one order tried here: nothing to compare, so no second frame for a score */
      const double score = rc == 0 && all && s->norders > 1 ? fk_sample_score(&cand) : 0.0;
      if (rc == 0 && (!found || score < best)) {
        sj = cand;
        best = score;
        k = kq;
        order = s->orders[q];
        found = 1;
        if (all) cur = q;
      }
    }
    if (!found) {
      memset(&sj, 0, sizeof sj);
      sj.jet.t = s->t[ip];
      sj.jet.d[0] = s->p[ip];
    }
    sj.jet.verified = 1; /* a track's bars are sample_diff.h's */
    s->k_used[i] = k;
    s->order_used[i] = (signed char)order;
    store(c, i, &sj.jet, &last_q, &have_last);
    if (c->reports && c->out->progress && (i - c->i0) % BLOCK == BLOCK - 1)
      c->out->progress((double)(i + 1 - c->i0) / (double)(c->i1 - c->i0), c->out->progress_ctx);
  }
  for (int q = 0; q < 4; q++) {
    fk_sample_search_free(ss[q]);
    free(work[q]);
  }
  return st;
}

static int sweep(void *arg) {
  chunk *c = arg;
  c->status = c->src ? sweep_samples(c)
              : c->out->step_mode == FK_STEP_GRID ? sweep_grid(c) : sweep_direct(c);
  return 0;
}

/* Chunk c's lift continues chunk c-1's: flip it where the first regular
 * quaternion of c points away from the last regular one before it. */
static void join_lifts(fk_frames *f, const chunk *chunks, int nchunks) {
  long last = -1; /* last regular sample so far */
  for (int c = 0; c < nchunks; c++) {
    long first = chunks[c].i0;
    while (first < chunks[c].i1 && f->degenerate[first]) first++;
    if (first == chunks[c].i1) continue;
    if (last >= 0 && fk_quat_dot(f->quaternion[first], f->quaternion[last]) < 0)
      for (long i = first; i < chunks[c].i1; i++)
        f->quaternion[i] = fk_quat_neg(f->quaternion[i]);
    last = chunks[c].i1 - 1;
    while (f->degenerate[last]) last--;
  }
}

/* Threads: fk_threads() (threads.h), but one thread below
 * MIN_SAMPLES_PER_THREAD samples each, where starting threads costs more
 * than it saves. */
#define FK_MAX_THREADS FK_THREADS_MAX
#define MIN_SAMPLES_PER_THREAD 20000
static int thread_count(size_t n) {
  size_t t = (size_t)fk_threads();
  if (t > n / MIN_SAMPLES_PER_THREAD) t = n / MIN_SAMPLES_PER_THREAD;
  return t < 1 ? 1 : (int)t;
}

/* proto: the chunk's inputs (curve or track, and out); out's samples
 * [0, count) are split among the threads (count < out->n for a closed
 * track whose last sample repeats the first: close_loop fills it). */
static fk_status sweep_all(const chunk *proto, size_t count, double *bad_t) {
  chunk chunks[FK_MAX_THREADS];
  fk_frames *out = proto->out;
  const int T = thread_count(count);
  const long n = (long)count;
  /* Chunks start at multiples of BLOCK, so the noise is pooled over the
   * same blocks whatever the number of threads: the result is the same. */
  for (int c = 0; c < T; c++) {
    chunks[c] = *proto;
    chunks[c].reports = c == 0;
    chunks[c].i0 = n * c / T / BLOCK * BLOCK;
    chunks[c].i1 = c + 1 == T ? n : n * (c + 1) / T / BLOCK * BLOCK;
  }
#if defined(__STDC_NO_THREADS__)
  for (int c = 0; c < T; c++) sweep(&chunks[c]);
#else
  thrd_t tid[FK_MAX_THREADS];
  int started[FK_MAX_THREADS] = {0};
  for (int c = 1; c < T; c++) started[c] = thrd_create(&tid[c], sweep, &chunks[c]) == thrd_success;
  sweep(&chunks[0]);
  for (int c = 1; c < T; c++) {
    if (started[c]) thrd_join(tid[c], NULL);
    else sweep(&chunks[c]); /* no thread to be had: do it here */
  }
#endif
  for (int c = 0; c < T; c++) {
    if (chunks[c].status != FK_OK) {
      if (bad_t && chunks[c].status == FK_ENONFINITE) *bad_t = chunks[c].bad_t;
      return chunks[c].status;
    }
    out->degenerate_count += chunks[c].degenerate_count;
    out->unverified_count += chunks[c].unverified_count;
    if (chunks[c].so3_residual_max > out->so3_residual_max)
      out->so3_residual_max = chunks[c].so3_residual_max;
  }
  join_lifts(out, chunks, T);
  return FK_OK;
}

static int valid_request(double t0, double t1, size_t n, int order, fk_diff *d) {
  return n >= 2 && n <= FK_FRAMES_MAX_SAMPLES && isfinite(t0) && isfinite(t1) &&
         t0 < t1 && fk_diff_init(d, order) == 0;
}

fk_status fk_frames_compute_into(fk_alpha_fn alpha, const void *ctx, double t0,
                                 double t1, int order, fk_frames *out,
                                 double *bad_t) {
  fk_diff d;
  if (!valid_request(t0, t1, out->n, order, &d)) return FK_EINVAL;
  out->order = order;
  out->degenerate_count = out->unverified_count = 0;
  out->so3_residual_max = 0.0;
  fk_pilots p = {0};
  fk_status st = choose_step(&d, alpha, ctx, t0, t1, out->n, out, &p, bad_t);
  const chunk proto = {.d = &d, .pilots = &p, .alpha = alpha, .ctx = ctx, .t0 = t0, .t1 = t1,
                       .out = out};
  if (st == FK_OK) st = sweep_all(&proto, out->n, bad_t);
  fk_pilots_free(&p);
  if (st != FK_OK) return st;
  integrate_arclength(out);
  return out->degenerate_count == out->n ? FK_EDEGENERATE : FK_OK;
}

fk_status fk_frames_compute(fk_alpha_fn alpha, const void *ctx, double t0,
                            double t1, size_t n, int order, fk_frames *out,
                            double *bad_t) {
  fk_diff d;
  memset(out, 0, sizeof *out);
  if (!valid_request(t0, t1, n, order, &d)) return FK_EINVAL;
  if (frames_alloc(out, n) != 0) return FK_ENOMEM;
  fk_status st = fk_frames_compute_into(alpha, ctx, t0, t1, order, out, bad_t);
  if (st != FK_OK && st != FK_EDEGENERATE) fk_frames_free(out);
  return st;
}

/* The first fault of the track in index order: a non-finite t or point
 * (FK_ENONFINITE) or a t not above the one before (FK_EINVAL). */
static fk_status check_track(const double *t, const fk_vec3 *p, size_t n, size_t *bad) {
  for (size_t i = 0; i < n; i++) {
    *bad = i;
    if (!isfinite(t[i]) || !fk_vec3_isfinite(p[i])) return FK_ENONFINITE;
    if (i && !(t[i] > t[i - 1])) return FK_EINVAL;
  }
  *bad = n;
  return FK_OK;
}

/* The options and the count, before anything is read: a closed track
 * needs a finite positive period (its relation to t is closed_track's). */
static int valid_track_request(const fk_sample_opts *o, size_t n) {
  const size_t need = fk_sample_min_points(o);
  if (!(need > 0 && n >= need && n <= FK_FRAMES_MAX_SAMPLES)) return 0;
  if (o->closed != 0 && o->closed != 1) return 0;
  return !o->closed || (isfinite(o->period) && o->period > 0);
}

/* A closed track's period against its span (t checked already): *repeat
 * = 1 when the last sample is the first one period on (t[n-1] - t[0] =
 * period exactly and p[n-1] = p[0]), which is then not fitted but gets
 * sample 0's results (close_loop); else the period must exceed the span,
 * so that the periodic extension's t still increases. The samples fitted,
 * n - *repeat, must be enough for the window. FK_EINVAL with *bad = n (the
 * period) or n - 1 (a last sample at t[0] + period elsewhere than p[0]). */
static fk_status closed_track(const double *t, const fk_vec3 *p, size_t n,
                              const fk_sample_opts *o, int *repeat, size_t *bad) {
  *repeat = 0;
  if (!o->closed) return FK_OK;
  const double span = t[n - 1] - t[0];
  *bad = n;
  if (span == o->period) {
    const fk_vec3 a = p[n - 1], b = p[0];
    if (!(a.x == b.x && a.y == b.y && a.z == b.z)) {
      *bad = n - 1;
      return FK_EINVAL;
    }
    *repeat = 1;
    return n - 1 >= fk_sample_min_points(o) ? FK_OK : FK_EINVAL;
  }
  return o->period > span ? FK_OK : FK_EINVAL;
}

/* The widest half window any sample's fit can take on a closed track of
 * nd samples: AUTO's candidates stop at 2k + 1 <= nd (sweep_samples gives
 * the search n_window = nd), a given k is below that too (the count
 * check), NONE and the noise probes take each order's k_min. A window
 * wider than the loop would hold a sample twice (at t and t + P), one
 * error counted as two independent ones, which the noise bound does not
 * allow; within nd every window holds distinct samples. */
static long widest_half_window(const fk_sample_opts *o, size_t nd, const int *orders,
                               int norders) {
  long w = 0;
  for (int q = 0; q < norders; q++) {
    const long kmin = fk_sample_min_half_window(orders[q]);
    if (kmin > w) w = kmin;
  }
  if (o->half_window == FK_SAMPLE_WINDOW_AUTO && (long)((nd - 1) / 2) > w)
    w = (long)((nd - 1) / 2);
  if (o->half_window > w) w = o->half_window;
  return w;
}

/* The periodic extension of a closed track of nd samples into tp, pp[0,
 * N): sample j is the track's sample (j - L) mod nd, its t moved by as
 * many periods as it wrapped (t - P before the first sample, t + P past
 * the last; more than once when the padding exceeds the track). L, the
 * padding before the first sample, is the widest half window rounded up
 * to a multiple of BLOCK: out's blocks of 64 are then blocks of the padded
 * arrays (the noise is pooled over the same samples whatever the threads)
 * and the window search's every-16th full search falls on the same
 * samples; the padding after the last is the widest half window. Every
 * window is then centred: none reaches an end of the padded arrays.
 * Returns FK_EINVAL if the extension's t does not increase (a gap P -
 * (t[nd-1] - t[0]) lost in the rounding of t). */
static fk_status pad_periodic(const double *t, const fk_vec3 *p, size_t nd, double period,
                              size_t L, size_t N, double *tp, fk_vec3 *pp) {
  const long m = (long)nd;
  for (size_t j = 0; j < N; j++) {
    const long q = (long)j - (long)L;
    const long wraps = q >= 0 ? q / m : -((-q + m - 1) / m);
    const size_t src = (size_t)(q - wraps * m);
    tp[j] = wraps ? t[src] + (double)wraps * period : t[src];
    pp[j] = p[src];
    if (j && !(tp[j] > tp[j - 1])) return FK_EINVAL;
  }
  return FK_OK;
}

/* The rms of the pooled block levels over samples [a, a + n) of the
 * padded arrays (a a multiple of BLOCK): a closed track's measured noise,
 * over its own samples, not the padding's copies of them. */
static fk_vec3 noise_over(const fk_vec3 *block_sigma, size_t a, size_t n) {
  double sx = 0, sy = 0, sz = 0;
  for (size_t b = a / BLOCK; b * BLOCK < a + n; b++) {
    const size_t end = (b + 1) * BLOCK < a + n ? (b + 1) * BLOCK : a + n;
    const double w = (double)(end - b * BLOCK);
    const fk_vec3 s = block_sigma[b];
    sx += w * s.x * s.x;
    sy += w * s.y * s.y;
    sz += w * s.z * s.z;
  }
  const double inv = 1.0 / (double)n;
  return (fk_vec3){sqrt(sx * inv), sqrt(sy * inv), sqrt(sz * inv)};
}

/* The last sample of a closed track that repeats the first (closed_track):
 * sample 0's results at t[0] + P. Copied, not fitted: its window would be
 * sample 0's moved by one period, equal to rounding, but the window search
 * starts from the sample before's choice and the noise is pooled over
 * another block, so a fit of its own could differ within the bars, and
 * the report's closure (checks.h) and RMF holonomy (rmf.h) need the loop
 * to close exactly. The quaternion continues the lift (q_0 or -q_0,
 * whichever is nearer the last regular sample's): whether it returns to
 * +q_0 is the homotopy class of the loop (section 23.5). */
static void close_loop(fk_frames *f, size_t last, double t_last) {
  const size_t z = 0;
  f->t[last] = t_last;
  f->point[last] = f->point[z];
  f->T[last] = f->T[z];
  f->N[last] = f->N[z];
  f->B[last] = f->B[z];
  f->curvature[last] = f->curvature[z];
  f->torsion[last] = f->torsion[z];
  f->curvature_error[last] = f->curvature_error[z];
  f->torsion_error[last] = f->torsion_error[z];
  f->speed[last] = f->speed[z];
  f->speed_rate[last] = f->speed_rate[z];
  f->tangent_error[last] = f->tangent_error[z];
  f->frame_error[last] = f->frame_error[z];
  f->rotation_vector[last] = f->rotation_vector[z];
  f->darboux[last] = f->darboux[z];
  f->degenerate[last] = f->degenerate[z];
  f->unverified[last] = f->unverified[z];
  f->half_span[last] = f->half_span[z];
  if (f->curvature_vector) f->curvature_vector[last] = f->curvature_vector[z];
  fk_quat q = f->quaternion[z];
  size_t prev = last;
  while (prev > 0 && f->degenerate[prev - 1]) prev--;
  if (!f->degenerate[z] && prev > 0 && fk_quat_dot(q, f->quaternion[prev - 1]) < 0)
    q = fk_quat_neg(q);
  f->quaternion[last] = q;
  f->degenerate_count += f->degenerate[z];
  f->unverified_count += f->unverified[z];
}

static int cmp_long(const void *a, const void *b) {
  const long x = *(const long *)a, y = *(const long *)b;
  return (x > y) - (x < y);
}

/* The windows and orders used, for fk_sample_info: the windows' median
 * and range, NONE counted as the minimal window it interpolates on, and
 * how many samples took each order. Sorts k. Returns the order most
 * samples took (the lowest of equals). */
static int windows_used(long *k, const signed char *order, size_t n, fk_sample_info *info) {
  size_t fits = 0;
  for (size_t i = 0; i < n; i++) {
    fits += k[i] != FK_SAMPLE_WINDOW_NONE;
    if (k[i] == FK_SAMPLE_WINDOW_NONE) k[i] = fk_sample_min_half_window(order[i]);
    info->order_count[order[i] / 2]++;
  }
  int most = 1;
  for (int j = 2; j <= 4; j++)
    if (info->order_count[j] > info->order_count[most]) most = j;
  qsort(k, n, sizeof *k, cmp_long);
  info->half_window = k[n / 2];
  info->half_window_min = k[0];
  info->half_window_max = k[n - 1];
  info->smoothed = fits > 0;
  return 2 * most;
}

/* The orders a track of n samples is fitted at: o->order, or with
 * FK_SAMPLE_ORDER_AUTO each order whose fewest samples (for o's window)
 * it has. Returns how many (0: none). */
static int orders_to_try(const fk_sample_opts *o, size_t n, int orders[4]) {
  int m = 0;
  for (int order = 2; order <= 8; order += 2) {
    const fk_sample_opts one = {.order = order, .half_window = o->half_window};
    const size_t need = fk_sample_min_points(&one);
    if ((o->order == order || o->order == FK_SAMPLE_ORDER_AUTO) && need && n >= need)
      orders[m++] = order;
  }
  return m;
}

fk_status fk_frames_from_samples_into(const double *t, const fk_vec3 *p,
                                      const fk_sample_opts *o, fk_frames *out,
                                      fk_sample_info *info) {
  fk_sample_info tmp;
  if (!info) info = &tmp;
  memset(info, 0, sizeof *info);
  const size_t n = out->n;
  info->bad_index = n;
  if (!t || !p || !valid_track_request(o, n)) return FK_EINVAL;
  fk_status st = check_track(t, p, n, &info->bad_index);
  int repeat = 0;
  if (st == FK_OK) st = closed_track(t, p, n, o, &repeat, &info->bad_index);
  if (st != FK_OK) return st;
  const size_t nd = n - (size_t)repeat; /* the samples fitted */
  sample_src src = {.t = t, .p = p, .n = nd, .n_window = nd, .k = o->half_window,
                    .half_quantum = o->half_quantum};
  src.norders = orders_to_try(o, nd, src.orders);
  double *tp = NULL;
  fk_vec3 *pp = NULL;
  if (o->closed) {
    const size_t w = (size_t)widest_half_window(o, nd, src.orders, src.norders);
    const size_t L = (w + BLOCK - 1) / BLOCK * BLOCK;
    src.n = L + nd + w;
    src.offset = (long)L;
    tp = malloc(src.n * sizeof *tp);
    pp = malloc(src.n * sizeof *pp);
    if (!tp || !pp) st = FK_ENOMEM;
    else st = pad_periodic(t, p, nd, o->period, L, src.n, tp, pp);
    if (st != FK_OK) {
      info->bad_index = n; /* the period */
      free(tp);
      free(pp);
      return st;
    }
    src.t = tp;
    src.p = pp;
  }
  const size_t nblocks = (src.n + BLOCK - 1) / BLOCK;
  fk_vec3 *sigma = malloc((size_t)src.norders * nblocks * sizeof *sigma);
  long *k_used = malloc(n * sizeof *k_used);
  signed char *order_used = malloc(n);
  if (!sigma || !k_used || !order_used) {
    free(sigma);
    free(k_used);
    free(order_used);
    free(tp);
    free(pp);
    return FK_ENOMEM;
  }
  for (int q = src.norders - 1; q >= 0; q--) { /* the lowest order's overall noise last */
    src.block_sigma[q] = sigma + (size_t)q * nblocks;
    fk_sample_pool_noise(src.t, src.p, src.n, src.orders[q], sigma + (size_t)q * nblocks,
                         &info->noise);
    if (o->closed) info->noise = noise_over(src.block_sigma[q], (size_t)src.offset, nd);
  }
  src.k_used = k_used;
  src.order_used = order_used;
  out->step_mode = FK_STEP_WINDOW;
  out->degenerate_count = out->unverified_count = 0;
  out->so3_residual_max = 0.0;
  const chunk proto = {.src = &src, .out = out};
  st = sweep_all(&proto, nd, NULL);
  free(sigma);
  free(tp);
  free(pp);
  if (st == FK_OK) {
    if (repeat) {
      close_loop(out, nd, t[nd]);
      k_used[nd] = k_used[0];
      order_used[nd] = order_used[0];
    }
    out->step = out->half_span[n / 2];
    out->order = windows_used(k_used, order_used, n, info);
    out->grid_stride = (size_t)info->half_window;
    integrate_arclength(out);
  }
  free(k_used);
  free(order_used);
  if (st != FK_OK) return st;
  return out->degenerate_count == out->n ? FK_EDEGENERATE : FK_OK;
}

fk_status fk_frames_from_samples(const double *t, const fk_vec3 *p, size_t n,
                                 const fk_sample_opts *o, fk_frames *out,
                                 fk_sample_info *info) {
  memset(out, 0, sizeof *out);
  if (!valid_track_request(o, n) || !t || !p) {
    if (info) {
      memset(info, 0, sizeof *info);
      info->bad_index = n;
    }
    return FK_EINVAL;
  }
  if (frames_alloc(out, n) != 0) return FK_ENOMEM;
  fk_status st = fk_frames_from_samples_into(t, p, o, out, info);
  if (st != FK_OK && st != FK_EDEGENERATE) fk_frames_free(out);
  return st;
}
