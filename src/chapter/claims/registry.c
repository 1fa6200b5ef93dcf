/* registry.c -- the section tables of claims.h in chapter order. */
#include <string.h>

#include "claims.h"

static const struct { const vcheck *table; const size_t *n; } sections[] = {
    {verify_23_1, &verify_23_1_n}, {verify_23_2, &verify_23_2_n},
    {verify_23_3, &verify_23_3_n}, {verify_23_4, &verify_23_4_n},
    {verify_23_5, &verify_23_5_n}, {verify_23_6, &verify_23_6_n},
    {verify_23_7, &verify_23_7_n}, {verify_23_8, &fk_verify_23_8_n},
};

size_t verify_count(void) {
  size_t n = 0, s;
  for (s = 0; s < sizeof sections / sizeof sections[0]; s++) n += *sections[s].n;
  return n;
}

const vcheck *verify_at(size_t i) {
  size_t s;
  for (s = 0; s < sizeof sections / sizeof sections[0]; s++) {
    if (i < *sections[s].n) return &sections[s].table[i];
    i -= *sections[s].n;
  }
  return NULL;
}

const vcheck *verify_find(const char *id) {
  size_t i, n = verify_count();
  for (i = 0; i < n; i++)
    if (!strcmp(verify_at(i)->id, id)) return verify_at(i);
  return NULL;
}
