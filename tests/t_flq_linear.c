/* tests/t_flq_linear.c -- Hill's method on the linear oscillator.
 *
 * u'' + 2 xi u' + u = Omega^2 Zhat sin(Omega tau): the Floquet exponents
 * of any periodic solution are the eigenvalues -xi +- i sqrt(1 - xi^2),
 * defined modulo i Omega.  Checks: both Hill
 * criteria give real parts -xi to 1e-8 and imaginary parts
 * +-sqrt(1 - xi^2) modulo Omega to 1e-8, on both sides of resonance and
 * for Omega below and above twice the natural frequency; the
 * multipliers; the monodromy cross-check; the structure of the Hill
 * matrices (D1 = I (x) C + 2 omega (D (x) M), D2 = I (x) M); an HB_ODD
 * model (Hill on the embedded full set). */
#include <math.h>
#include <stdlib.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = 0, P_XI, P_ZHAT, NP };

static int
lin_excite (const hb_plan *hp, double omega, size_t np, const double p[],
            double Fex[], void *params)
{
  (void) np, (void) params;
  Fex[hb_plan_index (hp, 1, HB_SIN, 0)] = omega * omega * p[P_ZHAT];
  return 0;
}

static hb_system
lin_system (void)
{
  return fx_sdof (NP, fx_osc_mck, NULL, HB_JAC_NONE, lin_excite);
}

/* x reduced to (-w/2, w/2] */
static double
wrap (double x, double w)
{
  return x - w * nearbyint (x / w);
}

/* Checks one set of two exponents against -xi +- i nu modulo omega. */
static void
check_set (const char *what, double Om, const double re[], const double im[],
           double xi, double tol)
{
  double nu = sqrt (1.0 - xi * xi);
  int plus = 0, minus = 0;
  size_t i;
  for (i = 0; i < 2; i++)
    {
      double dp = fabs (wrap (im[i] - nu, Om)), dm = fabs (wrap (im[i] + nu, Om));
      tap_close (re[i], -xi, tol, "%s Omega=%g: Re lambda_%zu = -xi", what, Om,
                 i);
      if (dp <= tol)
        plus++;
      else if (dm <= tol)
        minus++;
      else
        tap_diag ("%s Omega=%g: Im lambda_%zu = %.15g: off by %.3g / %.3g",
                  what, Om, i, im[i], dp, dm);
    }
  tap_ok (plus == 1 && minus == 1,
          "%s Omega=%g: Im lambda = +sqrt(1-xi^2) and -sqrt(1-xi^2) mod Omega",
          what, Om);
}

static void
check_matrices (hb_model *hm, const double X[], const double p[])
{
  const double *J, *D1, *D2;
  const hb_plan *hf = hb_model_full_plan (hm);
  size_t nf = 0, k, r, c, nh = hb_plan_nh (hf);
  double w = p[P_OMEGA], e1 = 0.0, e2 = 0.0;
  int st = hb_model_hill_matrices (hm, X, p, &J, &D1, &D2, &nf);
  tap_ok (st == CONT_OK && nf == 2 * nh + 1, "Hill matrices built, nf = %zu", nf);
  if (st != CONT_OK)
    return;
  /* Expected D1 and D2 for M = 1, C = 2 xi: diag C, (cos_k, sin_k) = 2kw,
   * (sin_k, cos_k) = -2kw; D2 = I. */
  for (r = 0; r < nf; r++)
    for (c = 0; c < nf; c++)
      {
        double d1 = (r == c) ? 2.0 * p[P_XI] : 0.0;
        double d2 = (r == c) ? 1.0 : 0.0;
        for (k = 1; k <= nh; k++)
          {
            size_t ic = hb_plan_index (hf, k, HB_COS, 0);
            size_t is = hb_plan_index (hf, k, HB_SIN, 0);
            if (r == ic && c == is)
              d1 = 2.0 * (double) k * w;
            if (r == is && c == ic)
              d1 = -2.0 * (double) k * w;
          }
        e1 = fmax (e1, fabs (D1[r * nf + c] - d1));
        e2 = fmax (e2, fabs (D2[r * nf + c] - d2));
      }
  tap_close (e1, 0.0, 1e-14,
             "D1 = I(x)C + 2w(D(x)M): k-th block [[C, 2kwM], [-2kwM, C]]");
  tap_close (e2, 0.0, 0.0, "D2 = I(x)M");
}

int
main (void)
{
  const double xi = 0.037, Zhat = 0.013;
  const double Oms[] = { 0.3, 0.77, 1.3, 2.6, 4.1 };
  hb_system sys = lin_system ();
  cont_params par = cont_params_default ();
  flq_workspace *w;
  hb_model *hm, *hodd;
  cont_model m, modd;
  flq_result res;
  double X[15], Xo[8], p[NP];
  size_t i, j;
  int st;

  hm = hb_model_alloc (&sys, 7, 0, HB_ALL, &st);
  hodd = hb_model_alloc (&sys, 7, 0, HB_ODD, &st);
  w = flq_workspace_alloc (1, 7, &st);
  if (!tap_ok (hm && hodd && w, "allocations"))
    return tap_done ();
  hb_model_cont (hm, &m);
  hb_model_cont (hodd, &modd);
  p[P_XI] = xi;
  p[P_ZHAT] = Zhat;

  for (i = 0; i < sizeof Oms / sizeof Oms[0]; i++)
    {
      double Om = Oms[i], T = 2.0 * M_PI / Om, nu = sqrt (1.0 - xi * xi);
      double emax = 0.0;
      p[P_OMEGA] = Om;
      for (j = 0; j < 15; j++)
        X[j] = 0.0;
      st = cont_newton (&m, &par, X, p);
      tap_ok (st == CONT_OK, "Omega=%g: HB solution (%s)", Om, cont_strerror (st));
      if (i == 1)
        check_matrices (hm, X, p);

      st = flq_hill_model (w, hm, X, p, FLQ_BOTH, 1e-9, &res);
      if (!tap_ok (st == CONT_OK && res.nexp == 2, "Omega=%g: flq_hill both (%s)",
                   Om, cont_strerror (st)))
        continue;
      check_set ("Hill (a)", Om, res.re, res.im, xi, 1e-8);
      check_set ("Hill (b)", Om, res.re_b, res.im_b, xi, 1e-8);
      tap_ok (!res.disagree, "Omega=%g: criteria (a) and (b) agree", Om);
      tap_ok (res.nunstable == 0, "Omega=%g: stable", Om);
      tap_close (res.max_re, -xi, 1e-8, "Omega=%g: max Re lambda = -xi", Om);
      for (j = 0; j < 2; j++)
        {
          double r = exp (-xi * T);
          double e = fmin (hypot (res.mu_re[j] - r * cos (nu * T),
                                  res.mu_im[j] - r * sin (nu * T)),
                           hypot (res.mu_re[j] - r * cos (nu * T),
                                  res.mu_im[j] + r * sin (nu * T)));
          emax = fmax (emax, e);
        }
      tap_close (emax, 0.0, 1e-8,
                 "Omega=%g: multipliers exp(-xi T) exp(+-i nu T)", Om);

      st = flq_hill_model (w, hm, X, p, FLQ_IMAG, 1e-9, &res);
      tap_ok (st == CONT_OK && res.re_b == NULL && res.im_b == NULL
                  && !res.disagree,
              "Omega=%g: criterion (a) alone leaves re_b NULL", Om);
      st = flq_hill_model (w, hm, X, p, FLQ_VECTOR, 1e-9, &res);
      tap_ok (st == CONT_OK && res.re == res.re_b && res.im == res.im_b,
              "Omega=%g: criterion (b) alone is the selected set", Om);
      if (st == CONT_OK)
        check_set ("Hill (b) alone", Om, res.re, res.im, xi, 1e-8);

      st = flq_monodromy (w, hm, X, p, 1e-12, 1e-9, &res);
      if (tap_ok (st == CONT_OK && res.nexp == 2 && res.re_b == NULL,
                  "Omega=%g: monodromy (%s)", Om, cont_strerror (st)))
        {
          check_set ("monodromy", Om, res.re, res.im, xi, 1e-8);
          tap_ok (res.nunstable == 0, "Omega=%g: monodromy stable", Om);
        }

      /* Odd-harmonic model: Hill on the full set from the embedded X. */
      for (j = 0; j < 8; j++)
        Xo[j] = 0.0;
      st = cont_newton (&modd, &par, Xo, p);
      tap_ok (st == CONT_OK, "Omega=%g: HB_ODD solution", Om);
      st = flq_hill_model (w, hodd, Xo, p, FLQ_BOTH, 1e-9, &res);
      if (tap_ok (st == CONT_OK, "Omega=%g: Hill on HB_ODD model", Om))
        {
          check_set ("Hill odd (a)", Om, res.re, res.im, xi, 1e-8);
          check_set ("Hill odd (b)", Om, res.re_b, res.im_b, xi, 1e-8);
        }
      st = flq_monodromy (w, hodd, Xo, p, 1e-12, 1e-9, &res);
      if (tap_ok (st == CONT_OK, "Omega=%g: monodromy on HB_ODD model", Om))
        check_set ("monodromy odd", Om, res.re, res.im, xi, 1e-8);
    }

  flq_workspace_free (w);
  hb_model_free (hm);
  hb_model_free (hodd);
  return tap_done ();
}
