/* isolators/models/friction1.c -- dry-friction isolator 1: QZS spring in series
 * with a Coulomb slider (thesis §3.3, doc/models.md, friction1).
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
 * the default harmonic set is HB_ODD (centred slider, doc/models.md).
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
/* table indices of the physical parameters and options */
enum { P_M = NG, P_KV, P_KH, P_L0, P_A, P_C, P_FS, P_Z, P_DF, P_FDJAC };
#include "friction_resolve.h"
#include "iso_sdof.h"

static const iso_param_info f1_params[] = {
  { "delta", ISO_GROUP, "1", 2.0, "L0 / a, horizontal spring free length over its length at equilibrium (> 1)" },
  { "gamma", ISO_GROUP, "1", 1.0, "kh_total / kv, total horizontal over vertical stiffness (QZS: gamma (delta - 1) = 1)" },
  { "xi", ISO_GROUP, "1", 0.015, "viscous damping ratio c / (2 sqrt(kv m))" },
  { "Zhat", ISO_GROUP, "1", 0.035, "base amplitude Z / a" },
  { "Fs_hat", ISO_GROUP, "1", 0.0125, "slip force Fs / (kv a)" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "isolated mass" },
  { "kv", ISO_PHYSICAL, "N/m", 20000.0, "vertical spring stiffness" },
  { "kh_total", ISO_PHYSICAL, "N/m", 20000.0, "total horizontal stiffness, both springs together (alias kh; sets gamma)" },
  { "L0", ISO_PHYSICAL, "m", 0.16, "free length of the horizontal springs (sets delta)" },
  { "a", ISO_PHYSICAL, "m", 0.08, "horizontal spring length at equilibrium (length scale)" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "viscous damping (sets xi)" },
  { "Fs", ISO_PHYSICAL, "N", 20.0, "slip force of the slider (sets Fs_hat; must exceed m g)" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base amplitude (sets Zhat)" },
  { "df", ISO_OPTION, "1", 0.0, "1: H = 1 describing function instead of the AFT (needs nh = 1)" },
  { "fdjac", ISO_OPTION, "1", 0.0, "1: finite-difference AFT Jacobian (checked fallback) instead of the exact one" },
};

static const iso_preset f1_presets[] = {
  { "table3-5", "thesis Table 3-5 (L0 = 0.16 m, doc/errata.md), Fs = 20 N, Z/a = 0.035",
    "m=1,kv=20000,kh_total=20000,a=0.08,L0=0.16,xi=0.015,Fs=20,Zhat=0.035" },
};

typedef struct
{
  int df;
  elem_gl gl; /* the quadrature of the describing functions (df = 1) */
} f1_data;

/* The options as they are set, the scales, then the groups. */
static const iso_check f1_checks[] = {
  FRIC_CHECK_OPTIONS,
  FRIC_CHECK_SCALES,
  FRIC_CHECK_KH,
  FRIC_CHECK_DELTA_GAMMA,
  FRIC_CHECK_XI_ZHAT_FS,
};

/* Fs_hat = Fs / (kv a). */
static double
f1_fs_hat (const double v[])
{
  return v[P_FS] / (v[P_KV] * v[P_A]);
}

/* Each group after its partner, with the current scales m, kv, a:
 * delta = L0/a, gamma = kh/kv, xi = c/(2 sqrt(kv m)), Zhat = Z/a,
 * Fs_hat = Fs/(kv a). */
static const iso_derivation f1_derive[] = {
  FRIC_DERIVE_DELTA,
  { G_GAMMA, ISO_DERIVE_RATIO, 1.0, 1, 2, { P_KH, P_KV }, NULL,
    ISO_REQ_NONE, NULL },
  { G_XI, ISO_DERIVE_ROOT, 2.0, 1, 3, { P_C, P_KV, P_M }, NULL,
    ISO_REQ_NONNEG, "%s: damping 'c' must be >= 0 (got %g)" },
  FRIC_DERIVE_ZHAT,
  { G_FS, ISO_DERIVE_FN, 1.0, 1, 3, { P_FS, P_KV, P_A }, f1_fs_hat,
    ISO_REQ_POSITIVE, "%s: slip force 'Fs' must be > 0 (got %g)" },
};

/* The slider carries the dead weight: Fs > m g. */
static void
f1_warn (const double v[], char *warn, size_t len)
{
  double Fs = v[G_FS] * v[P_KV] * v[P_A], mg = v[P_M] * F1_G;
  if (Fs <= mg)
    snprintf (warn, len, "friction1: slip force Fs = %g N <= m g = %g N:"
              " the slider cannot carry the dead weight (infeasible, see "
              "doc/models.md)", Fs, mg);
}

/* Other names: zeta for the damping ratio, as in every model, and kh,
 * the former name of kh_total, both springs together (doc/models.md,
 * "Horizontal stiffness"). */
static const iso_param_alias f1_aliases[] = {
  { "zeta", "xi" }, { "kh", "kh_total" }
};

/* Where the plausibility check of SI input finds its values. */
static const iso_si_fields f1_si = {
  P_M, P_KV, P_L0, P_A, P_Z, G_ZHAT, (size_t) -1
};

static const iso_resolve_spec f1_spec = {
  "%s: parameter '%s' is not a finite number", 1,
  sizeof f1_checks / sizeof f1_checks[0], f1_checks,
  sizeof f1_derive / sizeof f1_derive[0], f1_derive, f1_warn,
  sizeof f1_aliases / sizeof f1_aliases[0], f1_aliases,
  &f1_si
};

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
  iso_sdof_mck_fill (M, C, K, p[3], 0.0);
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
  (void) np;
  (void) params;
  return iso_sdof_base_excite (hp, omega, p[4], Fex);
}

static int
f1_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  f1_data *d = data;
  (void) g;
  d->df = opt[0] != 0;
  if (d->df)
    elem_gl_init (&d->gl);
  iso_sdof_system (sys, 1 + NG, f1_mck, f1_excite, d);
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
  return iso_sdof_omega0 (f1_params, sizeof f1_params / sizeof f1_params[0],
                          P_M, P_KV, nset, names, values);
}

const iso_model_type iso_friction1_type = {
  "friction1",
  "Dry-friction isolator 1 (thesis §3.3, doc/models.md): QZS spring in series "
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
  NULL,
  sizeof (f1_data),
  f1_system,
  f1_output,
  f1_integrate,
  3,
  f1_omega0,
  { 0.05, 4.0 },
  &f1_spec, iso_resolve_table, NULL,
  NULL, /* flags_t: always default_flags */
};
