/* frenetkit/io/track_table.h -- read a measured or designed track (a table of
 * points) into columns: plain x, y, z; geodetic lat, lon, h; or the track
 * spline that NoLimits 2 exports.
 *
 * Index
 *   (the table, fk_track_table, and its formats: frenetkit/track.h)
 *   fk_status fk_track_table_parse(const char *text, size_t len,
 *                                  const char *name, fk_track_format f,
 *                                  size_t min_points, fk_track_table *out,
 *                                  char *err, size_t errlen);
 *   fk_status fk_track_table_read(const char *path, fk_track_format f,
 *                                 size_t min_points, fk_track_table *out,
 *                                 char *err, size_t errlen);
 *
 * The formats (the header line names the columns, and FK_TRACK_AUTO picks
 * the format from it; names are compared without regard to case):
 *
 *   xyz       x,y,z            or  t,x,y,z      metres; t (or time) seconds
 *                                                  (or ISO 8601: Times below)
 *   geodetic  lat,lon,h        or  time,lat,lon,h
 *             degrees, degrees, metres above the ellipsoid; time (or t) in
 *             seconds or ISO 8601 (Times, below); lat must lie in [-90, 90],
 *             lon is any finite value
 *             (wrapping it is the converter's business: this module returns
 *             lat, lon, h as read, never east-north-up)
 *   nl2       "No." "PosX" "PosY" "PosZ" "FrontX" "FrontY" "FrontZ"
 *             "LeftX" "LeftY" "LeftZ" "UpX" "UpY" "UpZ"
 *             what NoLimits 2 Professional writes with "Export Track Spline"
 *             (tab-separated, header quoted, one row per spline point
 *             numbered from 1, six decimals; metres). "No." is read and
 *             checked to be a number, then dropped.
 *
 *   x,y,z                 time,lat,lon,h          "No."<TAB>"PosX"<TAB>...
 *   0,0,0                 0,47.37,8.54,408        1<TAB>-290.606498<TAB>...
 *   1,0.5,0.25            1,47.371,8.541,409
 *
 * NoLimits 2 is y-up; frenetkit is z-up. Both are right-handed: in the rows
 * NoLimits 2 writes, front x left = up (det[front left up] = +1 to the six
 * printed decimals), and front, left, up of a rider is a right-handed triad,
 * so NoLimits 2's axes are right-handed too. The map to frenetkit is the
 * rotation by +90 degrees about x,
 *     (x, y, z)_frenetkit = (x, -z, y)_nl2,
 * (det +1, NoLimits 2's up (0, 1, 0) goes to (0, 0, 1); the map Blender's
 * NoLimits 2 importer uses), applied to positions and to the front, left
 * and up vectors alike. A rotation keeps cross products, so front x left =
 * up holds after the map as before it.
 *
 * Text. Fields are separated by commas, or by tabs if the header line
 * contains no comma (then every row is split at tabs); one pair of double
 * quotes around a field is removed (a quoted field cannot contain the
 * separator); spaces and tabs around a field are ignored. Blank lines and
 * lines whose first non-blank character is '#' are skipped everywhere; the
 * first other line is the header. A UTF-8 byte order mark and CRLF line ends
 * are accepted. Numbers are read by C's strtod in the "C" locale
 * (frenetkit never calls setlocale), correctly rounded; a value that
 * underflows becomes the nearest double (0 or subnormal), one that overflows
 * is an error (not finite).
 *
 * Times. A field of the time column (t or time) that is not a number is
 * read as an ISO 8601 / RFC 3339 date-time by fk_iso8601_parse
 * (frenetkit/io/iso8601.h: 2024-05-01T12:00:00.25Z, a space for the T, offsets
 * +hh:mm, +hhmm, +hh; no zone is UTC), giving seconds since
 * 1970-01-01T00:00:00Z; numbers and date-times may be mixed in one column
 * (a number is then taken as seconds since 1970 too: the column is one
 * scale). Such values are about 1.8e9 s in 2026, where a double's spacing is
 * 2^-22 s (0.24 microseconds): the precision left for the differences.
 * A field that is neither a number nor a valid date-time (2023-02-29, hour
 * 25, trailing characters) is an error naming the line and the field.
 *
 * Checks, each an error naming FILE:LINE (the line of the offending row,
 * 1-based, counting every line of the file including skipped ones):
 *   - the header does not match the format asked for (the message lists what
 *     was expected), or with FK_TRACK_AUTO matches none;
 *   - a row has the wrong number of fields; a field is empty, not a number
 *     (in the time column: neither a number nor an ISO 8601 date-time), or
 *     not finite (the message names the field by number and column);
 *   - geodetic: lat outside [-90, 90];
 *   - nl2: front, left, up not an orthonormal right-handed frame to 1e-5:
 *     max(| |front| - 1 |, | |left| - 1 |, |front . left|,
 *     max_k |(front x left - up)_k|) > 1e-5. (Six printed decimals round
 *     each component by <= 5e-7, NoLimits 2's single precision adds about
 *     3e-7, so a genuine row deviates by at most about 3e-6 (measured:
 *     <= 1e-6 on exported rows); a zero vector or a left-handed frame
 *     deviates by about 1.)
 * and, naming FILE only:
 *   - fewer than min_points points (the message says how many were found
 *     and how many are needed); an empty file (no header);
 *   - a file that cannot be read (the system's reason, strerror).
 *
 * Not checked here: the order of the times and repeated points. Rows come
 * back in file order as read, so times may be equal or go backwards and a
 * row may repeat the one before it (real logs do all three: placeholder
 * dates, joined tracks, fixes written twice). Judging them, merging and
 * dropping, and choosing the parameter is track_fixes.h's business
 * (fk_track_fixes_apply), which says what it did.
 */
#ifndef FRENETKIT_TRACK_TABLE_H
#define FRENETKIT_TRACK_TABLE_H

#include <stddef.h>

#include "frenetkit/status.h"
#include "frenetkit/track.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The bar on the direction of a NoLimits 2 Front vector: each of its
 * components is printed to six decimals (<= 5e-7) from single precision
 * (about 3e-7), so it is off the spline's true tangent by at most
 * sqrt(3) * 8e-7 = 1.4e-6 before normalising and 2.8e-6 after; 1e-5 keeps
 * the margin of the frame check above (rider.h, "Given tangents"). */
#define FK_NL2_FRONT_ERROR 1e-5

/* Parse the len bytes at text (need not be NUL-terminated; NUL bytes are
 * ordinary characters, which no field may contain) as a track table of
 * format f, named `name` in messages (NULL: "(input)"). min_points is the
 * least number of rows the caller can use (0 is taken as 1: an empty table
 * is never returned).
 * Returns FK_OK and fills *out, or on failure leaves *out empty (n = 0, all
 * pointers NULL; fk_track_table_free on it is harmless) and returns
 * FK_EINVAL for any problem with the text (or text == NULL with len > 0,
 * out == NULL, an unknown f), FK_ENOMEM if the columns cannot be allocated.
 * The message, one line "FILE:LINE: what is wrong" (see the list above) with
 * no trailing newline, goes to err (truncated to errlen - 1 bytes, always
 * NUL-terminated if errlen > 0; err may be NULL). Time O(len), one
 * allocation per column, none per row; numbers by strtod. Measured, 10^6
 * rows read from a file (fk_track_table_read), CPU time on the project's
 * shared 2-core machine under load (2026-12-22): t,x,y,z with 6 decimals
 * 0.5 s, with 17 digits 0.7-1.1 s, a few % of `frenetkit track` on the
 * same rows. */
fk_status fk_track_table_parse(const char *text, size_t len, const char *name,
                               fk_track_format f, size_t min_points,
                               fk_track_table *out, char *err, size_t errlen);

/* Read the whole file at path (a regular file, a pipe, /dev/stdin) once and
 * parse it as fk_track_table_parse does, with path as the name. A file that
 * cannot be opened or read is FK_EINVAL with "PATH: cannot read: <strerror>";
 * FK_ENOMEM if its text does not fit in memory. */
fk_status fk_track_table_read(const char *path, fk_track_format f,
                              size_t min_points, fk_track_table *out,
                              char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
