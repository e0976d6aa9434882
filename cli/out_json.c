/* cli/out_json.c -- JSON summary of an FRF (jansson). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <jansson.h>
#include "nsys.h"
#include "out.h"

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

int
cli_write_json (const char *path, const cli_run_info *info,
                const iso_frf_result *r, char *err, size_t errlen)
{
  json_t *root = json_object (), *params = json_object (), *arr, *o;
  const iso_model_type *T = iso_model_type_of (info->model);
  const double *p = iso_model_p (info->model);
  const char *const *pn = iso_model_pnames (info->model);
  const double *opt = iso_model_options (info->model);
  size_t i, k;
  int st;
  const nsys *S = nsys_of_type (T);

  json_object_set_new (root, "model", json_string (T->name));
  if (S != NULL)
    {
      /* a system file: what A1 is, and where the system came from */
      json_object_set_new (root, "output", json_string (S->out_name));
      json_object_set_new (root, "model_file",
                           info->model_file ? json_string (info->model_file)
                                            : json_null ());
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
      json_object_set_new (root, "peak", o);
    }
  else
    json_object_set_new (root, "peak", json_null ());
  arr = json_array ();
  for (i = 0; i < r->nmaxima; i++)
    json_array_append_new (arr, mark_obj (&r->maxima[i], 0));
  json_object_set_new (root, "maxima", arr);
  arr = json_array ();
  for (i = 0; i < r->nfolds; i++)
    json_array_append_new (arr, mark_obj (&r->folds[i], 0));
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
  arr = json_array ();
  for (i = 0; i < r->nstab_disagree; i++)
    json_array_append_new (arr, jnum (r->stab_disagree[i]));
  json_object_set_new (root, "stability_checks",
                       json_integer ((json_int_t) r->nstab_checks));
  json_object_set_new (root, "stability_disagreements", arr);

  st = cli_json_write (root, path, JSON_INDENT (2) | JSON_PRESERVE_ORDER
                                      | JSON_REAL_PRECISION (12),
                       err, errlen);
  json_decref (root);
  if (st != 0)
    return -1;
  return 0;
}
