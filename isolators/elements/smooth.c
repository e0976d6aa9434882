/* isolators/elements/smooth.c -- the smooth (history-free) force laws:
 * HSLDS spring, exact or Taylor-truncated; geometric damper; polynomial
 * spring and damper terms.
 *
 * Part of isocont.  See elements.h for the equations. */
#include <math.h>
#include "elements.h"

/* b_j = binom(-1/2, j) = (-1)^j binom(2j, j) / 4^j, j = 0..ELEM_TAYLOR_MAX/2:
 * dyadic rationals, exact in double precision (and equal to what the
 * recurrence b_j = b_{j-1} (-(2j - 1) / (2j)) gives; the test of the
 * elements checks it). */
static const double elem_binom[ELEM_TAYLOR_MAX / 2 + 1]
    = { 1.0,       -0.5,        0.375,        -0.3125,
        0.2734375, -0.24609375, 0.2255859375, -0.20947265625 };

double
elem_ipow (double x, int p)
{
  double r = 1.0;
  while (p > 0)
    {
      if (p & 1)
        r *= x;
      x *= x;
      p >>= 1;
    }
  return r;
}

double
elem_hslds (double lin, double gamma, double delta, int taylor, double u,
            double *dg)
{
  double g;
  if (taylor == 0)
    {
      double s = u * u + 1.0, r = 1.0 / sqrt (s);
      g = gamma * (1.0 - delta * r) * u;
      *dg = gamma * (1.0 - delta * r / s);
      if (lin != 0.0)
        {
          g = lin * u + g;
          *dg = lin + *dg;
        }
    }
  else
    {
      /* Horner in u^2: s = sum_j b_j u^(2j-2), ds = sum_j (2j+1) b_j
       * u^(2j-2) */
      int j, J = (taylor - 1) / 2;
      double u2 = u * u, s = 0.0, ds = 0.0, a, da;
      for (j = J; j >= 1; j--)
        {
          s = s * u2 + elem_binom[j];
          ds = ds * u2 + (2.0 * j + 1.0) * elem_binom[j];
        }
      a = gamma * (1.0 - delta) * u;
      da = gamma * (1.0 - delta);
      if (lin != 0.0)
        {
          a = lin * u + a;
          da = lin + da;
        }
      g = a - gamma * delta * s * u2 * u;
      *dg = da - gamma * delta * ds * u2;
    }
  return g;
}

double
elem_hslds_div (double gamma, double delta, double u, double *dg)
{
  double r2 = u * u + 1.0, r = sqrt (r2);
  *dg = gamma * (1.0 - delta / (r2 * r));
  return gamma * (1.0 - delta / r) * u;
}

double
elem_geom_damper (double c, double u, double v, double *dfu, double *dfv)
{
  double s = 1.0 + u * u, w = u * u / s;
  if (dfu)
    *dfu = 2.0 * c * (2.0 * u / (s * s)) * v;
  if (dfv)
    *dfv = 2.0 * c * w;
  return 2.0 * c * w * v;
}

double
elem_poly_spring_term (double c, int p, double r, double *df)
{
  *df = p > 0 ? c * p * elem_ipow (r, p - 1) : 0.0;
  return c * elem_ipow (r, p);
}

double
elem_poly_damper_term (double c, int p, int sgn_powers, double v,
                       double *df)
{
  if (sgn_powers)
    {
      double t;
      if (p == 0)
        {
          *df = 0.0;
          return c * (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
        }
      t = elem_ipow (fabs (v), p - 1);
      *df = c * p * t;
      return c * t * v;
    }
  *df = p > 0 ? c * p * elem_ipow (v, p - 1) : 0.0;
  return c * elem_ipow (v, p);
}
