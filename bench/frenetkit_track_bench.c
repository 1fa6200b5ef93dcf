/* make bench, part 3: a measured track of 10^6 points, clean and noisy.
 *   (1) fk_frames_from_samples on the points in memory (threads as
 *       frames.h: FRENETKIT_THREADS, else all cores), --smooth none and
 *       auto on the clean track, auto on the noisy one: points per second;
 *   (2) `frenetkit track FILE` on the same tables written as CSV (reading,
 *       differentiation, RMF, tube, writing every file): wall time and peak
 *       memory per point (a child process, wait4).
 * The track: the helix (2 cos u, 2 sin u, 0.5 u) over 400 turns, 2500
 * samples per turn, printed with 9 decimals (clean) or with Gaussian noise
 * of 1e-4 m added (noisy; a fixed seed). Medians of repeated runs. */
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

int main(int argc, char **argv) {
  const char *cli = argc > 1 ? argv[1] : "build/frenetkit";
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

  printf("track: helix, %d points (%d turns), order 2 (track's default), medians of %d runs\n", N, TURNS, REPS);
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
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  return system(cmd) == 0 && none > 0 && autow > 0 && noisy > 0 && cli_clean > 0 &&
                 cli_noisy > 0
             ? 0 : 1;
}
