/* tests/t_opt_three.c -- Fs, delta and gamma
 * of friction2 together (Table 3-6 otherwise, Z/a = 0.045, H = 1
 * describing functions), minimise peak T_a with the bistability
 * constraint 1 + gamma (1 - delta) >= 0 (not-bistable) and a positive
 * slipping stiffness 1 - kappa + gamma (1 - delta) >= 0.01 (doc/models.md; the
 * model only warns about a negative one).  A second run by GN_ISRES with
 * only not-bistable visits bistable designs (the model rejects them: failed,
 * penalised evaluations) and must not return one either.  The returned design must be
 * neither bistable nor infeasible, and its FRF recomputed independently
 * (fresh model from the design's settings, plain iso_frf_run) must
 * reproduce the reported objective to 1e-6. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "opt.h"
#include "iso_frf.h"
#include "tap.h"

#define KAPPA 0.1

int
main (void)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  const opt_result *r;
  size_t i, nbist = 0, nbad = 0;
  par.algorithm = NLOPT_LN_COBYLA;
  par.multistart = 2;
  par.seed = 7;
  par.maxeval = 120;
  par.xtol_abs = 1e-6;
  par.frf.nh = 1;
  par.frf.omega_start = 0.1;
  par.frf.omega_end = 0.8;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || opt_problem_set (op, "df=1") != CONT_OK
      || opt_problem_add_vars (op, "Fs:2:30,delta:1.5:2.2,gamma:0.5:1.2")
             != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK
      || opt_problem_add_constraint (op, "not-bistable") != CONT_OK
      || opt_problem_add_constraint (op, "1-kappa+gamma*(1-delta)>=0.01")
             != CONT_OK)
    {
      tap_ok (0, "set up: %s", op ? opt_problem_errmsg (op) : "alloc");
      opt_problem_free (op);
      return tap_done ();
    }
  opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  if (!tap_ok (r && r->status > 0 && r->verified, "COBYLA x2 starts: %s, "
               "%zu evaluations (%zu traces, %zu direct, %zu failed), %.2f s",
               r ? r->status_text : "none", r ? r->evaluations : 0,
               r ? r->traces : 0, r ? r->direct : 0, r ? r->failed : 0,
               r ? r->time_s : 0.0))
    {
      opt_problem_free (op);
      return tap_done ();
    }
  {
    double Fs = r->x[0], de = r->x[1], ga = r->x[2];
    double k0 = 1 + ga * (1 - de), ks = 1 - KAPPA + ga * (1 - de);
    tap_diag ("optimum Fs = %.6f N, delta = %.6f, gamma = %.6f, peak %.8f",
              Fs, de, ga, r->objective);
    tap_ok (k0 >= 0, "returned design not bistable (1 + gamma (1 - delta) "
            "= %.3g)", k0);
    tap_ok (ks >= 0.01 - 1e-6, "slipping stiffness >= 0.01 (%.6g)", ks);
    tap_ok (r->satisfied[0] && r->satisfied[1], "both constraints reported "
            "satisfied");
    tap_ok (Fs >= 2 && Fs <= 30 && de >= 1.5 && de <= 2.2 && ga >= 0.5
                && ga <= 1.2, "design within the bounds");
    tap_ok (r->objective < 3.6728, "better than the Fs-only optimum (%.6f)",
            r->objective);
    /* independent recomputation */
    {
      iso_model *m = iso_model_alloc (iso_model_lookup ("friction2"));
      iso_frf_params fp = iso_frf_params_default ();
      iso_frf_result *fr = NULL;
      int st = CONT_EINVAL;
      fp.nh = 1;
      fp.omega_start = 0.1;
      fp.omega_end = 0.8;
      if (m && iso_model_preset (m, "table3-6") == CONT_OK
          && iso_model_set (m, "df", 1) == CONT_OK
          && iso_model_set (m, "Fs", Fs) == CONT_OK
          && iso_model_set (m, "delta", de) == CONT_OK
          && iso_model_set (m, "gamma", ga) == CONT_OK
          && (st = iso_model_build (m)) == CONT_OK)
        st = iso_frf_run (m, &fp, NULL, NULL, &fr);
      tap_ok (st == CONT_OK && fr && fr->has_peak, "fresh model builds and "
              "traces (%s)", m ? iso_model_errmsg (m) : "");
      tap_ok (m && iso_model_warning (m)[0] == '\0', "no model warning at "
              "the optimum ('%s')", m ? iso_model_warning (m) : "");
      if (fr && fr->has_peak)
        {
          tap_close (fr->peak.A1, r->objective, 1e-6, "independent FRF "
                     "peak %.10f = reported objective", fr->peak.A1);
          tap_ok (fr->peak.stable == 1 && fr->nfolds == 0, "optimum peak "
                  "stable, no folds");
        }
      iso_frf_result_free (fr);
      iso_model_free (m);
    }
  }
  /* every evaluated design: the reported bistability value is exact, and
   * a bistable design is never counted as feasible */
  for (i = 0; i < opt_problem_nhistory (op); i++)
    {
      const opt_record *h = opt_problem_history (op, i);
      double k0 = 1 + h->x[2] * (1 - h->x[1]);
      if (fabs (h->c[0] - (-k0)) > 1e-12)
        nbad++;
      if (k0 < 0)
        nbist++;
    }
  tap_ok (nbad == 0, "bistability constraint values exact in all %zu "
          "records (%zu bistable designs visited)",
          opt_problem_nhistory (op), nbist);
  opt_problem_free (op);

  /* global, stochastic: visits bistable designs */
  par.algorithm = NLOPT_GN_ISRES;
  par.multistart = 1;
  par.maxeval = 100;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || opt_problem_set (op, "df=1") != CONT_OK
      || opt_problem_add_vars (op, "Fs:2:30,delta:1.5:2.2,gamma:0.5:1.2")
             != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK
      || opt_problem_add_constraint (op, "not-bistable") != CONT_OK)
    {
      tap_ok (0, "ISRES set up");
      opt_problem_free (op);
      return tap_done ();
    }
  opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  nbist = 0;
  for (i = 0; i < opt_problem_nhistory (op); i++)
    {
      const opt_record *h = opt_problem_history (op, i);
      if (1 + h->x[2] * (1 - h->x[1]) < 0)
        {
          nbist++;
          if (h->status == CONT_OK || strstr (h->message, "bistable") == NULL)
            nbad++;
        }
    }
  tap_ok (r && r->status > 0 && r->verified, "ISRES: %s, %zu evaluations "
          "(%zu failed), %.2f s", r ? r->status_text : "none",
          r ? r->evaluations : 0, r ? r->failed : 0, r ? r->time_s : 0.0);
  tap_ok (nbist > 0 && nbad == 0, "ISRES visited %zu bistable designs, all "
          "recorded as failed with the model's reason", nbist);
  if (r)
    tap_ok (1 + r->x[2] * (1 - r->x[1]) >= 0 && r->satisfied[0],
            "ISRES returns a non-bistable design (Fs %.3f, delta %.4f, gamma "
            "%.4f, peak %.5f)", r->x[0], r->x[1], r->x[2], r->objective);
  opt_problem_free (op);
  return tap_done ();
}
