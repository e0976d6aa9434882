/* tests/t_nsys_scale.c -- nsys_scales_get and nsys_hyst_nt (doc/systems.md,
 * "Automatic continuation scaling") against closed forms: the reference
 * displacement of a force-excited one-DOF oscillator is 10 |F / (k - w0^2 m
 * + i w0 c)|, that of a base-excited one 10 |Z|; the natural frequencies
 * of the two-mass chain of examples/systems/two_mass_jenkins_si.json with
 * the joint stuck are the roots of det(K + kJ - w^2 M) = 0; the sample
 * count is the next power of two >= 16 H (at least 64, the file's nt_min a
 * floor), 0 without hysteresis; bad ranges are refused.  TAP. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include "tap.h"
#include "iso_io.h"
#include "nsys.h"

static nsys *
rd (const char *text)
{
  nsys *S = NULL;
  char err[512];
  if (nsys_read_string (text, "t", &S, err, sizeof err) != CONT_OK)
    printf ("# %s\n", err);
  return S;
}

static const char *two_mass
    = "{\"dofs\": [\"x1\", \"x2\"], \"parameters\": {\"F\": 5, \"Fs\": 2},"
      " \"M\": [1, 0.5], \"K\": [[15000, -5000], [-5000, 5000]],"
      " \"C\": {\"rayleigh\": [0.5, 1e-4]},"
      " \"elements\": [{\"type\": \"jenkins\", \"between\": [\"x1\", \"x2\"],"
      " \"k\": 2000, \"fs\": \"Fs\"}],"
      " \"forcing\": [{\"dof\": \"x2\", \"amplitude\": \"F\"}],"
      " \"output\": \"x2\", \"harmonics\": \"odd\"}";

int
main (void)
{
  nsys_scales sc;
  double p[3] = { 0, 5, 2 }, want, b, c, wa, wb;
  nsys *S;
  int st;

  /* force-excited 1-DOF: m 2, c 0.3, k 800, F 3, range [10, 40] */
  S = rd ("{\"dofs\": 1, \"M\": 2, \"C\": 0.3, \"K\": 800,"
          " \"forcing\": [{\"dof\": \"x1\", \"amplitude\": 3}]}");
  st = nsys_scales_get (S, p, 10, 40, 7, &sc);
  want = 10 * 3 / cabs (800 - 100 * 2 + I * 10 * 0.3);
  tap_ok (st == CONT_OK && fabs (sc.xref - want) < 1e-12 * want,
          "1-DOF force: x_ref = 10 |F / (k - w0^2 m + i w0 c)| = %.12g "
          "(got %.12g)", want, sc.xref);
  tap_ok (fabs (sc.wref - 20) < 1e-12 && fabs (sc.fref - 2 * 400 * want)
          < 1e-9 * sc.fref && !sc.unit && sc.nt == 0,
          "1-DOF force: w_ref = sqrt(W0 W1) = 20, f_ref = m w^2 x, not unit, "
          "no samples (got %g, %g, %d, %zu)", sc.wref, sc.fref, sc.unit,
          sc.nt);
  tap_ok (sc.nmodes == 1 && fabs (sc.wn_min - 20) < 1e-12
          && sc.nmodes_in_range == 1,
          "1-DOF: natural frequency sqrt(k/m) = 20 in the range (got %g)",
          sc.wn_min);
  tap_ok (nsys_scales_get (S, p, 30, 30, 7, &sc) == CONT_EINVAL
          && nsys_scales_get (S, p, -1, 3, 7, &sc) == CONT_EINVAL
          && nsys_scales_get (S, p, 1, NAN, 7, &sc) == CONT_EINVAL
          && nsys_scales_get (NULL, p, 1, 3, 7, &sc) == CONT_EINVAL,
          "empty, negative or non-finite ranges, NULL system: CONT_EINVAL");
  st = nsys_scales_get (S, p, 0, 40, 7, &sc);
  want = 10 * 3 / cabs (800 - 400 * 2 + I * 20 * 0.3);
  tap_ok (st == CONT_OK && fabs (sc.wref - 20) < 1e-12
          && fabs (sc.xref - want) < 1e-12 * want,
          "W0 = 0: w_ref = W1 / 2, x_ref from the response there (%.6g)",
          sc.xref);
  nsys_free (S);

  /* base-excited, unit scales (the qzs example's form) */
  S = rd ("{\"dofs\": 1, \"parameters\": {\"Z\": 0.05}, \"M\": 1,"
          " \"K\": 1, \"C\": 0.03, \"base\": {\"amplitude\": \"Z\","
          " \"stiffness\": {\"x1\": 1}}}");
  p[1] = 0.05;
  st = nsys_scales_get (S, p, 0.5, 2, 3, &sc);
  tap_ok (st == CONT_OK && fabs (sc.xref - 0.5) < 1e-15 && sc.unit,
          "base-excited: x_ref = 10 Z = 0.5, unit scales (got %g, %d)",
          sc.xref, sc.unit);
  p[1] = 0;
  tap_ok (nsys_scales_get (S, p, 0.5, 2, 3, &sc) == ISO_EPARAM,
          "Z = 0: no displacement scale, ISO_EPARAM");
  nsys_free (S);

  /* the two-mass Jenkins chain */
  S = rd (two_mass);
  p[1] = 5;
  p[2] = 2;
  st = nsys_scales_get (S, p, 30, 250, 7, &sc);
  /* det([[17000 - l, -7000], [-7000, 7000 - 0.5 l]]) = 0:
   * 0.5 l^2 - 15500 l + 7e7 = 0 */
  b = 15500 / 0.5;
  c = 7e7 / 0.5;
  wa = sqrt ((b - sqrt (b * b - 4 * c)) / 2);
  wb = sqrt ((b + sqrt (b * b - 4 * c)) / 2);
  tap_ok (st == CONT_OK && sc.nmodes == 2
          && fabs (sc.wn_min - wa) < 1e-9 * wa
          && fabs (sc.wn_max - wb) < 1e-9 * wb && sc.nmodes_in_range == 2,
          "two masses, joint stuck: natural frequencies %.10g, %.10g (got "
          "%.10g, %.10g)", wa, wb, sc.wn_min, sc.wn_max);
  tap_ok (sc.nt == 128 && nsys_hyst_nt (S, 3) == 64
          && nsys_hyst_nt (S, 15) == 256 && nsys_hyst_nt (S, 100) == 1024,
          "Jenkins samples: H 7 -> 128, H 3 -> 64, H 15 -> 256, H 100 -> "
          "the 2-DOF cap 1024 (got %zu)", sc.nt);
  tap_ok (!sc.unit && sc.wref > 86 && sc.wref < 87,
          "SI chain: not unit scales, w_ref = sqrt(30 250) (got %g)",
          sc.wref);
  tap_ok (nsys_scales_get (S, p, 300, 400, 7, &sc) == CONT_OK
          && sc.nmodes_in_range == 0,
          "range [300, 400]: no natural frequency inside");
  S->nt_min = 512;
  tap_ok (nsys_hyst_nt (S, 7) == 512, "the file's nt_min is a floor");
  nsys_free (S);
  return tap_done ();
}
