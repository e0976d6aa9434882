/* tests/t_nsys_loss.c -- the loss matrix Hs of n-DOF systems as a
 * frequency-domain term (fdres) plus Hill's equivalent viscous D1 term
 * (hill_d1).
 *
 * 1. Old = new: the former period-wide time-domain operator
 *      f_Hs(theta_j) = Hs sum_l c(theta_j - theta_l) q'(theta_l),
 *      c(d) = sum_{k=1}^{(nt-1)/2} 2 cos(k d) / (nt k |Omega|),
 *    computed here from that formula and projected with hb_from_time,
 *    added to the residual of the same system without Hs, equals the new
 *    residual to 1e-12 (HB_ALL and HB_ODD, both signs of Omega, with a
 *    cubic element, whose force stays HB_JAC_LOCAL); so do the Jacobian
 *    (columns of the operator on the basis functions, q' = Omega dq/dtheta)
 *    and Hill's D1 (the Galerkin projection of the operator on q').
 * 2. Hill exponents of the linear 2-DOF system
 *      M q'' + C q' + K q + Hs[q] = F cos(W t)
 *    equal the closed-form roots s = lambda - i k W of
 *      det(lambda^2 M + lambda (C + Hs / (|k| W)) + K) = 0   (k != 0),
 *      det(lambda^2 M + lambda C + K) = 0                    (k = 0),
 *    (those of the equivalent viscous system at harmonic k; quartic in
 *    lambda by gsl_poly_complex_solve), the 2 ndof of smallest |Im s|
 *    over k = -nh..nh, to 1e-8, and all are stable; HB_ODD on the
 *    embedded full set gives the same.  Negative control: without
 *    hill_d1 (Hs in J only) Hill solves the non-causal blocks
 *    (s + ikW)^2 M + (s + ikW) C + K + i sgn(k) Hs, whose selected
 *    exponents differ (their anti-damped roots, Re s > 0, sit at
 *    |Im s| = omega_n + |k| W and are not selected in this linear case).
 * 3. Hysteretic systems: default nt_min by the 64 MB budget of the dense
 *    AFT Jacobian (1024 for 1 and 2 DOFs, 256 for 6), nsys_check_samples
 *    refuses nt beyond 1 GB with the message, and so does the force.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include "tap.h"
#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "iso.h"
#include "nsys.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double Mm[4] = { 1.0, 0.0, 0.0, 0.5 };
static const double Cm[4] = { 0.03, -0.01, -0.01, 0.01 };
static const double Km[4] = { 1.8, -0.8, -0.8, 0.8 };
static const double Hm[4] = { 0.06, -0.02, -0.02, 0.03 };

/* The 2-DOF system (Hs if with_hs, a cubic spring between x1 and x2 if
 * with_elem, force 0.05 cos on x2). */
static nsys *
make_sys (int with_hs, int with_elem)
{
  nsys *S = nsys_alloc (2, with_elem ? 1 : 0, 1, 0);
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x1");
  strcpy (S->dof_names[1], "x2");
  memcpy (S->M, Mm, sizeof Mm);
  memcpy (S->C, Cm, sizeof Cm);
  memcpy (S->K, Km, sizeof Km);
  if (with_hs)
    {
      S->Hs = malloc (sizeof Hm);
      if (S->Hs == NULL)
        {
          nsys_free (S);
          return NULL;
        }
      memcpy (S->Hs, Hm, sizeof Hm);
    }
  S->force[0].dof = 1;
  S->force[0].amp = nsys_value_literal (0.05);
  S->force[0].form = NSYS_COS;
  S->w_out[1] = 1.0;
  if (with_elem)
    {
      nsys_element *e = &S->elem[0];
      e->kind = NSYS_POLY_SPRING;
      e->w[0] = -1.0;
      e->w[1] = 1.0;
      if (nsys_element_poly (e, 1) != CONT_OK)
        {
          nsys_free (S);
          return NULL;
        }
      e->powers[0] = 3;
      e->coef[0] = nsys_value_literal (0.5);
    }
  return S;
}

/* The old operator on velocity samples v[j*2 + i] (nt samples): f = Hs
 * (c * v) with the circular convolution of the header comment. */
static void
old_loss (size_t nt, double Om, const double v[], double f[])
{
  size_t K = (nt - 1) / 2, j, l, k, i, m;
  double h = 2.0 * M_PI / (double) nt;
  for (j = 0; j < nt; j++)
    {
      double g[2] = { 0.0, 0.0 };
      for (l = 0; l < nt; l++)
        {
          double c = 0.0;
          for (k = 1; k <= K; k++)
            c += 2.0 * cos ((double) k * h * ((double) j - (double) l))
                 / ((double) nt * (double) k * fabs (Om));
          for (m = 0; m < 2; m++)
            g[m] += c * v[l * 2 + m];
        }
      for (i = 0; i < 2; i++)
        f[j * 2 + i] = Hm[i * 2 + 0] * g[0] + Hm[i * 2 + 1] * g[1];
    }
}

static double
maxdiff (size_t n, const double a[], const double b[])
{
  size_t i;
  double e = 0.0;
  for (i = 0; i < n; i++)
    if (!(fabs (a[i] - b[i]) <= e))
      e = isnan (a[i] - b[i]) ? INFINITY : fabs (a[i] - b[i]);
  return e;
}

/* Part 1 on one harmonic set and Omega. */
static void
check_old_new (unsigned flags, double Om)
{
  nsys *S = make_sys (1, 1), *S0 = make_sys (0, 1);
  hb_system s1, s0;
  hb_model *h1 = NULL, *h0 = NULL;
  const hb_plan *hp, *hf;
  double *X = NULL, *R1 = NULL, *R0 = NULL, *q = NULL, *dq = NULL,
         *f = NULL, *F = NULL, *J0 = NULL, *D1n = NULL,
         *Xf = NULL;
  double p[1], eR = INFINITY, eJ = INFINITY, eD = INFINITY;
  size_t n, nf, nt, i, c;
  const char *set = flags == HB_ODD ? "odd" : "all";
  int st = -1;
  p[0] = Om;
  if (S == NULL || S0 == NULL || nsys_hb_system (S, &s1) != CONT_OK
      || nsys_hb_system (S0, &s0) != CONT_OK)
    goto done;
  tap_ok (s1.force_jac == HB_JAC_LOCAL && s1.fdres != NULL && s1.fdres_jac
              && s1.hill_d1 != NULL && s0.fdres == NULL && s0.hill_d1 == NULL,
          "H %s, Omega %g: smooth element + Hs: LOCAL force Jacobian, Hs as "
          "fdres with Jacobian and hill_d1", set, Om);
  h1 = hb_model_alloc (&s1, 5, 32, flags, &st);
  h0 = hb_model_alloc (&s0, 5, 32, flags, &st);
  if (h1 == NULL || h0 == NULL)
    goto done;
  hp = hb_model_plan (h1);
  hf = hb_model_full_plan (h1);
  n = hb_plan_size (hp);
  nf = hb_plan_size (hf);
  nt = hb_plan_nt (hp);
  X = calloc (n, sizeof *X);
  R1 = calloc (n, sizeof *R1);
  R0 = calloc (n, sizeof *R0);
  q = calloc (2 * nt, sizeof *q);
  dq = calloc (2 * nt, sizeof *dq);
  f = calloc (2 * nt, sizeof *f);
  F = calloc (nf, sizeof *F);
  J0 = calloc (nf * nf, sizeof *J0);
  D1n = calloc (nf * nf, sizeof *D1n);
  Xf = calloc (nf, sizeof *Xf);
  if (!X || !R1 || !R0 || !q || !dq || !f || !F || !J0 || !D1n || !Xf)
    goto done;
  for (i = 0; i < n; i++)
    X[i] = 0.3 * sin (1.7 * (double) i + 0.4) / (1.0 + (double) (i / 2));
  /* residuals: new vs no-Hs + projected old operator */
  if (hb_model_residual (h1, X, p, R1) != 0
      || hb_model_residual (h0, X, p, R0) != 0)
    goto done;
  hb_to_time (hp, X, q, dq);
  for (i = 0; i < 2 * nt; i++)
    dq[i] *= Om;
  old_loss (nt, Om, dq, f);
  hb_from_time (hp, f, F);
  for (i = 0; i < n; i++)
    R0[i] += F[i];
  eR = maxdiff (n, R1, R0);
  /* Jacobians and D1 on the full set (Hill matrices): J_old = J_0 +
   * operator on Omega dE, D1_old = D1_0 + operator on E */
  {
    const double *Jh, *D1h, *D2h;
    size_t nn;
    if (hb_model_hill_matrices (h0, X, p, &Jh, &D1h, &D2h, &nn) != 0
        || nn != nf)
      goto done;
    memcpy (J0, Jh, nf * nf * sizeof *J0);
    memcpy (D1n, D1h, nf * nf * sizeof *D1n);
    for (c = 0; c < nf; c++)
      {
        double *e = Xf; /* the unit vector of column c */
        size_t r;
        for (i = 0; i < nf; i++)
          e[i] = i == c ? 1.0 : 0.0;
        hb_to_time (hf, e, q, dq);
        for (i = 0; i < 2 * nt; i++)
          dq[i] *= Om;
        old_loss (nt, Om, dq, f);
        hb_from_time (hf, f, F);
        for (r = 0; r < nf; r++)
          J0[r * nf + c] += F[r];
        old_loss (nt, Om, q, f); /* Galerkin: q' along the basis E */
        hb_from_time (hf, f, F);
        for (r = 0; r < nf; r++)
          D1n[r * nf + c] += F[r];
      }
    if (hb_model_hill_matrices (h1, X, p, &Jh, &D1h, &D2h, &nn) != 0
        || nn != nf)
      goto done;
    eJ = maxdiff (nf * nf, Jh, J0);
    eD = maxdiff (nf * nf, D1h, D1n);
  }
done:
  tap_ok (eR < 1e-12,
          "H %s, Omega %g: residual (fdres) = old time-domain loss operator "
          "(max diff %.2e)", set, Om, eR);
  tap_ok (eJ < 1e-12,
          "H %s, Omega %g: Hill J = old dense chain rule (max diff %.2e)", set,
          Om, eJ);
  tap_ok (eD < 1e-12,
          "H %s, Omega %g: Hill D1 = old Galerkin of df/dq' (Hs/(k|W|) per "
          "harmonic; max diff %.2e)", set, Om, eD);
  free (X);
  free (R1);
  free (R0);
  free (q);
  free (dq);
  free (f);
  free (F);
  free (J0);
  free (D1n);
  free (Xf);
  hb_model_free (h1);
  hb_model_free (h0);
  nsys_free (S);
  nsys_free (S0);
}

/* Roots lambda of det(lambda^2 M + lambda Ce + K) for 2x2 matrices. */
static int
quartic_roots (const double Ce[4], double complex lam[4])
{
  /* a_ij(lambda) = m_ij l^2 + c_ij l + k_ij; det = a11 a22 - a12 a21 */
  double a[5] = { 0, 0, 0, 0, 0 }, z[8];
  const double *m = Mm, *k = Km;
  size_t i, j;
  gsl_poly_complex_workspace *w;
  int st;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      {
        double p11[3] = { k[0], Ce[0], m[0] }, p22[3] = { k[3], Ce[3], m[3] };
        double p12[3] = { k[1], Ce[1], m[1] }, p21[3] = { k[2], Ce[2], m[2] };
        a[i + j] += p11[i] * p22[j] - p12[i] * p21[j];
      }
  w = gsl_poly_complex_workspace_alloc (5);
  if (w == NULL)
    return -1;
  st = gsl_poly_complex_solve (a, 5, w, z);
  gsl_poly_complex_workspace_free (w);
  for (i = 0; i < 4; i++)
    lam[i] = z[2 * i] + I * z[2 * i + 1];
  return st;
}

/* x reduced to (-w/2, w/2] */
static double
wrap (double x, double w)
{
  return x - w * nearbyint (x / w);
}

/* Part 2 at W on a plan (nh, flags); nohill: hill_d1 removed. */
static void
check_hill (double W, size_t nh, unsigned flags, int nohill)
{
  nsys *S = make_sys (1, 0);
  hb_system sys;
  hb_model *hm = NULL;
  flq_workspace *fw = NULL;
  flq_result res;
  double complex ref[4 * 64];
  double *X = NULL, p[1], err = INFINITY;
  size_t nref = 0, i, j;
  int kk, st = -1, used[4] = { 0, 0, 0, 0 }, nbad = 0;
  const char *set = flags == HB_ODD ? "odd" : "all";
  p[0] = W;
  memset (&res, 0, sizeof res);
  if (S == NULL || nsys_hb_system (S, &sys) != CONT_OK)
    goto done;
  if (nohill)
    sys.hill_d1 = NULL;
  hm = hb_model_alloc (&sys, nh, 0, flags, &st);
  fw = flq_workspace_alloc (2, nh, &st);
  if (hm == NULL || fw == NULL)
    goto done;
  X = calloc (hb_plan_size (hb_model_plan (hm)), sizeof *X);
  if (X == NULL
      || nsys_linear_guess (S, hb_model_plan (hm), p, X) != CONT_OK)
    goto done;
  st = flq_hill_model (fw, hm, X, p, FLQ_IMAG, 1e-9, &res);
  if (st != CONT_OK || res.nexp != 4)
    goto done;
  /* closed-form spectrum, harmonics -nh..nh */
  for (kk = -(int) nh; kk <= (int) nh; kk++)
    {
      double Ce[4];
      double complex lam[4];
      for (i = 0; i < 4; i++)
        Ce[i] = Cm[i] + (kk == 0 ? 0.0 : Hm[i] / (fabs ((double) kk) * W));
      if (quartic_roots (Ce, lam) != GSL_SUCCESS)
        goto done;
      for (i = 0; i < 4; i++)
        ref[nref++] = lam[i] - I * (double) kk * W;
    }
  /* the four of smallest |Im| (selection sort) */
  for (i = 0; i < 4; i++)
    for (j = i + 1; j < nref; j++)
      if (fabs (cimag (ref[j])) < fabs (cimag (ref[i])))
        {
          double complex t = ref[i];
          ref[i] = ref[j];
          ref[j] = t;
        }
  err = 0.0;
  for (i = 0; i < 4; i++)
    {
      double best = INFINITY;
      int bj = -1;
      for (j = 0; j < 4; j++)
        {
          double d = hypot (res.re[j] - creal (ref[i]),
                            wrap (res.im[j] - cimag (ref[i]), W));
          if (!used[j] && d < best)
            {
              best = d;
              bj = (int) j;
            }
        }
      if (bj < 0)
        {
          err = INFINITY;
          break;
        }
      used[bj] = 1;
      if (best > err)
        err = best;
      if (!(creal (ref[i]) < 0.0))
        nbad++;
    }
done:
  if (!nohill)
    {
      tap_ok (err < 1e-8,
              "W %g, H %zu %s: Hill exponents = roots of det((s+ikW)^2 M + "
              "(s+ikW)(C + Hs/(|k|W)) + K) (max diff %.2e)", W, nh, set, err);
      tap_ok (st == CONT_OK && res.nunstable == 0 && res.max_re < 0.0
                  && nbad == 0,
              "W %g, H %zu %s: stable (max Re %.3e)", W, nh, set,
              res.max_re);
    }
  else
    tap_ok (st == CONT_OK && err > 1e-3 && isfinite (err),
            "W %g, H %zu %s, Hs in J only (no hill_d1): the exponents differ "
            "from the equivalent viscous roots (max diff %.2e)", W, nh, set,
            err);
  free (X);
  flq_workspace_free (fw);
  hb_model_free (hm);
  nsys_free (S);
}

/* Part 3: memory budget of the dense AFT Jacobian of hysteretic systems
 * (2 (ndof nt)^2 doubles): default nt_min 1024 for 1 and 2 DOFs, 256
 * for 6; nt beyond 1 GB refused with a message, also by the force. */
static void
check_budget (void)
{
  size_t nd[3] = { 1, 2, 6 }, want[3] = { 1024, 1024, 256 }, i, j;
  char err[256];
  for (i = 0; i < 3; i++)
    {
      nsys *S = nsys_alloc (nd[i], 1, 1, 0);
      iso_model_type *T = NULL;
      double dense_mb = 0.0;
      int st1 = -1, st2 = -1, st3 = -1;
      if (S != NULL)
        {
          nsys_element *e = &S->elem[0];
          for (j = 0; j < nd[i]; j++)
            S->K[j * nd[i] + j] = 1.0;
          S->force[0].dof = 0;
          S->force[0].amp = nsys_value_literal (0.1);
          S->w_out[0] = 1.0;
          e->kind = NSYS_JENKINS;
          e->w[0] = 1.0;
          e->k = nsys_value_literal (1.0);
          e->fs = nsys_value_literal (0.05);
          T = nsys_model_type (S, err, sizeof err);
          st1 = nsys_check_samples (S, want[i], err, sizeof err);
          st2 = nsys_check_samples (S, 16384 / nd[i], err, sizeof err);
          dense_mb = (double) nd[i] * (double) (16384 / nd[i]);
          dense_mb = 16.0 * dense_mb * dense_mb / 1048576.0;
        }
      tap_ok (T != NULL && T->default_nt_min == want[i],
              "%zu-DOF Jenkins system: default nt_min %zu (want %zu)", nd[i],
              T ? T->default_nt_min : 0, want[i]);
      {
        char msg[256];
        snprintf (msg, sizeof msg,
                  "--samples %zu needs %.0f MB for the dense Jacobian of a "
                  "hysteretic %zu-DOF system; use --samples <= %zu",
                  16384 / nd[i], dense_mb, nd[i], 8192 / nd[i]);
        tap_ok (st1 == CONT_OK && st2 == ISO_EPARAM
                    && strcmp (err, msg) == 0,
                "%zu-DOF: nt %zu accepted, %zu refused (%s)", nd[i], want[i],
                16384 / nd[i], err);
      }
      if (T != NULL && nd[i] == 6)
        {
          /* the hysteretic element is a frequency-domain term with a
           * per-element Jacobian: nt 2048 on 6 DOFs needs no dense
           * (6 nt)^2 matrix (2304 MB before) */
          hb_system sys;
          hb_model *hm = NULL;
          double p[1] = { 1.0 }, *X = NULL, *J = NULL;
          memset (&sys, 0, sizeof sys);
          if (nsys_hb_system (S, &sys) == CONT_OK)
            hm = hb_model_alloc (&sys, 3, 2048, HB_ALL, &st3);
          if (hm != NULL)
            {
              size_t n = hb_plan_size (hb_model_plan (hm));
              X = calloc (n + n * n, sizeof *X);
              if (X != NULL)
                {
                  J = X + n;
                  X[hb_plan_index (hb_model_plan (hm), 1, HB_COS, 0)] = 0.3;
                  st3 = hb_model_jacobian (hm, X, p, 0, J, NULL);
                }
            }
          tap_ok (st3 == CONT_OK && sys.force == NULL && sys.fdres != NULL
                      && J != NULL && isfinite (J[0]),
                  "6-DOF Jenkins at nt 2048: frequency-domain term, "
                  "Jacobian without the dense (6 nt)^2 matrix (%d)", st3);
          free (X);
          hb_model_free (hm);
        }
      nsys_model_type_free (T);
      nsys_free (S);
    }
}

int
main (void)
{
  static const double Ws[] = { 0.62, 1.2, 2.1, 4.0 };
  size_t i;
  check_old_new (HB_ALL, 0.9);
  check_old_new (HB_ALL, -1.3);
  check_old_new (HB_ODD, 1.7);
  for (i = 0; i < sizeof Ws / sizeof Ws[0]; i++)
    check_hill (Ws[i], 4, HB_ALL, 0);
  check_hill (1.2, 5, HB_ODD, 0);
  check_hill (1.2, 4, HB_ALL, 1);
  check_budget ();
  return tap_done ();
}
