/* libcont/cont_corner.c -- the corner pass of the continuation stepper
 * (doc/models.md, friction1).
 *
 * Once a step the corrector rejected has shrunk below ds_corner, the
 * branch is looked for at distance r = ds_corner (then 4 ds_corner,
 * ds_corner / 4) from the current point y_k, and an intersection that does
 * not lead back along the incoming branch is kept:
 *   mode 0: a natural-parameter step to lambda_k + dir r / theta at fixed
 *           lambda (corners across which lambda keeps its direction dir,
 *           the usual case in an FRF);
 *   mode 1: the sphere |y - y_k| = r, with guesses along the null vector
 *           of R_x evaluated beyond the corner (at y_k + r t_k), both
 *           signs, then along t_k itself.
 * The tangent of a corner point is oriented by the secant, so turns by
 * more than 90 degrees can be followed. */
#include <math.h>
#include <string.h>

#include "cont_internal.h"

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

/* Mode 0: the point at lambda_k + dir rr / theta into ypend/tpend/Jpend,
 * its tangent along dir.  Returns as cont_correct. */
static int
corner_lambda (cont_stepper *s, cont_trial *tr, double rr, double dir)
{
  size_t N = s->N, i;
  int st;
  memcpy (s->ypend, s->y, N * sizeof (double));
  s->ypend[s->n] += dir * rr / s->par.lambda_scale;
  st = cont_correct_lambda (s, s->ypend, 1, s->tpend, s->Jpend, &tr->sg,
                            &tr->nit);
  if (st == 0 && dir < 0)
    for (i = 0; i < N; i++)
      s->tpend[i] = -s->tpend[i];
  return st;
}

/* Mode 1: a point on the sphere of radius rr that is not on the incoming
 * branch into ypend/tpend/Jpend.  Returns 0, > 0 (none), < 0 fatal. */
static int
corner_sphere (cont_stepper *s, cont_trial *tr, double rr)
{
  size_t N = s->N, i;
  int ig, st;
  cont_predict (N, s->y, s->t, rr, s->ytry);
  st = cont_eval_jacobian (s, s->ytry);
  if (st < 0)
    return st;
  if (st == 0 && cont_factor_bordered (s, s->t, NULL) == 0)
    {
      /* the null vector, normalized (its norm is not checked here) */
      if (cont_unit_tangent (s, s->ttry) < 0)
        return CONT_ELAPACK;
    }
  else
    memcpy (s->ttry, s->t, N * sizeof (double));
  /* the component along t_k is 1/|z| > 0: the turning candidate is the
   * negated one */
  st = 1;
  for (ig = 0; ig < 3 && st != 0; ig++)
    {
      int sgn = ig == 0 ? -1 : 1;
      for (i = 0; i < N; i++)
        s->ypend[i] = s->y[i] + rr * (ig < 2 ? sgn * s->ttry[i] : s->t[i]);
      st = cont_correct_sphere (s, s->ypend, s->y, rr, s->tpend, s->Jpend,
                                &tr->sg, &tr->nit);
      if (st < 0)
        return st;
      if (st == 0 && backward_point (s, s->ypend))
        st = 1; /* the incoming branch: try the next guess */
    }
  return st;
}

int
cont_corner_pass (cont_stepper *s, cont_trial *tr)
{
  static const double rfac[3] = { 1.0, 4.0, 0.25 };
  size_t ir, mode, i;
  double dir = s->t[s->n] >= 0 ? 1.0 : -1.0;
  for (mode = 0; mode < 2; mode++)
    for (ir = 0; ir < 3; ir++)
      {
        double rr = s->par.ds_corner * rfac[ir], d2 = 0.0;
        int st = mode == 0 ? corner_lambda (s, tr, rr, dir)
                           : corner_sphere (s, tr, rr);
        if (st < 0)
          return st;
        if (st)
          continue;
        /* natural-parameter steps (mode 0) go forward in lambda by
         * construction; sphere points must not be backward */
        for (i = 0; i < s->N; i++)
          d2 += (s->ypend[i] - s->y[i]) * (s->ypend[i] - s->y[i]);
        if ((mode == 0 || !backward_point (s, s->ypend)) && d2 > 0.0)
          {
            s->ds = rr;
            tr->ds_used = rr;
            s->ncorners++;
            tr->corner_step = 1;
            return 0;
          }
      }
  return 1;
}
