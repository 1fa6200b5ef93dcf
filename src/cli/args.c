#include "args.h"

#include "progress.h"
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int parse_double(const char *opt, const char *s, double *out) {
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end != '\0') {
    message_error("%s '%s' is not a number", opt, s);
    return -1;
  }
  if (!isfinite(v) || errno == ERANGE) {
    message_error("%s '%s' is not a finite number", opt, s);
    return -1;
  }
  *out = v;
  return 0;
}

int parse_size(const char *opt, const char *s, size_t lo, size_t hi,
                  size_t *out) {
  char *end;
  errno = 0;
  if (*s == '-' || *s == '+' || *s == ' ' || *s == '\0') {
    message_error("%s '%s' is not a whole number", opt, s);
    return -1;
  }
  unsigned long long v = strtoull(s, &end, 10);
  if (*end != '\0') {
    message_error("%s '%s' is not a whole number", opt, s);
    return -1;
  }
  if (errno == ERANGE || v < lo || v > hi) {
    message_error("%s '%s' is outside [%zu, %zu]", opt, s, lo, hi);
    return -1;
  }
  *out = (size_t)v;
  return 0;
}

int parse_range(const char *opt, const char *s, double *t0, double *t1) {
  const char *colon = strchr(s, ':');
  if (!colon) {
    message_error("%s '%s' is not of the form T0:T1", opt, s);
    return -1;
  }
  char first[128];
  size_t len = (size_t)(colon - s);
  if (len >= sizeof first) {
    message_error("%s '%s' is too long", opt, s);
    return -1;
  }
  memcpy(first, s, len);
  first[len] = '\0';
  double a, b;
  if (parse_double(opt, first, &a) || parse_double(opt, colon + 1, &b))
    return -1;
  if (!(a < b)) {
    message_error("%s '%s' is %s: T0 must be below T1", opt, s,
                 a == b ? "empty" : "reversed");
    return -1;
  }
  if (!isfinite(b - a)) {
    message_error("%s '%s' is too wide to sample", opt, s);
    return -1;
  }
  *t0 = a;
  *t1 = b;
  return 0;
}

const char *option_value(int argc, char **argv, int *i) {
  if (*i + 1 >= argc) {
    message_error("option %s needs a value", argv[*i]);
    return NULL;
  }
  return argv[++*i];
}

int cli_parse_list(const char *opt, const char *s, double *out, int n) {
  char buf[512], label[640];
  const char *p = s;
  int k;
  size_t len = strlen(s);
  if (len >= sizeof buf) {
    message_error("%s '%.40s...' is too long", opt, s);
    return -1;
  }
  for (k = 0; k < n; k++) {
    const char *comma = strchr(p, ',');
    size_t piece = comma ? (size_t)(comma - p) : strlen(p);
    if (k == n - 1 && comma) {
      int count = n + 1;
      for (comma = strchr(comma + 1, ','); comma; comma = strchr(comma + 1, ',')) count++;
      message_error("%s '%s' has %d numbers, want %d (comma-separated)", opt, s, count, n);
      return -1;
    }
    if (k < n - 1 && !comma) {
      message_error("%s '%s' has %d number%s, want %d (comma-separated)", opt, s, k + 1,
                   k ? "s" : "", n);
      return -1;
    }
    memcpy(buf, p, piece);
    buf[piece] = '\0';
    snprintf(label, sizeof label, "%s '%s': number %d,", opt, s, k + 1);
    if (parse_double(label, buf, &out[k])) return -1;
    p += piece + 1;
  }
  return 0;
}

int cli_wants_help(int argc, char **argv) {
  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) return 1;
  return 0;
}
