/* isolators/core/iso_resolve.c -- the table-driven resolve of settings into
 * groups and options (iso_resolve.h has the steps).
 *
 * Part of isocont.  The settings are read into one value per table entry
 * with the index of the setting that gave it (t[i], -1: default), so
 * "the latest setting wins" between a group and the physical parameters
 * it is derived from is a comparison of those indices. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_resolve.h"

/* Largest parameter table the resolver handles (scratch on the stack). */
#define ISO_RESOLVE_MAXPARAM 64

size_t
iso_param_find (const iso_param_info *params, size_t n, const char *name)
{
  size_t i;
  if (params == NULL || name == NULL)
    return (size_t) -1;
  for (i = 0; i < n; i++)
    if (strcmp (params[i].name, name) == 0)
      return i;
  return (size_t) -1;
}

/* The resolve spec of T, NULL unless T is table-driven. */
static const iso_resolve_spec *
spec_of (const iso_model_type *T)
{
  return T != NULL && T->resolve_t == iso_resolve_table ? T->type_data
                                                          : NULL;
}

const char *
iso_model_type_param_name (const iso_model_type *T, const char *name)
{
  const iso_resolve_spec *S = spec_of (T);
  size_t i;
  if (T == NULL || name == NULL)
    return NULL;
  if (iso_param_find (T->params, T->nparams, name) != (size_t) -1)
    return name;
  for (i = 0; S != NULL && i < S->naliases; i++)
    if (strcmp (S->aliases[i].alias, name) == 0)
      return S->aliases[i].name;
  return NULL;
}

const char *
iso_model_type_alias (const iso_model_type *T, size_t i, const char **param)
{
  const iso_resolve_spec *S = spec_of (T);
  if (S == NULL || i >= S->naliases)
    return NULL;
  if (param != NULL)
    *param = S->aliases[i].name;
  return S->aliases[i].alias;
}

void
iso_param_unknown (const iso_model_type *T, const char *prefix,
                   const char *name, const char *suffix, char *err,
                   size_t errlen)
{
  const char *cand[ISO_RESOLVE_MAXPARAM + 16], *near, *al;
  size_t n = 0, i;
  for (i = 0; T != NULL && i < T->nparams && n < ISO_RESOLVE_MAXPARAM; i++)
    cand[n++] = T->params[i].name;
  for (i = 0; (al = iso_model_type_alias (T, i, NULL)) != NULL
              && n < sizeof cand / sizeof cand[0]; i++)
    cand[n++] = al;
  near = iso_suggest (name, cand, n);
  if (near != NULL)
    snprintf (err, errlen, "%s'%s' (did you mean '%s'?)%s", prefix,
              name != NULL ? name : "(null)", near, suffix);
  else
    snprintf (err, errlen, "%s'%s'%s", prefix,
              name != NULL ? name : "(null)", suffix);
}

void
iso_param_values (const iso_param_info *params, size_t n, size_t nset,
                  const char *const names[], const double values[],
                  double v[])
{
  size_t i, k;
  for (i = 0; i < n; i++)
    v[i] = params[i].def;
  for (i = 0; i < nset && names != NULL; i++)
    if ((k = iso_param_find (params, n, names[i])) != (size_t) -1)
      v[k] = values[i];
}

/* Whether x meets requirement req (ISO_REQ_FN: not decided here). */
static int
req_ok (int req, double x)
{
  switch (req)
    {
    case ISO_REQ_POSITIVE:
      return x > 0.0;
    case ISO_REQ_NONNEG:
      return x >= 0.0;
    case ISO_REQ_ABOVE1:
      return x > 1.0;
    case ISO_REQ_UNIT:
      return x > 0.0 && x < 1.0;
    case ISO_REQ_FINITE:
      return isfinite (x);
    case ISO_REQ_POSITIVE_FINITE:
      return x > 0.0 && isfinite (x);
    case ISO_REQ_NONNEG_FINITE:
      return x >= 0.0 && isfinite (x);
    case ISO_REQ_BOOL:
      return x == 0.0 || x == 1.0;
    default:
      return 1;
    }
}

/* One resolve: the table values and where they came from. */
typedef struct
{
  const iso_model_type *T;
  const iso_resolve_spec *S;
  double v[ISO_RESOLVE_MAXPARAM];
  long t[ISO_RESOLVE_MAXPARAM]; /* index of the setting, -1: default */
  char *err;
  size_t errlen;
} resolve_state;

/* Runs check c; returns ISO_EPARAM with its message if it fails. */
static int
run_check (resolve_state *r, const iso_check *c)
{
  if (c->req == ISO_REQ_FN)
    return c->fn (r->T->name, r->v, r->err, r->errlen) ? ISO_EPARAM
                                                         : CONT_OK;
  if (req_ok (c->req, r->v[c->param]))
    return CONT_OK;
  snprintf (r->err, r->errlen, c->fmt, r->T->name, r->v[c->param]);
  return ISO_EPARAM;
}

/* Runs the checks of phase 'when' in table order: ISO_CHECK_SET those
 * on param, ISO_CHECK_ALWAYS those before the derivations (ALWAYS and,
 * of a parameter that was set, IF_SET), ISO_CHECK_AFTER the last. */
static int
run_checks (resolve_state *r, int when, size_t param)
{
  size_t i;
  int st;
  for (i = 0; i < r->S->nchecks; i++)
    {
      const iso_check *c = &r->S->checks[i];
      int phase = c->when == ISO_CHECK_IF_SET ? ISO_CHECK_ALWAYS : c->when;
      if (phase != when || (when == ISO_CHECK_SET && c->param != param)
          || (c->when == ISO_CHECK_IF_SET && r->t[c->param] < 0))
        continue;
      if ((st = run_check (r, c)) != CONT_OK)
        return st;
    }
  return CONT_OK;
}

/* Step 2: the settings in order. */
static int
read_settings (resolve_state *r, size_t nset, const char *const names[],
               const double values[])
{
  const iso_model_type *T = r->T;
  size_t i, k;
  int st;
  for (i = 0; i < nset; i++)
    {
      const char *nm = names != NULL && names[i] != NULL ? names[i] : NULL;
      int finite = isfinite (values[i]);
      if (r->S->nonfinite != NULL && r->S->nonfinite_first && !finite)
        goto nonfinite;
      k = iso_param_find (T->params, T->nparams,
                          iso_model_type_param_name (T, nm));
      if (k == (size_t) -1)
        {
          char prefix[80];
          snprintf (prefix, sizeof prefix, "%s: unknown parameter ", T->name);
          iso_param_unknown (T, prefix, nm, "", r->err, r->errlen);
          return ISO_EUNKNOWN;
        }
      if (r->S->nonfinite != NULL && !finite)
        goto nonfinite;
      r->v[k] = values[i];
      if ((st = run_checks (r, ISO_CHECK_SET, k)) != CONT_OK)
        return st;
      r->t[k] = (long) i;
      continue;
    nonfinite:
      snprintf (r->err, r->errlen, r->S->nonfinite, T->name,
                nm != NULL ? nm : "(null)");
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* Step 4 for one group: whether it is derived (a trigger set after it,
 * every dependency with a value). */
static int
is_derived (const resolve_state *r, const iso_derivation *d)
{
  long tm = -1;
  size_t i;
  for (i = 0; i < d->ndep; i++)
    {
      size_t k = d->dep[i];
      if (r->t[k] < 0 && !isfinite (r->v[k]))
        return 0;
      if (i < d->ntrig && r->t[k] > tm)
        tm = r->t[k];
    }
  return tm > r->t[d->group];
}

static int
derive_groups (resolve_state *r)
{
  size_t i;
  for (i = 0; i < r->S->nderive; i++)
    {
      const iso_derivation *d = &r->S->derive[i];
      const double *v = r->v;
      if (!is_derived (r, d))
        continue;
      if (d->req != ISO_REQ_NONE && !req_ok (d->req, v[d->dep[0]]))
        {
          snprintf (r->err, r->errlen, d->fmt, r->T->name, v[d->dep[0]]);
          return ISO_EPARAM;
        }
      if (d->kind == ISO_DERIVE_RATIO)
        r->v[d->group] = d->coef * v[d->dep[0]] / v[d->dep[1]];
      else if (d->kind == ISO_DERIVE_ROOT)
        r->v[d->group]
            = v[d->dep[0]] / (d->coef * sqrt (v[d->dep[1]] * v[d->dep[2]]));
      else
        r->v[d->group] = d->fn (v);
    }
  return CONT_OK;
}

/* The plausibility warnings of SI input of T, its values found by F
 * (iso_si_isolator_warn).  The thesis presets' own values are exempt:
 * they do not satisfy the static equilibrium (doc/models.md). */
static void
si_fields_warn (const iso_model_type *T, const iso_si_fields *F, size_t nset,
                const char *const names[], const double values[],
                const double g[], char *warn, size_t len)
{
  double v[ISO_RESOLVE_MAXPARAM];
  const char *si[5], *wh[2];
  iso_si_isolator s;
  iso_param_values (T->params, T->nparams, nset, names, values, v);
  si[0] = T->params[F->m].name;
  si[1] = T->params[F->kv].name;
  si[2] = T->params[F->L0].name;
  si[3] = T->params[F->a].name;
  si[4] = NULL;
  s.model = T->name;
  s.m = v[F->m];
  s.kv = v[F->kv];
  s.L0 = v[F->L0];
  s.a = v[F->a];
  s.si = iso_settings_have (nset, names, si);
  {
    const double phys[4] = { s.m, s.kv, s.L0, s.a };
    s.si = s.si && !iso_preset_matches (T, si, phys);
  }
  s.Zhat = g[F->Zhat];
  s.Z = v[F->Z];
  s.w_hat = NAN;
  s.w_hat_set = 0;
  if (F->w_hat != (size_t) -1)
    {
      wh[0] = T->params[F->w_hat].name;
      wh[1] = NULL;
      s.w_hat = g[F->w_hat];
      s.w_hat_set = iso_settings_have (nset, names, wh);
    }
  iso_si_isolator_warn (&s, warn, len);
}

int
iso_resolve_table (const iso_model_type *T, size_t nset,
                   const char *const names[], const double values[],
                   double g[], double opt[], char *err, char *warn,
                   size_t errlen)
{
  resolve_state r;
  char ebuf[1];
  size_t i, io;
  int st;
  if (T == NULL || T->type_data == NULL || T->nparams > ISO_RESOLVE_MAXPARAM
      || (nset > 0 && values == NULL))
    return CONT_EINVAL;
  r.T = T;
  r.S = T->type_data;
  r.err = (err != NULL && errlen > 0) ? err : ebuf;
  r.errlen = (err != NULL && errlen > 0) ? errlen : sizeof ebuf;
  r.err[0] = '\0';
  if (warn != NULL && errlen > 0)
    warn[0] = '\0';
  for (i = 0; i < T->nparams; i++)
    {
      r.v[i] = T->params[i].def;
      r.t[i] = -1;
    }
  if ((st = read_settings (&r, nset, names, values)) != CONT_OK
      || (st = run_checks (&r, ISO_CHECK_ALWAYS, 0)) != CONT_OK
      || (st = derive_groups (&r)) != CONT_OK
      || (st = run_checks (&r, ISO_CHECK_AFTER, 0)) != CONT_OK)
    return st;
  for (i = 0, io = 0; i < T->nparams; i++)
    if (i < T->ngroups)
      g[i] = r.v[i];
    else if (T->params[i].kind == ISO_OPTION)
      opt[io++] = r.v[i];
  if (r.S->warn != NULL && warn != NULL && errlen > 0)
    r.S->warn (r.v, warn, errlen);
  if (r.S->si != NULL && warn != NULL && errlen > 0)
    si_fields_warn (T, r.S->si, nset, names, values, g, warn, errlen);
  return CONT_OK;
}

int
iso_settings_have (size_t nset, const char *const names[],
                   const char *const which[])
{
  size_t i, k;
  for (i = 0; i < nset && names != NULL && which != NULL; i++)
    for (k = 0; which[k] != NULL; k++)
      if (names[i] != NULL && strcmp (names[i], which[k]) == 0)
        return 1;
  return 0;
}

/* Appends the formatted text to warn, after "; " if warn is not empty. */
static void
warn_append (char *warn, size_t len, const char *fmt, ...)
{
  size_t used = strlen (warn);
  va_list ap;
  if (used + 3 >= len)
    return;
  if (used > 0)
    {
      memcpy (warn + used, "; ", 3);
      used += 2;
    }
  va_start (ap, fmt);
  vsnprintf (warn + used, len - used, fmt, ap);
  va_end (ap);
}

void
iso_si_isolator_warn (const iso_si_isolator *s, char *warn, size_t len)
{
  if (s == NULL || warn == NULL || len == 0)
    return;
  if (s->si && s->L0 > s->a && s->a > 0 && s->kv > 0 && s->m > 0)
    {
      double x0 = sqrt (s->L0 * s->L0 - s->a * s->a), W = s->kv * x0;
      double mg = s->m * ISO_G0, ratio = mg / W;
      double want = isfinite (s->w_hat) ? s->w_hat : 1.0;
      double x0w = mg / s->kv;
      if (!s->w_hat_set && fabs (ratio / want - 1.0) > 0.01)
        {
          if (isfinite (s->w_hat))
            warn_append (warn, len,
                         "%s: static equilibrium: the vertical spring "
                         "carries kv x0 = %.4g N (x0 = sqrt(L0^2 - a^2) = "
                         "%.4g m) but m g = %.4g N, i.e. w_hat = m g/(kv x0) "
                         "= %.4g, not %g: set w_hat=%.4g, or x0 = m g/kv = "
                         "%.4g m (L0=%.6g), or kv=%.4g",
                         s->model, W, x0, mg, ratio, want, ratio, x0w,
                         sqrt (s->a * s->a + x0w * x0w), mg / x0);
          else
            warn_append (warn, len,
                         "%s: static equilibrium: the vertical spring "
                         "carries kv x0 = %.4g N (x0 = sqrt(L0^2 - a^2) = "
                         "%.4g m) but m g = %.4g N (ratio %.4g): the model "
                         "assumes kv x0 = m g; set x0 = m g/kv = %.4g m "
                         "(L0=%.6g) or kv=%.4g",
                         s->model, W, x0, mg, ratio, x0w,
                         sqrt (s->a * s->a + x0w * x0w), mg / x0);
        }
    }
  if (s->Zhat >= 1.0)
    {
      if (isfinite (s->Z))
        warn_append (warn, len,
                     "%s: Zhat = Z/a = %g >= 1: the base amplitude Z = %g m "
                     "exceeds the spring length a = %g m (millimetres "
                     "given as metres?)",
                     s->model, s->Zhat, s->Z, s->a);
      else
        warn_append (warn, len,
                     "%s: Zhat = Z/a = %g >= 1: the base amplitude exceeds "
                     "the spring length a at the equilibrium",
                     s->model, s->Zhat);
    }
}

/* Value of setting name in the preset string ps ("a=1,b=2"); NaN if none. */
static double
preset_value (const char *ps, const char *name)
{
  size_t len = strlen (name);
  while (ps != NULL && *ps != '\0')
    {
      if (strncmp (ps, name, len) == 0 && ps[len] == '=')
        return strtod (ps + len + 1, NULL);
      ps = strchr (ps, ',');
      if (ps != NULL)
        ps++;
    }
  return NAN;
}

int
iso_preset_matches (const iso_model_type *T, const char *const which[],
                    const double vals[])
{
  size_t i, k;
  if (T == NULL || which == NULL || vals == NULL)
    return 0;
  for (i = 0; i < T->npresets; i++)
    {
      int all = 1;
      for (k = 0; which[k] != NULL && all; k++)
        {
          double pv = preset_value (T->presets[i].settings, which[k]);
          all = isfinite (pv) && fabs (pv - vals[k]) <= 1e-12 * fabs (pv);
        }
      if (all)
        return 1;
    }
  return 0;
}
