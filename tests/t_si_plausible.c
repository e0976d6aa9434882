/* tests/t_si_plausible.c -- the plausibility warnings of SI input
 * (doc/models.md, "Plausibility warnings for SI input") of qzs,
 * friction1 and friction2: the static equilibrium kv x0 = m g with
 * x0 = sqrt(L0^2 - a^2), computed here independently, and the w_hat it
 * implies offered as the setting to use (which then silences it); Zhat =
 * Z/a >= 1 named with Z and a; dimensionless settings and the values of
 * the thesis's presets stay silent.  TAP. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tap.h"
#include "iso.h"

/* The warning of model NAME with the settings (NULL-terminated). */
static const char *
warn_of (iso_model **m, const char *name, const char *const set[])
{
  size_t i;
  iso_model_free (*m);
  *m = iso_model_alloc (iso_model_lookup (name));
  for (i = 0; set[i] != NULL; i++)
    if (iso_model_set_str (*m, set[i]) != CONT_OK)
      return NULL;
  if (iso_model_build (*m) != CONT_OK)
    return NULL;
  return iso_model_warning (*m);
}

int
main (void)
{
  iso_model *m = NULL;
  const char *w, *at;
  char want[64], set_w[64];
  double x0, ratio;

  {
    const char *const s[] = { "m=2", "kv=2000", "kh=1000", NULL };
    x0 = sqrt (0.16 * 0.16 - 0.08 * 0.08);
    ratio = 2 * 9.80665 / (2000 * x0);
    w = warn_of (&m, "qzs", s);
    snprintf (want, sizeof want, "w_hat=%.4g", ratio);
    tap_ok (w != NULL && strstr (w, "static equilibrium") != NULL
            && strstr (w, want) != NULL && strstr (w, "277.1 N") != NULL
            && strstr (w, "19.61 N") != NULL,
            "qzs m 2 kg, kv 2000 N/m: kv x0 = 277 N for m g = 19.6 N, "
            "offers %s: %s", want, w ? w : "(build failed)");
    at = w ? strstr (w, "w_hat=") : NULL;
    tap_ok (at != NULL && fabs (atof (at + 6) / ratio - 1) < 1e-3,
            "the offered w_hat is m g / (kv x0) = %.6g", ratio);
  }
  {
    const char *const s[] = { "m=2", "kv=2000", "kh=1000", set_w, NULL };
    snprintf (set_w, sizeof set_w, "w_hat=%.6g", ratio);
    w = warn_of (&m, "qzs", s);
    tap_ok (w != NULL && strstr (w, "static equilibrium") == NULL,
            "with %s set the static warning is gone (%s)", set_w,
            w ? w : "(build failed)");
  }
  {
    /* a consistent design: kv x0 = m g */
    char kv[64], kh[64];
    const char *const s[] = { "m=2", kv, kh, "L0=0.16", "a=0.08", NULL };
    snprintf (kv, sizeof kv, "kv=%.17g", 2 * 9.80665 / x0);
    snprintf (kh, sizeof kh, "kh=%.17g", 9.80665 / x0); /* gamma = 1 */
    w = warn_of (&m, "qzs", s);
    tap_ok (w != NULL && strstr (w, "static equilibrium") == NULL,
            "qzs with kv = m g / x0: no static warning (%s)", w ? w : "?");
  }
  {
    const char *const s[] = { "delta=2", "gamma=1", "Zhat=0.03", NULL };
    w = warn_of (&m, "qzs", s);
    tap_ok (w != NULL && w[0] == '\0',
            "dimensionless qzs settings: no warning (%s)", w ? w : "?");
  }
  {
    const char *const s[] = { "Z=0.5", NULL };
    w = warn_of (&m, "qzs", s);
    tap_ok (w != NULL && strstr (w, "Zhat = Z/a = 6.25 >= 1") != NULL
            && strstr (w, "Z = 0.5 m") != NULL
            && strstr (w, "a = 0.08 m") != NULL,
            "qzs Z = 0.5 (metres meant as mm): Zhat 6.25 named: %s",
            w ? w : "?");
  }
  {
    const char *const s[] = { "Zhat=1.5", NULL };
    w = warn_of (&m, "friction2", s);
    tap_ok (w != NULL && strstr (w, "Zhat = Z/a = 1.5 >= 1") != NULL,
            "friction2 Zhat 1.5: geometry warning (%s)", w ? w : "?");
  }
  {
    const char *const s[] = { "m=2", "kv=18000", "kf=2000", "L0=0.15",
                              "a=0.08", NULL };
    char load[64];
    x0 = sqrt (0.15 * 0.15 - 0.08 * 0.08);
    snprintf (load, sizeof load, "kv x0 = %.4g N", 18000 * x0);
    w = warn_of (&m, "friction2", s);
    tap_ok (w != NULL && strstr (w, load) != NULL
            && strstr (w, "m g = 19.61 N") != NULL,
            "friction2 SI: %s against m g (%s)", load, w ? w : "?");
  }
  {
    const char *const s[] = { "m=1.5", "kv=20000", "kh=20000", "L0=0.16",
                              "a=0.08", "Fs=5", NULL };
    w = warn_of (&m, "friction1", s);
    tap_ok (w != NULL && strstr (w, "cannot carry the dead weight") != NULL
            && strstr (w, "; friction1: static equilibrium") != NULL,
            "friction1: the slider warning and the static one, joined (%s)",
            w ? w : "?");
  }
  {
    /* the thesis's presets are exempt (doc/models.md); a changed mass
     * is not */
    const char *const s[] = { "m=1", "kv=20000", "kh=10000", "L0=0.16",
                              "a=0.08", NULL };
    const char *const s2[] = { "m=1.2", "kv=20000", "kh=10000", "L0=0.16",
                               "a=0.08", NULL };
    w = warn_of (&m, "qzs", s);
    tap_ok (w != NULL && w[0] == '\0',
            "qzs with the values of preset table3-1: no warning (%s)",
            w ? w : "?");
    w = warn_of (&m, "qzs", s2);
    tap_ok (w != NULL && strstr (w, "static equilibrium") != NULL,
            "the same with m = 1.2 kg: the static warning");
  }
  iso_model_free (m);
  return tap_done ();
}
