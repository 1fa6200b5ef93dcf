/* frenetkit/track.h -- a measured or designed track as columns: the
 * table that frenetkit/io/track_table.h reads from text and GPX files
 * (frenetkit/io/gpx.h) give, that track_fixes.h cleans and frames.h
 * differentiates (fk_frames_from_samples).
 *
 * Index
 *   typedef enum fk_track_format fk_track_format;
 *   typedef struct fk_track_table fk_track_table;
 *   void fk_track_table_free(fk_track_table *t);
 *   int fk_track_format_parse(const char *s, fk_track_format *out);
 *   const char *fk_track_format_name(fk_track_format f);
 */
#ifndef FRENETKIT_TRACK_H
#define FRENETKIT_TRACK_H

#include <stddef.h>

#include "frenetkit/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fk_track_format {
  FK_TRACK_AUTO = 0, /* detect from the header */
  FK_TRACK_XYZ,
  FK_TRACK_GEODETIC,
  FK_TRACK_NL2
} fk_track_format;

/* A parsed table: n rows, in file order. Every array has n entries and
 * belongs to the table (fk_track_table_free releases them). */
typedef struct fk_track_table {
  fk_track_format format; /* the format read (never FK_TRACK_AUTO)        */
  size_t n;               /* number of points, >= min_points              */
  int has_time;           /* 1 if the file has a time column              */
  double *time;           /* seconds, in file order (not checked: they may
                             repeat or go back); NULL if none             */
  fk_vec3 *p;             /* xyz, nl2: metres (nl2 mapped to z-up);
                             geodetic: (lat deg, lon deg, h m) as read    */
  fk_vec3 *front, *left, *up; /* nl2 only, z-up, unit to 1e-5; else NULL  */
  long *line;             /* the source line of each row (1-based)        */
} fk_track_table;

/* Release the columns and empty *t (NULL, or an empty table: no-op). */
void fk_track_table_free(fk_track_table *t);

/* "auto", "xyz", "geodetic", "nl2" (exactly, lower case) into *out: returns
 * 0, or -1 (and *out unchanged) for any other string or NULL. */
int fk_track_format_parse(const char *s, fk_track_format *out);

/* The name fk_track_format_parse accepts, or "unknown". Never NULL. */
const char *fk_track_format_name(fk_track_format f);

#ifdef __cplusplus
}
#endif

#endif
