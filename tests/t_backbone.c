/* tests/t_backbone.c -- backbone curves and nonlinear modes
 * (iso_backbone_run):
 *   - the undamped Duffing oscillator x'' + x + beta x^3 = 0, beta = 1 and
 *     beta = -0.2, H = 15: the frequency at the maximum displacement X0
 *     equals the exact 2 pi / T, T = 4 K(m) / sqrt(1 + beta X0^2), m =
 *     beta X0^2 / (2 (1 + beta X0^2)) (complete elliptic integral; for m < 0
 *     K(m) = K(m / (m - 1)) / sqrt(1 - m)), to 1e-8, with xi = 0;
 *   - damped Duffing, zeta = 0.02: the modal damping ratio xi / (2 Omega)
 *     equals zeta Omega_lin / Omega... exactly zeta / Omega (C = 2 zeta, M =
 *     1), to 1e-9;
 *   - a Jenkins element (stiffness kt, slip force Fs) to ground beside a
 *     unit spring, H = 1 (a system file): Omega^2 = 1 + c1 / A and xi =
 *     (4 Fs / pi) (1 - x_y / A) / (Omega A), x_y = Fs / kt, c1 = (kt A /
 *     pi) (b - sin(2 b) / 2), cos b = 1 - 2 x_y / A: the describing
 *     function of the elastoplastic element, to 1e-6. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_sf_ellint.h>
#include "iso.h"
#include "iso_cont.h"
#include "iso_io.h"
#include "nsys.h"
#include "tap.h"

static double
kcomp_m (double m)
{
  if (m >= 0)
    return gsl_sf_ellint_Kcomp (sqrt (m), GSL_PREC_DOUBLE);
  return gsl_sf_ellint_Kcomp (sqrt (m / (m - 1)), GSL_PREC_DOUBLE)
         / sqrt (1 - m);
}

static double
exact_omega (double beta, double X0)
{
  double g = 1 + beta * X0 * X0, m = beta * X0 * X0 / (2 * g);
  return M_PI * sqrt (g) / (2 * kcomp_m (m));
}

static void
check_duffing (double beta, double a1)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_backbone_params P = iso_backbone_params_default ();
  iso_backbone_result *r = NULL;
  double emax = 0, ximax = 0;
  size_t i;
  int st;
  iso_model_set (m, "zeta", 0.0);
  iso_model_set (m, "beta", beta);
  iso_model_build (m);
  P.nh = 15;
  P.a0 = 0.01;
  P.a1 = a1;
  st = iso_backbone_run (m, &P, &r);
  tap_ok (st == CONT_OK && r, "beta = %g: backbone to %g (%s)", beta, a1,
          r ? r->message : "");
  if (r)
    {
      for (i = 0; i < r->npoints; i++)
        {
          emax = fmax (emax, fabs (r->Omega[i]
                                   - exact_omega (beta, r->xmax[i])));
          ximax = fmax (ximax, fabs (r->xi[i]));
        }
      tap_ok (emax < 1e-8, "beta = %g: Omega(X0) = exact elliptic frequency "
              "at %zu points (max error %.2g)", beta, r->npoints, emax);
      tap_ok (ximax < 1e-10, "beta = %g: conservative, xi = 0 (max %.2g)",
              beta, ximax);
      tap_ok (r->npoints > 5 && r->xmax[r->npoints - 1] > 0.9 * a1,
              "beta = %g: amplitudes up to %.3g", beta,
              r->xmax[r->npoints - 1]);
      tap_close (r->omega_lin, 1.0, 1e-12, "linearised frequency 1");
    }
  iso_backbone_result_free (r);
  iso_model_free (m);
}

static void
check_damped (void)
{
  iso_model *m = iso_model_alloc (iso_model_lookup ("duffing"));
  iso_backbone_params P = iso_backbone_params_default ();
  iso_backbone_result *r = NULL;
  double e = 0;
  size_t i;
  iso_model_set (m, "zeta", 0.02);
  iso_model_build (m);
  P.a1 = 1.0;
  iso_backbone_run (m, &P, &r);
  tap_ok (r && r->status == CONT_OK, "damped Duffing backbone");
  for (i = 0; r && i < r->npoints; i++)
    e = fmax (e, fabs (r->damping_ratio[i] - 0.02 / r->Omega[i]));
  tap_ok (r && e < 1e-9, "D = xi / (2 Omega) = zeta / Omega (max error %.2g)",
          e);
  iso_backbone_result_free (r);
  iso_model_free (m);
}

static const char *jenkins_json =
  "{\"dofs\": [\"x\"], \"M\": 1, \"C\": 0, \"K\": 1,"
  " \"elements\": [{\"type\": \"jenkins\", \"between\": [\"ground\", \"x\"],"
  " \"k\": 2, \"fs\": 0.1}],"
  " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 0.1, \"form\": \"cos\"}],"
  " \"output\": \"x\", \"harmonics\": \"odd\"}";

static void
check_jenkins (void)
{
  char err[512];
  nsys *S = NULL;
  iso_model_type *T = NULL;
  iso_model *m;
  int rs = nsys_read_string (jenkins_json, "jenkins", &S, err, sizeof err);
  if (rs == CONT_OK)
    T = nsys_model_type (S, err, sizeof err);
  m = T ? iso_model_alloc (T) : NULL;
  iso_backbone_params P = iso_backbone_params_default ();
  iso_backbone_result *r = NULL;
  double kt = 2, Fs = 0.1, xy = Fs / kt, ew = 0, ex = 0;
  size_t i;
  tap_ok (m != NULL && iso_model_build (m) == CONT_OK, "Jenkins system (%s)",
          m ? "" : err);
  if (m == NULL)
    return;
  P.nh = 1;
  P.nt = 512;
  P.a0 = 0.01;
  P.a1 = 2.0;
  iso_backbone_run (m, &P, &r);
  tap_ok (r && r->status == CONT_OK, "Jenkins backbone (%s)",
          r ? r->message : "");
  tap_close (r ? r->omega_lin : NAN, sqrt (1 + kt), 1e-9,
             "stuck linearised frequency sqrt(1 + kt)");
  for (i = 0; r && i < r->npoints; i++)
    {
      double A = r->amp[i], w2, xi, b;
      if (A <= xy)
        {
          w2 = 1 + kt;
          xi = 0;
        }
      else
        {
          b = acos (1 - 2 * xy / A);
          w2 = 1 + kt * (b - sin (2 * b) / 2) / M_PI;
          xi = (4 * Fs / M_PI) * (1 - xy / A) / (sqrt (w2) * A);
        }
      ew = fmax (ew, fabs (r->Omega[i] - sqrt (w2)));
      ex = fmax (ex, fabs (r->damping_ratio[i] - xi / (2 * sqrt (w2))));
    }
  tap_ok (r && r->npoints > 10 && r->amp[r->npoints - 1] > 1.9,
          "Jenkins: %zu points up to amplitude 2", r ? r->npoints : 0);
  tap_ok (ew < 1e-6, "H = 1: Omega = describing-function frequency (max "
          "error %.2g)", ew);
  tap_ok (ex < 1e-6, "H = 1: damping ratio = describing-function value (max "
          "error %.2g)", ex);
  iso_backbone_result_free (r);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
}

int
main (void)
{
  check_duffing (1.0, 1.5);
  check_duffing (-0.2, 1.2);
  check_damped ();
  check_jenkins ();
  return tap_done ();
}
