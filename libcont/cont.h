/* libcont/cont.h -- pseudo-arclength continuation of R(x, lambda) = 0.
 *
 * Part of isocont.  The engine continues solution branches of a square
 * system of n equations R(x, p) = 0 in n unknowns x, where lambda = p[ip]
 * is one component of a parameter vector p[0..np-1].  It knows nothing
 * about vibration isolators: models are callbacks with a void *params.
 *
 * Conventions: 0 = success, > 0 informational, < 0 error.  The library
 * never prints, exits or aborts; objects carry their last error message.
 */
#ifndef CONT_H
#define CONT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Status codes ----------------------------------------------------
 * The codes of libcont are 3 .. -11; libiso's (iso.h) start at -101 and
 * libopt's (opt.h) at -201, so a code names its library.  Every code is
 * listed in doc/errors.md. */
enum
{
  CONT_OK = 0,
  CONT_POINT = 1,    /* cont_step: a new point was accepted                */
  CONT_DONE = 2,     /* cont_step: a stop criterion (bound, count) was met */
  CONT_EVENT = 3,    /* cont_step: an event point was located and accepted */
  CONT_EINVAL = -1,  /* invalid argument                                    */
  CONT_ENOMEM = -2,  /* allocation failed                                   */
  CONT_EMODEL = -3,  /* a model callback returned < 0 (fatal)               */
  CONT_ENOCONV = -4, /* corrector failed at ds_min                          */
  CONT_ESING = -5,   /* singular (bordered) Jacobian                        */
  CONT_ESTOPPED = -6,/* the progress callback asked to stop                 */
  CONT_ELAPACK = -7, /* LAPACK reported an illegal argument (a bug)         */
  CONT_ENOTSUP = -8, /* operation not supported by this model               */
  CONT_EGSL = -9,    /* a GSL routine failed                                */
  CONT_ENAN = -10,   /* a non-finite number appeared                        */
  CONT_EMAXITER = -11/* iteration limit reached                             */
};

/* Text of a status code of libcont (static; never NULL).  The codes of
 * libiso and libopt get "unknown status" here: iso_strerror (iso.h) and
 * opt_strerror (opt.h) know them and those of libcont. */
const char *cont_strerror (int status);

/* ---- Events (AUTO-07p vocabulary) ------------------------------------ */
typedef enum
{
  CONT_EV_NONE = 0,
  CONT_EV_FOLD = 1,   /* LP: d(lambda)/ds changes sign                     */
  CONT_EV_BRANCH = 2, /* BP: det of the bordered Jacobian changes sign,
                          not explained by a fold                          */
  CONT_EV_STAB = 3,   /* stability change not at a fold or PD/NS (rare)    */
  CONT_EV_PD = 4,     /* period doubling: real multiplier through -1       */
  CONT_EV_NS = 5,     /* Neimark-Sacker: complex pair through |mu| = 1     */
  CONT_EV_USER = 6    /* UZ: the user test function crossed zero           */
} cont_event;

/* Returns a short static name: "none", "fold", "BP", "stab", "PD", "NS",
 * "user". */
const char *cont_event_name (cont_event ev);

/* Masks for cont_params.detect. */
enum
{
  CONT_DETECT_FOLD = 1u << 0,
  CONT_DETECT_BRANCH = 1u << 1,
  CONT_DETECT_STAB = 1u << 2, /* stability changes (needs model.stability) */
  CONT_DETECT_USER = 1u << 3  /* zeros of model.user                        */
};

/* What the engine wants from a Jacobian call. */
enum
{
  CONT_WANT_DX = 1u << 0, /* dr/dx, n*n row-major: dr_dx[i*n + j] = dR_i/dx_j */
  CONT_WANT_DP = 1u << 1  /* dr/dp[ip], n values                              */
};

/* ---- Model callbacks -------------------------------------------------- */

/* Residual R(x, p).  Returns 0 on success, > 0 if (x, p) is outside the
 * model's domain (the stepper shrinks ds and retries), < 0 to abort. */
typedef int (*cont_residual_fn) (size_t n, const double x[], size_t np,
                                 const double p[], double r[], void *params);

/* Optional Jacobian.  'want' is a mask of CONT_WANT_*; outputs not wanted
 * are NULL.  A model may leave dr_dp untouched and return 0 only if it
 * also cleared CONT_WANT_DP in *done (done may be NULL; if non-NULL the
 * callback stores the mask of outputs it actually filled; the engine
 * differentiates the rest).  Same return rule as the residual. */
typedef int (*cont_jacobian_fn) (size_t n, const double x[], size_t np,
                                 const double p[], size_t ip, unsigned want,
                                 double dr_dx[], double dr_dp[],
                                 unsigned *done, void *params);

/* Optional stability of the solution (x, p) given its Jacobian dr_dx
 * (n*n, row-major, valid for this call only).  Fills mu_re[0..nmu-1],
 * mu_im[0..nmu-1] with the Floquet (or, for equilibria, any) multipliers
 * whose modulus > 1 means instability, and *nunstable with their number
 * outside the unit circle.  Same return rule as the residual.  Receives
 * cont_model.stab_params. */
typedef int (*cont_stability_fn) (size_t n, const double x[], size_t np,
                                  const double p[], const double dr_dx[],
                                  double mu_re[], double mu_im[],
                                  int *nunstable, void *params);

/* Optional user test function g(x, p, t) whose zeros are events; t is
 * the unit tangent (n + 1 values, t[n] = d lambda / ds).  Example: the
 * peak of an FRF is the zero of dA/ds = grad A . t.  Same return rule.
 * Receives cont_model.user_params. */
typedef int (*cont_user_fn) (size_t n, const double x[], size_t np,
                             const double p[], const double t[], double *g,
                             void *params);

/* A continuation model.  All pointers are borrowed; the library never
 * frees 'params'.  Callbacks must be pure functions of their inputs. */
typedef struct
{
  size_t n;                   /* unknowns (= equations)                    */
  size_t np;                  /* parameters p[0..np-1]                     */
  cont_residual_fn residual;  /* required                                  */
  cont_jacobian_fn jacobian;  /* optional: NULL => finite differences      */
  cont_stability_fn stability;/* optional                                  */
  size_t nmu;                 /* number of multipliers 'stability' fills   */
  cont_user_fn user;          /* optional                                  */
  const char *const *pnames;  /* optional: np parameter names              */
  void *params;               /* residual/jacobian data, passed through    */
  void *stab_params;          /* data passed to 'stability'                */
  void *user_params;          /* data passed to 'user'                     */
} cont_model;

/* ---- Options ----------------------------------------------------------- */
typedef struct
{
  size_t ip;                  /* index of lambda in p[]                    */
  double ds;                  /* initial step (arclength, scaled norm)     */
  double ds_min, ds_max;      /* step bounds; ds_min > 0                   */
  double ds_corner;           /* below this step, a failed step tries the
                                 sphere corrector (corners, doc/models.md);
                                 0 disables it                             */
  double lambda_min, lambda_max; /* stop when lambda leaves [min, max]     */
  double epsabs_r;            /* corrector: ||R||_inf <= epsabs_r ...      */
  double epsrel_x;            /* ... and ||dx||_inf <= epsrel_x (1+||x||)  */
  double eps_event;           /* event location tolerance in arclength s   */
  size_t max_newton;          /* corrector iterations per step             */
  size_t newton_target;       /* iterations for which ds is kept           */
  double max_angle;           /* max angle between tangents (radians)      */
  double grow, shrink;        /* step factors (> 1, in (0, 1))             */
  size_t max_points;          /* bound on accepted points                  */
  size_t max_fail;            /* consecutive rejected steps before ENOCONV */
  double fd_h;                /* relative finite-difference increment      */
  double lambda_scale;        /* weight of lambda in the arclength norm    */
  unsigned detect;            /* mask of CONT_DETECT_*                     */
  int stability;              /* 1: call model.stability at every point    */
  double stab_tol;            /* |mu| > 1 + stab_tol counts as unstable    */
  size_t max_event_iter;      /* bisection/secant iterations per event     */
  size_t max_evals;           /* residual evaluations per run (from
                                 cont_stepper_init) at most; more ends the
                                 run with CONT_EMAXITER, keeping the points
                                 accepted so far; 0: no limit              */
  size_t max_step_evals;      /* residual evaluations within one cont_step
                                 (retries, corner fallback, events) at
                                 most, else CONT_EMAXITER; 0: no limit     */
} cont_params;

/* Returns the defaults (documented in cont_params.c). */
cont_params cont_params_default (void);

/* ---- The stepper ------------------------------------------------------- */
typedef struct cont_stepper cont_stepper;

/* Allocates a stepper for model m with options par (both copied; m->params
 * is borrowed and must outlive the stepper).  Returns NULL on invalid
 * arguments or allocation failure; *status (if non-NULL) says which. */
cont_stepper *cont_stepper_alloc (const cont_model *m, const cont_params *par,
                                  int *status);

/* Frees s and everything it owns; s == NULL is a no-op. */
void cont_stepper_free (cont_stepper *s);

/* Starts from (x0, p0): corrects x at fixed lambda (Newton), forms the
 * tangent and orients it so that d lambda / ds has the sign of dir (+1 or
 * -1).  The corrected start is the first accepted point.  Returns CONT_OK
 * or a negative status (message in cont_stepper_errmsg). */
int cont_stepper_init (cont_stepper *s, const double x0[], const double p0[],
                       int dir);

/* Takes one step: predicts along the tangent, corrects by bordered
 * Newton, adapts ds (halving on failure down to ds_min), checks for
 * events between the last two points and, if one is found, locates it
 * and returns it as the new point (CONT_EVENT; the regular point that
 * followed is returned by the next call).  Returns CONT_POINT, CONT_EVENT,
 * CONT_DONE, or a negative error; on error the stepper keeps its last
 * accepted point. */
int cont_step (cont_stepper *s);

/* Progress callback for cont_run: called after every step with the step
 * status; return nonzero to stop (cont_run returns CONT_ESTOPPED). */
typedef int (*cont_progress_fn) (const cont_stepper *s, int status,
                                 void *data);

/* One-shot driver: loops over cont_step until CONT_DONE or an error.
 * Returns CONT_DONE (normal end), CONT_ESTOPPED, or a negative error. */
int cont_run (cont_stepper *s, cont_progress_fn progress, void *data);

/* ---- Accessors: views into stepper-owned storage, valid until the next
 * call that changes the stepper. ---------------------------------------- */
const double *cont_stepper_x (const cont_stepper *s);       /* n values   */
const double *cont_stepper_p (const cont_stepper *s);       /* np values  */
double cont_stepper_lambda (const cont_stepper *s);
const double *cont_stepper_tangent (const cont_stepper *s); /* n + 1      */
const double *cont_stepper_jacobian (const cont_stepper *s);/* n*n dR/dx  */
double cont_stepper_ds (const cont_stepper *s);
double cont_stepper_s (const cont_stepper *s);   /* arclength so far      */
cont_event cont_stepper_event (const cont_stepper *s); /* of current point */
int cont_stepper_nunstable (const cont_stepper *s); /* -1 if not computed */
const double *cont_stepper_mu_re (const cont_stepper *s); /* nmu values  */
const double *cont_stepper_mu_im (const cont_stepper *s);
size_t cont_stepper_npoints (const cont_stepper *s); /* accepted points   */
size_t cont_stepper_nfailed (const cont_stepper *s); /* rejected steps    */
size_t cont_stepper_nfev (const cont_stepper *s);    /* residual calls    */
size_t cont_stepper_njev (const cont_stepper *s);    /* Jacobian calls    */
size_t cont_stepper_ncorners (const cont_stepper *s);/* corner jumps      */
int cont_stepper_status (const cont_stepper *s);     /* last status       */
const char *cont_stepper_errmsg (const cont_stepper *s); /* "" if none    */

/* ---- Two-parameter continuation of limit points (folds) ----------------
 *
 * Extended system (doc/methods.md) in the unknowns z = (x, v, p[ip_free]), 2n + 1
 * values, with the second parameter p[ip] of cont_params as continuation
 * parameter:
 *     R(x, p) = 0,     R_x(x, p) v = 0,     c . v - 1 = 0,
 * where c is the null vector at the start (fixed).  R_x comes from the base
 * model's Jacobian (or finite differences); the extended Jacobian is formed
 * by finite differences by the stepper.  A fold of this curve in p[ip]
 * (d p[ip] / ds = 0) is a cusp: there the two folds of the FRF meet and
 * the jump disappears. */
typedef struct cont_fold cont_fold;

/* Allocates the extended system of base model 'base' (copied; its params
 * borrowed) whose fold is continued in p[ip_free] (e.g. the frequency).
 * Returns NULL on error (*status says why). */
cont_fold *cont_fold_alloc (const cont_model *base, size_t ip_free,
                            int *status);
void cont_fold_free (cont_fold *f); /* NULL-safe */

/* Fills m with the extended model (n = 2 base n + 1, same np as the base;
 * m->params is f).  Returns CONT_OK or CONT_EINVAL. */
int cont_fold_model (cont_fold *f, cont_model *m);

/* Builds the extended start z (2n + 1 values) from a fold point (x, p) of
 * the base model (e.g. a CONT_EV_FOLD point): computes the null vector of
 * R_x by inverse iteration, fixes c, and copies p[ip_free].  Returns
 * CONT_OK or an error. */
int cont_fold_start (cont_fold *f, const double x[], const double p[],
                     double z[]);

/* ---- Utilities ---------------------------------------------------------- */

/* Newton at fixed p: solves R(x, p) = 0 from x (updated in place) with the
 * model's Jacobian (or finite differences).  Tolerances and iteration
 * limit from par.  Returns CONT_OK, CONT_ENOCONV, CONT_ESING, CONT_EMODEL
 * or CONT_EINVAL. */
int cont_newton (const cont_model *m, const cont_params *par, double x[],
                 const double p[]);

/* Compares the model's analytic Jacobian dR/dx with central finite
 * differences at (x, p); *maxerr receives max |J_an - J_fd| / (1 + |J_fd|).
 * Returns CONT_OK, CONT_ENOTSUP (no analytic Jacobian), or an error. */
int cont_check_jacobian (const cont_model *m, const double x[],
                         const double p[], size_t ip, double *maxerr);

/* Finite-difference Jacobian dR/dx (n*n row-major, forward differences with
 * relative step h) and, if dr_dp != NULL, central dR/dp[ip].  'work' must
 * hold 3n + np doubles.  Returns CONT_OK or the callback's status. */
int cont_fdjac (const cont_model *m, const double x[], const double p[],
                size_t ip, double h, double dr_dx[], double dr_dp[],
                double work[]);

#ifdef __cplusplus
}
#endif

#endif /* CONT_H */
