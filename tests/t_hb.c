/* tests/t_hb.c -- harmonic balance + continuation against closed forms:
 * plan round trips, the linear base-excited oscillator (doc/models.md), and the
 * force-excited Duffing oscillator (doc/validation.md) folds and peak at H = 1 (closed
 * form) and H = 7 (converged peer values). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>


#include "cont.h"
#include "hb.h"
#include "fixtures.h"
#include "tap.h"

/* p = (Omega, zeta, beta, F) */
typedef struct
{
  int base; /* 1: linear base-excited u'' + 2 xi u' + u = Omega^2 Z sin */
} sysdata;

static int
cubic (size_t nd, size_t nt, const double th[], const double q[],
       const double qd[], size_t np, const double p[], double f[],
       double dfq[], double dfv[], void *params)
{
  size_t j;
  (void) nd;
  (void) th;
  (void) qd;
  (void) np;
  (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = p[2] * q[j] * q[j] * q[j];
      if (dfq)
        {
          dfq[j] = 3.0 * p[2] * q[j] * q[j];
          dfv[j] = 0.0;
        }
    }
  return 0;
}

static int
excite (const hb_plan *hp, double w, size_t np, const double p[],
        double Fex[], void *params)
{
  const sysdata *d = params;
  (void) np;
  if (d->base)
    Fex[hb_plan_index (hp, 1, HB_SIN, 0)] = w * w * p[3];
  else
    Fex[hb_plan_index (hp, 1, HB_COS, 0)] = p[3];
  return 0;
}

/* user test: d|x1|^2/ds = 2 (a1 t_a1 + b1 t_b1)  (peak of the first harmonic) */
typedef struct
{
  size_t ia, ib;
} peakdata;

static int
peak_g (size_t n, const double x[], size_t np, const double p[],
        const double t[], double *g, void *params)
{
  const peakdata *pd = params;
  (void) n;
  (void) np;
  (void) p;
  *g = x[pd->ia] * t[pd->ia] + x[pd->ib] * t[pd->ib];
  return 0;
}

static void
test_plan (void)
{
  int st;
  hb_plan *hp = hb_plan_alloc (2, 5, 0, HB_ALL, &st);
  double X[22], q[64 * 2], dq[64 * 2], Y[22], qq[2], dqq[2];
  size_t i, n;
  double err = 0, err2 = 0;
  tap_ok (hp && st == CONT_OK && hb_plan_size (hp) == 22
              && hb_plan_nt (hp) == 32,
          "plan: n = ndof (2H+1), default nt = 32 for H = 5");
  n = hb_plan_size (hp);
  for (i = 0; i < n; i++)
    X[i] = sin (1.3 * (double) i + 0.7);
  hb_to_time (hp, X, q, dq);
  hb_from_time (hp, q, Y);
  for (i = 0; i < n; i++)
    err = fmax (err, fabs (X[i] - Y[i]));
  tap_close (err, 0.0, 1e-14, "plan: projection inverts synthesis");
  hb_eval (hp, X, 2 * M_PI * 3.0 / 32.0, qq, dqq);
  err2 = fmax (fabs (qq[0] - q[6]), fabs (qq[1] - q[7]));
  err2 = fmax (err2, fabs (dqq[1] - dq[7]));
  tap_close (err2, 0.0, 1e-13, "plan: hb_eval agrees with hb_to_time");
  tap_ok (hb_plan_index (hp, 3, HB_SIN, 1) == (1 + 2 * 2 + 1) * 2 + 1,
          "plan: index of (k = 3, sin, dof 1)");
  tap_ok (hb_plan_index (hp, 6, HB_COS, 0) == (size_t) -1
              && hb_plan_index (hp, 0, HB_COS, 0) == (size_t) -1,
          "plan: out-of-set indices are -1");
  hb_plan_free (hp);
  hp = hb_plan_alloc (1, 7, 0, HB_ODD, &st);
  tap_ok (hp && hb_plan_size (hp) == 8 && hb_plan_harmonic (hp, 3) == 7
              && hb_plan_index (hp, 2, HB_COS, 0) == (size_t) -1,
          "plan: odd set 1,3,5,7");
  hb_plan_free (hp);
  tap_ok (hb_plan_alloc (1, 0, 0, HB_ALL, &st) == NULL && st == CONT_EINVAL,
          "plan: H = 0 -> EINVAL");
  tap_ok (hb_plan_alloc (1, 5, 8, HB_ALL, &st) == NULL && st == CONT_EINVAL,
          "plan: nt < 2H+1 -> EINVAL");
  tap_ok (hb_plan_alloc (0, 5, 0, HB_ALL, &st) == NULL,
          "plan: ndof = 0 -> EINVAL");
  hb_plan_free (NULL);
}

static void
test_linear (void)
{
  sysdata d = { 1 };
  hb_system sys;
  hb_model *hm;
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double p[4] = { 0.05, 0.05, 0.0, 0.01 };
  double X[15];
  double xi = p[1], Z = p[3], errT = 0, errP = 0;
  int st, npts = 0;
  sys = fx_sdof (4, fx_osc_mck, NULL, HB_JAC_NONE, excite);
  sys.params = &d;
  hm = hb_model_alloc (&sys, 7, 0, HB_ALL, &st);
  tap_ok (hm != NULL, "linear: model");
  hb_model_cont (hm, &m);
  par.lambda_max = 5.0;
  par.ds_max = 0.1;
  memset (X, 0, sizeof X);
  s = cont_stepper_alloc (&m, &par, &st);
  st = cont_stepper_init (s, X, p, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      const double *x = cont_stepper_x (s);
      double w = cont_stepper_lambda (s);
      double a1 = x[1], b1 = x[2];
      double T = hypot (a1, b1 + Z) / Z;
      double Tc = sqrt (1 + pow (2 * xi * w, 2))
                  / sqrt (pow (1 - w * w, 2) + pow (2 * xi * w, 2));
      double ph = atan2 (a1, b1 + Z);
      /* x/z = (1 + 2 i xi w) / (1 - w^2 + 2 i xi w) */
      double phc = atan2 (2 * xi * w, 1) - atan2 (2 * xi * w, 1 - w * w);
      errT = fmax (errT, fabs (T - Tc) / Tc);
      errP = fmax (errP, fabs (ph - phc));
      npts++;
    }
  tap_ok (st == CONT_DONE, "linear: traced to Omega = 5 (%d points)", npts);
  tap_close (errT, 0.0, 1e-10, "linear: T_a equals the closed form");
  tap_close (errP, 0.0, 1e-10, "linear: phase equals the closed form");
  cont_stepper_free (s);
  hb_model_free (hm);
}

/* trace the Duffing FRF, return folds and the peak */
static int
duffing (size_t H, unsigned flags, double zeta, double folds[2],
         double famp[2], double *wpk, double *apk, size_t *npts, double *ms)
{
  sysdata d = { 0 };
  hb_system sys;
  hb_model *hm;
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double p[4] = { 0.5, zeta, 1.0, 0.1 };
  double X[64];
  peakdata pd;
  int st, nf = 0;
  clock_t c0 = clock ();
  const hb_plan *hp;
  sys = fx_sdof (4, fx_osc_mck, cubic, HB_JAC_LOCAL, excite);
  sys.params = &d;
  hm = hb_model_alloc (&sys, H, 0, flags, &st);
  hp = hb_model_plan (hm);
  hb_model_cont (hm, &m);
  pd.ia = hb_plan_index (hp, 1, HB_COS, 0);
  pd.ib = hb_plan_index (hp, 1, HB_SIN, 0);
  m.user = peak_g;
  m.user_params = &pd;
  par.lambda_min = 0.4;
  par.lambda_max = 3.0;
  par.ds = 0.05;
  par.ds_max = 0.3;
  memset (X, 0, sizeof X);
  *apk = 0;
  s = cont_stepper_alloc (&m, &par, &st);
  st = cont_stepper_init (s, X, p, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      const double *x = cont_stepper_x (s);
      double A = hypot (x[pd.ia], x[pd.ib]);
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD && nf < 2)
        {
          famp[nf] = A;
          folds[nf++] = cont_stepper_lambda (s);
        }
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_USER
          && A > *apk)
        {
          *apk = A;
          *wpk = cont_stepper_lambda (s);
        }
    }
  *npts = cont_stepper_npoints (s);
  *ms = 1e3 * (double) (clock () - c0) / CLOCKS_PER_SEC;
  if (st != CONT_DONE)
    tap_diag ("duffing: %s (%s)", cont_strerror (st), cont_stepper_errmsg (s));
  cont_stepper_free (s);
  hb_model_free (hm);
  return st == CONT_DONE ? nf : -1;
}

static void
test_duffing (void)
{
  double f[2] = { 0, 0 }, fa[2], wpk = 0, apk = 0, ms;
  size_t np;
  int nf;
  /* single harmonic closed form (doc/validation.md) */
  nf = duffing (1, HB_ALL, 0.01, f, fa, &wpk, &apk, &np, &ms);
  tap_ok (nf == 2, "Duffing H=1: two folds (%zu points, %.1f ms)", np, ms);
  tap_close (f[0], 2.2043069494, 1e-8, "Duffing H=1: upper fold Omega");
  tap_close (f[1], 1.1699651274, 1e-8, "Duffing H=1: lower fold Omega");
  tap_close (wpk, 2.2042557040, 1e-8, "Duffing H=1: peak Omega");
  tap_close (apk, 2.2683160298, 1e-8, "Duffing H=1: peak amplitude");
  /* H = 7: converged peer values */
  nf = duffing (7, HB_ALL, 0.01, f, fa, &wpk, &apk, &np, &ms);
  tap_ok (nf == 2, "Duffing H=7 zeta=0.01: two folds (%zu points, %.1f ms)", np, ms);
  tap_close (f[0], 2.2115438286, 1e-7, "Duffing H=7 zeta=0.01: upper fold");
  tap_close (f[1], 1.1701620390, 1e-7, "Duffing H=7 zeta=0.01: lower fold");
  tap_close (wpk, 2.2114954, 1e-6, "Duffing H=7 zeta=0.01: peak Omega");
  tap_close (apk, 2.23570769, 1e-6, "Duffing H=7 zeta=0.01: peak A1");
  nf = duffing (7, HB_ODD, 0.05, f, fa, &wpk, &apk, &np, &ms);
  tap_ok (nf == 2, "Duffing H=7 (odd) zeta=0.05: two folds (%zu points)", np);
  tap_close (f[0], 1.2287354913, 1e-7, "Duffing H=7 zeta=0.05: upper fold");
  tap_close (f[1], 1.1579517117, 1e-7, "Duffing H=7 zeta=0.05: lower fold");
  tap_close (wpk, 1.2246702, 1e-6, "Duffing H=7 zeta=0.05: peak Omega");
  tap_close (apk, 0.81436021, 1e-6, "Duffing H=7 zeta=0.05: peak A1");
}

/* Fold continuation in (Omega, F) for the H = 1 Duffing oscillator: every
 * point satisfies the closed-form fold condition dG/du = 0 of
 *   G(u, W) = u [(1 - W^2 + 3/4 beta u)^2 + (2 zeta W)^2] - F^2,  u = A^2,
 * and the cusp (fold of the fold curve in F) has d2G/du2 = 0 as well. */
static void
test_fold_curve (void)
{
  sysdata d = { 0 };
  hb_system sys;
  hb_model *hm;
  cont_model m, mf;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  cont_fold *fo;
  double p[4] = { 1.0, 0.05, 1.0, 0.1 }, X[3] = { 0, 0, 0 }, z[7];
  double zeta = 0.05, beta = 1.0, worst = 0.0, fcusp = NAN, gcusp = NAN;
  int st, npt = 0, ncusp = 0;
  sys = fx_sdof (4, fx_osc_mck, cubic, HB_JAC_LOCAL, excite);
  sys.params = &d;
  hm = hb_model_alloc (&sys, 1, 0, HB_ALL, &st);
  hb_model_cont (hm, &m);
  /* locate the upper fold at F = 0.1 first */
  par.lambda_min = 0.4;
  par.lambda_max = 3.0;
  s = cont_stepper_alloc (&m, &par, &st);
  p[0] = 0.5;
  cont_stepper_init (s, X, p, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD)
      break;
  tap_ok (st == CONT_EVENT, "fold curve: first fold located");
  memcpy (X, cont_stepper_x (s), sizeof X);
  p[0] = cont_stepper_lambda (s);
  cont_stepper_free (s);
  fo = cont_fold_alloc (&m, 0, &st);
  tap_ok (fo != NULL, "fold curve: extended system allocated");
  st = cont_fold_start (fo, X, p, z);
  tap_ok (st == CONT_OK, "fold curve: null vector at the start");
  cont_fold_model (fo, &mf);
  par = cont_params_default ();
  par.ip = 3; /* continue in F, downwards */
  par.lambda_min = 1e-3;
  par.lambda_max = 0.2;
  par.ds = 0.01;
  par.ds_max = 0.05;
  par.max_points = 400;
  par.detect = CONT_DETECT_FOLD;
  s = cont_stepper_alloc (&mf, &par, &st);
  st = cont_stepper_init (s, z, p, -1);
  tap_ok (st == CONT_OK, "fold curve: extended start converges (%s)",
          cont_stepper_errmsg (s));
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      const double *zz = cont_stepper_x (s);
      double W = zz[6], u = zz[1] * zz[1] + zz[2] * zz[2];
      double e = 1 - W * W + 0.75 * beta * u;
      double dG = e * e + pow (2 * zeta * W, 2) + u * 2 * e * 0.75 * beta;
      double scale = e * e + pow (2 * zeta * W, 2) + fabs (u * 2 * e * 0.75 * beta);
      worst = fmax (worst, fabs (dG) / scale);
      npt++;
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD)
        {
          ncusp++;
          fcusp = cont_stepper_lambda (s);
          gcusp = (3 * beta * e + 9.0 / 8.0 * beta * beta * u)
                  / (3 * beta * fabs (e) + 9.0 / 8.0 * beta * beta * u);
        }
      if (ncusp && st == CONT_POINT && cont_stepper_lambda (s) > fcusp + 0.01)
        break;
    }
  tap_ok (npt > 10, "fold curve: traced (%d points)", npt);
  tap_close (worst, 0.0, 1e-8, "fold curve: closed-form fold condition holds");
  tap_ok (ncusp == 1, "fold curve: one cusp (F = %.8f)", fcusp);
  tap_close (gcusp, 0.0, 1e-6, "fold curve: cusp has d2G/du2 = 0");
  cont_stepper_free (s);
  cont_fold_free (fo);
  hb_model_free (hm);
}

/* A non-local force in time (f_j depends on q at sample j-1: a stand-in for
 * hysteresis) with HB_JAC_DENSE derivatives, on ndof DOFs coupled through
 * q_0: f_i(j) = q_i(j)^3 + 0.3 q_i(j-1) + 0.1 q_i(j)^2 qd_i(j) + 0.2 q_0(j) */
static int
dense_force (size_t nd, size_t nt, const double th[], const double q[],
             const double qd[], size_t np, const double p[], double f[],
             double dfq[], double dfv[], void *params)
{
  size_t j, i, m = nt * nd;
  (void) th;
  (void) np;
  (void) p;
  (void) params;
  if (dfq)
    {
      memset (dfq, 0, m * m * sizeof (double));
      memset (dfv, 0, m * m * sizeof (double));
    }
  for (j = 0; j < nt; j++)
    for (i = 0; i < nd; i++)
      {
        size_t r = j * nd + i, jm = (j + nt - 1) % nt;
        double x = q[r], v = qd[r];
        f[r] = x * x * x + 0.3 * q[jm * nd + i] + 0.1 * x * x * v
               + 0.2 * q[j * nd];
        if (dfq)
          {
            dfq[r * m + r] += 3 * x * x + 0.2 * x * v;
            dfq[r * m + jm * nd + i] += 0.3;
            dfq[r * m + j * nd] += 0.2;
            dfv[r * m + r] += 0.1 * x * x;
          }
      }
  return 0;
}

static int
mck2 (size_t nd, size_t np, const double p[], double M[], double C[],
      double K[], void *params)
{
  size_t i;
  (void) np;
  (void) params;
  for (i = 0; i < nd; i++)
    {
      M[i * nd + i] = 1.0 + 0.1 * (double) i;
      C[i * nd + i] = 2.0 * p[1];
      K[i * nd + i] = 1.0;
    }
  return 0;
}

static void
test_dense_jacobian (void)
{
  sysdata d = { 0 };
  hb_system sys;
  size_t nd;
  for (nd = 1; nd <= 2; nd++)
    {
      hb_model *hm;
      cont_model m;
      double p[4] = { 1.3, 0.05, 1.0, 0.1 }, X[64], err = NAN;
      size_t i, n;
      int st;
      memset (&sys, 0, sizeof sys);
      sys.ndof = nd;
      sys.np = 4;
      sys.mck = mck2;
      sys.force = dense_force;
      sys.force_jac = HB_JAC_DENSE;
      sys.excite = excite;
      sys.params = &d;
      hm = hb_model_alloc (&sys, 3, 16, HB_ALL, &st);
      hb_model_cont (hm, &m);
      n = m.n;
      for (i = 0; i < n; i++)
        X[i] = 0.3 * sin (0.7 * (double) i + 0.2);
      st = cont_check_jacobian (&m, X, p, 0, &err);
      tap_ok (st == CONT_OK && err < 1e-7,
              "dense AFT Jacobian (ndof %zu) = finite differences (%.2g)", nd,
              err);
      hb_model_free (hm);
      sys.force_jac = HB_JAC_LOCAL;
      hm = hb_model_alloc (&sys, 3, 16, HB_ALL, &st);
      tap_ok (hm != NULL, "model with local Jacobian allocates (ndof %zu)", nd);
      hb_model_free (hm);
    }
}

/* Velocity-dependent local force f = q^3 + 0.2 q^2 q' with and without
 * derivatives: the finite-difference Jacobian and velocity Galerkin matrix
 * (HB_JAC_NONE) must equal the chain rule (HB_JAC_LOCAL). */
static int
vel_force (size_t nd, size_t nt, const double th[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double dfq[], double dfv[], void *params)
{
  size_t j;
  (void) nd;
  (void) th;
  (void) np;
  (void) p;
  (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = q[j] * q[j] * q[j] + 0.2 * q[j] * q[j] * qd[j];
      if (dfq)
        {
          dfq[j] = 3 * q[j] * q[j] + 0.4 * q[j] * qd[j];
          dfv[j] = 0.2 * q[j] * q[j];
        }
    }
  return 0;
}

static void
test_hill_matrices_fd (void)
{
  sysdata d = { 0 };
  hb_system sys;
  hb_model *ha, *hn;
  double p[4] = { 1.3, 0.05, 1.0, 0.1 }, X[15];
  const double *Ja, *D1a, *D2a, *Jn, *D1n, *D2n;
  size_t nf, i;
  double ej = 0, e1 = 0, e2 = 0;
  int st;
  memset (&sys, 0, sizeof sys);
  sys.ndof = 1;
  sys.np = 4;
  sys.mck = fx_osc_mck;
  sys.force = vel_force;
  sys.force_jac = HB_JAC_LOCAL;
  sys.excite = excite;
  sys.params = &d;
  ha = hb_model_alloc (&sys, 7, 0, HB_ODD, &st);
  sys.force_jac = HB_JAC_NONE;
  hn = hb_model_alloc (&sys, 7, 0, HB_ODD, &st);
  for (i = 0; i < 8; i++)
    X[i] = 0.4 * cos (1.1 * (double) i + 0.3) / (1.0 + (double) i);
  st = hb_model_hill_matrices (ha, X, p, &Ja, &D1a, &D2a, &nf);
  tap_ok (st == 0 && nf == 15, "Hill matrices on the full set for an odd plan");
  st = hb_model_hill_matrices (hn, X, p, &Jn, &D1n, &D2n, &nf);
  tap_ok (st == 0, "Hill matrices by finite differences");
  for (i = 0; i < nf * nf; i++)
    {
      ej = fmax (ej, fabs (Ja[i] - Jn[i]));
      e1 = fmax (e1, fabs (D1a[i] - D1n[i]));
      e2 = fmax (e2, fabs (D2a[i] - D2n[i]));
    }
  tap_close (ej, 0.0, 1e-6, "Hill J: chain rule = finite differences");
  tap_close (e1, 0.0, 1e-6, "Hill D1 (velocity Galerkin): chain rule = finite differences");
  tap_close (e2, 0.0, 0.0, "Hill D2 identical");
  hb_model_free (ha);
  hb_model_free (hn);
}

int
main (void)
{
  test_plan ();
  test_linear ();
  test_duffing ();
  test_fold_curve ();
  test_dense_jacobian ();
  test_hill_matrices_fd ();
  return tap_done ();
}
