/* isolators/analysis/iso_map_folds.c -- fold (jump-region) maps: the limit points of
 * an FRF continued in a second parameter with the extended system of
 * cont_fold (SPEC §2); cusps where two folds meet.
 *
 * Part of isocont.  Licence: GPL (as GSL).  See iso_map.h. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_map.h"
#include "iso_cells.h"

/* A fold of the start FRF lies on a traced curve when the curve crosses
 * q = qstart within this relative distance in Omega and A1. */
#define FOLD_SAME_TOL 1e-5
/* Cusps closer than this (relative) are the same cusp. */
#define CUSP_SAME_TOL 1e-6
/* Restart the extended system when |v| (start: 1) exceeds this, unless
 * the curve is turning in q there (|dq/ds| below FOLD_T_RESTART). */
#define FOLD_V_RESTART 3.0
#define FOLD_T_RESTART 1e-3
/* Cusp check: points on either side, and the relative turn-back in q. */
#define CUSP_NEIGH 3
#define CUSP_TURN_TOL 1e-7

iso_map_folds_params
iso_map_folds_params_default (void)
{
  iso_map_folds_params p;
  memset (&p, 0, sizeof p);
  p.map = iso_map_params_default ();
  p.map.omega_start = 0.5;
  p.map.omega_end = 3.0;
  p.map.nh = 1;
  p.ds = 0.01;
  p.ds_max = 0.05;
  p.max_points = 2000;
  p.omega_max = 20.0;
  return p;
}

void
iso_map_folds_free (iso_map_folds_result *r)
{
  size_t i;
  if (r == NULL)
    return;
  for (i = 0; i < r->ncurves; i++)
    free (r->curves[i].points);
  free (r->curves);
  free (r->cusps);
  free (r);
}

static int
push_point (iso_map_fold_point **a, size_t *n, size_t *cap,
            const iso_map_fold_point *pt)
{
  if (*n == *cap)
    {
      size_t nc = *cap ? 2 * *cap : 64;
      iso_map_fold_point *b = realloc (*a, nc * sizeof *b);
      if (b == NULL)
        return -1;
      *a = b;
      *cap = nc;
    }
  (*a)[(*n)++] = *pt;
  return 0;
}

/* Does curve c pass through (q, Omega, A1) other than at its index 'skip'? */
static int
curve_passes (const iso_map_fold_curve *c, double q, double om, double a1)
{
  size_t i;
  for (i = 0; i + 1 < c->npoints; i++)
    {
      const iso_map_fold_point *p0 = &c->points[i], *p1 = &c->points[i + 1];
      double d0 = p0->param - q, d1 = p1->param - q, f, o, a;
      if (d0 * d1 > 0 || (d0 == 0 && d1 == 0))
        continue;
      f = (d0 == d1) ? 0.0 : d0 / (d0 - d1);
      o = p0->Omega + f * (p1->Omega - p0->Omega);
      a = p0->A1 + f * (p1->A1 - p0->A1);
      if (fabs (o - om) <= FOLD_SAME_TOL * (1.0 + fabs (om)) * 100
          && fabs (a - a1) <= FOLD_SAME_TOL * (1.0 + fabs (a1)) * 100)
        return 1;
    }
  return 0;
}

typedef struct
{
  const iso_model *m;
  const hb_plan *hp;
  size_t n, np, iq;
  double *pp;
  size_t done, total; /* fold-curve points so far, budget (progress) */
} fold_out;

/* Output point of extended state z at continuation value q. */
static int
fold_point (fold_out *fo, const double z[], const double p[], double q,
            iso_map_fold_point *pt)
{
  iso_output o;
  int st;
  memcpy (fo->pp, p, fo->np * sizeof *p);
  fo->pp[0] = z[2 * fo->n];
  fo->pp[fo->iq] = q;
  st = iso_model_output (fo->m, fo->hp, z, fo->pp, &o);
  pt->param = q;
  pt->Omega = z[2 * fo->n];
  pt->A1 = (st == CONT_OK) ? o.A1 : NAN;
  pt->cusp = 0;
  return st;
}

/* Continues one fold from (X, p) in both directions into curve c; cusps
 * are appended to r.  Returns CONT_OK or the first failure. */
static int
trace_fold (const iso_map_folds_params *P, cont_model *base, fold_out *fo,
            const double X[], const double p[], double q0, double q1,
            iso_map_fold_curve *c, iso_map_folds_result *r, size_t *cuspcap,
            char *msg, size_t msglen)
{
  cont_fold *fd;
  cont_model mf;
  cont_params cp = P->map.frf.cont;
  cont_stepper *s = NULL;
  double *z = NULL, *z0 = NULL, *pc = NULL, *xc = NULL;
  iso_map_fold_point *half[2] = { NULL, NULL }, start;
  size_t nh[2] = { 0, 0 }, caps[2] = { 0, 0 }, N = 2 * fo->n + 1, cap = 0, k;
  int st, ret = CONT_OK, d, stop = 0;

  fd = cont_fold_alloc (base, 0, &st);
  if (fd == NULL)
    {
      snprintf (msg, msglen, "extended system: %s", cont_strerror (st));
      return st;
    }
  z = malloc (N * sizeof *z);
  z0 = malloc (N * sizeof *z0);
  pc = malloc (fo->np * sizeof *pc);
  xc = malloc (fo->n * sizeof *xc);
  if (z == NULL || z0 == NULL || pc == NULL || xc == NULL)
    {
      free (xc);
      free (z);
      free (z0);
      free (pc);
      cont_fold_free (fd);
      return CONT_ENOMEM;
    }
  st = cont_fold_start (fd, X, p, z);
  if (st == CONT_OK)
    st = cont_fold_model (fd, &mf);
  if (st != CONT_OK)
    {
      snprintf (msg, msglen, "fold start at Omega = %g: %s", p[0],
                cont_strerror (st));
      ret = st;
      goto done;
    }
  fold_point (fo, z, p, p[fo->iq], &start);
  cp.ip = fo->iq;
  cp.lambda_min = q0;
  cp.lambda_max = q1;
  cp.ds = P->ds;
  cp.ds_max = P->ds_max;
  if (cp.ds > cp.ds_max)
    cp.ds = cp.ds_max;
  cp.max_points = P->max_points;
  cp.detect = CONT_DETECT_FOLD;
  cp.stability = 0;
  mf.stability = NULL;
  mf.user = NULL;
  s = cont_stepper_alloc (&mf, &cp, &st);
  if (s == NULL)
    {
      snprintf (msg, msglen, "fold stepper: %s", cont_strerror (st));
      ret = st;
      goto done;
    }
  memcpy (z0, z, N * sizeof *z);
  for (d = 0; d < 2 && !stop; d++)
    {
      size_t total = 0;
      memcpy (pc, p, fo->np * sizeof *p);
      memcpy (xc, z0, fo->n * sizeof *xc);
      st = cont_fold_start (fd, xc, pc, z);
      if (st == CONT_OK)
        st = cont_stepper_init (s, z, pc, d == 0 ? -1 : +1);
      if (st != CONT_OK)
        {
          if (ret == CONT_OK)
            {
              ret = st;
              snprintf (msg, msglen, "fold curve start: %s (%s)",
                        cont_strerror (st), cont_stepper_errmsg (s));
            }
          continue;
        }
      for (;;)
        {
          iso_map_fold_point pt;
          const double *zz;
          st = cont_step (s);
          if (st == CONT_DONE)
            break;
          if (st < 0)
            {
              if (ret == CONT_OK)
                {
                  ret = st;
                  snprintf (msg, msglen, "fold curve stopped at %s = %g: %s "
                            "(%s)", r->param, cont_stepper_lambda (s),
                            cont_strerror (st), cont_stepper_errmsg (s));
                }
              break;
            }
          if (st != CONT_POINT && st != CONT_EVENT)
            continue;
          zz = cont_stepper_x (s);
          fold_point (fo, zz, p, cont_stepper_lambda (s), &pt);
          if (st == CONT_EVENT && cont_stepper_event (s) == CONT_EV_FOLD)
            pt.cusp = 1; /* candidate, checked below */
          if (push_point (&half[d], &nh[d], &caps[d], &pt))
            {
              ret = CONT_ENOMEM;
              break;
            }
          if (P->progress
              && P->progress (++fo->done, fo->total, P->progress_data) != 0)
            {
              ret = CONT_ESTOPPED;
              snprintf (msg, msglen, "stopped by the progress callback at "
                        "%s = %g", r->param, pt.param);
              stop = 1;
              break;
            }
          if (!(pt.Omega > 0) || pt.Omega > P->omega_max
              || ++total >= P->max_points)
            break; /* the fold left the frequency axis / escaped */
          /* The normalisation c . v = 1 uses the null vector of the start:
           * where the null vector turns away from c (past a cusp) |v|
           * grows and the arclength goes into v.  Restart the extended
           * system at the current point with a fresh c, in the current
           * direction of q. */
          {
            const double *tg = cont_stepper_tangent (s);
            double nv = 0.0;
            for (k = 0; k < fo->n; k++)
              nv += zz[fo->n + k] * zz[fo->n + k];
            if (sqrt (nv) > FOLD_V_RESTART && fabs (tg[N]) > FOLD_T_RESTART)
              {
                int dir = tg[N] > 0 ? +1 : -1;
                memcpy (xc, zz, fo->n * sizeof *xc);
                memcpy (pc, p, fo->np * sizeof *p);
                pc[0] = zz[2 * fo->n];
                pc[fo->iq] = cont_stepper_lambda (s);
                st = cont_fold_start (fd, xc, pc, z);
                if (st == CONT_OK)
                  st = cont_stepper_init (s, z, pc, dir);
                if (st != CONT_OK)
                  {
                    if (ret == CONT_OK)
                      {
                        ret = st;
                        snprintf (msg, msglen, "fold curve restart at %s = "
                                  "%g: %s", r->param, pc[fo->iq],
                                  cont_strerror (st));
                      }
                    break;
                  }
              }
          }
        }
    }
  /* assemble: reversed backward half, start, forward half */
  c->npoints = 0;
  c->points = NULL;
  for (k = nh[0]; k-- > 0;)
    if (push_point (&c->points, &c->npoints, &cap, &half[0][k]))
      ret = CONT_ENOMEM;
  if (push_point (&c->points, &c->npoints, &cap, &start))
    ret = CONT_ENOMEM;
  for (k = 0; k < nh[1]; k++)
    if (push_point (&c->points, &c->npoints, &cap, &half[1][k]))
      ret = CONT_ENOMEM;
  c->status = ret;
  /* A cusp is a turning point of q: the curve must come back on the same
   * side, by more than round-off, a few points either way.  (Where a fold
   * escapes to Omega -> infinity at an asymptote q*, q is stationary to
   * round-off and its wiggles would otherwise count as folds in q.) */
  for (k = 0; k < c->npoints; k++)
    if (c->points[k].cusp)
      {
        size_t a = k >= CUSP_NEIGH ? k - CUSP_NEIGH : 0;
        size_t b = k + CUSP_NEIGH < c->npoints ? k + CUSP_NEIGH
                                               : c->npoints - 1;
        double q = c->points[k].param, da, db, tol;
        size_t j;
        int dup = 0;
        tol = CUSP_TURN_TOL * (1.0 + fabs (q));
        da = c->points[a].param - q;
        db = c->points[b].param - q;
        if (!(a < k && k < b && da * db > 0 && fabs (da) > tol
              && fabs (db) > tol))
          {
            c->points[k].cusp = 0;
            continue;
          }
        for (j = 0; j < r->ncusps; j++)
          if (fabs (r->cusps[j].param - q) <= CUSP_SAME_TOL * (1.0 + fabs (q))
              && fabs (r->cusps[j].Omega - c->points[k].Omega)
                     <= CUSP_SAME_TOL * 10 * (1.0 + fabs (c->points[k].Omega)))
            dup = 1;
        if (!dup && push_point (&r->cusps, &r->ncusps, cuspcap, &c->points[k]))
          ret = CONT_ENOMEM;
      }
done:
  free (half[0]);
  free (half[1]);
  cont_stepper_free (s);
  cont_fold_free (fd);
  free (z);
  free (z0);
  free (pc);
  free (xc);
  return ret;
}

/* The start FRF reports to the map's progress callback as (0, 0). */
static int
frf_progress (size_t npoints, double omega, double A1, void *data)
{
  const iso_map_folds_params *P = data;
  (void) npoints;
  (void) omega;
  (void) A1;
  return P->progress (0, 0, P->progress_data);
}

int
iso_map_folds (const iso_model *m, const char *param, double q0, double q1,
               double qstart, const iso_map_folds_params *par,
               iso_map_folds_result **res)
{
  iso_map_folds_params P = par ? *par : iso_map_folds_params_default ();
  iso_map_folds_result *r;
  iso_frf_params fp;
  iso_frf *f = NULL;
  iso_frf_result *fr = NULL;
  cont_model base;
  fold_out fo;
  double *p = NULL, t0 = iso_map_now ();
  size_t iq, k, curvecap = 0, cuspcap = 0;
  int st;

  if (res)
    *res = NULL;
  if (m == NULL || param == NULL || res == NULL || !isfinite (q0)
      || !isfinite (q1) || !(q0 < q1) || iso_model_system (m) == NULL)
    return CONT_EINVAL;
  r = calloc (1, sizeof *r);
  if (r == NULL)
    return CONT_ENOMEM;
  *res = r;
  snprintf (r->param, sizeof r->param, "%s", param);
  iq = iso_model_pindex (m, param);
  if (iq == (size_t) -1 || iq == 0)
    {
      snprintf (r->message, sizeof r->message,
                "'%s' is not a dimensionless group of the model", param);
      return r->status = ISO_EUNKNOWN;
    }
  r->iparam = iq;
  r->q0 = q0;
  r->q1 = q1;
  if (!isfinite (qstart))
    qstart = fmin (q1, fmax (q0, iso_model_p (m)[iq]));
  if (qstart < q0 || qstart > q1)
    {
      snprintf (r->message, sizeof r->message,
                "start %s = %g is outside [%g, %g]", param, qstart, q0, q1);
      return r->status = CONT_EINVAL;
    }
  r->qstart = qstart;
  fp = P.map.frf;
  fp.nh = P.map.nh;
  fp.omega_start = P.map.omega_start;
  fp.omega_end = P.map.omega_end;
  fp.stability = ISO_FRF_STAB_NONE;
  fp.peaks = 0;
  fp.store_coeffs = 1;
  f = iso_frf_alloc (m, &fp, &st);
  if (f == NULL)
    {
      snprintf (r->message, sizeof r->message, "FRF setup: %s",
                cont_strerror (st));
      return r->status = st;
    }
  p = malloc (iso_model_np (m) * sizeof *p);
  fo.pp = malloc (iso_model_np (m) * sizeof *fo.pp);
  if (p == NULL || fo.pp == NULL)
    {
      st = CONT_ENOMEM;
      goto out;
    }
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[iq] = qstart;
  st = iso_frf_trace (f, p, NULL, P.progress ? frf_progress : NULL, &P, &fr);
  if (fr == NULL)
    goto out;
  if (st == CONT_ESTOPPED)
    {
      snprintf (r->message, sizeof r->message, "FRF at %s = %g: stopped by "
                "the progress callback", param, qstart);
      goto out;
    }
  if (st != CONT_OK && fr->nfolds == 0)
    {
      snprintf (r->message, sizeof r->message, "FRF at %s = %g: %.200s", param,
                qstart, fr->message);
      goto out;
    }
  st = CONT_OK;
  r->nfolds_start = fr->nfolds;
  st = hb_model_cont (iso_frf_hb_model (f), &base);
  if (st != CONT_OK)
    goto out;
  fo.m = m;
  fo.hp = iso_frf_plan (f);
  fo.n = iso_frf_n (f);
  fo.np = iso_model_np (m);
  fo.iq = iq;
  fo.done = 0;
  fo.total = 2 * P.max_points * fr->nfolds;
  for (k = 0; k < fr->nfolds; k++)
    {
      size_t i = fr->folds[k].index, j;
      int covered = 0, s2;
      char msg[256] = "";
      for (j = 0; j < r->ncurves; j++)
        if (curve_passes (&r->curves[j], qstart, fr->omega[i], fr->A1[i]))
          covered = 1;
      if (covered)
        continue;
      if (r->ncurves == curvecap)
        {
          size_t nc = curvecap ? 2 * curvecap : 4;
          iso_map_fold_curve *c = realloc (r->curves, nc * sizeof *c);
          if (c == NULL)
            {
              st = CONT_ENOMEM;
              goto out;
            }
          r->curves = c;
          curvecap = nc;
        }
      p[0] = fr->omega[i];
      s2 = trace_fold (&P, &base, &fo, fr->X + i * fr->ncoef, p, q0, q1,
                       &r->curves[r->ncurves], r, &cuspcap, msg, sizeof msg);
      if (s2 == CONT_ENOMEM)
        {
          st = s2;
          goto out;
        }
      r->ncurves++;
      if (s2 != CONT_OK && st == CONT_OK)
        {
          st = s2;
          snprintf (r->message, sizeof r->message, "fold %zu: %.200s", k, msg);
        }
      if (s2 == CONT_ESTOPPED)
        break;
    }
out:
  if (st != CONT_OK && r->message[0] == '\0')
    snprintf (r->message, sizeof r->message, "%s", cont_strerror (st));
  r->status = st;
  r->time_s = iso_map_now () - t0;
  iso_frf_result_free (fr);
  iso_frf_free (f);
  free (p);
  free (fo.pp);
  return st;
}

const char *
iso_map_folds_message (const iso_map_folds_result *r)
{
  return r ? r->message : "no fold map";
}
