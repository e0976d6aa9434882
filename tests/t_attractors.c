/* tests/t_attractors.c -- the attractor scan: the QZS isolator delta 2,
 * gamma 1, xi 0.015, Zhat 0.045 has, besides its isolating T-periodic
 * response, a stable 1/3-subharmonic reached by a fifth or so of random
 * starts at Omega 1.0 and 1.5 with an Omega/3 amplitude of 9 - 15 Zhat;
 * the orbit must be period 3 by direct integration of the equations of
 * motion (sections every T differ, every 3 T agree) and its Omega/3
 * amplitude must agree with a time integration of the period-3 system;
 * the Duffing oscillator zeta 0.01, F 1.5 at Omega 0.8 has the two
 * mirror-image asymmetric orbits (mean +-0.18). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_attractors.h"
#include "iso_branch.h"
#include "td.h"
#include "tap.h"

static iso_model *
make (const char *name, const char *const sets[], size_t n)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (name));
  size_t i;
  for (i = 0; m && i < n; i++)
    iso_model_set_str (m, sets[i]);
  if (m)
    iso_model_build (m);
  return m;
}

/* The period-3 attractor a at Omega checked by direct integration. */
static void
check_period3 (const iso_model *m, const iso_attractor *a)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_subharm *sh = iso_subharm_alloc (m, 3, &par, NULL);
  const hb_plan *hp = iso_subharm_plan (sh);
  const hb_system *sys = iso_model_system (m);
  size_t n = iso_subharm_n (sh);
  double *p = malloc (iso_model_np (m) * sizeof *p), y[2], y1[2], y3[2];
  double dq[1], *X = malloc (n * sizeof *X), A = NAN, a1;
  td_params tp = td_params_default ();
  tap_ok (sh != NULL && a->ncoef == n, "Omega %g: the orbit on the "
          "Omega/3 plan", a->omega);
  if (sh == NULL || a->ncoef != n)
    return;
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[0] = a->omega;
  hb_eval (hp, a->X, 0.0, y, dq);
  y[1] = dq[0] * a->omega / 3.0;
  y[0] *= 1.0001;
  td_integrate (sys, p, a->omega, y, 300.0, &tp);
  memcpy (y1, y, sizeof y);
  td_integrate (sys, p, a->omega, y1, 1.0, &tp);
  memcpy (y3, y, sizeof y);
  td_integrate (sys, p, a->omega, y3, 3.0, &tp);
  tap_ok (hypot (y1[0] - y[0], y1[1] - y[1]) > 1e-2
              && hypot (y3[0] - y[0], y3[1] - y[1]) < 1e-7,
          "Omega %g: direct integration: sections every T differ (%.3g), "
          "every 3 T agree (%.3g)", a->omega, hypot (y1[0] - y[0], y1[1] - y[1]),
          hypot (y3[0] - y[0], y3[1] - y[1]));
  p[0] = a->omega / 3.0;
  if (iso_model_integrate (iso_subharm_model (sh), p, hp, y, X) == CONT_OK)
    iso_subharm_output (sh, X, a->omega, &a1, &A, NULL);
  tap_close (A, a->A_sub, 1e-3 * a->A_sub, "Omega %g: Omega/3 amplitude "
             "%.6g agrees with the time integration", a->omega, a->A_sub);
  free (p);
  free (X);
  iso_subharm_free (sh);
}

int
main (void)
{
  static const char *const qs[]
      = { "delta=2", "gamma=1", "xi=0.015", "Zhat=0.045" };
  static const char *const ds[] = { "zeta=0.01", "F=1.5" };
  static const double om[] = { 1.0, 1.5 };
  iso_model *m = make ("qzs", qs, 4);
  iso_attractor_opts o = iso_attractor_opts_default ();
  iso_attractor_set *s = NULL;
  size_t i, k;
  int st;

  o.starts = 100;
  for (i = 0; i < 2; i++)
    {
      const iso_attractor *a3 = NULL;
      double share = 0.0;
      st = iso_attractors_scan (m, om[i], &o, &s);
      tap_ok (st == CONT_OK && s != NULL, "qzs: scan at Omega %g (%s)", om[i],
              iso_strerror (st));
      for (k = 0; s && k < s->n; k++)
        {
          share += s->a[k].basin;
          if (s->a[k].period == 3 && (a3 == NULL || s->a[k].basin > a3->basin))
            a3 = &s->a[k];
        }
      tap_close (share, 1.0, 1e-12, "Omega %g: the basins add up to 1",
                 om[i]);
      tap_ok (a3 != NULL, "Omega %g: a period-3 attractor", om[i]);
      if (a3 == NULL)
        continue;
      printf ("# Omega %g: 1/3 subharmonic basin %.3f, A_sub %.4f Zhat, A1 "
              "%.4f, stable %d\n", om[i], a3->basin, a3->A_sub, a3->A1,
              a3->stable);
      tap_ok (a3->basin >= 0.14 && a3->basin <= 0.25,
              "Omega %g: basin %.3f in 0.14..0.25", om[i], a3->basin);
      tap_ok (a3->A_sub >= 9.0 && a3->A_sub <= 15.0,
              "Omega %g: Omega/3 amplitude %.3f Zhat in 9..15", om[i],
              a3->A_sub);
      tap_ok (a3->stable == 1 && a3->refined, "Omega %g: refined by Newton, "
              "stable by Hill over 3 T", om[i]);
      check_period3 (m, a3);
      iso_attractor_set_free (s);
      s = NULL;
    }
  iso_model_free (m);
  /* the mirror-image asymmetric orbits of the Duffing oscillator */
  m = make ("duffing", ds, 2);
  o.starts = 20;
  st = iso_attractors_scan (m, 0.8, &o, &s);
  {
    int plus = 0, minus = 0;
    for (k = 0; s && k < s->n; k++)
      if (s->a[k].period == 1 && fabs (fabs (s->a[k].mean) - 0.18) < 0.01)
        {
          plus += s->a[k].mean > 0;
          minus += s->a[k].mean < 0;
        }
    tap_ok (st == CONT_OK && plus == 1 && minus == 1,
            "duffing Omega 0.8: two asymmetric orbits, mean +-0.18");
  }
  iso_attractor_set_free (s);
  /* wrong input */
  st = iso_attractors_scan (m, -1.0, &o, &s);
  tap_ok (st == CONT_EINVAL && s == NULL, "Omega < 0: CONT_EINVAL");
  iso_model_free (m);
  m = make ("rubber", NULL, 0);
  st = iso_attractors_scan (m, 1.0, &o, &s);
  tap_ok (st == CONT_ENOTSUP, "rubber (frequency-domain law): CONT_ENOTSUP");
  iso_model_free (m);
  return tap_done ();
}
