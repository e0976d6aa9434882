/* libcont/hb_plan.c -- harmonic sets and the synthesis/projection matrices.
 *
 * With samples theta_j = 2 pi j / nt and basis functions phi_b(theta) in
 * the order of hb.h (1, cos k theta, sin k theta, ...), the plan stores
 *   E[j*nb + b]  = phi_b(theta_j)            (synthesis)
 *   dE[j*nb + b] = phi_b'(theta_j)           (derivative in theta)
 *   P[b*nt + j]  = w_b phi_b(theta_j),  w = 1/nt (mean), 2/nt (cos, sin)
 * so that P E = I exactly for harmonics k < nt/2 (discrete orthogonality). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

#include "cont_internal.h"

void
hb_plan_free (hb_plan *hp)
{
  if (!hp)
    return;
  free (hp->harm);
  free (hp->E);
  free (hp->dE);
  free (hp->P);
  free (hp->theta);
  free (hp->kb);
  free (hp->kind);
  free (hp);
}

hb_plan *
hb_plan_alloc (size_t ndof, size_t nh, size_t nt, unsigned flags, int *status)
{
  hb_plan *hp;
  size_t j, b, k;
  int st = CONT_OK;

  if (ndof == 0 || nh == 0 || nh > 100000 || (flags != HB_ALL && flags != HB_ODD))
    {
      st = CONT_EINVAL;
      goto fail_early;
    }
  if (nt == 0)
    {
      nt = 16;
      while (nt < 4 * nh + 1)
        nt *= 2;
    }
  if (nt < 2 * nh + 1)
    {
      st = CONT_EINVAL;
      goto fail_early;
    }
  hp = calloc (1, sizeof *hp);
  if (!hp)
    {
      st = CONT_ENOMEM;
      goto fail_early;
    }
  hp->ndof = ndof;
  hp->nh = nh;
  hp->nt = nt;
  hp->flags = flags;
  hp->has0 = (flags == HB_ALL);
  hp->nharm = 0;
  hp->harm = malloc ((nh + 1) * sizeof *hp->harm);
  if (!hp->harm)
    goto nomem;
  for (k = (flags == HB_ALL ? 0 : 1); k <= nh; k += (flags == HB_ALL ? 1 : 2))
    hp->harm[hp->nharm++] = k;
  hp->nb = (hp->has0 ? 1 : 0) + 2 * (hp->nharm - (hp->has0 ? 1 : 0));
  hp->n = hp->nb * ndof;
  hp->E = malloc (nt * hp->nb * sizeof *hp->E);
  hp->dE = malloc (nt * hp->nb * sizeof *hp->dE);
  hp->P = malloc (nt * hp->nb * sizeof *hp->P);
  hp->theta = malloc (nt * sizeof *hp->theta);
  hp->kb = malloc (hp->nb * sizeof *hp->kb);
  hp->kind = malloc (hp->nb * sizeof *hp->kind);
  if (!hp->E || !hp->dE || !hp->P || !hp->theta || !hp->kb || !hp->kind)
    goto nomem;
  b = 0;
  if (hp->has0)
    {
      hp->kb[0] = 0;
      hp->kind[0] = HB_MEAN;
      b = 1;
    }
  for (j = (hp->has0 ? 1 : 0); j < hp->nharm; j++)
    {
      hp->kb[b] = hp->harm[j];
      hp->kind[b++] = HB_COS;
      hp->kb[b] = hp->harm[j];
      hp->kind[b++] = HB_SIN;
    }
  for (j = 0; j < nt; j++)
    {
      double th = 2.0 * M_PI * (double) j / (double) nt;
      hp->theta[j] = th;
      for (b = 0; b < hp->nb; b++)
        {
          double kk = (double) hp->kb[b];
          /* reduce (k j) mod nt before the angle for accuracy */
          double ang = 2.0 * M_PI * (double) ((hp->kb[b] * j) % nt) / (double) nt;
          double e, de, w;
          switch (hp->kind[b])
            {
            case HB_MEAN:
              e = 1.0;
              de = 0.0;
              w = 1.0 / (double) nt;
              break;
            case HB_COS:
              e = cos (ang);
              de = -kk * sin (ang);
              w = 2.0 / (double) nt;
              break;
            default:
              e = sin (ang);
              de = kk * cos (ang);
              w = 2.0 / (double) nt;
              break;
            }
          hp->E[j * hp->nb + b] = e;
          hp->dE[j * hp->nb + b] = de;
          hp->P[b * nt + j] = w * e;
        }
    }
  if (status)
    *status = CONT_OK;
  return hp;

nomem:
  hb_plan_free (hp);
  st = CONT_ENOMEM;
fail_early:
  if (status)
    *status = st;
  return NULL;
}

size_t hb_plan_size (const hb_plan *hp) { return hp ? hp->n : 0; }
size_t hb_plan_ndof (const hb_plan *hp) { return hp ? hp->ndof : 0; }
size_t hb_plan_nh (const hb_plan *hp) { return hp ? hp->nh : 0; }
size_t hb_plan_nt (const hb_plan *hp) { return hp ? hp->nt : 0; }
unsigned hb_plan_flags (const hb_plan *hp) { return hp ? hp->flags : 0u; }
size_t hb_plan_nharm (const hb_plan *hp) { return hp ? hp->nharm : 0; }

size_t
hb_plan_harmonic (const hb_plan *hp, size_t j)
{
  if (!hp || j >= hp->nharm)
    return (size_t) -1;
  return hp->harm[j];
}

size_t
hb_plan_index (const hb_plan *hp, size_t k, int kind, size_t dof)
{
  size_t b;
  if (!hp || dof >= hp->ndof || k > hp->nh)
    return (size_t) -1;
  if (k == 0)
    return (kind == HB_MEAN && hp->has0) ? dof : (size_t) -1;
  if (kind != HB_COS && kind != HB_SIN)
    return (size_t) -1;
  if (hp->flags == HB_ODD)
    {
      if (k % 2 == 0)
        return (size_t) -1;
      b = 2 * ((k - 1) / 2) + (kind == HB_SIN ? 1 : 0);
    }
  else
    b = 1 + 2 * (k - 1) + (kind == HB_SIN ? 1 : 0);
  return b * hp->ndof + dof;
}

/* q = E X and dq = dE X with X viewed as an nb x ndof row-major matrix:
 * q[j*ndof + i] = sum_b E[j, b] X[b*ndof + i]. */
int
hb_to_time (const hb_plan *hp, const double X[], double q[], double dq[])
{
  int nt, nb, nd;
  if (!hp || !X || !q)
    return CONT_EINVAL;
  nt = (int) hp->nt;
  nb = (int) hp->nb;
  nd = (int) hp->ndof;
  if (nd == 1)
    {
      cblas_dgemv (CblasRowMajor, CblasNoTrans, nt, nb, 1.0, hp->E, nb, X, 1,
                   0.0, q, 1);
      if (dq)
        cblas_dgemv (CblasRowMajor, CblasNoTrans, nt, nb, 1.0, hp->dE, nb, X,
                     1, 0.0, dq, 1);
      return CONT_OK;
    }
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nt, nd, nb, 1.0,
               hp->E, nb, X, nd, 0.0, q, nd);
  if (dq)
    cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nt, nd, nb, 1.0,
                 hp->dE, nb, X, nd, 0.0, dq, nd);
  return CONT_OK;
}

/* F = P f with f viewed as an nt x ndof matrix:
 * F[b*ndof + i] = sum_j P[b, j] f[j*ndof + i]. */
int
hb_from_time (const hb_plan *hp, const double f[], double F[])
{
  int nt, nb, nd;
  if (!hp || !f || !F)
    return CONT_EINVAL;
  nt = (int) hp->nt;
  nb = (int) hp->nb;
  nd = (int) hp->ndof;
  if (nd == 1)
    cblas_dgemv (CblasRowMajor, CblasNoTrans, nb, nt, 1.0, hp->P, nt, f, 1,
                 0.0, F, 1);
  else
    cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nb, nd, nt, 1.0,
                 hp->P, nt, f, nd, 0.0, F, nd);
  return CONT_OK;
}

int
hb_eval (const hb_plan *hp, const double X[], double theta, double q[],
         double dq[])
{
  size_t b, i, nd;
  if (!hp || !X || !q || !isfinite (theta))
    return CONT_EINVAL;
  nd = hp->ndof;
  for (i = 0; i < nd; i++)
    {
      q[i] = 0.0;
      if (dq)
        dq[i] = 0.0;
    }
  for (b = 0; b < hp->nb; b++)
    {
      double kk = (double) hp->kb[b], e, de;
      switch (hp->kind[b])
        {
        case HB_MEAN:
          e = 1.0;
          de = 0.0;
          break;
        case HB_COS:
          e = cos (kk * theta);
          de = -kk * sin (kk * theta);
          break;
        default:
          e = sin (kk * theta);
          de = kk * cos (kk * theta);
          break;
        }
      for (i = 0; i < nd; i++)
        {
          q[i] += e * X[b * nd + i];
          if (dq)
            dq[i] += de * X[b * nd + i];
        }
    }
  return CONT_OK;
}
