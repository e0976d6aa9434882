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
#ifdef _OPENMP
#include <omp.h>
#endif
#include "iso_map.h"
#include "iso_map_internal.h"

#define SWEEP_PACK 14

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
  iso_model *m;
  size_t i;
  int st;
  if (T == NULL)
    {
      snprintf (err, errlen, "unknown model '%s'", sp->model ? sp->model : "");
      return NULL;
    }
  m = iso_model_alloc (T);
  if (m == NULL)
    {
      snprintf (err, errlen, "out of memory");
      return NULL;
    }
  for (i = 0; i < sp->nset; i++)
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
  for (i = 0; vals && i < sp->nparams; i++)
    if ((st = iso_model_set (m, sp->names[i], vals[i])) != CONT_OK)
      {
        snprintf (err, errlen, "%s = %g: %s", sp->names[i], vals[i],
                  st == ISO_EUNKNOWN ? "unknown parameter" : "invalid value");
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
        if (strcmp (T->params[j].name, sp->names[i]) == 0)
          known = 1;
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
      for (k = 0; k < 4; k++)
        r->cells[i].fold[k] = NAN;
    }
  r->threads = 1;
  *res = r;
  return CONT_OK;
}

static void
summarise (const iso_frf_result *fr, int st, iso_sweep_cell *c)
{
  size_t k;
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

int
iso_sweep_cells (const iso_sweep_spec *sp, const iso_frf_params *par,
                 iso_sweep_result *res, size_t first, size_t stride,
                 iso_map_progress_fn progress, void *data)
{
  iso_frf_params P = par ? *par : iso_frf_params_default ();
  size_t nsel, done = 0;
  long c, nsel_l;
  int ret = CONT_OK, stop = 0, nthr, fast;
  double t0 = iso_map_now ();
  char err0[256];
  iso_model *m0;
  if (sp == NULL || res == NULL)
    return CONT_EINVAL;
  if (stride == 0)
    stride = 1;
  m0 = sweep_model (sp, NULL, err0, sizeof err0);
  if (m0 == NULL)
    {
      snprintf (res->message, sizeof res->message, "%s", err0);
      return ISO_EPARAM;
    }
  fast = all_groups (sp, m0);
  iso_model_free (m0);
  P.store_coeffs = 0;
  nsel = (first < res->ncells) ? (res->ncells - first + stride - 1) / stride
                               : 0;
  nsel_l = (long) nsel;
  nthr = iso_map_threads (sp->threads);
  res->threads = nthr;
  res->nfailed = 0;
#ifdef _OPENMP
#pragma omp parallel num_threads(nthr) default(shared) private(c)
#endif
  {
    iso_model *m = NULL;
    iso_frf *f = NULL;
    double *p = NULL;
    size_t *idx = NULL, k;
    char err[256] = "";
    int st = CONT_OK;
    if (fast)
      {
        m = sweep_model (sp, NULL, err, sizeof err);
        f = m ? iso_frf_alloc (m, &P, &st) : NULL;
        p = m ? malloc (iso_model_np (m) * sizeof *p) : NULL;
        idx = malloc (sp->nparams * sizeof *idx);
        for (k = 0; m && idx && k < sp->nparams; k++)
          idx[k] = iso_model_pindex (m, sp->names[k]);
      }
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (c = 0; c < nsel_l; c++)
      {
        size_t i = first + (size_t) c * stride;
        const double *vals = res->values + i * sp->nparams;
        iso_sweep_cell *cell = &res->cells[i];
        iso_frf_result *fr = NULL;
        int cs, halt;
#ifdef _OPENMP
#pragma omp atomic read
#endif
        halt = stop;
        if (halt)
          continue;
        if (fast)
          {
            if (f == NULL || p == NULL || idx == NULL)
              cs = (st == CONT_OK) ? CONT_ENOMEM : st;
            else
              {
                memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
                for (k = 0; k < sp->nparams; k++)
                  p[idx[k]] = vals[k];
                cs = iso_frf_trace (f, p, NULL, NULL, NULL, &fr);
              }
          }
        else
          {
            iso_model *mc = sweep_model (sp, vals, err, sizeof err);
            iso_frf *fc = mc ? iso_frf_alloc (mc, &P, &cs) : NULL;
            if (mc == NULL)
              cs = ISO_EPARAM;
            else if (fc != NULL)
              cs = iso_frf_trace (fc, NULL, NULL, NULL, NULL, &fr);
            iso_frf_free (fc);
            iso_model_free (mc);
          }
        if (fr)
          summarise (fr, cs, cell);
        else
          cell->status = (cs == CONT_OK) ? CONT_ENOMEM : cs;
        iso_frf_result_free (fr);
#ifdef _OPENMP
#pragma omp critical(iso_sweep_progress)
#endif
        {
          done++;
          if (cell->status != CONT_OK)
            {
              res->nfailed++;
              if (ret == CONT_OK)
                {
                  ret = cell->status;
                  snprintf (res->message, sizeof res->message,
                            "cell %zu: %s%s%.200s", i,
                            cont_strerror (cell->status), err[0] ? ": " : "",
                            err);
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
    iso_frf_free (f);
    iso_model_free (m);
    free (p);
    free (idx);
  }
  if (stop && ret == CONT_OK)
    {
      ret = CONT_ESTOPPED;
      snprintf (res->message, sizeof res->message, "stopped by request");
    }
  res->time_s = iso_map_now () - t0;
  return ret;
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
  b[12] = 0.0;
  b[13] = 0.0;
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
}
