/* libcont/flq_internal.h -- private layout of flq_workspace (never installed).
 *
 * Part of isocont.  Everything flq_hill, flq_monodromy and
 * flq_cont_stability need is allocated once by flq_workspace_alloc; the
 * analyses themselves never allocate.
 */
#ifndef FLQ_INTERNAL_H
#define FLQ_INTERNAL_H

#include <stddef.h>
#include <lapacke.h>
#include <gsl/gsl_odeiv2.h>
#include "flq.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Two exponents are "the same Floquet exponent" (equal multipliers) when
 * their real parts and their imaginary parts modulo omega agree to
 * FLQ_SAME_TOL * (1 + |lambda| + omega).  Used to drop the second copy
 * lambda +- i omega of an exponent on the edge |Im lambda| = omega / 2
 * (negative real multipliers) and to compare criteria (a) and (b). */
#define FLQ_SAME_TOL 1e-6

/* Rows r, c of the Hill matrices are coupled when |X[r,c]| or |X[c,r]|
 * exceeds FLQ_DECOUPLE_TOL max|X| for X = J, D1 or D2.  Uncoupled sets
 * (even and odd harmonics of a symmetric orbit, the harmonics of a linear
 * system, independent DOFs) are solved as separate, smaller eigenproblems
 * whose union is the spectrum of the whole. */
#define FLQ_DECOUPLE_TOL 1e-13

/* A multiplier is taken as real in flq_classify when
 * |Im mu| <= FLQ_REAL_TOL * (1 + |mu|). */
#define FLQ_REAL_TOL 1e-6

/* Largest full harmonic set nf = ndof (2 nh + 1) a workspace accepts (the
 * companion matrix is then 2 nf x 2 nf, 512 MiB). */
#define FLQ_MAX_NF 4096

/* Bound on the steps of one monodromy integration (never loop forever). */
#define FLQ_MONO_MAXSTEPS 1000000

/* flq_variational: the RK4 step h is chosen so that h rho <= FLQ_VAR_HRHO,
 * rho a bound on |lambda(A(tau))| (flq_variational.c). */
#define FLQ_VAR_HRHO 0.8
/* flq_variational drops the orbit's trailing harmonics below this
 * fraction of its largest coefficient. */
#define FLQ_VAR_NEGLIGIBLE 1e-15
/* flq_variational resolves the time variation of A(tau) up to twice the
 * highest harmonic of the orbit above this fraction of its largest
 * coefficient. */
#define FLQ_VAR_BAND 1e-8
/* Up to this many DOFs flq_variational multiplies by loops, not dgemm. */
#define FLQ_VAR_SMALL 6
/* flq_variational interpolates the tangent from the AFT's samples when
 * the workspace's interpolation buffers (3 cap (2 ndof^2) doubles, cap the
 * sample count they hold) stay below this many doubles. */
#define FLQ_VAR_INTERP_MAX ((size_t) 1 << 22)
/* ... and the system has at least this many DOFs (below, the force's
 * own evaluation at the nodes is cheaper). */
#define FLQ_VAR_INTERP_MIN 2
/* The tangent is taken as half-period periodic, A(tau + T/2) = A(tau),
 * when its samples half a period apart agree to this fraction of its
 * largest entry. */
#define FLQ_VAR_SYM_TOL 1e-12

struct flq_workspace
{
  size_t ndof, nh;
  size_t nf;   /* ndof (2 nh + 1): size of the full harmonic set         */
  size_t nc;   /* 2 nf: size of the companion matrix                     */
  size_t nexp; /* 2 ndof                                                  */

  /* Hill: companion matrix and its eigen-decomposition (column-major). */
  double *A;      /* nc * nc                                              */
  double *B;      /* nf * 2 nf: D2^-1 [J D1], column-major                */
  double *lu;     /* nf * nf: LU of D2 (or of its diagonal blocks)        */
  lapack_int *ipiv;
  double *wr, *wi; /* nc eigenvalues                                      */
  double *vr;      /* nc * nc right eigenvectors (criterion (b))          */
  double *work;
  lapack_int lwork;
  size_t *order;   /* nc candidate indices                                */
  double *key;     /* nc selection keys                                   */
  size_t *sel;     /* nexp selected indices                               */
  int *paired;     /* nexp: selected exponent already absorbed a copy     */
  size_t *icos, *isin, *imean; /* layout of the full set                 */
  size_t *parent;  /* nf: union-find over coupled rows                    */
  size_t *rows;    /* nf: rows grouped by decoupled component             */
  size_t *cstart;  /* nf + 1: start of each component in rows             */
  double *cent;    /* nc: eigenvector centroids (criterion (b))           */
  double *sre, *sim; /* nf: an eigenvector scattered to the full set      */

  /* Results (views handed out through flq_result). */
  double *re_a, *im_a, *re_b, *im_b, *mu_re, *mu_im; /* nexp each        */

  /* Monodromy. */
  double *Mm, *Cm, *Km, *Minv, *lum; /* ndof * ndof                       */
  lapack_int *ipivm;
  double *Kt, *Ct;          /* ndof * ndof: tangent stiffness, damping    */
  double *MK, *MC;          /* Minv Kt, Minv Ct                           */
  double *q, *dq, *qd, *f;  /* ndof                                       */
  double *dfdq, *dfdqd;     /* ndof * ndof                                */
  double *y;                /* 4 ndof^2 state: Y = [Phi; Phi'], row-major */
  double *mono;             /* (2 ndof)^2 monodromy matrix, column-major  */
  double *wr2, *wi2;        /* 2 ndof                                     */
  size_t nhk;               /* harmonics k >= 1 of the orbit's plan       */
  size_t *hk, *hcos, *hsin; /* nh: k and offsets of its cos/sin blocks    */
  size_t hmean;             /* offset of the mean, (size_t) -1 if none    */
  double *work2;
  lapack_int lwork2;
  gsl_odeiv2_step *step;
  gsl_odeiv2_control *ctrl;
  gsl_odeiv2_evolve *evolve;

  /* Variational RK4 (flq_variational). */
  double *rk;               /* 5 (2 ndof)^2: k1..k4 and the stage state   */
  double *vg0;              /* ndof * 2 ndof: [M^-1 Kt | M^-1 Ct] at the
                               step's start                              */
  double *vg;               /* ndof * 2 ndof scratch                      */
  size_t nbmax;             /* nodes of one force call (a chunk)          */
  size_t bbase, bcount;     /* the chunk's first node and node count      */
  double *bth, *bq, *bqd, *bf; /* nbmax, nbmax ndof (x3): phases, q, q', f */
  double *bkq, *bkqd;       /* nbmax ndof^2: df/dq, df/dq' at the chunk   */
  double *bg;               /* nbmax ndof * 2 ndof: the chunk's G rows    */
  int mdiag;                /* M diagonal                                 */

  /* Variational: the tangent interpolated from the AFT's samples. */
  size_t vcap;              /* samples the buffers hold (0: no interpolation) */
  size_t vnt;               /* samples in use (the plan's nt), 0: direct  */
  size_t nvar;              /* entries of G that vary over the period     */
  size_t *vidx;             /* 2 ndof^2: their indices in G               */
  double *vs;               /* vcap (2 ndof^2): G at the samples          */
  double *vsv;              /* vcap nvar: the varying entries' samples    */
  double *vcoef;            /* vcap nvar: their Fourier coefficients      */
  double *vbas;             /* nbmax vcap: basis at a chunk's nodes       */
  double *vfit;             /* vcap^2: the fit's basis for vfit_nt samples */
  size_t vfit_nt;           /* 0: vfit not computed yet                   */
  size_t vncol;             /* basis columns in use (2 k + 1, or vnt)     */
  double *vval;             /* nbmax (2 ndof^2): interpolated entries     */
  double *vmean;            /* 2 ndof^2: G's mean (exact where constant)  */

  /* Per-call context of the variational right-hand side. */
  const hb_system *sys;
  const hb_plan *hp;
  const double *X, *p;
  double omega;
  int cb_status;
};

/* Shared helpers (flq_monodromy.c): the layout of the orbit's harmonics
 * in X; q(theta), dq/dtheta into w->q, w->dq; M, C, K and M^-1 into w
 * (CONT_OK, CONT_EMODEL, CONT_ENAN, CONT_ESING); the multipliers and
 * exponents of the monodromy matrix w->y (row-major) over the period T
 * into *res. */
void flq_orbit_layout (flq_workspace *w, const hb_plan *hp);
void flq_orbit_eval (flq_workspace *w, double theta);
void flq_orbit_eval_cs (flq_workspace *w, double cos_theta,
                        double sin_theta); /* the same from cos, sin */
int flq_linear_part (flq_workspace *w, const hb_system *sys,
                     const double p[]);
int flq_monodromy_finish (flq_workspace *w, double T, double tol,
                          flq_result *res);
/* The same for w->y = Y(T / 2) of a half-period periodic A(tau): the
 * multipliers are the squares of its eigenvalues (Y(T) = Y(T / 2)^2). */
int flq_monodromy_finish_half (flq_workspace *w, double T, double tol,
                               flq_result *res);

/* Shared helpers (flq_hill.c). */
void flq_sort_by_re (size_t m, double re[], double im[]);
int flq_same_exponent (double re1, double im1, double re2, double im2,
                       double omega);
void flq_multipliers (size_t m, const double re[], const double im[],
                      double T, double mu_re[], double mu_im[]);
/* The result of an analysis with the exponents re, im (nexp, sorted by
 * real part) and the set of criterion (b) re_b, im_b (NULL if not
 * computed): the multipliers over the period T into w->mu_re, w->mu_im,
 * the count of exponents with real part > tol and the largest real part.
 * res->disagree is left to the caller. */
void flq_fill_result (flq_workspace *w, size_t nexp, const double re[],
                      const double im[], const double re_b[],
                      const double im_b[], double T, double tol,
                      flq_result *res);

#endif /* FLQ_INTERNAL_H */
