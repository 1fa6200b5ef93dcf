/* outset.h -- a set of output files that appear together or not at all.
 * Each file is written to a hidden temporary name in the same folder;
 * commit renames them all, abort removes them. */
#ifndef FK_CLI_OUTSET_H
#define FK_CLI_OUTSET_H

#define FK_OUTSET_MAX 16
#define FK_PATH_MAX 4096

typedef struct fk_outset {
  int n;
  char final_path[FK_OUTSET_MAX][FK_PATH_MAX];
  char temp_path[FK_OUTSET_MAX][FK_PATH_MAX];
} fk_outset;

/* Create DIR (and its parents) if missing and check it is writable.
 * Returns 0, or -1 with a message naming DIR. */
int fk_outset_prepare_dir(const char *dir);
/* Register DIR/FILE; returns the temporary path to write, or NULL (and a
 * message) if the path is too long or the set is full. */
const char *fk_outset_add(fk_outset *o, const char *dir, const char *file);
/* Rename every temporary to its final name. Returns 0, or -1 with a
 * message (the remaining temporaries are removed). */
int fk_outset_commit(fk_outset *o);
void fk_outset_abort(fk_outset *o);
/* Print a writer's message, with the temporary names in it replaced by the
 * final ones the user asked for. */
void fk_outset_error(const fk_outset *o, const char *msg);

#endif
