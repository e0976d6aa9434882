/* tests/t_cont.c -- the continuation engine on problems with known answers:
 * a circle (two folds), a transcritical crossing (branch point), user
 * events, bounds, an S-bend hidden inside one step, and every error path
 * of the public API. */
#include <math.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "tap.h"

#define RAD 1.7

/* R = x0^2 + lambda^2 - r^2, x1 - 0.3 x0 (n = 2, so the Jacobian is a real
 * matrix); p = (lambda, r). */
static int
circle_r (size_t n, const double x[], size_t np, const double p[], double r[],
          void *params)
{
  int *mode = params;
  (void) n;
  (void) np;
  if (mode && *mode == 1 && p[0] > 0.5)
    return 1; /* outside the "domain" */
  if (mode && *mode == 2 && p[0] > 0.5)
    return -7; /* fatal */
  r[0] = x[0] * x[0] + p[0] * p[0] - p[1] * p[1];
  r[1] = x[1] - 0.3 * x[0];
  return 0;
}

static int
circle_j (size_t n, const double x[], size_t np, const double p[], size_t ip,
          unsigned want, double J[], double dp[], unsigned *done, void *params)
{
  (void) n;
  (void) np;
  (void) params;
  if (want & CONT_WANT_DX)
    {
      J[0] = 2 * x[0];
      J[1] = 0;
      J[2] = -0.3;
      J[3] = 1;
    }
  if (want & CONT_WANT_DP)
    {
      dp[0] = ip == 0 ? 2 * p[0] : -2 * p[1];
      dp[1] = 0;
    }
  *done = want;
  return 0;
}

/* g = x0 - c, c = *(double *) params (0.5 when params is NULL) */
static int
user_x (size_t n, const double x[], size_t np, const double p[],
        const double t[], double *g, void *params)
{
  (void) n;
  (void) np;
  (void) p;
  (void) t;
  *g = x[0] - (params ? *(const double *) params : 0.5);
  return 0;
}

/* transcritical: R = x (x - lambda) */
static int
tc_r (size_t n, const double x[], size_t np, const double p[], double r[],
      void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = x[0] * (x[0] - p[0]);
  return 0;
}

static int
noroot_r (size_t n, const double x[], size_t np, const double p[], double r[],
          void *params)
{
  (void) n;
  (void) np;
  (void) p;
  (void) params;
  r[0] = x[0] * x[0] + 1.0;
  return 0;
}

static int
square_r (size_t n, const double x[], size_t np, const double p[], double r[],
          void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = 0.0 * x[0] + p[0] - 1.0; /* dR/dx = 0 everywhere */
  return 0;
}

static cont_model
circle_model (int *mode, int analytic)
{
  cont_model m;
  memset (&m, 0, sizeof m);
  m.n = 2;
  m.np = 2;
  m.residual = circle_r;
  m.jacobian = analytic ? circle_j : NULL;
  m.params = mode;
  return m;
}

static void
test_circle (int analytic)
{
  cont_model m = circle_model (NULL, analytic);
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[2] = { -RAD * 0.8, -0.3 * RAD * 0.8 }, p0[2] = { -RAD * 0.6, RAD };
  double folds[4];
  int nf = 0, st, status;
  double lam_max = -1e9, lam_min = 1e9;

  par.ds = 0.05;
  par.ds_max = 0.1;
  par.max_points = 300;
  s = cont_stepper_alloc (&m, &par, &status);
  tap_ok (s != NULL && status == CONT_OK, "circle (%s): stepper allocated",
          analytic ? "analytic" : "fd");
  if (!s)
    return;
  st = cont_stepper_init (s, x0, p0, +1);
  tap_ok (st == CONT_OK, "circle: init corrects the start (%s)",
          cont_strerror (st));
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      double l = cont_stepper_lambda (s);
      if (l > lam_max)
        lam_max = l;
      if (l < lam_min)
        lam_min = l;
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD && nf < 4)
        folds[nf++] = l;
      if (cont_stepper_s (s) > 2 * M_PI * RAD * 0.9)
        break;
    }
  tap_ok (st == CONT_POINT || st == CONT_EVENT,
          "circle: went around without error (%s)", cont_strerror (st));
  tap_ok (nf == 2, "circle: two folds (got %d)", nf);
  if (nf >= 2)
    {
      tap_close (folds[0], RAD, 1e-10, "circle: first fold at lambda = r");
      tap_close (folds[1], -RAD, 1e-10, "circle: second fold at lambda = -r");
    }
  tap_ok (lam_max <= RAD + 1e-12 && lam_min >= -RAD - 1e-12,
          "circle: never left the circle's lambda range");
  tap_ok (cont_stepper_npoints (s) > 20 && cont_stepper_nfev (s) > 0,
          "circle: counters advance (%zu points)", cont_stepper_npoints (s));
  cont_stepper_free (s);
}

static void
test_user_and_bounds (void)
{
  cont_model m = circle_model (NULL, 1);
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[2] = { -0.2, -0.06 }, p0[2] = { -1.0, RAD };
  int st, nuser = 0, last_pt = 0;
  double xu = NAN, lam_last = NAN;

  m.user = user_x;
  par.lambda_min = -1.5;
  par.lambda_max = 1.2;
  par.ds = 0.03;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, -1); /* x grows as lambda decreases? */
  tap_ok (st == CONT_OK, "bounds: init");
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_USER)
        {
          nuser++;
          xu = cont_stepper_x (s)[0];
        }
      lam_last = cont_stepper_lambda (s);
      last_pt++;
    }
  tap_ok (st == CONT_DONE, "bounds: ends with CONT_DONE (%s)",
          cont_strerror (st));
  tap_close (lam_last, -1.5, 1e-12, "bounds: last point exactly on lambda_min");
  tap_ok (nuser == 0, "bounds: no user event on this arc (x < 0)");
  (void) xu;
  cont_stepper_free (s);

  /* the other way: x goes through 0.5 after the fold at -r */
  par.lambda_min = -2;
  par.lambda_max = 0.0;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, -1);
  nuser = 0;
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_USER)
      {
        nuser++;
        xu = cont_stepper_x (s)[0];
        lam_last = cont_stepper_lambda (s);
      }
  tap_ok (nuser == 1, "user event found once (got %d)", nuser);
  tap_close (xu, 0.5, 1e-9, "user event located at x = 0.5");
  tap_close (lam_last, -sqrt (RAD * RAD - 0.25), 1e-9,
             "user event at lambda = -sqrt(r^2 - 0.25)");
  cont_stepper_free (s);

  /* max_points */
  par = cont_params_default ();
  par.max_points = 5;
  s = cont_stepper_alloc (&m, &par, NULL);
  cont_stepper_init (s, x0, p0, 1);
  last_pt = 0;
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    last_pt++;
  tap_ok (st == CONT_DONE && cont_stepper_npoints (s) == 5,
          "max_points bounds the run (%zu points)", cont_stepper_npoints (s));
  cont_stepper_free (s);
}

static void
test_branch_point (void)
{
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[1] = { 0.0 }, p0[1] = { -1.0 };
  int st, nbp = 0;
  double lbp = NAN;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = tc_r;
  par.lambda_max = 1.0;
  par.ds = 0.07;
  par.ds_max = 0.07;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, 1);
  tap_ok (st == CONT_OK, "transcritical: init on x = 0");
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_BRANCH)
      {
        nbp++;
        lbp = cont_stepper_lambda (s);
      }
  tap_ok (st == CONT_DONE, "transcritical: reaches lambda_max (%s: %s)",
          cont_strerror (st), cont_stepper_errmsg (s));
  tap_ok (nbp == 1, "transcritical: one branch point (got %d)", nbp);
  tap_close (lbp, 0.0, 1e-6, "transcritical: BP at lambda = 0");
  cont_stepper_free (s);
}

static void
test_errors (void)
{
  int mode = 1, st, status = 0;
  cont_model m = circle_model (&mode, 1), bad;
  cont_params par = cont_params_default (), bp;
  cont_stepper *s;
  double x0[2] = { -1.0, -0.3 }, p0[2] = { -sqrt (RAD * RAD - 1.0), RAD };
  double J[4], w[8], err;
  const int codes[] = { CONT_OK, CONT_POINT, CONT_DONE, CONT_EVENT,
                        CONT_EINVAL, CONT_ENOMEM, CONT_EMODEL, CONT_ENOCONV,
                        CONT_ESING, CONT_ESTOPPED, CONT_ELAPACK, CONT_ENOTSUP,
                        CONT_EGSL, CONT_ENAN, CONT_EMAXITER };
  size_t i, j;
  int distinct = 1;

  for (i = 0; i < sizeof codes / sizeof codes[0]; i++)
    for (j = 0; j < i; j++)
      if (!strcmp (cont_strerror (codes[i]), cont_strerror (codes[j])))
        distinct = 0;
  tap_ok (distinct && strcmp (cont_strerror (12345), "unknown status") == 0,
          "cont_strerror: distinct messages, unknown code handled");
  tap_ok (!strcmp (cont_event_name (CONT_EV_FOLD), "fold")
              && !strcmp (cont_event_name (CONT_EV_PD), "PD"),
          "cont_event_name");

  /* bad arguments to alloc */
  tap_ok (cont_stepper_alloc (NULL, &par, &status) == NULL
              && status == CONT_EINVAL,
          "alloc(NULL model) -> EINVAL");
  bp = par;
  bp.ds_min = 1.0;
  tap_ok (cont_stepper_alloc (&m, &bp, &status) == NULL
              && status == CONT_EINVAL,
          "alloc(ds_min > ds) -> EINVAL");
  bp = par;
  bp.ip = 5;
  tap_ok (cont_stepper_alloc (&m, &bp, &status) == NULL
              && status == CONT_EINVAL,
          "alloc(ip >= np) -> EINVAL");
  bp = par;
  bp.stability = 1;
  tap_ok (cont_stepper_alloc (&m, &bp, &status) == NULL
              && status == CONT_EINVAL,
          "alloc(stability without callback) -> EINVAL");
  bad = m;
  bad.residual = NULL;
  tap_ok (cont_stepper_alloc (&bad, &par, &status) == NULL,
          "alloc(no residual) -> NULL");
  cont_stepper_free (NULL);
  tap_ok (1, "cont_stepper_free(NULL) is a no-op");

  /* step before init, NaN start */
  s = cont_stepper_alloc (&m, &par, &status);
  tap_ok (cont_step (s) == CONT_EINVAL, "cont_step before init -> EINVAL");
  x0[0] = NAN;
  tap_ok (cont_stepper_init (s, x0, p0, 1) == CONT_EINVAL
              && strlen (cont_stepper_errmsg (s)) > 0,
          "init with NaN -> EINVAL with a message");
  x0[0] = -1.0;
  tap_ok (cont_stepper_init (s, x0, p0, 0) == CONT_EINVAL,
          "init with dir = 0 -> EINVAL");

  /* recoverable failure: the model refuses lambda > 0.5, the stepper shrinks
   * ds down to ds_min and stops with ENOCONV, keeping its last point */
  st = cont_stepper_init (s, x0, p0, 1);
  tap_ok (st == CONT_OK, "domain test: init");
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    ;
  tap_ok (st == CONT_ENOCONV, "model returning > 0: stops with ENOCONV (%s)",
          cont_strerror (st));
  tap_ok (cont_stepper_nfailed (s) > 5 && cont_stepper_lambda (s) <= 0.5
              && cont_stepper_lambda (s) > 0.5 - 1e-4,
          "... after shrinking the step (%zu rejections), last point kept at "
          "lambda = %.8f",
          cont_stepper_nfailed (s), cont_stepper_lambda (s));
  tap_ok (strstr (cont_stepper_errmsg (s), "ds_min") != NULL,
          "... with a message: %s", cont_stepper_errmsg (s));
  cont_stepper_free (s);

  /* fatal failure */
  mode = 2;
  s = cont_stepper_alloc (&m, &par, NULL);
  cont_stepper_init (s, x0, p0, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    ;
  tap_ok (st == CONT_EMODEL, "model returning < 0: EMODEL (%s)",
          cont_stepper_errmsg (s));
  tap_ok (cont_step (s) == CONT_EMODEL, "stepper stays in the error state");
  cont_stepper_free (s);

  /* no root, singular start */
  memset (&bad, 0, sizeof bad);
  bad.n = 1;
  bad.np = 1;
  bad.residual = noroot_r;
  s = cont_stepper_alloc (&bad, &par, NULL);
  x0[0] = 0.3;
  st = cont_stepper_init (s, x0, p0, 1);
  tap_ok (st == CONT_ENOCONV || st == CONT_ESING,
          "start without a solution -> ENOCONV/ESING (%s)", cont_strerror (st));
  cont_stepper_free (s);
  bad.residual = square_r;
  s = cont_stepper_alloc (&bad, &par, NULL);
  x0[0] = 0.0;
  st = cont_stepper_init (s, x0, p0, 1);
  tap_ok (st == CONT_ESING, "singular start -> ESING (%s)", cont_strerror (st));
  cont_stepper_free (s);

  /* utilities */
  mode = 0;
  x0[0] = -1.0;
  x0[1] = 0.0;
  tap_ok (cont_newton (&m, &par, x0, p0) == CONT_OK
              && fabs (x0[1] + 0.3) < 1e-12,
          "cont_newton converges");
  tap_ok (cont_newton (NULL, &par, x0, p0) == CONT_EINVAL,
          "cont_newton(NULL) -> EINVAL");
  err = NAN;
  st = cont_check_jacobian (&m, x0, p0, 0, &err);
  tap_ok (st == CONT_OK && err < 1e-8,
          "cont_check_jacobian: analytic = FD (err %.2g)", err);
  bad = m;
  bad.jacobian = NULL;
  tap_ok (cont_check_jacobian (&bad, x0, p0, 0, &err) == CONT_ENOTSUP,
          "cont_check_jacobian without Jacobian -> ENOTSUP");
  tap_ok (cont_fdjac (&m, x0, p0, 0, 1e-7, J, NULL, w) == CONT_OK
              && fabs (J[0] - 2 * x0[0]) < 1e-6,
          "cont_fdjac");
  tap_ok (cont_fdjac (&m, x0, p0, 0, -1.0, J, NULL, w) == CONT_EINVAL,
          "cont_fdjac(h < 0) -> EINVAL");
}

/* a corner turning by 143 degrees: x = 3 |lambda| */
static int
corner_r (size_t n, const double x[], size_t np, const double p[], double r[],
          void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = x[0] - 3.0 * fabs (p[0]);
  return 0;
}

static int
corner_j (size_t n, const double x[], size_t np, const double p[], size_t ip,
          unsigned want, double J[], double dp[], unsigned *done, void *params)
{
  (void) n;
  (void) np;
  (void) x;
  (void) ip;
  (void) params;
  if (want & CONT_WANT_DX)
    J[0] = 1.0;
  if (want & CONT_WANT_DP)
    dp[0] = p[0] > 0 ? -3.0 : 3.0;
  *done = want;
  return 0;
}

static void
test_corner (void)
{
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[1] = { 3.0 }, p0[1] = { -1.0 };
  int st, back = 0;
  double lprev = -2;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = corner_r;
  m.jacobian = corner_j;
  par.lambda_max = 1.0;
  par.ds = 0.1;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      if (cont_stepper_lambda (s) < lprev - 1e-12)
        back++;
      lprev = cont_stepper_lambda (s);
    }
  tap_ok (st == CONT_DONE, "corner (143 deg turn): passed and reached the end (%s: %s)",
          cont_strerror (st), cont_stepper_errmsg (s));
  tap_ok (cont_stepper_ncorners (s) >= 1, "corner: passed by the sphere corrector (%zu)",
          cont_stepper_ncorners (s));
  tap_ok (back == 0, "corner: never went back along the branch");
  tap_close (cont_stepper_x (s)[0], 3.0, 1e-9, "corner: on the outgoing branch at the end");
  tap_ok (cont_stepper_npoints (s) < 200, "corner: no stall (%zu points)",
          cont_stepper_npoints (s));
  cont_stepper_free (s);
}

/* a corner where lambda reverses: lambda = -3 |x| (a "roof") */
static int
roof_r (size_t n, const double x[], size_t np, const double p[], double r[],
        void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = p[0] + 3.0 * fabs (x[0]);
  return 0;
}

static void
test_roof (void)
{
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[1] = { -1.0 }, p0[1] = { -3.0 };
  int st;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = roof_r;
  par.lambda_min = -3.5;
  par.ds = 0.1;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    ;
  tap_ok (st == CONT_DONE, "roof corner (lambda reverses): passed (%s: %s)",
          cont_strerror (st), cont_stepper_errmsg (s));
  tap_ok (cont_stepper_x (s)[0] > 1.0,
          "roof corner: ends on the outgoing branch (x = %.3f)",
          cont_stepper_x (s)[0]);
  cont_stepper_free (s);
}

/* Stability changes from a synthetic multiplier set on the trivial branch
 * x = lambda: kind 0: real mu = -(1 + lambda) (PD at lambda = 0.3 after a
 * shift), kind 1: pair (1 + lambda) e^{+-i} (NS), kind 2: real 1 + lambda. */
static int
line_r (size_t n, const double x[], size_t np, const double p[], double r[],
        void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = x[0] - p[0];
  return 0;
}

static int
fake_stab (size_t n, const double x[], size_t np, const double p[],
           const double J[], double mre[], double mim[], int *nun, void *data)
{
  const int *kind = data;
  double a = 1.0 + (p[0] - 0.3);
  (void) n;
  (void) x;
  (void) np;
  (void) J;
  mre[1] = 0.5;
  mim[1] = 0.0;
  mre[2] = 0.2;
  mim[2] = 0.1;
  switch (*kind)
    {
    case 0:
      mre[0] = -a;
      mim[0] = 0.0;
      break;
    case 1:
      mre[0] = a * cos (1.0);
      mim[0] = a * sin (1.0);
      mre[1] = a * cos (1.0);
      mim[1] = -a * sin (1.0);
      break;
    default:
      mre[0] = a;
      mim[0] = 0.0;
      break;
    }
  *nun = 0;
  {
    int i;
    for (i = 0; i < 3; i++)
      if (hypot (mre[i], mim[i]) > 1.0 + 1e-9)
        ++*nun;
  }
  return 0;
}

static void
test_stability_events (void)
{
  /* a real multiplier through +1 where lambda does not turn (the branch
   * x = lambda has no fold) is a branch point, not a fold */
  static const cont_event want[3] = { CONT_EV_PD, CONT_EV_NS, CONT_EV_BRANCH };
  static const char *const name[3] = { "PD", "NS", "real +1" };
  int kind;
  for (kind = 0; kind < 3; kind++)
    {
      cont_model m;
      cont_params par = cont_params_default ();
      cont_stepper *s;
      double x0[1] = { 0.0 }, p0[1] = { 0.0 };
      int st, nev = 0;
      cont_event ev = CONT_EV_NONE;
      double lev = NAN;
      memset (&m, 0, sizeof m);
      m.n = 1;
      m.np = 1;
      m.residual = line_r;
      m.stability = fake_stab;
      m.nmu = 3;
      m.stab_params = &kind;
      par.stability = 1;
      par.lambda_max = 1.0;
      par.ds = 0.13;
      par.ds_max = 0.13;
      s = cont_stepper_alloc (&m, &par, NULL);
      cont_stepper_init (s, x0, p0, 1);
      tap_ok (cont_stepper_nunstable (s) == 0, "%s: stable at the start",
              name[kind]);
      while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
        if (st == CONT_EVENT)
          {
            nev++;
            ev = cont_stepper_event (s);
            lev = cont_stepper_lambda (s);
          }
      tap_ok (st == CONT_DONE && nev == 1, "%s: one event (%d)", name[kind],
              nev);
      tap_ok (ev == want[kind], "%s: classified as %s (got %s)", name[kind],
              cont_event_name (want[kind]), cont_event_name (ev));
      tap_close (lev, 0.3, 1e-8, "%s: located at lambda = 0.3", name[kind]);
      tap_ok (cont_stepper_nunstable (s) == (kind == 1 ? 2 : 1),
              "%s: unstable after it (%d)", name[kind],
              cont_stepper_nunstable (s));
      cont_stepper_free (s);
    }
}

static int
stop_after_3 (const cont_stepper *s, int status, void *data)
{
  int *count = data;
  (void) s;
  (void) status;
  return ++*count >= 3;
}

static void
test_run (void)
{
  cont_model m = circle_model (NULL, 1);
  cont_params par = cont_params_default ();
  cont_stepper *s = cont_stepper_alloc (&m, &par, NULL);
  double x0[2] = { -1.0, -0.3 }, p0[2] = { -sqrt (RAD * RAD - 1.0), RAD };
  int count = 0, st;
  cont_stepper_init (s, x0, p0, 1);
  st = cont_run (s, stop_after_3, &count);
  tap_ok (st == CONT_ESTOPPED && count == 3,
          "cont_run: progress callback stops the run");
  cont_stepper_free (s);
  par.lambda_max = 1.0;
  s = cont_stepper_alloc (&m, &par, NULL);
  cont_stepper_init (s, x0, p0, 1);
  st = cont_run (s, NULL, NULL);
  tap_ok (st == CONT_DONE && fabs (cont_stepper_lambda (s) - 1.0) < 1e-12,
          "cont_run: runs to the bound");
  cont_stepper_free (s);
}

/* Linear oscillator at one harmonic in (a, b) = (cos, sin) coefficients:
 *   (1 - l^2) a + 2 xi l b = F,   (1 - l^2) b - 2 xi l a = 0,
 * a graph over lambda (no fold), |x| = F / sqrt((1 - l^2)^2 + (2 xi l)^2)
 * with its maximum F / (2 xi sqrt(1 - xi^2)) at l^2 = 1 - 2 xi^2.  With
 * tiny xi the branch is a circle of diameter ~ F / (2 xi) traversed within
 * Delta lambda ~ 2 xi: a sharp resonance loop. */
typedef struct
{
  double xi, F;
} osc_par;

static int
osc_r (size_t n, const double x[], size_t np, const double p[], double r[],
       void *params)
{
  const osc_par *o = params;
  double k = 1.0 - p[0] * p[0], c = 2.0 * o->xi * p[0];
  (void) n;
  (void) np;
  r[0] = k * x[0] + c * x[1] - o->F;
  r[1] = k * x[1] - c * x[0];
  return 0;
}

/* the peak: d(a^2 + b^2)/ds */
static int
osc_user (size_t n, const double x[], size_t np, const double p[],
          const double t[], double *g, void *params)
{
  (void) n;
  (void) np;
  (void) p;
  (void) params;
  *g = 2.0 * (x[0] * t[0] + x[1] * t[1]);
  return 0;
}

static void
test_sharp_resonance (void)
{
  /* the two loops of the stress cases linear 4492 and 6778 */
  static const double xis[2] = { 0.0035, 1e-4 }, Fs[2] = { 0.0036, 0.0022 };
  static const double l0[2] = { 0.583, 0.9517 }, l1[2] = { 2.744, 2.805 };
  int k;
  for (k = 0; k < 2; k++)
    {
      osc_par o;
      cont_model m;
      cont_params par = cont_params_default ();
      cont_stepper *s;
      double x0[2], p0[1], lprev, lpeak = NAN, apeak = NAN, want_l, want_a;
      int st, nfold = 0, npeak = 0, nrev = 0;
      o.xi = xis[k];
      o.F = Fs[k];
      memset (&m, 0, sizeof m);
      m.n = 2;
      m.np = 1;
      m.residual = osc_r;
      m.user = osc_user;
      m.params = &o;
      par.ds = 0.1;
      par.ds_max = 0.5;
      par.lambda_min = l0[k] - 1e-9;
      par.lambda_max = l1[k];
      p0[0] = l0[k];
      x0[0] = o.F / (1.0 - l0[k] * l0[k]);
      x0[1] = 0.0;
      s = cont_stepper_alloc (&m, &par, NULL);
      st = cont_stepper_init (s, x0, p0, 1);
      lprev = cont_stepper_lambda (s);
      while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
        {
          double l = cont_stepper_lambda (s);
          if (l < lprev)
            nrev++;
          lprev = l;
          if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD)
            nfold++;
          if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_USER)
            {
              const double *x = cont_stepper_x (s);
              npeak++;
              lpeak = l;
              apeak = hypot (x[0], x[1]);
            }
        }
      want_l = sqrt (1.0 - 2.0 * o.xi * o.xi);
      want_a = o.F / (2.0 * o.xi * sqrt (1.0 - o.xi * o.xi));
      tap_ok (st == CONT_DONE && cont_stepper_lambda (s) == l1[k],
              "sharp resonance xi = %g: traced to the end (%s: %s)", o.xi,
              cont_strerror (st), cont_stepper_errmsg (s));
      tap_ok (nfold == 0 && nrev == 0,
              "sharp resonance xi = %g: no fold, lambda never decreases "
              "(%d folds, %d reversals)", o.xi, nfold, nrev);
      tap_ok (npeak == 1, "sharp resonance xi = %g: one peak (%d)", o.xi,
              npeak);
      tap_close (lpeak, want_l, 1e-9, "sharp resonance xi = %g: peak at "
                 "lambda = sqrt(1 - 2 xi^2)", o.xi);
      tap_close (apeak / want_a, 1.0, 1e-9, "sharp resonance xi = %g: peak "
                 "amplitude F / (2 xi sqrt(1 - xi^2))", o.xi);
      tap_ok (cont_stepper_nfev (s) < 20000,
              "sharp resonance xi = %g: bounded work (%zu residuals)", o.xi,
              cont_stepper_nfev (s));
      cont_stepper_free (s);
    }
}

/* max_evals ends the run with CONT_EMAXITER and keeps the last point. */
static void
test_max_evals (void)
{
  osc_par o = { 0.0035, 0.0036 };
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[2], p0[1] = { 0.583 }, r[2];
  const double *x;
  int st;
  size_t np;
  memset (&m, 0, sizeof m);
  m.n = 2;
  m.np = 1;
  m.residual = osc_r;
  m.params = &o;
  par.max_evals = 60;
  par.lambda_max = 2.744;
  x0[0] = o.F / (1.0 - p0[0] * p0[0]);
  x0[1] = 0.0;
  s = cont_stepper_alloc (&m, &par, NULL);
  cont_stepper_init (s, x0, p0, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    ;
  np = cont_stepper_npoints (s);
  tap_ok (st == CONT_EMAXITER && strstr (cont_stepper_errmsg (s), "max_evals"),
          "max_evals: CONT_EMAXITER (%s: %s)", cont_strerror (st),
          cont_stepper_errmsg (s));
  tap_ok (cont_stepper_nfev (s) <= 61 && np > 1,
          "max_evals: at most max_evals residuals (%zu), %zu points kept",
          cont_stepper_nfev (s), np);
  x = cont_stepper_x (s);
  osc_r (2, x, 1, cont_stepper_p (s), r, &o);
  tap_ok (fabs (r[0]) < 1e-9 && fabs (r[1]) < 1e-9
              && cont_stepper_lambda (s) < 2.744,
          "max_evals: the kept last point is a solution (|R| = %.1e, "
          "lambda = %g)", fmax (fabs (r[0]), fabs (r[1])),
          cont_stepper_lambda (s));
  tap_ok (cont_step (s) == CONT_EMAXITER, "max_evals: the error sticks");
  cont_stepper_free (s);
}

/* A multiplier that stays within the count's tolerance of the unit
 * circle: |mu| = 1 + 1e-3 (0.7 + lambda), counted unstable above
 * 1 + 1e-3, i.e. from lambda = 0.3 on, while |mu| - 1 > 0 everywhere. */
static int
tol_stab (size_t n, const double x[], size_t np, const double p[],
          const double J[], double mre[], double mim[], int *nun, void *data)
{
  (void) n;
  (void) x;
  (void) np;
  (void) J;
  (void) data;
  mre[0] = 1.0 + 1e-3 * (0.7 + p[0]);
  mim[0] = 0.0;
  mre[1] = 0.5;
  mim[1] = 0.0;
  *nun = mre[0] > 1.0 + 1e-3;
  return 0;
}

static void
test_stability_within_tol (void)
{
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[1] = { 0.0 }, p0[1] = { 0.0 }, lev = NAN;
  int st, nev = 0;
  cont_event ev = CONT_EV_NONE;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = line_r;
  m.stability = tol_stab;
  m.nmu = 2;
  par.stability = 1;
  par.lambda_max = 1.0;
  par.ds = 0.13;
  par.ds_max = 0.13;
  s = cont_stepper_alloc (&m, &par, NULL);
  cont_stepper_init (s, x0, p0, 1);
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    if (st == CONT_EVENT)
      {
        nev++;
        ev = cont_stepper_event (s);
        lev = cont_stepper_lambda (s);
      }
  /* the multipliers at both ends lie outside 1 + stab_tol: their type
   * cannot be told from them, "stab" (never "fold") */
  tap_ok (st == CONT_DONE && nev == 1 && ev == CONT_EV_STAB,
          "count-only stability change: one event, stab (%d, %s)", nev,
          cont_event_name (ev));
  tap_close (lev, 0.3, 1e-6, "count-only stability change: located where "
             "the count changes");
  tap_ok (cont_stepper_nunstable (s) == 1, "count-only stability change: "
          "unstable after it");
  cont_stepper_free (s);
}

/* S-bend: R = lambda - (x^3 - A x), folds at x = +-sqrt(A/3), lambda =
 * -+(2A/3) sqrt(A/3); with g = x a user event lies in the middle.  A
 * step of 0.1 from x = -0.0537 passes the whole bend (width 0.02 in x):
 * t_lambda has the same sign at both ends, and only the event point
 * between them (t_lambda < 0) shows the two folds. */
#define SB_A 3e-4
static int
sbend_r (size_t n, const double x[], size_t np, const double p[], double r[],
         void *params)
{
  (void) n;
  (void) np;
  (void) params;
  r[0] = p[0] - (x[0] * x[0] * x[0] - SB_A * x[0]);
  return 0;
}

static void
test_sbend (void)
{
  cont_model m;
  cont_params par = cont_params_default ();
  cont_stepper *s;
  double x0[1] = { -0.0537 }, p0[1], folds[4], xf = sqrt (SB_A / 3.0);
  double lf = 2.0 * SB_A / 3.0 * xf, zero = 0.0;
  int st, nf = 0, nuser = 0;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = sbend_r;
  m.user = user_x;
  m.user_params = &zero;
  p0[0] = x0[0] * x0[0] * x0[0] - SB_A * x0[0];
  par.ds = 0.1;
  par.ds_max = 0.1;
  par.lambda_min = -1.0;
  par.lambda_max = 0.01;
  s = cont_stepper_alloc (&m, &par, NULL);
  st = cont_stepper_init (s, x0, p0, +1);
  tap_ok (st == CONT_OK, "S-bend: init");
  while ((st = cont_step (s)) == CONT_POINT || st == CONT_EVENT)
    {
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD && nf < 4)
        folds[nf++] = cont_stepper_lambda (s);
      if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_USER)
        nuser++;
    }
  tap_ok (st == CONT_DONE, "S-bend: reaches lambda_max (%s)",
          cont_strerror (st));
  tap_ok (nf == 2 && nuser == 1, "S-bend hidden in one step: both folds and "
          "the event between them found (%d folds, %d events)", nf, nuser);
  if (nf == 2)
    {
      tap_close (folds[0], lf, 1e-12, "S-bend: first fold at lambda = "
                 "(2A/3) sqrt(A/3)");
      tap_close (folds[1], -lf, 1e-12, "S-bend: second fold at lambda = "
                 "-(2A/3) sqrt(A/3)");
    }
  cont_stepper_free (s);
}

int
main (void)
{
  test_circle (1);
  test_circle (0);
  test_user_and_bounds ();
  test_branch_point ();
  test_errors ();
  test_run ();
  test_corner ();
  test_roof ();
  test_stability_events ();
  test_sharp_resonance ();
  test_max_evals ();
  test_stability_within_tol ();
  test_sbend ();
  return tap_done ();
}
