/* cli/main.c -- the isocont command-line tool: subcommand dispatcher.
 *
 * Part of isocont.  To add a subcommand: declare it in cli.h and add ONE
 * line to the table below. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "cli.h"
#include "iso.h"
#include "out.h"

#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "unknown"
#endif

/* OpenBLAS (configure requires it): the matrices of isocont are small, for
 * which one BLAS thread is fastest; the tool sets this once at start. */
void openblas_set_num_threads (int num_threads);

/* "isocont demo": the built-in default job (= isocont frf without MODEL). */
static int
cli_demo (int argc, char **argv)
{
  int a;
  for (a = 1; a < argc; a++)
    if (strcmp (argv[a], "--help") == 0 || strcmp (argv[a], "-h") == 0)
      {
        printf ("usage: isocont demo\n\nRuns the built-in default job: the "
                "zeta = 0.01 Duffing FRF from Omega 0.5 to 3\nwith H = 7, "
                "writing out/frf.csv, out/frf.json and out/frf.png.\n");
        return CLI_OK;
      }
  if (argc > 1)
    {
      fprintf (stderr, "isocont demo: takes no arguments (use isocont frf)\n");
      return CLI_EUSAGE;
    }
  return cli_frf (1, argv);
}

static const struct
{
  const char *name;
  int (*run) (int argc, char **argv);
  const char *doc;
} commands[] = {
  { "frf", cli_frf, "frequency response: HBM + continuation + stability" },
  { "demo", cli_demo, "the built-in default job (Duffing FRF to out/)" },
  { "models", cli_models, "list models, parameters, units, defaults, presets" },
  { "validate", cli_validate, "HBM vs time integration at given frequencies" },
  { "mount", cli_mount, "six-DOF linear mount analyses" },
  { "identify", cli_identify, "rubber: k_dyn(U), eta(U) fits from measured t,y,F" },
  { "optimise", cli_optimise, "NLopt optimisation of a design (doc/methods.md)" },
  { "optimize", cli_optimise, NULL }, /* the US spelling of optimise */
  { "taylor-map", cli_taylor_map, "Taylor-series validity maps (doc/methods.md)" },
  { "cont", cli_cont, "continuation in any parameter at a fixed frequency" },
  { "backbone", cli_backbone, "backbone curves / nonlinear modes, damping vs amplitude" },
  { "orbit", cli_orbit, "periodic solutions at one frequency: time, phase, force" },
  { "folds", cli_folds, "fold curves / jump regions in a second parameter" },
  { "sweep", cli_sweep, "parallel parameter sweeps of FRF peaks" },
  { "plot", cli_plot, "overlay FRF CSV files: T_a (log) and phase panels" },
  { "report", cli_report, "run analyses and write a self-contained HTML report" },
  { "serve", cli_serve, "local web designer: isolator, mount, optimiser (HTTP)" },
  { "attractors", cli_attractors, "every attractor at given Omegas, from random starts" },
};

static void
usage (FILE *fp)
{
  size_t i;
  fprintf (fp, "usage: isocont COMMAND [options]   (isocont COMMAND --help)\n"
               "\nisocont: multi-harmonic balance, continuation and "
               "stability of nonlinear\nvibration isolators.\n\ncommands:\n");
  for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (commands[i].doc != NULL) /* an alias is not listed */
      fprintf (fp, "  %-10s %s\n", commands[i].name, commands[i].doc);
  fprintf (fp, "\n  --help     this text\n  --version  print the version\n");
}

int
main (int argc, char **argv)
{
  size_t i;
  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  if (argc < 2)
    {
      usage (stderr);
      return CLI_EUSAGE;
    }
  if (strcmp (argv[1], "--help") == 0 || strcmp (argv[1], "-h") == 0
      || strcmp (argv[1], "help") == 0)
    {
      usage (stdout);
      return cli_stdout_status (NULL, CLI_OK);
    }
  if (strcmp (argv[1], "--version") == 0)
    {
      printf ("isocont %s\n", PACKAGE_VERSION);
      return cli_stdout_status (NULL, CLI_OK);
    }
  for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (strcmp (argv[1], commands[i].name) == 0)
      {
        int ret;
        /* SIGINT/SIGTERM only set a flag (a second one kills at once): the
         * long runs stop at their next progress callback and write what
         * they finished; outputs are renamed into place only when
         * complete */
        if (cli_signals_install () != 0)
          fprintf (stderr, "isocont: warning: cannot install the signal "
                   "handlers\n");
        ret = commands[i].run (argc - 1, argv + 1);
        if (cli_interrupted () && ret != CLI_EUSAGE && ret != CLI_EIO
            && ret != CLI_EINTR && ret != CLI_ETERM)
          {
            /* a command without a stop hook ran to its end: its outputs
             * are complete, the exit status still says it was signalled */
            fprintf (stderr, "isocont %s: interrupted by signal (after the "
                     "run had finished)\n", argv[1]);
            ret = cli_interrupt_status ();
          }
        /* every command's stdout (tables, listings, "-" outputs) is
         * checked here: a lost write is exit 3, never 0 */
        return cli_stdout_status (argv[1], ret);
      }
  {
    const char *cand[sizeof commands / sizeof commands[0] + 2], *near;
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
      cand[i] = commands[i].name;
    cand[i++] = "--help";
    cand[i++] = "--version";
    near = iso_suggest (argv[1], cand, i);
    fprintf (stderr, "isocont: unknown command '%s'", argv[1]);
    if (near != NULL)
      fprintf (stderr, " (did you mean '%s'?)", near);
    fprintf (stderr, " (see isocont --help)\n");
  }
  return CLI_EUSAGE;
}
