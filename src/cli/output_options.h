/* output_options.h -- where a command's files go: -o DIR, --name BASE,
 * --compression C, shared by every command that writes files. */
#ifndef CLI_OUTPUT_OPTIONS_H
#define CLI_OUTPUT_OPTIONS_H

#include "frenetkit/vtk/poly_write.h"

typedef struct output_options {
  const char *dir, *name;
  fk_vtk_compression compression;
} output_options;

/* Folder "output", the given base name, lz4. */
void output_options_init(output_options *o, const char *name);

/* If argv[*i] is -o, --name or --compression, consume it and its value and
 * return 1; 0 if it is none of them; -1 after a message if the value is bad
 * (an empty folder, a name with '/', an unknown compression). */
int output_option(output_options *o, int argc, char **argv, int *i);

/* The help lines for those options. */
extern const char output_options_help[];

#endif
