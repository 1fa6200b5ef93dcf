#define _POSIX_C_SOURCE 200809L
#include "output_set.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "message.h"

int output_set_prepare_dir(const char *dir) {
  char path[OUT_PATH_MAX];
  if (!*dir) {
    message_error("output folder '' is empty");
    return -1;
  }
  if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path) {
    message_error("output folder '%s': path too long", dir);
    return -1;
  }
  /* mkdir -p: each prefix in turn; existing folders are fine. */
  for (char *p = path + 1;; p++) {
    if (*p == '/' || *p == '\0') {
      char c = *p;
      *p = '\0';
      if (mkdir(path, 0777) != 0 && errno != EEXIST) {
        message_error("output folder '%s' cannot be created: %s", dir,
                     strerror(errno));
        return -1;
      }
      *p = c;
      if (c == '\0') break;
    }
  }
  struct stat st;
  if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
    message_error("output folder '%s' is not a folder", dir);
    return -1;
  }
  if (access(dir, W_OK | X_OK) != 0) {
    message_error("output folder '%s' is not writable", dir);
    return -1;
  }
  return 0;
}

const char *output_set_add(output_set *o, const char *dir, const char *file) {
  if (o->n == OUTPUT_SET_MAX) {
    message_error("too many output files");
    return NULL;
  }
  int i = o->n;
  if (snprintf(o->final_path[i], OUT_PATH_MAX, "%s/%s", dir, file) >= OUT_PATH_MAX ||
      snprintf(o->temp_path[i], OUT_PATH_MAX, "%s/.%s.partial.%ld", dir, file,
               (long)getpid()) >= OUT_PATH_MAX) {
    message_error("output path '%s/%s' is too long", dir, file);
    return NULL;
  }
  o->n++;
  return o->temp_path[i];
}

int output_set_commit(output_set *o) {
  /* rename() cannot replace a folder with a file: find that before the
   * first rename, so a failure leaves none of the set behind. */
  for (int i = 0; i < o->n; i++) {
    struct stat st;
    if (stat(o->final_path[i], &st) == 0 && S_ISDIR(st.st_mode)) {
      message_error("cannot replace '%s': it is a folder", o->final_path[i]);
      output_set_abort(o);
      return -1;
    }
  }
  for (int i = 0; i < o->n; i++)
    if (rename(o->temp_path[i], o->final_path[i]) != 0) {
      message_error("cannot rename to '%s': %s", o->final_path[i], strerror(errno));
      /* Remove what is still staged; the files already renamed are
       * complete, consistent outputs of this run. */
      for (int j = i; j < o->n; j++) remove(o->temp_path[j]);
      return -1;
    }
  o->n = 0;
  return 0;
}

void output_set_abort(output_set *o) {
  for (int i = 0; i < o->n; i++) remove(o->temp_path[i]);
  o->n = 0;
}

void output_set_error(const output_set *o, const char *msg) {
  char out[2 * OUT_PATH_MAX];
  size_t w = 0;
  while (*msg && w + 1 < sizeof out) {
    int hit = -1;
    for (int i = 0; i < o->n && hit < 0; i++)
      if (!strncmp(msg, o->temp_path[i], strlen(o->temp_path[i]))) hit = i;
    if (hit >= 0) {
      w += (size_t)snprintf(out + w, sizeof out - w, "%s", o->final_path[hit]);
      if (w >= sizeof out) w = sizeof out - 1;
      msg += strlen(o->temp_path[hit]);
    } else {
      out[w++] = *msg++;
    }
  }
  out[w] = '\0';
  message_error("%s", out);
}
