/* isolators/models/friction2.c -- dry-friction isolator 2: HSLDS spring in
 * parallel with a Jenkins element (thesis §3.4, SPEC §5.5).
 *
 * Part of isocont.  Physical model (relative displacement u = x - z, base
 * z = Z sin(omega t)):
 *
 *   m u'' + c u' + kv u + kh (1 - L0 / sqrt(u^2 + a^2)) u + f_J = -m z'',
 *
 * f_J: spring kf in series with a slider of slip force Fs.  Reference
 * stiffness k_ref = kv + kf, omega0 = sqrt(k_ref / m), and groups
 * delta = L0/a, gamma = kh/(kv + kf), kappa = kf/(kv + kf),
 * xi = c/(2 sqrt(k_ref m)), Zhat = Z/a, Fs_hat = Fs/(k_ref a):
 *
 *   u'' + 2 xi u' + (1 - kappa) u + gamma (1 - delta/sqrt(u^2 + 1)) u
 *       + kappa e = Omega^2 Zhat sin(Omega tau),
 *
 * e = Jenkins spring deflection, |kappa e| <= Fs_hat (elements.h).
 * Linearised stiffness stuck 1 + gamma (1 - delta), slipping
 * 1 - kappa + gamma (1 - delta) (Table 3-6: Omega 0.461 and 0.335).
 *
 * p = (Omega, delta, gamma, kappa, xi, Zhat, Fs_hat).  The nonlinear
 * force is the hysteretic AFT (HB_JAC_DENSE, exact Jacobian); option
 * df=1 replaces it by the closed-form H = 1 describing functions (HSLDS by
 * elliptic integrals, Jenkins element elasto-plastic, SPEC §12).
 * Settings: each group is fixed by the later of itself and its physical
 * partner (delta/L0, gamma/kh, kappa/kf, xi/c, Zhat/Z, Fs_hat/Fs), a
 * partner being converted with the current scales m, kv, kf, a.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "elements.h"

enum { G_DELTA, G_GAMMA, G_KAPPA, G_XI, G_ZHAT, G_FS, NG };
enum { P_M, P_KV, P_KH, P_KF, P_L0, P_A, P_C, P_FS, P_Z, NPH };

static const iso_param_info f2_params[] = {
  { "delta", ISO_GROUP, "1", 1.875, "L0 / a, horizontal spring free length over its length at equilibrium (> 1)" },
  { "gamma", ISO_GROUP, "1", 0.9, "kh / (kv + kf), horizontal over total vertical stiffness" },
  { "kappa", ISO_GROUP, "1", 0.1, "kf / (kv + kf), friction spring over total vertical stiffness (0 < kappa < 1)" },
  { "xi", ISO_GROUP, "1", 0.02, "viscous damping ratio c / (2 sqrt((kv + kf) m))" },
  { "Zhat", ISO_GROUP, "1", 0.045, "base amplitude Z / a" },
  { "Fs_hat", ISO_GROUP, "1", 0.00625, "slip force Fs / ((kv + kf) a)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "isolated mass" },
  { "kv", ISO_PHYSICAL, "N/m", 18000.0, "vertical spring stiffness" },
  { "kh", ISO_PHYSICAL, "N/m", 18000.0, "horizontal spring stiffness (pair counted once; sets gamma)" },
  { "kf", ISO_PHYSICAL, "N/m", 2000.0, "stiffness of the friction (Jenkins) spring (sets kappa)" },
  { "L0", ISO_PHYSICAL, "m", 0.15, "free length of the horizontal springs (sets delta)" },
  { "a", ISO_PHYSICAL, "m", 0.08, "horizontal spring length at equilibrium (length scale)" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets xi)" },
  { "Fs", ISO_PHYSICAL, "N", 10.0, "slip force of the friction element (sets Fs_hat)" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base amplitude (sets Zhat)" },
  { "df", ISO_OPTION, "1", 0.0, "1: closed-form H = 1 describing functions instead of the AFT (needs nh = 1)" },
  { "fdjac", ISO_OPTION, "1", 0.0, "1: finite-difference AFT Jacobian (checked fallback) instead of the exact one" },
};

static const iso_preset f2_presets[] = {
  { "table3-6", "thesis Table 3-6 (L0 = 0.15 m, SPEC §12), Fs = 10 N, Z/a = 0.045",
    "m=1,kv=18000,kh=18000,kf=2000,a=0.08,L0=0.15,xi=0.02,Fs=10,Zhat=0.045" },
};

typedef struct
{
  int df;
  elem_gl gl; /* the quadrature of the describing functions (df = 1) */
} f2_data;

static const char *const f2_gname[NG] = { "delta", "gamma", "kappa", "xi",
                                          "Zhat", "Fs_hat" };
static const char *const f2_pname[NPH] = { "m", "kv", "kh", "kf", "L0",
                                           "a", "c", "Fs", "Z" };
/* partner physical parameter of each group */
static const int f2_partner[NG] = { P_L0, P_KH, P_KF, P_C, P_Z, P_FS };

#define ERR(...) (snprintf (err, errlen, __VA_ARGS__), ISO_EPARAM)

static int
f2_resolve (size_t nset, const char *const names[], const double values[],
            double g[], double opt[], char *err, char *warn, size_t errlen)
{
  double ph[NPH];
  size_t gseq[NG], pseq[NG], i;
  int k;
  for (k = 0; k < NG; k++)
    {
      g[k] = f2_params[k].def;
      gseq[k] = 0;
      pseq[k] = 0;
    }
  for (k = 0; k < NPH; k++)
    ph[k] = f2_params[NG + k].def;
  opt[0] = 0.0;
  opt[1] = 0.0;
  warn[0] = '\0';
  for (i = 0; i < nset; i++)
    {
      const char *nm = names[i];
      double v = values[i];
      int found = 0;
      if (!isfinite (v))
        return ERR ("friction2: parameter '%s' is not a finite number", nm);
      for (k = 0; k < NG && !found; k++)
        if (strcmp (nm, f2_gname[k]) == 0)
          g[k] = v, gseq[k] = i + 1, found = 1;
      for (k = 0; k < NPH && !found; k++)
        if (strcmp (nm, f2_pname[k]) == 0)
          {
            int l;
            ph[k] = v;
            found = 1;
            for (l = 0; l < NG; l++)
              if (f2_partner[l] == k)
                pseq[l] = i + 1;
          }
      if (!found && strcmp (nm, "df") == 0)
        {
          if (v != 0 && v != 1)
            return ERR ("friction2: option 'df' must be 0 or 1 (got %g)", v);
          opt[0] = v, found = 1;
        }
      if (!found && strcmp (nm, "fdjac") == 0)
        {
          if (v != 0 && v != 1)
            return ERR ("friction2: option 'fdjac' must be 0 or 1 (got %g)",
                        v);
          opt[1] = v, found = 1;
        }
      if (!found)
        {
          snprintf (err, errlen, "friction2: unknown parameter '%s'", nm);
          return ISO_EUNKNOWN;
        }
    }
  if (!(ph[P_M] > 0))
    return ERR ("friction2: mass 'm' must be > 0 (got %g)", ph[P_M]);
  if (!(ph[P_KV] > 0))
    return ERR ("friction2: stiffness 'kv' must be > 0 (got %g)", ph[P_KV]);
  if (!(ph[P_A] > 0))
    return ERR ("friction2: length 'a' must be > 0 (got %g)", ph[P_A]);
  if (!(ph[P_KF] > 0))
    return ERR ("friction2: friction spring stiffness 'kf' must be > 0 "
                "(got %g)", ph[P_KF]);
  if (!(ph[P_KH] >= 0))
    return ERR ("friction2: negative stiffness 'kh' = %g", ph[P_KH]);
  {
    double kref = ph[P_KV] + ph[P_KF];
    for (k = 0; k < NG; k++)
      if (pseq[k] > gseq[k])
        {
          double v = ph[f2_partner[k]];
          switch (k)
            {
            case G_DELTA:
              if (!(v > 0))
                return ERR ("friction2: free length 'L0' must be > 0 "
                            "(got %g)", v);
              g[k] = v / ph[P_A];
              break;
            case G_GAMMA:
              g[k] = v / kref;
              break;
            case G_KAPPA:
              g[k] = v / kref;
              break;
            case G_XI:
              if (!(v >= 0))
                return ERR ("friction2: damping 'c' must be >= 0 (got %g)", v);
              g[k] = v / (2.0 * sqrt (kref * ph[P_M]));
              break;
            case G_ZHAT:
              if (!(v > 0))
                return ERR ("friction2: base amplitude 'Z' must be > 0 "
                            "(got %g)", v);
              g[k] = v / ph[P_A];
              break;
            default:
              if (!(v > 0))
                return ERR ("friction2: slip force 'Fs' must be > 0 (got %g)",
                            v);
              g[k] = v / (kref * ph[P_A]);
              break;
            }
        }
  }
  if (!(g[G_DELTA] > 1))
    return ERR ("friction2: 'delta' = L0/a must be > 1 (compressed "
                "horizontal springs; got %g)", g[G_DELTA]);
  if (!(g[G_GAMMA] >= 0))
    return ERR ("friction2: 'gamma' must be >= 0 (negative stiffness; got "
                "%g)", g[G_GAMMA]);
  if (!(g[G_KAPPA] > 0 && g[G_KAPPA] < 1))
    return ERR ("friction2: 'kappa' must lie in (0, 1) (got %g)",
                g[G_KAPPA]);
  if (!(g[G_XI] >= 0))
    return ERR ("friction2: damping ratio 'xi' must be >= 0 (got %g)",
                g[G_XI]);
  if (!(g[G_ZHAT] > 0))
    return ERR ("friction2: base amplitude 'Zhat' must be > 0 (got %g)",
                g[G_ZHAT]);
  if (!(g[G_FS] > 0))
    return ERR ("friction2: slip force 'Fs_hat' must be > 0 (got %g)",
                g[G_FS]);
  if (1.0 + g[G_GAMMA] * (1.0 - g[G_DELTA]) < 0)
    return ERR ("friction2: 'gamma' = %g with 'delta' = %g is bistable "
                "(1 + gamma (1 - delta) = %g < 0)", g[G_GAMMA], g[G_DELTA],
                1.0 + g[G_GAMMA] * (1.0 - g[G_DELTA]));
  if (1.0 - g[G_KAPPA] + g[G_GAMMA] * (1.0 - g[G_DELTA]) < 0)
    snprintf (warn, errlen, "friction2: the slipping stiffness 1 - kappa + "
              "gamma (1 - delta) = %g is negative (unstable while slipping)",
              1.0 - g[G_KAPPA] + g[G_GAMMA] * (1.0 - g[G_DELTA]));
  return CONT_OK;
}

/* ---- Callbacks (p = Omega, delta, gamma, kappa, xi, Zhat, Fs_hat) ---- */

static int
f2_elem (const double p[], fric_elem *el)
{
  if (!(p[1] > 1) || !(p[2] >= 0) || 1.0 + p[2] * (1.0 - p[1]) < 0)
    return 1;
  return fric_elem_init (el, FRIC_LINEAR, p[3], 0, 0, p[6]);
}

static int
f2_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
        double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[4];
  K[0] = 1.0 - p[3];
  return 0;
}

static int
f2_force (size_t ndof, size_t nt, const double theta[], const double q[],
          const double qd[], size_t np, const double p[], double f[],
          double df_dq[], double df_dqd[], void *params)
{
  fric_elem el;
  double gam = p[2], del = p[1];
  size_t j;
  (void) ndof;
  (void) theta;
  (void) np;
  (void) params;
  if (!(p[0] > 0) || f2_elem (p, &el))
    return 1;
  if (df_dq)
    {
      memset (df_dq, 0, nt * nt * sizeof df_dq[0]);
      memset (df_dqd, 0, nt * nt * sizeof df_dqd[0]);
    }
  fric_aft (&el, nt, q, qd, 1.0 / p[0], 1, f, df_dq, df_dqd, NULL, NULL);
  for (j = 0; j < nt; j++)
    {
      double dg;
      f[j] += elem_hslds_div (gam, del, q[j], &dg);
      if (df_dq)
        df_dq[j * nt + j] += dg;
    }
  return 0;
}

static int
f2_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
          const double p[], double F[], double dF_dX[], void *params)
{
  const f2_data *d = params;
  fric_elem el;
  double U, P, Q, dP, dQ, Ps, dPs;
  (void) omega;
  (void) np;
  if (hb_plan_nh (hp) != 1 || hb_plan_ndof (hp) != 1)
    return -1; /* the describing function is a single-harmonic model */
  if (f2_elem (p, &el))
    return 1;
  U = hypot (X[hb_plan_index (hp, 1, HB_COS, 0)],
             X[hb_plan_index (hp, 1, HB_SIN, 0)]);
  if (fric_df (&el, &d->gl, U, &P, &Q, &dP, &dQ)
      || hslds_df (p[2], p[1], &d->gl, U, &Ps, &dPs))
    return 1;
  return fric_df_residual (hp, X, P + Ps, Q, dP + dPs, dQ,
                           p[3] + p[2] * (1.0 - p[1]), F, dF_dX);
}

static int
f2_excite (const hb_plan *hp, double omega, size_t np, const double p[],
           double Fex[], void *params)
{
  size_t ib = hb_plan_index (hp, 1, HB_SIN, 0);
  (void) np;
  (void) params;
  if (ib == (size_t) -1)
    return -1;
  Fex[ib] = omega * omega * p[5];
  return 0;
}

static int
f2_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  f2_data *d = data;
  (void) g;
  d->df = opt[0] != 0;
  if (d->df)
    elem_gl_init (&d->gl);
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = 1 + NG;
  sys->iomega = 0;
  sys->mck = f2_mck;
  if (d->df)
    {
      sys->fdres = f2_fdres;
      sys->fdres_jac = 1;
    }
  else
    {
      sys->force = f2_force;
      sys->force_jac = opt[1] != 0 ? HB_JAC_NONE : HB_JAC_DENSE;
    }
  sys->excite = f2_excite;
  sys->params = d;
  return CONT_OK;
}

static int
f2_output (const hb_plan *hp, const double X[], const double p[],
           const void *data, iso_output *out)
{
  (void) data;
  return iso_output_base_excited (hp, X, p[5], out);
}

/* Time integration: y = (u, u', s); y[0] NaN: start from the HB solution
 * passed in X (SPEC §5.5: stuck states are not unique). */
static int
f2_integrate (const void *data, const double p[], const hb_plan *hp,
              double y[], double X[])
{
  fric_sys S;
  (void) data;
  memset (&S, 0, sizeof S);
  if (f2_elem (p, &S.el) || !(p[0] > 0))
    return CONT_EINVAL;
  S.xi = p[4];
  S.klin = 1.0 - p[3];
  S.has_s = 1;
  S.gamma_s = p[2];
  S.delta_s = p[1];
  S.Zhat = p[5];
  return fric_integrate (&S, p[0], hp, y, X);
}

static double
f2_omega0 (size_t nset, const char *const names[], const double values[])
{
  double m = 1.0, kv = 18000.0, kf = 2000.0;
  size_t i;
  for (i = 0; i < nset; i++)
    {
      if (strcmp (names[i], "m") == 0)
        m = values[i];
      else if (strcmp (names[i], "kv") == 0)
        kv = values[i];
      else if (strcmp (names[i], "kf") == 0)
        kf = values[i];
    }
  return (m > 0 && kv + kf > 0) ? sqrt ((kv + kf) / m) : NAN;
}

const iso_model_type iso_friction2_type = {
  "friction2",
  "Dry-friction isolator 2 (thesis §3.4, SPEC §5.5): HSLDS spring in "
  "parallel with a Jenkins element (spring kf + slider Fs) and a viscous "
  "damper, base-excited; A1 = T_a.  Hysteretic AFT with exact Jacobian "
  "(default) or closed-form H = 1 describing functions (df=1).  Time "
  "integration: hybrid stick/slip, state (u, u', s), u NaN = start from "
  "the HB solution.",
  sizeof f2_params / sizeof f2_params[0],
  f2_params,
  NG,
  sizeof f2_presets / sizeof f2_presets[0],
  f2_presets,
  1,
  HB_ODD,
  1024,
  f2_resolve,
  sizeof (f2_data),
  f2_system,
  f2_output,
  f2_integrate,
  3,
  f2_omega0,
  { 0.1, 1.5 },
  NULL, NULL, NULL,
};
