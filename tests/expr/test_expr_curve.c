/* test_expr_curve.c -- formula curves (frenetkit/expr/expr_curve.h) against
 * closed forms written here in C, the error messages against positions
 * counted by hand, and the evaluation from two threads against the
 * sequential one.
 *
 * usage: test_expr_curve EXAMPLES_DIR SCRATCH_DIR
 * Exit status: the number of failures. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <threads.h>

#include "check.h"
#include "frenetkit/expr/expr_curve.h"
#include "frenetkit/frames.h"

static const char *examples = ".", *scratch = ".";

/* muparser calls the same libm cos/sin/sqrt as this file and rounds each
 * operation once, as C does: the values agree to an ulp or two of the
 * largest term (|alpha| <= ~10 here); 1e-14 leaves a factor ~20. */
#define TOL_SAME_LIBM 1e-14

#define CHECK_PREFIX(msg, prefix)                                          \
  do {                                                                     \
    const char *m_ = (msg), *p_ = (prefix);                                \
    if (strncmp(m_, p_, strlen(p_))) {                                     \
      fprintf(stderr, "  message '%s' does not start with '%s'\n", m_, p_); \
      fk_check_fail(__FILE__, __LINE__, "prefix " #prefix);                \
    }                                                                      \
  } while (0)
#define CHECK_HAS(msg, part)                                               \
  do {                                                                     \
    const char *m_ = (msg), *p_ = (part);                                  \
    if (!strstr(m_, p_)) {                                                 \
      fprintf(stderr, "  message '%s' does not contain '%s'\n", m_, p_);   \
      fk_check_fail(__FILE__, __LINE__, "contains " #part);                \
    }                                                                      \
  } while (0)

static void path_in(char *buf, size_t n, const char *dir, const char *file) {
  snprintf(buf, n, "%s/%s", dir, file);
}

static int write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  if (!f) return -1;
  fputs(text, f);
  return fclose(f);
}

static void check_vec(const char *file, int line, fk_vec3 got, fk_vec3 want, double tol) {
  fk_check_near(file, line, "x", got.x, want.x, tol);
  fk_check_near(file, line, "y", got.y, want.y, tol);
  fk_check_near(file, line, "z", got.z, want.z, tol);
}
#define CHECK_VEC(got, want, tol) check_vec(__FILE__, __LINE__, got, want, tol)

/* ---- values against closed forms ------------------------------------------ */

static void test_helix_closed_form(void) {
  fk_expr_curve *e = fk_expr_curve_create();
  CHECK(e);
  CHECK(fk_expr_curve_define(e, "a", 1.5, "x semi-axis") == FK_OK);
  CHECK(fk_expr_curve_define(e, "b", 0.75, NULL) == FK_OK);
  CHECK(fk_expr_curve_define(e, "c", 0.5, NULL) == FK_OK);
  CHECK(fk_expr_curve_set(e, "a*cos(t)", "b*sin(t)", "c*t") == FK_OK);
  fk_rng_seed(20240611);
  for (int i = 0; i < 2000; i++) {
    double t = i < 1000 ? -10.0 + 20.0 * i / 999.0 : fk_rng_uniform(-10, 10);
    fk_vec3 want = {1.5 * cos(t), 0.75 * sin(t), 0.5 * t};
    CHECK_VEC(fk_expr_curve_eval(t, e), want, TOL_SAME_LIBM);
  }
  /* A parameter changed after set takes effect without re-parsing. */
  CHECK(fk_expr_curve_define(e, "c", -2.0, NULL) == FK_OK);
  CHECK_NEAR(fk_expr_curve_eval(3.0, e).z, -6.0, TOL_SAME_LIBM);
  double p[3] = {2.0, 3.0, 4.0};
  CHECK(fk_expr_curve_set_params(e, p) == FK_OK);
  fk_vec3 want = {2.0 * cos(1.25), 3.0 * sin(1.25), 4.0 * 1.25};
  CHECK_VEC(fk_expr_curve_eval(1.25, e), want, TOL_SAME_LIBM);
  double q[3] = {0};
  CHECK(fk_expr_curve_nparams(e) == 3);
  fk_expr_curve_params(e, q);
  CHECK(q[0] == 2.0 && q[1] == 3.0 && q[2] == 4.0);
  double bad[3] = {1.0, NAN, 1.0};
  CHECK(fk_expr_curve_set_params(e, bad) == FK_EINVAL);
  CHECK(fk_expr_curve_eval(1.25, e).y == want.y); /* unchanged */

  fk_curve cv;
  CHECK(fk_fill_curve(e, &cv) == FK_OK);
  CHECK(cv.alpha == fk_expr_curve_eval);
  CHECK(cv.nparams == 3 && !strcmp(cv.params[0].name, "a") && cv.params[0].value == 2.0);
  CHECK(!strcmp(cv.params[0].doc, "x semi-axis") && !strcmp(cv.params[1].doc, ""));
  CHECK(fk_curve_param_index(&cv, "c") == 2);
  CHECK(!strcmp(cv.name, "expr"));
  CHECK_HAS(cv.summary, "alpha(t) = (a*cos(t), b*sin(t), c*t)");
  fk_expr_curve_free(e);
  fk_expr_curve_free(NULL);
}

static void test_example_files(void) {
  char path[4096];
  fk_expr_curve *e = fk_expr_curve_create();
  fk_curve cv;

  path_in(path, sizeof path, examples, "helix.fkc");
  CHECK(fk_expr_curve_load(e, path) == FK_OK);
  if (fk_expr_curve_error(e)[0]) fprintf(stderr, "  %s\n", fk_expr_curve_error(e));
  CHECK(fk_fill_curve(e, &cv) == FK_OK);
  CHECK(!strcmp(cv.name, "helix_expr"));
  CHECK(cv.nparams == 3 && cv.params[2].value == 0.5);
  CHECK(!strcmp(cv.params[2].doc, "rise per radian"));
  CHECK(cv.t0 == 0.0);
  /* 2*_pi is exact: _pi is the double nearest pi (libmuparser 2.3.3's own
   * _pi, 3.141592653589, would miss by 1.6e-12: regression test). */
  CHECK_NEAR(cv.t1, 2 * FK_PI, 0);
  CHECK(cv.periodicity == FK_FRAME_PERIODIC);
  CHECK_NEAR(cv.period, 2 * FK_PI, 0);
  for (int i = 0; i <= 100; i++) {
    double t = -7.0 + 0.14 * i;
    CHECK_VEC(fk_expr_curve_eval(t, e), ((fk_vec3){cos(t), sin(t), 0.5 * t}), TOL_SAME_LIBM);
  }
  /* The frames of the file's helix: curvature a / (a^2 + c^2) = 0.8 and
   * torsion c / (a^2 + c^2) = 0.4 (a = 1, c = 0.5), to their error bars. */
  fk_frames f;
  double bad_t = 0;
  CHECK(fk_frames_compute(fk_expr_curve_eval, e, cv.t0, cv.t1, 1000, 8, &f, &bad_t) == FK_OK);
  for (size_t i = 0; i < f.n; i += 97) {
    CHECK_NEAR(f.curvature[i], 0.8, 1e-9);
    CHECK_NEAR(f.torsion[i], 0.4, 1e-8);
  }
  fk_frames_free(&f);

  path_in(path, sizeof path, examples, "trefoil.fkc");
  CHECK(fk_expr_curve_load(e, path) == FK_OK);
  CHECK(fk_fill_curve(e, &cv) == FK_OK);
  CHECK(!strcmp(cv.name, "trefoil") && cv.nparams == 0);
  CHECK(cv.periodicity == FK_CURVE_PERIODIC);
  for (int i = 0; i <= 100; i++) {
    double t = 0.07 * i;
    fk_vec3 want = {sin(t) + 2 * sin(2 * t), cos(t) - 2 * cos(2 * t), -sin(3 * t)};
    CHECK_VEC(fk_expr_curve_eval(t, e), want, TOL_SAME_LIBM);
  }

  path_in(path, sizeof path, examples, "viviani.fkc");
  CHECK(fk_expr_curve_load(e, path) == FK_OK);
  CHECK(fk_fill_curve(e, &cv) == FK_OK);
  CHECK(cv.nparams == 1 && cv.periodicity == FK_CURVE_PERIODIC);
  CHECK_NEAR(cv.t1, 4 * FK_PI, 0);
  CHECK(fk_expr_curve_define(e, "a", 2.0, NULL) == FK_OK);
  for (int i = 0; i <= 100; i++) {
    double t = 0.13 * i;
    fk_vec3 want = {2.0 * (1 + cos(t)), 2.0 * sin(t), 2 * 2.0 * sin(t / 2)};
    CHECK_VEC(fk_expr_curve_eval(t, e), want, TOL_SAME_LIBM);
  }
  fk_expr_curve_free(e);
}

/* ---- error messages --------------------------------------------------------- */

static void test_file_errors(void) {
  char path[4096];
  fk_expr_curve *e = fk_expr_curve_create();
  path_in(path, sizeof path, scratch, "syntax.fkc");
  // Line 3 is "z:  t*/2": z at column 1, ':' 2, spaces 3 and 4, t 5,
  // '*' 6, and the unexpected '/' at column 7.
  CHECK(!write_file(path, "x: cos(t)\n"
                          "y: sin(t)   # a comment\n"
                          "z:  t*/2\n"
                          "range: 0 : 1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  char want[4200];
  snprintf(want, sizeof want, "%s:3:7: ", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK_HAS(fk_expr_curve_error(e), "Unexpected operator \"/\"");
  CHECK(fk_fill_curve(e, &(fk_curve){0}) == FK_EINVAL); /* left empty */
  CHECK(isnan(fk_expr_curve_eval(0.0, e).x));

  /* The same with "\r\n" line ends and the error in a parameter's use: an
   * unknown name "d" at line 2, column 6 ("y: 1+d"). */
  CHECK(!write_file(path, "x: t\r\ny: 1+d\r\nz: 0\r\nrange: 0:1\r\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:2:6: unknown name \"d\"", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);

  /* A missing parenthesis: muparser puts it past the end, reported one past
   * the last character ("x: sin(t" has t at column 8). */
  CHECK(!write_file(path, "x: sin(t\ny: 0\nz: 0\nrange: 0:1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:1:9: ", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);

  /* An unknown key, with its line. */
  CHECK(!write_file(path, "# curve\n\nx: t\ncolour: red\ny: 0\nz: 0\nrange: 0:1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:4: unknown key 'colour'", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);

  /* A repeated key, a repeated parameter, a missing key, no colon. */
  CHECK(!write_file(path, "x: t\ny: 0\nx: 1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:3: 'x' given twice (first on line 1)", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK(!write_file(path, "param a = 1\nparam a = 2\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:2: parameter 'a' defined twice (first on line 1)", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK(!write_file(path, "x: t\ny: 0\nrange: 0:1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s: missing 'z:'", path);
  CHECK(!strcmp(fk_expr_curve_error(e), want));
  CHECK(!write_file(path, "x t\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:1:3: expected 'KEY: VALUE'", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);

  /* Range and values: constant expressions, with columns; T0 < T1. */
  CHECK(!write_file(path, "x: t\ny: 0\nz: 0\nrange: 1 : 2*t\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:4:14: unknown name \"t\"", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK(!write_file(path, "x: t\ny: 0\nz: 0\nrange: 2 : 1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:4: range 2 : 1 needs T0 < T1", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK(!write_file(path, "param sin = 1\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s:1: parameter name 'sin' is a muparser", path);
  CHECK_PREFIX(fk_expr_curve_error(e), want);
  CHECK(!write_file(path, "param a = 1/0\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  CHECK_HAS(fk_expr_curve_error(e), "is not finite");

  /* The parameters may follow the formulas; a ternary inside the range. */
  CHECK(!write_file(path, "x: k*t\ny: 0\nz: 0\nrange: (1 > 0 ? -1 : 1) : 3\n"
                          "param k = 3 slope\nperiod: 2 frame\n"));
  CHECK(fk_expr_curve_load(e, path) == FK_OK);
  fk_curve cv = {.name = "", .summary = "", .params = {{"", 0, ""}}};
  CHECK(fk_fill_curve(e, &cv) == FK_OK);
  CHECK(cv.t0 == -1.0 && cv.t1 == 3.0 && cv.period == 2.0);
  CHECK(cv.periodicity == FK_FRAME_PERIODIC);
  CHECK(!strcmp(cv.name, "syntax")); /* the file's base name */
  CHECK(!strcmp(cv.params[0].doc, "slope"));
  CHECK(fk_expr_curve_eval(2.0, e).x == 6.0);

  path_in(path, sizeof path, scratch, "does-not-exist.fkc");
  CHECK(fk_expr_curve_load(e, path) == FK_EINVAL);
  snprintf(want, sizeof want, "%s: cannot open", path);
  CHECK(!strcmp(fk_expr_curve_error(e), want));
  fk_expr_curve_free(e);
}

static void test_formula_errors(void) {
  fk_expr_curve *e = fk_expr_curve_create();
  CHECK(fk_expr_curve_set(e, "t", "t**2", "0") == FK_EINVAL);
  CHECK_PREFIX(fk_expr_curve_error(e), "y:3: Unexpected operator \"*\"");
  CHECK(fk_expr_curve_set(e, "cos(t)", "sin(t)", "b*t") == FK_EINVAL);
  CHECK_PREFIX(fk_expr_curve_error(e), "z:1: unknown name \"b\"");
  CHECK(fk_expr_curve_set(e, "t", "a = 2", "0") == FK_EINVAL);
  CHECK_PREFIX(fk_expr_curve_error(e), "y:3: assignment");
  CHECK(fk_expr_curve_set(e, "t", "0", "t += 1") == FK_EINVAL);
  CHECK_PREFIX(fk_expr_curve_error(e), "z:4: assignment");
  CHECK(fk_expr_curve_set(e, "1, t", "0", "0") == FK_EINVAL);
  CHECK_PREFIX(fk_expr_curve_error(e), "x:2: a list");
  CHECK(fk_expr_curve_set(e, "t", "  ", "0") == FK_EINVAL);
  CHECK(!strcmp(fk_expr_curve_error(e), "y: empty formula"));
  CHECK(fk_expr_curve_set(e, "t", "0", NULL) == FK_EINVAL);
  /* Comparisons are not assignments; max takes several arguments. */
  CHECK(fk_expr_curve_set(e, "t >= 1 ? 1 : 0", "t != 2", "max(t, 0, 1)") == FK_OK);
  CHECK(fk_expr_curve_error(e)[0] == '\0');
  fk_vec3 v = fk_expr_curve_eval(2.0, e);
  CHECK(v.x == 1.0 && v.y == 0.0 && v.z == 2.0);
  /* A failed set keeps the previous formulas. */
  CHECK(fk_expr_curve_set(e, "(", "0", "0") == FK_EINVAL);
  CHECK(fk_expr_curve_eval(0.5, e).z == 1.0);

  /* Parameter names. */
  CHECK(fk_expr_curve_define(e, "t", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "_pi", 1, NULL) == FK_EINVAL);
  CHECK_HAS(fk_expr_curve_error(e), "muparser constant or function");
  CHECK(fk_expr_curve_define(e, "sqrt", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "atan2", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "9a", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "a-b", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "", 1, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "a", INFINITY, NULL) == FK_EINVAL);
  CHECK(fk_expr_curve_define(e, "abcdefghijabcdefghijabcdefghijabc", 1, NULL) == FK_EINVAL);
  char name[8];
  for (int i = 0; i < FK_CURVE_MAX_PARAMS; i++) {
    snprintf(name, sizeof name, "p%d", i);
    CHECK(fk_expr_curve_define(e, name, i, NULL) == FK_OK);
  }
  CHECK(fk_expr_curve_define(e, "p99", 1, NULL) == FK_EINVAL);
  CHECK_HAS(fk_expr_curve_error(e), "too many parameters");
  CHECK(fk_expr_curve_define(e, "p3", 30, NULL) == FK_OK); /* existing: a new value */
  CHECK(fk_expr_curve_set(e, "p3*t", "p7", "_pi") == FK_OK);
  v = fk_expr_curve_eval(2.0, e);
  CHECK(v.x == 60.0 && v.y == 7.0 && v.z == FK_PI);
  CHECK(!strcmp(fk_expr_curve_error(NULL), ""));
  fk_expr_curve_free(e);
}

/* ---- non-finite values -------------------------------------------------------- */

static void test_nonfinite(void) {
  fk_expr_curve *e = fk_expr_curve_create();
  CHECK(fk_expr_curve_set(e, "sqrt(t-1)", "t", "t*t") == FK_OK);
  CHECK(isnan(fk_expr_curve_eval(0.5, e).x));
  CHECK_NEAR(fk_expr_curve_eval(1.25, e).x, 0.5, 0);
  fk_frames f;
  double bad_t = -1;
  fk_status st = fk_frames_compute(fk_expr_curve_eval, e, 0.0, 2.0, 101, 8, &f, &bad_t);
  CHECK(st == FK_ENONFINITE);
  CHECK(bad_t >= 0.0 && bad_t < 1.0);
  if (st == FK_OK || st == FK_EDEGENERATE) fk_frames_free(&f);
  CHECK(fk_expr_curve_set(e, "1/t", "0", "0") == FK_OK);
  CHECK(isinf(fk_expr_curve_eval(0.0, e).x));
  fk_expr_curve_free(e);
}

/* ---- two threads -------------------------------------------------------------- */

#define NT 20000
typedef struct job {
  const fk_expr_curve *e;
  size_t i0, i1;
  fk_vec3 *out;
} job;

static double job_t(size_t i) { return -50.0 + 100.0 * (double)i / (NT - 1); }

static int run_job(void *arg) {
  job *j = arg;
  for (size_t i = j->i0; i < j->i1; i++) j->out[i] = fk_expr_curve_eval(job_t(i), j->e);
  return 0;
}

static fk_vec3 seq[NT], par[NT], par2[NT];

static void test_threads(void) {
  fk_expr_curve *e = fk_expr_curve_create();
  CHECK(fk_expr_curve_define(e, "r", 2.5, NULL) == FK_OK);
  CHECK(fk_expr_curve_set(e, "r*(sin(t) + 2*sin(2*t))", "cos(t) - 2*cos(2*t)",
                          "-sin(3*t) + t/r") == FK_OK);
  for (size_t i = 0; i < NT; i++) seq[i] = fk_expr_curve_eval(job_t(i), e);
  /* Two threads over interleaved halves, twice over the whole range. */
  job a = {e, 0, NT / 2, par}, b = {e, NT / 2, NT, par};
  job c = {e, 0, NT, par2};
  thrd_t ta, tb, tc;
  CHECK(thrd_create(&ta, run_job, &a) == thrd_success);
  CHECK(thrd_create(&tb, run_job, &b) == thrd_success);
  CHECK(thrd_create(&tc, run_job, &c) == thrd_success);
  thrd_join(ta, NULL);
  thrd_join(tb, NULL);
  thrd_join(tc, NULL);
  int mismatches = 0;
  for (size_t i = 0; i < NT; i++)
    mismatches += memcmp(&seq[i], &par[i], sizeof seq[i]) != 0 ||
                  memcmp(&seq[i], &par2[i], sizeof seq[i]) != 0;
  CHECK(mismatches == 0);
  /* And a value against the closed form. */
  double t = job_t(1234);
  CHECK_NEAR(par[1234].z, -sin(3 * t) + t / 2.5, TOL_SAME_LIBM * 5);

  /* The frames layer itself with 2 threads (100000 samples is more than
   * two chunks of 20000): the same curvature as a catalog-style C helix. */
  fk_expr_curve *h = fk_expr_curve_create();
  CHECK(fk_expr_curve_set(h, "cos(t)", "sin(t)", "0.5*t") == FK_OK);
  fk_frames f;
  CHECK(fk_frames_compute(fk_expr_curve_eval, h, 0, 2 * FK_PI, 100000, 8, &f, NULL) == FK_OK);
  double kmax = 0;
  for (size_t i = 0; i < f.n; i++) kmax = fmax(kmax, fabs(f.curvature[i] - 0.8));
  CHECK(kmax < 1e-8);
  fk_frames_free(&f);
  fk_expr_curve_free(h);
  fk_expr_curve_free(e);
}

int main(int argc, char **argv) {
  if (argc > 1) examples = argv[1];
  if (argc > 2) scratch = argv[2];
  test_helix_closed_form();
  test_example_files();
  test_file_errors();
  test_formula_errors();
  test_nonfinite();
  test_threads();
  return fk_check_failures();
}
