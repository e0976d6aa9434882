/* cli/cmd_orbit.c -- "isocont orbit": the periodic solution(s) of a model
 * at one frequency, reconstructed from their harmonics over one period:
 * time history, phase portrait and the nonlinear force (hysteresis loops)
 * per DOF (iso_orbit_find, iso_orbit_time_of; doc/methods.md, "Orbits at
 * one frequency"). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "args.h"
#include "cli.h"
#include "iso_cont.h"
#include "nsys.h"
#include "out.h"

static void
orbit_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont orbit MODEL --omega W [--branch upper|lower|all] [options]\n"
"       isocont orbit system --model FILE.json --omega W ...\n"
"\n"
"The periodic solutions of MODEL at Omega = W: the complete FRF (as frf) is\n"
"cut at W, each cut polished by Newton, and each solution reconstructed\n"
"from its harmonics over one period: the displacement q(t), the velocity\n"
"q'(t) (phase portrait) and the nonlinear force of every DOF over the cycle\n"
"(the hysteresis loops of friction and rubber elements), per DOF for system\n"
"files.  q is the model's coordinate (the relative displacement u for\n"
"base-excited built-in models; doc/models.md).\n"
"\n"
"  --omega W           the frequency (inside the range)\n"
"  --branch upper|lower|all   the solution of largest A1, of smallest, or\n"
"                      every one (default all)\n"
"  --range W0:W1       Omega range of the FRF that finds them (default: the\n"
"                      model's range, widened to contain W)\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system')\n"
"  --set NAME=VALUE, --preset NAME   model settings (in order)\n"
"  --harmonics H       highest harmonic (default 7)\n"
"  --harmonic-set all|odd   harmonic set (default: the one the model needs)\n"
"  --points N          samples over the period (default 256)\n"
"  --csv FILE          rows solution,theta,t,q_<dof>,v_<dof>,f_<dof>...\n"
"  --json FILE|-       JSON {\"solutions\": [{A1, xmax, stable, samples}]}\n"
"  --plot FILE.png|FILE.svg   time history, phase portrait, force vs q\n"
"  --quiet             no summary\n"
"\n"
"Example: isocont orbit duffing --omega 1.5 --set F=0.2\n"
"Exit status: 0 ok, 1 bad input or no solution at W, 2 the FRF did not\n"
"cover its range (the solutions found are still written), 3 I/O error.\n");
}

/* The DOF names (system files) or "q". */
static const char *
dof_name (const iso_model *m, size_t i, char *buf, size_t len)
{
  const nsys *S = nsys_of_type (iso_model_type_of (m));
  if (S != NULL)
    return S->dof_names[i];
  if (iso_model_system (m)->ndof == 1)
    return "";
  snprintf (buf, len, "%zu", i);
  return buf;
}

static int
orbit_csv (const char *path, const iso_model *m, iso_orbit_time *const *o,
           const size_t *which, size_t nw, char *err, size_t errlen)
{
  cli_atomic at;
  FILE *fp = cli_open_atomic (path, &at, err, errlen);
  size_t w, j, i, nd = o[0]->ndof;
  char b[32];
  if (fp == NULL)
    return -1;
  fprintf (fp, "solution,theta,t");
  for (i = 0; i < nd; i++)
    {
      const char *d = dof_name (m, i, b, sizeof b);
      const char *u = d[0] ? "_" : "";
      fprintf (fp, ",q%s%s,v%s%s,f%s%s", u, d, u, d, u, d);
    }
  fprintf (fp, "\n");
  for (w = 0; w < nw; w++)
    for (j = 0; j < o[w]->nt; j++)
      {
        fprintf (fp, "%zu,%.10g,%.10g", which[w], o[w]->theta[j], o[w]->t[j]);
        for (i = 0; i < nd; i++)
          fprintf (fp, ",%.12g,%.12g,%.12g", o[w]->q[j * nd + i],
                   o[w]->v[j * nd + i], o[w]->f[j * nd + i]);
        fprintf (fp, "\n");
      }
  return cli_commit_atomic (&at, 1) == 0 ? 0 : -1;
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

static int
orbit_json (const char *path, const iso_model *m, const iso_orbit_set *s,
            iso_orbit_time *const *o, const size_t *which, size_t nw,
            char *err, size_t errlen)
{
  json_t *root = json_object (), *arr = json_array ();
  size_t w, j, i, nd = iso_model_system (m)->ndof;
  int st;
  char b[32];
  json_object_set_new (root, "model",
                       json_string (iso_model_type_of (m)->name));
  json_object_set_new (root, "Omega", jnum (s->omega));
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) s->nh));
  json_object_set_new (root, "nsolutions", json_integer ((json_int_t)
                                                         s->nsol));
  for (w = 0; w < nw; w++)
    {
      size_t k = which[w];
      json_t *so = json_object (), *dofs = json_object ();
      json_object_set_new (so, "index", json_integer ((json_int_t) k));
      json_object_set_new (so, "A1", jnum (s->A1[k]));
      json_object_set_new (so, "xmax", jnum (s->xmax[k]));
      json_object_set_new (so, "stable", s->stable[k] < 0
                                             ? json_null ()
                                             : json_boolean (s->stable[k]));
      for (i = 0; i < nd; i++)
        {
          json_t *q = json_array (), *v = json_array (), *f = json_array ();
          const char *d = dof_name (m, i, b, sizeof b);
          for (j = 0; j < o[w]->nt; j++)
            {
              json_array_append_new (q, jnum (o[w]->q[j * nd + i]));
              json_array_append_new (v, jnum (o[w]->v[j * nd + i]));
              json_array_append_new (f, jnum (o[w]->f[j * nd + i]));
            }
          json_object_set_new (dofs, d[0] ? d : "q",
                               json_pack ("{s:o, s:o, s:o}", "q", q, "v", v,
                                          "f", f));
        }
      json_object_set_new (so, "dofs", dofs);
      json_array_append_new (arr, so);
    }
  json_object_set_new (root, "solutions", arr);
  json_object_set_new (root, "status", json_string (
      s->status == CONT_OK ? "ok" : iso_strerror (s->status)));
  json_object_set_new (root, "message", json_string (s->message));
  st = cli_json_write (root, path, JSON_INDENT (2) | JSON_PRESERVE_ORDER
                                       | JSON_REAL_PRECISION (12),
                       err, errlen);
  json_decref (root);
  return st;
}

/* One panel: columns (cx, cy) of every solution and DOF. */
static void
orbit_panel (FILE *fp, const iso_model *m, const iso_orbit_set *s,
             const size_t *which, size_t nw, size_t nd, int cx, int cy)
{
  size_t w, i;
  char b[32];
  fprintf (fp, "plot ");
  for (w = 0; w < nw; w++)
    for (i = 0; i < nd; i++)
      {
        const char *d = dof_name (m, i, b, sizeof b);
        fprintf (fp, "%s$o%zu using %zu:%zu with lines lw 2 title '%s%s%s "
                 "A1 = %.4g%s'", (w || i) ? ", \\\n     " : "", w,
                 cx == 1 ? (size_t) 1 : (size_t) (2 + 3 * i + cx - 2),
                 (size_t) (2 + 3 * i + cy - 2), d, d[0] ? ": " : "",
                 s->stable[which[w]] == 0 ? "unstable," : "",
                 s->A1[which[w]], "");
      }
  fprintf (fp, "\n");
}

static int
orbit_plot (const char *image, const iso_model *m, const iso_orbit_set *s,
            iso_orbit_time *const *o, const size_t *which, size_t nw,
            int *rendered, char *err, size_t errlen)
{
  const char *dot = strrchr (image, '.');
  char script[4096];
  cli_atomic at;
  FILE *fp;
  size_t w, j, i, nd = o[0]->ndof;
  if (dot == NULL || (size_t) (dot - image) + 4 > sizeof script)
    {
      snprintf (err, errlen, "--plot: bad name '%s'", image);
      return -1;
    }
  memcpy (script, image, (size_t) (dot - image));
  strcpy (script + (dot - image), ".gp");
  if ((fp = cli_open_atomic (script, &at, err, errlen)) == NULL)
    return -1;
  fprintf (fp, "# gnuplot script written by isocont orbit %s\n"
               "set encoding utf8\n", iso_model_type_of (m)->name);
  if (strcmp (dot, ".svg") == 0)
    fprintf (fp, "set terminal svg size 1200,450 dynamic enhanced font "
                 "'Sans,12'\n");
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 1200,450 enhanced font "
                 "'Sans,11'\n} else {\n  set terminal png size 1200,450\n}\n");
  cli_gnuplot_output (fp, image);
  for (w = 0; w < nw; w++)
    {
      /* columns: t, then q v f per DOF; the period closed */
      fprintf (fp, "$o%zu << EOD\n", w);
      for (j = 0; j <= o[w]->nt; j++)
        {
          size_t jj = j % o[w]->nt;
          fprintf (fp, "%.8g", j < o[w]->nt ? o[w]->t[j]
                                            : 2 * 3.14159265358979 / s->omega);
          for (i = 0; i < nd; i++)
            fprintf (fp, " %.8g %.8g %.8g", o[w]->q[jj * nd + i],
                     o[w]->v[jj * nd + i], o[w]->f[jj * nd + i]);
          fprintf (fp, "\n");
        }
      fprintf (fp, "EOD\n");
    }
  fprintf (fp, "set multiplot layout 1,3 title '%s: periodic solutions at "
               "Ω = %g, H = %zu' noenhanced\nset grid\n"
               "set key outside below vertical\n",
           iso_model_type_of (m)->name, s->omega, s->nh);
  fprintf (fp, "set xlabel 'time τ (1)'\nset ylabel 'displacement q'\n");
  orbit_panel (fp, m, s, which, nw, nd, 1, 2);
  fprintf (fp, "set xlabel 'displacement q'\nset ylabel 'velocity dq/dτ'\n");
  orbit_panel (fp, m, s, which, nw, nd, 2, 3);
  fprintf (fp, "set xlabel 'displacement q'\n"
               "set ylabel 'nonlinear force f_{nl}'\n");
  orbit_panel (fp, m, s, which, nw, nd, 2, 4);
  fprintf (fp, "unset multiplot\n");
  return cli_plot_finish (&at, script, image, rendered, err, errlen);
}

static const cli_choice orbit_branches[] = {
  { "all", 0 }, { "upper", 1 }, { "lower", 2 }, { NULL, 0 }
};

/* Computes the chosen solutions' time histories and writes the outputs. */
static int
orbit_outputs (const iso_model *m, const iso_orbit_set *s, int branch,
               size_t npts, const char *csv, const char *json,
               const char *plot, int quiet)
{
  iso_orbit_time **o = calloc (s->nsol, sizeof *o);
  size_t *which = calloc (s->nsol, sizeof *which), nw = 0, w;
  char err[512];
  int ret = CLI_OK, rendered = 0, st = CONT_OK;
  if (o == NULL || which == NULL)
    ret = CLI_ENUMERIC;
  if (ret == CLI_OK && branch == 0)
    for (w = 0; w < s->nsol; w++)
      which[nw++] = w;
  else if (ret == CLI_OK)
    which[nw++] = branch == 1 ? s->nsol - 1 : 0;
  for (w = 0; ret == CLI_OK && w < nw; w++)
    if ((st = iso_orbit_time_of (m, s, which[w], npts, &o[w])) != CONT_OK)
      {
        fprintf (stderr, "isocont orbit: reconstruction failed: %s\n",
                 iso_strerror (st));
        ret = CLI_ENUMERIC;
      }
  if (ret == CLI_OK && csv
      && orbit_csv (csv, m, o, which, nw, err, sizeof err) != 0)
    ret = CLI_EIO;
  if (ret == CLI_OK && json
      && orbit_json (json, m, s, o, which, nw, err, sizeof err) != 0)
    ret = CLI_EIO;
  if (ret == CLI_OK && plot
      && orbit_plot (plot, m, s, o, which, nw, &rendered, err, sizeof err)
             != 0)
    ret = CLI_EIO;
  if (ret == CLI_EIO)
    fprintf (stderr, "isocont orbit: %s\n", err);
  if (ret == CLI_OK && !quiet)
    {
      FILE *out = (json && strcmp (json, "-") == 0) ? stderr : stdout;
      fprintf (out, "%s: %zu periodic solution%s at Omega = %g (H = %zu)\n",
               iso_model_type_of (m)->name, s->nsol, s->nsol == 1 ? "" : "s",
               s->omega, s->nh);
      for (w = 0; w < s->nsol; w++)
        fprintf (out, "  %zu: A1 = %.10g, xmax = %.10g, %s\n", w, s->A1[w],
                 s->xmax[w], s->stable[w] < 0 ? "stability not computed"
                             : s->stable[w]   ? "stable"
                                              : "unstable");
    }
  for (w = 0; o && w < nw; w++)
    iso_orbit_time_free (o[w]);
  free (o);
  free (which);
  return ret;
}

int
cli_orbit (int argc, char **argv)
{
  const char *model_name = NULL, *csv = NULL, *json = NULL, *plot = NULL;
  const char *model_file = NULL;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0, npts = 256;
  int quiet = 0, ret = CLI_OK, st, branch = 0, range_set = 0, omega_set = 0;
  double omega = NAN;
  iso_frf_params par = iso_frf_params_default ();
  iso_model *m = NULL;
  iso_orbit_set *s = NULL;

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    cli_omega_range R = { &par.omega_start, &par.omega_end, NULL };
    const cli_opt opt[] = {
      { "--omega", NULL, 0, cli_opt_positive, &omega, NULL, 0, 0,
        "--omega must be > 0", &omega_set },
      { "--branch", NULL, 0, cli_opt_choice, &branch, (void *) orbit_branches,
        0, 0, "--branch: upper, lower or all, not '%s'", NULL },
      { "--range", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &range_set },
      { "--harmonics", NULL, 0, cli_opt_size, &par.nh, NULL, 1, 0,
        "--harmonics must be >= 1", NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.flags,
        (void *) cli_choice_hbset, 0, 0,
        "--harmonic-set: 'all' or 'odd', not '%s'", NULL },
      { "--points", NULL, 0, cli_opt_size, &npts, NULL, 8, 0,
        "--points must be >= 8", NULL },
      { "--plot", NULL, 0, cli_opt_image, &plot, NULL, 0, 0,
        "--plot: '%s' must end in .png or .svg", NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "orbit", orbit_usage, opt,
                         sizeof opt / sizeof opt[0], &model_name, 1, NULL,
                         CLI_ARGS_HINT, &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        free (set);
        return CLI_OK;
      }
    if (st != CLI_OK)
      goto usage_err;
  }
  if (!omega_set)
    {
      fprintf (stderr, "isocont orbit: need --omega W\n");
      goto usage_err;
    }
  if (npts < 2 * par.nh + 1)
    npts = 2 * par.nh + 1;
  m = cli_open_model ("orbit", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (!range_set)
    {
      cli_model_range (iso_model_type_of (m), &par.omega_start,
                       &par.omega_end);
      par.omega_start = fmin (par.omega_start, 0.5 * omega);
      par.omega_end = fmax (par.omega_end, 1.5 * omega);
    }
  else if (!(omega > par.omega_start && omega < par.omega_end))
    {
      fprintf (stderr, "isocont orbit: --omega %g lies outside --range "
               "%g:%g\n", omega, par.omega_start, par.omega_end);
      goto usage_err;
    }
  {
    double xref, wref;
    (void) cli_system_scale (m, &par, &xref, &wref);
  }
  st = iso_orbit_find (m, &par, omega, &s);
  if (s == NULL || s->nsol == 0)
    {
      fprintf (stderr, "isocont orbit: no periodic solution found at Omega "
               "= %g%s%s\n", omega, s && s->message[0] ? ": " : "",
               s ? s->message : "");
      ret = s == NULL ? CLI_ENUMERIC : CLI_EUSAGE;
      goto out;
    }
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont orbit: the FRF stopped early (%s); writing "
               "the %zu solutions found\n", s->message, s->nsol);
      ret = CLI_ENUMERIC;
    }
  st = orbit_outputs (m, s, branch, npts, csv, json, plot, quiet);
  if (st != CLI_OK)
    ret = st;
out:
  iso_orbit_set_free (s);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
