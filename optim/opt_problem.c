/* optim/opt_problem.c -- the problem object of libopt (see opt.h):
 * options, allocation, the ordered base settings, the design variables,
 * the objective, constraints and excitation levels, and the accessors.
 *
 * Part of isocont.  The problem owns the ordered base settings, the
 * design variables, the parsed objective and constraints, the base
 * iso_model and two iso_frf objects (evaluations; final verification with
 * Hill stability), an archive of evaluated designs for warm starts, the
 * history, and the scratch of the direct peak search (opt_internal.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "opt_internal.h"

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

const iso_param_info *
opt_param_info (const iso_model_type *T, const char *name)
{
  size_t i;
  name = iso_model_type_param_name (T, name); /* an alias: its parameter */
  for (i = 0; name != NULL && i < T->nparams; i++)
    if (strcmp (T->params[i].name, name) == 0)
      return &T->params[i];
  return NULL;
}

static int
is_param_name (const char *name, void *data)
{
  opt_problem *op = data;
  return opt_param_info (op->T, name) != NULL;
}


/* ---- alloc / free ---------------------------------------------------- */

void *
opt_renew (void *old, size_t n, size_t size)
{
  free (old);
  return calloc (n, size);
}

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

void
opt_problem_free (opt_problem *op)
{
  size_t i;
  if (op == NULL)
    return;
  opt_levels_free (op);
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
  free (op->tv);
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
      OPT_RESIZE_OR_RETURN (op->setname, cap);
      OPT_RESIZE_OR_RETURN (op->setval, cap);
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
  if (opt_param_info (op->T, name) == NULL)
    {
      snprintf (op->err, sizeof op->err, "%s: unknown parameter '%s'",
                op->T->name, name);
      return ISO_EUNKNOWN;
    }
  return setting_add (op, name, v);
}

/* Copies the next item of the comma-separated list *s into buf (size
 * bytes) and moves *s past it and its comma.  Returns the item's length,
 * or (size_t) -1 if it does not fit (*s unchanged). */
static size_t
next_item (const char **s, char *buf, size_t size)
{
  size_t len = strcspn (*s, ",");
  if (len >= size)
    return (size_t) -1;
  memcpy (buf, *s, len);
  buf[len] = '\0';
  *s += len;
  if (**s == ',')
    (*s)++;
  return len;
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
            int st;
            if (next_item (&s, buf, sizeof buf) == (size_t) -1)
              return CONT_EINVAL;
            st = opt_problem_set (op, buf);
            if (st != CONT_OK)
              return st;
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
  pi = opt_param_info (op->T, name);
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
      OPT_RESIZE_OR_RETURN (op->varname, cap);
      OPT_RESIZE_OR_RETURN (op->lo, cap);
      OPT_RESIZE_OR_RETURN (op->hi, cap);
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
      size_t len = next_item (&s, buf, sizeof buf);
      double lo, hi;
      int st;
      if (len == (size_t) -1 || len == 0)
        {
          snprintf (op->err, sizeof op->err, "--vars: bad entry in '%s'",
                    list);
          return OPT_ESPEC;
        }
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
    }
  return CONT_OK;
}

/* Parses spec into e with parse (opt_expr_parse, opt_constraint_parse)
 * against the model's parameter names; a failure's message in op->err. */
static int
parse_spec (opt_problem *op, opt_expr *e, const char *spec,
            int (*parse) (opt_expr *, const char *, opt_pfreqs *,
                          int (*) (const char *, void *), void *, char *,
                          size_t))
{
  return parse (e, spec, &op->pf, is_param_name, op, op->err, sizeof op->err);
}

int
opt_problem_set_objective (opt_problem *op, const char *spec)
{
  int st;
  if (op == NULL)
    return CONT_EINVAL;
  st = parse_spec (op, &op->obj, spec, opt_expr_parse);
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
      OPT_RESIZE_OR_RETURN (op->cons, cap);
      for (i = op->conscap; i < cap; i++)
        {
          memset (&op->cons[i], 0, sizeof op->cons[i]);
          op->cons[i].root = -1;
        }
      op->conscap = cap;
    }
  st = parse_spec (op, &op->cons[op->ncons], spec, opt_constraint_parse);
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
  if (n > 0 && opt_param_info (op->T, "Zhat") == NULL)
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

