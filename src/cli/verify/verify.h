/* verify.h -- the registry of `frenetkit verify`: one check per computable
 * claim of chapter 23.
 *
 * A check is a row of a table (fk_vcheck): the claim's id as the chapter
 * names it ("Thm 23.4(i)", "(23.45)", "Ex 10"), the claim in a few words,
 * whether it draws random inputs, and a function that measures it. The
 * function fills an fk_vresult: the measured value (an error, or for a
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
#ifndef FK_CLI_VERIFY_H
#define FK_CLI_VERIFY_H

#include <float.h>
#include <stddef.h>
#include <stdint.h>

#include "frenetkit/curve.h"
#include "frenetkit/frenet.h"
#include "frenetkit/types.h"

#define FK_VEPS DBL_EPSILON /* 2^-52, twice the unit roundoff */

/* What one check drew from its random stream: the number of draws and a
 * digest (FNV-1a over the raw 64-bit outputs). The runner prints both for
 * each randomised claim, so a test can see that the seed changes the
 * inputs and that the same seed repeats them exactly, whatever the
 * claim's value (a max error like 2.2e-16 may well repeat). */
typedef struct fk_vstream {
  uint64_t digest;
  size_t draws;
} fk_vstream;

typedef struct fk_vctx {
  uint64_t seed;
  size_t trials;      /* random inputs per randomised check */
  fk_vstream *stream; /* if not NULL, every draw of every fk_vrng made from
                         this context is recorded here */
} fk_vctx;

typedef enum fk_vrel {
  FK_VREL_LE = 0, /* pass iff value <= tolerance (an error bound) */
  FK_VREL_GE      /* pass iff value >= tolerance (a claim that something is
                     NOT so: the value is how far from it) */
} fk_vrel;

typedef struct fk_vresult {
  double value, tolerance;
  fk_vrel rel;
  int error;               /* 1: the check could not run (library status) */
  char justification[400]; /* why the tolerance has that value */
  char note[400];          /* anything else measured; may be empty */
} fk_vresult;

typedef void (*fk_vfn)(const fk_vctx *ctx, fk_vresult *r);

typedef struct fk_vcheck {
  const char *id;    /* as the chapter names it */
  const char *claim; /* a few words */
  int randomised;    /* uses ctx->seed and ctx->trials */
  fk_vfn run;
} fk_vcheck;

/* The registry, in chapter order. */
size_t fk_verify_count(void);
const fk_vcheck *fk_verify_at(size_t i);
const fk_vcheck *fk_verify_find(const char *id);

/* The section tables (claims_23_*.c). */
extern const fk_vcheck fk_verify_23_1[], fk_verify_23_2[], fk_verify_23_3[],
    fk_verify_23_4[], fk_verify_23_5[], fk_verify_23_6[], fk_verify_23_7[],
    fk_verify_23_8[];
extern const size_t fk_verify_23_1_n, fk_verify_23_2_n, fk_verify_23_3_n,
    fk_verify_23_4_n, fk_verify_23_5_n, fk_verify_23_6_n, fk_verify_23_7_n,
    fk_verify_23_8_n;

/* ---- helpers shared by the checks (common.c) ---------------------------- */

typedef struct fk_vrng {
  uint64_t state;
  fk_vstream *record; /* ctx->stream: where the draws are recorded */
} fk_vrng;

/* The stream for one check: splitmix64 from seed mixed with a hash of id;
 * its draws are recorded in ctx->stream (if set). */
void fk_vrng_init(fk_vrng *g, const fk_vctx *ctx, const char *id);
/* An empty record: no draws, the digest's starting value. */
void fk_vstream_reset(fk_vstream *s);
double fk_vrng_uniform(fk_vrng *g, double lo, double hi);
/* A unit vector, uniform in direction (rejection from the cube). */
fk_vec3 fk_vrng_unit_vec(fk_vrng *g);
/* A vector with uniform direction and length uniform in [lo, hi]. */
fk_vec3 fk_vrng_vec(fk_vrng *g, double lo, double hi);
/* A quaternion with components uniform in [-1, 1], and a unit one
 * (uniform on S^3: rejection from the cube, then normalised). */
fk_quat fk_vrng_quat(fk_vrng *g);
fk_quat fk_vrng_unit_quat(fk_vrng *g);

/* max(worst, d), with NaN winning (so a NaN can never pass). */
double fk_vmax(double worst, double d);
/* max |component| of p - q, and of A - B. */
double fk_vqdiff(fk_quat p, fk_quat q);
double fk_vmdiff(fk_mat3 A, fk_mat3 B);

/* The Frenet frame of alpha at t, as the library computes it for one point
 * (order 8, fk_diff_auto_step, fk_diff_at, fk_frenet_from_jet): with its
 * error bars. Returns 0, or -1 if alpha is not finite there or the frame
 * is degenerate. */
int fk_vframe_at(fk_alpha_fn alpha, const void *ctx, double t, fk_frenet *fr);
/* The norm bound on the error of F = [T N B] (Frobenius) from its bars. */
double fk_vframe_error(const fk_frenet *fr);

/* printf into r->justification / r->note. */
void fk_vjust(fk_vresult *r, const char *fmt, ...);
void fk_vnote(fk_vresult *r, const char *fmt, ...);

#endif
