/* tests/t_iso_model.c -- registry, model instances (ordered settings,
 * presets, validation), output helpers and the FRF driver's error paths. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso.h"
#include "iso_resolve.h"
#include "iso_frf.h"
#include "tap.h"

static iso_model *
make (const char *type)
{
  return iso_model_alloc (iso_model_lookup (type));
}

/* A Duffing-like test type whose force fails beyond |q| > 0.3: with
 * fail = +1 (outside the domain, recoverable) or -1 (fatal). */
static int
bad_resolve (size_t nset, const char *const names[], const double values[],
             double g[], double opt[], char *err, char *warn, size_t errlen)
{
  size_t i;
  (void) err;
  (void) errlen;
  g[0] = 0.05;
  opt[0] = 0;
  for (i = 0; i < nset; i++)
    if (strcmp (names[i], "recoverable") == 0)
      opt[0] = values[i];
  warn[0] = '\0';
  return CONT_OK;
}

static int
bad_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
         double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  M[0] = 1;
  C[0] = 2 * p[1];
  K[0] = 1;
  return 0;
}

static int
bad_force (size_t ndof, size_t nt, const double theta[], const double q[],
           const double qd[], size_t np, const double p[], double f[],
           double df_dq[], double df_dqd[], void *params)
{
  const int *fail = params;
  size_t j;
  (void) ndof;
  (void) theta;
  (void) qd;
  (void) np;
  (void) p;
  for (j = 0; j < nt; j++)
    {
      if (fabs (q[j]) > 0.3)
        return *fail;
      f[j] = q[j] * q[j] * q[j];
      if (df_dq)
        df_dq[j] = 3 * q[j] * q[j];
      if (df_dqd)
        df_dqd[j] = 0;
    }
  return 0;
}

static int
bad_excite (const hb_plan *hp, double omega, size_t np, const double p[],
            double Fex[], void *params)
{
  (void) omega;
  (void) np;
  (void) p;
  (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = 0.1;
  return 0;
}

static int
bad_system (const double g[], const double opt[], void *data, hb_system *sys)
{
  int *fail = data;
  (void) g;
  *fail = opt[0] > 0 ? 1 : -1;
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = 2;
  sys->mck = bad_mck;
  sys->force = bad_force;
  sys->force_jac = HB_JAC_LOCAL;
  sys->excite = bad_excite;
  sys->params = data;
  return CONT_OK;
}

static int
bad_output (const hb_plan *hp, const double X[], const double p[],
            const void *data, iso_output *out)
{
  (void) p;
  (void) data;
  return iso_output_force_excited (hp, X, out);
}

static const iso_param_info bad_params[] = {
  { "zeta", ISO_GROUP, "1", 0.05, "damping" },
  { "recoverable", ISO_OPTION, "1", 0, "1: force returns +1, else -1" },
};

static const iso_model_type bad_type = {
  "failing", "test model whose force fails beyond |q| > 0.3", 2, bad_params,
  1, 0, NULL, 0, HB_ODD, 0, bad_resolve, sizeof (int), bad_system,
  bad_output, NULL, 0, NULL, { 0, 0 }, NULL, NULL, NULL, NULL
};


/* ---- a table-driven test type: groups r = a / b, s = c / (2 sqrt(b d)),
 * physical a, b, c, d, option o (0 or 1, checked as it is set) ---- */
enum { R_R, R_S, R_A, R_B, R_C, R_D, R_O, R_N };

static const iso_param_info rt_params[R_N] = {
  { "r", ISO_GROUP, "1", 2.0, "ratio a / b (> 1)" },
  { "s", ISO_GROUP, "1", 0.1, "c / (2 sqrt(b d))" },
  { "a", ISO_PHYSICAL, "m", 4.0, "numerator of r" },
  { "b", ISO_PHYSICAL, "m", 2.0, "denominator of r, scale of s" },
  { "c", ISO_PHYSICAL, "1", NAN, "sets s (no default)" },
  { "d", ISO_PHYSICAL, "1", 1.0, "scale of s" },
  { "o", ISO_OPTION, "1", 0.0, "0 or 1" },
};

/* fails when r s > 10 */
static int
rt_check_product (const char *model, const double v[], char *err,
                 size_t errlen)
{
  if (!(v[R_R] * v[R_S] > 10.0))
    return 0;
  snprintf (err, errlen, "%s: r s = %g > 10", model, v[R_R] * v[R_S]);
  return 1;
}

static const iso_check rt_checks[] = {
  { R_O, ISO_CHECK_SET, ISO_REQ_BOOL, "%s: o must be 0 or 1 (got %g)",
    NULL },
  { R_B, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE, "%s: b = %g must be > 0",
    NULL },
  { R_D, ISO_CHECK_IF_SET, ISO_REQ_POSITIVE, "%s: d = %g must be > 0",
    NULL },
  { R_R, ISO_CHECK_AFTER, ISO_REQ_ABOVE1, "%s: r = %g must be > 1", NULL },
  { R_S, ISO_CHECK_AFTER, ISO_REQ_FN, NULL, rt_check_product },
};

/* r after a or b (both trigger), s after c only (b, d are scales) */
static const iso_derivation rt_derive[] = {
  { R_R, ISO_DERIVE_RATIO, 1.0, 2, 2, { R_A, R_B }, NULL, ISO_REQ_NONE,
    NULL },
  { R_S, ISO_DERIVE_ROOT, 2.0, 1, 3, { R_C, R_B, R_D }, NULL,
    ISO_REQ_NONNEG, "%s: c = %g must be >= 0" },
};

static void
rt_warn (const double v[], char *warn, size_t len)
{
  if (v[R_S] > 1.0)
    snprintf (warn, len, "rt: s = %g > 1", v[R_S]);
}

static const iso_resolve_spec rt_spec = {
  "%s: %s is not finite", 0, sizeof rt_checks / sizeof rt_checks[0],
  rt_checks, sizeof rt_derive / sizeof rt_derive[0], rt_derive, rt_warn,
  0, NULL, NULL
};

static const iso_model_type rt_type = {
  "rt", "table-driven resolve test type", R_N, rt_params, 2, 0, NULL, 0,
  HB_ODD, 0, NULL, 0, NULL, NULL, NULL, 0, NULL, { 0, 0 },
  &rt_spec, iso_resolve_table, NULL, NULL
};

/* Resolves "n1=v1,n2=v2,..." (at most 8) of rt_type. */
static int
rt_resolve (const char *list, double g[2], double opt[1], char *err,
            char *warn)
{
  const char *names[8];
  double values[8];
  char buf[8][16];
  size_t n = 0;
  const char *s = list;
  while (s != NULL && *s != '\0' && n < 8)
    {
      const char *eq = strchr (s, '=');
      snprintf (buf[n], sizeof buf[n], "%.*s", (int) (eq - s), s);
      names[n] = buf[n];
      values[n] = strtod (eq + 1, NULL);
      n++;
      s = strchr (s, ',');
      if (s != NULL)
        s++;
    }
  return iso_model_type_resolve (&rt_type, n, names, values, g, opt, err,
                                 warn, 256);
}

/* The steps of iso_resolve_table on rt_type. */
static void
test_resolve_table (void)
{
  double g[2], opt[1], v[R_N];
  char err[256], warn[256];
  int st;
  const char *nm[2] = { "a", "zz" };
  double vals[2] = { 8.0, 1.0 };

  st = rt_resolve ("", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[0] == 2.0 && g[1] == 0.1 && opt[0] == 0.0
              && warn[0] == '\0' && err[0] == '\0',
          "resolve table: defaults (%s)", err);
  st = rt_resolve ("r=3,a=8", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[0] == 4.0, "a after r: r = a / b = %g", g[0]);
  st = rt_resolve ("a=8,r=3", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[0] == 3.0, "r after a: r wins (%g)", g[0]);
  st = rt_resolve ("r=3,b=1", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[0] == 4.0,
          "a trigger set after r derives r = a / b with a's default (%g)",
          g[0]);
  st = rt_resolve ("d=4", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[1] == 0.1,
          "scales without the trigger c: s keeps its value (%g)", g[1]);
  st = rt_resolve ("s=0.3,c=2,d=0.25", g, opt, err, warn);
  tap_ok (st == CONT_OK && fabs (g[1] - 2.0 / (2.0 * sqrt (2.0 * 0.25)))
                               < 1e-15,
          "c after s: s = c / (2 sqrt(b d)) with the final scales (%g)", g[1]);
  st = rt_resolve ("c=2,s=0.3,d=0.25", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[1] == 0.3, "s after c: s wins (%g)", g[1]);
  st = rt_resolve ("c=4,b=1", g, opt, err, warn);
  tap_ok (st == CONT_OK && g[1] == 2.0 && strcmp (warn, "rt: s = 2 > 1") == 0,
          "warn callback sees the final values ('%s')", warn);
  st = rt_resolve ("c=-1", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: c = -1 must be >= 0") == 0,
          "check on the derivation's partner ('%s')", err);
  st = rt_resolve ("b=-1,o=3", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: o must be 0 or 1 (got 3)") == 0,
          "ISO_CHECK_SET runs while reading, before the others ('%s')", err);
  st = rt_resolve ("b=-1", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: b = -1 must be > 0") == 0,
          "ISO_CHECK_ALWAYS ('%s')", err);
  st = rt_resolve ("d=0", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: d = 0 must be > 0") == 0,
          "ISO_CHECK_IF_SET on a set value ('%s')", err);
  st = rt_resolve ("a=1", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: r = 0.5 must be > 1") == 0,
          "ISO_CHECK_AFTER on the derived value ('%s')", err);
  st = rt_resolve ("r=20,s=1", g, opt, err, warn);
  tap_ok (st == ISO_EPARAM && strcmp (err, "rt: r s = 20 > 10") == 0,
          "ISO_REQ_FN check ('%s')", err);
  st = rt_resolve ("o=1,zz=2", g, opt, err, warn);
  tap_ok (st == ISO_EUNKNOWN && strcmp (err, "rt: unknown parameter 'zz'") == 0,
          "unknown name ('%s')", err);
  st = rt_resolve ("o=1", g, opt, err, warn);
  tap_ok (st == CONT_OK && opt[0] == 1.0, "option copied to opt[]");
  {
    const char *n1[1] = { "a" };
    double v1[1] = { NAN };
    st = iso_model_type_resolve (&rt_type, 1, n1, v1, g, opt, err, warn,
                                 sizeof err);
    tap_ok (st == ISO_EPARAM && strcmp (err, "rt: a is not finite") == 0,
            "non-finite value ('%s')", err);
    st = iso_model_type_resolve (&rt_type, 1, n1, v1, g, opt, NULL, NULL, 0);
    tap_ok (st == ISO_EPARAM, "NULL err and warn buffers");
  }
  iso_param_values (rt_params, R_N, 2, nm, vals, v);
  tap_ok (v[R_A] == 8.0 && v[R_B] == 2.0 && isnan (v[R_C]),
          "iso_param_values: last settings over defaults, unknown skipped");
  tap_ok (iso_param_find (rt_params, R_N, "d") == R_D
              && iso_param_find (rt_params, R_N, "zz") == (size_t) -1
              && iso_param_find (rt_params, R_N, NULL) == (size_t) -1,
          "iso_param_find");
  {
    iso_model *m = iso_model_alloc (&rt_type);
    tap_ok (m == NULL, "a table-driven type without system has no instance");
    m = make ("linear");
    tap_ok (iso_model_set (m, NULL, 1.0) == CONT_EINVAL
                && iso_model_errmsg (m)[0] != '\0',
            "set with NULL name leaves a message ('%s')", iso_model_errmsg (m));
    tap_ok (iso_model_preset (m, NULL) == CONT_EINVAL
                && strstr (iso_model_errmsg (m), "preset") != NULL,
            "preset NULL leaves a message ('%s')", iso_model_errmsg (m));
    iso_model_free (m);
  }
}

int
main (void)
{
  iso_model *m;
  size_t i;
  int st, found_lin = 0, found_duf = 0, found_base = 0;
  const double *p;

  test_resolve_table ();

  /* ---- registry ---- */
  tap_ok (iso_model_count () >= 3, "registry has at least 3 models (%zu)",
          iso_model_count ());
  for (i = 0; i < iso_model_count (); i++)
    {
      const iso_model_type *T = iso_model_nth (i);
      found_lin |= strcmp (T->name, "linear") == 0;
      found_duf |= strcmp (T->name, "duffing") == 0;
      found_base |= strcmp (T->name, "duffing-base") == 0;
    }
  tap_ok (found_lin && found_duf && found_base,
          "linear, duffing and duffing-base are registered");
  tap_ok (iso_model_nth (iso_model_count ()) == NULL, "nth out of range is NULL");
  tap_ok (iso_model_lookup ("no-such-model") == NULL, "unknown name is NULL");
  tap_ok (iso_model_lookup (NULL) == NULL, "lookup (NULL) is NULL");
  {
    int names_ok = 1, groups_first = 1;
    for (i = 0; i < iso_model_count (); i++)
      {
        const iso_model_type *T = iso_model_nth (i);
        size_t j, ng = 0;
        for (j = 0; j < T->nparams; j++)
          {
            if (T->params[j].kind == ISO_GROUP)
              {
                ng++;
                if (j >= T->ngroups)
                  groups_first = 0;
              }
            if (T->params[j].name == NULL || T->params[j].unit == NULL)
              names_ok = 0;
          }
        if (ng != T->ngroups)
          groups_first = 0;
      }
    tap_ok (names_ok, "every parameter has a name and a unit");
    tap_ok (groups_first, "groups come first and ngroups matches the table");
  }
  tap_ok (iso_model_alloc (NULL) == NULL, "alloc (NULL) is NULL");
  iso_model_free (NULL);
  tap_ok (1, "iso_model_free (NULL) is a no-op");

  /* ---- duffing: defaults, p vector, names ---- */
  m = make ("duffing");
  tap_ok (m != NULL, "duffing instance allocated");
  tap_ok (iso_model_system (m) == NULL, "no system before build");
  st = iso_model_build (m);
  tap_ok (st == CONT_OK, "build with defaults");
  p = iso_model_p (m);
  tap_ok (iso_model_np (m) == 4, "np = 1 + 3 groups");
  tap_close (p[0], 1.0, 0, "p[0] = Omega = 1");
  tap_close (p[1], 0.01, 1e-15, "default zeta = 0.01");
  tap_close (p[2], 1.0, 1e-15, "default beta = 1");
  tap_close (p[3], 0.1, 1e-15, "default F = 0.1");
  tap_ok (strcmp (iso_model_pnames (m)[0], "Omega") == 0
              && strcmp (iso_model_pnames (m)[3], "F") == 0,
          "pnames Omega, ..., F");
  tap_ok (iso_model_pindex (m, "beta") == 2, "pindex (beta) = 2");
  tap_ok (iso_model_pindex (m, "nope") == (size_t) -1, "pindex unknown = -1");
  tap_ok (iso_model_system (m) != NULL && iso_model_system (m)->np == 4
              && iso_model_system (m)->iomega == 0,
          "system follows p[0] = Omega");

  /* ---- errors on settings ---- */
  st = iso_model_set (m, "gamma", 1.0);
  tap_ok (st == ISO_EUNKNOWN && strstr (iso_model_errmsg (m), "gamma") != NULL,
          "unknown parameter -> ISO_EUNKNOWN naming it (%s)",
          iso_model_errmsg (m));
  st = iso_model_set (m, "zeta", NAN);
  tap_ok (st == CONT_EINVAL, "NaN value -> CONT_EINVAL");
  st = iso_model_set (m, "zeta", INFINITY);
  tap_ok (st == CONT_EINVAL, "infinite value -> CONT_EINVAL");
  tap_ok (iso_model_set_str (m, "zeta") == CONT_EINVAL, "'zeta' without = rejected");
  tap_ok (iso_model_set_str (m, "=1") == CONT_EINVAL, "'=1' rejected");
  tap_ok (iso_model_set_str (m, "zeta=abc") == CONT_EINVAL, "'zeta=abc' rejected");
  tap_ok (iso_model_set_str (m, "zeta=1x") == CONT_EINVAL, "'zeta=1x' rejected");
  tap_ok (iso_model_set_str (m, "zeta=nan") == CONT_EINVAL, "'zeta=nan' rejected");
  tap_ok (iso_model_set (NULL, "zeta", 1) == CONT_EINVAL, "set on NULL model");
  tap_ok (iso_model_preset (m, "nope") == ISO_EUNKNOWN, "unknown preset");
  tap_ok (iso_model_build (NULL) == CONT_EINVAL, "build (NULL)");
  iso_model_free (m);

  /* ---- order: a later setting overrides an earlier one ---- */
  m = make ("duffing");
  iso_model_set (m, "zeta", 0.02);
  iso_model_set (m, "m", 4.0);
  iso_model_set (m, "k", 9.0);
  iso_model_set (m, "c", 0.6); /* zeta = 0.6 / (2 sqrt(36)) = 0.05 */
  st = iso_model_build (m);
  tap_ok (st == CONT_OK, "build with c after zeta");
  tap_close (iso_model_p (m)[1], 0.05, 1e-15, "c after zeta: zeta = c/(2 sqrt(k m))");
  iso_model_set_str (m, " zeta = 0.03 ");
  iso_model_build (m);
  tap_close (iso_model_p (m)[1], 0.03, 1e-15, "zeta after c wins (set_str with spaces)");
  iso_model_set (m, "f0", 0.9); /* F = f0 / k = 0.1 */
  iso_model_set (m, "k3", 4.5); /* beta = k3 / k = 0.5 */
  iso_model_build (m);
  tap_close (iso_model_p (m)[3], 0.1, 1e-15, "F = f0 / k");
  tap_close (iso_model_p (m)[2], 0.5, 1e-15, "beta = k3 / k");
  tap_close (iso_model_type_of (m)->omega0 (0, NULL, NULL), 1.0, 1e-15,
             "omega0 default sqrt(k/m) = 1");
  {
    const char *nm[2] = { "m", "k" };
    double v[2] = { 4.0, 9.0 };
    tap_close (iso_model_type_of (m)->omega0 (2, nm, v), 1.5, 1e-15,
               "omega0 = sqrt(9/4)");
  }
  iso_model_set (m, "c", -1.0);
  st = iso_model_build (m);
  tap_ok (st == ISO_EPARAM && strstr (iso_model_errmsg (m), "c") != NULL,
          "negative damping rejected naming c (%s)", iso_model_errmsg (m));
  iso_model_free (m);

  m = make ("duffing");
  iso_model_set (m, "zeta", -0.01);
  tap_ok (iso_model_build (m) == ISO_EPARAM
              && strstr (iso_model_errmsg (m), "zeta") != NULL,
          "negative zeta rejected");
  iso_model_free (m);
  m = make ("duffing");
  iso_model_set (m, "m", -1.0);
  tap_ok (iso_model_build (m) == ISO_EPARAM
              && strstr (iso_model_errmsg (m), "mass") != NULL,
          "negative mass rejected");
  iso_model_free (m);

  /* ---- presets expand in order, later --set wins ---- */
  m = make ("duffing");
  tap_ok (iso_model_preset (m, "spec9-z005") == CONT_OK, "preset spec9-z005");
  iso_model_set (m, "F", 0.2);
  iso_model_build (m);
  tap_close (iso_model_p (m)[1], 0.05, 1e-15, "preset sets zeta = 0.05");
  tap_close (iso_model_p (m)[3], 0.2, 1e-15, "--set after preset wins");
  iso_model_free (m);

  /* ---- linear and duffing-base: physical parameters ---- */
  m = make ("linear");
  iso_model_set (m, "m", 2.0);
  iso_model_set (m, "k", 800.0);
  iso_model_set (m, "c", 8.0); /* xi = 8 / (2 * 40) = 0.1 */
  iso_model_set (m, "a", 0.02);
  iso_model_set (m, "Z", 0.001); /* Zhat = 0.05 */
  tap_ok (iso_model_build (m) == CONT_OK, "linear from physical parameters");
  tap_close (iso_model_p (m)[1], 0.1, 1e-15, "linear xi from c");
  tap_close (iso_model_p (m)[2], 0.05, 1e-15, "linear Zhat = Z / a");
  iso_model_set (m, "Zhat", 0.0);
  tap_ok (iso_model_build (m) == ISO_EPARAM, "Zhat = 0 rejected");
  iso_model_free (m);
  m = make ("duffing-base");
  iso_model_set (m, "k", 100.0);
  iso_model_set (m, "a", 0.1);
  iso_model_set (m, "k3", 5000.0); /* beta = 5000 * 0.01 / 100 = 0.5 */
  tap_ok (iso_model_build (m) == CONT_OK, "duffing-base build");
  tap_close (iso_model_p (m)[2], 0.5, 1e-15, "duffing-base beta = k3 a^2 / k");
  iso_model_free (m);

  /* ---- output helpers against hand values ---- */
  {
    int s2;
    hb_plan *hp = hb_plan_alloc (1, 3, 0, HB_ODD, &s2);
    double X[6] = { 0 };
    iso_output o;
    size_t ia = hb_plan_index (hp, 1, HB_COS, 0), ib = hb_plan_index (hp, 1, HB_SIN, 0);
    tap_ok (hp != NULL, "plan for output checks");
    X[ia] = 0.3;
    X[ib] = -0.4;
    tap_ok (iso_output_force_excited (hp, X, &o) == CONT_OK, "force-excited output");
    tap_close (o.A1, 0.5, 1e-15, "A1 = |x1| = 0.5");
    tap_close (o.phase_deg, atan2 (0.4, 0.3) * 180 / M_PI, 1e-12,
               "phase = atan2(-b1, a1)");
    tap_close (o.xmax, 0.5, 1e-6, "xmax of a pure harmonic = amplitude");
    X[ia] = 0.03;
    X[ib] = 0.02;
    tap_ok (iso_output_base_excited (hp, X, 0.1, &o) == CONT_OK, "base-excited output");
    tap_close (o.A1, hypot (0.03, 0.12) / 0.1, 1e-14, "T_a = |a1, b1 + Z| / Z");
    tap_close (o.phase_deg, atan2 (0.03, 0.12) * 180 / M_PI, 1e-12,
               "phase_a = atan2(a1, b1 + Z)");
    tap_close (o.Tr, hypot (0.03, 0.02) / 0.1, 1e-14, "T_r = |U1| / Z");
    tap_close (o.xmax, hypot (0.03, 0.12) / 0.1, 1e-6, "xmax = T_a for one harmonic");
    tap_ok (iso_output_base_excited (hp, X, 0.0, &o) == CONT_EINVAL,
            "Zhat = 0 rejected by the output helper");
    tap_ok (iso_output_force_excited (NULL, X, &o) == CONT_EINVAL,
            "NULL plan rejected");
    hb_plan_free (hp);
  }

  /* ---- FRF driver error paths ---- */
  {
    iso_frf_params par = iso_frf_params_default ();
    iso_frf_result *r = NULL;
    iso_frf *f;
    m = make ("duffing");
    st = 0;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f == NULL && st == CONT_EINVAL, "iso_frf_alloc on an unbuilt model");
    iso_model_build (m);
    par.nh = 0;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f == NULL && st == CONT_EINVAL, "H = 0 rejected");
    par = iso_frf_params_default ();
    par.omega_start = 2.0;
    par.omega_end = 1.0;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f == NULL && st == CONT_EINVAL, "W0 >= W1 rejected");
    par.omega_start = NAN;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f == NULL && st == CONT_EINVAL, "NaN W0 rejected");
    par = iso_frf_params_default ();
    par.stability = 7;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f == NULL && st == CONT_EINVAL, "unknown stability method rejected");
    tap_ok (iso_frf_alloc (NULL, NULL, &st) == NULL && st == CONT_EINVAL,
            "NULL model rejected");
    tap_ok (iso_frf_trace (NULL, NULL, NULL, NULL, NULL, &r) == CONT_EINVAL
                && r == NULL,
            "trace on NULL object");
    par = iso_frf_params_default ();
    par.nh = 3;
    f = iso_frf_alloc (m, &par, &st);
    tap_ok (f != NULL && st == CONT_OK, "alloc with H = 3");
    tap_ok (iso_frf_trace (f, NULL, NULL, NULL, NULL, NULL) == CONT_EINVAL,
            "trace without result pointer");
    tap_ok (iso_frf_solve (f, NULL, NULL) == CONT_EINVAL, "solve with NULLs");
    tap_ok (iso_frf_point (f, NULL, NULL, NULL, NULL) == CONT_EINVAL,
            "point with NULLs");
    tap_ok (iso_frf_n (f) == 4 && iso_frf_plan (f) != NULL
                && iso_frf_hb_model (f) != NULL,
            "H = 3 odd: 4 unknowns");
    iso_frf_free (f);
    iso_frf_free (NULL);
    iso_frf_result_free (NULL);
    tap_ok (1, "iso_frf_free (NULL) and iso_frf_result_free (NULL) are no-ops");
    iso_model_free (m);
  }
  /* ---- NULL-safe accessors ---- */
  tap_ok (iso_model_type_of (NULL) == NULL && iso_model_p (NULL) == NULL
              && iso_model_np (NULL) == 0 && iso_model_pnames (NULL) == NULL
              && iso_model_pindex (NULL, "x") == (size_t) -1
              && iso_model_options (NULL) == NULL
              && iso_model_system (NULL) == NULL && iso_model_nstate (NULL) == 0,
          "accessors are NULL-safe");
  tap_ok (iso_model_errmsg (NULL)[0] != '\0' && iso_model_warning (NULL)[0] == '\0',
          "errmsg/warning of NULL are strings");
  tap_ok (iso_model_set_str (NULL, "a=1") == CONT_EINVAL
              && iso_model_preset (NULL, "x") == CONT_EINVAL,
          "set_str/preset on NULL");
  tap_ok (iso_frf_errmsg (NULL)[0] != '\0' && iso_frf_plan (NULL) == NULL
              && iso_frf_n (NULL) == 0 && iso_frf_hb_model (NULL) == NULL,
          "iso_frf accessors are NULL-safe");
  {
    iso_output o;
    double X[4] = { 0 }, y[2] = { 0 }, pp[4] = { 1, 0.01, 1, 0.1 };
    int s2;
    hb_plan *hp = hb_plan_alloc (1, 1, 0, HB_ODD, &s2);
    m = make ("duffing");
    tap_ok (iso_model_output (m, hp, X, pp, &o) == CONT_EINVAL,
            "output before build -> CONT_EINVAL");
    tap_ok (iso_model_integrate (m, pp, hp, y, X) == CONT_EINVAL,
            "integrate before build -> CONT_EINVAL");
    iso_model_build (m);
    tap_ok (iso_model_output (m, NULL, X, pp, &o) == CONT_EINVAL,
            "output with NULL plan");
    tap_ok (iso_model_integrate (m, pp, hp, NULL, X) == CONT_EINVAL,
            "integrate with NULL state");
    tap_ok (iso_model_nstate (m) == 2, "nstate of a 1-DOF smooth model = 2");
    iso_model_free (m);
    hb_plan_free (hp);
  }
  {
    iso_frf_result *r = NULL;
    iso_frf_params par = iso_frf_params_default ();
    m = make ("duffing");
    par.nh = 0;
    tap_ok (iso_frf_run (m, &par, NULL, NULL, &r) == CONT_EINVAL && r == NULL,
            "iso_frf_run on an unbuilt model / bad options");
    iso_model_free (m);
  }

  /* ---- a failing model callback: the trace stops with a clear status and
   * keeps its points ---- */
  {
    int k;
    for (k = 0; k < 2; k++)
      {
        iso_frf_params par = iso_frf_params_default ();
        iso_frf_result *r = NULL;
        m = iso_model_alloc (&bad_type);
        iso_model_set (m, "recoverable", k == 0 ? 1.0 : 0.0);
        tap_ok (iso_model_build (m) == CONT_OK, "failing model builds");
        par.nh = 3;
        par.omega_start = 0.3;
        par.omega_end = 3.0;
        st = iso_frf_run (m, &par, NULL, NULL, &r);
        tap_ok (r != NULL && st < 0 && r->status == st && r->npoints > 2
                    && r->message[0] != '\0',
                "force returning %s: trace stops (%s), %zu points kept: %s",
                k == 0 ? "+1" : "-1", cont_strerror (st), r ? r->npoints : 0,
                r ? r->message : "");
        if (k == 1)
          tap_ok (st == CONT_EMODEL, "fatal callback -> CONT_EMODEL");
        else
          tap_ok (st != CONT_EMODEL && r->nfailed > 0,
                  "recoverable callback -> shrinking steps (%zu rejected), "
                  "then %s", r->nfailed, cont_strerror (st));
        if (r != NULL && r->npoints > 0)
          {
            size_t ip, inside = 1;
            for (ip = 0; ip < r->npoints; ip++)
              if (r->xmax[ip] > 0.31) /* samples <= 0.3; xmax is refined between them */
                inside = 0;
            tap_ok (inside, "kept points stay in the model's domain");
          }
        iso_frf_result_free (r);
        iso_model_free (m);
      }
  }
  return tap_done ();
}
