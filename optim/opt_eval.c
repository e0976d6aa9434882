/* optim/opt_eval.c -- evaluation of one design (see opt.h): per level the
 * resolved groups, the peak by a direct search or a trace, the point
 * solves and the onset, and the measures and parameters of the specs'
 * expressions over them; opt_problem_evaluate. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "opt_internal.h"

static void
lev_reset (opt_problem *op)
{
  size_t l, npf = op->pf.n ? op->pf.n : 1;
  for (l = 0; l < op->nlev; l++)
    {
      lev_state *s = &op->ls[l];
      iso_frf_result_free (s->res);
      s->res = NULL;
      s->done = 0;
      s->status = CONT_OK;
      s->direct = 0;
      s->peak = NAN;
      s->msg[0] = '\0';
      memset (s->pt_done, 0, npf * sizeof *s->pt_done);
    }
}

/* Index where the traced branch first reaches Omega w (the point nearer
 * w of the first bracketing pair); (size_t)-1 if never. */
static size_t
trace_crossing (const iso_frf_result *r, double w)
{
  size_t i;
  for (i = 0; i + 1 < r->npoints; i++)
    if ((r->omega[i] - w) * (r->omega[i + 1] - w) <= 0)
      return (fabs (r->omega[i] - w) <= fabs (r->omega[i + 1] - w)) ? i
                                                                    : i + 1;
  return (size_t) -1;
}

/* Computes level l for the design in ctx (lazily). */
static int
level_eval (opt_evalctx *ctx, size_t l)
{
  opt_problem *op = ctx->op;
  lev_state *s = &op->ls[l];
  unsigned need = op->need;
  int st, try_direct;
  arc_entry *src, *ent;
  if (s->done)
    return s->status;
  s->done = 1;
  st = opt_resolve_p (op, ctx->x, op->izhat != (size_t) -1 && l < op->nlist,
                  s->zhat, s->p, s->msg, sizeof s->msg);
  if (st != CONT_OK)
    return s->status = st;
  try_direct = !ctx->force_trace && op->par.eval_mode == OPT_EVAL_AUTO
               && !(need & OPT_NEED_TRACE);
  src = try_direct ? opt_arc_nearest (op, l, ctx->t, 1, 0) : NULL;
  if (src != NULL)
    {
      st = opt_direct_peak (op, ctx->f, s->p, src, &s->peak, &s->peak_w, s->xp);
      if (st == CONT_OK)
        {
          s->direct = 1;
          ctx->any_direct = 1;
          size_t isrc = (size_t) (src - op->arc[l].e);
          ent = opt_arc_new (op, l, ctx->t); /* may move the archive */
          if (ent == NULL)
            return s->status = CONT_ENOMEM;
          src = &op->arc[l].e[isrc];
          ent->peak_ok = 1;
          ent->peak_w = s->peak_w;
          memcpy (ent->xp, s->xp, op->n * sizeof *ent->xp);
          if (src->has_start)
            {
              memcpy (ent->xs, src->xs, op->n * sizeof *ent->xs);
              ent->has_start = 1;
            }
          return s->status = CONT_OK;
        }
    }
  /* trace */
  {
    arc_entry *ws = opt_arc_nearest (op, l, ctx->t, 0, 0);
    iso_frf_result *r = NULL;
    st = iso_frf_trace (ctx->f, s->p, ws ? ws->xs : NULL, NULL, NULL, &r);
    if (st != CONT_OK && ws != NULL && r != NULL && r->npoints == 0)
      {
        /* the warm start did not converge at the range start: cold start */
        iso_frf_result_free (r);
        r = NULL;
        st = iso_frf_trace (ctx->f, s->p, NULL, NULL, NULL, &r);
      }
    s->res = r;
    ctx->any_trace = 1;
    if (r == NULL)
      {
        snprintf (s->msg, sizeof s->msg, "trace failed: %s",
                  opt_strerror (st));
        return s->status = (st == CONT_OK) ? CONT_ENOMEM : st;
      }
    if (st != CONT_OK)
      {
        snprintf (s->msg, sizeof s->msg, "continuation failed: %s",
                  r->message[0] ? r->message : opt_strerror (st));
        return s->status = st;
      }
    if (!r->has_peak || r->npoints < 2)
      {
        snprintf (s->msg, sizeof s->msg, "no peak in the range");
        return s->status = OPT_EEVAL;
      }
    s->peak = r->peak.A1;
    s->peak_w = r->peak.omega;
    memcpy (s->xp, r->X + r->peak.index * op->n, op->n * sizeof *s->xp);
    ent = opt_arc_new (op, l, ctx->t);
    if (ent == NULL)
      return s->status = CONT_ENOMEM;
    memcpy (ent->xs, r->X, op->n * sizeof *ent->xs);
    ent->has_start = 1;
    ent->peak_ok = (r->nfolds == 0 && r->peak_exact && r->nmaxima == 1);
    ent->peak_w = s->peak_w;
    memcpy (ent->xp, s->xp, op->n * sizeof *ent->xp);
  }
  return s->status = CONT_OK;
}

/* Point solve at frequency pf[ipf] for level l. */
static int
point_eval (opt_evalctx *ctx, size_t l, size_t ipf)
{
  opt_problem *op = ctx->op;
  lev_state *s = &op->ls[l];
  double w = op->pf.w[ipf], *X = s->xpt + ipf * op->n;
  iso_output o;
  int st;
  arc_entry *src;
  if (s->pt_done[ipf])
    return s->pt_done[ipf] > 0 ? CONT_OK : OPT_EEVAL;
  st = level_eval (ctx, l);
  if (st != CONT_OK)
    return st;
  s->pt_done[ipf] = -1;
  if (s->res != NULL && trace_crossing (s->res, w) != (size_t) -1)
    memcpy (X, s->res->X + trace_crossing (s->res, w) * op->n,
            op->n * sizeof *X);
  else if ((src = opt_arc_nearest (op, l, ctx->t, 2, ipf)) != NULL)
    memcpy (X, src->xpt + ipf * op->n, op->n * sizeof *X);
  else if (s->res != NULL)
    memcpy (X, s->res->X, op->n * sizeof *X);
  else
    memset (X, 0, op->n * sizeof *X);
  memcpy (op->dp_pv, s->p, op->np * sizeof *op->dp_pv);
  op->dp_pv[0] = w;
  st = iso_frf_solve (ctx->f, op->dp_pv, X);
  if (st == CONT_OK)
    st = iso_frf_point (ctx->f, X, op->dp_pv, &o, NULL);
  if (st != CONT_OK)
    {
      snprintf (s->msg, sizeof s->msg, "no solution at Omega = %g: %s", w,
                opt_strerror (st));
      return st;
    }
  /* the model's phase is wrapped to (-180, 180]: unwrap it against the
   * traced branch where that crosses w */
  if (s->res != NULL && trace_crossing (s->res, w) != (size_t) -1
      && isfinite (o.phase_deg))
    {
      double ref = s->res->phase_deg[trace_crossing (s->res, w)];
      while (o.phase_deg - ref > 180.0)
        o.phase_deg -= 360.0;
      while (o.phase_deg - ref < -180.0)
        o.phase_deg += 360.0;
    }
  s->pt_phase[ipf] = o.phase_deg;
  s->pt_A1[ipf] = o.A1;
  s->pt_done[ipf] = 1;
  /* archive the solution at w with the latest entry of this level */
  if (op->arc[l].n > 0)
    {
      arc_entry *e = &op->arc[l].e[op->arc[l].n - 1];
      if (opt_dist2 (op, e->t, ctx->t) == 0)
        {
          memcpy (e->xpt + ipf * op->n, X, op->n * sizeof *X);
          e->has_pt[ipf] = 1;
        }
    }
  return CONT_OK;
}

static int
set_fail (opt_evalctx *ctx, size_t l, int st)
{
  if (ctx->msg[0] == '\0')
    snprintf (ctx->msg, sizeof ctx->msg, "%s",
              ctx->op->ls[l].msg[0] ? ctx->op->ls[l].msg : opt_strerror (st));
  return st;
}

/* Onset: first Omega after T_a exceeded 1 where T_a < 1 again, refined by
 * the secant method on T_a(Omega) - 1 with Newton solves. */
static double
onset_eval (opt_evalctx *ctx, size_t l, int *status)
{
  opt_problem *op = ctx->op;
  const iso_frf_result *r = op->ls[l].res;
  size_t i;
  int above = 0;
  for (i = 0; i < r->npoints; i++)
    {
      if (r->A1[i] > 1.0 + 1e-9)
        above = 1;
      else if (above && r->A1[i] < 1.0 && i > 0)
        break;
    }
  if (i >= r->npoints)
    {
      *status = OPT_EEVAL;
      snprintf (op->ls[l].msg, sizeof op->ls[l].msg,
                "T_a does not fall below 1 in the range");
      return NAN;
    }
  {
    double wa = r->omega[i - 1], fa = r->A1[i - 1] - 1.0;
    double wb = r->omega[i], fb = r->A1[i] - 1.0;
    double *X = op->dp_work;
    int k, st;
    iso_output o;
    memcpy (X, r->X + i * op->n, op->n * sizeof *X);
    memcpy (op->dp_pv, op->ls[l].p, op->np * sizeof *op->dp_pv);
    for (k = 0; k < 30 && fabs (wb - wa) > 1e-12 * (1 + wb); k++)
      {
        double wn = wb - fb * (wb - wa) / (fb - fa);
        if (!(wn > fmin (r->omega[i - 1], r->omega[i]) - 1e-3)
            || !(wn < fmax (r->omega[i - 1], r->omega[i]) + 1e-3))
          break;
        op->dp_pv[0] = wn;
        st = iso_frf_solve (ctx->f, op->dp_pv, X);
        if (st == CONT_OK)
          st = iso_frf_point (ctx->f, X, op->dp_pv, &o, NULL);
        if (st != CONT_OK)
          break;
        wa = wb, fa = fb;
        wb = wn, fb = o.A1 - 1.0;
        if (fabs (fb) < 1e-13)
          break;
      }
    return wb;
  }
}

static double
measure_cb (opt_evalctx *ctx, int measure, size_t ipf, double w, int *status)
{
  opt_problem *op = ctx->op;
  size_t l = op->inominal, i;
  lev_state *s = &op->ls[l];
  int st;
  double v;
  *status = CONT_OK;
  switch (measure)
    {
    case OPT_M_ROBUST_PEAK:
    case OPT_M_ROBUST_MEAN:
      v = (measure == OPT_M_ROBUST_PEAK) ? -HUGE_VAL : 0.0;
      for (i = 0; i < op->nlist; i++)
        {
          st = level_eval (ctx, i);
          if (st != CONT_OK)
            return *status = set_fail (ctx, i, st), NAN;
          if (measure == OPT_M_ROBUST_PEAK)
            v = fmax (v, op->ls[i].peak);
          else
            v += op->ls[i].peak / (double) op->nlist;
        }
      return v;
    default:
      break;
    }
  st = level_eval (ctx, l);
  if (st != CONT_OK)
    return *status = set_fail (ctx, l, st), NAN;
  switch (measure)
    {
    case OPT_M_PEAK:
      return s->peak;
    case OPT_M_PEAK_STABLE:
      v = -HUGE_VAL;
      for (i = 0; i < s->res->npoints; i++)
        if (s->res->stable[i] == 1 && s->res->A1[i] > v)
          v = s->res->A1[i];
      if (!isfinite (v))
        {
          snprintf (ctx->msg, sizeof ctx->msg, "no stable point in range");
          *status = OPT_EEVAL;
        }
      return v;
    case OPT_M_FOLDS:
      return (double) s->res->nfolds;
    case OPT_M_ONSET:
      v = onset_eval (ctx, l, status);
      if (*status != CONT_OK)
        set_fail (ctx, l, *status);
      return v;
    default:
      break;
    }
  /* point measures */
  st = point_eval (ctx, l, ipf);
  if (st != CONT_OK)
    return *status = set_fail (ctx, l, st), NAN;
  switch (measure)
    {
    case OPT_M_PHASE:
      return s->pt_phase[ipf];
    case OPT_M_LAG:
      return -s->pt_phase[ipf];
    case OPT_M_ISOLATION:
      return s->pt_A1[ipf];
    default: /* bands */
      {
        const iso_frf_result *r = s->res;
        double mn = s->pt_phase[ipf];
        if (r->npoints == 0 || r->omega[0] > w)
          {
            snprintf (ctx->msg, sizeof ctx->msg, "%s@%g needs the Omega "
                      "range to start at or below %g",
                      opt_measure_name (measure), w, w);
            *status = OPT_ESPEC;
            return NAN;
          }
        for (i = 0; i < r->npoints && r->omega[i] <= w; i++)
          if (r->phase_deg[i] < mn)
            mn = r->phase_deg[i];
        return (measure == OPT_M_PHASE_BAND) ? mn : -mn;
      }
    }
}

static double
param_cb (opt_evalctx *ctx, const char *name, int *status)
{
  opt_problem *op = ctx->op;
  const iso_param_info *pi;
  size_t i;
  *status = CONT_OK;
  for (i = 0; i < op->nvar; i++)
    if (strcmp (op->varname[i], name) == 0)
      return ctx->x[i];
  pi = opt_param_info (op->T, name);
  if (pi != NULL && pi->kind == ISO_GROUP)
    {
      lev_state *s = &op->ls[op->inominal];
      size_t k = iso_model_pindex (op->m, name);
      if (!s->done)
        {
          /* resolve only (no response needed) */
          if (opt_resolve_p (op, ctx->x, 0, 0.0, s->p, s->msg, sizeof s->msg)
              == CONT_OK)
            return s->p[k];
        }
      else if (s->status == CONT_OK || s->res != NULL || s->direct)
        return s->p[k];
      else if (opt_resolve_p (op, ctx->x, 0, 0.0, op->dp_pv, s->msg,
                          sizeof s->msg)
               == CONT_OK)
        return op->dp_pv[k];
    }
  for (i = op->nset; i-- > 0;)
    if (strcmp (op->setname[i], name) == 0)
      return op->setval[i];
  if (pi != NULL && isfinite (pi->def))
    return pi->def;
  *status = OPT_EEVAL;
  snprintf (ctx->msg, sizeof ctx->msg, "parameter '%s' has no value "
            "(resolve failed or no default)", name);
  return NAN;
}

int
opt_design_eval (opt_problem *op, const double x[], const double t[],
                 int force_trace, iso_frf *f, double *fobj, double c[],
                 opt_evalctx *ctx)
{
  int st, sc, ret;
  size_t i;
  memset (ctx, 0, sizeof *ctx);
  ctx->op = op;
  ctx->x = x;
  ctx->t = t;
  ctx->force_trace = force_trace;
  ctx->f = f;
  lev_reset (op);
  *fobj = opt_expr_eval (&op->obj, ctx, measure_cb, param_cb, &st);
  if (st != CONT_OK && ctx->msg[0] == '\0')
    snprintf (ctx->msg, sizeof ctx->msg, "objective undefined: %s",
              st == CONT_ENAN ? "not a finite number" : opt_strerror (st));
  ret = st;
  for (i = 0; i < op->ncons; i++)
    {
      c[i] = opt_expr_eval (&op->cons[i], ctx, measure_cb, param_cb, &sc);
      if (sc != CONT_OK && ret == CONT_OK)
        {
          ret = sc;
          if (ctx->msg[0] == '\0')
            snprintf (ctx->msg, sizeof ctx->msg, "constraint '%s' undefined",
                      op->cons[i].spec);
        }
    }
  return ret;
}

int
opt_problem_evaluate (opt_problem *op, const double x[], double *f,
                      double c[])
{
  opt_evalctx ctx;
  double fobj;
  size_t i;
  int st;
  if (op == NULL || x == NULL)
    {
      if (op != NULL)
        snprintf (op->err, sizeof op->err, "opt_problem_evaluate: no design");
      return CONT_EINVAL;
    }
  op->err[0] = '\0';
  st = opt_setup (op);
  if (st != CONT_OK)
    return st;
  for (i = 0; i < op->nvar; i++)
    op->tv[i] = (x[i] - op->lo[i]) / (op->hi[i] - op->lo[i]);
  st = opt_design_eval (op, x, op->tv, 1, op->fv, &fobj, op->cc, &ctx);
  if (f)
    *f = fobj;
  if (c)
    memcpy (c, op->cc, op->ncons * sizeof *c);
  if (st != CONT_OK)
    snprintf (op->err, sizeof op->err, "%s", ctx.msg);
  return st;
}
