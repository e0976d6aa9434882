/* isolators/elements/friction_td.c -- hybrid stick/slip time integration
 * of the single-DOF friction isolator (fric_sys) on the shared integrator
 * (hybrid.c), and its initial state from a harmonic-balance solution.
 *
 * Part of isocont.  See elements.h for the equations. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "cont.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct
{
  const fric_sys *S;
  double Omega;
  int mode;
  double s;
} td_ctx;

static double
elem_force (const td_ctx *c, double u)
{
  if (c->mode == FRIC_STUCK)
    return fric_g (&c->S->el, u - c->s, NULL);
  return (c->mode == FRIC_SLIP_POS ? 1 : -1) * c->S->el.fs;
}

static int
td_rhs (double t, const double yv[], double dy[], void *params)
{
  const td_ctx *c = params;
  const fric_sys *S = c->S;
  double u = yv[0], v = yv[1], fsm = 0, dfs;
  if (S->has_s)
    fsm = elem_hslds_div (S->gamma_s, S->delta_s, u, &dfs);
  dy[0] = v;
  dy[1] = -2.0 * S->xi * v - S->klin * u - fsm - elem_force (c, u)
          + c->Omega * c->Omega * S->Zhat * sin (c->Omega * t);
  return GSL_SUCCESS;
}

/* Violation of the current mode (> 0: the mode has ended).  Stuck:
 * |f| - Fs, written as |e| - y (g is increasing) less a tolerance for the
 * rounding of e = u - s; slipping: minus the slip velocity sgn(s') u'. */
static double
td_phi (void *ctx, double t, const double yv[])
{
  const td_ctx *c = ctx;
  (void) t;
  if (c->mode == FRIC_STUCK)
    {
      double y = c->S->el.y, e = yv[0] - c->s;
      double tol = 1e-12 * y + 64 * DBL_EPSILON * (fabs (yv[0]) + fabs (c->s));
      return fabs (e) - y - tol;
    }
  return -(c->mode == FRIC_SLIP_POS ? 1 : -1) * yv[1];
}

/* The mode change at a located event. */
static void
td_switch (void *ctx, double t, double yv[])
{
  td_ctx *c = ctx;
  double y = c->S->el.y;
  if (c->mode == FRIC_STUCK)
    {
      int sig = (yv[0] - c->s > 0) ? 1 : -1;
      if (sig * yv[1] >= 0)
        c->mode = sig > 0 ? FRIC_SLIP_POS : FRIC_SLIP_NEG;
    }
  else
    {
      /* stick onset: the slip velocity is zero by definition (removing the
       * location error avoids Zeno-like re-triggering); the element sticks
       * unless the stuck acceleration keeps it moving the same way (a
       * touch of u' = 0), in which case it goes on slipping */
      int sig = (c->mode == FRIC_SLIP_POS) ? 1 : -1;
      double dy[2], s_old = c->s;
      int m_old = c->mode;
      yv[1] = 0.0;
      c->s = yv[0] - sig * y;
      c->mode = FRIC_STUCK;
      td_rhs (t, yv, dy, c);
      if (sig * dy[1] > 0)
        {
          c->mode = m_old;
          c->s = s_old;
        }
    }
}

/* Spring deflection e = u - s (+-y while slipping). */
static double
td_edef (void *ctx, double t, const double yv[], size_t k)
{
  const td_ctx *c = ctx;
  (void) t;
  (void) k;
  if (c->mode == FRIC_STUCK)
    return yv[0] - c->s;
  return (c->mode == FRIC_SLIP_POS ? 1 : -1) * c->S->el.y;
}

int
fric_td_steady (const fric_sys *S, double Omega, double y[3],
                const hb_plan *hp, const fric_td_params *par, double X[],
                size_t *periods)
{
  static const double eoff[1] = { 1.0 };
  fric_td_params dp = fric_td_params_default ();
  elem_hybrid_problem pb;
  elem_hybrid *H = NULL;
  td_ctx c;
  size_t nt, np = 0;
  double *us, yield, e;
  int st = CONT_OK, steady = 0;
  if (S == NULL || y == NULL || hp == NULL || X == NULL || !(Omega > 0)
      || hb_plan_ndof (hp) != 1)
    return CONT_EINVAL;
  if (par == NULL)
    par = &dp;
  /* GSL's error control signals negative tolerances */
  if (!(par->epsabs >= 0.0) || !(par->epsrel >= 0.0))
    return CONT_EINVAL;
  yield = S->el.y;
  nt = hb_plan_nt (hp);
  us = malloc (nt * sizeof *us);
  c.S = S;
  c.Omega = Omega;
  /* initial mode from (u, u', s) */
  e = y[0] - y[2];
  c.mode = FRIC_STUCK;
  c.s = y[2];
  if (e >= yield * (1.0 - 1e-12))
    {
      c.s = y[0] - yield;
      if (y[1] > 0)
        c.mode = FRIC_SLIP_POS;
    }
  else if (e <= -yield * (1.0 - 1e-12))
    {
      c.s = y[0] + yield;
      if (y[1] < 0)
        c.mode = FRIC_SLIP_NEG;
    }
  pb.dim = 2;
  pb.rhs = td_rhs;
  pb.phi = td_phi;
  pb.event = td_switch;
  pb.m = 1;
  pb.edef = td_edef;
  pb.eoff = eoff;
  pb.ctx = &c;
  if (us != NULL)
    H = elem_hybrid_alloc (&pb, par, 2.0 * M_PI / Omega);
  if (H == NULL)
    {
      free (us);
      return CONT_ENOMEM;
    }
  st = elem_hybrid_steady (H, y, nt, 1, us, &steady, &np);
  if (st == CONT_OK)
    {
      st = hb_from_time (hp, us, X);
      if (st == CONT_OK && !steady)
        st = CONT_EMAXITER;
      y[2] = y[0] - td_edef (&c, elem_hybrid_time (H), y, 0);
      if (periods)
        *periods = np;
    }
  elem_hybrid_free (H);
  free (us);
  return st;
}

int
fric_state_from_hb (const fric_sys *S, double Omega, const hb_plan *hp,
                    const double X[], double y[3])
{
  size_t nt;
  double *u, *du, *f, e0 = 0;
  int mode0 = FRIC_STUCK, st;
  if (S == NULL || hp == NULL || X == NULL || y == NULL
      || hb_plan_ndof (hp) != 1)
    return CONT_EINVAL;
  nt = hb_plan_nt (hp);
  u = malloc (3 * nt * sizeof *u);
  if (u == NULL)
    return CONT_ENOMEM;
  du = u + nt;
  f = du + nt;
  st = hb_to_time (hp, X, u, du);
  if (st == CONT_OK)
    {
      fric_aft (&S->el, nt, u, du, 1.0, 0, f, NULL, NULL, &mode0, &e0);
      y[0] = u[0];
      y[1] = Omega * du[0];
      y[2] = u[0] - e0;
    }
  free (u);
  return st;
}

int
fric_integrate (const fric_sys *S, double Omega, const hb_plan *hp,
                double y[3], double X[])
{
  if (isnan (y[0]))
    {
      int st = fric_state_from_hb (S, Omega, hp, X, y);
      if (st != CONT_OK)
        return st;
    }
  return fric_td_steady (S, Omega, y, hp, NULL, X, NULL);
}
