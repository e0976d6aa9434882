/* optim/opt_setup.c -- building what a solve or an evaluation needs from
 * the specs of a problem: the base model, the FRF objects, the levels and
 * the scratch arrays; and the resolution of a design into the model's
 * groups (see the mapping of a design onto the model in opt.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "opt_internal.h"

void
opt_levels_free (opt_problem *op)
{
  size_t l;
  if (op->ls)
    for (l = 0; l < op->nlev; l++)
      {
        lev_state *s = &op->ls[l];
        iso_frf_result_free (s->res);
        free (s->p);
        free (s->xp);
        free (s->pt_done);
        free (s->pt_phase);
        free (s->pt_A1);
        free (s->xpt);
      }
  if (op->arc)
    for (l = 0; l < op->nlev; l++)
      {
        opt_archive_clear (&op->arc[l]);
        free (op->arc[l].e);
      }
  free (op->ls);
  free (op->arc);
  op->ls = NULL;
  op->arc = NULL;
}

int
opt_resolve_p (opt_problem *op, const double x[], int with_zhat,
               double zhat, double p[], char *msg, size_t msglen)
{
  size_t k = 0, i;
  char warn[OPT_MSGLEN];
  int st;
  for (i = 0; i < op->nset; i++)
    {
      op->rnames[k] = op->setname[i];
      op->rvals[k++] = op->setval[i];
    }
  if (x)
    for (i = 0; i < op->nvar; i++)
      {
        op->rnames[k] = op->varname[i];
        op->rvals[k++] = x[i];
      }
  if (with_zhat)
    {
      op->rnames[k] = "Zhat";
      op->rvals[k++] = zhat;
    }
  msg[0] = '\0';
  st = iso_model_type_resolve (op->T, k, op->rnames, op->rvals, op->gbuf,
                               op->obuf, msg, warn, msglen);
  if (st != CONT_OK)
    {
      if (msg[0] == '\0')
        snprintf (msg, msglen, "the model rejected the parameters");
      return st;
    }
  p[0] = 1.0;
  memcpy (p + 1, op->gbuf, op->ng * sizeof *p);
  return CONT_OK;
}

static int
lev_alloc (opt_problem *op, lev_state *s)
{
  size_t npf = op->pf.n ? op->pf.n : 1;
  s->p = calloc (op->np, sizeof *s->p);
  s->xp = calloc (op->n, sizeof *s->xp);
  s->pt_done = calloc (npf, sizeof *s->pt_done);
  s->pt_phase = calloc (npf, sizeof *s->pt_phase);
  s->pt_A1 = calloc (npf, sizeof *s->pt_A1);
  s->xpt = calloc (npf * op->n, sizeof *s->xpt);
  return (s->p && s->xp && s->pt_done && s->pt_phase && s->pt_A1 && s->xpt)
             ? CONT_OK
             : CONT_ENOMEM;
}

/* The base model from the base settings and the two FRF objects (the
 * evaluations' with Hill stability only when a measure needs it, the
 * verification's always with it). */
static int
setup_model (opt_problem *op)
{
  size_t i, nrs = op->nset + op->nvar + 1;
  iso_frf_params fp;
  int st;
  opt_levels_free (op);
  iso_frf_free (op->f);
  iso_frf_free (op->fv);
  iso_model_free (op->m);
  op->f = op->fv = NULL;
  op->m = NULL;
  op->rnames = opt_renew (op->rnames, nrs, sizeof *op->rnames);
  op->rvals = opt_renew (op->rvals, nrs, sizeof *op->rvals);
  if (op->rnames == NULL || op->rvals == NULL)
    return CONT_ENOMEM;

  op->m = iso_model_alloc (op->T);
  if (op->m == NULL)
    return CONT_ENOMEM;
  for (i = 0; i < op->nset; i++)
    {
      st = iso_model_set (op->m, op->setname[i], op->setval[i]);
      if (st != CONT_OK)
        {
          snprintf (op->err, sizeof op->err, "%s", iso_model_errmsg (op->m));
          return st;
        }
    }
  st = iso_model_build (op->m);
  if (st != CONT_OK)
    {
      snprintf (op->err, sizeof op->err, "base model: %s",
                iso_model_errmsg (op->m));
      return st;
    }
  op->izhat = iso_model_pindex (op->m, "Zhat");
  op->zhat_base = (op->izhat != (size_t) -1) ? iso_model_p (op->m)[op->izhat]
                                             : NAN;
  if ((op->need & OPT_NEED_LEVELS) && op->nlist == 0)
    {
      snprintf (op->err, sizeof op->err, "robust-peak/robust-mean need "
                "excitation levels (--Zhat LIST)");
      return OPT_ESPEC;
    }

  fp = op->par.frf;
  fp.store_coeffs = 1;
  fp.peaks = 1;
  fp.stability = (op->need & OPT_NEED_STAB) ? ISO_FRF_STAB_HILL
                                            : ISO_FRF_STAB_NONE;
  op->f = iso_frf_alloc (op->m, &fp, &st);
  if (op->f != NULL)
    {
      fp.stability = ISO_FRF_STAB_HILL;
      op->fv = iso_frf_alloc (op->m, &fp, &st);
    }
  if (op->f == NULL || op->fv == NULL)
    {
      snprintf (op->err, sizeof op->err, "cannot set up the FRF: %s",
                iso_strerror (st));
      return st;
    }
  op->n = iso_frf_n (op->f);
  return CONT_OK;
}

/* The levels: the list, then the nominal one unless it is in the list. */
static int
setup_levels (opt_problem *op)
{
  size_t l;
  int st;
  op->nlev = op->nlist;
  op->inominal = (size_t) -1;
  for (l = 0; l < op->nlist; l++)
    if (op->zhat[l] == op->zhat_base)
      op->inominal = l;
  if (op->inominal == (size_t) -1)
    {
      op->inominal = op->nlev;
      op->nlev++;
    }
  op->ls = calloc (op->nlev, sizeof *op->ls);
  op->arc = calloc (op->nlev, sizeof *op->arc);
  if (op->ls == NULL || op->arc == NULL)
    return CONT_ENOMEM;
  for (l = 0; l < op->nlev; l++)
    {
      st = lev_alloc (op, &op->ls[l]);
      if (st != CONT_OK)
        return st;
      op->ls[l].zhat = (l < op->nlist) ? op->zhat[l] : op->zhat_base;
    }
  return CONT_OK;
}

/* Scratch of the evaluation cache, the verification and the direct peak
 * search. */
static int
setup_scratch (opt_problem *op)
{
  op->ct = opt_renew (op->ct, op->nvar, sizeof *op->ct);
  op->cx = opt_renew (op->cx, op->nvar, sizeof *op->cx);
  op->cc = opt_renew (op->cc, op->ncons + 1, sizeof *op->cc);
  op->tv = opt_renew (op->tv, op->nvar, sizeof *op->tv);
  op->dp_X = opt_renew (op->dp_X, OPT_DP_MAX * op->n, sizeof *op->dp_X);
  op->dp_work = opt_renew (op->dp_work, op->n, sizeof *op->dp_work);
  op->dp_pv = opt_renew (op->dp_pv, op->np, sizeof *op->dp_pv);
  if (!op->ct || !op->cx || !op->cc || !op->tv || !op->dp_X || !op->dp_work
      || !op->dp_pv)
    return CONT_ENOMEM;
  return CONT_OK;
}

int
opt_setup (opt_problem *op)
{
  size_t i;
  int st;
  if (!op->has_obj)
    {
      snprintf (op->err, sizeof op->err, "no objective");
      return OPT_ESPEC;
    }
  if (op->nvar == 0)
    {
      snprintf (op->err, sizeof op->err, "no design variables");
      return OPT_ESPEC;
    }
  op->need = op->obj.need;
  for (i = 0; i < op->ncons; i++)
    op->need |= op->cons[i].need;
  st = setup_model (op);
  if (st == CONT_OK)
    st = setup_levels (op);
  if (st == CONT_OK)
    st = setup_scratch (op);
  return st;
}
