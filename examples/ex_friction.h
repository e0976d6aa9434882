/* examples/ex_friction.h -- helpers shared by the dry-friction examples
 * (ex_friction_*.c): trace one FRF into a CSV block, write and run a gnuplot
 * script.  Header-only, examples only (not installed).
 *
 * CSV layout: one block per curve, blocks separated by two blank lines (a
 * gnuplot "index"), each headed by "# curve: LABEL" and the column line
 * LABEL,Omega,Ta,phase_deg,Tr,xmax,stable (the first column repeats the
 * label on every row, so blocks can also be concatenated). */
#ifndef EX_FRICTION_H
#define EX_FRICTION_H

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

#if defined(__GNUC__)
#define EXF_UNUSED __attribute__ ((unused))
#else
#define EXF_UNUSED
#endif

/* Builds model 'name' from a preset and up to 4 settings (NULL-terminated
 * list).  Returns NULL (message on stderr) on error. */
EXF_UNUSED static iso_model *
exf_model (const char *name, const char *preset, const char *const sets[])
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  size_t i;
  if (m == NULL)
    return NULL;
  if (preset && iso_model_preset (m, preset) != CONT_OK)
    goto fail;
  for (i = 0; sets && sets[i]; i++)
    if (iso_model_set_str (m, sets[i]) != CONT_OK)
      goto fail;
  if (iso_model_build (m) != CONT_OK)
    goto fail;
  if (iso_model_warning (m)[0])
    fprintf (stderr, "warning: %s\n", iso_model_warning (m));
  return m;
fail:
  fprintf (stderr, "%s: %s\n", name, iso_model_errmsg (m));
  iso_model_free (m);
  return NULL;
}

/* Traces the FRF of m over [w0, w1] with H harmonics (Hill stability) and
 * appends it to csv as one block labelled 'label'.  b1 > 0: start Newton
 * from u = b1 sin(theta) (e.g. the quasi-static QZS amplitude
 * (4 w0^2 Zhat / 3)^(1/3), where X = 0 is singular).  Returns the result
 * (caller frees) or NULL. */
EXF_UNUSED static iso_frf_result *
exf_trace_from (FILE *csv, const char *label, const iso_model *m, size_t nh,
                double w0, double w1, double b1)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  double *X0;
  size_t i;
  int st;
  fp.nh = nh;
  fp.omega_start = w0;
  fp.omega_end = w1;
  fp.cont.ds_max = 0.03; /* smooth curves for plotting */
  f = iso_frf_alloc (m, &fp, &st);
  X0 = f ? calloc (iso_frf_n (f), sizeof *X0) : NULL;
  if (X0)
    {
      X0[hb_plan_index (iso_frf_plan (f), 1, HB_SIN, 0)] = b1;
      st = iso_frf_trace (f, NULL, X0, NULL, NULL, &r);
    }
  free (X0);
  iso_frf_free (f);
  if (r == NULL)
    {
      fprintf (stderr, "%s: trace failed (%s)\n", label, cont_strerror (st));
      return NULL;
    }
  if (st != CONT_OK)
    fprintf (stderr, "%s: trace stopped at Omega %.4f: %s\n", label,
             r->npoints ? r->omega[r->npoints - 1] : w0, r->message);
  fprintf (csv, "# curve: %s\n%s,Omega,Ta,phase_deg,Tr,xmax,stable\n",
           label, label);
  for (i = 0; i < r->npoints; i++)
    fprintf (csv, "%s,%.8f,%.8f,%.6f,%.8f,%.8f,%d\n", label, r->omega[i],
             r->A1[i], r->phase_deg[i], r->Tr[i], r->xmax[i], r->stable[i]);
  fprintf (csv, "\n\n");
  if (r->has_peak)
    printf ("%-24s peak T_a %.5f at Omega %.5f (%s), %zu folds\n", label,
            r->peak.A1, r->peak.omega, r->peak_exact ? "located" : "grid",
            r->nfolds);
  return r;
}

/* Writes OUT.gp plotting column ycol (3 = Ta, 4 = phase, 5 = Tr) of the
 * ncurves blocks of BASE.csv against Omega (log y if logy), plus block
 * ncurves as points if 'points' (time integration), and runs gnuplot on it
 * when configure found one (OUT.png). */
EXF_UNUSED static void
exf_plot (const char *base, const char *out, int ncurves, int points,
          int ycol, const char *ylabel, int logy, const char *title)
{
  char fn[512];
  FILE *g;
  int i;
  snprintf (fn, sizeof fn, "%s.gp", out);
  g = fopen (fn, "w");
  if (g == NULL)
    return;
  fprintf (g, "set terminal pngcairo size 900,600\nset output '%s.png'\n"
           "set datafile separator ','\nset key autotitle columnheader\n"
           "set title '%s'\nset xlabel 'Omega = omega/omega0 (1)'\n"
           "set ylabel '%s'\n%sset key outside right\n"
           "set grid\nplot ", out, title, ylabel,
           logy ? "set logscale y\n" : "");
  /* stable (and not computed, column 7) parts solid, unstable dashed */
  for (i = 0; i < ncurves; i++)
    fprintf (g, "%s'%s.csv' index %d using 2:($7 != 0 ? $%d : NaN) with "
             "lines lc %d title columnhead(1), \\\n     '' index %d using "
             "2:($7 == 0 ? $%d : NaN) with lines lc %d dt 2 notitle",
             i ? ", \\\n     " : "", base, i, ycol, i + 1, i, ycol, i + 1);
  if (points)
    fprintf (g, ", \\\n     '%s.csv' index %d using 2:%d with points pt 6 "
             "title columnhead(1)", base, ncurves, ycol);
  fprintf (g, "\n");
  fclose (g);
  if (GNUPLOT_PATH[0] != '\0')
    {
      char cmd[1100];
      snprintf (cmd, sizeof cmd, "'%s' '%s' 2>/dev/null", GNUPLOT_PATH, fn);
      if (system (cmd) != 0)
        fprintf (stderr, "gnuplot failed on %s (CSV is complete)\n", fn);
    }
}

/* exf_trace_from with X = 0 as the start guess. */
EXF_UNUSED static iso_frf_result *
exf_trace (FILE *csv, const char *label, const iso_model *m, size_t nh,
           double w0, double w1)
{
  return exf_trace_from (csv, label, m, nh, w0, w1, 0.0);
}

#endif /* EX_FRICTION_H */
