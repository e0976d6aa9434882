/* cli/cmd_attractors.c -- "isocont attractors": every attractor at given
 * frequencies, from seeded random starts (iso_attractors.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <jansson.h>
#include "args.h"
#include "cli.h"
#include "iso_attractors.h"
#include "out.h"

static void
attractors_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont attractors MODEL --omega LIST [options]\n"
"       isocont attractors system --model FILE.json --omega LIST [options]\n"
"\n"
"Finds every attractor of MODEL at each Omega of LIST: the equations of\n"
"motion are integrated from N seeded random initial states (displacements\n"
"uniform in [-box, box], velocities in [-box Omega, box Omega]) until the\n"
"state at the excitation phase 0 repeats after p periods (p <= the\n"
"--max-period); the steady states are clustered into period-1 and\n"
"period-p orbits (harmonic balance on Omega/p, refined by Newton, with\n"
"Hill's stability over p T), quasi-periodic responses and starts that have\n"
"not settled, each with its share of the starts (basin).  doc/methods.md,\n"
"\"Attractor scan\".  Models with frequency-domain terms or hysteresis are\n"
"refused (they cannot be integrated pointwise).\n"
"\n"
"  --omega LIST        comma-separated Omegas (e.g. 1.0,1.5) or W0:W1:N\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system')\n"
"  --set NAME=VALUE, --preset NAME   model settings (as for isocont frf)\n"
"  --starts N          random initial states per Omega (default 40)\n"
"  --seed S            seed of the generator (default 1): the same seed\n"
"                      gives the same starts\n"
"  --box Q             bound of the initial displacements (default 1, the\n"
"                      scale of the dimensionless models; system files: 3\n"
"                      times their reference displacement)\n"
"  --max-period P      longest period recognised, in excitation periods\n"
"                      (default 8)\n"
"  --harmonics H       harmonics per excitation period of the orbits'\n"
"                      harmonic balance (default 7; N H on Omega/N)\n"
"  --csv FILE          CSV: Omega,period,basin,A1,A_sub,mean,stable\n"
"  --json FILE|-       JSON {attractors: [{Omega, period, basin, A1, A_sub,\n"
"                      mean, stable}]}; period a number, \"quasi-periodic\"\n"
"                      or \"not settled\"\n"
"  --quiet             no table\n"
"  --help              this text\n"
"\n"
"A1 is the component at Omega and A_sub the Omega/p component of the\n"
"primary response, both normalised as frf's A1 (T_a-like, / Zhat, for\n"
"base-excited models).\n"
"Exit status: 0 ok, 1 bad input, 2 a scan failed, 3 I/O error.\n");
}

/* "a,b,c" or "W0:W1:N" into a new array: the count, 0 on error. */
static size_t
omega_list (const char *s, double **out)
{
  size_t n = 1, k;
  const char *c;
  double *w;
  if (strchr (s, ':') != NULL)
    {
      double w0, w1;
      unsigned long N;
      char tail;
      if (sscanf (s, "%lf:%lf:%lu%c", &w0, &w1, &N, &tail) != 3 || N < 1
          || N > 10000 || !(w0 > 0) || !(w1 > 0) || !isfinite (w0)
          || !isfinite (w1))
        return 0;
      if ((w = malloc (N * sizeof *w)) == NULL)
        return 0;
      for (k = 0; k < N; k++)
        w[k] = N > 1 ? w0 + (w1 - w0) * (double) k / (double) (N - 1) : w0;
      *out = w;
      return N;
    }
  for (c = s; *c; c++)
    n += *c == ',';
  if ((w = malloc (n * sizeof *w)) == NULL)
    return 0;
  for (c = s, k = 0; k < n; k++)
    {
      char *e;
      w[k] = strtod (c, &e);
      if (e == c || (*e != ',' && *e != '\0') || !(w[k] > 0)
          || !isfinite (w[k]))
        {
          free (w);
          return 0;
        }
      c = *e ? e + 1 : e;
    }
  *out = w;
  return n;
}

static const char *
period_text (const iso_attractor *a, char *buf, size_t len)
{
  if (a->period == ISO_ATTR_QUASI)
    return "quasi-periodic";
  if (a->period == ISO_ATTR_NOT_SETTLED)
    return "not settled";
  snprintf (buf, len, "%d", a->period);
  return buf;
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

static json_t *
attr_json (const iso_attractor *a)
{
  json_t *o = json_object ();
  char b[32];
  json_object_set_new (o, "Omega", json_real (a->omega));
  json_object_set_new (o, "period",
                       a->period >= 1 ? json_integer (a->period)
                                      : json_string (period_text (a, b,
                                                                  sizeof b)));
  json_object_set_new (o, "basin", json_real (a->basin));
  json_object_set_new (o, "A1", jnum (a->A1));
  json_object_set_new (o, "A_sub", jnum (a->A_sub));
  json_object_set_new (o, "mean", jnum (a->mean));
  json_object_set_new (o, "stable", a->stable < 0 ? json_null ()
                                                  : json_boolean (a->stable));
  json_object_set_new (o, "starts", json_integer ((json_int_t) a->count));
  return o;
}

/* The table (stdout) and CSV rows of one Omega's set. */
static void
attr_rows (FILE *o, FILE *fc, const iso_attractor_set *s)
{
  size_t i;
  char b[32];
  for (i = 0; i < s->n; i++)
    {
      const iso_attractor *a = &s->a[i];
      if (o)
        fprintf (o, "%-10.6g %-15s %-7.3f %-12.6g %-12.6g %-12.6g %s\n",
                 a->omega, period_text (a, b, sizeof b), a->basin, a->A1,
                 a->A_sub, a->mean, a->stable < 0 ? "-"
                                    : a->stable ? "yes" : "no");
      if (fc)
        fprintf (fc, "%.10g,%s,%.6g,%.10g,%.10g,%.10g,%d\n", a->omega,
                 period_text (a, b, sizeof b), a->basin, a->A1, a->A_sub,
                 a->mean, a->stable);
    }
}

int
cli_attractors (int argc, char **argv)
{
  const char *model_name = NULL, *list = NULL, *csv = NULL, *json = NULL;
  const char *model_file = NULL;
  iso_model_type *owned = NULL;
  cli_setting *set;
  size_t nset = 0, nw = 0, i, seed = 1;
  int ret = CLI_OK, st, quiet = 0, box_set = 0;
  double *w = NULL;
  iso_attractor_opts o = iso_attractor_opts_default ();
  iso_model *m = NULL;
  json_t *root = NULL, *arr;
  FILE *fc = NULL, *out;
  cli_atomic fca;
  char err[512];

  gsl_set_error_handler_off ();
  set = calloc ((size_t) argc + 1, sizeof *set);
  if (set == NULL)
    return CLI_EUSAGE;
  {
    const cli_opt opt[] = {
      { "--omega", NULL, 0, cli_opt_str, &list, NULL, 0, 0, NULL, NULL },
      { "--starts", NULL, 0, cli_opt_size, &o.starts, NULL, 1, 100000,
        "--starts must be 1..100000", NULL },
      { "--seed", NULL, 0, cli_opt_size, &seed, NULL, 0, 0, NULL, NULL },
      { "--box", NULL, 0, cli_opt_positive, &o.box_q, NULL, 0, 0,
        "--box must be > 0", &box_set },
      { "--max-period", NULL, 0, cli_opt_size, &o.max_period, NULL, 1, 64,
        "--max-period must be 1..64", NULL },
      { "--harmonics", NULL, 0, cli_opt_size, &o.par.nh, NULL, 1, 63,
        "--harmonics must be 1..63", NULL }
    };
    const cli_model_opts M = { &model_file, set, &nset };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "attractors", attractors_usage, opt,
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
  o.seed = (unsigned long) seed;
  if (model_name == NULL && model_file != NULL)
    model_name = "system";
  if (model_name == NULL || list == NULL)
    {
      fprintf (stderr, "isocont attractors: need MODEL and --omega LIST "
               "(see isocont attractors --help)\n");
      goto usage_err;
    }
  if ((nw = omega_list (list, &w)) == 0)
    {
      fprintf (stderr, "isocont attractors: --omega: '%s' is not a list of "
               "frequencies > 0 (a,b,c or W0:W1:N)\n", list);
      goto usage_err;
    }
  m = cli_open_model ("attractors", model_name, model_file, set, nset,
                      &owned);
  if (m == NULL)
    goto usage_err;
  if (!box_set)
    {
      double xref, wref;
      iso_frf_params q = iso_frf_params_default ();
      if (cli_system_scale (m, &q, &xref, &wref))
        o.box_q = 3.0 * xref;
    }
  if (csv != NULL && (fc = cli_open_atomic (csv, &fca, err, sizeof err))
                         == NULL)
    {
      fprintf (stderr, "isocont attractors: %s\n", err);
      ret = CLI_EIO;
      goto out;
    }
  if (fc)
    fprintf (fc, "Omega,period,basin,A1,A_sub,mean,stable\n");
  out = quiet ? NULL : (json && strcmp (json, "-") == 0) ? stderr : stdout;
  if (out)
    fprintf (out, "%s: %zu starts per Omega (seed %lu, box %g), periods up "
             "to %zu\n%-10s %-15s %-7s %-12s %-12s %-12s %s\n",
             iso_model_type_of (m)->name, o.starts, o.seed, o.box_q,
             o.max_period, "Omega", "period", "basin", "A1", "A_sub", "mean",
             "stable");
  root = json_object ();
  arr = json_array ();
  json_object_set_new (root, "model", json_string (iso_model_type_of (m)->name));
  json_object_set_new (root, "starts", json_integer ((json_int_t) o.starts));
  json_object_set_new (root, "seed", json_integer ((json_int_t) o.seed));
  json_object_set_new (root, "box", json_real (o.box_q));
  json_object_set_new (root, "max_period",
                       json_integer ((json_int_t) o.max_period));
  for (i = 0; i < nw && ret == CLI_OK; i++)
    {
      iso_attractor_set *s = NULL;
      size_t k;
      st = iso_attractors_scan (m, w[i], &o, &s);
      if (st != CONT_OK)
        {
          fprintf (stderr, "isocont attractors: Omega = %g: %s\n", w[i],
                   st == CONT_ENOTSUP
                       ? "this model cannot be integrated pointwise "
                         "(frequency-domain terms or hysteresis)"
                       : iso_strerror (st));
          ret = st == CONT_ENOTSUP ? CLI_EUSAGE : CLI_ENUMERIC;
          break;
        }
      attr_rows (out, fc, s);
      for (k = 0; k < s->n; k++)
        json_array_append_new (arr, attr_json (&s->a[k]));
      iso_attractor_set_free (s);
    }
  json_object_set_new (root, "attractors", arr);
  if (fc && cli_commit_atomic (&fca, ret == CLI_OK) != 0 && ret == CLI_OK)
    {
      fprintf (stderr, "isocont attractors: cannot write %s\n", csv);
      ret = CLI_EIO;
    }
  fc = NULL;
  if (json && ret == CLI_OK
      && cli_json_write (root, json, JSON_INDENT (2) | JSON_PRESERVE_ORDER
                                         | JSON_REAL_PRECISION (12),
                         err, sizeof err) != 0)
    {
      fprintf (stderr, "isocont attractors: %s\n", err);
      ret = CLI_EIO;
    }
out:
  if (fc)
    cli_commit_atomic (&fca, 0);
  json_decref (root);
  free (w);
  cli_close_model (m, owned);
  free (set);
  return ret;
usage_err:
  free (w);
  cli_close_model (m, owned);
  free (set);
  return CLI_EUSAGE;
}
