/* isolators/core/iso_sdof.h -- the pieces every single-DOF model of
 * isolators/models shares: the unit mass/damping/stiffness, the base
 * excitation, the hb_system of one degree of freedom, the natural
 * frequency from the settings and the base-excited outputs with the
 * bisection-refined maximum of |x| (doc/models.md, "Conventions").
 *
 * Part of isocont.  Internal to libiso (not installed). */
#ifndef ISO_SDOF_H
#define ISO_SDOF_H

#include <stddef.h>
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The dimensionless single-DOF matrices: M = 1, C = 2 xi, K = k. */
void iso_sdof_mck_fill (double M[], double C[], double K[], double xi,
                        double k);

/* The checked form of iso_sdof_mck_fill with xi = p[ixi], k = 1, for a
 * model whose p holds at least npmin values: CONT_EINVAL (M, C, K
 * untouched) if ndof != 1 or np < npmin, else CONT_OK. */
int iso_sdof_mck_checked (size_t ndof, size_t np, size_t npmin,
                          const double p[], size_t ixi, double M[],
                          double C[], double K[]);

/* hb_mck_fn of the dimensionless oscillator with p = (Omega, xi, ...):
 * M = 1, C = 2 xi, K = 1.  Returns 0. */
int iso_sdof_unit_mck (size_t ndof, size_t np, const double p[], double M[],
                       double C[], double K[], void *params);

/* Base excitation u'' + ... = Omega^2 Zhat sin(Omega tau): sets the sin
 * coefficient of harmonic 1 of Fex to omega^2 Zhat.  Returns 0, or -1
 * if the plan has no such harmonic (Fex untouched). */
int iso_sdof_base_excite (const hb_plan *hp, double omega, double Zhat,
                          double Fex[]);

/* Zeroes sys and fills a single-DOF system: ndof = 1, np parameters,
 * Omega = p[0], the callbacks mck and excite, params passed to them
 * (borrowed).  No force (force = NULL, HB_JAC_NONE), no fdres. */
void iso_sdof_system (hb_system *sys, size_t np, hb_mck_fn mck,
                      hb_excite_fn excite, void *params);

/* omega0 = sqrt(v[ik] / v[im]) (rad/s) of the values the settings leave
 * in the table params[0..n-1] (stiffness at ik, mass at im); NAN if
 * either is not > 0 or n > ISO_SDOF_MAXTAB. */
#define ISO_SDOF_MAXTAB 64
double iso_sdof_omega0 (const iso_param_info *params, size_t n, size_t im,
                        size_t ik, size_t nset, const char *const names[],
                        const double values[]);

/* max over theta of |x(theta)|, x = u(theta) + zhat sin theta: nsamp
 * equally spaced samples, then niter bisections on d|x|/dtheta in the
 * bracket around the best sample when it brackets a maximum.  Returns
 * CONT_OK with *xmax, or the status of a failed hb_eval. */
/* The first harmonic (a1 cos + b1 sin) of DOF 0 of X on plan hp and its
 * mean x0 (0 when the plan has no harmonic 0).  Returns CONT_OK, or
 * CONT_EINVAL when the plan has no first harmonic. */
int iso_sdof_harmonic1 (const hb_plan *hp, const double X[], double *a1,
                        double *b1, double *x0);

int iso_sdof_absmax (const hb_plan *hp, const double X[], double zhat,
                     int nsamp, int niter, double *xmax);

/* The base-excited outputs (doc/models.md, "Conventions"), with
 * u = X, Zhat = zh > 0: A1 = |u1 + Zhat| / Zhat (T_a), phase of u1 +
 * Zhat in degrees, Tr = |u1| / Zhat, mean = u0 / Zhat, xmax = max |x| /
 * Zhat from iso_sdof_absmax with 256 samples and 60 bisections.
 * Returns CONT_OK, CONT_EINVAL if Zhat <= 0 or the plan lacks harmonic
 * 1, or the status of iso_sdof_absmax. */
int iso_sdof_output_base (const hb_plan *hp, const double X[], double zh,
                          iso_output *out);

#ifdef __cplusplus
}
#endif

#endif /* ISO_SDOF_H */
