/* cli/out_json.c -- JSON summary of an FRF (jansson). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <jansson.h>
#include <stdlib.h>
#include "nsys.h"
#include "iso_io.h"
#include "out.h"
#include "branches.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A number, or null if not finite (JSON has no NaN). */
static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

static json_t *
jstable (int s)
{
  return s < 0 ? json_null () : json_boolean (s);
}

static json_t *
mark_obj (const iso_frf_mark *mk, int with_type)
{
  json_t *o = json_object ();
  if (with_type)
    json_object_set_new (o, "type",
                         json_string (cont_event_name ((cont_event) mk->type)));
  json_object_set_new (o, "Omega", jnum (mk->omega));
  json_object_set_new (o, "A1", jnum (mk->A1));
  json_object_set_new (o, "stable", jstable (mk->stable));
  return o;
}

/* The physical values of a mark (peak, maximum, fold) when u is on:
 * omega_rad_s, f_Hz and x_m (doc/models.md, "Physical units in the
 * output"). */
static void
mark_units (json_t *o, const iso_frf_mark *mk, const cli_units *u)
{
  if (u == NULL || !u->on)
    return;
  json_object_set_new (o, "omega_rad_s", jnum (mk->omega * u->w_scale));
  json_object_set_new (o, "f_Hz",
                       jnum (mk->omega * u->w_scale / (2 * M_PI)));
  if (isfinite (u->x_scale))
    json_object_set_new (o, "x_m", jnum (mk->A1 * u->x_scale));
}

/* The parts of a covering trace and its harmonic convergence
 * (doc/methods.md, "Coverage of the range", "Harmonic convergence"). */
static void
cli_json_cover (json_t *root, const iso_frf_result *r)
{
  json_t *arr = json_array (), *o;
  size_t i;
  for (i = 0; i < r->nsegments; i++)
    {
      const iso_frf_segment *g = &r->segments[i];
      json_t *span = json_array (), *pts = json_array ();
      o = json_object ();
      json_array_append_new (span, jnum (g->omega_lo));
      json_array_append_new (span, jnum (g->omega_hi));
      json_object_set_new (o, "Omega", span);
      json_array_append_new (pts, json_integer ((json_int_t) g->first));
      json_array_append_new (pts, json_integer ((json_int_t) (g->first
                                                              + g->count - 1)));
      json_object_set_new (o, "points", pts);
      json_object_set_new (o, "from", jnum (g->omega_first));
      json_object_set_new (o, "to", jnum (g->omega_last));
      json_object_set_new (o, "start", json_string (iso_frf_end_name (g->end_first)));
      json_object_set_new (o, "end", json_string (iso_frf_end_name (g->end_last)));
      json_object_set_new (o, "connects",
                           json_boolean (g->join_first >= 0
                                         || g->join_last >= 0));
      json_object_set_new (o, "joins",
                           g->join_last >= 0 ? json_integer (g->join_last)
                           : g->join_first >= 0 ? json_integer (g->join_first)
                                                : json_null ());
      json_object_set_new (o, "level_start", json_boolean (g->level_start));
      json_object_set_new (o, "status", json_string (g->status == CONT_OK
                                                     ? "ok"
                                                     : iso_strerror (g->status)));
      json_array_append_new (arr, o);
    }
  json_object_set_new (root, "segments", arr);
  json_object_set_new (root, "covered", json_boolean (r->covered));
  if (!r->hconv_checked)
    {
      json_object_set_new (root, "harmonic_convergence", json_null ());
      return;
    }
  o = json_object ();
  json_object_set_new (o, "estimate", jnum (r->hconv_estimate));
  json_object_set_new (o, "H_ref", json_integer ((json_int_t) r->hconv_href));
  json_object_set_new (o, "tolerance", jnum (r->hconv_tol));
  json_object_set_new (o, "recommended_H",
                       json_integer ((json_int_t) r->hconv_recommended));
  json_object_set_new (o, "ok", json_boolean (r->hconv_ok));
  json_object_set_new (root, "harmonic_convergence", o);
}

/* The critical multiplier (nearest the unit circle) of point i. */
static json_t *
critical_mu (size_t i, size_t nmu, const double *re, const double *im)
{
  size_t k, b = 0;
  double d = INFINITY;
  for (k = 0; k < nmu; k++)
    {
      double a = fabs (hypot (re[i * nmu + k], im[i * nmu + k]) - 1.0);
      if (a < d)
        {
          d = a;
          b = k;
        }
    }
  return json_pack ("{s:o, s:o, s:o}", "re", jnum (re[i * nmu + b]), "im",
                    jnum (im[i * nmu + b]), "abs",
                    jnum (hypot (re[i * nmu + b], im[i * nmu + b])));
}

/* The multipliers of every point ("multipliers") and the critical one of
 * each fold and bifurcation. */
static void
cli_json_mult (json_t *root, const iso_frf_result *r, size_t nmu,
               const double *re, const double *im)
{
  json_t *arr = json_array (), *marks;
  size_t i, k;
  for (i = 0; i < r->npoints; i++)
    {
      json_t *pt = json_array ();
      for (k = 0; k < nmu; k++)
        json_array_append_new (pt, json_pack ("[o, o]",
                                              jnum (re[i * nmu + k]),
                                              jnum (im[i * nmu + k])));
      json_array_append_new (arr, pt);
    }
  json_object_set_new (root, "multipliers", arr);
  marks = json_object_get (root, "folds");
  for (i = 0; i < r->nfolds && i < json_array_size (marks); i++)
    json_object_set_new (json_array_get (marks, i), "critical_multiplier",
                         critical_mu (r->folds[i].index, nmu, re, im));
  marks = json_object_get (root, "bifurcations");
  for (i = 0; i < r->nbif && i < json_array_size (marks); i++)
    json_object_set_new (json_array_get (marks, i), "critical_multiplier",
                         critical_mu (r->bif[i].index, nmu, re, im));
}

/* "branches": the branches of frf --switch (cli/branches.h), each
 * {kind, N, from{type, Omega, A1}, points[{Omega, A1, A_sub, stable}],
 * folds[{Omega, A1, A_sub}], status, message}. */
static void
cli_json_branches (json_t *root, const cli_branches *B)
{
  json_t *arr = json_array ();
  size_t i, k;
  for (i = 0; i < B->n; i++)
    {
      const iso_branch *b = B->b[i];
      json_t *o = json_object (), *from = json_object ();
      json_t *pts = json_array (), *folds = json_array ();
      json_object_set_new (o, "kind", json_string (cli_branch_kind (b)));
      json_object_set_new (o, "N", json_integer ((json_int_t) b->N));
      json_object_set_new (from, "type",
                           json_string (b->from_type == CONT_EV_NONE
                                        ? "attractor"
                                        : cont_event_name (
                                            (cont_event) b->from_type)));
      json_object_set_new (from, "Omega", jnum (b->from_omega));
      json_object_set_new (from, "A1", jnum (b->from_A1));
      json_object_set_new (o, "from", from);
      for (k = 0; k < b->npoints; k++)
        {
          json_t *q = json_object ();
          json_object_set_new (q, "Omega", jnum (b->omega[k]));
          json_object_set_new (q, "A1", jnum (b->A1[k]));
          json_object_set_new (q, "A_sub", jnum (b->A_sub[k]));
          json_object_set_new (q, "stable", jstable (b->stable[k]));
          json_object_set_new (q, "mean", jnum (b->mean[k]));
          json_array_append_new (pts, q);
        }
      json_object_set_new (o, "points", pts);
      for (k = 0; k < b->nfolds; k++)
        {
          json_t *q = json_object ();
          size_t j = b->folds[k];
          json_object_set_new (q, "Omega", jnum (b->omega[j]));
          json_object_set_new (q, "A1", jnum (b->A1[j]));
          json_object_set_new (q, "A_sub", jnum (b->A_sub[j]));
          json_array_append_new (folds, q);
        }
      json_object_set_new (o, "folds", folds);
      json_object_set_new (o, "status", json_string (b->status == CONT_OK
                                                     ? "ok"
                                                     : iso_strerror (
                                                         b->status)));
      json_object_set_new (o, "message", json_string (b->message));
      json_array_append_new (arr, o);
    }
  json_object_set_new (root, "branches", arr);
  arr = json_array ();
  for (i = 0; i < B->nns; i++)
    {
      const cli_ns_point *q = &B->ns[i];
      json_t *o = json_object ();
      json_object_set_new (o, "Omega", jnum (q->omega));
      json_object_set_new (o, "A1", jnum (q->A1));
      json_object_set_new (o, "mu_re", jnum (q->mu_re));
      json_object_set_new (o, "mu_im", jnum (q->mu_im));
      json_object_set_new (o, "floquet_frequency", jnum (q->omega2));
      json_object_set_new (o, "quasi_periodic_frequencies",
                           json_pack ("[o, o]", jnum (q->omega),
                                      jnum (q->omega2)));
      json_object_set_new (o, "torus", json_string ("not continued: torus "
                                                    "continuation is out of "
                                                    "scope"));
      json_array_append_new (arr, o);
    }
  json_object_set_new (root, "neimark_sacker", arr);
}

/* "checks": {"passed": N, "failed": [{"check", "count", "omega",
 * "worst"}, ...], "worst": {check: largest defect}} of the run-time checks
 * (doc/methods.md, "Run-time checks"); nothing when none ran. */
static void
cli_json_checks (json_t *root, const iso_frf_result *r)
{
  json_t *o, *arr, *worst;
  int b;
  if (r->checks == NULL)
    return;
  o = json_object ();
  arr = json_array ();
  worst = json_object ();
  json_object_set_new (o, "passed", json_integer ((json_int_t) r->checks_passed));
  for (b = 0; b < ISO_FRF_NCHECKS; b++)
    {
      const char *name = iso_frf_check_name (1 << b);
      if (r->checks_worst[b] > 0)
        json_object_set_new (worst, name, jnum (r->checks_worst[b]));
      if (r->checks_failed[b] > 0)
        {
          json_t *f = json_object ();
          json_object_set_new (f, "check", json_string (name));
          json_object_set_new (f, "count", json_integer ((json_int_t)
                                                          r->checks_failed[b]));
          json_object_set_new (f, "omega", jnum (r->checks_omega[b]));
          json_object_set_new (f, "worst", jnum (r->checks_worst[b]));
          json_array_append_new (arr, f);
        }
    }
  json_object_set_new (o, "failed", arr);
  json_object_set_new (o, "worst", worst);
  json_object_set_new (root, "checks", o);
}

int
cli_element_travel (const cli_run_info *info, const iso_frf_result *r,
                    size_t ie, double *rmin, double *rmax, double *amax,
                    double *wmax)
{
  const nsys *S = nsys_of_type (iso_model_type_of (info->model));
  double *lo, *hi;
  size_t k;
  int st = 0;
  if (S == NULL || r->X == NULL || ie >= S->nelem || r->npoints == 0)
    return -1;
  lo = malloc (2 * S->nelem * sizeof *lo);
  if (lo == NULL)
    return -1;
  hi = lo + S->nelem;
  *rmin = INFINITY;
  *rmax = -INFINITY;
  *amax = -1.0;
  *wmax = NAN;
  for (k = 0; k < r->npoints && st == 0; k++)
    {
      double a;
      if (nsys_element_travel (info->model, info->hp, r->X + k * r->ncoef,
                               r->omega[k], lo, hi) != CONT_OK)
        {
          st = -1;
          break;
        }
      if (lo[ie] < *rmin)
        *rmin = lo[ie];
      if (hi[ie] > *rmax)
        *rmax = hi[ie];
      a = fabs (lo[ie]) > fabs (hi[ie]) ? fabs (lo[ie]) : fabs (hi[ie]);
      if (a > *amax)
        {
          *amax = a;
          *wmax = r->omega[k];
        }
    }
  free (lo);
  return st;
}

/* "elements": the type, name, DOFs and travel of every element of a
 * system model (doc/systems.md, "Element travel"); NULL without. */
static json_t *
elements_json (const cli_run_info *info, const iso_frf_result *r)
{
  const nsys *S = nsys_of_type (iso_model_type_of (info->model));
  json_t *arr;
  size_t ie, i;
  if (S == NULL || r->X == NULL || S->nelem == 0)
    return NULL;
  arr = json_array ();
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      const char *tn = iso_elem_type_name (e->kind);
      json_t *o = json_object (), *d = json_object ();
      double lo, hi, am, wm;
      json_object_set_new (o, "type", json_string (tn ? tn : "?"));
      json_object_set_new (o, "name", json_string (e->name));
      for (i = 0; i < S->ndof; i++)
        if (e->w[i] != 0.0)
          json_object_set_new (d, S->dof_names[i], jnum (e->w[i]));
      if (e->wb != 0.0)
        json_object_set_new (d, "base", jnum (e->wb));
      json_object_set_new (o, "dofs", d);
      if (cli_element_travel (info, r, ie, &lo, &hi, &am, &wm) == 0)
        {
          json_object_set_new (o, "r_min", jnum (lo));
          json_object_set_new (o, "r_max", jnum (hi));
          json_object_set_new (o, "max_rel_disp", jnum (am));
          json_object_set_new (o, "Omega_at_max", jnum (wm));
        }
      json_array_append_new (arr, o);
    }
  return arr;
}

json_t *
cli_frf_json (const cli_run_info *info, const iso_frf_result *r)
{
  json_t *root = json_object (), *params = json_object (), *arr, *o;
  const iso_model_type *T = iso_model_type_of (info->model);
  const double *p = iso_model_p (info->model);
  const char *const *pn = iso_model_pnames (info->model);
  const double *opt = iso_model_options (info->model);
  size_t i, k;
  const nsys *S = nsys_of_type (T);

  json_object_set_new (root, "model", json_string (T->name));
  if (S != NULL)
    {
      /* a system file: what A1 is, and where the system came from */
      json_object_set_new (root, "output", json_string (S->out_name));
      json_object_set_new (root, "model_file",
                           info->model_file ? json_string (info->model_file)
                                            : json_null ());
      /* condensation used (doc/systems.md, "Condensed systems") */
      {
        const nsys_cond *c = nsys_model_type_cond (T);
        json_t *cj = json_object ();
        json_object_set_new (cj, "used", json_boolean (c != NULL));
        json_object_set_new (cj, "dofs", json_integer ((json_int_t) S->ndof));
        json_object_set_new (
            cj, "unknown_dofs",
            json_integer ((json_int_t) (c ? nsys_cond_ndof (c) : S->ndof)));
        if (c != NULL)
          {
            json_object_set_new (cj, "nonlinear_dofs",
                                 json_integer ((json_int_t) nsys_cond_nnl (c)));
            json_object_set_new (
                cj, "modes", json_integer ((json_int_t) nsys_cond_nmodes (c)));
          }
        json_object_set_new (root, "condense", cj);
      }
    }
  for (i = 1; i < iso_model_np (info->model); i++)
    json_object_set_new (params, pn[i], jnum (p[i]));
  for (i = 0, k = 0; i < T->nparams; i++)
    if (T->params[i].kind == ISO_OPTION)
      json_object_set_new (params, T->params[i].name, jnum (opt[k++]));
  json_object_set_new (root, "params", params);
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) info->par->nh));
  json_object_set_new (root, "samples",
                       json_integer ((json_int_t) hb_plan_nt (info->hp)));
  json_object_set_new (root, "harmonic_set",
                       json_string (hb_plan_flags (info->hp) == HB_ODD ? "odd"
                                                                       : "all"));
  json_object_set_new (root, "stability", json_string (info->stability));
  arr = json_array ();
  json_array_append_new (arr, json_real (info->par->omega_start));
  json_array_append_new (arr, json_real (info->par->omega_end));
  json_object_set_new (root, "range", arr);
  if (S != NULL)
    json_object_set_new (root, "A1", json_string (S->normalise_base
                                                  ? "first-harmonic amplitude "
                                                    "of the output / Z"
                                                  : "first-harmonic amplitude "
                                                    "of the output"));
  else
    json_object_set_new (root, "A1", json_string (T->base_excited
                                                  ? "absolute transmissibility T_a"
                                                  : "first-harmonic amplitude |x1|"));
  json_object_set_new (root, "points", json_integer ((json_int_t) r->npoints));
  if (r->has_peak)
    {
      o = mark_obj (&r->peak, 0);
      json_object_set_new (o, "exact", json_boolean (r->peak_exact));
      mark_units (o, &r->peak, info->units);
      json_object_set_new (o, "at_range_end",
                           json_boolean (r->peak_at_range_end));
      json_object_set_new (o, "where", json_string (cli_peak_where (
                                           r->peak_where, r->peak.type)));
      json_object_set_new (root, "peak", o);
    }
  else
    json_object_set_new (root, "peak", json_null ());
  if (r->has_peak_stable)
    {
      int w = r->peak_stable_where;
      o = mark_obj (&r->peak_stable, 0);
      json_object_set_new (o, "exact",
                           json_boolean (w == ISO_FRF_PEAK_MAXIMUM
                                         || (w == ISO_FRF_PEAK_BOUNDARY
                                             && r->peak_stable.type
                                                    != CONT_EV_NONE)));
      json_object_set_new (o, "at_range_end",
                           json_boolean (w == ISO_FRF_PEAK_RANGE_END));
      json_object_set_new (o, "where", json_string (cli_peak_where (
                                           w, r->peak_stable.type)));
      json_object_set_new (root, "peak_stable", o);
    }
  else
    json_object_set_new (root, "peak_stable", json_null ());
  if (info->range_auto != NULL)
    {
      const iso_frf_auto_info *ra = info->range_auto;
      o = json_object ();
      json_object_set_new (o, "from", json_pack ("[f, f]", ra->start0,
                                                 ra->end0));
      json_object_set_new (o, "used", json_pack ("[f, f]", ra->omega_start,
                                                 ra->omega_end));
      json_object_set_new (o, "extended", json_boolean (ra->extensions > 0));
      json_object_set_new (o, "extensions",
                           json_integer ((json_int_t) ra->extensions));
      json_object_set_new (o, "contained", json_boolean (ra->contained));
      json_object_set_new (o, "message", json_string (ra->message));
      json_object_set_new (root, "range_auto", o);
    }
  arr = json_array ();
  for (i = 0; i < r->nmaxima; i++)
    {
      json_array_append_new (arr, o = mark_obj (&r->maxima[i], 0));
      mark_units (o, &r->maxima[i], info->units);
    }
  json_object_set_new (root, "maxima", arr);
  arr = json_array ();
  for (i = 0; i < r->nfolds; i++)
    {
      json_array_append_new (arr, o = mark_obj (&r->folds[i], 0));
      mark_units (o, &r->folds[i], info->units);
    }
  json_object_set_new (root, "folds", arr);
  arr = json_array ();
  for (i = 0; i < r->nbif; i++)
    json_array_append_new (arr, mark_obj (&r->bif[i], 1));
  json_object_set_new (root, "bifurcations", arr);
  arr = json_array ();
  for (i = 0; i < r->nunstable; i++)
    {
      json_t *pair = json_array ();
      json_array_append_new (pair, jnum (r->unstable[2 * i]));
      json_array_append_new (pair, jnum (r->unstable[2 * i + 1]));
      json_array_append_new (arr, pair);
    }
  json_object_set_new (root, "unstable", arr);
  json_object_set_new (root, "time_s", json_real (r->time_s));
  json_object_set_new (root, "status",
                       json_string (r->status == CONT_OK ? "ok"
                                    : (r->status == CONT_ESTOPPED
                                       && cli_interrupted ())
                                        ? "interrupted"
                                        : iso_strerror (r->status)));
  json_object_set_new (root, "message", json_string (r->message));
  json_object_set_new (root, "warning",
                       json_string (iso_model_warning (info->model)));
  json_object_set_new (root, "hill_disagreements",
                       json_integer (r->hill_disagreements));
  if (info->units != NULL && info->units->on)
    {
      o = json_object ();
      json_object_set_new (o, "omega_rad_s_per_Omega",
                           jnum (info->units->w_scale));
      json_object_set_new (o, "x_m_per_A1", jnum (info->units->x_scale));
      json_object_set_new (o, "range_input",
                           json_string (info->units->hz ? "Hz" : "Omega"));
      json_object_set_new (root, "units", o);
    }
  cli_json_cover (root, r);
  arr = json_array ();
  for (i = 0; i < r->nstab_disagree; i++)
    json_array_append_new (arr, jnum (r->stab_disagree[i]));
  json_object_set_new (root, "stability_checks",
                       json_integer ((json_int_t) r->nstab_checks));
  json_object_set_new (root, "stability_disagreements", arr);
  if ((arr = elements_json (info, r)) != NULL)
    json_object_set_new (root, "elements", arr);
  if (info->branches != NULL)
    cli_json_branches (root, info->branches);
  cli_json_checks (root, r);
  return root;
}

int
cli_write_json_mult (const char *path, const cli_run_info *info,
                     const iso_frf_result *r, size_t nmu,
                     const double *mu_re, const double *mu_im, char *err,
                     size_t errlen)
{
  json_t *root = cli_frf_json (info, r);
  int st;
  if (mu_re != NULL && mu_im != NULL && nmu > 0)
    cli_json_mult (root, r, nmu, mu_re, mu_im);
  st = cli_json_write (root, path, CLI_FRF_JSON_FLAGS, err, errlen);
  json_decref (root);
  if (st != 0)
    return -1;
  return 0;
}

int
cli_write_json (const char *path, const cli_run_info *info,
                const iso_frf_result *r, char *err, size_t errlen)
{
  return cli_write_json_mult (path, info, r, 0, NULL, NULL, err, errlen);
}
