/* isolators/analysis/iso_frf_start.c -- a start that Newton misses, found
 * by continuation in the excitation level (see iso_frf.h,
 * iso_frf_start_level; doc/methods.md, "Coverage of the range").
 *
 * Part of isocont.  The homotopy H(X, s) = R(X, p) - (1 - s) R(0, p) is a
 * cont_model with one more parameter, s = p[np]; X = 0 solves it at s = 0
 * and it is R at s = 1.  Its Jacobian in X is R's, in s it is R(0, p). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "iso_frf.h"

/* Steps of the level continuation in units of the linear response. */
#define LV_DS 0.02
#define LV_DS_MAX 0.1
#define LV_POINTS 3000

typedef struct
{
  cont_model base; /* R of the FRF (np parameters) */
  const double *r0; /* R(0, p), n values */
} lv_ctx;

static int
lv_residual (size_t n, const double x[], size_t np, const double p[],
             double r[], void *params)
{
  lv_ctx *c = params;
  double w = 1.0 - p[np - 1];
  size_t i;
  int st = c->base.residual (n, x, np - 1, p, r, c->base.params);
  if (st != 0)
    return st;
  for (i = 0; i < n; i++)
    r[i] -= w * c->r0[i];
  return 0;
}

static int
lv_jacobian (size_t n, const double x[], size_t np, const double p[],
             size_t ip, unsigned want, double dr_dx[], double dr_dp[],
             unsigned *done, void *params)
{
  lv_ctx *c = params;
  unsigned d = 0;
  int st = 0;
  if ((want & CONT_WANT_DX) && c->base.jacobian != NULL)
    {
      st = c->base.jacobian (n, x, np - 1, p, 0, CONT_WANT_DX, dr_dx, NULL,
                             &d, c->base.params);
      if (st != 0)
        return st;
      d &= CONT_WANT_DX;
    }
  if ((want & CONT_WANT_DP) && ip == np - 1)
    {
      memcpy (dr_dp, c->r0, n * sizeof *dr_dp);
      d |= CONT_WANT_DP;
    }
  if (done != NULL)
    *done = d;
  return 0;
}

/* The largest |X| of the first Newton step from X = 0 at p: the size of
 * the linear response, the length unit of the level continuation. */
static double
lv_scale (const cont_model *cm, const cont_params *cp, const double p[],
          double *x)
{
  cont_params one = *cp;
  double s = 0.0;
  size_t i;
  one.max_newton = 1;
  memset (x, 0, cm->n * sizeof *x);
  (void) cont_newton (cm, &one, x, p);
  for (i = 0; i < cm->n; i++)
    if (isfinite (x[i]) && fabs (x[i]) > s)
      s = fabs (x[i]);
  return s > 0 ? s : 1.0;
}

/* Steps the homotopy from s = 0 until s passes 1; the point there into x.
 * Returns CONT_OK or why not. */
static int
lv_run (cont_stepper *s, const double pz[], size_t n, double x[])
{
  int st;
  memset (x, 0, n * sizeof *x);
  st = cont_stepper_init (s, x, pz, +1);
  if (st != CONT_OK)
    return st;
  for (;;)
    {
      st = cont_step (s);
      if (st == CONT_DONE)
        break;
      if (st < 0)
        return st;
    }
  if (!(cont_stepper_lambda (s) >= 1.0 - 1e-6))
    return CONT_ENOCONV; /* turned back to s = 0, or the budget */
  memcpy (x, cont_stepper_x (s), n * sizeof *x);
  return CONT_OK;
}

int
iso_frf_start_level (iso_frf *f, const iso_frf_params *par, const double p[],
                     double X[])
{
  lv_ctx c;
  cont_model hm;
  cont_params cp;
  cont_stepper *s = NULL;
  double *r0, *pz, *x, xs;
  size_t n, np;
  int st;
  if (f == NULL || par == NULL || p == NULL || X == NULL)
    return CONT_EINVAL;
  if (hb_model_cont (iso_frf_hb_model (f), &c.base) != CONT_OK)
    return CONT_EINVAL;
  n = c.base.n;
  np = c.base.np;
  r0 = malloc ((2 * n + np + 1) * sizeof *r0);
  if (r0 == NULL)
    return CONT_ENOMEM;
  x = r0 + n;
  pz = x + n;
  memcpy (pz, p, np * sizeof *pz);
  pz[np] = 0.0;
  memset (x, 0, n * sizeof *x);
  st = c.base.residual (n, x, np, p, r0, c.base.params);
  if (st != 0)
    {
      free (r0);
      return st < 0 ? CONT_EMODEL : CONT_ENOCONV;
    }
  c.r0 = r0;
  memset (&hm, 0, sizeof hm);
  hm.n = n;
  hm.np = np + 1;
  hm.residual = lv_residual;
  hm.jacobian = lv_jacobian;
  hm.params = &c;
  cp = par->cont;
  xs = lv_scale (&c.base, &cp, p, x);
  cp.ip = np;
  cp.lambda_min = -1e-9;
  cp.lambda_max = 1.0;
  cp.lambda_scale = xs;
  cp.ds = LV_DS * xs;
  cp.ds_max = LV_DS_MAX * xs;
  cp.ds_min = 1e-10 * xs;
  cp.ds_corner = 0.0;
  cp.detect = 0;
  cp.stability = 0;
  cp.max_points = LV_POINTS;
  s = cont_stepper_alloc (&hm, &cp, &st);
  if (s == NULL)
    {
      free (r0);
      return st;
    }
  st = lv_run (s, pz, n, x);
  cont_stepper_free (s);
  if (st == CONT_OK)
    st = iso_frf_solve (f, p, x); /* polish at s = 1 exactly */
  if (st == CONT_OK)
    memcpy (X, x, n * sizeof *X);
  free (r0);
  return st == CONT_EMODEL || st == CONT_ENOMEM ? st
         : st == CONT_OK                        ? CONT_OK
                                                : CONT_ENOCONV;
}
