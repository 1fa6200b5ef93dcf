/* vtp_util.h -- shared by the .vtp writers built on the adapter (not
 * installed). */
#ifndef FK_VTP_UTIL_H
#define FK_VTP_UTIL_H

#include <stddef.h>

#include "frenetkit/vtk/poly.h"

/* Fill err with "WHERE: WHAT: <the adapter's message>", free p, return a
 * non-OK status (p may be NULL: out of memory). */
fk_vtk_status fk_vtp_fail(fk_vtk_poly *p, char *err, size_t errlen, const char *where,
                          const char *what);

/* Polyline cells through points first .. first + m - 1 in order, a new cell
 * starting at every k with cut[k] set (cut[0] is ignored; cut may be NULL),
 * appended to the cells already counted in *ncells / *nconn: call once with
 * offsets == NULL to count, then again to fill. */
void fk_vtp_polylines(size_t first, size_t m, const unsigned char *cut, int64_t *offsets,
                      int64_t *conn, size_t *ncells, size_t *nconn);

/* Write p to path and free it; err as fk_vtp_fail on failure. */
fk_vtk_status fk_vtp_write(fk_vtk_poly *p, const char *path, fk_vtk_compression c,
                           char *err, size_t errlen);

#endif
