/* optim/opt_history.c -- the history of a solve: one record per
 * evaluation (design, objective, constraint values, status, mode, reason
 * of a failure, time). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "opt_internal.h"

int
opt_hist_add (opt_problem *op, const double x[], double fobj, double fval,
              const double c[], int status, const char *mode,
              const char *msg, double dt)
{
  opt_record *r;
  size_t k = op->nhist, i;
  if (k == op->histcap)
    {
      size_t cap = op->histcap ? 2 * op->histcap : 64;
      OPT_RESIZE_OR_RETURN (op->hist, cap);
      OPT_RESIZE_OR_RETURN (op->hx, cap * op->nvar);
      OPT_RESIZE_OR_RETURN (op->hc, cap * (op->ncons + 1));
      OPT_RESIZE_OR_RETURN (op->hmsg, cap);
      op->histcap = cap;
    }
  r = &op->hist[k];
  memcpy (op->hx + k * op->nvar, x, op->nvar * sizeof *x);
  for (i = 0; i < op->ncons; i++)
    op->hc[k * (op->ncons + 1) + i] = c[i];
  snprintf (op->hmsg[k], sizeof op->hmsg[k], "%.159s", msg ? msg : "");
  r->index = k;
  r->start = op->start;
  r->objective = fobj;
  r->fvalue = fval;
  r->status = status;
  r->mode = mode;
  r->time_s = dt;
  op->nhist++;
  return CONT_OK;
}

/* Pointers of the records are set on access (arrays may move). */
const opt_record *
opt_problem_history (const opt_problem *op, size_t i)
{
  opt_record *r;
  if (op == NULL || i >= op->nhist)
    return NULL;
  r = &((opt_problem *) op)->hist[i];
  r->x = op->hx + i * op->nvar;
  r->c = op->hc + i * (op->ncons + 1);
  r->message = op->hmsg[i];
  return r;
}

size_t
opt_problem_nhistory (const opt_problem *op)
{
  return op ? op->nhist : 0;
}
