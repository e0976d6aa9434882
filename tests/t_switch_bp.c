/* tests/t_switch_bp.c -- branch switching at a symmetry-breaking
 * pitchfork: the Duffing oscillator zeta 0.01, F 1.5 on the odd harmonic
 * set (H 9) loses stability to an even-harmonic direction; the other
 * branch through that point holds asymmetric T-periodic orbits (a mean
 * and a second harmonic) which must agree with direct time integration
 * from the orbit and from its mirror image (mean of the other sign), and
 * the system file examples/systems/duffing.json (the same equation,
 * another code path) must give the same branch. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_branch.h"
#include "iso_frf.h"
#include "iso_io.h"
#include "nsys.h"
#include "td.h"
#include "tap.h"

#ifndef SYSTEM_EXAMPLES
#define SYSTEM_EXAMPLES "examples/systems"
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NH 9

typedef struct
{
  iso_branch *b;
  double lo, hi, mean_max;
} bp_run;

/* Primary trace on the odd set, the pitchfork in 0.7..0.9 and the
 * branch from it. */
static int
run (iso_model *m, const char *what, int flags, bp_run *out)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  iso_subharm *sh;
  size_t i, ib = (size_t) -1;
  int st;
  memset (out, 0, sizeof *out);
  par.nh = NH;
  par.omega_start = 0.5;
  par.omega_end = 1.2;
  par.store_coeffs = 1;
  par.cont.ds_max = 0.03;
  par.flags = flags;
  f = iso_frf_alloc (m, &par, &st);
  if (f == NULL)
    return st;
  st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  tap_ok (r != NULL && hb_plan_flags (iso_frf_plan (f))
                           == (unsigned) (flags < 0 ? HB_ODD : flags),
          "%s: primary trace on the %s set (%s)", what,
          flags == HB_ALL ? "full" : "odd", iso_strerror (st));
  for (i = 0; r && i < r->nbif; i++)
    if (r->bif[i].omega > 0.7 && r->bif[i].omega < 0.9
        && ib == (size_t) -1)
      ib = i;
  tap_ok (ib != (size_t) -1, "%s: a stability change in 0.7..0.9 (%s at "
          "%.6f)", what, ib != (size_t) -1
          ? cont_event_name ((cont_event) r->bif[ib].type) : "-",
          ib != (size_t) -1 ? r->bif[ib].omega : NAN);
  sh = iso_subharm_alloc (m, 1, &par, &st);
  if (ib != (size_t) -1 && sh != NULL)
    st = iso_branch_from_bp (sh, r, iso_frf_plan (f), ib, &out->b);
  tap_ok (out->b != NULL && out->b->npoints > 10
              && out->b->kind == ISO_BRANCH_BP,
          "%s: the other branch traced (%zu points, %s)", what,
          out->b ? out->b->npoints : 0, iso_strerror (st));
  out->lo = HUGE_VAL;
  out->hi = -HUGE_VAL;
  for (i = 0; out->b && i < out->b->npoints; i++)
    {
      out->lo = fmin (out->lo, out->b->omega[i]);
      out->hi = fmax (out->hi, out->b->omega[i]);
      out->mean_max = fmax (out->mean_max, fabs (out->b->mean[i]));
    }
  iso_subharm_free (sh);
  iso_frf_result_free (r);
  iso_frf_free (f);
  return st;
}

/* Time integration from the orbit's state at theta = 0 (times sign:
 * -1 is the mirror image, the orbit shifted by half a period), its mean
 * and second-harmonic amplitude. */
static void
integrate (const iso_model *m, const iso_branch *b, size_t k, double sign,
           double *mean, double *a2)
{
  const hb_system *sys = iso_model_system (m);
  hb_plan *hp = hb_plan_alloc (1, NH, 0, HB_ALL, NULL);
  double *p = malloc (iso_model_np (m) * sizeof *p), y[2], dq[1];
  double *X = malloc (hb_plan_size (hp) * sizeof *X);
  td_params tp = td_params_default ();
  const double *Xb = b->X + k * b->ncoef;
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[0] = b->omega[k];
  hb_eval (hp, Xb, 0.0, y, dq);
  y[1] = dq[0] * b->omega[k];
  if (sign < 0)
    {
      /* the mirror image at theta = 0: -q(theta + pi) */
      hb_eval (hp, Xb, M_PI, y, dq);
      y[0] = -y[0];
      y[1] = -dq[0] * b->omega[k];
    }
  y[0] *= 1.001;
  *mean = *a2 = NAN;
  if (td_steady (sys, p, b->omega[k], y, hp, &tp, X, NULL) == CONT_OK)
    {
      *mean = X[hb_plan_index (hp, 0, HB_MEAN, 0)];
      *a2 = hypot (X[hb_plan_index (hp, 2, HB_COS, 0)],
                   X[hb_plan_index (hp, 2, HB_SIN, 0)]);
    }
  hb_plan_free (hp);
  free (p);
  free (X);
}

int
main (void)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_model *ms = NULL;
  iso_model_type *T = NULL;
  nsys *S = NULL;
  bp_run a, s;
  size_t k, best = (size_t) -1;
  char err[256];

  iso_model_set_str (m, "zeta=0.01");
  iso_model_set_str (m, "F=1.5");
  tap_ok (iso_model_build (m) == CONT_OK, "duffing zeta 0.01 F 1.5 built");
  run (m, "duffing", -1, &a);
  if (a.b == NULL)
    return tap_done ();
  printf ("# branch Omega %.6f..%.6f, largest |mean| %.4f\n", a.lo, a.hi,
          a.mean_max);
  tap_ok (a.mean_max > 0.1, "asymmetric orbits: largest |mean| %.4f > 0.1",
          a.mean_max);
  /* the stable asymmetric point nearest to Omega 0.8 */
  for (k = 0; k < a.b->npoints; k++)
    if (a.b->stable[k] == 1 && fabs (a.b->mean[k]) > 0.05
        && (best == (size_t) -1
            || fabs (a.b->omega[k] - 0.8) < fabs (a.b->omega[best] - 0.8)))
      best = k;
  tap_ok (best != (size_t) -1, "a stable asymmetric point");
  if (best != (size_t) -1)
    {
      const double *X = a.b->X + best * a.b->ncoef;
      hb_plan *hp = hb_plan_alloc (1, NH, 0, HB_ALL, NULL);
      double mh = X[hb_plan_index (hp, 0, HB_MEAN, 0)];
      double a2h = hypot (X[hb_plan_index (hp, 2, HB_COS, 0)],
                          X[hb_plan_index (hp, 2, HB_SIN, 0)]);
      double mt, a2t, mm, a2m;
      integrate (m, a.b, best, 1.0, &mt, &a2t);
      integrate (m, a.b, best, -1.0, &mm, &a2m);
      printf ("# Omega %.6f: HB mean %.6f a2 %.6f; time %.6f %.6f; mirror "
              "%.6f %.6f\n", a.b->omega[best], mh, a2h, mt, a2t, mm, a2m);
      tap_close (mt, mh, 2e-3 * fabs (mh), "mean agrees with time "
                 "integration at Omega = %.4f", a.b->omega[best]);
      tap_close (a2t, a2h, 2e-3 * a2h, "second harmonic agrees with time "
                 "integration");
      tap_close (mm, -mh, 2e-3 * fabs (mh), "the mirror image: mean of the "
                 "other sign");
      tap_close (a2m, a2h, 2e-3 * a2h, "the mirror image: same second "
                 "harmonic");
      hb_plan_free (hp);
    }
  /* the same system as a system file */
  if (nsys_read_file (SYSTEM_EXAMPLES "/duffing.json", &S, err, sizeof err)
          == CONT_OK
      && (T = nsys_model_type (S, err, sizeof err)) != NULL
      && (ms = iso_model_alloc (T)) != NULL)
    {
      iso_model_set_str (ms, "F=1.5");
      iso_model_build (ms);
    }
  tap_ok (ms != NULL && iso_model_system (ms) != NULL,
          "system file duffing.json with F = 1.5 (%s)", ms ? "" : err);
  if (ms != NULL && iso_model_system (ms) != NULL)
    {
      run (ms, "duffing.json", -1, &s);
      tap_close (s.lo, a.lo, 1e-4, "system file: the branch starts at the "
                 "same Omega");
      tap_close (s.hi, a.hi, 1e-4, "system file: the branch ends at the "
                 "same Omega");
      tap_close (s.mean_max, a.mean_max, 1e-4 * a.mean_max,
                 "system file: the same largest |mean|");
      iso_branch_free (s.b);
    }
  /* on all harmonics: the direction from the augmented Jacobian */
  run (m, "duffing, all harmonics", HB_ALL, &s);
  tap_close (s.lo, a.lo, 1e-4, "all harmonics (augmented Jacobian): the "
             "branch starts at the same Omega");
  tap_close (s.hi, a.hi, 1e-4, "all harmonics: the branch ends at the same "
             "Omega");
  tap_close (s.mean_max, a.mean_max, 1e-4 * a.mean_max,
             "all harmonics: the same largest |mean|");
  iso_branch_free (s.b);
  iso_branch_free (a.b);
  iso_model_free (ms);
  nsys_model_type_free (T);
  nsys_free (S);
  iso_model_free (m);
  return tap_done ();
}
