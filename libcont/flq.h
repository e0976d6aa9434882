/* libcont/flq.h -- Floquet stability of harmonic-balance solutions.
 *
 * Part of isocont.  Hill's method (doc/methods.md, Stability): a perturbation
 * dq(tau) = exp(lambda tau) phi(tau), phi periodic on the full harmonic set
 * 0..nh, gives the quadratic eigenproblem
 *
 *     (J + lambda D1 + lambda^2 D2) phi = 0,
 *
 * J = dR/dX, D1 = I (x) C + Galerkin(df/dq') + 2 omega (D (x) M),
 * D2 = I (x) M (see hb_model_hill_matrices).  It is solved by companion
 * linearisation, [[0, I], [-D2^-1 J, -D2^-1 D1]], with LAPACKE dgeev
 * (eigenvalues only for criterion (a)), giving 2 nf eigenvalues of which
 * 2 ndof are the Floquet exponents, selected by
 *   (a) smallest |Im lambda| (Lazarus & Thomas 2010), or
 *   (b) eigenvectors most concentrated on the central harmonics (Guillot
 *       et al. 2020).
 * Exponents are per unit dimensionless time tau; multipliers are
 * mu = exp(lambda T), T = 2 pi / omega.
 *
 * The monodromy cross-check integrates the variational equations
 *   M Phi'' + (C + df/dq') Phi' + (K + df/dq) Phi = 0
 * along the harmonic-balance orbit over one period with GSL odeiv2.
 */
#ifndef FLQ_H
#define FLQ_H

#include <stddef.h>
#include "cont.h"
#include "hb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Selection criteria (flq_hill 'method'). */
enum
{
  FLQ_IMAG = 1,   /* (a) smallest |Im lambda|                 */
  FLQ_VECTOR = 2, /* (b) eigenvector concentration            */
  FLQ_BOTH = 3    /* both, and compare them                   */
};

/* Result of a stability analysis; arrays are views into the workspace,
 * valid until its next use.  nexp = 2 ndof. */
typedef struct
{
  size_t nexp;
  const double *re, *im;       /* selected exponents (criterion (a) if
                                  computed, else (b)), sorted by Re desc.  */
  const double *re_b, *im_b;   /* criterion (b), if computed, else NULL    */
  const double *mu_re, *mu_im; /* multipliers exp(lambda T) of re/im      */
  int disagree;                /* 1 if (a) and (b) selected different sets */
  int nunstable;               /* exponents with Re > tol                  */
  double max_re;               /* largest real part                        */
} flq_result;

typedef struct flq_workspace flq_workspace;

/* Workspace for systems with ndof DOFs on harmonics 0..nh (full set).
 * Returns NULL on error (*status says why). */
flq_workspace *flq_workspace_alloc (size_t ndof, size_t nh, int *status);
void flq_workspace_free (flq_workspace *w); /* NULL-safe */

/* Hill's method.  J, D1, D2 are nf*nf (nf = ndof (2 nh + 1)) on the full
 * plan hp (from hb_model_hill_matrices), omega the frequency, method a mask
 * of FLQ_IMAG / FLQ_VECTOR, tol the threshold on Re lambda for
 * instability.  Fills *res.  Returns CONT_OK, CONT_ESING (D2 singular),
 * CONT_ENAN (a non-finite entry, also one from D2^-1 [J D1] overflowing:
 * LAPACK never sees it), CONT_ELAPACK, CONT_EINVAL. */
int flq_hill (flq_workspace *w, const hb_plan *hp, const double J[],
              const double D1[], const double D2[], double omega,
              unsigned method, double tol, flq_result *res);

/* Convenience: Hill stability of the HB solution (X, p) of hm (builds the
 * Hill matrices and calls flq_hill). */
int flq_hill_model (flq_workspace *w, hb_model *hm, const double X[],
                    const double p[], unsigned method, double tol,
                    flq_result *res);

/* Monodromy cross-check: integrates the variational equations along the
 * orbit X of hm over one period (GSL odeiv2 rk8pd, relative tolerance
 * eps) and returns the 2 ndof multipliers and exponents lambda = log(mu)/T
 * (principal branch) in *res.  Requires a time-domain force with
 * HB_JAC_LOCAL derivatives, or no force (CONT_ENOTSUP otherwise). */
int flq_monodromy (flq_workspace *w, hb_model *hm, const double X[],
                   const double p[], double eps, double tol,
                   flq_result *res);

/* Stability from the variational equation (doc/methods.md, "Stability
 * from the variational equation"): the monodromy matrix Y(T) of
 *   y' = A(tau) y,  A = [[0, I], [-M^-1 (K + df/dq), -M^-1 (C + df/dq')]],
 * linearised on the orbit X of hm, integrated over one period T = 2 pi /
 * omega by fixed-step RK4 with h |lambda(A)| <= 0.8 (a bound on the
 * spectrum of A over the AFT samples sets the step count) and
 * h 2 kb omega <= 0.8 (kb the orbit's highest significant harmonic, so
 * that A's time variation is resolved);
 * the 2 ndof multipliers are the eigenvalues of Y(T), the exponents
 * log(mu) / T (principal branch) in *res.  From 2 DOFs on, the tangent is
 * sampled at the plan's nt AFT samples and interpolated to the RK4 nodes
 * (its trigonometric interpolant); when A(tau) is T/2-periodic (samples
 * half a period apart equal), half a period is integrated and the
 * multipliers are the squares of Y(T/2)'s eigenvalues.  Cost about
 * 32 N ndof^3 flops for N steps, independent of the harmonic count.  Requires a
 * time-domain force with HB_JAC_LOCAL derivatives, or no force
 * (CONT_ENOTSUP otherwise); CONT_EMAXITER if more than 10^6 steps would
 * be needed; CONT_EMODEL if the force fails at a node (flq_cont_stability
 * then falls back to Hill when the failure is recoverable, > 0). */
int flq_variational (flq_workspace *w, hb_model *hm, const double X[],
                     const double p[], double tol, flq_result *res);

/* The RK4 step count flq_variational would use at (X, p), into *nsteps
 * (over half a period when A(tau) is T/2-periodic).  Same returns as
 * flq_variational. */
int flq_variational_steps (flq_workspace *w, hb_model *hm, const double X[],
                           const double p[], size_t *nsteps);

/* flq_ctx.method of the variational method (flq_variational). */
#define FLQ_VARIATIONAL 16

/* Stability callback for cont_model.stability: set m->stability =
 * flq_cont_stability, m->nmu = 2 ndof and m->stab_params to a flq_ctx. */
typedef struct
{
  hb_model *hm;
  flq_workspace *w;
  unsigned method;   /* FLQ_IMAG, FLQ_VECTOR, FLQ_BOTH, 0 = monodromy,
                        FLQ_VARIATIONAL                                 */
  double tol;        /* threshold on Re lambda                           */
  double eps;        /* monodromy integration tolerance                  */
  int disagreements; /* counts points where (a) and (b) disagreed        */
} flq_ctx;

int flq_cont_stability (size_t n, const double x[], size_t np,
                        const double p[], const double dr_dx[],
                        double mu_re[], double mu_im[], int *nunstable,
                        void *ctx);

/* Classifies a change of stability between two sets of m multipliers:
 * CONT_EV_FOLD (real multiplier through +1), CONT_EV_PD (through -1),
 * CONT_EV_NS (complex pair through the unit circle), CONT_EV_STAB if
 * unclear, CONT_EV_NONE if the number outside the unit circle is equal. */
cont_event flq_classify (size_t m, const double mu_re0[],
                         const double mu_im0[], const double mu_re1[],
                         const double mu_im1[], double tol);


/* ---- Run-time checks (doc/methods.md, "Run-time checks") ------------- */

/* The damping trace of Liouville's formula at the HB solution (X, p) of
 * hm: *trace = <tr(M^-1 (C + df/dq'))>, the period average (per unit
 * tau) of the trace of the velocity matrix of the variational equation,
 * sampled at 2 nt phases (at least 64) for a pointwise force with local
 * derivatives (or none).  The exact Floquet multipliers then obey
 * prod mu = exp(-T *trace), T = 2 pi / omega.  Returns CONT_OK,
 * CONT_ENOTSUP (a history-dependent force, a frequency-domain term or
 * extra Hill terms: no such identity), CONT_EINVAL, CONT_EMODEL,
 * CONT_ENAN or CONT_ESING (M singular). */
int flq_damping_trace (flq_workspace *w, hb_model *hm, const double X[],
                       const double p[], double *trace);

/* Liouville check of m multipliers mu (re, im) against the damping trace
 * (flq_damping_trace) at frequency omega:
 *   defect = |sum log mu_i + T trace| / (1 + max(sum |log|mu_i||, |T trace|)),
 * the complex logarithm (its imaginary part, the argument of the
 * product, must vanish: the product is real and positive).  *defect (may
 * be NULL) receives it.  Returns 1 if defect <= tol, 0 if not (also for a
 * zero or non-finite multiplier), -1 for invalid arguments. */
int flq_check_liouville (size_t m, const double mu_re[], const double mu_im[],
                         double trace, double omega, double tol,
                         double *defect);

/* Structure of m multipliers of a system with ndof DOFs and damping trace
 * 'trace': every complex multiplier has its conjugate in the set (within
 * tol (1 + |mu|)), and with one DOF and trace > 0 no complex pair lies on
 * or outside the unit circle (its |mu|^2 = prod mu = exp(-T trace) < 1:
 * no Neimark-Sacker).  Returns 1 passed, 0 failed, -1 invalid arguments. */
int flq_check_structure (size_t m, const double mu_re[], const double mu_im[],
                         size_t ndof, double trace, double tol);

/* The bifurcation the multiplier closest to the unit circle stands for:
 * complex: CONT_EV_NS; real negative: CONT_EV_PD; real positive:
 * CONT_EV_FOLD if reversal (Omega turns back there), else CONT_EV_BRANCH;
 * CONT_EV_NONE for no or non-finite multipliers. */
cont_event flq_critical_type (size_t m, const double mu_re[],
                              const double mu_im[], int reversal);

/* 1 if the event label ev agrees with the multipliers at the event
 * (flq_critical_type; a fold or branch point needs a real multiplier
 * near +1, a PD one near -1, an NS a complex one), 0 if not; labels
 * other than FOLD, BRANCH, PD and NS are not compared (1). */
int flq_check_event (cont_event ev, size_t m, const double mu_re[],
                     const double mu_im[], int reversal);

#ifdef __cplusplus
}
#endif

#endif /* FLQ_H */
