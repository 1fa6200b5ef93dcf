/* The window of each sample of a track, chosen from the data
 * (FK_SAMPLE_WINDOW_AUTO; sample_diff.h, "Window"): the bias bound from a
 * wider window, the candidates, the score, and the track's pooled noise. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/frenet.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/vec3.h"
#include "sample_fit.h"

/* Candidates grow by this factor in k; a candidate's bias is bounded
 * from the next FK_SAMPLE_MAX_WIDE (sample_diff.h, "Window"). */
#define CANDIDATE_GROWTH 1.41421356237309505
#define MAX_CANDIDATES 64
/* The search stops this many candidates past the best score (a factor
 * 1.41^3 = 2.8 in width, where the bias has grown by 2.8^(g+1-m), at
 * least 8 at m = 3: the score cannot come back). While no candidate has a
 * frame, the scores are noise ratios that fluctuate from one candidate to
 * the next, and the search looks further (a factor 16 in width). */
#define STALE_LIMIT 3
#define STALE_LIMIT_NO_FRAME 8
/* Scores at or above this have no frame (fk_sample_score). */
#define NO_FRAME_SCORE 1e3
/* A curvature bar this many times the curvature counts as no nearer to a
 * frame than any larger one (fk_sample_score). */
#define NO_FRAME_HOPELESS 4.0
/* Noise pooled over blocks of this many samples (as frames.c's blocks). */
#define POOL 64

/* The exponents of the bias T(H) ~ H^p of derivative m: p = g + 1 - m
 * for a curve smooth beyond the fit's degree, and at least exponent_c2(m)
 * for one that is only twice continuously differentiable (a road or a
 * track of clothoids: the third derivative jumps at the joins, and a fit
 * across a join errs by ~ J H^(3 - m), J the jump: by H^1 in the second
 * derivative; in the third by a kernel that still grows with H while the
 * join is inside the window, taken as H^1 too). */
static double exponent_c2(int m) { return m <= 1 ? 3.0 - m : 1.0; }

/* Per component of one derivative: the noise bound K s ||w|| plus the
 * reuse mismatch, the part of a jet's error that is not its bias. */
static void noise_part(const fk_sample_jet *j, fk_vec3 sigma, int m, double out[3]) {
  const double k = FK_SAMPLE_NOISE_K * j->fit_gain[m], l = j->fit_l1[m];
  const fk_vec3 q = j->half_quantum;
  out[0] = fmax(k * fmax(sigma.x, j->floor.x), l * q.x) + j->reuse[m].x;
  out[1] = fmax(k * fmax(sigma.y, j->floor.y), l * q.y) + j->reuse[m].y;
  out[2] = fmax(k * fmax(sigma.z, j->floor.z), l * q.z) + j->reuse[m].z;
}

static void components(fk_vec3 v, double out[3]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

/* The noise part of |D_H - D_rhoH|, component c of derivative m. Two
 * least-squares fits of one degree on nested windows (every node of the
 * narrow one in the wide one: stride 1) with white noise: the wide fit is
 * the best linear unbiased estimate on its nodes, the narrow one another
 * linear unbiased estimate on some of them, so (Gauss-Markov) their
 * difference is uncorrelated with the wide fit and its variance is
 * sigma^2 (||w_H||^2 - ||w_rhoH||^2). Otherwise (strided windows) the
 * bound ||w_H|| + ||w_rhoH||. K deviations either way, plus both reuse
 * mismatches. */
static double diff_noise(const fk_sample_jet *narrow, const fk_sample_jet *wide, fk_vec3 sigma,
                         int m, int c) {
  double s[3], fn[3], fw[3], rn[3], rw[3], hq[3];
  components(sigma, s);
  components(narrow->half_quantum, hq);
  components(narrow->floor, fn);
  components(wide->floor, fw);
  components(narrow->reuse[m], rn);
  components(wide->reuse[m], rw);
  const double gn = narrow->fit_gain[m], gw = wide->fit_gain[m];
  const double sn = fmax(s[c], fn[c]), sw = fmax(s[c], fw[c]);
  const double noise = narrow->stride == 1 && wide->stride == 1
                           ? sqrt(fmax(sn * sn * gn * gn - sw * sw * gw * gw, 0.0))
                           : sn * gn + sw * gw;
  /* rounding alike at every node: ||w_H - w_rhoH||_1 <= the sum */
  const double rounding = hq[c] * (narrow->fit_l1[m] + wide->fit_l1[m]);
  return fmax(FK_SAMPLE_NOISE_K * noise, rounding) + rn[c] + rw[c];
}

/* The bias that the fit two degrees higher on the same window proves, per
 * component of derivative m: trunc = 2 |D_g - D_q| less what its noise,
 * K s 2 ||w_g - w_q||, can explain (0 when the noise can explain it all,
 * as on noisy data). The bounds from wider windows assume the bias grows
 * with the window; where it does not (a window lopsided about its sample
 * on randomly spaced stamps, whose error stays the same over several
 * widths while the lopsidedness shrinks) they see no growth and would
 * claim none, but the higher degree on the window itself still sees it. */
static void proven_bias(const fk_sample_jet *j, fk_vec3 sigma, int m, double out[3]) {
  double tr[3], s[3], f[3], hq[3];
  components(j->jet.trunc[m], tr);
  components(sigma, s);
  components(j->floor, f);
  components(j->half_quantum, hq);
  const double k = FK_SAMPLE_NOISE_K * (j->gain[m] - j->fit_gain[m]);
  const double l = j->l1[m] - j->fit_l1[m];
  for (int c = 0; c < 3; c++) out[c] = fmax(tr[c] - fmax(k * fmax(s[c], f[c]), l * hq[c]), 0.0);
}

void fk_sample_bound_wide(fk_sample_jet *sj, const fk_sample_jet *wide, int nwide,
                          fk_vec3 sigma, int order) {
  const int g = order + 2;
  const fk_sample_jet *w[FK_SAMPLE_MAX_WIDE + 1];
  w[0] = sj;
  for (int q = 0; q < nwide; q++) w[q + 1] = &wide[q];
  for (int m = 0; m < 4; m++) {
    double d[FK_SAMPLE_MAX_WIDE + 1][3], nz[FK_SAMPLE_MAX_WIDE + 1][3], e[3];
    for (int q = 0; q <= nwide; q++) {
      components(w[q]->jet.d[m], d[q]);
      noise_part(w[q], sigma, m, nz[q]);
    }
    const double p_hi = g + 1 - m, p_lo = exponent_c2(m);
    double proven[3];
    proven_bias(sj, sigma, m, proven);
    for (int c = 0; c < 3; c++) {
      /* the exponent the data show, step by step along the chain: the
       * growth of consecutive differences, lower bound over upper; the
       * smallest, clamped to [p_lo, p_hi]. One faster than the theory
       * allows is no power law (a bias changing sign between windows), and
       * only the floor holds. Where the noise hides the growth (both
       * differences within their noise), the bias is within the noise
       * too, and the theory's exponent stands. */
      double p = p_hi;
      for (int q = 1; q + 1 <= nwide; q++) {
        const double up = fabs(d[q - 1][c] - d[q][c]) + nz[q - 1][c] + nz[q][c];
        const double lo = fabs(d[q][c] - d[q + 1][c]) - nz[q][c] - nz[q + 1][c];
        const double lo1 = fabs(d[q - 1][c] - d[q][c]) - nz[q - 1][c] - nz[q][c];
        if (!(lo > 0) && !(lo1 > 0)) continue; /* hidden by the noise */
        const double r = w[q + 1]->jet.h / w[q]->jet.h;
        const double seen = lo > 0 ? log(lo / up) / log(r) : -INFINITY;
        p = fmin(p, seen > p_hi + 1 ? p_lo : fmax(seen, p_lo));
      }
      /* the bias of the narrowest from each wider one: T(rho H) - T(H) is
       * at least (rho^p - 1) T(H); the largest bound (a coincidence at one
       * width cannot hide the bias from all) */
      double bias = 0.0;
      for (int q = 1; q <= nwide; q++) {
        const double diff = fabs(d[0][c] - d[q][c]) + diff_noise(sj, w[q], sigma, m, c);
        bias = fmax(bias, diff / (pow(w[q]->jet.h / sj->jet.h, p) - 1.0));
      }
      e[c] = fmax(bias, proven[c]) + nz[0][c];
    }
    sj->jet.err[m] = (fk_vec3){e[0], e[1], e[2]};
  }
}

/* A bar must not contradict a narrower window's: where |D - D_j| exceeds
 * err + err_j, the truth (inside D_j +- err_j, the narrower window being
 * less biased) is provably outside D +- err, and err becomes |D - D_j| +
 * err_j, which covers it. The bias bound from wider windows assumes the
 * bias grows with the window; across a join of clothoids it need not (the
 * error kernel of a fit changes sign as the join moves in the window),
 * and this is what catches it. */
static void agree_with(fk_sample_jet *sj, const fk_sample_jet *narrow) {
  for (int m = 0; m < 4; m++) {
    double d[3], e[3], dn[3], en[3];
    components(sj->jet.d[m], d);
    components(sj->jet.err[m], e);
    components(narrow->jet.d[m], dn);
    components(narrow->jet.err[m], en);
    for (int c = 0; c < 3; c++) {
      const double gap = fabs(d[c] - dn[c]);
      if (gap > e[c] + en[c]) e[c] = gap + en[c];
    }
    sj->jet.err[m] = (fk_vec3){e[0], e[1], e[2]};
  }
}

/* The length over which the curve is known to turn, L = |alpha'| /
 * max(|alpha''|, sqrt(|alpha'| |alpha'''|)), from the derivatives' lower
 * bounds |d_m| - K sigma ||w_g|| |sigma| (what the fit's noise cannot
 * explain): a derivative lost in the noise does not shorten it. */
static double known_turn_length(const fk_sample_jet *sj, fk_vec3 sigma) {
  const double sn = fk_vec3_norm(sigma), v1 = fk_vec3_norm(sj->jet.d[1]);
  const double k = FK_SAMPLE_NOISE_K * sn;
  const double a2 = fmax(fk_vec3_norm(sj->jet.d[2]) - k * sj->fit_gain[2], 0);
  const double a3 = fmax(fk_vec3_norm(sj->jet.d[3]) - k * sj->fit_gain[3], 0);
  const double den = fmax(a2, sqrt(v1 * a3));
  return den > 0 ? v1 / den : INFINITY;
}

/* The shortest turn length any of the windows jet[0..nj) knows of: a wide
 * window that holds a whole turn with the straights around it knows the
 * turn (its curvature, averaged, is still beyond its noise) where the
 * narrower ones see only the straight, and the window must stay within
 * the cap of that length. */
static double shortest_turn_length(const fk_sample_jet *jet, int nj, fk_vec3 sigma) {
  double L = INFINITY;
  for (int j = 0; j < nj; j++) L = fmin(L, known_turn_length(&jet[j], sigma));
  return L;
}

double fk_sample_score(const fk_sample_jet *sj) {
  fk_frenet fr;
  fk_frenet_from_jet(&sj->jet, &fr);
  if (!(fr.speed > fr.speed_error)) return 1e6 + fmin(fr.speed_error / fr.speed, 1e5);
  const double rk = fr.curvature_error / fr.curvature;
  /* No frame: the nearer the curvature is to being resolved the better,
   * but where it is hopeless (a straight, where the curvature is noise
   * over noise) the tangent and speed decide: a window whose curvature
   * happens to look large would otherwise win with a far worse speed. */
  if (!(rk < 1.0))
    return NO_FRAME_SCORE + fmin(rk, NO_FRAME_HOPELESS) +
           NO_FRAME_HOPELESS * fmin(fr.speed_error / fr.speed, 1.0);
  const double rt = fr.torsion_error / fabs(fr.torsion);
  return rk + fmin(rt, 1.0);
}

/* Every FULL_SEARCH-th sample searches all candidates; the samples in
 * between start 2 candidates below their predecessor's choice (the choice
 * changes slowly along a track, and the search still moves up freely and
 * down by 2 per sample). A divisor of 64: frames.c's chunks start at
 * multiples of 64, so the result does not depend on the threads. */
#define FULL_SEARCH 16
#define WARM_BELOW 2

struct fk_sample_search {
  int order, count; /* candidates [0, count): k[0] = NONE, then least squares */
  size_t last_i;    /* the sample searched last, and its choice */
  int last_c;
  long k[MAX_CANDIDATES];
  double *work[MAX_CANDIDATES];
  fk_vec3 half_quantum;
};

fk_sample_search *fk_sample_search_new(size_t n, int order) {
  const long kmin = fk_sample_min_half_window(order);
  if (kmin < 0 || n < (size_t)(2 * kmin + 1)) return NULL;
  fk_sample_search *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->order = order;
  s->k[0] = FK_SAMPLE_WINDOW_NONE;
  s->count = 1;
  s->last_i = (size_t)-1;
  const long kmax = (long)((n - 1) / 2);
  for (long k = kmin; k <= kmax && s->count < MAX_CANDIDATES;) {
    s->k[s->count++] = k;
    const long next = (long)ceil((double)k * CANDIDATE_GROWTH);
    k = next > k ? next : k + 1;
  }
  for (int c = 0; c < s->count; c++) {
    s->work[c] = calloc(fk_sample_work_doubles(s->k[c] < 0 ? kmin : s->k[c]), sizeof(double));
    if (!s->work[c]) {
      fk_sample_search_free(s);
      return NULL;
    }
  }
  return s;
}

void fk_sample_search_quantum(fk_sample_search *s, fk_vec3 half_quantum) {
  s->half_quantum = half_quantum;
}

void fk_sample_search_free(fk_sample_search *s) {
  if (!s) return;
  for (int c = 0; c < s->count; c++) free(s->work[c]);
  free(s);
}

/* Candidates [a, b] of sample i made (once: state 1 made, -1 failed);
 * 1 if all are made. */
static int make_jets(fk_sample_search *s, const double *t, const fk_vec3 *p, size_t n,
                     size_t i, int a, int b, fk_sample_jet *jet, signed char *state) {
  int made = 1;
  for (int j = a; j <= b; j++) {
    if (!state[j]) {
      state[j] = fk_sample_fit_at(t, p, n, i, s->order, s->k[j], s->work[j], 1, &jet[j]) ? -1 : 1;
      jet[j].half_quantum = s->half_quantum;
    }
    made = made && state[j] > 0;
  }
  return made;
}

int fk_sample_best_jet(fk_sample_search *s, const double *t, const fk_vec3 *p, size_t n,
                       size_t i, fk_vec3 sigma, fk_sample_jet *out, long *k_used) {
  const double span_cap = s->order <= 4 ? FK_SAMPLE_SPAN_CAP_LOW : FK_SAMPLE_SPAN_CAP;
  fk_sample_jet jet[MAX_CANDIDATES];
  signed char state[MAX_CANDIDATES] = {0}; /* 0 not made, 1 made, -1 failed */
  unsigned char bounded[MAX_CANDIDATES] = {0}; /* 1: err set (a narrower window for agree_with) */
  double best = INFINITY;
  int found = 0, chosen = 0;
  const int warm = i % FULL_SEARCH != 0 && i == s->last_i + 1;
  const int first = warm && s->last_c > WARM_BELOW ? s->last_c - WARM_BELOW : 1;
  /* the interpolant on the fewest nodes, always: a candidate, and the
   * narrowest window every other must agree with (agree_with) */
  if (fk_sample_jet_at(t, p, n, i, s->order, FK_SAMPLE_WINDOW_NONE, s->work[0], &jet[0]) == 0) {
    jet[0].half_quantum = s->half_quantum;
    fk_sample_bound(&jet[0], sigma);
    bounded[0] = 1;
    best = fk_sample_score(&jet[0]);
    *out = jet[0];
    *k_used = FK_SAMPLE_WINDOW_NONE;
    found = 1;
  }
  int stale = 0;
  for (int c = first; c + FK_SAMPLE_MAX_WIDE < s->count; c++) {
    if (stale >= (best < NO_FRAME_SCORE ? STALE_LIMIT : STALE_LIMIT_NO_FRAME)) break;
    stale++;
    if (!make_jets(s, t, p, n, i, c, c + 1, jet, state)) continue;
    /* against the next candidate alone at the theory's exponent: a lower
     * bound of the score; the wider windows are made only if it could win */
    fk_sample_bound_wide(&jet[c], &jet[c + 1], 1, sigma, s->order);
    if (!(fk_sample_score(&jet[c]) < best)) continue;
    if (!make_jets(s, t, p, n, i, c + 2, c + FK_SAMPLE_MAX_WIDE, jet, state)) continue;
    /* the bias bound needs the window inside the asymptotic range: within
     * the cap of the shortest turn length any of the chain's windows
     * knows (shortest_turn_length) */
    if (jet[c].jet.h > span_cap * shortest_turn_length(&jet[c], FK_SAMPLE_MAX_WIDE + 1, sigma))
      continue;
    fk_sample_bound_wide(&jet[c], &jet[c + 1], FK_SAMPLE_MAX_WIDE, sigma, s->order);
    for (int j = 0; j < c; j++)
      if (bounded[j]) agree_with(&jet[c], &jet[j]);
    bounded[c] = 1;
    const double sc = fk_sample_score(&jet[c]);
    if (sc < best) {
      best = sc;
      *out = jet[c];
      *k_used = s->k[c];
      found = 1;
      chosen = c;
      stale = 0;
    }
  }
  s->last_i = i;
  s->last_c = chosen;
  return found ? 0 : -1;
}

void fk_sample_pool_noise(const double *t, const fk_vec3 *p, size_t n, int order,
                          fk_vec3 *block_sigma, fk_vec3 *overall) {
  const size_t nb = (n + POOL - 1) / POOL;
  fk_jet jets[POOL];
  fk_vec3 prev = {0, 0, 0};
  size_t prev_n = 0;
  double all[3] = {0, 0, 0}, big[3] = {0, 0, 0};
  for (size_t b = 0; b < nb; b++) {
    const size_t a = b * POOL, e = a + POOL < n ? a + POOL : n, m = e - a;
    for (size_t i = a; i < e; i++) jets[i - a].noise = fk_sample_probe(t, p, n, i, order);
    const fk_vec3 own = fk_diff_pool_noise(jets, m);
    /* a short last block is pooled with the one before it */
    block_sigma[b] = m < POOL / 2 && prev_n ? fk_diff_pool_two(own, m, prev, prev_n) : own;
    prev = own;
    prev_n = m;
    /* the whole track's rms, scaled by the largest block level so far */
    const double v[3] = {own.x, own.y, own.z};
    for (int c = 0; c < 3; c++) {
      if (v[c] > big[c]) {
        all[c] *= (big[c] / v[c]) * (big[c] / v[c]);
        big[c] = v[c];
      }
      if (big[c] > 0) all[c] += (double)m * (v[c] / big[c]) * (v[c] / big[c]);
    }
  }
  if (overall) {
    const double inv = 1.0 / (double)n;
    *overall = (fk_vec3){big[0] * sqrt(all[0] * inv), big[1] * sqrt(all[1] * inv),
                         big[2] * sqrt(all[2] * inv)};
  }
}
