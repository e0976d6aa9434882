/* isolators/analysis/iso_attractors.h -- every attractor at one frequency.
 *
 * Part of isocont.  doc/methods.md, "Attractor scan": from N seeded random
 * initial states (q_i uniform in [-box_q, box_q], q'_i in [-box_v,
 * box_v]) the equations of motion are integrated (td_integrate) over
 * whole excitation periods T; the state at theta = 0 (a Poincare section)
 * is tested for a period p <= max_period: |y_{k+p} - y_k| <= tol (1 +
 * |y_k|) over 3 max_period successive sections.  A start that repeats
 * after p periods has settled on a period-p orbit; one that does not
 * within max_transient periods is quasi-periodic when its distance to
 * every period stopped decreasing, else not settled.  The period-p orbits
 * are described by harmonic balance on Omega / p (iso_branch.h): the
 * steady state's harmonics, then Newton, then Hill's stability over p T;
 * starts whose orbits agree in period, A1, A_sub and mean (relative
 * 1e-4) are one attractor, with the share of the starts as its basin.
 * Models integrated by td_integrate only: no frequency-domain terms and
 * no hysteresis (CONT_ENOTSUP otherwise).
 */
#ifndef ISO_ATTRACTORS_H
#define ISO_ATTRACTORS_H

#include <stddef.h>
#include "iso.h"
#include "iso_frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Options; defaults from iso_attractor_opts_default. */
typedef struct
{
  size_t starts;        /* random initial states (default 40)             */
  unsigned long seed;   /* of the generator (default 1)                   */
  double box_q, box_v;  /* bounds of the initial displacement and velocity
                           (default 1 and 0: box_q Omega)                 */
  size_t max_period;    /* longest period recognised, in T (default 8)    */
  size_t transient;     /* periods before the first test (default 200)    */
  size_t max_transient; /* periods at most (default 3200)                 */
  double tol;           /* repetition tolerance of the sections (1e-6)    */
  iso_frf_params par;   /* harmonics nh (per base period: N nh on Omega /
                           N), stability options and the Omega range the
                           period-N machinery is built for               */
} iso_attractor_opts;

iso_attractor_opts iso_attractor_opts_default (void);

/* What a start settled on (iso_attractor.period when not periodic). */
enum
{
  ISO_ATTR_QUASI = 0,       /* quasi-periodic (no period, not converging) */
  ISO_ATTR_NOT_SETTLED = -1 /* still converging, or the integration failed */
};

/* One attractor at one Omega. */
typedef struct
{
  double omega;
  int period;        /* in excitation periods (>= 1) or ISO_ATTR_*        */
  size_t count;      /* starts that reached it                            */
  double basin;      /* count / starts                                    */
  double A1, A_sub, mean; /* normalised as frf's A1; A_sub the Omega /
                           period component (A1 for period 1); NaN when
                           not periodic                                   */
  int stable;        /* Hill over period T of the refined orbit: 1 / 0, -1
                        when not computed (Newton failed)                */
  int refined;       /* 1: X solves the harmonic balance (Newton)         */
  size_t ncoef;      /* coefficients of X (base plan of Omega / period)   */
  double *X;         /* the orbit on the base plan (owned), or NULL       */
} iso_attractor;

typedef struct
{
  size_t n;
  iso_attractor *a;  /* n entries, periodic first by period, then the
                        others; basins sum to 1                           */
  size_t starts;
} iso_attractor_set;

void iso_attractor_set_free (iso_attractor_set *s); /* NULL-safe */

/* The attractors of the built model m at Omega by o (NULL = defaults).
 * *res receives the set (NULL on error).  Returns CONT_OK, CONT_EINVAL,
 * CONT_ENOTSUP (a model td_integrate cannot integrate), CONT_ENOMEM. */
int iso_attractors_scan (const iso_model *m, double omega,
                         const iso_attractor_opts *o,
                         iso_attractor_set **res);

#ifdef __cplusplus
}
#endif

#endif /* ISO_ATTRACTORS_H */
