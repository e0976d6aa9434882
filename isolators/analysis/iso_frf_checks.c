/* isolators/analysis/iso_frf_checks.c -- run-time checks of an FRF trace.
 *
 * Part of isocont.  doc/methods.md, "Run-time checks".  Per recorded
 * point (x, p) with multipliers mu:
 *   liouville  |sum log mu + T <tr M^-1 Ct>| relative (flq_check_liouville)
 *              <= ISO_FRF_TOL_LIOUVILLE;
 *   structure  conjugate pairs, no complex pair on or outside the unit
 *              circle for one damped DOF (flq_check_structure);
 *   event      a fold or branch point has its critical multiplier real
 *              near +1, a PD near -1, an NS complex (flq_check_event);
 *   aliasing   ||R(x, p)||_inf at twice the AFT samples
 *              <= ISO_FRF_TOL_ALIAS ||R(0, p)||_inf (the excitation);
 *   (liouville and structure need the damping trace: only for pointwise
 *   forces, flq_damping_trace);
 *   methods    at an event other than a fold, the other stability
 *              method's critical multiplier gives the same label; with
 *              at most ISO_FRF_CHECK_ALL_NDOF DOFs also at every regular
 *              point of a resolved orbit where its largest |mu| is
 *              clearly off 1, the same stable/unstable verdict (and, at the point after
 *              an event, the same stable/unstable verdict: iso_frf.c).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "iso_frf_checks.h"

/* Up to this many DOFs the other stability method is evaluated at every
 * regular point too (its cost is then that of a few residuals). */
#define ISO_FRF_CHECK_ALL_NDOF 2
/* ... and compared where its verdict is clear: its largest |mu| differs
 * from 1 by more than this (near a fold or a bifurcation the methods'
 * crossings may lie apart by the truncation of the orbit). */
#define ISO_FRF_CHECK_CLEAR 1e-2

/* ... on an orbit resolved by its harmonics: the highest one above 1
 * carries at most this fraction of the largest coefficient (on a
 * truncated orbit the variational equation linearises about a curve that
 * is no solution, and its verdict is no better than Hill's). */
#define ISO_FRF_CHECK_RESOLVED 1e-4

/* Liouville defect (relative logarithm of the product) accepted. */
#define ISO_FRF_TOL_LIOUVILLE 1e-3
/* Conjugate pairs matched to this (relative). */
#define ISO_FRF_TOL_PAIRS 1e-6
/* Residual at twice the samples, relative to the excitation (a smooth
 * force aliases to about 1e-14, a friction element's corners to 1e-5 at
 * 128 samples). */
#define ISO_FRF_TOL_ALIAS 1e-4

const char *
iso_frf_check_name (int bit)
{
  switch (bit)
    {
    case ISO_FRF_CHECK_LIOUVILLE: return "liouville";
    case ISO_FRF_CHECK_STRUCTURE: return "structure";
    case ISO_FRF_CHECK_EVENT: return "event";
    case ISO_FRF_CHECK_ALIAS: return "aliasing";
    case ISO_FRF_CHECK_METHODS: return "methods";
    case ISO_FRF_CHECK_HCONV: return "harmonic_convergence";
    default: return "";
    }
}

static int
bit_index (int bit)
{
  int b;
  for (b = 0; b < ISO_FRF_NCHECKS; b++)
    if (bit == 1 << b)
      return b;
  return -1;
}

void
iso_frf_checks_record (iso_frf_result *r, size_t k, int bit, int ok,
                       double d)
{
  int b = bit_index (bit);
  if (r == NULL || b < 0)
    return;
  if (isfinite (d) && d > r->checks_worst[b])
    r->checks_worst[b] = d;
  else if (d == HUGE_VAL)
    r->checks_worst[b] = d;
  if (ok)
    {
      r->checks_passed++;
      return;
    }
  if (r->checks_failed[b] == 0)
    r->checks_omega[b] = (r->checks && k < r->npoints) ? r->omega[k] : NAN;
  r->checks_failed[b]++;
  if (r->checks && k < r->npoints)
    r->checks[k] |= (unsigned) bit;
}

void
iso_frf_checks_add (iso_frf_result *r, const iso_frf_result *s)
{
  int b;
  if (r == NULL || s == NULL)
    return;
  r->checks_passed += s->checks_passed;
  for (b = 0; b < ISO_FRF_NCHECKS; b++)
    {
      if (s->checks_failed[b] > 0 && r->checks_failed[b] == 0)
        r->checks_omega[b] = s->checks_omega[b];
      r->checks_failed[b] += s->checks_failed[b];
      if (s->checks_worst[b] > r->checks_worst[b])
        r->checks_worst[b] = s->checks_worst[b];
    }
}

void
iso_frf_checker_clear (iso_frf_checker *c)
{
  if (c == NULL)
    return;
  hb_model_free (c->hm2);
  free (c->R);
  free (c->X0);
  free (c->mu_re);
  free (c->mu_im);
  memset (c, 0, sizeof *c);
}

int
iso_frf_checker_init (iso_frf_checker *c, const hb_system *sys,
                      hb_model *hm, flq_workspace *w, int stab_other,
                      const iso_frf_params *P)
{
  const hb_plan *hp = hb_model_plan (hm);
  hb_system s2;
  int st = CONT_OK;
  memset (c, 0, sizeof *c);
  c->on = P->checks != 0;
  if (!c->on)
    return CONT_OK;
  c->hm = hm;
  c->w = w;
  c->n = hb_plan_size (hp);
  c->ndof = sys->ndof;
  c->nmu = 2 * sys->ndof;
  c->stab_other = stab_other;
  c->hill_method = P->hill_method ? P->hill_method : FLQ_IMAG;
  c->stab_tol = P->stab_tol;
  c->mono_eps = P->mono_eps;
  c->R = calloc (c->n, sizeof *c->R);
  c->X0 = calloc (c->n, sizeof *c->X0);
  c->mu_re = calloc (c->nmu, sizeof *c->mu_re);
  c->mu_im = calloc (c->nmu, sizeof *c->mu_im);
  if (c->R == NULL || c->X0 == NULL || c->mu_re == NULL || c->mu_im == NULL)
    {
      iso_frf_checker_clear (c);
      return CONT_ENOMEM;
    }
  /* the residual at twice the samples: only a time-domain force depends
   * on them; derivatives are not needed (no dense scratch) */
  if (sys->force != NULL)
    {
      s2 = *sys;
      s2.force_jac = HB_JAC_NONE;
      c->hm2 = hb_model_alloc (&s2, hb_plan_nh (hp), 2 * hb_plan_nt (hp),
                               hb_plan_flags (hp), &st);
      /* no memory for it: the check is skipped, the trace goes on */
    }
  return CONT_OK;
}

/* ||a||_inf of n values (NaN if one is not finite). */
static double
norm_inf (size_t n, const double a[])
{
  size_t i;
  double m = 0.0;
  for (i = 0; i < n; i++)
    {
      if (!isfinite (a[i]))
        return NAN;
      m = fmax (m, fabs (a[i]));
    }
  return m;
}

/* The aliasing check: the residual at twice the samples. */
static void
check_alias (iso_frf_checker *c, iso_frf_result *r, size_t k,
             const double x[], const double p[])
{
  double rx, r0, d;
  if (c->hm2 == NULL || hb_model_residual (c->hm2, x, p, c->R) != 0)
    return;
  rx = norm_inf (c->n, c->R);
  if (hb_model_residual (c->hm2, c->X0, p, c->R) != 0)
    return;
  r0 = norm_inf (c->n, c->R);
  if (!(r0 > 0) || !isfinite (r0))
    r0 = 1.0;
  d = rx / r0;
  iso_frf_checks_record (r, k, ISO_FRF_CHECK_ALIAS,
                         isfinite (d) && d <= ISO_FRF_TOL_ALIAS,
                         isfinite (d) ? d : HUGE_VAL);
}

/* 1 if the orbit x is resolved (ISO_FRF_CHECK_RESOLVED). */
static int
resolved (const iso_frf_checker *c, const double x[])
{
  const hb_plan *hp = hb_model_plan (c->hm);
  size_t nharm = hb_plan_nharm (hp), k, i;
  double top = 0.0, all = norm_inf (c->n, x);
  if (nharm == 0 || (k = hb_plan_harmonic (hp, nharm - 1)) <= 1
      || !(all > 0))
    return 0;
  for (i = 0; i < c->ndof; i++)
    top = fmax (top, fmax (fabs (x[hb_plan_index (hp, k, HB_COS, i)]),
                           fabs (x[hb_plan_index (hp, k, HB_SIN, i)])));
  return top <= ISO_FRF_CHECK_RESOLVED * all;
}

/* The other method's multipliers at (x, p) into c->mu_re, c->mu_im.
 * Returns CONT_OK or its error. */
static int
other_multipliers (iso_frf_checker *c, const double x[], const double p[],
                   double *maxmod)
{
  flq_result fr;
  size_t i;
  int st;
  if (c->stab_other == ISO_FRF_STAB_HILL)
    st = flq_hill_model (c->w, c->hm, x, p, c->hill_method, c->stab_tol,
                         &fr);
  else if (c->stab_other == ISO_FRF_STAB_VARIATIONAL)
    st = flq_variational (c->w, c->hm, x, p, c->stab_tol, &fr);
  else if (c->stab_other == ISO_FRF_STAB_MONODROMY)
    st = flq_monodromy (c->w, c->hm, x, p, c->mono_eps, c->stab_tol, &fr);
  else
    return CONT_ENOTSUP;
  if (st != CONT_OK)
    return st;
  if (fr.nexp != c->nmu)
    return CONT_EINVAL;
  *maxmod = 0.0;
  for (i = 0; i < c->nmu; i++)
    {
      c->mu_re[i] = fr.mu_re[i];
      c->mu_im[i] = fr.mu_im[i];
      *maxmod = fmax (*maxmod, hypot (fr.mu_re[i], fr.mu_im[i]));
    }
  return CONT_OK;
}

void
iso_frf_checks_point (iso_frf_checker *c, iso_frf_result *r, size_t k,
                      int ev, const double x[], const double p[],
                      const double mu_re[], const double mu_im[])
{
  double trace, d = NAN, mmax = 0.0;
  int st, ok, crossing;
  if (c == NULL || !c->on || r == NULL || r->checks == NULL)
    return;
  r->checks[k] = 0;
  check_alias (c, r, k, x, p);
  if (mu_re == NULL || mu_im == NULL || c->w == NULL)
    return;
  crossing = ev == CONT_EV_FOLD || ev == CONT_EV_BRANCH || ev == CONT_EV_PD
             || ev == CONT_EV_NS;
  st = flq_damping_trace (c->w, c->hm, x, p, &trace);
  if (st == CONT_OK)
    {
      ok = flq_check_liouville (c->nmu, mu_re, mu_im, trace, p[0],
                                ISO_FRF_TOL_LIOUVILLE, &d);
      if (ok >= 0)
        iso_frf_checks_record (r, k, ISO_FRF_CHECK_LIOUVILLE, ok, d);
      ok = flq_check_structure (c->nmu, mu_re, mu_im, c->ndof, trace,
                                ISO_FRF_TOL_PAIRS);
      if (ok >= 0)
        iso_frf_checks_record (r, k, ISO_FRF_CHECK_STRUCTURE, ok, NAN);
    }
  if (!crossing)
    {
      /* small systems: the other method's clear verdict on every point */
      if (ev == CONT_EV_NONE && c->ndof <= ISO_FRF_CHECK_ALL_NDOF
          && c->stab_other != ISO_FRF_STAB_NONE && r->stable[k] >= 0
          && resolved (c, x) && other_multipliers (c, x, p, &mmax) == CONT_OK
          && fabs (mmax - 1.0) > ISO_FRF_CHECK_CLEAR)
        iso_frf_checks_record (r, k, ISO_FRF_CHECK_METHODS,
                               (mmax < 1.0) == (r->stable[k] == 1), NAN);
      return;
    }
  iso_frf_checks_record (r, k, ISO_FRF_CHECK_EVENT,
                         flq_check_event ((cont_event) ev, c->nmu, mu_re,
                                          mu_im, ev == CONT_EV_FOLD),
                         NAN);
  /* a fold is located by the tangent, not by the multipliers: the other
   * method's +1 crossing may lie off it by the truncation of the orbit */
  if (ev != CONT_EV_FOLD && c->stab_other != ISO_FRF_STAB_NONE
      && other_multipliers (c, x, p, &mmax) == CONT_OK)
    iso_frf_checks_record (r, k, ISO_FRF_CHECK_METHODS,
                           flq_check_event ((cont_event) ev, c->nmu,
                                            c->mu_re, c->mu_im,
                                            ev == CONT_EV_FOLD),
                           NAN);
}
