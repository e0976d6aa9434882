/* isolators/models/linear.c -- the base-excited linear (Voigt) isolator.
 *
 * Part of isocont.  Relative displacement u = x - z of a mass on a linear
 * spring k and a viscous damper c, base z = Z sin(omega t).  With
 * omega0 = sqrt(k/m), tau = omega0 t, Omega = omega/omega0,
 * xi = c/(2 sqrt(k m)), u^ = u/a, Zhat = Z/a (doc/models.md):
 *
 *     u^'' + 2 xi u^' + u^ = Omega^2 Zhat sin(Omega tau).
 *
 * Closed form: T_a = sqrt(1 + (2 xi Omega)^2) / sqrt((1 - Omega^2)^2
 * + (2 xi Omega)^2), phase = atan2(2 xi Omega, 1) - atan2(2 xi Omega,
 * 1 - Omega^2).  A1 = T_a.
 *
 * Settings: xi is fixed by the last of {xi, c} (c with the current m, k);
 * Zhat by the last of {Zhat, Z} (Z with the current a). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_resolve.h"

static const iso_param_info linear_params[] = {
  { "xi", ISO_GROUP, "1", 0.05, "damping ratio c / (2 sqrt(k m))" },
  { "Zhat", ISO_GROUP, "1", 0.1, "base amplitude Z / a (T_a does not depend on it)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "mass" },
  { "k", ISO_PHYSICAL, "N/m", 10000.0, "spring stiffness" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets xi with m, k)" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base amplitude (sets Zhat = Z / a)" },
  { "a", ISO_PHYSICAL, "m", 0.01, "length scale of u^ = u / a" },
};

static const iso_preset linear_presets[] = {
  { "light", "lightly damped isolator, xi = 0.01 (peak ~ 50)", "xi=0.01" },
  { "table4-2", "linear column of Tables 4-2/4-3: xi = 0.01, peak T_a = 50.0",
    "xi=0.01,Zhat=0.008" },
};

enum { T_XI, T_ZHAT, T_M, T_K, T_C, T_Z, T_A };

static const iso_check linear_checks[] = {
  { T_M, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,
    "%s: mass m must be > 0 (got %g)", NULL },
  { T_K, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,
    "%s: stiffness k must be > 0 (got %g)", NULL },
  { T_A, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,
    "%s: length scale a must be > 0 (got %g)", NULL },
  { T_XI, ISO_CHECK_AFTER, ISO_REQ_NONNEG_FINITE,
    "%s: damping ratio xi must be >= 0 (got %g)", NULL },
  { T_ZHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE_FINITE,
    "%s: base amplitude Zhat must be > 0 (got %g)", NULL },
};

/* xi = c / (2 sqrt(k m)) after c, Zhat = Z / a after Z. */
static const iso_derivation linear_derive[] = {
  { T_XI, ISO_DERIVE_ROOT, 2.0, 1, 3, { T_C, T_K, T_M }, NULL,
    ISO_REQ_NONNEG, "%s: damping c must be >= 0 (got %g)" },
  { T_ZHAT, ISO_DERIVE_RATIO, 1.0, 1, 2, { T_Z, T_A }, NULL,
    ISO_REQ_POSITIVE, "%s: base amplitude Z must be > 0 (got %g)" },
};

static const iso_resolve_spec linear_spec = {
  NULL, 0, sizeof linear_checks / sizeof linear_checks[0], linear_checks,
  sizeof linear_derive / sizeof linear_derive[0], linear_derive, NULL
};

/* p = (Omega, xi, Zhat): M = 1, C = 2 xi, K = 1. */
static int
linear_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
            double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[1];
  K[0] = 1.0;
  return 0;
}

/* Base excitation: sin coefficient of harmonic 1 is Omega^2 Zhat. */
static int
linear_excite (const hb_plan *hp, double omega, size_t np, const double p[],
               double Fex[], void *params)
{
  size_t ib = hb_plan_index (hp, 1, HB_SIN, 0);
  (void) np;
  (void) params;
  if (ib == (size_t) -1)
    return -1;
  Fex[ib] = omega * omega * p[2];
  return 0;
}

static int
linear_system (const double g[], const double opt[], void *data,
               hb_system *sys)
{
  (void) g;
  (void) opt;
  (void) data;
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = 3;
  sys->iomega = 0;
  sys->mck = linear_mck;
  sys->force = NULL;
  sys->force_jac = HB_JAC_NONE;
  sys->excite = linear_excite;
  sys->params = NULL;
  return CONT_OK;
}

static int
linear_output (const hb_plan *hp, const double X[], const double p[],
               const void *data, iso_output *out)
{
  (void) data;
  return iso_output_base_excited (hp, X, p[2], out);
}

static double
linear_omega0 (size_t nset, const char *const names[], const double values[])
{
  double v[sizeof linear_params / sizeof linear_params[0]];
  iso_param_values (linear_params, sizeof v / sizeof v[0], nset, names,
                    values, v);
  return (v[T_M] > 0 && v[T_K] > 0) ? sqrt (v[T_K] / v[T_M]) : NAN;
}

const iso_model_type iso_linear_type = {
  "linear",
  "Base-excited linear Voigt isolator u'' + 2 xi u' + u = Omega^2 Zhat "
  "sin(Omega tau); A1 = absolute transmissibility T_a (doc/models.md).",
  sizeof linear_params / sizeof linear_params[0],
  linear_params,
  2,
  sizeof linear_presets / sizeof linear_presets[0],
  linear_presets,
  1,
  HB_ODD,
  0,
  NULL,
  0,
  linear_system,
  linear_output,
  NULL,
  0,
  linear_omega0,
  { 0.05, 5.0 },
  &linear_spec, iso_resolve_table, NULL,
};
