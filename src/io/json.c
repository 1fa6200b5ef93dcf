/* json.c -- see json.h. */
#include "json.h"

#include <math.h>

void json_num(FILE *o, double v) {
  if (isfinite(v)) fprintf(o, "%.17g", v);
  else fputs("null", o);
}

void json_vec(FILE *o, fk_vec3 v) {
  fputc('[', o);
  json_num(o, v.x);
  fputs(", ", o);
  json_num(o, v.y);
  fputs(", ", o);
  json_num(o, v.z);
  fputc(']', o);
}

void json_str(FILE *o, const char *s) {
  fputc('"', o);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') fprintf(o, "\\%c", c);
    else if (c < 0x20) fprintf(o, "\\u%04x", c);
    else fputc(c, o);
  }
  fputc('"', o);
}
