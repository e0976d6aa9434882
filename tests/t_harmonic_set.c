/* tests/t_harmonic_set.c -- the harmonic set a model needs, chosen for the
 * user (doc/methods.md, "The harmonic set a model needs"), and the start
 * at the static equilibrium (iso_static_guess).
 *
 * References, all independent of the harmonic balance:
 *   - the static deflection by bisection of the force law;
 *   - time integration (iso_model_integrate: td_steady) at a few Omega;
 *   - the symmetry u -> -u of the QZS spring: w_hat = 1 - d and
 *     w_hat = 1 + d give the same T_a and opposite means.
 * Models: qzs with a load deviation (w_hat = 1.1, 0.9, 1.0001), qzs and
 * duffing without (unchanged: odd set), and a system file with an
 * even-power spring and a constant load. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "iso_io.h"
#include "iso_map.h"
#include "nsys.h"
#include "fixtures.h"
#include "tap.h"

/* Root of u + gamma (1 - delta / sqrt(u^2 + 1)) u + (w - 1) sqrt(delta^2 - 1)
 * (QZS static equilibrium) by bisection. */
static double
qzs_static (double delta, double gamma, double w)
{
  double pw = (w - 1) * sqrt (delta * delta - 1), lo = -5, hi = 5;
  int i;
  for (i = 0; i < 200; i++)
    {
      double u = 0.5 * (lo + hi);
      double f = u + gamma * (1 - delta / sqrt (u * u + 1)) * u + pw;
      if (f > 0)
        hi = u;
      else
        lo = u;
    }
  return 0.5 * (lo + hi);
}

/* The trace of m over [w0, w1] with the default options (flags -1),
 * coefficients kept; *f receives the tracer (caller frees). */
static iso_frf_result *
trace (const iso_model *m, double w0, double w1, int flags, iso_frf **f,
       int *st)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  par.omega_start = w0;
  par.omega_end = w1;
  par.flags = flags;
  par.store_coeffs = 1;
  *f = iso_frf_alloc (m, &par, st);
  if (*f == NULL)
    return NULL;
  *st = iso_frf_trace (*f, NULL, NULL, NULL, NULL, &r);
  return r;
}

/* Largest relative difference of A1 between HB and time integration at
 * the Omegas w[0..nw-1] on the stable branch of r: HB solved at Omega
 * from the nearest stable point, time integration from that orbit
 * perturbed by 5 % (so it must be attracted back, not just copied). */
static double
hb_vs_time (const iso_model *m, iso_frf *f, const iso_frf_result *r,
            const double w[], size_t nw)
{
  size_t n = iso_frf_n (f), ny = iso_model_nstate (m), i, k;
  const hb_plan *hp = iso_frf_plan (f);
  double *X = malloc (n * sizeof *X), *Xt = malloc (n * sizeof *Xt);
  double *y = calloc (ny, sizeof *y), *p = malloc (iso_model_np (m)
                                                   * sizeof *p);
  double worst = 0.0;
  for (i = 0; i < nw; i++)
    {
      size_t best = 0;
      double d = HUGE_VAL, q[8], dq[8];
      iso_output oh, ot;
      for (k = 0; k < r->npoints; k++)
        if (r->stable[k] == 1 && fabs (r->omega[k] - w[i]) < d)
          {
            d = fabs (r->omega[k] - w[i]);
            best = k;
          }
      memcpy (X, r->X + best * n, n * sizeof *X);
      memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
      p[0] = w[i];
      if (iso_frf_solve (f, p, X) != CONT_OK
          || iso_model_output (m, hp, X, p, &oh) != CONT_OK
          || hb_eval (hp, X, 0.0, q, dq) != CONT_OK)
        {
          worst = HUGE_VAL;
          continue;
        }
      for (k = 0; k < ny / 2 && k < 8; k++)
        {
          y[k] = 1.05 * q[k];
          y[ny / 2 + k] = 1.05 * dq[k] * w[i];
        }
      if (iso_model_integrate (m, p, hp, y, Xt) != CONT_OK
          || iso_model_output (m, hp, Xt, p, &ot) != CONT_OK)
        {
          worst = HUGE_VAL;
          continue;
        }
      worst = fmax (worst, fabs (oh.A1 - ot.A1) / ot.A1);
    }
  free (X);
  free (Xt);
  free (y);
  free (p);
  return worst;
}

static void
check_qzs_load_deviation (void)
{
  const char *s11[] = { "w_hat=1.1" }, *s09[] = { "w_hat=0.9" };
  const char *s1[] = { "w_hat=1" };
  const double wv[] = { 0.3, 0.6, 0.9, 1.5 };
  int st;
  iso_model *m11 = fx_model ("qzs", NULL, s11, 1, &st);
  iso_model *m09 = fx_model ("qzs", NULL, s09, 1, &st);
  iso_model *m1 = fx_model ("qzs", NULL, s1, 1, &st);
  iso_frf *f11 = NULL, *f09 = NULL, *f1 = NULL;
  iso_frf_result *r11, *r09, *r1;
  double u0 = qzs_static (2, 1, 1.1), err;

  tap_ok (iso_model_flags (m11) == HB_ALL
              && strstr (iso_model_flags_reason (m11), "w_hat = 1.1")
              && iso_model_warning (m11)[0] == '\0',
          "qzs w_hat = 1.1 needs all harmonics (\"%s\"), no warning",
          iso_model_flags_reason (m11));
  tap_ok (iso_model_flags (m1) == HB_ODD
              && iso_model_flags_reason (m1)[0] == '\0',
          "qzs w_hat = 1: the odd set, no reason");

  /* isocont frf qzs --set w_hat=1.1 (default range 0.05..5, flags -1) */
  r11 = trace (m11, 0.05, 5.0, -1, &f11, &st);
  tap_ok (r11 && st == CONT_OK && hb_plan_flags (iso_frf_plan (f11)) == HB_ALL
              && r11->npoints > 10,
          "w_hat = 1.1 traces the range on all harmonics (%d, %zu points)",
          st, r11 ? r11->npoints : 0);
  if (r11 == NULL || r11->npoints == 0)
    return;
  tap_close (r11->X[0], u0, 2e-3,
             "start at Omega = 0.05: mean %.6f = static deflection %.6f",
             r11->X[0], u0);
  err = hb_vs_time (m11, f11, r11, wv, 4);
  tap_ok (err < 1e-6, "w_hat = 1.1: T_a of HB = time integration at "
          "Omega 0.3, 0.6, 0.9, 1.5 (max rel. diff %.2g)", err);
  tap_ok (r11->has_peak && r11->peak.A1 > 15 && r11->peak.omega < 0.75,
          "w_hat = 1.1: the asymmetric spring softens, peak T_a = %.6f at "
          "Omega = %.6f", r11->has_peak ? r11->peak.A1 : NAN,
          r11->has_peak ? r11->peak.omega : NAN);

  /* w_hat = 0.9: mirror image, the same transmissibility */
  r09 = trace (m09, 0.05, 5.0, -1, &f09, &st);
  tap_ok (r09 && st == CONT_OK && r09->has_peak
              && fabs (r09->peak.A1 - r11->peak.A1) < 1e-7 * r11->peak.A1
              && fabs (r09->X[0] + r11->X[0]) < 1e-9,
          "w_hat = 0.9 mirrors 1.1: peak %.9f vs %.9f, means %.6f, %.6f",
          r09 && r09->has_peak ? r09->peak.A1 : NAN, r11->peak.A1,
          r09 && r09->npoints ? r09->X[0] : NAN, r11->X[0]);

  /* the user's explicit odd set wins: the excitation refuses it */
  iso_frf_result_free (r09);
  iso_frf_free (f09);
  r09 = trace (m11, 0.05, 5.0, HB_ODD, &f09, &st);
  tap_ok (st != CONT_OK && r09 && r09->npoints == 0,
          "an explicit odd set with w_hat = 1.1 is kept and fails (%s)",
          r09 ? r09->message : "");

  /* no load deviation: the odd set as before; all harmonics (zero
   * stiffness at rest, no load: the static guess steps off X = 0) give
   * the same orbit, with zero even harmonics */
  r1 = trace (m1, 0.05, 5.0, -1, &f1, &st);
  tap_ok (r1 && st == CONT_OK && hb_plan_flags (iso_frf_plan (f1)) == HB_ODD,
          "w_hat = 1 traces on the odd set (%d)", st);
  {
    iso_frf *fa = NULL;
    iso_frf_result *ra = trace (m1, 0.05, 5.0, HB_ALL, &fa, &st);
    tap_ok (ra && st == CONT_OK && r1 && ra->has_peak && r1->has_peak
                && fabs (ra->peak.A1 - r1->peak.A1) < 1e-9 * r1->peak.A1
                && fabs (ra->X[0]) < 1e-12,
            "w_hat = 1 on all harmonics starts and equals the odd set: "
            "T_a %.10f vs %.10f, mean %.2g", ra && ra->has_peak
            ? ra->peak.A1 : NAN, r1 && r1->has_peak ? r1->peak.A1 : NAN,
            ra && ra->npoints ? ra->X[0] : NAN);
    iso_frf_result_free (ra);
    iso_frf_free (fa);
  }
  iso_frf_result_free (r11);
  iso_frf_result_free (r09);
  iso_frf_result_free (r1);
  iso_frf_free (f11);
  iso_frf_free (f09);
  iso_frf_free (f1);
  iso_model_free (m11);
  iso_model_free (m09);
  iso_model_free (m1);
}

/* w_hat = 1.0001: the exact QZS spring has zero stiffness at rest, so
 * Newton from X = 0 cannot start; the static guess can. */
static void
check_static_guess (void)
{
  const char *s[] = { "w_hat=1.0001" }, *s1[] = { "w_hat=1" };
  int st;
  iso_model *m = fx_model ("qzs", NULL, s, 1, &st);
  iso_model *m1 = fx_model ("qzs", NULL, s1, 1, &st);
  hb_model *hm = hb_model_alloc (iso_model_system (m), 7, 64, HB_ALL, &st);
  hb_model *hm1 = hb_model_alloc (iso_model_system (m1), 7, 64, HB_ALL, &st);
  size_t n = hb_plan_size (hb_model_plan (hm)), k, nz = 0;
  double *X = calloc (n, sizeof *X), p[7], u0 = qzs_static (2, 1, 1.0001);
  iso_frf *f = NULL;
  iso_frf_result *r;
  memcpy (p, iso_model_p (m), sizeof p);
  p[0] = 0.05;
  st = iso_static_guess (hm, p, X);
  for (k = 1; k < n; k++)
    nz += X[k] != 0.0;
  tap_ok (st == CONT_OK && fabs (X[0] - u0) < 1e-10 && nz == 0,
          "iso_static_guess: mean %.12f = static deflection %.12f "
          "(zero stiffness at rest), other coefficients kept", X[0], u0);
  memset (X, 0, n * sizeof *X);
  memcpy (p, iso_model_p (m1), sizeof p);
  p[0] = 0.05;
  st = iso_static_guess (hm1, p, X);
  for (k = 1, nz = 0; k < n; k++)
    nz += X[k] != 0.0;
  tap_ok (st == CONT_OK && fabs (X[0]) < 1e-15 && nz > 0,
          "iso_static_guess, no load, zero stiffness at rest: the mean "
          "stays 0 (%.2g), the harmonics step off X = 0 (%zu nonzero)", X[0], nz);
  {
    const char *sd[] = { "F=0.1" };
    iso_model *md = fx_model ("duffing", NULL, sd, 1, &st);
    hb_model *hd = hb_model_alloc (iso_model_system (md), 7, 32, HB_ALL, &st);
    size_t nd = hb_plan_size (hb_model_plan (hd));
    double *Xd = calloc (nd, sizeof *Xd), pd[4];
    memcpy (pd, iso_model_p (md), sizeof pd);
    pd[0] = 0.5;
    st = iso_static_guess (hd, pd, Xd);
    for (k = 0, nz = 0; k < nd; k++)
      nz += Xd[k] != 0.0;
    tap_ok (st == CONT_OK && nz == 0,
            "iso_static_guess on duffing (no load, stiffness at rest) "
            "leaves X = 0");
    free (Xd);
    hb_model_free (hd);
    iso_model_free (md);
  }
  r = trace (m, 0.05, 1.0, -1, &f, &st);
  tap_ok (r && r->npoints > 10 && fabs (r->X[0] - u0) < 1e-2,
          "w_hat = 1.0001 starts (Newton from X = 0 does not): %zu points, "
          "start mean %.5f, static %.5f", r ? r->npoints : 0,
          r && r->npoints ? r->X[0] : NAN, u0);
  iso_frf_result_free (r);
  iso_frf_free (f);
  hb_model_free (hm);
  hb_model_free (hm1);
  free (X);
  iso_model_free (m);
  iso_model_free (m1);
}

static const char quad_json[] =
  "{\"dofs\": [\"x\"], \"parameters\": {\"alpha\": 0.5, \"beta\": 1.0, "
  "\"F\": 0.1, \"P\": 0.2}, \"M\": 1, \"C\": 0.04, \"K\": 1, "
  "\"elements\": [{\"type\": \"polynomial_spring\", \"name\": \"quad\", "
  "\"between\": [\"ground\", \"x\"], \"coefficients\": {\"0\": \"P\", "
  "\"2\": \"alpha\", \"3\": \"beta\"}}], \"forcing\": [{\"dof\": \"x\", "
  "\"amplitude\": \"F\", \"form\": \"cos\"}], \"output\": \"x\", "
  "\"range\": [0.3, 2.0]}";

/* x + 0.5 x^2 + x^3 + 0.2 = 0 by bisection. */
static double
quad_static (void)
{
  double lo = -2, hi = 2;
  int i;
  for (i = 0; i < 200; i++)
    {
      double x = 0.5 * (lo + hi), f = x + 0.5 * x * x + x * x * x + 0.2;
      if (f > 0)
        hi = x;
      else
        lo = x;
    }
  return 0.5 * (lo + hi);
}

static void
check_system_even_power (void)
{
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *m = NULL, *m0 = NULL;
  iso_frf *f = NULL;
  iso_frf_result *r = NULL;
  const double wv[] = { 0.4, 0.8, 1.0, 1.5 };
  char err[256];
  int st = nsys_read_string (quad_json, "quad", &S, err, sizeof err);
  double x0 = quad_static (), e;
  if (st == CONT_OK)
    T = nsys_model_type (S, err, sizeof err);
  if (T)
    {
      m = iso_model_alloc (T);
      m0 = iso_model_alloc (T);
    }
  if (m == NULL || m0 == NULL || iso_model_build (m) != CONT_OK
      || iso_model_set (m0, "alpha", 0.0) != CONT_OK
      || iso_model_set (m0, "P", 0.0) != CONT_OK
      || iso_model_build (m0) != CONT_OK)
    {
      tap_ok (0, "system with an even-power spring builds (%s)", err);
      goto out;
    }
  tap_ok (iso_model_flags (m) == HB_ALL
              && strstr (iso_model_flags_reason (m), "'quad'")
              && strstr (iso_model_flags_reason (m), "even power"),
          "system: even-power term needs all harmonics (\"%s\")",
          iso_model_flags_reason (m));
  tap_ok (iso_model_flags_reason (m0)[0] == '\0',
          "system: with those coefficients 0 nothing asks for all harmonics");
  r = trace (m, 0.3, 2.0, -1, &f, &st);
  tap_ok (r && st == CONT_OK && r->npoints > 10
              && fabs (r->X[0] - x0) < 0.02,
          "system: traced from the static equilibrium, start mean %.5f "
          "(static %.5f)", r && r->npoints ? r->X[0] : NAN, x0);
  if (r == NULL || r->npoints == 0)
    goto out;
  e = hb_vs_time (m, f, r, wv, 4);
  tap_ok (e < 1e-6, "system: A1 of HB = time integration at Omega 0.4, 0.8, "
          "1, 1.5 (max rel. diff %.2g)", e);
out:
  iso_frf_result_free (r);
  iso_frf_free (f);
  iso_model_free (m);
  iso_model_free (m0);
  nsys_model_type_free (T);
  nsys_free (S);
}

/* A sweep in w_hat through 1 (one reused model): every cell on all
 * harmonics, the cells equal to single traces. */
static void
check_sweep (void)
{
  const char *names[] = { "w_hat" };
  const double vals[] = { 1.0, 1.1 };
  const size_t nv[] = { 2 };
  const double *const v[] = { vals };
  iso_sweep_spec sp;
  iso_frf_params par = iso_frf_params_default ();
  iso_sweep_result *r = NULL;
  char err[256];
  int st;
  memset (&sp, 0, sizeof sp);
  sp.model = "qzs";
  sp.nparams = 1;
  sp.names = names;
  sp.nvalues = nv;
  sp.values = v;
  sp.threads = 1;
  par.omega_start = 0.05;
  par.omega_end = 5.0;
  st = iso_sweep_alloc (&sp, &r, err, sizeof err);
  if (st == CONT_OK)
    st = iso_sweep_cells (&sp, &par, r, 0, 1, NULL, NULL);
  tap_ok (st == CONT_OK && r->cells[0].status == CONT_OK
              && r->cells[1].status == CONT_OK
              && fabs (r->cells[0].Tmax - 0.7825254261) < 1e-9
              && fabs (r->cells[1].Tmax - 21.0669418659) < 1e-8,
          "sweep w_hat = 1, 1.1: both cells traced (Tmax %.10f, %.10f)",
          r ? r->cells[0].Tmax : NAN, r ? r->cells[1].Tmax : NAN);
  iso_sweep_free (r);
}

int
main (void)
{
  check_qzs_load_deviation ();
  check_static_guess ();
  check_system_even_power ();
  check_sweep ();
  return tap_done ();
}
