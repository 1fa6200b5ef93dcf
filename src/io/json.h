/* json.h -- the JSON values every .json file and --json output of
 * frenetkit is made of: numbers, 3-vectors, strings. */
#ifndef IO_JSON_H
#define IO_JSON_H

#include <stdio.h>

#include "frenetkit/types.h"

/* A number, %.17g (round-trips); NaN and infinities (a value that does not
 * exist, such as the curvature of a straight) are null: JSON has no other
 * spelling for them. */
void json_num(FILE *o, double v);
/* [x, y, z], each as json_num. */
void json_vec(FILE *o, fk_vec3 v);
/* A string in double quotes, with '"', '\\' and the control characters
 * escaped (RFC 8259); other bytes as they are (UTF-8 passes through). */
void json_str(FILE *o, const char *s);

#endif
