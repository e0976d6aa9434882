/* cli/cmd_plot.c -- "isocont plot": several FRF CSV files overlaid in one
 * figure, T_a (log scale) above and the phase below, stable parts solid,
 * unstable parts dashed, folds and peaks marked.
 *
 * Part of isocont.  The input is the CSV of "isocont frf --csv" (cli/out_csv.c):
 * header Omega,A1,phase_deg,xmax,stable,event[,coefficients...]; columns are
 * found by name, so extra columns are ignored.  The data go inline into a
 * gnuplot script FILE.gp written beside the image; the image is rendered
 * when gnuplot (GNUPLOT_PATH) is installed, otherwise the command says so
 * and the script is kept for later. */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "args.h"
#include "cli.h"
#include "out.h"
#include "iso.h"

#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

extern char **environ;

/* One FRF read from a CSV file. */
typedef struct
{
  size_t n, cap;
  double *omega, *A1, *phase;
  int *stable;   /* 1, 0, -1 (not computed) */
  char (*event)[8];
} plot_curve;

static const char *const palette[] = { "#1f60b4", "#d62728", "#2ca02c",
                                       "#9467bd", "#ff7f0e", "#17becf",
                                       "#8c564b", "#e377c2" };

static void
plot_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont plot A.csv [B.csv ...] --out FILE.png|FILE.svg|FILE.pdf\n"
"                    [--label TEXT]... [options]\n"
"\n"
"Overlays frequency responses written by 'isocont frf --csv' (or any CSV\n"
"with the columns Omega,A1,phase_deg,stable,event) in one figure of two\n"
"panels with the same margins: A1 (T_a for base-excited models) on a log\n"
"scale above, the phase in degrees below, the legend above them.  Stable parts are solid, unstable parts (stable = 0)\n"
"dashed in the same colour; folds are marked by filled circles and located\n"
"peaks by open circles (from the event column).  The gnuplot script\n"
"FILE.gp, with the data inline, is written beside the image and rendered\n"
"when gnuplot is installed; without gnuplot only the script is written.\n"
"\n"
"  --out FILE          image to write (.png, .svg or .pdf; required)\n"
"  --label TEXT        legend of the next input file, in order (repeatable;\n"
"                      default: the file name)\n"
"  --title TEXT        figure title\n"
"  --ylabel TEXT       label of the amplitude axis, gnuplot enhanced text\n"
"                      (default 'transmissibility T_a (1)'; T_a sets a as a\n"
"                      subscript)\n"
"  --xlabel TEXT       label of the frequency axis (default\n"
"                      'Ω = ω/ω_0 (1)', the dimensionless Omega)\n"
"  --xrange W0:W1      Omega range of both panels (default: the data)\n"
"  --linear            linear amplitude axis instead of log scale\n"
"  --help              this text\n"
"\n"
"Example: isocont frf qzs --set Zhat=0.03 --csv a.csv; isocont frf qzs\n"
"  --set Zhat=0.04 --csv b.csv; isocont plot a.csv b.csv --label 'Z/a 0.03'\n"
"  --label 'Z/a 0.04' --out cmp.png\n"
"Exit status: 0 ok (also when gnuplot is absent), 1 bad input, 3 I/O error.\n");
}

static void
curve_free (plot_curve *c)
{
  free (c->omega);
  free (c->A1);
  free (c->phase);
  free (c->stable);
  free (c->event);
  memset (c, 0, sizeof *c);
}

static int
curve_push (plot_curve *c, double w, double a, double ph, int st,
            const char *ev)
{
  if (c->n == c->cap)
    {
      size_t cap = c->cap ? 2 * c->cap : 256;
      double *w1 = realloc (c->omega, cap * sizeof *w1);
      double *a1, *p1;
      int *s1;
      char (*e1)[8];
      if (w1 == NULL)
        return -1;
      c->omega = w1;
      if ((a1 = realloc (c->A1, cap * sizeof *a1)) == NULL)
        return -1;
      c->A1 = a1;
      if ((p1 = realloc (c->phase, cap * sizeof *p1)) == NULL)
        return -1;
      c->phase = p1;
      if ((s1 = realloc (c->stable, cap * sizeof *s1)) == NULL)
        return -1;
      c->stable = s1;
      if ((e1 = realloc (c->event, cap * sizeof *e1)) == NULL)
        return -1;
      c->event = e1;
      c->cap = cap;
    }
  c->omega[c->n] = w;
  c->A1[c->n] = a;
  c->phase[c->n] = ph;
  c->stable[c->n] = st;
  snprintf (c->event[c->n], sizeof c->event[0], "%s", ev);
  c->n++;
  return 0;
}

/* Splits line (modified in place) at commas into at most nmax fields. */
static size_t
split_fields (char *line, char **f, size_t nmax)
{
  size_t n = 0;
  char *p = line;
  size_t len = strlen (line);
  while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
    line[--len] = '\0';
  while (n < nmax)
    {
      char *c = strchr (p, ',');
      f[n++] = p;
      if (c == NULL)
        break;
      *c = '\0';
      p = c + 1;
    }
  return n;
}

static int
parse_num (const char *s, double *v)
{
  char *end;
  errno = 0;
  *v = strtod (s, &end);
  return (end == s || *end != '\0') ? -1 : 0;
}

#define PLOT_MAXF 512

/* Reads one CSV; returns 0 or 1 (unreadable or bad content, message
 * printed). */
static int
curve_read (const char *path, plot_curve *c)
{
  char *line = NULL, *f[PLOT_MAXF], *text = NULL, msg[512];
  FILE *fp = iso_input_open (path, 0, &text, msg, sizeof msg);
  size_t cap = 0, nf, lineno = 0, k;
  long iw = -1, ia = -1, ip = -1, is = -1, ie = -1;
  int ret = 0;
  if (fp == NULL)
    {
      fprintf (stderr, "isocont plot: %s\n", msg);
      return 1;
    }
  if (getline (&line, &cap, fp) < 0)
    {
      fprintf (stderr, "isocont plot: '%s' is empty\n", path);
      ret = 1;
      goto done;
    }
  lineno = 1;
  nf = split_fields (line, f, PLOT_MAXF);
  for (k = 0; k < nf; k++)
    {
      if (strcmp (f[k], "Omega") == 0)
        iw = (long) k;
      else if (strcmp (f[k], "A1") == 0)
        ia = (long) k;
      else if (strcmp (f[k], "phase_deg") == 0)
        ip = (long) k;
      else if (strcmp (f[k], "stable") == 0)
        is = (long) k;
      else if (strcmp (f[k], "event") == 0)
        ie = (long) k;
    }
  if (iw < 0 || ia < 0)
    {
      fprintf (stderr, "isocont plot: '%s': header lacks the columns Omega "
               "and A1 (write it with isocont frf --csv)\n", path);
      ret = 1;
      goto done;
    }
  while (getline (&line, &cap, fp) >= 0)
    {
      double w, a, ph = NAN, sv = 1;
      lineno++;
      if (line[0] == '\n' || line[0] == '\0' || line[0] == '#')
        continue;
      nf = split_fields (line, f, PLOT_MAXF);
      if ((long) nf <= iw || (long) nf <= ia || parse_num (f[iw], &w) != 0
          || parse_num (f[ia], &a) != 0
          || (ip >= 0 && ((long) nf <= ip || parse_num (f[ip], &ph) != 0))
          || (is >= 0 && ((long) nf <= is || parse_num (f[is], &sv) != 0)))
        {
          fprintf (stderr, "isocont plot: '%s' line %zu: expected numbers in "
                   "Omega, A1, phase_deg, stable\n", path, lineno);
          ret = 1;
          goto done;
        }
      if (curve_push (c, w, a, ph, (int) sv,
                      (ie >= 0 && (long) nf > ie) ? f[ie] : "")
          != 0)
        {
          fprintf (stderr, "isocont plot: out of memory\n");
          ret = 1;
          goto done;
        }
    }
  if (ferror (fp))
    {
      fprintf (stderr, "isocont plot: error reading '%s'\n", path);
      ret = 3;
    }
  else if (c->n == 0)
    {
      fprintf (stderr, "isocont plot: '%s' has no data rows\n", path);
      ret = 1;
    }
done:
  free (line);
  fclose (fp);
  free (text);
  return ret;
}

static void
put_quoted (FILE *fp, const char *s)
{
  fputc ('\'', fp);
  for (; *s; s++)
    {
      if (*s == '\'')
        fputc ('\'', fp);
      if (*s != '\n')
        fputc (*s, fp);
    }
  fputc ('\'', fp);
}

static double
yval (const plot_curve *c, size_t i, int phase, int logy)
{
  double v = phase ? c->phase[i] : c->A1[i];
  if (!phase && logy && !(v > 0))
    return NAN;
  return v;
}

/* Chains of segments of one class (want = 1: both ends stable or not
 * computed; 0: an end unstable), blank lines between chains. */
static void
put_segments (FILE *fp, const plot_curve *c, int want, int phase, int logy)
{
  size_t i;
  int open = 0, any = 0;
  for (i = 1; i < c->n; i++)
    {
      int cls = (c->stable[i - 1] != 0) && (c->stable[i] != 0);
      if (cls == want)
        {
          if (!open)
            fprintf (fp, "%.10g %.10g\n", c->omega[i - 1],
                     yval (c, i - 1, phase, logy));
          fprintf (fp, "%.10g %.10g\n", c->omega[i], yval (c, i, phase, logy));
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
put_events (FILE *fp, const plot_curve *c, const char *ev, int phase,
            int logy)
{
  size_t i;
  int any = 0;
  for (i = 0; i < c->n; i++)
    if (strcmp (c->event[i], ev) == 0)
      {
        fprintf (fp, "%.10g %.10g\n", c->omega[i], yval (c, i, phase, logy));
        any = 1;
      }
  if (!any)
    fprintf (fp, "NaN NaN\n");
}

static const char *
base_name (const char *p)
{
  const char *s = strrchr (p, '/');
  return s ? s + 1 : p;
}

/* Writes the script; returns 0 or 3. */
static int
write_script (const char *script, const char *image, const char *kind,
              plot_curve *cv, const char *const *label, size_t ncv,
              const char *title, const char *xlabel, const char *ylabel,
              int logy, const double *xr)
{
  cli_atomic a;
  char err[512];
  FILE *fp = cli_open_atomic (script, &a, err, sizeof err);
  size_t k;
  int panel;
  if (fp == NULL)
    {
      fprintf (stderr, "isocont plot: %s\n", err);
      return 3;
    }
  fprintf (fp, "# gnuplot script written by isocont plot (%zu curves)\n", ncv);
  fprintf (fp, "set encoding utf8\n");
  fprintf (fp, "# top: amplitude, bottom: phase; stable solid, unstable "
               "dashed, folds filled, peaks open circles\n");
  if (strcmp (kind, "svg") == 0)
    fprintf (fp, "set terminal svg size 900,800 dynamic enhanced "
                 "font 'Sans,12'\n");
  else if (strcmp (kind, "pdf") == 0)
    fprintf (fp, "set terminal pdfcairo size 7in,6.2in enhanced "
                 "font 'Sans,10'\n");
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 900,800 enhanced "
                 "font 'Sans,11'\n"
                 "} else {\n  set terminal png size 900,800\n}\n");
  cli_gnuplot_output (fp, image);
  for (k = 0; k < ncv; k++)
    for (panel = 0; panel < 2; panel++)
      {
        fprintf (fp, "$s%zu_%d << EOD\n", k, panel);
        put_segments (fp, &cv[k], 1, panel, logy);
        fprintf (fp, "EOD\n$u%zu_%d << EOD\n", k, panel);
        put_segments (fp, &cv[k], 0, panel, logy);
        fprintf (fp, "EOD\n$f%zu_%d << EOD\n", k, panel);
        put_events (fp, &cv[k], "fold", panel, logy);
        fprintf (fp, "EOD\n$p%zu_%d << EOD\n", k, panel);
        put_events (fp, &cv[k], "peak", panel, logy);
        fprintf (fp, "EOD\n");
      }
  /* both panels at fixed screen margins, so the plot areas have the
   * same width and one Omega is at the same place in both; the legend
   * in a band of its own above the top panel, never over a curve */
  fprintf (fp, "set multiplot");
  if (title != NULL)
    {
      fprintf (fp, " title ");
      put_quoted (fp, title);
      fprintf (fp, " noenhanced");
    }
  fprintf (fp, "\nset grid\nset mxtics\n"
               "set lmargin at screen 0.11\nset rmargin at screen 0.96\n"
               "set key at screen 0.535, 0.905 center center horizontal "
               "noenhanced\n");
  if (xr != NULL)
    fprintf (fp, "set xrange [%.10g:%.10g]\n", xr[0], xr[1]);
  for (panel = 0; panel < 2; panel++)
    {
      if (panel == 0)
        {
          fprintf (fp, "set tmargin at screen 0.86\nset bmargin at screen "
                       "0.47\n%s\nset ylabel ",
                   logy ? "set logscale y\nset format y '%g'" : "");
          put_quoted (fp, ylabel);
          fprintf (fp, "\nset format x ''\nset xlabel ''\n");
        }
      else
        {
          fprintf (fp, "set tmargin at screen 0.43\nset bmargin at screen "
                       "0.09\nunset logscale y\nset format y '%%g'\n"
                       "set ylabel 'phase (deg)'\nset format x '%%g'\n"
                       "set xlabel ");
          put_quoted (fp, xlabel);
          fprintf (fp, "\nset key off\n");
        }
      fprintf (fp, "plot ");
      for (k = 0; k < ncv; k++)
        {
          const char *col = palette[k % (sizeof palette / sizeof palette[0])];
          fprintf (fp, "%s$s%zu_%d using 1:2 with lines lw 2 lc rgb '%s' "
                       "title ", k ? ", \\\n     " : "", k, panel, col);
          put_quoted (fp, label[k]);
          fprintf (fp, ", \\\n     $u%zu_%d using 1:2 with lines lw 2 dt 2 "
                       "lc rgb '%s' notitle", k, panel, col);
          fprintf (fp, ", \\\n     $f%zu_%d using 1:2 with points pt 7 ps 1.2 "
                       "lc rgb '%s' %s", k, panel, col,
                   k == 0 ? "title 'folds'" : "notitle");
          fprintf (fp, ", \\\n     $p%zu_%d using 1:2 with points pt 6 ps 2 "
                       "lw 2 lc rgb '%s' %s", k, panel, col,
                   k == 0 ? "title 'peak'" : "notitle");
        }
      fprintf (fp, "\n");
    }
  fprintf (fp, "unset multiplot\n");
  if (cli_commit_atomic (&a, 1) != 0)
    {
      fprintf (stderr, "isocont plot: %s\n", a.err);
      return 3;
    }
  return 0;
}

int
cli_plot (int argc, char **argv)
{
  const char **file, **label, *out = NULL, *title = NULL;
  const char *ylabel = "transmissibility T_a (1)", *xlabel = "Ω = ω/ω_0 (1)";
  const char *dot, *kind;
  size_t nfile = 0, nlabel = 0, k;
  plot_curve *cv = NULL;
  double xr[2];
  int have_xr = 0, logy = 1, ret = CLI_OK;
  char *script = NULL, msg[600];

  file = calloc ((size_t) argc + 1, sizeof *file);
  label = calloc ((size_t) argc + 1, sizeof *label);
  if (file == NULL || label == NULL)
    {
      fprintf (stderr, "isocont plot: out of memory\n");
      ret = CLI_EUSAGE;
      goto done;
    }
  {
    int linear = 0, st;
    const cli_opt opt[] = {
      { "--out", NULL, 0, cli_opt_str, &out, NULL, 0, 0, NULL, NULL },
      { "--label", NULL, 0, cli_opt_append, label, &nlabel, 0, 0, NULL, NULL },
      { "--title", NULL, 0, cli_opt_str, &title, NULL, 0, 0, NULL, NULL },
      { "--ylabel", NULL, 0, cli_opt_str, &ylabel, NULL, 0, 0, NULL, NULL },
      { "--xlabel", NULL, 0, cli_opt_str, &xlabel, NULL, 0, 0, NULL, NULL },
      { "--xrange", NULL, 0, cli_opt_range, &xr[0], &xr[1], 0, 0, NULL,
        &have_xr },
      { "--linear", NULL, 1, cli_opt_flag, &linear, NULL, 0, 0, NULL, NULL }
    };
    const cli_args A = { "plot", plot_usage, opt, sizeof opt / sizeof opt[0],
                         file, (size_t) argc, &nfile, CLI_ARGS_TERSE,
                         NULL, NULL };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      goto done;
    if (st != CLI_OK)
      {
        ret = st;
        goto done;
      }
    logy = !linear;
  }
  if (nfile == 0 || out == NULL)
    {
      fprintf (stderr, "isocont plot: need at least one CSV file and --out "
               "FILE (see isocont plot --help)\n");
      ret = CLI_EUSAGE;
      goto done;
    }
  if (nlabel > nfile)
    {
      fprintf (stderr, "isocont plot: %zu labels for %zu files\n", nlabel,
               nfile);
      ret = CLI_EUSAGE;
      goto done;
    }
  dot = strrchr (out, '.');
  if (dot == NULL || strchr (dot, '/') != NULL
      || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0
          && strcmp (dot, ".pdf") != 0))
    {
      fprintf (stderr, "isocont plot: --out '%s' must end in .png, .svg or "
               ".pdf\n", out);
      ret = CLI_EUSAGE;
      goto done;
    }
  kind = dot + 1;
  for (k = nlabel; k < nfile; k++)
    label[k] = base_name (file[k]);
  cv = calloc (nfile, sizeof *cv);
  script = malloc (strlen (out) + 4);
  if (cv == NULL || script == NULL)
    {
      fprintf (stderr, "isocont plot: out of memory\n");
      ret = CLI_EUSAGE;
      goto done;
    }
  for (k = 0; k < nfile; k++)
    if ((ret = curve_read (file[k], &cv[k])) != 0)
      goto done;
  memcpy (script, out, (size_t) (dot - out));
  strcpy (script + (dot - out), ".gp");
  if (cli_parent_dir_ok (out, msg, sizeof msg) != 0)
    {
      fprintf (stderr, "isocont plot: cannot write %s: %s\n", out, msg);
      ret = CLI_EIO;
      goto done;
    }
  ret = write_script (script, out, kind, cv, label, nfile, title, xlabel,
                      ylabel, logy, have_xr ? xr : NULL);
  if (ret != 0)
    goto done;
  if (cli_gnuplot_available ())
    {
      char err[512];
      int rendered = 0;
      if (cli_gnuplot_render (script, out, &rendered, err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont plot: %s\n", err);
          ret = CLI_EIO;
          goto done;
        }
      printf ("wrote %s (gnuplot script %s)\n", out, script);
    }
  else
    printf ("gnuplot not found: wrote the script %s only (render it with "
            "'gnuplot %s')\n", script, script);
done:
  if (cv != NULL)
    for (k = 0; k < nfile; k++)
      curve_free (&cv[k]);
  free (cv);
  free (script);
  free (file);
  free (label);
  return ret;
}
