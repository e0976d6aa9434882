/* tests/t_flq_errors.c -- argument checks and failure returns of flq_*.
 *
 * Every documented error of flq_workspace_alloc, flq_hill, flq_hill_model,
 * flq_monodromy, flq_cont_stability and flq_classify is provoked: NULL
 * and out-of-range arguments, mismatched plans and workspaces, singular
 * mass matrices, non-finite input, unsupported systems, failing model
 * callbacks (at the start and in the middle of an integration).  Also
 * the general (not block-diagonal) D2 path and synthetic fold / PD / NS /
 * unclear classifications. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "fixtures.h"
#include "tap.h"

enum { P_OMEGA = 0, P_ZETA, P_FAIL, NP };
#define NH 3
#define NX (2 * NH + 1)

/* P_FAIL selects a failure: 1 mck < 0, 2 mck > 0, 3 M = 0, 4 force < 0 for
 * theta > pi, 5 force derivative NaN, 6 force < 0 always. */
static int
e_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
       double K[], void *params)
{
  (void) ndof, (void) np, (void) params;
  if (p[P_FAIL] == 1.0)
    return -1;
  if (p[P_FAIL] == 2.0)
    return 1;
  M[0] = (p[P_FAIL] == 3.0) ? 0.0 : 1.0;
  C[0] = 2.0 * p[P_ZETA];
  K[0] = 1.0;
  return 0;
}

static int
e_force (size_t ndof, size_t nt, const double theta[], const double q[],
         const double qd[], size_t np, const double p[], double f[],
         double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) qd, (void) np, (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    {
      if (p[P_FAIL] == 6.0 || (p[P_FAIL] == 4.0 && theta[j] > M_PI))
        return -1;
      f[j] = 0.3 * q[j] * q[j] * q[j];
      if (df_dq)
        df_dq[j] = (p[P_FAIL] == 5.0 && nt == 1) ? NAN : 0.9 * q[j] * q[j];
    }
  return 0;
}

static int
e_excite (const hb_plan *hp, double omega, size_t np, const double p[],
          double Fex[], void *params)
{
  (void) omega, (void) np, (void) p, (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = 0.05;
  return 0;
}

static int
e_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
         const double p[], double F[], double dF_dX[], void *params)
{
  size_t i, n = hb_plan_size (hp);
  (void) X, (void) omega, (void) np, (void) p, (void) dF_dX, (void) params;
  for (i = 0; i < n; i++)
    F[i] = 0.0;
  return 0;
}

static hb_system
e_system (void)
{
  return fx_sdof (NP, e_mck, e_force, HB_JAC_LOCAL, e_excite);
}

static void
test_alloc (void)
{
  int st = 0;
  flq_workspace *w;
  tap_ok (flq_workspace_alloc (0, 3, &st) == NULL && st == CONT_EINVAL,
          "alloc: ndof = 0 -> EINVAL");
  tap_ok (flq_workspace_alloc (1, 0, &st) == NULL && st == CONT_EINVAL,
          "alloc: nh = 0 -> EINVAL");
  tap_ok (flq_workspace_alloc (5000, 1, &st) == NULL && st == CONT_EINVAL,
          "alloc: oversized set -> EINVAL");
  tap_ok (flq_workspace_alloc (SIZE_MAX / 2, SIZE_MAX / 2, &st) == NULL
              && st == CONT_EINVAL,
          "alloc: overflowing sizes -> EINVAL");
  tap_ok (flq_workspace_alloc (0, 3, NULL) == NULL, "alloc: status may be NULL");
  w = flq_workspace_alloc (2, 4, NULL);
  tap_ok (w != NULL, "alloc: 2 DOFs, 4 harmonics, status NULL");
  flq_workspace_free (w);
  flq_workspace_free (NULL);
  tap_ok (1, "free (NULL) is a no-op");
}

static void
test_hill (hb_model *hm, const double X[], double p[])
{
  flq_workspace *w = flq_workspace_alloc (1, NH, NULL), *w5;
  const hb_plan *hf = hb_model_full_plan (hm);
  hb_plan *podd = hb_plan_alloc (1, NH, 0, HB_ODD, NULL);
  hb_plan *p2 = hb_plan_alloc (2, NH, 0, HB_ALL, NULL);
  hb_plan *p5 = hb_plan_alloc (1, 5, 0, HB_ALL, NULL);
  const double *J, *D1, *D2;
  double Jb[NX * NX], D1b[NX * NX], D2b[NX * NX], S[NX * NX];
  double SJ[NX * NX], SD1[NX * NX], SD2[NX * NX], re0[2], im0[2];
  size_t nf, i, j, k;
  flq_result res;
  double w0 = p[P_OMEGA];

  hb_model_hill_matrices (hm, X, p, &J, &D1, &D2, &nf);
  memcpy (Jb, J, sizeof Jb);
  memcpy (D1b, D1, sizeof D1b);
  memcpy (D2b, D2, sizeof D2b);

  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, FLQ_BOTH, 1e-8, &res) == CONT_OK,
          "hill: valid call");
  memcpy (re0, res.re, sizeof re0);
  memcpy (im0, res.im, sizeof im0);
  tap_ok (flq_hill (NULL, hf, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: w NULL");
  tap_ok (flq_hill (w, NULL, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: plan NULL");
  tap_ok (flq_hill (w, hf, NULL, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: J NULL");
  tap_ok (flq_hill (w, hf, Jb, NULL, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: D1 NULL");
  tap_ok (flq_hill (w, hf, Jb, D1b, NULL, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: D2 NULL");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 1, 0, NULL) == CONT_EINVAL,
          "hill: res NULL");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, 0.0, 1, 0, &res) == CONT_EINVAL,
          "hill: omega = 0");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, -1.3, 1, 0, &res) == CONT_EINVAL,
          "hill: omega < 0");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, NAN, 1, 0, &res) == CONT_EINVAL,
          "hill: omega NaN");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, INFINITY, 1, 0, &res) == CONT_EINVAL,
          "hill: omega inf");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 0, 0, &res) == CONT_EINVAL,
          "hill: method 0");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 4, 0, &res) == CONT_EINVAL,
          "hill: method 4");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 1, -1e-3, &res) == CONT_EINVAL,
          "hill: tol < 0");
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 1, NAN, &res) == CONT_EINVAL,
          "hill: tol NaN");
  tap_ok (flq_hill (w, podd, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: HB_ODD plan (not the full set)");
  tap_ok (flq_hill (w, p2, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: plan with other ndof");
  tap_ok (flq_hill (w, p5, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_EINVAL,
          "hill: plan with other nh");
  Jb[3] = NAN;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 1, 0, &res) == CONT_ENAN,
          "hill: NaN in J -> ENAN");
  Jb[3] = J[3];
  D1b[7] = INFINITY;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 2, 0, &res) == CONT_ENAN,
          "hill: inf in D1 -> ENAN");
  D1b[7] = D1[7];
  D2b[2 * NX + 2] = 0.0;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 3, 0, &res) == CONT_ESING,
          "hill: singular block of D2 -> ESING");
  D2b[2 * NX + 2] = 1.0;
  D2b[0] = 0.0;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 3, 0, &res) == CONT_ESING,
          "hill: singular D2 on the mean (other parity) -> ESING");
  D2b[0] = 1.0;
  D2b[2 * NX + 2] = 1e-300;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 3, 0, &res) == CONT_ESING,
          "hill: negligible pivot of D2 -> ESING");
  for (i = 0; i < NX * NX; i++)
    D2b[i] = 1.0;
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 3, 0, &res) == CONT_ESING,
          "hill: singular dense D2 -> ESING");
  memset (D2b, 0, sizeof D2b);
  tap_ok (flq_hill (w, hf, Jb, D1b, D2b, w0, 3, 0, &res) == CONT_ESING,
          "hill: D2 = 0 -> ESING");

  /* General path: S (J + lambda D1 + lambda^2 D2) with a dense S has the
   * same eigenvalues and a D2 that is not block diagonal. */
  for (i = 0; i < NX; i++)
    for (j = 0; j < NX; j++)
      S[i * NX + j] = (i == j ? 2.0 : 0.0) + 0.1 / (1.0 + (double) (i + 2 * j));
  for (i = 0; i < NX; i++)
    for (j = 0; j < NX; j++)
      {
        double a = 0.0, b = 0.0, c = 0.0;
        for (k = 0; k < NX; k++)
          {
            a += S[i * NX + k] * J[k * NX + j];
            b += S[i * NX + k] * D1[k * NX + j];
            c += S[i * NX + k] * D2[k * NX + j];
          }
        SJ[i * NX + j] = a, SD1[i * NX + j] = b, SD2[i * NX + j] = c;
      }
  if (tap_ok (flq_hill (w, hf, SJ, SD1, SD2, w0, FLQ_BOTH, 1e-8, &res)
                  == CONT_OK,
              "hill: dense D2 (general LU path)"))
    tap_ok (fabs (res.re[0] - re0[0]) < 1e-9 && fabs (res.re[1] - re0[1]) < 1e-9
                && fabs (fabs (res.im[0]) - fabs (im0[0])) < 1e-9
                && !res.disagree,
            "hill: dense D2 gives the same exponents");

  /* flq_hill_model */
  w5 = flq_workspace_alloc (1, 5, NULL);
  tap_ok (flq_hill_model (NULL, hm, X, p, 1, 0, &res) == CONT_EINVAL,
          "hill_model: w NULL");
  tap_ok (flq_hill_model (w, NULL, X, p, 1, 0, &res) == CONT_EINVAL,
          "hill_model: model NULL");
  tap_ok (flq_hill_model (w, hm, NULL, p, 1, 0, &res) == CONT_EINVAL,
          "hill_model: X NULL");
  tap_ok (flq_hill_model (w, hm, X, NULL, 1, 0, &res) == CONT_EINVAL,
          "hill_model: p NULL");
  tap_ok (flq_hill_model (w, hm, X, p, 1, 0, NULL) == CONT_EINVAL,
          "hill_model: res NULL");
  tap_ok (flq_hill_model (w5, hm, X, p, 1, 0, &res) == CONT_EINVAL,
          "hill_model: workspace for another nh");
  tap_ok (flq_hill_model (w, hm, X, p, 9, 0, &res) == CONT_EINVAL,
          "hill_model: bad method");
  p[P_FAIL] = 1.0;
  tap_ok (flq_hill_model (w, hm, X, p, 1, 0, &res) < 0,
          "hill_model: mck < 0 -> negative status");
  p[P_FAIL] = 2.0;
  tap_ok (flq_hill_model (w, hm, X, p, 1, 0, &res) == CONT_EMODEL,
          "hill_model: mck > 0 -> EMODEL");
  p[P_FAIL] = 3.0;
  tap_ok (flq_hill_model (w, hm, X, p, 1, 0, &res) == CONT_ESING,
          "hill_model: M = 0 -> ESING");
  p[P_FAIL] = 0.0;

  flq_workspace_free (w5);
  flq_workspace_free (w);
  hb_plan_free (podd);
  hb_plan_free (p2);
  hb_plan_free (p5);
}

static void
test_monodromy (hb_model *hm, const double X[], double p[])
{
  flq_workspace *w = flq_workspace_alloc (1, NH, NULL);
  flq_workspace *w2 = flq_workspace_alloc (2, NH, NULL);
  hb_system sys = e_system ();
  hb_model *hfd, *hnone, *hdense, *hfree;
  flq_result res;
  double Xn[NX];

  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 1e-8, &res) == CONT_OK,
          "monodromy: valid call");
  tap_ok (flq_monodromy (NULL, hm, X, p, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: w NULL");
  tap_ok (flq_monodromy (w, NULL, X, p, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: model NULL");
  tap_ok (flq_monodromy (w, hm, NULL, p, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: X NULL");
  tap_ok (flq_monodromy (w, hm, X, NULL, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: p NULL");
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, NULL) == CONT_EINVAL,
          "monodromy: res NULL");
  tap_ok (flq_monodromy (w, hm, X, p, 0.0, 0, &res) == CONT_EINVAL,
          "monodromy: eps = 0");
  tap_ok (flq_monodromy (w, hm, X, p, 1.0, 0, &res) == CONT_EINVAL,
          "monodromy: eps = 1");
  tap_ok (flq_monodromy (w, hm, X, p, NAN, 0, &res) == CONT_EINVAL,
          "monodromy: eps NaN");
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, -1.0, &res) == CONT_EINVAL,
          "monodromy: tol < 0");
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, INFINITY, &res) == CONT_EINVAL,
          "monodromy: tol inf");
  tap_ok (flq_monodromy (w2, hm, X, p, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: workspace for another ndof");
  p[P_OMEGA] = -1.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_EINVAL,
          "monodromy: omega < 0");
  p[P_OMEGA] = 1.3;
  p[P_ZETA] = NAN;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_ENAN,
          "monodromy: NaN parameter -> ENAN");
  p[P_ZETA] = 0.02;
  memcpy (Xn, X, sizeof Xn);
  Xn[4] = NAN;
  tap_ok (flq_monodromy (w, hm, Xn, p, 1e-10, 0, &res) == CONT_ENAN,
          "monodromy: NaN in X -> ENAN");
  p[P_FAIL] = 1.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_EMODEL,
          "monodromy: mck < 0 -> EMODEL");
  p[P_FAIL] = 2.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_EMODEL,
          "monodromy: mck > 0 -> EMODEL");
  p[P_FAIL] = 3.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_ESING,
          "monodromy: M = 0 -> ESING");
  p[P_FAIL] = 4.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_EMODEL,
          "monodromy: force fails in mid-period -> EMODEL");
  p[P_FAIL] = 6.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_EMODEL,
          "monodromy: force fails at once -> EMODEL");
  p[P_FAIL] = 5.0;
  tap_ok (flq_monodromy (w, hm, X, p, 1e-10, 0, &res) == CONT_ENAN,
          "monodromy: NaN force derivative -> ENAN");
  p[P_FAIL] = 0.0;

  sys.fdres = e_fdres;
  hfd = hb_model_alloc (&sys, NH, 0, HB_ALL, NULL);
  sys.fdres = NULL;
  sys.force_jac = HB_JAC_NONE;
  hnone = hb_model_alloc (&sys, NH, 0, HB_ALL, NULL);
  sys.force_jac = HB_JAC_DENSE;
  hdense = hb_model_alloc (&sys, NH, 0, HB_ALL, NULL);
  sys.force = NULL;
  sys.force_jac = HB_JAC_NONE;
  hfree = hb_model_alloc (&sys, NH, 0, HB_ALL, NULL);
  tap_ok (flq_monodromy (w, hfd, X, p, 1e-10, 0, &res) == CONT_ENOTSUP,
          "monodromy: frequency-domain residual -> ENOTSUP");
  tap_ok (flq_monodromy (w, hnone, X, p, 1e-10, 0, &res) == CONT_ENOTSUP,
          "monodromy: force without derivatives -> ENOTSUP");
  tap_ok (flq_monodromy (w, hdense, X, p, 1e-10, 0, &res) == CONT_ENOTSUP,
          "monodromy: hysteretic (dense) force -> ENOTSUP");
  tap_ok (flq_monodromy (w, hfree, X, p, 1e-10, 0, &res) == CONT_OK
              && res.nexp == 2 && fabs (res.re[0] + p[P_ZETA]) < 1e-9,
          "monodromy: no force at all is supported (Re = -zeta)");
  hb_model_free (hfd);
  hb_model_free (hnone);
  hb_model_free (hdense);
  hb_model_free (hfree);
  flq_workspace_free (w);
  flq_workspace_free (w2);
}

static void
test_cont_stability (hb_model *hm, const double X[], double p[])
{
  flq_ctx ctx;
  double mre[2], mim[2];
  int nu;
  ctx.hm = hm;
  ctx.w = flq_workspace_alloc (1, NH, NULL);
  ctx.method = FLQ_IMAG;
  ctx.tol = 1e-8;
  ctx.eps = 1e-10;
  ctx.disagreements = 0;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_OK && nu == 0,
          "cont_stability: valid call");
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, NULL)
              == CONT_EINVAL,
          "cont_stability: ctx NULL");
  tap_ok (flq_cont_stability (NX, NULL, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: x NULL");
  tap_ok (flq_cont_stability (NX, X, NP, NULL, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: p NULL");
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, NULL, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: mu_re NULL");
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, NULL, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: mu_im NULL");
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, NULL, &ctx)
              == CONT_EINVAL,
          "cont_stability: nunstable NULL");
  tap_ok (flq_cont_stability (NX + 1, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: wrong n");
  tap_ok (flq_cont_stability (NX, X, NP - 1, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: wrong np");
  ctx.method = 8;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: bad method");
  ctx.method = 0;
  ctx.eps = 0.0;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: monodromy with eps = 0");
  ctx.eps = 1e-10;
  p[P_FAIL] = 4.0;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EMODEL,
          "cont_stability: failing force propagates EMODEL");
  p[P_FAIL] = 0.0;
  flq_workspace_free (ctx.w);
  ctx.w = NULL;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: workspace NULL");
  ctx.hm = NULL;
  tap_ok (flq_cont_stability (NX, X, NP, p, NULL, mre, mim, &nu, &ctx)
              == CONT_EINVAL,
          "cont_stability: model NULL");
}

static void
test_classify (void)
{
  const double c = cos (0.7), s = sin (0.7);
  double a_re[2] = { 0.98, 0.4 }, a_im[2] = { 0.0, 0.0 };
  double b_re[2] = { 1.03, 0.4 }, b_im[2] = { 0.0, 0.0 };
  double ns0_re[2] = { 0.99 * c, 0.99 * c }, ns0_im[2] = { 0.99 * s, -0.99 * s };
  double ns1_re[2] = { 1.02 * c, 1.02 * c }, ns1_im[2] = { 1.02 * s, -1.02 * s };
  double pd0_re[2] = { -0.97, 0.2 }, pd1_re[2] = { -1.04, 0.2 };
  double mx0_re[2] = { 0.95, -0.95 }, mx1_re[2] = { 1.05, -1.05 };
  double od_re[2] = { 1.02 * c, 0.5 }, od_im[2] = { 1.02 * s, 0.0 };
  double z[2] = { 0.0, 0.0 };

  tap_ok (flq_classify (2, a_re, a_im, b_re, b_im, 1e-8) == CONT_EV_FOLD,
          "classify: real multiplier through +1 -> fold");
  tap_ok (flq_classify (2, b_re, b_im, a_re, a_im, 1e-8) == CONT_EV_FOLD,
          "classify: back inside through +1 -> fold");
  tap_ok (flq_classify (2, pd0_re, z, pd1_re, z, 1e-8) == CONT_EV_PD,
          "classify: real multiplier through -1 -> PD");
  tap_ok (flq_classify (2, ns0_re, ns0_im, ns1_re, ns1_im, 1e-8) == CONT_EV_NS,
          "classify: complex pair through |mu| = 1 -> NS");
  tap_ok (flq_classify (2, ns1_re, ns1_im, ns0_re, ns0_im, 1e-8) == CONT_EV_NS,
          "classify: complex pair back inside -> NS");
  tap_ok (flq_classify (2, a_re, a_im, a_re, a_im, 1e-8) == CONT_EV_NONE,
          "classify: same count -> none");
  tap_ok (flq_classify (2, a_re, a_im, b_re, b_im, 0.1) == CONT_EV_NONE,
          "classify: change within tol -> none");
  tap_ok (flq_classify (2, mx0_re, z, mx1_re, z, 1e-8) == CONT_EV_STAB,
          "classify: +1 and -1 at once -> unclear (stab)");
  tap_ok (flq_classify (2, a_re, a_im, od_re, od_im, 1e-8) == CONT_EV_STAB,
          "classify: one complex multiplier alone -> unclear (stab)");
  tap_ok (flq_classify (0, a_re, a_im, b_re, b_im, 1e-8) == CONT_EV_NONE,
          "classify: m = 0 -> none");
  tap_ok (flq_classify (2, NULL, a_im, b_re, b_im, 1e-8) == CONT_EV_NONE
              && flq_classify (2, a_re, NULL, b_re, b_im, 1e-8) == CONT_EV_NONE
              && flq_classify (2, a_re, a_im, NULL, b_im, 1e-8) == CONT_EV_NONE
              && flq_classify (2, a_re, a_im, b_re, NULL, 1e-8) == CONT_EV_NONE,
          "classify: NULL arrays -> none");
  tap_ok (flq_classify (2, a_re, a_im, b_re, b_im, NAN) == CONT_EV_FOLD,
          "classify: NaN tol taken as 0");
}

int
main (void)
{
  hb_system sys = e_system ();
  cont_params par = cont_params_default ();
  hb_model *hm;
  cont_model m;
  double X[NX] = { 0 }, p[NP];
  int st;

  hm = hb_model_alloc (&sys, NH, 0, HB_ALL, &st);
  if (!tap_ok (hm != NULL, "model"))
    return tap_done ();
  hb_model_cont (hm, &m);
  p[P_OMEGA] = 1.3;
  p[P_ZETA] = 0.02;
  p[P_FAIL] = 0.0;
  st = cont_newton (&m, &par, X, p);
  tap_ok (st == CONT_OK, "HB solution (%s)", cont_strerror (st));

  test_alloc ();
  test_hill (hm, X, p);
  test_monodromy (hm, X, p);
  test_cont_stability (hm, X, p);
  test_classify ();
  hb_model_free (hm);
  return tap_done ();
}
