/* tests/t_qzs.c -- the qzs model: settings and presets, bad parameters,
 * the force law against the physical formula and its Taylor series, AFT
 * of odd polynomials against closed-form first harmonics, analytic
 * Jacobians against finite differences. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_sf_gamma.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "tap.h"
#include "fixtures.h"

/* Build must fail with ISO_EPARAM and a message naming 'name'. */
static void
check_bad (const char *const sets[], size_t nsets, const char *name,
           const char *what)
{
  int st;
  iso_model *m = fx_model ("qzs", NULL, sets, nsets, &st);
  const char *msg = m ? iso_model_errmsg (m) : "";
  tap_ok (st == ISO_EPARAM && strstr (msg, name) != NULL,
          "rejects %s with a message naming %s (\"%s\")", what, name, msg);
  iso_model_free (m);
}

/* Independent physical law: f = kv u + 2 kh (1 - L0/sqrt(u^2 + a^2)) u,
 * minus the vertical spring (K = 1 in the linear part), over kv a. */
static double
phys_force (double m_u_over_a, double kv, double kh, double L0, double a)
{
  double u = m_u_over_a * a;
  return 2.0 * kh * (1.0 - L0 / sqrt (u * u + a * a)) * u / (kv * a);
}

int
main (void)
{
  int st;
  iso_model *m;

  /* ---- settings, presets, "later setting wins" ---------------------- */
  m = fx_model ("qzs", "table3-1", NULL, 0, &st);
  tap_ok (st == CONT_OK, "preset table3-1 builds (%s)",
          m ? iso_model_errmsg (m) : "");
  tap_close (fx_pget (m, "delta"), 2.0, 1e-15, "table3-1: delta = L0/a = 2");
  tap_close (fx_pget (m, "gamma"), 1.0, 1e-15, "table3-1: gamma = 2 kh/kv = 1");
  tap_close (fx_pget (m, "xi"), 0.015, 1e-15, "table3-1: xi = 0.015");
  tap_close (1.0 + fx_pget (m, "gamma") * (1.0 - fx_pget (m, "delta")), 0.0, 1e-15,
             "table3-1 is exactly QZS");
  iso_model_free (m);
  {
    const char *s[] = { "Zhat=0.045" };
    m = fx_model ("qzs", "table3-1", s, 1, &st);
    tap_close (fx_pget (m, "Zhat"), 0.045, 1e-15,
               "--preset table3-1 --set Zhat=0.045");
    iso_model_free (m);
  }
  {
    const char *s[] = { "Zhat=0.02", "Z=0.004" };
    m = fx_model ("qzs", "table3-1", s, 2, &st);
    tap_close (fx_pget (m, "Zhat"), 0.05, 1e-15,
               "later Z = 4 mm overrides Zhat: Z/a = 0.05");
    iso_model_free (m);
  }
  {
    const char *s[] = { "Z=0.004", "Zhat=0.02" };
    m = fx_model ("qzs", "table3-1", s, 2, &st);
    tap_close (fx_pget (m, "Zhat"), 0.02, 1e-15, "later Zhat overrides Z");
    iso_model_free (m);
  }
  {
    const char *s[] = { "delta=1.5", "gamma=0.5", "L0=0.2" };
    m = fx_model ("qzs", NULL, s, 3, &st);
    tap_close (fx_pget (m, "delta"), 2.5, 1e-15,
               "later L0 overrides delta (L0/a with default a = 0.08)");
    iso_model_free (m);
  }
  {
    const char *s[] = { "kh=6000", "c=8", "m=2", "kv=20000", "ch=4" };
    m = fx_model ("qzs", NULL, s, 5, &st);
    tap_ok (st == CONT_OK, "physical set builds");
    tap_close (fx_pget (m, "gamma"), 0.6, 1e-15, "gamma = 2 kh/kv");
    tap_close (fx_pget (m, "xi"), 8.0 / (2.0 * sqrt (40000.0)), 1e-15,
               "xi = c/(2 sqrt(kv m))");
    tap_close (fx_pget (m, "xi_h"), 4.0 / sqrt (40000.0), 1e-15,
               "xi_h = ch/sqrt(kv m)");
    iso_model_free (m);
  }
  m = fx_model ("qzs", "table4-2", NULL, 0, &st);
  tap_ok (st == CONT_OK, "preset table4-2 builds");
  tap_close (fx_pget (m, "gamma") * (fx_pget (m, "delta") - 1.0), 1.0, 1e-12,
             "table4-2: gamma = 1/(delta - 1) (QZS), gamma = %g",
             fx_pget (m, "gamma"));
  iso_model_free (m);

  /* ---- bad parameters ---------------------------------------- */
  {
    const char *s1[] = { "delta=1" };
    const char *s2[] = { "L0=0.07" };
    const char *s3[] = { "delta=2", "gamma=1.2" };
    const char *s4[] = { "kh=-5" };
    const char *s5[] = { "xi=-0.01" };
    const char *s6[] = { "taylor=4" };
    const char *s7[] = { "Zhat=0" };
    const char *s8[] = { "m=0" };
    check_bad (s1, 1, "delta", "delta = 1 (spring not compressed)");
    check_bad (s2, 1, "delta", "L0 < a (delta < 1)");
    check_bad (s3, 2, "gamma", "bistable 1 + gamma (1 - delta) < 0");
    check_bad (s4, 1, "kh", "negative stiffness kh");
    check_bad (s5, 1, "xi", "negative damping");
    check_bad (s6, 1, "taylor", "even Taylor order");
    check_bad (s7, 1, "Zhat", "Zhat = 0");
    check_bad (s8, 1, "m", "zero mass");
  }
  {
    const iso_model_type *T = iso_model_lookup ("qzs");
    const char *names[] = { "gamma" };
    double vals[] = { NAN }, g[8], opt[2];
    char err[256], warn[256];
    iso_model *mm = iso_model_alloc (T);
    st = iso_model_set (mm, "delta", NAN);
    tap_ok (st == CONT_EINVAL && strstr (iso_model_errmsg (mm), "delta"),
            "iso_model_set rejects NaN naming the parameter (\"%s\")",
            iso_model_errmsg (mm));
    st = iso_model_type_resolve (T, 1, names, vals, g, opt, err, warn,
                                 sizeof err);
    tap_ok (st == ISO_EPARAM && strstr (err, "gamma"),
            "resolve rejects NaN naming the parameter (\"%s\")", err);
    st = iso_model_set (mm, "nosuch", 1.0);
    tap_ok (st == ISO_EUNKNOWN, "unknown parameter name rejected");
    iso_model_free (mm);
  }

  /* ---- force law -------------------------------------------------------- */
  {
    const char *s[] = { "m=1", "kv=20000", "kh=7000", "L0=0.17", "a=0.08",
                        "xi_h=0", "taylor=0" };
    const hb_system *sys;
    double th = 0, q[1] = { 0.37 }, qd[1] = { 0.0 }, f[1], dq[1], dqd[1];
    double qp, qm, fp, fm, h = 1e-6;
    m = fx_model ("qzs", NULL, s, 7, &st);
    sys = iso_model_system (m);
    st = sys->force (1, 1, &th, q, qd, sys->np, iso_model_p (m), f, dq, dqd,
                     sys->params);
    tap_close (f[0], phys_force (0.37, 20000, 7000, 0.17, 0.08), 1e-14,
               "exact law = 2 kh (1 - L0/sqrt(u^2 + a^2)) u / (kv a)");
    qp = 0.37 + h;
    qm = 0.37 - h;
    fp = phys_force (qp, 20000, 7000, 0.17, 0.08);
    fm = phys_force (qm, 20000, 7000, 0.17, 0.08);
    tap_close (dq[0], (fp - fm) / (2 * h), 1e-8,
               "tangent stiffness of the exact law");
    iso_model_free (m);
  }
  {
    /* Taylor order 15 vs the exact law at |u| = 0.1: error O(u^17) */
    const char *s1[] = { "delta=1.9", "gamma=0.8", "taylor=15" };
    const char *s0[] = { "delta=1.9", "gamma=0.8", "taylor=0" };
    iso_model *m1 = fx_model ("qzs", NULL, s1, 3, &st), *m0 = fx_model ("qzs", NULL, s0, 3, &st);
    const hb_system *y1 = iso_model_system (m1), *y0 = iso_model_system (m0);
    double th = 0, q[1] = { -0.1 }, qd[1] = { 0 }, f1, f0, d1, d0, v1, v0;
    y1->force (1, 1, &th, q, qd, y1->np, iso_model_p (m1), &f1, &d1, &v1,
               y1->params);
    y0->force (1, 1, &th, q, qd, y0->np, iso_model_p (m0), &f0, &d0, &v0,
               y0->params);
    tap_close (f1, f0, 1e-16, "Taylor 15 = exact law at u = -0.1");
    tap_close (d1, d0, 1e-14, "Taylor 15 tangent = exact at u = -0.1");
    iso_model_free (m1);
    iso_model_free (m0);
  }
  {
    /* cubic: f = (1 + gamma (1 - delta)) u + (gamma delta / 2) u^3 minus
       the K = 1 of the linear part */
    const char *s[] = { "delta=2.2", "gamma=0.7", "taylor=3" };
    const hb_system *sys;
    double th = 0, q[1] = { 0.9 }, qd[1] = { 0 }, f, d, v;
    m = fx_model ("qzs", NULL, s, 3, &st);
    sys = iso_model_system (m);
    sys->force (1, 1, &th, q, qd, sys->np, iso_model_p (m), &f, &d, &v,
                sys->params);
    tap_close (f, 0.7 * (1 - 2.2) * 0.9 + 0.5 * 0.7 * 2.2 * pow (0.9, 3),
               1e-14, "taylor=3 is gamma(1-delta) u + gamma delta/2 u^3");
    iso_model_free (m);
  }
  {
    /* geometric damping force and its velocity derivative */
    const char *s[] = { "delta=2", "gamma=1", "xi_h=0.05" };
    const hb_system *sys;
    double th = 0, q[1] = { 0.6 }, qd[1] = { -1.3 }, f, d, v, f0, d0, v0;
    double qd0[1] = { 0 };
    m = fx_model ("qzs", NULL, s, 3, &st);
    sys = iso_model_system (m);
    sys->force (1, 1, &th, q, qd, sys->np, iso_model_p (m), &f, &d, &v,
                sys->params);
    sys->force (1, 1, &th, q, qd0, sys->np, iso_model_p (m), &f0, &d0, &v0,
                sys->params);
    tap_close (f - f0, 2 * 0.05 * 0.36 / 1.36 * -1.3, 1e-15,
               "f_d = 2 xi_h u^2/(1 + u^2) u'");
    tap_close (v, 2 * 0.05 * 0.36 / 1.36, 1e-15, "df_d/du' = 2 xi_h u^2/(1+u^2)");
    tap_close (d - d0, 2 * 0.05 * 2 * 0.6 / (1.36 * 1.36) * -1.3, 1e-15,
               "df_d/du");
    iso_model_free (m);
  }

  /* ---- AFT of odd polynomials = closed-form first harmonic --- */
  {
    static const int orders[] = { 3, 5, 7, 15 };
    size_t io;
    for (io = 0; io < sizeof orders / sizeof orders[0]; io++)
      {
        char ts[32];
        const char *s[] = { "delta=1.8", "gamma=1.1", ts };
        const hb_system *sys;
        hb_model *hm;
        const hb_plan *hp;
        double X[3] = { 0 }, R[3], p[7], U = 0.83, want, got, W = 1.37;
        int j;
        snprintf (ts, sizeof ts, "taylor=%d", orders[io]);
        m = fx_model ("qzs", NULL, s, 3, &st);
        sys = iso_model_system (m);
        hm = hb_model_alloc (sys, 1, 64, HB_ALL, &st);
        hp = hb_model_plan (hm);
        memcpy (p, iso_model_p (m), sizeof p);
        p[0] = W;
        X[hb_plan_index (hp, 1, HB_SIN, 0)] = U;
        hb_model_residual (hm, X, p, R);
        /* R_sin = (1 - W^2) U + F_sin - W^2 Zhat, F_sin closed form */
        want = 1.1 * (1 - 1.8) * U;
        for (j = 1; 2 * j + 1 <= orders[io]; j++)
          want += -1.1 * 1.8 * gsl_sf_choose (2 * j, j)
                  * (j % 2 ? -1.0 : 1.0) / pow (4.0, j)
                  * gsl_sf_choose (2 * j + 1, j) / pow (4.0, j)
                  * pow (U, 2 * j + 1);
        got = R[hb_plan_index (hp, 1, HB_SIN, 0)] - (1 - W * W) * U
              + W * W * p[4];
        tap_close (got, want, 1e-12,
                   "AFT first harmonic of Taylor order %d = sum binom(2j+1,j)"
                   "/4^j U^(2j+1) coefficients",
                   orders[io]);
        tap_close (R[hb_plan_index (hp, 1, HB_COS, 0)], 2 * p[3] * W * U,
                   1e-12, "order %d: cos balance is the viscous term only",
                   orders[io]);
        hb_model_free (hm);
        iso_model_free (m);
      }
  }

  /* ---- analytic Jacobian vs finite differences -------------- */
  {
    static const char *const cases[][5] = {
      { "delta=2", "gamma=1", "xi=0.015", "taylor=0", "xi_h=0" },
      { "delta=1.7", "gamma=1.3", "xi=0.02", "taylor=0", "xi_h=0.05" },
      { "delta=2", "gamma=0.9", "w_hat=1.2", "taylor=0", "xi_h=0.05" },
      { "delta=2", "gamma=1", "w_hat=0.9", "taylor=7", "xi_h=0.03" },
    };
    size_t ic;
    for (ic = 0; ic < sizeof cases / sizeof cases[0]; ic++)
      {
        const hb_system *sys;
        hb_model *hm;
        cont_model cm;
        double X[11], err = NAN;
        size_t i, ipar;
        m = fx_model ("qzs", NULL, cases[ic], 5, &st);
        sys = iso_model_system (m);
        hm = hb_model_alloc (sys, 5, 0, HB_ALL, &st);
        hb_model_cont (hm, &cm);
        for (i = 0; i < 11; i++)
          X[i] = 0.3 * sin (1.7 * (double) i + 0.4) / (1.0 + (double) i);
        ipar = 0;
        st = cont_check_jacobian (&cm, X, iso_model_p (m), ipar, &err);
        tap_ok (st == CONT_OK && err < 1e-6,
                "analytic Jacobian = finite differences (%s %s %s %s %s): "
                "max err %.2g",
                cases[ic][0], cases[ic][1], cases[ic][2], cases[ic][3],
                cases[ic][4], err);
        hb_model_free (hm);
        iso_model_free (m);
      }
  }

  /* ---- load deviation in the excitation; odd plans refuse it ----------- */
  {
    const char *s[] = { "delta=2", "gamma=1", "w_hat=1.25" };
    const hb_system *sys;
    hb_model *hm;
    double X[3] = { 0 }, R[3], p[7];
    m = fx_model ("qzs", NULL, s, 3, &st);
    sys = iso_model_system (m);
    hm = hb_model_alloc (sys, 1, 0, HB_ALL, &st);
    memcpy (p, iso_model_p (m), sizeof p);
    hb_model_residual (hm, X, p, R);
    tap_close (R[0], 0.25 * sqrt (3.0), 1e-15,
               "w_hat = 1.25: constant force (w_hat - 1) sqrt(delta^2 - 1)");
    hb_model_free (hm);
    hm = hb_model_alloc (sys, 1, 0, HB_ODD, &st);
    st = hb_model_residual (hm, X, p, R);
    tap_ok (st < 0, "w_hat != 1 on an odd-harmonic plan is an error (%d)",
            st);
    hb_model_free (hm);
    iso_model_free (m);
  }
  return tap_done ();
}
