/* tests/t_stress.c -- randomized stress of the FRF numerics.
 *
 * Draws random but valid parameter sets per model (fixed seed; case c of
 * model k uses seed STRESS_SEED + 1000003 k + c, so every case can be
 * replayed alone with --model NAME --case c) -- dimensionless groups
 * over their valid ranges with nasty corners (near-QZS stiffness, tiny
 * damping, huge excitation, high Taylor orders), H = 1..25, Omega
 * ranges, step sizes -- traces the FRF with Hill stability (iso_frf_trace)
 * and checks each trace against independent criteria:
 *   bound     it terminates: points <= max_points, wall time below the
 *             bound (a progress callback stops overlong traces, which is
 *             then a failure), evaluations bounded;
 *   finite    every output number (Omega, A1, phase, xmax, T_r where
 *             defined, the coefficients) is finite;
 *   residual  every point satisfies R(X, p) = 0 to tolerance, re-evaluated
 *             with hb_model_residual (not the stepper's own check);
 *   folds     the direction of Omega reverses exactly at the reported
 *             folds, and stability changes across every fold (a
 *             saddle-node moves one real Floquet multiplier through +1)
 *             and nowhere else without a reported event;
 *   status    an early stop has an error status and a message; a full
 *             trace ends beyond omega_end.
 * One TAP line per model and criterion; diagnostics name the failing
 * cases.  Count per model: argv[1] / --count N, else $ISOCONT_STRESS_N,
 * else a small default for "make check" (make check-stress runs 10 000),
 * which also replays the regression cases listed in regress[].  Every
 * trace is capped at MAX_EVALS residual evaluations (cont_params
 * max_evals; reaching it is an early stop with CONT_EMAXITER).
 *
 * Usage: t_stress [--count N] [--model NAME] [--case C] [--verbose|--dump]
 *                 [--first F] [--cases C1,C2,...] [--report R]
 * (--dump lists the points of the trace; --first F runs cases F ..
 * F + N - 1 (chunks of a long run); --cases runs only the listed
 * cases of the selected model(s); --report R prints up to R
 * failing cases per model and criterion, default 5). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_rng.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "tap.h"

#define STRESS_SEED 20261214ul
#define DEFAULT_COUNT 40
#define TIME_BOUND_S 30.0 /* per trace */
#define MAX_POINTS 200
#define MAX_EVALS 300000 /* residual evaluations per trace (cont_params) */
#define BOUND_EVALS 400000 /* more is a failure of the cap */
#define MAX_LIST 4096 /* cases in a --cases list */
static size_t max_report = 5; /* diagnostics per model and criterion */

enum
{
  C_BOUND,
  C_FINITE,
  C_RESID,
  C_FOLDS,
  C_STATUS,
  C_BUILD,
  NCRIT
};
static const char *const crit_name[NCRIT]
    = { "terminates within the bound", "every output number is finite",
        "every point satisfies the residual (re-evaluated)",
        "folds reverse Omega and change stability; no unexplained "
        "stability change",
        "an early stop has an error status and a message",
        "valid draws are accepted by the model" };

/* The model variants under stress. */
typedef struct
{
  const char *label; /* for TAP lines and --model */
  const char *type;  /* registry name */
} variant;
static const variant variants[] = {
  { "linear", "linear" },       { "duffing", "duffing" },
  { "qzs-exact", "qzs" },       { "qzs-taylor", "qzs" },
  { "friction1", "friction1" }, { "friction2", "friction2" },
  { "rubber", "rubber" },
};
#define NVAR (sizeof variants / sizeof variants[0])

/* Regression cases (>= DEFAULT_COUNT) replayed by "make check" besides
 * cases 0..DEFAULT_COUNT-1: each failed with the stepper of 277434f.
 * linear: steps over a sharp resonance loop (spurious fold/peak pairs,
 * an endless event ping-pong: 4492), jumps from the outgoing onto the
 * incoming side of the loop (6778); duffing: a stability change located
 * after a peak that already had the new stability (3140), a fold next to
 * a peak dropped as its duplicate (5252), multiplier through +1 without
 * a fold labelled "fold" (class of cases 3, 21); qzs, rubber: spurious
 * folds at sharp peaks; friction1: stability changes within the count's
 * tolerance of |mu| = 1 not located (104, 102, 140, 163), CONT_OK inside
 * the range when the branch turned just before the end (8577); rubber
 * 4955 (found with the new stepper): flickering NS events exhausted the
 * events per step and the fold behind them went unlabelled; rubber 6119:
 * an S-bend inside one step (t_lambda of one sign at both ends, of the
 * other at the NS event point between), its first fold unlabelled;
 * friction2 7599: the trace ends 2e-10 past a fold (a fold at the end
 * of the data, not a missing reversal); rubber 8151: the trace ends at a
 * fold reported at the point after it (a corner step), whose reversal the
 * data do show. */
static const char *const regress[NVAR] = {
  "1692,2000,2399,3519,4492,4870,6778,6822",
  "371,400,404,455,3140,5252",
  "2506,2786,3774,4561",
  "244,364,434,445",
  "102,104,140,163,8577",
  "7599",
  "69,138,169,203,4955,6119,8151",
};

typedef struct
{
  size_t cases, fails[NCRIT], reported[NCRIT];
  size_t points, early, stopped_by_status[16];
  double max_resid, max_time, time;
  int dump;
  size_t fold_extra, fold_missed, fold_nostab, stab_unexplained;
  size_t fold_unresolved; /* folds at a trace end, not checked */
} stats;

typedef struct
{
  clock_t t0;
  double bound;
  int hit;
} watchdog;

static double
wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
progress (size_t npoints, double omega, double A1, void *data)
{
  watchdog *w = data;
  (void) npoints;
  (void) omega;
  (void) A1;
  if ((double) (clock () - w->t0) / CLOCKS_PER_SEC > w->bound)
    {
      w->hit = 1;
      return 1;
    }
  return 0;
}

static double
unif (gsl_rng *r, double a, double b)
{
  return a + (b - a) * gsl_rng_uniform (r);
}

static double
logu (gsl_rng *r, double a, double b)
{
  return exp (unif (r, log (a), log (b)));
}

/* Damping ratio: mostly moderate, sometimes tiny (nasty corner). */
static double
draw_damping (gsl_rng *r, double hi)
{
  return gsl_rng_uniform (r) < 0.15 ? logu (r, 1e-5, 1e-3)
                                    : logu (r, 1e-3, hi);
}

/* Stiffness ratio gamma of a QZS-type geometry: gamma (delta - 1) <= 1;
 * near-QZS (within 1e-4..1e-2 of the threshold) in 30 % of the draws. */
static double
draw_gamma (gsl_rng *r, double delta)
{
  double q = 1.0 / (delta - 1.0), u = gsl_rng_uniform (r);
  if (u < 0.1)
    return q; /* exactly QZS */
  if (u < 0.3)
    return q * (1.0 - logu (r, 1e-4, 1e-2));
  return q * unif (r, 0.1, 0.98);
}

/* Settings and trace options of one random case.  Returns the number of
 * settings written to names/values. */
static size_t
draw_case (gsl_rng *r, size_t k, const char *names[], double values[],
           iso_frf_params *par)
{
  size_t n = 0, u;
  double w0, w1, delta, huge = gsl_rng_uniform (r) < 0.1;
#define SET(nm, v)                                                          \
  do                                                                        \
    {                                                                       \
      names[n] = (nm);                                                      \
      values[n] = (v);                                                      \
      n++;                                                                  \
    }                                                                       \
  while (0)
  *par = iso_frf_params_default ();
  /* H: mostly small, up to 25 in 5 % of the cases. */
  u = gsl_rng_uniform_int (r, 100);
  par->nh = u < 85 ? 1 + gsl_rng_uniform_int (r, 5)
            : u < 97 ? 6 + gsl_rng_uniform_int (r, 10)
                     : 16 + gsl_rng_uniform_int (r, 10);
  w0 = unif (r, 0.05, 1.5);
  w1 = w0 + unif (r, 0.2, 3.5);
  par->omega_start = w0;
  par->omega_end = w1;
  par->cont.ds = logu (r, 1e-3, 0.1);
  par->cont.ds_max = par->cont.ds * unif (r, 1.0, 10.0);
  if (par->cont.ds_max > 0.5)
    par->cont.ds_max = 0.5;
  par->cont.max_points = MAX_POINTS;
  par->cont.max_evals = MAX_EVALS; /* ends with CONT_EMAXITER */
  par->store_coeffs = 1;
  par->stability = ISO_FRF_STAB_HILL;
  switch (k)
    {
    case 0: /* linear */
      SET ("xi", draw_damping (r, 0.7));
      SET ("Zhat", huge ? logu (r, 1, 100) : logu (r, 1e-3, 1));
      break;
    case 1: /* duffing (force-excited) */
      SET ("zeta", draw_damping (r, 0.3));
      SET ("beta", gsl_rng_uniform (r) < 0.2 ? -unif (r, 0, 0.05)
                                             : logu (r, 1e-3, 5));
      SET ("F", huge ? logu (r, 1, 10) : logu (r, 1e-3, 0.5));
      break;
    case 2: /* qzs exact */
    case 3: /* qzs Taylor */
      delta = unif (r, 1.2, 4.0);
      SET ("delta", delta);
      SET ("gamma", draw_gamma (r, delta));
      SET ("xi", draw_damping (r, 0.2));
      SET ("Zhat", huge ? logu (r, 0.1, 0.5) : logu (r, 1e-3, 0.1));
      if (gsl_rng_uniform (r) < 0.2)
        SET ("xi_h", unif (r, 0, 0.1));
      if (k == 3)
        SET ("taylor", (double) (1 + 2 * gsl_rng_uniform_int (r, 8)));
      break;
    case 4: /* friction1 */
    case 5:
      /* The friction default of 1024 AFT samples makes a trace cost
       * seconds; the stress draws 128 or 256 (still >> 2 H + 1). */
      par->nt = gsl_rng_uniform (r) < 0.5 ? 128 : 256;
      if (par->nh > 12 && gsl_rng_uniform (r) < 0.7)
        par->nh = 12;
      if (k == 5)
        goto friction2;
      delta = unif (r, 1.3, 3.0);
      SET ("delta", delta);
      SET ("gamma", draw_gamma (r, delta));
      SET ("xi", draw_damping (r, 0.1));
      SET ("Zhat", huge ? logu (r, 0.1, 0.4) : logu (r, 5e-3, 0.08));
      SET ("Fs_hat", logu (r, 1e-4, 0.05));
      break;
    friction2: /* friction2 */
      delta = unif (r, 1.3, 3.0);
      SET ("delta", delta);
      SET ("gamma", draw_gamma (r, delta));
      SET ("kappa", unif (r, 0.02, 0.8));
      SET ("xi", draw_damping (r, 0.1));
      SET ("Zhat", huge ? logu (r, 0.1, 0.4) : logu (r, 5e-3, 0.08));
      SET ("Fs_hat", logu (r, 1e-4, 0.03));
      break;
    default: /* rubber */
      /* monostable: 1 + 2 gstc (1 - delta) >= 0 (near the limit in 20 %) */
      delta = unif (r, 1.02, 1.3);
      SET ("delta", delta);
      SET ("gstc", (gsl_rng_uniform (r) < 0.2 ? 1.0 - logu (r, 1e-4, 1e-2)
                                              : unif (r, 0.05, 0.98))
                       / (2.0 * (delta - 1.0)));
      SET ("xi", draw_damping (r, 0.1));
      SET ("Zhat", huge ? logu (r, 0.05, 0.2) : logu (r, 1e-3, 0.05));
      break;
    }
#undef SET
  return n;
}

static void
fail (stats *S, int c, const char *label, size_t cs, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__ ((format (printf, 5, 6)))
#endif
    ;

static void
fail (stats *S, int c, const char *label, size_t cs, const char *fmt, ...)
{
  va_list ap;
  S->fails[c]++;
  if (S->reported[c]++ >= max_report)
    return;
  printf ("# %s case %zu (t_stress --model %s --case %zu): ", label, cs,
          label, cs);
  va_start (ap, fmt);
  vprintf (fmt, ap);
  va_end (ap);
  printf ("\n");
}

static const char *
settings_str (size_t n, const char *const names[], const double values[],
              const iso_frf_params *par, char *buf, size_t len)
{
  size_t i, o = 0;
  o += (size_t) snprintf (buf + o, len - o, "H=%zu range=%g:%g ds=%g/%g",
                          par->nh, par->omega_start, par->omega_end,
                          par->cont.ds, par->cont.ds_max);
  for (i = 0; i < n && o < len; i++)
    o += (size_t) snprintf (buf + o, len - o, " %s=%.9g", names[i],
                            values[i]);
  return buf;
}

/* Index of the nearest point < i (dir -1) or > i (dir +1) with known
 * stability, or (size_t) -1. */
static size_t
known_stab (const iso_frf_result *res, size_t i, int dir)
{
  size_t j = i;
  for (;;)
    {
      if (dir < 0 && j == 0)
        return (size_t) -1;
      j = dir < 0 ? j - 1 : j + 1;
      if (j >= res->npoints)
        return (size_t) -1;
      if (res->stable[j] >= 0 && res->event[j] != CONT_EV_FOLD)
        return j;
    }
}

static int
near_mark (const iso_frf_result *res, size_t i0, size_t i1)
{
  size_t j;
  for (j = i0; j <= i1 && j < res->npoints; j++)
    if (res->event[j] != CONT_EV_NONE && res->event[j] != CONT_EV_USER)
      return 1;
  return 0;
}

/* Runs case cs of variant k; updates S. */
static void
run_case (size_t k, size_t cs, stats *S, int verbose)
{
  const variant *V = &variants[k];
  const char *names[16];
  double values[16], t0, dt;
  char desc[512];
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  iso_frf_params par;
  iso_model *m = NULL;
  iso_frf *f = NULL;
  iso_frf_result *res = NULL;
  size_t n, i, j, nrev;
  int st;
  watchdog wd;

  S->cases++;
  if (r == NULL)
    {
      fail (S, C_BUILD, V->label, cs, "gsl_rng_alloc failed");
      return;
    }
  gsl_rng_set (r, STRESS_SEED + 1000003ul * k + cs);
  n = draw_case (r, k, names, values, &par);
  settings_str (n, names, values, &par, desc, sizeof desc);
  if (verbose)
    printf ("# %s case %zu: %s\n", V->label, cs, desc);
  S->dump = verbose > 1;
  m = iso_model_alloc (iso_model_lookup (V->type));
  for (i = 0; m != NULL && i < n; i++)
    if (iso_model_set (m, names[i], values[i]) != CONT_OK)
      break;
  if (m == NULL || i < n || (st = iso_model_build (m)) != CONT_OK)
    {
      fail (S, C_BUILD, V->label, cs, "rejected: %s [%s]",
            m ? iso_model_errmsg (m) : "alloc", desc);
      goto done;
    }
  f = iso_frf_alloc (m, &par, &st);
  if (f == NULL)
    {
      fail (S, C_BUILD, V->label, cs, "iso_frf_alloc: %s [%s]",
            cont_strerror (st), desc);
      goto done;
    }
  wd.t0 = clock ();
  wd.bound = TIME_BOUND_S;
  wd.hit = 0;
  t0 = wall ();
  st = iso_frf_trace (f, NULL, NULL, progress, &wd, &res);
  dt = wall () - t0;
  S->time += dt;
  if (dt > S->max_time)
    S->max_time = dt;
  if (res == NULL)
    {
      fail (S, C_STATUS, V->label, cs, "no result (status %s) [%s]",
            cont_strerror (st), desc);
      goto done;
    }
  S->points += res->npoints;
  if (verbose)
    printf ("# status %d (%s), %zu points, %zu evaluations, %d Hill "
            "disagreements, %.2f s\n", res->status, res->message,
            res->npoints, res->nfev, res->hill_disagreements, dt);
  if (S->dump)
    for (i = 0; i < res->npoints; i++)
      printf ("# %4zu Omega %.12g A1 %.12g stable %d event %d\n", i,
              res->omega[i], res->A1[i], res->stable[i], res->event[i]);

  /* bound */
  if (wd.hit || res->npoints > MAX_POINTS + 64
      || res->nfev > BOUND_EVALS)
    fail (S, C_BOUND, V->label, cs,
          "%s: %zu points, %zu evaluations, %.1f s [%s]",
          wd.hit ? "stopped by the time bound" : "too much work",
          res->npoints, res->nfev, dt, desc);

  /* status */
  if (st != res->status)
    fail (S, C_STATUS, V->label, cs, "returned %d but result status %d",
          st, res->status);
  if (st != CONT_OK)
    {
      S->early++;
      if (-st >= 0 && -st < 16)
        S->stopped_by_status[-st]++;
      if (st > 0 || res->message[0] == '\0'
          || strcmp (cont_strerror (st), "") == 0)
        fail (S, C_STATUS, V->label, cs,
              "early stop without explanation: status %d, message '%s' [%s]",
              st, res->message, desc);
    }
  else if (res->npoints == 0
           || !(res->omega[res->npoints - 1] >= par.omega_end - 1e-9
                || res->omega[res->npoints - 1] <= par.omega_start + 1e-9))
    fail (S, C_STATUS, V->label, cs,
          "CONT_OK but the last point %g is inside the range [%s]",
          res->npoints ? res->omega[res->npoints - 1] : NAN, desc);

  /* finite + residual */
  {
    hb_model *hm = iso_frf_hb_model (f);
    size_t nc = res->ncoef, np = iso_model_np (m), bad_fin = (size_t) -1,
           bad_res = (size_t) -1;
    double *p = malloc (np * sizeof *p), *R = malloc (nc * sizeof *R);
    double worst = 0;
    int base = iso_model_type_of (m)->base_excited;
    if (p == NULL || R == NULL || res->X == NULL)
      fail (S, C_RESID, V->label, cs, "no coefficients / no memory");
    for (i = 0; p && R && res->X && i < res->npoints; i++)
      {
        const double *X = res->X + i * nc;
        double rn = 0, xn = 0;
        int fin = isfinite (res->omega[i]) && isfinite (res->A1[i])
                  && isfinite (res->phase_deg[i]) && isfinite (res->xmax[i])
                  && (!base || isfinite (res->Tr[i]));
        for (j = 0; j < nc; j++)
          {
            fin = fin && isfinite (X[j]);
            if (fabs (X[j]) > xn)
              xn = fabs (X[j]);
          }
        if (!fin && bad_fin == (size_t) -1)
          bad_fin = i;
        memcpy (p, iso_model_p (m), np * sizeof *p);
        p[0] = res->omega[i];
        if (hb_model_residual (hm, X, p, R) != CONT_OK)
          rn = HUGE_VAL;
        else
          for (j = 0; j < nc; j++)
            if (!(fabs (R[j]) <= rn))
              rn = fabs (R[j]);
        /* The corrector stops at ||R|| <= 1e-10 and a relative update
         * <= 1e-10 (1 + ||X||); allow the update's effect on R. */
        rn /= 1.0 + xn;
        if (!(rn <= worst))
          worst = rn;
        if (!(rn <= 1e-7) && bad_res == (size_t) -1)
          bad_res = i;
      }
    if (worst > S->max_resid || !(worst == worst))
      S->max_resid = worst;
    if (bad_fin != (size_t) -1)
      fail (S, C_FINITE, V->label, cs, "non-finite output at point %zu of "
            "%zu (Omega %g) [%s]", bad_fin, res->npoints,
            res->omega[bad_fin], desc);
    if (bad_res != (size_t) -1)
      fail (S, C_RESID, V->label, cs, "||R|| / (1 + ||X||) = %.3g at point "
            "%zu (Omega %g, event %d), worst %.3g [%s]", worst, bad_res,
            res->omega[bad_res], res->event[bad_res], worst, desc);
    free (p);
    free (R);
  }

  /* folds: Omega reverses exactly at the folds; stability flips there */
  {
    int dir = 0, bad = 0;
    size_t nfold_pts = 0;
    double scale = par.omega_end - par.omega_start;
    char why[160] = "";
    size_t first_mv = (size_t) -1, last_mv = (size_t) -1;
    size_t last_rev = (size_t) -1; /* move at which the last reversal was */
    nrev = 0;
    for (i = 0; i + 1 < res->npoints; i++)
      {
        /* moves below the corrector's accuracy in Omega (it stops at
         * |dy| <= 1e-10 (1 + |y|)) carry no direction: event points are
         * corrected on other hyperplanes than the regular points, and
         * near a fold they differ in Omega by ~1e-11 either way */
        double d = res->omega[i + 1] - res->omega[i];
        double tol = 1e-9 * (1.0 + fabs (res->omega[i])) + 1e-12 * scale;
        int s = d > tol ? 1 : d < -tol ? -1 : 0;
        if (s != 0 && dir != 0 && s != dir)
          {
            nrev++;
            last_rev = i;
          }
        if (s != 0)
          {
            dir = s;
            if (first_mv == (size_t) -1)
              first_mv = i;
            last_mv = i;
          }
      }
    /* A fold with no resolvable move of Omega after it (the trace ends
     * there, e.g. at the point budget) or before it shows no reversal in
     * the data: it is not counted (friction2 7599 ends 2e-10 past a
     * fold) -- unless the reversal was seen on the move into it (a fold
     * reported at the point after it, across a corner step: rubber 8151
     * ends there). */
    for (i = 0; i < res->npoints; i++)
      if (res->event[i] == CONT_EV_FOLD
          && (first_mv == (size_t) -1 || first_mv >= i
              || (last_mv < i
                  && !(last_rev != (size_t) -1 && last_rev + 1 >= i))))
        S->fold_unresolved++;
      else if (res->event[i] == CONT_EV_FOLD)
        nfold_pts++;
    if (nrev != nfold_pts && !bad)
      {
        bad = 1;
        if (nfold_pts > nrev)
          S->fold_extra++;
        else
          S->fold_missed++;
        snprintf (why, sizeof why, "%zu reversals of Omega, %zu fold points",
                  nrev, nfold_pts);
      }
    for (i = 0; i < res->npoints && !bad; i++)
      {
        size_t a, b;
        if (res->event[i] != CONT_EV_FOLD)
          continue;
        a = known_stab (res, i, -1);
        b = known_stab (res, i, +1);
        if (a != (size_t) -1 && b != (size_t) -1
            && res->stable[a] == res->stable[b]
            && !near_mark (res, a + 1, b - 1 > i ? b - 1 : i)
            && !(i > 0 && near_mark (res, i - 1, i - 1)))
          {
            bad = 1;
            S->fold_nostab++;
            snprintf (why, sizeof why, "no stability change across the fold "
                      "at point %zu (Omega %g)", i, res->omega[i]);
          }
      }
    for (i = 0; i + 1 < res->npoints && !bad; i++)
      {
        size_t b = known_stab (res, i, +1);
        if (res->stable[i] < 0 || res->event[i] == CONT_EV_FOLD
            || b == (size_t) -1)
          continue;
        if (res->stable[i] != res->stable[b]
            && !near_mark (res, i > 0 ? i - 1 : 0, b + 1))
          {
            bad = 1;
            S->stab_unexplained++;
            snprintf (why, sizeof why, "stability changes between points "
                      "%zu and %zu (Omega %g) without a reported event", i,
                      b, res->omega[i]);
          }
      }
    if (bad)
      fail (S, C_FOLDS, V->label, cs, "%s [%s]", why, desc);
  }

done:
  iso_frf_result_free (res);
  iso_frf_free (f);
  iso_model_free (m);
  gsl_rng_free (r);
}

int
main (int argc, char **argv)
{
  size_t count = DEFAULT_COUNT, only_case = (size_t) -1, k, c, i;
  static size_t cases[MAX_LIST];
  size_t ncases = 0;
  int use_regress = 1; /* no count, model or case given: make check */
  size_t first = 0;    /* --first F: cases F .. F + count - 1 */
  const char *only = NULL, *env = getenv ("ISOCONT_STRESS_N");
  int verbose = 0, a;
  if (env != NULL && atol (env) > 0)
    {
      count = (size_t) atol (env);
      use_regress = 0;
    }
  for (a = 1; a < argc; a++)
    {
      if (strcmp (argv[a], "--count") == 0 && a + 1 < argc)
        {
          count = (size_t) atol (argv[++a]);
          use_regress = 0;
        }
      else if (strcmp (argv[a], "--model") == 0 && a + 1 < argc)
        only = argv[++a];
      else if (strcmp (argv[a], "--case") == 0 && a + 1 < argc)
        only_case = (size_t) atol (argv[++a]);
      else if (strcmp (argv[a], "--first") == 0 && a + 1 < argc)
        first = (size_t) atol (argv[++a]);
      else if (strcmp (argv[a], "--cases") == 0 && a + 1 < argc)
        {
          /* comma-separated list of cases of the selected model(s) */
          char *e = argv[++a];
          ncases = 0;
          while (*e && ncases < MAX_LIST)
            {
              cases[ncases++] = (size_t) strtoul (e, &e, 10);
              while (*e == ',' || *e == ' ')
                e++;
            }
        }
      else if (strcmp (argv[a], "--verbose") == 0)
        verbose = 1;
      else if (strcmp (argv[a], "--dump") == 0)
        verbose = 2;
      else if (strcmp (argv[a], "--report") == 0 && a + 1 < argc)
        max_report = (size_t) atol (argv[++a]);
      else if (atol (argv[a]) > 0)
        {
          count = (size_t) atol (argv[a]);
          use_regress = 0;
        }
      else
        {
          fprintf (stderr, "usage: t_stress [--count N] [--model NAME] "
                           "[--case C] [--first F] [--cases C1,C2,..] "
                           "[--verbose|--dump] "
                           "[--report R]\n");
          return 2;
        }
    }
  for (k = 0; k < NVAR; k++)
    {
      stats S;
      double t0 = wall ();
      if (only != NULL && strcmp (only, variants[k].label) != 0)
        continue;
      memset (&S, 0, sizeof S);
      if (ncases > 0)
        for (c = 0; c < ncases; c++)
          run_case (k, cases[c], &S, verbose);
      else if (use_regress && only_case == (size_t) -1)
        {
          const char *e = regress[k];
          for (c = 0; c < count; c++)
            run_case (k, c, &S, verbose);
          while (*e)
            {
              char *end;
              size_t cs = (size_t) strtoul (e, &end, 10);
              if (end == e)
                break;
              run_case (k, cs, &S, verbose);
              e = *end == ',' ? end + 1 : end;
            }
        }
      else if (only_case != (size_t) -1)
        run_case (k, only_case, &S, verbose ? verbose : 1);
      else
        for (c = first; c < first + count; c++)
          run_case (k, c, &S, verbose);
      tap_diag ("%s: %zu cases, %zu points, %zu early stops, worst scaled "
                "residual %.2g, slowest trace %.2f s, total %.1f s",
                variants[k].label, S.cases, S.points, S.early, S.max_resid,
                S.max_time, wall () - t0);
      if (S.fold_unresolved)
        tap_diag ("%s:   %zu folds at a trace end (no resolvable Omega move "
                  "on one side) not checked for a reversal",
                  variants[k].label, S.fold_unresolved);
      for (i = 1; i < 16; i++)
        if (S.stopped_by_status[i])
          tap_diag ("%s:   %zu stopped with %s", variants[k].label,
                    S.stopped_by_status[i], cont_strerror (-(int) i));
      if (S.fails[C_FOLDS])
        tap_diag ("%s:   fold classes: %zu fold points without an Omega "
                  "reversal, %zu reversals without a fold, %zu folds without "
                  "a stability change, %zu unexplained stability changes",
                  variants[k].label, S.fold_extra, S.fold_missed,
                  S.fold_nostab, S.stab_unexplained);
      for (i = 0; i < NCRIT; i++)
        tap_ok (S.fails[i] == 0, "%s: %s (%zu of %zu cases fail)",
                variants[k].label, crit_name[i], S.fails[i], S.cases);
    }
  return tap_done ();
}
