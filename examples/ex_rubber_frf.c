/* examples/ex_rubber_frf.c -- the rubber isolator of thesis ch. 4
 * (Table 4-1): Figs. 4-19 (absolute transmissibility) and 4-20 (relative
 * displacement) for Z/a = 0.005, 0.008, 0.010, 0.015, and Tables 4-2/4-3
 * (peak T_a and its frequency: linear system, QZS mechanism with the same
 * kv, a, L0 and gamma = 1/(delta - 1), rubber isolator).
 *
 *   ex_rubber_frf [H]   (default H = 1, the thesis's single harmonic)
 *
 * Writes ex_rubber_frf.csv (one block per level: label,Omega,Ta,
 * phase_deg,U_mm,stable,in_fit_range) and ex_rubber_frf.gp (two plots);
 * prints the table with the thesis's values beside ours. */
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
#include "iso_rubber.h"

static const double zl[4] = { 0.005, 0.008, 0.010, 0.015 };
static const double th_rub_T[4] = { 19.76, 13.28, 12.26, 11.36 };
static const double th_rub_W[4] = { 0.402, 0.506, 0.539, 0.631 };
static const double th_qzs_T[4] = { 1.0, 71.79, 124.4, 167.9 };
static const double th_qzs_W[4] = { 0.0, 1.436, 2.487, 3.358 };

/* Traces model 'name' (preset, Zhat) on [w0, w1]; NULL on failure. */
static iso_frf_result *
run (const char *name, const char *preset, const char *extra, double zh,
     size_t nh, double w0, double w1, iso_model **mout, iso_frf **fout)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  char s[64];
  iso_model_preset (m, preset);
  if (extra)
    iso_model_set_str (m, extra);
  snprintf (s, sizeof s, "Zhat=%g", zh);
  iso_model_set_str (m, s);
  if (iso_model_build (m) != CONT_OK)
    {
      fprintf (stderr, "%s: %s\n", name, iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  par.nh = nh;
  par.omega_start = w0;
  par.omega_end = w1;
  par.store_coeffs = 1;
  *fout = iso_frf_alloc (m, &par, NULL);
  iso_frf_trace (*fout, NULL, NULL, NULL, NULL, &r);
  *mout = m;
  return r;
}

int
main (int argc, char **argv)
{
  size_t nh = argc > 1 ? (size_t) atoi (argv[1]) : 1, i;
  FILE *csv = fopen ("ex_rubber_frf.csv", "w"), *gp;
  int k;
  if (!csv || nh < 1)
    return 3;
  printf ("Tables 4-2/4-3, H = %zu (thesis values in brackets)\n", nh);
  printf ("%-6s | %-14s | %-30s | %-38s\n", "Z/a", "linear T (Om)",
          "QZS T at Om", "rubber T at Om, U at peak");
  for (k = 0; k < 4; k++)
    {
      iso_model *m, *mq, *ml;
      iso_frf *f, *fq, *fl;
      iso_frf_result *r, *rq, *rl;
      double Upk = NAN;
      char label[32];
      int w = -1;
      r = run ("rubber", "table4-1", NULL, zl[k], nh, 0.1, 1.5, &m, &f);
      rq = run ("qzs", "table4-2", NULL, zl[k], nh, 0.001, 5.0, &mq, &fq);
      rl = run ("qzs", "table4-2", "gamma=0", zl[k], nh, 0.5, 1.5, &ml, &fl);
      if (!r || !rq || !rl)
        return 2;
      snprintf (label, sizeof label, "Z/a=%g", zl[k]);
      fprintf (csv, "# curve: %s\n%s,Omega,Ta,phase_deg,U_mm,stable,"
                    "in_fit_range\n", label, label);
      for (i = 0; i < r->npoints; i++)
        {
          double U;
          int o = iso_rubber_amplitude_mm (m, iso_frf_plan (f),
                                           r->X + i * r->ncoef, &U, NULL);
          fprintf (csv, "%s,%.8f,%.8f,%.6f,%.6f,%d,%d\n", label, r->omega[i],
                   r->A1[i], r->phase_deg[i], U, r->stable[i], o == 0);
        }
      fprintf (csv, "\n\n");
      if (r->has_peak)
        w = iso_rubber_amplitude_mm (m, iso_frf_plan (f),
                                     r->X + r->peak.index * r->ncoef, &Upk,
                                     NULL);
      printf ("%-6g | %6.2f (%4.2f) | %8.3f at %6.4f [%g at %g]%s | "
              "%7.3f at %6.4f, %5.2f mm%s [%g at %g]\n",
              zl[k], rl->peak.A1, rl->peak.omega,
              rq->peak.A1, rq->peak.omega, th_qzs_T[k], th_qzs_W[k],
              rq->peak_exact ? "" : "*", r->peak.A1, r->peak.omega, Upk,
              w == 1 ? " (beyond fit!)" : "", th_rub_T[k], th_rub_W[k]);
      iso_frf_result_free (r);
      iso_frf_result_free (rq);
      iso_frf_result_free (rl);
      iso_frf_free (f);
      iso_frf_free (fq);
      iso_frf_free (fl);
      iso_model_free (m);
      iso_model_free (mq);
      iso_model_free (ml);
    }
  printf ("(* no resonance: T_a is largest at the start, Omega -> 0)\n");
  fclose (csv);
  if ((gp = fopen ("ex_rubber_frf.gp", "w")))
    {
      int c;
      const char *what[2] = { "3", "5" }, *yl[2] = { "T_a", "U [mm]" };
      for (c = 0; c < 2; c++)
        {
          fprintf (gp, "set terminal pngcairo noenhanced size 900,600\n"
                       "set output 'ex_rubber_frf_%s.png'\nset datafile "
                       "separator ','\nset grid\nset xlabel 'Omega'\n"
                       "set ylabel '%s'\nplot ", c ? "U" : "Ta", yl[c]);
          for (k = 0; k < 4; k++)
            fprintf (gp, "%s'ex_rubber_frf.csv' index %d using 2:%s with "
                         "lines title columnhead(1)", k ? ", " : "", k,
                     what[c]);
          fprintf (gp, "\n");
        }
      fclose (gp);
      if (GNUPLOT_PATH[0] != '\0'
          && system ("'" GNUPLOT_PATH "' ex_rubber_frf.gp 2>/dev/null"))
        fprintf (stderr, "gnuplot failed\n");
    }
  return 0;
}
