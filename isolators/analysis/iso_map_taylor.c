/* isolators/analysis/iso_map_taylor.c -- main-branch peak tracer and the
 * Taylor-series validity map (SPEC §6), OpenMP over cells.
 *
 * Part of isocont.  Licence: GPL (as GSL).  See iso_map.h. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "iso_map.h"
#include "iso_map_internal.h"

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

double
iso_map_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

int
iso_map_threads (int threads)
{
#ifdef _OPENMP
  return threads > 0 ? threads : omp_get_max_threads ();
#else
  (void) threads;
  return 1;
#endif
}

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

/* ---- Taylor map ---------------------------------------------------------- */

double
iso_map_cubic_threshold (double delta, double gamma, double xi)
{
  double q = 3.0 * gamma * delta / 8.0;
  if (!(q > 0))
    return INFINITY;
  return 2.0 * xi / sqrt (q);
}

/* Builds the map's model with the spec's settings and taylor = order
 * (0: the exact law).  Returns NULL with a message in err. */
static iso_model *
taylor_model (const iso_map_taylor_spec *spec, int order, char *err,
              size_t errlen)
{
  const iso_model_type *T
      = iso_model_lookup (spec->model ? spec->model : "qzs");
  iso_model *m;
  size_t i;
  int st;
  if (T == NULL)
    {
      snprintf (err, errlen, "unknown model '%s'",
                spec->model ? spec->model : "qzs");
      return NULL;
    }
  m = iso_model_alloc (T);
  if (m == NULL)
    {
      snprintf (err, errlen, "out of memory");
      return NULL;
    }
  for (i = 0; i < spec->nset; i++)
    if ((st = iso_model_set (m, spec->set_names[i], spec->set_values[i]))
        != CONT_OK)
      {
        snprintf (err, errlen, "%s: cannot set %s = %g (%s)", T->name,
                  spec->set_names[i], spec->set_values[i],
                  st == ISO_EUNKNOWN ? "unknown parameter"
                                     : "invalid value");
        iso_model_free (m);
        return NULL;
      }
  if (iso_model_set (m, "taylor", (double) order) != CONT_OK)
    {
      snprintf (err, errlen, "model '%s' has no option 'taylor'", T->name);
      iso_model_free (m);
      return NULL;
    }
  if (iso_model_build (m) != CONT_OK)
    {
      snprintf (err, errlen, "%s", iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  return m;
}

static const char *const axis_name[4] = { "delta", "gamma", "xi", "Zhat" };

void
iso_map_taylor_free (iso_map_taylor_result *r)
{
  if (r == NULL)
    return;
  free (r->orders);
  free (r->delta);
  free (r->gamma);
  free (r->xi);
  free (r->zhat);
  free (r->cells);
  free (r->pool_peak);
  free (r->pool_E);
  free (r);
}

/* Copies an axis (or the model's value when n == 0).  Returns 0 or -1. */
static int
axis_copy (size_t n, const double *v, const iso_model *m, const char *name,
           size_t *nout, double **out, char *err, size_t errlen)
{
  size_t i, k = iso_model_pindex (m, name);
  *nout = n ? n : 1;
  *out = malloc (*nout * sizeof **out);
  if (*out == NULL)
    {
      snprintf (err, errlen, "out of memory");
      return -1;
    }
  if (n == 0)
    {
      (*out)[0] = (k == (size_t) -1) ? NAN : iso_model_p (m)[k];
      return 0;
    }
  if (k == (size_t) -1)
    {
      snprintf (err, errlen, "the model has no group '%s'", name);
      return -1;
    }
  for (i = 0; i < n; i++)
    {
      if (!isfinite (v[i]))
        {
          snprintf (err, errlen, "%s: value %zu is not finite", name, i + 1);
          return -1;
        }
      (*out)[i] = v[i];
    }
  return 0;
}

int
iso_map_taylor_alloc (const iso_map_taylor_spec *spec,
                      iso_map_taylor_result **res, char *err, size_t errlen)
{
  iso_map_taylor_result *r;
  iso_model *m;
  size_t i, j, K;
  char buf[256];
  if (err && errlen)
    err[0] = '\0';
  if (res)
    *res = NULL;
  if (spec == NULL || res == NULL || err == NULL || spec->norders == 0
      || spec->orders == NULL)
    {
      if (err && errlen)
        snprintf (err, errlen, "no Taylor orders given");
      return CONT_EINVAL;
    }
  for (j = 0; j < spec->norders; j++)
    {
      m = taylor_model (spec, spec->orders[j], buf, sizeof buf);
      if (m == NULL)
        {
          snprintf (err, errlen, "order %d: %s", spec->orders[j], buf);
          return ISO_EPARAM;
        }
      iso_model_free (m);
    }
  m = taylor_model (spec, 0, err, errlen);
  if (m == NULL)
    return ISO_EPARAM;
  r = calloc (1, sizeof *r);
  if (r == NULL)
    {
      iso_model_free (m);
      snprintf (err, errlen, "out of memory");
      return CONT_ENOMEM;
    }
  if (axis_copy (spec->ndelta, spec->delta, m, axis_name[0], &r->ndelta,
                 &r->delta, err, errlen)
      || axis_copy (spec->ngamma, spec->gamma, m, axis_name[1], &r->ngamma,
                    &r->gamma, err, errlen)
      || axis_copy (spec->nxi, spec->xi, m, axis_name[2], &r->nxi, &r->xi,
                    err, errlen)
      || axis_copy (spec->nzhat, spec->zhat, m, axis_name[3], &r->nzhat,
                    &r->zhat, err, errlen))
    {
      iso_model_free (m);
      iso_map_taylor_free (r);
      return CONT_EINVAL;
    }
  iso_model_free (m);
  r->norders = K = spec->norders;
  r->ncells = r->ndelta * r->ngamma * r->nxi * r->nzhat;
  r->orders = malloc (K * sizeof *r->orders);
  r->cells = calloc (r->ncells, sizeof *r->cells);
  r->pool_peak = calloc (r->ncells * K, sizeof *r->pool_peak);
  r->pool_E = calloc (r->ncells * K, sizeof *r->pool_E);
  if (!r->orders || !r->cells || !r->pool_peak || !r->pool_E)
    {
      iso_map_taylor_free (r);
      snprintf (err, errlen, "out of memory");
      return CONT_ENOMEM;
    }
  memcpy (r->orders, spec->orders, K * sizeof *r->orders);
  for (i = 0; i < r->ncells; i++)
    {
      iso_map_cell *c = &r->cells[i];
      size_t iz = i % r->nzhat, rest = i / r->nzhat;
      size_t ix = rest % r->nxi, ig, id;
      rest /= r->nxi;
      ig = rest % r->ngamma;
      id = rest / r->ngamma;
      c->delta = r->delta[id];
      c->gamma = r->gamma[ig];
      c->xi = r->xi[ix];
      c->Zhat = r->zhat[iz];
      c->order = r->pool_peak + i * K;
      c->E = r->pool_E + i * K;
      c->exact.status = CONT_ESTOPPED;
      c->exact.Tmax = c->exact.Omega = NAN;
      for (j = 0; j < K; j++)
        {
          c->order[j].status = CONT_ESTOPPED;
          c->order[j].Tmax = c->order[j].Omega = NAN;
          c->E[j] = NAN;
        }
    }
  r->threads = 1;
  *res = r;
  return CONT_OK;
}

/* Checks the cell's groups by resolving the exact model with them (e.g. a
 * bistable delta, gamma or a non-positive Zhat is rejected there).
 * Returns CONT_OK or the model's error with its message in err. */
static int
cell_check (const iso_map_taylor_spec *spec, const iso_map_cell *c, char *err,
            size_t errlen)
{
  const iso_model_type *T
      = iso_model_lookup (spec->model ? spec->model : "qzs");
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  size_t i;
  int st = CONT_OK;
  if (m == NULL)
    return CONT_ENOMEM;
  for (i = 0; i < spec->nset && st == CONT_OK; i++)
    st = iso_model_set (m, spec->set_names[i], spec->set_values[i]);
  if (st == CONT_OK && isfinite (c->delta))
    st = iso_model_set (m, "delta", c->delta);
  if (st == CONT_OK && isfinite (c->gamma))
    st = iso_model_set (m, "gamma", c->gamma);
  if (st == CONT_OK && isfinite (c->xi))
    st = iso_model_set (m, "xi", c->xi);
  if (st == CONT_OK && isfinite (c->Zhat))
    st = iso_model_set (m, "Zhat", c->Zhat);
  if (st == CONT_OK)
    st = iso_model_build (m);
  if (st != CONT_OK)
    snprintf (err, errlen, "%s", iso_model_errmsg (m));
  iso_model_free (m);
  return st;
}

/* Parameter vector of cell c for model m (base p copied into p). */
static void
cell_p (const iso_model *m, const iso_map_cell *c, double p[])
{
  size_t k;
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  if ((k = iso_model_pindex (m, "delta")) != (size_t) -1 && isfinite (c->delta))
    p[k] = c->delta;
  if ((k = iso_model_pindex (m, "gamma")) != (size_t) -1 && isfinite (c->gamma))
    p[k] = c->gamma;
  if ((k = iso_model_pindex (m, "xi")) != (size_t) -1 && isfinite (c->xi))
    p[k] = c->xi;
  if ((k = iso_model_pindex (m, "Zhat")) != (size_t) -1 && isfinite (c->Zhat))
    p[k] = c->Zhat;
}

int
iso_map_taylor_cells (const iso_map_taylor_spec *spec,
                      const iso_map_params *par, iso_map_taylor_result *res,
                      size_t first, size_t stride,
                      iso_map_progress_fn progress, void *data)
{
  iso_map_params P = par ? *par : iso_map_params_default ();
  size_t K, nsel, done = 0;
  long c, nsel_l;
  int stop = 0, ret = CONT_OK, nthr;
  double t0 = iso_map_now ();
  if (spec == NULL || res == NULL)
    return CONT_EINVAL;
  if (stride == 0)
    stride = 1;
  K = res->norders;
  nsel = (first < res->ncells) ? (res->ncells - first + stride - 1) / stride
                               : 0;
  nsel_l = (long) nsel;
  nthr = iso_map_threads (spec->threads);
  res->threads = nthr;
  res->nfailed = 0;
#ifdef _OPENMP
#pragma omp parallel num_threads(nthr) default(shared) private(c)
#endif
  {
    iso_model **mod = calloc (K + 1, sizeof *mod);
    iso_map_tracer **tr = calloc (K + 1, sizeof *tr);
    double *p = NULL;
    char err[256] = "";
    int ok = (mod != NULL && tr != NULL), st = CONT_ENOMEM;
    size_t j;
    for (j = 0; ok && j <= K; j++)
      {
        iso_map_params Pj = P;
        int ord = (j == 0) ? 0 : spec->orders[j - 1];
        /* a polynomial of degree ord is projected exactly by nt > (ord +
         * 1) H samples; the exact law keeps the model's (larger) default */
        if (ord > 0 && P.frf.nt == 0)
          {
            size_t nt = 16;
            while (nt <= ((size_t) ord + 1) * P.nh)
              nt *= 2;
            Pj.frf.nt = nt;
          }
        mod[j] = taylor_model (spec, ord, err, sizeof err);
        tr[j] = mod[j] ? iso_map_tracer_alloc (mod[j], &Pj, &st) : NULL;
        if (tr[j] == NULL)
          ok = 0;
      }
    if (ok)
      {
        p = malloc (iso_model_np (mod[0]) * sizeof *p);
        ok = (p != NULL);
      }
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (c = 0; c < nsel_l; c++)
      {
        size_t i = first + (size_t) c * stride;
        iso_map_cell *cell = &res->cells[i];
        int cs = CONT_OK, halt;
#ifdef _OPENMP
#pragma omp atomic read
#endif
        halt = stop;
        if (halt)
          continue;
        if (ok)
          err[0] = '\0';
        if (!ok)
          {
            cell->exact.status = (st == CONT_OK) ? CONT_ENOMEM : st;
            cs = cell->exact.status;
          }
        else if ((cs = cell_check (spec, cell, err, sizeof err)) != CONT_OK)
          cell->exact.status = cs;
        else
          {
            for (j = 0; j <= K; j++)
              {
                iso_map_peak *pk = (j == 0) ? &cell->exact
                                            : &cell->order[j - 1];
                cell_p (mod[j], cell, p);
                iso_map_tracer_peak (tr[j], p, pk);
                if (pk->status != CONT_OK && cs == CONT_OK)
                  cs = pk->status;
              }
            for (j = 0; j < K; j++)
              {
                const iso_map_peak *e = &cell->exact, *o = &cell->order[j];
                cell->E[j] = NAN;
                if (e->status == CONT_OK && !e->unbounded
                    && o->status == CONT_OK && !o->unbounded
                    && e->Tmax > 0)
                  cell->E[j] = 100.0 * fabs (o->Tmax - e->Tmax) / e->Tmax;
              }
          }
#ifdef _OPENMP
#pragma omp critical(iso_map_taylor_progress)
#endif
        {
          done++;
          if (cs != CONT_OK)
            {
              res->nfailed++;
              if (ret == CONT_OK)
                {
                  ret = cs;
                  snprintf (res->message, sizeof res->message,
                            "cell %zu (xi = %g, Zhat = %g): %s%s%.150s", i,
                            cell->xi, cell->Zhat,
                            cs == ISO_EPARAM ? "invalid parameters"
                                             : cont_strerror (cs),
                            err[0] ? ": " : "", err);
                }
            }
          if (progress && !stop && progress (done, nsel, data))
            {
#ifdef _OPENMP
#pragma omp atomic write
#endif
              stop = 1;
            }
        }
      }
    for (j = 0; mod && tr && j <= K; j++)
      {
        iso_map_tracer_free (tr[j]);
        iso_model_free (mod[j]);
      }
    free (mod);
    free (tr);
    free (p);
  }
  if (stop && ret == CONT_OK)
    {
      ret = CONT_ESTOPPED;
      snprintf (res->message, sizeof res->message, "stopped by request");
    }
  res->time_s = iso_map_now () - t0;
  return ret;
}

int
iso_map_taylor (const iso_map_taylor_spec *spec, const iso_map_params *par,
                iso_map_progress_fn progress, void *data,
                iso_map_taylor_result **res, char *err, size_t errlen)
{
  int st = iso_map_taylor_alloc (spec, res, err, errlen);
  if (st != CONT_OK)
    return st;
  st = iso_map_taylor_cells (spec, par, *res, 0, 1, progress, data);
  if (st != CONT_OK && err && errlen)
    snprintf (err, errlen, "%s", (*res)->message);
  return st;
}

/* ---- packing -------------------------------------------------------------- */

#define PEAK_PACK 7

static void
peak_pack (const iso_map_peak *pk, double b[])
{
  b[0] = (double) pk->status;
  b[1] = (double) pk->unbounded;
  b[2] = (double) pk->exact;
  b[3] = pk->Tmax;
  b[4] = pk->Omega;
  b[5] = (double) pk->npoints;
  b[6] = (double) pk->nfolds;
}

static void
peak_unpack (iso_map_peak *pk, const double b[])
{
  pk->status = (int) b[0];
  pk->unbounded = (int) b[1];
  pk->exact = (int) b[2];
  pk->Tmax = b[3];
  pk->Omega = b[4];
  pk->npoints = (size_t) b[5];
  pk->nfolds = (size_t) b[6];
}

size_t
iso_map_taylor_packsize (const iso_map_taylor_result *r)
{
  return r ? 4 + PEAK_PACK + (PEAK_PACK + 1) * r->norders : 0;
}

void
iso_map_taylor_pack (const iso_map_taylor_result *r, size_t i, double buf[])
{
  const iso_map_cell *c = &r->cells[i];
  size_t j, o = 4 + PEAK_PACK;
  buf[0] = c->delta;
  buf[1] = c->gamma;
  buf[2] = c->xi;
  buf[3] = c->Zhat;
  peak_pack (&c->exact, buf + 4);
  for (j = 0; j < r->norders; j++, o += PEAK_PACK + 1)
    {
      peak_pack (&c->order[j], buf + o);
      buf[o + PEAK_PACK] = c->E[j];
    }
}

void
iso_map_taylor_unpack (iso_map_taylor_result *r, size_t i, const double buf[])
{
  iso_map_cell *c = &r->cells[i];
  size_t j, o = 4 + PEAK_PACK;
  c->delta = buf[0];
  c->gamma = buf[1];
  c->xi = buf[2];
  c->Zhat = buf[3];
  peak_unpack (&c->exact, buf + 4);
  for (j = 0; j < r->norders; j++, o += PEAK_PACK + 1)
    {
      peak_unpack (&c->order[j], buf + o);
      c->E[j] = buf[o + PEAK_PACK];
    }
}
