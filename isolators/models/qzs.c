/* isolators/models/qzs.c -- the HSLDS / QZS spring (Carrella's mechanism), exact
 * law or Taylor polynomial, with load deviation and geometrically
 * nonlinear damping (doc/models.md, qzs).
 *
 * Part of isocont.  Base-excited SDOF in dimensionless form (doc/models.md),
 * k_ref = k_v, a the horizontal length at equilibrium, u = x - z:
 *
 *   u'' + 2 xi u' + u + g(u) + f_d(u, u') + p_w = Omega^2 Zhat sin(Omega tau)
 *
 *   g(u)   = gamma (1 - delta / sqrt(u^2 + 1)) u                 (exact)
 *   g_n(u) = gamma (1 - delta) u
 *            - gamma delta sum_{j=1}^{(n-1)/2} binom(-1/2, j) u^{2j+1}
 *                                                     (Taylor order n)
 *   f_d    = 2 xi_h u^2 / (1 + u^2) u'          (geometric damping §5.3)
 *   p_w    = (w_hat - 1) sqrt(delta^2 - 1)      (load deviation §5.2)
 *
 * with delta = L0/a, gamma = 2 k_h/k_v, xi = c/(2 sqrt(k_v m)),
 * Zhat = Z/a, xi_h = c_h/sqrt(k_v m) (c_h: each of the two horizontal
 * dampers), w_hat = actual / design weight.  u is positive upwards, so a
 * heavier load (w_hat > 1) adds the constant downward force p_w on the
 * left-hand side and the mean of u becomes negative.
 *
 * The linear part (M = 1, C = 2 xi, K = 1) goes to hb_mck_fn, g + f_d to
 * the time-domain force (AFT) with analytic pointwise derivatives
 * dF/du and dF/du' (HB_JAC_LOCAL; the velocity derivative feeds the Hill
 * matrix D1), p_w and the base excitation to the excitation vector
 * (harmonic 0 and the sin coefficient of harmonic 1).
 *
 * p = [Omega, delta, gamma, xi, Zhat, w_hat, xi_h]; option taylor
 * (0 = exact law, odd 1..15 = Taylor order).
 *
 * Harmonic set: the default is the odd set (the response to w_hat = 1 is
 * odd under u -> -u, theta -> theta + pi).  Load deviation needs HB_ALL,
 * which qzs_flags asks for (iso_model_flags, the set a trace uses unless
 * the caller picks one); the excitation callback refuses w_hat != 1 on an
 * odd plan.  At X = 0 an exactly-QZS spring has zero stiffness in the
 * mean equation, so an HB_ALL solve starts from the static deflection
 * (iso_static_guess), not from X = 0.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "iso.h"
#include "elements.h"
#include "iso_resolve.h"
#include "iso_sdof.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* indices in p[] */
enum
{
  P_OMEGA = 0,
  P_DELTA,
  P_GAMMA,
  P_XI,
  P_ZHAT,
  P_WHAT,
  P_XIH,
  QZS_NP
};

/* indices in the parameter table */
enum
{
  T_DELTA = 0,
  T_GAMMA,
  T_XI,
  T_ZHAT,
  T_WHAT,
  T_XIH,
  T_M,
  T_KV,
  T_KH,
  T_L0,
  T_A,
  T_C,
  T_Z,
  T_CH,
  T_TAYLOR,
  QZS_NTAB
};

#define QZS_NGROUPS 6
#define QZS_TAYLOR_MAX 15
/* 1 + gamma (1 - delta) may be this much below 0 (round-off of a QZS
 * setting such as gamma = 1/(delta - 1)) before it counts as bistable */
#define QZS_BISTABLE_TOL 1e-12
/* samples of one period used to locate max |x| (then refined) */
/* AFT samples at least: the exact law is not a polynomial, and at the
 * amplitudes of the QZS peaks (|u| ~ 1-3) 16 samples alias at the 1e-4
 * level; 64 give the single-harmonic peaks of Table 4-2 to 1e-9 */
#define QZS_NT_MIN 64

static const iso_param_info qzs_params[QZS_NTAB] = {
  { "delta", ISO_GROUP, "1", 2.0,
    "L0/a: free / equilibrium length of the horizontal springs (> 1)" },
  { "gamma", ISO_GROUP, "1", 1.0,
    "2 kh_each/kv: horizontal (both springs) / vertical stiffness" },
  { "xi", ISO_GROUP, "1", 0.015, "c/(2 sqrt(kv m)): viscous damping ratio" },
  { "Zhat", ISO_GROUP, "1", 0.03, "Z/a: base excitation amplitude" },
  { "w_hat", ISO_GROUP, "1", 1.0,
    "actual / design weight (load deviation; != 1 needs all harmonics)" },
  { "xi_h", ISO_GROUP, "1", 0.0,
    "ch/sqrt(kv m): geometrically nonlinear damping of the horizontal "
    "dampers" },
  { "m", ISO_PHYSICAL, "kg", 1.0, "isolated mass" },
  { "kv", ISO_PHYSICAL, "N/m", 20000.0, "vertical spring stiffness" },
  { "kh_each", ISO_PHYSICAL, "N/m", 10000.0,
    "stiffness of EACH of the two horizontal springs (alias kh)" },
  { "L0", ISO_PHYSICAL, "m", 0.16, "free length of the horizontal springs" },
  { "a", ISO_PHYSICAL, "m", 0.08,
    "horizontal spring length at the static equilibrium" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "vertical viscous damper" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base displacement amplitude" },
  { "ch", ISO_PHYSICAL, "N s/m", NAN,
    "viscous coefficient of EACH horizontal damper" },
  { "taylor", ISO_OPTION, "1", 0.0,
    "0: exact law; odd 1..15: Taylor polynomial of that order" },
};

static const iso_preset qzs_presets[] = {
  { "table3-1",
    "Table 3-1 with L0 = 0.16 m (doc/errata.md): delta = 2, gamma = 1 (QZS), "
    "xi = 0.015",
    "m=1,kv=20000,kh_each=10000,L0=0.16,a=0.08,xi=0.015" },
  { "table4-2",
    "QZS column of Tables 4-2/4-3: Table 4-1 geometry (L0 = 50 mm, "
    "a = 47.5 mm, kv = 11.5 N/mm, m = 7 kg), gamma = 1/(delta - 1) = 19, "
    "xi = 0.01",
    "m=7,kv=11500,kh_each=109250,L0=0.05,a=0.0475,xi=0.01" },
};

static const char *const qzs_pnames[QZS_NP]
    = { "Omega", "delta", "gamma", "xi", "Zhat", "w_hat", "xi_h" };

/* Model data: the option. */
typedef struct
{
  int taylor; /* 0 = exact law, else the Taylor order (elem_hslds) */
} qzs_data;

/* ---- resolve: ordered settings -> groups (iso_resolve.h) ------------ */

/* gamma <= 1/(delta - 1): 1 + gamma (1 - delta) >= 0 up to round-off. */
static int
qzs_check_bistable (const char *model, const double v[], char *err,
                   size_t errlen)
{
  double delta = v[T_DELTA], gamma = v[T_GAMMA];
  double lin = 1.0 + gamma * (1.0 - delta);
  if (!(lin < -QZS_BISTABLE_TOL))
    return 0;
  snprintf (err, errlen,
            "%s: gamma = %g with delta = %g is bistable: "
            "1 + gamma (1 - delta) = %g < 0 (need gamma <= "
            "1/(delta - 1) = %g)",
            model, gamma, delta, lin, 1.0 / (delta - 1.0));
  return 1;
}

/* taylor: 0 or an odd order 1..QZS_TAYLOR_MAX. */
static int
qzs_check_taylor (const char *model, const double v[], char *err,
                 size_t errlen)
{
  int tay = (int) v[T_TAYLOR];
  if ((double) tay == v[T_TAYLOR]
      && (tay == 0 || (tay >= 1 && tay <= QZS_TAYLOR_MAX && tay % 2 != 0)))
    return 0;
  snprintf (err, errlen,
            "%s: taylor = %g must be 0 (exact law) or an odd order 1..%d",
            model, v[T_TAYLOR], QZS_TAYLOR_MAX);
  return 1;
}

/* Physical parameters that were given must be physical; then the groups. */
static const iso_check qzs_checks[] = {
  { T_M, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: m = %g must be > 0",
    NULL },
  { T_KV, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: kv = %g must be > 0",
    NULL },
  { T_L0, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: L0 = %g must be > 0",
    NULL },
  { T_A, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: a = %g must be > 0",
    NULL },
  { T_Z, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: Z = %g must be > 0",
    NULL },
  { T_KH, ISO_CHECK_IF_SET, ISO_REQ_NONNEG,
    "%s: kh_each = %g must be >= 0 (negative stiffness)", NULL },
  { T_C, ISO_CHECK_IF_SET, ISO_REQ_NONNEG,
    "%s: c = %g must be >= 0 (negative damping)", NULL },
  { T_CH, ISO_CHECK_IF_SET, ISO_REQ_NONNEG,
    "%s: ch = %g must be >= 0 (negative damping)", NULL },
  { T_DELTA, ISO_CHECK_AFTER, ISO_REQ_ABOVE1,
    "%s: delta = L0/a = %g must be > 1 (the horizontal springs must be "
    "compressed at the equilibrium)", NULL },
  { T_GAMMA, ISO_CHECK_AFTER, ISO_REQ_NONNEG,
    "%s: gamma = 2 kh_each/kv = %g must be >= 0 (negative stiffness)", NULL },
  { T_GAMMA, ISO_CHECK_AFTER, ISO_REQ_FN, NULL, qzs_check_bistable },
  { T_XI, ISO_CHECK_AFTER, ISO_REQ_NONNEG,
    "%s: xi = %g must be >= 0 (negative damping)", NULL },
  { T_ZHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE,
    "%s: Zhat = Z/a = %g must be > 0 (transmissibility is relative to the "
    "base amplitude)", NULL },
  { T_WHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE, "%s: w_hat = %g must be > 0",
    NULL },
  { T_XIH, ISO_CHECK_AFTER, ISO_REQ_NONNEG,
    "%s: xi_h = %g must be >= 0 (negative damping)", NULL },
  { T_TAYLOR, ISO_CHECK_AFTER, ISO_REQ_FN, NULL, qzs_check_taylor },
};

/* Each group after any of its physical parameters: delta = L0/a,
 * gamma = 2 kh/kv, xi = c/(2 sqrt(kv m)), Zhat = Z/a,
 * xi_h = ch/sqrt(kv m). */
static const iso_derivation qzs_derive[] = {
  { T_DELTA, ISO_DERIVE_RATIO, 1.0, 2, 2, { T_L0, T_A }, NULL,
    ISO_REQ_NONE, NULL },
  { T_GAMMA, ISO_DERIVE_RATIO, 2.0, 2, 2, { T_KH, T_KV }, NULL,
    ISO_REQ_NONE, NULL },
  { T_XI, ISO_DERIVE_ROOT, 2.0, 3, 3, { T_C, T_KV, T_M }, NULL,
    ISO_REQ_NONE, NULL },
  { T_ZHAT, ISO_DERIVE_RATIO, 1.0, 2, 2, { T_Z, T_A }, NULL, ISO_REQ_NONE,
    NULL },
  { T_XIH, ISO_DERIVE_ROOT, 1.0, 3, 3, { T_CH, T_KV, T_M }, NULL,
    ISO_REQ_NONE, NULL },
};

static void
qzs_warn (const double v[], char *warn, size_t len)
{
  double lin = 1.0 + v[T_GAMMA] * (1.0 - v[T_DELTA]);
  if ((int) v[T_TAYLOR] == 1 && fabs (lin) < 1e-12)
    snprintf (warn, len,
              "qzs: taylor = 1 at the QZS point is a spring of zero "
              "stiffness");
}

/* Other names: zeta for the damping ratio, as in every model, and kh,
 * the former name of kh_each, the stiffness of each of the two springs
 * (doc/models.md, "Horizontal stiffness"). */
static const iso_param_alias qzs_aliases[] = {
  { "zeta", "xi" }, { "kh", "kh_each" }
};

/* Where the plausibility check of SI input finds its values. */
static const iso_si_fields qzs_si = {
  T_M, T_KV, T_L0, T_A, T_Z, T_ZHAT, T_WHAT
};

static const iso_resolve_spec qzs_spec = {
  "%s: %s must be a finite number", 0,
  sizeof qzs_checks / sizeof qzs_checks[0], qzs_checks,
  sizeof qzs_derive / sizeof qzs_derive[0], qzs_derive, qzs_warn,
  sizeof qzs_aliases / sizeof qzs_aliases[0], qzs_aliases,
  &qzs_si
};

/* ---- the harmonic set ------------------------------------------------ */

/* The odd set assumes u -> -u, theta -> theta + pi; the constant force
 * p_w of a load deviation (w_hat != 1) breaks it, so the model needs all
 * harmonics (with the mean; the start is the static deflection,
 * iso_static_guess).  doc/methods.md, "The harmonic set a model needs". */
static unsigned
qzs_flags (const iso_model_type *T, const double g[], const double opt[],
           char *why, size_t len)
{
  double what = g[P_WHAT - 1];
  (void) T;
  (void) opt;
  if (what == 1.0)
    return HB_ODD;
  snprintf (why, len,
            "qzs: w_hat = %g != 1 (load deviation) makes the response "
            "asymmetric, so it needs all harmonics (with the mean)", what);
  return HB_ALL;
}

/* ---- callbacks ------------------------------------------------------- */

static int
qzs_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
         double K[], void *params)
{
  (void) params;
  return iso_sdof_mck_checked (ndof, np, QZS_NP, p, P_XI, M, C, K);
}

static int
qzs_force (size_t ndof, size_t nt, const double theta[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double df_dq[], double df_dqd[], void *params)
{
  const qzs_data *d = params;
  double delta, gamma, xih;
  size_t j;
  (void) theta;
  if (ndof != 1 || np < QZS_NP || !d)
    return CONT_EINVAL;
  delta = p[P_DELTA];
  gamma = p[P_GAMMA];
  xih = p[P_XIH];
  for (j = 0; j < nt; j++)
    {
      double u = q[j], v = qd[j], dg;
      double g = elem_hslds (0.0, gamma, delta, d->taylor, u, &dg);
      if (xih != 0.0)
        {
          double dfu, dfv;
          f[j] = g + elem_geom_damper (xih, u, v, &dfu, &dfv);
          if (df_dq)
            {
              df_dq[j] = dg + dfu;
              if (df_dqd)
                df_dqd[j] = dfv;
            }
        }
      else
        {
          f[j] = g;
          if (df_dq)
            {
              df_dq[j] = dg;
              if (df_dqd)
                df_dqd[j] = 0.0;
            }
        }
    }
  return CONT_OK;
}

static int
qzs_excite (const hb_plan *hp, double omega, size_t np, const double p[],
            double Fex[], void *params)
{
  double pw;
  (void) params;
  if (np < QZS_NP || iso_sdof_base_excite (hp, omega, p[P_ZHAT], Fex) != 0)
    return CONT_EINVAL;
  pw = (p[P_WHAT] - 1.0) * sqrt (p[P_DELTA] * p[P_DELTA] - 1.0);
  if (pw != 0.0)
    {
      size_t i0 = hb_plan_index (hp, 0, HB_MEAN, 0);
      if (i0 == (size_t) -1)
        return CONT_EINVAL; /* w_hat != 1 needs harmonic 0 (HB_ALL) */
      Fex[i0] = -pw;
    }
  return CONT_OK;
}

static int
qzs_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  qzs_data *d = data;
  (void) g;
  if (!d || !sys)
    return CONT_EINVAL;
  d->taylor = (int) opt[0];
  iso_sdof_system (sys, QZS_NP, qzs_mck, qzs_excite, d);
  sys->force = qzs_force;
  sys->force_jac = HB_JAC_LOCAL;
  sys->pnames = qzs_pnames;
  return CONT_OK;
}

static int
qzs_output (const hb_plan *hp, const double X[], const double p[],
            const void *data, iso_output *out)
{
  (void) data;
  if (!hp || !X || !p || !out)
    return CONT_EINVAL;
  return iso_sdof_output_base (hp, X, p[P_ZHAT], out);
}

/* omega0 = sqrt(kv/m) from the settings (defaults of Table 3-1). */
static double
qzs_omega0 (size_t nset, const char *const names[], const double values[])
{
  return iso_sdof_omega0 (qzs_params, QZS_NTAB, T_M, T_KV, nset, names,
                          values);
}

const iso_model_type iso_qzs_type = {
  "qzs",
  "HSLDS/QZS isolator (doc/models.md, 5.3): vertical spring kv in parallel "
  "with two compressed horizontal springs kh_each (free length L0, length a "
  "at the equilibrium), viscous damper c, optional horizontal dampers ch "
  "(geometric damping xi_h) and load deviation w_hat, base excitation "
  "Z sin(omega t).  Exact law, or Taylor polynomial with taylor=N.  "
  "Output: absolute transmissibility T_a.",
  QZS_NTAB,
  qzs_params,
  QZS_NGROUPS,
  sizeof qzs_presets / sizeof qzs_presets[0],
  qzs_presets,
  1,
  HB_ODD,
  QZS_NT_MIN,
  NULL,
  sizeof (qzs_data),
  qzs_system,
  qzs_output,
  NULL,
  2,
  qzs_omega0,
  { 0.01, 5.0 },
  &qzs_spec, iso_resolve_table, NULL,
  qzs_flags,
};
