/* isolators/elements/elements.h -- internal: the nonlinear force laws
 * shared by the isolator models (isolators/models) and the elements of
 * user-defined n-DOF systems (isolators/nsys).  Not installed.
 *
 * Part of isocont.  Dimensionless laws (doc/models.md): the smooth
 * springs and dampers (HSLDS spring, exact or Taylor-truncated;
 * geometric damper; polynomial spring and damper terms), the dry-friction
 * spring-slider element with its hysteretic AFT and describing
 * functions, and the hybrid stick/slip time integrator.  Callers scale
 * the laws to their own units.
 *
 * Smooth laws (smooth.c): pointwise force and analytic derivatives.
 * Contact (contact.c): the unilateral spring with a gap, pointwise and
 * piecewise linear.
 *
 * Dry-friction elements (friction_aft.c, friction_df.c, friction_td.c):
 * the friction1 and friction2 isolators (doc/models.md) and the
 * Jenkins / HSLDS-slider elements of n-DOF systems contain a spring g(e)
 * in series with a Coulomb slider of slip force Fs (dimensionless,
 * doc/models.md, Conventions):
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
 * Hybrid time integration (elem_hybrid, hybrid.c; fric_td_steady,
 * friction_td.c): GSL odeiv2 rk8pd with the stick/slip transitions
 * located as events (|f| - Fs through zero while stuck, slip velocity
 * s' = u' through zero while slipping), period by period to a steady
 * state.
 */
#ifndef ISO_ELEMENTS_H
#define ISO_ELEMENTS_H

#include <stddef.h>
#include "hb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Smooth laws (smooth.c) ----------------------------------------- */

/* Largest Taylor order of the HSLDS spring. */
#define ELEM_TAYLOR_MAX 15

/* x^p for an integer p >= 0 by repeated squaring (x^0 = 1). */
double elem_ipow (double x, int p);

/* HSLDS spring (doc/models.md "qzs"): two horizontal springs compressed
 * from L0 to a, delta = L0/a, gamma their stiffness ratio, optionally in
 * parallel with the unit vertical spring (lin = 1; lin = 0 without it):
 *   taylor = 0:  g(u) = lin u + gamma (1 - delta / sqrt(u^2 + 1)) u,
 *                g'(u) = lin + gamma (1 - delta / (u^2 + 1)^(3/2));
 *   taylor = n (odd, 1..ELEM_TAYLOR_MAX): the Taylor polynomial of order n
 *                g(u) = lin u + gamma (1 - delta) u
 *                       - gamma delta sum_{j=1}^{(n-1)/2} b_j u^(2j+1),
 *                b_j = binom(-1/2, j) (-1/2, 3/8, -5/16, ...).
 * Returns g(u); *dg = g'(u). */
double elem_hslds (double lin, double gamma, double delta, int taylor,
                   double u, double *dg);

/* The exact HSLDS law without the vertical spring, lin = 0, taylor = 0,
 * evaluated as gamma (1 - delta / r) u, r = sqrt(u^2 + 1) (elem_hslds
 * multiplies by 1 / r): the friction models use this rounding, and their
 * results (the optimum of the README tour) change in the printed digits
 * with the other one.  Returns g(u); *dg = g'(u). */
double elem_hslds_div (double gamma, double delta, double u, double *dg);

/* Geometrically nonlinear damping of the two horizontal dampers
 * (doc/models.md "qzs", xi_h), c the coefficient of each:
 *   f(u, v) = 2 c w(u) v,   w(u) = u^2 / (1 + u^2),
 * with v = u'.  Returns f; *dfu = df/du = 2 c v 2u / (1 + u^2)^2 and
 * *dfv = df/dv = 2 c w (either may be NULL). */
double elem_geom_damper (double c, double u, double v, double *dfu,
                         double *dfv);

/* One term c r^p of a polynomial spring (p >= 0).  Returns c r^p; *df =
 * c p r^(p-1) (0 for p = 0). */
double elem_poly_spring_term (double c, int p, double r, double *df);

/* One term of a polynomial damper in the velocity v (p >= 0):
 *   sgn_powers = 1:  c |v|^(p-1) v  (p = 0: c sgn(v), derivative 0),
 *   sgn_powers = 0:  c v^p.
 * Returns the term; *df = its derivative in v. */
double elem_poly_damper_term (double c, int p, int sgn_powers, double v,
                              double *df);

/* ---- Contact (contact.c) ----------------------------------------- */

/* Sides of a contact element. */
enum
{
  ELEM_CONTACT_BOTH = 0, /* stops at r = gap and at r = -gap */
  ELEM_CONTACT_POS = 1,  /* a stop at r = gap only           */
  ELEM_CONTACT_NEG = 2   /* a stop at r = -gap only          */
};

/* Unilateral spring with a gap (doc/models.md, "Contact"): with the
 * penetration d = r - gap (r > gap, sides BOTH or POS) or d = r + gap
 * (r < -gap, sides BOTH or NEG),
 *   f = k d + c v  in contact,   f = 0  otherwise,
 * v = r' (Kelvin-Voigt penalty; at the release the damping term may pull
 * briefly).  Returns f; *dfr = k or 0, *dfv = c or 0 (either may be
 * NULL). */
double elem_contact (double k, double c, double gap, int sides, double r,
                     double v, double *dfr, double *dfv);

/* ---- Dry-friction elements (friction_aft.c) ------------------------- */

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

/* A projection of the AFT Jacobian onto nc directions z_c (plain data,
 * borrowed arrays): the sample Jacobian d f_j / d u_l, d f_j / d ud_l of
 * fric_aft is never formed; instead its rows are ADDED, projected, to
 *   g[j*nc + c] += sum_l (d f_j / d u_l) bu[l*nc + c]
 *                        + (d f_j / d ud_l) bd[l*nc + c],
 * with bu[l*nc + c] = d u_l / d z_c and bd[l*nc + c] = d ud_l / d z_c
 * (either may be NULL: zero).  Row j of the sample Jacobian has a few
 * nonzeros only (the sample itself, the four Hermite data of the cell of
 * the last stick onset, those of a kink cell next to it), so the cost is
 * O(nt nc) instead of the O(nt^2 nc) of a dense product.  For harmonic
 * coefficients z (u = E z, ud = Omega dE z): bu = E, bd = Omega dE; for
 * the Galerkin matrix of the velocity dependence: bu = NULL, bd = E. */
typedef struct
{
  size_t nc;        /* directions                          */
  const double *bu; /* nt*nc or NULL                        */
  const double *bd; /* nt*nc or NULL                        */
  double *g;        /* nt*nc, added to                      */
} fric_proj;

/* fric_aft with the Jacobian delivered through npr projections pr
 * (NULL or npr = 0: none) instead of dense nt*nt matrices; f, mode0, e0
 * and the arithmetic of the force are those of fric_aft.  Returns 0. */
int fric_aft_proj (const fric_elem *el, size_t nt, const double u[],
                   const double ud[], double ud_scale, int correct,
                   double f[], const fric_proj pr[], size_t npr, int *mode0,
                   double *e0);

/* ---- Describing functions (friction_df.c) --------------------------- */

/* Points of the Gauss-Legendre rule of the describing functions. */
#define ELEM_GL_N 48

/* The ELEM_GL_N-point Gauss-Legendre rule on [-1, 1], nodes in increasing
 * order (plain data, built once by elem_gl_init and kept by the caller,
 * e.g. in its model data). */
typedef struct
{
  double x[ELEM_GL_N], w[ELEM_GL_N];
} elem_gl;

/* Fills gl: the roots z of the Legendre polynomial P_n (Newton to 1e-15)
 * and the weights 2 / ((1 - z^2) P_n'(z)^2).  Not GSL's
 * gsl_integration_glfixed_table: GSL 2.7 computes the untabulated order
 * 48 to about 1e-11 only (its weights sum to 2 - 6e-12), and with its
 * tabulated order 64 the describing-function FRFs (df=1) of the CLI
 * changed in their printed digits; this rule keeps them. */
void elem_gl_init (elem_gl *gl);

/* Describing function of the element for u = U sin psi (U >= 0): P, Q and
 * their derivatives dP/dU, dQ/dU (any may be NULL).  Stuck (U <= y): Q = 0,
 * P = (4/pi) int_0^{pi/2} g(U sin psi) sin psi dpsi; stick-slip (U > y):
 * Q = (4 Fs / pi)(1 - y/U), and with sin psi1 = 1 - 2y/U,
 * psi1 = pi - asin(1 - 2y/U) (doc/errata.md, eqs. 3-42/3-105),
 * P = (2/pi)[int_{pi/2}^{psi1} g(y - U + U sin psi) sin psi dpsi
 *            - Fs cos psi1];
 * linear g = k e: P = (k U/pi)(th - sin th cos th), cos th = 1 - 2y/U
 * (eq. 3-120 corrected).  QZS g: the stuck P in closed form (elliptic
 * integrals, see hslds_df), the stick-slip integral by the Gauss-Legendre
 * rule gl (a smooth integrand).  Returns 0, or 1 if GSL fails. */
int fric_df (const fric_elem *el, const elem_gl *gl, double U, double *P,
             double *Q, double *dP, double *dQ);

/* First-harmonic coefficient of f_s(u) = gamma (1 - delta/sqrt(u^2 + 1)) u
 * for u = U sin psi:  P = (1/pi) int_0^{2 pi} f_s(U sin psi) sin psi dpsi
 *   = gamma U + (4 gamma delta / pi) [K(k)/(U sqrt(1 + U^2))
 *                                     - sqrt(1 + U^2) E(k)/U],
 * k = U / sqrt(1 + U^2) (eq. 3-116 with the modulus as argument, doc/errata.md),
 * and dP/dU (may be NULL), by the Gauss-Legendre rule gl for dP and for
 * U < 0.05 (cancellation).  Returns 0, or 1 if GSL fails. */
int hslds_df (double gamma, double delta, const elem_gl *gl, double U,
              double *P, double *dP);

/* The H = 1 describing-function residual of a single-DOF plan: with
 * u = a cos theta + b sin theta = U sin(theta + phi), U = hypot(a, b),
 * and total first-harmonic coefficients P(U), Q(U) (psi = theta + phi
 * frame) rotated onto (cos, sin):
 *   F_c = (P a + Q b) / U,   F_s = (P b - Q a) / U,   F_0 = k0 X_0
 * (the mean, if the plan has it, with the stiffness k0), F zero
 * elsewhere; dF_dX (n*n, may be NULL) its exact Jacobian from dP = P'(U),
 * dQ = Q'(U) (at U = 0: dP on the diagonal).  Returns 0. */
int fric_df_residual (const hb_plan *hp, const double X[], double P,
                      double Q, double dP, double dQ, double k0, double F[],
                      double dF_dX[]);

/* ---- Hybrid stick/slip integration (hybrid.c) ----------------------- */

/* Options of the hybrid time integration. */
typedef struct
{
  double epsabs, epsrel;  /* odeiv2 tolerances                       */
  size_t min_periods;     /* always integrated                       */
  size_t max_periods;     /* CONT_EMAXITER beyond                    */
  double steady_tol;      /* period-to-period change of (u, u', e)   */
  double event_tol;       /* event location tolerance in tau         */
  long max_events;        /* CONT_EMAXITER beyond, per advance       */
} fric_td_params;

/* Defaults: 1e-12, 1e-11, 5, 4000, 1e-9, 1e-13, 100000. */
fric_td_params fric_td_params_default (void);

/* A hybrid (piecewise smooth) system y' = rhs(t, y) of dimension dim,
 * smooth while its modes hold.  phi(ctx, t, y) is the largest violation
 * of the current modes (> 0: a mode has ended); at a located event
 * (phi through 0) event(ctx, t, y) switches the mode and may correct y.
 * The steady-state test compares, period to period, every component of
 * y with the scale 1 + |y_i| and the m deflections edef(ctx, t, y, k)
 * with the scales eoff[k] + |e_k|.  All callbacks borrow ctx. */
typedef struct
{
  size_t dim;
  int (*rhs) (double t, const double y[], double dy[], void *ctx);
  double (*phi) (void *ctx, double t, const double y[]);
  void (*event) (void *ctx, double t, double y[]);
  size_t m;
  double (*edef) (void *ctx, double t, const double y[], size_t k);
  const double *eoff;
  void *ctx;
} elem_hybrid_problem;

/* The integrator of one problem (GSL odeiv2 rk8pd, scratch). */
typedef struct elem_hybrid elem_hybrid;

/* Allocates the integrator of pb (copied; its pointers are borrowed) with
 * options par at period T, starting at t = 0.  NULL if out of memory. */
elem_hybrid *elem_hybrid_alloc (const elem_hybrid_problem *pb,
                                const fric_td_params *par, double T);
/* Frees H (NULL: no-op). */
void elem_hybrid_free (elem_hybrid *H);

/* Integrates from y (dim values; updated to the state at the end) period
 * by period until the change per period, extrapolated with the observed
 * contraction rho = d_k / d_{k-1} (remaining transient d rho / (1 - rho)),
 * is below par->steady_tol, or is below 1e-3 steady_tol, or
 * par->max_periods have passed; then one more period is recorded: the
 * first nsamp components of y at the nt phases t0 + T j / nt into
 * samples[j * nsamp + i].  Every event is located by Illinois regula
 * falsi on single rk8pd steps from the step start, to par->event_tol.
 * *steady = 1 if the test passed; *periods the number of periods.
 * Returns CONT_OK, CONT_ENAN (non-finite change), CONT_EGSL, CONT_EMODEL
 * (rhs returned GSL_EBADFUNC) or CONT_EMAXITER (more than
 * par->max_events events in one advance). */
int elem_hybrid_steady (elem_hybrid *H, double y[], size_t nt, size_t nsamp,
                        double samples[], int *steady, size_t *periods);

/* Time reached by H. */
double elem_hybrid_time (const elem_hybrid *H);

/* ---- The single-DOF friction isolator (friction_td.c) --------------- */

/* A friction isolator in dimensionless form (doc/models.md):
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

/* Hybrid stick/slip integration of S at Omega from the state y = (u, u',
 * s) at tau = 0 (updated in place to the state after the last period) to a
 * periodic steady state (elem_hybrid_steady); then one period is sampled
 * at the nt phases of hp and projected onto its harmonics into X.
 * *periods (may be NULL) receives the number of periods.  Returns
 * CONT_OK, CONT_EMAXITER (not steady; X holds the last period),
 * CONT_EGSL, CONT_ENOMEM or CONT_EINVAL. */
int fric_td_steady (const fric_sys *S, double Omega, double y[3],
                    const hb_plan *hp, const fric_td_params *par, double X[],
                    size_t *periods);

/* Initial state (u, u', s) at tau = 0 of the harmonic-balance solution X
 * on hp at Omega: u, u' from the series, s = u - e with e the steady
 * element deflection at theta = 0 (fric_aft).  Returns CONT_OK or
 * CONT_ENOMEM / CONT_EINVAL. */
int fric_state_from_hb (const fric_sys *S, double Omega, const hb_plan *hp,
                        const double X[], double y[3]);

/* The time integration of a friction model: fric_td_steady with the
 * default options from y, or, if y[0] is NaN, from the state of the HB
 * solution X (fric_state_from_hb).  Returns as fric_td_steady. */
int fric_integrate (const fric_sys *S, double Omega, const hb_plan *hp,
                    double y[3], double X[]);

#ifdef __cplusplus
}
#endif

#endif /* ISO_ELEMENTS_H */
