/* isolators/analysis/iso_frf_range.c -- FRF ranges that contain the answer
 * (see iso_frf.h, iso_frf_trace_auto; doc/methods.md, "Ranges").
 *
 * Part of isocont.  Traces over the given range and moves an end out by a
 * factor while the peak or the largest stable response lies on it, or the
 * branch turned back and left by the low end; bounded by a floor, a cap
 * and a number of retraces. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso_frf.h"

/* Which ends of r's range [w0, w1] must move: bit 1 the low end, bit 2
 * the high end. */
static int
auto_needs (const iso_frf_result *r, double w0, double w1)
{
  int need = 0;
  size_t n = r->npoints;
  double tol = 1e-6 * (w1 - w0);
  if (n == 0)
    return 0;
  /* the peak (any stability) on the first or the last point */
  if (r->has_peak && r->peak_where == ISO_FRF_PEAK_RANGE_END)
    need |= (r->peak.index == 0) ? 1 : 0;
  if (r->has_peak_stable && r->peak_stable_where == ISO_FRF_PEAK_RANGE_END)
    need |= (r->peak_stable.index == 0) ? 1 : 0;
  /* on the last point, where it ends at W1 (not an early stop) */
  if (r->omega[n - 1] >= w1 - tol)
    {
      if (r->has_peak && r->peak_where == ISO_FRF_PEAK_RANGE_END
          && r->peak.index == n - 1)
        need |= 2;
      if (r->has_peak_stable
          && r->peak_stable_where == ISO_FRF_PEAK_RANGE_END
          && r->peak_stable.index == n - 1)
        need |= 2;
    }
  /* covered, but the branch came back and left by the low end */
  if (r->status == CONT_OK && n > 1
      && r->omega[n - 1] - w0 < w1 - r->omega[n - 1])
    need |= 1;
  return need;
}

/* One trace of m over [w0, w1] (a fresh object: the range is part of its
 * stepper).  Returns the status; *res as for iso_frf_trace. */
static int
auto_trace (const iso_model *m, const iso_frf_params *par, const double p[],
            double w0, double w1, iso_frf_progress_fn progress, void *data,
            iso_frf_result **res)
{
  iso_frf_params P = *par;
  iso_frf *f;
  int st;
  P.omega_start = w0;
  P.omega_end = w1;
  f = iso_frf_alloc (m, &P, &st);
  if (f == NULL)
    return st;
  st = iso_frf_trace (f, p, NULL, progress, data, res);
  iso_frf_free (f);
  return st;
}

/* The message of a range that stays uncontained after the retraces. */
static void
auto_why (iso_frf_auto_info *I, int need, const char *what)
{
  snprintf (I->message, sizeof I->message,
            "%s: the %s still at the %s end of Omega %g..%g",
            what, (need & 1) && (need & 2) ? "answer is" : "peak is",
            (need & 1) && (need & 2) ? "low and high"
            : (need & 1)             ? "low"
                                     : "high",
            I->omega_start, I->omega_end);
}

int
iso_frf_trace_auto (const iso_model *m, const iso_frf_params *par,
                    const double p[], const iso_frf_auto_params *ap,
                    iso_frf_progress_fn progress, void *data,
                    iso_frf_result **res, iso_frf_auto_info *info)
{
  iso_frf_params P = par ? *par : iso_frf_params_default ();
  iso_frf_auto_params A;
  iso_frf_auto_info I;
  double floor_w, cap_w;
  int st, need;

  if (res)
    *res = NULL;
  memset (&A, 0, sizeof A);
  if (ap)
    A = *ap;
  if (A.factor == 0)
    A.factor = 2.0;
  if (A.max_extensions == 0)
    A.max_extensions = 4;
  if (m == NULL || res == NULL || !(A.factor > 1) || !isfinite (A.factor)
      || !(P.omega_start > 0) || !(P.omega_start < P.omega_end)
      || !isfinite (P.omega_end) || A.omega_floor < 0 || A.omega_cap < 0)
    return CONT_EINVAL;
  floor_w = A.omega_floor > 0
                ? A.omega_floor
                : P.omega_start / pow (A.factor, (double) A.max_extensions);
  cap_w = A.omega_cap > 0
              ? A.omega_cap
              : P.omega_end * pow (A.factor, (double) A.max_extensions);
  P.peaks = 1;
  memset (&I, 0, sizeof I);
  I.start0 = I.omega_start = P.omega_start;
  I.end0 = I.omega_end = P.omega_end;
  st = auto_trace (m, &P, p, I.omega_start, I.omega_end, progress, data, res);
  /* a trace stopped by the caller (progress) is not retraced */
  while (*res != NULL && st != CONT_ESTOPPED
         && (need = auto_needs (*res, I.omega_start, I.omega_end)) != 0)
    {
      iso_frf_result *r2 = NULL;
      double w0 = I.omega_start, w1 = I.omega_end;
      int st2;
      if ((need & 1) && w0 > floor_w)
        w0 = fmax (w0 / A.factor, floor_w);
      if ((need & 2) && w1 < cap_w)
        w1 = fmin (w1 * A.factor, cap_w);
      if (I.extensions >= A.max_extensions
          || (w0 == I.omega_start && w1 == I.omega_end))
        {
          auto_why (&I, need, "range limit reached");
          break;
        }
      st2 = auto_trace (m, &P, p, w0, w1, progress, data, &r2);
      if (r2 == NULL || (st2 != CONT_OK && st == CONT_OK))
        {
          snprintf (I.message, sizeof I.message,
                    "extending to Omega %g..%g failed (%.120s); kept %g..%g", w0,
                    w1, r2 && r2->message[0] ? r2->message
                                             : iso_strerror (st2),
                    I.omega_start, I.omega_end);
          iso_frf_result_free (r2);
          break;
        }
      iso_frf_result_free (*res);
      *res = r2;
      st = st2;
      I.low += (w0 != I.omega_start);
      I.high += (w1 != I.omega_end);
      I.omega_start = w0;
      I.omega_end = w1;
      I.extensions++;
    }
  need = *res ? auto_needs (*res, I.omega_start, I.omega_end) : 0;
  I.contained = *res != NULL && need == 0 && I.message[0] == '\0';
  if (need != 0 && I.message[0] == '\0')
    auto_why (&I, need, "stopped");
  if (info)
    *info = I;
  return *res ? st : (st == CONT_OK ? CONT_ENOMEM : st);
}
