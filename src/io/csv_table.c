/* csv_table.c -- the per-sample CSV table (csv_table.h); its Float64
 * values are formatted by g17.h, 6.7x faster than printf's "%.17g". */
#include "csv_table.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/vtk/poly_read.h"
#include "g17.h"
#include "message.h"

/* ---- the table ------------------------------------------------------------ */

/* One column: component `comp` of an array of `ncomp` per point. */
typedef struct column {
  const void *data;
  fk_vtk_type type;
  int ncomp, comp;
} column;

static char *put_value(char *w, const column *c, size_t i) {
  size_t k = i * (size_t)c->ncomp + (size_t)c->comp;
  switch (c->type) {
  case FK_VTK_F64: return w + g17_format(((const double *)c->data)[k], w);
  case FK_VTK_F32:
    return w + snprintf(w, G17_MAX, "%.9g", (double)((const float *)c->data)[k]);
  case FK_VTK_U8: {
    unsigned v = ((const unsigned char *)c->data)[k];
    if (v >= 100) *w++ = (char)('0' + v / 100);
    if (v >= 10) *w++ = (char)('0' + v / 10 % 10);
    *w++ = (char)('0' + v % 10);
    return w;
  }
  case FK_VTK_I32:
    return w + snprintf(w, G17_MAX, "%ld", (long)((const int32_t *)c->data)[k]);
  }
  return w;
}

static const char *suffix(int ncomp, int comp, char *tmp, size_t n) {
  static const char *xyz[3] = {"x", "y", "z"}, *abcd[4] = {"a", "b", "c", "d"};
  if (ncomp == 3) return xyz[comp];
  if (ncomp == 4) return abcd[comp];
  snprintf(tmp, n, "%d", comp + 1);
  return tmp;
}

static void put_name(FILE *fp, const char *name, const char *sfx, int first) {
  int quote = strchr(name, ',') != NULL;
  fprintf(fp, "%s%s%s%s%s%s", first ? "" : ",", quote ? "\"" : "", name,
          sfx ? "_" : "", sfx ? sfx : "", quote ? "\"" : "");
}

/* The columns of curve (points first), allocated; NULL after a message. */
static column *columns_of(const fk_vtk_poly *curve, const char *path, size_t *ncol) {
  fk_vtk_type pt;
  const void *pd;
  if (!curve || fk_vtk_poly_points_info(curve, &pt, &pd) != FK_VTK_OK) {
    message_error("cannot write '%s': the polydata has no points", path);
    return NULL;
  }
  size_t na = fk_vtk_poly_array_count(curve), n = 3;
  for (size_t k = 0; k < na; k++) {
    int nc;
    if (fk_vtk_poly_array_info(curve, k, NULL, &nc, NULL, NULL) != FK_VTK_OK) {
      message_error("cannot write '%s': %s", path, fk_vtk_poly_error(curve));
      return NULL;
    }
    n += (size_t)nc;
  }
  column *c = malloc(n * sizeof *c);
  if (!c) {
    message_error("cannot write '%s': out of memory", path);
    return NULL;
  }
  for (int j = 0; j < 3; j++) c[j] = (column){pd, pt, 3, j};
  size_t j = 3;
  for (size_t k = 0; k < na; k++) {
    const void *d;
    fk_vtk_type t;
    int nc;
    fk_vtk_poly_array_info(curve, k, NULL, &nc, &t, &d);
    for (int comp = 0; comp < nc; comp++) c[j++] = (column){d, t, nc, comp};
  }
  *ncol = n;
  return c;
}

static void write_header(FILE *fp, const fk_vtk_poly *curve) {
  fputs("x,y,z", fp);
  for (size_t k = 0; k < fk_vtk_poly_array_count(curve); k++) {
    const char *name;
    int nc;
    char tmp[16];
    fk_vtk_poly_array_info(curve, k, &name, &nc, NULL, NULL);
    for (int comp = 0; comp < nc; comp++)
      put_name(fp, name, nc == 1 ? NULL : suffix(nc, comp, tmp, sizeof tmp), 0);
  }
  fputc('\n', fp);
}

int csv_table_write(const fk_vtk_poly *curve, const char *path) {
  size_t ncol = 0;
  column *col = columns_of(curve, path, &ncol);
  if (!col) return -1;
  /* Rows go through our own buffer, flushed when less than a row's worst
   * case (G17_MAX per column) is left. */
  size_t row_max = ncol * (G17_MAX + 1) + 1;
  size_t cap = row_max > (1 << 20) ? 2 * row_max : (size_t)1 << 20;
  char *buf = malloc(cap);
  FILE *fp = buf ? fopen(path, "wb") : NULL;
  if (!fp) {
    message_error("cannot create '%s': %s", path, buf ? strerror(errno) : "out of memory");
    free(buf);
    free(col);
    return -1;
  }
  write_header(fp, curve);
  size_t n = fk_vtk_poly_npoints(curve), used = 0;
  int bad = 0;
  for (size_t i = 0; i < n && !bad; i++) {
    char *w = buf + used;
    for (size_t j = 0; j < ncol; j++) {
      w = put_value(w, &col[j], i);
      *w++ = j + 1 < ncol ? ',' : '\n';
    }
    used = (size_t)(w - buf);
    if (cap - used < row_max || i + 1 == n) {
      bad = fwrite(buf, 1, used, fp) != used;
      used = 0;
    }
  }
  int e = errno;
  if (ferror(fp)) bad = 1;
  if (fclose(fp) != 0 && !bad) {
    bad = 1;
    e = errno;
  }
  free(buf);
  free(col);
  if (bad) {
    message_error("cannot write '%s': %s", path, strerror(e));
    return -1;
  }
  return 0;
}
