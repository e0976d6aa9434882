/* isolators/nsys/nsys_guess.c -- linearised start guess of an n-DOF system.
 *
 * Part of isocont (libiso).  nsys_linear_guess (nsys.h): every element
 * replaced by its tangent at r = 0, r' = 0 (hysteretic elements stuck:
 * k g'(0)), the first harmonic solves
 *
 *   (K_l - w^2 M + i w C_l + i sgn(w) Hs) Q = F_c + (k_b + i w c_b + i h_b) Zc
 *                                         - sum_e (k_e + i w c_e) wb_e w_e Zc,
 *   K_l = K + sum_e k_e w_e w_e^T,  C_l = C + sum_e c_e w_e w_e^T,
 *
 * F_c = F w^pw (cos) or -i F w^pw (sin), Zc = Z (cos) or -i Z (sin), and
 * X gets a = Re Q, b = -Im Q on harmonic 1 (x = Re(Q e^{i w t})), zeros
 * elsewhere.  For base-excited systems in absolute coordinates this is
 * near x = z at low frequency, where X = 0 would put every element at
 * r = -z (a slider slipping, a QZS spring far from its tangent).
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "nsys.h"
#include "nsys_internal.h"
#include "elements.h"

void
nsys_elem_tangent (const nsys_element *e, const double p[], double *ke,
                   double *ce)
{
  double f0;
  *ke = *ce = 0.0;
  if (nsys_elem_hysteretic (e))
    {
      fric_elem el;
      double ls, fsc, jsc, dg = 0.0;
      if (nsys_hyst_elem (e, p, &el, &ls, &fsc, &jsc) == 0)
        {
          fric_g (&el, 0.0, &dg);
          *ke = jsc * dg;
        }
    }
  else if (nsys_smooth_eval (e, p, 0.0, 0.0, &f0, ke, ce))
    *ke = *ce = 0.0;
}

int
nsys_linear_guess (const nsys *S, const hb_plan *hp, const double p[],
                   double X[])
{
  size_t n, i, l, ie, ic, is;
  double w, sg;
  double complex Zc = 0.0;
  lapack_complex_double *A, *b;
  lapack_int *ipiv, info;
  if (S == NULL || hp == NULL || p == NULL || X == NULL
      || hb_plan_ndof (hp) != S->ndof || !isfinite (p[0]))
    return CONT_EINVAL;
  n = S->ndof;
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  w = p[0];
  sg = w > 0 ? 1.0 : w < 0 ? -1.0 : 0.0;
  A = malloc ((n * n + n) * sizeof *A);
  ipiv = malloc (n * sizeof *ipiv);
  if (A == NULL || ipiv == NULL)
    {
      free (A);
      free (ipiv);
      return CONT_ENOMEM;
    }
  b = A + n * n;
  if (S->has_base)
    {
      double Z = nsys_value_eval (S->base_amp, p);
      Zc = S->base_form == NSYS_COS ? Z : -I * Z;
    }
  for (i = 0; i < n; i++)
    {
      for (l = 0; l < n; l++)
        {
          double c = S->rayleigh ? nsys_value_eval (S->alpha, p) * S->M[i * n + l]
                                       + nsys_value_eval (S->beta, p)
                                             * S->K[i * n + l]
                                 : S->C[i * n + l];
          double h = nsys_has_loss (S) ? S->Hs[i * n + l] : 0.0;
          A[i * n + l] = S->K[i * n + l] - w * w * S->M[i * n + l]
                         + I * (w * c + sg * h);
        }
      b[i] = ((S->kb ? S->kb[i] : 0.0) + I * w * (S->cb ? S->cb[i] : 0.0)
              + I * sg * (S->hb ? S->hb[i] : 0.0))
             * Zc;
    }
  for (i = 0; i < S->nforce; i++)
    {
      const nsys_force *F = &S->force[i];
      double a = nsys_value_eval (F->amp, p) * pow (w, F->omega_power);
      if (F->dof < n)
        b[F->dof] += F->form == NSYS_COS ? a : -I * a;
    }
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      double ke, ce;
      double complex ze;
      nsys_elem_tangent (e, p, &ke, &ce);
      ze = ke + I * w * ce;
      for (i = 0; i < n; i++)
        {
          if (e->w[i] == 0.0)
            continue;
          for (l = 0; l < n; l++)
            A[i * n + l] += ze * e->w[i] * e->w[l];
          b[i] -= ze * e->w[i] * e->wb * Zc;
        }
    }
  info = LAPACKE_zgesv (LAPACK_ROW_MAJOR, (lapack_int) n, 1, A,
                        (lapack_int) n, ipiv, b, 1);
  memset (X, 0, hb_plan_size (hp) * sizeof *X);
  if (info == 0)
    for (i = 0; i < n; i++)
      {
        X[ic + i] = creal (b[i]);
        X[is + i] = -cimag (b[i]);
      }
  free (A);
  free (ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  return info > 0 ? CONT_ESING : CONT_OK;
}
