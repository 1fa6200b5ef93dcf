/* track.c -- the track table's release and its format names (track.h). */
#include "frenetkit/track.h"

#include <stdlib.h>
#include <string.h>

void fk_track_table_free(fk_track_table *t) {
  if (!t) return;
  free(t->time);
  free(t->p);
  free(t->front);
  free(t->left);
  free(t->up);
  free(t->line);
  memset(t, 0, sizeof *t);
}

int fk_track_format_parse(const char *s, fk_track_format *out) {
  static const fk_track_format all[] = {FK_TRACK_AUTO, FK_TRACK_XYZ,
                                        FK_TRACK_GEODETIC, FK_TRACK_NL2};
  if (!s || !out) return -1;
  for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
    if (strcmp(s, fk_track_format_name(all[k])) == 0) {
      *out = all[k];
      return 0;
    }
  return -1;
}

const char *fk_track_format_name(fk_track_format f) {
  switch (f) {
  case FK_TRACK_AUTO: return "auto";
  case FK_TRACK_XYZ: return "xyz";
  case FK_TRACK_GEODETIC: return "geodetic";
  case FK_TRACK_NL2: return "nl2";
  }
  return "unknown";
}
