/* rider_report.h -- the report's "rider" section (JSON and summary lines)
 * from an fk_rider_cli after fk_add_rider_arrays: the extremes, weightless
 * samples and comfort verdicts with their bars (rider.h, "Verdicts with
 * bars"). */
#ifndef FK_CLI_RIDER_REPORT_H
#define FK_CLI_RIDER_REPORT_H

#include <stdio.h>

/* ctx: the fk_rider_cli (rider_arrays.h). */
void fk_rider_report_json(FILE *o, const void *ctx);
void fk_rider_report_summary(FILE *o, const void *ctx);

#endif
