/* cli/cmd_validate.c -- "isocont validate": harmonic balance against time
 * integration at a list of frequencies, sweeping up and then down.
 *
 * At each Omega the model is integrated to a periodic steady state
 * (iso_model_integrate, starting from the state reached at the previous
 * frequency, so coexisting branches are caught), its harmonics are
 * extracted, and the harmonic-balance solution is found by Newton from
 * those harmonics: the two first-harmonic amplitudes and phases are printed
 * side by side with the HBM stability. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "td.h"
#include "nsys.h"
#include "args.h"
#include "cli.h"
#include "out.h"

static void
validate_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont validate MODEL --omega LIST [options]\n"
"       isocont validate system --model FILE.json --omega LIST [options]\n"
"\n"
"Compares harmonic balance with time integration (first-harmonic amplitude\n"
"A1 and phase) at the frequencies of LIST, sweeping up, then down, each step\n"
"starting from the state of the previous frequency.\n"
"\n"
"  --omega LIST        comma-separated Omegas (e.g. 1.2,1.6,2.0) or W0:W1:N\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system')\n"
"  --set NAME=VALUE, --preset NAME   model settings (as for isocont frf)\n"
"  --harmonics H       highest harmonic (default 7)\n"
"  --samples N         AFT samples per period\n"
"  --harmonic-set all|odd\n"
"  --stability auto|hill|variational|monodromy|none   stability of the HBM\n"
"                      points (default auto: variational from 2 DOFs on)\n"
"  --csv FILE          also write the table as CSV\n"
"  --save-time DIR     write the integrated time history of each frequency\n"
"                      into the existing directory DIR: DIR/up_NNN_OmegaW.csv\n"
"                      and DIR/down_NNN_OmegaW.csv (NNN: the frequency's\n"
"                      index in LIST, sorted, from 1), columns t,theta, then\n"
"                      q,v per DOF; the periods that follow the steady-state\n"
"                      test, continuing its trajectory (smooth models only)\n"
"  --save-periods P    periods per saved history (default 4; 256 samples\n"
"                      per period)\n"
"  --help              this text\n"
"\n"
"Exit status: 0 ok, 1 bad input, 2 a solve failed (the rows done are kept),\n"
"3 I/O error, 130/143 SIGINT/SIGTERM (stops before the next frequency and\n"
"writes the rows done).  The CSV goes to a temporary .NAME.XXXXXX beside it\n"
"and is renamed when complete.\n");
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

/* Parses "a,b,c" or "W0:W1:N" into a new array.  Returns the count, 0 on
 * error (message printed). */
static size_t
parse_list (const char *s, double **out)
{
  size_t n = 1, k = 0;
  const char *c;
  double *w;
  char buf[64];
  if (strchr (s, ':') != NULL)
    {
      double w0, w1, d;
      size_t N;
      const char *c1 = strchr (s, ':'), *c2 = strchr (c1 + 1, ':');
      if (c2 == NULL || (size_t) (c1 - s) >= sizeof buf)
        {
          fprintf (stderr, "isocont validate: --omega: expected W0:W1:N\n");
          return 0;
        }
      memcpy (buf, s, (size_t) (c1 - s));
      buf[c1 - s] = '\0';
      if (cli_parse_double (buf, "--omega W0", &w0) != 0)
        return 0;
      if ((size_t) (c2 - c1 - 1) >= sizeof buf)
        return 0;
      memcpy (buf, c1 + 1, (size_t) (c2 - c1 - 1));
      buf[c2 - c1 - 1] = '\0';
      if (cli_parse_double (buf, "--omega W1", &w1) != 0
          || cli_parse_size (c2 + 1, "--omega N", &N) != 0)
        return 0;
      if (N < 1 || N > 10000 || !(w0 > 0) || !(w1 > 0))
        {
          fprintf (stderr, "isocont validate: --omega: need W0, W1 > 0 and "
                   "1 <= N <= 10000\n");
          return 0;
        }
      w = malloc (N * sizeof *w);
      if (w == NULL)
        return 0;
      d = (N > 1) ? (w1 - w0) / (double) (N - 1) : 0.0;
      for (k = 0; k < N; k++)
        w[k] = w0 + d * (double) k;
      *out = w;
      return N;
    }
  for (c = s; *c; c++)
    if (*c == ',')
      n++;
  w = malloc (n * sizeof *w);
  if (w == NULL)
    return 0;
  c = s;
  for (k = 0; k < n; k++)
    {
      const char *e = strchr (c, ',');
      size_t len = e ? (size_t) (e - c) : strlen (c);
      if (len == 0 || len >= sizeof buf)
        {
          fprintf (stderr, "isocont validate: --omega: bad list '%s'\n", s);
          free (w);
          return 0;
        }
      memcpy (buf, c, len);
      buf[len] = '\0';
      if (cli_parse_double (buf, "--omega", &w[k]) != 0)
        {
          free (w);
          return 0;
        }
      if (!(w[k] > 0))
        {
          fprintf (stderr, "isocont validate: --omega: frequencies must be "
                   "> 0 (got %g)\n", w[k]);
          free (w);
          return 0;
        }
      c = e ? e + 1 : c + len;
    }
  *out = w;
  return n;
}

static double
wrap180 (double d)
{
  while (d > 180.0)
    d -= 360.0;
  while (d <= -180.0)
    d += 360.0;
  return d;
}

/* --harmonics H >= 1: any bad value also says so */
static int
opt_harmonics (const cli_args *A, const cli_opt *o, const char *val,
               const char *word)
{
  (void) word;
  if (cli_parse_size (val, o->name, o->dst) != 0 || *(size_t *) o->dst == 0
      || *(size_t *) o->dst > CLI_MAX_HARMONICS)
    {
      cli_args_error (A, "--harmonics must be an integer from 1 to 1000, "
                      "not '%s'", val);
      return CLI_EUSAGE;
    }
  return CLI_OK;
}

#define SAVE_SAMPLES 256 /* samples per period of a saved time history */

/* The DOF names (system files) or "q" (one DOF) / "q<i>". */
static const char *
save_dof (const iso_model *m, size_t i, char *buf, size_t len)
{
  const nsys *S = nsys_of_type (iso_model_type_of (m));
  if (S != NULL)
    return S->dof_names[i];
  if (iso_model_system (m)->ndof == 1)
    return "";
  snprintf (buf, len, "%zu", i);
  return buf;
}

/* 0 if --save-time DIR can be used with m: DIR an existing directory, m
 * integrated by td on its hb_system; -1 with a message printed. */
static int
save_check (const char *dir, const iso_model *m)
{
  char path[4200], err[512];
  if (dir[0] == '\0' || strlen (dir) > 4000)
    {
      fprintf (stderr, "isocont validate: --save-time: bad directory '%s'\n",
               dir);
      return -1;
    }
  snprintf (path, sizeof path, "%s/x", dir);
  if (cli_parent_dir_ok (path, err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont validate: --save-time: %s\n", err);
      return -1;
    }
  if (iso_model_type_of (m)->integrate != NULL
      || iso_model_system (m)->fdres != NULL)
    {
      fprintf (stderr, "isocont validate: --save-time: this model is "
               "integrated by its own (hysteretic) integrator, whose history "
               "cannot be saved; only smooth models can\n");
      return -1;
    }
  return 0;
}

/* Writes P periods of the trajectory from y (copied; theta = 0) at p into
 * DIR/SWEEP_NNN_OmegaW.csv through the atomic output.  Returns CLI_OK,
 * CLI_ENUMERIC (integration failed) or CLI_EIO; message printed. */
static int
save_time (const char *dir, const char *sweep, size_t idx,
           const iso_model *m, const double p[], const double y[],
           size_t P)
{
  const hb_system *sys = iso_model_system (m);
  size_t nd = sys->ndof, ny = 2 * nd, nr = P * SAVE_SAMPLES + 1, j, i;
  double *buf = malloc ((nr + 1) * ny * sizeof *buf), T = 2.0 * M_PI / p[0];
  char path[4300], err[512], b[32];
  cli_atomic at;
  FILE *fp;
  int st;
  if (buf == NULL)
    {
      fprintf (stderr, "isocont validate: out of memory\n");
      return CLI_ENUMERIC;
    }
  memcpy (buf + nr * ny, y, ny * sizeof *buf);
  st = td_record (sys, p, p[0], buf + nr * ny, P, SAVE_SAMPLES, NULL, buf);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont validate: --save-time: integration failed "
               "at Omega = %g: %s\n", p[0], iso_strerror (st));
      free (buf);
      return CLI_ENUMERIC;
    }
  snprintf (path, sizeof path, "%s/%s_%03zu_Omega%.6g.csv", dir, sweep, idx,
            p[0]);
  if ((fp = cli_open_atomic (path, &at, err, sizeof err)) == NULL)
    {
      fprintf (stderr, "isocont validate: %s\n", err);
      free (buf);
      return CLI_EIO;
    }
  fprintf (fp, "t,theta");
  for (i = 0; i < nd; i++)
    {
      const char *d = save_dof (m, i, b, sizeof b);
      const char *u = d[0] ? "_" : "";
      fprintf (fp, ",q%s%s,v%s%s", u, d, u, d);
    }
  fprintf (fp, "\n");
  for (j = 0; j < nr; j++)
    {
      double t = T * (double) j / SAVE_SAMPLES;
      fprintf (fp, "%.12g,%.12g", t, p[0] * t);
      for (i = 0; i < nd; i++)
        fprintf (fp, ",%.12g,%.12g", buf[j * ny + i], buf[j * ny + nd + i]);
      fprintf (fp, "\n");
    }
  free (buf);
  if (cli_commit_atomic (&at, 1) != 0)
    {
      fprintf (stderr, "isocont validate: %s: %s\n", path, at.err);
      return CLI_EIO;
    }
  return CLI_OK;
}

int
cli_validate (int argc, char **argv)
{
  const char *model_name = NULL, *list = NULL, *csv = NULL;
  const char *model_file = NULL, *save_dir = NULL;
  size_t save_periods = 4;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0, nw = 0, i, n, ny;
  int ret = CLI_OK, st, sweep;
  double *w = NULL, *y = NULL, *Xtd = NULL, *Xhb = NULL, *p = NULL;
  iso_frf_params par = iso_frf_params_default ();
  iso_model *m = NULL;
  iso_frf *f = NULL;
  FILE *fc = NULL;
  cli_atomic fca;
  size_t nrows = 0;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--omega", NULL, 0, cli_opt_str, &list, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, opt_harmonics, &par.nh, NULL, 0, 0, NULL,
        NULL },
      { "--samples", NULL, 0, cli_opt_size, &par.nt, NULL, 0, 0, NULL, NULL },
      { "--harmonic-set", NULL, 0, cli_opt_choice, &par.flags,
        (void *) cli_choice_hbset, 0, 0, "--harmonic-set: all|odd", NULL },
      { "--stability", NULL, 0, cli_opt_choice, &par.stability,
        (void *) cli_choice_stability, 0, 0,
        "--stability: auto, hill, variational, monodromy or none", NULL },
      { "--save-time", NULL, 0, cli_opt_str, &save_dir, NULL, 0, 0, NULL,
        NULL },
      { "--save-periods", NULL, 0, cli_opt_size, &save_periods, NULL, 0, 0,
        NULL, NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, NULL, NULL, NULL };
    const cli_args A = { "validate", validate_usage, opt,
                         sizeof opt / sizeof opt[0], &model_name, 1, NULL, 0,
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
  if (model_name == NULL && model_file != NULL)
    model_name = "system";
  if (model_name == NULL || list == NULL)
    {
      fprintf (stderr, "isocont validate: need MODEL and --omega LIST (see "
               "isocont validate --help)\n");
      goto usage_err;
    }
  if (par.nt != 0 && par.nt < 2 * par.nh + 1)
    {
      fprintf (stderr, "isocont validate: --samples %zu is too few for H = "
               "%zu (need at least 2 H + 1)\n", par.nt, par.nh);
      goto usage_err;
    }
  if (save_periods < 1 || save_periods > 10000)
    {
      fprintf (stderr, "isocont validate: --save-periods must be from 1 to "
               "10000, not %zu\n", save_periods);
      goto usage_err;
    }
  nw = parse_list (list, &w);
  if (nw == 0)
    goto usage_err;
  qsort (w, nw, sizeof *w, cmp_double);
  m = cli_open_model ("validate", model_name, model_file, set, nset, &owned);
  if (m == NULL)
    goto usage_err;
  if (save_dir != NULL && save_check (save_dir, m) != 0)
    goto usage_err;
  cli_harmonic_set_note ("validate", m, par.flags);
  par.omega_start = w[0];
  par.omega_end = w[nw - 1] + 1.0;
  par.peaks = 0;
  f = iso_frf_alloc (m, &par, &st);
  if (f == NULL)
    {
      if (st == CONT_ENOTSUP)
        fprintf (stderr, "isocont validate: monodromy stability needs a "
                 "pointwise "
                 "time-domain force (this model is hysteretic or "
                 "frequency-domain); use --stability hill\n");
      else
        fprintf (stderr, "isocont validate: cannot set up the "
                 "continuation: %s\n",
                 iso_strerror (st));
      ret = (st == CONT_EINVAL || st == CONT_ENOTSUP) ? CLI_EUSAGE
                                                     : CLI_ENUMERIC;
      goto out;
    }
  n = iso_frf_n (f);
  ny = iso_model_nstate (m);
  y = calloc (ny, sizeof *y);
  Xtd = calloc (n, sizeof *Xtd);
  Xhb = calloc (n, sizeof *Xhb);
  p = calloc (iso_model_np (m), sizeof *p);
  if (y == NULL || Xtd == NULL || Xhb == NULL || p == NULL)
    {
      fprintf (stderr, "isocont validate: out of memory\n");
      ret = CLI_ENUMERIC;
      goto out;
    }
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  if (csv != NULL)
    {
      fc = cli_open_atomic (csv, &fca, err, sizeof err);
      if (fc == NULL)
        {
          fprintf (stderr, "isocont validate: %s\n", err);
          ret = CLI_EIO;
          goto out;
        }
      fprintf (fc, "sweep,Omega,A1_hbm,A1_time,phase_hbm,phase_time,stable,"
                   "status\n");
    }
  printf ("%s, H = %zu: harmonic balance vs time integration (A1 = %s)\n",
          model_name, par.nh,
          iso_model_type_of (m)->base_excited ? "T_a" : "|x1|");
  printf ("%-5s %-10s %-15s %-15s %-10s %-11s %-11s %-7s %s\n", "sweep",
          "Omega", "A1_hbm", "A1_time", "rel.diff", "phase_hbm", "phase_time",
          "stable", "status");
  for (sweep = 0; sweep < 2; sweep++)
    for (i = 0; i < nw; i++)
      {
        size_t j = sweep ? nw - 1 - i : i;
        iso_output oh, ot;
        int stable = -1, sth, stt;
        const char *status = "ok";
        if (cli_interrupted ())
          {
            /* SIGINT/SIGTERM: keep the rows finished */
            ret = CLI_EINTR;
            goto out;
          }
        p[0] = w[j];
        stt = iso_model_integrate (m, p, iso_frf_plan (f), y, Xtd);
        if (stt == CONT_EMAXITER)
          status = "time: not steady";
        else if (stt != CONT_OK)
          {
            fprintf (stderr, "isocont validate: time integration failed at "
                     "Omega = %g: %s\n", w[j], iso_strerror (stt));
            ret = CLI_ENUMERIC;
            goto out;
          }
        if (save_dir != NULL)
          {
            int sst = save_time (save_dir, sweep ? "down" : "up", j + 1, m, p,
                                 y, save_periods);
            if (sst != CLI_OK)
              {
                ret = sst;
                goto out;
              }
          }
        memcpy (Xhb, Xtd, n * sizeof *Xhb);
        sth = iso_frf_solve (f, p, Xhb);
        if (sth != CONT_OK)
          status = "HBM: no convergence";
        if (iso_model_output (m, iso_frf_plan (f), Xtd, p, &ot) != CONT_OK
            || (sth == CONT_OK
                && iso_frf_point (f, Xhb, p, &oh, &stable) != CONT_OK))
          {
            fprintf (stderr, "isocont validate: output failed at Omega = %g\n",
                     w[j]);
            ret = CLI_ENUMERIC;
            goto out;
          }
        if (sth != CONT_OK)
          {
            oh.A1 = NAN;
            oh.phase_deg = NAN;
            ret = CLI_ENUMERIC;
          }
        if (stt != CONT_OK)
          ret = CLI_ENUMERIC;
        printf ("%-5s %-10.6g %-15.10g %-15.10g %-10.2e %-11.6g %-11.6g %-7s "
                "%s\n", sweep ? "down" : "up", w[j], oh.A1, ot.A1,
                fabs (oh.A1 - ot.A1) / (fabs (ot.A1) + 1e-300),
                oh.phase_deg, oh.phase_deg + wrap180 (ot.phase_deg
                                                      - oh.phase_deg),
                stable < 0 ? "-" : stable ? "yes" : "no", status);
        if (fc)
          fprintf (fc, "%s,%.12g,%.12g,%.12g,%.10g,%.10g,%d,%s\n",
                   sweep ? "down" : "up", w[j], oh.A1, ot.A1, oh.phase_deg,
                   ot.phase_deg, stable, status);
        nrows++;
      }
out:
  /* the rows written are complete (an early numerical stop keeps them) */
  if (fc && cli_commit_atomic (&fca, 1) != 0)
    {
      fprintf (stderr, "isocont validate: %s\n", fca.err);
      ret = CLI_EIO;
    }
  if (ret == CLI_EINTR)
    ret = cli_interrupt_exit ("validate", nrows, "rows");
  free (y);
  free (Xtd);
  free (Xhb);
  free (p);
  free (w);
  iso_frf_free (f);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  free (w);
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
