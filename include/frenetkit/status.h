/* frenetkit/status.h -- the status codes of everything that can fail for a
 * reason other than mathematics (allocation, bad arguments, non-finite
 * input). Pure mathematics returns numbers and validity flags instead.
 *
 *   const char *fk_status_str(fk_status s);
 */
#ifndef FRENETKIT_STATUS_H
#define FRENETKIT_STATUS_H

typedef enum fk_status {
  FK_OK = 0,
  FK_EINVAL,      /* an argument outside its documented domain */
  FK_ENOMEM,      /* allocation failed */
  FK_ENONFINITE,  /* the curve evaluated to NaN or infinity */
  FK_EDEGENERATE  /* the Frenet frame is undefined at every sample */
} fk_status;

/* A short English phrase for s; never NULL. */
const char *fk_status_str(fk_status s);

#endif
