/* make bench, part 3: a measured track of 10^6 points, clean and noisy,
 * and a GPS log of 10^6 fixes.
 *   (1) fk_frames_from_samples on the points in memory (threads as
 *       frames.h: FRENETKIT_THREADS, else all cores), --smooth none and
 *       auto on the clean track, auto on the noisy one: points per second;
 *   (2) `frenetkit track FILE` on the same tables written as CSV (reading,
 *       differentiation, RMF, tube, writing every file): wall time and peak
 *       memory per point (a child process, wait4);
 *   (3) `frenetkit track FILE` on a day's drive logged at 10 Hz, written as
 *       GPX 1.1 and as the geodetic CSV time,lat,lon,h with the same
 *       printed values: wall time and peak memory per fix of each, and the
 *       ratio GPX/CSV, what reading GPX (expat, ISO 8601 times) costs over
 *       the table end to end.
 * The track: the helix (2 cos u, 2 sin u, 0.5 u) over 400 turns, 2500
 * samples per turn, printed with 9 decimals (clean) or with Gaussian noise
 * of 1e-4 m added (noisy; a fixed seed). The drive: see make_drive. Medians
 * of repeated runs; every file in a temporary directory, removed after. */
#define _DEFAULT_SOURCE /* wait4: the peak memory of one child */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"
#include "frenetkit/frames.h"
#include "frenetkit/sample_diff.h"

#define N 1000000
#define TURNS 400
#define NOISE 1e-4
#define REPS 3

/* splitmix64 and Box-Muller: reproducible Gaussian noise. */
static uint64_t state = 23;
static double uniform(void) {
  uint64_t z = (state += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return ((double)((z ^ (z >> 31)) >> 11) + 0.5) * 0x1p-53;
}
static double gauss(void) {
  return sqrt(-2 * log(uniform())) * cos(2 * FK_PI * uniform());
}

/* The track's points (rounded to 9 decimals as the CSV has them), its
 * chord-length parameter, and the CSV at path. */
static int make_track(double sigma, fk_vec3 *p, double *t, const char *path) {
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  fputs("x,y,z\n", f);
  for (long i = 0; i < N; i++) {
    double u = 2 * FK_PI * TURNS * (double)i / (N - 1);
    double x = 2 * cos(u) + sigma * gauss(), y = 2 * sin(u) + sigma * gauss(),
           z = 0.5 * u + sigma * gauss();
    char line[96];
    snprintf(line, sizeof line, "%.9f,%.9f,%.9f\n", x, y, z);
    fputs(line, f);
    sscanf(line, "%lf,%lf,%lf", &p[i].x, &p[i].y, &p[i].z);
    t[i] = i ? t[i - 1] + hypot(hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y),
                                p[i].z - p[i - 1].z)
             : 0;
  }
  return fclose(f);
}

/* Median time of fk_frames_from_samples_into; the window it used. */
static double time_frames(const double *t, const fk_vec3 *p, long half_window, fk_frames *f,
                          long *used) {
  double runs[REPS];
  fk_sample_opts o = {.order = 2, .half_window = half_window};
  for (int r = 0; r < REPS; r++) {
    fk_sample_info info;
    double s = bench_now();
    fk_status st = fk_frames_from_samples_into(t, p, &o, f, &info);
    runs[r] = bench_now() - s;
    if (st != FK_OK && st != FK_EDEGENERATE) return -1;
    *used = info.half_window;
  }
  return bench_median(runs, REPS);
}

/* The CLI on path: wall time, peak resident set (kB) of that child. */
static double time_cli(const char *cli, const char *path, const char *dir, long *maxrss_kb) {
  double s = bench_now();
  pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execl(cli, cli, "track", path, "-o", dir, (char *)NULL);
    _exit(127);
  }
  int status;
  struct rusage ru;
  if (pid < 0 || wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0)
    return -1;
  *maxrss_kb = ru.ru_maxrss;
  return bench_now() - s;
}

/* ---- (3) the GPS log -------------------------------------------------------
 * A day's drive (10^6 fixes at 10 Hz: 27.8 h, ~2250 km), built here so the
 * bench needs no data file: a road of straights (100-1500 m) and circular
 * arcs (radius 50-500 m, turning 15-150 degrees) in local east-north
 * metres, driven at v(t) = 22.5 + 7.5 sin(2 pi t / 900 s) (15-30 m/s, a
 * smooth speed profile), heights on a gentle grade (420 + 40 sin(s / 2 km):
 * at most 2%), Gaussian noise of 1 m in east and north and 2 m in height,
 * and printed as receivers print it (lat, lon to 7 decimals, ele to 1, ISO
 * 8601 times with milliseconds). Each arc turns towards the start once the
 * road is more than 20 km from it: a random walk of ~2000 segments would
 * wander ~50 km, and the small-area map below should stay small. */
#define FIXES 1000000
#define HZ 10
#define LAT0 47.3769
#define LON0 8.5417
#define R_EARTH 6371000.0
#define T0 1777629600LL /* 2026-05-01T10:00:00Z */
#define H_NOISE 1.0
#define V_NOISE 2.0

typedef struct road {
  double s0, len;  /* where the segment starts along the road, its length */
  double x0, y0;   /* its start, east and north (m) */
  double head0, k; /* its start heading (from east, anticlockwise), curvature */
  int arcs;        /* segments so far: straights and arcs alternate */
} road;

static double between(double a, double b) { return a + (b - a) * uniform(); }

/* The segment after r's. */
static void next_segment(road *r) {
  double e = r->x0, n = r->y0, h = r->head0 + r->k * r->len;
  if (r->k == 0) {
    e += r->len * cos(r->head0);
    n += r->len * sin(r->head0);
  } else {
    e += (sin(h) - sin(r->head0)) / r->k;
    n -= (cos(h) - cos(r->head0)) / r->k;
  }
  r->s0 += r->len;
  r->x0 = e;
  r->y0 = n;
  r->head0 = fmod(h, 2 * FK_PI);
  if (r->arcs++ % 2) { /* a straight */
    r->k = 0;
    r->len = between(100, 1500);
    return;
  }
  double radius = between(50, 500), turn = between(15, 150) * FK_PI / 180;
  double side = uniform() < 0.5 ? 1 : -1;
  /* Far out, turn to the side the start lies on (the sign of heading x home). */
  if (hypot(e, n) > 20000) side = cos(h) * -n - sin(h) * -e > 0 ? 1 : -1;
  r->k = side / radius;
  r->len = turn * radius;
}

/* The road's point at arc length s (s never decreases from call to call). */
static void road_at(road *r, double s, double *e, double *n, double *head) {
  while (s > r->s0 + r->len) next_segment(r);
  double d = s - r->s0;
  *head = r->head0 + r->k * d;
  if (r->k == 0) {
    *e = r->x0 + d * cos(r->head0);
    *n = r->y0 + d * sin(r->head0);
  } else {
    *e = r->x0 + (sin(*head) - sin(r->head0)) / r->k;
    *n = r->y0 - (cos(*head) - cos(r->head0)) / r->k;
  }
}

/* The drive into gpx_path (GPX 1.1, one trk, one trkseg, indented as
 * receivers write it) and csv_path (time,lat,lon,h; the time as seconds
 * since 1970). Both get the same printed strings, so the two files hold
 * the same values and differ only in their format. Times come from whole
 * milliseconds: no rounding can repeat or skip one. Bytes of each in *_bytes. */
static int make_drive(const char *gpx_path, const char *csv_path, long *gpx_bytes,
                      long *csv_bytes, double *km) {
  FILE *g = fopen(gpx_path, "w"), *c = fopen(csv_path, "w");
  if (!g || !c) {
    if (g) fclose(g);
    if (c) fclose(c);
    return -1;
  }
  fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<gpx version=\"1.1\" creator=\"frenetkit_track_bench\" "
        "xmlns=\"http://www.topografix.com/GPX/1/1\" "
        "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
        "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 "
        "http://www.topografix.com/GPX/1/1/gpx.xsd\">\n"
        "  <metadata>\n    <time>2026-05-01T10:00:00Z</time>\n  </metadata>\n"
        "  <trk>\n    <name>drive</name>\n    <trkseg>\n", g);
  fputs("time,lat,lon,h\n", c);
  state = 47; /* its own seed: the drive does not depend on (1) and (2) */
  road r = {.s0 = 0, .len = 500, .x0 = 0, .y0 = 0, .head0 = 0.3, .k = 0, .arcs = 0};
  const double w = 2 * FK_PI / 900, lat0 = LAT0 * FK_PI / 180;
  const double deg = 180 / FK_PI, coslat0 = cos(lat0);
  double s = 0;
  for (long i = 0; i < FIXES; i++) {
    const long long ms = 1000LL * i / HZ;
    const double t = 1e-3 * (double)ms;
    s = 22.5 * t + 7.5 / w * (1 - cos(w * t)); /* the integral of v */
    double e, n, head;
    road_at(&r, s, &e, &n, &head);
    e += H_NOISE * gauss();
    n += H_NOISE * gauss();
    const double h = 420 + 40 * sin(s / 2000) + V_NOISE * gauss();
    /* The spherical small-area map: this is a bench, not geodesy. */
    const double lat = LAT0 + deg * n / R_EARTH, lon = LON0 + deg * e / (R_EARTH * coslat0);
    char la[24], lo[24], el[24], date[32];
    snprintf(la, sizeof la, "%.7f", lat);
    snprintf(lo, sizeof lo, "%.7f", lon);
    snprintf(el, sizeof el, "%.1f", h);
    const time_t sec = (time_t)(T0 + ms / 1000);
    struct tm tm = {0};
    gmtime_r(&sec, &tm);
    strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &tm);
    fprintf(g, "      <trkpt lat=\"%s\" lon=\"%s\">\n        <ele>%s</ele>\n"
               "        <time>%s.%03dZ</time>\n      </trkpt>\n",
            la, lo, el, date, (int)(ms % 1000));
    fprintf(c, "%lld.%03d,%s,%s,%s\n", T0 + ms / 1000, (int)(ms % 1000), la, lo, el);
  }
  fputs("    </trkseg>\n  </trk>\n</gpx>\n", g);
  *gpx_bytes = ftell(g);
  *csv_bytes = ftell(c);
  *km = s / 1000;
  return (fclose(g) != 0) | (fclose(c) != 0) ? -1 : 0;
}

int main(int argc, char **argv) {
  const char *cli = argc > 1 ? argv[1] : "build/frenetkit";
  bench_use_threads();
  char dir[] = "/tmp/frenetkit-track-bench-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char clean_csv[128], noisy_csv[128];
  snprintf(clean_csv, sizeof clean_csv, "%s/clean.csv", dir);
  snprintf(noisy_csv, sizeof noisy_csv, "%s/noisy.csv", dir);
  fk_vec3 *p = malloc(N * sizeof *p), *q = malloc(N * sizeof *q);
  double *t = malloc(N * sizeof *t), *tq = malloc(N * sizeof *tq);
  fk_frames f;
  if (!p || !q || !t || !tq || make_track(0, p, t, clean_csv) ||
      make_track(NOISE, q, tq, noisy_csv) ||
      fk_frames_from_samples(t, p, N, &(fk_sample_opts){.order = 2, .half_window = FK_SAMPLE_WINDOW_NONE}, &f, NULL) !=
          FK_OK) {
    fprintf(stderr, "bench: cannot prepare the tracks in %s\n", dir);
    return 1;
  }
  long k_none, k_auto, k_noisy, rss_clean = -1, rss_noisy = -1;
  double none = time_frames(t, p, FK_SAMPLE_WINDOW_NONE, &f, &k_none);
  double autow = time_frames(t, p, FK_SAMPLE_WINDOW_AUTO, &f, &k_auto);
  double noisy = time_frames(tq, q, FK_SAMPLE_WINDOW_AUTO, &f, &k_noisy);
  fk_frames_free(&f);
  double cli_clean = time_cli(cli, clean_csv, dir, &rss_clean);
  double cli_noisy = time_cli(cli, noisy_csv, dir, &rss_noisy);

  printf("track: helix, %d points (%d turns); (1) order 2, (2) the CLI's default "
         "(--order auto); medians of %d runs\n", N, TURNS, REPS);
  printf("(1) frames from samples, clean, --smooth none (k = %ld) %7.0f ns/point (%.2f Mpoints/s)\n",
         k_none, 1e9 * none / N, N / none / 1e6);
  printf("    clean, --smooth auto (k = %ld)                     %7.0f ns/point (%.2f Mpoints/s)\n",
         k_auto, 1e9 * autow / N, N / autow / 1e6);
  printf("    noise %g m, --smooth auto (k = %ld)              %7.0f ns/point (%.2f Mpoints/s)\n",
         NOISE, k_noisy, 1e9 * noisy / N, N / noisy / 1e6);
  printf("(2) frenetkit track, clean CSV: %.2f s, peak %.0f bytes/point\n", cli_clean,
         1024.0 * (double)rss_clean / N);
  printf("    frenetkit track, noisy CSV: %.2f s, peak %.0f bytes/point\n", cli_noisy,
         1024.0 * (double)rss_noisy / N);
  free(p); free(q); free(t); free(tq);
  fflush(stdout); /* the rows so far, before (3)'s minutes */

  /* (3) The GPX run and the CSV run alternate, so that a change in the
   * machine's load (2 shared cores) falls on both alike and their ratio
   * stays fair; the peak is the largest of the runs. */
  char gpx[128], csv[128];
  snprintf(gpx, sizeof gpx, "%s/drive.gpx", dir);
  snprintf(csv, sizeof csv, "%s/drive.csv", dir);
  long gpx_bytes = 0, csv_bytes = 0, rss_gpx = -1, rss_csv = -1;
  double km = 0, run_gpx[REPS], run_csv[REPS], med_gpx = -1, med_csv = -1;
  if (make_drive(gpx, csv, &gpx_bytes, &csv_bytes, &km)) {
    fprintf(stderr, "bench: cannot write the drive in %s\n", dir);
  } else {
    int ok = 1;
    for (int r = 0; r < REPS && ok; r++) {
      long kb_gpx = -1, kb_csv = -1;
      run_gpx[r] = time_cli(cli, gpx, dir, &kb_gpx);
      run_csv[r] = time_cli(cli, csv, dir, &kb_csv);
      ok = run_gpx[r] > 0 && run_csv[r] > 0;
      if (kb_gpx > rss_gpx) rss_gpx = kb_gpx;
      if (kb_csv > rss_csv) rss_csv = kb_csv;
    }
    if (ok) { /* bench_median sorts: [0] and [REPS - 1] are then the extremes */
      med_gpx = bench_median(run_gpx, REPS);
      med_csv = bench_median(run_csv, REPS);
    }
  }
  printf("(3) GPS log: %d fixes at %d Hz (%.1f h, %.0f km), noise %g m / %g m, "
         "GPX %.0f MB, CSV %.0f MB\n", FIXES, HZ, (double)FIXES / HZ / 3600, km, H_NOISE,
         V_NOISE, gpx_bytes / 1e6, csv_bytes / 1e6);
  if (med_gpx > 0) {
    printf("    frenetkit track, GPX 1.1:      %.2f s (runs %.2f-%.2f s), peak %.0f bytes/fix\n",
           med_gpx, run_gpx[0], run_gpx[REPS - 1], 1024.0 * (double)rss_gpx / FIXES);
    printf("    frenetkit track, geodetic CSV: %.2f s (runs %.2f-%.2f s), peak %.0f bytes/fix\n",
           med_csv, run_csv[0], run_csv[REPS - 1], 1024.0 * (double)rss_csv / FIXES);
    printf("    GPX / CSV: %.2f\n", med_gpx / med_csv);
  } else {
    printf("    frenetkit track failed on the drive (its message above)\n");
  }
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  return system(cmd) == 0 && none > 0 && autow > 0 && noisy > 0 && cli_clean > 0 &&
                 cli_noisy > 0 && med_gpx > 0
             ? 0 : 1;
}
