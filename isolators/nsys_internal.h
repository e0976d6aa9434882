/* isolators/nsys_internal.h -- internal helpers shared by nsys*.c (not
 * installed). */
#ifndef ISO_NSYS_INTERNAL_H
#define ISO_NSYS_INTERNAL_H

#include <stddef.h>
#include "nsys.h"

/* 1 for the Jenkins and HSLDS-slider kinds (history-dependent). */
int nsys_elem_hysteretic (const nsys_element *e);
/* 1 if any element of S is hysteretic. */
int nsys_has_hysteresis (const nsys *S);
/* 1 if S has a loss matrix with a nonzero entry (an all-zero Hs is
 * treated as none: LOCAL Jacobian, time integration allowed). */
int nsys_has_loss (const nsys *S);
/* "element 'NAME'" or "element N" (1-based) for messages. */
void nsys_elem_label (const nsys *S, size_t ie, char *buf, size_t len);
/* z(theta) and dz/dt of the base motion of S at p (0 without base). */
void nsys_base_motion (const nsys *S, const double p[], double theta,
                       double *z, double *dz);

#endif /* ISO_NSYS_INTERNAL_H */
