/* isolators/models/rubber.c -- the geometrically and physically nonlinear rubber
 * isolator (doc/models.md, rubber, thesis ch. 4).
 *
 * Part of isocont.  Two horizontal elastomers (static stiffness k_stc,
 * amplitude-dependent dynamic stiffness k_dyn(U) and loss factor eta(U)),
 * compressed from their free length L0 to a at the equilibrium, in
 * parallel with a vertical spring k_v and a viscous damper c; base
 * excitation z = Z sin(omega t), u = x - z.  Dimensionless (k_ref = k_v,
 * length a, tau = sqrt(k_v/m) t):
 *
 *   u'' + 2 xi u' + u + f_r[u] = Omega^2 Zhat sin(theta),
 *   f_r = 2 h(theta) u / sqrt(u^2 + 1),
 *   h   = gstc Y0 + gdyn(U) (y~ + eta(U) H[y~])   (axial force / (k_v a)),
 *   y   = sqrt(u^2 + 1) - delta = Y0 + y~       (axial deformation / a,
 *                                                 Y0 its mean),
 *
 * where H shifts every harmonic of y~ by +90 degrees (complex stiffness
 * k_dyn (1 + i eta) per harmonic: H[cos k th] = -sin k th,
 * H[sin k th] = cos k th), gstc = k_stc/k_v, gdyn = k_dyn(U)/k_v,
 * delta = L0/a, xi = c/(2 sqrt(k_v m)), Zhat = Z/a.  U is the amplitude of
 * the first harmonic of the relative displacement in mm (U = a |u_1|).
 * The fitted laws (thesis eqs. 4-33, 4-35; U in mm, stiffness in N/mm):
 *
 *   k_dyn(U) = clip(kdyn_A ln U + kdyn_B, 0, kdyn_max)     (220 N/mm cap)
 *   eta(U)   = max(0, eta0 + eta1 U + eta2 U^2 + eta3 U^3 + eta4 U^4).
 *
 * Because the properties depend on the response amplitude and the loss
 * term is defined per harmonic, this is a frequency-domain residual
 * (hb_fdres_fn): y~ is synthesised at the plan's nt samples, its Hilbert
 * shift is taken by the discrete kernel
 *
 *   H[y~](theta_j) = (2/nt) sum_l y~_l sum_{k=1}^{kmax} sin(k (theta_l - theta_j)),
 *
 * kmax = largest k < nt/2, the force is sampled and projected back.  The
 * Jacobian is exact (chain rule through Y0, H and U).  The fits were
 * measured for U <= U_fit = 15 mm; iso_rubber_amplitude_mm tells callers
 * whether a solution lies beyond it.  There is no time-domain form (hysteretic
 * damping), so iso_model_integrate reports CONT_ENOTSUP.
 *
 * p = [Omega, delta, gstc, xi, Zhat]; options kv, a (the scales that
 * turn u into mm and k_dyn into gdyn) and the coefficients of the laws.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "iso.h"
#include "iso_resolve.h"
#include "iso_sdof.h"
#include "iso_rubber.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum
{
  P_OMEGA = 0,
  P_DELTA,
  P_GSTC,
  P_XI,
  P_ZHAT,
  RB_NP
};

enum
{
  T_DELTA = 0,
  T_GSTC,
  T_XI,
  T_ZHAT,
  T_M,
  T_KSTC,
  T_L0,
  T_C,
  T_Z,
  T_KV, /* options from here */
  T_A,
  T_KA,
  T_KB,
  T_KMAX,
  T_E0,
  T_E1,
  T_E2,
  T_E3,
  T_E4,
  T_UFIT,
  RB_NTAB
};

#define RB_NGROUPS 4
#define RB_FIRST_OPT T_KV
#define RB_NOPT (RB_NTAB - RB_FIRST_OPT)
/* largest AFT sample count the callbacks support (stack scratch) */
#define RB_NT_MAX 512
#define RB_BISTABLE_TOL 1e-12

static const iso_param_info rb_params[RB_NTAB] = {
  { "delta", ISO_GROUP, "1", 50.0 / 47.5,
    "L0/a: free / equilibrium length of the elastomers (> 1)" },
  { "gstc", ISO_GROUP, "1", 8.0, "kstc/kv: static stiffness ratio" },
  { "xi", ISO_GROUP, "1", 0.01, "c/(2 sqrt(kv m)): viscous damping ratio" },
  { "Zhat", ISO_GROUP, "1", 0.005, "Z/a: base excitation amplitude" },
  { "m", ISO_PHYSICAL, "kg", 7.0, "isolated mass" },
  { "kstc", ISO_PHYSICAL, "N/m", 92000.0,
    "static stiffness of EACH elastomer" },
  { "L0", ISO_PHYSICAL, "m", 0.05, "free length of the elastomers" },
  { "c", ISO_PHYSICAL, "N s/m", NAN, "vertical viscous damper" },
  { "Z", ISO_PHYSICAL, "m", NAN, "base displacement amplitude" },
  { "kv", ISO_OPTION, "N/m", 11500.0,
    "vertical spring stiffness (reference stiffness; sets gstc, xi)" },
  { "a", ISO_OPTION, "m", 0.0475,
    "elastomer length at the equilibrium (length scale; sets delta, Zhat)" },
  { "kdyn_A", ISO_OPTION, "N/mm", -67.39,
    "k_dyn = kdyn_A ln(U/mm) + kdyn_B (thesis eq. 4-33)" },
  { "kdyn_B", ISO_OPTION, "N/mm", 321.93, "see kdyn_A" },
  { "kdyn_max", ISO_OPTION, "N/mm", 220.0,
    "cap of k_dyn (the log fit diverges as U -> 0)" },
  { "eta0", ISO_OPTION, "1", -0.21,
    "eta = max(0, sum_i eta_i U^i), U in mm (thesis eq. 4-35)" },
  { "eta1", ISO_OPTION, "1/mm", 0.15, "see eta0" },
  { "eta2", ISO_OPTION, "1/mm^2", -0.021, "see eta0" },
  { "eta3", ISO_OPTION, "1/mm^3", 0.0013, "see eta0" },
  { "eta4", ISO_OPTION, "1/mm^4", -3.1e-5, "see eta0" },
  { "U_fit", ISO_OPTION, "mm", 15.0,
    "largest amplitude of the measurements behind the fits" },
};

static const iso_preset rb_presets[] = {
  { "table4-1",
    "Table 4-1: m = 7 kg, kv = 11.5 N/mm, kstc = 92 N/mm, a = 47.5 mm, "
    "L0 = 50 mm, xi = 0.01, thesis fits of k_dyn and eta",
    "m=7,kv=11500,kstc=92000,a=0.0475,L0=0.05,xi=0.01,kdyn_A=-67.39,"
    "kdyn_B=321.93,kdyn_max=220,eta0=-0.21,eta1=0.15,eta2=-0.021,"
    "eta3=0.0013,eta4=-3.1e-5,U_fit=15" },
};

static const char *const rb_pnames[RB_NP]
    = { "Omega", "delta", "gstc", "xi", "Zhat" };

/* Model data: scales and the laws (copied from the options). */
typedef struct
{
  double a_mm;   /* length scale a in mm        */
  double kv_mm;  /* k_v in N/mm                 */
  double kA, kB, kmax;
  double eta[5];
  double U_fit;
} rb_data;

/* ---- the laws ---------------------------------------------------------- */

/* k_dyn(U) in N/mm and its derivative in N/mm^2 (U in mm). */
static void
rb_kdyn (const rb_data *d, double U, double *k, double *dk)
{
  double v;
  if (!(U > 0.0))
    {
      *k = d->kmax;
      *dk = 0.0;
      return;
    }
  v = d->kA * log (U) + d->kB;
  if (v >= d->kmax)
    {
      *k = d->kmax;
      *dk = 0.0;
    }
  else if (v <= 0.0)
    {
      *k = 0.0;
      *dk = 0.0;
    }
  else
    {
      *k = v;
      *dk = d->kA / U;
    }
}

/* eta(U) and its derivative in 1/mm. */
static void
rb_eta (const rb_data *d, double U, double *e, double *de)
{
  double v = 0.0, dv = 0.0;
  int i;
  for (i = 4; i >= 0; i--)
    {
      dv = dv * U + v;
      v = v * U + d->eta[i];
    }
  if (v > 0.0)
    {
      *e = v;
      *de = dv;
    }
  else
    {
      *e = 0.0;
      *de = 0.0;
    }
}

/* ---- resolve (iso_resolve.h) ------------------------------------------- */

/* gstc <= 1/(2 (delta - 1)): 1 + 2 gstc (1 - delta) >= 0 up to round-off. */
static int
rb_check_bistable (const char *model, const double v[], char *err,
                  size_t errlen)
{
  double lin = 1.0 + 2.0 * v[T_GSTC] * (1.0 - v[T_DELTA]);
  if (!(lin < -RB_BISTABLE_TOL))
    return 0;
  snprintf (err, errlen,
            "%s: gstc = %g with delta = %g is bistable: "
            "1 + 2 gstc (1 - delta) = %g < 0 (need gstc <= %g)",
            model, v[T_GSTC], v[T_DELTA], lin, 1.0 / (2.0 * (v[T_DELTA] - 1.0)));
  return 1;
}

#define RB_POSITIVE(T, WHEN, NAME)                                          \
  { T, WHEN, ISO_REQ_POSITIVE, "%s: " NAME " = %g must be > 0", NULL }

/* Physical parameters that were given, and the options, must be
 * physical; then the groups. */
static const iso_check rb_checks[] = {
  RB_POSITIVE (T_M, ISO_CHECK_IF_SET, "m"),
  RB_POSITIVE (T_L0, ISO_CHECK_IF_SET, "L0"),
  RB_POSITIVE (T_Z, ISO_CHECK_IF_SET, "Z"),
  RB_POSITIVE (T_KV, ISO_CHECK_ALWAYS, "kv"),
  RB_POSITIVE (T_A, ISO_CHECK_ALWAYS, "a"),
  RB_POSITIVE (T_KMAX, ISO_CHECK_ALWAYS, "kdyn_max"),
  RB_POSITIVE (T_UFIT, ISO_CHECK_ALWAYS, "U_fit"),
  { T_KSTC, ISO_CHECK_IF_SET, ISO_REQ_NONNEG,
    "%s: kstc = %g must be >= 0 (negative stiffness)", NULL },
  { T_C, ISO_CHECK_IF_SET, ISO_REQ_NONNEG,
    "%s: c = %g must be >= 0 (negative damping)", NULL },
  { T_DELTA, ISO_CHECK_AFTER, ISO_REQ_ABOVE1,
    "%s: delta = L0/a = %g must be > 1 (the elastomers must be compressed "
    "at the equilibrium)", NULL },
  { T_GSTC, ISO_CHECK_AFTER, ISO_REQ_NONNEG,
    "%s: gstc = kstc/kv = %g must be >= 0 (negative stiffness)", NULL },
  { T_GSTC, ISO_CHECK_AFTER, ISO_REQ_FN, NULL, rb_check_bistable },
  { T_XI, ISO_CHECK_AFTER, ISO_REQ_NONNEG,
    "%s: xi = %g must be >= 0 (negative damping)", NULL },
  { T_ZHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE,
    "%s: Zhat = Z/a = %g must be > 0", NULL },
};

/* Each group after any of its physical parameters: delta = L0/a,
 * gstc = kstc/kv, xi = c/(2 sqrt(kv m)), Zhat = Z/a. */
static const iso_derivation rb_derive[] = {
  { T_DELTA, ISO_DERIVE_RATIO, 1.0, 2, 2, { T_L0, T_A }, NULL,
    ISO_REQ_NONE, NULL },
  { T_GSTC, ISO_DERIVE_RATIO, 1.0, 2, 2, { T_KSTC, T_KV }, NULL,
    ISO_REQ_NONE, NULL },
  { T_XI, ISO_DERIVE_ROOT, 2.0, 3, 3, { T_C, T_KV, T_M }, NULL,
    ISO_REQ_NONE, NULL },
  { T_ZHAT, ISO_DERIVE_RATIO, 1.0, 2, 2, { T_Z, T_A }, NULL, ISO_REQ_NONE,
    NULL },
};

/* The base amplitude beyond the range of the fits. */
static void
rb_warn (const double v[], char *warn, size_t len)
{
  if (v[T_ZHAT] * v[T_A] * 1000.0 > v[T_UFIT])
    snprintf (warn, len,
              "rubber: Z = %g mm exceeds the fitted range U <= %g mm of "
              "k_dyn and eta",
              v[T_ZHAT] * v[T_A] * 1000.0, v[T_UFIT]);
}

/* Other names of the damping ratio, so every model takes zeta and xi. */
static const iso_param_alias rb_aliases[] = { { "zeta", "xi" } };

static const iso_resolve_spec rb_spec = {
  "%s: %s must be a finite number", 0,
  sizeof rb_checks / sizeof rb_checks[0], rb_checks,
  sizeof rb_derive / sizeof rb_derive[0], rb_derive, rb_warn,
  1, rb_aliases, NULL
};

/* ---- callbacks ----------------------------------------------------------- */

static int
rb_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
        double K[], void *params)
{
  (void) params;
  return iso_sdof_mck_checked (ndof, np, RB_NP, p, P_XI, M, C, K);
}

/* kern[m] = (2/nt) sum_{k=1}^{kmax} sin(2 pi k m / nt), so that
 * H[y](theta_j) = sum_l kern[(l - j) mod nt] y_l. */
static void
rb_kernel (size_t nt, double kern[])
{
  size_t m, k, kmax = (nt - 1) / 2;
  for (m = 0; m < nt; m++)
    {
      double s = 0.0;
      for (k = 1; k <= kmax; k++)
        s += sin (2.0 * M_PI * (double) ((k * m) % nt) / (double) nt);
      kern[m] = 2.0 * s / (double) nt;
    }
}

static void
rb_hilbert (size_t nt, const double kern[], const double y[], double hy[])
{
  size_t j, l;
  for (j = 0; j < nt; j++)
    {
      double s = 0.0;
      for (l = 0; l < nt; l++)
        s += kern[(l + nt - j) % nt] * y[l];
      hy[j] = s;
    }
}

static int
rb_fdres (const hb_plan *hp, const double X[], double omega, size_t np,
          const double p[], double F[], double dF_dX[], void *params)
{
  const rb_data *d = params;
  size_t nt = hb_plan_nt (hp), n = hb_plan_size (hp), j, l, m;
  size_t ic = hb_plan_index (hp, 1, HB_COS, 0);
  size_t is = hb_plan_index (hp, 1, HB_SIN, 0);
  double q[RB_NT_MAX], s[RB_NT_MAX], ds[RB_NT_MAX], yt[RB_NT_MAX];
  double hy[RB_NT_MAX], kern[RB_NT_MAX], f[RB_NT_MAX];
  double delta, gstc, Y0, U1, U, kd, dkd, eta, deta, gd, dgd;
  int st;
  (void) omega;
  if (!d || !hp || np < RB_NP || nt > RB_NT_MAX || n > RB_NT_MAX
      || hb_plan_ndof (hp) != 1 || ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  delta = p[P_DELTA];
  gstc = p[P_GSTC];
  if ((st = hb_to_time (hp, X, q, NULL)) != CONT_OK)
    return st;
  Y0 = 0.0;
  for (j = 0; j < nt; j++)
    {
      double r = sqrt (q[j] * q[j] + 1.0);
      s[j] = q[j] / r;          /* u / sqrt(u^2 + 1) = dy/du   */
      ds[j] = 1.0 / (r * r * r); /* d s / du                    */
      yt[j] = r - delta;
      Y0 += yt[j];
    }
  Y0 /= (double) nt;
  for (j = 0; j < nt; j++)
    yt[j] -= Y0;
  rb_kernel (nt, kern);
  rb_hilbert (nt, kern, yt, hy);
  U1 = hypot (X[ic], X[is]);
  U = d->a_mm * U1;
  rb_kdyn (d, U, &kd, &dkd);
  rb_eta (d, U, &eta, &deta);
  gd = kd / d->kv_mm;
  dgd = dkd / d->kv_mm;
  for (j = 0; j < nt; j++)
    {
      double h = gstc * Y0 + gd * (yt[j] + eta * hy[j]);
      f[j] = 2.0 * h * s[j];
      q[j] = h; /* keep h for the Jacobian */
    }
  if ((st = hb_from_time (hp, f, F)) != CONT_OK)
    return st;
  if (dF_dX)
    {
      double e[RB_NT_MAX], w[RB_NT_MAX], hw[RB_NT_MAX], xm[RB_NT_MAX];
      double col[RB_NT_MAX], fU[RB_NT_MAX], dU[2];
      /* df_j/dU (per unit of U in mm) projected: fU */
      for (j = 0; j < nt; j++)
        f[j] = 2.0 * s[j] * (dgd * (yt[j] + eta * hy[j]) + gd * deta * hy[j]);
      if ((st = hb_from_time (hp, f, fU)) != CONT_OK)
        return st;
      if (U1 > 0.0)
        {
          dU[0] = d->a_mm * X[ic] / U1;
          dU[1] = d->a_mm * X[is] / U1;
        }
      else
        dU[0] = dU[1] = 0.0;
      for (m = 0; m < n; m++)
        xm[m] = 0.0;
      for (m = 0; m < n; m++)
        {
          double S = 0.0;
          xm[m] = 1.0;
          st = hb_to_time (hp, xm, e, NULL);
          xm[m] = 0.0;
          if (st != CONT_OK)
            return st;
          /* w_l = s_l e_l = dy_l/dX_m */
          for (l = 0; l < nt; l++)
            {
              w[l] = s[l] * e[l];
              S += w[l];
            }
          rb_hilbert (nt, kern, w, hw);
          for (j = 0; j < nt; j++)
            {
              /* dh_j = gstc dY0 + gd (dy~_j + eta H[dy~]_j),
                 dY0 = S/nt, dy~_j = w_j - S/nt, H[const] = 0 */
              double dh = gstc * S / (double) nt
                          + gd * (w[j] - S / (double) nt + eta * hw[j]);
              f[j] = 2.0 * (dh * s[j] + q[j] * ds[j] * e[j]);
            }
          if ((st = hb_from_time (hp, f, col)) != CONT_OK)
            return st;
          for (j = 0; j < n; j++)
            {
              double v = col[j];
              if (m == ic)
                v += fU[j] * dU[0];
              else if (m == is)
                v += fU[j] * dU[1];
              dF_dX[j * n + m] = v;
            }
        }
    }
  return CONT_OK;
}

static int
rb_excite (const hb_plan *hp, double omega, size_t np, const double p[],
           double Fex[], void *params)
{
  (void) params;
  if (np < RB_NP || iso_sdof_base_excite (hp, omega, p[P_ZHAT], Fex) != 0)
    return CONT_EINVAL;
  return CONT_OK;
}

static int
rb_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  rb_data *d = data;
  int i;
  (void) g;
  if (!d || !sys)
    return CONT_EINVAL;
  d->kv_mm = opt[T_KV - RB_FIRST_OPT] / 1000.0;
  d->a_mm = opt[T_A - RB_FIRST_OPT] * 1000.0;
  d->kA = opt[T_KA - RB_FIRST_OPT];
  d->kB = opt[T_KB - RB_FIRST_OPT];
  d->kmax = opt[T_KMAX - RB_FIRST_OPT];
  for (i = 0; i < 5; i++)
    d->eta[i] = opt[T_E0 - RB_FIRST_OPT + (size_t) i];
  d->U_fit = opt[T_UFIT - RB_FIRST_OPT];
  iso_sdof_system (sys, RB_NP, rb_mck, rb_excite, d);
  sys->fdres = rb_fdres;
  sys->fdres_jac = 1;
  sys->pnames = rb_pnames;
  return CONT_OK;
}

/* T_a etc. as for every base-excited model (doc/models.md).  Whether the
 * amplitude U = a |u_1| stays in the fitted range U <= U_fit is reported
 * by iso_rubber_amplitude_mm (iso_rubber.h). */
static int
rb_output (const hb_plan *hp, const double X[], const double p[],
           const void *data, iso_output *out)
{
  if (!hp || !X || !p || !out || !data || !(p[P_ZHAT] > 0.0))
    return CONT_EINVAL;
  return iso_sdof_output_base (hp, X, p[P_ZHAT], out);
}

/* omega0 = sqrt(kv/m) (6.45 Hz * 2 pi for Table 4-1). */
static double
rb_omega0 (size_t nset, const char *const names[], const double values[])
{
  return iso_sdof_omega0 (rb_params, RB_NTAB, T_M, T_KV, nset, names,
                          values);
}

extern const iso_model_type iso_rubber_type;

int
iso_rubber_amplitude_mm (const iso_model *m, const hb_plan *hp,
                         const double X[], double *U_mm, double *U_fit)
{
  const double *opt;
  size_t ic, is;
  double U;
  if (!m || !hp || !X || iso_model_type_of (m) != &iso_rubber_type
      || !iso_model_system (m) || !(opt = iso_model_options (m)))
    return CONT_EINVAL;
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  U = 1000.0 * opt[T_A - RB_FIRST_OPT] * hypot (X[ic], X[is]);
  if (U_mm)
    *U_mm = U;
  if (U_fit)
    *U_fit = opt[T_UFIT - RB_FIRST_OPT];
  return U > opt[T_UFIT - RB_FIRST_OPT] ? 1 : 0;
}

const iso_model_type iso_rubber_type = {
  "rubber",
  "Geometrically and physically nonlinear rubber isolator (doc/models.md): "
  "vertical spring kv and damper c with two compressed horizontal "
  "elastomers (free length L0, length a at the equilibrium) of static "
  "stiffness kstc, dynamic stiffness k_dyn(U) and loss factor eta(U) "
  "(U = first-harmonic relative amplitude in mm; fits valid for "
  "U <= U_fit), base excitation Z sin(omega t).  Frequency-domain "
  "(complex stiffness per harmonic); no time-domain integration.",
  RB_NTAB,
  rb_params,
  RB_NGROUPS,
  sizeof rb_presets / sizeof rb_presets[0],
  rb_presets,
  1,
  HB_ALL,
  32,
  NULL,
  sizeof (rb_data),
  rb_system,
  rb_output,
  NULL,
  2,
  rb_omega0,
  { 0.1, 1.5 },
  &rb_spec, iso_resolve_table, NULL,
  NULL, /* flags_t: always default_flags */
};
