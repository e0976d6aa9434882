/* isolators/analysis/iso_branch_model.c -- the period-N model: the same
 * equations of motion on the base frequency Omega / N (iso_branch.h,
 * doc/methods.md "Period-N orbits and branch switching").
 *
 * Part of isocont.  The period-N type copies the model's parameter table
 * and delegates its resolve; its callbacks call the model's with p[0] =
 * N omega_b = Omega, the force at the phases theta = N theta_b, and the
 * excitation harmonic k moved to base harmonic N k. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "iso_branch_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The period-N model's data: this header, then m's data at sh->off. */
typedef struct
{
  iso_subharm *sh;
  hb_system osys; /* the model's system (its params: the data below) */
} sub_data;

static double *
buf_get (sh_buf *b, size_t n)
{
  if (n > b->cap)
    {
      double *v = realloc (b->v, n * sizeof *v);
      if (v == NULL)
        return NULL;
      b->v = v;
      b->cap = n;
    }
  return b->v;
}

/* p of the model's callbacks: p[0] = N omega_b = Omega. */
static const double *
sub_p (const sub_data *d, size_t np, const double p[])
{
  iso_subharm *sh = d->sh;
  if (np != sh->np)
    return NULL;
  memcpy (sh->pv, p, np * sizeof *p);
  sh->pv[0] = (double) sh->N * p[0];
  return sh->pv;
}

static int
sub_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
         double K[], void *params)
{
  sub_data *d = params;
  const double *q = sub_p (d, np, p);
  if (q == NULL)
    return CONT_EINVAL;
  return d->osys.mck (ndof, np, q, M, C, K, d->osys.params);
}

static int
sub_force (size_t ndof, size_t nt, const double theta[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double df_dq[], double df_dqd[], void *params)
{
  sub_data *d = params;
  const double *pp = sub_p (d, np, p);
  double *th = buf_get (&d->sh->th, nt > 0 ? nt : 1);
  size_t j;
  if (pp == NULL || th == NULL)
    return pp == NULL ? CONT_EINVAL : CONT_ENOMEM;
  for (j = 0; j < nt; j++)
    th[j] = fmod ((double) d->sh->N * theta[j], 2.0 * M_PI);
  return d->osys.force (ndof, nt, th, q, qd, np, pp, f, df_dq, df_dqd,
                        d->osys.params);
}

/* The model's excitation on the same plan at Omega, its harmonic k moved
 * to base harmonic N k (harmonics N k > nh dropped). */
static int
sub_excite (const hb_plan *hp, double omega, size_t np, const double p[],
            double Fex[], void *params)
{
  sub_data *d = params;
  iso_subharm *sh = d->sh;
  const double *pp = sub_p (d, np, p);
  size_t n = hb_plan_size (hp), ndof = hb_plan_ndof (hp), nh = hb_plan_nh (hp);
  size_t k, i;
  double *F = buf_get (&sh->fx, n);
  int st;
  if (pp == NULL || F == NULL)
    return pp == NULL ? CONT_EINVAL : CONT_ENOMEM;
  memset (F, 0, n * sizeof *F);
  st = d->osys.excite (hp, (double) sh->N * omega, np, pp, F, d->osys.params);
  if (st != 0)
    return st;
  for (i = 0; i < ndof; i++)
    {
      size_t i0 = hb_plan_index (hp, 0, HB_MEAN, i);
      if (i0 != (size_t) -1)
        Fex[i0] = F[i0];
      for (k = 1; k * sh->N <= nh; k++)
        {
          Fex[hb_plan_index (hp, k * sh->N, HB_COS, i)]
              = F[hb_plan_index (hp, k, HB_COS, i)];
          Fex[hb_plan_index (hp, k * sh->N, HB_SIN, i)]
              = F[hb_plan_index (hp, k, HB_SIN, i)];
        }
    }
  return CONT_OK;
}

void
iso_subharm_periodic_part (const iso_subharm *sh, const double Xs[],
                           double X1[])
{
  const hb_plan *hp = sh->hp;
  size_t n = hb_plan_size (hp), ndof = hb_plan_ndof (hp), nh = hb_plan_nh (hp);
  size_t k, i;
  memset (X1, 0, n * sizeof *X1);
  for (i = 0; i < ndof; i++)
    {
      size_t i0 = hb_plan_index (hp, 0, HB_MEAN, i);
      if (i0 != (size_t) -1)
        X1[i0] = Xs[i0];
      for (k = 1; k * sh->N <= nh; k++)
        {
          X1[hb_plan_index (hp, k, HB_COS, i)]
              = Xs[hb_plan_index (hp, k * sh->N, HB_COS, i)];
          X1[hb_plan_index (hp, k, HB_SIN, i)]
              = Xs[hb_plan_index (hp, k * sh->N, HB_SIN, i)];
        }
    }
}

/* Output: the model's output of the T-periodic part (A1 is the component
 * at Omega; xmax then of that part only). */
static int
sub_output (const hb_plan *hp, const double X[], const double p[],
            const void *data, iso_output *out)
{
  const sub_data *d = data;
  iso_subharm *sh = d->sh;
  const iso_model_type *T = iso_model_type_of (sh->m);
  const double *pp = sub_p (d, sh->np, p);
  double *X1 = buf_get (&sh->xo, hb_plan_size (hp));
  if (pp == NULL || X1 == NULL || hp != sh->hp || T->output == NULL)
    return CONT_EINVAL;
  iso_subharm_periodic_part (sh, X, X1);
  return T->output (hp, X1, pp, (const char *) data + sh->off, out);
}

static int
sub_resolve (const iso_model_type *T, size_t nset, const char *const names[],
             const double values[], double g[], double opt[], char *err,
             char *warn, size_t errlen)
{
  const iso_subharm *sh = T->type_data;
  return iso_model_type_resolve (iso_model_type_of (sh->m), nset, names,
                                 values, g, opt, err, warn, errlen);
}

static int
sub_system (const iso_model_type *T, const double g[], const double opt[],
            void *data, hb_system *sys)
{
  sub_data *d = data;
  int st;
  d->sh = (iso_subharm *) T->type_data;
  memset (&d->osys, 0, sizeof d->osys);
  st = iso_model_type_system (iso_model_type_of (d->sh->m), g, opt,
                              (char *) data + d->sh->off, &d->osys);
  if (st != CONT_OK)
    return st;
  if (d->osys.fdres != NULL || d->osys.hill_d1 != NULL)
    return CONT_ENOTSUP;
  *sys = d->osys;
  sys->mck = sub_mck;
  sys->force = d->osys.force ? sub_force : NULL;
  sys->excite = d->osys.excite ? sub_excite : NULL;
  sys->params = d;
  return CONT_OK;
}

int
iso_subharm_build_model (iso_subharm *sh)
{
  const iso_model_type *T0 = iso_model_type_of (sh->m);
  const char *const *names;
  const double *values;
  size_t nset, i;
  int st;
  sh->off = (sizeof (sub_data) + 15) / 16 * 16;
  sh->T = *T0;
  snprintf (sh->name, sizeof sh->name, "%s (period %zu)", T0->name, sh->N);
  sh->T.name = sh->name;
  sh->T.npresets = 0;
  sh->T.presets = NULL;
  sh->T.default_flags = HB_ALL;
  sh->T.default_nt_min = T0->default_nt_min * sh->N;
  sh->T.resolve = NULL;
  sh->T.resolve_t = sub_resolve;
  sh->T.system = NULL;
  sh->T.system_t = sub_system;
  sh->T.data_size = sh->off + T0->data_size;
  sh->T.output = sub_output;
  sh->T.integrate = NULL;
  sh->T.nstate = 0;
  sh->T.omega0 = NULL;
  sh->T.type_data = sh;
  sh->T.flags_t = NULL;
  sh->ms = iso_model_alloc (&sh->T);
  if (sh->ms == NULL)
    return CONT_ENOMEM;
  nset = iso_model_settings (sh->m, &names, &values);
  for (i = 0; i < nset; i++)
    if ((st = iso_model_set (sh->ms, names[i], values[i])) != CONT_OK)
      return st;
  return iso_model_build (sh->ms);
}
