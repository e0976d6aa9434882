/* isolators/analysis/iso_map.h -- parameter maps of isolator models: Taylor-series
 * validity maps, two-parameter fold (jump-region) maps and generic parallel
 * parameter sweeps (doc/methods.md).
 *
 * Part of isocont.  Licence: GPL (as GSL).
 *
 * All grid computations are split into independent cells: every cell is
 * solved from scratch (no warm start from a neighbour), so the result of a
 * cell depends only on its parameters, never on the order of evaluation.
 * With OpenMP (configure default when available) the cells run in parallel
 * with a static schedule, one iso_frf (tracer) per thread, and results are
 * written at the cell's index: the output is identical for any thread
 * count.  For distributed runs, the *_cells functions compute any subset
 * of cells (first, stride), and the *_pack/_unpack helpers turn a cell's
 * result into a fixed number of doubles so that an MPI driver (cli/) can
 * gather them.  The library never prints; progress goes to a callback.
 *
 * Messages: every result keeps the message of its last failure
 * (iso_map_taylor_message, iso_map_folds_message, iso_sweep_message; ""
 * if none).  Only the functions that create a result take a caller's
 * buffer (err, errlen), and write to it only when they return no result.
 */
#ifndef ISO_MAP_H
#define ISO_MAP_H

#include <stddef.h>
#include "cont.h"
#include "iso.h"
#include "iso_frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Progress callback of a grid computation: 'done' of 'total' cells are
 * finished.  Called from one thread at a time (inside a critical section);
 * return nonzero to stop (remaining cells are then marked CONT_ESTOPPED). */
typedef int (*iso_map_progress_fn) (size_t done, size_t total, void *data);

/* The subset first, first + stride, ... of ncells cells (stride 0 = 1)
 * that the *_cells functions compute, e.g. rank r of an MPI run of size
 * ranks: first = r, stride = size.  iso_map_cells_count is its number of
 * cells, iso_map_cell_index its k-th cell, first + k stride. */
size_t iso_map_cells_count (size_t ncells, size_t first, size_t stride);
size_t iso_map_cell_index (size_t first, size_t stride, size_t k);

/* ---- The main-branch peak of one FRF ------------------------------------
 *
 * The main branch is continued from Omega = omega_start (close to 0) in
 * Omega by pseudo-arclength (fold passing, unstable parts included, no
 * stability needed).  Its maximum of A1 (T_a for base-excited models) is
 * located exactly as the zero of the user test function
 *     g = dA1/ds = (dA1/da1) t_a1 + (dA1/db1) t_b1,
 * A1 = sqrt(a1^2 + (b1 + Zhat)^2) / Zhat (base-excited, doc/models.md) or
 * sqrt(a1^2 + b1^2) (force-excited), a1, b1 the first-harmonic
 * coefficients of DOF 0, t the unit tangent; g is analytic, so no output
 * callback runs inside the stepper (models whose A1 is something else fall
 * back to a central difference of the model's output along t).
 *
 * The branch is "unbounded" (doc/methods.md: grows without bound within the
 * Omega range; the thesis's "> 100") when its largest A1 is at its last point and
 * the continuation ended there because it (a) left the range at omega_end
 * while still growing, (b) turned back below omega_start without coming
 * down, or (c) exceeded a_big. */

/* Options of a peak trace. */
typedef struct
{
  size_t nh;          /* highest harmonic (default 1)                       */
  double omega_start; /* start of the main branch (default 0.01)            */
  double omega_end;   /* end of the Omega range (default 3)                 */
  double a_big;       /* A1 above this counts as unbounded (default 1e4)    */
  double eps_event;   /* peak location tolerance in arclength (1e-9; the
                         error of Tmax is of its square)                   */
  iso_frf_params frf; /* base options: harmonic set, samples, stepper
                         (stability and the frf peak event are not used;
                         nh, omega_start/end are copied from above)        */
} iso_map_params;

/* Defaults as documented in the struct (ds_max 0.3, max_points 4000).  In
 * Taylor maps, frf.nt = 0 gives the polynomial models the smallest power of
 * two > (order + 1) H (at least 16), which projects them exactly. */
iso_map_params iso_map_params_default (void);

/* Peak of one main branch. */
typedef struct
{
  int status;      /* CONT_OK, or why the trace failed (then Tmax is the
                      largest value reached, and unbounded is 0)          */
  int unbounded;   /* 1: the branch grows without bound (see above)       */
  int exact;       /* 1: the maximum is a located user event; 0: it is the
                      first point (A1 falls from omega_start on) or the
                      last (unbounded)                                    */
  double Tmax;     /* largest A1 on the branch (NaN if no point)          */
  double Omega;    /* Omega there                                         */
  size_t npoints;  /* accepted continuation points                        */
  size_t nfolds;   /* folds passed (sign changes of dOmega/ds)            */
  size_t nfev;     /* residual evaluations of the trace                   */
} iso_map_peak;

/* A reusable tracer for one built model (borrowed; must outlive it): the
 * iso_frf machinery plus a stepper with the analytic peak event.  One per
 * thread.  Returns NULL on error (*status, may be NULL, says why). */
typedef struct iso_map_tracer iso_map_tracer;
iso_map_tracer *iso_map_tracer_alloc (const iso_model *m,
                                      const iso_map_params *par, int *status);
void iso_map_tracer_free (iso_map_tracer *t); /* NULL-safe */

/* Traces the main branch for parameter vector p (iso_model_np values, p[0]
 * ignored; NULL = the model's) and fills *pk.  Returns pk->status. */
int iso_map_tracer_peak (iso_map_tracer *t, const double p[],
                         iso_map_peak *pk);

/* ---- Taylor-series validity map (doc/methods.md) ------------------------
 *
 * For a model with an exact law and an ISO_OPTION "taylor" (qzs): over the
 * grid delta x gamma x xi x Zhat (any axis may have one value), for every
 * cell the exact model's main-branch peak and, per Taylor order n,
 *     E_n = 100 |max T_n - max T_exact| / max T_exact,
 * or "unbounded" when the Taylor branch grows without bound.  Cells are
 * ordered with Zhat fastest, then xi, gamma, delta:
 *     cell = ((id * ng + ig) * nx + ix) * nz + iz. */

/* What to compute.  The arrays are borrowed for the call. */
typedef struct
{
  const char *model;        /* model type name, default "qzs"            */
  size_t nset;              /* extra settings NAME=VALUE applied first   */
  const char *const *set_names;
  const double *set_values;
  size_t norders;           /* Taylor orders (odd), e.g. 3, 5, 7         */
  const int *orders;
  size_t ndelta, ngamma, nxi, nzhat; /* axis lengths (0 = the model's
                                        value, as one point)            */
  const double *delta, *gamma, *xi, *zhat;
  int threads;              /* OpenMP threads, 0 = runtime default       */
} iso_map_taylor_spec;

/* One cell of a Taylor map. */
typedef struct
{
  double delta, gamma, xi, Zhat;
  iso_map_peak exact;
  iso_map_peak *order;      /* norders entries (into the result's pool)  */
  double *E;                /* norders entries: E_n in percent, NaN if
                               unbounded or failed                       */
} iso_map_cell;

/* Result of a Taylor map (owned; free with iso_map_taylor_free). */
typedef struct
{
  size_t ncells, norders;
  int *orders;
  size_t ndelta, ngamma, nxi, nzhat;
  double *delta, *gamma, *xi, *zhat; /* axis values                      */
  iso_map_cell *cells;
  double time_s;            /* wall-clock time of the computation        */
  int threads;              /* threads used                              */
  size_t nfailed;           /* cells with a failed trace                 */
  char message[256];        /* first error, "" if none                   */
  /* private pools */
  iso_map_peak *pool_peak;
  double *pool_E;
} iso_map_taylor_result;

/* Allocates the result for spec (axes, orders; all cells status
 * CONT_ESTOPPED = not computed) after building the models once to check
 * the settings.  Returns CONT_OK, or ISO_EPARAM / ISO_EUNKNOWN /
 * CONT_EINVAL / CONT_ENOMEM with *res = NULL and a message in err
 * (errlen). */
int iso_map_taylor_alloc (const iso_map_taylor_spec *spec,
                          iso_map_taylor_result **res, char *err,
                          size_t errlen);
void iso_map_taylor_free (iso_map_taylor_result *r); /* NULL-safe */

/* Computes the cells first, first + stride, ... of res (stride >= 1; 0, 1
 * = all) in parallel.  Returns CONT_OK if every cell's traces worked, else
 * the status of the failed cell of lowest index, with its message in the
 * result (cells still hold what was computed); CONT_ESTOPPED when the
 * progress callback stopped the map. */
int iso_map_taylor_cells (const iso_map_taylor_spec *spec,
                          const iso_map_params *par,
                          iso_map_taylor_result *res, size_t first,
                          size_t stride, iso_map_progress_fn progress,
                          void *data);

/* Convenience: alloc + all cells.  *res is NULL only if alloc failed
 * (then its message is in err); a failure of the cells is in
 * iso_map_taylor_message (*res). */
int iso_map_taylor (const iso_map_taylor_spec *spec,
                    const iso_map_params *par, iso_map_progress_fn progress,
                    void *data, iso_map_taylor_result **res, char *err,
                    size_t errlen);

/* The first failure of r's cells, "stopped by request", or "" (r->message;
 * valid while r lives). */
const char *iso_map_taylor_message (const iso_map_taylor_result *r);

/* Doubles per cell in the packed form (for MPI gathers). */
size_t iso_map_taylor_packsize (const iso_map_taylor_result *r);
/* Packs / unpacks cell i into / from buf (iso_map_taylor_packsize values). */
void iso_map_taylor_pack (const iso_map_taylor_result *r, size_t i,
                          double buf[]);
void iso_map_taylor_unpack (iso_map_taylor_result *r, size_t i,
                            const double buf[]);

/* Analytic threshold of the pure cubic QZS spring (doc/methods.md): the cubic
 * Taylor branch is unbounded iff Zhat > 2 xi / sqrt(3 gamma delta / 8). */
double iso_map_cubic_threshold (double delta, double gamma, double xi);

/* ---- Fold (jump-region) maps (doc/methods.md) ---------------------------
 *
 * The FRF is traced at the start value of the second parameter q = p[iq];
 * each of its folds (limit points in Omega) is continued in q over [q0, q1]
 * (both directions) with the extended system of cont_fold:
 *     R(X, Omega; q) = 0,  R_X v = 0,  c . v = 1,
 * unknowns (X, v, Omega).  A fold of that curve (dq/ds = 0) is a cusp:
 * there the two folds of the FRF meet and the jump disappears.  Folds
 * that lie on an already traced curve are not traced again.
 *
 * When the FRF at the start has no fold, the range is searched
 * (doc/methods.md, "Fold maps: the search for folds"): the FRF fold count
 * at 9 evenly spaced values of q over [q0, q1] (ends included), then, if
 * none has a fold, at the 8 midpoints; the folds of the FRF at the value
 * with folds nearest the start are continued as above, so a jump region
 * born inside the range is found with its cusp.  The values scanned and
 * their fold counts are kept in the result, and its note says what was
 * found, or that no scanned value has a fold. */

/* One point of a fold curve. */
typedef struct
{
  double param, Omega, A1;
  int cusp; /* 1: this point is a located cusp                            */
} iso_map_fold_point;

typedef struct
{
  size_t npoints;
  iso_map_fold_point *points; /* ordered along the curve (q decreasing
                                 part reversed, then increasing part)    */
  int status;                 /* CONT_OK or why a direction stopped     */
} iso_map_fold_curve;

/* Result of a fold map (owned; free with iso_map_folds_free). */
typedef struct
{
  size_t iparam;            /* index of q in p[]                         */
  char param[32];           /* its name                                  */
  double q0, q1, qstart;
  size_t ncurves;
  iso_map_fold_curve *curves;
  size_t ncusps;
  iso_map_fold_point *cusps;
  size_t nfolds_start;      /* folds of the FRF at qstart                */
  int status;               /* CONT_OK or the first failure             */
  char message[256];
  double time_s;
  /* The search for folds (above), when the FRF at qstart has none. */
  double qtrace;            /* q of the FRF whose folds were continued:
                               qstart, a scanned value, or NaN (none)   */
  size_t nfolds_trace;      /* folds of that FRF                         */
  size_t nscan;             /* FRFs of the search (0 if none), qstart
                               included, in ascending q                 */
  double *scan_param;       /* nscan values of q                         */
  int *scan_nfolds;         /* their fold counts (-1: trace failed)     */
  char note[256];           /* "" if the start FRF had folds, else what
                               the search found or why the map is empty */
} iso_map_folds_result;

/* Options of a fold map. */
typedef struct
{
  iso_map_params map;       /* FRF at the start (nh, Omega range, ...)   */
  double ds, ds_max;        /* steps of the fold continuation (0.01, 0.05;
                               in the scaled arclength of libcont)       */
  size_t max_points;        /* per direction and curve (default 2000)    */
  double omega_max;         /* stop a curve when Omega exceeds this
                               (default 20: fold escaping to infinity)   */
  iso_map_progress_fn progress; /* optional (NULL): called during the
                               start FRF with done = 0, total = 0, then
                               after every fold-curve point with the
                               points so far and the budget (2 max_points
                               per fold of the start FRF); nonzero stops
                               the map with CONT_ESTOPPED, keeping the
                               points traced                             */
  void *progress_data;      /* passed to progress                       */
} iso_map_folds_params;

iso_map_folds_params iso_map_folds_params_default (void);

/* Fold map of the built model m in its group 'param' over [q0, q1],
 * starting at qstart (NaN: the model's value if it lies inside (q0, q1),
 * else the middle of the range).
 * *res receives a new result (NULL only on bad arguments / no memory).
 * Returns CONT_OK, or the first failure (message in (*res)->message). */
int iso_map_folds (const iso_model *m, const char *param, double q0,
                   double q1, double qstart,
                   const iso_map_folds_params *par,
                   iso_map_folds_result **res);
void iso_map_folds_free (iso_map_folds_result *r); /* NULL-safe */

/* The first failure of the fold map r, or "" (r->message; valid while r
 * lives). */
const char *iso_map_folds_message (const iso_map_folds_result *r);

/* ---- Generic sweeps ------------------------------------------------------
 *
 * The Cartesian product of value lists of any model parameters (groups,
 * physical parameters or options; the last named parameter varies
 * fastest).  Per cell: the FRF by iso_frf_trace (with stability) and its
 * summary.  When every swept parameter is a group, one model and one
 * iso_frf per thread are reused with the cell's p vector; otherwise the
 * model is rebuilt per cell (base settings, then the cell's values). */

typedef struct
{
  const char *model;
  size_t nset;                  /* base settings / presets, in order     */
  const char *const *set_args;  /* "NAME=VALUE" or "@PRESET"             */
  size_t nparams;               /* swept parameters                      */
  const char *const *names;
  const size_t *nvalues;        /* values per parameter                  */
  const double *const *values;
  int threads;                  /* 0 = runtime default                   */
  /* Optional (trailing, so zero-initialised specs keep working): the
   * model type itself, used instead of looking 'model' up in the
   * registry (run-time types, e.g. a system file's nsys_model_type;
   * borrowed, must outlive the sweep). */
  const iso_model_type *type;
  /* Optional (trailing): non-NULL traces every cell by
   * iso_frf_trace_auto with these options (--range auto), from the range
   * of the FRF options. */
  const iso_frf_auto_params *range_auto;
} iso_sweep_spec;

/* Summary of one cell. */
typedef struct
{
  int status;                   /* of the trace (CONT_OK: range covered) */
  double Tmax, Omega;           /* peak of A1 (located if exact)         */
  int exact;                    /* peak located by the event             */
  int stable;                   /* stability at the peak (1/0/-1)        */
  size_t nfolds;                /* folds (jumps) in the range            */
  double fold[4];               /* Omega of the first four folds         */
  size_t nunstable;             /* unstable Omega intervals              */
  size_t npoints;
  /* Trailing: where the peak lies and the stable peak (iso_frf_result's
   * peak_at_range_end, peak_stable) and the Omega range traced. */
  int at_range_end;             /* 1: Tmax is on a range end: no peak    */
  double Tmax_stable, Omega_stable; /* largest stable A1 (NaN: none)      */
  int stable_at_range_end;      /* 1: Tmax_stable is on a range end      */
  double range[2];              /* the Omega range traced                */
} iso_sweep_cell;

typedef struct
{
  size_t ncells, nparams;
  char (*names)[32];
  double *values;               /* ncells * nparams: the cell's values   */
  iso_sweep_cell *cells;
  double time_s;
  int threads;
  size_t nfailed;
  char message[256];
} iso_sweep_result;

/* Allocates the result (cells not computed: status CONT_ESTOPPED) and
 * checks the spec by building the model once.  Returns CONT_OK or an error
 * with *res = NULL and a message in err. */
int iso_sweep_alloc (const iso_sweep_spec *spec, iso_sweep_result **res,
                     char *err, size_t errlen);
void iso_sweep_free (iso_sweep_result *r); /* NULL-safe */

/* Computes cells first, first + stride, ... with FRF options par
 * (NULL = iso_frf_params_default).  Returns CONT_OK, or the status of the
 * failed cell of lowest index (ISO_EPARAM if the base settings fail;
 * CONT_ESTOPPED when the progress callback stopped the sweep), with its
 * message in the result. */
int iso_sweep_cells (const iso_sweep_spec *spec, const iso_frf_params *par,
                     iso_sweep_result *res, size_t first, size_t stride,
                     iso_map_progress_fn progress, void *data);

/* The first failure of r's cells, "stopped by request", or "" (r->message;
 * valid while r lives). */
const char *iso_sweep_message (const iso_sweep_result *r);

/* Packed form of a cell (for MPI gathers). */
size_t iso_sweep_packsize (void);
void iso_sweep_pack (const iso_sweep_result *r, size_t i, double buf[]);
void iso_sweep_unpack (iso_sweep_result *r, size_t i, const double buf[]);

/* Number of OpenMP threads a grid call with 'threads' (0 = default) would
 * use (1 without OpenMP). */
int iso_map_threads (int threads);

#ifdef __cplusplus
}
#endif

#endif /* ISO_MAP_H */
