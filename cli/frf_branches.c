/* cli/frf_branches.c -- "isocont frf --switch": the branches from the
 * detected bifurcations of the primary trace (cli/branches.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branches.h"
#include "flq.h"
#include "iso_attractors.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Frequencies of the attractor scan of --subharmonic / --all-branches,
 * and the starts at each. */
#define SCAN_OMEGAS 5
#define SCAN_STARTS 20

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
  free (B->ns);
  B->b = NULL;
  B->ns = NULL;
  B->n = B->nns = 0;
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
               b->from_type == CONT_EV_NONE
                   ? "attractor"
                   : cont_event_name ((cont_event) b->from_type),
               b->from_omega,
               lo, hi, b->npoints, ns, b->N, amax,
               b->status == CONT_OK ? "" : "; stopped early: ",
               b->status == CONT_OK ? "" : b->message);
      for (k = 0; k < b->nfolds; k++)
        fprintf (o, "    fold at Omega = %.10g, A1 = %.10g, A_sub = %.10g\n",
                 b->omega[b->folds[k]], b->A1[b->folds[k]],
                 b->A_sub[b->folds[k]]);
    }
  for (i = 0; i < B->nns; i++)
    fprintf (o, "  NS at Omega = %.10g: critical multipliers |mu| = %.6g, "
             "arg mu = +-%.6g rad: the torus born there carries Omega and "
             "omega_2 = %.8g (the Floquet frequency arg mu / T); continuing "
             "the torus is out of scope\n", B->ns[i].omega,
             hypot (B->ns[i].mu_re, B->ns[i].mu_im),
             atan2 (B->ns[i].mu_im, B->ns[i].mu_re), B->ns[i].omega2);
  if (B->nskipped > 0)
    fprintf (o, "  %zu event%s not switched at (%s)\n", B->nskipped,
             B->nskipped > 1 ? "s" : "", B->note);
}

int
cli_branches_ns (const iso_model *m, iso_frf *f, const iso_frf_result *r,
                 cli_branches *B)
{
  const hb_plan *hp = iso_frf_plan (f);
  flq_workspace *w = NULL;
  size_t i, j, np = iso_model_np (m);
  double *p = malloc (np * sizeof *p);
  int st = p ? CONT_OK : CONT_ENOMEM;
  for (i = 0; st == CONT_OK && r->X != NULL && i < r->nbif; i++)
    {
      flq_result fr;
      cli_ns_point q, *v;
      double best = HUGE_VAL;
      if (r->bif[i].type != CONT_EV_NS)
        continue;
      if (w == NULL
          && (w = flq_workspace_alloc (hb_plan_ndof (hp), hb_plan_nh (hp),
                                       &st)) == NULL)
        break;
      q.omega = r->bif[i].omega;
      q.A1 = r->bif[i].A1;
      q.mu_re = q.mu_im = q.omega2 = NAN;
      memcpy (p, iso_model_p (m), np * sizeof *p);
      p[0] = q.omega;
      if (flq_hill_model (w, iso_frf_hb_model (f),
                          r->X + r->bif[i].index * r->ncoef, p, FLQ_IMAG,
                          1e-9, &fr) == CONT_OK)
        for (j = 0; j < fr.nexp; j++)
          {
            /* the complex multiplier nearest to the unit circle */
            double mod = hypot (fr.mu_re[j], fr.mu_im[j]);
            if (fr.mu_im[j] > 1e-9 && fabs (mod - 1.0) < best)
              {
                best = fabs (mod - 1.0);
                q.mu_re = fr.mu_re[j];
                q.mu_im = fr.mu_im[j];
                q.omega2 = atan2 (fr.mu_im[j], fr.mu_re[j]) * q.omega
                           / (2.0 * M_PI);
              }
          }
      v = realloc (B->ns, (B->nns + 1) * sizeof *v);
      if (v == NULL)
        st = CONT_ENOMEM;
      else
        {
          B->ns = v;
          B->ns[B->nns++] = q;
        }
    }
  flq_workspace_free (w);
  free (p);
  return st;
}

/* 1 if the period-N orbit of Omega, amplitude a (A1 for N = 1, else
 * A_sub) lies on the primary trace (N = 1) or on a branch of B. */
static int
on_traced (const iso_frf_result *r, const cli_branches *B, size_t N,
           double omega, double a)
{
  size_t i, k;
  for (k = 0; N == 1 && k + 1 < r->npoints; k++)
    {
      double w0 = r->omega[k], w1 = r->omega[k + 1], t, y;
      if (!((w0 - omega) * (w1 - omega) <= 0.0) || w0 == w1)
        continue;
      t = (omega - w0) / (w1 - w0);
      y = r->A1[k] + t * (r->A1[k + 1] - r->A1[k]);
      if (fabs (y - a) <= 1e-2 * fabs (a) + 1e-9)
        return 1;
    }
  for (i = 0; i < B->n; i++)
    {
      const iso_branch *b = B->b[i];
      const double *y = b->N > 1 ? b->A_sub : b->A1;
      if (b->N != N)
        continue;
      for (k = 0; k + 1 < b->npoints; k++)
        {
          double w0 = b->omega[k], w1 = b->omega[k + 1], t;
          if (!((w0 - omega) * (w1 - omega) <= 0.0) || w0 == w1)
            continue;
          t = (omega - w0) / (w1 - w0);
          if (fabs (y[k] + t * (y[k + 1] - y[k]) - a) <= 1e-2 * fabs (a) + 1e-9)
            return 1;
        }
    }
  return 0;
}

int
cli_branches_attractors (const iso_model *m, const iso_frf_params *par,
                         const iso_frf_result *r, size_t N, cli_branches *B)
{
  iso_attractor_opts o = iso_attractor_opts_default ();
  iso_subharm *sh[9] = { NULL };
  size_t j, k;
  int st = CONT_OK;
  o.starts = SCAN_STARTS;
  o.max_period = N >= 2 ? N : 8;
  o.par = *par;
  for (j = 0; j < SCAN_OMEGAS && st == CONT_OK; j++)
    {
      double om = par->omega_start + (par->omega_end - par->omega_start)
                                         * ((double) j + 0.5) / SCAN_OMEGAS;
      iso_attractor_set *s = NULL;
      st = iso_attractors_scan (m, om, &o, &s);
      if (st != CONT_OK)
        {
          skip (B, "attractor scan", om,
                st == CONT_ENOTSUP ? "this model cannot be integrated "
                                     "pointwise"
                                   : iso_strerror (st));
          break;
        }
      for (k = 0; k < s->n; k++)
        {
          const iso_attractor *a = &s->a[k];
          size_t p = (size_t) a->period;
          iso_branch *b = NULL;
          int s2;
          if (a->period < 1 || p > 8 || !a->refined || (N >= 2 && p != N)
              || on_traced (r, B, p, a->omega, p > 1 ? a->A_sub : a->A1))
            continue;
          if (sh[p] == NULL && (sh[p] = iso_subharm_alloc (m, p, par, &s2))
                                   == NULL)
            continue;
          s2 = iso_subharm_trace (sh[p], a->X, a->omega, CONT_EV_NONE, a->A1,
                                  &b);
          if (b != NULL && b->npoints > 0)
            {
              b->kind = p == 2 ? ISO_BRANCH_PERIOD2 : ISO_BRANCH_PERIODN;
              push (B, b);
            }
          else
            {
              iso_branch_free (b);
              skip (B, "attractor", a->omega, iso_strerror (s2));
            }
        }
      iso_attractor_set_free (s);
    }
  for (j = 0; j < 9; j++)
    iso_subharm_free (sh[j]);
  return st;
}
