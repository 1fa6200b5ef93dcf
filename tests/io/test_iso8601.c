/* test_iso8601.c -- ISO 8601 / RFC 3339 date-times to seconds since 1970.
 *
 * Truths: epoch values computed outside frenetkit (Python's
 * calendar.timegm, GNU date -u -d @N, and well-known ones: 946684800 for
 * 2000-01-01, 1234567890, 2^31 for the 2038 rollover); for random dates,
 * a calendar built here by counting 365- and 366-day years one by one from
 * year 0 (no days-from-civil formula), so the parser's arithmetic is
 * checked against a count, not against itself. */
#include "frenetkit/io/iso8601.h"
#include "check.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse(const char *s, double *v) {
  return fk_iso8601_parse(s, strlen(s), v);
}

/* s must parse to exactly want. */
static void expect(const char *s, double want) {
  double v = -12345.5;
  int r = parse(s, &v);
  if (r != 0 || v != want) {
    fprintf(stderr, "'%s': got %d, %.17g; want 0, %.17g\n", s, r, v, want);
    CHECK(!"parses to the known value");
  }
}

/* s must be rejected, and *seconds left alone. */
static void reject(const char *s) {
  double v = 7.25;
  int r = parse(s, &v);
  if (r != -1 || v != 7.25) {
    fprintf(stderr, "'%s': got %d, %.17g; want -1 and no value\n", s, r, v);
    CHECK(!"rejected");
  }
}

static void test_known_values(void) {
  expect("1970-01-01T00:00:00Z", 0);
  expect("2000-01-01T00:00:00Z", 946684800);
  expect("2009-02-13T23:31:30Z", 1234567890);
  expect("2038-01-19T03:14:07Z", 2147483647);
  expect("2038-01-19T03:14:08Z", 2147483648.0);   /* 2^31 */
  expect("2004-01-10T13:37:04Z", 1073741824);     /* 2^30 */
  expect("1969-12-31T23:59:59Z", -1);
  expect("1969-07-20T20:17:40Z", -14182940);      /* Apollo 11 landing */
  expect("1582-10-15T00:00:00Z", -12219292800.0); /* first Gregorian day */
  expect("0000-01-01T00:00:00Z", -62167219200.0);
  expect("9999-12-31T23:59:59Z", 253402300799.0);
  /* Leap years: 2000 and 2400 (by 400) and 2024 are, 1900 and 2100 are
   * not: Feb 28 to Mar 1 is two days in the first, one in the second. */
  expect("2000-02-28T00:00:00Z", 951696000);
  expect("2000-02-29T00:00:00Z", 951782400);
  expect("2000-03-01T00:00:00Z", 951868800);
  expect("1900-02-28T00:00:00Z", -2203977600.0);
  expect("1900-03-01T00:00:00Z", -2203891200.0);
  expect("2100-02-28T00:00:00Z", 4107456000.0);
  expect("2100-03-01T00:00:00Z", 4107542400.0);
  expect("2400-02-29T00:00:00Z", 13574563200.0);
  expect("2024-02-29T00:00:00Z", 1709164800);
  expect("1600-02-29T00:00:00Z", -11670998400.0);
  expect("2024-12-31T23:59:59Z", 1735689599);
}

static void test_forms(void) {
  /* One instant, every way of writing it. */
  const char *same[] = {
      "2000-01-01T00:00:00Z",      "2000-01-01t00:00:00z",
      "2000-01-01 00:00:00Z",      "2000-01-01T00:00:00",
      "2000-01-01T00:00:00+00:00", "2000-01-01T00:00:00-00:00",
      "2000-01-01T01:00:00+01:00", "2000-01-01T01:00:00+0100",
      "2000-01-01T01:00:00+01",    "1999-12-31T19:00:00-05:00",
      "1999-12-31T19:00:00-0500",  "1999-12-31T19:00:00-05",
      "2000-01-01T05:30:00+05:30", "1999-12-31T20:15:00-03:45",
      "2000-01-01T23:59:00+23:59", "1999-12-31T00:01:00-23:59",
      "2000-01-01T00:00:00.000Z",  "2000-01-01T00:00:00.0000000000000000000000Z",
      "1999-12-31T24:00:00Z",      "1999-12-31T24:00:00.000Z",
      "2000-01-01T00:00:00.0"};
  for (size_t k = 0; k < sizeof same / sizeof same[0]; k++)
    expect(same[k], 946684800);

  /* Fractions: exact binary ones exactly, the rest to the bound of the
   * header (half an ulp of the result + 3e-16 s). */
  expect("2000-01-01T00:00:00.5Z", 946684800.5);
  expect("2000-01-01T00:00:00.25+01:00", 946681200.25);
  expect("1969-12-31T23:59:59.5Z", -0.5);
  expect("1970-01-01T00:00:00.125Z", 0.125);
  expect("1970-01-01T00:00:00.000000000000000000001Z", 0); /* digit 21 */
  double v;
  CHECK(parse("1970-01-01T00:00:00.1Z", &v) == 0 && v == 0.1);
  CHECK(parse("1970-01-01T00:00:00.123456789Z", &v) == 0);
  CHECK_NEAR(v, 0.123456789, 3e-16);
  CHECK(parse("1970-01-01T00:00:00.999999999999999999999Z", &v) == 0);
  CHECK_NEAR(v, 1.0, 3e-16); /* 1 - 1e-21, within the header's 3e-16 */
  /* 2026: the spacing is 2^-22 s; nanoseconds are below it. */
  CHECK(parse("2026-03-01T12:00:00.123456789Z", &v) == 0);
  double base = 1772366400; /* 2026-03-01T12:00:00Z (timegm) */
  CHECK(nextafter(base, 1e300) - base == 0x1p-22);
  /* Both within half a spacing (+ 3e-16) of the exact instant. */
  CHECK_NEAR(v, base + 0.123456789, 0x1p-22 + 3e-16);
  CHECK_NEAR(v - base, 0.123456789, 0x1p-23 + 1e-15);

  /* Leap seconds: counted as written, so 23:59:60 is the next 00:00:00;
   * allowed at 23:59 UTC on a month's last day only. */
  expect("2016-12-31T23:59:60Z", 1483228800);
  expect("2016-12-31T23:59:60.5Z", 1483228800.5);
  expect("2017-01-01T00:59:60+01:00", 1483228800);
  expect("2016-12-31T18:59:60-05:00", 1483228800);
  expect("2015-06-30T23:59:60Z", 1435708800);
  expect("2024-02-29T23:59:60Z", 1709251200); /* Feb's last day in 2024 */
  reject("2023-02-28T23:58:60Z");
  reject("2016-12-31T23:59:60+01:00"); /* 22:59:60 UTC */
  reject("2016-12-30T23:59:60Z");      /* not a month's last day */
  reject("2024-02-28T23:59:60Z");      /* 2024 is a leap year */
  reject("2016-12-31T12:00:60Z");

  /* len is honoured: the text need not be NUL-terminated. */
  const char *cut = "2000-01-01T00:00:00Zjunk";
  CHECK(fk_iso8601_parse(cut, 20, &v) == 0 && v == 946684800);
  CHECK(fk_iso8601_parse(cut, 21, &v) == -1);
  CHECK(fk_iso8601_parse(cut, 19, &v) == 0 && v == 946684800);
  CHECK(fk_iso8601_parse(cut, 18, &v) == -1);
}

static void test_rejections(void) {
  const char *bad[] = {
      "",                           "2000",
      "2000-01-01",                 "2000-01-01T",
      "2000-01-01T00:00Z",          "2000-01-01T00:00",
      "2000-13-01T00:00:00Z",       "2000-00-01T00:00:00Z",
      "2000-01-00T00:00:00Z",       "2000-01-32T00:00:00Z",
      "2024-04-31T00:00:00Z",       "2023-02-29T00:00:00Z",
      "1900-02-29T00:00:00Z",       "2100-02-29T00:00:00Z",
      "2000-06-31T00:00:00Z",       "2000-01-01T25:00:00Z",
      "2000-01-01T24:00:01Z",       "2000-01-01T24:01:00Z",
      "2000-01-01T24:00:00.5Z",     "2000-01-01T00:60:00Z",
      "2000-01-01T00:00:61Z",       "2000-01-01T00:00:99Z",
      "2000-01-01T00:00:00+24:00",  "2000-01-01T00:00:00+05:60",
      "2000-01-01T00:00:00+5",      "2000-01-01T00:00:00+05:3",
      "2000-01-01T00:00:00+053",    "2000-01-01T00:00:00+05:300",
      "2000-01-01T00:00:00+",       "2000-01-01T00:00:00Z+01:00",
      "2000-01-01T00:00:00ZZ",      "2000-01-01T00:00:00Zjunk",
      "2000-01-01T00:00:00 ",       " 2000-01-01T00:00:00",
      "2000-01-01T00:00:00.",       "2000-01-01T00:00:00.Z",
      "2000-01-01T00:00:00,5Z",     "2000-01-01T00:00:00.5.5Z",
      "2000-01-01X00:00:00Z",       "2000-01-01  00:00:00Z",
      "2000/01/01T00:00:00Z",       "2000-1-01T00:00:00Z",
      "2000-01-1T00:00:00Z",        "2000-01-01T0:00:00Z",
      "02000-01-01T00:00:00Z",      "-2000-01-01T00:00:00Z",
      "+2000-01-01T00:00:00Z",      "20000101T000000Z",
      "2000-01-01T00:00:00UTC",     "2000-01-01T00:00:00 +01:00",
      "2000-0a-01T00:00:00Z",       "2000-01-01T00:00:0-Z",
      "2000-01-01T+1:00:00Z",       "1e9",
      "946684800",                  "\xEF\xBB\xBF" "2000-01-01T00:00:00Z"};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) reject(bad[k]);
  double v = 3;
  /* A NUL inside the length is a character, and a bad one. */
  CHECK(fk_iso8601_parse("2000-01-01T00:00:00\0Z", 21, &v) == -1 && v == 3);
  CHECK(fk_iso8601_parse(NULL, 20, &v) == -1 && v == 3);
  CHECK(fk_iso8601_parse("2000-01-01T00:00:00Z", 20, NULL) == -1);
}

/* ---- the independent calendar ----------------------------------------- */

enum { Y0 = 0, NYEARS = 10000 };
static int64_t year_start[NYEARS + 1]; /* days from 1970-01-01 to Jan 1 */

static int leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

static void build_calendar(void) {
  int64_t d = 0;
  for (int y = Y0; y <= NYEARS; y++) {
    year_start[y - Y0] = d;
    d += leap(y) ? 366 : 365;
  }
  int64_t shift = year_start[1970 - Y0];
  for (int y = 0; y <= NYEARS; y++) year_start[y] -= shift;
}

/* Day z (from 1970-01-01) as year, month, day, by search and subtraction. */
static void civil(int64_t z, int *y, int *m, int *d) {
  int lo = 0, hi = NYEARS; /* year_start[lo] <= z < year_start[hi] */
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (year_start[mid] <= z) lo = mid;
    else hi = mid;
  }
  *y = lo + Y0;
  int64_t r = z - year_start[lo];
  int len[12] = {31, leap(*y) ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int k = 0;
  while (r >= len[k]) r -= len[k++];
  *m = k + 1;
  *d = (int)r + 1;
}

static int64_t floor_div(int64_t a, int64_t b) {
  int64_t q = a / b;
  return q * b > a ? q - 1 : q;
}

static void test_random_dates(void) {
  build_calendar();
  CHECK(year_start[2000] == 10957); /* 946684800 / 86400 */
  CHECK(year_start[1970] == 0 && year_start[1971] == 365);
  fk_rng_seed(20260101);
  enum { N = 200000 };
  int bad = 0;
  char s[96];
  for (int i = 0; i < N; i++) {
    /* A UTC instant between years 1 and 9998 (so the local time of any
     * offset is still 0000..9999) with whole seconds. */
    int64_t z = (int64_t)floor(fk_rng_uniform((double)year_start[1],
                                              (double)year_start[9998]));
    int64_t t = z * 86400 + (int64_t)floor(fk_rng_uniform(0, 86400));
    int oh = (int)fk_rng_uniform(0, 24), om = (int)fk_rng_uniform(0, 60);
    int sign = fk_rng_uniform(0, 1) < 0.5 ? -1 : 1;
    int zone = (int)fk_rng_uniform(0, 6); /* Z, z, none, +hh:mm, +hhmm, +hh */
    if (zone < 3 || zone == 5) om = zone == 5 ? 0 : om;
    if (zone < 3) oh = om = 0;
    int64_t off = sign * (oh * 3600 + om * 60);
    int64_t local = t + off, lz = floor_div(local, 86400), sod = local - lz * 86400;
    int y, mo, d;
    civil(lz, &y, &mo, &d);
    char sep = "Tt "[(int)fk_rng_uniform(0, 3)];
    int n = snprintf(s, sizeof s, "%04d-%02d-%02d%c%02d:%02d:%02d", y, mo, d,
                     sep, (int)(sod / 3600), (int)(sod / 60 % 60),
                     (int)(sod % 60));
    /* Half the samples get a fraction of 1 to 20 digits. */
    int fd = fk_rng_uniform(0, 1) < 0.5 ? 0 : 1 + (int)fk_rng_uniform(0, 20);
    char frac[32] = "0.";
    for (int k = 0; k < fd; k++) frac[2 + k] = (char)('0' + (int)fk_rng_uniform(0, 10));
    frac[2 + fd] = '\0';
    if (fd) n += snprintf(s + n, sizeof s - (size_t)n, "%s", frac + 1);
    char c = sign < 0 ? '-' : '+';
    switch (zone) {
    case 0: snprintf(s + n, sizeof s - (size_t)n, "Z"); break;
    case 1: snprintf(s + n, sizeof s - (size_t)n, "z"); break;
    case 2: break;
    case 3: snprintf(s + n, sizeof s - (size_t)n, "%c%02d:%02d", c, oh, om); break;
    case 4: snprintf(s + n, sizeof s - (size_t)n, "%c%02d%02d", c, oh, om); break;
    default: snprintf(s + n, sizeof s - (size_t)n, "%c%02d", c, oh); break;
    }
    double v;
    int r = parse(s, &v);
    /* The fraction's own value, as strtod reads it ("C" locale: frenetkit
     * never calls setlocale); the sum rounds once more. */
    double f = fd ? strtod(frac, NULL) : 0;
    double want = (double)t + f;
    /* Both within half an ulp (+ 3e-16 s, + 1e-18 s for digits 19 and
     * 20, which strtod reads and the parser does not) of the exact sum. */
    double tol = fd ? ldexp(fabs(want), -52) + 4e-16 : 0;
    if (r != 0 || !(fabs(v - want) <= tol)) {
      if (bad++ < 5)
        fprintf(stderr, "'%s': got %d %.17g, want %.17g (tol %.3g)\n", s, r,
                v, want, tol);
    }
  }
  CHECK(bad == 0);
}

int main(void) {
  test_known_values();
  test_forms();
  test_rejections();
  test_random_dates();
  return fk_check_failures();
}
