/* isolators/nsys/nsys.h -- user-defined n-DOF systems (system files).
 *
 * Part of isocont (libiso).  An n-DOF system
 *
 *   M q'' + C q' + K q + Hs[q] + sum_e w_e f_e(r_e, r_e', history)
 *       = f_ex(t) + k_b z + c_b z' + Hs_b[z],
 *
 * where q (ndof) are the coordinates named by dof_names, t is time in the
 * units of the file, Omega the excitation frequency in rad per unit time
 * (p[0]; there is no reference frequency: omega0 = 1), and
 *   - C is a matrix or Rayleigh damping alpha M + beta K;
 *   - Hs is an optional hysteretic (structural, loss) matrix: on every
 *     harmonic k >= 1 it acts as i Hs sgn(k Omega) on the complex amplitude
 *     (frequency-independent loss, as in the linear six-DOF mount,
 *     doc/models.md: x = Re(Q e^{i Omega t}), (-w^2 M + i w C + K + i Hs) Q = F);
 *     it is not a causal time-domain force, so time integration of a
 *     system with Hs != 0 is not offered (CONT_ENOTSUP).  It is the
 *     frequency-domain term sgn(Omega) Hs (b_k cos - a_k sin) of every
 *     harmonic k >= 1 (hb_system.fdres, exact, constant Jacobian), and
 *     Hill stability sees the harmonic-wise equivalent viscous matrix
 *     Hs / (k |Omega|) on each harmonic of the perturbation
 *     (hb_system.hill_d1; documented approximation: a term i Hs sgn(k)
 *     in J alone would be non-causal for perturbations and give spurious
 *     unstable exponents).  The loss matrix costs no dense Jacobian;
 *   - base motion z(t) = Z cos(Omega t) or Z sin(Omega t) (optional)
 *     enters through the coupling vectors k_b, c_b, hs_b and through the
 *     elements whose relative coordinate contains z;
 *   - f_ex are harmonic forces F Omega^omega_power cos/sin(Omega t) on DOFs;
 *   - element e acts on the scalar relative coordinate
 *       r_e = w_e . q + wb_e z(t)      ("between": [A, B] -> r = q_B - q_A;
 *                                       "ground": that side is 0;
 *                                       "base": that side is z(t))
 *     and its force f_e enters the equations with the weights w_e (the
 *     reaction on both DOFs; a ground/base side takes no equation).
 *
 * Element laws (r, r' = dr/dt; parameters of the element):
 *   NSYS_POLY_SPRING   f = sum_j c_j r^{p_j}            (integer p_j >= 0)
 *   NSYS_POLY_DAMPER   f = sum_j c_j |r'|^{p_j - 1} r'  if signed, else
 *                      sum_j c_j (r')^{p_j}             (integer p_j >= 0)
 *   NSYS_HSLDS         f = k a [lin rho + gamma (1 - delta/sqrt(rho^2+1)) rho],
 *                      rho = r / a  (doc/models.md, qzs; lin = 1 includes the
 *                      vertical spring, 0 only the two horizontal springs);
 *                      taylor = n (odd, 1..15) replaces the bracket by its
 *                      Taylor polynomial of order n (doc/models.md), 0 = exact
 *   NSYS_GEOM_DAMPER   f = 2 c rho^2 / (1 + rho^2) r',  rho = r / a
 *                      (doc/models.md, qzs, two horizontal dampers of c each)
 *   NSYS_JENKINS       spring k in series with a Coulomb slider of slip
 *                      force fs (doc/models.md; elements.h fric_elem kind
 *                      FRIC_LINEAR): hysteretic, dense AFT Jacobian
 *   NSYS_HSLDS_SLIDER  HSLDS spring g(e) = k a ghat(e / a),
 *                      ghat(x) = x + gamma (1 - delta / sqrt(x^2 + 1)) x,
 *                      in series with a slider fs (doc/models.md, isolator 1;
 *                      elements.h kind FRIC_QZS after scaling by k a)
 *   NSYS_CONTACT       unilateral spring with a gap (end stop, snubber):
 *                      f = k (r - gap) + c r' for r > gap (sides BOTH or
 *                      POS), f = k (r + gap) + c r' for r < -gap (BOTH or
 *                      NEG), else 0 (doc/models.md, "Contact")
 *
 * Parameters: a system may declare named parameters (nparams, with
 * defaults).  They are the groups p[1..nparams] of the model (so they can
 * be continued, mapped and optimised, and set with --set NAME=VALUE), and
 * every scalar marked nsys_value below may refer to one of them instead of
 * holding a literal.
 *
 * Output: y(t) = w_out . q + wb_out z(t); A1 = |first harmonic of y|,
 * divided by Z when normalise_base is set (then A1 is a transmissibility,
 * e.g. the absolute transmissibility T_a of a base-excited isolator).
 *
 * Everything here is plain data with owned arrays; nothing prints, exits
 * or aborts.  Functions return CONT_OK (0) or a negative status
 * (CONT_EINVAL, CONT_ENOMEM, ISO_EPARAM with a message naming the item).
 */
#ifndef ISO_NSYS_H
#define ISO_NSYS_H

#include <stddef.h>
#include "hb.h"
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A condensation of the linear DOFs (nsys_cond_alloc, below). */
typedef struct nsys_cond nsys_cond;

/* Maximum length of DOF, parameter and element names, including NUL. */
#define NSYS_NAME_MAX 64

/* Element kinds (nsys_element.kind). */
enum
{
  NSYS_POLY_SPRING = 1,
  NSYS_POLY_DAMPER = 2,
  NSYS_HSLDS = 3,
  NSYS_GEOM_DAMPER = 4,
  NSYS_JENKINS = 5,
  NSYS_HSLDS_SLIDER = 6,
  NSYS_CONTACT = 7
};

/* Harmonic forms (forcing and base motion). */
enum
{
  NSYS_COS = 0, /* amplitude cos(Omega t) */
  NSYS_SIN = 1  /* amplitude sin(Omega t) */
};

/* A scalar that is a literal (ip < 0) or parameter ip of the system (its
 * value is p[1 + ip] at evaluation time). */
typedef struct
{
  double v; /* literal value (ignored when ip >= 0)                 */
  int ip;   /* -1 or index into nsys.param_*                        */
} nsys_value;

/* One nonlinear element (plain data; w owned, ndof entries). */
typedef struct
{
  char name[NSYS_NAME_MAX]; /* for messages ("element 2" if unnamed)   */
  int kind;                 /* NSYS_*                                  */
  double *w;                /* r = w . q + wb z; ndof entries (owned)  */
  double wb;                /* weight of the base displacement z(t)    */
  /* NSYS_POLY_SPRING / NSYS_POLY_DAMPER: nterms terms c_j r^{p_j}. */
  size_t nterms;
  int *powers;              /* nterms (owned)                          */
  nsys_value *coef;         /* nterms (owned)                          */
  int signed_powers;        /* POLY_DAMPER: |v|^{p-1} v                */
  /* Scalars of the other kinds (unused ones ignored). */
  nsys_value k;             /* stiffness scale (force / length)        */
  nsys_value a;             /* length scale (> 0)                      */
  nsys_value gamma;         /* HSLDS stiffness ratio                   */
  nsys_value delta;         /* HSLDS L0 / a (> 1)                      */
  nsys_value c;             /* GEOM_DAMPER damping coefficient         */
  nsys_value fs;            /* slip force (> 0)                        */
  int lin;                  /* HSLDS: include the rho term (1/0)       */
  int taylor;               /* HSLDS: 0 exact, odd 1..15 Taylor order  */
  nsys_value gap;           /* CONTACT: clearance (>= 0, length)       */
  int sides;                /* CONTACT: NSYS_SIDES_*                   */
} nsys_element;

/* Sides of a contact element (nsys_element.sides). */
enum
{
  NSYS_SIDES_BOTH = 0, /* stops at r = gap and r = -gap */
  NSYS_SIDES_POS = 1,  /* a stop at r = gap only        */
  NSYS_SIDES_NEG = 2   /* a stop at r = -gap only       */
};

/* One harmonic force on a DOF: F Omega^omega_power form(Omega t). */
typedef struct
{
  size_t dof;
  nsys_value amp;   /* F (force units of the file)                    */
  int form;         /* NSYS_COS / NSYS_SIN                            */
  int omega_power;  /* 0, 1, 2 (2: -m z'' style base-acceleration load) */
} nsys_force;

/* The system (plain data, owned arrays; see the header comment). */
typedef struct
{
  size_t ndof;
  char (*dof_names)[NSYS_NAME_MAX]; /* ndof                               */
  double *M;          /* ndof*ndof row-major, symmetric positive definite */
  double *C;          /* ndof*ndof (used when rayleigh == 0)              */
  double *K;          /* ndof*ndof                                        */
  double *Hs;         /* ndof*ndof loss matrix, or NULL                   */
  int rayleigh;       /* 1: C = alpha M + beta K                          */
  nsys_value alpha, beta;
  size_t nparams;
  char (*param_names)[NSYS_NAME_MAX]; /* nparams                          */
  double *param_def;  /* nparams defaults                                 */
  size_t nelem;
  nsys_element *elem; /* nelem                                            */
  size_t nforce;
  nsys_force *force;  /* nforce                                           */
  int has_base;       /* base motion present                              */
  nsys_value base_amp;/* Z                                                */
  int base_form;      /* NSYS_COS / NSYS_SIN                              */
  double *kb, *cb, *hb; /* ndof coupling vectors (owned; zero if unused)  */
  double *w_out;      /* ndof output weights (owned)                      */
  double wb_out;      /* output weight of z(t)                            */
  int normalise_base; /* A1 = |Y1| / Z                                    */
  char out_name[NSYS_NAME_MAX]; /* what "output" names, for the JSON      */
  unsigned harmonics; /* HB_ALL (default) or HB_ODD (odd system)          */
  size_t nt_min;      /* minimum AFT samples (hysteretic elements)        */
  double range[2];    /* default Omega range, {0, 0}: none                */
  int condense;       /* NSYS_COND_AUTO (0, default), _ON or _OFF        */
  size_t cond_modes;  /* modes kept by the condensed model, 0: default   */
} nsys;

/* Condensation of the linear DOFs (nsys.condense; doc/systems.md,
 * "Condensed systems"). */
enum
{
  NSYS_COND_AUTO = 0, /* condensed when nsys_cond_pays                   */
  NSYS_COND_ON = 1,   /* condensed (an error when not applicable)        */
  NSYS_COND_OFF = 2   /* every DOF an HB unknown                         */
};
/* Fixed-interface modes kept by default in the condensed model: those
 * below NSYS_COND_WCUT times the upper end of the file's range (the
 * harmonics of an H = 7 FRF reach them), at least NSYS_COND_MODES_MIN,
 * at most NSYS_COND_MODES (also the count without a range). */
#define NSYS_COND_MODES 12
#define NSYS_COND_MODES_MIN 2
#define NSYS_COND_WCUT 8.0
/* The automatic rule condenses systems of at least this many DOFs. */
#define NSYS_COND_AUTO_MIN 40

/* Allocates a system of ndof DOFs (M = I, C = K = 0, no Hs), nelem
 * elements (kind 0 = unset, w zeroed), nforce forces and nparams
 * parameters, all owned.  NULL on failure or ndof == 0. */
nsys *nsys_alloc (size_t ndof, size_t nelem, size_t nforce, size_t nparams);
void nsys_free (nsys *S); /* NULL-safe */

/* Allocates the nterms-term polynomial of element e (previous terms
 * freed).  CONT_OK, CONT_EINVAL or CONT_ENOMEM. */
int nsys_element_poly (nsys_element *e, size_t nterms);

/* Checks sizes, finiteness, M positive definite, element parameters
 * (a > 0, delta > 1, non-bistable HSLDS sliders, fs > 0, powers >= 0,
 * odd Taylor orders) for the defaults and the harmonic set (HB_ODD needs
 * an odd system: odd powers, no bias).  ISO_EPARAM with a message naming
 * the item ("element 'spring1': delta = 0.9 must be > 1"). */
int nsys_validate (const nsys *S, char *err, size_t errlen);

/* Value of v for the parameter vector p (p[0] = Omega). */
double nsys_value_eval (nsys_value v, const double p[]);

/* The literal value v (ip = -1). */
nsys_value nsys_value_literal (double v);

/* nsys_validate for the parameter vector p (p[0] = Omega, p[1 + i] =
 * parameter i) instead of the defaults (p == NULL: literals only); used
 * when --set changes a parameter.  Same returns as nsys_validate. */
int nsys_validate_p (const nsys *S, const double p[], char *err,
                     size_t errlen);

/* Deep copy of S (all arrays duplicated); NULL on allocation failure.
 * Free with nsys_free. */
nsys *nsys_copy (const nsys *S);

/* Fills sys with the harmonic-balance callbacks of S (borrowed: S must
 * outlive sys; sys->params = S): ndof, np = 1 + nparams, iomega = 0, mck
 * (M, C or Rayleigh, K), force (all elements at all samples; force_jac
 * HB_JAC_LOCAL with analytic derivatives when every element is smooth,
 * HB_JAC_DENSE with the exact AFT Jacobian of elements.h when a Jenkins
 * or HSLDS-slider element exists; NULL without elements), fdres (the
 * loss matrix, exact Jacobian, fdres_jac = 1) and hill_d1 (its
 * equivalent viscous matrix Hs / (k |Omega|) in Hill's D1) when Hs has a
 * nonzero entry (an all-zero Hs counts as none), and excite (forces and
 * the base coupling k_b z + c_b z' + Hs_b[z]).  S should have passed
 * nsys_validate.  Returns CONT_OK or CONT_EINVAL. */
int nsys_hb_system (const nsys *S, hb_system *sys);

/* Start guess for harmonic balance at p (p[0] = Omega) on plan hp: X = 0
 * except harmonic 1, the solution of the system with every element
 * replaced by its tangent at r = r' = 0 (hysteretic elements stuck),
 *   (K_l - w^2 M + i w C_l + i Hs) Q = F_c + (k_b + i w c_b + i h_b) Zc
 *                                     - sum_e (k_e + i w c_e) wb_e w_e Zc,
 * a = Re Q, b = -Im Q.  Base-excited systems in absolute coordinates
 * should start there rather than at X = 0 (which puts every element at
 * r = -z: sliders slipping).  For a linear system X is the HB solution.
 * Returns CONT_OK, CONT_ESING (singular linearisation), CONT_EINVAL,
 * CONT_ENOMEM or CONT_ELAPACK. */
int nsys_linear_guess (const nsys *S, const hb_plan *hp, const double p[],
                       double X[]);

/* ---- as an isolator model type ---------------------------------------- */

/* Builds a run-time model type (name "system", groups = the parameters,
 * base_excited = normalise_base, default flags/nt/range from S) that
 * behaves like the built-in ones (iso_model_alloc, --set, iso_frf_*,
 * optimiser, maps; callers that resolve a type directly must use
 * iso_model_type_resolve, since resolve is NULL).  S is validated first
 * (nsys_validate); --set re-validates at the new values (nsys_validate_p).
 * default_nt_min is S->nt_min raised, with hysteretic elements, to 1024
 * (as friction1/2) halved while the dense AFT Jacobian, 2 (ndof nt)^2
 * doubles, exceeds 64 MB (1024 for 1 and 2 DOFs, 512 for 3 and 4, 256
 * for 5..8, e.g. a six-DOF mount), else to 64 with exact HSLDS or
 * geometric dampers (as qzs); nt with more than 1 GB of dense Jacobian
 * are refused (nsys_check_samples; the force then returns ISO_EPARAM).
 * Output of a solution (y = w_out . q + wb_out z, Y1 = a - i b its first
 * harmonic): A1 = |Y1| (/ |Z| if normalise_base), phase_deg = arg Y1 -
 * arg R with R the phasor of the base motion, else of the first force,
 * else cos (cos: R = 1, sin: R = -i; the built-in conventions), xmax =
 * max |y| over a period, Tr = NaN, mean = harmonic 0 of y (same
 * normalisation as A1).  Time integration (iso_model_integrate): smooth
 * systems by td_steady, hysteretic ones by a hybrid stick/slip
 * integrator with state (q, q', s_1..s_m) (m hysteretic elements in
 * element order, s the slider displacement; nstate = 2 ndof + m; y[0]
 * NaN starts from the HB solution), CONT_ENOTSUP with a loss matrix.
 * The type keeps a deep copy of S.  Returns NULL on failure (message in
 * err). */
iso_model_type *nsys_model_type (const nsys *S, char *err, size_t errlen);
void nsys_model_type_free (iso_model_type *T); /* NULL-safe */

/* Checks that nt AFT samples per period are affordable for S: a system
 * with hysteretic elements needs 2 (ndof nt)^2 doubles for its dense AFT
 * Jacobian; above 1 GB returns ISO_EPARAM with "--samples N needs X MB
 * for the dense Jacobian of a hysteretic N-DOF system; use --samples
 * <= M" in err (the force callback returns ISO_EPARAM at such nt instead
 * of thrashing).  CONT_OK otherwise, CONT_EINVAL for S == NULL.  For
 * drivers taking an explicit --samples. */
int nsys_check_samples (const nsys *S, size_t nt, char *err, size_t errlen);

/* The natural scales of S for continuation settings chosen from the
 * problem (doc/systems.md, "Automatic continuation scaling"). */
typedef struct
{
  double xref;  /* reference displacement (units of the file): 10 |Z| with
                   base motion, else 10 max_i |Q_i| of the linear response
                   at Omega = W0 (at wref if W0 = 0 or singular)         */
  double wref;  /* reference frequency sqrt(W0 W1) (W1 / 2 if W0 = 0),
                   rad per unit time of the file                         */
  double fref;  /* reference force max_i M_ii wref^2 xref                */
  size_t nt;    /* AFT samples for H (nsys_hyst_nt); 0: no hysteresis   */
  int unit;     /* 1: the scales are near 1 (base-excited: xref and wref
                   in [0.1, 10]; force-excited: xref in [1e-3, 1e3],
                   wref in [0.1, 10]): the unit-scale defaults apply     */
  size_t nmodes;          /* natural frequencies found (0: not computed,
                             more than 400 DOFs, or a LAPACK failure)   */
  size_t nmodes_in_range; /* of them in [W0, W1]                        */
  double wn_min, wn_max;  /* lowest and highest (rad per unit time), NaN
                             if none: undamped, elements at their
                             tangents at rest (sliders stuck)           */
} nsys_scales;

/* Fills *sc for S at the parameter vector p (p[0] unused, p[1 + i] =
 * parameter i) over the Omega range [w0, w1] with nh harmonics.
 * Returns CONT_OK, CONT_EINVAL (NULL, w0 < 0, w1 <= w0, non-finite) or
 * ISO_EPARAM when no displacement scale exists (Z = 0, no response);
 * the frequencies and nt are filled in either case but EINVAL. */
int nsys_scales_get (const nsys *S, const double p[], double w0, double w1,
                     size_t nh, nsys_scales *sc);

/* AFT samples per period for nh harmonics of a hysteretic system: the
 * next power of two >= 16 nh, at least 64, at most the default cap of
 * the dense Jacobian (nsys_model_type: 1024 for 1 and 2 DOFs, ...), at
 * least 2 nh + 1 and S->nt_min.  The kinks of the stick/slip transitions
 * make the AFT error decay like (nh / nt)^2.  0 when S has no hysteretic
 * element (or S == NULL, nh == 0). */
size_t nsys_hyst_nt (const nsys *S, size_t nh);

/* Sets the condensation of a system type (NSYS_COND_AUTO, _ON, _OFF;
 * doc/systems.md, "Condensed systems"); models allocated afterwards use
 * it.  A condensed type's HB unknowns are those of nsys_cond_system, its
 * output and nsys_dof_amplitudes_at recover every DOF, and it has no
 * time integration (CONT_ENOTSUP).  Its models share the type's
 * condensation (one thread at a time).  Returns CONT_OK, ISO_EPARAM (ON
 * on a system that cannot be condensed: reason in err; AUTO then keeps
 * the full system), CONT_EINVAL (not a system type), CONT_ENOMEM. */
int nsys_model_type_condense (iso_model_type *T, int mode, char *err,
                              size_t errlen);
/* The condensation of a system type (NULL: the full system is solved). */
const nsys_cond *nsys_model_type_cond (const iso_model_type *T);

/* The system of a type made by nsys_model_type (NULL for other types). */
const nsys *nsys_of_type (const iso_model_type *T);

/* The travel of every element of a system model over one period of
 * solution X on plan hp at frequency omega (doc/systems.md, "Element
 * travel"): rmin[e] = min_theta r_e(theta), rmax[e] = max_theta
 * r_e(theta), r_e = w_e . q + wb_e z in the file's length unit (not
 * normalised), nelem entries each (caller's arrays).  Sampled at
 * max(512, nt) phases, refined by a parabola at the extreme samples.
 * CONT_OK, CONT_ENOMEM, or CONT_EINVAL if m is not a system model or hp
 * does not fit. */
int nsys_element_travel (const iso_model *m, const hb_plan *hp,
                         const double X[], double omega, double rmin[],
                         double rmax[]);

/* First-harmonic amplitude (and phase, deg, may be NULL) of every DOF of
 * solution X of a system model on plan hp: amp[i], phase[i], i < ndof,
 * with the normalisation and phase reference of A1 (amplitudes divided
 * by |Z| of the model's current parameters when normalise_base), so the
 * output DOF of a plain "output": "x2" has amp = A1.  CONT_EINVAL if m
 * is not a system model or hp does not fit. */
int nsys_dof_amplitudes (const iso_model *m, const hb_plan *hp,
                         const double X[], double amp[], double phase[]);

/* nsys_dof_amplitudes of a solution X at the frequency omega (a
 * condensed model recovers its linear DOFs at omega; X may then be on
 * the reduced plan, nsys_model_type_cond). */
int nsys_dof_amplitudes_at (const iso_model *m, const hb_plan *hp,
                            const double X[], double omega, double amp[],
                            double phase[]);

/* Reads the n x n matrix of the Matrix Market file path (coordinate,
 * real or integer, general or symmetric; 1-based entries, repeated ones
 * summed) into A (n*n row-major, owned by the caller; doc/systems.md,
 * "Matrices from Matrix Market files").  CONT_OK, CONT_EINVAL, or
 * ISO_EPARAM with a message naming the file and the entry in err. */
int nsys_mtx_read (const char *path, size_t n, double *A, char *err,
                   size_t errlen);

/* ---- condensed systems (nsys_condense.c) ------------------------------
 * doc/methods.md, "Condensation of the linear DOFs".  The DOFs N that an
 * element acts on (m of them) stay HB unknowns; the others L are written
 * q_L = Psi q_N + Phi eta with Psi = -K_LL^-1 K_LN and Phi the modes of
 * (K_LL, M_LL); the nm lowest modal coordinates eta stay unknowns (the
 * reduced second-order model M_r, C_r, K_r of m + nm DOFs), the others
 * are eliminated per harmonic k (w = k Omega) exactly,
 *   dS(w) = -sum_j c_j c_j^T / d_j,  dF(w) = -sum_j c_j Phi_j^T F_L / d_j,
 *   c_j = -w^2 Mx_j + i w Cx_j,  d_j = lambda_j - w^2 + i w gamma_j,
 * so the solution equals the full system's (to round-off). */

/* CONT_OK if S can be condensed: some element, a DOF no element acts on,
 * no loss matrix, K and C symmetric; else ISO_EPARAM with the reason in
 * err (may be NULL).  (Modal damping of the linear part and a
 * restrained linear part are checked by nsys_cond_alloc.) */
int nsys_cond_applicable (const nsys *S, char *err, size_t errlen);

/* The automatic rule: 1 if S is applicable, has at least
 * NSYS_COND_AUTO_MIN DOFs and the elements act on at most a quarter of
 * them; else 0. */
int nsys_cond_pays (const nsys *S);

/* Builds the condensation of S (borrowed: S must outlive it) keeping
 * nmodes modes (0: the default of NSYS_COND_MODES; at most the linear
 * DOFs).  Dense
 * eigenproblem of the linear DOFs (cost ~ 9 n^3 once).  NULL on failure:
 * *status ISO_EPARAM with the reason in err (damping not modal, linear
 * part unrestrained, not applicable), CONT_ENOMEM. */
nsys_cond *nsys_cond_alloc (const nsys *S, size_t nmodes, char *err,
                            size_t errlen, int *status);
void nsys_cond_free (nsys_cond *c); /* NULL-safe */

/* The reduced HB system (ndof = m + nm, DOFs: q_N in the order of
 * nsys_cond_dofs, then the modal coordinates; params = c, borrowed).
 * Returns CONT_OK or CONT_EINVAL. */
int nsys_cond_system (nsys_cond *c, hb_system *sys);

size_t nsys_cond_ndof (const nsys_cond *c);   /* m + nm                  */
size_t nsys_cond_nnl (const nsys_cond *c);    /* m                       */
size_t nsys_cond_nmodes (const nsys_cond *c); /* nm                      */
/* The m nonlinear DOF indices (into S), then the n - m linear ones. */
const size_t *nsys_cond_dofs (const nsys_cond *c);
/* The reduced second-order system (owned by c). */
const nsys *nsys_cond_reduced (const nsys_cond *c);

/* Every DOF's harmonics from a solution Xr of the reduced system on plan
 * hp at p (p[0] = Omega): Xf in the layout of a plan of S's ndof with the
 * same harmonic set (hb_plan_size (hp) / (m + nm) blocks of ndof values).
 * Returns CONT_OK, CONT_EINVAL, CONT_ENOMEM or the excitation's status. */
int nsys_cond_expand (nsys_cond *c, const hb_plan *hp, const double Xr[],
                      const double p[], double Xf[]);

#ifdef __cplusplus
}
#endif

#endif /* ISO_NSYS_H */
