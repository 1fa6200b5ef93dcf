/* report.h -- what an analysis found (analyze, track, geodesic, ...), as
 * DIR/NAME.json and as a summary; the commands add their own sections. */
#ifndef IO_REPORT_H
#define IO_REPORT_H

#include <stdio.h>

#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "frenetkit/rmf.h"
#include "json.h" /* json_num, json_vec, json_str for section writers */
#include "output_set.h"

/* The rotation-minimising frame's part of the report (rmf_arrays.h fills
 * it). */
#define REPORT_INFLECTIONS 64 /* listed in the report; all are counted */

typedef struct rmf_summary {
  int closed;      /* the tangent returns: a holonomy exists */
  double holonomy; /* the RMF's closure defect, radians (rmf.h) */
  size_t ninflections;
  fk_inflection inflections[REPORT_INFLECTIONS];
} rmf_summary;

#define LIMIT_ROWS 12 /* t = -10^1..-10^6, 10^1..10^6 */

/* A command's own part of the report: json writes members "key": value
 * (no leading comma, no final newline), summary writes whole lines. */
typedef struct report_section {
  void (*json)(FILE *o, const void *ctx);
  void (*summary)(FILE *o, const void *ctx);
  const void *ctx;
} report_section;
#define REPORT_SECTIONS 4

typedef struct analysis_report {
  const fk_curve *curve;
  const double *params;
  double t0, t1;
  const fk_frames *frames;
  fk_closure closure;
  int has_limits;
  fk_limit_row limits[LIMIT_ROWS];
  int loop_lift_closed; /* the closed curve with the limit frame adjoined:
                           1 closes, 0 ends at -q, -1 undecided */
  double loop_max_gap;
  const rmf_summary *rmf;
  const char *source; /* the input file, if any */
  int nsections;
  report_section sections[REPORT_SECTIONS];
  int nfiles;
  const char *files[OUTPUT_SET_MAX];
} analysis_report;

/* Append a section; -1 after a message if there are REPORT_SECTIONS. */
int report_add_section(analysis_report *r, report_section s);


/* Returns 0, or -1 with a message naming path. */
int report_write_json(const analysis_report *r, const char *path);
void report_print_summary(const analysis_report *r, FILE *out);

#endif
