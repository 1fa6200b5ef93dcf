/* registry.c -- the section tables of claims.h in chapter order. */
#include <string.h>

#include "claims.h"

static const struct { const fk_vcheck *table; const size_t *n; } sections[] = {
    {fk_verify_23_1, &fk_verify_23_1_n}, {fk_verify_23_2, &fk_verify_23_2_n},
    {fk_verify_23_3, &fk_verify_23_3_n}, {fk_verify_23_4, &fk_verify_23_4_n},
    {fk_verify_23_5, &fk_verify_23_5_n}, {fk_verify_23_6, &fk_verify_23_6_n},
    {fk_verify_23_7, &fk_verify_23_7_n}, {fk_verify_23_8, &fk_verify_23_8_n},
};

size_t fk_verify_count(void) {
  size_t n = 0, s;
  for (s = 0; s < sizeof sections / sizeof sections[0]; s++) n += *sections[s].n;
  return n;
}

const fk_vcheck *fk_verify_at(size_t i) {
  size_t s;
  for (s = 0; s < sizeof sections / sizeof sections[0]; s++) {
    if (i < *sections[s].n) return &sections[s].table[i];
    i -= *sections[s].n;
  }
  return NULL;
}

const fk_vcheck *fk_verify_find(const char *id) {
  size_t i, n = fk_verify_count();
  for (i = 0; i < n; i++)
    if (!strcmp(fk_verify_at(i)->id, id)) return fk_verify_at(i);
  return NULL;
}
