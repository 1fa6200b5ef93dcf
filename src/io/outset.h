/* outset.h -- a set of output files that appear together or not at all.
 * Each file is written to a hidden temporary name in the same folder;
 * commit renames them all, abort removes them. */
#ifndef IO_OUTSET_H
#define IO_OUTSET_H

#define OUTSET_MAX 16
#define OUT_PATH_MAX 4096

typedef struct outset {
  int n;
  char final_path[OUTSET_MAX][OUT_PATH_MAX];
  char temp_path[OUTSET_MAX][OUT_PATH_MAX];
} outset;

/* Create DIR (and its parents) if missing and check it is writable.
 * Returns 0, or -1 with a message naming DIR. */
int outset_prepare_dir(const char *dir);
/* Register DIR/FILE; returns the temporary path to write, or NULL (and a
 * message) if the path is too long or the set is full. */
const char *outset_add(outset *o, const char *dir, const char *file);
/* Rename every temporary to its final name. Returns 0, or -1 with a
 * message (the remaining temporaries are removed). */
int outset_commit(outset *o);
void outset_abort(outset *o);
/* Print a writer's message, with the temporary names in it replaced by the
 * final ones the user asked for. */
void outset_error(const outset *o, const char *msg);

#endif
