/* sample_fit.h -- internal to the core: fk_sample_jet_at without its
 * truncation reference, for AUTO's search (sample_window.c), whose bias
 * bound comes from wider windows instead (fk_sample_bound_wide). */
#ifndef FRENETKIT_SAMPLE_FIT_H
#define FRENETKIT_SAMPLE_FIT_H

#include "frenetkit/sample_diff.h"

/* fk_sample_jet_at when reference = 1. With reference = 0 the degree g
 * fit only: no degree g + 2 fit (trunc carries the reuse mismatch only,
 * gain is not set) and no probe (jet.noise = 0); the weight cache keeps
 * the two kinds apart. */
int fk_sample_fit_at(const double *t, const fk_vec3 *p, size_t n, size_t i, int order,
                     long k, double *work, int reference, fk_sample_jet *out);

#endif
