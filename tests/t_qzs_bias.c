/* tests/t_qzs_bias.c -- load deviation (w_hat != 1: bias and even
 * harmonics) and geometrically nonlinear damping (xi_h)
 * of the qzs model: static deflection, harmonic content, Hill vs
 * monodromy, and stability vs time integration (a stable HB orbit
 * attracts a perturbed start, an unstable one repels it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "tap.h"

#define NH 6

static iso_model *
make (const char *const sets[], size_t nsets)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
  size_t i;
  if (!m)
    return NULL;
  if (iso_model_preset (m, "table3-1") != CONT_OK)
    return m;
  for (i = 0; i < nsets; i++)
    if (iso_model_set_str (m, sets[i]) != CONT_OK)
      return m;
  iso_model_build (m);
  return m;
}

/* Static deflection: u + gamma (1 - delta/sqrt(u^2+1)) u + p_w = 0 by
 * bisection (independent of the model code). */
static double
static_deflection (double delta, double gamma, double what)
{
  double pw = (what - 1) * sqrt (delta * delta - 1), lo = -5, hi = 5;
  int i;
  for (i = 0; i < 200; i++)
    {
      double u = 0.5 * (lo + hi);
      double f = u + gamma * (1 - delta / sqrt (u * u + 1)) * u + pw;
      if (f > 0)
        hi = u;
      else
        lo = u;
    }
  return 0.5 * (lo + hi);
}

static size_t
pick (const iso_frf_result *r, double w, int stable, double amin, double amax)
{
  size_t i, best = (size_t) -1;
  double d = HUGE_VAL;
  for (i = 0; i < r->npoints; i++)
    if (r->stable[i] == stable && r->A1[i] >= amin && r->A1[i] <= amax
        && fabs (r->omega[i] - w) < d)
      {
        d = fabs (r->omega[i] - w);
        best = i;
      }
  return best;
}

/* At the HB point X (solved at p): Hill vs monodromy, then time
 * integration from the HB state perturbed by 'pert' (relative): a stable
 * orbit must be recovered to 1e-5, an unstable one must be left. */
static void
check_point (const char *name, const iso_model *m, iso_frf *f, double X[],
             const double p[], int want_stable)
{
  hb_model *hm = iso_frf_hb_model (f);
  const hb_plan *hp = iso_frf_plan (f);
  size_t n = iso_frf_n (f), i;
  flq_workspace *w;
  flq_result h, mo;
  double *Xt = malloc (n * sizeof *Xt), y[2], q, dq, err, scale, hre[2];
  iso_output oh, ot;
  int st, stab, sh, sm;

  st = iso_frf_solve (f, p, X);
  iso_frf_point (f, X, p, &oh, &stab);
  tap_ok (st == CONT_OK && stab == want_stable,
          "%s: HB solution at Omega = %g, T_a = %.6f, %s", name, p[0], oh.A1,
          stab == 1 ? "stable" : "unstable");
  w = flq_workspace_alloc (1, hb_plan_nh (hp), &st);
  sh = flq_hill_model (w, hm, X, p, FLQ_IMAG, 1e-9, &h);
  hre[0] = sh == CONT_OK ? h.re[0] : NAN;
  hre[1] = sh == CONT_OK ? h.re[1] : NAN;
  sm = flq_monodromy (w, hm, X, p, 1e-12, 1e-9, &mo);
  err = sm == CONT_OK ? fabs (hre[0] - mo.re[0]) + fabs (hre[1] - mo.re[1])
                      : NAN;
  tap_ok (sh == CONT_OK && sm == CONT_OK && err < 1e-5,
          "%s: Hill Re(lambda) %.9f, %.9f = monodromy %.9f, %.9f (|d| %.2g)",
          name, hre[0], hre[1], sm == CONT_OK ? mo.re[0] : NAN,
          sm == CONT_OK ? mo.re[1] : NAN, err);
  flq_workspace_free (w);

  hb_eval (hp, X, 0.0, &q, &dq);
  scale = 0.0;
  for (i = 0; i < n; i++)
    if (fabs (X[i]) > scale)
      scale = fabs (X[i]);
  y[0] = q + 1e-3 * scale;
  y[1] = p[0] * dq;
  st = iso_model_integrate (m, p, hp, y, Xt);
  iso_model_output (m, hp, Xt, p, &ot);
  err = 0.0;
  for (i = 0; i < n; i++)
    if (fabs (X[i] - Xt[i]) > err)
      err = fabs (X[i] - Xt[i]);
  if (want_stable)
    tap_ok (st == CONT_OK && err <= 1e-5 * scale,
            "%s: perturbed time integration returns to the HB orbit "
            "(T_a %.9f vs %.9f, max coefficient error %.2g, scale %.3g)",
            name, ot.A1, oh.A1, err, scale);
  else
    tap_ok (st == CONT_OK && err > 1e-2 * scale,
            "%s: perturbed time integration leaves the unstable HB orbit "
            "(ends at T_a %.6f, HB %.6f)",
            name, ot.A1, oh.A1);
  free (Xt);
}

int
main (void)
{

  /* ---- load deviation -------------------------------------------------- */
  {
    const char *sets[] = { "w_hat=1.2", "Zhat=0.03" };
    iso_model *m = make (sets, 2);
    iso_frf_params par = iso_frf_params_default ();
    iso_frf *f;
    iso_frf_result *r = NULL;
    const hb_plan *hp;
    double *X0, *X, p[7], u0 = static_deflection (2, 1, 1.2), a1, b1, a2, b2;
    size_t n, k;
    int st;
    tap_ok (m && iso_model_system (m) && iso_model_flags (m) == HB_ALL
                && strstr (iso_model_flags_reason (m), "all harmonics")
                && iso_model_warning (m)[0] == '\0',
            "w_hat != 1 builds and asks for all harmonics, no warning "
            "(\"%s\")", m ? iso_model_flags_reason (m) : "");
    par.nh = NH;
    par.flags = HB_ALL;
    par.omega_start = 0.2;
    par.omega_end = 2.0;
    par.store_coeffs = 1;
    f = iso_frf_alloc (m, &par, &st);
    hp = iso_frf_plan (f);
    n = iso_frf_n (f);
    X0 = calloc (n, sizeof *X0);
    X = calloc (n, sizeof *X);
    memcpy (p, iso_model_p (m), sizeof p);

    /* static deflection at Omega -> 0 */
    X[0] = u0 * 0.9;
    p[0] = 1e-3;
    st = iso_frf_solve (f, p, X);
    tap_close (X[0], u0, 1e-6,
               "Omega -> 0: mean = static deflection %.8f of u + g(u) = "
               "-(w_hat - 1) sqrt(delta^2 - 1)",
               u0);

    /* the FRF from the static deflection */
    X0[0] = u0;
    st = iso_frf_trace (f, NULL, X0, NULL, NULL, &r);
    tap_ok (st == CONT_OK && r->nfolds == 2 && r->nunstable == 1,
            "FRF traced (H = %d, all harmonics): %zu folds, unstable "
            "interval [%.4f, %.4f]",
            NH, r->nfolds, r->nunstable ? r->unstable[0] : NAN,
            r->nunstable ? r->unstable[1] : NAN);
    tap_ok (r->has_peak && r->peak.omega < 0.95,
            "asymmetric spring softens: peak at Omega = %.4f below the "
            "linearised natural frequency %.4f",
            r->peak.omega,
            sqrt (1 + 1 * (1 - 2 / pow (u0 * u0 + 1, 1.5))));

    /* harmonic content on the resonant branch at Omega = 0.9 */
    k = pick (r, 0.9, 1, 5.0, 1e9);
    memcpy (X, r->X + k * n, n * sizeof *X);
    p[0] = 0.9;
    st = iso_frf_solve (f, p, X);
    a1 = X[hb_plan_index (hp, 1, HB_COS, 0)];
    b1 = X[hb_plan_index (hp, 1, HB_SIN, 0)];
    a2 = X[hb_plan_index (hp, 2, HB_COS, 0)];
    b2 = X[hb_plan_index (hp, 2, HB_SIN, 0)];
    tap_ok (st == CONT_OK && fabs (X[0] - u0) > 1e-3,
            "bias: mean %.6f differs from the static deflection %.6f", X[0],
            u0);
    tap_ok (hypot (a2, b2) > 1e-2 * hypot (a1, b1),
            "even harmonics: |U2| = %.4g vs |U1| = %.4g", hypot (a2, b2),
            hypot (a1, b1));
    check_point ("w_hat = 1.2, upper branch", m, f, X, p, 1);
    k = pick (r, 0.9, 0, 0.0, 1e9);
    memcpy (X, r->X + k * n, n * sizeof *X);
    check_point ("w_hat = 1.2, middle branch", m, f, X, p, 0);
    k = pick (r, 0.9, 1, 0.0, 5.0);
    memcpy (X, r->X + k * n, n * sizeof *X);
    check_point ("w_hat = 1.2, lower branch", m, f, X, p, 1);
    iso_frf_result_free (r);
    iso_frf_free (f);

    /* w_hat = 1 on the same plan: no mean, no even harmonics */
    {
      const char *s1[] = { "w_hat=1", "Zhat=0.03" };
      iso_model *m1 = make (s1, 2);
      iso_frf *f1 = iso_frf_alloc (m1, &par, &st);
      double e = 0.0;
      hp = iso_frf_plan (f1);
      memset (X, 0, n * sizeof *X);
      X[hb_plan_index (hp, 1, HB_SIN, 0)] = 0.01;
      p[0] = 0.9;
      p[5] = 1.0;
      st = iso_frf_solve (f1, p, X);
      for (k = 1; k <= NH; k += 2)
        {
          size_t kk = k + 1 <= NH ? k + 1 : 0;
          if (kk)
            e = fmax (e, fmax (fabs (X[hb_plan_index (hp, kk, HB_COS, 0)]),
                               fabs (X[hb_plan_index (hp, kk, HB_SIN, 0)])));
        }
      tap_ok (st == CONT_OK && fabs (X[0]) < 1e-12 && e < 1e-12,
              "w_hat = 1: mean %.2g and even harmonics %.2g vanish", X[0], e);
      iso_frf_free (f1);
      iso_model_free (m1);
    }
    free (X0);
    free (X);
    iso_model_free (m);
  }

  /* ---- geometric damping ------------------------------------------------- */
  {
    const char *s0[] = { "Zhat=0.05" };
    const char *s1[] = { "Zhat=0.05", "xi_h=0.05" };
    iso_model *m0 = make (s0, 1), *m1 = make (s1, 2);
    iso_frf_params par = iso_frf_params_default ();
    iso_frf_result *r0 = NULL, *r1 = NULL;
    iso_frf *f;
    double *X, p[7];
    size_t n, k;
    int st;
    par.nh = NH + 1;
    par.omega_start = 0.01;
    par.omega_end = 2.0;
    par.store_coeffs = 1;
    iso_frf_run (m0, &par, NULL, NULL, &r0);
    st = iso_frf_run (m1, &par, NULL, NULL, &r1);
    tap_ok (st == CONT_OK && r0->has_peak && r1->has_peak
                && r1->peak.A1 < 0.6 * r0->peak.A1,
            "xi_h = 0.05 lowers the Zhat = 0.05 peak: T_a %.3f -> %.3f",
            r0->peak.A1, r1->peak.A1);
    f = iso_frf_alloc (m1, &par, &st);
    n = iso_frf_n (f);
    X = malloc (n * sizeof *X);
    memcpy (p, iso_model_p (m1), sizeof p);
    p[0] = 0.45;
    k = pick (r1, 0.45, 1, 5.0, 1e9);
    memcpy (X, r1->X + k * n, n * sizeof *X);
    check_point ("xi_h = 0.05, resonant branch", m1, f, X, p, 1);
    k = pick (r1, 0.45, 0, 0.0, 1e9);
    memcpy (X, r1->X + k * n, n * sizeof *X);
    check_point ("xi_h = 0.05, middle branch", m1, f, X, p, 0);
    free (X);
    iso_frf_free (f);
    iso_frf_result_free (r0);
    iso_frf_result_free (r1);
    iso_model_free (m0);
    iso_model_free (m1);
  }
  return tap_done ();
}
