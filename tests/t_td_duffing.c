/* tests/t_td_duffing.c -- time integration against harmonic balance
 *.
 *
 * x'' + 2 zeta x' + x + beta x^3 = F cos(Omega tau), zeta = 0.01,
 * beta = 1, F = 0.1, H = 7.  Checks: started on stable HB solutions
 * (both coexisting branches at Omega = 1.6 and 2.0, the single branch at
 * 0.8 and 2.6) the integration stays on them and reproduces the first
 * harmonic -- and every harmonic up to 7 -- to 1e-5; td_integrate over
 * 3.5 periods lands on the HB orbit at theta = 7 pi; an up sweep from
 * rest (1.1 -> 2.0, steps 0.1 then 0.05: the upper branch's basin
 * narrows towards its fold) rides the upper branch and a down sweep
 * (2.4 -> 1.6) the lower one, so that at 1.6 and 2.0 the two sweeps land on the two
 * coexisting HB branches (first harmonic to 1e-5).  The sweeps use
 * epsabs 1e-10, epsrel 1e-9, steady_tol 1e-8 (first-harmonic error about
 * 1e-6) and take most of the run time (about 1 s; minutes under
 * valgrind): ISOCONT_SKIP_SLOW=1 in the environment reports them as
 * skipped. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_poly.h>

#include "cont.h"
#include "hb.h"
#include "td.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = FX_OMEGA, P_ZETA = FX_ZETA, P_BETA = FX_BETA, P_F = FX_F,
       NP = FX_DUFFING_NP };
#define NH 7
#define NX (2 * NH + 1)

/* Single-harmonic start on branch 0 (lower), 1 (middle), 2 (upper). */
static void
duf_guess (const double p[], int which, double X[])
{
  double W = p[P_OMEGA], z = p[P_ZETA], b = p[P_BETA], F = p[P_F];
  double s = 1.0 - W * W, c3 = 9.0 / 16.0 * b * b, u[3], kap, den;
  int nr = gsl_poly_solve_cubic (1.5 * b * s / c3,
                                 (s * s + 4.0 * z * z * W * W) / c3,
                                 -F * F / c3, &u[0], &u[1], &u[2]);
  int i = (nr == 1) ? 0 : which;
  size_t k;
  kap = s + 0.75 * b * u[i];
  den = kap * kap + 4.0 * z * z * W * W;
  for (k = 0; k < NX; k++)
    X[k] = 0.0;
  X[1] = F * kap / den;
  X[2] = 2.0 * z * W * F / den;
}

/* HB solution on branch 'which' at Omega (Newton from the H = 1 guess). */
static int
hb_solve (const cont_model *m, double p[], double Om, int which, double X[])
{
  cont_params par = cont_params_default ();
  p[P_OMEGA] = Om;
  duf_guess (p, which, X);
  return cont_newton (m, &par, X, p);
}

static double
first_harmonic_error (const double Xt[], const double Xh[])
{
  return fmax (fabs (Xt[1] - Xh[1]), fabs (Xt[2] - Xh[2]));
}

int
main (void)
{
  const struct
  {
    double Om;
    int branch;
  } pts[] = { { 0.8, 0 }, { 1.6, 0 }, { 1.6, 2 }, { 2.0, 0 }, { 2.0, 2 },
              { 2.6, 0 } };
  hb_system sys = fx_duffing_system ();
  td_params tp = td_params_default ();
  hb_model *hm;
  const hb_plan *hp;
  cont_model m;
  double p[NP], X[NX], Xt[NX], y[2], q, dq;
  double Xlo16[NX], Xup16[NX], Xlo20[NX], Xup20[NX];
  size_t i, k, periods;
  int st;

  hm = hb_model_alloc (&sys, NH, 0, HB_ALL, &st);
  if (!tap_ok (hm != NULL, "HB model"))
    return tap_done ();
  hp = hb_model_plan (hm);
  hb_model_cont (hm, &m);
  p[P_ZETA] = 0.01;
  p[P_BETA] = 1.0;
  p[P_F] = 0.1;

  tap_ok (tp.epsabs == 1e-12 && tp.epsrel == 1e-11 && tp.min_periods == 20
              && tp.max_periods == 20000 && tp.steady_tol == 1e-9
              && tp.samples == 256,
          "td_params_default values");

  for (i = 0; i < sizeof pts / sizeof pts[0]; i++)
    {
      double Om = pts[i].Om, eall = 0.0;
      const char *bn = pts[i].branch ? "upper" : "lower";
      st = hb_solve (&m, p, Om, pts[i].branch, X);
      if (!tap_ok (st == CONT_OK, "Omega=%g %s: HB solution", Om, bn))
        continue;
      if (Om == 1.6)
        memcpy (pts[i].branch ? Xup16 : Xlo16, X, sizeof X);
      if (Om == 2.0)
        memcpy (pts[i].branch ? Xup20 : Xlo20, X, sizeof X);
      hb_eval (hp, X, 0.0, &q, &dq);
      y[0] = q;
      y[1] = Om * dq;
      st = td_steady (&sys, p, Om, y, hp, &tp, Xt, &periods);
      if (!tap_ok (st == CONT_OK, "Omega=%g %s: steady state from the HB point "
                   "(%s, %zu periods)", Om, bn, cont_strerror (st), periods))
        continue;
      tap_close (first_harmonic_error (Xt, X), 0.0, 1e-5,
                 "Omega=%g %s: first harmonic of the integration = HB "
                 "(A1 = %.10g)", Om, bn, hypot (X[1], X[2]));
      for (k = 0; k < NX; k++)
        eall = fmax (eall, fabs (Xt[k] - X[k]));
      tap_close (eall, 0.0, 1e-5, "Omega=%g %s: harmonics 0..7 = HB", Om, bn);
      tap_diag ("Omega=%g %s: first-harmonic error %.3g, all harmonics %.3g",
                Om, bn, first_harmonic_error (Xt, X), eall);
    }

  /* td_integrate: 3.5 periods from the HB state at theta = 0 reach the HB
   * orbit at theta = 7 pi = pi (mod 2 pi). */
  st = hb_solve (&m, p, 1.6, 0, X);
  hb_eval (hp, X, 0.0, &q, &dq);
  y[0] = q;
  y[1] = 1.6 * dq;
  st = td_integrate (&sys, p, 1.6, y, 3.5, &tp);
  hb_eval (hp, X, M_PI, &q, &dq);
  tap_ok (st == CONT_OK && fabs (y[0] - q) < 1e-9
              && fabs (y[1] - 1.6 * dq) < 1e-9,
          "td_integrate 3.5 periods lands on the HB orbit at theta = pi "
          "(%.3g, %.3g)", y[0] - q, y[1] - 1.6 * dq);
  y[0] = q;
  st = td_integrate (&sys, p, 1.6, y, 0.0, NULL);
  tap_ok (st == CONT_OK && y[0] == q, "td_integrate over 0 periods is a no-op");

  /* Sweeps from rest. */
  if (getenv ("ISOCONT_SKIP_SLOW") != NULL
      && strcmp (getenv ("ISOCONT_SKIP_SLOW"), "0") != 0)
    tap_skip ("up and down sweeps land on the two coexisting branches",
              "ISOCONT_SKIP_SLOW is set");
  else
  {
    enum { NUP = 14, NDN = 5, UP16 = 5, UP20 = 13, DN20 = 2, DN16 = 4 };
    double up[NUP], down[NDN], *Xup, *Xdn;
    size_t j;
    for (j = 0; j < NUP; j++)
      up[j] = j <= UP16 ? 1.1 + 0.1 * (double) j
                        : 1.6 + 0.05 * (double) (j - UP16);
    for (j = 0; j < NDN; j++)
      down[j] = 2.4 - 0.2 * (double) j;
    Xup = malloc (NUP * NX * sizeof (double));
    Xdn = malloc (NDN * NX * sizeof (double));
    tp.epsabs = 1e-10;
    tp.epsrel = 1e-9;
    tp.steady_tol = 1e-8;
    y[0] = y[1] = 0.0;
    st = td_sweep (&sys, p, up, NUP, y, hp, &tp, Xup);
    tap_ok (st == CONT_OK, "up sweep 1.1 -> 2.0 (%s)", cont_strerror (st));
    y[0] = y[1] = 0.0;
    st = td_sweep (&sys, p, down, NDN, y, hp, &tp, Xdn);
    tap_ok (st == CONT_OK, "down sweep 2.4 -> 1.6 (%s)", cont_strerror (st));
    tap_close (first_harmonic_error (Xup + UP16 * NX, Xup16), 0.0, 1e-5,
               "up sweep at 1.6 on the upper branch (A1 %.8g vs %.8g)",
               hypot (Xup[UP16 * NX + 1], Xup[UP16 * NX + 2]),
               hypot (Xup16[1], Xup16[2]));
    tap_close (first_harmonic_error (Xup + UP20 * NX, Xup20), 0.0, 1e-5,
               "up sweep at 2.0 on the upper branch (A1 %.8g vs %.8g)",
               hypot (Xup[UP20 * NX + 1], Xup[UP20 * NX + 2]),
               hypot (Xup20[1], Xup20[2]));
    tap_close (first_harmonic_error (Xdn + DN16 * NX, Xlo16), 0.0, 1e-5,
               "down sweep at 1.6 on the lower branch (A1 %.8g vs %.8g)",
               hypot (Xdn[DN16 * NX + 1], Xdn[DN16 * NX + 2]),
               hypot (Xlo16[1], Xlo16[2]));
    tap_close (first_harmonic_error (Xdn + DN20 * NX, Xlo20), 0.0, 1e-5,
               "down sweep at 2.0 on the lower branch (A1 %.8g vs %.8g)",
               hypot (Xdn[DN20 * NX + 1], Xdn[DN20 * NX + 2]),
               hypot (Xlo20[1], Xlo20[2]));
    tap_ok (hypot (Xup[UP20 * NX + 1], Xup[UP20 * NX + 2])
                > 5.0 * hypot (Xdn[DN20 * NX + 1], Xdn[DN20 * NX + 2]),
            "the two sweeps are on different branches at 2.0");
    free (Xup);
    free (Xdn);
  }

  hb_model_free (hm);
  return tap_done ();
}
