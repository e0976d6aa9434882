/* tests/t_fric_jac.c -- the per-element frequency-domain Jacobian of the
 * hysteretic AFT (fric_aft_proj, elements.h): the projected rows equal
 * the dense sample Jacobian of fric_aft times the same directions, and
 * the harmonic Jacobian P (A E + Omega B dE) equals central finite
 * differences of the projected force in the harmonic coefficients, for
 * the linear (Jenkins) and the QZS spring, stick-slip and stuck, on all
 * and on odd harmonics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tap.h"
#include "cont.h"
#include "hb.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The basis of nb coefficients: mean (if all), then cos/sin k. */
typedef struct
{
  size_t nt, nb;
  double *E, *dE, *P;
} basis;

static void
basis_make (basis *B, size_t nt, size_t nh, int odd)
{
  size_t j, b = 0, k;
  B->nt = nt;
  B->nb = (odd ? 0 : 1) + 2 * (odd ? (nh + 1) / 2 : nh);
  B->E = malloc (3 * nt * B->nb * sizeof *B->E);
  B->dE = B->E + nt * B->nb;
  B->P = B->dE + nt * B->nb;
  if (!odd)
    {
      for (j = 0; j < nt; j++)
        {
          B->E[j * B->nb] = 1.0;
          B->dE[j * B->nb] = 0.0;
          B->P[j] = 1.0 / nt;
        }
      b = 1;
    }
  for (k = 1; k <= nh; k += odd ? 2 : 1, b += 2)
    for (j = 0; j < nt; j++)
      {
        double th = 2 * M_PI * (double) ((k * j) % nt) / nt;
        B->E[j * B->nb + b] = cos (th);
        B->E[j * B->nb + b + 1] = sin (th);
        B->dE[j * B->nb + b] = -(double) k * sin (th);
        B->dE[j * B->nb + b + 1] = (double) k * cos (th);
        B->P[b * nt + j] = 2.0 / nt * cos (th);
        B->P[(b + 1) * nt + j] = 2.0 / nt * sin (th);
      }
}

/* F = P f(u = E z, ud = W dE z); Jp (nb*nb) the projected Jacobian. */
static void
harm_force (const fric_elem *el, const basis *B, const double z[], double W,
            double F[], double Jp[])
{
  size_t nt = B->nt, nb = B->nb, j, c, b;
  double *u = calloc (3 * nt + 2 * nt * nb, sizeof *u), *ud = u + nt;
  double *f = ud + nt, *G = f + nt, *bd = G + nt * nb;
  fric_proj pr;
  for (j = 0; j < nt; j++)
    for (c = 0; c < nb; c++)
      {
        u[j] += B->E[j * nb + c] * z[c];
        ud[j] += W * B->dE[j * nb + c] * z[c];
        bd[j * nb + c] = W * B->dE[j * nb + c];
      }
  pr.nc = nb;
  pr.bu = B->E;
  pr.bd = bd;
  pr.g = G;
  fric_aft_proj (el, nt, u, ud, 1.0 / W, 1, f, Jp ? &pr : NULL, 1, NULL,
                 NULL);
  for (b = 0; b < nb; b++)
    {
      double acc = 0;
      for (j = 0; j < nt; j++)
        acc += B->P[b * nt + j] * f[j];
      F[b] = acc;
      if (Jp)
        for (c = 0; c < nb; c++)
          {
            double s = 0;
            for (j = 0; j < nt; j++)
              s += B->P[b * nt + j] * G[j * nb + c];
            Jp[b * nb + c] = s;
          }
    }
  free (u);
}

/* max |projected rows - dense rows times the directions| relative to the
 * largest entry. */
static double
proj_vs_dense (const fric_elem *el, const basis *B, const double z[],
               double W)
{
  size_t nt = B->nt, nb = B->nb, j, l, c;
  double *u = calloc (4 * nt, sizeof *u), *ud = u + nt, *f = ud + nt;
  double *f2 = f + nt;
  double *A = calloc (2 * nt * nt, sizeof *A), *Bd = A + nt * nt;
  double *G = calloc (2 * nt * nb, sizeof *G), *bd = G + nt * nb;
  double err = 0, big = 0;
  fric_proj pr;
  for (j = 0; j < nt; j++)
    for (c = 0; c < nb; c++)
      {
        u[j] += B->E[j * nb + c] * z[c];
        ud[j] += W * B->dE[j * nb + c] * z[c];
        bd[j * nb + c] = W * B->dE[j * nb + c];
      }
  fric_aft (el, nt, u, ud, 1.0 / W, 1, f, A, Bd, NULL, NULL);
  pr.nc = nb;
  pr.bu = B->E;
  pr.bd = bd;
  pr.g = G;
  fric_aft_proj (el, nt, u, ud, 1.0 / W, 1, f2, &pr, 1, NULL, NULL);
  for (j = 0; j < nt; j++)
    {
      if (f[j] != f2[j])
        err = INFINITY;
      for (c = 0; c < nb; c++)
        {
          double d = 0;
          for (l = 0; l < nt; l++)
            d += A[j * nt + l] * B->E[l * nb + c]
                 + Bd[j * nt + l] * bd[l * nb + c];
          if (fabs (d) > big)
            big = fabs (d);
          if (fabs (d - G[j * nb + c]) > err)
            err = fabs (d - G[j * nb + c]);
        }
    }
  free (u);
  free (A);
  free (G);
  return err / (big > 0 ? big : 1.0);
}

/* max |Jp - central FD| / (1 + max |Jp|). */
static double
fd_err (const fric_elem *el, const basis *B, double z[], double W)
{
  size_t nb = B->nb, b, c;
  double *Jp = malloc ((nb * nb + 3 * nb) * sizeof *Jp), *F = Jp + nb * nb;
  double *Fp = F + nb, *Fm = Fp + nb, err = 0, big = 0;
  harm_force (el, B, z, W, F, Jp);
  for (c = 0; c < nb; c++)
    {
      double h = 1e-7 * (1 + fabs (z[c])), z0 = z[c];
      z[c] = z0 + h;
      harm_force (el, B, z, W, Fp, NULL);
      z[c] = z0 - h;
      harm_force (el, B, z, W, Fm, NULL);
      z[c] = z0;
      for (b = 0; b < nb; b++)
        {
          double d = (Fp[b] - Fm[b]) / (2 * h) - Jp[b * nb + c];
          if (fabs (d) > err)
            err = fabs (d);
          if (fabs (Jp[b * nb + c]) > big)
            big = fabs (Jp[b * nb + c]);
        }
    }
  free (Jp);
  return err / (1 + big);
}

int
main (void)
{
  static const struct
  {
    int kind, odd;
    double amp, tol;
    const char *what;
  } cases[] = {
    { FRIC_LINEAR, 0, 1.0, 1e-6, "Jenkins, stick-slip, all harmonics" },
    { FRIC_LINEAR, 1, 1.0, 1e-6, "Jenkins, stick-slip, odd harmonics" },
    { FRIC_LINEAR, 0, 0.01, 1e-6, "Jenkins, stuck (no slip)" },
    { FRIC_QZS, 0, 1.5, 1e-6, "QZS spring + slider, stick-slip" },
  };
  size_t i, nt = 256, nh = 7;
  for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
      fric_elem el;
      basis B;
      double *z, e1, e2, W = 1.3;
      size_t c;
      if (cases[i].kind == FRIC_LINEAR)
        fric_elem_init (&el, FRIC_LINEAR, 2.0, 0, 0, 0.5);
      else
        fric_elem_init (&el, FRIC_QZS, 1.0, 0.8, 1.5, 0.4);
      basis_make (&B, nt, nh, cases[i].odd);
      z = malloc (B.nb * sizeof *z);
      for (c = 0; c < B.nb; c++)
        z[c] = cases[i].amp * (c == 1 || c == 2 ? 1.0 : 0.1)
               * sin (1.3 * (double) c + 0.5) / (1.0 + (double) c);
      e1 = proj_vs_dense (&el, &B, z, W);
      e2 = fd_err (&el, &B, z, W);
      tap_ok (e1 < 1e-13, "%s: projected rows = dense Jacobian x basis "
                          "(rel err %.2e)", cases[i].what, e1);
      tap_ok (e2 < cases[i].tol, "%s: harmonic Jacobian vs central "
                                 "differences (rel err %.2e)",
              cases[i].what, e2);
      free (z);
      free (B.E);
    }
  return tap_done ();
}
