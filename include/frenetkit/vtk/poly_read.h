/* frenetkit/vtk/poly_read.h -- read a poly (frenetkit/vtk/poly.h) back:
 * its points and point arrays, in place, with their names and types.
 *
 * Index of signatures
 * -------------------
 *   int            fk_vtk_poly_points_info(const fk_vtk_poly *p,
 *                                    fk_vtk_type *type, const void **data);
 *   size_t         fk_vtk_poly_array_count(const fk_vtk_poly *p);
 *   int            fk_vtk_poly_array_info(const fk_vtk_poly *p, size_t k,
 *                                    const char **name, int *ncomp,
 *                                    fk_vtk_type *type, const void **data);
 *
 * For writers of formats other than .vtp (the command line's CSV table). The
 * implementation is src/vtk/poly_read.cxx (C++, VTK linked privately).
 * Statuses, messages and threads are as in poly.h: after each call,
 * fk_vtk_poly_status(p) and fk_vtk_poly_error(p) report its outcome.
 */
#ifndef FRENETKIT_VTK_POLY_READ_H
#define FRENETKIT_VTK_POLY_READ_H

#include <stddef.h>

#include "frenetkit/vtk/poly.h"

#ifdef __cplusplus
extern "C" {
#endif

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
 * its ncomp * npoints values, interleaved as documented in poly.h. Any output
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

#ifdef __cplusplus
}
#endif

#endif /* FRENETKIT_VTK_POLY_READ_H */
