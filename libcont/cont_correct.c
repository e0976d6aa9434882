/* libcont/cont_correct.c -- the corrector of the continuation stepper.
 *
 * Extended unknown y = (x, lambda), N = n + 1, weighted inner product
 *   <a, b> = sum_i a_i b_i + theta^2 a_n b_n,   theta = lambda_scale.
 * Corrector:  Newton on  R(y) = 0,  <tb, y - yp> = 0, i.e. with the
 *   bordered Jacobian  A = [[R_x, R_lambda], [(W tb)^T]]  (LAPACK dgetrf);
 *   or on the sphere  |y - yc| = r  (last row (W (y - yc))^T, value half
 *   the squared-distance defect) for the corner pass.
 * Converged when |R|_inf <= 1e3 epsabs_r (1 + |y|_inf) and the update
 *   |dy|_inf <= epsrel_x (1 + |y|_inf), the residual checked once more at
 *   the updated point.  The tangent follows from the last factorization
 *   (cont_unit_tangent).
 * Work bounds: max_evals residuals per run, max_step_evals per step
 *   (CONT_EMAXITER, the points so far are kept). */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "cont_internal.h"

int
cont_eval_residual (cont_stepper *s, const double y[])
{
  int st;
  cont_sync_p (s, y);
  s->nfev++;
  if (s->par.max_evals > 0 && s->nfev - s->nfev_run0 > s->par.max_evals)
    return cont_set_error (s->errmsg, CONT_EMAXITER,
                           "more than max_evals = %zu residual evaluations "
                           "(at lambda = %.10g)", s->par.max_evals, y[s->n]);
  if (s->par.max_step_evals > 0
      && s->nfev - s->nfev_step > s->par.max_step_evals)
    return cont_set_error (s->errmsg, CONT_EMAXITER,
                           "one step needed more than max_step_evals = %zu "
                           "residual evaluations (at lambda = %.10g)",
                           s->par.max_step_evals, y[s->n]);
  st = cont_call_residual (&s->m, y, s->p, s->r);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "model residual failed (status %d) at lambda = %.10g",
                           st, y[s->n]);
  return st; /* 0 or > 0 (recoverable) */
}

int
cont_eval_jacobian (cont_stepper *s, const double y[])
{
  size_t n = s->n;
  int st;
  unsigned done = 0;
  cont_sync_p (s, y);
  s->njev++;
  if (s->m.jacobian)
    {
      st = s->m.jacobian (n, y, s->m.np, s->p, s->par.ip,
                          CONT_WANT_DX | CONT_WANT_DP, s->Jw, s->dp, &done,
                          s->m.params);
      if (st == 0 && !(done & CONT_WANT_DP))
        st = cont_fdjac (&s->m, y, s->p, s->par.ip, s->par.fd_h, NULL, s->dp,
                         s->fdw);
      if (st == 0 && !(done & CONT_WANT_DX))
        st = cont_fdjac (&s->m, y, s->p, s->par.ip, s->par.fd_h, s->Jw, NULL,
                         s->fdw);
    }
  else
    st = cont_fdjac (&s->m, y, s->p, s->par.ip, s->par.fd_h, s->Jw, s->dp,
                     s->fdw);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "model Jacobian failed (status %d) at lambda = %.10g",
                           st, y[s->n]);
  if (st == 0)
    {
      size_t i;
      for (i = 0; i < n * n; i++)
        if (!isfinite (s->Jw[i]))
          return 1;
      for (i = 0; i < n; i++)
        if (!isfinite (s->dp[i]))
          return 1;
    }
  return st;
}

int
cont_factor_bordered (cont_stepper *s, const double tb[], int *detsign)
{
  size_t n = s->n, N = s->N, i, j;
  double th2 = s->par.lambda_scale * s->par.lambda_scale;
  lapack_int info;
  int sg = 1;
  for (i = 0; i < n; i++)
    {
      memcpy (s->A + i * N, s->Jw + i * n, n * sizeof (double));
      s->A[i * N + n] = s->dp[i];
    }
  for (j = 0; j < n; j++)
    s->A[n * N + j] = tb[j];
  s->A[n * N + n] = th2 * tb[n];
  /* The row-major A is the column-major A^T: factor that (no transposed
   * copy inside LAPACKE) and solve with trans = 'T'; det A = det A^T. */
  info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) N, (lapack_int) N,
                              s->A, (lapack_int) N, s->ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    return CONT_ESING;
  for (i = 0; i < N; i++)
    {
      if (s->A[i * N + i] < 0.0)
        sg = -sg;
      if ((size_t) s->ipiv[i] != i + 1)
        sg = -sg;
    }
  if (detsign)
    *detsign = sg;
  return 0;
}

int
cont_solve_factored (cont_stepper *s, double b[])
{
  lapack_int info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'T',
                                         (lapack_int) s->N, 1, s->A,
                                         (lapack_int) s->N, s->ipiv, b,
                                         (lapack_int) s->N);
  return info < 0 ? CONT_ELAPACK : 0;
}

/* Newton corrector of y on the hyperplane <tb, y - yp> = 0, or on the
 * sphere |y - yp| = rsph if rsph > 0 (tb unused).  As cont_correct. */
static int
correct_on (cont_stepper *s, double y[], const double yp[], const double tb[],
            double rsph, double tnew[], double Jout[], int *detsign,
            size_t *nit)
{
  size_t n = s->n, N = s->N, it, i;
  int st;
  for (it = 0; it < s->par.max_newton; it++)
    {
      double rn, dyn, yn, c = 0.0;
      st = cont_eval_residual (s, y);
      if (st)
        return st;
      rn = cont_norm_inf (n, s->r);
      for (i = 0; i < N; i++)
        s->yw[i] = y[i] - yp[i];
      if (rsph > 0.0)
        {
          /* sphere |y - yp| = rsph: gradient row y - yp, value half the
           * squared-distance defect */
          memcpy (s->tsph, s->yw, N * sizeof (double));
          tb = s->tsph;
          c = 0.5 * (cont_wdot (s, s->yw, s->yw) - rsph * rsph);
        }
      else
        c = cont_wdot (s, tb, s->yw);
      st = cont_eval_jacobian (s, y);
      if (st)
        return st;
      st = cont_factor_bordered (s, tb, detsign);
      if (st == CONT_ELAPACK)
        return cont_set_error (s->errmsg, CONT_ELAPACK,
                               "dgetrf: illegal argument");
      if (st)
        return 2; /* singular: recoverable by a different step */
      for (i = 0; i < n; i++)
        s->rhs[i] = -s->r[i];
      s->rhs[n] = -c;
      if (cont_solve_factored (s, s->rhs))
        return cont_set_error (s->errmsg, CONT_ELAPACK,
                               "dgetrs: illegal argument");
      dyn = cont_norm_inf (N, s->rhs);
      for (i = 0; i < N; i++)
        y[i] += s->rhs[i];
      yn = cont_norm_inf (N, y);
      if (!isfinite (dyn) || !isfinite (yn))
        return 1;
      if (dyn > 1e3 * (1.0 + yn))
        return 1; /* diverging */
      if (rn <= s->par.epsabs_r * (1.0 + yn) * 1e3
          && dyn <= s->par.epsrel_x * (1.0 + yn))
        {
          /* one more residual check at the updated point */
          st = cont_eval_residual (s, y);
          if (st)
            return st;
          if (cont_norm_inf (n, s->r) > s->par.epsabs_r * (1.0 + yn) * 1e3)
            continue;
          st = cont_unit_tangent (s, tnew);
          if (st)
            return st;
          if (Jout)
            memcpy (Jout, s->Jw, n * n * sizeof (double));
          *nit = it + 1;
          return 0;
        }
    }
  return 1;
}

int
cont_correct (cont_stepper *s, double y[], const double yp[],
              const double tb[], double tnew[], double Jout[], int *detsign,
              size_t *nit)
{
  return correct_on (s, y, yp, tb, 0.0, tnew, Jout, detsign, nit);
}

int
cont_correct_sphere (cont_stepper *s, double y[], const double yc[],
                     double rsph, double tnew[], double Jout[], int *detsign,
                     size_t *nit)
{
  return correct_on (s, y, yc, NULL, rsph, tnew, Jout, detsign, nit);
}

int
cont_correct_lambda (cont_stepper *s, double y[], int dir, double tnew[],
                     double Jout[], int *detsign, size_t *nit)
{
  size_t N = s->N;
  memset (s->tw, 0, N * sizeof (double));
  s->tw[s->n] = (double) dir / (s->par.lambda_scale * s->par.lambda_scale);
  memcpy (s->ypr, y, N * sizeof (double)); /* the predictor */
  return cont_correct (s, y, s->ypr, s->tw, tnew, Jout, detsign, nit);
}
