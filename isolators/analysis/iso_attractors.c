/* isolators/analysis/iso_attractors.c -- the attractor scan
 * (iso_attractors.h; doc/methods.md, "Attractor scan").
 *
 * Part of isocont. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "iso_attractors.h"
#include "iso_branch_internal.h"
#include "td.h"

/* Attractors at one Omega at most (distinct orbits kept). */
#define ATTR_MAX 64
/* Two orbits are one attractor when A1, A_sub and mean agree to this. */
#define ATTR_SAME 1e-4
/* A period-p orbit with less than this share on the Omega/p harmonics is
 * T-periodic. */
#define ATTR_ALIAS 1e-6
/* A state beyond this multiple of the box has left the physical range. */
#define ATTR_ESCAPE 1e6

iso_attractor_opts
iso_attractor_opts_default (void)
{
  iso_attractor_opts o;
  memset (&o, 0, sizeof o);
  o.starts = 40;
  o.seed = 1;
  o.box_q = 1.0;
  o.box_v = 0.0;
  o.max_period = 8;
  o.transient = 200;
  o.max_transient = 3200;
  o.tol = 1e-6;
  o.par = iso_frf_params_default ();
  return o;
}

void
iso_attractor_set_free (iso_attractor_set *s)
{
  size_t i;
  if (s == NULL)
    return;
  for (i = 0; i < s->n; i++)
    free (s->a[i].X);
  free (s->a);
  free (s);
}

/* splitmix64: a uniform number in [-1, 1] from the state *x. */
static double
uniform (unsigned long long *x)
{
  unsigned long long z = (*x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return 2.0 * ((double) (z >> 11) / 9007199254740992.0) - 1.0;
}

/* Largest relative distance of sections per apart among sec[0..M-1]. */
static double
section_gap (const double *sec, size_t M, size_t ny, size_t per)
{
  size_t k, i;
  double d = 0.0;
  for (k = 0; k + per < M; k++)
    {
      double e = 0.0, s = 0.0;
      for (i = 0; i < ny; i++)
        {
          e = fmax (e, fabs (sec[(k + per) * ny + i] - sec[k * ny + i]));
          s = fmax (s, fabs (sec[k * ny + i]));
        }
      d = fmax (d, e / (1.0 + s));
    }
  return d;
}

/* Integrates from y (updated) until the sections repeat: the period, or
 * ISO_ATTR_QUASI / ISO_ATTR_NOT_SETTLED. */
static int
settle (const hb_system *sys, const double p[], double omega, double y[],
        const iso_attractor_opts *o, double *sec)
{
  td_params tp = td_params_default ();
  size_t ny = 2 * sys->ndof, M = 3 * o->max_period + 1, k, i, per;
  size_t done = 0, chunk = o->transient;
  double prev = HUGE_VAL, bound = ATTR_ESCAPE * (1.0 + o->box_q + o->box_v);
  tp.epsabs = 1e-10;
  tp.epsrel = 1e-9;
  for (;;)
    {
      double best = HUGE_VAL;
      if (chunk > 0 && td_integrate (sys, p, omega, y, (double) chunk, &tp)
                           != CONT_OK)
        return ISO_ATTR_NOT_SETTLED;
      done += chunk;
      memcpy (sec, y, ny * sizeof *y);
      for (k = 1; k < M; k++)
        {
          if (td_integrate (sys, p, omega, y, 1.0, &tp) != CONT_OK)
            return ISO_ATTR_NOT_SETTLED;
          memcpy (sec + k * ny, y, ny * sizeof *y);
        }
      done += M - 1;
      for (i = 0; i < ny; i++)
        if (!(fabs (y[i]) < bound))
          return ISO_ATTR_NOT_SETTLED;
      for (per = 1; per <= o->max_period; per++)
        {
          double d = section_gap (sec, M, ny, per);
          if (d <= o->tol)
            return (int) per;
          best = fmin (best, d);
        }
      if (done >= o->max_transient)
        return best < 0.5 * prev ? ISO_ATTR_NOT_SETTLED : ISO_ATTR_QUASI;
      prev = best;
      chunk = done;
    }
}

typedef struct
{
  const iso_model *m;
  const iso_attractor_opts *o;
  iso_frf_params par;
  iso_subharm *sh[65]; /* by period, built when first needed */
  double *ps;
} scan_ctx;

static iso_subharm *
machinery (scan_ctx *c, size_t per, int *st)
{
  if (c->sh[per] == NULL)
    c->sh[per] = iso_subharm_alloc (c->m, per, &c->par, st);
  return c->sh[per];
}

/* The orbit of a start settled with period per from the state y: its
 * harmonics by time integration on the base plan into a->X, the outputs.
 * Returns CONT_OK or an error. */
static int
describe (scan_ctx *c, size_t per, double omega, const double y[],
          iso_attractor *a)
{
  int st = CONT_OK;
  iso_subharm *sh = machinery (c, per, &st);
  const iso_model *ms;
  double yy[64];
  size_t ny;
  if (sh == NULL)
    return st;
  ms = iso_subharm_model (sh);
  ny = iso_model_nstate (ms);
  if (ny > 64)
    return CONT_EINVAL;
  memcpy (yy, y, ny * sizeof *y);
  a->ncoef = iso_subharm_n (sh);
  a->X = malloc (a->ncoef * sizeof *a->X);
  if (a->X == NULL)
    return CONT_ENOMEM;
  memcpy (c->ps, iso_model_p (c->m), iso_model_np (c->m) * sizeof *c->ps);
  c->ps[0] = omega / (double) per;
  st = iso_model_integrate (ms, c->ps, iso_subharm_plan (sh), yy, a->X);
  if (st == CONT_OK)
    st = iso_subharm_output (sh, a->X, omega, &a->A1, &a->A_sub, &a->mean);
  return st;
}

/* The share of the orbit a->X on the harmonics of Omega / p that are not
 * harmonics of Omega (its period-p content). */
static double
period_content (scan_ctx *c, const iso_attractor *a)
{
  iso_subharm *sh = c->sh[a->period];
  double all = 0.0;
  size_t i;
  for (i = 0; i < a->ncoef; i++)
    all += a->X[i] * a->X[i];
  return all > 0.0 ? iso_subharm_content (sh, a->X, NULL, NULL) / sqrt (all)
                   : 0.0;
}

/* Newton on the harmonic balance from the integrated orbit, then Hill. */
static void
refine (scan_ctx *c, iso_attractor *a)
{
  int st = CONT_OK;
  iso_subharm *sh = machinery (c, (size_t) a->period, &st);
  double *X;
  iso_output out;
  a->stable = -1;
  if (sh == NULL || a->X == NULL
      || (X = malloc (a->ncoef * sizeof *X)) == NULL)
    return;
  memcpy (X, a->X, a->ncoef * sizeof *X);
  memcpy (c->ps, iso_model_p (c->m), iso_model_np (c->m) * sizeof *c->ps);
  c->ps[0] = a->omega / (double) a->period;
  if (iso_frf_solve (iso_subharm_frf (sh), c->ps, X) == CONT_OK
      && iso_frf_point (iso_subharm_frf (sh), X, c->ps, &out, &a->stable)
             == CONT_OK)
    {
      memcpy (a->X, X, a->ncoef * sizeof *X);
      a->refined = 1;
      iso_subharm_output (sh, a->X, a->omega, &a->A1, &a->A_sub, &a->mean);
    }
  free (X);
}

/* a, b agree relative to themselves or to the orbit's size scale. */
static int
same (double a, double b, double scale)
{
  return fabs (a - b) <= ATTR_SAME * (fabs (a) + fabs (b)) + 1e-6 * scale;
}

/* Adds one start's outcome to the set (a new attractor or a count). */
static int
record (iso_attractor_set *s, const iso_attractor *a)
{
  size_t i;
  for (i = 0; i < s->n; i++)
    {
      iso_attractor *b = &s->a[i];
      double sc = 1.0 + fabs (a->A1) + fabs (a->A_sub);
      if (b->period == a->period
          && (a->period < 1
              || (same (b->A1, a->A1, sc) && same (b->A_sub, a->A_sub, sc)
                  && same (b->mean, a->mean, sc))))
        {
          b->count++;
          free (a->X);
          return CONT_OK;
        }
    }
  if (s->n >= ATTR_MAX)
    {
      free (a->X);
      return CONT_OK;
    }
  s->a[s->n++] = *a;
  return CONT_OK;
}

static int
order (const void *pa, const void *pb)
{
  const iso_attractor *a = pa, *b = pb;
  int ka = a->period >= 1 ? a->period : 1000 - a->period;
  int kb = b->period >= 1 ? b->period : 1000 - b->period;
  if (ka != kb)
    return ka < kb ? -1 : 1;
  return a->count > b->count ? -1 : a->count < b->count;
}

/* Scans the starts into s. */
static int
scan_starts (scan_ctx *c, double omega, iso_attractor_set *s)
{
  const hb_system *sys = iso_model_system (c->m);
  const iso_attractor_opts *o = c->o;
  size_t ny = 2 * sys->ndof, M = 3 * o->max_period + 1, j, i;
  unsigned long long rng = (unsigned long long) o->seed * 0x2545F4914F6CDD1DULL;
  double bv = o->box_v > 0.0 ? o->box_v : o->box_q * omega;
  double *y = malloc (ny * sizeof *y), *sec = malloc (M * ny * sizeof *sec);
  int st = (y && sec) ? CONT_OK : CONT_ENOMEM;
  memcpy (c->ps, iso_model_p (c->m), iso_model_np (c->m) * sizeof *c->ps);
  for (j = 0; st == CONT_OK && j < o->starts; j++)
    {
      iso_attractor a;
      memset (&a, 0, sizeof a);
      for (i = 0; i < sys->ndof; i++)
        y[i] = o->box_q * uniform (&rng);
      for (i = 0; i < sys->ndof; i++)
        y[sys->ndof + i] = bv * uniform (&rng);
      c->ps[0] = omega;
      a.omega = omega;
      a.count = 1;
      a.stable = -1;
      a.A1 = a.A_sub = a.mean = NAN;
      a.period = settle (sys, c->ps, omega, y, o, sec);
      if (a.period >= 1)
        {
          int ds = describe (c, (size_t) a.period, omega, y, &a);
          if (ds == CONT_OK && a.period > 1
              && period_content (c, &a) < ATTR_ALIAS)
            {
              /* a transient decaying like (-1)^k repeats after 2 T before
               * it repeats after T: no Omega/p part, the orbit has period 1 */
              free (a.X);
              a.X = NULL;
              a.period = 1;
              ds = describe (c, 1, omega, y, &a);
            }
          if (ds != CONT_OK)
            {
              free (a.X);
              a.X = NULL;
              a.A1 = a.A_sub = a.mean = NAN;
              a.period = ISO_ATTR_NOT_SETTLED;
            }
          else
            refine (c, &a);
        }
      st = record (s, &a);
    }
  free (y);
  free (sec);
  return st;
}

int
iso_attractors_scan (const iso_model *m, double omega,
                     const iso_attractor_opts *o, iso_attractor_set **res)
{
  iso_attractor_opts def = iso_attractor_opts_default ();
  const hb_system *sys = iso_model_system (m);
  iso_attractor_set *s;
  scan_ctx c;
  size_t i;
  int st;
  if (res)
    *res = NULL;
  if (o == NULL)
    o = &def;
  if (m == NULL || sys == NULL || res == NULL || !(omega > 0.0)
      || !isfinite (omega) || o->starts == 0 || o->max_period == 0
      || o->max_period > 64 || !(o->box_q > 0.0) || !(o->tol > 0.0))
    return CONT_EINVAL;
  if (sys->fdres != NULL || sys->force_jac == HB_JAC_DENSE)
    return CONT_ENOTSUP;
  memset (&c, 0, sizeof c);
  c.m = m;
  c.o = o;
  c.par = o->par;
  if (!(c.par.omega_start < omega && c.par.omega_end > omega))
    {
      c.par.omega_start = 0.5 * omega;
      c.par.omega_end = 2.0 * omega;
    }
  c.ps = malloc (iso_model_np (m) * sizeof *c.ps);
  s = calloc (1, sizeof *s);
  if (s)
    s->a = calloc (ATTR_MAX, sizeof *s->a);
  st = (c.ps && s && s->a) ? CONT_OK : CONT_ENOMEM;
  if (st == CONT_OK)
    st = scan_starts (&c, omega, s);
  if (st == CONT_OK)
    {
      s->starts = o->starts;
      for (i = 0; i < s->n; i++)
        {
          s->a[i].basin = (double) s->a[i].count / (double) o->starts;
        }
      qsort (s->a, s->n, sizeof *s->a, order);
      *res = s;
    }
  else
    iso_attractor_set_free (s);
  for (i = 0; i <= 64; i++)
    iso_subharm_free (c.sh[i]);
  free (c.ps);
  return st;
}
