/* libcont/hb.h -- multi-harmonic balance with alternating frequency-time.
 *
 * Part of isocont.  An n-DOF second-order system in dimensionless time tau
 *
 *     M q'' + C q' + K q + f_nl(theta, q, q'; p) + F_fd[X] = f_ex(theta; p),
 *     theta = omega tau,  period 2 pi in theta,
 *
 * is discretised on a set of harmonics.  Coefficient layout (used
 * everywhere in isocont, documented only here): the unknown vector X is
 * made of blocks of ndof values,
 *
 *     block 0            : mean (harmonic 0)       -- only if harmonic 0 is in the set
 *     then, for each harmonic k of the set in increasing order (k >= 1):
 *       block "k cos"    : a_k, coefficient of cos(k theta), one per DOF
 *       block "k sin"    : b_k, coefficient of sin(k theta), one per DOF
 *
 *     q_i(theta) = X[i] + sum_k (a_k,i cos k theta + b_k,i sin k theta).
 *
 * HB_ALL uses harmonics 0..nh, HB_ODD uses 1, 3, 5, ... <= nh (no mean;
 * valid only for systems odd under q -> -q, theta -> theta + pi).
 *
 * Residual (doc/methods.md):  R(X, p) = S(omega) X + F_nl(X) + F_fd(X) - F_ex,
 *   harmonic 0 block: K X_0;   harmonic k blocks (cos, sin):
 *     [[K - (k w)^2 M,  k w C], [-k w C, K - (k w)^2 M]] [a_k; b_k].
 * F_nl is the projection of f_nl evaluated at nt equidistant samples
 * theta_j = 2 pi j / nt (AFT); its Jacobian follows by the chain rule
 *   dF/dX = E^T diag(df/dq) E + E^T diag(df/dq') E D(omega),
 * or finite differences when the model gives no derivatives.
 *
 * Thread safety: a plan and a model are used by one thread at a time;
 * separate objects are independent (no global state).
 */
#ifndef HB_H
#define HB_H

#include <stddef.h>
#include "cont.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Harmonic sets (hb_plan_alloc flags). */
enum
{
  HB_ALL = 0, /* harmonics 0, 1, ..., nh  */
  HB_ODD = 1  /* harmonics 1, 3, ..., <= nh */
};

/* Block kinds for hb_plan_index. */
enum
{
  HB_MEAN = 0,
  HB_COS = 1,
  HB_SIN = 2
};

/* How the time-domain force supplies derivatives (hb_system.force_jac). */
enum
{
  HB_JAC_NONE = 0,  /* no derivatives: the engine uses finite differences */
  HB_JAC_LOCAL = 1, /* pointwise: df(theta_j)/dq(theta_j), ndof x ndof per
                       sample: df_dq[(j*ndof + i)*ndof + l]             */
  HB_JAC_DENSE = 2  /* history-dependent (hysteresis): every sample on every
                       sample, (nt*ndof)^2 row-major:
                       df_dq[(j*ndof + i)*(nt*ndof) + l*ndof + m]
                       = d f_i(theta_j) / d q_m(theta_l)                */
};

/* ---- The plan: transforms built once -------------------------------- */
typedef struct hb_plan hb_plan;

/* Allocates a plan for ndof DOFs, harmonics up to nh (nh >= 1), nt time
 * samples per period (nt >= 2 nh + 1; nt = 0 picks the alias-free default
 * for cubic terms, the next power of two >= 4 nh + 1, at least 16) and
 * flags HB_ALL or HB_ODD.  Returns NULL on error (*status says why). */
hb_plan *hb_plan_alloc (size_t ndof, size_t nh, size_t nt, unsigned flags,
                        int *status);
void hb_plan_free (hb_plan *hp); /* NULL-safe */

size_t hb_plan_size (const hb_plan *hp);   /* n = ndof * nblocks          */
size_t hb_plan_ndof (const hb_plan *hp);
size_t hb_plan_nh (const hb_plan *hp);     /* highest harmonic            */
size_t hb_plan_nt (const hb_plan *hp);
unsigned hb_plan_flags (const hb_plan *hp);
size_t hb_plan_nharm (const hb_plan *hp);  /* harmonics in the set        */
size_t hb_plan_harmonic (const hb_plan *hp, size_t j); /* j-th harmonic k  */

/* Index in X of (harmonic k, kind HB_MEAN/HB_COS/HB_SIN, DOF i), or
 * (size_t) -1 if that coefficient is not in the set. */
size_t hb_plan_index (const hb_plan *hp, size_t k, int kind, size_t dof);

/* Synthesis at the nt samples: q[j*ndof + i] = q_i(theta_j) and, if
 * dq != NULL, dq[j*ndof + i] = d q_i / d theta (multiply by omega for
 * d/dtau).  Returns CONT_OK or CONT_EINVAL. */
int hb_to_time (const hb_plan *hp, const double X[], double q[], double dq[]);

/* Projection of samples f[j*ndof + i] onto the set (discrete Fourier
 * coefficients in the layout above). */
int hb_from_time (const hb_plan *hp, const double f[], double F[]);

/* Evaluates the series at one phase theta: q[i] and (if non-NULL) dq[i] =
 * d q_i / d theta. */
int hb_eval (const hb_plan *hp, const double X[], double theta, double q[],
             double dq[]);

/* ---- The system ----------------------------------------------------- */

/* Linear part: fills M, C, K (ndof*ndof row-major, zeroed by the engine
 * beforehand) for parameters p.  Same 0 / > 0 / < 0 return rule as
 * cont_residual_fn. */
typedef int (*hb_mck_fn) (size_t ndof, size_t np, const double p[],
                          double M[], double C[], double K[], void *params);

/* Nonlinear time-domain force at all nt samples of one period at once
 * (so hysteretic elements can run over the period).  q, qd are
 * q(theta_j) and dq/dtau(theta_j), both [j*ndof + i]; theta[j] the phases.
 * Fills f[j*ndof + i].  If df_dq != NULL, also fills df_dq and df_dqd in
 * the layout of hb_system.force_jac (df_dqd may be left zero for forces
 * independent of velocity).  Same return rule as cont_residual_fn. */
typedef int (*hb_force_fn) (size_t ndof, size_t nt, const double theta[],
                            const double q[], const double qd[], size_t np,
                            const double p[], double f[], double df_dq[],
                            double df_dqd[], void *params);

/* Nonlinear frequency-domain term F_fd(X, omega; p), n values in the
 * layout of hp, and, if dF_dX != NULL, its n*n Jacobian.  Used by models
 * whose nonlinearity is known in closed form per harmonic (describing
 * functions, amplitude-dependent properties). */
typedef int (*hb_fdres_fn) (const hb_plan *hp, const double X[],
                            double omega, size_t np, const double p[],
                            double F[], double dF_dX[], void *params);

/* Excitation coefficients F_ex (n values in the layout of hp, zeroed by
 * the engine beforehand) at frequency omega. */
typedef int (*hb_excite_fn) (const hb_plan *hp, double omega, size_t np,
                             const double p[], double Fex[], void *params);

/* Optional model-specific velocity terms of the Hill matrix D1: adds
 * them to D1 (nf*nf row-major, nf = hb_plan_size (hpf)), which already
 * holds I (x) C + Galerkin(df/dq') + 2 omega (D (x) M), at the solution X
 * given on the full harmonic set hpf (hb_model_full_plan; HB_ODD
 * solutions embedded with zero even harmonics), frequency omega and
 * parameters p.  For frequency-domain terms F_fd that stand for a
 * velocity dependence the time-domain force cannot express, e.g. a loss
 * matrix i sgn(omega) Hs on harmonic k >= 1, which Hill's method must
 * see as the equivalent viscous matrix Hs / (|k| |omega|) on the cos and
 * sin blocks of harmonic k (then J contains that matrix times i k omega,
 * i.e. the F_fd Jacobian; the term i Hs sgn(k) in J alone has exponents
 * with Re s > 0).  Same 0 / > 0 / < 0 return rule as cont_residual_fn. */
typedef int (*hb_hill_fn) (const hb_plan *hpf, const double X[],
                           double omega, size_t np, const double p[],
                           double D1[], void *params);

/* A second-order system.  All pointers borrowed.  Users zero-initialise
 * it (memset or = { 0 }) and set the members they need, so members added
 * at the end stay optional. */
typedef struct
{
  size_t ndof;
  size_t np;                 /* parameters p[0..np-1]                     */
  size_t iomega;             /* index of the frequency omega in p         */
  hb_mck_fn mck;             /* required                                  */
  hb_force_fn force;         /* optional (NULL: no time-domain force)     */
  unsigned force_jac;        /* HB_JAC_NONE / LOCAL / DENSE               */
  hb_fdres_fn fdres;         /* optional (NULL: none)                     */
  int fdres_jac;             /* 1 if fdres fills dF_dX                    */
  hb_excite_fn excite;       /* optional (NULL: autonomous/unforced)      */
  const char *const *pnames; /* optional: np names                        */
  void *params;              /* passed to every callback                  */
  hb_hill_fn hill_d1;        /* optional (NULL: none): extra D1 terms of
                                hb_model_hill_matrices                    */
} hb_system;

/* ---- The harmonic-balance model ------------------------------------- */
typedef struct hb_model hb_model;

/* Allocates the HBM discretisation of sys (copied; sys->params borrowed)
 * on a new plan (nh, nt, flags as for hb_plan_alloc).  Scratch for
 * residuals, Jacobians and Hill matrices lives here.  Returns NULL on
 * error (*status says why). */
hb_model *hb_model_alloc (const hb_system *sys, size_t nh, size_t nt,
                          unsigned flags, int *status);
void hb_model_free (hb_model *hm); /* NULL-safe */

const hb_plan *hb_model_plan (const hb_model *hm);
const hb_system *hb_model_system (const hb_model *hm);

/* R(X, p), n values (n = hb_plan_size).  Returns the callbacks' status. */
int hb_model_residual (hb_model *hm, const double X[], const double p[],
                       double R[]);

/* dR/dX (n*n row-major) and, if dR_dp != NULL, dR/dp[ip] (central
 * differences for parameters; analytic chain rule or finite differences
 * for X as the system allows). */
int hb_model_jacobian (hb_model *hm, const double X[], const double p[],
                       size_t ip, double J[], double dR_dp[]);

/* Hill matrices of doc/methods.md at (X, p) on the FULL harmonic set 0..nh (for
 * HB_ODD plans, X is embedded with zero even harmonics): J = dR/dX,
 * D1 = I (x) C + Galerkin(df/dq') + 2 omega (D (x) M) [+ the terms of
 * sys->hill_d1], D2 = I (x) M, each nf*nf with nf = ndof (2 nh + 1).  *nf receives nf.  The matrices are
 * views into model storage valid until the next call. */
int hb_model_hill_matrices (hb_model *hm, const double X[], const double p[],
                            const double **J, const double **D1,
                            const double **D2, size_t *nf);

/* The full-set plan used by hb_model_hill_matrices (the model's own plan
 * for HB_ALL). */
const hb_plan *hb_model_full_plan (const hb_model *hm);

/* Fills m so that libcont continues R(X, p) = 0 of this model; m->params
 * is hm (borrowed).  Stability and user events are left NULL for the
 * caller to set.  Returns CONT_OK or CONT_EINVAL. */
int hb_model_cont (hb_model *hm, cont_model *m);

#ifdef __cplusplus
}
#endif

#endif /* HB_H */
