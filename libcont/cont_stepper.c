/* libcont/cont_stepper.c -- pseudo-arclength continuation with events:
 * the stepper's allocation, its start and the step driver.
 *
 * Extended unknown y = (x, lambda), N = n + 1, weighted inner product
 *   <a, b> = sum_i a_i b_i + theta^2 a_n b_n,   theta = lambda_scale.
 * One step (cont_step), by role:
 *   predictor  y_pred = y_k + ds t_k                       (cont_predict.c)
 *   corrector  Newton on R(y) = 0, <t_k, y - y_pred> = 0, and the new
 *              tangent t_{k+1}, <t_k, t_{k+1}> > 0         (cont_correct.c)
 *   step size  grown or shrunk by the corrector's iterations; a rejected
 *              or inconsistent step is retried shorter, the last step
 *              ends on a lambda bound                      (cont_stepsize.c)
 *   corners    below ds_corner, the branch is looked for at a fixed
 *              distance from y_k                           (cont_corner.c)
 *   events     test functions at the new point            (cont_testfn.c)
 *              and the events between y_k and it, located, delivered
 *              before it, and the loop check of a step with a sign
 *              change                                      (cont_events.c)
 * Still inconsistent at ds_min after the corner fallback: the step is
 * accepted only if t_{k+1} points along the secant (else CONT_ENOCONV; a
 * flipped tangent is never accepted). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont_internal.h"

double
cont_wdot (const cont_stepper *s, const double a[], const double b[])
{
  double th = s->par.lambda_scale, acc = 0.0;
  size_t i;
  for (i = 0; i < s->n; i++)
    acc += a[i] * b[i];
  return acc + th * th * a[s->n] * b[s->n];
}

void
cont_sync_p (cont_stepper *s, const double y[])
{
  s->p[s->par.ip] = y[s->n];
}

/* One double array of the stepper and its length. */
typedef struct
{
  double **a;
  size_t len;
} stepper_array;

#define STEPPER_NARRAYS 30

/* The double arrays of s (n, N and m set) with their lengths, for
 * cont_stepper_alloc and cont_stepper_free.  Returns their count. */
static size_t
stepper_arrays (cont_stepper *s, stepper_array arr[STEPPER_NARRAYS])
{
  size_t n = s->n, N = s->N, np = s->m.np, nmu = s->m.nmu ? s->m.nmu : 1;
  size_t nev = 2 * N + n * n + 2 * (nmu + 1); /* pend_copy layout */
  double **of_N[] = { &s->y,     &s->t,     &s->yprev, &s->tprev, &s->ypend,
                      &s->tpend, &s->yw,    &s->ypr,   &s->tsph,  &s->yanchor,
                      &s->r,     &s->rhs,   &s->tw,    &s->ytry,  &s->ttry };
  double **of_nmu[] = { &s->mupend_re, &s->mupend_im, &s->mu_re,
                        &s->mu_im,     &s->mu_re_prev, &s->mu_im_prev };
  double **rest[] = { &s->p,  &s->J,   &s->Jpend,  &s->Jw,
                      &s->dp, &s->A,   &s->fdw,    &s->evsave, &s->evbest };
  size_t len_rest[] = { np, n * n, n * n, n * n, n, N * N, 3 * n + np, nev,
                        nev };
  size_t k = 0, i;
  for (i = 0; i < sizeof of_N / sizeof of_N[0]; i++, k++)
    arr[k].a = of_N[i], arr[k].len = N;
  for (i = 0; i < sizeof of_nmu / sizeof of_nmu[0]; i++, k++)
    arr[k].a = of_nmu[i], arr[k].len = nmu;
  for (i = 0; i < sizeof rest / sizeof rest[0]; i++, k++)
    arr[k].a = rest[i], arr[k].len = len_rest[i];
  return k;
}

void
cont_stepper_free (cont_stepper *s)
{
  stepper_array arr[STEPPER_NARRAYS];
  size_t k, na;
  if (!s)
    return;
  na = stepper_arrays (s, arr);
  for (k = 0; k < na; k++)
    free (*arr[k].a);
  free (s->ipiv);
  free (s);
}

/* 1 if the options and the model are valid for a stepper. */
static int
valid_setup (const cont_model *m, const cont_params *par)
{
  return m && par && m->residual && m->n > 0 && m->np > 0 && par->ip < m->np
         && par->ds > 0.0 && par->ds_min > 0.0 && par->ds_max >= par->ds
         && par->ds >= par->ds_min && par->epsabs_r > 0.0
         && par->epsrel_x > 0.0 && par->max_newton > 0 && par->grow > 1.0
         && par->shrink > 0.0 && par->shrink < 1.0 && par->fd_h > 0.0
         && par->lambda_scale > 0.0 && par->max_angle > 0.0
         && par->eps_event > 0.0 && par->max_points > 0
         && par->lambda_min < par->lambda_max
         && (!par->stability || (m->stability && m->nmu > 0));
}

cont_stepper *
cont_stepper_alloc (const cont_model *m, const cont_params *par, int *status)
{
  stepper_array arr[STEPPER_NARRAYS];
  cont_stepper *s;
  size_t k, na;
  int ok = 1;

  if (status)
    *status = CONT_EINVAL;
  if (!valid_setup (m, par))
    return NULL;
  if (status)
    *status = CONT_ENOMEM;
  s = calloc (1, sizeof *s);
  if (!s)
    return NULL;
  s->m = *m;
  s->par = *par;
  s->n = m->n;
  s->N = m->n + 1;
  na = stepper_arrays (s, arr);
  for (k = 0; k < na; k++)
    if (!(*arr[k].a = calloc (arr[k].len, sizeof (double))))
      ok = 0;
  s->ipiv = calloc (s->N, sizeof (int));
  if (!ok || !s->ipiv)
    {
      cont_stepper_free (s);
      return NULL;
    }
  s->ds = par->ds;
  s->nunstable = -1;
  s->status = CONT_EINVAL; /* not initialised */
  snprintf (s->errmsg, CONT_ERRLEN, "%s", "");
  if (status)
    *status = CONT_OK;
  return s;
}

/* The error of a start point that does not correct (st > 0). */
static int
start_error (cont_stepper *s, int st, double lambda0)
{
  if (st == 2)
    return cont_set_error (s->errmsg, CONT_ESING,
                           "singular Jacobian at the start (lambda = %.10g)",
                           lambda0);
  return cont_set_error (s->errmsg, CONT_ENOCONV,
                         "no solution found at the start (lambda = %.10g)",
                         lambda0);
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
  /* correct at fixed lambda */
  st = cont_correct_lambda (s, s->y, dir, s->t, s->J, &sg, &nit);
  if (st)
    return s->status = st > 0 ? start_error (s, st, p0[s->par.ip]) : st;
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
  st = cont_test_functions (s, s->y, s->t, s->J, s->mu_re, s->mu_im, sg,
                            &s->nunstable, s->gcur);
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

void
cont_accept_point (cont_stepper *s, const double ynew[], const double tnew[],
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
  cont_sync_p (s, s->y);
}

/* Predictor and corrector of one step with its step-size control: retried
 * shorter until the corrected point (ypend, tpend, Jpend) is consistent
 * (or replaced by a corner step).  Returns 0 or < 0. */
static int
correct_step (cont_stepper *s, cont_trial *tr)
{
  int st;
  do
    {
      double ds = s->ds;
      int flip = 0;
      tr->ds_used = ds;
      cont_predict (s->N, s->y, s->t, ds, s->ypend);
      memcpy (s->ytry, s->ypend, s->N * sizeof (double)); /* the predictor */
      st = cont_correct (s, s->ypend, s->ytry, s->t, s->tpend, s->Jpend,
                         &tr->sg, &tr->nit);
      if (st < 0)
        return st;
      if (st == 0 && cont_step_check (s, &flip) == 0)
        return 0;
      if (st == 0 && ds <= s->par.ds_min * 1.0000001
          && (tr->corner_tried || !(s->par.ds_corner > 0.0)))
        {
          /* The tangent still turns by more than max_angle at ds_min (a
           * corner the corner fallback could not pass): accept the step
           * only if the new tangent, oriented along t_k, also points along
           * the secant; a flipped tangent would send the branch back on
           * itself. */
          if (!flip)
            return 0;
          return cont_set_error (
              s->errmsg, CONT_ENOCONV,
              "the tangent reverses within ds_min = %.3g after "
              "lambda = %.10g (a corner the stepper cannot pass)",
              s->par.ds_min, s->y[s->n]);
        }
      st = cont_reject_step (s, tr, 1);
    }
  while (st == CONT_STEP_RETRY);
  return st;
}

/* The new point of a step: corrected, within the lambda bounds, with its
 * test functions.  Returns 0, CONT_STEP_RETRY, < 0. */
static int
new_point (cont_stepper *s, cont_trial *tr)
{
  int st;
  tr->corner_step = 0;
  s->done = 0;
  st = correct_step (s, tr);
  if (st)
    return st;
  cont_step_accepted (s, tr->nit);
  st = cont_clip_to_bounds (s, tr);
  if (st)
    return st;
  return cont_test_functions (s, s->ypend, s->tpend, s->Jpend, s->mupend_re,
                              s->mupend_im, tr->sg, &tr->nunst, tr->g);
}

static int
step_body (cont_stepper *s)
{
  cont_trial tr;
  int st;

  if (!s)
    return CONT_EINVAL;
  if (s->status < 0 && s->status != CONT_ENOCONV)
    return s->status;
  if (s->npoints == 0)
    return s->status = cont_set_error (s->errmsg, CONT_EINVAL,
                                       "cont_step before cont_stepper_init");
  memset (&tr, 0, sizeof tr);
  tr.sg = 1;
  tr.nunst = -1;
  /* A regular point queued behind an event: look for further events
   * between the event point and it, then deliver it. */
  if (s->have_pend)
    {
      s->have_pend = 0;
      tr.nunst = s->nunst_pend;
      memcpy (tr.g, s->gpend, sizeof tr.g);
      tr.pend_path = 1;
      return s->status = cont_event_pass (s, &tr);
    }
  if (s->done)
    return s->status = CONT_DONE;
  if (s->npoints >= s->par.max_points)
    {
      s->done = 1;
      return s->status = CONT_DONE;
    }
  s->nfev_step = s->nfev;
  s->nev_step = 0;
  do
    {
      st = new_point (s, &tr);
      if (st == 0)
        st = cont_event_pass (s, &tr);
    }
  while (st == CONT_STEP_RETRY);
  return s->status = st;
}

int
cont_step (cont_stepper *s)
{
  int st = step_body (s);
  if (s && s->npoints > 0)
    cont_sync_p (s, s->y); /* p of the current point, also after an error */
  return st;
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
