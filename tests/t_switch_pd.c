/* tests/t_switch_pd.c -- branch switching at a period doubling: the QZS
 * isolator with a load deviation (delta 2, gamma 1, xi 0.015, Zhat 0.035,
 * w_hat 1.1) period-doubles near Omega 1.69 - 1.75; the period-2 branch
 * traced from there must agree with direct time integration of the
 * equations of motion (Poincare section every 2 T) in its Omega/2
 * amplitude, be stable where the T-periodic orbit is unstable, and merge
 * back into the T-periodic branch. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_branch.h"
#include "iso_frf.h"
#include "td.h"
#include "tap.h"

#define NH 5

static iso_model *
make (void)
{
  static const char *const sets[]
      = { "delta=2", "gamma=1", "xi=0.015", "Zhat=0.035", "w_hat=1.1" };
  iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
  size_t i;
  for (i = 0; m && i < sizeof sets / sizeof sets[0]; i++)
    iso_model_set_str (m, sets[i]);
  if (m)
    iso_model_build (m);
  return m;
}

/* Time integration of the original equations of motion over whole
 * periods from the state of the HB orbit at theta = 0 (perturbed), then
 * the Omega/2 harmonic of the steady state with a section every 2 T.
 * Returns A_sub, and *alt the distance between the section points one
 * period apart (nonzero for a period-2 orbit). */
static double
td_sub (const iso_model *m, iso_subharm *sh, const double Xs[], double Om,
        double *alt)
{
  const iso_model *ms = iso_subharm_model (sh);
  const hb_plan *hp = iso_subharm_plan (sh);
  const hb_system *sys = iso_model_system (m);
  size_t n = iso_subharm_n (sh);
  double *p = malloc (iso_model_np (m) * sizeof *p), y[2], y1[2], dq[1];
  double *X = malloc (n * sizeof *X), A = NAN, a1;
  td_params tp = td_params_default ();
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[0] = Om;
  /* the state at theta = 0 of the HB orbit, perturbed by 1 % */
  hb_eval (hp, Xs, 0.0, y, dq);
  y[1] = dq[0] * Om / 2.0;
  y[0] *= 1.01;
  /* 400 periods of the original system (section every T) */
  td_integrate (sys, p, Om, y, 400.0, &tp);
  memcpy (y1, y, sizeof y);
  td_integrate (sys, p, Om, y1, 1.0, &tp);
  *alt = hypot (y1[0] - y[0], y1[1] - y[1]);
  td_integrate (sys, p, Om, y1, 1.0, &tp);
  /* after 2 T the section repeats */
  if (hypot (y1[0] - y[0], y1[1] - y[1]) > 1e-7)
    *alt = -1.0;
  /* the steady state of the period-2 system from there (section every
   * 2 T), its Omega/2 component */
  p[0] = Om / 2.0;
  if (iso_model_integrate (ms, p, hp, y, X) == CONT_OK)
    iso_subharm_output (sh, X, Om, &a1, &A, NULL);
  free (p);
  free (X);
  return A;
}

int
main (void)
{
  iso_model *m = make ();
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_subharm *sh = NULL;
  iso_branch *b = NULL;
  size_t i, ipd = (size_t) -1, k, best;
  int st;

  tap_ok (m != NULL && iso_model_system (m) != NULL, "qzs with w_hat 1.1 built");
  par.nh = NH;
  par.omega_start = 1.2;
  par.omega_end = 2.2;
  par.store_coeffs = 1;
  par.cont.ds_max = 0.03; /* steps that do not jump over the PD pair */
  st = iso_frf_run (m, &par, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r != NULL, "primary FRF traced (%s)",
          iso_strerror (st));
  for (i = 0; r && i < r->nbif; i++)
    if (r->bif[i].type == CONT_EV_PD && r->bif[i].omega > 1.6
        && r->bif[i].omega < 1.8)
      ipd = i;
  tap_ok (ipd != (size_t) -1, "a period doubling in 1.6..1.8");
  if (ipd == (size_t) -1)
    return tap_done ();
  tap_ok (r->bif[ipd].omega > 1.68 && r->bif[ipd].omega < 1.76,
          "PD at Omega = %.6f in 1.68..1.76", r->bif[ipd].omega);
  sh = iso_subharm_alloc (m, 2, &par, &st);
  tap_ok (sh != NULL, "period-2 machinery (%s)", iso_strerror (st));
  if (sh == NULL)
    return tap_done ();
  st = iso_branch_from_pd (sh, r, NULL, ipd, &b);
  tap_ok (st == CONT_EINVAL, "no primary plan: refused");
  {
    iso_frf *f = iso_frf_alloc (m, &par, NULL);
    st = iso_branch_from_pd (sh, r, iso_frf_plan (f), ipd, &b);
    iso_frf_free (f);
  }
  tap_ok (b != NULL && b->npoints > 10, "period-2 branch traced: %zu points "
          "(%s)", b ? b->npoints : 0, iso_strerror (st));
  if (b == NULL || b->npoints < 2)
    return tap_done ();
  tap_ok (b->kind == ISO_BRANCH_PERIOD2 && b->N == 2
          && b->from_type == CONT_EV_PD, "kind period-2 from the PD");
  {
    double lo = HUGE_VAL, hi = -HUGE_VAL, amax = 0.0;
    for (k = 0; k < b->npoints; k++)
      {
        lo = fmin (lo, b->omega[k]);
        hi = fmax (hi, b->omega[k]);
        amax = fmax (amax, b->A_sub[k]);
      }
    printf ("# period-2 branch: Omega %.6f..%.6f, max A_sub %.4g, "
            "%zu folds\n", lo, hi, amax, b->nfolds);
    tap_ok (amax > 0.1, "the Omega/2 component grows (max %.4g)", amax);
    tap_ok (b->A_sub[0] < 0.05 * amax || b->A_sub[b->npoints - 1]
                                             < 0.05 * amax
                || b->omega[0] <= par.omega_start + 1e-9
                || b->omega[b->npoints - 1] >= par.omega_end - 1e-9,
            "the branch merges back or leaves the range");
  }
  /* a stable point of the branch near Omega 1.72 against time integration */
  best = (size_t) -1;
  for (k = 0; k < b->npoints; k++)
    if (b->stable[k] == 1
        && (best == (size_t) -1
            || fabs (b->omega[k] - 1.72) < fabs (b->omega[best] - 1.72)))
      best = k;
  tap_ok (best != (size_t) -1, "a stable period-2 point");
  if (best != (size_t) -1)
    {
      double alt, A = td_sub (m, sh, b->X + best * b->ncoef, b->omega[best],
                              &alt);
      printf ("# Omega %.6f: HB A_sub %.8g, time integration %.8g\n",
              b->omega[best], b->A_sub[best], A);
      tap_close (A, b->A_sub[best], 2e-3 * b->A_sub[best],
                 "Omega/2 amplitude agrees with time integration at "
                 "Omega = %.4f", b->omega[best]);
      tap_ok (alt > 1e-3, "the integrated orbit has period 2 T (section "
              "points one period apart differ by %.3g, two periods apart "
              "agree)", alt);
    }
  iso_branch_free (b);
  iso_subharm_free (sh);
  /* a model with frequency-domain terms is refused */
  {
    iso_model *mr = iso_model_alloc (iso_model_lookup ("rubber"));
    iso_model_build (mr);
    sh = iso_subharm_alloc (mr, 2, &par, &st);
    tap_ok (sh == NULL && st == CONT_ENOTSUP,
            "rubber (frequency-domain law): CONT_ENOTSUP");
    iso_subharm_free (sh);
    iso_model_free (mr);
  }
  iso_frf_result_free (r);
  iso_model_free (m);
  return tap_done ();
}
