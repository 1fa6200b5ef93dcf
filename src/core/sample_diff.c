#include "frenetkit/sample_diff.h"

#include "frenetkit/fornberg.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/vec3.h"
#include "sample_fit.h"

/* A recurrence coefficient below this (relative to the nodes' spread, 1)
 * means the nodes no longer carry the degree: two of them coincide to
 * rounding. */
#define MIN_BETA 1e-13
/* A window reuses the last one's weights when its nodes (in units of its
 * half-span) are within this of the cached ones: uniform time stamps, whose
 * differences t_j - t_i round differently from window to window (by ~eps
 * |t| / s). The mismatch is charged to the bar (fk_sample_jet_at). */
#define REUSE_TOL 1e-9

static int degree_of(int order) { return order + 2; }

long fk_sample_min_half_window(int order) {
  if (order != 2 && order != 4 && order != 6 && order != 8) return -1;
  return (degree_of(order) + 2) / 2;
}

/* Nodes of a window: 2 min(k, FK_SAMPLE_MAX_HALF_NODES) + 1, at least the
 * widest minimal window's. */
static long half_nodes(long k) {
  const long kmax = (FK_SAMPLE_MAX_DEGREE + 2) / 2;
  const long kk = k < FK_SAMPLE_MAX_HALF_NODES ? k : FK_SAMPLE_MAX_HALF_NODES;
  return kk > kmax ? kk : kmax;
}
static long work_nodes(long k) { return 2 * half_nodes(k) + 1; }

long fk_sample_stride(long k) {
  return k <= FK_SAMPLE_MAX_HALF_NODES ? 1
                                       : (k + FK_SAMPLE_MAX_HALF_NODES - 1) / FK_SAMPLE_MAX_HALF_NODES;
}

/* The work array: META doubles of cache bookkeeping, then v, wg (4 rows),
 * wq (4 rows), the cached nodes v*, and the basis: qa, qb (Stieltjes) or
 * all FK_SAMPLE_MAX_DEGREE + 3 polynomials (Arnoldi). The bookkeeping:
 * [0] the cached window's node count (0: nothing cached), [1] its kind
 * (2 g + none), [2..5] ||w_g|| + 2 ||w_g - w_q|| (2-norms) and [6..9] the
 * same in 1-norms, per m, in units of the window's half-span; [10..13]
 * ||w_g|| alone (2-norm) and [14..17] its 1-norm. */
#define META 18
size_t fk_sample_work_doubles(long k) {
  return (size_t)META + (size_t)((10 + FK_SAMPLE_MAX_DEGREE + 3) * work_nodes(k));
}

size_t fk_sample_min_points(const fk_sample_opts *o) {
  if (o && o->order == FK_SAMPLE_ORDER_AUTO) {
    for (int order = 2; order <= 8; order += 2) {
      const fk_sample_opts one = {.order = order, .half_window = o->half_window};
      const size_t need = fk_sample_min_points(&one);
      if (need) return need; /* the lowest order is the least demanding */
    }
    return 0;
  }
  const long kmin = o ? fk_sample_min_half_window(o->order) : -1;
  if (kmin < 0) return 0;
  const long k = o->half_window;
  if (k != FK_SAMPLE_WINDOW_AUTO && k != FK_SAMPLE_WINDOW_NONE && k < kmin) return 0;
  const size_t probe = (size_t)(2 * kmin + 1) + 15;
  const size_t window = k > 0 ? (size_t)(2 * k + 1) : 0;
  return window > probe ? window : probe;
}

void fk_sample_window(size_t n, size_t i, long k, size_t *lo, size_t *nn) {
  const size_t r = (size_t)fk_sample_stride(k), kn = (size_t)k / r;
  const size_t span = 2 * kn * r; /* samples between the first and last node */
  size_t l = i >= kn * r ? i - kn * r : 0;
  if (l + span >= n) l = n - 1 - span;
  *lo = l;
  *nn = 2 * kn + 1;
}

/* Discrete orthonormal polynomials q_0..q_deg on the nodes v[0..nn) (unit
 * weights) by Stieltjes' procedure, with one local re-orthogonalisation of
 * each new polynomial against the last (which keeps the basis orthonormal
 * to a few eps up to interpolation, deg = nn - 1). Accumulates
 *   w[m ldw + j] = sum_{k <= deg} q_k^(m)(0) q_k(v_j),  m = 0..3,
 * the weights of the least-squares fit's m-th derivative at v = 0, and the
 * same sum over k <= snap_deg into snap (if not NULL). The derivatives at 0
 * follow the same recurrence: q_{k+1}^(m) = ((-a) q_k^(m) + m q_k^(m-1)
 * - beta q_{k-1}^(m)) / beta'. Returns 0, or -1 if a recurrence
 * coefficient collapses (nodes that coincide to rounding). */
static int stieltjes(const double *v, int nn, int deg, double *qa, double *qb, double *w,
                     int ldw, double *snap, int snap_deg) {
  double Q[4] = {1.0 / sqrt((double)nn), 0, 0, 0}, Qp[4] = {0, 0, 0, 0};
  for (int j = 0; j < nn; j++) {
    qa[j] = Q[0];
    qb[j] = 0.0;
  }
  for (int m = 0; m < 4; m++) memset(w + m * ldw, 0, (size_t)nn * sizeof *w);
  double beta = 0.0;
  for (int k = 0;; k++) {
    /* pass 1: the weights take q_k's term; a = <v q_k, q_k> */
    double a = 0.0;
    for (int j = 0; j < nn; j++) {
      const double q = qa[j];
      w[j] += Q[0] * q;
      w[ldw + j] += Q[1] * q;
      w[2 * ldw + j] += Q[2] * q;
      w[3 * ldw + j] += Q[3] * q;
      a += v[j] * q * q;
    }
    if (snap && k == snap_deg)
      for (int m = 0; m < 4; m++) memcpy(snap + m * ldw, w + m * ldw, (size_t)nn * sizeof *w);
    if (k == deg) return 0;
    /* pass 2: r = (v - a) q_k - beta q_{k-1}, its residue c = <r, q_k>
     * and |r|^2; r - c q_k has |r|^2 - c^2 (|q_k| = 1) */
    double c = 0.0, r2 = 0.0;
    for (int j = 0; j < nn; j++) {
      const double r = (v[j] - a) * qa[j] - beta * qb[j];
      qb[j] = r;
      c += r * qa[j];
      r2 += r * r;
    }
    const double b2 = r2 - c * c;
    const double b = b2 > 0 ? sqrt(b2) : 0.0;
    if (!(b > MIN_BETA)) return -1;
    const double ib = 1.0 / b;
    /* pass 3: q_{k+1} = (r - c q_k) / b, re-orthogonalised */
    for (int j = 0; j < nn; j++) qb[j] = (qb[j] - c * qa[j]) * ib;
    a += c; /* the re-orthogonalisation is a correction of a */
    double *swap = qa;
    qa = qb;
    qb = swap;
    double Qn[4];
    for (int m = 0; m < 4; m++)
      Qn[m] = (-a * Q[m] + (m ? m * Q[m - 1] : 0.0) - beta * Qp[m]) * ib;
    memcpy(Qp, Q, sizeof Q);
    memcpy(Q, Qn, sizeof Q);
    beta = b;
  }
}

/* Few nodes for the degree (nn < ARNOLDI_NODES (deg + 1)): Stieltjes'
 * three-term recurrence loses orthogonality as deg approaches nn - 1
 * (measured: 20-30x the rounding bound of test_sample_diff.c at
 * interpolation), so the basis is made by Arnoldi instead, every new
 * polynomial orthogonalised against all before it by modified
 * Gram-Schmidt, twice ("Vandermonde with Arnoldi", Brubeck, Nakatsukasa
 * and Trefethen, SIAM Review 63 (2021)). Same output as stieltjes(); the
 * derivatives at 0 follow q_{k+1}^(m) = (m q_k^(m-1) - sum_l h_lk q_l^(m))
 * / h_{k+1,k}, since (v q_k)^(m)(0) = m q_k^(m-1)(0). qs: nn (deg + 1). */
#define ARNOLDI_NODES 3
#define ARNOLDI_PASSES 2
static int arnoldi(const double *v, int nn, int deg, double *qs, double *w, int ldw,
                   double *snap, int snap_deg) {
  double Q[FK_SAMPLE_MAX_DEGREE + 3][4];
  for (int j = 0; j < nn; j++) qs[j] = 1.0 / sqrt((double)nn);
  Q[0][0] = 1.0 / sqrt((double)nn);
  Q[0][1] = Q[0][2] = Q[0][3] = 0.0;
  for (int m = 0; m < 4; m++) memset(w + m * ldw, 0, (size_t)nn * sizeof *w);
  for (int k = 0;; k++) {
    const double *q = qs + (size_t)k * (size_t)nn;
    for (int j = 0; j < nn; j++)
      for (int m = 0; m < 4; m++) w[m * ldw + j] += Q[k][m] * q[j];
    if (snap && k == snap_deg)
      for (int m = 0; m < 4; m++) memcpy(snap + m * ldw, w + m * ldw, (size_t)nn * sizeof *w);
    if (k == deg) return 0;
    double *r = qs + (size_t)(k + 1) * (size_t)nn;
    for (int j = 0; j < nn; j++) r[j] = v[j] * q[j];
    double Qn[4] = {0, Q[k][0], 2 * Q[k][1], 3 * Q[k][2]};
    for (int pass = 0; pass < ARNOLDI_PASSES; pass++)
      for (int l = 0; l <= k; l++) {
        const double *ql = qs + (size_t)l * (size_t)nn;
        double h = 0.0;
        for (int j = 0; j < nn; j++) h += r[j] * ql[j];
        for (int j = 0; j < nn; j++) r[j] -= h * ql[j];
        for (int m = 0; m < 4; m++) Qn[m] -= h * Q[l][m];
      }
    double b2 = 0.0;
    for (int j = 0; j < nn; j++) b2 += r[j] * r[j];
    const double b = sqrt(b2);
    if (!(b > MIN_BETA)) return -1;
    for (int j = 0; j < nn; j++) r[j] /= b;
    for (int m = 0; m < 4; m++) Q[k + 1][m] = Qn[m] / b;
  }
}

/* The orthonormal basis by whichever method is stable for nn and deg;
 * scratch qa, qb of nn (deg + 1) doubles together (qb = qa + nn). */
static int fit_basis(const double *v, int nn, int deg, double *qa, double *qb, double *w,
                     int ldw, double *snap, int snap_deg) {
  if (nn < ARNOLDI_NODES * (deg + 1)) return arnoldi(v, nn, deg, qa, w, ldw, snap, snap_deg);
  return stieltjes(v, nn, deg, qa, qb, w, ldw, snap, snap_deg);
}

/* Interpolation weights (fornberg.h) for the derivatives m = 0..3 at v = 0
 * of the interpolant on the nodes v[ord[0..M]], taken in that order:
 * C[j][m] for node ord[j], and after node ord[snap] those of the first
 * snap + 1 in S (if not NULL). With the nodes taken by distance from 0
 * (centre_out) the first snap + 1 are the nearest, and one pass gives both
 * the degree g and the degree g + 2 interpolants. -1 also where the table
 * is not to be trusted (nodes many orders of magnitude apart in spacing). */
static int fornberg(const double *v, const int *ord, int M, fk_fornberg_row *C, int snap,
                    fk_fornberg_row *S) {
  double x[FK_SAMPLE_MAX_DEGREE + 3];
  for (int i = 0; i <= M; i++) x[i] = v[ord[i]];
  return fk_fornberg_table(0.0, x, M + 1, 3, C, snap, S) == 0 ? 0 : -1;
}

/* The indices 0..nn-1 of the nodes v (increasing) by distance from 0,
 * starting at c (v[c] nearest 0 or 0 itself): the first l + 1 of them are
 * always a run of consecutive nodes, the l + 1 nearest. */
static void centre_out(const double *v, int nn, int c, int *ord) {
  int L = c - 1, R = c + 1, q = 0;
  ord[q++] = c;
  while (q < nn) {
    if (R >= nn || (L >= 0 && -v[L] <= v[R])) ord[q++] = L--;
    else ord[q++] = R++;
  }
}

static int nearest_zero(const double *v, int nn) {
  int c = 0;
  for (int j = 1; j < nn; j++)
    if (fabs(v[j]) < fabs(v[c])) c = j;
  return c;
}

int fk_sample_weights(const double *t, size_t nn, double t0, int degree, int m, double *w) {
  if (!t || !w || degree < 0 || degree > FK_SAMPLE_MAX_DEGREE + 2 || m < 0 || m > 3 ||
      nn < (size_t)degree + 1 || nn > 1u << 20 || !isfinite(t0))
    return -1;
  for (size_t j = 0; j < nn; j++)
    if (!isfinite(t[j]) || (j && !(t[j] > t[j - 1]))) return -1;
  const double s = 0.5 * (t[nn - 1] - t[0]);
  if (!(s > 0)) return -1;
  double *buf = malloc((5 + (size_t)degree + 1) * nn * sizeof *buf);
  if (!buf) return -1;
  double *v = buf, *ww = v + nn, *qa = ww + 4 * nn, *qb = qa + nn;
  for (size_t j = 0; j < nn; j++) v[j] = (t[j] - t0) / s;
  int st;
  if (nn == (size_t)degree + 1) {
    int ord[FK_SAMPLE_MAX_DEGREE + 3];
    fk_fornberg_row C[FK_SAMPLE_MAX_DEGREE + 3];
    centre_out(v, (int)nn, nearest_zero(v, (int)nn), ord);
    st = fornberg(v, ord, degree, C, -1, NULL);
    for (int j = 0; j <= degree && st == 0; j++)
      for (int q = 0; q < 4; q++) ww[(size_t)q * nn + (size_t)ord[j]] = C[j][q];
  } else {
    st = fit_basis(v, (int)nn, degree, qa, qb, ww, (int)nn, NULL, 0);
  }
  if (st == 0) {
    const double sm = pow(s, -m);
    for (size_t j = 0; j < nn; j++) w[j] = ww[(size_t)m * nn + j] * sm;
  }
  free(buf);
  return st;
}

/* The divided difference's coefficients on M + 1 nodes x (any scale),
 * normalised to unit 2-norm: c_j ~ 1 / prod_{l != j} (x_j - x_l). Each
 * product is formed of factors |x_j - x_l| / span * M, which are O(1)
 * for a fairly even spacing; where a product leaves the normal range
 * (spacings many orders of magnitude apart) it is redone in logarithms. */
static void divided_difference(const double *x, int M, double *c) {
  const double scale = (double)M / (x[M] - x[0]);
  int ok = 1;
  for (int j = 0; j <= M; j++) {
    double prod = 1.0;
    for (int l = 0; l <= M; l++)
      if (l != j) prod *= (x[j] - x[l]) * scale;
    c[j] = 1.0 / prod;
    ok = ok && isnormal(c[j]);
  }
  if (!ok) {
    double lmax = -INFINITY;
    for (int j = 0; j <= M; j++) {
      double lg = 0.0;
      for (int l = 0; l <= M; l++)
        if (l != j) lg -= log(fabs(x[j] - x[l]) * scale);
      c[j] = lg;
      lmax = lg > lmax ? lg : lmax;
    }
    for (int j = 0; j <= M; j++) c[j] = ((M - j) % 2 ? -1.0 : 1.0) * exp(c[j] - lmax);
  }
  double n2 = 0.0, big = 0.0;
  for (int j = 0; j <= M; j++) big = fabs(c[j]) > big ? fabs(c[j]) : big;
  for (int j = 0; j <= M; j++) n2 += (c[j] / big) * (c[j] / big);
  const double inv = 1.0 / (big * sqrt(n2));
  for (int j = 0; j <= M; j++) c[j] *= inv;
}

fk_vec3 fk_sample_probe(const double *t, const fk_vec3 *p, size_t n, size_t i, int order) {
  const long kmin = fk_sample_min_half_window(order);
  size_t lo, nn;
  fk_sample_window(n, i, kmin, &lo, &nn);
  double c[FK_SAMPLE_MAX_DEGREE + 3];
  divided_difference(t + lo, (int)nn - 1, c);
  /* relative to the first value: the difference of a constant is 0, and
   * the sum then carries the rounding of the variation only */
  const fk_vec3 p0 = p[lo];
  double sx = 0, sy = 0, sz = 0;
  for (size_t j = 1; j < nn; j++) {
    sx += c[j] * (p[lo + j].x - p0.x);
    sy += c[j] * (p[lo + j].y - p0.y);
    sz += c[j] * (p[lo + j].z - p0.z);
  }
  return (fk_vec3){fabs(sx), fabs(sy), fabs(sz)};
}

/* The weights wg (degree g) and wq (degree g + 2) of a window, 4 rows of
 * ld each, for the nodes v[0..N) (v = 0 at t_i). NONE: interpolation, the
 * g + 1 nearest nodes and all g + 3 (Fornberg); else least squares. */
static int window_weights(const double *v, int N, int g, int none, double *wg, double *wq,
                          int ld, double *qa, double *qb) {
  if (!none) return fit_basis(v, N, g + 2, qa, qb, wq, ld, wg, g);
  int ord[FK_SAMPLE_MAX_DEGREE + 3];
  fk_fornberg_row C[FK_SAMPLE_MAX_DEGREE + 3], S[FK_SAMPLE_MAX_DEGREE + 3];
  centre_out(v, N, nearest_zero(v, N), ord);
  if (fornberg(v, ord, g + 2, C, g, S) != 0) return -1;
  for (int m = 0; m < 4; m++) memset(wg + m * ld, 0, (size_t)N * sizeof *wg);
  for (int j = 0; j < N; j++)
    for (int m = 0; m < 4; m++) {
      wq[m * ld + ord[j]] = C[j][m];
      if (j <= g) wg[m * ld + ord[j]] = S[j][m];
    }
  return 0;
}

int fk_sample_jet_at(const double *t, const fk_vec3 *p, size_t n, size_t i, int order,
                     long k, double *work, fk_sample_jet *out) {
  return fk_sample_fit_at(t, p, n, i, order, k, work, 1, out);
}

int fk_sample_fit_at(const double *t, const fk_vec3 *p, size_t n, size_t i, int order,
                     long k, double *work, int reference, fk_sample_jet *out) {
  const int g = degree_of(order);
  const long kmin = fk_sample_min_half_window(order);
  const int none = k == FK_SAMPLE_WINDOW_NONE;
  const long kk = none ? kmin : k;
  size_t lo, nn;
  fk_sample_window(n, i, kk, &lo, &nn);
  const size_t r = (size_t)fk_sample_stride(kk);
  const int N = (int)nn, ld = (int)work_nodes(kk);
  double *meta = work, *v = meta + META, *wg = v + ld, *wq = wg + 4 * ld, *vc = wq + 4 * ld,
         *qa = vc + ld, *qb = qa + ld;
  const double s = 0.5 * (t[lo + r * (nn - 1)] - t[lo]), inv_s = 1.0 / s;
  for (int j = 0; j < N; j++) v[j] = (t[lo + r * (size_t)j] - t[i]) * inv_s;
  memset(out, 0, sizeof *out);
  out->jet.t = t[i];
  out->jet.h = s;
  out->stride = (long)r;
  out->jet.d[0] = p[i];
  if (reference) out->jet.noise = fk_sample_probe(t, p, n, i, order);
  /* Reuse: the weights depend only on the nodes v; if the cached window's
   * v* are within REUSE_TOL of these, its weights are used (see the
   * header: the mismatch dv is charged to the bar below). */
  const double kind = 2.0 * g + none + (reference ? 0.0 : 100.0);
  double dv = INFINITY;
  if (meta[0] == (double)N && meta[1] == kind) {
    dv = 0.0;
    for (int j = 0; j < N; j++) {
      const double e = fabs(v[j] - vc[j]);
      dv = e > dv ? e : dv;
    }
  }
  if (!(dv <= REUSE_TOL)) {
    meta[0] = 0.0;
    if (reference ? window_weights(v, N, g, none, wg, wq, ld, qa, qb)
                  : fit_basis(v, N, g, qa, qb, wg, ld, NULL, 0))
      return -1;
    if (!reference) memcpy(wq, wg, 4 * (size_t)ld * sizeof *wq); /* no reference: D_q = D_g */
    for (int m = 0; m < 4; m++) {
      double n2g = 0, n2d = 0, n1g = 0, n1d = 0;
      for (int j = 0; j < N; j++) {
        const double a = wg[m * ld + j], d = a - wq[m * ld + j];
        n2g += a * a;
        n2d += d * d;
        n1g += fabs(a);
        n1d += fabs(d);
      }
      meta[2 + m] = sqrt(n2g) + 2.0 * sqrt(n2d);
      meta[6 + m] = n1g + 2.0 * n1d;
      meta[10 + m] = sqrt(n2g);
      meta[14 + m] = n1g;
    }
    memcpy(vc, v, (size_t)N * sizeof *v);
    meta[0] = (double)N;
    meta[1] = kind;
    dv = 0.0;
  }
  /* the weights applied to p_j - p_i, which carries the variation only */
  const fk_vec3 pc = p[i];
  double Dg[4][3], Dq[4][3], spread[3] = {0};
  double *yx = qa, *yy = yx + ld, *yz = yy + ld; /* the basis is done with */
  for (int j = 0; j < N; j++) {
    const fk_vec3 q = p[lo + r * (size_t)j];
    yx[j] = q.x - pc.x;
    yy[j] = q.y - pc.y;
    yz[j] = q.z - pc.z;
    const double ax = fabs(yx[j]), ay = fabs(yy[j]), az = fabs(yz[j]);
    spread[0] = ax > spread[0] ? ax : spread[0];
    spread[1] = ay > spread[1] ? ay : spread[1];
    spread[2] = az > spread[2] ? az : spread[2];
  }
  for (int m = 0; m < 4; m++) {
    const double *a = wg + m * ld, *b = wq + m * ld;
    double gx = 0, gy = 0, gz = 0, qx = 0, qy = 0, qz = 0;
    for (int j = 0; j < N; j++) {
      gx += a[j] * yx[j];
      gy += a[j] * yy[j];
      gz += a[j] * yz[j];
    }
    for (int j = 0; j < N && reference; j++) {
      qx += b[j] * yx[j];
      qy += b[j] * yy[j];
      qz += b[j] * yz[j];
    }
    Dg[m][0] = gx, Dg[m][1] = gy, Dg[m][2] = gz;
    if (reference) Dq[m][0] = qx, Dq[m][1] = qy, Dq[m][2] = qz;
    else Dq[m][0] = gx, Dq[m][1] = gy, Dq[m][2] = gz;
  }
  /* A reused window: the weights are exact for the nodes t_i + s v*_j,
   * which are within s dv of the true ones, so each value p_j stands for
   * the curve at a node moved by up to s dv: an error of at most |alpha'|
   * s dv in it, carried by the weights' 1-norms (as the noise is by their
   * 2-norms). |alpha'| over the window (within 2 s of t_i) by its Taylor
   * polynomial from the jet, doubled for the terms left out. */
  double shift[3] = {0, 0, 0};
  if (dv > 0)
    for (int c = 0; c < 3; c++)
      shift[c] = 2.0 * (fabs(Dg[1][c]) + 2.0 * fabs(Dg[2][c]) + 2.0 * fabs(Dg[3][c])) * dv;
  double sm = 1.0;
  for (int m = 0; m < 4; m++) {
    const fk_vec3 base = m == 0 ? pc : (fk_vec3){0, 0, 0};
    const double l1 = meta[6 + m], l1g = meta[14 + m];
    out->jet.d[m] = (fk_vec3){base.x + Dg[m][0] * sm, base.y + Dg[m][1] * sm,
                              base.z + Dg[m][2] * sm};
    out->jet.trunc[m] = (fk_vec3){(2 * fabs(Dg[m][0] - Dq[m][0]) + l1 * shift[0]) * sm,
                                  (2 * fabs(Dg[m][1] - Dq[m][1]) + l1 * shift[1]) * sm,
                                  (2 * fabs(Dg[m][2] - Dq[m][2]) + l1 * shift[2]) * sm};
    out->reuse[m] = (fk_vec3){l1g * shift[0] * sm, l1g * shift[1] * sm, l1g * shift[2] * sm};
    out->gain[m] = meta[2 + m] * sm;
    out->fit_gain[m] = meta[10 + m] * sm;
    out->l1[m] = l1 * sm;
    out->fit_l1[m] = l1g * sm;
    sm *= inv_s;
  }
  /* The fit's own rounding: each product w_j (p_j - p_i) is exact to an
   * eps of |w_j| spread, so the sum to eps ||w||_1 spread <= eps sqrt(N)
   * ||w||_2 spread; K of these (K = 6) leave room for the weights' own
   * few-eps errors (test_sample_diff.c bounds them). */
  const double f = DBL_EPSILON * sqrt((double)N);
  out->floor = (fk_vec3){f * spread[0], f * spread[1], f * spread[2]};
  return 0;
}

void fk_sample_bound(fk_sample_jet *sj, fk_vec3 sigma) {
  const fk_vec3 s = {fmax(sigma.x, sj->floor.x), fmax(sigma.y, sj->floor.y),
                     fmax(sigma.z, sj->floor.z)};
  const fk_vec3 q = sj->half_quantum;
  for (int m = 0; m < 4; m++) {
    const double k = FK_SAMPLE_NOISE_K * sj->gain[m], l = sj->l1[m];
    const fk_vec3 noise = {fmax(k * s.x, l * q.x), fmax(k * s.y, l * q.y), fmax(k * s.z, l * q.z)};
    sj->jet.err[m] = fk_vec3_add(sj->jet.trunc[m], noise);
  }
}
