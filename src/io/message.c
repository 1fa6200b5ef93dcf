/* message.c -- see message.h. */
#include "message.h"

#include <stdarg.h>
#include <stdio.h>

static const char *command = "";
static void (*hook)(void);

void message_command(const char *name) { command = name; }

void message_hook(void (*before)(void)) { hook = before; }

void message_error(const char *fmt, ...) {
  if (hook) hook();
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "frenetkit%s%s: ", *command ? " " : "", command);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}
