/* tests/t_checks.c -- the run-time checks of the Floquet multipliers
 * (doc/methods.md, "Run-time checks"):
 *   - the damping trace of the Duffing oscillator is 2 zeta (closed form);
 *   - the exact multipliers of the damped linear oscillator,
 *     exp((-zeta +- i sqrt(1 - zeta^2)) T), pass Liouville's check; the
 *     variational method's multipliers on a Duffing orbit pass it too;
 *   - a corrupted Hill selection fails it: one exponent replaced by the
 *     wrong one (its real part of the other sign, or a copy of the other
 *     exponent instead of its conjugate), and the selection Hill's method
 *     really makes with an even H on the odd-harmonic Duffing branch
 *     between the folds (H = 2: the trace fails, H = 3: passes everywhere);
 *   - the structure check: a 1-DOF damped system has no complex pair on
 *     or outside the unit circle, complex multipliers come in conjugates;
 *   - the event check: NS needs a complex critical multiplier, a fold or
 *     BP a real one near +1, PD one near -1; +1 at an Omega reversal is a
 *     fold, without one a branch point;
 *   - an FRF trace records the checks per point and in its counters.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "flq.h"
#include "iso.h"
#include "iso_frf.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static iso_model *
duffing (const char *set)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  if (m == NULL || (set && iso_model_set_str (m, set) != 0)
      || iso_model_build (m) != CONT_OK)
    {
      iso_model_free (m);
      return NULL;
    }
  return m;
}

/* The linear oscillator's exact multipliers and Liouville. */
static void
linear_exact (void)
{
  double zeta = 0.05, om = 1.3, T = 2 * M_PI / om, wd = sqrt (1 - zeta * zeta);
  double re[2], im[2], d = -1;
  int i, st;
  for (i = 0; i < 2; i++)
    {
      double s = i ? -1.0 : 1.0;
      re[i] = exp (-zeta * T) * cos (s * wd * T);
      im[i] = exp (-zeta * T) * sin (s * wd * T);
    }
  st = flq_check_liouville (2, re, im, 2 * zeta, om, 1e-9, &d);
  tap_ok (st == 1 && d < 1e-14,
          "exact multipliers of the damped oscillator pass Liouville "
          "(defect %.2g)", d);
  tap_ok (flq_check_structure (2, re, im, 1, 2 * zeta, 1e-9) == 1,
          "... and the structure check");
  /* a wrong trace (zeta 0.04) fails */
  st = flq_check_liouville (2, re, im, 0.08, om, 1e-3, &d);
  tap_ok (st == 0,
          "Liouville fails against a wrong damping trace (defect %.2g)", d);
  /* the second multiplier replaced by a copy of the first: the product is
   * no longer real */
  re[1] = re[0];
  im[1] = im[0];
  st = flq_check_liouville (2, re, im, 2 * zeta, om, 1e-3, &d);
  tap_ok (st == 0, "a non-conjugate set fails Liouville (defect %.2g)", d);
  tap_ok (flq_check_structure (2, re, im, 1, 2 * zeta, 1e-9) == 0,
          "... and the structure check");
  tap_ok (flq_check_liouville (0, re, im, 0, om, 1e-3, NULL) == -1
              && flq_check_liouville (2, re, im, NAN, om, 1e-3, NULL) == -1,
          "invalid arguments give -1");
}

/* Duffing: trace, variational and Hill multipliers, a doctored set. */
static void
duffing_sets (void)
{
  iso_model *m = duffing ("zeta=0.02");
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf *f;
  hb_model *hm;
  flq_workspace *w;
  flq_result fr;
  double *X, p[4], tr = -1, d = -1, re[2], im[2];
  size_t i, n;
  int st;
  if (!tap_ok (m != NULL, "duffing builds"))
    return;
  fp.nh = 7;
  f = iso_frf_alloc (m, &fp, &st);
  hm = iso_frf_hb_model (f);
  n = iso_frf_n (f);
  w = flq_workspace_alloc (1, 7, &st);
  X = calloc (n, sizeof *X);
  memcpy (p, iso_model_p (m), 4 * sizeof *p);
  p[0] = 1.5;
  if (!tap_ok (f && w && X && iso_frf_solve (f, p, X) == CONT_OK,
               "Duffing solved at Omega = 1.5"))
    goto out;
  st = flq_damping_trace (w, hm, X, p, &tr);
  tap_ok (st == CONT_OK && fabs (tr - 0.04) < 1e-13,
          "damping trace = 2 zeta = 0.04 (%.15g)", tr);
  st = flq_variational (w, hm, X, p, 1e-9, &fr);
  if (st == CONT_OK)
    st = flq_check_liouville (fr.nexp, fr.mu_re, fr.mu_im, tr, p[0], 1e-6,
                              &d);
  tap_ok (st == 1,
          "variational multipliers pass Liouville (defect %.2g)", d);
  st = flq_hill_model (w, hm, X, p, FLQ_IMAG, 1e-9, &fr);
  if (st == CONT_OK)
    st = flq_check_liouville (fr.nexp, fr.mu_re, fr.mu_im, tr, p[0], 1e-3,
                              &d);
  tap_ok (st == 1,
          "Hill's selection passes Liouville (defect %.2g)", d);
  /* the Hill selection corrupted: the exponent of the largest real part
   * replaced by one of the other sign (a family of the wrong stability) */
  for (i = 0; i < 2; i++)
    {
      double lre = fr.re[i], lim = fr.im[i], T = 2 * M_PI / p[0];
      if (i == 0)
        lre = -lre + 0.3;
      re[i] = exp (lre * T) * cos (lim * T);
      im[i] = exp (lre * T) * sin (lim * T);
    }
  st = flq_check_liouville (2, re, im, tr, p[0], 1e-3, &d);
  tap_ok (st == 0,
          "a wrong exponent picked fails Liouville (defect %.2g)", d);
out:
  free (X);
  flq_workspace_free (w);
  iso_frf_free (f);
  iso_model_free (m);
}

/* Hill with H = 2 on the odd-harmonic Duffing branch between the folds:
 * at each point of the trace where H = 2 says "stable" inside the
 * unstable interval of H = 3, the Liouville check fails. */
static void
even_h (void)
{
  iso_model *m = duffing (NULL);
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r2 = NULL, *r3 = NULL;
  size_t i, nwrong = 0, ncaught = 0, nfail3 = 0;
  double a = 0, b = 0;
  if (!tap_ok (m != NULL, "duffing builds"))
    return;
  fp.nh = 3;
  iso_frf_run (m, &fp, NULL, NULL, &r3);
  fp.nh = 2;
  iso_frf_run (m, &fp, NULL, NULL, &r2);
  if (!tap_ok (r2 && r3 && r2->checks && r3->checks && r3->nunstable == 1,
               "H = 2 and 3 traced with checks"))
    goto out;
  a = r3->unstable[0];
  b = r3->unstable[1];
  for (i = 0; i < r3->npoints; i++)
    nfail3 += (r3->checks[i] & (ISO_FRF_CHECK_LIOUVILLE
                                | ISO_FRF_CHECK_STRUCTURE)) != 0;
  for (i = 0; i < r2->npoints; i++)
    if (r2->omega[i] > a * 1.01 && r2->omega[i] < b * 0.99
        && r2->A1[i] > 0.5 && r2->A1[i] < 2.0 && r2->stable[i] == 1
        && r2->event[i] == CONT_EV_NONE)
      {
        /* the middle branch (saddles) reported stable */
        nwrong++;
        ncaught += r2->checks[i] != 0;
      }
  tap_ok (nfail3 == 0, "H = 3: no point fails Liouville or structure");
  tap_ok (nwrong > 0 && r2->checks_failed[0] > 0,
          "H = 2: %zu saddle points reported stable (%zu of them fail a check "
          "of their own), the trace fails Liouville",
          nwrong, ncaught);
  tap_ok (r2->checks_failed[0] > 0 && r2->checks_failed[1] > 0
              && r3->checks_failed[0] == 0,
          "counters: %zu Liouville failures at H = 2, %zu at H = 3",
          r2->checks_failed[0], r3->checks_failed[0]);
  tap_ok (r3->checks_passed > 3 * r3->npoints,
          "H = 3: %zu checks passed on %zu points", r3->checks_passed,
          r3->npoints);
out:
  iso_frf_result_free (r2);
  iso_frf_result_free (r3);
  iso_model_free (m);
}

static void
structure_events (void)
{
  double re[2], im[2];
  /* a complex pair outside the unit circle of one damped DOF: forbidden */
  re[0] = re[1] = 0.6;
  im[0] = 0.9;
  im[1] = -0.9;
  tap_ok (flq_check_structure (2, re, im, 1, 0.02, 1e-9) == 0,
          "one damped DOF: a complex pair with |mu| = 1.08 fails");
  tap_ok (flq_check_structure (2, re, im, 2, 0.02, 1e-9) == 1,
          "... allowed with two DOFs (ndof counts, not m)");
  tap_ok (flq_check_structure (2, re, im, 1, -0.02, 1e-9) == 1,
          "... and with negative damping");
  /* events against the critical multiplier (complex pair on the circle) */
  re[0] = re[1] = 0.6;
  im[0] = 0.8;
  im[1] = -0.8;
  tap_ok (flq_check_event (CONT_EV_NS, 2, re, im, 0) == 1
              && flq_check_event (CONT_EV_BRANCH, 2, re, im, 0) == 0
              && flq_check_event (CONT_EV_PD, 2, re, im, 0) == 0,
          "complex pair on the circle: NS, not BP or PD");
  re[0] = 1.0;
  re[1] = 0.3;
  im[0] = im[1] = 0;
  tap_ok (flq_check_event (CONT_EV_BRANCH, 2, re, im, 0) == 1
              && flq_check_event (CONT_EV_FOLD, 2, re, im, 1) == 1
              && flq_check_event (CONT_EV_NS, 2, re, im, 0) == 0
              && flq_check_event (CONT_EV_PD, 2, re, im, 0) == 0,
          "real +1: fold or BP, not NS or PD");
  tap_ok (flq_critical_type (2, re, im, 1) == CONT_EV_FOLD
              && flq_critical_type (2, re, im, 0) == CONT_EV_BRANCH,
          "+1 at an Omega reversal is a fold, +1 without is BP");
  re[0] = -1.0;
  tap_ok (flq_check_event (CONT_EV_PD, 2, re, im, 0) == 1
              && flq_critical_type (2, re, im, 0) == CONT_EV_PD
              && flq_check_event (CONT_EV_BRANCH, 2, re, im, 0) == 0,
          "real -1: PD");
  tap_ok (flq_check_event (CONT_EV_STAB, 2, re, im, 0) == 1
              && flq_check_event (CONT_EV_USER, 2, re, im, 0) == 1,
          "maxima and unclear changes are not compared");
}

int
main (void)
{
  linear_exact ();
  duffing_sets ();
  even_h ();
  structure_events ();
  return tap_done ();
}
