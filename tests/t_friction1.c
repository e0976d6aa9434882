/* tests/t_friction1.c -- dry-friction isolator 1 (doc/models.md, friction1):
 * Table 3-5 settings and
 * the Fs <= m g warning, H = 1 AFT = describing function, the FRF traced
 * through the slip-onset corner and back (H = 1 and H = 7), H = 7 against
 * hybrid time integration, Jacobians, bad parameters. */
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

static iso_model *
make (const char *extra1, const char *extra2)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("friction1"));
  if (m == NULL || iso_model_preset (m, "table3-5") != CONT_OK)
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

/* max over one period of |u| (the element slips where it exceeds y) */
static double
umax_of (const hb_plan *hp, const double X[])
{
  double um = 0, q;
  int j;
  for (j = 0; j < 512; j++)
    {
      hb_eval (hp, X, 2 * 3.14159265358979324 * j / 512.0, &q, NULL);
      if (fabs (q) > um)
        um = fabs (q);
    }
  return um;
}

static int
sweep (const cont_model *cm, double *p, double w0, double w1, double dw,
       double X[])
{
  cont_params par = cont_params_default ();
  int st = CONT_OK, nstep = (int) ceil (fabs (w1 - w0) / dw), k;
  par.max_newton = 50;
  for (k = 0; k <= nstep; k++)
    {
      p[0] = w0 + (w1 - w0) * k / (nstep ? nstep : 1);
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
  fric_elem el;
  double y;

  m = make (NULL, NULL);
  tap_ok (m != NULL, "friction1 table3-5 builds");
  if (m == NULL)
    return tap_done ();
  {
    const double *p = iso_model_p (m);
    tap_ok (fabs (p[1] - 2.0) < 1e-12 && fabs (p[2] - 1.0) < 1e-12
            && fabs (p[3] - 0.015) < 1e-12 && fabs (p[5] - 0.0125) < 1e-12,
            "table3-5 groups: delta 2 (L0 = 0.16 m), gamma 1, xi 0.015, "
            "Fs_hat 0.0125");
    tap_ok (iso_model_warning (m)[0] == '\0', "Fs = 20 N > m g: no warning");
    fric_elem_init (&el, FRIC_QZS, 0, p[2], p[1], p[5]);
    y = el.y;
  }
  {
    iso_model *mw = make ("Fs=5", NULL);
    tap_ok (mw && strstr (iso_model_warning (mw), "m g") != NULL,
            "Fs = 5 N <= m g warns: %s", mw ? iso_model_warning (mw) : "");
    iso_model_free (mw);
  }

  /* ---- H = 1 AFT = describing function; Jacobians ---- */
  mdf = make ("df=1", NULL);
  {
    hb_model *ha = hb_model_alloc (iso_model_system (m), 1, 1024, HB_ODD,
                                   NULL);
    hb_model *hd = hb_model_alloc (iso_model_system (mdf), 1, 0, HB_ODD,
                                   NULL);
    cont_model ca, cd;
    cont_params par = cont_params_default ();
    double p[6], X[2] = { 0, 0 }, Xa[2], ws[3] = { 0.8, 1.3, 3.0 }, w = 0.5;
    int i, st;
    hb_model_cont (ha, &ca);
    hb_model_cont (hd, &cd);
    memcpy (p, iso_model_p (m), sizeof p);
    for (i = 0; i < 3; i++)
      {
        st = sweep (&cd, p, w, ws[i], 0.01, X);
        w = ws[i];
        memcpy (Xa, X, sizeof X);
        if (st == CONT_OK)
          st = cont_newton (&ca, &par, Xa, p);
        tap_ok (st == CONT_OK && fabs (Xa[0] - X[0]) < 1e-8
                && fabs (Xa[1] - X[1]) < 1e-8,
                "H=1 AFT = describing function at Omega %.2f (U %.4f, y "
                "%.4f): diff %.2e %.2e", w, hypot (X[0], X[1]), y,
                Xa[0] - X[0], Xa[1] - X[1]);
        if (i == 1)
          {
            double err = 1;
            st = cont_check_jacobian (&ca, X, p, 0, &err);
            tap_ok (st == CONT_OK && err < 1e-6,
                    "H=1 AFT Jacobian = finite differences (%.2e)", err);
            st = cont_check_jacobian (&cd, X, p, 0, &err);
            tap_ok (st == CONT_OK && err < 1e-6,
                    "describing-function Jacobian = finite differences "
                    "(%.2e)", err);
          }
      }
    hb_model_free (ha);
    hb_model_free (hd);
  }

  /* ---- FRF through the slip-onset corner and back (Z/a = 0.045) ---- */
  {
    int k;
    iso_model *m45 = make ("Zhat=0.045", NULL);
    iso_model *mdf45 = make ("Zhat=0.045", "df=1");
    for (k = 0; k < 2; k++)
      {
        iso_frf_params fp = iso_frf_params_default ();
        iso_frf_result *res = NULL;
        int st, ncross = 0;
        size_t i;
        fp.nh = k ? 7 : 1;
        fp.nt = 1024;
        fp.omega_start = 0.05;
        fp.omega_end = 4.0;
        fp.stability = ISO_FRF_STAB_NONE;
        fp.store_coeffs = 1;
        if (k)
          fp.nt = 512;
        {
          iso_frf *fr = iso_frf_alloc (k ? m45 : mdf45, &fp, &st);
          const hb_plan *hp = fr ? iso_frf_plan (fr) : NULL;
          st = fr ? iso_frf_trace (fr, NULL, NULL, NULL, NULL, &res) : st;
          /* the element slips where max |u| exceeds the yield deflection */
          if (res && res->X)
            {
              int prev = -1;
              for (i = 0; i < res->npoints; i++)
                {
                  int sl = umax_of (hp, res->X + i * res->ncoef) > y;
                  if (prev >= 0 && sl != prev)
                    ncross++;
                  prev = sl;
                }
            }
          iso_frf_free (fr);
        }
        tap_ok (res && st == CONT_OK && ncross >= 2,
                "H=%d FRF traced 0.05 -> 4 through the slip-onset corner and "
                "back (status %d '%s', %zu points, %d stick/slip crossings, "
                "%zu folds, peak T_a %.4f at %.4f)", k ? 7 : 1, st,
                res ? res->message : "", res ? res->npoints : 0, ncross,
                res ? res->nfolds : 0, res ? res->peak.A1 : NAN,
                res ? res->peak.omega : NAN);
        iso_frf_result_free (res);
      }
    iso_model_free (m45);
    iso_model_free (mdf45);
  }

  /* ---- H = 7 against hybrid time integration (Z/a = 0.045) ---- */
  {
    iso_model *m45 = make ("Zhat=0.045", NULL);
    iso_model *mdf45 = make ("Zhat=0.045", "df=1");
    hb_model *hd = hb_model_alloc (iso_model_system (mdf45), 1, 0, HB_ODD,
                                   NULL);
    hb_model *h7 = hb_model_alloc (iso_model_system (m45), 7, 1024, HB_ODD,
                                   NULL);
    const hb_plan *hp7 = hb_model_plan (h7);
    cont_model cd, c7;
    cont_params par = cont_params_default ();
    double p[6], X1[2] = { 0, 0 }, X7[8], Xt[8], yy[3];
    double ws[3] = { 0.10, 0.20, 1.50 }, w0[3] = { 0.05, 0.10, 3.0 };
    int i, st;
    par.max_newton = 50;
    hb_model_cont (hd, &cd);
    hb_model_cont (h7, &c7);
    memcpy (p, iso_model_p (m45), sizeof p);
    for (i = 0; i < 3; i++)
      {
        iso_output o7, ot;
        if (i != 1)
          X1[0] = X1[1] = 0;
        st = sweep (&cd, p, w0[i], ws[i], 0.002, X1);
        memset (X7, 0, sizeof X7);
        X7[0] = X1[0], X7[1] = X1[1];
        if (st == CONT_OK)
          st = cont_newton (&c7, &par, X7, p);
        memcpy (Xt, X7, sizeof X7);
        yy[0] = NAN;
        if (st == CONT_OK)
          st = iso_model_integrate (m45, p, hp7, yy, Xt);
        iso_model_output (m45, hp7, X7, p, &o7);
        iso_model_output (m45, hp7, Xt, p, &ot);
        tap_ok (st == CONT_OK && fabs (ot.A1 - o7.A1) <= 1e-3 * o7.A1,
                "H=7 = time integration at Omega %.2f (%s): T_a %.6f vs "
                "%.6f (rel %.1e, status %d)", ws[i],
                umax_of (hp7, X7) > y ? "stick-slip" : "stuck", o7.A1, ot.A1,
                fabs (ot.A1 - o7.A1) / o7.A1, st);
        if (i == 1)
          {
            double err = 1;
            st = cont_check_jacobian (&c7, X7, p, 0, &err);
            tap_ok (st == CONT_OK && err < 1e-6,
                    "H=7 AFT Jacobian = finite differences (%.2e)", err);
          }
      }
    hb_model_free (hd);
    hb_model_free (h7);
    iso_model_free (m45);
    iso_model_free (mdf45);
  }

  /* ---- bad parameters are rejected, naming the parameter ---- */
  {
    const char *bad[5][2] = { { "delta=0.9", "delta" },
                              { "gamma=1.5", "gamma" },
                              { "kh=-100", "kh" },
                              { "Fs_hat=-0.01", "Fs_hat" },
                              { "xi=-0.1", "xi" } };
    int i;
    for (i = 0; i < 5; i++)
      fx_rejected ("friction1", "table3-5", bad[i][0], bad[i][1]);
    {
      iso_model *mb = iso_model_alloc (iso_model_lookup ("friction1"));
      int st = iso_model_set (mb, "delta", NAN);
      tap_ok (st != CONT_OK && strstr (iso_model_errmsg (mb), "delta"),
              "NaN rejected: %s", iso_model_errmsg (mb));
      iso_model_free (mb);
    }
  }
  iso_model_free (mdf);
  iso_model_free (m);
  return tap_done ();
}
