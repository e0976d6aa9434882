/* examples/ex_friction2_frf.c -- dry-friction isolator 2 (HSLDS spring in
 * parallel with a Jenkins element, thesis §3.4, Table 3-6 with L0 = 0.15 m).
 *
 *   ex_friction2_frf fs [H]    Figs. 3-32/3-33: T_a and phase for Fs = 5,
 *                              10, 15, 20 N at Z/a = 0.045, with hybrid
 *                              time-integration points (Fs = 10 N)
 *   ex_friction2_frf zhat [H]  Fig. 3-35: Z/a = 0.015 ... 0.06 at Fs = 10 N
 *                              and the linear isolator (xi = 0.02)
 *
 * H = 1 (default): closed-form describing functions; H > 1: hysteretic AFT.
 * Writes ex_friction2_MODE.csv (+ .gp, .png). */
#include "ex_friction.h"

int
main (int argc, char **argv)
{
  const char *mode = argc > 1 ? argv[1] : "fs";
  size_t nh = argc > 2 ? (size_t) atoi (argv[2]) : 1;
  static const char *vfs[] = { "Fs=5", "Fs=10", "Fs=15", "Fs=20" };
  static const char *vz[] = { "Zhat=0.015", "Zhat=0.03", "Zhat=0.045",
                              "Zhat=0.06" };
  const char **vals, *fixed;
  char base[64], fn[80];
  int i, ok = 0, isfs = strcmp (mode, "zhat") != 0;
  FILE *csv;
  if (nh < 1)
    nh = 1;
  vals = isfs ? vfs : vz;
  fixed = isfs ? "Zhat=0.045" : "Fs=10";
  snprintf (base, sizeof base, "ex_friction2_%s", isfs ? "fs" : "zhat");
  snprintf (fn, sizeof fn, "%s.csv", base);
  csv = fopen (fn, "w");
  if (csv == NULL)
    return 1;
  printf ("friction2, Table 3-6, %s varied, H = %zu\n", isfs ? "Fs" : "Z/a",
          nh);
  for (i = 0; i < 4; i++)
    {
      const char *sets[4];
      iso_model *m;
      iso_frf_result *r;
      sets[0] = fixed, sets[1] = vals[i];
      sets[2] = nh == 1 ? "df=1" : NULL, sets[3] = NULL;
      m = exf_model ("friction2", "table3-6", sets);
      if (m == NULL)
        continue;
      r = exf_trace (csv, vals[i], m, nh, 0.1, 1.5);
      ok += r != NULL;
      iso_frf_result_free (r);
      iso_model_free (m);
    }
  if (!isfs)
    {
      const char *sets[3] = { "xi=0.02", "Zhat=0.045", NULL };
      iso_model *m = exf_model ("linear", NULL, sets);
      iso_frf_result *r = m ? exf_trace (csv, "linear", m, 1, 0.1, 1.5) : NULL;
      ok += r != NULL;
      iso_frf_result_free (r);
      iso_model_free (m);
    }
  else
    {
      /* hybrid time integration at Fs = 10 N, H = 7 plan for the harmonics */
      const char *sets[3] = { "Zhat=0.045", "Fs=10", NULL };
      iso_model *m = exf_model ("friction2", "table3-6", sets);
      iso_frf_params fp = iso_frf_params_default ();
      iso_frf *f;
      double p[7], y[3] = { 0, 0, 0 }, *X, w;
      int st;
      fp.omega_start = 0.1;
      fp.omega_end = 1.5;
      f = m ? iso_frf_alloc (m, &fp, &st) : NULL;
      X = f ? calloc (iso_frf_n (f), sizeof *X) : NULL;
      if (X)
        {
          memcpy (p, iso_model_p (m), sizeof p);
          fprintf (csv, "# curve: time integration Fs=10\ntime Fs=10,Omega,"
                   "Ta,phase_deg\n");
          for (w = 0.2; w < 0.801; w += 0.025)
            {
              iso_output o;
              p[0] = w;
              st = iso_model_integrate (m, p, iso_frf_plan (f), y, X);
              if (st != CONT_OK && st != CONT_EMAXITER)
                break;
              iso_model_output (m, iso_frf_plan (f), X, p, &o);
              fprintf (csv, "time Fs=10,%.4f,%.8f,%.6f\n", w, o.A1,
                       o.phase_deg);
            }
        }
      free (X);
      iso_frf_free (f);
      iso_model_free (m);
    }
  fclose (csv);
  exf_plot (base, base, ok, isfs, 3, "transmissibility Ta (1)", 1,
            isfs ? "friction2 (Table 3-6), Fs varied, Z/a = 0.045"
                 : "friction2 (Table 3-6), Z/a varied, Fs = 10 N");
  if (isfs)
    {
      snprintf (fn, sizeof fn, "%s_phase", base);
      exf_plot (base, fn, ok, 1, 4, "phase of Ta (deg)", 0,
                "friction2 (Table 3-6): phase, Fs varied (Fig. 3-33)");
    }
  printf ("wrote %s.csv\n", base);
  return ok ? 0 : 1;
}
