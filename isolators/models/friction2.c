/* isolators/models/friction2.c -- dry-friction isolator 2: HSLDS spring in
 * parallel with a Jenkins element (thesis §3.4, doc/models.md, friction2).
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
 * elliptic integrals, Jenkins element elasto-plastic, doc/errata.md).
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
/* table indices of the physical parameters and options */
enum { P_M = NG, P_KV, P_KH, P_KF, P_L0, P_A, P_C, P_FS, P_Z, P_DF, P_FDJAC };
#include "friction_resolve.h"
#include "iso_sdof.h"

static const iso_param_info f2_params[] = {
  { "delta", ISO_GROUP, "1", 1.875, "L0 / a, horizontal spring free length over its length at equilibrium (> 1)" },
  { "gamma", ISO_GROUP, "1", 0.9, "kh_total / (kv + kf), horizontal over total vertical stiffness" },
  { "kappa", ISO_GROUP, "1", 0.1, "kf / (kv + kf), friction spring over total vertical stiffness (0 < kappa < 1)" },
  { "xi", ISO_GROUP, "1", 0.02, "viscous damping ratio c / (2 sqrt((kv + kf) m))" },
  { "Zhat", ISO_GROUP, "1", 0.045, "base amplitude Z / a" },
  { "Fs_hat", ISO_GROUP, "1", 0.00625, "slip force Fs / ((kv + kf) a)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "isolated mass" },
  { "kv", ISO_PHYSICAL, "N/m", 18000.0, "vertical spring stiffness" },
  { "kh_total", ISO_PHYSICAL, "N/m", 18000.0, "total horizontal stiffness, both springs together (alias kh; sets gamma)" },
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
  { "table3-6", "thesis Table 3-6 (L0 = 0.15 m, doc/errata.md), Fs = 10 N, Z/a = 0.045",
    "m=1,kv=18000,kh_total=18000,kf=2000,a=0.08,L0=0.15,xi=0.02,Fs=10,Zhat=0.045" },
};

typedef struct
{
  int df;
  elem_gl gl; /* the quadrature of the describing functions (df = 1) */
} f2_data;

/* The options as they are set, the scales, then the groups. */
static const iso_check f2_checks[] = {
  FRIC_CHECK_OPTIONS,
  FRIC_CHECK_SCALES,
  { P_KF, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,
    "%s: friction spring stiffness 'kf' must be > 0 (got %g)", NULL },
  FRIC_CHECK_KH,
  FRIC_CHECK_DELTA_GAMMA,
  { G_KAPPA, ISO_CHECK_AFTER, ISO_REQ_UNIT,
    "%s: 'kappa' must lie in (0, 1) (got %g)", NULL },
  FRIC_CHECK_XI_ZHAT_FS,
};

/* gamma = kh / k_ref, k_ref = kv + kf. */
static double
f2_gamma (const double v[])
{
  return v[P_KH] / (v[P_KV] + v[P_KF]);
}

/* kappa = kf / k_ref. */
static double
f2_kappa (const double v[])
{
  return v[P_KF] / (v[P_KV] + v[P_KF]);
}

/* xi = c / (2 sqrt(k_ref m)). */
static double
f2_xi (const double v[])
{
  return v[P_C] / (2.0 * sqrt ((v[P_KV] + v[P_KF]) * v[P_M]));
}

/* Fs_hat = Fs / (k_ref a). */
static double
f2_fs_hat (const double v[])
{
  return v[P_FS] / ((v[P_KV] + v[P_KF]) * v[P_A]);
}

/* Each group after its partner, with the current scales m, kv, kf, a. */
static const iso_derivation f2_derive[] = {
  FRIC_DERIVE_DELTA,
  { G_GAMMA, ISO_DERIVE_FN, 1.0, 1, 3, { P_KH, P_KV, P_KF }, f2_gamma,
    ISO_REQ_NONE, NULL },
  { G_KAPPA, ISO_DERIVE_FN, 1.0, 1, 2, { P_KF, P_KV }, f2_kappa,
    ISO_REQ_NONE, NULL },
  { G_XI, ISO_DERIVE_FN, 1.0, 1, 4, { P_C, P_KV, P_KF, P_M }, f2_xi,
    ISO_REQ_NONNEG, "%s: damping 'c' must be >= 0 (got %g)" },
  FRIC_DERIVE_ZHAT,
  { G_FS, ISO_DERIVE_FN, 1.0, 1, 4, { P_FS, P_KV, P_KF, P_A }, f2_fs_hat,
    ISO_REQ_POSITIVE, "%s: slip force 'Fs' must be > 0 (got %g)" },
};

/* Negative slipping stiffness 1 - kappa + gamma (1 - delta). */
static void
f2_warn (const double v[], char *warn, size_t len)
{
  double slip = 1.0 - v[G_KAPPA] + v[G_GAMMA] * (1.0 - v[G_DELTA]);
  if (slip < 0)
    snprintf (warn, len, "friction2: the slipping stiffness 1 - kappa + "
              "gamma (1 - delta) = %g is negative (unstable while slipping)",
              slip);
}

/* Other names: zeta for the damping ratio, as in every model, and kh,
 * the former name of kh_total, both springs together (doc/models.md,
 * "Horizontal stiffness"). */
static const iso_param_alias f2_aliases[] = {
  { "zeta", "xi" }, { "kh", "kh_total" }
};

/* Where the plausibility check of SI input finds its values. */
static const iso_si_fields f2_si = {
  P_M, P_KV, P_L0, P_A, P_Z, G_ZHAT, (size_t) -1
};

static const iso_resolve_spec f2_spec = {
  "%s: parameter '%s' is not a finite number", 1,
  sizeof f2_checks / sizeof f2_checks[0], f2_checks,
  sizeof f2_derive / sizeof f2_derive[0], f2_derive, f2_warn,
  sizeof f2_aliases / sizeof f2_aliases[0], f2_aliases,
  &f2_si
};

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
  iso_sdof_mck_fill (M, C, K, p[4], 1.0 - p[3]);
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
  (void) np;
  (void) params;
  return iso_sdof_base_excite (hp, omega, p[5], Fex);
}

static int
f2_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  f2_data *d = data;
  (void) g;
  d->df = opt[0] != 0;
  if (d->df)
    elem_gl_init (&d->gl);
  iso_sdof_system (sys, 1 + NG, f2_mck, f2_excite, d);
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
 * passed in X (doc/models.md, friction2: stuck states are not unique). */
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
  double v[sizeof f2_params / sizeof f2_params[0]];
  iso_param_values (f2_params, sizeof v / sizeof v[0], nset, names, values,
                    v);
  return (v[P_M] > 0 && v[P_KV] + v[P_KF] > 0)
             ? sqrt ((v[P_KV] + v[P_KF]) / v[P_M])
             : NAN;
}

const iso_model_type iso_friction2_type = {
  "friction2",
  "Dry-friction isolator 2 (thesis §3.4, doc/models.md): HSLDS spring in "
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
  NULL,
  sizeof (f2_data),
  f2_system,
  f2_output,
  f2_integrate,
  3,
  f2_omega0,
  { 0.1, 1.5 },
  &f2_spec, iso_resolve_table, NULL,
  NULL, /* flags_t: always default_flags */
};
