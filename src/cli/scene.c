#include "scene.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "scene_template.h"

static const char placeholder[] = "@FK_SCENE_NAME@";

/* base as a Python bytes literal b"...": printable ASCII as is except the
 * quote and the backslash, every other byte as \xNN; the script decodes it
 * with os.fsdecode, so any file name's bytes round-trip. */
static int write_literal(FILE *f, const char *base) {
  if (fputs("b\"", f) == EOF) return -1;
  for (const unsigned char *p = (const unsigned char *)base; *p; p++) {
    int ok = (*p == '"' || *p == '\\') ? fprintf(f, "\\%c", *p)
             : (*p >= 0x20 && *p < 0x7f) ? fputc(*p, f)
                                          : fprintf(f, "\\x%02x", *p);
    if (ok < 0) return -1;
  }
  return fputc('"', f) == EOF ? -1 : 0;
}

int scene_write(const char *path, const char *base, char *err, size_t err_size) {
  const char *text = (const char *)fk_scene_template;
  const char *at = strstr(text, placeholder);
  FILE *f = fopen(path, "w");
  if (!f || !at) {
    snprintf(err, err_size, "cannot write '%s': %s", path,
             f ? "the scene template has no name placeholder" : strerror(errno));
    if (f) fclose(f);
    return -1;
  }
  size_t head = (size_t)(at - text), skip = sizeof placeholder - 1;
  int bad = fwrite(text, 1, head, f) != head || write_literal(f, base) ||
            fwrite(at + skip, 1, FK_SCENE_TEMPLATE_SIZE - head - skip, f) !=
                FK_SCENE_TEMPLATE_SIZE - head - skip;
  int saved = errno;
  if (fclose(f) != 0 && !bad) {
    bad = 1;
    saved = errno;
  }
  if (bad) {
    snprintf(err, err_size, "cannot write '%s': %s", path, strerror(saved));
    return -1;
  }
  return 0;
}
