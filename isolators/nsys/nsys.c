/* isolators/nsys/nsys.c -- user-defined n-DOF systems: allocation and checks.
 *
 * Part of isocont (libiso).  The plain-data system of nsys.h: allocation
 * of its owned arrays, the element polynomials, deep copies (for the
 * run-time model type), parameter values and the validation that every
 * consumer (system files, the nonlinear six-DOF mount, the model type)
 * runs before building an hb_system.  Nothing here prints or aborts.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "nsys.h"
#include "nsys_internal.h"
#include "elements.h"

/* 1 + gamma (1 - delta) may be this much below 0 before a slider's spring
 * counts as bistable (round-off of an exactly QZS setting) */
#define NSYS_BISTABLE_TOL 1e-12
/* relative asymmetry of M tolerated */
#define NSYS_SYM_TOL 1e-12

nsys *
nsys_alloc (size_t ndof, size_t nelem, size_t nforce, size_t nparams)
{
  nsys *S;
  size_t i, nn;
  if (ndof == 0 || ndof > (size_t) 1 << 20)
    return NULL;
  S = calloc (1, sizeof *S);
  if (S == NULL)
    return NULL;
  nn = ndof * ndof;
  S->ndof = ndof;
  S->dof_names = calloc (ndof, sizeof *S->dof_names);
  S->M = calloc (nn, sizeof *S->M);
  S->C = calloc (nn, sizeof *S->C);
  S->K = calloc (nn, sizeof *S->K);
  S->kb = calloc (ndof, sizeof *S->kb);
  S->cb = calloc (ndof, sizeof *S->cb);
  S->hb = calloc (ndof, sizeof *S->hb);
  S->w_out = calloc (ndof, sizeof *S->w_out);
  S->nparams = nparams;
  S->param_names = calloc (nparams + 1, sizeof *S->param_names);
  S->param_def = calloc (nparams + 1, sizeof *S->param_def);
  S->nelem = nelem;
  S->elem = calloc (nelem + 1, sizeof *S->elem);
  S->nforce = nforce;
  S->force = calloc (nforce + 1, sizeof *S->force);
  if (S->dof_names == NULL || S->M == NULL || S->C == NULL || S->K == NULL
      || S->kb == NULL || S->cb == NULL || S->hb == NULL || S->w_out == NULL
      || S->param_names == NULL || S->param_def == NULL || S->elem == NULL
      || S->force == NULL)
    {
      nsys_free (S);
      return NULL;
    }
  for (i = 0; i < ndof; i++)
    {
      S->M[i * ndof + i] = 1.0;
      snprintf (S->dof_names[i], NSYS_NAME_MAX, "q%zu", i + 1);
    }
  for (i = 0; i < nelem; i++)
    {
      nsys_element *e = &S->elem[i];
      e->w = calloc (ndof, sizeof *e->w);
      if (e->w == NULL)
        {
          nsys_free (S);
          return NULL;
        }
      e->k.ip = e->a.ip = e->gamma.ip = e->delta.ip = e->c.ip = e->fs.ip = -1;
      e->gap.ip = -1;
      e->k.v = e->a.v = 1.0;
      e->lin = 1;
    }
  for (i = 0; i < nforce; i++)
    S->force[i].amp.ip = -1;
  S->alpha.ip = S->beta.ip = S->base_amp.ip = -1;
  S->base_form = NSYS_SIN;
  S->harmonics = HB_ALL;
  return S;
}

static void
elem_clear (nsys_element *e)
{
  free (e->w);
  free (e->powers);
  free (e->coef);
  e->w = NULL;
  e->powers = NULL;
  e->coef = NULL;
  e->nterms = 0;
}

void
nsys_free (nsys *S)
{
  size_t i;
  if (S == NULL)
    return;
  if (S->elem != NULL)
    for (i = 0; i < S->nelem; i++)
      elem_clear (&S->elem[i]);
  free (S->dof_names);
  free (S->M);
  free (S->C);
  free (S->K);
  free (S->Hs);
  free (S->param_names);
  free (S->param_def);
  free (S->elem);
  free (S->force);
  free (S->kb);
  free (S->cb);
  free (S->hb);
  free (S->w_out);
  free (S);
}

int
nsys_element_poly (nsys_element *e, size_t nterms)
{
  size_t j;
  if (e == NULL || nterms > (size_t) 1 << 20)
    return CONT_EINVAL;
  free (e->powers);
  free (e->coef);
  e->powers = NULL;
  e->coef = NULL;
  e->nterms = 0;
  if (nterms == 0)
    return CONT_OK;
  e->powers = calloc (nterms, sizeof *e->powers);
  e->coef = calloc (nterms, sizeof *e->coef);
  if (e->powers == NULL || e->coef == NULL)
    {
      free (e->powers);
      free (e->coef);
      e->powers = NULL;
      e->coef = NULL;
      return CONT_ENOMEM;
    }
  for (j = 0; j < nterms; j++)
    e->coef[j].ip = -1;
  e->nterms = nterms;
  return CONT_OK;
}

nsys_value
nsys_value_literal (double v)
{
  nsys_value x;
  x.v = v;
  x.ip = -1;
  return x;
}

double
nsys_value_eval (nsys_value v, const double p[])
{
  if (v.ip >= 0 && p != NULL)
    return p[1 + v.ip];
  return v.v;
}

/* ---- copies ----------------------------------------------------------- */

static int
dup_array (double **dst, const double *src, size_t n)
{
  *dst = NULL;
  if (src == NULL)
    return CONT_OK;
  *dst = malloc ((n ? n : 1) * sizeof **dst);
  if (*dst == NULL)
    return CONT_ENOMEM;
  memcpy (*dst, src, n * sizeof **dst);
  return CONT_OK;
}

nsys *
nsys_copy (const nsys *S)
{
  nsys *D;
  size_t i, n;
  if (S == NULL || S->ndof == 0)
    return NULL;
  n = S->ndof;
  D = nsys_alloc (n, S->nelem, S->nforce, S->nparams);
  if (D == NULL)
    return NULL;
  /* scalars and fixed-size members; owned arrays copied below */
  {
    nsys tmp = *D;
    *D = *S;
    D->dof_names = tmp.dof_names;
    D->M = tmp.M;
    D->C = tmp.C;
    D->K = tmp.K;
    D->Hs = NULL;
    D->param_names = tmp.param_names;
    D->param_def = tmp.param_def;
    D->elem = tmp.elem;
    D->force = tmp.force;
    D->kb = tmp.kb;
    D->cb = tmp.cb;
    D->hb = tmp.hb;
    D->w_out = tmp.w_out;
  }
  if (S->dof_names)
    memcpy (D->dof_names, S->dof_names, n * sizeof *D->dof_names);
#define CP(f, cnt)                                                            \
  do                                                                          \
    {                                                                         \
      if (S->f != NULL)                                                       \
        memcpy (D->f, S->f, (cnt) * sizeof *D->f);                            \
    }                                                                         \
  while (0)
  CP (M, n * n);
  CP (C, n * n);
  CP (K, n * n);
  CP (kb, n);
  CP (cb, n);
  CP (hb, n);
  CP (w_out, n);
  CP (param_names, S->nparams);
  CP (param_def, S->nparams);
  CP (force, S->nforce);
#undef CP
  if (dup_array (&D->Hs, S->Hs, n * n) != CONT_OK)
    {
      nsys_free (D);
      return NULL;
    }
  for (i = 0; i < S->nelem; i++)
    {
      nsys_element *d = &D->elem[i];
      const nsys_element *s = &S->elem[i];
      double *w = d->w;
      *d = *s;
      d->w = w;
      d->powers = NULL;
      d->coef = NULL;
      d->nterms = 0;
      if (s->w != NULL)
        memcpy (d->w, s->w, n * sizeof *d->w);
      if (s->nterms > 0 && s->powers != NULL && s->coef != NULL)
        {
          if (nsys_element_poly (d, s->nterms) != CONT_OK)
            {
              nsys_free (D);
              return NULL;
            }
          memcpy (d->powers, s->powers, s->nterms * sizeof *d->powers);
          memcpy (d->coef, s->coef, s->nterms * sizeof *d->coef);
        }
    }
  return D;
}

/* ---- properties -------------------------------------------------------- */

int
nsys_elem_hysteretic (const nsys_element *e)
{
  return e->kind == NSYS_JENKINS || e->kind == NSYS_HSLDS_SLIDER;
}

int
nsys_has_hysteresis (const nsys *S)
{
  size_t i;
  for (i = 0; S != NULL && i < S->nelem; i++)
    if (nsys_elem_hysteretic (&S->elem[i]))
      return 1;
  return 0;
}

int
nsys_has_loss (const nsys *S)
{
  size_t i;
  if (S == NULL || S->Hs == NULL)
    return 0;
  for (i = 0; i < S->ndof * S->ndof; i++)
    if (S->Hs[i] != 0.0)
      return 1;
  return 0;
}

void
nsys_elem_label (const nsys *S, size_t ie, char *buf, size_t len)
{
  const nsys_element *e = &S->elem[ie];
  if (e->name[0] != '\0')
    snprintf (buf, len, "element '%s'", e->name);
  else
    snprintf (buf, len, "element %zu", ie + 1);
}

/* ---- validation ------------------------------------------------------- */

#define FAIL(...) (snprintf (err, errlen, __VA_ARGS__), ISO_EPARAM)

static int
value_ok (const nsys *S, nsys_value v)
{
  if (v.ip >= 0)
    return (size_t) v.ip < S->nparams;
  return v.ip == -1 && isfinite (v.v);
}

static int
all_finite (const double *a, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++)
    if (!isfinite (a[i]))
      return 0;
  return 1;
}

/* Checks the HSLDS spring values of element lab: k > 0, a > 0, delta > 1,
 * gamma >= 0, all finite. */
static int
check_hslds (const char *lab, double k, double a, double gam, double del,
             char *err, size_t errlen)
{
  if (!(k > 0) || !isfinite (k))
    return FAIL ("%s: k = %g must be > 0", lab, k);
  if (!(a > 0) || !isfinite (a))
    return FAIL ("%s: a = %g must be > 0", lab, a);
  if (!(del > 1) || !isfinite (del))
    return FAIL ("%s: delta = %g must be > 1", lab, del);
  if (!(gam >= 0) || !isfinite (gam))
    return FAIL ("%s: gamma = %g must be >= 0", lab, gam);
  return CONT_OK;
}

/* Checks the polynomial of element lab (POLY_SPRING, POLY_DAMPER) at p. */
static int
check_poly (const nsys *S, const nsys_element *e, const char *lab,
            const double p[], char *err, size_t errlen)
{
  size_t j;
  if (e->nterms == 0 || e->powers == NULL || e->coef == NULL)
    return FAIL ("%s: polynomial has no coefficients", lab);
  for (j = 0; j < e->nterms; j++)
    {
      if (e->powers[j] < 0 || e->powers[j] > 64)
        return FAIL ("%s: power %d must be an integer in 0..64", lab,
                     e->powers[j]);
      if (!value_ok (S, e->coef[j]))
        return FAIL ("%s: coefficient of power %d is not finite or "
                     "names no parameter", lab, e->powers[j]);
      if (!isfinite (nsys_value_eval (e->coef[j], p)))
        return FAIL ("%s: coefficient of power %d is not finite", lab,
                     e->powers[j]);
    }
  if (e->kind == NSYS_POLY_DAMPER && e->signed_powers != 0
      && e->signed_powers != 1)
    return FAIL ("%s: signed must be 0 or 1", lab);
  return CONT_OK;
}

/* Checks the values of element ie at p (p[0] = Omega, p[1..] params). */
static int
check_element (const nsys *S, size_t ie, const double p[], char *err,
               size_t errlen)
{
  const nsys_element *e = &S->elem[ie];
  char lab[NSYS_NAME_MAX + 16];
  size_t i;
  int any = 0, st;
  double k, a, gam, del, c, fs;
  nsys_elem_label (S, ie, lab, sizeof lab);
  if (e->kind < NSYS_POLY_SPRING || e->kind > NSYS_CONTACT)
    return FAIL ("%s: unknown or unset kind %d", lab, e->kind);
  if (e->w == NULL || !all_finite (e->w, S->ndof) || !isfinite (e->wb))
    return FAIL ("%s: the weights of its relative coordinate are not "
                 "finite", lab);
  for (i = 0; i < S->ndof; i++)
    any |= e->w[i] != 0.0;
  if (!any)
    return FAIL ("%s: acts on no DOF (all weights zero)", lab);
  if (e->wb != 0.0 && !S->has_base)
    return FAIL ("%s: refers to the base motion but the system has no base "
                 "motion", lab);
  if (e->kind == NSYS_POLY_SPRING || e->kind == NSYS_POLY_DAMPER)
    return check_poly (S, e, lab, p, err, errlen);
  if (!value_ok (S, e->k) || !value_ok (S, e->a) || !value_ok (S, e->gamma)
      || !value_ok (S, e->delta) || !value_ok (S, e->c) || !value_ok (S, e->fs)
      || (e->kind == NSYS_CONTACT && !value_ok (S, e->gap)))
    return FAIL ("%s: a parameter is not finite or names no parameter", lab);
  k = nsys_value_eval (e->k, p);
  a = nsys_value_eval (e->a, p);
  gam = nsys_value_eval (e->gamma, p);
  del = nsys_value_eval (e->delta, p);
  c = nsys_value_eval (e->c, p);
  fs = nsys_value_eval (e->fs, p);
  switch (e->kind)
    {
    case NSYS_HSLDS:
      if ((st = check_hslds (lab, k, a, gam, del, err, errlen)) != CONT_OK)
        return st;
      if (e->lin != 0 && e->lin != 1)
        return FAIL ("%s: lin = %d must be 0 or 1", lab, e->lin);
      if (e->taylor < 0 || e->taylor > 15 || (e->taylor > 0
                                              && e->taylor % 2 == 0))
        return FAIL ("%s: taylor = %d must be 0 (exact) or odd in 1..15",
                     lab, e->taylor);
      break;
    case NSYS_GEOM_DAMPER:
      if (!(a > 0) || !isfinite (a))
        return FAIL ("%s: a = %g must be > 0", lab, a);
      if (!isfinite (c))
        return FAIL ("%s: c = %g is not finite", lab, c);
      break;
    case NSYS_JENKINS:
      if (!(k > 0) || !isfinite (k))
        return FAIL ("%s: k = %g must be > 0", lab, k);
      if (!(fs > 0) || !isfinite (fs))
        return FAIL ("%s: fs = %g must be > 0", lab, fs);
      break;
    case NSYS_HSLDS_SLIDER:
      if ((st = check_hslds (lab, k, a, gam, del, err, errlen)) != CONT_OK)
        return st;
      if (!(fs > 0) || !isfinite (fs))
        return FAIL ("%s: fs = %g must be > 0", lab, fs);
      if (1.0 + gam * (1.0 - del) < -NSYS_BISTABLE_TOL)
        return FAIL ("%s: gamma = %g with delta = %g is bistable (1 + gamma "
                     "(1 - delta) = %g < 0; the slider needs a monotone "
                     "spring)", lab, gam, del, 1.0 + gam * (1.0 - del));
      {
        fric_elem fe;
        if (fric_elem_init (&fe, FRIC_QZS, 1.0, gam, del, fs / (k * a)))
          return FAIL ("%s: the spring-slider parameters are outside the "
                       "domain (monotone spring, fs > 0)", lab);
      }
      break;
    case NSYS_CONTACT:
      if ((st = nsys_check_contact (e, p, lab, err, errlen)) != CONT_OK)
        return st;
      break;
    default:
      break;
    }
  return CONT_OK;
}

/* Odd under q -> -q (with z -> -z): needed by HB_ODD. */
static int
check_odd (const nsys *S, char *err, size_t errlen)
{
  size_t ie, j;
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      char lab[NSYS_NAME_MAX + 16];
      nsys_elem_label (S, ie, lab, sizeof lab);
      if (e->kind == NSYS_POLY_SPRING
          || (e->kind == NSYS_POLY_DAMPER && !e->signed_powers))
        for (j = 0; j < e->nterms; j++)
          if (e->powers[j] % 2 == 0)
            return FAIL ("%s: power %d makes the system not odd: "
                         "harmonics \"odd\" needs odd powers (use all "
                         "harmonics)", lab, e->powers[j]);
      if (e->kind == NSYS_CONTACT && e->sides != NSYS_SIDES_BOTH)
        return FAIL ("%s: a one-sided contact makes the system not odd: "
                     "harmonics \"odd\" needs stops on both sides (use "
                     "all harmonics)", lab);
    }
  return CONT_OK;
}

/* Checks that the arrays of S exist and its DOF and parameter names are
 * set and unique (parameter defaults finite). */
/* The name of names[0..n-1] that occurs twice, or NULL, by sorting
 * pointers to them (n log n: a system may have 1e5 parameters).  *oom is
 * set when the sort array cannot be allocated. */
static int
cmp_name (const void *a, const void *b)
{
  return strcmp (*(const char *const *) a, *(const char *const *) b);
}

static const char *
duplicate_name (const char (*names)[NSYS_NAME_MAX], size_t n, int *oom)
{
  const char **v, *dup = NULL;
  size_t i;
  *oom = 0;
  if (n < 2)
    return NULL;
  v = malloc (n * sizeof *v);
  if (v == NULL)
    {
      *oom = 1;
      return NULL;
    }
  for (i = 0; i < n; i++)
    v[i] = names[i];
  qsort (v, n, sizeof *v, cmp_name);
  for (i = 1; i < n && dup == NULL; i++)
    if (strcmp (v[i], v[i - 1]) == 0)
      dup = v[i];
  free (v);
  return dup;
}

static int
check_arrays_names (const nsys *S, char *err, size_t errlen)
{
  size_t n = S->ndof, i;
  const char *dup;
  int oom;
  if (n == 0 || S->M == NULL || S->K == NULL || S->w_out == NULL
      || S->dof_names == NULL || (S->rayleigh == 0 && S->C == NULL)
      || (S->nelem > 0 && S->elem == NULL)
      || (S->nforce > 0 && S->force == NULL)
      || (S->nparams > 0 && (S->param_names == NULL || S->param_def == NULL)))
    return FAIL ("system: missing arrays (build it with nsys_alloc)");
  for (i = 0; i < n; i++)
    if (S->dof_names[i][0] == '\0')
      return FAIL ("DOF %zu has no name", i + 1);
  if ((dup = duplicate_name ((const char (*)[NSYS_NAME_MAX]) S->dof_names, n,
                             &oom)) != NULL)
    return FAIL ("DOF name '%s' is used twice", dup);
  if (oom)
    return CONT_ENOMEM;
  for (i = 0; i < S->nparams; i++)
    {
      if (S->param_names[i][0] == '\0')
        return FAIL ("parameter %zu has no name", i + 1);
      if (strcmp (S->param_names[i], "Omega") == 0)
        return FAIL ("parameter 'Omega' is reserved (the excitation "
                     "frequency)");
      if (!isfinite (S->param_def[i]))
        return FAIL ("parameter '%s': default is not finite",
                     S->param_names[i]);
    }
  if ((dup = duplicate_name ((const char (*)[NSYS_NAME_MAX]) S->param_names,
                             S->nparams, &oom)) != NULL)
    return FAIL ("parameter '%s' is declared twice", dup);
  return oom ? CONT_ENOMEM : CONT_OK;
}

/* Checks M, K, C (or Rayleigh alpha, beta at p), Hs: finite, M symmetric
 * and positive definite. */
static int
check_matrices (const nsys *S, const double p[], char *err, size_t errlen)
{
  size_t n = S->ndof, i, j;
  double *L;
  lapack_int info;
  if (!all_finite (S->M, n * n))
    return FAIL ("M: an entry is not finite");
  if (!all_finite (S->K, n * n))
    return FAIL ("K: an entry is not finite");
  if (!S->rayleigh && !all_finite (S->C, n * n))
    return FAIL ("C: an entry is not finite");
  if (S->Hs != NULL && !all_finite (S->Hs, n * n))
    return FAIL ("Hs: an entry is not finite");
  if (S->rayleigh)
    {
      if (!value_ok (S, S->alpha) || !value_ok (S, S->beta)
          || !isfinite (nsys_value_eval (S->alpha, p))
          || !isfinite (nsys_value_eval (S->beta, p)))
        return FAIL ("C: Rayleigh alpha/beta not finite or naming no "
                     "parameter");
    }
  for (i = 0; i < n; i++)
    for (j = 0; j < i; j++)
      {
        double a = S->M[i * n + j], b = S->M[j * n + i];
        if (fabs (a - b) > NSYS_SYM_TOL * (fabs (a) + fabs (b) + 1e-300)
            && fabs (a - b) > 0)
          return FAIL ("M: not symmetric (M[%s][%s] = %g, M[%s][%s] = %g)",
                       S->dof_names[i], S->dof_names[j], a, S->dof_names[j],
                       S->dof_names[i], b);
      }
  L = malloc (n * n * sizeof *L);
  if (L == NULL)
    return CONT_ENOMEM;
  memcpy (L, S->M, n * n * sizeof *L);
  info = LAPACKE_dpotrf (LAPACK_ROW_MAJOR, 'L', (lapack_int) n, L,
                         (lapack_int) n);
  free (L);
  if (info != 0)
    return FAIL ("M: not positive definite%s",
                 info > 0 ? "" : " (LAPACK error)");
  return CONT_OK;
}

/* Checks the base couplings and the base motion at p (or, without one,
 * that nothing refers to it). */
static int
check_base (const nsys *S, const double p[], char *err, size_t errlen)
{
  size_t n = S->ndof;
  if (S->kb && !all_finite (S->kb, n))
    return FAIL ("base coupling kb: not finite");
  if (S->cb && !all_finite (S->cb, n))
    return FAIL ("base coupling cb: not finite");
  if (S->hb && !all_finite (S->hb, n))
    return FAIL ("base coupling hb: not finite");
  if (S->has_base)
    {
      double Z;
      if (!value_ok (S, S->base_amp))
        return FAIL ("base: amplitude not finite or naming no parameter");
      Z = nsys_value_eval (S->base_amp, p);
      if (!isfinite (Z) || (S->normalise_base && !(Z != 0.0)))
        return FAIL ("base: amplitude Z = %g must be finite%s", Z,
                     S->normalise_base ? " and nonzero (normalised output)"
                                       : "");
      if (S->base_form != NSYS_COS && S->base_form != NSYS_SIN)
        return FAIL ("base: form %d must be cos or sin", S->base_form);
    }
  else
    {
      if (S->normalise_base)
        return FAIL ("output: normalised by the base amplitude but the "
                     "system has no base motion");
      if (!isfinite (S->wb_out) || S->wb_out != 0.0)
        return FAIL ("output: refers to the base motion but the system has "
                     "no base motion");
    }
  return CONT_OK;
}

/* Checks the external forces at p and the output weights. */
static int
check_forces_output (const nsys *S, const double p[], char *err,
                     size_t errlen)
{
  size_t n = S->ndof, i;
  int any;
  for (i = 0; i < S->nforce; i++)
    {
      const nsys_force *F = &S->force[i];
      if (F->dof >= n)
        return FAIL ("force %zu: DOF index %zu out of range", i + 1, F->dof);
      if (F->form != NSYS_COS && F->form != NSYS_SIN)
        return FAIL ("force %zu on '%s': form must be cos or sin", i + 1,
                     S->dof_names[F->dof]);
      if (F->omega_power < 0 || F->omega_power > 2)
        return FAIL ("force %zu on '%s': omega_power %d must be 0, 1 or 2",
                     i + 1, S->dof_names[F->dof], F->omega_power);
      if (!value_ok (S, F->amp) || !isfinite (nsys_value_eval (F->amp, p)))
        return FAIL ("force %zu on '%s': amplitude not finite or naming no "
                     "parameter", i + 1, S->dof_names[F->dof]);
    }
  if (!all_finite (S->w_out, n) || !isfinite (S->wb_out))
    return FAIL ("output: weights not finite");
  any = S->wb_out != 0.0;
  for (i = 0; i < n; i++)
    any |= S->w_out[i] != 0.0;
  if (!any)
    return FAIL ("output: all weights are zero");
  return CONT_OK;
}

int
nsys_validate_p (const nsys *S, const double p[], char *err, size_t errlen)
{
  size_t i;
  int st;
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  if (err == NULL)
    errlen = 0;
  if (S == NULL)
    return FAIL ("no system");
  if ((st = check_arrays_names (S, err, errlen)) != CONT_OK
      || (st = check_matrices (S, p, err, errlen)) != CONT_OK
      || (st = check_base (S, p, err, errlen)) != CONT_OK
      || (st = check_forces_output (S, p, err, errlen)) != CONT_OK)
    return st;
  for (i = 0; i < S->nelem; i++)
    if ((st = check_element (S, i, p, err, errlen)) != CONT_OK)
      return st;
  if (S->harmonics != HB_ALL && S->harmonics != HB_ODD)
    return FAIL ("harmonics: %u must be all (0) or odd (1)", S->harmonics);
  if (S->harmonics == HB_ODD && (st = check_odd (S, err, errlen)) != CONT_OK)
    return st;
  if (!(isfinite (S->range[0]) && isfinite (S->range[1]))
      || !((S->range[0] == 0 && S->range[1] == 0)
           || (S->range[0] > 0 && S->range[1] > S->range[0])))
    return FAIL ("range: [%g, %g] must satisfy 0 < from < to", S->range[0],
                 S->range[1]);
  if (S->nt_min > (size_t) 1 << 16)
    return FAIL ("nt_min: %zu is too large (at most 65536)", S->nt_min);
  return CONT_OK;
}

int
nsys_validate (const nsys *S, char *err, size_t errlen)
{
  double *p;
  size_t i;
  int st;
  if (S == NULL)
    {
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "no system");
      return ISO_EPARAM;
    }
  if (S->nparams > 0 && S->param_def == NULL)
    return nsys_validate_p (S, NULL, err, errlen);
  p = malloc ((S->nparams + 1) * sizeof *p);
  if (p == NULL)
    return CONT_ENOMEM;
  p[0] = 1.0;
  for (i = 0; i < S->nparams; i++)
    p[1 + i] = S->param_def[i];
  st = nsys_validate_p (S, p, err, errlen);
  free (p);
  return st;
}
