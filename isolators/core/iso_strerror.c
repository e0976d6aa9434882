/* isolators/core/iso_strerror.c -- texts of libiso's status codes (and,
 * through cont_strerror, of libcont's). */
#include "iso.h"

const char *
iso_strerror (int status)
{
  switch (status)
    {
    case ISO_EPARAM: return "invalid parameter";
    case ISO_EUNKNOWN: return "unknown model, parameter or preset";
    default: return cont_strerror (status);
    }
}
