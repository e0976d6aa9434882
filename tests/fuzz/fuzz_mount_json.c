/* tests/fuzz/fuzz_mount_json.c -- fuzzes the six-DOF mount JSON reader
 * (iso_mount_read_string) and, for accepted models, the modal and static
 * analyses (whose inputs the reader has validated).
 *
 * Contract checked: either CONT_OK with a model, or an error code with a
 * non-empty message and *out == NULL; never a crash, leak or UB. */
#include "fuzz_common.h"
#include <math.h>
#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"

FUZZ_INIT_GSL ()

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char *text, err[512];
  iso_mount *m = NULL;
  int st;
  if (size > FUZZ_MAX_INPUT || (text = fuzz_strdup (data, size)) == NULL)
    return 0;
  err[0] = '\0';
  st = iso_mount_read_string (text, "fuzz", &m, err, sizeof err);
  if (st == CONT_OK)
    {
      iso_mount_modal modal;
      double q[6], accel[3] = { 0, 0, -1 }, qr[6], qi[6];
      size_t i;
      if (m == NULL)
        abort (); /* contract: OK implies a model */
      if (iso_mount_modal_solve (m, &modal) == CONT_OK)
        for (i = 0; i < 6; i++)
          if (!isfinite (modal.freq_hz[i]))
            abort (); /* a validated model must give finite modes */
      (void) iso_mount_static (m, accel, q);
      (void) iso_mount_transmissibility (m, ISO_MOUNT_Z, 10.0,
                                         ISO_MOUNT_HYSTERETIC, NULL, qr, qi);
      iso_mount_free (m);
    }
  else if (m != NULL || err[0] == '\0')
    abort (); /* contract: error implies no model and a message */
  free (text);
  return 0;
}
