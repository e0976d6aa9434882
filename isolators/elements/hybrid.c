/* isolators/elements/hybrid.c -- the hybrid stick/slip time integrator
 * shared by the friction isolators (friction_td.c) and the n-DOF systems
 * with hysteretic elements (nsys_td.c).
 *
 * Part of isocont.  See elements.h for the method. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "cont.h"
#include "elements.h"

struct elem_hybrid
{
  elem_hybrid_problem pb;
  fric_td_params par;
  gsl_odeiv2_step *st;
  gsl_odeiv2_control *co;
  gsl_odeiv2_evolve *ev;
  gsl_odeiv2_system sys;
  double T, t, h, hmax;
  double *yv, *y0, *ym, *yerr; /* dim each (advance scratch)     */
  double *z0, *e0;             /* dim, m (steady-state test)     */
};

fric_td_params
fric_td_params_default (void)
{
  fric_td_params p;
  p.epsabs = 1e-12;
  p.epsrel = 1e-11;
  p.min_periods = 5;
  p.max_periods = 4000;
  p.steady_tol = 1e-9;
  p.event_tol = 1e-13;
  p.max_events = 100000;
  return p;
}

elem_hybrid *
elem_hybrid_alloc (const elem_hybrid_problem *pb, const fric_td_params *par,
                   double T)
{
  elem_hybrid *H = calloc (1, sizeof *H);
  size_t n = pb->dim;
  if (H == NULL)
    return NULL;
  H->pb = *pb;
  H->par = *par;
  H->yv = malloc ((5 * n + pb->m + 1) * sizeof *H->yv);
  H->st = gsl_odeiv2_step_alloc (gsl_odeiv2_step_rk8pd, n);
  H->co = gsl_odeiv2_control_standard_new (par->epsabs, par->epsrel, 1.0,
                                           0.0);
  H->ev = gsl_odeiv2_evolve_alloc (n);
  if (H->yv == NULL || H->st == NULL || H->co == NULL || H->ev == NULL)
    {
      elem_hybrid_free (H);
      return NULL;
    }
  H->y0 = H->yv + n;
  H->ym = H->y0 + n;
  H->yerr = H->ym + n;
  H->z0 = H->yerr + n;
  H->e0 = H->z0 + n;
  H->sys.function = pb->rhs;
  H->sys.jacobian = NULL;
  H->sys.dimension = n;
  H->sys.params = pb->ctx;
  H->T = T;
  H->t = 0.0;
  H->hmax = T / 64.0;
  H->h = T / 256.0;
  return H;
}

void
elem_hybrid_free (elem_hybrid *H)
{
  if (H == NULL)
    return;
  if (H->ev)
    gsl_odeiv2_evolve_free (H->ev);
  if (H->co)
    gsl_odeiv2_control_free (H->co);
  if (H->st)
    gsl_odeiv2_step_free (H->st);
  free (H->yv);
  free (H);
}

double
elem_hybrid_time (const elem_hybrid *H)
{
  return H->t;
}

/* Locates the event inside the accepted step (t0, t] from (t0, y0) to
 * (t, yv) by Illinois regula falsi on phi, each trial a single rk8pd step
 * from (t0, y0); the located time and state go to (t, yv).  phi at the
 * step start may exceed 0 by rounding and counts as 0.  Not
 * gsl_root_fsolver_brent: its iterates place the events differently
 * within event_tol, which moved a printed digit of the time-domain
 * results (isocont validate friction2). */
static int
locate_event (elem_hybrid *H, double t0)
{
  const elem_hybrid_problem *pb = &H->pb;
  size_t n = pb->dim;
  double lo = 0, hi = H->t - t0, tm = hi;
  double flo = pb->phi (pb->ctx, t0, H->y0);
  double fhi = pb->phi (pb->ctx, H->t, H->yv);
  int side = 0, it;
  if (flo > 0)
    flo = 0;
  memcpy (H->ym, H->yv, n * sizeof *H->ym);
  for (it = 0; it < 200 && hi - lo > H->par.event_tol; it++)
    {
      double fm;
      tm = lo - flo * (hi - lo) / (fhi - flo);
      if (!(tm > lo && tm < hi))
        tm = 0.5 * (lo + hi);
      memcpy (H->ym, H->y0, n * sizeof *H->ym);
      gsl_odeiv2_step_reset (H->st);
      if (gsl_odeiv2_step_apply (H->st, t0, tm, H->ym, H->yerr, NULL, NULL,
                                 &H->sys) != GSL_SUCCESS)
        return CONT_EGSL;
      fm = pb->phi (pb->ctx, t0 + tm, H->ym);
      if (fm > 0)
        {
          hi = tm, fhi = fm;
          if (side == 1)
            flo *= 0.5;
          side = 1;
        }
      else
        {
          lo = tm, flo = fm;
          if (side == -1)
            fhi *= 0.5;
          side = -1;
        }
    }
  H->t = t0 + tm;
  memcpy (H->yv, H->ym, n * sizeof *H->yv);
  return CONT_OK;
}

/* Advances to t_end, locating and applying every event. */
static int
advance (elem_hybrid *H, double t_end)
{
  const elem_hybrid_problem *pb = &H->pb;
  long guard = 0;
  while (H->t < t_end)
    {
      double t0 = H->t;
      int st;
      memcpy (H->y0, H->yv, pb->dim * sizeof *H->y0);
      if (H->h > H->hmax)
        H->h = H->hmax;
      st = gsl_odeiv2_evolve_apply (H->ev, H->co, H->st, &H->sys, &H->t,
                                    t_end, &H->h, H->yv);
      if (st != GSL_SUCCESS)
        return st == GSL_EBADFUNC ? CONT_EMODEL : CONT_EGSL;
      if (pb->phi (pb->ctx, H->t, H->yv) > 0)
        {
          st = locate_event (H, t0);
          if (st != CONT_OK)
            return st;
          pb->event (pb->ctx, H->t, H->yv);
          gsl_odeiv2_evolve_reset (H->ev);
          if (++guard > H->par.max_events)
            return CONT_EMAXITER;
        }
    }
  return CONT_OK;
}

/* Largest relative change of the state and of the deflections over the
 * period just integrated (z0, e0: their values a period ago). */
static double
period_change (const elem_hybrid *H)
{
  const elem_hybrid_problem *pb = &H->pb;
  double d = 0.0;
  size_t i;
  for (i = 0; i < pb->m; i++)
    {
      double e1 = pb->edef (pb->ctx, H->t, H->yv, i);
      double di = fabs (e1 - H->e0[i]) / (pb->eoff[i] + fabs (e1));
      if (di > d)
        d = di;
    }
  for (i = 0; i < pb->dim; i++)
    {
      double di = fabs (H->yv[i] - H->z0[i]) / (1.0 + fabs (H->yv[i]));
      if (di > d)
        d = di;
    }
  return d;
}

int
elem_hybrid_steady (elem_hybrid *H, double y[], size_t nt, size_t nsamp,
                    double samples[], int *steady, size_t *periods)
{
  const elem_hybrid_problem *pb = &H->pb;
  const fric_td_params *par = &H->par;
  double T = H->T, dprev = 0.0, t0;
  size_t np = 0, i, j;
  int st;
  *steady = 0;
  memcpy (H->yv, y, pb->dim * sizeof *H->yv);
  while (!*steady)
    {
      double d, rho;
      memcpy (H->z0, H->yv, pb->dim * sizeof *H->z0);
      for (i = 0; i < pb->m; i++)
        H->e0[i] = pb->edef (pb->ctx, H->t, H->yv, i);
      st = advance (H, (double) (np + 1) * T);
      if (st != CONT_OK)
        return st;
      np++;
      d = period_change (H);
      if (!isfinite (d))
        return CONT_ENAN;
      /* remaining transient ~ d rho / (1 - rho), rho = contraction per
       * period estimated from two successive changes */
      rho = (dprev > 0) ? d / dprev : 1.0;
      dprev = d;
      if (np >= par->min_periods && rho < 0.99
          && d * rho / (1.0 - rho) <= par->steady_tol)
        *steady = 1;
      else if (np >= par->min_periods && d <= 1e-3 * par->steady_tol)
        *steady = 1;
      else if (np >= par->max_periods)
        break;
    }
  /* record one more period at the sample phases */
  t0 = (double) np * T;
  for (j = 0; j < nt; j++)
    {
      st = advance (H, t0 + T * (double) j / (double) nt);
      if (st != CONT_OK)
        return st;
      memcpy (samples + j * nsamp, H->yv, nsamp * sizeof *samples);
    }
  st = advance (H, t0 + T);
  if (st != CONT_OK)
    return st;
  np++;
  memcpy (y, H->yv, pb->dim * sizeof *y);
  *periods = np;
  return CONT_OK;
}
