/* bench/bench_python_c.c -- the C side of bench/bench_python.sh: the library
 * calls isocont.frf ("duffing", zeta=0.01) makes (doc/python.md), timed in
 * C: the model built from its settings and the covering trace of
 * iso_frf_cover (H = 7, Hill stability, the coefficients kept), as
 * "isocont frf duffing --set zeta=0.01" computes it.
 *
 * usage: bench_python_c [N]   prints the median wall time of N calls
 * (default 30) as "c_median_s VALUE". */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "iso.h"
#include "iso_frf.h"

void openblas_set_num_threads (int num_threads);

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
cmp (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

/* One call: build, plan, trace, free.  Returns the points or 0. */
static size_t
one_call (void)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_cover_opts cover = iso_frf_cover_default ();
  iso_frf_result *r = NULL;
  iso_frf *f = NULL;
  size_t n = 0;
  int st;
  par.store_coeffs = 1;
  if (m != NULL && iso_model_set (m, "zeta", 0.01) == CONT_OK
      && iso_model_build (m) == CONT_OK
      && (f = iso_frf_alloc (m, &par, &st)) != NULL
      && iso_frf_cover (m, &par, &cover, NULL, NULL, &r) == CONT_OK)
    n = r->npoints;
  iso_frf_result_free (r);
  iso_frf_free (f);
  iso_model_free (m);
  return n;
}

int
main (int argc, char **argv)
{
  size_t N = 30, i, n = 0;
  double *t;
  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  if (argc > 1)
    N = (size_t) strtoul (argv[1], NULL, 10);
  if (N < 1)
    N = 1;
  t = malloc (N * sizeof *t);
  if (t == NULL)
    return 1;
  one_call (); /* warm up */
  for (i = 0; i < N; i++)
    {
      double t0 = wall ();
      n = one_call ();
      t[i] = wall () - t0;
    }
  qsort (t, N, sizeof *t, cmp);
  printf ("points %zu\nc_median_s %.6f\n", n, t[N / 2]);
  free (t);
  return n > 0 ? 0 : 1;
}
