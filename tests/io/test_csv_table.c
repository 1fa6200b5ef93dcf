/* test_csv_table.c -- reading a poly back through the adapter
 * (fk_vtk_poly_points_info, _array_count, _array_info) and the CLI's CSV
 * table written from it (src/io/csv_table.c).
 *
 * usage: test_csv_table OUTDIR
 *
 * Truths: the read-back must hand out exactly the names, component counts,
 * types and buffers the allocating calls created (pointer identity); the CSV
 * must parse back, with strtod / strtof / strtol, to the very values in the
 * poly (17 digits round-trip a double, 9 a float), under the header the
 * column rules of csv_table.h give; g17_format must write the same
 * characters as glibc's correctly rounded printf("%.17g") on 2 x 10^6
 * random doubles and the hard cases (ties, powers of ten and their
 * neighbours, extremes). Exit status = number of failures.
 */
#define _POSIX_C_SOURCE 200809L

#include "frenetkit/vtk/poly_read.h"
#include "check.h"
#include "csv_table.h"
#include "g17.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { NPTS = 1000 };

static char outdir[4096];

static void test_read_back(void) {
  fk_vtk_type type = FK_VTK_I32;
  const void *data = NULL;
  const char *name = NULL;
  int ncomp = -1;

  CHECK(fk_vtk_poly_array_count(NULL) == 0);
  CHECK(fk_vtk_poly_points_info(NULL, &type, &data) == FK_VTK_EINVAL);
  CHECK(fk_vtk_poly_array_info(NULL, 0, &name, &ncomp, &type, &data) == FK_VTK_EINVAL);

  fk_vtk_poly *p = fk_vtk_poly_create();
  CHECK(p != NULL);
  if (!p) return;
  CHECK(fk_vtk_poly_array_count(p) == 0);
  CHECK(fk_vtk_poly_points_info(p, &type, &data) == FK_VTK_EINVAL);
  CHECK(fk_vtk_poly_status(p) == FK_VTK_EINVAL);
  CHECK(strstr(fk_vtk_poly_error(p), "no points") != NULL);
  CHECK(type == FK_VTK_I32 && data == NULL); /* untouched on failure */

  float *pf = fk_vtk_poly_points_f32(p, 5);
  CHECK(fk_vtk_poly_points_info(p, &type, &data) == FK_VTK_OK);
  CHECK(type == FK_VTK_F32 && data == pf && fk_vtk_poly_status(p) == FK_VTK_OK);
  double *pd = fk_vtk_poly_points(p, 5);
  CHECK(fk_vtk_poly_points_info(p, &type, NULL) == FK_VTK_OK && type == FK_VTK_F64);
  CHECK(fk_vtk_poly_points_info(p, NULL, &data) == FK_VTK_OK && data == pd);

  double *a = fk_vtk_poly_array_f64(p, "t", 1);
  float *b = fk_vtk_poly_array_f32(p, "T", 3);
  unsigned char *c = fk_vtk_poly_array_u8(p, "flag", 1);
  int32_t *d = fk_vtk_poly_array_i32(p, "quaternion", 4);
  const void *want[4] = {a, b, c, d};
  const char *names[4] = {"t", "T", "flag", "quaternion"};
  const int ncomps[4] = {1, 3, 1, 4};
  const fk_vtk_type types[4] = {FK_VTK_F64, FK_VTK_F32, FK_VTK_U8, FK_VTK_I32};
  CHECK(fk_vtk_poly_array_count(p) == 4);
  for (size_t k = 0; k < 4; k++) {
    CHECK(fk_vtk_poly_array_info(p, k, &name, &ncomp, &type, &data) == FK_VTK_OK);
    CHECK(strcmp(name, names[k]) == 0);
    CHECK(ncomp == ncomps[k] && type == types[k] && data == want[k]);
  }
  /* Every output is optional. */
  CHECK(fk_vtk_poly_array_info(p, 2, NULL, NULL, NULL, NULL) == FK_VTK_OK);

  /* The name pointer survives arrays added after it (the vector of slots
   * grows and moves); a replaced array keeps its place, with the new
   * buffer. */
  CHECK(fk_vtk_poly_array_info(p, 0, &name, NULL, NULL, NULL) == FK_VTK_OK);
  const char *t_name = name;
  char more[16];
  for (int k = 0; k < 40; k++) {
    snprintf(more, sizeof more, "extra%d", k);
    CHECK(fk_vtk_poly_array_u8(p, more, 1) != NULL);
  }
  CHECK(strcmp(t_name, "t") == 0);
  double *b2 = fk_vtk_poly_array_f64(p, "T", 2);
  CHECK(fk_vtk_poly_array_count(p) == 44);
  CHECK(fk_vtk_poly_array_info(p, 1, &name, &ncomp, &type, &data) == FK_VTK_OK);
  CHECK(strcmp(name, "T") == 0 && ncomp == 2 && type == FK_VTK_F64 && data == b2);

  /* Out of range: EINVAL, the message names the index, outputs unchanged. */
  name = "unchanged";
  CHECK(fk_vtk_poly_array_info(p, 44, &name, &ncomp, &type, &data) == FK_VTK_EINVAL);
  CHECK(fk_vtk_poly_status(p) == FK_VTK_EINVAL);
  CHECK(strstr(fk_vtk_poly_error(p), "index 44") != NULL);
  CHECK(strcmp(name, "unchanged") == 0);
  fk_vtk_poly_free(p);
}

/* ---- the formatter against printf ---------------------------------------- */

static long g17_bad;

static void g17_check(double x) {
  char got[G17_MAX], want[64];
  int n = g17_format(x, got);
  int m = snprintf(want, sizeof want, "%.17g", x);
  if (n != m || strcmp(got, want) != 0) {
    if (g17_bad < 10) fprintf(stderr, "%a: '%s', printf '%s'\n", x, got, want);
    g17_bad++;
  }
}

static uint64_t rng_state = 0x2545F4914F6CDD1DULL;
static uint64_t rng_bits(void) { /* xorshift64; fixed seed: reproducible */
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 7;
  rng_state ^= rng_state << 17;
  return rng_state;
}

static void test_g17(void) {
  /* Any bit pattern: every exponent, subnormals, NaNs, infinities. */
  for (int i = 0; i < 1000000; i++) {
    uint64_t u = rng_bits();
    double x;
    memcpy(&x, &u, sizeof x);
    g17_check(x);
  }
  /* Full 53-bit mantissas at the magnitudes of a curve's arrays. */
  for (int i = 0; i < 1000000; i++) {
    double x = ldexp((double)(rng_bits() >> 11), -53) *
               pow(10.0, (double)(rng_bits() % 44) - 22);
    g17_check(i % 2 ? -x : x);
  }
  /* Ties: odd / 2^j has exactly j decimals ending in 5; with 18
   * significant digits the 17-digit rounding is a tie (to even). */
  for (int j = 1; j <= 70; j++)
    for (int k = 0; k < 2000; k++)
      g17_check(ldexp((double)((rng_bits() >> (11 + rng_bits() % 40)) | 1), -j));
  g17_check(1 + ldexp(1, -17)); /* 1.00000762939453125: tie, rounds down */
  for (int e = -330; e <= 310; e++) {
    double x = pow(10.0, e);
    g17_check(x);
    g17_check(nextafter(x, 0));
    g17_check(nextafter(x, INFINITY));
  }
  const double special[] = {0.0, -0.0, 1, -1, 0.1, 0.8, 0.5, 2.5e-5,
                            1e-16, 1e17, 99999999999999999.0, 9.9999999999999995e-5,
                            DBL_MAX, -DBL_MAX, DBL_MIN, DBL_TRUE_MIN, DBL_EPSILON,
                            INFINITY, -INFINITY, NAN, 123456789012345680.0,
                            0.0001, 0.00001, 1e16, 12345678901234567.0};
  for (size_t k = 0; k < sizeof special / sizeof special[0]; k++) g17_check(special[k]);
  CHECK(g17_bad == 0);
  char buf[G17_MAX];
  CHECK(g17_format(-0.0, buf) == 2 && strcmp(buf, "-0") == 0);
  CHECK(g17_format(0.8, buf) == 19 && strcmp(buf, "0.80000000000000004") == 0);
}

/* ---- the table ------------------------------------------------------------ */

/* A double for sample i and column j that exercises the formatter: plain
 * decimals, ties, signed zeros, tiny and huge magnitudes. */
static double value(int i, int j) {
  switch ((i + j) % 6) {
  case 0: return (double)i / 7.0 - j;
  case 1: return ldexp(2 * i + 1, -17) * (j % 2 ? -1 : 1); /* ties */
  case 2: return i % 50 == 0 ? -0.0 : 1e-300 * i;
  case 3: return 1e20 * i + j;
  case 4: return sin(i * 0.01 + j);
  default: return (double)i;
  }
}

static const char *table_header =
    "x,y,z,t,T_x,T_y,T_z,quaternion_a,quaternion_b,quaternion_c,quaternion_d,"
    "pair_1,pair_2,speed32,degenerate,id,\"a,b\"\n";

static fk_vtk_poly *table_poly(void) {
  fk_vtk_poly *p = fk_vtk_poly_create();
  double *xyz = fk_vtk_poly_points(p, NPTS);
  double *t = fk_vtk_poly_array_f64(p, "t", 1);
  double *T = fk_vtk_poly_array_f64(p, "T", 3);
  double *q = fk_vtk_poly_array_f64(p, "quaternion", 4);
  double *pair = fk_vtk_poly_array_f64(p, "pair", 2);
  float *s = fk_vtk_poly_array_f32(p, "speed32", 1);
  unsigned char *deg = fk_vtk_poly_array_u8(p, "degenerate", 1);
  int32_t *id = fk_vtk_poly_array_i32(p, "id", 1);
  double *ab = fk_vtk_poly_array_f64(p, "a,b", 1);
  CHECK(xyz && t && T && q && pair && s && deg && id && ab);
  if (!(xyz && t && T && q && pair && s && deg && id && ab)) return p;
  for (int i = 0; i < NPTS; i++) {
    for (int k = 0; k < 3; k++) xyz[3 * i + k] = value(i, k);
    t[i] = value(i, 3);
    for (int k = 0; k < 3; k++) T[3 * i + k] = value(i, 4 + k);
    for (int k = 0; k < 4; k++) q[4 * i + k] = value(i, 7 + k);
    for (int k = 0; k < 2; k++) pair[2 * i + k] = value(i, 11 + k);
    s[i] = (float)value(i, 13) / 3.0f;
    deg[i] = (unsigned char)(i % 256);
    id[i] = (int32_t)(i * 4099 - 2000000);
    ab[i] = value(i, 16);
  }
  return p;
}

static char *slurp(const char *path, size_t *len) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  size_t cap = 1 << 20, n = 0;
  char *b = malloc(cap + 1);
  size_t k;
  while (b && (k = fread(b + n, 1, cap - n, fp)) > 0) {
    n += k;
    if (n == cap) {
      char *c = realloc(b, 2 * cap + 1);
      if (!c) {
        free(b);
        b = NULL;
        break;
      }
      b = c;
      cap *= 2;
    }
  }
  fclose(fp);
  if (b) b[n] = '\0';
  *len = n;
  return b;
}

/* Parse field text f of the row as the column's type and compare with the
 * value in memory, exactly. */
static int field_ok(const char *f, const fk_vtk_poly *p, int col, int i) {
  char *end;
  if (col < 3) {
    const void *d;
    fk_vtk_poly_points_info(p, NULL, &d);
    double v = strtod(f, &end);
    return memcmp(&v, (const double *)d + 3 * i + col, sizeof v) == 0;
  }
  int base = 3;
  for (size_t k = 0; k < fk_vtk_poly_array_count(p); k++) {
    int nc;
    fk_vtk_type type;
    const void *d;
    fk_vtk_poly_array_info(p, k, NULL, &nc, &type, &d);
    if (col < base + nc) {
      size_t at = (size_t)i * (size_t)nc + (size_t)(col - base);
      switch (type) {
      case FK_VTK_F64: {
        double v = strtod(f, &end);
        return memcmp(&v, (const double *)d + at, sizeof v) == 0;
      }
      case FK_VTK_F32: {
        float v = strtof(f, &end);
        return memcmp(&v, (const float *)d + at, sizeof v) == 0;
      }
      case FK_VTK_U8: return strtol(f, &end, 10) == ((const unsigned char *)d)[at];
      case FK_VTK_I32: return strtol(f, &end, 10) == ((const int32_t *)d)[at];
      }
      return 0;
    }
    base += nc;
  }
  return 0;
}

static void test_table(void) {
  char path[4200];
  snprintf(path, sizeof path, "%s/table.csv", outdir);
  fk_vtk_poly *p = table_poly();
  CHECK(csv_table_write(p, path) == 0);
  size_t len = 0;
  char *text = slurp(path, &len);
  CHECK(text != NULL);
  if (!text) {
    fk_vtk_poly_free(p);
    return;
  }
  size_t hl = strlen(table_header);
  CHECK(len > hl && strncmp(text, table_header, hl) == 0);
  CHECK(len > 0 && text[len - 1] == '\n');
  const int ncol = 17;
  int rows = 0, bad = 0;
  char *line = text + hl;
  while (*line) {
    char *nl = strchr(line, '\n');
    if (!nl) break;
    *nl = '\0';
    int col = 0;
    for (char *f = line;; col++) {
      char *comma = strchr(f, ',');
      if (comma) *comma = '\0';
      if (col < ncol && !field_ok(f, p, col, rows) && bad++ < 5)
        fprintf(stderr, "row %d column %d: '%s' does not read back\n", rows, col, f);
      if (!comma) break;
      f = comma + 1;
    }
    CHECK(col + 1 == ncol);
    rows++;
    line = nl + 1;
  }
  CHECK(bad == 0);
  CHECK(rows == NPTS);
  free(text);
  fk_vtk_poly_free(p);
}

static void test_table_errors(void) {
  char path[4200];
  struct stat st;
  /* No poly, or no points: nothing is created. */
  snprintf(path, sizeof path, "%s/none.csv", outdir);
  CHECK(csv_table_write(NULL, path) == -1);
  fk_vtk_poly *p = fk_vtk_poly_create();
  CHECK(csv_table_write(p, path) == -1);
  CHECK(stat(path, &st) != 0);
  /* A missing folder. */
  fk_vtk_poly_points(p, 3);
  snprintf(path, sizeof path, "%s/missing/dir.csv", outdir);
  CHECK(csv_table_write(p, path) == -1);
  /* Points only: the header is x,y,z. */
  const void *d = NULL;
  CHECK(fk_vtk_poly_points_info(p, NULL, &d) == FK_VTK_OK && d != NULL);
  double *xyz = (double *)d; /* the poly's own buffer, as allocated */
  for (int k = 0; xyz && k < 9; k++) xyz[k] = k;
  snprintf(path, sizeof path, "%s/points.csv", outdir);
  CHECK(csv_table_write(p, path) == 0);
  size_t len;
  char *text = slurp(path, &len);
  CHECK(text && strcmp(text, "x,y,z\n0,1,2\n3,4,5\n6,7,8\n") == 0);
  free(text);
  /* A full disk: found when the data are written or the file closed. */
  if (stat("/dev/full", &st) == 0) CHECK(csv_table_write(p, "/dev/full") == -1);
  fk_vtk_poly_free(p);
}

int main(int argc, char **argv) {
  if (argc != 2 || strlen(argv[1]) >= sizeof outdir) {
    fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 1;
  }
  strcpy(outdir, argv[1]);
  if (mkdir(outdir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "%s: cannot create %s: %s\n", argv[0], outdir, strerror(errno));
    return 1;
  }
  test_read_back();
  test_g17();
  test_table();
  test_table_errors();
  return fk_check_failures();
}
