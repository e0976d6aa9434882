/* isolators/mount6/mount6_internal.h -- private helpers of the mount6_*.c files
 * (never installed). */
#ifndef ISO_MOUNT6_INTERNAL_H
#define ISO_MOUNT6_INTERNAL_H

#include <stddef.h>
#include "mount6.h"

/* printf-style message into err (size errlen); NULL-safe. */
#if defined(__GNUC__)
__attribute__ ((format (printf, 3, 4)))
#endif
void iso_mount_errf (char *err, size_t errlen, const char *fmt, ...);

/* k and eta of isolator s at f_hz (tables) or nominal (f_hz < 0). */
void iso_mount_isolator_kd (const iso_mount_isolator *s, double f_hz,
                            double k[3], double eta[3]);

/* Generalised eigenproblem K v = w2 M v with the nominal K; w2, phi may
 * be NULL.  ISO_EPARAM with a message when K has a free direction. */
int iso_mount_check_stiffness (const iso_mount *m, double w2[6],
                               double phi[36], char *err, size_t errlen);

/* iso_mount_modal_solve with the message in err (for a const mount). */
int iso_mount_modal_err (const iso_mount *m, iso_mount_modal *res,
                         char *err, size_t errlen);

/* Name of DOF i (0..5). */
const char *iso_mount_dof_name (int i);

/* Where iso_mount_validate_where found a problem. */
enum
{
  ISO_MOUNT_WHERE_NONE = 0,
  ISO_MOUNT_WHERE_MASS,
  ISO_MOUNT_WHERE_INERTIA,
  ISO_MOUNT_WHERE_ISOLATOR, /* *idx = isolator index */
  ISO_MOUNT_WHERE_POINT,    /* *idx = point index    */
  ISO_MOUNT_WHERE_K         /* the isolator set      */
};

/* iso_mount_validate, also reporting which part is wrong. */
int iso_mount_validate_where (const iso_mount *m, char *err, size_t errlen,
                              int *what, size_t *idx);

#endif /* ISO_MOUNT6_INTERNAL_H */
