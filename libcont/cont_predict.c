/* libcont/cont_predict.c -- the predictor of the continuation stepper.
 *
 * Predictor:  y_pred = y_k + ds t_k  (also the secondary predictor
 *   y_k + sigma t_k of the event location and the guesses of the corner
 *   pass).
 * Tangent:    A z = e_N with the bordered Jacobian A of the last corrector
 *   iteration, t_{k+1} = z / |z| in the weighted norm; its last row
 *   (W t_k)^T makes <t_k, t_{k+1}> = 1 / |z| > 0 (orientation). */
#include <math.h>
#include <string.h>

#include "cont_internal.h"

void
cont_predict (size_t N, const double y0[], const double t0[], double sigma,
              double out[])
{
  size_t i;
  for (i = 0; i < N; i++)
    out[i] = y0[i] + sigma * t0[i];
}

int
cont_unit_tangent (cont_stepper *s, double z[])
{
  size_t N = s->N, i;
  double nz;
  memset (z, 0, N * sizeof (double));
  z[s->n] = 1.0;
  if (cont_solve_factored (s, z))
    return CONT_ELAPACK;
  nz = sqrt (cont_wdot (s, z, z));
  for (i = 0; i < N; i++)
    z[i] /= nz;
  return nz > 0.0 && isfinite (nz) ? 0 : 1;
}
