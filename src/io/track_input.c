/* track_input.c -- FILE, a track table or GPX, into one or more tables
 * (track_input.h). */
#define _POSIX_C_SOURCE 200809L /* sysconf: the physical memory */
#include "track_input.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "message.h"
#include "output_set.h"

enum { ERR_LEN = OUT_PATH_MAX + 512 };

/* What `track` holds per fix at its peak, end to end (the text, the
 * columns, the frames and every output array): make bench part (3)
 * measures 1257 to 1393 bytes per fix (README, "Performance"); 1500 keeps
 * a margin. A log that would need more than the machine's physical memory
 * is refused before it is read, rather than when the memory runs out. */
#define BYTES_PER_FIX 1500.0

/* The most fixes this machine's memory holds at BYTES_PER_FIX, or 0 if
 * the system does not say. */
static size_t fix_budget(void) {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;
  const double fixes = (double)pages * (double)page / BYTES_PER_FIX;
  return fixes < (double)SIZE_MAX ? (size_t)fixes : SIZE_MAX;
}

/* The rows of a table of `bytes` bytes whose first `headlen` bytes hold
 * `lines` line ends (at least one row: a file without line ends is one). */
static double rows_estimate(double bytes, const char *head, size_t headlen) {
  size_t lines = 0;
  for (size_t i = 0; i < headlen; i++) lines += head[i] == '\n';
  return lines ? bytes * (double)lines / (double)headlen : 1.0;
}

/* -1 after a message if a table of `bytes` bytes, shaped like its head,
 * has more rows than budget fixes (0: no budget known). */
static int too_large(const char *path, double bytes, const char *head, size_t headlen,
                     size_t budget) {
  const double rows = rows_estimate(bytes, head, headlen);
  if (!budget || rows <= (double)budget) return 0;
  message_error("%s: about %.3g rows (%.3g MB), more than the %zu fixes this machine's memory "
               "holds (about %.0f bytes each); split the track", path, rows, bytes / 1e6,
               budget, BYTES_PER_FIX);
  return -1;
}

/* The rest of fp after the headlen bytes at head, all in one buffer (for a
 * pipe, which cannot be read twice). 0, or -1 after a message. */
static int slurp(FILE *fp, const char *path, const char *head, size_t headlen, char **out,
                 size_t *outlen, size_t budget) {
  size_t cap = headlen > (1u << 16) ? headlen * 2 : (1u << 16), len = headlen;
  char *buf = malloc(cap);
  if (!buf) {
    message_error("%s: out of memory reading the file", path);
    return -1;
  }
  memcpy(buf, head, headlen);
  for (;;) {
    if (len == cap) {
      if (too_large(path, (double)len, buf, len, budget)) { /* an endless pipe */
        free(buf);
        return -1;
      }
      char *b = cap <= SIZE_MAX / 2 ? realloc(buf, cap * 2) : NULL;
      if (!b) {
        free(buf);
        message_error("%s: out of memory reading the file", path);
        return -1;
      }
      buf = b;
      cap *= 2;
    }
    errno = 0;
    size_t k = fread(buf + len, 1, cap - len, fp);
    len += k;
    if (k == 0) break;
  }
  if (ferror(fp)) {
    int e = errno ? errno : EIO;
    free(buf);
    message_error("%s: cannot read: %s", path, strerror(e));
    return -1;
  }
  *out = buf;
  *outlen = len;
  return 0;
}

/* One GPX segment into a geodetic table; frees the segment's columns. */
static int segment_table(fk_gpx_segment *s, const char *path, fk_track_table *t) {
  memset(t, 0, sizeof *t);
  t->format = FK_TRACK_GEODETIC;
  t->n = s->n;
  t->p = malloc(s->n * sizeof *t->p);
  t->line = s->line; /* the same type: taken over */
  s->line = NULL;
  if (s->n_time > 0) {
    t->has_time = 1;
    t->time = s->time; /* taken over, NaN where missing */
    s->time = NULL;
  }
  if (!t->p) {
    fk_track_table_free(t);
    message_error("%s: out of memory for %zu points", path, s->n);
    return -1;
  }
  for (size_t i = 0; i < s->n; i++) t->p[i] = (fk_vec3){s->lat[i], s->lon[i], s->ele[i]};
  free(s->lat);
  free(s->lon);
  free(s->ele);
  free(s->time);
  s->lat = s->lon = s->ele = s->time = NULL;
  return 0;
}

static int read_gpx(FILE *fp, const char *path, const char *head, size_t headlen,
                    track_input *in) {
  char err[ERR_LEN];
  const size_t budget = fix_budget();
  const size_t max_points = budget && budget < FK_GPX_DEFAULT_MAX_POINTS ? budget : 0;
  if (fk_gpx_read_stream(fp, path, head, headlen, max_points, &in->g, err, sizeof err) !=
      FK_OK) {
    message_error("%s", err);
    return -1;
  }
  in->gpx = 1;
  in->gpx_version = in->g.version;
  if (!(in->piece = calloc(in->g.nseg, sizeof *in->piece))) {
    message_error("%s: out of memory", path);
    return -1;
  }
  for (size_t k = 0; k < in->g.nseg; k++) {
    fk_gpx_segment *s = &in->g.seg[k];
    track_piece *p = &in->piece[k];
    if (segment_table(s, path, &p->tab)) return -1;
    in->n = k + 1;
    p->kind = s->kind;
    p->track = s->track;
    p->part = s->part;
    p->name = s->name;
  }
  return 0;
}

static int read_table(FILE *fp, const char *path, const char *head, size_t headlen,
                      fk_track_format f, size_t min_points, track_input *in) {
  char err[ERR_LEN];
  if (!(in->piece = calloc(1, sizeof *in->piece))) {
    message_error("%s: out of memory", path);
    return -1;
  }
  /* A text table has no NUL byte (track_table.h): /dev/zero, /dev/urandom
   * or a binary file is refused on its first bytes, not read to the end. */
  const char *nul = memchr(head, '\0', headlen);
  if (nul) {
    message_error("%s: not a text table: a NUL byte at byte %zu", path, (size_t)(nul - head) + 1);
    return -1;
  }
  const size_t budget = fix_budget();
  fk_status st;
  long size = -1;
  if (fseek(fp, 0, SEEK_END) == 0 && (size = ftell(fp)) >= 0 &&
      too_large(path, (double)size, head, headlen, budget))
    return -1;
  if (size >= 0 && fseek(fp, 0, SEEK_SET) == 0) {
    /* A file that can be read again: the table reader's own path, which
     * sizes its buffer from the file. */
    st = fk_track_table_read(path, f, min_points, &in->piece[0].tab, err, sizeof err);
  } else {
    char *text;
    size_t len;
    if (slurp(fp, path, head, headlen, &text, &len, budget)) return -1;
    st = fk_track_table_parse(text, len, path, f, min_points, &in->piece[0].tab, err,
                              sizeof err);
    free(text);
  }
  if (st != FK_OK) {
    message_error("%s", err);
    return -1;
  }
  in->n = 1;
  return 0;
}

int track_input_read(const char *path, int want_gpx, fk_track_format f,
                        size_t min_points, track_input *in) {
  memset(in, 0, sizeof *in);
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    message_error("%s: cannot read: %s", path, strerror(errno));
    return -1;
  }
  char head[FK_GPX_SNIFF_BYTES];
  errno = 0;
  size_t k = fread(head, 1, sizeof head, fp);
  if (ferror(fp)) { /* a directory fails here, with EISDIR */
    int e = errno ? errno : EIO;
    fclose(fp);
    message_error("%s: cannot read: %s", path, strerror(e));
    return -1;
  }
  int gpx = want_gpx || (f == FK_TRACK_AUTO && fk_gpx_sniff(head, k) != 0);
  int rc = gpx ? read_gpx(fp, path, head, k, in)
               : read_table(fp, path, head, k, f, min_points, in);
  fclose(fp);
  if (rc) track_input_free(in);
  return rc;
}

void track_input_free(track_input *in) {
  if (!in) return;
  for (size_t k = 0; in->piece && k < in->n; k++) fk_track_table_free(&in->piece[k].tab);
  free(in->piece);
  fk_gpx_free(&in->g);
  memset(in, 0, sizeof *in);
}

void track_piece_describe(const track_input *in, size_t k, char *buf, size_t len) {
  if (!len) return;
  buf[0] = '\0';
  if (!in->gpx || k >= in->n) return;
  const track_piece *p = &in->piece[k];
  const char *version = in->gpx_version == 11 ? "1.1" : in->gpx_version == 10 ? "1.0" : "";
  int w = snprintf(buf, len, "gpx%s%s", *version ? " " : "", version);
  if (w < 0 || (size_t)w >= len) return;
  if (in->n > 1) {
    int u = snprintf(buf + w, len - (size_t)w, ", segment %zu of %zu", k + 1, in->n);
    if (u < 0 || (size_t)(w += u) >= len) return;
  }
  int u = snprintf(buf + w, len - (size_t)w, ", %s %zu", p->kind == FK_GPX_ROUTE ? "rte" : "trk",
                   p->track + 1);
  if (u < 0 || (size_t)(w += u) >= len) return;
  if (p->name) {
    u = snprintf(buf + w, len - (size_t)w, " '%s'", p->name);
    if (u < 0 || (size_t)(w += u) >= len) return;
  }
  if (p->kind == FK_GPX_TRACK) snprintf(buf + w, len - (size_t)w, " trkseg %zu", p->part + 1);
}
