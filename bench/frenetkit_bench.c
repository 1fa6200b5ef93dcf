/* make bench: the helix at 10^6 samples, every number measured in this run.
 *   (1) alpha alone, once per sample: the floor to compare against
 *   (2) differentiation + frames + quaternions + rotation vectors (with the
 *       threads the CLI would use: FRENETKIT_THREADS, else all cores)
 *   (3) the whole analyze run: (2) + tube + writing .vtp and .json
 *   (4) the peer: VTK alone (vtkTubeFilter, default normals; default zlib)
 *   (5) peak memory of `frenetkit analyze` per sample (a child process)
 *   (6) the verification's arithmetic: one jet as the sweep makes it (the
 *       stencils at h and h / 2, the bars, the check; diff.h) from values
 *       already evaluated, against the peer of a bare order-8 jet (D1..D3
 *       from one central stencil each, no bars, no check)
 * Medians of repeated runs; the machine is shared and noisy. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"
#include "frenetkit/curve.h"
#include "frenetkit/diff.h"
#include "frenetkit/fornberg.h"
#include "frenetkit/frames.h"
#include "frenetkit/vtk/frames_vtp.h"
#include "frenetkit/vtk/poly_write.h"
#include "vtk_peer.h"

#define N 1000000
#define SIDES 12

static volatile double sink;

/* (6): per jet, from the helix's values at t + i h / 2 (centre index 2R).
 * Each pass changes one value by 1e-300 so that no pass can be hoisted. */
static void bench_jets(long reps, double *checked, double *bare) {
  fk_diff d;
  if (fk_diff_init(&d, 8) != 0) return;
  const int R = fk_diff_half_width(&d);
  const double t = 0.3, h = 0.06;
  fk_vec3 fine[FK_DIFF_MAX_FINE];
  double err[FK_DIFF_MAX_FINE] = {0};
  for (int i = -2 * R; i <= 2 * R; i++) {
    const double u = t + i * 0.5 * h;
    fine[i + 2 * R] = (fk_vec3){cos(u), sin(u), 0.5 * u};
  }
  double w[4][2 * FK_FORNBERG_MAX_POINTS + 1];
  const int r[4] = {0, 4, 4, 5}; /* order 8: half-widths 4, 4, 5 */
  for (int m = 1; m <= 3; m++) fk_central_weights(m, r[m], w[m]);
  const fk_vec3 noise = {1e-16, 1e-16, 1e-16};
  double acc = 0, s = bench_now();
  for (long k = 0; k < reps; k++) {
    fine[2 * R].x = 1e-300 * (double)(k & 1) + cos(t);
    fk_jet j;
    fk_diff_apply(&d, fine + 2 * R, err + 2 * R, t, h, &j);
    fk_diff_bound(&d, &j, noise, noise);
    acc += j.d[3].x + j.err[1].y + j.verified;
  }
  *checked = bench_now() - s;
  s = bench_now();
  for (long k = 0; k < reps; k++) {
    fine[2 * R].x = 1e-300 * (double)(k & 1) + cos(t);
    double hm = 1;
    for (int m = 1; m <= 3; m++) {
      hm *= h;
      fk_vec3 D = {0, 0, 0};
      for (int jj = -r[m]; jj <= r[m]; jj++) {
        const fk_vec3 f = fine[2 * (jj + R)];
        const double c = w[m][jj + r[m]] / hm;
        D.x += c * f.x, D.y += c * f.y, D.z += c * f.z;
      }
      acc += D.x + D.y + D.z;
    }
  }
  *bare = bench_now() - s;
  sink = acc;
}

int main(int argc, char **argv) {
  const char *cli = argc > 1 ? argv[1] : "build/frenetkit";
  bench_use_threads();
  char dir[] = "/tmp/frenetkit-bench-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  const fk_curve *c = fk_catalog_find("helix");
  double p[3];
  fk_curve_default_params(c, p);
  const double t0 = c->t0, t1 = c->t1;
  enum { REPS = 5, SLOW_REPS = 3 };
  double bare[REPS], frames[REPS], whole[SLOW_REPS], peer[SLOW_REPS];

  for (int r = 0; r < REPS; r++) {
    double s = bench_now(), acc = 0;
    for (long i = 0; i < N; i++) {
      fk_vec3 v = c->alpha(t0 + (t1 - t0) * (double)i / (N - 1), p);
      acc += v.x + v.y + v.z;
    }
    bare[r] = bench_now() - s;
    sink = acc;
  }
  /* (2) into buffers that exist already (what it costs to compute), and
   * (2') with fresh ones (what it costs on this machine, where first
   * touching new memory is expensive). */
  fk_frames f;
  double cold[REPS];
  for (int r = 0; r < REPS; r++) {
    double s = bench_now();
    if (fk_frames_compute(c->alpha, p, t0, t1, N, 8, &f, NULL) != FK_OK) return 1;
    cold[r] = bench_now() - s;
    s = bench_now();
    if (fk_frames_compute_into(c->alpha, p, t0, t1, 8, &f, NULL) != FK_OK) return 1;
    frames[r] = bench_now() - s;
    if (r + 1 < REPS) fk_frames_free(&f);
  }
  char curve_path[256], tube_path[256], err[512];
  snprintf(curve_path, sizeof curve_path, "%s/helix.vtp", dir);
  snprintf(tube_path, sizeof tube_path, "%s/helix_tube.vtp", dir);
  for (int r = 0; r < SLOW_REPS; r++) {
    /* As analyze does it: frames straight into the file's buffers. */
    fk_frames g;
    fk_vtk_poly *poly;
    double s = bench_now();
    if (fk_frames_curve_poly(N, &poly, &g, err, sizeof err) ||
        fk_frames_compute_into(c->alpha, p, t0, t1, 8, &g, NULL) != FK_OK ||
        fk_vtk_poly_write(poly, curve_path, FK_VTK_LZ4, 0) ||
        fk_frames_write_tube(&g, 0.1, SIDES, tube_path, FK_VTK_LZ4, err, sizeof err)) {
      fprintf(stderr, "bench: %s\n", err);
      return 1;
    }
    whole[r] = bench_now() - s;
    fk_vtk_poly_free(poly);
  }
  char peer_tube[256], peer_line[256];
  snprintf(peer_tube, sizeof peer_tube, "%s/peer_tube.vtp", dir);
  snprintf(peer_line, sizeof peer_line, "%s/peer.vtp", dir);
  for (int r = 0; r < SLOW_REPS; r++) {
    double s = bench_now();
    /* The peer starts from the same points; making them is not charged. */
    if (fk_vtk_peer_tube_and_write(&f.point[0].x, N, 0.1, SIDES, peer_tube, peer_line,
                                   err, sizeof err)) {
      fprintf(stderr, "bench: peer: %s\n", err);
      return 1;
    }
    peer[r] = bench_now() - s;
  }
  fk_frames_free(&f);

  /* (5): a child runs the CLI; its peak resident set from wait4. */
  long maxrss_kb = -1;
  pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execl(cli, cli, "analyze", "helix", "-n", "1000000", "-o", dir, (char *)NULL);
    _exit(127);
  }
  int status;
  struct rusage ru;
  /* The only child: RUSAGE_CHILDREN's peak is the CLI's. */
  if (pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status) &&
      WEXITSTATUS(status) == 0 && getrusage(RUSAGE_CHILDREN, &ru) == 0)
    maxrss_kb = ru.ru_maxrss;

  double jet_checked[REPS], jet_bare[REPS];
  for (int r = 0; r < REPS; r++) bench_jets(N, &jet_checked[r], &jet_bare[r]);

  double b = bench_median(bare, REPS), fr = bench_median(frames, REPS), co = bench_median(cold, REPS);
  double w = bench_median(whole, SLOW_REPS), pe = bench_median(peer, SLOW_REPS);
  printf("helix, %d samples, order 8, tube of %d sides (medians of %d / %d runs)\n",
         N, SIDES, REPS, SLOW_REPS);
  printf("(1) alpha once per sample          %8.1f ns/sample\n", 1e9 * b / N);
  printf("(2) frames, quaternions, log       %8.1f ns/sample  = %.1f x (1)\n",
         1e9 * fr / N, fr / b);
  printf("    the same into fresh memory     %8.1f ns/sample  = %.1f x (1)\n",
         1e9 * co / N, co / b);
  printf("(3) whole analyze (tube, writing)  %8.3f s\n", w);
  printf("(4) VTK alone (vtkTubeFilter, zlib)%8.3f s  = %.1f x (3)\n", pe, pe / w);
  if (maxrss_kb > 0)
    printf("(5) peak memory of analyze         %8.0f bytes/sample (%ld MB)\n",
           1024.0 * (double)maxrss_kb / N, maxrss_kb / 1024);
  else
    printf("(5) peak memory: could not run %s\n", cli);
  const double jc = bench_median(jet_checked, REPS), jb = bench_median(jet_bare, REPS);
  printf("(6) one jet with bars and check    %8.1f ns/jet     = %.1f x a bare order-8 jet"
         " (%.1f ns), one thread\n", 1e9 * jc / N, jc / jb, 1e9 * jb / N);
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  return system(cmd) == 0 ? 0 : 1;
}
