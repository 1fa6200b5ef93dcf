#include "frenetkit/tube.h"

#include <math.h>

int fk_tube_fill(const fk_vec3 *point, const fk_vec3 *N, const fk_vec3 *B,
                 const unsigned char *degenerate, size_t n, double radius,
                 int sides, float *xyz, float *normals) {
  if (sides < FK_TUBE_MIN_SIDES || sides > FK_TUBE_MAX_SIDES ||
      !(radius > 0.0) || !isfinite(radius))
    return -1;
  size_t first = 0;
  while (degenerate && first < n && degenerate[first]) first++;
  if (first == n) return -1;

  double cs[FK_TUBE_MAX_SIDES], sn[FK_TUBE_MAX_SIDES];
  for (int k = 0; k < sides; k++) {
    cs[k] = cos(2.0 * FK_PI * k / sides);
    sn[k] = sin(2.0 * FK_PI * k / sides);
  }
  size_t frame = first;
  for (size_t i = 0; i < n; i++) {
    if (!degenerate || !degenerate[i]) frame = i;
    const fk_vec3 p = point[i], u = N[frame], v = B[frame];
    float *x = xyz + 3 * (size_t)sides * i, *m = normals + 3 * (size_t)sides * i;
    for (int k = 0; k < sides; k++) {
      double rx = cs[k] * u.x + sn[k] * v.x;
      double ry = cs[k] * u.y + sn[k] * v.y;
      double rz = cs[k] * u.z + sn[k] * v.z;
      x[3 * k] = (float)(p.x + radius * rx);
      x[3 * k + 1] = (float)(p.y + radius * ry);
      x[3 * k + 2] = (float)(p.z + radius * rz);
      m[3 * k] = (float)rx;
      m[3 * k + 1] = (float)ry;
      m[3 * k + 2] = (float)rz;
    }
  }
  return 0;
}

void fk_tube_strips(size_t n, int sides, int64_t *offsets, int64_t *conn) {
  const int64_t S = sides;
  for (int64_t k = 0; k <= S; k++) offsets[k] = 2 * (int64_t)n * k;
  for (int64_t k = 0; k < S; k++) {
    int64_t *c = conn + 2 * (int64_t)n * k, k1 = (k + 1) % S;
    for (int64_t i = 0; i < (int64_t)n; i++) {
      c[2 * i] = i * S + k;
      c[2 * i + 1] = i * S + k1;
    }
  }
}
