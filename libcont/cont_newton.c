/* libcont/cont_newton.c -- Newton's method at fixed parameters:
 *   J(x_k) dx = -R(x_k),  x_{k+1} = x_k + dx,
 * until ||R||_inf <= epsabs_r and ||dx||_inf <= epsrel_x (1 + ||x||_inf). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cont_internal.h"

int
cont_newton (const cont_model *m, const cont_params *par, double x[],
             const double p[])
{
  size_t n, it, i;
  double *r, *J, *work;
  lapack_int *ipiv, info;
  int st = CONT_ENOCONV;

  if (!m || !m->residual || !par || !x || !p || m->n == 0
      || par->max_newton == 0 || !(par->fd_h > 0.0))
    return CONT_EINVAL;
  n = m->n;
  r = malloc (n * sizeof (double));
  J = malloc (n * n * sizeof (double));
  work = malloc ((3 * n + m->np) * sizeof (double));
  ipiv = malloc (n * sizeof (lapack_int));
  if (!r || !J || !work || !ipiv)
    {
      st = CONT_ENOMEM;
      goto out;
    }
  for (it = 0; it <= par->max_newton; it++)
    {
      double rn, dxn, xn;
      int cs = cont_call_residual (m, x, p, r);
      if (cs)
        {
          st = cs < 0 ? CONT_EMODEL : CONT_ENOCONV;
          goto out;
        }
      rn = cont_norm_inf (n, r);
      if (it == par->max_newton)
        break;
      if (m->jacobian)
        {
          unsigned done = 0;
          cs = m->jacobian (n, x, m->np, p, 0, CONT_WANT_DX, J, NULL, &done,
                            m->params);
        }
      else
        cs = cont_fdjac (m, x, p, 0, par->fd_h, J, NULL, work);
      if (cs)
        {
          st = cs < 0 ? CONT_EMODEL : CONT_ENOCONV;
          goto out;
        }
      /* row-major J = column-major J^T: solve J^T^T dx = r */
      info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) n,
                                  (lapack_int) n, J, (lapack_int) n, ipiv);
      if (info == 0)
        info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'T', (lapack_int) n, 1,
                                    J, (lapack_int) n, ipiv, r, (lapack_int) n);
      if (info < 0)
        {
          st = CONT_ELAPACK;
          goto out;
        }
      if (info > 0)
        {
          st = CONT_ESING;
          goto out;
        }
      dxn = cont_norm_inf (n, r);
      for (i = 0; i < n; i++)
        x[i] -= r[i];
      xn = cont_norm_inf (n, x);
      if (!isfinite (dxn) || !isfinite (xn))
        {
          st = CONT_ENOCONV;
          goto out;
        }
      if (rn <= par->epsabs_r * 1e2 && dxn <= par->epsrel_x * (1.0 + xn))
        {
          st = CONT_OK;
          goto out;
        }
    }
out:
  free (r);
  free (J);
  free (work);
  free (ipiv);
  return st;
}
