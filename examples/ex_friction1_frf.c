/* examples/ex_friction1_frf.c -- dry-friction isolator 1 (QZS spring in
 * series with a Coulomb slider, thesis §3.3, Table 3-5 with L0 = 0.16 m):
 * families of frequency responses.
 *
 *   ex_friction1_frf zhat [H]  Fig. 3-24: Z/a = 0.015 ... 0.045, Fs = 20 N,
 *                              and the QZS spring without slider (Fs huge)
 *   ex_friction1_frf fs [H]    Fig. 3-25: Fs = 5, 10, 20, 40 N, Z/a = 0.045
 *   ex_friction1_frf xi [H]    Figs. 3-27/3-28: xi = 0, 0.005, 0.015,
 *                              Z/a = 0.035 (absolute and relative T)
 *
 * H = 1 (default) uses the describing function; H > 1 the hysteretic AFT.
 * Writes ex_friction1_MODE.csv (+ .gp, .png); prints the peaks. */
#include "ex_friction.h"

#define W0 0.01 /* start Omega: quasi-static, T_a ~ 1 */

int
main (int argc, char **argv)
{
  const char *mode = argc > 1 ? argv[1] : "zhat";
  size_t nh = argc > 2 ? (size_t) atoi (argv[2]) : 1;
  const char *vals[5], *what, *fixed;
  char base[64], s1[96], s2[96];
  int nv = 0, i, ok = 0;
  FILE *csv;
  if (nh < 1)
    nh = 1;
  if (strcmp (mode, "zhat") == 0)
    {
      static const char *v[] = { "Zhat=0.015", "Zhat=0.025", "Zhat=0.035",
                                 "Zhat=0.045" };
      memcpy (vals, v, sizeof v), nv = 4, what = "Z/a", fixed = "Fs=20";
    }
  else if (strcmp (mode, "fs") == 0)
    {
      static const char *v[] = { "Fs=5", "Fs=10", "Fs=20", "Fs=40" };
      memcpy (vals, v, sizeof v), nv = 4, what = "Fs", fixed = "Zhat=0.045";
    }
  else if (strcmp (mode, "xi") == 0)
    {
      static const char *v[] = { "xi=0", "xi=0.005", "xi=0.015" };
      memcpy (vals, v, sizeof v), nv = 3, what = "xi", fixed = "Zhat=0.035";
    }
  else
    {
      fprintf (stderr, "usage: %s zhat|fs|xi [H]\n", argv[0]);
      return 2;
    }
  snprintf (base, sizeof base, "ex_friction1_%s", mode);
  snprintf (s1, sizeof s1, "%s.csv", base);
  csv = fopen (s1, "w");
  if (csv == NULL)
    return 1;
  printf ("friction1, Table 3-5, %s varied, H = %zu\n", what, nh);
  for (i = 0; i < nv; i++)
    {
      const char *sets[4];
      iso_model *m;
      iso_frf_result *r;
      sets[0] = fixed, sets[1] = vals[i];
      sets[2] = nh == 1 ? "df=1" : NULL, sets[3] = NULL;
      m = exf_model ("friction1", "table3-5", sets);
      if (m == NULL)
        continue;
      r = exf_trace_from (csv, vals[i], m, nh, W0, 3.0,
                          cbrt (4 * W0 * W0 * iso_model_p (m)[4] / 3));
      ok += r != NULL;
      iso_frf_result_free (r);
      iso_model_free (m);
    }
  if (strcmp (mode, "zhat") == 0)
    {
      /* the QZS spring alone: a slider that never slips */
      const char *sets[4] = { "Fs=1e6", "Zhat=0.045", NULL, NULL };
      iso_model *m;
      iso_frf_result *r;
      sets[2] = nh == 1 ? "df=1" : NULL;
      m = exf_model ("friction1", "table3-5", sets);
      r = m ? exf_trace_from (csv, "QZS Zhat=0.045", m, nh, W0, 3.0,
                               cbrt (4 * W0 * W0 * 0.045 / 3)) : NULL;
      ok += r != NULL;
      iso_frf_result_free (r);
      iso_model_free (m);
    }
  fclose (csv);
  snprintf (s2, sizeof s2, "friction1 (Table 3-5), %s varied", what);
  exf_plot (base, base, ok, 0, 3, "transmissibility Ta (1)", 1, s2);
  if (strcmp (mode, "xi") == 0)
    {
      /* same CSV, relative transmissibility (Fig. 3-28) */
      snprintf (s1, sizeof s1, "%s_Tr", base);
      exf_plot (base, s1, ok, 0, 5, "relative transmissibility Tr (1)", 1, s2);
    }
  printf ("wrote %s.csv\n", base);
  return ok ? 0 : 1;
}
