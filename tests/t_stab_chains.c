/* tests/t_stab_chains.c -- the default stability method on chains, against
 * brute-force time integration (doc/methods.md, "Stability from the
 * variational equation"):
 *   - fixed-free chains of 2, 5, 10 and 20 DOFs with cubic links and 1 %
 *     modal damping (examples/systems/chain.py): the default
 *     (ISO_FRF_STAB_AUTO) picks the variational method; at every stability
 *     change of its FRF at H = 15 (H = 7 orbits near the peak are periodic
 *     to only 1e-2), the points two steps before and after it are
 *     integrated (the orbit perturbed, the period map's steps over periods
 *     41-60 against 21-40: growth = unstable) and the integrated verdict
 *     is the FRF's on both sides (where the orbit is periodic to 5e-3);
 *   - Hill when asked (2 and 5 DOFs, where its truncated matrix is cheap
 *     and H = 15 covers the modes the response excites): the same unstable
 *     ranges as the default, to 2e-3 relative (the +1 crossing of each
 *     method next to a fold moves with the orbit's truncation);
 *   - no branch point is reported: a real multiplier through +1 at a
 *     reversal of Omega, or displaced from it by the truncation (H = 7),
 *     is the fold's (every chain, both methods).
 * The 50-DOF chain is in bench/bench_stab (too slow here).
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

/* The chain's FRF at H nh with the stability method stab. */
static iso_frf_result *
chain_frf (iso_model *m, size_t n, int stab, size_t nh, double r0, double r1,
           iso_frf **fo)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  double w1 = 2.0 * sin (M_PI / (2.0 * (2.0 * n + 1.0)));
  int st;
  if (stab >= 0)
    fp.stability = stab;
  fp.nh = nh;
  fp.store_coeffs = 1;
  fp.omega_start = r0 * w1;
  fp.omega_end = r1 * w1;
  fp.cont.ds_max = 0.5 * (n < 10 ? 1.0 : 10.0 / (double) n);
  *fo = iso_frf_alloc (m, &fp, &st);
  if (*fo == NULL)
    return NULL;
  iso_frf_trace (*fo, NULL, NULL, NULL, NULL, &r);
  return r;
}

/* Branch points among the marked bifurcations of r. */
static size_t
branch_points (const iso_frf_result *r)
{
  size_t i, nb = 0;
  for (i = 0; i < r->nbif; i++)
    nb += r->bif[i].type == CONT_EV_BRANCH;
  return nb;
}

/* The integrated verdict at point i of r against r->stable[i]: 1 agree,
 * 0 disagree, -1 not testable (the truncated orbit is no periodic
 * solution to 5e-3 there). */
static int
check_point (const hb_system *sys, iso_frf *f, const iso_model *m,
             const iso_frf_result *r, size_t i, double *y)
{
  size_t n = sys->ndof;
  double p[3], g, e1 = 0.0, dev = 0.0;
  memcpy (p, iso_model_p (m), 3 * sizeof *p);
  p[0] = r->omega[i];
  g = integrated_growth (sys, iso_frf_plan (f), r->X + i * r->ncoef, p, y,
                         y + 2 * n, &e1, &dev);
  tap_diag ("n %zu Omega %.6f: FRF %s, period-map growth %.3g, departure "
            "%.2g, HB period step %.2g", n, p[0],
            r->stable[i] ? "stable" : "unstable", g, dev, e1);
  if (e1 > 5e-3 || !isfinite (g))
    return -1;
  return (r->stable[i] == 0) == (g > 1.0 || dev > 0.05);
}

static void
chain_ranges (size_t n, double F, double r0, double r1, int hill)
{
  char err[256];
  nsys *S = make_chain (n, 1.0, F);
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  iso_frf *fa = NULL, *fh = NULL;
  iso_frf_result *ra = NULL, *rh = NULL;
  double *y = calloc (6 * n, sizeof *y);
  hb_system sys;
  chain_sys cs;
  size_t i, k, nchg = 0, nok = 0, nskip = 0;
  memset (&sys, 0, sizeof sys);
  if (!tap_ok (m != NULL && iso_model_build (m) == CONT_OK && y != NULL,
               "%zu-DOF chain builds (%s)", n,
               m ? iso_model_errmsg (m) : err))
    goto out;
  sys.ndof = n;
  sys.np = 3;
  sys.iomega = 0;
  sys.mck = chain_mck;
  sys.force = chain_force;
  sys.force_jac = HB_JAC_LOCAL;
  sys.excite = chain_excite;
  sys.params = &cs;
  cs.S = S;
  ra = chain_frf (m, n, -1, 7, r0, r1, &fa);
  if (!tap_ok (ra != NULL && ra->status == CONT_OK && ra->nfolds >= 2,
               "%zu-DOF chain, H 7, default stability: traced, %zu folds, "
               "%zu unstable ranges", n, ra ? ra->nfolds : 0,
               ra ? ra->nunstable : 0))
    goto out;
  tap_ok (ra->stab_used == ISO_FRF_STAB_VARIATIONAL,
          "%zu-DOF chain: the default is the variational method", n);
  tap_ok (branch_points (ra) == 0,
          "%zu-DOF chain, H 7: no branch point (%zu; cross-checks %zu, "
          "disagreements %zu)", n, branch_points (ra), ra->nstab_checks,
          ra->nstab_disagree);
  /* the integration needs an orbit that is periodic to 5e-3: H 15 */
  iso_frf_result_free (ra);
  iso_frf_free (fa);
  ra = chain_frf (m, n, -1, 15, r0, r1, &fa);
  if (!tap_ok (ra != NULL && ra->status == CONT_OK && ra->nunstable >= 1,
               "%zu-DOF chain, H 15, default stability: traced, %zu unstable "
               "ranges", n, ra ? ra->nunstable : 0))
    goto out;
  tap_ok (branch_points (ra) == 0 && ra->nstab_disagree == 0,
          "%zu-DOF chain, H 15: no branch point (%zu), no cross-check "
          "disagreement (%zu of %zu)", n, branch_points (ra),
          ra->nstab_disagree, ra->nstab_checks);
  for (i = 0; i + 1 < ra->npoints; i++)
    {
      size_t side[2];
      int v[2];
      if (ra->stable[i] < 0 || ra->stable[i + 1] < 0
          || ra->stable[i] == ra->stable[i + 1])
        continue;
      nchg++;
      side[0] = i >= 2 ? i - 2 : 0;
      side[1] = i + 3 < ra->npoints ? i + 3 : ra->npoints - 1;
      for (k = 0; k < 2; k++)
        v[k] = check_point (&sys, fa, m, ra, side[k], y);
      nok += (v[0] != 0 && v[1] != 0 && (v[0] == 1 || v[1] == 1));
      nskip += (v[0] < 0) + (v[1] < 0);
    }
  tap_ok (nchg >= 2 && nok == nchg && nskip <= nchg,
          "%zu-DOF chain: the integration confirms %zu of %zu stability "
          "changes (%zu points not testable)", n, nok, nchg, nskip);
  if (!hill)
    goto out;
  rh = chain_frf (m, n, ISO_FRF_STAB_HILL, 15, r0, r1, &fh);
  if (!tap_ok (rh != NULL && rh->status == CONT_OK,
               "%zu-DOF chain, H 15: Hill trace", n))
    goto out;
  tap_ok (branch_points (rh) == 0, "%zu-DOF chain: no branch point by Hill "
          "(%zu)", n, branch_points (rh));
  tap_ok (rh->nunstable == ra->nunstable,
          "%zu-DOF chain: %zu unstable ranges (Hill), %zu (default)", n,
          rh->nunstable, ra->nunstable);
  for (i = 0; i < 2 * rh->nunstable && i < 2 * ra->nunstable; i++)
    tap_ok (fabs (rh->unstable[i] - ra->unstable[i])
                <= 2e-3 * rh->unstable[i],
            "%zu-DOF chain: unstable bound %.8f (Hill) and %.8f", n,
            rh->unstable[i], ra->unstable[i]);
out:
  iso_frf_result_free (ra);
  iso_frf_result_free (rh);
  iso_frf_free (fa);
  iso_frf_free (fh);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
  free (y);
}

int
main (void)
{
  chain_ranges (2, 0.03, 1.0, 1.45, 1);
  chain_ranges (5, 0.02, 1.0, 1.2, 1);
  chain_ranges (10, 0.012, 0.9, 1.2, 0);
  chain_ranges (20, 0.006, 0.9, 1.2, 0);
  return tap_done ();
}
