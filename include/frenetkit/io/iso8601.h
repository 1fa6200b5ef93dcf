/* frenetkit/io/iso8601.h -- ISO 8601 / RFC 3339 date-times as seconds since
 * 1970-01-01T00:00:00Z: the time stamps of GPX files and of the time column
 * of track tables.
 *
 * Index
 *   int fk_iso8601_parse(const char *s, size_t len, double *seconds);
 *
 * Pure C: no I/O, no locale (digits are the ASCII '0'..'9', the fraction
 * point is '.' whatever setlocale says), no environment (no TZ: a time
 * without a zone is UTC, never local time), no timegm or mktime.
 */
#ifndef FRENETKIT_ISO8601_H
#define FRENETKIT_ISO8601_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Parse the len bytes at s (need not be NUL-terminated; a NUL byte is an
 * ordinary, rejected character) as one date-time
 *
 *     YYYY-MM-DD T hh:mm:ss [.f...] [zone]
 *
 *   YYYY    exactly four digits, 0000..9999 (RFC 3339); the calendar is the
 *           proleptic Gregorian one (year 0000 = 1 BC, a leap year);
 *   T       'T', 't' or one space (RFC 3339 5.6, note);
 *   .f...   a '.' and one or more digits, any number of them; the first 18
 *           are used, the rest must be digits and change the value by less
 *           than 1e-18 s;
 *   zone    'Z' or 'z' (UTC), or an offset from UTC +hh:mm, -hh:mm, +hhmm,
 *           -hhmm, +hh, -hh (hh 00..23, mm 00..59; "-00:00", RFC 3339's
 *           "offset unknown", is UTC); no zone at all is UTC too (not the
 *           local time of the machine: frenetkit reads no environment).
 *
 * and return 0 with *seconds = the instant in seconds since
 * 1970-01-01T00:00:00Z without leap seconds (POSIX time: every day has
 * 86400 s), negative before 1970. The day number comes from integer
 * days-from-civil arithmetic (H. Hinnant, "chrono-compatible low-level date
 * algorithms"), exact for every accepted year; seconds are added in 64-bit
 * integers, so only the fraction is ever rounded.
 *
 * Field ranges (anything else returns -1, *seconds unchanged): month
 * 01..12; day 01..the month's length (Feb 29 only in leap years: divisible
 * by 4, and by 400 if by 100); hour 00..23; minute 00..59; second 00..59,
 * and:
 *   - 24:00:00 (with no fraction, or an all-zero one) is accepted as
 *     00:00:00 of the next day, as XML Schema 1.0's dateTime (the type of
 *     GPX's <time>) allows; 24 with any other minute, second or fraction
 *     is rejected;
 *   - second 60, a leap second, is accepted where RFC 3339 allows one: at
 *     23:59:60 UTC (after the offset is applied: 00:59:60+01:00 is
 *     accepted, 23:59:60+01:00 is not) on the last day of a month. POSIX
 *     time has no number for it: it is counted as it is written, 60 s after
 *     the minute, so 23:59:60.25Z has the value of 00:00:00.25 of the next
 *     day. A track sampled across a leap second therefore shows a repeated
 *     (or, with fractions, a decreasing) time, which the track readers
 *     report rather than hide.
 * Also -1: s == NULL, seconds == NULL, a missing field or separator, a
 * fraction point without digits, seconds omitted (hh:mm alone), a ',' as
 * the fraction mark, a date without a time, and any character (space
 * included) before or after the date-time.
 *
 * Precision. The result is the double nearest the exact instant, give or
 * take the rounding of the fraction: the error is at most half an ulp of
 * the result plus 3e-16 s. A double counting seconds since 1970 has ulp
 * 2^-22 s = 0.24 microseconds from 2^30 s (2004-01-10T13:37:04Z) to 2^31 s
 * (2038-01-19T03:14:08Z), so in 2026 a time stamp keeps about 0.1
 * microseconds (half that ulp); digits finer than that (nanoseconds) are
 * lost in the sum. Subtract a nearby epoch from such values before
 * differentiating if sub-microsecond steps matter.
 *
 * Example: "2000-01-01T00:00:00Z", "2000-01-01 01:00:00+01:00" and
 * "1999-12-31T19:00:00-0500" all give 946684800. */
int fk_iso8601_parse(const char *s, size_t len, double *seconds);

#ifdef __cplusplus
}
#endif

#endif
