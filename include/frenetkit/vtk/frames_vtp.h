/* frenetkit/vtk/frames_vtp.h -- analysed frames written for ParaView.
 *
 *   fk_vtk_status fk_frames_curve_poly(size_t n, fk_vtk_poly **poly, fk_frames *view,
 *                                      char *err, size_t errlen);
 *   fk_vtk_status fk_frames_write_tube(const fk_frames *f, double radius, int sides,
 *                                      const char *path, fk_vtk_compression c,
 *                                      char *err, size_t errlen);
 *
 * The curve file is one polyline cell through the samples in order, with
 * the point arrays (Float64 unless noted)
 *   t, T, N, B, curvature, torsion, curvature_error, torsion_error, speed,
 *   arclength, speed_rate, tangent_error, frame_error, quaternion (4: a b c d, scalar first), rotation_vector,
 *   darboux (tau T + kappa B), degenerate (UInt8: 1 where the frame is
 *   undefined), unverified (UInt8: 1 where no difference step passed the
 *   check of diff.h; the four bars are +infinity there),
 * N being the active Normals. The tube (tube.h) is triangle strips in
 * single precision with outward Normals and the scalar arrays t, curvature,
 * torsion, curvature_error, torsion_error, speed, arclength (Float32), the
 * active Scalars being curvature. Both are written atomically by the
 * adapter (poly_write.h). On failure err gets a one-line message naming
 * the file (or the polydata being built).
 */
#ifndef FRENETKIT_FRAMES_VTP_H
#define FRENETKIT_FRAMES_VTP_H

#include <stddef.h>

#include "frenetkit/frames.h"
#include "frenetkit/vtk/poly_write.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The curve's polydata for n samples, with every array allocated and view's
 * arrays pointing into them: fk_frames_compute_into(..., view, ...) then
 * fills the file's own buffers, and fk_vtk_poly_write(*poly, ...) writes
 * them with no copy. The polyline cell and the Normals are set. The view
 * belongs to *poly: free the poly (fk_vtk_poly_free), never the view. */
fk_vtk_status fk_frames_curve_poly(size_t n, fk_vtk_poly **poly, fk_frames *view,
                                   char *err, size_t errlen);

/* The tube swept by f's frames, written to path. */
fk_vtk_status fk_frames_write_tube(const fk_frames *f, double radius,
                                   int sides, const char *path,
                                   fk_vtk_compression c, char *err,
                                   size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
