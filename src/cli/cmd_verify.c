/* cmd_verify.c -- `frenetkit verify`: run the registry of chapter 23's
 * computable claims (src/chapter/claims/claims.h) and print a table or JSON. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "json.h"
#include "commands.h"
#include "claims.h"

#define DEFAULT_SEED 23u      /* the chapter's number; any value will do */
#define DEFAULT_TRIALS 1000u  /* ~0.1 s for the whole table */
#define MAX_TRIALS 10000000u  /* ~15 min: beyond that, a typo */

static const char help[] =
    "usage: frenetkit verify [--json] [--only ID] [--seed N] [--trials N] [--list]\n"
    "\n"
    "Checks each computable claim of chapter 23 (lemmas, theorems, numbered\n"
    "equations, exercises) with frenetkit's own functions, and prints one row\n"
    "per claim: its id as the chapter names it, the claim, the measured error\n"
    "(or value), the tolerance with its justification, and PASS or FAIL.\n"
    "Tolerances come from rounding and truncation analyses, never from the\n"
    "library's error bars. Where the library gives a bar on what a claim\n"
    "measures, the row shows it, and the claim passes only if the bar is also\n"
    "honest (no true error above it) and informative (no larger than the\n"
    "method's documented accuracy allows: bar <= bar_limit).\n"
    "\n"
    "  --json       a JSON list of objects {id, claim, value, tolerance,\n"
    "               relation, pass, justification, note, bar, bar_limit,\n"
    "               bar_ratio, bar_pass, seed, trials, draws, digest};\n"
    "               draws and digest: how many numbers a randomised claim drew\n"
    "               from its stream, and a hash of them\n"
    "  --only ID    run one claim, e.g. --only \"Thm 23.4(i)\" (see --list)\n"
    "  --seed N     seed of the random inputs (default 23); each claim's stream\n"
    "               is derived from the seed and its id, so --only reproduces it\n"
    "  --trials N   random inputs per randomised claim, 1..10000000 (default 1000)\n"
    "  --list       print the claim ids and exit\n"
    "\n"
    "exit status: 0 every claim passes, 1 some claim fails, 2 usage error.\n";

typedef struct options {
  int json, list;
  const vcheck *only;
  vctx ctx;
} options;

static int parse_options(int argc, char **argv, options *o) {
  int i;
  size_t v;
  o->json = o->list = 0;
  o->only = NULL;
  o->ctx.seed = DEFAULT_SEED;
  o->ctx.trials = DEFAULT_TRIALS;
  o->ctx.stream = NULL;
  for (i = 1; i < argc; i++) {
    const char *a = argv[i], *s;
    if (!strcmp(a, "--json")) {
      o->json = 1;
    } else if (!strcmp(a, "--list")) {
      o->list = 1;
    } else if (!strcmp(a, "--only")) {
      if (!(s = option_value(argc, argv, &i))) return -1;
      if (!(o->only = verify_find(s))) {
        message_error("--only '%s' is not a claim id (try 'frenetkit verify --list')", s);
        return -1;
      }
    } else if (!strcmp(a, "--seed")) {
      if (!(s = option_value(argc, argv, &i)) ||
          parse_size(a, s, 0, (size_t)-1, &v))
        return -1;
      o->ctx.seed = (uint64_t)v;
    } else if (!strcmp(a, "--trials")) {
      if (!(s = option_value(argc, argv, &i)) ||
          parse_size(a, s, 1, MAX_TRIALS, &o->ctx.trials))
        return -1;
    } else {
      message_error("unknown option '%s' (try 'frenetkit verify --help')", a);
      return -1;
    }
  }
  return 0;
}

/* The library's bar, where the check reports one: honest (no sample's true
 * error above it) and informative (no larger than the accuracy the method
 * documents); NaN fails. */
static int bar_passes(const vresult *r) {
  return !r->has_bar || (r->bar_ratio <= 1.0 && r->bar <= r->bar_limit);
}

static int passes(const vresult *r) {
  if (r->error || isnan(r->value) || isnan(r->tolerance)) return 0;
  if (!bar_passes(r)) return 0;
  return r->rel == VREL_GE ? r->value >= r->tolerance : r->value <= r->tolerance;
}

static void print_json_row(FILE *f, const vcheck *c, const vresult *r,
                           const vctx *ctx, const vstream *drawn, int first) {
  fputs(first ? "[\n  {" : ",\n  {", f);
  fputs("\"id\": ", f); json_str(f, c->id);
  fputs(", \"claim\": ", f); json_str(f, c->claim);
  fputs(", \"value\": ", f); json_num(f, r->value);
  fputs(", \"tolerance\": ", f); json_num(f, r->tolerance);
  fprintf(f, ", \"relation\": \"%s\"", r->rel == VREL_GE ? ">=" : "<=");
  fprintf(f, ", \"pass\": %s", passes(r) ? "true" : "false");
  fputs(", \"justification\": ", f); json_str(f, r->justification);
  fputs(", \"note\": ", f); json_str(f, r->note);
  if (r->has_bar) {
    fputs(", \"bar\": ", f); json_num(f, r->bar);
    fputs(", \"bar_limit\": ", f); json_num(f, r->bar_limit);
    fputs(", \"bar_ratio\": ", f); json_num(f, r->bar_ratio);
    fprintf(f, ", \"bar_pass\": %s", bar_passes(r) ? "true" : "false");
  } else {
    fputs(", \"bar\": null, \"bar_limit\": null, \"bar_ratio\": null, \"bar_pass\": null", f);
  }
  if (c->randomised)
    fprintf(f, ", \"seed\": %llu, \"trials\": %zu, \"draws\": %zu, \"digest\": \"%016llx\"",
            (unsigned long long)ctx->seed, ctx->trials, drawn->draws,
            (unsigned long long)drawn->digest);
  else
    fputs(", \"seed\": null, \"trials\": null, \"draws\": null, \"digest\": null", f);
  fputc('}', f);
}

static void print_table_row(FILE *f, const vcheck *c, const vresult *r) {
  fprintf(f, "%-22s %-58s %10.3g  %s %-9.3g %s\n", c->id, c->claim, r->value,
          r->rel == VREL_GE ? ">=" : "<=", r->tolerance, passes(r) ? "PASS" : "FAIL");
  fprintf(f, "%-22s tolerance: %s\n", "", r->justification);
  if (r->has_bar)
    fprintf(f, "%-22s bar: the library's own error bar %.3g (informative if <= %.3g); "
               "max true error / bar %.3g (honest if <= 1): %s\n",
            "", r->bar, r->bar_limit, r->bar_ratio, bar_passes(r) ? "ok" : "FAIL");
  if (r->note[0]) fprintf(f, "%-22s note: %s\n", "", r->note);
}

int cmd_verify(int argc, char **argv) {
  options o;
  size_t i, n, failed = 0, ran = 0;
  if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
    fputs(help, stdout);
    return CLI_EXIT_OK;
  }
  if (parse_options(argc, argv, &o)) return CLI_EXIT_USAGE;
  n = verify_count();
  if (o.list) {
    for (i = 0; i < n; i++) printf("%-22s %s\n", verify_at(i)->id, verify_at(i)->claim);
    return CLI_EXIT_OK;
  }
  if (!o.json) {
    printf("frenetkit verify: chapter 23, seed %llu (--seed), %zu trials per "
           "randomised claim (--trials); eps = 2^-52\n\n",
           (unsigned long long)o.ctx.seed, o.ctx.trials);
    printf("%-22s %-58s %10s  %-12s %s\n", "ID", "CLAIM", "VALUE", "TOLERANCE", "RESULT");
  }
  for (i = 0; i < n; i++) {
    const vcheck *c = verify_at(i);
    vresult r;
    vstream drawn; /* what this check drew from its random stream */
    if (o.only && c != o.only) continue;
    memset(&r, 0, sizeof r);
    r.value = NAN;
    r.tolerance = NAN;
    vstream_reset(&drawn);
    o.ctx.stream = &drawn;
    c->run(&o.ctx, &r);
    o.ctx.stream = NULL;
    if (!passes(&r)) failed++;
    if (o.json) print_json_row(stdout, c, &r, &o.ctx, &drawn, ran == 0);
    else print_table_row(stdout, c, &r);
    ran++;
  }
  if (o.json) fputs(ran ? "\n]\n" : "[]\n", stdout);
  else printf("\n%zu claims: %zu pass, %zu fail\n", ran, ran - failed, failed);
  return failed ? CLI_EXIT_FAILURE : CLI_EXIT_OK;
}
