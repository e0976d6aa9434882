/* tests/t_td_errors.c -- argument checks and failure returns of td_*, and
 * the free linear oscillator against its closed form.
 *
 * Every error of td_integrate, td_steady and td_sweep is provoked: NULL
 * and out-of-range arguments and options, mismatched plans, unsupported
 * systems (frequency-domain residuals, hysteretic forces), non-finite
 * states and parameters, a singular mass matrix, failing callbacks (mck,
 * excitation, force at once and in mid-period), a run that is not steady
 * within max_periods (CONT_EMAXITER with the last period in X), and a
 * sweep that stops at its first bad frequency. */
#include <math.h>
#include <string.h>

#include "cont.h"
#include "hb.h"
#include "td.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = 0, P_XI, P_FAIL, NP };

/* P_FAIL: 1 mck < 0, 2 mck > 0, 3 M = 0, 4 force < 0 for theta > pi,
 * 5 force NaN, 6 excite < 0, 7 excite NaN, 8 force < 0 always,
 * 9 mck gives NaN. */
static int
t_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
       double K[], void *params)
{
  (void) ndof, (void) np, (void) params;
  if (p[P_FAIL] == 1.0)
    return -1;
  if (p[P_FAIL] == 2.0)
    return 1;
  M[0] = (p[P_FAIL] == 3.0) ? 0.0 : 1.0;
  C[0] = 2.0 * p[P_XI];
  K[0] = (p[P_FAIL] == 9.0) ? NAN : 1.0;
  return 0;
}

static int
t_force (size_t ndof, size_t nt, const double theta[], const double q[],
         const double qd[], size_t np, const double p[], double f[],
         double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) qd, (void) np, (void) df_dq, (void) df_dqd,
      (void) params;
  for (j = 0; j < nt; j++)
    {
      if (p[P_FAIL] == 8.0 || (p[P_FAIL] == 4.0 && fmod (theta[j], 2.0 * M_PI) > M_PI))
        return -1;
      f[j] = (p[P_FAIL] == 5.0) ? NAN : 0.2 * q[j] * q[j] * q[j];
    }
  return 0;
}

static int
t_excite (const hb_plan *hp, double omega, size_t np, const double p[],
          double Fex[], void *params)
{
  (void) omega, (void) np, (void) params;
  if (p[P_FAIL] == 6.0)
    return -1;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = (p[P_FAIL] == 7.0) ? NAN : 0.07;
  return 0;
}

static int
t_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
         const double p[], double F[], double dF_dX[], void *params)
{
  (void) hp, (void) X, (void) omega, (void) np, (void) p, (void) F,
      (void) dF_dX, (void) params;
  return 0;
}

static hb_system
t_system (void)
{
  return fx_sdof (NP, t_mck, t_force, HB_JAC_NONE, t_excite);
}

static void
test_free_decay (void)
{
  hb_system sys = t_system ();
  double p[NP] = { 1.7, 0.03, 0.0 }, y[2] = { 1.0, 0.0 };
  double xi = p[P_XI], nu = sqrt (1.0 - xi * xi), t = 2.5 * 2.0 * M_PI / 1.7;
  double q = exp (-xi * t) * (cos (nu * t) + xi / nu * sin (nu * t));
  double qd = -exp (-xi * t) * (nu + xi * xi / nu) * sin (nu * t);
  int st;
  sys.force = NULL;
  sys.excite = NULL;
  st = td_integrate (&sys, p, 1.7, y, 2.5, NULL);
  tap_ok (st == CONT_OK && fabs (y[0] - q) < 1e-10 && fabs (y[1] - qd) < 1e-10,
          "free linear decay over 2.5 periods = closed form (%.2g, %.2g)",
          y[0] - q, y[1] - qd);
}

static void
test_integrate (void)
{
  hb_system sys = t_system (), bad;
  td_params tp = td_params_default (), bp;
  double p[NP] = { 1.3, 0.05, 0.0 }, y[2] = { 0.1, 0.0 };
  int st;

  tap_ok (td_integrate (&sys, p, 1.3, y, 1.5, &tp) == CONT_OK,
          "integrate: valid call (force without derivatives is fine)");
  tap_ok (td_integrate (NULL, p, 1.3, y, 1, &tp) == CONT_EINVAL,
          "integrate: sys NULL");
  bad = sys;
  bad.mck = NULL;
  tap_ok (td_integrate (&bad, p, 1.3, y, 1, &tp) == CONT_EINVAL,
          "integrate: mck NULL");
  bad = sys;
  bad.ndof = 0;
  tap_ok (td_integrate (&bad, p, 1.3, y, 1, &tp) == CONT_EINVAL,
          "integrate: ndof = 0");
  tap_ok (td_integrate (&sys, NULL, 1.3, y, 1, &tp) == CONT_EINVAL,
          "integrate: p NULL");
  tap_ok (td_integrate (&sys, p, 1.3, NULL, 1, &tp) == CONT_EINVAL,
          "integrate: y NULL");
  tap_ok (td_integrate (&sys, p, 0.0, y, 1, &tp) == CONT_EINVAL,
          "integrate: omega = 0");
  tap_ok (td_integrate (&sys, p, -2.0, y, 1, &tp) == CONT_EINVAL,
          "integrate: omega < 0");
  tap_ok (td_integrate (&sys, p, NAN, y, 1, &tp) == CONT_EINVAL,
          "integrate: omega NaN");
  tap_ok (td_integrate (&sys, p, INFINITY, y, 1, &tp) == CONT_EINVAL,
          "integrate: omega inf");
  tap_ok (td_integrate (&sys, p, 1.3, y, -1.0, &tp) == CONT_EINVAL,
          "integrate: periods < 0");
  tap_ok (td_integrate (&sys, p, 1.3, y, NAN, &tp) == CONT_EINVAL,
          "integrate: periods NaN");
  tap_ok (td_integrate (&sys, p, 1.3, y, INFINITY, &tp) == CONT_EINVAL,
          "integrate: periods inf");
  bp = tp;
  bp.epsabs = -1.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: epsabs < 0");
  bp = tp;
  bp.epsrel = NAN;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: epsrel NaN");
  bp = tp;
  bp.epsabs = bp.epsrel = 0.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: both tolerances 0");
  bp = tp;
  bp.max_periods = 0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: max_periods = 0");
  bp = tp;
  bp.min_periods = bp.max_periods + 1;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: min_periods > max_periods");
  bp = tp;
  bp.steady_tol = 0.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &bp) == CONT_EINVAL,
          "integrate: steady_tol = 0");
  bad = sys;
  bad.fdres = t_fdres;
  tap_ok (td_integrate (&bad, p, 1.3, y, 1, &tp) == CONT_ENOTSUP,
          "integrate: frequency-domain residual -> ENOTSUP");
  bad = sys;
  bad.force_jac = HB_JAC_DENSE;
  tap_ok (td_integrate (&bad, p, 1.3, y, 1, &tp) == CONT_ENOTSUP,
          "integrate: hysteretic force -> ENOTSUP");
  y[1] = NAN;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_ENAN,
          "integrate: NaN state -> ENAN");
  y[1] = 0.0;
  p[P_XI] = INFINITY;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_ENAN,
          "integrate: inf parameter -> ENAN");
  p[P_XI] = 0.05;

  p[P_FAIL] = 1.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_EMODEL,
          "integrate: mck < 0 -> EMODEL");
  p[P_FAIL] = 2.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_EMODEL,
          "integrate: mck > 0 -> EMODEL");
  p[P_FAIL] = 9.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_ENAN,
          "integrate: mck gives NaN -> ENAN");
  p[P_FAIL] = 3.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_ESING,
          "integrate: M = 0 -> ESING");
  p[P_FAIL] = 4.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_EMODEL,
          "integrate: force fails in mid-period -> EMODEL");
  p[P_FAIL] = 8.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_EMODEL,
          "integrate: force fails at once -> EMODEL");
  p[P_FAIL] = 5.0;
  st = td_integrate (&sys, p, 1.3, y, 1, &tp);
  tap_ok (st == CONT_ENAN || st == CONT_EGSL,
          "integrate: NaN force -> ENAN or EGSL (%s)", cont_strerror (st));
  y[0] = 0.1, y[1] = 0.0;
  p[P_FAIL] = 6.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_EMODEL,
          "integrate: excite < 0 -> EMODEL");
  p[P_FAIL] = 7.0;
  tap_ok (td_integrate (&sys, p, 1.3, y, 1, &tp) == CONT_ENAN,
          "integrate: excite NaN -> ENAN");
  p[P_FAIL] = 0.0;
}

static void
test_steady_sweep (void)
{
  hb_system sys = t_system (), bad;
  td_params tp = td_params_default (), bp;
  hb_plan *hp = hb_plan_alloc (1, 5, 0, HB_ALL, NULL);
  hb_plan *hp2 = hb_plan_alloc (2, 5, 0, HB_ALL, NULL);
  hb_plan *hodd = hb_plan_alloc (1, 5, 0, HB_ODD, NULL);
  double p[NP] = { 1.3, 0.05, 0.0 }, y[2] = { 0.0, 0.0 }, X[3 * 11], Xo[6];
  double om[3] = { 1.2, -1.0, 1.4 }, om_ok[2] = { 1.2, 1.3 };
  size_t periods = 99, i;
  double xnorm;
  int st;

  st = td_steady (&sys, p, 1.3, y, hp, NULL, X, NULL);
  tap_ok (st == CONT_OK, "steady: valid call with default params, periods NULL");
  tap_ok (td_steady (&sys, p, 1.3, y, hodd, &tp, Xo, &periods) == CONT_OK
              && Xo[0] != 0.0,
          "steady: odd-harmonic plan (even harmonics dropped)");
  tap_ok (td_steady (NULL, p, 1.3, y, hp, &tp, X, &periods) == CONT_EINVAL
              && periods == 0,
          "steady: sys NULL (periods reset to 0)");
  tap_ok (td_steady (&sys, p, 1.3, NULL, hp, &tp, X, NULL) == CONT_EINVAL,
          "steady: y NULL");
  tap_ok (td_steady (&sys, p, 1.3, y, NULL, &tp, X, NULL) == CONT_EINVAL,
          "steady: plan NULL");
  tap_ok (td_steady (&sys, p, 1.3, y, hp, &tp, NULL, NULL) == CONT_EINVAL,
          "steady: X NULL");
  tap_ok (td_steady (&sys, p, 1.3, y, hp2, &tp, X, NULL) == CONT_EINVAL,
          "steady: plan with other ndof");
  tap_ok (td_steady (&sys, p, -1.3, y, hp, &tp, X, NULL) == CONT_EINVAL,
          "steady: omega < 0");
  bp = tp;
  bp.samples = 10;
  tap_ok (td_steady (&sys, p, 1.3, y, hp, &bp, X, NULL) == CONT_EINVAL,
          "steady: samples < 2 nh + 1");
  bp = tp;
  bp.steady_tol = -1.0;
  tap_ok (td_steady (&sys, p, 1.3, y, hp, &bp, X, NULL) == CONT_EINVAL,
          "steady: bad params");
  bad = sys;
  bad.fdres = t_fdres;
  tap_ok (td_steady (&bad, p, 1.3, y, hp, &tp, X, NULL) == CONT_ENOTSUP,
          "steady: frequency-domain residual -> ENOTSUP");
  y[0] = NAN;
  tap_ok (td_steady (&sys, p, 1.3, y, hp, &tp, X, NULL) == CONT_ENAN,
          "steady: NaN state -> ENAN");
  y[0] = 0.0;
  p[P_FAIL] = 4.0;
  tap_ok (td_steady (&sys, p, 1.3, y, hp, &tp, X, &periods) == CONT_EMODEL
              && periods == 1,
          "steady: force fails in the first period -> EMODEL");
  p[P_FAIL] = 0.0;

  bp = tp;
  bp.min_periods = 2;
  bp.max_periods = 3;
  bp.steady_tol = 1e-15;
  y[0] = y[1] = 0.0;
  memset (X, 0, sizeof X);
  st = td_steady (&sys, p, 1.3, y, hp, &bp, X, &periods);
  xnorm = 0.0;
  for (i = 0; i < 11; i++)
    xnorm = fmax (xnorm, fabs (X[i]));
  tap_ok (st == CONT_EMAXITER && periods == 4 && xnorm > 0.0,
          "steady: not steady in max_periods -> EMAXITER, last period in X "
          "(%s, %zu periods)", cont_strerror (st), periods);

  /* td_sweep */
  y[0] = y[1] = 0.0;
  st = td_sweep (&sys, p, om_ok, 2, y, hp, NULL, X);
  tap_ok (st == CONT_OK, "sweep: valid call, default params");
  tap_ok (td_sweep (NULL, p, om_ok, 2, y, hp, &tp, X) == CONT_EINVAL,
          "sweep: sys NULL");
  tap_ok (td_sweep (&sys, NULL, om_ok, 2, y, hp, &tp, X) == CONT_EINVAL,
          "sweep: p NULL");
  tap_ok (td_sweep (&sys, p, NULL, 2, y, hp, &tp, X) == CONT_EINVAL,
          "sweep: omega NULL");
  tap_ok (td_sweep (&sys, p, om_ok, 0, y, hp, &tp, X) == CONT_EINVAL,
          "sweep: nw = 0");
  tap_ok (td_sweep (&sys, p, om_ok, 2, NULL, hp, &tp, X) == CONT_EINVAL,
          "sweep: y NULL");
  tap_ok (td_sweep (&sys, p, om_ok, 2, y, NULL, &tp, X) == CONT_EINVAL,
          "sweep: plan NULL");
  tap_ok (td_sweep (&sys, p, om_ok, 2, y, hp, &tp, NULL) == CONT_EINVAL,
          "sweep: X NULL");
  bp = tp;
  bp.samples = 3;
  tap_ok (td_sweep (&sys, p, om_ok, 2, y, hp, &bp, X) == CONT_EINVAL,
          "sweep: too few samples");
  bad = sys;
  bad.iomega = NP;
  tap_ok (td_sweep (&bad, p, om_ok, 2, y, hp, &tp, X) == CONT_EINVAL,
          "sweep: iomega out of range");
  bad = sys;
  bad.force_jac = HB_JAC_DENSE;
  tap_ok (td_sweep (&bad, p, om_ok, 2, y, hp, &tp, X) == CONT_ENOTSUP,
          "sweep: hysteretic force -> ENOTSUP");
  memset (X, 0, sizeof X);
  y[0] = y[1] = 0.0;
  st = td_sweep (&sys, p, om, 3, y, hp, &tp, X);
  xnorm = 0.0;
  for (i = 0; i < 11; i++)
    xnorm = fmax (xnorm, fabs (X[i]));
  tap_ok (st == CONT_EINVAL && xnorm > 0.0 && X[22 + 1] == 0.0,
          "sweep: stops at the bad second frequency, first one kept");
  p[P_FAIL] = 6.0;
  tap_ok (td_sweep (&sys, p, om_ok, 2, y, hp, &tp, X) == CONT_EMODEL,
          "sweep: failing excitation -> EMODEL");
  p[P_FAIL] = 0.0;

  hb_plan_free (hp);
  hb_plan_free (hp2);
  hb_plan_free (hodd);
}

int
main (void)
{
  test_free_decay ();
  test_integrate ();
  test_steady_sweep ();
  return tap_done ();
}
