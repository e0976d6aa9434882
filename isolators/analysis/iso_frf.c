/* isolators/analysis/iso_frf.c -- frequency-response driver (see iso_frf.h).
 *
 * Part of isocont.  Wraps hb_model + cont_stepper + flq for one model:
 * solve at Omega = omega_start, continue in Omega, record outputs,
 * stability and events, post-process maxima, folds and unstable ranges. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "iso_frf.h"
#include "flq.h"
#include "iso_frf_checks.h"

/* Relative step of the directional difference in the peak test. */
#define ISO_FRF_DIFF_H 1e-6
/* Events closer than this (relative, in Omega and A1) are duplicates. */
#define ISO_FRF_DUP_TOL 1e-7
/* Samples used for max |x| when the plan's nt is larger than this. */
/* The stability cross-check runs Hill only when its full harmonic set
 * ndof (2 H + 1) is at most this (a companion matrix of 2 nf). */
#define ISO_FRF_CHECK_NF 160
/* A cross-check point lies more than this (relative, in Omega) from the
 * last fold: the methods' +1 crossings near a fold may be offset by the
 * truncation of the harmonic-balance orbit. */
#define ISO_FRF_CHECK_FOLD 2e-3

typedef struct
{
  const iso_model *m;
  const hb_plan *hp;
  size_t n, np, ip;
  double *xs, *ps; /* scratch n and np */
} frf_user_ctx;

struct iso_frf
{
  const iso_model *m;
  iso_frf_params par;
  hb_model *hm;
  const hb_plan *hp;
  size_t n, np, ndof;
  cont_model cm;
  cont_params cp;  /* stepper options */
  cont_params cpn; /* Newton at fixed Omega (more iterations) */
  cont_stepper *s;
  flq_workspace *w;
  flq_ctx fctx;
  int stab_used;   /* ISO_FRF_STAB_* that gives the stability          */
  int stab_other;  /* the cross-check's method, NONE if none           */
  int chk_pending; /* an event since the last cross-check              */
  double chk_fold; /* Omega of the last fold, NAN if none              */
  frf_user_ctx u;
  double *pv, *x, *xs, *ps;
  char err[256];
  iso_frf_watch_fn watch; /* iso_frf_set_watch */
  void *watch_data;
  iso_frf_checker chk; /* run-time checks (iso_frf_checks.c) */
};

iso_frf_params
iso_frf_params_default (void)
{
  iso_frf_params p;
  memset (&p, 0, sizeof p);
  p.nh = 7;
  p.nt = 0;
  p.flags = -1;
  p.omega_start = 0.5;
  p.omega_end = 3.0;
  p.stability = ISO_FRF_STAB_AUTO;
  p.hill_method = FLQ_IMAG;
  p.stab_tol = 1e-9;
  p.mono_eps = 1e-10;
  p.peaks = 1;
  p.store_coeffs = 0;
  p.cont = cont_params_default ();
  p.cont.ds = 0.02;
  p.cont.ds_min = 1e-9;
  p.cont.ds_max = 0.15;
  p.cont.max_points = 2000;
  p.checks = 1;
  return p;
}

int
iso_frf_params_scale (iso_frf_params *par, double xref, double wref,
                      double fref)
{
  if (par == NULL || !(xref > 0) || !(wref > 0) || !(fref > 0)
      || !isfinite (xref) || !isfinite (wref) || !isfinite (fref))
    return CONT_EINVAL;
  par->cont.ds *= xref;
  par->cont.ds_min *= xref;
  par->cont.ds_max *= xref;
  par->cont.ds_corner *= xref;
  par->cont.eps_event *= xref;
  par->cont.lambda_scale = xref / wref;
  par->cont.epsabs_r = 1e-10 * fref;
  par->cont.epsrel_x = 1e-10 * xref;
  return CONT_OK;
}

/* ---- the peak test function ---------------------------------------------- */

/* g = dA1/ds ~ (A1(y + h t) - A1(y - h t)) / (2 h), y = (x, p[ip]). */
static int
frf_user (size_t n, const double x[], size_t np, const double p[],
          const double t[], double *g, void *params)
{
  frf_user_ctx *u = params;
  iso_output op, om;
  size_t i;
  double h = ISO_FRF_DIFF_H;
  int st;
  (void) np;
  memcpy (u->ps, p, u->np * sizeof *p);
  for (i = 0; i < n; i++)
    u->xs[i] = x[i] + h * t[i];
  u->ps[u->ip] = p[u->ip] + h * t[n];
  st = iso_model_output (u->m, u->hp, u->xs, u->ps, &op);
  if (st != CONT_OK)
    return st < 0 ? -1 : 1;
  for (i = 0; i < n; i++)
    u->xs[i] = x[i] - h * t[i];
  u->ps[u->ip] = p[u->ip] - h * t[n];
  st = iso_model_output (u->m, u->hp, u->xs, u->ps, &om);
  if (st != CONT_OK)
    return st < 0 ? -1 : 1;
  *g = (op.A1 - om.A1) / (2.0 * h);
  return isfinite (*g) ? 0 : 1;
}

/* ---- alloc / free -------------------------------------------------------- */

static size_t
default_nt (size_t nh)
{
  size_t nt = 16;
  while (nt < 4 * nh + 1)
    nt *= 2;
  return nt;
}

/* Checks the options P for the model system sys of type T.  Returns
 * CONT_OK, CONT_EINVAL or CONT_ENOTSUP (see iso_frf_alloc). */
static int
frf_check (const iso_frf_params *P, const hb_system *sys,
           const iso_model_type *T)
{
  if (sys == NULL || T == NULL || P->nh == 0 || !isfinite (P->omega_start)
      || !isfinite (P->omega_end) || !(P->omega_start < P->omega_end)
      || !(P->omega_start >= 0) || P->stability < ISO_FRF_STAB_NONE
      || P->stability > ISO_FRF_STAB_AUTO || P->cont.max_points == 0)
    return CONT_EINVAL;
  /* flq_monodromy integrates pointwise forces with local derivatives */
  if (P->stability == ISO_FRF_STAB_MONODROMY
      && (sys->fdres != NULL || sys->force_jac == HB_JAC_DENSE
          || (sys->force != NULL && sys->force_jac != HB_JAC_LOCAL)))
    return CONT_ENOTSUP;
  return CONT_OK;
}

/* 1 if the system has what flq_monodromy and flq_variational need: a
 * pointwise force with local derivatives, or none, and no frequency-domain
 * term. */
static int
frf_pointwise (const hb_system *sys)
{
  return sys->fdres == NULL
         && (sys->force == NULL || sys->force_jac == HB_JAC_LOCAL);
}

/* The Floquet workspace, the stability callback of the stepper model and
 * the method of the cross-check (the variational method, also the one
 * ISO_FRF_STAB_AUTO picks, falls back to Hill for models it does not
 * apply to).  Returns CONT_OK or the
 * allocation error. */
static int
frf_setup_stability (iso_frf *f)
{
  const iso_frf_params *P = &f->par;
  const hb_system *sys = hb_model_system (f->hm);
  int st = CONT_OK, pw = frf_pointwise (sys);
  /* auto: the variational method from 2 DOFs on (Hill's truncated set
   * need not cover the linear modes), Hill for one DOF */
  f->stab_used = P->stability != ISO_FRF_STAB_AUTO ? P->stability
                 : f->ndof > 1                     ? ISO_FRF_STAB_VARIATIONAL
                                                   : ISO_FRF_STAB_HILL;
  f->stab_other = ISO_FRF_STAB_NONE;
  if (P->stability == ISO_FRF_STAB_NONE)
    return CONT_OK;
  f->w = flq_workspace_alloc (f->ndof, P->nh, &st);
  if (f->w == NULL)
    return st;
  if (f->stab_used == ISO_FRF_STAB_VARIATIONAL && !pw)
    f->stab_used = ISO_FRF_STAB_HILL;
  if (f->stab_used == ISO_FRF_STAB_HILL && pw)
    f->stab_other = ISO_FRF_STAB_VARIATIONAL;
  else if (f->stab_used != ISO_FRF_STAB_HILL
           && f->ndof * (2 * P->nh + 1) <= ISO_FRF_CHECK_NF)
    f->stab_other = ISO_FRF_STAB_HILL;
  f->fctx.hm = f->hm;
  f->fctx.w = f->w;
  f->fctx.method = (f->stab_used == ISO_FRF_STAB_HILL)
                       ? (P->hill_method ? P->hill_method : FLQ_IMAG)
                   : (f->stab_used == ISO_FRF_STAB_VARIATIONAL)
                       ? FLQ_VARIATIONAL
                       : 0;
  f->fctx.tol = P->stab_tol;
  f->fctx.eps = P->mono_eps;
  f->cm.stability = flq_cont_stability;
  f->cm.nmu = 2 * f->ndof;
  f->cm.stab_params = &f->fctx;
  return CONT_OK;
}

/* Stability (1/0) of the HB solution X at p by the method 'method'
 * (ISO_FRF_STAB_HILL, _MONODROMY or _VARIATIONAL).  Returns CONT_OK or
 * the method's error. */
static int
frf_stab_eval (iso_frf *f, int method, const double X[], const double p[],
               int *stable)
{
  flq_result fr;
  int st;
  if (method == ISO_FRF_STAB_HILL)
    st = flq_hill_model (f->w, f->hm, X, p,
                         f->par.hill_method ? f->par.hill_method : FLQ_IMAG,
                         f->par.stab_tol, &fr);
  else if (method == ISO_FRF_STAB_VARIATIONAL)
    {
      st = flq_variational (f->w, f->hm, X, p, f->par.stab_tol, &fr);
      if (st == CONT_EMODEL) /* the force refused a node: as the stepper */
        st = flq_hill_model (f->w, f->hm, X, p, FLQ_IMAG, f->par.stab_tol,
                             &fr);
    }
  else
    st = flq_monodromy (f->w, f->hm, X, p, f->par.mono_eps, f->par.stab_tol,
                        &fr);
  if (st == CONT_OK)
    *stable = (fr.nunstable == 0);
  return st;
}

/* The cross-check after recording point k (event ev) at (x, p): after
 * a fold or a stability event (not a maximum), the next regular point away
 * from the last fold is evaluated
 * by the other method too; a different verdict is recorded.  A method
 * that fails there checks nothing.  Returns CONT_OK or CONT_ENOMEM. */
static int
frf_stab_check (iso_frf *f, iso_frf_result *r, size_t k, int ev,
                const double x[], const double p[])
{
  int other = 1;
  double *d;
  if (f->stab_other == ISO_FRF_STAB_NONE || r->stable[k] < 0)
    return CONT_OK;
  if (ev == CONT_EV_FOLD)
    f->chk_fold = p[0];
  if (ev == CONT_EV_USER)
    return CONT_OK;
  if (ev != CONT_EV_NONE)
    {
      f->chk_pending = 1;
      return CONT_OK;
    }
  if (!f->chk_pending
      || fabs (p[0] - f->chk_fold) <= ISO_FRF_CHECK_FOLD * fabs (p[0]))
    return CONT_OK;
  f->chk_pending = 0;
  if (frf_stab_eval (f, f->stab_other, x, p, &other) != CONT_OK)
    return CONT_OK;
  r->nstab_checks++;
  iso_frf_checks_record (r, k, ISO_FRF_CHECK_METHODS, other == r->stable[k],
                         NAN);
  if (other == r->stable[k])
    return CONT_OK;
  d = realloc (r->stab_disagree, (r->nstab_disagree + 1) * sizeof *d);
  if (d == NULL)
    return CONT_ENOMEM;
  r->stab_disagree = d;
  d[r->nstab_disagree++] = p[0];
  return CONT_OK;
}

/* The peak test function, the stepper options (cp) and those of Newton at
 * fixed Omega (cpn, more iterations), then the stepper.  Returns CONT_OK
 * or the stepper's allocation error. */
static int
frf_setup_stepper (iso_frf *f)
{
  const iso_frf_params *P = &f->par;
  int st = CONT_OK;
  f->u.m = f->m;
  f->u.hp = f->hp;
  f->u.n = f->n;
  f->u.np = f->np;
  f->u.ip = 0;
  f->u.xs = f->xs;
  f->u.ps = f->ps;
  if (P->peaks)
    {
      f->cm.user = frf_user;
      f->cm.user_params = &f->u;
    }
  if (f->cm.pnames == NULL)
    f->cm.pnames = iso_model_pnames (f->m);
  f->cp = P->cont;
  f->cp.ip = 0;
  f->cp.lambda_min = P->omega_start - 1e-9 * (1.0 + fabs (P->omega_start));
  f->cp.lambda_max = P->omega_end;
  f->cp.stability = (P->stability != ISO_FRF_STAB_NONE);
  f->cp.detect = CONT_DETECT_FOLD | CONT_DETECT_BRANCH;
  if (P->stability != ISO_FRF_STAB_NONE)
    f->cp.detect |= CONT_DETECT_STAB;
  if (P->peaks)
    f->cp.detect |= CONT_DETECT_USER;
  f->cpn = f->cp;
  if (f->cpn.max_newton < 50)
    f->cpn.max_newton = 50;
  f->s = cont_stepper_alloc (&f->cm, &f->cp, &st);
  return f->s ? CONT_OK : st;
}

iso_frf *
iso_frf_alloc (const iso_model *m, const iso_frf_params *par, int *status)
{
  iso_frf *f;
  const hb_system *sys = iso_model_system (m);
  const iso_model_type *T = iso_model_type_of (m);
  size_t nt;
  unsigned flags;
  int st;
  iso_frf_params P = par ? *par : iso_frf_params_default ();

  st = frf_check (&P, sys, T);
  if (status)
    *status = st;
  if (st != CONT_OK)
    return NULL;
  f = calloc (1, sizeof *f);
  if (f == NULL)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  f->m = m;
  f->par = P;
  nt = P.nt;
  if (nt == 0)
    {
      nt = default_nt (P.nh);
      if (nt < T->default_nt_min)
        nt = T->default_nt_min;
    }
  flags = (P.flags < 0) ? iso_model_flags (m) : (unsigned) P.flags;
  f->hm = hb_model_alloc (sys, P.nh, nt, flags, &st);
  if (f->hm == NULL)
    goto fail;
  f->hp = hb_model_plan (f->hm);
  f->n = hb_plan_size (f->hp);
  f->ndof = sys->ndof;
  f->np = iso_model_np (m);
  st = hb_model_cont (f->hm, &f->cm);
  if (st != CONT_OK)
    goto fail;
  f->pv = calloc (f->np, sizeof *f->pv);
  f->ps = calloc (f->np, sizeof *f->ps);
  f->x = calloc (f->n, sizeof *f->x);
  f->xs = calloc (f->n, sizeof *f->xs);
  if (f->pv == NULL || f->ps == NULL || f->x == NULL || f->xs == NULL)
    {
      st = CONT_ENOMEM;
      goto fail;
    }
  if ((st = frf_setup_stability (f)) != CONT_OK
      || (st = frf_setup_stepper (f)) != CONT_OK
      || (st = iso_frf_checker_init (&f->chk, sys, f->hm, f->w,
                                     f->stab_other, &f->par))
             != CONT_OK)
    goto fail;
  return f;
fail:
  if (status)
    *status = (st == CONT_OK) ? CONT_ENOMEM : st;
  iso_frf_free (f);
  return NULL;
}

void
iso_frf_free (iso_frf *f)
{
  if (f == NULL)
    return;
  cont_stepper_free (f->s);
  iso_frf_checker_clear (&f->chk);
  flq_workspace_free (f->w);
  hb_model_free (f->hm);
  free (f->pv);
  free (f->ps);
  free (f->x);
  free (f->xs);
  free (f);
}

void
iso_frf_set_watch (iso_frf *f, iso_frf_watch_fn watch, void *data)
{
  if (f == NULL)
    return;
  f->watch = watch;
  f->watch_data = data;
}

const char *
iso_frf_errmsg (const iso_frf *f)
{
  return f ? f->err : "no FRF object";
}

const hb_plan *
iso_frf_plan (const iso_frf *f)
{
  return f ? f->hp : NULL;
}

hb_model *
iso_frf_hb_model (iso_frf *f)
{
  return f ? f->hm : NULL;
}

size_t
iso_frf_n (const iso_frf *f)
{
  return f ? f->n : 0;
}

/* ---- results ------------------------------------------------------------- */

void
iso_frf_result_free (iso_frf_result *r)
{
  if (r == NULL)
    return;
  free (r->omega);
  free (r->A1);
  free (r->phase_deg);
  free (r->xmax);
  free (r->Tr);
  free (r->stable);
  free (r->event);
  free (r->X);
  free (r->maxima);
  free (r->folds);
  free (r->bif);
  free (r->unstable);
  free (r->segment);
  free (r->segments);
  free (r->stab_disagree);
  free (r->checks);
  free (r);
}

/* Grows the point arrays of r to hold cap points.  Returns 0 or -1. */
static int
result_reserve (iso_frf_result *r, size_t cap, size_t ncoef, int coeffs)
{
  void *a;
#define GROW(field)                                                         \
  do                                                                        \
    {                                                                       \
      a = realloc (r->field, cap * sizeof *r->field);                       \
      if (a == NULL)                                                        \
        return -1;                                                          \
      r->field = a;                                                         \
    }                                                                       \
  while (0)
  GROW (omega);
  GROW (A1);
  GROW (phase_deg);
  GROW (xmax);
  GROW (Tr);
  GROW (stable);
  GROW (event);
  GROW (checks);
#undef GROW
  if (coeffs)
    {
      a = realloc (r->X, cap * ncoef * sizeof *r->X);
      if (a == NULL)
        return -1;
      r->X = a;
    }
  return 0;
}

static double
now_s (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* Appends the stepper's current point.  Returns 0 or a negative status. */
static int
record_point (iso_frf *f, iso_frf_result *r, size_t *cap, int ev)
{
  const double *x = cont_stepper_x (f->s);
  const double *p = cont_stepper_p (f->s);
  iso_output o;
  size_t k = r->npoints;
  int nu, st;
  if (k == *cap)
    {
      size_t nc = 2 * *cap;
      if (result_reserve (r, nc, f->n, f->par.store_coeffs) != 0)
        return CONT_ENOMEM;
      *cap = nc;
    }
  st = iso_model_output (f->m, f->hp, x, p, &o);
  if (st != CONT_OK)
    return st;
  /* the same event located twice (e.g. a fold found by the tangent and
   * again as the stability change it causes): keep one point */
  if (k > 0 && ev != CONT_EV_NONE && r->event[k - 1] != CONT_EV_NONE
      && fabs (p[0] - r->omega[k - 1])
             <= ISO_FRF_DUP_TOL * 1e-3 * (1.0 + fabs (p[0]))
      && fabs (o.A1 - r->A1[k - 1])
             <= ISO_FRF_DUP_TOL * 1e-3 * (1.0 + fabs (o.A1)))
    {
      /* a fold outranks the peak or stability change it coincides with */
      if (ev == CONT_EV_FOLD)
        r->event[k - 1] = ev;
      return CONT_OK;
    }
  r->omega[k] = p[0];
  r->A1[k] = o.A1;
  r->phase_deg[k] = o.phase_deg;
  if (k > 0 && isfinite (o.phase_deg))
    {
      double prev = r->phase_deg[k - 1];
      while (r->phase_deg[k] - prev > 180.0)
        r->phase_deg[k] -= 360.0;
      while (r->phase_deg[k] - prev < -180.0)
        r->phase_deg[k] += 360.0;
    }
  r->xmax[k] = o.xmax;
  r->Tr[k] = o.Tr;
  nu = cont_stepper_nunstable (f->s);
  r->stable[k] = (f->par.stability == ISO_FRF_STAB_NONE || nu < 0)
                     ? -1
                     : (nu == 0);
  r->event[k] = ev;
  if (f->par.store_coeffs)
    memcpy (r->X + k * f->n, x, f->n * sizeof *x);
  r->npoints++;
  iso_frf_checks_point (&f->chk, r, k, ev, x, p,
                        nu >= 0 ? cont_stepper_mu_re (f->s) : NULL,
                        nu >= 0 ? cont_stepper_mu_im (f->s) : NULL);
  return frf_stab_check (f, r, k, ev, x, p);
}

static int
mark_append (iso_frf_mark **arr, size_t *cnt, const iso_frf_result *r,
             size_t i, int type)
{
  iso_frf_mark *a = realloc (*arr, (*cnt + 1) * sizeof **arr);
  if (a == NULL)
    return -1;
  *arr = a;
  a[*cnt].type = type;
  a[*cnt].index = i;
  a[*cnt].omega = r->omega[i];
  a[*cnt].A1 = r->A1[i];
  a[*cnt].stable = r->stable[i];
  (*cnt)++;
  return 0;
}

static int
same_point (const iso_frf_result *r, size_t i, size_t j)
{
  return fabs (r->omega[i] - r->omega[j])
             <= ISO_FRF_DUP_TOL * (1.0 + fabs (r->omega[i]))
         && fabs (r->A1[i] - r->A1[j])
                <= ISO_FRF_DUP_TOL * (1.0 + fabs (r->A1[i]));
}

/* 1 if the point i lies on one of the folds of r. */
static int
on_a_fold (const iso_frf_result *r, size_t i)
{
  size_t k;
  for (k = 0; k < r->nfolds; k++)
    if (same_point (r, r->folds[k].index, i))
      return 1;
  return 0;
}

/* 1 if points i and j belong to the same part (segment) of r. */
static int
same_part (const iso_frf_result *r, size_t i, size_t j)
{
  return r->segment == NULL || r->segment[i] == r->segment[j];
}

/* 1 if the stability flag of r does not change across point j (the
 * nearest flagged points before and after it agree). */
static int
same_stability_across (const iso_frf_result *r, size_t j)
{
  size_t a = j, b = j;
  while (a > 0 && (a == j || r->stable[a] < 0))
    a--;
  while (b + 1 < r->npoints && (b == j || r->stable[b] < 0))
    b++;
  return a < j && b > j && r->stable[a] >= 0 && r->stable[b] >= 0
         && r->stable[a] == r->stable[b];
}

/* The fold a real multiplier through +1 at point i (a BP label) belongs
 * to, r->npoints if none: the nearest event along the branch on either
 * side (maxima aside) is a fold, on the same part, and either lies within
 * ISO_FRF_CHECK_FOLD of its Omega or did not change the stability
 * itself.  Then the crossing is the fold's, located off it by the
 * stability method (the monodromy of the linearised equation and the
 * harmonic-balance fold differ by the truncation of the orbit), not a
 * branch point. */
static size_t
fold_crossing (const iso_frf_result *r, size_t i)
{
  size_t j;
  int dir;
  if (r->event[i] != CONT_EV_BRANCH)
    return r->npoints;
  for (dir = -1; dir <= 1; dir += 2)
    for (j = i; dir < 0 ? j > 0 : j + 1 < r->npoints;)
      {
        int near;
        j = dir < 0 ? j - 1 : j + 1;
        if (!same_part (r, i, j))
          break;
        near = fabs (r->omega[j] - r->omega[i])
               <= ISO_FRF_CHECK_FOLD * fabs (r->omega[i]);
        if (r->event[j] == CONT_EV_FOLD
            && (near || same_stability_across (r, j)))
          return j;
        if (r->event[j] != CONT_EV_NONE && r->event[j] != CONT_EV_USER)
          break;
      }
  return r->npoints;
}

/* The crossing at i belongs to the fold at j, which did not change the
 * stability: the points after the fold up to the crossing take the
 * stability beyond it (a harmonic-balance branch changes stability at
 * its simple fold; the method put the change off it by the orbit's
 * truncation). */
static void
move_to_fold (iso_frf_result *r, size_t j, size_t i)
{
  size_t k, b = i > j ? i + 1 : i - 1;
  if (!same_stability_across (r, j) || i == 0 || b >= r->npoints
      || !same_part (r, b, i) || r->stable[b] < 0)
    return;
  for (k = i > j ? j + 1 : i; k < (i > j ? i + 1 : j); k++)
    if (r->stable[k] >= 0)
      r->stable[k] = r->stable[b];
}

/* The marked points: located maxima of A1, folds (once), other events
 * unless they lie on a fold.  Returns 0 or -1 (no memory). */
static int
post_marks (iso_frf_result *r)
{
  size_t i, k, kept = 0;
  for (i = 0; i < r->npoints; i++)
    {
      int ev = r->event[i];
      size_t jf = fold_crossing (r, i);
      if (jf < r->npoints)
        {
          move_to_fold (r, jf, i);
          r->event[i] = CONT_EV_STAB; /* explained by the fold */
          continue;
        }
      if (ev == CONT_EV_NONE)
        continue;
      if (ev == CONT_EV_USER)
        {
          int ismax = 1;
          if (i > 0 && same_part (r, i - 1, i) && r->A1[i - 1] > r->A1[i])
            ismax = 0;
          if (i + 1 < r->npoints && same_part (r, i + 1, i)
              && r->A1[i + 1] > r->A1[i])
            ismax = 0;
          if (ismax && mark_append (&r->maxima, &r->nmaxima, r, i, ev) != 0)
            return -1;
        }
      else if (!on_a_fold (r, i)
               && mark_append (ev == CONT_EV_FOLD ? &r->folds : &r->bif,
                               ev == CONT_EV_FOLD ? &r->nfolds : &r->nbif, r,
                               i, ev)
                      != 0)
        return -1;
    }
  /* A stability event reported before the fold it belongs to. */
  for (k = 0; k < r->nbif && r->nfolds > 0; k++)
    if (!on_a_fold (r, r->bif[k].index))
      r->bif[kept++] = r->bif[k];
  if (r->nfolds > 0)
    r->nbif = kept;
  return 0;
}

/* The peak: the largest located maximum, or the grid maximum if larger;
 * a grid maximum on the first or last point (a range end, or where an
 * incomplete trace stopped) is not a peak: ISO_FRF_PEAK_RANGE_END. */
static void
post_peak (iso_frf_result *r)
{
  size_t i, gi = 0;
  r->has_peak = 0;
  for (i = 0; i < r->nmaxima; i++)
    if (!r->has_peak || r->maxima[i].A1 > r->peak.A1)
      {
        r->peak = r->maxima[i];
        r->has_peak = 1;
        r->peak_exact = 1;
        r->peak_where = ISO_FRF_PEAK_MAXIMUM;
      }
  for (i = 0; i < r->npoints; i++)
    if (isfinite (r->A1[i]) && r->A1[i] > r->A1[gi])
      gi = i;
  if (r->npoints > 0
      && (!r->has_peak
          || r->A1[gi] > r->peak.A1 * (1.0 + 1e-9) + 1e-300))
    {
      r->peak.type = CONT_EV_NONE;
      r->peak.index = gi;
      r->peak.omega = r->omega[gi];
      r->peak.A1 = r->A1[gi];
      r->peak.stable = r->stable[gi];
      r->has_peak = 1;
      r->peak_exact = 0;
      r->peak_where = (gi == 0 || gi + 1 == r->npoints)
                          ? ISO_FRF_PEAK_RANGE_END
                          : ISO_FRF_PEAK_GRID;
    }
  r->peak_at_range_end = r->has_peak && r->peak_where == ISO_FRF_PEAK_RANGE_END;
}

/* 1 if point i may carry the largest stable response: a stable point, or
 * an event (fold, stability change) next to one, where a stable part
 * ends. */
static int
stable_candidate (const iso_frf_result *r, size_t i)
{
  int ev = r->event[i];
  if (r->stable[i] == 1)
    return 1;
  if (ev == CONT_EV_NONE || ev == CONT_EV_USER)
    return 0;
  return (i > 0 && r->stable[i - 1] == 1)
         || (i + 1 < r->npoints && r->stable[i + 1] == 1);
}

/* The largest A1 on the stable parts (none without stability or stable
 * points): a located stable maximum, the event that ends a stable part
 * (fold, stability change), a range end, or the largest grid value (next
 * to an unstable point: a stability boundary between two points). */
static void
post_peak_stable (iso_frf_result *r)
{
  size_t i, b = 0, k;
  int found = 0, ev;
  r->has_peak_stable = 0;
  for (i = 0; i < r->npoints; i++)
    if (isfinite (r->A1[i]) && stable_candidate (r, i)
        && (!found || r->A1[i] > r->A1[b]))
      {
        b = i;
        found = 1;
      }
  if (!found)
    return;
  ev = r->event[b];
  r->has_peak_stable = 1;
  r->peak_stable.type = ev;
  r->peak_stable.index = b;
  r->peak_stable.omega = r->omega[b];
  r->peak_stable.A1 = r->A1[b];
  r->peak_stable.stable = 1;
  r->peak_stable_where = ISO_FRF_PEAK_GRID;
  for (k = 0; k < r->nmaxima; k++)
    if (r->maxima[k].index == b && r->stable[b] == 1)
      r->peak_stable_where = ISO_FRF_PEAK_MAXIMUM;
  if (r->peak_stable_where == ISO_FRF_PEAK_MAXIMUM)
    return;
  if (ev != CONT_EV_NONE && ev != CONT_EV_USER)
    r->peak_stable_where = ISO_FRF_PEAK_BOUNDARY;
  else if (b == 0 || b + 1 == r->npoints)
    r->peak_stable_where = ISO_FRF_PEAK_RANGE_END;
  else if (r->stable[b - 1] == 0 || r->stable[b + 1] == 0)
    r->peak_stable_where = ISO_FRF_PEAK_BOUNDARY;
}

/* The unstable Omega intervals: runs of unstable points, widened to the
 * events that bound them; each interval spans the smallest to the largest
 * Omega of its points (a run may turn back in Omega at folds inside it, so
 * its end points need not be its extremes).  Returns 0 or -1 (no
 * memory). */
static int
post_unstable (iso_frf_result *r)
{
  size_t i;
  for (i = 0; i < r->npoints;)
    {
      size_t j, k, k0, k1;
      double a, b;
      double *u;
      if (r->stable[i] != 0)
        {
          i++;
          continue;
        }
      j = i;
      while (j + 1 < r->npoints && r->stable[j + 1] == 0
             && same_part (r, j + 1, j))
        j++;
      k0 = (i > 0 && r->event[i - 1] != CONT_EV_NONE && same_part (r, i - 1, i))
               ? i - 1 : i;
      k1 = (j + 1 < r->npoints && r->event[j + 1] != CONT_EV_NONE
            && same_part (r, j + 1, j)) ? j + 1 : j;
      a = b = r->omega[k0];
      for (k = k0; k <= k1; k++)
        {
          a = fmin (a, r->omega[k]);
          b = fmax (b, r->omega[k]);
        }
      u = realloc (r->unstable, 2 * (r->nunstable + 1) * sizeof *u);
      if (u == NULL)
        return -1;
      r->unstable = u;
      u[2 * r->nunstable] = a;
      u[2 * r->nunstable + 1] = b;
      r->nunstable++;
      i = j + 1;
    }
  return 0;
}

/* Maxima, peak, folds, bifurcations, unstable ranges. */
static int
postprocess (iso_frf_result *r)
{
  free (r->maxima);
  free (r->folds);
  free (r->bif);
  free (r->unstable);
  r->maxima = r->folds = r->bif = NULL;
  r->unstable = NULL;
  r->nmaxima = r->nfolds = r->nbif = r->nunstable = 0;
  if (post_marks (r) != 0)
    return -1;
  post_peak (r);
  post_peak_stable (r);
  return post_unstable (r);
}

int
iso_frf_result_postprocess (iso_frf_result *r)
{
  if (r == NULL)
    return CONT_EINVAL;
  return postprocess (r) == 0 ? CONT_OK : CONT_ENOMEM;
}

/* ---- trace ---------------------------------------------------------------- */

int
iso_frf_solve (iso_frf *f, const double p[], double X[])
{
  int st;
  if (f == NULL || p == NULL || X == NULL)
    return CONT_EINVAL;
  st = cont_newton (&f->cm, &f->cpn, X, p);
  if (st != CONT_OK)
    snprintf (f->err, sizeof f->err, "Newton at Omega = %g failed: %s",
              p[0], iso_strerror (st));
  return st;
}

int
iso_frf_point (iso_frf *f, const double X[], const double p[],
               iso_output *out, int *stable)
{
  int st;
  if (f == NULL || X == NULL || p == NULL || out == NULL)
    return CONT_EINVAL;
  st = iso_model_output (f->m, f->hp, X, p, out);
  if (st != CONT_OK)
    return st;
  if (stable == NULL)
    return CONT_OK;
  *stable = -1;
  if (f->par.stability == ISO_FRF_STAB_NONE)
    return CONT_OK;
  return frf_stab_eval (f, f->stab_used, X, p, stable);
}

/* Why a trace ended: cont_step returned CONT_DONE at Omega = lam (point
 * budget spent: CONT_EMAXITER; turned back below the start: a message, the
 * range counts as covered). */
static int
trace_done (iso_frf *f, iso_frf_result *r)
{
  double lam = cont_stepper_lambda (f->s);
  if (lam >= f->cp.lambda_min && lam <= f->cp.lambda_max
      && cont_stepper_npoints (f->s) >= f->cp.max_points)
    {
      snprintf (r->message, sizeof r->message,
                "point budget (%zu) spent at Omega = %g", f->cp.max_points,
                lam);
      return CONT_EMAXITER;
    }
  if (lam < f->cp.lambda_min)
    snprintf (r->message, sizeof r->message,
              "branch returned below Omega = %g", f->par.omega_start);
  return CONT_OK;
}

/* The start: Newton at omega0 from X0 (NULL: zeros), the stepper's first
 * point (Omega moving in the direction dir), recorded.  Returns CONT_OK or
 * why not (message in r). */
static int
trace_start (iso_frf *f, iso_frf_result *r, size_t *cap, const double p[],
             const double X0[], double omega0, int dir)
{
  size_t k;
  int st, moved = 0;
  memcpy (f->pv, p ? p : iso_model_p (f->m), f->np * sizeof *f->pv);
  f->pv[0] = omega0;
  if (X0)
    memcpy (f->x, X0, f->n * sizeof *f->x);
  else
    {
      /* from the static equilibrium (the mean under constant loads; X
       * stays 0 without harmonic 0 or such a load), else from X = 0 */
      memset (f->x, 0, f->n * sizeof *f->x);
      if (iso_static_guess (f->hm, f->pv, f->x) == CONT_OK)
        for (k = 0; k < f->n; k++)
          moved |= (f->x[k] != 0.0);
    }
  st = cont_newton (&f->cm, &f->cpn, f->x, f->pv);
  if (st != CONT_OK && moved)
    {
      memset (f->x, 0, f->n * sizeof *f->x);
      st = cont_newton (&f->cm, &f->cpn, f->x, f->pv);
    }
  if (st != CONT_OK)
    {
      snprintf (r->message, sizeof r->message,
                "no solution at the start Omega = %g: %s", f->pv[0],
                iso_strerror (st));
      return st;
    }
  st = cont_stepper_init (f->s, f->x, f->pv, dir);
  if (st != CONT_OK)
    {
      snprintf (r->message, sizeof r->message,
                "cannot start the continuation at Omega = %g: %s (%s)",
                f->pv[0], iso_strerror (st), cont_stepper_errmsg (f->s));
      return st;
    }
  st = record_point (f, r, cap, CONT_EV_NONE);
  if (st != CONT_OK)
    snprintf (r->message, sizeof r->message, "output failed: %s",
              iso_strerror (st));
  return st;
}

/* Steps until the range is left, the budget spent, a failure or a stop
 * asked by progress; every point recorded.  Returns CONT_OK or why the
 * trace stopped early (message in r). */
static int
trace_steps (iso_frf *f, iso_frf_result *r, size_t *cap,
             iso_frf_progress_fn progress, void *data)
{
  for (;;)
    {
      size_t k;
      int st = cont_step (f->s);
      if (st == CONT_DONE)
        return trace_done (f, r);
      if (st < 0)
        {
          snprintf (r->message, sizeof r->message,
                    "continuation stopped at Omega = %.10g: %s (%s)",
                    cont_stepper_lambda (f->s), iso_strerror (st),
                    cont_stepper_errmsg (f->s));
          return st;
        }
      if (st != CONT_POINT && st != CONT_EVENT)
        continue;
      st = record_point (f, r, cap,
                         st == CONT_EVENT ? (int) cont_stepper_event (f->s)
                                          : CONT_EV_NONE);
      if (st != CONT_OK)
        {
          snprintf (r->message, sizeof r->message, "output failed: %s",
                    iso_strerror (st));
          return st;
        }
      k = r->npoints - 1;
      if (f->watch && f->watch (r, f->watch_data))
        {
          snprintf (r->message, sizeof r->message,
                    "stopped by the watch at Omega = %g", r->omega[k]);
          return CONT_ESTOPPED;
        }
      if (progress && progress (r->npoints, r->omega[k], r->A1[k], data))
        {
          snprintf (r->message, sizeof r->message,
                    "stopped by request at Omega = %g", r->omega[k]);
          return CONT_ESTOPPED;
        }
    }
}

int
iso_frf_trace (iso_frf *f, const double p[], const double X0[],
               iso_frf_progress_fn progress, void *data, iso_frf_result **res)
{
  return iso_frf_trace_from (f, p, X0, f ? f->par.omega_start : 0.0, +1,
                             progress, data, res);
}

int
iso_frf_trace_from (iso_frf *f, const double p[], const double X0[],
                    double omega0, int dir, iso_frf_progress_fn progress,
                    void *data, iso_frf_result **res)
{
  iso_frf_result *r;
  size_t cap, nfev0, njev0;
  double t0 = now_s ();
  int ret;

  if (res)
    *res = NULL;
  if (f == NULL || res == NULL || !(omega0 >= f->cp.lambda_min)
      || !(omega0 <= f->cp.lambda_max) || (dir != 1 && dir != -1))
    return CONT_EINVAL;
  r = calloc (1, sizeof *r);
  if (r == NULL)
    return CONT_ENOMEM;
  r->ncoef = f->n;
  cap = f->cp.max_points + 16;
  if (result_reserve (r, cap, f->n, f->par.store_coeffs) != 0)
    {
      iso_frf_result_free (r);
      return CONT_ENOMEM;
    }
  *res = r;
  f->err[0] = '\0';
  f->fctx.disagreements = 0;
  f->chk_pending = 0;
  f->chk_fold = NAN;
  r->stab_used = f->stab_used;
  nfev0 = cont_stepper_nfev (f->s);
  njev0 = cont_stepper_njev (f->s);
  ret = trace_start (f, r, &cap, p, X0, omega0, dir);
  if (ret == CONT_OK && progress
      && progress (r->npoints, r->omega[0], r->A1[0], data))
    {
      ret = CONT_ESTOPPED;
      snprintf (r->message, sizeof r->message, "stopped by request");
    }
  else if (ret == CONT_OK)
    ret = trace_steps (f, r, &cap, progress, data);
  r->status = ret;
  /* the stepper's counters may run over several traces */
  r->nfev = cont_stepper_nfev (f->s) - nfev0;
  r->njev = cont_stepper_njev (f->s) - njev0;
  r->nfailed = cont_stepper_nfailed (f->s); /* reset by init */
  r->hill_disagreements = f->fctx.disagreements;
  if (!f->chk.on)
    {
      free (r->checks); /* no check ran */
      r->checks = NULL;
    }
  if (postprocess (r) != 0)
    ret = r->status = CONT_ENOMEM;
  r->time_s = now_s () - t0;
  if (ret != CONT_OK)
    snprintf (f->err, sizeof f->err, "%s",
              r->message[0] ? r->message : iso_strerror (ret));
  return ret;
}

int
iso_frf_run (const iso_model *m, const iso_frf_params *par,
             iso_frf_progress_fn progress, void *data, iso_frf_result **res)
{
  int st;
  iso_frf *f;
  if (res)
    *res = NULL;
  f = iso_frf_alloc (m, par, &st);
  if (f == NULL)
    return st;
  st = iso_frf_trace (f, NULL, NULL, progress, data, res);
  iso_frf_free (f);
  return st;
}
