/* rmf_arrays.h -- the rotation-minimising frame and the inflections of an
 * analysed curve, added to its polydata and its report. */
#ifndef CLI_RMF_ARRAYS_H
#define CLI_RMF_ARRAYS_H

#include "frenetkit/frames.h"
#include "frenetkit/rmf.h"
#include "frenetkit/vtk/poly.h"
#include "report.h" /* rmf_summary */


/* Add the point arrays rmf_normal, rmf_binormal (the RMF started from the
 * first regular Frenet normal), twist (the angle from the RMF normal to the
 * Frenet normal about T, unwrapped) and inflection (UInt8: 1 on each
 * inflection's samples) to poly, for f's samples; *normal (if not NULL)
 * gets the rmf_normal array, *binormal (if not NULL) rmf_binormal (they
 * belong to poly). Without a regular sample (a straight track, or noise
 * that hides every turn) the RMF starts from the vertical (0, 0, 1) made
 * normal to the first tangent, or from (1, 0, 0) where that tangent is
 * within 26 degrees of vertical. Returns 0, or -1 with a message. */
int add_rmf_arrays(fk_vtk_poly *poly, const fk_frames *f, rmf_summary *out,
                      const fk_vec3 **normal, const fk_vec3 **binormal);

#endif
