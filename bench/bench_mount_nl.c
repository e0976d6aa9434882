/* bench/bench_mount_nl.c -- the FRF of the
 * nonlinear six-DOF mount at H = 5 (HB_ALL: 6 (2 5 + 1) = 66 unknowns)
 * with Hill stability at every point.
 *
 * The system is examples/mount/thesis_nonlinear.json (the thesis mount
 * with an HSLDS element on the vertical axis of each isolator, read by
 * iso_mount_nsys_read_file).  The trace is run with Hill stability and
 * without (same options otherwise); the Hill step is also timed directly
 * on the stored points (Hill matrices + flq_hill per point).  Reports
 * points, folds, wall and CPU time (medians over the repetitions) and the
 * share of the Hill step.
 *
 * Usage: [BENCH_NT=nt] [BENCH_XREF=m] [BENCH_WREF=rad/s] bench_mount_nl
 *        [repetitions [FILE.json]]   (default 3, the example file of the
 * source tree; nt AFT samples, default the model's; continuation scales,
 * default the elements' length a and the centre of the range) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "iso.h"
#include "iso_io.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif
#define NH 5
#define MAXREP 50

/* small matrices run fastest on one OpenBLAS thread */
void openblas_set_num_threads (int num_threads);

static double
clk (clockid_t id)
{
  struct timespec ts;
  clock_gettime (id, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
cmp (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

static double
median (double v[], size_t n)
{
  qsort (v, n, sizeof v[0], cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int
main (int argc, char **argv)
{
  const char *path = MOUNT_EXAMPLES "/thesis_nonlinear.json";
  size_t reps = 3, r, k;
  char err[512];
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *mod = NULL;
  iso_frf *fh = NULL, *fn = NULL;
  iso_frf_params par;
  iso_frf_result *res = NULL;
  double wall_h[MAXREP], cpu_h[MAXREP], wall_n[MAXREP], cpu_n[MAXREP];
  double wall_d[MAXREP], cpu_d[MAXREP], cpu_m[MAXREP], xref, wref;
  double fref = 0;
  size_t npts = 0, npts_n = 0, nfolds = 0, nunst = 0, e;
  int st;

  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  if (argc > 1)
    reps = (size_t) strtoul (argv[1], NULL, 10);
  if (reps < 1 || reps > MAXREP)
    reps = 3;
  if (argc > 2)
    path = argv[2];
  st = iso_mount_nsys_read_file (path, &S, err, sizeof err);
  if (st)
    {
      fprintf (stderr, "bench_mount_nl: %s\n", err);
      return 1;
    }
  T = nsys_model_type (S, err, sizeof err);
  mod = T ? iso_model_alloc (T) : NULL;
  if (!mod || iso_model_build (mod) != CONT_OK)
    {
      fprintf (stderr, "bench_mount_nl: model: %s\n",
               mod ? iso_model_errmsg (mod) : err);
      return 1;
    }
  /* reference scales: the length of the elements (else Z), the centre
   * of the range, k x_ref */
  xref = 0;
  for (e = 0; e < S->nelem; e++)
    xref = fmax (xref, S->elem[e].a.v);
  if (!(xref > 0))
    xref = S->base_amp.v;
  wref = S->range[1] > 0 ? 0.5 * (S->range[0] + S->range[1]) : 100.0;
  if (getenv ("BENCH_XREF"))
    xref = atof (getenv ("BENCH_XREF"));
  if (getenv ("BENCH_WREF"))
    wref = atof (getenv ("BENCH_WREF"));
  for (k = 0; k < 36; k += 7)
    fref = fmax (fref, S->K[k]);
  for (e = 0; e < S->nelem; e++)
    fref = fmax (fref, S->elem[e].k.v);
  fref *= xref;
  par = iso_frf_params_default ();
  par.nh = NH;
  if (getenv ("BENCH_NT"))
    par.nt = (size_t) strtoul (getenv ("BENCH_NT"), NULL, 10);
  par.flags = HB_ALL;
  par.omega_start = S->range[0];
  par.omega_end = S->range[1];
  par.stability = ISO_FRF_STAB_HILL;
  par.store_coeffs = 1;
  if (iso_frf_params_scale (&par, xref, wref, fref) != CONT_OK)
    {
      fprintf (stderr, "bench_mount_nl: bad reference scales %g %g %g\n",
               xref, wref, fref);
      return 1;
    }
  fh = iso_frf_alloc (mod, &par, &st);
  par.stability = ISO_FRF_STAB_NONE;
  par.store_coeffs = 0;
  fn = iso_frf_alloc (mod, &par, &st);
  if (!fh || !fn)
    {
      fprintf (stderr, "bench_mount_nl: iso_frf_alloc failed (%d)\n", st);
      return 1;
    }
  for (r = 0; r < reps; r++)
    {
      iso_frf_result *rn = NULL;
      double w0, c0;
      iso_frf_result_free (res);
      res = NULL;
      w0 = clk (CLOCK_MONOTONIC);
      c0 = clk (CLOCK_PROCESS_CPUTIME_ID);
      st = iso_frf_trace (fh, iso_model_p (mod), NULL, NULL, NULL, &res);
      wall_h[r] = clk (CLOCK_MONOTONIC) - w0;
      cpu_h[r] = clk (CLOCK_PROCESS_CPUTIME_ID) - c0;
      if (st != CONT_OK)
        {
          fprintf (stderr, "bench_mount_nl: trace stopped: %s (%s)\n",
                   cont_strerror (st), res ? res->message : "");
          return 1;
        }
      w0 = clk (CLOCK_MONOTONIC);
      c0 = clk (CLOCK_PROCESS_CPUTIME_ID);
      st = iso_frf_trace (fn, iso_model_p (mod), NULL, NULL, NULL, &rn);
      wall_n[r] = clk (CLOCK_MONOTONIC) - w0;
      cpu_n[r] = clk (CLOCK_PROCESS_CPUTIME_ID) - c0;
      npts_n = rn ? rn->npoints : 0;
      iso_frf_result_free (rn);
      /* the Hill step alone on every stored point */
      {
        int s2;
        flq_workspace *w = flq_workspace_alloc (6, NH, &s2);
        hb_model *hm = iso_frf_hb_model (fh);
        double *p = malloc (iso_model_np (mod) * sizeof *p);
        size_t n = res->ncoef;
        if (!w || !p)
          return 1;
        memcpy (p, iso_model_p (mod), iso_model_np (mod) * sizeof *p);
        w0 = clk (CLOCK_MONOTONIC);
        c0 = clk (CLOCK_PROCESS_CPUTIME_ID);
        cpu_m[r] = 0;
        for (k = 0; k < res->npoints; k++)
          {
            flq_result fr;
            const double *J, *D1, *D2;
            size_t nf;
            double cm = clk (CLOCK_PROCESS_CPUTIME_ID);
            p[0] = res->omega[k];
            if (hb_model_hill_matrices (hm, res->X + k * n, p, &J, &D1, &D2,
                                        &nf)
                != CONT_OK)
              {
                fprintf (stderr, "bench_mount_nl: Hill matrices failed\n");
                return 1;
              }
            cpu_m[r] += clk (CLOCK_PROCESS_CPUTIME_ID) - cm;
            if (flq_hill (w, hb_model_full_plan (hm), J, D1, D2, p[0],
                          FLQ_IMAG, par.stab_tol, &fr)
                != CONT_OK)
              {
                fprintf (stderr, "bench_mount_nl: flq_hill failed\n");
                return 1;
              }
          }
        wall_d[r] = clk (CLOCK_MONOTONIC) - w0;
        cpu_d[r] = clk (CLOCK_PROCESS_CPUTIME_ID) - c0;
        flq_workspace_free (w);
        free (p);
      }
    }
  npts = res->npoints;
  nfolds = res->nfolds;
  nunst = res->nunstable;
  {
    double wh = median (wall_h, reps), ch = median (cpu_h, reps);
    double wn = median (wall_n, reps), cn = median (cpu_n, reps);
    double wd = median (wall_d, reps), cd = median (cpu_d, reps);
    double cm = median (cpu_m, reps);
    printf ("nonlinear six-DOF mount FRF (%s)\n", path);
    printf ("  H = %d, HB_ALL, nt = %zu: %zu unknowns, %zu HSLDS/other "
            "elements, Omega %.2f .. %.2f rad/s (%.2f .. %.2f Hz)\n",
            NH, hb_plan_nt (iso_frf_plan (fh)), iso_frf_n (fh), S->nelem,
            par.omega_start, par.omega_end, par.omega_start / (2 * M_PI),
            par.omega_end / (2 * M_PI));
    printf ("  points %zu (%zu without stability), folds %zu, unstable "
            "ranges %zu, peak A1 %.4f at %.3f Hz\n",
            npts, npts_n, nfolds, nunst, res->peak.A1,
            res->peak.omega / (2 * M_PI));
    printf ("  residuals %zu, Jacobians %zu, failed steps %zu, other "
            "events (BP/PD/NS/stab) %zu\n",
            res->nfev, res->njev, res->nfailed, res->nbif);
    {
      FILE *la = fopen ("/proc/loadavg", "r");
      double l1 = NAN;
      if (la)
        {
          if (fscanf (la, "%lf", &l1) != 1)
            l1 = NAN;
          fclose (la);
        }
      printf ("  median of %zu repetitions (load average %.2f):\n", reps,
              l1);
    }
    printf ("    trace with Hill at every point: wall %.3f s, CPU %.3f s "
            "(%.2f ms CPU per point)\n",
            wh, ch, 1e3 * ch / (double) npts);
    printf ("    trace without stability:        wall %.3f s, CPU %.3f s\n",
            wn, cn);
    printf ("    Hill step alone on the %zu points: wall %.3f s, CPU %.3f s "
            "(%.3f ms per point)\n",
            npts, wd, cd, 1e3 * cd / (double) npts);
    printf ("      of which the Hill matrices (J, D1, D2 on the full set) "
            "%.3f s CPU, the eigenproblem (flq_hill) %.3f s CPU\n",
            cm, cd - cm);
    printf ("  share of the Hill step: %.1f %% of the CPU time "
            "(direct timing), %.1f %% (difference of the two traces)\n",
            100 * cd / ch, 100 * (ch - cn) / ch);
  }
  iso_frf_result_free (res);
  iso_frf_free (fh);
  iso_frf_free (fn);
  iso_model_free (mod);
  nsys_model_type_free (T);
  nsys_free (S);
  return 0;
}
