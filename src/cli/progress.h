/* progress.h -- a progress bar on stderr for long work, drawn only when
 * stderr is a terminal (and the work is large), erased when done; nothing
 * at all otherwise, so logs and pipes see no control characters. */
#ifndef CLI_PROGRESS_H
#define CLI_PROGRESS_H

#include <stddef.h>

/* Work below this many samples takes well under a second (README,
 * Performance: ~1 us per sample for the whole analysis): no bar. */
#define PROGRESS_MIN_SAMPLES 200000

typedef struct progress_line {
  int on;
  const char *stage;
  double last_draw; /* s, monotonic */
} progress_line;

/* Turn the bar on for `samples` of work if stderr is a terminal. */
void progress_init(progress_line *p, size_t samples);
/* Show stage (a short word) at fraction 0..1 of it; redrawn at most 10
 * times a second. The signature of fk_frames' progress callback. */
void progress_show(double fraction, void *progress);
void progress_stage(progress_line *p, const char *stage, double fraction);
/* Erase the bar. */
void progress_done(progress_line *p);
/* Erase whatever bar is on the screen (before an error message). */
void progress_erase(void);

#endif
