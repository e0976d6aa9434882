/* isolators/analysis/iso_branch.c -- period-N branches (iso_branch.h):
 * the machinery, outputs, and the trace both ways from one orbit.
 *
 * Part of isocont.  doc/methods.md, "Period-N orbits and branch
 * switching". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "iso_branch_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A part ends where its period-N content falls below this share of the
 * largest it had (the orbit merged back into a T-periodic one). */
#define SH_MERGE_SHARE 0.03

void
iso_branch_free (iso_branch *b)
{
  if (b == NULL)
    return;
  free (b->omega);
  free (b->A1);
  free (b->A_sub);
  free (b->mean);
  free (b->stable);
  free (b->event);
  free (b->X);
  free (b->folds);
  free (b);
}

void
iso_subharm_free (iso_subharm *sh)
{
  if (sh == NULL)
    return;
  iso_frf_free (sh->f);
  iso_model_free (sh->ms);
  free (sh->th.v);
  free (sh->fx.v);
  free (sh->xo.v);
  free (sh->pv);
  free (sh->ps);
  free (sh->xa);
  free (sh->xb);
  free (sh);
}

iso_subharm *
iso_subharm_alloc (const iso_model *m, size_t N, const iso_frf_params *par,
                   int *status)
{
  iso_subharm *sh;
  const hb_system *sys = iso_model_system (m);
  int st = CONT_OK;
  if (status)
    *status = CONT_EINVAL;
  if (m == NULL || sys == NULL || N < 1 || N > 64
      || iso_model_type_of (m)->output == NULL)
    return NULL;
  if (sys->fdres != NULL || sys->hill_d1 != NULL)
    {
      if (status)
        *status = CONT_ENOTSUP;
      return NULL;
    }
  sh = calloc (1, sizeof *sh);
  if (sh == NULL)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  sh->m = m;
  sh->N = N;
  sh->np = iso_model_np (m);
  sh->par = par ? *par : iso_frf_params_default ();
  sh->par.nh *= N;
  sh->par.nt *= N;
  sh->par.flags = HB_ALL;
  sh->par.omega_start /= (double) N;
  sh->par.omega_end /= (double) N;
  sh->par.peaks = 0;
  sh->par.store_coeffs = 1;
  sh->pv = calloc (sh->np, sizeof *sh->pv);
  sh->ps = calloc (sh->np, sizeof *sh->ps);
  if (sh->pv == NULL || sh->ps == NULL)
    st = CONT_ENOMEM;
  if (st == CONT_OK)
    st = iso_subharm_build_model (sh);
  if (st == CONT_OK)
    sh->f = iso_frf_alloc (sh->ms, &sh->par, &st);
  if (st == CONT_OK && sh->f == NULL)
    st = CONT_ENOMEM;
  if (st == CONT_OK)
    {
      sh->hp = iso_frf_plan (sh->f);
      sh->n = iso_frf_n (sh->f);
      sh->xa = calloc (sh->n, sizeof *sh->xa);
      sh->xb = calloc (sh->n, sizeof *sh->xb);
      if (sh->xa == NULL || sh->xb == NULL)
        st = CONT_ENOMEM;
    }
  if (status)
    *status = st;
  if (st != CONT_OK)
    {
      iso_subharm_free (sh);
      return NULL;
    }
  return sh;
}

const iso_model *
iso_subharm_model (const iso_subharm *sh)
{
  return sh ? sh->ms : NULL;
}

iso_frf *
iso_subharm_frf (iso_subharm *sh)
{
  return sh ? sh->f : NULL;
}

const hb_plan *
iso_subharm_plan (const iso_subharm *sh)
{
  return sh ? sh->hp : NULL;
}

size_t
iso_subharm_n (const iso_subharm *sh)
{
  return sh ? sh->n : 0;
}

int
iso_subharm_embed (const iso_subharm *sh, const hb_plan *hp1,
                   const double X1[], double Xs[])
{
  size_t j, i, ndof;
  if (sh == NULL || hp1 == NULL || X1 == NULL || Xs == NULL
      || hb_plan_ndof (hp1) != hb_plan_ndof (sh->hp))
    return CONT_EINVAL;
  ndof = hb_plan_ndof (hp1);
  memset (Xs, 0, sh->n * sizeof *Xs);
  for (i = 0; i < ndof; i++)
    {
      size_t i0 = hb_plan_index (hp1, 0, HB_MEAN, i);
      if (i0 != (size_t) -1)
        Xs[hb_plan_index (sh->hp, 0, HB_MEAN, i)] = X1[i0];
    }
  for (j = 0; j < hb_plan_nharm (hp1); j++)
    {
      size_t k = hb_plan_harmonic (hp1, j);
      if (k == 0 || k * sh->N > hb_plan_nh (sh->hp))
        continue;
      for (i = 0; i < ndof; i++)
        {
          Xs[hb_plan_index (sh->hp, k * sh->N, HB_COS, i)]
              = X1[hb_plan_index (hp1, k, HB_COS, i)];
          Xs[hb_plan_index (sh->hp, k * sh->N, HB_SIN, i)]
              = X1[hb_plan_index (hp1, k, HB_SIN, i)];
        }
    }
  return CONT_OK;
}

/* 1 if coefficient ix (harmonic k) belongs to the content. */
static int
in_content (const iso_subharm *sh, size_t ix, size_t k)
{
  return sh->mask ? sh->mask[ix] != 0 : k % sh->N != 0;
}

double
iso_subharm_content (const iso_subharm *sh, const double Xs[],
                     const double ref[], double *cosang)
{
  size_t k, i, c, ndof = hb_plan_ndof (sh->hp), nh = hb_plan_nh (sh->hp);
  double s = 0.0, r = 0.0, d = 0.0;
  for (k = 0; k <= nh; k++)
    for (c = HB_MEAN; c <= HB_SIN; c++)
      for (i = 0; i < ndof; i++)
        {
          size_t ix;
          if ((k == 0) != (c == HB_MEAN))
            continue;
          ix = hb_plan_index (sh->hp, k, (int) c, i);
          if (ix == (size_t) -1 || !in_content (sh, ix, k))
            continue;
          s += Xs[ix] * Xs[ix];
          if (ref)
            {
              r += ref[ix] * ref[ix];
              d += ref[ix] * Xs[ix];
            }
        }
  if (cosang)
    *cosang = (s > 0.0 && r > 0.0) ? d / sqrt (s * r) : 0.0;
  return sqrt (s);
}

/* The complex first harmonic of the model's output, A1 e^{i phase}. */
static int
out_c (iso_subharm *sh, const double X[], double *re, double *im,
       iso_output *o)
{
  int st = iso_model_output (sh->m, sh->hp, X, sh->ps, o);
  if (st != CONT_OK)
    return st;
  *re = o->A1 * cos (o->phase_deg * M_PI / 180.0);
  *im = o->A1 * sin (o->phase_deg * M_PI / 180.0);
  return CONT_OK;
}

int
iso_subharm_output (iso_subharm *sh, const double Xs[], double Omega,
                    double *A1, double *A_sub, double *mean)
{
  iso_output o;
  double r0, i0, r1, i1;
  size_t i, ndof;
  int st;
  if (sh == NULL || Xs == NULL || (sh->N == 1 && A_sub && !A1))
    return CONT_EINVAL;
  ndof = hb_plan_ndof (sh->hp);
  memcpy (sh->ps, iso_model_p (sh->m), sh->np * sizeof *sh->ps);
  sh->ps[0] = Omega;
  iso_subharm_periodic_part (sh, Xs, sh->xa);
  st = out_c (sh, sh->xa, &r0, &i0, &o);
  if (st != CONT_OK)
    return st;
  if (A1)
    *A1 = o.A1;
  if (mean)
    *mean = o.mean;
  /* A_sub: the base harmonic 1 put on harmonic 1, less the output of
   * nothing (the base motion of an absolute output) */
  memset (sh->xa, 0, sh->n * sizeof *sh->xa);
  st = out_c (sh, sh->xa, &r0, &i0, &o);
  for (i = 0; i < ndof && st == CONT_OK; i++)
    {
      size_t ic = hb_plan_index (sh->hp, 1, HB_COS, i);
      size_t is = hb_plan_index (sh->hp, 1, HB_SIN, i);
      sh->xa[ic] = Xs[ic];
      sh->xa[is] = Xs[is];
    }
  if (st == CONT_OK)
    st = out_c (sh, sh->xa, &r1, &i1, &o);
  if (st == CONT_OK && A_sub)
    *A_sub = sh->N == 1 ? *A1 : hypot (r1 - r0, i1 - i0);
  return st;
}

/* ---- the trace ------------------------------------------------------- */

typedef struct
{
  iso_subharm *sh;
  const double *ref; /* the start orbit */
  const double *dir, *z0; /* projection test (n + 1 values) or NULL */
  double smax;       /* largest period-N content of the part so far */
  int merged;        /* 1: stopped because it merged back */
} merge_watch;

/* The watch's measure of point X at omega_b: the period-N content (c its
 * cosine with the start's), or the projection on dir (c its sign
 * relative to the start's). */
static double
watch_measure (const merge_watch *w, const double X[], double wb, double *c)
{
  size_t i, n = w->sh->n;
  double p;
  if (w->dir == NULL)
    return iso_subharm_content (w->sh, X, w->ref, c);
  p = w->dir[n] * (wb - w->z0[n]);
  for (i = 0; i < n; i++)
    p += w->dir[i] * (X[i] - w->z0[i]);
  *c = p;
  return fabs (p);
}

static int
watch_merge (const iso_frf_result *r, void *data)
{
  merge_watch *w = data;
  double c, s;
  if (r->X == NULL || r->npoints < 2)
    return 0;
  s = watch_measure (w, r->X + (r->npoints - 1) * r->ncoef,
                     r->omega[r->npoints - 1], &c);
  if (s > w->smax)
    w->smax = s;
  if (s < SH_MERGE_SHARE * w->smax || c < (w->dir ? 0.0 : -0.5))
    {
      w->merged = 1;
      return 1;
    }
  return 0;
}

/* Appends the points of part r (reversed: from its last to its second
 * point) to b. */
static int
branch_append (iso_subharm *sh, iso_branch *b, const iso_frf_result *r,
               int reversed)
{
  size_t k, cnt = reversed ? (r->npoints > 0 ? r->npoints - 1 : 0) : r->npoints;
  for (k = 0; k < cnt; k++)
    {
      size_t j = reversed ? r->npoints - 1 - k : k, i = b->npoints;
      const double *X = r->X + j * r->ncoef;
      b->omega[i] = (double) sh->N * r->omega[j];
      memcpy (b->X + i * b->ncoef, X, b->ncoef * sizeof *X);
      if (iso_subharm_output (sh, X, b->omega[i], &b->A1[i], &b->A_sub[i],
                              &b->mean[i])
          != CONT_OK)
        return CONT_EMODEL;
      b->stable[i] = r->stable[j];
      b->event[i] = r->event[j];
      if (r->event[j] == CONT_EV_FOLD)
        b->folds[b->nfolds++] = i;
      b->npoints++;
    }
  return CONT_OK;
}

/* A period-N branch turns in Omega where it merges with the T-periodic
 * one (Omega - Omega_PD grows with the square of its Omega/N part), and
 * so does the other branch of a symmetric pitchfork: such a turn is that
 * bifurcation (event PD or BP), not a fold of the branch. */
static void
merge_vertices (const iso_subharm *sh, iso_branch *b)
{
  size_t k, j = 0;
  double amax = 0.0;
  if (sh->N < 2 && sh->mask == NULL)
    return;
  for (k = 0; k < b->npoints; k++)
    amax = fmax (amax, iso_subharm_content (sh, b->X + k * b->ncoef, NULL,
                                            NULL));
  for (k = 0; k < b->nfolds; k++)
    if (iso_subharm_content (sh, b->X + b->folds[k] * b->ncoef, NULL, NULL)
        < SH_MERGE_SHARE * amax)
      b->event[b->folds[k]] = sh->N < 2 ? CONT_EV_BRANCH : CONT_EV_PD;
    else
      b->folds[j++] = b->folds[k];
  b->nfolds = j;
}

static iso_branch *
branch_alloc (size_t cap, size_t ncoef)
{
  iso_branch *b = calloc (1, sizeof *b);
  if (b == NULL)
    return NULL;
  b->ncoef = ncoef;
  b->omega = malloc ((cap + 1) * sizeof *b->omega);
  b->A1 = malloc ((cap + 1) * sizeof *b->A1);
  b->A_sub = malloc ((cap + 1) * sizeof *b->A_sub);
  b->mean = malloc ((cap + 1) * sizeof *b->mean);
  b->stable = malloc ((cap + 1) * sizeof *b->stable);
  b->event = malloc ((cap + 1) * sizeof *b->event);
  b->folds = malloc ((cap + 1) * sizeof *b->folds);
  b->X = malloc ((cap + 1) * ncoef * sizeof *b->X);
  if (!b->omega || !b->A1 || !b->A_sub || !b->mean || !b->stable
      || !b->event || !b->folds || !b->X)
    {
      iso_branch_free (b);
      return NULL;
    }
  return b;
}

/* The status of a part: a stop by the merge watch is a normal end. */
static int
part_status (const iso_frf_result *r, const merge_watch *w)
{
  if (r->status == CONT_ESTOPPED && w->merged)
    return CONT_OK;
  return r->status;
}

int
iso_subharm_trace (iso_subharm *sh, const double Xs0[], double Omega0,
                   int from_type, double from_A1, iso_branch **res)
{
  return iso_subharm_trace_dir (sh, Xs0, Omega0, from_type, from_A1, NULL,
                                NULL, res);
}

int
iso_subharm_trace_dir (iso_subharm *sh, const double Xs0[], double Omega0,
                       int from_type, double from_A1, const double dir[],
                       const double z0[], iso_branch **res)
{
  iso_frf_result *rp[2] = { NULL, NULL };
  merge_watch w;
  iso_branch *b;
  double wb;
  int d, st = CONT_OK, stp;
  if (res)
    *res = NULL;
  if (sh == NULL || Xs0 == NULL || res == NULL)
    return CONT_EINVAL;
  wb = Omega0 / (double) sh->N;
  if (!(wb >= sh->par.omega_start && wb <= sh->par.omega_end))
    return CONT_EINVAL;
  memcpy (sh->xb, Xs0, sh->n * sizeof *sh->xb);
  memcpy (sh->ps, iso_model_p (sh->m), sh->np * sizeof *sh->ps);
  sh->ps[0] = wb;
  w.sh = sh;
  w.ref = sh->xb;
  w.dir = dir;
  w.z0 = z0;
  for (d = 0; d < 2; d++)
    {
      double c;
      w.smax = watch_measure (&w, Xs0, wb, &c);
      (void) c;
      w.merged = 0;
      iso_frf_set_watch (sh->f, watch_merge, &w);
      stp = iso_frf_trace_from (sh->f, sh->ps, sh->xb, wb, d == 0 ? -1 : 1,
                                NULL, NULL, &rp[d]);
      iso_frf_set_watch (sh->f, NULL, NULL);
      if (rp[d] == NULL)
        {
          iso_frf_result_free (rp[0]);
          return stp < 0 ? stp : CONT_ENOMEM;
        }
      stp = part_status (rp[d], &w);
      if (stp != CONT_OK && st == CONT_OK)
        st = stp;
    }
  b = branch_alloc (rp[0]->npoints + rp[1]->npoints, sh->n);
  if (b == NULL)
    st = CONT_ENOMEM;
  else
    {
      b->kind = sh->N == 2 ? ISO_BRANCH_PERIOD2 : ISO_BRANCH_PERIODN;
      b->N = sh->N;
      b->from_type = from_type;
      b->from_omega = Omega0;
      b->from_A1 = from_A1;
      if (branch_append (sh, b, rp[0], 1) != CONT_OK
          || branch_append (sh, b, rp[1], 0) != CONT_OK)
        st = CONT_EMODEL;
      else
        merge_vertices (sh, b);
      b->status = st;
      if (st != CONT_OK)
        snprintf (b->message, sizeof b->message, "%s",
                  rp[0]->status != CONT_OK && !(rp[0]->status == CONT_ESTOPPED)
                      ? rp[0]->message
                      : rp[1]->message);
    }
  iso_frf_result_free (rp[0]);
  iso_frf_result_free (rp[1]);
  *res = b;
  return st;
}

/* ---- small dense linear algebra ---------------------------------------- */

int
iso_branch_lu (size_t n, double A[], size_t piv[])
{
  size_t i, j, k;
  double amax = 0.0, tiny;
  for (i = 0; i < n * n; i++)
    if (fabs (A[i]) > amax)
      amax = fabs (A[i]);
  if (!(amax > 0.0) || !isfinite (amax))
    return CONT_ESING;
  tiny = 1e-14 * amax;
  for (k = 0; k < n; k++)
    {
      size_t p = k;
      for (i = k + 1; i < n; i++)
        if (fabs (A[i * n + k]) > fabs (A[p * n + k]))
          p = i;
      piv[k] = p;
      if (p != k)
        for (j = 0; j < n; j++)
          {
            double t = A[k * n + j];
            A[k * n + j] = A[p * n + j];
            A[p * n + j] = t;
          }
      if (fabs (A[k * n + k]) < tiny)
        A[k * n + k] = A[k * n + k] < 0.0 ? -tiny : tiny;
      for (i = k + 1; i < n; i++)
        {
          double l = A[i * n + k] / A[k * n + k];
          A[i * n + k] = l;
          if (l != 0.0)
            for (j = k + 1; j < n; j++)
              A[i * n + j] -= l * A[k * n + j];
        }
    }
  return CONT_OK;
}

void
iso_branch_lusolve (size_t n, const double A[], const size_t piv[],
                    double b[])
{
  size_t i, j, k;
  for (k = 0; k < n; k++)
    if (piv[k] != k)
      {
        double t = b[k];
        b[k] = b[piv[k]];
        b[piv[k]] = t;
      }
  for (i = 1; i < n; i++)
    for (j = 0; j < i; j++)
      b[i] -= A[i * n + j] * b[j];
  for (i = n; i-- > 0;)
    {
      for (j = i + 1; j < n; j++)
        b[i] -= A[i * n + j] * b[j];
      b[i] /= A[i * n + i];
    }
}
