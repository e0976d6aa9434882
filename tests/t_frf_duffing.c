/* tests/t_frf_duffing.c -- Duffing FRFs through the FRF driver:
 *   H = 1, zeta = 0.01: the peak and both folds equal the single-harmonic
 *   closed form [(1 - W^2 + 3/4 beta A^2)^2 + (2 zeta W)^2] A^2 = F^2 to
 *   1e-8 in Omega and amplitude;
 *   H = 7, zeta = 0.01 and 0.05: folds equal the converged peer values of
 *   doc/validation.md to 1e-7 in Omega, the peak to 1e-6; the middle branch is
 *   unstable and stability changes only at the folds (Hill, and the same
 *   with monodromy). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_frf.h"
#include "tap.h"

#define BETA 1.0
#define FAMP 0.1

/* Single-harmonic peak: 3 beta z^2 s^2 + 4 z^2 (1 - z^2) s - F^2 = 0,
 * W^2 = 1 + 3/4 beta s - 2 z^2 (s = A^2; from dG/dW = 0). */
static void
sh_peak (double z, double *W, double *A)
{
  double a = 3 * BETA * z * z, b = 4 * z * z * (1 - z * z), c = -FAMP * FAMP;
  double s = (-b + sqrt (b * b - 4 * a * c)) / (2 * a);
  *A = sqrt (s);
  *W = sqrt (1 + 0.75 * BETA * s - 2 * z * z);
}

/* Single-harmonic fold: G = s (u^2 + 4 z^2 W^2) - F^2 = 0 and dG/ds = 0,
 * u = 1 - W^2 + 3/4 beta s; Newton from (W, A). */
static int
sh_fold (double z, double *W, double *A)
{
  double w = *W, s = *A * *A;
  int it;
  for (it = 0; it < 60; it++)
    {
      double u = 1 - w * w + 0.75 * BETA * s;
      double G = s * (u * u + 4 * z * z * w * w) - FAMP * FAMP;
      double H = u * u + 4 * z * z * w * w + 1.5 * BETA * s * u;
      double Gw = s * (-4 * w * u + 8 * z * z * w), Gs = H;
      double Hw = -4 * w * u + 8 * z * z * w - 3 * BETA * s * w;
      double Hs = 3 * BETA * u + 1.125 * BETA * BETA * s;
      double det = Gw * Hs - Gs * Hw, dw, ds;
      if (det == 0)
        return -1;
      dw = (G * Hs - Gs * H) / det;
      ds = (Gw * H - G * Hw) / det;
      w -= dw;
      s -= ds;
      if (fabs (dw) < 1e-15 && fabs (ds) < 1e-15)
        break;
    }
  *W = w;
  *A = sqrt (s);
  return 0;
}

static iso_frf_result *
trace (double zeta, size_t nh, int stab)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  int st;
  iso_model_set (m, "zeta", zeta);
  iso_model_set (m, "beta", BETA);
  iso_model_set (m, "F", FAMP);
  if (iso_model_build (m) != CONT_OK)
    return NULL;
  par.nh = nh;
  par.omega_start = 0.5;
  par.omega_end = 3.0;
  par.stability = stab;
  st = iso_frf_run (m, &par, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r != NULL,
          "zeta = %g, H = %zu, %s: trace 0.5 -> 3 (%zu points, %s)", zeta, nh,
          stab == ISO_FRF_STAB_HILL ? "Hill" : "monodromy",
          r ? r->npoints : 0, r ? r->message : "");
  iso_model_free (m);
  return r;
}

/* Folds sorted by Omega in lo, hi (indices into r->folds). */
static int
two_folds (const iso_frf_result *r, size_t *lo, size_t *hi)
{
  if (r->nfolds != 2)
    return -1;
  *lo = r->folds[0].omega < r->folds[1].omega ? 0 : 1;
  *hi = 1 - *lo;
  return 0;
}

/* Between the folds (in branch order) unstable, elsewhere stable. */
static void
check_stability (const iso_frf_result *r, const char *what)
{
  size_t i, i1, i2, bad = 0, changes = 0, changes_at_folds = 0;
  i1 = r->folds[0].index < r->folds[1].index ? r->folds[0].index
                                              : r->folds[1].index;
  i2 = r->folds[0].index < r->folds[1].index ? r->folds[1].index
                                              : r->folds[0].index;
  for (i = 0; i < r->npoints; i++)
    {
      if (i == i1 || i == i2)
        continue;
      if ((i > i1 && i < i2) ? r->stable[i] != 0 : r->stable[i] != 1)
        bad++;
    }
  for (i = 1; i < r->npoints; i++)
    if (r->stable[i] != r->stable[i - 1])
      {
        changes++;
        if (i == i1 || i == i2 || i - 1 == i1 || i - 1 == i2)
          changes_at_folds++;
      }
  tap_ok (bad == 0, "%s: middle branch unstable, outer branches stable "
          "(%zu misclassified)", what, bad);
  tap_ok (changes > 0 && changes == changes_at_folds,
          "%s: stability changes only at the folds (%zu changes)", what,
          changes);
  tap_ok (r->nbif == 0, "%s: no PD/NS/BP/other bifurcation (%zu)", what,
          r->nbif);
  tap_ok (r->nunstable == 1, "%s: one unstable interval", what);
  if (r->nunstable == 1)
    {
      size_t lo = 0, hi = 1;
      two_folds (r, &lo, &hi);
      tap_close (r->unstable[0], r->folds[lo].omega, 1e-12,
                 "%s: unstable from the lower fold", what);
      tap_close (r->unstable[1], r->folds[hi].omega, 1e-12,
                 "%s: unstable up to the upper fold", what);
    }
}

int
main (void)
{
  iso_frf_result *r, *rm;
  size_t lo = 0, hi = 0;
  double W, A;


  /* ---- H = 1 against the closed form ---- */
  r = trace (0.01, 1, ISO_FRF_STAB_HILL);
  if (r == NULL || two_folds (r, &lo, &hi) != 0)
    {
      tap_ok (0, "H = 1: two folds found");
      return tap_done ();
    }
  tap_ok (1, "H = 1: two folds found");
  sh_peak (0.01, &W, &A);
  tap_close (W, 2.2042557040, 1e-9, "closed-form peak Omega = doc/validation.md");
  tap_close (A, 2.2683160298, 1e-9, "closed-form peak amplitude = doc/validation.md");
  tap_ok (r->has_peak && r->peak_exact, "H = 1: peak located by the event");
  tap_close (r->peak.omega, W, 1e-8, "H = 1: peak Omega = closed form");
  tap_close (r->peak.A1, A, 1e-8, "H = 1: peak A1 = closed form");
  tap_diag ("H = 1 peak errors: Omega %.2e, A1 %.2e", r->peak.omega - W,
            r->peak.A1 - A);
  W = r->folds[lo].omega;
  A = r->folds[lo].A1;
  sh_fold (0.01, &W, &A);
  tap_close (W, 1.1699651274, 1e-9, "closed-form lower fold = doc/validation.md");
  tap_close (r->folds[lo].omega, W, 1e-8, "H = 1: lower fold Omega");
  tap_close (r->folds[lo].A1, A, 1e-8, "H = 1: lower fold A1");
  tap_diag ("H = 1 lower fold errors: Omega %.2e, A1 %.2e",
            r->folds[lo].omega - W, r->folds[lo].A1 - A);
  W = r->folds[hi].omega;
  A = r->folds[hi].A1;
  sh_fold (0.01, &W, &A);
  tap_close (W, 2.2043069494, 1e-9, "closed-form upper fold = doc/validation.md");
  tap_close (r->folds[hi].omega, W, 1e-8, "H = 1: upper fold Omega");
  tap_close (r->folds[hi].A1, A, 1e-8, "H = 1: upper fold A1");
  tap_diag ("H = 1 upper fold errors: Omega %.2e, A1 %.2e",
            r->folds[hi].omega - W, r->folds[hi].A1 - A);
  check_stability (r, "H = 1, zeta = 0.01");
  iso_frf_result_free (r);

  /* ---- H = 7, zeta = 0.01 ---- */
  r = trace (0.01, 7, ISO_FRF_STAB_HILL);
  if (r != NULL && two_folds (r, &lo, &hi) == 0)
    {
      tap_close (r->folds[lo].omega, 1.1701620390, 1e-7,
                 "H = 7, zeta = 0.01: lower fold (doc/validation.md)");
      tap_close (r->folds[hi].omega, 2.2115438286, 1e-7,
                 "H = 7, zeta = 0.01: upper fold (doc/validation.md)");
      tap_close (r->peak.omega, 2.2114954, 1e-6,
                 "H = 7, zeta = 0.01: peak Omega (doc/validation.md)");
      tap_close (r->peak.A1, 2.23570769, 1e-6,
                 "H = 7, zeta = 0.01: peak A1 (doc/validation.md)");
      tap_diag ("H = 7, zeta = 0.01 errors: folds %.2e %.2e, peak %.2e %.2e",
                r->folds[lo].omega - 1.1701620390,
                r->folds[hi].omega - 2.2115438286, r->peak.omega - 2.2114954,
                r->peak.A1 - 2.23570769);
      tap_ok (r->peak.stable == 1 && r->peak_exact,
              "H = 7, zeta = 0.01: the peak is a located, stable maximum");
      check_stability (r, "H = 7, zeta = 0.01");
    }
  else
    tap_ok (0, "H = 7, zeta = 0.01: two folds");
  iso_frf_result_free (r);

  /* ---- H = 7, zeta = 0.05, Hill and monodromy ---- */
  r = trace (0.05, 7, ISO_FRF_STAB_HILL);
  rm = trace (0.05, 7, ISO_FRF_STAB_MONODROMY);
  if (r != NULL && two_folds (r, &lo, &hi) == 0)
    {
      tap_close (r->folds[lo].omega, 1.1579517117, 1e-7,
                 "H = 7, zeta = 0.05: lower fold (doc/validation.md)");
      tap_close (r->folds[hi].omega, 1.2287354913, 1e-7,
                 "H = 7, zeta = 0.05: upper fold (doc/validation.md)");
      tap_close (r->peak.omega, 1.2246702, 1e-6,
                 "H = 7, zeta = 0.05: peak Omega (doc/validation.md)");
      tap_close (r->peak.A1, 0.81436021, 1e-6,
                 "H = 7, zeta = 0.05: peak A1 (doc/validation.md)");
      tap_diag ("H = 7, zeta = 0.05 errors: folds %.2e %.2e, peak %.2e %.2e",
                r->folds[lo].omega - 1.1579517117,
                r->folds[hi].omega - 1.2287354913, r->peak.omega - 1.2246702,
                r->peak.A1 - 0.81436021);
      check_stability (r, "H = 7, zeta = 0.05, Hill");
    }
  else
    tap_ok (0, "H = 7, zeta = 0.05: two folds");
  if (rm != NULL && two_folds (rm, &lo, &hi) == 0)
    {
      check_stability (rm, "H = 7, zeta = 0.05, monodromy");
      if (r != NULL && r->nunstable == 1 && rm->nunstable == 1)
        {
          tap_close (rm->unstable[0], r->unstable[0], 1e-9,
                     "monodromy and Hill: same unstable interval start");
          tap_close (rm->unstable[1], r->unstable[1], 1e-9,
                     "monodromy and Hill: same unstable interval end");
        }
    }
  else
    tap_ok (0, "H = 7, zeta = 0.05 monodromy: two folds");
  iso_frf_result_free (r);
  iso_frf_result_free (rm);
  return tap_done ();
}
