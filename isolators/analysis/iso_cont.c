/* isolators/analysis/iso_cont.c -- continuation of the periodic response in
 * a model parameter at a fixed frequency (iso_cont.h; doc/methods.md,
 * "Continuation in a model parameter").
 *
 * Part of isocont.  The harmonic-balance model of an iso_frf object (whose
 * Newton and level start are reused) is wrapped by iso_cont_map so that q
 * is the continuation parameter; points, events and marks are recorded in
 * an iso_frf_result with q in place of Omega. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "iso_cont.h"
#include "iso_cont_map.h"

/* Events closer than this (relative, in q and A1) are one event. */
#define CONT_DUP_TOL 1e-10

iso_cont_params
iso_cont_params_default (void)
{
  iso_cont_params p;
  memset (&p, 0, sizeof p);
  p.frf = iso_frf_params_default ();
  p.omega = 1.0;
  p.omega_phys = 0.0;
  p.q0 = p.q1 = 0.0;
  return p;
}

void
iso_cont_result_free (iso_cont_result *r)
{
  if (r == NULL)
    return;
  iso_frf_result_free (r->branch);
  free (r->Omega);
  free (r->mu_re);
  free (r->mu_im);
  free (r);
}

/* The run's objects. */
typedef struct
{
  const iso_cont_params *par;
  iso_frf *f;            /* hb model, Newton, level start               */
  flq_workspace *w;
  iso_cont_map map;
  cont_stepper *s;
  size_t n, cap;
  double *x, *pe;        /* start state, wrapped parameters (np + 1)     */
} pcont_run;

static double
now_s (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* Grows the arrays of res to cap points.  Returns 0 or -1. */
static int
reserve (iso_cont_result *res, size_t cap, size_t n, int coeffs)
{
  iso_frf_result *r = res->branch;
  void *a;
#define GROW(obj, field, k)                                                 \
  do                                                                        \
    {                                                                       \
      a = realloc ((obj)->field, cap * (k) * sizeof *(obj)->field);         \
      if (a == NULL)                                                        \
        return -1;                                                          \
      (obj)->field = a;                                                     \
    }                                                                       \
  while (0)
  GROW (r, omega, 1);
  GROW (r, A1, 1);
  GROW (r, phase_deg, 1);
  GROW (r, xmax, 1);
  GROW (r, Tr, 1);
  GROW (r, stable, 1);
  GROW (r, event, 1);
  GROW (res, Omega, 1);
  if (coeffs)
    GROW (r, X, n);
  if (res->nmu > 0)
    {
      GROW (res, mu_re, res->nmu);
      GROW (res, mu_im, res->nmu);
    }
#undef GROW
  return 0;
}

/* Appends the stepper's point (event ev).  Returns CONT_OK or an error. */
static int
record (pcont_run *R, iso_cont_result *res, int ev)
{
  iso_frf_result *r = res->branch;
  const double *x = cont_stepper_x (R->s);
  double q = cont_stepper_lambda (R->s);
  const double *pm = iso_cont_map_p (&R->map, q);
  size_t k = r->npoints;
  iso_output o;
  int st, nu;
  if (pm == NULL)
    return CONT_EMODEL;
  if (k == R->cap)
    {
      if (reserve (res, 2 * R->cap, R->n, R->par->frf.store_coeffs) != 0)
        return CONT_ENOMEM;
      R->cap *= 2;
    }
  if ((st = iso_model_output (R->map.m, R->map.hp, x, pm, &o)) != CONT_OK)
    return st;
  if (k > 0 && ev != CONT_EV_NONE && r->event[k - 1] != CONT_EV_NONE
      && fabs (q - r->omega[k - 1]) <= CONT_DUP_TOL * (1.0 + fabs (q))
      && fabs (o.A1 - r->A1[k - 1]) <= CONT_DUP_TOL * (1.0 + fabs (o.A1)))
    {
      if (ev == CONT_EV_FOLD) /* a fold outranks what it coincides with */
        r->event[k - 1] = ev;
      return CONT_OK;
    }
  r->omega[k] = q;
  res->Omega[k] = pm[0];
  r->A1[k] = o.A1;
  r->phase_deg[k] = o.phase_deg;
  if (k > 0 && isfinite (o.phase_deg))
    {
      while (r->phase_deg[k] - r->phase_deg[k - 1] > 180.0)
        r->phase_deg[k] -= 360.0;
      while (r->phase_deg[k] - r->phase_deg[k - 1] < -180.0)
        r->phase_deg[k] += 360.0;
    }
  r->xmax[k] = o.xmax;
  r->Tr[k] = o.Tr;
  nu = cont_stepper_nunstable (R->s);
  r->stable[k] = (res->nmu == 0 || nu < 0) ? -1 : (nu == 0);
  r->event[k] = ev;
  if (R->par->frf.store_coeffs)
    memcpy (r->X + k * R->n, x, R->n * sizeof *x);
  if (res->nmu > 0)
    {
      memcpy (res->mu_re + k * res->nmu, cont_stepper_mu_re (R->s),
              res->nmu * sizeof (double));
      memcpy (res->mu_im + k * res->nmu, cont_stepper_mu_im (R->s),
              res->nmu * sizeof (double));
    }
  r->npoints++;
  return CONT_OK;
}

/* The Floquet context of the map for the stability option of par. */
static int
setup_stability (pcont_run *R, const hb_system *sys)
{
  const iso_frf_params *P = &R->par->frf;
  int st = CONT_OK;
  int pw = sys->fdres == NULL
           && (sys->force == NULL || sys->force_jac == HB_JAC_LOCAL);
  if (P->stability == ISO_FRF_STAB_NONE)
    return CONT_OK;
  R->w = flq_workspace_alloc (sys->ndof, P->nh, &st);
  if (R->w == NULL)
    return st;
  R->map.fctx.hm = iso_frf_hb_model (R->f);
  R->map.fctx.w = R->w;
  R->map.fctx.tol = P->stab_tol;
  R->map.fctx.eps = P->mono_eps;
  R->map.fctx.method = P->hill_method ? P->hill_method : FLQ_IMAG;
  if (P->stability == ISO_FRF_STAB_VARIATIONAL && pw)
    R->map.fctx.method = FLQ_VARIATIONAL;
  else if (P->stability == ISO_FRF_STAB_MONODROMY)
    R->map.fctx.method = 0; /* refused above where it does not apply */
  return CONT_OK;
}

/* The stepper over [q0, q1]. */
static int
setup_stepper (pcont_run *R)
{
  const iso_cont_params *P = R->par;
  cont_model cm;
  cont_params cp = P->frf.cont;
  int st = CONT_OK, stab = P->frf.stability != ISO_FRF_STAB_NONE;
  iso_cont_map_model (&R->map, stab, P->frf.peaks, &cm);
  cp.ip = R->map.np;
  cp.lambda_min = P->q0 - 1e-9 * (fabs (P->q0) + fabs (P->q1 - P->q0));
  cp.lambda_max = P->q1;
  cp.lambda_scale = P->frf.cont.lambda_scale / (P->q1 - P->q0);
  cp.stability = stab;
  cp.detect = CONT_DETECT_FOLD | CONT_DETECT_BRANCH
              | (stab ? CONT_DETECT_STAB : 0u)
              | (P->frf.peaks ? CONT_DETECT_USER : 0u);
  R->s = cont_stepper_alloc (&cm, &cp, &st);
  return R->s ? CONT_OK : st;
}

/* The start at q0: Newton from the static equilibrium or zero, else the
 * level continuation; then the stepper's first point.  Message in r. */
static int
start (pcont_run *R, iso_cont_result *res)
{
  iso_frf_result *r = res->branch;
  hb_model *hm = iso_frf_hb_model (R->f);
  const double *pm = iso_cont_map_p (&R->map, R->par->q0);
  int st;
  if (pm == NULL)
    {
      snprintf (r->message, sizeof r->message, "%.31s = %g: %.200s", res->param,
                R->par->q0, R->map.err);
      return ISO_EPARAM;
    }
  memcpy (R->pe, pm, R->map.np * sizeof *R->pe);
  R->pe[R->map.np] = R->par->q0;
  memset (R->x, 0, R->n * sizeof *R->x);
  (void) iso_static_guess (hm, R->pe, R->x);
  st = iso_frf_solve (R->f, R->pe, R->x);
  if (st != CONT_OK)
    {
      memset (R->x, 0, R->n * sizeof *R->x);
      st = iso_frf_start_level (R->f, &R->par->frf, R->pe, R->x);
    }
  if (st != CONT_OK)
    {
      snprintf (r->message, sizeof r->message, "no solution at the start "
                "%s = %g (Omega = %g): %s", res->param, R->par->q0, R->pe[0],
                iso_strerror (st));
      return st;
    }
  st = cont_stepper_init (R->s, R->x, R->pe, +1);
  if (st != CONT_OK)
    {
      snprintf (r->message, sizeof r->message, "cannot start at %s = %g: "
                "%s (%s)", res->param, R->par->q0, iso_strerror (st),
                cont_stepper_errmsg (R->s));
      return st;
    }
  return record (R, res, CONT_EV_NONE);
}

/* Steps until q leaves the range, the budget is spent or a failure. */
static int
steps (pcont_run *R, iso_cont_result *res, iso_frf_progress_fn progress,
       void *data)
{
  iso_frf_result *r = res->branch;
  for (;;)
    {
      size_t k;
      int st = cont_step (R->s);
      if (st == CONT_DONE)
        {
          double q = cont_stepper_lambda (R->s);
          if (q >= R->par->q0 && q <= R->par->q1
              && cont_stepper_npoints (R->s) >= R->par->frf.cont.max_points)
            {
              snprintf (r->message, sizeof r->message, "point budget (%zu) "
                        "spent at %s = %g", R->par->frf.cont.max_points,
                        res->param, q);
              return CONT_EMAXITER;
            }
          if (q < R->par->q0)
            snprintf (r->message, sizeof r->message, "branch returned below "
                      "%s = %g", res->param, R->par->q0);
          return CONT_OK;
        }
      if (st < 0)
        {
          snprintf (r->message, sizeof r->message, "continuation stopped at "
                    "%s = %.10g: %s (%s)", res->param,
                    cont_stepper_lambda (R->s), iso_strerror (st),
                    cont_stepper_errmsg (R->s));
          return st;
        }
      if (st != CONT_POINT && st != CONT_EVENT)
        continue;
      st = record (R, res, st == CONT_EVENT ? (int) cont_stepper_event (R->s)
                                            : CONT_EV_NONE);
      if (st != CONT_OK)
        return st;
      k = r->npoints - 1;
      if (progress && progress (r->npoints, r->omega[k], r->A1[k], data))
        {
          snprintf (r->message, sizeof r->message, "stopped by request at "
                    "%s = %g", res->param, r->omega[k]);
          return CONT_ESTOPPED;
        }
    }
}

/* Allocates the run's objects and the result.  Returns CONT_OK or the
 * error (message in res when it exists). */
static int
open_run (pcont_run *R, const iso_model *m, const char *param,
          const iso_cont_params *P, iso_cont_result *res)
{
  iso_frf_params fp = P->frf;
  const hb_system *sys = iso_model_system (m);
  int st;
  /* the iso_frf object gives the HB model, Newton and the level start:
   * no range, stability or peak test of its own */
  fp.omega_start = 0.0;
  fp.omega_end = 1.0;
  fp.stability = ISO_FRF_STAB_NONE;
  fp.peaks = 0;
  if (sys != NULL && P->frf.stability == ISO_FRF_STAB_MONODROMY
      && (sys->fdres != NULL
          || (sys->force != NULL && sys->force_jac != HB_JAC_LOCAL)))
    {
      snprintf (res->branch->message, sizeof res->branch->message,
                "monodromy stability needs a pointwise time-domain force "
                "(this model is hysteretic or frequency-domain); use hill");
      return CONT_ENOTSUP;
    }
  R->f = iso_frf_alloc (m, &fp, &st);
  if (R->f == NULL)
    return st;
  R->n = iso_frf_n (R->f);
  res->nt = hb_plan_nt (iso_frf_plan (R->f));
  res->flags = hb_plan_flags (iso_frf_plan (R->f));
  st = iso_cont_map_open (&R->map, m, iso_frf_hb_model (R->f), param,
                          P->omega, P->omega_phys);
  snprintf (res->param, sizeof res->param, "%s",
            param ? (iso_model_type_param_name (iso_model_type_of (m), param)
                         ? iso_model_type_param_name (iso_model_type_of (m),
                                                      param)
                         : param)
                  : "");
  res->physical = R->map.iq == (size_t) -1;
  if (st != CONT_OK)
    {
      snprintf (res->branch->message, sizeof res->branch->message, "%s",
                R->map.err);
      return st;
    }
  if ((st = setup_stability (R, iso_model_system (m))) != CONT_OK
      || (st = setup_stepper (R)) != CONT_OK)
    return st;
  res->nmu = P->frf.stability != ISO_FRF_STAB_NONE
                 ? 2 * iso_model_system (m)->ndof : 0;
  R->x = calloc (R->n, sizeof *R->x);
  R->pe = calloc (R->map.np + 1, sizeof *R->pe);
  R->cap = P->frf.cont.max_points + 16;
  if (R->x == NULL || R->pe == NULL
      || reserve (res, R->cap, R->n, P->frf.store_coeffs) != 0)
    return CONT_ENOMEM;
  res->branch->ncoef = R->n;
  return CONT_OK;
}

static void
close_run (pcont_run *R)
{
  cont_stepper_free (R->s);
  iso_cont_map_close (&R->map);
  flq_workspace_free (R->w);
  iso_frf_free (R->f);
  free (R->x);
  free (R->pe);
}

int
iso_cont_run (const iso_model *m, const char *param,
              const iso_cont_params *par, iso_frf_progress_fn progress,
              void *data, iso_cont_result **res)
{
  iso_cont_params P = par ? *par : iso_cont_params_default ();
  iso_cont_result *r;
  pcont_run R;
  double t0 = now_s ();
  int st;
  if (res == NULL)
    return CONT_EINVAL;
  *res = NULL;
  if (m == NULL || param == NULL || !isfinite (P.q0) || !isfinite (P.q1)
      || !(P.q0 < P.q1) || !isfinite (P.omega) || !isfinite (P.omega_phys)
      || (P.omega_phys <= 0 && !(P.omega > 0)))
    return CONT_EINVAL;
  r = calloc (1, sizeof *r);
  if (r == NULL || (r->branch = calloc (1, sizeof *r->branch)) == NULL)
    {
      free (r);
      return CONT_ENOMEM;
    }
  *res = r;
  memset (&R, 0, sizeof R);
  R.par = &P;
  st = open_run (&R, m, param, &P, r);
  if (st == CONT_OK)
    st = start (&R, r);
  if (st == CONT_OK && progress
      && progress (r->branch->npoints, r->branch->omega[0], r->branch->A1[0],
                   data))
    st = CONT_ESTOPPED;
  else if (st == CONT_OK)
    st = steps (&R, r, progress, data);
  if (R.s != NULL)
    {
      r->branch->nfev = cont_stepper_nfev (R.s);
      r->branch->njev = cont_stepper_njev (R.s);
      r->branch->nfailed = cont_stepper_nfailed (R.s);
    }
  r->branch->stab_used = P.frf.stability;
  r->branch->status = st;
  if (st != CONT_OK && r->branch->message[0] == '\0')
    snprintf (r->branch->message, sizeof r->branch->message, "%s",
              iso_strerror (st));
  if (iso_frf_result_postprocess (r->branch) != CONT_OK)
    st = r->branch->status = CONT_ENOMEM;
  close_run (&R);
  r->branch->time_s = now_s () - t0;
  return st;
}
