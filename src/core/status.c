#include "frenetkit/status.h"

const char *fk_status_str(fk_status s) {
  switch (s) {
  case FK_OK: return "success";
  case FK_EINVAL: return "invalid argument";
  case FK_ENOMEM: return "out of memory";
  case FK_ENONFINITE: return "the curve is NaN or infinite";
  case FK_EDEGENERATE: return "the Frenet frame is undefined at every sample";
  }
  return "unknown status";
}
