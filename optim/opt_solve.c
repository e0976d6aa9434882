/* optim/opt_solve.c -- the optimisation run (see opt.h): the NLopt
 * adapters with the evaluation cache and the failure policy, the
 * multistart loop, the choice and verification of the best design and
 * the status of the run. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "opt_internal.h"

static double
now_s (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
is_algo_global (nlopt_algorithm a)
{
  switch (a)
    {
    case NLOPT_GN_DIRECT:
    case NLOPT_GN_DIRECT_L:
    case NLOPT_GN_DIRECT_L_RAND:
    case NLOPT_GN_DIRECT_NOSCAL:
    case NLOPT_GN_DIRECT_L_NOSCAL:
    case NLOPT_GN_DIRECT_L_RAND_NOSCAL:
    case NLOPT_GN_ORIG_DIRECT:
    case NLOPT_GN_ORIG_DIRECT_L:
    case NLOPT_GN_CRS2_LM:
    case NLOPT_GN_ISRES:
    case NLOPT_GN_ESCH:
    case NLOPT_GN_MLSL:
    case NLOPT_GN_MLSL_LDS:
    case NLOPT_G_MLSL:
    case NLOPT_G_MLSL_LDS:
    case NLOPT_GD_STOGO:
    case NLOPT_GD_STOGO_RAND:
    case NLOPT_GD_MLSL:
    case NLOPT_GD_MLSL_LDS:
      return 1;
    default:
      return 0;
    }
}

static int
is_algo_gradient (nlopt_algorithm a)
{
  const char *s = nlopt_algorithm_to_string (a);
  return s != NULL && (strncmp (s, "LD_", 3) == 0 || strncmp (s, "GD_", 3) == 0);
}

/* ---- NLopt adapters ---------------------------------------------------- */

static void
t_to_x (const opt_problem *op, const double t[], double x[])
{
  size_t i;
  for (i = 0; i < op->nvar; i++)
    x[i] = op->lo[i] + t[i] * (op->hi[i] - op->lo[i]);
}

/* Ends the run after the evaluation running (nlopt_force_stop) with the
 * given status and reason. */
static void
end_run (opt_problem *op, int status, const char *fmt, ...)
{
  va_list ap;
  op->fatal = 1;
  op->fatal_status = status;
  va_start (ap, fmt);
  vsnprintf (op->fatal_msg, sizeof op->fatal_msg, fmt, ap);
  va_end (ap);
  if (op->nl)
    nlopt_force_stop (op->nl);
}

/* Mode of the evaluation in ctx for the history, counted. */
static const char *
eval_mode (opt_problem *op, const opt_evalctx *ctx)
{
  if (ctx->any_trace && ctx->any_direct)
    {
      op->ntraces++;
      return "mixed";
    }
  if (ctx->any_trace)
    {
      op->ntraces++;
      return "trace";
    }
  if (ctx->any_direct)
    {
      op->ndirect++;
      return "direct";
    }
  return "none";
}

/* Evaluates the design t (normalised) once for the objective and the
 * constraints NLopt asks for: the value handed to NLopt (cfval: penalised
 * when the evaluation failed or, without constraint support, violated),
 * the constraint values (cc), the history record and the failure policy
 * (opt_params.on_failure, the stop hook). */
static int
cached_eval (opt_problem *op, const double t[])
{
  opt_evalctx ctx;
  double t0, fobj, fval, viol = 0;
  size_t i;
  int st;
  const char *mode;
  if (op->cache_valid && memcmp (t, op->ct, op->nvar * sizeof *t) == 0)
    return op->cst;
  t0 = now_s ();
  memcpy (op->ct, t, op->nvar * sizeof *t);
  t_to_x (op, t, op->cx);
  st = opt_design_eval (op, op->cx, op->ct, 0, op->f, &fobj, op->cc, &ctx);
  for (i = 0; i < op->ncons; i++)
    {
      if (!isfinite (op->cc[i]))
        op->cc[i] = op->par.penalty; /* undefined: count as violated */
      if (op->cc[i] > 0)
        viol += op->cc[i] * op->cc[i];
    }
  if (st == CONT_OK && isfinite (fobj))
    {
      fval = fobj;
      if (!op->have_worst || fobj > op->worst)
        op->worst = fobj, op->have_worst = 1;
    }
  else
    {
      fval = (op->have_worst ? op->worst : 0.0) + op->par.penalty;
      op->nfailed++;
      if (st == CONT_ENOMEM || st == CONT_ELAPACK)
        end_run (op, st, "evaluation %zu failed: %.400s", op->nhist, ctx.msg);
      else if (op->par.on_failure == OPT_FAIL_STOP)
        end_run (op, OPT_EEVAL, "evaluation %zu failed: %.400s", op->nhist,
                 ctx.msg);
    }
  if (!op->constraints_in_nlopt && op->ncons > 0)
    fval += op->par.penalty_weight * viol;
  mode = eval_mode (op, &ctx);
  op->cf = fobj;
  op->cfval = fval;
  op->cst = st;
  op->cache_valid = 1;
  if (opt_hist_add (op, op->cx, (st == CONT_OK) ? fobj : NAN, fval, op->cc,
                    st, mode, st == CONT_OK ? "" : ctx.msg, now_s () - t0)
      != CONT_OK)
    end_run (op, CONT_ENOMEM, "out of memory");
  if (!op->fatal && op->par.stop != NULL && op->par.stop (op->par.stop_data))
    /* the caller's stop hook (e.g. the CLI on SIGINT) */
    end_run (op, CONT_ESTOPPED, "stopped by the caller after %zu "
             "evaluations", op->nhist);
  return st;
}

static double
nl_objective (unsigned n, const double *t, double *grad, void *data)
{
  opt_problem *op = data;
  (void) n;
  if (grad)
    memset (grad, 0, op->nvar * sizeof *grad); /* derivative-free only */
  cached_eval (op, t);
  return op->cfval;
}

static double
nl_constraint (unsigned n, const double *t, double *grad, void *data)
{
  cons_ref *cr = data;
  opt_problem *op = cr->op;
  (void) n;
  if (grad)
    memset (grad, 0, op->nvar * sizeof *grad);
  cached_eval (op, t);
  return op->cc[cr->i];
}

/* ---- one start ---------------------------------------------------------- */

static unsigned long long
rng_next (unsigned long long *s)
{
  unsigned long long z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double
rng_uniform (unsigned long long *s)
{
  return (double) (rng_next (s) >> 11) * (1.0 / 9007199254740992.0);
}

/* Start k (normalised, clamped to [0, 1]): x0 or the box centre for the
 * first, uniform in the box from the seed's sequence rs for the others. */
static void
start_point (const opt_problem *op, size_t k, const double x0[],
             unsigned long long *rs, double tstart[])
{
  size_t i;
  for (i = 0; i < op->nvar; i++)
    {
      if (k == 0)
        tstart[i] = x0 ? (x0[i] - op->lo[i]) / (op->hi[i] - op->lo[i]) : 0.5;
      else
        tstart[i] = rng_uniform (rs);
      if (tstart[i] < 0)
        tstart[i] = 0;
      if (tstart[i] > 1)
        tstart[i] = 1;
    }
}

/* Status of an NLopt setter that failed. */
static int
nl_setup_status (nlopt_result r)
{
  return (r == NLOPT_OUT_OF_MEMORY) ? CONT_ENOMEM : OPT_ENLOPT;
}

/* Options of the main optimiser nl: the unit box, the initial step, the
 * stopping criteria and the objective. */
static int
nl_options (opt_problem *op, nlopt_opt nl, const double lb[],
            const double ub[], const double step[], int maxeval)
{
  nlopt_result sr = NLOPT_SUCCESS;
#define OPT_NL(call)                                                        \
  do                                                                        \
    {                                                                       \
      if (sr > 0)                                                           \
        sr = (call);                                                        \
    }                                                                       \
  while (0)
  OPT_NL (nlopt_set_lower_bounds (nl, lb));
  OPT_NL (nlopt_set_upper_bounds (nl, ub));
  OPT_NL (nlopt_set_initial_step (nl, step));
  OPT_NL (nlopt_set_xtol_abs1 (nl, op->par.xtol_abs));
  if (op->par.ftol_abs > 0)
    OPT_NL (nlopt_set_ftol_abs (nl, op->par.ftol_abs));
  OPT_NL (nlopt_set_maxeval (nl, maxeval));
  if (op->par.maxtime > 0)
    OPT_NL (nlopt_set_maxtime (nl, op->par.maxtime));
  OPT_NL (nlopt_set_min_objective (nl, nl_objective, op));
#undef OPT_NL
  if (sr <= 0)
    {
      snprintf (op->err, sizeof op->err, "NLopt rejected the options of %s: "
                "%s", nlopt_algorithm_to_string (op->par.algorithm),
                nlopt_result_to_string (sr));
      return nl_setup_status (sr);
    }
  return CONT_OK;
}

/* The local optimiser of G_MLSL* and AUGLAG* (*loc, NULL for the other
 * algorithms; the caller destroys it). */
static int
nl_local (opt_problem *op, nlopt_opt nl, nlopt_opt *loc, const double step[],
          int maxeval)
{
  nlopt_algorithm alg = op->par.algorithm;
  *loc = NULL;
  if (alg != NLOPT_G_MLSL && alg != NLOPT_G_MLSL_LDS && alg != NLOPT_AUGLAG
      && alg != NLOPT_AUGLAG_EQ)
    return CONT_OK;
  *loc = nlopt_create (op->par.local_algorithm, (unsigned) op->nvar);
  if (*loc == NULL)
    {
      snprintf (op->err, sizeof op->err, "NLopt cannot create the local "
                "optimiser");
      return OPT_ENLOPT;
    }
  if (nlopt_set_xtol_abs1 (*loc, op->par.xtol_abs) <= 0
      || nlopt_set_initial_step (*loc, step) <= 0
      || nlopt_set_maxeval (*loc, maxeval) <= 0
      || nlopt_set_local_optimizer (nl, *loc) <= 0)
    {
      snprintf (op->err, sizeof op->err, "NLopt rejected the local "
                "optimiser %s",
                nlopt_algorithm_to_string (op->par.local_algorithm));
      return OPT_ENLOPT;
    }
  return CONT_OK;
}

/* The constraints, handed to NLopt when the algorithm takes them, else
 * (constraints_in_nlopt = 0) added to the objective as a penalty. */
static void
nl_constraints (opt_problem *op, nlopt_opt nl)
{
  nlopt_result r = NLOPT_SUCCESS;
  size_t i;
  op->constraints_in_nlopt = 0;
  if (op->ncons == 0)
    return;
  op->constraints_in_nlopt = 1;
  for (i = 0; i < op->ncons && r > 0; i++)
    {
      op->cref[i].op = op;
      op->cref[i].i = i;
      r = nlopt_add_inequality_constraint (nl, nl_constraint, &op->cref[i],
                                           op->par.constraint_tol);
    }
  if (r <= 0)
    {
      nlopt_remove_inequality_constraints (nl);
      op->constraints_in_nlopt = 0;
    }
}

/* Runs start k from tstart (changed: NLopt's last point).  Returns
 * CONT_OK with NLopt's result in *ret (the reason of an NLopt failure in
 * runmsg), or a setup failure with the reason in op->err. */
static int
run_start (opt_problem *op, size_t k, double tstart[], int maxeval,
           nlopt_result *ret, char *runmsg, size_t runlen)
{
  nlopt_opt nl, loc = NULL;
  double *lb, *ub, *step, fmin;
  size_t i;
  int st;
  nl = nlopt_create (op->par.algorithm, (unsigned) op->nvar);
  if (nl == NULL)
    {
      snprintf (op->err, sizeof op->err, "NLopt cannot create %s",
                nlopt_algorithm_to_string (op->par.algorithm));
      return OPT_ENLOPT;
    }
  op->start = k;
  op->nl = nl;
  lb = calloc (3 * op->nvar, sizeof *lb);
  if (lb == NULL)
    {
      nlopt_destroy (nl);
      op->nl = NULL;
      return CONT_ENOMEM;
    }
  ub = lb + op->nvar;
  step = ub + op->nvar;
  for (i = 0; i < op->nvar; i++)
    {
      ub[i] = 1.0;
      step[i] = op->par.initial_step;
    }
  nlopt_srand (op->par.seed + k);
  st = nl_options (op, nl, lb, ub, step, maxeval);
  if (st == CONT_OK)
    st = nl_local (op, nl, &loc, step, maxeval);
  if (st == CONT_OK)
    {
      nl_constraints (op, nl);
      op->cache_valid = 0;
      *ret = nlopt_optimize (nl, tstart, &fmin);
      if (*ret < 0 && *ret != NLOPT_FORCED_STOP
          && *ret != NLOPT_ROUNDOFF_LIMITED)
        snprintf (runmsg, runlen, "start %zu: %s%s%s", k,
                  nlopt_result_to_string (*ret),
                  nlopt_get_errmsg (nl) ? ": " : "",
                  nlopt_get_errmsg (nl) ? nlopt_get_errmsg (nl) : "");
    }
  nlopt_destroy (loc);
  nlopt_destroy (nl);
  op->nl = NULL;
  free (lb);
  return st;
}

/* ---- the best design ---------------------------------------------------- */

static int
result_alloc (opt_problem *op)
{
  op->bx = opt_renew (op->bx, op->nvar, sizeof *op->bx);
  op->bc = opt_renew (op->bc, op->ncons + 1, sizeof *op->bc);
  op->bp = opt_renew (op->bp, op->np, sizeof *op->bp);
  op->bsat = opt_renew (op->bsat, op->ncons + 1, sizeof *op->bsat);
  return (op->bx && op->bc && op->bp && op->bsat) ? CONT_OK : CONT_ENOMEM;
}

/* Best record: lowest objective among successful feasible ones, else
 * the successful one with least violation, else the first. */
static size_t
best_record (const opt_problem *op)
{
  size_t i, j, best = (size_t) -1, bestv = (size_t) -1;
  double bf = HUGE_VAL, bv = HUGE_VAL;
  for (i = 0; i < op->nhist; i++)
    {
      double v = 0;
      if (op->hist[i].status != CONT_OK)
        continue;
      for (j = 0; j < op->ncons; j++)
        v = fmax (v, op->hc[i * (op->ncons + 1) + j]);
      if (v <= op->par.constraint_tol)
        {
          if (op->hist[i].objective < bf)
            bf = op->hist[i].objective, best = i;
        }
      else if (v < bv)
        bv = v, bestv = i;
    }
  if (best != (size_t) -1)
    return best;
  return bestv != (size_t) -1 ? bestv : 0;
}

/* Traces the design x once more with Hill stability and recomputes its
 * objective and constraint values from that trace (the reported ones);
 * keeps the trace and the groups of the nominal level. */
static int
verify_best (opt_problem *op, const double x[])
{
  opt_evalctx ctx;
  double fobj;
  size_t i;
  int st;
  for (i = 0; i < op->nvar; i++)
    op->tv[i] = (x[i] - op->lo[i]) / (op->hi[i] - op->lo[i]);
  st = opt_design_eval (op, x, op->tv, 1, op->fv, &fobj, op->bc, &ctx);
  op->res.objective = fobj;
  for (i = 0; i < op->ncons; i++)
    op->bsat[i] = isfinite (op->bc[i]) && op->bc[i] <= op->par.constraint_tol;
  iso_frf_result_free (op->bfrf);
  op->bfrf = op->ls[op->inominal].res;
  op->ls[op->inominal].res = NULL;
  memcpy (op->bp, op->ls[op->inominal].p, op->np * sizeof *op->bp);
  if (st != CONT_OK)
    snprintf (op->err, sizeof op->err, "verification of the best design "
              "failed: %.400s", ctx.msg);
  return st;
}


/* Appends text to the status text. */
static void
status_append (opt_problem *op, const char *text)
{
  size_t len = strlen (op->status_text);
  snprintf (op->status_text + len, sizeof op->status_text - len, "%s", text);
}

/* The best design of the history, verified (verify_best) when its
 * evaluation succeeded.  Returns CONT_OK if it was verified, else
 * OPT_EEVAL (no evaluation, none successful, or the verification
 * failed). */
static int
best_design (opt_problem *op)
{
  size_t i, ib;
  int st;
  op->res.verified = 0;
  if (op->nhist == 0)
    {
      op->res.objective = op->res.objective_opt = NAN;
      return OPT_EEVAL;
    }
  ib = best_record (op);
  memcpy (op->bx, op->hx + ib * op->nvar, op->nvar * sizeof *op->bx);
  op->res.objective_opt = op->hist[ib].objective;
  if (op->hist[ib].status != CONT_OK)
    {
      op->res.objective = NAN;
      for (i = 0; i < op->ncons; i++)
        {
          op->bc[i] = op->hc[ib * (op->ncons + 1) + i];
          op->bsat[i] = op->bc[i] <= op->par.constraint_tol;
        }
      if (op->res.status > 0)
        {
          op->res.status = NLOPT_FAILURE;
          snprintf (op->status_text, sizeof op->status_text,
                    "no successful evaluation (%s)",
                    op->hmsg[ib][0] ? op->hmsg[ib] : "?");
        }
      return OPT_EEVAL;
    }
  st = verify_best (op, op->bx);
  op->res.verified = (st == CONT_OK);
  if (!op->res.verified)
    {
      status_append (op, "; the verifying trace failed");
      return OPT_EEVAL;
    }
  if (!(fabs (op->res.objective - op->res.objective_opt)
        <= 1e-6 * (1.0 + fabs (op->res.objective))))
    {
      char w[200];
      snprintf (w, sizeof w, "; warning: the verifying trace gives %.10g, "
                "the optimiser saw %.10g (branch changed?)",
                op->res.objective, op->res.objective_opt);
      status_append (op, w);
    }
  return CONT_OK;
}

/* ---- solve -------------------------------------------------------------- */

/* Builds the problem for a solve and resets the counters of the run. */
static int
solve_prepare (opt_problem *op)
{
  int st = opt_setup (op);
  if (st != CONT_OK)
    return st;
  if (is_algo_gradient (op->par.algorithm))
    {
      snprintf (op->err, sizeof op->err, "%s needs gradients; the objectives "
                "are derivative-free (use LN_* or GN_*)",
                nlopt_algorithm_to_string (op->par.algorithm));
      return OPT_ENLOPT;
    }
  op->cref = opt_renew (op->cref, op->ncons + 1, sizeof *op->cref);
  if (result_alloc (op) != CONT_OK || op->cref == NULL)
    {
      snprintf (op->err, sizeof op->err, "out of memory");
      return CONT_ENOMEM;
    }
  op->nhist = 0;
  op->nfailed = op->ntraces = op->ndirect = 0;
  op->have_worst = 0;
  op->fatal = 0;
  op->fatal_status = CONT_OK;
  op->cache_valid = 0;
  return CONT_OK;
}

/* The status text of the run from NLopt's best result. */
static void
status_text_set (opt_problem *op, nlopt_result best_ret, const char *runmsg)
{
  if (op->fatal)
    snprintf (op->status_text, sizeof op->status_text, "forced stop: %.480s",
              op->fatal_msg);
  else if (runmsg[0] && best_ret < 0)
    snprintf (op->status_text, sizeof op->status_text, "%s", runmsg);
  else
    snprintf (op->status_text, sizeof op->status_text, "%s",
              nlopt_result_to_string (best_ret));
}

int
opt_problem_solve (opt_problem *op, const double x0[])
{
  size_t k;
  unsigned long long rs;
  double t0 = now_s (), *tstart;
  nlopt_result ret = NLOPT_SUCCESS, best_ret = NLOPT_FAILURE;
  int st, maxeval;
  char runmsg[OPT_MSGLEN] = "";

  if (op == NULL)
    return CONT_EINVAL;
  op->err[0] = '\0';
  op->have_result = 0;
  st = solve_prepare (op);
  if (st != CONT_OK)
    return st;
  tstart = calloc (op->nvar, sizeof *tstart);
  if (tstart == NULL)
    {
      snprintf (op->err, sizeof op->err, "out of memory");
      return CONT_ENOMEM;
    }
  rs = (unsigned long long) op->par.seed;
  maxeval = op->par.maxeval > 0 ? op->par.maxeval
                                : (is_algo_global (op->par.algorithm) ? 200
                                                                      : 100);
  for (k = 0; k < op->par.multistart && !op->fatal; k++)
    {
      start_point (op, k, x0, &rs, tstart);
      st = run_start (op, k, tstart, maxeval, &ret, runmsg, sizeof runmsg);
      if (st != CONT_OK)
        {
          free (tstart);
          return st;
        }
      if (k == 0 || ret > 0 || best_ret <= 0)
        best_ret = (ret > 0 || best_ret <= 0) ? ret : best_ret;
    }
  free (tstart);
  if (op->fatal)
    best_ret = NLOPT_FORCED_STOP;
  op->res.status = best_ret;
  status_text_set (op, best_ret, runmsg);
  op->res.evaluations = op->nhist;
  op->res.failed = op->nfailed;
  op->res.traces = op->ntraces;
  op->res.direct = op->ndirect;
  st = best_design (op);
  op->res.status_text = op->status_text;
  op->res.x = op->bx;
  op->res.c = op->bc;
  op->res.satisfied = op->bsat;
  op->res.time_s = now_s () - t0;
  op->have_result = 1;
  if (op->fatal)
    st = op->fatal_status;
  else if (best_ret < 0)
    st = OPT_ENLOPT;
  if (st != CONT_OK)
    {
      /* the message: the status text and the reason of a failed
       * verification */
      char why[OPT_MSGLEN];
      snprintf (why, sizeof why, "%s", op->err);
      snprintf (op->err, sizeof op->err, "%.300s%s%.200s", op->status_text,
                why[0] ? "; " : "", why);
    }
  return st;
}
