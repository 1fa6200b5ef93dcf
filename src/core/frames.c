#include "frenetkit/frames.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/diff.h"
#include "frenetkit/frenet.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"

#define PILOTS 17
/* Pilot steps further apart than this ratio mean the curve's scale varies
 * along the range, and one step would be far from optimal somewhere. */
#define MAX_PILOT_RATIO 4.0
/* k >= 4 keeps the rounded step k dt within 1/8 of the chosen one. */
#define MIN_GRID_STRIDE 4

void fk_frames_free(fk_frames *f) {
  if (!f) return;
  free(f->t); free(f->point); free(f->T); free(f->N); free(f->B);
  free(f->curvature); free(f->torsion); free(f->curvature_error);
  free(f->torsion_error); free(f->speed); free(f->arclength);
  free(f->quaternion); free(f->rotation_vector); free(f->degenerate);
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
  f->quaternion = malloc(n * sizeof *f->quaternion);
  f->rotation_vector = malloc(n * sizeof *f->rotation_vector);
  f->degenerate = malloc(n * sizeof *f->degenerate);
  if (f->t && f->point && f->T && f->N && f->B && f->curvature && f->torsion &&
      f->curvature_error && f->torsion_error && f->speed && f->arclength &&
      f->quaternion && f->rotation_vector && f->degenerate)
    return 0;
  fk_frames_free(f);
  return -1;
}

/* Sample i of n on [t0, t1], exact at both ends; i may lie outside 0..n-1
 * (the grid's extension past the ends). */
static double sample_t(double t0, double t1, long n, long i) {
  double dt = (t1 - t0) / (double)(n - 1);
  return 2 * i <= n - 1 ? t0 + (double)i * dt : t1 - (double)(n - 1 - i) * dt;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static int finite3(fk_vec3 v) {
  return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

/* Store sample i from its jet. */
static void store(fk_frames *f, size_t i, const fk_jet *jet,
                  fk_quat *last_q, int *have_last) {
  fk_frenet fr;
  fk_frenet_from_jet(jet, &fr);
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
  f->arclength[i] = fr.speed_rate; /* stashed; integrated afterwards */
  f->degenerate[i] = (unsigned char)fr.degenerate;
  if (fr.degenerate) {
    f->degenerate_count++;
    f->quaternion[i] = (fk_quat){0, 0, 0, 0};
    f->rotation_vector[i] = zero;
    return;
  }
  fk_mat3 F = fk_frenet_matrix(&fr);
  double res = fk_so3_residual(F);
  if (res > f->so3_residual_max) f->so3_residual_max = res;
  fk_quat q = fk_quat_from_mat3(F);
  if (*have_last && fk_quat_dot(q, *last_q) < 0.0) q = fk_quat_neg(q);
  f->quaternion[i] = q;
  f->rotation_vector[i] = fk_quat_to_rotvec(q);
  *last_q = q;
  *have_last = 1;
}

/* s(t_i) from the speed v and its rate v' (stashed in arclength). */
static void integrate_arclength(fk_frames *f) {
  double prev_rate = f->arclength[0];
  f->arclength[0] = 0.0;
  for (size_t i = 1; i < f->n; i++) {
    double h = f->t[i] - f->t[i - 1], rate = f->arclength[i];
    f->arclength[i] = f->arclength[i - 1] +
                      0.5 * h * (f->speed[i - 1] + f->speed[i]) +
                      h * h / 12.0 * (prev_rate - rate);
    prev_rate = rate;
  }
}

fk_status fk_frames_compute(fk_alpha_fn alpha, const void *ctx, double t0,
                            double t1, size_t n, int order, fk_frames *out,
                            double *bad_t) {
  memset(out, 0, sizeof *out);
  fk_diff d;
  if (n < 2 || n > FK_FRAMES_MAX_SAMPLES || !isfinite(t0) || !isfinite(t1) ||
      !(t0 < t1) || fk_diff_init(&d, order) != 0)
    return FK_EINVAL;
  const long R = fk_diff_half_width(&d), nl = (long)n;

  /* One step from the pilots' median; per-sample steps if they disagree. */
  double pilot[PILOTS];
  for (int j = 0; j < PILOTS; j++) {
    double t = t0 + (t1 - t0) * j / (PILOTS - 1);
    pilot[j] = fk_diff_auto_step(&d, alpha, ctx, t);
    if (isnan(pilot[j])) {
      if (bad_t) *bad_t = t;
      return FK_ENONFINITE;
    }
  }
  qsort(pilot, PILOTS, sizeof pilot[0], cmp_double);
  double h = pilot[PILOTS / 2];
  fk_step_mode mode = pilot[PILOTS - 1] > MAX_PILOT_RATIO * pilot[0]
                          ? FK_STEP_PER_SAMPLE : FK_STEP_DIRECT;
  const double dt = (t1 - t0) / (double)(n - 1);
  long k = (long)floor(h / dt + 0.5);
  fk_vec3 *grid = NULL;
  /* The grid costs n + 2 R k values; allow it up to 3n. */
  if (mode == FK_STEP_DIRECT && k >= MIN_GRID_STRIDE && R * k <= nl) {
    grid = malloc((size_t)(nl + 2 * R * k) * sizeof *grid);
    if (!grid) return FK_ENOMEM;
    mode = FK_STEP_GRID;
    h = (double)k * dt;
  }
  if (frames_alloc(out, n) != 0) {
    free(grid);
    return FK_ENOMEM;
  }
  out->order = order;
  out->step = h;
  out->step_mode = mode;
  out->grid_stride = mode == FK_STEP_GRID ? (size_t)k : 0;

  fk_status st = FK_OK;
  if (grid) {
    const long pad = R * k;
    for (long i = -pad; i < nl + pad; i++) {
      double t = sample_t(t0, t1, nl, i);
      fk_vec3 p = alpha(t, ctx);
      if (!finite3(p)) {
        if (bad_t) *bad_t = t;
        st = FK_ENONFINITE;
        break;
      }
      grid[i + pad] = p;
    }
  }
  fk_quat last_q = {1, 0, 0, 0};
  int have_last = 0;
  for (size_t i = 0; i < n && st == FK_OK; i++) {
    double t = sample_t(t0, t1, nl, (long)i);
    fk_jet jet;
    if (mode == FK_STEP_GRID) {
      fk_diff_apply(&d, grid + R * k + (long)i, k, t, h, &jet);
    } else {
      double hi = mode == FK_STEP_PER_SAMPLE
                      ? fk_diff_auto_step(&d, alpha, ctx, t) : h;
      if (isnan(hi) || fk_diff_at(&d, alpha, ctx, t, hi, &jet) != 0) {
        if (bad_t) *bad_t = t;
        st = FK_ENONFINITE;
        break;
      }
    }
    store(out, i, &jet, &last_q, &have_last);
  }
  free(grid);
  if (st != FK_OK) {
    fk_frames_free(out);
    return st;
  }
  integrate_arclength(out);
  return out->degenerate_count == n ? FK_EDEGENERATE : FK_OK;
}
