/* claims.h -- the registry of `frenetkit verify`: one check per computable
 * claim of chapter 23.
 *
 * A check is a row of a table (vcheck): the claim's id as the chapter
 * names it ("Thm 23.4(i)", "(23.45)", "Ex 10"), the claim in a few words,
 * whether it draws random inputs, and a function that measures it. The
 * function fills an vresult: the measured value (an error, or for a
 * "this is NOT so" claim a distance), the tolerance, the sense of the
 * comparison (value <= tolerance, or value >= tolerance), the tolerance's
 * justification (a rounding analysis, in words) and an optional note (what
 * else was measured, e.g. a homotopy class). The runner (cmd_verify.c)
 * decides PASS / FAIL from those, so a check cannot pass by saying so.
 *
 * Checks are grouped by chapter section, one file per section
 * (claims_23_1.c ... claims_23_8.c), each exporting its own table; the
 * registry (registry.c) lists the tables in chapter order.
 *
 * Every check is a client of the library: the mathematics is done by
 * frenetkit's public functions, and a check only builds inputs, calls them
 * and compares with the chapter's statement (or with a closed form derived
 * in the check's comment).
 *
 * Random inputs come from a splitmix64 stream seeded by the --seed value
 * and the check's id, so `--only ID` reproduces the same inputs as a full
 * run with the same seed.
 */
#ifndef CHAPTER_CLAIMS_H
#define CHAPTER_CLAIMS_H

#include <float.h>
#include <stddef.h>
#include <stdint.h>

#include "frenetkit/curve.h"
#include "frenetkit/frenet.h"
#include "frenetkit/types.h"

#define VEPS DBL_EPSILON /* 2^-52, twice the unit roundoff */

/* What one check drew from its random stream: the number of draws and a
 * digest (FNV-1a over the raw 64-bit outputs). The runner prints both for
 * each randomised claim, so a test can see that the seed changes the
 * inputs and that the same seed repeats them exactly, whatever the
 * claim's value (a max error like 2.2e-16 may well repeat). */
typedef struct vstream {
  uint64_t digest;
  size_t draws;
} vstream;

typedef struct vctx {
  uint64_t seed;
  size_t trials;      /* random inputs per randomised check */
  vstream *stream; /* if not NULL, every draw of every vrng made from
                         this context is recorded here */
} vctx;

typedef enum vrel {
  VREL_LE = 0, /* pass iff value <= tolerance (an error bound) */
  VREL_GE      /* pass iff value >= tolerance (a claim that something is
                     NOT so: the value is how far from it) */
} vrel;

/* The tolerance of a check is derived from a rounding or truncation
 * analysis (written beside it), never from the library's error bars: a
 * check graded by the bar of the thing it checks cannot fail. Where the
 * library does give a bar on what is measured, the check reports it
 * (vbar) and the runner tests it separately, two ways:
 *   honest:      bar_ratio = max over the samples of (true error / bar)
 *                <= 1, the true error measured against a closed form;
 *   informative: bar <= bar_limit, the largest bar that derivatives as
 *                accurate as the method's documented accuracy would give
 *                (a bar 10^6 times too large is honest and useless).
 * bar and bar_limit are in the units of value and tolerance. */
typedef struct vresult {
  double value, tolerance;
  vrel rel;
  int error;               /* 1: the check could not run (library status) */
  int has_bar;             /* 1: bar, bar_limit, bar_ratio are set */
  double bar, bar_limit, bar_ratio;
  char justification[480]; /* why the tolerance has that value */
  char note[480];          /* anything else measured; may be empty */
} vresult;

typedef void (*fk_vfn)(const vctx *ctx, vresult *r);

typedef struct vcheck {
  const char *id;    /* as the chapter names it */
  const char *claim; /* a few words */
  int randomised;    /* uses ctx->seed and ctx->trials */
  fk_vfn run;
} vcheck;

/* The registry, in chapter order. */
size_t verify_count(void);
const vcheck *verify_at(size_t i);
const vcheck *verify_find(const char *id);

/* The section tables (claims_23_*.c). */
extern const vcheck verify_23_1[], verify_23_2[], verify_23_3[],
    verify_23_4[], verify_23_5[], verify_23_6[], verify_23_7[],
    verify_23_8[];
extern const size_t verify_23_1_n, verify_23_2_n, verify_23_3_n,
    verify_23_4_n, verify_23_5_n, verify_23_6_n, verify_23_7_n,
    fk_verify_23_8_n;

/* ---- helpers shared by the checks (common.c) ---------------------------- */

typedef struct vrng {
  uint64_t state;
  vstream *record; /* ctx->stream: where the draws are recorded */
} vrng;

/* The stream for one check: splitmix64 from seed mixed with a hash of id;
 * its draws are recorded in ctx->stream (if set). */
void vrng_init(vrng *g, const vctx *ctx, const char *id);
/* An empty record: no draws, the digest's starting value. */
void vstream_reset(vstream *s);
double vrng_uniform(vrng *g, double lo, double hi);
/* A unit vector, uniform in direction (rejection from the cube). */
fk_vec3 vrng_unit_vec(vrng *g);
/* A vector with uniform direction and length uniform in [lo, hi]. */
fk_vec3 vrng_vec(vrng *g, double lo, double hi);
/* A quaternion with components uniform in [-1, 1], and a unit one
 * (uniform on S^3: rejection from the cube, then normalised). */
fk_quat vrng_quat(vrng *g);
fk_quat vrng_unit_quat(vrng *g);

/* max(worst, d), with NaN winning (so a NaN can never pass). */
double vmax(double worst, double d);
/* max |component| of p - q, and of A - B. */
double vqdiff(fk_quat p, fk_quat q);
double vmdiff(fk_mat3 A, fk_mat3 B);

/* The Frenet frame of alpha at t, as the library computes it for one point
 * (order 8, fk_step_jet of size max(1, |t|), fk_frenet_from_jet): with its
 * error bars. Returns 0, or -1 if alpha is not finite there or the frame
 * is degenerate. */
int vframe_at(fk_alpha_fn alpha, const void *ctx, double t, fk_frenet *fr);
/* The norm bound on the error of F = [T N B] (Frobenius) from its bars. */
double vframe_error(const fk_frenet *fr);

/* printf into r->justification / r->note. */
void vjust(vresult *r, const char *fmt, ...);
void vnote(vresult *r, const char *fmt, ...);

/* Report the library's bar beside the tolerance (see vresult). */
void vbar(vresult *r, double bar, double bar_limit, double bar_ratio);

/* ---- closed-form frames and the accuracy of the numerical ones ----------
 * (exact_frames.c) The tolerances of the claims about curves. They come
 * from the accuracy of the method, not from the library's bars, and not
 * from the exact step the library picks today:
 *
 * An order-8 central difference for derivative m at step h errs by
 * truncation ~ h^8 |alpha^(8+m)| plus rounding ~ ||w_m|| u |alpha| / h^m.
 * diff.h's contract is ONE step for m = 1, 2, 3 where the third
 * derivative's two parts balance, h0 ~ L eps^(1/11) for a curve of length
 * scale L (diff.h's fk_diff_scale). Measured in double arithmetic with the
 * exact weights (tests/cli/order8_window.py) on the helix, the twisted
 * cubic on [-2, 2] and Viviani's curve, at every step in [h0/2, 2 h0]
 * (h0 = 0.056 L: a factor 2 either way, so any step that deserves the
 * name balanced), the worst relative error |D - alpha^(m)| / |alpha^(m)| is
 * 9.8e-11 for m = 1, 2 and 3.3e-10 for m = 3 (at h0 itself: 3.8e-13 and
 * 3.5e-11; theory: eps^(8/11) ||w_3|| = 1.7e-11). With a factor 3 for
 * what the window's five steps and 60 points may miss:
 *   |e_m| <= VACC_D12 |alpha^(m)|, m = 1, 2;  |e3| <= VACC_D3 |alpha'''|
 * and, carried to first order as frenet.h carries the bars (norms, with
 * sigma = |alpha'| |alpha''| / |c| >= 1, c = alpha' x alpha''; second-order
 * terms are smaller by another factor 1e-9):
 *   |dT| <= 2 r,  |dB| <= 4 r sigma,  |dN| <= |dT| + |dB|,  dv <= r v,
 *   dkappa <= r kappa (2 sigma + 3),
 *   dtau <= r3 (1 + 2 sigma) |alpha'''| / |c| + 4 r sigma |tau|,
 * r = VACC_D12, r3 = VACC_D3. The closed forms themselves are
 * rounded too: VACC_CLOSED (1 + sigma) per vector (a normalisation and
 * a cross product of unit-size numbers, ~8 roundings), relative for the
 * scalars. Valid where |alpha^(m)| are of one size (the catalog's three
 * curves on their default ranges); the twisted cubic at |t| = 10^6 has its
 * own analysis in claims_23_7.c. */
#define VACC_D12 3e-10
#define VACC_D3 1e-9
#define VACC_CLOSED (8 * VEPS)

typedef struct vexact {
  fk_vec3 d1, d2, d3;              /* alpha', alpha'', alpha''' (closed form) */
  fk_vec3 T, N, B;                 /* the frame they give (Theorem 7.13) */
  double speed, curvature, torsion;
  double sigma;                    /* |alpha'| |alpha''| / |alpha' x alpha''| */
  /* a priori bounds on the LIBRARY's errors (as above), and the rounding
   * of the closed forms, to be added when the two are compared */
  double T_tol, N_tol, B_tol, F_tol; /* F: Frobenius norm of [T N B] */
  double speed_tol, curvature_tol, torsion_tol;
  double closed;                   /* rounding of the closed-form vectors */
} vexact;

/* From closed-form derivatives. Returns 0, or -1 if c = alpha' x alpha''
 * is 0 (no frame). */
int vexact_from(fk_vec3 d1, fk_vec3 d2, fk_vec3 d3, vexact *e);
/* The catalog's curves, with their parameters: helix[a, b, c] (p[0..2]),
 * twisted_cubic, viviani[a]. */
int vexact_helix(const double *p, double t, vexact *e);
int vexact_twisted_cubic(double t, vexact *e);
int vexact_viviani(double a, double t, vexact *e);
/* |F - F_exact| (Frobenius), F = the library's frame. */
double vframe_dist(const fk_frenet *f, const vexact *e);

#endif
