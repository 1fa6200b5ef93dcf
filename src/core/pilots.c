#include "pilots.h"

#include <math.h>
#include <stdlib.h>

#include "frenetkit/step.h"

/* Neighbouring pilots whose steps differ by more than this get a pilot
 * between them: interpolating in log h across a factor 2 is off by at most
 * 2^(1/2) in the middle, one search step. */
#define REFINE_RATIO 2.0
#define MAX_PILOTS 4096

static fk_status pilot(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t0, double t1,
                       double h_max, double t, double *h, double *bad_t) {
  fk_jet jet;
  const int rc = fk_step_search(d, alpha, ctx, t, t0, t1, 1, h_max, &jet, bad_t);
  if (rc < 0) return FK_ENONFINITE;
  *h = rc == 0 ? jet.h : NAN;
  return FK_OK;
}

static int grow(fk_pilots *p, size_t cap) {
  double *t = realloc(p->t, cap * sizeof *t);
  if (!t) return -1;
  p->t = t;
  double *h = realloc(p->h, cap * sizeof *h);
  if (!h) return -1;
  p->h = h;
  p->cap = cap;
  return 0;
}

fk_status fk_pilots_find(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t0,
                         double t1, fk_pilots *p, double *bad_t) {
  *p = (fk_pilots){.h_max = (t1 - t0) / (2 * fk_diff_half_width(d))};
  if (grow(p, FK_PILOTS) != 0) return FK_ENOMEM;
  for (int j = 0; j < FK_PILOTS; j++) {
    p->t[j] = t0 + (t1 - t0) * (j + 0.5) / FK_PILOTS;
    fk_status st = pilot(d, alpha, ctx, t0, t1, p->h_max, p->t[j], &p->h[j], bad_t);
    if (st != FK_OK) return st;
    p->n++;
  }
  return FK_OK;
}

static int needs_middle(const fk_pilots *p, size_t i, double dt) {
  const double a = p->h[i], b = p->h[i + 1];
  if (!(p->t[i + 1] - p->t[i] > 2 * dt)) return 0;
  if (isnan(a) != isnan(b)) return 1;
  return !isnan(a) && (a > REFINE_RATIO * b || b > REFINE_RATIO * a);
}

fk_status fk_pilots_refine(const fk_diff *d, fk_alpha_fn alpha, const void *ctx, double t0,
                           double t1, double dt, fk_pilots *p, double *bad_t) {
  for (int added = 1; added;) {
    added = 0;
    for (size_t i = 0; i + 1 < p->n && p->n < MAX_PILOTS; i++) {
      if (!needs_middle(p, i, dt)) continue;
      if (p->n == p->cap && grow(p, 2 * p->cap) != 0) return FK_ENOMEM;
      for (size_t k = p->n; k > i + 1; k--) {
        p->t[k] = p->t[k - 1];
        p->h[k] = p->h[k - 1];
      }
      p->n++;
      p->t[i + 1] = 0.5 * (p->t[i] + p->t[i + 2]);
      fk_status st = pilot(d, alpha, ctx, t0, t1, p->h_max, p->t[i + 1], &p->h[i + 1], bad_t);
      if (st != FK_OK) return st;
      added = 1;
      i++; /* the new pair (i + 1, i + 2) waits for the next pass */
    }
  }
  return FK_OK;
}

/* The verified pilots next to t: a (before, or -1) and b (after, or n). */
static void neighbours(const fk_pilots *p, double t, long *a, long *b) {
  size_t lo = 0, hi = p->n; /* the first pilot at or after t: hi */
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (p->t[mid] < t) lo = mid + 1;
    else hi = mid;
  }
  *a = (long)lo - 1;
  *b = (long)lo;
  while (*a >= 0 && isnan(p->h[*a])) --*a;
  while (*b < (long)p->n && isnan(p->h[*b])) ++*b;
}

double fk_pilots_step(const fk_pilots *p, double t) {
  long a, b;
  neighbours(p, t, &a, &b);
  if (a < 0 && b >= (long)p->n) return p->h_max;
  if (a < 0) return p->h[b];
  if (b >= (long)p->n) return p->h[a];
  const double u = (t - p->t[a]) / (p->t[b] - p->t[a]);
  return exp((1 - u) * log(p->h[a]) + u * log(p->h[b]));
}

double fk_pilots_step_max(const fk_pilots *p, double t) {
  long a, b;
  neighbours(p, t, &a, &b);
  const double ha = a >= 0 ? p->h[a] : 0, hb = b < (long)p->n ? p->h[b] : 0;
  return ha > hb ? ha : (hb > 0 ? hb : p->h_max);
}

void fk_pilots_free(fk_pilots *p) {
  free(p->t);
  free(p->h);
  *p = (fk_pilots){0};
}
