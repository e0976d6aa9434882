/* libcont/flq_workspace.c -- allocation of the Floquet workspace.
 *
 * Part of isocont.  All scratch of flq_hill and flq_monodromy is made
 * here, once: the companion matrix and its LAPACK workspace (sized by a
 * dgeev query for the larger, eigenvector-computing call), the selection
 * buffers, and the GSL odeiv2 stepper for the variational equations.
 */
#include <stdint.h>
#include <stdlib.h>
#include "flq_internal.h"

static void *
xcalloc (size_t n, size_t size, int *bad)
{
  void *ptr;
  if (n == 0)
    n = 1;
  ptr = calloc (n, size);
  if (ptr == NULL)
    *bad = 1;
  return ptr;
}

void
flq_workspace_free (flq_workspace *w)
{
  if (w == NULL)
    return;
  free (w->A);
  free (w->B);
  free (w->lu);
  free (w->ipiv);
  free (w->wr);
  free (w->wi);
  free (w->vr);
  free (w->work);
  free (w->order);
  free (w->key);
  free (w->sel);
  free (w->paired);
  free (w->icos);
  free (w->isin);
  free (w->imean);
  free (w->parent);
  free (w->rows);
  free (w->cstart);
  free (w->cent);
  free (w->sre);
  free (w->sim);
  free (w->re_a);
  free (w->im_a);
  free (w->re_b);
  free (w->im_b);
  free (w->mu_re);
  free (w->mu_im);
  free (w->Mm);
  free (w->Cm);
  free (w->Km);
  free (w->Minv);
  free (w->lum);
  free (w->ipivm);
  free (w->Kt);
  free (w->Ct);
  free (w->MK);
  free (w->MC);
  free (w->q);
  free (w->dq);
  free (w->qd);
  free (w->f);
  free (w->dfdq);
  free (w->dfdqd);
  free (w->y);
  free (w->mono);
  free (w->wr2);
  free (w->hk);
  free (w->hcos);
  free (w->hsin);
  free (w->wi2);
  free (w->work2);
  free (w->rk);
  free (w->vg0);
  free (w->bth);
  free (w->bq);
  free (w->bqd);
  free (w->bf);
  free (w->bkq);
  free (w->bkqd);
  free (w->bg);
  free (w->vg);
  free (w->vidx);
  free (w->vs);
  free (w->vsv);
  free (w->vcoef);
  free (w->vbas);
  free (w->vfit);
  free (w->vval);
  free (w->vmean);
  if (w->evolve != NULL)
    gsl_odeiv2_evolve_free (w->evolve);
  if (w->ctrl != NULL)
    gsl_odeiv2_control_free (w->ctrl);
  if (w->step != NULL)
    gsl_odeiv2_step_free (w->step);
  free (w);
}

/* Optimal lwork of dgeev (column-major) for an n x n matrix, vectors on
 * the right if wantv; at least the documented minimum. */
static lapack_int
dgeev_lwork (lapack_int n, int wantv)
{
  double q = 0.0, dummy = 0.0;
  lapack_int info, lw, lmin = wantv ? 4 * n : 3 * n;
  info = LAPACKE_dgeev_work (LAPACK_COL_MAJOR, 'N', wantv ? 'V' : 'N', n,
                             &dummy, n, &dummy, &dummy, &dummy, 1, &dummy,
                             n, &q, -1);
  lw = (info == 0) ? (lapack_int) q : 0;
  if (lw < lmin)
    lw = lmin;
  if (lw < 1)
    lw = 1;
  return lw;
}

/* The buffers of the interpolated tangent (flq_variational): for the
 * AFT's default sample count of harmonics up to nh, a power of two
 * >= 4 nh + 1 (at least 16), if the system has FLQ_VAR_INTERP_MIN DOFs
 * or more and they stay below FLQ_VAR_INTERP_MAX doubles (vcap = 0
 * otherwise: the tangent is evaluated at every node).
 * Returns 0 or -1 (no memory). */
static int
var_interp_alloc (flq_workspace *w)
{
  size_t cap = 16, e = 2 * w->ndof * w->ndof, nb = w->nbmax;
  int bad = 0;
  while (cap < 4 * w->nh + 1 && cap < FLQ_VAR_INTERP_MAX)
    cap *= 2;
  if (w->ndof < FLQ_VAR_INTERP_MIN || cap > FLQ_VAR_INTERP_MAX / cap
      || e > FLQ_VAR_INTERP_MAX / (3 * cap + nb)
      || 3 * cap * e + nb * e + cap * cap + nb * cap > FLQ_VAR_INTERP_MAX)
    return 0;
  w->vidx = xcalloc (e, sizeof (size_t), &bad);
  w->vs = xcalloc (cap * e, sizeof (double), &bad);
  w->vsv = xcalloc (cap * e, sizeof (double), &bad);
  w->vcoef = xcalloc (cap * e, sizeof (double), &bad);
  w->vbas = xcalloc (nb * cap, sizeof (double), &bad);
  w->vfit = xcalloc (cap * cap, sizeof (double), &bad);
  w->vval = xcalloc (nb * e, sizeof (double), &bad);
  w->vmean = xcalloc (e, sizeof (double), &bad);
  if (bad)
    return -1;
  w->vcap = cap;
  return 0;
}

flq_workspace *
flq_workspace_alloc (size_t ndof, size_t nh, int *status)
{
  flq_workspace *w;
  size_t nf, nc, nexp, m;
  int bad = 0;

  if (status != NULL)
    *status = CONT_OK;
  /* Sizes: the companion's nc^2 entries must be addressable and its
   * order fit comfortably in a lapack_int. */
  if (ndof == 0 || nh == 0 || ndof > FLQ_MAX_NF || nh > FLQ_MAX_NF
      || ndof * (2 * nh + 1) > FLQ_MAX_NF)
    {
      if (status != NULL)
        *status = CONT_EINVAL;
      return NULL;
    }
  nf = ndof * (2 * nh + 1);
  nc = 2 * nf;
  nexp = 2 * ndof;
  m = nexp * nexp;

  w = calloc (1, sizeof *w);
  if (w == NULL)
    {
      if (status != NULL)
        *status = CONT_ENOMEM;
      return NULL;
    }
  w->ndof = ndof;
  w->nh = nh;
  w->nf = nf;
  w->nc = nc;
  w->nexp = nexp;

  w->A = xcalloc (nc * nc, sizeof (double), &bad);
  w->B = xcalloc (nf * nc, sizeof (double), &bad);
  w->lu = xcalloc (nf * nf, sizeof (double), &bad);
  w->ipiv = xcalloc (nf, sizeof (lapack_int), &bad);
  w->wr = xcalloc (nc, sizeof (double), &bad);
  w->wi = xcalloc (nc, sizeof (double), &bad);
  w->vr = xcalloc (nc * nc, sizeof (double), &bad);
  w->order = xcalloc (nc, sizeof (size_t), &bad);
  w->key = xcalloc (nc, sizeof (double), &bad);
  w->sel = xcalloc (nexp, sizeof (size_t), &bad);
  w->paired = xcalloc (nexp, sizeof (int), &bad);
  w->icos = xcalloc (ndof * nh, sizeof (size_t), &bad);
  w->isin = xcalloc (ndof * nh, sizeof (size_t), &bad);
  w->imean = xcalloc (ndof, sizeof (size_t), &bad);
  w->parent = xcalloc (nf, sizeof (size_t), &bad);
  w->rows = xcalloc (nf, sizeof (size_t), &bad);
  w->cstart = xcalloc (nf + 1, sizeof (size_t), &bad);
  w->cent = xcalloc (nc, sizeof (double), &bad);
  w->sre = xcalloc (nf, sizeof (double), &bad);
  w->sim = xcalloc (nf, sizeof (double), &bad);
  w->re_a = xcalloc (nexp, sizeof (double), &bad);
  w->im_a = xcalloc (nexp, sizeof (double), &bad);
  w->re_b = xcalloc (nexp, sizeof (double), &bad);
  w->im_b = xcalloc (nexp, sizeof (double), &bad);
  w->mu_re = xcalloc (nexp, sizeof (double), &bad);
  w->mu_im = xcalloc (nexp, sizeof (double), &bad);

  w->Mm = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->Cm = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->Km = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->Minv = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->lum = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->ipivm = xcalloc (ndof, sizeof (lapack_int), &bad);
  w->Kt = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->Ct = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->MK = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->MC = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->q = xcalloc (ndof, sizeof (double), &bad);
  w->dq = xcalloc (ndof, sizeof (double), &bad);
  w->qd = xcalloc (ndof, sizeof (double), &bad);
  w->f = xcalloc (ndof, sizeof (double), &bad);
  w->dfdq = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->dfdqd = xcalloc (ndof * ndof, sizeof (double), &bad);
  w->y = xcalloc (m, sizeof (double), &bad);
  w->mono = xcalloc (m, sizeof (double), &bad);
  w->wr2 = xcalloc (nexp, sizeof (double), &bad);
  w->wi2 = xcalloc (nexp, sizeof (double), &bad);
  w->hk = xcalloc (nh, sizeof (size_t), &bad);
  w->hcos = xcalloc (nh, sizeof (size_t), &bad);
  w->hsin = xcalloc (nh, sizeof (size_t), &bad);
  w->rk = xcalloc (5 * m, sizeof (double), &bad);
  w->vg0 = xcalloc (ndof * nexp, sizeof (double), &bad);
  /* chunks of about 2^18 doubles of tangents, an even count >= 2 */
  w->nbmax = (size_t) 1 << 18;
  w->nbmax = w->nbmax / (ndof * ndof) > 256 ? 256 : w->nbmax / (ndof * ndof);
  w->nbmax = w->nbmax < 2 ? 2 : w->nbmax - w->nbmax % 2;
  w->bth = xcalloc (w->nbmax, sizeof (double), &bad);
  w->bq = xcalloc (w->nbmax * ndof, sizeof (double), &bad);
  w->bqd = xcalloc (w->nbmax * ndof, sizeof (double), &bad);
  w->bf = xcalloc (w->nbmax * ndof, sizeof (double), &bad);
  w->bkq = xcalloc (w->nbmax * ndof * ndof, sizeof (double), &bad);
  w->bkqd = xcalloc (w->nbmax * ndof * ndof, sizeof (double), &bad);
  w->bg = xcalloc (w->nbmax * nexp * ndof, sizeof (double), &bad);
  w->vg = xcalloc (ndof * nexp, sizeof (double), &bad);
  if (bad)
    goto nomem;
  if (var_interp_alloc (w) != 0)
    goto nomem;

  w->lwork = dgeev_lwork ((lapack_int) nc, 1);
  w->work = xcalloc ((size_t) w->lwork, sizeof (double), &bad);
  w->lwork2 = dgeev_lwork ((lapack_int) nexp, 0);
  w->work2 = xcalloc ((size_t) w->lwork2, sizeof (double), &bad);
  if (bad)
    goto nomem;

  w->step = gsl_odeiv2_step_alloc (gsl_odeiv2_step_rk8pd, m);
  w->ctrl = gsl_odeiv2_control_y_new (1e-10, 1e-10);
  w->evolve = gsl_odeiv2_evolve_alloc (m);
  if (w->step == NULL || w->ctrl == NULL || w->evolve == NULL)
    goto nomem;
  return w;

nomem:
  flq_workspace_free (w);
  if (status != NULL)
    *status = CONT_ENOMEM;
  return NULL;
}
