/* tests/t_frf_linear.c -- the FRF driver on the linear isolator against
 * the closed form of doc/models.md, Conventions, the
 * base-excited Duffing with beta = 0 (same closed form), the exact peak,
 * and early stops that keep their points. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_frf.h"
#include "tap.h"

/* doc/models.md, Conventions: T_a and phase (deg) of x relative to z. */
static double
Ta (double xi, double W)
{
  double d = 2 * xi * W;
  return sqrt (1 + d * d) / sqrt ((1 - W * W) * (1 - W * W) + d * d);
}

static double
phase (double xi, double W)
{
  double d = 2 * xi * W;
  return (atan2 (d, 1.0) - atan2 (d, 1 - W * W)) * 180.0 / M_PI;
}

static int
stop_after_10 (size_t npoints, double omega, double A1, void *data)
{
  (void) omega;
  (void) A1;
  (void) data;
  return npoints >= 10;
}

/* Traces model 'name' with the given settings over [0.05, 5] and checks
 * every point against the closed form. */
static void
check_closed_form (const char *name, const char *const set[], size_t nset,
                   double xi, size_t nh)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  size_t i, nstable = 0;
  double eA = 0, eP = 0, eX = 0, Wp, Tp;
  int st;
  for (i = 0; i < nset; i++)
    iso_model_set_str (m, set[i]);
  tap_ok (iso_model_build (m) == CONT_OK, "%s: build", name);
  par.nh = nh;
  par.omega_start = 0.05;
  par.omega_end = 5.0;
  st = iso_frf_run (m, &par, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r != NULL, "%s H=%zu: trace over [0.05, 5] (%s)",
          name, nh, r ? r->message : "no result");
  if (r == NULL)
    {
      iso_model_free (m);
      return;
    }
  for (i = 0; i < r->npoints; i++)
    {
      double T = Ta (xi, r->omega[i]);
      double e = fabs (r->A1[i] - T) / (1 + T);
      double ep = fabs (r->phase_deg[i] - phase (xi, r->omega[i]));
      double ex = fabs (r->xmax[i] - T) / T;
      if (e > eA)
        eA = e;
      if (ep > eP)
        eP = ep;
      if (ex > eX)
        eX = ex;
      nstable += r->stable[i] == 1;
    }
  tap_ok (r->npoints > 20 && r->omega[0] == 0.05
              && r->omega[r->npoints - 1] > 4.5,
          "%s: %zu points span the range (last Omega %g)", name, r->npoints,
          r->omega[r->npoints - 1]);
  tap_close (eA, 0, 1e-10, "%s H=%zu: T_a equals the closed form at every point",
             name, nh);
  tap_close (eP, 0, 1e-10, "%s H=%zu: phase equals the closed form (deg)", name,
             nh);
  tap_close (eX, 0, 1e-5, "%s: xmax = T_a for a harmonic response", name);
  tap_ok (nstable == r->npoints, "%s: every point stable (%zu of %zu)", name,
          nstable, r->npoints);
  tap_ok (r->nfolds == 0 && r->nbif == 0 && r->nunstable == 0,
          "%s: no folds, bifurcations or unstable ranges", name);
  /* exact peak: Omega_p^2 = (sqrt(1 + 8 xi^2) - 1) / (4 xi^2) */
  Wp = sqrt ((sqrt (1 + 8 * xi * xi) - 1) / (4 * xi * xi));
  Tp = Ta (xi, Wp);
  tap_ok (r->has_peak && r->peak_exact && r->nmaxima == 1,
          "%s: one located maximum", name);
  tap_close (r->peak.omega, Wp, 1e-8, "%s: peak Omega = closed form", name);
  tap_close (r->peak.A1, Tp, 1e-10 * (1 + Tp), "%s: peak T_a = closed form",
             name);
  iso_frf_result_free (r);
  iso_model_free (m);
}

int
main (void)
{
  static const char *const lin[] = { "xi=0.0375", "Zhat=0.137" };
  static const char *const base[] = { "zeta=0.0375", "beta=0", "Zhat=0.137" };
  iso_model *m;
  iso_frf_params par;
  iso_frf_result *r = NULL;
  iso_frf *f;
  int st;

  check_closed_form ("linear", lin, 2, 0.0375, 1);
  check_closed_form ("linear", lin, 2, 0.0375, 5);
  check_closed_form ("duffing-base", base, 3, 0.0375, 3);

  /* early stops keep their points and say why */
  m = iso_model_alloc (iso_model_lookup ("linear"));
  iso_model_build (m);
  par = iso_frf_params_default ();
  par.nh = 1;
  par.omega_start = 0.05;
  par.omega_end = 5.0;
  f = iso_frf_alloc (m, &par, &st);
  st = iso_frf_trace (f, NULL, NULL, stop_after_10, NULL, &r);
  tap_ok (st == CONT_ESTOPPED && r != NULL && r->npoints == 10
              && r->status == CONT_ESTOPPED && r->message[0] != '\0',
          "progress callback stops the trace, 10 points kept (%s)",
          r ? r->message : "");
  iso_frf_result_free (r);
  iso_frf_free (f);
  par.cont.max_points = 6;
  f = iso_frf_alloc (m, &par, &st);
  st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  tap_ok (st == CONT_EMAXITER && r != NULL && r->npoints >= 6
              && strstr (r->message, "budget") != NULL,
          "point budget: CONT_EMAXITER with %zu points kept (%s)",
          r ? r->npoints : 0, r ? r->message : "");
  tap_ok (r != NULL && strcmp (iso_frf_errmsg (f), r->message) == 0,
          "the object keeps the message of its failed trace (%s)",
          iso_frf_errmsg (f));
  iso_frf_result_free (r);
  /* a reused object gives the same curve for another parameter vector */
  {
    double p[3] = { 0, 0.2, 0.1 };
    iso_frf_free (f);
    par.cont.max_points = 2000;
    f = iso_frf_alloc (m, &par, &st);
    st = iso_frf_trace (f, p, NULL, NULL, NULL, &r);
    tap_ok (st == CONT_OK && r->has_peak, "trace with an explicit p (xi = 0.2)");
    tap_close (r->peak.A1, Ta (0.2, sqrt ((sqrt (1 + 8 * 0.04) - 1) / 0.16)),
               1e-9, "xi = 0.2 peak from the explicit p");
    iso_frf_result_free (r);
  }
  iso_frf_free (f);
  /* iso_frf_params_scale: the steps in units of xref, lambda weighted by
   * xref / wref; the same peak (located exactly) with other scales */
  {
    iso_frf_params q = iso_frf_params_default (), q0 = q;
    double pk0 = NAN;
    tap_ok (iso_frf_params_scale (&q, 0.0, 1.0, 1.0) == CONT_EINVAL
                && iso_frf_params_scale (&q, 1.0, NAN, 1.0) == CONT_EINVAL
                && iso_frf_params_scale (NULL, 1.0, 1.0, 1.0) == CONT_EINVAL
                && memcmp (&q, &q0, sizeof q) == 0,
            "iso_frf_params_scale: non-positive or non-finite scales -> "
            "CONT_EINVAL, par unchanged");
    tap_ok (iso_frf_params_scale (&q, 0.5, 2.0, 0.25) == CONT_OK
                && q.cont.ds == 0.5 * q0.cont.ds
                && q.cont.ds_max == 0.5 * q0.cont.ds_max
                && q.cont.eps_event == 0.5 * q0.cont.eps_event
                && q.cont.lambda_scale == 0.25
                && fabs (q.cont.epsabs_r - 2.5e-11) < 1e-25
                && fabs (q.cont.epsrel_x - 5e-11) < 1e-25,
            "iso_frf_params_scale: steps times xref, lambda_scale = xref / "
            "wref, tolerances 1e-10 fref and 1e-10 xref");
    q0.nh = q.nh = 1;
    q0.omega_start = q.omega_start = 0.05;
    q0.omega_end = q.omega_end = 5.0;
    f = iso_frf_alloc (m, &q0, &st);
    st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
    if (st == CONT_OK && r->has_peak)
      pk0 = r->peak.A1;
    iso_frf_result_free (r);
    iso_frf_free (f);
    f = iso_frf_alloc (m, &q, &st);
    st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
    tap_ok (st == CONT_OK && r->has_peak && fabs (r->peak.A1 - pk0) < 1e-9 * pk0,
            "scaled trace: the same peak T_a %.10g (unscaled %.10g)",
            st == CONT_OK && r->has_peak ? r->peak.A1 : NAN, pk0);
    iso_frf_result_free (r);
    iso_frf_free (f);
  }
  iso_model_free (m);
  return tap_done ();
}
