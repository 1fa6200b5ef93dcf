/* iso8601.c -- ISO 8601 / RFC 3339 date-times to seconds since 1970; see
 * frenetkit/io/iso8601.h for the accepted forms and the ranges.
 *
 * The text is read by fixed positions (RFC 3339's date-time has fixed-width
 * fields up to the seconds), the calendar is integer arithmetic, and the
 * only floating-point operations are the fraction's one division and the
 * final addition. */
#include "frenetkit/io/iso8601.h"

#include <stdint.h>

/* The value of the n digits at s, or -1 if any is not an ASCII digit. */
static int digits(const char *s, int n) {
  int v = 0;
  for (int i = 0; i < n; i++) {
    if (s[i] < '0' || s[i] > '9') return -1;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

static int is_leap(int64_t y) {
  return y % 4 == 0 && (y % 100 != 0 || y % 400 == 0);
}

static int month_days(int64_t y, int m) {
  static const int len[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : len[m - 1];
}

/* Days from 1970-01-01 to y-m-d (proleptic Gregorian), Hinnant's
 * days_from_civil: years are shifted to start on March 1, so the leap day
 * is the last of its year; an era is 400 years = 146097 days. */
static int64_t days_from_civil(int64_t y, int m, int d) {
  y -= m <= 2;
  int64_t era = (y >= 0 ? y : y - 399) / 400;
  int64_t yoe = y - era * 400;                              /* [0, 399] */
  int64_t doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1; /* [0, 365] */
  int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;      /* [0, 146096] */
  return era * 146097 + doe - 719468;
}

/* Is day z (days from 1970-01-01) the last day of its month? Hinnant's
 * civil_from_days for the day after, whose day of the month must be 1. */
static int last_of_month(int64_t z) {
  z += 1 + 719468;
  int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  int64_t doe = z - era * 146097;
  int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  int64_t mp = (5 * doy + 2) / 153;
  return doy - (153 * mp + 2) / 5 + 1 == 1;
}

/* 10^k, exact in binary64 for 0 <= k <= 22 (5^22 < 2^53). */
static double p10(int k) {
  static const double t[19] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,
                               1e7,  1e8,  1e9,  1e10, 1e11, 1e12, 1e13,
                               1e14, 1e15, 1e16, 1e17, 1e18};
  return t[k];
}

static int64_t floor_div(int64_t a, int64_t b) {
  int64_t q = a / b;
  return q * b > a ? q - 1 : q;
}

int fk_iso8601_parse(const char *s, size_t len, double *seconds) {
  if (!s || !seconds || len < 19) return -1;
  if (s[4] != '-' || s[7] != '-' || s[13] != ':' || s[16] != ':') return -1;
  if (s[10] != 'T' && s[10] != 't' && s[10] != ' ') return -1;
  int y = digits(s, 4), mo = digits(s + 5, 2), d = digits(s + 8, 2);
  int h = digits(s + 11, 2), mi = digits(s + 14, 2), sec = digits(s + 17, 2);
  if (y < 0 || mo < 1 || mo > 12 || d < 1 || d > month_days(y, mo)) return -1;
  if (h < 0 || h > 24 || mi < 0 || mi > 59 || sec < 0 || sec > 60) return -1;

  /* Fraction: the first 18 digits as m / 10^k (m < 10^18, and 10^k is
   * exact in binary64 for k <= 22); later digits are checked, not used. */
  size_t i = 19;
  uint64_t m = 0;
  int k = 0, frac_zero = 1;
  if (i < len && s[i] == '.') {
    size_t first = ++i;
    for (; i < len && s[i] >= '0' && s[i] <= '9'; i++) {
      if (s[i] != '0') frac_zero = 0;
      if (k < 18) m = m * 10 + (uint64_t)(s[i] - '0'), k++;
    }
    if (i == first) return -1;
  }
  if (h == 24 && (mi != 0 || sec != 0 || !frac_zero)) return -1;

  /* Zone: Z, or +-hh[[:]mm]; nothing is UTC. */
  int64_t off = 0;
  if (i < len && (s[i] == 'Z' || s[i] == 'z')) {
    i++;
  } else if (i < len && (s[i] == '+' || s[i] == '-')) {
    int sign = s[i] == '-' ? -1 : 1;
    i++;
    if (len - i < 2) return -1;
    int oh = digits(s + i, 2), om = 0;
    i += 2;
    if (i < len) {
      if (s[i] == ':') i++;
      if (len - i < 2) return -1;
      om = digits(s + i, 2);
      i += 2;
    }
    if (oh < 0 || oh > 23 || om < 0 || om > 59) return -1;
    off = sign * (oh * 3600 + om * 60);
  }
  if (i != len) return -1;

  int64_t t = days_from_civil(y, mo, d) * 86400 + h * 3600 + mi * 60 + sec -
              off;
  if (sec == 60) {
    /* A leap second only at 23:59:60 UTC on a month's last day: the
     * second before it, t - 1, is 23:59:59 UTC of that day. */
    int64_t u = t - 1, day = floor_div(u, 86400);
    if (u - day * 86400 != 86399 || !last_of_month(day)) return -1;
  }
  /* |t| < 2^39, exact in a double: one rounding in the division (two if
   * m > 2^53) and one in the sum. */
  double f = k > 0 ? (double)m / p10(k) : 0.0;
  *seconds = (double)t + f;
  return 0;
}
