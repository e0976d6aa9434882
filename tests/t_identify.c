/* tests/t_identify.c -- identification of the elastomer laws from
 * synthetic measurements: records y(t), F(t) generated
 * from known k_stc, k_dyn(U), eta(U) by an independent per-harmonic
 * complex-stiffness synthesis; exact data must be recovered to round-off,
 * noisy data within the noise (3 standard errors), and bad records are
 * refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "cont.h"
#include "rubber_identify.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define A_MM 47.5
#define L0_MM 50.0
#define KSTC 92.0
#define KA -67.39
#define KB 321.93
#define NTEST 13
#define NSAMP 3000
#define NH 24

static const double ETA[5] = { -0.21, 0.15, -0.021, 0.0013, -3.1e-5 };

static double
eta_law (double U)
{
  return ETA[0] + U * (ETA[1] + U * (ETA[2] + U * (ETA[3] + U * ETA[4])));
}

/* Record of a test at amplitude U (mm), frequency fu (Hz of u), phase
 * ph0, nsamp samples over 'per' periods of u; noise sy (mm), sF (N). */
static void
synth (double U, double fu, double ph0, double per, size_t nsamp, double sy,
       double sF, gsl_rng *rng, double t[], double y[], double F[])
{
  enum { K = 1024 };
  double c[NH + 1], s[NH + 1], Y0 = 0.0, kd = KA * log (U) + KB,
                                       eta = eta_law (U);
  size_t i;
  int j, k;
  /* Fourier series of y(psi) = sqrt(U^2 sin^2 psi + a^2) - L0 in psi */
  for (k = 0; k <= NH; k++)
    c[k] = s[k] = 0.0;
  for (j = 0; j < K; j++)
    {
      double ps = 2 * M_PI * j / K, u = U * sin (ps);
      double v = sqrt (u * u + A_MM * A_MM) - L0_MM;
      Y0 += v / K;
      for (k = 1; k <= NH; k++)
        {
          c[k] += 2.0 / K * v * cos (k * ps);
          s[k] += 2.0 / K * v * sin (k * ps);
        }
    }
  for (i = 0; i < nsamp; i++)
    {
      double ti = per / fu * (double) i / (double) nsamp;
      double ps = 2 * M_PI * fu * ti + ph0, u = U * sin (ps), f;
      f = KSTC * Y0;
      for (k = 1; k <= NH; k++)
        f += kd * (c[k] * cos (k * ps) + s[k] * sin (k * ps)
                   + eta * (-c[k] * sin (k * ps) + s[k] * cos (k * ps)));
      t[i] = 1.5 + ti;
      y[i] = sqrt (u * u + A_MM * A_MM) - L0_MM;
      F[i] = f;
      if (rng)
        {
          y[i] += gsl_ran_gaussian (rng, sy);
          F[i] += gsl_ran_gaussian (rng, sF);
        }
    }
}

int
main (void)
{
  static double t[NSAMP], y[NSAMP], F[NSAMP];
  iso_rubber_test tests[NTEST];
  iso_rubber_fit fit;
  iso_rubber_id *w;
  gsl_rng *rng;
  size_t i, j;
  int st, ok;
  double maxe;

  w = iso_rubber_id_alloc (NSAMP, 4, &st);
  tap_ok (w != NULL && st == CONT_OK, "workspace allocated");
  tap_ok (iso_rubber_id_alloc (10, 4, &st) == NULL && st == CONT_EINVAL,
          "too small a workspace refused");

  /* ---- exact data ------------------------------------------------------ */
  ok = 1;
  maxe = 0.0;
  for (i = 0; i < NTEST; i++)
    {
      double U = 2.0 + (double) i, fu = 0.5 + 0.29 * (double) i, e;
      synth (U, fu, 0.3 + 0.7 * (double) i, 6.37, NSAMP, 0, 0, NULL, t, y, F);
      st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[i]);
      if (st != CONT_OK)
        ok = 0;
      e = fabs (tests[i].U - U) / U;
      e = fmax (e, fabs (tests[i].freq - fu) / fu);
      e = fmax (e, fabs (tests[i].k_stc - KSTC) / KSTC);
      e = fmax (e, fabs (tests[i].k_dyn - (KA * log (U) + KB)) / 100.0);
      e = fmax (e, fabs (tests[i].eta - eta_law (U)));
      maxe = fmax (maxe, e);
    }
  tap_ok (ok && maxe < 1e-7,
          "exact records: U, frequency, k_stc, k_dyn, eta of 13 tests "
          "recovered (max rel. error %.2g)",
          maxe);
  tap_close (tests[3].Y2, -5.0 * 5.0 / (4 * A_MM), 0.02 * 25 / (4 * A_MM),
             "Y2 = -U^2/(4a) to leading order (U = 5 mm: %.5f)",
             tests[3].Y2);
  tap_close (tests[3].h_h, -tests[3].F2s / tests[3].Y2, 1e-12,
             "h_h = -F2s/Y2 (dissipative sign: eta > 0)");
  st = iso_rubber_id_fit (w, NTEST, tests, 4, &fit);
  tap_ok (st == CONT_OK && fabs (fit.A - KA) < 1e-5 && fabs (fit.B - KB) < 1e-5,
          "exact: k_dyn = %.8f ln U + %.8f (true %g, %g)", fit.A, fit.B, KA,
          KB);
  maxe = 0.0;
  for (j = 0; j < 5; j++)
    maxe = fmax (maxe, fabs (fit.eta[j] - ETA[j]) * pow (10.0, (double) j));
  tap_ok (st == CONT_OK && maxe < 1e-6,
          "exact: eta polynomial coefficients recovered (max err * 10^j: "
          "%.2g)",
          maxe);
  tap_close (fit.k_stc, KSTC, 1e-7, "exact: k_stc = %.9f N/mm", fit.k_stc);

  /* ---- noisy data: within the noise ----------------------------------- */
  rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 20261214);
  ok = 1;
  for (i = 0; i < NTEST; i++)
    {
      double U = 2.0 + (double) i, fu = 0.5 + 0.29 * (double) i;
      synth (U, fu, 1.1 * (double) i, 8.2, NSAMP, 0.002, 0.05, rng, t, y, F);
      st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[i]);
      if (st != CONT_OK)
        ok = 0;
    }
  tap_ok (ok, "noisy records (sigma_y = 2 um, sigma_F = 0.05 N) analysed; "
              "rms residuals %.3g mm, %.3g N (= the noise)",
          tests[5].rms_y, tests[5].rms_F);
  tap_ok (fabs (tests[5].rms_y - 0.002) < 3e-4
              && fabs (tests[5].rms_F - 0.05) < 7e-3,
          "fit residuals equal the injected noise");
  st = iso_rubber_id_fit (w, NTEST, tests, 4, &fit);
  tap_diag ("noisy fits: reduced chi^2 %.3f (k_dyn), %.3f (eta)",
            fit.chi2_kdyn, fit.chi2_eta);
  tap_ok (st == CONT_OK && fabs (fit.A - KA) < 3 * fit.sA
              && fabs (fit.B - KB) < 3 * fit.sB && fit.sA < 2.0,
          "noisy: A = %.3f +- %.3f (true %g), B = %.3f +- %.3f (true %g)",
          fit.A, fit.sA, KA, fit.B, fit.sB, KB);
  ok = st == CONT_OK;
  for (j = 0; j < 5; j++)
    if (!(fabs (fit.eta[j] - ETA[j]) < 3 * fit.seta[j]))
      ok = 0;
  tap_ok (ok,
          "noisy: eta coefficients within 3 standard errors (e0 %.4f +- "
          "%.4f, e1 %.4f +- %.4f, e4 %.3g +- %.2g)",
          fit.eta[0], fit.seta[0], fit.eta[1], fit.seta[1], fit.eta[4],
          fit.seta[4]);
  tap_ok (fabs (fit.k_stc - KSTC) < 3 * fit.sk_stc / sqrt ((double) NTEST)
              + 1e-3,
          "noisy: k_stc = %.4f +- %.4f N/mm (true 92)", fit.k_stc,
          fit.sk_stc);
  gsl_rng_free (rng);

  /* ---- bad input ------------------------------------------------------- */
  synth (5.0, 1.0, 0.0, 6.0, NSAMP, 0, 0, NULL, t, y, F);
  y[100] = NAN;
  st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[0]);
  tap_ok (st == CONT_EINVAL, "NaN sample refused");
  synth (5.0, 1.0, 0.0, 6.0, NSAMP, 0, 0, NULL, t, y, F);
  t[200] = t[199];
  st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[0]);
  tap_ok (st == CONT_EINVAL, "non-increasing time refused");
  synth (5.0, 1.0, 0.0, 0.4, NSAMP, 0, 0, NULL, t, y, F);
  st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[0]);
  tap_ok (st == CONT_EINVAL, "record shorter than two periods of y refused");
  st = iso_rubber_id_fit (w, 3, tests, 4, &fit);
  tap_ok (st == CONT_EINVAL, "eta degree 4 from 3 tests refused");
  iso_rubber_id_free (w);
  iso_rubber_id_free (NULL);
  return tap_done ();
}
