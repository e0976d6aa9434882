/* isolators/analysis/iso_frf.h -- frequency responses of isolator models.
 *
 * Part of isocont.  Traces the periodic-response branch of a built
 * iso_model over Omega (p[0]) by harmonic balance and pseudo-arclength
 * continuation (libcont), with Floquet stability at every point, folds,
 * stability changes and the exact amplitude maxima (user event
 * g = dA1/ds = grad A1 . t, zero at a maximum along the branch, so the peak
 * is located on the curve, not read off the grid).
 *
 *   1. The start is solved at Omega = omega_start by Newton at fixed
 *      Omega (from X = 0, i.e. the linear solution after one step, or from
 *      a caller-supplied guess).
 *   2. cont_step is iterated until Omega leaves [omega_start, omega_end],
 *      the point budget is spent, or the corrector fails; in every case the
 *      points computed so far are kept and the reason is recorded.
 *   3. Per point: Omega, A1, phase (unwrapped continuously along the
 *      branch), xmax, T_r, stability (1/0, -1 = not computed), the event
 *      (cont_event) and optionally the harmonic coefficients.
 *
 * The library never prints; progress goes to an optional callback.  An
 * iso_frf object (plan, HB model, stepper, Floquet workspace) can be
 * reused for many traces with different parameter vectors (optimiser,
 * maps) without reallocation.
 *
 * Messages: the iso_frf object keeps its last error message
 * (iso_frf_errmsg) and every result its own (iso_frf_result.message); no
 * function takes a caller's buffer.  iso_frf_alloc, which fails before an
 * object exists, reports only a status.
 */
#ifndef ISO_FRF_H
#define ISO_FRF_H

#include <stddef.h>
#include "cont.h"
#include "hb.h"
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stability methods (iso_frf_params.stability). */
enum
{
  ISO_FRF_STAB_NONE = 0,     /* no stability                              */
  ISO_FRF_STAB_HILL = 1,     /* Hill's method (flq_hill, criterion below) */
  ISO_FRF_STAB_MONODROMY = 2, /* monodromy matrix (flq_monodromy)         */
  ISO_FRF_STAB_VARIATIONAL = 3 /* monodromy of the variational equation by
                                  fixed-step RK4 (flq_variational); Hill
                                  for models without a pointwise force
                                  with local derivatives                  */
};

/* Options of a trace.  Get the defaults from iso_frf_params_default() and
 * change what you need. */
typedef struct
{
  size_t nh;            /* highest harmonic H (>= 1); default 7          */
  size_t nt;            /* AFT samples per period; 0 = default (alias-
                           free for cubic terms, at least the type's
                           default_nt_min)                               */
  int flags;            /* HB_ALL, HB_ODD, or -1 = the type's default    */
  double omega_start;   /* Omega of the first point; default 0.5         */
  double omega_end;     /* stop beyond this Omega (> omega_start); 3     */
  int stability;        /* ISO_FRF_STAB_*; default HILL                  */
  unsigned hill_method; /* FLQ_IMAG / FLQ_VECTOR / FLQ_BOTH; FLQ_IMAG    */
  double stab_tol;      /* Re(lambda) > stab_tol is unstable; 1e-9       */
  double mono_eps;      /* monodromy integration tolerance; 1e-10        */
  int peaks;            /* 1: locate maxima of A1 by the user event      */
  int store_coeffs;     /* 1: keep the coefficients X of every point     */
  cont_params cont;     /* stepper options; ip, lambda_min/max,
                           stability and the detect mask are set by the
                           driver from the fields above                  */
} iso_frf_params;

/* Defaults tuned for the dimensionless models of isolators/ (ds 0.02,
 * ds_max 0.15, max_points 2000, ...). */
iso_frf_params iso_frf_params_default (void);

/* Continuation of a problem in physical units (doc/mount-nonlinear.md):
 * multiplies the steps ds, ds_min, ds_max, ds_corner and eps_event of
 * par->cont by the reference displacement xref, and sets lambda_scale =
 * xref / wref (wref a reference frequency, rad/s), epsabs_r = 1e-10 fref
 * (fref a reference force, N) and epsrel_x = 1e-10 xref.  Returns CONT_OK,
 * or CONT_EINVAL (par unchanged) unless xref, wref and fref are finite
 * and > 0. */
int iso_frf_params_scale (iso_frf_params *par, double xref, double wref,
                          double fref);

/* A marked point of a trace (fold, bifurcation, maximum). */
typedef struct
{
  int type;      /* cont_event (CONT_EV_FOLD, CONT_EV_PD, ..., USER)     */
  size_t index;  /* index of the point in the result arrays              */
  double omega;  /* Omega                                                 */
  double A1;     /* A1 there                                              */
  int stable;    /* stability at that point (1/0/-1)                      */
} iso_frf_mark;

/* Result of a trace.  All arrays are owned by the result and have npoints
 * entries (X: npoints * ncoef, NULL unless store_coeffs).  Free with
 * iso_frf_result_free. */
typedef struct
{
  size_t npoints;
  size_t ncoef;         /* HB unknowns per point (hb_plan_size)          */
  double *omega, *A1, *phase_deg, *xmax, *Tr;
  int *stable;          /* 1 stable, 0 unstable, -1 not computed         */
  int *event;           /* cont_event of the point (CONT_EV_NONE: regular) */
  double *X;            /* coefficients or NULL                          */
  int has_peak;         /* 1 if peak is set                              */
  int peak_exact;       /* 1: peak is a located maximum (user event);
                           0: the largest grid value (e.g. at an end)    */
  iso_frf_mark peak;    /* the largest maximum of A1                     */
  size_t nmaxima;       /* located local maxima of A1                    */
  iso_frf_mark *maxima;
  size_t nfolds;        /* limit points (d Omega / ds = 0)               */
  iso_frf_mark *folds;
  size_t nbif;          /* other events: BP, PD, NS, stab                */
  iso_frf_mark *bif;
  size_t nunstable;     /* unstable Omega intervals                      */
  double *unstable;     /* [2 i] = Omega from, [2 i + 1] = Omega to      */
  int status;           /* CONT_OK (range covered) or why it stopped     */
  char message[256];    /* "" or the reason for an early stop            */
  double time_s;        /* wall-clock time of the trace (s)              */
  size_t nfev, njev, nfailed;
  int hill_disagreements; /* points where Hill criteria (a), (b) differ  */
  /* Cross-check of the stability (doc/methods.md, "Stability from the
   * variational equation"): after every fold or stability event, at the
   * next regular point
   * away from a fold, the other method (Hill for the variational or
   * monodromy method, the variational one for Hill) is evaluated too when
   * it applies and is cheap. */
  int stab_used;          /* ISO_FRF_STAB_* that gave the stability      */
  size_t nstab_checks;    /* points evaluated by both methods            */
  size_t nstab_disagree;  /* of them, points where stable/unstable differ */
  double *stab_disagree;  /* their Omegas (nstab_disagree values)        */
} iso_frf_result;

/* Frees r and its arrays; NULL-safe. */
void iso_frf_result_free (iso_frf_result *r);

/* Progress callback: called after each accepted point with the point
 * count and the point's Omega and A1.  Return nonzero to stop (the trace
 * then ends with status CONT_ESTOPPED, keeping its points). */
typedef int (*iso_frf_progress_fn) (size_t npoints, double omega, double A1,
                                    void *data);

typedef struct iso_frf iso_frf;

/* Allocates the trace machinery for the built model m (borrowed; must
 * outlive the object) and options par (copied; NULL = defaults).  Returns
 * NULL on error; *status (may be NULL) receives CONT_EINVAL (bad options:
 * nh = 0, omega_start >= omega_end, non-finite values, model not built),
 * CONT_ENOTSUP (monodromy asked for a model without a pointwise force with
 * local derivatives: hysteretic or frequency-domain models), CONT_ENOMEM,
 * or the allocation error of libcont. */
iso_frf *iso_frf_alloc (const iso_model *m, const iso_frf_params *par,
                        int *status);
void iso_frf_free (iso_frf *f); /* NULL-safe */

/* Last error message of f: why the last iso_frf_trace stopped early (the
 * same as its result's message; "" once a trace covers the range) or why
 * iso_frf_solve failed.  Valid until the next call on f. */
const char *iso_frf_errmsg (const iso_frf *f);

/* HB plan and model used by f (views valid for f's lifetime). */
const hb_plan *iso_frf_plan (const iso_frf *f);
hb_model *iso_frf_hb_model (iso_frf *f);
size_t iso_frf_n (const iso_frf *f); /* HB unknowns */

/* Traces the branch for parameter vector p (np = iso_model_np values,
 * p[0] ignored and replaced by omega_start; NULL = iso_model_p of the
 * model), starting from the guess X0 (n values; NULL = zeros).  On return
 * *res holds a newly allocated result (even when the trace stopped early;
 * NULL only on invalid arguments or allocation failure).  Returns CONT_OK
 * when the whole range was covered, else the reason (CONT_ENOCONV,
 * CONT_ESTOPPED, CONT_EMAXITER for the point budget, ...), also in
 * (*res)->status and message. */
int iso_frf_trace (iso_frf *f, const double p[], const double X0[],
                   iso_frf_progress_fn progress, void *data,
                   iso_frf_result **res);

/* Convenience: alloc + trace + free. */
int iso_frf_run (const iso_model *m, const iso_frf_params *par,
                 iso_frf_progress_fn progress, void *data,
                 iso_frf_result **res);

/* Solves R(X, p) = 0 at fixed p by Newton from X (n values, updated in
 * place).  Returns CONT_OK, CONT_ENOCONV, CONT_ESING or CONT_EMODEL. */
int iso_frf_solve (iso_frf *f, const double p[], double X[]);

/* Output and stability of the HB solution X at p: fills *out and, if
 * stable != NULL, *stable (1/0, -1 if the trace options have no
 * stability).  Returns CONT_OK or an error. */
int iso_frf_point (iso_frf *f, const double X[], const double p[],
                   iso_output *out, int *stable);

#ifdef __cplusplus
}
#endif

#endif /* ISO_FRF_H */
