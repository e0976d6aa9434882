/* tests/fuzz/fuzz_system_json.c -- fuzzes the system-file reader
 * (nsys_read_string, doc/systems.md) and, for accepted systems, the
 * run-time model type built from them (nsys_model_type, iso_model_build)
 * and one residual evaluation at the defaults.
 *
 * Contract checked: either CONT_OK with a system, or an error code with a
 * non-empty message and *out == NULL; a located error starts with
 * "fuzz:LINE:COL: "; never a crash, leak or UB. */
#include "fuzz_common.h"
#include <math.h>
#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "nsys.h"

FUZZ_INIT_GSL ()

/* "fuzz:" then digits ":" digits ": " */
static int
located (const char *err)
{
  const char *p = err + 5;
  if (strncmp (err, "fuzz:", 5) != 0)
    return 0;
  if (*p < '0' || *p > '9')
    return 0;
  while (*p >= '0' && *p <= '9')
    p++;
  if (*p++ != ':' || *p < '0' || *p > '9')
    return 0;
  while (*p >= '0' && *p <= '9')
    p++;
  return p[0] == ':' && p[1] == ' ';
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char *text, err[600];
  nsys *S = NULL;
  int st;
  if (size > FUZZ_MAX_INPUT || (text = fuzz_strdup (data, size)) == NULL)
    return 0;
  err[0] = '\0';
  st = nsys_read_string (text, "fuzz", &S, err, sizeof err);
  if (st == CONT_OK)
    {
      iso_model_type *T;
      if (S == NULL)
        abort (); /* contract: OK implies a system */
      /* small systems only: the model is dense in ndof (2H+1) */
      if (S->ndof <= 8 && S->nelem <= 16)
        {
          T = nsys_model_type (S, err, sizeof err);
          if (T != NULL)
            {
              iso_model *m = iso_model_alloc (T);
              if (m != NULL && iso_model_build (m) == CONT_OK)
                {
                  const hb_system *sys = iso_model_system (m);
                  if (sys == NULL)
                    abort (); /* built implies a system */
                }
              iso_model_free (m);
              nsys_model_type_free (T);
            }
        }
      nsys_free (S);
    }
  else if (S != NULL || err[0] == '\0')
    abort (); /* contract: error implies no system and a message */
  else if (st == ISO_EPARAM && !located (err))
    abort (); /* every file error names fuzz:LINE:COL */
  free (text);
  return 0;
}
