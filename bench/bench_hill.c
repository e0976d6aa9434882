/* bench/bench_hill.c -- per-call cost of the Floquet stability routines.
 *
 * Traces the H = 7, zeta = 0.01 Duffing FRF (x'' + 2 zeta x' + x + x^3 =
 * 0.1 cos Omega tau, Omega 0.5 -> 3) once, keeps its points, and times on
 * them: building the Hill matrices, flq_hill with criterion (a) only
 * (eigenvalues only), with both criteria (eigenvectors), the raw dgeev of
 * the 30 x 30 companion matrix, and flq_monodromy at two tolerances.
 * Then the whole FRF with stability at every point (none / Hill (a) /
 * monodromy).  Prints medians over the repetitions.
 *
 * Usage: [BENCH_WALL=1] bench_hill [repetitions]   (default 20) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <lapacke.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"

/* OpenBLAS (the BLAS this project links): small matrices run fastest on one
 * thread; threads only add overhead on 2 cores. */
void openblas_set_num_threads (int num_threads);

enum { P_OMEGA = 0, P_ZETA, P_BETA, P_F, NP };
#define NH 7
#define NX (2 * NH + 1)
#define MAXPTS 2000

static int
duf_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
         double K[], void *params)
{
  (void) ndof, (void) np, (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[P_ZETA];
  K[0] = 1.0;
  return 0;
}

static int
duf_force (size_t ndof, size_t nt, const double theta[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) theta, (void) qd, (void) np, (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = p[P_BETA] * q[j] * q[j] * q[j];
      if (df_dq)
        df_dq[j] = 3.0 * p[P_BETA] * q[j] * q[j];
    }
  return 0;
}

static int
duf_excite (const hb_plan *hp, double omega, size_t np, const double p[],
            double Fex[], void *params)
{
  (void) omega, (void) np, (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = p[P_F];
  return 0;
}

/* Process CPU time: on a shared, loaded machine it is a steadier measure
 * of the work than wall time (run with OPENBLAS_NUM_THREADS=1 so that it
 * counts no spinning BLAS threads); BENCH_WALL=1 selects wall time. */
static int use_wall = 0;

static double
now (void)
{
  struct timespec ts;
  clock_gettime (use_wall ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID, &ts);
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

/* Traces the FRF; stores the points if xs != NULL.  Returns the points. */
static size_t
trace (hb_model *hm, flq_ctx *ctx, double *xs, double *ps)
{
  cont_model m;
  cont_params cp = cont_params_default ();
  cont_stepper *s;
  double p[NP] = { 0.5, 0.01, 1.0, 0.1 }, X[NX] = { 0 };
  size_t npt = 0;
  int st;
  hb_model_cont (hm, &m);
  if (ctx != NULL)
    {
      m.stability = flq_cont_stability;
      m.nmu = 2;
      m.stab_params = ctx;
      cp.stability = 1;
    }
  cp.ip = P_OMEGA;
  cp.lambda_min = 0.5;
  cp.lambda_max = 3.0;
  /* start: the single-harmonic small solution at 0.5 */
  X[1] = 0.1 / (1.0 - 0.25);
  s = cont_stepper_alloc (&m, &cp, &st);
  if (!s)
    return 0;
  st = cont_stepper_init (s, X, p, +1);
  while (st == CONT_OK || st == CONT_POINT || st == CONT_EVENT)
    {
      if (xs != NULL && npt < MAXPTS)
        {
          memcpy (xs + npt * NX, cont_stepper_x (s), NX * sizeof (double));
          memcpy (ps + npt * NP, cont_stepper_p (s), NP * sizeof (double));
        }
      npt++;
      st = cont_step (s);
    }
  if (st != CONT_DONE)
    fprintf (stderr, "trace stopped: %s (%s)\n", cont_strerror (st),
             cont_stepper_errmsg (s));
  cont_stepper_free (s);
  return npt;
}

int
main (int argc, char **argv)
{
  size_t reps = argc > 1 ? (size_t) strtoul (argv[1], NULL, 10) : 20;
  hb_system sys = { 0 };
  hb_model *hm;
  flq_workspace *w;
  flq_result res;
  double *xs, *ps, *Js, *D1s, *D2s, *As, *tm;
  double A[4 * NX * NX], wr[2 * NX], wi[2 * NX], work[64 * 2 * NX], dummy;
  size_t npt, i, r;
  int st;

  gsl_set_error_handler_off ();
  openblas_set_num_threads (1);
  use_wall = getenv ("BENCH_WALL") != NULL && atoi (getenv ("BENCH_WALL")) != 0;
  if (reps == 0)
    reps = 1;
  sys.ndof = 1;
  sys.np = NP;
  sys.iomega = P_OMEGA;
  sys.mck = duf_mck;
  sys.force = duf_force;
  sys.force_jac = HB_JAC_LOCAL;
  sys.excite = duf_excite;
  hm = hb_model_alloc (&sys, NH, 0, HB_ALL, &st);
  w = flq_workspace_alloc (1, NH, &st);
  xs = malloc (MAXPTS * NX * sizeof (double));
  ps = malloc (MAXPTS * NP * sizeof (double));
  Js = malloc (MAXPTS * NX * NX * sizeof (double));
  D1s = malloc (MAXPTS * NX * NX * sizeof (double));
  D2s = malloc (MAXPTS * NX * NX * sizeof (double));
  As = malloc (MAXPTS * 4 * NX * NX * sizeof (double));
  tm = malloc (reps * sizeof (double));
  if (!hm || !w || !xs || !ps || !Js || !D1s || !D2s || !As || !tm)
    {
      fprintf (stderr, "allocation failed\n");
      return 1;
    }
  npt = trace (hm, NULL, xs, ps);
  if (npt > MAXPTS)
    npt = MAXPTS;
  printf ("Duffing H = %d, zeta = 0.01: %zu points on Omega 0.5 -> 3, "
          "companion %d x %d, %zu repetitions, %s time\n", NH, npt, 2 * NX,
          2 * NX, reps, use_wall ? "wall" : "CPU");
  for (i = 0; i < npt; i++)
    {
      const double *J, *D1, *D2;
      size_t nf;
      hb_model_hill_matrices (hm, xs + i * NX, ps + i * NP, &J, &D1, &D2, &nf);
      memcpy (Js + i * NX * NX, J, NX * NX * sizeof (double));
      memcpy (D1s + i * NX * NX, D1, NX * NX * sizeof (double));
      memcpy (D2s + i * NX * NX, D2, NX * NX * sizeof (double));
      {
        /* companion [[0, I], [-J, -D1]] (D2 = I here), column-major */
        double *a = As + i * 4 * NX * NX;
        size_t rr, cc;
        memset (a, 0, 4 * NX * NX * sizeof (double));
        for (rr = 0; rr < NX; rr++)
          {
            a[rr + (NX + rr) * 2 * NX] = 1.0;
            for (cc = 0; cc < NX; cc++)
              {
                a[(NX + rr) + cc * 2 * NX] = -J[rr * NX + cc];
                a[(NX + rr) + (NX + cc) * 2 * NX] = -D1[rr * NX + cc];
              }
          }
      }
    }

#define TIME_PER_CALL(label, ...)                                             \
  do                                                                          \
    {                                                                         \
      for (r = 0; r < reps; r++)                                              \
        {                                                                     \
          double t0 = now ();                                                 \
          for (i = 0; i < npt; i++)                                           \
            {                                                                 \
              __VA_ARGS__;                                                    \
            }                                                                 \
          tm[r] = (now () - t0) / (double) npt;                               \
        }                                                                     \
      printf ("  %-44s %9.2f us/call\n", label, 1e6 * median (tm, reps));    \
    }                                                                         \
  while (0)

  TIME_PER_CALL ("hb_model_hill_matrices", {
    const double *J, *D1, *D2;
    size_t nf;
    hb_model_hill_matrices (hm, xs + i * NX, ps + i * NP, &J, &D1, &D2, &nf);
  });
  TIME_PER_CALL ("dgeev 30x30, eigenvalues only (reference)", {
    memcpy (A, As + i * 4 * NX * NX, sizeof A);
    LAPACKE_dgeev_work (LAPACK_COL_MAJOR, 'N', 'N', 2 * NX, A, 2 * NX, wr, wi,
                        &dummy, 1, &dummy, 1, work, 64 * 2 * NX);
  });
  TIME_PER_CALL ("flq_hill, criterion (a): eigenvalues only", {
    flq_hill (w, hb_model_full_plan (hm), Js + i * NX * NX, D1s + i * NX * NX,
              D2s + i * NX * NX, ps[i * NP + P_OMEGA], FLQ_IMAG, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_hill, criterion (b): eigenvectors", {
    flq_hill (w, hb_model_full_plan (hm), Js + i * NX * NX, D1s + i * NX * NX,
              D2s + i * NX * NX, ps[i * NP + P_OMEGA], FLQ_VECTOR, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_hill, both criteria", {
    flq_hill (w, hb_model_full_plan (hm), Js + i * NX * NX, D1s + i * NX * NX,
              D2s + i * NX * NX, ps[i * NP + P_OMEGA], FLQ_BOTH, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_hill_model (a) (matrices + eigenvalues)", {
    flq_hill_model (w, hm, xs + i * NX, ps + i * NP, FLQ_IMAG, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_monodromy, eps = 1e-8", {
    flq_monodromy (w, hm, xs + i * NX, ps + i * NP, 1e-8, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_monodromy, eps = 1e-10", {
    flq_monodromy (w, hm, xs + i * NX, ps + i * NP, 1e-10, 1e-7, &res);
  });
  TIME_PER_CALL ("flq_monodromy, eps = 1e-12", {
    flq_monodromy (w, hm, xs + i * NX, ps + i * NP, 1e-12, 1e-7, &res);
  });

  {
    flq_ctx ctx;
    const char *names[] = { "none", "Hill (a)", "Hill (a)+(b)",
                            "monodromy 1e-10" };
    unsigned methods[] = { 0, FLQ_IMAG, FLQ_BOTH, 0 };
    size_t k, n = 0;
    ctx.hm = hm;
    ctx.w = w;
    ctx.tol = 1e-7;
    ctx.eps = 1e-10;
    ctx.disagreements = 0;
    for (k = 0; k < 4; k++)
      {
        ctx.method = methods[k];
        for (r = 0; r < reps; r++)
          {
            double t0 = now ();
            n = trace (hm, k == 0 ? NULL : &ctx, NULL, NULL);
            tm[r] = now () - t0;
          }
        printf ("  whole FRF, stability %-16s %5zu points %9.3f ms/FRF\n",
                names[k], n, 1e3 * median (tm, reps));
      }
  }

  free (xs);
  free (ps);
  free (Js);
  free (D1s);
  free (D2s);
  free (As);
  free (tm);
  flq_workspace_free (w);
  hb_model_free (hm);
  return 0;
}
