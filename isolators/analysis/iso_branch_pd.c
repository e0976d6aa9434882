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

/* Null vector v (n values, zero outside S[0..m-1]) of the block J_SS of
 * the n x n Jacobian J, by inverse iteration. */
static int
null_vector (size_t n, const double J[], const size_t S[], size_t m,
             double v[])
{
  double *A = malloc (m * m * sizeof *A), *x = malloc (m * sizeof *x);
  size_t *piv = malloc (m * sizeof *piv), i, j, it;
  int st = CONT_ENOMEM;
  if (A && x && piv)
    {
      for (i = 0; i < m; i++)
        for (j = 0; j < m; j++)
          A[i * m + j] = J[S[i] * n + S[j]];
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
        }
    }
  free (A);
  free (x);
  free (piv);
  return st;
}

/* Newton on the bordered system from (X, *w); X (n values) and *w updated.
 * B: (n + 1)^2 scratch, rhs: n + 1, J: n * n, R: n. */
static int
bordered_newton (iso_subharm *sh, const double v[], const double Xpd[],
                 double eps, double X[], double *w, double *B, double *rhs,
                 double *J, double *R, size_t *piv)
{
  hb_model *hm = iso_frf_hb_model (sh->f);
  size_t n = sh->n, n1 = n + 1, i, j, it;
  double tol = sh->par.cont.epsabs_r, xtol = sh->par.cont.epsrel_x;
  for (it = 0; it < PD_NEWTON; it++)
    {
      double rmax = 0.0, dmax = 0.0, xmax = 0.0, g = -eps;
      int st;
      sh->ps[0] = *w;
      st = hb_model_jacobian (hm, X, sh->ps, 0, J, rhs);
      if (st == CONT_OK)
        st = hb_model_residual (hm, X, sh->ps, R);
      if (st != CONT_OK)
        return st < 0 ? st : CONT_ENOCONV;
      for (i = 0; i < n; i++)
        {
          for (j = 0; j < n; j++)
            B[i * n1 + j] = J[i * n + j];
          B[i * n1 + n] = rhs[i];
          B[n * n1 + i] = v[i];
          g += v[i] * (X[i] - Xpd[i]);
          if (fabs (R[i]) > rmax)
            rmax = fabs (R[i]);
          if (fabs (X[i]) > xmax)
            xmax = fabs (X[i]);
        }
      B[n * n1 + n] = 0.0;
      for (i = 0; i < n; i++)
        rhs[i] = -R[i];
      rhs[n] = -g;
      if (!isfinite (rmax))
        return CONT_ENAN;
      if (iso_branch_lu (n1, B, piv) != CONT_OK)
        return CONT_ESING;
      iso_branch_lusolve (n1, B, piv, rhs);
      for (i = 0; i < n; i++)
        {
          X[i] += rhs[i];
          if (fabs (rhs[i]) > dmax)
            dmax = fabs (rhs[i]);
        }
      *w += rhs[n];
      if (!(*w > 0.0))
        return CONT_ENOCONV;
      if (rmax <= tol && dmax <= xtol * (1.0 + xmax))
        return CONT_OK;
    }
  return CONT_ENOCONV;
}

int
iso_branch_from_pd (iso_subharm *sh, const iso_frf_result *r,
                    const hb_plan *hp1, size_t ibif, iso_branch **res)
{
  static const double shares[] = { 0.05, 0.02, 0.1, 0.01, 0.2 };
  size_t n, n1, i, m = 0, k, c, ndof, idx;
  double *Xpd, *v, *X, *B, *rhs, *J, *R, Om, w = 0.0, scale = 0.0;
  size_t *S, *piv;
  int st = CONT_ENOCONV;
  if (res)
    *res = NULL;
  if (sh == NULL || r == NULL || hp1 == NULL || res == NULL || sh->N != 2
      || ibif >= r->nbif || r->bif[ibif].type != CONT_EV_PD || r->X == NULL)
    return CONT_EINVAL;
  n = sh->n;
  n1 = n + 1;
  ndof = hb_plan_ndof (sh->hp);
  idx = r->bif[ibif].index;
  Om = r->omega[idx];
  Xpd = malloc (n * sizeof *Xpd);
  v = malloc (n * sizeof *v);
  X = malloc (n * sizeof *X);
  B = malloc (n1 * n1 * sizeof *B);
  rhs = malloc (n1 * sizeof *rhs);
  J = malloc (n * n * sizeof *J);
  R = malloc (n * sizeof *R);
  S = malloc (n * sizeof *S);
  piv = malloc (n1 * sizeof *piv);
  if (!Xpd || !v || !X || !B || !rhs || !J || !R || !S || !piv)
    st = CONT_ENOMEM;
  else if ((st = iso_subharm_embed (sh, hp1, r->X + idx * r->ncoef, Xpd))
           == CONT_OK)
    {
      memcpy (sh->ps, iso_model_p (sh->m), sh->np * sizeof *sh->ps);
      sh->ps[0] = Om / 2.0;
      st = hb_model_jacobian (iso_frf_hb_model (sh->f), Xpd, sh->ps, 0, J,
                              NULL);
      for (k = 1; k <= hb_plan_nh (sh->hp); k += 2)
        for (c = HB_COS; c <= HB_SIN; c++)
          for (i = 0; i < ndof; i++)
            S[m++] = hb_plan_index (sh->hp, k, (int) c, i);
      if (st == CONT_OK)
        st = null_vector (n, J, S, m, v);
      for (i = 0; i < n; i++)
        scale += Xpd[i] * Xpd[i];
      scale = scale > 0.0 ? sqrt (scale) : 1e-3;
      for (k = 0; st == CONT_OK && k < sizeof shares / sizeof shares[0]; k++)
        {
          double eps = shares[k] * scale;
          for (i = 0; i < n; i++)
            X[i] = Xpd[i] + eps * v[i];
          w = Om / 2.0;
          if (bordered_newton (sh, v, Xpd, eps, X, &w, B, rhs, J, R, piv)
              == CONT_OK)
            break;
        }
      if (st == CONT_OK && k == sizeof shares / sizeof shares[0])
        st = CONT_ENOCONV;
    }
  if (st == CONT_OK)
    st = iso_subharm_trace (sh, X, 2.0 * w, CONT_EV_PD, r->bif[ibif].A1, res);
  if (*res != NULL)
    (*res)->from_omega = Om;
  free (Xpd);
  free (v);
  free (X);
  free (B);
  free (rhs);
  free (J);
  free (R);
  free (S);
  free (piv);
  return st;
}
