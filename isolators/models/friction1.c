/* isolators/models/friction1.c -- dry-friction isolator 1: QZS spring in series
 * with a Coulomb slider (thesis §3.3, SPEC §5.4).
 *
 * Part of isocont.  The whole nonlinear spring
 *   g(e) = kv e + kh (1 - L0 / sqrt(e^2 + a^2)) e
 * (kh: total horizontal stiffness) is in series with a slider of slip
 * force Fs, u = e + s; a viscous damper c acts on u' in parallel with the
 * whole element.  With k_ref = kv, omega0 = sqrt(kv/m), delta = L0/a,
 * gamma = kh/kv (QZS: delta = 2, gamma = 1), xi = c/(2 sqrt(kv m)),
 * Zhat = Z/a, Fs_hat = Fs/(kv a):
 *
 *   u'' + 2 xi u' + g^(e) = Omega^2 Zhat sin(Omega tau),
 *   g^(e) = e + gamma (1 - delta/sqrt(e^2 + 1)) e,
 *
 * stick: s' = 0, |g^(e)| < Fs_hat; slip: g^(e) = Fs_hat sgn(s').  Since g^
 * is odd and increasing (non-bistable parameters), e is the stop operator
 * of u with yield deflection y = g^-1(Fs_hat) (Newton, elements.h).
 * While slipping the mean of u is undetermined (no spring in parallel):
 * the default harmonic set is HB_ODD (centred slider, SPEC §5.4).
 * The slider carries the dead weight: Fs <= m g gives a warning.
 *
 * p = (Omega, delta, gamma, xi, Zhat, Fs_hat).  Force: hysteretic AFT
 * (HB_JAC_DENSE, exact Jacobian) or, with df=1, the H = 1 describing
 * function (elements.h).  Settings: each group is fixed by the later of
 * itself and its physical partner (delta/L0, gamma/kh, xi/c, Zhat/Z,
 * Fs_hat/Fs), converted with the current scales m, kv, a.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "elements.h"

#define F1_G 9.80665 /* standard gravity (m/s^2) for the Fs > m g check */

enum { G_DELTA, G_GAMMA, G_XI, G_ZHAT, G_FS, NG };
enum { P_M, P_KV, P_KH, P_L0, P_A, P_C, P_FS, P_Z, NPH };

static const iso_param_info f1_params[] = {
  { "delta", ISO_GROUP, "1", 2.0, "L0 / a, horizontal spring free length over its length at equilibrium (> 1)" },
  { "gamma", ISO_GROUP, "1", 1.0, "kh / kv, total horizontal over vertical stiffness (QZS: gamma (delta - 1) = 1)" },
  { "xi", ISO_GROUP, "1", 0.015, "viscous damping ratio c / (2 sqrt(kv m))" },
  { "Zhat", ISO_GROUP, "1", 0.035, "base amplitude Z / a" },
  { "Fs_hat", ISO_GROUP, "1", 0.0125, "slip force Fs / (kv a)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "isolated mass" },
  { "kv", ISO_PHYSICAL, "N/m", 20000.0, "vertical spring stiffness" },
  { "kh", ISO_PHYSICAL, "N/m", 20000.0, "total horizontal spring stiffness (sets gamma)" },
  { "L0", ISO_PHYSICAL, "m", 0.16, "free length of the horizontal springs (sets delta)" },
  { "a", ISO_PHYSICAL, "m", 0.08, "horizontal spring length at equilibrium (length scale)" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets xi)" },
  { "Fs", ISO_PHYSICAL, "N", 20.0, "slip force of the slider (sets Fs_hat; must exceed m g)" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base amplitude (sets Zhat)" },
  { "df", ISO_OPTION, "1", 0.0, "1: H = 1 describing function instead of the AFT (needs nh = 1)" },
  { "fdjac", ISO_OPTION, "1", 0.0, "1: finite-difference AFT Jacobian (checked fallback) instead of the exact one" },
};

static const iso_preset f1_presets[] = {
  { "table3-5", "thesis Table 3-5 (L0 = 0.16 m, SPEC §12), Fs = 20 N, Z/a = 0.035",
    "m=1,kv=20000,kh=20000,a=0.08,L0=0.16,xi=0.015,Fs=20,Zhat=0.035" },
};

typedef struct
{
  int df;
  elem_gl gl; /* the quadrature of the describing functions (df = 1) */
} f1_data;

static const char *const f1_gname[NG] = { "delta", "gamma", "xi", "Zhat",
                                          "Fs_hat" };
static const char *const f1_pname[NPH] = { "m", "kv", "kh", "L0", "a", "c",
                                           "Fs", "Z" };
static const int f1_partner[NG] = { P_L0, P_KH, P_C, P_Z, P_FS };

#define ERR(...) (snprintf (err, errlen, __VA_ARGS__), ISO_EPARAM)

static int
f1_resolve (size_t nset, const char *const names[], const double values[],
            double g[], double opt[], char *err, char *warn, size_t errlen)
{
  double ph[NPH];
  size_t gseq[NG], pseq[NG], i;
  int k;
  for (k = 0; k < NG; k++)
    {
      g[k] = f1_params[k].def;
      gseq[k] = 0;
      pseq[k] = 0;
    }
  for (k = 0; k < NPH; k++)
    ph[k] = f1_params[NG + k].def;
  opt[0] = 0.0;
  opt[1] = 0.0;
  warn[0] = '\0';
  for (i = 0; i < nset; i++)
    {
      const char *nm = names[i];
      double v = values[i];
      int found = 0;
      if (!isfinite (v))
        return ERR ("friction1: parameter '%s' is not a finite number", nm);
      for (k = 0; k < NG && !found; k++)
        if (strcmp (nm, f1_gname[k]) == 0)
          g[k] = v, gseq[k] = i + 1, found = 1;
      for (k = 0; k < NPH && !found; k++)
        if (strcmp (nm, f1_pname[k]) == 0)
          {
            int l;
            ph[k] = v;
            found = 1;
            for (l = 0; l < NG; l++)
              if (f1_partner[l] == k)
                pseq[l] = i + 1;
          }
      if (!found && strcmp (nm, "df") == 0)
        {
          if (v != 0 && v != 1)
            return ERR ("friction1: option 'df' must be 0 or 1 (got %g)", v);
          opt[0] = v, found = 1;
        }
      if (!found && strcmp (nm, "fdjac") == 0)
        {
          if (v != 0 && v != 1)
            return ERR ("friction1: option 'fdjac' must be 0 or 1 (got %g)",
                        v);
          opt[1] = v, found = 1;
        }
      if (!found)
        {
          snprintf (err, errlen, "friction1: unknown parameter '%s'", nm);
          return ISO_EUNKNOWN;
        }
    }
  if (!(ph[P_M] > 0))
    return ERR ("friction1: mass 'm' must be > 0 (got %g)", ph[P_M]);
  if (!(ph[P_KV] > 0))
    return ERR ("friction1: stiffness 'kv' must be > 0 (got %g)", ph[P_KV]);
  if (!(ph[P_A] > 0))
    return ERR ("friction1: length 'a' must be > 0 (got %g)", ph[P_A]);
  if (!(ph[P_KH] >= 0))
    return ERR ("friction1: negative stiffness 'kh' = %g", ph[P_KH]);
  for (k = 0; k < NG; k++)
    if (pseq[k] > gseq[k])
      {
        double v = ph[f1_partner[k]];
        switch (k)
          {
          case G_DELTA:
            if (!(v > 0))
              return ERR ("friction1: free length 'L0' must be > 0 (got %g)",
                          v);
            g[k] = v / ph[P_A];
            break;
          case G_GAMMA:
            g[k] = v / ph[P_KV];
            break;
          case G_XI:
            if (!(v >= 0))
              return ERR ("friction1: damping 'c' must be >= 0 (got %g)", v);
            g[k] = v / (2.0 * sqrt (ph[P_KV] * ph[P_M]));
            break;
          case G_ZHAT:
            if (!(v > 0))
              return ERR ("friction1: base amplitude 'Z' must be > 0 "
                          "(got %g)", v);
            g[k] = v / ph[P_A];
            break;
          default:
            if (!(v > 0))
              return ERR ("friction1: slip force 'Fs' must be > 0 (got %g)",
                          v);
            g[k] = v / (ph[P_KV] * ph[P_A]);
            break;
          }
      }
  if (!(g[G_DELTA] > 1))
    return ERR ("friction1: 'delta' = L0/a must be > 1 (compressed "
                "horizontal springs; got %g)", g[G_DELTA]);
  if (!(g[G_GAMMA] >= 0))
    return ERR ("friction1: 'gamma' must be >= 0 (negative stiffness; got "
                "%g)", g[G_GAMMA]);
  if (!(g[G_XI] >= 0))
    return ERR ("friction1: damping ratio 'xi' must be >= 0 (got %g)",
                g[G_XI]);
  if (!(g[G_ZHAT] > 0))
    return ERR ("friction1: base amplitude 'Zhat' must be > 0 (got %g)",
                g[G_ZHAT]);
  if (!(g[G_FS] > 0))
    return ERR ("friction1: slip force 'Fs_hat' must be > 0 (got %g)",
                g[G_FS]);
  if (1.0 + g[G_GAMMA] * (1.0 - g[G_DELTA]) < 0)
    return ERR ("friction1: 'gamma' = %g with 'delta' = %g is bistable "
                "(1 + gamma (1 - delta) = %g < 0)", g[G_GAMMA], g[G_DELTA],
                1.0 + g[G_GAMMA] * (1.0 - g[G_DELTA]));
  {
    double Fs = g[G_FS] * ph[P_KV] * ph[P_A], mg = ph[P_M] * F1_G;
    if (Fs <= mg)
      snprintf (warn, errlen, "friction1: slip force Fs = %g N <= m g = %g N:"
                " the slider cannot carry the dead weight (infeasible, SPEC "
                "§5.4)", Fs, mg);
  }
  return CONT_OK;
}

/* ---- Callbacks (p = Omega, delta, gamma, xi, Zhat, Fs_hat) ----------- */

static int
f1_elem (const double p[], fric_elem *el)
{
  if (!(p[1] > 1))
    return 1;
  return fric_elem_init (el, FRIC_QZS, 0, p[2], p[1], p[5]);
}

static int
f1_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
        double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[3];
  K[0] = 0.0;
  return 0;
}

static int
f1_force (size_t ndof, size_t nt, const double theta[], const double q[],
          const double qd[], size_t np, const double p[], double f[],
          double df_dq[], double df_dqd[], void *params)
{
  fric_elem el;
  (void) ndof;
  (void) theta;
  (void) np;
  (void) params;
  if (!(p[0] > 0) || f1_elem (p, &el))
    return 1;
  if (df_dq)
    {
      memset (df_dq, 0, nt * nt * sizeof df_dq[0]);
      memset (df_dqd, 0, nt * nt * sizeof df_dqd[0]);
    }
  return fric_aft (&el, nt, q, qd, 1.0 / p[0], 1, f, df_dq, df_dqd, NULL,
                   NULL);
}

/* H = 1 describing function (fric_df_residual). */
static int
f1_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
          const double p[], double F[], double dF_dX[], void *params)
{
  const f1_data *d = params;
  fric_elem el;
  double U, P, Q, dP, dQ;
  (void) omega;
  (void) np;
  if (hb_plan_nh (hp) != 1 || hb_plan_ndof (hp) != 1)
    return -1;
  if (f1_elem (p, &el))
    return 1;
  U = hypot (X[hb_plan_index (hp, 1, HB_COS, 0)],
             X[hb_plan_index (hp, 1, HB_SIN, 0)]);
  if (fric_df (&el, &d->gl, U, &P, &Q, &dP, &dQ))
    return 1;
  return fric_df_residual (hp, X, P, Q, dP, dQ, 1.0 + p[2] * (1.0 - p[1]),
                           F, dF_dX);
}

static int
f1_excite (const hb_plan *hp, double omega, size_t np, const double p[],
           double Fex[], void *params)
{
  size_t ib = hb_plan_index (hp, 1, HB_SIN, 0);
  (void) np;
  (void) params;
  if (ib == (size_t) -1)
    return -1;
  Fex[ib] = omega * omega * p[4];
  return 0;
}

static int
f1_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  f1_data *d = data;
  (void) g;
  d->df = opt[0] != 0;
  if (d->df)
    elem_gl_init (&d->gl);
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = 1 + NG;
  sys->iomega = 0;
  sys->mck = f1_mck;
  if (d->df)
    {
      sys->fdres = f1_fdres;
      sys->fdres_jac = 1;
    }
  else
    {
      sys->force = f1_force;
      sys->force_jac = opt[1] != 0 ? HB_JAC_NONE : HB_JAC_DENSE;
    }
  sys->excite = f1_excite;
  sys->params = d;
  return CONT_OK;
}

static int
f1_output (const hb_plan *hp, const double X[], const double p[],
           const void *data, iso_output *out)
{
  (void) data;
  return iso_output_base_excited (hp, X, p[4], out);
}

/* Time integration: y = (u, u', s); y[0] NaN: start from the HB solution
 * passed in X. */
static int
f1_integrate (const void *data, const double p[], const hb_plan *hp,
              double y[], double X[])
{
  fric_sys S;
  (void) data;
  memset (&S, 0, sizeof S);
  if (f1_elem (p, &S.el) || !(p[0] > 0))
    return CONT_EINVAL;
  S.xi = p[3];
  S.klin = 0.0;
  S.has_s = 0;
  S.Zhat = p[4];
  return fric_integrate (&S, p[0], hp, y, X);
}

static double
f1_omega0 (size_t nset, const char *const names[], const double values[])
{
  double m = 1.0, kv = 20000.0;
  size_t i;
  for (i = 0; i < nset; i++)
    {
      if (strcmp (names[i], "m") == 0)
        m = values[i];
      else if (strcmp (names[i], "kv") == 0)
        kv = values[i];
    }
  return (m > 0 && kv > 0) ? sqrt (kv / m) : NAN;
}

const iso_model_type iso_friction1_type = {
  "friction1",
  "Dry-friction isolator 1 (thesis §3.3, SPEC §5.4): QZS spring in series "
  "with a Coulomb slider, viscous damper in parallel, base-excited; "
  "A1 = T_a.  Hysteretic AFT with exact Jacobian (default) or H = 1 "
  "describing function (df=1); HB_ODD by default (centred slider).  Warns "
  "when Fs <= m g.  Time integration: hybrid stick/slip, state (u, u', s), "
  "u NaN = start from the HB solution.",
  sizeof f1_params / sizeof f1_params[0],
  f1_params,
  NG,
  sizeof f1_presets / sizeof f1_presets[0],
  f1_presets,
  1,
  HB_ODD,
  1024,
  f1_resolve,
  sizeof (f1_data),
  f1_system,
  f1_output,
  f1_integrate,
  3,
  f1_omega0,
  { 0.05, 4.0 },
  NULL, NULL, NULL,
};
