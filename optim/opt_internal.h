/* optim/opt_internal.h -- private structures of libopt (never installed). */
#ifndef OPT_INTERNAL_H
#define OPT_INTERNAL_H

#include <stddef.h>
#include "opt.h"

#define OPT_NAMELEN 64
#define OPT_SPECLEN 256
#define OPT_MSGLEN 512

/* Measures of the response (spec atoms). */
enum
{
  OPT_M_PEAK = 0,
  OPT_M_PEAK_STABLE,
  OPT_M_ROBUST_PEAK,
  OPT_M_ROBUST_MEAN,
  OPT_M_PHASE,
  OPT_M_LAG,
  OPT_M_PHASE_BAND,
  OPT_M_LAG_BAND,
  OPT_M_ISOLATION,
  OPT_M_ONSET,
  OPT_M_FOLDS,
  OPT_M_COUNT
};

/* Expression nodes. */
enum
{
  OPT_N_NUM = 0,
  OPT_N_PARAM,
  OPT_N_MEASURE,
  OPT_N_ADD,
  OPT_N_SUB,
  OPT_N_MUL,
  OPT_N_DIV,
  OPT_N_NEG
};

/* Requirement flags of an expression. */
enum
{
  OPT_NEED_NOMINAL = 1u << 0, /* a measure at the nominal level          */
  OPT_NEED_LEVELS = 1u << 1,  /* measures at the --Zhat levels           */
  OPT_NEED_TRACE = 1u << 2,   /* a full trace (folds, bands, onset, ...) */
  OPT_NEED_STAB = 1u << 3,    /* stability along the trace               */
  OPT_NEED_PEAK = 1u << 4     /* the peak (trace or direct)              */
};

typedef struct
{
  int kind;
  double num;              /* OPT_N_NUM; W of a measure                  */
  int measure;             /* OPT_N_MEASURE                              */
  size_t ipf;              /* point-frequency index (measures with @W)   */
  char name[OPT_NAMELEN];  /* OPT_N_PARAM                                */
  int a, b;                /* operand nodes (-1 none)                    */
} opt_node;

typedef struct
{
  opt_node *nodes;
  size_t nn, cap;
  int root;
  unsigned need;
  char spec[OPT_SPECLEN];
} opt_expr;

/* Callback context for evaluating an expression. */
typedef struct opt_evalctx opt_evalctx;
typedef double (*opt_measure_fn) (opt_evalctx *ctx, int measure, size_t ipf,
                                  double w, int *status);
typedef double (*opt_param_fn) (opt_evalctx *ctx, const char *name,
                                int *status);

/* Point frequencies shared by all expressions of a problem. */
typedef struct
{
  double *w;
  size_t n, cap;
} opt_pfreqs;

/* Parses spec into e (fresh).  'is_name' tells whether an identifier is
 * a known parameter name (data passed through).  Point frequencies are
 * added to pf.  Returns CONT_OK or OPT_ESPEC (message in err). */
int opt_expr_parse (opt_expr *e, const char *spec, opt_pfreqs *pf,
                    int (*is_name) (const char *name, void *data), void *data,
                    char *err, size_t errlen);
/* Parses a constraint "A>=B", "A<=B" or a keyword into e (value = lhs -
 * rhs or rhs - lhs, feasible <= 0). */
int opt_constraint_parse (opt_expr *e, const char *spec, opt_pfreqs *pf,
                          int (*is_name) (const char *name, void *data),
                          void *data, char *err, size_t errlen);
void opt_expr_clear (opt_expr *e);
/* Value of e; *status receives CONT_OK or the first failure. */
double opt_expr_eval (const opt_expr *e, opt_evalctx *ctx, opt_measure_fn mf,
                      opt_param_fn pfn, int *status);
/* 1 if the expression contains a measure. */
int opt_expr_has_measure (const opt_expr *e);
const char *opt_measure_name (int measure);

#endif /* OPT_INTERNAL_H */
