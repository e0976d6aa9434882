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
 * selected exponent.  The selected exponents are reported on the principal
 * strip, Im lambda in (-omega/2, omega/2] (the multipliers do not change),
 * as flq_monodromy reports them.
 * When the rows of J, D1, D2 split into uncoupled sets (the harmonics of
 * a linear system, independent DOFs; see FLQ_DECOUPLE_TOL), each set is
 * solved on its own: the union of their spectra is the spectrum of the
 * whole.  When they split into exactly the even and the odd harmonics
 * (a symmetric orbit), the two spectra are copies of each other shifted
 * by i omega and only the set holding harmonic nh is solved (see
 * parity_split): a 16-square companion instead of a 30-square one for
 * the Duffing oscillator at H = 7, a quarter of the dgeev time.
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

void
flq_fill_result (flq_workspace *w, size_t nexp, const double re[],
                 const double im[], const double re_b[], const double im_b[],
                 double T, double tol, flq_result *res)
{
  size_t i;
  flq_multipliers (nexp, re, im, T, w->mu_re, w->mu_im);
  res->nexp = nexp;
  res->re = re;
  res->im = im;
  res->re_b = re_b;
  res->im_b = im_b;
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
}

/* ---- Selection -------------------------------------------------------- */

/* Orders the nc candidates by ascending key (stable insertion sort) and
 * keeps the first nexp distinct exponents in out_re/out_im. */
static void
select_exponents (flq_workspace *w, size_t nc, double omega, double out_re[],
                  double out_im[])
{
  size_t i, j, s, nsel = 0;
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

/* Centroid on harmonics -nh..nh of the full-set vector (sre + i sim). */
static double
centroid (const flq_workspace *w)
{
  const size_t ndof = w->ndof, nh = w->nh;
  const double *vre = w->sre, *vim = w->sim;
  double num = 0.0, den = 0.0;
  size_t i, k;

  for (i = 0; i < ndof; i++)
    {
      size_t r = w->imean[i];
      den += vre[r] * vre[r] + vim[r] * vim[r];
    }
  for (k = 1; k <= nh; k++)
    for (i = 0; i < ndof; i++)
      {
        size_t rc = w->icos[(k - 1) * ndof + i];
        size_t rs = w->isin[(k - 1) * ndof + i];
        double ar = vre[rc], ai = vim[rc], br = vre[rs], bi = vim[rs];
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

/* Scatters the displacement part of eigenvector j of a component (rows
 * R[0..m-1], companion order 2m, vectors vr with leading dimension 2m,
 * imaginary parts wi) into w->sre, w->sim. */
static void
scatter (flq_workspace *w, const size_t R[], size_t m, const double vr[],
         const double wi[], size_t j)
{
  const size_t ld = 2 * m;
  const double *vre, *vim = NULL;
  double sign = 1.0;
  size_t i;

  if (wi[j] > 0.0)
    {
      vre = vr + j * ld;
      vim = vr + (j + 1) * ld;
    }
  else if (wi[j] < 0.0)
    {
      vre = vr + (j - 1) * ld;
      vim = vr + j * ld;
      sign = -1.0;
    }
  else
    vre = vr + j * ld;
  for (i = 0; i < m; i++)
    {
      w->sre[R[i]] = vre[i];
      w->sim[R[i]] = vim ? sign * vim[i] : 0.0;
    }
}

/* ---- Decoupled components ---------------------------------------------- */

static size_t
uf_find (size_t parent[], size_t a)
{
  while (parent[a] != a)
    {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
  return a;
}

static double
max_abs (const double a[], size_t m)
{
  double v = 0.0;
  size_t i;
  for (i = 0; i < m; i++)
    v = fmax (v, fabs (a[i]));
  return v;
}

/* Groups the nf rows into components of the coupling graph of J, D1, D2:
 * w->rows[w->cstart[c] .. w->cstart[c+1]-1], rows in increasing order
 * within a component.  Returns the number of components. */
static size_t
components (flq_workspace *w, const double J[], const double D1[],
            const double D2[])
{
  const size_t nf = w->nf;
  const double tj = FLQ_DECOUPLE_TOL * max_abs (J, nf * nf);
  const double t1 = FLQ_DECOUPLE_TOL * max_abs (D1, nf * nf);
  const double t2 = FLQ_DECOUPLE_TOL * max_abs (D2, nf * nf);
  size_t *parent = w->parent, r, c, ncomp = 0, pos;

  for (r = 0; r < nf; r++)
    parent[r] = r;
  for (r = 0; r < nf; r++)
    for (c = r + 1; c < nf; c++)
      {
        size_t rc = r * nf + c, cr = c * nf + r;
        if (fabs (J[rc]) > tj || fabs (J[cr]) > tj || fabs (D1[rc]) > t1
            || fabs (D1[cr]) > t1 || fabs (D2[rc]) > t2 || fabs (D2[cr]) > t2)
          {
            size_t a = uf_find (parent, r), b = uf_find (parent, c);
            if (a != b)
              parent[a < b ? b : a] = a < b ? a : b;
          }
      }
  /* Roots are the smallest row of their component; list components in
   * the order of their roots, rows in increasing order. */
  for (r = 0; r < nf; r++)
    parent[r] = uf_find (parent, r);
  pos = 0;
  for (r = 0; r < nf; r++)
    if (parent[r] == r)
      {
        w->cstart[ncomp++] = pos;
        for (c = r; c < nf; c++)
          if (parent[c] == r)
            w->rows[pos++] = c;
      }
  w->cstart[ncomp] = pos;
  return ncomp;
}

/* ---- One component: D2^-1 [J D1], companion, dgeev ----------------------- */

/* 1 if the m entries of a are all finite. */
static int
all_finite (const double a[], size_t m)
{
  size_t i;
  for (i = 0; i < m; i++)
    if (!isfinite (a[i]))
      return 0;
  return 1;
}


static int
is_block_diagonal (const double a[], size_t m, size_t b)
{
  size_t r, c;
  if (m % b != 0)
    return 0;
  for (c = 0; c < m; c++)
    for (r = 0; r < m; r++)
      if (r / b != c / b && a[r + c * m] != 0.0)
        return 0;
  return 1;
}

/* dgetrf on an m x m column-major matrix (leading dimension lda);
 * CONT_ESING also for pivots negligible against scale (the largest entry
 * of the whole D2). */
static int
lu_factor (double a[], size_t m, size_t lda, lapack_int ipiv[], double scale)
{
  lapack_int info;
  double umin = HUGE_VAL;
  size_t i;
  info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) m,
                              (lapack_int) m, a, (lapack_int) lda, ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0 || !(scale > 0.0))
    return CONT_ESING;
  for (i = 0; i < m; i++)
    umin = fmin (umin, fabs (a[i + i * lda]));
  if (umin <= 16.0 * DBL_EPSILON * scale)
    return CONT_ESING;
  return CONT_OK;
}

/* Factorises D2 on the rows R[0..m-1] (block by block when it is block
 * diagonal in ndof blocks) into w->lu and, if B != NULL, overwrites the
 * m x 2m column-major B by D2_c^-1 B. */
static int
factor_d2 (flq_workspace *w, const size_t R[], size_t m, const double D2[],
           double scale2, double B[])
{
  const size_t nf = w->nf, ndof = w->ndof, mc = 2 * m;
  double *lu = w->lu;
  size_t r, c;
  lapack_int info;
  int st;

  for (c = 0; c < m; c++)
    for (r = 0; r < m; r++)
      lu[r + c * m] = D2[R[r] * nf + R[c]];
  if (is_block_diagonal (lu, m, ndof))
    {
      size_t b, nb = m / ndof;
      for (b = 0; b < nb; b++)
        {
          size_t r0 = b * ndof;
          double *blk = lu + r0 + r0 * m;
          st = lu_factor (blk, ndof, m, w->ipiv + r0, scale2);
          if (st != CONT_OK)
            return st;
          if (B == NULL)
            continue;
          info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N',
                                      (lapack_int) ndof, (lapack_int) mc, blk,
                                      (lapack_int) m, w->ipiv + r0, B + r0,
                                      (lapack_int) m);
          if (info != 0)
            return CONT_ELAPACK;
        }
      return CONT_OK;
    }
  st = lu_factor (lu, m, m, w->ipiv, scale2);
  if (st != CONT_OK || B == NULL)
    return st;
  info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N', (lapack_int) m,
                              (lapack_int) mc, lu, (lapack_int) m, w->ipiv,
                              B, (lapack_int) m);
  return info == 0 ? CONT_OK : CONT_ELAPACK;
}

/* Eigenvalues (appended at wr/wi + off) and, if want_b, centroids of the
 * component with rows R[0..m-1]. */
static int
solve_component (flq_workspace *w, const size_t R[], size_t m,
                 const double J[], const double D1[], const double D2[],
                 double scale2, int want_b, size_t off)
{
  const size_t nf = w->nf, mc = 2 * m;
  double *B = w->B, dummy = 0.0;
  size_t r, c, i;
  lapack_int info;
  int st;

  /* B = [J_c D1_c] (m x 2m), lu = D2_c (m x m), column-major */
  for (c = 0; c < m; c++)
    for (r = 0; r < m; r++)
      {
        size_t g = R[r] * nf + R[c];
        B[r + c * m] = J[g];
        B[r + (c + m) * m] = D1[g];
      }
  st = factor_d2 (w, R, m, D2, scale2, B);
  if (st != CONT_OK)
    return st;

  /* A = [[0, I], [-B]] (2m x 2m), column-major */
  memset (w->A, 0, mc * mc * sizeof (double));
  for (i = 0; i < m; i++)
    w->A[i + (m + i) * mc] = 1.0;
  for (c = 0; c < mc; c++)
    for (r = 0; r < m; r++)
      w->A[(m + r) + c * mc] = -B[r + c * m];

  /* D2_c^-1 may overflow although D2 is finite (a mass near the smallest
   * double): dgeev must never see inf or NaN (it may then write out of
   * bounds) */
  if (!all_finite (w->A, mc * mc))
    return CONT_ENAN;
  info = LAPACKE_dgeev_work (LAPACK_COL_MAJOR, 'N', want_b ? 'V' : 'N',
                             (lapack_int) mc, w->A, (lapack_int) mc,
                             w->wr + off, w->wi + off, &dummy, 1,
                             want_b ? w->vr : &dummy,
                             want_b ? (lapack_int) mc : 1, w->work, w->lwork);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    return CONT_ENOCONV;
  if (want_b)
    {
      for (i = 0; i < nf; i++)
        w->sre[i] = w->sim[i] = 0.0;
      for (i = 0; i < mc; i++)
        {
          scatter (w, R, m, w->vr, w->wi + off, i);
          w->cent[off + i] = centroid (w);
        }
    }
  return CONT_OK;
}

/* Imaginary parts to the principal strip (-omega/2, omega/2]; those
 * within rounding of a multiple of omega become exactly 0 (the copies
 * lambda + i k omega of a real exponent). */
static void
canonical (size_t m, const double re[], double im[], double omega)
{
  size_t i;
  for (i = 0; i < m; i++)
    {
      double k = nearbyint (im[i] / omega), d = im[i] - k * omega;
      if (d <= -0.5 * omega)
        d += omega;
      if (fabs (d) <= 16.0 * DBL_EPSILON * (fabs (im[i]) + fabs (re[i]) + omega))
        d = 0.0;
      im[i] = d;
    }
}

/* 1 if the two components are exactly the rows of the even harmonics
 * (with the mean) and of the odd harmonics (a symmetric orbit of a
 * system odd under q -> -q, theta -> theta + pi); then component 0 is the
 * even set (it holds row imean[0], the smallest).  The spectrum on the
 * odd harmonics is that on the even ones shifted by i omega (multiply the
 * eigenvector by e^{i theta}), so either set alone carries every exponent
 * once per 2 omega.  flq_hill solves the set that holds the top harmonic
 * nh: an exponent whose eigenvector lives on the other set appears there
 * shifted by one harmonic, resolved up to nh - 1 as in the other set
 * itself, while one of its own keeps the full resolution. */
static int
parity_split (const flq_workspace *w, size_t ncomp)
{
  const size_t ndof = w->ndof, nh = w->nh;
  size_t i, k, r, n0;
  if (ncomp != 2)
    return 0;
  n0 = w->cstart[1];
  if (n0 != ndof * (1 + 2 * (nh / 2)))
    return 0;
  for (i = 0; i < ndof; i++)
    for (k = 0; k <= nh; k++)
      {
        size_t idx[2];
        int nk = 0, t;
        if (k == 0)
          idx[nk++] = w->imean[i];
        else
          {
            idx[nk++] = w->icos[(k - 1) * ndof + i];
            idx[nk++] = w->isin[(k - 1) * ndof + i];
          }
        for (t = 0; t < nk; t++)
          {
            int in0 = 0;
            for (r = 0; r < n0; r++)
              if (w->rows[r] == idx[t])
                in0 = 1;
            if (in0 != (k % 2 == 0))
              return 0;
          }
      }
  return 1;
}

/* ---- flq_hill ----------------------------------------------------------- */

/* The rows of the mean, cos and sin coefficients of every DOF and
 * harmonic on the full plan hp.  Returns CONT_OK or CONT_EINVAL. */
static int
index_map (flq_workspace *w, const hb_plan *hp)
{
  size_t i, k, ndof = w->ndof, nf = w->nf;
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
  return CONT_OK;
}

/* The candidate exponents of every decoupled component into wr, wi (and
 * the centroids if want_b); *ncand their count. */
static int
solve_components (flq_workspace *w, const double J[], const double D1[],
                  const double D2[], int want_b, size_t *ncand)
{
  double scale2 = max_abs (D2, w->nf * w->nf);
  size_t ncomp = components (w, J, D1, D2), comp;
  int st;
  if (parity_split (w, ncomp))
    {
      /* one parity suffices: the one with the top harmonic nh (the other
       * is only checked for a singular D2) */
      size_t use = w->nh % 2, other = 1 - use;
      size_t c0 = w->cstart[use], m = w->cstart[use + 1] - c0;
      st = factor_d2 (w, w->rows + w->cstart[other],
                      w->cstart[other + 1] - w->cstart[other], D2, scale2,
                      NULL);
      if (st != CONT_OK)
        return st;
      st = solve_component (w, w->rows + c0, m, J, D1, D2, scale2, want_b, 0);
      if (st != CONT_OK)
        return st;
      *ncand = 2 * m;
      return CONT_OK;
    }
  for (comp = 0; comp < ncomp; comp++)
    {
      size_t c0 = w->cstart[comp], m = w->cstart[comp + 1] - c0;
      st = solve_component (w, w->rows + c0, m, J, D1, D2, scale2, want_b,
                            2 * c0);
      if (st != CONT_OK)
        return st;
    }
  *ncand = 2 * w->nf;
  return CONT_OK;
}

/* The nexp exponents of the ncand candidates with the smallest |key|
 * into re, im: canonical and sorted by real part. */
static void
select_set (flq_workspace *w, size_t ncand, const double key[], double omega,
            double re[], double im[])
{
  size_t i;
  for (i = 0; i < ncand; i++)
    w->key[i] = fabs (key[i]);
  select_exponents (w, ncand, omega, re, im);
  canonical (w->nexp, re, im, omega);
  flq_sort_by_re (w->nexp, re, im);
}

/* 1 if the sets of criteria (a) and (b) differ (an exponent of (a) with no
 * partner left in (b)). */
static int
sets_disagree (flq_workspace *w, double omega)
{
  size_t i, j, nexp = w->nexp;
  for (j = 0; j < nexp; j++)
    w->paired[j] = 0;
  for (i = 0; i < nexp; i++)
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
        return 1;
    }
  return 0;
}

int
flq_hill (flq_workspace *w, const hb_plan *hp, const double J[],
          const double D1[], const double D2[], double omega,
          unsigned method, double tol, flq_result *res)
{
  size_t nf, ncand;
  int st, want_a, want_b;

  if (w == NULL || hp == NULL || J == NULL || D1 == NULL || D2 == NULL
      || res == NULL)
    return CONT_EINVAL;
  if (!(omega > 0.0) || !isfinite (omega) || !(tol >= 0.0) || !isfinite (tol)
      || method == 0 || (method & ~(unsigned) FLQ_BOTH) != 0)
    return CONT_EINVAL;
  nf = w->nf;
  if (hb_plan_ndof (hp) != w->ndof || hb_plan_nh (hp) != w->nh
      || hb_plan_flags (hp) != HB_ALL || hb_plan_size (hp) != nf)
    return CONT_EINVAL;
  if (!all_finite (J, nf * nf) || !all_finite (D1, nf * nf)
      || !all_finite (D2, nf * nf))
    return CONT_ENAN;

  want_a = (method & FLQ_IMAG) != 0;
  want_b = (method & FLQ_VECTOR) != 0;
  st = index_map (w, hp);
  if (st != CONT_OK)
    return st;
  st = solve_components (w, J, D1, D2, want_b, &ncand);
  if (st != CONT_OK)
    return st;
  if (!all_finite (w->wr, ncand) || !all_finite (w->wi, ncand))
    return CONT_ENAN;
  if (want_a)
    select_set (w, ncand, w->wi, omega, w->re_a, w->im_a);
  if (want_b)
    select_set (w, ncand, w->cent, omega, w->re_b, w->im_b);
  res->disagree = want_a && want_b && sets_disagree (w, omega);
  flq_fill_result (w, w->nexp, want_a ? w->re_a : w->re_b,
                   want_a ? w->im_a : w->im_b, want_b ? w->re_b : NULL,
                   want_b ? w->im_b : NULL, 2.0 * M_PI / omega, tol, res);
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
