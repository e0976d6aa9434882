/* isolators/analysis/iso_cont_map.c -- the map q -> p(q) of a continuation
 * in a model parameter, and the cont_model of R(X, p(q)) = 0 in q
 * (iso_cont_map.h; doc/methods.md, "Continuation in a model parameter").
 *
 * Part of isocont. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_cont_map.h"

/* Relative step of the directional difference in the maximum test. */
#define MAP_DIFF_H 1e-6

/* The parameter table entry of name (an alias resolved), or NULL. */
static const iso_param_info *
param_info (const iso_model_type *T, const char *name)
{
  size_t i;
  const char *pn = iso_model_type_param_name (T, name);
  if (pn == NULL)
    return NULL;
  for (i = 0; i < T->nparams; i++)
    if (strcmp (T->params[i].name, pn) == 0)
      return &T->params[i];
  return NULL;
}

/* The settings of m followed by one slot for NAME = q (physical). */
static int
map_settings (iso_cont_map *c, const char *name)
{
  const char *const *nm;
  const double *val;
  size_t i, k = 0, ns = iso_model_settings (c->m, &nm, &val);
  c->names = calloc (ns + 1, sizeof *c->names);
  c->values = calloc (ns + 1, sizeof *c->values);
  c->g = calloc (c->np, sizeof *c->g);
  c->opt = calloc (c->T->nparams + 1, sizeof *c->opt);
  c->opt0 = calloc (c->T->nparams + 1, sizeof *c->opt0);
  if (!c->names || !c->values || !c->g || !c->opt || !c->opt0)
    return CONT_ENOMEM;
  for (i = 0; i < ns; i++)
    {
      c->names[i] = nm[i];
      c->values[i] = val[i];
    }
  c->names[ns] = name;
  c->nset = ns;
  for (i = 0; i < c->T->nparams; i++)
    if (c->T->params[i].kind == ISO_OPTION)
      {
        c->opt0[k] = iso_model_options (c->m)[k];
        k++;
      }
  return CONT_OK;
}

/* omega0 of the type at the settings (1 without one). */
static double
map_omega0 (const iso_cont_map *c, size_t nset)
{
  double w0;
  if (c->T->omega0 == NULL)
    return 1.0;
  w0 = c->T->omega0 (nset, c->names, c->values);
  return (w0 > 0 && isfinite (w0)) ? w0 : NAN;
}

int
iso_cont_map_open (iso_cont_map *c, const iso_model *m, hb_model *hm,
                   const char *name, double omega, double omega_phys)
{
  const iso_param_info *pi;
  int st;
  memset (c, 0, sizeof *c);
  c->m = m;
  c->T = iso_model_type_of (m);
  c->hp = hb_model_plan (hm);
  c->n = hb_plan_size (c->hp);
  c->np = iso_model_np (m);
  c->omega = omega;
  c->omega_phys = omega_phys;
  c->qlast = NAN;
  if ((st = hb_model_cont (hm, &c->base)) != CONT_OK)
    return st;
  c->plast = calloc (c->np, sizeof *c->plast);
  c->ps = calloc (c->np, sizeof *c->ps);
  c->pe = calloc (c->np + 1, sizeof *c->pe);
  c->xs = calloc (c->n, sizeof *c->xs);
  if (!c->plast || !c->ps || !c->pe || !c->xs)
    return CONT_ENOMEM;
  pi = (name && strcmp (name, "Omega") != 0) ? param_info (c->T, name) : NULL;
  if (name && strcmp (name, "Omega") == 0)
    {
      snprintf (c->err, sizeof c->err, "Omega is the frequency: continue in "
                "it with isocont frf, in another parameter with cont");
      return ISO_EPARAM;
    }
  if (pi == NULL)
    {
      snprintf (c->err, sizeof c->err, "model '%s' has no parameter '%s' "
                "(see isocont models)", c->T->name, name ? name : "");
      return ISO_EUNKNOWN;
    }
  if (pi->kind == ISO_OPTION)
    {
      snprintf (c->err, sizeof c->err, "'%s' is an option of model '%s' "
                "(a discrete choice), not a continuation parameter",
                pi->name, c->T->name);
      return ISO_EPARAM;
    }
  if ((st = map_settings (c, pi->name)) != CONT_OK)
    return st;
  c->iq = (pi->kind == ISO_GROUP) ? iso_model_pindex (m, pi->name)
                                  : (size_t) -1;
  c->w0 = map_omega0 (c, c->nset);
  if (omega_phys > 0 && !isfinite (c->w0))
    {
      snprintf (c->err, sizeof c->err, "model '%s' has no natural frequency "
                "at its settings: give Omega instead", c->T->name);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

void
iso_cont_map_close (iso_cont_map *c)
{
  free (c->names);
  free (c->values);
  free (c->g);
  free (c->opt);
  free (c->opt0);
  free (c->plast);
  free (c->xs);
  free (c->ps);
  free (c->pe);
  memset (c, 0, sizeof *c);
}

/* p(q) of a physical parameter into c->plast.  Returns 0 or 1 (outside
 * the domain, message in c->err). */
static int
map_physical (iso_cont_map *c, double q)
{
  char warn[256];
  size_t i, k = 0, ng = c->np - 1;
  double w0 = 1.0;
  int st;
  c->values[c->nset] = q;
  st = iso_model_type_resolve (c->T, c->nset + 1, c->names, c->values, c->g,
                               c->opt, c->err, warn, sizeof c->err);
  if (st != CONT_OK)
    return 1;
  for (i = 0; i < c->T->nparams; i++)
    if (c->T->params[i].kind == ISO_OPTION)
      {
        if (c->opt[k] != c->opt0[k])
          {
            snprintf (c->err, sizeof c->err, "%s = %g changes the option "
                      "'%s'", c->names[c->nset], q, c->T->params[i].name);
            return 1;
          }
        k++;
      }
  if (c->omega_phys > 0)
    {
      w0 = map_omega0 (c, c->nset + 1);
      if (!isfinite (w0))
        {
          snprintf (c->err, sizeof c->err, "no natural frequency at %s = %g",
                    c->names[c->nset], q);
          return 1;
        }
    }
  c->plast[0] = c->omega_phys > 0 ? c->omega_phys / w0 : c->omega;
  for (i = 0; i < ng; i++)
    c->plast[1 + i] = c->g[i];
  return 0;
}

const double *
iso_cont_map_p (iso_cont_map *c, double q)
{
  if (!isfinite (q))
    return NULL;
  if (q == c->qlast)
    return c->plast;
  c->qlast = NAN;
  if (c->iq == (size_t) -1)
    {
      if (map_physical (c, q) != 0)
        return NULL;
    }
  else
    {
      memcpy (c->plast, iso_model_p (c->m), c->np * sizeof *c->plast);
      c->plast[c->iq] = q;
      c->plast[0] = c->omega_phys > 0 ? c->omega_phys / c->w0 : c->omega;
    }
  c->qlast = q;
  return c->plast;
}

/* ---- the wrapped model: p[np] = q --------------------------------------- */

static int
w_residual (size_t n, const double x[], size_t np, const double p[],
            double r[], void *params)
{
  iso_cont_map *c = params;
  const double *pm = iso_cont_map_p (c, p[np - 1]);
  if (pm == NULL)
    return 1;
  return c->base.residual (n, x, c->np, pm, r, c->base.params);
}

/* dR/dX from the model; dR/dq is left to the engine's differences. */
static int
w_jacobian (size_t n, const double x[], size_t np, const double p[],
            size_t ip, unsigned want, double dr_dx[], double dr_dp[],
            unsigned *done, void *params)
{
  iso_cont_map *c = params;
  const double *pm = iso_cont_map_p (c, p[np - 1]);
  unsigned d = 0;
  int st = 0;
  (void) ip;
  (void) dr_dp;
  if (pm == NULL)
    return 1;
  if (want & CONT_WANT_DX)
    {
      st = c->base.jacobian (n, x, c->np, pm, 0, CONT_WANT_DX, dr_dx, NULL,
                             &d, c->base.params);
      d &= CONT_WANT_DX;
    }
  if (done != NULL)
    *done = d;
  return st;
}

static int
w_stability (size_t n, const double x[], size_t np, const double p[],
             const double dr_dx[], double mu_re[], double mu_im[],
             int *nunstable, void *params)
{
  iso_cont_map *c = params;
  const double *pm = iso_cont_map_p (c, p[np - 1]);
  if (pm == NULL)
    return 1;
  return flq_cont_stability (n, x, c->np, pm, dr_dx, mu_re, mu_im, nunstable,
                             &c->fctx);
}

/* A1 at (x + h t, q + h t_q).  Returns 0, or 1 outside the domain. */
static int
w_a1 (iso_cont_map *c, const double x[], double q, const double t[],
      double h, double *a1)
{
  const double *pm;
  iso_output o;
  size_t i;
  for (i = 0; i < c->n; i++)
    c->xs[i] = x[i] + h * t[i];
  pm = iso_cont_map_p (c, q + h * t[c->n]);
  if (pm == NULL || iso_model_output (c->m, c->hp, c->xs, pm, &o) != CONT_OK)
    return 1;
  *a1 = o.A1;
  return 0;
}

/* g = dA1/ds by central differences along the tangent t. */
static int
w_user (size_t n, const double x[], size_t np, const double p[],
        const double t[], double *g, void *params)
{
  iso_cont_map *c = params;
  double ap, am, h = MAP_DIFF_H;
  (void) n;
  if (w_a1 (c, x, p[np - 1], t, h, &ap) != 0
      || w_a1 (c, x, p[np - 1], t, -h, &am) != 0)
    return 1;
  *g = (ap - am) / (2.0 * h);
  return isfinite (*g) ? 0 : 1;
}

void
iso_cont_map_model (iso_cont_map *c, int stab, int peaks, cont_model *cm)
{
  memset (cm, 0, sizeof *cm);
  cm->n = c->n;
  cm->np = c->np + 1;
  cm->residual = w_residual;
  cm->jacobian = c->base.jacobian ? w_jacobian : NULL;
  cm->params = c;
  if (stab)
    {
      cm->stability = w_stability;
      cm->nmu = 2 * hb_plan_ndof (c->hp);
      cm->stab_params = c;
    }
  if (peaks)
    {
      cm->user = w_user;
      cm->user_params = c;
    }
}
