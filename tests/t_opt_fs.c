/* tests/t_opt_fs.c -- friction2 at thesis
 * Table 3-6, Z/a = 0.045, minimise peak T_a over Fs in [1, 40] N alone.
 * Target (thesis, doc/methods.md): Fs = 10 +- 1 N, T_a,max ~ 3.64-3.67, at H = 1
 * and H = 7, found by a local (LN_BOBYQA) and a global (GN_DIRECT_L)
 * algorithm.  Independent references: the thesis numbers, and plain FRF
 * traces (iso_frf_run on freshly built models, no optimiser) at Fs* and
 * Fs* +- 0.5 N, which must confirm the reported peak and that Fs* is a
 * local minimum.
 * H = 1 uses the closed-form describing functions (df=1); H = 7 the
 * hysteretic AFT with 128 samples (kink-corrected DFT: 3.6369777 vs
 * 3.6369774 with 1024 samples at Fs = 9.62 N). */
#include <math.h>
#include <stdio.h>
#include "opt.h"
#include "iso_frf.h"
#include "tap.h"

/* peak T_a of friction2 Table 3-6 at slip force Fs by a plain trace */
static double
peak_at (double Fs, size_t H, double *wpk)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("friction2"));
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  double pk = NAN;
  fp.nh = H;
  fp.nt = (H == 1) ? 0 : 128;
  fp.omega_start = 0.25;
  fp.omega_end = 0.7;
  fp.stability = ISO_FRF_STAB_NONE;
  if (m && iso_model_preset (m, "table3-6") == CONT_OK
      && (H > 1 || iso_model_set (m, "df", 1) == CONT_OK)
      && iso_model_set (m, "Fs", Fs) == CONT_OK
      && iso_model_build (m) == CONT_OK
      && iso_frf_run (m, &fp, NULL, NULL, &r) == CONT_OK && r->has_peak)
    {
      pk = r->peak.A1;
      if (wpk)
        *wpk = r->peak.omega;
    }
  iso_frf_result_free (r);
  iso_model_free (m);
  return pk;
}

static void
run_case (size_t H, nlopt_algorithm alg, int maxeval)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  const opt_result *r;
  const char *an = nlopt_algorithm_to_string (alg);
  double w = NAN, pk;
  par.algorithm = alg;
  par.maxeval = maxeval;
  par.xtol_abs = 1e-4;
  par.frf.nh = H;
  par.frf.nt = (H == 1) ? 0 : 128;
  par.frf.omega_start = 0.25;
  par.frf.omega_end = 0.7;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || (H == 1 && opt_problem_set (op, "df=1") != CONT_OK)
      || opt_problem_add_vars (op, "Fs:1:40") != CONT_OK
      || opt_problem_set_objective (op, "peak") != CONT_OK)
    {
      tap_ok (0, "H = %zu %s: set up (%s)", H, an,
              op ? opt_problem_errmsg (op) : "alloc");
      opt_problem_free (op);
      return;
    }
  opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  if (!tap_ok (r != NULL && r->status > 0 && r->verified,
               "H = %zu %s: %s, %zu evaluations (%zu traces, %zu direct), "
               "%.2f s", H, an, r ? r->status_text : "no result",
               r ? r->evaluations : 0, r ? r->traces : 0, r ? r->direct : 0,
               r ? r->time_s : 0.0))
    {
      opt_problem_free (op);
      return;
    }
  tap_close (r->x[0], 10.0, 1.0, "H = %zu %s: optimum Fs = %.4f N (thesis "
             "10 +- 1)", H, an, r->x[0]);
  tap_ok (r->objective >= 3.63 && r->objective <= 3.68,
          "H = %zu %s: T_a,max = %.6f in 3.64-3.67 (+-0.01)", H, an,
          r->objective);
  pk = peak_at (r->x[0], H, &w);
  tap_close (r->objective, pk, 1e-6 * pk, "H = %zu %s: independent trace at "
             "Fs* gives the same peak (%.8f at Omega %.4f)", H, an, pk, w);
  tap_close (w, 0.405, 0.01, "H = %zu %s: peak at Omega ~ 0.405", H, an);
  tap_ok (peak_at (r->x[0] - 0.5, H, NULL) > r->objective
              && peak_at (r->x[0] + 0.5, H, NULL) > r->objective,
          "H = %zu %s: Fs* +- 0.5 N have higher peaks (local minimum)", H,
          an);
  opt_problem_free (op);
}

int
main (void)
{
  run_case (1, NLOPT_LN_BOBYQA, 0);
  run_case (1, NLOPT_GN_DIRECT_L, 100);
  run_case (7, NLOPT_LN_BOBYQA, 0);
  run_case (7, NLOPT_GN_DIRECT_L, 40);
  return tap_done ();
}
