/* track_loop.c -- closed circuits (track_loop.h). */
#include "frenetkit/track_loop.h"

#include <math.h>
#include <stdlib.h>

#include "frenetkit/sample_diff.h"
#include "frenetkit/vec3.h"

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of the positive differences of x[0..n) (n >= 2), 0 if none;
 * sorts scratch[0..n-1). */
static double median_step(const double *x, size_t n, double *scratch) {
  size_t m = 0;
  for (size_t i = 1; i < n; i++)
    if (x[i] - x[i - 1] > 0) scratch[m++] = x[i] - x[i - 1];
  if (!m) return 0;
  qsort(scratch, m, sizeof *scratch, cmp_double);
  return scratch[m / 2];
}

fk_status fk_track_ends_measure(const fk_track_table *tab, int timed, fk_vec3 half_quantum,
                                fk_track_ends *e) {
  if (!tab || !e || tab->n < 2 || (timed && !tab->time)) return FK_EINVAL;
  const size_t n = tab->n, nb = (n + 63) / 64;
  double *t = malloc(n * sizeof *t), *d = malloc(n * sizeof *d);
  fk_vec3 *bs = malloc(nb * sizeof *bs);
  if (!t || !d || !bs) {
    free(t);
    free(d);
    free(bs);
    return FK_ENOMEM;
  }
  e->median_dt = timed ? median_step(tab->time, n, d) : 0;
  t[0] = 0;
  for (size_t i = 1; i < n; i++) t[i] = t[i - 1] + fk_vec3_dist(tab->p[i], tab->p[i - 1]);
  e->median_chord = median_step(t, n, d);
  int probes = 1; /* the parameter increases: the probes can measure */
  if (timed) /* from the first fix (date-times are ~1.8e9 s) */
    for (size_t i = 0; i < n; i++) t[i] = tab->time[i] - tab->time[0];
  for (size_t i = 1; i < n; i++) probes = probes && t[i] > t[i - 1];
  e->apart = fk_vec3_dist(tab->p[n - 1], tab->p[0]);
  e->noise = 2 * fk_vec3_norm(half_quantum);
  if (probes) {
    fk_sample_pool_noise(t, tab->p, n, 2, bs, NULL);
    const fk_vec3 a = bs[0], b = bs[nb - 1];
    e->noise += FK_TRACK_ENDS_NOISE_K * sqrt(fk_vec3_dot(a, a) + fk_vec3_dot(b, b));
  }
  free(t);
  free(d);
  free(bs);
  e->last_repeats = e->apart <= e->noise && e->apart <= FK_TRACK_ENDS_CHORDS * e->median_chord;
  return FK_OK;
}

/* a (n entries of size bytes) with room for one more; NULL stays NULL.
 * Where that fails, *ok becomes 0 and a is returned (still the table's). */
static void *grow(void *a, size_t size, size_t n, int *ok) {
  if (!a || !*ok) return a;
  void *b = realloc(a, (n + 1) * size);
  if (!b) *ok = 0;
  return b ? b : a;
}

fk_status fk_track_loop_close(fk_track_table *tab, const fk_track_ends *e) {
  if (!tab || !e || tab->n < 2) return FK_EINVAL;
  const size_t n = tab->n;
  size_t last = n - 1;
  if (!e->last_repeats) {
    int ok = 1;
    tab->time = grow(tab->time, sizeof *tab->time, n, &ok);
    tab->p = grow(tab->p, sizeof *tab->p, n, &ok);
    tab->front = grow(tab->front, sizeof *tab->front, n, &ok);
    tab->left = grow(tab->left, sizeof *tab->left, n, &ok);
    tab->up = grow(tab->up, sizeof *tab->up, n, &ok);
    tab->line = grow(tab->line, sizeof *tab->line, n, &ok);
    if (!ok) return FK_ENOMEM;
    last = n;
    tab->n = n + 1;
    if (tab->time) tab->time[last] = tab->time[n - 1] + e->median_dt;
    if (tab->line) tab->line[last] = tab->line[0];
  }
  tab->p[last] = tab->p[0];
  if (tab->front) tab->front[last] = tab->front[0];
  if (tab->left) tab->left[last] = tab->left[0];
  if (tab->up) tab->up[last] = tab->up[0];
  return FK_OK;
}
