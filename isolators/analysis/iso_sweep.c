/* isolators/analysis/iso_sweep.c -- parallel parameter sweeps of FRF summaries
 * (peak, folds, stability) over the Cartesian product of value lists of any
 * model parameters.
 *
 * Part of isocont.  Licence: GPL (as GSL).  See iso_map.h. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_map.h"
#include "iso_cells.h"

#define SWEEP_PACK 18

void
iso_sweep_free (iso_sweep_result *r)
{
  if (r == NULL)
    return;
  free (r->names);
  free (r->values);
  free (r->cells);
  free (r);
}

/* Builds the model with the base settings and, if vals != NULL, the swept
 * values last.  NULL with a message in err on failure. */
static iso_model *
sweep_model (const iso_sweep_spec *sp, const double *vals, char *err,
             size_t errlen)
{
  const iso_model_type *T = sp->type ? sp->type : iso_model_lookup (sp->model);
  iso_model *m = iso_cells_model_new (T, sp->model, err, errlen);
  size_t i;
  int st;
  for (i = 0; m && i < sp->nset; i++)
    {
      const char *a = sp->set_args[i];
      st = (a[0] == '@') ? iso_model_preset (m, a + 1)
                         : iso_model_set_str (m, a);
      if (st != CONT_OK)
        {
          snprintf (err, errlen, "%s", iso_model_errmsg (m));
          iso_model_free (m);
          return NULL;
        }
    }
  for (i = 0; m && vals && i < sp->nparams; i++)
    if ((st = iso_model_set (m, sp->names[i], vals[i])) != CONT_OK)
      {
        snprintf (err, errlen, "%s = %g: %s", sp->names[i], vals[i],
                  iso_cells_set_reason (st));
        iso_model_free (m);
        return NULL;
      }
  return m ? iso_cells_model_build (m, err, errlen) : NULL;
}

/* Every cell's values go through the model's own checks (iso_model_set
 * and the resolve of iso_model_build), as --set does for isocont frf: the
 * fast path of iso_sweep_cells writes the values into the parameter
 * vector directly and would skip them.  The first refused cell names its
 * values and the reason in err. */
static int
sweep_check_cells (const iso_sweep_spec *sp, const iso_sweep_result *r,
                   char *err, size_t errlen)
{
  size_t i, k, len;
  char why[384];
  for (i = 0; i < r->ncells; i++)
    {
      const double *vals = r->values + i * sp->nparams;
      iso_model *m = sweep_model (sp, vals, why, sizeof why);
      if (m != NULL)
        {
          iso_model_free (m);
          continue;
        }
      err[0] = '\0';
      for (k = 0, len = 0; k < sp->nparams && len < errlen; k++)
        {
          snprintf (err + len, errlen - len, "%s%s = %.10g",
                    k ? ", " : "cell ", sp->names[k], vals[k]);
          len = strlen (err);
        }
      if (len < errlen)
        snprintf (err + len, errlen - len, ": %s", why);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* 1 if every swept parameter is a dimensionless group (fast path). */
static int
all_groups (const iso_sweep_spec *sp, const iso_model *m)
{
  size_t i;
  for (i = 0; i < sp->nparams; i++)
    {
      size_t k = iso_model_pindex (m, sp->names[i]);
      if (k == (size_t) -1 || k == 0)
        return 0;
    }
  return 1;
}

int
iso_sweep_alloc (const iso_sweep_spec *sp, iso_sweep_result **res, char *err,
                 size_t errlen)
{
  iso_sweep_result *r;
  iso_model *m;
  const iso_model_type *T;
  size_t i, j, n = 1;
  if (res)
    *res = NULL;
  if (err && errlen)
    err[0] = '\0';
  if (sp == NULL || res == NULL || err == NULL || sp->nparams == 0
      || sp->names == NULL || sp->nvalues == NULL || sp->values == NULL)
    {
      if (err && errlen)
        snprintf (err, errlen, "no parameter to sweep");
      return CONT_EINVAL;
    }
  m = sweep_model (sp, NULL, err, errlen);
  if (m == NULL)
    return ISO_EPARAM;
  T = iso_model_type_of (m);
  for (i = 0; i < sp->nparams; i++)
    {
      int known = 0;
      for (j = 0; j < T->nparams; j++)
        if (iso_model_type_param_name (T, sp->names[i]) != NULL
            && strcmp (iso_model_type_param_name (T, sp->names[i]),
                       T->params[j].name) == 0)
          known = 1; /* the name or an alias of it */
      if (!known || sp->nvalues[i] == 0 || strlen (sp->names[i]) >= 32)
        {
          snprintf (err, errlen, "%s: %s", sp->names[i],
                    known ? "no values" : "not a parameter of the model");
          iso_model_free (m);
          return known ? CONT_EINVAL : ISO_EUNKNOWN;
        }
      for (j = 0; j < sp->nvalues[i]; j++)
        if (!isfinite (sp->values[i][j]))
          {
            snprintf (err, errlen, "%s: value %zu is not finite",
                      sp->names[i], j + 1);
            iso_model_free (m);
            return CONT_EINVAL;
          }
      for (j = 0; j < i; j++)
        if (strcmp (iso_model_type_param_name (T, sp->names[i]),
                    iso_model_type_param_name (T, sp->names[j])) == 0)
          {
            snprintf (err, errlen, "%s: swept twice (as '%s' and '%s')",
                      iso_model_type_param_name (T, sp->names[i]),
                      sp->names[j], sp->names[i]);
            iso_model_free (m);
            return CONT_EINVAL;
          }
      n *= sp->nvalues[i];
    }
  iso_model_free (m);
  r = calloc (1, sizeof *r);
  if (r == NULL)
    return CONT_ENOMEM;
  r->ncells = n;
  r->nparams = sp->nparams;
  r->names = calloc (sp->nparams, sizeof *r->names);
  r->values = calloc (n * sp->nparams, sizeof *r->values);
  r->cells = calloc (n, sizeof *r->cells);
  if (!r->names || !r->values || !r->cells)
    {
      iso_sweep_free (r);
      snprintf (err, errlen, "out of memory");
      return CONT_ENOMEM;
    }
  for (i = 0; i < sp->nparams; i++)
    snprintf (r->names[i], sizeof r->names[i], "%s", sp->names[i]);
  for (i = 0; i < n; i++)
    {
      size_t rest = i, k;
      for (k = sp->nparams; k-- > 0;)
        {
          r->values[i * sp->nparams + k] = sp->values[k][rest % sp->nvalues[k]];
          rest /= sp->nvalues[k];
        }
      r->cells[i].status = CONT_ESTOPPED;
      r->cells[i].Tmax = r->cells[i].Omega = NAN;
      r->cells[i].stable = -1;
      r->cells[i].Tmax_stable = r->cells[i].Omega_stable = NAN;
      r->cells[i].range[0] = r->cells[i].range[1] = NAN;
      for (k = 0; k < 4; k++)
        r->cells[i].fold[k] = NAN;
    }
  r->threads = 1;
  if (sweep_check_cells (sp, r, err, errlen) != CONT_OK)
    {
      iso_sweep_free (r);
      return ISO_EPARAM;
    }
  *res = r;
  return CONT_OK;
}

static void
summarise (const iso_frf_result *fr, int st, const double range[2],
           iso_sweep_cell *c)
{
  size_t k;
  c->at_range_end = fr->has_peak && fr->peak_at_range_end;
  c->Tmax_stable = fr->has_peak_stable ? fr->peak_stable.A1 : NAN;
  c->Omega_stable = fr->has_peak_stable ? fr->peak_stable.omega : NAN;
  c->stable_at_range_end
      = fr->has_peak_stable
        && fr->peak_stable_where == ISO_FRF_PEAK_RANGE_END;
  c->range[0] = range[0];
  c->range[1] = range[1];
  c->status = st;
  c->npoints = fr->npoints;
  c->Tmax = fr->has_peak ? fr->peak.A1 : NAN;
  c->Omega = fr->has_peak ? fr->peak.omega : NAN;
  c->exact = fr->has_peak ? fr->peak_exact : 0;
  c->stable = fr->has_peak ? fr->peak.stable : -1;
  c->nfolds = fr->nfolds;
  for (k = 0; k < 4; k++)
    c->fold[k] = k < fr->nfolds ? fr->folds[k].omega : NAN;
  c->nunstable = fr->nunstable;
}

/* The model, FRF object and parameter indices of one thread (fast path:
 * every swept parameter a group; else all NULL and the model is rebuilt
 * per cell). */
typedef struct
{
  iso_model *m;
  iso_frf *f;
  double *p;
  size_t *idx;
} sweep_ws;

/* What every thread of iso_sweep_cells reads. */
typedef struct
{
  const iso_sweep_spec *sp;
  iso_frf_params par;
  iso_sweep_result *res;
  int fast;
} sweep_job;

static void
sweep_ws_free (void *v)
{
  sweep_ws *w = v;
  if (w == NULL)
    return;
  iso_frf_free (w->f);
  iso_model_free (w->m);
  free (w->p);
  free (w->idx);
  free (w);
}

static void *
sweep_ws_alloc (void *data, int *status, char *msg, size_t len)
{
  const sweep_job *J = data;
  sweep_ws *w = calloc (1, sizeof *w);
  size_t k;
  int st = CONT_OK;
  if (w == NULL || !J->fast)
    return w;
  w->m = sweep_model (J->sp, NULL, msg, len);
  w->f = w->m ? iso_frf_alloc (w->m, &J->par, &st) : NULL;
  w->p = w->m ? malloc (iso_model_np (w->m) * sizeof *w->p) : NULL;
  w->idx = malloc (J->sp->nparams * sizeof *w->idx);
  if (w->f == NULL || w->p == NULL || w->idx == NULL)
    {
      *status = st;
      sweep_ws_free (w);
      return NULL;
    }
  for (k = 0; k < J->sp->nparams; k++)
    w->idx[k] = iso_model_pindex (w->m, J->sp->names[k]);
  return w;
}

static void
sweep_fail (size_t i, int status, void *data)
{
  const sweep_job *J = data;
  J->res->cells[i].status = status;
}

/* Cell i: the FRF at the cell's values and its summary. */
static int
sweep_cell (void *v, size_t i, void *data, char *msg, size_t len)
{
  sweep_ws *w = v;
  const sweep_job *J = data;
  const iso_sweep_spec *sp = J->sp;
  const double *vals = J->res->values + i * sp->nparams;
  iso_sweep_cell *cell = &J->res->cells[i];
  iso_frf_result *fr = NULL;
  size_t k;
  int cs;
  double range[2];
  range[0] = J->par.omega_start;
  range[1] = J->par.omega_end;
  if (sp->range_auto)
    {
      /* --range auto: per cell, a fresh trace per range tried */
      iso_frf_auto_info ai;
      iso_model *mc = J->fast ? w->m : sweep_model (sp, vals, msg, len);
      if (J->fast)
        {
          memcpy (w->p, iso_model_p (w->m),
                  iso_model_np (w->m) * sizeof *w->p);
          for (k = 0; k < sp->nparams; k++)
            w->p[w->idx[k]] = vals[k];
        }
      cs = mc ? iso_frf_trace_auto (mc, &J->par, J->fast ? w->p : NULL,
                                    sp->range_auto, NULL, NULL, &fr, &ai)
              : ISO_EPARAM;
      if (fr)
        {
          range[0] = ai.omega_start;
          range[1] = ai.omega_end;
        }
      if (!J->fast)
        iso_model_free (mc);
    }
  else if (J->fast)
    {
      memcpy (w->p, iso_model_p (w->m), iso_model_np (w->m) * sizeof *w->p);
      for (k = 0; k < sp->nparams; k++)
        w->p[w->idx[k]] = vals[k];
      cs = iso_frf_trace (w->f, w->p, NULL, NULL, NULL, &fr);
    }
  else
    {
      iso_model *mc = sweep_model (sp, vals, msg, len);
      iso_frf *fc = mc ? iso_frf_alloc (mc, &J->par, &cs) : NULL;
      if (mc == NULL)
        cs = ISO_EPARAM;
      else if (fc != NULL)
        cs = iso_frf_trace (fc, NULL, NULL, NULL, NULL, &fr);
      iso_frf_free (fc);
      iso_model_free (mc);
    }
  if (fr)
    summarise (fr, cs, range, cell);
  else
    cell->status = (cs == CONT_OK) ? CONT_ENOMEM : cs;
  iso_frf_result_free (fr);
  return cell->status;
}

static const iso_cells_type sweep_type
    = { sweep_ws_alloc, sweep_ws_free, sweep_cell, sweep_fail };

/* The harmonic set of the reused model (all groups swept): all
 * harmonics if any cell's parameters need them (a sweep in a load
 * deviation, doc/methods.md "The harmonic set a model needs"). */
static int
sweep_flags (const iso_sweep_spec *sp, const iso_model *m0,
             const iso_sweep_result *res)
{
  size_t np = iso_model_np (m0), i, k;
  double *p = malloc (np * sizeof *p);
  unsigned flags = iso_model_flags (m0);
  for (i = 0; p != NULL && i < res->ncells && flags != HB_ALL; i++)
    {
      memcpy (p, iso_model_p (m0), np * sizeof *p);
      for (k = 0; k < sp->nparams; k++)
        p[iso_model_pindex (m0, sp->names[k])] = res->values[i * sp->nparams
                                                             + k];
      flags = iso_model_type_flags (iso_model_type_of (m0), p + 1,
                                    iso_model_options (m0), NULL, 0);
    }
  free (p);
  return (int) flags;
}

int
iso_sweep_cells (const iso_sweep_spec *sp, const iso_frf_params *par,
                 iso_sweep_result *res, size_t first, size_t stride,
                 iso_map_progress_fn progress, void *data)
{
  sweep_job J;
  iso_cells_out out;
  iso_model *m0;
  if (sp == NULL || res == NULL)
    return CONT_EINVAL;
  m0 = sweep_model (sp, NULL, res->message, sizeof res->message);
  if (m0 == NULL)
    return ISO_EPARAM;
  J.sp = sp;
  J.par = par ? *par : iso_frf_params_default ();
  J.par.store_coeffs = 0;
  J.res = res;
  J.fast = all_groups (sp, m0);
  if (J.fast && J.par.flags < 0)
    J.par.flags = sweep_flags (sp, m0, res);
  iso_model_free (m0);
  iso_cells_run (&sweep_type, &J, res->ncells, first, stride, sp->threads,
                 progress, data, &out);
  if (iso_cells_report (&out, res->ncells, &res->threads, &res->nfailed,
                        &res->time_s, res->message, sizeof res->message))
    snprintf (res->message, sizeof res->message, "cell %zu: %s%s%.200s",
              out.cell, iso_strerror (out.status), out.msg[0] ? ": " : "",
              out.msg);
  return out.status;
}

const char *
iso_sweep_message (const iso_sweep_result *r)
{
  return r ? r->message : "no sweep";
}

size_t
iso_sweep_packsize (void)
{
  return SWEEP_PACK;
}

void
iso_sweep_pack (const iso_sweep_result *r, size_t i, double b[])
{
  const iso_sweep_cell *c = &r->cells[i];
  b[0] = (double) c->status;
  b[1] = c->Tmax;
  b[2] = c->Omega;
  b[3] = (double) c->exact;
  b[4] = (double) c->stable;
  b[5] = (double) c->nfolds;
  b[6] = c->fold[0];
  b[7] = c->fold[1];
  b[8] = c->fold[2];
  b[9] = c->fold[3];
  b[10] = (double) c->nunstable;
  b[11] = (double) c->npoints;
  b[12] = (double) c->at_range_end;
  b[13] = c->Tmax_stable;
  b[14] = c->Omega_stable;
  b[15] = (double) c->stable_at_range_end;
  b[16] = c->range[0];
  b[17] = c->range[1];
}

void
iso_sweep_unpack (iso_sweep_result *r, size_t i, const double b[])
{
  iso_sweep_cell *c = &r->cells[i];
  c->status = (int) b[0];
  c->Tmax = b[1];
  c->Omega = b[2];
  c->exact = (int) b[3];
  c->stable = (int) b[4];
  c->nfolds = (size_t) b[5];
  c->fold[0] = b[6];
  c->fold[1] = b[7];
  c->fold[2] = b[8];
  c->fold[3] = b[9];
  c->nunstable = (size_t) b[10];
  c->npoints = (size_t) b[11];
  c->at_range_end = (int) b[12];
  c->Tmax_stable = b[13];
  c->Omega_stable = b[14];
  c->stable_at_range_end = (int) b[15];
  c->range[0] = b[16];
  c->range[1] = b[17];
}
