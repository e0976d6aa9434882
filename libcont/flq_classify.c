/* libcont/flq_classify.c -- type of a change of stability.
 *
 * Part of isocont.  Between two consecutive points with multiplier sets
 * mu0 and mu1 (m each), the number outside the unit circle
 * (|mu| > 1 + tol) changes.  In the set with more of them, every outside
 * multiplier whose nearest multiplier in the other set is inside has
 * crossed the circle.  All crossing multipliers real and positive: fold
 * (+1); real and negative: period doubling (-1); complex (an odd change
 * of the count is then inconsistent): Neimark-Sacker; anything else, or
 * no crossing found: CONT_EV_STAB.  "Real" means
 * |Im mu| <= FLQ_REAL_TOL (1 + |mu|).
 */
#include <math.h>
#include "flq_internal.h"

static size_t
count_outside (size_t m, const double re[], const double im[], double tol)
{
  size_t i, n = 0;
  for (i = 0; i < m; i++)
    if (hypot (re[i], im[i]) > 1.0 + tol)
      n++;
  return n;
}

cont_event
flq_classify (size_t m, const double mu_re0[], const double mu_im0[],
              const double mu_re1[], const double mu_im1[], double tol)
{
  const double *ure, *uim, *sre, *sim;
  size_t n0, n1, i, j, nreal_pos = 0, nreal_neg = 0, ncomplex = 0, dn;

  if (m == 0 || mu_re0 == NULL || mu_im0 == NULL || mu_re1 == NULL
      || mu_im1 == NULL)
    return CONT_EV_NONE;
  if (!(tol >= 0.0) || !isfinite (tol))
    tol = 0.0;
  n0 = count_outside (m, mu_re0, mu_im0, tol);
  n1 = count_outside (m, mu_re1, mu_im1, tol);
  if (n0 == n1)
    return CONT_EV_NONE;
  if (n1 > n0)
    {
      ure = mu_re1, uim = mu_im1, sre = mu_re0, sim = mu_im0;
      dn = n1 - n0;
    }
  else
    {
      ure = mu_re0, uim = mu_im0, sre = mu_re1, sim = mu_im1;
      dn = n0 - n1;
    }

  for (i = 0; i < m; i++)
    {
      double mod = hypot (ure[i], uim[i]), dmin = HUGE_VAL;
      size_t jmin = 0;
      if (!(mod > 1.0 + tol))
        continue;
      for (j = 0; j < m; j++)
        {
          double d = hypot (ure[i] - sre[j], uim[i] - sim[j]);
          if (d < dmin)
            {
              dmin = d;
              jmin = j;
            }
        }
      if (!isfinite (dmin) || hypot (sre[jmin], sim[jmin]) > 1.0 + tol)
        continue;
      if (fabs (uim[i]) <= FLQ_REAL_TOL * (1.0 + mod))
        {
          if (ure[i] > 0.0)
            nreal_pos++;
          else
            nreal_neg++;
        }
      else
        ncomplex++;
    }

  if (nreal_pos > 0 && nreal_neg == 0 && ncomplex == 0)
    return CONT_EV_FOLD;
  if (nreal_neg > 0 && nreal_pos == 0 && ncomplex == 0)
    return CONT_EV_PD;
  if (ncomplex > 0 && nreal_pos == 0 && nreal_neg == 0 && dn % 2 == 0)
    return CONT_EV_NS;
  return CONT_EV_STAB;
}
