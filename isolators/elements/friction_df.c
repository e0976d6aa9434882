/* isolators/elements/friction_df.c -- describing functions of the
 * dry-friction element and of the HSLDS spring, and the H = 1
 * describing-function residual.
 *
 * Part of isocont.  See elements.h for the equations. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void
elem_gl_init (elem_gl *gl)
{
  /* the roots of P_n by Newton from the asymptotic guesses, the weights
   * 2 / ((1 - z^2) P_n'(z)^2) */
  int i, k, n = ELEM_GL_N;
  for (i = 0; i < (n + 1) / 2; i++)
    {
      double z = cos (M_PI * (i + 0.75) / (n + 0.5)), pp = 0, z1;
      int it;
      for (it = 0; it < 100; it++)
        {
          double p1 = 1.0, p2 = 0.0, p3;
          for (k = 1; k <= n; k++)
            {
              p3 = p2;
              p2 = p1;
              p1 = ((2.0 * k - 1.0) * z * p2 - (k - 1.0) * p3) / k;
            }
          pp = n * (z * p1 - p2) / (z * z - 1.0);
          z1 = z;
          z = z1 - p1 / pp;
          if (fabs (z - z1) <= 1e-15)
            break;
        }
      gl->x[i] = -z;
      gl->x[n - 1 - i] = z;
      gl->w[i] = gl->w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
}

int
hslds_df (double gamma, double delta, const elem_gl *gl, double U, double *P,
          double *dP)
{
  int i, need_gl = (dP != NULL) || U < 0.05;
  double Pv = 0, dPv = 0;
  if (U <= 0)
    {
      if (P)
        *P = 0;
      if (dP)
        *dP = gamma * (1.0 - delta);
      return 0;
    }
  if (need_gl)
    {
      /* (4/pi) int_0^{pi/2} ... : psi = pi/4 (1 + x) */
      for (i = 0; i < ELEM_GL_N; i++)
        {
          double psi = 0.25 * M_PI * (1.0 + gl->x[i]), sn = sin (psi);
          double r2 = 1.0 + U * U * sn * sn, r = sqrt (r2);
          double wi = gl->w[i] * 0.25 * M_PI * 4.0 / M_PI;
          /* g(U sin psi) sin psi and its U-derivative, in the rounding
           * of the former per-call rule */
          Pv += wi * gamma * (1.0 - delta / r) * U * sn * sn;
          dPv += wi * gamma * (1.0 - delta / (r2 * r)) * sn * sn;
        }
    }
  if (U >= 0.05)
    {
      gsl_sf_result K, E;
      double k = U / sqrt (1.0 + U * U), q = sqrt (1.0 + U * U);
      /* K(k), E(k) are defined for k^2 < 1 only (GSL signals otherwise):
       * k rounds to 1 for U > ~1e8 and is NaN for U = inf */
      if (!(k * k < 1.0)
          || gsl_sf_ellint_Kcomp_e (k, GSL_PREC_DOUBLE, &K) != GSL_SUCCESS
          || gsl_sf_ellint_Ecomp_e (k, GSL_PREC_DOUBLE, &E) != GSL_SUCCESS)
        return 1;
      Pv = gamma * U
           + 4.0 * gamma * delta / M_PI * (K.val / (U * q) - q * E.val / U);
    }
  if (P)
    *P = Pv;
  if (dP)
    *dP = dPv;
  return 0;
}

int
fric_df (const fric_elem *el, const elem_gl *gl, double U, double *P,
         double *Q, double *dP, double *dQ)
{
  double y = el->y, fs = el->fs, Pv, Qv = 0, dPv, dQv = 0;
  if (U < 0)
    U = -U;
  if (U <= y)
    {
      if (el->kind == FRIC_LINEAR)
        Pv = el->k * U, dPv = el->k;
      else
        {
          double Ps, dPs;
          if (hslds_df (el->gamma, el->delta, gl, U, &Ps, &dPs))
            return 1;
          Pv = U + Ps;
          dPv = 1.0 + dPs;
        }
    }
  else
    {
      double sn1 = 1.0 - 2.0 * y / U, psi1 = M_PI - asin (sn1);
      Qv = 4.0 * fs / M_PI * (1.0 - y / U);
      dQv = 4.0 * fs * y / (M_PI * U * U);
      if (el->kind == FRIC_LINEAR)
        {
          double th = psi1 - 0.5 * M_PI, st = sin (th), ct = cos (th);
          Pv = el->k * U / M_PI * (th - st * ct);
          dPv = el->k / M_PI * (th - st * ct) - 4.0 * el->k * y / (M_PI * U)
                                                    * st;
        }
      else
        {
          double I = 0, dI = 0;
          double a = 0.5 * M_PI, b = psi1, hw = 0.5 * (b - a);
          int i;
          for (i = 0; i < ELEM_GL_N; i++)
            {
              double psi = a + hw * (1.0 + gl->x[i]), sn = sin (psi), dg;
              double gv = fric_g (el, y - U + U * sn, &dg);
              I += gl->w[i] * hw * gv * sn;
              dI += gl->w[i] * hw * dg * (sn - 1.0) * sn;
            }
          Pv = 2.0 / M_PI * (I - fs * cos (psi1));
          dPv = 2.0 / M_PI * dI;
        }
    }
  if (P)
    *P = Pv;
  if (Q)
    *Q = Qv;
  if (dP)
    *dP = dPv;
  if (dQ)
    *dQ = dQv;
  return 0;
}

int
fric_df_residual (const hb_plan *hp, const double X[], double P, double Q,
                  double dP, double dQ, double k0, double F[],
                  double dF_dX[])
{
  size_t n = hb_plan_size (hp), ic = hb_plan_index (hp, 1, HB_COS, 0);
  size_t is = hb_plan_index (hp, 1, HB_SIN, 0), i0;
  double a, b, U;
  i0 = hb_plan_index (hp, 0, HB_MEAN, 0);
  memset (F, 0, n * sizeof F[0]);
  if (dF_dX)
    memset (dF_dX, 0, n * n * sizeof dF_dX[0]);
  a = X[ic];
  b = X[is];
  U = hypot (a, b);
  if (i0 != (size_t) -1)
    {
      F[i0] = k0 * X[i0];
      if (dF_dX)
        dF_dX[i0 * n + i0] = k0;
    }
  if (U <= 1e-300)
    {
      if (dF_dX)
        dF_dX[ic * n + ic] = dF_dX[is * n + is] = dP;
      return 0;
    }
  {
    double pp = P / U, qq = Q / U, dp = (dP - pp) / U, dq = (dQ - qq) / U;
    F[ic] = pp * a + qq * b;
    F[is] = pp * b - qq * a;
    if (dF_dX)
      {
        dF_dX[ic * n + ic] = pp + dp * a * a / U + dq * a * b / U;
        dF_dX[ic * n + is] = dp * a * b / U + qq + dq * b * b / U;
        dF_dX[is * n + ic] = dp * a * b / U - qq - dq * a * a / U;
        dF_dX[is * n + is] = pp + dp * b * b / U - dq * a * b / U;
      }
  }
  return 0;
}
