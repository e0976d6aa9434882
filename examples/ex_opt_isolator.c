/* examples/ex_opt_isolator.c -- minimise the peak transmissibility of
 * dry-friction isolator 2 (thesis Table 3-6, Z/a = 0.045) over the slip
 * force Fs in N, as in doc/methods.md, Optimisation.
 *
 * Part of isocont.  Usage: ex_opt_isolator [ALGORITHM] [H]
 * (default LN_BOBYQA, H = 1 with the closed-form describing functions;
 * H > 1 uses the hysteretic AFT). */
#include <stdio.h>
#include <stdlib.h>
#include "opt.h"

int
main (int argc, char **argv)
{
  const char *alg = argc > 1 ? argv[1] : "LN_BOBYQA";
  int H = argc > 2 ? atoi (argv[2]) : 1;
  opt_params par = opt_params_default ();
  opt_problem *op;
  const opt_result *r;
  int st;
  size_t i;

  par.algorithm = nlopt_algorithm_from_string (alg);
  if ((int) par.algorithm < 0)
    {
      fprintf (stderr, "unknown NLopt algorithm '%s'\n", alg);
      return 1;
    }
  par.frf.nh = (size_t) (H > 0 ? H : 1);
  par.frf.omega_start = 0.25;
  par.frf.omega_end = 0.7;
  par.xtol_abs = 1e-4;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL)
    return 1;
  if (opt_problem_preset (op, "table3-6") != 0
      || (H == 1 && opt_problem_set (op, "df=1") != 0)
      || opt_problem_add_vars (op, "Fs:1:40") != 0
      || opt_problem_set_objective (op, "peak") != 0)
    {
      fprintf (stderr, "setup: %s\n", opt_problem_errmsg (op));
      opt_problem_free (op);
      return 1;
    }
  st = opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  if (r == NULL)
    {
      fprintf (stderr, "solve: %s\n", opt_problem_errmsg (op));
      opt_problem_free (op);
      return 1;
    }
  printf ("# %s, H = %d: %s (NLopt %d)\n", alg, H, r->status_text,
          (int) r->status);
  printf ("# eval  Fs/N  peak  mode  time/s\n");
  for (i = 0; i < opt_problem_nhistory (op); i++)
    {
      const opt_record *h = opt_problem_history (op, i);
      printf ("%4zu %12.8f %12.8f %-6s %.3f %s\n", h->index, h->x[0],
              h->objective, h->mode, h->time_s, h->message);
    }
  printf ("best Fs = %.6f N, peak T_a = %.8f (optimiser %.8f), %zu "
          "evaluations (%zu traces, %zu direct), %.3f s\n", r->x[0],
          r->objective, r->objective_opt, r->evaluations, r->traces,
          r->direct, r->time_s);
  if (opt_problem_best_frf (op))
    printf ("peak at Omega = %.6f\n", opt_problem_best_frf (op)->peak.omega);
  if (st != CONT_OK)
    fprintf (stderr, "solve: %s (%s)\n", opt_problem_errmsg (op),
             opt_strerror (st));
  opt_problem_free (op);
  return st == CONT_OK ? 0 : 2;
}
