/* isolators/nsys/nsys_model.c -- a user-defined n-DOF system as a model type.
 *
 * Part of isocont (libiso).  nsys_model_type turns an nsys into a heap
 * iso_model_type ("system") that behaves like the built-in models: its
 * groups are the system's parameters (p = [Omega, params...], defaults
 * from the system, set with --set NAME=VALUE), it has no presets,
 * physical parameters or options, and it uses the run-time hooks of
 * iso.h (type_data = the type's own deep copy of the system, resolve_t,
 * system_t).
 *
 * Output (y(t) = w_out . q + wb_out z(t), Y1 = a - i b its first
 * harmonic, y = a cos + b sin + ...):
 *   A1 = |Y1| (/ |Z| if normalise_base),
 *   phase_deg = arg Y1 - arg R, R the reference phasor: the base motion
 *     (cos: R = 1, sin: R = -i) if present, else the first force, else
 *     cos -- as the built-in models (force F cos: atan2(-b, a); base
 *     Z sin: atan2(a, b));
 *   xmax = max over a period of |y(theta)| (same normalisation; 256
 *     samples refined by bisection on d|y|/dtheta),
 *   Tr = NaN, mean = harmonic 0 of y (same normalisation).
 * Time integration: smooth systems use td_steady on the hb_system
 * (integrate = NULL); hysteretic systems the hybrid stick/slip
 * integrator of nsys_td.c (state (q, q', s_1..s_m), y[0] NaN = start
 * from the HB solution); systems with a loss matrix (no causal
 * time-domain form) return CONT_ENOTSUP.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nsys.h"
#include "nsys_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NSYS_XMAX_SAMPLES 256
#define NSYS_XMAX_ITER 60
/* default minimum AFT samples: hysteretic elements as friction1/2 (one
 * DOF; fewer with more DOFs, see nsys_hyst_nt_default), the
 * non-polynomial smooth laws as qzs */
#define NSYS_NT_HYST 1024
#define NSYS_NT_SMOOTH 64
#define NSYS_DOC_MAX 512

/* The heap type: T first, so a pointer to T is a pointer to the whole. */
typedef struct
{
  iso_model_type T;
  nsys *S;                 /* deep copy, owned                  */
  iso_param_info *params;  /* nparams entries (names into S)    */
  char doc[NSYS_DOC_MAX];
  nsys_cond *cond;         /* condensation of S, or NULL (owned) */
} nsys_type;

/* The model's data block: the system the callbacks use and, for a
 * condensed type, its condensation (the type's). */
typedef struct
{
  const nsys *S;
  nsys_cond *cond;
} nsys_mdata;

static int nsys_resolve_t (const iso_model_type *T, size_t nset,
                           const char *const names[], const double values[],
                           double g[], double opt[], char *err, char *warn,
                           size_t errlen);

const nsys *
nsys_of_type (const iso_model_type *T)
{
  if (T == NULL || T->resolve_t != nsys_resolve_t)
    return NULL;
  return T->type_data;
}

static int
nsys_resolve_t (const iso_model_type *T, size_t nset,
                const char *const names[], const double values[], double g[],
                double opt[], char *err, char *warn, size_t errlen)
{
  const nsys *S = nsys_of_type (T);
  double *p;
  size_t i, k;
  int st;
  (void) opt;
  if (warn != NULL && errlen > 0)
    warn[0] = '\0';
  if (S == NULL)
    return CONT_EINVAL;
  for (k = 0; k < S->nparams; k++)
    g[k] = S->param_def[k];
  for (i = 0; i < nset; i++)
    {
      for (k = 0; k < S->nparams; k++)
        if (strcmp (names[i], S->param_names[k]) == 0)
          break;
      if (k == S->nparams)
        {
          if (err != NULL && errlen > 0)
            snprintf (err, errlen, "system: unknown parameter '%s'",
                      names[i]);
          return ISO_EUNKNOWN;
        }
      if (!isfinite (values[i]))
        {
          if (err != NULL && errlen > 0)
            snprintf (err, errlen,
                      "system: parameter '%s' is not a finite number",
                      names[i]);
          return ISO_EPARAM;
        }
      g[k] = values[i];
    }
  p = malloc ((S->nparams + 1) * sizeof *p);
  if (p == NULL)
    return CONT_ENOMEM;
  p[0] = 1.0;
  for (k = 0; k < S->nparams; k++)
    p[1 + k] = g[k];
  st = nsys_validate_p (S, p, err, errlen);
  free (p);
  return st;
}

static int
nsys_system_t (const iso_model_type *T, const double g[], const double opt[],
               void *data, hb_system *sys)
{
  const nsys *S = nsys_of_type (T);
  nsys_mdata *d = data;
  int st;
  (void) g;
  (void) opt;
  if (S == NULL || d == NULL || sys == NULL)
    return CONT_EINVAL;
  d->S = S;
  d->cond = ((const nsys_type *) T)->cond;
  if (d->cond != NULL)
    return nsys_cond_system (d->cond, sys);
  st = nsys_hb_system (S, sys);
  if (st != CONT_OK)
    return st;
  return CONT_OK;
}

/* First harmonic (a, b) and mean of y = w_out . q + wb_out z. */
static int
out_coeffs (const nsys *S, const hb_plan *hp, const double X[],
            const double p[], const double w[], double wb, double *a,
            double *b, double *mean)
{
  size_t ic = hb_plan_index (hp, 1, HB_COS, 0);
  size_t is = hb_plan_index (hp, 1, HB_SIN, 0);
  size_t i0 = hb_plan_index (hp, 0, HB_MEAN, 0), i;
  double Z = S->has_base ? nsys_value_eval (S->base_amp, p) : 0.0;
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  *a = *b = *mean = 0.0;
  for (i = 0; i < S->ndof; i++)
    {
      *a += w[i] * X[ic + i];
      *b += w[i] * X[is + i];
      if (i0 != (size_t) -1)
        *mean += w[i] * X[i0 + i];
    }
  if (S->has_base)
    {
      if (S->base_form == NSYS_COS)
        *a += wb * Z;
      else
        *b += wb * Z;
    }
  return CONT_OK;
}

/* Phase of (a, b) relative to the reference phasor (degrees). */
static double
out_phase (const nsys *S, double a, double b)
{
  int form = NSYS_COS;
  if (S->has_base)
    form = S->base_form;
  else if (S->nforce > 0)
    form = S->force[0].form;
  if (form == NSYS_SIN)
    return atan2 (a, b) * (180.0 / M_PI);
  return atan2 (-b, a) * (180.0 / M_PI);
}

static double
out_norm (const nsys *S, const double p[])
{
  if (S->normalise_base)
    return fabs (nsys_value_eval (S->base_amp, p));
  return 1.0;
}

/* y(theta) and dy/dtheta of y = w . q + wb_out z for X on hp (w: the
 * plan's DOFs); q, dq scratch of ndof values. */
static int
out_eval (const nsys *S, const hb_plan *hp, const double X[],
          const double p[], const double w[], double th, double *q,
          double *dq, double *y, double *dy)
{
  size_t i;
  int st = hb_eval (hp, X, th, q, dq);
  if (st != CONT_OK)
    return st;
  *y = *dy = 0.0;
  for (i = 0; i < hb_plan_ndof (hp); i++)
    {
      *y += w[i] * q[i];
      *dy += w[i] * dq[i];
    }
  if (S->has_base && S->wb_out != 0.0)
    {
      double z, dz;
      nsys_base_motion (S, p, th, &z, &dz);
      *y += S->wb_out * z;
      /* dz is d/dt = Omega d/dtheta */
      *dy += S->wb_out * (p[0] != 0.0 ? dz / p[0] : 0.0);
    }
  return CONT_OK;
}

static int
out_max (const nsys *S, const hb_plan *hp, const double X[], const double p[],
         const double w[], double *ymax)
{
  double best = -1.0, tb = 0.0, h = 2.0 * M_PI / NSYS_XMAX_SAMPLES;
  double lo, hi, y, dy, slo, shi, *q;
  size_t nd = hb_plan_ndof (hp);
  int i, st = CONT_OK;
  q = malloc (2 * nd * sizeof *q);
  if (q == NULL)
    return CONT_ENOMEM;
  for (i = 0; i < NSYS_XMAX_SAMPLES && st == CONT_OK; i++)
    {
      st = out_eval (S, hp, X, p, w, h * i, q, q + nd, &y, &dy);
      if (fabs (y) > best)
        {
          best = fabs (y);
          tb = h * i;
        }
    }
  lo = tb - h;
  hi = tb + h;
  if (st == CONT_OK)
    st = out_eval (S, hp, X, p, w, lo, q, q + nd, &y, &dy);
  slo = y >= 0 ? dy : -dy;
  if (st == CONT_OK)
    st = out_eval (S, hp, X, p, w, hi, q, q + nd, &y, &dy);
  shi = y >= 0 ? dy : -dy;
  if (st == CONT_OK && slo > 0.0 && shi < 0.0)
    for (i = 0; i < NSYS_XMAX_ITER && st == CONT_OK; i++)
      {
        double mid = 0.5 * (lo + hi), sm;
        st = out_eval (S, hp, X, p, w, mid, q, q + nd, &y, &dy);
        if (fabs (y) > best)
          best = fabs (y);
        sm = y >= 0 ? dy : -dy;
        if (sm > 0.0)
          lo = mid;
        else
          hi = mid;
      }
  free (q);
  *ymax = best;
  return st;
}

/* First harmonic (a, b) and mean of the one-DOF series Y of w_out . q
 * (plan hpy), plus the base term wb_out z. */
static int
out_coeffs1 (const nsys *S, const hb_plan *hpy, const double Y[],
             const double p[], double *a, double *b, double *mean)
{
  static const double one = 1.0;
  nsys S1 = *S;
  S1.ndof = 1;
  return out_coeffs (&S1, hpy, Y, p, &one, S->wb_out, a, b, mean);
}

/* *out from the output's coefficients (a, b), mean and max |y|. */
static int
out_fill (const nsys *S, const double p[], double a, double b, double mean,
          double ymax, iso_output *out)
{
  double nrm = out_norm (S, p);
  if (!(nrm > 0))
    return CONT_EINVAL;
  out->A1 = hypot (a, b) / nrm;
  out->phase_deg = out_phase (S, a, b);
  out->Tr = NAN;
  out->mean = mean / nrm;
  out->xmax = ymax / nrm;
  return CONT_OK;
}

static int
nsys_output (const hb_plan *hp, const double X[], const double p[],
             const void *data, iso_output *out)
{
  const nsys_mdata *d = data;
  const nsys *S;
  double a, b, mean, nrm, ymax;
  int st;
  if (d == NULL || d->S == NULL || hp == NULL || X == NULL || out == NULL)
    return CONT_EINVAL;
  S = d->S;
  if (d->cond != NULL && hb_plan_ndof (hp) == nsys_cond_ndof (d->cond))
    {
      /* the output's own series straight from the reduced unknowns */
      static const double one = 1.0;
      const hb_plan *hpy;
      const double *Y;
      st = nsys_cond_output (d->cond, hp, X, p, S->w_out, &hpy, &Y);
      if (st == CONT_OK)
        st = out_coeffs1 (S, hpy, Y, p, &a, &b, &mean);
      if (st == CONT_OK)
        st = out_max (S, hpy, Y, p, &one, &ymax);
      if (st != CONT_OK)
        return st;
      return out_fill (S, p, a, b, mean, ymax, out);
    }
  if (hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  st = out_coeffs (S, hp, X, p, S->w_out, S->wb_out, &a, &b, &mean);
  if (st != CONT_OK)
    return st;
  nrm = out_norm (S, p);
  if (!(nrm > 0))
    return CONT_EINVAL;
  out->A1 = hypot (a, b) / nrm;
  out->phase_deg = out_phase (S, a, b);
  out->Tr = NAN;
  out->mean = mean / nrm;
  st = out_max (S, hp, X, p, S->w_out, &ymax);
  if (st != CONT_OK)
    return st;
  out->xmax = ymax / nrm;
  return CONT_OK;
}

static int
nsys_integrate_none (const void *data, const double p[], const hb_plan *hp,
                     double y[], double X[])
{
  (void) data;
  (void) p;
  (void) hp;
  (void) y;
  (void) X;
  return CONT_ENOTSUP;
}

static double
nsys_omega0 (size_t nset, const char *const names[], const double values[])
{
  (void) nset;
  (void) names;
  (void) values;
  return 1.0; /* frequencies are in rad per unit time of the file */
}

size_t
nsys_hyst_nt_default (size_t ndof)
{
  size_t nt = NSYS_NT_HYST;
  /* (ndof nt)^2 * 16 bytes (df/dq, df/dq') <= NSYS_DENSE_DEFAULT_BYTES */
  while (nt > 16 && ndof > 0
         && nsys_dense_bytes (ndof, nt) > NSYS_DENSE_DEFAULT_BYTES)
    nt /= 2;
  return nt;
}

double
nsys_dense_bytes (size_t ndof, size_t nt)
{
  double m = (double) ndof * (double) nt;
  return 2.0 * m * m * (double) sizeof (double);
}

int
nsys_check_samples (const nsys *S, size_t nt, char *err, size_t errlen)
{
  double b;
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  if (S == NULL)
    return CONT_EINVAL;
  if (!nsys_has_hysteresis (S))
    return CONT_OK;
  b = nsys_dense_bytes (S->ndof, nt);
  if (b <= NSYS_DENSE_MAX_BYTES)
    return CONT_OK;
  if (err != NULL && errlen > 0)
    {
      /* the largest nt within the limit: ndof nt <= sqrt(limit / 16) */
      size_t mx = (size_t) floor (
          sqrt (NSYS_DENSE_MAX_BYTES / (2.0 * sizeof (double)))
          / (double) S->ndof);
      snprintf (err, errlen,
                "--samples %zu needs %.0f MB for the dense Jacobian of a "
                "hysteretic %zu-DOF system; use --samples <= %zu",
                nt, b / 1048576.0, S->ndof, mx);
    }
  return ISO_EPARAM;
}

static int
needs_smooth_nt (const nsys *S)
{
  size_t i;
  for (i = 0; i < S->nelem; i++)
    if ((S->elem[i].kind == NSYS_HSLDS && S->elem[i].taylor == 0)
        || S->elem[i].kind == NSYS_GEOM_DAMPER)
      return 1;
  return 0;
}

/* The harmonic set a system needs (doc/methods.md, "The harmonic set a
 * model needs"): the odd set assumes q -> -q, theta -> theta + pi, which
 * a term c r^p of even p (p = 0: a constant force) of a polynomial
 * spring or an unsigned polynomial damper breaks when c != 0 at the
 * parameters; then HB_ALL with the element in why, else the file's
 * "harmonics".  The other elements (HSLDS, geometric damper, Jenkins,
 * HSLDS slider) are odd. */
static unsigned
nsys_flags_t (const iso_model_type *T, const double g[], const double opt[],
              char *why, size_t len)
{
  const nsys *S = T->type_data;
  double *p;
  size_t ie, j;
  unsigned flags;
  int found = 0;
  (void) opt;
  if (len > 0)
    why[0] = '\0';
  if (S == NULL)
    return HB_ALL;
  flags = S->harmonics;
  p = malloc ((S->nparams + 1) * sizeof *p);
  if (p == NULL)
    return HB_ALL;
  p[0] = 1.0;
  if (S->nparams > 0)
    memcpy (p + 1, g, S->nparams * sizeof *p);
  for (ie = 0; ie < S->nelem && !found; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      if (!(e->kind == NSYS_POLY_SPRING
            || (e->kind == NSYS_POLY_DAMPER && !e->signed_powers)))
        continue;
      for (j = 0; j < e->nterms; j++)
        if (e->powers[j] % 2 == 0 && nsys_value_eval (e->coef[j], p) != 0.0)
          {
            char lab[NSYS_NAME_MAX + 16];
            nsys_elem_label (S, ie, lab, sizeof lab);
            snprintf (why, len,
                      "%s: the term of even power %d makes the response "
                      "asymmetric, so it needs all harmonics (with the "
                      "mean)", lab, e->powers[j]);
            flags = HB_ALL;
            found = 1;
            break;
          }
    }
  free (p);
  return flags;
}

/* Sets the condensation of t for mode (NSYS_COND_*): builds it (ON, or
 * AUTO when nsys_cond_pays) or drops it (OFF); the sample minimum and
 * time integration follow (a condensed type has no time integration).
 * ON on a system that cannot be condensed is ISO_EPARAM (reason in err);
 * AUTO falls back to the full system then. */
static int
type_condense (nsys_type *t, int mode, char *err, size_t errlen)
{
  const nsys *S = t->S;
  size_t nd = S->ndof, i;
  int st = CONT_OK;
  if (mode < NSYS_COND_AUTO || mode > NSYS_COND_OFF)
    {
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "condense: mode %d must be auto, on or off",
                  mode);
      return ISO_EPARAM;
    }
  nsys_cond_free (t->cond);
  t->cond = NULL;
  t->S->condense = mode;
  if (mode == NSYS_COND_ON || (mode == NSYS_COND_AUTO && nsys_cond_pays (S)))
    {
      t->cond = nsys_cond_alloc (S, S->cond_modes, err, errlen, &st);
      if (t->cond == NULL && mode == NSYS_COND_AUTO && st == ISO_EPARAM)
        st = CONT_OK;
      if (st != CONT_OK)
        return st;
    }
  if (t->cond != NULL)
    nd = nsys_cond_ndof (t->cond);
  t->T.default_nt_min = S->nt_min;
  if (nsys_has_hysteresis (S)
      && t->T.default_nt_min < nsys_hyst_nt_default (nd))
    t->T.default_nt_min = nsys_hyst_nt_default (nd);
  else if (needs_smooth_nt (S) && t->T.default_nt_min < NSYS_NT_SMOOTH)
    t->T.default_nt_min = NSYS_NT_SMOOTH;
  t->T.integrate = NULL;
  t->T.nstate = 0;
  if (nsys_has_loss (S) || t->cond != NULL)
    {
      t->T.integrate = nsys_integrate_none;
      t->T.nstate = 2 * S->ndof;
    }
  else if (nsys_has_hysteresis (S))
    {
      size_t m = 0;
      for (i = 0; i < S->nelem; i++)
        m += nsys_elem_hysteretic (&S->elem[i]) != 0;
      t->T.integrate = nsys_td_integrate;
      t->T.nstate = 2 * S->ndof + m;
    }
  return CONT_OK;
}

int
nsys_model_type_condense (iso_model_type *T, int mode, char *err,
                          size_t errlen)
{
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  if (nsys_of_type (T) == NULL)
    return CONT_EINVAL;
  return type_condense ((nsys_type *) T, mode, err, errlen);
}

const nsys_cond *
nsys_model_type_cond (const iso_model_type *T)
{
  if (nsys_of_type (T) == NULL)
    return NULL;
  return ((const nsys_type *) T)->cond;
}

iso_model_type *
nsys_model_type (const nsys *S, char *err, size_t errlen)
{
  nsys_type *t;
  size_t i;
  int st;
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  if (S == NULL)
    {
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "no system");
      return NULL;
    }
  st = nsys_validate (S, err, errlen);
  if (st != CONT_OK)
    return NULL;
  t = calloc (1, sizeof *t);
  if (t == NULL || (t->S = nsys_copy (S)) == NULL
      || (t->params = calloc (S->nparams + 1, sizeof *t->params)) == NULL)
    {
      if (t != NULL)
        nsys_free (t->S);
      free (t);
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "out of memory");
      return NULL;
    }
  for (i = 0; i < S->nparams; i++)
    {
      iso_param_info *pi = &t->params[i];
      pi->name = t->S->param_names[i];
      pi->kind = ISO_GROUP;
      pi->unit = "1";
      pi->def = t->S->param_def[i];
      pi->doc = "parameter of the system file";
    }
  snprintf (t->doc, sizeof t->doc,
            "user-defined %zu-DOF system (%zu element%s, %zu parameter%s, "
            "%s); A1 = %s%s",
            S->ndof, S->nelem, S->nelem == 1 ? "" : "s", S->nparams,
            S->nparams == 1 ? "" : "s",
            S->has_base ? "base-excited" : "force-excited",
            S->out_name[0] ? S->out_name : "output",
            S->normalise_base ? " / Z" : "");
  t->T.name = "system";
  t->T.doc = t->doc;
  t->T.nparams = S->nparams;
  t->T.params = t->params;
  t->T.ngroups = S->nparams;
  t->T.npresets = 0;
  t->T.presets = NULL;
  t->T.base_excited = S->normalise_base ? 1 : 0;
  t->T.default_flags = S->harmonics;
  t->T.resolve = NULL;
  t->T.data_size = sizeof (nsys_mdata);
  t->T.system = NULL;
  t->T.output = nsys_output;
  if (type_condense (t, S->condense, err, errlen) != CONT_OK)
    {
      nsys_model_type_free (&t->T);
      return NULL;
    }
  t->T.omega0 = nsys_omega0;
  t->T.default_range[0] = S->range[0];
  t->T.default_range[1] = S->range[1];
  t->T.type_data = t->S;
  t->T.resolve_t = nsys_resolve_t;
  t->T.system_t = nsys_system_t;
  t->T.flags_t = nsys_flags_t;
  return &t->T;
}

void
nsys_model_type_free (iso_model_type *T)
{
  nsys_type *t;
  if (T == NULL || T->resolve_t != nsys_resolve_t)
    return;
  t = (nsys_type *) T;
  nsys_cond_free (t->cond);
  nsys_free (t->S);
  free (t->params);
  free (t);
}

int
nsys_dof_amplitudes (const iso_model *m, const hb_plan *hp, const double X[],
                     double amp[], double phase[])
{
  const double *p = iso_model_p (m);
  if (p == NULL)
    return CONT_EINVAL;
  return nsys_dof_amplitudes_at (m, hp, X, p[0], amp, phase);
}

int
nsys_dof_amplitudes_at (const iso_model *m, const hb_plan *hp,
                        const double X[], double omega, double amp[],
                        double phase[])
{
  const iso_model_type *T = iso_model_type_of (m);
  const nsys *S = nsys_of_type (T);
  const double *p = iso_model_p (m);
  size_t i, ic, is;
  double nrm;
  if (S != NULL && hp != NULL && X != NULL && p != NULL
      && ((const nsys_type *) T)->cond != NULL
      && hb_plan_ndof (hp) == nsys_cond_ndof (((const nsys_type *) T)->cond))
    {
      double *pw = malloc ((1 + S->nparams) * sizeof *pw);
      int st;
      if (pw == NULL)
        return CONT_ENOMEM;
      memcpy (pw, p, (1 + S->nparams) * sizeof *pw);
      pw[0] = omega;
      st = nsys_cond_full (((const nsys_type *) T)->cond, hp, X, pw, &hp,
                           &X);
      free (pw);
      if (st != CONT_OK)
        return st;
    }
  if (S == NULL || hp == NULL || X == NULL || amp == NULL || p == NULL
      || hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  nrm = out_norm (S, p);
  if (!(nrm > 0))
    return CONT_EINVAL;
  for (i = 0; i < S->ndof; i++)
    {
      double a = X[ic + i], b = X[is + i];
      amp[i] = hypot (a, b) / nrm;
      if (phase != NULL)
        phase[i] = out_phase (S, a, b);
    }
  return CONT_OK;
}
