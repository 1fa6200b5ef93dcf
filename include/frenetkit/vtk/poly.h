/* frenetkit/vtk/poly.h -- write VTK XML PolyData (.vtp) files from C.
 *
 * This is the only part of frenetkit that touches VTK. The interface is C;
 * the implementation (src/vtk/poly.cxx) is C++ and links VTK privately,
 * so a program using this header needs no VTK headers of its own.
 *
 * Index of signatures
 * -------------------
 *   fk_vtk_poly   *fk_vtk_poly_create(void);
 *   void           fk_vtk_poly_free(fk_vtk_poly *p);
 *   double        *fk_vtk_poly_points(fk_vtk_poly *p, size_t n);
 *   float         *fk_vtk_poly_points_f32(fk_vtk_poly *p, size_t n);
 *   double        *fk_vtk_poly_array_f64(fk_vtk_poly *p, const char *name, int ncomp);
 *   float         *fk_vtk_poly_array_f32(fk_vtk_poly *p, const char *name, int ncomp);
 *   unsigned char *fk_vtk_poly_array_u8 (fk_vtk_poly *p, const char *name, int ncomp);
 *   int32_t       *fk_vtk_poly_array_i32(fk_vtk_poly *p, const char *name, int ncomp);
 *   int            fk_vtk_poly_cells(fk_vtk_poly *p, fk_vtk_cell_kind kind,
 *                                    size_t ncells, size_t nconn,
 *                                    int64_t **offsets, int64_t **connectivity);
 *   int            fk_vtk_poly_set_normals(fk_vtk_poly *p, const char *name);
 *   int            fk_vtk_poly_set_scalars(fk_vtk_poly *p, const char *name);
 *   size_t         fk_vtk_poly_npoints(const fk_vtk_poly *p);
 *   int            fk_vtk_poly_points_info(const fk_vtk_poly *p,
 *                                    fk_vtk_type *type, const void **data);
 *   size_t         fk_vtk_poly_array_count(const fk_vtk_poly *p);
 *   int            fk_vtk_poly_array_info(const fk_vtk_poly *p, size_t k,
 *                                    const char **name, int *ncomp,
 *                                    fk_vtk_type *type, const void **data);
 *   fk_vtk_status  fk_vtk_poly_write(const fk_vtk_poly *p, const char *path,
 *                                    fk_vtk_compression c, int level);
 *   fk_vtk_status  fk_vtk_poly_status(const fk_vtk_poly *p);
 *   const char    *fk_vtk_poly_error(const fk_vtk_poly *p);
 *   const char    *fk_vtk_status_str(fk_vtk_status s);
 *   fk_vtk_status  fk_vtk_compression_parse(const char *s, fk_vtk_compression *out);
 *   const char    *fk_vtk_compression_name(fk_vtk_compression c);
 *   int            fk_vtk_peer_tube_and_write(const double *xyz, size_t n,
 *                                    double radius, int sides,
 *                                    const char *tube_path, const char *line_path,
 *                                    char *err, size_t errlen);
 *
 * The model: allocate, then fill in place
 * ---------------------------------------
 * A poly is an opaque handle around one vtkPolyData. Every allocating call
 * returns a pointer INTO the VTK array that will be written, so a caller
 * fills the data exactly once and nothing is copied between filling and
 * writing (a 10^6-point polyline with a dozen arrays, or a 12x10^6-point
 * tube, costs its own size and no more):
 *
 *     fk_vtk_poly *p = fk_vtk_poly_create();
 *     double *xyz = fk_vtk_poly_points(p, n);           // 3n doubles
 *     double *T   = fk_vtk_poly_array_f64(p, "T", 3);   // 3n doubles
 *     int64_t *off, *conn;
 *     fk_vtk_poly_cells(p, FK_VTK_LINES, 1, n, &off, &conn);
 *     ... fill xyz[3i+k], T[3i+k], off[0] = 0, off[1] = n, conn[i] = i ...
 *     if (fk_vtk_poly_write(p, "out.vtp", FK_VTK_ZLIB, 0) != FK_VTK_OK)
 *         fprintf(stderr, "%s\n", fk_vtk_poly_error(p));
 *     fk_vtk_poly_free(p);
 *
 * Ownership and lifetime. All memory returned by this module belongs to the
 * poly: never free() it. A returned pointer stays valid until the poly is
 * freed or until the same slot is allocated again (points: any later
 * fk_vtk_poly_points* call; an array: a later array call with the same name;
 * cells: a later fk_vtk_poly_cells call with the same kind). Freshly
 * allocated memory is NOT initialised; fill every entry before writing.
 *
 * Layout. Points and point-data arrays are interleaved (array-of-structs):
 * tuple i, component k is at [ncomp*i + k]. An array of fk_vec3 is an array
 * of 3n doubles (see frenetkit/types.h), so one may cast T to fk_vec3 *.
 *
 * Order of calls. Points first (they fix the point count n), then point
 * arrays (each has n tuples), cells, active attributes, in any order; write
 * any number of times. To change n, create a new poly: re-allocating points
 * with a different count is refused once point arrays exist, because it would
 * silently invalidate them.
 *
 * Errors. Functions returning a pointer return NULL on failure; functions
 * returning int or fk_vtk_status return FK_VTK_OK (0) on success and a
 * status otherwise. After any call on a poly, fk_vtk_poly_status() and
 * fk_vtk_poly_error() report the outcome of the LAST call on it ("" and
 * FK_VTK_OK after a success). Messages name the file and what failed. No C++
 * exception ever leaves this interface: std::bad_alloc becomes FK_VTK_ENOMEM,
 * anything else FK_VTK_EINTERNAL. A failed call leaves the poly as it was
 * before the call (a failed re-allocation keeps the old slot and its
 * pointer valid). Large buffers come from malloc, not from VTK's allocator,
 * which aborts on failure in some VTK builds. A NULL handle is accepted
 * everywhere and reported as FK_VTK_EINVAL (or ignored, by fk_vtk_poly_free).
 * VTK's own error and warning text for our objects is captured into the
 * message instead of being printed to stderr.
 *
 * Threads. Distinct polys may be used from distinct threads; one poly must
 * not be used by two threads at once.
 */
#ifndef FRENETKIT_VTK_WRITER_H
#define FRENETKIT_VTK_WRITER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes (0 is success). fk_vtk_status_str() gives a short text. */
typedef enum fk_vtk_status {
    FK_VTK_OK = 0,       /* success */
    FK_VTK_EINVAL,       /* bad argument: NULL, zero/oversized count, bad name,
                            no points yet, inconsistent cells, bad level ...  */
    FK_VTK_ENOMEM,       /* an allocation failed (VTK or C++)                */
    FK_VTK_EIO,          /* the file (or its temporary) could not be created,
                            written or renamed                               */
    FK_VTK_EVTK,         /* VTK reported an error not covered by the above   */
    FK_VTK_EPARSE,       /* a string did not name a known value              */
    FK_VTK_EINTERNAL     /* an unexpected C++ exception (a bug: report it)   */
} fk_vtk_status;

/* The four cell arrays of a vtkPolyData. */
typedef enum fk_vtk_cell_kind {
    FK_VTK_VERTS = 0,    /* vertices / poly-vertices                 */
    FK_VTK_LINES,        /* lines / polylines                        */
    FK_VTK_STRIPS,       /* triangle strips                          */
    FK_VTK_POLYS         /* polygons (triangles, quads, ...)         */
} fk_vtk_cell_kind;

/* Compression of the appended binary data (VTK's block compressors). */
typedef enum fk_vtk_compression {
    FK_VTK_NONE = 0,     /* raw bytes                                */
    FK_VTK_ZLIB,         /* vtkZLibDataCompressor (VTK's default)    */
    FK_VTK_LZ4,          /* vtkLZ4DataCompressor: fastest            */
    FK_VTK_LZMA          /* vtkLZMADataCompressor: smallest, slowest */
} fk_vtk_compression;

typedef struct fk_vtk_poly fk_vtk_poly;

/* A new, empty poly (no points, no arrays, no cells). NULL if out of memory. */
fk_vtk_poly *fk_vtk_poly_create(void);

/* Release the poly and every buffer it handed out. NULL is a no-op. */
void fk_vtk_poly_free(fk_vtk_poly *p);

/* Allocate the points: n >= 1 points, returned as 3n doubles (x0 y0 z0 x1
 * ...) to fill, stored and written as Float64. fk_vtk_poly_points_f32 is the
 * same with 3n floats, written as Float32 (halves the size; use it only when
 * 7 significant digits are enough). Calling either again replaces the points
 * (same n required once point arrays exist); the old pointer becomes invalid.
 * NULL on failure: FK_VTK_EINVAL if p is NULL, n == 0, 3n overflows, or
 * arrays exist for another n; FK_VTK_ENOMEM if the allocation fails. */
double *fk_vtk_poly_points(fk_vtk_poly *p, size_t n);
float *fk_vtk_poly_points_f32(fk_vtk_poly *p, size_t n);

/* Number of points allocated so far (0 if none or p is NULL). */
size_t fk_vtk_poly_npoints(const fk_vtk_poly *p);

/* The element type of the points or of a point array, as allocated. */
typedef enum fk_vtk_type {
    FK_VTK_F64 = 0,      /* double:        fk_vtk_poly_points, _array_f64   */
    FK_VTK_F32,          /* float:         fk_vtk_poly_points_f32, _array_f32 */
    FK_VTK_U8,           /* unsigned char: fk_vtk_poly_array_u8             */
    FK_VTK_I32           /* int32_t:       fk_vtk_poly_array_i32            */
} fk_vtk_type;

/* Reading a poly back (for writers of other formats, such as a CSV table).
 * fk_vtk_poly_points_info: the points' type (FK_VTK_F64 or FK_VTK_F32) and
 * their 3 * npoints values (x0 y0 z0 x1 ...). fk_vtk_poly_array_info: point
 * array k, 0 <= k < fk_vtk_poly_array_count(p), in creation order (the
 * order they are written in): its name, components per point, type, and
 * its ncomp * npoints values, interleaved as documented above. Any output
 * pointer may be NULL. The data and name pointers are the poly's own, valid
 * as long as the pointer the allocating call returned (until the poly is
 * freed or that slot is allocated again; adding other arrays does not move
 * them). Both return FK_VTK_OK, or FK_VTK_EINVAL (p NULL, no points yet, k
 * out of range), leaving the outputs unchanged. fk_vtk_poly_array_count is
 * 0 for NULL or a poly without arrays. O(1) each. */
int fk_vtk_poly_points_info(const fk_vtk_poly *p, fk_vtk_type *type,
                            const void **data);
size_t fk_vtk_poly_array_count(const fk_vtk_poly *p);
int fk_vtk_poly_array_info(const fk_vtk_poly *p, size_t k, const char **name,
                           int *ncomp, fk_vtk_type *type, const void **data);

/* Allocate a point-data array called `name` with ncomp >= 1 components per
 * point, one tuple per point: ncomp * npoints values to fill, written as
 * Float64 / Float32 / UInt8 / Int32. The name is copied; it must be
 * non-empty, at most 255 bytes, and contain no control characters and none of
 * " & < > (they would need escaping in the XML). An existing array of the
 * same name is replaced (and loses any active Normals/Scalars role; its old
 * pointer becomes invalid). Arrays are written in the order first created.
 * NULL on failure: FK_VTK_EINVAL (NULL p, no points yet, bad name, ncomp < 1
 * or ncomp * npoints overflowing), FK_VTK_ENOMEM (allocation). */
double *fk_vtk_poly_array_f64(fk_vtk_poly *p, const char *name, int ncomp);
float *fk_vtk_poly_array_f32(fk_vtk_poly *p, const char *name, int ncomp);
unsigned char *fk_vtk_poly_array_u8(fk_vtk_poly *p, const char *name, int ncomp);
int32_t *fk_vtk_poly_array_i32(fk_vtk_poly *p, const char *name, int ncomp);

/* Allocate the cell array of one kind in VTK 9's offsets + connectivity
 * form, to fill in place: *offsets gets ncells + 1 int64_t, *connectivity
 * gets nconn int64_t. Cell c uses the point ids connectivity[offsets[c]] ..
 * connectivity[offsets[c+1] - 1], so offsets[0] must be 0, offsets must not
 * decrease, offsets[ncells] must equal nconn, and every id must lie in
 * [0, npoints). These rules are checked by fk_vtk_poly_write (O(ncells +
 * nconn)), not here, since the memory is filled after this call. Example,
 * one polyline through n points in order: ncells = 1, nconn = n, offsets =
 * {0, n}, connectivity[i] = i. ncells == 0 removes the cells of that kind
 * (then offsets and connectivity receive NULL, and nconn must be 0).
 * Calling again for the same kind replaces the old arrays.
 * Returns FK_VTK_OK, FK_VTK_EINVAL (NULL argument, unknown kind, counts that
 * overflow), FK_VTK_ENOMEM. On failure *offsets and *connectivity are set to
 * NULL. (The int64_t buffers are VTK's vtkTypeInt64 arrays, the same 64-bit
 * two's complement integers, used without a copy.) */
int fk_vtk_poly_cells(fk_vtk_poly *p, fk_vtk_cell_kind kind, size_t ncells,
                      size_t nconn, int64_t **offsets, int64_t **connectivity);

/* Make the existing point array `name` the active Normals (it must have 3
 * components and be f64 or f32), or the active Scalars (1 to 4 components).
 * ParaView then shades with these normals / colours by these scalars by
 * default. Returns FK_VTK_OK or FK_VTK_EINVAL (NULL, unknown name, wrong
 * component count or type). */
int fk_vtk_poly_set_normals(fk_vtk_poly *p, const char *name);
int fk_vtk_poly_set_scalars(fk_vtk_poly *p, const char *name);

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

/* Status and message of the last call on p ("" / FK_VTK_OK after a
 * success). The string belongs to p and is valid until the next call on p.
 * For p == NULL: FK_VTK_EINVAL and a fixed message. Never NULL. */
fk_vtk_status fk_vtk_poly_status(const fk_vtk_poly *p);
const char *fk_vtk_poly_error(const fk_vtk_poly *p);

/* Short static description of a status, e.g. "input/output error". Unknown
 * values give "unknown fk_vtk_status". Never NULL. */
const char *fk_vtk_status_str(fk_vtk_status s);

/* Parse "none", "zlib", "lz4" or "lzma" (exactly, lower case) into *out.
 * FK_VTK_OK; FK_VTK_EINVAL if s or out is NULL; FK_VTK_EPARSE for any other
 * string (then *out is unchanged). */
fk_vtk_status fk_vtk_compression_parse(const char *s, fk_vtk_compression *out);

/* The name accepted by fk_vtk_compression_parse ("none", ...), or "unknown".
 * Static, never NULL. */
const char *fk_vtk_compression_name(fk_vtk_compression c);

/* "VTK alone": the peer that the benchmark compares frenetkit to. Builds the
 * polyline xyz (n >= 2 points, 3n doubles, copied once into a vtkPoints, one
 * polyline cell through them in order) in VTK, runs vtkTubeFilter with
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

#endif /* FRENETKIT_VTK_WRITER_H */
