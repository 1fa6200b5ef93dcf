/* track_file.c -- a track table from a file (fk_track_table_read,
 * frenetkit/io/track_table.h): the file read whole, once, then parsed. */
#include "frenetkit/io/track_table.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "NAME: what" (and the system's reason for e != 0) into err. */
static void fail(char *err, size_t errlen, const char *name, const char *what, int e) {
  if (err && errlen) snprintf(err, errlen, "%s: %s%s", name, what, e ? strerror(e) : "");
}

fk_status fk_track_table_read(const char *path, fk_track_format f,
                              size_t min_points, fk_track_table *out,
                              char *err, size_t errlen) {
  const char *name = path ? path : "(null)";
  if (err && errlen) err[0] = '\0';
  if (out) memset(out, 0, sizeof *out);
  if (!path || !out) {
    fail(err, errlen, name, "invalid argument (path or out is NULL)", 0);
    return FK_EINVAL;
  }
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    fail(err, errlen, name, "cannot read: ", errno);
    return FK_EINVAL;
  }
  /* The first 64 KiB are read blind (a directory fails here, with the
   * system's reason). If they fill the buffer, the file's size (C11 has
   * no fstat: fseek + ftell) sizes it once, so a large file is not copied
   * again and again by realloc; a pipe, which cannot seek, doubles. */
  size_t cap = 1 << 16, len = 0;
  char *buf = malloc(cap);
  fk_status st = FK_OK;
  int read_errno = 0, sized = 0;
  while (buf) {
    if (len == cap) {
      size_t want = cap <= SIZE_MAX / 2 ? cap * 2 : 0;
      if (!sized) {
        sized = 1;
        if (fseek(fp, 0, SEEK_END) == 0) {
          long size = ftell(fp);
          if (size >= 0 && (unsigned long)size < SIZE_MAX - 1 &&
              (size_t)size >= cap)
            want = (size_t)size + 1; /* + 1: EOF is seen without a regrow */
          if (fseek(fp, (long)len, SEEK_SET) != 0) {
            read_errno = errno ? errno : EIO;
            break;
          }
        }
      }
      char *b = want ? realloc(buf, want) : NULL;
      if (!b) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = b;
      cap = want;
    }
    errno = 0;
    size_t k = fread(buf + len, 1, cap - len, fp);
    len += k;
    if (k == 0) {
      if (ferror(fp)) read_errno = errno ? errno : EIO;
      break;
    }
  }
  fclose(fp);
  if (!buf) {
    fail(err, errlen, name, "out of memory reading the file", 0);
    st = FK_ENOMEM;
  } else if (read_errno) {
    fail(err, errlen, name, "cannot read: ", read_errno);
    st = FK_EINVAL;
  } else {
    st = fk_track_table_parse(buf, len, path, f, min_points, out, err, errlen);
  }
  free(buf);
  return st;
}
