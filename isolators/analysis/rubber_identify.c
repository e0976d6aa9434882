/* isolators/analysis/rubber_identify.c -- elastomer properties from measured
 * y(t), F(t) records and the fits of k_dyn(U), eta(U) (SPEC §8; the
 * equations are stated in rubber_identify.h).
 *
 * Part of isocont.  Per test:
 *   1. frequency of y: mean crossings with hysteresis give a first
 *      estimate f0; golden-section search of the least-squares residual
 *      of y on {1, cos 2 pi k f t, sin 2 pi k f t, k = 1..nharm} in
 *      f0 (1 +- w), w = min(0.03, 0.5 / periods), refines it;
 *   2. the same linear least squares (GSL multifit) on y and on F;
 *   3. complex amplitudes Y^ = c_y - i s_y, F^ = c_F - i s_F of the
 *      fundamental of y (harmonic 2 of omega), k* = F^/Y^ =
 *      k_dyn (1 + i eta), with standard errors from the rms residuals;
 *   4. U from the fitted (noise-free) y: U^2 = 2 (<(y + L0)^2> - a^2)
 *      with <(y + L0)^2> = (Y0 + L0)^2 + sum_k (c_k^2 + s_k^2)/2.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_vector.h>

#include "rubber_identify.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* golden-section iterations for the frequency (bracket shrinks by
 * 0.618^50 ~ 4e-11) */
#define RID_GOLDEN_ITER 50
/* crossing hysteresis, in standard deviations of y */
#define RID_HYST 0.3
#define RID_MAX_ETA_DEG 4
/* smallest relative standard error assigned to a test (round-off) */
#define RID_SIGMA_FLOOR 1e-12

struct iso_rubber_id
{
  size_t nmax, nharm, np;
  gsl_matrix *A;     /* nmax x np design                */
  gsl_vector *b;     /* nmax: right-hand side           */
  gsl_vector *c;     /* np coefficients                 */
  gsl_matrix *cov;   /* np x np                          */
  gsl_multifit_linear_workspace *ws;
  double *tt;        /* nmax: times relative to t[0]    */
};

void
iso_rubber_id_free (iso_rubber_id *w)
{
  if (!w)
    return;
  gsl_matrix_free (w->A);
  gsl_vector_free (w->b);
  gsl_vector_free (w->c);
  gsl_matrix_free (w->cov);
  if (w->ws)
    gsl_multifit_linear_free (w->ws);
  free (w->tt);
  free (w);
}

iso_rubber_id *
iso_rubber_id_alloc (size_t nmax, size_t nharm, int *status)
{
  iso_rubber_id *w;
  size_t np = 1 + 2 * nharm, pmax;
  if (status)
    *status = CONT_EINVAL;
  if (nharm < 1 || nmax < 2 * np + 2)
    return NULL;
  pmax = np > RID_MAX_ETA_DEG + 1 ? np : RID_MAX_ETA_DEG + 1;
  /* GSL computes nmax pmax doubles without an overflow check */
  if (nmax > SIZE_MAX / sizeof (double) / pmax)
    return NULL;
  w = calloc (1, sizeof *w);
  if (!w)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  w->nmax = nmax;
  w->nharm = nharm;
  w->np = np;
  w->A = gsl_matrix_alloc (nmax, pmax);
  w->b = gsl_vector_alloc (nmax);
  w->c = gsl_vector_alloc (pmax);
  w->cov = gsl_matrix_alloc (pmax, pmax);
  w->ws = gsl_multifit_linear_alloc (nmax, pmax);
  w->tt = malloc (nmax * sizeof *w->tt);
  if (!w->A || !w->b || !w->c || !w->cov || !w->ws || !w->tt)
    {
      iso_rubber_id_free (w);
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  if (status)
    *status = CONT_OK;
  return w;
}

/* 1 if the rows sqrt(wt_i) (A_i, v_i) of a fit are finite (wt NULL: unit
 * weights): GSL's SVD signals when it does not converge, which non-finite
 * entries cause (U or 1/sigma^2 of a test overflowing, for instance). */
static int
rid_finite (const iso_rubber_id *w, size_t n, size_t p, const double v[],
            const double wt[])
{
  size_t i, j;
  for (i = 0; i < n; i++)
    {
      double s = wt ? sqrt (wt[i]) : 1.0;
      if (!isfinite (s) || !isfinite (s * v[i]))
        return 0;
      for (j = 0; j < p; j++)
        if (!isfinite (s * gsl_matrix_get (w->A, i, j)))
          return 0;
    }
  return 1;
}

/* Linear least squares on the first n rows / p columns of w->A with
 * right-hand side v: coefficients into c[0..p-1] (and the covariance in
 * w->cov), residual sum of squares into *chisq. */
static int
rid_lsq (iso_rubber_id *w, size_t n, size_t p, const double v[], double c[],
         double *chisq)
{
  gsl_matrix_view A = gsl_matrix_submatrix (w->A, 0, 0, n, p);
  gsl_vector_view b = gsl_vector_subvector (w->b, 0, n);
  gsl_vector_view cv = gsl_vector_subvector (w->c, 0, p);
  gsl_matrix_view cov = gsl_matrix_submatrix (w->cov, 0, 0, p, p);
  size_t i;
  int gs;
  if (!rid_finite (w, n, p, v, NULL))
    return CONT_EINVAL;
  for (i = 0; i < n; i++)
    gsl_vector_set (&b.vector, i, v[i]);
  gs = gsl_multifit_linear (&A.matrix, &b.vector, &cv.vector, &cov.matrix,
                            chisq, w->ws);
  if (gs != GSL_SUCCESS)
    return CONT_EGSL;
  for (i = 0; i < p; i++)
    c[i] = gsl_vector_get (&cv.vector, i);
  return CONT_OK;
}

/* Weighted least squares (weights wt[]) on the first n rows / p columns:
 * covariance (X^T W X)^-1 in w->cov, chi^2 into *chisq. */
static int
rid_wlsq (iso_rubber_id *w, size_t n, size_t p, const double v[],
          const double wt[], double c[], double *chisq)
{
  gsl_matrix_view A = gsl_matrix_submatrix (w->A, 0, 0, n, p);
  gsl_vector_view b = gsl_vector_subvector (w->b, 0, n);
  gsl_vector_view cv = gsl_vector_subvector (w->c, 0, p);
  gsl_matrix_view cov = gsl_matrix_submatrix (w->cov, 0, 0, p, p);
  gsl_vector_view wv = gsl_vector_view_array ((double *) wt, n);
  size_t i;
  int gs;
  if (!rid_finite (w, n, p, v, wt))
    return CONT_EINVAL;
  for (i = 0; i < n; i++)
    gsl_vector_set (&b.vector, i, v[i]);
  gs = gsl_multifit_wlinear (&A.matrix, &wv.vector, &b.vector, &cv.vector,
                             &cov.matrix, chisq, w->ws);
  if (gs != GSL_SUCCESS)
    return CONT_EGSL;
  for (i = 0; i < p; i++)
    c[i] = gsl_vector_get (&cv.vector, i);
  return CONT_OK;
}

/* Harmonic design at base frequency f (Hz) for times w->tt. */
static void
rid_design (iso_rubber_id *w, size_t n, double f)
{
  size_t i, k;
  for (i = 0; i < n; i++)
    {
      double ph = 2.0 * M_PI * f * w->tt[i];
      gsl_matrix_set (w->A, i, 0, 1.0);
      for (k = 1; k <= w->nharm; k++)
        {
          gsl_matrix_set (w->A, i, 2 * k - 1, cos ((double) k * ph));
          gsl_matrix_set (w->A, i, 2 * k, sin ((double) k * ph));
        }
    }
}

/* Residual sum of squares of y at base frequency f (NaN on failure). */
static double
rid_rss (iso_rubber_id *w, size_t n, const double y[], double f, double c[])
{
  double chisq;
  rid_design (w, n, f);
  if (rid_lsq (w, n, w->np, y, c, &chisq) != CONT_OK)
    return NAN;
  return chisq;
}

int
iso_rubber_id_test (iso_rubber_id *w, size_t n, const double t[],
                    const double y[], const double F[], double a, double L0,
                    iso_rubber_test *res)
{
  double mean = 0.0, var = 0.0, sd, f0, lo, hi, x1, x2, r1, r2, f, chisq;
  double cy[2 * 16 + 1], cf[2 * 16 + 1], *c, dur, tfirst = NAN, tlast = NAN;
  double yr, yi, fr, fi, den, kr, ki, amp, msq, U2, wid;
  const double g = 0.5 * (sqrt (5.0) - 1.0);
  size_t i, k, ncross = 0;
  int state = 0, st;

  if (!w || !t || !y || !F || !res || n < 2 * w->np + 2 || n > w->nmax
      || w->nharm > 16 || !(a > 0.0) || !(L0 > 0.0))
    return CONT_EINVAL;
  memset (res, 0, sizeof *res);
  for (i = 0; i < n; i++)
    {
      if (!isfinite (t[i]) || !isfinite (y[i]) || !isfinite (F[i])
          || (i > 0 && !(t[i] > t[i - 1])))
        return CONT_EINVAL;
      w->tt[i] = t[i] - t[0];
      mean += y[i];
    }
  mean /= (double) n;
  for (i = 0; i < n; i++)
    var += (y[i] - mean) * (y[i] - mean);
  sd = sqrt (var / (double) n);
  if (!(sd > 0.0))
    return CONT_EINVAL;
  /* 1. upward mean crossings with hysteresis */
  for (i = 0; i < n; i++)
    {
      double d = y[i] - mean;
      if (state <= 0 && d > RID_HYST * sd)
        {
          if (state < 0)
            {
              if (ncross == 0)
                tfirst = t[i];
              tlast = t[i];
              ncross++;
            }
          state = 1;
        }
      else if (state >= 0 && d < -RID_HYST * sd)
        state = -1;
    }
  if (ncross < 3 || !(tlast > tfirst))
    return CONT_EINVAL; /* fewer than two periods of y */
  f0 = (double) (ncross - 1) / (tlast - tfirst);
  dur = w->tt[n - 1];
  wid = 0.5 / (f0 * dur);
  if (wid > 0.03)
    wid = 0.03;
  lo = f0 * (1.0 - wid);
  hi = f0 * (1.0 + wid);
  c = cy;
  x1 = hi - g * (hi - lo);
  x2 = lo + g * (hi - lo);
  r1 = rid_rss (w, n, y, x1, c);
  r2 = rid_rss (w, n, y, x2, c);
  for (k = 0; k < RID_GOLDEN_ITER; k++)
    {
      if (!isfinite (r1) || !isfinite (r2))
        return CONT_EGSL;
      if (r1 < r2)
        {
          hi = x2;
          x2 = x1;
          r2 = r1;
          x1 = hi - g * (hi - lo);
          r1 = rid_rss (w, n, y, x1, c);
        }
      else
        {
          lo = x1;
          x1 = x2;
          r1 = r2;
          x2 = lo + g * (hi - lo);
          r2 = rid_rss (w, n, y, x2, c);
        }
    }
  f = 0.5 * (lo + hi);
  /* 2. fits of y and F at f */
  rid_design (w, n, f);
  if ((st = rid_lsq (w, n, w->np, y, cy, &chisq)) != CONT_OK)
    return st;
  res->rms_y = sqrt (chisq / (double) n);
  if ((st = rid_lsq (w, n, w->np, F, cf, &chisq)) != CONT_OK)
    return st;
  res->rms_F = sqrt (chisq / (double) n);
  /* 3. complex amplitudes of the fundamental of y */
  yr = cy[1];
  yi = -cy[2];
  fr = cf[1];
  fi = -cf[2];
  den = yr * yr + yi * yi;
  if (!(den > 0.0))
    return CONT_EINVAL;
  kr = (fr * yr + fi * yi) / den;
  ki = (fi * yr - fr * yi) / den;
  amp = sqrt (den);
  res->freq = 0.5 * f;
  res->Y0 = cy[0];
  res->Y2 = -amp;
  res->F0 = cf[0];
  res->F2c = kr * res->Y2;
  res->F2s = -ki * res->Y2;
  res->k_dyn = kr;
  res->h_h = ki;
  res->eta = ki / kr;
  res->k_stc = res->F0 / res->Y0;
  {
    /* standard errors: a cos/sin coefficient of a uniformly sampled
       record has sigma = rms sqrt(2/n); relative errors of Y^ and F^ add
       in quadrature on both components of k* */
    double sy = res->rms_y * sqrt (2.0 / (double) n);
    double sF = res->rms_F * sqrt (2.0 / (double) n);
    double Fa = sqrt (fr * fr + fi * fi), ka = sqrt (kr * kr + ki * ki);
    double rel = sqrt (sy * sy / den + (Fa > 0.0 ? sF * sF / (Fa * Fa) : 0.0));
    double sk = ka * rel;
    /* floor: round-off of exact records */
    if (sk < RID_SIGMA_FLOOR * ka)
      sk = RID_SIGMA_FLOOR * ka;
    res->sk_dyn = sk;
    res->seta = sqrt (sk * sk + res->eta * res->eta * sk * sk) / fabs (kr);
  }
  /* 4. U from the fitted y */
  msq = (cy[0] + L0) * (cy[0] + L0);
  for (k = 1; k <= w->nharm; k++)
    msq += 0.5 * (cy[2 * k - 1] * cy[2 * k - 1] + cy[2 * k] * cy[2 * k]);
  U2 = 2.0 * (msq - a * a);
  res->U = U2 > 0.0 ? sqrt (U2) : 0.0;
  res->nsamples = n;
  if (!isfinite (res->k_dyn) || !isfinite (res->eta)
      || !isfinite (res->k_stc))
    return CONT_EINVAL;
  return CONT_OK;
}

int
iso_rubber_id_fit (iso_rubber_id *w, size_t ntest,
                   const iso_rubber_test tests[], size_t eta_deg,
                   iso_rubber_fit *fit)
{
  double v[4096], wt[4096], c[RID_MAX_ETA_DEG + 1], chisq, s = 0.0, s2 = 0.0;
  double r2;
  size_t i, j;
  int st;
  if (!w || !tests || !fit || ntest < 2 || eta_deg > RID_MAX_ETA_DEG
      || ntest <= eta_deg || ntest > w->nmax || ntest > 4096)
    return CONT_EINVAL;
  memset (fit, 0, sizeof *fit);
  for (i = 0; i < ntest; i++)
    if (!(tests[i].U > 0.0) || !isfinite (tests[i].k_dyn)
        || !isfinite (tests[i].eta) || !isfinite (tests[i].k_stc)
        || !(tests[i].sk_dyn > 0.0) || !(tests[i].seta > 0.0))
      return CONT_EINVAL;
  /* k_dyn = A ln U + B */
  for (i = 0; i < ntest; i++)
    {
      gsl_matrix_set (w->A, i, 0, log (tests[i].U));
      gsl_matrix_set (w->A, i, 1, 1.0);
      v[i] = tests[i].k_dyn;
      wt[i] = 1.0 / (tests[i].sk_dyn * tests[i].sk_dyn);
    }
  if ((st = rid_wlsq (w, ntest, 2, v, wt, c, &chisq)) != CONT_OK)
    return st;
  fit->A = c[0];
  fit->B = c[1];
  fit->sA = sqrt (gsl_matrix_get (w->cov, 0, 0));
  fit->sB = sqrt (gsl_matrix_get (w->cov, 1, 1));
  fit->chi2_kdyn = ntest > 2 ? chisq / (double) (ntest - 2) : 0.0;
  for (i = 0, r2 = 0.0; i < ntest; i++)
    {
      double r = tests[i].k_dyn - (fit->A * log (tests[i].U) + fit->B);
      r2 += r * r;
    }
  fit->rms_kdyn = sqrt (r2 / (double) ntest);
  /* eta = sum e_j U^j */
  for (i = 0; i < ntest; i++)
    {
      double pw = 1.0;
      for (j = 0; j <= eta_deg; j++)
        {
          gsl_matrix_set (w->A, i, j, pw);
          pw *= tests[i].U;
        }
      v[i] = tests[i].eta;
      wt[i] = 1.0 / (tests[i].seta * tests[i].seta);
    }
  if ((st = rid_wlsq (w, ntest, eta_deg + 1, v, wt, c, &chisq)) != CONT_OK)
    return st;
  fit->eta_deg = eta_deg;
  for (j = 0; j <= eta_deg; j++)
    {
      fit->eta[j] = c[j];
      fit->seta[j] = sqrt (gsl_matrix_get (w->cov, j, j));
    }
  fit->chi2_eta = ntest > eta_deg + 1
                      ? chisq / (double) (ntest - eta_deg - 1) : 0.0;
  for (i = 0, r2 = 0.0; i < ntest; i++)
    {
      double e = 0.0;
      for (j = eta_deg + 1; j-- > 0;)
        e = e * tests[i].U + fit->eta[j];
      r2 += (tests[i].eta - e) * (tests[i].eta - e);
    }
  fit->rms_eta = sqrt (r2 / (double) ntest);
  /* k_stc: mean and sample standard deviation */
  for (i = 0; i < ntest; i++)
    {
      s += tests[i].k_stc;
      s2 += tests[i].k_stc * tests[i].k_stc;
    }
  fit->k_stc = s / (double) ntest;
  fit->sk_stc = sqrt (fmax (0.0, (s2 - s * s / (double) ntest)
                                     / (double) (ntest - 1)));
  return CONT_OK;
}
