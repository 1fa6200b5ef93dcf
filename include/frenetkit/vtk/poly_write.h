/* frenetkit/vtk/poly_write.h -- write a poly (frenetkit/vtk/poly.h) as a
 * VTK XML PolyData file (.vtp), atomically, with one of VTK's compressors.
 *
 * Index of signatures
 * -------------------
 *   fk_vtk_status  fk_vtk_poly_write(const fk_vtk_poly *p, const char *path,
 *                                    fk_vtk_compression c, int level);
 *   fk_vtk_status  fk_vtk_compression_parse(const char *s, fk_vtk_compression *out);
 *   const char    *fk_vtk_compression_name(fk_vtk_compression c);
 *
 * The implementation is src/vtk/poly_write.cxx (C++, VTK linked privately).
 * Statuses, messages and threads are as in poly.h: after fk_vtk_poly_write,
 * fk_vtk_poly_status(p) and fk_vtk_poly_error(p) report its outcome, no C++
 * exception leaves it, and VTK's own error text ends up in the message
 * instead of on stderr.
 */
#ifndef FRENETKIT_VTK_POLY_WRITE_H
#define FRENETKIT_VTK_POLY_WRITE_H

#include "frenetkit/vtk/poly.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Compression of the appended binary data (VTK's block compressors). */
typedef enum fk_vtk_compression {
    FK_VTK_NONE = 0,     /* raw bytes                                */
    FK_VTK_ZLIB,         /* vtkZLibDataCompressor (VTK's default)    */
    FK_VTK_LZ4,          /* vtkLZ4DataCompressor: fastest            */
    FK_VTK_LZMA          /* vtkLZMADataCompressor: smallest, slowest */
} fk_vtk_compression;

/* Write the poly as a VTK XML PolyData file (.vtp) with vtkXMLPolyDataWriter:
 * binary, appended, raw (not base64), UInt64 block headers, Int64 ids,
 * little-endian on x86, compressed with c. level is the compression level
 * 1 (fastest) .. 9 (smallest); level <= 0 keeps VTK's default (5); level > 9
 * is FK_VTK_EINVAL; it is ignored for FK_VTK_NONE.
 *
 * Atomic replacement: the data are first written to a temporary file in the
 * same folder, named path + ".tmp.<pid>.<k>" (created exclusively, so two
 * writers never share it, and with the usual umask-derived permissions), and
 * renamed over path (POSIX rename: atomic on one filesystem) only after VTK
 * reports complete success. On any failure the temporary file is removed and
 * an existing file at path is left untouched. The data are not fsync()ed: the
 * guarantee is "readers never see a partial file", not durability across a
 * power loss.
 *
 * Checks before writing (FK_VTK_EINVAL, nothing created): p and path are not
 * NULL, path is not empty, every cell array obeys the rules of
 * fk_vtk_poly_cells (the message names the kind and the first bad index).
 * A poly without points (so without arrays or cells) is written as an
 * empty polydata, NumberOfPoints 0.
 * Errors: FK_VTK_EIO if the temporary cannot be created (missing folder,
 * permissions), written (disk full) or renamed (e.g. path is a directory);
 * FK_VTK_ENOMEM; FK_VTK_EVTK for other VTK failures. The message names path,
 * the temporary name when it matters, and the system's or VTK's reason.
 * `level` and `c` are validated first (FK_VTK_EINVAL for unknown values).
 * The poly is logically const: only its status and message are updated. */
fk_vtk_status fk_vtk_poly_write(const fk_vtk_poly *p, const char *path,
                                fk_vtk_compression c, int level);

/* Parse "none", "zlib", "lz4" or "lzma" (exactly, lower case) into *out.
 * FK_VTK_OK; FK_VTK_EINVAL if s or out is NULL; FK_VTK_EPARSE for any other
 * string (then *out is unchanged). */
fk_vtk_status fk_vtk_compression_parse(const char *s, fk_vtk_compression *out);

/* The name accepted by fk_vtk_compression_parse ("none", ...), or "unknown".
 * Static, never NULL. */
const char *fk_vtk_compression_name(fk_vtk_compression c);

#ifdef __cplusplus
}
#endif

#endif /* FRENETKIT_VTK_POLY_WRITE_H */
