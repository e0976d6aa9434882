/* cli/cmd_sweep.c -- "isocont sweep": FRF summaries (peak, folds,
 * stability) over the Cartesian product of parameter lists, in parallel
 * (OpenMP; MPI ranks when built with --with-mpi and run under mpirun).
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

static void
sweep_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont sweep MODEL --param NAME=LIST|A:B:N [--param ...] [options]\n"
"       isocont sweep system --model FILE.json --param NAME=LIST ...\n"
"\n"
"For every combination of the parameter values (the last --param varies\n"
"fastest) traces the FRF of MODEL (harmonic balance, continuation, Hill\n"
"stability) and reports its peak (located exactly), the folds (jumps) and\n"
"the stability at the peak.  Any model parameter can be swept (groups,\n"
"physical parameters, options); the cells run in parallel and the result\n"
"does not depend on the number of threads or MPI ranks.\n"
"\n"
"  --param NAME=LIST   values \"v1,v2,...\" or \"A:B:N\" (repeatable, once\n"
"                      per parameter); every value is checked as --set is\n"
"  --model FILE.json   a system file (doc/systems.md; MODEL 'system'): its\n"
"                      \"parameters\" can be swept\n"
"  --set NAME=VALUE, --preset NAME   base settings (in order)\n"
"  --harmonics H       harmonics (default 7)\n"
"  --range W0:W1|auto  Omega range, W0 > 0 (default: the model's range, see\n"
"                      isocont models); auto: per cell, the model's range\n"
"                      moved out until the peak is inside (as isocont frf)\n"
"  --stability hill|none   (default: the variational method for 2 DOFs or\n"
"                      more with a pointwise force, else hill; see isocont frf)\n"
"  --max-points N      per FRF (default 2000)\n"
"  --csv FILE          one row per cell\n"
"  --json FILE|-       JSON {\"cells\": [...]}\n"
"  --threads N         OpenMP threads (default: all)\n"
"  --quiet             no table, no progress\n"
"\n"
"A Tmax on a range end is no peak: the row says so (\"at range end\"; CSV\n"
"and JSON at_range_end).  Tmax_stable is the largest stable response.\n"
"Example: isocont sweep duffing --param zeta=0.01,0.02,0.05 --param F=0.05:0.2:4\n"
"Exit status: 0 ok, 1 bad input, 2 some FRF stopped early, 3 I/O error,\n"
"130/143 interrupted by SIGINT/SIGTERM: the cells running are finished, the\n"
"others are not computed (their status in the CSV says so; JSON \"status\":\n"
"\"interrupted\"), and the files are written.  Files go to a temporary\n"
".NAME.XXXXXX beside them and are renamed when complete.\n");
}

static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

/* Cells computed (not left at CONT_ESTOPPED by an interruption). */
static size_t
cells_done (const iso_sweep_result *r)
{
  size_t i, n = 0;
  for (i = 0; i < r->ncells; i++)
    n += r->cells[i].status != CONT_ESTOPPED;
  return n;
}

static int
sweep_json (const char *path, const iso_sweep_result *r, const char *model,
            const iso_frf_params *par, int ranks, int status, int range_auto,
            char *err, size_t errlen)
{
  json_t *root = json_object (), *cells = json_array (), *names = json_array ();
  json_t *run = json_object ();
  size_t i, k;
  json_object_set_new (root, "model", json_string (model));
  for (k = 0; k < r->nparams; k++)
    json_array_append_new (names, json_string (r->names[k]));
  json_object_set_new (root, "params", names);
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) par->nh));
  json_object_set_new (root, "range",
                       json_pack ("[f, f]", par->omega_start, par->omega_end));
  json_object_set_new (root, "range_auto", json_boolean (range_auto));
  json_object_set_new (root, "status",
                       json_string (cli_interrupted () ? "interrupted"
                                    : status == CONT_OK
                                        ? "ok"
                                        : iso_strerror (status)));
  json_object_set_new (root, "cells_done",
                       json_integer ((json_int_t) cells_done (r)));
  for (i = 0; i < r->ncells; i++)
    {
      const iso_sweep_cell *c = &r->cells[i];
      json_t *o = json_object (), *v = json_object (), *f = json_array ();
      for (k = 0; k < r->nparams; k++)
        json_object_set_new (v, r->names[k],
                             jnum (r->values[i * r->nparams + k]));
      json_object_set_new (o, "values", v);
      json_object_set_new (o, "status", json_string (iso_strerror (c->status)));
      json_object_set_new (o, "Tmax", jnum (c->Tmax));
      json_object_set_new (o, "Omega", jnum (c->Omega));
      json_object_set_new (o, "located", json_boolean (c->exact));
      json_object_set_new (o, "stable",
                           c->stable < 0 ? json_null () : json_boolean (c->stable));
      for (k = 0; k < c->nfolds && k < 4; k++)
        json_array_append_new (f, jnum (c->fold[k]));
      json_object_set_new (o, "nfolds", json_integer ((json_int_t) c->nfolds));
      json_object_set_new (o, "folds", f);
      json_object_set_new (o, "unstable_ranges",
                           json_integer ((json_int_t) c->nunstable));
      json_object_set_new (o, "at_range_end", json_boolean (c->at_range_end));
      json_object_set_new (o, "Tmax_stable", jnum (c->Tmax_stable));
      json_object_set_new (o, "Omega_stable", jnum (c->Omega_stable));
      json_object_set_new (o, "stable_at_range_end",
                           json_boolean (c->stable_at_range_end));
      if (range_auto)
        json_object_set_new (o, "range", json_pack ("[f, f]", c->range[0],
                                                    c->range[1]));
      json_array_append_new (cells, o);
    }
  json_object_set_new (root, "cells", cells);
  json_object_set_new (run, "threads", json_integer (r->threads));
  json_object_set_new (run, "ranks", json_integer (ranks));
  json_object_set_new (run, "time_s", json_real (r->time_s));
  json_object_set_new (root, "run", run);
  return cli_json_save (root, path, JSON_INDENT (1) | JSON_REAL_PRECISION (12), err,
                        errlen);
}

static void
sweep_print (FILE *fp, const iso_sweep_result *r, int csv)
{
  size_t i, k;
  const char *sep = csv ? "," : "  ";
  for (k = 0; k < r->nparams; k++)
    fprintf (fp, csv ? "%s%s" : "%12s%s", r->names[k], sep);
  fprintf (fp, csv ? "Tmax,Omega,located,stable,nfolds,fold1,fold2,status,"
                   "at_range_end,Tmax_stable,Omega_stable\n"
                   : "%14s  %12s  %3s  %6s  %6s  %s\n",
           "Tmax", "Omega", "loc", "stable", "folds", "fold Omegas / status");
  for (i = 0; i < r->ncells; i++)
    {
      const iso_sweep_cell *c = &r->cells[i];
      for (k = 0; k < r->nparams; k++)
        fprintf (fp, csv ? "%.10g%s" : "%12.6g%s",
                 r->values[i * r->nparams + k], sep);
      if (csv)
        fprintf (fp, "%.12g,%.12g,%d,%d,%zu,%.12g,%.12g,%s,%d,%.12g,%.12g\n",
                 c->Tmax, c->Omega, c->exact, c->stable, c->nfolds,
                 c->fold[0], c->fold[1], iso_strerror (c->status),
                 c->at_range_end, c->Tmax_stable, c->Omega_stable);
      else
        {
          fprintf (fp, "%14.8g  %12.8g  %3s  %6s  %6zu ", c->Tmax, c->Omega,
                   c->exact ? "yes" : "no",
                   c->stable < 0 ? "-" : c->stable ? "yes" : "no", c->nfolds);
          for (k = 0; k < c->nfolds && k < 4; k++)
            fprintf (fp, " %.6g", c->fold[k]);
          if (c->status != CONT_OK)
            fprintf (fp, " [%s]", iso_strerror (c->status));
          if (c->at_range_end)
            fprintf (fp, " [at range end: no peak]");
          else if (c->stable == 0 && isfinite (c->Tmax_stable))
            fprintf (fp, " [stable peak %.8g at %.8g]", c->Tmax_stable,
                     c->Omega_stable);
          fprintf (fp, "\n");
        }
    }
}

/* The lists the options of sweep fill (room for argc entries each). */
typedef struct
{
  const char **sets; /* base settings: NAME=VALUE, or @PRESET */
  size_t *nset;
  char **owned; /* strings allocated here */
  size_t *nowned;
  const char **names; /* the swept parameters and their values */
  double **vals;
  size_t *nvals;
  size_t *np;
} sweep_lists;

static int
opt_set (const cli_args *A, const cli_opt *o, const char *v, const char *word)
{
  sweep_lists *L = o->dst;
  (void) A, (void) word;
  L->sets[(*L->nset)++] = v;
  return CLI_OK;
}

static int
opt_preset (const cli_args *A, const cli_opt *o, const char *v,
            const char *word)
{
  sweep_lists *L = o->dst;
  char *s = malloc (strlen (v) + 2);
  (void) A, (void) word;
  if (s == NULL)
    return CLI_EUSAGE;
  s[0] = '@';
  strcpy (s + 1, v);
  L->owned[(*L->nowned)++] = s;
  L->sets[(*L->nset)++] = s;
  return CLI_OK;
}

/* --param NAME=LIST|A:B:N */
static int
opt_param (const cli_args *A, const cli_opt *o, const char *v,
           const char *word)
{
  sweep_lists *L = o->dst;
  const char *eq = strchr (v, '=');
  size_t np = *L->np, k;
  char *nm;
  (void) word;
  if (eq == NULL || eq == v)
    {
      cli_args_error (A, "--param: expected NAME=LIST, got '%s'", v);
      return CLI_EUSAGE;
    }
  nm = malloc ((size_t) (eq - v) + 1);
  if (nm == NULL)
    return CLI_EUSAGE;
  memcpy (nm, v, (size_t) (eq - v));
  nm[eq - v] = '\0';
  L->owned[(*L->nowned)++] = nm;
  for (k = 0; k < np; k++)
    if (strcmp (L->names[k], nm) == 0)
      {
        cli_args_error (A, "--param %s given twice", nm);
        return CLI_EUSAGE;
      }
  L->names[np] = nm;
  if (cmap_parse_list (eq + 1, nm, &L->vals[np], &L->nvals[np]) != 0)
    return CLI_EUSAGE;
  (*L->np)++;
  return CLI_OK;
}

int
cli_sweep (int argc, char **argv)
{
  const char *model = NULL, *csv = NULL, *json = NULL, *model_file = NULL;
  const iso_model_type *T = NULL;
  iso_model_type *otype = NULL;
  const char **sets = NULL, **names = NULL;
  char **owned = NULL;
  double **vals = NULL;
  size_t *nvals = NULL, nset = 0, np = 0, nowned = 0, i;
  int quiet = 0, threads = 0, ret = CLI_OK, rank, size, st;
  int range_set = 0, range_auto = 0;
  iso_frf_auto_params auto_par;
  iso_frf_params par = iso_frf_params_default ();
  iso_sweep_spec sp;
  iso_sweep_result *r = NULL;
  cmap_progress prog;
  char err[512];

  gsl_set_error_handler_off ();
  sets = calloc ((size_t) argc + 1, sizeof *sets);
  names = calloc ((size_t) argc + 1, sizeof *names);
  owned = calloc (2 * (size_t) argc + 1, sizeof *owned);
  vals = calloc ((size_t) argc + 1, sizeof *vals);
  nvals = calloc ((size_t) argc + 1, sizeof *nvals);
  if (!sets || !names || !owned || !vals || !nvals)
    goto usage_err;
  {
    sweep_lists L = { sets, &nset, owned, &nowned, names, vals, nvals, &np };
    cli_omega_range R = { &par.omega_start, &par.omega_end, &range_auto };
    size_t nthreads = 0;
    const cli_opt opt[] = {
      { "--set", NULL, 0, opt_set, &L, NULL, 0, 0, NULL, NULL },
      { "--preset", NULL, 0, opt_preset, &L, NULL, 0, 0, NULL, NULL },
      { "--param", NULL, 0, opt_param, &L, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, cli_opt_size, &par.nh, NULL, 1,
        CLI_MAX_HARMONICS, NULL,
        NULL },
      { "--range", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &range_set },
      { "--stability", NULL, 0, cli_opt_choice, &par.stability,
        (void *) cli_choice_hill_none, 0, 0, "--stability: hill or none",
        NULL },
      { "--max-points", NULL, 0, cli_opt_size, &par.cont.max_points, NULL, 1,
        0, NULL, NULL },
      { "--threads", NULL, 0, cli_opt_size, &nthreads, NULL, 0, 1024, NULL,
        NULL }
    };
    const cli_model_opts M = { &model_file, NULL, NULL };
    const cli_out_opts O = { &csv, &json, NULL, &quiet };
    const cli_args A = { "sweep", sweep_usage, opt, sizeof opt / sizeof opt[0],
                         &model, 1, NULL, CLI_ARGS_HINT,
                         &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      goto out;
    if (st != CLI_OK)
      goto usage_err;
    threads = (int) nthreads;
  }
  if (model == NULL && model_file != NULL)
    model = "system";
  if (model == NULL || np == 0)
    {
      fprintf (stderr, "isocont sweep: need MODEL and at least one --param "
               "NAME=LIST (see isocont sweep --help)\n");
      goto usage_err;
    }
  T = cli_model_type_open ("sweep", model, model_file, &otype);
  if (T == NULL)
    goto usage_err;
  if (!range_set || range_auto) /* the model's range: its resonance */
    cli_model_range (T, &par.omega_start, &par.omega_end);
  {
    /* a system file in physical units (a six-DOF mount): the continuation
     * scaled as for isocont frf, from the base settings */
    cli_setting *cs = calloc (nset + 1, sizeof *cs);
    double xr, wr;
    for (i = 0; cs != NULL && i < nset; i++)
      {
        cs[i].is_preset = sets[i][0] == '@';
        cs[i].arg = sets[i] + cs[i].is_preset;
      }
    if (cs != NULL && cli_system_scale_type (T, cs, nset, &par, &xr, &wr)
        && !quiet)
      fprintf (stderr, "isocont sweep: continuation scaled to the system's "
               "units: x_ref = %.3g, Omega_ref = %.3g\n", xr, wr);
    free (cs);
  }
  memset (&sp, 0, sizeof sp);
  sp.model = model;
  sp.type = T;
  sp.nset = nset;
  sp.set_args = sets;
  sp.nparams = np;
  sp.names = names;
  sp.nvalues = nvals;
  sp.values = (const double *const *) vals;
  sp.threads = threads;
  memset (&auto_par, 0, sizeof auto_par);
  sp.range_auto = range_auto ? &auto_par : NULL;
  st = iso_sweep_alloc (&sp, &r, err, sizeof err);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont sweep: %s\n", err);
      goto usage_err;
    }
  cmap_mpi_begin (&rank, &size);
  cmap_progress_init (&prog, "sweep", quiet || rank != 0);
  st = iso_sweep_cells (&sp, &par, r, (size_t) rank, (size_t) size,
                        cmap_progress_fn, &prog);
  cmap_progress_end (&prog);
  if (size > 1)
    {
      size_t per = iso_sweep_packsize ();
      double *buf = calloc (r->ncells * per + 1, sizeof *buf);
      if (buf == NULL)
        st = CONT_ENOMEM;
      else
        {
          size_t k, n = iso_map_cells_count (r->ncells, (size_t) rank,
                                             (size_t) size);
          for (k = 0; k < n; k++)
            {
              i = iso_map_cell_index ((size_t) rank, (size_t) size, k);
              iso_sweep_pack (r, i, buf + i * per);
            }
          if (cmap_mpi_gather (buf, per, r->ncells, rank, size) != 0)
            st = CONT_ENOMEM;
          else if (rank == 0)
            for (i = 0; i < r->ncells; i++)
              iso_sweep_unpack (r, i, buf + i * per);
          free (buf);
        }
      st = cmap_mpi_max (st == CONT_OK ? 0 : 1, size) ? CONT_ENOCONV : CONT_OK;
    }
  if (rank == 0)
    {
      if (cli_interrupted ())
        ret = CLI_EINTR; /* exact code (130/143) below */
      else if (st != CONT_OK)
        {
          fprintf (stderr, "isocont sweep: some FRF stopped early: %s\n",
                   iso_sweep_message (r)[0] ? iso_sweep_message (r)
                                            : "(on another rank)");
          ret = CLI_ENUMERIC;
        }
      if (!quiet && !(json && strcmp (json, "-") == 0))
        {
          sweep_print (stdout, r, 0);
          printf ("%zu cells in %.3f s (%d thread%s%s)\n", r->ncells,
                  r->time_s, r->threads, r->threads == 1 ? "" : "s",
                  size > 1 ? ", MPI" : "");
        }
      err[0] = '\0';
      if (csv)
        {
          cli_atomic at;
          FILE *fp = (cli_parent_dir_ok (csv, err, sizeof err) == 0)
                         ? cli_open_atomic (csv, &at, err, sizeof err)
                         : NULL;
          if (fp)
            sweep_print (fp, r, 1);
          if (fp == NULL || cli_commit_atomic (&at, 1) != 0)
            {
              fprintf (stderr, "isocont sweep: cannot write %s%s%s\n", csv,
                       fp ? ": " : (err[0] ? ": " : ""), fp ? at.err : err);
              ret = CLI_EIO;
            }
        }
      err[0] = '\0';
      if (json && ((strcmp (json, "-") != 0 && cli_parent_dir_ok (json, err, sizeof err) != 0)
                   || sweep_json (json, r, model, &par, size, st,
                                  range_auto, err, sizeof err) != 0))
        {
          fprintf (stderr, "isocont sweep: cannot write %s%s%s\n", json,
                   err[0] ? ": " : "", err);
          ret = CLI_EIO;
        }
      if (ret == CLI_EINTR)
        ret = cli_interrupt_exit ("sweep", cells_done (r), "cells");
    }
  cmap_mpi_end (size);
  goto out;
usage_err:
  ret = CLI_EUSAGE;
out:
  iso_sweep_free (r);
  for (i = 0; owned && i < nowned; i++)
    free (owned[i]);
  for (i = 0; vals && i < np; i++)
    free (vals[i]);
  free (owned);
  free ((void *) sets);
  free ((void *) names);
  free (vals);
  free (nvals);
  cli_model_type_close (otype); /* after the sweep, which borrows it */
  return ret;
}
