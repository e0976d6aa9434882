/* isolators/core/iso_output.c -- the A1, phase, xmax, Tr and mean outputs
 * of single-DOF base- and force-excited models (see iso.h; the conventions
 * are in doc/models.md, "Conventions").
 *
 * Part of isocont.
 */
#include <math.h>

#include "iso.h"
#include "iso_sdof.h"

#define ISO_OUT_MAXSAMP 1024
#define ISO_OUT_PI 3.14159265358979323846

/* max over theta of |q(theta) + zamp sin theta| from the plan's samples,
 * refined by a parabola through the largest sample and its neighbours. */
static double
signal_max (const hb_plan *hp, const double X[], double zamp)
{
  double q[ISO_OUT_MAXSAMP];
  size_t nt = hb_plan_nt (hp), ndof = hb_plan_ndof (hp), j, jm = 0, K;
  double best = -1.0, dth, ym, y0, yp, den, th, qv[1];
  if (ndof == 1 && nt <= ISO_OUT_MAXSAMP && hb_to_time (hp, X, q, NULL) == 0)
    {
      K = nt;
      for (j = 0; j < K; j++)
        q[j] += zamp * sin (2.0 * ISO_OUT_PI * (double) j / (double) K);
    }
  else
    {
      K = 64 + 8 * hb_plan_nh (hp);
      if (K > ISO_OUT_MAXSAMP)
        K = ISO_OUT_MAXSAMP;
      for (j = 0; j < K; j++)
        {
          double qq[64];
          th = 2.0 * ISO_OUT_PI * (double) j / (double) K;
          if (ndof > 64 || hb_eval (hp, X, th, qq, NULL) != 0)
            return NAN;
          q[j] = qq[0] + zamp * sin (th);
        }
    }
  for (j = 0; j < K; j++)
    if (fabs (q[j]) > best)
      best = fabs (q[j]), jm = j;
  /* parabola through (jm-1, jm, jm+1) in |q| */
  ym = fabs (q[(jm + K - 1) % K]);
  y0 = fabs (q[jm]);
  yp = fabs (q[(jm + 1) % K]);
  den = ym - 2.0 * y0 + yp;
  dth = 2.0 * ISO_OUT_PI / (double) K;
  if (den < 0 && ndof == 1)
    {
      double off = 0.5 * (ym - yp) / den;
      if (fabs (off) <= 1.0)
        {
          th = ((double) jm + off) * dth;
          if (hb_eval (hp, X, th, qv, NULL) == 0)
            {
              double v = fabs (qv[0] + zamp * sin (th));
              if (v > best)
                best = v;
            }
        }
    }
  return best;
}

int
iso_sdof_harmonic1 (const hb_plan *hp, const double X[], double *a1,
                    double *b1, double *x0)
{
  size_t ia = hb_plan_index (hp, 1, HB_COS, 0);
  size_t ib = hb_plan_index (hp, 1, HB_SIN, 0);
  size_t i0 = hb_plan_index (hp, 0, HB_MEAN, 0);
  if (ia == (size_t) -1 || ib == (size_t) -1)
    return CONT_EINVAL;
  *a1 = X[ia];
  *b1 = X[ib];
  *x0 = (i0 == (size_t) -1) ? 0.0 : X[i0];
  return CONT_OK;
}

int
iso_output_base_excited (const hb_plan *hp, const double X[], double Zhat,
                         iso_output *out)
{
  double a1, b1, x0;
  if (hp == NULL || X == NULL || out == NULL || !(Zhat > 0)
      || iso_sdof_harmonic1 (hp, X, &a1, &b1, &x0) != CONT_OK)
    return CONT_EINVAL;
  out->A1 = hypot (a1, b1 + Zhat) / Zhat;
  out->phase_deg = atan2 (a1, b1 + Zhat) * (180.0 / ISO_OUT_PI);
  out->Tr = hypot (a1, b1) / Zhat;
  out->mean = x0 / Zhat;
  out->xmax = signal_max (hp, X, Zhat) / Zhat;
  return CONT_OK;
}

int
iso_output_force_excited (const hb_plan *hp, const double X[],
                          iso_output *out)
{
  double a1, b1, x0;
  if (hp == NULL || X == NULL || out == NULL
      || iso_sdof_harmonic1 (hp, X, &a1, &b1, &x0) != CONT_OK)
    return CONT_EINVAL;
  out->A1 = hypot (a1, b1);
  out->phase_deg = atan2 (-b1, a1) * (180.0 / ISO_OUT_PI);
  out->Tr = NAN;
  out->mean = x0;
  out->xmax = signal_max (hp, X, 0.0);
  return CONT_OK;
}
