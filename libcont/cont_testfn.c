/* libcont/cont_testfn.c -- the test functions of the continuation events.
 *
 * At every accepted point:  fold: t_lambda;  BP: sign det A;  stability:
 * the number of multipliers outside the unit circle (model callback);
 * user: g(x, p, t).  An event lies between two points where one of them
 * changes sign (the count: changes).  The continuous stability test of a
 * count change from nu0 to nu1 is the r-th largest |mu| - 1,
 * r = max(nu0, nu1). */
#include <math.h>

#include "cont_internal.h"
#include "flq.h"

int
cont_stability_at (cont_stepper *s, const double y[], const double Jy[],
                   double mre[], double mim[], int *nunst)
{
  int st, nu = -1;
  if (!s->par.stability)
    {
      *nunst = -1;
      return 0;
    }
  cont_sync_p (s, y);
  st = s->m.stability (s->n, y, s->m.np, s->p, Jy, mre, mim, &nu,
                       s->m.stab_params);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "stability callback failed (status %d) at lambda = %.10g",
                           st, y[s->n]);
  *nunst = st ? -1 : nu;
  return 0;
}

double
cont_stab_test (const cont_stepper *s, const double mre[], const double mim[],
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

int
cont_user_test (cont_stepper *s, const double y[], const double t[],
                double *g)
{
  int st;
  if (!s->m.user || !(s->par.detect & CONT_DETECT_USER))
    {
      *g = 0.0;
      return 0;
    }
  cont_sync_p (s, y);
  st = s->m.user (s->n, y, s->m.np, s->p, t, g, s->m.user_params);
  if (st < 0)
    return cont_set_error (s->errmsg, CONT_EMODEL,
                           "user test function failed (status %d)", st);
  if (st > 0 || !isfinite (*g))
    *g = 0.0;
  return 0;
}

int
cont_test_functions (cont_stepper *s, const double y[], const double t[],
                     const double J[], double mre[], double mim[], int sg,
                     int *nunst, double g[4])
{
  int st = cont_stability_at (s, y, J, mre, mim, nunst);
  if (st)
    return st;
  g[CONT_G_FOLD] = t[s->n];
  g[CONT_G_BP] = sg;
  g[CONT_G_STAB] = *nunst;
  return cont_user_test (s, y, t, &g[CONT_G_USER]);
}

/* A stability change is typed by the multipliers that cross the unit
 * circle; a real multiplier through +1 where t_lambda keeps its sign (no
 * fold in the step: the fold test has priority) is a branch point, e.g.
 * the symmetry-breaking pitchfork of a branch with odd harmonics only, and
 * is reported as CONT_EV_BRANCH, never as a fold. */
cont_event
cont_event_type (const cont_stepper *s, int w, const double mre1[],
                 const double mim1[])
{
  cont_event ev;
  switch (w)
    {
    case CONT_G_FOLD:
      return CONT_EV_FOLD;
    case CONT_G_BP:
      return CONT_EV_BRANCH;
    case CONT_G_USER:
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
