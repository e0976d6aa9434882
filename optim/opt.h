/* optim/opt.h -- NLopt optimisation of isolator designs (doc/methods.md).
 *
 * Part of isocont.  A thin layer over NLopt: the design variables are
 * settings of an isolator model (dimensionless groups such as Fs_hat,
 * delta, gamma, xi, or SI physical parameters such as Fs in N), each with
 * bounds; the objective and the constraints are small expressions over
 * response measures of the frequency response and over parameters
 * (opt_problem_set_objective).  NLopt's own conventions stay visible:
 * algorithms are nlopt_algorithm values (or their names), and NLopt's
 * result of a run is in opt_result.status; the functions return the
 * library's status codes like those of libcont and libiso.
 *
 * Mapping of a design onto the model.  Every evaluation re-resolves the
 * model's settings: the base settings (opt_problem_set / _preset, in
 * order), then one setting NAME=value per design variable, then
 * Zhat=level for excitation levels, are handed to the type's resolve(),
 * which yields the groups p[1..] (a physical variable such as Fs is thus
 * converted with the current m, kv, kf, a exactly as --set Fs=... would
 * be).  The iso_frf machinery is allocated once for the base model and
 * traced with that p, so nothing is rebuilt per evaluation.  Options
 * (ISO_OPTION, e.g. df) cannot be design variables.
 *
 * Optimisation runs in normalised coordinates t_i = (x_i - lo_i) /
 * (hi_i - lo_i) in [0, 1]; designs are reported in the variables' units.
 *
 * Evaluation of a design (one per distinct point NLopt asks for; the
 * constraints reuse it):
 *   - trace: pseudo-arclength continuation of the branch over the Omega
 *     range (iso_frf_trace), warm-started at the range start from the
 *     solution of the nearest earlier design (normalised distance); the
 *     peak is the located maximum of T_a over the whole continued curve,
 *     unstable parts included (worst case);
 *   - direct peak solve: maximises T_a(Omega) on the branch by Brent's
 *     method, each T_a(Omega) a Newton solve at fixed Omega warm-started
 *     from the nearest Omega already solved, starting from the located
 *     peak of the nearest earlier design.  Used (OPT_EVAL_AUTO) only when
 *     every measure allows it and the nearest design was traced or
 *     solved with no fold and a single located maximum in the range; a
 *     failed direct solve falls back to a trace.  It assumes the branch
 *     keeps that shape between neighbouring designs; the final trace of
 *     the best design checks this (a difference is reported in the
 *     status text), and OPT_EVAL_TRACE avoids the assumption.
 *   - point measures (phase@W, isolation@W) are Newton solves at Omega =
 *     W, warm-started from the trace point where the branch first
 *     crosses W, or the nearest earlier design's solution at W; with a
 *     trace the phase is unwrapped against the branch (otherwise it is the
 *     model's value in (-180, 180]).
 * A failed evaluation (the model rejects the parameters, the continuation
 * or a solve fails, a measure is undefined) is recorded in the history
 * with its reason; with OPT_FAIL_PENALTY its objective is the worst
 * objective seen so far plus opt_params.penalty, with OPT_FAIL_STOP (and
 * always on out-of-memory) the run ends by nlopt_force_stop and NLopt
 * returns the best point found so far.
 *
 * After the run the best design is traced once more (with Hill
 * stability) and its objective and constraint values are recomputed from
 * that trace; those are the values reported (opt_problem_result).
 */
#ifndef OPT_H
#define OPT_H

#include <stddef.h>
#include <nlopt.h>
#include "iso.h"
#include "iso_frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Status codes of libopt.  The codes of the three libraries are
 * disjoint: libcont 3..-11 (cont.h), libiso -101.. (iso.h), libopt
 * -201..; libopt functions also return codes of the libraries below it.
 * Every code is listed in doc/errors.md. */
enum
{
  OPT_ESPEC = -201,  /* objective/constraint/variable spec invalid      */
  OPT_EEVAL = -202,  /* an evaluation failed (message says why)          */
  OPT_ENLOPT = -203  /* NLopt rejected the setup or its run failed      */
};

/* Text of any status code of libopt, libiso or libcont (static; never
 * NULL; "unknown status" only for a value that is no code). */
const char *opt_strerror (int status);

/* Evaluation modes (opt_params.eval_mode). */
enum
{
  OPT_EVAL_AUTO = 0,  /* direct peak solve where valid, else trace       */
  OPT_EVAL_TRACE = 1  /* continuation at every evaluation                */
};

/* What a failed evaluation does (opt_params.on_failure). */
enum
{
  OPT_FAIL_PENALTY = 0, /* record, return worst-so-far + penalty          */
  OPT_FAIL_STOP = 1     /* record, nlopt_force_stop                        */
};

/* Options.  Get them from opt_params_default() and change what you need;
 * they are copied at opt_problem_alloc. */
typedef struct
{
  nlopt_algorithm algorithm;       /* default NLOPT_LN_COBYLA             */
  nlopt_algorithm local_algorithm; /* for G_MLSL*, AUGLAG: LN_COBYLA      */
  size_t multistart;               /* starts (>= 1); start 0 is x0 or the
                                      box centre, the others uniform in
                                      the box from the seed              */
  unsigned long seed;              /* seed of the starts and of NLopt's
                                      stochastic algorithms (nlopt_srand)*/
  int maxeval;                     /* evaluations per start; 0 = 100 for
                                      local, 200 for global algorithms   */
  double maxtime;                  /* per start (s); 0 = none            */
  double xtol_abs;                 /* in normalised coordinates; 1e-5    */
  double ftol_abs;                 /* objective change; 0 = unused       */
  double initial_step;             /* normalised; 0.1                    */
  double constraint_tol;           /* NLopt constraint tolerance; 1e-9   */
  double penalty;                  /* added to the worst objective for a
                                      failed evaluation; 10              */
  double penalty_weight;           /* algorithms without constraint
                                      support: objective + weight *
                                      sum max(0, c_i)^2; 1e4             */
  int eval_mode;                   /* OPT_EVAL_*                          */
  int on_failure;                  /* OPT_FAIL_*                          */
  double peak_step;                /* first step of the direct peak
                                      search, relative to the peak Omega
                                      (at least 0.1); 0.01              */
  double peak_tol;                 /* Omega tolerance of it; 1e-7        */
  iso_frf_params frf;              /* FRF options: nh, range (omega_start
                                      .. omega_end), continuation; the
                                      stability of evaluations is set
                                      from the specs (Hill only when
                                      peak-stable is used)               */
  int (*stop) (void *data);        /* NULL (default), or polled after every
                                      evaluation: nonzero ends the run like
                                      OPT_FAIL_STOP (nlopt_force_stop, no
                                      further starts, status text "forced
                                      stop: stopped by the caller ..."); the
                                      best design so far is still verified
                                      and reported                       */
  void *stop_data;                 /* handed to stop                      */
} opt_params;

opt_params opt_params_default (void);

/* One evaluation, as recorded in the history. */
typedef struct
{
  size_t index;       /* 0-based evaluation number                        */
  size_t start;       /* multistart run it belongs to                     */
  const double *x;    /* design, nvar values (variables' units)           */
  double objective;   /* value of the objective (NaN if failed)           */
  double fvalue;      /* value returned to NLopt (penalised if failed)    */
  const double *c;    /* constraint values as specified: lhs - rhs for
                         <=, rhs - lhs for >= (feasible <= 0); ncons     */
  int status;         /* CONT_OK, or the failure code (opt_strerror)      */
  const char *mode;   /* "trace", "direct", "mixed" or "none"             */
  const char *message;/* "" or the reason of a failure                    */
  double time_s;      /* wall time of this evaluation                     */
} opt_record;

/* The outcome of opt_problem_solve (views valid until the problem is
 * freed or solved again). */
typedef struct
{
  nlopt_result status;        /* NLopt's result (> 0 success)             */
  const char *status_text;    /* "success", "xtol reached", "forced stop: ..." */
  const double *x;            /* best design, nvar values                 */
  double objective;           /* objective recomputed at x from a trace   */
  double objective_opt;       /* objective as seen by the optimiser       */
  const double *c;            /* constraint values at x (recomputed)      */
  const int *satisfied;       /* c_i <= tolerance                          */
  size_t evaluations;         /* objective evaluations (all starts)       */
  size_t failed;              /* failed evaluations                        */
  size_t traces, direct;      /* evaluations by trace / direct solve      */
  double time_s;              /* wall time of the solve                    */
  int verified;               /* 1: the final trace succeeded              */
} opt_result;

typedef struct opt_problem opt_problem;

/* Allocates a problem for model type T (from iso_model_lookup) with
 * options par (copied; NULL = defaults).  Returns NULL on allocation
 * failure or bad arguments (*status, may be NULL, says which). */
opt_problem *opt_problem_alloc (const iso_model_type *T, const opt_params *par,
                                int *status);
void opt_problem_free (opt_problem *op); /* NULL-safe */

/* Base settings, applied in order before the design variables, exactly
 * like isocont frf --set / --preset.  Return CONT_OK, ISO_EUNKNOWN (no
 * such parameter or preset) or CONT_EINVAL (syntax). */
int opt_problem_set (opt_problem *op, const char *assignment); /* NAME=VALUE */
int opt_problem_preset (opt_problem *op, const char *name);

/* Adds design variable NAME in [lo, hi] (lo < hi, finite).  NAME is any
 * group or physical parameter of the model (not an option).  Returns
 * CONT_OK, ISO_EUNKNOWN or OPT_ESPEC. */
int opt_problem_add_var (opt_problem *op, const char *name, double lo,
                         double hi);
/* Parses "NAME:LO:HI[,NAME:LO:HI...]" and adds each. */
int opt_problem_add_vars (opt_problem *op, const char *list);

/* Objective (minimised): an expression of
 *   numbers, + - * / and parentheses;
 *   measures: peak (max T_a over the range, whole curve), peak-stable
 *   (stable parts only), robust-peak and robust-mean (max/mean of peak
 *   over the levels), phase@W (phase of T_a at Omega = W in degrees,
 *   negative = lag), lag@W (= -phase@W), phase-band@W (min phase over the
 *   traced branch from the range start to W), lag-band@W, isolation@W
 *   (T_a at Omega = W), onset (first Omega above the peak region with T_a
 *   < 1), folds (number of folds in the range);
 *   parameters: design variables and other settings by name (their
 *   current value), groups (resolved value), constants g = 9.80665 and pi.
 * Example: "peak+0.05*lag@0.3".  Returns CONT_OK or OPT_ESPEC (message in
 * opt_problem_errmsg). */
int opt_problem_set_objective (opt_problem *op, const char *spec);

/* Constraint "EXPR>=EXPR" or "EXPR<=EXPR" (also > and <, identical), or
 * the keywords "no-fold" (folds<=0) and "not-bistable"
 * (1+gamma*(1-delta)>=0).  Example: "phase@0.3>=-5", "Fs>=m*g".  Handed to
 * NLopt as inequality constraints when the algorithm supports them
 * (COBYLA, ISRES, AUGLAG, ...), else added to the objective as an exterior
 * quadratic penalty (opt_params.penalty_weight).  Returns CONT_OK or
 * OPT_ESPEC. */
int opt_problem_add_constraint (opt_problem *op, const char *spec);

/* Excitation levels Zhat_i for robust-peak / robust-mean (the model must
 * have a group "Zhat").  Other measures use the nominal Zhat of the base
 * settings.  Returns CONT_OK or OPT_ESPEC. */
int opt_problem_set_levels (opt_problem *op, size_t n, const double zhat[]);

/* Runs the optimisation.  x (nvar values) is the start of the first run
 * on input (NULL = box centre) -- it is not changed; the best design is in
 * opt_problem_result, NLopt's result in its status.  The history is
 * cleared first.  Returns
 *   CONT_OK     NLopt succeeded and the best design was verified;
 *   OPT_EEVAL   no evaluation succeeded, or the verifying trace failed;
 *   OPT_ENLOPT  NLopt rejected the setup (no result) or its run failed;
 *   CONT_ESTOPPED  the stop hook ended the run (opt_params.stop);
 *   another code: the specs or the base model are invalid (OPT_ESPEC,
 *   ISO_EPARAM, ..., no result) or memory ran out (CONT_ENOMEM).
 * With a result (opt_problem_result not NULL) the best design so far is
 * reported also on failure.  opt_problem_errmsg says why on failure. */
int opt_problem_solve (opt_problem *op, const double x[]);

/* Evaluates one design x (nvar values) by a trace with Hill stability
 * (no optimiser, no warm start from earlier solves): value of the
 * objective in *f and constraint values in c (ncons, may be NULL).
 * Returns CONT_OK or the failure status (message in opt_problem_errmsg). */
int opt_problem_evaluate (opt_problem *op, const double x[], double *f,
                          double c[]);

/* Result of the last solve; NULL before. */
const opt_result *opt_problem_result (const opt_problem *op);

/* Traced FRF of the best design at the nominal level (owned by op; NULL
 * if not verified) and the coefficients' plan. */
const iso_frf_result *opt_problem_best_frf (const opt_problem *op);
const hb_plan *opt_problem_plan (const opt_problem *op);
/* The base model (built at the first solve/evaluate; NULL before). */
const iso_model *opt_problem_model (const opt_problem *op);
/* Groups vector p (np values) of the best design (nominal level). */
const double *opt_problem_best_p (const opt_problem *op);

/* Number of design variables. */
size_t opt_problem_nvar (const opt_problem *op);
/* Name of variable i (owned by op; NULL if i is out of range). */
const char *opt_problem_var_name (const opt_problem *op, size_t i);
/* Bounds of variable i (either pointer may be NULL; untouched if i is out
 * of range). */
void opt_problem_var_bounds (const opt_problem *op, size_t i, double *lo,
                             double *hi);
/* Number of constraints. */
size_t opt_problem_ncons (const opt_problem *op);
/* Constraint i as given (owned by op; NULL if out of range). */
const char *opt_problem_cons_spec (const opt_problem *op, size_t i);
/* The objective as given (owned by op; NULL if none set). */
const char *opt_problem_objective_spec (const opt_problem *op);
/* Number of history records (evaluations of the last solve). */
size_t opt_problem_nhistory (const opt_problem *op);
/* Record i of the history (view valid until the next solve/free; NULL if
 * out of range). */
const opt_record *opt_problem_history (const opt_problem *op, size_t i);
/* Message of the last failure of a call on op, naming the parameter,
 * spec or reason ("" if none; owned by op). */
const char *opt_problem_errmsg (const opt_problem *op);

#ifdef __cplusplus
}
#endif

#endif /* OPT_H */
