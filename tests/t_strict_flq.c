/* tests/t_strict_flq.c -- the Floquet engine refuses non-finite matrices
 * before LAPACK: Hill's method with an inf entry in J, D1 or D2, and with
 * finite matrices whose D2^-1 [J D1] overflows (a subnormal mass, D2 =
 * 1e-310 I), returns CONT_ENAN instead of handing inf to dgeev (which
 * then wrote out of bounds).  The control, D2 = I, gives the exponents of
 * u'' + 0.02 u' + u = 0: Re lambda = -0.01. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "tap.h"

#define NH 2
#define NF (2 * NH + 1)

/* J = I, D1 = 0.02 I, D2 = m2 I (each harmonic block uncoupled). */
static void
fill (double J[], double D1[], double D2[], double m2)
{
  size_t i;
  memset (J, 0, NF * NF * sizeof (double));
  memset (D1, 0, NF * NF * sizeof (double));
  memset (D2, 0, NF * NF * sizeof (double));
  for (i = 0; i < NF; i++)
    {
      J[i * NF + i] = 1.0;
      D1[i * NF + i] = 0.02;
      D2[i * NF + i] = m2;
    }
}

int
main (void)
{
  double J[NF * NF], D1[NF * NF], D2[NF * NF];
  flq_workspace *w = flq_workspace_alloc (1, NH, NULL);
  hb_plan *hp = hb_plan_alloc (1, NH, 0, HB_ALL, NULL);
  flq_result res;
  unsigned methods[3] = { FLQ_IMAG, FLQ_VECTOR, FLQ_BOTH };
  size_t k;
  int st;

  tap_ok (w != NULL && hp != NULL, "workspace and plan");
  if (w == NULL || hp == NULL)
    return tap_done ();
  for (k = 0; k < 3; k++)
    {
      fill (J, D1, D2, 1.0);
      st = flq_hill (w, hp, J, D1, D2, 1.3, methods[k], 1e-9, &res);
      tap_ok (st == CONT_OK && res.nexp == 2 && fabs (res.max_re + 0.01) < 1e-9,
              "method %u: D2 = I gives Re lambda = -0.01 (status %d, max_re "
              "%.12g)", methods[k], st, st == CONT_OK ? res.max_re : NAN);

      fill (J, D1, D2, 1e-310);
      st = flq_hill (w, hp, J, D1, D2, 1.3, methods[k], 1e-9, &res);
      tap_ok (st == CONT_ENAN, "method %u: D2 = 1e-310 I (D2^-1 J overflows) "
              "-> CONT_ENAN before dgeev (status %d)", methods[k], st);

      fill (J, D1, D2, 1.0);
      J[NF + 1] = INFINITY;
      st = flq_hill (w, hp, J, D1, D2, 1.3, methods[k], 1e-9, &res);
      tap_ok (st == CONT_ENAN, "method %u: inf in J -> CONT_ENAN (status %d)",
              methods[k], st);

      fill (J, D1, D2, 1.0);
      D2[0] = NAN;
      st = flq_hill (w, hp, J, D1, D2, 1.3, methods[k], 1e-9, &res);
      tap_ok (st == CONT_ENAN, "method %u: NaN in D2 -> CONT_ENAN (status %d)",
              methods[k], st);

      /* the workspace is still usable after a refusal */
      fill (J, D1, D2, 1.0);
      st = flq_hill (w, hp, J, D1, D2, 1.3, methods[k], 1e-9, &res);
      tap_ok (st == CONT_OK && fabs (res.max_re + 0.01) < 1e-9,
              "method %u: the workspace works again after the refusals",
              methods[k]);
    }
  hb_plan_free (hp);
  flq_workspace_free (w);
  return tap_done ();
}
