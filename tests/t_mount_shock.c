/* tests/t_mount_shock.c -- six-DOF mount: the
 * integrated response of an undamped SDOF (decoupled vertical mode) to a
 * half-sine base pulse against the analytic solution (1e-6), the harmonic
 * steady state from time integration of the coupled thesis system
 * against the (viscous) receptance, and the undamped half-sine shock
 * response spectrum at fn = 1/tau (closed form sqrt(3) A). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif

static iso_mount *
symmetric_model (double e)
{
  static const double sx[4] = { 1, -1, 1, -1 }, sy[4] = { 1, 1, -1, -1 };
  iso_mount *m = iso_mount_alloc (4, 1);
  size_t i;
  m->mass = 7.3;
  m->inertia[0] = 0.071;
  m->inertia[1] = 0.093;
  m->inertia[2] = 0.121;
  for (i = 0; i < 4; i++)
    {
      m->iso[i].pos[0] = 0.11 * sx[i];
      m->iso[i].pos[1] = 0.085 * sy[i];
      m->iso[i].k[0] = 41000;
      m->iso[i].k[1] = 57000;
      m->iso[i].k[2] = 83000;
      m->iso[i].eta[0] = m->iso[i].eta[1] = m->iso[i].eta[2] = e;
    }
  return m;
}

/* Undamped u'' + w^2 u = -A sin(W t) on [0, tau], W = pi/tau, then free:
 * u = -A/(w^2 - W^2) (sin W t - (W/w) sin w t). */
static void
halfsine_exact (double A, double tau, double w, double t, double *u,
                double *a_abs)
{
  double W = M_PI / tau, c = -A / (w * w - W * W);
  if (t <= tau)
    *u = c * (sin (W * t) - W / w * sin (w * t));
  else
    {
      double u1 = c * (sin (W * tau) - W / w * sin (w * tau));
      double v1 = c * (W * cos (W * tau) - W * cos (w * tau));
      *u = u1 * cos (w * (t - tau)) + v1 / w * sin (w * (t - tau));
    }
  *a_abs = -w * w * *u;
}

typedef struct
{
  double A, w;
} sine_data;

static double
sine_base (double t, void *data)
{
  const sine_data *d = data;
  return d->A * sin (d->w * t);
}

int
main (void)
{
  char err[512];
  int st;

  /* 1. undamped SDOF half-sine */
  {
    iso_mount *m = symmetric_model (0.0);
    iso_mount_halfsine pulse = { 20.0, 0.011 };
    double w = sqrt (4 * 83000 / 7.3), t[400], u[6 * 400], a[6 * 400];
    double eu = 0, ea = 0, umax = 0, amax = 0;
    size_t k, nt = 400;
    for (k = 0; k < nt; k++)
      t[k] = 0.06 * (double) k / (double) (nt - 1);
    st = iso_mount_integrate (m, NULL, ISO_MOUNT_Z, iso_mount_halfsine_accel,
                              &pulse, pulse.dur, t, nt, u, a, NULL);
    tap_ok (st == CONT_OK, "integrate half-sine (status %d)", st);
    for (k = 0; k < nt; k++)
      {
        double ue, ae;
        halfsine_exact (pulse.amp_g * ISO_MOUNT_G0, pulse.dur, w, t[k], &ue,
                        &ae);
        eu = fmax (eu, fabs (u[6 * k + 2] - ue));
        ea = fmax (ea, fabs (a[6 * k + 2] - ae));
        umax = fmax (umax, fabs (ue));
        amax = fmax (amax, fabs (ae));
      }
    tap_diag ("half-sine: max rel. error displacement %.2e, acceleration "
              "%.2e", eu / umax, ea / amax);
    tap_close (eu / umax, 0, 1e-6,
               "relative displacement = analytic (max %.4g mm)", 1e3 * umax);
    tap_close (ea / amax, 0, 1e-6,
               "absolute acceleration = analytic (max %.4g g)",
               amax / ISO_MOUNT_G0);
    {
      double other = 0;
      int i;
      for (k = 0; k < nt; k++)
        for (i = 0; i < 6; i++)
          if (i != 2)
            other = fmax (other, fabs (u[6 * k + i]));
      tap_close (other, 0, 1e-15, "no motion off the Z axis");
    }
    iso_mount_free (m);
  }

  /* 2. harmonic steady state by time integration vs receptance */
  {
    iso_mount *m = NULL;
    iso_mount_modal r;
    double C[36], Qr[6], Qi[6];
    sine_data sd;
    double f = 17.3, T = 1 / f, t[64], a[6 * 64];
    size_t k, nt = 64;
    int i, ax;
    st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &m, err,
                              sizeof err);
    tap_ok (st == CONT_OK, "read thesis model");
    iso_mount_modal_solve (m, &r);
    iso_mount_viscous (m, &r, C);
    for (ax = 0; ax < 3; ax += 2)
      {
        double e = 0, amp = 0;
        sd.A = 3.1;
        sd.w = 2 * M_PI * f;
        /* transient decays as exp(-zeta_min w_1 t) ~ exp(-3.3 t) */
        for (k = 0; k < nt; k++)
          t[k] = 7.0 + T * (double) k / (double) nt;
        st = iso_mount_integrate (m, C, ax, sine_base, &sd, -1, t, nt, NULL,
                                  a, NULL);
        tap_ok (st == CONT_OK, "integrate sine base along %c", "XYZ"[ax]);
        iso_mount_transmissibility (m, ax, f, ISO_MOUNT_VISCOUS, C, Qr, Qi);
        for (k = 0; k < nt; k++)
          for (i = 0; i < 6; i++)
            {
              /* base A sin(wt) = Im(A e^{iwt}); response Im(A Q e^{iwt}) */
              double want = sd.A * (Qr[i] * sin (sd.w * t[k])
                                    + Qi[i] * cos (sd.w * t[k]));
              e = fmax (e, fabs (a[6 * k + i] - want));
              amp = fmax (amp, fabs (want));
            }
        tap_diag ("steady state vs receptance: rel. error %.2e", e / amp);
        tap_close (e / amp, 0, 1e-6,
                   "steady state (time domain) = receptance, base %c, all "
                   "6 DOFs", "XYZ"[ax]);
      }
    iso_mount_free (m);
  }

  /* 3. SRS of the half-sine, undamped, at fn = 1/tau: sqrt(3) A; at
   * fn = 1/(2 tau) (w = W): peak of the resonant primary response */
  {
    iso_mount_halfsine pulse = { 20.0, 0.011 };
    double fn[1] = { 1 / 0.011 }, srs[1];
    st = iso_mount_srs (&pulse, 0.0, fn, 1, srs, NULL);
    tap_ok (st == CONT_OK, "srs");
    tap_diag ("SRS(1/tau) = %.6f g, sqrt(3) A = %.6f g", srs[0],
              sqrt (3.0) * 20);
    tap_close (srs[0], sqrt (3.0) * 20, 1e-3 * sqrt (3.0) * 20,
               "undamped half-sine SRS at fn = 1/tau is sqrt(3) A");
    fn[0] = 400;
    iso_mount_srs (&pulse, 0.05, fn, 1, srs, NULL);
    tap_ok (srs[0] > 20 && srs[0] < 21.5,
            "stiff SDOF follows the pulse: SRS(400 Hz) = %.3f g ~ A", srs[0]);
  }
  return tap_done ();
}
