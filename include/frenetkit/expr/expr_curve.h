/* frenetkit/expr/expr_curve.h -- a space curve given by three formulas in t,
 * parsed and evaluated by muparser (its C API, muParserDLL.h).
 *
 *   typedef struct fk_expr_curve fk_expr_curve;          opaque
 *   fk_expr_curve *fk_expr_curve_create(void);
 *   void fk_expr_curve_free(fk_expr_curve *c);
 *   fk_status fk_expr_curve_define(fk_expr_curve *c, const char *name, double value,
 *                                  const char *doc);
 *   fk_status fk_expr_curve_set(fk_expr_curve *c, const char *x, const char *y,
 *                               const char *z);
 *   fk_status fk_expr_curve_set_range(fk_expr_curve *c, double t0, double t1);
 *   fk_status fk_expr_curve_set_period(fk_expr_curve *c, fk_periodicity kind,
 *                                      double period);
 *   fk_status fk_expr_curve_set_name(fk_expr_curve *c, const char *name,
 *                                    const char *summary);
 *   fk_status fk_expr_curve_load(fk_expr_curve *c, const char *path);
 *   const char *fk_expr_curve_error(const fk_expr_curve *c);
 *   fk_vec3 fk_expr_curve_eval(double t, const void *ctx);      an fk_alpha_fn
 *   fk_status fk_fill_curve(const fk_expr_curve *c, fk_curve *out);
 *   int fk_expr_curve_nparams(const fk_expr_curve *c);
 *   void fk_expr_curve_params(const fk_expr_curve *c, double *p);
 *   fk_status fk_expr_curve_set_params(fk_expr_curve *c, const double *p);
 *
 * Example (the circular helix of curves/space/helix.c, with c = 0.25):
 *
 *   fk_expr_curve *e = fk_expr_curve_create();
 *   fk_expr_curve_define(e, "c", 0.25, "rise per radian");
 *   if (fk_expr_curve_set(e, "cos(t)", "sin(t)", "c*t") != FK_OK)
 *     fprintf(stderr, "%s\n", fk_expr_curve_error(e));   e.g. "z:2: ..."
 *   fk_vec3 p = fk_expr_curve_eval(1.0, e);              (cos 1, sin 1, 0.25)
 *   fk_frames f;
 *   fk_frames_compute(fk_expr_curve_eval, e, 0, 2 * FK_PI, 1000, 8, &f, NULL);
 *
 * EXPRESSIONS. muparser's syntax: + - * / ^, unary minus, comparisons and
 * "c ? a : b", the functions sin cos tan asin acos atan atan2 sinh cosh tanh
 * asinh acosh atanh log2 log10 ln exp sqrt sign rint abs min max sum avg
 * (muparser's log is ln, not log10), the constants _pi and _e (redefined
 * here as the doubles nearest pi and e: libmuparser 2.3.3 has _pi =
 * 3.141592653589), numbers such as 1.5e-3. The names an
 * expression may use are t and the parameters defined so far. Refused, with a
 * message: a syntax error or unknown name (with its column), an empty
 * expression, a list "a, b" (muparser would silently take the last value),
 * and muparser's assignment "a = 1" (it would change a parameter from inside
 * alpha, from several threads at once).
 *
 * PARAMETERS are muparser variables bound to doubles inside the object: a
 * value can be changed at any time (fk_expr_curve_define on an existing name,
 * or fk_expr_curve_set_params) and takes effect at the next evaluation
 * without re-parsing. A NEW name must be defined before the expressions that
 * use it are set (fk_expr_curve_set checks every name when it is called);
 * defining a new name afterwards is allowed (a parameter no formula uses is
 * harmless). A name is a C identifier of at most FK_EXPR_NAME_MAX - 1
 * characters that is not t and not one of muparser's built-in constants or
 * functions (_pi, _e, sin, ...: each is tried against a fresh parser, so the
 * list is the installed muparser's own). At most FK_CURVE_MAX_PARAMS, so
 * that fk_fill_curve can list them all.
 *
 * ERRORS. Every function that can fail returns a status (FK_EINVAL: bad
 * input, a syntax error, a bad file; FK_ENOMEM) and leaves a one-line
 * message for fk_expr_curve_error. A syntax error in a formula is reported
 * at its place: "x:COL: message" for fk_expr_curve_set (x, y or z: which
 * formula; COL counts bytes from 1), "FILE:LINE:COL: message" for a file,
 * where muparser's error position (mupGetErrorPos, a 0-based offset in the
 * formula) is mapped to the file's line and column; a position muparser puts
 * past the end of the formula ("sin(t" is missing a parenthesis) is clamped
 * to one past its last character. Errors of the file format itself read
 * "FILE:LINE: message" (an unknown key, a duplicate key, a bad number) or
 * "FILE: message" (a missing key, an unreadable file). On failure the
 * object keeps its previous formulas (set) or is left empty (load).
 *
 * NON-FINITE VALUES. fk_expr_curve_eval returns what muparser computes:
 * sqrt(t - 1) at t < 1 is NaN, 1/t at 0 is infinite. Nothing is reported
 * here: fk_frames_compute returns FK_ENONFINITE with that t in *bad_t.
 *
 * THREADS. fk_frames_compute calls alpha from several threads at once, and
 * one muparser handle must not be evaluated by two threads. The object keeps
 * a pool of parser sets (three handles and their own t each), created on
 * demand from the stored formulas: an evaluation takes a free set from the
 * pool under a mutex (held for the take and the return only, never while
 * evaluating), so k threads use k sets and evaluate in parallel; the sets
 * live until fk_expr_curve_free or the next fk_expr_curve_set. The
 * parameters are shared, read-only during evaluation. Hence:
 * fk_expr_curve_eval may be called from any number of threads at once; the
 * functions that change the object (define, set, set_*, load) must not run
 * while it is being evaluated. Message strings of muparser live in a buffer
 * static to libmuparser, so this module reads them under a lock of its own;
 * another user of libmuparser's C API in the same program may still race
 * with it there (never on the evaluation path).
 */
#ifndef FRENETKIT_EXPR_CURVE_H
#define FRENETKIT_EXPR_CURVE_H

#include "frenetkit/curve.h"
#include "frenetkit/status.h"
#include "frenetkit/types.h"

/* Longest parameter name + 1. */
#define FK_EXPR_NAME_MAX 32
/* Longest curve file accepted, in bytes: a curve file is a dozen lines. */
#define FK_EXPR_FILE_MAX (1L << 20)

typedef struct fk_expr_curve fk_expr_curve;

/* An empty curve: no formulas (fk_expr_curve_eval gives NaN), no
 * parameters, name "expr", range [0, 1], aperiodic. NULL if out of memory. */
fk_expr_curve *fk_expr_curve_create(void);
/* Accepts NULL. */
void fk_expr_curve_free(fk_expr_curve *c);

/* Define parameter `name` with `value` (finite), or change the value (and,
 * if doc is not NULL, the doc) of an existing one. doc (may be NULL) is one
 * line for listings. FK_EINVAL: a bad name (see PARAMETERS), a value not
 * finite, more than FK_CURVE_MAX_PARAMS parameters. */
fk_status fk_expr_curve_define(fk_expr_curve *c, const char *name, double value,
                               const char *doc);

/* The three components of alpha(t) (see EXPRESSIONS). Each is parsed and
 * evaluated once at t = 0 to check it; errors "x:COL: message". */
fk_status fk_expr_curve_set(fk_expr_curve *c, const char *x, const char *y,
                            const char *z);

/* The default range [t0, t1] of fk_fill_curve: finite, t0 < t1. */
fk_status fk_expr_curve_set_range(fk_expr_curve *c, double t0, double t1);
/* kind FK_APERIODIC (period ignored, set to 0), FK_CURVE_PERIODIC or
 * FK_FRAME_PERIODIC with a finite period > 0 (curve.h). Not checked against
 * the formulas: the closure report will show it if it is wrong. */
fk_status fk_expr_curve_set_period(fk_expr_curve *c, fk_periodicity kind, double period);
/* name (non-empty, at most 63 bytes, no '/', no space) and summary (may be
 * NULL: none) for fk_fill_curve. */
fk_status fk_expr_curve_set_name(fk_expr_curve *c, const char *name, const char *summary);

/* Read a curve file (the whole object is replaced: parameters, formulas,
 * name, range, period). The format, line by line (curves/examples/README.md):
 *
 *   # a comment: '#' starts one anywhere (muparser does not use '#')
 *   name: helix               # optional; default: the file name without .fkc
 *   summary: one line         # optional
 *   param a = 1  x semi-axis  # NAME = VALUE [DOC], up to 8
 *   x: a*cos(t)               # required, one line each
 *   y: b*sin(t)
 *   z: c*t
 *   range: 0 : 2*_pi          # required: T0 : T1
 *   period: 2*_pi frame       # optional: P [curve|frame], default curve
 *
 * Keys are followed by ':' (param by a space), blank lines are ignored,
 * "\r\n" ends a line as "\n" does. VALUE, T0, T1 and P are constant
 * expressions (numbers, _pi, _e, functions; no parameters, no t); VALUE has
 * no spaces, DOC is the rest of its line. The parameters may come anywhere
 * in the file: they are defined before the formulas are parsed. An unknown
 * or repeated key, a missing colon, a bad name or value: "FILE:LINE: ...". */
fk_status fk_expr_curve_load(fk_expr_curve *c, const char *path);

/* The last error's message ("" if none); valid until the next call that
 * changes c. Never NULL (also for c == NULL). */
const char *fk_expr_curve_error(const fk_expr_curve *c);

/* alpha(t) = (x(t), y(t), z(t)): an fk_alpha_fn whose ctx is the
 * const fk_expr_curve * itself (NOT a parameter array as for the catalog's
 * curves). NaN components if the formulas are not set or a parser cannot be
 * made (out of memory). Thread-safe (see THREADS). Accuracy: muparser's,
 * which calls the C library's functions on doubles: as for the same formula
 * in C, except that muparser's x^n is pow(x, n). */
fk_vec3 fk_expr_curve_eval(double t, const void *ctx);

/* Describe c as a catalog curve: name, summary ("SUMMARY; alpha(t) = (X, Y,
 * Z)", or just the formulas), the parameters (names, current values, docs:
 * their strings point into c), default range, periodicity and period,
 * has_limit_frame = 0, alpha = fk_expr_curve_eval. The strings stay valid
 * while c lives and is not changed. The curve must then be evaluated with
 * ctx = c: out->params is informative (a listing, fk_curve_param_index to
 * validate "-p NAME=VALUE"); values parsed into an array in that order are
 * applied with fk_expr_curve_set_params. FK_EINVAL if the formulas are not
 * set. */
fk_status fk_fill_curve(const fk_expr_curve *c, fk_curve *out);

/* The number of parameters; p[0..n-1] = their current values, in the order
 * of definition (that of fk_fill_curve's params). */
int fk_expr_curve_nparams(const fk_expr_curve *c);
void fk_expr_curve_params(const fk_expr_curve *c, double *p);
/* Set every parameter's value from p[0..n-1] (same order). FK_EINVAL, and
 * nothing changed, if one is not finite. */
fk_status fk_expr_curve_set_params(fk_expr_curve *c, const double *p);

#endif
