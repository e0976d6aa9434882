/* tests/t_opt_fail.c -- deliberately failing
 * evaluations are reported and the run ends with a clear status.
 *   (a) friction2, minimise peak over delta in [1.5, 2.4] from 1.8: the
 *       peak falls as the stuck stiffness 1 + gamma (1 - delta) -> 0, and
 *       beyond delta = 1 + 1/gamma = 2.1111 the model rejects the design
 *       as bistable (outside its domain).  Penalty mode: the failures are
 *       recorded with the model's message, the run goes on and returns the
 *       valid design at the domain boundary.
 *   (b) delta in [0.6, 1.6] started at delta = 0.8 (the model rejects
 *       delta <= 1) with OPT_FAIL_STOP: the first evaluation fails, the
 *       run ends by nlopt_force_stop with NLOPT_FORCED_STOP and a status
 *       text naming the reason; nothing is verified, nothing crashes.
 *   (c) a measure that is undefined everywhere (onset of the linear
 *       isolator in a range ending below sqrt(2)): every evaluation fails
 *       with its reason and the run reports "no successful evaluation".
 *   (d) the CLI exits with status 2 and says why; a successful CLI run
 *       writes the JSON summary with the contract's keys and the history
 *       CSV (one row per evaluation). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/wait.h>
#include <jansson.h>
#include "opt.h"
#include "tap.h"

static opt_problem *
f2_problem (int on_failure, const char *vars, double w0)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  par.algorithm = NLOPT_LN_COBYLA;
  par.on_failure = on_failure;
  par.maxeval = 60;
  par.xtol_abs = 1e-4;
  par.frf.nh = 1;
  par.frf.omega_start = w0;
  par.frf.omega_end = 0.8;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || opt_problem_set (op, "df=1") != CONT_OK
      || opt_problem_add_vars (op, vars) != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK)
    {
      opt_problem_free (op);
      return NULL;
    }
  return op;
}

int
main (void)
{
  opt_problem *op;
  const opt_result *r;
  double x0[1] = { 0.8 }, x1[1] = { 1.8 };
  size_t i, nfail = 0, nmsg = 0;
  const char *first = "";
  int nr;

  /* (a) */
  op = f2_problem (OPT_FAIL_PENALTY, "delta:1.5:2.4", 0.05);
  nr = op ? opt_problem_solve (op, x1) : CONT_EINVAL;
  r = op ? opt_problem_result (op) : NULL;
  for (i = 0; op && i < opt_problem_nhistory (op); i++)
    {
      const opt_record *h = opt_problem_history (op, i);
      if (h->status != CONT_OK)
        {
          nfail++;
          if (first[0] == '\0')
            first = h->message;
          if (strstr (h->message, "bistable") != NULL && isnan (h->objective))
            nmsg++;
        }
    }
  tap_ok (r != NULL && nr == CONT_OK && r->status > 0,
          "penalty mode: run finishes (%s)",
          r ? r->status_text : "no result");
  tap_ok (nfail > 0 && nfail == nmsg && r && r->failed == nfail,
          "%zu failed evaluations recorded with the model's message ('%s')",
          nfail, first);
  tap_ok (r && r->verified && isfinite (r->objective),
          "returned design valid and verified: delta = %.6f, peak %.4f",
          r ? r->x[0] : NAN, r ? r->objective : NAN);
  tap_close (r ? r->x[0] : NAN, 1 + 1 / 0.9, 1e-3, "at the boundary of the "
             "model's domain delta = 1 + 1/gamma");
  opt_problem_free (op);

  /* (b) */
  op = f2_problem (OPT_FAIL_STOP, "delta:0.6:1.6", 0.2);
  nr = op ? opt_problem_solve (op, x0) : CONT_EINVAL;
  r = op ? opt_problem_result (op) : NULL;
  tap_ok (nr == OPT_EEVAL && r && r->status == NLOPT_FORCED_STOP,
          "stop mode: OPT_EEVAL (%d), NLopt's NLOPT_FORCED_STOP (%d)", nr,
          r ? (int) r->status : 0);
  tap_ok (op && strstr (opt_problem_errmsg (op), "forced stop") != NULL,
          "message: '%s'", op ? opt_problem_errmsg (op) : "");
  tap_ok (r && strstr (r->status_text, "forced stop") != NULL
              && strstr (r->status_text, "delta") != NULL,
          "status text says why: '%s'", r ? r->status_text : "");
  tap_ok (r && r->evaluations == 1 && r->failed == 1 && !r->verified
              && isnan (r->objective),
          "one evaluation, failed, nothing verified");
  opt_problem_free (op);

  /* (c) */
  {
    opt_params par = opt_params_default ();
    par.frf.nh = 1;
    par.frf.omega_start = 0.1;
    par.frf.omega_end = 1.3;
    par.maxeval = 10;
    op = opt_problem_alloc (iso_model_lookup ("linear"), &par, NULL);
    if (op && opt_problem_add_vars (op, "xi:0.02:0.2") == CONT_OK
        && opt_problem_set_objective (op, "onset") == CONT_OK)
      nr = opt_problem_solve (op, NULL);
    else
      nr = CONT_OK;
    r = op ? opt_problem_result (op) : NULL;
    tap_ok (nr == OPT_EEVAL && r && r->status < 0
                && r->failed == r->evaluations && r->evaluations > 0,
            "undefined measure: all %zu evaluations failed, status %d (%s)",
            r ? r->evaluations : 0, nr, opt_strerror (nr));
    tap_ok (r && strstr (r->status_text, "no successful evaluation") != NULL
                && strstr (r->status_text, "below 1") != NULL,
            "status text: '%s'", r ? r->status_text : "");
    opt_problem_free (op);
  }

  /* (d) the command line */
  if (access ("cli/isocont", X_OK) == 0)
    {
      int ws = system ("cli/isocont optimise friction2 --preset table3-6 "
                       "--set df=1 --harmonics 1 --range 0.2:0.8 --vars "
                       "delta:0.6:1.6 --x0 0.8 --objective peak --on-failure "
                       "stop --quiet 2> t_opt_fail.err");
      FILE *fp = fopen ("t_opt_fail.err", "r");
      char line[1024] = "";
      if (fp)
        {
          if (fgets (line, sizeof line, fp) == NULL)
            line[0] = '\0';
          fclose (fp);
        }
      remove ("t_opt_fail.err");
      tap_ok (ws != -1 && WIFEXITED (ws) && WEXITSTATUS (ws) == 2,
              "isocont optimise exits with status 2");
      tap_ok (strstr (line, "forced stop") != NULL, "and says why: %s", line);
      ws = system ("cli/isocont optimise friction2 --preset table3-6 "
                   "--set df=1 --harmonics 1 --range 0.25:0.7 --vars Fs:1:40 "
                   "--objective peak --constraint 'phase@0.3>=-5' "
                   "--algorithm LN_COBYLA --json t_opt_fail.json --history "
                   "t_opt_fail.csv --quiet");
      {
        json_error_t je;
        json_t *root = json_load_file ("t_opt_fail.json", 0, &je), *c;
        FILE *hp = fopen ("t_opt_fail.csv", "r");
        size_t rows = 0;
        int ch;
        tap_ok (ws != -1 && WIFEXITED (ws) && WEXITSTATUS (ws) == 0,
                "successful CLI run exits 0");
        c = root ? json_object_get (root, "constraints") : NULL;
        tap_ok (root && json_is_number (json_object_get (json_object_get (root, "design"), "Fs"))
                    && json_is_number (json_object_get (root, "objective"))
                    && json_is_array (c) && json_array_size (c) == 1
                    && json_is_string (json_object_get (json_array_get (c, 0), "spec"))
                    && json_is_number (json_object_get (json_array_get (c, 0), "value"))
                    && json_is_true (json_object_get (json_array_get (c, 0), "satisfied"))
                    && json_is_integer (json_object_get (root, "evaluations"))
                    && json_is_string (json_object_get (root, "status"))
                    && json_is_number (json_object_get (root, "time_s")),
                "JSON has design, objective, constraints[spec,value,"
                "satisfied], evaluations, status, time_s");
        if (hp)
          {
            while ((ch = fgetc (hp)) != EOF)
              if (ch == '\n')
                rows++;
            fclose (hp);
          }
        tap_ok (root && rows == 1 + (size_t) json_integer_value (
                                    json_object_get (root, "evaluations")),
                "history CSV: header + one row per evaluation (%zu rows)",
                rows);
        json_decref (root);
        remove ("t_opt_fail.json");
        remove ("t_opt_fail.csv");
      }
    }
  else
    {
      tap_skip ("isocont optimise exit status", "cli/isocont not built");
      tap_skip ("isocont optimise message", "cli/isocont not built");
      tap_skip ("isocont optimise exit 0", "cli/isocont not built");
      tap_skip ("isocont optimise JSON", "cli/isocont not built");
      tap_skip ("isocont optimise history", "cli/isocont not built");
    }
  return tap_done ();
}
