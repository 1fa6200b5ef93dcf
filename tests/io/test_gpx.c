/* test_gpx.c -- the GPX reader (frenetkit/io/gpx.h): GPX 1.0 and 1.1, tracks
 * and routes, namespaces and prefixes, missing ele and time, CRLF, BOM,
 * UTF-16, every message of the header with its exact line:column, text
 * split across expat's 64 KiB chunks, 10^5 points, max_points against an
 * endless stream, /dev/zero, entity declarations, and the sniffer.
 *
 * Truths: numbers are the C literals of their text (or strtod's reading of
 * it: both round correctly); times are counted by hand or come from the C
 * library's gmtime (never from fk_iso8601_parse); positions are counted in
 * the texts below, where each sample is written one line per string. */
#define _POSIX_C_SOURCE 200809L

#include "frenetkit/io/gpx.h"
#include "check.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char err[8192];
static char dir[] = "/tmp/fk_gpxXXXXXX";

#define GPX11 "http://www.topografix.com/GPX/1/1"
#define GPX10 "http://www.topografix.com/GPX/1/0"
#define DECL "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
#define HEAD11 DECL "<gpx version=\"1.1\" creator=\"t\" xmlns=\"" GPX11 "\">\n"

static fk_status parse(const char *text, size_t max, fk_gpx *g) {
  return fk_gpx_parse(text, strlen(text), "t.gpx", max, g, err, sizeof err);
}

/* A file of the test's directory holding text (len bytes); its path. */
static const char *write_file(const char *name, const char *text, size_t len) {
  static char path[4][256];
  static int k;
  char *p = path[k++ % 4];
  snprintf(p, sizeof path[0], "%s/%s", dir, name);
  FILE *fp = fopen(p, "wb");
  CHECK(fp != NULL);
  if (fp) {
    CHECK(fwrite(text, 1, len, fp) == len);
    fclose(fp);
  }
  return p;
}

static int empty(const fk_gpx *g) {
  return g->nseg == 0 && g->seg == NULL && g->npoints == 0 && g->version == 0;
}

static void same_message(const char *got, const char *want) {
  if (strcmp(got, want) != 0) {
    fprintf(stderr, "message\n  got:  %s\n  want: %s\n", got, want);
    CHECK(!"message as documented");
  }
}

/* The parse (from memory, and from a file named t.gpx: the same message
 * with the path for the name) must fail with exactly this message. */
static void expect_error(const char *text, size_t max, const char *want) {
  fk_gpx g;
  CHECK(parse(text, max, &g) == FK_EINVAL);
  CHECK(empty(&g));
  same_message(err, want);
  fk_gpx_free(&g);
  const char *path = write_file("t.gpx", text, strlen(text));
  CHECK(fk_gpx_read(path, max, &g, err, sizeof err) == FK_EINVAL);
  CHECK(empty(&g));
  char want_file[8192];
  snprintf(want_file, sizeof want_file, "%s%s", path, want + strlen("t.gpx"));
  same_message(err, want_file);
}

/* ---- samples ------------------------------------------------------------- */

static const char sample11[] =
    HEAD11                                                         /* 1, 2 */
    "<metadata><name>not a track</name><time>2024-01-01T00:00:00Z</time>"
    "</metadata>\n"                                                /* 3 */
    "<wpt lat=\"1\" lon=\"2\"><ele>3</ele><name>a waypoint</name></wpt>\n"
    "<trk>\n"                                                      /* 5 */
    "  <name>Morning &amp; <![CDATA[<ride>]]></name>\n"
    "  <trkseg>\n"
    "    <trkpt lat=\"47.3769\" lon=\"8.5417\"><ele>408.5</ele>"
    "<time>2024-05-01T12:00:00Z</time></trkpt>\n"                  /* 8 */
    "    <trkpt lat=\"47.377\" lon=\"8.5418\">\n"                  /* 9 */
    "      <ele>409</ele>\n"
    "      <time>2024-05-01T12:00:01.5Z</time>\n"
    "      <extensions><gpxtpx:TrackPointExtension xmlns:gpxtpx="
    "\"http://www.garmin.com/xmlschemas/TrackPointExtension/v1\">"
    "<gpxtpx:hr>140</gpxtpx:hr></gpxtpx:TrackPointExtension>"
    "<time>1999-01-01T00:00:00Z</time><ele>-1</ele></extensions>\n"
    "      <sat>7</sat><unknown><ele>5</ele></unknown>\n"
    "    </trkpt>\n"
    "  </trkseg>\n"                                                /* 15 */
    "  <trkseg/>\n"
    "  <trkseg>\n"
    "    <trkpt lon=\"-0.1\" lat=\"-33.5\"/>\n"                    /* 18 */
    "  </trkseg>\n"
    "</trk>\n"                                                     /* 20 */
    "<trk><trkseg><trkpt lat=\"0\" lon=\"0\"><time>2024-05-01T14:00:02+02:00"
    "</time></trkpt></trkseg></trk>\n"                             /* 21 */
    "<extensions><trk><trkseg><trkpt lat=\"5\" lon=\"5\"/></trkseg></trk>"
    "</extensions>\n"
    "</gpx>\n";

/* 2024-05-01T12:00:00Z = 1714564800 (Python's calendar.timegm). */
#define T0 1714564800.0

static void test_gpx11(void) {
  fk_gpx g;
  CHECK(parse(sample11, 0, &g) == FK_OK);
  if (g.nseg != 3) {
    fprintf(stderr, "%s\n", err);
    CHECK(!"three segments");
    fk_gpx_free(&g);
    return;
  }
  CHECK(g.version == 11 && g.npoints == 4);
  fk_gpx_segment *a = &g.seg[0], *b = &g.seg[1], *c = &g.seg[2];
  CHECK(a->kind == FK_GPX_TRACK && a->track == 0 && a->part == 0);
  CHECK(a->name && strcmp(a->name, "Morning & <ride>") == 0);
  CHECK(a->n == 2 && a->n_ele == 2 && a->n_time == 2);
  CHECK(a->lat[0] == 47.3769 && a->lon[0] == 8.5417 && a->ele[0] == 408.5);
  CHECK(a->time[0] == T0 && a->line[0] == 8);
  CHECK(a->lat[1] == 47.377 && a->lon[1] == 8.5418 && a->ele[1] == 409);
  CHECK(a->time[1] == T0 + 1.5 && a->line[1] == 9);
  /* The empty trkseg gives no segment but is counted. */
  CHECK(b->kind == FK_GPX_TRACK && b->track == 0 && b->part == 2);
  CHECK(b->name && strcmp(b->name, "Morning & <ride>") == 0);
  CHECK(b->n == 1 && b->lat[0] == -33.5 && b->lon[0] == -0.1);
  CHECK(isnan(b->ele[0]) && isnan(b->time[0]) && b->n_ele == 0 &&
        b->n_time == 0 && b->line[0] == 18);
  CHECK(c->track == 1 && c->part == 0 && c->name == NULL && c->n == 1);
  CHECK(c->time[0] == T0 + 2 && c->n_time == 1 && c->line[0] == 21);
  fk_gpx_free(&g);
  CHECK(empty(&g));
  fk_gpx_free(&g);
  fk_gpx_free(NULL);
}

static const char sample10[] =
    DECL
    "<gpx version=\"1.0\" creator=\"t\" xmlns:xsi=\"http://www.w3.org/2001/"
    "XMLSchema-instance\" xmlns=\"" GPX10 "\">\n"
    "<time>2002-02-27T17:18:33Z</time>\n"
    "<rte><name>R</name><number>1</number>\n"
    "<rtept lat=\"10\" lon=\"20\"><ele>1</ele><name>A</name></rtept>\n" /* 5 */
    "<rtept lat=\"10.5\" lon=\"20.5\"><time>2002-02-27T17:18:33.25-01:30"
    "</time></rtept>\n"
    "</rte>\n"
    "<rte><name>empty</name></rte>\n"
    "<trk><trkseg><trkpt lat=\"1\" lon=\"2\"><ele>3</ele><course>90</course>"
    "<speed>2.5</speed></trkpt></trkseg></trk>\n"                      /* 9 */
    "<rte><rtept lat=\"-90\" lon=\"540\"/></rte>\n"                    /* 10 */
    "</gpx>";

static void test_gpx10_routes(void) {
  fk_gpx g;
  CHECK(parse(sample10, 0, &g) == FK_OK);
  if (g.nseg != 3) {
    fprintf(stderr, "%s\n", err);
    CHECK(!"three segments");
    fk_gpx_free(&g);
    return;
  }
  CHECK(g.version == 10 && g.npoints == 4);
  fk_gpx_segment *r = &g.seg[0];
  CHECK(r->kind == FK_GPX_ROUTE && r->track == 0 && r->part == 0);
  CHECK(r->name && strcmp(r->name, "R") == 0 && r->n == 2);
  CHECK(r->lat[0] == 10 && r->lon[0] == 20 && r->ele[0] == 1);
  CHECK(isnan(r->time[0]) && isnan(r->ele[1]));
  /* 2002-02-27T17:18:33Z = 1014830313 (timegm); -01:30 adds 5400 s. */
  CHECK(r->time[1] == 1014830313.0 + 5400 + 0.25);
  CHECK(r->line[0] == 5 && r->line[1] == 6);
  CHECK(g.seg[1].kind == FK_GPX_TRACK && g.seg[1].track == 0 &&
        g.seg[1].n == 1 && g.seg[1].ele[0] == 3 && g.seg[1].name == NULL);
  /* The empty rte counted: this is the third. Poles and lon as read. */
  CHECK(g.seg[2].kind == FK_GPX_ROUTE && g.seg[2].track == 2 &&
        g.seg[2].lat[0] == -90 && g.seg[2].lon[0] == 540 &&
        g.seg[2].line[0] == 10);
  fk_gpx_free(&g);
}

static void test_namespaces(void) {
  fk_gpx g;
  /* No namespace at all. */
  CHECK(parse("<gpx version=\"1.1\"><trk><trkseg><trkpt lat=\"1\" lon=\"2\">"
              "<ele>3</ele></trkpt></trkseg></trk></gpx>",
              0, &g) == FK_OK);
  CHECK(g.version == 0 && g.nseg == 1 && g.seg[0].ele[0] == 3);
  fk_gpx_free(&g);
  /* A prefix for the GPX namespace; unprefixed elements (no namespace)
   * and elements of another namespace are not GPX's and are skipped. */
  CHECK(parse("<g:gpx xmlns:g=\"" GPX11 "\" xmlns:o=\"http://other\">\n"
              "<g:trk><g:name>N</g:name><g:trkseg>\n"
              "<g:trkpt lat=\"1\" lon=\"2\"><g:ele>3</g:ele><ele>99</ele>"
              "<o:time>2000-01-01T00:00:00Z</o:time>"
              "<g:time>2000-01-01T00:00:00Z</g:time></g:trkpt>\n"
              "<trkpt lat=\"5\" lon=\"5\"/><o:trkpt lat=\"6\" lon=\"6\"/>\n"
              "</g:trkseg></g:trk>\n"
              "<trk><trkseg><trkpt lat=\"7\" lon=\"7\"/></trkseg></trk>\n"
              "<g:trk xmlns:g=\"" GPX10 "\"><g:trkseg><g:trkpt lat=\"8\" "
              "lon=\"8\"/></g:trkseg></g:trk>\n"
              "</g:gpx>",
              0, &g) == FK_OK);
  CHECK(g.version == 11 && g.nseg == 1 && g.npoints == 1);
  if (g.nseg == 1) {
    CHECK(strcmp(g.seg[0].name, "N") == 0 && g.seg[0].ele[0] == 3);
    CHECK(g.seg[0].time[0] == 946684800 && g.seg[0].line[0] == 3);
  }
  fk_gpx_free(&g);
  /* The default namespace set on a child: the same namespace is GPX. */
  CHECK(parse("<gpx xmlns=\"" GPX11 "\"><x:trk xmlns:x=\"" GPX11 "\">"
              "<trkseg><trkpt lat=\"1\" lon=\"2\"/></trkseg></x:trk>"
              "<trk xmlns=\"\"><trkseg><trkpt lat=\"1\" lon=\"2\"/></trkseg>"
              "</trk></gpx>",
              0, &g) == FK_OK);
  CHECK(g.nseg == 1 && g.npoints == 1);
  fk_gpx_free(&g);
  /* Two names (a writer's slip): the first counts; an empty one is none. */
  CHECK(parse("<gpx><trk><name>first</name><name>second</name><trkseg>"
              "<trkpt lat=\"1\" lon=\"2\"/></trkseg></trk><rte><name> </name>"
              "<rtept lat=\"1\" lon=\"2\"/><name>late</name></rte></gpx>",
              0, &g) == FK_OK);
  CHECK(g.nseg == 2 && strcmp(g.seg[0].name, "first") == 0);
  CHECK(g.nseg == 2 && strcmp(g.seg[1].name, "late") == 0);
  fk_gpx_free(&g);
}

static void test_values(void) {
  fk_gpx g;
  /* Whitespace around values; empty ele and time are missing; signs,
   * exponents, lowercase t and z, a space for T, offsets. */
  CHECK(parse(HEAD11 "<trk><trkseg>\n"
              "<trkpt lat=\" 45.5 \" lon=\"+7\"><ele>\n  -12.25\n</ele>"
              "<time>\n 2000-01-01T00:00:00.123456789Z\n</time></trkpt>\n"
              "<trkpt lat=\"-0\" lon=\"1e-5\"><ele/><time> </time></trkpt>\n"
              "<trkpt lat=\"90\" lon=\"-180\"><ele>1E3</ele>"
              "<time>2000-01-01 05:30:00+05:30</time></trkpt>\n"
              "<trkpt lat=\".5\" lon=\"5.\"><ele>0.1</ele>"
              "<time>2000-01-01t00:00:01z</time></trkpt>\n"
              "<trkpt lat=\"12.3456789012345678901\" lon=\"0\">"
              "<time>1999-12-31T19:00:02-0500</time></trkpt>\n"
              "</trkseg></trk></gpx>",
              0, &g) == FK_OK);
  CHECK(g.nseg == 1 && g.npoints == 5);
  if (g.npoints == 5) {
    fk_gpx_segment *s = &g.seg[0];
    CHECK(s->lat[0] == 45.5 && s->lon[0] == 7 && s->ele[0] == -12.25);
    CHECK_NEAR(s->time[0], 946684800.123456789, 1.2e-7);
    CHECK(s->lat[1] == 0 && signbit(s->lat[1]) && s->lon[1] == 1e-5);
    CHECK(isnan(s->ele[1]) && isnan(s->time[1]));
    CHECK(s->lat[2] == 90 && s->lon[2] == -180 && s->ele[2] == 1000);
    CHECK(s->time[2] == 946684800);
    CHECK(s->lat[3] == 0.5 && s->lon[3] == 5 && s->ele[3] == 0.1);
    CHECK(s->time[3] == 946684801);
    CHECK(s->lat[4] == strtod("12.3456789012345678901", NULL));
    CHECK(s->time[4] == 946684802 && isnan(s->ele[4]));
    CHECK(s->n_ele == 3 && s->n_time == 4);
  }
  fk_gpx_free(&g);
}

/* Random decimals as programs write them (%.15g .. %.17g, fixed and
 * exponent forms) must come back as the double strtod gives, bit for bit:
 * the fast path may only take what it rounds correctly. */
static void test_numbers_round_like_strtod(void) {
  enum { N = 20000 };
  size_t cap = (size_t)N * 120 + 1000;
  char *text = malloc(cap);
  char(*num)[2][40] = malloc(sizeof *num * N);
  CHECK(text && num);
  if (!text || !num) return;
  fk_rng_seed(20260301);
  size_t n = (size_t)snprintf(text, cap, HEAD11 "<rte>\n");
  for (int i = 0; i < N; i++) {
    int digits = 1 + (int)fk_rng_uniform(0, 17.999);
    double lat = fk_rng_uniform(-90, 90);
    double ele = fk_rng_uniform(-1, 1) * pow(10.0, (int)fk_rng_uniform(-30, 30));
    snprintf(num[i][0], sizeof num[i][0], i % 2 ? "%.*g" : "%.*f", digits, lat);
    snprintf(num[i][1], sizeof num[i][1], i % 3 ? "%.*g" : "%.*e", digits, ele);
    n += (size_t)snprintf(text + n, cap - n,
                          "<rtept lat=\"%s\" lon=\"0\"><ele>%s</ele></rtept>\n",
                          num[i][0], num[i][1]);
  }
  n += (size_t)snprintf(text + n, cap - n, "</rte></gpx>\n");
  fk_gpx g;
  fk_status st = fk_gpx_parse(text, n, "n.gpx", 0, &g, err, sizeof err);
  CHECK(st == FK_OK && g.npoints == N);
  if (st != FK_OK) fprintf(stderr, "%s\n", err);
  int bad = 0;
  for (int i = 0; st == FK_OK && i < N; i++) {
    double a = strtod(num[i][0], NULL), b = strtod(num[i][1], NULL);
    if ((memcmp(&a, &g.seg[0].lat[i], sizeof a) != 0 ||
         memcmp(&b, &g.seg[0].ele[i], sizeof b) != 0) && bad++ < 5)
      fprintf(stderr, "'%s' '%s' -> %a %a, strtod %a %a\n", num[i][0],
              num[i][1], g.seg[0].lat[i], g.seg[0].ele[i], a, b);
  }
  CHECK(bad == 0);
  fk_gpx_free(&g);
  free(text);
  free(num);
}

/* CRLF line ends, a UTF-8 byte order mark, a name split by a newline:
 * lines count CRLF as one, and the name keeps its inner newline (as LF:
 * XML normalises line ends). */
static void test_crlf_bom(void) {
  const char *text =
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\r\n"
      "<gpx xmlns=\"" GPX11 "\">\r\n"
      "<trk><name>two\r\nlines</name><trkseg>\r\n"
      "<trkpt lat=\"1\" lon=\"2\">\r\n<ele>3</ele>\r\n</trkpt>\r\n"
      "<trkpt lat=\"1\" lon=\"3\"/>\r\n"
      "</trkseg></trk></gpx>\r\n";
  fk_gpx g;
  CHECK(parse(text, 0, &g) == FK_OK);
  CHECK(g.nseg == 1 && g.npoints == 2);
  if (g.npoints == 2) {
    CHECK(strcmp(g.seg[0].name, "two\nlines") == 0);
    CHECK(g.seg[0].line[0] == 5 && g.seg[0].line[1] == 8);
    CHECK(g.seg[0].ele[0] == 3);
  }
  fk_gpx_free(&g);
  /* The column after a BOM: the BOM is not counted. */
  expect_error("\xEF\xBB\xBF<gpx><trk><trkseg><trkpt lon=\"1\"/></trkseg>"
               "</trk></gpx>",
               0, "t.gpx:1:19: trkpt without lat");
  /* Columns count characters: the ü (2 bytes) is one. */
  expect_error("<gpx><trk><name>\xC3\xBC</name><trkseg><trkpt lon=\"1\"/>"
               "</trkseg></trk></gpx>",
               0, "t.gpx:1:33: trkpt without lat");
  /* UTF-16LE with a byte order mark (expat decodes it). */
  const char *ascii = "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n<gpx xmlns=\"" GPX11
                      "\"><trk><name>u16</name><trkseg>\n<trkpt lat=\"1.5\" "
                      "lon=\"2\"/></trkseg></trk></gpx>\n";
  size_t n = strlen(ascii);
  char *u16 = malloc(2 * n + 2);
  CHECK(u16 != NULL);
  if (!u16) return;
  u16[0] = '\xFF';
  u16[1] = '\xFE';
  for (size_t i = 0; i < n; i++) u16[2 + 2 * i] = ascii[i], u16[3 + 2 * i] = 0;
  CHECK(fk_gpx_sniff(u16, 2 * n + 2) == 1);
  CHECK(fk_gpx_parse(u16, 2 * n + 2, "u16", 0, &g, err, sizeof err) == FK_OK);
  CHECK(g.npoints == 1 && g.seg[0].lat[0] == 1.5 && g.seg[0].line[0] == 3);
  CHECK(g.npoints == 1 && strcmp(g.seg[0].name, "u16") == 0);
  fk_gpx_free(&g);
  /* Its byte order mark is not a column either. */
  ascii = "<gpx><trk><trkseg><trkpt lon=\"1\"/></trkseg></trk></gpx>";
  n = strlen(ascii);
  for (size_t i = 0; i < n; i++) u16[2 + 2 * i] = ascii[i], u16[3 + 2 * i] = 0;
  CHECK(fk_gpx_parse(u16, 2 * n + 2, "u16", 0, &g, err, sizeof err) == FK_EINVAL);
  same_message(err, "u16:1:19: trkpt without lat");
  free(u16);
}

/* ---- errors --------------------------------------------------------------- */

static void test_xml_errors(void) {
  /* "</trk>" where "</trkseg>" belongs: line 4; expat's column is that
   * of the name in "</trk>" (the '<' is at 11). */
  expect_error(HEAD11 "<trk>\n  <trkseg></trk>\n</gpx>\n", 0,
               "t.gpx:4:13: mismatched tag");
  expect_error("", 0, "t.gpx:1:1: no element found");
  expect_error(HEAD11 "<trk>", 0, "t.gpx:3:6: no element found");
  expect_error("x,y,z\n1,2,3\n", 0, "t.gpx:1:1: syntax error");
  expect_error(HEAD11 "<trk a=\"1\" a=\"2\"/></gpx>", 0,
               "t.gpx:3:12: duplicate attribute");
  expect_error(HEAD11 "</gpx>junk", 0,
               "t.gpx:3:7: junk after document element");
  expect_error(HEAD11 "<trk><name>&nbsp;</name></trk></gpx>", 0,
               "t.gpx:3:12: undefined entity");
  /* Entity declarations are refused: billion laughs, external entities
   * (XXE), parameter entities. The position is the one expat gives while
   * it reports the declaration: on its line, within it (the value's
   * quote, or the closing '>'). */
  expect_error(DECL "<!DOCTYPE gpx [\n"
               " <!ENTITY lol \"lol\">\n"
               " <!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">\n"
               "]>\n<gpx><trk><name>&lol2;</name></trk></gpx>",
               0,
               "t.gpx:3:15: entity declarations are refused (<!ENTITY lol>): "
               "GPX needs none");
  expect_error(DECL "<!DOCTYPE gpx [<!ENTITY xxe SYSTEM \"file:///etc/passwd\">"
               "]>\n<gpx><trk><name>&xxe;</name></trk></gpx>",
               0,
               "t.gpx:2:56: entity declarations are refused (<!ENTITY xxe>): "
               "GPX needs none");
  expect_error(DECL "<!DOCTYPE gpx [<!ENTITY % p \"x\">]>\n<gpx/>", 0,
               "t.gpx:2:29: entity declarations are refused (<!ENTITY % p>): "
               "GPX needs none");
  /* A DOCTYPE alone is harmless: its external subset is never read. */
  fk_gpx g;
  CHECK(parse(DECL "<!DOCTYPE gpx SYSTEM \"file:///nonexistent/gpx.dtd\">\n"
              "<gpx><trk><trkseg><trkpt lat=\"1\" lon=\"2\"/></trkseg></trk>"
              "</gpx>",
              0, &g) == FK_OK);
  CHECK(g.npoints == 1);
  fk_gpx_free(&g);
}

static void test_gpx_errors(void) {
  expect_error(DECL "<kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document/>"
               "</kml>",
               0,
               "t.gpx: not a GPX file (the root element is <kml "
               "xmlns=\"http://www.opengis.net/kml/2.2\">)");
  expect_error("<html><body/></html>", 0,
               "t.gpx: not a GPX file (the root element is <html>)");
  expect_error("<gpx xmlns=\"http://www.topografix.com/GPX/1/2\"/>", 0,
               "t.gpx: not a GPX file (the root element is <gpx "
               "xmlns=\"http://www.topografix.com/GPX/1/2\">)");
  expect_error(HEAD11 "</gpx>\n", 0, "t.gpx: no track or route points");
  expect_error(HEAD11 "<trk><trkseg/></trk><rte/></gpx>\n", 0,
               "t.gpx: no track or route points");
  expect_error(HEAD11 "<wpt lat=\"1\" lon=\"2\"/></gpx>\n", 0,
               "t.gpx: no track or route points (1 waypoint is not a track)");
  expect_error(HEAD11 "<wpt lat=\"1\" lon=\"2\"/><wpt lat=\"1\" lon=\"3\"/>"
               "</gpx>\n",
               0,
               "t.gpx: no track or route points (2 waypoints are not a "
               "track)");

  /* Positions: the '<' of the <trkpt> (lat, lon) or of the <ele>/<time>. */
  const char *seg = HEAD11 "<trk><trkseg>\n";
  char text[8192];
  struct {
    const char *line, *want;
  } cases[] = {
      {"  <trkpt lon=\"1\"/>", "t.gpx:4:3: trkpt without lat"},
      {"  <trkpt lat=\"1\"></trkpt>", "t.gpx:4:3: trkpt without lon"},
      {" <trkpt lat=\"abc\" lon=\"1\"/>",
       "t.gpx:4:2: trkpt lat 'abc' is not a number"},
      {"<trkpt lat=\"\" lon=\"1\"/>", "t.gpx:4:1: trkpt lat '' is not a number"},
      {"<trkpt lat=\"45,5\" lon=\"1\"/>",
       "t.gpx:4:1: trkpt lat '45,5' is not a number"},
      {"<trkpt lat=\"0x10\" lon=\"1\"/>",
       "t.gpx:4:1: trkpt lat '0x10' is not a number"},
      {"<trkpt lat=\"nan\" lon=\"1\"/>",
       "t.gpx:4:1: trkpt lat 'nan' is not a number"},
      {"<trkpt lat=\"1\" lon=\"inf\"/>",
       "t.gpx:4:1: trkpt lon 'inf' is not a number"},
      {"<trkpt lat=\"1\" lon=\"1e999\"/>",
       "t.gpx:4:1: trkpt lon '1e999' is not finite"},
      {"<trkpt lat=\"1\" lon=\"1e\"/>", "t.gpx:4:1: trkpt lon '1e' is not a number"},
      {"<trkpt lat=\"91\" lon=\"1\"/>",
       "t.gpx:4:1: trkpt lat '91' is outside [-90, 90]"},
      {"<trkpt lat=\" -90.000001 \" lon=\"1\"/>",
       "t.gpx:4:1: trkpt lat '-90.000001' is outside [-90, 90]"},
      {"<trkpt lat=\"1\" lon=\"2\">\n  <ele>abc</ele></trkpt>",
       "t.gpx:5:3: trkpt ele 'abc' is not a number"},
      {"<trkpt lat=\"1\" lon=\"2\"><ele>1</ele>  <ele>2</ele></trkpt>",
       "t.gpx:4:38: trkpt has a second <ele>"},
      {"<trkpt lat=\"1\" lon=\"2\"><time>2000-01-01T00:00:00Z</time>\n"
       "<time>2000-01-01T00:00:00Z</time></trkpt>",
       "t.gpx:5:1: trkpt has a second <time>"},
      {"<trkpt lat=\"1\" lon=\"2\">\n\n   <time>\n2023-02-29T00:00:00Z\n"
       "</time></trkpt>",
       "t.gpx:6:4: trkpt time '2023-02-29T00:00:00Z' is not an ISO 8601 "
       "date-time"},
      {"<trkpt lat=\"1\" lon=\"2\"><time>yesterday</time></trkpt>",
       "t.gpx:4:24: trkpt time 'yesterday' is not an ISO 8601 date-time"},
      {"</trkseg></trk><rte><rtept lat=\"1\"/>",
       "t.gpx:4:21: rtept without lon"},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    snprintf(text, sizeof text, "%s%s\n</trkseg></trk></gpx>\n", seg,
             cases[k].line);
    expect_error(text, 0, cases[k].want);
  }

  /* Over-long texts: ele, time 256 bytes; name 4096. */
  char big[6000];
  memset(big, '1', sizeof big);
  snprintf(text, sizeof text, "%s<trkpt lat=\"1\" lon=\"2\"><ele>%.257s</ele>"
           "</trkpt></trkseg></trk></gpx>", seg, big);
  expect_error(text, 0, "t.gpx:4:24: <ele> is longer than 256 bytes");
  snprintf(text, sizeof text, "%s<trkpt lat=\"1\" lon=\"2\"><ele>%.256s</ele>"
           "</trkpt></trkseg></trk></gpx>", seg, big);
  fk_gpx g;
  char ones[257];
  memcpy(ones, big, 256);
  ones[256] = '\0';
  CHECK(parse(text, 0, &g) == FK_OK);
  CHECK(g.npoints == 1 && g.seg[0].ele[0] == strtod(ones, NULL));
  fk_gpx_free(&g);
  snprintf(text, sizeof text, "%s<trkpt lat=\"1\" lon=\"2\"><time>%.257s"
           "</time></trkpt></trkseg></trk></gpx>", seg, big);
  expect_error(text, 0, "t.gpx:4:24: <time> is longer than 256 bytes");
  snprintf(text, sizeof text, HEAD11 "<trk>\n<name>%.4097s</name></trk></gpx>",
           big);
  expect_error(text, 0, "t.gpx:4:1: <name> is longer than 4096 bytes");
  snprintf(text, sizeof text, "%s<trkpt lat=\"%.257s\" lon=\"2\"/>"
           "</trkseg></trk></gpx>", seg, big);
  expect_error(text, 0, "t.gpx:4:1: trkpt lat is longer than 256 bytes");
}

static void test_files(void) {
  fk_gpx g;
  char want[600];
  char missing[300];
  snprintf(missing, sizeof missing, "%s/missing.gpx", dir);
  CHECK(fk_gpx_read(missing, 0, &g, err, sizeof err) == FK_EINVAL);
  snprintf(want, sizeof want, "%s: cannot read: %s", missing, strerror(ENOENT));
  same_message(err, want);
  CHECK(empty(&g));
  CHECK(fk_gpx_read(dir, 0, &g, err, sizeof err) == FK_EINVAL);
  snprintf(want, sizeof want, "%s: cannot read: %s", dir, strerror(EISDIR));
  same_message(err, want);
  /* /dev/zero is endless and not XML: expat refuses its first byte. */
  CHECK(fk_gpx_read("/dev/zero", 0, &g, err, sizeof err) == FK_EINVAL);
  same_message(err, "/dev/zero:1:1: not well-formed (invalid token)");
  CHECK(empty(&g));
  /* Arguments. */
  CHECK(fk_gpx_read(NULL, 0, &g, err, sizeof err) == FK_EINVAL);
  CHECK(fk_gpx_read(missing, 0, NULL, err, sizeof err) == FK_EINVAL);
  CHECK(fk_gpx_parse(NULL, 3, "t", 0, &g, err, sizeof err) == FK_EINVAL);
  CHECK(fk_gpx_parse("<gpx/>", 6, "t", 0, NULL, err, sizeof err) == FK_EINVAL);
  CHECK(fk_gpx_read_stream(NULL, "t", NULL, 0, 0, &g, err, sizeof err) ==
        FK_EINVAL);
  /* A short error buffer is truncated and terminated; err may be NULL. */
  char small[6];
  CHECK(fk_gpx_parse("<kml/>", 6, "t.gpx", 0, &g, small, sizeof small) ==
        FK_EINVAL);
  CHECK(strcmp(small, "t.gpx") == 0);
  CHECK(fk_gpx_parse("<kml/>", 6, NULL, 0, &g, NULL, 0) == FK_EINVAL);
  CHECK(fk_gpx_parse("<kml/>", 6, NULL, 0, &g, err, sizeof err) == FK_EINVAL);
  same_message(err, "(input): not a GPX file (the root element is <kml>)");

  /* A stream whose head the caller has already read (to sniff it). */
  const char *path = write_file("s.gpx", sample10, strlen(sample10));
  FILE *fp = fopen(path, "rb");
  CHECK(fp != NULL);
  if (!fp) return;
  char head[100];
  size_t k = fread(head, 1, sizeof head, fp);
  CHECK(k == sizeof head && fk_gpx_sniff(head, k) == 1);
  CHECK(fk_gpx_read_stream(fp, "s.gpx", head, k, 0, &g, err, sizeof err) ==
        FK_OK);
  CHECK(g.nseg == 3 && g.npoints == 4 && g.seg[0].line[1] == 6);
  fk_gpx_free(&g);
  fclose(fp);
}

/* ---- chunks, size, limits ------------------------------------------------ */

/* A value split by the 64 KiB chunk boundary, at every offset through it:
 * a comment pads the text so that the boundary falls at position `at`
 * within the first trkpt's line. */
static void test_chunk_boundaries(void) {
  const char *pt =
      "<trkpt lat=\"47.123456\" lon=\"8.654321\"><ele>1234.5678</ele>"
      "<time>2024-05-01T12:00:00.125Z</time></trkpt>\n";
  const char *head = HEAD11 "<trk><name>a name &amp; more</name><trkseg>\n";
  enum { C = 1 << 16 };
  size_t lpt = strlen(pt), lhead = strlen(head);
  char *text = malloc(C + 4096);
  CHECK(text != NULL);
  if (!text) return;
  int bad = 0;
  /* The text is HEAD11, "<!--" pad "-->\n", the rest of head (the trk,
   * its name, the trkseg), pt, the end: the point's line starts at
   * strlen(HEAD11) + 8 + pad + rest = lhead + 8 + pad, and the chunk
   * boundary C falls `at` bytes into it: inside the name (at < 0), every
   * token of the point, and the end tags after it. */
  size_t rest = lhead - strlen(HEAD11);
  for (long at = -(long)rest; at <= (long)lpt + 20; at++) {
    size_t pad = (size_t)((long)C - at - (long)lhead - 8);
    size_t n = strlen(HEAD11);
    memcpy(text, HEAD11, n);
    n += (size_t)sprintf(text + n, "<!--");
    memset(text + n, ' ', pad);
    n += pad;
    n += (size_t)sprintf(text + n, "-->\n");
    CHECK(n + rest + (size_t)at == C);
    memcpy(text + n, head + strlen(HEAD11), rest);
    n += rest;
    memcpy(text + n, pt, lpt);
    n += lpt;
    n += (size_t)sprintf(text + n, "</trkseg></trk></gpx>\n");
    fk_gpx g;
    fk_status st = fk_gpx_parse(text, n, "c.gpx", 0, &g, err, sizeof err);
    int ok = st == FK_OK && g.npoints == 1 && g.seg[0].lat[0] == 47.123456 &&
             g.seg[0].lon[0] == 8.654321 && g.seg[0].ele[0] == 1234.5678 &&
             g.seg[0].time[0] == T0 + 0.125 && g.seg[0].line[0] == 5 &&
             strcmp(g.seg[0].name, "a name & more") == 0;
    if (!ok && bad++ < 3)
      fprintf(stderr, "boundary at %ld: %s\n", at, st == FK_OK ? "wrong values" : err);
    fk_gpx_free(&g);
  }
  CHECK(bad == 0);
  free(text);
}

static void test_large_file(void) {
  enum { N = 100000 };
  size_t cap = (size_t)N * 200 + 1000;
  char *text = malloc(cap);
  char(*lat)[24] = malloc(sizeof *lat * N);
  CHECK(text && lat);
  if (!text || !lat) return;
  fk_rng_seed(20260215);
  size_t n = (size_t)snprintf(text, cap, HEAD11 "<trk><trkseg>\n");
  time_t t0 = 1700000000;
  for (int i = 0; i < N; i++) {
    snprintf(lat[i], sizeof lat[i], "%.*f", 1 + i % 9,
             fk_rng_uniform(-90, 90));
    time_t ti = t0 + i;
    char stamp[32];
    strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", gmtime(&ti));
    /* Every third point has no ele, every fifth no time. */
    n += (size_t)snprintf(text + n, cap - n, "<trkpt lat=\"%s\" lon=\"%d.%03d\">",
                          lat[i], i % 360 - 180, i % 1000);
    if (i % 3) n += (size_t)snprintf(text + n, cap - n, "<ele>%d.%02d</ele>", i, i % 100);
    if (i % 5) n += (size_t)snprintf(text + n, cap - n, "<time>%s.%03dZ</time>", stamp, i % 1000);
    n += (size_t)snprintf(text + n, cap - n, "</trkpt>\n");
  }
  n += (size_t)snprintf(text + n, cap - n, "</trkseg></trk></gpx>\n");
  CHECK(n > 100 * 65536); /* many chunk boundaries, inside values too */
  const char *path = write_file("big.gpx", text, n);
  fk_gpx g;
  clock_t c0 = clock();
  fk_status st = fk_gpx_read(path, 0, &g, err, sizeof err);
  double secs = (double)(clock() - c0) / CLOCKS_PER_SEC;
  printf("10^5 points, %zu bytes: %.3f s CPU\n", n, secs);
  CHECK(st == FK_OK);
  if (st != FK_OK) fprintf(stderr, "%s\n", err);
  if (st == FK_OK) {
    CHECK(g.nseg == 1 && g.npoints == N && g.seg[0].n == N);
    fk_gpx_segment *s = &g.seg[0];
    int bad = 0;
    for (int i = 0; i < N && g.nseg == 1; i++) {
      char lon[24];
      snprintf(lon, sizeof lon, "%d.%03d", i % 360 - 180, i % 1000);
      char ele[24];
      snprintf(ele, sizeof ele, "%d.%02d", i, i % 100);
      double want_time = i % 5 ? (double)(t0 + i) + (i % 1000) / 1000.0 : NAN;
      int ok = s->lat[i] == strtod(lat[i], NULL) &&
               s->lon[i] == strtod(lon, NULL) &&
               (i % 3 ? s->ele[i] == strtod(ele, NULL) : isnan(s->ele[i])) &&
               (i % 5 ? s->time[i] == want_time : isnan(s->time[i])) &&
               s->line[i] == 4 + i;
      if (!ok && bad++ < 5)
        fprintf(stderr, "point %d: %.17g %.17g %.17g %.17g line %ld\n", i,
                s->lat[i], s->lon[i], s->ele[i], s->time[i], s->line[i]);
    }
    CHECK(bad == 0);
    CHECK(s->n_ele == N - (N + 2) / 3 && s->n_time == N - N / 5);
  }
  fk_gpx_free(&g);

  /* max_points: N is enough, N - 1 is not; the refusal names the line
   * of the first point too many. */
  CHECK(fk_gpx_read(path, N, &g, err, sizeof err) == FK_OK);
  fk_gpx_free(&g);
  CHECK(fk_gpx_read(path, N - 1, &g, err, sizeof err) == FK_EINVAL);
  char want[600];
  snprintf(want, sizeof want,
           "%s: more than %d points (max_points); refused at line %d", path,
           N - 1, 3 + N);
  same_message(err, want);
  CHECK(empty(&g));
  free(text);
  free(lat);
}

static void test_max_points_text(void) {
  const char *text = HEAD11 "<trk><trkseg>\n<trkpt lat=\"1\" lon=\"1\"/>\n"
                     "</trkseg><trkseg>\n<trkpt lat=\"2\" lon=\"2\"/>\n"
                     "</trkseg></trk><rte>\n<rtept lat=\"3\" lon=\"3\"/>\n"
                     "</rte></gpx>";
  fk_gpx g;
  CHECK(parse(text, 3, &g) == FK_OK && g.npoints == 3 && g.nseg == 3);
  fk_gpx_free(&g);
  /* The limit counts all segments together. */
  expect_error(text, 2, "t.gpx: more than 2 points (max_points); refused at "
                        "line 8");
  expect_error(text, 1, "t.gpx: more than 1 points (max_points); refused at "
                        "line 6");
}

/* An endless stream of points through a pipe: the reader must stop after
 * max_points + 1. The writer (a child) gives up by itself after 10^6
 * points, so a reader that does not stop makes this test fail, not hang:
 * the child's exit status says whether its writes were cut off (0) or it
 * wrote everything (1). */
static void test_endless_stream(void) {
  int fd[2];
  CHECK(pipe(fd) == 0);
  pid_t pid = fork();
  CHECK(pid >= 0);
  if (pid < 0) return;
  if (pid == 0) {
    signal(SIGPIPE, SIG_IGN);
    close(fd[0]);
    FILE *w = fdopen(fd[1], "wb");
    int cut = fputs(HEAD11 "<trk><trkseg>\n", w) < 0;
    for (long i = 0; !cut && i < 1000000; i++)
      cut = fprintf(w, "<trkpt lat=\"%ld.5\" lon=\"1\"><time>2000-01-01T00:00:00Z"
                    "</time></trkpt>\n", i % 90) < 0;
    cut = cut || fflush(w) != 0;
    _exit(cut ? 0 : 1);
  }
  close(fd[1]);
  FILE *r = fdopen(fd[0], "rb");
  fk_gpx g;
  fk_status st = fk_gpx_read_stream(r, "pipe", NULL, 0, 1000, &g, err, sizeof err);
  fclose(r);
  int status = 0;
  CHECK(waitpid(pid, &status, 0) == pid);
  CHECK(st == FK_EINVAL && empty(&g));
  same_message(err, "pipe: more than 1000 points (max_points); refused at line 1004");
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  /* The same with zeros (a /dev/zero through a pipe): refused at once. */
  CHECK(pipe(fd) == 0);
  pid = fork();
  CHECK(pid >= 0);
  if (pid < 0) return;
  if (pid == 0) {
    signal(SIGPIPE, SIG_IGN);
    close(fd[0]);
    static char zeros[65536];
    int cut = 0;
    for (int i = 0; !cut && i < 4096; i++) /* 256 MiB at most */
      cut = write(fd[1], zeros, sizeof zeros) < 0;
    _exit(cut ? 0 : 1);
  }
  close(fd[1]);
  r = fdopen(fd[0], "rb");
  st = fk_gpx_read_stream(r, "zeros", NULL, 0, 0, &g, err, sizeof err);
  fclose(r);
  CHECK(waitpid(pid, &status, 0) == pid);
  CHECK(st == FK_EINVAL);
  same_message(err, "zeros:1:1: not well-formed (invalid token)");
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

/* A token longer than 1 MiB (here a comment) is refused at its start. */
static void test_long_token(void) {
  size_t big = (size_t)3 << 20;
  char *text = malloc(big + 1000);
  CHECK(text != NULL);
  if (!text) return;
  size_t n = (size_t)sprintf(text, HEAD11 "<trk>\n  <!--");
  memset(text + n, 'c', big);
  n += big;
  n += (size_t)sprintf(text + n, "--></trk></gpx>");
  fk_gpx g;
  CHECK(fk_gpx_parse(text, n, "t.gpx", 0, &g, err, sizeof err) == FK_EINVAL);
  same_message(err, "t.gpx:4:3: an XML token longer than 1 MiB (a tag, a "
                    "comment): refused");
  /* Long text is not a token: 3 MiB of it inside an ignored element. */
  n = (size_t)sprintf(text, HEAD11 "<trk><desc>");
  memset(text + n, 'd', big);
  n += big;
  n += (size_t)sprintf(text + n, "</desc><trkseg><trkpt lat=\"1\" lon=\"2\"/>"
                       "</trkseg></trk></gpx>");
  CHECK(fk_gpx_parse(text, n, "t.gpx", 0, &g, err, sizeof err) == FK_OK);
  CHECK(g.npoints == 1 && g.seg[0].line[0] == 3);
  fk_gpx_free(&g);
  /* Nor is whitespace between the tokens of the prolog, or many short
   * comments and processing instructions: 3 MiB of each before the root. */
  const char *fill[] = {" ", "\n", "<!-- c -->", "<?p i?>"};
  for (int f = 0; f < 4; f++) {
    n = (size_t)sprintf(text, DECL);
    size_t lf = strlen(fill[f]);
    while (n < big) memcpy(text + n, fill[f], lf), n += lf;
    n += (size_t)sprintf(text + n, "<gpx><trk><trkseg><trkpt lat=\"1\" "
                         "lon=\"2\"/></trkseg></trk></gpx>");
    fk_status st = fk_gpx_parse(text, n, "t.gpx", 0, &g, err, sizeof err);
    CHECK(st == FK_OK && g.npoints == 1);
    if (st != FK_OK) fprintf(stderr, "fill %d: %s\n", f, err);
    fk_gpx_free(&g);
  }
  /* Nesting: 1000 levels are read, the 1001st is refused at its tag: the
   * 997th <x>, after the 41 characters of gpx, trk, trkseg and trkpt. */
  for (int depth = 1000; depth <= 1001; depth++) {
    n = (size_t)sprintf(text, "<gpx><trk><trkseg><trkpt lat=\"1\" lon=\"2\">");
    for (int k = 5; k <= depth; k++) n += (size_t)sprintf(text + n, "<x>");
    for (int k = 5; k <= depth; k++) n += (size_t)sprintf(text + n, "</x>");
    n += (size_t)sprintf(text + n, "</trkpt></trkseg></trk></gpx>");
    fk_status st = fk_gpx_parse(text, n, "t.gpx", 0, &g, err, sizeof err);
    if (depth == 1000) {
      CHECK(st == FK_OK && g.npoints == 1);
    } else {
      CHECK(st == FK_EINVAL);
      char want[100];
      snprintf(want, sizeof want, "t.gpx:1:%d: elements nested more than "
               "1000 deep: refused", 41 + 3 * 996 + 1);
      same_message(err, want);
    }
    fk_gpx_free(&g);
  }
  free(text);
}

/* ---- sniffing ------------------------------------------------------------- */

static int sniff(const char *s) { return fk_gpx_sniff(s, strlen(s)); }

static void test_sniff(void) {
  CHECK(sniff(sample11) == 1);
  CHECK(sniff(sample10) == 1);
  CHECK(sniff("<gpx>") == 1);
  CHECK(sniff("<gpx/>") == 1);
  CHECK(sniff("\xEF\xBB\xBF<?xml version=\"1.0\"?><gpx version=\"1.1\">") == 1);
  CHECK(sniff("\r\n  <g:gpx xmlns:g=\"" GPX11 "\">") == 1);
  CHECK(sniff(DECL "<!-- <kml> -->\n<?pi x?>\n<!DOCTYPE gpx [<!ELEMENT gpx "
              "ANY> <!-- ] > -->]>\n<gpx\txmlns=\"" GPX10 "\">") == 1);
  /* Cut before the root's name ends, or before the root: XML, maybe GPX. */
  CHECK(sniff(DECL "<gp") == 1);
  CHECK(sniff(DECL "<gpx") == 1);
  CHECK(sniff(DECL "<!-- a long comment") == 1);
  CHECK(sniff("<?xml version") == 1);
  CHECK(fk_gpx_sniff(sample11, 30) == 1);
  /* Other XML. */
  CHECK(sniff(DECL "<kml xmlns=\"http://www.opengis.net/kml/2.2\">") == 2);
  CHECK(sniff("<gpxx>") == 2);
  CHECK(sniff("<!DOCTYPE html>\n<html>") == 2);
  CHECK(sniff("<?xml version=\"1.0\"?>text") == 2);
  CHECK(sniff("<TrainingCenterDatabase>") == 2);
  /* Not XML. */
  CHECK(sniff("x,y,z\n1,2,3\n") == 0);
  CHECK(sniff("# <gpx>\nx,y,z\n") == 0);
  CHECK(sniff("\xEF\xBB\xBFtime,lat,lon,h\n") == 0);
  CHECK(sniff("   \n") == 0);
  CHECK(sniff("") == 0);
  CHECK(fk_gpx_sniff(NULL, 10) == 0);
  CHECK(fk_gpx_sniff("\0\0\0\0", 4) == 0);
  /* UTF-16 big-endian, without a BOM. */
  const char be[] = {0, '<', 0, 'g', 0, 'p', 0, 'x', 0, '>'};
  CHECK(fk_gpx_sniff(be, sizeof be) == 1);
}

int main(void) {
  /* A reader that hangs fails the test (SIGALRM) rather than stopping
   * ctest. */
  alarm(240);
  if (!mkdtemp(dir)) {
    perror(dir);
    return 1;
  }
  test_gpx11();
  test_gpx10_routes();
  test_namespaces();
  test_values();
  test_numbers_round_like_strtod();
  test_crlf_bom();
  test_xml_errors();
  test_gpx_errors();
  test_files();
  test_chunk_boundaries();
  test_large_file();
  test_max_points_text();
  test_endless_stream();
  test_long_token();
  test_sniff();
  /* Remove the files written (the names used above). */
  const char *names[] = {"t.gpx", "s.gpx", "big.gpx"};
  for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
    char p[300];
    snprintf(p, sizeof p, "%s/%s", dir, names[k]);
    remove(p);
  }
  CHECK(rmdir(dir) == 0);
  return fk_check_failures();
}
