/* libcont/hb_model.c -- the harmonic-balance residual, its Jacobian and the
 * Hill matrices (equations in hb.h and flq.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

#include "cont_internal.h"

/* relative step for finite differences inside the HB layer */
#define HB_FD_H 1e-7
#define HB_FD_HP 1e-6

static void
scratch_free (hb_scratch *s)
{
  free (s->q);
  free (s->dq);
  free (s->qd);
  free (s->f);
  free (s->dfq);
  free (s->dfv);
  free (s->G);
  free (s->F);
  free (s->Ffd);
  free (s->Jfd);
  free (s->Fex);
  free (s->r0);
  free (s->r1);
  free (s->Xt);
  free (s->tsave);
  memset (s, 0, sizeof *s);
}

static int
scratch_alloc (hb_scratch *s, const hb_plan *hp, const hb_system *sys)
{
  size_t nt = hp->nt, nd = hp->ndof, n = hp->n, nder;
  memset (s, 0, sizeof *s);
  s->hp = hp;
  nder = (sys->force_jac == HB_JAC_DENSE) ? (nt * nd) * (nt * nd)
                                          : nt * nd * nd;
  s->q = malloc (nt * nd * sizeof (double));
  s->dq = malloc (nt * nd * sizeof (double));
  s->qd = malloc (nt * nd * sizeof (double));
  s->f = malloc (nt * nd * sizeof (double));
  s->dfq = calloc (nder, sizeof (double));
  s->dfv = calloc (nder, sizeof (double));
  if (sys->force_jac == HB_JAC_DENSE)
    s->G = malloc (nt * nd * n * sizeof (double));
  else
    s->G = malloc ((nt * hp->nb + hp->nb * hp->nb) * sizeof (double));
  s->F = malloc (n * sizeof (double));
  s->Ffd = malloc (n * sizeof (double));
  s->Jfd = malloc (n * n * sizeof (double));
  s->Fex = malloc (n * sizeof (double));
  s->r0 = malloc (n * sizeof (double));
  s->r1 = malloc (n * sizeof (double));
  s->Xt = malloc (n * sizeof (double));
  s->tsave = malloc (2 * nt * nd * sizeof (double));
  if (!s->q || !s->dq || !s->qd || !s->f || !s->dfq || !s->dfv
      || !s->G || !s->F || !s->Ffd
      || !s->Jfd || !s->Fex || !s->r0 || !s->r1 || !s->Xt || !s->tsave)
    {
      scratch_free (s);
      return CONT_ENOMEM;
    }
  return CONT_OK;
}

void
hb_model_free (hb_model *hm)
{
  if (!hm)
    return;
  scratch_free (&hm->s);
  if (hm->hpf != hm->hp)
    {
      scratch_free (&hm->sf);
      hb_plan_free (hm->hpf);
    }
  hb_plan_free (hm->hp);
  free (hm->M);
  free (hm->C);
  free (hm->K);
  free (hm->pt);
  free (hm->Xf);
  free (hm->HJ);
  free (hm->HD1);
  free (hm->HD2);
  free (hm);
}

hb_model *
hb_model_alloc (const hb_system *sys, size_t nh, size_t nt, unsigned flags,
                int *status)
{
  hb_model *hm;
  int st;
  size_t nd, nf;

  if (!sys || sys->ndof == 0 || !sys->mck || sys->np == 0
      || sys->iomega >= sys->np
      || (sys->force_jac != HB_JAC_NONE && sys->force_jac != HB_JAC_LOCAL
          && sys->force_jac != HB_JAC_DENSE))
    {
      if (status)
        *status = CONT_EINVAL;
      return NULL;
    }
  hm = calloc (1, sizeof *hm);
  if (!hm)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  hm->sys = *sys;
  nd = sys->ndof;
  hm->hp = hb_plan_alloc (nd, nh, nt, flags, &st);
  if (!hm->hp)
    goto fail;
  if (flags == HB_ODD)
    {
      hm->hpf = hb_plan_alloc (nd, nh, hm->hp->nt, HB_ALL, &st);
      if (!hm->hpf)
        goto fail;
    }
  else
    hm->hpf = hm->hp;
  st = scratch_alloc (&hm->s, hm->hp, sys);
  if (st)
    goto fail;
  if (hm->hpf != hm->hp)
    {
      st = scratch_alloc (&hm->sf, hm->hpf, sys);
      if (st)
        goto fail;
    }
  else
    hm->sf = hm->s;
  nf = hm->hpf->n;
  st = CONT_ENOMEM;
  hm->M = malloc (nd * nd * sizeof (double));
  hm->C = malloc (nd * nd * sizeof (double));
  hm->K = malloc (nd * nd * sizeof (double));
  hm->pt = malloc (sys->np * sizeof (double));
  hm->Xf = malloc (nf * sizeof (double));
  hm->HJ = malloc (nf * nf * sizeof (double));
  hm->HD1 = malloc (nf * nf * sizeof (double));
  hm->HD2 = malloc (nf * nf * sizeof (double));
  if (!hm->M || !hm->C || !hm->K || !hm->pt || !hm->Xf || !hm->HJ || !hm->HD1
      || !hm->HD2)
    goto fail;
  if (status)
    *status = CONT_OK;
  return hm;
fail:
  if (hm->hpf == hm->hp)
    memset (&hm->sf, 0, sizeof hm->sf);
  hb_model_free (hm);
  if (status)
    *status = st ? st : CONT_ENOMEM;
  return NULL;
}

const hb_plan *hb_model_plan (const hb_model *hm) { return hm ? hm->hp : NULL; }
const hb_plan *hb_model_full_plan (const hb_model *hm) { return hm ? hm->hpf : NULL; }
const hb_system *hb_model_system (const hb_model *hm) { return hm ? &hm->sys : NULL; }

static int
all_finite (size_t n, const double v[])
{
  size_t i;
  for (i = 0; i < n; i++)
    if (!isfinite (v[i]))
      return 0;
  return 1;
}

/* Linear matrices at p (zeroed first). */
static int
get_mck (hb_model *hm, const double p[])
{
  size_t nd = hm->sys.ndof;
  int st;
  memset (hm->M, 0, nd * nd * sizeof (double));
  memset (hm->C, 0, nd * nd * sizeof (double));
  memset (hm->K, 0, nd * nd * sizeof (double));
  st = hm->sys.mck (nd, hm->sys.np, p, hm->M, hm->C, hm->K, hm->sys.params);
  if (st)
    return st;
  if (!all_finite (nd * nd, hm->M) || !all_finite (nd * nd, hm->C)
      || !all_finite (nd * nd, hm->K))
    return 1; /* outside the domain: recoverable */
  return 0;
}

/* The start of a residual or Jacobian evaluation: X (nx values) and p
 * finite (else 1), M, C, K at p, out (len values) zeroed. */
static int
linear_start (hb_model *hm, size_t nx, const double X[], const double p[],
              double out[], size_t len)
{
  int st;
  if (!all_finite (nx, X) || !all_finite (hm->sys.np, p))
    return 1;
  st = get_mck (hm, p);
  if (st)
    return st;
  memset (out, 0, len * sizeof (double));
  return 0;
}

/* r += S(omega) X on plan hp (M, C, K already set). */
static void
add_linear (const hb_model *hm, const hb_plan *hp, double w, const double X[],
            double r[])
{
  size_t nd = hp->ndof, b, i, l;
  const double *M = hm->M, *C = hm->C, *K = hm->K;
  for (b = 0; b < hp->nb; b++)
    {
      const double *xb = X + b * nd;
      double *rb = r + b * nd;
      if (hp->kind[b] == HB_MEAN)
        {
          for (i = 0; i < nd; i++)
            for (l = 0; l < nd; l++)
              rb[i] += K[i * nd + l] * xb[l];
        }
      else if (hp->kind[b] == HB_COS)
        {
          double kw = (double) hp->kb[b] * w;
          const double *xs = X + (b + 1) * nd;
          double *rs = r + (b + 1) * nd;
          for (i = 0; i < nd; i++)
            for (l = 0; l < nd; l++)
              {
                double kd = K[i * nd + l] - kw * kw * M[i * nd + l];
                double cd = kw * C[i * nd + l];
                rb[i] += kd * xb[l] + cd * xs[l];
                rs[i] += -cd * xb[l] + kd * xs[l];
              }
          b++; /* sin block done with its cos partner */
        }
    }
}

/* J += dS/dX (the matrix of add_linear). */
static void
add_linear_jac (const hb_model *hm, const hb_plan *hp, double w, double J[])
{
  size_t nd = hp->ndof, n = hp->n, b, i, l;
  const double *M = hm->M, *C = hm->C, *K = hm->K;
  for (b = 0; b < hp->nb; b++)
    {
      size_t r0 = b * nd;
      if (hp->kind[b] == HB_MEAN)
        {
          for (i = 0; i < nd; i++)
            for (l = 0; l < nd; l++)
              J[(r0 + i) * n + r0 + l] += K[i * nd + l];
        }
      else if (hp->kind[b] == HB_COS)
        {
          double kw = (double) hp->kb[b] * w;
          size_t s0 = r0 + nd;
          for (i = 0; i < nd; i++)
            for (l = 0; l < nd; l++)
              {
                double kd = K[i * nd + l] - kw * kw * M[i * nd + l];
                double cd = kw * C[i * nd + l];
                J[(r0 + i) * n + r0 + l] += kd;
                J[(r0 + i) * n + s0 + l] += cd;
                J[(s0 + i) * n + r0 + l] += -cd;
                J[(s0 + i) * n + s0 + l] += kd;
              }
          b++;
        }
    }
}

/* Time-domain force at X on the scratch's plan; derivatives if want_der. */
static int
aft_force (hb_model *hm, hb_scratch *s, double w, const double X[],
           const double p[], int want_der)
{
  const hb_plan *hp = s->hp;
  size_t m = hp->nt * hp->ndof, i;
  int st;
  hb_to_time (hp, X, s->q, s->dq);
  for (i = 0; i < m; i++)
    s->qd[i] = w * s->dq[i];
  st = hm->sys.force (hp->ndof, hp->nt, hp->theta, s->q, s->qd, hm->sys.np, p,
                      s->f, want_der ? s->dfq : NULL,
                      want_der ? s->dfv : NULL, hm->sys.params);
  if (st)
    return st;
  if (!all_finite (m, s->f))
    return 1;
  return 0;
}

/* Residual on an arbitrary plan (own or full). */
static int
residual_on (hb_model *hm, hb_scratch *s, const double X[], const double p[],
             double R[])
{
  const hb_plan *hp = s->hp;
  size_t n = hp->n, i;
  double w = p[hm->sys.iomega];
  int st;

  st = linear_start (hm, n, X, p, R, n);
  if (st)
    return st;
  add_linear (hm, hp, w, X, R);
  if (hm->sys.force)
    {
      st = aft_force (hm, s, w, X, p, 0);
      if (st)
        return st;
      hb_from_time (hp, s->f, s->F);
      for (i = 0; i < n; i++)
        R[i] += s->F[i];
    }
  if (hm->sys.fdres)
    {
      st = hm->sys.fdres (hp, X, w, hm->sys.np, p, s->Ffd, NULL,
                          hm->sys.params);
      if (st)
        return st;
      for (i = 0; i < n; i++)
        R[i] += s->Ffd[i];
    }
  if (hm->sys.excite)
    {
      memset (s->Fex, 0, n * sizeof (double));
      st = hm->sys.excite (hp, w, hm->sys.np, p, s->Fex, hm->sys.params);
      if (st)
        return st;
      for (i = 0; i < n; i++)
        R[i] -= s->Fex[i];
    }
  if (!all_finite (n, R))
    return 1;
  return 0;
}

int
hb_model_residual (hb_model *hm, const double X[], const double p[],
                   double R[])
{
  if (!hm || !X || !p || !R)
    return CONT_EINVAL;
  return residual_on (hm, &hm->s, X, p, R);
}

/* Nonlinear-force part only (AFT projection), for finite differences. */
static int
aft_only (hb_model *hm, hb_scratch *s, const double X[], const double p[],
          double F[])
{
  int st = aft_force (hm, s, p[hm->sys.iomega], X, p, 0);
  if (st)
    return st;
  hb_from_time (s->hp, s->f, F);
  return 0;
}

/* The frequency-domain term alone (for finite differences). */
static int
fdres_only (hb_model *hm, hb_scratch *s, const double X[], const double p[],
            double F[])
{
  return hm->sys.fdres (s->hp, X, p[hm->sys.iomega], hm->sys.np, p, F, NULL,
                        hm->sys.params);
}

/* J += d part(X)/dX by forward differences, column by column, for a part
 * of the residual without a Jacobian (aft_only or fdres_only). */
static int
add_fd_columns (hb_model *hm, hb_scratch *s,
                int (*part) (hb_model *, hb_scratch *, const double *,
                             const double *, double *),
                const double X[], const double p[], double J[])
{
  size_t n = s->hp->n, c, i;
  int st = part (hm, s, X, p, s->r0);
  if (st)
    return st;
  memcpy (s->Xt, X, n * sizeof (double));
  for (c = 0; c < n; c++)
    {
      double h = HB_FD_H * (1.0 + fabs (X[c]));
      s->Xt[c] = X[c] + h;
      st = part (hm, s, s->Xt, p, s->r1);
      s->Xt[c] = X[c];
      if (st)
        return st;
      for (i = 0; i < n; i++)
        J[i * n + c] += (s->r1[i] - s->r0[i]) / h;
    }
  return 0;
}

/* Vel = Galerkin matrix of df/dq' by differences (HB_JAC_NONE): perturb
 * the velocity samples along each basis function with q held fixed. */
static int
vel_galerkin_fd (hb_model *hm, hb_scratch *s, const double X[],
                 const double p[], double Vel[])
{
  const hb_plan *hp = s->hp;
  size_t nd = hp->ndof, nt = hp->nt, nb = hp->nb, n = hp->n, m = nt * nd;
  size_t c, l, j, i;
  double *f0 = s->r0, *F0 = s->r1;
  double *fsave = s->tsave, *qdsave = s->tsave + m;
  int st = aft_force (hm, s, p[hm->sys.iomega], X, p, 0);
  if (st)
    return st;
  memcpy (fsave, s->f, m * sizeof (double));
  memcpy (qdsave, s->qd, m * sizeof (double));
  hb_from_time (hp, fsave, f0);
  for (c = 0; c < nb; c++)
    for (l = 0; l < nd; l++)
      {
        double h = HB_FD_H * (1.0 + cont_norm_inf (m, qdsave));
        for (j = 0; j < nt; j++)
          s->qd[j * nd + l] = qdsave[j * nd + l] + h * hp->E[j * nb + c];
        st = hm->sys.force (nd, nt, hp->theta, s->q, s->qd, hm->sys.np, p,
                            s->f, NULL, NULL, hm->sys.params);
        memcpy (s->qd, qdsave, m * sizeof (double));
        if (st)
          return st;
        hb_from_time (hp, s->f, F0);
        for (i = 0; i < n; i++)
          Vel[i * n + c * nd + l] = (F0[i] - f0[i]) / h;
      }
  return 0;
}

/* J += dF_nl/dX by the chain rule with LOCAL derivatives (sample j only
 * depends on sample j), Vel += its velocity Galerkin matrix if not NULL:
 *   dF[b,i]/dX[c,l] = sum_j P[b,j] (dfq[j,i,l] E[j,c] + w dfv[j,i,l] dE[j,c]),
 * per DOF pair (i, l) as the product P Y with
 *   Y[j, c] = dfq[j,i,l] E[j,c] + w dfv[j,i,l] dE[j,c]  (G: nt x nb),
 * and likewise for the velocity Galerkin matrix with E only. */
static void
force_jac_local (const hb_scratch *s, double w, double J[], double Vel[])
{
  const hb_plan *hp = s->hp;
  size_t nd = hp->ndof, nt = hp->nt, nb = hp->nb, n = hp->n;
  size_t i, l, j, b, c, pass;
  double *Y = s->G, *Z = s->G + nt * nb;
  for (i = 0; i < nd; i++)
    for (l = 0; l < nd; l++)
      for (pass = 0; pass < (Vel ? 2u : 1u); pass++)
        {
          double *dst = pass == 0 ? J : Vel;
          int any = 0;
          for (j = 0; j < nt; j++)
            {
              double a = s->dfq[(j * nd + i) * nd + l];
              double v = s->dfv[(j * nd + i) * nd + l];
              const double *Ej = hp->E + j * nb, *dEj = hp->dE + j * nb;
              double *Yj = Y + j * nb;
              if (pass == 1)
                a = v, v = 0.0;
              else
                v *= w;
              if (a != 0.0 || v != 0.0)
                any = 1;
              for (c = 0; c < nb; c++)
                Yj[c] = a * Ej[c] + v * dEj[c];
            }
          if (!any)
            continue;
          cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nb,
                       (int) nb, (int) nt, 1.0, hp->P, (int) nt, Y, (int) nb,
                       0.0, Z, (int) nb);
          for (b = 0; b < nb; b++)
            for (c = 0; c < nb; c++)
              dst[(b * nd + i) * n + c * nd + l] += Z[b * nb + c];
        }
}

/* The same with DENSE derivatives (every sample on every sample):
 *   G = dfq (E (x) I) + w dfv (dE (x) I),  J += (P (x) I) G,
 * and Vel += (P (x) I) dfv (E (x) I).  One DOF: plain matrix products. */
static void
force_jac_dense (const hb_scratch *s, double w, double J[], double Vel[])
{
  const hb_plan *hp = s->hp;
  size_t nd = hp->ndof, nt = hp->nt, nb = hp->nb, n = hp->n, m = nt * nd;
  size_t i, pass;
  if (nd == 1)
    {
      int ntI = (int) nt, nbI = (int) nb;
      cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, ntI, nbI, ntI,
                   1.0, s->dfq, ntI, hp->E, nbI, 0.0, s->G, nbI);
      cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, ntI, nbI, ntI,
                   w, s->dfv, ntI, hp->dE, nbI, 1.0, s->G, nbI);
      cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nbI, nbI, ntI,
                   1.0, hp->P, ntI, s->G, nbI, 1.0, J, nbI);
      if (Vel)
        {
          cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, ntI, nbI,
                       ntI, 1.0, s->dfv, ntI, hp->E, nbI, 0.0, s->G, nbI);
          cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nbI, nbI,
                       ntI, 1.0, hp->P, ntI, s->G, nbI, 0.0, Vel, nbI);
        }
      return;
    }
  for (pass = 0; pass < (Vel ? 2u : 1u); pass++)
    {
      /* pass 0: full chain rule into J; pass 1: velocity Galerkin.
       * Row i of dfq is nt x nd (sample l, DOF m), so its block of G,
       * G[i][c][m] = sum_l row_i[l][m] E[l][c], is E^T row_i (nb x nd);
       * then, per DOF i', J[b nd + i'] += sum_j P[b][j] G[j nd + i'] is
       * one nb x n x nt product on rows of G strided by nd n. */
      double *dst = pass == 0 ? J : Vel;
      int ntI = (int) nt, nbI = (int) nb, ndI = (int) nd, nI = (int) n;
      for (i = 0; i < m; i++)
        {
          double *Gi = s->G + i * n;
          if (pass == 0)
            {
              cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, nbI, ndI,
                           ntI, 1.0, hp->E, nbI, s->dfq + i * m, ndI, 0.0,
                           Gi, ndI);
              cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, nbI, ndI,
                           ntI, w, hp->dE, nbI, s->dfv + i * m, ndI, 1.0,
                           Gi, ndI);
            }
          else
            cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, nbI, ndI,
                         ntI, 1.0, hp->E, nbI, s->dfv + i * m, ndI, 0.0, Gi,
                         ndI);
        }
      for (i = 0; i < nd; i++)
        cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, nbI, nI, ntI,
                     1.0, hp->P, ntI, s->G + i * n, ndI * nI, 1.0,
                     dst + i * n, ndI * nI);
    }
}

/* J += dF_nl/dX by the chain rule (LOCAL or DENSE) or differences (NONE).
 * Vel != NULL additionally receives the Galerkin matrix of df/dq' (n*n,
 * overwritten) for the Hill matrix D1. */
static int
add_force_jac (hb_model *hm, hb_scratch *s, const double X[], const double p[],
               double J[], double Vel[])
{
  double w = p[hm->sys.iomega];
  int st;
  if (hm->sys.force_jac == HB_JAC_NONE)
    {
      st = add_fd_columns (hm, s, aft_only, X, p, J);
      if (st == 0 && Vel)
        st = vel_galerkin_fd (hm, s, X, p, Vel);
      return st;
    }
  st = aft_force (hm, s, w, X, p, 1);
  if (st)
    return st;
  if (Vel)
    memset (Vel, 0, s->hp->n * s->hp->n * sizeof (double));
  if (hm->sys.force_jac == HB_JAC_LOCAL)
    force_jac_local (s, w, J, Vel);
  else
    force_jac_dense (s, w, J, Vel);
  return 0;
}

/* dR/dX on a plan. */
static int
jacobian_on (hb_model *hm, hb_scratch *s, const double X[], const double p[],
             double J[], double Vel[])
{
  const hb_plan *hp = s->hp;
  size_t n = hp->n, i;
  double w = p[hm->sys.iomega];
  int st;

  st = linear_start (hm, n, X, p, J, n * n);
  if (st)
    return st;
  add_linear_jac (hm, hp, w, J);
  if (hm->sys.force)
    {
      st = add_force_jac (hm, s, X, p, J, Vel);
      if (st)
        return st;
    }
  else if (Vel)
    memset (Vel, 0, n * n * sizeof (double));
  if (hm->sys.fdres)
    {
      if (hm->sys.fdres_jac)
        {
          st = hm->sys.fdres (hp, X, w, hm->sys.np, p, s->Ffd, s->Jfd,
                              hm->sys.params);
          if (st)
            return st;
          for (i = 0; i < n * n; i++)
            J[i] += s->Jfd[i];
        }
      else
        {
          st = add_fd_columns (hm, s, fdres_only, X, p, J);
          if (st)
            return st;
        }
    }
  if (!all_finite (n * n, J))
    return 1;
  return 0;
}

int
hb_model_jacobian (hb_model *hm, const double X[], const double p[],
                   size_t ip, double J[], double dR_dp[])
{
  int st;
  size_t n, i;
  if (!hm || !X || !p || (!J && !dR_dp) || (dR_dp && ip >= hm->sys.np))
    return CONT_EINVAL;
  n = hm->hp->n;
  if (J)
    {
      st = jacobian_on (hm, &hm->s, X, p, J, NULL);
      if (st)
        return st;
    }
  if (dR_dp)
    {
      /* central differences in the parameter; r0/r1 of the full scratch
       * are free here only if it is a separate scratch, so use dR_dp and
       * Xt of the own scratch as the two temporaries */
      double h = HB_FD_HP * (1.0 + fabs (p[ip]));
      double *rm = hm->s.Xt;
      memcpy (hm->pt, p, hm->sys.np * sizeof (double));
      hm->pt[ip] = p[ip] + h;
      st = residual_on (hm, &hm->s, X, hm->pt, dR_dp);
      if (st)
        return st;
      hm->pt[ip] = p[ip] - h;
      /* residual_on uses s->Xt only in Jacobian paths, safe as output */
      st = residual_on (hm, &hm->s, X, hm->pt, rm);
      if (st)
        return st;
      for (i = 0; i < n; i++)
        dR_dp[i] = (dR_dp[i] - rm[i]) / (2.0 * h);
    }
  return 0;
}

/* Embeds X of the own plan into the full plan (zeros elsewhere). */
static void
embed_full (const hb_model *hm, const double X[], double Xf[])
{
  const hb_plan *hp = hm->hp, *hf = hm->hpf;
  size_t nd = hp->ndof, b, i;
  memset (Xf, 0, hf->n * sizeof (double));
  for (b = 0; b < hp->nb; b++)
    {
      size_t k = hp->kb[b];
      size_t idx = hb_plan_index (hf, k, hp->kind[b], 0);
      for (i = 0; i < nd; i++)
        Xf[idx + i] = X[b * nd + i];
    }
}

int
hb_model_hill_matrices (hb_model *hm, const double X[], const double p[],
                        const double **J, const double **D1,
                        const double **D2, size_t *nf)
{
  const hb_plan *hf;
  const double *Xuse = X;
  size_t n, nd, b, i, l;
  double w;
  int st;

  if (!hm || !X || !p)
    return CONT_EINVAL;
  hf = hm->hpf;
  n = hf->n;
  nd = hf->ndof;
  w = p[hm->sys.iomega];
  if (hm->hpf != hm->hp)
    {
      embed_full (hm, X, hm->Xf);
      Xuse = hm->Xf;
    }
  st = jacobian_on (hm, &hm->sf, Xuse, p, hm->HJ, hm->HD1);
  if (st)
    return st;
  /* D1 = Galerkin(df/dq') (already in HD1) + I (x) C + 2 w (D (x) M);
   * D2 = I (x) M.  (M, C current from jacobian_on.) */
  memset (hm->HD2, 0, n * n * sizeof (double));
  for (b = 0; b < hf->nb; b++)
    {
      size_t r0 = b * nd;
      for (i = 0; i < nd; i++)
        for (l = 0; l < nd; l++)
          {
            hm->HD1[(r0 + i) * n + r0 + l] += hm->C[i * nd + l];
            hm->HD2[(r0 + i) * n + r0 + l] = hm->M[i * nd + l];
          }
      if (hf->kind[b] == HB_COS)
        {
          double kw2 = 2.0 * (double) hf->kb[b] * w;
          size_t s0 = r0 + nd;
          for (i = 0; i < nd; i++)
            for (l = 0; l < nd; l++)
              {
                hm->HD1[(r0 + i) * n + s0 + l] += kw2 * hm->M[i * nd + l];
                hm->HD1[(s0 + i) * n + r0 + l] -= kw2 * hm->M[i * nd + l];
              }
        }
    }
  if (hm->sys.hill_d1)
    {
      st = hm->sys.hill_d1 (hf, Xuse, w, hm->sys.np, p, hm->HD1,
                            hm->sys.params);
      if (st)
        return st;
      if (!all_finite (n * n, hm->HD1))
        return 1;
    }
  if (J)
    *J = hm->HJ;
  if (D1)
    *D1 = hm->HD1;
  if (D2)
    *D2 = hm->HD2;
  if (nf)
    *nf = n;
  return 0;
}

/* ---- cont_model adapter ------------------------------------------------ */
static int
hbm_residual (size_t n, const double x[], size_t np, const double p[],
              double r[], void *params)
{
  hb_model *hm = params;
  (void) np;
  if (n != hm->hp->n)
    return -1;
  return hb_model_residual (hm, x, p, r);
}

static int
hbm_jacobian (size_t n, const double x[], size_t np, const double p[],
              size_t ip, unsigned want, double dr_dx[], double dr_dp[],
              unsigned *done, void *params)
{
  hb_model *hm = params;
  int st;
  (void) np;
  if (n != hm->hp->n)
    return -1;
  st = hb_model_jacobian (hm, x, p, ip, (want & CONT_WANT_DX) ? dr_dx : NULL,
                          (want & CONT_WANT_DP) ? dr_dp : NULL);
  if (done && st == 0)
    *done = want & (CONT_WANT_DX | CONT_WANT_DP);
  return st;
}

int
hb_model_cont (hb_model *hm, cont_model *m)
{
  if (!hm || !m)
    return CONT_EINVAL;
  memset (m, 0, sizeof *m);
  m->n = hm->hp->n;
  m->np = hm->sys.np;
  m->residual = hbm_residual;
  m->jacobian = hbm_jacobian;
  m->pnames = hm->sys.pnames;
  m->params = hm;
  return CONT_OK;
}
