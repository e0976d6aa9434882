/* cli/cmd_folds.c -- "isocont folds": fold curves (boundaries of the jump
 * region) of an FRF continued in a second parameter, and the cusps where
 * the jump disappears (doc/methods.md, Pseudo-arclength continuation).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <jansson.h>
#include "args.h"
#include "cli.h"
#include "cmd_maps.h"
#include "out.h"
#include "nsys.h"

static void
folds_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont folds MODEL --param NAME --range A:B [options]\n"
"       isocont folds system --model FILE.json --param NAME --range A:B ...\n"
"\n"
"Traces the FRF of MODEL at NAME = start, then continues each of its folds\n"
"(limit points in Omega, where the response jumps) in the group NAME over\n"
"[A, B] with the extended system R = 0, R_x v = 0, c.v = 1 (doc/methods.md).\n"
"The fold curves (Omega_fold and A1 vs NAME) bound the jump region; where\n"
"two folds meet (a cusp) the jump disappears, and that value is reported.\n"
"When the start FRF has no fold the range is searched for one; an empty map\n"
"says which values were scanned (summary and JSON \"scan\", \"note\").\n"
"\n"
"  --param NAME        second parameter: a dimensionless group (Zhat, F, xi,\n"
"                      delta, gamma, Fs, ...; see isocont models)\n"
"  --range A:B         its range (A < B)\n"
"  --start V           value of NAME for the start FRF (default: the model's\n"
"                      value if it lies inside the range, else its middle);\n"
"                      an FRF without a fold there starts a search of the\n"
"                      range (fold counts at 9, then 17 values) for a value\n"
"                      with folds, whose folds are then continued\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system'); NAME\n"
"                      may be one of its \"parameters\"\n"
"  --set NAME=VALUE, --preset NAME   model settings (in order)\n"
"  --harmonics H       harmonics (default 1)\n"
"  --omega W0:W1       Omega range of the start FRF, W0 > 0 (default: the\n"
"                      model's range, see isocont models)\n"
"  --ds X, --ds-max X  steps of the fold continuation (default 0.01, 0.05)\n"
"  --max-points N      per curve and direction (default 2000)\n"
"  --omega-max W       stop a fold that escapes beyond this Omega (default 20)\n"
"  --csv FILE          rows curve,param,Omega,A1,cusp\n"
"  --json FILE|-       JSON {\"curves\": [{\"points\": [...]}], \"cusps\": [...]}\n"
"  --plot FILE         Omega_fold and A1 vs NAME, cusps marked\n"
"  --quiet             no summary\n"
"\n"
"Example: isocont folds duffing --set zeta=0.05 --param F --range 0.001:0.2\n"
"Exit status: 0 ok, 1 bad input, 2 a curve stopped early, 3 I/O error,\n"
"130/143 SIGINT/SIGTERM (the map stops after the current point and writes\n"
"the curves traced so far; a second signal kills).\n"
"Files go to a temporary .NAME.XXXXXX beside them and are renamed when\n"
"complete: no truncated file is ever left.\n");
}

/* SIGINT/SIGTERM stop the map after the current point (the curves so far
 * are kept); on a terminal, the points so far every 50 points. */
static int
folds_progress (size_t done, size_t total, void *data)
{
  cmap_progress *p = data;
  if (p->tty && done > 0 && done % 50 == 0)
    {
      fprintf (stderr, "\r  folds: %zu fold-curve points (budget %zu)   ",
               done, total);
      p->last = p->t0 + 1.0; /* cmap_progress_end clears the line */
    }
  return cli_progress_stop ();
}

static json_t *
jpt (const iso_map_fold_point *p)
{
  json_t *o = json_object ();
  json_object_set_new (o, "param", isfinite (p->param) ? json_real (p->param) : json_null ());
  json_object_set_new (o, "Omega", isfinite (p->Omega) ? json_real (p->Omega) : json_null ());
  json_object_set_new (o, "A1", isfinite (p->A1) ? json_real (p->A1) : json_null ());
  return o;
}

static int
folds_json (const char *path, const iso_map_folds_result *r, const char *model,
            size_t nh, char *err, size_t errlen)
{
  json_t *root = json_object (), *curves = json_array (), *cusps = json_array ();
  size_t c, i;
  json_object_set_new (root, "model", json_string (model));
  json_object_set_new (root, "param", json_string (r->param));
  json_object_set_new (root, "range", json_pack ("[f, f]", r->q0, r->q1));
  json_object_set_new (root, "start", json_real (r->qstart));
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) nh));
  json_object_set_new (root, "folds_at_start",
                       json_integer ((json_int_t) r->nfolds_start));
  /* the search for folds when the start FRF has none (doc/methods.md) */
  json_object_set_new (root, "traced_from", isfinite (r->qtrace)
                                                ? json_real (r->qtrace)
                                                : json_null ());
  json_object_set_new (root, "folds_traced",
                       json_integer ((json_int_t) r->nfolds_trace));
  {
    json_t *scan = json_array ();
    for (i = 0; i < r->nscan; i++)
      json_array_append_new (scan, json_pack ("{s:f, s:i}", "param",
                                              r->scan_param[i], "folds",
                                              r->scan_nfolds[i]));
    json_object_set_new (root, "scan", scan);
  }
  json_object_set_new (root, "note", json_string (r->note));
  for (c = 0; c < r->ncurves; c++)
    {
      json_t *o = json_object (), *pts = json_array ();
      for (i = 0; i < r->curves[c].npoints; i++)
        json_array_append_new (pts, jpt (&r->curves[c].points[i]));
      json_object_set_new (o, "points", pts);
      json_object_set_new (o, "status",
                           json_string (iso_strerror (r->curves[c].status)));
      json_array_append_new (curves, o);
    }
  for (i = 0; i < r->ncusps; i++)
    json_array_append_new (cusps, jpt (&r->cusps[i]));
  json_object_set_new (root, "curves", curves);
  json_object_set_new (root, "cusps", cusps);
  json_object_set_new (root, "time_s", json_real (r->time_s));
  json_object_set_new (root, "status",
                       json_string (cli_interrupted () ? "interrupted"
                                    : r->status == CONT_OK
                                        ? "ok"
                                        : iso_strerror (r->status)));
  return cli_json_save (root, path, JSON_INDENT (1) | JSON_REAL_PRECISION (12), err,
                        errlen);
}

static int
folds_csv (const char *path, const iso_map_folds_result *r, char *err,
           size_t errlen)
{
  cli_atomic a;
  FILE *fp = cli_open_atomic (path, &a, err, errlen);
  size_t c, i;
  if (fp == NULL)
    return -1;
  fprintf (fp, "curve,%s,Omega,A1,cusp\n", r->param);
  for (c = 0; c < r->ncurves; c++)
    for (i = 0; i < r->curves[c].npoints; i++)
      {
        const iso_map_fold_point *p = &r->curves[c].points[i];
        fprintf (fp, "%zu,%.12g,%.12g,%.12g,%d\n", c, p->param, p->Omega, p->A1,
                 p->cusp);
      }
  if (cli_commit_atomic (&a, 1) != 0)
    {
      snprintf (err, errlen, "%s", a.err);
      return -1;
    }
  return 0;
}

static int
folds_plot (const char *image, const iso_map_folds_result *r, const char *model,
            char *err, size_t errlen)
{
  int svg, rendered, k, st;
  char *script = cmap_script_path (image, &svg);
  cli_atomic a;
  FILE *fp;
  size_t c, i;
  if (script == NULL)
    {
      snprintf (err, errlen, "bad --plot name");
      return -1;
    }
  fp = cli_open_atomic (script, &a, err, errlen);
  if (fp == NULL)
    {
      free (script);
      return -1;
    }
  fprintf (fp, "# isocont folds: fold curves of %s in %s\n", model, r->param);
  cmap_terminal (fp, image, svg, 1100, 480);
  fprintf (fp, "$F << EOD\n");
  for (c = 0; c < r->ncurves; c++)
    {
      for (i = 0; i < r->curves[c].npoints; i++)
        fprintf (fp, "%.10g %.10g %.10g\n", r->curves[c].points[i].param,
                 r->curves[c].points[i].Omega, r->curves[c].points[i].A1);
      fprintf (fp, "\n");
    }
  fprintf (fp, "NaN NaN NaN\nEOD\n$C << EOD\n");
  for (i = 0; i < r->ncusps; i++)
    fprintf (fp, "%.10g %.10g %.10g\n", r->cusps[i].param, r->cusps[i].Omega,
             r->cusps[i].A1);
  fprintf (fp, "NaN NaN NaN\nEOD\n");
  fprintf (fp, "set multiplot layout 1,2 title 'fold curves (jump-region "
           "boundary) of %s'\nset xlabel '%s'\nset key top left\nset grid\n",
           model, r->param);
  for (k = 0; k < 2; k++)
    fprintf (fp, "set ylabel '%s'\nplot $F using 1:%d with lines lw 2 title "
             "'fold', $C using 1:%d with points pt 7 ps 1.5 title 'cusp'\n",
             k == 0 ? "{/Symbol W}_{fold}" : "A1 at the fold", k + 2, k + 2);
  fprintf (fp, "unset multiplot\n");
  st = cli_plot_finish (&a, script, image, &rendered, err, errlen);
  free (script);
  return st;
}

/* The search for folds of the summary: the note and the fold count at
 * every scanned value ("(failed)" where the FRF stopped without one). */
static void
folds_print_search (const iso_map_folds_result *r)
{
  size_t i;
  if (r->nscan == 0)
    return;
  printf ("  %s\n  FRF fold counts at %s =", r->note, r->param);
  for (i = 0; i < r->nscan; i++)
    {
      if (r->scan_nfolds[i] < 0)
        printf (" %.6g: failed", r->scan_param[i]);
      else
        printf (" %.6g: %d", r->scan_param[i], r->scan_nfolds[i]);
      printf ("%s", i + 1 < r->nscan ? "," : "\n");
    }
}

/* --range A:B, A < B: the range of the parameter (double[2] dst) */
static int
opt_range (const cli_args *A, const cli_opt *o, const char *v,
           const char *word)
{
  double *q = o->dst;
  const char *colon = strchr (v, ':');
  char buf[64];
  (void) word;
  if (colon == NULL || (size_t) (colon - v) >= sizeof buf)
    {
      cli_args_error (A, "--range: expected A:B", NULL);
      return CLI_EUSAGE;
    }
  memcpy (buf, v, (size_t) (colon - v));
  buf[colon - v] = '\0';
  if (cli_parse_double (buf, "--range", &q[0]) != 0
      || cli_parse_double (colon + 1, "--range", &q[1]) != 0)
    return CLI_EUSAGE;
  if (!(q[0] < q[1]))
    {
      cli_args_error (A, "--range: need A < B", NULL);
      return CLI_EUSAGE;
    }
  return CLI_OK;
}

int
cli_folds (int argc, char **argv)
{
  const char *model = NULL, *param = NULL, *csv = NULL, *json = NULL;
  const char *plot = NULL, *model_file = NULL;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0, c, i;
  double q0 = NAN, q1 = NAN, qs = NAN;
  int quiet = 0, ret = CLI_OK, st, omega_set = 0, ds_set = 0;
  iso_map_folds_params par = iso_map_folds_params_default ();
  iso_map_folds_result *r = NULL;
  iso_model *m = NULL;
  cmap_progress prog;
  char err[512];

  gsl_set_error_handler_off ();
  par.map.omega_start = 0.01;
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    double q[2] = { NAN, NAN };
    cli_omega_range R = { &par.map.omega_start, &par.map.omega_end, NULL };
    const cli_opt opt[] = {
      { "--param", NULL, 0, cli_opt_str, &param, NULL, 0, 0, NULL, NULL },
      { "--range", NULL, 0, opt_range, q, NULL, 0, 0, NULL, NULL },
      { "--start", NULL, 0, cli_opt_double, &qs, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, cli_opt_size, &par.map.nh, NULL, 1,
        CLI_MAX_HARMONICS, NULL,
        NULL },
      { "--omega-max", NULL, 0, cli_opt_positive, &par.omega_max, NULL, 0, 0,
        NULL, NULL },
      { "--omega", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &omega_set },
      { "--ds-max", NULL, 0, cli_opt_positive, &par.ds_max, NULL, 0, 0, NULL,
        &ds_set },
      { "--ds", NULL, 0, cli_opt_positive, &par.ds, NULL, 0, 0, NULL,
        &ds_set },
      { "--max-points", NULL, 0, cli_opt_size, &par.max_points, NULL, 1, 0,
        NULL, NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, &plot, &quiet };
    const cli_args A = { "folds", folds_usage, opt, sizeof opt / sizeof opt[0],
                         &model, 1, NULL, CLI_ARGS_HINT,
                         &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        free (set);
        return CLI_OK;
      }
    if (st != CLI_OK)
      goto usage_err;
    q0 = q[0];
    q1 = q[1];
  }
  if (model == NULL && model_file != NULL)
    model = "system";
  if (model == NULL || param == NULL || !isfinite (q0))
    {
      fprintf (stderr, "isocont folds: need MODEL, --param NAME and --range "
               "A:B (see isocont folds --help)\n");
      goto usage_err;
    }
  m = cli_open_model ("folds", model, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (!omega_set) /* the model's range: its resonance */
    cli_model_range (iso_model_type_of (m), &par.map.omega_start,
                     &par.map.omega_end);
  if (nsys_of_type (iso_model_type_of (m)) != NULL)
    {
      /* a system file: its range, samples and scales, as for isocont frf
       * (doc/systems.md, "Automatic continuation scaling") */
      const iso_model_type *T = iso_model_type_of (m);
      double xr, wr;
      if (!omega_set && T->default_range[1] > T->default_range[0])
        {
          par.map.omega_start = T->default_range[0];
          par.map.omega_end = T->default_range[1];
        }
      par.map.frf.nh = par.map.nh;
      par.map.frf.omega_start = par.map.omega_start;
      par.map.frf.omega_end = par.map.omega_end;
      if (!ds_set && cli_system_scale (m, &par.map.frf, &xr, &wr))
        {
          par.ds *= xr;
          par.ds_max *= xr;
          par.map.eps_event *= xr;
        }
      else if (ds_set)
        cli_system_samples (m, &par.map.frf);
    }
  cli_harmonic_set_note ("folds", m, par.map.frf.flags);
  cmap_progress_init (&prog, "folds", quiet);
  par.progress = folds_progress;
  par.progress_data = &prog;
  st = iso_map_folds (m, param, q0, q1, qs, &par, &r);
  cmap_progress_end (&prog);
  if (r == NULL)
    {
      fprintf (stderr, "isocont folds: %s\n", iso_strerror (st));
      ret = CLI_EUSAGE;
      goto out;
    }
  if (st == ISO_EUNKNOWN || st == CONT_EINVAL)
    {
      fprintf (stderr, "isocont folds: %s\n", iso_map_folds_message (r));
      goto usage_err;
    }
  if (st != CONT_OK && !(st == CONT_ESTOPPED && cli_interrupted ()))
    {
      fprintf (stderr, "isocont folds: %s\n", iso_map_folds_message (r));
      ret = CLI_ENUMERIC;
    }
  if (!quiet && !(json && strcmp (json, "-") == 0))
    {
      printf ("%s: FRF at %s = %g has %zu fold(s); %zu fold curve(s) in %s "
              "[%g, %g] (%.3f s)\n", model, param, r->qstart, r->nfolds_start,
              r->ncurves, param, q0, q1, r->time_s);
      folds_print_search (r);
      for (c = 0; c < r->ncurves; c++)
        {
          const iso_map_fold_curve *cv = &r->curves[c];
          double lo = HUGE_VAL, hi = -HUGE_VAL;
          for (i = 0; i < cv->npoints; i++)
            {
              lo = fmin (lo, cv->points[i].param);
              hi = fmax (hi, cv->points[i].param);
            }
          printf ("  curve %zu: %zu points, %s in [%.8g, %.8g], ends at "
                  "(%s = %.8g, Omega = %.8g) and (%.8g, %.8g)%s\n", c,
                  cv->npoints, param, lo, hi, param, cv->points[0].param,
                  cv->points[0].Omega, cv->points[cv->npoints - 1].param,
                  cv->points[cv->npoints - 1].Omega,
                  cv->status == CONT_OK ? "" : " (stopped early)");
        }
      for (i = 0; i < r->ncusps; i++)
        printf ("  cusp: %s = %.10g, Omega = %.10g, A1 = %.10g (the jump "
                "disappears here)\n", param, r->cusps[i].param,
                r->cusps[i].Omega, r->cusps[i].A1);
      if (r->ncusps == 0)
        printf ("  no cusp in the range\n");
    }
  err[0] = '\0';
  if (csv && (cli_parent_dir_ok (csv, err, sizeof err) != 0
              || folds_csv (csv, r, err, sizeof err) != 0))
    {
      fprintf (stderr, "isocont folds: cannot write %s%s%s\n", csv,
               err[0] ? ": " : "", err);
      ret = CLI_EIO;
    }
  err[0] = '\0';
  if (json && ((strcmp (json, "-") != 0 && cli_parent_dir_ok (json, err, sizeof err) != 0)
               || folds_json (json, r, model, par.map.nh, err, sizeof err)
                      != 0))
    {
      fprintf (stderr, "isocont folds: cannot write %s%s%s\n", json,
               err[0] ? ": " : "", err);
      ret = CLI_EIO;
    }
  err[0] = '\0';
  if (plot && (cli_parent_dir_ok (plot, err, sizeof err) != 0
               || folds_plot (plot, r, model, err, sizeof err) != 0))
    {
      fprintf (stderr, "isocont folds: cannot write %s%s%s\n", plot,
               err[0] ? ": " : "", err);
      ret = CLI_EIO;
    }
  if (cli_interrupted () && ret != CLI_EIO)
    {
      /* the map stopped after the current point: the curves so far */
      size_t npts = 0;
      for (c = 0; c < r->ncurves; c++)
        npts += r->curves[c].npoints;
      ret = cli_interrupt_exit ("folds", npts, "fold-curve points");
    }
  goto out;
usage_err:
  ret = CLI_EUSAGE;
out:
  iso_map_folds_free (r);
  cli_close_model (m, owned);
  free (set);
  return ret;
}
