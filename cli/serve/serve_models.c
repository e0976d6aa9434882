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

/* The slider of a parameter: logarithmic over two decades around a
 * positive default (every positive group and SI value of the table is a
 * scale: stiffness, mass, damping, amplitude), linear [0, 1] around a zero
 * default, none for a derived value or an option (a number field only).
 * The CLI validates whatever value is sent. */
static json_t *
slider (const iso_param_info *p)
{
  if (p->kind == ISO_OPTION || isnan (p->def))
    return json_null ();
  if (p->def > 0)
    return json_pack ("{s:s,s:f,s:f}", "scale", "log", "min", p->def / 10.0,
                      "max", p->def * 10.0);
  if (p->def == 0)
    return json_pack ("{s:s,s:f,s:f}", "scale", "lin", "min", 0.0, "max",
                      1.0);
  return json_pack ("{s:s,s:f,s:f}", "scale", "lin", "min", 2.0 * p->def,
                    "max", -2.0 * p->def);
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
                         "doc", p->doc, "slider", slider (p)));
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
