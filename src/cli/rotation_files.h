/* rotation_files.h -- the files of a rotation curve (rotation_vtp.h), for
 * analyze (the Frenet rotation curve) and rotation-curve. */
#ifndef CLI_ROTATION_FILES_H
#define CLI_ROTATION_FILES_H

#include <stddef.h>

#include "frenetkit/types.h"
#include "frenetkit/vtk/poly_write.h"
#include "output_set.h"

/* Stage DIR/BASE_columns.vtp, _ball.vtp, _sphere.vtp, _lift.vtp and
 * _frame.vtp in o, from the sign-continuous quaternions q (0 where there is
 * no rotation: left out) at t. Without any rotation (a track that has no
 * Frenet frame anywhere) the columns, ball, lift and frame files are
 * written empty (no points), so the set is whole and replaces an older
 * one. Returns 0, or -1 with a message. */
int write_rotation_files(output_set *o, const char *dir, const char *base,
                            const fk_quat *q, const double *t, size_t n,
                            fk_vtk_compression c);

#endif
