/* libcont/cont_stepper.c -- pseudo-arclength continuation with events.
 *
 * Extended unknown y = (x, lambda), N = n + 1, weighted inner product
 *   <a, b> = sum_i a_i b_i + theta^2 a_n b_n,   theta = lambda_scale.
 * Predictor:  y_pred = y_k + ds t_k.
 * Corrector:  Newton on  R(y) = 0,  <t_k, y - y_pred> = 0, i.e. with the
 *   bordered Jacobian  A = [[R_x, R_lambda], [(W t_k)^T]]  (LAPACKE dgesv).
 * Tangent:    A z = e_N with A from the last corrector iteration,
 *   t_{k+1} = z / |z|, so that <t_k, t_{k+1}> > 0 (orientation).
 * Step size:  grown when the corrector needed <= newton_target iterations,
 *   shrunk when it needed more, or on failure (halving down to ds_min),
 *   or when the step is inconsistent (step_check): the angles between
 *   t_k, t_{k+1} and the secant y_{k+1} - y_k exceed max_angle, or lambda
 *   moved against the sign of t_lambda at both ends (two hidden folds, or
 *   a jump onto another part of the branch).  Still inconsistent at
 *   ds_min after the corner fallback: accepted only if t_{k+1} points
 *   along the secant (else CONT_ENOCONV; a flipped tangent is never
 *   accepted).  A step whose test functions change sign must not have
 *   jumped over a loop (sharp resonance): its midpoint and event points
 *   must lie near the chord, else it is retried shorter; it is retried
 *   shorter, too, when t_lambda at one of them has the opposite sign to
 *   both ends (two folds hidden in the step, e.g. a small S-bend).
 * Work bounds: max_evals residuals per run, max_step_evals per step
 *   (CONT_EMAXITER, the points so far are kept).
 * Events between y_k and y_{k+1}: sign changes of test functions
 *   fold: t_lambda;  BP: sign det A;  stability: the number of
 *   multipliers outside the unit circle;  user: g(x, p, t);
 * located by Illinois-secant (bisection for BP, and for a stability count
 * that changes while |mu| - 1 does not) in the arclength sigma of the
 * secondary predictor y_k + sigma t_k, each trial point corrected on
 * the hyperplane <t_k, y - y_k - sigma t_k> = 0; the count of unstable
 * multipliers decides the side of a stability bracket.  Labels: a fold
 * only where t_lambda changes sign; a real multiplier through +1 without
 * it is a branch point (BP); an event that cannot be located, or lies
 * across a corner, is reported at the point after it; at most
 * CONT_MAX_EVENTS_STEP events between two regular points. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cont_internal.h"
#include "flq.h"

enum
{
  G_FOLD = 0,
  G_BP = 1,
  G_STAB = 2,
  G_USER = 3
};

/* ---- small helpers ------------------------------------------------------ */
static double
wdot (const cont_stepper *s, const double a[], const double b[])
{
  double th = s->par.lambda_scale, acc = 0.0;
  size_t i;
  for (i = 0; i < s->n; i++)
    acc += a[i] * b[i];
  return acc + th * th * a[s->n] * b[s->n];
}

static void
sync_p (cont_stepper *s, const double y[])
{
  s->p[s->par.ip] = y[s->n];
}

void
cont_stepper_free (cont_stepper *s)
{
  if (!s)
    return;
  free (s->y);
  free (s->t);
  free (s->p);
  free (s->J);
  free (s->yprev);
  free (s->tprev);
  free (s->ypend);
  free (s->tpend);
  free (s->Jpend);
  free (s->mupend_re);
  free (s->mupend_im);
  free (s->yw);
  free (s->ypr);
  free (s->tsph);
  free (s->yanchor);
  free (s->evsave);
  free (s->evbest);
  free (s->r);
  free (s->A);
  free (s->rhs);
  free (s->tw);
  free (s->fdw);
  free (s->dp);
  free (s->Jw);
  free (s->ytry);
  free (s->ttry);
  free (s->ipiv);
  free (s->mu_re);
  free (s->mu_im);
  free (s->mu_re_prev);
  free (s->mu_im_prev);
  free (s);
}

cont_stepper *
cont_stepper_alloc (const cont_model *m, const cont_params *par, int *status)
{
  cont_stepper *s;
  size_t n, N, nmu;
  int st = CONT_EINVAL;

  if (!m || !par || !m->residual || m->n == 0 || m->np == 0
      || par->ip >= m->np || !(par->ds > 0.0) || !(par->ds_min > 0.0)
      || !(par->ds_max >= par->ds) || !(par->ds >= par->ds_min)
      || !(par->epsabs_r > 0.0) || !(par->epsrel_x > 0.0)
      || par->max_newton == 0 || !(par->grow > 1.0) || !(par->shrink > 0.0)
      || !(par->shrink < 1.0) || !(par->fd_h > 0.0)
      || !(par->lambda_scale > 0.0) || !(par->max_angle > 0.0)
      || !(par->eps_event > 0.0) || par->max_points == 0
      || !(par->lambda_min < par->lambda_max)
      || (par->stability && (!m->stability || m->nmu == 0)))
    goto fail_early;
  s = calloc (1, sizeof *s);
  if (!s)
    {
      st = CONT_ENOMEM;
      goto fail_early;
    }
  s->m = *m;
  s->par = *par;
  n = m->n;
  N = n + 1;
  nmu = m->nmu ? m->nmu : 1;
  s->n = n;
  s->N = N;
  s->y = calloc (N, sizeof (double));
  s->t = calloc (N, sizeof (double));
  s->p = calloc (m->np, sizeof (double));
  s->J = calloc (n * n, sizeof (double));
  s->yprev = calloc (N, sizeof (double));
  s->tprev = calloc (N, sizeof (double));
  s->ypend = calloc (N, sizeof (double));
  s->tpend = calloc (N, sizeof (double));
  s->Jpend = calloc (n * n, sizeof (double));
  s->mupend_re = calloc (nmu, sizeof (double));
  s->mupend_im = calloc (nmu, sizeof (double));
  s->yw = calloc (N, sizeof (double));
  s->ypr = calloc (N, sizeof (double));
  s->tsph = calloc (N, sizeof (double));
  s->yanchor = calloc (N, sizeof (double));
  s->evsave = calloc (2 * N + n * n + 2 * (nmu + 1), sizeof (double));
  s->evbest = calloc (2 * N + n * n + 2 * (nmu + 1), sizeof (double));
  s->r = calloc (N, sizeof (double));
  s->A = calloc (N * N, sizeof (double));
  s->rhs = calloc (N, sizeof (double));
  s->tw = calloc (N, sizeof (double));
  s->fdw = calloc (3 * n + m->np, sizeof (double));
  s->dp = calloc (n, sizeof (double));
  s->Jw = calloc (n * n, sizeof (double));
  s->ytry = calloc (N, sizeof (double));
  s->ttry = calloc (N, sizeof (double));
  s->ipiv = calloc (N, sizeof (int));
  s->mu_re = calloc (nmu, sizeof (double));
  s->mu_im = calloc (nmu, sizeof (double));
  s->mu_re_prev = calloc (nmu, sizeof (double));
  s->mu_im_prev = calloc (nmu, sizeof (double));
  if (!s->y || !s->t || !s->p || !s->J || !s->yprev || !s->tprev || !s->ypend
      || !s->tpend || !s->Jpend || !s->mupend_re || !s->mupend_im || !s->yw || !s->ypr || !s->tsph || !s->yanchor || !s->evsave || !s->evbest
      || !s->r || !s->A || !s->rhs || !s->tw || !s->fdw || !s->dp || !s->Jw
      || !s->ytry || !s->ttry || !s->ipiv || !s->mu_re || !s->mu_im
      || !s->mu_re_prev || !s->mu_im_prev)
    {
      cont_stepper_free (s);
      st = CONT_ENOMEM;
      goto fail_early;
    }
  s->ds = par->ds;
  s->nunstable = -1;
  s->status = CONT_EINVAL; /* not initialised */
  snprintf (s->errmsg, CONT_ERRLEN, "%s", "");
  if (status)
    *status = CONT_OK;
  return s;
fail_early:
  if (status)
    *status = st;
  return NULL;
}

/* Evaluates R (into s->r[0..n-1]) at y; maps callback status. */
static int
eval_residual (cont_stepper *s, const double y[])
{
  int st;
  sync_p (s, y);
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

/* Jacobian J (into s->Jw, n*n) and R_lambda (into s->dp) at y. */
static int
eval_jacobian (cont_stepper *s, const double y[])
{
  size_t n = s->n;
  int st;
  unsigned done = 0;
  sync_p (s, y);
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

/* Builds A = [[J, R_lambda], [W tb^T]] from s->Jw, s->dp and factors it.
 * Returns 0, CONT_ESING, CONT_ELAPACK; *detsign receives sign det A. */
static int
factor_bordered (cont_stepper *s, const double tb[], int *detsign)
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

static int
solve_factored (cont_stepper *s, double b[])
{
  lapack_int info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'T',
                                         (lapack_int) s->N, 1, s->A,
                                         (lapack_int) s->N, s->ipiv, b,
                                         (lapack_int) s->N);
  return info < 0 ? CONT_ELAPACK : 0;
}

/* Newton corrector for y (in/out) on the hyperplane <tb, y - yp> = 0.
 * On success computes the new tangent into tnew (oriented along tb),
 * copies J into Jout, sets *detsign and *nit.  Returns 0, > 0 for a
 * recoverable failure (no convergence, domain, singular), < 0 fatal. */
static int
correct_ex (cont_stepper *s, double y[], const double yp[], const double tb[],
            double rsph, double tnew[], double Jout[], int *detsign,
            size_t *nit)
{
  size_t n = s->n, N = s->N, it, i;
  int st;
  for (it = 0; it < s->par.max_newton; it++)
    {
      double rn, dyn, yn, c = 0.0;
      st = eval_residual (s, y);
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
          c = 0.5 * (wdot (s, s->yw, s->yw) - rsph * rsph);
        }
      else
        c = wdot (s, tb, s->yw);
      st = eval_jacobian (s, y);
      if (st)
        return st;
      st = factor_bordered (s, tb, detsign);
      if (st == CONT_ELAPACK)
        return cont_set_error (s->errmsg, CONT_ELAPACK,
                               "dgetrf: illegal argument");
      if (st)
        return 2; /* singular: recoverable by a different step */
      for (i = 0; i < n; i++)
        s->rhs[i] = -s->r[i];
      s->rhs[n] = -c;
      if (solve_factored (s, s->rhs))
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
          st = eval_residual (s, y);
          if (st)
            return st;
          if (cont_norm_inf (n, s->r) > s->par.epsabs_r * (1.0 + yn) * 1e3)
            continue;
          memset (tnew, 0, N * sizeof (double));
          tnew[n] = 1.0;
          if (solve_factored (s, tnew))
            return CONT_ELAPACK;
          {
            double nz = sqrt (wdot (s, tnew, tnew));
            if (!(nz > 0.0) || !isfinite (nz))
              return 1;
            for (i = 0; i < N; i++)
              tnew[i] /= nz;
          }
          if (Jout)
            memcpy (Jout, s->Jw, n * n * sizeof (double));
          *nit = it + 1;
          return 0;
        }
    }
  return 1;
}

static int
correct (cont_stepper *s, double y[], const double yp[], const double tb[],
         double tnew[], double Jout[], int *detsign, size_t *nit)
{
  return correct_ex (s, y, yp, tb, 0.0, tnew, Jout, detsign, nit);
}

/* Stability at y with Jacobian Jy; fills mu arrays and *nunst. */
static int
stability_at (cont_stepper *s, const double y[], const double Jy[],
              double mre[], double mim[], int *nunst)
{
  int st, nu = -1;
  if (!s->par.stability)
    {
      *nunst = -1;
      return 0;
    }
  sync_p (s, y);
  st = s->m.stability (s->n, y, s->m.np, s->p, Jy, mre, mim, &nu,
                       s->m.stab_params);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "stability callback failed (status %d) at lambda = %.10g",
                           st, y[s->n]);
  *nunst = st ? -1 : nu;
  return 0;
}

/* r-th largest |mu| - 1 (r >= 1): continuous test for stability changes. */
static double
stab_test (const cont_stepper *s, const double mre[], const double mim[],
           int r)
{
  size_t m = s->m.nmu, i, j;
  double best[64];
  size_t nb = 0;
  if (r < 1)
    r = 1;
  for (i = 0; i < m && i < 64; i++)
    {
      double a = hypot (mre[i], mim[i]);
      /* insertion into descending list */
      for (j = nb; j > 0 && best[j - 1] < a; j--)
        best[j] = best[j - 1];
      best[j] = a;
      nb++;
    }
  if (nb == 0)
    return 0.0;
  if ((size_t) r > nb)
    r = (int) nb;
  return best[r - 1] - 1.0;
}

static int
user_test (cont_stepper *s, const double y[], const double t[], double *g)
{
  int st;
  if (!s->m.user || !(s->par.detect & CONT_DETECT_USER))
    {
      *g = 0.0;
      return 0;
    }
  sync_p (s, y);
  st = s->m.user (s->n, y, s->m.np, s->p, t, g, s->m.user_params);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "user test function failed (status %d)", st);
  if (st > 0 || !isfinite (*g))
    *g = 0.0;
  return 0;
}

int
cont_stepper_init (cont_stepper *s, const double x0[], const double p0[],
                   int dir)
{
  size_t n, N, i;
  int st, sg;
  size_t nit;
  if (!s || !x0 || !p0 || (dir != 1 && dir != -1))
    return CONT_EINVAL;
  n = s->n;
  N = s->N;
  for (i = 0; i < s->m.np; i++)
    if (!isfinite (p0[i]))
      return s->status = cont_set_error (s->errmsg, CONT_EINVAL,
                                         "parameter %zu is not finite", i);
  for (i = 0; i < n; i++)
    if (!isfinite (x0[i]))
      return s->status = cont_set_error (s->errmsg, CONT_EINVAL,
                                         "start x[%zu] is not finite", i);
  s->nfev_run0 = s->nfev; /* budgets of this run and of its steps */
  s->nfev_step = s->nfev;
  memcpy (s->p, p0, s->m.np * sizeof (double));
  memcpy (s->y, x0, n * sizeof (double));
  s->y[n] = p0[s->par.ip];
  /* correct at fixed lambda: hyperplane normal e_lambda */
  memset (s->tw, 0, N * sizeof (double));
  s->tw[n] = (double) dir / (s->par.lambda_scale * s->par.lambda_scale);
  memcpy (s->ytry, s->y, N * sizeof (double));
  st = correct (s, s->y, s->ytry, s->tw, s->t, s->J, &sg, &nit);
  if (st)
    {
      if (st == 2)
        st = cont_set_error (s->errmsg, CONT_ESING,
                             "singular Jacobian at the start (lambda = %.10g)",
                             p0[s->par.ip]);
      else if (st > 0)
        st = cont_set_error (s->errmsg, CONT_ENOCONV,
                             "no solution found at the start (lambda = %.10g)",
                             p0[s->par.ip]);
      return s->status = st;
    }
  /* orient: t_lambda has the sign of dir (it does, by construction, unless
   * the start is a fold) */
  if (s->t[n] * dir < 0)
    for (i = 0; i < N; i++)
      s->t[i] = -s->t[i];
  for (i = 0; i < N; i++)
    s->yanchor[i] = s->y[i] - s->par.ds * s->t[i];
  s->npoints = 1;
  s->nfailed = 0;
  s->nconsec_fail = 0;
  s->nev_step = 0;
  s->s_arc = 0.0;
  s->ds = s->par.ds;
  s->have_prev = 0;
  s->have_pend = 0;
  s->done = 0;
  s->event = CONT_EV_NONE;
  st = stability_at (s, s->y, s->J, s->mu_re, s->mu_im, &s->nunstable);
  if (st)
    return s->status = st;
  s->gcur[G_FOLD] = s->t[n];
  s->gcur[G_BP] = sg;
  s->gcur[G_STAB] = s->nunstable;
  st = user_test (s, s->y, s->t, &s->gcur[G_USER]);
  if (st)
    return s->status = st;
  if (s->y[n] < s->par.lambda_min || s->y[n] > s->par.lambda_max)
    return s->status = cont_set_error (s->errmsg, CONT_EINVAL,
                                       "start lambda %.10g outside [%g, %g]",
                                       s->y[n], s->par.lambda_min,
                                       s->par.lambda_max);
  s->errmsg[0] = '\0';
  return s->status = CONT_OK;
}

/* Corrects the trial point at secondary arclength sigma from (y0, t0) and
 * evaluates test function 'which' there.  Result in s->ytry, s->ttry,
 * s->Jpend (J), mu in mupend.  Returns 0, > 0 (failure), < 0 fatal. */
static int
trial_point (cont_stepper *s, const double y0[], const double t0[],
             double sigma, int which, int rstab, double *g)
{
  size_t N = s->N, i, nit;
  int st, sg = 1, nu;
  for (i = 0; i < N; i++)
    s->ytry[i] = y0[i] + sigma * t0[i];
  memcpy (s->tw, s->ytry, N * sizeof (double)); /* predictor */
  st = correct (s, s->ytry, s->tw, t0, s->ttry, s->Jpend, &sg, &nit);
  if (st)
    return st;
  switch (which)
    {
    case G_FOLD:
      *g = s->ttry[s->n];
      break;
    case G_BP:
      *g = sg;
      break;
    case G_STAB:
      st = stability_at (s, s->ytry, s->Jpend, s->mupend_re, s->mupend_im, &nu);
      if (st)
        return st;
      *g = stab_test (s, s->mupend_re, s->mupend_im, rstab);
      /* The count of unstable multipliers decides the side of the
       * bracket (the continuous test only sets the magnitude): with
       * inaccurate multipliers the two can disagree, and an event must
       * never be located where the reported stability does not change. */
      if (nu >= 0 && s->loc_nu0 >= 0)
        *g = (nu == s->loc_nu0 ? s->loc_sg0 : -s->loc_sg0)
             * (s->loc_bisect ? 1.0 : fmax (fabs (*g), 1e-300));
      break;
    default:
      st = user_test (s, s->ytry, s->ttry, g);
      if (st)
        return st;
      break;
    }
  return 0;
}

/* Locates a zero of test 'which' between sigma = 0 (value g0) and sigma1
 * (value g1) along (y0, t0).  On success the event point is in s->ytry /
 * s->ttry / s->Jpend.  Returns 0, > 0 if it could not be located
 * (bracket kept), < 0 fatal. */
static int
locate (cont_stepper *s, const double y0[], const double t0[], double sigma1,
        int which, int rstab, double g0, double g1, double *sig_out)
{
  double a = 0.0, b = sigma1, ga = g0, gb = g1, c = b, gc;
  size_t it;
  int side = 0, st;
  /* bisection for sign tests (BP: sign det A; a stability count) */
  int bis = which == G_BP || (which == G_STAB && s->loc_bisect);
  for (it = 0; it < s->par.max_event_iter; it++)
    {
      if (bis)
        c = 0.5 * (a + b);
      else
        {
          c = (a * gb - b * ga) / (gb - ga);
          if (!(c > a && c < b))
            c = 0.5 * (a + b);
        }
      st = trial_point (s, y0, t0, c, which, rstab, &gc);
      if (st < 0)
        return st;
      if (st > 0)
        {
          /* could not correct there: bisect instead */
          c = 0.5 * (a + b);
          st = trial_point (s, y0, t0, c, which, rstab, &gc);
          if (st)
            return st;
        }
      if (gc == 0.0 || fabs (b - a) <= s->par.eps_event
          || (!bis && fabs (gc) < 1e-14)
          || (bis && which != G_BP && fabs (b - a) <= 1e-7 * fabs (sigma1)))
        break;
      if ((gc > 0) == (gb > 0))
        {
          b = c;
          gb = gc;
          if (side == 1)
            ga *= 0.5;
          side = 1;
        }
      else
        {
          a = c;
          ga = gc;
          if (side == -1)
            gb *= 0.5;
          side = -1;
        }
    }
  *sig_out = c;
  return 0;
}

/* Accepts (ynew, tnew, Jnew, mu) as the current point. */
static void
accept_point (cont_stepper *s, const double ynew[], const double tnew[],
              const double Jnew[], const double mre[], const double mim[],
              int nunst, const double g[4], cont_event ev)
{
  size_t N = s->N, i;
  double d2 = 0.0;
  for (i = 0; i < N; i++)
    d2 += (ynew[i] - s->y[i]) * (ynew[i] - s->y[i]);
  s->s_arc += sqrt (d2);
  if (sqrt (d2) >= 10.0 * s->par.ds_corner)
    memcpy (s->yanchor, s->y, N * sizeof (double));
  memcpy (s->yprev, s->y, N * sizeof (double));
  memcpy (s->tprev, s->t, N * sizeof (double));
  memcpy (s->gprev, s->gcur, sizeof s->gcur);
  if (s->m.nmu)
    {
      memcpy (s->mu_re_prev, s->mu_re, s->m.nmu * sizeof (double));
      memcpy (s->mu_im_prev, s->mu_im, s->m.nmu * sizeof (double));
    }
  s->nunst_prev = s->nunstable;
  memmove (s->y, ynew, N * sizeof (double));
  memmove (s->t, tnew, N * sizeof (double));
  memmove (s->J, Jnew, s->n * s->n * sizeof (double));
  if (s->m.nmu && mre != s->mu_re)
    {
      memmove (s->mu_re, mre, s->m.nmu * sizeof (double));
      memmove (s->mu_im, mim, s->m.nmu * sizeof (double));
    }
  s->nunstable = nunst;
  memcpy (s->gcur, g, sizeof s->gcur);
  s->have_prev = 1;
  s->event = ev;
  s->npoints++;
  sync_p (s, s->y);
}


/* 1 if y lies on the incoming branch behind the current point: behind
 * y_k along the line anchor -> y_k and within 0.2 |y - y_k| of it.  The
 * anchor is the last point reached by a normal-size step. */
static int
backward_point (const cont_stepper *s, const double y[])
{
  size_t i;
  double dd = 0.0, along = 0.0, e2 = 0.0;
  for (i = 0; i < s->N; i++)
    {
      double di = s->y[i] - s->yanchor[i];
      double ei = y[i] - s->y[i];
      dd += di * di;
      along += di * ei;
      e2 += ei * ei;
    }
  dd = sqrt (dd);
  along = dd > 0.0 ? along / dd : 0.0;
  return along < 0.0 && e2 - along * along < 0.04 * e2;
}

/* The event of test function w between the current point (multipliers
 * s->mu_re/mu_im) and a point with multipliers mre1/mim1.  A stability
 * change is typed by the multipliers that cross the unit circle; a real
 * multiplier through +1 where t_lambda keeps its sign (no fold in the
 * step: the fold test has priority) is a branch point, e.g. the
 * symmetry-breaking pitchfork of a branch with odd harmonics only, and is
 * reported as CONT_EV_BRANCH, never as a fold. */
static cont_event
event_type (const cont_stepper *s, int w, const double mre1[],
            const double mim1[])
{
  cont_event ev;
  switch (w)
    {
    case G_FOLD:
      return CONT_EV_FOLD;
    case G_BP:
      return CONT_EV_BRANCH;
    case G_USER:
      return CONT_EV_USER;
    default:
      break;
    }
  ev = flq_classify (s->m.nmu, s->mu_re, s->mu_im, mre1, mim1,
                     s->par.stab_tol);
  if (ev == CONT_EV_NONE)
    ev = CONT_EV_STAB;
  else if (ev == CONT_EV_FOLD)
    ev = CONT_EV_BRANCH;
  return ev;
}

/* Consistency of the corrected step y_k -> ypend (tangent tpend, oriented
 * along t_k by the bordered solve).  With the secant q = ypend - y_k:
 * the angles between t_k and tpend, between q and t_k and between q and
 * tpend must not exceed max_angle (on a smooth arc whose tangent turns by
 * theta each secant angle is about theta / 2); and lambda must not move
 * against the common sign of t_lambda at both ends, which needs two folds
 * inside the step or a jump onto another part of the branch (e.g. from
 * the outgoing onto the incoming side of a sharp resonance loop).
 * *flip = 1 if tpend points against the secant (the curve turned by more
 * than 90 degrees).  Returns 0 (consistent), 1 (angle), 2 (lambda). */
static int
step_check (cont_stepper *s, int *flip)
{
  size_t n = s->n, N = s->N, i;
  double qn, ct, c0, c1, ca = cos (s->par.max_angle), tol;
  for (i = 0; i < N; i++)
    s->yw[i] = s->ypend[i] - s->y[i];
  qn = sqrt (wdot (s, s->yw, s->yw));
  *flip = 0;
  if (!(qn > 0.0))
    return 1;
  ct = wdot (s, s->t, s->tpend);
  c0 = wdot (s, s->yw, s->t) / qn;
  c1 = wdot (s, s->yw, s->tpend) / qn;
  *flip = c1 < 0.0;
  if (!(ct >= ca) || !(c0 >= ca) || !(c1 >= ca))
    return 1;
  tol = 10.0 * s->par.epsrel_x * (1.0 + cont_norm_inf (N, s->y));
  if (s->t[n] * s->tpend[n] > 0.0 && s->yw[n] * s->t[n] < 0.0
      && fabs (s->yw[n]) > tol)
    return 2;
  return 0;
}

/* Copies the pending point (ypend, tpend, Jpend, mupend) into the save
 * area 'save' laid out as y (N), t (N), J (n n), mu_re (nmu + 1), mu_im
 * -- or back into the pending point when restore != 0. */
static void
pend_copy (cont_stepper *s, double save[], int restore)
{
  size_t N = s->N, n = s->n, nmu = s->m.nmu, k;
  double *pend[5], *area[5];
  size_t len[5];
  pend[0] = s->ypend, pend[1] = s->tpend, pend[2] = s->Jpend;
  pend[3] = s->mupend_re, pend[4] = s->mupend_im;
  area[0] = save, area[1] = save + N, area[2] = save + 2 * N;
  area[3] = area[2] + n * n, area[4] = area[3] + nmu + 1;
  len[0] = len[1] = N, len[2] = n * n, len[3] = len[4] = nmu;
  for (k = 0; k < 5; k++)
    if (len[k] > 0)
      memcpy (restore ? pend[k] : area[k], restore ? area[k] : pend[k],
              len[k] * sizeof (double));
}

/* A rejected step of size ds_used: counted, and ds shrunk for the retry.
 * Returns 0, or CONT_ENOCONV (also in s->status, with a message) after
 * more than max_fail rejections in a row. */
static int
reject_step (cont_stepper *s, double ds_used)
{
  s->nfailed++;
  if (++s->nconsec_fail > s->par.max_fail)
    return s->status = cont_set_error (
               s->errmsg, CONT_ENOCONV,
               "too many rejected steps after lambda = %.10g", s->y[s->n]);
  s->ds = fmax (s->par.ds_min, ds_used * s->par.shrink);
  return 0;
}

static int step_body (cont_stepper *s);

int
cont_step (cont_stepper *s)
{
  int st = step_body (s);
  if (s && s->npoints > 0)
    sync_p (s, s->y); /* p of the current point, also after an error */
  return st;
}

static int
step_body (cont_stepper *s)
{
  size_t n, N, i, nit = 0;
  int st, sg = 1, nunst = -1, corner_tried = 0, corner_step = 0;
  int pend_path = 0;
  double g1[4], ds_used = 0.0;

  if (!s)
    return CONT_EINVAL;
  if (s->status < 0 && s->status != CONT_ENOCONV)
    return s->status;
  if (s->npoints == 0)
    return s->status = cont_set_error (s->errmsg, CONT_EINVAL,
                                       "cont_step before cont_stepper_init");
  n = s->n;
  N = s->N;

  /* A regular point queued behind an event: look for further events
   * between the event point and it, then deliver it. */
  if (s->have_pend)
    {
      s->have_pend = 0;
      nunst = s->nunst_pend;
      memcpy (g1, s->gpend, sizeof g1);
      pend_path = 1;
      goto events;
    }
  if (s->done)
    return s->status = CONT_DONE;
  if (s->npoints >= s->par.max_points)
    {
      s->done = 1;
      return s->status = CONT_DONE;
    }

  /* ---- predictor-corrector with step control ---- */
  corner_tried = 0;
  s->nfev_step = s->nfev;
  s->nev_step = 0;
retry:
  corner_step = 0;
  s->done = 0;
  for (;;)
    {
      double ds = s->ds;
      int bad = 0, flip = 0;
      ds_used = ds;
      for (i = 0; i < N; i++)
        s->yw[i] = s->y[i] + ds * s->t[i];
      memcpy (s->ypend, s->yw, N * sizeof (double));
      /* ypend: the point being corrected; ytry: the predictor */
      memcpy (s->ytry, s->yw, N * sizeof (double));
      st = correct (s, s->ypend, s->ytry, s->t, s->tpend, s->Jpend, &sg, &nit);
      if (st < 0)
        return s->status = st;
      if (st == 0)
        bad = step_check (s, &flip);
      if (st == 0 && !bad)
        break;
      if (st == 0 && ds <= s->par.ds_min * 1.0000001
          && (corner_tried || !(s->par.ds_corner > 0.0)))
        {
          /* The tangent still turns by more than max_angle at ds_min
           * (a corner the corner fallback could not pass): accept the
           * step only if the new tangent, oriented along t_k, also points
           * along the secant; a flipped tangent would send the branch
           * back on itself. */
          if (!flip)
            break;
          return s->status = cont_set_error (
                     s->errmsg, CONT_ENOCONV,
                     "the tangent reverses within ds_min = %.3g after "
                     "lambda = %.10g (a corner the stepper cannot pass)",
                     s->par.ds_min, s->y[n]);
        }
      /* rejected: shrink */
      s->nfailed++;
      s->nconsec_fail++;
      /* Corner fallback (SPEC §5.4): once the step has shrunk below
       * ds_corner, look for the branch on a sphere of radius ds_corner
       * around the current point and keep an intersection that does not
       * lead back along the incoming branch.  Its tangent is oriented by
       * the secant, so turns by more than 90 degrees can be followed. */
      if (ds <= s->par.ds_corner && !corner_tried)
        {
          static const double rfac[3] = { 1.0, 4.0, 0.25 };
          size_t ir, mode;
          double dir = s->t[n] >= 0 ? 1.0 : -1.0;
          corner_tried = 1;
          /* mode 0: natural-parameter step lambda_k + dir r at fixed lambda
           * (corners across which lambda keeps its direction, the usual
           * case in an FRF);  mode 1: sphere of radius r. */
          for (mode = 0; mode < 2; mode++)
          for (ir = 0; ir < 3; ir++)
            {
              double rr = s->par.ds_corner * rfac[ir], d2 = 0.0;
              if (mode == 0)
                {
                  memcpy (s->ypend, s->y, N * sizeof (double));
                  s->ypend[n] += dir * rr / s->par.lambda_scale;
                  memcpy (s->ypr, s->ypend, N * sizeof (double));
                  memset (s->tw, 0, N * sizeof (double));
                  s->tw[n] = 1.0 / (s->par.lambda_scale * s->par.lambda_scale);
                  st = correct (s, s->ypend, s->ypr, s->tw, s->tpend, s->Jpend,
                                &sg, &nit);
                  if (st == 0 && dir < 0)
                    for (i = 0; i < N; i++)
                      s->tpend[i] = -s->tpend[i];
                }
              else
                {
                  /* guesses along the null vector of R_x evaluated beyond
                   * the corner (at y_k + r t_k): for piecewise-smooth
                   * branches it points along the outgoing branch; try
                   * both signs, the turning one first, then t_k itself */
                  int ig, sgn;
                  double dt = 0.0;
                  for (i = 0; i < N; i++)
                    s->ytry[i] = s->y[i] + rr * s->t[i];
                  st = eval_jacobian (s, s->ytry);
                  if (st < 0)
                    return s->status = st;
                  if (st == 0 && factor_bordered (s, s->t, NULL) == 0)
                    {
                      memset (s->ttry, 0, N * sizeof (double));
                      s->ttry[n] = 1.0;
                      if (solve_factored (s, s->ttry))
                        return s->status = CONT_ELAPACK;
                      dt = sqrt (wdot (s, s->ttry, s->ttry));
                      for (i = 0; i < N; i++)
                        s->ttry[i] /= dt;
                    }
                  else
                    memcpy (s->ttry, s->t, N * sizeof (double));
                  /* the component along t_k is 1/|z| > 0: the turning
                   * candidate is the negated one */
                  st = 1;
                  for (ig = 0; ig < 3 && st != 0; ig++)
                    {
                      sgn = ig == 0 ? -1 : 1;
                      for (i = 0; i < N; i++)
                        s->ypend[i] = s->y[i]
                                      + rr * (ig < 2 ? sgn * s->ttry[i] : s->t[i]);
                      st = correct_ex (s, s->ypend, s->y, NULL, rr, s->tpend,
                                       s->Jpend, &sg, &nit);
                      if (st < 0)
                        return s->status = st;
                      if (st == 0 && backward_point (s, s->ypend))
                        st = 1; /* the incoming branch: try the next guess */
                    }
                }
              if (st < 0)
                return s->status = st;
              if (st)
                continue;
              /* natural-parameter steps (mode 0) go forward in lambda by
               * construction; sphere points must not be backward */
              for (i = 0; i < N; i++)
                d2 += (s->ypend[i] - s->y[i]) * (s->ypend[i] - s->y[i]);
              if ((mode == 0 || !backward_point (s, s->ypend)) && d2 > 0.0)
                {
                  s->ds = rr;
                  ds_used = rr;
                  s->ncorners++;
                  corner_step = 1;
                  goto accepted;
                }
            }
        }
      if (ds <= s->par.ds_min * 1.0000001 || s->nconsec_fail > s->par.max_fail)
        return s->status = cont_set_error (
                   s->errmsg, CONT_ENOCONV,
                   "corrector failed at ds = %.3g (ds_min = %.3g) after lambda = %.10g",
                   ds, s->par.ds_min, s->y[n]);
      s->ds = fmax (s->par.ds_min, ds * s->par.shrink);
    }
accepted:
  s->nconsec_fail = 0;
  /* step size for the next step */
  if (nit <= s->par.newton_target)
    s->ds = fmin (s->par.ds_max, s->ds * s->par.grow);
  else if (nit > s->par.newton_target + 2)
    s->ds = fmax (s->par.ds_min, s->ds * s->par.shrink);

  /* ---- lambda bounds: end exactly on the bound ---- */
  if (s->ypend[n] > s->par.lambda_max || s->ypend[n] < s->par.lambda_min)
    {
      double lb = s->ypend[n] > s->par.lambda_max ? s->par.lambda_max
                                                  : s->par.lambda_min;
      double frac = (lb - s->y[n]) / (s->ypend[n] - s->y[n]);
      for (i = 0; i < N; i++)
        s->ytry[i] = s->y[i] + frac * (s->ypend[i] - s->y[i]);
      s->ytry[n] = lb;
      memset (s->tw, 0, N * sizeof (double));
      s->tw[n] = 1.0 / (s->par.lambda_scale * s->par.lambda_scale);
      memcpy (s->ypr, s->ytry, N * sizeof (double));
      st = correct (s, s->ytry, s->ypr, s->tw, s->ttry, s->Jpend, &sg, &nit);
      if (st < 0)
        return s->status = st;
      if (st == 0)
        {
          memcpy (s->ypend, s->ytry, N * sizeof (double));
          /* tangent oriented like the current one */
          if (wdot (s, s->ttry, s->t) < 0)
            for (i = 0; i < N; i++)
              s->ttry[i] = -s->ttry[i];
          memcpy (s->tpend, s->ttry, N * sizeof (double));
        }
      else if (ds_used > s->par.ds_min * 1.0000001 && !corner_step)
        {
          /* No solution exactly on the bound (e.g. the branch turns just
           * before it): never deliver a point outside the bounds; retry
           * with a shorter step, which finds the turn inside. */
          if (reject_step (s, ds_used) != 0)
            return s->status;
          goto retry;
        }
      else
        return s->status = cont_set_error (
                   s->errmsg, CONT_ENOCONV,
                   "no solution on the bound lambda = %g although the "
                   "branch crosses it after lambda = %.10g",
                   lb, s->y[n]);
      s->done = 1;
    }

  /* ---- test functions at the new point ---- */
  st = stability_at (s, s->ypend, s->Jpend, s->mupend_re, s->mupend_im, &nunst);
  if (st)
    return s->status = st;
  g1[G_FOLD] = s->tpend[n];
  g1[G_BP] = sg;
  g1[G_STAB] = nunst;
  st = user_test (s, s->ypend, s->tpend, &g1[G_USER]);
  if (st)
    return s->status = st;

events:

  /* ---- events: locate the first sign change along the step ---- */
  {
    static const int order[4] = { G_FOLD, G_BP, G_STAB, G_USER };
    int which, found = -1, unloc = -1, rstab = 1, any = 0, check;
    int stab_bisect = 0, nolocate = 0;
    int chg[4] = { 0, 0, 0, 0 };
    double ga4[4] = { 0, 0, 0, 0 }, gb4[4] = { 0, 0, 0, 0 };
    double sig_best = HUGE_VAL, sig = 0.0, sigma1, qn;
    double *ysave = s->evsave, *ybest = s->evbest;
    double *mrs, *mis, *tbest;
    int fold_here;
    /* secondary arclength of the new point along t_k */
    for (i = 0; i < N; i++)
      s->yw[i] = s->ypend[i] - s->y[i];
    sigma1 = wdot (s, s->t, s->yw);
    qn = sqrt (wdot (s, s->yw, s->yw));
    /* Copy the new regular point aside: locate() overwrites Jpend/mupend. */
    mrs = ysave + 2 * N + n * n; /* the saved multipliers (pend_copy) */
    mis = mrs + s->m.nmu + 1;
    pend_copy (s, ysave, 0);
    tbest = ybest + N;
    fold_here = (s->par.detect & CONT_DETECT_FOLD)
                && s->gcur[G_FOLD] * g1[G_FOLD] < 0;
    for (which = 0; which < 4; which++)
      {
        int w = order[which], change = 0;
        double ga = s->gcur[w], gb = g1[w];
        switch (w)
          {
          case G_FOLD:
            change = fold_here;
            break;
          case G_BP:
            change = (s->par.detect & CONT_DETECT_BRANCH) && ga * gb < 0
                     && !fold_here;
            break;
          case G_STAB:
            change = (s->par.detect & CONT_DETECT_STAB) && s->par.stability
                     && ga >= 0 && gb >= 0 && ga != gb && !fold_here;
            if (change)
              {
                rstab = (int) fmax (ga, gb);
                ga = stab_test (s, s->mu_re, s->mu_im, rstab);
                gb = stab_test (s, mrs, mis, rstab);
                stab_bisect = !(ga * gb < 0);
                if (stab_bisect)
                  {
                    /* the count changed but the continuous test did not
                     * (a multiplier within the count's tolerance of the
                     * unit circle): bisect on the count */
                    ga = -1.0;
                    gb = 1.0;
                  }
              }
            break;
          default:
            change = (s->par.detect & CONT_DETECT_USER) && s->m.user
                     && ga * gb < 0;
            break;
          }
        chg[w] = change;
        ga4[w] = ga;
        gb4[w] = gb;
        any |= change;
      }
    /* Between an event point and its queued regular point: locate no
     * more after a few events, or when the two coincide (no ping-pong
     * between test functions that flip on a vanishing interval); a change
     * left is reported at the regular point. */
    if (any && pend_path
        && (s->nev_step >= CONT_MAX_EVENTS_STEP
            || !(fabs (sigma1) > s->par.eps_event)))
      nolocate = 1; /* reported at the regular point (a fold first) */
    /* A step with a sign change must not have jumped over a loop of the
     * branch (a sharp resonance passed in one step: its ends look
     * smooth, but the test functions changed on the loop in between).
     * The point at half the step and the located event points must lie
     * near the chord (within CONT_CHORD_DEV of its length; a smooth arc
     * whose tangent turns by theta deviates by about theta / 8), with a
     * tangent within 2 max_angle of t_k; else the step is rejected. */
    check = any && !pend_path && !corner_step
            && ds_used > s->par.ds_min * 1.0000001 && qn > s->par.ds_corner;
    if (check)
      {
        double gd, dev = 0.0;
        st = trial_point (s, s->y, s->t, 0.5 * sigma1, G_FOLD, 1, &gd);
        if (st < 0)
          return s->status = st;
        if (st == 0)
          {
            for (i = 0; i < N; i++)
              s->yw[i] = s->ytry[i] - 0.5 * (s->y[i] + ysave[i]);
            dev = sqrt (wdot (s, s->yw, s->yw));
          }
        /* t_lambda of the opposite sign to both ends: the step hides two
         * folds (an S-bend shorter than the step), which the end values
         * cannot see; shorter steps separate them */
        if (st == 0 && !fold_here && (s->par.detect & CONT_DETECT_FOLD)
            && s->ttry[n] * g1[G_FOLD] < 0)
          goto reject;
        if (st != 0 || dev > CONT_CHORD_DEV * qn)
          {
          reject:
            if (reject_step (s, ds_used) != 0)
              return s->status;
            goto retry;
          }
      }
    for (which = 0; any && which < 4; which++)
      {
        int w = order[which];
        if (!chg[w])
          continue;
        if (corner_step || nolocate)
          {
            /* across a corner the secondary predictor along t_k does not
             * follow the branch: the event is reported at the new point */
            if (unloc < 0)
              unloc = w;
            continue;
          }
        s->loc_nu0 = (int) s->gcur[G_STAB];
        s->loc_sg0 = ga4[G_STAB] > 0.0 ? 1.0 : -1.0;
        s->loc_bisect = stab_bisect;
        st = locate (s, s->y, s->t, sigma1, w, rstab, ga4[w], gb4[w], &sig);
        s->loc_bisect = 0;
        if (st < 0)
          return s->status = st;
        if (st == 0 && check)
          {
            /* the event point must lie near the chord, too */
            double dev;
            for (i = 0; i < N; i++)
              s->yw[i] = s->ytry[i] - s->y[i]
                         - sig / sigma1 * (ysave[i] - s->y[i]);
            dev = sqrt (wdot (s, s->yw, s->yw));
            if (dev > CONT_CHORD_DEV * qn
                || !(wdot (s, s->ttry, s->t) >= cos (2.0 * s->par.max_angle)))
              goto reject;
            /* and must not reveal two hidden folds (see the midpoint) */
            if (!fold_here && (s->par.detect & CONT_DETECT_FOLD)
                && s->ttry[n] * g1[G_FOLD] < 0)
              goto reject;
          }
        if (st > 0 && check)
          goto reject; /* not locatable: try a shorter step first */
        if (st > 0)
          {
            if (unloc < 0)
              unloc = w;
            continue;
          }
        if (sig < sig_best)
          {
            sig_best = sig;
            found = w;
            memcpy (ybest, s->ytry, N * sizeof (double));
            memcpy (tbest, s->ttry, N * sizeof (double));
            memcpy (tbest + N, s->Jpend, n * n * sizeof (double));
          }
      }
    if (found >= 0)
      {
        /* deliver the event point now, the regular point next call */
        double gev[4];
        int nu_ev = -1;
        double *Jev = tbest + N;
        double *mre_ev = Jev + n * n, *mim_ev = mre_ev + s->m.nmu + 1;
        cont_event ev;
        st = stability_at (s, ybest, Jev, mre_ev, mim_ev, &nu_ev);
        if (st)
          return s->status = st;
        if (found != G_STAB && found != G_FOLD
            && (s->par.detect & CONT_DETECT_STAB) && s->par.stability
            && nu_ev >= 0 && s->gcur[G_STAB] >= 0
            && nu_ev != (int) s->gcur[G_STAB])
          {
            /* The stability already changed before this event (the
             * stability test may change more than once in the step, e.g.
             * with multipliers near the unit circle): locate that change
             * between y_k and the event and deliver it first. */
            int r2 = (int) fmax (s->gcur[G_STAB], nu_ev);
            double ga = stab_test (s, s->mu_re, s->mu_im, r2);
            double gb = stab_test (s, mre_ev, mim_ev, r2), sg2 = 0.0;
            s->loc_nu0 = (int) s->gcur[G_STAB];
            s->loc_bisect = !(ga * gb < 0);
            if (s->loc_bisect)
              {
                ga = -1.0;
                gb = 1.0;
              }
            s->loc_sg0 = ga > 0.0 ? 1.0 : -1.0;
            st = locate (s, s->y, s->t, sig_best, G_STAB, r2, ga, gb, &sg2);
            s->loc_bisect = 0;
            if (st < 0)
              return s->status = st;
            if (st == 0)
              {
                found = G_STAB;
                sig_best = sg2;
                memcpy (ybest, s->ytry, N * sizeof (double));
                memcpy (tbest, s->ttry, N * sizeof (double));
                memcpy (Jev, s->Jpend, n * n * sizeof (double));
                st = stability_at (s, ybest, Jev, mre_ev, mim_ev, &nu_ev);
                if (st)
                  return s->status = st;
              }
          }
        gev[G_FOLD] = tbest[n];
        gev[G_BP] = s->gcur[G_BP];
        gev[G_STAB] = nu_ev;
        st = user_test (s, ybest, tbest, &gev[G_USER]);
        if (st)
          return s->status = st;
        /* queue the regular point */
        pend_copy (s, ysave, 1);
        s->nunst_pend = nunst;
        memcpy (s->gpend, g1, sizeof g1);
        /* event test values: make the located function "crossed" so
         * that it is not detected again between event and regular point */
        if (found == G_FOLD || found == G_USER)
          gev[found] = g1[found];
        if (found == G_BP)
          gev[G_BP] = g1[G_BP];
        /* a stability change at a fold is explained by the fold: do not
         * report it again between the fold and the next point */
        if (found == G_STAB || found == G_FOLD)
          gev[G_STAB] = nunst;
        ev = event_type (s, found, mrs, mis);
        accept_point (s, ybest, tbest, Jev, mre_ev, mim_ev, nu_ev, gev, ev);
        if (found == G_STAB || found == G_FOLD)
          s->nunstable = nu_ev;
        s->have_pend = 1;
        s->nev_step++;
        return s->status = CONT_EVENT;
      }
    /* restore the regular point (locate clobbered Jpend and mupend) */
    pend_copy (s, ysave, 1);
    if (unloc >= 0)
      {
        /* an event that could not be located (or lies across a corner):
         * reported at the regular point that follows it */
        cont_event ev = event_type (s, unloc, mrs, mis);
        accept_point (s, s->ypend, s->tpend, s->Jpend, s->mupend_re,
                      s->mupend_im, nunst, g1, ev);
        return s->status = CONT_EVENT;
      }
  }
  accept_point (s, s->ypend, s->tpend, s->Jpend, s->mupend_re, s->mupend_im,
                nunst, g1, CONT_EV_NONE);
  return s->status = CONT_POINT;
}

int
cont_run (cont_stepper *s, cont_progress_fn progress, void *data)
{
  int st;
  size_t guard = 0;
  if (!s)
    return CONT_EINVAL;
  for (;;)
    {
      st = cont_step (s);
      if (progress && progress (s, st, data))
        return s->status = CONT_ESTOPPED;
      if (st == CONT_DONE || st < 0)
        return st;
      if (++guard > 4 * s->par.max_points + 16)
        return s->status = cont_set_error (s->errmsg, CONT_EMAXITER,
                                           "too many steps");
    }
}

/* ---- accessors ---------------------------------------------------------- */
const double *cont_stepper_x (const cont_stepper *s) { return s ? s->y : NULL; }
const double *cont_stepper_p (const cont_stepper *s) { return s ? s->p : NULL; }
double cont_stepper_lambda (const cont_stepper *s) { return s ? s->y[s->n] : NAN; }
const double *cont_stepper_tangent (const cont_stepper *s) { return s ? s->t : NULL; }
const double *cont_stepper_jacobian (const cont_stepper *s) { return s ? s->J : NULL; }
double cont_stepper_ds (const cont_stepper *s) { return s ? s->ds : NAN; }
double cont_stepper_s (const cont_stepper *s) { return s ? s->s_arc : NAN; }
cont_event cont_stepper_event (const cont_stepper *s) { return s ? s->event : CONT_EV_NONE; }
int cont_stepper_nunstable (const cont_stepper *s) { return s ? s->nunstable : -1; }
const double *cont_stepper_mu_re (const cont_stepper *s) { return s ? s->mu_re : NULL; }
const double *cont_stepper_mu_im (const cont_stepper *s) { return s ? s->mu_im : NULL; }
size_t cont_stepper_npoints (const cont_stepper *s) { return s ? s->npoints : 0; }
size_t cont_stepper_nfailed (const cont_stepper *s) { return s ? s->nfailed : 0; }
size_t cont_stepper_nfev (const cont_stepper *s) { return s ? s->nfev : 0; }
size_t cont_stepper_njev (const cont_stepper *s) { return s ? s->njev : 0; }
size_t cont_stepper_ncorners (const cont_stepper *s) { return s ? s->ncorners : 0; }
int cont_stepper_status (const cont_stepper *s) { return s ? s->status : CONT_EINVAL; }
const char *cont_stepper_errmsg (const cont_stepper *s) { return s ? s->errmsg : "null stepper"; }
