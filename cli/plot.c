/* cli/plot.c -- gnuplot script beside the image, rendered if gnuplot is
 * installed (GNUPLOT_PATH from configure); script and image are written
 * to temporaries and renamed into place when complete. */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "out.h"

/* Writes the branch as chains of segments of one class (want = 1: both
 * ends stable or unknown; 0: at least one end unstable), blank lines
 * between chains, so the styles meet at the stability changes. */
static void
put_segments (FILE *fp, const iso_frf_result *r, int want)
{
  size_t i;
  int open = 0, any = 0;
  for (i = 1; i < r->npoints; i++)
    {
      int cls = (r->stable[i - 1] != 0) && (r->stable[i] != 0);
      if (r->segment && r->segment[i - 1] != r->segment[i])
        cls = -1; /* separate parts: no line between them */
      if (cls == want)
        {
          if (!open)
            fprintf (fp, "%.10g %.10g\n", r->omega[i - 1], r->A1[i - 1]);
          fprintf (fp, "%.10g %.10g\n", r->omega[i], r->A1[i]);
          open = 1;
          any = 1;
        }
      else if (open)
        {
          fprintf (fp, "\n");
          open = 0;
        }
    }
  if (!any)
    fprintf (fp, "NaN NaN\n");
}

int
cli_write_plot (const char *image, const cli_run_info *info,
                const iso_frf_result *r, int *rendered, char *err,
                size_t errlen)
{
  const char *dot = strrchr (image, '.');
  const iso_model_type *T = iso_model_type_of (info->model);
  char *script;
  size_t len = strlen (image), i;
  int svg, st;
  cli_atomic at;
  FILE *fp;

  *rendered = 0;
  if (dot == NULL || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0))
    {
      snprintf (err, errlen, "--plot: '%s' must end in .png or .svg", image);
      return -1;
    }
  svg = strcmp (dot, ".svg") == 0;
  script = malloc (len + 4);
  if (script == NULL)
    {
      snprintf (err, errlen, "out of memory");
      return -1;
    }
  memcpy (script, image, (size_t) (dot - image));
  strcpy (script + (dot - image), ".gp");
  fp = cli_open_atomic (script, &at, err, errlen);
  if (fp == NULL)
    {
      free (script);
      return -1;
    }
  fprintf (fp, "# gnuplot script written by isocont frf %s\n", T->name);
  fprintf (fp, "# stable branch solid, unstable dashed, folds and peak marked\n");
  if (svg)
    fprintf (fp, "set terminal svg size 900,600 dynamic enhanced font 'Sans,12'\n");
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 900,600 enhanced font 'Sans,11'\n"
                 "} else {\n  set terminal png size 900,600\n}\n");
  cli_gnuplot_output (fp, image);
  fprintf (fp, "set title '%s, H = %zu' noenhanced\n", T->name, info->par->nh);
  fprintf (fp, "set xlabel 'Omega'\nset ylabel '%s'\n",
           T->base_excited ? "T_a" : "|x_1|");
  fprintf (fp, "set grid\nset key top right\n");
  fprintf (fp, "$stable << EOD\n");
  put_segments (fp, r, 1);
  fprintf (fp, "EOD\n$unstable << EOD\n");
  put_segments (fp, r, 0);
  fprintf (fp, "EOD\n$folds << EOD\n");
  for (i = 0; i < r->nfolds; i++)
    fprintf (fp, "%.10g %.10g\n", r->folds[i].omega, r->folds[i].A1);
  if (!r->nfolds)
    fprintf (fp, "NaN NaN\n");
  fprintf (fp, "EOD\n$peak << EOD\n");
  if (r->has_peak)
    fprintf (fp, "%.10g %.10g\n", r->peak.omega, r->peak.A1);
  else
    fprintf (fp, "NaN NaN\n");
  fprintf (fp, "EOD\n");
  fprintf (fp,
           "plot $stable using 1:2 with lines lw 2 lc rgb '#1f60b4' title '%s', \\\n"
           "     $unstable using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title 'unstable', \\\n"
           "     $folds using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'folds', \\\n"
           "     $peak using 1:2 with points pt 6 ps 2.2 lw 2 lc rgb '#2ca02c' title 'peak'\n",
           (info->par->stability == ISO_FRF_STAB_NONE) ? "branch" : "stable");
  st = cli_plot_finish (&at, script, image, rendered, err, errlen);
  free (script);
  return st;
}
