/* valgrind_selftest_bad.c -- a program that valgrind must object to, in the
 * one way its argument names, and otherwise exits 1 like the refused
 * `frenetkit analyze line`: the self-test (valgrind_selftest.py) runs
 * valgrind_run.py on it to prove that each kind of error fails a valgrind
 * test whose expected status is 1.
 *
 *   valgrind_selftest_bad clean     no error, exit 1 (must PASS)
 *   valgrind_selftest_bad read      reads 4 bytes past a heap block
 *   valgrind_selftest_bad uninit    branches on uninitialised heap memory
 *   valgrind_selftest_bad leak      loses the only pointer to a block
 *
 * The index, the block size and the pointer go through volatile objects so
 * that the optimiser can neither see the bug at compile time (-Werror) nor
 * remove it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile size_t block_ints = 4; /* the block: 4 ints */

static int invalid_read(void) {
  int *p = malloc(block_ints * sizeof *p);
  size_t past = block_ints; /* one past the end */
  int x;
  if (!p) return 2;
  memset(p, 0, block_ints * sizeof *p);
  x = ((volatile int *)p)[past];
  printf("%d\n", x);
  free(p);
  return 1;
}

static int uninitialised_branch(void) {
  int *volatile p = malloc(block_ints * sizeof(int)); /* the compiler
                                       * cannot see where p points */
  int r = 1;
  if (!p) return 2;
  if (p[0] == 12345) r = 3; /* p[0] was never written */
  printf("%d\n", r == 3);
  free(p);
  return 1;
}

static void *volatile lost; /* overwritten below: the block has no pointer */

static int leak(void) {
  lost = malloc(64);
  if (!lost) return 2;
  ((volatile char *)lost)[0] = 1;
  lost = NULL;
  return 1;
}

int main(int argc, char **argv) {
  if (argc == 2 && !strcmp(argv[1], "clean")) return 1;
  if (argc == 2 && !strcmp(argv[1], "read")) return invalid_read();
  if (argc == 2 && !strcmp(argv[1], "uninit")) return uninitialised_branch();
  if (argc == 2 && !strcmp(argv[1], "leak")) return leak();
  fputs("usage: valgrind_selftest_bad clean|read|uninit|leak\n", stderr);
  return 2;
}
