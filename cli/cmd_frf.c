/* cli/cmd_frf.c -- "isocont frf": frequency response by harmonic balance
 * and continuation, with stability, folds and the exact peak. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include "args.h"
#include "cli.h"
#include "flq.h"
#include "nsys.h"
#include "out.h"
#include "iso_rubber.h"

static void
frf_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont frf [MODEL] [options]\n"
"       isocont frf system --model FILE.json [options]\n"
"\n"
"Traces the periodic response of MODEL over Omega by multi-harmonic balance\n"
"and pseudo-arclength continuation, with Floquet stability at every point,\n"
"the folds and the exact amplitude peak.  Without MODEL (or as 'isocont demo')\n"
"it runs the built-in default: the zeta = 0.01 Duffing oscillator from\n"
"Omega 0.5 to 3 with H = 7, writing out/frf.csv, out/frf.json, out/frf.png.\n"
"\n"
"  --model FILE.json   a system file (doc/systems.md): your own n-DOF system\n"
"                      or a six-DOF mount file; MODEL is then 'system' (or\n"
"                      left out), and --set sets the file's \"parameters\"\n"
"  --set NAME=VALUE    set a parameter (repeatable; dimensionless groups and\n"
"                      physical parameters may be mixed; later settings win)\n"
"  --preset NAME       apply a named preset (in order with --set)\n"
"  --harmonics H       highest harmonic (default 7)\n"
"  --samples N         AFT samples per period (default: alias-free for cubics)\n"
"  --harmonic-set all|odd   harmonic set (default: the model's)\n"
"  --range W0:W1       Omega range, 0 <= W0 < W1 (default: the model's,\n"
"                      see isocont models; 0.5:3 for duffing)\n"
"  --stability hill|variational|monodromy|none   Floquet method (default\n"
"                      hill; variational: the monodromy of the linearised\n"
"                      equation by RK4, cost independent of H, doc/methods.md)\n"
"  --csv FILE          CSV, one row per point: Omega,A1,phase_deg,xmax,stable,event\n"
"  --coeffs            add the harmonic coefficients to the CSV\n"
"  --per-dof           system models: add the first harmonic of every DOF to\n"
"                      the CSV (columns A1_<dof>,phase_<dof>)\n"
"  --json FILE|-       JSON summary ('-' = stdout)\n"
"  --plot FILE.png|FILE.svg   plot (gnuplot script FILE.gp written beside it)\n"
"  --ds X, --ds-max X  initial and largest arclength step\n"
"  --max-points N      bound on continuation points (default 2000)\n"
"  --quiet             no summary and no progress\n"
"  --help              this text\n"
"\n"
"A1 is the absolute transmissibility T_a for base-excited models and the\n"
"first-harmonic amplitude |x1| for force-excited ones; see 'isocont models'.\n"
"Exit status: 0 ok, 1 bad input, 2 the continuation stopped early (the\n"
"points computed are still written), 3 I/O error, 130/143 interrupted by\n"
"SIGINT/SIGTERM: the trace stops at the next point and the points traced\n"
"so far are written (JSON \"status\": \"interrupted\"); a second signal\n"
"kills at once.  Files are written to a temporary .NAME.XXXXXX beside them\n"
"and renamed when complete, so no truncated file is ever left.\n");
}

typedef struct
{
  int tty;
  double t0, last;
} progress_state;

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* Progress on stderr when it is a terminal, after 0.5 s, every 0.2 s. */
static int
frf_progress (size_t npoints, double omega, double A1, void *data)
{
  progress_state *ps = data;
  double t = wall ();
  if (ps->tty && t - ps->t0 > 0.5 && t - ps->last > 0.2)
    {
      fprintf (stderr, "\r  %6zu points  Omega = %-10.6g  A1 = %-12.6g", npoints,
               omega, A1);
      ps->last = t;
    }
  return cli_progress_stop (); /* SIGINT/SIGTERM: stop, keep the points */
}

int
cli_frf (int argc, char **argv)
{
  const char *model_name = NULL, *csv = NULL, *json = NULL, *plot = NULL;
  const char *stab = "hill", *model_file = NULL;
  iso_model_type *owned = NULL;
  int per_dof = 0;
  cli_setting *set;
  size_t nset = 0, i;
  int coeffs = 0, quiet = 0, ret = CLI_OK, demo = 0, st;
  int range_set = 0, ds_set = 0;
  iso_frf_params par = iso_frf_params_default ();
  iso_model *m = NULL;
  iso_frf *f = NULL;
  iso_frf_result *r = NULL;
  cli_run_info info;
  progress_state ps;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--harmonics", NULL, 0, cli_opt_size, &par.nh, NULL, 1, 0,
        "--harmonics must be >= 1", NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.nt, NULL, 0, 0, NULL, NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.flags,
        (void *) cli_choice_hbset, 0, 0,
        "--harmonic-set: 'all' or 'odd', not '%s'", NULL },
      { "--range", NULL, 0, cli_opt_range, &par.omega_start, &par.omega_end,
        0, 0, NULL, &range_set },
      { "--stability", NULL, 0, cli_opt_choice, &par.stability,
        (void *) cli_choice_stability, 0, 0,
        "--stability: hill, variational, monodromy or none, not '%s'", NULL },
      { "--plot", NULL, 0, cli_opt_image, &plot, NULL, 0, 0,
        "--plot: '%s' must end in .png or .svg", NULL },
      { "--ds-max", NULL, 0, cli_opt_positive, &par.cont.ds_max, NULL, 0, 0,
        "--ds-max must be > 0", &ds_set },
      { "--ds", NULL, 0, cli_opt_positive, &par.cont.ds, NULL, 0, 0,
        "--ds must be > 0", &ds_set },
      { "--max-points", NULL, 0, cli_opt_size, &par.cont.max_points, NULL, 1,
        0, "--max-points must be >= 1", NULL },
      { "--coeffs", NULL, 1, cli_opt_flag, &coeffs, NULL, 0, 0, NULL, NULL },
      { "--per-dof", NULL, 1, cli_opt_flag, &per_dof, NULL, 0, 0, NULL, NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "frf", frf_usage, opt, sizeof opt / sizeof opt[0],
                         &model_name, 1, NULL, CLI_ARGS_HINT,
                         &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        free (set);
        return CLI_OK;
      }
    if (st != CLI_OK)
      goto usage_err;
  }
  stab = par.stability == ISO_FRF_STAB_MONODROMY     ? "monodromy"
         : par.stability == ISO_FRF_STAB_VARIATIONAL ? "variational"
         : par.stability == ISO_FRF_STAB_NONE        ? "none"
                                                     : "hill";
  if (model_name == NULL && model_file == NULL)
    {
      /* the built-in default job */
      demo = 1;
      model_name = "duffing";
      if (csv == NULL)
        csv = "out/frf.csv";
      if (json == NULL)
        json = "out/frf.json";
      if (plot == NULL)
        plot = "out/frf.png";
    }
  if (par.nt != 0 && par.nt < 2 * par.nh + 1)
    {
      fprintf (stderr, "isocont frf: --samples %zu is too few for H = %zu "
               "(need at least 2 H + 1 = %zu)\n", par.nt, par.nh,
               2 * par.nh + 1);
      goto usage_err;
    }
  if (par.cont.ds > par.cont.ds_max)
    par.cont.ds = par.cont.ds_max;
  par.store_coeffs = coeffs || per_dof;

  m = cli_open_model ("frf", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (nsys_of_type (iso_model_type_of (m)) != NULL && par.nt > 0
      && nsys_check_samples (nsys_of_type (iso_model_type_of (m)), par.nt,
                             err, sizeof err) != CONT_OK)
    {
      fprintf (stderr, "isocont frf: %s\n", err);
      goto usage_err;
    }
  if (per_dof && nsys_of_type (iso_model_type_of (m)) == NULL)
    {
      fprintf (stderr, "isocont frf: --per-dof is for system models "
               "(system --model FILE.json)\n");
      goto usage_err;
    }
  if (strcmp (iso_model_type_of (m)->name, "rubber") == 0)
    par.store_coeffs = 1; /* for the fitted-range check below */
  if (!range_set)
    {
      /* the model's own default range, where its resonance lies */
      const iso_model_type *T = iso_model_type_of (m);
      if (T && T->default_range[1] > T->default_range[0]
          && T->default_range[0] >= 0)
        {
          par.omega_start = T->default_range[0];
          par.omega_end = T->default_range[1];
        }
    }
  if (!ds_set)
    {
      double xref, wref;
      if (cli_system_scale (m, &par, &xref, &wref) && !quiet)
        fprintf (stderr, "isocont frf: continuation scaled to the system's "
                 "units: x_ref = %.3g, Omega_ref = %.3g (steps ds, --ds and "
                 "--ds-max given explicitly are used unscaled)\n", xref, wref);
    }
  f = iso_frf_alloc (m, &par, &st);
  if (f == NULL)
    {
      if (st == CONT_ENOTSUP)
        fprintf (stderr, "isocont frf: monodromy stability needs a pointwise "
                 "time-domain force (this model is hysteretic or "
                 "frequency-domain); use --stability hill\n");
      else
        fprintf (stderr, "isocont frf: cannot set up the continuation: %s\n",
                 iso_strerror (st));
      ret = (st == CONT_EINVAL || st == CONT_ENOTSUP) ? CLI_EUSAGE
                                                     : CLI_ENUMERIC;
      goto out;
    }
  ps.tty = !quiet && isatty (2);
  ps.t0 = wall ();
  ps.last = ps.t0;
  st = iso_frf_trace (f, NULL, NULL, frf_progress, &ps, &r);
  if (ps.tty && ps.last > ps.t0)
    fprintf (stderr, "\r%72s\r", "");
  if (r == NULL)
    {
      fprintf (stderr, "isocont frf: %s\n", iso_strerror (st));
      ret = CLI_ENUMERIC;
      goto out;
    }
  if (st == CONT_ESTOPPED && cli_interrupted ())
    ret = CLI_EINTR; /* the exact code (130/143) is set below */
  else if (st != CONT_OK)
    {
      fprintf (stderr, "isocont frf: %s; keeping the %zu points computed\n",
               r->message[0] ? r->message : iso_strerror (st), r->npoints);
      ret = CLI_ENUMERIC;
    }
  if (r->X != NULL && strcmp (iso_model_type_of (m)->name, "rubber") == 0)
    {
      /* doc/models.md, rubber: the fitted laws hold for U <= U_fit; say when a
       * reported solution extrapolates them */
      size_t k, nout = 0;
      double Umax = 0.0, U = 0.0, Ufit = 0.0;
      for (k = 0; k < r->npoints; k++)
        if (iso_rubber_amplitude_mm (m, iso_frf_plan (f), r->X + k * r->ncoef,
                                     &U, &Ufit) == 1)
          {
            nout++;
            if (U > Umax)
              Umax = U;
          }
      if (nout > 0)
        fprintf (stderr, "isocont frf: warning: %zu of %zu points lie beyond "
                 "the fitted amplitude range of the rubber laws (U up to %.3g "
                 "mm > U_fit = %.3g mm): the model extrapolates there\n",
                 nout, r->npoints, Umax, Ufit);
    }
  if (r->nstab_disagree > 0)
    fprintf (stderr, "isocont frf: warning: the stability methods disagree "
             "at %zu of %zu cross-checked points (first at Omega = %.8g); "
             "see stability_disagreements in the JSON and doc/methods.md, "
             "\"Stability from the variational equation\"\n",
             r->nstab_disagree, r->nstab_checks, r->stab_disagree[0]);
  info.model = m;
  info.par = &par;
  info.hp = iso_frf_plan (f);
  info.stability = stab;
  info.model_file = model_file;
  if (csv != NULL)
    {
      if (demo)
        cli_ensure_dir (csv);
      if (cli_write_csv_dofs (csv, r, info.hp, coeffs, per_dof ? m : NULL,
                              err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont frf: %s\n", err);
          ret = CLI_EIO;
        }
    }
  if (json != NULL)
    {
      if (demo)
        cli_ensure_dir (json);
      if (cli_write_json (json, &info, r, err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont frf: %s\n", err);
          ret = CLI_EIO;
        }
    }
  if (plot != NULL)
    {
      int rendered = 0;
      if (demo)
        cli_ensure_dir (plot);
      if (cli_write_plot (plot, &info, r, &rendered, err, sizeof err) != 0)
        {
          fprintf (stderr, "isocont frf: %s\n", err);
          ret = CLI_EIO;
        }
      else if (!rendered && !quiet)
        fprintf (stderr, "isocont frf: gnuplot not found; wrote the script "
                 "beside %s (render it with gnuplot)\n", plot);
    }
  if (!quiet)
    {
      FILE *o = (json && strcmp (json, "-") == 0) ? stderr : stdout;
      const iso_model_type *T = iso_model_type_of (m);
      fprintf (o, "%s%s%s: %zu points, H = %zu, %zu samples, Omega %g..%g, "
               "%.3g s\n", T->name, model_file ? " " : "",
               model_file ? model_file : "", r->npoints, par.nh,
               hb_plan_nt (info.hp), par.omega_start, par.omega_end, r->time_s);
      if (r->has_peak)
        fprintf (o, "  peak %s = %.10g at Omega = %.10g (%s%s)\n",
                 T->base_excited ? "T_a" : "A1", r->peak.A1, r->peak.omega,
                 r->peak.stable < 0 ? "stability not computed"
                 : r->peak.stable ? "stable" : "unstable",
                 r->peak_exact ? "" : ", grid maximum");
      for (i = 0; i < r->nfolds; i++)
        fprintf (o, "  fold at Omega = %.10g, A1 = %.10g\n", r->folds[i].omega,
                 r->folds[i].A1);
      for (i = 0; i < r->nbif; i++)
        fprintf (o, "  %s at Omega = %.10g, A1 = %.10g\n",
                 cont_event_name ((cont_event) r->bif[i].type),
                 r->bif[i].omega, r->bif[i].A1);
      for (i = 0; i < r->nunstable; i++)
        fprintf (o, "  unstable for Omega in [%.8g, %.8g]\n",
                 r->unstable[2 * i], r->unstable[2 * i + 1]);
      if (demo)
        fprintf (o, "  wrote %s, %s, %s\n", csv, json, plot);
    }
  if (ret == CLI_EINTR) /* an I/O error (3) takes precedence */
    ret = cli_interrupt_exit ("frf", r->npoints, NULL);
out:
  iso_frf_result_free (r);
  iso_frf_free (f);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
