/* isolators/analysis/iso_cont.h -- continuation in any model parameter at a
 * fixed frequency, backbone curves (nonlinear modes) and the periodic orbit
 * at one frequency.
 *
 * Part of isocont.  doc/methods.md, "Continuation in a model parameter",
 * "Backbone curves and nonlinear modes" and "Orbits".
 *
 * Continuation in a parameter q (iso_cont_run): the harmonic-balance
 * equations R(X, p(q)) = 0 at a fixed Omega are continued in q by
 * pseudo-arclength (libcont), where p(q) is the parameter vector of the
 * model with
 *   - a dimensionless group: p = p_model with p[i_q] = q;
 *   - a physical parameter: p[1..] = the groups the type's resolve gives
 *     for the model's settings followed by NAME = q (the options must not
 *     change with q);
 * and p[0] = Omega, or, at a fixed physical frequency omega (rad per time
 * unit), p[0] = omega / omega0(q) with omega0 the type's natural frequency
 * at those settings (1 for types without one, e.g. system files).
 * Every point carries its stability and Floquet multipliers; folds in q
 * (dq/ds = 0), branch points, stability changes and the maxima of A1
 * along the branch are located as in iso_frf_trace.
 */
#ifndef ISO_CONT_H
#define ISO_CONT_H

#include <stddef.h>
#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Options of iso_cont_run.  Defaults from iso_cont_params_default(). */
typedef struct
{
  iso_frf_params frf;  /* harmonics, samples, set, stability, steps and
                          point budget as for iso_frf_trace; its Omega
                          range is not used.  The arclength weight of q is
                          frf.cont.lambda_scale / (q1 - q0)              */
  double omega;        /* the fixed Omega (default 1)                    */
  double omega_phys;   /* > 0: the fixed frequency in rad per time unit
                          instead, Omega = omega_phys / omega0(q); 0:
                          use omega (default)                             */
  double q0, q1;       /* range of the parameter, q0 < q1 (finite)       */
} iso_cont_params;

iso_cont_params iso_cont_params_default (void);

/* Result of iso_cont_run.  Owned arrays; free with iso_cont_result_free. */
typedef struct
{
  iso_frf_result *branch; /* the points and their marks, as a trace of
                             iso_frf_trace but with the PARAMETER q in
                             place of Omega: branch->omega[i] is q at point
                             i, the marks (folds: dq/ds = 0, maxima of A1,
                             bifurcations) and the unstable intervals are in
                             q; status, message, time_s, nfev as there    */
  double *Omega;          /* Omega of every point (npoints values)         */
  size_t nmu;             /* multipliers per point (2 ndof; 0 without
                             stability)                                    */
  double *mu_re, *mu_im;  /* npoints * nmu Floquet multipliers (NULL when
                             nmu = 0), point i at [i nmu ...], sorted as
                             the stability method returns them            */
  size_t nt;              /* AFT samples per period of the plan used      */
  unsigned flags;         /* its harmonic set, HB_ALL or HB_ODD           */
  char param[32];         /* the parameter's name (an alias resolved)     */
  int physical;           /* 1: a physical parameter (groups resolved)    */
} iso_cont_result;

void iso_cont_result_free (iso_cont_result *r); /* NULL-safe */

/* Continues the periodic response of the built model m (borrowed) in its
 * parameter 'param' (a group, a physical parameter, or an alias of one)
 * from q0 to q1 with options par (NULL: defaults, which have q0 = q1 = 0
 * and so are invalid).  The start at q0 is found by Newton from the
 * static equilibrium, else by continuation in the excitation level
 * (iso_frf_start_level).  The trace ends when q leaves [q0, q1] (through
 * any number of folds), the point budget is spent, or the corrector
 * fails; the points so far are kept.  *res receives a new result (NULL
 * only on bad arguments or no memory).  Returns CONT_OK when q reached
 * q1 or returned below q0, else ISO_EUNKNOWN (no such parameter),
 * ISO_EPARAM (an option, or Omega, is not a continuation parameter;
 * resolve fails at q0), CONT_EINVAL (bad range or options), or why the
 * trace stopped (message in (*res)->branch->message). */
int iso_cont_run (const iso_model *m, const char *param,
                  const iso_cont_params *par, iso_frf_progress_fn progress,
                  void *data, iso_cont_result **res);

/* ---- Backbone curves and nonlinear modes (iso_backbone_run) -------------
 *
 * The extended periodic motion concept (doc/methods.md, "Backbone curves
 * and nonlinear modes"): the free oscillation of the model with its
 * excitation removed and a negative mass-proportional damping -xi M q'
 * that cancels the dissipation,
 *     M q'' + (C - xi M) q' + K q + f_nl(q, q') = 0,
 * is balanced on the harmonics of its unknown frequency Omega, with the
 * phase fixed by b_1 = 0 and the amplitude a_1 = a of the first-harmonic
 * cosine of one DOF; (X, Omega, xi) are continued in a.  For a
 * conservative system xi = 0 and the branch is the backbone of the
 * undamped free oscillation; otherwise the modal damping ratio is
 *     D = xi / (2 Omega)
 * (for a linear viscous system with C = 2 zeta M, D = zeta).  The branch
 * starts at a0 on mode N of the linearisation at rest (K + df/dq at q = 0,
 * M; at amplitude a0 when the stiffness at rest is not positive, e.g. an
 * exact QZS spring).  The excitation is removed by dropping the system's excitation
 * callback; base-excited models are treated in their relative
 * coordinate. */

/* Options of iso_backbone_run.  Defaults from iso_backbone_params_default. */
typedef struct
{
  size_t nh;         /* highest harmonic (default 7)                       */
  size_t nt;         /* AFT samples (0: as iso_frf)                        */
  int flags;         /* HB_ALL, HB_ODD or -1: what the model needs         */
  size_t mode;       /* mode N >= 1 of the linearisation (default 1)       */
  size_t dof;        /* DOF whose first harmonic is the amplitude (0)      */
  double a0, a1;     /* amplitude range, 0 < a0 < a1, in the DOF's units
                        (default 0.01, 1)                                  */
  cont_params cont;  /* steps (ds 0.02, ds_max 0.1), point budget (2000)  */
} iso_backbone_params;

iso_backbone_params iso_backbone_params_default (void);

/* Result: npoints entries per array (owned; iso_backbone_result_free). */
typedef struct
{
  size_t npoints;
  double *Omega;         /* frequency of the free oscillation               */
  double *amp;           /* a = first-harmonic amplitude of the DOF          */
  double *A1;            /* amp normalised as iso_output.A1: divided by Zhat
                            for base-excited built-in models                 */
  double *xmax;          /* max |q_dof| over the period, normalised as A1   */
  double *xi;            /* the negative damping coefficient                */
  double *damping_ratio; /* xi / (2 Omega)                                  */
  double omega_lin;      /* the linearised natural frequency of the mode
                            (at rest, or at a0 without stiffness at rest) */
  int status;            /* CONT_OK: a1 reached, else why it stopped        */
  char message[256];
  double time_s;
  size_t nfev, njev;
} iso_backbone_result;

void iso_backbone_result_free (iso_backbone_result *r); /* NULL-safe */

/* The nonlinear mode of the built model m (borrowed) with options par
 * (NULL: defaults).  *res receives a new result (NULL only on bad
 * arguments or no memory).  Returns CONT_OK when the amplitude reached
 * a1, CONT_EINVAL (bad options, a mode or DOF beyond the model's),
 * ISO_EPARAM (the mode has no positive stiffness at rest), or why the
 * continuation stopped (message in the result; the points so far kept). */
int iso_backbone_run (const iso_model *m, const iso_backbone_params *par,
                      iso_backbone_result **res);

/* ---- Floquet multipliers of an FRF (iso_frf_multipliers) --------------- */

/* The Floquet multipliers mu = exp(lambda T) of every point of the trace
 * r of model m, traced with options par (r must hold the coefficients X;
 * the stability method of par, Hill when it has none): *nmu = 2 ndof per
 * point, *mu_re and *mu_im newly allocated npoints * nmu values (point i
 * at [i nmu ...]; free them), NaN at a point where the method fails.
 * Returns CONT_OK, CONT_EINVAL (no coefficients), CONT_ENOTSUP or
 * CONT_ENOMEM. */
int iso_frf_multipliers (const iso_model *m, const iso_frf_params *par,
                         const iso_frf_result *r, size_t *nmu,
                         double **mu_re, double **mu_im);

/* ---- Orbits at one frequency (iso_orbit_find, iso_orbit_time) ----------
 *
 * Every periodic solution of the FRF at one Omega: the complete FRF over
 * the range of par (iso_frf_cover, coefficients kept) is cut at Omega =
 * omega between consecutive points of a part, each cut is polished by
 * Newton at that Omega and duplicates are dropped; then each solution is
 * reconstructed over one period from its harmonics,
 *     q_i(theta) = X_0,i + sum_k a_k,i cos k theta + b_k,i sin k theta,
 * with its velocity dq/dtau = Omega dq/dtheta and the nonlinear force of
 * every DOF, f_nl(theta) (time-domain force and the synthesis of any
 * frequency-domain term; hysteretic elements run over the period). */

/* The solutions at one Omega, sorted by A1 (smallest first). */
typedef struct
{
  size_t nsol;       /* solutions found                                   */
  size_t n;          /* HB coefficients per solution                      */
  size_t nh;         /* harmonics and set of their layout                 */
  unsigned flags;
  double omega;
  double *X;         /* nsol * n coefficients                             */
  double *A1, *xmax; /* nsol outputs (iso_output)                         */
  int *stable;       /* nsol: 1, 0, -1 (not computed)                     */
  size_t np;
  double *p;         /* the parameter vector (p[0] = omega)               */
  int status;        /* CONT_OK or why the FRF was incomplete             */
  char message[256];
} iso_orbit_set;

void iso_orbit_set_free (iso_orbit_set *s); /* NULL-safe */

/* The periodic solutions of the built model m at omega (inside the range
 * of par, which needs omega_start < omega < omega_end; store_coeffs is
 * forced on).  *res receives the set (NULL only on bad arguments or no
 * memory); an FRF that did not cover its range still gives the solutions
 * on the parts traced (status says why).  Returns CONT_OK, CONT_EINVAL or
 * the FRF's status. */
int iso_orbit_find (const iso_model *m, const iso_frf_params *par,
                    double omega, iso_orbit_set **res);

/* One period of a solution: nt samples, arrays [j ndof + i]. */
typedef struct
{
  size_t nt, ndof;
  double *theta;     /* nt phases 2 pi j / nt                             */
  double *t;         /* nt dimensionless times theta / Omega              */
  double *q, *v, *f; /* displacement, velocity dq/dtau, nonlinear force   */
} iso_orbit_time;

void iso_orbit_time_free (iso_orbit_time *o); /* NULL-safe */

/* Solution k of s reconstructed at nt samples (nt >= 2 nh + 1; 0: 256).
 * *out receives it.  Returns CONT_OK, CONT_EINVAL or the force callback's
 * error. */
int iso_orbit_time_of (const iso_model *m, const iso_orbit_set *s, size_t k,
                       size_t nt, iso_orbit_time **out);

#ifdef __cplusplus
}
#endif

#endif /* ISO_CONT_H */
