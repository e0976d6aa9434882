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
cli_close_model (iso_model *m, iso_model_type *owned)
{
  iso_model_free (m);
  cli_model_type_close (owned);
}

int
cli_system_scale (const iso_model *m, iso_frf_params *par, double *xref,
                  double *wref)
{
  const nsys *S = m ? nsys_of_type (iso_model_type_of (m)) : NULL;
  const double *p;
  double x, w, mmax = 0.0;
  size_t i;
  if (S == NULL || par == NULL)
    return 0;
  p = iso_model_p (m);
  w = par->omega_start > 0 ? sqrt (par->omega_start * par->omega_end)
                           : 0.5 * par->omega_end;
  for (i = 0; i < S->ndof; i++)
    mmax = fmax (mmax, S->M[i * S->ndof + i]);
  if (!S->has_base)
    return 0; /* force-excited: no reliable displacement scale */
  x = 10 * fabs (nsys_value_eval (S->base_amp, p));
  if (!(x > 0) || !isfinite (x) || !(w > 0) || !isfinite (w)
      || !(mmax > 0))
    return 0;
  if (x >= 0.1 && x <= 10 && w >= 0.1 && w <= 10)
    return 0;
  if (iso_frf_params_scale (par, x, w, mmax * w * w * x) != CONT_OK)
    return 0;
  if (xref)
    *xref = x;
  if (wref)
    *wref = w;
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
