/* tests/t_friction_aft.c -- the dry-friction element library (elements.h):
 * yield deflection, hysteretic AFT against the closed-form describing
 * functions, exact dense Jacobian against finite differences, the HSLDS
 * describing function against direct quadrature, and the hybrid stick/slip
 * integrator against the linear closed form (a slider that never slips). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tap.h"
#include "cont.h"
#include "hb.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* First-harmonic coefficients (psi = theta + phi frame) of the AFT force
 * for u = U sin(theta + phi), projected by the trapezoidal DFT. */
static void
aft_PQ (const fric_elem *el, size_t nt, double U, double phi, int corr,
        double *P, double *Q)
{
  double *u = malloc (3 * nt * sizeof *u), *ud = u + nt, *f = ud + nt;
  double p = 0, q = 0;
  size_t j;
  for (j = 0; j < nt; j++)
    {
      double th = 2 * M_PI * j / nt;
      u[j] = U * sin (th + phi);
      ud[j] = U * cos (th + phi);
    }
  fric_aft (el, nt, u, ud, 1.0, corr, f, NULL, NULL, NULL, NULL);
  for (j = 0; j < nt; j++)
    {
      double th = 2 * M_PI * j / nt;
      p += f[j] * sin (th + phi);
      q += f[j] * cos (th + phi);
    }
  *P = 2 * p / nt;
  *Q = 2 * q / nt;
  free (u);
}

/* max |analytic - central FD| of the dense AFT Jacobian for a
 * multi-harmonic signal; the samples u_l, ud_l are perturbed one by one. */
static double
aft_jac_err (const fric_elem *el, size_t nt, double A, double scale)
{
  double *u = malloc (5 * nt * sizeof *u), *ud = u + nt, *f = ud + nt;
  double *fp = f + nt, *fm = fp + nt;
  double *J = calloc (nt * nt, sizeof *J), *Jd = calloc (nt * nt, sizeof *Jd);
  double h = 1e-7, err = 0;
  size_t j, l;
  for (j = 0; j < nt; j++)
    {
      double th = 2 * M_PI * j / nt;
      u[j] = A * sin (th + 0.3) + 0.3 * A * cos (3 * th)
             + 0.1 * A * sin (5 * th + 1) + 0.01 * A;
      ud[j] = (A * cos (th + 0.3) - 0.9 * A * sin (3 * th)
               + 0.5 * A * cos (5 * th + 1)) / scale;
    }
  fric_aft (el, nt, u, ud, scale, 1, f, J, Jd, NULL, NULL);
  for (l = 0; l < nt; l++)
    {
      int pass;
      for (pass = 0; pass < 2; pass++)
        {
          double *v = pass ? ud : u, s = v[l], *Jm = pass ? Jd : J;
          v[l] = s + h;
          fric_aft (el, nt, u, ud, scale, 1, fp, NULL, NULL, NULL, NULL);
          v[l] = s - h;
          fric_aft (el, nt, u, ud, scale, 1, fm, NULL, NULL, NULL, NULL);
          v[l] = s;
          for (j = 0; j < nt; j++)
            {
              double d = (fp[j] - fm[j]) / (2 * h);
              double e = fabs (d - Jm[j * nt + l]);
              if (e > err)
                err = e;
            }
        }
    }
  free (u);
  free (J);
  free (Jd);
  return err;
}

/* The Taylor law by the binomial recurrence b_j = b_{j-1} (-(2j-1)/(2j))
 * (the form the models used before the shared table), for comparison. */
static double
taylor_ref (double lin, double gam, double del, int n, double u, double *dg)
{
  double b[ELEM_TAYLOR_MAX / 2 + 1], u2 = u * u, sm = 0.0, ds = 0.0;
  int j, J = (n - 1) / 2;
  b[0] = 1.0;
  for (j = 1; j <= J; j++)
    b[j] = b[j - 1] * (-(2.0 * j - 1.0) / (2.0 * j));
  for (j = J; j >= 1; j--)
    {
      sm = sm * u2 + b[j];
      ds = ds * u2 + (2.0 * j + 1.0) * b[j];
    }
  *dg = lin + gam * (1.0 - del) - gam * del * ds * u2;
  return lin * u + gam * (1.0 - del) * u - gam * del * sm * u2 * u;
}

static void
smooth_laws (void)
{
  static const double us[] = { -0.7, -0.05, 0.0, 0.3, 0.9 };
  elem_gl gl;
  double g, dg, gr, dgr, h = 1e-6, s2 = 0, s94 = 0;
  int n, i, same = 1, k;
  for (n = 1; n <= ELEM_TAYLOR_MAX; n += 2)
    for (i = 0; i < 5; i++)
      for (k = 0; k < 2; k++)
        {
          g = elem_hslds (k, 0.9, 1.875, n, us[i], &dg);
          gr = taylor_ref (k, 0.9, 1.875, n, us[i], &dgr);
          same = same && g == gr && dg == dgr;
        }
  tap_ok (same, "HSLDS Taylor orders 1..%d = the binomial recurrence, "
          "to the last bit", ELEM_TAYLOR_MAX);
  g = elem_hslds (1.0, 0.9, 1.875, 0, 0.6, &dg);
  tap_close (g, 0.6 + 0.9 * (1 - 1.875 / sqrt (1.36)) * 0.6, 1e-15,
             "HSLDS exact law with the vertical spring");
  tap_close (dg, (elem_hslds (1.0, 0.9, 1.875, 0, 0.6 + h, &gr)
                  - elem_hslds (1.0, 0.9, 1.875, 0, 0.6 - h, &gr)) / (2 * h),
             1e-8, "HSLDS exact stiffness = FD");
  g = elem_hslds (0.0, 0.9, 1.875, 7, 0.1, &dg);
  gr = elem_hslds (0.0, 0.9, 1.875, 0, 0.1, &dgr);
  tap_ok (fabs (g - gr) < 1e-9 && fabs (dg - dgr) < 1e-7,
          "Taylor order 7 = exact law at u = 0.1 (%.1e, %.1e)", g - gr,
          dg - dgr);
  {
    double dfu, dfv, fp, fm, d;
    g = elem_geom_damper (0.3, 0.5, -1.2, &dfu, &dfv);
    fp = elem_geom_damper (0.3, 0.5 + h, -1.2, NULL, NULL);
    fm = elem_geom_damper (0.3, 0.5 - h, -1.2, NULL, NULL);
    tap_ok (fabs (g - 2 * 0.3 * 0.2 * -1.2) < 1e-15
                && fabs (dfu - (fp - fm) / (2 * h)) < 1e-8
                && fabs (dfv - 2 * 0.3 * 0.2) < 1e-15,
            "geometric damper f = 2 c u^2/(1 + u^2) v and derivatives");
    g = elem_poly_spring_term (2.0, 3, -1.5, &d);
    tap_ok (g == 2.0 * -3.375 && d == 2.0 * 3 * 2.25,
            "polynomial spring term c r^3");
    g = elem_poly_damper_term (2.0, 2, 1, -1.5, &d);
    tap_ok (g == -4.5 && d == 6.0, "signed damper term c |v| v");
    g = elem_poly_damper_term (2.0, 0, 1, -1.5, &d);
    tap_ok (g == -2.0 && d == 0.0, "signed damper term p = 0: c sgn(v)");
  }
  elem_gl_init (&gl);
  for (i = 0; i < ELEM_GL_N; i++)
    {
      s2 += gl.w[i];
      s94 += gl.w[i] * pow (gl.x[i], 2 * ELEM_GL_N - 2);
      same = same && (i == 0 || gl.x[i] > gl.x[i - 1]);
    }
  tap_ok (same && fabs (s2 - 2) < 1e-14
              && fabs (s94 - 2.0 / (2 * ELEM_GL_N - 1)) < 1e-14,
          "Gauss-Legendre: increasing nodes, exact for x^%d",
          2 * ELEM_GL_N - 2);
}

int
main (void)
{
  fric_elem ej, eq;
  double P, Q, P0, Q0, dP, dQ;
  elem_gl gl;
  elem_gl_init (&gl);
  smooth_laws ();

  /* ---- yield deflections ---- */
  tap_ok (fric_elem_init (&ej, FRIC_LINEAR, 0.1, 0, 0, 0.00625) == 0
          && fabs (ej.y - 0.0625) < 1e-15, "Jenkins yield y = Fs/kappa");
  tap_ok (fric_elem_init (&eq, FRIC_QZS, 0, 1.0, 2.0, 0.0125) == 0,
          "QZS element initialised");
  tap_close (fric_g (&eq, eq.y, NULL), 0.0125, 1e-15,
             "QZS yield: g(y) = Fs (y = %.6f)", eq.y);
  tap_ok (fric_elem_init (&eq, FRIC_QZS, 0, 2.0, 2.0, 0.0125) != 0,
          "bistable QZS element rejected");
  tap_ok (fric_elem_init (&eq, FRIC_LINEAR, 0.1, 0, 0, -1.0) != 0,
          "negative slip force rejected");
  tap_ok (fric_elem_init (&eq, FRIC_LINEAR, 0.1, 0, 0, NAN) != 0,
          "NaN slip force rejected");
  fric_elem_init (&eq, FRIC_QZS, 0, 1.0, 2.0, 0.0125);

  /* ---- AFT (nt = 1024, kink-corrected) vs describing functions ---- */
  {
    struct { fric_elem *el; double U; const char *what; } c[4];
    int i;
    c[0].el = &ej, c[0].U = 0.05, c[0].what = "Jenkins stuck";
    c[1].el = &ej, c[1].U = 0.2, c[1].what = "Jenkins stick-slip";
    c[2].el = &eq, c[2].U = 0.2, c[2].what = "QZS series stuck";
    c[3].el = &eq, c[3].U = 0.45, c[3].what = "QZS series stick-slip";
    for (i = 0; i < 4; i++)
      {
        fric_df (c[i].el, &gl, c[i].U, &P0, &Q0, NULL, NULL);
        aft_PQ (c[i].el, 1024, c[i].U, 0.37, 1, &P, &Q);
        tap_ok (fabs (P - P0) < 1e-9 && fabs (Q - Q0) < 1e-9,
                "H=1 AFT = describing function, %s: dP %.2e dQ %.2e",
                c[i].what, P - P0, Q - Q0);
      }
    /* the kink correction is what makes it exact */
    fric_df (&ej, &gl, 0.2, &P0, &Q0, NULL, NULL);
    aft_PQ (&ej, 256, 0.2, 0.37, 0, &P, &Q);
    {
      double e0 = fabs (P - P0) + fabs (Q - Q0);
      aft_PQ (&ej, 256, 0.2, 0.37, 1, &P, &Q);
      tap_ok (fabs (P - P0) + fabs (Q - Q0) < 0.05 * e0,
              "kink correction: error %.2e -> %.2e at nt = 256", e0,
              fabs (P - P0) + fabs (Q - Q0));
    }
  }

  /* ---- Elasto-plastic closed form (doc/errata.md) at U = 2y: th = pi/2 ---- */
  fric_df (&ej, &gl, 2 * ej.y, &P, &Q, NULL, NULL);
  tap_close (P, 0.1 * 2 * ej.y / M_PI * (M_PI / 2), 1e-15,
             "elasto-plastic P(2y) = k U / 2");
  tap_close (Q, 4 * 0.00625 / M_PI * 0.5, 1e-15,
             "elasto-plastic Q(2y) = 2 Fs / pi");

  /* ---- DF derivatives vs central differences ---- */
  {
    fric_elem *els[2];
    double Us[2][2] = { { 0.05, 0.2 }, { 0.2, 0.45 } };
    int i, k;
    els[0] = &ej, els[1] = &eq;
    for (i = 0; i < 2; i++)
      for (k = 0; k < 2; k++)
        {
          double U = Us[i][k], Pp, Pm, Qp, Qm, h = 1e-6;
          fric_df (els[i], &gl, U, NULL, NULL, &dP, &dQ);
          fric_df (els[i], &gl, U + h, &Pp, &Qp, NULL, NULL);
          fric_df (els[i], &gl, U - h, &Pm, &Qm, NULL, NULL);
          tap_ok (fabs (dP - (Pp - Pm) / (2 * h)) < 1e-7
                  && fabs (dQ - (Qp - Qm) / (2 * h)) < 1e-7,
                  "DF derivatives, element %d U = %g", i, U);
        }
  }

  /* ---- HSLDS describing function (elliptic) vs direct quadrature ---- */
  {
    double U, Pe, Pd = 0, dPe, Pp, Pm;
    int i, N = 20000;
    for (U = 0.03; U < 1.0; U *= 4.0)
      {
        hslds_df (0.9, 1.875, &gl, U, &Pe, &dPe);
        for (i = 0, Pd = 0; i < N; i++)
          {
            double ps = 2 * M_PI * (i + 0.5) / N, u = U * sin (ps);
            Pd += 0.9 * (1 - 1.875 / sqrt (u * u + 1)) * u * sin (ps);
          }
        Pd *= 2.0 / N;
        hslds_df (0.9, 1.875, &gl, U + 1e-5, &Pp, NULL);
        hslds_df (0.9, 1.875, &gl, U - 1e-5, &Pm, NULL);
        tap_ok (fabs (Pe - Pd) < 1e-13 && fabs (dPe - (Pp - Pm) / 2e-5) < 1e-7,
                "HSLDS DF (eq. 3-116, modulus argument) U = %g: P %.3e, "
                "dP %.3e", U, Pe - Pd, dPe - (Pp - Pm) / 2e-5);
      }
  }

  /* ---- exact dense Jacobian of the AFT ---- */
  tap_ok (aft_jac_err (&ej, 96, 0.2, 0.5) < 1e-6,
          "AFT dense Jacobian = FD, Jenkins element (%.2e)",
          aft_jac_err (&ej, 96, 0.2, 0.5));
  tap_ok (aft_jac_err (&eq, 96, 0.5, 2.0) < 1e-6,
          "AFT dense Jacobian = FD, QZS series element (%.2e)",
          aft_jac_err (&eq, 96, 0.5, 2.0));
  tap_ok (aft_jac_err (&eq, 96, 0.1, 2.0) < 1e-9,
          "AFT dense Jacobian = FD, fully stuck");

  /* ---- hybrid integrator: slider that never slips = linear system ---- */
  {
    fric_sys S;
    hb_plan *hp = hb_plan_alloc (1, 3, 64, HB_ODD, NULL);
    double y[3] = { 0, 0, 0 }, X[4], W = 0.7, k = 0.2125, xi = 0.02;
    double Z = 0.01, Ta, Tlin, num, den;
    size_t np = 0;
    int st;
    fric_td_params tp = fric_td_params_default ();
    memset (&S, 0, sizeof S);
    S.xi = xi, S.klin = 1.0 - 0.1, S.Zhat = Z;
    S.has_s = 1, S.gamma_s = 0.0, S.delta_s = 1.875;
    fric_elem_init (&S.el, FRIC_LINEAR, 0.1, 0, 0, 10.0);
    S.klin = k - 0.1;
    tp.steady_tol = 1e-13;
    st = fric_td_steady (&S, W, y, hp, &tp, X, &np);
    Ta = hypot (X[0], X[1] + Z) / Z;
    num = k * k + pow (2 * xi * W, 2);
    den = pow (k - W * W, 2) + pow (2 * xi * W, 2);
    Tlin = sqrt (num / den);
    tap_ok (st == CONT_OK, "stuck time integration reached steady state "
            "(%zu periods)", np);
    tap_close (Ta, Tlin, 1e-9, "stuck time integration = linear T_a");
    /* a slider with a tiny slip force: slipping all the time = linear
     * system of stiffness klin (force +-Fs is a small square wave) */
    fric_elem_init (&S.el, FRIC_LINEAR, 0.1, 0, 0, 1e-9);
    y[0] = y[1] = y[2] = 0;
    st = fric_td_steady (&S, W, y, hp, NULL, X, &np);
    Ta = hypot (X[0], X[1] + Z) / Z;
    k = S.klin;
    num = k * k + pow (2 * xi * W, 2);
    den = pow (k - W * W, 2) + pow (2 * xi * W, 2);
    tap_ok (st == CONT_OK && fabs (Ta - sqrt (num / den)) < 1e-5,
            "slipping time integration = linear T_a of the slip stiffness "
            "(%.3e)", Ta - sqrt (num / den));
    hb_plan_free (hp);
  }
  return tap_done ();
}
