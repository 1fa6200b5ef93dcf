/* ground.c -- a ground vehicle's trip: speed, grade, tightest turn, stops
 * (ground.h). */
#include "frenetkit/ground.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "frenetkit/vec3.h"

/* A sample has its own tangent where frenet.h gave it one (|T| = 1 to
 * rounding) and not where it set T = 0 (the speed zero within its bar);
 * 0.5 is rider.c's test for the same thing. */
int fk_ground_has_tangent(const fk_frames *f, size_t i) {
  return fk_vec3_norm(f->T[i]) > 0.5;
}

/* The grade in percent at unit tangent T, and its bar for a tangent
 * error d (ground.h): the true elevation lies within theta =
 * 2 asin(d / 2) of e = atan2(T_z, |T_h|). The rounding of the grade
 * itself, a few eps of (1 + G^2) (atan2, tan), is added. */
static double grade_percent(fk_vec3 T, double d, double *err) {
  const double h = hypot(T.x, T.y), e = atan2(T.z, h);
  const double G = T.z / h;
  const double theta = d >= 0 && d <= 2 ? 2 * asin(d / 2) : INFINITY;
  if (!(h > 0) || !(fabs(e) + theta < FK_PI / 2)) {
    *err = INFINITY;
    return h > 0 ? 100 * G : copysign(INFINITY, T.z);
  }
  const double up = tan(e + theta) - G, down = G - tan(e - theta);
  *err = 100 * (fmax(up, down) + 8 * DBL_EPSILON * (1 + G * G));
  return 100 * G;
}

/* The speed's bar at sample i (ground.h); NaN where it has none
 * (energy mode with friction or drag). */
static double speed_bar(const fk_frames *f, const double *speed, const fk_rider_opts *o,
                        size_t i, double z_release) {
  const double v = speed[i];
  if (o->timed) return v * f->tangent_error[i] / 2; /* +inf if unverified */
  if (o->friction != 0 || o->drag != 0) return NAN;
  const double v0 = o->v0, g = o->gravity;
  return v > 0 ? 4 * DBL_EPSILON * (v0 * v0 + 2 * g * fabs(f->point[i].z - z_release)) / v
               : INFINITY;
}

fk_status fk_ground_compute(const fk_frames *f, const double *speed, const fk_rider_opts *o,
                            size_t stall_sample, fk_ground *g) {
  if (!f || !speed || !o || !g || f->n == 0) return FK_EINVAL;
  const size_t n = f->n;
  *g = (fk_ground){0};
  g->reached = stall_sample < n ? stall_sample : n;
  g->speed_has_bar = o->timed || (o->friction == 0 && o->drag == 0);
  double *x = malloc(2 * n * sizeof *x);
  unsigned char *skip = malloc(n);
  if (!x || !skip) {
    free(x);
    free(skip);
    return FK_ENOMEM;
  }
  double *e = x + n;
  /* rider.h: the train is released at sample max(lift_end, 1) - 1 */
  const size_t rel = (o->lift_end > 1 ? o->lift_end : 1) - 1;
  const double z_release = f->point[rel].z;
  double sum = 0, sum_err = 0;
  for (size_t i = 0; i < n; i++) {
    e[i] = NAN; /* not read where skipped; defined all the same */
    skip[i] = !(i < g->reached && fk_ground_has_tangent(f, i));
    if (skip[i]) continue;
    g->moving++;
    e[i] = speed_bar(f, speed, o, i, z_release);
    sum += speed[i];
    sum_err += e[i];
  }
  g->speed_max = fk_extreme_max(speed, e, n, skip);
  g->speed_mean = g->moving && g->speed_has_bar ? sum / (double)g->moving : NAN;
  g->speed_mean_error = g->moving && g->speed_has_bar ? sum_err / (double)g->moving : NAN;
  for (size_t i = 0; i < n; i++) x[i] = e[i] = NAN;
  for (size_t i = 0; i < n; i++)
    if (!skip[i]) x[i] = grade_percent(f->T[i], f->tangent_error[i], &e[i]);
  g->grade_max = fk_extreme_max(x, e, n, skip);
  g->grade_min = fk_extreme_min(x, e, n, skip);
  for (size_t i = 0; i < n; i++) {
    /* a curvature within its bar of 0 says nothing of the radius */
    skip[i] = skip[i] || f->degenerate[i] || !(f->curvature[i] > f->curvature_error[i]);
    g->resolved += !skip[i];
  }
  g->curvature_max = fk_extreme_max(f->curvature, f->curvature_error, n, skip);
  for (size_t i = 0; i < g->reached; i++)
    g->stops += !fk_ground_has_tangent(f, i) && (i == 0 || fk_ground_has_tangent(f, i - 1));
  free(x);
  free(skip);
  return FK_OK;
}
