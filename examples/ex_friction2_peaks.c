/* examples/ex_friction2_peaks.c -- dry-friction isolator 2 (Table 3-6):
 * maximum absolute transmissibility over the FRF (a located maximum on the
 * continued branch, not a grid value)
 *   - against the slip force, Fs = 2 ... 40 N at Z/a = 0.045 (Fig. 3-34;
 *     optimum near Fs = 10 N, doc/methods.md, Optimisation), and
 *   - against the excitation level, Z/a = 0.01 ... 0.08 at Fs = 10 N
 *     (Fig. 3-36).
 * Usage: ex_friction2_peaks [H] (H = 1: describing functions).  Writes
 * ex_friction2_peaks.csv (kind,value,Omega_peak,Ta_peak) and .gp/.png. */
#include "ex_friction.h"

static int
peak (size_t nh, const char *s1, const char *s2, double *w, double *T)
{
  const char *sets[4];
  iso_model *m;
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  int st;
  sets[0] = s1, sets[1] = s2, sets[2] = nh == 1 ? "df=1" : NULL;
  sets[3] = NULL;
  m = exf_model ("friction2", "table3-6", sets);
  if (m == NULL)
    return -1;
  fp.nh = nh;
  fp.omega_start = 0.1;
  fp.omega_end = 1.2;
  fp.stability = ISO_FRF_STAB_NONE;
  st = iso_frf_run (m, &fp, NULL, NULL, &r);
  *w = r && r->has_peak ? r->peak.omega : NAN;
  *T = r && r->has_peak ? r->peak.A1 : NAN;
  iso_frf_result_free (r);
  iso_model_free (m);
  return st;
}

int
main (int argc, char **argv)
{
  size_t nh = argc > 1 ? (size_t) atoi (argv[1]) : 1;
  FILE *csv = fopen ("ex_friction2_peaks.csv", "w");
  char s1[32], s2[32];
  double v, w, T;
  if (csv == NULL)
    return 1;
  if (nh < 1)
    nh = 1;
  fprintf (csv, "# curve: peak vs Fs (Z/a = 0.045)\nFs_N,Omega_peak,"
           "Ta_peak\n");
  printf ("Fs/N   Omega_peak  T_a,max   (Z/a = 0.045, H = %zu)\n", nh);
  for (v = 2; v <= 40.01; v += 2)
    {
      snprintf (s1, sizeof s1, "Fs=%g", v);
      peak (nh, "Zhat=0.045", s1, &w, &T);
      fprintf (csv, "%g,%.6f,%.6f\n", v, w, T);
      printf ("%5.1f %10.5f %9.5f\n", v, w, T);
    }
  fprintf (csv, "\n\n# curve: peak vs Z/a (Fs = 10 N)\nZhat,Omega_peak,"
           "Ta_peak\n");
  printf ("Z/a    Omega_peak  T_a,max   (Fs = 10 N)\n");
  for (v = 0.01; v <= 0.0801; v += 0.005)
    {
      snprintf (s2, sizeof s2, "Zhat=%g", v);
      peak (nh, "Fs=10", s2, &w, &T);
      fprintf (csv, "%g,%.6f,%.6f\n", v, w, T);
      printf ("%6.3f %10.5f %9.5f\n", v, w, T);
    }
  fclose (csv);
  {
    FILE *g = fopen ("ex_friction2_peaks.gp", "w");
    if (g)
      {
        fprintf (g, "set terminal pngcairo size 1200,500\n"
                 "set output 'ex_friction2_peaks.png'\n"
                 "set datafile separator ','\nset key autotitle columnheader\n"
                 "set multiplot layout 1,2\nset grid\nset ylabel 'max T_a'\n"
                 "set xlabel 'Fs (N)'\nplot 'ex_friction2_peaks.csv' index 0 "
                 "using 1:3 with linespoints\nset xlabel 'Z/a'\n"
                 "plot '' index 1 using 1:3 with linespoints\n"
                 "unset multiplot\n");
        fclose (g);
        if (GNUPLOT_PATH[0] && system ("'" GNUPLOT_PATH "' "
                                       "ex_friction2_peaks.gp") != 0)
          fprintf (stderr, "gnuplot failed (CSV is complete)\n");
      }
  }
  printf ("wrote ex_friction2_peaks.csv\n");
  return 0;
}
