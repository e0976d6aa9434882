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
 *      Omega (from X = 0, i.e. the linear solution after one step, with
 *      the mean at the static equilibrium on plans with harmonic 0,
 *      iso_static_guess; or from a caller-supplied guess).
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
  ISO_FRF_STAB_VARIATIONAL = 3, /* monodromy of the variational equation by
                                  fixed-step RK4 (flq_variational); Hill
                                  for models without a pointwise force
                                  with local derivatives                  */
  ISO_FRF_STAB_AUTO = 4        /* the default: the variational method
                                  from 2 DOFs on where it applies, else
                                  Hill (Hill's
                                  result depends on the harmonics
                                  covering the linear modes; doc/methods.md,
                                  "Stability from the variational
                                  equation")                              */
};

/* Options of a trace.  Get the defaults from iso_frf_params_default() and
 * change what you need. */
typedef struct
{
  size_t nh;            /* highest harmonic H (>= 1); default 7          */
  size_t nt;            /* AFT samples per period; 0 = default (alias-
                           free for cubic terms, at least the type's
                           default_nt_min)                               */
  int flags;            /* HB_ALL, HB_ODD, or -1 = what the built model
                           needs (iso_model_flags: the type's default
                           unless its response is asymmetric)           */
  double omega_start;   /* Omega of the first point; default 0.5         */
  double omega_end;     /* stop beyond this Omega (> omega_start); 3     */
  int stability;        /* ISO_FRF_STAB_*; default AUTO                  */
  unsigned hill_method; /* FLQ_IMAG / FLQ_VECTOR / FLQ_BOTH; FLQ_IMAG    */
  double stab_tol;      /* Re(lambda) > stab_tol is unstable; 1e-9       */
  double mono_eps;      /* monodromy integration tolerance; 1e-10        */
  int peaks;            /* 1: locate maxima of A1 by the user event      */
  int store_coeffs;     /* 1: keep the coefficients X of every point     */
  cont_params cont;     /* stepper options; ip, lambda_min/max,
                           stability and the detect mask are set by the
                           driver from the fields above                  */
  int checks;           /* 1: run-time checks on every point (doc/methods.md,
                           "Run-time checks"); default 1                 */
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

/* Run-time checks of a trace (doc/methods.md, "Run-time checks"): bits of
 * iso_frf_result.checks, indices b of checks_failed[b] by their order. */
enum
{
  ISO_FRF_CHECK_LIOUVILLE = 1, /* prod mu = exp(-T <tr M^-1 Ct>)          */
  ISO_FRF_CHECK_STRUCTURE = 2, /* conjugate pairs; no NS pair where the
                                  invariant forbids it (one damped DOF)   */
  ISO_FRF_CHECK_EVENT = 4,     /* event label = critical multiplier       */
  ISO_FRF_CHECK_ALIAS = 8,     /* residual at twice the samples           */
  ISO_FRF_CHECK_METHODS = 16,  /* the other stability method agrees       */
  ISO_FRF_CHECK_HCONV = 32     /* harmonic convergence (the whole trace)  */
};
#define ISO_FRF_NCHECKS 6

/* Short static name of the check with bit 'bit' ("liouville",
 * "structure", "event", "aliasing", "methods", "harmonic_convergence"),
 * or "" for another value. */
const char *iso_frf_check_name (int bit);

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
  /* ---- set by iso_frf_cover (zero / NULL from iso_frf_trace) --------- */
  int *segment;         /* per point: the part (0 .. nsegments - 1) it
                           belongs to; NULL when there is one part       */
  size_t nsegments;     /* parts traced (0: not a covering trace)        */
  struct iso_frf_segment *segments; /* nsegments entries (see below)     */
  int covered;          /* 1: every Omega of the range has a point       */
  int hconv_checked;    /* 1: the truncation error was estimated         */
  double hconv_estimate;/* largest relative move of a peak, fold or
                           stability change from H to hconv_href        */
  size_t hconv_href;    /* the H it was compared with                    */
  size_t hconv_recommended; /* H that meets hconv_tol (= H when ok)      */
  double hconv_tol;     /* the tolerance it was checked against          */
  int hconv_ok;         /* 1: hconv_estimate <= hconv_tol                */
  /* ---- where the peaks lie (doc/methods.md, "Peaks, stable peaks and range
   * ends"): ISO_FRF_PEAK_* ---- */
  int peak_where;         /* of peak                                      */
  int peak_at_range_end;  /* 1: peak is the first or last point (a range
                             end, or where an incomplete trace stopped):
                             no peak, the true one lies outside           */
  int has_peak_stable;    /* 1 if peak_stable is set (stability computed
                             and some point stable)                       */
  iso_frf_mark peak_stable; /* the largest A1 on the stable parts; type:
                             CONT_EV_USER a located maximum, an event
                             (fold, stab, ...) where a stable part ends,
                             or CONT_EV_NONE (a grid point)               */
  int peak_stable_where;  /* of peak_stable                               */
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
  /* Run-time checks (doc/methods.md, "Run-time checks"; ISO_FRF_CHECK_*) */
  unsigned *checks;       /* per point: bits of the checks that failed
                             there (0: all passed); NULL if none ran     */
  size_t checks_passed;   /* single checks passed over the trace         */
  size_t checks_failed[ISO_FRF_NCHECKS]; /* points failing check b       */
  double checks_worst[ISO_FRF_NCHECKS];  /* largest defect of check b
                                            (0 when not measured)        */
  double checks_omega[ISO_FRF_NCHECKS];  /* Omega of its first failure   */
} iso_frf_result;

/* Where a peak of iso_frf_result lies (peak_where, peak_stable_where). */
enum
{
  ISO_FRF_PEAK_MAXIMUM = 0,   /* a located interior maximum (dA1/ds = 0)   */
  ISO_FRF_PEAK_GRID = 1,      /* the largest grid value inside the range   */
  ISO_FRF_PEAK_RANGE_END = 2, /* the first or last point: not a peak       */
  ISO_FRF_PEAK_BOUNDARY = 3   /* the end of a stable part: a fold, a
                                 stability change (peak_stable only)       */
};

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
 * model), starting from the guess X0 (n values; NULL = zeros with the
 * mean at the static equilibrium, iso_static_guess).  On return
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


/* ---- Complete curves and harmonic convergence (doc/methods.md,
 * "Coverage of the range" and "Harmonic convergence") -------------------- */

/* iso_frf_trace from Omega = omega0 (in [omega_start, omega_end]) with
 * Omega first moving in the direction dir (+1 up, -1 down); the range
 * still bounds the trace.  iso_frf_trace is omega0 = omega_start, dir =
 * +1.  Returns as iso_frf_trace (CONT_EINVAL for omega0 outside the range
 * or dir not +-1). */
int iso_frf_trace_from (iso_frf *f, const double p[], const double X0[],
                        double omega0, int dir, iso_frf_progress_fn progress,
                        void *data, iso_frf_result **res);

/* Watch of a trace: called after each point recorded after the start
 * with the result so far (read-only; its marks not yet computed).  Return
 * nonzero to end the trace there (status CONT_ESTOPPED, message "stopped
 * by the watch ...").  Set with iso_frf_set_watch (NULL: none; the
 * default); it applies to the traces of f that follow. */
typedef int (*iso_frf_watch_fn) (const iso_frf_result *r, void *data);
void iso_frf_set_watch (iso_frf *f, iso_frf_watch_fn watch, void *data);

/* Recomputes the maxima, peak, folds, bifurcations and unstable intervals
 * of r from its points (for a result assembled from parts: neighbours in
 * different segments are not compared).  Returns CONT_OK or CONT_ENOMEM. */
int iso_frf_result_postprocess (iso_frf_result *r);

/* Start by continuation in the excitation level: the homotopy
 *     H(X, s) = R(X, p) - (1 - s) R(0, p),   s from 0 (X = 0) to 1,
 * traced by pseudo-arclength in s (so folds in s are passed).  For a
 * model whose excitation is a force F_ex and whose nonlinear force
 * vanishes at X = 0 (force-excited models, base-excited models in
 * relative coordinates), H(X, s) = 0 is the response to the level s F_ex
 * (s F, s Zhat); otherwise it is a path from the rest state.  par gives
 * the corrector tolerances (those f was allocated with); the steps are
 * scaled by the size of the linear response at p.  On success X (n
 * values) holds the solution at p and CONT_OK is returned; else
 * CONT_ENOCONV (the path turned back or the corrector failed; X
 * unchanged), CONT_EMODEL, CONT_ENOMEM or CONT_EINVAL. */
int iso_frf_start_level (iso_frf *f, const iso_frf_params *par,
                         const double p[], double X[]);

/* How an end of a part ended (iso_frf_segment). */
enum
{
  ISO_FRF_END_LOW = 0,    /* at omega_start (started or left there)     */
  ISO_FRF_END_HIGH = 1,   /* at omega_end                                */
  ISO_FRF_END_JOINED = 2, /* ran into another part (join: which)        */
  ISO_FRF_END_CLOSED = 3, /* closed on itself (a loop)                   */
  ISO_FRF_END_FAILED = 4, /* the corrector failed (status)               */
  ISO_FRF_END_BUDGET = 5, /* the point budget was spent                  */
  ISO_FRF_END_STOPPED = 6 /* stopped by the progress callback            */
};

/* Short static name of an ISO_FRF_END_* value ("range start", "range
 * end", "joined", "closed loop", "failed", "point budget", "stopped"). */
const char *iso_frf_end_name (int end);

/* One part of a covering trace: points first .. first + count - 1 of the
 * result, in the order of the curve. */
typedef struct iso_frf_segment
{
  size_t first, count;
  double omega_lo, omega_hi;       /* its Omega span                      */
  double omega_first, omega_last;  /* Omega of its first and last point   */
  int end_first, end_last;         /* ISO_FRF_END_* of both ends          */
  int join_first, join_last;       /* part an end ran into, or -1         */
  int level_start;                 /* 1: its start came from
                                      iso_frf_start_level                 */
  int status;                      /* CONT_OK or the failure of an end    */
} iso_frf_segment;

/* Options of iso_frf_cover.  Defaults from iso_frf_cover_default(). */
typedef struct
{
  int cover;        /* 1: trace the other parts until the range is
                       covered (default 1); 0: one trace, as
                       iso_frf_trace (plus the level start)               */
  size_t max_parts; /* traces at most (default 6)                         */
  int level_start;  /* 1: a start Newton misses is sought by
                       iso_frf_start_level (default 1)                    */
  int hconv;        /* 1: estimate the truncation error (default 1)       */
  double hconv_tol; /* relative tolerance on Omega and A1 of the peak,
                       folds and stability changes (default 1e-6)         */
  size_t hconv_hmax;/* largest H compared with or recommended (64)        */
  double hconv_budget; /* the check's short traces may take this multiple
                          of the trace's points, times (H / H_ref)^2 (at
                          least 400), and this multiple of its time (plus
                          5 s), else it is skipped (default 1)            */
} iso_frf_cover_opts;

iso_frf_cover_opts iso_frf_cover_default (void);

/* The FRF of model m with options par (NULL = defaults) over the whole
 * range: iso_frf_trace from omega_start (its start found by
 * iso_frf_start_level when Newton fails); when that branch leaves the
 * range before covering it, turns back, closes on a loop, or leaves at
 * omega_end while another solution exists there, more parts are traced
 * (from omega_end going down; from a point of an uncovered interval both
 * ways), each stopped where it runs into a traced part, at most
 * o->max_parts.  The parts are merged into one result (segment[],
 * segments[]; the marks recomputed); a single part gives exactly the
 * result of iso_frf_trace.  Then, if o->hconv, iso_frf_hconv fills the
 * hconv_* fields.  *res receives the result (NULL only on invalid
 * arguments or no memory).  Returns CONT_OK when the range is covered
 * (covered = 1), else the reason of the first failure (CONT_ENOCONV when
 * no part reaches an uncovered interval; CONT_ESTOPPED when progress
 * asked to stop; CONT_EMAXITER for the point budget). */
int iso_frf_cover (const iso_model *m, const iso_frf_params *par,
                   const iso_frf_cover_opts *o, iso_frf_progress_fn progress,
                   void *data, iso_frf_result **res);

/* Truncation error of the trace r (computed with m, par; r must hold the
 * coefficients X): its located peak, folds and stability changes are
 * located again at H_ref = 2 H + 1 (at most o->hconv_hmax) by short traces
 * from nearby points, and hconv_estimate is the largest relative change
 * max(|dOmega| / Omega, |dA1| / A1) (a peak at a range end: the change of
 * A1 at that Omega).  When it exceeds o->hconv_tol, the marks are located
 * once more at an H between, the error is taken to fall geometrically in
 * H, and hconv_recommended is the smallest H (of the harmonic set's step)
 * predicted to meet the tolerance (at most H_ref).  Sets hconv_checked = 0
 * when there is nothing to check or the check would cost more than
 * o->hconv_budget times the trace.  Returns CONT_OK or an error (the
 * result then unchanged but hconv_checked = 0). */
int iso_frf_hconv (const iso_model *m, const iso_frf_params *par,
                   const iso_frf_cover_opts *o, iso_frf_result *r);
/* ---- ranges that contain the answer (iso_frf_range.c) -----------------
 *
 * iso_frf_trace_auto traces the FRF over [omega_start, omega_end] of par
 * and, while the answer is not inside, moves the range ends out and traces
 * again (doc/methods.md, "Ranges"):
 *   - the peak, or the largest stable response, on the first point (the
 *     low end): W0 <- max(W0 / factor, floor);
 *   - the same on the last point at the high end: W1 <- min(W1 factor, cap);
 *   - the branch turned back and left by the low end (a fold pair reaches
 *     below W0): W0 as above;
 * at most max_extensions times.  A retrace that fails where the previous
 * one covered its range is dropped and the previous result kept; a trace
 * stopped by the progress callback (CONT_ESTOPPED) is not retraced. */

/* Options of iso_frf_trace_auto.  Zeros select the defaults. */
typedef struct
{
  double factor;         /* a moved end: W0 / factor, W1 * factor; 2       */
  size_t max_extensions; /* retraces at most; 4                            */
  double omega_floor;    /* W0 never below (> 0); 0: W0 / factor^max_ext.  */
  double omega_cap;      /* W1 never above; 0: W1 * factor^max_ext         */
} iso_frf_auto_params;

/* What iso_frf_trace_auto did. */
typedef struct
{
  double start0, end0;        /* the range it began with                  */
  double omega_start, omega_end; /* the range of the result returned      */
  size_t extensions;          /* retraces kept (0: the first range held)  */
  size_t low, high;           /* times W0 / W1 was moved                  */
  int contained;              /* 1: the peak is a located interior maximum
                                 (or a grid value inside), the largest
                                 stable response is not at an end and the
                                 branch leaves by the high end            */
  char message[256];          /* "" or why the answer is not contained    */
} iso_frf_auto_info;

/* The FRF of the built model m (borrowed) with options par (NULL =
 * defaults; par->peaks is forced on) at the parameter vector p (NULL = the
 * model's), range extended as above (ap NULL = defaults).  *res and the
 * return value as for iso_frf_trace (the result kept); *info (may be NULL)
 * says which range was used and whether it was extended.  CONT_EINVAL for
 * bad arguments (factor <= 1, a range with W0 <= 0). */
int iso_frf_trace_auto (const iso_model *m, const iso_frf_params *par,
                        const double p[], const iso_frf_auto_params *ap,
                        iso_frf_progress_fn progress, void *data,
                        iso_frf_result **res, iso_frf_auto_info *info);

#ifdef __cplusplus
}
#endif

#endif /* ISO_FRF_H */
