/* libcont/cont_stepsize.c -- step-size control of the continuation stepper.
 *
 * ds is grown (factor grow, up to ds_max) when the corrector needed
 *   <= newton_target iterations, shrunk (factor shrink, down to ds_min)
 *   when it needed more than newton_target + 2, and on every rejected
 *   step: no convergence, or an inconsistent step (cont_step_check): the
 *   angles between t_k, t_{k+1} and the secant y_{k+1} - y_k exceed
 *   max_angle, or lambda moved against the sign of t_lambda at both ends
 *   (two hidden folds, or a jump onto another part of the branch).
 * Below ds_corner a step the corrector rejected is replaced by the corner
 *   pass if it finds the branch (cont_corner.c).  A step the corrector
 *   rejects at ds_min, or more than max_fail rejections in a row, end the
 *   run with CONT_ENOCONV.
 * A step beyond lambda_min/lambda_max ends exactly on the bound. */
#include <math.h>
#include <string.h>

#include "cont_internal.h"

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
int
cont_step_check (cont_stepper *s, int *flip)
{
  size_t n = s->n, N = s->N, i;
  double qn, ct, c0, c1, ca = cos (s->par.max_angle), tol;
  for (i = 0; i < N; i++)
    s->yw[i] = s->ypend[i] - s->y[i];
  qn = sqrt (cont_wdot (s, s->yw, s->yw));
  *flip = 0;
  if (!(qn > 0.0))
    return 1;
  ct = cont_wdot (s, s->t, s->tpend);
  c0 = cont_wdot (s, s->yw, s->t) / qn;
  c1 = cont_wdot (s, s->yw, s->tpend) / qn;
  *flip = c1 < 0.0;
  if (!(ct >= ca) || !(c0 >= ca) || !(c1 >= ca))
    return 1;
  tol = 10.0 * s->par.epsrel_x * (1.0 + cont_norm_inf (N, s->y));
  if (s->t[n] * s->tpend[n] > 0.0 && s->yw[n] * s->t[n] < 0.0
      && fabs (s->yw[n]) > tol)
    return 2;
  return 0;
}

int
cont_reject_step (cont_stepper *s, cont_trial *tr, int corrector)
{
  double ds = tr->ds_used;
  s->nfailed++;
  s->nconsec_fail++;
  if (corrector && ds <= s->par.ds_corner && !tr->corner_tried)
    {
      int st;
      tr->corner_tried = 1;
      st = cont_corner_pass (s, tr);
      if (st <= 0)
        return st; /* a corner step replaces the rejected one, or fatal */
    }
  if (corrector
      && (ds <= s->par.ds_min * 1.0000001 || s->nconsec_fail > s->par.max_fail))
    return cont_set_error (
        s->errmsg, CONT_ENOCONV,
        "corrector failed at ds = %.3g (ds_min = %.3g) after lambda = %.10g",
        ds, s->par.ds_min, s->y[s->n]);
  if (s->nconsec_fail > s->par.max_fail)
    return cont_set_error (s->errmsg, CONT_ENOCONV,
                           "too many rejected steps after lambda = %.10g",
                           s->y[s->n]);
  s->ds = fmax (s->par.ds_min, ds * s->par.shrink);
  return CONT_STEP_RETRY;
}

void
cont_step_accepted (cont_stepper *s, size_t nit)
{
  s->nconsec_fail = 0;
  if (nit <= s->par.newton_target)
    s->ds = fmin (s->par.ds_max, s->ds * s->par.grow);
  else if (nit > s->par.newton_target + 2)
    s->ds = fmax (s->par.ds_min, s->ds * s->par.shrink);
}

int
cont_clip_to_bounds (cont_stepper *s, cont_trial *tr)
{
  size_t n = s->n, N = s->N, i;
  double lb, frac;
  int st;
  if (!(s->ypend[n] > s->par.lambda_max || s->ypend[n] < s->par.lambda_min))
    return 0;
  lb = s->ypend[n] > s->par.lambda_max ? s->par.lambda_max
                                       : s->par.lambda_min;
  frac = (lb - s->y[n]) / (s->ypend[n] - s->y[n]);
  for (i = 0; i < N; i++)
    s->ytry[i] = s->y[i] + frac * (s->ypend[i] - s->y[i]);
  s->ytry[n] = lb;
  st = cont_correct_lambda (s, s->ytry, 1, s->ttry, s->Jpend, &tr->sg,
                            &tr->nit);
  if (st < 0)
    return st;
  if (st == 0)
    {
      memcpy (s->ypend, s->ytry, N * sizeof (double));
      /* tangent oriented like the current one */
      if (cont_wdot (s, s->ttry, s->t) < 0)
        for (i = 0; i < N; i++)
          s->ttry[i] = -s->ttry[i];
      /* The BP test is sign det A with the tangent as the last row; the
       * corrector on the bound had the row e_lambda instead.  With t the
       * kernel direction, det [R_y; (W t)^T] = c <t, t> and det [R_y;
       * e_lambda^T] = c t_lambda: the same sign only where t_lambda > 0,
       * so a branch that leaves through lambda_min (t_lambda < 0) would
       * show a spurious BP on its last point. */
      if (s->ttry[n] < 0.0)
        tr->sg = -tr->sg;
      memcpy (s->tpend, s->ttry, N * sizeof (double));
      s->done = 1;
      return 0;
    }
  /* No solution exactly on the bound (e.g. the branch turns just before
   * it): never deliver a point outside the bounds; retry with a shorter
   * step, which finds the turn inside. */
  if (tr->ds_used > s->par.ds_min * 1.0000001 && !tr->corner_step)
    return cont_reject_step (s, tr, 0);
  return cont_set_error (s->errmsg, CONT_ENOCONV,
                         "no solution on the bound lambda = %g although the "
                         "branch crosses it after lambda = %.10g",
                         lb, s->y[n]);
}
