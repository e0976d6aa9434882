/* tests/fixtures.h -- systems shared by several test programs (static
 * inline: a program uses what it needs, the rest costs nothing).
 *
 * The one-DOF oscillator with the damping ratio at p[1]:
 *   M = 1, C = 2 p[1], K = 1
 * and on it the Duffing oscillator of doc/models.md, in p = (Omega, zeta,
 * beta, F):
 *   x'' + 2 zeta x' + x + beta x^3 = F cos(Omega tau).
 * nsys helpers: a value that refers to parameter ip.  Model helpers (with
 * iso.h): a built model of a registered type, a parameter by name, and
 * the check that a setting is rejected naming its parameter.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISOCONT_TESTS_FIXTURES_H
#define ISOCONT_TESTS_FIXTURES_H

#include <stddef.h>
#include "hb.h"

/* Parameters of the Duffing fixture. */
enum
{
  FX_OMEGA = 0,
  FX_ZETA,
  FX_BETA,
  FX_F,
  FX_DUFFING_NP
};

/* hb_mck_fn of the oscillator M = 1, C = 2 p[1], K = 1. */
static inline int
fx_osc_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
            double K[], void *params)
{
  (void) ndof, (void) np, (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[FX_ZETA];
  K[0] = 1.0;
  return 0;
}

/* hb_force_fn of the Duffing spring f = beta q^3 (df/dq = 3 beta q^2). */
static inline int
fx_duffing_force (size_t ndof, size_t nt, const double theta[],
                  const double q[], const double qd[], size_t np,
                  const double p[], double f[], double df_dq[],
                  double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) theta, (void) qd, (void) np, (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = p[FX_BETA] * q[j] * q[j] * q[j];
      if (df_dq)
        df_dq[j] = 3.0 * p[FX_BETA] * q[j] * q[j];
    }
  return 0;
}

/* hb_excite_fn: F cos(Omega tau). */
static inline int
fx_duffing_excite (const hb_plan *hp, double omega, size_t np,
                   const double p[], double Fex[], void *params)
{
  (void) omega, (void) np, (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = p[FX_F];
  return 0;
}

/* A one-DOF hb_system with Omega at p[0]: np parameters, the callbacks
 * given (force, excite NULL: none) and force_jac (HB_JAC_*). */
static inline hb_system
fx_sdof (size_t np, hb_mck_fn mck, hb_force_fn force, unsigned force_jac,
         hb_excite_fn excite)
{
  hb_system sys = { 0 };
  sys.ndof = 1;
  sys.np = np;
  sys.iomega = 0;
  sys.mck = mck;
  sys.force = force;
  sys.force_jac = force_jac;
  sys.excite = excite;
  return sys;
}

/* The Duffing oscillator as an hb_system (pointwise force, local
 * Jacobian). */
static inline hb_system
fx_duffing_system (void)
{
  return fx_sdof (FX_DUFFING_NP, fx_osc_mck, fx_duffing_force, HB_JAC_LOCAL,
                  fx_duffing_excite);
}

#ifdef ISO_NSYS_H
/* An nsys value that refers to parameter ip (the value field unused). */
static inline nsys_value
fx_nsys_param (int ip)
{
  nsys_value x;
  x.v = 0.0;
  x.ip = ip;
  return x;
}
#endif

#ifdef ISO_H
#include <math.h>
#include <string.h>
#include "tap.h"

/* A model of type 'type' with preset (NULL: none) and the settings
 * sets[0..nsets-1] applied in order, then built; *st is the status of
 * the first step that failed, else of the build.  NULL (and *st =
 * CONT_EINVAL) when the type is unknown or out of memory. */
static inline iso_model *
fx_model (const char *type, const char *preset, const char *const sets[],
          size_t nsets, int *st)
{
  const iso_model_type *T = iso_model_lookup (type);
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  size_t i;
  *st = CONT_EINVAL;
  if (!m)
    return NULL;
  if (preset && (*st = iso_model_preset (m, preset)) != CONT_OK)
    return m;
  for (i = 0; i < nsets; i++)
    if ((*st = iso_model_set_str (m, sets[i])) != CONT_OK)
      return m;
  *st = iso_model_build (m);
  return m;
}

/* The value of parameter 'name' of m, NaN if it has none. */
static inline double
fx_pget (const iso_model *m, const char *name)
{
  size_t i = iso_model_pindex (m, name);
  return i == (size_t) -1 ? NAN : iso_model_p (m)[i];
}

/* One TAP line: 'setting' applied after preset to a model of type 'type'
 * makes the build fail with ISO_EPARAM and a message naming 'name'. */
static inline void
fx_rejected (const char *type, const char *preset, const char *setting,
             const char *name)
{
  iso_model *mb = iso_model_alloc (iso_model_lookup (type));
  int st;
  iso_model_preset (mb, preset);
  iso_model_set_str (mb, setting);
  st = iso_model_build (mb);
  tap_ok (st == ISO_EPARAM && strstr (iso_model_errmsg (mb), name) != NULL,
          "'%s' rejected: %s", setting, iso_model_errmsg (mb));
  iso_model_free (mb);
}
#endif

#endif /* ISOCONT_TESTS_FIXTURES_H */
