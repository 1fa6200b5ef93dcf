/* The rider's speed, time, frame and g-forces along a track. See rider.h
 * for the model, the conventions and the error bars. */
#include "frenetkit/rider.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "frenetkit/sample_diff.h"
#include "frenetkit/vec3.h"

#define EPS DBL_EPSILON

/* The fixed-point iteration for the implicit friction term contracts by
 * h mu kappa / (1 + h k) per pass (d|f_perp|/dD <= 2 kappa / g); for any
 * sampling that resolves the track (kappa h << 1) and mu < 1 a handful of
 * passes reach rounding. 60 passes are enough for a contraction of 0.5. */
#define FRICTION_MAX_ITER 60

/* An up vector is parallel to T when its part normal to T is within
 * rounding of zero: 16 eps of |up| (a few roundings in the projection). */
#define UP_PARALLEL_TOL (16 * EPS)

typedef struct work {
  double *v, *accel, *time, *fperr, *bank, *gv, *gl, *gt, *gterr;
  fk_vec3 *up, *left, *force;
  unsigned char *weightless, *maybe;
  void *block;
} work;

/* Outputs the caller did not ask for live in one scratch block. */
static fk_status work_init(work *w, const fk_rider *out, size_t n) {
  size_t nd = 0, nv = 0, nb = 0;
  nd += !out->speed + !out->accel + !out->time + 1 + !out->bank;
  nd += !out->g_vertical + !out->g_lateral + !out->g_longitudinal;
  nd += !out->g_longitudinal_error;
  nv += !out->up + !out->left + !out->force;
  nb += !out->weightless + !out->weightless_possible;
  size_t bytes = n * (nd * sizeof(double) + nv * sizeof(fk_vec3) + nb);
  w->block = malloc(bytes ? bytes : 1);
  if (!w->block) return FK_ENOMEM;
  char *p = w->block;
#define TAKE(dst, src, type)            \
  do {                                  \
    if (src) {                          \
      dst = src;                        \
    } else {                            \
      dst = (type *)(void *)p;          \
      p += n * sizeof(type);            \
    }                                   \
  } while (0)
  /* doubles first, then vectors, then bytes: each aligned */
  TAKE(w->v, out->speed, double);
  TAKE(w->accel, out->accel, double);
  TAKE(w->time, out->time, double);
  w->fperr = (double *)(void *)p;
  p += n * sizeof(double);
  TAKE(w->bank, out->bank, double);
  TAKE(w->gv, out->g_vertical, double);
  TAKE(w->gl, out->g_lateral, double);
  TAKE(w->gt, out->g_longitudinal, double);
  TAKE(w->gterr, out->g_longitudinal_error, double);
  TAKE(w->up, out->up, fk_vec3);
  TAKE(w->left, out->left, fk_vec3);
  TAKE(w->force, out->force, fk_vec3);
  TAKE(w->weightless, out->weightless, unsigned char);
  TAKE(w->maybe, out->weightless_possible, unsigned char);
#undef TAKE
  return FK_OK;
}

/* kappa N; at a degenerate sample the frames' curvature vector where they
 * keep it (timed tracks: kappa is within its bar of 0 there, but the
 * estimate is still the best one, so a measured turn whose curvature is
 * not resolved keeps its mean lateral g), else 0 (a straight piece of
 * track). Made normal to the rider's T: the fitted N already is (to
 * rounding), but given tangents (rider.h) differ from the fitted ones by
 * the fit's error, and a normal acceleration has no part along the
 * track, so that g_longitudinal on a lift is T_z exactly. */
static fk_vec3 kappa_n(const fk_frames *f, size_t i) {
  fk_vec3 k = !f->degenerate[i]      ? fk_vec3_scale(f->N[i], f->curvature[i])
              : f->curvature_vector ? f->curvature_vector[i]
                                    : fk_vec3_make(0, 0, 0);
  return fk_vec3_sub(k, fk_vec3_scale(f->T[i], fk_vec3_dot(k, f->T[i])));
}

/* z - (z . T) T: the part of the rest force (0, 0, 1) normal to T. */
static fk_vec3 z_perp(fk_vec3 T) {
  return fk_vec3_sub(fk_vec3_make(0, 0, 1), fk_vec3_scale(T, T.z));
}

/* f_perp in g for v^2 = 2 wk (wk clamped at 0: the train does not go
 * backwards inside the friction iteration). */
static fk_vec3 f_perp_of(const fk_frames *f, size_t i, double wk, double g) {
  double v2 = 2 * (wk > 0 ? wk : 0);
  return fk_vec3_add(fk_vec3_scale(kappa_n(f, i), v2 / g), z_perp(f->T[i]));
}

/* The energy mode's speeds (rider.h, "Speed" and "Stall"): w = v^2 / 2. */
static void energy_speeds(const fk_frames *f, const fk_rider_opts *o,
                          work *w, fk_rider_summary *s) {
  const size_t n = f->n;
  const double g = o->gravity, mu = o->friction, k = o->drag;
  const size_t r = (o->lift_end > 0 ? o->lift_end : 1) - 1;
  const double w0 = 0.5 * o->v0 * o->v0, zr = f->point[r].z;
  for (size_t i = 0; i < r; i++) {
    w->v[i] = o->v0;
    w->accel[i] = 0;
  }
  double D = 0, wprev = w0, Fprev = 0;
  for (size_t i = r; i < n; i++) {
    double wi = w0;
    if (i > r) {
      const double h = f->arclength[i] - f->arclength[i - 1];
      const double W = w0 - g * (f->point[i].z - zr);
      if (mu != 0 || k != 0) {
        /* D_i = D_{i-1} + h/2 (F_{i-1} + F_i), F = mu g |f_perp| + 2 k w,
         * w = W - D: the drag part is linear in D and solved exactly, the
         * friction part iterated. */
        double base = D + 0.5 * h * Fprev + h * k * W, Di = D;
        for (int it = 0; it < FRICTION_MAX_ITER; it++) {
          double fr = mu != 0 ? 0.5 * h * mu * g *
                                    fk_vec3_norm(f_perp_of(f, i, W - Di, g))
                              : 0;
          double next = (base + fr) / (1 + h * k);
          int done = fabs(next - Di) <= 4 * EPS * (fabs(next) + fabs(W));
          Di = next;
          if (done || mu == 0) break;
        }
        D = Di;
      }
      wi = W - D;
      if (!(wi > 0)) {
        /* stall between i-1 and i: where the linear interpolant of w is 0 */
        double frac = wprev > 0 ? wprev / (wprev - wi) : 0;
        s->stalled = 1;
        s->stall_sample = i;
        s->stall_arclength = f->arclength[i - 1] + frac * h;
        for (size_t j = i; j < n; j++) w->v[j] = w->accel[j] = 0;
        return;
      }
    }
    w->v[i] = sqrt(2 * wi);
    /* the losses act from the release point on; on the lift (the release
     * sample r included) the chain makes up for them and for gravity */
    double fp = mu != 0 ? fk_vec3_norm(f_perp_of(f, i, wi, g)) : 0;
    Fprev = mu * g * fp + 2 * k * wi;
    w->accel[i] = i < o->lift_end ? 0 : -g * f->T[i].z - Fprev;
    wprev = wi;
  }
}

/* time[i] = integral ds / v with v^2 linear in s between samples: each
 * step takes 2 h / (v_{i-1} + v_i), exact for constant acceleration. */
static void energy_times(const fk_frames *f, work *w, fk_rider_summary *s) {
  const size_t end = s->stalled ? s->stall_sample : f->n;
  w->time[0] = 0;
  for (size_t i = 1; i < end; i++) {
    double h = f->arclength[i] - f->arclength[i - 1];
    w->time[i] = w->time[i - 1] + 2 * h / (w->v[i - 1] + w->v[i]);
  }
  if (s->stalled) {
    size_t i = s->stall_sample;
    double d = s->stall_arclength - f->arclength[i - 1];
    double vp = w->v[i - 1];
    s->stall_time = w->time[i - 1] + (vp > 0 ? 2 * d / vp : 0);
    for (size_t j = i; j < f->n; j++) w->time[j] = s->stall_time;
  }
}

/* rider.h, "Error bars": c = 1 + 2/3 when v is the frames' speed. */
#define TIMED_SPEED_FACTOR (5.0 / 3.0)

/* c e, a term of a bar: 0 when its factor c (finite, >= 0) is 0, so that
 * an unverified bar (+inf, NaN) is not carried where it has no effect;
 * else +inf for such a bar (rider.h, "Unverified samples"). */
static double bar_term(double c, double e) {
  if (c == 0) return 0;
  return isnan(e) ? INFINITY : c * e;
}

/* The bar on f_perp from frames h at sample i, for v^2 and a_t (rider.h,
 * "Error bars"). */
static double force_bar(const fk_frames *h, size_t i, double v2, double a_t, double g,
                        double c) {
  const double kap = h->degenerate[i] ? 0 : h->curvature[i];
  return bar_term(c * v2 / g, h->curvature_error[i]) +
         bar_term(v2 * kap / g, h->frame_error[i]) +
         bar_term(fabs(a_t) / g + 2, h->tangent_error[i]) +
         16 * EPS * (1 + v2 * kap / g);
}

/* The specific force of the track at sample i, in g, and the bar on its
 * part normal to T. */
static fk_vec3 track_force(const fk_frames *f, const work *w, size_t i,
                           double g, double c, double *fperr) {
  const double v2 = w->v[i] * w->v[i];
  fk_vec3 a = fk_vec3_add(fk_vec3_scale(f->T[i], w->accel[i]),
                          fk_vec3_scale(kappa_n(f, i), v2));
  *fperr = force_bar(f, i, v2, w->accel[i], g, c);
  return fk_vec3_add(fk_vec3_scale(a, 1 / g), fk_vec3_make(0, 0, 1));
}

/* The angle b + m pi (m an integer) nearest prev: up = +-unit(f_perp),
 * whichever keeps the sign continuous. */
static double nearest_branch(double b, double prev, double period) {
  return b - period * nearbyint((b - prev) / period);
}

/* The unit RMF normal at i, made exactly normal to T_i. */
static fk_vec3 rmf_at(const fk_vec3 *rmf, const fk_frames *f, size_t i) {
  fk_vec3 T = f->T[i], r = rmf[i], u;
  fk_vec3_unit(fk_vec3_sub(r, fk_vec3_scale(T, fk_vec3_dot(r, T))), &u);
  return u;
}

/* The rider's frame at every sample (rider.h, "The rider's frame"). */
static fk_status rider_frames(const fk_frames *f, const fk_vec3 *rmf,
                              const fk_rider_opts *o, work *w,
                              fk_rider_summary *s) {
  double prev = 0;
  for (size_t i = 0; i < f->n; i++) {
    const fk_vec3 T = f->T[i];
    fk_vec3 up;
    if (o->up) {
      fk_vec3 u = o->up[i];
      fk_vec3 p = fk_vec3_sub(u, fk_vec3_scale(T, fk_vec3_dot(u, T)));
      if (!fk_vec3_isfinite(u) ||
          !(fk_vec3_norm(p) > UP_PARALLEL_TOL * fk_vec3_norm(u))) {
        s->bad_sample = i;
        return fk_vec3_isfinite(u) ? FK_EINVAL : FK_ENONFINITE;
      }
      fk_vec3_unit(p, &up);
      if (rmf) {
        fk_vec3 r = rmf_at(rmf, f, i), sb = fk_vec3_cross(T, r);
        double b = atan2(fk_vec3_dot(up, sb), fk_vec3_dot(up, r));
        prev = i ? nearest_branch(b, prev, 2 * FK_PI) : b;
        w->bank[i] = prev;
      }
    } else {
      fk_vec3 r = rmf_at(rmf, f, i), sb = fk_vec3_cross(T, r);
      fk_vec3 fv = w->force[i];
      fk_vec3 fp = fk_vec3_sub(fv, fk_vec3_scale(T, fk_vec3_dot(fv, T)));
      if (i == 0) {
        /* the bank that puts up closest to +z, or 0 if T is vertical */
        fk_vec3 zp = z_perp(T);
        prev = fk_vec3_norm(zp) > 16 * EPS
                   ? atan2(fk_vec3_dot(zp, sb), fk_vec3_dot(zp, r))
                   : 0;
      }
      if (!(fk_vec3_norm(fp) > w->fperr[i])) {
        /* f_perp is noise (or its bar unknown): keep the bank */
      } else {
        double b = atan2(fk_vec3_dot(fp, sb), fk_vec3_dot(fp, r));
        prev = nearest_branch(b, prev, FK_PI);
      }
      w->bank[i] = prev;
      up = fk_vec3_add(fk_vec3_scale(r, cos(prev)),
                       fk_vec3_scale(sb, sin(prev)));
    }
    w->up[i] = up;
    w->left[i] = fk_vec3_cross(up, T);
  }
  return FK_OK;
}

/* The forces at the heart, p + H up (rider.h, "Heartline"): the heartline
 * differentiated as clean samples in the track's parameter, its speed
 * law from the track's by sigma = dt / dtime = v / S. Replaces force and
 * fperr by the heart's (the bar of the same form, with the heartline's own
 * curvature bar; c = 5/3 as for a timed track: S_h carries its own error). */
static fk_status heartline(const fk_frames *f, const fk_rider_opts *o,
                           work *w, const fk_rider_summary *s) {
  const size_t n = f->n, end = s->stalled ? s->stall_sample : n;
  const double g = o->gravity, H = o->heartline;
  fk_sample_opts so = {.order = f->order >= 2 && f->order <= 8 ? f->order : 8,
                       .half_window = FK_SAMPLE_WINDOW_NONE};
  if (n < fk_sample_min_points(&so)) return FK_EINVAL;
  fk_vec3 *hp = malloc(n * sizeof *hp);
  if (!hp) return FK_ENOMEM;
  for (size_t i = 0; i < n; i++)
    hp[i] = fk_vec3_add(f->point[i], fk_vec3_scale(w->up[i], H));
  fk_frames hf = {0};
  fk_status st = fk_frames_from_samples(f->t, hp, n, &so, &hf, NULL);
  free(hp);
  if (st != FK_OK && st != FK_EDEGENERATE) return st;
  for (size_t i = 0; i < end; i++) {
    const double S = f->speed[i], sig = w->v[i] / S, Sh = hf.speed[i];
    const double dVh = Sh * (w->accel[i] - sig * sig * f->speed_rate[i]) / S +
                       sig * sig * hf.speed_rate[i];
    const double Vh2 = sig * sig * Sh * Sh;
    const double kap = hf.degenerate[i] ? 0 : hf.curvature[i];
    fk_vec3 kn = hf.degenerate[i] ? fk_vec3_make(0, 0, 0)
                                  : fk_vec3_scale(hf.N[i], kap);
    fk_vec3 a = fk_vec3_add(fk_vec3_scale(hf.T[i], dVh),
                            fk_vec3_scale(kn, Vh2));
    w->force[i] = fk_vec3_add(fk_vec3_scale(a, 1 / g), fk_vec3_make(0, 0, 1));
    w->fperr[i] = force_bar(&hf, i, Vh2, dVh, g, TIMED_SPEED_FACTOR);
  }
  fk_frames_free(&hf);
  return FK_OK;
}

/* Count sample i under the verdict v. */
static void count(fk_rider_count *c, fk_verdict v, size_t i) {
  if (v == FK_VERDICT_CERTAIN && c->certain++ == 0) c->first_certain = i;
  if (v == FK_VERDICT_POSSIBLE && c->possible++ == 0) c->first_possible = i;
}

/* fk_extreme over the samples reached, [0, end): "none" is n, not end. */
static fk_extreme reached_extreme(const double *x, const double *e, size_t end, size_t n,
                                  int want_max) {
  fk_extreme r = want_max ? fk_extreme_max(x, e, end, NULL) : fk_extreme_min(x, e, end, NULL);
  if (r.sample == end) r.sample = n;
  if (r.farthest == end) r.farthest = n;
  return r;
}

/* The summary (rider.h, "Verdicts with bars"). */
static void summarise(const fk_frames *f, const work *w,
                      fk_rider_summary *s) {
  const double *gv = w->gv, *gl = w->gl, *gt = w->gt, *e = w->fperr;
  const size_t n = f->n, end = s->stalled ? s->stall_sample : n;
  s->vertical_max = reached_extreme(gv, e, end, n, 1);
  s->vertical_min = reached_extreme(gv, e, end, n, 0);
  s->lateral_max = reached_extreme(gl, e, end, n, 1);
  s->lateral_min = reached_extreme(gl, e, end, n, 0);
  s->longitudinal_max = reached_extreme(gt, w->gterr, end, n, 1);
  s->longitudinal_min = reached_extreme(gt, w->gterr, end, n, 0);
  fk_extreme sp = {-INFINITY, 0, n, -INFINITY, 0, n};
  const fk_rider_count none = {0, 0, n, n};
  s->weightless = s->over_vertical_max = s->under_vertical_min = s->beyond_lateral = none;
  for (size_t i = 0; i < end; i++) {
    if (w->v[i] > sp.value) sp.value = sp.bound = w->v[i], sp.sample = i;
    if (!(e[i] <= s->max_g_error)) s->max_g_error = isnan(e[i]) ? INFINITY : e[i];
    s->unverified += !(isfinite(e[i]) && isfinite(w->gterr[i]));
    count(&s->weightless, fk_verdict_beyond(gv[i], e[i], 0, 0), i);
    count(&s->over_vertical_max, fk_verdict_beyond(gv[i], e[i], FK_COMFORT_G_VERTICAL_MAX, 1), i);
    count(&s->under_vertical_min, fk_verdict_beyond(gv[i], e[i], FK_COMFORT_G_VERTICAL_MIN, 0),
          i);
    count(&s->beyond_lateral, fk_verdict_beyond(fabs(gl[i]), e[i], FK_COMFORT_G_LATERAL_MAX, 1),
          i);
  }
  s->speed_max = sp;
  s->duration = s->stalled ? s->stall_time : w->time[n - 1];
}

fk_rider_opts fk_rider_opts_default(void) {
  fk_rider_opts o = {FK_STANDARD_GRAVITY, 0, 0.0, 0.0, 0.0, 0, 0.0, NULL, NULL, 0.0};
  return o;
}

static int opts_valid(const fk_frames *f, const fk_vec3 *rmf,
                      const fk_rider_opts *o, const fk_rider *out) {
  if (!(isfinite(o->gravity) && o->gravity > 0)) return 0;
  if (!(isfinite(o->v0) && o->v0 >= 0)) return 0;
  if (!(isfinite(o->friction) && o->friction >= 0)) return 0;
  if (!(isfinite(o->drag) && o->drag >= 0)) return 0;
  if (!isfinite(o->heartline)) return 0;
  if (o->lift_end > f->n || (o->lift_end >= 2 && o->v0 == 0)) return 0;
  if (o->timed && (o->friction != 0 || o->drag != 0 || o->lift_end != 0))
    return 0;
  if (!rmf && (!o->up || out->bank)) return 0;
  if (o->front && !(isfinite(o->front_error) && o->front_error >= 0)) return 0;
  return 1;
}

/* The given tangents in place of the fitted ones (rider.h, "Given
 * tangents"); the index of a front that is not finite or too short to
 * have a direction, or n. */
static size_t take_fronts(const fk_rider_opts *o, size_t n, fk_vec3 *T, double *Te) {
  for (size_t i = 0; i < n; i++) {
    const double len = fk_vec3_norm(o->front[i]);
    if (!fk_vec3_isfinite(o->front[i]) || !(len > 0.5)) return i;
    T[i] = fk_vec3_scale(o->front[i], 1 / len);
    Te[i] = o->front_error;
  }
  return n;
}

size_t fk_rider_front_disagreements(const fk_frames *f, const fk_vec3 *front,
                                    double front_error, size_t *first) {
  size_t count = 0, n = f ? f->n : 0;
  if (first) *first = n;
  for (size_t i = 0; front && i < n; i++) {
    const double len = fk_vec3_norm(front[i]), bar = f->tangent_error[i] + front_error;
    if (!(fk_vec3_norm(f->T[i]) > 0.5) || !isfinite(bar) || !(len > 0)) continue;
    if (fk_vec3_norm(fk_vec3_sub(fk_vec3_scale(front[i], 1 / len), f->T[i])) > bar) {
      if (first && !count) *first = i;
      count++;
    }
  }
  return count;
}

/* A sample without a tangent (a stop: alpha' = 0 within its bar) borrows
 * the nearest tangent along the track, the earlier on a tie (a vehicle at
 * rest keeps the heading it stopped with), with tangent_error 2 (the
 * largest distance of two unit vectors: the data do not say). Returns
 * the number borrowed, or (size_t)-1 if no sample has a tangent; T and
 * Te: copies of f's, filled in. */
static size_t borrow_tangents(const fk_frames *f, fk_vec3 *T, double *Te) {
  const size_t n = f->n;
  size_t borrowed = 0, last = n;
  for (size_t i = 0; i < n; i++) {
    T[i] = f->T[i];
    Te[i] = f->tangent_error[i];
  }
  for (size_t i = 0; i < n; i++) {
    if (fk_vec3_norm(f->T[i]) > 0.5) {
      last = i;
      continue;
    }
    size_t next = i + 1;
    while (next < n && !(fk_vec3_norm(f->T[next]) > 0.5)) next++;
    if (last == n && next == n) return (size_t)-1;
    const size_t from = next == n || (last < n && i - last <= next - i) ? last : next;
    T[i] = f->T[from];
    Te[i] = 2.0;
    borrowed++;
  }
  return borrowed;
}

/* Every sample has a finite point, a unit tangent and finite curvature. */
static fk_status frames_usable(const fk_frames *f, const fk_vec3 *rmf,
                               const fk_rider_opts *o, size_t *bad) {
  for (size_t i = 0; i < f->n; i++) {
    *bad = i;
    if (!fk_vec3_isfinite(f->point[i]) || !fk_vec3_isfinite(f->T[i]) ||
        !isfinite(f->curvature[i]) || !isfinite(f->speed[i]) || !isfinite(f->speed_rate[i]) ||
        !isfinite(f->arclength[i]) || !isfinite(f->t[i]) ||
        (rmf && !fk_vec3_isfinite(rmf[i])) || (!f->degenerate[i] && !fk_vec3_isfinite(f->N[i])))
      return FK_ENONFINITE;
    if (!(fk_vec3_norm(f->T[i]) > 0.5)) return FK_EDEGENERATE;
    if (rmf && !o->up) {
      fk_vec3 r = rmf[i], T = f->T[i];
      fk_vec3 p = fk_vec3_sub(r, fk_vec3_scale(T, fk_vec3_dot(r, T)));
      if (!(fk_vec3_norm(p) > UP_PARALLEL_TOL * fk_vec3_norm(r)))
        return FK_EINVAL;
    }
  }
  *bad = f->n;
  return FK_OK;
}

static fk_status rider_compute(const fk_frames *f, const fk_vec3 *rmf_normal,
                               const fk_rider_opts *o, fk_rider *out, fk_rider_summary *s);

fk_status fk_rider_compute(const fk_frames *f, const fk_vec3 *rmf_normal,
                           const fk_rider_opts *o, fk_rider *out,
                           fk_rider_summary *sum) {
  fk_rider_summary s0 = {0}, *s = sum ? sum : &s0;
  *s = s0;
  if (!f || !o || !out) return FK_EINVAL;
  s->stall_sample = s->bad_sample = f->n;
  if (f->n < 2 || !f->T || !f->tangent_error) return FK_EINVAL;
  fk_frames g = *f;
  /* the curvature vector at degenerate samples is for measured tracks (a
   * turn the noise hides); a designed curve's straight is straight */
  if (!o->timed) g.curvature_vector = NULL;
  fk_vec3 *T = malloc(f->n * sizeof *T);
  double *Te = malloc(f->n * sizeof *Te), *V = malloc(f->n * sizeof *V);
  fk_status st = FK_ENOMEM;
  if (T && Te && V) {
    const size_t borrowed = borrow_tangents(f, T, Te);
    const size_t bad_front = o->front ? take_fronts(o, f->n, T, Te) : f->n;
    g.T = T;
    g.tangent_error = Te;
    /* Timed: where the speed is zero within its bar (no tangent) the
     * vehicle stands, v = 0 (the fit's own value there is noise over a
     * short window, often many times the true speed); dv/dt stays the
     * fit's, which the bar of a borrowed tangent covers. */
    for (size_t i = 0; i < f->n; i++)
      V[i] = o->timed && !(fk_vec3_norm(f->T[i]) > 0.5) ? 0.0 : f->speed[i];
    g.speed = V;
    st = bad_front < f->n           ? FK_ENONFINITE
         : borrowed == (size_t)-1 && !o->front ? FK_EDEGENERATE
                                  : rider_compute(&g, rmf_normal, o, out, s);
    s->borrowed_tangents = borrowed == (size_t)-1 || o->front ? 0 : borrowed;
    if (st == FK_EDEGENERATE) s->bad_sample = 0;
    if (bad_front < f->n) s->bad_sample = bad_front;
  }
  free(T);
  free(Te);
  free(V);
  return st;
}

static fk_status rider_compute(const fk_frames *f, const fk_vec3 *rmf_normal,
                               const fk_rider_opts *o, fk_rider *out, fk_rider_summary *s) {
  const size_t n = f->n;
  if (n < 2 || !f->t || !f->point || !f->T || !f->N || !f->curvature ||
      !f->curvature_error || !f->tangent_error || !f->frame_error || !f->speed ||
      !f->speed_rate || !f->arclength || !f->degenerate ||
      !opts_valid(f, rmf_normal, o, out))
    return FK_EINVAL;
  fk_status st = frames_usable(f, rmf_normal, o, &s->bad_sample);
  if (st != FK_OK) return st;

  work w;
  st = work_init(&w, out, n);
  if (st != FK_OK) return st;
  const double g = o->gravity;
  if (o->timed) {
    for (size_t i = 0; i < n; i++) {
      w.v[i] = f->speed[i];
      w.accel[i] = f->speed_rate[i];
      w.time[i] = f->t[i] - f->t[0];
    }
  } else {
    energy_speeds(f, o, &w, s);
    energy_times(f, &w, s);
  }
  /* rider.h, "Error bars": the speed's own error when timed */
  const double bar_factor = o->timed ? TIMED_SPEED_FACTOR : 1.0;
  for (size_t i = 0; i < n; i++)
    w.force[i] = track_force(f, &w, i, g, bar_factor, &w.fperr[i]);
  st = rider_frames(f, rmf_normal, o, &w, s);
  if (st == FK_OK && o->heartline != 0) st = heartline(f, o, &w, s);
  if (st == FK_OK) {
    for (size_t i = 0; i < n; i++) {
      fk_vec3 fv = w.force[i];
      w.gv[i] = fk_vec3_dot(fv, w.up[i]);
      w.gl[i] = fk_vec3_dot(fv, w.left[i]);
      w.gt[i] = fk_vec3_dot(fv, f->T[i]);
      if (out->g_vertical_error) out->g_vertical_error[i] = w.fperr[i];
      if (out->g_lateral_error) out->g_lateral_error[i] = w.fperr[i];
      /* timed: speed_rate = alpha' . alpha'' / v errs like the normal
       * part; energy: T_z cancels exactly, friction carries mu |f_perp|,
       * except where the train is held (dv/dt = 0: g_longitudinal = T_z) */
      const double kap = f->degenerate[i] ? 0 : f->curvature[i];
      const double rnd = 16 * EPS * (1 + w.v[i] * w.v[i] * kap / g);
      const int held = i < o->lift_end || (s->stalled && i >= s->stall_sample);
      w.gterr[i] = o->timed || o->heartline != 0 ? w.fperr[i]
                   : held ? bar_term(1, f->tangent_error[i]) + rnd
                          : bar_term(o->friction, w.fperr[i]) + rnd;
      /* weightless: g_vertical < 0 for certain, or within the bar */
      fk_verdict wv = fk_verdict_beyond(w.gv[i], w.fperr[i], 0, 0);
      w.weightless[i] = wv == FK_VERDICT_CERTAIN;
      w.maybe[i] = wv == FK_VERDICT_POSSIBLE;
    }
    summarise(f, &w, s);
  }
  free(w.block);
  return st;
}
