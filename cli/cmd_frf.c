/* cli/cmd_frf.c -- "isocont frf": frequency response by harmonic balance
 * and continuation, with stability, folds and the exact peak. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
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
#include "iso_io.h"
#include "out.h"
#include "branches.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include "iso_rubber.h"
#include "iso_cont.h"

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
"  --harmonics H|auto  highest harmonic (default 7); auto: raised until the\n"
"                      peak, folds and stability changes move by at most\n"
"                      1e-6 (relative) at 2 H + 1 (H <= 63, samples follow H)\n"
"  --samples N         AFT samples per period (default: alias-free for cubics)\n"
"  --harmonic-set all|odd   harmonic set (default: the one the model needs)\n"
"  --range W0:W1|auto  Omega range, 0 < W0 < W1 (default: the model's range,\n"
"                      see isocont models; 0.5:3 for duffing); auto: the\n"
"                      model's range, its ends moved out (x 2, at most 4\n"
"                      times) until the peak and the folds are inside\n"
"  --stability auto|hill|variational|monodromy|none   Floquet method\n"
"                      (default auto: variational for 2 DOFs or more with a\n"
"                      pointwise force, else hill; variational: the monodromy\n"
"                      of the linearised equation by RK4, cost independent of\n"
"                      H and right when the harmonics do not cover the linear\n"
"                      modes, doc/methods.md)\n"
"  --csv FILE          CSV, one row per point: Omega,A1,phase_deg,xmax,stable,event\n"
"  --coeffs            add the harmonic coefficients to the CSV\n"
"  --hz                the --range in Hz; adds f_Hz and omega_rad_s (and x_m)\n"
"                      to the outputs (also without --hz when physical\n"
"                      parameters are set)\n"
"  --per-dof           system models: add the first harmonic of every DOF to\n"
"                      the CSV (columns A1_<dof>,phase_<dof>)\n"
"  --condense auto|on|off   system models: eliminate the linear DOFs per\n"
"                      harmonic, the nonlinear DOFs and the lowest modes\n"
"                      as unknowns (default: the file's \"condense\", auto:\n"
"                      40 DOFs or more, elements on at most a quarter of\n"
"                      them; doc/systems.md, \"Condensed systems\")\n"
"  --json FILE|-       JSON summary ('-' = stdout)\n"
"  --plot FILE.png|FILE.svg   plot (gnuplot script FILE.gp written beside it)\n"
"  --plot-phase        the plot also has the phase in a panel below\n"
"  --multipliers       the Floquet multipliers of every point: CSV columns\n"
"                      mu<k>_re,mu<k>_im (last), JSON \"multipliers\" and\n"
"                      the critical one of every fold and bifurcation\n"
"  --backbone          overlay the backbone curve (nonlinear mode 1, see\n"
"                      isocont backbone) on the plot\n"
"  --ds X, --ds-max X  initial and largest arclength step\n"
"  --max-points N      bound on continuation points (default 2000)\n"
);
  fprintf (fp,
"  --switch pd|bp|all  branch switching at the detected bifurcations: the\n"
"                      period-2 branch of every period doubling (harmonic\n"
"                      balance on Omega/2) and the other branch through every\n"
"                      branch point (also the symmetry-breaking pitchfork of\n"
"                      an odd-harmonic branch); JSON \"branches\", own colour\n"
"                      in the plot; the step is capped at ds_max / 5 so that\n"
"                      close event pairs are not stepped over (unless --ds or\n"
"                      --ds-max is given)\n"
"  --subharmonic N     the 1/N-subharmonic branches (base Omega/N, 2 <= N <=\n"
"                      8): continued from every period-N orbit an attractor\n"
"                      scan finds (20 random starts at 5 Omegas of the range;\n"
"                      see isocont attractors) and, for N = 2, from the PDs\n"
"  --all-branches      a continuation from every periodic attractor of that\n"
"                      scan (periods up to 8) that lies on no traced branch\n"
"                      (subharmonic ones on their own base frequency)\n"
"                      With any of these, every NS point is reported with its\n"
"                      critical multipliers and the second frequency omega_2\n"
"                      of the quasi-periodic response born there (JSON\n"
"                      \"neimark_sacker\"); continuing the torus is out of\n"
"                      scope\n"
"  --quiet             no summary and no progress\n"
"  --strict            exit 2 when a run-time check fails (without it the\n"
"                      failure is a warning and the CSV column 'checks' and\n"
"                      the JSON \"checks\" say where; doc/methods.md)\n"
"  --help              this text\n"
"\n"
"A1 is the absolute transmissibility T_a for base-excited models and the\n"
"first-harmonic amplitude |x1| for force-excited ones; see 'isocont models'.\n");
  fprintf (fp,
"The summary gives the peak (largest A1, any stability) and, when that is\n"
"not stable, the largest stable response; a largest value on a range end is\n"
"no peak: it is flagged (JSON \"at_range_end\") with a warning on stderr.\n"
"When the branch leaves the range, turns back or closes on a loop before\n"
"every Omega of the range has a solution, more parts are traced (from the\n"
"range end going down, from the middle of what is missing) and merged; a\n"
"start Newton cannot find comes from a continuation in the excitation level.\n"
"Every run compares its peak and folds with H_ref = 2 H + 1 and warns with\n"
"the H it recommends when they move by more than 1e-6 (doc/methods.md).\n"
"With several parts the CSV has a last column 'segment' (the part of each\n"
"point, from 0); the JSON has \"segments\" (each part's Omega span, ends\n"
"and connection), \"covered\" and \"harmonic_convergence\" {estimate,\n"
"H_ref, tolerance, recommended_H, ok} (null when not checked).\n"
"On a system file the JSON has \"elements\" [{type, name, dofs, r_min,\n"
"r_max, max_rel_disp, Omega_at_max}]: the travel of every element over the\n"
"FRF (the rattle space of a stop; doc/systems.md, \"Element travel\"), also\n"
"one summary line per element.\n"
"Every point is checked at run time (Liouville's product of the Floquet\n"
"multipliers, their structure, the event label, the residual at twice the\n"
"samples, the other stability method at events; doc/methods.md, \"Run-time\n"
"checks\"): with --strict and a failure the CSV gets a last column\n"
"'checks' (ok or the names failed),\n"
"the JSON \"checks\" {passed, failed, worst}; a failure warns on stderr.\n"
"Exit status: 0 ok, 1 bad input, 2 the continuation stopped early or the\n"
"range is not covered (the points computed are still written) or, with\n"
"--strict, a run-time check failed, 3 I/O\n"
"error, 130/143 interrupted by SIGINT/SIGTERM: the trace stops at the next\n"
"point and the points traced so far are written (JSON \"status\":\n"
"\"interrupted\"); a second signal kills at once.  Files are written to a\n"
"temporary .NAME.XXXXXX beside them and renamed when complete, so no\n"
"truncated file is ever left.\n");
}

typedef struct
{
  int tty; /* progress wanted (cli_progress_wanted) */
  double t0, last;
  double w0, w1, lo, hi; /* the Omega range, and the part covered so far */
} progress_state;

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* Progress on stderr (cli_progress_wanted), after 0.5 s (at once when
 * forced), every 0.2 s: the Omega range covered so far of the whole. */
static int
frf_progress (size_t npoints, double omega, double A1, void *data)
{
  progress_state *ps = data;
  double t = wall ();
  if (npoints <= 1 || omega < ps->lo)
    ps->lo = omega;
  if (npoints <= 1 || omega > ps->hi)
    ps->hi = omega;
  if (ps->tty && (t - ps->t0 > 0.5 || cli_progress_forced ())
      && (t - ps->last > 0.2 || ps->last == ps->t0))
    {
      char extra[96];
      snprintf (extra, sizeof extra, "%zu points, Omega = %.6g, A1 = %.6g",
                npoints, omega, A1);
      cli_progress_line ("frf", ps->hi - ps->lo, ps->w1 - ps->w0,
                         "of the Omega range", extra, t - ps->t0);
      ps->last = t > ps->t0 ? t : ps->t0 + 1e-9;
    }
  return cli_progress_stop (); /* SIGINT/SIGTERM: stop, keep the points */
}

/* --condense (doc/systems.md, "Condensed systems") */
static const cli_choice frf_choice_condense[] = {
  { "auto", NSYS_COND_AUTO }, { "on", NSYS_COND_ON },
  { "off", NSYS_COND_OFF }, { NULL, 0 }
};

/* --harmonics H or auto (*(int *) o->dst2 = 1; H keeps its default). */
static int
frf_opt_harmonics (const cli_args *A, const cli_opt *o, const char *val,
                   const char *word)
{
  if (strcmp (val, "auto") == 0)
    {
      *(int *) o->dst2 = 1;
      return 0;
    }
  *(int *) o->dst2 = 0;
  return cli_opt_size (A, o, val, word);
}

/* The summary lines of the element travel of a system model
 * (doc/systems.md, "Element travel"). */
static void
frf_summary_travel (FILE *o, const cli_run_info *info,
                    const iso_frf_result *r)
{
  const nsys *S = nsys_of_type (iso_model_type_of (info->model));
  size_t ie;
  for (ie = 0; S != NULL && ie < S->nelem; ie++)
    {
      double lo, hi, am, wm;
      char lab[NSYS_NAME_MAX + 16];
      if (cli_element_travel (info, r, ie, &lo, &hi, &am, &wm) != 0)
        return;
      if (S->elem[ie].name[0] != '\0')
        snprintf (lab, sizeof lab, "'%s'", S->elem[ie].name);
      else
        snprintf (lab, sizeof lab, "%zu", ie + 1);
      fprintf (o, "  element %s (%s): r from %.6g to %.6g, max |r| = %.6g "
               "at Omega = %.8g\n", lab,
               iso_elem_type_name (S->elem[ie].kind)
                   ? iso_elem_type_name (S->elem[ie].kind) : "?",
               lo, hi, am, wm);
    }
}

/* The summary lines of the parts and of the harmonic convergence. */
static void
frf_summary_cover (FILE *o, const iso_frf_result *r, size_t nh, int hauto)
{
  size_t i;
  if (r->nsegments > 1)
    for (i = 0; i < r->nsegments; i++)
      {
        const iso_frf_segment *g = &r->segments[i];
        int conn = g->join_first >= 0 || g->join_last >= 0;
        fprintf (o, "  part %zu: Omega %.8g..%.8g (%zu points), ends: %s, "
                 "%s%s\n", i + 1, g->omega_lo, g->omega_hi, g->count,
                 iso_frf_end_name (g->end_first),
                 iso_frf_end_name (g->end_last),
                 conn ? "" : "; not connected to the other parts in the "
                             "range");
      }
  if (r->hconv_checked)
    fprintf (o, "  harmonic convergence: peak and folds move by %.2g "
             "(relative) at H = %zu: %s%s\n", r->hconv_estimate, r->hconv_href,
             r->hconv_ok ? "ok" : "NOT converged",
             hauto ? " (H chosen by --harmonics auto)" : "");
  else if (r->npoints > 1)
    fprintf (o, "  harmonic convergence: not checked at H = %zu (the check "
             "would cost more than the trace, or H is at its bound)\n", nh);
}

/* The peak lines of the summary: the peak and, when it is not stable,
 * the largest stable response (doc/methods.md, "Peaks, stable peaks and range
 * ends"). */
static void
frf_peaks (FILE *o, const iso_frf_result *r, const char *name)
{
  if (r->has_peak)
    fprintf (o, "  peak %s = %.10g at Omega = %.10g (%s%s%s)\n", name,
             r->peak.A1, r->peak.omega,
             r->peak.stable < 0 ? "stability not computed"
             : r->peak.stable ? "stable" : "unstable",
             r->peak_exact ? "" : ", grid maximum",
             r->peak_at_range_end ? ", at the range end: the true peak lies "
                                    "outside" : "");
  if (r->has_peak_stable && !(r->has_peak && r->peak.stable == 1))
    fprintf (o, "  stable peak %s = %.10g at Omega = %.10g (%s%s)\n", name,
             r->peak_stable.A1, r->peak_stable.omega,
             r->peak_stable_where == ISO_FRF_PEAK_BOUNDARY
                 ? "where a stable part ends: "
                 : "",
             r->peak_stable_where == ISO_FRF_PEAK_MAXIMUM ? "stable maximum"
             : r->peak_stable_where == ISO_FRF_PEAK_GRID  ? "grid maximum"
             : r->peak_stable_where == ISO_FRF_PEAK_RANGE_END
                 ? "at the range end"
                 : cli_peak_where (r->peak_stable_where,
                                   r->peak_stable.type));
}

/* The warning of failed run-time checks (stderr, also --quiet; the
 * harmonic convergence has its own).  Returns 1 if any check failed. */
static int
frf_checks_warn (const iso_frf_result *r)
{
  int b, any = 0, first = 1;
  if (r->checks == NULL)
    return 0;
  for (b = 0; b < ISO_FRF_NCHECKS; b++)
    {
      if (r->checks_failed[b] == 0)
        continue;
      any = 1;
      if (1 << b == ISO_FRF_CHECK_HCONV)
        continue;
      fprintf (stderr, "%s%s at %zu point%s (first at Omega = %.8g)",
               first ? "isocont frf: warning: run-time checks failed: " : "; ",
               iso_frf_check_name (1 << b), r->checks_failed[b],
               r->checks_failed[b] == 1 ? "" : "s", r->checks_omega[b]);
      first = 0;
    }
  if (!first)
    fprintf (stderr, "; the stability there is not to be trusted: see "
             "\"checks\" in the JSON and doc/methods.md, \"Run-time "
             "checks\"\n");
  return any;
}

/* The warnings of a largest value on a range end (stderr, also --quiet). */
static void
frf_range_warn (const iso_frf_result *r, const iso_frf_params *par,
                const char *name, int range_auto)
{
  int stable_end = r->has_peak_stable
                   && r->peak_stable_where == ISO_FRF_PEAK_RANGE_END
                   && !(r->peak_at_range_end
                        && r->peak.index == r->peak_stable.index);
  if (r->peak_at_range_end)
    fprintf (stderr, "isocont frf: warning: the largest %s (%.6g at Omega = "
             "%.6g) lies at the %s of Omega %g..%g: it is no peak, the true "
             "peak lies outside%s\n", name, r->peak.A1, r->peak.omega,
             r->status == CONT_OK ? "range end" : "end of the traced part",
             par->omega_start, par->omega_end,
             range_auto ? "" : "; try --range auto or a wider --range");
  if (stable_end)
    fprintf (stderr, "isocont frf: warning: the largest stable %s (%.6g at "
             "Omega = %.6g) lies at the range end%s\n", name,
             r->peak_stable.A1, r->peak_stable.omega,
             range_auto ? "" : "; try --range auto or a wider --range");
}

int
cli_frf (int argc, char **argv)
{
  const char *model_name = NULL, *csv = NULL, *json = NULL, *plot = NULL;
  const char *stab = "hill", *model_file = NULL;
  iso_model_type *owned = NULL;
  int per_dof = 0, backbone = 0, mult = 0, condense = -1, strict = 0;
  size_t nmu = 0;
  double *mu_re = NULL, *mu_im = NULL;
  cli_setting *set;
  size_t nset = 0, i;
  int coeffs = 0, quiet = 0, ret = CLI_OK, demo = 0, st;
  int range_set = 0, ds_set = 0, hz = 0, hauto = 0, range_auto = 0;
  int sw = 0; /* --switch: CLI_SWITCH_* mask */
  size_t subh = 0; /* --subharmonic N */
  int allb = 0;     /* --all-branches */
  cli_branches branches = { 0, NULL, 0, NULL, 0, "" };
  cli_units units;
  iso_frf_auto_info ainfo;
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_cover_opts cover = iso_frf_cover_default ();
  iso_model *m = NULL;
  iso_frf *f = NULL;
  iso_frf_result *r = NULL;
  cli_run_info info = { NULL, NULL, NULL, NULL, NULL, NULL, 0, NULL, NULL };
  progress_state ps;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    cli_omega_range R = { &par.omega_start, &par.omega_end,
                                &range_auto };
    const cli_opt opt[] = {
      { "--harmonics", NULL, 0, frf_opt_harmonics, &par.nh, &hauto, 1,
        CLI_MAX_HARMONICS, "--harmonics must be auto or an integer from 1 to "
        "1000, not '%s'", NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.nt, NULL, 0, 0, NULL, NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.flags,
        (void *) cli_choice_hbset, 0, 0,
        "--harmonic-set: 'all' or 'odd', not '%s'", NULL },
      { "--range", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &range_set },
      { "--condense", NULL, 0, cli_opt_choice, &condense,
        (void *) frf_choice_condense, 0, 0,
        "--condense: auto, on or off, not '%s'", NULL },
      { "--stability", NULL, 0, cli_opt_choice, &par.stability,
        (void *) cli_choice_stability, 0, 0,
        "--stability: auto, hill, variational, monodromy or none, not '%s'",
        NULL },
      { "--plot", NULL, 0, cli_opt_image, &plot, NULL, 0, 0,
        "--plot: '%s' must end in .png or .svg", NULL },
      { "--ds-max", NULL, 0, cli_opt_positive, &par.cont.ds_max, NULL, 0, 0,
        "--ds-max must be > 0", &ds_set },
      { "--ds", NULL, 0, cli_opt_positive, &par.cont.ds, NULL, 0, 0,
        "--ds must be > 0", &ds_set },
      { "--max-points", NULL, 0, cli_opt_size, &par.cont.max_points, NULL, 1,
        0, "--max-points must be >= 1", NULL },
      { "--coeffs", NULL, 1, cli_opt_flag, &coeffs, NULL, 0, 0, NULL, NULL },
      { "--per-dof", NULL, 1, cli_opt_flag, &per_dof, NULL, 0, 0, NULL, NULL },
      { "--hz", NULL, 1, cli_opt_flag, &hz, NULL, 0, 0, NULL, NULL },
      { "--plot-phase", NULL, 1, cli_opt_flag, &info.plot_phase, NULL, 0, 0,
        NULL, NULL },
      { "--backbone", NULL, 1, cli_opt_flag, &backbone, NULL, 0, 0, NULL,
        NULL },
      { "--multipliers", NULL, 1, cli_opt_flag, &mult, NULL, 0, 0, NULL,
        NULL },
      { "--switch", NULL, 0, cli_opt_choice, &sw, (void *) cli_choice_switch,
        0, 0, "--switch: 'pd', 'bp' or 'all', not '%s'", NULL },
      { "--subharmonic", NULL, 0, cli_opt_size, &subh, NULL, 2, 8,
        "--subharmonic N needs 2 <= N <= 8", NULL },
      { "--all-branches", NULL, 1, cli_opt_flag, &allb, NULL, 0, 0, NULL,
        NULL },
      { "--strict", NULL, 1, cli_opt_flag, &strict, NULL, 0, 0, NULL, NULL }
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
  par.store_coeffs = coeffs || per_dof || mult;

  m = cli_open_model ("frf", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (condense >= 0)
    {
      if (owned == NULL || nsys_of_type (owned) == NULL)
        {
          fprintf (stderr, "isocont frf: --condense applies to system "
                   "files only\n");
          goto usage_err;
        }
      if (nsys_model_type_condense (owned, condense, err, sizeof err)
              != CONT_OK
          || iso_model_build (m) != CONT_OK)
        {
          fprintf (stderr, "isocont frf: %s\n", err[0] ? err
                   : iso_model_errmsg (m));
          goto usage_err;
        }
    }
  cli_harmonic_set_note ("frf", m, par.flags);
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
  if (nsys_of_type (iso_model_type_of (m)) != NULL)
    par.store_coeffs = 1; /* for the element travel (doc/systems.md) */
  if (cli_units_of (m, set, nset, hz, &units) && hz && range_set)
    {
      /* --hz: the range is in Hz (doc/models.md, "Physical units") */
      par.omega_start *= 2 * M_PI / units.w_scale;
      par.omega_end *= 2 * M_PI / units.w_scale;
    }
  else if (hz && !units.on)
    {
      fprintf (stderr, "isocont frf: --hz needs a model with a natural "
               "frequency in rad/s (physical settings or a system file)\n");
      goto usage_err;
    }
  if (!range_set || range_auto) /* the model's range: its resonance */
    cli_model_range (iso_model_type_of (m), &par.omega_start, &par.omega_end);
  if (!ds_set)
    {
      double xref, wref;
      if (cli_system_scale (m, &par, &xref, &wref) && !quiet)
        fprintf (stderr, "isocont frf: continuation scaled to the system's "
                 "units: x_ref = %.3g, Omega_ref = %.3g (steps ds, --ds and "
                 "--ds-max given explicitly are used unscaled)\n", xref, wref);
    }
  else
    cli_system_samples (m, &par);
  if (subh == 2)
    sw |= CLI_SWITCH_PD; /* the period-2 branches of the PDs as well */
  if (sw != 0 || subh != 0 || allb)
    {
      /* branch switching needs the coefficients and the located events */
      par.store_coeffs = 1;
      if (!ds_set)
        {
          par.cont.ds_max /= 5.0;
          if (par.cont.ds > par.cont.ds_max)
            par.cont.ds = par.cont.ds_max;
        }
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
  ps.tty = cli_progress_wanted (quiet);
  ps.t0 = wall ();
  ps.last = ps.t0;
  ps.w0 = ps.lo = par.omega_start;
  ps.w1 = ps.hi = par.omega_end;
  if (range_auto)
    {
      /* the range moved out until the answer is inside, then the complete
       * curve over that range */
      st = iso_frf_trace_auto (m, &par, NULL, NULL, frf_progress, &ps, &r,
                               &ainfo);
      par.omega_start = ainfo.omega_start;
      par.omega_end = ainfo.omega_end;
    }
  if (r == NULL || !(st == CONT_ESTOPPED && cli_interrupted ()))
    {
      iso_frf_result_free (r);
      r = NULL;
      st = iso_frf_cover (m, &par, &cover, frf_progress, &ps, &r);
    }
  while (hauto && r != NULL && r->hconv_checked && !r->hconv_ok
         && r->hconv_recommended > par.nh && r->hconv_recommended <= 63
         && !cli_interrupted ())
    {
      /* --harmonics auto: again at the recommended H */
      iso_frf *g;
      iso_frf_params q = par;
      q.nh = r->hconv_recommended;
      if (q.nt != 0 && q.nt < 2 * q.nh + 1)
        q.nt = 0;
      g = iso_frf_alloc (m, &q, &st);
      if (g == NULL)
        break;
      iso_frf_free (f);
      f = g;
      par = q;
      iso_frf_result_free (r);
      st = iso_frf_cover (m, &par, &cover, frf_progress, &ps, &r);
    }
  if (ps.tty && ps.last > ps.t0)
    cli_progress_clear ();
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
      fprintf (stderr, "isocont frf: %s; keeping the %zu points computed%s"
               "\n", r->message[0] ? r->message : iso_strerror (st),
               r->npoints, iso_model_warning (m)[0] != '\0'
               ? " (the settings drew the warning above: check them first)"
               : "");
      ret = CLI_ENUMERIC;
    }
  if (r->hconv_checked && !r->hconv_ok)
    fprintf (stderr, "isocont frf: warning: H = %zu is not converged: the "
             "peak, folds or stability changes move by %.2g (relative) at H = "
             "%zu, more than %g; use --harmonics %zu (or --harmonics auto)\n",
             par.nh, r->hconv_estimate, r->hconv_href, r->hconv_tol,
             r->hconv_recommended);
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
  if ((sw != 0 || subh != 0 || allb) && r->X != NULL && !cli_interrupted ())
    {
      int sb = CONT_OK, s2;
      if (sw != 0)
        sb = cli_branches_switch (m, &par, r, iso_frf_plan (f),
                                  (unsigned) sw, &branches);
      if (subh != 0 && (s2 = cli_branches_attractors (m, &par, r, subh,
                                                      &branches)) != CONT_OK
          && sb == CONT_OK)
        sb = s2;
      if (allb && (s2 = cli_branches_attractors (m, &par, r, 0, &branches))
                      != CONT_OK && sb == CONT_OK)
        sb = s2;
      cli_branches_ns (m, f, r, &branches);
      if (sb != CONT_OK || branches.nskipped > 0)
        fprintf (stderr, "isocont frf: warning: branch switching: %s\n",
                 branches.note[0] ? branches.note : iso_strerror (sb));
    }
  info.branches = (sw != 0 || subh != 0 || allb) ? &branches : NULL;
  if (frf_checks_warn (r) && strict && ret == CLI_OK)
    ret = CLI_ENUMERIC; /* --strict: a failed run-time check is an error */
  info.model = m;
  info.par = &par;
  info.hp = iso_frf_plan (f);
  if (par.stability == ISO_FRF_STAB_AUTO) /* the method auto picked */
    stab = r->stab_used == ISO_FRF_STAB_VARIATIONAL ? "variational" : "hill";
  info.stability = stab;
  info.model_file = model_file;
  info.units = &units;
  info.range_auto = range_auto ? &ainfo : NULL;
  frf_range_warn (r, &par, iso_model_type_of (m)->base_excited ? "T_a" : "A1",
                  range_auto);
  if (mult && (st = iso_frf_multipliers (m, &par, r, &nmu, &mu_re, &mu_im))
                  != CONT_OK)
    fprintf (stderr, "isocont frf: warning: no multipliers: %s\n",
             iso_strerror (st));
  if (csv != NULL)
    {
      if (demo)
        cli_ensure_dir (csv);
      unsigned *keep = r->checks;
      if (!strict)
        r->checks = NULL; /* the CSV's 'checks' column only with --strict */
      if (cli_write_csv_mult (csv, r, info.hp, coeffs, per_dof ? m : NULL,
                              &units, nmu, mu_re, mu_im, err, sizeof err)
          != 0)
        {
          fprintf (stderr, "isocont frf: %s\n", err);
          ret = CLI_EIO;
        }
      r->checks = keep;
    }
  if (json != NULL)
    {
      if (demo)
        cli_ensure_dir (json);
      if (cli_write_json_mult (json, &info, r, nmu, mu_re, mu_im, err,
                               sizeof err) != 0)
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
      cli_plot_extra ex;
      double *bb = NULL;
      memset (&ex, 0, sizeof ex);
      if (backbone && r->npoints > 0
          && cli_backbone_overlay (m, par.nh, r->has_peak ? r->peak.A1
                                                          : r->A1[0],
                                   par.omega_start, par.omega_end, &ex, &bb)
                 != CONT_OK)
        fprintf (stderr, "isocont frf: warning: the backbone stopped early "
                 "(isocont backbone says why); plotting what it traced\n");
      if (cli_write_plot_ex (plot, &info, r, &ex, &rendered, err, sizeof err)
          != 0)
        {
          fprintf (stderr, "isocont frf: %s\n", err);
          ret = CLI_EIO;
        }
      else if (!rendered && !quiet)
        fprintf (stderr, "isocont frf: gnuplot not found; wrote the script "
                 "beside %s (render it with gnuplot)\n", plot);
      free (bb);
    }
  if (!quiet)
    {
      FILE *o = (json && strcmp (json, "-") == 0) ? stderr : stdout;
      const iso_model_type *T = iso_model_type_of (m);
      fprintf (o, "%s%s%s: %zu points, H = %zu, %zu samples, Omega %g..%g, "
               "%.3g s\n", T->name, model_file ? " " : "",
               model_file ? model_file : "", r->npoints, par.nh,
               hb_plan_nt (info.hp), par.omega_start, par.omega_end, r->time_s);
      if (range_auto)
        fprintf (o, "  range auto: Omega %g..%g %s%s%s\n", ainfo.omega_start,
                 ainfo.omega_end, ainfo.extensions ? "(extended from the "
                 "model's range)" : "(the model's range)",
                 ainfo.contained ? "" : "; not contained: ", ainfo.message);
      frf_peaks (o, r, T->base_excited ? "T_a" : "A1");
      if (r->has_peak && units.on)
        {
          char xs[64] = "";
          if (isfinite (units.x_scale))
            snprintf (xs, sizeof xs, ", amplitude %.6g m",
                      r->peak.A1 * units.x_scale);
          fprintf (o, "  peak at f = %.8g Hz (omega = %.8g rad/s)%s\n",
                   r->peak.omega * units.w_scale / (2 * M_PI),
                   r->peak.omega * units.w_scale, xs);
        }
      for (i = 0; i < r->nfolds; i++)
        fprintf (o, "  fold at Omega = %.10g, A1 = %.10g\n", r->folds[i].omega,
                 r->folds[i].A1);
      for (i = 0; i < r->nbif; i++)
        fprintf (o, "  %s at Omega = %.10g, A1 = %.10g\n",
                 cont_event_name ((cont_event) r->bif[i].type),
                 r->bif[i].omega, r->bif[i].A1);
      for (i = 0; i < r->nunstable; i++)
        fprintf (o, "  unstable for Omega in [%.12g, %.12g]\n",
                 r->unstable[2 * i], r->unstable[2 * i + 1]);
      frf_summary_travel (o, &info, r);
      frf_summary_cover (o, r, par.nh, hauto);
      cli_branches_summary (o, &branches);
      if (demo)
        fprintf (o, "  wrote %s, %s, %s\n", csv, json, plot);
    }
  if (ret == CLI_EINTR) /* an I/O error (3) takes precedence */
    ret = cli_interrupt_exit ("frf", r->npoints, NULL);
out:
  free (mu_re);
  free (mu_im);
  cli_branches_free (&branches);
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
