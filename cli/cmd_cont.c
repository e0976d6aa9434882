/* cli/cmd_cont.c -- "isocont cont": the periodic response at a fixed
 * frequency continued in any model parameter, through its folds, with
 * stability and Floquet multipliers (iso_cont_run; doc/methods.md,
 * "Continuation in a model parameter"). */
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

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void
cont_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont cont MODEL --param NAME --range A:B (--omega W | --hz F)\n"
"                    [options]\n"
"       isocont cont system --model FILE.json --param NAME --range A:B ...\n"
"\n"
"Continues the periodic response of MODEL at a fixed excitation frequency\n"
"in the parameter NAME from A to B by harmonic balance and pseudo-arclength\n"
"continuation, through any number of folds (where the response jumps as NAME\n"
"is varied), with Floquet stability at every point, the folds in NAME,\n"
"branch points, stability changes (PD, NS) and the maxima of A1 along the\n"
"branch (doc/methods.md, \"Continuation in a model parameter\").\n"
"\n"
"  --param NAME        a dimensionless group or a physical parameter of the\n"
"                      model (F, Zhat, Z, xi, Fs, m, ...; see isocont models),\n"
"                      or one of a system file's \"parameters\"; a physical\n"
"                      parameter is mapped onto the groups at every step\n"
"  --range A:B         its range, A < B (any finite values); the branch\n"
"                      starts at A\n"
"  --omega W           the fixed Omega = omega/omega0 (W > 0)\n"
"  --hz F              instead: a fixed physical frequency in Hz, Omega =\n"
"                      2 pi F / omega0(NAME) (omega0 follows NAME when it\n"
"                      is a mass or a stiffness; system files: rad per time\n"
"                      unit of the file)\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system')\n"
"  --set NAME=VALUE, --preset NAME   model settings (in order)\n"
"  --harmonics H       highest harmonic (default 7)\n"
"  --samples N         AFT samples per period (default: alias-free for cubics)\n"
"  --harmonic-set all|odd   harmonic set (default: the one the model needs)\n"
"  --stability hill|variational|monodromy|none   Floquet method (default\n"
"                      hill)\n"
"  --multipliers       add the Floquet multipliers of every point to the CSV\n"
"                      (mu<i>_re, mu<i>_im) and the JSON points, and the\n"
"                      critical one (nearest the unit circle) to every event\n"
"  --coeffs            add the harmonic coefficients to the CSV\n"
"  --csv FILE          one row per point: param,Omega,A1,phase_deg,xmax,\n"
"                      stable,event\n"
"  --json FILE|-       JSON as frf's, plus \"param\": NAME and the points,\n"
"                      folds and events each with param, Omega, A1\n"
"  --plot FILE.png|FILE.svg   A1 vs NAME, stable solid, unstable dashed,\n"
"                      folds marked (gnuplot script beside it)\n"
"  --ds X, --ds-max X  initial and largest arclength step (the weight of\n"
"                      NAME in the arclength is 1 / (B - A))\n"
"  --max-points N      bound on continuation points (default 2000)\n"
"  --quiet             no summary\n"
"\n"
"Example: isocont cont duffing --set zeta=0.05 --param F --range 0.01:0.8 "
"--omega 1.5\n"
"Exit status: 0 ok, 1 bad input, 2 the continuation stopped before B (the\n"
"points computed are still written), 3 I/O error, 130/143 interrupted.\n");
}

/* --range A:B with any finite A < B (double[2] dst). */
static int
cont_opt_range (const cli_args *A, const cli_opt *o, const char *val,
                const char *word)
{
  double *q = o->dst;
  char *end;
  const char *colon = strchr (val, ':');
  (void) word;
  q[0] = strtod (val, &end);
  if (colon == NULL || end != colon || !isfinite (q[0]))
    {
      cli_args_error (A, "--range: '%s' is not A:B (two numbers)", val);
      return CLI_EUSAGE;
    }
  q[1] = strtod (colon + 1, &end);
  if (*end != '\0' || end == colon + 1 || !isfinite (q[1]) || !(q[0] < q[1]))
    {
      cli_args_error (A, "--range: '%s' needs finite A < B", val);
      return CLI_EUSAGE;
    }
  return 0;
}

static int
cont_progress (size_t npoints, double q, double A1, void *data)
{
  (void) npoints;
  (void) q;
  (void) A1;
  (void) data;
  return cli_progress_stop ();
}

/* The multiplier of point i nearest the unit circle, or -1. */
static long
critical_mu (const iso_cont_result *r, size_t i)
{
  size_t k, best = 0;
  double d = INFINITY;
  if (r->nmu == 0)
    return -1;
  for (k = 0; k < r->nmu; k++)
    {
      double a = fabs (hypot (r->mu_re[i * r->nmu + k],
                              r->mu_im[i * r->nmu + k]) - 1.0);
      if (a < d)
        {
          d = a;
          best = k;
        }
    }
  return (long) (i * r->nmu + best);
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

/* A mark as {type?, param, Omega, A1, stable, critical_multiplier?}. */
static json_t *
cont_mark (const iso_cont_result *r, const iso_frf_mark *mk, int type,
           int mult)
{
  json_t *o = json_object ();
  long c;
  if (type)
    json_object_set_new (o, "type", json_string (cont_event_name (
                                        (cont_event) mk->type)));
  json_object_set_new (o, "param", jnum (mk->omega));
  json_object_set_new (o, "Omega", jnum (r->Omega[mk->index]));
  json_object_set_new (o, "A1", jnum (mk->A1));
  json_object_set_new (o, "stable", mk->stable < 0 ? json_null ()
                                                   : json_boolean (mk->stable));
  if (mult && (c = critical_mu (r, mk->index)) >= 0)
    json_object_set_new (o, "critical_multiplier",
                         json_pack ("{s:o, s:o, s:o}", "re",
                                    jnum (r->mu_re[c]), "im",
                                    jnum (r->mu_im[c]), "abs",
                                    jnum (hypot (r->mu_re[c],
                                                 r->mu_im[c]))));
  return o;
}

/* The point list of the JSON. */
static json_t *
cont_points (const iso_cont_result *r, int mult)
{
  const iso_frf_result *b = r->branch;
  json_t *arr = json_array ();
  size_t i, k;
  for (i = 0; i < b->npoints; i++)
    {
      json_t *o = json_object ();
      json_object_set_new (o, "param", jnum (b->omega[i]));
      json_object_set_new (o, "Omega", jnum (r->Omega[i]));
      json_object_set_new (o, "A1", jnum (b->A1[i]));
      json_object_set_new (o, "phase_deg", jnum (b->phase_deg[i]));
      json_object_set_new (o, "xmax", jnum (b->xmax[i]));
      json_object_set_new (o, "stable", b->stable[i] < 0
                                            ? json_null ()
                                            : json_boolean (b->stable[i]));
      json_object_set_new (o, "event", json_string (cli_point_label (b, i)));
      if (mult && r->nmu > 0)
        {
          json_t *mu = json_array ();
          for (k = 0; k < r->nmu; k++)
            json_array_append_new (mu, json_pack (
                "[o, o]", jnum (r->mu_re[i * r->nmu + k]),
                jnum (r->mu_im[i * r->nmu + k])));
          json_object_set_new (o, "multipliers", mu);
        }
      json_array_append_new (arr, o);
    }
  return arr;
}

/* The marks: peak, maxima, folds, bifurcations, unstable intervals. */
static void
cont_json_marks (json_t *root, const iso_cont_result *r, int mult)
{
  const iso_frf_result *b = r->branch;
  json_t *arr;
  size_t i;
  if (b->has_peak)
    {
      json_t *o = cont_mark (r, &b->peak, 0, 0);
      json_object_set_new (o, "exact", json_boolean (b->peak_exact));
      json_object_set_new (o, "at_range_end",
                           json_boolean (b->peak_at_range_end));
      json_object_set_new (root, "peak", o);
    }
  else
    json_object_set_new (root, "peak", json_null ());
  arr = json_array ();
  for (i = 0; i < b->nmaxima; i++)
    json_array_append_new (arr, cont_mark (r, &b->maxima[i], 0, 0));
  json_object_set_new (root, "maxima", arr);
  arr = json_array ();
  for (i = 0; i < b->nfolds; i++)
    json_array_append_new (arr, cont_mark (r, &b->folds[i], 0, mult));
  json_object_set_new (root, "folds", arr);
  arr = json_array ();
  for (i = 0; i < b->nbif; i++)
    json_array_append_new (arr, cont_mark (r, &b->bif[i], 1, mult));
  json_object_set_new (root, "bifurcations", arr);
  arr = json_array ();
  for (i = 0; i < b->nunstable; i++)
    json_array_append_new (arr, json_pack ("[o, o]", jnum (b->unstable[2 * i]),
                                           jnum (b->unstable[2 * i + 1])));
  json_object_set_new (root, "unstable", arr);
}

typedef struct
{
  const iso_model *m;
  const iso_cont_params *par;
  const char *stab, *model_file;
  double q0, q1, hz;
  unsigned nt, flags;
  int mult;
} cont_info;

static int
cont_json (const char *path, const cont_info *I, const iso_cont_result *r,
           char *err, size_t errlen)
{
  json_t *root = json_object (), *params = json_object ();
  const iso_model_type *T = iso_model_type_of (I->m);
  const double *p = iso_model_p (I->m);
  const char *const *pn = iso_model_pnames (I->m);
  const nsys *S = nsys_of_type (T);
  size_t i;
  int st;
  json_object_set_new (root, "model", json_string (T->name));
  if (S != NULL)
    {
      json_object_set_new (root, "output", json_string (S->out_name));
      json_object_set_new (root, "model_file", I->model_file
                                                   ? json_string (I->model_file)
                                                   : json_null ());
    }
  for (i = 1; i < iso_model_np (I->m); i++)
    json_object_set_new (params, pn[i], jnum (p[i]));
  json_object_set_new (root, "params", params);
  json_object_set_new (root, "harmonics",
                       json_integer ((json_int_t) I->par->frf.nh));
  json_object_set_new (root, "samples", json_integer ((json_int_t) I->nt));
  json_object_set_new (root, "harmonic_set",
                       json_string (I->flags == HB_ODD ? "odd" : "all"));
  json_object_set_new (root, "stability", json_string (I->stab));
  json_object_set_new (root, "param", json_string (r->param));
  json_object_set_new (root, "physical", json_boolean (r->physical));
  json_object_set_new (root, "range", json_pack ("[o, o]", jnum (I->q0),
                                                 jnum (I->q1)));
  json_object_set_new (root, "Omega", I->hz > 0 ? json_null ()
                                                : jnum (I->par->omega));
  json_object_set_new (root, "f_Hz", I->hz > 0 ? jnum (I->hz) : json_null ());
  json_object_set_new (root, "A1", json_string (
      S != NULL ? (S->normalise_base ? "first-harmonic amplitude of the "
                                       "output / Z"
                                     : "first-harmonic amplitude of the output")
      : T->base_excited ? "absolute transmissibility T_a"
                        : "first-harmonic amplitude |x1|"));
  json_object_set_new (root, "npoints",
                       json_integer ((json_int_t) r->branch->npoints));
  cont_json_marks (root, r, I->mult);
  json_object_set_new (root, "points", cont_points (r, I->mult));
  json_object_set_new (root, "time_s", json_real (r->branch->time_s));
  json_object_set_new (root, "status", json_string (
      r->branch->status == CONT_OK ? "ok"
      : (r->branch->status == CONT_ESTOPPED && cli_interrupted ())
          ? "interrupted"
          : iso_strerror (r->branch->status)));
  json_object_set_new (root, "message", json_string (r->branch->message));
  json_object_set_new (root, "warning",
                       json_string (iso_model_warning (I->m)));
  st = cli_json_write (root, path, JSON_INDENT (2) | JSON_PRESERVE_ORDER
                                       | JSON_REAL_PRECISION (12),
                       err, errlen);
  json_decref (root);
  return st;
}

static int
cont_csv (const char *path, const iso_cont_result *r, int mult, int coeffs,
          char *err, size_t errlen)
{
  const iso_frf_result *b = r->branch;
  cli_atomic at;
  FILE *fp = cli_open_atomic (path, &at, err, errlen);
  size_t i, k;
  if (fp == NULL)
    return -1;
  fprintf (fp, "param,Omega,A1,phase_deg,xmax,stable,event");
  for (k = 0; mult && k < r->nmu; k++)
    fprintf (fp, ",mu%zu_re,mu%zu_im", k + 1, k + 1);
  for (k = 0; coeffs && b->X && k < b->ncoef; k++)
    fprintf (fp, ",X%zu", k);
  fprintf (fp, "\n");
  for (i = 0; i < b->npoints; i++)
    {
      fprintf (fp, "%.12g,%.12g,%.12g,%.10g,%.12g,%d,%s", b->omega[i],
               r->Omega[i], b->A1[i], b->phase_deg[i], b->xmax[i],
               b->stable[i], cli_point_label (b, i));
      for (k = 0; mult && k < r->nmu; k++)
        fprintf (fp, ",%.12g,%.12g", r->mu_re[i * r->nmu + k],
                 r->mu_im[i * r->nmu + k]);
      for (k = 0; coeffs && b->X && k < b->ncoef; k++)
        fprintf (fp, ",%.12g", b->X[i * b->ncoef + k]);
      fprintf (fp, "\n");
    }
  if (cli_commit_atomic (&at, 1) != 0)
    {
      snprintf (err, errlen, "cannot write %s", path);
      return -1;
    }
  return 0;
}

/* The summary on o. */
static void
cont_summary (FILE *o, const cont_info *I, const iso_cont_result *r)
{
  const iso_frf_result *b = r->branch;
  size_t i;
  fprintf (o, "%s: %s continued over [%g, %g] at %s = %g: %zu points, H = "
           "%zu, %.3g s\n", iso_model_type_of (I->m)->name, r->param, I->q0,
           I->q1, I->hz > 0 ? "f (Hz)" : "Omega",
           I->hz > 0 ? I->hz : I->par->omega, b->npoints, I->par->frf.nh,
           b->time_s);
  for (i = 0; i < b->nfolds; i++)
    fprintf (o, "  fold at %s = %.10g, A1 = %.10g (Omega = %.10g)\n",
             r->param, b->folds[i].omega, b->folds[i].A1,
             r->Omega[b->folds[i].index]);
  for (i = 0; i < b->nbif; i++)
    fprintf (o, "  %s at %s = %.10g, A1 = %.10g\n",
             cont_event_name ((cont_event) b->bif[i].type), r->param,
             b->bif[i].omega, b->bif[i].A1);
  for (i = 0; i < b->nmaxima; i++)
    fprintf (o, "  maximum A1 = %.10g at %s = %.10g\n", b->maxima[i].A1,
             r->param, b->maxima[i].omega);
  for (i = 0; i < b->nunstable; i++)
    fprintf (o, "  unstable for %s in [%.10g, %.10g]\n", r->param,
             b->unstable[2 * i], b->unstable[2 * i + 1]);
}

/* Writes the outputs asked for; returns CLI_OK or CLI_EIO. */
static int
cont_outputs (const cont_info *I, const iso_cont_result *r, const char *csv,
              const char *json, const char *plot, int coeffs, int quiet)
{
  char err[512];
  int ret = CLI_OK, rendered = 0;
  if (csv && cont_csv (csv, r, I->mult, coeffs, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont cont: %s\n", err);
      ret = CLI_EIO;
    }
  if (json && cont_json (json, I, r, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont cont: %s\n", err);
      ret = CLI_EIO;
    }
  if (plot)
    {
      cli_run_info info;
      cli_plot_extra ex;
      char title[96];
      memset (&info, 0, sizeof info);
      memset (&ex, 0, sizeof ex);
      info.model = I->m;
      info.par = &I->par->frf;
      info.stability = I->stab;
      info.model_file = I->model_file;
      ex.cmd = "cont";
      ex.xname = r->param;
      snprintf (title, sizeof title, ", %s = %g", I->hz > 0 ? "f/Hz" : "Ω",
                I->hz > 0 ? I->hz : I->par->omega);
      ex.title_extra = title;
      if (cli_write_plot_ex (plot, &info, r->branch, &ex, &rendered, err,
                             sizeof err) != 0)
        {
          fprintf (stderr, "isocont cont: %s\n", err);
          ret = CLI_EIO;
        }
      else if (!rendered && !quiet)
        fprintf (stderr, "isocont cont: gnuplot not found; wrote the script "
                 "beside %s\n", plot);
    }
  return ret;
}

int
cli_cont (int argc, char **argv)
{
  const char *model_name = NULL, *csv = NULL, *json = NULL, *plot = NULL;
  const char *model_file = NULL, *param = NULL;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0;
  int quiet = 0, coeffs = 0, mult = 0, ret = CLI_OK, st;
  int omega_set = 0, hz_set = 0, ds_set = 0, range_set = 0;
  double range[2] = { NAN, NAN }, hz = 0;
  iso_cont_params par = iso_cont_params_default ();
  iso_model *m = NULL;
  iso_cont_result *r = NULL;
  cont_info I;

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--param", NULL, 0, cli_opt_str, &param, NULL, 0, 0, NULL, NULL },
      { "--range", NULL, 0, cont_opt_range, range, NULL, 0, 0, NULL,
        &range_set },
      { "--omega", NULL, 0, cli_opt_positive, &par.omega, NULL, 0, 0,
        "--omega must be > 0", &omega_set },
      { "--hz", NULL, 0, cli_opt_positive, &hz, NULL, 0, 0,
        "--hz must be > 0", &hz_set },
      { "--harmonics", NULL, 0, cli_opt_size, &par.frf.nh, NULL, 1, 0,
        "--harmonics must be >= 1", NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.frf.nt, NULL, 0, 0, NULL,
        NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.frf.flags,
        (void *) cli_choice_hbset, 0, 0,
        "--harmonic-set: 'all' or 'odd', not '%s'", NULL },
      { "--stability", NULL, 0, cli_opt_choice, &par.frf.stability,
        (void *) cli_choice_stability, 0, 0,
        "--stability: hill, variational, monodromy or none, not '%s'", NULL },
      { "--plot", NULL, 0, cli_opt_image, &plot, NULL, 0, 0,
        "--plot: '%s' must end in .png or .svg", NULL },
      { "--ds-max", NULL, 0, cli_opt_positive, &par.frf.cont.ds_max, NULL, 0,
        0, "--ds-max must be > 0", &ds_set },
      { "--ds", NULL, 0, cli_opt_positive, &par.frf.cont.ds, NULL, 0, 0,
        "--ds must be > 0", &ds_set },
      { "--max-points", NULL, 0, cli_opt_size, &par.frf.cont.max_points,
        NULL, 1, 0, "--max-points must be >= 1", NULL },
      { "--multipliers", NULL, 1, cli_opt_flag, &mult, NULL, 0, 0, NULL,
        NULL },
      { "--coeffs", NULL, 1, cli_opt_flag, &coeffs, NULL, 0, 0, NULL, NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "cont", cont_usage, opt, sizeof opt / sizeof opt[0],
                         &model_name, 1, NULL, CLI_ARGS_HINT, &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        free (set);
        return CLI_OK;
      }
    if (st != CLI_OK)
      goto usage_err;
  }
  if (param == NULL || !range_set || omega_set + hz_set != 1)
    {
      fprintf (stderr, "isocont cont: need MODEL, --param NAME, --range A:B "
               "and one of --omega W or --hz F (see isocont cont --help)\n");
      goto usage_err;
    }
  if (par.frf.nt != 0 && par.frf.nt < 2 * par.frf.nh + 1)
    {
      fprintf (stderr, "isocont cont: --samples %zu is too few for H = %zu "
               "(need at least 2 H + 1 = %zu)\n", par.frf.nt, par.frf.nh,
               2 * par.frf.nh + 1);
      goto usage_err;
    }
  if (par.frf.cont.ds > par.frf.cont.ds_max)
    par.frf.cont.ds = par.frf.cont.ds_max;
  par.frf.store_coeffs = coeffs;
  par.q0 = range[0];
  par.q1 = range[1];
  m = cli_open_model ("cont", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  cli_harmonic_set_note ("cont", m, par.frf.flags);
  if (hz_set)
    {
      cli_units u;
      if (!cli_units_of (m, set, nset, 1, &u))
        {
          fprintf (stderr, "isocont cont: --hz needs a model with a natural "
                   "frequency in rad/s (physical settings or a system file)"
                   "\n");
          goto usage_err;
        }
      par.omega_phys = 2 * M_PI * hz;
    }
  if (!ds_set)
    cli_system_samples (m, &par.frf);
  memset (&I, 0, sizeof I);
  I.m = m;
  I.par = &par;
  I.model_file = model_file;
  I.q0 = par.q0;
  I.q1 = par.q1;
  I.hz = hz_set ? hz : 0;
  I.mult = mult;
  I.stab = par.frf.stability == ISO_FRF_STAB_MONODROMY     ? "monodromy"
           : par.frf.stability == ISO_FRF_STAB_VARIATIONAL ? "variational"
           : par.frf.stability == ISO_FRF_STAB_NONE        ? "none"
                                                           : "hill";
  st = iso_cont_run (m, param, &par, cont_progress, NULL, &r);
  if (r == NULL)
    {
      fprintf (stderr, "isocont cont: %s\n", iso_strerror (st));
      ret = st == CONT_EINVAL ? CLI_EUSAGE : CLI_ENUMERIC;
      goto out;
    }
  if (st == ISO_EUNKNOWN || (st == ISO_EPARAM && r->branch->npoints == 0)
      || st == CONT_ENOTSUP)
    {
      fprintf (stderr, "isocont cont: %s\n", r->branch->message);
      ret = CLI_EUSAGE;
      goto out;
    }
  if (st == CONT_ESTOPPED && cli_interrupted ())
    ret = CLI_EINTR;
  else if (st != CONT_OK)
    {
      fprintf (stderr, "isocont cont: %s; keeping the %zu points computed\n",
               r->branch->message, r->branch->npoints);
      ret = CLI_ENUMERIC;
    }
  I.flags = r->flags;
  I.nt = (unsigned) r->nt;
  {
    int wr = cont_outputs (&I, r, csv, json, plot, coeffs, quiet);
    if (wr != CLI_OK)
      ret = wr;
  }
  if (!quiet)
    cont_summary ((json && strcmp (json, "-") == 0) ? stderr : stdout, &I, r);
  if (ret == CLI_EINTR)
    ret = cli_interrupt_exit ("cont", r->branch->npoints, NULL);
out:
  iso_cont_result_free (r);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
