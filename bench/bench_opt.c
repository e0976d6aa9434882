/* bench/bench_opt.c -- timings of libopt (performance targets):
 *   1. friction2 Table 3-6, minimise peak over Fs in [1, 40] N at H = 1
 *      (describing functions), LN_BOBYQA: target <= 1 s;
 *   2. Fs, delta, gamma with not-bistable and a non-negative slipping
 *      stiffness, LN_COBYLA, multistart 8, H = 3 (hysteretic AFT, 128
 *      samples): target <= 30 s.
 * Usage: bench_opt [1|2] (default both).  Prints wall times. */
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "opt.h"

static int
run (int which)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  const opt_result *r;
  size_t i;
  int st;
  par.frf.omega_start = which == 1 ? 0.25 : 0.1;
  par.frf.omega_end = which == 1 ? 0.7 : 0.8;
  if (which == 1)
    {
      par.algorithm = NLOPT_LN_BOBYQA;
      par.xtol_abs = 1e-4;
      par.frf.nh = 1;
    }
  else
    {
      par.algorithm = NLOPT_LN_COBYLA;
      par.multistart = 8;
      par.seed = 3;
      par.maxeval = 80;
      par.xtol_abs = 1e-4;
      par.frf.nh = 3;
      par.frf.nt = 128;
    }
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || (which == 1 && opt_problem_set (op, "df=1") != CONT_OK)
      || opt_problem_add_vars (op, which == 1 ? "Fs:1:40"
                               : "Fs:2:30,delta:1.5:2.2,gamma:0.5:1.2")
             != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK
      || (which == 2
          && (opt_problem_add_constraint (op, "not-bistable") != CONT_OK
              || opt_problem_add_constraint (op, "1-kappa+gamma*(1-delta)>=0.01")
                     != CONT_OK)))
    {
      fprintf (stderr, "setup: %s\n", op ? opt_problem_errmsg (op) : "alloc");
      opt_problem_free (op);
      return 1;
    }
  st = opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  if (r == NULL)
    {
      fprintf (stderr, "solve: %s (%s)\n", opt_problem_errmsg (op),
               opt_strerror (st));
      opt_problem_free (op);
      return 1;
    }
  printf ("case %d: %s, H = %zu, %zu starts: %s\n", which,
          nlopt_algorithm_to_string (par.algorithm), par.frf.nh,
          par.multistart, r->status_text);
  for (i = 0; i < opt_problem_nvar (op); i++)
    printf ("  %-6s = %.6f\n", opt_problem_var_name (op, i), r->x[i]);
  printf ("  peak T_a = %.8f, %zu evaluations (%zu traces, %zu direct, %zu "
          "failed)\n  wall time %.3f s (target %s)\n", r->objective,
          r->evaluations, r->traces, r->direct, r->failed, r->time_s,
          which == 1 ? "<= 1 s" : "<= 30 s");
  opt_problem_free (op);
  return 0;
}

int
main (int argc, char **argv)
{
  int which = argc > 1 ? atoi (argv[1]) : 0, st = 0;
  gsl_set_error_handler_off ();
  if (which == 0 || which == 1)
    st |= run (1);
  if (which == 0 || which == 2)
    st |= run (2);
  return st;
}
