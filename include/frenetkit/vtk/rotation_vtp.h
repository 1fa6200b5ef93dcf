/* frenetkit/vtk/rotation_vtp.h -- rotation curves and surfaces written for
 * ParaView (section 23.5 and 23.7).
 *
 *   fk_vtk_status fk_rotation_write_columns(const fk_quat *q, const double *t, size_t n,
 *                                           const char *path, fk_vtk_compression c,
 *                                           char *err, size_t errlen);
 *   fk_vtk_status fk_rotation_write_ball(const fk_vec3 *x, const double *t, size_t n,
 *                                        const char *path, fk_vtk_compression c,
 *                                        char *err, size_t errlen);
 *   fk_vtk_status fk_rotation_write_sphere(double radius, const char *path,
 *                                          fk_vtk_compression c, char *err, size_t errlen);
 *   fk_vtk_status fk_rotation_write_lift(const fk_quat *q, const double *t, size_t n,
 *                                        const char *path, fk_vtk_compression c,
 *                                        char *err, size_t errlen);
 *   fk_vtk_status fk_rotation_write_frame(const fk_quat *q, const double *t, size_t n,
 *                                         const char *path, fk_vtk_compression c,
 *                                         char *err, size_t errlen);
 *   fk_vtk_status fk_surface_write(const fk_surface *s, const char *path,
 *                                  fk_vtk_compression c, char *err, size_t errlen);
 *
 * The files, for a rotation curve gamma sampled as unit quaternions q_i
 * (sign-continuous) at t_i:
 *   columns  the traces gamma(t) e1, gamma(t) e2, gamma(t) e3 on the unit
 *            sphere (Figure 23.5; for a Frenet rotation curve the T, N, B
 *            indicatrices of Figure 23.8): three polyline cells in that
 *            order, point arrays t and column (1, 2, 3);
 *   ball     the rotation vectors x_i in B3(pi), one polyline cell per piece
 *            between passages through the boundary sphere to the antipode
 *            (fk_rotcurve_segments), point array t;
 *   sphere   the boundary sphere S2(pi) as a triangulated surface, to show
 *            translucent around the ball curve;
 *   lift     the lift q_i projected stereographically from S3 to R3, from a
 *            pole far from it (fk_rotcurve_stereo_pole), so that a lift ending at
 *            -q shows as an open curve; point arrays t and quaternion;
 *   frame    the rotating frame, glyph-ready: one vertex per sample at the
 *            origin with point arrays t, e1, e2, e3 (the columns of R[q]) and
 *            quaternion.
 * Samples whose quaternion is 0 (a degenerate Frenet frame) are left out of
 * every file and break the polylines. All files are written atomically.
 */
#ifndef FRENETKIT_ROTATION_VTP_H
#define FRENETKIT_ROTATION_VTP_H

#include <stddef.h>

#include "frenetkit/surface.h"
#include "frenetkit/types.h"
#include "frenetkit/vtk/poly_write.h"

#ifdef __cplusplus
extern "C" {
#endif

fk_vtk_status fk_rotation_write_columns(const fk_quat *q, const double *t, size_t n,
                                        const char *path, fk_vtk_compression c,
                                        char *err, size_t errlen);
fk_vtk_status fk_rotation_write_ball(const fk_vec3 *x, const double *t, size_t n,
                                     const char *path, fk_vtk_compression c,
                                     char *err, size_t errlen);
/* A UV sphere of 48 x 24 quads split into triangles, outward Normals. */
fk_vtk_status fk_rotation_write_sphere(double radius, const char *path,
                                       fk_vtk_compression c, char *err, size_t errlen);
fk_vtk_status fk_rotation_write_lift(const fk_quat *q, const double *t, size_t n,
                                     const char *path, fk_vtk_compression c,
                                     char *err, size_t errlen);
fk_vtk_status fk_rotation_write_frame(const fk_quat *q, const double *t, size_t n,
                                      const char *path, fk_vtk_compression c,
                                      char *err, size_t errlen);
/* The surface as quads (nu - 1)(nv - 1), with point arrays u, v, Normals and
 * singular (UInt8). */
fk_vtk_status fk_surface_write(const fk_surface *s, const char *path,
                               fk_vtk_compression c, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
