/* tests/t_noabort.c -- the libraries never reach GSL's error handler.
 *
 * Every library path that calls GSL is driven with inputs GSL signals on
 * (GSL_ERROR: negative or NaN tolerances, a zero or negative first step,
 * output times that run backwards or to infinity, ODEs that blow up or
 * whose steps cannot reach the tolerance, elliptic integrals at k^2 >= 1,
 * least-squares rows that overflow, workspaces whose size overflows, ...)
 * and must answer with a status.  The whole set runs twice: first with a
 * handler that records its calls (none may happen; the message names the
 * first), then with GSL's default handler, which aborts -- this program
 * never calls gsl_set_error_handler_off.  Linked with the elements'
 * convenience library for hslds_df, fric_df and fric_td_steady. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "cont.h"
#include "hb.h"
#include "td.h"
#include "iso.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"
#include "iso_io.h"
#include "rubber_identify.h"
#include "elements.h"
#include "tap.h"

static int handler_calls;
static char first_reason[256];

static void
record (const char *reason, const char *file, int line, int gsl_errno)
{
  if (handler_calls++ == 0)
    snprintf (first_reason, sizeof first_reason, "%s (%s:%d, %s)", reason,
              file, line, gsl_strerror (gsl_errno));
}

/* One assertion: status check and, with the recording handler, no call. */
static void
check (int cond, const char *what, int st)
{
  tap_ok (cond && handler_calls == 0, "%s: status %d (%s)%s%s", what, st,
          cont_strerror (st), handler_calls ? ", GSL handler called: " : "",
          handler_calls ? first_reason : "");
  handler_calls = 0;
}

/* ---- libcont: td_* (GSL odeiv2 rk8pd) --------------------------------- */

/* q'' + 0.02 q' + q - q^3 = 0: escapes to infinity in finite time from
 * q = 3 (the force is f = -q^3 in M q'' + C q' + K q + f = f_ex). */
static int
blow_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
          double K[], void *params)
{
  (void) ndof, (void) np, (void) p, (void) params;
  M[0] = 1.0;
  C[0] = 0.02;
  K[0] = 1.0;
  return 0;
}

static int
blow_force (size_t ndof, size_t nt, const double theta[], const double q[],
            const double qd[], size_t np, const double p[], double f[],
            double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) theta, (void) qd, (void) np, (void) p, (void) df_dq,
      (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    f[j] = -q[j] * q[j] * q[j];
  return 0;
}

static void
cases_td (void)
{
  hb_system sys;
  td_params tp = td_params_default ();
  double p[1] = { 1.0 }, y[2];
  int st;
  memset (&sys, 0, sizeof sys);
  sys.ndof = 1;
  sys.np = 1;
  sys.iomega = 0;
  sys.mck = blow_mck;
  sys.force = blow_force;
  sys.force_jac = HB_JAC_NONE;

  y[0] = 3.0, y[1] = 0.0;
  st = td_integrate (&sys, p, 1.0, y, 2.0, &tp);
  check (st != CONT_OK, "td_integrate: solution escaping to infinity", st);
  y[0] = 1.0, y[1] = 0.0;
  tp.epsabs = 0.0;
  tp.epsrel = 1e-300;
  st = td_integrate (&sys, p, 1.0, y, 1.0, &tp);
  check (1, "td_integrate: relative tolerance 1e-300", st);
  tp = td_params_default ();
  tp.epsabs = -1.0;
  st = td_integrate (&sys, p, 1.0, y, 1.0, &tp);
  check (st == CONT_EINVAL, "td_integrate: negative epsabs", st);
  tp.epsabs = NAN;
  st = td_integrate (&sys, p, 1.0, y, 1.0, &tp);
  check (st == CONT_EINVAL, "td_integrate: NaN epsabs", st);
  y[0] = NAN;
  st = td_integrate (&sys, p, 1.0, y, 1.0, NULL);
  check (st != CONT_OK, "td_integrate: NaN state", st);
}

/* ---- libiso: friction elements (gsl_sf_ellint, odeiv2) ----------------- */

static void
cases_friction (void)
{
  static const double Us[] = { 1e8, 1e9, 1e300, INFINITY, NAN };
  fric_elem el;
  elem_gl gl;
  fric_sys S;
  fric_td_params par = fric_td_params_default ();
  hb_plan *hp = hb_plan_alloc (1, 3, 64, HB_ALL, NULL);
  double P, dP, Q, dQ, y[3], *X;
  size_t i;
  int st;
  elem_gl_init (&gl);
  for (i = 0; i < sizeof Us / sizeof Us[0]; i++)
    {
      char what[64];
      st = hslds_df (1.1, 1.8, &gl, Us[i], &P, &dP);
      snprintf (what, sizeof what, "hslds_df at U = %g (k^2 -> 1)", Us[i]);
      check (st == 0 || st == 1, what, st);
      st = hslds_df (1.1, 1.8, &gl, Us[i], &P, NULL);
      check (st == 0 || st == 1, "hslds_df without dP/dU", st);
    }
  st = fric_elem_init (&el, FRIC_QZS, 1.0, 1.1, 1.8, 0.3);
  tap_ok (st == 0, "QZS friction element");
  st = fric_df (&el, &gl, 1e12, &P, &Q, &dP, &dQ);
  check (1, "fric_df of the QZS element at U = 1e12", st);

  memset (&S, 0, sizeof S);
  S.xi = 0.05;
  S.klin = 1.0;
  fric_elem_init (&S.el, FRIC_LINEAR, 1.0, 0.0, 0.0, 0.5);
  S.Zhat = 0.05;
  X = hp ? calloc (hb_plan_size (hp), sizeof *X) : NULL;
  if (!tap_ok (X != NULL, "plan for the friction integrations"))
    return;
  y[0] = y[1] = y[2] = 0.0;
  par.epsabs = -1e-12;
  st = fric_td_steady (&S, 0.8, y, hp, &par, X, NULL);
  check (st == CONT_EINVAL, "fric_td_steady: negative epsabs", st);
  par.epsabs = 1e-12;
  par.epsrel = NAN;
  st = fric_td_steady (&S, 0.8, y, hp, &par, X, NULL);
  check (st == CONT_EINVAL, "fric_td_steady: NaN epsrel", st);
  st = fric_td_steady (NULL, 0.8, y, hp, NULL, X, NULL);
  check (st == CONT_EINVAL, "fric_td_steady: no system", st);
  st = fric_td_steady (&S, INFINITY, y, hp, NULL, X, NULL);
  check (1, "fric_td_steady: Omega = inf", st);
  free (X);
  hb_plan_free (hp);
}

/* ---- libiso: models integrated in time (nsys hybrid, friction2) -------- */

static void
integrate_from (const iso_model *m, const char *name, double big)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf *f;
  double *X, *y, *p;
  size_t i, ns = iso_model_nstate (m), np = iso_model_np (m);
  char what[128];
  int st;
  fp.nh = 3;
  f = iso_frf_alloc (m, &fp, &st);
  X = f ? calloc (iso_frf_n (f), sizeof *X) : NULL;
  y = calloc (ns + 1, sizeof *y);
  p = calloc (np + 1, sizeof *p);
  if (tap_ok (X && y && p, "%s: FRF tracer and state", name))
    {
      memcpy (p, iso_model_p (m), np * sizeof *p);
      p[0] = 0.7;
      for (i = 0; i < ns; i++)
        y[i] = big;
      st = iso_model_integrate (m, p, iso_frf_plan (f), y, X);
      snprintf (what, sizeof what, "%s integrated from a state of %g", name,
                big);
      check (1, what, st);
      y[0] = 0.0;
      y[ns - 1] = NAN;
      st = iso_model_integrate (m, p, iso_frf_plan (f), y, X);
      snprintf (what, sizeof what, "%s integrated from a NaN state", name);
      check (1, what, st);
    }
  free (X);
  free (y);
  free (p);
  iso_frf_free (f);
}

static void
cases_models (void)
{
  char err[512];
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *m;
  int st = nsys_read_file (SYSTEM_EXAMPLES "/friction2_sdof.json", &S, err,
                           sizeof err);
  if (st == CONT_OK)
    T = nsys_model_type (S, err, sizeof err);
  m = T ? iso_model_alloc (T) : NULL;
  if (tap_ok (m && iso_model_build (m) == CONT_OK,
              "friction2_sdof.json as a model (%s)", m ? "" : err))
    {
      integrate_from (m, "friction system file", 1e150);
      integrate_from (m, "friction system file", 1e300);
    }
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
  m = iso_model_alloc (iso_model_lookup ("friction2"));
  if (tap_ok (m && iso_model_build (m) == CONT_OK, "friction2 model"))
    {
      integrate_from (m, "friction2", 1e150);
      integrate_from (m, "friction2", 1e300);
    }
  iso_model_free (m);
}

/* ---- libiso: six-DOF mount shock (odeiv2 driver) ----------------------- */

static double
nan_base (double t, void *data)
{
  (void) data;
  return t > 0.001 ? NAN : 1.0;
}

static void
cases_mount (void)
{
  char err[512];
  iso_mount *m = NULL;
  iso_mount_ode_params op = iso_mount_ode_default ();
  iso_mount_halfsine pulse = { 20.0, 0.011 }, zero = { 0.0, 0.011 };
  double t[3] = { 0.0, 0.01, 0.02 }, u[18], fn[2] = { 10.0, 50.0 }, srs[2];
  double tiny = 1e-200;
  int st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &m, err,
                                sizeof err);
  if (!tap_ok (st == CONT_OK, "mount file read (%s)", st ? err : "ok"))
    return;
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                            &pulse, pulse.dur, t, 3, u, NULL, NULL);
  check (st == CONT_OK, "iso_mount_integrate: valid call", st);
  t[2] = INFINITY;
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                            &pulse, pulse.dur, t, 3, u, NULL, NULL);
  check (st == CONT_EINVAL, "iso_mount_integrate: output time inf", st);
  t[2] = 0.005;
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                            &pulse, pulse.dur, t, 3, u, NULL, NULL);
  check (st == CONT_EINVAL, "iso_mount_integrate: times run backwards", st);
  t[2] = 0.02;
  op.h0 = 0.0;
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                            &pulse, pulse.dur, t, 3, u, NULL, &op);
  check (st == CONT_EINVAL, "iso_mount_integrate: first step 0", st);
  op = iso_mount_ode_default ();
  op.epsrel = NAN;
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                            &pulse, pulse.dur, t, 3, u, NULL, &op);
  check (st == CONT_EINVAL, "iso_mount_integrate: NaN epsrel", st);
  st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, nan_base, NULL, -1.0, t, 3,
                            u, NULL, NULL);
  check (st == CONT_EGSL, "iso_mount_integrate: base acceleration NaN", st);

  st = iso_mount_srs (&pulse, 0.05, fn, 2, srs, NULL);
  check (st == CONT_OK, "iso_mount_srs: valid call", st);
  op = iso_mount_ode_default ();
  op.h0 = -1e-6;
  st = iso_mount_srs (&pulse, 0.05, fn, 2, srs, &op);
  check (st == CONT_EINVAL, "iso_mount_srs: negative first step", st);
  op.h0 = 0.0;
  st = iso_mount_srs (&pulse, 0.05, fn, 2, srs, &op);
  check (st == CONT_EINVAL, "iso_mount_srs: first step 0", st);
  op = iso_mount_ode_default ();
  op.epsabs = -1.0;
  st = iso_mount_srs (&pulse, 0.05, fn, 2, srs, &op);
  check (st == CONT_EINVAL, "iso_mount_srs: negative epsabs", st);
  op = iso_mount_ode_default ();
  op.epsrel = NAN;
  st = iso_mount_srs (&pulse, 0.05, fn, 2, srs, &op);
  check (st == CONT_EINVAL, "iso_mount_srs: NaN epsrel", st);
  st = iso_mount_srs (&zero, 0.05, &tiny, 1, srs, NULL);
  check (st == CONT_EINVAL, "iso_mount_srs: zero pulse, fn = 1e-200 "
         "(tolerance 0/0)", st);
  iso_mount_free (m);
}

/* ---- libiso: rubber identification (least squares) --------------------- */

static void
cases_rubber (void)
{
  iso_rubber_test tests[6];
  iso_rubber_fit fit;
  iso_rubber_id *w;
  double t[200], y[200], F[200];
  size_t i;
  int st;
  w = iso_rubber_id_alloc (SIZE_MAX / 4, 2, &st);
  check (w == NULL && st != CONT_OK, "iso_rubber_id_alloc: size overflows",
         st);
  w = iso_rubber_id_alloc ((size_t) 1 << 44, 2, &st);
  check (w == NULL && st != CONT_OK, "iso_rubber_id_alloc: 2^44 samples", st);
  iso_rubber_id_free (w);
  w = iso_rubber_id_alloc (200, 2, &st);
  if (!tap_ok (w != NULL, "rubber workspace"))
    return;
  for (i = 0; i < 200; i++)
    {
      t[i] = 0.001 * (double) i;
      y[i] = 1.0;
      F[i] = 2.0;
    }
  st = iso_rubber_id_test (w, 200, t, y, F, 10.0, 20.0, &tests[0]);
  check (st == CONT_EINVAL, "iso_rubber_id_test: constant record", st);
  for (i = 0; i < 200; i++)
    {
      y[i] = 1.0 + 0.5 * sin (2 * M_PI * 40.0 * t[i]);
      F[i] = 1e308 * sin (2 * M_PI * 40.0 * t[i] + 0.1);
    }
  st = iso_rubber_id_test (w, 200, t, y, F, 10.0, 20.0, &tests[0]);
  check (1, "iso_rubber_id_test: force near overflow", st);
  for (i = 0; i < 6; i++)
    {
      memset (&tests[i], 0, sizeof tests[i]);
      tests[i].U = 1.0 + (double) i;
      tests[i].k_dyn = 100.0 + (double) i;
      tests[i].eta = 0.1;
      tests[i].k_stc = 80.0;
      tests[i].sk_dyn = 0.5;
      tests[i].seta = 0.01;
    }
  st = iso_rubber_id_fit (w, 6, tests, 2, &fit);
  check (st == CONT_OK, "iso_rubber_id_fit: valid call", st);
  for (i = 0; i < 6; i++)
    tests[i].U = 2.0;
  st = iso_rubber_id_fit (w, 6, tests, 4, &fit);
  check (1, "iso_rubber_id_fit: every test at the same U (rank 1)", st);
  tests[0].U = 1e300;
  st = iso_rubber_id_fit (w, 6, tests, 4, &fit);
  check (st == CONT_EINVAL, "iso_rubber_id_fit: U^4 overflows", st);
  tests[0].U = 2.0;
  tests[1].sk_dyn = 1e-200;
  st = iso_rubber_id_fit (w, 6, tests, 1, &fit);
  check (st == CONT_EINVAL, "iso_rubber_id_fit: weight 1/sigma^2 = inf", st);
  tests[1].sk_dyn = 0.5;
  tests[2].U = INFINITY;
  st = iso_rubber_id_fit (w, 6, tests, 1, &fit);
  check (st != CONT_OK, "iso_rubber_id_fit: U = inf", st);
  iso_rubber_id_free (w);
}

static void
run_all (void)
{
  cases_td ();
  cases_friction ();
  cases_models ();
  cases_mount ();
  cases_rubber ();
}

int
main (void)
{
  tap_diag ("pass 1: a GSL handler that records its calls");
  gsl_set_error_handler (record);
  run_all ();
  tap_diag ("pass 2: GSL's default handler (it aborts)");
  gsl_set_error_handler (NULL);
  run_all ();
  return tap_done ();
}
