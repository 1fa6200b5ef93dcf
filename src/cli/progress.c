#define _POSIX_C_SOURCE 200809L /* isatty, clock_gettime */
#include "progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

#define BAR 30
#define REDRAW_S 0.1

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int visible; /* a bar is on stderr's current line */

void progress_erase(void) {
  if (!visible) return;
  fputs("\r\033[K", stderr); /* back to the start, erase the line */
  fflush(stderr);
  visible = 0;
}

void progress_init(progress_line *p, size_t samples) {
  p->on = samples >= PROGRESS_MIN_SAMPLES && isatty(STDERR_FILENO);
  p->stage = "";
  p->last_draw = 0;
}

static void draw(progress_line *p, double fraction) {
  int full = (int)(fraction * BAR + 0.5);
  char bar[BAR + 1];
  for (int i = 0; i < BAR; i++) bar[i] = i < full ? '#' : '.';
  bar[BAR] = '\0';
  fprintf(stderr, "\r%-8s [%s] %3d%%", p->stage, bar, (int)(fraction * 100 + 0.5));
  fflush(stderr);
  visible = 1;
}

void progress_show(double fraction, void *progress) {
  progress_line *p = progress;
  if (!p->on) return;
  double t = now();
  if (t - p->last_draw < REDRAW_S) return;
  p->last_draw = t;
  draw(p, fraction < 0 ? 0 : fraction > 1 ? 1 : fraction);
}

void progress_stage(progress_line *p, const char *stage, double fraction) {
  if (!p->on) return;
  p->stage = stage;
  p->last_draw = now();
  draw(p, fraction);
}

void progress_done(progress_line *p) {
  if (p->on) progress_erase();
  p->on = 0;
}
