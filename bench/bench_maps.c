/* bench/bench_maps.c -- timings of the Taylor validity maps:
 * the three thesis tables (H = 1) and a N x N (Zhat, xi) map of orders
 * 3, 5, 7 at H = 1, on 1 thread and on all threads.
 *
 * Part of isocont.  Licence: GPL (as GSL).
 * usage: bench_maps [N]   (default 100; Zhat 0.03..0.08, xi 0.015..0.03) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "iso_map.h"

static double
run_tables (int threads, size_t *nunb)
{
  static const double xi[4] = { 0.015, 0.017, 0.02, 0.022 };
  static const double z3[4] = { 0.030, 0.034, 0.036, 0.040 };
  static const double z5[5] = { 0.030, 0.035, 0.040, 0.060, 0.080 };
  static const double z7[5] = { 0.030, 0.035, 0.043, 0.045, 0.055 };
  static const int ord[3] = { 3, 5, 7 };
  const double *zs[3] = { z3, z5, z7 };
  size_t nz[3] = { 4, 5, 5 }, k, i;
  double total = 0.0;
  iso_map_params par = iso_map_params_default ();
  *nunb = 0;
  for (k = 0; k < 3; k++)
    {
      iso_map_taylor_spec sp;
      iso_map_taylor_result *r = NULL;
      char err[256];
      memset (&sp, 0, sizeof sp);
      sp.norders = 1;
      sp.orders = &ord[k];
      sp.nxi = 4;
      sp.xi = xi;
      sp.nzhat = nz[k];
      sp.zhat = zs[k];
      sp.threads = threads;
      if (iso_map_taylor (&sp, &par, NULL, NULL, &r, err, sizeof err) != CONT_OK)
        fprintf (stderr, "table %zu: %s\n", k,
                 r ? iso_map_taylor_message (r) : err);
      if (r)
        {
          total += r->time_s;
          for (i = 0; i < r->ncells; i++)
            *nunb += (size_t) r->cells[i].order[0].unbounded;
        }
      iso_map_taylor_free (r);
    }
  return total;
}

static double
run_map (size_t N, int threads, size_t *nunb, size_t *nfail)
{
  static const int ord[3] = { 3, 5, 7 };
  double *z = malloc (N * sizeof *z), *x = malloc (N * sizeof *x), t;
  iso_map_taylor_spec sp;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_result *r = NULL;
  char err[256];
  size_t i, j;
  for (i = 0; i < N; i++)
    {
      z[i] = 0.03 + 0.05 * (double) i / (double) (N > 1 ? N - 1 : 1);
      x[i] = 0.015 + 0.015 * (double) i / (double) (N > 1 ? N - 1 : 1);
    }
  memset (&sp, 0, sizeof sp);
  sp.norders = 3;
  sp.orders = ord;
  sp.nxi = N;
  sp.xi = x;
  sp.nzhat = N;
  sp.zhat = z;
  sp.threads = threads;
  if (iso_map_taylor (&sp, &par, NULL, NULL, &r, err, sizeof err) != CONT_OK)
    fprintf (stderr, "map: %s\n", r ? iso_map_taylor_message (r) : err);
  *nunb = *nfail = 0;
  t = r ? r->time_s : -1.0;
  if (r)
    {
      *nfail = r->nfailed;
      for (i = 0; i < r->ncells; i++)
        for (j = 0; j < 3; j++)
          *nunb += (size_t) r->cells[i].order[j].unbounded;
    }
  iso_map_taylor_free (r);
  free (z);
  free (x);
  return t;
}

int
main (int argc, char **argv)
{
  size_t N = argc > 1 ? (size_t) atol (argv[1]) : 100, nu, nf;
  int nthr = iso_map_threads (0);
  double t;
  clock_t c0;
  gsl_set_error_handler_off ();
  /* wall-clock time (the target) and process CPU time (all threads; on a
   * loaded machine the wall time is inflated, the CPU time is not) */
  c0 = clock ();
  t = run_tables (1, &nu);
  printf ("thesis tables 3-2..3-4 (56 cells, H = 1), 1 thread:  %.3f s wall, "
          "%.3f s CPU  (%zu unbounded)\n", t,
          (double) (clock () - c0) / CLOCKS_PER_SEC, nu);
  c0 = clock ();
  t = run_tables (0, &nu);
  printf ("thesis tables 3-2..3-4 (56 cells, H = 1), %d threads: %.3f s wall, "
          "%.3f s CPU\n", nthr, t, (double) (clock () - c0) / CLOCKS_PER_SEC);
  c0 = clock ();
  t = run_map (N, 0, &nu, &nf);
  printf ("%zu x %zu map, orders 3,5,7, H = 1, %d threads: %.2f s wall, %.2f s "
          "CPU  (%zu unbounded order-cells, %zu failed cells)\n",
          N, N, nthr, t, (double) (clock () - c0) / CLOCKS_PER_SEC, nu, nf);
  return 0;
}
