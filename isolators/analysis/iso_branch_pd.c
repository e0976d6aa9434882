/* isolators/analysis/iso_branch_pd.c -- branch switching at a period
 * doubling (iso_branch_from_pd, iso_branch.h).
 *
 * Part of isocont.  doc/methods.md, "Period-N orbits and branch
 * switching": the critical Floquet vector is the null vector of the
 * period-2 Jacobian on the odd base harmonics at the embedded PD point;
 * the first point of the period-2 branch solves the bordered system
 *     R(Xs, omega_b) = 0,   v . (Xs - Xs_PD) - eps = 0
 * in (Xs, omega_b) by Newton. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "iso_branch_internal.h"

/* Inverse iterations for the null vector. */
#define PD_INVIT 8
/* Newton iterations of the bordered start. */
#define PD_NEWTON 40

int
iso_branch_null (size_t n, const double J[], const size_t S[], size_t m,
                 double v[], double *resid)
{
  double *A = malloc (m * m * sizeof *A), *x = malloc (m * sizeof *x);
  size_t *piv = malloc (m * sizeof *piv), i, j, it;
  double amax = 0.0, rr = 0.0;
  int st = CONT_ENOMEM;
  if (A && x && piv)
    {
      for (i = 0; i < m; i++)
        for (j = 0; j < m; j++)
          {
            A[i * m + j] = J[S[i] * n + S[j]];
            amax = fmax (amax, fabs (A[i * m + j]));
          }
      st = iso_branch_lu (m, A, piv);
      for (i = 0; i < m; i++)
        x[i] = 1.0 + 0.1 * (double) (i % 7);
      for (it = 0; it < PD_INVIT && st == CONT_OK; it++)
        {
          double nrm = 0.0;
          iso_branch_lusolve (m, A, piv, x);
          for (i = 0; i < m; i++)
            nrm += x[i] * x[i];
          nrm = sqrt (nrm);
          if (!(nrm > 0.0) || !isfinite (nrm))
            st = CONT_ENAN;
          else
            for (i = 0; i < m; i++)
              x[i] /= nrm;
        }
      if (st == CONT_OK)
        {
          memset (v, 0, n * sizeof *v);
          for (i = 0; i < m; i++)
            v[S[i]] = x[i];
          for (i = 0; i < m; i++)
            {
              double s = 0.0;
              for (j = 0; j < m; j++)
                s += J[S[i] * n + S[j]] * x[j];
              rr += s * s;
            }
        }
    }
  if (resid)
    *resid = amax > 0.0 ? sqrt (rr) / amax : HUGE_VAL;
  free (A);
  free (x);
  free (piv);
  return st;
}

/* One Newton step of the bordered system into B (n1 x n1) and rhs. */
static int
bordered_step (iso_subharm *sh, const double v[], const double z0[],
               double eps, const double X[], double w, double *B,
               double *rhs, double *J, double *R, double *rmax)
{
  hb_model *hm = iso_frf_hb_model (sh->f);
  size_t n = sh->n, n1 = n + 1, i, j;
  double g = v[n] * (w - z0[n]) - eps;
  int st;
  sh->ps[0] = w;
  st = hb_model_jacobian (hm, X, sh->ps, 0, J, rhs);
  if (st == CONT_OK)
    st = hb_model_residual (hm, X, sh->ps, R);
  if (st != CONT_OK)
    return st < 0 ? st : CONT_ENOCONV;
  *rmax = 0.0;
  for (i = 0; i < n; i++)
    {
      for (j = 0; j < n; j++)
        B[i * n1 + j] = J[i * n + j];
      B[i * n1 + n] = rhs[i];
      B[n * n1 + i] = v[i];
      g += v[i] * (X[i] - z0[i]);
      *rmax = fmax (*rmax, fabs (R[i]));
    }
  B[n * n1 + n] = v[n];
  for (i = 0; i < n; i++)
    rhs[i] = -R[i];
  rhs[n] = -g;
  return isfinite (*rmax) ? CONT_OK : CONT_ENAN;
}

int
iso_branch_bordered (iso_subharm *sh, const double v[], const double z0[],
                     double eps, double X[], double *w)
{
  size_t n = sh->n, n1 = n + 1, i, it;
  double tol = sh->par.cont.epsabs_r, xtol = sh->par.cont.epsrel_x;
  double *B = malloc (n1 * n1 * sizeof *B), *rhs = malloc (n1 * sizeof *rhs);
  double *J = malloc (n * n * sizeof *J), *R = malloc (n * sizeof *R);
  size_t *piv = malloc (n1 * sizeof *piv);
  int st = (B && rhs && J && R && piv) ? CONT_ENOCONV : CONT_ENOMEM;
  for (it = 0; st == CONT_ENOCONV && it < PD_NEWTON; it++)
    {
      double rmax, dmax = 0.0, xmax = 0.0;
      int s1 = bordered_step (sh, v, z0, eps, X, *w, B, rhs, J, R, &rmax);
      if (s1 != CONT_OK)
        st = s1;
      else if (iso_branch_lu (n1, B, piv) != CONT_OK)
        st = CONT_ESING;
      else
        {
          iso_branch_lusolve (n1, B, piv, rhs);
          for (i = 0; i < n; i++)
            {
              X[i] += rhs[i];
              dmax = fmax (dmax, fabs (rhs[i]));
              xmax = fmax (xmax, fabs (X[i]));
            }
          *w += rhs[n];
          if (!(*w > 0.0))
            st = CONT_EINVAL;
          else if (rmax <= tol && dmax <= xtol * (1.0 + xmax))
            st = CONT_OK;
        }
    }
  free (B);
  free (rhs);
  free (J);
  free (R);
  free (piv);
  return st == CONT_EINVAL ? CONT_ENOCONV : st;
}

int
iso_branch_from_pd (iso_subharm *sh, const iso_frf_result *r,
                    const hb_plan *hp1, size_t ibif, iso_branch **res)
{
  size_t n, i, m = 0, k, c, ndof, idx;
  double *z0, *v, *J, *X, Om, w = 0.0, resid;
  size_t *S;
  int st;
  if (res)
    *res = NULL;
  if (sh == NULL || r == NULL || hp1 == NULL || res == NULL || sh->N != 2
      || ibif >= r->nbif || r->bif[ibif].type != CONT_EV_PD || r->X == NULL)
    return CONT_EINVAL;
  n = sh->n;
  ndof = hb_plan_ndof (sh->hp);
  idx = r->bif[ibif].index;
  Om = r->omega[idx];
  z0 = calloc (n + 1, sizeof *z0);
  v = calloc (n + 1, sizeof *v);
  X = malloc (n * sizeof *X);
  J = malloc (n * n * sizeof *J);
  S = malloc (n * sizeof *S);
  if (!z0 || !v || !X || !J || !S)
    st = CONT_ENOMEM;
  else if ((st = iso_subharm_embed (sh, hp1, r->X + idx * r->ncoef, z0))
           == CONT_OK)
    {
      z0[n] = Om / 2.0;
      memcpy (sh->ps, iso_model_p (sh->m), sh->np * sizeof *sh->ps);
      sh->ps[0] = z0[n];
      st = hb_model_jacobian (iso_frf_hb_model (sh->f), z0, sh->ps, 0, J,
                              NULL);
      /* the odd base harmonics: the critical block of a period doubling */
      for (k = 1; k <= hb_plan_nh (sh->hp); k += 2)
        for (c = HB_COS; c <= HB_SIN; c++)
          for (i = 0; i < ndof; i++)
            S[m++] = hb_plan_index (sh->hp, k, (int) c, i);
      if (st == CONT_OK)
        st = iso_branch_null (n, J, S, m, v, &resid);
      if (st == CONT_OK)
        st = iso_branch_start (sh, v, z0, X, &w);
    }
  if (st == CONT_OK)
    st = iso_subharm_trace (sh, X, 2.0 * w, CONT_EV_PD, r->bif[ibif].A1, res);
  if (*res != NULL)
    (*res)->from_omega = Om;
  free (z0);
  free (v);
  free (X);
  free (J);
  free (S);
  return st;
}

int
iso_branch_start (iso_subharm *sh, const double v[], const double z0[],
                  double X[], double *w)
{
  static const double shares[] = { 0.05, 0.02, 0.1, 0.01, 0.2 };
  size_t i, k, n = sh->n;
  double scale = 0.0;
  for (i = 0; i < n; i++)
    scale += z0[i] * z0[i];
  scale = scale > 0.0 ? sqrt (scale) : 1e-3;
  for (k = 0; k < sizeof shares / sizeof shares[0]; k++)
    {
      double eps = shares[k] * scale;
      for (i = 0; i < n; i++)
        X[i] = z0[i] + eps * v[i];
      *w = z0[n] + eps * v[n];
      if (iso_branch_bordered (sh, v, z0, eps, X, w) == CONT_OK)
        return CONT_OK;
    }
  return CONT_ENOCONV;
}
