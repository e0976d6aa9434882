/* optim/opt_peak.c -- the direct peak search of an evaluation (see opt.h):
 * the maximum of T_a(Omega) on the branch by Brent's method, each value a
 * Newton solve at fixed Omega warm-started from the nearest Omega already
 * solved, bracketed first from the peak of the nearest earlier design. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include "opt_internal.h"

/* A1 at Omega w on the branch: Newton at fixed Omega from the nearest
 * Omega already solved in this search. */
static double
dp_eval (opt_problem *op, iso_frf *f, double w, int *st)
{
  size_t i, jn = 0;
  double bd = HUGE_VAL;
  iso_output o;
  for (i = 0; i < op->dp_n; i++)
    if (fabs (op->dp_w[i] - w) < bd)
      bd = fabs (op->dp_w[i] - w), jn = i;
  memcpy (op->dp_work, op->dp_X + jn * op->n, op->n * sizeof *op->dp_work);
  memcpy (op->dp_pv, op->dp_p, op->np * sizeof *op->dp_pv);
  op->dp_pv[0] = w;
  *st = iso_frf_solve (f, op->dp_pv, op->dp_work);
  if (*st != CONT_OK && op->dp_n > 0)
    {
      /* natural-parameter substeps from the nearest solved Omega (kinks
       * of friction models at stick-slip transitions) */
      int k, nsub = 8;
      double wn = op->dp_w[jn];
      memcpy (op->dp_work, op->dp_X + jn * op->n,
              op->n * sizeof *op->dp_work);
      for (k = 1; k <= nsub; k++)
        {
          op->dp_pv[0] = wn + (w - wn) * (double) k / (double) nsub;
          *st = iso_frf_solve (f, op->dp_pv, op->dp_work);
          if (*st != CONT_OK)
            break;
        }
    }
  if (*st != CONT_OK)
    return NAN;
  *st = iso_frf_point (f, op->dp_work, op->dp_pv, &o, NULL);
  if (*st != CONT_OK || !isfinite (o.A1))
    {
      if (*st == CONT_OK)
        *st = CONT_ENAN;
      return NAN;
    }
  if (op->dp_n < OPT_DP_MAX)
    {
      op->dp_w[op->dp_n] = w;
      op->dp_A[op->dp_n] = o.A1;
      memcpy (op->dp_X + op->dp_n * op->n, op->dp_work,
              op->n * sizeof *op->dp_work);
      op->dp_n++;
    }
  return o.A1;
}

typedef struct
{
  opt_problem *op;
  iso_frf *f;
} dp_ctx;

static double
dp_gsl (double w, void *params)
{
  dp_ctx *c = params;
  int st;
  double a = dp_eval (c->op, c->f, w, &st);
  if (st == CONT_OK && !isfinite (a))
    st = CONT_ENAN; /* GSL's minimiser signals a non-finite value */
  if (st != CONT_OK)
    {
      c->op->dp_fail = st;
      return 1e300;
    }
  return -a;
}

/* Brent's method on -A1 in the bracket a < m < b (A1(m) above both
 * ends).  Returns CONT_OK with the maximum and its Omega, or the status of
 * a failed solve. */
static int
brent_max (opt_problem *op, iso_frf *f, double a, double m, double b,
           double fa, double fm, double fb, double *peak, double *peak_w)
{
  dp_ctx c;
  gsl_function F;
  int it;
  c.op = op;
  c.f = f;
  F.function = dp_gsl;
  F.params = &c;
  op->dp_fail = CONT_OK;
  /* GSL signals a bracket a < m < b, fm > fa, fb that does not hold
   * (m -+ h may round to m) */
  if (!(a < m && m < b && fm > fa && fm > fb)
      || gsl_min_fminimizer_set_with_values (op->gm, &F, m, -fm, a, -fa, b,
                                             -fb)
      != GSL_SUCCESS)
    return CONT_EGSL;
  for (it = 0; it < 100; it++)
    {
      double lo, hi;
      if (gsl_min_fminimizer_iterate (op->gm) != GSL_SUCCESS)
        break;
      if (op->dp_fail != CONT_OK)
        return op->dp_fail;
      lo = gsl_min_fminimizer_x_lower (op->gm);
      hi = gsl_min_fminimizer_x_upper (op->gm);
      if (hi - lo < op->par.peak_tol * (1.0 + fabs (lo)))
        break;
    }
  if (op->dp_fail != CONT_OK)
    return op->dp_fail;
  *peak_w = gsl_min_fminimizer_x_minimum (op->gm);
  *peak = -gsl_min_fminimizer_f_minimum (op->gm);
  return CONT_OK;
}

int
opt_direct_peak (opt_problem *op, iso_frf *f, const double p[],
                 const arc_entry *src, double *peak, double *peak_w,
                 double xp[])
{
  double w0 = op->par.frf.omega_start, w1 = op->par.frf.omega_end;
  double h = op->par.peak_step * fmax (src->peak_w, 0.1), a, b, m, fa, fb, fm;
  int st, it;
  /* the seed is the other design's solution: solve at its Omega first */
  op->dp_p = p;
  op->dp_n = 1;
  op->dp_w[0] = src->peak_w;
  memcpy (op->dp_X, src->xp, op->n * sizeof *op->dp_X);
  m = src->peak_w;
  fm = dp_eval (op, f, m, &st);
  if (st != CONT_OK)
    return st;
  /* drop the seed entry (other design) so later warm starts use ours */
  memmove (op->dp_w, op->dp_w + 1, (op->dp_n - 1) * sizeof *op->dp_w);
  memmove (op->dp_A, op->dp_A + 1, (op->dp_n - 1) * sizeof *op->dp_A);
  memmove (op->dp_X, op->dp_X + op->n, (op->dp_n - 1) * op->n
           * sizeof *op->dp_X);
  op->dp_n--;
  a = m - h;
  b = m + h;
  if (a < w0 || b > w1)
    return CONT_EINVAL;
  fa = dp_eval (op, f, a, &st);
  if (st != CONT_OK)
    return st;
  fb = dp_eval (op, f, b, &st);
  if (st != CONT_OK)
    return st;
  for (it = 0; it < 30 && !(fm >= fa && fm >= fb); it++)
    {
      if (fa > fm)
        {
          b = m, fb = fm;
          m = a, fm = fa;
          h *= 1.6;
          a = m - h;
          if (a < w0)
            return CONT_EINVAL; /* maximum at the range start */
          fa = dp_eval (op, f, a, &st);
        }
      else
        {
          a = m, fa = fm;
          m = b, fm = fb;
          h *= 1.6;
          b = m + h;
          if (b > w1)
            return CONT_EINVAL; /* maximum at the range end */
          fb = dp_eval (op, f, b, &st);
        }
      if (st != CONT_OK)
        return st;
    }
  if (!(fm >= fa && fm >= fb))
    return CONT_EMAXITER;
  if (fm == fa || fm == fb)
    {
      /* flat: accept the middle value */
      *peak = fm;
      *peak_w = m;
    }
  else
    {
      st = brent_max (op, f, a, m, b, fa, fm, fb, peak, peak_w);
      if (st != CONT_OK)
        return st;
    }
  /* solution at the peak: the stored point nearest peak_w, re-solved */
  fm = dp_eval (op, f, *peak_w, &st);
  if (st != CONT_OK)
    return st;
  if (fm > *peak)
    *peak = fm;
  memcpy (xp, op->dp_work, op->n * sizeof *xp);
  return CONT_OK;
}
