/* csv_table.h -- a curve's polydata as a CSV table, one row per sample, for
 * people who plot elsewhere (`--csv`: DIR/NAME.csv).
 *
 * Columns, in order: x, y, z (the points), then every point array in the
 * order it was created, one column per component, named
 *   NAME                   1 component       (t, curvature, ...)
 *   NAME_x NAME_y NAME_z   3 components      (T_x, ..., rotation_vector_z)
 *   NAME_a .. NAME_d       4 components      (quaternion_a .. quaternion_d:
 *                          frenetkit's only 4-component arrays are
 *                          quaternions a + bi + cj + dk, scalar first)
 *   NAME_1 .. NAME_n       any other count n (1-based)
 * A name containing a comma is written in double quotes. The header is the
 * first line; lines end in '\n'; no comment lines.
 *
 * Values: Float64 as C's "%.17g" (17 significant digits: strtod gives back
 * the same double), Float32 as "%.9g" (strtof gives back the same float),
 * UInt8 and Int32 as decimal integers. -0 is written "-0"; a NaN or an
 * infinity (never in frenetkit's arrays: degenerate samples are 0 and
 * flagged) as printf writes them ("nan", "inf").
 */
#ifndef IO_CSV_TABLE_H
#define IO_CSV_TABLE_H

#include "frenetkit/vtk/poly.h"

/* Write curve's points and point arrays to path (created or truncated;
 * in the CLI a staged temporary name from output_set.h, which the caller
 * renames). Returns 0, or -1 after a message through message_error naming
 * path and the reason (no points; cannot create; a write error such as a
 * full disk, found at the latest when the file is closed). On failure a
 * partial file may remain at path: the caller's output_set_abort removes
 * it. Time: 1.7 s CPU for 10^6 rows of 41 columns (38 Float64, 765 MB)
 * on the project's shared machine under load; g17_format (g17.h) takes 33
 * ns a value where printf's "%.17g" takes 225 ns (6.7x, same run), which
 * would make it 9 s. */
int csv_table_write(const fk_vtk_poly *curve, const char *path);

#endif
