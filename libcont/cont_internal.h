/* libcont/cont_internal.h -- private structures of libcont (never installed). */
#ifndef CONT_INTERNAL_H
#define CONT_INTERNAL_H

#include <stddef.h>

#include "cont.h"
#include "hb.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct hb_plan
{
  size_t ndof, nh, nt;
  unsigned flags;
  int has0;      /* harmonic 0 in the set                       */
  size_t nharm;  /* harmonics in the set                        */
  size_t *harm;  /* their k                                     */
  size_t nb;     /* blocks of ndof values                       */
  size_t n;      /* ndof * nb                                   */
  size_t *kb;    /* harmonic of block b                         */
  int *kind;     /* HB_MEAN / HB_COS / HB_SIN of block b        */
  double *E;     /* nt x nb synthesis                           */
  double *dE;    /* nt x nb d/dtheta synthesis                  */
  double *P;     /* nb x nt projection                          */
  double *theta; /* nt phases                                   */
};

/* Scratch for one plan's AFT evaluations. */
typedef struct
{
  const hb_plan *hp;
  double *q, *dq, *qd; /* nt*ndof: q, dq/dtheta, dq/dtau          */
  double *f;           /* nt*ndof                                 */
  double *dfq, *dfv;   /* derivatives, LOCAL nt*nd*nd or DENSE (nt nd)^2 */
  double *G;           /* dense chain-rule temp, (nt nd) x (nb nd) */
  double *F;           /* n: projected force                      */
  double *Ffd;         /* n: frequency-domain term                */
  double *Jfd;         /* n*n: its Jacobian                       */
  double *Fex;         /* n                                       */
  double *r0, *r1;     /* n: FD temps                             */
  double *Xt;          /* n: FD temp                              */
  double *tsave;       /* 2 nt ndof: saved samples (FD Galerkin)  */
} hb_scratch;

struct hb_model
{
  hb_system sys;
  hb_plan *hp;      /* own plan                                    */
  hb_plan *hpf;     /* full plan (== hp for HB_ALL)                */
  hb_scratch s, sf; /* scratch for hp and hpf (sf.hp == hp if ALL)  */
  double *M, *C, *K;/* ndof^2                                       */
  double *pt;       /* np: parameter temp                           */
  double *Xf;       /* nf: X embedded in the full set               */
  double *HJ, *HD1, *HD2; /* nf^2 Hill matrices                     */
};

/* Events located between two regular points of cont_step at most (the
 * rest of the step is then delivered without further event search). */
#define CONT_MAX_EVENTS_STEP 4

/* Largest distance of a point inside a step with events from the chord,
 * relative to the chord length (else the step jumped over a loop). */
#define CONT_CHORD_DEV 0.1

/* Error message helper (per-object buffer). */
#define CONT_ERRLEN 256

struct cont_stepper
{
  cont_model m;
  cont_params par;
  size_t n, N;        /* N = n + 1 extended unknowns              */
  /* current accepted point */
  double *y, *t, *p;  /* y = (x, lambda) (N), tangent (N), p (np) */
  double *J;          /* n*n dR/dx at current point              */
  /* previous accepted point */
  double *yprev, *tprev;
  double gprev[4], gcur[4]; /* test functions: fold, BP, stab, user */
  int have_prev;
  /* pending point (accepted regular point after an event)  */
  double *ypend, *tpend, *Jpend, *mupend_re, *mupend_im;
  double gpend[4];
  int have_pend, nunst_pend;
  /* work */
  double *yw, *ypr, *tsph, *yanchor, *evsave, *evbest, *r, *A, *rhs, *tw, *fdw, *dp, *Jw, *ytry, *ttry;
  int *ipiv;
  double ds, s_arc;
  size_t npoints, nfailed, nfev, njev, nconsec_fail, ncorners;
  size_t nfev_run0;   /* nfev at cont_stepper_init (max_evals)     */
  size_t nfev_step;   /* nfev at the start of the step (max_step_evals) */
  size_t nev_step;    /* events delivered since the last regular point */
  int loc_nu0;        /* locating a stability change: count and sign */
  double loc_sg0;     /* of the test function at the start point,     */
  int loc_bisect;     /* and 1 to bisect on the count alone           */
  cont_event event;
  int nunstable, nunst_prev;
  double *mu_re, *mu_im, *mu_re_prev, *mu_im_prev;
  int status;
  int done;
  char errmsg[CONT_ERRLEN];
};

#if defined(__GNUC__)
__attribute__ ((format (printf, 3, 4)))
#endif
int cont_set_error (char *buf, int status, const char *fmt, ...);

double cont_norm_inf (size_t n, const double v[]);

/* Internal: residual and Jacobian calls with counting and NaN checks. */
int cont_call_residual (const cont_model *m, const double x[], const double p[],
                        double r[]);

#endif /* CONT_INTERNAL_H */
