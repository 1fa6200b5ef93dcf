#include "curve_options.h"

#include <string.h>

#include "args.h"
#include "frenetkit/frames.h"

const char fk_curve_options_help[] =
    "  -p NAME=VALUE     set a curve parameter (repeatable)\n"
    "  --range T0:T1     parameter range (default: the curve's)\n"
    "  -n SAMPLES        number of samples, 2..10000000 (default 1000)\n"
    "  -o DIR            output folder, created if missing (default output)\n"
    "  --name BASE       file name base (default: the curve's name)\n"
    "  --compression C   none, zlib, lz4 or lzma (default lz4)\n";

int fk_curve_options_init(fk_curve_options *o, int argc, char **argv,
                          const fk_curve *(*find)(const char *), const char *list_hint) {
  if (argc < 2 || argv[1][0] == '-') {
    fk_cli_error("no curve given: the first argument names it (try 'frenetkit %s --help')",
                 argv[0]);
    return -1;
  }
  o->curve = find(argv[1]);
  if (!o->curve) {
    fk_cli_error("unknown curve '%s' (see '%s')", argv[1], list_hint);
    return -1;
  }
  fk_curve_default_params(o->curve, o->params);
  o->t0 = o->curve->t0;
  o->t1 = o->curve->t1;
  o->n = 1000;
  o->dir = "output";
  o->name = o->curve->name;
  o->compression = FK_VTK_LZ4;
  return 0;
}

static int parse_param(fk_curve_options *o, const char *s) {
  const char *eq = strchr(s, '=');
  char name[64];
  size_t len = eq ? (size_t)(eq - s) : 0;
  if (!eq || len == 0 || len >= sizeof name) {
    fk_cli_error("-p '%s' is not of the form NAME=VALUE", s);
    return -1;
  }
  memcpy(name, s, len);
  name[len] = '\0';
  int k = fk_curve_param_index(o->curve, name);
  if (k < 0) {
    fk_cli_error("curve '%s' has no parameter '%s'", o->curve->name, name);
    return -1;
  }
  return fk_parse_double(s, eq + 1, &o->params[k]);
}

int fk_curve_option(fk_curve_options *o, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (!strcmp(a, "-p")) {
    return (v = fk_option_value(argc, argv, i)) && !parse_param(o, v) ? 1 : -1;
  } else if (!strcmp(a, "--range")) {
    return (v = fk_option_value(argc, argv, i)) && !fk_parse_range(a, v, &o->t0, &o->t1) ? 1 : -1;
  } else if (!strcmp(a, "-n")) {
    return (v = fk_option_value(argc, argv, i)) &&
                   !fk_parse_size(a, v, 2, FK_FRAMES_MAX_SAMPLES, &o->n)
               ? 1 : -1;
  } else if (!strcmp(a, "-o")) {
    if (!(v = fk_option_value(argc, argv, i))) return -1;
    if (!*v) {
      fk_cli_error("-o '' names no folder");
      return -1;
    }
    o->dir = v;
    return 1;
  } else if (!strcmp(a, "--name")) {
    if (!(v = fk_option_value(argc, argv, i))) return -1;
    if (!*v || strchr(v, '/')) {
      fk_cli_error("--name '%s' must be a non-empty file name without '/'", v);
      return -1;
    }
    o->name = v;
    return 1;
  } else if (!strcmp(a, "--compression")) {
    if (!(v = fk_option_value(argc, argv, i))) return -1;
    if (fk_vtk_compression_parse(v, &o->compression) != FK_VTK_OK) {
      fk_cli_error("--compression '%s' is not one of none, zlib, lz4, lzma", v);
      return -1;
    }
    return 1;
  }
  return 0;
}
