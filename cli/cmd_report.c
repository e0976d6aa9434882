/* cli/cmd_report.c -- "isocont report": runs a set of analyses and writes
 * one self-contained HTML page (DIR/index.html and its images).
 *
 * Part of isocont.  In the spirit of the thesis's VIASoft "Generate
 * Report": the page holds the model and its parameters, every analysis
 * with its settings, tables of natural frequencies, peaks, folds,
 * bifurcations and stability ranges, the plots, the software version and
 * the exact command lines that reproduce each result.  Every analysis is
 * run as a child process of this very binary (/proc/self/exe), so the
 * command lines shown are exactly the ones that produced the files, and a
 * failing analysis is reported on the page instead of ending the report.
 * The page uses inline CSS and relative image names only: no network
 * references. */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <jansson.h>
#include "args.h"
#include "cli.h"
#include "out.h"

#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "unknown"
#endif
#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

extern char **environ;

#define RPT_MAXRUN 8

/* One child run: its argv (argv[0] = "isocont"; grown as needed, NULL
 * ended when run), exit status, wall time. */
typedef struct
{
  const char *title;
  char **argv;
  int argc, cap;
  int oom; /* an argument could not be stored: the run is not started */
  int status; /* exit status, or -1 when it could not be started */
  double time_s;
  char log[64]; /* stderr file name, relative to DIR */
} rpt_run;

typedef struct
{
  const char *dir;
  char exe[4096];
  rpt_run run[RPT_MAXRUN];
  int nrun;
  int have_gnuplot;
  const char *ext; /* "png" or "svg" */
} rpt_state;

static void
report_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont report --out DIR [MODEL | --model MODEL] [--set NAME=VALUE]...\n"
"                      [--preset NAME]... [--mount FILE] [options]\n"
"       isocont report system --model FILE.json --out DIR [options]\n"
"\n"
"Runs a set of analyses and writes one self-contained HTML page,\n"
"DIR/index.html, with its images and data files beside it: the model and\n"
"its parameters; the frequency response with Floquet stability, its folds,\n"
"bifurcations, located peaks and stability ranges (isocont frf), the T_a\n"
"(log) and phase plot (isocont plot); with --mount, the six-DOF modal\n"
"analysis (natural frequencies, effective masses) and the harmonic\n"
"transmissibility (isocont mount modal / harmonic).  Each section states\n"
"its settings and the exact command line that reproduces it; the page\n"
"states the isocont version.  Without gnuplot the CSV files and plot\n"
"scripts are still written and the page says the images are missing.\n"
"\n"
"  --out DIR           output directory (created; required)\n"
"  MODEL, --model MODEL   model of the frequency response (see isocont\n"
"                      models); 'system --model FILE.json': a system file\n"
"                      (doc/systems.md).  Without a model (and without --set\n"
"                      or --preset) the report has the frequency response\n"
"                      of duffing when there is no --mount, and none with\n"
"                      --mount\n"
"  --set NAME=VALUE    model parameter (repeatable, in order with --preset)\n"
"  --preset NAME       model preset\n"
"  --harmonics H       harmonics of the frequency response (frf default)\n"
"  --range W0:W1       Omega range (default: the model's, as isocont frf;\n"
"                      see isocont models)\n"
"  --stability auto|hill|variational|monodromy|none   Floquet method\n"
"                      (default hill)\n"
"  --no-frf            skip the frequency response (e.g. a mount-only report)\n"
"  --mount FILE        also analyse this six-DOF mount file (JSON)\n"
"  --axis X|Y|Z        base axis of the mount harmonic analysis (default Z)\n"
"  --format png|svg    image format (default png)\n"
"  --title TEXT        page title\n"
"  --help              this text\n"
"\n"
"Exit status: 0 ok, 1 bad input, 2 an analysis failed (the page is still\n"
"written and says which), 3 I/O error, 130/143 SIGINT/SIGTERM: no further\n"
"analyses are started (one running finishes or stops with what it traced),\n"
"and the page is written with what was done.  Every file of DIR is written\n"
"to a temporary .NAME.XXXXXX and renamed when complete.\n");
}

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* DIR/name into buf; returns buf. */
static char *
path_in (const rpt_state *S, const char *name, char *buf, size_t len)
{
  snprintf (buf, len, "%s/%s", S->dir, name);
  return buf;
}

static char *
xstrdup (const char *s)
{
  size_t n = strlen (s) + 1;
  char *d = malloc (n);
  if (d != NULL)
    memcpy (d, s, n);
  return d;
}

/* Appends a copy of a to the arguments of r (room kept for the NULL);
 * when memory runs out r->oom is set and the run is not started. */
static void
run_arg (rpt_run *r, const char *a)
{
  char *d;
  if (r->argc + 2 > r->cap)
    {
      int cap = r->cap ? 2 * r->cap : 32;
      char **v = realloc (r->argv, (size_t) cap * sizeof *v);
      if (v == NULL)
        {
          r->oom = 1;
          return;
        }
      r->argv = v;
      r->cap = cap;
    }
  d = xstrdup (a);
  if (d == NULL)
    {
      r->oom = 1;
      return;
    }
  r->argv[r->argc++] = d;
}

/* Starts a new run description with argv[0] = "isocont".  NULL when
 * there is no room (RPT_MAXRUN) or no memory. */
static rpt_run *
run_new (rpt_state *S, const char *title, const char *logname)
{
  rpt_run *r;
  if (S->nrun >= RPT_MAXRUN)
    return NULL;
  r = &S->run[S->nrun++];
  memset (r, 0, sizeof *r);
  r->title = title;
  r->status = -1;
  snprintf (r->log, sizeof r->log, "%s", logname);
  run_arg (r, "isocont");
  if (r->oom)
    return NULL;
  return r;
}

/* Runs r (this binary) with stdout to DIR/out_name (or /dev/null) and
 * stderr to DIR/r->log; records status and time. */
static void
run_exec (rpt_state *S, rpt_run *r, const char *out_name)
{
  posix_spawn_file_actions_t fa;
  char outp[4200], errp[4200], err[512];
  cli_atomic ao, ae;
  FILE *fo = NULL, *fe;
  pid_t pid;
  int wst, w;
  double t0 = wall ();
  if (r->oom)
    {
      /* an argument could not be stored: not run, the page says so */
      fprintf (stderr, "isocont report: out of memory: the %s analysis is "
               "not started\n", r->title);
      r->status = -1;
      return;
    }
  r->argv[r->argc] = NULL;
  if (cli_interrupted ())
    {
      /* SIGINT/SIGTERM: no further analyses; the page says so */
      r->status = cli_interrupt_status ();
      return;
    }
  /* stdout and stderr of the run go to temporaries renamed when it ends */
  path_in (S, r->log, errp, sizeof errp);
  fe = cli_open_atomic (errp, &ae, err, sizeof err);
  if (fe == NULL)
    return;
  if (out_name != NULL)
    {
      path_in (S, out_name, outp, sizeof outp);
      fo = cli_open_atomic (outp, &ao, err, sizeof err);
      if (fo == NULL)
        {
          cli_commit_atomic (&ae, 0);
          return;
        }
    }
  if (posix_spawn_file_actions_init (&fa) != 0)
    {
      cli_commit_atomic (&ae, 0);
      if (fo)
        cli_commit_atomic (&ao, 0);
      return;
    }
  if (fo)
    posix_spawn_file_actions_adddup2 (&fa, fileno (fo), 1);
  else
    posix_spawn_file_actions_addopen (&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2 (&fa, fileno (fe), 2);
  if (posix_spawn (&pid, S->exe, &fa, NULL, r->argv, environ) == 0)
    {
      while ((w = (int) waitpid (pid, &wst, 0)) < 0 && errno == EINTR)
        ;
      if (w >= 0)
        r->status = WIFEXITED (wst) ? WEXITSTATUS (wst)
                    : WIFSIGNALED (wst) ? 128 + WTERMSIG (wst)
                                        : 128;
    }
  posix_spawn_file_actions_destroy (&fa);
  if (fo)
    cli_commit_atomic (&ao, 1);
  cli_commit_atomic (&ae, 1);
  r->time_s = wall () - t0;
}

/* ---- HTML helpers ------------------------------------------------------ */

static void
h_esc (FILE *fp, const char *s)
{
  for (; s != NULL && *s; s++)
    switch (*s)
      {
      case '<':
        fputs ("&lt;", fp);
        break;
      case '>':
        fputs ("&gt;", fp);
        break;
      case '&':
        fputs ("&amp;", fp);
        break;
      case '"':
        fputs ("&quot;", fp);
        break;
      default:
        fputc (*s, fp);
      }
}

/* A shell-quoted word (single quotes when needed), HTML-escaped. */
static void
h_shword (FILE *fp, const char *s)
{
  const char *p;
  int plain = *s != '\0';
  for (p = s; *p; p++)
    if (!(strchr ("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                  "0123456789_-+=.,:/@%", *p)))
      plain = 0;
  if (plain)
    {
      h_esc (fp, s);
      return;
    }
  fputc ('\'', fp);
  for (p = s; *p; p++)
    {
      char c[2] = { *p, 0 };
      if (*p == '\'')
        fputs ("'\\''", fp);
      else
        h_esc (fp, c);
    }
  fputc ('\'', fp);
}

static void
h_cmdline (FILE *fp, int argc, char *const *argv)
{
  int i;
  fputs ("<pre class=\"cmd\">", fp);
  for (i = 0; i < argc; i++)
    {
      if (i)
        fputc (' ', fp);
      h_shword (fp, argv[i]);
    }
  fputs ("</pre>\n", fp);
}

/* Copies a text file (HTML-escaped) into a <pre>, at most maxlen bytes. */
static void
h_file_pre (FILE *fp, const rpt_state *S, const char *name, const char *cls,
            size_t maxlen)
{
  char p[4200], buf[512];
  size_t n, total = 0;
  FILE *in = fopen (path_in (S, name, p, sizeof p), "r");
  if (in == NULL)
    return;
  fprintf (fp, "<pre class=\"%s\">", cls);
  while (total < maxlen && (n = fread (buf, 1, sizeof buf - 1, in)) > 0)
    {
      buf[n] = '\0';
      h_esc (fp, buf);
      total += n;
    }
  if (total >= maxlen)
    fputs ("\n[...]", fp);
  fputs ("</pre>\n", fp);
  fclose (in);
}

/* Copies DIR/name to out unchanged (for error messages). */
static void
cat_file (FILE *out, const rpt_state *S, const char *name)
{
  char p[4200], buf[512];
  size_t n;
  FILE *in = fopen (path_in (S, name, p, sizeof p), "r");
  if (in == NULL)
    return;
  while ((n = fread (buf, 1, sizeof buf, in)) > 0)
    fwrite (buf, 1, n, out);
  fclose (in);
}

static int
file_nonempty (const rpt_state *S, const char *name)
{
  char p[4200];
  struct stat sb;
  return stat (path_in (S, name, p, sizeof p), &sb) == 0 && sb.st_size > 0;
}

/* <figure> with the image if it exists, else a note naming the script. */
static void
h_figure (FILE *fp, const rpt_state *S, const char *img, const char *script,
          const char *caption)
{
  fputs ("<figure>", fp);
  if (file_nonempty (S, img))
    {
      fputs ("<img src=\"", fp);
      h_esc (fp, img);
      fputs ("\" alt=\"", fp);
      h_esc (fp, caption);
      fputs ("\">", fp);
    }
  else
    {
      fputs ("<p class=\"warn\">Image not rendered", fp);
      if (!S->have_gnuplot)
        fputs (" (gnuplot is not installed)", fp);
      fputs ("; the gnuplot script <code>", fp);
      h_esc (fp, script);
      fputs ("</code> reproduces it.</p>", fp);
    }
  fputs ("<figcaption>", fp);
  h_esc (fp, caption);
  fputs ("</figcaption></figure>\n", fp);
}

static void
h_num (FILE *fp, json_t *v, const char *fmt)
{
  if (json_is_number (v))
    fprintf (fp, fmt, json_number_value (v));
  else if (json_is_true (v))
    fputs ("yes", fp);
  else if (json_is_false (v))
    fputs ("no", fp);
  else if (json_is_string (v))
    h_esc (fp, json_string_value (v));
  else
    fputs ("&ndash;", fp);
}

static const char *
stable_word (json_t *v)
{
  return json_is_true (v) ? "stable" : json_is_false (v) ? "unstable"
                                                         : "not computed";
}

static json_t *
load_json (const rpt_state *S, const char *name)
{
  char p[4200];
  json_error_t e;
  return json_load_file (path_in (S, name, p, sizeof p), 0, &e);
}

static void
h_run_status (FILE *fp, const rpt_state *S, const rpt_run *r)
{
  fprintf (fp, "<p class=\"meta\">Exit status %d, %.2f s wall time.",
           r->status, r->time_s);
  if (r->status != 0)
    fputs (" <span class=\"warn\">The analysis did not finish cleanly; its "
           "messages follow.</span>", fp);
  fputs ("</p>\n", fp);
  if (r->status != 0 || file_nonempty (S, r->log))
    h_file_pre (fp, S, r->log, "log", 8000);
}

/* ---- stability ranges from the CSV ------------------------------------ */

/* Runs of equal 'stable' along the branch: table rows written to fp.
 * Returns the number of runs, or -1 if the CSV cannot be read. */
static int
h_stability_rows (FILE *fp, const rpt_state *S, const char *csv)
{
  char p[4200], line[8192];
  FILE *in = fopen (path_in (S, csv, p, sizeof p), "r");
  int nrun = 0, cur = 2;
  double w0 = 0, w1 = 0, amin = 0, amax = 0;
  size_t npts = 0;
  if (in == NULL || fgets (line, sizeof line, in) == NULL)
    {
      if (in)
        fclose (in);
      return -1;
    }
  for (;;)
    {
      double w = 0, a = 0, ph, xm;
      int st = 0, more = fgets (line, sizeof line, in) != NULL, got = 0;
      if (more)
        got = sscanf (line, "%lf,%lf,%lf,%lf,%d", &w, &a, &ph, &xm, &st) == 5;
      if (more && !got)
        continue;
      if (!more || st != cur)
        {
          if (cur != 2)
            {
              fprintf (fp, "<tr><td>%d</td><td>%s</td><td>%.6g</td><td>%.6g"
                           "</td><td>%.6g</td><td>%.6g</td><td>%zu</td></tr>\n",
                       nrun, cur == 1 ? "stable" : cur == 0 ? "unstable"
                                                             : "not computed",
                       w0, w1, amin, amax, npts);
            }
          if (!more)
            break;
          if (cur != 2)
            w0 = w1; /* the run starts where the previous one ended */
          else
            w0 = w;
          nrun++;
          cur = st;
          amin = amax = a;
          npts = 0;
        }
      w1 = w;
      if (a < amin)
        amin = a;
      if (a > amax)
        amax = a;
      npts++;
    }
  fclose (in);
  return nrun;
}

/* ---- the sections ------------------------------------------------------ */

static void
h_params_table (FILE *fp, json_t *frf)
{
  json_t *params = json_object_get (frf, "params"), *v;
  const char *k;
  fputs ("<table id=\"table-params\"><caption>Model parameters (as resolved by "
         "the model)</caption>\n<tr><th>name</th><th>value</th></tr>\n", fp);
  json_object_foreach (params, k, v)
    {
      fputs ("<tr><td>", fp);
      h_esc (fp, k);
      fputs ("</td><td>", fp);
      h_num (fp, v, "%.10g");
      fputs ("</td></tr>\n", fp);
    }
  fputs ("</table>\n", fp);
}

static void
h_settings_table (FILE *fp, json_t *frf)
{
  static const char *const keys[] = { "model", "harmonics", "harmonic_set",
                                      "samples", "stability", "A1", "points",
                                      "status", "message", "warning",
                                      "hill_disagreements", "time_s" };
  size_t i;
  json_t *rg = json_object_get (frf, "range");
  fputs ("<table id=\"table-settings\"><caption>Settings and run summary"
         "</caption>\n<tr><th>setting</th><th>value</th></tr>\n", fp);
  for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
    {
      json_t *v = json_object_get (frf, keys[i]);
      if (v == NULL || (json_is_string (v) && json_string_value (v)[0] == 0))
        continue;
      fprintf (fp, "<tr><td>%s</td><td>", keys[i]);
      h_num (fp, v, "%.6g");
      fputs ("</td></tr>\n", fp);
    }
  if (json_array_size (rg) == 2)
    fprintf (fp, "<tr><td>Omega range</td><td>%.6g to %.6g</td></tr>\n",
             json_number_value (json_array_get (rg, 0)),
             json_number_value (json_array_get (rg, 1)));
  fputs ("</table>\n", fp);
}

static void
h_marks_table (FILE *fp, const char *id, const char *caption, json_t *arr,
               int with_type, const char *empty)
{
  size_t i;
  json_t *o;
  fprintf (fp, "<table id=\"%s\"><caption>%s</caption>\n<tr><th>#</th>%s"
               "<th>Omega</th><th>A1</th><th>stability</th></tr>\n",
           id, caption, with_type ? "<th>type</th>" : "");
  json_array_foreach (arr, i, o)
    {
      fprintf (fp, "<tr><td>%zu</td>", i + 1);
      if (with_type)
        {
          fputs ("<td>", fp);
          h_num (fp, json_object_get (o, "type"), "%g");
          fputs ("</td>", fp);
        }
      fputs ("<td>", fp);
      h_num (fp, json_object_get (o, "Omega"), "%.10g");
      fputs ("</td><td>", fp);
      h_num (fp, json_object_get (o, "A1"), "%.10g");
      fprintf (fp, "</td><td>%s</td></tr>\n",
               stable_word (json_object_get (o, "stable")));
    }
  if (json_array_size (arr) == 0)
    fprintf (fp, "<tr><td colspan=\"%d\">%s</td></tr>\n", with_type ? 5 : 4,
             empty);
  fputs ("</table>\n", fp);
}

static int
section_frf (FILE *fp, rpt_state *S, const rpt_run *rf, const rpt_run *rp)
{
  json_t *frf = load_json (S, "frf.json"), *peak;
  int bad = rf->status != 0;
  char img[64], gp[64];
  fputs ("<section id=\"frf\"><h2>Frequency response</h2>\n", fp);
  fputs ("<p>Multi-harmonic balance with pseudo-arclength continuation over "
         "Omega; Floquet stability at every point; folds, bifurcations and the "
         "amplitude maxima located on the curve (not read off a grid).</p>\n",
         fp);
  h_cmdline (fp, rf->argc, rf->argv);
  h_run_status (fp, S, rf);
  if (frf == NULL)
    {
      fputs ("<p class=\"warn\">No JSON summary was written.</p></section>\n",
             fp);
      return 1;
    }
  h_settings_table (fp, frf);
  h_params_table (fp, frf);
  peak = json_object_get (frf, "peak");
  fputs ("<h3>Peaks</h3>\n", fp);
  h_marks_table (fp, "table-peaks", "Located amplitude maxima (user event "
                 "dA1/ds = 0)",
                 json_object_get (frf, "maxima"), 0, "no interior maximum");
  if (json_is_object (peak))
    {
      fputs ("<p>Largest amplitude: A1 = ", fp);
      h_num (fp, json_object_get (peak, "A1"), "%.10g");
      fputs (" at Omega = ", fp);
      h_num (fp, json_object_get (peak, "Omega"), "%.10g");
      fprintf (fp, " (%s, %s).</p>\n",
               stable_word (json_object_get (peak, "stable")),
               json_is_true (json_object_get (peak, "exact"))
                   ? "located exactly" : "end point of the range");
    }
  fputs ("<h3>Folds and bifurcations</h3>\n", fp);
  h_marks_table (fp, "table-folds", "Limit points (folds: jumps)",
                 json_object_get (frf, "folds"), 0, "no fold in the range");
  h_marks_table (fp, "table-bifurcations", "Bifurcations and stability "
                 "changes", json_object_get (frf, "bifurcations"), 1,
                 "none in the range");
  fputs ("<h3>Stability ranges</h3>\n<table id=\"table-stability\"><caption>"
         "Runs of equal stability along the branch (Omega where the run starts "
         "and ends; the branch may turn back at folds)</caption>\n<tr><th>#"
         "</th><th>stability</th><th>Omega from</th><th>Omega to</th><th>A1 min"
         "</th><th>A1 max</th><th>points</th></tr>\n", fp);
  if (h_stability_rows (fp, S, "frf.csv") < 0)
    fputs ("<tr><td colspan=\"7\">no CSV</td></tr>\n", fp);
  fputs ("</table>\n<h3>Plots</h3>\n", fp);
  snprintf (img, sizeof img, "frf.%s", S->ext);
  h_figure (fp, S, img, "frf.gp", "FRF: stable branch solid, unstable dashed, "
            "folds (filled) and peak (open circle) marked");
  if (rp != NULL)
    {
      snprintf (img, sizeof img, "frf_ta_phase.%s", S->ext);
      snprintf (gp, sizeof gp, "frf_ta_phase.gp");
      h_cmdline (fp, rp->argc, rp->argv);
      h_figure (fp, S, img, gp, "Amplitude (log scale) and phase");
      bad |= rp->status != 0;
    }
  fputs ("<p class=\"meta\">Data: <a href=\"frf.csv\">frf.csv</a> (one row per "
         "point), <a href=\"frf.json\">frf.json</a> (summary).</p>\n</section>\n",
         fp);
  json_decref (frf);
  return bad;
}

static int
section_modal (FILE *fp, rpt_state *S, const rpt_run *r)
{
  json_t *js = load_json (S, "modal.json"), *fr, *eff, *ec;
  static const char *const dof[] = { "x", "y", "z", "&alpha;", "&beta;",
                                     "&gamma;" };
  size_t j, d;
  fputs ("<section id=\"modal\"><h2>Mount: modal analysis</h2>\n", fp);
  h_cmdline (fp, r->argc, r->argv);
  h_run_status (fp, S, r);
  if (js == NULL)
    {
      fputs ("<p class=\"warn\">No modal results.</p></section>\n", fp);
      return 1;
    }
  fr = json_object_get (js, "frequencies_hz");
  eff = json_object_get (js, "effective_mass_fraction");
  fputs ("<table id=\"table-modal\"><caption>Natural frequencies and modal "
         "effective mass fractions per DOF</caption>\n<tr><th>mode</th>"
         "<th>f (Hz)</th>", fp);
  for (d = 0; d < 6; d++)
    fprintf (fp, "<th>%s</th>", dof[d]);
  fputs ("</tr>\n", fp);
  for (j = 0; j < json_array_size (fr); j++)
    {
      json_t *row = json_array_get (eff, j);
      fprintf (fp, "<tr><td>%zu</td><td>", j + 1);
      h_num (fp, json_array_get (fr, j), "%.6g");
      fputs ("</td>", fp);
      for (d = 0; d < 6; d++)
        {
          fputs ("<td>", fp);
          h_num (fp, json_array_get (row, d), "%.4f");
          fputs ("</td>", fp);
        }
      fputs ("</tr>\n", fp);
    }
  fputs ("</table>\n", fp);
  ec = json_object_get (js, "elastic_centre");
  if (json_is_object (ec))
    {
      json_t *pos = json_object_get (ec, "position");
      fputs ("<p>Elastic centre (m, relative to the C.G.): ", fp);
      for (d = 0; d < json_array_size (pos); d++)
        {
          fputs (d ? ", " : "", fp);
          h_num (fp, json_array_get (pos, d), "%.6g");
        }
      fputs ("; coupling measure: ", fp);
      h_num (fp, json_object_get (ec, "coupling"), "%.4g");
      fputs ("</p>\n", fp);
    }
  fputs ("<p class=\"meta\">Data: <a href=\"modal.json\">modal.json</a>, "
         "<a href=\"modal.csv\">modal.csv</a>.</p></section>\n", fp);
  json_decref (js);
  return r->status != 0;
}

/* The axis labels of the overlay plot run rp, with units, from what the
 * frequency response says it computed (frf.json): its output for a
 * system file (omega in rad/s), else T_a (the plot's default) or |x1|. */
static void
plot_labels (rpt_state *S, rpt_run *rp)
{
  json_t *js = load_json (S, "frf.json");
  const char *what = json_string_value (json_object_get (js, "A1"));
  const char *out = json_string_value (json_object_get (js, "output"));
  char lab[160];
  if (out != NULL)
    {
      const char *q;
      size_t n = 0;
      char name[96];
      for (q = out; *q && n + 3 < sizeof name; q++)
        {
          if (strchr ("_^{}@&~\\", *q) != NULL)
            name[n++] = '\\';
          name[n++] = *q;
        }
      name[n] = '\0';
      run_arg (rp, "--xlabel");
      run_arg (rp, "excitation frequency ω (rad/s)");
      /* normalised by the base amplitude: dimensionless, else in m */
      snprintf (lab, sizeof lab, "|%s|%s, first harmonic (%s)", name,
                what != NULL && strstr (what, "/ Z") ? "/Z" : "",
                what != NULL && strstr (what, "/ Z") ? "1" : "m");
      run_arg (rp, "--ylabel");
      run_arg (rp, lab);
    }
  else if (what != NULL && strstr (what, "T_a") == NULL)
    {
      run_arg (rp, "--ylabel");
      run_arg (rp, "first-harmonic amplitude |x_1| (m)");
    }
  json_decref (js);
}

static int
section_harmonic (FILE *fp, rpt_state *S, const rpt_run *r, const char *axis)
{
  json_t *js = load_json (S, "harmonic.json"), *pts, *pt;
  const char *name;
  char img[64];
  static const char *const ax[] = { "x", "y", "z" };
  size_t a, i;
  fputs ("<section id=\"harmonic\"><h2>Mount: harmonic transmissibility"
         "</h2>\n", fp);
  fprintf (fp, "<p>Base excitation along %s; acceleration transmissibility at "
               "every output point.</p>\n", axis);
  h_cmdline (fp, r->argc, r->argv);
  h_run_status (fp, S, r);
  if (js == NULL)
    {
      fputs ("<p class=\"warn\">No harmonic results.</p></section>\n", fp);
      return 1;
    }
  pts = json_object_get (js, "points");
  fputs ("<table id=\"table-harmonic\"><caption>Peak transmissibility per "
         "point and axis</caption>\n<tr><th>point</th><th>axis</th><th>peak "
         "|T|</th><th>at f (Hz)</th></tr>\n", fp);
  json_object_foreach (pts, name, pt)
    {
      json_t *f = json_object_get (pt, "freq_hz");
      for (a = 0; a < 3; a++)
        {
          json_t *c = json_object_get (pt, ax[a]), *mag;
          double best = -1, fb = NAN;
          if (c == NULL)
            continue;
          mag = json_object_get (c, "mag");
          for (i = 0; i < json_array_size (mag); i++)
            {
              double v = json_number_value (json_array_get (mag, i));
              if (v > best)
                {
                  best = v;
                  fb = json_number_value (json_array_get (f, i));
                }
            }
          fputs ("<tr><td>", fp);
          h_esc (fp, name);
          fprintf (fp, "</td><td>%s</td><td>%.5g</td><td>%.5g</td></tr>\n",
                   ax[a], best, fb);
        }
    }
  fputs ("</table>\n", fp);
  snprintf (img, sizeof img, "harmonic.%s", S->ext);
  h_figure (fp, S, img, "harmonic.gp", "Acceleration transmissibility");
  fputs ("<p class=\"meta\">Data: <a href=\"harmonic.json\">harmonic.json</a>, "
         "<a href=\"harmonic.csv\">harmonic.csv</a>.</p></section>\n", fp);
  json_decref (js);
  return r->status != 0;
}

static const char css[] =
  "body{font-family:sans-serif;max-width:1000px;margin:1em auto;padding:0 1em;"
  "color:#222;line-height:1.4}\n"
  "h1{border-bottom:2px solid #1f60b4}h2{border-bottom:1px solid #ccc;"
  "margin-top:2em}\n"
  "table{border-collapse:collapse;margin:1em 0}caption{text-align:left;"
  "font-weight:bold;padding:.3em 0;white-space:nowrap}\n"
  "td,th{border:1px solid #bbb;padding:.2em .6em;text-align:right}"
  "th{background:#eef}td:first-child{text-align:left}\n"
  "pre{background:#f6f6f6;padding:.5em;overflow-x:auto;white-space:pre-wrap}"
  "pre.cmd{border-left:4px solid #1f60b4}pre.log{border-left:4px solid #d62728}"
  "\n"
  "img{max-width:100%;border:1px solid #ddd}figure{margin:1em 0}"
  "figcaption{font-size:90%;color:#555}\n"
  ".warn{color:#a00}.meta{color:#555;font-size:90%}\n";

/* Sets data-images="ok"/"broken", data-nimages, data-ntables on <body>
 * once the page has loaded: a browser test reads them from the DOM. */
static const char check_js[] =
  "window.addEventListener('load',function(){var im=document.images,ok=1,i;"
  "for(i=0;i<im.length;i++){if(!(im[i].complete&&im[i].naturalWidth>0))ok=0;}"
  "var b=document.body;b.setAttribute('data-images',ok?'ok':'broken');"
  "b.setAttribute('data-nimages',String(im.length));"
  "b.setAttribute('data-ntables',"
  "String(document.getElementsByTagName('table').length));});\n";

/* --format png|svg: the image extension (const char *, dst) */
static int
opt_format (const cli_args *A, const cli_opt *o, const char *v,
            const char *word)
{
  (void) word;
  if (strcmp (v, "png") != 0 && strcmp (v, "svg") != 0)
    {
      cli_args_error (A, "--format: png or svg, not '%s'", v);
      return CLI_EUSAGE;
    }
  *(const char **) o->dst = v;
  return CLI_OK;
}

int
cli_report (int argc, char **argv)
{
  rpt_state S;
  const char *model = NULL, *mount = NULL, *axis = "Z", *title = NULL;
  const char *pos[1] = { NULL }, *model_file = NULL;
  size_t npos = 0;
  const char *nh = NULL, *range = NULL, *stab = "hill";
  cli_setting *set;
  size_t nset = 0, j;
  int i, do_frf = 1, no_frf = 0, ret = CLI_OK, bad = 0;
  rpt_run *rf = NULL, *rp = NULL, *rm = NULL, *rh = NULL, *rmodels = NULL;
  char p[4200], img[64];
  ssize_t len;
  struct stat sb;
  FILE *fp;
  cli_atomic ahtml;
  char aerr[512];
  time_t now;
  char stamp[64];

  memset (&S, 0, sizeof S);
  S.ext = "png";
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--out", NULL, 0, cli_opt_str, &S.dir, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, cli_opt_str, &nh, NULL, 0, 0, NULL, NULL },
      { "--range", NULL, 0, cli_opt_str, &range, NULL, 0, 0, NULL, NULL },
      { "--stability", NULL, 0, cli_opt_str, &stab, NULL, 0, 0, NULL, NULL },
      { "--mount", NULL, 0, cli_opt_str, &mount, NULL, 0, 0, NULL, NULL },
      { "--axis", NULL, 0, cli_opt_str, &axis, NULL, 0, 0, NULL, NULL },
      { "--title", NULL, 0, cli_opt_str, &title, NULL, 0, 0, NULL, NULL },
      { "--format", NULL, 0, opt_format, &S.ext, NULL, 0, 0, NULL, NULL },
      { "--no-frf", NULL, 1, cli_opt_flag, &no_frf, NULL, 0, 0, NULL, NULL }
    };
    const cli_model_opts M = { &model, set, &nset };
    const cli_args A = { "report", report_usage, opt,
                         sizeof opt / sizeof opt[0], pos, 1, &npos,
                         CLI_ARGS_TERSE,
                         &M, NULL };
    int st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      goto done;
    if (st != CLI_OK)
      {
        ret = st;
        goto done;
      }
    do_frf = !no_frf;
  }
  if (npos == 1 && strcmp (pos[0], "system") == 0)
    {
      /* a system file: --model is its path */
      if (model == NULL)
        {
          fprintf (stderr, "isocont report: model 'system' needs --model "
                   "FILE.json (a system file, see doc/systems.md)\n");
          ret = CLI_EUSAGE;
          goto done;
        }
      model_file = model;
      model = "system";
    }
  else if (npos == 1 && model != NULL)
    {
      fprintf (stderr, "isocont report: the model is given twice ('%s' and "
               "--model %s)\n", pos[0], model);
      ret = CLI_EUSAGE;
      goto done;
    }
  else if (npos == 1)
    model = pos[0];
  /* the frequency response only when it was asked for: a model or its
   * settings, or a report without a mount (then the default duffing) */
  if (model == NULL && (mount == NULL || nset > 0))
    model = "duffing";
  if (model == NULL)
    do_frf = 0;
  if (S.dir == NULL)
    {
      fprintf (stderr, "isocont report: --out DIR is required\n");
      ret = CLI_EUSAGE;
      goto done;
    }
  if (!do_frf && mount == NULL)
    {
      fprintf (stderr, "isocont report: --no-frf without --mount leaves "
               "nothing to report\n");
      ret = CLI_EUSAGE;
      goto done;
    }
  if (strcmp (axis, "X") != 0 && strcmp (axis, "Y") != 0
      && strcmp (axis, "Z") != 0)
    {
      fprintf (stderr, "isocont report: --axis: X, Y or Z, not '%s'\n", axis);
      ret = CLI_EUSAGE;
      goto done;
    }
  if (mount != NULL && access (mount, R_OK) != 0)
    {
      fprintf (stderr, "isocont report: cannot read the mount file '%s': %s\n",
               mount, strerror (errno));
      ret = CLI_EUSAGE;
      goto done;
    }
  if (mkdir (S.dir, 0777) != 0 && errno != EEXIST)
    {
      fprintf (stderr, "isocont report: cannot create '%s': %s\n", S.dir,
               strerror (errno));
      ret = CLI_EIO;
      goto done;
    }
  if (stat (S.dir, &sb) != 0 || !S_ISDIR (sb.st_mode))
    {
      fprintf (stderr, "isocont report: --out '%s' exists and is not a "
               "directory (the report is a directory of files)\n", S.dir);
      ret = CLI_EUSAGE;
      goto done;
    }
  len = readlink ("/proc/self/exe", S.exe, sizeof S.exe - 1);
  if (len <= 0)
    {
      fprintf (stderr, "isocont report: cannot find the isocont binary "
               "(/proc/self/exe)\n");
      ret = CLI_EIO;
      goto done;
    }
  S.exe[len] = '\0';
  S.have_gnuplot = GNUPLOT_PATH[0] != '\0' && access (GNUPLOT_PATH, X_OK) == 0;

  if (do_frf)
    {
      /* the model's parameter listing, then the FRF, then its overlay plot */
      if (model_file == NULL)
        {
          rmodels = run_new (&S, "models", "models.log");
          if (rmodels == NULL)
            goto oom;
          run_arg (rmodels, "models");
          run_arg (rmodels, model);
          run_exec (&S, rmodels, "models.txt");
          if (rmodels->status != 0)
            {
              const char *near = cli_near_model (model);
              fprintf (stderr, "isocont report: unknown model '%s'%s%s%s "
                       "(see isocont models)\n", model,
                       near ? " (did you mean '" : "", near ? near : "",
                       near ? "'?)" : "");
              ret = CLI_EUSAGE;
              goto done;
            }
        }
      rf = run_new (&S, "frf", "frf.log");
      if (rf == NULL)
        goto oom;
      run_arg (rf, "frf");
      run_arg (rf, model);
      if (model_file != NULL)
        {
          run_arg (rf, "--model");
          run_arg (rf, model_file);
        }
      for (j = 0; j < nset; j++)
        {
          run_arg (rf, set[j].is_preset ? "--preset" : "--set");
          run_arg (rf, set[j].arg);
        }
      if (nh != NULL)
        {
          run_arg (rf, "--harmonics");
          run_arg (rf, nh);
        }
      if (range != NULL)
        {
          run_arg (rf, "--range");
          run_arg (rf, range);
        }
      run_arg (rf, "--stability");
      run_arg (rf, stab);
      run_arg (rf, "--csv");
      run_arg (rf, path_in (&S, "frf.csv", p, sizeof p));
      run_arg (rf, "--json");
      run_arg (rf, path_in (&S, "frf.json", p, sizeof p));
      snprintf (img, sizeof img, "frf.%s", S.ext);
      run_arg (rf, "--plot");
      run_arg (rf, path_in (&S, img, p, sizeof p));
      run_arg (rf, "--quiet");
      run_exec (&S, rf, NULL);
      if (rf->status == CLI_EUSAGE)
        {
          fprintf (stderr, "isocont report: the frequency response rejected "
                   "its input:\n");
          cat_file (stderr, &S, rf->log);
          ret = CLI_EUSAGE;
          goto done;
        }
      if (file_nonempty (&S, "frf.csv"))
        {
          rp = run_new (&S, "plot", "plot.log");
          if (rp == NULL)
            goto oom;
          run_arg (rp, "plot");
          run_arg (rp, path_in (&S, "frf.csv", p, sizeof p));
          run_arg (rp, "--label");
          run_arg (rp, model_file ? model_file : model);
          run_arg (rp, "--title");
          run_arg (rp, model_file ? model_file : model);
          plot_labels (&S, rp);
          snprintf (img, sizeof img, "frf_ta_phase.%s", S.ext);
          run_arg (rp, "--out");
          run_arg (rp, path_in (&S, img, p, sizeof p));
          run_exec (&S, rp, "plot.txt");
        }
    }
  if (mount != NULL)
    {
      rm = run_new (&S, "modal", "modal.log");
      if (rm == NULL)
        goto oom;
      run_arg (rm, "mount");
      run_arg (rm, "modal");
      run_arg (rm, "--model");
      run_arg (rm, mount);
      run_arg (rm, "--json");
      run_arg (rm, path_in (&S, "modal.json", p, sizeof p));
      run_arg (rm, "--csv");
      run_arg (rm, path_in (&S, "modal.csv", p, sizeof p));
      run_exec (&S, rm, "modal.txt");
      rh = run_new (&S, "harmonic", "harmonic.log");
      if (rh == NULL)
        goto oom;
      run_arg (rh, "mount");
      run_arg (rh, "harmonic");
      run_arg (rh, "--model");
      run_arg (rh, mount);
      run_arg (rh, "--axis");
      run_arg (rh, axis);
      run_arg (rh, "--json");
      run_arg (rh, path_in (&S, "harmonic.json", p, sizeof p));
      run_arg (rh, "--csv");
      run_arg (rh, path_in (&S, "harmonic.csv", p, sizeof p));
      snprintf (img, sizeof img, "harmonic.%s", S.ext);
      run_arg (rh, "--plot");
      run_arg (rh, path_in (&S, img, p, sizeof p));
      run_exec (&S, rh, "harmonic.txt");
    }

  fp = cli_open_atomic (path_in (&S, "index.html", p, sizeof p), &ahtml, aerr,
                        sizeof aerr);
  if (fp == NULL)
    {
      fprintf (stderr, "isocont report: %s\n", aerr);
      ret = CLI_EIO;
      goto done;
    }
  now = time (NULL);
  strftime (stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", gmtime (&now));
  fputs ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">"
         "\n<meta name=\"generator\" content=\"isocont " PACKAGE_VERSION "\">\n"
         "<title>", fp);
  h_esc (fp, title ? title : "isocont analysis report");
  fprintf (fp, "</title>\n<style>\n%s</style>\n<script>\n%s</script>\n"
               "</head>\n<body>\n<h1>", css, check_js);
  h_esc (fp, title ? title : "isocont analysis report");
  fputs ("</h1>\n<p class=\"meta\">isocont " PACKAGE_VERSION ", ", fp);
  fprintf (fp, "generated %s.</p>\n<p>This report was written by:</p>\n",
           stamp);
  {
    char **av = malloc (((size_t) argc + 2) * sizeof *av);
    int n = 0;
    if (av == NULL)
      {
        fprintf (stderr, "isocont report: out of memory\n");
        cli_commit_atomic (&ahtml, 0);
        ret = CLI_EIO;
        goto done;
      }
    av[n++] = (char *) "isocont";
    for (i = 0; i < argc; i++)
      av[n++] = argv[i];
    h_cmdline (fp, n, av);
    free (av);
  }
  fputs ("<p>Contents:", fp);
  if (do_frf)
    fputs (" <a href=\"#model\">model</a>, <a href=\"#frf\">frequency "
           "response</a>", fp);
  if (mount != NULL)
    fputs (" <a href=\"#modal\">mount modal</a>, <a href=\"#harmonic\">mount "
           "harmonic</a>", fp);
  fputs (", <a href=\"#commands\">commands</a>.</p>\n", fp);
  if (do_frf)
    {
      fputs ("<section id=\"model\"><h2>Model</h2>\n<p>Model <code>", fp);
      h_esc (fp, model);
      if (model_file != NULL)
        {
          fputs ("</code>, the system file <code>", fp);
          h_esc (fp, model_file);
        }
      fputs ("</code>; settings in command-line order:", fp);
      if (nset == 0)
        fputs (" the defaults", fp);
      for (j = 0; j < nset; j++)
        {
          fputs (j ? ", <code>" : " <code>", fp);
          fputs (set[j].is_preset ? "--preset " : "--set ", fp);
          h_esc (fp, set[j].arg);
          fputs ("</code>", fp);
        }
      if (model_file == NULL)
        {
          fputs (".  Parameters, units and defaults of the model "
                 "(<code>isocont models</code>):</p>\n", fp);
          h_file_pre (fp, &S, "models.txt", "models", 20000);
        }
      else
        fputs (" (doc/systems.md describes the file).</p>\n", fp);
      fputs ("</section>\n", fp);
      bad |= section_frf (fp, &S, rf, rp);
    }
  if (mount != NULL)
    {
      fputs ("<section id=\"mount\"><h2>Mount file</h2><p><code>", fp);
      h_esc (fp, mount);
      fputs ("</code></p></section>\n", fp);
      bad |= section_modal (fp, &S, rm);
      bad |= section_harmonic (fp, &S, rh, axis);
    }
  fputs ("<section id=\"commands\"><h2>Reproduce</h2>\n<p>Every analysis "
         "above, in order (file names as written):</p>\n", fp);
  for (i = 0; i < S.nrun; i++)
    h_cmdline (fp, S.run[i].argc, S.run[i].argv);
  fprintf (fp, "<p class=\"meta\">isocont %s; gnuplot %s.</p>\n</section>\n"
               "</body>\n</html>\n", PACKAGE_VERSION,
           S.have_gnuplot ? GNUPLOT_PATH : "not installed");
  if (cli_commit_atomic (&ahtml, 1) != 0)
    {
      fprintf (stderr, "isocont report: %s\n", ahtml.err);
      ret = CLI_EIO;
      goto done;
    }
  printf ("wrote %s%s\n", p, bad ? " (an analysis failed; see the page)" : "");
  if (bad)
    ret = CLI_ENUMERIC;
  if (cli_interrupted ())
    {
      size_t ndone = 0;
      for (i = 0; i < S.nrun; i++)
        ndone += S.run[i].status != cli_interrupt_status ();
      ret = cli_interrupt_exit ("report", ndone, "analyses (and index.html)");
    }
  goto done;
oom:
  fprintf (stderr, "isocont report: out of memory\n");
  ret = CLI_EIO;
done:
  for (i = 0; i < S.nrun; i++)
    {
      for (int k = 0; k < S.run[i].argc; k++)
        free (S.run[i].argv[k]);
      free (S.run[i].argv);
    }
  free (set);
  return ret;
}
