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

/* ---- the continuation stepper, by role (cont_stepper.c is the driver) ---- */

/* Test functions of the events, indices into the g arrays of the stepper:
 * fold: t_lambda;  BP: sign det A;  stability: the number of unstable
 * multipliers;  user: g(x, p, t).  Also their order of priority. */
enum
{
  CONT_G_FOLD = 0,
  CONT_G_BP = 1,
  CONT_G_STAB = 2,
  CONT_G_USER = 3
};

/* Returned by the phases of a step when the step is rejected and must be
 * tried again with the (already shrunk) ds; never leaves cont_step. */
#define CONT_STEP_RETRY 16

/* A step of cont_step: what its phases pass on to each other. */
typedef struct
{
  double ds_used;   /* size of the step tried last                     */
  size_t nit;       /* Newton iterations of the last correction        */
  int sg;           /* sign det A of the last correction               */
  int nunst;        /* unstable multipliers at the new point           */
  double g[4];      /* test functions at the new point                 */
  int corner_tried; /* the corner pass ran in this step                */
  int corner_step;  /* the new point was found by the corner pass      */
  int pend_path;    /* the new point is the one queued behind an event */
} cont_trial;

/* cont_stepper.c: <a, b> = sum_i a_i b_i + theta^2 a_n b_n (N values). */
double cont_wdot (const cont_stepper *s, const double a[], const double b[]);
/* p[ip] = lambda of the extended point y. */
void cont_sync_p (cont_stepper *s, const double y[]);
/* Makes (ynew, tnew, Jnew, multipliers, nunst, g) the current point with
 * label ev; the current one becomes the previous point. */
void cont_accept_point (cont_stepper *s, const double ynew[],
                        const double tnew[], const double Jnew[],
                        const double mre[], const double mim[], int nunst,
                        const double g[4], cont_event ev);

/* cont_predict.c: out = y0 + sigma t0 (N values; out may not alias). */
void cont_predict (size_t N, const double y0[], const double t0[],
                   double sigma, double out[]);
/* z = A^-1 e_N / |A^-1 e_N| (weighted norm) with A factored by
 * cont_factor_bordered.  Returns 0, 1 if the norm is 0 or not finite (z is
 * then unusable), CONT_ELAPACK. */
int cont_unit_tangent (cont_stepper *s, double z[]);

/* cont_correct.c: R at y into s->r (counted, within the evaluation
 * budgets).  Returns 0, > 0 recoverable, < 0 fatal (message set). */
int cont_eval_residual (cont_stepper *s, const double y[]);
/* R_x at y into s->Jw and R_lambda into s->dp.  Returns as above. */
int cont_eval_jacobian (cont_stepper *s, const double y[]);
/* Factors A = [[R_x, R_lambda], [(W tb)^T]] from s->Jw, s->dp; *detsign
 * (if not NULL) = sign det A.  Returns 0, CONT_ESING, CONT_ELAPACK. */
int cont_factor_bordered (cont_stepper *s, const double tb[], int *detsign);
/* b = A^-1 b with A factored by cont_factor_bordered.  Returns 0 or
 * CONT_ELAPACK. */
int cont_solve_factored (cont_stepper *s, double b[]);
/* Newton corrector of y (in/out) on the hyperplane <tb, y - yp> = 0; on
 * success the tangent (oriented along tb) into tnew, R_x into Jout (if not
 * NULL), sign det A into *detsign, the iterations into *nit.  Returns 0,
 * > 0 recoverable (1 no convergence or domain, 2 singular), < 0 fatal. */
int cont_correct (cont_stepper *s, double y[], const double yp[],
                  const double tb[], double tnew[], double Jout[],
                  int *detsign, size_t *nit);
/* The same on the sphere |y - yc| = rsph (tangent oriented along the
 * radius y - yc). */
int cont_correct_sphere (cont_stepper *s, double y[], const double yc[],
                         double rsph, double tnew[], double Jout[],
                         int *detsign, size_t *nit);
/* The same at fixed lambda = y[n] (hyperplane normal dir e_lambda / theta^2,
 * dir = +-1: the tangent has t_lambda of the sign of dir unless y is a
 * fold). */
int cont_correct_lambda (cont_stepper *s, double y[], int dir, double tnew[],
                         double Jout[], int *detsign, size_t *nit);

/* cont_stepsize.c: consistency of the step y_k -> ypend; *flip = 1 if
 * tpend points against the secant.  Returns 0, 1 (angle), 2 (lambda). */
int cont_step_check (cont_stepper *s, int *flip);
/* A rejected step of size tr->ds_used: counted and, unless the corner pass
 * replaces it (only when corrector != 0, i.e. the corrector rejected it),
 * ds shrunk for a retry.  Returns CONT_STEP_RETRY, 0 (a corner step is in
 * ypend), or < 0: CONT_ENOCONV with a message when no retry is left. */
int cont_reject_step (cont_stepper *s, cont_trial *tr, int corrector);
/* An accepted step: resets the rejection count, adapts ds to nit. */
void cont_step_accepted (cont_stepper *s, size_t nit);
/* A step beyond lambda_min/lambda_max ends exactly on the bound (and the
 * run with it).  Returns 0, CONT_STEP_RETRY, < 0. */
int cont_clip_to_bounds (cont_stepper *s, cont_trial *tr);

/* cont_corner.c: the corner fallback of a step shrunk below ds_corner.
 * Returns 0 (a corner step in ypend/tpend/Jpend, tr updated), 1 (none
 * found), < 0 fatal. */
int cont_corner_pass (cont_stepper *s, cont_trial *tr);

/* cont_testfn.c: stability at y with R_x Jy (multipliers into mre, mim,
 * the unstable count into *nunst, -1 if unknown).  Returns 0 or < 0. */
int cont_stability_at (cont_stepper *s, const double y[], const double Jy[],
                       double mre[], double mim[], int *nunst);
/* r-th largest |mu| - 1 (r >= 1): continuous test for stability changes. */
double cont_stab_test (const cont_stepper *s, const double mre[],
                       const double mim[], int r);
/* The user test function at (y, t) into *g (0 if none).  Returns 0, < 0. */
int cont_user_test (cont_stepper *s, const double y[], const double t[],
                    double *g);
/* All four test functions at (y, t) with R_x J and sign det A sg into g,
 * the multipliers into mre, mim, the unstable count into *nunst.  Returns
 * 0 or < 0. */
int cont_test_functions (cont_stepper *s, const double y[], const double t[],
                         const double J[], double mre[], double mim[], int sg,
                         int *nunst, double g[4]);
/* The event type of test function w between the current point and a point
 * with multipliers mre1, mim1. */
cont_event cont_event_type (const cont_stepper *s, int w, const double mre1[],
                            const double mim1[]);

/* cont_events.c: the events between the current point and the corrected
 * new point (ypend, tr): locates the first, delivers it and queues the new
 * point, else delivers the new point.  Returns CONT_POINT, CONT_EVENT,
 * CONT_STEP_RETRY (a step that jumped over a loop or hides two folds), or
 * < 0. */
int cont_event_pass (cont_stepper *s, cont_trial *tr);

#endif /* CONT_INTERNAL_H */
