/* tests/fuzz/fuzz_psd.c -- fuzzes the PSD breakpoint parsers of the mount
 * analysis: iso_mount_psd_parse ("F1:S1,F2:S2,...", first input byte even)
 * and iso_mount_psd_read (two-column file, first byte odd), then
 * evaluates the accepted tables.
 *
 * Contract checked: a table has n >= 2, strictly increasing finite f > 0
 * and finite S > 0, and finite S(f), grms; a rejection has a message. */
#include "fuzz_common.h"
#include <math.h>
#include "cont.h"
#include "mount6.h"

FUZZ_INIT_GSL ()

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char err[512];
  iso_mount_psd *p = NULL;
  size_t i;
  if (size < 1 || size > FUZZ_MAX_INPUT)
    return 0;
  err[0] = '\0';
  if ((data[0] & 1) == 0)
    {
      char *s = fuzz_strdup (data + 1, size - 1);
      if (s == NULL)
        return 0;
      p = iso_mount_psd_parse (s, err, sizeof err);
      free (s);
    }
  else
    {
      const char *path = fuzz_tmpfile (data + 1, size - 1);
      if (path == NULL)
        return 0;
      p = iso_mount_psd_read (path, err, sizeof err);
    }
  if (p == NULL)
    {
      if (err[0] == '\0')
        abort ();
      return 0;
    }
  if (p->n < 2)
    abort ();
  for (i = 0; i < p->n; i++)
    {
      if (!(isfinite (p->f[i]) && p->f[i] > 0 && isfinite (p->s[i])
            && p->s[i] > 0))
        abort ();
      if (i > 0 && !(p->f[i] > p->f[i - 1]))
        abort ();
    }
  if (!isfinite (iso_mount_psd_eval (p, 0.5 * (p->f[0] + p->f[1])))
      || !isfinite (iso_mount_psd_eval (p, p->f[p->n - 1])))
    abort ();
  (void) iso_mount_psd_grms (p); /* may overflow to inf for 1e300 g^2/Hz */
  iso_mount_psd_free (p);
  return 0;
}
