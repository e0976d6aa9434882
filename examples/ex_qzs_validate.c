/* examples/ex_qzs_validate.c -- Fig. 3-18: harmonic balance vs time
 * integration for the QZS isolator with geometrically nonlinear damping
 * (delta = 2, gamma = 1, xi = 0.015, xi_h = 0.05, Z/a = 0.035).
 *
 *   ex_qzs_validate [H]   (default H = 7)
 *
 * Traces the HBM branch (Hill stability), then integrates the equation of
 * motion (GSL odeiv2, libcont td_sweep) sweeping Omega up and then down,
 * each frequency starting from the state left by the previous one, so
 * that both stable branches of the jump region are found.  At every
 * frequency the steady-state first harmonic is compared with the HB
 * solution that Newton reaches from it.  Writes ex_qzs_validate.csv
 * (block 0: HBM branch; block 1: sweep up; block 2: sweep down) and a
 * gnuplot script. */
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
#include "td.h"

#define NW 30

int
main (int argc, char **argv)
{
  size_t nh = argc > 1 ? (size_t) atoi (argv[1]) : 7, i, n;
  iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  const hb_plan *hp;
  td_params tp = td_params_default ();
  double w[NW], y[2] = { 0, 0 }, *X, *Xh, p[7], maxd = 0.0;
  int dir, st;
  FILE *csv = fopen ("ex_qzs_validate.csv", "w"), *gp;
  if (!m || !csv || nh < 1)
    return 3;
  iso_model_preset (m, "table3-1");
  iso_model_set_str (m, "Zhat=0.035");
  iso_model_set_str (m, "xi_h=0.05");
  if (iso_model_build (m) != CONT_OK)
    return 1;
  par.nh = nh;
  par.omega_start = 0.01;
  par.omega_end = 1.5;
  f = iso_frf_alloc (m, &par, &st);
  hp = iso_frf_plan (f);
  n = iso_frf_n (f);
  X = calloc (n, sizeof *X);
  Xh = calloc (n, sizeof *Xh);
  X[hb_plan_index (hp, 1, HB_SIN, 0)] = cbrt (4.0 / 3.0 * 1e-4 * 0.035);
  st = iso_frf_trace (f, NULL, X, NULL, NULL, &r);
  printf ("HBM (H = %zu): %zu points, peak T_a %.4f at Omega %.4f, %zu "
          "folds\n", nh, r->npoints, r->peak.A1, r->peak.omega, r->nfolds);
  fprintf (csv, "# HBM H = %zu\nHBM,Omega,Ta,phase_deg,stable\n", nh);
  for (i = 0; i < r->npoints; i++)
    fprintf (csv, "HBM,%.8f,%.8f,%.6f,%d\n", r->omega[i], r->A1[i],
             r->phase_deg[i], r->stable[i]);
  fprintf (csv, "\n\n");
  memcpy (p, iso_model_p (m), sizeof p);
  printf ("%-6s %8s %14s %14s %10s\n", "sweep", "Omega", "T_a (time)",
          "T_a (HBM)", "|diff|");
  for (dir = 0; dir < 2; dir++)
    {
      double *Xt = calloc (NW * n, sizeof *Xt);
      for (i = 0; i < NW; i++)
        w[i] = dir == 0 ? 0.01 + 0.01 * (double) i
                        : 0.01 + 0.01 * (double) (NW - 1 - i);
      st = td_sweep (iso_model_system (m), p, w, NW, y, hp, &tp, Xt);
      if (st != CONT_OK)
        fprintf (stderr, "time integration stopped: %s\n",
                 cont_strerror (st));
      fprintf (csv, "# time integration, sweep %s\ntime %s,Omega,Ta\n",
               dir ? "down" : "up", dir ? "down" : "up");
      for (i = 0; i < NW; i++)
        {
          iso_output ot, oh;
          int stab = -1;
          p[0] = w[i];
          iso_model_output (m, hp, Xt + i * n, p, &ot);
          memcpy (Xh, Xt + i * n, n * sizeof *Xh);
          if (iso_frf_solve (f, p, Xh) == CONT_OK
              && iso_frf_point (f, Xh, p, &oh, &stab) == CONT_OK)
            {
              printf ("%-6s %8.4f %14.8f %14.8f %10.2g%s\n",
                      dir ? "down" : "up", w[i], ot.A1, oh.A1,
                      fabs (ot.A1 - oh.A1), stab == 1 ? "" : " (unstable?)");
              if (fabs (ot.A1 - oh.A1) > maxd)
                maxd = fabs (ot.A1 - oh.A1);
            }
          fprintf (csv, "time %s,%.8f,%.8f\n", dir ? "down" : "up", w[i],
                   ot.A1);
        }
      fprintf (csv, "\n\n");
      free (Xt);
    }
  printf ("largest |T_a(time) - T_a(HBM)| = %.3g\n", maxd);
  fclose (csv);
  if ((gp = fopen ("ex_qzs_validate.gp", "w")))
    {
      fprintf (gp, "set terminal pngcairo noenhanced size 900,600\n"
                   "set output 'ex_qzs_validate.png'\n"
                   "set datafile separator ','\nset logscale y\nset grid\n"
                   "set xlabel 'Omega'\nset ylabel 'T_a'\n"
                   "plot 'ex_qzs_validate.csv' index 0 using 2:3 with lines "
                   "title 'HBM', '' index 1 using 2:3 with points pt 6 title "
                   "'time, up', '' index 2 using 2:3 with points pt 2 title "
                   "'time, down'\n");
      fclose (gp);
      if (GNUPLOT_PATH[0] != '\0'
          && system ("'" GNUPLOT_PATH "' ex_qzs_validate.gp 2>/dev/null"))
        fprintf (stderr, "gnuplot failed\n");
    }
  iso_frf_result_free (r);
  free (X);
  free (Xh);
  iso_frf_free (f);
  iso_model_free (m);
  return maxd < 1e-4 ? 0 : 2;
}
