/* isolators/analysis/iso_frf_checks.h -- run-time checks of a trace
 * (private to isolators/analysis; never installed).
 *
 * Part of isocont.  doc/methods.md, "Run-time checks": every recorded
 * point of an FRF trace is checked against invariants its numbers must
 * obey (Liouville's formula for the product of the multipliers, their
 * structure, the event label against the critical multiplier, the
 * residual at twice the AFT samples) and, at events, against the other
 * stability method.  The failures go into iso_frf_result.checks and its
 * counters.
 */
#ifndef ISO_FRF_CHECKS_H
#define ISO_FRF_CHECKS_H

#include <stddef.h>
#include "flq.h"
#include "iso_frf.h"

typedef struct
{
  int on;                /* 0: no checks (iso_frf_params.checks = 0)       */
  hb_model *hm;          /* the trace's model (borrowed)                  */
  hb_model *hm2;         /* the same at twice the samples (owned), NULL
                            when the residual does not depend on them     */
  flq_workspace *w;      /* the trace's Floquet workspace (borrowed)      */
  size_t n, ndof, nmu;
  int stab_other;        /* ISO_FRF_STAB_* evaluated at events too, or
                            ISO_FRF_STAB_NONE                             */
  unsigned hill_method;
  double stab_tol, mono_eps;
  double *R, *X0;        /* n scratch: a residual, zeros                  */
  double *mu_re, *mu_im; /* nmu: the multipliers of the point             */
} iso_frf_checker;

/* Sets up c for the model hm (nh, nt, flags of its plan) of system sys
 * with workspace w (NULL: no stability), the other method stab_other and
 * the options P.  Returns CONT_OK or CONT_ENOMEM (c then cleared). */
int iso_frf_checker_init (iso_frf_checker *c, const hb_system *sys,
                          hb_model *hm, flq_workspace *w, int stab_other,
                          const iso_frf_params *P);
void iso_frf_checker_clear (iso_frf_checker *c); /* frees what init made */

/* Checks point k of r (event ev) at (x, p) with its multipliers mu (nmu
 * values, NULL when the stability was not computed there) and records
 * the result in r (r->checks must hold k + 1 entries). */
void iso_frf_checks_point (iso_frf_checker *c, iso_frf_result *r, size_t k,
                           int ev, const double x[], const double p[],
                           const double mu_re[], const double mu_im[]);

/* Records a failure of the check 'bit' at point k with defect d (NaN: not
 * measured), or a pass if ok. */
void iso_frf_checks_record (iso_frf_result *r, size_t k, int bit, int ok,
                            double d);

/* Adds the counters of part s to r (a merged covering trace). */
void iso_frf_checks_add (iso_frf_result *r, const iso_frf_result *s);

#endif /* ISO_FRF_CHECKS_H */
