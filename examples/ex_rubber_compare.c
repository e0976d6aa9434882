/* examples/ex_rubber_compare.c -- Figs. 5-2/5-3: absolute transmissibility
 * and phase of the four proposed isolators at one excitation level.
 *
 *   1  qzs       QZS spring + geometric damping (Table 3-1, xi_h = 0.05)
 *   2  friction1 QZS spring in series with a Coulomb slider (Table 3-5)
 *   3  friction2 HSLDS spring || Jenkins element (Table 3-6)
 *   4  rubber    geometrically/physically nonlinear elastomers (Table 4-1)
 *
 *   ex_rubber_compare [Zhat] [H]   (defaults 0.015, 1)
 *
 * The thesis does not state the common level; Z/a = 0.015 keeps the
 * rubber isolator inside its fitted range.  Omega is each model's own
 * normalised frequency (omega / sqrt(k_ref/m), doc/models.md).  Models that are
 * not registered are skipped.  Writes ex_rubber_compare.csv (blocks
 * label,Omega,Ta,phase_deg,stable) and ex_rubber_compare.gp. */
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

static const struct
{
  const char *label, *model, *preset, *extra;
  double w0, b1; /* start Omega, first-harmonic guess there */
} iso4[4] = {
  { "1 QZS + geometric damping", "qzs", "table3-1", "xi_h=0.05", 0.01, 0.0 },
  { "2 QZS + Coulomb slider", "friction1", "table3-5", NULL, 0.01, 0.0 },
  { "3 HSLDS + Jenkins", "friction2", "table3-6", NULL, 0.05, 0.0 },
  { "4 rubber", "rubber", "table4-1", NULL, 0.05, 0.0 },
};

int
main (int argc, char **argv)
{
  double zh = argc > 1 ? atof (argv[1]) : 0.015;
  size_t nh = argc > 2 ? (size_t) atoi (argv[2]) : 1, i;
  FILE *csv = fopen ("ex_rubber_compare.csv", "w"), *gp;
  int k, nb = 0, blk[4];
  if (!csv || !(zh > 0) || nh < 1)
    return 3;
  printf ("Figs. 5-2/5-3 at Z/a = %g, H = %zu\n", zh, nh);
  for (k = 0; k < 4; k++)
    {
      const iso_model_type *T = iso_model_lookup (iso4[k].model);
      iso_frf_params par = iso_frf_params_default ();
      iso_frf_result *r = NULL;
      iso_model *m;
      iso_frf *f;
      double *X0;
      char s[64];
      blk[k] = -1;
      if (!T)
        {
          printf ("%-28s (model '%s' not registered: skipped)\n",
                  iso4[k].label, iso4[k].model);
          continue;
        }
      m = iso_model_alloc (T);
      iso_model_preset (m, iso4[k].preset);
      if (iso4[k].extra)
        iso_model_set_str (m, iso4[k].extra);
      snprintf (s, sizeof s, "Zhat=%g", zh);
      iso_model_set_str (m, s);
      if (iso_model_build (m) != CONT_OK)
        {
          printf ("%-28s %s\n", iso4[k].label, iso_model_errmsg (m));
          iso_model_free (m);
          continue;
        }
      par.nh = nh;
      par.omega_start = iso4[k].w0;
      par.omega_end = 2.0;
      f = iso_frf_alloc (m, &par, NULL);
      X0 = f ? calloc (iso_frf_n (f), sizeof *X0) : NULL;
      if (X0 && strcmp (iso4[k].model, "qzs") == 0) /* X = 0: no stiffness */
        X0[hb_plan_index (iso_frf_plan (f), 1, HB_SIN, 0)]
            = cbrt (4.0 / 3.0 * iso4[k].w0 * iso4[k].w0 * zh);
      if (X0)
        iso_frf_trace (f, NULL, X0, NULL, NULL, &r);
      if (r && r->npoints > 0)
        {
          fprintf (csv, "# curve: %s\n%s,Omega,Ta,phase_deg,stable\n",
                   iso4[k].label, iso4[k].label);
          for (i = 0; i < r->npoints; i++)
            fprintf (csv, "%s,%.8f,%.8f,%.6f,%d\n", iso4[k].label,
                     r->omega[i], r->A1[i], r->phase_deg[i], r->stable[i]);
          fprintf (csv, "\n\n");
          blk[k] = nb++;
          printf ("%-28s peak T_a %8.4f at Omega %.4f%s\n", iso4[k].label,
                  r->peak.A1, r->peak.omega,
                  r->status ? " (trace stopped early)" : "");
        }
      else
        printf ("%-28s trace failed\n", iso4[k].label);
      iso_frf_result_free (r);
      free (X0);
      iso_frf_free (f);
      iso_model_free (m);
    }
  fclose (csv);
  if ((gp = fopen ("ex_rubber_compare.gp", "w")))
    {
      int c;
      for (c = 0; c < 2; c++)
        {
          int first = 1;
          fprintf (gp, "set terminal pngcairo noenhanced size 900,600\n"
                       "set output 'ex_rubber_compare_%s.png'\nset datafile "
                       "separator ','\nset grid\nset xlabel 'Omega'\n"
                       "set ylabel '%s'\n%splot ", c ? "phase" : "Ta",
                   c ? "phase [deg]" : "T_a", c ? "unset logscale y\n"
                                                : "set logscale y\n");
          for (k = 0; k < 4; k++)
            if (blk[k] >= 0)
              {
                fprintf (gp, "%s'ex_rubber_compare.csv' index %d using 2:%d "
                             "with lines title columnhead(1)",
                         first ? "" : ", ", blk[k], c ? 4 : 3);
                first = 0;
              }
          fprintf (gp, "\n");
        }
      fclose (gp);
      if (nb > 0 && GNUPLOT_PATH[0] != '\0'
          && system ("'" GNUPLOT_PATH "' ex_rubber_compare.gp 2>/dev/null"))
        fprintf (stderr, "gnuplot failed\n");
    }
  return nb == 4 ? 0 : 2;
}
