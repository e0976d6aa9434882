/* examples/ex_friction1_validate.c -- dry-friction isolator 1 (Table 3-5,
 * Z/a = 0.035, xi = 0.015): harmonic balance (H = 1 describing function and
 * H = 7 hysteretic AFT) against hybrid stick/slip time integration swept up
 * and down in Omega (thesis Fig. 3-22; the jump down of Fig. 3-23 shows up
 * as the difference between the two sweeps).
 *
 * Writes ex_friction1_validate.csv (FRF blocks, then a block of time
 * integration points: sweep,Omega,Ta_time,Tr_time) and .gp/.png. */
#include "ex_friction.h"

int
main (void)
{
  const char *s1[3] = { "Zhat=0.035", "df=1", NULL };
  const char *s7[2] = { "Zhat=0.035", NULL };
  iso_model *m1, *m7;
  iso_frf_result *r;
  iso_frf *f;
  iso_frf_params fp = iso_frf_params_default ();
  FILE *csv;
  double *X, y[3], p[6], w;
  size_t n;
  int sweep, st;
  m1 = exf_model ("friction1", "table3-5", s1);
  m7 = exf_model ("friction1", "table3-5", s7);
  csv = fopen ("ex_friction1_validate.csv", "w");
  if (m1 == NULL || m7 == NULL || csv == NULL)
    return 1;
  r = exf_trace_from (csv, "HBM H=1", m1, 1, 0.01, 1.0,
                      cbrt (4 * 1e-4 * 0.035 / 3));
  iso_frf_result_free (r);
  r = exf_trace_from (csv, "HBM H=7", m7, 7, 0.01, 1.0,
                      cbrt (4 * 1e-4 * 0.035 / 3));
  iso_frf_result_free (r);
  /* time integration, each Omega starting from the previous state */
  fp.nh = 7;
  fp.omega_start = 0.02;
  fp.omega_end = 1.0;
  f = iso_frf_alloc (m7, &fp, &st);
  if (f == NULL)
    return 1;
  n = iso_frf_n (f);
  X = calloc (n, sizeof *X);
  memcpy (p, iso_model_p (m7), sizeof p);
  fprintf (csv, "# curve: time integration\ntime,Omega,Ta,phase_deg,Tr,"
           "sweep\n");
  y[0] = y[1] = y[2] = 0.0;
  printf ("sweep  Omega   T_a(time)  T_r(time)\n");
  for (sweep = 0; sweep < 2; sweep++)
    for (w = 0.05; w < 0.5; w += 0.01)
      {
        iso_output o;
        p[0] = sweep ? 0.54 - w : w;
        st = iso_model_integrate (m7, p, iso_frf_plan (f), y, X);
        if (st != CONT_OK && st != CONT_EMAXITER)
          {
            fprintf (stderr, "time integration failed at %g: %s\n", p[0],
                     cont_strerror (st));
            break;
          }
        iso_model_output (m7, iso_frf_plan (f), X, p, &o);
        fprintf (csv, "time,%.6f,%.8f,%.6f,%.8f,%s\n", p[0], o.A1,
                 o.phase_deg, o.Tr, sweep ? "down" : "up");
        printf ("%-5s %6.3f %10.5f %10.5f%s\n", sweep ? "down" : "up", p[0],
                o.A1, o.Tr, st == CONT_EMAXITER ? "  (not steady)" : "");
      }
  fclose (csv);
  {
    FILE *g = fopen ("ex_friction1_validate.gp", "w");
    if (g)
      {
        fprintf (g, "set terminal pngcairo size 900,600\n"
                 "set output 'ex_friction1_validate.png'\n"
                 "set datafile separator ','\nset key autotitle columnheader\n"
                 "set logscale y\nset xlabel 'Omega = omega/omega0 (1)'\n"
                 "set ylabel 'transmissibility Ta (1)'\nset key outside right\n"
                 "set title 'friction1, Z/a = 0.035: HBM vs time "
                 "integration'\nplot 'ex_friction1_validate.csv' index 0 "
                 "using 2:($7 != 0 ? $3 : NaN) with lines lc 1 title "
                 "columnhead(1), '' index 0 using 2:($7 == 0 ? $3 : NaN) "
                 "with lines lc 1 dt 2 title 'unstable (dashed)', "
                 "'' index 1 using 2:($7 != 0 ? $3 : NaN) with lines lc 2 "
                 "title columnhead(1), '' index 1 using 2:($7 == 0 ? $3 : "
                 "NaN) with lines lc 2 dt 2 notitle, '' index 2 using 2:3 "
                 "with points pt 6 title 'time integration'\n");
        fclose (g);
        if (GNUPLOT_PATH[0] && system ("'" GNUPLOT_PATH "' "
                                       "ex_friction1_validate.gp") != 0)
          fprintf (stderr, "gnuplot failed (CSV is complete)\n");
      }
  }
  free (X);
  iso_frf_free (f);
  iso_model_free (m1);
  iso_model_free (m7);
  printf ("wrote ex_friction1_validate.csv\n");
  return 0;
}
