/* libcont/td.h -- time-domain validation of harmonic-balance results.
 *
 * Part of isocont.  Integrates the system of an hb_system (doc/methods.md)
 *
 *     M q'' + C q' + K q + f_nl(theta, q, q') + F_fd = f_ex(theta),
 *     theta = omega tau,
 *
 * with GSL odeiv2 (rk8pd, tight tolerances) to a periodic steady state,
 * extracts its harmonics on a plan, and sweeps omega up or down, each
 * frequency starting from the state reached at the previous one, so that
 * coexisting branches are caught.  f_ex(theta) is synthesised from the
 * system's excitation coefficients.  Only smooth, pointwise forces are
 * integrated here (force_jac HB_JAC_NONE or HB_JAC_LOCAL, called with
 * nt = 1); hysteretic or frequency-domain models bring their own
 * integrators (isolators/).
 */
#ifndef TD_H
#define TD_H

#include <stddef.h>
#include "hb.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
  double epsabs, epsrel;     /* odeiv2 tolerances                           */
  size_t min_periods;        /* transient periods always integrated         */
  size_t max_periods;        /* give up (CONT_EMAXITER) after this many     */
  double steady_tol;         /* steady when the state after one period
                                differs from the one before by <= tol
                                (relative to 1 + |state|)                   */
  size_t samples;            /* samples per period for harmonic extraction */
} td_params;

/* Defaults: epsabs = 1e-12, epsrel = 1e-11, min_periods = 20,
 * max_periods = 20000, steady_tol = 1e-9, samples = 256. */
td_params td_params_default (void);

/* Integrates from the state y = (q, q') (2 ndof values, updated in place)
 * at theta = 0 over 'periods' periods of 2 pi / omega at parameters p. */
int td_integrate (const hb_system *sys, const double p[], double omega,
                  double y[], double periods, const td_params *par);

/* Integrates from y (updated) to a periodic steady state at frequency
 * omega, then records one period and writes its coefficients on plan hp
 * into X (hb_plan_size(hp) values; harmonics outside the plan's set are
 * dropped).  *periods receives the periods used (may be NULL).  Returns
 * CONT_OK, CONT_EMAXITER (not steady: X holds the last period), or an
 * error. */
int td_steady (const hb_system *sys, const double p[], double omega,
               double y[], const hb_plan *hp, const td_params *par,
               double X[], size_t *periods);

/* Records the trajectory: integrates from y (2 ndof values, updated) at
 * theta = 0 over 'periods' whole periods of T = 2 pi / omega, writing
 * the state at t = j T / N into out[j * 2 ndof ..] for j = 0 .. periods N
 * (out: (periods N + 1) 2 ndof values, the caller's).  Returns CONT_OK,
 * CONT_EINVAL (N or periods 0), CONT_ENAN or an integration error (out
 * holds the rows reached). */
int td_record (const hb_system *sys, const double p[], double omega,
               double y[], size_t periods, size_t N, const td_params *par,
               double out[]);

/* Sweeps omega[0..nw-1] in the given order (so pass an increasing list for
 * an up sweep, decreasing for down), starting from y (2 ndof values,
 * updated to the final state), and writes the steady-state coefficients of
 * frequency j into X[j*n .. j*n + n - 1] (n = hb_plan_size(hp)).  The
 * parameter vector p is copied and its omega entry set per frequency.
 * Returns CONT_OK or the first error (X holds what was finished before). */
int td_sweep (const hb_system *sys, const double p[], const double omega[],
              size_t nw, double y[], const hb_plan *hp, const td_params *par,
              double X[]);

#ifdef __cplusplus
}
#endif

#endif /* TD_H */
