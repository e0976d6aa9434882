/* tests/t_orbit.c -- the periodic solutions at one frequency and their
 * reconstruction (iso_orbit_find, iso_orbit_time_of):
 *   - Duffing zeta = 0.05, F = 0.3, Omega = 1.5, H = 1: three solutions,
 *     their amplitudes the three roots A of the closed form F(A) = F
 *     (bisection), the middle one unstable; the time history is a1 cos +
 *     b1 sin, the nonlinear force beta q^3 at every sample and the velocity
 *     Omega dq/dtheta;
 *   - a Jenkins element (kt = 2, Fs = 0.1) beside a unit spring, forced:
 *     the area of the loop of its force over q is the energy it dissipates,
 *     4 Fs (A - Fs / kt) at H = 1 (amplitude A), to 1e-4 relative. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso.h"
#include "iso_cont.h"
#include "iso_io.h"
#include "nsys.h"
#include "tap.h"

static double
f_of_a (double A)
{
  double u = 1 - 2.25 + 0.75 * A * A;
  return A * sqrt (u * u + 4 * 0.05 * 0.05 * 2.25);
}

/* The root of F(A) = 0.3 in [lo, hi] by bisection. */
static double
root (double lo, double hi)
{
  int i;
  for (i = 0; i < 200; i++)
    {
      double mid = 0.5 * (lo + hi);
      if ((f_of_a (mid) - 0.3) * (f_of_a (lo) - 0.3) <= 0)
        hi = mid;
      else
        lo = mid;
    }
  return 0.5 * (lo + hi);
}

static void
check_duffing (void)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_frf_params P = iso_frf_params_default ();
  iso_orbit_set *s = NULL;
  iso_orbit_time *o = NULL;
  /* F(A) rises to the fold at A = 0.7535, falls to A = 1.2863, rises */
  double want[3], ef = 0, eq = 0;
  size_t k, j;
  int st;
  want[0] = root (0.0, 0.7534);
  want[1] = root (0.7536, 1.2862);
  want[2] = root (1.2864, 3.0);
  iso_model_set (m, "zeta", 0.05);
  iso_model_set (m, "F", 0.3);
  iso_model_build (m);
  P.nh = 1;
  P.omega_start = 0.5;
  P.omega_end = 3.0;
  st = iso_orbit_find (m, &P, 1.5, &s);
  tap_ok (st == CONT_OK && s && s->nsol == 3, "three solutions at Omega = "
          "1.5 (got %zu)", s ? s->nsol : 0);
  for (k = 0; s && k < s->nsol && k < 3; k++)
    tap_close (s->A1[k], want[k], 1e-8, "solution %zu: A1 = closed-form "
               "root %.9f", k, want[k]);
  if (s && s->nsol == 3)
    tap_ok (s->stable[0] == 1 && s->stable[1] == 0 && s->stable[2] == 1,
            "lower and upper stable, middle unstable");
  if (s && s->nsol > 0
      && iso_orbit_time_of (m, s, s->nsol - 1, 64, &o) == CONT_OK)
    {
      const double *X = s->X + (s->nsol - 1) * s->n;
      for (j = 0; j < o->nt; j++)
        {
          double th = o->theta[j], q = X[0] * cos (th) + X[1] * sin (th);
          double v = 1.5 * (-X[0] * sin (th) + X[1] * cos (th));
          eq = fmax (eq, fmax (fabs (o->q[j] - q), fabs (o->v[j] - v)));
          ef = fmax (ef, fabs (o->f[j] - q * q * q));
        }
      tap_ok (eq < 1e-12, "q, v = the series and its derivative (max error "
              "%.2g)", eq);
      tap_ok (ef < 1e-12, "nonlinear force beta q^3 (max error %.2g)", ef);
      tap_close (o->t[o->nt / 2], M_PI / 1.5, 1e-12, "t = theta / Omega");
    }
  else
    tap_ok (0, "time history of the upper solution");
  iso_orbit_time_free (o);
  iso_orbit_set_free (s);
  iso_model_free (m);
}

static const char *jenkins_json =
  "{\"dofs\": [\"x\"], \"M\": 1, \"C\": 0.02, \"K\": 1,"
  " \"elements\": [{\"type\": \"jenkins\", \"between\": [\"ground\", \"x\"],"
  " \"k\": 2, \"fs\": 0.1}],"
  " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 0.2, \"form\": \"cos\"}],"
  " \"output\": \"x\", \"harmonics\": \"odd\"}";

static void
check_jenkins (void)
{
  char err[512];
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *m = NULL;
  iso_frf_params P = iso_frf_params_default ();
  iso_orbit_set *s = NULL;
  iso_orbit_time *o = NULL;
  double area = 0, A, W;
  size_t j;
  if (nsys_read_string (jenkins_json, "jenkins", &S, err, sizeof err)
      == CONT_OK)
    T = nsys_model_type (S, err, sizeof err);
  m = T ? iso_model_alloc (T) : NULL;
  tap_ok (m && iso_model_build (m) == CONT_OK, "forced Jenkins system");
  if (m == NULL)
    return;
  P.nh = 1;
  P.nt = 256;
  P.omega_start = 0.5;
  P.omega_end = 3.0;
  iso_orbit_find (m, &P, 1.2, &s);
  tap_ok (s && s->nsol >= 1, "a solution at Omega = 1.2");
  if (s && s->nsol >= 1
      && iso_orbit_time_of (m, s, s->nsol - 1, 4096, &o) == CONT_OK)
    {
      const double *X = s->X + (s->nsol - 1) * s->n;
      A = hypot (X[0], X[1]);
      for (j = 0; j < o->nt; j++)
        {
          size_t k = (j + 1) % o->nt;
          area += 0.5 * (o->f[j] + o->f[k]) * (o->q[k] - o->q[j]);
        }
      W = 4 * 0.1 * (A - 0.05);
      tap_ok (A > 0.05, "the joint slips (A = %.4g > Fs / kt)", A);
      tap_close (fabs (area) / W, 1.0, 1e-4, "loop area = 4 Fs (A - Fs / kt)"
                 " = %.6g (got %.6g)", W, fabs (area));
    }
  else
    tap_ok (0, "Jenkins time history");
  iso_orbit_time_free (o);
  iso_orbit_set_free (s);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
}

int
main (void)
{
  check_duffing ();
  check_jenkins ();
  return tap_done ();
}
