/* cli/serve/serve_models.c -- the model table for the page: what
 * `isocont models` lists (groups, SI parameters and options with units,
 * defaults and one-line docs; aliases; presets), as JSON, with the range
 * each slider offers (doc/serve.md, "The isolator designer"). */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <math.h>
#include <string.h>
#include "iso.h"
#include "serve.h"

/* 1 if the model accepts name = v with every other setting at its
 * default (the model's own validation: iso_model_set + iso_model_build). */
static int
valid (const iso_model_type *T, const char *name, double v)
{
  iso_model *m = iso_model_alloc (T);
  int st = m != NULL ? iso_model_set (m, name, v) : CONT_ENOMEM;
  if (st == CONT_OK)
    st = iso_model_build (m);
  iso_model_free (m);
  return st == CONT_OK;
}

/* The valid end of [good, bad] (good accepted, bad refused), by
 * bisection (geometric when log) to 1e-4 relative. */
static double
valid_end (const iso_model_type *T, const char *name, double good, double bad,
           int log)
{
  int k;
  for (k = 0; k < 40; k++)
    {
      double mid = log ? sqrt (good * bad) : 0.5 * (good + bad);
      if (fabs (bad - good) <= 1e-4 * fabs (good) + 1e-12)
        break;
      if (valid (T, name, mid))
        good = mid;
      else
        bad = mid;
    }
  return good;
}

/* The slider of a parameter: logarithmic over two decades around a
 * positive default (the positive groups and SI values of the table are
 * scales: stiffness, mass, damping, amplitude), linear [0, 1] around a
 * zero default, each end pulled in to the values the model accepts (its
 * validation, e.g. delta = L0/a > 1 of the QZS isolator); none for a
 * derived value or an option (a number field only).  The CLI validates
 * whatever value is sent. */
static json_t *
slider (const iso_model_type *T, const iso_param_info *p)
{
  double lo, hi, d = p->def;
  int log = d > 0;
  if (p->kind == ISO_OPTION || isnan (d) || !valid (T, p->name, d))
    return json_null ();
  lo = log ? d / 10.0 : d == 0 ? 0.0 : 2.0 * d;
  hi = log ? d * 10.0 : d == 0 ? 1.0 : -2.0 * d;
  if (!valid (T, p->name, lo))
    lo = valid_end (T, p->name, d, lo, log);
  if (!valid (T, p->name, hi))
    hi = valid_end (T, p->name, d, hi, log);
  if (!(hi > lo))
    return json_null ();
  return json_pack ("{s:s,s:f,s:f}", "scale", log ? "log" : "lin", "min", lo,
                    "max", hi);
}

static json_t *
model_json (const iso_model_type *T)
{
  static const char *const kinds[] = { "group", "physical", "option" };
  json_t *m = json_object (), *ps = json_array (), *pr = json_array ();
  json_t *al = json_object ();
  const char *alias, *param;
  size_t i;
  json_object_set_new (m, "name", json_string (T->name));
  json_object_set_new (m, "doc", json_string (T->doc));
  json_object_set_new (m, "base_excited", json_boolean (T->base_excited));
  json_object_set_new (m, "A1", json_string (T->base_excited ? "T_a" : "|x1|"));
  if (T->default_range[1] > T->default_range[0])
    json_object_set_new (m, "range", json_pack ("[f,f]", T->default_range[0],
                                                T->default_range[1]));
  else if (strcmp (T->name, "duffing") == 0)
    json_object_set_new (m, "range", json_pack ("[f,f]", 0.5, 3.0));
  else
    json_object_set_new (m, "range", json_null ());
  for (i = 0; i < T->nparams; i++)
    {
      const iso_param_info *p = &T->params[i];
      int k = p->kind >= 0 && p->kind <= 2 ? p->kind : 0;
      json_array_append_new (
          ps, json_pack ("{s:s,s:s,s:s,s:o,s:s,s:o}", "name", p->name, "kind",
                         kinds[k], "unit", p->unit, "default",
                         isfinite (p->def) ? json_real (p->def) : json_null (),
                         "doc", p->doc, "slider", slider (T, p)));
    }
  json_object_set_new (m, "params", ps);
  for (i = 0; (alias = iso_model_type_alias (T, i, &param)) != NULL; i++)
    json_object_set_new (al, alias, json_string (param));
  json_object_set_new (m, "aliases", al);
  for (i = 0; i < T->npresets; i++)
    json_array_append_new (pr, json_pack ("{s:s,s:s,s:s}", "name",
                                          T->presets[i].name, "doc",
                                          T->presets[i].doc, "settings",
                                          T->presets[i].settings));
  json_object_set_new (m, "presets", pr);
  return m;
}

json_t *
serve_models_json (void)
{
  json_t *a = json_array ();
  size_t i;
  for (i = 0; i < iso_model_count (); i++)
    json_array_append_new (a, model_json (iso_model_nth (i)));
  return a;
}
