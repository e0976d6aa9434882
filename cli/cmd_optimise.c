/* cli/cmd_optimise.c -- "isocont optimise": NLopt optimisation of an
 * isolator design against transmissibility and phase objectives (doc/methods.md). */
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
#include <gsl/gsl_errno.h>
#include <jansson.h>
#include "args.h"
#include "cli.h"
#include "nsys.h"
#include "out.h"
#include "opt.h"

#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

extern char **environ;

static void
optimise_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont optimise MODEL --vars NAME:LO:HI[,...] --objective SPEC\n"
"         [--constraint SPEC]... [--algorithm NAME] [--multistart K] [--seed S]\n"
"         [--Zhat LIST] [--harmonics H] [--range W0:W1] [--json FILE|-]\n"
"         [--history FILE.csv] [--plot FILE.png|.svg] [--set NAME=VALUE]\n"
"         [--preset NAME] ...\n"
"       isocont optimise system --model FILE.json --vars ... --objective ...\n"
"\n"
"Minimises SPEC over the design variables (model groups such as Fs_hat,\n"
"delta, gamma, xi, or physical parameters such as Fs in N; every\n"
"evaluation re-resolves the model settings, so a physical variable is\n"
"converted exactly as --set NAME=VALUE would be).  Each evaluation\n"
"continues the FRF over the Omega range warm-started from the nearest\n"
"earlier design, or solves the peak directly from it when that is valid.\n"
"\n"
"SPEC: an expression of numbers, + - * / ( ) and\n"
"  peak            max T_a over the range (whole curve, unstable parts too)\n"
"  peak-stable     max T_a over stable points\n"
"  robust-peak     max of peak over the --Zhat levels (robust-mean: mean)\n"
"  phase@W         phase of T_a at Omega = W, degrees (negative = lag)\n"
"  lag@W           -phase@W;  phase-band@W / lag-band@W: min phase / max lag\n"
"                  over the traced branch from the range start to W\n"
"  isolation@W     T_a at Omega = W;  onset: first Omega where T_a < 1\n"
"  folds           number of folds in the range\n"
"  parameters by name (design variables, settings, groups), g, pi\n"
"  e.g. --objective 'peak+0.05*lag@0.3'\n"
"Constraints: 'EXPR>=EXPR' or 'EXPR<=EXPR', e.g. 'phase@0.3>=-5', 'Fs>=m*g',\n"
"  or the keywords no-fold and not-bistable (1+gamma*(1-delta)>=0).\n"
"\n"
"  --algorithm NAME    NLopt algorithm (LN_COBYLA default, LN_BOBYQA, LN_SBPLX,\n"
"                      GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, G_MLSL_LDS, ...);\n"
"                      algorithms without constraint support get a penalty\n"
"  --local-algorithm NAME   local optimiser of G_MLSL* / AUGLAG (LN_COBYLA)\n"
"  --multistart K      K starts (first: --x0 or the box centre; others\n"
"                      uniform from --seed); --seed S (default 1)\n"
"  --x0 V[,V...]       start of the first run\n"
"  --maxeval N         evaluations per start (default 100 local, 200 global)\n"
"  --xtol X            tolerance in normalised variables (default 1e-5)\n"
"  --Zhat LIST         excitation levels Z/a for robust-peak, e.g. 0.02,0.045\n"
"  --harmonics H       highest harmonic (default 7); --samples N AFT samples\n"
"  --range W0:W1       Omega range of every evaluation, W0 > 0 (default: the\n"
"                      model's range, see isocont models)\n"
"  --eval auto|trace   direct peak solves where valid (default) or always trace\n"
"  --on-failure penalty|stop   a failed evaluation is penalised (default) or\n"
"                      ends the run (nlopt_force_stop)\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system'): its\n"
"                      \"parameters\" can be design variables\n"
"  --set NAME=VALUE, --preset NAME   model settings, as for isocont frf\n"
"  --json FILE|-       JSON summary; --history FILE.csv one row per evaluation\n"
"  --csv FILE          FRF of the optimum (CSV, as isocont frf --csv)\n"
"  --plot FILE         FRF of the optimum, T_a and phase (.png or .svg)\n"
"  --quiet             no summary\n"
"Exit status: 0 converged, 1 bad input, 2 the optimisation failed or stopped\n"
"or its optimum violates a constraint (named on stderr; what was found is\n"
"still written), 3 I/O error, 130/143 SIGINT/SIGTERM: the\n"
"run ends after the evaluation running (nlopt_force_stop), the best design\n"
"so far is verified and the history of the finished evaluations, the JSON\n"
"(\"status\": \"interrupted\") and the plot are written.  Files go to a\n"
"temporary .NAME.XXXXXX beside them and are renamed when complete.\n");
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

/* The progress of a run: evaluations done of at most maxeval per start
 * times the starts (an upper bound: a start may converge earlier). */
typedef struct
{
  int on;
  size_t done, total;
  double t0, last;
  const opt_problem *op; /* for the live history (NULL until allocated) */
  FILE *live;            /* ISOCONT_LIVE_HISTORY stream, or NULL       */
  size_t nlive;          /* history records already written to it      */
} opt_progress;

/* The live history for a front end (isocont serve, doc/serve.md): when
 * the environment variable ISOCONT_LIVE_HISTORY names an open file
 * descriptor, every evaluation is written to it as it finishes, one line
 * "index,objective,status" (objective NaN when it failed). */
static void
opt_live (opt_progress *pg)
{
  if (pg->live == NULL || pg->op == NULL)
    return;
  for (; pg->nlive < opt_problem_nhistory (pg->op); pg->nlive++)
    {
      const opt_record *r = opt_problem_history (pg->op, pg->nlive);
      if (r != NULL)
        fprintf (pg->live, "%zu,%.10g,%d\n", r->index, r->objective,
                 r->status);
    }
  fflush (pg->live);
}

/* opt_params.stop, polled after every evaluation: the progress line
 * (every 0.25 s, from the first when forced) and the end of the
 * optimisation on SIGINT/SIGTERM (after the evaluation running). */
static int
opt_stop (void *data)
{
  opt_progress *pg = data;
  if (pg != NULL)
    opt_live (pg);
  if (pg != NULL && pg->on)
    {
      double t = cli_progress_clock ();
      pg->done++;
      if (t - pg->last > 0.25 || (pg->last == pg->t0 && cli_progress_forced ()))
        {
          cli_progress_line ("optimise", (double) pg->done,
                             (double) pg->total, "evaluations (at most)",
                             NULL, t - pg->t0);
          pg->last = t > pg->t0 ? t : pg->t0 + 1e-9;
        }
    }
  return cli_progress_stop ();
}

static int
write_history (const char *path, const opt_problem *op, char *err,
               size_t errlen)
{
  cli_atomic a;
  FILE *fp = cli_open_atomic (path, &a, err, errlen);
  size_t i, j, nv = opt_problem_nvar (op), nc = opt_problem_ncons (op);
  if (fp == NULL)
    return -1;
  fprintf (fp, "eval,start");
  for (j = 0; j < nv; j++)
    fprintf (fp, ",%s", opt_problem_var_name (op, j));
  fprintf (fp, ",objective,fvalue");
  for (j = 0; j < nc; j++)
    fprintf (fp, ",c%zu", j);
  fprintf (fp, ",status,mode,time_s,message\n");
  for (i = 0; i < opt_problem_nhistory (op); i++)
    {
      const opt_record *r = opt_problem_history (op, i);
      const char *m;
      fprintf (fp, "%zu,%zu", r->index, r->start);
      for (j = 0; j < nv; j++)
        fprintf (fp, ",%.12g", r->x[j]);
      fprintf (fp, ",%.12g,%.12g", r->objective, r->fvalue);
      for (j = 0; j < nc; j++)
        fprintf (fp, ",%.12g", r->c[j]);
      fprintf (fp, ",%d,%s,%.6f,\"", r->status, r->mode, r->time_s);
      for (m = r->message; *m; m++)
        fputc (*m == '"' ? '\'' : *m, fp);
      fprintf (fp, "\"\n");
    }
  if (cli_commit_atomic (&a, 1) != 0)
    {
      snprintf (err, errlen, "%s", a.err);
      return -1;
    }
  return 0;
}

static int
write_json (const char *path, const opt_problem *op, const char *algname,
            const char *model_file, char *err, size_t errlen)
{
  const opt_result *r = opt_problem_result (op);
  const iso_frf_result *fr = opt_problem_best_frf (op);
  const iso_model *m = opt_problem_model (op);
  json_t *root = json_object (), *d = json_object (), *arr = json_array ();
  json_t *g = json_object ();
  size_t i;
  for (i = 0; i < opt_problem_nvar (op); i++)
    json_object_set_new (d, opt_problem_var_name (op, i), jnum (r->x[i]));
  json_object_set_new (root, "model",
                       json_string (iso_model_type_of (m)->name));
  if (nsys_of_type (iso_model_type_of (m)) != NULL)
    {
      const nsys *S = nsys_of_type (iso_model_type_of (m));
      json_object_set_new (root, "output", json_string (S->out_name));
      json_object_set_new (root, "model_file", model_file
                                                 ? json_string (model_file)
                                                 : json_null ());
    }
  json_object_set_new (root, "algorithm", json_string (algname));
  json_object_set_new (root, "design", d);
  if (opt_problem_best_p (op))
    {
      const char *const *pn = iso_model_pnames (m);
      for (i = 1; i < iso_model_np (m); i++)
        json_object_set_new (g, pn[i], jnum (opt_problem_best_p (op)[i]));
    }
  json_object_set_new (root, "groups", g);
  json_object_set_new (root, "objective_spec",
                       json_string (opt_problem_objective_spec (op)));
  json_object_set_new (root, "objective", jnum (r->objective));
  json_object_set_new (root, "objective_optimiser", jnum (r->objective_opt));
  for (i = 0; i < opt_problem_ncons (op); i++)
    {
      json_t *c = json_object ();
      json_object_set_new (c, "spec", json_string (opt_problem_cons_spec (op, i)));
      json_object_set_new (c, "value", jnum (r->c[i]));
      json_object_set_new (c, "satisfied", json_boolean (r->satisfied[i]));
      json_array_append_new (arr, c);
    }
  json_object_set_new (root, "constraints", arr);
  json_object_set_new (root, "evaluations", json_integer ((json_int_t) r->evaluations));
  json_object_set_new (root, "failed_evaluations", json_integer ((json_int_t) r->failed));
  json_object_set_new (root, "traces", json_integer ((json_int_t) r->traces));
  json_object_set_new (root, "direct_solves", json_integer ((json_int_t) r->direct));
  json_object_set_new (root, "status",
                       json_string (cli_interrupted () ? "interrupted"
                                                       : r->status_text));
  json_object_set_new (root, "status_text", json_string (r->status_text));
  json_object_set_new (root, "nlopt_result", json_integer ((json_int_t) r->status));
  json_object_set_new (root, "verified", json_boolean (r->verified));
  json_object_set_new (root, "time_s", json_real (r->time_s));
  if (fr != NULL && fr->has_peak)
    {
      json_t *pk = json_object ();
      json_object_set_new (pk, "Omega", jnum (fr->peak.omega));
      json_object_set_new (pk, "A1", jnum (fr->peak.A1));
      json_object_set_new (pk, "stable", fr->peak.stable < 0
                                             ? json_null ()
                                             : json_boolean (fr->peak.stable));
      json_object_set_new (pk, "exact", json_boolean (fr->peak_exact));
      json_object_set_new (pk, "at_range_end",
                           json_boolean (fr->peak_at_range_end));
      json_object_set_new (root, "peak", pk);
      json_object_set_new (root, "folds", json_integer ((json_int_t) fr->nfolds));
    }
  return cli_json_save (root, path, JSON_INDENT (2) | JSON_REAL_PRECISION (12), err,
                        errlen);
}

/* T_a and phase of the optimum's FRF, two panels. */
static int
write_plot (const char *image, const opt_problem *op, int *rendered,
            char *err, size_t errlen)
{
  const iso_frf_result *r = opt_problem_best_frf (op);
  const char *dot = strrchr (image, '.');
  char script[4096];
  size_t i;
  int svg;
  cli_atomic a;
  FILE *fp;
  *rendered = 0;
  if (r == NULL)
    {
      snprintf (err, errlen, "--plot: no FRF of the optimum");
      return -1;
    }
  if (dot == NULL || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0)
      || (size_t) (dot - image) + 4 > sizeof script)
    {
      snprintf (err, errlen, "--plot: '%s' must end in .png or .svg", image);
      return -1;
    }
  svg = strcmp (dot, ".svg") == 0;
  memcpy (script, image, (size_t) (dot - image));
  strcpy (script + (dot - image), ".gp");
  fp = cli_open_atomic (script, &a, err, errlen);
  if (fp == NULL)
    return -1;
  fprintf (fp, "# gnuplot script written by isocont optimise\n"
               "set encoding utf8\n");
  if (svg)
    fprintf (fp, "set terminal svg size 900,800 dynamic enhanced font 'Sans,12'\n");
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                 "  set terminal pngcairo size 900,800 enhanced font 'Sans,11'\n"
                 "} else {\n  set terminal png size 900,800\n}\n");
  cli_gnuplot_output (fp, image);
  fprintf (fp, "$d << EOD\n");
  for (i = 0; i < r->npoints; i++)
    fprintf (fp, "%.10g %.10g %.10g %d\n", r->omega[i], r->A1[i],
             r->phase_deg[i], r->stable[i]);
  fprintf (fp, "EOD\nset grid\nset multiplot layout 2,1 title 'optimum: %s = %.6g%s' noenhanced\n",
           opt_problem_var_name (op, 0), opt_problem_result (op)->x[0],
           opt_problem_nvar (op) > 1 ? ", ..." : "");
  fprintf (fp, "set ylabel 'transmissibility T_a (1)'\nunset xlabel\n"
               "plot $d using 1:2 with lines lw 2 lc rgb '#1f60b4' title 'T_a', "
               "$d using 1:($4==0?$2:NaN) with lines lw 2 dt 2 lc rgb '#d62728' title 'unstable'\n");
  fprintf (fp, "set ylabel 'phase (deg)'\nset xlabel 'Ω = ω/ω_0 (1)'\n"
               "plot $d using 1:3 with lines lw 2 lc rgb '#2ca02c' title 'phase of T_a'\n"
               "unset multiplot\n");
  return cli_plot_finish (&a, script, image, rendered, err, errlen);
}

/* Comma-separated doubles into a[] (at most max); returns the count or -1. */
static int
parse_list (const char *s, const char *what, double a[], size_t max)
{
  size_t n = 0;
  while (*s)
    {
      char buf[64], *end;
      size_t len = strcspn (s, ",");
      if (len == 0 || len >= sizeof buf || n >= max)
        {
          fprintf (stderr, "isocont optimise: %s: bad list '%s'\n", what, s);
          return -1;
        }
      memcpy (buf, s, len);
      buf[len] = '\0';
      a[n] = strtod (buf, &end);
      if (*end != '\0' || end == buf || !isfinite (a[n]))
        {
          fprintf (stderr, "isocont optimise: %s: '%s' is not a number\n",
                   what, buf);
          return -1;
        }
      n++;
      s += len;
      if (*s == ',')
        s++;
    }
  return (int) n;
}

#define MAXLIST 64

/* --algorithm NAME: the NLopt algorithm (dst) and its name (dst2, if not
 * NULL) */
static int
opt_algorithm (const cli_args *A, const cli_opt *o, const char *v,
               const char *word)
{
  nlopt_algorithm alg = nlopt_algorithm_from_string (v);
  (void) word;
  if ((int) alg < 0)
    {
      cli_args_error (A, o->bad, v);
      return CLI_EUSAGE;
    }
  *(nlopt_algorithm *) o->dst = alg;
  if (o->dst2)
    *(const char **) o->dst2 = v;
  return CLI_OK;
}

/* Names on stderr every constraint the returned design violates (its
 * recomputed value above the tolerance).  Returns their number. */
static size_t
report_violated (const opt_problem *op, const opt_result *r)
{
  size_t i, n = 0;
  for (i = 0; i < opt_problem_ncons (op); i++)
    if (!r->satisfied[i])
      {
        if (n++ == 0)
          fprintf (stderr, "isocont optimise: the optimum found does not "
                   "satisfy every constraint:");
        fprintf (stderr, "%s %s (value %.6g > 0)", n > 1 ? "," : "",
                 opt_problem_cons_spec (op, i), r->c[i]);
      }
  if (n)
    fprintf (stderr, "; no feasible design found\n");
  return n;
}

int
cli_optimise (int argc, char **argv)
{
  const char *model_name = NULL, *vars = NULL, *objective = NULL;
  const char *json = NULL, *history = NULL, *plot = NULL, *csv = NULL;
  const char *algname = "LN_COBYLA", *x0s = NULL, *zhats = NULL;
  const char *model_file = NULL;
  iso_model_type *owned = NULL;
  const char **cons;
  cli_setting *set;
  size_t nset = 0, ncons = 0, i;
  int quiet = 0, ret = CLI_OK, st, nz = 0, nx0 = 0, range_set = 0;
  opt_progress prog;
  double zl[MAXLIST], x0[MAXLIST];
  opt_params par = opt_params_default ();
  const iso_model_type *T;
  opt_problem *op = NULL;
  const opt_result *r;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  cons = calloc ((size_t) argc + 1, sizeof *cons);
  if (set == NULL || cons == NULL)
    {
      free (set);
      free (cons);
      return CLI_EUSAGE;
    }
  par.frf.stability = ISO_FRF_STAB_NONE;
  par.stop = opt_stop; /* SIGINT/SIGTERM end the run cleanly */
  {
    size_t seed = 0, maxeval = 0;
    int seed_set = 0, maxeval_set = 0;
    static const cli_choice evals[] = {
      { "auto", OPT_EVAL_AUTO }, { "trace", OPT_EVAL_TRACE }, { NULL, 0 }
    };
    static const cli_choice fails[] = {
      { "penalty", OPT_FAIL_PENALTY }, { "stop", OPT_FAIL_STOP }, { NULL, 0 }
    };
    cli_omega_range R = { &par.frf.omega_start, &par.frf.omega_end, NULL };
    const cli_opt opt[] = {
      { "--vars", NULL, 0, cli_opt_str, &vars, NULL, 0, 0, NULL, NULL },
      { "--objective", NULL, 0, cli_opt_str, &objective, NULL, 0, 0, NULL,
        NULL },
      { "--constraint", NULL, 0, cli_opt_append, cons, &ncons, 0, 0, NULL,
        NULL },
      { "--algorithm", NULL, 0, opt_algorithm, &par.algorithm, &algname, 0, 0,
        "unknown NLopt algorithm '%s' (e.g. LN_COBYLA, LN_BOBYQA, "
        "GN_DIRECT_L)", NULL },
      { "--local-algorithm", NULL, 0, opt_algorithm, &par.local_algorithm,
        NULL, 0, 0, "unknown NLopt algorithm '%s'", NULL },
      { "--multistart", NULL, 0, cli_opt_size, &par.multistart, NULL, 1, 0,
        NULL, NULL },
      { "--seed", NULL, 0, cli_opt_size, &seed, NULL, 0, 0, NULL, &seed_set },
      { "--maxeval", NULL, 0, cli_opt_size, &maxeval, NULL, 0, 0, NULL,
        &maxeval_set },
      { "--xtol", NULL, 0, cli_opt_positive, &par.xtol_abs, NULL, 0, 0, NULL,
        NULL },
      { "--x0", NULL, 0, cli_opt_str, &x0s, NULL, 0, 0, NULL, NULL },
      { "--Zhat", NULL, 0, cli_opt_str, &zhats, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, cli_opt_size, &par.frf.nh, NULL, 1,
        CLI_MAX_HARMONICS, NULL,
        NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.frf.nt, NULL, 0, 0, NULL,
        NULL },
      { "--range", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &range_set },
      { "--eval", NULL, 0, cli_opt_choice, &par.eval_mode, (void *) evals, 0,
        0, "--eval: auto or trace", NULL },
      { "--on-failure", NULL, 0, cli_opt_choice, &par.on_failure,
        (void *) fails, 0, 0, "--on-failure: penalty or stop", NULL },
      { "--history", NULL, 0, cli_opt_str, &history, NULL, 0, 0, NULL, NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, &plot, &quiet };
    const cli_args A = { "optimise", optimise_usage, opt,
                         sizeof opt / sizeof opt[0], &model_name, 1, NULL,
                         CLI_ARGS_HINT,
                         &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        free (set);
        free (cons);
        return CLI_OK;
      }
    if (st != CLI_OK)
      goto usage_err;
    if (seed_set)
      par.seed = (unsigned long) seed;
    if (maxeval_set)
      par.maxeval = (int) maxeval;
  }
  if (model_name == NULL && model_file != NULL)
    model_name = "system";
  if (model_name == NULL || vars == NULL || objective == NULL)
    {
      fprintf (stderr, "isocont optimise: MODEL, --vars and --objective are "
               "required (see isocont optimise --help)\n");
      goto usage_err;
    }
  T = cli_model_type_open ("optimise", model_name, model_file, &owned);
  if (T == NULL)
    goto usage_err;
  if (!range_set) /* the model's own default range, as for isocont frf */
    cli_model_range (T, &par.frf.omega_start, &par.frf.omega_end);
  {
    /* a system file in physical units: scaled as for isocont frf */
    double xr, wr;
    if (cli_system_scale_type (T, set, nset, &par.frf, &xr, &wr) && !quiet)
      fprintf (stderr, "isocont optimise: continuation scaled to the "
               "system's units: x_ref = %.3g, Omega_ref = %.3g\n", xr, wr);
  }
  if (zhats && (nz = parse_list (zhats, "--Zhat", zl, MAXLIST)) < 0)
    goto usage_err;
  if (x0s && (nx0 = parse_list (x0s, "--x0", x0, MAXLIST)) < 0)
    goto usage_err;
  prog.on = cli_progress_wanted (quiet);
  prog.done = 0;
  /* maxeval 0: the library's default, at most 200 (global algorithms) */
  prog.total = (size_t) (par.maxeval > 0 ? par.maxeval : 200)
               * (par.multistart > 0 ? par.multistart : 1);
  prog.t0 = prog.last = cli_progress_clock ();
  par.stop_data = &prog;
  prog.op = NULL;
  prog.live = NULL;
  prog.nlive = 0;
  if (getenv ("ISOCONT_LIVE_HISTORY") != NULL
      && atoi (getenv ("ISOCONT_LIVE_HISTORY")) > 2)
    prog.live = fdopen (atoi (getenv ("ISOCONT_LIVE_HISTORY")), "w");
  op = opt_problem_alloc (T, &par, &st);
  prog.op = op;
  if (op == NULL)
    {
      fprintf (stderr, "isocont optimise: %s\n", opt_strerror (st));
      goto usage_err;
    }
  for (i = 0; i < nset; i++)
    {
      st = set[i].is_preset ? opt_problem_preset (op, set[i].arg)
                            : opt_problem_set (op, set[i].arg);
      if (st != CONT_OK)
        {
          fprintf (stderr, "isocont optimise: %s\n", opt_problem_errmsg (op));
          goto usage_err;
        }
    }
  if (opt_problem_add_vars (op, vars) != CONT_OK
      || opt_problem_set_objective (op, objective) != CONT_OK)
    {
      fprintf (stderr, "isocont optimise: %s\n", opt_problem_errmsg (op));
      goto usage_err;
    }
  for (i = 0; i < ncons; i++)
    if (opt_problem_add_constraint (op, cons[i]) != CONT_OK)
      {
        fprintf (stderr, "isocont optimise: constraint %s\n",
                 opt_problem_errmsg (op));
        goto usage_err;
      }
  if (nz > 0 && opt_problem_set_levels (op, (size_t) nz, zl) != CONT_OK)
    {
      fprintf (stderr, "isocont optimise: %s\n", opt_problem_errmsg (op));
      goto usage_err;
    }
  if (x0s && (size_t) nx0 != opt_problem_nvar (op))
    {
      fprintf (stderr, "isocont optimise: --x0 needs %zu values\n",
               opt_problem_nvar (op));
      goto usage_err;
    }
  st = opt_problem_solve (op, x0s ? x0 : NULL);
  opt_live (&prog);
  if (prog.on && prog.last > prog.t0)
    cli_progress_clear ();
  r = opt_problem_result (op);
  if (r == NULL)
    {
      /* nothing computed: the setup was refused */
      fprintf (stderr, "isocont optimise: %s\n", opt_problem_errmsg (op));
      ret = (st == CONT_ENOMEM) ? CLI_ENUMERIC : CLI_EUSAGE;
      goto out;
    }
  if (cli_interrupted ())
    ret = CLI_EINTR; /* exact code (130/143) below */
  else if (st != CONT_OK)
    {
      fprintf (stderr, "isocont optimise: %s\n", opt_problem_errmsg (op));
      ret = CLI_ENUMERIC;
    }
  else if (report_violated (op, r))
    ret = CLI_ENUMERIC; /* an infeasible optimum is no solution */
  if (history && write_history (history, op, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont optimise: %s\n", err);
      ret = CLI_EIO;
    }
  if (json && write_json (json, op, algname, model_file, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont optimise: %s\n", err);
      ret = CLI_EIO;
    }
  if (csv && opt_problem_best_frf (op))
    {
      if (cli_write_csv (csv, opt_problem_best_frf (op), opt_problem_plan (op),
                         0, err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont optimise: %s\n", err);
          ret = CLI_EIO;
        }
    }
  if (plot)
    {
      int rendered = 0;
      if (write_plot (plot, op, &rendered, err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont optimise: %s\n", err);
          ret = CLI_EIO;
        }
      else if (!rendered && !quiet)
        fprintf (stderr, "isocont optimise: gnuplot not found; wrote the "
                 "script beside %s\n", plot);
    }
  if (!quiet)
    {
      FILE *o = (json && strcmp (json, "-") == 0) ? stderr : stdout;
      fprintf (o, "%s, %s: %s\n", T->name, algname, r->status_text);
      for (i = 0; i < opt_problem_nvar (op); i++)
        fprintf (o, "  %-10s = %.10g\n", opt_problem_var_name (op, i),
                 r->x[i]);
      fprintf (o, "  objective %s = %.10g (optimiser: %.10g)\n",
               opt_problem_objective_spec (op), r->objective,
               r->objective_opt);
      for (i = 0; i < opt_problem_ncons (op); i++)
        fprintf (o, "  constraint %s: value %.6g (%s)\n",
                 opt_problem_cons_spec (op, i), r->c[i],
                 r->satisfied[i] ? "satisfied" : "VIOLATED");
      fprintf (o, "  %zu evaluations (%zu traces, %zu direct peak solves, "
               "%zu failed), %.3g s\n", r->evaluations, r->traces, r->direct,
               r->failed, r->time_s);
    }
  if (ret == CLI_EINTR) /* an I/O error (3) takes precedence */
    ret = cli_interrupt_exit ("optimise", r->evaluations, "evaluations");
out:
  opt_problem_free (op);
  cli_model_type_close (owned); /* after the problem, which borrows it */
  free (set);
  free (cons);
  return ret;
usage_err:
  opt_problem_free (op);
  cli_model_type_close (owned);
  free (set);
  free (cons);
  return CLI_EUSAGE;
}
