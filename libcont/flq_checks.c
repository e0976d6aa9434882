/* libcont/flq_checks.c -- invariants a set of Floquet multipliers obeys.
 *
 * Part of isocont (doc/methods.md, "Run-time checks").  For the
 * variational equation y' = A(tau) y of a second-order system,
 * A = [[0, I], [-M^-1 Kt, -M^-1 Ct]], Liouville's formula gives
 *
 *     prod mu_i = det Y(T) = exp(int_0^T tr A dtau)
 *               = exp(-T <tr(M^-1 (C + df/dq'))>),
 *
 * <.> the average over the period T = 2 pi / omega, so the sum of
 * log |mu_i| equals -T <tr> and the product is real and positive.  Hill's
 * method on the truncated set gives exponents whose sum obeys the same
 * identity when the right 2 ndof were selected (a wrong pick, a shifted
 * copy lambda + i k omega of another family, changes the real parts).
 * Only for a pointwise force with local derivatives (or none): a
 * history-dependent (hysteretic) force or a frequency-domain term (loss
 * matrices, describing functions) has no such identity, its linearisation
 * being no ODE on the 2 ndof states.
 */
#include <math.h>
#include <string.h>
#include "flq_internal.h"

/* Phases at which the time-domain average of the trace is sampled: at
 * least this many, and twice the plan's AFT sample count. */
#define FLQ_CHECK_NT_MIN 64

/* The critical multiplier counts as real when |Im mu| <= this times
 * (1 + |mu|), as in flq_classify. */
#define FLQ_EVENT_REAL_TOL FLQ_REAL_TOL

/* tr(Minv A) for ndof x ndof row-major matrices. */
static double
trace_prod (size_t ndof, const double Minv[], const double A[])
{
  size_t i, j;
  double s = 0.0;
  for (i = 0; i < ndof; i++)
    for (j = 0; j < ndof; j++)
      s += Minv[i * ndof + j] * A[j * ndof + i];
  return s;
}

/* <tr(M^-1 df/dq')> over the period from the pointwise force, one
 * sample at a time (HB_JAC_LOCAL). */
static int
trace_time (flq_workspace *w, hb_model *hm, const double X[],
            const double p[], double omega, double *avg)
{
  const hb_system *sys = hb_model_system (hm);
  const hb_plan *hp = hb_model_plan (hm);
  const size_t ndof = w->ndof;
  size_t nt = 2 * hb_plan_nt (hp), j, i;
  double s = 0.0;
  if (nt < FLQ_CHECK_NT_MIN)
    nt = FLQ_CHECK_NT_MIN;
  for (j = 0; j < nt; j++)
    {
      double th = 2.0 * M_PI * (double) j / (double) nt;
      if (hb_eval (hp, X, th, w->q, w->dq) != CONT_OK)
        return CONT_EINVAL;
      for (i = 0; i < ndof; i++)
        w->qd[i] = omega * w->dq[i];
      memset (w->dfdq, 0, ndof * ndof * sizeof (double));
      memset (w->dfdqd, 0, ndof * ndof * sizeof (double));
      if (sys->force (ndof, 1, &th, w->q, w->qd, sys->np, p, w->f, w->dfdq,
                      w->dfdqd, sys->params)
          != 0)
        return CONT_EMODEL;
      s += trace_prod (ndof, w->Minv, w->dfdqd);
    }
  *avg = s / (double) nt;
  return isfinite (*avg) ? CONT_OK : CONT_ENAN;
}

int
flq_damping_trace (flq_workspace *w, hb_model *hm, const double X[],
                   const double p[], double *trace)
{
  const hb_system *sys;
  double avg = 0.0;
  int st;
  if (w == NULL || hm == NULL || X == NULL || p == NULL || trace == NULL)
    return CONT_EINVAL;
  sys = hb_model_system (hm);
  if (sys == NULL || sys->iomega >= sys->np || sys->ndof != w->ndof
      || hb_plan_nh (hb_model_plan (hm)) != w->nh)
    return CONT_EINVAL;
  /* a history-dependent force (the elements' internal states switch) or a
   * frequency-domain term (a loss matrix, a describing function): the
   * linearisation is no ODE on the 2 ndof states, no trace applies */
  if (sys->fdres != NULL || sys->hill_d1 != NULL
      || (sys->force != NULL && sys->force_jac != HB_JAC_LOCAL))
    return CONT_ENOTSUP;
  st = flq_linear_part (w, sys, p);
  if (st != CONT_OK)
    return st;
  if (sys->force != NULL)
    {
      st = trace_time (w, hm, X, p, p[sys->iomega], &avg);
      if (st != CONT_OK)
        return st;
    }
  *trace = trace_prod (w->ndof, w->Minv, w->Cm) + avg;
  return isfinite (*trace) ? CONT_OK : CONT_ENAN;
}

/* a reduced to (-pi, pi]. */
static double
wrap_pi (double a)
{
  a = fmod (a, 2.0 * M_PI);
  if (a > M_PI)
    a -= 2.0 * M_PI;
  else if (a < -M_PI)
    a += 2.0 * M_PI;
  return a;
}

int
flq_check_liouville (size_t m, const double mu_re[], const double mu_im[],
                     double trace, double omega, double tol,
                     double *defect)
{
  double T, slog = 0.0, sarg = 0.0, size = 0.0, d;
  size_t i;
  if (defect)
    *defect = NAN;
  if (m == 0 || mu_re == NULL || mu_im == NULL || !isfinite (trace)
      || !(omega > 0) || !isfinite (omega) || !(tol > 0))
    return -1;
  T = 2.0 * M_PI / omega;
  for (i = 0; i < m; i++)
    {
      double mod = hypot (mu_re[i], mu_im[i]);
      if (!(mod > 0) || !isfinite (mod))
        {
          if (defect)
            *defect = HUGE_VAL;
          return 0;
        }
      slog += log (mod);
      sarg += atan2 (mu_im[i], mu_re[i]);
      size += fabs (log (mod));
    }
  /* |log(prod mu) - (-T <tr>)| over the complex logarithm, relative to
   * the size of the logarithms involved (at least 1) */
  d = hypot (slog + T * trace, wrap_pi (sarg))
      / (1.0 + fmax (size, fabs (T * trace)));
  if (defect)
    *defect = d;
  return d <= tol;
}

int
flq_check_structure (size_t m, const double mu_re[], const double mu_im[],
                     size_t ndof, double trace, double tol)
{
  size_t i, j;
  if (m == 0 || mu_re == NULL || mu_im == NULL || !(tol > 0))
    return -1;
  for (i = 0; i < m; i++)
    {
      double mod = hypot (mu_re[i], mu_im[i]), best = HUGE_VAL;
      if (!isfinite (mod))
        return 0;
      if (fabs (mu_im[i]) <= FLQ_REAL_TOL * (1.0 + mod))
        continue;
      /* a complex multiplier has its conjugate in the set */
      for (j = 0; j < m; j++)
        if (j != i)
          best = fmin (best, hypot (mu_re[j] - mu_re[i], mu_im[j] + mu_im[i]));
      if (!(best <= tol * (1.0 + mod)))
        return 0;
      /* one DOF, damped: a complex pair has |mu|^2 = prod mu < 1 */
      if (ndof == 1 && trace > 0 && mod >= 1.0)
        return 0;
    }
  return 1;
}

/* Index of the multiplier closest to the unit circle. */
static size_t
critical (size_t m, const double mu_re[], const double mu_im[])
{
  size_t i, c = 0;
  double best = HUGE_VAL;
  for (i = 0; i < m; i++)
    {
      double d = fabs (hypot (mu_re[i], mu_im[i]) - 1.0);
      if (d < best)
        {
          best = d;
          c = i;
        }
    }
  return c;
}

cont_event
flq_critical_type (size_t m, const double mu_re[], const double mu_im[],
                   int reversal)
{
  size_t c;
  double mod;
  if (m == 0 || mu_re == NULL || mu_im == NULL)
    return CONT_EV_NONE;
  c = critical (m, mu_re, mu_im);
  mod = hypot (mu_re[c], mu_im[c]);
  if (!isfinite (mod))
    return CONT_EV_NONE;
  if (fabs (mu_im[c]) > FLQ_EVENT_REAL_TOL * (1.0 + mod))
    return CONT_EV_NS;
  if (mu_re[c] < 0)
    return CONT_EV_PD;
  return reversal ? CONT_EV_FOLD : CONT_EV_BRANCH;
}

int
flq_check_event (cont_event ev, size_t m, const double mu_re[],
                 const double mu_im[], int reversal)
{
  cont_event c;
  if (ev != CONT_EV_FOLD && ev != CONT_EV_BRANCH && ev != CONT_EV_PD
      && ev != CONT_EV_NS)
    return 1; /* nothing to compare: maxima, unclear stability changes */
  c = flq_critical_type (m, mu_re, mu_im, reversal);
  if (c == CONT_EV_NONE)
    return 0;
  /* a fold found by the tangent is a real multiplier through +1 */
  if (ev == CONT_EV_FOLD || ev == CONT_EV_BRANCH)
    return c == CONT_EV_FOLD || c == CONT_EV_BRANCH;
  return c == ev;
}
