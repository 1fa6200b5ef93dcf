/* vtk_peer.h -- "VTK alone", the peer that frenetkit_bench compares
 * frenetkit to (bench/vtk_peer.cxx; not part of the installed library).
 * tests/vtk/test_vtk_writer.c checks it too, so that the benchmark's
 * figure (4) measures a peer that works.
 *
 *   int fk_vtk_peer_tube_and_write(const double *xyz, size_t n, double radius,
 *                                  int sides, const char *tube_path,
 *                                  const char *line_path, char *err,
 *                                  size_t errlen);
 */
#ifndef FK_BENCH_VTK_PEER_H
#define FK_BENCH_VTK_PEER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Builds the polyline xyz (n >= 2 points, 3n doubles, copied once into a
 * vtkPoints, one polyline cell through them in order) in VTK, runs
 * vtkTubeFilter with
 * radius > 0 and sides >= 3 and VTK's own normals (none supplied: the filter
 * computes its sliding normals; no capping, constant radius), and writes the
 * tube to tube_path and the polyline to line_path with vtkXMLPolyDataWriter's
 * defaults in every respect (appended, base64-encoded, zlib level 5, UInt32
 * headers) written directly to the final names. Either path may be NULL to
 * skip that file (then its time is not spent).
 * Returns 0 on success; non-zero on failure, with a message naming the step
 * and path copied into err (truncated to errlen - 1 bytes and always
 * NUL-terminated when errlen > 0; err may be NULL when errlen == 0). */
int fk_vtk_peer_tube_and_write(const double *xyz, size_t n, double radius,
                               int sides, const char *tube_path,
                               const char *line_path, char *err,
                               size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
