/* tests/t_flq_mathieu.c -- period doubling in the damped Mathieu equation.
 *
 * q'' + 2 zeta q' + (1 + eps cos(Omega tau)) q = 0 has the periodic
 * solution q = 0 for every pump frequency Omega.  Near Omega = 2 it loses
 * stability in the principal parametric tongue, whose first-order
 * boundary is (1 - Omega^2/4)^2 + (zeta Omega)^2 = eps^2 / 4: a real
 * multiplier leaves the unit circle through -1, the exponents sit on the
 * edge Im lambda = +-Omega/2 where Hill's selection must not take both
 * copies of one multiplier.  The parametric term is a time-domain force
 * f = eps cos(theta) q with df/dq = eps cos(theta).  Checks: stable
 * outside, unstable inside (real negative multiplier < -1), Hill (a), (b)
 * and monodromy agree to 1e-6; flq_classify says PD across the boundary;
 * both tongue edges located by bisection with Hill and with the monodromy
 * agree to 1e-6 and lie within O(eps^2) of the first-order formula. */
#include <math.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = 0, P_ZETA, P_EPS, NP };
#define NH 7
#define NX (2 * NH + 1)

static int
mat_force (size_t ndof, size_t nt, const double theta[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) qd, (void) np, (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    {
      double k = p[P_EPS] * cos (theta[j]);
      f[j] = k * q[j];
      if (df_dq)
        df_dq[j] = k;
    }
  return 0;
}

static double
wrap (double x, double w)
{
  return x - w * nearbyint (x / w);
}

static double
set_distance (const double re1[], const double im1[], const double re2[],
              const double im2[], double omega)
{
  double d1 = fmax (hypot (re1[0] - re2[0], wrap (im1[0] - im2[0], omega)),
                    hypot (re1[1] - re2[1], wrap (im1[1] - im2[1], omega)));
  double d2 = fmax (hypot (re1[0] - re2[1], wrap (im1[0] - im2[1], omega)),
                    hypot (re1[1] - re2[0], wrap (im1[1] - im2[0], omega)));
  return fmin (d1, d2);
}

/* max Re lambda at Omega by Hill (method > 0) or monodromy (0). */
static double
max_re (flq_workspace *w, hb_model *hm, double p[], double Om, unsigned method)
{
  double X[NX] = { 0 };
  flq_result res;
  int st;
  p[P_OMEGA] = Om;
  st = method ? flq_hill_model (w, hm, X, p, method, 1e-9, &res)
              : flq_monodromy (w, hm, X, p, 1e-12, 1e-9, &res);
  return st == CONT_OK ? res.max_re : NAN;
}

/* Bisection for max Re lambda = 0 between a (stable) and b (unstable). */
static double
edge (flq_workspace *w, hb_model *hm, double p[], double a, double b,
      unsigned method)
{
  int i;
  for (i = 0; i < 60; i++)
    {
      double c = 0.5 * (a + b);
      if (max_re (w, hm, p, c, method) > 0.0)
        b = c;
      else
        a = c;
    }
  return 0.5 * (a + b);
}

int
main (void)
{
  hb_system sys = { 0 };
  flq_workspace *w;
  hb_model *hm;
  flq_result res;
  const double Oms[] = { 1.6, 1.95, 2.0, 2.05, 2.5 };
  const int unst[] = { 0, 1, 1, 1, 0 };
  double p[NP], X[NX] = { 0 }, R[NX], mu_re[5][2], mu_im[5][2];
  size_t i;
  int st;

  sys = fx_sdof (NP, fx_osc_mck, mat_force, HB_JAC_LOCAL, NULL);
  hm = hb_model_alloc (&sys, NH, 0, HB_ALL, &st);
  w = flq_workspace_alloc (1, NH, &st);
  if (!tap_ok (hm != NULL && w != NULL, "allocations"))
    return tap_done ();
  p[P_ZETA] = 0.01;
  p[P_EPS] = 0.2;

  for (i = 0; i < sizeof Oms / sizeof Oms[0]; i++)
    {
      double Om = Oms[i], are[2], aim[2], bre[2], bim[2], rn = 0.0;
      size_t j;
      p[P_OMEGA] = Om;
      st = hb_model_residual (hm, X, p, R);
      for (j = 0; j < NX; j++)
        rn = fmax (rn, fabs (R[j]));
      tap_ok (st == CONT_OK && rn == 0.0, "Omega=%g: q = 0 solves the HB", Om);
      st = flq_hill_model (w, hm, X, p, FLQ_BOTH, 1e-9, &res);
      if (!tap_ok (st == CONT_OK, "Omega=%g: Hill (%s)", Om, cont_strerror (st)))
        continue;
      for (j = 0; j < 2; j++)
        {
          are[j] = res.re[j], aim[j] = res.im[j];
          bre[j] = res.re_b[j], bim[j] = res.im_b[j];
          mu_re[i][j] = res.mu_re[j], mu_im[i][j] = res.mu_im[j];
        }
      tap_ok (!res.disagree, "Omega=%g: criteria agree", Om);
      tap_ok ((res.nunstable > 0) == unst[i], "Omega=%g: %s (max Re %.6g)", Om,
              unst[i] ? "unstable" : "stable", res.max_re);
      tap_close (are[0] + are[1], -2.0 * p[P_ZETA], 1e-9,
                 "Omega=%g: sum Re lambda = -2 zeta (distinct multipliers)", Om);
      if (unst[i])
        tap_ok (res.mu_re[0] < -1.0
                    && fabs (res.mu_im[0]) <= 1e-9 * fabs (res.mu_re[0])
                    && fabs (fabs (aim[0]) - 0.5 * Om) <= 1e-9,
                "Omega=%g: real multiplier %.10g < -1, Im lambda = Omega/2",
                Om, res.mu_re[0]);
      st = flq_monodromy (w, hm, X, p, 1e-12, 1e-9, &res);
      if (!tap_ok (st == CONT_OK, "Omega=%g: monodromy", Om))
        continue;
      tap_close (set_distance (are, aim, bre, bim, Om), 0.0, 1e-6,
                 "Omega=%g: (a) = (b)", Om);
      tap_close (set_distance (are, aim, res.re, res.im, Om), 0.0, 1e-6,
                 "Omega=%g: (a) = monodromy", Om);
      tap_close (set_distance (bre, bim, res.re, res.im, Om), 0.0, 1e-6,
                 "Omega=%g: (b) = monodromy", Om);
      tap_ok ((res.nunstable > 0) == unst[i], "Omega=%g: monodromy %s", Om,
              unst[i] ? "unstable" : "stable");
    }

  tap_ok (flq_classify (2, mu_re[4], mu_im[4], mu_re[3], mu_im[3], 1e-7)
              == CONT_EV_PD,
          "classify 2.5 -> 2.05: period doubling");
  tap_ok (flq_classify (2, mu_re[1], mu_im[1], mu_re[0], mu_im[0], 1e-7)
              == CONT_EV_PD,
          "classify 1.95 -> 1.6: period doubling");

  {
    double lo_h = edge (w, hm, p, 1.6, 2.0, FLQ_BOTH);
    double lo_m = edge (w, hm, p, 1.6, 2.0, 0);
    double hi_h = edge (w, hm, p, 2.5, 2.0, FLQ_BOTH);
    double hi_m = edge (w, hm, p, 2.5, 2.0, 0);
    /* first-order edges: 1 - W^2/4 = +-sqrt(eps^2/4 - zeta^2 W^2) */
    double e = p[P_EPS], z = p[P_ZETA], lo1 = 2.0, hi1 = 2.0;
    for (i = 0; i < 50; i++)
      {
        lo1 = 2.0 * sqrt (1.0 - sqrt (e * e / 4.0 - z * z * lo1 * lo1));
        hi1 = 2.0 * sqrt (1.0 + sqrt (e * e / 4.0 - z * z * hi1 * hi1));
      }
    tap_close (lo_h, lo_m, 1e-6, "lower tongue edge: Hill %.10g = monodromy",
               lo_h);
    tap_close (hi_h, hi_m, 1e-6, "upper tongue edge: Hill %.10g = monodromy",
               hi_h);
    tap_close (lo_h, lo1, 2.0 * e * e, "lower edge within O(eps^2) of %.6g",
               lo1);
    tap_close (hi_h, hi1, 2.0 * e * e, "upper edge within O(eps^2) of %.6g",
               hi1);
  }

  flq_workspace_free (w);
  hb_model_free (hm);
  return tap_done ();
}
