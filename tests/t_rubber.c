/* tests/t_rubber.c -- the rubber isolator model:
 * Table 4-1 preset, small-amplitude natural frequency 0.397, the
 * frequency-domain force against an independent per-harmonic evaluation
 * of the complex-stiffness law, analytic Jacobian vs finite differences
 * in every regime of the fitted laws (caps and clips), bad parameters,
 * the fitted-range check, and the FRF trend of Tables 4-2/4-3. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "iso_rubber.h"
#include "tap.h"
#include "fixtures.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void
check_bad (const char *const sets[], size_t nsets, const char *name,
           const char *what)
{
  int st;
  iso_model *m = fx_model ("rubber", "table4-1", sets, nsets, &st);
  const char *msg = m ? iso_model_errmsg (m) : "";
  tap_ok (st == ISO_EPARAM && strstr (msg, name) != NULL,
          "rejects %s with a message naming %s (\"%s\")", what, name, msg);
  iso_model_free (m);
}

/* Independent reference for u = U sin(theta) (U dimensionless): the
 * first-harmonic (cos, sin) coefficients of f_r, from the Fourier series
 * of y computed by quadrature on K points and the complex stiffness
 * applied coefficient by coefficient (thesis-unit laws). */
static void
reference_f1 (double U, double delta, double gstc, double a_mm, double kv_mm,
              double *fc, double *fs)
{
  enum { K = 2048, KH = 40 };
  static double y[K], h[K];
  double Y0 = 0.0, yc[KH + 1], ys[KH + 1], Umm = U * a_mm, kd, eta, gd;
  int j, k;
  for (j = 0; j < K; j++)
    {
      double th = 2 * M_PI * j / K, u = U * sin (th);
      y[j] = sqrt (u * u + 1) - delta;
      Y0 += y[j] / K;
    }
  for (k = 1; k <= KH; k++)
    {
      yc[k] = ys[k] = 0.0;
      for (j = 0; j < K; j++)
        {
          double th = 2 * M_PI * j / K;
          yc[k] += 2.0 / K * y[j] * cos (k * th);
          ys[k] += 2.0 / K * y[j] * sin (k * th);
        }
    }
  kd = fmin (220.0, 321.93 - 67.39 * log (Umm));
  eta = -3.1e-5 * pow (Umm, 4) + 0.0013 * pow (Umm, 3) - 0.021 * Umm * Umm
        + 0.15 * Umm - 0.21;
  eta = fmax (eta, 0.0);
  gd = kd / kv_mm;
  *fc = *fs = 0.0;
  for (j = 0; j < K; j++)
    {
      double th = 2 * M_PI * j / K, u = U * sin (th), yt = 0.0, f;
      for (k = 1; k <= KH; k++)
        {
          /* complex stiffness (1 + i eta) on a_k cos + b_k sin:
             real part a_k cos + b_k sin, i part -a_k sin + b_k cos */
          yt += yc[k] * cos (k * th) + ys[k] * sin (k * th)
                + eta * (-yc[k] * sin (k * th) + ys[k] * cos (k * th));
        }
      h[j] = gstc * Y0 + gd * yt;
      f = 2 * h[j] * u / sqrt (u * u + 1);
      *fc += 2.0 / K * f * cos (th);
      *fs += 2.0 / K * f * sin (th);
    }
}

int
main (void)
{
  int st;
  iso_model *m;

  m = fx_model ("rubber", "table4-1", NULL, 0, &st);
  tap_ok (st == CONT_OK, "preset table4-1 builds");
  tap_close (fx_pget (m, "delta"), 50.0 / 47.5, 1e-14, "delta = L0/a = 50/47.5");
  tap_close (fx_pget (m, "gstc"), 8.0, 1e-14, "gstc = kstc/kv = 92/11.5 = 8");
  tap_close (fx_pget (m, "xi"), 0.01, 1e-15, "xi = 0.01");
  tap_close (iso_model_type_of (m)->omega0 (0, NULL, NULL) / (2 * M_PI),
             6.45, 0.005, "omega0 = sqrt(kv/m) = 6.45 Hz (Table 4-1)");
  {
    double y[2] = { 0, 0 }, X[3], p[5];
    iso_frf_params par = iso_frf_params_default ();
    iso_frf *f;
    par.nh = 1;
    f = iso_frf_alloc (m, &par, &st);
    memcpy (p, iso_model_p (m), sizeof p);
    memset (X, 0, sizeof X);
    st = iso_model_integrate (m, p, iso_frf_plan (f), y, X);
    tap_ok (st == CONT_ENOTSUP,
            "no time-domain form: iso_model_integrate says CONT_ENOTSUP");
    iso_frf_free (f);
  }
  iso_model_free (m);

  /* ---- bad parameters -------------------------------------------------- */
  {
    const char *s1[] = { "L0=0.047" };
    const char *s2[] = { "kstc=115000" };
    const char *s3[] = { "kstc=-1" };
    const char *s4[] = { "kdyn_max=0" };
    const char *s5[] = { "xi=-0.1" };
    const char *s6[] = { "a=0" };
    check_bad (s1, 1, "delta", "L0 < a (delta < 1)");
    check_bad (s2, 1, "gstc", "bistable 1 + 2 gstc (1 - delta) < 0");
    check_bad (s3, 1, "kstc", "negative static stiffness");
    check_bad (s4, 1, "kdyn_max", "zero stiffness cap");
    check_bad (s5, 1, "xi", "negative damping");
    check_bad (s6, 1, "a", "zero length a");
  }
  {
    const iso_model_type *T = iso_model_lookup ("rubber");
    const char *names[] = { "kstc" };
    double vals[] = { NAN }, g[8], opt[16];
    char err[256], warn[256];
    st = iso_model_type_resolve (T, 1, names, vals, g, opt, err, warn,
                                 sizeof err);
    tap_ok (st == ISO_EPARAM && strstr (err, "kstc"),
            "resolve rejects NaN naming the parameter (\"%s\")", err);
  }

  /* ---- frequency-domain force vs independent evaluation --------------- */
  {
    static const double Us[] = { 0.03, 0.08, 0.15, 0.3 };
    size_t k;
    m = fx_model ("rubber", "table4-1", NULL, 0, &st);
    for (k = 0; k < sizeof Us / sizeof Us[0]; k++)
      {
        const hb_system *sys = iso_model_system (m);
        hb_model *hm = hb_model_alloc (sys, 1, 64, HB_ALL, &st);
        const hb_plan *hp = hb_model_plan (hm);
        double X[3] = { 0, 0, 0 }, F[3], fc, fs, p[5], e;
        memcpy (p, iso_model_p (m), sizeof p);
        X[hb_plan_index (hp, 1, HB_SIN, 0)] = Us[k];
        sys->fdres (hp, X, 1.0, 5, p, F, NULL, sys->params);
        reference_f1 (Us[k], p[1], p[2], 47.5, 11.5, &fc, &fs);
        e = fabs (F[hb_plan_index (hp, 1, HB_COS, 0)] - fc)
            + fabs (F[hb_plan_index (hp, 1, HB_SIN, 0)] - fs);
        tap_ok (e < 1e-10 * (1 + fabs (fs)),
                "U = %.1f mm: first harmonic (%.10g, %.10g) = per-harmonic "
                "complex stiffness (%.10g, %.10g), |d| %.2g",
                Us[k] * 47.5, F[hb_plan_index (hp, 1, HB_COS, 0)],
                F[hb_plan_index (hp, 1, HB_SIN, 0)], fc, fs, e);
        hb_model_free (hm);
      }
    iso_model_free (m);
  }

  /* ---- small-amplitude natural frequency ------------------------------- */
  {
    const char *s[] = { "Zhat=0.0002" };
    double wn = sqrt (1 + 2 * 8 * (1 - 50.0 / 47.5)), J[4], X[2] = { 0, 1e-4 };
    double p[5];
    iso_frf_params par = iso_frf_params_default ();
    iso_frf_result *r = NULL;
    hb_model *hm;
    const hb_system *sys;
    m = fx_model ("rubber", "table4-1", s, 1, &st);
    sys = iso_model_system (m);
    hm = hb_model_alloc (sys, 1, 0, HB_ODD, &st);
    memcpy (p, iso_model_p (m), sizeof p);
    p[0] = 0.0;
    hb_model_jacobian (hm, X, p, 0, J, NULL);
    tap_close (sqrt (J[3]), 0.397, 0.0005,
               "linearised stiffness: natural frequency %.5f (closed form "
               "%.5f, thesis 0.397)",
               sqrt (J[3]), wn);
    hb_model_free (hm);
    par.nh = 1;
    par.omega_start = 0.2;
    par.omega_end = 0.6;
    iso_frf_run (m, &par, NULL, NULL, &r);
    tap_close (r && r->has_peak ? r->peak.omega : NAN, 0.397, 0.0015,
               "FRF at Z/a = 0.0002: resonance at Omega = %.5f",
               r ? r->peak.omega : NAN);
    iso_frf_result_free (r);
    iso_model_free (m);
  }

  /* ---- analytic Jacobian in every regime of the laws -------------------- */
  {
    /* amplitudes (mm): eta clipped + k_dyn capped; eta on + capped; both
       on; beyond the fit (eta clipped again, k_dyn log) */
    static const double Umm[] = { 1.2, 3.5, 7.0, 14.0, 40.0 };
    size_t k;
    m = fx_model ("rubber", "table4-1", NULL, 0, &st);
    for (k = 0; k < sizeof Umm / sizeof Umm[0]; k++)
      {
        const hb_system *sys = iso_model_system (m);
        hb_model *hm = hb_model_alloc (sys, 3, 0, HB_ALL, &st);
        const hb_plan *hp = hb_model_plan (hm);
        cont_model cm;
        double X[7], p[5], err = NAN, u1 = Umm[k] / 47.5;
        size_t i;
        hb_model_cont (hm, &cm);
        for (i = 0; i < 7; i++)
          X[i] = 0.1 * u1 * sin (1.3 * i + 0.2);
        X[hb_plan_index (hp, 1, HB_COS, 0)] = 0.6 * u1;
        X[hb_plan_index (hp, 1, HB_SIN, 0)] = 0.8 * u1;
        memcpy (p, iso_model_p (m), sizeof p);
        p[0] = 0.7;
        st = cont_check_jacobian (&cm, X, p, 0, &err);
        tap_ok (st == CONT_OK && err < 1e-6,
                "analytic Jacobian = finite differences at U = %.1f mm "
                "(H = 3, all harmonics): max err %.2g",
                Umm[k], err);
        hb_model_free (hm);
      }
    iso_model_free (m);
  }

  /* ---- FRFs of Tables 4-2/4-3 and the fitted range ---------------------- */
  {
    static const double zh[] = { 0.008, 0.010, 0.015 };
    static const double thT[] = { 13.28, 12.26, 11.36 };
    static const double thW[] = { 0.506, 0.539, 0.631 };
    double prevT = HUGE_VAL, prevW = 0.0;
    size_t k;
    int trend = 1, inrange = 1;
    for (k = 0; k < 3; k++)
      {
        char s[32];
        const char *sets[] = { s };
        iso_frf_params par = iso_frf_params_default ();
        iso_frf_result *r = NULL;
        iso_frf *f;
        double Upk = NAN, Ufit = NAN;
        snprintf (s, sizeof s, "Zhat=%g", zh[k]);
        m = fx_model ("rubber", "table4-1", sets, 1, &st);
        par.nh = 1;
        par.omega_start = 0.1;
        par.omega_end = 1.5;
        par.store_coeffs = 1;
        f = iso_frf_alloc (m, &par, &st);
        st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
        if (st == CONT_OK && r->has_peak)
          {
            int w = iso_rubber_amplitude_mm (m, iso_frf_plan (f),
                                             r->X + r->peak.index * r->ncoef,
                                             &Upk, &Ufit);
            if (w != 0)
              inrange = 0;
            tap_diag ("rubber Z/a = %g: peak T_a %.4f at Omega %.4f, "
                      "U = %.2f mm (fit range %.0f mm); thesis prints "
                      "%.2f at %.3f (doc/models.md: not reproducible exactly)",
                      zh[k], r->peak.A1, r->peak.omega, Upk, Ufit, thT[k],
                      thW[k]);
            if (!(r->peak.A1 < prevT && r->peak.omega > prevW))
              trend = 0;
            prevT = r->peak.A1;
            prevW = r->peak.omega;
          }
        else
          trend = 0;
        iso_frf_result_free (r);
        iso_frf_free (f);
        iso_model_free (m);
      }
    tap_ok (trend, "rubber: peak T_a falls and its frequency rises with "
                   "Z/a (Tables 4-2/4-3 trend)");
    tap_ok (inrange, "rubber: the peaks at Z/a = 0.008..0.015 stay within "
                     "the fitted range");
  }
  {
    /* the range check itself */
    const char *sets[] = { "Zhat=0.01" };
    iso_frf_params par = iso_frf_params_default ();
    iso_frf *f;
    double X[2] = { 0.0, 20.0 / 47.5 }, U = NAN;
    m = fx_model ("rubber", "table4-1", sets, 1, &st);
    par.nh = 1;
    par.flags = HB_ODD;
    f = iso_frf_alloc (m, &par, &st);
    st = iso_rubber_amplitude_mm (m, iso_frf_plan (f), X, &U, NULL);
    tap_ok (st == 1 && fabs (U - 20.0) < 1e-12,
            "iso_rubber_amplitude_mm: U = %.3f mm > 15 mm flagged", U);
    X[1] = 10.0 / 47.5;
    st = iso_rubber_amplitude_mm (m, iso_frf_plan (f), X, &U, NULL);
    tap_ok (st == 0, "U = 10 mm is within the fitted range");
    iso_frf_free (f);
    iso_model_free (m);
  }
  return tap_done ();
}
