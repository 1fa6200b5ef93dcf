/* The tube sweep: every vertex lies at the radius from its curve point in
 * the plane of (N, B), its normal is the unit radial direction, the
 * cross-section turns with the frame, and the strips index every vertex. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "frenetkit/tube.h"
#include "frenetkit/vec3.h"

/* Floats: 2^-24 relative rounding of coordinates of size ~3, so positions
 * agree to ~1e-6 and unit normals to ~1e-7. */
#define POS_TOL 1e-6
#define DIR_TOL 1e-6

int main(void) {
  enum { n = 50, S = 7 };
  fk_vec3 p[n], N[n], B[n];
  unsigned char deg[n] = {0};
  for (int i = 0; i < n; i++) { /* a circle's frame, turning with t */
    double t = 0.1 * i;
    p[i] = (fk_vec3){cos(t), sin(t), 0.5 * t};
    N[i] = (fk_vec3){-cos(t), -sin(t), 0};
    B[i] = (fk_vec3){0.5 * sin(t) / sqrt(1.25), -0.5 * cos(t) / sqrt(1.25), 1 / sqrt(1.25)};
  }
  deg[20] = 1; /* no frame here: the previous one is used */
  float xyz[3 * n * S], nrm[3 * n * S];
  const double r = 0.05;
  CHECK(fk_tube_fill(p, N, B, deg, n, r, S, xyz, nrm) == 0);
  for (int i = 0; i < n; i++) {
    int f = i == 20 ? 19 : i;
    for (int k = 0; k < S; k++) {
      const float *x = xyz + 3 * (S * i + k), *m = nrm + 3 * (S * i + k);
      double th = 2 * FK_PI * k / S;
      fk_vec3 want = fk_vec3_add(fk_vec3_scale(N[f], cos(th)), fk_vec3_scale(B[f], sin(th)));
      CHECK_NEAR(m[0], want.x, DIR_TOL);
      CHECK_NEAR(m[1], want.y, DIR_TOL);
      CHECK_NEAR(m[2], want.z, DIR_TOL);
      CHECK_NEAR(x[0], p[i].x + r * want.x, POS_TOL);
      CHECK_NEAR(x[1], p[i].y + r * want.y, POS_TOL);
      CHECK_NEAR(x[2], p[i].z + r * want.z, POS_TOL);
    }
  }
  /* Strips: S of them, each 2n ids alternating ring i side k, ring i side
   * k+1 (mod S); every vertex is used exactly twice. */
  int64_t off[S + 1], *conn = malloc(sizeof(int64_t) * 2 * n * S);
  int used[n * S] = {0};
  fk_tube_strips(n, S, off, conn);
  CHECK(off[0] == 0 && off[S] == 2 * n * S);
  for (int k = 0; k < S; k++)
    for (int i = 0; i < n; i++) {
      CHECK(conn[off[k] + 2 * i] == i * S + k);
      CHECK(conn[off[k] + 2 * i + 1] == i * S + (k + 1) % S);
    }
  for (int j = 0; j < 2 * n * S; j++) used[conn[j]]++;
  for (int j = 0; j < n * S; j++) CHECK(used[j] == 2);
  free(conn);
  /* Bad arguments and no frame at all are refused. */
  CHECK(fk_tube_fill(p, N, B, deg, n, r, 2, xyz, nrm) == -1);
  CHECK(fk_tube_fill(p, N, B, deg, n, -1, S, xyz, nrm) == -1);
  CHECK(fk_tube_fill(p, N, B, deg, n, NAN, S, xyz, nrm) == -1);
  for (int i = 0; i < n; i++) deg[i] = 1;
  CHECK(fk_tube_fill(p, N, B, deg, n, r, S, xyz, nrm) == -1);
  return fk_check_failures();
}
