/* threads.c -- the frames' thread count (threads.h). */
#include "frenetkit/threads.h"

static int threads = 1;

void fk_threads_set(int n) { threads = n < 1 ? 1 : n > FK_THREADS_MAX ? FK_THREADS_MAX : n; }

int fk_threads(void) { return threads; }
