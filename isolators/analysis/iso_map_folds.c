/* isolators/analysis/iso_map_folds.c -- fold (jump-region) maps: the limit points of
 * an FRF continued in a second parameter with the extended system of
 * cont_fold (doc/methods.md); cusps where two folds meet.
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
/* The search for folds: values of the first scan (ends included) and
 * the number of scan levels (9, then their 8 midpoints: 17 values). */
#define FOLDS_SCAN_COARSE 9
#define FOLDS_SCAN_LEVELS 2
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
  free (r->scan_param);
  free (r->scan_nfolds);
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

/* The extended system and stepper of one fold curve, with its scratch:
 * z (N = 2 n + 1 values: X, v, Omega), z0 the start, pc and xc the
 * parameters and state of a (re)start. */
typedef struct
{
  cont_fold *fd;
  cont_stepper *s;
  double *z, *z0, *pc, *xc;
  size_t N;
} fold_curve_ws;

static void
fold_ws_close (fold_curve_ws *w)
{
  cont_stepper_free (w->s);
  cont_fold_free (w->fd);
  free (w->z);
  free (w->z0);
  free (w->pc);
  free (w->xc);
}

/* Opens the extended system at the fold (X, p), its first point *start,
 * and a stepper in q = p[iq] over [q0, q1].  Returns CONT_OK or the
 * failure (message in msg); close w in every case. */
static int
fold_ws_open (fold_curve_ws *w, const iso_map_folds_params *P,
              cont_model *base, fold_out *fo, const double X[],
              const double p[], double q0, double q1,
              iso_map_fold_point *start, char *msg, size_t msglen)
{
  cont_model mf;
  cont_params cp = P->map.frf.cont;
  int st;
  memset (w, 0, sizeof *w);
  w->N = 2 * fo->n + 1;
  w->fd = cont_fold_alloc (base, 0, &st);
  if (w->fd == NULL)
    {
      snprintf (msg, msglen, "extended system: %s", iso_strerror (st));
      return st;
    }
  w->z = malloc (w->N * sizeof *w->z);
  w->z0 = malloc (w->N * sizeof *w->z0);
  w->pc = malloc (fo->np * sizeof *w->pc);
  w->xc = malloc (fo->n * sizeof *w->xc);
  if (w->z == NULL || w->z0 == NULL || w->pc == NULL || w->xc == NULL)
    return CONT_ENOMEM;
  st = cont_fold_start (w->fd, X, p, w->z);
  if (st == CONT_OK)
    st = cont_fold_model (w->fd, &mf);
  if (st != CONT_OK)
    {
      snprintf (msg, msglen, "fold start at Omega = %g: %s", p[0],
                iso_strerror (st));
      return st;
    }
  fold_point (fo, w->z, p, p[fo->iq], start);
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
  w->s = cont_stepper_alloc (&mf, &cp, &st);
  if (w->s == NULL)
    {
      snprintf (msg, msglen, "fold stepper: %s", iso_strerror (st));
      return st;
    }
  memcpy (w->z0, w->z, w->N * sizeof *w->z);
  return CONT_OK;
}

/* The normalisation c . v = 1 uses the null vector of the start: where
 * the null vector turns away from c (past a cusp) |v| grows and the
 * arclength goes into v.  Restarts the extended system at the current
 * point zz with a fresh c, in the current direction of q, when |v| has
 * grown so.  Returns CONT_OK or the failure of the restart. */
static int
fold_restart (fold_curve_ws *w, const fold_out *fo, const double p[],
              const double zz[])
{
  const double *tg = cont_stepper_tangent (w->s);
  double nv = 0.0;
  size_t k;
  int st, dir;
  for (k = 0; k < fo->n; k++)
    nv += zz[fo->n + k] * zz[fo->n + k];
  if (!(sqrt (nv) > FOLD_V_RESTART && fabs (tg[w->N]) > FOLD_T_RESTART))
    return CONT_OK;
  dir = tg[w->N] > 0 ? +1 : -1;
  memcpy (w->xc, zz, fo->n * sizeof *w->xc);
  memcpy (w->pc, p, fo->np * sizeof *p);
  w->pc[0] = zz[2 * fo->n];
  w->pc[fo->iq] = cont_stepper_lambda (w->s);
  st = cont_fold_start (w->fd, w->xc, w->pc, w->z);
  if (st == CONT_OK)
    st = cont_stepper_init (w->s, w->z, w->pc, dir);
  return st;
}

/* One half of a fold curve: from the start in direction d (0: q
 * decreasing, 1: increasing) into half / nh / cap, until the range or the
 * budget ends, the fold leaves the frequency axis, or a failure.  The
 * first failure goes into *ret and msg; *stop = 1 when the progress
 * callback stopped the map. */
static void
fold_half (fold_curve_ws *w, const iso_map_folds_params *P, fold_out *fo,
           const double p[], int d, const iso_map_folds_result *r,
           iso_map_fold_point **half, size_t *nh, size_t *cap, int *ret,
           int *stop, char *msg, size_t msglen)
{
  size_t total = 0;
  int st;
  memcpy (w->pc, p, fo->np * sizeof *p);
  memcpy (w->xc, w->z0, fo->n * sizeof *w->xc);
  st = cont_fold_start (w->fd, w->xc, w->pc, w->z);
  if (st == CONT_OK)
    st = cont_stepper_init (w->s, w->z, w->pc, d == 0 ? -1 : +1);
  if (st != CONT_OK)
    {
      if (*ret == CONT_OK)
        {
          *ret = st;
          snprintf (msg, msglen, "fold curve start: %s (%s)",
                    iso_strerror (st), cont_stepper_errmsg (w->s));
        }
      return;
    }
  for (;;)
    {
      iso_map_fold_point pt;
      const double *zz;
      st = cont_step (w->s);
      if (st == CONT_DONE)
        return;
      if (st < 0)
        {
          if (*ret == CONT_OK)
            {
              *ret = st;
              snprintf (msg, msglen, "fold curve stopped at %s = %g: %s "
                        "(%s)", r->param, cont_stepper_lambda (w->s),
                        iso_strerror (st), cont_stepper_errmsg (w->s));
            }
          return;
        }
      if (st != CONT_POINT && st != CONT_EVENT)
        continue;
      zz = cont_stepper_x (w->s);
      fold_point (fo, zz, p, cont_stepper_lambda (w->s), &pt);
      if (st == CONT_EVENT && cont_stepper_event (w->s) == CONT_EV_FOLD)
        pt.cusp = 1; /* candidate, checked by fold_cusps */
      if (push_point (half, nh, cap, &pt))
        {
          *ret = CONT_ENOMEM;
          return;
        }
      if (P->progress
          && P->progress (++fo->done, fo->total, P->progress_data) != 0)
        {
          *ret = CONT_ESTOPPED;
          snprintf (msg, msglen, "stopped by the progress callback at "
                    "%s = %g", r->param, pt.param);
          *stop = 1;
          return;
        }
      if (!(pt.Omega > 0) || pt.Omega > P->omega_max
          || ++total >= P->max_points)
        return; /* the fold left the frequency axis / escaped */
      st = fold_restart (w, fo, p, zz);
      if (st != CONT_OK)
        {
          if (*ret == CONT_OK)
            {
              *ret = st;
              snprintf (msg, msglen, "fold curve restart at %s = %g: %s",
                        r->param, w->pc[fo->iq], iso_strerror (st));
            }
          return;
        }
    }
}

/* Curve c from the reversed backward half, the start and the forward
 * half.  Returns CONT_OK or CONT_ENOMEM. */
static int
fold_assemble (iso_map_fold_curve *c, iso_map_fold_point *const half[2],
               const size_t nh[2], const iso_map_fold_point *start)
{
  size_t k, cap = 0;
  int ret = CONT_OK;
  c->npoints = 0;
  c->points = NULL;
  for (k = nh[0]; k-- > 0;)
    if (push_point (&c->points, &c->npoints, &cap, &half[0][k]))
      ret = CONT_ENOMEM;
  if (push_point (&c->points, &c->npoints, &cap, start))
    ret = CONT_ENOMEM;
  for (k = 0; k < nh[1]; k++)
    if (push_point (&c->points, &c->npoints, &cap, &half[1][k]))
      ret = CONT_ENOMEM;
  return ret;
}

/* A cusp is a turning point of q: the curve must come back on the same
 * side, by more than round-off, a few points either way.  (Where a fold
 * escapes to Omega -> infinity at an asymptote q*, q is stationary to
 * round-off and its wiggles would otherwise count as folds in q.)  The
 * candidates of c that pass are appended to r's cusps unless already
 * there.  Returns CONT_OK or CONT_ENOMEM. */
static int
fold_cusps (iso_map_fold_curve *c, iso_map_folds_result *r, size_t *cuspcap)
{
  size_t k, j;
  int ret = CONT_OK;
  for (k = 0; k < c->npoints; k++)
    if (c->points[k].cusp)
      {
        size_t a = k >= CUSP_NEIGH ? k - CUSP_NEIGH : 0;
        size_t b = k + CUSP_NEIGH < c->npoints ? k + CUSP_NEIGH
                                               : c->npoints - 1;
        double q = c->points[k].param, da, db, tol;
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
  return ret;
}

/* Continues one fold from (X, p) in both directions into curve c; cusps
 * are appended to r.  Returns CONT_OK or the first failure. */
static int
trace_fold (const iso_map_folds_params *P, cont_model *base, fold_out *fo,
            const double X[], const double p[], double q0, double q1,
            iso_map_fold_curve *c, iso_map_folds_result *r, size_t *cuspcap,
            char *msg, size_t msglen)
{
  fold_curve_ws w;
  iso_map_fold_point *half[2] = { NULL, NULL }, start;
  size_t nh[2] = { 0, 0 }, caps[2] = { 0, 0 };
  int ret, d, stop = 0;

  c->npoints = 0;
  c->points = NULL;
  ret = fold_ws_open (&w, P, base, fo, X, p, q0, q1, &start, msg, msglen);
  if (ret != CONT_OK)
    {
      fold_ws_close (&w);
      return c->status = ret;
    }
  for (d = 0; d < 2 && !stop; d++)
    fold_half (&w, P, fo, p, d, r, &half[d], &nh[d], &caps[d], &ret, &stop,
               msg, msglen);
  if (fold_assemble (c, half, nh, &start) != CONT_OK)
    ret = CONT_ENOMEM;
  c->status = ret;
  if (fold_cusps (c, r, cuspcap) != CONT_OK)
    ret = CONT_ENOMEM;
  free (half[0]);
  free (half[1]);
  fold_ws_close (&w);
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

/* Checks the parameter q = param of m and the start value (NaN: the
 * model's if inside (q0, q1), else the middle of the range) into r.  Returns CONT_OK, or the error
 * with a message in r. */
static int
folds_setup (iso_map_folds_result *r, const iso_model *m, const char *param,
             double q0, double q1, double qstart)
{
  size_t iq = iso_model_pindex (m, param);
  snprintf (r->param, sizeof r->param, "%s", param);
  if (iq == (size_t) -1 || iq == 0)
    {
      snprintf (r->message, sizeof r->message,
                "'%s' is not a dimensionless group of the model", param);
      return ISO_EUNKNOWN;
    }
  r->iparam = iq;
  r->q0 = q0;
  r->q1 = q1;
  r->qtrace = NAN;
  if (!isfinite (qstart))
    {
      /* the model's value if inside, else the middle (not an end) */
      qstart = iso_model_p (m)[iq];
      if (!(qstart > q0 && qstart < q1))
        qstart = 0.5 * (q0 + q1);
    }
  if (qstart < q0 || qstart > q1)
    {
      snprintf (r->message, sizeof r->message,
                "start %s = %g is outside [%g, %g]", param, qstart, q0, q1);
      return CONT_EINVAL;
    }
  r->qstart = qstart;
  return CONT_OK;
}

/* The harmonic set the model needs anywhere on the range: all
 * harmonics if it needs them at q0, qstart or q1 (a fold map in a load
 * deviation crosses from the symmetric to the asymmetric response). */
static unsigned
folds_flags (const iso_map_folds_result *r, const iso_model *m)
{
  const iso_model_type *T = iso_model_type_of (m);
  size_t np = iso_model_np (m), k;
  unsigned flags = iso_model_flags (m);
  double *p = malloc (np * sizeof *p);
  const double qs[3] = { r->q0, r->qstart, r->q1 };
  if (p == NULL)
    return flags;
  for (k = 0; k < 3 && flags != HB_ALL; k++)
    {
      memcpy (p, iso_model_p (m), np * sizeof *p);
      p[r->iparam] = qs[k];
      if (iso_model_type_flags (T, p + 1, iso_model_options (m), NULL, 0)
          == HB_ALL)
        flags = HB_ALL;
    }
  free (p);
  return flags;
}

/* The FRF machinery of the start trace (coefficients kept, no stability
 * or peaks, the harmonic set of folds_flags unless the caller chose one).
 * NULL with a message in r. */
static iso_frf *
folds_frf (iso_map_folds_result *r, const iso_model *m,
           const iso_map_folds_params *P, int *st)
{
  iso_frf_params fp = P->map.frf;
  iso_frf *f;
  fp.nh = P->map.nh;
  fp.omega_start = P->map.omega_start;
  fp.omega_end = P->map.omega_end;
  fp.stability = ISO_FRF_STAB_NONE;
  fp.peaks = 0;
  fp.store_coeffs = 1;
  if (fp.flags < 0)
    fp.flags = (int) folds_flags (r, m);
  f = iso_frf_alloc (m, &fp, st);
  if (f == NULL)
    snprintf (r->message, sizeof r->message, "FRF setup: %s",
              iso_strerror (*st));
  return f;
}

/* Continues every fold of the FRF fr that no traced curve passes
 * through.  p is its parameter vector (p[iq] the q of fr; p[0]
 * overwritten).  Returns
 * CONT_OK or the first failure (message in r). */
static int
folds_trace_all (iso_map_folds_result *r, const iso_map_folds_params *P,
                 cont_model *base, fold_out *fo, const iso_frf_result *fr,
                 double p[])
{
  double qf = p[r->iparam]; /* q of the FRF fr */
  size_t k, curvecap = 0, cuspcap = 0;
  int st = CONT_OK;
  for (k = 0; k < fr->nfolds; k++)
    {
      size_t i = fr->folds[k].index, j;
      int covered = 0, s2;
      char msg[256] = "";
      for (j = 0; j < r->ncurves; j++)
        if (curve_passes (&r->curves[j], qf, fr->omega[i], fr->A1[i]))
          covered = 1;
      if (covered)
        continue;
      if (r->ncurves == curvecap)
        {
          size_t nc = curvecap ? 2 * curvecap : 4;
          iso_map_fold_curve *c = realloc (r->curves, nc * sizeof *c);
          if (c == NULL)
            return CONT_ENOMEM;
          r->curves = c;
          curvecap = nc;
        }
      p[0] = fr->omega[i];
      s2 = trace_fold (P, base, fo, fr->X + i * fr->ncoef, p, r->q0, r->q1,
                       &r->curves[r->ncurves], r, &cuspcap, msg, sizeof msg);
      if (s2 == CONT_ENOMEM)
        return s2;
      r->ncurves++;
      if (s2 != CONT_OK && st == CONT_OK)
        {
          st = s2;
          snprintf (r->message, sizeof r->message, "fold %zu: %.200s", k, msg);
        }
      if (s2 == CONT_ESTOPPED)
        break;
    }
  return st;
}

/* ---- the search for folds (doc/methods.md, "Fold maps: the search for
 * folds") ------------------------------------------------------------------ */

/* Appends (q, nf) to the scan of r.  Returns 0 or -1 (no memory). */
static int
scan_push (iso_map_folds_result *r, size_t *cap, double q, int nf)
{
  if (r->nscan == *cap)
    {
      size_t nc = *cap ? 2 * *cap : 2 * FOLDS_SCAN_COARSE;
      double *a = realloc (r->scan_param, nc * sizeof *a);
      int *b;
      if (a == NULL)
        return -1;
      r->scan_param = a;
      b = realloc (r->scan_nfolds, nc * sizeof *b);
      if (b == NULL)
        return -1;
      r->scan_nfolds = b;
      *cap = nc;
    }
  r->scan_param[r->nscan] = q;
  r->scan_nfolds[r->nscan] = nf;
  r->nscan++;
  return 0;
}

/* Sorts the scan of r by q (insertion sort: a few dozen values). */
static void
scan_sort (iso_map_folds_result *r)
{
  size_t i, j;
  for (i = 1; i < r->nscan; i++)
    {
      double q = r->scan_param[i];
      int nf = r->scan_nfolds[i];
      for (j = i; j > 0 && r->scan_param[j - 1] > q; j--)
        {
          r->scan_param[j] = r->scan_param[j - 1];
          r->scan_nfolds[j] = r->scan_nfolds[j - 1];
        }
      r->scan_param[j] = q;
      r->scan_nfolds[j] = nf;
    }
}

/* The k-th value of scan level 'level' (0: the 9 values with the ends,
 * L >= 1: the midpoints between the values of levels < L), and the
 * number of values of that level. */
static double
scan_value (const iso_map_folds_result *r, size_t level, size_t k)
{
  double h = (r->q1 - r->q0) / (double) (FOLDS_SCAN_COARSE - 1);
  if (level == 0)
    return k + 1 == FOLDS_SCAN_COARSE ? r->q1 : r->q0 + (double) k * h;
  h /= (double) ((size_t) 1 << (level - 1));
  return r->q0 + ((double) k + 0.5) * h;
}

static size_t
scan_count (size_t level)
{
  return level == 0 ? FOLDS_SCAN_COARSE
                    : (FOLDS_SCAN_COARSE - 1) << (level - 1);
}

/* The note of a search: what it found, or why the map is empty. */
static void
scan_note (iso_map_folds_result *r, const iso_map_folds_params *P)
{
  if (isfinite (r->qtrace))
    snprintf (r->note, sizeof r->note,
              "no fold at %s = %g; searched the range (%zu FRFs): the FRF at "
              "%s = %.8g has %zu fold(s), continued from there", r->param,
              r->qstart, r->nscan, r->param, r->qtrace, r->nfolds_trace);
  else
    snprintf (r->note, sizeof r->note,
              "no fold at any of the %zu values of %s scanned in [%g, %g] "
              "(FRFs over Omega %g..%g, H = %zu): no jump region found",
              r->nscan, r->param, r->q0, r->q1, P->map.omega_start,
              P->map.omega_end, P->map.nh);
}

/* The FRF fold count at scanned values of q (p[iq] changed), level by
 * level until a level has a value with folds.  On return *best is the
 * FRF with folds at the value nearest qstart (r->qtrace, r->nfolds_trace;
 * the caller frees it) or NULL when no value has a fold; the scan and the
 * note are in r.  Returns CONT_OK, CONT_ESTOPPED (progress callback) or
 * CONT_ENOMEM. */
static int
folds_search (iso_map_folds_result *r, iso_frf *f,
              const iso_map_folds_params *P, double p[],
              iso_frf_result **best)
{
  size_t level, k, cap = 0;
  int st = CONT_OK;
  *best = NULL;
  if (scan_push (r, &cap, r->qstart, 0) != 0)
    return CONT_ENOMEM;
  for (level = 0; level < FOLDS_SCAN_LEVELS && *best == NULL; level++)
    for (k = 0; k < scan_count (level); k++)
      {
        iso_frf_result *fr = NULL;
        double q = scan_value (r, level, k);
        int nf;
        if (fabs (q - r->qstart) <= 1e-12 * (fabs (q) + fabs (r->qstart)))
          continue; /* the start itself */
        p[r->iparam] = q;
        st = iso_frf_trace (f, p, NULL, P->progress ? frf_progress : NULL,
                            (void *) P, &fr);
        if (fr == NULL || st == CONT_ESTOPPED)
          {
            iso_frf_result_free (fr);
            if (st == CONT_ESTOPPED)
              snprintf (r->message, sizeof r->message, "FRF at %s = %g: "
                        "stopped by the progress callback", r->param, q);
            return st == CONT_ESTOPPED ? st : CONT_ENOMEM;
          }
        nf = (st != CONT_OK && fr->nfolds == 0) ? -1 : (int) fr->nfolds;
        if (scan_push (r, &cap, q, nf) != 0)
          {
            iso_frf_result_free (fr);
            return CONT_ENOMEM;
          }
        if (nf > 0
            && (*best == NULL
                || fabs (q - r->qstart) < fabs (r->qtrace - r->qstart)))
          {
            iso_frf_result_free (*best);
            *best = fr;
            r->qtrace = q;
            r->nfolds_trace = fr->nfolds;
          }
        else
          iso_frf_result_free (fr);
      }
  scan_sort (r);
  scan_note (r, P);
  return CONT_OK;
}

int
iso_map_folds (const iso_model *m, const char *param, double q0, double q1,
               double qstart, const iso_map_folds_params *par,
               iso_map_folds_result **res)
{
  iso_map_folds_params P = par ? *par : iso_map_folds_params_default ();
  iso_map_folds_result *r;
  iso_frf *f = NULL;
  iso_frf_result *fr = NULL;
  cont_model base;
  fold_out fo;
  double *p = NULL, t0 = iso_map_now ();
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
  if ((st = folds_setup (r, m, param, q0, q1, qstart)) != CONT_OK)
    return r->status = st;
  f = folds_frf (r, m, &P, &st);
  if (f == NULL)
    return r->status = st;
  p = malloc (iso_model_np (m) * sizeof *p);
  fo.pp = malloc (iso_model_np (m) * sizeof *fo.pp);
  if (p == NULL || fo.pp == NULL)
    {
      st = CONT_ENOMEM;
      goto out;
    }
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[r->iparam] = r->qstart;
  st = iso_frf_trace (f, p, NULL, P.progress ? frf_progress : NULL, &P, &fr);
  if (fr == NULL)
    goto out;
  if (st == CONT_ESTOPPED)
    {
      snprintf (r->message, sizeof r->message, "FRF at %s = %g: stopped by "
                "the progress callback", param, r->qstart);
      goto out;
    }
  if (st != CONT_OK && fr->nfolds == 0)
    {
      snprintf (r->message, sizeof r->message, "FRF at %s = %g: %.200s", param,
                r->qstart, fr->message);
      goto out;
    }
  r->nfolds_start = fr->nfolds;
  r->qtrace = r->qstart;
  r->nfolds_trace = fr->nfolds;
  if (fr->nfolds == 0)
    {
      /* search the range for a value of q where the FRF has folds */
      iso_frf_result *fs = NULL;
      r->qtrace = NAN;
      r->nfolds_trace = 0;
      st = folds_search (r, f, &P, p, &fs);
      if (st != CONT_OK || fs == NULL)
        goto out; /* CONT_OK: no fold anywhere, the note says so */
      iso_frf_result_free (fr);
      fr = fs;
      p[r->iparam] = r->qtrace;
    }
  st = hb_model_cont (iso_frf_hb_model (f), &base);
  if (st != CONT_OK)
    goto out;
  fo.m = m;
  fo.hp = iso_frf_plan (f);
  fo.n = iso_frf_n (f);
  fo.np = iso_model_np (m);
  fo.iq = r->iparam;
  fo.done = 0;
  fo.total = 2 * P.max_points * fr->nfolds;
  st = folds_trace_all (r, &P, &base, &fo, fr, p);
out:
  if (st != CONT_OK && r->message[0] == '\0')
    snprintf (r->message, sizeof r->message, "%s", iso_strerror (st));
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
