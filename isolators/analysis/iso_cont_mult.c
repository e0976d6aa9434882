/* isolators/analysis/iso_cont_mult.c -- the Floquet multipliers of every
 * point of an FRF (iso_cont.h, iso_frf_multipliers; doc/methods.md,
 * "Stability").
 *
 * Part of isocont.  The stability of each point is evaluated once more,
 * by the trace's method, and its multipliers kept. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "flq.h"
#include "iso_cont.h"

/* Multipliers of point (X, p) by the method of P into re, im. */
static int
mult_point (flq_workspace *w, hb_model *hm, const iso_frf_params *P,
            const double X[], const double p[], double re[], double im[])
{
  flq_result fr;
  size_t k;
  int st;
  if (P->stability == ISO_FRF_STAB_VARIATIONAL)
    st = flq_variational (w, hm, X, p, P->stab_tol, &fr);
  else if (P->stability == ISO_FRF_STAB_MONODROMY)
    st = flq_monodromy (w, hm, X, p, P->mono_eps, P->stab_tol, &fr);
  else
    st = flq_hill_model (w, hm, X, p, P->hill_method ? P->hill_method
                                                     : FLQ_IMAG,
                         P->stab_tol, &fr);
  if (st != CONT_OK && P->stability == ISO_FRF_STAB_VARIATIONAL)
    st = flq_hill_model (w, hm, X, p, FLQ_IMAG, P->stab_tol, &fr);
  for (k = 0; k < fr.nexp && st == CONT_OK; k++)
    {
      re[k] = fr.mu_re[k];
      im[k] = fr.mu_im[k];
    }
  return st;
}

int
iso_frf_multipliers (const iso_model *m, const iso_frf_params *par,
                     const iso_frf_result *r, size_t *nmu, double **mu_re,
                     double **mu_im)
{
  iso_frf_params P = par ? *par : iso_frf_params_default ();
  iso_frf *f;
  flq_workspace *w;
  double *p;
  size_t i, k, nd, np;
  int st;
  if (m == NULL || r == NULL || nmu == NULL || mu_re == NULL || mu_im == NULL
      || (r->X == NULL && r->npoints > 0))
    return CONT_EINVAL;
  *mu_re = *mu_im = NULL;
  P.omega_start = 0.0; /* the range is not used */
  P.omega_end = 1.0;
  f = iso_frf_alloc (m, &P, &st);
  if (f == NULL)
    return st;
  if (iso_frf_n (f) != r->ncoef)
    {
      iso_frf_free (f);
      return CONT_EINVAL;
    }
  nd = iso_model_system (m)->ndof;
  np = iso_model_np (m);
  *nmu = 2 * nd;
  w = flq_workspace_alloc (nd, P.nh, &st);
  p = malloc (np * sizeof *p);
  *mu_re = malloc ((r->npoints + 1) * *nmu * sizeof **mu_re);
  *mu_im = malloc ((r->npoints + 1) * *nmu * sizeof **mu_im);
  if (w == NULL || p == NULL || *mu_re == NULL || *mu_im == NULL)
    st = CONT_ENOMEM;
  else
    st = CONT_OK;
  if (st == CONT_OK)
    memcpy (p, iso_model_p (m), np * sizeof *p);
  for (i = 0; st == CONT_OK && i < r->npoints; i++)
    {
      double *re = *mu_re + i * *nmu, *im = *mu_im + i * *nmu;
      p[0] = r->omega[i];
      if (mult_point (w, iso_frf_hb_model (f), &P, r->X + i * r->ncoef, p,
                      re, im) != CONT_OK)
        for (k = 0; k < *nmu; k++)
          re[k] = im[k] = NAN;
    }
  if (st != CONT_OK)
    {
      free (*mu_re);
      free (*mu_im);
      *mu_re = *mu_im = NULL;
    }
  free (p);
  flq_workspace_free (w);
  iso_frf_free (f);
  return st;
}
