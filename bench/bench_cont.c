/* bench/bench_cont.c -- cost per point of isocont cont and backbone against
 * frf on the same model (Hill stability at every point for frf and cont):
 *   duffing  zeta 0.05, H 7: frf Omega 0.5..3; cont F 0.01..0.8 at Omega
 *            1.5; backbone amplitude 0.01..1.5
 *   qzs      table defaults, H 5: frf Omega 0.3..3; cont Zhat 0.005..0.06 at
 *            Omega 1.2; backbone amplitude 0.001..0.5
 *   friction1 defaults, H 5: frf Omega 0.3..3; cont Fs_hat 0.006..0.02 at
 *            Omega 1; backbone amplitude 0.001..0.2
 * usage: bench_cont [N]  (median CPU time of N runs, default 5).  Prints per
 * model and analysis the points and the time per point. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "iso.h"
#include "iso_cont.h"
#include "iso_frf.h"

void openblas_set_num_threads (int num_threads);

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

typedef struct
{
  const char *model, *set, *param;
  size_t nh;
  double w0, w1, omega, q0, q1, a0, a1;
} bench_case;

static void
run_case (const bench_case *B, int N)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (B->model));
  double t[3][64];
  size_t np[3] = { 0, 0, 0 };
  int i, k;
  if (B->set)
    iso_model_set_str (m, B->set);
  iso_model_build (m);
  for (i = 0; i < N && i < 64; i++)
    {
      iso_frf_params fp = iso_frf_params_default ();
      iso_cont_params cp = iso_cont_params_default ();
      iso_backbone_params bp = iso_backbone_params_default ();
      iso_frf_result *fr = NULL;
      iso_cont_result *cr = NULL;
      iso_backbone_result *br = NULL;
      double c0;
      fp.nh = cp.frf.nh = bp.nh = B->nh;
      fp.omega_start = B->w0;
      fp.omega_end = B->w1;
      c0 = cpu ();
      iso_frf_run (m, &fp, NULL, NULL, &fr);
      t[0][i] = cpu () - c0;
      np[0] = fr ? fr->npoints : 0;
      cp.omega = B->omega;
      cp.q0 = B->q0;
      cp.q1 = B->q1;
      c0 = cpu ();
      iso_cont_run (m, B->param, &cp, NULL, NULL, &cr);
      t[1][i] = cpu () - c0;
      np[1] = cr ? cr->branch->npoints : 0;
      bp.a0 = B->a0;
      bp.a1 = B->a1;
      c0 = cpu ();
      iso_backbone_run (m, &bp, &br);
      t[2][i] = cpu () - c0;
      np[2] = br ? br->npoints : 0;
      iso_frf_result_free (fr);
      iso_cont_result_free (cr);
      iso_backbone_result_free (br);
    }
  for (k = 0; k < 3; k++)
    {
      static const char *name[3] = { "frf", "cont", "backbone" };
      qsort (t[k], (size_t) (N < 64 ? N : 64), sizeof t[k][0], cmp);
      printf ("%-10s H=%-2zu %-9s %5zu points  %9.3f ms  %8.4f ms/point\n",
              B->model, B->nh, name[k], np[k], 1e3 * t[k][N / 2],
              np[k] ? 1e3 * t[k][N / 2] / (double) np[k] : 0.0);
    }
  iso_model_free (m);
}

int
main (int argc, char **argv)
{
  static const bench_case C[] = {
    { "duffing", "zeta=0.05", "F", 7, 0.5, 3, 1.5, 0.01, 0.8, 0.01, 1.5 },
    { "qzs", NULL, "Zhat", 5, 0.3, 3, 1.2, 0.005, 0.06, 0.001, 0.5 },
    { "friction1", NULL, "Fs_hat", 5, 0.3, 3, 1.0, 0.006, 0.02, 0.001, 0.2 }
  };
  int N = argc > 1 ? atoi (argv[1]) : 5;
  size_t i;
  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  if (N < 1)
    N = 1;
  for (i = 0; i < sizeof C / sizeof C[0]; i++)
    run_case (&C[i], N);
  return 0;
}
