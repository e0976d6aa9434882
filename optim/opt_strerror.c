/* optim/opt_strerror.c -- texts of libopt's status codes (and, through
 * iso_strerror, of libiso's and libcont's). */
#include "opt.h"

const char *
opt_strerror (int status)
{
  switch (status)
    {
    case OPT_ESPEC: return "invalid objective, constraint or design variable";
    case OPT_EEVAL: return "evaluation of a design failed";
    case OPT_ENLOPT: return "NLopt rejected the setup or failed";
    default: return iso_strerror (status);
    }
}
