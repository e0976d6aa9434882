/* bench/bench_frf_duffing.c -- timing of a full Duffing FRF:
 * zeta = 0.01, beta = 1, F = 0.1, Omega 0.5 -> 3, H = 7 (or H),
 * stability at every point by the default method (variational; hill,
 * monodromy, nostab if given), folds and the peak located.
 *
 * usage: bench_frf_duffing [N] [hill|variational|monodromy|nostab] [nopeak]
 *                          [H=h]
 * Prints the points, folds and peak of the curve, and the median wall time
 * per FRF (trace only, machinery reused, as the optimiser does; and with
 * allocation) and per point over N repetitions (default 50). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "iso.h"
#include "iso_frf.h"

/* OpenBLAS: small matrices, one thread is fastest (and fair on 2 cores). */
void openblas_set_num_threads (int num_threads);

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static double
cpu (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
cmp (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

int
main (int argc, char **argv)
{
  size_t N = 50, i, npts = 0;
  double *t, *ta, *tc;
  iso_model *m;
  iso_frf_params par;
  iso_frf *f;
  iso_frf_result *r = NULL;
  int st;

  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  if (argc > 1)
    N = (size_t) strtoul (argv[1], NULL, 10);
  if (N < 1)
    N = 1;
  m = iso_model_alloc (iso_model_lookup ("duffing"));
  if (m == NULL || iso_model_preset (m, "spec9-z001") != CONT_OK
      || iso_model_build (m) != CONT_OK)
    {
      fprintf (stderr, "bench: cannot build the Duffing model\n");
      return 1;
    }
  par = iso_frf_params_default ();
  par.nh = 7;
  par.omega_start = 0.5;
  par.omega_end = 3.0;
  for (i = 2; i < (size_t) argc; i++)
    {
      if (strcmp (argv[i], "hill") == 0)
        par.stability = ISO_FRF_STAB_HILL;
      else if (strcmp (argv[i], "variational") == 0)
        par.stability = ISO_FRF_STAB_VARIATIONAL;
      else if (strncmp (argv[i], "H=", 2) == 0)
        par.nh = (size_t) strtoul (argv[i] + 2, NULL, 10);
      else if (strcmp (argv[i], "monodromy") == 0)
        par.stability = ISO_FRF_STAB_MONODROMY;
      else if (strcmp (argv[i], "nostab") == 0)
        par.stability = ISO_FRF_STAB_NONE;
      else if (strcmp (argv[i], "nopeak") == 0)
        par.peaks = 0;
    }
  t = malloc (N * sizeof *t);
  ta = malloc (N * sizeof *ta);
  tc = malloc (N * sizeof *tc);
  f = iso_frf_alloc (m, &par, &st);
  if (f == NULL || t == NULL || ta == NULL || tc == NULL)
    {
      fprintf (stderr, "bench: setup failed: %s\n", cont_strerror (st));
      return 1;
    }
  /* warm-up (page faults, BLAS initialisation) */
  st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  iso_frf_result_free (r);
  for (i = 0; i < N; i++)
    {
      double t0 = wall (), c0 = cpu ();
      st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
      t[i] = wall () - t0;
      tc[i] = cpu () - c0;
      if (st != CONT_OK || r == NULL)
        {
          fprintf (stderr, "bench: trace failed: %s (%s)\n",
                   cont_strerror (st), r ? r->message : "");
          return 1;
        }
      npts = r->npoints;
      if (i + 1 < N)
        iso_frf_result_free (r);
    }
  for (i = 0; i < N; i++)
    {
      iso_frf_result *r2 = NULL;
      iso_frf *f2;
      double t0 = wall ();
      f2 = iso_frf_alloc (m, &par, &st);
      st = iso_frf_trace (f2, NULL, NULL, NULL, NULL, &r2);
      iso_frf_free (f2);
      ta[i] = wall () - t0;
      iso_frf_result_free (r2);
    }
  qsort (t, N, sizeof *t, cmp);
  qsort (ta, N, sizeof *ta, cmp);
  qsort (tc, N, sizeof *tc, cmp);
  printf ("Duffing zeta = 0.01, beta = 1, F = 0.1, Omega 0.5 -> 3, H = %zu, "
          "%s stability at every point\n", par.nh,
          r->stab_used == ISO_FRF_STAB_HILL          ? "Hill"
          : r->stab_used == ISO_FRF_STAB_VARIATIONAL ? "variational"
          : par.stability == ISO_FRF_STAB_NONE       ? "no"
                                                     : "monodromy");
  printf ("points: %zu (residual calls %zu, Jacobians %zu, rejected steps "
          "%zu)\n", npts, r->nfev, r->njev, r->nfailed);
  for (i = 0; i < r->nfolds; i++)
    printf ("fold: Omega = %.10f  A1 = %.10f\n", r->folds[i].omega,
            r->folds[i].A1);
  if (r->has_peak)
    printf ("peak: Omega = %.10f  A1 = %.10f (%s)\n", r->peak.omega,
            r->peak.A1, r->peak.stable ? "stable" : "unstable");
  printf ("repetitions: %zu\n", N);
  printf ("median time per FRF: %.3f ms (trace, reused machinery); %.3f ms "
          "(with allocation)\n", 1e3 * t[N / 2], 1e3 * ta[N / 2]);
  printf ("fastest FRF: %.3f ms wall, %.3f ms CPU (closest to an idle "
          "machine)\n", 1e3 * t[0], 1e3 * tc[0]);
  printf ("median CPU time per FRF: %.3f ms (less sensitive to other load)\n",
          1e3 * tc[N / 2]);
  printf ("median time per point: %.2f us\n", 1e6 * t[N / 2] / (double) npts);
  printf ("goal <= 15 ms per FRF: %s by wall time, %s by CPU time (wall time "
          "counts other load on the machine)\n",
          t[N / 2] <= 0.015 ? "met" : "NOT met",
          tc[N / 2] <= 0.015 ? "met" : "NOT met");
  iso_frf_result_free (r);
  iso_frf_free (f);
  iso_model_free (m);
  free (t);
  free (ta);
  free (tc);
  return 0;
}
