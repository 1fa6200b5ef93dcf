/* track_table.c -- parse track tables (xyz, geodetic, NoLimits 2) into
 * columns; see frenetkit/io/track_table.h for the formats and the checks.
 *
 * One pass over the text: the header picks a schema, the rest of the text
 * is counted once for newlines (an upper bound on the rows, so every column
 * is allocated once), then each line is split and parsed in place. */
#include "frenetkit/io/track_table.h"

#include "frenetkit/io/iso8601.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_COLS = 13, FIELD_MAX = 127 };

/* A piece of the text: not NUL-terminated. */
typedef struct span {
  const char *s;
  size_t n;
} span;

/* A header layout: names[c] lists the accepted names of column c,
 * separated by '|', the first being the one messages use. */
typedef struct schema {
  fk_track_format format;
  int has_time;
  int ncols;
  const char *names[MAX_COLS];
} schema;

static const schema schemas[] = {
    {FK_TRACK_XYZ, 0, 3, {"x", "y", "z"}},
    {FK_TRACK_XYZ, 1, 4, {"t|time", "x", "y", "z"}},
    {FK_TRACK_GEODETIC, 0, 3, {"lat", "lon", "h"}},
    {FK_TRACK_GEODETIC, 1, 4, {"time|t", "lat", "lon", "h"}},
    {FK_TRACK_NL2, 0, 13, {"No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY",
                          "FrontZ", "LeftX", "LeftY", "LeftZ", "UpX", "UpY",
                          "UpZ"}},
};

static const char *expected_header(fk_track_format f) {
  switch (f) {
  case FK_TRACK_XYZ: return "x,y,z or t,x,y,z";
  case FK_TRACK_GEODETIC: return "lat,lon,h or time,lat,lon,h";
  case FK_TRACK_NL2:
    return "\"No.\" \"PosX\" \"PosY\" \"PosZ\" \"FrontX\" \"FrontY\" \"FrontZ\" "
           "\"LeftX\" \"LeftY\" \"LeftZ\" \"UpX\" \"UpY\" \"UpZ\" "
           "(tab-separated)";
  case FK_TRACK_AUTO: break;
  }
  return "x,y,z or t,x,y,z (xyz), lat,lon,h or time,lat,lon,h (geodetic), or "
         "\"No.\" \"PosX\" ... \"UpZ\" (nl2, NoLimits 2's track spline)";
}

/* ---- messages ------------------------------------------------------------ */

typedef struct parser {
  const char *name;
  char *err;
  size_t errlen;
} parser;

/* "NAME:LINE: message" (line <= 0: "NAME: message") into the error buffer. */
static void fail(const parser *ps, long line, const char *fmt, ...) {
  if (!ps->err || ps->errlen == 0) return;
  int k = line > 0 ? snprintf(ps->err, ps->errlen, "%s:%ld: ", ps->name, line)
                   : snprintf(ps->err, ps->errlen, "%s: ", ps->name);
  if (k < 0 || (size_t)k >= ps->errlen) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(ps->err + k, ps->errlen - (size_t)k, fmt, ap);
  va_end(ap);
}

/* ---- text pieces ---------------------------------------------------------- */

static int is_blank(char c) { return c == ' ' || c == '\t'; }

static span trim(span f) {
  while (f.n > 0 && is_blank(f.s[0])) f.s++, f.n--;
  while (f.n > 0 && (is_blank(f.s[f.n - 1]) || f.s[f.n - 1] == '\r')) f.n--;
  return f;
}

/* Trim, drop one pair of surrounding double quotes, trim again. */
static span field_text(span f) {
  f = trim(f);
  if (f.n >= 2 && f.s[0] == '"' && f.s[f.n - 1] == '"') {
    f.s++;
    f.n -= 2;
    f = trim(f);
  }
  return f;
}

static char ascii_lower(char c) {
  return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c;
}

/* Does f equal one of the '|'-separated names in alts, ignoring case? */
static int name_matches(span f, const char *alts) {
  for (const char *a = alts; *a;) {
    size_t len = strcspn(a, "|");
    if (len == f.n) {
      size_t i = 0;
      while (i < len && ascii_lower(a[i]) == ascii_lower(f.s[i])) i++;
      if (i == len) return 1;
    }
    a += len;
    if (*a == '|') a++;
  }
  return 0;
}

/* Split line at sep into at most max fields; returns the number of fields
 * the line has (which may exceed max: then only max are stored). */
static int split(span line, char sep, span *fields, int max) {
  int k = 0;
  const char *p = line.s, *end = line.s + line.n;
  for (;;) {
    const char *q = memchr(p, sep, (size_t)(end - p));
    const char *stop = q ? q : end;
    if (k < max) fields[k] = (span){p, (size_t)(stop - p)};
    k++;
    if (!q) return k;
    p = q + 1;
  }
}

/* ---- numbers ------------------------------------------------------------- */

enum { NUM_OK, NUM_EMPTY, NUM_BAD, NUM_NONFINITE, NUM_LONG };

/* A field as C's strtod reads it (correctly rounded, the "C" locale). */
static int parse_number(span f, double *v) {
  if (f.n == 0) return NUM_EMPTY;
  if (f.n > FIELD_MAX) return NUM_LONG;
  char buf[FIELD_MAX + 1], *end;
  memcpy(buf, f.s, f.n);
  buf[f.n] = '\0';
  *v = strtod(buf, &end);
  if (end != buf + f.n) return NUM_BAD;
  /* Overflow gives +-HUGE_VAL (infinite); underflow the nearest double. */
  if (!isfinite(*v)) return NUM_NONFINITE;
  return NUM_OK;
}

/* ---- the table ------------------------------------------------------------ */

/* Allocate every column the schema needs for cap rows. */
static int table_alloc(fk_track_table *t, const schema *sc, size_t cap) {
  if (cap > SIZE_MAX / sizeof(fk_vec3)) return -1;
  t->p = malloc(cap * sizeof *t->p);
  t->line = malloc(cap * sizeof *t->line);
  if (!t->p || !t->line) return -1;
  if (sc->has_time && !(t->time = malloc(cap * sizeof *t->time))) return -1;
  if (sc->format == FK_TRACK_NL2) {
    t->front = malloc(cap * sizeof *t->front);
    t->left = malloc(cap * sizeof *t->left);
    t->up = malloc(cap * sizeof *t->up);
    if (!t->front || !t->left || !t->up) return -1;
  }
  return 0;
}

/* Give back the unused tail of a column (a failure keeps the larger one). */
static void *shrink(void *a, size_t bytes) {
  void *b = bytes ? realloc(a, bytes) : NULL;
  return b ? b : a;
}

/* NoLimits 2 (y-up) to frenetkit (z-up): (x, y, z) -> (x, -z, y), the
 * rotation by +90 degrees about x (header). */
static fk_vec3 nl2_to_zup(const double *v) {
  fk_vec3 r = {v[0], -v[2], v[1]};
  return r;
}

/* How far (front, left, up) is from an orthonormal right-handed frame:
 * max of | |f| - 1 |, | |l| - 1 |, |f.l|, |f x l - u|_inf. */
static double frame_defect(const double *f, const double *l, const double *u) {
  double c[3] = {f[1] * l[2] - f[2] * l[1], f[2] * l[0] - f[0] * l[2],
                 f[0] * l[1] - f[1] * l[0]};
  double d = fabs(sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) - 1);
  d = fmax(d, fabs(sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) - 1));
  d = fmax(d, fabs(f[0] * l[0] + f[1] * l[1] + f[2] * l[2]));
  for (int k = 0; k < 3; k++) d = fmax(d, fabs(c[k] - u[k]));
  return d;
}

/* The tolerance of frame_defect: each of the six printed decimals is
 * rounded by <= 5e-7 and NoLimits 2's single-precision frame adds about
 * 3e-7 per component; a norm, dot or cross-product component then deviates
 * by at most about 2 * sqrt(3) * 8e-7 = 2.8e-6. 1e-5 leaves a factor 3.5
 * (exported rows measure <= 1e-6) and still rejects anything that is not
 * a frame (a zero or left-handed one deviates by about 1). */
#define NL2_FRAME_TOL 1e-5

/* Show at most this many bytes of a header in a message. */
enum { SHOW_MAX = 80 };

static int header_schema(const parser *ps, span hdr, long line, char *sep_out,
                         fk_track_format want, const schema **out) {
  char sep = memchr(hdr.s, ',', hdr.n) ? ',' : '\t';
  span f[MAX_COLS + 1];
  int nf = split(hdr, sep, f, MAX_COLS + 1);
  for (size_t k = 0; k < sizeof schemas / sizeof schemas[0]; k++) {
    const schema *sc = &schemas[k];
    if (sc->ncols != nf) continue;
    if (want != FK_TRACK_AUTO && want != sc->format) continue;
    int c = 0;
    while (c < nf && name_matches(field_text(f[c]), sc->names[c])) c++;
    if (c == nf) {
      *sep_out = sep;
      *out = sc;
      return 0;
    }
  }
  int shown = hdr.n > SHOW_MAX ? SHOW_MAX : (int)hdr.n;
  const char *more = hdr.n > SHOW_MAX ? "..." : "";
  if (want == FK_TRACK_AUTO)
    fail(ps, line, "cannot tell the format from the header '%.*s%s': expected %s",
         shown, hdr.s, more, expected_header(want));
  else
    fail(ps, line, "the header '%.*s%s' does not fit the %s format: expected %s",
         shown, hdr.s, more, fk_track_format_name(want), expected_header(want));
  return -1;
}

/* Split the row at *pos into fields (at most MAX_COLS kept) up to the end
 * of its line, and advance *pos past the '\n'. Returns the number of
 * fields. One byte loop: faster than memchr for fields of a few bytes. */
static int scan_row(const char **pos, const char *end, char sep, span *f) {
  const char *p = *pos;
  int nf = 0;
  for (;;) {
    const char *q = p;
    while (q < end && *q != sep && *q != '\n') q++;
    if (nf < MAX_COLS) f[nf] = (span){p, (size_t)(q - p)};
    nf++;
    if (q == end || *q == '\n') {
      *pos = q < end ? q + 1 : end;
      return nf;
    }
    p = q + 1;
  }
}

/* Parse the data row at *pos (advanced past its line) into row index i of
 * t. Returns 0 or -1 (message set). */
static int parse_row(const parser *ps, const schema *sc, span hdrf[],
                     char sep, const char **pos, const char *end, long line,
                     fk_track_table *t, size_t i) {
  span f[MAX_COLS];
  double v[MAX_COLS];
  int nf = scan_row(pos, end, sep, f);
  if (nf != sc->ncols) {
    fail(ps, line, "%d field%s, expected %d (the header's columns)", nf,
         nf == 1 ? "" : "s", sc->ncols);
    return -1;
  }
  for (int c = 0; c < nf; c++) {
    span x = field_text(f[c]);
    span h = field_text(hdrf[c]);
    int r = parse_number(x, &v[c]);
    if (r == NUM_OK) continue;
    /* The time column: a date-time if not a number. */
    int is_time = sc->has_time && c == 0;
    if (is_time && r == NUM_BAD && fk_iso8601_parse(x.s, x.n, &v[c]) == 0)
      continue;
    int shown = x.n > SHOW_MAX ? SHOW_MAX : (int)x.n;
    switch (r) {
    case NUM_EMPTY:
      fail(ps, line, "field %d (%.*s) is empty", c + 1, (int)h.n, h.s);
      break;
    case NUM_NONFINITE:
      fail(ps, line, "field %d (%.*s) '%.*s' is not finite", c + 1, (int)h.n,
           h.s, shown, x.s);
      break;
    case NUM_LONG:
      fail(ps, line, "field %d (%.*s) is longer than %d characters", c + 1,
           (int)h.n, h.s, FIELD_MAX);
      break;
    default:
      fail(ps, line, "field %d (%.*s) '%.*s' is not a number%s", c + 1,
           (int)h.n, h.s, shown, x.s,
           is_time ? " or an ISO 8601 date-time" : "");
      break;
    }
    return -1;
  }
  const double *q = v + sc->has_time;
  if (sc->format == FK_TRACK_GEODETIC && !(q[0] >= -90 && q[0] <= 90)) {
    span x = field_text(f[sc->has_time]);
    fail(ps, line, "latitude '%.*s' is outside [-90, 90]", (int)x.n, x.s);
    return -1;
  }
  fk_vec3 p;
  if (sc->format == FK_TRACK_NL2) {
    const double *fr = v + 4, *le = v + 7, *up = v + 10;
    double d = frame_defect(fr, le, up);
    if (!(d <= NL2_FRAME_TOL)) {
      fail(ps, line, "front, left, up are not an orthonormal right-handed "
           "frame: defect %.3g > %g (|front| = |left| = 1, front . left = 0, "
           "front x left = up)", d, NL2_FRAME_TOL);
      return -1;
    }
    p = nl2_to_zup(v + 1);
    t->front[i] = nl2_to_zup(fr);
    t->left[i] = nl2_to_zup(le);
    t->up[i] = nl2_to_zup(up);
  } else {
    p = (fk_vec3){q[0], q[1], q[2]};
  }
  t->p[i] = p;
  if (sc->has_time) t->time[i] = v[0];
  t->line[i] = line;
  return 0;
}

/* The next line of [*pos, end): returns it (without '\n') and advances. */
static span next_line(const char **pos, const char *end) {
  const char *s = *pos;
  const char *nl = memchr(s, '\n', (size_t)(end - s));
  const char *stop = nl ? nl : end;
  *pos = nl ? nl + 1 : end;
  return (span){s, (size_t)(stop - s)};
}

/* Blank, or a comment? */
static int skipped(span line) {
  span t = trim(line);
  return t.n == 0 || t.s[0] == '#';
}

static size_t count_newlines(const char *s, const char *end) {
  size_t k = 0;
  while (s < end && (s = memchr(s, '\n', (size_t)(end - s))) != NULL) k++, s++;
  return k;
}

fk_status fk_track_table_parse(const char *text, size_t len, const char *name,
                               fk_track_format f, size_t min_points,
                               fk_track_table *out, char *err, size_t errlen) {
  parser ps = {name ? name : "(input)", err, errlen};
  if (err && errlen) err[0] = '\0';
  if (!out) {
    fail(&ps, 0, "no table to fill (out is NULL)");
    return FK_EINVAL;
  }
  memset(out, 0, sizeof *out);
  if ((!text && len > 0) || (int)f < FK_TRACK_AUTO || (int)f > FK_TRACK_NL2) {
    fail(&ps, 0, "invalid argument (text NULL or unknown format %d)", (int)f);
    return FK_EINVAL;
  }
  if (min_points == 0) min_points = 1;
  const char *pos = text ? text : "", *end = pos + len;
  if (len >= 3 && memcmp(pos, "\xEF\xBB\xBF", 3) == 0) pos += 3;

  long line = 0;
  span hdr = {NULL, 0};
  while (pos < end) {
    span l = next_line(&pos, end);
    line++;
    if (!skipped(l)) {
      hdr = trim(l);
      break;
    }
  }
  if (!hdr.s) {
    fail(&ps, 0, "empty file: no header (expected %s)", expected_header(f));
    return FK_EINVAL;
  }
  const schema *sc;
  char sep;
  if (header_schema(&ps, hdr, line, &sep, f, &sc) != 0) return FK_EINVAL;
  span hdrf[MAX_COLS];
  split(hdr, sep, hdrf, MAX_COLS);

  fk_track_table t = {0};
  t.format = sc->format;
  t.has_time = sc->has_time;
  size_t cap = count_newlines(pos, end) + 1;
  if (table_alloc(&t, sc, cap) != 0) {
    fk_track_table_free(&t);
    fail(&ps, 0, "out of memory for %zu rows", cap);
    return FK_ENOMEM;
  }
  size_t n = 0;
  while (pos < end) {
    line++;
    /* Blank or comment: skip the line (a '\r' before '\n' is blank). */
    const char *s = pos;
    while (s < end && (is_blank(*s) || *s == '\r')) s++;
    if (s == end || *s == '\n' || *s == '#') {
      const char *nl = memchr(s, '\n', (size_t)(end - s));
      pos = nl ? nl + 1 : end;
      continue;
    }
    if (parse_row(&ps, sc, hdrf, sep, &pos, end, line, &t, n) != 0) {
      fk_track_table_free(&t);
      return FK_EINVAL;
    }
    n++;
  }
  if (n < min_points) {
    fail(&ps, 0, "%zu point%s found, at least %zu needed", n, n == 1 ? "" : "s",
         min_points);
    fk_track_table_free(&t);
    return FK_EINVAL;
  }
  t.n = n;
  t.p = shrink(t.p, n * sizeof *t.p);
  t.line = shrink(t.line, n * sizeof *t.line);
  if (t.time) t.time = shrink(t.time, n * sizeof *t.time);
  if (t.front) {
    t.front = shrink(t.front, n * sizeof *t.front);
    t.left = shrink(t.left, n * sizeof *t.left);
    t.up = shrink(t.up, n * sizeof *t.up);
  }
  *out = t;
  return FK_OK;
}
