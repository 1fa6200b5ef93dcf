/* vtp_util.h -- shared by the .vtp writers built on the adapter,
 * frames_vtp.c and rotation_vtp.c (vtp_util.c; not installed). */
#ifndef FK_VTP_UTIL_H
#define FK_VTP_UTIL_H

#include <stddef.h>

#include "frenetkit/vtk/poly_write.h"

/* Fill err with "WHERE: WHAT: <the adapter's message>", free p, return a
 * non-OK status (p may be NULL: out of memory). */
fk_vtk_status fk_vtp_fail(fk_vtk_poly *p, char *err, size_t errlen, const char *where,
                          const char *what);

/* Write p to path and free it; err as fk_vtp_fail on failure. */
fk_vtk_status fk_vtp_write(fk_vtk_poly *p, const char *path, fk_vtk_compression c,
                           char *err, size_t errlen);

#endif
