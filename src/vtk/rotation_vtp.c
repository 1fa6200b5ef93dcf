#include "frenetkit/vtk/rotation_vtp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frenetkit/quat.h"
#include "frenetkit/rotation_curve.h"
#include "vtp_util.h"

/* The samples with a rotation (q != 0), compacted: idx[k] is the sample of
 * the k-th one, cut[k] = 1 where a gap (a degenerate sample) precedes it. */
typedef struct regular {
  size_t m;
  size_t *idx;
  unsigned char *cut;
} regular;

/* Returns 0, or -1 if out of memory (r is then empty). */
static int regular_get(const fk_quat *q, size_t n, regular *r) {
  r->m = 0;
  r->idx = malloc((n ? n : 1) * sizeof *r->idx);
  r->cut = calloc(n ? n : 1, 1);
  if (!r->idx || !r->cut) {
    free(r->idx);
    free(r->cut);
    r->idx = NULL;
    r->cut = NULL;
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    if (fk_quat_norm2(q[i]) == 0) continue;
    r->cut[r->m] = r->m > 0 && r->idx[r->m - 1] + 1 != i;
    r->idx[r->m++] = i;
  }
  return 0;
}

static void regular_free(regular *r) {
  free(r->idx);
  free(r->cut);
}

/* The failure message when a poly could not be built from r's samples. */
static const char *build_failure(const regular *r) {
  return r->m ? "cannot allocate" : "no sample has a rotation";
}

/* Polyline cells through points first .. first + m - 1 in order, a new cell
 * starting at every k with cut[k] set (cut[0] is ignored; cut may be NULL),
 * appended to the cells already counted in *ncells / *nconn: call once with
 * offsets == NULL to count, then again to fill. */
static void polylines(size_t first, size_t m, const unsigned char *cut, int64_t *offsets,
                      int64_t *conn, size_t *ncells, size_t *nconn) {
  for (size_t k = 0; k < m; k++) {
    if (k == 0 || (cut && cut[k])) {
      if (offsets) offsets[*ncells] = (int64_t)*nconn;
      ++*ncells;
    }
    if (conn) conn[*nconn] = (int64_t)(first + k);
    ++*nconn;
  }
  if (offsets) offsets[*ncells] = (int64_t)*nconn;
}

/* A poly with m points, the point array t, and polylines over `blocks`
 * copies of the m points (block b holds points b m .. b m + m - 1). */
static fk_vtk_poly *lines_poly(size_t m, int blocks, const unsigned char *cut,
                               double **xyz, double **t) {
  fk_vtk_poly *p = fk_vtk_poly_create();
  if (!p) return NULL;
  const size_t np = m * (size_t)blocks;
  size_t ncells = 0, nconn = 0;
  for (int b = 0; b < blocks; b++) polylines(0, m, cut, NULL, NULL, &ncells, &nconn);
  int64_t *off, *conn;
  if (!(*xyz = fk_vtk_poly_points(p, np)) || !(*t = fk_vtk_poly_array_f64(p, "t", 1)) ||
      fk_vtk_poly_cells(p, FK_VTK_LINES, ncells, nconn, &off, &conn) != FK_VTK_OK)
    return p; /* the caller sees *xyz or *t NULL, or a cells error */
  ncells = nconn = 0;
  for (int b = 0; b < blocks; b++)
    polylines((size_t)b * m, m, cut, off, conn, &ncells, &nconn);
  return p;
}

fk_vtk_status fk_rotation_write_columns(const fk_quat *q, const double *t, size_t n,
                                        const char *path, fk_vtk_compression c,
                                        char *err, size_t errlen) {
  regular r;
  if (regular_get(q, n, &r)) return fk_vtp_fail(NULL, err, errlen, path, "out of memory");
  const size_t m = r.m;
  double *xyz = NULL, *tt = NULL;
  fk_vtk_poly *p = m ? lines_poly(m, 3, r.cut, &xyz, &tt) : NULL;
  unsigned char *col = xyz && tt ? fk_vtk_poly_array_u8(p, "column", 1) : NULL;
  if (col)
    for (int j = 0; j < 3; j++)
      for (size_t k = 0; k < m; k++) {
        size_t s = (size_t)j * m + k;
        fk_vec3 e = fk_rotcurve_column(q[r.idx[k]], j);
        memcpy(xyz + 3 * s, &e, sizeof e);
        tt[s] = t[r.idx[k]];
        col[s] = (unsigned char)(j + 1);
      }
  const char *why = build_failure(&r);
  regular_free(&r);
  return col ? fk_vtp_write(p, path, c, err, errlen) : fk_vtp_fail(p, err, errlen, path, why);
}

fk_vtk_status fk_rotation_write_ball(const fk_vec3 *x, const double *t, size_t n,
                                     const char *path, fk_vtk_compression c,
                                     char *err, size_t errlen) {
  /* a zero rotation vector is a real rotation (the identity): every sample
   * counts here; callers pass only the regular samples' vectors */
  unsigned char *cut = calloc(n ? n : 1, 1);
  size_t *starts = malloc((n + 1) * sizeof *starts);
  if (!cut || !starts) {
    free(cut);
    free(starts);
    return fk_vtp_fail(NULL, err, errlen, path, "out of memory");
  }
  size_t pieces = fk_rotcurve_segments(x, n, starts, n + 1);
  for (size_t k = 1; k < pieces; k++) cut[starts[k]] = 1;
  double *xyz = NULL, *tt = NULL;
  fk_vtk_poly *p = n ? lines_poly(n, 1, cut, &xyz, &tt) : NULL;
  free(cut);
  free(starts);
  if (!xyz || !tt) return fk_vtp_fail(p, err, errlen, path, n ? "cannot allocate" : "no samples");
  memcpy(xyz, x, n * sizeof *x);
  memcpy(tt, t, n * sizeof *t);
  return fk_vtp_write(p, path, c, err, errlen);
}

fk_vtk_status fk_rotation_write_sphere(double radius, const char *path,
                                       fk_vtk_compression c, char *err, size_t errlen) {
  enum { NLON = 48, NLAT = 24 };
  const size_t np = (size_t)NLON * (NLAT + 1);
  fk_vtk_poly *p = fk_vtk_poly_create();
  double *xyz = p ? fk_vtk_poly_points(p, np) : NULL;
  float *nrm = xyz ? fk_vtk_poly_array_f32(p, "Normals", 3) : NULL;
  int64_t *off, *conn;
  if (!nrm || fk_vtk_poly_cells(p, FK_VTK_POLYS, 2 * NLON * NLAT, 6 * NLON * NLAT, &off,
                                &conn) != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot allocate the sphere");
  for (int i = 0; i <= NLAT; i++)
    for (int j = 0; j < NLON; j++) {
      double th = FK_PI * i / NLAT, ph = 2 * FK_PI * j / NLON;
      double u[3] = {sin(th) * cos(ph), sin(th) * sin(ph), cos(th)};
      size_t s = (size_t)i * NLON + (size_t)j;
      for (int k = 0; k < 3; k++) {
        xyz[3 * s + (size_t)k] = radius * u[k];
        nrm[3 * s + (size_t)k] = (float)u[k];
      }
    }
  size_t cell = 0;
  for (int i = 0; i < NLAT; i++)
    for (int j = 0; j < NLON; j++) {
      int64_t a = i * NLON + j, b = i * NLON + (j + 1) % NLON;
      int64_t tri[2][3] = {{a, a + NLON, b}, {b, a + NLON, b + NLON}};
      for (int k = 0; k < 2; k++, cell++) {
        off[cell] = (int64_t)(3 * cell);
        memcpy(conn + 3 * cell, tri[k], sizeof tri[k]);
      }
    }
  off[cell] = (int64_t)(3 * cell);
  if (fk_vtk_poly_set_normals(p, "Normals") != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot set the normals");
  return fk_vtp_write(p, path, c, err, errlen);
}

fk_vtk_status fk_rotation_write_lift(const fk_quat *q, const double *t, size_t n,
                                     const char *path, fk_vtk_compression c,
                                     char *err, size_t errlen) {
  regular r;
  if (regular_get(q, n, &r)) return fk_vtp_fail(NULL, err, errlen, path, "out of memory");
  const size_t m = r.m;
  fk_quat *lift = malloc((m ? m : 1) * sizeof *lift);
  double *xyz = NULL, *tt = NULL, *qa = NULL;
  fk_vtk_poly *p = m && lift ? lines_poly(m, 1, r.cut, &xyz, &tt) : NULL;
  if (xyz && tt) qa = fk_vtk_poly_array_f64(p, "quaternion", 4);
  if (qa) {
    for (size_t k = 0; k < m; k++) lift[k] = q[r.idx[k]];
    const fk_quat pole = fk_rotcurve_stereo_pole(lift, m);
    for (size_t k = 0; k < m; k++) {
      fk_vec3 y = fk_rotcurve_stereo_project(lift[k], pole);
      memcpy(xyz + 3 * k, &y, sizeof y);
      memcpy(qa + 4 * k, &lift[k], sizeof lift[k]);
      tt[k] = t[r.idx[k]];
    }
  }
  const char *why = build_failure(&r);
  regular_free(&r);
  free(lift);
  return qa ? fk_vtp_write(p, path, c, err, errlen) : fk_vtp_fail(p, err, errlen, path, why);
}

fk_vtk_status fk_rotation_write_frame(const fk_quat *q, const double *t, size_t n,
                                      const char *path, fk_vtk_compression c,
                                      char *err, size_t errlen) {
  regular r;
  if (regular_get(q, n, &r)) return fk_vtp_fail(NULL, err, errlen, path, "out of memory");
  const size_t m = r.m;
  fk_vtk_poly *p = m ? fk_vtk_poly_create() : NULL;
  double *xyz = p ? fk_vtk_poly_points(p, m) : NULL;
  double *tt = xyz ? fk_vtk_poly_array_f64(p, "t", 1) : NULL;
  double *e[3] = {NULL, NULL, NULL}, *qa = NULL;
  const char *names[3] = {"e1", "e2", "e3"};
  for (int j = 0; j < 3 && tt; j++)
    if (!(e[j] = fk_vtk_poly_array_f64(p, names[j], 3))) tt = NULL;
  if (tt) qa = fk_vtk_poly_array_f64(p, "quaternion", 4);
  int64_t *off, *conn;
  int ok = qa && fk_vtk_poly_cells(p, FK_VTK_VERTS, m, m, &off, &conn) == FK_VTK_OK;
  if (ok) {
    for (size_t k = 0; k < m; k++) {
      const fk_quat rq = q[r.idx[k]];
      xyz[3 * k] = xyz[3 * k + 1] = xyz[3 * k + 2] = 0.0;
      tt[k] = t[r.idx[k]];
      for (int j = 0; j < 3; j++) {
        fk_vec3 col = fk_rotcurve_column(rq, j);
        memcpy(e[j] + 3 * k, &col, sizeof col);
      }
      memcpy(qa + 4 * k, &rq, sizeof rq);
      off[k] = (int64_t)k;
      conn[k] = (int64_t)k;
    }
    off[m] = (int64_t)m;
  }
  const char *why = build_failure(&r);
  regular_free(&r);
  return ok ? fk_vtp_write(p, path, c, err, errlen) : fk_vtp_fail(p, err, errlen, path, why);
}

fk_vtk_status fk_surface_write(const fk_surface *s, const char *path,
                               fk_vtk_compression c, char *err, size_t errlen) {
  const size_t nu = s->nu, nv = s->nv, np = nu * nv;
  if (nu < 2 || nv < 2) return fk_vtp_fail(NULL, err, errlen, path, "a surface needs 2 x 2 samples");
  const size_t nq = (nu - 1) * (nv - 1);
  fk_vtk_poly *p = fk_vtk_poly_create();
  double *xyz = p ? fk_vtk_poly_points(p, np) : NULL;
  double *nrm = xyz ? fk_vtk_poly_array_f64(p, "Normals", 3) : NULL;
  double *u = nrm ? fk_vtk_poly_array_f64(p, "u", 1) : NULL;
  double *v = u ? fk_vtk_poly_array_f64(p, "v", 1) : NULL;
  unsigned char *sing = v ? fk_vtk_poly_array_u8(p, "singular", 1) : NULL;
  int64_t *off, *conn;
  if (!sing || fk_vtk_poly_cells(p, FK_VTK_POLYS, nq, 4 * nq, &off, &conn) != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot allocate the surface");
  memcpy(xyz, s->point, np * sizeof *s->point);
  memcpy(nrm, s->normal, np * sizeof *s->normal);
  memcpy(sing, s->singular, np);
  for (size_t i = 0; i < nu; i++)
    for (size_t j = 0; j < nv; j++) {
      u[i * nv + j] = s->u[i];
      v[i * nv + j] = s->v[j];
    }
  size_t q = 0;
  for (size_t i = 0; i + 1 < nu; i++)
    for (size_t j = 0; j + 1 < nv; j++, q++) {
      off[q] = (int64_t)(4 * q);
      int64_t a = (int64_t)(i * nv + j);
      int64_t quad[4] = {a, a + (int64_t)nv, a + (int64_t)nv + 1, a + 1};
      memcpy(conn + 4 * q, quad, sizeof quad);
    }
  off[nq] = (int64_t)(4 * nq);
  if (fk_vtk_poly_set_normals(p, "Normals") != FK_VTK_OK)
    return fk_vtp_fail(p, err, errlen, path, "cannot set the normals");
  return fk_vtp_write(p, path, c, err, errlen);
}
