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

/* The branches found, each owned. */
typedef struct cli_branches
{
  size_t n;
  iso_branch **b;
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

/* The summary lines of the branches (one per branch, its folds). */
void cli_branches_summary (FILE *o, const cli_branches *B);

/* "period-2", "period-N" or "bp". */
const char *cli_branch_kind (const iso_branch *b);

#endif /* ISOCONT_CLI_BRANCHES_H */
