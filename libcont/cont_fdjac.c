/* libcont/cont_fdjac.c -- finite-difference Jacobians and the Jacobian check.
 *
 * Forward differences dR/dx_j ~ (R(x + h_j e_j) - R(x)) / h_j with
 * h_j = h (1 + |x_j|); central differences for dR/dp[ip]. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont_internal.h"

/* r0 = R(x, p) with v[k] + h, r1 with v[k] - h, where v is x or p (a
 * writable copy); v[k] restored.  Returns as cont_call_residual. */
static int
central_pair (const cont_model *m, const double x[], const double p[],
              double v[], size_t k, double h, double r0[], double r1[])
{
  double v0 = v[k];
  int st;
  v[k] = v0 + h;
  st = cont_call_residual (m, x, p, r0);
  if (st == 0)
    {
      v[k] = v0 - h;
      st = cont_call_residual (m, x, p, r1);
    }
  v[k] = v0;
  return st;
}

int
cont_fdjac (const cont_model *m, const double x[], const double p[],
            size_t ip, double h, double dr_dx[], double dr_dp[],
            double work[])
{
  size_t n, i, j;
  double *r0, *r1, *xt, *pt;
  int st;

  if (!m || !m->residual || !x || !p || !work || !(h > 0.0)
      || (dr_dp && ip >= m->np))
    return CONT_EINVAL;
  n = m->n;
  r0 = work;
  r1 = work + n;
  xt = work + 2 * n;
  pt = work + 3 * n;
  if (dr_dx)
    {
      st = cont_call_residual (m, x, p, r0);
      if (st)
        return st;
      memcpy (xt, x, n * sizeof (double));
      for (j = 0; j < n; j++)
        {
          double hj = h * (1.0 + fabs (x[j]));
          xt[j] = x[j] + hj;
          st = cont_call_residual (m, xt, p, r1);
          xt[j] = x[j];
          if (st)
            return st;
          for (i = 0; i < n; i++)
            dr_dx[i * n + j] = (r1[i] - r0[i]) / hj;
        }
    }
  if (dr_dp)
    {
      double hp = sqrt (h) * 3e-3 * (1.0 + fabs (p[ip]));
      memcpy (pt, p, m->np * sizeof (double));
      st = central_pair (m, x, pt, pt, ip, hp, r0, r1);
      if (st)
        return st;
      for (i = 0; i < n; i++)
        dr_dp[i] = (r0[i] - r1[i]) / (2.0 * hp);
    }
  return CONT_OK;
}

int
cont_check_jacobian (const cont_model *m, const double x[], const double p[],
                     size_t ip, double *maxerr)
{
  size_t n, i, j;
  double *Ja, *Jf, *r0, *r1, *xt;
  double err = 0.0;
  int st = CONT_OK;
  unsigned done = 0;

  if (!m || !m->residual || !x || !p || !maxerr || ip >= m->np)
    return CONT_EINVAL;
  if (!m->jacobian)
    return CONT_ENOTSUP;
  n = m->n;
  Ja = malloc (n * n * sizeof (double));
  Jf = malloc (n * n * sizeof (double));
  r0 = malloc (n * sizeof (double));
  r1 = malloc (n * sizeof (double));
  xt = malloc (n * sizeof (double));
  if (!Ja || !Jf || !r0 || !r1 || !xt)
    {
      st = CONT_ENOMEM;
      goto out;
    }
  st = m->jacobian (n, x, m->np, p, ip, CONT_WANT_DX, Ja, NULL, &done,
                    m->params);
  if (st)
    {
      st = st < 0 ? CONT_EMODEL : st;
      goto out;
    }
  /* central differences, h ~ eps^(1/3) */
  memcpy (xt, x, n * sizeof (double));
  for (j = 0; j < n; j++)
    {
      double hj = 6e-6 * (1.0 + fabs (x[j]));
      st = central_pair (m, xt, p, xt, j, hj, r0, r1);
      if (st)
        goto out;
      for (i = 0; i < n; i++)
        Jf[i * n + j] = (r0[i] - r1[i]) / (2.0 * hj);
    }
  for (i = 0; i < n * n; i++)
    {
      double e = fabs (Ja[i] - Jf[i]) / (1.0 + fabs (Jf[i]));
      if (!(e <= err))
        err = e;
    }
  *maxerr = err;
out:
  free (Ja);
  free (Jf);
  free (r0);
  free (r1);
  free (xt);
  return st;
}
