/* cli/cmd_backbone.c -- "isocont backbone": the backbone curve (nonlinear
 * mode) of a model by the extended periodic motion concept, with the modal
 * damping ratio vs amplitude (iso_backbone_run; doc/methods.md, "Backbone
 * curves and nonlinear modes"). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "args.h"
#include "cli.h"
#include "nsys.h"
#include "iso_cont.h"
#include "out.h"

static void
backbone_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont backbone MODEL [--mode N] [--range A0:A1] [options]\n"
"       isocont backbone system --model FILE.json --range A0:A1 [options]\n"
"\n"
"The nonlinear mode N of MODEL: its free periodic oscillation continued in\n"
"amplitude by harmonic balance (the excitation removed), with the extended\n"
"periodic motion concept for damped and friction systems: a negative\n"
"mass-proportional damping -xi M q' cancels the dissipation, and the modal\n"
"damping ratio D = xi / (2 Omega) is reported vs amplitude; for a\n"
"conservative model xi = 0 and the curve is the backbone of the undamped\n"
"free oscillation (doc/methods.md, \"Backbone curves and nonlinear modes\").\n"
"Base-excited models oscillate in their relative coordinate.\n"
"\n"
"  --mode N            mode of the linearisation at rest (default 1)\n"
"  --dof NAME|I        DOF whose first harmonic is the amplitude (system\n"
"                      files: a DOF name; default the first DOF)\n"
"  --range A0:A1       its amplitude range, 0 < A0 < A1, in the DOF's units\n"
"                      (default 0.01:1; required for system files)\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system')\n"
"  --set NAME=VALUE, --preset NAME   model settings (in order)\n"
"  --harmonics H       highest harmonic (default 7)\n"
"  --samples N         AFT samples per period\n"
"  --harmonic-set all|odd   harmonic set (default: the one the model needs)\n"
"  --ds X, --ds-max X  arclength steps (default 0.02, 0.1)\n"
"  --max-points N      bound on points (default 2000)\n"
"  --csv FILE          rows Omega,amplitude,A1,xmax,xi,damping_ratio\n"
"  --json FILE|-       JSON {\"points\": [{Omega, A1, xmax, damping_ratio}]}\n"
"  --plot FILE.png|FILE.svg   A1 vs Omega and the damping ratio vs A1\n"
"  --quiet             no summary\n"
"\n"
"A1 is the first-harmonic amplitude of the DOF, divided by Zhat for base-\n"
"excited built-in models (as frf's A1), so it overlays the FRF (frf\n"
"--backbone).\n"
"Example: isocont backbone duffing --set zeta=0 --range 0.01:2\n"
"Exit status: 0 ok, 1 bad input, 2 the curve stopped before A1 (the points\n"
"computed are still written), 3 I/O error.\n");
}

static int
bb_csv (const char *path, const iso_backbone_result *r, char *err,
        size_t errlen)
{
  cli_atomic at;
  FILE *fp = cli_open_atomic (path, &at, err, errlen);
  size_t i;
  if (fp == NULL)
    return -1;
  fprintf (fp, "Omega,amplitude,A1,xmax,xi,damping_ratio\n");
  for (i = 0; i < r->npoints; i++)
    fprintf (fp, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", r->Omega[i],
             r->amp[i], r->A1[i], r->xmax[i], r->xi[i],
             r->damping_ratio[i]);
  return cli_commit_atomic (&at, 1) == 0 ? 0 : -1;
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

static int
bb_json (const char *path, const iso_model *m, const iso_backbone_params *P,
         const iso_backbone_result *r, char *err, size_t errlen)
{
  json_t *root = json_object (), *arr = json_array ();
  size_t i;
  int st;
  json_object_set_new (root, "model",
                       json_string (iso_model_type_of (m)->name));
  json_object_set_new (root, "mode", json_integer ((json_int_t) P->mode));
  json_object_set_new (root, "dof", json_integer ((json_int_t) P->dof));
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) P->nh));
  json_object_set_new (root, "range", json_pack ("[f, f]", P->a0, P->a1));
  json_object_set_new (root, "omega_linear", jnum (r->omega_lin));
  json_object_set_new (root, "npoints", json_integer ((json_int_t)
                                                      r->npoints));
  for (i = 0; i < r->npoints; i++)
    {
      json_t *o = json_object ();
      json_object_set_new (o, "Omega", jnum (r->Omega[i]));
      json_object_set_new (o, "A1", jnum (r->A1[i]));
      json_object_set_new (o, "xmax", jnum (r->xmax[i]));
      json_object_set_new (o, "damping_ratio", jnum (r->damping_ratio[i]));
      json_object_set_new (o, "amplitude", jnum (r->amp[i]));
      json_object_set_new (o, "xi", jnum (r->xi[i]));
      json_array_append_new (arr, o);
    }
  json_object_set_new (root, "points", arr);
  json_object_set_new (root, "time_s", json_real (r->time_s));
  json_object_set_new (root, "status", json_string (
      r->status == CONT_OK ? "ok" : iso_strerror (r->status)));
  json_object_set_new (root, "message", json_string (r->message));
  st = cli_json_write (root, path, JSON_INDENT (2) | JSON_PRESERVE_ORDER
                                       | JSON_REAL_PRECISION (12),
                       err, errlen);
  json_decref (root);
  return st;
}

static int
bb_plot (const char *image, const iso_model *m, const iso_backbone_result *r,
         size_t nh, int *rendered, char *err, size_t errlen)
{
  const char *dot = strrchr (image, '.');
  char script[4096], xl[256], yl[256];
  cli_atomic at;
  FILE *fp;
  size_t i;
  int st;
  if (dot == NULL || (size_t) (dot - image) + 4 > sizeof script)
    {
      snprintf (err, errlen, "--plot: bad name '%s'", image);
      return -1;
    }
  memcpy (script, image, (size_t) (dot - image));
  strcpy (script + (dot - image), ".gp");
  if ((fp = cli_open_atomic (script, &at, err, errlen)) == NULL)
    return -1;
  cli_frf_labels (m, xl, yl, sizeof xl);
  fprintf (fp, "# gnuplot script written by isocont backbone %s\n"
               "set encoding utf8\n", iso_model_type_of (m)->name);
  if (strcmp (dot, ".svg") == 0)
    fprintf (fp, "set terminal svg size 900,700 dynamic enhanced font "
                 "'Sans,12'\n");
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 900,700 enhanced font "
                 "'Sans,11'\n} else {\n  set terminal png size 900,700\n}\n");
  cli_gnuplot_output (fp, image);
  fprintf (fp, "$bb << EOD\n");
  for (i = 0; i < r->npoints; i++)
    fprintf (fp, "%.10g %.10g %.10g\n", r->Omega[i], r->A1[i],
             r->damping_ratio[i]);
  fprintf (fp, "EOD\nset multiplot layout 2,1 title '%s backbone, H = %zu' "
               "noenhanced\nset grid\nset key off\n"
               "set xlabel '%s'\nset ylabel '%s'\n"
               "plot $bb using 1:2 with lines lw 2 lc rgb '#9467bd'\n"
               "set xlabel '%s'\nset ylabel 'modal damping ratio D = ξ/(2Ω)'\n"
               "plot $bb using 2:3 with lines lw 2 lc rgb '#d62728'\n"
               "unset multiplot\n",
           iso_model_type_of (m)->name, nh, xl, yl, yl);
  st = cli_plot_finish (&at, script, image, rendered, err, errlen);
  return st;
}

int
cli_backbone_overlay (const iso_model *m, size_t nh, double amax, double w0,
                      double w1, cli_plot_extra *ex, double **buf)
{
  iso_backbone_params P = iso_backbone_params_default ();
  iso_backbone_result *r = NULL;
  size_t iz = iso_model_pindex (m, "Zhat"), i;
  double norm = 1.0;
  int st;
  *buf = NULL;
  if (iso_model_type_of (m)->base_excited && iz != (size_t) -1)
    norm = iso_model_p (m)[iz];
  P.nh = nh;
  P.a1 = 1.2 * amax * norm;
  P.a0 = 1e-3 * P.a1;
  P.cont.ds = 0.02 * P.a1;
  P.cont.ds_max = 0.05 * P.a1;
  P.cont.ds_min = 1e-10 * P.a1;
  st = iso_backbone_run (m, &P, &r);
  if (r == NULL || r->npoints == 0)
    {
      iso_backbone_result_free (r);
      return st == CONT_OK ? CONT_ENOCONV : st;
    }
  *buf = malloc (2 * r->npoints * sizeof **buf);
  if (*buf == NULL)
    {
      iso_backbone_result_free (r);
      return CONT_ENOMEM;
    }
  for (i = 0; i < r->npoints; i++)
    {
      int in = r->Omega[i] >= w0 && r->Omega[i] <= w1;
      (*buf)[i] = r->Omega[i];
      (*buf)[r->npoints + i] = in ? r->A1[i] : NAN;
    }
  ex->nover = r->npoints;
  ex->over_x = *buf;
  ex->over_y = *buf + r->npoints;
  ex->over_title = "backbone";
  iso_backbone_result_free (r);
  return st;
}

int
cli_backbone (int argc, char **argv)
{
  const char *model_name = NULL, *csv = NULL, *json = NULL, *plot = NULL;
  const char *model_file = NULL, *dofname = NULL;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0;
  int quiet = 0, ret = CLI_OK, st, range_set = 0, rendered = 0;
  iso_backbone_params par = iso_backbone_params_default ();
  iso_model *m = NULL;
  iso_backbone_result *r = NULL;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--mode", NULL, 0, cli_opt_size, &par.mode, NULL, 1, 0,
        "--mode must be >= 1", NULL },
      { "--dof", NULL, 0, cli_opt_str, &dofname, NULL, 0, 0, NULL, NULL },
      { "--range", NULL, 0, cli_opt_range, &par.a0, &par.a1, 0, 0, NULL,
        &range_set },
      { "--harmonics", NULL, 0, cli_opt_size, &par.nh, NULL, 1, 0,
        "--harmonics must be >= 1", NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.nt, NULL, 0, 0, NULL, NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.flags,
        (void *) cli_choice_hbset, 0, 0,
        "--harmonic-set: 'all' or 'odd', not '%s'", NULL },
      { "--plot", NULL, 0, cli_opt_image, &plot, NULL, 0, 0,
        "--plot: '%s' must end in .png or .svg", NULL },
      { "--ds-max", NULL, 0, cli_opt_positive, &par.cont.ds_max, NULL, 0, 0,
        "--ds-max must be > 0", NULL },
      { "--ds", NULL, 0, cli_opt_positive, &par.cont.ds, NULL, 0, 0,
        "--ds must be > 0", NULL },
      { "--max-points", NULL, 0, cli_opt_size, &par.cont.max_points, NULL, 1,
        0, "--max-points must be >= 1", NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "backbone", backbone_usage, opt,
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
  if (range_set && !(par.a0 > 0))
    {
      fprintf (stderr, "isocont backbone: --range needs 0 < A0 < A1\n");
      goto usage_err;
    }
  if (par.cont.ds > par.cont.ds_max)
    par.cont.ds = par.cont.ds_max;
  m = cli_open_model ("backbone", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (nsys_of_type (iso_model_type_of (m)) != NULL && !range_set)
    {
      fprintf (stderr, "isocont backbone: a system file needs --range A0:A1 "
               "(in the units of its DOFs)\n");
      goto usage_err;
    }
  if (dofname != NULL)
    {
      const nsys *S = nsys_of_type (iso_model_type_of (m));
      size_t i, n = iso_model_system (m)->ndof;
      char *end;
      unsigned long v = strtoul (dofname, &end, 10);
      par.dof = (*end == '\0' && end != dofname) ? (size_t) v : n;
      for (i = 0; S != NULL && i < n && par.dof == n; i++)
        if (strcmp (S->dof_names[i], dofname) == 0)
          par.dof = i;
      if (par.dof >= n)
        {
          fprintf (stderr, "isocont backbone: --dof '%s' is not a DOF of the "
                   "model (%zu DOFs)\n", dofname, n);
          goto usage_err;
        }
    }
  if (par.mode > iso_model_system (m)->ndof)
    {
      fprintf (stderr, "isocont backbone: --mode %zu: the model has %zu "
               "DOFs\n", par.mode, iso_model_system (m)->ndof);
      goto usage_err;
    }
  st = iso_backbone_run (m, &par, &r);
  if (r == NULL)
    {
      fprintf (stderr, "isocont backbone: %s\n", iso_strerror (st));
      ret = st == CONT_EINVAL ? CLI_EUSAGE : CLI_ENUMERIC;
      goto out;
    }
  if (st == ISO_EPARAM && r->npoints == 0)
    {
      fprintf (stderr, "isocont backbone: %s\n", r->message);
      ret = CLI_EUSAGE;
      goto out;
    }
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont backbone: %s; keeping the %zu points "
               "computed\n", r->message, r->npoints);
      ret = CLI_ENUMERIC;
    }
  if (csv && bb_csv (csv, r, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont backbone: %s\n", err);
      ret = CLI_EIO;
    }
  if (json && bb_json (json, m, &par, r, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont backbone: %s\n", err);
      ret = CLI_EIO;
    }
  if (plot && bb_plot (plot, m, r, par.nh, &rendered, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont backbone: %s\n", err);
      ret = CLI_EIO;
    }
  if (!quiet && r->npoints > 0)
    {
      FILE *o = (json && strcmp (json, "-") == 0) ? stderr : stdout;
      size_t k = r->npoints - 1;
      fprintf (o, "%s: backbone of mode %zu, %zu points, H = %zu, %.3g s\n"
               "  linearised Omega = %.10g\n"
               "  at amplitude %.6g: Omega = %.10g, A1 = %.10g, damping "
               "ratio %.6g\n  at amplitude %.6g: Omega = %.10g, A1 = %.10g, "
               "damping ratio %.6g\n", iso_model_type_of (m)->name, par.mode,
               r->npoints, par.nh, r->time_s, r->omega_lin, r->amp[0],
               r->Omega[0], r->A1[0], r->damping_ratio[0], r->amp[k],
               r->Omega[k], r->A1[k], r->damping_ratio[k]);
    }
out:
  iso_backbone_result_free (r);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
