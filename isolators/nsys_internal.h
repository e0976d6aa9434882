/* isolators/nsys_internal.h -- internal helpers shared by nsys*.c (not
 * installed). */
#ifndef ISO_NSYS_INTERNAL_H
#define ISO_NSYS_INTERNAL_H

#include <stddef.h>
#include "nsys.h"
#include "friction.h"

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

/* Smooth element law (kinds POLY_*, HSLDS, GEOM_DAMPER) at (r, v = r')
 * for parameters p: f, df/dr, df/dv.  Returns 0, or 1 when the
 * parameters are outside the domain. */
int nsys_smooth_eval (const nsys_element *e, const double p[], double r,
                      double v, double *f, double *dfr, double *dfv);
/* The friction.h element of a hysteretic element at p and its scales:
 * AFT input u = r / lscale, force = fscale * f_aft, df/dr = jscale *
 * df_aft/du.  Returns 0, or 1 outside the domain. */
int nsys_hyst_elem (const nsys_element *e, const double p[], fric_elem *el,
                    double *lscale, double *fscale, double *jscale);
/* f_ex(theta) + k_b z + c_b z' (no loss terms) at phase theta: fex[ndof]. */
void nsys_excitation_time (const nsys *S, const double p[], double theta,
                           double fex[]);
/* Hybrid stick/slip integration of a hysteretic system (nsys_td.c); the
 * iso_model_type.integrate of such systems.  y = (q, q', s_1..s_m): the
 * slider displacements of the m hysteretic elements in element order
 * (r - s is the spring deflection); y[0] NaN starts from the HB solution
 * X.  data is the model's nsys_mdata (its first member the nsys). */
int nsys_td_integrate (const void *data, const double p[], const hb_plan *hp,
                       double y[], double X[]);

#endif /* ISO_NSYS_INTERNAL_H */
