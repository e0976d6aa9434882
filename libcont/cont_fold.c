/* libcont/cont_fold.c -- the extended system for continuing folds in two
 * parameters (equations in cont.h):
 *     G(z; p) = [ R(x, p~);  R_x(x, p~) v;  c . v - 1 ],  z = (x, v, mu),
 * p~ = p with p~[ip_free] = mu. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cont_internal.h"

struct cont_fold
{
  cont_model base;
  size_t ip_free, n;
  double *c;    /* n: normalisation vector                */
  double *pt;   /* np: parameter temp                     */
  double *J;    /* n*n                                    */
  double *work; /* 3n + np FD scratch                     */
  lapack_int *ipiv;
};

void
cont_fold_free (cont_fold *f)
{
  if (!f)
    return;
  free (f->c);
  free (f->pt);
  free (f->J);
  free (f->work);
  free (f->ipiv);
  free (f);
}

cont_fold *
cont_fold_alloc (const cont_model *base, size_t ip_free, int *status)
{
  cont_fold *f;
  size_t n;
  if (!base || !base->residual || base->n == 0 || ip_free >= base->np)
    {
      if (status)
        *status = CONT_EINVAL;
      return NULL;
    }
  f = calloc (1, sizeof *f);
  if (!f)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  n = base->n;
  f->base = *base;
  f->ip_free = ip_free;
  f->n = n;
  f->c = calloc (n, sizeof (double));
  f->pt = calloc (base->np, sizeof (double));
  f->J = calloc (n * n, sizeof (double));
  f->work = calloc (3 * n + base->np, sizeof (double));
  f->ipiv = calloc (n, sizeof (lapack_int));
  if (!f->c || !f->pt || !f->J || !f->work || !f->ipiv)
    {
      cont_fold_free (f);
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  f->c[0] = 1.0;
  if (status)
    *status = CONT_OK;
  return f;
}

/* R_x of the base at (x, p) into f->J. */
static int
base_jac (cont_fold *f, const double x[], const double p[])
{
  if (f->base.jacobian)
    {
      unsigned done = 0;
      int st = f->base.jacobian (f->n, x, f->base.np, p, 0, CONT_WANT_DX,
                                 f->J, NULL, &done, f->base.params);
      if (st || (done & CONT_WANT_DX))
        return st;
    }
  return cont_fdjac (&f->base, x, p, 0, 1e-7, f->J, NULL, f->work);
}

static int
fold_residual (size_t N, const double z[], size_t np, const double p[],
               double r[], void *params)
{
  cont_fold *f = params;
  size_t n = f->n, i, j;
  const double *x = z, *v = z + n;
  int st;
  if (N != 2 * n + 1 || np != f->base.np)
    return -1;
  memcpy (f->pt, p, np * sizeof (double));
  f->pt[f->ip_free] = z[2 * n];
  st = f->base.residual (n, x, np, f->pt, r, f->base.params);
  if (st)
    return st;
  st = base_jac (f, x, f->pt);
  if (st)
    return st;
  for (i = 0; i < n; i++)
    {
      double acc = 0.0;
      for (j = 0; j < n; j++)
        acc += f->J[i * n + j] * v[j];
      r[n + i] = acc;
    }
  {
    double acc = -1.0;
    for (j = 0; j < n; j++)
      acc += f->c[j] * v[j];
    r[2 * n] = acc;
  }
  return 0;
}

int
cont_fold_model (cont_fold *f, cont_model *m)
{
  if (!f || !m)
    return CONT_EINVAL;
  memset (m, 0, sizeof *m);
  m->n = 2 * f->n + 1;
  m->np = f->base.np;
  m->residual = fold_residual;
  m->pnames = f->base.pnames;
  m->params = f;
  return CONT_OK;
}

int
cont_fold_start (cont_fold *f, const double x[], const double p[], double z[])
{
  size_t n, i, j, it;
  double nv;
  lapack_int info;
  int st;
  if (!f || !x || !p || !z)
    return CONT_EINVAL;
  n = f->n;
  st = base_jac (f, x, p);
  if (st)
    return st < 0 ? CONT_EMODEL : CONT_ENOCONV;
  /* inverse iteration on R_x (nearly singular at a fold): shift by a tiny
   * multiple of the norm so that dgetrf succeeds even if exactly singular */
  {
    double nrm = 0.0, shift;
    for (i = 0; i < n * n; i++)
      nrm = fmax (nrm, fabs (f->J[i]));
    shift = 1e-13 * (1.0 + nrm);
    for (i = 0; i < n; i++)
      f->J[i * n + i] += shift;
  }
  info = LAPACKE_dgetrf (LAPACK_ROW_MAJOR, (lapack_int) n, (lapack_int) n,
                         f->J, (lapack_int) n, f->ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  for (j = 0; j < n; j++)
    z[n + j] = 1.0 / sqrt ((double) n) * (1.0 + 0.1 * (double) j);
  for (it = 0; it < 4; it++)
    {
      if (info > 0)
        break; /* exactly singular factor: keep the last vector */
      info = LAPACKE_dgetrs (LAPACK_ROW_MAJOR, 'N', (lapack_int) n, 1, f->J,
                             (lapack_int) n, f->ipiv, z + n, 1);
      if (info < 0)
        return CONT_ELAPACK;
      nv = 0.0;
      for (j = 0; j < n; j++)
        nv += z[n + j] * z[n + j];
      nv = sqrt (nv);
      if (!(nv > 0.0) || !isfinite (nv))
        return CONT_ESING;
      for (j = 0; j < n; j++)
        z[n + j] /= nv;
    }
  for (j = 0; j < n; j++)
    f->c[j] = z[n + j];
  memcpy (z, x, n * sizeof (double));
  z[2 * n] = p[f->ip_free];
  return CONT_OK;
}
