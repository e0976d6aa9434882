/* isolators/analysis/iso_branch_internal.h -- shared by iso_branch*.c (not
 * installed): the period-N machinery of iso_branch.h. */
#ifndef ISO_BRANCH_INTERNAL_H
#define ISO_BRANCH_INTERNAL_H

#include "iso_branch.h"

/* Growable scratch owned by iso_subharm (callbacks of the period-N
 * model borrow it; one thread at a time). */
typedef struct
{
  double *v;
  size_t cap;
} sh_buf;

struct iso_subharm
{
  const iso_model *m;      /* the model (borrowed)                       */
  size_t N;                /* period in excitation periods               */
  size_t np;               /* parameters of m                            */
  size_t off;              /* offset of m's data in the period-N data    */
  iso_model_type T;        /* the period-N type (type_data = this)       */
  char name[80];
  iso_model *ms;           /* the period-N model                         */
  iso_frf_params par;      /* its trace options                          */
  iso_frf *f;
  const hb_plan *hp;       /* base plan                                  */
  size_t n;
  sh_buf th, fx, xo;       /* scratch of the callbacks                   */
  double *pv;              /* np values: p of the callbacks              */
  double *xa, *xb;         /* n values: scratch of outputs and starts    */
  double *ps;              /* np values: p of iso_subharm_* calls        */
  const unsigned char *mask; /* n values or NULL: the coefficients that
                                make up the "content" of the other
                                branch (NULL: harmonics not multiples of
                                N)                                        */
};

/* Builds sh->T (the period-N type of sh->m) and sh->ms.  Returns
 * CONT_OK or an error. */
int iso_subharm_build_model (iso_subharm *sh);

/* The base-plan T-periodic part of Xs (harmonics N k only) into X1,
 * re-indexed as harmonic k, on the same base plan. */
void iso_subharm_periodic_part (const iso_subharm *sh, const double Xs[],
                                double X1[]);

/* Dense LU with partial pivoting of the n x n row-major A (overwritten
 * by its factors, piv[n] the row swaps).  A pivot below tiny times the
 * largest entry is replaced by that value (inverse iteration on a
 * singular matrix).  Returns CONT_OK or CONT_ESING (A is zero). */
int iso_branch_lu (size_t n, double A[], size_t piv[]);
/* Solves with the factors of iso_branch_lu: b overwritten by x. */
void iso_branch_lusolve (size_t n, const double A[], const size_t piv[],
                         double b[]);
/* The part of Xs on the base harmonics j that are not multiples of N
 * (the period-N content; on sh->mask when set): its 2-norm, and if ref != NULL the cosine of
 * the angle with that part of ref (0 when either is zero). */
double iso_subharm_content (const iso_subharm *sh, const double Xs[],
                            const double ref[], double *cosang);

/* Null vector v (n values, zero outside S[0..m-1]) of the block J_SS of
 * the n x n row-major J, by inverse iteration; *resid receives
 * |J_SS v|_2 / max |J_SS| (small at a singular block).  CONT_OK or an
 * error. */
int iso_branch_null (size_t n, const double J[], const size_t S[], size_t m,
                     double v[], double *resid);

/* Newton in (X, omega_b) on the bordered system
 *   R(X, omega_b) = 0,   v . (z - z0) - eps = 0,   z = (X, omega_b),
 * v and z0 of n + 1 values, from X (n values) and *w (both updated), with
 * sh's period-N model.  CONT_OK or CONT_ENOCONV (or a model error). */
int iso_branch_bordered (iso_subharm *sh, const double v[], const double z0[],
                         double eps, double X[], double *w);

/* The first point of the branch leaving z0 = (X0, omega_b) along the unit
 * direction v (n + 1 values): iso_branch_bordered from z0 + eps v with
 * eps a few shares (5, 2, 10, 1, 20 %) of |X0|.  X (n values) and *w
 * receive it.  CONT_OK or CONT_ENOCONV. */
int iso_branch_start (iso_subharm *sh, const double v[], const double z0[],
                      double X[], double *w);

/* iso_subharm_trace with, when dir != NULL, a part ending where the
 * projection dir . (z - z0) (n + 1 values, z = (X, omega_b)) changes sign
 * or falls below a small share of its largest value (the other branch
 * through a branch point crossing back), instead of the period-N
 * content test. */
int iso_subharm_trace_dir (iso_subharm *sh, const double Xs0[], double Omega0,
                           int from_type, double from_A1, const double dir[],
                           const double z0[], iso_branch **res);

#endif /* ISO_BRANCH_INTERNAL_H */
