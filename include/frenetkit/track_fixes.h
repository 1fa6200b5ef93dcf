/* frenetkit/track_fixes.h -- the conventions of real position logs: clean a
 * track table (track.h) before it is differentiated, and say what was
 * merged, dropped or flagged. No I/O, no messages: a report struct that the
 * caller prints.
 *
 * Index
 *   typedef enum fk_track_parameter fk_track_parameter;
 *   typedef enum fk_track_time_state fk_track_time_state;
 *   typedef struct fk_track_fix_event fk_track_fix_event;
 *   typedef struct fk_track_fixes fk_track_fixes;
 *   fk_status fk_track_fixes_apply(fk_track_table *t, fk_track_parameter want,
 *                                  fk_track_fixes *r);
 *   fk_status fk_track_fixes_merge_zero_chords(fk_track_table *t,
 *                                              fk_track_fixes *r);
 *   int fk_track_parameter_parse(const char *s, fk_track_parameter *out);
 *   const char *fk_track_parameter_name(fk_track_parameter p);
 *   const char *fk_track_time_state_text(fk_track_time_state s);
 *   fk_vec3 fk_track_quantum(const fk_vec3 *p, size_t n);
 *   fk_vec3 fk_track_slow_quantum(const fk_track_table *t, fk_vec3 q);
 *
 * A fix is a row of the table: a position p (x, y, z; for geodetic tables
 * lat, lon, h) with, where the table has a time column, a time. p.x and p.y
 * must be finite; p.z (the height) and the time may be NaN, "missing" (what
 * a GPX file without <ele> or <time> on some points gives: the track_input
 * conversion of the CLI). Infinite values are an error (FK_ENONFINITE).
 *
 * THE RULES of fk_track_fixes_apply, in the order they are applied:
 *
 * 1. The time verdict, over all fixes of the table as read. The time stamps
 *    are usable as the parameter unless
 *      - no fix has one (no time column, or NaN everywhere): NONE;
 *      - some fixes have one and others not (files that join several
 *        tracks): MISSING (count and first line);
 *      - all that have one are equal (a receiver that writes a placeholder
 *        date), with at least two fixes: EQUAL;
 *      - a time is smaller than that of the fix before it with a time:
 *        BACKWARDS (count, first line, and the line it goes back from).
 *    Equal consecutive times are not backwards (rule 4 handles them). Of
 *    several reasons the state names the first in this list; the counts of
 *    the others are reported too.
 * 2. The parameter. want TIME needs usable time stamps (else FK_EINVAL,
 *    r->time says why and r->bad_line names the first line at fault, 0 for
 *    NONE); want ARCLENGTH takes the arc length even where time is usable
 *    (state NOT_ASKED); want AUTO takes the time where usable, else the arc
 *    length (the state says why). With the arc length the time column is
 *    dropped from the table (has_time = 0, time = NULL): it is no longer
 *    the parameter, and a rider's speed cannot come from it.
 * 3. Heights. If no fix has a height, every h becomes 0 and r->flat = 1
 *    ("no heights: a flat track"); if some fixes lack one, those are
 *    dropped (r->no_height). Dropping, not interpolating: a height made up
 *    between two fixes would be differentiated as if it had been measured.
 * 4. Neighbours. Each fix is compared with the previous fix kept:
 *    - parameter TIME: the same time and the same place: a repeated fix,
 *      merged (the later one dropped; r->repeated); the same time and
 *      another place: the later fix dropped (r->same_time), since a time
 *      cannot have two positions and the first one written is kept; the
 *      same place at a later time is kept: it is a stop, and where the
 *      speed is zero within its bar the frames flag the samples (frames.h,
 *      degenerate), which is the honest account of a vehicle standing
 *      still;
 *    - parameter ARCLENGTH: the same place: merged (the later one dropped),
 *      since a zero chord gives no parameter step; counted as r->repeated
 *      when the two times are equal or missing (or there is no time
 *      column), as r->stationary when both have times and they differ.
 *    "The same place": equal positions, coordinate by coordinate (0 and -0
 *    are equal); for geodetic tables lat and h equal and lon equal, or
 *    their difference (in double) a multiple of 360 degrees, or lat = +-90
 *    (at a pole every longitude is one place). Points that differ by rounding only are not
 *    the same place: they are the differentiation's business.
 * After fk_track_fixes_apply with parameter TIME the times are strictly
 * increasing and finite; the heights are finite in both cases. The order of
 * the fixes is never changed: a log that goes backwards in time is
 * analysed in file order on the arc length, not sorted (sorting would join
 * fixes that the file does not join).
 *
 * The table is compacted in place (every column, line included; the arrays
 * are not reallocated); t->n becomes r->n_out. The first fix is always kept,
 * so n_out >= 1 for n >= 1. The caller checks that n_out is still enough.
 *
 * Example:
 *   fk_track_fixes r;
 *   if (fk_track_fixes_apply(&tab, FK_TRACK_PARAMETER_AUTO, &r) == FK_OK &&
 *       r.repeated.count)
 *     printf("%zu repeated fixes merged, first line %ld (of line %ld)\n",
 *            r.repeated.count, r.repeated.line, r.repeated.ref_line);
 */
#ifndef FRENETKIT_TRACK_FIXES_H
#define FRENETKIT_TRACK_FIXES_H

#include <stddef.h>

#include "frenetkit/status.h"
#include "frenetkit/track.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fk_track_parameter {
  FK_TRACK_PARAMETER_AUTO = 0, /* time where usable, else the arc length */
  FK_TRACK_PARAMETER_TIME,
  FK_TRACK_PARAMETER_ARCLENGTH
} fk_track_parameter;

/* What became of the time stamps (rule 1 and 2). */
typedef enum fk_track_time_state {
  FK_TRACK_TIME_USED = 0,  /* the parameter is the time */
  FK_TRACK_TIME_NONE,      /* no fix has a time */
  FK_TRACK_TIME_NOT_ASKED, /* usable, but the arc length was asked for */
  FK_TRACK_TIME_MISSING,   /* missing on some fixes */
  FK_TRACK_TIME_EQUAL,     /* all equal: no information */
  FK_TRACK_TIME_BACKWARDS  /* some go backwards */
} fk_track_time_state;

/* Fixes of one kind: how many, the first one's line and the line it
 * relates to (the fix it repeats, shares its time with, goes back from;
 * 0 where there is none). All 0 when count is 0. */
typedef struct fk_track_fix_event {
  size_t count;
  long line;
  long ref_line;
} fk_track_fix_event;

typedef struct fk_track_fixes {
  size_t n_in, n_out;            /* fixes before and after */
  fk_track_parameter parameter;  /* TIME or ARCLENGTH (never AUTO) */
  fk_track_time_state time;
  fk_track_fix_event repeated;   /* same time (or none) and place: merged */
  fk_track_fix_event stationary; /* arc length: same place, later time: merged */
  fk_track_fix_event same_time;  /* time parameter: same time, another place:
                                    dropped */
  fk_track_fix_event no_height;  /* no height while others have one: dropped */
  int flat;                      /* no fix had a height: every h set to 0 */
  fk_track_fix_event time_missing; /* fixes without a time (ref_line 0),
                                      when others have one */
  fk_track_fix_event backwards;  /* times smaller than the one before */
  double time_equal;             /* EQUAL: the one time value; else NaN */
  long bad_line;                 /* on an error: the line at fault (0: none) */
} fk_track_fixes;

/* Apply rules 1 to 4 above to *t, want being the parameter asked for, and
 * fill *r. Returns FK_OK; FK_EINVAL for t or r NULL, t->n == 0, an unknown
 * want, or want TIME with time stamps that are not usable (r->time,
 * r->bad_line say why; *t unchanged); FK_ENONFINITE for p.x or p.y not
 * finite or p.z or a time infinite (r->bad_line; *t unchanged). Time O(n),
 * no allocation. */
fk_status fk_track_fixes_apply(fk_track_table *t, fk_track_parameter want,
                               fk_track_fixes *r);

/* After the positions are converted to metres (geodetic to east-north-up),
 * with parameter ARCLENGTH: merge consecutive fixes whose positions are
 * exactly equal (a zero chord, which the conversion's rounding can still
 * make of two fixes rule 4 kept), counted into r->repeated, and update
 * r->n_out. Positions must be finite. Returns FK_OK, or FK_EINVAL for t or
 * r NULL. A no-op with parameter TIME (equal positions are then a stop). */
fk_status fk_track_fixes_merge_zero_chords(fk_track_table *t,
                                           fk_track_fixes *r);

/* "auto", "time", "arclength" into *out: 0, or -1 (*out unchanged) for any
 * other string or NULL. */
int fk_track_parameter_parse(const char *s, fk_track_parameter *out);

/* The name fk_track_parameter_parse accepts, or "unknown". Never NULL. */
const char *fk_track_parameter_name(fk_track_parameter p);

/* A few words for a time state: "time", "no time stamps", "arc length
 * asked for", "time stamps missing on some fixes", "time stamps all
 * equal", "time goes backwards"; "unknown" otherwise. Never NULL. */
const char *fk_track_time_state_text(fk_track_time_state s);

/* The printed quantum of each coordinate of p[0..n): per component the
 * largest 10^-d, d = 0..12, of which every value is a multiple (to 1e-3 of
 * it: a value printed with d decimals and read back into a double is off
 * by far less, one that is not on the lattice by more with probability
 * 0.998 each), so a table printed to 8 decimals of a degree and 2 of a
 * metre gives (1e-8, 1e-8, 1e-2); 0 where no d <= 12 fits (full-precision
 * values) and where all values are equal (their rounding is one shift,
 * which no derivative sees). Half of it bounds each value's rounding (fk_sample_opts'
 * half_quantum after the map to the track's coordinates). n = 0: zeros. */
fk_vec3 fk_track_quantum(const fk_vec3 *p, size_t n);

/* q (a quantum per coordinate, fk_track_quantum) kept where that coordinate
 * of t's points changes slowly, by less than 10 quanta from fix to fix at
 * more than a tenth of the fixes (a height on a gentle grade, whose
 * rounding errors are alike over many fixes, so a fit does not average
 * them as it averages noise), and 0 elsewhere. */
fk_vec3 fk_track_slow_quantum(const fk_track_table *t, fk_vec3 q);

#ifdef __cplusplus
}
#endif

#endif
