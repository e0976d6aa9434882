/* isolators/analysis/iso_branch.h -- branches of period-N orbits and
 * branch switching at period doublings.
 *
 * Part of isocont.  A period-N orbit of a model forced at Omega repeats
 * after N excitation periods.  It is a harmonic-balance solution on the
 * base frequency omega_b = Omega / N (doc/methods.md, "Period-N orbits
 * and branch switching"):
 *
 *     q(tau) = c0 + sum_{j=1..N H} (a_j cos j theta_b + b_j sin j theta_b),
 *     theta_b = omega_b tau = theta / N,
 *
 * of the same equations of motion, whose forcing then lives on the
 * harmonics j = N k of the base (the excitation's harmonic k), and whose
 * force is evaluated at the phase theta = N theta_b.  A T-periodic orbit is
 * the special solution with only the harmonics j = N k; a period doubling
 * of it (a Floquet multiplier through -1) is where the block of the
 * period-2 Jacobian on the other harmonics (j odd) becomes singular; its
 * null vector is the critical Floquet vector, and the period-2 branch
 * leaves along it.  The stability of a point of a period-N branch is its
 * Floquet stability over N T.
 *
 * Every model applies whose equations are given in the time domain
 * (smooth and hysteretic forces, system files without a loss matrix);
 * models with frequency-domain terms (describing functions, the rubber's
 * fractional law, loss matrices) are refused with CONT_ENOTSUP: a term
 * written per excitation harmonic has no meaning on the harmonics of
 * Omega / N.
 */
#ifndef ISO_BRANCH_H
#define ISO_BRANCH_H

#include <stddef.h>
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Kinds of branch (iso_branch.kind). */
enum
{
  ISO_BRANCH_PERIOD2 = 0, /* period 2, from a period doubling             */
  ISO_BRANCH_PERIODN = 1, /* period N >= 2, e.g. a 1/N subharmonic        */
  ISO_BRANCH_BP = 2       /* the other branch through a branch point      */
};

/* A traced branch.  Arrays owned, npoints entries (X: npoints * ncoef
 * coefficients on the base-frequency plan).  Free with iso_branch_free. */
typedef struct
{
  int kind;            /* ISO_BRANCH_*                                    */
  size_t N;            /* period in excitation periods (base Omega / N)   */
  int from_type;       /* cont_event it started from (CONT_EV_NONE: an
                          orbit given by the caller, e.g. an attractor)  */
  double from_omega, from_A1; /* where it started                         */
  size_t npoints;
  size_t ncoef;
  double *omega;       /* excitation frequency Omega                      */
  double *A1;          /* component at Omega, normalised as frf's A1     */
  double *A_sub;       /* the Omega / N component, same normalisation     */
  double *mean;        /* harmonic 0 of the primary response             */
  int *stable;         /* 1 / 0 / -1 (not computed), over N T             */
  int *event;          /* cont_event of the point                         */
  double *X;           /* coefficients on the base plan                   */
  size_t nfolds;       /* folds: indices of points with event FOLD        */
  size_t *folds;
  int status;          /* CONT_OK, or why a part stopped early            */
  char message[256];   /* "" or the reason                                */
} iso_branch;

/* Frees b and its arrays; NULL-safe. */
void iso_branch_free (iso_branch *b);

/* The machinery for period-N branches of one built model. */
typedef struct iso_subharm iso_subharm;

/* Allocates it for the built model m (borrowed, must outlive it), period
 * N >= 1 (N = 1: the T-periodic orbits on all harmonics, for branch
 * points) and the options par of the primary trace (copied; NULL =
 * defaults): the base plan has N par->nh harmonics (all of them, with
 * the mean) and at least N times the samples, the Omega range of par is
 * kept.  Returns NULL on error with *status (may be NULL): CONT_EINVAL,
 * CONT_ENOTSUP (frequency-domain terms, see above), CONT_ENOMEM or the
 * error of iso_frf_alloc. */
iso_subharm *iso_subharm_alloc (const iso_model *m, size_t N,
                                const iso_frf_params *par, int *status);
void iso_subharm_free (iso_subharm *sh); /* NULL-safe */

/* The period-N model (a built iso_model whose Omega p[0] is the base
 * frequency Omega / N) and its trace machinery; views valid for sh's
 * lifetime.  iso_model_integrate on it integrates the equations of motion
 * with a Poincare section every N T. */
const iso_model *iso_subharm_model (const iso_subharm *sh);
iso_frf *iso_subharm_frf (iso_subharm *sh);
const hb_plan *iso_subharm_plan (const iso_subharm *sh);
size_t iso_subharm_n (const iso_subharm *sh); /* unknowns of the base plan */

/* Embeds a T-periodic solution X1 on plan hp1 (its harmonic k becomes
 * harmonic N k of the base plan) into Xs (iso_subharm_n values). */
int iso_subharm_embed (const iso_subharm *sh, const hb_plan *hp1,
                       const double X1[], double Xs[]);

/* A1 (component at Omega), A_sub (the Omega / N component) and the mean
 * of the primary response of the base-plan solution Xs at Omega, all
 * normalised as frf's A1.  Any of the outputs may be NULL. */
int iso_subharm_output (iso_subharm *sh, const double Xs[], double Omega,
                        double *A1, double *A_sub, double *mean);

/* The period-N branch through the base-plan orbit Xs0 at Omega0 (solved
 * there by Newton first), continued in Omega both ways until it leaves
 * the range, merges back into a T-periodic orbit (its Omega / N part
 * vanishes) or the point budget is spent.  from_type / from_A1 label the
 * start.  *res receives the branch (NULL only on bad arguments or no
 * memory).  Returns CONT_OK or the first failure (also in (*res)->status). */
int iso_subharm_trace (iso_subharm *sh, const double Xs0[], double Omega0,
                       int from_type, double from_A1, iso_branch **res);

/* Branch switching at a period doubling (N = 2) of the primary trace r
 * (with its coefficients, r->X, on plan hp1): the point r->bif[ibif] is
 * embedded, the critical Floquet vector v is the null vector of the
 * Jacobian block on the odd base harmonics, the first point of the
 * period-2 branch solves
 *     R(Xs, Omega / 2) = 0,   v . (Xs - Xs_PD) = eps
 * by Newton in (Xs, Omega) (the T-periodic branch has v . (Xs - Xs_PD) = 0),
 * and iso_subharm_trace continues it.  Returns as iso_subharm_trace;
 * CONT_EINVAL if sh has N != 2 or the mark is not a PD, CONT_ENOCONV when
 * no first point is found. */
int iso_branch_from_pd (iso_subharm *sh, const iso_frf_result *r,
                        const hb_plan *hp1, size_t ibif, iso_branch **res);

/* The direction test of iso_branch_from_bp: |J_SS v| / max |J_SS| of the
 * critical block at the branch point must be below this. */
#define ISO_BRANCH_BP_TOL 1e-3

/* Branch switching at a branch point r->bif[ibif] (any event type: a BP,
 * or a stability change of an odd-harmonic branch that is a
 * symmetry-breaking pitchfork) with sh of N = 1.  The bifurcating
 * direction v (n + 1 values in (X, Omega)): on a primary branch of the
 * odd set (hp1 HB_ODD) the null vector of the Jacobian block on the even
 * harmonics and the mean (the symmetry-breaking direction); else the
 * null vector of [[R_X, R_Omega], [t^T]] (t the primary's tangent), the
 * second null vector of the augmented Jacobian.  The first point of the
 * other branch solves R = 0, v . (z - z_BP) = eps; it is traced both
 * ways until its projection on v changes sign (it crosses back through
 * the branch point) or it leaves the range.  Kind ISO_BRANCH_BP (A_sub =
 * A1).  Returns as iso_subharm_trace; CONT_ENOTSUP when the block is not
 * singular there (not a branch point), CONT_ENOCONV when no first point
 * is found. */
int iso_branch_from_bp (iso_subharm *sh, const iso_frf_result *r,
                        const hb_plan *hp1, size_t ibif, iso_branch **res);

#ifdef __cplusplus
}
#endif

#endif /* ISO_BRANCH_H */
