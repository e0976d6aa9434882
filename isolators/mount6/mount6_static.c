/* isolators/mount6/mount6_static.c -- six-DOF mount: static deflection under a
 * constant acceleration field (doc/models.md).  Part of isocont (libiso). */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

/* ISO_EPARAM with a message when a deflection (C.G., isolators, points;
 * also in mm, as reported) is not finite: the acceleration is too large
 * for the stiffness, the result overflows. */
static int
static_check (const iso_mount *m, const double accel_g[3], const double q[6],
              char *err, size_t errlen)
{
  double d[3];
  size_t l;
  int a, ok = 1;
  for (a = 0; a < 6; a++)
    ok = ok && isfinite (1e3 * q[a]);
  for (l = 0; ok && l < m->niso + m->npts; l++)
    {
      iso_mount_point_motion (l < m->niso ? m->iso[l].pos
                                          : m->pts[l - m->niso].pos, q, d);
      for (a = 0; a < 3; a++)
        ok = ok && isfinite (1e3 * d[a]);
    }
  if (ok)
    return CONT_OK;
  iso_mount_errf (err, errlen, "acceleration (%g, %g, %g) g: the static "
                  "deflection overflows (not finite)", accel_g[0], accel_g[1],
                  accel_g[2]);
  return ISO_EPARAM;
}

/* K q = F,  F = [m g0 accel_g; 0; 0; 0]  (Cholesky, LAPACKE dposv). */
static int
static_solve (const iso_mount *m, const double accel_g[3], double q[6],
              char *err, size_t errlen)
{
  double K[36];
  lapack_int info;
  int st, i;
  if (!m || !accel_g || !q)
    return CONT_EINVAL;
  for (i = 0; i < 3; i++)
    if (!isfinite (accel_g[i]))
      {
        iso_mount_errf (err, errlen, "acceleration is not finite");
        return CONT_EINVAL;
      }
  st = iso_mount_check_stiffness (m, NULL, NULL, err, errlen);
  if (st != CONT_OK)
    return st;
  iso_mount_stiffness (m, -1.0, K, NULL);
  for (i = 0; i < 3; i++)
    {
      q[i] = m->mass * ISO_MOUNT_G0 * accel_g[i];
      q[i + 3] = 0.0;
      if (!isfinite (q[i]))
        {
          iso_mount_errf (err, errlen, "acceleration (%g, %g, %g) g: the "
                          "force m g0 a overflows", accel_g[0], accel_g[1],
                          accel_g[2]);
          return ISO_EPARAM;
        }
    }
  info = LAPACKE_dposv (LAPACK_ROW_MAJOR, 'U', 6, 1, K, 6, q, 1);
  if (info < 0)
    {
      iso_mount_errf (err, errlen, "LAPACKE_dposv: illegal argument %d",
                      (int) -info);
      return CONT_ELAPACK;
    }
  if (info > 0)
    {
      iso_mount_errf (err, errlen, "stiffness matrix K is not positive "
                                   "definite");
      return ISO_EPARAM;
    }
  return static_check (m, accel_g, q, err, errlen);
}

void
iso_mount_isolator_deflection (const iso_mount *m, size_t i,
                               const double q[6], double d_global[3],
                               double d_local[3])
{
  double d[3];
  const double *R = m->iso[i].R;
  int a;
  iso_mount_point_motion (m->iso[i].pos, q, d);
  if (d_global)
    memcpy (d_global, d, sizeof d);
  if (d_local)
    for (a = 0; a < 3; a++)
      d_local[a] = R[0 * 3 + a] * d[0] + R[1 * 3 + a] * d[1]
                   + R[2 * 3 + a] * d[2];
}

int
iso_mount_static (iso_mount *m, const double accel_g[3], double q[6])
{
  if (!m)
    return CONT_EINVAL;
  m->message[0] = '\0';
  return static_solve (m, accel_g, q, m->message, sizeof m->message);
}
