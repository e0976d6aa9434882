/* isolators/models/iso_registry.c -- the table of the built-in model types.
 *
 * Part of isocont.  To add a model: one extern line in the first block
 * and one entry line in the table (keep one per line, so merges are
 * trivial).  The table is static const: the registry has no mutable
 * state. */
#include <stdio.h>
#include <string.h>
#include "iso.h"

extern const iso_model_type iso_linear_type;
extern const iso_model_type iso_duffing_type;
extern const iso_model_type iso_duffing_base_type;
extern const iso_model_type iso_qzs_type;
extern const iso_model_type iso_rubber_type;
extern const iso_model_type iso_friction1_type;
extern const iso_model_type iso_friction2_type;

/* Placeholder for user-defined systems (nsys.h): listed by 'isocont
 * models'; the CLI replaces it by the type of the file given with
 * --model FILE.json (nsys_model_type), so resolving it always fails. */
static int
system_placeholder_resolve (size_t nset, const char *const names[],
                            const double values[], double g[], double opt[],
                            char *err, char *warn, size_t errlen)
{
  (void) nset;
  (void) names;
  (void) values;
  (void) g;
  (void) opt;
  if (warn != NULL && errlen > 0)
    warn[0] = '\0';
  if (err != NULL && errlen > 0)
    snprintf (err, errlen,
              "model 'system' needs a system file: --model FILE.json");
  return ISO_EPARAM;
}

static int
system_placeholder_system (const double g[], const double opt[], void *data,
                           hb_system *sys)
{
  (void) g;
  (void) opt;
  (void) data;
  (void) sys;
  return ISO_EPARAM;
}

static const iso_model_type iso_system_placeholder_type = {
  "system",
  "user-defined n-DOF system read from a JSON system file (--model "
  "FILE.json; see doc/systems.md): matrices M, C (or Rayleigh), K, an "
  "optional loss matrix, forces or base motion, nonlinear elements "
  "(polynomial springs/dampers, HSLDS/QZS, geometric damper, Jenkins and "
  "HSLDS sliders) on relative coordinates; its parameters are the file's",
  0, NULL, 0, 0, NULL, 0, HB_ALL, 0, system_placeholder_resolve, 0,
  system_placeholder_system, NULL, NULL, 0, NULL, { 0.0, 0.0 },
  NULL, NULL, NULL, NULL
};

static const iso_model_type *const iso_registry[] = {
  &iso_linear_type,
  &iso_duffing_type,
  &iso_duffing_base_type,
  &iso_qzs_type,
  &iso_rubber_type,
  &iso_friction1_type,
  &iso_friction2_type,
  &iso_system_placeholder_type,
};

/* Number of registered model types. */
size_t
iso_model_count (void)
{
  return sizeof iso_registry / sizeof iso_registry[0];
}

/* The i-th model type (NULL if i is out of range). */
const iso_model_type *
iso_model_nth (size_t i)
{
  return i < iso_model_count () ? iso_registry[i] : NULL;
}

/* The model type called name (NULL if none or name is NULL). */
const iso_model_type *
iso_model_lookup (const char *name)
{
  size_t i;
  if (name == NULL)
    return NULL;
  for (i = 0; i < iso_model_count (); i++)
    if (strcmp (iso_registry[i]->name, name) == 0)
      return iso_registry[i];
  return NULL;
}
