/* expr_curve.c -- curves from formulas, parsed and evaluated by muparser
 * through its C API. See frenetkit/expr/expr_curve.h. */
#include "frenetkit/expr/expr_curve.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

#include <muParserDLL.h>

#define ERR_MAX 1024
#define CURVE_NAME_MAX 64

static const char *const component[3] = {"x", "y", "z"};

/* One parser set: a handle per component, bound to its own t and to the
 * curve's parameters. Owned by the curve (all_next), free when in free_next's
 * list. */
typedef struct slot {
  struct slot *all_next, *free_next;
  muParserHandle_t h[3];
  double t;
} slot;

struct fk_expr_curve {
  int nparams;
  char pname[FK_CURVE_MAX_PARAMS][FK_EXPR_NAME_MAX];
  char *pdoc[FK_CURVE_MAX_PARAMS];
  double pval[FK_CURVE_MAX_PARAMS]; /* the muparser variables */
  char *expr[3];                    /* NULL: not set */
  char name[CURVE_NAME_MAX];
  char *user_summary, *summary;
  double t0, t1;
  fk_periodicity kind;
  double period;
  mtx_t lock; /* guards all, free */
  slot *all, *free;
  char err[ERR_MAX];
};

/* ---- the lock around libmuparser's static message buffer ----------------- */

/* mupGetErrorMsg and mupGetErrorToken return a buffer static to libmuparser
 * (seen with 2.3.3: a second call overwrites the first's string), and
 * creating parsers is kept out of parallel reach too: one lock, used
 * outside the evaluation path only. */
static mtx_t g_mup_lock;
static once_flag g_mup_once = ONCE_FLAG_INIT;
static int g_mup_lock_ok;
static void mup_lock_init(void) { g_mup_lock_ok = mtx_init(&g_mup_lock, mtx_plain) == thrd_success; }
static void mup_lock(void) {
  call_once(&g_mup_once, mup_lock_init);
  if (g_mup_lock_ok) mtx_lock(&g_mup_lock);
}
static void mup_unlock(void) {
  if (g_mup_lock_ok) mtx_unlock(&g_mup_lock);
}

/* ---- small helpers --------------------------------------------------------- */

static void set_err(fk_expr_curve *c, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->err, sizeof c->err, fmt, ap);
  va_end(ap);
}

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

static int is_ident(const char *s) {
  if (!(isalpha((unsigned char)s[0]) || s[0] == '_')) return 0;
  for (const char *p = s + 1; *p; p++)
    if (!(isalnum((unsigned char)*p) || *p == '_')) return 0;
  return 1;
}

static int is_blank(const char *s) {
  for (; *s; s++)
    if (!isspace((unsigned char)*s)) return 0;
  return 1;
}

static fk_vec3 nan_vec(void) { return (fk_vec3){NAN, NAN, NAN}; }

/* Where a formula came from, for "LABEL:COL:" or "FILE:LINE:COL:". */
typedef struct where {
  const char *file; /* NULL: the command line / API */
  const char *label;
  long line, col0; /* file line; 1-based column of the formula's first byte */
} where;

/* A parse error: pos is muparser's 0-based offset in the formula (-1: none). */
typedef struct perr {
  long pos;
  char msg[256];
} perr;

static void report(fk_expr_curve *c, const where *w, const char *formula, const perr *e) {
  long len = (long)strlen(formula);
  long pos = e->pos < 0 ? -1 : (e->pos > len ? len : e->pos);
  if (w->file && pos >= 0)
    set_err(c, "%s:%ld:%ld: %s", w->file, w->line, w->col0 + pos, e->msg);
  else if (w->file)
    set_err(c, "%s:%ld: %s", w->file, w->line, e->msg);
  else if (pos >= 0)
    set_err(c, "%s:%ld: %s", w->label, 1 + pos, e->msg);
  else
    set_err(c, "%s: %s", w->label, e->msg);
}

/* muparser's message without its " at position N" (we give a column). */
static void take_mup_error(muParserHandle_t h, perr *e) {
  mup_lock();
  int code = mupGetErrorCode(h);
  e->pos = mupGetErrorPos(h);
  char token[128];
  snprintf(token, sizeof token, "%s", mupGetErrorToken(h));
  snprintf(e->msg, sizeof e->msg, "%s", mupGetErrorMsg(h));
  mup_unlock();
  /* ecUNASSIGNABLE_TOKEN (1): an unknown identifier, if it looks like one. */
  if (code == 1 && is_ident(token)) {
    snprintf(e->msg, sizeof e->msg,
             "unknown name \"%s\" (not t, a parameter, or a muparser constant or function)",
             token);
    return;
  }
  static const char *const tails[] = {" found at position", " at expression position",
                                      " at position"};
  for (int i = 0; i < 3; i++) {
    char *p = strstr(e->msg, tails[i]);
    if (p) {
      *p = '\0';
      break;
    }
  }
  if (!e->msg[0]) snprintf(e->msg, sizeof e->msg, "syntax error (muparser code %d)", code);
}

/* Lexical checks muparser would not make: blank, assignment, a list. */
static int lexical_check(const char *f, perr *e) {
  if (is_blank(f)) {
    e->pos = -1;
    snprintf(e->msg, sizeof e->msg, "empty formula");
    return -1;
  }
  int depth = 0;
  for (long i = 0; f[i]; i++) {
    char ch = f[i];
    if (ch == '(') depth++;
    else if (ch == ')') depth--;
    else if (ch == '=' && !(i > 0 && strchr("=<>!", f[i - 1])) && f[i + 1] != '=') {
      e->pos = i;
      snprintf(e->msg, sizeof e->msg,
               "assignment is not allowed in a curve formula (compare with ==)");
      return -1;
    } else if (ch == ',' && depth == 0) {
      e->pos = i;
      snprintf(e->msg, sizeof e->msg,
               "a list of values: give one formula per component");
      return -1;
    }
  }
  return 0;
}

/* A parser with t bound to *t (if t) and the curve's parameters (if c),
 * holding formula f, parsed and evaluated once. NULL with *e on failure. */
static muParserHandle_t make_parser(const fk_expr_curve *c, double *t, const char *f, perr *e) {
  mup_lock();
  muParserHandle_t h = mupCreate(muBASETYPE_FLOAT);
  mup_unlock();
  if (!h) {
    e->pos = -1;
    snprintf(e->msg, sizeof e->msg, "out of memory");
    return NULL;
  }
  /* Debian's libmuparser 2.3.3 defines _pi as 3.141592653589 (13 digits,
   * 2*_pi off by 1.6e-12, seen in the test of helix.fkc): both constants are
   * redefined as the doubles nearest pi and e. */
  mupDefineConst(h, "_pi", FK_PI);
  mupDefineConst(h, "_e", 2.71828182845904523536028747);
  if (t) mupDefineVar(h, "t", t);
  if (c)
    for (int i = 0; i < c->nparams; i++) mupDefineVar(h, c->pname[i], (double *)&c->pval[i]);
  if (mupError(h)) { /* the names were checked by define: not expected */
    e->pos = -1;
    snprintf(e->msg, sizeof e->msg, "muparser refused a parameter name");
    mupRelease(h);
    return NULL;
  }
  mupSetExpr(h, f);
  (void)mupEval(h); /* parses; later evaluations run the byte code */
  if (mupError(h)) {
    take_mup_error(h, e);
    mupRelease(h);
    return NULL;
  }
  int n = 1;
  (void)mupEvalMulti(h, &n);
  if (mupError(h) || n != 1) { /* lexical_check catches lists first */
    e->pos = -1;
    snprintf(e->msg, sizeof e->msg, "a list of %d values: give one formula", n);
    mupRelease(h);
    return NULL;
  }
  return h;
}

static void free_slot(slot *s) {
  if (!s) return;
  for (int k = 0; k < 3; k++)
    if (s->h[k]) mupRelease(s->h[k]);
  free(s);
}

/* A parser set for formulas f; on failure NULL, *which = the component. */
static slot *make_slot(const fk_expr_curve *c, char *const f[3], int *which, perr *e) {
  slot *s = calloc(1, sizeof *s);
  if (!s) {
    *which = -1;
    e->pos = -1;
    snprintf(e->msg, sizeof e->msg, "out of memory");
    return NULL;
  }
  for (int k = 0; k < 3; k++) {
    s->t = 0;
    if (!(s->h[k] = make_parser(c, &s->t, f[k], e))) {
      *which = k;
      free_slot(s);
      return NULL;
    }
  }
  return s;
}

static void drop_slots(fk_expr_curve *c) {
  for (slot *s = c->all, *next; s; s = next) {
    next = s->all_next;
    free_slot(s);
  }
  c->all = c->free = NULL;
}

static fk_status rebuild_summary(fk_expr_curve *c) {
  free(c->summary);
  c->summary = NULL;
  if (!c->expr[0]) return FK_OK;
  const char *u = c->user_summary ? c->user_summary : "";
  size_t n = strlen(u) + strlen(c->expr[0]) + strlen(c->expr[1]) + strlen(c->expr[2]) + 32;
  if (!(c->summary = malloc(n))) return FK_ENOMEM;
  snprintf(c->summary, n, "%s%salpha(t) = (%s, %s, %s)", u, *u ? "; " : "", c->expr[0],
           c->expr[1], c->expr[2]);
  return FK_OK;
}

/* Check formulas f and, if they are good, make them c's. */
static fk_status set_formulas(fk_expr_curve *c, const char *const f[3], const where w[3]) {
  perr e;
  for (int k = 0; k < 3; k++) {
    if (!f[k]) {
      set_err(c, "%s: no formula (NULL)", component[k]);
      return FK_EINVAL;
    }
    if (lexical_check(f[k], &e)) {
      report(c, &w[k], f[k], &e);
      return FK_EINVAL;
    }
  }
  char *copy[3] = {dup_str(f[0]), dup_str(f[1]), dup_str(f[2])};
  if (!copy[0] || !copy[1] || !copy[2]) {
    for (int k = 0; k < 3; k++) free(copy[k]);
    set_err(c, "out of memory");
    return FK_ENOMEM;
  }
  int which = -1;
  slot *s = make_slot(c, copy, &which, &e);
  if (!s) {
    if (which >= 0) report(c, &w[which], f[which], &e);
    else set_err(c, "%s", e.msg);
    for (int k = 0; k < 3; k++) free(copy[k]);
    return e.pos < 0 && !strcmp(e.msg, "out of memory") ? FK_ENOMEM : FK_EINVAL;
  }
  drop_slots(c);
  for (int k = 0; k < 3; k++) {
    free(c->expr[k]);
    c->expr[k] = copy[k];
  }
  c->all = c->free = s;
  c->err[0] = '\0';
  if (rebuild_summary(c) != FK_OK) {
    set_err(c, "out of memory");
    return FK_ENOMEM;
  }
  return FK_OK;
}

/* Is name one of the installed muparser's constants or functions? Tried
 * against a parser without variables: "N" evaluates if N is a constant,
 * "N(1)" or "N(1,1)" if it is a function (muparser has none of three or
 * more arguments built in; sum/min/max take any number). */
static int is_builtin(const char *name) {
  char probe[FK_EXPR_NAME_MAX + 16];
  static const char *const forms[] = {"%s", "%s(1)", "%s(1,1)"};
  int found = 0;
  mup_lock();
  muParserHandle_t h = mupCreate(muBASETYPE_FLOAT);
  mup_unlock();
  if (!h) return 0;
  for (int i = 0; i < 3 && !found; i++) {
    snprintf(probe, sizeof probe, forms[i], name);
    mupSetExpr(h, probe);
    (void)mupEval(h);
    found = !mupError(h);
  }
  mupRelease(h);
  return found;
}

/* ---- the object ------------------------------------------------------------ */

static void reset(fk_expr_curve *c) {
  drop_slots(c);
  for (int i = 0; i < c->nparams; i++) free(c->pdoc[i]);
  for (int k = 0; k < 3; k++) free(c->expr[k]);
  free(c->user_summary);
  free(c->summary);
  mtx_t lock = c->lock;
  memset(c, 0, sizeof *c);
  c->lock = lock;
  snprintf(c->name, sizeof c->name, "expr");
  c->t0 = 0;
  c->t1 = 1;
  c->kind = FK_APERIODIC;
}

fk_expr_curve *fk_expr_curve_create(void) {
  fk_expr_curve *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  if (mtx_init(&c->lock, mtx_plain) != thrd_success) {
    free(c);
    return NULL;
  }
  reset(c);
  return c;
}

void fk_expr_curve_free(fk_expr_curve *c) {
  if (!c) return;
  reset(c);
  mtx_destroy(&c->lock);
  free(c);
}

const char *fk_expr_curve_error(const fk_expr_curve *c) { return c ? c->err : ""; }

fk_status fk_expr_curve_define(fk_expr_curve *c, const char *name, double value,
                               const char *doc) {
  if (!c) return FK_EINVAL;
  if (!name || !is_ident(name) || strlen(name) >= FK_EXPR_NAME_MAX) {
    set_err(c, "parameter name '%s' is not an identifier of at most %d characters",
            name ? name : "(null)", FK_EXPR_NAME_MAX - 1);
    return FK_EINVAL;
  }
  if (!strcmp(name, "t")) {
    set_err(c, "parameter name 't' is taken by the curve's parameter");
    return FK_EINVAL;
  }
  if (!isfinite(value)) {
    set_err(c, "parameter %s = %g is not finite", name, value);
    return FK_EINVAL;
  }
  char *d = NULL;
  if (doc && !(d = dup_str(doc))) {
    set_err(c, "out of memory");
    return FK_ENOMEM;
  }
  for (int i = 0; i < c->nparams; i++)
    if (!strcmp(c->pname[i], name)) {
      c->pval[i] = value; /* bound by address: no re-parse */
      if (d) {
        free(c->pdoc[i]);
        c->pdoc[i] = d;
      }
      return FK_OK;
    }
  if (is_builtin(name)) {
    free(d);
    set_err(c, "parameter name '%s' is a muparser constant or function", name);
    return FK_EINVAL;
  }
  if (c->nparams == FK_CURVE_MAX_PARAMS) {
    free(d);
    set_err(c, "too many parameters: at most %d", FK_CURVE_MAX_PARAMS);
    return FK_EINVAL;
  }
  int i = c->nparams++;
  snprintf(c->pname[i], sizeof c->pname[i], "%s", name);
  c->pval[i] = value;
  c->pdoc[i] = d;
  /* Existing parser sets do not know the new name, and need not: the
   * formulas they hold were checked without it. */
  return FK_OK;
}

fk_status fk_expr_curve_set(fk_expr_curve *c, const char *x, const char *y, const char *z) {
  if (!c) return FK_EINVAL;
  const char *f[3] = {x, y, z};
  where w[3];
  for (int k = 0; k < 3; k++) w[k] = (where){NULL, component[k], 0, 1};
  return set_formulas(c, f, w);
}

fk_status fk_expr_curve_set_range(fk_expr_curve *c, double t0, double t1) {
  if (!c) return FK_EINVAL;
  if (!(isfinite(t0) && isfinite(t1) && t0 < t1)) {
    set_err(c, "range %.17g:%.17g is not finite with t0 < t1", t0, t1);
    return FK_EINVAL;
  }
  c->t0 = t0;
  c->t1 = t1;
  return FK_OK;
}

fk_status fk_expr_curve_set_period(fk_expr_curve *c, fk_periodicity kind, double period) {
  if (!c) return FK_EINVAL;
  if (kind == FK_APERIODIC) {
    c->kind = kind;
    c->period = 0;
    return FK_OK;
  }
  if ((kind != FK_CURVE_PERIODIC && kind != FK_FRAME_PERIODIC) ||
      !(isfinite(period) && period > 0)) {
    set_err(c, "period %.17g is not finite and positive", period);
    return FK_EINVAL;
  }
  c->kind = kind;
  c->period = period;
  return FK_OK;
}

fk_status fk_expr_curve_set_name(fk_expr_curve *c, const char *name, const char *summary) {
  if (!c) return FK_EINVAL;
  if (!name || !*name || strlen(name) >= CURVE_NAME_MAX || strchr(name, '/')) {
    set_err(c, "curve name '%s' must be 1..%d bytes without '/' or spaces",
            name ? name : "(null)", CURVE_NAME_MAX - 1);
    return FK_EINVAL;
  }
  for (const char *p = name; *p; p++)
    if (isspace((unsigned char)*p)) {
      set_err(c, "curve name '%s' must be 1..%d bytes without '/' or spaces", name,
              CURVE_NAME_MAX - 1);
      return FK_EINVAL;
    }
  char copy[CURVE_NAME_MAX]; /* name may be c->name itself */
  snprintf(copy, sizeof copy, "%s", name);
  char *s = NULL;
  if (summary && !(s = dup_str(summary))) {
    set_err(c, "out of memory");
    return FK_ENOMEM;
  }
  memcpy(c->name, copy, sizeof c->name);
  free(c->user_summary);
  c->user_summary = s;
  if (rebuild_summary(c) != FK_OK) {
    set_err(c, "out of memory");
    return FK_ENOMEM;
  }
  return FK_OK;
}

/* ---- evaluation ------------------------------------------------------------ */

fk_vec3 fk_expr_curve_eval(double t, const void *ctx) {
  /* The pool is the object's internal mutable state; c was made non-const
   * by fk_expr_curve_create, so casting the const away is defined. */
  fk_expr_curve *c = (fk_expr_curve *)ctx;
  if (!c || !c->expr[0]) return nan_vec();
  mtx_lock(&c->lock);
  slot *s = c->free;
  if (s) c->free = s->free_next;
  mtx_unlock(&c->lock);
  if (!s) { /* every set is in use: one more for this thread */
    int which;
    perr e;
    if (!(s = make_slot(c, c->expr, &which, &e))) return nan_vec();
    mtx_lock(&c->lock);
    s->all_next = c->all;
    c->all = s;
    mtx_unlock(&c->lock);
  }
  double v[3];
  s->t = t;
  for (int k = 0; k < 3; k++) {
    v[k] = mupEval(s->h[k]);
    if (mupError(s->h[k])) v[k] = NAN; /* not expected after the check */
  }
  mtx_lock(&c->lock);
  s->free_next = c->free;
  c->free = s;
  mtx_unlock(&c->lock);
  return (fk_vec3){v[0], v[1], v[2]};
}

fk_status fk_fill_curve(const fk_expr_curve *c, fk_curve *out) {
  if (!c || !out) return FK_EINVAL;
  if (!c->expr[0]) {
    set_err((fk_expr_curve *)c, "the curve has no formulas");
    return FK_EINVAL;
  }
  memset(out, 0, sizeof *out);
  out->name = c->name;
  out->summary = c->summary;
  out->nparams = c->nparams;
  for (int i = 0; i < c->nparams; i++)
    out->params[i] = (fk_param){c->pname[i], c->pval[i], c->pdoc[i] ? c->pdoc[i] : ""};
  out->t0 = c->t0;
  out->t1 = c->t1;
  out->periodicity = c->kind;
  out->period = c->period;
  out->has_limit_frame = 0;
  out->alpha = fk_expr_curve_eval;
  return FK_OK;
}

int fk_expr_curve_nparams(const fk_expr_curve *c) { return c ? c->nparams : 0; }

void fk_expr_curve_params(const fk_expr_curve *c, double *p) {
  for (int i = 0; c && i < c->nparams; i++) p[i] = c->pval[i];
}

fk_status fk_expr_curve_set_params(fk_expr_curve *c, const double *p) {
  if (!c) return FK_EINVAL;
  for (int i = 0; i < c->nparams; i++)
    if (!isfinite(p[i])) {
      set_err(c, "parameter %s = %g is not finite", c->pname[i], p[i]);
      return FK_EINVAL;
    }
  for (int i = 0; i < c->nparams; i++) c->pval[i] = p[i];
  return FK_OK;
}

/* ---- curve files ----------------------------------------------------------- */

/* A constant expression (no t, no parameters) at column col0 of line `line`
 * of file; its value, or -1 after a message. */
static int const_value(fk_expr_curve *c, const char *file, long line, long col0,
                       const char *text, const char *what, double *v) {
  where w = {file, NULL, line, col0};
  perr e;
  if (lexical_check(text, &e)) {
    if (e.pos < 0) snprintf(e.msg, sizeof e.msg, "no value for %s", what);
    report(c, &w, text, &e);
    return -1;
  }
  muParserHandle_t h = make_parser(NULL, NULL, text, &e);
  if (!h) {
    report(c, &w, text, &e);
    return -1;
  }
  *v = mupEval(h);
  mupRelease(h);
  if (!isfinite(*v)) {
    set_err(c, "%s:%ld:%ld: %s '%s' is not finite", file, line, col0, what, text);
    return -1;
  }
  return 0;
}

/* The first ':' of s outside parentheses and not closing a "c ? a : b". */
static char *range_colon(char *s) {
  int depth = 0, pending = 0; /* a ternary inside parentheses is their own */
  for (char *p = s; *p; p++) {
    if (*p == '(') depth++;
    else if (*p == ')') depth--;
    else if (*p == '?' && depth == 0) pending++;
    else if (*p == ':' && depth == 0) {
      if (!pending) return p;
      pending--;
    }
  }
  return NULL;
}

static void rtrim(char *s) {
  size_t n = strlen(s);
  while (n && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
}

static char *skip_ws(char *s) {
  while (*s == ' ' || *s == '\t') s++;
  return s;
}

/* What load gathers before it sets anything that depends on the rest. */
typedef struct file_state {
  const char *path;
  char *formula[3];
  long fline[3], fcol[3];
  long key_line[8]; /* first line of each key below, 0: not seen */
  long param_line[FK_CURVE_MAX_PARAMS];
} file_state;

static const char *const keys[] = {"name", "summary", "x", "y", "z", "range", "period"};
enum { K_NAME, K_SUMMARY, K_X, K_Y, K_Z, K_RANGE, K_PERIOD, K_COUNT };

static int parse_param_line(fk_expr_curve *c, file_state *fs, long ln, char *line, char *p) {
  const char *path = fs->path;
  char *name = p = skip_ws(p);
  while (isalnum((unsigned char)*p) || *p == '_') p++;
  char *name_end = p;
  p = skip_ws(p);
  if (name_end == name || *p != '=') {
    set_err(c, "%s:%ld:%ld: expected 'param NAME = VALUE [DOC]'", path, ln,
            (long)(p - line) + 1);
    return -1;
  }
  *name_end = '\0';
  p = skip_ws(p + 1);
  char *value = p;
  while (*p && !isspace((unsigned char)*p)) p++;
  char *doc = *p ? skip_ws(p + 1) : p;
  *p = '\0';
  for (int i = 0; i < c->nparams; i++)
    if (!strcmp(c->pname[i], name)) {
      set_err(c, "%s:%ld: parameter '%s' defined twice (first on line %ld)", path, ln, name,
              fs->param_line[i]);
      return -1;
    }
  double v;
  if (const_value(c, path, ln, (long)(value - line) + 1, value, "the value", &v)) return -1;
  int n = c->nparams;
  fk_status st = fk_expr_curve_define(c, name, v, doc);
  if (st != FK_OK) {
    char msg[ERR_MAX];
    snprintf(msg, sizeof msg, "%s", c->err);
    set_err(c, "%s:%ld: %s", path, ln, msg);
    return -1;
  }
  if (c->nparams > n) fs->param_line[n] = ln;
  return 0;
}

static int parse_line(fk_expr_curve *c, file_state *fs, long ln, char *line) {
  const char *path = fs->path;
  char *p = skip_ws(line);
  if (!strncmp(p, "param", 5) && (p[5] == ' ' || p[5] == '\t'))
    return parse_param_line(c, fs, ln, line, p + 5);
  char *key = p;
  while (isalnum((unsigned char)*p) || *p == '_') p++;
  char *key_end = p;
  p = skip_ws(p);
  if (key_end == key || *p != ':') {
    set_err(c, "%s:%ld:%ld: expected 'KEY: VALUE' or 'param NAME = VALUE [DOC]'", path, ln,
            (long)(p - line) + 1);
    return -1;
  }
  *key_end = '\0';
  int k = 0;
  while (k < K_COUNT && strcmp(keys[k], key)) k++;
  if (k == K_COUNT) {
    set_err(c, "%s:%ld: unknown key '%s' (known: name, summary, param, x, y, z, range, "
            "period)", path, ln, key);
    return -1;
  }
  if (fs->key_line[k]) {
    set_err(c, "%s:%ld: '%s' given twice (first on line %ld)", path, ln, key,
            fs->key_line[k]);
    return -1;
  }
  fs->key_line[k] = ln;
  char *v = skip_ws(p + 1);
  long col = (long)(v - line) + 1;
  switch (k) {
    case K_NAME:
    case K_SUMMARY: {
      if (k == K_SUMMARY) return fk_expr_curve_set_name(c, c->name, v) == FK_OK ? 0 : -1;
      char *summary = c->user_summary ? dup_str(c->user_summary) : NULL;
      fk_status st = fk_expr_curve_set_name(c, v, summary);
      free(summary);
      if (st != FK_OK) {
        char msg[ERR_MAX];
        snprintf(msg, sizeof msg, "%s", c->err);
        set_err(c, "%s:%ld:%ld: %s", path, ln, col, msg);
        return -1;
      }
      return 0;
    }
    case K_X:
    case K_Y:
    case K_Z:
      fs->formula[k - K_X] = v;
      fs->fline[k - K_X] = ln;
      fs->fcol[k - K_X] = col;
      return 0;
    case K_RANGE: {
      char *colon = range_colon(v);
      if (!colon) {
        set_err(c, "%s:%ld:%ld: expected 'range: T0 : T1'", path, ln, col);
        return -1;
      }
      *colon = '\0';
      char *b = skip_ws(colon + 1);
      rtrim(v);
      double t0, t1;
      if (const_value(c, path, ln, col, v, "T0", &t0) ||
          const_value(c, path, ln, (long)(b - line) + 1, b, "T1", &t1))
        return -1;
      if (!(t0 < t1)) {
        set_err(c, "%s:%ld: range %.17g : %.17g needs T0 < T1", path, ln, t0, t1);
        return -1;
      }
      c->t0 = t0;
      c->t1 = t1;
      return 0;
    }
    case K_PERIOD: {
      fk_periodicity kind = FK_CURVE_PERIODIC;
      size_t n = strlen(v);
      /* An optional last word: curve (the default) or frame. */
      if (n > 5 && (!strcmp(v + n - 5, "curve") || !strcmp(v + n - 5, "frame")) &&
          isspace((unsigned char)v[n - 6])) {
        if (v[n - 5] == 'f') kind = FK_FRAME_PERIODIC;
        v[n - 5] = '\0';
        rtrim(v);
      }
      double period;
      if (const_value(c, path, ln, col, v, "the period", &period)) return -1;
      if (!(period > 0)) {
        set_err(c, "%s:%ld:%ld: the period %.17g is not positive", path, ln, col, period);
        return -1;
      }
      c->kind = kind;
      c->period = period;
      return 0;
    }
  }
  return -1;
}

static char *read_file(fk_expr_curve *c, const char *path) {
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    set_err(c, "%s: cannot open", path);
    return NULL;
  }
  char *buf = malloc((size_t)FK_EXPR_FILE_MAX + 1);
  size_t n = buf ? fread(buf, 1, (size_t)FK_EXPR_FILE_MAX + 1, fp) : 0;
  int bad = !buf || ferror(fp);
  fclose(fp);
  if (bad) {
    set_err(c, buf ? "%s: read error" : "%s: out of memory", path);
    free(buf);
    return NULL;
  }
  if (n > (size_t)FK_EXPR_FILE_MAX) {
    set_err(c, "%s: longer than %ld bytes: not a curve file", path, FK_EXPR_FILE_MAX);
    free(buf);
    return NULL;
  }
  if (memchr(buf, '\0', n)) {
    set_err(c, "%s: contains a NUL byte: not a text file", path);
    free(buf);
    return NULL;
  }
  buf[n] = '\0';
  return buf;
}

fk_status fk_expr_curve_load(fk_expr_curve *c, const char *path) {
  if (!c) return FK_EINVAL;
  reset(c);
  if (!path) {
    set_err(c, "no file name");
    return FK_EINVAL;
  }
  /* Default name: the file's base name without .fkc. */
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  char name[CURVE_NAME_MAX];
  snprintf(name, sizeof name, "%s", base);
  size_t nl = strlen(name);
  if (nl > 4 && !strcmp(name + nl - 4, ".fkc")) name[nl - 4] = '\0';
  if (fk_expr_curve_set_name(c, name, NULL) != FK_OK) snprintf(c->name, sizeof c->name, "expr");

  char *buf = read_file(c, path);
  if (!buf) return FK_EINVAL;
  file_state fs = {.path = path};
  long ln = 0;
  int bad = 0;
  for (char *line = buf, *next; line && !bad; line = next) {
    ln++;
    next = strchr(line, '\n');
    if (next) *next++ = '\0';
    char *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    rtrim(line); /* also the '\r' of "\r\n" */
    if (*skip_ws(line)) bad = parse_line(c, &fs, ln, line);
  }
  for (int k = 0; k < K_COUNT && !bad; k++)
    if ((k >= K_X && k <= K_RANGE) && !fs.key_line[k]) {
      set_err(c, "%s: missing '%s:'", path, keys[k]);
      bad = 1;
    }
  if (!bad) {
    where w[3];
    for (int k = 0; k < 3; k++) w[k] = (where){path, NULL, fs.fline[k], fs.fcol[k]};
    const char *f[3] = {fs.formula[0], fs.formula[1], fs.formula[2]};
    fk_status st = set_formulas(c, f, w);
    if (st != FK_OK) {
      char msg[ERR_MAX];
      snprintf(msg, sizeof msg, "%s", c->err);
      free(buf);
      reset(c);
      snprintf(c->err, sizeof c->err, "%s", msg);
      return st;
    }
  }
  free(buf);
  if (bad) {
    char msg[ERR_MAX];
    snprintf(msg, sizeof msg, "%s", c->err);
    reset(c);
    snprintf(c->err, sizeof c->err, "%s", msg);
    return FK_EINVAL;
  }
  return FK_OK;
}
