/* tests/t_frf_cover.c -- complete curves and harmonic convergence of the
 * FRF (iso_frf_cover, iso_frf_start_level, iso_frf_hconv) on the Duffing
 * oscillator x'' + 2 zeta x' + x + x^3 = F cos(Omega t), zeta = 0.01,
 * H = 9, Omega 0.5..3 (the default range of isocont frf duffing):
 *   F = 0.2: the range is covered and the lower branch above the jump (not
 *     reached by the first trace, which leaves at Omega = 3 on the upper
 *     branch) is traced: A1 at Omega = 2.5 equals the single-harmonic closed
 *     form [(1 - W^2 + 3/4 A^2)^2 + (2 zeta W)^2] A^2 = F^2 (0.0381) to 1e-3;
 *   F = 1.25: covered; the main resonance is traced: the upper branch at
 *     Omega = 2.5 equals the time-domain steady state (td_steady, started on
 *     it) to 1e-3;
 *   F = 0.7, 1.0: the start at Omega = 0.5 (which Newton from rest misses)
 *     equals the time-domain steady state from rest to 1e-3 (0.630, 0.714);
 *   harmonic convergence: at F = 1.25 H = 9 is flagged with a recommended
 *     H whose superharmonic fold agrees with H = 21 to 1e-5 in Omega and A1;
 *     the default Duffing run (F = 0.1, H = 7) passes the check. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_frf.h"
#include "hb.h"
#include "tap.h"

static iso_model *
duffing (double F)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_model_set (m, "zeta", 0.01);
  iso_model_set (m, "F", F);
  if (iso_model_build (m) != CONT_OK)
    {
      iso_model_free (m);
      return NULL;
    }
  return m;
}

static iso_frf_result *
cover (iso_model *m, size_t nh, int *st)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  par.nh = nh;
  par.store_coeffs = 1;
  *st = iso_frf_cover (m, &par, NULL, NULL, NULL, &r);
  return r;
}

/* A1 at Omega = w interpolated on the chords of r that cross w inside one
 * part; the value nearest to want, or NaN. */
static double
a1_at (const iso_frf_result *r, double w, double want)
{
  size_t i;
  double best = NAN;
  for (i = 1; i < r->npoints; i++)
    {
      double w0 = r->omega[i - 1], w1 = r->omega[i], a;
      if (r->segment && r->segment[i] != r->segment[i - 1])
        continue;
      if (!((w0 - w) * (w1 - w) <= 0) || w0 == w1)
        continue;
      a = r->A1[i - 1] + (r->A1[i] - r->A1[i - 1]) * (w - w0) / (w1 - w0);
      if (isnan (best) || fabs (a - want) < fabs (best - want))
        best = a;
    }
  return best;
}

/* Time-domain steady state at Omega = w from (x, v) = (x0, 0): A1. */
static double
td_a1 (iso_model *m, double w, double x0)
{
  hb_plan *hp = hb_plan_alloc (1, 9, 0, HB_ODD, NULL);
  double p[4], y[2] = { x0, 0.0 }, X[64];
  iso_output o;
  int st;
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[0] = w;
  st = iso_model_integrate (m, p, hp, y, X);
  if (st == CONT_OK)
    st = iso_model_output (m, hp, X, p, &o);
  hb_plan_free (hp);
  return st == CONT_OK ? o.A1 : NAN;
}

/* Single-harmonic lower branch at W (Newton from the linear response). */
static double
sh_lower (double F, double W)
{
  double A = F / (W * W - 1.0);
  int it;
  for (it = 0; it < 50; it++)
    {
      double u = 1 - W * W + 0.75 * A * A, c = 0.02 * W;
      double G = (u * u + c * c) * A * A - F * F;
      double dG = 2 * A * (u * u + c * c) + A * A * 2 * u * 1.5 * A;
      A -= G / dG;
    }
  return fabs (A);
}

/* The fold of r nearest to Omega = w. */
static const iso_frf_mark *
fold_near (const iso_frf_result *r, double w)
{
  size_t i;
  const iso_frf_mark *b = NULL;
  for (i = 0; i < r->nfolds; i++)
    if (b == NULL || fabs (r->folds[i].omega - w) < fabs (b->omega - w))
      b = &r->folds[i];
  return b;
}

static void
case_lower_branch (void)
{
  iso_model *m = duffing (0.2);
  int st;
  iso_frf_result *r = cover (m, 9, &st);
  tap_ok (r && st == CONT_OK && r->covered, "F = 0.2: range covered (%s)",
          r ? r->message : "no result");
  if (r)
    {
      double want = sh_lower (0.2, 2.5);
      tap_ok (r->nsegments >= 2, "F = 0.2: %zu parts (upper, lower)",
              r->nsegments);
      tap_close (want, 0.0381, 2e-4, "F = 0.2: closed-form lower branch at "
                 "Omega = 2.5");
      tap_close (a1_at (r, 2.5, want), want, 1e-3,
                 "F = 0.2: lower branch traced at Omega = 2.5");
    }
  iso_frf_result_free (r);
  iso_model_free (m);
}

static void
case_main_resonance (void)
{
  iso_model *m = duffing (1.25);
  int st;
  iso_frf_result *r = cover (m, 9, &st);
  tap_ok (r && st == CONT_OK && r->covered, "F = 1.25: range covered (%s)",
          r ? r->message : "no result");
  if (r)
    {
      double up = a1_at (r, 2.5, 10.0), ref;
      /* the upper branch's own point started in the time domain */
      ref = td_a1 (m, 2.5, up);
      tap_ok (up > 2.0, "F = 1.25: main resonance (upper branch) at Omega = "
              "2.5 traced, A1 = %g", up);
      tap_close (up, ref, 1e-3, "F = 1.25: upper branch at 2.5 equals the "
                 "time-domain steady state");
      tap_ok (a1_at (r, 1.0, 10.0) > 0.9, "F = 1.25: main resonance traced "
              "at Omega = 1 (between the first part's loop and the range end)");
    }
  iso_frf_result_free (r);
  iso_model_free (m);
}

static void
case_start (double F, double want)
{
  iso_model *m = duffing (F);
  int st;
  iso_frf_result *r = cover (m, 9, &st);
  tap_ok (r && st == CONT_OK && r->covered && r->npoints > 0,
          "F = %g: start found, range covered (%s)", F,
          r ? r->message : "no result");
  if (r && r->npoints > 0)
    {
      double td = td_a1 (m, 0.5, 0.0);
      tap_close (r->omega[0], 0.5, 1e-12, "F = %g: first point at 0.5", F);
      tap_ok (r->segments[0].level_start, "F = %g: by the level continuation",
              F);
      tap_close (td, want, 1e-3, "F = %g: time integration from rest at 0.5",
                 F);
      tap_close (r->A1[0], td, 1e-3, "F = %g: start equals the time-domain "
                 "steady state", F);
    }
  iso_frf_result_free (r);
  iso_model_free (m);
}

static void
case_hconv (void)
{
  iso_model *m = duffing (1.25), *m0 = duffing (0.1);
  iso_frf_params par = iso_frf_params_default ();
  int st;
  iso_frf_result *r = cover (m, 9, &st), *rr = NULL, *r21 = NULL, *r0 = NULL;
  tap_ok (r && r->hconv_checked && !r->hconv_ok,
          "F = 1.25, H = 9: flagged (estimate %g)", r ? r->hconv_estimate : 0);
  if (r && r->hconv_checked)
    {
      const iso_frf_mark *a, *b;
      tap_ok (r->hconv_recommended > 9 && r->hconv_recommended <= 31,
              "recommended H = %zu", r->hconv_recommended);
      rr = cover (m, r->hconv_recommended, &st);
      r21 = cover (m, 21, &st);
      a = rr ? fold_near (rr, 0.509) : NULL;
      b = r21 ? fold_near (r21, 0.509) : NULL;
      tap_ok (a && b, "the superharmonic fold at both H");
      if (a && b)
        {
          tap_close (a->omega, b->omega, 1e-5 * b->omega,
                     "recommended H: fold Omega equals H = 21");
          tap_close (a->A1, b->A1, 1e-5 * b->A1,
                     "recommended H: fold A1 equals H = 21");
          tap_ok (rr->hconv_ok, "recommended H passes its own check");
        }
    }
  par.nh = 7;
  st = iso_frf_cover (m0, &par, NULL, NULL, NULL, &r0);
  tap_ok (r0 && r0->hconv_checked && r0->hconv_ok && r0->nsegments == 1,
          "default Duffing (F = 0.1, H = 7): one part, converged (%g)",
          r0 ? r0->hconv_estimate : 0);
  tap_ok (r0 && r0->X == NULL, "coefficients dropped unless asked for");
  iso_frf_result_free (r);
  iso_frf_result_free (rr);
  iso_frf_result_free (r21);
  iso_frf_result_free (r0);
  iso_model_free (m);
  iso_model_free (m0);
}

/* A covered single trace is exactly iso_frf_trace's. */
static void
case_same (void)
{
  iso_model *m = duffing (0.1);
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *a = NULL, *b = NULL;
  size_t i, diff = 0;
  par.nh = 7;
  iso_frf_run (m, &par, NULL, NULL, &a);
  iso_frf_cover (m, &par, NULL, NULL, NULL, &b);
  if (a && b && a->npoints == b->npoints)
    for (i = 0; i < a->npoints; i++)
      diff += a->omega[i] != b->omega[i] || a->A1[i] != b->A1[i]
              || a->stable[i] != b->stable[i] || a->event[i] != b->event[i];
  tap_ok (a && b && a->npoints == b->npoints && diff == 0
              && a->nfolds == b->nfolds && b->segment == NULL,
          "covered in one trace: the points of iso_frf_trace (%zu differ)",
          diff);
  iso_frf_result_free (a);
  iso_frf_result_free (b);
  iso_model_free (m);
}

int
main (void)
{
  case_same ();
  case_lower_branch ();
  case_main_resonance ();
  case_start (0.7, 0.630);
  case_start (1.0, 0.714);
  case_hconv ();
  return tap_done ();
}
