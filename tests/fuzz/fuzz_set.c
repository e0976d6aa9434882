/* tests/fuzz/fuzz_set.c -- fuzzes model settings: NAME=VALUE assignments
 * (iso_model_set_str, the --set option), presets (lines "@NAME",
 * iso_model_preset) and their resolution (iso_model_build) for every
 * registered model; the first input byte selects the model, then one
 * setting per line.  A built model then gets an FRF object (HB plan and
 * Jacobian structures for H = 3), which runs the model's system setup.
 *
 * Contract checked: every call returns a known status; a failed call
 * leaves a message; a built model has finite p[]; never a crash, leak or
 * UB. */
#include "fuzz_common.h"
#include <math.h>
#include "cont.h"
#include "iso.h"
#include "iso_frf.h"

FUZZ_INIT_GSL ()

#define MAXSET 32

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  const iso_model_type *T;
  iso_model *m;
  char *text, *line[MAXSET];
  size_t n, i;
  int st;
  if (size < 1 || size > 4096 || iso_model_count () == 0)
    return 0;
  T = iso_model_nth (data[0] % iso_model_count ());
  if ((text = fuzz_strdup (data + 1, size - 1)) == NULL)
    return 0;
  if ((m = iso_model_alloc (T)) == NULL)
    {
      free (text);
      return 0;
    }
  n = fuzz_split_lines (text, line, MAXSET);
  for (i = 0; i < n; i++)
    {
      st = line[i][0] == '@' ? iso_model_preset (m, line[i] + 1)
                             : iso_model_set_str (m, line[i]);
      if (st != CONT_OK && st != ISO_EUNKNOWN && st != CONT_EINVAL
          && st != ISO_EPARAM)
        abort ();
    }
  st = iso_model_build (m);
  if (st == CONT_OK)
    {
      const double *p = iso_model_p (m);
      size_t np = iso_model_np (m);
      iso_frf_params par = iso_frf_params_default ();
      iso_frf *f;
      for (i = 0; i < np; i++)
        if (!isfinite (p[i]))
          abort (); /* a built model has finite groups */
      par.nh = 3;
      f = iso_frf_alloc (m, &par, &st);
      iso_frf_free (f);
    }
  else if (iso_model_errmsg (m)[0] == '\0')
    abort (); /* contract: a failed build names the problem */
  iso_model_free (m);
  free (text);
  return 0;
}
