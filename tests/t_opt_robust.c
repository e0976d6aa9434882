/* tests/t_opt_robust.c -- robust-peak over
 * Zhat in {0.02, 0.035, 0.045} (friction2, Table 3-6, H = 1 describing
 * functions, Fs in [1, 40] N) returns an Fs between the single-level
 * optima.  The thesis (doc/methods.md): the optimal slip force moves with the
 * excitation (smaller Fs is better at lower excitation).  Independent
 * reference: plain traces at the robust optimum give the three peaks whose
 * maximum is the reported objective. */
#include <math.h>
#include <stdio.h>
#include "opt.h"
#include "iso_frf.h"
#include "tap.h"

static const double levels[3] = { 0.02, 0.035, 0.045 };

static double
peak_at (double Fs, double zhat)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("friction2"));
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  double pk = NAN;
  fp.nh = 1;
  fp.omega_start = 0.25;
  fp.omega_end = 0.7;
  fp.stability = ISO_FRF_STAB_NONE;
  if (m && iso_model_preset (m, "table3-6") == CONT_OK
      && iso_model_set (m, "df", 1) == CONT_OK
      && iso_model_set (m, "Fs", Fs) == CONT_OK
      && iso_model_set (m, "Zhat", zhat) == CONT_OK
      && iso_model_build (m) == CONT_OK
      && iso_frf_run (m, &fp, NULL, NULL, &r) == CONT_OK && r->has_peak)
    pk = r->peak.A1;
  iso_frf_result_free (r);
  iso_model_free (m);
  return pk;
}

/* Optimum Fs for objective obj; zhat > 0 sets the nominal level. */
static double
optimum (const char *obj, double zhat, int robust, double *fbest)
{
  opt_params par = opt_params_default ();
  opt_problem *op;
  const opt_result *r;
  double x = NAN;
  char buf[64];
  par.algorithm = NLOPT_LN_BOBYQA;
  par.xtol_abs = 1e-5;
  par.frf.nh = 1;
  par.frf.omega_start = 0.25;
  par.frf.omega_end = 0.7;
  op = opt_problem_alloc (iso_model_lookup ("friction2"), &par, NULL);
  snprintf (buf, sizeof buf, "Zhat=%.17g", zhat);
  if (op == NULL || opt_problem_preset (op, "table3-6") != CONT_OK
      || opt_problem_set (op, "df=1") != CONT_OK
      || (zhat > 0 && opt_problem_set (op, buf) != CONT_OK)
      || opt_problem_add_vars (op, "Fs:1:40") != CONT_OK
      || opt_problem_set_objective (op, obj) != CONT_OK
      || (robust && opt_problem_set_levels (op, 3, levels) != CONT_OK))
    {
      tap_diag ("setup: %s", op ? opt_problem_errmsg (op) : "alloc");
      opt_problem_free (op);
      return NAN;
    }
  opt_problem_solve (op, NULL);
  r = opt_problem_result (op);
  if (robust)
    snprintf (buf, sizeof buf, "%s over the three levels", obj);
  else
    snprintf (buf, sizeof buf, "%s at Zhat = %g", obj, zhat);
  if (tap_ok (r && r->status > 0 && r->verified, "%s: %s, %zu evaluations, "
              "%.2f s", buf, r ? r->status_text : "none",
              r ? r->evaluations : 0, r ? r->time_s : 0.0))
    {
      x = r->x[0];
      *fbest = r->objective;
    }
  opt_problem_free (op);
  return x;
}

int
main (void)
{
  double fs[3], f[3], frob, xr, pk[3], mx;
  int i;
  for (i = 0; i < 3; i++)
    {
      fs[i] = optimum ("peak", levels[i], 0, &f[i]);
      tap_diag ("Zhat = %g: optimum Fs = %.5f N, peak %.6f", levels[i], fs[i],
                f[i]);
    }
  tap_ok (fs[0] < fs[1] && fs[1] < fs[2], "single-level optimum Fs grows "
          "with the excitation (%.3f < %.3f < %.3f N)", fs[0], fs[1], fs[2]);
  xr = optimum ("robust-peak", 0, 1, &frob);
  tap_diag ("robust: Fs = %.5f N, max peak %.6f", xr, frob);
  tap_ok (xr > fs[0] + 1e-3 && xr < fs[2] - 1e-3, "robust optimum Fs = %.4f "
          "lies between the single-level optima %.4f and %.4f N", xr, fs[0],
          fs[2]);
  mx = -1;
  for (i = 0; i < 3; i++)
    {
      pk[i] = peak_at (xr, levels[i]);
      mx = fmax (mx, pk[i]);
      tap_ok (pk[i] >= f[i] - 1e-7, "at the robust Fs the Zhat = %g peak "
              "%.6f is no better than its own optimum %.6f", levels[i], pk[i],
              f[i]);
    }
  tap_close (frob, mx, 1e-6, "robust objective = max of the three "
             "independently traced peaks");
  return tap_done ();
}
