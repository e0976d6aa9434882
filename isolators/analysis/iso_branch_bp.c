/* isolators/analysis/iso_branch_bp.c -- branch switching at a branch
 * point (iso_branch_from_bp, iso_branch.h).
 *
 * Part of isocont.  doc/methods.md, "Period-N orbits and branch
 * switching": on a branch of the odd harmonic set the symmetry-breaking
 * direction is the null vector of the Jacobian block on the even
 * harmonics (with the mean) at the embedded point; on a branch of all
 * harmonics it is the null vector of the augmented Jacobian
 * [R_X, R_Omega] orthogonal to the branch's tangent t, found by inverse
 * iteration on [[R_X, R_Omega], [t^T]]. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "iso_branch_internal.h"

/* The tangent (n + 1 values, unit) of the primary trace at point idx, by
 * the difference of its neighbours (embedded on the base plan). */
static int
primary_tangent (iso_subharm *sh, const iso_frf_result *r,
                 const hb_plan *hp1, size_t idx, double t[])
{
  size_t n = sh->n, i, a = idx > 0 ? idx - 1 : idx;
  size_t b = idx + 1 < r->npoints ? idx + 1 : idx;
  double nrm = 0.0;
  if (a == b)
    return CONT_EINVAL;
  iso_subharm_embed (sh, hp1, r->X + a * r->ncoef, sh->xa);
  iso_subharm_embed (sh, hp1, r->X + b * r->ncoef, t);
  for (i = 0; i < n; i++)
    t[i] -= sh->xa[i];
  t[n] = r->omega[b] - r->omega[a];
  for (i = 0; i <= n; i++)
    nrm += t[i] * t[i];
  if (!(nrm > 0.0))
    return CONT_EINVAL;
  for (i = 0; i <= n; i++)
    t[i] /= sqrt (nrm);
  return CONT_OK;
}

/* The bifurcating direction v (n + 1 values) at z0 of a primary branch on
 * all harmonics: the null vector of [[J, dR/dOmega], [t^T]]. */
static int
augmented_direction (iso_subharm *sh, const double J[], const double dRdw[],
                     const double t[], double v[], double *resid)
{
  size_t n = sh->n, n1 = n + 1, i, j;
  double *A = malloc (n1 * n1 * sizeof *A);
  size_t *S = malloc (n1 * sizeof *S);
  int st = CONT_ENOMEM;
  if (A && S)
    {
      for (i = 0; i < n; i++)
        {
          for (j = 0; j < n; j++)
            A[i * n1 + j] = J[i * n + j];
          A[i * n1 + n] = dRdw[i];
        }
      for (j = 0; j <= n; j++)
        {
          A[n * n1 + j] = t[j];
          S[j] = j;
        }
      st = iso_branch_null (n1, A, S, n1, v, resid);
    }
  free (A);
  free (S);
  return st;
}

/* A symmetric system traced on all harmonics: 1 when v (n + 1 values)
 * lies (to 1 %) on the coefficients where the primary orbit z0 is zero,
 * which mask then marks (the symmetry-breaking harmonics); else 0. */
static int
zero_support (size_t n, const double z0[], const double v[],
              unsigned char mask[])
{
  size_t i;
  double xmax = 0.0, on = 0.0, all = 0.0;
  for (i = 0; i < n; i++)
    xmax = fmax (xmax, fabs (z0[i]));
  for (i = 0; i < n; i++)
    {
      mask[i] = (unsigned char) (fabs (z0[i]) <= 1e-10 * xmax);
      all += v[i] * v[i];
      if (mask[i])
        on += v[i] * v[i];
    }
  all += v[n] * v[n];
  return all > 0.0 && on >= 0.99 * all;
}

int
iso_branch_from_bp (iso_subharm *sh, const iso_frf_result *r,
                    const hb_plan *hp1, size_t ibif, iso_branch **res)
{
  size_t n, i, m = 0, ndof, idx, k;
  double *z0, *v, *t, *J, *dR, *X, w = 0.0, resid = HUGE_VAL;
  size_t *S;
  unsigned char *mask;
  int st, sym = 0;
  if (res)
    *res = NULL;
  if (sh == NULL || r == NULL || hp1 == NULL || res == NULL || sh->N != 1
      || ibif >= r->nbif || r->X == NULL)
    return CONT_EINVAL;
  n = sh->n;
  ndof = hb_plan_ndof (sh->hp);
  idx = r->bif[ibif].index;
  z0 = calloc (n + 1, sizeof *z0);
  v = calloc (n + 1, sizeof *v);
  t = calloc (n + 1, sizeof *t);
  X = malloc (n * sizeof *X);
  J = malloc (n * n * sizeof *J);
  dR = malloc (n * sizeof *dR);
  S = malloc (n * sizeof *S);
  mask = calloc (n, 1);
  if (!z0 || !v || !t || !X || !J || !dR || !S || !mask)
    st = CONT_ENOMEM;
  else if ((st = iso_subharm_embed (sh, hp1, r->X + idx * r->ncoef, z0))
           == CONT_OK)
    {
      z0[n] = r->omega[idx];
      memcpy (sh->ps, iso_model_p (sh->m), sh->np * sizeof *sh->ps);
      sh->ps[0] = z0[n];
      st = hb_model_jacobian (iso_frf_hb_model (sh->f), z0, sh->ps, 0, J, dR);
      if (st == CONT_OK && hb_plan_flags (hp1) == HB_ODD)
        {
          /* the symmetry-breaking direction: the even harmonics */
          for (i = 0; i < n; i++)
            {
              int even = 1;
              for (k = 1; k <= hb_plan_nh (sh->hp); k += 2)
                if (i == hb_plan_index (sh->hp, k, HB_COS, i % ndof)
                    || i == hb_plan_index (sh->hp, k, HB_SIN, i % ndof))
                  even = 0;
              mask[i] = (unsigned char) even;
              if (even)
                S[m++] = i;
            }
          st = iso_branch_null (n, J, S, m, v, &resid);
          sym = 1;
        }
      else if (st == CONT_OK)
        {
          st = primary_tangent (sh, r, hp1, idx, t);
          if (st == CONT_OK)
            st = augmented_direction (sh, J, dR, t, v, &resid);
          if (st == CONT_OK)
            sym = zero_support (n, z0, v, mask);
        }
      if (st == CONT_OK && !(resid < ISO_BRANCH_BP_TOL))
        st = CONT_ENOTSUP; /* no singular direction there: no branch point */
      if (st == CONT_OK)
        st = iso_branch_start (sh, v, z0, X, &w);
    }
  if (st == CONT_OK)
    {
      /* symmetric: the branch ends where its even part vanishes (or it
       * turns into its mirror image); else by the projection on v */
      sh->mask = sym ? mask : NULL;
      st = iso_subharm_trace_dir (sh, X, w, r->bif[ibif].type,
                                  r->bif[ibif].A1, sym ? NULL : v, z0, res);
      sh->mask = NULL;
    }
  if (*res != NULL)
    {
      (*res)->kind = ISO_BRANCH_BP;
      (*res)->from_omega = z0[n];
    }
  free (z0);
  free (v);
  free (t);
  free (X);
  free (J);
  free (dR);
  free (S);
  free (mask);
  return st;
}
