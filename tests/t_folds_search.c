/* tests/t_folds_search.c -- fold maps whose start FRF has no fold: the
 * search of the range (doc/methods.md, "Fold maps: the search for
 * folds"), the default start, and an empty map that says why.
 *
 * The case: QZS (delta 2, gamma 1, xi 0.015), folds in Zhat over
 * [0.025, 0.06] from the model's Zhat = 0.03, where the FRF has no fold;
 * the jump region is born inside the range, at a cusp near 0.0327.  The
 * reference is independent of the fold continuation: the fold count of
 * plain FRF traces just below and above the cusp found (none below,
 * two above), and at 0.032 / 0.034.  The same map of the QZS system file
 * (examples/systems/qzs_sdof.json) must find the same cusp. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "iso.h"
#include "iso_frf.h"
#include "iso_io.h"
#include "iso_map.h"
#include "nsys.h"
#include "fixtures.h"
#include "tap.h"

#ifndef SYSTEM_EXAMPLES
#define SYSTEM_EXAMPLES "examples/systems"
#endif

/* Options as isocont folds: H = 1, start FRF over Omega 0.01..3. */
static iso_map_folds_params
folds_params (void)
{
  iso_map_folds_params P = iso_map_folds_params_default ();
  P.map.omega_start = 0.01;
  P.map.omega_end = 3.0;
  P.map.nh = 1;
  return P;
}

/* Folds of the FRF of m at Zhat = z (H = 1, Omega 0.01..3); -1 on
 * failure. */
static int
frf_folds (const iso_model *m, double z)
{
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  double *p = malloc (iso_model_np (m) * sizeof *p);
  iso_frf *f;
  int st, nf = -1;
  par.nh = 1;
  par.omega_start = 0.01;
  par.omega_end = 3.0;
  par.stability = ISO_FRF_STAB_NONE;
  f = iso_frf_alloc (m, &par, &st);
  memcpy (p, iso_model_p (m), iso_model_np (m) * sizeof *p);
  p[iso_model_pindex (m, "Zhat")] = z;
  if (f && iso_frf_trace (f, p, NULL, NULL, NULL, &r) == CONT_OK)
    nf = (int) r->nfolds;
  iso_frf_result_free (r);
  iso_frf_free (f);
  free (p);
  return nf;
}

/* The cusp of r (its first), NaN if none. */
static double
cusp_of (const iso_map_folds_result *r)
{
  return (r && r->ncusps > 0) ? r->cusps[0].param : NAN;
}

static double
check_case (void)
{
  const char *s[] = { "delta=2", "gamma=1", "xi=0.015" };
  iso_map_folds_params P = folds_params ();
  iso_map_folds_result *r = NULL;
  int st;
  iso_model *m = fx_model ("qzs", NULL, s, 3, &st);
  double zc;
  st = iso_map_folds (m, "Zhat", 0.025, 0.06, NAN, &P, &r);
  zc = cusp_of (r);
  tap_ok (st == CONT_OK && r->qstart == 0.03 && r->nfolds_start == 0
              && r->nscan > 1 && isfinite (r->qtrace) && r->nfolds_trace == 2
              && r->ncurves >= 1,
          "start Zhat = %g has no fold; searched %zu values, traced from "
          "%g (%zu folds), %zu curve(s): %s", r ? r->qstart : NAN,
          r ? r->nscan : 0, r ? r->qtrace : NAN, r ? r->nfolds_trace : 0,
          r ? r->ncurves : 0, r ? r->note : "");
  tap_ok (r && r->ncusps == 1 && fabs (zc - 0.0327) < 3e-4,
          "the cusp is found inside the range: Zhat = %.8f (~0.0327)", zc);
  tap_ok (frf_folds (m, 0.032) == 0 && frf_folds (m, 0.034) == 2,
          "FRF fold counts: none at Zhat = 0.032, two at 0.034");
  tap_ok (isfinite (zc) && frf_folds (m, zc - 2e-5) == 0
              && frf_folds (m, zc + 2e-5) == 2,
          "FRF fold counts on both sides of the cusp %.6f (+- 2e-5): 0 and 2",
          zc);
  iso_map_folds_free (r);

  /* the range below the cusp: nothing anywhere, said so */
  r = NULL;
  st = iso_map_folds (m, "Zhat", 0.025, 0.032, NAN, &P, &r);
  tap_ok (st == CONT_OK && r->ncurves == 0 && r->ncusps == 0
              && r->nscan == 18 && !isfinite (r->qtrace)
              && strstr (r->note, "no fold at any of the 18 values"),
          "below the cusp: empty map, %zu values scanned: \"%s\"",
          r ? r->nscan : 0, r ? r->note : "");
  if (r && r->nscan == 18)
    {
      size_t i, bad = 0;
      for (i = 0; i < r->nscan; i++)
        bad += r->scan_nfolds[i] != 0
               || (i > 0 && !(r->scan_param[i] > r->scan_param[i - 1]));
      tap_ok (bad == 0 && r->scan_param[0] == 0.025
                  && r->scan_param[17] == 0.032,
              "the scan lists the values in order, ends included, all "
              "without folds");
    }
  iso_map_folds_free (r);

  /* the model's Zhat = 0.03 outside the range: the start is its middle */
  r = NULL;
  st = iso_map_folds (m, "Zhat", 0.035, 0.06, NAN, &P, &r);
  tap_ok (st == CONT_OK && fabs (r->qstart - 0.0475) < 1e-15
              && r->nfolds_start == 2 && r->nscan == 0 && r->note[0] == '\0',
          "default start inside the range (%g, the middle), folds there: "
          "no search", r ? r->qstart : NAN);
  iso_map_folds_free (r);
  iso_model_free (m);
  return zc;
}

/* The same map of the system file of the QZS isolator. */
static void
check_system (double zc)
{
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *m = NULL;
  iso_map_folds_params P = folds_params ();
  iso_map_folds_result *r = NULL;
  char err[256] = "";
  int st = nsys_read_file (SYSTEM_EXAMPLES "/qzs_sdof.json", &S, err,
                           sizeof err);
  if (st == CONT_OK && (T = nsys_model_type (S, err, sizeof err)) != NULL
      && (m = iso_model_alloc (T)) != NULL && iso_model_build (m) == CONT_OK)
    st = iso_map_folds (m, "Zhat", 0.025, 0.06, NAN, &P, &r);
  else
    st = CONT_EINVAL;
  tap_ok (st == CONT_OK && r && r->nfolds_start == 0 && r->ncusps == 1
              && fabs (cusp_of (r) - zc) < 1e-6,
          "system file qzs_sdof.json: cusp Zhat = %.8f = the built-in "
          "model's %.8f (%s)", cusp_of (r), zc, r ? r->note : err);
  iso_map_folds_free (r);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
}

int
main (void)
{
  check_system (check_case ());
  return tap_done ();
}
