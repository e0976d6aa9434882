/* libcont/flq_monodromy.c -- Floquet multipliers from the monodromy matrix.
 *
 * Part of isocont.  Along the harmonic-balance orbit q(theta), theta =
 * omega tau, the variational equations
 *     M Phi'' + (C + df/dq'(tau)) Phi' + (K + df/dq(tau)) Phi = 0,
 *     Phi(0) = I, Phi'(0) = 0   (and Phi(0) = 0, Phi'(0) = I),
 * i.e. Y' = [[0, I], [-M^-1 Kt, -M^-1 Ct]] Y, Y(0) = I (2 ndof square),
 * are integrated over one period T = 2 pi / omega with GSL odeiv2 rk8pd.
 * q and q' are summed from the coefficients X (layout of hb.h, cos k theta
 * and sin k theta by the angle-addition recurrence from one cos/sin
 * pair), df/dq and df/dq' come from the system's force at one sample
 * (nt = 1, HB_JAC_LOCAL).  The
 * multipliers are the eigenvalues of Y(T) (dgeev), the exponents
 * lambda = log(mu) / T on the principal branch, Im lambda in
 * (-omega/2, omega/2].
 */
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "flq_internal.h"

/* Records where the harmonics of the orbit's plan sit in X. */
void
flq_orbit_layout (flq_workspace *w, const hb_plan *hp)
{
  size_t j, nharm = hb_plan_nharm (hp);
  w->nhk = 0;
  w->hmean = (size_t) -1;
  for (j = 0; j < nharm; j++)
    {
      size_t k = hb_plan_harmonic (hp, j);
      if (k == 0)
        w->hmean = hb_plan_index (hp, 0, HB_MEAN, 0);
      else if (w->nhk < w->nh)
        {
          w->hk[w->nhk] = k;
          w->hcos[w->nhk] = hb_plan_index (hp, k, HB_COS, 0);
          w->hsin[w->nhk] = hb_plan_index (hp, k, HB_SIN, 0);
          w->nhk++;
        }
    }
}

/* q(theta) and dq/dtheta of the orbit (w->q, w->dq). */
void
flq_orbit_eval (flq_workspace *w, double theta)
{
  flq_orbit_eval_cs (w, cos (theta), sin (theta));
}

void
flq_orbit_eval_cs (flq_workspace *w, double c1, double s1)
{
  const size_t ndof = w->ndof;
  const double *X = w->X;
  double ck = 1.0, sk = 0.0;
  size_t i, j, k = 0;

  for (i = 0; i < ndof; i++)
    {
      w->q[i] = (w->hmean != (size_t) -1) ? X[w->hmean + i] : 0.0;
      w->dq[i] = 0.0;
    }
  for (j = 0; j < w->nhk; j++)
    {
      double kk;
      while (k < w->hk[j]) /* (ck, sk) = (cos k theta, sin k theta) */
        {
          double cn = ck * c1 - sk * s1;
          sk = sk * c1 + ck * s1;
          ck = cn;
          k++;
        }
      kk = (double) k;
      for (i = 0; i < ndof; i++)
        {
          double a = X[w->hcos[j] + i], b = X[w->hsin[j] + i];
          w->q[i] += a * ck + b * sk;
          w->dq[i] += kk * (b * ck - a * sk);
        }
    }
}

static int
mono_rhs (double t, const double y[], double dydt[], void *params)
{
  flq_workspace *w = params;
  const hb_system *sys = w->sys;
  const size_t ndof = w->ndof, m2 = 2 * ndof;
  double theta = w->omega * t;
  size_t r, c, l;

  flq_orbit_eval (w, theta);
  memcpy (w->Kt, w->Km, ndof * ndof * sizeof (double));
  memcpy (w->Ct, w->Cm, ndof * ndof * sizeof (double));
  if (sys->force != NULL)
    {
      int st;
      for (r = 0; r < ndof; r++)
        w->qd[r] = w->omega * w->dq[r];
      memset (w->dfdq, 0, ndof * ndof * sizeof (double));
      memset (w->dfdqd, 0, ndof * ndof * sizeof (double));
      st = sys->force (ndof, 1, &theta, w->q, w->qd, sys->np, w->p, w->f,
                       w->dfdq, w->dfdqd, sys->params);
      if (st != 0)
        {
          w->cb_status = st;
          return GSL_EBADFUNC;
        }
      for (r = 0; r < ndof * ndof; r++)
        {
          w->Kt[r] += w->dfdq[r];
          w->Ct[r] += w->dfdqd[r];
        }
    }
  for (r = 0; r < ndof; r++)
    for (c = 0; c < ndof; c++)
      {
        double sk = 0.0, sc = 0.0;
        for (l = 0; l < ndof; l++)
          {
            sk += w->Minv[r * ndof + l] * w->Kt[l * ndof + c];
            sc += w->Minv[r * ndof + l] * w->Ct[l * ndof + c];
          }
        w->MK[r * ndof + c] = sk;
        w->MC[r * ndof + c] = sc;
      }
  for (r = 0; r < ndof; r++)
    for (c = 0; c < m2; c++)
      {
        double s = 0.0;
        dydt[r * m2 + c] = y[(ndof + r) * m2 + c];
        for (l = 0; l < ndof; l++)
          s += w->MK[r * ndof + l] * y[l * m2 + c]
               + w->MC[r * ndof + l] * y[(ndof + l) * m2 + c];
        dydt[(ndof + r) * m2 + c] = -s;
      }
  return GSL_SUCCESS;
}

/* Fills w->Mm, w->Cm, w->Km from the system and w->Minv = M^-1. */
int
flq_linear_part (flq_workspace *w, const hb_system *sys, const double p[])
{
  const size_t ndof = w->ndof;
  size_t r, c;
  lapack_int info;
  double amax = 0.0, umin = HUGE_VAL;

  memset (w->Mm, 0, ndof * ndof * sizeof (double));
  memset (w->Cm, 0, ndof * ndof * sizeof (double));
  memset (w->Km, 0, ndof * ndof * sizeof (double));
  if (sys->mck (ndof, sys->np, p, w->Mm, w->Cm, w->Km, sys->params) != 0)
    return CONT_EMODEL;
  for (r = 0; r < ndof * ndof; r++)
    if (!isfinite (w->Mm[r]) || !isfinite (w->Cm[r]) || !isfinite (w->Km[r]))
      return CONT_ENAN;
  for (r = 0; r < ndof; r++)
    for (c = 0; c < ndof; c++)
      {
        w->lum[r + c * ndof] = w->Mm[r * ndof + c];
        amax = fmax (amax, fabs (w->Mm[r * ndof + c]));
        /* Minv starts as the identity, column-major (= row-major). */
        w->Minv[r * ndof + c] = (r == c) ? 1.0 : 0.0;
      }
  if (ndof == 1) /* one DOF: no factorisation */
    {
      if (amax == 0.0)
        return CONT_ESING;
      w->Minv[0] = 1.0 / w->Mm[0];
      return CONT_OK;
    }
  info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) ndof,
                              (lapack_int) ndof, w->lum, (lapack_int) ndof,
                              w->ipivm);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0 || amax == 0.0)
    return CONT_ESING;
  for (r = 0; r < ndof; r++)
    umin = fmin (umin, fabs (w->lum[r + r * ndof]));
  if (umin <= 16.0 * DBL_EPSILON * amax)
    return CONT_ESING;
  /* Solving M Z = I column-major gives Z = M^-1 column-major; transpose it
   * in place to row-major. */
  info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N', (lapack_int) ndof,
                              (lapack_int) ndof, w->lum, (lapack_int) ndof,
                              w->ipivm, w->Minv, (lapack_int) ndof);
  if (info != 0)
    return CONT_ELAPACK;
  for (r = 0; r < ndof; r++)
    for (c = r + 1; c < ndof; c++)
      {
        double tmp = w->Minv[r * ndof + c];
        w->Minv[r * ndof + c] = w->Minv[c * ndof + r];
        w->Minv[c * ndof + r] = tmp;
      }
  return CONT_OK;
}

/* Y(T) of Y' = A(tau) Y, Y(0) = I (the variational equations along the
 * orbit set in w) into w->y, tolerance eps.  Returns CONT_OK or an error. */
static int
integrate_period (flq_workspace *w, double eps, double T)
{
  size_t m2 = 2 * w->ndof, m = m2 * m2, i, nsteps = 0;
  double t = 0.0, h;
  gsl_odeiv2_system ode;
  memset (w->y, 0, m * sizeof (double));
  for (i = 0; i < m2; i++)
    w->y[i * m2 + i] = 1.0;
  w->cb_status = 0;
  ode.function = mono_rhs;
  ode.jacobian = NULL;
  ode.dimension = m;
  ode.params = w;
  gsl_odeiv2_step_reset (w->step);
  gsl_odeiv2_evolve_reset (w->evolve);
  if (gsl_odeiv2_control_init (w->ctrl, eps, eps, 1.0, 0.0) != GSL_SUCCESS)
    return CONT_EGSL;
  h = T / 64.0;
  while (t < T)
    {
      int gs = gsl_odeiv2_evolve_apply (w->evolve, w->ctrl, w->step, &ode,
                                        &t, T, &h, w->y);
      if (w->cb_status != 0 || gs == GSL_EBADFUNC)
        return CONT_EMODEL;
      if (gs != GSL_SUCCESS)
        return CONT_EGSL;
      if (++nsteps > FLQ_MONO_MAXSTEPS)
        return CONT_EMAXITER;
    }
  for (i = 0; i < m; i++)
    if (!isfinite (w->y[i]))
      return CONT_ENAN;
  return CONT_OK;
}

int
flq_monodromy (flq_workspace *w, hb_model *hm, const double X[],
               const double p[], double eps, double tol, flq_result *res)
{
  const hb_system *sys;
  const hb_plan *hp;
  size_t ndof, i;
  double omega, T;
  int st;

  if (w == NULL || hm == NULL || X == NULL || p == NULL || res == NULL)
    return CONT_EINVAL;
  if (!(eps > 0.0) || !(eps < 1.0) || !(tol >= 0.0) || !isfinite (tol))
    return CONT_EINVAL;
  sys = hb_model_system (hm);
  hp = hb_model_plan (hm);
  if (sys == NULL || hp == NULL || sys->mck == NULL)
    return CONT_EINVAL;
  ndof = w->ndof;
  if (sys->ndof != ndof || hb_plan_ndof (hp) != ndof
      || sys->iomega >= sys->np)
    return CONT_EINVAL;
  if (sys->fdres != NULL
      || (sys->force != NULL && sys->force_jac != HB_JAC_LOCAL))
    return CONT_ENOTSUP;
  for (i = 0; i < sys->np; i++)
    if (!isfinite (p[i]))
      return CONT_ENAN;
  for (i = 0; i < hb_plan_size (hp); i++)
    if (!isfinite (X[i]))
      return CONT_ENAN;
  omega = p[sys->iomega];
  if (!(omega > 0.0))
    return CONT_EINVAL;
  T = 2.0 * M_PI / omega;

  st = flq_linear_part (w, sys, p);
  if (st != CONT_OK)
    return st;

  w->sys = sys;
  w->hp = hp;
  flq_orbit_layout (w, hp);
  w->X = X;
  w->p = p;
  w->omega = omega;
  st = integrate_period (w, eps, T);
  if (st != CONT_OK)
    return st;
  return flq_monodromy_finish (w, T, tol, res);
}

/* The eigenvalues of the 2 x 2 matrix a (row-major) into wr, wi:
 * (t +- sqrt(t^2 - 4 d)) / 2, t the trace and d the determinant, the
 * real pair as t/2 + sign(t) sqrt(disc) and d over it (no cancellation). */
static void
eig2 (const double a[], double wr[], double wi[])
{
  double t = a[0] + a[3], d = a[0] * a[3] - a[1] * a[2];
  double h = 0.5 * (a[0] - a[3]), disc = h * h + a[1] * a[2];
  if (disc >= 0.0)
    {
      double r = 0.5 * t + copysign (sqrt (disc), t);
      wr[0] = r;
      wr[1] = r != 0.0 ? d / r : 0.5 * t - copysign (sqrt (disc), t);
      wi[0] = wi[1] = 0.0;
    }
  else
    {
      wr[0] = wr[1] = 0.5 * t;
      wi[0] = sqrt (-disc);
      wi[1] = -wi[0];
    }
}

/* The eigenvalues of w->y (2 ndof, row-major) into w->wr2, w->wi2,
 * raised to the power 'power' (1 or 2), then the exponents log(mu) / T
 * (principal branch) and the result. */
static int
finish_pow (flq_workspace *w, double T, int power, double tol,
            flq_result *res)
{
  size_t m2 = 2 * w->ndof, m = m2 * m2, i;
  lapack_int info;
  double dummy = 0.0;

  /* dgeev must never see inf or NaN (it may then write out of bounds) */
  for (i = 0; i < m; i++)
    if (!isfinite (w->y[i]))
      return CONT_ENAN;
  if (m2 == 2)
    eig2 (w->y, w->wr2, w->wi2); /* one DOF: closed form */
  else
    {
      /* Row-major Y(T) read as column-major is its transpose: same
       * spectrum. */
      memcpy (w->mono, w->y, m * sizeof (double));
      info = LAPACKE_dgeev_work (LAPACK_COL_MAJOR, 'N', 'N', (lapack_int) m2,
                                 w->mono, (lapack_int) m2, w->wr2, w->wi2,
                                 &dummy, 1, &dummy, 1, w->work2, w->lwork2);
      if (info < 0)
        return CONT_ELAPACK;
      if (info > 0)
        return CONT_ENOCONV;
    }

  for (i = 0; i < m2; i++)
    {
      double mr = w->wr2[i], mi = w->wi2[i], mod;
      if (power == 2)
        {
          mr = w->wr2[i] * w->wr2[i] - w->wi2[i] * w->wi2[i];
          mi = 2.0 * w->wr2[i] * w->wi2[i];
        }
      mod = hypot (mr, mi);
      if (!(mod > 0.0))
        return CONT_ESING;
      w->re_a[i] = log (mod) / T;
      w->im_a[i] = atan2 (mi, mr) / T;
    }
  flq_sort_by_re (m2, w->re_a, w->im_a);
  res->disagree = 0;
  flq_fill_result (w, m2, w->re_a, w->im_a, NULL, NULL, T, tol, res);
  return CONT_OK;
}

int
flq_monodromy_finish (flq_workspace *w, double T, double tol,
                      flq_result *res)
{
  return finish_pow (w, T, 1, tol, res);
}

int
flq_monodromy_finish_half (flq_workspace *w, double T, double tol,
                           flq_result *res)
{
  return finish_pow (w, T, 2, tol, res);
}
