/* frenetkit/io/gpx.h -- read the tracks and routes of a GPX file (GPS
 * Exchange Format 1.0 or 1.1) into columns of lat, lon, ele, time. Adapter
 * over expat (C; Debian: libexpat1-dev, pkg-config expat):
 * frenetkit::frenetkit_gpx.
 *
 * Index
 *   typedef enum fk_gpx_kind fk_gpx_kind;
 *   typedef struct fk_gpx_segment fk_gpx_segment;
 *   typedef struct fk_gpx fk_gpx;
 *   int       fk_gpx_sniff(const char *head, size_t len);
 *   fk_status fk_gpx_read(const char *path, size_t max_points, fk_gpx *out,
 *                         char *err, size_t errlen);
 *   fk_status fk_gpx_read_stream(FILE *fp, const char *name, const char *head,
 *                                size_t headlen, size_t max_points,
 *                                fk_gpx *out, char *err, size_t errlen);
 *   fk_status fk_gpx_parse(const char *text, size_t len, const char *name,
 *                          size_t max_points, fk_gpx *out, char *err,
 *                          size_t errlen);
 *   void      fk_gpx_free(fk_gpx *g);
 *
 * WHAT IS READ. The root element must be <gpx> in the namespace
 * http://www.topografix.com/GPX/1/1 (GPX 1.1), http://www.topografix.com/
 * GPX/1/0 (GPX 1.0), or in no namespace; any prefix may name the namespace
 * (<g:gpx xmlns:g="...">). Within it, and in the root's namespace only:
 *   gpx/trk/trkseg/trkpt   each trkseg is one segment, in file order;
 *   gpx/rte/rtept          each rte is one segment;
 *   .../trkpt@lat, @lon    required: degrees, lat in [-90, 90], lon any
 *                          finite value (returned as read, not wrapped);
 *   .../trkpt/ele          optional: metres (GPX: above mean sea level,
 *                          or the geoid, as the writer saw it; frenetkit
 *                          does not convert it); NaN when missing;
 *   .../trkpt/time         optional: an ISO 8601 date-time (iso8601.h),
 *                          seconds since 1970-01-01T00:00:00Z; NaN when
 *                          missing;
 *   gpx/trk/name, gpx/rte/name   the segment's name (every trkseg of a trk
 *                          gets the trk's name; of two, the first that is
 *                          not empty).
 * The same for rtept. Everything else is skipped with all it contains:
 * wpt (waypoints are not a path), metadata, extensions, any element of
 * another namespace (Garmin's TrackPointExtension, ...), unknown elements
 * inside trkpt, and a trkpt anywhere but gpx/trk/trkseg. An empty trkseg or
 * rte gives no segment (it is still counted in `part`). No check of order:
 * times are returned as read (they may repeat, decrease or be missing on
 * some points only), and repeated points are kept; judging them is the
 * consumer's business. An element that is empty or only whitespace
 * (<ele/>, <time> </time>) counts as missing. Numbers (lat, lon, ele) are
 * XML Schema decimals with optional whitespace around them, an optional
 * sign and an optional exponent (1e-5, which some writers produce); up to
 * 15 significant digits and exponents |e| <= 22 (every coordinate a
 * receiver writes) are converted without strtod, correctly rounded and
 * independent of the locale; longer ones by strtod, which the "C" locale
 * (frenetkit never calls setlocale) makes correctly rounded too.
 *
 * XML. Any encoding expat knows (UTF-8 with or without a byte order mark,
 * UTF-16, ISO-8859-1, US-ASCII); CRLF line ends. Names come back in UTF-8.
 * Safety: expat never opens a file or URL itself, and no external entity
 * handler is installed, so external entities and external DTDs are never
 * loaded (no XXE); entity declarations of any kind (<!ENTITY ...>) are
 * refused outright, so no entity expansion, and no "billion laughs", can
 * happen (expat 2.4+ would limit that amplification anyway); only the five
 * predefined entities and character references are expanded. A single
 * token (a start tag, a comment, ...) longer than 1 MiB is refused: expat
 * would keep all of it in memory and rescan it for every 64 KiB chunk.
 *
 * STREAMING. The input is handed to expat in chunks of 64 KiB as it is
 * read (XML_Parse), never whole; memory is that of the columns (40 bytes
 * per point, doubled as they grow) plus one chunk. Text split across chunks
 * (or across expat's pieces of character data, which end at every newline
 * and entity reference) is accumulated before it is converted. max_points
 * caps the total number of points of all segments, so that an endless
 * stream of points stops with an error after max_points + 1 of them; 0
 * means FK_GPX_DEFAULT_MAX_POINTS. Input that is not XML (/dev/zero, a CSV
 * file, random bytes) fails on its first bytes. An endless stream of valid
 * XML without points (whitespace, waypoints) is read until it ends, in
 * constant memory, with one exception: expat keeps each distinct element
 * name it has seen, so a stream of ever new names (<a1/><a2/>..., which no
 * GPX writer makes) grows with them. Nesting deeper than 1000 elements and
 * tokens longer than 1 MiB are refused (below).
 *
 * ERRORS. On failure *out is left empty (fk_gpx_free on it is harmless),
 * the status is FK_EINVAL (FK_ENOMEM for allocation failures, as "FILE: out
 * of memory ..."), and err gets one line, without a trailing newline
 * (truncated to errlen - 1 bytes, NUL-terminated if errlen > 0; err may be
 * NULL). LINE and COLUMN are 1-based; the column counts characters, not
 * bytes (expat's count, + 1), and a byte order mark is not counted. For
 * the reader's own messages they are the position of the '<' of the start
 * tag named; for expat's, and for entity declarations, where expat puts
 * them (the name in "</trk>" of a mismatched tag, a place within the
 * <!ENTITY> declaration):
 *   FILE:LINE:COLUMN: <expat's XML_ErrorString>    malformed XML, e.g.
 *                                  "mismatched tag", "no element found",
 *                                  "not well-formed (invalid token)"
 *   FILE: not a GPX file (the root element is <kml xmlns="...">)
 *                                  (or <gpx xmlns="..."> in another
 *                                  namespace; no xmlns="" part when none)
 *   FILE: no track or route points   (a valid GPX without a trkpt or rtept;
 *                                  "(N waypoints are not a track)" is added
 *                                  when there are wpt elements)
 *   FILE:LINE:COLUMN: trkpt without lat          (lon; rtept ...)
 *   FILE:LINE:COLUMN: trkpt lat 'x' is not a number      (lon; ele; also
 *                                  "is not finite": 1e999)
 *   FILE:LINE:COLUMN: trkpt lat '91' is outside [-90, 90]
 *   FILE:LINE:COLUMN: trkpt time 'x' is not an ISO 8601 date-time
 *   FILE:LINE:COLUMN: trkpt has a second <ele>   (or <time>)
 *   FILE:LINE:COLUMN: <time> is longer than 256 bytes  (ele too; <name>
 *                                  longer than 4096 bytes)
 *   FILE:LINE:COLUMN: entity declarations are refused (<!ENTITY x>): GPX
 *                                  needs none
 *   FILE:LINE:COLUMN: an XML token longer than 1 MiB (a tag, a comment):
 *                                  refused          (the token's start)
 *   FILE:LINE:COLUMN: elements nested more than 1000 deep: refused
 *   FILE: more than N points (max_points); refused at line LINE
 *   FILE: cannot read: <strerror>   (cannot open, or a read error; a
 *                                  directory gives EISDIR)
 * (for ele and time LINE:COLUMN is that of the <ele> or <time> tag; for lat
 * and lon that of the <trkpt>).
 *
 * THREADS. No global state: different fk_gpx may be read at once.
 *
 * Example:
 *   char head[FK_GPX_SNIFF_BYTES], err[512];
 *   size_t k = fread(head, 1, sizeof head, fp);
 *   fk_gpx g;
 *   if (fk_gpx_sniff(head, k) &&
 *       fk_gpx_read_stream(fp, path, head, k, 0, &g, err, sizeof err) == FK_OK) {
 *     for (size_t s = 0; s < g.nseg; s++)
 *       printf("%s: %zu points\n", g.seg[s].name ? g.seg[s].name : "-",
 *              g.seg[s].n);
 *     fk_gpx_free(&g);
 *   } else ...
 */
#ifndef FRENETKIT_GPX_H
#define FRENETKIT_GPX_H

#include <stddef.h>
#include <stdio.h>

#include "frenetkit/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How many leading bytes fk_gpx_sniff wants to see (it uses what it gets). */
#define FK_GPX_SNIFF_BYTES 4096
/* max_points = 0 means this: 10^7 points, 400 MB of columns. */
#define FK_GPX_DEFAULT_MAX_POINTS 10000000u

typedef enum fk_gpx_kind {
  FK_GPX_TRACK = 0, /* a trkseg of a trk */
  FK_GPX_ROUTE = 1  /* a rte */
} fk_gpx_kind;

/* One segment: n >= 1 points in file order. Every array has n entries and
 * belongs to the fk_gpx (fk_gpx_free releases them). */
typedef struct fk_gpx_segment {
  fk_gpx_kind kind;
  size_t track;  /* which trk (or rte) of the file, from 0, counting trk and
                    rte separately, empty ones included                    */
  size_t part;   /* which trkseg of its trk, from 0, empty ones included;
                    0 for a rte                                            */
  char *name;    /* the trk's (rte's) <name>, UTF-8, whitespace around it
                    removed; NULL if it has none                           */
  size_t n;      /* number of points, >= 1                                 */
  double *lat;   /* degrees, [-90, 90]                                     */
  double *lon;   /* degrees, finite, as read                               */
  double *ele;   /* metres; NaN where the point has no <ele>               */
  double *time;  /* seconds since 1970-01-01T00:00:00Z; NaN where no <time> */
  long *line;    /* the line of each point's start tag (1-based)           */
  size_t n_ele;  /* how many points have an ele (0..n)                     */
  size_t n_time; /* how many points have a time (0..n)                     */
} fk_gpx_segment;

typedef struct fk_gpx {
  int version;         /* 11, 10 (from the namespace), or 0: no namespace */
  size_t nseg;         /* >= 1 after a successful read                    */
  fk_gpx_segment *seg; /* nseg segments, in file order                    */
  size_t npoints;      /* the sum of seg[k].n, <= max_points              */
} fk_gpx;

/* Does the file that begins with these len bytes look like GPX? Skips a
 * byte order mark (UTF-8; UTF-16 LE and BE are read as their ASCII
 * subset), whitespace, the XML declaration, comments, processing
 * instructions and a DOCTYPE, then looks at the root element's name:
 *   1  the root element is gpx (with any prefix: <gpx, <g:gpx), or the
 *      bytes are XML (they begin with '<', after the BOM and whitespace)
 *      and end before the root element is seen: give it to fk_gpx_read,
 *      which says what it is;
 *   2  XML whose root element is something else (<kml>, <html>): not GPX,
 *      but fk_gpx_read would say so clearly ("not a GPX file");
 *   0  not XML (a CSV track table, anything else), or head NULL, len 0.
 * Looks at no more than len bytes (give it FK_GPX_SNIFF_BYTES or all there
 * is), never past the root element's name, and does not check that the
 * XML is well-formed. */
int fk_gpx_sniff(const char *head, size_t len);

/* Read the GPX file at path (a regular file, a pipe, /dev/stdin) in 64 KiB
 * chunks into *out, path naming it in messages. Returns FK_OK, or an error
 * of the list above (FK_EINVAL also for path == NULL or out == NULL). */
fk_status fk_gpx_read(const char *path, size_t max_points, fk_gpx *out,
                      char *err, size_t errlen);

/* The same from an open stream: the headlen bytes at head (what the caller
 * has already read from fp, say to sniff it; head may be NULL if headlen
 * is 0) come first, then the rest of fp, read to its end (fp is not
 * closed). name names the input in messages (NULL: "(input)"). */
fk_status fk_gpx_read_stream(FILE *fp, const char *name, const char *head,
                             size_t headlen, size_t max_points, fk_gpx *out,
                             char *err, size_t errlen);

/* The same from the len bytes at text (need not be NUL-terminated), handed
 * to expat in the same 64 KiB chunks a file would be. */
fk_status fk_gpx_parse(const char *text, size_t len, const char *name,
                       size_t max_points, fk_gpx *out, char *err,
                       size_t errlen);

/* Release everything and empty *g (NULL, or an empty fk_gpx: no-op). */
void fk_gpx_free(fk_gpx *g);

#ifdef __cplusplus
}
#endif

#endif
