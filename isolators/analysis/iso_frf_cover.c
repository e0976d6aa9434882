/* isolators/analysis/iso_frf_cover.c -- an FRF that covers its range
 * (see iso_frf.h, iso_frf_cover; doc/methods.md, "Coverage of the range").
 *
 * Part of isocont.  Traces parts with iso_frf_trace_from until every
 * Omega of [omega_start, omega_end] has a traced solution:
 *   1. from omega_start going up (the trace of iso_frf_trace);
 *   2. from omega_end going down, when no part reaches omega_end, or when
 *      the parts leave there on a solution other than the one Newton finds
 *      from rest (a coexisting lower branch);
 *   3. from the middle of an interval no part reaches, both ways.
 * A start Newton misses comes from iso_frf_start_level.  While a part is
 * traced, its points are compared with the parts before (in the plane
 * (Omega / range, A1 / A1 scale)): two consecutive points on one of them
 * end it (joined), two on its own earlier points end it (closed loop). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "iso_frf.h"
#include "iso_frf_checks.h"

/* Distance (normalised plane) below which a point lies on a traced part. */
#define CV_JOIN_TOL 3e-3
/* Consecutive points on a part that make a join. */
#define CV_JOIN_RUN 2
/* A trace's first points are never compared (they leave its start). */
#define CV_SKIP 4
/* An interior start's trace closes when back at its start after at least
 * this path length (normalised). */
#define CV_SELF_PATH (20 * CV_JOIN_TOL)
#define M_PI_CV 3.14159265358979323846
/* Parts at most (two pieces of an interior start count once). */
#define CV_MAX_PIECES 16

enum
{
  CV_WHY_NONE = 0,
  CV_WHY_USER,
  CV_WHY_JOIN,
  CV_WHY_CLOSED
};

/* One trace (piece) of a part. */
typedef struct
{
  iso_frf_result *r;
  int why, join; /* how it ended when the watcher stopped it */
  int level;     /* its start came from iso_frf_start_level */
  int st;        /* the trace's status */
} cv_piece;

/* A part: one piece, or an interior start's down piece (reversed) and up
 * piece. */
typedef struct
{
  cv_piece up, down; /* down.r NULL for a one-piece part */
  double lo, hi;
} cv_part;

typedef struct
{
  iso_frf_progress_fn user;
  void *udata;
  size_t offset;
  const cv_part *parts;
  size_t nparts;
  double wspan, ascale;
  int interior;     /* the trace starts inside the range */
  size_t seen;      /* points of the trace looked at */
  double path;      /* its path length (normalised) */
  int why, join, run, selfrun, runpart;
} cv_watch;

static double
cv_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

iso_frf_cover_opts
iso_frf_cover_default (void)
{
  iso_frf_cover_opts o;
  memset (&o, 0, sizeof o);
  o.cover = 1;
  o.max_parts = 6;
  o.level_start = 1;
  o.hconv = 1;
  o.hconv_tol = 1e-6;
  o.hconv_hmax = 64;
  o.hconv_budget = 1.0;
  return o;
}

const char *
iso_frf_end_name (int end)
{
  static const char *const names[] = { "range start", "range end", "joined",
                                       "closed loop", "failed",
                                       "point budget", "stopped" };
  return (end >= 0 && end <= ISO_FRF_END_STOPPED) ? names[end] : "unknown";
}

/* ---- the watcher (of every piece) ---------------------------------------
 * A point is (Omega / range, A1 cos phi / A1 scale, A1 sin phi / A1 scale):
 * the first harmonic as a phasor, so branches that meet in (Omega, A1)
 * near a sharp resonance (upper and middle, phases apart) stay apart. */

static void
cv_coord (const cv_watch *c, double w, double a, double ph, double y[3])
{
  double t = ph * (M_PI_CV / 180.0);
  y[0] = w / c->wspan;
  y[1] = isfinite (t) ? a * cos (t) / c->ascale : a / c->ascale;
  y[2] = isfinite (t) ? a * sin (t) / c->ascale : 0.0;
}

/* Squared distance of y to the chord u-v. */
static double
cv_dist2 (const double y[3], const double u[3], const double v[3])
{
  double d[3], e[3], l2 = 0.0, t = 0.0, s = 0.0;
  int i;
  for (i = 0; i < 3; i++)
    {
      d[i] = v[i] - u[i];
      e[i] = y[i] - u[i];
      l2 += d[i] * d[i];
      t += d[i] * e[i];
    }
  t = l2 > 0 ? t / l2 : 0.0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  for (i = 0; i < 3; i++)
    s += (e[i] - t * d[i]) * (e[i] - t * d[i]);
  return s;
}

/* 1 if y lies on the polyline of points 0 .. n-1 of r. */
static int
cv_on_line (const cv_watch *c, const iso_frf_result *r, size_t n,
            const double y[3])
{
  double u[3], v[3], tol2 = CV_JOIN_TOL * CV_JOIN_TOL;
  size_t k;
  if (n == 0)
    return 0;
  cv_coord (c, r->omega[0], r->A1[0], r->phase_deg[0], u);
  if (n == 1)
    return cv_dist2 (y, u, u) <= tol2;
  for (k = 1; k < n; k++)
    {
      cv_coord (c, r->omega[k], r->A1[k], r->phase_deg[k], v);
      if (cv_dist2 (y, u, v) <= tol2)
        return 1;
      memcpy (u, v, sizeof u);
    }
  return 0;
}

/* The traced part y lies on, or -1. */
static int
cv_on_parts (const cv_watch *c, const double y[3])
{
  size_t k;
  for (k = 0; k < c->nparts; k++)
    {
      const cv_part *P = &c->parts[k];
      if ((P->up.r && cv_on_line (c, P->up.r, P->up.r->npoints, y))
          || (P->down.r && cv_on_line (c, P->down.r, P->down.r->npoints, y)))
        return (int) k;
    }
  return -1;
}

/* The user's progress, with the points of the parts before counted. */
static int
cv_progress (size_t np, double w, double a, void *data)
{
  cv_watch *c = data;
  if (c->user && c->user (c->offset + np, w, a, c->udata))
    {
      c->why = CV_WHY_USER;
      return 1;
    }
  return 0;
}

static int
cv_watch_fn (const iso_frf_result *r, void *data)
{
  cv_watch *c = data;
  size_t k = r->npoints - 1;
  double y[3], q[3];
  int j;
  if (r->npoints <= c->seen)
    return 0; /* the same point again (a duplicate event) */
  c->seen = r->npoints;
  if (fabs (r->A1[k]) > c->ascale)
    c->ascale = fabs (r->A1[k]);
  cv_coord (c, r->omega[k], r->A1[k], r->phase_deg[k], y);
  if (k > 0)
    {
      cv_coord (c, r->omega[k - 1], r->A1[k - 1], r->phase_deg[k - 1], q);
      c->path += sqrt (cv_dist2 (y, q, q));
    }
  if (k < CV_SKIP)
    return 0;
  j = cv_on_parts (c, y);
  c->run = (j >= 0 && (c->run == 0 || j == c->runpart)) ? c->run + 1 : 0;
  c->runpart = j;
  if (c->run >= CV_JOIN_RUN)
    {
      c->why = CV_WHY_JOIN;
      c->join = j;
      return 1;
    }
  /* an interior start: back at its own start (a closed loop) */
  c->selfrun = (c->interior && c->path > CV_SELF_PATH
                && cv_on_line (c, r, 2, y))
                   ? c->selfrun + 1
                   : 0;
  if (c->selfrun >= CV_JOIN_RUN)
    {
      c->why = CV_WHY_CLOSED;
      return 1;
    }
  return 0;
}

/* ---- pieces -------------------------------------------------------------- */

typedef struct
{
  const iso_model *m;
  const iso_frf_params *par;
  const iso_frf_cover_opts *o;
  iso_frf *f;
  double *p, *X, *Xs; /* parameter vector, a start, its copy */
  size_t n;
  cv_watch w;
  cv_part parts[CV_MAX_PIECES];
  size_t nparts, ntraces, total;
  int terminal; /* a stop that ends the covering (user, budget, memory) */
} cv_run;

/* A solution at Omega = w into c->X: Newton from rest, or (first, if
 * level_first) the level continuation.  *level = 1 when that gave it.
 * Returns CONT_OK or the failure. */
static int
cv_solve_at (cv_run *c, double w, int level_first, int *level)
{
  int st = CONT_ENOCONV, pass;
  c->p[0] = w;
  *level = 0;
  for (pass = 0; pass < 2; pass++)
    {
      int use_level = (pass == 0) == (level_first != 0);
      if (use_level && !c->o->level_start)
        continue;
      if (use_level)
        st = iso_frf_start_level (c->f, c->par, c->p, c->X);
      else
        {
          memset (c->X, 0, c->n * sizeof *c->X);
          st = iso_frf_solve (c->f, c->p, c->X);
        }
      if (st == CONT_OK)
        {
          *level = use_level;
          return CONT_OK;
        }
      if (st == CONT_EMODEL || st == CONT_ENOMEM)
        return st;
    }
  return st;
}

/* Resets the watcher for a new trace. */
static void
cv_watch_reset (cv_run *c, iso_frf_progress_fn progress, void *data)
{
  c->w.user = progress;
  c->w.udata = data;
  c->w.offset = c->total;
  c->w.parts = c->parts;
  c->w.nparts = c->nparts;
  c->w.interior = c->p[0] > c->par->omega_start
                  && c->p[0] < c->par->omega_end;
  c->w.seen = 0;
  c->w.path = 0.0;
  c->w.why = CV_WHY_NONE;
  c->w.join = -1;
  c->w.run = c->w.selfrun = 0;
  c->w.runpart = -1;
}

/* Traces a piece from w in direction dir, from X0 (NULL: Newton from rest,
 * then the level continuation if that fails), watched against the parts
 * so far.  Returns the trace status; pc->r is set unless out of memory. */
static int
cv_piece_trace (cv_run *c, cv_piece *pc, double w, int dir, const double *X0,
                iso_frf_progress_fn progress, void *data)
{
  int st;
  memset (pc, 0, sizeof *pc);
  pc->join = -1;
  c->p[0] = w;
  cv_watch_reset (c, progress, data);
  st = iso_frf_trace_from (c->f, c->p, X0, w, dir, cv_progress, &c->w,
                           &pc->r);
  c->ntraces++;
  if (pc->r != NULL && pc->r->npoints == 0 && X0 == NULL
      && c->o->level_start && st != CONT_EMODEL && st != CONT_ENOMEM
      && iso_frf_start_level (c->f, c->par, c->p, c->X) == CONT_OK)
    {
      /* no start from rest: the level continuation gave one */
      iso_frf_result_free (pc->r);
      pc->r = NULL;
      pc->level = 1;
      cv_watch_reset (c, progress, data);
      st = iso_frf_trace_from (c->f, c->p, c->X, w, dir, cv_progress, &c->w,
                               &pc->r);
      c->ntraces++;
    }
  pc->why = c->w.why;
  pc->join = c->w.join;
  pc->st = st;
  if (pc->r)
    c->total += pc->r->npoints;
  if (pc->why == CV_WHY_USER || st == CONT_EMAXITER || st == CONT_ENOMEM
      || st == CONT_EMODEL || (st == CONT_ESTOPPED && pc->why == CV_WHY_NONE))
    c->terminal = st == CONT_OK ? CONT_ESTOPPED : st;
  return st;
}

/* Omega span of a part's pieces. */
static void
cv_span (cv_part *P)
{
  const cv_piece *pcs[2];
  size_t i, k;
  P->lo = HUGE_VAL;
  P->hi = -HUGE_VAL;
  pcs[0] = &P->up;
  pcs[1] = &P->down;
  for (k = 0; k < 2; k++)
    if (pcs[k]->r)
      for (i = 0; i < pcs[k]->r->npoints; i++)
        {
          double w = pcs[k]->r->omega[i];
          if (w < P->lo)
            P->lo = w;
          if (w > P->hi)
            P->hi = w;
        }
}

/* The first Omega interval (g0, g1) of the range no part reaches.
 * Returns 1 if there is one. */
static int
cv_gap (const cv_run *c, double *g0, double *g1)
{
  double a = c->par->omega_start, b = c->par->omega_end;
  double tol = 1e-8 * (b - a), reach = a;
  int moved = 1;
  /* sweep: extend the reached prefix [a, reach] by any part starting in it */
  while (moved)
    {
      size_t k;
      moved = 0;
      for (k = 0; k < c->nparts; k++)
        if (c->parts[k].lo <= reach + tol && c->parts[k].hi > reach + tol)
          {
            reach = c->parts[k].hi;
            moved = 1;
          }
    }
  if (reach >= b - tol)
    return 0;
  {
    double next = b;
    size_t k;
    for (k = 0; k < c->nparts; k++)
      if (c->parts[k].lo > reach + tol && c->parts[k].lo < next)
        next = c->parts[k].lo;
    *g0 = reach;
    *g1 = next;
  }
  return 1;
}

/* 1 if a point of the parts at Omega = w has amplitude A1 (a solution at
 * omega_end already traced). */
static int
cv_traced_at (const cv_run *c, double w, double A1)
{
  size_t k, i;
  double tolw = 1e-8 * (1.0 + fabs (w));
  for (k = 0; k < c->nparts; k++)
    {
      const cv_piece *pcs[2] = { &c->parts[k].up, &c->parts[k].down };
      size_t j;
      for (j = 0; j < 2; j++)
        if (pcs[j]->r)
          for (i = 0; i < pcs[j]->r->npoints; i++)
            if (fabs (pcs[j]->r->omega[i] - w) <= tolw
                && fabs (pcs[j]->r->A1[i] - A1) <= 1e-6 * (1.0 + fabs (A1)))
              return 1;
    }
  return 0;
}

/* Adds a part from w in direction dir (0: both ways), from the start X0
 * (NULL: found at w).  Returns CONT_OK, or the failure (nothing added
 * when no piece has points). */
static int
cv_add_part (cv_run *c, double w, int dir, const double *X0, int level,
             iso_frf_progress_fn progress, void *data)
{
  cv_part *P = &c->parts[c->nparts];
  int st;
  memset (P, 0, sizeof *P);
  st = cv_piece_trace (c, &P->up, w, dir ? dir : +1, X0, progress, data);
  P->up.level |= level;
  if (P->up.r == NULL)
    return CONT_ENOMEM;
  if (P->up.r->npoints == 0)
    {
      iso_frf_result_free (P->up.r);
      P->up.r = NULL;
      return st == CONT_OK ? CONT_ENOCONV : st;
    }
  if (dir == 0 && !c->terminal && P->up.why != CV_WHY_CLOSED)
    {
      /* the down piece starts where the up piece did */
      (void) cv_piece_trace (c, &P->down, w, -1, X0, progress, data);
      if (P->down.r && P->down.r->npoints == 0)
        {
          iso_frf_result_free (P->down.r);
          P->down.r = NULL;
        }
    }
  cv_span (P);
  c->nparts++;
  return CONT_OK;
}

/* One more part for the coverage.  Returns 1 when one was added, 0 when
 * nothing remains to trace (or nothing could be started: *fail says). */
static int
cv_next (cv_run *c, int *bchecked, int *fail, iso_frf_progress_fn progress,
         void *data)
{
  double a = c->par->omega_start, b = c->par->omega_end, g0, g1;
  int level = 0, st;
  size_t k;
  int reaches_b = 0;
  for (k = 0; k < c->nparts; k++)
    if (c->parts[k].hi >= b - 1e-8 * (b - a))
      reaches_b = 1;
  if (!reaches_b && !*bchecked)
    {
      *bchecked = 1;
      st = cv_add_part (c, b, -1, NULL, 0, progress, data);
      if (st != CONT_OK)
        *fail = st;
      return st == CONT_OK;
    }
  if (cv_gap (c, &g0, &g1))
    {
      double w = (g0 <= a) ? a : 0.5 * (g0 + g1);
      st = cv_solve_at (c, w, 1, &level);
      if (st == CONT_OK)
        {
          memcpy (c->Xs, c->X, c->n * sizeof *c->X);
          st = cv_add_part (c, w, w <= a ? +1 : 0, c->Xs, level, progress,
                            data);
        }
      if (st != CONT_OK)
        *fail = st;
      return st == CONT_OK;
    }
  if (!*bchecked)
    {
      iso_output out;
      *bchecked = 1;
      if (cv_solve_at (c, b, 0, &level) != CONT_OK
          || iso_frf_point (c->f, c->X, c->p, &out, NULL) != CONT_OK
          || cv_traced_at (c, b, out.A1))
        return 0;
      memcpy (c->Xs, c->X, c->n * sizeof *c->X);
      st = cv_add_part (c, b, -1, c->Xs, level, progress, data);
      if (st != CONT_OK)
        *fail = st;
      return st == CONT_OK;
    }
  return 0;
}

/* ---- merging the parts ---------------------------------------------------- */

/* How the last point of a piece ended. */
static int
cv_end (const cv_run *c, const cv_piece *pc)
{
  double a = c->par->omega_start, b = c->par->omega_end, w;
  if (pc->why == CV_WHY_JOIN)
    return ISO_FRF_END_JOINED;
  if (pc->why == CV_WHY_CLOSED)
    return ISO_FRF_END_CLOSED;
  if (pc->why == CV_WHY_USER || pc->st == CONT_ESTOPPED)
    return ISO_FRF_END_STOPPED;
  if (pc->st == CONT_EMAXITER)
    return ISO_FRF_END_BUDGET;
  if (pc->st != CONT_OK)
    return ISO_FRF_END_FAILED;
  w = pc->r->omega[pc->r->npoints - 1];
  return fabs (w - a) < fabs (w - b) ? ISO_FRF_END_LOW : ISO_FRF_END_HIGH;
}

/* The segment entry of part k (its points from first). */
static void
cv_segment (const cv_run *c, size_t k, size_t first, iso_frf_segment *g)
{
  const cv_part *P = &c->parts[k];
  const cv_piece *up = &P->up, *dn = &P->down;
  double a = c->par->omega_start;
  memset (g, 0, sizeof *g);
  g->first = first;
  g->count = up->r->npoints + (dn->r ? dn->r->npoints - 1 : 0);
  g->omega_lo = P->lo;
  g->omega_hi = P->hi;
  g->omega_first = dn->r ? dn->r->omega[dn->r->npoints - 1] : up->r->omega[0];
  g->omega_last = up->r->omega[up->r->npoints - 1];
  g->end_last = cv_end (c, up);
  g->join_last = up->why == CV_WHY_JOIN ? up->join : -1;
  if (dn->r)
    {
      g->end_first = cv_end (c, dn);
      g->join_first = dn->why == CV_WHY_JOIN ? dn->join : -1;
    }
  else
    {
      g->end_first = up->r->omega[0] <= a ? ISO_FRF_END_LOW
                                          : ISO_FRF_END_HIGH;
      g->join_first = -1;
    }
  g->level_start = up->level || dn->level;
  g->status = up->st != CONT_OK ? up->st : dn->r ? dn->st : CONT_OK;
}

/* Copies point i of s into point k of r. */
static void
cv_copy (iso_frf_result *r, size_t k, const iso_frf_result *s, size_t i,
         int seg)
{
  r->omega[k] = s->omega[i];
  r->A1[k] = s->A1[i];
  r->phase_deg[k] = s->phase_deg[i];
  r->xmax[k] = s->xmax[i];
  r->Tr[k] = s->Tr[i];
  r->stable[k] = s->stable[i];
  r->event[k] = s->event[i];
  if (r->checks)
    r->checks[k] = s->checks ? s->checks[i] : 0;
  if (r->X && s->X)
    memcpy (r->X + k * r->ncoef, s->X + i * s->ncoef,
            r->ncoef * sizeof *r->X);
  r->segment[k] = seg;
}

/* Adds the counters and stability cross-checks of part s to r.  Returns 1,
 * or 0 when out of memory. */
static int
cv_counters (iso_frf_result *r, const iso_frf_result *s)
{
  r->nfev += s->nfev;
  r->njev += s->njev;
  r->nfailed += s->nfailed;
  r->hill_disagreements += s->hill_disagreements;
  r->stab_used = s->stab_used;
  r->nstab_checks += s->nstab_checks;
  iso_frf_checks_add (r, s);
  if (s->nstab_disagree > 0)
    {
      double *d = realloc (r->stab_disagree, (r->nstab_disagree
                                              + s->nstab_disagree)
                                                 * sizeof *d);
      if (d == NULL)
        return 0;
      memcpy (d + r->nstab_disagree, s->stab_disagree,
              s->nstab_disagree * sizeof *d);
      r->stab_disagree = d;
      r->nstab_disagree += s->nstab_disagree;
    }
  return 1;
}

/* The parts' points in one result (down pieces reversed), marks
 * recomputed.  NULL if out of memory. */
static iso_frf_result *
cv_merge (const cv_run *c)
{
  iso_frf_result *r = calloc (1, sizeof *r);
  size_t k, i, N = 0, at = 0;
  int ok;
  if (r == NULL)
    return NULL;
  for (k = 0; k < c->nparts; k++)
    N += c->parts[k].up.r->npoints
         + (c->parts[k].down.r ? c->parts[k].down.r->npoints - 1 : 0);
  r->ncoef = c->n;
  r->npoints = N;
  r->omega = malloc (N * sizeof *r->omega);
  r->A1 = malloc (N * sizeof *r->A1);
  r->phase_deg = malloc (N * sizeof *r->phase_deg);
  r->xmax = malloc (N * sizeof *r->xmax);
  r->Tr = malloc (N * sizeof *r->Tr);
  r->stable = malloc (N * sizeof *r->stable);
  r->event = malloc (N * sizeof *r->event);
  r->segment = malloc (N * sizeof *r->segment);
  if (c->parts[0].up.r->checks)
    r->checks = calloc (N, sizeof *r->checks);
  r->X = malloc (N * c->n * sizeof *r->X);
  r->segments = calloc (c->nparts, sizeof *r->segments);
  ok = r->omega && r->A1 && r->phase_deg && r->xmax && r->Tr && r->stable
       && r->event && r->segment && r->X && r->segments;
  for (k = 0; ok && k < c->nparts; k++)
    {
      const cv_part *P = &c->parts[k];
      cv_segment (c, k, at, &r->segments[k]);
      if (P->down.r)
        {
          for (i = P->down.r->npoints; i-- > 0;)
            cv_copy (r, at++, P->down.r, i, (int) k);
          ok = cv_counters (r, P->down.r);
        }
      for (i = P->down.r ? 1 : 0; i < P->up.r->npoints; i++)
        cv_copy (r, at++, P->up.r, i, (int) k);
      ok = ok && cv_counters (r, P->up.r);
    }
  r->nsegments = c->nparts;
  if (!ok || iso_frf_result_postprocess (r) != CONT_OK)
    {
      iso_frf_result_free (r);
      return NULL;
    }
  return r;
}

/* The result of the covering: part 0's own result when it is the only
 * part (exactly iso_frf_trace's), else the merge.  Sets the status and
 * message.  Returns the status. */
static int
cv_result (cv_run *c, int fail, iso_frf_result **res)
{
  iso_frf_result *r;
  double g0 = 0, g1 = 0;
  int gap = cv_gap (c, &g0, &g1), st;
  size_t k;
  if (c->nparts == 1)
    {
      r = c->parts[0].up.r;
      r->segments = calloc (1, sizeof *r->segments);
      if (r->segments == NULL)
        return CONT_ENOMEM; /* r is freed with the parts */
      cv_segment (c, 0, 0, &r->segments[0]);
      c->parts[0].up.r = NULL; /* now the caller's */
      r->nsegments = 1;
    }
  else
    {
      r = cv_merge (c);
      if (r == NULL)
        return CONT_ENOMEM;
    }
  *res = r;
  r->covered = !gap;
  if (c->terminal)
    st = c->terminal;
  else if (!gap)
    st = CONT_OK;
  else
    {
      st = CONT_ENOCONV;
      for (k = 0; k < c->nparts && st == CONT_ENOCONV; k++)
        if (r->segments[k].status != CONT_OK)
          st = r->segments[k].status;
      if (fail != CONT_OK && fail != CONT_ENOCONV)
        st = fail;
    }
  if (c->nparts > 1 || r->status == CONT_OK)
    {
      r->message[0] = '\0';
      if (gap)
        snprintf (r->message, sizeof r->message,
                  "no solution traced for Omega in (%.8g, %.8g) (%zu part%s)",
                  g0, g1, c->nparts, c->nparts == 1 ? "" : "s");
      else if (c->terminal && c->nparts > 1)
        snprintf (r->message, sizeof r->message, "stopped: %s",
                  iso_strerror (st));
    }
  r->status = st;
  return st;
}

int
iso_frf_cover (const iso_model *m, const iso_frf_params *par,
               const iso_frf_cover_opts *o, iso_frf_progress_fn progress,
               void *data, iso_frf_result **res)
{
  cv_run c;
  iso_frf_params P = par ? *par : iso_frf_params_default ();
  iso_frf_cover_opts O = o ? *o : iso_frf_cover_default ();
  int st, fail = CONT_OK, bchecked = 0;
  size_t k, np, maxp;
  double t0 = cv_now ();
  if (res)
    *res = NULL;
  if (m == NULL || res == NULL)
    return CONT_EINVAL;
  memset (&c, 0, sizeof c);
  P.store_coeffs = 1; /* the convergence check starts from them */
  c.m = m;
  c.par = &P;
  c.o = &O;
  c.f = iso_frf_alloc (m, &P, &st);
  if (c.f == NULL)
    return st;
  c.n = iso_frf_n (c.f);
  np = iso_model_np (m);
  c.p = malloc ((np + 2 * c.n) * sizeof *c.p);
  if (c.p == NULL)
    {
      iso_frf_free (c.f);
      return CONT_ENOMEM;
    }
  c.X = c.p + np;
  c.Xs = c.X + c.n;
  memcpy (c.p, iso_model_p (m), np * sizeof *c.p);
  iso_frf_set_watch (c.f, cv_watch_fn, &c.w);
  c.w.wspan = P.omega_end - P.omega_start;
  c.w.ascale = 1e-300;
  st = cv_add_part (&c, P.omega_start, +1, NULL, 0, progress, data);
  if (st != CONT_OK)
    fail = st;
  maxp = O.max_parts < CV_MAX_PIECES ? O.max_parts : CV_MAX_PIECES;
  if (c.nparts == 0 && c.parts[0].up.r == NULL && fail == CONT_ENOMEM)
    maxp = 0;
  while (O.cover && !c.terminal && c.nparts < maxp
         && cv_next (&c, &bchecked, &fail, progress, data))
    ;
  if (c.nparts == 0)
    {
      /* nothing traced: the first trace's failure, with its message */
      cv_watch_reset (&c, NULL, NULL);
      c.p[0] = P.omega_start;
      st = iso_frf_trace_from (c.f, c.p, NULL, P.omega_start, +1, NULL, NULL,
                               res);
      if (*res)
        {
          (*res)->covered = 0;
          if (st == CONT_OK)
            st = (*res)->status = CONT_ENOCONV;
        }
    }
  else
    st = cv_result (&c, fail, res);
  for (k = 0; k < c.nparts; k++)
    {
      iso_frf_result_free (c.parts[k].up.r);
      iso_frf_result_free (c.parts[k].down.r);
    }
  iso_frf_free (c.f);
  free (c.p);
  if (*res)
    (*res)->time_s = cv_now () - t0;
  if (*res && O.hconv && (*res)->npoints > 0)
    (void) iso_frf_hconv (m, &P, &O, *res);
  if (*res && (*res)->hconv_checked && P.checks)
    iso_frf_checks_record (*res, (size_t) -1, ISO_FRF_CHECK_HCONV,
                           (*res)->hconv_ok, (*res)->hconv_estimate);
  if (*res)
    (*res)->time_s = cv_now () - t0;
  if (*res && !(par && par->store_coeffs))
    {
      free ((*res)->X);
      (*res)->X = NULL;
    }
  return st;
}
