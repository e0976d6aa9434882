/* cli/plot.c -- the plot of "isocont frf --plot": a gnuplot script beside
 * the image, rendered if gnuplot is installed (GNUPLOT_PATH from
 * configure); script and image are written to temporaries and renamed
 * into place when complete.
 *
 * What a vibration engineer expects to read: the amplitude on a log axis
 * for base-excited models (transmissibility), the isolation frequency
 * Omega = sqrt(2) marked where T_a of a linear isolator falls to 1
 * (doc/models.md, "Conventions"), axis labels with units, the legend below
 * the plot so it never covers a curve and, with --plot-phase, the phase in
 * a second panel with the same margins, so the same Omega lines up. */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "nsys.h"
#include "out.h"
#include "branches.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Writes s into a gnuplot single-quoted enhanced-text string with its
 * underscores and other markup characters literal (names of the user's
 * system file, not markup). */
static void
put_literal (char *dst, size_t len, const char *s)
{
  size_t n = 0;
  for (; *s != '\0' && n + 3 < len; s++)
    {
      if (strchr ("_^{}@&~\\", *s) != NULL)
        dst[n++] = '\\';
      if (*s == '\'')
        dst[n++] = '\'';
      dst[n++] = *s;
    }
  dst[n] = '\0';
}

void
cli_frf_labels (const iso_model *m, char *xlabel, char *ylabel, size_t len)
{
  const iso_model_type *T = iso_model_type_of (m);
  const nsys *S = nsys_of_type (T);
  if (S != NULL)
    {
      char name[2 * NSYS_NAME_MAX + 4];
      put_literal (name, sizeof name, S->out_name);
      snprintf (xlabel, len, "excitation frequency ω (rad/s)");
      if (S->normalise_base)
        snprintf (ylabel, len, "|%s|/Z, first harmonic (1)", name);
      else
        snprintf (ylabel, len, "|%s|, first harmonic (m)", name);
      return;
    }
  snprintf (xlabel, len, "Ω = ω/ω_0 (1)");
  if (T->base_excited)
    snprintf (ylabel, len, "transmissibility T_a (1)");
  else
    snprintf (ylabel, len, "first-harmonic amplitude |x_1| (m)");
}

/* Writes the branch as chains of segments of one class (want = 1: both
 * ends stable or unknown; 0: at least one end unstable), blank lines
 * between chains, so the styles meet at the stability changes; y is A1
 * (phase 0) or the phase in degrees (1). */
static void
put_segments (FILE *fp, const iso_frf_result *r, int want, int phase)
{
  size_t i;
  int open = 0, any = 0;
  const double *y = phase ? r->phase_deg : r->A1;
  for (i = 1; i < r->npoints; i++)
    {
      int cls = (r->stable[i - 1] != 0) && (r->stable[i] != 0);
      if (r->segment && r->segment[i - 1] != r->segment[i])
        cls = -1; /* separate parts: no line between them */
      if (cls == want)
        {
          if (!open)
            fprintf (fp, "%.10g %.10g\n", r->omega[i - 1], y[i - 1]);
          fprintf (fp, "%.10g %.10g\n", r->omega[i], y[i]);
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

/* The inline data blocks of one panel (suffix 0: amplitude, 1: phase). */
static void
put_blocks (FILE *fp, const iso_frf_result *r, int phase)
{
  size_t i;
  fprintf (fp, "$stable%d << EOD\n", phase);
  put_segments (fp, r, 1, phase);
  fprintf (fp, "EOD\n$unstable%d << EOD\n", phase);
  put_segments (fp, r, 0, phase);
  fprintf (fp, "EOD\n$folds%d << EOD\n", phase);
  for (i = 0; i < r->nfolds; i++)
    fprintf (fp, "%.10g %.10g\n", r->folds[i].omega,
             phase ? NAN : r->folds[i].A1);
  if (!r->nfolds || phase)
    fprintf (fp, "NaN NaN\n");
  fprintf (fp, "EOD\n$peak%d << EOD\n", phase);
  if (r->has_peak && !phase)
    fprintf (fp, "%.10g %.10g\n", r->peak.omega, r->peak.A1);
  else
    fprintf (fp, "NaN NaN\n");
  fprintf (fp, "EOD\n");
}

/* ---- the branches of frf --switch (cli/branches.h), each in its own
 * colour: the Omega/N component of a period-N branch (A1 of a branch
 * through a branch point), stable solid, unstable dashed. ---- */
static const char *const branch_colour[] = { "#9467bd", "#ff7f0e", "#17becf",
                                             "#8c564b", "#e377c2" };

static void
put_branch_part (FILE *fp, const iso_branch *b, int want)
{
  size_t i;
  int open = 0, any = 0;
  const double *y = b->N > 1 ? b->A_sub : b->A1;
  for (i = 1; i < b->npoints; i++)
    {
      int cls = (b->stable[i - 1] != 0) && (b->stable[i] != 0);
      if (cls == want && y[i - 1] > 0.0 && y[i] > 0.0)
        {
          if (!open)
            fprintf (fp, "%.10g %.10g\n", b->omega[i - 1], y[i - 1]);
          fprintf (fp, "%.10g %.10g\n", b->omega[i], y[i]);
          open = any = 1;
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

static void
put_branch_blocks (FILE *fp, const cli_run_info *info)
{
  size_t i;
  for (i = 0; info->branches != NULL && i < info->branches->n; i++)
    {
      fprintf (fp, "$bstable%zu << EOD\n", i);
      put_branch_part (fp, info->branches->b[i], 1);
      fprintf (fp, "EOD\n$bunstable%zu << EOD\n", i);
      put_branch_part (fp, info->branches->b[i], 0);
      fprintf (fp, "EOD\n");
    }
}

/* The plot clauses of the branches (amplitude panel only). */
static void
put_branch_plot (FILE *fp, const cli_run_info *info, int phase)
{
  size_t i, nc = sizeof branch_colour / sizeof branch_colour[0];
  for (i = 0; !phase && info->branches != NULL && i < info->branches->n; i++)
    {
      const iso_branch *b = info->branches->b[i];
      char title[96];
      if (b->N > 1)
        snprintf (title, sizeof title, "%s: Ω/%zu component",
                  cli_branch_kind (b), b->N);
      else if (b->from_type == CONT_EV_NONE)
        snprintf (title, sizeof title, "T-periodic branch of an attractor at "
                  "Ω = %.4g", b->from_omega);
      else
        snprintf (title, sizeof title, "branch from the %s at Ω = %.4g",
                  cont_event_name ((cont_event) b->from_type), b->from_omega);
      fprintf (fp, ", \\\n     $bstable%zu using 1:2 with lines lw 2 lc rgb "
               "'%s' title '%s', \\\n     $bunstable%zu using 1:2 with lines "
               "lw 2 dt 2 lc rgb '%s' notitle", i, branch_colour[i % nc], title,
               i, branch_colour[i % nc]);
    }
}

/* The Omega range the branch covers. */
static void
omega_span (const iso_frf_result *r, double *lo, double *hi)
{
  size_t i;
  *lo = INFINITY;
  *hi = -INFINITY;
  for (i = 0; i < r->npoints; i++)
    {
      if (r->omega[i] < *lo)
        *lo = r->omega[i];
      if (r->omega[i] > *hi)
        *hi = r->omega[i];
    }
}

/* omega0 (rad/s) of a built-in model run with SI parameters (a setting
 * of an ISO_PHYSICAL parameter), from the model's omega0; NaN otherwise. */
static double
si_omega0 (const iso_model *m)
{
  const iso_model_type *T = iso_model_type_of (m);
  const char *const *names;
  const double *values;
  size_t n = iso_model_settings (m, &names, &values), i, k;
  int si = 0;
  double w0;
  if (T->omega0 == NULL || nsys_of_type (T) != NULL)
    return NAN;
  for (i = 0; i < n; i++)
    for (k = 0; k < T->nparams; k++)
      if (T->params[k].kind == ISO_PHYSICAL
          && strcmp (T->params[k].name, names[i]) == 0)
        si = 1;
  w0 = si ? T->omega0 (n, names, values) : NAN;
  return isfinite (w0) && w0 > 0 ? w0 : NAN;
}

/* A round tic step (1, 2 or 5 times a power of ten) giving about five
 * tics over span > 0. */
static double
tic_step (double span)
{
  double raw = span / 5.0, p = pow (10.0, floor (log10 (raw)));
  return raw / p < 1.5 ? p : raw / p < 3.5 ? 2.0 * p : raw / p < 7.5 ? 5.0 * p
                                                                   : 10.0 * p;
}

/* The axes and markers: log amplitude with the isolation frequency of a
 * base-excited built-in model, the second (top) axis in Hz for a system
 * file, aligned margins for the two panels. */
static void
put_axes (FILE *fp, const cli_run_info *info, const iso_frf_result *r,
          int panels, const cli_plot_extra *ex)
{
  const iso_model_type *T = iso_model_type_of (info->model);
  int sysfile = nsys_of_type (T) != NULL;
  char xl[256], yl[256];
  double lo, hi, w0 = si_omega0 (info->model);
  cli_frf_labels (info->model, xl, yl, sizeof xl);
  omega_span (r, &lo, &hi);
  if (ex != NULL && ex->xname != NULL)
    {
      /* the x axis is a model parameter (isocont cont): no frequency
       * markers or second axis */
      snprintf (xl, sizeof xl, "%s", ex->xname);
      w0 = NAN;
      sysfile = 0;
      lo = hi = 0;
    }
  fprintf (fp, "set grid xtics ytics\nset mxtics\n");
  /* fixed margins: both panels share the same plot width */
  fprintf (fp, "set lmargin at screen 0.11\nset rmargin at screen 0.96\n");
  if (T->base_excited || nsys_of_type (T) != NULL)
    fprintf (fp, "set logscale y\nset format y '%%g'\n");
  if (T->base_excited && !sysfile && lo < sqrt (2.0) && hi > sqrt (2.0))
    fprintf (fp, "set arrow 1 from first sqrt(2), graph 0 to first sqrt(2), "
                 "graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'\n"
                 "set label 1 ' Ω = √2: T_a = 1 (isolation begins)' at first "
                 "sqrt(2), graph 0.93 left textcolor rgb '#555555'\n");
  if (sysfile && hi > lo)
    fprintf (fp, "set link x2 via x/(2*pi) inverse x*(2*pi)\n"
                 "set x2tics %.6g\nset format x2 '%%g'\n"
                 "set x2label 'frequency f = ω/2π (Hz)'\n",
             tic_step ((hi - lo) / (2.0 * M_PI)));
  else if (isfinite (w0) && hi > lo)
    /* SI parameters: the physical frequency f = Omega omega0 / (2 pi) */
    fprintf (fp, "set link x2 via x*%.10g inverse x/%.10g\n"
                 "set x2tics %.6g\nset format x2 '%%g'\n"
                 "set x2label 'frequency f = Ω ω_0/2π (Hz), ω_0 = %.4g rad/s'\n",
             w0 / (2.0 * M_PI), w0 / (2.0 * M_PI),
             tic_step ((hi - lo) * w0 / (2.0 * M_PI)), w0);
  fprintf (fp, "set ylabel '%s'\n", yl);
  if (panels == 1 && ex != NULL && ex->xname != NULL)
    fprintf (fp, "set xlabel '%s' noenhanced\n", xl);
  else if (panels == 1)
    fprintf (fp, "set xlabel '%s'\n", xl);
  else
    fprintf (fp, "set xlabel ''\nset format x ''\n");
  /* the legend in its own row outside the plot, never over a curve:
   * below a single panel, between the title and the top panel of two */
  if (panels == 1)
    fprintf (fp, "set key outside below horizontal\nset bmargin 5\n");
  else
    fprintf (fp, "set key at screen 0.535, 0.915 center center horizontal\n");
}

/* The plot commands of panel 'phase' (0 amplitude, 1 phase). */
static void
put_plot (FILE *fp, const cli_run_info *info, int phase,
          const cli_plot_extra *ex)
{
  int over = ex != NULL && ex->nover > 0 && !phase;
  fprintf (fp,
           "plot $stable%d using 1:2 with lines lw 2 lc rgb '#1f60b4' title '%s', \\\n"
           "     $unstable%d using 1:2 with lines lw 2 dt 2 lc rgb '#d62728' title 'unstable', \\\n"
           "     $folds%d using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'folds', \\\n"
           "     $peak%d using 1:2 with points pt 6 ps 2.2 lw 2 lc rgb '#2ca02c' title 'peak'",
           phase, (info->par->stability == ISO_FRF_STAB_NONE) ? "branch" : "stable",
           phase, phase, phase);
  put_branch_plot (fp, info, phase);
  if (over)
    fprintf (fp, ", \\\n     $overlay using 1:2 with lines lw 2 dt 4 lc rgb "
                 "'#9467bd' title '%s'",
             ex->over_title ? ex->over_title : "overlay");
  fprintf (fp, "\n");
}

/* The overlaid curve (cli_plot_extra), NaN y values break it. */
static void
put_overlay (FILE *fp, const cli_plot_extra *ex)
{
  size_t i;
  if (ex == NULL || ex->nover == 0)
    return;
  fprintf (fp, "$overlay << EOD\n");
  for (i = 0; i < ex->nover; i++)
    if (isfinite (ex->over_x[i]) && isfinite (ex->over_y[i]))
      fprintf (fp, "%.10g %.10g\n", ex->over_x[i], ex->over_y[i]);
    else
      fprintf (fp, "\n");
  fprintf (fp, "EOD\n");
}

/* The whole script after the terminal and output. */
static void
put_script (FILE *fp, const cli_run_info *info, const iso_frf_result *r,
            const cli_plot_extra *ex)
{
  const iso_model_type *T = iso_model_type_of (info->model);
  int panels = info->plot_phase ? 2 : 1;
  char xl[256], yl[256];
  put_blocks (fp, r, 0);
  put_branch_blocks (fp, info);
  if (panels == 2)
    put_blocks (fp, r, 1);
  put_overlay (fp, ex);
  cli_frf_labels (info->model, xl, yl, sizeof xl);
  if (ex != NULL && ex->xname != NULL)
    snprintf (xl, sizeof xl, "%s", ex->xname);
  if (panels == 1)
    {
      fprintf (fp, "set title '%s, H = %zu%s' noenhanced\n", T->name,
               info->par->nh, ex && ex->title_extra ? ex->title_extra : "");
      put_axes (fp, info, r, 1, ex);
      if (info->branches != NULL && info->branches->n > 0)
        fprintf (fp, "set bmargin %zu\n", 6 + info->branches->n);
      put_plot (fp, info, 0, ex);
      return;
    }
  fprintf (fp, "set multiplot title '%s, H = %zu' noenhanced\n", T->name,
           info->par->nh);
  {
    /* a top (Hz) axis takes room between the legend and the panel */
    int x2 = nsys_of_type (T) != NULL || isfinite (si_omega0 (info->model));
    fprintf (fp, "set size 1, 0.62\nset origin 0, 0.38\n"
                 "set tmargin at screen %.2f\nset bmargin at screen 0.45\n",
             x2 ? 0.80 : 0.88);
    put_axes (fp, info, r, 2, ex);
    if (x2)
      fprintf (fp, "set key at screen 0.535, 0.935 center center "
                   "horizontal\n");
  }
  put_plot (fp, info, 0, ex);
  fprintf (fp, "unset arrow\nunset label\nunset logscale y\n"
               "unset x2tics\nunset x2label\nset xtics mirror\n"
               "set format y '%%g'\nset format x '%%g'\n"
               "set tmargin at screen 0.40\nset bmargin at screen 0.10\n"
               "set ylabel 'phase (deg)'\nset xlabel '%s'\nset key off\n",
           xl);
  put_plot (fp, info, 1, ex);
  fprintf (fp, "unset multiplot\n");
}

int
cli_write_plot (const char *image, const cli_run_info *info,
                const iso_frf_result *r, int *rendered, char *err,
                size_t errlen)
{
  return cli_write_plot_ex (image, info, r, NULL, rendered, err, errlen);
}

int
cli_write_plot_ex (const char *image, const cli_run_info *info,
                   const iso_frf_result *r, const cli_plot_extra *ex,
                   int *rendered, char *err, size_t errlen)
{
  const char *dot = strrchr (image, '.');
  const iso_model_type *T = iso_model_type_of (info->model);
  char *script;
  size_t len = strlen (image);
  int svg, st, height = info->plot_phase ? 800 : 600;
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
  fprintf (fp, "# gnuplot script written by isocont %s %s\n",
           ex && ex->cmd ? ex->cmd : "frf", T->name);
  fprintf (fp, "# stable branch solid, unstable dashed, folds and peak marked\n");
  fprintf (fp, "set encoding utf8\n");
  if (svg)
    fprintf (fp, "set terminal svg size 900,%d dynamic enhanced font 'Sans,12'\n",
             height);
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 900,%d enhanced font 'Sans,11'\n"
                 "} else {\n  set terminal png size 900,%d\n}\n",
             height, height);
  cli_gnuplot_output (fp, image);
  put_script (fp, info, r, ex);
  st = cli_plot_finish (&at, script, image, rendered, err, errlen);
  free (script);
  return st;
}
