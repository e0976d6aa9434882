/* cli/frf_branches.c -- "isocont frf --switch": the branches from the
 * detected bifurcations of the primary trace (cli/branches.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branches.h"

const cli_choice cli_choice_switch[] = {
  { "pd", CLI_SWITCH_PD },
  { "bp", CLI_SWITCH_BP },
  { "all", CLI_SWITCH_PD | CLI_SWITCH_BP },
  { NULL, 0 }
};

const char *
cli_branch_kind (const iso_branch *b)
{
  return b->kind == ISO_BRANCH_PERIOD2   ? "period-2"
         : b->kind == ISO_BRANCH_PERIODN ? "period-N"
                                         : "bp";
}

void
cli_branches_free (cli_branches *B)
{
  size_t i;
  if (B == NULL)
    return;
  for (i = 0; i < B->n; i++)
    iso_branch_free (B->b[i]);
  free (B->b);
  B->b = NULL;
  B->n = 0;
}

static int
push (cli_branches *B, iso_branch *b)
{
  iso_branch **v = realloc (B->b, (B->n + 1) * sizeof *v);
  if (v == NULL)
    {
      iso_branch_free (b);
      return CONT_ENOMEM;
    }
  B->b = v;
  B->b[B->n++] = b;
  return CONT_OK;
}

static void
skip (cli_branches *B, const char *what, double omega, const char *why)
{
  if (B->nskipped++ == 0)
    snprintf (B->note, sizeof B->note, "%s at Omega = %.8g: %s", what, omega,
              why);
}

/* 1 if Omega is an end of a branch traced already (it merged back
 * there: the same branch). */
static int
traced_end (const cli_branches *B, size_t N, double omega)
{
  size_t i;
  for (i = 0; i < B->n; i++)
    {
      const iso_branch *b = B->b[i];
      if (b->N != N || b->npoints == 0)
        continue;
      if (fabs (b->omega[0] - omega) <= 2e-3 * omega
          || fabs (b->omega[b->npoints - 1] - omega) <= 2e-3 * omega
          || fabs (b->from_omega - omega) <= 1e-9 * omega)
        return 1;
    }
  return 0;
}

/* --switch pd: the period-2 branch of every period doubling. */
static int
switch_pd (const iso_model *m, const iso_frf_params *par,
           const iso_frf_result *r, const hb_plan *hp, cli_branches *B)
{
  iso_subharm *sh = NULL;
  size_t i;
  int st, ret = CONT_OK;
  for (i = 0; i < r->nbif; i++)
    {
      iso_branch *b = NULL;
      if (r->bif[i].type != CONT_EV_PD || traced_end (B, 2, r->bif[i].omega))
        continue;
      if (sh == NULL && (sh = iso_subharm_alloc (m, 2, par, &st)) == NULL)
        {
          skip (B, "PD", r->bif[i].omega,
                st == CONT_ENOTSUP
                    ? "no period-2 branch for a model with frequency-domain "
                      "terms (doc/methods.md)"
                    : iso_strerror (st));
          return st;
        }
      st = iso_branch_from_pd (sh, r, hp, i, &b);
      if (b != NULL && b->npoints > 0)
        {
          if (push (B, b) != CONT_OK)
            ret = CONT_ENOMEM;
        }
      else
        {
          iso_branch_free (b);
          skip (B, "PD", r->bif[i].omega, iso_strerror (st));
        }
      if (st != CONT_OK && ret == CONT_OK)
        ret = st;
    }
  iso_subharm_free (sh);
  return ret;
}

/* --switch bp: the other branch through every branch point, and through
 * every stability change of an odd-harmonic branch that is a
 * symmetry-breaking pitchfork (the even block singular). */
static int
switch_bp (const iso_model *m, const iso_frf_params *par,
           const iso_frf_result *r, const hb_plan *hp, cli_branches *B)
{
  iso_subharm *sh = NULL;
  size_t i;
  int st, ret = CONT_OK, odd = hb_plan_flags (hp) == HB_ODD;
  for (i = 0; i < r->nbif; i++)
    {
      iso_branch *b = NULL;
      int t = r->bif[i].type;
      if (!(t == CONT_EV_BRANCH
            || (odd && (t == CONT_EV_NS || t == CONT_EV_STAB)))
          || traced_end (B, 1, r->bif[i].omega))
        continue;
      if (sh == NULL && (sh = iso_subharm_alloc (m, 1, par, &st)) == NULL)
        {
          skip (B, cont_event_name ((cont_event) t), r->bif[i].omega,
                st == CONT_ENOTSUP
                    ? "no branch switching for a model with "
                      "frequency-domain terms (doc/methods.md)"
                    : iso_strerror (st));
          return st;
        }
      st = iso_branch_from_bp (sh, r, hp, i, &b);
      if (b != NULL && b->npoints > 0)
        {
          if (push (B, b) != CONT_OK)
            ret = CONT_ENOMEM;
        }
      else
        {
          iso_branch_free (b);
          skip (B, cont_event_name ((cont_event) t), r->bif[i].omega,
                st == CONT_ENOTSUP ? "no singular direction: not a branch "
                                     "point"
                                   : iso_strerror (st));
          if (st == CONT_ENOTSUP)
            st = CONT_OK;
        }
      if (st != CONT_OK && ret == CONT_OK)
        ret = st;
    }
  iso_subharm_free (sh);
  return ret;
}

int
cli_branches_switch (const iso_model *m, const iso_frf_params *par,
                     const iso_frf_result *r, const hb_plan *hp,
                     unsigned what, cli_branches *B)
{
  int st = CONT_OK, s2;
  if (r == NULL || r->X == NULL)
    return CONT_EINVAL;
  if (what & CLI_SWITCH_PD)
    st = switch_pd (m, par, r, hp, B);
  if (what & CLI_SWITCH_BP)
    {
      s2 = switch_bp (m, par, r, hp, B);
      if (st == CONT_OK)
        st = s2;
    }
  return st;
}

void
cli_branches_summary (FILE *o, const cli_branches *B)
{
  size_t i, k;
  for (i = 0; i < B->n; i++)
    {
      const iso_branch *b = B->b[i];
      double lo = HUGE_VAL, hi = -HUGE_VAL, amax = 0.0;
      size_t ns = 0;
      for (k = 0; k < b->npoints; k++)
        {
          lo = fmin (lo, b->omega[k]);
          hi = fmax (hi, b->omega[k]);
          if (b->A_sub[k] > amax)
            amax = b->A_sub[k];
          ns += b->stable[k] == 1;
        }
      fprintf (o, "  %s branch from the %s at Omega = %.8g: Omega "
               "%.8g..%.8g, %zu points (%zu stable), largest Omega/%zu "
               "component %.6g%s%s\n", cli_branch_kind (b),
               cont_event_name ((cont_event) b->from_type), b->from_omega,
               lo, hi, b->npoints, ns, b->N, amax,
               b->status == CONT_OK ? "" : "; stopped early: ",
               b->status == CONT_OK ? "" : b->message);
      for (k = 0; k < b->nfolds; k++)
        fprintf (o, "    fold at Omega = %.10g, A1 = %.10g, A_sub = %.10g\n",
                 b->omega[b->folds[k]], b->A1[b->folds[k]],
                 b->A_sub[b->folds[k]]);
    }
  if (B->nskipped > 0)
    fprintf (o, "  %zu event%s not switched at (%s)\n", B->nskipped,
             B->nskipped > 1 ? "s" : "", B->note);
}
