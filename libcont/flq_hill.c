/* libcont/flq_hill.c -- Floquet exponents by Hill's method.
 *
 * Part of isocont.  With dq(tau) = exp(lambda tau) phi(tau), phi periodic
 * on the full harmonic set, the variational equation
 *     M dq'' + (C + df/dq') dq' + (K + df/dq) dq = 0
 * becomes, after Galerkin projection in the layout of R (hb.h),
 *     (J + lambda D1 + lambda^2 D2) phi = 0,
 * since dq' = e^{lambda tau} (lambda phi + phi') and
 * dq'' = e^{lambda tau} (lambda^2 phi + 2 lambda phi' + phi''):
 *   J  = dR/dX                    (the terms in phi, phi', phi''),
 *   D1 = I (x) C + Galerkin(df/dq') + 2 omega (D (x) M),
 *   D2 = I (x) M,
 * where D is d/dtheta on the coefficients.  On harmonic k (cos/sin
 * blocks a_k, b_k) phi' has cos part k omega b_k and sin part
 * -k omega a_k, so the k-th block of D1 is [[C, 2 k omega M],
 * [-2 k omega M, C]] (plus the Galerkin term).
 *
 * The quadratic problem is linearised as z = [phi; lambda phi],
 *     A = [[0, I], [-D2^-1 J, -D2^-1 D1]],
 * D2 is factorised once per call (block by block when it is block
 * diagonal, as I (x) M is), and A (column-major, so that LAPACK's
 * eigenvectors are those of A) goes to dgeev, with eigenvectors only
 * when criterion (b) needs them.  Of the 2 nf eigenvalues -- the
 * exponents repeated as lambda + i k omega -- 2 ndof are selected:
 *   (a) smallest |Im lambda|;
 *   (b) smallest |centroid| of the eigenvector's displacement part on
 *       the complex harmonics -nh..nh (Guillot et al. 2020): with
 *       c_0 = mean, c_{+-k} = (a_k -+ i b_k) / 2, the centroid is
 *       sum_k k |c_k|^2 / sum_k |c_k|^2, and the copy lambda + i m omega
 *       has its centroid shifted by -m.
 * In both, a candidate that is a shifted copy lambda +- i omega of an
 * exponent already selected (the two copies of a negative real
 * multiplier sit at |Im lambda| = omega / 2) is skipped, once per
 * selected exponent.
 */
#include <float.h>
#include <math.h>
#include <string.h>
#include "flq_internal.h"

/* ---- Shared helpers -------------------------------------------------- */

void
flq_sort_by_re (size_t m, double re[], double im[])
{
  size_t i, j;
  for (i = 1; i < m; i++)
    {
      double r = re[i], s = im[i];
      j = i;
      while (j > 0 && (re[j - 1] < r || (re[j - 1] == r && im[j - 1] < s)))
        {
          re[j] = re[j - 1];
          im[j] = im[j - 1];
          j--;
        }
      re[j] = r;
      im[j] = s;
    }
}

/* 1 if lambda1 and lambda2 give the same multiplier: equal real parts and
 * imaginary parts equal modulo omega (within FLQ_SAME_TOL). */
int
flq_same_exponent (double re1, double im1, double re2, double im2,
                   double omega)
{
  double tol = FLQ_SAME_TOL
               * (1.0 + omega + fmax (hypot (re1, im1), hypot (re2, im2)));
  double d = im1 - im2;
  double m = nearbyint (d / omega);
  return fabs (re1 - re2) <= tol && fabs (d - m * omega) <= tol;
}

/* 1 if lambda1 = lambda2 + i m omega with m != 0 (within tolerance). */
static int
shifted_copy (double re1, double im1, double re2, double im2, double omega)
{
  double d = im1 - im2;
  if (nearbyint (d / omega) == 0.0)
    return 0;
  return flq_same_exponent (re1, im1, re2, im2, omega);
}

void
flq_multipliers (size_t m, const double re[], const double im[], double T,
                 double mu_re[], double mu_im[])
{
  size_t i;
  for (i = 0; i < m; i++)
    {
      double r = exp (re[i] * T);
      mu_re[i] = r * cos (im[i] * T);
      mu_im[i] = r * sin (im[i] * T);
    }
}

/* ---- Selection -------------------------------------------------------- */

/* Orders the nc candidates by ascending key (stable insertion sort) and
 * keeps the first nexp distinct exponents in out_re/out_im. */
static void
select_exponents (flq_workspace *w, double omega, double out_re[],
                  double out_im[])
{
  size_t nc = w->nc, i, j, s, nsel = 0;
  size_t *ord = w->order;
  const double *key = w->key;

  for (i = 0; i < nc; i++)
    {
      size_t v = i;
      j = i;
      while (j > 0 && key[ord[j - 1]] > key[v])
        {
          ord[j] = ord[j - 1];
          j--;
        }
      ord[j] = v;
    }
  for (i = 0; i < nc && nsel < w->nexp; i++)
    {
      double lr = w->wr[ord[i]], li = w->wi[ord[i]];
      int dup = 0;
      for (s = 0; s < nsel; s++)
        if (!w->paired[s] && shifted_copy (lr, li, out_re[s], out_im[s], omega))
          {
            w->paired[s] = 1;
            dup = 1;
            break;
          }
      if (dup)
        continue;
      out_re[nsel] = lr;
      out_im[nsel] = li;
      w->paired[nsel] = 0;
      nsel++;
    }
}

/* Centroid of eigenvector j's displacement part on harmonics -nh..nh. */
static double
centroid (const flq_workspace *w, size_t j)
{
  const size_t nc = w->nc, ndof = w->ndof, nh = w->nh;
  const double *vre, *vim;
  double sign = 1.0, num = 0.0, den = 0.0;
  size_t i, k;

  if (w->wi[j] > 0.0)
    {
      vre = w->vr + j * nc;
      vim = w->vr + (j + 1) * nc;
    }
  else if (w->wi[j] < 0.0)
    {
      vre = w->vr + (j - 1) * nc;
      vim = w->vr + j * nc;
      sign = -1.0;
    }
  else
    {
      vre = w->vr + j * nc;
      vim = NULL;
    }

  for (i = 0; i < ndof; i++)
    {
      size_t r = w->imean[i];
      double x = vre[r], y = vim ? sign * vim[r] : 0.0;
      den += x * x + y * y;
    }
  for (k = 1; k <= nh; k++)
    for (i = 0; i < ndof; i++)
      {
        size_t rc = w->icos[(k - 1) * ndof + i];
        size_t rs = w->isin[(k - 1) * ndof + i];
        double ar = vre[rc], ai = vim ? sign * vim[rc] : 0.0;
        double br = vre[rs], bi = vim ? sign * vim[rs] : 0.0;
        /* 2 c_k = a - i b, 2 c_-k = a + i b */
        double pr = ar + bi, pi = ai - br;
        double mr = ar - bi, mi = ai + br;
        double wp = 0.25 * (pr * pr + pi * pi);
        double wm = 0.25 * (mr * mr + mi * mi);
        num += (double) k * (wp - wm);
        den += wp + wm;
      }
  return den > 0.0 ? num / den : 0.0;
}

/* ---- D2^-1 [J D1] ------------------------------------------------------ */

static int
is_block_diagonal (const double D2[], size_t nf, size_t ndof)
{
  size_t r, c;
  for (r = 0; r < nf; r++)
    for (c = 0; c < nf; c++)
      if (r / ndof != c / ndof && D2[r * nf + c] != 0.0)
        return 0;
  return 1;
}

/* dgetrf on an m x m column-major matrix; CONT_ESING also for pivots
 * negligible against scale (the largest entry of the whole D2). */
static int
lu_factor (double a[], size_t m, lapack_int ipiv[], double scale)
{
  lapack_int info;
  double umin = HUGE_VAL;
  size_t i;
  info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) m,
                              (lapack_int) m, a, (lapack_int) m, ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0 || !(scale > 0.0))
    return CONT_ESING;
  for (i = 0; i < m; i++)
    umin = fmin (umin, fabs (a[i + i * m]));
  if (umin <= 16.0 * DBL_EPSILON * scale)
    return CONT_ESING;
  return CONT_OK;
}

static int
solve_d2 (flq_workspace *w, const double J[], const double D1[],
          const double D2[])
{
  const size_t nf = w->nf, nc = w->nc, ndof = w->ndof;
  size_t r, c;
  lapack_int info;
  double scale = 0.0;
  int st;

  for (r = 0; r < nf * nf; r++)
    scale = fmax (scale, fabs (D2[r]));
  for (c = 0; c < nf; c++)
    for (r = 0; r < nf; r++)
      {
        w->B[r + c * nf] = J[r * nf + c];
        w->B[r + (c + nf) * nf] = D1[r * nf + c];
      }

  if (is_block_diagonal (D2, nf, ndof))
    {
      size_t b, nb = nf / ndof;
      for (b = 0; b < nb; b++)
        {
          size_t r0 = b * ndof;
          double *lub = w->lu + b * ndof * ndof;
          for (c = 0; c < ndof; c++)
            for (r = 0; r < ndof; r++)
              lub[r + c * ndof] = D2[(r0 + r) * nf + r0 + c];
          st = lu_factor (lub, ndof, w->ipiv + r0, scale);
          if (st != CONT_OK)
            return st;
          info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N',
                                      (lapack_int) ndof, (lapack_int) nc, lub,
                                      (lapack_int) ndof, w->ipiv + r0,
                                      w->B + r0, (lapack_int) nf);
          if (info != 0)
            return CONT_ELAPACK;
        }
      return CONT_OK;
    }

  for (c = 0; c < nf; c++)
    for (r = 0; r < nf; r++)
      w->lu[r + c * nf] = D2[r * nf + c];
  st = lu_factor (w->lu, nf, w->ipiv, scale);
  if (st != CONT_OK)
    return st;
  info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N', (lapack_int) nf,
                              (lapack_int) nc, w->lu, (lapack_int) nf,
                              w->ipiv, w->B, (lapack_int) nf);
  return info == 0 ? CONT_OK : CONT_ELAPACK;
}

static int
all_finite (const double a[], size_t m)
{
  size_t i;
  for (i = 0; i < m; i++)
    if (!isfinite (a[i]))
      return 0;
  return 1;
}

/* ---- flq_hill ----------------------------------------------------------- */

int
flq_hill (flq_workspace *w, const hb_plan *hp, const double J[],
          const double D1[], const double D2[], double omega,
          unsigned method, double tol, flq_result *res)
{
  size_t nf, nc, ndof, nexp, r, c, i, k;
  int st, want_a, want_b;
  lapack_int info;
  double dummy = 0.0, T;
  const double *re, *im;

  if (w == NULL || hp == NULL || J == NULL || D1 == NULL || D2 == NULL
      || res == NULL)
    return CONT_EINVAL;
  if (!(omega > 0.0) || !isfinite (omega) || !(tol >= 0.0) || !isfinite (tol)
      || method == 0 || (method & ~(unsigned) FLQ_BOTH) != 0)
    return CONT_EINVAL;
  nf = w->nf;
  nc = w->nc;
  ndof = w->ndof;
  nexp = w->nexp;
  if (hb_plan_ndof (hp) != ndof || hb_plan_nh (hp) != w->nh
      || hb_plan_flags (hp) != HB_ALL || hb_plan_size (hp) != nf)
    return CONT_EINVAL;
  if (!all_finite (J, nf * nf) || !all_finite (D1, nf * nf)
      || !all_finite (D2, nf * nf))
    return CONT_ENAN;

  want_a = (method & FLQ_IMAG) != 0;
  want_b = (method & FLQ_VECTOR) != 0;

  if (want_b)
    {
      for (i = 0; i < ndof; i++)
        {
          w->imean[i] = hb_plan_index (hp, 0, HB_MEAN, i);
          if (w->imean[i] >= nf)
            return CONT_EINVAL;
          for (k = 1; k <= w->nh; k++)
            {
              size_t a = hb_plan_index (hp, k, HB_COS, i);
              size_t b = hb_plan_index (hp, k, HB_SIN, i);
              if (a >= nf || b >= nf)
                return CONT_EINVAL;
              w->icos[(k - 1) * ndof + i] = a;
              w->isin[(k - 1) * ndof + i] = b;
            }
        }
    }

  st = solve_d2 (w, J, D1, D2);
  if (st != CONT_OK)
    return st;

  memset (w->A, 0, nc * nc * sizeof (double));
  for (i = 0; i < nf; i++)
    w->A[i + (nf + i) * nc] = 1.0;
  for (c = 0; c < nc; c++)
    for (r = 0; r < nf; r++)
      w->A[(nf + r) + c * nc] = -w->B[r + c * nf];

  info = LAPACKE_dgeev_work (LAPACK_COL_MAJOR, 'N', want_b ? 'V' : 'N',
                             (lapack_int) nc, w->A, (lapack_int) nc, w->wr,
                             w->wi, &dummy, 1, want_b ? w->vr : &dummy,
                             want_b ? (lapack_int) nc : 1, w->work, w->lwork);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    return CONT_ENOCONV;
  if (!all_finite (w->wr, nc) || !all_finite (w->wi, nc))
    return CONT_ENAN;

  if (want_a)
    {
      for (i = 0; i < nc; i++)
        w->key[i] = fabs (w->wi[i]);
      select_exponents (w, omega, w->re_a, w->im_a);
      flq_sort_by_re (nexp, w->re_a, w->im_a);
    }
  if (want_b)
    {
      for (i = 0; i < nc; i++)
        w->key[i] = fabs (centroid (w, i));
      select_exponents (w, omega, w->re_b, w->im_b);
      flq_sort_by_re (nexp, w->re_b, w->im_b);
    }

  res->disagree = 0;
  if (want_a && want_b)
    {
      size_t j;
      for (j = 0; j < nexp; j++)
        w->paired[j] = 0;
      for (i = 0; i < nexp && !res->disagree; i++)
        {
          int found = 0;
          for (j = 0; j < nexp; j++)
            if (!w->paired[j]
                && flq_same_exponent (w->re_a[i], w->im_a[i], w->re_b[j],
                                      w->im_b[j], omega))
              {
                w->paired[j] = 1;
                found = 1;
                break;
              }
          if (!found)
            res->disagree = 1;
        }
    }

  re = want_a ? w->re_a : w->re_b;
  im = want_a ? w->im_a : w->im_b;
  T = 2.0 * M_PI / omega;
  flq_multipliers (nexp, re, im, T, w->mu_re, w->mu_im);

  res->nexp = nexp;
  res->re = re;
  res->im = im;
  res->re_b = want_b ? w->re_b : NULL;
  res->im_b = want_b ? w->im_b : NULL;
  res->mu_re = w->mu_re;
  res->mu_im = w->mu_im;
  res->nunstable = 0;
  res->max_re = -HUGE_VAL;
  for (i = 0; i < nexp; i++)
    {
      if (re[i] > tol)
        res->nunstable++;
      res->max_re = fmax (res->max_re, re[i]);
    }
  return CONT_OK;
}

int
flq_hill_model (flq_workspace *w, hb_model *hm, const double X[],
                const double p[], unsigned method, double tol,
                flq_result *res)
{
  const hb_system *sys;
  const double *J, *D1, *D2;
  size_t nf = 0;
  int st;

  if (w == NULL || hm == NULL || X == NULL || p == NULL || res == NULL)
    return CONT_EINVAL;
  sys = hb_model_system (hm);
  if (sys == NULL || sys->iomega >= sys->np)
    return CONT_EINVAL;
  st = hb_model_hill_matrices (hm, X, p, &J, &D1, &D2, &nf);
  if (st != CONT_OK)
    return st < 0 ? st : CONT_EMODEL;
  if (nf != w->nf)
    return CONT_EINVAL;
  return flq_hill (w, hb_model_full_plan (hm), J, D1, D2, p[sys->iomega],
                   method, tol, res);
}
