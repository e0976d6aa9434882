/* tests/t_opt_spec.c -- libopt: objective/constraint specs, measures and
 * a small optimisation on the linear isolator, all against closed forms:
 *   T_a(W) = sqrt(1 + (2 xi W)^2) / sqrt((1 - W^2)^2 + (2 xi W)^2),
 *   phase(W) = atan(2 xi W) - atan2(2 xi W, 1 - W^2)  (negative = lag),
 *   onset = sqrt(2) for every xi. */
#include <math.h>
#include <string.h>
#include "opt.h"
#include "tap.h"

#define PI 3.14159265358979323846

static double
ta_lin (double xi, double w)
{
  double c = 2 * xi * w;
  return sqrt (1 + c * c) / sqrt ((1 - w * w) * (1 - w * w) + c * c);
}

static double
ph_lin (double xi, double w)
{
  double c = 2 * xi * w;
  return (atan (c) - atan2 (c, 1 - w * w)) * 180.0 / PI;
}

/* max of T_a over w in [a, b] by golden section (unimodal) */
static double
peak_lin (double xi, double a, double b)
{
  double g = (sqrt (5.0) - 1) / 2, c = b - g * (b - a), d = a + g * (b - a);
  int i;
  for (i = 0; i < 200; i++)
    {
      if (ta_lin (xi, c) > ta_lin (xi, d))
        b = d;
      else
        a = c;
      c = b - g * (b - a);
      d = a + g * (b - a);
    }
  return ta_lin (xi, 0.5 * (a + b));
}

/* f(xi) = peak + 20 isolation@3, the test objective, by closed form */
static double
fobj_lin (double xi)
{
  return peak_lin (xi, 0.5, 1.5) + 20.0 * ta_lin (xi, 3.0);
}

static opt_problem *
lin_problem (const opt_params *par, const char *obj)
{
  opt_problem *op = opt_problem_alloc (iso_model_lookup ("linear"), par, NULL);
  if (op == NULL)
    return NULL;
  if (opt_problem_add_var (op, "xi", 0.02, 0.3) != CONT_OK
      || opt_problem_set_objective (op, obj) != CONT_OK)
    {
      tap_diag ("setup: %s", opt_problem_errmsg (op));
      opt_problem_free (op);
      return NULL;
    }
  return op;
}

int
main (void)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  double x[1], f, c[4], xi;
  const opt_result *r;
  int st;
  size_t i;

  par.frf.nh = 1;
  par.frf.omega_start = 0.1;
  par.frf.omega_end = 3.5;

  /* --- parser: bad specs are rejected with a message ------------------ */
  op = lin_problem (&par, "peak");
  tap_ok (op != NULL, "linear problem set up");
  if (op == NULL)
    return tap_done ();
  {
    const char *bad[] = { "peak+", "phase", "peak@0.3", "nosuchthing",
                          "2*(peak", "phase@x", "peak peak" };
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
      {
        st = opt_problem_set_objective (op, bad[i]);
        tap_ok (st == OPT_ESPEC && opt_problem_errmsg (op)[0] != '\0',
                "objective '%s' rejected (%s)", bad[i],
                opt_problem_errmsg (op));
      }
    tap_ok (opt_problem_add_constraint (op, "peak") == OPT_ESPEC,
            "constraint without >= or <= rejected");
    tap_ok (opt_problem_add_constraint (op, "phase@0.3>=") == OPT_ESPEC,
            "constraint with empty right side rejected");
    tap_ok (opt_problem_add_var (op, "nosuch", 0, 1) == ISO_EUNKNOWN,
            "unknown design variable rejected");
    tap_ok (opt_problem_add_var (op, "xi", 0.3, 0.1) == OPT_ESPEC,
            "reversed bounds rejected");
    tap_ok (opt_problem_add_vars (op, "xi:0.1") == OPT_ESPEC,
            "--vars without HI rejected");
    tap_ok (opt_problem_set (op, "xi=abc") == CONT_EINVAL,
            "non-numeric setting rejected");
    tap_ok (opt_problem_set_levels (op, 1, (double[]) { -1.0 }) == OPT_ESPEC,
            "negative level rejected");
  }
  opt_problem_free (op);

  /* --- measures against the closed forms ------------------------------ */
  op = lin_problem (&par, "peak");
  xi = 0.0731;
  x[0] = xi;
  if (op != NULL
      && opt_problem_add_constraint (op, "phase@0.3>=-5") == CONT_OK
      && opt_problem_add_constraint (op, "isolation@2.5<=0.2") == CONT_OK
      && opt_problem_add_constraint (op, "onset>=1.4") == CONT_OK
      && opt_problem_add_constraint (op, "lag-band@0.8<=xi*100") == CONT_OK)
    {
      st = opt_problem_evaluate (op, x, &f, c);
      tap_ok (st == CONT_OK, "evaluate linear xi = %g (%s)", xi,
              opt_problem_errmsg (op));
      tap_close (f, peak_lin (xi, 0.5, 1.5), 1e-7, "peak = closed form");
      tap_close (-5.0 - c[0], ph_lin (xi, 0.3), 1e-8,
                 "phase@0.3 = closed form (%g deg)", ph_lin (xi, 0.3));
      tap_close (c[1] + 0.2, ta_lin (xi, 2.5), 1e-9, "isolation@2.5 = closed form");
      tap_close (1.4 - c[2], sqrt (2.0), 1e-8, "onset = sqrt(2)");
      tap_close (c[3] + xi * 100, -ph_lin (xi, 0.8), 1e-8,
                 "lag-band@0.8 = lag at 0.8 (lag grows with Omega)");
    }
  else
    tap_ok (0, "constraints parsed");
  opt_problem_free (op);

  op = lin_problem (&par, "peak+0.05*lag@0.3-2*(isolation@2-1)/xi");
  if (op != NULL && opt_problem_evaluate (op, x, &f, NULL) == CONT_OK)
    tap_close (f, peak_lin (xi, 0.5, 1.5) - 0.05 * ph_lin (xi, 0.3)
                      - 2 * (ta_lin (xi, 2.0) - 1) / xi,
               1e-6, "weighted sum of measures and parameters");
  else
    tap_ok (0, "weighted sum evaluated");
  opt_problem_free (op);

  /* --- a one-variable optimisation with an interior optimum ----------- */
  {
    double a = 0.02, b = 0.3, g = (sqrt (5.0) - 1) / 2, cc, d, xs;
    int k;
    cc = b - g * (b - a);
    d = a + g * (b - a);
    for (k = 0; k < 200; k++)
      {
        if (fobj_lin (cc) < fobj_lin (d))
          b = d;
        else
          a = cc;
        cc = b - g * (b - a);
        d = a + g * (b - a);
      }
    xs = 0.5 * (a + b);
    par.algorithm = NLOPT_LN_BOBYQA;
    par.xtol_abs = 1e-7;
    op = lin_problem (&par, "peak+20*isolation@3");
    if (op != NULL)
      opt_problem_solve (op, NULL);
    r = op ? opt_problem_result (op) : NULL;
    tap_ok (r != NULL && r->status > 0, "BOBYQA on the linear problem: %s",
            r ? r->status_text : "no result");
    if (r)
      {
        tap_close (r->x[0], xs, 1e-4, "optimal xi = closed form %.6f", xs);
        tap_close (r->objective, fobj_lin (r->x[0]), 1e-6,
                   "objective at the optimum = closed form");
        tap_ok (r->verified && opt_problem_best_frf (op) != NULL,
                "optimum verified by a trace");
        tap_ok (opt_problem_nhistory (op) == r->evaluations,
                "history has one record per evaluation (%zu)",
                r->evaluations);
      }
    opt_problem_free (op);

    /* the same with a parameter constraint xi <= 0.8 xs: active */
    par.algorithm = NLOPT_LN_COBYLA;
    op = lin_problem (&par, "peak+20*isolation@3");
    if (op != NULL)
      {
        char spec[64];
        snprintf (spec, sizeof spec, "xi<=%.10g", 0.8 * xs);
        opt_problem_add_constraint (op, spec);
        opt_problem_solve (op, NULL);
      }
    r = op ? opt_problem_result (op) : NULL;
    tap_ok (r != NULL && r->status > 0, "COBYLA with xi <= 0.8 xi*: %s",
            r ? r->status_text : "no result");
    if (r)
      {
        tap_close (r->x[0], 0.8 * xs, 1e-6, "optimum on the constraint");
        tap_ok (r->satisfied[0], "constraint reported satisfied (c = %g)",
                r->c[0]);
      }
    opt_problem_free (op);

    /* BOBYQA has no constraints: penalty */
    par.algorithm = NLOPT_LN_BOBYQA;
    op = lin_problem (&par, "peak+20*isolation@3");
    if (op != NULL)
      {
        char spec[64];
        snprintf (spec, sizeof spec, "xi<=%.10g", 0.8 * xs);
        opt_problem_add_constraint (op, spec);
        opt_problem_solve (op, NULL);
      }
    r = op ? opt_problem_result (op) : NULL;
    tap_ok (r != NULL && r->satisfied[0] && fabs (r->x[0] - 0.8 * xs) < 3e-3,
            "BOBYQA with the constraint as exterior penalty: xi = %g feasible, near the bound (approximate)",
            r ? r->x[0] : NAN);
    opt_problem_free (op);
  }

  /* multistart reproducible with a seed */
  {
    double xa = NAN, xb = NAN;
    size_t na = 0, nb = 1;
    int rep;
    par.algorithm = NLOPT_LN_SBPLX;
    par.multistart = 3;
    par.seed = 42;
    par.xtol_abs = 1e-5;
    for (rep = 0; rep < 2; rep++)
      {
        op = lin_problem (&par, "peak+20*isolation@3");
        if (op)
          opt_problem_solve (op, NULL);
        r = op ? opt_problem_result (op) : NULL;
        if (r && rep == 0)
          xa = r->x[0], na = r->evaluations;
        else if (r)
          xb = r->x[0], nb = r->evaluations;
        if (r && rep == 1)
          tap_ok (opt_problem_history (op, r->evaluations - 1)->start == 2,
                  "three starts recorded");
        opt_problem_free (op);
      }
    tap_ok (xa == xb && na == nb, "multistart with seed 42 reproducible "
            "(%g, %zu evaluations)", xa, na);
  }
  return tap_done ();
}
