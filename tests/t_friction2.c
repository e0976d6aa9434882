/* tests/t_friction2.c -- dry-friction isolator 2 (doc/models.md, friction2):
 * Table 3-6 linearised
 * frequencies, H = 1 AFT = closed-form describing function, FRF peaks for
 * Fs = 5...15 N, H = 7 against hybrid time integration, stuck phase =
 * linear viscous phase, Jacobians against finite differences, bad
 * parameters. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tap.h"
#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "elements.h"
#include "fixtures.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static iso_model *
make (const char *extra1, const char *extra2)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("friction2"));
  if (m == NULL || iso_model_preset (m, "table3-6") != CONT_OK)
    return NULL;
  if (extra1 && iso_model_set_str (m, extra1) != CONT_OK)
    return NULL;
  if (extra2 && iso_model_set_str (m, extra2) != CONT_OK)
    return NULL;
  if (iso_model_build (m) != CONT_OK)
    {
      printf ("# build: %s\n", iso_model_errmsg (m));
      return NULL;
    }
  return m;
}

/* effective stiffness R_sin / U of the H = 1 residual at X = (0, U),
 * Omega -> 0 (the linear part K = 1 - kappa included) */
static double
keff (iso_model *m, double U)
{
  hb_model *hm = hb_model_alloc (iso_model_system (m), 1, 1024, HB_ODD, NULL);
  double p[7], X[2] = { 0, 0 }, R[2];
  memcpy (p, iso_model_p (m), sizeof p);
  p[0] = 1e-7;
  X[1] = U;
  hb_model_residual (hm, X, p, R);
  hb_model_free (hm);
  return R[1] / U;
}

/* Newton at fixed Omega along a natural-parameter sweep from Omega = w0 to
 * w1 (X updated, n unknowns). */
static int
sweep (const cont_model *cm, double *p, double w0, double w1, double dw,
       double X[])
{
  cont_params par = cont_params_default ();
  double w;
  int st = CONT_OK, nstep = (int) ceil (fabs (w1 - w0) / dw), k;
  par.max_newton = 50;
  for (k = 0; k <= nstep; k++)
    {
      w = w0 + (w1 - w0) * k / (nstep ? nstep : 1);
      p[0] = w;
      st = cont_newton (cm, &par, X, p);
      if (st != CONT_OK)
        return st;
    }
  return st;
}

int
main (void)
{
  iso_model *m, *mdf;
  elem_gl gl;
  elem_gl_init (&gl);

  /* ---- Table 3-6: groups and linearised natural frequencies ---- */
  m = make (NULL, NULL);
  tap_ok (m != NULL, "friction2 table3-6 builds");
  if (m == NULL)
    return tap_done ();
  {
    const double *p = iso_model_p (m);
    tap_ok (fabs (p[1] - 1.875) < 1e-12 && fabs (p[2] - 0.9) < 1e-12
            && fabs (p[3] - 0.1) < 1e-12 && fabs (p[6] - 0.00625) < 1e-12,
            "table3-6 groups: delta 1.875, gamma 0.9, kappa 0.1, Fs_hat "
            "0.00625");
    tap_close (sqrt (keff (m, 1e-3)), 0.461, 5e-4,
               "stuck linearised natural frequency 0.461 (AFT: %.5f)",
               sqrt (keff (m, 1e-3)));
  }
  {
    iso_model *ms = make ("Fs_hat=1e-9", NULL);
    tap_close (sqrt (keff (ms, 1e-3)), 0.335, 5e-4,
               "slipping linearised natural frequency 0.335 (AFT: %.5f)",
               sqrt (keff (ms, 1e-3)));
    iso_model_free (ms);
  }

  /* ---- H = 1 AFT = closed-form describing function ---- */
  mdf = make ("df=1", NULL);
  {
    hb_model *ha = hb_model_alloc (iso_model_system (m), 1, 1024, HB_ODD,
                                   NULL);
    hb_model *hd = hb_model_alloc (iso_model_system (mdf), 1, 0, HB_ODD,
                                   NULL);
    cont_model ca, cd;
    cont_params par = cont_params_default ();
    double p[7], X[2] = { 0, 0 }, Xa[2], ws[4] = { 0.30, 0.38, 0.41, 0.60 };
    double w = 0.2;
    int i, st;
    hb_model_cont (ha, &ca);
    hb_model_cont (hd, &cd);
    memcpy (p, iso_model_p (m), sizeof p);
    for (i = 0; i < 4; i++)
      {
        st = sweep (&cd, p, w, ws[i], 0.005, X);
        w = ws[i];
        memcpy (Xa, X, sizeof X);
        if (st == CONT_OK)
          st = cont_newton (&ca, &par, Xa, p);
        tap_ok (st == CONT_OK && fabs (Xa[0] - X[0]) < 1e-8
                && fabs (Xa[1] - X[1]) < 1e-8,
                "H=1 AFT = describing function at Omega %.2f (U %.4f, "
                "%s): diff %.2e %.2e", w, hypot (X[0], X[1]),
                hypot (X[0], X[1]) > 0.0625 ? "stick-slip" : "stuck",
                Xa[0] - X[0], Xa[1] - X[1]);
      }
    /* Jacobians */
    {
      double err = 1, Xs[2];
      p[0] = 0.41;
      memcpy (Xs, X, sizeof X);
      st = cont_check_jacobian (&ca, Xs, p, 0, &err);
      tap_ok (st == CONT_OK && err < 1e-6,
              "H=1 AFT Jacobian = finite differences (stick-slip, %.2e)", err);
      st = cont_check_jacobian (&cd, Xs, p, 0, &err);
      tap_ok (st == CONT_OK && err < 1e-6,
              "describing-function Jacobian = finite differences (%.2e)", err);
    }
    hb_model_free (ha);
    hb_model_free (hd);
  }

  /* ---- peaks for Fs = 5 ... 15 N at Z/a = 0.045 ---- */
  {
    const char *fs[3] = { "Fs=5", "Fs=10", "Fs=15" };
    int i;
    for (i = 0; i < 3; i++)
      {
        iso_model *mf = make ("df=1", fs[i]);
        iso_frf_params fp = iso_frf_params_default ();
        iso_frf_result *res = NULL;
        int st;
        fp.nh = 1;
        fp.omega_start = 0.2;
        fp.omega_end = 0.8;
        fp.stability = ISO_FRF_STAB_NONE;
        st = iso_frf_run (mf, &fp, NULL, NULL, &res);
        tap_ok (res && st == CONT_OK && res->has_peak
                && res->peak.omega > 0.38 && res->peak.omega < 0.43,
                "%s N: FRF peak at Omega %.4f (T_a %.4f) in 0.38-0.43 "
                "(status %d)", fs[i], res ? res->peak.omega : NAN,
                res ? res->peak.A1 : NAN, st);
        iso_frf_result_free (res);
        iso_model_free (mf);
      }
  }

  /* ---- H = 7 against hybrid time integration at fixed Omega ---- */
  {
    hb_model *hd = hb_model_alloc (iso_model_system (mdf), 1, 0, HB_ODD,
                                   NULL);
    hb_model *h7 = hb_model_alloc (iso_model_system (m), 7, 1024, HB_ODD,
                                   NULL);
    const hb_plan *hp7 = hb_model_plan (h7);
    cont_model cd, c7;
    cont_params par = cont_params_default ();
    double p[7], X1[2] = { 0, 0 }, X7[8], Xt[8], y[3];
    double ws[3] = { 0.30, 0.41, 0.55 }, w = 0.2, Z;
    int i, st;
    par.max_newton = 50;
    hb_model_cont (hd, &cd);
    hb_model_cont (h7, &c7);
    memcpy (p, iso_model_p (m), sizeof p);
    Z = p[5];
    for (i = 0; i < 3; i++)
      {
        iso_output o7, ot;
        st = sweep (&cd, p, w, ws[i], 0.005, X1);
        w = ws[i];
        memset (X7, 0, sizeof X7);
        X7[0] = X1[0], X7[1] = X1[1];
        if (st == CONT_OK)
          st = cont_newton (&c7, &par, X7, p);
        memcpy (Xt, X7, sizeof X7);
        y[0] = NAN;
        if (st == CONT_OK)
          st = iso_model_integrate (m, p, hp7, y, Xt);
        iso_model_output (m, hp7, X7, p, &o7);
        iso_model_output (m, hp7, Xt, p, &ot);
        tap_ok (st == CONT_OK && fabs (ot.A1 - o7.A1) <= 2e-4 * o7.A1
                && fabs (ot.phase_deg - o7.phase_deg) < 0.02,
                "H=7 = time integration at Omega %.2f: T_a %.6f vs %.6f "
                "(rel %.1e), phase %.4f vs %.4f", w, o7.A1, ot.A1,
                fabs (ot.A1 - o7.A1) / o7.A1, o7.phase_deg, ot.phase_deg);
        if (i == 1)
          {
            double err = 1;
            st = cont_check_jacobian (&c7, X7, p, 0, &err);
            tap_ok (st == CONT_OK && err < 1e-6,
                    "H=7 AFT Jacobian = finite differences (%.2e)", err);
            /* the finite-difference fallback (fdjac=1) agrees */
            {
              iso_model *mf = make ("fdjac=1", NULL);
              hb_model *hf = hb_model_alloc (iso_model_system (mf), 7, 1024,
                                             HB_ODD, NULL);
              double Ja[64], Jf[64], e = 0;
              int k, s1, s2;
              s1 = hb_model_jacobian (h7, X7, p, 0, Ja, NULL);
              s2 = hb_model_jacobian (hf, X7, p, 0, Jf, NULL);
              for (k = 0; k < 64; k++)
                if (fabs (Ja[k] - Jf[k]) / (1 + fabs (Ja[k])) > e)
                  e = fabs (Ja[k] - Jf[k]) / (1 + fabs (Ja[k]));
              tap_ok (s1 == 0 && s2 == 0 && e < 1e-5,
                      "fdjac=1 fallback Jacobian = exact Jacobian (%.2e)", e);
              hb_model_free (hf);
              iso_model_free (mf);
            }
          }
        (void) Z;
      }
    hb_model_free (hd);
    hb_model_free (h7);
  }

  /* ---- stuck regime: phase = linear viscous phase ---- */
  {
    hb_model *ha = hb_model_alloc (iso_model_system (m), 1, 1024, HB_ODD,
                                   NULL);
    cont_model ca;
    double p[7], X[2] = { 0, 0 }, ws[2] = { 0.2, 1.2 };
    int i, st;
    hb_model_cont (ha, &ca);
    memcpy (p, iso_model_p (m), sizeof p);
    for (i = 0; i < 2; i++)
      {
        iso_output o;
        double U, Ps, k, c, ph;
        X[0] = X[1] = 0;
        st = sweep (&ca, p, ws[i] < 0.5 ? 0.1 : 1.6, ws[i], 0.01, X);
        iso_model_output (m, hb_model_plan (ha), X, p, &o);
        U = hypot (X[0], X[1]);
        hslds_df (p[2], p[1], &gl, U, &Ps, NULL);
        k = 1.0 + Ps / U; /* (1 - kappa) + kappa + HSLDS */
        c = 2 * p[4] * ws[i];
        ph = (atan2 (c, k) - atan2 (c, k - ws[i] * ws[i])) * 180 / M_PI;
        tap_ok (st == CONT_OK && U < 0.0625 && fabs (o.phase_deg - ph) < 1e-6,
                "stuck (U %.4f < y) at Omega %.1f: phase %.6f deg = linear "
                "viscous phase %.6f", U, ws[i], o.phase_deg, ph);
      }
    hb_model_free (ha);
  }

  /* ---- bad parameters are rejected, naming the parameter ---- */
  {
    const char *bad[6][2] = { { "delta=1", "delta" },
                              { "gamma=3", "gamma" },
                              { "gamma=-0.1", "gamma" },
                              { "Fs=-2", "Fs" },
                              { "kappa=1.5", "kappa" },
                              { "kf=-5", "kf" } };
    int i;
    for (i = 0; i < 6; i++)
      fx_rejected ("friction2", "table3-6", bad[i][0], bad[i][1]);
    {
      iso_model *mb = iso_model_alloc (iso_model_lookup ("friction2"));
      int st = iso_model_set (mb, "Fs_hat", NAN);
      tap_ok (st != CONT_OK && strstr (iso_model_errmsg (mb), "Fs_hat"),
              "NaN rejected: %s", iso_model_errmsg (mb));
      iso_model_free (mb);
    }
    {
      iso_model *mb = make ("Fs=12", "Fs_hat=0.01");
      iso_model *mc = make ("Fs_hat=0.01", "Fs=12");
      tap_ok (mb && mc && fabs (iso_model_p (mb)[6] - 0.01) < 1e-15
              && fabs (iso_model_p (mc)[6] - 12.0 / 1600.0) < 1e-15,
              "later setting wins: Fs vs Fs_hat");
      iso_model_free (mb);
      iso_model_free (mc);
    }
  }
  iso_model_free (mdf);
  iso_model_free (m);
  return tap_done ();
}
