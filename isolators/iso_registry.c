/* isolators/iso_registry.c -- the table of isolator model types.
 *
 * Part of isocont.  To add a model: one extern line in the first block
 * and one entry line in the table (keep one per line, so merges are
 * trivial).  The table is static const: the registry has no mutable
 * state. */
#include <string.h>
#include "iso.h"

extern const iso_model_type iso_linear_type;
extern const iso_model_type iso_duffing_type;
extern const iso_model_type iso_duffing_base_type;
extern const iso_model_type iso_qzs_type;
extern const iso_model_type iso_rubber_type;
extern const iso_model_type iso_friction1_type;
extern const iso_model_type iso_friction2_type;

static const iso_model_type *const iso_registry[] = {
  &iso_linear_type,
  &iso_duffing_type,
  &iso_duffing_base_type,
  &iso_qzs_type,
  &iso_rubber_type,
  &iso_friction1_type,
  &iso_friction2_type,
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
