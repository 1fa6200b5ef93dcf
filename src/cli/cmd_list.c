#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/curve.h"

static const char *periodicity(const fk_curve *c) {
  switch (c->periodicity) {
  case FK_CURVE_PERIODIC: return "curve and frame periodic";
  case FK_FRAME_PERIODIC: return "frame periodic (curve translates)";
  default: return "not periodic";
  }
}

int cmd_list(int argc, char **argv) {
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      puts("usage: frenetkit list\n\nPrints the curve catalog: each curve's formula, its parameters\n"
           "with their defaults, its default range and its period.");
      return CLI_EXIT_OK;
    }
    message_error("unknown option '%s'", argv[i]);
    return CLI_EXIT_USAGE;
  }
  for (int i = 0; i < fk_catalog_count(); i++) {
    const fk_curve *c = fk_catalog_at(i);
    printf("%s\n  %s\n  range %.17g:%.17g, %s", c->name, c->summary, c->t0, c->t1,
           periodicity(c));
    if (c->periodicity != FK_APERIODIC) printf(", period %.17g", c->period);
    putchar('\n');
    for (int k = 0; k < c->nparams; k++)
      printf("  -p %s=%g  %s\n", c->params[k].name, c->params[k].value, c->params[k].doc);
  }
  return CLI_EXIT_OK;
}
