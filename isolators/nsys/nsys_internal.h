/* isolators/nsys/nsys_internal.h -- internal helpers shared by nsys*.c (not
 * installed). */
#ifndef ISO_NSYS_INTERNAL_H
#define ISO_NSYS_INTERNAL_H

#include <stddef.h>
#include "nsys.h"
#include "elements.h"

/* 1 for the Jenkins and HSLDS-slider kinds (history-dependent). */
int nsys_elem_hysteretic (const nsys_element *e);
/* 1 if any element of S is hysteretic. */
int nsys_has_hysteresis (const nsys *S);
/* Tangent stiffness *ke and damping *ce of element e at r = r' = 0 for
 * the parameter vector p (hysteretic elements stuck: k g'(0); 0 where
 * the law cannot be evaluated). */
void nsys_elem_tangent (const nsys_element *e, const double p[], double *ke,
                        double *ce);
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
/* Checks the contact element e (label lab) at p: k >= 0, c >= 0,
 * gap >= 0, sides one of NSYS_SIDES_*.  CONT_OK or ISO_EPARAM with the
 * message in err. */
int nsys_check_contact (const nsys_element *e, const double p[],
                        const char *lab, char *err, size_t errlen);
/* The elements.h element of a hysteretic element at p and its scales:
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

/* The hysteretic elements of S as frequency-domain terms (nsys_hyst.c):
 * their harmonic force on plan hp at (X, omega, p) ADDED to F and, if
 * dF_dX != NULL, their Jacobian (n*n, built per element in the harmonic
 * basis) added to dF_dX.  Returns 0, 1 outside the domain (omega <= 0,
 * element parameters), CONT_ENOMEM or CONT_ENOTSUP. */
int nsys_hyst_fdres (const nsys *S, const hb_plan *hp, const double X[],
                     double omega, const double p[], double F[],
                     double dF_dX[]);
/* Their velocity Galerkin matrix (d F / d q' in the harmonic basis of
 * the full plan hpf, at X on hpf) ADDED to Hill's D1 (n*n). */
int nsys_hyst_hill_d1 (const nsys *S, const hb_plan *hpf, const double X[],
                       double omega, const double p[], double D1[]);

/* Memory budgets of the dense AFT Jacobian (df/dq and df/dq', each
 * (ndof nt)^2 doubles) of hysteretic systems: the default nt_min keeps
 * it within NSYS_DENSE_DEFAULT_BYTES, larger nt beyond
 * NSYS_DENSE_MAX_BYTES are refused (nsys_check_samples, and the force
 * callback with ISO_EPARAM before it touches the arrays). */
#define NSYS_DENSE_DEFAULT_BYTES (64.0 * 1048576.0)
#define NSYS_DENSE_MAX_BYTES (1024.0 * 1048576.0)
/* 2 (ndof nt)^2 sizeof(double): bytes of the dense df/dq and df/dq'. */
double nsys_dense_bytes (size_t ndof, size_t nt);
/* Default nt_min of a hysteretic system with ndof DOFs: 1024 halved
 * until nsys_dense_bytes <= NSYS_DENSE_DEFAULT_BYTES (1024 for 1 and 2
 * DOFs, 512 for 3 and 4, 256 for 5..8, 128 for 9..16, ...; >= 16). */
size_t nsys_hyst_nt_default (size_t ndof);

/* Every DOF's harmonics of the reduced solution Xr (plan hp) at p into a
 * buffer of c on a full plan with hp's harmonic set (both owned by c,
 * valid until the next call): *hpf, *Xf.  nsys_cond_expand's returns. */
int nsys_cond_full (nsys_cond *c, const hb_plan *hp, const double Xr[],
                    const double p[], const hb_plan **hpf, const double **Xf);

/* The series of y = w . q (w: ndof weights) of a full solution Xf on
 * hpf (from nsys_cond_full) on a one-DOF plan of the same harmonic set,
 * both owned by c (valid until the next call): *hpy, *Y.  CONT_OK,
 * CONT_EINVAL, CONT_ENOMEM. */
int nsys_cond_series (nsys_cond *c, const hb_plan *hpf, const double Xf[],
                      const double w[], const hb_plan **hpy, const double **Y);

/* The series of y = w . q (w: ndof weights) straight from the reduced
 * solution Xr on hp at p, without recovering every DOF (O(n) a harmonic
 * once w is known), on a one-DOF plan: *hpy, *Y owned by c as for
 * nsys_cond_series. */
int nsys_cond_output (nsys_cond *c, const hb_plan *hp, const double Xr[],
                      const double p[], const double w[], const hb_plan **hpy,
                      const double **Y);

#endif /* ISO_NSYS_INTERNAL_H */
