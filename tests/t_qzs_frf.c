/* tests/t_qzs_frf.c -- frequency responses of the qzs model:
 * the QZS column of Tables 4-2/4-3 (single harmonic,
 * exact law), the linear column, the converged multi-harmonic peak at
 * Z/a = 0.008 (H = 5 vs H = 9, doc/errata.md), Hill vs monodromy, stable points
 * vs time integration, and the unbounded-branch threshold of the cubic
 * Taylor model. */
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

static iso_model *
make (const char *preset, const char *const sets[], size_t nsets)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
  size_t i;
  if (!m)
    return NULL;
  if (preset && iso_model_preset (m, preset) != CONT_OK)
    return m;
  for (i = 0; i < nsets; i++)
    if (iso_model_set_str (m, sets[i]) != CONT_OK)
      return m;
  iso_model_build (m);
  return m;
}

static iso_frf_result *
trace (const iso_model *m, size_t nh, double w0, double w1, int stab,
       int store)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  int st;
  par.nh = nh;
  par.omega_start = w0;
  par.omega_end = w1;
  par.stability = stab;
  par.store_coeffs = store;
  st = iso_frf_run (m, &par, NULL, NULL, &r);
  if (st != CONT_OK && r)
    tap_diag ("trace H = %zu stopped: %s", nh, r->message);
  return r;
}

/* Closed-form peak of the linear T_a (doc/models.md) by golden section. */
static double
linear_ta (double w, double xi)
{
  double a = 2 * xi * w;
  return sqrt (1 + a * a) / sqrt ((1 - w * w) * (1 - w * w) + a * a);
}

static double
linear_peak (double xi, double *wpk)
{
  double lo = 0.9, hi = 1.1, g = (sqrt (5.0) - 1) / 2;
  int i;
  for (i = 0; i < 200; i++)
    {
      double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
      if (linear_ta (x1, xi) > linear_ta (x2, xi))
        hi = x2;
      else
        lo = x1;
    }
  *wpk = 0.5 * (lo + hi);
  return linear_ta (*wpk, xi);
}

/* Index of the point on a stored trace with Omega nearest w among the
 * points with the given stability whose A1 lies in [amin, amax]. */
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

int
main (void)
{
  iso_model *m;
  iso_frf_result *r;

  /* ---- Tables 4-2/4-3, QZS column, H = 1 --------------------- */
  {
    static const double zh[] = { 0.008, 0.010, 0.015 };
    static const double T[] = { 71.79, 124.36, 167.93 };
    static const double W[] = { 1.436, 2.487, 3.358 };
    size_t k;
    for (k = 0; k < 3; k++)
      {
        char s[32];
        const char *sets[] = { s };
        snprintf (s, sizeof s, "Zhat=%g", zh[k]);
        m = make ("table4-2", sets, 1);
        r = trace (m, 1, 0.001, 5.0, ISO_FRF_STAB_HILL, 0);
        tap_ok (r && r->status == CONT_OK && r->has_peak && r->peak_exact,
                "Z/a = %g: branch from Omega = 0.001 traced to 5, peak located",
                zh[k]);
        tap_close (r ? r->peak.A1 : NAN, T[k], 0.005,
                   "Table 4-2 QZS Z/a = %g: peak T_a %.4f (thesis %g)", zh[k],
                   r ? r->peak.A1 : NAN, T[k]);
        tap_close (r ? r->peak.omega : NAN, W[k], 0.0005,
                   "Table 4-3 QZS Z/a = %g: peak at Omega %.5f (thesis %g)",
                   zh[k], r ? r->peak.omega : NAN, W[k]);
        iso_frf_result_free (r);
        iso_model_free (m);
      }
  }
  {
    const char *sets[] = { "Zhat=0.005" };
    size_t i;
    int mono = 1;
    m = make ("table4-2", sets, 1);
    r = trace (m, 1, 0.001, 5.0, ISO_FRF_STAB_NONE, 0);
    for (i = 1; r && i < r->npoints; i++)
      if (r->A1[i] > r->A1[i - 1] + 1e-12)
        mono = 0;
    tap_ok (r && r->status == CONT_OK && r->nmaxima == 0 && r->nfolds == 0
                && mono,
            "Z/a = 0.005: no resonance (T_a decreases monotonically, no "
            "fold, no maximum)");
    tap_close (r ? r->A1[0] : NAN, 1.0, 2e-4,
               "Z/a = 0.005: T_a -> 1 as Omega -> 0 (T_a(0.001) = %.6f)",
               r ? r->A1[0] : NAN);
    iso_frf_result_free (r);
    iso_model_free (m);
  }
  {
    /* linear column: gamma = 0 leaves the vertical spring alone */
    const char *sets[] = { "gamma=0", "Zhat=0.008" };
    double wl, tl = linear_peak (0.01, &wl);
    m = make ("table4-2", sets, 2);
    r = trace (m, 1, 0.5, 1.5, ISO_FRF_STAB_NONE, 0);
    tap_close (r ? r->peak.A1 : NAN, tl, 1e-6,
               "linear column: peak T_a = %.6f = closed form %.6f", 
               r ? r->peak.A1 : NAN, tl);
    tap_close (r ? r->peak.A1 : NAN, 50.0, 0.05,
               "linear column of Table 4-2: 50.0");
    iso_frf_result_free (r);
    iso_model_free (m);
  }

  /* ---- converged peak at Z/a = 0.008 ---------------------------- */
  {
    const char *sets[] = { "Zhat=0.008" };
    iso_frf_result *r5, *r9;
    m = make ("table4-2", sets, 1);
    r5 = trace (m, 5, 0.001, 3.0, ISO_FRF_STAB_HILL, 0);
    r9 = trace (m, 9, 0.001, 3.0, ISO_FRF_STAB_HILL, 1);
    tap_ok (r5 && r9 && r5->peak_exact && r9->peak_exact,
            "H = 5 and H = 9 traces locate the peak");
    tap_close (r5->peak.A1, r9->peak.A1, 1e-5 * r9->peak.A1,
               "peak T_a: H = 5 %.9f vs H = 9 %.9f (rel 1e-5)", r5->peak.A1,
               r9->peak.A1);
    tap_close (r5->peak.omega, r9->peak.omega, 1e-5,
               "peak Omega: H = 5 %.9f vs H = 9 %.9f", r5->peak.omega,
               r9->peak.omega);
    tap_close (r9->peak.omega, 1.471, 0.0005,
               "converged peak at Omega = 1.471 (doc/errata.md), not 1.436");
    tap_close (r9->peak.A1, 72.47, 0.005, "converged peak T_a = 72.47");

    /* Hill vs monodromy, and time integration, on three branches at
       Omega = 1.2 (upper stable, middle unstable, lower stable) */
    {
      iso_frf_params par = iso_frf_params_default ();
      iso_frf *f;
      hb_model *hm;
      const hb_plan *hp;
      flq_workspace *w;
      size_t n, idx[3], k;
      static const int wantst[3] = { 1, 0, 1 };
      static const char *const name[3]
          = { "upper (resonant) branch", "middle branch", "lower branch" };
      int st;
      idx[0] = pick (r9, 1.2, 1, 10.0, 1e9);
      idx[1] = pick (r9, 1.2, 0, 0.0, 1e9);
      idx[2] = pick (r9, 1.2, 1, 0.0, 1.0);
      par.nh = 9;
      f = iso_frf_alloc (m, &par, &st);
      hm = iso_frf_hb_model (f);
      hp = iso_frf_plan (f);
      n = iso_frf_n (f);
      w = flq_workspace_alloc (1, 9, &st);
      for (k = 0; k < 3; k++)
        {
          double *X = malloc (n * sizeof *X), *Xt = malloc (n * sizeof *Xt);
          double p[7], y[2], q, dq, err, scale;
          flq_result h, mo;
          iso_output oh, ot;
          size_t i;
          int sh, sm, stab;
          if (idx[k] == (size_t) -1)
            {
              tap_ok (0, "%s: point found", name[k]);
              continue;
            }
          memcpy (X, r9->X + idx[k] * n, n * sizeof *X);
          memcpy (p, iso_model_p (m), sizeof p);
          p[0] = 1.2;
          st = iso_frf_solve (f, p, X);
          iso_frf_point (f, X, p, &oh, &stab);
          tap_ok (st == CONT_OK && stab == wantst[k],
                  "%s at Omega = 1.2: T_a = %.6f, %s", name[k], oh.A1,
                  stab ? "stable" : "unstable");
          sh = flq_hill_model (w, hm, X, p, FLQ_IMAG, 1e-9, &h);
          {
            double hre[2], him0, mre[2] = { NAN, NAN };
            hre[0] = sh == CONT_OK ? h.re[0] : NAN;
            hre[1] = sh == CONT_OK ? h.re[1] : NAN;
            him0 = sh == CONT_OK ? h.im[0] : NAN;
            sm = flq_monodromy (w, hm, X, p, 1e-12, 1e-9, &mo);
            if (sm == CONT_OK)
              {
                mre[0] = mo.re[0];
                mre[1] = mo.re[1];
              }
            err = fabs (hre[0] - mre[0]) + fabs (hre[1] - mre[1]);
            tap_ok (sh == CONT_OK && sm == CONT_OK && err < 1e-5,
                    "%s: Hill Re(lambda) %.9f, %.9f vs monodromy %.9f, %.9f "
                    "(|d| = %.2g, Im %.4g)",
                    name[k], hre[0], hre[1], mre[0], mre[1], err, him0);
          }
          if (!wantst[k])
            {
              free (X);
              free (Xt);
              continue;
            }
          /* time integration from the HB state at theta = 0 */
          hb_eval (hp, X, 0.0, &q, &dq);
          y[0] = q;
          y[1] = p[0] * dq;
          st = iso_model_integrate (m, p, hp, y, Xt);
          iso_model_output (m, hp, Xt, p, &ot);
          scale = 0.0;
          err = 0.0;
          for (i = 0; i < n; i++)
            {
              if (fabs (X[i]) > scale)
                scale = fabs (X[i]);
              if (fabs (X[i] - Xt[i]) > err)
                err = fabs (X[i] - Xt[i]);
            }
          tap_ok (st == CONT_OK && err <= 1e-5 * scale
                      && fabs (ot.A1 - oh.A1) <= 1e-5 * oh.A1,
                  "%s: time integration = HB (H = 9) to 1e-5: T_a %.9f vs "
                  "%.9f, max coefficient error %.2g (scale %.3g)",
                  name[k], ot.A1, oh.A1, err, scale);
          free (X);
          free (Xt);
        }
      flq_workspace_free (w);
      iso_frf_free (f);
    }
    iso_frf_result_free (r5);
    iso_frf_result_free (r9);
    iso_model_free (m);
  }

  /* ---- cubic Taylor model, unbounded iff Zhat > 2 xi /
     sqrt(3 gamma delta / 8) --------------------------------------------- */
  {
    double zc = 2 * 0.015 / sqrt (3.0 * 1.0 * 2.0 / 8.0);
    static const double fac[4] = { 0.95, 0.98, 1.02, 1.05 };
    int k;
    for (k = 0; k < 4; k++)
      {
        char s[32];
        const char *sets[] = { "delta=2", "gamma=1", "xi=0.015", "taylor=3",
                               s };
        double U, Ubb;
        size_t last;
        snprintf (s, sizeof s, "Zhat=%.10g", fac[k] * zc);
        m = make (NULL, sets, 5);
        r = trace (m, 1, 0.01, 10.0, ISO_FRF_STAB_NONE, 0);
        last = r ? r->npoints - 1 : 0;
        U = r ? r->Tr[last] * fac[k] * zc : NAN;
        Ubb = 10.0 / sqrt (0.75 * 1.0); /* backbone U at Omega = 10 */
        if (fac[k] < 1.0)
          tap_ok (r && r->status == CONT_OK && r->peak_exact
                      && r->peak.A1 < 5.0 && U < 0.1,
                  "Zhat = %.2f Zc = %.5f: bounded (peak T_a %.3f at %.4f, "
                  "U(10) = %.3g)",
                  fac[k], fac[k] * zc, r ? r->peak.A1 : NAN,
                  r ? r->peak.omega : NAN, U);
        else
          tap_ok (r && r->status == CONT_OK && r->nmaxima == 0
                      && fabs (U / Ubb - 1.0) < 0.05,
                  "Zhat = %.2f Zc = %.5f: unbounded (rides the backbone: "
                  "U(10) = %.3f, backbone %.3f)",
                  fac[k], fac[k] * zc, U, Ubb);
        iso_frf_result_free (r);
        iso_model_free (m);
      }
  }
  return tap_done ();
}
