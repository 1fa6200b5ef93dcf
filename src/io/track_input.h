/* track_input.h -- read FILE for `frenetkit track`, a track table
 * (track_table.h: xyz, geodetic, NoLimits 2) or a GPX file (gpx.h), into
 * one or more tables of the same form, so that the rest of the command does
 * not care which it was.
 *
 * Which reader: `--format gpx` (want_gpx) reads GPX whatever the content;
 * otherwise, with the table format FK_TRACK_AUTO, the first
 * FK_GPX_SNIFF_BYTES bytes decide (fk_gpx_sniff): XML goes to the GPX
 * reader (which says "not a GPX file" for other XML), anything else to the
 * table reader; a table format given explicitly (xyz, geodetic, nl2) reads
 * a table. So the name does not matter: trip.gpx, trip.xml and trip are
 * read alike.
 *
 * GPX: each segment (each trkseg of a trk, each rte) becomes one geodetic
 * table, in file order: p = (lat, lon, ele) with ele NaN where a point has
 * none, time NaN where it has none (has_time = 0 if no point of the segment
 * has one), line = the line of the point's start tag. Nothing is checked or
 * merged here (track_fixes.h does that). Memory: the table takes over the
 * segment's time and line columns and frees its lat, lon and ele once the
 * positions are built, so the peak is the GPX columns (40 bytes a point)
 * plus one segment's positions (24 bytes a point), and after it 40 bytes a
 * point.
 *
 * A table: one piece, exactly what fk_track_table_read returns (min_points
 * checked there). A file that cannot be seeked (a pipe) is read whole into
 * memory and parsed with fk_track_table_parse, after the bytes read to
 * sniff it.
 *
 * Errors: one line on stderr, "FILE:LINE: what is wrong" (the readers'
 * messages: FILE:LINE:COLUMN for XML; "FILE: no track or route points" for
 * a GPX file without any), and -1. */
#ifndef IO_TRACK_INPUT_H
#define IO_TRACK_INPUT_H

#include <stddef.h>

#include "frenetkit/io/gpx.h"
#include "frenetkit/io/track_table.h"

typedef struct track_piece {
  fk_track_table tab;
  /* GPX only (else kind 0, track = part = 0, name NULL): */
  fk_gpx_kind kind;
  size_t track, part;   /* gpx.h's fk_gpx_segment.track, .part */
  const char *name;     /* the trk's (rte's) name, UTF-8, or NULL; owned by
                           the input's gpx */
} track_piece;

typedef struct track_input {
  int gpx;              /* 1: the file was GPX */
  int gpx_version;      /* 11, 10, or 0 (no namespace); GPX only */
  size_t n;             /* pieces: 1 for a table, >= 1 segments for GPX */
  track_piece *piece;
  fk_gpx g;             /* what is left of the GPX: the names */
} track_input;

/* Read path into *in (zeroed first). want_gpx: 1 for --format gpx, else 0
 * and f the table format (FK_TRACK_AUTO: decided by content as above).
 * min_points: for a table, the least number of rows (track_table.h).
 * Returns 0, or -1 after a message (*in is then empty). */
int track_input_read(const char *path, int want_gpx, fk_track_format f,
                        size_t min_points, track_input *in);

/* The pieces' tables are taken over by the caller as they are used
 * (fk_track_table_free on in->piece[k].tab, or a move that zeroes it);
 * this frees what is left. Accepts a zeroed struct. */
void track_input_free(track_input *in);

/* A display name of piece k: "gpx 1.1, trk 2 'Morning ride' segment 1 of
 * 3" for GPX, or "" for a table, into buf. */
void track_piece_describe(const track_input *in, size_t k, char *buf, size_t len);

#endif
