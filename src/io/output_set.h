/* output_set.h -- a set of output files that appear together or not at all.
 * Each file is written to a hidden temporary name in the same folder;
 * commit renames them all, abort removes them. */
#ifndef IO_OUTPUT_SET_H
#define IO_OUTPUT_SET_H

#define OUTPUT_SET_MAX 16
#define OUT_PATH_MAX 4096

typedef struct output_set {
  int n;
  char final_path[OUTPUT_SET_MAX][OUT_PATH_MAX];
  char temp_path[OUTPUT_SET_MAX][OUT_PATH_MAX];
} output_set;

/* Create DIR (and its parents) if missing and check it is writable.
 * Returns 0, or -1 with a message naming DIR. */
int output_set_prepare_dir(const char *dir);
/* Register DIR/FILE; returns the temporary path to write, or NULL (and a
 * message) if the path is too long or the set is full. */
const char *output_set_add(output_set *o, const char *dir, const char *file);
/* Rename every temporary to its final name. Returns 0, or -1 with a
 * message (the remaining temporaries are removed). */
int output_set_commit(output_set *o);
void output_set_abort(output_set *o);
/* Print a writer's message, with the temporary names in it replaced by the
 * final ones the user asked for. */
void output_set_error(const output_set *o, const char *msg);

#endif
