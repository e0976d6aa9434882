/* isolators/mount6/mount6_harmonic.c -- six-DOF mount: base-excited harmonic
 * response by direct receptance (doc/models.md).  Part of isocont (libiso). */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* (-w^2 M + K + i D) Q = (K + i D) e_axis, D = H(f) or w C. */
int
iso_mount_transmissibility (const iso_mount *m, int axis, double f_hz,
                            int damping, const double C[36], double Q_re[6],
                            double Q_im[6])
{
  double M[36], K[36], D[36];
  lapack_complex_double A[36], b[6];
  lapack_int ipiv[6], info;
  double w = 2 * M_PI * f_hz;
  int i, j;
  if (!m || axis < 0 || axis > 2 || !(f_hz >= 0) || !isfinite (f_hz)
      || !Q_re || !Q_im)
    return CONT_EINVAL;
  if (damping == ISO_MOUNT_VISCOUS && !C)
    return CONT_EINVAL;
  iso_mount_mass (m, M);
  if (damping == ISO_MOUNT_VISCOUS)
    {
      iso_mount_stiffness (m, f_hz, K, NULL);
      for (i = 0; i < 36; i++)
        D[i] = w * C[i];
    }
  else
    iso_mount_stiffness (m, f_hz, K, D);
  for (i = 0; i < 6; i++)
    {
      for (j = 0; j < 6; j++)
        A[6 * i + j] = lapack_make_complex_double (
            K[6 * i + j] - w * w * M[6 * i + j], D[6 * i + j]);
      b[i] = lapack_make_complex_double (K[6 * i + axis], D[6 * i + axis]);
    }
  info = LAPACKE_zgesv (LAPACK_ROW_MAJOR, 6, 1, A, 6, ipiv, b, 1);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    return CONT_ESING;
  for (i = 0; i < 6; i++)
    {
      Q_re[i] = lapack_complex_double_real (b[i]);
      Q_im[i] = lapack_complex_double_imag (b[i]);
    }
  return CONT_OK;
}
