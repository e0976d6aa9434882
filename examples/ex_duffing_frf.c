/* examples/ex_duffing_frf.c -- the library in a few lines: the Duffing
 * frequency response (doc/validation.md peer case) with stability, folds and peak.
 *
 * usage: ex_duffing_frf [zeta] [H] > duffing.csv
 * Writes Omega, A1, stable per point on stdout and the folds and the peak
 * on stderr. */
#include <stdio.h>
#include <stdlib.h>
#include "iso.h"
#include "iso_frf.h"

static int
progress (size_t npoints, double omega, double A1, void *data)
{
  (void) data;
  (void) A1;
  if (npoints % 50 == 0)
    fprintf (stderr, "  %zu points, Omega = %g\n", npoints, omega);
  return 0; /* nonzero would stop the trace */
}

int
main (int argc, char **argv)
{
  iso_model *m;
  iso_frf_params par;
  iso_frf_result *r = NULL;
  size_t i;
  int st;

  m = iso_model_alloc (iso_model_lookup ("duffing"));
  if (m == NULL)
    return 1;
  iso_model_set (m, "zeta", argc > 1 ? atof (argv[1]) : 0.01);
  iso_model_set (m, "beta", 1.0);
  iso_model_set (m, "F", 0.1);
  if (iso_model_build (m) != CONT_OK)
    {
      fprintf (stderr, "%s\n", iso_model_errmsg (m));
      iso_model_free (m);
      return 1;
    }
  par = iso_frf_params_default (); /* Hill stability, peaks located */
  par.nh = argc > 2 ? (size_t) atoi (argv[2]) : 7;
  par.omega_start = 0.5;
  par.omega_end = 3.0;
  st = iso_frf_run (m, &par, progress, NULL, &r);
  if (r == NULL)
    {
      fprintf (stderr, "failed: %s\n", cont_strerror (st));
      iso_model_free (m);
      return 1;
    }
  if (st != CONT_OK)
    fprintf (stderr, "stopped early: %s\n", r->message);
  printf ("Omega,A1,stable\n");
  for (i = 0; i < r->npoints; i++)
    printf ("%.10g,%.10g,%d\n", r->omega[i], r->A1[i], r->stable[i]);
  for (i = 0; i < r->nfolds; i++)
    fprintf (stderr, "fold at Omega = %.10f, A1 = %.10f\n", r->folds[i].omega,
             r->folds[i].A1);
  if (r->has_peak)
    fprintf (stderr, "peak A1 = %.10f at Omega = %.10f (%s)\n", r->peak.A1,
             r->peak.omega, r->peak.stable ? "stable" : "unstable");
  fprintf (stderr, "%zu points in %.3g s\n", r->npoints, r->time_s);
  iso_frf_result_free (r);
  iso_model_free (m);
  return st == CONT_OK ? 0 : 2;
}
