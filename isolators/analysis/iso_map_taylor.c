/* isolators/analysis/iso_map_taylor.c -- the Taylor-series validity map
 * (doc/methods.md): per cell the peaks of the exact law and of its Taylor orders
 * (iso_map_peak.c), the cells run by iso_cells_run.
 *
 * Part of isocont.  Licence: GPL (as GSL).  See iso_map.h. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_map.h"
#include "iso_cells.h"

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
  const char *name = spec->model ? spec->model : "qzs";
  iso_model *m = iso_cells_model_new (iso_model_lookup (name), name, err,
                                      errlen);
  size_t i;
  int st;
  if (m == NULL)
    return NULL;
  for (i = 0; i < spec->nset; i++)
    if ((st = iso_model_set (m, spec->set_names[i], spec->set_values[i]))
        != CONT_OK)
      {
        snprintf (err, errlen, "%s: cannot set %s = %g (%s)",
                  iso_model_type_of (m)->name, spec->set_names[i],
                  spec->set_values[i], iso_cells_set_reason (st));
        iso_model_free (m);
        return NULL;
      }
  if (iso_model_set (m, "taylor", (double) order) != CONT_OK)
    {
      snprintf (err, errlen, "model '%s' has no option 'taylor'",
                iso_model_type_of (m)->name);
      iso_model_free (m);
      return NULL;
    }
  return iso_cells_model_build (m, err, errlen);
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

/* The cells of r: their axis values (Zhat fastest, then xi, gamma,
 * delta), views into the pools, and "not computed" (CONT_ESTOPPED). */
static void
taylor_cells_init (iso_map_taylor_result *r)
{
  size_t i, j, K = r->norders;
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
}

int
iso_map_taylor_alloc (const iso_map_taylor_spec *spec,
                      iso_map_taylor_result **res, char *err, size_t errlen)
{
  iso_map_taylor_result *r;
  iso_model *m;
  size_t j, K;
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
  for (j = 0; j < r->nxi; j++)
    if (isfinite (r->xi[j]) && !(r->xi[j] > 0))
      {
        /* undamped: the resonance peak is unbounded, no Tmax to map */
        snprintf (err, errlen, "xi = %g: the map needs xi > 0 (with no "
                  "damping the peak of the resonance is unbounded)",
                  r->xi[j]);
        iso_map_taylor_free (r);
        return CONT_EINVAL;
      }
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
  taylor_cells_init (r);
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

/* The models and tracers of one thread: the exact law (j = 0) and the
 * Taylor orders (j = 1 .. K). */
typedef struct
{
  size_t K;
  iso_model **mod;
  iso_map_tracer **tr;
  double *p;
} taylor_ws;

/* What every thread of iso_map_taylor_cells reads. */
typedef struct
{
  const iso_map_taylor_spec *spec;
  iso_map_params par;
  iso_map_taylor_result *res;
} taylor_job;

static void
taylor_ws_free (void *v)
{
  taylor_ws *w = v;
  size_t j;
  if (w == NULL)
    return;
  for (j = 0; w->mod && w->tr && j <= w->K; j++)
    {
      iso_map_tracer_free (w->tr[j]);
      iso_model_free (w->mod[j]);
    }
  free (w->mod);
  free (w->tr);
  free (w->p);
  free (w);
}

/* Tracer options of order ord (0: the exact law).  A polynomial of degree
 * ord is projected exactly by nt > (ord + 1) H samples; the exact law
 * keeps the model's (larger) default. */
static iso_map_params
taylor_order_params (const iso_map_params *P, int ord)
{
  iso_map_params Pj = *P;
  if (ord > 0 && P->frf.nt == 0)
    {
      size_t nt = 16;
      while (nt <= ((size_t) ord + 1) * P->nh)
        nt *= 2;
      Pj.frf.nt = nt;
    }
  return Pj;
}

static void *
taylor_ws_alloc (void *data, int *status, char *msg, size_t len)
{
  const taylor_job *J = data;
  taylor_ws *w = calloc (1, sizeof *w);
  size_t j, K = J->res->norders;
  int st = CONT_ENOMEM;
  if (w == NULL)
    return NULL;
  w->K = K;
  w->mod = calloc (K + 1, sizeof *w->mod);
  w->tr = calloc (K + 1, sizeof *w->tr);
  if (w->mod == NULL || w->tr == NULL)
    goto fail;
  for (j = 0; j <= K; j++)
    {
      int ord = (j == 0) ? 0 : J->spec->orders[j - 1];
      iso_map_params Pj = taylor_order_params (&J->par, ord);
      w->mod[j] = taylor_model (J->spec, ord, msg, len);
      w->tr[j] = w->mod[j] ? iso_map_tracer_alloc (w->mod[j], &Pj, &st) : NULL;
      if (w->tr[j] == NULL)
        goto fail;
    }
  w->p = malloc (iso_model_np (w->mod[0]) * sizeof *w->p);
  if (w->p != NULL)
    return w;
fail:
  *status = st;
  taylor_ws_free (w);
  return NULL;
}

static void
taylor_fail (size_t i, int status, void *data)
{
  const taylor_job *J = data;
  J->res->cells[i].exact.status = status;
}

/* Cell i: the exact and the Taylor peaks, then E_n. */
static int
taylor_cell (void *v, size_t i, void *data, char *msg, size_t len)
{
  taylor_ws *w = v;
  const taylor_job *J = data;
  iso_map_cell *cell = &J->res->cells[i];
  size_t j;
  int cs = cell_check (J->spec, cell, msg, len);
  if (cs != CONT_OK)
    {
      cell->exact.status = cs;
      return cs;
    }
  for (j = 0; j <= w->K; j++)
    {
      iso_map_peak *pk = (j == 0) ? &cell->exact : &cell->order[j - 1];
      cell_p (w->mod[j], cell, w->p);
      iso_map_tracer_peak (w->tr[j], w->p, pk);
      if (pk->status != CONT_OK && cs == CONT_OK)
        cs = pk->status;
    }
  for (j = 0; j < w->K; j++)
    {
      const iso_map_peak *e = &cell->exact, *o = &cell->order[j];
      cell->E[j] = NAN;
      if (e->status == CONT_OK && !e->unbounded && o->status == CONT_OK
          && !o->unbounded && e->Tmax > 0)
        cell->E[j] = 100.0 * fabs (o->Tmax - e->Tmax) / e->Tmax;
    }
  return cs;
}

static const iso_cells_type taylor_type
    = { taylor_ws_alloc, taylor_ws_free, taylor_cell, taylor_fail };

int
iso_map_taylor_cells (const iso_map_taylor_spec *spec,
                      const iso_map_params *par, iso_map_taylor_result *res,
                      size_t first, size_t stride,
                      iso_map_progress_fn progress, void *data)
{
  taylor_job J;
  iso_cells_out out;
  if (spec == NULL || res == NULL)
    return CONT_EINVAL;
  J.spec = spec;
  J.par = par ? *par : iso_map_params_default ();
  J.res = res;
  iso_cells_run (&taylor_type, &J, res->ncells, first, stride, spec->threads,
                 progress, data, &out);
  if (iso_cells_report (&out, res->ncells, &res->threads, &res->nfailed,
                        &res->time_s, res->message, sizeof res->message))
    {
      const iso_map_cell *c = &res->cells[out.cell];
      snprintf (res->message, sizeof res->message,
                "cell %zu (xi = %g, Zhat = %g): %s%s%.150s", out.cell, c->xi,
                c->Zhat,
                out.status == ISO_EPARAM ? "invalid parameters"
                                         : iso_strerror (out.status),
                out.msg[0] ? ": " : "", out.msg);
    }
  return out.status;
}

int
iso_map_taylor (const iso_map_taylor_spec *spec, const iso_map_params *par,
                iso_map_progress_fn progress, void *data,
                iso_map_taylor_result **res, char *err, size_t errlen)
{
  int st = iso_map_taylor_alloc (spec, res, err, errlen);
  if (st != CONT_OK)
    return st;
  return iso_map_taylor_cells (spec, par, *res, 0, 1, progress, data);
}

const char *
iso_map_taylor_message (const iso_map_taylor_result *r)
{
  return r ? r->message : "no Taylor map";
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
