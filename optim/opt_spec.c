/* optim/opt_spec.c -- objective and constraint expressions of libopt.
 *
 * Part of isocont.  Grammar (recursive descent):
 *   expr   := term (('+' | '-') term)*
 *   term   := factor (('*' | '/') factor)*
 *   factor := ('+' | '-') factor | NUMBER | '(' expr ')' | atom
 *   atom   := MEASURE ['@' NUMBER] | NAME
 * Measures: peak, peak-stable, robust-peak, robust-mean, phase@W, lag@W,
 * phase-band@W, lag-band@W, isolation@W, onset, folds.  Names are
 * parameters of the model or the constants g, pi.  A hyphenated measure
 * name is read as one token ("peak-stable" is not "peak - stable").
 * Constraints: expr ('>=' | '<=' | '>' | '<') expr, stored as one
 * expression c with c <= 0 feasible; keywords no-fold, not-bistable. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "opt_internal.h"

static const struct
{
  const char *name;
  int at;       /* 1: needs @W                 */
  unsigned need;
} measures[OPT_M_COUNT] = {
  { "peak", 0, OPT_NEED_NOMINAL | OPT_NEED_PEAK },
  { "peak-stable", 0, OPT_NEED_NOMINAL | OPT_NEED_TRACE | OPT_NEED_STAB },
  { "robust-peak", 0, OPT_NEED_LEVELS | OPT_NEED_PEAK },
  { "robust-mean", 0, OPT_NEED_LEVELS | OPT_NEED_PEAK },
  { "phase", 1, OPT_NEED_NOMINAL },
  { "lag", 1, OPT_NEED_NOMINAL },
  { "phase-band", 1, OPT_NEED_NOMINAL | OPT_NEED_TRACE },
  { "lag-band", 1, OPT_NEED_NOMINAL | OPT_NEED_TRACE },
  { "isolation", 1, OPT_NEED_NOMINAL },
  { "onset", 0, OPT_NEED_NOMINAL | OPT_NEED_TRACE },
  { "folds", 0, OPT_NEED_NOMINAL | OPT_NEED_TRACE },
};

const char *
opt_measure_name (int measure)
{
  return (measure >= 0 && measure < OPT_M_COUNT) ? measures[measure].name
                                                 : "?";
}

typedef struct
{
  const char *s, *p;
  opt_expr *e;
  opt_pfreqs *pf;
  int (*is_name) (const char *, void *);
  void *data;
  char *err;
  size_t errlen;
  int failed;
} parser;

static int
fail (parser *ps, const char *what)
{
  if (!ps->failed)
    snprintf (ps->err, ps->errlen, "'%s': %s at position %d", ps->s, what,
              (int) (ps->p - ps->s) + 1);
  ps->failed = 1;
  return -1;
}

static void
skip (parser *ps)
{
  while (*ps->p == ' ' || *ps->p == '\t')
    ps->p++;
}

static int
node_new (parser *ps, int kind)
{
  opt_expr *e = ps->e;
  opt_node *nd;
  if (e->nn == e->cap)
    {
      size_t cap = e->cap ? 2 * e->cap : 16;
      void *a = realloc (e->nodes, cap * sizeof *e->nodes);
      if (a == NULL)
        return fail (ps, "out of memory");
      e->nodes = a;
      e->cap = cap;
    }
  nd = &e->nodes[e->nn];
  memset (nd, 0, sizeof *nd);
  nd->kind = kind;
  nd->a = nd->b = -1;
  return (int) e->nn++;
}

static int
binary (parser *ps, int kind, int a, int b)
{
  int k;
  if (a < 0 || b < 0)
    return -1;
  k = node_new (ps, kind);
  if (k < 0)
    return -1;
  ps->e->nodes[k].a = a;
  ps->e->nodes[k].b = b;
  return k;
}

static size_t
pf_add (parser *ps, double w)
{
  opt_pfreqs *pf = ps->pf;
  size_t i;
  for (i = 0; i < pf->n; i++)
    if (pf->w[i] == w)
      return i;
  if (pf->n == pf->cap)
    {
      size_t cap = pf->cap ? 2 * pf->cap : 8;
      void *a = realloc (pf->w, cap * sizeof *pf->w);
      if (a == NULL)
        {
          fail (ps, "out of memory");
          return 0;
        }
      pf->w = a;
      pf->cap = cap;
    }
  pf->w[pf->n] = w;
  return pf->n++;
}

static int expr (parser *ps);

static int
atom (parser *ps)
{
  char id[OPT_NAMELEN];
  size_t len = 0;
  int m, k;
  while (isalnum ((unsigned char) *ps->p) || *ps->p == '_')
    {
      if (len + 1 >= sizeof id)
        return fail (ps, "name too long");
      id[len++] = *ps->p++;
    }
  id[len] = '\0';
  /* hyphenated measure names */
  if (*ps->p == '-')
    {
      for (m = 0; m < OPT_M_COUNT; m++)
        {
          size_t ml = strlen (measures[m].name);
          if (ml > len && strncmp (measures[m].name, id, len) == 0
              && measures[m].name[len] == '-'
              && strncmp (ps->p, measures[m].name + len, ml - len) == 0
              && !isalnum ((unsigned char) ps->p[ml - len])
              && ps->p[ml - len] != '_')
            {
              ps->p += ml - len;
              strcpy (id, measures[m].name);
              len = ml;
              break;
            }
        }
    }
  for (m = 0; m < OPT_M_COUNT; m++)
    if (strcmp (id, measures[m].name) == 0)
      break;
  if (m < OPT_M_COUNT)
    {
      k = node_new (ps, OPT_N_MEASURE);
      if (k < 0)
        return -1;
      ps->e->nodes[k].measure = m;
      ps->e->need |= measures[m].need;
      skip (ps);
      if (*ps->p == '@')
        {
          char *end;
          double w;
          if (!measures[m].at)
            return fail (ps, "this measure takes no @W");
          ps->p++;
          w = strtod (ps->p, &end);
          if (end == ps->p || !isfinite (w) || w < 0)
            return fail (ps, "expected a frequency Omega >= 0 after '@'");
          ps->p = end;
          ps->e->nodes[k].num = w;
          ps->e->nodes[k].ipf = pf_add (ps, w);
          if (ps->failed)
            return -1;
        }
      else if (measures[m].at)
        return fail (ps, "this measure needs @W (e.g. phase@0.3)");
      return k;
    }
  if (strcmp (id, "g") != 0 && strcmp (id, "pi") != 0
      && (ps->is_name == NULL || !ps->is_name (id, ps->data)))
    {
      char msg[OPT_NAMELEN + 96];
      snprintf (msg, sizeof msg, "'%s' is neither a measure nor a parameter "
                "of the model", id);
      return fail (ps, msg);
    }
  k = node_new (ps, OPT_N_PARAM);
  if (k < 0)
    return -1;
  strcpy (ps->e->nodes[k].name, id);
  return k;
}

static int
factor (parser *ps)
{
  skip (ps);
  if (*ps->p == '-' || *ps->p == '+')
    {
      int neg = (*ps->p == '-'), a, k;
      ps->p++;
      a = factor (ps);
      if (a < 0 || !neg)
        return a;
      k = node_new (ps, OPT_N_NEG);
      if (k < 0)
        return -1;
      ps->e->nodes[k].a = a;
      return k;
    }
  if (*ps->p == '(')
    {
      int a;
      ps->p++;
      a = expr (ps);
      skip (ps);
      if (a < 0)
        return -1;
      if (*ps->p != ')')
        return fail (ps, "expected ')'");
      ps->p++;
      return a;
    }
  if (isdigit ((unsigned char) *ps->p) || *ps->p == '.')
    {
      char *end;
      double v = strtod (ps->p, &end);
      int k;
      if (end == ps->p || !isfinite (v))
        return fail (ps, "bad number");
      ps->p = end;
      k = node_new (ps, OPT_N_NUM);
      if (k < 0)
        return -1;
      ps->e->nodes[k].num = v;
      return k;
    }
  if (isalpha ((unsigned char) *ps->p) || *ps->p == '_')
    return atom (ps);
  return fail (ps, "expected a number, a measure or a parameter");
}

/* A left-associative chain next (OP next)* of the operators c1 (node
 * kind k1) and c2 (k2). */
static int
chain (parser *ps, int (*next) (parser *), char c1, int k1, char c2, int k2)
{
  int a = next (ps);
  for (;;)
    {
      skip (ps);
      if (a < 0)
        return -1;
      if (*ps->p == c1 || *ps->p == c2)
        {
          int kind = (*ps->p == c1) ? k1 : k2;
          ps->p++;
          a = binary (ps, kind, a, next (ps));
        }
      else
        return a;
    }
}

static int
term (parser *ps)
{
  return chain (ps, factor, '*', OPT_N_MUL, '/', OPT_N_DIV);
}

static int
expr (parser *ps)
{
  return chain (ps, term, '+', OPT_N_ADD, '-', OPT_N_SUB);
}

void
opt_expr_clear (opt_expr *e)
{
  if (e == NULL)
    return;
  free (e->nodes);
  memset (e, 0, sizeof *e);
  e->root = -1;
}

static int
parse_into (opt_expr *e, const char *spec, const char *text, opt_pfreqs *pf,
            int (*is_name) (const char *, void *), void *data, char *err,
            size_t errlen, int cons)
{
  parser ps;
  memset (&ps, 0, sizeof ps);
  opt_expr_clear (e);
  if (spec == NULL || strlen (spec) >= OPT_SPECLEN)
    {
      snprintf (err, errlen, "spec missing or too long");
      return OPT_ESPEC;
    }
  strcpy (e->spec, spec);
  ps.s = text;
  ps.p = text;
  ps.e = e;
  ps.pf = pf;
  ps.is_name = is_name;
  ps.data = data;
  ps.err = err;
  ps.errlen = errlen;
  if (!cons)
    {
      e->root = expr (&ps);
      skip (&ps);
      if (e->root >= 0 && *ps.p != '\0')
        fail (&ps, "unexpected character");
    }
  else
    {
      int lhs = expr (&ps), rhs, ge;
      skip (&ps);
      if (lhs >= 0)
        {
          if (ps.p[0] == '>' || ps.p[0] == '<')
            {
              ge = (ps.p[0] == '>');
              ps.p += (ps.p[1] == '=') ? 2 : 1;
              rhs = expr (&ps);
              skip (&ps);
              if (rhs >= 0 && *ps.p != '\0')
                fail (&ps, "unexpected character");
              else if (rhs >= 0)
                e->root = ge ? binary (&ps, OPT_N_SUB, rhs, lhs)
                             : binary (&ps, OPT_N_SUB, lhs, rhs);
            }
          else
            fail (&ps, "expected '>=' or '<=' (constraint EXPR>=EXPR)");
        }
    }
  if (ps.failed || e->root < 0)
    {
      if (!ps.failed)
        snprintf (err, errlen, "'%s': cannot parse", spec);
      opt_expr_clear (e);
      return OPT_ESPEC;
    }
  return CONT_OK;
}

int
opt_expr_parse (opt_expr *e, const char *spec, opt_pfreqs *pf,
                int (*is_name) (const char *, void *), void *data, char *err,
                size_t errlen)
{
  return parse_into (e, spec, spec, pf, is_name, data, err, errlen, 0);
}

int
opt_constraint_parse (opt_expr *e, const char *spec, opt_pfreqs *pf,
                      int (*is_name) (const char *, void *), void *data,
                      char *err, size_t errlen)
{
  const char *text = spec;
  if (spec != NULL && strcmp (spec, "no-fold") == 0)
    text = "folds<=0";
  else if (spec != NULL && strcmp (spec, "not-bistable") == 0)
    text = "1+gamma*(1-delta)>=0";
  return parse_into (e, spec, text, pf, is_name, data, err, errlen, 1);
}

static double
eval_node (const opt_expr *e, int k, opt_evalctx *ctx, opt_measure_fn mf,
           opt_param_fn pfn, int *status)
{
  const opt_node *nd = &e->nodes[k];
  double a, b;
  int st = CONT_OK;
  switch (nd->kind)
    {
    case OPT_N_NUM:
      return nd->num;
    case OPT_N_PARAM:
      if (strcmp (nd->name, "g") == 0)
        return 9.80665;
      if (strcmp (nd->name, "pi") == 0)
        return 3.14159265358979323846;
      a = pfn (ctx, nd->name, &st);
      break;
    case OPT_N_MEASURE:
      a = mf (ctx, nd->measure, nd->ipf, nd->num, &st);
      break;
    case OPT_N_NEG:
      return -eval_node (e, nd->a, ctx, mf, pfn, status);
    default:
      a = eval_node (e, nd->a, ctx, mf, pfn, status);
      b = eval_node (e, nd->b, ctx, mf, pfn, status);
      switch (nd->kind)
        {
        case OPT_N_ADD:
          return a + b;
        case OPT_N_SUB:
          return a - b;
        case OPT_N_MUL:
          return a * b;
        default:
          return a / b;
        }
    }
  if (st != CONT_OK && *status == CONT_OK)
    *status = st;
  return a;
}

double
opt_expr_eval (const opt_expr *e, opt_evalctx *ctx, opt_measure_fn mf,
               opt_param_fn pfn, int *status)
{
  double v;
  *status = CONT_OK;
  if (e == NULL || e->root < 0)
    {
      *status = OPT_ESPEC;
      return NAN;
    }
  v = eval_node (e, e->root, ctx, mf, pfn, status);
  if (*status == CONT_OK && !isfinite (v))
    *status = CONT_ENAN;
  return v;
}
