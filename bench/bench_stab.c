/* bench/bench_stab.c -- cost of the stability methods in an FRF
 * (doc/methods.md, "Stability from the variational equation").
 *
 *   1. Duffing (preset spec9-z001: zeta 0.01, F 0.1, Omega 0.5 -> 3) at
 *      H = 7 and H = 31: median wall time of the FRF over N runs with
 *      stability none, Hill and variational, and the stability's share
 *      (t - t_none) / t of the FRF time.
 *   2. The 20- and 50-DOF fixed-free chains of examples/systems/chain.py
 *      (cubic links k3 = 1, 1 % modal damping, F = 0.2 / n on the free
 *      end, Omega 0.9 to 1.2 times the first mode), H = 7: one FRF each
 *      with none, variational and the default (auto), and with Hill if
 *      "hill" is given (20 DOFs, about 30 s), skipped if "duffing" is
 *      given.
 * Times are CPU times of the process (median over the runs).
 *
 * usage: bench_stab [N] [hill|duffing]     (N default 20)
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"
#include "chain_fixture.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* OpenBLAS: small matrices, one thread is fastest (and fair on 2 cores). */
void openblas_set_num_threads (int num_threads);

/* CPU time of the process: the machine is shared, wall time counts the
 * other load. */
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

static const char *const names[] = { "none", "hill", "monodromy",
                                     "variational", "auto (default)" };

/* Median time of N traces of m with par (the object reused). */
static double
time_frf (const iso_model *m, iso_frf_params par, size_t N, size_t *npts,
          size_t *nun)
{
  iso_frf *f = iso_frf_alloc (m, &par, NULL);
  double *t = calloc (N, sizeof *t), med;
  size_t i;
  if (f == NULL || t == NULL)
    {
      iso_frf_free (f);
      free (t);
      return NAN;
    }
  for (i = 0; i < N; i++)
    {
      iso_frf_result *r = NULL;
      double t0 = cpu ();
      iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
      t[i] = cpu () - t0;
      if (r)
        {
          *npts = r->npoints;
          *nun = r->nunstable;
        }
      iso_frf_result_free (r);
    }
  qsort (t, N, sizeof *t, cmp);
  med = t[N / 2];
  iso_frf_free (f);
  free (t);
  return med;
}

int
main (int argc, char **argv)
{
  size_t N = 20, k, s, npts = 0, nun = 0, nh[2] = { 7, 31 };
  int with_hill = argc > 2 && strcmp (argv[2], "hill") == 0;
  iso_model *m;
  char err[256];
  nsys *S;
  iso_model_type *T;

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
      fprintf (stderr, "bench_stab: cannot build the Duffing model\n");
      return 1;
    }
  printf ("Duffing spec9-z001, median CPU time of %zu FRFs:\n", N);
  for (k = 0; k < 2; k++)
    {
      double t[4];
      int meth[3] = { ISO_FRF_STAB_NONE, ISO_FRF_STAB_HILL,
                      ISO_FRF_STAB_VARIATIONAL };
      for (s = 0; s < 3; s++)
        {
          /* a warm-up trace first: the first one pays page faults and the
           * CPU's frequency ramp */
          iso_frf_params par = iso_frf_params_default ();
          par.nh = nh[k];
          par.stability = meth[s];
          time_frf (m, par, 1 + N / 10, &npts, &nun);
          t[meth[s]] = time_frf (m, par, N, &npts, &nun);
          printf ("  H %2zu  %-11s %8.2f ms  (%zu points, %zu unstable "
                  "ranges)\n", nh[k], names[meth[s]], 1e3 * t[meth[s]], npts,
                  nun);
        }
      printf ("  H %2zu  stability share: Hill %.0f %%, variational %.0f %%\n",
              nh[k], 100.0 * (t[1] - t[0]) / t[1],
              100.0 * (t[3] - t[0]) / t[3]);
    }
  iso_model_free (m);

  if (argc > 2 && strcmp (argv[2], "duffing") == 0)
    return 0;
  for (k = 0; k < 2; k++)
    {
      size_t n = k == 0 ? 20 : 50;
      double w1 = 2.0 * sin (M_PI / (2.0 * (2.0 * (double) n + 1.0)));
      S = make_chain (n, 1.0, 0.2 / (double) n);
      if (S != NULL) /* this bench's range: [1, 4] pi / (2 n + 1) */
        {
          S->range[0] = M_PI / (2.0 * n + 1.0);
          S->range[1] = 4.0 * S->range[0];
        }
      T = S ? nsys_model_type (S, err, sizeof err) : NULL;
      m = T ? iso_model_alloc (T) : NULL;
      if (m == NULL || iso_model_build (m) != CONT_OK)
        {
          fprintf (stderr, "bench_stab: cannot build the chain: %s\n", err);
          return 1;
        }
      printf ("%zu-DOF chain, H 7, one FRF (CPU time):\n", n);
      for (s = 0; s < 5; s++)
        {
          iso_frf_params par = iso_frf_params_default ();
          double t;
          if (s == ISO_FRF_STAB_MONODROMY
              || (s == ISO_FRF_STAB_HILL && (!with_hill || n > 20)))
            continue;
          par.nh = 7;
          par.stability = (int) s;
          par.omega_start = 0.9 * w1;
          par.omega_end = 1.2 * w1;
          par.cont.ds_max = 0.25 * 20.0 / (double) n;
          t = time_frf (m, par, 1, &npts, &nun);
          printf ("  %-11s %8.2f s  (%zu points, %zu unstable ranges)\n",
                  names[s], t, npts, nun);
        }
      iso_model_free (m);
      nsys_model_type_free (T);
      nsys_free (S);
    }
  return 0;
}
