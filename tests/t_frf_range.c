/* tests/t_frf_range.c -- ranges that contain the answer (iso_frf.h):
 *   - a largest value on a range end is no peak: QZS at the defaults over
 *     0.05:5 (its resonance lies at 0.033) gives peak_where RANGE_END,
 *     peak_at_range_end, not exact; over 0.01:5 a located maximum;
 *   - iso_frf_trace_auto from 0.05:5 moves W0 to 0.025 once and finds the
 *     peak of the plain 0.01:5 trace (1e-8);
 *   - the H = 1 Duffing at F = 0.3, zeta = 0.01 from 0.5:3 (peak near 3.67,
 *     outside): auto extends W1 to 6, the peak equals the single-harmonic
 *     closed form A^2 = s, 3 beta z^2 s^2 + 4 z^2 (1 - z^2) s - F^2 = 0,
 *     W^2 = 1 + 3/4 beta s - 2 z^2, to 1e-7; the largest stable response
 *     is the peak when that is stable, else the upper fold, never above
 *     any stable point's A1;
 *   - duffing-base at the defaults (zeta 0.01, Zhat 0.1: the hardening
 *     resonance grows without bound, 3/4 beta Zhat^2 / (4 zeta^2) > 1)
 *     stays uncontained after 4 extensions, W1 = 3 * 2^4, with a message;
 *   - bad options: W0 = 0, factor 1 (CONT_EINVAL). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_frf.h"
#include "tap.h"

static iso_model *
model (const char *name, const char *set1, const char *set2)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  if (m == NULL)
    return NULL;
  if (set1)
    iso_model_set_str (m, set1);
  if (set2)
    iso_model_set_str (m, set2);
  if (iso_model_build (m) != CONT_OK)
    {
      iso_model_free (m);
      return NULL;
    }
  return m;
}

static iso_frf_result *
plain (const iso_model *m, double w0, double w1, size_t nh)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  par.omega_start = w0;
  par.omega_end = w1;
  par.nh = nh;
  iso_frf_run (m, &par, NULL, NULL, &r);
  return r;
}

static void
qzs_cases (void)
{
  iso_model *m = model ("qzs", NULL, NULL);
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *a = plain (m, 0.05, 5.0, 7), *b = plain (m, 0.01, 5.0, 7);
  iso_frf_result *r = NULL;
  iso_frf_auto_info info;
  int st;
  tap_ok (a && a->has_peak && a->peak_where == ISO_FRF_PEAK_RANGE_END
              && a->peak_at_range_end && !a->peak_exact && a->peak.index == 0,
          "qzs over 0.05:5: the largest T_a (%g at %g) is flagged as on the "
          "range end", a ? a->peak.A1 : NAN, a ? a->peak.omega : NAN);
  tap_ok (b && b->has_peak && b->peak_where == ISO_FRF_PEAK_MAXIMUM
              && !b->peak_at_range_end && b->peak_exact
              && fabs (b->peak.A1 - 1.17) < 0.01
              && fabs (b->peak.omega - 0.033) < 0.001,
          "qzs over 0.01:5: a located peak T_a %.6g at Omega %.6g",
          b ? b->peak.A1 : NAN, b ? b->peak.omega : NAN);
  par.omega_start = 0.05;
  par.omega_end = 5.0;
  st = iso_frf_trace_auto (m, &par, NULL, NULL, NULL, NULL, &r, &info);
  tap_ok (st == CONT_OK && r && info.contained && info.extensions == 1
              && info.low == 1 && info.high == 0
              && fabs (info.omega_start - 0.025) < 1e-15
              && info.omega_end == 5.0 && info.start0 == 0.05
              && info.message[0] == '\0',
          "qzs auto from 0.05:5: W0 moved once to %g (%zu extension(s), %s)",
          info.omega_start, info.extensions, info.message);
  if (r && b)
    {
      tap_close (r->peak.A1, b->peak.A1, 1e-8, "auto peak T_a = plain 0.01:5");
      tap_close (r->peak.omega, b->peak.omega, 1e-8,
                 "auto peak Omega = plain 0.01:5");
    }
  iso_frf_result_free (r);
  r = NULL;
  par.omega_start = 0.0;
  st = iso_frf_trace_auto (m, &par, NULL, NULL, NULL, NULL, &r, &info);
  tap_ok (st == CONT_EINVAL && r == NULL, "auto with W0 = 0: CONT_EINVAL");
  {
    iso_frf_auto_params ap;
    memset (&ap, 0, sizeof ap);
    ap.factor = 1.0;
    par.omega_start = 0.05;
    st = iso_frf_trace_auto (m, &par, NULL, &ap, NULL, NULL, &r, &info);
    tap_ok (st == CONT_EINVAL && r == NULL, "auto with factor 1: CONT_EINVAL");
  }
  iso_frf_result_free (a);
  iso_frf_result_free (b);
  iso_model_free (m);
}

static void
duffing_case (void)
{
  const double z = 0.01, F = 0.3, beta = 1.0;
  double qa = 3 * beta * z * z, qb = 4 * z * z * (1 - z * z), qc = -F * F;
  double s = (-qb + sqrt (qb * qb - 4 * qa * qc)) / (2 * qa);
  double Apk = sqrt (s), Wpk = sqrt (1 + 0.75 * beta * s - 2 * z * z);
  iso_model *m = model ("duffing", "zeta=0.01", "F=0.3");
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf_auto_info info;
  size_t i, above = 0;
  int st;
  par.nh = 1;
  par.omega_start = 0.5;
  par.omega_end = 3.0;
  st = iso_frf_trace_auto (m, &par, NULL, NULL, NULL, NULL, &r, &info);
  tap_ok (st == CONT_OK && r && info.contained && info.omega_end == 6.0
              && info.high == 1 && info.low == 0,
          "duffing H 1, F 0.3 auto from 0.5:3: W1 moved to %g (%s)",
          info.omega_end, info.message);
  if (r == NULL)
    return;
  tap_ok (r->peak_exact && r->peak_where == ISO_FRF_PEAK_MAXIMUM,
          "duffing auto: the peak is a located maximum");
  tap_close (r->peak.A1, Apk, 1e-7, "duffing auto: peak A1 = closed form");
  tap_close (r->peak.omega, Wpk, 1e-7, "duffing auto: peak Omega = closed "
             "form");
  for (i = 0; i < r->npoints; i++)
    if (r->stable[i] == 1 && r->A1[i] > r->peak_stable.A1 * (1 + 1e-12))
      above++;
  tap_ok (r->has_peak_stable && above == 0
              && r->peak_stable.A1 <= r->peak.A1 * (1 + 1e-12),
          "duffing auto: no stable point above the stable peak %g (%s)",
          r->peak_stable.A1, r->peak.stable ? "the peak is stable"
                                            : "the peak is unstable");
  if (r->peak.stable == 1)
    tap_ok (r->peak_stable_where == ISO_FRF_PEAK_MAXIMUM
                && r->peak_stable.index == r->peak.index,
            "duffing auto: the stable peak is the (stable) peak");
  else
    tap_ok (r->peak_stable_where == ISO_FRF_PEAK_BOUNDARY
                && r->peak_stable.type == CONT_EV_FOLD,
            "duffing auto: the stable peak is at the upper fold");
  iso_frf_result_free (r);
  iso_model_free (m);
}

static void
unbounded_case (void)
{
  iso_model *m = model ("duffing-base", NULL, NULL);
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf_auto_info info;
  par.omega_start = 0.5;
  par.omega_end = 3.0;
  iso_frf_trace_auto (m, &par, NULL, NULL, NULL, NULL, &r, &info);
  tap_ok (r && !info.contained && info.extensions == 4
              && info.omega_end == 48.0 && info.message[0] != '\0'
              && r->peak_at_range_end,
          "duffing-base defaults (unbounded resonance): uncontained at "
          "Omega %g..%g after %zu extensions: %s", info.omega_start,
          info.omega_end, info.extensions, info.message);
  iso_frf_result_free (r);
  iso_model_free (m);
}

int
main (void)
{
  qzs_cases ();
  duffing_case ();
  unbounded_case ();
  return tap_done ();
}
