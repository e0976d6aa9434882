/* cli/branches.h -- the extra branches of "isocont frf" (private to cli/):
 * --switch pd|bp|all (branch switching at the detected bifurcations),
 * with the JSON "branches" list and the plot's branch curves
 * (doc/methods.md, "Period-N orbits and branch switching"). */
#ifndef ISOCONT_CLI_BRANCHES_H
#define ISOCONT_CLI_BRANCHES_H

#include <stddef.h>
#include <stdio.h>
#include "args.h"
#include "iso_branch.h"

/* What --switch asks for (a mask). */
enum
{
  CLI_SWITCH_PD = 1,
  CLI_SWITCH_BP = 2
};

/* --switch pd|bp|all */
extern const cli_choice cli_choice_switch[];

/* A Neimark-Sacker point of the primary trace: the critical multiplier
 * pair mu = |mu| e^{+-i theta}; the torus born there carries Omega and
 * the second frequency omega_2 = theta Omega / (2 pi) (theta in (0, pi]),
 * i.e. the Floquet frequency theta / T.  Continuing the torus is out of
 * scope. */
typedef struct
{
  double omega, A1, mu_re, mu_im, omega2;
} cli_ns_point;

/* The branches found, each owned. */
typedef struct cli_branches
{
  size_t n;
  iso_branch **b;
  size_t nns;           /* NS points of the primary trace                */
  cli_ns_point *ns;
  size_t nskipped;      /* events not switched at (reason in note)      */
  char note[256];       /* the first reason, or ""                       */
} cli_branches;

/* Traces the branches that 'what' asks for from the events of the
 * primary trace r (with its coefficients) of model m on plan hp with
 * options par.  Appends them to B.  Returns CONT_OK or the first failure
 * (the branches traced before it are kept; the reason in B->note). */
int cli_branches_switch (const iso_model *m, const iso_frf_params *par,
                         const iso_frf_result *r, const hb_plan *hp,
                         unsigned what, cli_branches *B);

void cli_branches_free (cli_branches *B);

/* The NS points of r (the primary trace of f): their critical
 * multipliers by Hill's method at the located point, into B->ns.
 * Returns CONT_OK or an error. */
int cli_branches_ns (const iso_model *m, iso_frf *f, const iso_frf_result *r,
                     cli_branches *B);

/* frf --subharmonic N (N >= 2) and --all-branches (N = 0): an attractor
 * scan (iso_attractors.h) at a few Omegas of the range of par, and a
 * branch continued from every periodic attractor (of period N, or any)
 * that lies on neither the primary trace r nor a branch of B.  Appends to
 * B; returns CONT_OK or the first failure. */
int cli_branches_attractors (const iso_model *m, const iso_frf_params *par,
                             const iso_frf_result *r, size_t N,
                             cli_branches *B);

/* The summary lines of the branches (one per branch, its folds). */
void cli_branches_summary (FILE *o, const cli_branches *B);

/* "period-2", "period-N" or "bp". */
const char *cli_branch_kind (const iso_branch *b);

#endif /* ISOCONT_CLI_BRANCHES_H */
