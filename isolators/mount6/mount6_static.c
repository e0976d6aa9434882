/* isolators/mount6/mount6_static.c -- six-DOF mount: static deflection under a
 * constant acceleration field (doc/models.md).  Part of isocont (libiso). */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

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
  return CONT_OK;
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
