/* frenetkit surface: x(u, v) = gamma(u) beta(v), section 23.7. */
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/rotation_curve.h"
#include "frenetkit/vtk/rotation_vtp.h"
#include "frenetkit/surface.h"
#include "output_set.h"
#include "output_options.h"

static const char help[] =
    "usage: frenetkit surface NAME [-n NU,NV] [-o DIR] [--name BASE] [--compression C]\n"
    "       frenetkit surface --rotation ROT --curve CURVE [-n NU,NV] [-o DIR] ...\n"
    "       frenetkit surface --list\n"
    "\n"
    "A generalised surface of revolution x(u, v) = gamma(u) beta(v) (section\n"
    "23.7): a surface by name (the chapter's Figures 23.1, 23.9 and 23.3), or\n"
    "any rotation curve (frenetkit rotation-curve --list) applied to any\n"
    "catalog curve (frenetkit list), each over its default range. Written as\n"
    "DIR/BASE_surface.vtp: quads with Normals and the point arrays u, v and\n"
    "singular (1 where the normal does not exist).\n"
    "\n"
    "  -n NU,NV          samples in u and v, 2..4000 each (default 200,200)\n"
    "  -o DIR            output folder (default output)\n"
    "  --name BASE       file name base (default: NAME, or ROT_CURVE)\n"
    "  --compression C   none, zlib, lz4 or lzma (default lz4)\n"
    "\n"
    "exit status: 0 success, 1 failure, 2 usage error.\n";

static int parse_grid(const char *s, size_t *nu, size_t *nv) {
  const char *comma = strchr(s, ',');
  char first[32];
  size_t len = comma ? (size_t)(comma - s) : 0;
  if (!comma || len == 0 || len >= sizeof first) {
    message_error("-n '%s' is not of the form NU,NV", s);
    return -1;
  }
  memcpy(first, s, len);
  first[len] = '\0';
  return parse_size("-n", first, 2, 4000, nu) || parse_size("-n", comma + 1, 2, 4000, nv);
}

int cmd_surface(int argc, char **argv) {
  const char *named = NULL, *rot = NULL, *curve = NULL;
  size_t nu = 200, nv = 200;
  output_options o;
  output_options_init(&o, NULL); /* name: the surface's label */
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int used = output_option(&o, argc, argv, &i);
    if (used < 0) return CLI_EXIT_USAGE;
    if (used) continue;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(help, stdout);
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "--list")) {
      for (int k = 0; k < fk_surface_name_count(); k++) puts(fk_surface_name_at(k));
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "-n")) {
      if (!(v = option_value(argc, argv, &i)) || parse_grid(v, &nu, &nv)) return CLI_EXIT_USAGE;
    } else if (!strcmp(a, "--rotation") || !strcmp(a, "--curve")) {
      if (!(v = option_value(argc, argv, &i))) return CLI_EXIT_USAGE;
      *(!strcmp(a, "--rotation") ? &rot : &curve) = v;
    } else if (a[0] == '-') {
      message_error("unknown option '%s' (try 'frenetkit surface --help')", a);
      return CLI_EXIT_USAGE;
    } else if (!named) {
      named = a;
    } else {
      message_error("more than one surface named ('%s' and '%s')", named, a);
      return CLI_EXIT_USAGE;
    }
  }
  if (!named == !(rot && curve) || (!!rot != !!curve)) {
    message_error("name a surface, or give both --rotation and --curve (try --help)");
    return CLI_EXIT_USAGE;
  }
  fk_surface s;
  char label[256];
  fk_status st;
  if (named) {
    st = (fk_status)fk_surface_named(named, &s, nu, nv);
    if (st == FK_EINVAL) {
      message_error("unknown surface '%s' (see 'frenetkit surface --list')", named);
      return CLI_EXIT_USAGE;
    }
    snprintf(label, sizeof label, "%s", named);
  } else {
    const fk_curve *g = fk_rotcurve_catalog_find(rot), *b = fk_catalog_find(curve);
    if (!g || !b) {
      message_error("unknown %s '%s'", g ? "curve" : "rotation curve", g ? curve : rot);
      return CLI_EXIT_USAGE;
    }
    double gp[FK_CURVE_MAX_PARAMS], bp[FK_CURVE_MAX_PARAMS];
    fk_curve_default_params(g, gp);
    fk_curve_default_params(b, bp);
    st = fk_surface_sample(g, gp, g->t0, g->t1, nu, b->alpha, bp, b->t0, b->t1, nv, &s);
    snprintf(label, sizeof label, "%s_%s", rot, curve);
  }
  if (st != FK_OK) {
    message_error("%s: %s", label, fk_status_str(st));
    return CLI_EXIT_FAILURE;
  }
  output_set out = {0};
  char file[OUT_PATH_MAX], err[OUT_PATH_MAX + 256];
  snprintf(file, sizeof file, "%s_surface.vtp", o.name ? o.name : label);
  const char *tmp;
  int rc = CLI_EXIT_FAILURE;
  if (output_set_prepare_dir(o.dir) || !(tmp = output_set_add(&out, o.dir, file))) goto done;
  if (fk_surface_write(&s, tmp, o.compression, err, sizeof err) != FK_VTK_OK) {
    output_set_error(&out, err);
    goto done;
  }
  if (output_set_commit(&out)) goto done;
  printf("%s: %zu x %zu samples\n  wrote %s/%s\n", label, nu, nv, o.dir, file);
  rc = CLI_EXIT_OK;
done:
  output_set_abort(&out);
  fk_surface_free(&s);
  return rc;
}
