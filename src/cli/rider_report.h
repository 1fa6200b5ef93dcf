/* rider_report.h -- the report's "rider" section (JSON and summary lines)
 * from an rider_cli after add_rider_arrays: the extremes, weightless
 * samples and comfort verdicts with their bars (rider.h, "Verdicts with
 * bars"). */
#ifndef CLI_RIDER_REPORT_H
#define CLI_RIDER_REPORT_H

#include <stdio.h>

/* ctx: the rider_cli (rider_arrays.h). */
void rider_report_json(FILE *o, const void *ctx);
void rider_report_summary(FILE *o, const void *ctx);

#endif
