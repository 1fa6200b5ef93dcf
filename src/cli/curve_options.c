#include "curve_options.h"

#include <string.h>

#include "args.h"
#include "frenetkit/frames.h"

const char curve_options_help[] =
    "  -p NAME=VALUE     set a curve parameter (repeatable; with expr: define one)\n"
    "  --range T0:T1     parameter range (default: the curve's)\n"
    "  -n SAMPLES        number of samples, 2..10000000 (default 1000)\n";

static int ends_with(const char *s, const char *tail) {
  size_t n = strlen(s), m = strlen(tail);
  return n >= m && !strcmp(s + n - m, tail);
}

static void set_defaults(curve_options *o) {
  fk_curve_default_params(o->curve, o->params);
  o->t0 = o->curve->t0;
  o->t1 = o->curve->t1;
}

int curve_options_init(curve_options *o, int argc, char **argv,
                          const fk_curve *(*find)(const char *), const char *list_hint,
                          int allow_formulas) {
  memset(o, 0, sizeof *o);
  o->n = 1000;
  output_options_init(&o->out, NULL);
  if (argc < 2 || argv[1][0] == '-') {
    message_error("no curve given: the first argument names it (try 'frenetkit %s --help')",
                 argv[0]);
    return -1;
  }
  if (allow_formulas && (ends_with(argv[1], ".fkc") || !strcmp(argv[1], "expr"))) {
    if (!(o->expr = fk_expr_curve_create())) {
      message_error("out of memory");
      return -1;
    }
    o->ctx = o->expr;
    o->out.name = "expr";
    if (!strcmp(argv[1], "expr")) {
      o->expr_mode = 1;
      return 0;
    }
    if (fk_expr_curve_load(o->expr, argv[1]) != FK_OK ||
        fk_fill_curve(o->expr, &o->expr_curve) != FK_OK) {
      message_error("%s", fk_expr_curve_error(o->expr));
      return -1;
    }
    o->curve = &o->expr_curve;
    o->out.name = o->curve->name;
    set_defaults(o);
    return 0;
  }
  o->curve = find(argv[1]);
  if (!o->curve) {
    message_error("unknown curve '%s' (see '%s')", argv[1], list_hint);
    return -1;
  }
  o->ctx = o->params;
  o->out.name = o->curve->name;
  set_defaults(o);
  return 0;
}

int curve_options_finish(curve_options *o) {
  if (!o->expr) return 0;
  if (o->expr_mode) {
    static const char *const axis[3] = {"--x", "--y", "--z"};
    for (int k = 0; k < 3; k++)
      if (!o->formula[k]) {
        message_error("expr needs %s (and --x, --y, --z all three)", axis[k]);
        return -1;
      }
    if (!o->range_given) {
      message_error("expr needs --range T0:T1");
      return -1;
    }
    if (fk_expr_curve_set(o->expr, o->formula[0], o->formula[1], o->formula[2]) != FK_OK ||
        fk_expr_curve_set_range(o->expr, o->t0, o->t1) != FK_OK ||
        fk_fill_curve(o->expr, &o->expr_curve) != FK_OK) {
      message_error("%s", fk_expr_curve_error(o->expr));
      return -1;
    }
    o->curve = &o->expr_curve;
    fk_expr_curve_params(o->expr, o->params);
    return 0;
  }
  if (fk_expr_curve_set_params(o->expr, o->params) != FK_OK) {
    message_error("%s", fk_expr_curve_error(o->expr));
    return -1;
  }
  return 0;
}

void curve_options_free(curve_options *o) {
  fk_expr_curve_free(o->expr);
  o->expr = NULL;
}

static int parse_param(curve_options *o, const char *s) {
  const char *eq = strchr(s, '=');
  char name[64];
  size_t len = eq ? (size_t)(eq - s) : 0;
  if (!eq || len == 0 || len >= sizeof name) {
    message_error("-p '%s' is not of the form NAME=VALUE", s);
    return -1;
  }
  memcpy(name, s, len);
  name[len] = '\0';
  if (o->expr_mode) { /* formulas: -p declares the parameter */
    double v;
    if (parse_double(s, eq + 1, &v)) return -1;
    if (fk_expr_curve_define(o->expr, name, v, NULL) != FK_OK) {
      message_error("-p '%s': %s", s, fk_expr_curve_error(o->expr));
      return -1;
    }
    return 0;
  }
  int k = fk_curve_param_index(o->curve, name);
  if (k < 0) {
    message_error("curve '%s' has no parameter '%s'", o->curve->name, name);
    return -1;
  }
  return parse_double(s, eq + 1, &o->params[k]);
}

int curve_option(curve_options *o, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (!strcmp(a, "-p")) {
    return (v = option_value(argc, argv, i)) && !parse_param(o, v) ? 1 : -1;
  } else if (!strcmp(a, "--range")) {
    o->range_given = 1;
    return (v = option_value(argc, argv, i)) && !parse_range(a, v, &o->t0, &o->t1) ? 1 : -1;
  } else if (o->expr_mode && (!strcmp(a, "--x") || !strcmp(a, "--y") || !strcmp(a, "--z"))) {
    if (!(v = option_value(argc, argv, i))) return -1;
    o->formula[a[2] - 'x'] = v;
    return 1;
  } else if (!strcmp(a, "-n")) {
    return (v = option_value(argc, argv, i)) &&
                   !parse_size(a, v, 2, FK_FRAMES_MAX_SAMPLES, &o->n)
               ? 1 : -1;
  }
  return output_option(&o->out, argc, argv, i);
}
