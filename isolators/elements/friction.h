/* isolators/elements/friction.h -- internal: dry-friction elements shared by the
 * friction1 and friction2 isolators (SPEC §5.4, §5.5).  Not installed.
 *
 * Part of isocont.  Both isolators contain a spring g(e) in series with a
 * Coulomb slider of slip force Fs (dimensionless, SPEC §0):
 *
 *   u = e + s,   stick: s' = 0, |g(e)| < Fs;   slip: g(e) = Fs sgn(s').
 *
 * g is odd and strictly increasing (non-bistable parameters), so the
 * stick/slip condition |g(e)| <= Fs is |e| <= y with the yield deflection
 * y = g^-1(Fs), and e is the elastic-perfectly-plastic (stop, Prandtl)
 * operator of u with threshold y.  The element force is f = g(e):
 *   friction2 (Jenkins element):  g(e) = kappa e,        y = Fs / kappa;
 *   friction1 (QZS spring):       g(e) = e + gamma (1 - delta / sqrt(e^2
 *                                  + 1)) e,              y by Newton.
 *
 * Hysteretic AFT (fric_aft): the trigonometric polynomial u(theta) is
 * known at nt equidistant samples with its derivative; between samples it
 * is interpolated by the cubic Hermite polynomial (error O(h^4)), so that
 * stick onsets (extrema of u) and slip onsets (|e| = y) are located inside
 * the sample intervals.  The element is run over two periods from a stuck
 * start with a centred slider (s = 0, e = u clamped to [-y, y]) and the
 * second (steady) period is returned.  Each slip onset is a kink of f
 * (jump J of df/dtheta); the trapezoidal DFT of a function with a kink at
 * theta* = theta_j + alpha h errs by -J h^2 B2(alpha)/2 w(theta*) for any
 * smooth weight w (Euler-Maclaurin, B2(x) = x^2 - x + 1/6), so the samples
 * j and j + 1 receive the correction (h J B2(alpha)/2) (1 - alpha, alpha)
 * and the projection is exact to O(h^3).  The Jacobian is exact: f_j
 * depends on u_j and on u (and u') at the samples around the last stick
 * onset, and the corrections on the samples of their kink intervals.
 *
 * Describing functions (fric_df, hslds_df): first-harmonic coefficients of
 * the force for u = U sin psi, f ~ P(U) sin psi + Q(U) cos psi.
 *
 * Hybrid time integration (fric_td_steady): GSL odeiv2 rk8pd with the
 * stick/slip transitions located as events (|f| - Fs through zero while
 * stuck, slip velocity s' = u' through zero while slipping).
 */
#ifndef ISO_FRICTION_H
#define ISO_FRICTION_H

#include <stddef.h>
#include "hb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Kind of series spring. */
enum
{
  FRIC_LINEAR = 0, /* g(e) = k e                                     */
  FRIC_QZS = 1     /* g(e) = e + gamma (1 - delta / sqrt(e^2 + 1)) e */
};

/* Modes of the element. */
enum
{
  FRIC_STUCK = 0,
  FRIC_SLIP_POS = 1, /* slipping with s' > 0, f = +Fs */
  FRIC_SLIP_NEG = 2  /* slipping with s' < 0, f = -Fs */
};

/* A spring-slider element (plain data). */
typedef struct
{
  int kind;      /* FRIC_LINEAR or FRIC_QZS                        */
  double k;      /* FRIC_LINEAR: spring stiffness (kappa)          */
  double gamma;  /* FRIC_QZS: stiffness ratio                      */
  double delta;  /* FRIC_QZS: L0 / a                               */
  double fs;     /* slip force (> 0)                               */
  double y;      /* yield deflection g^-1(fs), set by fric_elem_init */
} fric_elem;

/* Fills el and computes y = g^-1(fs).  Returns 0, or 1 if the parameters
 * are outside the domain (k <= 0, fs <= 0, non-monotone g, NaN). */
int fric_elem_init (fric_elem *el, int kind, double k, double gamma,
                    double delta, double fs);

/* g(e) and, if dg != NULL, g'(e). */
double fric_g (const fric_elem *el, double e, double *dg);

/* Hysteretic AFT of the element over one steady period (see above).
 * Inputs: nt >= 4 samples u[j] = u(theta_j), theta_j = 2 pi j / nt, and
 * ud[j] with du/dtheta(theta_j) = ud_scale * ud[j] (pass the samples of
 * du/dtau and ud_scale = 1/Omega).  Output f[j] (overwritten).  If df_du
 * != NULL, df_du and df_dud (nt*nt row-major, d f_j / d u_l and d f_j /
 * d ud_l) are ADDED to (the caller zeroes them).  If mode0/e0 are
 * non-NULL they receive the steady mode and deflection at theta = 0.
 * 'correct' = 0 disables the kink correction (for tests).  Returns 0. */
int fric_aft (const fric_elem *el, size_t nt, const double u[],
              const double ud[], double ud_scale, int correct, double f[],
              double df_du[], double df_dud[], int *mode0, double *e0);

/* Describing function of the element for u = U sin psi (U >= 0): P, Q and
 * their derivatives dP/dU, dQ/dU (any may be NULL).  Stuck (U <= y): Q = 0,
 * P = (4/pi) int_0^{pi/2} g(U sin psi) sin psi dpsi; stick-slip (U > y):
 * Q = (4 Fs / pi)(1 - y/U), and with sin psi1 = 1 - 2y/U,
 * psi1 = pi - asin(1 - 2y/U) (SPEC §12, eqs. 3-42/3-105),
 * P = (2/pi)[int_{pi/2}^{psi1} g(y - U + U sin psi) sin psi dpsi
 *            - Fs cos psi1];
 * linear g = k e: P = (k U/pi)(th - sin th cos th), cos th = 1 - 2y/U
 * (eq. 3-120 corrected).  QZS g: the stuck P in closed form (elliptic
 * integrals, see hslds_df), the stick-slip integral by 48-point
 * Gauss-Legendre quadrature of a smooth integrand.  Returns 0. */
int fric_df (const fric_elem *el, double U, double *P, double *Q,
             double *dP, double *dQ);

/* First-harmonic coefficient of f_s(u) = gamma (1 - delta/sqrt(u^2 + 1)) u
 * for u = U sin psi:  P = (1/pi) int_0^{2 pi} f_s(U sin psi) sin psi dpsi
 *   = gamma U + (4 gamma delta / pi) [K(k)/(U sqrt(1 + U^2))
 *                                     - sqrt(1 + U^2) E(k)/U],
 * k = U / sqrt(1 + U^2) (eq. 3-116 with the modulus as argument, SPEC §12),
 * and dP/dU (may be NULL).  Gauss-Legendre for U < 0.05 (cancellation). */
int hslds_df (double gamma, double delta, double U, double *P, double *dP);

/* A friction isolator in dimensionless form (SPEC §5.4, §5.5):
 *   u'' + 2 xi u' + klin u + f_s(u) + g(e) = Omega^2 Zhat sin(Omega tau),
 * f_s = gamma_s (1 - delta_s / sqrt(u^2 + 1)) u if has_s, else 0. */
typedef struct
{
  double xi, klin;
  int has_s;
  double gamma_s, delta_s;
  fric_elem el;
  double Zhat;
} fric_sys;

/* Options of the hybrid time integration. */
typedef struct
{
  double epsabs, epsrel;  /* odeiv2 tolerances                       */
  size_t min_periods;     /* always integrated                       */
  size_t max_periods;     /* CONT_EMAXITER beyond                    */
  double steady_tol;      /* period-to-period change of (u, u', e)   */
  double event_tol;       /* event location tolerance in tau         */
} fric_td_params;

/* Defaults: 1e-12, 1e-11, 5, 4000, 1e-9, 1e-13. */
fric_td_params fric_td_params_default (void);

/* Hybrid stick/slip integration of S at Omega from the state y = (u, u',
 * s) at tau = 0 (updated in place to the state after the last period) to a
 * periodic steady state; then one period is sampled at the nt phases of hp
 * and projected onto its harmonics into X.  *periods (may be NULL)
 * receives the number of periods.  Returns CONT_OK, CONT_EMAXITER (not
 * steady; X holds the last period), CONT_EGSL, CONT_ENOMEM or
 * CONT_EINVAL. */
int fric_td_steady (const fric_sys *S, double Omega, double y[3],
                    const hb_plan *hp, const fric_td_params *par, double X[],
                    size_t *periods);

/* Initial state (u, u', s) at tau = 0 of the harmonic-balance solution X
 * on hp at Omega: u, u' from the series, s = u - e with e the steady
 * element deflection at theta = 0 (fric_aft).  Returns CONT_OK or
 * CONT_ENOMEM / CONT_EINVAL. */
int fric_state_from_hb (const fric_sys *S, double Omega, const hb_plan *hp,
                        const double X[], double y[3]);

#ifdef __cplusplus
}
#endif

#endif /* ISO_FRICTION_H */
