/* libcont/flq_cont.c -- Floquet stability as a cont_model.stability callback.
 *
 * Part of isocont.  Glue between the stepper and flq: the context says
 * which harmonic-balance model the continuation runs on and which method
 * (Hill criteria or monodromy) gives the multipliers.
 */
#include "flq_internal.h"

int
flq_cont_stability (size_t n, const double x[], size_t np, const double p[],
                    const double dr_dx[], double mu_re[], double mu_im[],
                    int *nunstable, void *ctx)
{
  flq_ctx *c = ctx;
  const hb_system *sys;
  flq_result res;
  size_t i;
  int st;

  (void) dr_dx; /* the Hill matrices are rebuilt on the full set */
  if (c == NULL || c->hm == NULL || c->w == NULL || x == NULL || p == NULL
      || mu_re == NULL || mu_im == NULL || nunstable == NULL)
    return CONT_EINVAL;
  sys = hb_model_system (c->hm);
  if (sys == NULL || np != sys->np
      || n != hb_plan_size (hb_model_plan (c->hm)))
    return CONT_EINVAL;
  if (c->method == 0)
    st = flq_monodromy (c->w, c->hm, x, p, c->eps, c->tol, &res);
  else if (c->method == FLQ_VARIATIONAL)
    {
      st = flq_variational (c->w, c->hm, x, p, c->tol, &res);
      /* the force refused a node between the AFT's samples (outside its
       * domain there, > 0): Hill, which needs the samples only */
      if (st == CONT_EMODEL && c->w->cb_status > 0)
        st = flq_hill_model (c->w, c->hm, x, p, FLQ_IMAG, c->tol, &res);
    }
  else
    st = flq_hill_model (c->w, c->hm, x, p, c->method, c->tol, &res);
  if (st != CONT_OK)
    return st;
  for (i = 0; i < res.nexp; i++)
    {
      mu_re[i] = res.mu_re[i];
      mu_im[i] = res.mu_im[i];
    }
  *nunstable = res.nunstable;
  if (res.disagree)
    c->disagreements++;
  return CONT_OK;
}
