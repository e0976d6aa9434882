/* isolators/core/iso_model.c -- model instances: settings, presets, build.
 *
 * Part of isocont.  An instance records the user's settings (NAME=VALUE,
 * from --set or from expanded presets) in order, checks each name against
 * its type's parameter table, and at build time hands the ordered list to
 * the type's resolve(), which applies "a later setting overrides an
 * earlier one that fixes the same quantity" and validates the values, and
 * then to system(), which fills the hb_system.  The parameter vector is
 * p = (Omega = 1, groups...). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso.h"
#include "iso_resolve.h"
#include "td.h"

#define ISO_MSGLEN 512
#define ISO_NAMELEN 64

struct iso_model
{
  const iso_model_type *T;
  size_t nset, cap;        /* recorded settings                        */
  char (*names)[ISO_NAMELEN];
  const char **nameptr;    /* nameptr[i] = names[i] (for resolve)      */
  double *values;
  unsigned char *by_preset; /* 1: setting i came from a preset          */
  int in_preset;           /* iso_model_preset is applying its settings */
  char twice[ISO_MSGLEN];  /* a quantity --set twice to different values */
  size_t nopt;             /* ISO_OPTION entries                       */
  double *p;               /* 1 + ngroups                               */
  double *opt;             /* nopt (at least 1 allocated)               */
  const char **pnames;     /* 1 + ngroups                               */
  void *data;              /* T->data_size bytes (or NULL)              */
  hb_system sys;
  int built;
  char err[ISO_MSGLEN];
  char warn[ISO_MSGLEN];
  unsigned flags;          /* the harmonic set it needs (at build)     */
  char why[ISO_MSGLEN];    /* why flags differs from default_flags     */
};

int
iso_model_type_resolve (const iso_model_type *T, size_t nset,
                        const char *const names[], const double values[],
                        double g[], double opt[], char *err, char *warn,
                        size_t errlen)
{
  if (T == NULL)
    return CONT_EINVAL;
  if (T->resolve_t != NULL)
    return T->resolve_t (T, nset, names, values, g, opt, err, warn, errlen);
  if (T->resolve != NULL)
    return T->resolve (nset, names, values, g, opt, err, warn, errlen);
  return CONT_EINVAL;
}

int
iso_model_type_system (const iso_model_type *T, const double g[],
                       const double opt[], void *data, hb_system *sys)
{
  if (T == NULL)
    return CONT_EINVAL;
  if (T->system_t != NULL)
    return T->system_t (T, g, opt, data, sys);
  if (T->system != NULL)
    return T->system (g, opt, data, sys);
  return CONT_EINVAL;
}

unsigned
iso_model_type_flags (const iso_model_type *T, const double g[],
                      const double opt[], char *why, size_t len)
{
  if (why != NULL && len > 0)
    why[0] = '\0';
  if (T == NULL)
    return HB_ALL;
  if (T->flags_t == NULL || g == NULL || opt == NULL)
    return T->default_flags;
  if (why == NULL || len == 0)
    {
      char tmp[ISO_MSGLEN];
      return T->flags_t (T, g, opt, tmp, sizeof tmp);
    }
  return T->flags_t (T, g, opt, why, len);
}

iso_model *
iso_model_alloc (const iso_model_type *T)
{
  iso_model *m;
  size_t i, ig;
  if (T == NULL || (T->resolve == NULL && T->resolve_t == NULL)
      || (T->system == NULL && T->system_t == NULL))
    return NULL;
  m = calloc (1, sizeof *m);
  if (m == NULL)
    return NULL;
  m->T = T;
  for (i = 0; i < T->nparams; i++)
    if (T->params[i].kind == ISO_OPTION)
      m->nopt++;
  m->p = calloc (1 + T->ngroups, sizeof *m->p);
  m->opt = calloc (m->nopt + 1, sizeof *m->opt);
  m->pnames = calloc (1 + T->ngroups, sizeof *m->pnames);
  if (T->data_size > 0)
    m->data = calloc (1, T->data_size);
  if (m->p == NULL || m->opt == NULL || m->pnames == NULL
      || (T->data_size > 0 && m->data == NULL))
    {
      iso_model_free (m);
      return NULL;
    }
  m->pnames[0] = "Omega";
  m->p[0] = 1.0;
  for (i = 0, ig = 1; i < T->nparams && ig <= T->ngroups; i++)
    if (T->params[i].kind == ISO_GROUP)
      {
        m->pnames[ig] = T->params[i].name;
        m->p[ig] = T->params[i].def;
        ig++;
      }
  for (i = 0, ig = 0; i < T->nparams; i++)
    if (T->params[i].kind == ISO_OPTION)
      m->opt[ig++] = T->params[i].def;
  return m;
}

void
iso_model_free (iso_model *m)
{
  if (m == NULL)
    return;
  free (m->names);
  free (m->nameptr);
  free (m->values);
  free (m->by_preset);
  free (m->p);
  free (m->opt);
  free (m->pnames);
  free (m->data);
  free (m);
}

/* Notes in m->twice the first quantity set explicitly (not by a preset)
 * twice to different values, by its name or an alias: the last value
 * wins, but the two settings contradict each other. */
static void
note_twice (iso_model *m, const char *name, double value)
{
  size_t i;
  if (m->twice[0] != '\0')
    return;
  for (i = m->nset; i-- > 0;)
    if (!m->by_preset[i] && strcmp (m->names[i], name) == 0)
      {
        if (m->values[i] != value)
          snprintf (m->twice, sizeof m->twice, "parameter '%s' is set twice "
                    "(%.10g, then %.10g, by its name or an alias): the last "
                    "value, %.10g, is used", name, m->values[i], value,
                    value);
        return;
      }
}

int
iso_model_set (iso_model *m, const char *name, double value)
{
  size_t i;
  if (m == NULL)
    return CONT_EINVAL;
  if (name == NULL)
    {
      snprintf (m->err, sizeof m->err, "iso_model_set: no name given");
      return CONT_EINVAL;
    }
  if (iso_model_type_param_name (m->T, name) == NULL)
    {
      char prefix[96];
      snprintf (prefix, sizeof prefix, "model '%s' has no parameter ",
                m->T->name);
      iso_param_unknown (m->T, prefix, name, " (see 'isocont models')",
                         m->err, sizeof m->err);
      return ISO_EUNKNOWN;
    }
  name = iso_model_type_param_name (m->T, name); /* an alias: its name */
  if (strlen (name) >= ISO_NAMELEN)
    {
      snprintf (m->err, sizeof m->err, "parameter name too long: '%.40s...'",
                name);
      return CONT_EINVAL;
    }
  if (!isfinite (value))
    {
      snprintf (m->err, sizeof m->err,
                "parameter '%s' of model '%s': value is not a finite number",
                name, m->T->name);
      return CONT_EINVAL;
    }
  if (m->nset == m->cap)
    {
      size_t cap = m->cap ? 2 * m->cap : 16;
      void *a = realloc (m->names, cap * sizeof *m->names);
      if (a != NULL)
        {
          m->names = a;
          a = realloc (m->values, cap * sizeof *m->values);
        }
      if (a != NULL)
        {
          m->values = a;
          a = realloc (m->by_preset, cap * sizeof *m->by_preset);
        }
      if (a != NULL)
        {
          m->by_preset = a;
          a = realloc (m->nameptr, cap * sizeof *m->nameptr);
        }
      if (a == NULL)
        {
          snprintf (m->err, sizeof m->err,
                    "model '%s': out of memory recording '%s'", m->T->name,
                    name);
          return CONT_ENOMEM;
        }
      m->nameptr = a;
      m->cap = cap;
    }
  if (!m->in_preset)
    note_twice (m, name, value);
  strcpy (m->names[m->nset], name);
  m->values[m->nset] = value;
  m->by_preset[m->nset] = (unsigned char) (m->in_preset != 0);
  m->nset++;
  for (i = 0; i < m->nset; i++)
    m->nameptr[i] = m->names[i];
  m->built = 0;
  return CONT_OK;
}

int
iso_model_set_str (iso_model *m, const char *assignment)
{
  char name[ISO_NAMELEN];
  const char *eq, *v;
  char *end;
  size_t len;
  double value;
  if (m == NULL)
    return CONT_EINVAL;
  if (assignment == NULL)
    {
      snprintf (m->err, sizeof m->err, "iso_model_set_str: no assignment given");
      return CONT_EINVAL;
    }
  while (isspace ((unsigned char) *assignment))
    assignment++;
  eq = strchr (assignment, '=');
  if (eq == NULL || eq == assignment)
    {
      snprintf (m->err, sizeof m->err,
                "expected NAME=VALUE, got '%.200s'", assignment);
      return CONT_EINVAL;
    }
  len = (size_t) (eq - assignment);
  while (len > 0 && isspace ((unsigned char) assignment[len - 1]))
    len--;
  if (len >= sizeof name)
    {
      snprintf (m->err, sizeof m->err, "parameter name too long in '%.200s'",
                assignment);
      return CONT_EINVAL;
    }
  memcpy (name, assignment, len);
  name[len] = '\0';
  v = eq + 1;
  errno = 0;
  value = strtod (v, &end);
  while (isspace ((unsigned char) *end))
    end++;
  if (end == v || *end != '\0' || errno == ERANGE)
    {
      int tiny = end != v && *end == '\0' && fabs (value) < 1.0;
      snprintf (m->err, sizeof m->err, "parameter '%s': '%.100s' %s", name, v,
                tiny ? "is too small to be represented in full precision "
                       "(below 2.2e-308 in magnitude; write 0 for zero)"
                     : end != v && *end == '\0'
                           ? "is too large (beyond 1.8e308 in magnitude)"
                           : "is not a number");
      return CONT_EINVAL;
    }
  return iso_model_set (m, name, value);
}

int
iso_model_preset (iso_model *m, const char *preset)
{
  size_t i;
  const iso_preset *ps = NULL;
  const char *s;
  if (m == NULL)
    return CONT_EINVAL;
  if (preset == NULL)
    {
      snprintf (m->err, sizeof m->err, "iso_model_preset: no preset given");
      return CONT_EINVAL;
    }
  for (i = 0; i < m->T->npresets; i++)
    if (strcmp (m->T->presets[i].name, preset) == 0)
      ps = &m->T->presets[i];
  if (ps == NULL)
    {
      const char *cand[32], *near;
      size_t n = 0;
      for (i = 0; i < m->T->npresets && n < 32; i++)
        cand[n++] = m->T->presets[i].name;
      near = iso_suggest (preset, cand, n);
      snprintf (m->err, sizeof m->err,
                "model '%s' has no preset '%s'%s%s%s (see 'isocont models')",
                m->T->name, preset, near ? " (did you mean '" : "",
                near ? near : "", near ? "'?)" : "");
      return ISO_EUNKNOWN;
    }
  s = ps->settings;
  while (s != NULL && *s != '\0')
    {
      char item[256];
      const char *comma = strchr (s, ',');
      size_t len = comma ? (size_t) (comma - s) : strlen (s);
      int st;
      if (len >= sizeof item)
        {
          snprintf (m->err, sizeof m->err,
                    "preset '%s' of model '%s': setting too long", preset,
                    m->T->name);
          return CONT_EINVAL;
        }
      memcpy (item, s, len);
      item[len] = '\0';
      m->in_preset = 1;
      st = len > 0 ? iso_model_set_str (m, item) : CONT_OK;
      m->in_preset = 0;
      if (st != CONT_OK)
        return st;
      s = comma ? comma + 1 : NULL;
    }
  return CONT_OK;
}

int
iso_model_build (iso_model *m)
{
  int st;
  size_t i, np;
  if (m == NULL)
    return CONT_EINVAL;
  m->err[0] = '\0';
  m->warn[0] = '\0';
  m->why[0] = '\0';
  m->built = 0;
  st = iso_model_type_resolve (m->T, m->nset,
                               (const char *const *) m->nameptr, m->values,
                               m->p + 1, m->opt, m->err, m->warn,
                               sizeof m->err);
  if (st != CONT_OK)
    {
      if (m->err[0] == '\0')
        snprintf (m->err, sizeof m->err, "model '%s': invalid parameters",
                  m->T->name);
      return st < 0 ? st : ISO_EPARAM;
    }
  if (m->twice[0] != '\0')
    {
      size_t used = strlen (m->warn);
      snprintf (m->warn + used, sizeof m->warn - used, "%s%s",
                used > 0 ? "; " : "", m->twice);
    }
  for (i = 1; i <= m->T->ngroups; i++)
    if (!isfinite (m->p[i]))
      {
        snprintf (m->err, sizeof m->err,
                  "model '%s': parameter '%s' is not finite", m->T->name,
                  m->pnames[i]);
        return ISO_EPARAM;
      }
  memset (&m->sys, 0, sizeof m->sys);
  st = iso_model_type_system (m->T, m->p + 1, m->opt, m->data, &m->sys);
  if (st != CONT_OK)
    {
      if (m->err[0] == '\0')
        snprintf (m->err, sizeof m->err,
                  "model '%s': cannot build the system (%s)", m->T->name,
                  iso_strerror (st));
      return st < 0 ? st : ISO_EPARAM;
    }
  np = 1 + m->T->ngroups;
  if (m->sys.np != np || m->sys.iomega != 0 || m->sys.mck == NULL)
    {
      snprintf (m->err, sizeof m->err,
                "model '%s': system does not follow the p[0] = Omega "
                "convention (np %zu, want %zu)", m->T->name, m->sys.np, np);
      return CONT_EINVAL;
    }
  if (m->sys.pnames == NULL)
    m->sys.pnames = m->pnames;
  m->flags = iso_model_type_flags (m->T, m->p + 1, m->opt, m->why,
                                   sizeof m->why);
  m->built = 1;
  return CONT_OK;
}

const iso_model_type *
iso_model_type_of (const iso_model *m)
{
  return m ? m->T : NULL;
}

const hb_system *
iso_model_system (const iso_model *m)
{
  return (m && m->built) ? &m->sys : NULL;
}

const double *
iso_model_p (const iso_model *m)
{
  return m ? m->p : NULL;
}

size_t
iso_model_np (const iso_model *m)
{
  return m ? 1 + m->T->ngroups : 0;
}

const char *const *
iso_model_pnames (const iso_model *m)
{
  return m ? (const char *const *) m->pnames : NULL;
}

size_t
iso_model_pindex (const iso_model *m, const char *name)
{
  size_t i;
  if (m == NULL || name == NULL)
    return (size_t) -1;
  if (strcmp (name, "Omega") != 0
      && (name = iso_model_type_param_name (m->T, name)) == NULL)
    return (size_t) -1; /* an alias stands for its parameter */
  for (i = 0; i <= m->T->ngroups; i++)
    if (strcmp (m->pnames[i], name) == 0)
      return i;
  return (size_t) -1;
}

size_t
iso_model_settings (const iso_model *m, const char *const **names,
                    const double **values)
{
  if (names != NULL)
    *names = m != NULL ? (const char *const *) m->nameptr : NULL;
  if (values != NULL)
    *values = m != NULL ? m->values : NULL;
  return m != NULL ? m->nset : 0;
}

const double *
iso_model_options (const iso_model *m)
{
  return m ? m->opt : NULL;
}

const char *
iso_model_errmsg (const iso_model *m)
{
  return m ? m->err : "no model";
}

const char *
iso_model_warning (const iso_model *m)
{
  return m ? m->warn : "";
}

int
iso_model_output (const iso_model *m, const hb_plan *hp, const double X[],
                  const double p[], iso_output *out)
{
  if (m == NULL || hp == NULL || X == NULL || p == NULL || out == NULL)
    return CONT_EINVAL;
  if (!m->built)
    return CONT_EINVAL;
  if (m->T->output == NULL)
    return CONT_ENOTSUP;
  return m->T->output (hp, X, p, m->data, out);
}

int
iso_model_integrate (const iso_model *m, const double p[], const hb_plan *hp,
                     double y[], double X[])
{
  td_params tp;
  if (m == NULL || p == NULL || hp == NULL || y == NULL || X == NULL)
    return CONT_EINVAL;
  if (!m->built)
    return CONT_EINVAL;
  if (m->T->integrate != NULL)
    return m->T->integrate (m->data, p, hp, y, X);
  if (m->sys.fdres != NULL)
    return CONT_ENOTSUP;
  tp = td_params_default ();
  return td_steady (&m->sys, p, p[0], y, hp, &tp, X, NULL);
}

size_t
iso_model_nstate (const iso_model *m)
{
  if (m == NULL)
    return 0;
  if (m->T->integrate != NULL)
    return m->T->nstate;
  return 2 * (m->built ? m->sys.ndof : 1);
}

unsigned
iso_model_flags (const iso_model *m)
{
  if (m == NULL)
    return HB_ALL;
  return m->built ? m->flags : m->T->default_flags;
}

const char *
iso_model_flags_reason (const iso_model *m)
{
  return (m && m->built) ? m->why : "";
}
