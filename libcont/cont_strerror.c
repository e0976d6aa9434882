/* libcont/cont_strerror.c -- names of status codes and events. */
#include "cont.h"

const char *
cont_strerror (int status)
{
  switch (status)
    {
    case CONT_OK: return "success";
    case CONT_POINT: return "point accepted";
    case CONT_DONE: return "continuation finished (bound or point limit reached)";
    case CONT_EVENT: return "event located";
    case CONT_EINVAL: return "invalid argument";
    case CONT_ENOMEM: return "out of memory";
    case CONT_EMODEL: return "model callback failed";
    case CONT_ENOCONV: return "corrector did not converge at the minimum step";
    case CONT_ESING: return "singular Jacobian";
    case CONT_ESTOPPED: return "stopped by request";
    case CONT_ELAPACK: return "LAPACK reported an illegal argument";
    case CONT_ENOTSUP: return "operation not supported by this model";
    case CONT_EGSL: return "GSL routine failed";
    case CONT_ENAN: return "non-finite number";
    case CONT_EMAXITER: return "iteration limit reached";
    default: return "unknown status";
    }
}

const char *
cont_event_name (cont_event ev)
{
  switch (ev)
    {
    case CONT_EV_NONE: return "none";
    case CONT_EV_FOLD: return "fold";
    case CONT_EV_BRANCH: return "BP";
    case CONT_EV_STAB: return "stab";
    case CONT_EV_PD: return "PD";
    case CONT_EV_NS: return "NS";
    case CONT_EV_USER: return "user";
    default: return "unknown";
    }
}
