/* isolators/analysis/rubber_identify.h -- characterisation of the rubber
 * isolator's elastomers from measurements (doc/methods.md, thesis §4.5).  The
 * fitted-range check of the rubber model is in iso_rubber.h.
 *
 * Part of isocont.  A test drives one elastomer with the axial deformation
 * it sees in the isolator, y(t) = sqrt(U^2 sin^2(omega t) + a^2) - L0 (so
 * y has harmonics 0, 2, 4, ... of omega), and records y(t) and the force
 * F(t).  Per test (units: t in s, y, U, a, L0 in mm, F in N):
 *
 *   omega   from the record (fundamental of y is 2 omega),
 *   U       from U^2 = 2 mean((y + L0)^2 - a^2)            (exact for y above)
 *   Y0, F0  means;  second harmonic by least squares on
 *           {1, cos 2k omega t, sin 2k omega t, k = 1..nharm},
 *   in the phase frame psi in which y's second harmonic is Y2 cos 2 psi
 *   with Y2 < 0 (Y2 = -U^2/(4a) to leading order), F's is
 *   F2c cos 2 psi + F2s sin 2 psi (same normalisation, amplitude), and
 *
 *   k_stc = F0/Y0,  k_dyn = F2c/Y2,  h_h = -F2s/Y2,  eta = h_h/k_dyn,
 *
 * i.e. k_dyn (1 + i eta) is the complex stiffness F2/Y2 of the second
 * harmonic (the sign of h_h is the one for which a dissipative element
 * has eta > 0; the force leads the deformation).  Over tests:
 *
 *   k_dyn(U) = A ln U + B,   eta(U) = sum_{i <= deg} e_i U^i
 *
 * by weighted linear least squares (GSL multifit_wlinear, weights
 * 1/sigma^2 from each test's standard errors, which follow from the rms
 * residuals of its harmonic fits: sigma of a cos/sin coefficient =
 * rms sqrt(2/n)), with standard errors (X^T W X)^-1 and the reduced
 * chi^2 of each fit (about 1 when the scatter is the measurement noise).  The coefficients are those of the rubber model's
 * options kdyn_A, kdyn_B, eta0..eta4 (N/mm, mm) and kstc (N/m).
 */
#ifndef ISO_RUBBER_IDENTIFY_H
#define ISO_RUBBER_IDENTIFY_H

#include <stddef.h>
#include "hb.h"
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Result of one test (units above). */
typedef struct
{
  double freq;      /* frequency of u(t), Hz (half that of y)             */
  double U;         /* relative displacement amplitude, mm                */
  double Y0, Y2;    /* mean and second harmonic of y (Y2 < 0), mm         */
  double F0;        /* mean force, N                                       */
  double F2c, F2s;  /* second harmonic of F in the frame of Y2, N          */
  double k_stc;     /* F0/Y0, N/mm                                         */
  double k_dyn;     /* F2c/Y2, N/mm                                        */
  double h_h;       /* -F2s/Y2, N/mm                                       */
  double eta;       /* h_h/k_dyn                                           */
  double sk_dyn;    /* standard error of k_dyn from the residuals, N/mm    */
  double seta;      /* standard error of eta                               */
  double rms_y;     /* rms residual of the harmonic fit of y, mm           */
  double rms_F;     /* rms residual of the harmonic fit of F, N            */
  size_t nsamples;  /* samples used                                        */
} iso_rubber_test;

/* Fit of the laws over tests. */
typedef struct
{
  double A, B;       /* k_dyn = A ln U + B, N/mm                            */
  double sA, sB;     /* their standard errors                               */
  double rms_kdyn;   /* rms residual of k_dyn, N/mm                         */
  double chi2_kdyn;  /* reduced chi^2 of the k_dyn fit                      */
  size_t eta_deg;    /* degree of the eta polynomial (<= 4)                 */
  double eta[5];     /* e_0..e_4 (zero above eta_deg)                       */
  double seta[5];    /* standard errors                                     */
  double rms_eta;    /* rms residual of eta                                 */
  double chi2_eta;   /* reduced chi^2 of the eta fit                        */
  double k_stc;      /* mean k_stc over tests, N/mm                         */
  double sk_stc;     /* its sample standard deviation, N/mm                 */
} iso_rubber_fit;

/* Workspace for records of up to nmax samples and up to nmax tests, with
 * nharm (>= 1) harmonics of 2 omega in the per-test least squares.
 * Returns NULL on error (*status, may be NULL: CONT_EINVAL, CONT_ENOMEM). */
typedef struct iso_rubber_id iso_rubber_id;
iso_rubber_id *iso_rubber_id_alloc (size_t nmax, size_t nharm, int *status);
void iso_rubber_id_free (iso_rubber_id *w); /* NULL-safe */

/* Analyses one test: n samples t[] (s, increasing), y[] (mm), F[] (N);
 * a, L0 the elastomer lengths (mm) of the drive law.  The record should
 * span at least two periods of y.  Fills *res.  Returns CONT_OK,
 * CONT_EINVAL (sizes, non-finite or non-increasing data, no oscillation
 * found), CONT_EGSL (no frequency fits), CONT_ENOCONV (an SVD did not
 * converge). */
int iso_rubber_id_test (iso_rubber_id *w, size_t n, const double t[],
                        const double y[], const double F[], double a,
                        double L0, iso_rubber_test *res);

/* Fits the laws to ntest results (ntest >= 2, and > eta_deg; eta_deg
 * <= 4).  Returns CONT_OK, CONT_EINVAL (also for a U^j or 1/sigma^2 that
 * overflows) or CONT_ENOCONV (an SVD did not converge). */
int iso_rubber_id_fit (iso_rubber_id *w, size_t ntest,
                       const iso_rubber_test tests[], size_t eta_deg,
                       iso_rubber_fit *fit);

#ifdef __cplusplus
}
#endif

#endif /* ISO_RUBBER_IDENTIFY_H */
