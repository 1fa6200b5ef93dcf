/* report.h -- what `analyze` found, as DIR/NAME.json and as a summary. */
#ifndef FK_CLI_REPORT_H
#define FK_CLI_REPORT_H

#include <stdio.h>

#include "frenetkit/checks.h"
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
#include "json.h" /* json_num, json_vec, json_str for section writers */
#include "outset.h"
#include "rmf_arrays.h"

#define FK_LIMIT_ROWS 12 /* t = -10^1..-10^6, 10^1..10^6 */

/* A command's own part of the report: json writes members "key": value
 * (no leading comma, no final newline), summary writes whole lines. */
typedef struct fk_report_section {
  void (*json)(FILE *o, const void *ctx);
  void (*summary)(FILE *o, const void *ctx);
  const void *ctx;
} fk_report_section;
#define FK_REPORT_SECTIONS 4

typedef struct fk_report {
  const fk_curve *curve;
  const double *params;
  double t0, t1;
  const fk_frames *frames;
  fk_closure closure;
  int has_limits;
  fk_limit_row limits[FK_LIMIT_ROWS];
  int loop_lift_closed; /* the closed curve with the limit frame adjoined:
                           1 closes, 0 ends at -q, -1 undecided */
  double loop_max_gap;
  const fk_rmf_summary *rmf;
  const char *source; /* the input file, if any */
  int nsections;
  fk_report_section sections[FK_REPORT_SECTIONS];
  int nfiles;
  const char *files[FK_OUTSET_MAX];
} fk_report;

/* Append a section; -1 after a message if there are FK_REPORT_SECTIONS. */
int fk_report_add_section(fk_report *r, fk_report_section s);


/* Returns 0, or -1 with a message naming path. */
int fk_report_write_json(const fk_report *r, const char *path);
void fk_report_print_summary(const fk_report *r, FILE *out);

#endif
