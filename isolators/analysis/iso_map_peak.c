/* isolators/analysis/iso_map_peak.c -- the main-branch peak tracer of the
 * maps (see iso_map.h): the branch from omega_start continued in Omega,
 * its maximum of A1 located as the zero of g = dA1/ds.
 *
 * Part of isocont.  Licence: GPL (as GSL).  See iso_map.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "iso_map.h"

/* Relative step of the directional difference (generic peak test). */
#define MAP_DIFF_H 1e-6
/* Relative tolerance when comparing A1 values along a branch. */
#define MAP_REL_TIE 1e-12
/* Agreement required between the analytic A1 and the model's output. */
#define MAP_A1_CHECK 1e-9

enum
{
  A1_BASE = 0,   /* T_a = |(a1, b1 + Zhat)| / Zhat                      */
  A1_FORCE = 1,  /* |(a1, b1)|                                          */
  A1_GENERIC = 2 /* the model's output (central differences along t)    */
};

struct iso_map_tracer
{
  const iso_model *m;
  iso_map_params par;
  iso_frf *f;
  hb_model *hm;
  const hb_plan *hp;
  cont_model cm;
  cont_params cp;
  cont_stepper *s;
  size_t n, np, ic, is, iz;
  int kind;
  double *x, *p, *xs, *ps;
};

iso_map_params
iso_map_params_default (void)
{
  iso_map_params p;
  memset (&p, 0, sizeof p);
  p.nh = 1;
  p.omega_start = 0.01;
  p.omega_end = 3.0;
  p.a_big = 1e4;
  p.eps_event = 1e-9;
  p.frf = iso_frf_params_default ();
  p.frf.stability = ISO_FRF_STAB_NONE;
  p.frf.peaks = 0;
  p.frf.cont.ds_max = 0.3;
  p.frf.cont.max_points = 4000;
  return p;
}

/* ---- A1 and its derivative along the branch ---------------------------- */

static double
tracer_A1 (iso_map_tracer *t, const double x[], const double p[])
{
  iso_output o;
  if (t->kind == A1_BASE)
    return hypot (x[t->ic], x[t->is] + p[t->iz]) / p[t->iz];
  if (t->kind == A1_FORCE)
    return hypot (x[t->ic], x[t->is]);
  if (iso_model_output (t->m, t->hp, x, p, &o) != CONT_OK)
    return NAN;
  return o.A1;
}

/* g = dA1/ds along the unit tangent tg (n + 1 values, last = dOmega/ds). */
static int
tracer_user (size_t n, const double x[], size_t np, const double p[],
             const double tg[], double *g, void *params)
{
  iso_map_tracer *t = params;
  (void) np;
  if (t->kind == A1_BASE)
    {
      double z = p[t->iz], a = x[t->ic], b = x[t->is] + z, h = hypot (a, b);
      if (!(h > 0))
        return 1;
      *g = (a * tg[t->ic] + b * tg[t->is]) / (z * h);
    }
  else if (t->kind == A1_FORCE)
    {
      double a = x[t->ic], b = x[t->is], h = hypot (a, b);
      if (!(h > 0))
        return 1;
      *g = (a * tg[t->ic] + b * tg[t->is]) / h;
    }
  else
    {
      size_t i;
      double ap, am, h = MAP_DIFF_H;
      memcpy (t->ps, p, t->np * sizeof *p);
      for (i = 0; i < n; i++)
        t->xs[i] = x[i] + h * tg[i];
      t->ps[0] = p[0] + h * tg[n];
      ap = tracer_A1 (t, t->xs, t->ps);
      for (i = 0; i < n; i++)
        t->xs[i] = x[i] - h * tg[i];
      t->ps[0] = p[0] - h * tg[n];
      am = tracer_A1 (t, t->xs, t->ps);
      *g = (ap - am) / (2.0 * h);
    }
  return isfinite (*g) ? 0 : 1;
}

/* Chooses the analytic A1 when it reproduces the model's output. */
static void
tracer_pick_kind (iso_map_tracer *t)
{
  const iso_model_type *T = iso_model_type_of (t->m);
  iso_output o;
  size_t i;
  double a;
  t->kind = A1_GENERIC;
  if (t->ic == (size_t) -1 || t->is == (size_t) -1)
    return;
  memcpy (t->ps, iso_model_p (t->m), t->np * sizeof *t->ps);
  t->ps[0] = 0.7;
  for (i = 0; i < t->n; i++)
    t->xs[i] = 0.013 * (double) (i + 1) + 0.002 * (double) (i % 3);
  if (iso_model_output (t->m, t->hp, t->xs, t->ps, &o) != CONT_OK
      || !isfinite (o.A1))
    return;
  if (T->base_excited && t->iz != (size_t) -1 && t->ps[t->iz] > 0)
    {
      t->kind = A1_BASE;
      a = tracer_A1 (t, t->xs, t->ps);
      if (fabs (a - o.A1) <= MAP_A1_CHECK * (1.0 + fabs (o.A1)))
        return;
    }
  t->kind = A1_FORCE;
  a = tracer_A1 (t, t->xs, t->ps);
  if (fabs (a - o.A1) <= MAP_A1_CHECK * (1.0 + fabs (o.A1)))
    return;
  t->kind = A1_GENERIC;
}

iso_map_tracer *
iso_map_tracer_alloc (const iso_model *m, const iso_map_params *par,
                      int *status)
{
  iso_map_tracer *t;
  iso_frf_params fp;
  int st = CONT_OK;
  iso_map_params P = par ? *par : iso_map_params_default ();

  if (status)
    *status = CONT_EINVAL;
  if (m == NULL || iso_model_system (m) == NULL || P.nh == 0
      || !(P.omega_start >= 0) || !(P.omega_end > P.omega_start)
      || !isfinite (P.omega_end) || !(P.a_big > 0))
    return NULL;
  t = calloc (1, sizeof *t);
  if (t == NULL)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  t->m = m;
  t->par = P;
  fp = P.frf;
  fp.nh = P.nh;
  fp.omega_start = P.omega_start;
  fp.omega_end = P.omega_end;
  fp.stability = ISO_FRF_STAB_NONE;
  fp.peaks = 0;
  fp.store_coeffs = 0;
  t->f = iso_frf_alloc (m, &fp, &st);
  if (t->f == NULL)
    goto fail;
  t->hm = iso_frf_hb_model (t->f);
  t->hp = iso_frf_plan (t->f);
  t->n = iso_frf_n (t->f);
  t->np = iso_model_np (m);
  t->ic = hb_plan_index (t->hp, 1, HB_COS, 0);
  t->is = hb_plan_index (t->hp, 1, HB_SIN, 0);
  t->iz = iso_model_pindex (m, "Zhat");
  t->x = calloc (t->n, sizeof *t->x);
  t->xs = calloc (t->n, sizeof *t->xs);
  t->p = calloc (t->np, sizeof *t->p);
  t->ps = calloc (t->np, sizeof *t->ps);
  if (!t->x || !t->xs || !t->p || !t->ps)
    {
      st = CONT_ENOMEM;
      goto fail;
    }
  st = hb_model_cont (t->hm, &t->cm);
  if (st != CONT_OK)
    goto fail;
  tracer_pick_kind (t);
  t->cm.stability = NULL;
  t->cm.nmu = 0;
  t->cm.stab_params = NULL;
  t->cm.user = tracer_user;
  t->cm.user_params = t;
  t->cp = fp.cont;
  t->cp.ip = 0;
  t->cp.lambda_min = P.omega_start - 1e-9 * (1.0 + P.omega_start);
  t->cp.lambda_max = P.omega_end;
  t->cp.stability = 0;
  /* only the peak event: folds are counted from the sign of dOmega/ds
   * (locating them would cost a corrector per bisection step) */
  t->cp.detect = CONT_DETECT_USER;
  if (P.eps_event > 0)
    t->cp.eps_event = P.eps_event;
  t->s = cont_stepper_alloc (&t->cm, &t->cp, &st);
  if (t->s == NULL)
    goto fail;
  if (status)
    *status = CONT_OK;
  return t;
fail:
  if (status)
    *status = (st == CONT_OK) ? CONT_ENOMEM : st;
  iso_map_tracer_free (t);
  return NULL;
}

void
iso_map_tracer_free (iso_map_tracer *t)
{
  if (t == NULL)
    return;
  cont_stepper_free (t->s);
  iso_frf_free (t->f);
  free (t->x);
  free (t->xs);
  free (t->p);
  free (t->ps);
  free (t);
}

int
iso_map_tracer_peak (iso_map_tracer *t, const double p[], iso_map_peak *pk)
{
  enum
  {
    END_NONE,
    END_RANGE,
    END_RETURN,
    END_BIG
  } why = END_NONE;
  double last;
  int st, tsign;
  if (t == NULL || pk == NULL)
    return CONT_EINVAL;
  memset (pk, 0, sizeof *pk);
  pk->Tmax = NAN;
  pk->Omega = NAN;
  memcpy (t->p, p ? p : iso_model_p (t->m), t->np * sizeof *t->p);
  t->p[0] = t->par.omega_start;
  memset (t->x, 0, t->n * sizeof *t->x);
  st = iso_frf_solve (t->f, t->p, t->x);
  if (st == CONT_OK)
    st = cont_stepper_init (t->s, t->x, t->p, +1);
  if (st != CONT_OK)
    {
      pk->status = st;
      return st;
    }
  last = tracer_A1 (t, cont_stepper_x (t->s), cont_stepper_p (t->s));
  tsign = cont_stepper_tangent (t->s)[t->n] >= 0 ? 1 : -1;
  pk->Tmax = last;
  pk->Omega = cont_stepper_lambda (t->s);
  pk->npoints = 1;
  for (;;)
    {
      int ev = CONT_EV_NONE;
      double a, lam;
      st = cont_step (t->s);
      if (st == CONT_DONE)
        {
          lam = cont_stepper_lambda (t->s);
          if (lam >= t->cp.lambda_max)
            why = END_RANGE;
          else if (lam <= t->cp.lambda_min)
            why = END_RETURN;
          else
            pk->status = CONT_EMAXITER;
          break;
        }
      if (st < 0)
        {
          pk->status = st;
          break;
        }
      if (st != CONT_POINT && st != CONT_EVENT)
        continue;
      if (st == CONT_EVENT)
        ev = (int) cont_stepper_event (t->s);
      lam = cont_stepper_lambda (t->s);
      a = tracer_A1 (t, cont_stepper_x (t->s), cont_stepper_p (t->s));
      if (!isfinite (a))
        {
          pk->status = CONT_ENAN;
          break;
        }
      pk->npoints++;
      {
        int sg = cont_stepper_tangent (t->s)[t->n] >= 0 ? 1 : -1;
        if (sg != tsign)
          pk->nfolds++;
        tsign = sg;
      }
      if (a > pk->Tmax * (1.0 + MAP_REL_TIE)
          || (ev == CONT_EV_USER && a >= pk->Tmax * (1.0 - MAP_REL_TIE)))
        {
          pk->Tmax = a;
          pk->Omega = lam;
          pk->exact = (ev == CONT_EV_USER);
        }
      last = a;
      if (a > t->par.a_big)
        {
          why = END_BIG;
          break;
        }
    }
  pk->nfev = cont_stepper_nfev (t->s);
  if (pk->status == CONT_OK && why != END_NONE && !pk->exact
      && last >= pk->Tmax * (1.0 - MAP_REL_TIE) && pk->npoints > 1)
    pk->unbounded = 1;
  return pk->status;
}

