/* tests/t_cont_param.c -- continuation in a model parameter (iso_cont_run)
 * against the single-harmonic closed form of the Duffing oscillator
 *     F^2 = A^2 [(1 - W^2 + 3/4 beta A^2)^2 + (2 zeta W)^2]:
 *   - in the group F at Omega = 1.5, zeta = 0.05, H = 1, F 0.01..0.8: every
 *     point on the closed form to 1e-9, exactly two folds in F, at the
 *     extrema of F(A) (roots of 3 b^2 s^2 + 4 a b s + a^2 + c = 0, s = A^2,
 *     a = 1 - W^2, b = 3/4 beta, c = (2 zeta W)^2) to 1e-7, the middle
 *     branch unstable and the outer ones stable;
 *   - in the physical force f0 (k = 2: F = f0 / k): the folds at f0 = 2 F;
 *   - in the physical mass m at a fixed frequency omega (rad/s): each
 *     point has Omega = omega sqrt(m / k), zeta = c / (2 sqrt(k m)), and lies
 *     on the closed form there;
 *   - wrong input: an unknown name, an option, a bad range. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_cont.h"
#include "tap.h"

#define W 1.5
#define Z 0.05

/* F of the closed form at amplitude A (beta 1, zeta z, Omega w). */
static double
f_of_a (double A, double z, double w)
{
  double u = 1 - w * w + 0.75 * A * A;
  return A * sqrt (u * u + 4 * z * z * w * w);
}

static iso_model *
duffing (const char *extra)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_model_set (m, "zeta", Z);
  iso_model_set (m, "beta", 1.0);
  if (extra != NULL)
    iso_model_set_str (m, extra);
  if (iso_model_build (m) != CONT_OK)
    printf ("# build: %s\n", iso_model_errmsg (m));
  return m;
}

static iso_cont_params
params (double q0, double q1)
{
  iso_cont_params P = iso_cont_params_default ();
  P.frf.nh = 1;
  P.omega = W;
  P.q0 = q0;
  P.q1 = q1;
  return P;
}

/* The group F: points, folds and stability against the closed form. */
static void
check_group (void)
{
  iso_model *m = duffing (NULL);
  iso_cont_params P = params (0.01, 0.8);
  iso_cont_result *r = NULL;
  double a = 1 - W * W, b = 0.75, c = 4 * Z * Z * W * W, d, s[2], F[2];
  double emax = 0;
  size_t i, k, bad = 0;
  int st = iso_cont_run (m, "F", &P, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r != NULL, "cont in F: status %d (%s)", st,
          r ? r->branch->message : "");
  if (r == NULL)
    return;
  for (i = 0; i < r->branch->npoints; i++)
    {
      double e = fabs (f_of_a (r->branch->A1[i], Z, W) - r->branch->omega[i]);
      emax = fmax (emax, e);
      if (r->Omega[i] != W)
        bad++;
    }
  tap_ok (emax < 1e-9, "every point on the H = 1 closed form (max |dF| %.2g)",
          emax);
  tap_ok (bad == 0, "Omega fixed at %g on every point", W);
  tap_ok (r->branch->omega[r->branch->npoints - 1] >= 0.8 - 1e-9,
          "the branch reaches F = 0.8 through the folds");
  d = sqrt (16 * a * a * b * b - 12 * b * b * (a * a + c));
  s[0] = (-4 * a * b - d) / (6 * b * b); /* the smaller A: the upper fold */
  s[1] = (-4 * a * b + d) / (6 * b * b);
  F[0] = f_of_a (sqrt (s[0]), Z, W);
  F[1] = f_of_a (sqrt (s[1]), Z, W);
  tap_ok (r->branch->nfolds == 2, "two folds in F (got %zu)",
          r->branch->nfolds);
  for (k = 0; k < 2 && k < r->branch->nfolds; k++)
    {
      const iso_frf_mark *f = &r->branch->folds[k];
      tap_close (f->omega, F[k], 1e-7, "fold %zu at F = %.9f (closed form)",
                 k + 1, F[k]);
      tap_close (f->A1, sqrt (s[k]), 1e-6, "fold %zu at A1 = %.9f", k + 1,
                 sqrt (s[k]));
    }
  if (r->branch->nfolds == 2)
    {
      size_t i0 = r->branch->folds[0].index, i1 = r->branch->folds[1].index;
      size_t wrong = 0;
      for (i = 0; i < r->branch->npoints; i++)
        {
          int want = (i > i0 && i < i1) ? 0 : 1;
          if (i == i0 || i == i1)
            continue;
          if (r->branch->stable[i] != want)
            wrong++;
        }
      tap_ok (wrong == 0, "middle branch unstable, outer ones stable (%zu "
              "points differ)", wrong);
    }
  tap_ok (r->nmu == 2 && r->mu_re != NULL, "multipliers stored (%zu per "
          "point)", r->nmu);
  if (r->nmu == 2 && r->branch->npoints > 0)
    {
      /* damped one-DOF: mu1 mu2 = exp(-2 zeta T) (Liouville) */
      double T = 2 * M_PI / W, p = 1;
      double re0 = r->mu_re[0], im0 = r->mu_im[0], re1 = r->mu_re[1],
             im1 = r->mu_im[1];
      p = (re0 * re1 - im0 * im1);
      tap_close (p, exp (-2 * Z * T), 1e-6, "mu1 mu2 = exp(-2 zeta T) at the "
                 "start");
    }
  iso_cont_result_free (r);
  iso_model_free (m);
}

/* The physical force f0 with k = 2: F = f0 / 2. */
static void
check_physical_force (void)
{
  iso_model *m = duffing ("k=2");
  iso_cont_params P = params (0.02, 1.6);
  iso_cont_result *r = NULL, *g = NULL;
  iso_model *m1 = duffing (NULL);
  iso_cont_params P1 = params (0.01, 0.8);
  size_t k;
  int st;
  /* k = 2 with zeta, beta as groups given first: beta = k3/k stays the
   * group set; F = f0 / k */
  st = iso_cont_run (m, "f0", &P, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r && r->physical, "cont in the physical f0: "
          "status %d (%s)", st, r ? r->branch->message : "");
  iso_cont_run (m1, "F", &P1, NULL, NULL, &g);
  if (r && g)
    {
      tap_ok (r->branch->nfolds == g->branch->nfolds, "as many folds in f0 "
              "as in F (%zu)", r->branch->nfolds);
      for (k = 0; k < r->branch->nfolds && k < g->branch->nfolds; k++)
        tap_close (r->branch->folds[k].omega, 2 * g->branch->folds[k].omega,
                   1e-7, "fold %zu at f0 = k F", k + 1);
    }
  iso_cont_result_free (r);
  iso_cont_result_free (g);
  iso_model_free (m);
  iso_model_free (m1);
}

/* The mass m at a fixed omega = 1.5 rad/s (k = 1, c = 0.1, k3 = 1, f0 =
 * 0.3): Omega = 1.5 sqrt(m), zeta = 0.05 / sqrt(m). */
static void
check_physical_mass (void)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_cont_params P = params (0.5, 2.0);
  iso_cont_result *r = NULL;
  double emax = 0, wmax = 0;
  size_t i;
  int st;
  iso_model_set_str (m, "m=1");
  iso_model_set_str (m, "k=1");
  iso_model_set_str (m, "c=0.1");
  iso_model_set_str (m, "k3=1");
  iso_model_set_str (m, "f0=0.3");
  iso_model_build (m);
  P.omega_phys = 1.5;
  st = iso_cont_run (m, "m", &P, NULL, NULL, &r);
  tap_ok (st == CONT_OK && r != NULL, "cont in the mass at fixed omega: "
          "status %d (%s)", st, r ? r->branch->message : "");
  if (r != NULL)
    {
      for (i = 0; i < r->branch->npoints; i++)
        {
          double q = r->branch->omega[i], w = 1.5 * sqrt (q);
          wmax = fmax (wmax, fabs (r->Omega[i] - w));
          emax = fmax (emax, fabs (f_of_a (r->branch->A1[i],
                                           0.05 / sqrt (q), w) - 0.3));
        }
      tap_ok (wmax < 1e-12, "Omega = omega sqrt(m / k) (max error %.2g)",
              wmax);
      tap_ok (emax < 1e-9, "closed form with zeta(m), Omega(m) (max |dF| "
              "%.2g)", emax);
      tap_ok (r->branch->npoints > 10, "%zu points", r->branch->npoints);
    }
  iso_cont_result_free (r);
  iso_model_free (m);
}

static void
check_errors (void)
{
  iso_model *m = duffing (NULL), *q;
  iso_cont_params P = params (0.01, 0.8);
  iso_cont_result *r = NULL;
  int st = iso_cont_run (m, "Fx", &P, NULL, NULL, &r);
  tap_ok (st == ISO_EUNKNOWN && r && strstr (r->branch->message, "Fx"),
          "unknown parameter named (%s)", r ? r->branch->message : "");
  iso_cont_result_free (r);
  st = iso_cont_run (m, "Omega", &P, NULL, NULL, &r);
  tap_ok (st == ISO_EPARAM, "Omega refused");
  iso_cont_result_free (r);
  P.q1 = P.q0;
  st = iso_cont_run (m, "F", &P, NULL, NULL, &r);
  tap_ok (st == CONT_EINVAL && r == NULL, "empty range refused");
  q = iso_model_alloc (iso_model_lookup ("qzs"));
  iso_model_build (q);
  P = params (0.5, 1.5);
  st = iso_cont_run (q, "taylor", &P, NULL, NULL, &r);
  tap_ok (st == ISO_EPARAM && r && strstr (r->branch->message, "option"),
          "an option refused (%s)", r ? r->branch->message : "");
  iso_cont_result_free (r);
  iso_model_free (q);
  iso_model_free (m);
}

int
main (void)
{
  check_group ();
  check_physical_force ();
  check_physical_mass ();
  check_errors ();
  return tap_done ();
}
