/* gpx.c -- GPX 1.0 / 1.1 tracks and routes through expat, streamed; see
 * frenetkit/io/gpx.h for what is read, the limits and the messages.
 *
 * expat calls back for each start tag, end tag and piece of text. The
 * reader keeps a stack of what each open element is (only the first
 * DEPTH_MAX levels: a GPX element of interest is never deeper than
 * gpx/trk/trkseg/trkpt/ele), collects the text of ele, time and name until
 * their end tag (expat hands text over in pieces: at chunk ends, newlines,
 * entity references), and appends each point at its end tag to the open
 * segment's columns, which grow by doubling. */
#include "frenetkit/io/gpx.h"

#include <errno.h>
#include <expat.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/io/iso8601.h"

enum {
  CHUNK = 1 << 16,     /* bytes per XML_Parse call */
  DEPTH_MAX = 8,       /* levels whose kind is kept (5 are needed) */
  DEPTH_LIMIT = 1000,  /* deeper nesting is refused: expat keeps every
                          open tag, so an endless <a><a>... would grow
                          without bound; GPX with extensions nests ~8 */
  TEXT_MAX = 256,      /* bytes of an ele or time: the longest ISO 8601
                          time with a plausible fraction is ~40 */
  NAME_MAX_LEN = 4096, /* bytes of a trk's or rte's name */
  SHOW_MAX = 80        /* bytes of a bad value shown in a message */
};
/* The longest single token (a start tag, a comment) expat is allowed to
 * hold: it keeps an incomplete token in memory and rescans it from its
 * start for every chunk, so an endless one would cost unbounded memory and
 * quadratic time. A real GPX tag is well under 1 KiB. */
#define TOKEN_MAX ((XML_Index)1 << 20)

/* expat's separator between a namespace URI and a local name
 * (XML_ParserCreateNS). U+0001 cannot occur in XML 1.0 text at all. */
#define NS_SEP '\x01'

static const char GPX10[] = "http://www.topografix.com/GPX/1/0";
static const char GPX11[] = "http://www.topografix.com/GPX/1/1";

/* What an open element is. Anything but K_OTHER is in the root's
 * namespace, at its place in the GPX tree. */
enum kind { K_OTHER, K_GPX, K_TRK, K_RTE, K_SEG, K_PT, K_ELE, K_TIME, K_NAME };

typedef struct reader {
  XML_Parser xp;
  const char *name;
  char *err;
  size_t errlen;
  fk_status st;        /* set by fail() and fail_nomem() */
  int failed;
  size_t max_points;
  XML_Index progress;  /* end of the last event expat reported (bytes) */
  XML_Index fed;       /* bytes handed to expat */

  fk_gpx g;
  size_t segcap;       /* capacity of g.seg */
  size_t cap;          /* capacity of the open segment's columns */
  int seg_open;        /* g.seg[g.nseg - 1] is being filled */

  const char *ns;      /* the root's namespace URI, "" for none */
  size_t nslen;
  int depth;
  unsigned char stack[DEPTH_MAX];

  size_t ntrk, nrte, nwpt;
  size_t part;         /* trksegs seen in the open trk */
  size_t first_seg;    /* the open trk's (rte's) first segment */
  char *cur_name;      /* the open trk's (rte's) name, or NULL */

  const char *pt_tag;  /* "trkpt" or "rtept", for messages */
  double lat, lon, ele, time;
  int has_ele, has_time;
  long pt_line;

  unsigned char first[3]; /* the input's first bytes: a byte order mark? */
  size_t nfirst;

  char text[NAME_MAX_LEN + 1]; /* the open ele, time or name */
  size_t tlen;
  long tline, tcol;    /* its start tag */
} reader;

/* ---- messages -------------------------------------------------------- */

/* "NAME:LINE:COLUMN: ..." (line <= 0: "NAME: ...") into the error buffer,
 * status FK_EINVAL, and expat stopped. Only the first failure counts. */
static void fail(reader *r, long line, long col, const char *fmt, ...) {
  if (r->failed) return;
  r->failed = 1;
  r->st = FK_EINVAL;
  if (r->xp) XML_StopParser(r->xp, XML_FALSE);
  if (!r->err || r->errlen == 0) return;
  int k = line > 0 ? snprintf(r->err, r->errlen, "%s:%ld:%ld: ", r->name,
                              line, col)
                   : snprintf(r->err, r->errlen, "%s: ", r->name);
  if (k < 0 || (size_t)k >= r->errlen) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->err + k, r->errlen - (size_t)k, fmt, ap);
  va_end(ap);
}

static void fail_nomem(reader *r, const char *what) {
  if (r->failed) return;
  r->failed = 1;
  r->st = FK_ENOMEM;
  if (r->xp) XML_StopParser(r->xp, XML_FALSE);
  if (r->err && r->errlen)
    snprintf(r->err, r->errlen, "%s: out of memory %s", r->name, what);
}

/* The position of the event being reported, 1-based. */
static long cur_line(const reader *r) {
  return (long)XML_GetCurrentLineNumber(r->xp);
}
static long cur_col(const reader *r) {
  long col = (long)XML_GetCurrentColumnNumber(r->xp) + 1;
  /* expat counts a byte order mark as a character of line 1; editors do
   * not show it. */
  const unsigned char *b = r->first;
  int bom = (r->nfirst >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF) ||
            (r->nfirst >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) ||
                                (b[0] == 0xFE && b[1] == 0xFF)));
  if (bom && col > 1 && XML_GetCurrentLineNumber(r->xp) == 1) col--;
  return col;
}

/* Every callback moves the high-water mark of what expat has consumed. */
static void advance(reader *r) {
  XML_Index end = XML_GetCurrentByteIndex(r->xp) + XML_GetCurrentByteCount(r->xp);
  if (end > r->progress) r->progress = end;
}

/* ---- numbers ----------------------------------------------------------- */

static int is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

enum { NUM_OK, NUM_BAD, NUM_NONFINITE, NUM_LONG };

/* An XML Schema decimal with an optional exponent:
 *   [+-]? (D+ (. D*)? | . D+) ([eE] [+-]? D+)?
 * with XML whitespace around it. Up to 15 significant digits and |e| <= 22
 * go by Clinger's fast path (m and 10^|e| exact in binary64, one correctly
 * rounded operation; only sound where double arithmetic is double:
 * FLT_EVAL_METHOD 0), the rest by strtod (the "C" locale). */
static int parse_decimal(const char *s, size_t n, double *v) {
  static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,
                                 1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                 1e12, 1e13, 1e14, 1e15, 1e16, 1e17,
                                 1e18, 1e19, 1e20, 1e21, 1e22};
  while (n > 0 && is_space(s[0])) s++, n--;
  while (n > 0 && is_space(s[n - 1])) n--;
  if (n > TEXT_MAX) return NUM_LONG;
  size_t i = 0;
  int neg = 0, sig = 0, ndig = 0, e10 = 0, frac = 0;
  uint64_t m = 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
  for (;; i++) {
    if (i < n && s[i] == '.' && !frac) {
      frac = 1;
      continue;
    }
    if (i >= n || s[i] < '0' || s[i] > '9') break;
    ndig++;
    /* m is only used with sig <= 15 (below); past 19 digits it would
     * overflow, so it stops growing there. */
    if ((m != 0 || s[i] != '0') && ++sig <= 19)
      m = m * 10 + (uint64_t)(s[i] - '0');
    if (frac) e10--;
  }
  if (ndig == 0) return NUM_BAD;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    int eneg = 0, ed = 0, ev = 0;
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, ed++)
      if (ev < 10000) ev = ev * 10 + (s[i] - '0');
    if (ed == 0) return NUM_BAD;
    e10 += eneg ? -ev : ev;
  }
  if (i != n) return NUM_BAD;
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
  if (m == 0) {
    *v = neg ? -0.0 : 0.0;
    return NUM_OK;
  }
  if (sig <= 15 && e10 >= -22 && e10 <= 22) {
    double r = e10 >= 0 ? (double)m * p10[e10] : (double)m / p10[-e10];
    *v = neg ? -r : r;
    return NUM_OK;
  }
#else
  (void)p10, (void)neg;
#endif
  char buf[TEXT_MAX + 1], *end;
  memcpy(buf, s, n);
  buf[n] = '\0';
  *v = strtod(buf, &end);
  if (end != buf + n) return NUM_BAD; /* a locale with another point */
  return isfinite(*v) ? NUM_OK : NUM_NONFINITE;
}

/* The value text without XML whitespace around it, for messages. */
static const char *shown(const char *s, size_t n, int *len) {
  while (n > 0 && is_space(s[0])) s++, n--;
  while (n > 0 && is_space(s[n - 1])) n--;
  *len = n > SHOW_MAX ? SHOW_MAX : (int)n;
  return s;
}

/* Check and convert a number of the point; what names it in messages.
 * Returns 0, or -1 with the message set. */
static int point_number(reader *r, const char *s, size_t n, const char *what,
                        long line, long col, double *v) {
  int k = parse_decimal(s, n, v), len;
  const char *t = shown(s, n, &len);
  switch (k) {
  case NUM_OK: return 0;
  case NUM_NONFINITE:
    fail(r, line, col, "%s %s '%.*s' is not finite", r->pt_tag, what, len, t);
    break;
  case NUM_LONG:
    fail(r, line, col, "%s %s is longer than %d bytes", r->pt_tag, what,
         TEXT_MAX);
    break;
  default:
    fail(r, line, col, "%s %s '%.*s' is not a number", r->pt_tag, what, len,
         t);
    break;
  }
  return -1;
}

/* ---- segments ---------------------------------------------------------- */

static void segment_free(fk_gpx_segment *s) {
  free(s->name);
  free(s->lat);
  free(s->lon);
  free(s->ele);
  free(s->time);
  free(s->line);
  memset(s, 0, sizeof *s);
}

static void open_segment(reader *r, fk_gpx_kind kind, size_t track,
                         size_t part) {
  if (r->g.nseg == r->segcap) {
    size_t cap = r->segcap ? 2 * r->segcap : 4;
    fk_gpx_segment *s = cap <= SIZE_MAX / sizeof *s
                            ? realloc(r->g.seg, cap * sizeof *s)
                            : NULL;
    if (!s) {
      fail_nomem(r, "for the segments");
      return;
    }
    r->g.seg = s;
    r->segcap = cap;
  }
  fk_gpx_segment *s = &r->g.seg[r->g.nseg++];
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->track = track;
  s->part = part;
  r->cap = 0;
  r->seg_open = 1;
}

/* Give back the unused tail of a column (a failure keeps the larger one). */
static void *shrink(void *a, size_t bytes) {
  void *b = bytes ? realloc(a, bytes) : NULL;
  return b ? b : a;
}

static void close_segment(reader *r) {
  if (!r->seg_open) return;
  r->seg_open = 0;
  fk_gpx_segment *s = &r->g.seg[r->g.nseg - 1];
  if (s->n == 0) {
    segment_free(s);
    r->g.nseg--;
    return;
  }
  s->lat = shrink(s->lat, s->n * sizeof *s->lat);
  s->lon = shrink(s->lon, s->n * sizeof *s->lon);
  s->ele = shrink(s->ele, s->n * sizeof *s->ele);
  s->time = shrink(s->time, s->n * sizeof *s->time);
  s->line = shrink(s->line, s->n * sizeof *s->line);
}

/* Double the open segment's columns. Returns 0 or -1 (message set). */
static int grow(reader *r, fk_gpx_segment *s) {
  size_t cap = r->cap ? 2 * r->cap : 64;
  if (cap > SIZE_MAX / sizeof(double)) {
    fail_nomem(r, "for the points");
    return -1;
  }
  /* Each column is stored as soon as it has grown: a failure later leaves
   * every column freeable. */
  double **col[4] = {&s->lat, &s->lon, &s->ele, &s->time};
  for (int k = 0; k < 4; k++) {
    double *b = realloc(*col[k], cap * sizeof *b);
    if (!b) {
      fail_nomem(r, "for the points");
      return -1;
    }
    *col[k] = b;
  }
  long *l = realloc(s->line, cap * sizeof *l);
  if (!l) {
    fail_nomem(r, "for the points");
    return -1;
  }
  s->line = l;
  r->cap = cap;
  return 0;
}

static void push_point(reader *r) {
  fk_gpx_segment *s = &r->g.seg[r->g.nseg - 1];
  if (s->n == r->cap && grow(r, s) != 0) return;
  s->lat[s->n] = r->lat;
  s->lon[s->n] = r->lon;
  s->ele[s->n] = r->has_ele ? r->ele : NAN;
  s->time[s->n] = r->has_time ? r->time : NAN;
  s->line[s->n] = r->pt_line;
  s->n_ele += r->has_ele != 0;
  s->n_time += r->has_time != 0;
  s->n++;
  r->g.npoints++;
}

/* The open trk's (rte's) name goes to each of its segments. */
static void name_segments(reader *r) {
  if (r->cur_name) {
    for (size_t k = r->first_seg; k < r->g.nseg; k++) {
      size_t len = strlen(r->cur_name) + 1;
      char *c = malloc(len);
      if (!c) {
        fail_nomem(r, "for a name");
        break;
      }
      memcpy(c, r->cur_name, len);
      r->g.seg[k].name = c;
    }
  }
  free(r->cur_name);
  r->cur_name = NULL;
}

/* ---- the handlers ------------------------------------------------------- */

/* Split expat's "URI<NS_SEP>local" (or "local": no namespace). */
static const char *local_name(const char *qn, size_t *nslen) {
  const char *sep = strchr(qn, NS_SEP);
  *nslen = sep ? (size_t)(sep - qn) : 0;
  return sep ? sep + 1 : qn;
}

static enum kind child_kind(enum kind parent, const char *local) {
  switch (parent) {
  case K_GPX:
    if (strcmp(local, "trk") == 0) return K_TRK;
    if (strcmp(local, "rte") == 0) return K_RTE;
    break;
  case K_TRK:
    if (strcmp(local, "trkseg") == 0) return K_SEG;
    if (strcmp(local, "name") == 0) return K_NAME;
    break;
  case K_RTE:
    if (strcmp(local, "rtept") == 0) return K_PT;
    if (strcmp(local, "name") == 0) return K_NAME;
    break;
  case K_SEG:
    if (strcmp(local, "trkpt") == 0) return K_PT;
    break;
  case K_PT:
    if (strcmp(local, "ele") == 0) return K_ELE;
    if (strcmp(local, "time") == 0) return K_TIME;
    break;
  default: break;
  }
  return K_OTHER;
}

static void root(reader *r, const char *qn) {
  size_t nslen;
  const char *local = local_name(qn, &nslen);
  int is10 = nslen == sizeof GPX10 - 1 && memcmp(qn, GPX10, nslen) == 0;
  int is11 = nslen == sizeof GPX11 - 1 && memcmp(qn, GPX11, nslen) == 0;
  if (strcmp(local, "gpx") != 0 || !(nslen == 0 || is10 || is11)) {
    if (nslen)
      fail(r, 0, 0, "not a GPX file (the root element is <%s xmlns=\"%.*s\">)",
           local, (int)nslen, qn);
    else
      fail(r, 0, 0, "not a GPX file (the root element is <%s>)", local);
    return;
  }
  /* Our own copy: expat's names live only as long as the callback. */
  r->ns = is11 ? GPX11 : is10 ? GPX10 : "";
  r->nslen = nslen;
  r->g.version = is11 ? 11 : is10 ? 10 : 0;
}

static const char *attribute(const char **atts, const char *name) {
  for (; atts[0]; atts += 2)
    if (strcmp(atts[0], name) == 0) return atts[1];
  return NULL;
}

static void begin_point(reader *r, const char *local, const char **atts) {
  long line = cur_line(r), col = cur_col(r);
  r->pt_tag = strcmp(local, "trkpt") == 0 ? "trkpt" : "rtept";
  if (r->g.npoints >= r->max_points) {
    fail(r, 0, 0, "more than %zu points (max_points); refused at line %ld",
         r->max_points, line);
    return;
  }
  const char *la = attribute(atts, "lat"), *lo = attribute(atts, "lon");
  if (!la || !lo) {
    fail(r, line, col, "%s without %s", r->pt_tag, la ? "lon" : "lat");
    return;
  }
  if (point_number(r, la, strlen(la), "lat", line, col, &r->lat) != 0 ||
      point_number(r, lo, strlen(lo), "lon", line, col, &r->lon) != 0)
    return;
  if (!(r->lat >= -90 && r->lat <= 90)) {
    int len;
    const char *t = shown(la, strlen(la), &len);
    fail(r, line, col, "%s lat '%.*s' is outside [-90, 90]", r->pt_tag, len, t);
    return;
  }
  r->has_ele = r->has_time = 0;
  r->pt_line = line;
}

static void XMLCALL on_start(void *ud, const XML_Char *qn,
                             const XML_Char **atts) {
  reader *r = ud;
  if (r->failed) return;
  advance(r);
  if (r->depth >= DEPTH_LIMIT) {
    fail(r, cur_line(r), cur_col(r), "elements nested more than %d deep: "
         "refused", DEPTH_LIMIT);
    return;
  }
  int d = r->depth++;
  enum kind kind = K_OTHER;
  if (d == 0) {
    root(r, qn);
    kind = K_GPX;
  } else if (d <= DEPTH_MAX && r->stack[d - 1] != K_OTHER) {
    size_t nslen;
    const char *local = local_name(qn, &nslen);
    if (nslen == r->nslen && memcmp(qn, r->ns, nslen) == 0) {
      kind = child_kind((enum kind)r->stack[d - 1], local);
      if (kind == K_OTHER && r->stack[d - 1] == K_GPX &&
          strcmp(local, "wpt") == 0)
        r->nwpt++;
      if (kind == K_NAME && r->cur_name) kind = K_OTHER; /* the first */
      switch (kind) {
      case K_TRK:
        r->part = 0;
        r->first_seg = r->g.nseg;
        break;
      case K_RTE:
        r->first_seg = r->g.nseg;
        open_segment(r, FK_GPX_ROUTE, r->nrte, 0);
        break;
      case K_SEG:
        open_segment(r, FK_GPX_TRACK, r->ntrk, r->part);
        break;
      case K_PT: begin_point(r, local, atts); break;
      case K_ELE:
      case K_TIME:
        if (kind == K_ELE ? r->has_ele : r->has_time) {
          fail(r, cur_line(r), cur_col(r), "%s has a second <%s>", r->pt_tag,
               local);
          break;
        }
        /* fall through */
      case K_NAME:
        r->tlen = 0;
        r->tline = cur_line(r);
        r->tcol = cur_col(r);
        break;
      default: break;
      }
    }
  }
  if (d < DEPTH_MAX) r->stack[d] = (unsigned char)kind;
}

/* The collected text, without XML whitespace at its end (the start was
 * skipped as it came), NUL-terminated. */
static const char *text_done(reader *r) {
  while (r->tlen > 0 && is_space(r->text[r->tlen - 1])) r->tlen--;
  r->text[r->tlen] = '\0';
  return r->text;
}

static void end_field(reader *r, enum kind kind) {
  const char *t = text_done(r);
  if (kind == K_NAME) {
    if (r->tlen == 0) return;
    r->cur_name = malloc(r->tlen + 1);
    if (!r->cur_name) fail_nomem(r, "for a name");
    else memcpy(r->cur_name, t, r->tlen + 1);
    return;
  }
  if (r->tlen == 0) return; /* <ele/>: as if missing */
  if (kind == K_ELE) {
    if (point_number(r, t, r->tlen, "ele", r->tline, r->tcol, &r->ele) == 0)
      r->has_ele = 1;
    return;
  }
  if (fk_iso8601_parse(t, r->tlen, &r->time) != 0) {
    int len = r->tlen > SHOW_MAX ? SHOW_MAX : (int)r->tlen;
    fail(r, r->tline, r->tcol, "%s time '%.*s' is not an ISO 8601 date-time",
         r->pt_tag, len, t);
    return;
  }
  r->has_time = 1;
}

static void XMLCALL on_end(void *ud, const XML_Char *qn) {
  reader *r = ud;
  (void)qn;
  if (r->failed) return;
  advance(r);
  int d = --r->depth;
  enum kind kind = d < DEPTH_MAX ? (enum kind)r->stack[d] : K_OTHER;
  switch (kind) {
  case K_ELE:
  case K_TIME:
  case K_NAME: end_field(r, kind); break;
  case K_PT: push_point(r); break;
  case K_SEG:
    close_segment(r);
    r->part++;
    break;
  case K_RTE:
    close_segment(r);
    name_segments(r);
    r->nrte++;
    break;
  case K_TRK:
    name_segments(r);
    r->ntrk++;
    break;
  default: break;
  }
}

static void XMLCALL on_text(void *ud, const XML_Char *s, int len) {
  reader *r = ud;
  if (r->failed) return;
  advance(r);
  int d = r->depth - 1;
  if (d < 0 || d >= DEPTH_MAX) return;
  enum kind kind = (enum kind)r->stack[d];
  if (kind != K_ELE && kind != K_TIME && kind != K_NAME) return;
  size_t n = (size_t)len, max = kind == K_NAME ? NAME_MAX_LEN : TEXT_MAX;
  if (r->tlen == 0)
    while (n > 0 && is_space(*s)) s++, n--;
  if (n > max - r->tlen) {
    fail(r, r->tline, r->tcol, "<%s> is longer than %zu bytes",
         kind == K_ELE ? "ele" : kind == K_TIME ? "time" : "name", max);
    return;
  }
  memcpy(r->text + r->tlen, s, n);
  r->tlen += n;
}

static void XMLCALL on_entity_decl(void *ud, const XML_Char *name, int is_pe,
                                   const XML_Char *value, int value_len,
                                   const XML_Char *base, const XML_Char *sys,
                                   const XML_Char *pub, const XML_Char *notation) {
  reader *r = ud;
  (void)value, (void)value_len, (void)base, (void)sys, (void)pub,
      (void)notation;
  if (r->failed) return;
  fail(r, cur_line(r), cur_col(r),
       "entity declarations are refused (<!ENTITY %s%s>): GPX needs none",
       is_pe ? "% " : "", name);
}

/* Comments, processing instructions and everything else expat would
 * otherwise drop (the prolog, the DOCTYPE): only the progress counts. */
static void XMLCALL on_comment(void *ud, const XML_Char *s) {
  (void)s;
  advance(ud);
}
static void XMLCALL on_pi(void *ud, const XML_Char *target,
                          const XML_Char *data) {
  (void)target, (void)data;
  advance(ud);
}
static void XMLCALL on_default(void *ud, const XML_Char *s, int len) {
  (void)s, (void)len;
  advance(ud);
}

/* ---- the driver ------------------------------------------------------- */

static int reader_init(reader *r, const char *name, size_t max_points,
                       fk_gpx *out, char *err, size_t errlen) {
  memset(r, 0, sizeof *r);
  r->name = name ? name : "(input)";
  r->err = err;
  r->errlen = errlen;
  r->max_points = max_points ? max_points : FK_GPX_DEFAULT_MAX_POINTS;
  r->ns = "";
  if (err && errlen) err[0] = '\0';
  if (out) memset(out, 0, sizeof *out);
  if (!out) {
    fail(r, 0, 0, "invalid argument (out is NULL)");
    return -1;
  }
  r->xp = XML_ParserCreateNS(NULL, NS_SEP);
  if (!r->xp) {
    fail_nomem(r, "for the XML parser");
    return -1;
  }
  XML_SetUserData(r->xp, r);
  XML_SetElementHandler(r->xp, on_start, on_end);
  XML_SetCharacterDataHandler(r->xp, on_text);
  XML_SetEntityDeclHandler(r->xp, on_entity_decl);
  XML_SetCommentHandler(r->xp, on_comment);
  XML_SetProcessingInstructionHandler(r->xp, on_pi);
  /* The Expand variant keeps expat expanding (the predefined) entities. */
  XML_SetDefaultHandlerExpand(r->xp, on_default);
  /* Never read external parameter entities or the external DTD subset
   * (expat's default; said here so it stays so). */
  XML_SetParamEntityParsing(r->xp, XML_PARAM_ENTITY_PARSING_NEVER);
  return 0;
}

/* Hand n bytes to expat (final: the end of the input). Returns 0, or -1
 * with the message set. */
static int feed(reader *r, const char *buf, size_t n, int final) {
  for (size_t i = 0; i < n && r->nfirst < sizeof r->first; i++)
    r->first[r->nfirst++] = (unsigned char)buf[i];
  if (XML_Parse(r->xp, buf, (int)n, final) == XML_STATUS_ERROR) {
    if (r->failed) return -1;
    enum XML_Error e = XML_GetErrorCode(r->xp);
    if (e == XML_ERROR_NO_MEMORY) fail_nomem(r, "in the XML parser");
    else fail(r, cur_line(r), cur_col(r), "%s", XML_ErrorString(e));
    return -1;
  }
  r->fed += (XML_Index)n;
  if (!final && r->fed - r->progress > TOKEN_MAX) {
    /* Between calls expat's position is that of the data it holds: the
     * incomplete token's start. */
    fail(r, cur_line(r), cur_col(r),
         "an XML token longer than 1 MiB (a tag, a comment): refused");
    return -1;
  }
  return 0;
}

/* The last checks, and the result into *out. */
static fk_status reader_finish(reader *r, fk_gpx *out) {
  if (!r->failed && r->g.npoints == 0) {
    if (r->nwpt)
      fail(r, 0, 0, "no track or route points (%zu waypoint%s %s not a track)",
           r->nwpt, r->nwpt == 1 ? "" : "s", r->nwpt == 1 ? "is" : "are");
    else
      fail(r, 0, 0, "no track or route points");
  }
  if (r->xp) XML_ParserFree(r->xp);
  r->xp = NULL;
  free(r->cur_name);
  r->cur_name = NULL;
  if (r->failed) {
    fk_gpx_free(&r->g);
    return r->st;
  }
  r->g.seg = shrink(r->g.seg, r->g.nseg * sizeof *r->g.seg);
  *out = r->g;
  return FK_OK;
}

fk_status fk_gpx_parse(const char *text, size_t len, const char *name,
                       size_t max_points, fk_gpx *out, char *err,
                       size_t errlen) {
  reader r;
  if (reader_init(&r, name, max_points, out, err, errlen) != 0)
    return reader_finish(&r, out);
  if (!text && len > 0) {
    fail(&r, 0, 0, "invalid argument (text is NULL)");
    return reader_finish(&r, out);
  }
  size_t off = 0;
  while (off < len) {
    size_t n = len - off < CHUNK ? len - off : CHUNK;
    if (feed(&r, text + off, n, 0) != 0) return reader_finish(&r, out);
    off += n;
  }
  feed(&r, "", 0, 1);
  return reader_finish(&r, out);
}

fk_status fk_gpx_read_stream(FILE *fp, const char *name, const char *head,
                             size_t headlen, size_t max_points, fk_gpx *out,
                             char *err, size_t errlen) {
  reader r;
  if (reader_init(&r, name, max_points, out, err, errlen) != 0)
    return reader_finish(&r, out);
  if (!fp || (!head && headlen > 0)) {
    fail(&r, 0, 0, "invalid argument (fp NULL, or head NULL with headlen %zu)",
         headlen);
    return reader_finish(&r, out);
  }
  size_t off = 0;
  while (off < headlen) {
    size_t n = headlen - off < CHUNK ? headlen - off : CHUNK;
    if (feed(&r, head + off, n, 0) != 0) return reader_finish(&r, out);
    off += n;
  }
  char *buf = malloc(CHUNK);
  if (!buf) {
    fail_nomem(&r, "for the read buffer");
    return reader_finish(&r, out);
  }
  for (;;) {
    errno = 0;
    size_t k = fread(buf, 1, CHUNK, fp);
    if (k > 0 && feed(&r, buf, k, 0) != 0) break;
    if (k < CHUNK) {
      if (ferror(fp)) {
        fail(&r, 0, 0, "cannot read: %s", strerror(errno ? errno : EIO));
        break;
      }
      if (feof(fp)) {
        feed(&r, "", 0, 1);
        break;
      }
    }
  }
  free(buf);
  return reader_finish(&r, out);
}

fk_status fk_gpx_read(const char *path, size_t max_points, fk_gpx *out,
                      char *err, size_t errlen) {
  if (out) memset(out, 0, sizeof *out);
  if (!path || !out) {
    if (err && errlen)
      snprintf(err, errlen, "%s: invalid argument (path or out is NULL)",
               path ? path : "(null)");
    return FK_EINVAL;
  }
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    int e = errno;
    if (err && errlen)
      snprintf(err, errlen, "%s: cannot read: %s", path, strerror(e));
    return FK_EINVAL;
  }
  fk_status st = fk_gpx_read_stream(fp, path, NULL, 0, max_points, out, err,
                                    errlen);
  fclose(fp);
  return st;
}

void fk_gpx_free(fk_gpx *g) {
  if (!g) return;
  for (size_t k = 0; k < g->nseg; k++) segment_free(&g->seg[k]);
  free(g->seg);
  memset(g, 0, sizeof *g);
}

/* ---- sniffing ----------------------------------------------------------- */

static int starts(const char *s, size_t n, const char *lit) {
  size_t k = strlen(lit);
  return n >= k && memcmp(s, lit, k) == 0;
}

/* The first occurrence of lit in s[0, n), or NULL. */
static const char *find(const char *s, size_t n, const char *lit) {
  size_t k = strlen(lit);
  for (size_t i = 0; i + k <= n; i++)
    if (memcmp(s + i, lit, k) == 0) return s + i;
  return NULL;
}

/* Past a DOCTYPE starting at s ("<!"): its '>' outside quotes and the
 * internal subset's brackets, or NULL if it does not end within n. */
static const char *doctype_end(const char *s, size_t n) {
  int depth = 0;
  char quote = 0;
  for (size_t i = 2; i < n; i++) {
    char c = s[i];
    if (!quote && starts(s + i, n - i, "<!--")) {
      const char *e = find(s + i + 4, n - i - 4, "-->");
      if (!e) return NULL;
      i = (size_t)(e - s) + 2;
    } else if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[') {
      depth++;
    } else if (c == ']') {
      depth--;
    } else if (c == '>' && depth <= 0) {
      return s + i + 1;
    }
  }
  return NULL;
}

static int sniff_ascii(const char *s, size_t n) {
  size_t i = 0;
  while (i < n && is_space(s[i])) i++;
  if (i == n || s[i] != '<') return 0;
  for (;;) {
    while (i < n && is_space(s[i])) i++;
    if (i == n) return 1; /* XML, the root not yet seen */
    if (s[i] != '<') return 2;
    const char *p = s + i, *e;
    size_t left = n - i;
    if (starts(p, left, "<?")) {
      e = find(p, left, "?>");
      if (!e) return 1;
      i = (size_t)(e - s) + 2;
    } else if (starts(p, left, "<!--")) {
      e = find(p + 4, left - 4, "-->");
      if (!e) return 1;
      i = (size_t)(e - s) + 3;
    } else if (starts(p, left, "<!")) {
      e = doctype_end(p, left);
      if (!e) return 1;
      i = (size_t)(e - s);
    } else {
      size_t k = 1, colon = 0;
      while (k < left && !is_space(p[k]) && p[k] != '>' && p[k] != '/') {
        if (p[k] == ':') colon = k;
        k++;
      }
      if (k == left) return 1; /* the name may go on */
      const char *local = p + (colon ? colon + 1 : 1);
      size_t ln = (size_t)(p + k - local);
      return ln == 3 && memcmp(local, "gpx", 3) == 0 ? 1 : 2;
    }
  }
}

int fk_gpx_sniff(const char *head, size_t len) {
  if (!head || len == 0) return 0;
  const unsigned char *u = (const unsigned char *)head;
  int le = -1; /* UTF-16: 1 little-endian, 0 big-endian */
  size_t start = 0;
  if (len >= 2 && u[0] == 0xFF && u[1] == 0xFE) le = 1, start = 2;
  else if (len >= 2 && u[0] == 0xFE && u[1] == 0xFF) le = 0, start = 2;
  else if (len >= 2 && u[0] == '<' && u[1] == 0) le = 1;
  else if (len >= 2 && u[0] == 0 && u[1] == '<') le = 0;
  if (le < 0) {
    if (len >= 3 && memcmp(head, "\xEF\xBB\xBF", 3) == 0) head += 3, len -= 3;
    return sniff_ascii(head, len);
  }
  /* UTF-16: the ASCII subset, anything else as a byte that is no XML
   * delimiter. */
  char buf[FK_GPX_SNIFF_BYTES];
  size_t n = 0;
  for (size_t i = start; i + 1 < len && n < sizeof buf; i += 2) {
    unsigned lo = u[i + (le ? 0 : 1)], hi = u[i + (le ? 1 : 0)];
    buf[n++] = hi == 0 && lo < 0x80 ? (char)lo : 'x';
  }
  return sniff_ascii(buf, n);
}
