/* test_track_table.c -- track tables: every format with and without time,
 * detection, NoLimits 2's axes mapped to z-up, ISO 8601 times, every error
 * with its exact message and line, CRLF / BOM / comments, files.
 *
 * Truths: the values a row must give are the C literals of its text (the
 * parser must round exactly as strtod does, checked bit for bit on 3 x 10^5
 * random numbers and at midpoints); the NoLimits 2 map (x, y, z) -> (x, -z, y) of the header,
 * applied by hand; messages and lines as the header documents them. */
#define _POSIX_C_SOURCE 200809L

#include "frenetkit/io/track_table.h"
#include "check.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char err[512];

static fk_status parse(const char *text, fk_track_format f, size_t min,
                       fk_track_table *t) {
  return fk_track_table_parse(text, strlen(text), "t.csv", f, min, t, err,
                              sizeof err);
}

static int vec_eq(fk_vec3 a, double x, double y, double z) {
  return a.x == x && a.y == y && a.z == z;
}

/* The parse must fail with exactly this message and leave *t empty. */
static void expect_error(const char *text, fk_track_format f, size_t min,
                         const char *want) {
  fk_track_table t;
  fk_status s = parse(text, f, min, &t);
  CHECK(s == FK_EINVAL);
  CHECK(t.n == 0 && t.p == NULL && t.line == NULL && t.time == NULL);
  if (strcmp(err, want) != 0) {
    fprintf(stderr, "message\n  got:  %s\n  want: %s\n", err, want);
    CHECK(!"message as documented");
  }
  fk_track_table_free(&t);
}

static void test_xyz(void) {
  fk_track_table t;
  CHECK(parse("x,y,z\n0,0,0\n1,0.5,0.25\n2,1,-0.5\n", FK_TRACK_AUTO, 3, &t) ==
        FK_OK);
  CHECK(t.format == FK_TRACK_XYZ && t.n == 3 && !t.has_time && !t.time);
  CHECK(!t.front && !t.left && !t.up);
  CHECK(vec_eq(t.p[0], 0, 0, 0) && vec_eq(t.p[1], 1, 0.5, 0.25) &&
        vec_eq(t.p[2], 2, 1, -0.5));
  CHECK(t.line[0] == 2 && t.line[1] == 3 && t.line[2] == 4);
  fk_track_table_free(&t);
  CHECK(t.p == NULL && t.n == 0);

  /* t or time, any case, explicit format; no newline after the last row. */
  const char *timed[] = {"t,x,y,z\n0.5,1,2,3\n1.5,4,5,6",
                         "Time,X,Y,Z\n0.5,1,2,3\n1.5,4,5,6\n"};
  for (int k = 0; k < 2; k++) {
    CHECK(parse(timed[k], FK_TRACK_XYZ, 2, &t) == FK_OK);
    CHECK(t.format == FK_TRACK_XYZ && t.n == 2 && t.has_time);
    CHECK(t.time && t.time[0] == 0.5 && t.time[1] == 1.5);
    CHECK(vec_eq(t.p[0], 1, 2, 3) && vec_eq(t.p[1], 4, 5, 6));
    fk_track_table_free(&t);
  }

  /* len is honoured: the text need not end where the string does. */
  const char *cut = "x,y,z\n1,2,34";
  CHECK(fk_track_table_parse(cut, strlen(cut) - 1, "t.csv", FK_TRACK_AUTO, 1,
                             &t, err, sizeof err) == FK_OK);
  CHECK(t.n == 1 && vec_eq(t.p[0], 1, 2, 3));
  fk_track_table_free(&t);
}

static void test_geodetic(void) {
  fk_track_table t;
  /* Poles and longitudes beyond 180 are accepted as read. */
  CHECK(parse("lat,lon,h\n90,0,10\n47.37,8.54,408\n-90,370,-5\n",
              FK_TRACK_AUTO, 3, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_GEODETIC && t.n == 3 && !t.has_time);
  CHECK(vec_eq(t.p[0], 90, 0, 10) && vec_eq(t.p[1], 47.37, 8.54, 408) &&
        vec_eq(t.p[2], -90, 370, -5));
  fk_track_table_free(&t);

  const char *timed[] = {"time,lat,lon,h\n0,1,2,3\n2,1,2,4\n",
                         "T,LAT,LON,H\n0,1,2,3\n2,1,2,4\n"};
  for (int k = 0; k < 2; k++) {
    CHECK(parse(timed[k], FK_TRACK_GEODETIC, 2, &t) == FK_OK);
    CHECK(t.format == FK_TRACK_GEODETIC && t.has_time && t.n == 2);
    CHECK(t.time[0] == 0 && t.time[1] == 2 && vec_eq(t.p[1], 1, 2, 4));
    fk_track_table_free(&t);
  }
}

/* The header and first rows of a track spline exported by NoLimits 2
 * Professional (tab-separated, quoted header, six decimals). */
static const char nl2_text[] =
    "\"No.\"\t\"PosX\"\t\"PosY\"\t\"PosZ\"\t\"FrontX\"\t\"FrontY\"\t\"FrontZ\"\t"
    "\"LeftX\"\t\"LeftY\"\t\"LeftZ\"\t\"UpX\"\t\"UpY\"\t\"UpZ\"\r\n"
    "1\t-290.606498\t10.777089\t29.620222\t-0.997019\t-0.043619\t0.063648\t"
    "0.063708\t-0.000000\t0.997969\t-0.043531\t0.999048\t0.002779\r\n"
    "2\t-292.603033\t10.700273\t29.697521\t-0.999306\t-0.036561\t-0.007144\t"
    "-0.007087\t-0.001686\t0.999973\t-0.036572\t0.999330\t0.001425\r\n"
    "3\t-294.595254\t10.625287\t29.557128\t-0.989779\t-0.039035\t-0.137166\t"
    "-0.137124\t-0.003764\t0.990547\t-0.039182\t0.999231\t-0.001627\r\n";

static fk_vec3 cross(fk_vec3 a, fk_vec3 b) {
  fk_vec3 c = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
               a.x * b.y - a.y * b.x};
  return c;
}

static void test_nl2(void) {
  fk_track_table t;
  CHECK(parse(nl2_text, FK_TRACK_AUTO, 3, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_NL2 && t.n == 3 && !t.has_time && !t.time);
  CHECK(t.line[0] == 2 && t.line[2] == 4);
  /* (x, y, z)_nl2 -> (x, -z, y): row 1 by hand. */
  CHECK(vec_eq(t.p[0], -290.606498, -29.620222, 10.777089));
  CHECK(vec_eq(t.front[0], -0.997019, -0.063648, -0.043619));
  CHECK(vec_eq(t.left[0], 0.063708, -0.997969, -0.000000));
  CHECK(vec_eq(t.up[0], -0.043531, -0.002779, 0.999048));
  CHECK(vec_eq(t.p[2], -294.595254, -29.557128, 10.625287));
  for (size_t i = 0; i < t.n; i++) {
    /* Right-handed after the map: front x left = up to the rounding of six
     * decimals (each component within 5e-7, so a cross-product component
     * within 2 * sqrt(3) * 5e-7 = 1.8e-6 of the exact frame's; 3e-6
     * leaves room for NoLimits 2's single precision). */
    fk_vec3 c = cross(t.front[i], t.left[i]);
    CHECK_NEAR(c.x, t.up[i].x, 3e-6);
    CHECK_NEAR(c.y, t.up[i].y, 3e-6);
    CHECK_NEAR(c.z, t.up[i].z, 3e-6);
    /* Row 1's track is nearly level and upright: up is nearly +z. */
    CHECK(t.up[i].z > 0.999);
  }
  fk_track_table_free(&t);

  /* An exact frame, comma-separated and unquoted: level track heading
   * along NoLimits 2's -z, left -x, up +y. Mapped: front +y, left -x,
   * up +z, and (0,1,0) x (-1,0,0) = (0,0,1) exactly. */
  CHECK(parse("No.,PosX,PosY,PosZ,FrontX,FrontY,FrontZ,LeftX,LeftY,LeftZ,UpX,"
              "UpY,UpZ\n1,1,2,3,0,0,-1,-1,0,0,0,1,0\n",
              FK_TRACK_NL2, 1, &t) == FK_OK);
  CHECK(t.n == 1 && vec_eq(t.p[0], 1, -3, 2));
  CHECK(vec_eq(t.front[0], 0, 1, 0) && vec_eq(t.left[0], -1, 0, 0) &&
        vec_eq(t.up[0], 0, 0, 1));
  fk_vec3 c = cross(t.front[0], t.left[0]);
  CHECK(vec_eq(c, t.up[0].x, t.up[0].y, t.up[0].z));
  fk_track_table_free(&t);
}

static const char nl2_hdr[] =
    "No.,PosX,PosY,PosZ,FrontX,FrontY,FrontZ,LeftX,LeftY,LeftZ,UpX,UpY,UpZ\n";

static void test_nl2_errors(void) {
  char text[512];
  /* A zero front vector (as some converters write): not a frame. */
  snprintf(text, sizeof text, "%s1,0,0,0,0,0,0,-1,0,0,0,1,0\n", nl2_hdr);
  expect_error(text, FK_TRACK_AUTO, 1,
               "t.csv:2: front, left, up are not an orthonormal right-handed "
               "frame: defect 1 > 1e-05 (|front| = |left| = 1, front . left = "
               "0, front x left = up)");
  /* Left-handed: up reversed. */
  snprintf(text, sizeof text, "%s1,0,0,0,0,0,-1,-1,0,0,0,-1,0\n", nl2_hdr);
  expect_error(text, FK_TRACK_AUTO, 1,
               "t.csv:2: front, left, up are not an orthonormal right-handed "
               "frame: defect 2 > 1e-05 (|front| = |left| = 1, front . left = "
               "0, front x left = up)");
  /* 12 fields. */
  snprintf(text, sizeof text, "%s1,0,0,0,0,0,-1,-1,0,0,0,1\n", nl2_hdr);
  expect_error(text, FK_TRACK_AUTO, 1,
               "t.csv:2: 12 fields, expected 13 (the header's columns)");
  /* A repeated position with a different frame is returned as read
   * (track_fixes.h merges it). */
  snprintf(text, sizeof text,
           "%s1,5,6,7,0,0,-1,-1,0,0,0,1,0\n2,5,6,7,1,0,0,0,0,-1,0,1,0\n",
           nl2_hdr);
  fk_track_table t;
  CHECK(parse(text, FK_TRACK_AUTO, 2, &t) == FK_OK);
  CHECK(t.n == 2 && vec_eq(t.p[0], 5, -7, 6) && vec_eq(t.p[1], 5, -7, 6));
  CHECK(vec_eq(t.front[1], 1, 0, 0) && t.line[1] == 3);
  fk_track_table_free(&t);
}

static void test_detection_and_header_errors(void) {
  expect_error("x,y,z\n1,2,3\n", FK_TRACK_GEODETIC, 1,
               "t.csv:1: the header 'x,y,z' does not fit the geodetic format: "
               "expected lat,lon,h or time,lat,lon,h");
  expect_error("# made by hand\nlat,lon,h\n1,2,3\n", FK_TRACK_XYZ, 1,
               "t.csv:2: the header 'lat,lon,h' does not fit the xyz format: "
               "expected x,y,z or t,x,y,z");
  expect_error("x,y,z\n1,2,3\n", FK_TRACK_NL2, 1,
               "t.csv:1: the header 'x,y,z' does not fit the nl2 format: "
               "expected \"No.\" \"PosX\" \"PosY\" \"PosZ\" \"FrontX\" "
               "\"FrontY\" \"FrontZ\" \"LeftX\" \"LeftY\" \"LeftZ\" \"UpX\" "
               "\"UpY\" \"UpZ\" (tab-separated)");
  expect_error("a,b,c\n1,2,3\n", FK_TRACK_AUTO, 1,
               "t.csv:1: cannot tell the format from the header 'a,b,c': "
               "expected x,y,z or t,x,y,z (xyz), lat,lon,h or time,lat,lon,h "
               "(geodetic), or \"No.\" \"PosX\" ... \"UpZ\" (nl2, NoLimits 2's "
               "track spline)");
  /* A data row where the header should be. */
  expect_error("1,2,3\n4,5,6\n", FK_TRACK_XYZ, 1,
               "t.csv:1: the header '1,2,3' does not fit the xyz format: "
               "expected x,y,z or t,x,y,z");
  /* Columns in another order are not guessed at. */
  expect_error("x,z,y\n1,2,3\n", FK_TRACK_XYZ, 1,
               "t.csv:1: the header 'x,z,y' does not fit the xyz format: "
               "expected x,y,z or t,x,y,z");
  /* Tab-separated xyz is detected too. */
  fk_track_table t;
  CHECK(parse("x\ty\tz\n1\t2\t3\n", FK_TRACK_AUTO, 1, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_XYZ && vec_eq(t.p[0], 1, 2, 3));
  fk_track_table_free(&t);
}

static void test_row_errors(void) {
  expect_error("x,y,z\n1,2,3\n4,5\n", FK_TRACK_AUTO, 1,
               "t.csv:3: 2 fields, expected 3 (the header's columns)");
  expect_error("x,y,z\n1,2,3,4\n", FK_TRACK_AUTO, 1,
               "t.csv:2: 4 fields, expected 3 (the header's columns)");
  expect_error("x,y,z\n\n# c\n1,abc,3\n", FK_TRACK_AUTO, 1,
               "t.csv:4: field 2 (y) 'abc' is not a number");
  expect_error("x,y,z\n1,2,3x\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 3 (z) '3x' is not a number");
  expect_error("x,y,z\n1,,3\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 2 (y) is empty");
  expect_error("x,y,z\n1,2,\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 3 (z) is empty");
  expect_error("x,y,z\ninf,2,3\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 1 (x) 'inf' is not finite");
  expect_error("x,y,z\n1,nan,3\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 2 (y) 'nan' is not finite");
  expect_error("time,x,y,z\n0,1,2,3\n1,1e999,2,3\n", FK_TRACK_AUTO, 1,
               "t.csv:3: field 2 (x) '1e999' is not finite");
  expect_error("Time,lat,lon,h\n0,1,2,3\n1,90.5,2,3\n", FK_TRACK_AUTO, 1,
               "t.csv:3: latitude '90.5' is outside [-90, 90]");
  expect_error("lat,lon,h\n-90.000001,2,3\n", FK_TRACK_AUTO, 1,
               "t.csv:2: latitude '-90.000001' is outside [-90, 90]");
  /* Underflow is the nearest double, not an error. */
  fk_track_table t;
  CHECK(parse("x,y,z\n1e-400,2,3\n", FK_TRACK_AUTO, 1, &t) == FK_OK);
  CHECK(t.p[0].x == 0);
  fk_track_table_free(&t);
}

/* Equal and backward times and repeated points are not the parser's
 * business (track_table.h, "Not checked here"): they come back as read, in
 * file order, every other check unchanged. */
static void test_order_kept(void) {
  fk_track_table t;
  /* Equal times, with a comment between: both rows, lines as in the file. */
  CHECK(parse("t,x,y,z\n0,0,0,0\n1.5,1,0,0\n# pause\n1.50,2,0,0\n",
              FK_TRACK_AUTO, 1, &t) == FK_OK);
  CHECK(t.n == 3 && t.time[1] == 1.5 && t.time[2] == 1.5);
  CHECK(t.line[1] == 3 && t.line[2] == 5 && vec_eq(t.p[2], 2, 0, 0));
  fk_track_table_free(&t);
  /* Time going back. */
  CHECK(parse("time,lat,lon,h\n2,1,2,3\n1,1,2,4\n", FK_TRACK_AUTO, 1, &t) ==
        FK_OK);
  CHECK(t.n == 2 && t.time[0] == 2 && t.time[1] == 1);
  fk_track_table_free(&t);
  /* Repeated points: xyz, -0 and 0, geodetic, a pole, with times. */
  const char *repeats[] = {"x,y,z\n0,0,0\n1,2,3\n\n1,2,3\n",
                           "x,y,z\n0,1,2\n-0,1,2\n",
                           "lat,lon,h\n10,20,30\n10,20,30\n",
                           "lat,lon,h\n90,0,5\n90,45,5\n",
                           "t,x,y,z\n0,1,1,1\n1,1,1,1\n"};
  const size_t nrows[] = {3, 2, 2, 2, 2};
  for (int k = 0; k < 5; k++) {
    CHECK(parse(repeats[k], FK_TRACK_AUTO, 1, &t) == FK_OK);
    CHECK(t.n == nrows[k]);
    fk_track_table_free(&t);
  }
  CHECK(parse("x,y,z\n0,0,0\n1,0,0\n0,0,0\n", FK_TRACK_AUTO, 3, &t) == FK_OK);
  fk_track_table_free(&t);
  /* The other checks still hold on such rows. */
  expect_error("t,x,y,z\n1,0,0,0\n0,0,0,0\n0,0,x,0\n", FK_TRACK_AUTO, 1,
               "t.csv:4: field 3 (y) 'x' is not a number");
}

static void test_counts(void) {
  expect_error("x,y,z\n0,0,0\n1,0,0\n2,0,0\n", FK_TRACK_AUTO, 5,
               "t.csv: 3 points found, at least 5 needed");
  expect_error("x,y,z\n", FK_TRACK_AUTO, 2,
               "t.csv: 0 points found, at least 2 needed");
  /* min_points 0 means 1: never an empty table. */
  expect_error("x,y,z\n# nothing\n", FK_TRACK_AUTO, 0,
               "t.csv: 0 points found, at least 1 needed");
  expect_error("", FK_TRACK_AUTO, 1,
               "t.csv: empty file: no header (expected x,y,z or t,x,y,z "
               "(xyz), lat,lon,h or time,lat,lon,h (geodetic), or \"No.\" "
               "\"PosX\" ... \"UpZ\" (nl2, NoLimits 2's track spline))");
  expect_error("\xEF\xBB\xBF\r\n# only comments\r\n   \r\n", FK_TRACK_XYZ, 1,
               "t.csv: empty file: no header (expected x,y,z or t,x,y,z)");
  fk_track_table t;
  CHECK(parse("x,y,z\n0,0,0\n1,0,0\n2,0,0\n", FK_TRACK_AUTO, 3, &t) == FK_OK);
  CHECK(t.n == 3);
  fk_track_table_free(&t);
}

static void test_text_forms(void) {
  /* BOM, CRLF, comments (also indented), blank lines, spaces, quotes. */
  const char *text =
      "\xEF\xBB\xBF# exported by hand\r\n\r\n x , y , \"z\" \r\n"
      "  # a comment\r\n 1 , 2 , 3 \r\n\"4\",\" 5 \",6\r\n\t\r\n7,8,9";
  fk_track_table t;
  CHECK(parse(text, FK_TRACK_AUTO, 3, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_XYZ && t.n == 3);
  CHECK(vec_eq(t.p[0], 1, 2, 3) && vec_eq(t.p[1], 4, 5, 6) &&
        vec_eq(t.p[2], 7, 8, 9));
  CHECK(t.line[0] == 5 && t.line[1] == 6 && t.line[2] == 8);
  fk_track_table_free(&t);
  /* Line numbers in errors count CRLF lines the same way. */
  expect_error("\xEF\xBB\xBFx,y,z\r\n1,2,3\r\n1,2\r\n", FK_TRACK_AUTO, 1,
               "t.csv:3: 2 fields, expected 3 (the header's columns)");
  /* No name: "(input)". */
  CHECK(fk_track_table_parse("a\n", 2, NULL, FK_TRACK_XYZ, 1, &t, err,
                             sizeof err) == FK_EINVAL);
  CHECK(strncmp(err, "(input):1: ", 11) == 0);
  /* A short error buffer is truncated and terminated. */
  char small[8];
  CHECK(fk_track_table_parse("a\n", 2, "t.csv", FK_TRACK_XYZ, 1, &t, small,
                             sizeof small) == FK_EINVAL);
  CHECK(strcmp(small, "t.csv:1") == 0);
}

/* Random decimals, written as people and programs write them, must come
 * back as the same double strtod gives on the field alone (bit for bit):
 * the reader hands each whole field, trimmed and unquoted, to strtod, and
 * nothing of its neighbours. */
static void test_numbers_round_like_strtod(void) {
  enum { N = 100000 };
  size_t cap = (size_t)N * 3 * 40 + 16;
  char *text = malloc(cap);
  char(*s)[40] = malloc(sizeof *s * N * 3);
  CHECK(text && s);
  if (!text || !s) return;
  fk_rng_seed(20240611);
  size_t len = (size_t)snprintf(text, cap, "x,y,z\n");
  for (int i = 0; i < N * 3; i++) {
    int digits = 1 + (int)fk_rng_uniform(0, 18.999);
    int e = (int)fk_rng_uniform(-40, 40);
    double x = fk_rng_uniform(-1, 1) * pow(10.0, e);
    switch (i % 4) {
    case 0: /* 1.234e-05, sometimes with a + */
      snprintf(s[i], sizeof s[i], (i / 4) % 2 ? "%+.*e" : "%.*e", digits - 1,
               x);
      break;
    case 1: /* fixed point, magnitudes 1e-15 .. 1e15 (fits in s[i]) */
      snprintf(s[i], sizeof s[i], "%.*f", digits % 10, x / pow(10.0, e - e % 16));
      break;
    case 2: snprintf(s[i], sizeof s[i], "%.*g", digits, x); break;
    default: snprintf(s[i], sizeof s[i], "%.17g", x); break;
    }
    len += (size_t)snprintf(text + len, cap - len, "%s%c", s[i],
                            i % 3 == 2 ? '\n' : ',');
  }
  fk_track_table t;
  fk_status st = fk_track_table_parse(text, len, "random", FK_TRACK_XYZ, 1,
                                      &t, err, sizeof err);
  /* Two random rows could repeat only if all three numbers did. */
  CHECK(st == FK_OK);
  if (st != FK_OK) fprintf(stderr, "%s\n", err);
  int bad = 0;
  for (size_t i = 0; st == FK_OK && i < t.n; i++) {
    const double *got = &t.p[i].x;
    for (int k = 0; k < 3; k++) {
      double want = strtod(s[3 * i + (size_t)k], NULL);
      if (memcmp(&got[k], &want, sizeof want) != 0 && bad++ < 5)
        fprintf(stderr, "'%s' -> %.17g, strtod %.17g\n", s[3 * i + (size_t)k],
                got[k], want);
    }
  }
  CHECK(bad == 0);
  if (st == FK_OK) CHECK(t.n == N);
  fk_track_table_free(&t);
  free(text);
  free(s);

  /* Midpoints between doubles and their neighbours, where a rounding
   * taken twice would go wrong: 2^53 + 1 (midpoint of 2^53 and 2^53 + 2),
   * 1 + 2^-53 written out, and numbers one digit off them. */
  const char *hard[] = {"9007199254740993",  "9007199254740993.5",
                        "9007199254740992.9", "9007199254740995",
                        "1.00000000000000011102230246251565404236316680908203125",
                        "1.0000000000000001110223024625156540",
                        "1.0000000000000001110223024625156541",
                        "0.1", "0.30000000000000004", "123456789012345678",
                        "1.7976931348623157e308", "2.2250738585072014e-308",
                        "4.9e-324", "1e23", "8.589973e9", "-0.000000",
                        "5e-324", "1.0000000000000002", "0.99999999999999989"};
  for (size_t k = 0; k < sizeof hard / sizeof hard[0]; k++) {
    char row[200];
    snprintf(row, sizeof row, "x,y,z\n%s,0,0\n", hard[k]);
    CHECK(parse(row, FK_TRACK_XYZ, 1, &t) == FK_OK);
    double want = strtod(hard[k], NULL);
    if (t.n == 1 && memcmp(&t.p[0].x, &want, sizeof want) != 0) {
      fprintf(stderr, "'%s' -> %a, strtod %a\n", hard[k], t.p[0].x, want);
      CHECK(!"the same double as strtod");
    }
    fk_track_table_free(&t);
  }
}

static void test_files(void) {
  char path[] = "/tmp/fk_track_tableXXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0);
  if (fd < 0) return;
  FILE *fp = fdopen(fd, "wb");
  CHECK(fp != NULL);
  if (!fp) return;
  fputs(nl2_text, fp);
  fclose(fp);
  fk_track_table t;
  CHECK(fk_track_table_read(path, FK_TRACK_AUTO, 2, &t, err, sizeof err) ==
        FK_OK);
  CHECK(t.format == FK_TRACK_NL2 && t.n == 3);
  CHECK(vec_eq(t.p[1], -292.603033, -29.697521, 10.700273));
  fk_track_table_free(&t);

  /* Errors from a file name the file. */
  fp = fopen(path, "wb");
  CHECK(fp != NULL);
  if (fp) {
    fputs("t,x,y,z\n0,0,0,0\n0,1,,0\n", fp);
    fclose(fp);
  }
  CHECK(fk_track_table_read(path, FK_TRACK_AUTO, 2, &t, err, sizeof err) ==
        FK_EINVAL);
  char want[600];
  snprintf(want, sizeof want, "%s:3: field 3 (y) is empty", path);
  CHECK(strcmp(err, want) == 0);
  unlink(path);

  CHECK(fk_track_table_read(path, FK_TRACK_AUTO, 2, &t, err, sizeof err) ==
        FK_EINVAL);
  snprintf(want, sizeof want, "%s: cannot read: %s", path, strerror(ENOENT));
  CHECK(strcmp(err, want) == 0);
  CHECK(t.n == 0 && t.p == NULL);

  CHECK(fk_track_table_read("/tmp", FK_TRACK_AUTO, 2, &t, err, sizeof err) ==
        FK_EINVAL);
  snprintf(want, sizeof want, "/tmp: cannot read: %s", strerror(EISDIR));
  CHECK(strcmp(err, want) == 0);
}

static void test_format_names(void) {
  fk_track_format f = FK_TRACK_XYZ;
  const char *names[] = {"auto", "xyz", "geodetic", "nl2"};
  for (int k = 0; k < 4; k++) {
    CHECK(fk_track_format_parse(names[k], &f) == 0);
    CHECK(f == (fk_track_format)k);
    CHECK(strcmp(fk_track_format_name(f), names[k]) == 0);
  }
  CHECK(fk_track_format_parse("XYZ", &f) == -1 && f == FK_TRACK_NL2);
  CHECK(fk_track_format_parse("", &f) == -1);
  CHECK(fk_track_format_parse(NULL, &f) == -1);
  CHECK(strcmp(fk_track_format_name((fk_track_format)9), "unknown") == 0);
  fk_track_table t;
  CHECK(parse("x,y,z\n1,2,3\n", (fk_track_format)9, 1, &t) == FK_EINVAL);
  fk_track_table_free(NULL);
}

/* The time column accepts ISO 8601 date-times (iso8601.h), mixed with
 * numbers (seconds since 1970). Truths: 2024-05-01T12:00:00Z = 1714564800
 * and 2023-11-14T22:13:20Z = 1700000000 (Python's calendar.timegm). */
static void test_iso_times(void) {
  fk_track_table t;
  CHECK(parse("t,x,y,z\n2024-05-01T12:00:00Z,0,0,0\n"
              "2024-05-01T12:00:00.5Z,1,0,0\n"
              "2024-05-01 14:00:01+02:00,2,0,0\n"
              "\"2024-05-01t12:00:02z\",3,0,0\n",
              FK_TRACK_AUTO, 4, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_XYZ && t.has_time && t.n == 4);
  CHECK(t.time[0] == 1714564800 && t.time[1] == 1714564800.5 &&
        t.time[2] == 1714564801 && t.time[3] == 1714564802);
  CHECK(vec_eq(t.p[3], 3, 0, 0));
  fk_track_table_free(&t);

  /* Mixed: numbers and date-times on one scale, CRLF, a comment. */
  CHECK(parse("time,lat,lon,h\r\n1700000000,47.1,8.5,400\r\n"
              "# the logger switched format\r\n"
              " 2023-11-14T22:13:21Z ,47.2,8.5,401\r\n"
              "1700000002.25,47.3,8.5,402\r\n"
              "2023-11-14T23:13:23.125+01:00,47.4,8.5,403\r\n",
              FK_TRACK_AUTO, 4, &t) == FK_OK);
  CHECK(t.format == FK_TRACK_GEODETIC && t.n == 4);
  CHECK(t.time[0] == 1700000000 && t.time[1] == 1700000001 &&
        t.time[2] == 1700000002.25 && t.time[3] == 1700000003.125);
  CHECK(t.line[1] == 4 && t.line[3] == 6);
  fk_track_table_free(&t);

  /* A bad date names its line and field. */
  expect_error("t,x,y,z\n2024-05-01T12:00:00Z,0,0,0\n"
               "2023-02-29T12:00:00Z,1,0,0\n",
               FK_TRACK_AUTO, 1,
               "t.csv:3: field 1 (t) '2023-02-29T12:00:00Z' is not a number "
               "or an ISO 8601 date-time");
  expect_error("Time,lat,lon,h\n# c\n2024-05-01T25:00:00Z,1,2,3\n",
               FK_TRACK_AUTO, 1,
               "t.csv:3: field 1 (Time) '2024-05-01T25:00:00Z' is not a "
               "number or an ISO 8601 date-time");
  expect_error("t,x,y,z\n2024-05-01T12:00:00Z junk,0,0,0\n", FK_TRACK_AUTO,
               1, "t.csv:2: field 1 (t) '2024-05-01T12:00:00Z junk' is not a "
               "number or an ISO 8601 date-time");
  expect_error("t,x,y,z\nnoon,0,0,0\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 1 (t) 'noon' is not a number or an ISO 8601 "
               "date-time");
  /* Only the time column: a date in x is not a number. */
  expect_error("t,x,y,z\n0,2024-05-01T12:00:00Z,0,0\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 2 (x) '2024-05-01T12:00:00Z' is not a number");
  expect_error("x,y,z\n2024-05-01T12:00:00Z,0,0\n", FK_TRACK_AUTO, 1,
               "t.csv:2: field 1 (x) '2024-05-01T12:00:00Z' is not a number");
  /* Instants, not texts: 13:00+01:00 is 12:00Z, the same time. */
  CHECK(parse("t,x,y,z\n2024-05-01T12:00:00Z,0,0,0\n"
              "2024-05-01T13:00:00+01:00,1,0,0\n",
              FK_TRACK_AUTO, 1, &t) == FK_OK);
  CHECK(t.n == 2 && t.time[0] == t.time[1] && t.time[0] == 1714564800.0);
  fk_track_table_free(&t);
}

int main(void) {
  test_xyz();
  test_geodetic();
  test_nl2();
  test_nl2_errors();
  test_detection_and_header_errors();
  test_row_errors();
  test_order_kept();
  test_counts();
  test_text_forms();
  test_numbers_round_like_strtod();
  test_files();
  test_format_names();
  test_iso_times();
  return fk_check_failures();
}
