/* isolators/models/linear.c -- the base-excited linear (Voigt) isolator.
 *
 * Part of isocont.  Relative displacement u = x - z of a mass on a linear
 * spring k and a viscous damper c, base z = Z sin(omega t).  With
 * omega0 = sqrt(k/m), tau = omega0 t, Omega = omega/omega0,
 * xi = c/(2 sqrt(k m)), u^ = u/a, Zhat = Z/a (SPEC §0, §5.1):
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

static int
linear_resolve (size_t nset, const char *const names[], const double values[],
                double g[], double opt[], char *err, char *warn, size_t errlen)
{
  double xi = linear_params[0].def, Zhat = linear_params[1].def;
  double m = 1.0, k = 10000.0, c = NAN, Z = NAN, a = 0.01;
  int xi_from_c = 0, Zhat_from_Z = 0;
  size_t i;
  (void) opt;
  warn[0] = '\0';
  for (i = 0; i < nset; i++)
    {
      const char *nm = names[i];
      double v = values[i];
      if (strcmp (nm, "xi") == 0)
        xi = v, xi_from_c = 0;
      else if (strcmp (nm, "Zhat") == 0)
        Zhat = v, Zhat_from_Z = 0;
      else if (strcmp (nm, "m") == 0)
        m = v;
      else if (strcmp (nm, "k") == 0)
        k = v;
      else if (strcmp (nm, "c") == 0)
        c = v, xi_from_c = 1;
      else if (strcmp (nm, "Z") == 0)
        Z = v, Zhat_from_Z = 1;
      else if (strcmp (nm, "a") == 0)
        a = v;
      else
        {
          snprintf (err, errlen, "linear: unknown parameter '%s'", nm);
          return ISO_EUNKNOWN;
        }
    }
  if (!(m > 0))
    return snprintf (err, errlen, "linear: mass m must be > 0 (got %g)", m),
           ISO_EPARAM;
  if (!(k > 0))
    return snprintf (err, errlen, "linear: stiffness k must be > 0 (got %g)",
                     k), ISO_EPARAM;
  if (!(a > 0))
    return snprintf (err, errlen, "linear: length scale a must be > 0 (got %g)",
                     a), ISO_EPARAM;
  if (xi_from_c)
    {
      if (!(c >= 0))
        return snprintf (err, errlen,
                         "linear: damping c must be >= 0 (got %g)", c),
               ISO_EPARAM;
      xi = c / (2.0 * sqrt (k * m));
    }
  if (Zhat_from_Z)
    {
      if (!(Z > 0))
        return snprintf (err, errlen,
                         "linear: base amplitude Z must be > 0 (got %g)", Z),
               ISO_EPARAM;
      Zhat = Z / a;
    }
  if (!(xi >= 0) || !isfinite (xi))
    return snprintf (err, errlen, "linear: damping ratio xi must be >= 0 "
                     "(got %g)", xi), ISO_EPARAM;
  if (!(Zhat > 0) || !isfinite (Zhat))
    return snprintf (err, errlen, "linear: base amplitude Zhat must be > 0 "
                     "(got %g)", Zhat), ISO_EPARAM;
  g[0] = xi;
  g[1] = Zhat;
  return CONT_OK;
}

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
  double m = 1.0, k = 10000.0;
  size_t i;
  for (i = 0; i < nset; i++)
    {
      if (strcmp (names[i], "m") == 0)
        m = values[i];
      else if (strcmp (names[i], "k") == 0)
        k = values[i];
    }
  return (m > 0 && k > 0) ? sqrt (k / m) : NAN;
}

const iso_model_type iso_linear_type = {
  "linear",
  "Base-excited linear Voigt isolator u'' + 2 xi u' + u = Omega^2 Zhat "
  "sin(Omega tau); A1 = absolute transmissibility T_a (SPEC §0).",
  sizeof linear_params / sizeof linear_params[0],
  linear_params,
  2,
  sizeof linear_presets / sizeof linear_presets[0],
  linear_presets,
  1,
  HB_ODD,
  0,
  linear_resolve,
  0,
  linear_system,
  linear_output,
  NULL,
  0,
  linear_omega0,
  { 0.05, 5.0 },
  NULL, NULL, NULL,
};
