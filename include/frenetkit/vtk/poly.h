/* frenetkit/vtk/poly.h -- build VTK PolyData (points, point arrays, cells)
 * from C, to write as .vtp files.
 *
 * This is the only part of frenetkit that touches VTK. The interface is C;
 * the implementation (src/vtk/poly.cxx) is C++ and links VTK privately,
 * so a program using this header needs no VTK headers of its own. The
 * adapter has three headers, one job each: this one builds a poly and
 * reports the outcome of every call on it; frenetkit/vtk/poly_write.h writes
 * it (fk_vtk_poly_write, the compressions); frenetkit/vtk/poly_read.h hands
 * its points and arrays back (for writers of other formats).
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
 *   fk_vtk_status  fk_vtk_poly_status(const fk_vtk_poly *p);
 *   const char    *fk_vtk_poly_error(const fk_vtk_poly *p);
 *   const char    *fk_vtk_status_str(fk_vtk_status s);
 *
 * The model: allocate, then fill in place
 * ---------------------------------------
 * A poly is an opaque handle around one vtkPolyData. Every allocating call
 * returns a pointer INTO the VTK array that will be written, so a caller
 * fills the data exactly once and nothing is copied between filling and
 * writing (a 10^6-point polyline with a dozen arrays, or a 12x10^6-point
 * tube, costs its own size and no more):
 *
 *     #include "frenetkit/vtk/poly_write.h"   // this header and the writer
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
#ifndef FRENETKIT_VTK_POLY_H
#define FRENETKIT_VTK_POLY_H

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

/* Status and message of the last call on p ("" / FK_VTK_OK after a
 * success). The string belongs to p and is valid until the next call on p.
 * For p == NULL: FK_VTK_EINVAL and a fixed message. Never NULL. */
fk_vtk_status fk_vtk_poly_status(const fk_vtk_poly *p);
const char *fk_vtk_poly_error(const fk_vtk_poly *p);

/* Short static description of a status, e.g. "input/output error". Unknown
 * values give "unknown fk_vtk_status". Never NULL. */
const char *fk_vtk_status_str(fk_vtk_status s);

#ifdef __cplusplus
}
#endif

#endif /* FRENETKIT_VTK_POLY_H */
