/* isolators/models/duffing.c -- the Duffing oscillator, force- and base-excited.
 *
 * Part of isocont.  Force-excited ("duffing", doc/models.md):
 *
 *     x'' + 2 zeta x' + x + beta x^3 = F cos(Omega tau),
 *
 * from m x.. + c x. + k x + k3 x^3 = f0 cos(omega t) with omega0 =
 * sqrt(k/m), length unit 1 m: zeta = c/(2 sqrt(k m)), beta = k3/k,
 * F = f0/k.  A1 = |x1| = sqrt(a1^2 + b1^2); phase = atan2(-b1, a1) (phase
 * of x relative to the force, negative = lag).  Single harmonic:
 * [(1 - Omega^2 + 3/4 beta A^2)^2 + (2 zeta Omega)^2] A^2 = F^2.
 *
 * Base-excited ("duffing-base"): relative displacement u = x - z, base
 * z = Z sin(omega t), length scale a:
 *
 *     u^'' + 2 zeta u^' + u^ + beta u^3 = Omega^2 Zhat sin(Omega tau),
 *
 * beta = k3 a^2 / k, Zhat = Z/a; A1 = T_a of doc/models.md, Conventions.
 *
 * Settings: each group is fixed by the last setting among itself and its
 * physical counterpart (zeta/c, beta/k3, F/f0, Zhat/Z), the counterpart
 * using the current m, k, a. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_resolve.h"
#include "iso_sdof.h"

/* ---- force-excited --------------------------------------------------- */

static const iso_param_info duffing_params[] = {
  { "zeta", ISO_GROUP, "1", 0.01, "damping ratio c / (2 sqrt(k m))" },
  { "beta", ISO_GROUP, "1", 1.0, "cubic stiffness k3 / k (x in m)" },
  { "F", ISO_GROUP, "1", 0.1, "force amplitude f0 / k (m)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "mass" },
  { "k", ISO_PHYSICAL, "N/m", 1.0, "linear stiffness" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets zeta)" },
  { "k3", ISO_PHYSICAL, "N/m^3", NAN, "cubic stiffness (sets beta)" },
  { "f0", ISO_PHYSICAL, "N", NAN, "force amplitude (sets F)" },
};

static const iso_preset duffing_presets[] = {
  { "spec9-z001", "doc/validation.md peer target: zeta = 0.01, beta = 1, F = 0.1",
    "zeta=0.01,beta=1,F=0.1" },
  { "spec9-z005", "doc/validation.md peer target: zeta = 0.05, beta = 1, F = 0.1",
    "zeta=0.05,beta=1,F=0.1" },
};

/* Table indices; duffing-base has Zhat, Z, a where duffing has F, f0. */
enum { T_ZETA, T_BETA, T_F, T_M, T_K, T_C, T_K3, T_F0, T_Z = T_F0, T_A };
#define T_ZHAT T_F

/* Checks shared by both: the scales first, the groups last. */
#define DUFFING_CHECK_MK                                                    \
  { T_M, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,                               \
    "%s: mass m must be > 0 (got %g)", NULL },                             \
  { T_K, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,                               \
    "%s: stiffness k must be > 0 (got %g)", NULL }
#define DUFFING_CHECK_ZETA_BETA                                             \
  { T_ZETA, ISO_CHECK_AFTER, ISO_REQ_NONNEG_FINITE,                        \
    "%s: damping ratio zeta must be >= 0 (got %g)", NULL },                \
  { T_BETA, ISO_CHECK_AFTER, ISO_REQ_FINITE, "%s: beta must be finite",    \
    NULL }
/* zeta = c / (2 sqrt(k m)) after c. */
#define DUFFING_DERIVE_ZETA                                                 \
  { T_ZETA, ISO_DERIVE_ROOT, 2.0, 1, 3, { T_C, T_K, T_M }, NULL,           \
    ISO_REQ_NONNEG, "%s: damping c must be >= 0 (got %g)" }

static const iso_check duffing_checks[] = {
  DUFFING_CHECK_MK,
  DUFFING_CHECK_ZETA_BETA,
  { T_F, ISO_CHECK_AFTER, ISO_REQ_NONNEG_FINITE,
    "%s: force amplitude F must be >= 0 (got %g)", NULL },
};

/* zeta after c, beta = k3 / k after k3 (length unit 1 m), F = f0 / k
 * after f0. */
static const iso_derivation duffing_derive[] = {
  DUFFING_DERIVE_ZETA,
  { T_BETA, ISO_DERIVE_RATIO, 1.0, 1, 2, { T_K3, T_K }, NULL, ISO_REQ_NONE,
    NULL },
  { T_F, ISO_DERIVE_RATIO, 1.0, 1, 2, { T_F0, T_K }, NULL, ISO_REQ_NONE,
    NULL },
};

/* Other names of the damping ratio, so every model takes zeta and xi. */
static const iso_param_alias duffing_aliases[] = { { "xi", "zeta" } };

static const iso_resolve_spec duffing_spec = {
  NULL, 0, sizeof duffing_checks / sizeof duffing_checks[0], duffing_checks,
  sizeof duffing_derive / sizeof duffing_derive[0], duffing_derive, NULL,
  1, duffing_aliases, NULL
};

/* p = (Omega, zeta, beta, F or Zhat): M = 1, C = 2 zeta, K = 1
 * (iso_sdof_unit_mck). */

/* f = beta q^3, df/dq = 3 beta q^2, df/dq' = 0 (pointwise). */
static int
duffing_force (size_t ndof, size_t nt, const double theta[], const double q[],
               const double qd[], size_t np, const double p[], double f[],
               double df_dq[], double df_dqd[], void *params)
{
  size_t j;
  double beta = p[2];
  (void) ndof;
  (void) theta;
  (void) qd;
  (void) np;
  (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = beta * q[j] * q[j] * q[j];
      if (df_dq != NULL)
        df_dq[j] = 3.0 * beta * q[j] * q[j];
      if (df_dqd != NULL)
        df_dqd[j] = 0.0;
    }
  return 0;
}

/* F cos(Omega tau): cos coefficient of harmonic 1. */
static int
duffing_excite (const hb_plan *hp, double omega, size_t np, const double p[],
                double Fex[], void *params)
{
  size_t ia = hb_plan_index (hp, 1, HB_COS, 0);
  (void) omega;
  (void) np;
  (void) params;
  if (ia == (size_t) -1)
    return -1;
  Fex[ia] = p[3];
  return 0;
}

/* Omega^2 Zhat sin(Omega tau): sin coefficient of harmonic 1. */
static int
duffing_base_excite (const hb_plan *hp, double omega, size_t np,
                     const double p[], double Fex[], void *params)
{
  (void) np;
  (void) params;
  return iso_sdof_base_excite (hp, omega, p[3], Fex);
}

static int
duffing_system_any (int base, hb_system *sys)
{
  iso_sdof_system (sys, 4, iso_sdof_unit_mck,
                   base ? duffing_base_excite : duffing_excite, NULL);
  sys->force = duffing_force;
  sys->force_jac = HB_JAC_LOCAL;
  return CONT_OK;
}

static int
duffing_system (const double g[], const double opt[], void *data,
                hb_system *sys)
{
  (void) g;
  (void) opt;
  (void) data;
  return duffing_system_any (0, sys);
}

static int
duffing_output (const hb_plan *hp, const double X[], const double p[],
                const void *data, iso_output *out)
{
  (void) p;
  (void) data;
  return iso_output_force_excited (hp, X, out);
}

/* omega0 = sqrt(k/m) from the settings of the table params[0..n-1]. */
static double
duffing_omega0_of (const iso_param_info *params, size_t n, size_t nset,
                   const char *const names[], const double values[])
{
  return iso_sdof_omega0 (params, n, T_M, T_K, nset, names, values);
}

static double
duffing_omega0 (size_t nset, const char *const names[], const double values[])
{
  return duffing_omega0_of (duffing_params,
                            sizeof duffing_params / sizeof duffing_params[0],
                            nset, names, values);
}

const iso_model_type iso_duffing_type = {
  "duffing",
  "Force-excited Duffing oscillator x'' + 2 zeta x' + x + beta x^3 = "
  "F cos(Omega tau); A1 = |x1|, the first-harmonic amplitude (doc/models.md).",
  sizeof duffing_params / sizeof duffing_params[0],
  duffing_params,
  3,
  sizeof duffing_presets / sizeof duffing_presets[0],
  duffing_presets,
  0,
  HB_ODD,
  0,
  NULL,
  0,
  duffing_system,
  duffing_output,
  NULL,
  0,
  duffing_omega0,
  { 0.5, 3.0 },
  &duffing_spec, iso_resolve_table, NULL,
  NULL, /* flags_t: always default_flags */
};

/* ---- base-excited ------------------------------------------------------ */

static const iso_param_info duffing_base_params[] = {
  { "zeta", ISO_GROUP, "1", 0.01, "damping ratio c / (2 sqrt(k m))" },
  { "beta", ISO_GROUP, "1", 1.0, "cubic stiffness k3 a^2 / k" },
  { "Zhat", ISO_GROUP, "1", 0.1, "base amplitude Z / a" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "mass" },
  { "k", ISO_PHYSICAL, "N/m", 10000.0, "linear stiffness" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets zeta)" },
  { "k3", ISO_PHYSICAL, "N/m^3", NAN, "cubic stiffness (sets beta)" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base amplitude (sets Zhat = Z / a)" },
  { "a", ISO_PHYSICAL, "m", 0.01, "length scale of u^ = u / a" },
};

static const iso_preset duffing_base_presets[] = {
  { "hardening", "hardening isolator: zeta = 0.05, beta = 1, Zhat = 0.1",
    "zeta=0.05,beta=1,Zhat=0.1" },
};

static const iso_check duffing_base_checks[] = {
  DUFFING_CHECK_MK,
  { T_A, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,
    "%s: length scale a must be > 0 (got %g)", NULL },
  DUFFING_CHECK_ZETA_BETA,
  { T_ZHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE_FINITE,
    "%s: base amplitude Zhat must be > 0 (got %g)", NULL },
};

/* beta = k3 a^2 / k. */
static double
duffing_base_beta (const double v[])
{
  return v[T_K3] * v[T_A] * v[T_A] / v[T_K];
}

/* zeta after c, beta after k3, Zhat = Z / a after Z. */
static const iso_derivation duffing_base_derive[] = {
  DUFFING_DERIVE_ZETA,
  { T_BETA, ISO_DERIVE_FN, 1.0, 1, 3, { T_K3, T_A, T_K }, duffing_base_beta,
    ISO_REQ_NONE, NULL },
  { T_ZHAT, ISO_DERIVE_RATIO, 1.0, 1, 2, { T_Z, T_A }, NULL,
    ISO_REQ_POSITIVE, "%s: base amplitude Z must be > 0 (got %g)" },
};

static const iso_resolve_spec duffing_base_spec = {
  NULL, 0, sizeof duffing_base_checks / sizeof duffing_base_checks[0],
  duffing_base_checks,
  sizeof duffing_base_derive / sizeof duffing_base_derive[0],
  duffing_base_derive, NULL, 1, duffing_aliases, NULL
};

static int
duffing_base_system (const double g[], const double opt[], void *data,
                     hb_system *sys)
{
  (void) g;
  (void) opt;
  (void) data;
  return duffing_system_any (1, sys);
}

static int
duffing_base_output (const hb_plan *hp, const double X[], const double p[],
                     const void *data, iso_output *out)
{
  (void) data;
  return iso_output_base_excited (hp, X, p[3], out);
}

static double
duffing_base_omega0 (size_t nset, const char *const names[],
                     const double values[])
{
  return duffing_omega0_of (duffing_base_params,
                            sizeof duffing_base_params
                                / sizeof duffing_base_params[0],
                            nset, names, values);
}

const iso_model_type iso_duffing_base_type = {
  "duffing-base",
  "Base-excited Duffing isolator u'' + 2 zeta u' + u + beta u^3 = "
  "Omega^2 Zhat sin(Omega tau) (relative displacement); A1 = absolute "
  "transmissibility T_a (doc/models.md).",
  sizeof duffing_base_params / sizeof duffing_base_params[0],
  duffing_base_params,
  3,
  sizeof duffing_base_presets / sizeof duffing_base_presets[0],
  duffing_base_presets,
  1,
  HB_ODD,
  0,
  NULL,
  0,
  duffing_base_system,
  duffing_base_output,
  NULL,
  0,
  duffing_base_omega0,
  { 0.5, 3.0 },
  &duffing_base_spec, iso_resolve_table, NULL,
  NULL, /* flags_t: always default_flags */
};
