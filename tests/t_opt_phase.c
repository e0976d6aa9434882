/* tests/t_opt_phase.c -- an active phase
 * constraint.
 *
 * Case: friction2, Table 3-6, Z/a = 0.045, H = 1 (describing functions),
 * minimise peak T_a over Fs in [1, 40] N.  The unconstrained optimum
 * (Fs ~ 9.8 N) slips at the band edge Omega_b = 0.38, where its phase is
 * about -42 deg; stuck, the phase there would be -7.8 deg.  The
 * constraint phase@0.38 >= -20 is therefore active: it must move the
 * optimum to a larger Fs on the constraint boundary (to 1e-3 deg) with a
 * higher peak.  While the slider is stuck (Omega = 0.3 for both optima),
 * the friction element is a linear spring and dissipates nothing: the
 * phase equals that of the linear viscous isolator with the equivalent
 * stiffness k_eq(U) = (1 - kappa) + kappa + HSLDS describing function
 * (computed here by quadrature, independently of the model code), and is
 * the same for both slip forces; it is also within 0.05 deg of the
 * small-amplitude linear value with k0 = 1 + gamma (1 - delta) (the
 * difference is the HSLDS hardening at U ~ 0.03). */
#include <math.h>
#include <stdio.h>
#include "opt.h"
#include "tap.h"

#define PI 3.14159265358979323846
#define DELTA 1.875
#define GAMMA 0.9
#define XI 0.02
#define ZHAT 0.045

static opt_problem *
problem (const char *cons)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  par.algorithm = NLOPT_LN_COBYLA;
  par.xtol_abs = 1e-9;
  par.maxeval = 200;
  par.frf.nh = 1;
  par.frf.omega_start = 0.25;
  par.frf.omega_end = 0.7;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || opt_problem_set (op, "df=1") != CONT_OK
      || opt_problem_add_vars (op, "Fs:1:40") != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK
      || (cons && opt_problem_add_constraint (op, cons) != CONT_OK))
    {
      tap_diag ("setup: %s", op ? opt_problem_errmsg (op) : "alloc");
      opt_problem_free (op);
      return NULL;
    }
  return op;
}

/* first-harmonic stiffness of the HSLDS term g(u) = gamma (1 - delta /
 * sqrt(u^2 + 1)) u for u = U sin(psi): (1/(pi U)) int g(U sin) sin dpsi */
static double
hslds_keq (double U)
{
  int j, N = 20000;
  double s = 0;
  for (j = 0; j < N; j++)
    {
      double ps = 2 * PI * (j + 0.5) / N, u = U * sin (ps);
      s += GAMMA * (1 - DELTA / sqrt (u * u + 1)) * u * sin (ps);
    }
  return s * (2 * PI / N) / (PI * U);
}

/* phase (deg) of x/z for the stuck isolator at Omega w: linear viscous
 * with the equivalent stiffness at the self-consistent amplitude U */
static double
phase_stuck (double w)
{
  double U = 0.03, k = 1.0, c = 2 * XI * w;
  int it;
  for (it = 0; it < 200; it++)
    {
      k = 1.0 + hslds_keq (U);
      U = w * w * ZHAT / hypot (k - w * w, c);
    }
  return (atan2 (c, k) - atan2 (c, k - w * w)) * 180 / PI;
}

int
main (void)
{
  opt_problem *u, *p;
  const opt_result *ru, *rp;
  double phu, php, x[1], c[2], f, xu;

  u = problem ("phase@0.38>=-1000"); /* inactive: reports the phase */
  p = problem ("phase@0.38>=-20");
  if (u == NULL || p == NULL)
    {
      tap_ok (0, "set up");
      return tap_done ();
    }
  opt_problem_solve (u, NULL);
  opt_problem_solve (p, NULL);
  ru = opt_problem_result (u);
  rp = opt_problem_result (p);
  tap_ok (ru && ru->status > 0 && ru->verified, "unconstrained run: %s",
          ru ? ru->status_text : "none");
  tap_ok (rp && rp->status > 0 && rp->verified, "constrained run: %s, %zu "
          "evaluations", rp ? rp->status_text : "none",
          rp ? rp->evaluations : 0);
  if (!ru || !rp)
    return tap_done ();
  phu = -1000.0 - ru->c[0];
  php = -20.0 - rp->c[0];
  tap_diag ("unconstrained: Fs = %.6f N, peak %.8f, phase@0.38 = %.6f deg",
            ru->x[0], ru->objective, phu);
  tap_diag ("constrained:   Fs = %.6f N, peak %.8f, phase@0.38 = %.6f deg",
            rp->x[0], rp->objective, php);
  tap_ok (phu < -20.0 - 1.0, "the constraint is active at the unconstrained "
          "optimum (phase %.3f < -20)", phu);
  tap_close (php, -20.0, 1e-3, "constrained optimum on the boundary "
             "phase@0.38 = -20 deg (to 1e-3 deg)");
  tap_ok (rp->satisfied[0], "constraint reported satisfied");
  tap_ok (rp->objective > ru->objective + 1e-3, "higher peak with the "
          "constraint (%.6f > %.6f)", rp->objective, ru->objective);
  tap_ok (rp->x[0] > ru->x[0], "larger slip force (%.4f > %.4f N)", rp->x[0],
          ru->x[0]);

  /* stuck at Omega = 0.3: phase of the linear viscous isolator */
  xu = ru->x[0];
  opt_problem_free (u);
  u = problem ("phase@0.3>=-1000");
  if (u != NULL)
    {
      double ref = phase_stuck (0.3);
      double k0 = 1 + GAMMA * (1 - DELTA), cc = 2 * XI * 0.3;
      double lin0 = (atan2 (cc, k0) - atan2 (cc, k0 - 0.09)) * 180 / PI;
      x[0] = rp->x[0];
      if (opt_problem_evaluate (u, x, &f, c) == CONT_OK)
        {
          php = -1000.0 - c[0];
          tap_close (php, ref, 1e-6, "constrained optimum stuck at Omega = "
                     "0.3: phase = linear viscous (equivalent stiffness) "
                     "%.8f deg", ref);
          tap_close (php, lin0, 0.05, "... and within 0.05 deg of the small-"
                     "amplitude linear value %.5f deg", lin0);
        }
      else
        tap_ok (0, "evaluate at the constrained optimum");
      x[0] = xu;
      if (opt_problem_evaluate (u, x, &f, c) == CONT_OK)
        tap_close (-1000.0 - c[0], php, 1e-9, "same phase at the "
                   "unconstrained optimum (slider stuck, no friction "
                   "dissipation)");
      else
        tap_ok (0, "evaluate at the unconstrained optimum");
    }
  opt_problem_free (u);
  opt_problem_free (p);
  return tap_done ();
}
