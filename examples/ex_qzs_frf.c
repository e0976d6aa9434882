/* examples/ex_qzs_frf.c -- frequency-response families of the QZS isolator
 * (thesis §3.1-3.2, Table 3-1 with L0 = 0.16 m: delta = 2, gamma = 1,
 * xi = 0.015).
 *
 *   ex_qzs_frf taylor [H]   Figs. 3-7..3-9: exact law vs Taylor orders 3,
 *                           5, 7 at Z/a = 0.025, 0.035, 0.045
 *   ex_qzs_frf zhat [H]     Fig. 3-10: Z/a = 0.01 ... 0.05
 *   ex_qzs_frf load [H]     Figs. 3-11/3-12: w_hat = 0.9 ... 1.2 at
 *                           Z/a = 0.035 (all harmonics; bias = mean column)
 *   ex_qzs_frf gamma [H]    Fig. 3-13: gamma = 0.6 ... 1, xi = 0.02,
 *                           Z/a = 0.035
 *   ex_qzs_frf damping [H]  Fig. 3-17: xi_h = 0 ... 0.1 at Z/a = 0.035
 *
 * H = 1 (default) is the thesis's single harmonic.  Writes
 * ex_qzs_MODE.csv (one block per curve: label,Omega,Ta,phase_deg,Tr,xmax,
 * mean,stable), ex_qzs_MODE.gp and, with gnuplot, ex_qzs_MODE.png; prints
 * the peaks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* gnuplot executable: the build passes configure's; "" skips plotting */
#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif
#include "iso.h"
#include "iso_frf.h"

/* Static deflection of the exact law under w_hat (bisection). */
static double
deflection (double what)
{
  double pw = (what - 1) * sqrt (3.0), lo = -3, hi = 3;
  int i;
  for (i = 0; i < 100; i++)
    {
      double u = 0.5 * (lo + hi);
      if (2 * u - 2 * u / sqrt (u * u + 1) + pw > 0)
        hi = u;
      else
        lo = u;
    }
  return 0.5 * (lo + hi);
}

int
main (int argc, char **argv)
{
  const char *mode = argc > 1 ? argv[1] : "zhat";
  size_t nh = argc > 2 ? (size_t) atoi (argv[2]) : 1, i, k;
  const char *sets[12][3];
  int ns = 0, all = 0, j;
  double w1 = 3.0; /* Omega range [0.01, w1] */
  char fn[64];
  FILE *csv, *gp;
  if (nh < 1)
    nh = 1;
  memset (sets, 0, sizeof sets);
#define CURVE(a, b, c) (sets[ns][0] = a, sets[ns][1] = b, sets[ns++][2] = c)
  if (strcmp (mode, "taylor") == 0)
    {
      static const char *z[] = { "Zhat=0.025", "Zhat=0.035", "Zhat=0.045" };
      static const char *t[] = { "taylor=0", "taylor=3", "taylor=5",
                                 "taylor=7" };
      for (j = 0; j < 12; j++)
        CURVE (z[j / 4], t[j % 4], NULL);
    }
  else if (strcmp (mode, "zhat") == 0)
    {
      CURVE ("Zhat=0.01", 0, 0), CURVE ("Zhat=0.02", 0, 0);
      CURVE ("Zhat=0.03", 0, 0), CURVE ("Zhat=0.04", 0, 0);
      CURVE ("Zhat=0.05", 0, 0);
    }
  else if (strcmp (mode, "load") == 0)
    {
      CURVE ("Zhat=0.035", "w_hat=0.9", 0), CURVE ("Zhat=0.035", "w_hat=1", 0);
      CURVE ("Zhat=0.035", "w_hat=1.1", 0);
      CURVE ("Zhat=0.035", "w_hat=1.2", 0);
      all = 1, w1 = 2.0;
    }
  else if (strcmp (mode, "gamma") == 0)
    {
      CURVE ("Zhat=0.035", "xi=0.02", "gamma=0.6");
      CURVE ("Zhat=0.035", "xi=0.02", "gamma=0.8");
      CURVE ("Zhat=0.035", "xi=0.02", "gamma=0.9");
      CURVE ("Zhat=0.035", "xi=0.02", "gamma=1");
    }
  else if (strcmp (mode, "damping") == 0)
    {
      CURVE ("Zhat=0.035", "xi_h=0", 0), CURVE ("Zhat=0.035", "xi_h=0.025", 0);
      CURVE ("Zhat=0.035", "xi_h=0.05", 0), CURVE ("Zhat=0.035", "xi_h=0.1", 0);
    }
  else
    {
      fprintf (stderr, "usage: %s taylor|zhat|load|gamma|damping [H]\n",
               argv[0]);
      return 2;
    }
  snprintf (fn, sizeof fn, "ex_qzs_%s.csv", mode);
  if (!(csv = fopen (fn, "w")))
    return 3;
  printf ("qzs, Table 3-1, mode %s, H = %zu\n", mode, nh);
  for (j = 0; j < ns; j++)
    {
      iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
      iso_frf_params par = iso_frf_params_default ();
      iso_frf_result *r = NULL;
      iso_frf *f;
      double *X0;
      char label[96];
      const hb_plan *hp;
      iso_model_preset (m, "table3-1");
      snprintf (label, sizeof label, "%s", sets[j][0]);
      for (k = 0; k < 3; k++)
        if (sets[j][k])
          {
            iso_model_set_str (m, sets[j][k]);
            if (k)
              snprintf (label + strlen (label), sizeof label - strlen (label),
                        " %s", sets[j][k]);
          }
      if (iso_model_build (m) != CONT_OK)
        {
          fprintf (stderr, "%s: %s\n", label, iso_model_errmsg (m));
          return 1;
        }
      par.nh = nh;
      par.flags = all ? HB_ALL : -1;
      par.omega_start = 0.01;
      par.omega_end = w1;
      par.store_coeffs = 1;
      f = iso_frf_alloc (m, &par, NULL);
      hp = iso_frf_plan (f);
      X0 = calloc (iso_frf_n (f), sizeof *X0);
      /* start near the quasi-static response, u = u0 + b1 sin(theta) with
         the static deflection u0 and the cubic's amplitude (4/3 Omega^2
         Zhat)^(1/3): at X = 0 the QZS spring has no stiffness */
      X0[hb_plan_index (hp, 1, HB_SIN, 0)]
          = cbrt (4.0 / 3.0 * 1e-4 * iso_model_p (m)[4]);
      if (all)
        X0[0] = deflection (iso_model_p (m)[iso_model_pindex (m, "w_hat")]);
      iso_frf_trace (f, NULL, X0, NULL, NULL, &r);
      fprintf (csv, "# curve: %s\n%s,Omega,Ta,phase_deg,Tr,xmax,mean,stable\n",
               label, label);
      for (i = 0; r && i < r->npoints; i++)
        fprintf (csv, "%s,%.8f,%.8f,%.6f,%.8f,%.8f,%.8f,%d\n", label,
                 r->omega[i], r->A1[i], r->phase_deg[i], r->Tr[i], r->xmax[i],
                 all ? r->X[i * r->ncoef + hb_plan_index (hp, 0, HB_MEAN, 0)]
                     : 0.0,
                 r->stable[i]);
      fprintf (csv, "\n\n");
      if (r && r->has_peak)
        printf ("%-34s peak T_a %9.4f at Omega %.4f, %zu folds%s%s\n", label,
                r->peak.A1, r->peak.omega, r->nfolds,
                r->status ? "; stopped: " : "", r->status ? r->message : "");
      iso_frf_result_free (r);
      free (X0);
      iso_frf_free (f);
      iso_model_free (m);
    }
  fclose (csv);
  snprintf (fn, sizeof fn, "ex_qzs_%s.gp", mode);
  if ((gp = fopen (fn, "w")))
    {
      fprintf (gp, "set terminal pngcairo noenhanced size 900,600\n"
                   "set output 'ex_qzs_%s.png'\nset datafile separator ','\n"
                   "set logscale y\nset grid\n"
                   "set xlabel 'Omega = omega/omega0 (1)'\n"
                   "set ylabel 'transmissibility Ta (1)'\n"
                   "set key outside right\nplot ", mode);
      /* stable (and not computed) parts solid, unstable dashed */
      for (j = 0; j < ns; j++)
        fprintf (gp, "%s'ex_qzs_%s.csv' index %d using 2:($8 != 0 ? $3 : "
                     "NaN) with lines lc %d title columnhead(1), \\\n"
                     "     '' index %d using 2:($8 == 0 ? $3 : NaN) with "
                     "lines lc %d dt 2 notitle", j ? ", \\\n     " : "", mode,
                 j, j + 1, j, j + 1);
      fprintf (gp, "\n");
      fclose (gp);
      if (GNUPLOT_PATH[0] != '\0')
        {
          char cmd[512];
          snprintf (cmd, sizeof cmd, "'%s' %s 2>/dev/null", GNUPLOT_PATH, fn);
          if (system (cmd) != 0)
            fprintf (stderr, "gnuplot failed on %s\n", fn);
        }
    }
  return 0;
}
