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
#include "iso_sdof.h"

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

/* Other names of the damping ratio, so every model takes zeta and xi. */
static const iso_param_alias linear_aliases[] = { { "zeta", "xi" } };

static const iso_resolve_spec linear_spec = {
  NULL, 0, sizeof linear_checks / sizeof linear_checks[0], linear_checks,
  sizeof linear_derive / sizeof linear_derive[0], linear_derive, NULL,
  1, linear_aliases, NULL
};

/* p = (Omega, xi, Zhat): M = 1, C = 2 xi, K = 1 (iso_sdof_unit_mck) and
 * the base excitation Omega^2 Zhat sin(Omega tau). */
static int
linear_excite (const hb_plan *hp, double omega, size_t np, const double p[],
               double Fex[], void *params)
{
  (void) np;
  (void) params;
  return iso_sdof_base_excite (hp, omega, p[2], Fex);
}

static int
linear_system (const double g[], const double opt[], void *data,
               hb_system *sys)
{
  (void) g;
  (void) opt;
  (void) data;
  iso_sdof_system (sys, 3, iso_sdof_unit_mck, linear_excite, NULL);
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
  return iso_sdof_omega0 (linear_params,
                          sizeof linear_params / sizeof linear_params[0],
                          T_M, T_K, nset, names, values);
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
  NULL, /* flags_t: always default_flags */
};
