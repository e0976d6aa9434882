/* examples/ex_rubber_identify.c -- the elastomer characterisation of
 * thesis §4.5 (Figs. 4-16..4-18) on synthetic measurements.
 *
 * Writes ex_rubber_tests.csv (columns test,t,y,F; y in mm, F in N): 13
 * tests at U = 2..14 mm and 0.5..4 Hz whose force follows the thesis's
 * laws (k_stc = 92 N/mm, k_dyn = -67.39 ln U + 321.93 N/mm, eta(U) of
 * eq. 4-35) as a complex stiffness per harmonic of y, plus Gaussian noise
 * (2 um, 0.05 N).  Then analyses the tests with the library and writes
 * ex_rubber_props.csv (U, k_stc, k_dyn, eta per test: the points of
 * Figs. 4-16..4-18) and the fitted laws.  The same CSV goes through
 *   isocont identify rubber --csv ex_rubber_tests.csv
 * which prints the --set options for isocont frf rubber. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "rubber_identify.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define A_MM 47.5
#define L0_MM 50.0
#define NTEST 13
#define NSAMP 2000
#define NH 16

static const double eta_c[5] = { -0.21, 0.15, -0.021, 0.0013, -3.1e-5 };

int
main (void)
{
  static double t[NSAMP], y[NSAMP], F[NSAMP];
  iso_rubber_test tests[NTEST];
  iso_rubber_fit fit;
  iso_rubber_id *w;
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  FILE *fd = fopen ("ex_rubber_tests.csv", "w");
  FILE *fp = fopen ("ex_rubber_props.csv", "w");
  int i, j, k, st;
  if (!rng || !fd || !fp)
    return 3;
  w = iso_rubber_id_alloc (NSAMP, 4, &st);
  if (!w)
    return 2;
  fprintf (fd, "test,t_s,y_mm,F_N\n");
  fprintf (fp, "U_mm,freq_Hz,kstc_Nmm,kdyn_Nmm,eta,kdyn_law,eta_law\n");
  for (i = 0; i < NTEST; i++)
    {
      double U = 2.0 + i, fu = 0.5 + 0.29 * i, kd = -67.39 * log (U) + 321.93;
      double eta = 0.0, c[NH + 1] = { 0 }, s[NH + 1] = { 0 }, Y0 = 0.0;
      for (k = 4; k >= 0; k--)
        eta = eta * U + eta_c[k];
      /* Fourier series of y(psi) = sqrt(U^2 sin^2 psi + a^2) - L0 */
      for (j = 0; j < 512; j++)
        {
          double ps = 2 * M_PI * j / 512, u = U * sin (ps);
          double v = sqrt (u * u + A_MM * A_MM) - L0_MM;
          Y0 += v / 512;
          for (k = 1; k <= NH; k++)
            {
              c[k] += v * cos (k * ps) / 256;
              s[k] += v * sin (k * ps) / 256;
            }
        }
      for (j = 0; j < NSAMP; j++)
        {
          double tj = 8.0 / fu * j / NSAMP, ps = 2 * M_PI * fu * tj, f;
          double u = U * sin (ps);
          f = 92.0 * Y0;
          for (k = 1; k <= NH; k++)
            f += kd * (c[k] * cos (k * ps) + s[k] * sin (k * ps)
                       + eta * (s[k] * cos (k * ps) - c[k] * sin (k * ps)));
          t[j] = tj;
          y[j] = sqrt (u * u + A_MM * A_MM) - L0_MM
                 + gsl_ran_gaussian (rng, 0.002);
          F[j] = f + gsl_ran_gaussian (rng, 0.05);
          fprintf (fd, "%d,%.8f,%.8f,%.6f\n", i + 1, t[j], y[j], F[j]);
        }
      st = iso_rubber_id_test (w, NSAMP, t, y, F, A_MM, L0_MM, &tests[i]);
      if (st != CONT_OK)
        {
          fprintf (stderr, "test %d: %s\n", i + 1, cont_strerror (st));
          return 2;
        }
      fprintf (fp, "%.5f,%.4f,%.5f,%.5f,%.6f,%.5f,%.6f\n", tests[i].U,
               tests[i].freq, tests[i].k_stc, tests[i].k_dyn, tests[i].eta,
               kd, eta);
    }
  st = iso_rubber_id_fit (w, NTEST, tests, 4, &fit);
  if (st != CONT_OK)
    return 2;
  printf ("k_dyn = %.4f (+- %.4f) ln U + %.4f (+- %.4f)   [true -67.39, "
          "321.93]\n", fit.A, fit.sA, fit.B, fit.sB);
  printf ("eta   = %.5f + %.5f U + %.6f U^2 + %.7f U^3 + %.3e U^4\n",
          fit.eta[0], fit.eta[1], fit.eta[2], fit.eta[3], fit.eta[4]);
  printf ("        [true -0.21 + 0.15 U - 0.021 U^2 + 0.0013 U^3 - 3.1e-5 "
          "U^4]\n");
  printf ("k_stc = %.4f N/mm [true 92]\n", fit.k_stc);
  printf ("wrote ex_rubber_tests.csv (for isocont identify rubber --csv) "
          "and ex_rubber_props.csv\n");
  fclose (fd);
  fclose (fp);
  iso_rubber_id_free (w);
  gsl_rng_free (rng);
  return 0;
}
