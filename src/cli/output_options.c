#include "output_options.h"

#include <string.h>

#include "args.h"

const char output_options_help[] =
    "  -o DIR            output folder, created if missing (default output)\n"
    "  --name BASE       file name base (default: the curve's name)\n"
    "  --compression C   none, zlib, lz4 or lzma (default lz4)\n";

void output_options_init(output_options *o, const char *name) {
  o->dir = "output";
  o->name = name;
  o->compression = FK_VTK_LZ4;
}

int output_option(output_options *o, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (!strcmp(a, "-o")) {
    if (!(v = option_value(argc, argv, i))) return -1;
    if (!*v) {
      message_error("-o '' names no folder");
      return -1;
    }
    o->dir = v;
    return 1;
  }
  if (!strcmp(a, "--name")) {
    if (!(v = option_value(argc, argv, i))) return -1;
    if (!*v || strchr(v, '/')) {
      message_error("--name '%s' must be a non-empty file name without '/'", v);
      return -1;
    }
    o->name = v;
    return 1;
  }
  if (!strcmp(a, "--compression")) {
    if (!(v = option_value(argc, argv, i))) return -1;
    if (fk_vtk_compression_parse(v, &o->compression) != FK_VTK_OK) {
      message_error("--compression '%s' is not one of none, zlib, lz4, lzma", v);
      return -1;
    }
    return 1;
  }
  return 0;
}
