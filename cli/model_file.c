/* cli/model_file.c -- "MODEL --model FILE": the model type of a command,
 * from the built-in registry or from a system file (doc/systems.md).
 *
 * Part of isocont.  One helper for frf, validate, folds, sweep and
 * optimise: "system --model FILE.json" (or "--model FILE.json" alone)
 * reads the file (nsys_read_file, which also takes six-DOF mount files)
 * and turns it into a run-time model type (nsys_model_type) that the
 * caller frees after its models; any other name is looked up in the
 * registry, and "--model" with it is a usage error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso_io.h"
#include "nsys.h"
#include "args.h"
#include "out.h"

const iso_model_type *
cli_model_type_open (const char *cmd, const char *name, const char *file,
                     iso_model_type **owned)
{
  const iso_model_type *T;
  char err[1024];
  nsys *S = NULL;
  iso_model_type *N;
  size_t i;
  int st;
  *owned = NULL;
  if (file != NULL)
    {
      if (name != NULL && strcmp (name, "system") != 0)
        {
          fprintf (stderr, "isocont %s: --model FILE describes a system: use "
                   "'isocont %s system --model %s' (not model '%s')\n", cmd,
                   cmd, file, name);
          return NULL;
        }
      st = nsys_read_file (file, &S, err, sizeof err);
      if (st != CONT_OK)
        {
          fprintf (stderr, "isocont %s: %s\n", cmd, err);
          return NULL;
        }
      N = nsys_model_type (S, err, sizeof err);
      nsys_free (S); /* the type keeps a copy */
      if (N == NULL)
        {
          fprintf (stderr, "isocont %s: %s: %s\n", cmd, file, err);
          return NULL;
        }
      *owned = N;
      return N;
    }
  if (name == NULL)
    {
      fprintf (stderr, "isocont %s: no model given (see isocont models, or "
               "'system --model FILE.json')\n", cmd);
      return NULL;
    }
  if (strcmp (name, "system") == 0)
    {
      fprintf (stderr, "isocont %s: model 'system' needs --model FILE.json "
               "(a system file, see doc/systems.md)\n", cmd);
      return NULL;
    }
  T = iso_model_lookup (name);
  if (T == NULL)
    {
      const char *near = cli_near_model (name);
      fprintf (stderr, "isocont %s: unknown model '%s'", cmd, name);
      if (near != NULL)
        fprintf (stderr, " (did you mean '%s'?)", near);
      fprintf (stderr, "; known models:");
      for (i = 0; i < iso_model_count (); i++)
        fprintf (stderr, " %s", iso_model_nth (i)->name);
      fprintf (stderr, " (or system --model FILE.json)\n");
      return NULL;
    }
  return T;
}

void
cli_model_type_close (iso_model_type *owned)
{
  nsys_model_type_free (owned);
}

/* The model of type T with the settings in order, built.  NULL on
 * error, with the message in err (if errlen > 0). */
static iso_model *
model_of_type (const iso_model_type *T, const cli_setting *set, size_t nset,
               char *err, size_t errlen)
{
  iso_model *m = iso_model_alloc (T);
  size_t i;
  int st = CONT_OK;
  if (m == NULL)
    {
      if (errlen > 0)
        snprintf (err, errlen, "out of memory");
      return NULL;
    }
  for (i = 0; i < nset && st == CONT_OK; i++)
    st = set[i].is_preset ? iso_model_preset (m, set[i].arg)
                          : iso_model_set_str (m, set[i].arg);
  if (st == CONT_OK)
    st = iso_model_build (m);
  if (st != CONT_OK)
    {
      if (errlen > 0)
        snprintf (err, errlen, "%s", iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  return m;
}

iso_model *
cli_open_model (const char *cmd, const char *name, const char *file,
                const cli_setting *set, size_t nset, iso_model_type **owned)
{
  const iso_model_type *T = cli_model_type_open (cmd, name, file, owned);
  iso_model *m;
  char err[1024];
  if (T == NULL)
    return NULL;
  m = model_of_type (T, set, nset, err, sizeof err);
  if (m == NULL)
    {
      fprintf (stderr, "isocont %s: %s\n", cmd, err);
      cli_model_type_close (*owned);
      *owned = NULL;
      return NULL;
    }
  if (iso_model_warning (m)[0] != '\0')
    fprintf (stderr, "isocont %s: warning: %s\n", cmd, iso_model_warning (m));
  return m;
}

void
cli_harmonic_set_note (const char *cmd, const iso_model *m, int flags)
{
  const char *why = iso_model_flags_reason (m);
  if (why[0] == '\0')
    return;
  if (flags < 0 && iso_model_flags (m) != iso_model_type_of (m)->default_flags)
    fprintf (stderr, "isocont %s: harmonic set 'all' chosen, the start at "
             "the static equilibrium: %s\n", cmd, why);
  else if (flags == (int) HB_ODD && iso_model_flags (m) == HB_ALL)
    fprintf (stderr, "isocont %s: warning: --harmonic-set odd is wrong for "
             "this model: %s; the odd set is used as asked\n", cmd, why);
}

void
cli_close_model (iso_model *m, iso_model_type *owned)
{
  iso_model_free (m);
  cli_model_type_close (owned);
}

int
cli_system_samples (const iso_model *m, iso_frf_params *par)
{
  const nsys *S = m ? nsys_of_type (iso_model_type_of (m)) : NULL;
  size_t nt;
  if (S == NULL || par == NULL || par->nt != 0)
    return 0;
  nt = nsys_hyst_nt (S, par->nh);
  if (nt == 0)
    return 0;
  par->nt = nt;
  return 1;
}

int
cli_system_scale (const iso_model *m, iso_frf_params *par, double *xref,
                  double *wref)
{
  const nsys *S = m ? nsys_of_type (iso_model_type_of (m)) : NULL;
  nsys_scales sc;
  int st;
  if (S == NULL || par == NULL)
    return 0;
  cli_system_samples (m, par);
  st = nsys_scales_get (S, iso_model_p (m), par->omega_start,
                        par->omega_end, par->nh, &sc);
  if (st != CONT_EINVAL && sc.nmodes > 0 && sc.nmodes_in_range == 0)
    fprintf (stderr, "isocont: warning: no natural frequency of the system "
             "(at rest, sliders stuck: %.6g .. %.6g rad per time unit) lies "
             "in the range [%g, %g]\n", sc.wn_min, sc.wn_max,
             par->omega_start, par->omega_end);
  if (st != CONT_OK || sc.unit)
    return 0;
  if (iso_frf_params_scale (par, sc.xref, sc.wref, sc.fref) != CONT_OK)
    return 0;
  if (xref)
    *xref = sc.xref;
  if (wref)
    *wref = sc.wref;
  return 1;
}

int
cli_system_scale_type (const iso_model_type *T, const cli_setting *set,
                       size_t nset, iso_frf_params *par, double *xref,
                       double *wref)
{
  iso_model *m;
  int scaled;
  if (T == NULL || par == NULL || nsys_of_type (T) == NULL)
    return 0;
  m = model_of_type (T, set, nset, NULL, 0);
  scaled = m != NULL && cli_system_scale (m, par, xref, wref);
  iso_model_free (m);
  return scaled;
}

/* Index of parameter name in T's table, (size_t) -1 if none. */
static size_t
param_index (const iso_model_type *T, const char *name)
{
  size_t k;
  for (k = 0; k < T->nparams; k++)
    if (strcmp (T->params[k].name, name) == 0)
      return k;
  return (size_t) -1;
}

/* Expands the settings (presets by their settings strings) into names[]
 * and values[] (at most cap); *si = 1 if one names a physical parameter
 * of T (also inside a preset).  Returns the count. */
static size_t
settings_flat (const iso_model_type *T, const cli_setting *set, size_t nset,
               char names[][64], double values[], size_t cap, int *si)
{
  size_t i, k, n = 0;
  *si = 0;
  for (i = 0; i < nset; i++)
    {
      const char *s = set[i].arg;
      if (set[i].is_preset)
        {
          s = NULL;
          for (k = 0; k < T->npresets; k++)
            if (strcmp (T->presets[k].name, set[i].arg) == 0)
              s = T->presets[k].settings;
        }
      while (s != NULL && *s != '\0' && n < cap)
        {
          const char *eq = strchr (s, '='), *comma = strchr (s, ',');
          size_t len = eq ? (size_t) (eq - s) : 0;
          if (eq != NULL && (comma == NULL || eq < comma) && len < 64)
            {
              memcpy (names[n], s, len);
              names[n][len] = '\0';
              values[n] = strtod (eq + 1, NULL);
              k = param_index (T, names[n]);
              if (k != (size_t) -1 && T->params[k].kind == ISO_PHYSICAL)
                *si = 1;
              n++;
            }
          s = (set[i].is_preset && comma) ? comma + 1 : NULL;
        }
    }
  return n;
}

int
cli_units_of (const iso_model *m, const cli_setting *set, size_t nset,
              int hz, cli_units *u)
{
  const iso_model_type *T = m ? iso_model_type_of (m) : NULL;
  const nsys *S = T ? nsys_of_type (T) : NULL;
  char names[64][64];
  const char *np[64];
  double values[64], w0;
  size_t n, i, ia, iz;
  int si;
  if (u == NULL)
    return 0;
  memset (u, 0, sizeof *u);
  u->hz = hz;
  u->w_scale = u->x_scale = NAN;
  if (T == NULL)
    return 0;
  if (S != NULL)
    {
      /* a system file: Omega is in rad per time unit of the file */
      u->on = hz;
      u->w_scale = 1.0;
      u->x_scale = S->normalise_base && S->has_base
                       ? fabs (nsys_value_eval (S->base_amp, iso_model_p (m)))
                       : 1.0;
      return u->on;
    }
  n = settings_flat (T, set, nset, names, values, 64, &si);
  for (i = 0; i < n; i++)
    np[i] = names[i];
  if ((!si && !hz) || T->omega0 == NULL || T->nparams > 64)
    return 0;
  w0 = T->omega0 (n, np, values);
  if (!(w0 > 0) || !isfinite (w0))
    return 0;
  u->on = 1;
  u->w_scale = w0;
  ia = param_index (T, "a");
  iz = iso_model_pindex (m, "Zhat");
  if (T->base_excited && ia != (size_t) -1
      && T->params[ia].kind == ISO_PHYSICAL && iz != (size_t) -1)
    {
      double a = T->params[ia].def;
      for (i = 0; i < n; i++)
        if (strcmp (np[i], "a") == 0)
          a = values[i]; /* the latest setting wins */
      u->x_scale = iso_model_p (m)[iz] * a;
    }
  return 1;
}
