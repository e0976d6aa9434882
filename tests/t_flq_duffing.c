/* tests/t_flq_duffing.c -- Hill (both criteria) against monodromy on the
 * H = 7 Duffing branch.
 *
 * x'' + 2 zeta x' + x + beta x^3 = F cos(Omega tau), zeta = 0.01,
 * beta = 1, F = 0.1.  At Omega = 1.6 and 2.0 (between the folds
 * 1.1701620390 and 2.2115438286) the lower and upper solutions are
 * stable and the middle one is unstable (one real multiplier > 1).
 * Checks: the exponents of criterion (a), of criterion (b) and of the
 * monodromy matrix agree to 1e-5 (modulo i Omega) on each of these
 * points and on points near the folds and outside the bistable range;
 * Liouville (sum of exponents = -2 zeta); the fold classification
 * between the upper/lower and the middle branch; flq_cont_stability
 * with both methods; and, along the whole continued branch Omega
 * 0.5 -> 3 with flq_cont_stability as the stepper's stability callback,
 * (a) = (b) = monodromy at every point, with stability changing exactly
 * twice. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_poly.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = FX_OMEGA, P_ZETA = FX_ZETA, P_BETA = FX_BETA, P_F = FX_F,
       NP = FX_DUFFING_NP };
#define NH 7
#define NX (2 * NH + 1)

/* Single-harmonic start on branch 'which' (0 lower, 1 middle, 2 upper;
 * clamped to the roots that exist): [(1 - W^2 + 3/4 b A^2)^2 + (2 z W)^2]
 * A^2 = F^2 as a cubic in u = A^2.  Returns the number of roots. */
static int
duf_guess (const double p[], int which, double X[])
{
  double W = p[P_OMEGA], z = p[P_ZETA], b = p[P_BETA], F = p[P_F];
  double s = 1.0 - W * W, c3 = 9.0 / 16.0 * b * b, u[3], kap, den, A2;
  int nr = gsl_poly_solve_cubic (1.5 * b * s / c3,
                                 (s * s + 4.0 * z * z * W * W) / c3,
                                 -F * F / c3, &u[0], &u[1], &u[2]);
  int i = which < nr ? which : nr - 1;
  size_t k;
  if (nr == 1)
    i = 0;
  A2 = u[i];
  kap = s + 0.75 * b * A2;
  den = kap * kap + 4.0 * z * z * W * W;
  for (k = 0; k < NX; k++)
    X[k] = 0.0;
  X[1] = F * kap / den;             /* a_1 */
  X[2] = 2.0 * z * W * F / den;     /* b_1 */
  return nr;
}

static double
wrap (double x, double w)
{
  return x - w * nearbyint (x / w);
}

/* Largest distance (modulo i omega) of a one-to-one greedy matching of
 * two sets of m exponents. */
static double
set_distance (size_t m, const double re1[], const double im1[],
              const double re2[], const double im2[], double omega)
{
  int used[8] = { 0 };
  double worst = 0.0;
  size_t i, j;
  for (i = 0; i < m; i++)
    {
      double best = HUGE_VAL;
      size_t jb = 0;
      for (j = 0; j < m; j++)
        {
          double d = hypot (re1[i] - re2[j], wrap (im1[i] - im2[j], omega));
          if (!used[j] && d < best)
            {
              best = d;
              jb = j;
            }
        }
      used[jb] = 1;
      worst = fmax (worst, best);
    }
  return worst;
}

typedef struct
{
  double Om;
  int branch;       /* 0 lower, 1 middle, 2 upper */
  int unstable;     /* expected */
} point;

static const char *bname[] = { "lower", "middle", "upper" };

int
main (void)
{
  const point pts[] = {
    { 0.8, 0, 0 },  { 1.25, 0, 0 }, { 1.25, 1, 1 }, { 1.25, 2, 0 },
    { 1.6, 0, 0 },  { 1.6, 1, 1 },  { 1.6, 2, 0 },  { 2.0, 0, 0 },
    { 2.0, 1, 1 },  { 2.0, 2, 0 },  { 2.1, 1, 1 },  { 2.1, 2, 0 },
    { 2.6, 0, 0 },
  };
  const size_t npts = sizeof pts / sizeof pts[0];
  hb_system sys = fx_duffing_system ();
  cont_params par = cont_params_default ();
  flq_workspace *w;
  hb_model *hm;
  cont_model m;
  flq_result res;
  double p[NP], X[NX], Xsave[3][NX];
  double mua_re[3][2], mua_im[3][2];
  size_t i, j;
  int st;

  hm = hb_model_alloc (&sys, NH, 0, HB_ALL, &st);
  w = flq_workspace_alloc (1, NH, &st);
  if (!tap_ok (hm != NULL && w != NULL, "allocations"))
    return tap_done ();
  hb_model_cont (hm, &m);
  p[P_ZETA] = 0.01;
  p[P_BETA] = 1.0;
  p[P_F] = 0.1;

  for (i = 0; i < npts; i++)
    {
      double Om = pts[i].Om, are[2], aim[2], bre[2], bim[2], dab, dam, dbm;
      const char *bn = bname[pts[i].branch];
      int nr;
      p[P_OMEGA] = Om;
      nr = duf_guess (p, pts[i].branch, X);
      if (pts[i].branch == 1 && nr < 3)
        tap_diag ("Omega=%g: single-harmonic cubic has %d root(s)", Om, nr);
      st = cont_newton (&m, &par, X, p);
      if (!tap_ok (st == CONT_OK, "Omega=%g %s: HB solution (%s), A1 = %.10g",
                   Om, bn, cont_strerror (st), hypot (X[1], X[2])))
        continue;

      st = flq_hill_model (w, hm, X, p, FLQ_BOTH, 1e-7, &res);
      if (!tap_ok (st == CONT_OK, "Omega=%g %s: Hill (%s)", Om, bn,
                   cont_strerror (st)))
        continue;
      memcpy (are, res.re, sizeof are);
      memcpy (aim, res.im, sizeof aim);
      memcpy (bre, res.re_b, sizeof bre);
      memcpy (bim, res.im_b, sizeof bim);
      tap_ok (!res.disagree, "Omega=%g %s: criteria (a) and (b) agree", Om, bn);
      tap_ok ((res.nunstable > 0) == pts[i].unstable,
              "Omega=%g %s: %s by Hill (nunstable %d, max Re %.3g)", Om, bn,
              pts[i].unstable ? "unstable" : "stable", res.nunstable,
              res.max_re);
      tap_close (are[0] + are[1], -2.0 * p[P_ZETA], 1e-8,
                 "Omega=%g %s: Hill Liouville, sum Re lambda = -2 zeta", Om, bn);
      if (Om == 1.6 || Om == 2.0)
        {
          memcpy (Xsave[pts[i].branch], X, sizeof X);
          memcpy (mua_re[pts[i].branch], res.mu_re, 2 * sizeof (double));
          memcpy (mua_im[pts[i].branch], res.mu_im, 2 * sizeof (double));
        }
      if (pts[i].unstable)
        tap_ok (aim[0] == 0.0 && res.mu_re[0] > 1.0 && res.mu_im[0] == 0.0,
                "Omega=%g %s: the unstable multiplier is real, %.10g > 1", Om,
                bn, res.mu_re[0]);

      st = flq_monodromy (w, hm, X, p, 1e-12, 1e-7, &res);
      if (!tap_ok (st == CONT_OK, "Omega=%g %s: monodromy (%s)", Om, bn,
                   cont_strerror (st)))
        continue;
      dab = set_distance (2, are, aim, bre, bim, Om);
      dam = set_distance (2, are, aim, res.re, res.im, Om);
      dbm = set_distance (2, bre, bim, res.re, res.im, Om);
      tap_close (dab, 0.0, 1e-5, "Omega=%g %s: (a) = (b)", Om, bn);
      tap_close (dam, 0.0, 1e-5, "Omega=%g %s: (a) = monodromy", Om, bn);
      tap_close (dbm, 0.0, 1e-5, "Omega=%g %s: (b) = monodromy", Om, bn);
      tap_diag ("Omega=%g %s: lambda = %.12g%+.12gi, %.12g%+.12gi; "
                "|a-b| %.2g |a-mono| %.2g",
                Om, bn, are[0], aim[0], are[1], aim[1], dab, dam);
      tap_ok ((res.nunstable > 0) == pts[i].unstable,
              "Omega=%g %s: monodromy agrees on stability", Om, bn);
      tap_close (res.re[0] + res.re[1], -2.0 * p[P_ZETA], 1e-9,
                 "Omega=%g %s: monodromy Liouville", Om, bn);

      if (Om == 2.0)
        {
          /* flq_cont_stability, Hill and monodromy, on the saved points */
          flq_ctx ctx;
          double mre[2], mim[2];
          int nu = -1;
          ctx.hm = hm;
          ctx.w = w;
          ctx.tol = 1e-7;
          ctx.eps = 1e-12;
          ctx.disagreements = 0;
          for (j = 0; j < 2; j++)
            {
              ctx.method = j == 0 ? FLQ_BOTH : 0;
              st = flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx);
              tap_ok (st == CONT_OK && nu == pts[i].unstable
                          && ctx.disagreements == 0,
                      "Omega=2 %s: flq_cont_stability (%s) -> %d unstable", bn,
                      j == 0 ? "Hill" : "monodromy", nu);
            }
        }
    }

  /* Fold classification from the multipliers of coexisting solutions
   * (upper/lower meet the middle branch at the folds). */
  tap_ok (flq_classify (2, mua_re[2], mua_im[2], mua_re[1], mua_im[1], 1e-7)
              == CONT_EV_FOLD,
          "classify upper -> middle at Omega = 2: fold");
  tap_ok (flq_classify (2, mua_re[1], mua_im[1], mua_re[0], mua_im[0], 1e-7)
              == CONT_EV_FOLD,
          "classify middle -> lower at Omega = 2: fold");
  tap_ok (flq_classify (2, mua_re[0], mua_im[0], mua_re[2], mua_im[2], 1e-7)
              == CONT_EV_NONE,
          "classify lower -> upper: no change");

  /* The whole branch 0.5 -> 3 with the stepper calling flq_cont_stability;
   * (a), (b) and monodromy compared at every point. */
  {
    flq_ctx ctx;
    cont_stepper *s;
    cont_params cp = cont_params_default ();
    double worst_ab = 0.0, worst_am = 0.0;
    size_t npt = 0, nunst = 0, nchange = 0, nmono_fail = 0;
    int prev = -1, pst;
    ctx.hm = hm;
    ctx.w = w;
    ctx.method = FLQ_BOTH;
    ctx.tol = 1e-7;
    ctx.eps = 1e-12;
    ctx.disagreements = 0;
    m.stability = flq_cont_stability;
    m.nmu = 2;
    m.stab_params = &ctx;
    cp.ip = P_OMEGA;
    cp.lambda_min = 0.5;
    cp.lambda_max = 3.0;
    cp.stability = 1;
    cp.detect = CONT_DETECT_FOLD | CONT_DETECT_STAB;
    p[P_OMEGA] = 0.5;
    duf_guess (p, 0, X);
    s = cont_stepper_alloc (&m, &cp, &st);
    if (tap_ok (s != NULL, "stepper with flq_cont_stability"))
      {
        st = cont_stepper_init (s, X, p, +1);
        tap_ok (st == CONT_OK, "stepper init (%s)", cont_strerror (st));
        while (st == CONT_OK || st == CONT_POINT || st == CONT_EVENT)
          {
            const double *x = cont_stepper_x (s), *pp = cont_stepper_p (s);
            double are[2], aim[2], bre[2], bim[2], Om = pp[P_OMEGA];
            int nu = cont_stepper_nunstable (s);
            npt++;
            if (nu > 0)
              nunst++;
            if (prev >= 0 && (nu > 0) != (prev > 0))
              nchange++;
            prev = nu;
            pst = flq_hill_model (w, hm, x, pp, FLQ_BOTH, 1e-7, &res);
            if (pst == CONT_OK)
              {
                memcpy (are, res.re, sizeof are);
                memcpy (aim, res.im, sizeof aim);
                memcpy (bre, res.re_b, sizeof bre);
                memcpy (bim, res.im_b, sizeof bim);
                worst_ab = fmax (worst_ab,
                                 set_distance (2, are, aim, bre, bim, Om));
                pst = flq_monodromy (w, hm, x, pp, 1e-12, 1e-7, &res);
              }
            if (pst == CONT_OK)
              worst_am = fmax (worst_am, set_distance (2, are, aim, res.re,
                                                       res.im, Om));
            else
              nmono_fail++;
            st = cont_step (s);
          }
        tap_ok (st == CONT_DONE, "branch traced to Omega = 3 (%s), %zu points",
                cont_strerror (st), npt);
        tap_ok (nmono_fail == 0, "Hill and monodromy computed at every point");
        tap_close (worst_ab, 0.0, 1e-5,
                   "whole branch: (a) = (b) at every point (worst %.2g)",
                   worst_ab);
        tap_close (worst_am, 0.0, 1e-5,
                   "whole branch: (a) = monodromy at every point (worst %.2g)",
                   worst_am);
        tap_ok (ctx.disagreements == 0, "no disagreement flagged along the branch");
        tap_ok (nunst > 0 && nchange == 2,
                "stability changes exactly twice (%zu unstable points)", nunst);
        cont_stepper_free (s);
      }
  }

  flq_workspace_free (w);
  hb_model_free (hm);
  return tap_done ();
}
