/* optim/opt_problem.c -- design optimisation over NLopt (see opt.h).
 *
 * Part of isocont.  The problem owns: the ordered base settings, the
 * design variables, the parsed objective and constraints, the base
 * iso_model and two iso_frf objects (evaluations; final verification with
 * Hill stability), an archive of evaluated designs for warm starts, the
 * history, and the scratch of the direct peak search. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include "opt_internal.h"

#define OPT_DP_MAX 96 /* Omega points of one direct peak search */

/* One archived design at one level: warm starts for later designs. */
typedef struct
{
  double *t;        /* nvar, normalised                            */
  double *xs;       /* n: solution at the range start (trace)       */
  int has_start;
  int peak_ok;      /* 1: the peak may seed a direct peak search    */
  double peak_w;    /* Omega of the peak                            */
  double *xp;       /* n: solution at the peak                      */
  int *has_pt;      /* npf                                          */
  double *xpt;      /* npf * n: solutions at the point frequencies  */
} arc_entry;

typedef struct
{
  arc_entry *e;
  size_t n, cap;
} archive;

/* Evaluation state of one design at one level. */
typedef struct
{
  int done, status;
  double zhat;
  double *p;          /* np                                         */
  iso_frf_result *res;/* trace or NULL                              */
  int direct;         /* peak by direct search                      */
  double peak, peak_w;
  double *xp;         /* n                                          */
  int *pt_done;       /* npf                                        */
  double *pt_phase, *pt_A1;
  double *xpt;        /* npf * n                                    */
  char msg[OPT_MSGLEN];
} lev_state;

struct opt_evalctx
{
  opt_problem *op;
  const double *x, *t;
  int force_trace;
  iso_frf *f;
  int any_trace, any_direct;
  char msg[OPT_MSGLEN];
};

typedef struct
{
  opt_problem *op;
  size_t i;
} cons_ref;

struct opt_problem
{
  const iso_model_type *T;
  opt_params par;
  /* settings */
  size_t nset, setcap;
  char (*setname)[OPT_NAMELEN];
  double *setval;
  /* variables */
  size_t nvar, varcap;
  char (*varname)[OPT_NAMELEN];
  double *lo, *hi;
  /* specs */
  opt_pfreqs pf;
  opt_expr obj;
  int has_obj;
  size_t ncons, conscap;
  opt_expr *cons;
  cons_ref *cref;
  unsigned need;
  /* levels: lev[0..nlev-1]; inominal is the nominal one */
  size_t nlev, inominal, nlist;
  double *zhat;
  lev_state *ls;
  archive *arc;
  /* model */
  iso_model *m;
  iso_frf *f, *fv;
  size_t n, np, ng, nopt, izhat;
  double *gbuf, *obuf;
  const char **rnames;
  double *rvals;
  double zhat_base;
  /* evaluation cache (NLopt asks objective and constraints separately) */
  double *ct, *cx, *cc;
  int cache_valid;
  double cf, cfval;
  int cst;
  /* history */
  size_t nhist, histcap;
  opt_record *hist;
  double *hx, *hc;
  char (*hmsg)[160];
  size_t start;
  double worst;
  int have_worst;
  size_t nfailed, ntraces, ndirect;
  int constraints_in_nlopt;
  nlopt_opt nl;
  int fatal;
  char fatal_msg[OPT_MSGLEN];
  /* direct peak search scratch */
  gsl_min_fminimizer *gm;
  double dp_w[OPT_DP_MAX], dp_A[OPT_DP_MAX];
  double *dp_X, *dp_work;
  size_t dp_n;
  int dp_fail;
  const double *dp_p;
  double *dp_pv;
  /* result */
  int have_result;
  opt_result res;
  double *bx, *bc, *bp;
  int *bsat;
  iso_frf_result *bfrf;
  char status_text[OPT_MSGLEN];
  char err[OPT_MSGLEN];
};

/* ---- small helpers --------------------------------------------------- */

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

opt_params
opt_params_default (void)
{
  opt_params p;
  memset (&p, 0, sizeof p);
  p.algorithm = NLOPT_LN_COBYLA;
  p.local_algorithm = NLOPT_LN_COBYLA;
  p.multistart = 1;
  p.seed = 1;
  p.maxeval = 0;
  p.maxtime = 0;
  p.xtol_abs = 1e-5;
  p.ftol_abs = 0;
  p.initial_step = 0.1;
  p.constraint_tol = 1e-6;
  p.penalty = 10.0;
  p.penalty_weight = 1e4;
  p.eval_mode = OPT_EVAL_AUTO;
  p.on_failure = OPT_FAIL_PENALTY;
  p.peak_step = 0.01;
  p.peak_tol = 1e-7;
  p.frf = iso_frf_params_default ();
  return p;
}

static const iso_param_info *
param_info (const iso_model_type *T, const char *name)
{
  size_t i;
  for (i = 0; i < T->nparams; i++)
    if (strcmp (T->params[i].name, name) == 0)
      return &T->params[i];
  return NULL;
}

static int
is_param_name (const char *name, void *data)
{
  opt_problem *op = data;
  return param_info (op->T, name) != NULL;
}

/* ---- alloc / free ---------------------------------------------------- */

opt_problem *
opt_problem_alloc (const iso_model_type *T, const opt_params *par,
                   int *status)
{
  opt_problem *op;
  size_t i;
  if (status)
    *status = CONT_EINVAL;
  if (T == NULL || (T->resolve == NULL && T->resolve_t == NULL))
    return NULL;
  op = calloc (1, sizeof *op);
  if (op == NULL)
    {
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  op->T = T;
  op->par = par ? *par : opt_params_default ();
  if (op->par.multistart == 0)
    op->par.multistart = 1;
  op->obj.root = -1;
  op->ng = T->ngroups;
  op->np = 1 + T->ngroups;
  for (i = 0; i < T->nparams; i++)
    if (T->params[i].kind == ISO_OPTION)
      op->nopt++;
  op->gm = gsl_min_fminimizer_alloc (gsl_min_fminimizer_brent);
  op->gbuf = calloc (op->ng + 1, sizeof *op->gbuf);
  op->obuf = calloc (op->nopt + 1, sizeof *op->obuf);
  if (op->gm == NULL || op->gbuf == NULL || op->obuf == NULL)
    {
      opt_problem_free (op);
      if (status)
        *status = CONT_ENOMEM;
      return NULL;
    }
  if (status)
    *status = CONT_OK;
  return op;
}

static void
archive_clear (archive *a)
{
  size_t i;
  if (a == NULL)
    return;
  for (i = 0; i < a->n; i++)
    {
      free (a->e[i].t);
      free (a->e[i].xs);
      free (a->e[i].xp);
      free (a->e[i].has_pt);
      free (a->e[i].xpt);
    }
  a->n = 0;
}

static void
levels_free (opt_problem *op)
{
  size_t l;
  if (op->ls)
    for (l = 0; l < op->nlev; l++)
      {
        lev_state *s = &op->ls[l];
        iso_frf_result_free (s->res);
        free (s->p);
        free (s->xp);
        free (s->pt_done);
        free (s->pt_phase);
        free (s->pt_A1);
        free (s->xpt);
      }
  if (op->arc)
    for (l = 0; l < op->nlev; l++)
      {
        archive_clear (&op->arc[l]);
        free (op->arc[l].e);
      }
  free (op->ls);
  free (op->arc);
  op->ls = NULL;
  op->arc = NULL;
}

void
opt_problem_free (opt_problem *op)
{
  size_t i;
  if (op == NULL)
    return;
  levels_free (op);
  free (op->zhat);
  free (op->setname);
  free (op->setval);
  free (op->varname);
  free (op->lo);
  free (op->hi);
  free (op->pf.w);
  opt_expr_clear (&op->obj);
  for (i = 0; i < op->ncons; i++)
    opt_expr_clear (&op->cons[i]);
  free (op->cons);
  free (op->cref);
  iso_frf_free (op->f);
  iso_frf_free (op->fv);
  iso_model_free (op->m);
  free (op->gbuf);
  free (op->obuf);
  free (op->rnames);
  free (op->rvals);
  free (op->ct);
  free (op->cx);
  free (op->cc);
  free (op->hist);
  free (op->hx);
  free (op->hc);
  free (op->hmsg);
  if (op->gm)
    gsl_min_fminimizer_free (op->gm);
  free (op->dp_X);
  free (op->dp_work);
  free (op->dp_pv);
  free (op->bx);
  free (op->bc);
  free (op->bp);
  free (op->bsat);
  iso_frf_result_free (op->bfrf);
  free (op);
}

/* ---- settings, variables, specs ------------------------------------- */

static int
setting_add (opt_problem *op, const char *name, double v)
{
  if (strlen (name) >= OPT_NAMELEN)
    return CONT_EINVAL;
  if (op->nset == op->setcap)
    {
      size_t cap = op->setcap ? 2 * op->setcap : 16;
      void *a = realloc (op->setname, cap * sizeof *op->setname);
      if (a == NULL)
        return CONT_ENOMEM;
      op->setname = a;
      a = realloc (op->setval, cap * sizeof *op->setval);
      if (a == NULL)
        return CONT_ENOMEM;
      op->setval = a;
      op->setcap = cap;
    }
  strcpy (op->setname[op->nset], name);
  op->setval[op->nset++] = v;
  return CONT_OK;
}

int
opt_problem_set (opt_problem *op, const char *assignment)
{
  char name[OPT_NAMELEN], *end;
  const char *eq;
  size_t len;
  double v;
  if (op == NULL || assignment == NULL)
    return CONT_EINVAL;
  eq = strchr (assignment, '=');
  if (eq == NULL || (len = (size_t) (eq - assignment)) == 0
      || len >= sizeof name)
    {
      snprintf (op->err, sizeof op->err, "setting '%s': expected NAME=VALUE",
                assignment);
      return CONT_EINVAL;
    }
  memcpy (name, assignment, len);
  name[len] = '\0';
  v = strtod (eq + 1, &end);
  if (end == eq + 1 || *end != '\0' || !isfinite (v))
    {
      snprintf (op->err, sizeof op->err, "setting '%s': value is not a "
                "finite number", assignment);
      return CONT_EINVAL;
    }
  if (param_info (op->T, name) == NULL)
    {
      snprintf (op->err, sizeof op->err, "%s: unknown parameter '%s'",
                op->T->name, name);
      return ISO_EUNKNOWN;
    }
  return setting_add (op, name, v);
}

int
opt_problem_preset (opt_problem *op, const char *name)
{
  size_t i;
  if (op == NULL || name == NULL)
    return CONT_EINVAL;
  for (i = 0; i < op->T->npresets; i++)
    if (strcmp (op->T->presets[i].name, name) == 0)
      {
        const char *s = op->T->presets[i].settings;
        while (*s)
          {
            char buf[2 * OPT_NAMELEN];
            size_t len = strcspn (s, ",");
            int st;
            if (len >= sizeof buf)
              return CONT_EINVAL;
            memcpy (buf, s, len);
            buf[len] = '\0';
            st = opt_problem_set (op, buf);
            if (st != CONT_OK)
              return st;
            s += len;
            if (*s == ',')
              s++;
          }
        return CONT_OK;
      }
  snprintf (op->err, sizeof op->err, "%s: unknown preset '%s'", op->T->name,
            name);
  return ISO_EUNKNOWN;
}

int
opt_problem_add_var (opt_problem *op, const char *name, double lo, double hi)
{
  const iso_param_info *pi;
  if (op == NULL || name == NULL)
    return CONT_EINVAL;
  pi = param_info (op->T, name);
  if (pi == NULL)
    {
      snprintf (op->err, sizeof op->err, "%s: unknown parameter '%s'",
                op->T->name, name);
      return ISO_EUNKNOWN;
    }
  if (pi->kind == ISO_OPTION)
    {
      snprintf (op->err, sizeof op->err, "'%s' is a discrete option and "
                "cannot be a design variable", name);
      return OPT_ESPEC;
    }
  if (!isfinite (lo) || !isfinite (hi) || !(lo < hi))
    {
      snprintf (op->err, sizeof op->err, "variable '%s': need finite "
                "bounds LO < HI (got %g:%g)", name, lo, hi);
      return OPT_ESPEC;
    }
  if (op->nvar == op->varcap)
    {
      size_t cap = op->varcap ? 2 * op->varcap : 8;
      void *a = realloc (op->varname, cap * sizeof *op->varname);
      if (a == NULL)
        return CONT_ENOMEM;
      op->varname = a;
      a = realloc (op->lo, cap * sizeof *op->lo);
      if (a == NULL)
        return CONT_ENOMEM;
      op->lo = a;
      a = realloc (op->hi, cap * sizeof *op->hi);
      if (a == NULL)
        return CONT_ENOMEM;
      op->hi = a;
      op->varcap = cap;
    }
  strcpy (op->varname[op->nvar], name);
  op->lo[op->nvar] = lo;
  op->hi[op->nvar] = hi;
  op->nvar++;
  return CONT_OK;
}

int
opt_problem_add_vars (opt_problem *op, const char *list)
{
  const char *s = list;
  if (op == NULL || list == NULL)
    return CONT_EINVAL;
  while (*s)
    {
      char buf[3 * OPT_NAMELEN], *c1, *c2, *e1, *e2;
      size_t len = strcspn (s, ",");
      double lo, hi;
      int st;
      if (len >= sizeof buf || len == 0)
        {
          snprintf (op->err, sizeof op->err, "--vars: bad entry in '%s'",
                    list);
          return OPT_ESPEC;
        }
      memcpy (buf, s, len);
      buf[len] = '\0';
      c1 = strchr (buf, ':');
      c2 = c1 ? strchr (c1 + 1, ':') : NULL;
      if (c1 == NULL || c2 == NULL)
        {
          snprintf (op->err, sizeof op->err, "--vars: expected NAME:LO:HI, "
                    "got '%s'", buf);
          return OPT_ESPEC;
        }
      *c1 = '\0';
      *c2 = '\0';
      lo = strtod (c1 + 1, &e1);
      hi = strtod (c2 + 1, &e2);
      if (e1 == c1 + 1 || *e1 != '\0' || e2 == c2 + 1 || *e2 != '\0')
        {
          snprintf (op->err, sizeof op->err, "--vars: bounds of '%s' are not "
                    "numbers", buf);
          return OPT_ESPEC;
        }
      st = opt_problem_add_var (op, buf, lo, hi);
      if (st != CONT_OK)
        return st;
      s += len;
      if (*s == ',')
        s++;
    }
  return CONT_OK;
}

int
opt_problem_set_objective (opt_problem *op, const char *spec)
{
  int st;
  if (op == NULL)
    return CONT_EINVAL;
  st = opt_expr_parse (&op->obj, spec, &op->pf, is_param_name, op, op->err,
                       sizeof op->err);
  op->has_obj = (st == CONT_OK);
  return st;
}

int
opt_problem_add_constraint (opt_problem *op, const char *spec)
{
  int st;
  if (op == NULL)
    return CONT_EINVAL;
  if (op->ncons == op->conscap)
    {
      size_t cap = op->conscap ? 2 * op->conscap : 4, i;
      void *a = realloc (op->cons, cap * sizeof *op->cons);
      if (a == NULL)
        return CONT_ENOMEM;
      op->cons = a;
      for (i = op->conscap; i < cap; i++)
        {
          memset (&op->cons[i], 0, sizeof op->cons[i]);
          op->cons[i].root = -1;
        }
      op->conscap = cap;
    }
  st = opt_constraint_parse (&op->cons[op->ncons], spec, &op->pf,
                             is_param_name, op, op->err, sizeof op->err);
  if (st == CONT_OK)
    op->ncons++;
  return st;
}

int
opt_problem_set_levels (opt_problem *op, size_t n, const double zhat[])
{
  size_t i;
  double *a;
  if (op == NULL || (n > 0 && zhat == NULL))
    return CONT_EINVAL;
  if (n > 0 && param_info (op->T, "Zhat") == NULL)
    {
      snprintf (op->err, sizeof op->err, "model %s has no group 'Zhat': no "
                "excitation levels", op->T->name);
      return OPT_ESPEC;
    }
  for (i = 0; i < n; i++)
    if (!(zhat[i] > 0) || !isfinite (zhat[i]))
      {
        snprintf (op->err, sizeof op->err, "level Zhat = %g: must be > 0",
                  zhat[i]);
        return OPT_ESPEC;
      }
  a = realloc (op->zhat, (n + 1) * sizeof *a);
  if (a == NULL)
    return CONT_ENOMEM;
  op->zhat = a;
  if (n > 0)
    memcpy (op->zhat, zhat, n * sizeof *zhat);
  op->nlist = n;
  return CONT_OK;
}

/* ---- setup ---------------------------------------------------------- */

/* Resolves base settings + design x + (optional) Zhat into p (np values,
 * p[0] = 1).  Returns CONT_OK or the model's error (message in msg). */
static int
resolve_p (opt_problem *op, const double x[], int with_zhat, double zhat,
           double p[], char *msg, size_t msglen)
{
  size_t k = 0, i;
  char warn[OPT_MSGLEN];
  int st;
  for (i = 0; i < op->nset; i++)
    {
      op->rnames[k] = op->setname[i];
      op->rvals[k++] = op->setval[i];
    }
  if (x)
    for (i = 0; i < op->nvar; i++)
      {
        op->rnames[k] = op->varname[i];
        op->rvals[k++] = x[i];
      }
  if (with_zhat)
    {
      op->rnames[k] = "Zhat";
      op->rvals[k++] = zhat;
    }
  msg[0] = '\0';
  st = iso_model_type_resolve (op->T, k, op->rnames, op->rvals, op->gbuf,
                               op->obuf, msg, warn, msglen);
  if (st != CONT_OK)
    {
      if (msg[0] == '\0')
        snprintf (msg, msglen, "the model rejected the parameters");
      return st;
    }
  p[0] = 1.0;
  memcpy (p + 1, op->gbuf, op->ng * sizeof *p);
  return CONT_OK;
}

static int
lev_alloc (opt_problem *op, lev_state *s)
{
  size_t npf = op->pf.n ? op->pf.n : 1;
  s->p = calloc (op->np, sizeof *s->p);
  s->xp = calloc (op->n, sizeof *s->xp);
  s->pt_done = calloc (npf, sizeof *s->pt_done);
  s->pt_phase = calloc (npf, sizeof *s->pt_phase);
  s->pt_A1 = calloc (npf, sizeof *s->pt_A1);
  s->xpt = calloc (npf * op->n, sizeof *s->xpt);
  return (s->p && s->xp && s->pt_done && s->pt_phase && s->pt_A1 && s->xpt)
             ? CONT_OK
             : CONT_ENOMEM;
}

/* Builds the model, the FRF objects and the levels.  Idempotent for a
 * given set of specs (rebuilt on every solve). */
static int
setup (opt_problem *op)
{
  size_t i, l, nrs = op->nset + op->nvar + 1;
  iso_frf_params fp;
  int st;

  if (!op->has_obj)
    {
      snprintf (op->err, sizeof op->err, "no objective");
      return OPT_ESPEC;
    }
  if (op->nvar == 0)
    {
      snprintf (op->err, sizeof op->err, "no design variables");
      return OPT_ESPEC;
    }
  op->need = op->obj.need;
  for (i = 0; i < op->ncons; i++)
    op->need |= op->cons[i].need;
  levels_free (op);
  iso_frf_free (op->f);
  iso_frf_free (op->fv);
  iso_model_free (op->m);
  op->f = op->fv = NULL;
  op->m = NULL;
  free (op->rnames);
  free (op->rvals);
  op->rnames = calloc (nrs, sizeof *op->rnames);
  op->rvals = calloc (nrs, sizeof *op->rvals);
  if (op->rnames == NULL || op->rvals == NULL)
    return CONT_ENOMEM;

  op->m = iso_model_alloc (op->T);
  if (op->m == NULL)
    return CONT_ENOMEM;
  for (i = 0; i < op->nset; i++)
    {
      st = iso_model_set (op->m, op->setname[i], op->setval[i]);
      if (st != CONT_OK)
        {
          snprintf (op->err, sizeof op->err, "%s", iso_model_errmsg (op->m));
          return st;
        }
    }
  st = iso_model_build (op->m);
  if (st != CONT_OK)
    {
      snprintf (op->err, sizeof op->err, "base model: %s",
                iso_model_errmsg (op->m));
      return st;
    }
  op->izhat = iso_model_pindex (op->m, "Zhat");
  op->zhat_base = (op->izhat != (size_t) -1) ? iso_model_p (op->m)[op->izhat]
                                             : NAN;
  if ((op->need & OPT_NEED_LEVELS) && op->nlist == 0)
    {
      snprintf (op->err, sizeof op->err, "robust-peak/robust-mean need "
                "excitation levels (--Zhat LIST)");
      return OPT_ESPEC;
    }

  fp = op->par.frf;
  fp.store_coeffs = 1;
  fp.peaks = 1;
  fp.stability = (op->need & OPT_NEED_STAB) ? ISO_FRF_STAB_HILL
                                            : ISO_FRF_STAB_NONE;
  op->f = iso_frf_alloc (op->m, &fp, &st);
  if (op->f == NULL)
    {
      snprintf (op->err, sizeof op->err, "cannot set up the FRF: %s",
                cont_strerror (st));
      return st;
    }
  fp.stability = ISO_FRF_STAB_HILL;
  op->fv = iso_frf_alloc (op->m, &fp, &st);
  if (op->fv == NULL)
    {
      snprintf (op->err, sizeof op->err, "cannot set up the FRF: %s",
                cont_strerror (st));
      return st;
    }
  op->n = iso_frf_n (op->f);

  /* levels: the list, then the nominal one unless it is in the list */
  op->nlev = op->nlist;
  op->inominal = (size_t) -1;
  for (l = 0; l < op->nlist; l++)
    if (op->zhat[l] == op->zhat_base)
      op->inominal = l;
  if (op->inominal == (size_t) -1)
    {
      op->inominal = op->nlev;
      op->nlev++;
    }
  op->ls = calloc (op->nlev, sizeof *op->ls);
  op->arc = calloc (op->nlev, sizeof *op->arc);
  if (op->ls == NULL || op->arc == NULL)
    return CONT_ENOMEM;
  for (l = 0; l < op->nlev; l++)
    {
      st = lev_alloc (op, &op->ls[l]);
      if (st != CONT_OK)
        return st;
      op->ls[l].zhat = (l < op->nlist) ? op->zhat[l] : op->zhat_base;
    }
  free (op->ct);
  free (op->cx);
  free (op->cc);
  free (op->dp_X);
  free (op->dp_work);
  free (op->dp_pv);
  op->ct = calloc (op->nvar, sizeof *op->ct);
  op->cx = calloc (op->nvar, sizeof *op->cx);
  op->cc = calloc (op->ncons + 1, sizeof *op->cc);
  op->dp_X = calloc (OPT_DP_MAX * op->n, sizeof *op->dp_X);
  op->dp_work = calloc (op->n, sizeof *op->dp_work);
  op->dp_pv = calloc (op->np, sizeof *op->dp_pv);
  if (!op->ct || !op->cx || !op->cc || !op->dp_X || !op->dp_work
      || !op->dp_pv)
    return CONT_ENOMEM;
  return CONT_OK;
}

/* ---- archive ---------------------------------------------------------- */

static double
dist2 (const opt_problem *op, const double a[], const double b[])
{
  double d = 0;
  size_t i;
  for (i = 0; i < op->nvar; i++)
    d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

/* Nearest archived entry of level l satisfying 'what' (0 any with start,
 * 1 peak_ok, 2 has_pt[ipf]); NULL if none. */
static arc_entry *
arc_nearest (opt_problem *op, size_t l, const double t[], int what,
             size_t ipf)
{
  archive *a = &op->arc[l];
  arc_entry *best = NULL;
  double bd = HUGE_VAL;
  size_t i;
  for (i = 0; i < a->n; i++)
    {
      arc_entry *e = &a->e[i];
      double d;
      if ((what == 0 && !e->has_start) || (what == 1 && !e->peak_ok)
          || (what == 2 && !e->has_pt[ipf]))
        continue;
      d = dist2 (op, t, e->t);
      if (d < bd)
        bd = d, best = e;
    }
  return best;
}

static arc_entry *
arc_new (opt_problem *op, size_t l, const double t[])
{
  archive *a = &op->arc[l];
  arc_entry *e;
  size_t npf = op->pf.n ? op->pf.n : 1;
  if (a->n == a->cap)
    {
      size_t cap = a->cap ? 2 * a->cap : 32;
      void *p = realloc (a->e, cap * sizeof *a->e);
      if (p == NULL)
        return NULL;
      a->e = p;
      a->cap = cap;
    }
  e = &a->e[a->n];
  memset (e, 0, sizeof *e);
  e->t = malloc (op->nvar * sizeof *e->t);
  e->xs = calloc (op->n, sizeof *e->xs);
  e->xp = calloc (op->n, sizeof *e->xp);
  e->has_pt = calloc (npf, sizeof *e->has_pt);
  e->xpt = calloc (npf * op->n, sizeof *e->xpt);
  if (!e->t || !e->xs || !e->xp || !e->has_pt || !e->xpt)
    {
      free (e->t);
      free (e->xs);
      free (e->xp);
      free (e->has_pt);
      free (e->xpt);
      return NULL;
    }
  memcpy (e->t, t, op->nvar * sizeof *t);
  a->n++;
  return e;
}

/* ---- direct peak search ----------------------------------------------- */

/* A1 at Omega w on the branch: Newton at fixed Omega from the nearest
 * Omega already solved in this search. */
static double
dp_eval (opt_problem *op, iso_frf *f, double w, int *st)
{
  size_t i, jn = 0;
  double bd = HUGE_VAL;
  iso_output o;
  for (i = 0; i < op->dp_n; i++)
    if (fabs (op->dp_w[i] - w) < bd)
      bd = fabs (op->dp_w[i] - w), jn = i;
  memcpy (op->dp_work, op->dp_X + jn * op->n, op->n * sizeof *op->dp_work);
  memcpy (op->dp_pv, op->dp_p, op->np * sizeof *op->dp_pv);
  op->dp_pv[0] = w;
  *st = iso_frf_solve (f, op->dp_pv, op->dp_work);
  if (*st != CONT_OK && op->dp_n > 0)
    {
      /* natural-parameter substeps from the nearest solved Omega (kinks
       * of friction models at stick-slip transitions) */
      int k, nsub = 8;
      double wn = op->dp_w[jn];
      memcpy (op->dp_work, op->dp_X + jn * op->n,
              op->n * sizeof *op->dp_work);
      for (k = 1; k <= nsub; k++)
        {
          op->dp_pv[0] = wn + (w - wn) * (double) k / (double) nsub;
          *st = iso_frf_solve (f, op->dp_pv, op->dp_work);
          if (*st != CONT_OK)
            break;
        }
    }
  if (*st != CONT_OK)
    return NAN;
  *st = iso_frf_point (f, op->dp_work, op->dp_pv, &o, NULL);
  if (*st != CONT_OK || !isfinite (o.A1))
    {
      if (*st == CONT_OK)
        *st = CONT_ENAN;
      return NAN;
    }
  if (op->dp_n < OPT_DP_MAX)
    {
      op->dp_w[op->dp_n] = w;
      op->dp_A[op->dp_n] = o.A1;
      memcpy (op->dp_X + op->dp_n * op->n, op->dp_work,
              op->n * sizeof *op->dp_work);
      op->dp_n++;
    }
  return o.A1;
}

typedef struct
{
  opt_problem *op;
  iso_frf *f;
} dp_ctx;

static double
dp_gsl (double w, void *params)
{
  dp_ctx *c = params;
  int st;
  double a = dp_eval (c->op, c->f, w, &st);
  if (st == CONT_OK && !isfinite (a))
    st = CONT_ENAN; /* GSL's minimiser signals a non-finite value */
  if (st != CONT_OK)
    {
      c->op->dp_fail = st;
      return 1e300;
    }
  return -a;
}

/* Maximises A1(Omega) near the peak of src.  Returns CONT_OK with the
 * peak value, Omega and solution, or a failure (caller falls back to a
 * trace). */
static int
direct_peak (opt_problem *op, iso_frf *f, const double p[],
             const arc_entry *src, double *peak, double *peak_w, double xp[])
{
  double w0 = op->par.frf.omega_start, w1 = op->par.frf.omega_end;
  double h = op->par.peak_step * fmax (src->peak_w, 0.1), a, b, m, fa, fb, fm;
  int st, it;
  dp_ctx c;
  gsl_function F;
  op->dp_p = p;
  op->dp_n = 1;
  op->dp_w[0] = src->peak_w;
  memcpy (op->dp_X, src->xp, op->n * sizeof *op->dp_X);
  op->dp_n = 1;
  /* the seed is the other design's solution: solve at its Omega first */
  m = src->peak_w;
  op->dp_n = 1;
  fm = dp_eval (op, f, m, &st);
  if (st != CONT_OK)
    return st;
  /* drop the seed entry (other design) so later warm starts use ours */
  memmove (op->dp_w, op->dp_w + 1, (op->dp_n - 1) * sizeof *op->dp_w);
  memmove (op->dp_A, op->dp_A + 1, (op->dp_n - 1) * sizeof *op->dp_A);
  memmove (op->dp_X, op->dp_X + op->n, (op->dp_n - 1) * op->n
           * sizeof *op->dp_X);
  op->dp_n--;
  a = m - h;
  b = m + h;
  if (a < w0 || b > w1)
    return CONT_EINVAL;
  fa = dp_eval (op, f, a, &st);
  if (st != CONT_OK)
    return st;
  fb = dp_eval (op, f, b, &st);
  if (st != CONT_OK)
    return st;
  for (it = 0; it < 30 && !(fm >= fa && fm >= fb); it++)
    {
      if (fa > fm)
        {
          b = m, fb = fm;
          m = a, fm = fa;
          h *= 1.6;
          a = m - h;
          if (a < w0)
            return CONT_EINVAL; /* maximum at the range start */
          fa = dp_eval (op, f, a, &st);
        }
      else
        {
          a = m, fa = fm;
          m = b, fm = fb;
          h *= 1.6;
          b = m + h;
          if (b > w1)
            return CONT_EINVAL; /* maximum at the range end */
          fb = dp_eval (op, f, b, &st);
        }
      if (st != CONT_OK)
        return st;
    }
  if (!(fm >= fa && fm >= fb))
    return CONT_EMAXITER;
  if (fm == fa || fm == fb)
    {
      /* flat: accept the middle value */
      *peak = fm;
      *peak_w = m;
    }
  else
    {
      c.op = op;
      c.f = f;
      F.function = dp_gsl;
      F.params = &c;
      op->dp_fail = CONT_OK;
      /* GSL signals a bracket a < m < b, fm > fa, fb that does not hold
       * (m -+ h may round to m) */
      if (!(a < m && m < b && fm > fa && fm > fb)
          || gsl_min_fminimizer_set_with_values (op->gm, &F, m, -fm, a, -fa,
                                                 b, -fb)
                 != GSL_SUCCESS)
        return CONT_EGSL;
      for (it = 0; it < 100; it++)
        {
          double lo, hi;
          if (gsl_min_fminimizer_iterate (op->gm) != GSL_SUCCESS)
            break;
          if (op->dp_fail != CONT_OK)
            return op->dp_fail;
          lo = gsl_min_fminimizer_x_lower (op->gm);
          hi = gsl_min_fminimizer_x_upper (op->gm);
          if (hi - lo < op->par.peak_tol * (1.0 + fabs (lo)))
            break;
        }
      if (op->dp_fail != CONT_OK)
        return op->dp_fail;
      *peak_w = gsl_min_fminimizer_x_minimum (op->gm);
      *peak = -gsl_min_fminimizer_f_minimum (op->gm);
    }
  /* solution at the peak: the stored point nearest peak_w, re-solved */
  fm = dp_eval (op, f, *peak_w, &st);
  if (st != CONT_OK)
    return st;
  if (fm > *peak)
    *peak = fm;
  memcpy (xp, op->dp_work, op->n * sizeof *xp);
  return CONT_OK;
}

/* ---- evaluation of one design ----------------------------------------- */

static void
lev_reset (opt_problem *op)
{
  size_t l, npf = op->pf.n ? op->pf.n : 1;
  for (l = 0; l < op->nlev; l++)
    {
      lev_state *s = &op->ls[l];
      iso_frf_result_free (s->res);
      s->res = NULL;
      s->done = 0;
      s->status = CONT_OK;
      s->direct = 0;
      s->peak = NAN;
      s->msg[0] = '\0';
      memset (s->pt_done, 0, npf * sizeof *s->pt_done);
    }
}

/* Index where the traced branch first reaches Omega w (the point nearer
 * w of the first bracketing pair); (size_t)-1 if never. */
static size_t
trace_crossing (const iso_frf_result *r, double w)
{
  size_t i;
  for (i = 0; i + 1 < r->npoints; i++)
    if ((r->omega[i] - w) * (r->omega[i + 1] - w) <= 0)
      return (fabs (r->omega[i] - w) <= fabs (r->omega[i + 1] - w)) ? i
                                                                    : i + 1;
  return (size_t) -1;
}

/* Computes level l for the design in ctx (lazily). */
static int
level_eval (opt_evalctx *ctx, size_t l)
{
  opt_problem *op = ctx->op;
  lev_state *s = &op->ls[l];
  unsigned need = op->need;
  int st, try_direct;
  arc_entry *src, *ent;
  if (s->done)
    return s->status;
  s->done = 1;
  st = resolve_p (op, ctx->x, op->izhat != (size_t) -1 && l < op->nlist,
                  s->zhat, s->p, s->msg, sizeof s->msg);
  if (st != CONT_OK)
    return s->status = st;
  try_direct = !ctx->force_trace && op->par.eval_mode == OPT_EVAL_AUTO
               && !(need & OPT_NEED_TRACE);
  src = try_direct ? arc_nearest (op, l, ctx->t, 1, 0) : NULL;
  if (src != NULL)
    {
      st = direct_peak (op, ctx->f, s->p, src, &s->peak, &s->peak_w, s->xp);
      if (st == CONT_OK)
        {
          s->direct = 1;
          ctx->any_direct = 1;
          size_t isrc = (size_t) (src - op->arc[l].e);
          ent = arc_new (op, l, ctx->t); /* may move the archive */
          if (ent == NULL)
            return s->status = CONT_ENOMEM;
          src = &op->arc[l].e[isrc];
          ent->peak_ok = 1;
          ent->peak_w = s->peak_w;
          memcpy (ent->xp, s->xp, op->n * sizeof *ent->xp);
          if (src->has_start)
            {
              memcpy (ent->xs, src->xs, op->n * sizeof *ent->xs);
              ent->has_start = 1;
            }
          return s->status = CONT_OK;
        }
    }
  /* trace */
  {
    arc_entry *ws = arc_nearest (op, l, ctx->t, 0, 0);
    iso_frf_result *r = NULL;
    st = iso_frf_trace (ctx->f, s->p, ws ? ws->xs : NULL, NULL, NULL, &r);
    if (st != CONT_OK && ws != NULL && r != NULL && r->npoints == 0)
      {
        /* the warm start did not converge at the range start: cold start */
        iso_frf_result_free (r);
        r = NULL;
        st = iso_frf_trace (ctx->f, s->p, NULL, NULL, NULL, &r);
      }
    s->res = r;
    ctx->any_trace = 1;
    if (r == NULL)
      {
        snprintf (s->msg, sizeof s->msg, "trace failed: %s",
                  cont_strerror (st));
        return s->status = (st == CONT_OK) ? CONT_ENOMEM : st;
      }
    if (st != CONT_OK)
      {
        snprintf (s->msg, sizeof s->msg, "continuation failed: %s",
                  r->message[0] ? r->message : cont_strerror (st));
        return s->status = st;
      }
    if (!r->has_peak || r->npoints < 2)
      {
        snprintf (s->msg, sizeof s->msg, "no peak in the range");
        return s->status = OPT_EEVAL;
      }
    s->peak = r->peak.A1;
    s->peak_w = r->peak.omega;
    memcpy (s->xp, r->X + r->peak.index * op->n, op->n * sizeof *s->xp);
    ent = arc_new (op, l, ctx->t);
    if (ent == NULL)
      return s->status = CONT_ENOMEM;
    memcpy (ent->xs, r->X, op->n * sizeof *ent->xs);
    ent->has_start = 1;
    ent->peak_ok = (r->nfolds == 0 && r->peak_exact && r->nmaxima == 1);
    ent->peak_w = s->peak_w;
    memcpy (ent->xp, s->xp, op->n * sizeof *ent->xp);
  }
  return s->status = CONT_OK;
}

/* Point solve at frequency pf[ipf] for level l. */
static int
point_eval (opt_evalctx *ctx, size_t l, size_t ipf)
{
  opt_problem *op = ctx->op;
  lev_state *s = &op->ls[l];
  double w = op->pf.w[ipf], *X = s->xpt + ipf * op->n;
  iso_output o;
  int st;
  arc_entry *src;
  if (s->pt_done[ipf])
    return s->pt_done[ipf] > 0 ? CONT_OK : OPT_EEVAL;
  st = level_eval (ctx, l);
  if (st != CONT_OK)
    return st;
  s->pt_done[ipf] = -1;
  if (s->res != NULL && trace_crossing (s->res, w) != (size_t) -1)
    memcpy (X, s->res->X + trace_crossing (s->res, w) * op->n,
            op->n * sizeof *X);
  else if ((src = arc_nearest (op, l, ctx->t, 2, ipf)) != NULL)
    memcpy (X, src->xpt + ipf * op->n, op->n * sizeof *X);
  else if (s->res != NULL)
    memcpy (X, s->res->X, op->n * sizeof *X);
  else
    memset (X, 0, op->n * sizeof *X);
  memcpy (op->dp_pv, s->p, op->np * sizeof *op->dp_pv);
  op->dp_pv[0] = w;
  st = iso_frf_solve (ctx->f, op->dp_pv, X);
  if (st == CONT_OK)
    st = iso_frf_point (ctx->f, X, op->dp_pv, &o, NULL);
  if (st != CONT_OK)
    {
      snprintf (s->msg, sizeof s->msg, "no solution at Omega = %g: %s", w,
                cont_strerror (st));
      return st;
    }
  /* the model's phase is wrapped to (-180, 180]: unwrap it against the
   * traced branch where that crosses w */
  if (s->res != NULL && trace_crossing (s->res, w) != (size_t) -1
      && isfinite (o.phase_deg))
    {
      double ref = s->res->phase_deg[trace_crossing (s->res, w)];
      while (o.phase_deg - ref > 180.0)
        o.phase_deg -= 360.0;
      while (o.phase_deg - ref < -180.0)
        o.phase_deg += 360.0;
    }
  s->pt_phase[ipf] = o.phase_deg;
  s->pt_A1[ipf] = o.A1;
  s->pt_done[ipf] = 1;
  /* archive the solution at w with the latest entry of this level */
  if (op->arc[l].n > 0)
    {
      arc_entry *e = &op->arc[l].e[op->arc[l].n - 1];
      if (dist2 (op, e->t, ctx->t) == 0)
        {
          memcpy (e->xpt + ipf * op->n, X, op->n * sizeof *X);
          e->has_pt[ipf] = 1;
        }
    }
  return CONT_OK;
}

static int
set_fail (opt_evalctx *ctx, size_t l, int st)
{
  if (ctx->msg[0] == '\0')
    snprintf (ctx->msg, sizeof ctx->msg, "%s",
              ctx->op->ls[l].msg[0] ? ctx->op->ls[l].msg : cont_strerror (st));
  return st;
}

/* Onset: first Omega after T_a exceeded 1 where T_a < 1 again, refined by
 * the secant method on T_a(Omega) - 1 with Newton solves. */
static double
onset_eval (opt_evalctx *ctx, size_t l, int *status)
{
  opt_problem *op = ctx->op;
  const iso_frf_result *r = op->ls[l].res;
  size_t i;
  int above = 0;
  for (i = 0; i < r->npoints; i++)
    {
      if (r->A1[i] > 1.0 + 1e-9)
        above = 1;
      else if (above && r->A1[i] < 1.0 && i > 0)
        break;
    }
  if (i >= r->npoints)
    {
      *status = OPT_EEVAL;
      snprintf (op->ls[l].msg, sizeof op->ls[l].msg,
                "T_a does not fall below 1 in the range");
      return NAN;
    }
  {
    double wa = r->omega[i - 1], fa = r->A1[i - 1] - 1.0;
    double wb = r->omega[i], fb = r->A1[i] - 1.0;
    double *X = op->dp_work;
    int k, st;
    iso_output o;
    memcpy (X, r->X + i * op->n, op->n * sizeof *X);
    memcpy (op->dp_pv, op->ls[l].p, op->np * sizeof *op->dp_pv);
    for (k = 0; k < 30 && fabs (wb - wa) > 1e-12 * (1 + wb); k++)
      {
        double wn = wb - fb * (wb - wa) / (fb - fa);
        if (!(wn > fmin (r->omega[i - 1], r->omega[i]) - 1e-3)
            || !(wn < fmax (r->omega[i - 1], r->omega[i]) + 1e-3))
          break;
        op->dp_pv[0] = wn;
        st = iso_frf_solve (ctx->f, op->dp_pv, X);
        if (st == CONT_OK)
          st = iso_frf_point (ctx->f, X, op->dp_pv, &o, NULL);
        if (st != CONT_OK)
          break;
        wa = wb, fa = fb;
        wb = wn, fb = o.A1 - 1.0;
        if (fabs (fb) < 1e-13)
          break;
      }
    return wb;
  }
}

static double
measure_cb (opt_evalctx *ctx, int measure, size_t ipf, double w, int *status)
{
  opt_problem *op = ctx->op;
  size_t l = op->inominal, i;
  lev_state *s = &op->ls[l];
  int st;
  double v;
  *status = CONT_OK;
  switch (measure)
    {
    case OPT_M_ROBUST_PEAK:
    case OPT_M_ROBUST_MEAN:
      v = (measure == OPT_M_ROBUST_PEAK) ? -HUGE_VAL : 0.0;
      for (i = 0; i < op->nlist; i++)
        {
          st = level_eval (ctx, i);
          if (st != CONT_OK)
            return *status = set_fail (ctx, i, st), NAN;
          if (measure == OPT_M_ROBUST_PEAK)
            v = fmax (v, op->ls[i].peak);
          else
            v += op->ls[i].peak / (double) op->nlist;
        }
      return v;
    default:
      break;
    }
  st = level_eval (ctx, l);
  if (st != CONT_OK)
    return *status = set_fail (ctx, l, st), NAN;
  switch (measure)
    {
    case OPT_M_PEAK:
      return s->peak;
    case OPT_M_PEAK_STABLE:
      v = -HUGE_VAL;
      for (i = 0; i < s->res->npoints; i++)
        if (s->res->stable[i] == 1 && s->res->A1[i] > v)
          v = s->res->A1[i];
      if (!isfinite (v))
        {
          snprintf (ctx->msg, sizeof ctx->msg, "no stable point in range");
          *status = OPT_EEVAL;
        }
      return v;
    case OPT_M_FOLDS:
      return (double) s->res->nfolds;
    case OPT_M_ONSET:
      v = onset_eval (ctx, l, status);
      if (*status != CONT_OK)
        set_fail (ctx, l, *status);
      return v;
    default:
      break;
    }
  /* point measures */
  st = point_eval (ctx, l, ipf);
  if (st != CONT_OK)
    return *status = set_fail (ctx, l, st), NAN;
  switch (measure)
    {
    case OPT_M_PHASE:
      return s->pt_phase[ipf];
    case OPT_M_LAG:
      return -s->pt_phase[ipf];
    case OPT_M_ISOLATION:
      return s->pt_A1[ipf];
    default: /* bands */
      {
        const iso_frf_result *r = s->res;
        double mn = s->pt_phase[ipf];
        if (r->npoints == 0 || r->omega[0] > w)
          {
            snprintf (ctx->msg, sizeof ctx->msg, "%s@%g needs the Omega "
                      "range to start at or below %g",
                      opt_measure_name (measure), w, w);
            *status = OPT_ESPEC;
            return NAN;
          }
        for (i = 0; i < r->npoints && r->omega[i] <= w; i++)
          if (r->phase_deg[i] < mn)
            mn = r->phase_deg[i];
        return (measure == OPT_M_PHASE_BAND) ? mn : -mn;
      }
    }
}

static double
param_cb (opt_evalctx *ctx, const char *name, int *status)
{
  opt_problem *op = ctx->op;
  const iso_param_info *pi;
  size_t i;
  *status = CONT_OK;
  for (i = 0; i < op->nvar; i++)
    if (strcmp (op->varname[i], name) == 0)
      return ctx->x[i];
  pi = param_info (op->T, name);
  if (pi != NULL && pi->kind == ISO_GROUP)
    {
      lev_state *s = &op->ls[op->inominal];
      size_t k = iso_model_pindex (op->m, name);
      if (!s->done)
        {
          /* resolve only (no response needed) */
          if (resolve_p (op, ctx->x, 0, 0.0, s->p, s->msg, sizeof s->msg)
              == CONT_OK)
            return s->p[k];
        }
      else if (s->status == CONT_OK || s->res != NULL || s->direct)
        return s->p[k];
      else if (resolve_p (op, ctx->x, 0, 0.0, op->dp_pv, s->msg,
                          sizeof s->msg)
               == CONT_OK)
        return op->dp_pv[k];
    }
  for (i = op->nset; i-- > 0;)
    if (strcmp (op->setname[i], name) == 0)
      return op->setval[i];
  if (pi != NULL && isfinite (pi->def))
    return pi->def;
  *status = OPT_EEVAL;
  snprintf (ctx->msg, sizeof ctx->msg, "parameter '%s' has no value "
            "(resolve failed or no default)", name);
  return NAN;
}

/* Evaluates objective and constraints at design x (t normalised).
 * Returns the status (CONT_OK or the first failure); *f and c[] receive
 * the values (NaN where undefined). */
static int
design_eval (opt_problem *op, const double x[], const double t[],
             int force_trace, iso_frf *f, double *fobj, double c[],
             opt_evalctx *ctx)
{
  int st, sc, ret;
  size_t i;
  memset (ctx, 0, sizeof *ctx);
  ctx->op = op;
  ctx->x = x;
  ctx->t = t;
  ctx->force_trace = force_trace;
  ctx->f = f;
  lev_reset (op);
  *fobj = opt_expr_eval (&op->obj, ctx, measure_cb, param_cb, &st);
  if (st != CONT_OK && ctx->msg[0] == '\0')
    snprintf (ctx->msg, sizeof ctx->msg, "objective undefined: %s",
              st == CONT_ENAN ? "not a finite number" : cont_strerror (st));
  ret = st;
  for (i = 0; i < op->ncons; i++)
    {
      c[i] = opt_expr_eval (&op->cons[i], ctx, measure_cb, param_cb, &sc);
      if (sc != CONT_OK && ret == CONT_OK)
        {
          ret = sc;
          if (ctx->msg[0] == '\0')
            snprintf (ctx->msg, sizeof ctx->msg, "constraint '%s' undefined",
                      op->cons[i].spec);
        }
    }
  return ret;
}

/* ---- history ---------------------------------------------------------- */

static int
hist_add (opt_problem *op, const double x[], double fobj, double fval,
          const double c[], int status, const char *mode, const char *msg,
          double dt)
{
  opt_record *r;
  size_t k = op->nhist, i;
  if (k == op->histcap)
    {
      size_t cap = op->histcap ? 2 * op->histcap : 64;
      void *a = realloc (op->hist, cap * sizeof *op->hist);
      if (a == NULL)
        return CONT_ENOMEM;
      op->hist = a;
      a = realloc (op->hx, cap * op->nvar * sizeof *op->hx);
      if (a == NULL)
        return CONT_ENOMEM;
      op->hx = a;
      a = realloc (op->hc, cap * (op->ncons + 1) * sizeof *op->hc);
      if (a == NULL)
        return CONT_ENOMEM;
      op->hc = a;
      a = realloc (op->hmsg, cap * sizeof *op->hmsg);
      if (a == NULL)
        return CONT_ENOMEM;
      op->hmsg = a;
      op->histcap = cap;
    }
  r = &op->hist[k];
  memcpy (op->hx + k * op->nvar, x, op->nvar * sizeof *x);
  for (i = 0; i < op->ncons; i++)
    op->hc[k * (op->ncons + 1) + i] = c[i];
  snprintf (op->hmsg[k], sizeof op->hmsg[k], "%.159s", msg ? msg : "");
  r->index = k;
  r->start = op->start;
  r->objective = fobj;
  r->fvalue = fval;
  r->status = status;
  r->mode = mode;
  r->time_s = dt;
  op->nhist++;
  return CONT_OK;
}

/* Pointers of the records are set on access (arrays may move). */
const opt_record *
opt_problem_history (const opt_problem *op, size_t i)
{
  opt_record *r;
  if (op == NULL || i >= op->nhist)
    return NULL;
  r = &((opt_problem *) op)->hist[i];
  r->x = op->hx + i * op->nvar;
  r->c = op->hc + i * (op->ncons + 1);
  r->message = op->hmsg[i];
  return r;
}

size_t
opt_problem_nhistory (const opt_problem *op)
{
  return op ? op->nhist : 0;
}

/* ---- NLopt adapters ---------------------------------------------------- */

static void
t_to_x (const opt_problem *op, const double t[], double x[])
{
  size_t i;
  for (i = 0; i < op->nvar; i++)
    x[i] = op->lo[i] + t[i] * (op->hi[i] - op->lo[i]);
}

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
  st = design_eval (op, op->cx, op->ct, 0, op->f, &fobj, op->cc, &ctx);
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
      if (st == CONT_ENOMEM || st == CONT_ELAPACK
          || op->par.on_failure == OPT_FAIL_STOP)
        {
          op->fatal = 1;
          snprintf (op->fatal_msg, sizeof op->fatal_msg,
                    "evaluation %zu failed: %.400s", op->nhist, ctx.msg);
          if (op->nl)
            nlopt_force_stop (op->nl);
        }
    }
  if (!op->constraints_in_nlopt && op->ncons > 0)
    fval += op->par.penalty_weight * viol;
  if (ctx.any_trace && ctx.any_direct)
    mode = "mixed";
  else if (ctx.any_trace)
    mode = "trace", op->ntraces++;
  else if (ctx.any_direct)
    mode = "direct", op->ndirect++;
  else
    mode = "none";
  if (ctx.any_trace && ctx.any_direct)
    op->ntraces++;
  op->cf = fobj;
  op->cfval = fval;
  op->cst = st;
  op->cache_valid = 1;
  if (hist_add (op, op->cx, (st == CONT_OK) ? fobj : NAN, fval, op->cc, st,
                mode, st == CONT_OK ? "" : ctx.msg, now_s () - t0)
      != CONT_OK)
    {
      op->fatal = 1;
      snprintf (op->fatal_msg, sizeof op->fatal_msg, "out of memory");
      if (op->nl)
        nlopt_force_stop (op->nl);
    }
  if (!op->fatal && op->par.stop != NULL && op->par.stop (op->par.stop_data))
    {
      /* the caller's stop hook (e.g. the CLI on SIGINT) */
      op->fatal = 1;
      snprintf (op->fatal_msg, sizeof op->fatal_msg, "stopped by the caller "
                "after %zu evaluations", op->nhist);
      if (op->nl)
        nlopt_force_stop (op->nl);
    }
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

/* ---- solve ------------------------------------------------------------ */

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

static int
result_alloc (opt_problem *op)
{
  free (op->bx);
  free (op->bc);
  free (op->bp);
  free (op->bsat);
  op->bx = calloc (op->nvar, sizeof *op->bx);
  op->bc = calloc (op->ncons + 1, sizeof *op->bc);
  op->bp = calloc (op->np, sizeof *op->bp);
  op->bsat = calloc (op->ncons + 1, sizeof *op->bsat);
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

static int
verify_best (opt_problem *op, const double x[])
{
  opt_evalctx ctx;
  double t[64], *tt = t, fobj;
  size_t i;
  int st;
  if (op->nvar > 64)
    {
      tt = malloc (op->nvar * sizeof *tt);
      if (tt == NULL)
        return CONT_ENOMEM;
    }
  for (i = 0; i < op->nvar; i++)
    tt[i] = (x[i] - op->lo[i]) / (op->hi[i] - op->lo[i]);
  st = design_eval (op, x, tt, 1, op->fv, &fobj, op->bc, &ctx);
  if (tt != t)
    free (tt);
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

nlopt_result
opt_problem_solve (opt_problem *op, const double x0[])
{
  size_t k, i, ib;
  unsigned long long rs;
  double t0 = now_s (), *tstart = NULL, fmin;
  nlopt_result ret = NLOPT_SUCCESS, best_ret = NLOPT_FAILURE;
  nlopt_algorithm alg;
  int st, maxeval;
  char runmsg[OPT_MSGLEN] = "";

  if (op == NULL)
    return NLOPT_INVALID_ARGS;
  op->err[0] = '\0';
  op->have_result = 0;
  st = setup (op);
  if (st != CONT_OK)
    return (st == CONT_ENOMEM) ? NLOPT_OUT_OF_MEMORY : NLOPT_INVALID_ARGS;
  alg = op->par.algorithm;
  if (is_algo_gradient (alg))
    {
      snprintf (op->err, sizeof op->err, "%s needs gradients; the objectives "
                "are derivative-free (use LN_* or GN_*)",
                nlopt_algorithm_to_string (alg));
      return NLOPT_INVALID_ARGS;
    }
  if (st == CONT_OK && result_alloc (op) != CONT_OK)
    return NLOPT_OUT_OF_MEMORY;
  free (op->cref);
  op->cref = calloc (op->ncons + 1, sizeof *op->cref);
  tstart = calloc (op->nvar, sizeof *tstart);
  if (op->cref == NULL || tstart == NULL)
    {
      free (tstart);
      return NLOPT_OUT_OF_MEMORY;
    }
  op->nhist = 0;
  op->nfailed = op->ntraces = op->ndirect = 0;
  op->have_worst = 0;
  op->fatal = 0;
  op->cache_valid = 0;
  rs = (unsigned long long) op->par.seed;
  maxeval = op->par.maxeval > 0 ? op->par.maxeval
                                : (is_algo_global (alg) ? 200 : 100);
  for (k = 0; k < op->par.multistart && !op->fatal; k++)
    {
      nlopt_opt nl = nlopt_create (alg, (unsigned) op->nvar);
      nlopt_opt loc = NULL;
      double *lb, *ub, *step;
      if (nl == NULL)
        {
          free (tstart);
          snprintf (op->err, sizeof op->err, "NLopt cannot create %s",
                    nlopt_algorithm_to_string (alg));
          return NLOPT_INVALID_ARGS;
        }
      op->start = k;
      op->nl = nl;
      lb = calloc (3 * op->nvar, sizeof *lb);
      if (lb == NULL)
        {
          nlopt_destroy (nl);
          op->nl = NULL;
          free (tstart);
          return NLOPT_OUT_OF_MEMORY;
        }
      ub = lb + op->nvar;
      step = ub + op->nvar;
      for (i = 0; i < op->nvar; i++)
        {
          lb[i] = 0.0;
          ub[i] = 1.0;
          step[i] = op->par.initial_step;
          if (k == 0)
            tstart[i] = x0 ? (x0[i] - op->lo[i]) / (op->hi[i] - op->lo[i])
                           : 0.5;
          else
            tstart[i] = rng_uniform (&rs);
          if (tstart[i] < 0)
            tstart[i] = 0;
          if (tstart[i] > 1)
            tstart[i] = 1;
        }
      nlopt_srand (op->par.seed + k);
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
        if (sr <= 0)
          {
            snprintf (op->err, sizeof op->err, "NLopt rejected the options "
                      "of %s: %s", nlopt_algorithm_to_string (alg),
                      nlopt_result_to_string (sr));
            free (lb);
            nlopt_destroy (nl);
            op->nl = NULL;
            free (tstart);
            return sr;
          }
      }
      if (alg == NLOPT_G_MLSL || alg == NLOPT_G_MLSL_LDS
          || alg == NLOPT_AUGLAG || alg == NLOPT_AUGLAG_EQ)
        {
          loc = nlopt_create (op->par.local_algorithm, (unsigned) op->nvar);
          if (loc == NULL)
            {
              free (lb);
              nlopt_destroy (nl);
              op->nl = NULL;
              free (tstart);
              snprintf (op->err, sizeof op->err, "NLopt cannot create the "
                        "local optimiser");
              return NLOPT_INVALID_ARGS;
            }
          if (nlopt_set_xtol_abs1 (loc, op->par.xtol_abs) <= 0
              || nlopt_set_initial_step (loc, step) <= 0
              || nlopt_set_maxeval (loc, maxeval) <= 0
              || nlopt_set_local_optimizer (nl, loc) <= 0)
            {
              snprintf (op->err, sizeof op->err, "NLopt rejected the local "
                        "optimiser %s",
                        nlopt_algorithm_to_string (op->par.local_algorithm));
              free (lb);
              nlopt_destroy (loc);
              nlopt_destroy (nl);
              op->nl = NULL;
              free (tstart);
              return NLOPT_INVALID_ARGS;
            }
#undef OPT_NL
        }
      op->constraints_in_nlopt = 0;
      if (op->ncons > 0)
        {
          nlopt_result r = NLOPT_SUCCESS;
          op->constraints_in_nlopt = 1;
          for (i = 0; i < op->ncons && r > 0; i++)
            {
              op->cref[i].op = op;
              op->cref[i].i = i;
              r = nlopt_add_inequality_constraint (nl, nl_constraint,
                                                   &op->cref[i],
                                                   op->par.constraint_tol);
            }
          if (r <= 0)
            {
              nlopt_remove_inequality_constraints (nl);
              op->constraints_in_nlopt = 0;
            }
        }
      op->cache_valid = 0;
      ret = nlopt_optimize (nl, tstart, &fmin);
      if (k == 0 || ret > 0 || best_ret <= 0)
        best_ret = (ret > 0 || best_ret <= 0) ? ret : best_ret;
      if (ret < 0 && ret != NLOPT_FORCED_STOP && ret != NLOPT_ROUNDOFF_LIMITED)
        snprintf (runmsg, sizeof runmsg, "start %zu: %s%s%s", k,
                  nlopt_result_to_string (ret),
                  nlopt_get_errmsg (nl) ? ": " : "",
                  nlopt_get_errmsg (nl) ? nlopt_get_errmsg (nl) : "");
      nlopt_destroy (loc);
      nlopt_destroy (nl);
      op->nl = NULL;
      free (lb);
    }
  free (tstart);
  if (op->fatal)
    best_ret = NLOPT_FORCED_STOP;
  op->res.status = best_ret;
  if (op->fatal)
    snprintf (op->status_text, sizeof op->status_text, "forced stop: %.480s",
              op->fatal_msg);
  else if (runmsg[0] && best_ret < 0)
    snprintf (op->status_text, sizeof op->status_text, "%s", runmsg);
  else
    snprintf (op->status_text, sizeof op->status_text, "%s",
              nlopt_result_to_string (best_ret));
  /* best design from the history */
  op->res.evaluations = op->nhist;
  op->res.failed = op->nfailed;
  op->res.traces = op->ntraces;
  op->res.direct = op->ndirect;
  if (op->nhist > 0)
    {
      ib = best_record (op);
      memcpy (op->bx, op->hx + ib * op->nvar, op->nvar * sizeof *op->bx);
      op->res.objective_opt = op->hist[ib].objective;
      if (op->hist[ib].status == CONT_OK)
        {
          st = verify_best (op, op->bx);
          op->res.verified = (st == CONT_OK);
          if (op->res.verified
              && !(fabs (op->res.objective - op->res.objective_opt)
                   <= 1e-6 * (1.0 + fabs (op->res.objective))))
            {
              size_t len = strlen (op->status_text);
              snprintf (op->status_text + len, sizeof op->status_text - len,
                        "; warning: the verifying trace gives %.10g, the "
                        "optimiser saw %.10g (branch changed?)",
                        op->res.objective, op->res.objective_opt);
            }
          else if (!op->res.verified)
            {
              size_t len = strlen (op->status_text);
              snprintf (op->status_text + len, sizeof op->status_text - len,
                        "; the verifying trace failed");
            }
        }
      else
        {
          op->res.verified = 0;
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
        }
    }
  else
    {
      op->res.verified = 0;
      op->res.objective = op->res.objective_opt = NAN;
    }
  op->res.status_text = op->status_text;
  op->res.x = op->bx;
  op->res.c = op->bc;
  op->res.satisfied = op->bsat;
  op->res.time_s = now_s () - t0;
  op->have_result = 1;
  return op->res.status;
}

int
opt_problem_evaluate (opt_problem *op, const double x[], double *f,
                      double c[])
{
  opt_evalctx ctx;
  double t[64], fobj, *cc;
  size_t i;
  int st;
  if (op == NULL || x == NULL || op->nvar > 64)
    return CONT_EINVAL;
  st = setup (op);
  if (st != CONT_OK)
    return st;
  cc = calloc (op->ncons + 1, sizeof *cc);
  if (cc == NULL)
    return CONT_ENOMEM;
  for (i = 0; i < op->nvar; i++)
    t[i] = (x[i] - op->lo[i]) / (op->hi[i] - op->lo[i]);
  st = design_eval (op, x, t, 1, op->fv, &fobj, cc, &ctx);
  if (f)
    *f = fobj;
  if (c)
    memcpy (c, cc, op->ncons * sizeof *c);
  free (cc);
  if (st != CONT_OK)
    snprintf (op->err, sizeof op->err, "%s", ctx.msg);
  return st;
}

/* ---- accessors -------------------------------------------------------- */

const opt_result *
opt_problem_result (const opt_problem *op)
{
  return (op && op->have_result) ? &op->res : NULL;
}

const iso_frf_result *
opt_problem_best_frf (const opt_problem *op)
{
  return op ? op->bfrf : NULL;
}

const hb_plan *
opt_problem_plan (const opt_problem *op)
{
  return (op && op->fv) ? iso_frf_plan (op->fv) : NULL;
}

const iso_model *
opt_problem_model (const opt_problem *op)
{
  return op ? op->m : NULL;
}

const double *
opt_problem_best_p (const opt_problem *op)
{
  return (op && op->have_result) ? op->bp : NULL;
}

size_t
opt_problem_nvar (const opt_problem *op)
{
  return op ? op->nvar : 0;
}

const char *
opt_problem_var_name (const opt_problem *op, size_t i)
{
  return (op && i < op->nvar) ? op->varname[i] : NULL;
}

void
opt_problem_var_bounds (const opt_problem *op, size_t i, double *lo,
                        double *hi)
{
  if (op && i < op->nvar)
    {
      if (lo)
        *lo = op->lo[i];
      if (hi)
        *hi = op->hi[i];
    }
}

size_t
opt_problem_ncons (const opt_problem *op)
{
  return op ? op->ncons : 0;
}

const char *
opt_problem_cons_spec (const opt_problem *op, size_t i)
{
  return (op && i < op->ncons) ? op->cons[i].spec : NULL;
}

const char *
opt_problem_objective_spec (const opt_problem *op)
{
  return (op && op->has_obj) ? op->obj.spec : NULL;
}

const char *
opt_problem_errmsg (const opt_problem *op)
{
  return op ? op->err : "no problem object";
}
