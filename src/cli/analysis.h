/* analysis.h -- what every curve command writes, in one place.
 *
 * A command (analyze, track, geodesic, rhumb, aircraft) computes frames
 * straight into the curve file's buffers, adds its own arrays and report
 * sections, and fk_analysis_write stages and commits the whole set:
 *   DIR/BASE.vtp, DIR/BASE_tube.vtp, DIR/BASE.json, the Frenet rotation
 *   curve's files (rotation_files.h) and, with --csv, DIR/BASE.csv;
 * all or nothing (outset.h).
 *
 *   fk_analysis a;
 *   fk_analysis_begin(&a, n);                 poly + frames view (a.frames)
 *   fk_frames_compute_into(..., &a.frames, ...) or fk_frames_from_samples_into
 *   fk_analysis_add_rmf(&a);                  rmf arrays, a.rmf_normal
 *   ... fk_vtk_poly_array_f64(a.poly, "g_vertical", 1) ...
 *   a.report.curve = ...; a.report.sections[...] = ...;
 *   fk_analysis_write(&a, &out, &opts);       files, summary on stdout
 *   fk_analysis_free(&a);
 */
#ifndef FK_CLI_ANALYSIS_H
#define FK_CLI_ANALYSIS_H

#include <stddef.h>

#include "frenetkit/frames.h"
#include "frenetkit/vtk/poly.h"
#include "output_options.h"
#include "progress.h"
#include "report.h"
#include "rmf_arrays.h"

/* --order, --tube-radius, --tube-sides, --csv */
typedef struct fk_analysis_options {
  int order;          /* 2, 4, 6, 8, or FK_SAMPLE_ORDER_AUTO (tracks) */
  int auto_order;     /* --order auto accepted: the command's default is it */
  double tube_radius; /* 0: 1/50 of the bounding box's diagonal */
  size_t tube_sides;
  int csv;
} fk_analysis_options;

/* default_order FK_SAMPLE_ORDER_AUTO (sample_diff.h; track) also lets
 * --order take "auto". */
void fk_analysis_options_init(fk_analysis_options *o, int default_order);
/* Consume argv[*i] if it is one of those options: 1; 0 if not; -1 after a
 * message. */
int fk_analysis_option(fk_analysis_options *o, int argc, char **argv, int *i);
/* Help lines; the default order is the command's. */
extern const char fk_analysis_options_help[];

typedef struct fk_analysis {
  fk_vtk_poly *poly;          /* the curve's polydata: add arrays to it */
  fk_frames frames;           /* a view into poly's buffers */
  fk_rmf_summary rmf;
  const fk_vec3 *rmf_normal, *rmf_binormal; /* after fk_analysis_add_rmf; in poly */
  fk_report report;           /* the caller sets curve, params, t0, t1, sections */
  fk_progress progress;       /* a bar on a terminal for large n (progress.h) */
} fk_analysis;

/* The polydata of n samples and the frames view, whose progress callback
 * draws the bar. 0, or -1 after a message. */
int fk_analysis_begin(fk_analysis *a, size_t n);
/* The RMF and inflection arrays, once the frames are computed. */
int fk_analysis_add_rmf(fk_analysis *a);
/* Write and commit every file, then print the summary on stdout. 0, or -1
 * after a message (nothing is left behind). */
int fk_analysis_write(fk_analysis *a, const fk_output_options *out,
                      const fk_analysis_options *o);
/* Free the polydata (and with it the frames). Accepts a zeroed struct. */
void fk_analysis_free(fk_analysis *a);

/* The message for a frames status other than FK_OK ("WHAT is not finite
 * at t = ...", "WHAT has no Frenet frame ..."); returns -1. */
int fk_analysis_status_error(fk_status st, const char *what, double bad_t, size_t n);

#endif
