/* isolators/nsys/nsys_condense.c -- linear DOFs condensed, nonlinear exact.
 *
 * Part of isocont (libiso).  doc/methods.md, "Condensation of the linear
 * DOFs".  The DOFs split into N (the m DOFs some element acts on) and L
 * (the nl = n - m others).  With Phi the fixed-interface modes of the
 * linear part, K_LL Phi = M_LL Phi Lambda, Phi^T M_LL Phi = I, and
 * Psi = -K_LL^-1 K_LN the static constraint modes, the congruence
 * q_L = Psi q_N + Phi eta (Craig-Bampton with every mode, exact) turns the
 * dynamic stiffness D(w) = K - w^2 M + i w C into
 *   [[D_G(w), c_j(w)], [c_j(w)^T, d_j(w)]],
 *   c_j = (-w^2 Mx_j + i w Cx_j),  d_j = lambda_j - w^2 + i w gamma_j,
 * Mx = Phi^T (M_LN + M_LL Psi), Cx = Phi^T (C_LN + C_LL Psi), when the
 * damping is modal (Phi^T C_LL Phi = diag gamma: C = 0, Rayleigh, or a
 * modal damping matrix).  The modes do not couple to each other, so the
 * nl - nm highest ones are eliminated per harmonic exactly:
 *   dS(w) = - sum_{j dropped} c_j c_j^T / d_j,
 *   dF(w) = - sum_{j dropped} c_j (Phi_j^T F_L) / d_j,
 * and the HB unknowns are the harmonics of q_N and of the nm lowest
 * modal coordinates, a second-order system (M_r, C_r, K_r) of m + nm DOFs
 * plus the frequency-domain term dS (hb_system.fdres) -- the same
 * solution as the full system, to round-off.  The reduced second-order
 * model (the nonlinear DOFs and the nm lowest modes) is what Hill's
 * method sees: the stability of the full system with the modes above
 * lambda_nm entering only through dS at the harmonics (doc/systems.md,
 * "Condensed systems").  Every DOF is recovered afterwards:
 *   eta_j = (Phi_j^T F_L - c_j^T Q_N) / d_j (dropped j),
 *   Q_L = Psi Q_N + Phi eta.
 * Nothing here prints or aborts.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <complex.h>
#include <cblas.h>
#include <lapacke.h>

#include "nsys.h"
#include "nsys_internal.h"

/* relative off-diagonal size of Phi^T C_LL Phi still counted as modal */
#define COND_MODAL_TOL 1e-8
/* relative asymmetry of K and C tolerated */
#define COND_SYM_TOL 1e-12

struct nsys_cond
{
  const nsys *S;      /* borrowed full system                           */
  size_t n, m, nl, nm;
  size_t *iN, *iL;    /* m nonlinear, nl linear DOF indices             */
  double *lam;        /* nl eigenvalues, ascending                      */
  double *Phi;        /* nl x nl row-major, column j = mode j           */
  double *Psi;        /* nl x m                                         */
  double *Mx, *Cx;    /* nl x m, row j = mode j (Cx unused: Rayleigh)  */
  double *gam;        /* nl modal damping (unused: Rayleigh)            */
  nsys *Sr;           /* reduced second-order system, m + nm DOFs       */
  hb_system inner;    /* nsys_hb_system (Sr)                            */
  hb_system full;     /* nsys_hb_system (S): the excitation             */
  hb_plan *hp1;       /* full plan, harmonic 1 (the forcing's)          */
  double *F1;         /* full excitation on hp1                         */
  double complex *fL; /* nl: F_L of harmonic 1                          */
  double complex *pf; /* nl: Phi^T F_L                                  */
  double complex *cw; /* m scratch                                      */
  double *pkey;       /* cached parameters of pf (np values)            */
  int pvalid;
  hb_plan *hpF;       /* full plan of nsys_cond_full                   */
  double *XF;         /* its solution buffer                            */
  hb_plan *hpY;       /* one-DOF plan of nsys_cond_series              */
  double *XY;         /* its series                                     */
  double *wu, *wv, *wkey; /* output weights of nsys_cond_output        */
};

#define FAIL(...) (snprintf (err, errlen, __VA_ARGS__), ISO_EPARAM)

/* Marks the DOFs some element acts on; returns their count. */
static size_t
cond_mark (const nsys *S, size_t *iN, size_t *iL)
{
  size_t i, ie, m = 0, l = 0;
  for (i = 0; i < S->ndof; i++)
    {
      int nl = 0;
      for (ie = 0; ie < S->nelem; ie++)
        nl |= S->elem[ie].w != NULL && S->elem[ie].w[i] != 0.0;
      if (nl)
        iN[m++] = i;
      else
        iL[l++] = i;
    }
  return m;
}

static int
cond_symmetric (const double *A, size_t n)
{
  size_t i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < i; j++)
      {
        double a = A[i * n + j], b = A[j * n + i];
        if (fabs (a - b) > COND_SYM_TOL * (fabs (a) + fabs (b)))
          return 0;
      }
  return 1;
}

int
nsys_cond_applicable (const nsys *S, char *err, size_t errlen)
{
  size_t *idx, m;
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  if (err == NULL)
    errlen = 0;
  if (S == NULL || S->ndof == 0 || S->M == NULL || S->K == NULL)
    return FAIL ("no system");
  if (nsys_has_loss (S))
    return FAIL ("condensation: the loss matrix Hs is not supported (use "
                 "--condense off)");
  if (!cond_symmetric (S->K, S->ndof)
      || (!S->rayleigh && S->C != NULL && !cond_symmetric (S->C, S->ndof)))
    return FAIL ("condensation: K and C must be symmetric");
  idx = malloc (2 * S->ndof * sizeof *idx);
  if (idx == NULL)
    return CONT_ENOMEM;
  m = cond_mark (S, idx, idx + S->ndof);
  free (idx);
  if (m == 0)
    return FAIL ("condensation: no element, nothing nonlinear to keep");
  if (m == S->ndof)
    return FAIL ("condensation: the elements act on every DOF, there is "
                 "no linear DOF to condense");
  return CONT_OK;
}

int
nsys_cond_pays (const nsys *S)
{
  size_t *idx, m;
  if (nsys_cond_applicable (S, NULL, 0) != CONT_OK)
    return 0;
  idx = malloc (2 * S->ndof * sizeof *idx);
  if (idx == NULL)
    return 0;
  m = cond_mark (S, idx, idx + S->ndof);
  free (idx);
  return S->ndof >= NSYS_COND_AUTO_MIN && 4 * m <= S->ndof;
}

void
nsys_cond_free (nsys_cond *c)
{
  if (c == NULL)
    return;
  free (c->iN);
  free (c->lam);
  free (c->Phi);
  free (c->Psi);
  free (c->Mx);
  free (c->Cx);
  free (c->gam);
  nsys_free (c->Sr);
  hb_plan_free (c->hp1);
  free (c->F1);
  free (c->fL);
  free (c->pkey);
  hb_plan_free (c->hpF);
  free (c->XF);
  hb_plan_free (c->hpY);
  free (c->XY);
  free (c->wu);
  free (c);
}

/* B[r x c] = A[rows ri, cols ci] of the n x n matrix A. */
static void
cond_block (const double *A, size_t n, const size_t *ri, size_t r,
            const size_t *ci, size_t cc, double *B)
{
  size_t i, j;
  for (i = 0; i < r; i++)
    for (j = 0; j < cc; j++)
      B[i * cc + j] = A[ri[i] * n + ci[j]];
}

/* Modes of (K_LL, M_LL) into c->lam, c->Phi; Psi = -Phi Lambda^-1 Phi^T
 * K_LN.  KLN (nl x m) given. */
static int
cond_modes (nsys_cond *c, const double *KLN, char *err, size_t errlen)
{
  const nsys *S = c->S;
  size_t nl = c->nl, m = c->m, j, i;
  double *B, *T;
  lapack_int info;
  B = malloc (nl * nl * sizeof *B);
  T = malloc (nl * m * sizeof *T);
  if (B == NULL || T == NULL)
    {
      free (B);
      free (T);
      return CONT_ENOMEM;
    }
  cond_block (S->K, c->n, c->iL, nl, c->iL, nl, c->Phi);
  cond_block (S->M, c->n, c->iL, nl, c->iL, nl, B);
  info = LAPACKE_dsygvd (LAPACK_ROW_MAJOR, 1, 'V', 'U', (lapack_int) nl,
                         c->Phi, (lapack_int) nl, B, (lapack_int) nl, c->lam);
  free (B);
  if (info != 0 || !(c->lam[0] > 0))
    {
      free (T);
      if (info != 0)
        return FAIL ("condensation: the modes of the linear DOFs failed "
                     "(LAPACK dsygvd info %d)", (int) info);
      return FAIL ("condensation: the linear DOFs are not restrained when "
                   "the nonlinear DOFs are held (lowest eigenvalue %g); use "
                   "--condense off", c->lam[0]);
    }
  /* T = Lambda^-1 Phi^T K_LN, Psi = -Phi T */
  cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, (int) nl, (int) m,
               (int) nl, 1.0, c->Phi, (int) nl, KLN, (int) m, 0.0, T,
               (int) m);
  for (j = 0; j < nl; j++)
    for (i = 0; i < m; i++)
      T[j * m + i] /= c->lam[j];
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nl, (int) m,
               (int) nl, -1.0, c->Phi, (int) nl, T, (int) m, 0.0, c->Psi,
               (int) m);
  free (T);
  return CONT_OK;
}

/* For A = M or C: X = Phi^T (A_LN + A_LL Psi) (nl x m) and
 * G = A_NN + A_NL Psi + Psi^T (A_LN + A_LL Psi) (m x m, symmetric). */
static int
cond_project (const nsys_cond *c, const double *A, double *X, double *G)
{
  size_t nl = c->nl, m = c->m, n = c->n;
  double *ALL = malloc (nl * nl * sizeof *ALL);
  double *Y = malloc (nl * m * sizeof *Y), *ANL = malloc (m * nl * sizeof *ANL);
  if (ALL == NULL || Y == NULL || ANL == NULL)
    {
      free (ALL);
      free (Y);
      free (ANL);
      return CONT_ENOMEM;
    }
  cond_block (A, n, c->iL, nl, c->iL, nl, ALL);
  cond_block (A, n, c->iL, nl, c->iN, m, Y);
  cond_block (A, n, c->iN, m, c->iL, nl, ANL);
  cond_block (A, n, c->iN, m, c->iN, m, G);
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nl, (int) m,
               (int) nl, 1.0, ALL, (int) nl, c->Psi, (int) m, 1.0, Y,
               (int) m);
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) m, (int) m,
               (int) nl, 1.0, ANL, (int) nl, c->Psi, (int) m, 1.0, G,
               (int) m);
  cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, (int) m, (int) m,
               (int) nl, 1.0, c->Psi, (int) m, Y, (int) m, 1.0, G, (int) m);
  cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, (int) nl, (int) m,
               (int) nl, 1.0, c->Phi, (int) nl, Y, (int) m, 0.0, X, (int) m);
  free (ALL);
  free (Y);
  free (ANL);
  return CONT_OK;
}

/* Modal damping gamma_j = (Phi^T C_LL Phi)_jj, refused when the
 * off-diagonal part exceeds COND_MODAL_TOL of the largest entry. */
static int
cond_damping (nsys_cond *c, char *err, size_t errlen)
{
  size_t nl = c->nl, i, j;
  double *CLL = malloc (nl * nl * sizeof *CLL), *T = malloc (nl * nl * sizeof *T);
  double big = 0.0, off = 0.0;
  if (CLL == NULL || T == NULL)
    {
      free (CLL);
      free (T);
      return CONT_ENOMEM;
    }
  cond_block (c->S->C, c->n, c->iL, nl, c->iL, nl, CLL);
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nl, (int) nl,
               (int) nl, 1.0, CLL, (int) nl, c->Phi, (int) nl, 0.0, T,
               (int) nl);
  cblas_dgemm (CblasRowMajor, CblasTrans, CblasNoTrans, (int) nl, (int) nl,
               (int) nl, 1.0, c->Phi, (int) nl, T, (int) nl, 0.0, CLL,
               (int) nl);
  for (i = 0; i < nl; i++)
    for (j = 0; j < nl; j++)
      {
        double a = fabs (CLL[i * nl + j]);
        if (a > big)
          big = a;
        if (i != j && a > off)
          off = a;
      }
  for (j = 0; j < nl; j++)
    c->gam[j] = CLL[j * nl + j];
  free (CLL);
  free (T);
  if (off > COND_MODAL_TOL * big)
    return FAIL ("condensation: the damping of the linear DOFs is not modal "
                 "(off-diagonal modal damping %g against %g); use Rayleigh "
                 "or modal damping, or --condense off", off, big);
  return CONT_OK;
}

/* Copies element src into dst of the reduced system, its weights taken
 * at the nonlinear DOFs. */
static int
cond_elem_copy (const nsys_cond *c, nsys_element *dst,
                const nsys_element *src)
{
  double *w = dst->w;
  size_t i;
  *dst = *src;
  dst->w = w;
  dst->powers = NULL;
  dst->coef = NULL;
  dst->nterms = 0;
  for (i = 0; i < c->m; i++)
    w[i] = src->w[c->iN[i]];
  if (src->nterms > 0)
    {
      if (nsys_element_poly (dst, src->nterms) != CONT_OK)
        return CONT_ENOMEM;
      memcpy (dst->powers, src->powers, src->nterms * sizeof *dst->powers);
      memcpy (dst->coef, src->coef, src->nterms * sizeof *dst->coef);
    }
  return CONT_OK;
}

/* The reduced system Sr: DOFs (q_N, eta_1..eta_nm), M_r = [[MG, Mx^T],
 * [Mx, I]], K_r = diag (KG, Lambda), C_r likewise (Rayleigh: the same
 * alpha, beta), the elements on q_N, no forcing (cond_excite). */
static int
cond_reduced (nsys_cond *c, const double *MG, const double *KG,
              const double *CG)
{
  const nsys *S = c->S;
  size_t m = c->m, nr = c->m + c->nm, i, j;
  nsys *R = nsys_alloc (nr, S->nelem, 0, S->nparams);
  if (R == NULL)
    return CONT_ENOMEM;
  c->Sr = R;
  for (i = 0; i < nr; i++)
    {
      if (i < m)
        snprintf (R->dof_names[i], NSYS_NAME_MAX, "%s", S->dof_names[c->iN[i]]);
      else
        snprintf (R->dof_names[i], NSYS_NAME_MAX, "mode%zu", i - m + 1);
      for (j = 0; j < nr; j++)
        {
          double mv, kv, cv;
          if (i < m && j < m)
            mv = MG[i * m + j], kv = KG[i * m + j],
            cv = CG ? CG[i * m + j] : 0.0;
          else if (i >= m && j >= m)
            mv = (i == j), kv = (i == j) ? c->lam[i - m] : 0.0,
            cv = (i == j && CG) ? c->gam[i - m] : 0.0;
          else
            {
              size_t jm = i < m ? j - m : i - m, in = i < m ? i : j;
              mv = c->Mx[jm * m + in];
              kv = 0.0;
              cv = CG ? c->Cx[jm * m + in] : 0.0;
            }
          R->M[i * nr + j] = mv;
          R->K[i * nr + j] = kv;
          R->C[i * nr + j] = cv;
        }
    }
  R->rayleigh = S->rayleigh;
  R->alpha = S->alpha;
  R->beta = S->beta;
  for (i = 0; i < S->nparams; i++)
    {
      memcpy (R->param_names[i], S->param_names[i], NSYS_NAME_MAX);
      R->param_def[i] = S->param_def[i];
    }
  for (i = 0; i < S->nelem; i++)
    if (cond_elem_copy (c, &R->elem[i], &S->elem[i]) != CONT_OK)
      return CONT_ENOMEM;
  R->has_base = S->has_base;
  R->base_amp = S->base_amp;
  R->base_form = S->base_form;
  R->w_out[0] = 1.0;
  R->harmonics = S->harmonics;
  R->nt_min = S->nt_min;
  return CONT_OK;
}

/* Linear algebra of nsys_cond_alloc after the index sets. */
/* The default count of kept modes: those with sqrt(lambda_j) <=
 * NSYS_COND_WCUT W1 (the file's range), in [NSYS_COND_MODES_MIN,
 * NSYS_COND_MODES]; NSYS_COND_MODES without a range.  At most nl. */
static size_t
cond_default_modes (const nsys_cond *c)
{
  size_t nm = NSYS_COND_MODES, j;
  double w1 = c->S->range[1];
  if (w1 > 0)
    {
      for (j = 0; j < c->nl && sqrt (c->lam[j]) <= NSYS_COND_WCUT * w1; j++)
        ;
      nm = j;
      if (nm < NSYS_COND_MODES_MIN)
        nm = NSYS_COND_MODES_MIN;
      if (nm > NSYS_COND_MODES)
        nm = NSYS_COND_MODES;
    }
  return nm;
}

static int
cond_build (nsys_cond *c, size_t nmodes, char *err, size_t errlen)
{
  const nsys *S = c->S;
  size_t m = c->m, nl = c->nl;
  double *KLN = malloc (nl * m * sizeof *KLN), *MG = malloc (m * m * sizeof *MG);
  double *KG = malloc (m * m * sizeof *KG), *CG = malloc (m * m * sizeof *CG);
  double *tmp = malloc (m * m * sizeof *tmp);
  size_t i, j;
  int st = CONT_ENOMEM;
  if (KLN == NULL || MG == NULL || KG == NULL || CG == NULL || tmp == NULL)
    goto done;
  cond_block (S->K, c->n, c->iL, nl, c->iN, m, KLN);
  if ((st = cond_modes (c, KLN, err, errlen)) != CONT_OK)
    goto done;
  c->nm = nmodes ? nmodes : cond_default_modes (c);
  if (c->nm > nl)
    c->nm = nl;
  /* KG = K_NN + K_NL Psi (K_LN + K_LL Psi = 0) */
  if ((st = cond_project (c, S->K, KLN, KG)) != CONT_OK
      || (st = cond_project (c, S->M, c->Mx, MG)) != CONT_OK)
    goto done;
  for (i = 0; i < m; i++)
    for (j = 0; j < m; j++)
      tmp[i * m + j] = 0.5 * (KG[i * m + j] + KG[j * m + i]);
  memcpy (KG, tmp, m * m * sizeof *KG);
  if (!S->rayleigh)
    {
      if ((st = cond_project (c, S->C, c->Cx, CG)) != CONT_OK
          || (st = cond_damping (c, err, errlen)) != CONT_OK)
        goto done;
    }
  st = cond_reduced (c, MG, KG, S->rayleigh ? NULL : CG);
done:
  free (KLN);
  free (MG);
  free (KG);
  free (CG);
  free (tmp);
  return st;
}

nsys_cond *
nsys_cond_alloc (const nsys *S, size_t nmodes, char *err, size_t errlen,
                 int *status)
{
  nsys_cond *c;
  int st;
  size_t n, np;
  if (err == NULL)
    errlen = 0;
  st = nsys_cond_applicable (S, err, errlen);
  if (st != CONT_OK)
    {
      if (status)
        *status = st;
      return NULL;
    }
  n = S->ndof;
  np = 1 + S->nparams;
  c = calloc (1, sizeof *c);
  if (c == NULL || (c->iN = malloc (2 * n * sizeof *c->iN)) == NULL)
    {
      free (c);
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  c->S = S;
  c->n = n;
  c->m = cond_mark (S, c->iN, c->iN + n);
  c->nl = n - c->m;
  memmove (c->iN + c->m, c->iN + n, c->nl * sizeof *c->iN);
  c->iL = c->iN + c->m;
  c->nm = nmodes;
  c->lam = malloc (c->nl * sizeof *c->lam);
  c->gam = calloc (c->nl, sizeof *c->gam);
  c->Phi = malloc (c->nl * c->nl * sizeof *c->Phi);
  c->Psi = malloc (c->nl * c->m * sizeof *c->Psi);
  c->Mx = malloc (c->nl * c->m * sizeof *c->Mx);
  c->Cx = calloc (c->nl * c->m, sizeof *c->Cx);
  c->fL = malloc ((2 * c->nl + c->m) * sizeof *c->fL);
  c->pkey = malloc (np * sizeof *c->pkey);
  c->hp1 = hb_plan_alloc (n, 1, 0, HB_ALL, &st);
  c->F1 = malloc (n * 3 * sizeof *c->F1);
  if (c->lam == NULL || c->gam == NULL || c->Phi == NULL || c->Psi == NULL
      || c->Mx == NULL || c->Cx == NULL || c->fL == NULL || c->pkey == NULL
      || c->hp1 == NULL || c->F1 == NULL)
    {
      st = CONT_ENOMEM;
      goto fail;
    }
  c->pf = c->fL + c->nl;
  c->cw = c->pf + c->nl;
  if ((st = cond_build (c, nmodes, err, errlen)) != CONT_OK
      || (st = nsys_hb_system (c->Sr, &c->inner)) != CONT_OK
      || (st = nsys_hb_system (S, &c->full)) != CONT_OK)
    goto fail;
  if (status)
    *status = CONT_OK;
  return c;
fail:
  nsys_cond_free (c);
  if (status)
    *status = st;
  return NULL;
}

/* ---- the reduced HB system ------------------------------------------- */

/* c_j(w) (m values into cw) and d_j(w) of mode j at parameters p. */
static double complex
cond_mode (const nsys_cond *c, const double p[], double w, size_t j,
           double complex *cw)
{
  size_t i, m = c->m;
  double g = c->gam[j], al = 0.0;
  if (c->S->rayleigh)
    {
      al = nsys_value_eval (c->S->alpha, p);
      g = al + nsys_value_eval (c->S->beta, p) * c->lam[j];
    }
  for (i = 0; i < m; i++)
    {
      double mx = c->Mx[j * m + i];
      double cx = c->S->rayleigh ? al * mx : c->Cx[j * m + i];
      cw[i] = -w * w * mx + I * w * cx;
    }
  return c->lam[j] - w * w + I * w * g;
}

static int
cond_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
          double K[], void *params)
{
  nsys_cond *c = params;
  return c->inner.mck (ndof, np, p, M, C, K, c->inner.params);
}

static int
cond_force (size_t ndof, size_t nt, const double theta[], const double q[],
            const double qd[], size_t np, const double p[], double f[],
            double df_dq[], double df_dqd[], void *params)
{
  nsys_cond *c = params;
  return c->inner.force (ndof, nt, theta, q, qd, np, p, f, df_dq, df_dqd,
                         c->inner.params);
}

/* dS of the dropped modes on harmonic k >= 1 in block form on the q_N
 * rows and columns: F_c += P a + R b, F_s += -R a + P b (dS = P + i R). */
static int
cond_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
            const double p[], double F[], double dF_dX[], void *params)
{
  nsys_cond *c = params;
  size_t n, nr = c->m + c->nm, m = c->m, jh, j, i, l;
  double complex *dS;
  if (hp == NULL || X == NULL || F == NULL || np < 1 + c->S->nparams
      || hb_plan_ndof (hp) != nr)
    return CONT_EINVAL;
  n = hb_plan_size (hp);
  memset (F, 0, n * sizeof *F);
  if (dF_dX != NULL)
    memset (dF_dX, 0, n * n * sizeof *dF_dX);
  dS = malloc (m * m * sizeof *dS);
  if (dS == NULL)
    return CONT_ENOMEM;
  for (jh = 0; jh < hb_plan_nharm (hp); jh++)
    {
      size_t k = hb_plan_harmonic (hp, jh), ic, is;
      double w = (double) k * omega;
      if (k == 0)
        continue;
      ic = hb_plan_index (hp, k, HB_COS, 0);
      is = hb_plan_index (hp, k, HB_SIN, 0);
      for (i = 0; i < m * m; i++)
        dS[i] = 0.0;
      for (j = c->nm; j < c->nl; j++)
        {
          double complex d = cond_mode (c, p, w, j, c->cw);
          for (i = 0; i < m; i++)
            for (l = 0; l < m; l++)
              dS[i * m + l] -= c->cw[i] * c->cw[l] / d;
        }
      for (i = 0; i < m; i++)
        for (l = 0; l < m; l++)
          {
            double P = creal (dS[i * m + l]), R = cimag (dS[i * m + l]);
            F[ic + i] += P * X[ic + l] + R * X[is + l];
            F[is + i] += -R * X[ic + l] + P * X[is + l];
            if (dF_dX != NULL)
              {
                dF_dX[(ic + i) * n + ic + l] = P;
                dF_dX[(ic + i) * n + is + l] = R;
                dF_dX[(is + i) * n + ic + l] = -R;
                dF_dX[(is + i) * n + is + l] = P;
              }
          }
    }
  free (dS);
  return 0;
}

/* F_L of harmonic 1 and Phi^T F_L at (omega, p), cached. */
static int
cond_forcing (nsys_cond *c, double omega, const double p[])
{
  size_t np = 1 + c->S->nparams, i, ic, is, nl = c->nl;
  double *re, *im, *pr;
  int st;
  if (c->pvalid && c->pkey[0] == omega
      && (np == 1 || memcmp (c->pkey + 1, p + 1, (np - 1) * sizeof *p) == 0))
    return CONT_OK;
  memset (c->F1, 0, 3 * c->n * sizeof *c->F1);
  st = c->full.excite (c->hp1, omega, np, p, c->F1, c->full.params);
  if (st != 0)
    return st;
  ic = hb_plan_index (c->hp1, 1, HB_COS, 0);
  is = hb_plan_index (c->hp1, 1, HB_SIN, 0);
  re = malloc (3 * nl * sizeof *re);
  if (re == NULL)
    return CONT_ENOMEM;
  im = re + nl;
  pr = im + nl;
  for (i = 0; i < nl; i++)
    {
      re[i] = c->F1[ic + c->iL[i]];
      im[i] = -c->F1[is + c->iL[i]];
      c->fL[i] = re[i] + I * im[i];
    }
  cblas_dgemv (CblasRowMajor, CblasTrans, (int) nl, (int) nl, 1.0, c->Phi,
               (int) nl, re, 1, 0.0, pr, 1);
  for (i = 0; i < nl; i++)
    c->pf[i] = pr[i];
  cblas_dgemv (CblasRowMajor, CblasTrans, (int) nl, (int) nl, 1.0, c->Phi,
               (int) nl, im, 1, 0.0, pr, 1);
  for (i = 0; i < nl; i++)
    c->pf[i] += I * pr[i];
  free (re);
  c->pkey[0] = omega;
  memcpy (c->pkey + 1, p + 1, (np - 1) * sizeof *p);
  c->pvalid = 1;
  return CONT_OK;
}

/* The reduced forcing on harmonic 1: q_N rows F_N + Psi^T F_L + dF, mode
 * rows Phi_j^T F_L (j < nm); as F_c = Re, F_s = -Im. */
static int
cond_excite (const hb_plan *hp, double omega, size_t np, const double p[],
             double Fex[], void *params)
{
  nsys_cond *c = params;
  size_t m = c->m, nl = c->nl, i, j, ic, is, ic1, is1;
  int st;
  if (hp == NULL || np < 1 + c->S->nparams
      || hb_plan_ndof (hp) != c->m + c->nm)
    return CONT_EINVAL;
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  if ((st = cond_forcing (c, omega, p)) != CONT_OK)
    return st;
  ic1 = hb_plan_index (c->hp1, 1, HB_COS, 0);
  is1 = hb_plan_index (c->hp1, 1, HB_SIN, 0);
  for (i = 0; i < m; i++)
    {
      double complex g = c->F1[ic1 + c->iN[i]] - I * c->F1[is1 + c->iN[i]];
      for (j = 0; j < nl; j++)
        g += c->Psi[j * m + i] * c->fL[j];
      Fex[ic + i] += creal (g);
      Fex[is + i] -= cimag (g);
    }
  for (j = 0; j < c->nm; j++)
    {
      Fex[ic + m + j] += creal (c->pf[j]);
      Fex[is + m + j] -= cimag (c->pf[j]);
    }
  for (j = c->nm; j < nl; j++)
    {
      double complex d = cond_mode (c, p, omega, j, c->cw), s;
      s = c->pf[j] / d;
      for (i = 0; i < m; i++)
        {
          double complex g = -c->cw[i] * s;
          Fex[ic + i] += creal (g);
          Fex[is + i] -= cimag (g);
        }
    }
  return 0;
}

int
nsys_cond_system (nsys_cond *c, hb_system *sys)
{
  if (c == NULL || sys == NULL)
    return CONT_EINVAL;
  *sys = c->inner;
  sys->mck = cond_mck;
  sys->force = c->inner.force ? cond_force : NULL;
  sys->fdres = cond_fdres;
  sys->fdres_jac = 1;
  sys->hill_d1 = NULL;
  sys->excite = cond_excite;
  sys->params = c;
  return CONT_OK;
}

size_t
nsys_cond_ndof (const nsys_cond *c)
{
  return c ? c->m + c->nm : 0;
}

size_t
nsys_cond_nnl (const nsys_cond *c)
{
  return c ? c->m : 0;
}

size_t
nsys_cond_nmodes (const nsys_cond *c)
{
  return c ? c->nm : 0;
}

const size_t *
nsys_cond_dofs (const nsys_cond *c)
{
  return c ? c->iN : NULL;
}

const nsys *
nsys_cond_reduced (const nsys_cond *c)
{
  return c ? c->Sr : NULL;
}

/* Q_L (re, im parts into Xf at the L rows of blocks bc, bs; bs = -1 for
 * the mean) from Q_N, the kept modal coordinates and the recovered ones. */
static void
cond_expand_block (nsys_cond *c, const double *XN, const double *XNs,
                   size_t k, double omega, const double p[], double *eta,
                   double *out_c, double *out_s)
{
  size_t m = c->m, nl = c->nl, i, j;
  double *er = eta, *ei = eta + nl, *tr = eta + 2 * nl;
  for (j = 0; j < c->nm; j++)
    {
      er[j] = XN[m + j];
      ei[j] = XNs ? -XNs[m + j] : 0.0;
    }
  for (j = c->nm; j < nl; j++)
    {
      double complex d, s = (k == 1) ? c->pf[j] : 0.0;
      if (k == 0)
        {
          er[j] = ei[j] = 0.0; /* c_j(0) = 0 and no static forcing */
          continue;
        }
      d = cond_mode (c, p, (double) k * omega, j, c->cw);
      for (i = 0; i < m; i++)
        s -= c->cw[i] * (XN[i] - I * XNs[i]);
      s /= d;
      er[j] = creal (s);
      ei[j] = cimag (s);
    }
  /* real part */
  cblas_dgemv (CblasRowMajor, CblasNoTrans, (int) nl, (int) nl, 1.0, c->Phi,
               (int) nl, er, 1, 0.0, tr, 1);
  cblas_dgemv (CblasRowMajor, CblasNoTrans, (int) nl, (int) m, 1.0, c->Psi,
               (int) m, XN, 1, 1.0, tr, 1);
  for (i = 0; i < nl; i++)
    out_c[c->iL[i]] = tr[i];
  for (i = 0; i < m; i++)
    out_c[c->iN[i]] = XN[i];
  if (XNs == NULL)
    return;
  cblas_dgemv (CblasRowMajor, CblasNoTrans, (int) nl, (int) nl, -1.0,
               c->Phi, (int) nl, ei, 1, 0.0, tr, 1);
  cblas_dgemv (CblasRowMajor, CblasNoTrans, (int) nl, (int) m, 1.0, c->Psi,
               (int) m, XNs, 1, 1.0, tr, 1);
  for (i = 0; i < nl; i++)
    out_s[c->iL[i]] = tr[i];
  for (i = 0; i < m; i++)
    out_s[c->iN[i]] = XNs[i];
}

int
nsys_cond_expand (nsys_cond *c, const hb_plan *hp, const double Xr[],
                  const double p[], double Xf[])
{
  size_t nr, n, jh;
  double *eta;
  int st;
  if (c == NULL || hp == NULL || Xr == NULL || p == NULL || Xf == NULL
      || hb_plan_ndof (hp) != c->m + c->nm)
    return CONT_EINVAL;
  nr = c->m + c->nm;
  n = c->n;
  if ((st = cond_forcing (c, p[0], p)) != CONT_OK)
    return st;
  eta = malloc (3 * c->nl * sizeof *eta);
  if (eta == NULL)
    return CONT_ENOMEM;
  for (jh = 0; jh < hb_plan_nharm (hp); jh++)
    {
      size_t k = hb_plan_harmonic (hp, jh);
      if (k == 0)
        {
          size_t i0 = hb_plan_index (hp, 0, HB_MEAN, 0);
          cond_expand_block (c, Xr + i0, NULL, 0, p[0], p, eta,
                             Xf + (i0 / nr) * n, NULL);
        }
      else
        {
          size_t ic = hb_plan_index (hp, k, HB_COS, 0);
          size_t is = hb_plan_index (hp, k, HB_SIN, 0);
          cond_expand_block (c, Xr + ic, Xr + is, k, p[0], p, eta,
                             Xf + (ic / nr) * n, Xf + (is / nr) * n);
        }
    }
  free (eta);
  return CONT_OK;
}

int
nsys_cond_full (nsys_cond *c, const hb_plan *hp, const double Xr[],
                const double p[], const hb_plan **hpf, const double **Xf)
{
  int st;
  if (c == NULL || hp == NULL)
    return CONT_EINVAL;
  if (c->hpF == NULL || hb_plan_nh (c->hpF) != hb_plan_nh (hp)
      || hb_plan_flags (c->hpF) != hb_plan_flags (hp))
    {
      hb_plan_free (c->hpF);
      free (c->XF);
      c->XF = NULL;
      c->hpF = hb_plan_alloc (c->n, hb_plan_nh (hp), 0, hb_plan_flags (hp),
                              &st);
      if (c->hpF == NULL)
        return st;
      c->XF = calloc (hb_plan_size (c->hpF), sizeof *c->XF);
      if (c->XF == NULL)
        return CONT_ENOMEM;
    }
  st = nsys_cond_expand (c, hp, Xr, p, c->XF);
  *hpf = c->hpF;
  *Xf = c->XF;
  return st;
}

int
nsys_cond_series (nsys_cond *c, const hb_plan *hpf, const double Xf[],
                  const double w[], const hb_plan **hpy, const double **Y)
{
  size_t nb, b, i;
  int st;
  if (c == NULL || hpf == NULL || Xf == NULL || w == NULL
      || hb_plan_ndof (hpf) != c->n)
    return CONT_EINVAL;
  if (c->hpY == NULL || hb_plan_nh (c->hpY) != hb_plan_nh (hpf)
      || hb_plan_flags (c->hpY) != hb_plan_flags (hpf))
    {
      hb_plan_free (c->hpY);
      free (c->XY);
      c->XY = NULL;
      c->hpY = hb_plan_alloc (1, hb_plan_nh (hpf), 0, hb_plan_flags (hpf),
                              &st);
      if (c->hpY == NULL)
        return st;
      c->XY = calloc (hb_plan_size (c->hpY), sizeof *c->XY);
      if (c->XY == NULL)
        return CONT_ENOMEM;
    }
  nb = hb_plan_size (c->hpY);
  for (b = 0; b < nb; b++)
    {
      double s = 0.0;
      for (i = 0; i < c->n; i++)
        s += w[i] * Xf[b * c->n + i];
      c->XY[b] = s;
    }
  *hpy = c->hpY;
  *Y = c->XY;
  return CONT_OK;
}

/* u = Phi^T w_L, v = w_N + Psi^T w_L for the weights w (into c->wu, c->wv),
 * recomputed when w changes. */
static int
cond_out_weights (nsys_cond *c, const double w[])
{
  size_t i, j, m = c->m, nl = c->nl;
  if (c->wu == NULL)
    {
      c->wu = malloc ((nl + m + c->n) * sizeof *c->wu);
      if (c->wu == NULL)
        return CONT_ENOMEM;
      c->wv = c->wu + nl;
      c->wkey = c->wv + m;
    }
  else if (memcmp (c->wkey, w, c->n * sizeof *w) == 0)
    return CONT_OK;
  memcpy (c->wkey, w, c->n * sizeof *w);
  for (j = 0; j < nl; j++)
    {
      double s = 0.0;
      for (i = 0; i < nl; i++)
        s += c->Phi[i * nl + j] * w[c->iL[i]];
      c->wu[j] = s;
    }
  for (j = 0; j < m; j++)
    {
      double s = w[c->iN[j]];
      for (i = 0; i < nl; i++)
        s += c->Psi[i * m + j] * w[c->iL[i]];
      c->wv[j] = s;
    }
  return CONT_OK;
}

int
nsys_cond_output (nsys_cond *c, const hb_plan *hp, const double Xr[],
                  const double p[], const double w[], const hb_plan **hpy,
                  const double **Y)
{
  size_t nr, jh, i, j, m, nl;
  int st;
  if (c == NULL || hp == NULL || Xr == NULL || p == NULL || w == NULL
      || hb_plan_ndof (hp) != c->m + c->nm)
    return CONT_EINVAL;
  nr = c->m + c->nm;
  m = c->m;
  nl = c->nl;
  if ((st = cond_out_weights (c, w)) != CONT_OK
      || (st = cond_forcing (c, p[0], p)) != CONT_OK)
    return st;
  if (c->hpY == NULL || hb_plan_nh (c->hpY) != hb_plan_nh (hp)
      || hb_plan_flags (c->hpY) != hb_plan_flags (hp))
    {
      hb_plan_free (c->hpY);
      free (c->XY);
      c->XY = NULL;
      c->hpY = hb_plan_alloc (1, hb_plan_nh (hp), 0, hb_plan_flags (hp), &st);
      if (c->hpY == NULL)
        return st;
      c->XY = calloc (hb_plan_size (c->hpY), sizeof *c->XY);
      if (c->XY == NULL)
        return CONT_ENOMEM;
    }
  for (jh = 0; jh < hb_plan_nharm (hp); jh++)
    {
      size_t k = hb_plan_harmonic (hp, jh);
      size_t ia = hb_plan_index (hp, k, k == 0 ? HB_MEAN : HB_COS, 0);
      size_t ib = k == 0 ? 0 : hb_plan_index (hp, k, HB_SIN, 0);
      const double *xa = Xr + ia, *xb = k == 0 ? NULL : Xr + ib;
      double complex y = 0.0;
      for (i = 0; i < m; i++)
        y += c->wv[i] * (xa[i] - (xb ? I * xb[i] : 0.0));
      for (j = 0; j < c->nm; j++)
        y += c->wu[j] * (xa[m + j] - (xb ? I * xb[m + j] : 0.0));
      if (k > 0)
        for (j = c->nm; j < nl; j++)
          {
            double complex d = cond_mode (c, p, (double) k * p[0], j, c->cw);
            double complex s = (k == 1) ? c->pf[j] : 0.0;
            if (c->wu[j] == 0.0)
              continue;
            for (i = 0; i < m; i++)
              s -= c->cw[i] * (xa[i] - I * xb[i]);
            y += c->wu[j] * s / d;
          }
      if (k == 0)
        c->XY[hb_plan_index (c->hpY, 0, HB_MEAN, 0)] = creal (y);
      else
        {
          c->XY[hb_plan_index (c->hpY, k, HB_COS, 0)] = creal (y);
          c->XY[hb_plan_index (c->hpY, k, HB_SIN, 0)] = -cimag (y);
        }
    }
  (void) nr;
  *hpy = c->hpY;
  *Y = c->XY;
  return CONT_OK;
}
