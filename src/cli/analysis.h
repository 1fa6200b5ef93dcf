/* analysis.h -- what every curve command writes, in one place.
 *
 * A command (analyze, track, geodesic, rhumb, aircraft) computes frames
 * straight into the curve file's buffers, adds its own arrays and report
 * sections, and analysis_write stages and commits the whole set:
 *   DIR/BASE.vtp, DIR/BASE_tube.vtp, DIR/BASE.json, the Frenet rotation
 *   curve's files (rotation_files.h) and, with --csv, DIR/BASE.csv;
 * all or nothing (output_set.h).
 *
 *   analysis a;
 *   analysis_begin(&a, n);                 poly + frames view (a.frames)
 *   fk_frames_compute_into(..., &a.frames, ...) or fk_frames_from_samples_into
 *   analysis_add_rmf(&a);                  rmf arrays, a.rmf_normal
 *   ... fk_vtk_poly_array_f64(a.poly, "g_vertical", 1) ...
 *   a.report.curve = ...; a.report.sections[...] = ...;
 *   analysis_write(&a, &out, &opts);       files, summary on stdout
 *   analysis_free(&a);
 */
#ifndef CLI_ANALYSIS_H
#define CLI_ANALYSIS_H

#include <stddef.h>

#include "frenetkit/frames.h"
#include "frenetkit/vtk/poly.h"
#include "output_options.h"
#include "progress.h"
#include "report.h"
#include "rmf_arrays.h"

/* --order, --tube-radius, --tube-sides, --csv */
typedef struct analysis_options {
  int order;          /* 2, 4, 6, 8, or FK_SAMPLE_ORDER_AUTO (tracks) */
  int auto_order;     /* --order auto accepted: the command's default is it */
  double tube_radius; /* 0: 1/50 of the bounding box's diagonal */
  size_t tube_sides;
  int csv;
} analysis_options;

/* default_order FK_SAMPLE_ORDER_AUTO (sample_diff.h; track) also lets
 * --order take "auto". */
void analysis_options_init(analysis_options *o, int default_order);
/* Consume argv[*i] if it is one of those options: 1; 0 if not; -1 after a
 * message. */
int analysis_option(analysis_options *o, int argc, char **argv, int *i);
/* Help lines; the default order is the command's. */
extern const char analysis_options_help[];

typedef struct analysis {
  fk_vtk_poly *poly;          /* the curve's polydata: add arrays to it */
  fk_frames frames;           /* a view into poly's buffers */
  rmf_summary rmf;
  const fk_vec3 *rmf_normal, *rmf_binormal; /* after analysis_add_rmf; in poly */
  analysis_report report;           /* the caller sets curve, params, t0, t1, sections */
  progress_line progress;       /* a bar on a terminal for large n (progress.h) */
} analysis;

/* The polydata of n samples and the frames view, whose progress callback
 * draws the bar. 0, or -1 after a message. */
int analysis_begin(analysis *a, size_t n);
/* The RMF and inflection arrays, once the frames are computed. */
int analysis_add_rmf(analysis *a);
/* Write and commit every file, then print the summary on stdout. 0, or -1
 * after a message (nothing is left behind). */
int analysis_write(analysis *a, const output_options *out,
                      const analysis_options *o);
/* Free the polydata (and with it the frames). Accepts a zeroed struct. */
void analysis_free(analysis *a);

/* The message for a frames status other than FK_OK ("WHAT is not finite
 * at t = ...", "WHAT has no Frenet frame ..."); returns -1. */
int analysis_status_error(fk_status st, const char *what, double bad_t, size_t n);

#endif
