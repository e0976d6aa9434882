/* isolators/mount6/mount6_modal.c -- six-DOF mount: modal analysis, effective
 * masses, elastic centre (doc/models.md).  Part of isocont (libiso). */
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

static double
frob3 (const double A[36], int r0, int c0)
{
  double s = 0;
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      s += A[6 * (r0 + i) + c0 + j] * A[6 * (r0 + i) + c0 + j];
  return sqrt (s);
}

/* Elastic centre: minimise || Ktt [c]x + Ktr ||_F over c (9 linear
 * equations in 3 unknowns, least squares with LAPACKE dgels).
 * [c]x = [[0,-c3,c2],[c3,0,-c1],[-c2,c1,0]], so
 * (Ktt [c]x)_{ij} = sum_l Ktt_il [c]x_lj. */
static int
elastic_centre (const double K[36], double c[3], double *coup,
                double *coup0)
{
  double A[27], b[9];
  double ntt = frob3 (K, 0, 0), nrr = frob3 (K, 3, 3);
  double scale = sqrt (ntt * nrr);
  lapack_int info;
  int i, j;
  /* derivative of [c]x wrt c_k: E_k with (E_k)_{lj} */
  static const double E[3][9] = {
    { 0, 0, 0, 0, 0, -1, 0, 1, 0 },
    { 0, 0, 1, 0, 0, 0, -1, 0, 0 },
    { 0, -1, 0, 1, 0, 0, 0, 0, 0 }
  };
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      {
        int k, l;
        for (k = 0; k < 3; k++)
          {
            double s = 0;
            for (l = 0; l < 3; l++)
              s += K[6 * i + l] * E[k][3 * l + j];
            A[3 * (3 * i + j) + k] = s;
          }
        b[3 * i + j] = -K[6 * i + 3 + j];
      }
  *coup0 = scale > 0 ? frob3 (K, 0, 3) / scale : 0;
  info = LAPACKE_dgels (LAPACK_ROW_MAJOR, 'N', 9, 3, 1, A, 3, b, 1);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    {
      c[0] = c[1] = c[2] = NAN;
      *coup = NAN;
      return CONT_OK;
    }
  c[0] = b[0];
  c[1] = b[1];
  c[2] = b[2];
  {
    double r = 0;
    for (i = 3; i < 9; i++)
      r += b[i] * b[i];
    *coup = scale > 0 ? sqrt (r) / scale : 0;
  }
  return CONT_OK;
}

int
iso_mount_modal_solve (iso_mount *m, iso_mount_modal *res)
{
  if (!m)
    return CONT_EINVAL;
  m->message[0] = '\0';
  return iso_mount_modal_err (m, res, m->message, sizeof m->message);
}

int
iso_mount_modal_err (const iso_mount *m, iso_mount_modal *res, char *err,
                     size_t errlen)
{
  double w2[6], phi[36], M[36], K[36], H[36];
  int st, i, j, d;
  if (!m || !res)
    return CONT_EINVAL;
  st = iso_mount_check_stiffness (m, w2, phi, err, errlen);
  if (st != CONT_OK)
    return st;
  memset (res, 0, sizeof *res);
  iso_mount_mass (m, M);
  iso_mount_stiffness (m, -1.0, K, H);
  for (j = 0; j < 6; j++)
    {
      res->omega[j] = sqrt (w2[j]);
      res->freq_hz[j] = res->omega[j] / (2 * M_PI);
    }
  /* sign convention: the largest-magnitude component of each shape is
   * positive (shapes are unique up to sign) */
  for (j = 0; j < 6; j++)
    {
      int imax = 0;
      for (i = 1; i < 6; i++)
        if (fabs (phi[6 * i + j]) > fabs (phi[6 * imax + j]))
          imax = i;
      if (phi[6 * imax + j] < 0)
        for (i = 0; i < 6; i++)
          phi[6 * i + j] = -phi[6 * i + j];
    }
  memcpy (res->phi, phi, sizeof phi);
  for (j = 0; j < 6; j++)
    {
      double h = 0;
      for (d = 0; d < 6; d++)
        {
          /* Gamma_jd = phi_j^T M e_d = (M phi_j)_d */
          double g = 0;
          for (i = 0; i < 6; i++)
            g += M[6 * d + i] * phi[6 * i + j];
          res->eff_mass[6 * j + d] = g * g;
          res->eff_frac[6 * j + d] = g * g / M[6 * d + d];
        }
      for (i = 0; i < 6; i++)
        for (d = 0; d < 6; d++)
          h += phi[6 * i + j] * H[6 * i + d] * phi[6 * d + j];
      res->eta[j] = h / w2[j];
    }
  st = elastic_centre (K, res->elastic_centre, &res->coupling,
                       &res->coupling_cg);
  if (st != CONT_OK)
    {
      iso_mount_errf (err, errlen, "LAPACKE_dgels failed (elastic centre)");
      return st;
    }
  return CONT_OK;
}
