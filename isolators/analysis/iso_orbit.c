/* isolators/analysis/iso_orbit.c -- the periodic solutions of a model at one
 * frequency and their time histories (iso_cont.h; doc/methods.md,
 * "Orbits at one frequency").
 *
 * Part of isocont. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_cont.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Two solutions closer than this (max |dX| relative to 1 + max |X|) are
 * one. */
#define ORBIT_SAME_TOL 1e-7

void
iso_orbit_set_free (iso_orbit_set *s)
{
  if (s == NULL)
    return;
  free (s->X);
  free (s->A1);
  free (s->xmax);
  free (s->stable);
  free (s->p);
  free (s);
}

void
iso_orbit_time_free (iso_orbit_time *o)
{
  if (o == NULL)
    return;
  free (o->theta);
  free (o->t);
  free (o->q);
  free (o->v);
  free (o->f);
  free (o);
}

/* 1 if x equals one of the solutions of s. */
static int
orbit_known (const iso_orbit_set *s, const double x[])
{
  size_t k, i;
  for (k = 0; k < s->nsol; k++)
    {
      double d = 0, a = 0;
      for (i = 0; i < s->n; i++)
        {
          d = fmax (d, fabs (x[i] - s->X[k * s->n + i]));
          a = fmax (a, fabs (x[i]));
        }
      if (d <= ORBIT_SAME_TOL * (1.0 + a))
        return 1;
    }
  return 0;
}

/* Adds x (a solution at s->p) with its output and stability.  Returns 0
 * or -1 (no memory). */
static int
orbit_add (iso_orbit_set *s, iso_frf *f, const double x[])
{
  iso_output o;
  int stable = -1;
  size_t k = s->nsol;
  void *a;
  if (iso_frf_point (f, x, s->p, &o, &stable) != CONT_OK)
    return 0; /* not a usable solution */
  if ((a = realloc (s->X, (k + 1) * s->n * sizeof *s->X)) == NULL)
    return -1;
  s->X = a;
  if ((a = realloc (s->A1, (k + 1) * sizeof *s->A1)) == NULL)
    return -1;
  s->A1 = a;
  if ((a = realloc (s->xmax, (k + 1) * sizeof *s->xmax)) == NULL)
    return -1;
  s->xmax = a;
  if ((a = realloc (s->stable, (k + 1) * sizeof *s->stable)) == NULL)
    return -1;
  s->stable = a;
  memcpy (s->X + k * s->n, x, s->n * sizeof *x);
  s->A1[k] = o.A1;
  s->xmax[k] = o.xmax;
  s->stable[k] = stable;
  s->nsol++;
  return 0;
}

/* Sorts the solutions of s by A1 (insertion sort: a few solutions). */
static void
orbit_sort (iso_orbit_set *s, double *tmp)
{
  size_t i, j;
  for (i = 1; i < s->nsol; i++)
    for (j = i; j > 0 && s->A1[j] < s->A1[j - 1]; j--)
      {
        double a = s->A1[j], x = s->xmax[j];
        int st = s->stable[j];
        memcpy (tmp, s->X + j * s->n, s->n * sizeof *tmp);
        memcpy (s->X + j * s->n, s->X + (j - 1) * s->n, s->n * sizeof *tmp);
        memcpy (s->X + (j - 1) * s->n, tmp, s->n * sizeof *tmp);
        s->A1[j] = s->A1[j - 1];
        s->xmax[j] = s->xmax[j - 1];
        s->stable[j] = s->stable[j - 1];
        s->A1[j - 1] = a;
        s->xmax[j - 1] = x;
        s->stable[j - 1] = st;
      }
}

/* The cuts of the FRF r at omega, polished and added to s. */
static int
orbit_cuts (iso_orbit_set *s, iso_frf *f, const iso_frf_result *r,
            double *x)
{
  size_t i, j, n = s->n;
  for (i = 0; i + 1 < r->npoints; i++)
    {
      double d0 = r->omega[i] - s->omega, d1 = r->omega[i + 1] - s->omega, u;
      if (d0 * d1 > 0 || (r->segment && r->segment[i] != r->segment[i + 1])
          || d0 == d1)
        continue;
      u = d0 / (d0 - d1);
      for (j = 0; j < n; j++)
        x[j] = (1 - u) * r->X[i * n + j] + u * r->X[(i + 1) * n + j];
      if (iso_frf_solve (f, s->p, x) != CONT_OK || orbit_known (s, x))
        continue;
      if (orbit_add (s, f, x) != 0)
        return CONT_ENOMEM;
    }
  return CONT_OK;
}

int
iso_orbit_find (const iso_model *m, const iso_frf_params *par, double omega,
                iso_orbit_set **res)
{
  iso_frf_params P = par ? *par : iso_frf_params_default ();
  iso_frf_cover_opts co = iso_frf_cover_default ();
  iso_frf_result *r = NULL;
  iso_orbit_set *s;
  iso_frf *f;
  double *x;
  int st;
  if (res == NULL)
    return CONT_EINVAL;
  *res = NULL;
  if (m == NULL || !(omega > P.omega_start) || !(omega < P.omega_end))
    return CONT_EINVAL;
  P.store_coeffs = 1;
  co.hconv = 0;
  f = iso_frf_alloc (m, &P, &st);
  if (f == NULL)
    return st;
  s = calloc (1, sizeof *s);
  x = calloc (iso_frf_n (f), sizeof *x);
  if (s == NULL || x == NULL
      || (s->p = calloc (iso_model_np (m), sizeof *s->p)) == NULL)
    {
      free (s);
      free (x);
      iso_frf_free (f);
      return CONT_ENOMEM;
    }
  *res = s;
  s->n = iso_frf_n (f);
  s->nh = P.nh;
  s->flags = hb_plan_flags (iso_frf_plan (f));
  s->omega = omega;
  s->np = iso_model_np (m);
  memcpy (s->p, iso_model_p (m), s->np * sizeof *s->p);
  s->p[0] = omega;
  st = iso_frf_cover (m, &P, &co, NULL, NULL, &r);
  s->status = st;
  if (r != NULL && r->message[0])
    snprintf (s->message, sizeof s->message, "%s", r->message);
  if (r != NULL && orbit_cuts (s, f, r, x) != CONT_OK)
    st = s->status = CONT_ENOMEM;
  orbit_sort (s, x);
  iso_frf_result_free (r);
  iso_frf_free (f);
  free (x);
  return st;
}

/* The nonlinear force of every DOF at the samples of hp into o->f. */
static int
orbit_force (const hb_system *sys, const hb_plan *hp, const double X[],
             const double p[], iso_orbit_time *o)
{
  size_t nt = o->nt, nd = o->ndof, j, n = hb_plan_size (hp);
  int st = 0;
  memset (o->f, 0, nt * nd * sizeof *o->f);
  if (sys->force != NULL)
    st = sys->force (nd, nt, o->theta, o->q, o->v, sys->np, p, o->f, NULL,
                     NULL, sys->params);
  if (st == 0 && sys->fdres != NULL)
    {
      double *F = calloc (n + nt * nd, sizeof *F), *g = F + n;
      if (F == NULL)
        return CONT_ENOMEM;
      st = sys->fdres (hp, X, p[sys->iomega], sys->np, p, F, NULL,
                       sys->params);
      if (st == 0)
        hb_to_time (hp, F, g, NULL);
      for (j = 0; st == 0 && j < nt * nd; j++)
        o->f[j] += g[j];
      free (F);
    }
  return st == 0 ? CONT_OK : (st < 0 ? CONT_EMODEL : CONT_EINVAL);
}

int
iso_orbit_time_of (const iso_model *m, const iso_orbit_set *s, size_t k,
                   size_t nt, iso_orbit_time **out)
{
  const hb_system *sys = iso_model_system (m);
  iso_orbit_time *o;
  hb_plan *hp;
  size_t j, nd;
  int st;
  if (out == NULL)
    return CONT_EINVAL;
  *out = NULL;
  if (sys == NULL || s == NULL || k >= s->nsol)
    return CONT_EINVAL;
  if (nt == 0)
    nt = 256;
  hp = hb_plan_alloc (sys->ndof, s->nh, nt, s->flags, &st);
  if (hp == NULL)
    return st;
  if (hb_plan_size (hp) != s->n)
    {
      hb_plan_free (hp);
      return CONT_EINVAL;
    }
  nd = sys->ndof;
  o = calloc (1, sizeof *o);
  if (o == NULL)
    {
      hb_plan_free (hp);
      return CONT_ENOMEM;
    }
  o->nt = nt;
  o->ndof = nd;
  o->theta = malloc (nt * sizeof *o->theta);
  o->t = malloc (nt * sizeof *o->t);
  o->q = malloc (nt * nd * sizeof *o->q);
  o->v = malloc (nt * nd * sizeof *o->v);
  o->f = malloc (nt * nd * sizeof *o->f);
  if (!o->theta || !o->t || !o->q || !o->v || !o->f)
    {
      iso_orbit_time_free (o);
      hb_plan_free (hp);
      return CONT_ENOMEM;
    }
  for (j = 0; j < nt; j++)
    {
      o->theta[j] = 2 * M_PI * (double) j / (double) nt;
      o->t[j] = o->theta[j] / s->omega;
    }
  hb_to_time (hp, s->X + k * s->n, o->q, o->v);
  for (j = 0; j < nt * nd; j++)
    o->v[j] *= s->omega;
  st = orbit_force (sys, hp, s->X + k * s->n, s->p, o);
  hb_plan_free (hp);
  if (st != CONT_OK)
    {
      iso_orbit_time_free (o);
      return st;
    }
  *out = o;
  return CONT_OK;
}
