/* optim/opt_archive.c -- the archive of evaluated designs, one per
 * excitation level: the solutions at the range start, at the peak and at
 * the point frequencies of every design, warm starts for the designs
 * evaluated later (nearest in normalised coordinates). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "opt_internal.h"

static void
entry_free (arc_entry *e)
{
  free (e->t);
  free (e->xs);
  free (e->xp);
  free (e->has_pt);
  free (e->xpt);
}

void
opt_archive_clear (archive *a)
{
  size_t i;
  if (a == NULL)
    return;
  for (i = 0; i < a->n; i++)
    entry_free (&a->e[i]);
  a->n = 0;
}

double
opt_dist2 (const opt_problem *op, const double a[], const double b[])
{
  double d = 0;
  size_t i;
  for (i = 0; i < op->nvar; i++)
    d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

arc_entry *
opt_arc_nearest (opt_problem *op, size_t l, const double t[], int what,
                 size_t ipf)
{
  archive *a = &op->arc[l];
  arc_entry *best = NULL;
  double bd = HUGE_VAL;
  size_t i;
  for (i = 0; i < a->n; i++)
    {
      arc_entry *e = &a->e[i];
      double d;
      if ((what == 0 && !e->has_start) || (what == 1 && !e->peak_ok)
          || (what == 2 && !e->has_pt[ipf]))
        continue;
      d = opt_dist2 (op, t, e->t);
      if (d < bd)
        bd = d, best = e;
    }
  return best;
}

arc_entry *
opt_arc_new (opt_problem *op, size_t l, const double t[])
{
  archive *a = &op->arc[l];
  arc_entry *e;
  size_t npf = op->pf.n ? op->pf.n : 1;
  if (a->n == a->cap)
    {
      size_t cap = a->cap ? 2 * a->cap : 32;
      void *p = realloc (a->e, cap * sizeof *a->e);
      if (p == NULL)
        return NULL;
      a->e = p;
      a->cap = cap;
    }
  e = &a->e[a->n];
  memset (e, 0, sizeof *e);
  e->t = malloc (op->nvar * sizeof *e->t);
  e->xs = calloc (op->n, sizeof *e->xs);
  e->xp = calloc (op->n, sizeof *e->xp);
  e->has_pt = calloc (npf, sizeof *e->has_pt);
  e->xpt = calloc (npf * op->n, sizeof *e->xpt);
  if (!e->t || !e->xs || !e->xp || !e->has_pt || !e->xpt)
    {
      entry_free (e);
      return NULL;
    }
  memcpy (e->t, t, op->nvar * sizeof *t);
  a->n++;
  return e;
}
