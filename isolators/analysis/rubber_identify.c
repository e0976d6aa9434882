/* isolators/analysis/rubber_identify.c -- elastomer properties from measured
 * y(t), F(t) records and the fits of k_dyn(U), eta(U) (doc/methods.md; the
 * equations are stated in rubber_identify.h).
 *
 * Part of isocont.  Per test:
 *   1. frequency of y: mean crossings with hysteresis give a first
 *      estimate f0; golden-section search of the least-squares residual
 *      of y on {1, cos 2 pi k f t, sin 2 pi k f t, k = 1..nharm} in
 *      f0 (1 +- w), w = min(0.03, 0.5 / periods), refines it;
 *   2. the same linear least squares on y and on F;
 *   3. complex amplitudes Y^ = c_y - i s_y, F^ = c_F - i s_F of the
 *      fundamental of y (harmonic 2 of omega), k* = F^/Y^ =
 *      k_dyn (1 + i eta), with standard errors from the rms residuals;
 *   4. U from the fitted (noise-free) y: U^2 = 2 (<(y + L0)^2> - a^2)
 *      with <(y + L0)^2> = (Y0 + L0)^2 + sum_k (c_k^2 + s_k^2)/2.
 * The least squares follow GSL's gsl_multifit_linear / _wlinear: rows
 * scaled by sqrt(w_i), columns balanced by powers of 2, SVD (LAPACK
 * dgesvd here, so that no GSL routine can reach GSL's error handler),
 * singular values s_j <= DBL_EPSILON s_0 dropped, chi^2 the residual of
 * the projection, covariance s^2 V S^-2 V^T (s^2 = chi^2 / (n - rank)
 * unweighted, 1 weighted) unscaled.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <float.h>
#include <lapacke.h>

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
  size_t nmax, nharm, np, pmax;
  double *A;         /* nmax x pmax design, row-major    */
  double *U;         /* nmax x pmax, column-major: the scaled design,
                        then the left singular vectors   */
  double *b;         /* nmax: scaled right-hand side     */
  double *sv, *vt;   /* pmax singular values, V^T (pmax^2) */
  double *xt, *dsc;  /* pmax: U^T b, column scales       */
  double *cov;       /* pmax x pmax, row-major (p x p used) */
  double *work;
  lapack_int lwork;
  double *tt;        /* nmax: times relative to t[0]    */
};

#define RID_A(w, i, j) ((w)->A[(i) * (w)->pmax + (j)])

void
iso_rubber_id_free (iso_rubber_id *w)
{
  if (!w)
    return;
  free (w->A);
  free (w->U);
  free (w->b);
  free (w->sv);
  free (w->vt);
  free (w->xt);
  free (w->dsc);
  free (w->cov);
  free (w->work);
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
  if (nmax > SIZE_MAX / sizeof (double) / pmax
      || nmax > (size_t) INT32_MAX / pmax)
    return NULL; /* sizes beyond size_t or a lapack_int */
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
  w->pmax = pmax;
  w->A = malloc (nmax * pmax * sizeof *w->A);
  w->U = malloc (nmax * pmax * sizeof *w->U);
  w->b = malloc (nmax * sizeof *w->b);
  w->sv = malloc (pmax * sizeof *w->sv);
  w->vt = malloc (pmax * pmax * sizeof *w->vt);
  w->xt = malloc (pmax * sizeof *w->xt);
  w->dsc = malloc (pmax * sizeof *w->dsc);
  w->cov = malloc (pmax * pmax * sizeof *w->cov);
  w->tt = malloc (nmax * sizeof *w->tt);
  if (w->A && w->U && w->vt)
    {
      /* workspace query at the largest problem (dgesvd's needs grow with
       * both dimensions) */
      double q = 0.0;
      lapack_int info = LAPACKE_dgesvd_work (
          LAPACK_COL_MAJOR, 'O', 'S', (lapack_int) nmax, (lapack_int) pmax,
          w->U, (lapack_int) nmax, w->sv, NULL, 1, w->vt, (lapack_int) pmax,
          &q, -1);
      w->lwork = info == 0 && q >= 1.0 && q < (double) INT32_MAX
                     ? (lapack_int) q : 0;
      w->work = w->lwork > 0 ? malloc ((size_t) w->lwork * sizeof *w->work)
                             : NULL;
    }
  if (!w->A || !w->U || !w->b || !w->sv || !w->vt || !w->xt || !w->dsc
      || !w->cov || !w->work || !w->tt)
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

/* Least squares (weights wt[], NULL: unweighted) on the first n rows / p
 * columns of w->A with right-hand side v (see the file comment): the
 * coefficients into c[0..p-1], the covariance into w->cov (p x p,
 * row-major), chi^2 into *chisq.  CONT_EINVAL if a scaled row is not
 * finite, CONT_ENOCONV if the SVD does not converge. */
static int
rid_solve (iso_rubber_id *w, size_t n, size_t p, const double v[],
           const double wt[], double c[], double *chisq)
{
  double *U = w->U, *vt = w->vt, *sv = w->sv, rho = 0.0, s2;
  size_t i, j, k, rank = 0;
  lapack_int info;
  for (i = 0; i < n; i++)
    {
      double s = wt ? sqrt (wt[i]) : 1.0;
      w->b[i] = s * v[i];
      if (!isfinite (s) || !isfinite (w->b[i]))
        return CONT_EINVAL;
      for (j = 0; j < p; j++)
        {
          U[i + j * n] = s * RID_A (w, i, j);
          if (!isfinite (U[i + j * n]))
            return CONT_EINVAL;
        }
    }
  for (j = 0; j < p; j++)
    {
      /* column j scaled by a power of 2 f to a 1-norm in [0.5, 1] */
      double s = 0.0, f = 1.0;
      for (i = 0; i < n; i++)
        s += fabs (U[i + j * n]);
      if (s != 0.0 && isfinite (s))
        {
          while (s > 1.0)
            s /= 2.0, f *= 2.0;
          while (s < 0.5)
            s *= 2.0, f /= 2.0;
          if (f != 1.0)
            for (i = 0; i < n; i++)
              U[i + j * n] *= 1.0 / f;
        }
      w->dsc[j] = f;
    }
  info = LAPACKE_dgesvd_work (LAPACK_COL_MAJOR, 'O', 'S', (lapack_int) n,
                              (lapack_int) p, U, (lapack_int) n, sv, NULL, 1,
                              vt, (lapack_int) p, w->work, w->lwork);
  if (info != 0)
    return info > 0 ? CONT_ENOCONV : CONT_ELAPACK;
  /* xt = U^T b, rho = |b - U xt|; alpha_j = 1/s_j of the kept values */
  for (j = 0; j < p; j++)
    {
      double s = 0.0;
      for (i = 0; i < n; i++)
        s += U[i + j * n] * w->b[i];
      w->xt[j] = s;
    }
  if (n > p)
    for (i = 0; i < n; i++)
      {
        double r = w->b[i];
        for (j = 0; j < p; j++)
          r -= U[i + j * n] * w->xt[j];
        rho += r * r;
      }
  for (j = 0; j < p; j++)
    {
      if (sv[j] <= DBL_EPSILON * sv[0])
        sv[j] = 0.0; /* now alpha_j */
      else
        sv[j] = 1.0 / sv[j], rank++;
    }
  /* c = D^-1 V diag(alpha) xt, V(i, k) = vt[k + i p] */
  for (i = 0; i < p; i++)
    {
      double s = 0.0;
      for (k = 0; k < p; k++)
        s += vt[k + i * p] * sv[k] * w->xt[k];
      c[i] = s / w->dsc[i];
    }
  *chisq = rho;
  s2 = wt ? 1.0 : rho / (double) (n - rank);
  for (i = 0; i < p; i++)
    for (j = i; j < p; j++)
      {
        double s = 0.0;
        for (k = 0; k < p; k++)
          s += vt[k + i * p] * sv[k] * vt[k + j * p] * sv[k];
        w->cov[i * p + j] = w->cov[j * p + i]
            = s * s2 / (w->dsc[i] * w->dsc[j]);
      }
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
      RID_A (w, i, 0) = 1.0;
      for (k = 1; k <= w->nharm; k++)
        {
          RID_A (w, i, 2 * k - 1) = cos ((double) k * ph);
          RID_A (w, i, 2 * k) = sin ((double) k * ph);
        }
    }
}

/* Residual sum of squares of y at base frequency f (NaN on failure). */
static double
rid_rss (iso_rubber_id *w, size_t n, const double y[], double f, double c[])
{
  double chisq;
  rid_design (w, n, f);
  if (rid_solve (w, n, w->np, y, NULL, c, &chisq) != CONT_OK)
    return NAN;
  return chisq;
}

/* Step 1a: checks the record (finite, t increasing), fills w->tt and
 * counts the upward mean crossings of y with hysteresis: the first
 * estimate f0 of its frequency.  Returns CONT_OK or CONT_EINVAL (fewer
 * than two periods, constant y). */
static int
rid_crossings (iso_rubber_id *w, size_t n, const double t[],
               const double y[], const double F[], double *f0)
{
  double mean = 0.0, var = 0.0, sd, tfirst = NAN, tlast = NAN;
  size_t i, ncross = 0;
  int state = 0;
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
  *f0 = (double) (ncross - 1) / (tlast - tfirst);
  return CONT_OK;
}

/* Step 1b: golden-section search of the residual of y in f0 (1 +- wid),
 * wid = min(0.03, 0.5 / periods).  Returns CONT_OK or CONT_EGSL. */
static int
rid_golden (iso_rubber_id *w, size_t n, const double y[], double f0,
            double *f)
{
  const double g = 0.5 * (sqrt (5.0) - 1.0);
  double c[2 * 16 + 1], lo, hi, x1, x2, r1, r2;
  double wid = 0.5 / (f0 * w->tt[n - 1]);
  size_t k;
  if (wid > 0.03)
    wid = 0.03;
  lo = f0 * (1.0 - wid);
  hi = f0 * (1.0 + wid);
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
  *f = 0.5 * (lo + hi);
  return CONT_OK;
}

/* Step 3: k* = F^/Y^ from the fundamentals of the fits cy, cf of a record
 * of n samples, with standard errors.  Returns CONT_OK or CONT_EINVAL
 * (no motion). */
static int
rid_amplitudes (size_t n, const double cy[], const double cf[],
                iso_rubber_test *res)
{
  double yr = cy[1], yi = -cy[2], fr = cf[1], fi = -cf[2];
  double den = yr * yr + yi * yi, kr, ki, amp;
  if (!(den > 0.0))
    return CONT_EINVAL;
  kr = (fr * yr + fi * yi) / den;
  ki = (fi * yr - fr * yi) / den;
  amp = sqrt (den);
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
  return CONT_OK;
}

int
iso_rubber_id_test (iso_rubber_id *w, size_t n, const double t[],
                    const double y[], const double F[], double a, double L0,
                    iso_rubber_test *res)
{
  double f0, f, chisq, msq, U2;
  double cy[2 * 16 + 1], cf[2 * 16 + 1];
  size_t k;
  int st;

  if (!w || !t || !y || !F || !res || n < 2 * w->np + 2 || n > w->nmax
      || w->nharm > 16 || !(a > 0.0) || !(L0 > 0.0))
    return CONT_EINVAL;
  memset (res, 0, sizeof *res);
  /* 1. frequency of y */
  if ((st = rid_crossings (w, n, t, y, F, &f0)) != CONT_OK
      || (st = rid_golden (w, n, y, f0, &f)) != CONT_OK)
    return st;
  /* 2. fits of y and F at f */
  rid_design (w, n, f);
  if ((st = rid_solve (w, n, w->np, y, NULL, cy, &chisq)) != CONT_OK)
    return st;
  res->rms_y = sqrt (chisq / (double) n);
  if ((st = rid_solve (w, n, w->np, F, NULL, cf, &chisq)) != CONT_OK)
    return st;
  res->rms_F = sqrt (chisq / (double) n);
  /* 3. complex amplitudes of the fundamental of y */
  if ((st = rid_amplitudes (n, cy, cf, res)) != CONT_OK)
    return st;
  res->freq = 0.5 * f;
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
      RID_A (w, i, 0) = log (tests[i].U);
      RID_A (w, i, 1) = 1.0;
      v[i] = tests[i].k_dyn;
      wt[i] = 1.0 / (tests[i].sk_dyn * tests[i].sk_dyn);
    }
  if ((st = rid_solve (w, ntest, 2, v, wt, c, &chisq)) != CONT_OK)
    return st;
  fit->A = c[0];
  fit->B = c[1];
  fit->sA = sqrt (w->cov[0]);
  fit->sB = sqrt (w->cov[3]);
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
          RID_A (w, i, j) = pw;
          pw *= tests[i].U;
        }
      v[i] = tests[i].eta;
      wt[i] = 1.0 / (tests[i].seta * tests[i].seta);
    }
  if ((st = rid_solve (w, ntest, eta_deg + 1, v, wt, c, &chisq)) != CONT_OK)
    return st;
  fit->eta_deg = eta_deg;
  for (j = 0; j <= eta_deg; j++)
    {
      fit->eta[j] = c[j];
      fit->seta[j] = sqrt (w->cov[j * (eta_deg + 1) + j]);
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
