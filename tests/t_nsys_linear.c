/* tests/t_nsys_linear.c -- a linear 3-DOF chain
 * with harmonic forces and base motion, Rayleigh damping and a loss
 * matrix, reproduces the complex receptance solution
 *
 *   (-w^2 M + i w C + K + i Hs) Q = sum F_f w^pw e_f (cos: F, sin: -i F)
 *                                  + (k_b + i w c_b + i h_b) Zc,
 *   Zc = Z (cos) or -i Z (sin),  x(t) = Re(Q e^{i w t}),
 *
 * by LAPACKE_zgesv to 1e-10 at many Omega (A1, phase, every DOF's
 * amplitude and phase from nsys_dof_amplitudes), on HB_ALL with higher
 * harmonics (which must vanish), and with a literal C matrix and base
 * motion in cos.  Hill stability of the linear system: stable.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "tap.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"
#include "fixtures.h"

#define N 3
#define TOL 1e-10

/* chain ground - k1 - x1 - k2 - x2 - k3 - x3, base under k1 (k_b, c_b,
 * h_b on x1); parameters Z, F2, alpha, beta. */
static nsys *
make_chain (int rayleigh, int base_form)
{
  static const double k[N] = { 2.0, 1.5, 1.0 }, m[N] = { 1.0, 0.7, 0.4 };
  nsys *S = nsys_alloc (N, 0, 2, 4);
  size_t i;
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x1");
  strcpy (S->dof_names[1], "x2");
  strcpy (S->dof_names[2], "x3");
  strcpy (S->param_names[0], "Z");
  strcpy (S->param_names[1], "F2");
  strcpy (S->param_names[2], "alpha");
  strcpy (S->param_names[3], "beta");
  S->param_def[0] = 0.05;
  S->param_def[1] = 0.02;
  S->param_def[2] = 0.01;
  S->param_def[3] = 0.004;
  memset (S->M, 0, N * N * sizeof *S->M);
  for (i = 0; i < N; i++)
    S->M[i * N + i] = m[i];
  S->M[0 * N + 1] = S->M[1 * N + 0] = 0.05; /* a little mass coupling */
  S->K[0] = k[0] + k[1];
  S->K[1] = S->K[3] = -k[1];
  S->K[4] = k[1] + k[2];
  S->K[5] = S->K[7] = -k[2];
  S->K[8] = k[2];
  S->Hs = calloc (N * N, sizeof *S->Hs);
  if (S->Hs == NULL)
    {
      nsys_free (S);
      return NULL;
    }
  /* loss factor 0.03 on every spring, 0.05 on the base spring */
  for (i = 0; i < N * N; i++)
    S->Hs[i] = 0.03 * S->K[i];
  S->Hs[0] += (0.05 - 0.03) * k[0];
  if (rayleigh)
    {
      S->rayleigh = 1;
      S->alpha = fx_nsys_param (2);
      S->beta = fx_nsys_param (3);
    }
  else
    {
      S->C[0] = 0.03;
      S->C[1] = S->C[3] = -0.01;
      S->C[4] = 0.02;
      S->C[8] = 0.015;
    }
  S->has_base = 1;
  S->base_amp = fx_nsys_param (0);
  S->base_form = base_form;
  S->kb[0] = k[0];
  S->cb[0] = 0.02;
  S->hb[0] = 0.05 * k[0];
  S->force[0].dof = 1;
  S->force[0].amp = fx_nsys_param (1);
  S->force[0].form = NSYS_COS;
  S->force[1].dof = 2;
  S->force[1].amp = nsys_value_literal (0.01);
  S->force[1].form = NSYS_SIN;
  S->force[1].omega_power = 2;
  S->w_out[2] = 1.0;
  S->wb_out = -0.5; /* output x3 - z/2 */
  S->normalise_base = 1;
  strcpy (S->out_name, "x3 - z/2");
  return S;
}

/* Receptance solution Q (N complex) at w for S at its defaults. */
static int
receptance (const nsys *S, double w, double complex Q[N])
{
  lapack_complex_double A[N * N], b[N];
  lapack_int ipiv[N], info;
  double p[5], C[N * N], Z;
  double complex Zc;
  size_t i, j;
  p[0] = w;
  for (i = 0; i < 4; i++)
    p[1 + i] = S->param_def[i];
  for (i = 0; i < N * N; i++)
    C[i] = S->rayleigh ? p[3] * S->M[i] + p[4] * S->K[i] : S->C[i];
  for (i = 0; i < N; i++)
    for (j = 0; j < N; j++)
      A[i * N + j] = -w * w * S->M[i * N + j] + I * w * C[i * N + j]
                     + S->K[i * N + j] + I * S->Hs[i * N + j];
  Z = p[1];
  Zc = S->base_form == NSYS_COS ? Z : -I * Z;
  for (i = 0; i < N; i++)
    b[i] = (S->kb[i] + I * w * S->cb[i] + I * S->hb[i]) * Zc;
  for (i = 0; i < S->nforce; i++)
    {
      double F = nsys_value_eval (S->force[i].amp, p)
                 * pow (w, S->force[i].omega_power);
      b[S->force[i].dof] += S->force[i].form == NSYS_COS ? F : -I * F;
    }
  info = LAPACKE_zgesv (LAPACK_ROW_MAJOR, N, 1, A, N, ipiv, b, 1);
  if (info != 0)
    return -1;
  for (i = 0; i < N; i++)
    Q[i] = b[i];
  return 0;
}

/* phase difference wrapped to (-180, 180] */
static double
dphase (double a, double b)
{
  double d = fmod (a - b, 360.0);
  if (d > 180.0)
    d -= 360.0;
  if (d <= -180.0)
    d += 360.0;
  return d;
}

static void
run (const char *label, nsys *S, size_t nh, unsigned flags)
{
  char err[256];
  iso_model_type *T = NULL;
  iso_model *m = NULL;
  iso_frf *f = NULL;
  iso_frf_params fp = iso_frf_params_default ();
  double *X = NULL, p[5], worst_A = 0, worst_ph = 0, worst_dof = 0,
                            worst_h = 0, worst_guess = 0;
  size_t k, n, i, nw = 60, nok = 0, nstab = 0;
  int st;
  if (!tap_ok (S != NULL, "%s: system allocates", label))
    return;
  T = nsys_model_type (S, err, sizeof err);
  if (!tap_ok (T != NULL, "%s: model type (%s)", label, T ? "ok" : err))
    goto done;
  m = iso_model_alloc (T);
  if (!tap_ok (m != NULL && iso_model_build (m) == CONT_OK,
               "%s: model builds", label))
    goto done;
  fp.nh = nh;
  fp.flags = (int) flags;
  f = iso_frf_alloc (m, &fp, &st);
  if (!tap_ok (f != NULL, "%s: FRF machinery allocates", label))
    goto done;
  n = iso_frf_n (f);
  X = calloc (n, sizeof *X);
  if (X == NULL)
    goto done;
  memcpy (p, iso_model_p (m), 5 * sizeof *p);
  for (k = 0; k < nw; k++)
    {
      double w = 0.05 + 3.0 * k / (nw - 1), amp[N], ph[N];
      double complex Q[N], Y;
      double Z = p[1], ref, A1e;
      iso_output o;
      int stable = -1;
      const hb_plan *hp = iso_frf_plan (f);
      p[0] = w;
      if (receptance (S, w, Q) != 0 || iso_frf_solve (f, p, X) != CONT_OK
          || iso_frf_point (f, X, p, &o, &stable) != CONT_OK
          || nsys_dof_amplitudes (m, hp, X, amp, ph) != CONT_OK)
        continue;
      nok++;
      nstab += stable == 1;
      {
        /* the linearised start guess is the solution of a linear system */
        double *G = malloc (n * sizeof *G);
        size_t ii;
        if (G != NULL
            && nsys_linear_guess (nsys_of_type (T), hp, p, G) == CONT_OK)
          {
            for (ii = 0; ii < n; ii++)
              if (fabs (G[ii] - X[ii]) > worst_guess)
                worst_guess = fabs (G[ii] - X[ii]);
          }
        else
          worst_guess = INFINITY;
        free (G);
      }
      Y = Q[2] - 0.5 * (S->base_form == NSYS_COS ? Z : -I * Z);
      A1e = cabs (Y) / Z;
      /* reference phasor: the base motion (cos: 1, sin: -i) */
      ref = S->base_form == NSYS_COS ? 0.0 : -90.0;
      if (fabs (o.A1 - A1e) > worst_A)
        worst_A = fabs (o.A1 - A1e);
      if (fabs (dphase (o.phase_deg, carg (Y) * 180 / M_PI - ref)) > worst_ph)
        worst_ph = fabs (dphase (o.phase_deg, carg (Y) * 180 / M_PI - ref));
      for (i = 0; i < N; i++)
        {
          double e1 = fabs (amp[i] - cabs (Q[i]) / Z);
          double e2 = fabs (dphase (ph[i], carg (Q[i]) * 180 / M_PI - ref));
          /* the phase of a tiny amplitude is ill-conditioned: weight it */
          e2 *= cabs (Q[i]) / Z / (1.0 + cabs (Q[i]) / Z);
          if (e1 > worst_dof)
            worst_dof = e1;
          if (e2 * M_PI / 180 > worst_dof)
            worst_dof = e2 * M_PI / 180;
        }
      /* higher harmonics and the mean vanish */
      for (i = 0; i < n; i++)
        {
          size_t j, is_h1 = 0;
          for (j = 0; j < N; j++)
            is_h1 |= i == hb_plan_index (hp, 1, HB_COS, j)
                     || i == hb_plan_index (hp, 1, HB_SIN, j);
          if (!is_h1 && fabs (X[i]) > worst_h)
            worst_h = fabs (X[i]);
        }
    }
  tap_ok (nok == nw, "%s: %zu of %zu Omega solved", label, nok, nw);
  tap_ok (worst_A <= TOL, "%s: A1 = |x3 - z/2| / Z equals the receptance "
          "(max diff %.2e)", label, worst_A);
  tap_ok (worst_ph <= 1e-8, "%s: phase of the output equals the receptance "
          "(max diff %.2e deg)", label, worst_ph);
  tap_ok (worst_dof <= TOL, "%s: every DOF's amplitude and phase "
          "(nsys_dof_amplitudes) equal the receptance (max diff %.2e)",
          label, worst_dof);
  tap_ok (worst_h <= 1e-13, "%s: higher harmonics and mean vanish (max "
          "%.2e)", label, worst_h);
  tap_ok (nstab == nok, "%s: Hill: stable at all %zu points", label, nstab);
  tap_ok (worst_guess <= 1e-12, "%s: nsys_linear_guess = the HB solution "
          "(max diff %.2e)", label, worst_guess);
done:
  free (X);
  iso_frf_free (f);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
}

int
main (void)
{
  run ("Rayleigh + Hs, base sin, H=1 odd", make_chain (1, NSYS_SIN), 1,
       HB_ODD);
  run ("Rayleigh + Hs, base sin, H=3 all", make_chain (1, NSYS_SIN), 3,
       HB_ALL);
  run ("C matrix + Hs, base cos, H=2 all", make_chain (0, NSYS_COS), 2,
       HB_ALL);
  {
    /* loss matrix alone (no viscous damping): the resonances stay
     * finite only through Hs, so its sign and placement are checked */
    nsys *S = make_chain (0, NSYS_COS);
    tap_ok (S != NULL, "loss-only system allocates");
    if (S != NULL)
      {
        memset (S->C, 0, N * N * sizeof *S->C);
        S->cb[0] = 0.0;
        run ("Hs only, base cos, H=1", S, 1, HB_ODD);
      }
  }
  return tap_done ();
}
