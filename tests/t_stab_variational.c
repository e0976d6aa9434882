/* tests/t_stab_variational.c -- stability from the variational equation
 * (doc/methods.md, "Stability from the variational equation"):
 *   - Duffing and qzs, H = 15: the FRF with the variational method has the
 *     same folds, stability events (types) and unstable ranges as with
 *     Hill (Omega to 1e-4 relative), and at every stored point of the
 *     Hill trace away from an event both give the same stable flag;
 *   - fixed-free chains of 2, 5, 10, 20 and 50 DOFs with cubic links and
 *     1 % modal damping (examples/systems/chain.py): at points of the H = 7
 *     branch, stable and unstable, the variational verdict equals a
 *     brute-force time integration (the orbit perturbed along every state
 *     direction at once, the period map's steps |y(kT) - y((k-1)T)| over
 *     periods 41-60 against 21-40: growth = unstable);
 *   - the 20-DOF chain at H = 7: the peak, where Hill's truncated matrix
 *     shows spurious Neimark-Sacker exponents, is stable, as integrated;
 *     the trace with Hill reports the disagreement (stability_disagreements).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "flq.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"
#include "chain_fixture.h"
#include "td.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- Duffing / qzs: the variational method against Hill ---------------- */

static iso_frf_result *
trace_model (const iso_model *m, int stab, size_t nh, double w0, double w1,
             iso_frf **fo)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  int st;
  fp.nh = nh;
  fp.stability = stab;
  fp.store_coeffs = 1;
  fp.omega_start = w0;
  fp.omega_end = w1;
  f = iso_frf_alloc (m, &fp, &st);
  if (f == NULL)
    return NULL;
  iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  *fo = f;
  return r;
}

static int
near_event (const iso_frf_result *r, size_t i)
{
  size_t j;
  for (j = (i > 2 ? i - 2 : 0); j <= i + 2 && j < r->npoints; j++)
    if (r->event[j] != CONT_EV_NONE && r->event[j] != CONT_EV_USER)
      return 1;
  return 0;
}

static void
against_hill (const char *name, const char *preset, const char *set,
              double w0, double w1)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  iso_frf *fh = NULL, *fv = NULL;
  iso_frf_result *rh, *rv;
  size_t i, nbad = 0, nchk = 0, nbh = 0, nbv = 0;
  if (!tap_ok (m != NULL && (!preset || iso_model_preset (m, preset) == 0)
                   && (!set || iso_model_set_str (m, set) == 0)
                   && iso_model_build (m) == CONT_OK,
               "%s builds", name))
    {
      iso_model_free (m);
      return;
    }
  rh = trace_model (m, ISO_FRF_STAB_HILL, 15, w0, w1, &fh);
  rv = trace_model (m, ISO_FRF_STAB_VARIATIONAL, 15, w0, w1, &fv);
  if (!tap_ok (rh && rv && rh->status == CONT_OK && rv->status == CONT_OK,
               "%s H 15: Hill and variational traces cover the range", name))
    goto out;
  tap_ok (rv->stab_used == ISO_FRF_STAB_VARIATIONAL,
          "%s: the variational method applies", name);
  tap_ok (rh->nfolds == rv->nfolds, "%s: folds %zu (Hill) and %zu", name,
          rh->nfolds, rv->nfolds);
  for (i = 0; i < rh->nbif; i++)
    nbh += rh->bif[i].type != CONT_EV_USER;
  for (i = 0; i < rv->nbif; i++)
    nbv += rv->bif[i].type != CONT_EV_USER;
  tap_ok (nbh == nbv, "%s: stability events %zu (Hill) and %zu", name, nbh,
          nbv);
  for (i = 0; i < rh->nbif && i < rv->nbif; i++)
    tap_ok (rh->bif[i].type == rv->bif[i].type
                && fabs (rh->bif[i].omega - rv->bif[i].omega)
                       <= 1e-4 * rh->bif[i].omega,
            "%s: event %zu type %d at %.8f (Hill), %d at %.8f", name, i,
            rh->bif[i].type, rh->bif[i].omega, rv->bif[i].type,
            rv->bif[i].omega);
  tap_ok (rh->nunstable == rv->nunstable && rh->nunstable > 0,
          "%s: %zu unstable ranges (Hill), %zu", name, rh->nunstable,
          rv->nunstable);
  for (i = 0; i < 2 * rh->nunstable && i < 2 * rv->nunstable; i++)
    tap_ok (fabs (rh->unstable[i] - rv->unstable[i])
                <= 1e-4 * rh->unstable[i],
            "%s: unstable bound %.8f (Hill) and %.8f", name, rh->unstable[i],
            rv->unstable[i]);
  for (i = 0; i < rh->npoints; i++)
    {
      iso_output o;
      int sv = -1;
      double p[64];
      size_t np = iso_model_np (m);
      if (near_event (rh, i) || np > 64)
        continue;
      memcpy (p, iso_model_p (m), np * sizeof *p);
      p[0] = rh->omega[i];
      if (iso_frf_point (fv, rh->X + i * rh->ncoef, p, &o, &sv) != CONT_OK
          || sv != rh->stable[i])
        nbad++;
      nchk++;
    }
  tap_ok (nbad == 0 && nchk > 50,
          "%s: same stable flag at %zu of %zu points of the Hill trace", name,
          nchk - nbad, nchk);
out:
  iso_frf_result_free (rh);
  iso_frf_result_free (rv);
  iso_frf_free (fh);
  iso_frf_free (fv);
  iso_model_free (m);
}

/* ---- chains ------------------------------------------------------------- */


/* The same chain as a bare hb_system for the time integration (force
 * and tangent in O(n), where the general system's cost O(n^2) per element
 * would make 50 DOFs slow): p = (Omega, k3, F). */
typedef struct
{
  const nsys *S;
} chain_sys;

static int
chain_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
           double K[], void *params)
{
  const chain_sys *cs = params;
  (void) np;
  (void) p;
  memcpy (M, cs->S->M, ndof * ndof * sizeof *M);
  memcpy (C, cs->S->C, ndof * ndof * sizeof *C);
  memcpy (K, cs->S->K, ndof * ndof * sizeof *K);
  return 0;
}

static int
chain_force (size_t n, size_t nt, const double theta[], const double q[],
             const double qd[], size_t np, const double p[], double f[],
             double df_dq[], double df_dqd[], void *params)
{
  size_t j, i;
  (void) theta;
  (void) qd;
  (void) np;
  (void) params;
  (void) df_dqd;
  for (j = 0; j < nt; j++)
    {
      const double *x = q + j * n;
      double *fj = f + j * n, *J = df_dq ? df_dq + j * n * n : NULL;
      memset (fj, 0, n * sizeof *fj);
      for (i = 0; i < n; i++)
        {
          double r = x[i] - (i > 0 ? x[i - 1] : 0.0);
          double fe = p[1] * r * r * r, ke = 3.0 * p[1] * r * r;
          fj[i] += fe;
          if (J)
            J[i * n + i] += ke;
          if (i > 0)
            {
              fj[i - 1] -= fe;
              if (J)
                {
                  J[(i - 1) * n + i - 1] += ke;
                  J[i * n + i - 1] -= ke;
                  J[(i - 1) * n + i] -= ke;
                }
            }
        }
    }
  return 0;
}

static int
chain_excite (const hb_plan *hp, double omega, size_t np, const double p[],
              double Fex[], void *params)
{
  (void) omega;
  (void) np;
  (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, hb_plan_ndof (hp) - 1)] = p[2];
  return 0;
}

/* Growth of a perturbation of the HB orbit X at p (*step1: the first
 * period's step relative to the orbit's state, the HB orbit's own
 * periodicity error; *dev: the largest relative departure from the
 * orbit's state at the period ends): the largest step of
 * the period map |y(kT) - y((k-1)T)| over periods 2 CHAIN_HALF + 1 to
 * 3 CHAIN_HALF against the largest over the CHAIN_HALF before (maxima
 * over windows: complex multipliers make the steps beat; the first
 * window lets the fast transients decay). */
#define CHAIN_HALF 20
static double
integrated_growth (const hb_system *sys, const hb_plan *hp, const double X[],
                   const double p[], double *y, double *y0, double *step1,
                   double *dev)
{
  size_t n = sys->ndof, i, k;
  double w = p[sys->iomega], d1 = 0.0, dk = 0.0, *yh = y0 + 2 * sys->ndof;
  td_params tp = td_params_default ();
  tp.epsabs = 1e-10;
  tp.epsrel = 1e-10;
  hb_eval (hp, X, 0.0, y, y + n);
  for (i = 0; i < n; i++)
    y[n + i] *= w;
  memcpy (yh, y, 2 * n * sizeof *y);
  for (i = 0; i < n; i++)
    {
      y[i] += 1e-6 * (1.0 + 0.1 * i);
      y[n + i] -= 1e-6 * (1.0 - 0.05 * i);
    }
  for (k = 1; k <= 3 * CHAIN_HALF; k++)
    {
      double d = 0.0, e = 0.0, yn = 0.0;
      memcpy (y0, y, 2 * n * sizeof *y);
      if (td_integrate (sys, p, w, y, 1.0, &tp) != CONT_OK)
        return NAN;
      for (i = 0; i < 2 * n; i++)
        d += (y[i] - y0[i]) * (y[i] - y0[i]);
      for (i = 0; i < 2 * n; i++)
        {
          e += (y[i] - yh[i]) * (y[i] - yh[i]);
          yn += yh[i] * yh[i];
        }
      if (k == 1)
        *step1 = sqrt (d / yn);
      *dev = fmax (*dev, sqrt (e / yn));
      if (k > CHAIN_HALF && k <= 2 * CHAIN_HALF)
        d1 = fmax (d1, sqrt (d));
      else if (k > 2 * CHAIN_HALF)
        dk = fmax (dk, sqrt (d));
    }
  return dk / d1;
}

static void
chain_case (size_t n, double F, double r0, double r1, size_t nh,
            int nfold, size_t npts)
{
  char err[256];
  nsys *S = make_chain (n, 1.0, F);
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *fv = NULL;
  flq_workspace *w = NULL;
  double w1 = 2.0 * sin (M_PI / (2.0 * (2.0 * n + 1.0)));
  double *y = calloc (6 * n, sizeof *y), p[3];
  hb_system sys;
  chain_sys cs;
  size_t i, k, nun = 0, nst = 0, nagree = 0, ntested = 0;
  int st;
  memset (&sys, 0, sizeof sys);
  if (!tap_ok (m != NULL && iso_model_build (m) == CONT_OK && y != NULL,
               "%zu-DOF chain builds (%s)", n,
               m ? iso_model_errmsg (m) : err))
    goto out;
  fp.nh = nh;
  fp.stability = ISO_FRF_STAB_NONE;
  fp.store_coeffs = 1;
  fp.omega_start = r0 * w1;
  fp.omega_end = r1 * w1;
  fp.cont.ds_max = 0.5 * (n < 10 ? 1.0 : 10.0 / (double) n);
  sys.ndof = n;
  sys.np = 3;
  sys.iomega = 0;
  sys.mck = chain_mck;
  sys.force = chain_force;
  sys.force_jac = HB_JAC_LOCAL;
  sys.excite = chain_excite;
  sys.params = &cs;
  cs.S = S;
  st = iso_frf_run (m, &fp, NULL, NULL, &r);
  if (!tap_ok (st == CONT_OK && r != NULL && r->nfolds >= (nfold ? 2 : 0),
               "%zu-DOF chain, H %zu: branch traced with %zu folds (%s)", n,
               nh, r ? r->nfolds : 0, r ? r->message : ""))
    goto out;
  fp.stability = ISO_FRF_STAB_VARIATIONAL;
  fv = iso_frf_alloc (m, &fp, &st);
  w = flq_workspace_alloc (n, nh, &st);
  if (!tap_ok (fv != NULL && w != NULL, "workspaces"))
    goto out;
  /* c: the fold of largest Omega (the peak's), d: the next fold along
   * the branch; points: the start, the upper branch 1 % below c, the
   * middle of the branch from c to d (unstable) and the lower branch 1 %
   * above c */
  {
    size_t c = 0, d = 0, pick[4], j;
    double oc = -1.0, od, best;
    for (j = 0; j < r->nfolds; j++)
      if (r->folds[j].omega > oc)
        {
          oc = r->folds[j].omega;
          c = j;
        }
    if (!nfold)
      for (j = 0; j < 4; j++)
        pick[j] = 2 + j * (r->npoints - 3) / 3;
    else if (!tap_ok (c + 1 < r->nfolds,
                      "%zu-DOF chain: a fold after the peak's", n))
      goto out;
    od = nfold ? r->folds[c + 1].omega : 0.0;
    d = nfold ? r->folds[c + 1].index : 0;
    c = nfold ? r->folds[c].index : 0;
    if (nfold)
      pick[0] = 2;
    if (nfold)
      pick[1] = pick[2] = pick[3] = c;
    for (j = 0; nfold && j < c; j++)
      if (r->omega[j] <= 0.99 * oc)
        pick[1] = j;
    best = HUGE_VAL;
    for (j = c; nfold && j < d; j++)
      if (fabs (r->omega[j] - 0.5 * (oc + od)) < best)
        {
          best = fabs (r->omega[j] - 0.5 * (oc + od));
          pick[2] = j;
        }
    for (j = r->npoints - 1; nfold && j > d; j--)
      if (r->omega[j] >= 1.01 * oc)
        pick[3] = j;
    for (k = 0; k < 4 && k < npts; k++)
      {
        iso_output o;
        flq_result fr;
        int sv = -1;
        double g, e1 = 0.0, dev = 0.0;
        i = pick[k];
        memcpy (p, iso_model_p (m), 3 * sizeof *p);
        p[0] = r->omega[i];
        if (iso_frf_point (fv, r->X + i * r->ncoef, p, &o, &sv) != CONT_OK
            || flq_variational (w, iso_frf_hb_model (fv),
                                r->X + i * r->ncoef, p, 1e-9, &fr)
                   != CONT_OK)
          continue;
        g = integrated_growth (&sys, iso_frf_plan (fv),
                               r->X + i * r->ncoef, p, y, y + 2 * n, &e1,
                               &dev);
        if (e1 > 1e-3)
          {
            /* the truncated orbit is no periodic solution to 1e-3 there:
             * its stability is not the integrated response's */
            tap_diag ("n %zu Omega %.6f: the H %zu orbit's period step is "
                      "%.2g, skipped", n, p[0], nh, e1);
            continue;
          }
        ntested++;
        nun += sv == 0;
        nst += sv == 1;
        nagree += (sv == 0) == (g > 1.0 || dev > 0.05);
        tap_diag ("n %zu Omega %.6f: variational %s (max Re %.3g), "
                  "period-map growth %.3g (periods %d-%d against %d-%d), "
                  "departure %.2g", n, p[0],
                  sv ? "stable" : "unstable", fr.max_re, g,
                  2 * CHAIN_HALF + 1, 3 * CHAIN_HALF, CHAIN_HALF + 1,
                  2 * CHAIN_HALF, dev);
      }
  }
  tap_ok (ntested + 1 >= npts && nagree == ntested
              && (nun > 0 || !nfold) && nst > 0,
          "%zu-DOF chain: variational = time integration at %zu of %zu "
          "points (%zu unstable, %zu stable)", n, nagree, ntested, nun, nst);
out:
  flq_workspace_free (w);
  iso_frf_free (fv);
  iso_frf_result_free (r);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
  free (y);
}

/* The 20-DOF chain's peak at H 7, where Hill's truncated matrix has
 * spurious exponents: the variational method says stable there, as Hill
 * does at the converged H 15 on that branch's peak. */
static void
chain_peak (void)
{
  char err[256];
  nsys *S = make_chain (20, 1.0, 0.01);
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  double w1 = 2.0 * sin (M_PI / 82.0);
  size_t k, nh[2] = { 7, 15 };
  int vs[2] = { -1, -1 }, hs[2] = { -1, -1 };
  double hre[2] = { 0, 0 };
  if (!tap_ok (m != NULL && iso_model_build (m) == CONT_OK,
               "20-DOF chain builds"))
    goto out;
  for (k = 0; k < 2; k++)
    {
      iso_frf_params fp = iso_frf_params_default ();
      iso_frf_result *r = NULL;
      hb_model *hm;
      flq_workspace *w = flq_workspace_alloc (20, nh[k], NULL);
      flq_result fr, fh;
      double p[3];
      iso_frf *f;
      fp.nh = nh[k];
      fp.stability = ISO_FRF_STAB_NONE;
      fp.store_coeffs = 1;
      fp.omega_start = 0.9 * w1;
      fp.omega_end = 1.2 * w1;
      fp.cont.ds_max = 0.25;
      f = iso_frf_alloc (m, &fp, NULL);
      if (f && w && iso_frf_trace (f, NULL, NULL, NULL, NULL, &r) == CONT_OK
          && r->has_peak)
        {
          memcpy (p, iso_model_p (m), sizeof p);
          p[0] = r->peak.omega;
          hm = iso_frf_hb_model (f);
          if (flq_variational (w, hm, r->X + r->peak.index * r->ncoef, p,
                               1e-9, &fr)
              == CONT_OK)
            vs[k] = fr.nunstable == 0;
          if (flq_hill_model (w, hm, r->X + r->peak.index * r->ncoef, p,
                              FLQ_IMAG, 1e-9, &fh)
              == CONT_OK)
            {
              hs[k] = fh.nunstable == 0;
              hre[k] = fh.max_re;
            }
          tap_diag ("H %zu: peak Omega %.8f, variational max Re %.3g, Hill "
                    "%.3g", nh[k], p[0], fr.max_re, fh.max_re);
        }
      iso_frf_result_free (r);
      iso_frf_free (f);
      flq_workspace_free (w);
    }
  tap_ok (vs[0] == 1 && vs[1] == 1 && hs[1] == 1,
          "20-DOF peak: variational stable at H 7 and H 15, Hill stable at "
          "H 15 (max Re %.3g); Hill at H 7: %s (max Re %.3g)", hre[1],
          hs[0] == 1 ? "stable" : "unstable", hre[0]);
out:
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
}

int
main (void)
{
  against_hill ("duffing", NULL, NULL, 0.5, 3.0);
  against_hill ("qzs", "table4-2", "Zhat=0.008", 0.001, 3.0);
  chain_case (2, 0.03, 1.0, 1.45, 15, 1, 4);
  chain_case (5, 0.02, 1.0, 1.2, 15, 1, 4);
  chain_case (10, 0.012, 0.9, 1.2, 15, 1, 4);
  chain_case (20, 0.006, 0.9, 1.2, 15, 1, 4);
  chain_case (50, 0.002, 0.9, 1.1, 7, 0, 4);
  chain_peak ();
  return tap_done ();
}
