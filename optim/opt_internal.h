/* optim/opt_internal.h -- private structures of libopt (never installed). */
#ifndef OPT_INTERNAL_H
#define OPT_INTERNAL_H

#include <stddef.h>
#include <gsl/gsl_min.h>
#include "opt.h"

#define OPT_NAMELEN 64
#define OPT_SPECLEN 256
#define OPT_MSGLEN 512
#define OPT_DP_MAX 96 /* Omega points of one direct peak search */

/* Resizes the array P (an lvalue) to CAP elements, or returns CONT_ENOMEM
 * from the calling function (P is then unchanged). */
#define OPT_RESIZE_OR_RETURN(P, CAP)                                        \
  do                                                                        \
    {                                                                       \
      void *opt_resized_ = realloc ((P), (CAP) * sizeof *(P));              \
      if (opt_resized_ == NULL)                                             \
        return CONT_ENOMEM;                                                 \
      (P) = opt_resized_;                                                   \
    }                                                                       \
  while (0)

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
const char *opt_measure_name (int measure);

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
  double *tv;         /* nvar: normalised design of a verification   */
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
  int fatal;                /* the run is being ended (nlopt_force_stop) */
  int fatal_status;         /* its status: OPT_EEVAL, CONT_ENOMEM, ...   */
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

/* ---- problem (opt_problem.c) ---------------------------------------- */

/* Frees old and returns n zeroed elements of size bytes (NULL when out
 * of memory). */
void *opt_renew (void *old, size_t n, size_t size);
/* Parameter NAME of model type T; NULL if there is none. */
const iso_param_info *opt_param_info (const iso_model_type *T,
                                      const char *name);

/* ---- setup (opt_setup.c) --------------------------------------------- */

/* Builds the base model, the two FRF objects, the levels and the scratch
 * of a solve or an evaluation from the specs (rebuilt every time).
 * Returns CONT_OK or a status with the reason in op->err. */
int opt_setup (opt_problem *op);
/* Frees the levels and their archives (op->ls, op->arc). */
void opt_levels_free (opt_problem *op);
/* Resolves base settings + design x (NULL: none) + Zhat = zhat (if
 * with_zhat) into p (np values, p[0] = 1).  Returns CONT_OK or the
 * model's status with its message in msg. */
int opt_resolve_p (opt_problem *op, const double x[], int with_zhat,
                   double zhat, double p[], char *msg, size_t msglen);

/* ---- archive of evaluated designs (opt_archive.c) --------------------- */

/* Squared distance of two normalised designs. */
double opt_dist2 (const opt_problem *op, const double a[], const double b[]);
/* Nearest entry of level l to t satisfying 'what' (0 any with a start
 * solution, 1 peak_ok, 2 has_pt[ipf]); NULL if none. */
arc_entry *opt_arc_nearest (opt_problem *op, size_t l, const double t[],
                            int what, size_t ipf);
/* Appends an entry for t to level l (may move the entries); NULL when
 * out of memory. */
arc_entry *opt_arc_new (opt_problem *op, size_t l, const double t[]);
/* Frees the entries of a (not the array itself). */
void opt_archive_clear (archive *a);

/* ---- direct peak search (opt_peak.c) --------------------------------- */

/* Maximises T_a(Omega) on the branch of p near the peak of src (Brent's
 * method, each value a Newton solve at fixed Omega).  Returns CONT_OK
 * with the peak value, its Omega and the solution there (xp, n values),
 * or a failure (the caller falls back to a trace). */
int opt_direct_peak (opt_problem *op, iso_frf *f, const double p[],
                     const arc_entry *src, double *peak, double *peak_w,
                     double xp[]);

/* ---- evaluation of one design (opt_eval.c) ---------------------------- */

/* Evaluates objective and constraints at design x (t: normalised) with
 * FRF object f; force_trace: no direct peak search.  Returns CONT_OK or
 * the first failure (reason in ctx->msg); *fobj and c[] receive the
 * values (NaN where undefined). */
int opt_design_eval (opt_problem *op, const double x[], const double t[],
                     int force_trace, iso_frf *f, double *fobj, double c[],
                     opt_evalctx *ctx);

/* ---- history (opt_history.c) ------------------------------------------ */

/* Appends an evaluation to the history.  CONT_OK or CONT_ENOMEM. */
int opt_hist_add (opt_problem *op, const double x[], double fobj,
                  double fval, const double c[], int status,
                  const char *mode, const char *msg, double dt);

#endif /* OPT_INTERNAL_H */
