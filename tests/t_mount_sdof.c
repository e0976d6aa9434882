/* tests/t_mount_sdof.c -- six-DOF mount: a body on
 * four identical mounts placed symmetrically about the C.G. decouples;
 * against closed forms: vertical frequency sqrt(4k/m)/2pi, static
 * deflection m g / 4k, hysteretic transmissibility (1 + i eta)/(1 - r^2 +
 * i eta), viscous transmissibility, PSD interpolation and grms under a
 * flat PSD against the closed-form integral of |T|^2 (complex atanh). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double mass = 7.3, kx = 41000, ky = 57000, kz = 83000,
                    eta = 0.12;

static iso_mount *
symmetric_model (void)
{
  static const double sx[4] = { 1, -1, 1, -1 }, sy[4] = { 1, 1, -1, -1 };
  iso_mount *m = iso_mount_alloc (4, 1);
  size_t i;
  m->mass = mass;
  m->inertia[0] = 0.071;
  m->inertia[1] = 0.093;
  m->inertia[2] = 0.121;
  for (i = 0; i < 4; i++)
    {
      m->iso[i].pos[0] = 0.11 * sx[i];
      m->iso[i].pos[1] = 0.085 * sy[i];
      m->iso[i].pos[2] = 0.0;
      m->iso[i].k[0] = kx;
      m->iso[i].k[1] = ky;
      m->iso[i].k[2] = kz;
      m->iso[i].eta[0] = m->iso[i].eta[1] = m->iso[i].eta[2] = eta;
    }
  m->pts[0].pos[0] = 0.07;
  m->pts[0].pos[1] = -0.04;
  m->pts[0].pos[2] = 0.05;
  return m;
}

/* integral_{r0}^{r1} (1 + eta^2) / ((1 - r^2)^2 + eta^2) dr
 *   = (1 + eta^2)/eta Im[(atanh(r1/a) - atanh(r0/a)) / a], a^2 = 1 - i eta */
static double
sdof_integral (double r0, double r1, double e)
{
  double complex a = csqrt (1.0 - I * e);
  double complex v = (catanh (r1 / a) - catanh (r0 / a)) / a;
  return (1 + e * e) / e * cimag (v);
}

int
main (void)
{
  char err[512];
  iso_mount *m;
  iso_mount_modal r;
  double fz = sqrt (4 * kz / mass) / (2 * M_PI);
  int st, j, jz = -1, i;

  m = symmetric_model ();
  st = iso_mount_validate (m);
  tap_ok (st == CONT_OK, "symmetric model valid");
  st = iso_mount_modal_solve (m, &r);
  tap_ok (st == CONT_OK, "modal");
  for (j = 0; j < 6; j++)
    if (fabs (r.freq_hz[j] - fz) < 1e-6 * fz)
      jz = j;
  tap_ok (jz >= 0, "a mode at sqrt(4k/m)/2pi = %.6f Hz", fz);
  if (jz < 0)
    jz = 0;
  tap_close (r.freq_hz[jz], fz, 1e-12 * fz, "vertical frequency exact");
  {
    double other = 0;
    for (i = 0; i < 6; i++)
      if (i != 2)
        other = fmax (other, fabs (r.phi[6 * i + jz]));
    tap_close (other, 0, 1e-12, "vertical mode is pure z (decoupled)");
    tap_close (r.eff_frac[6 * jz + 2], 1, 1e-12,
               "vertical mode carries all z effective mass");
    tap_close (r.phi[6 * 2 + jz], 1 / sqrt (mass), 1e-12,
               "mass-normalised z amplitude 1/sqrt(m)");
  }
  {
    double fx = sqrt (4 * kx / mass) / (2 * M_PI), best = 1e9;
    for (j = 0; j < 6; j++)
      best = fmin (best, fabs (r.freq_hz[j] - fx));
    tap_close (best, 0, 1e-9 * fx, "x translation at sqrt(4kx/m)/2pi");
    tap_close (r.coupling_cg, 0, 1e-14, "no coupling about the C.G.");
  }

  /* static: gravity along -Z */
  {
    double q[6], g[3] = { 0, 0, -1 }, dg[3], dl[3];
    st = iso_mount_static (m, g, q);
    tap_ok (st == CONT_OK, "static");
    tap_close (q[2], -mass * ISO_MOUNT_G0 / (4 * kz), 1e-15,
               "static z = -m g / 4 kz");
    tap_close (fabs (q[0]) + fabs (q[1]) + fabs (q[3]) + fabs (q[4])
                   + fabs (q[5]),
               0, 1e-15, "no other static motion");
    iso_mount_isolator_deflection (m, 2, q, dg, dl);
    tap_close (dl[2], -mass * ISO_MOUNT_G0 / (4 * kz), 1e-15,
               "isolator local R deflection");
  }
  {
    double q[6], g[3] = { 0.3, 0, 0 };
    iso_mount_static (m, g, q);
    tap_close (q[0], 0.3 * mass * ISO_MOUNT_G0 / (4 * kx), 1e-15,
               "static x = m a / 4 kx");
  }

  /* harmonic: hysteretic SDOF formula at C.G. and at an offset point */
  {
    static const double rr[5] = { 0.31, 0.97, 1.0, 1.43, 3.7 };
    double maxe = 0, maxo = 0, maxp = 0;
    for (i = 0; i < 5; i++)
      {
        double Qr[6], Qi[6], d_r[3], d_i[3];
        double complex T = (1 + I * eta) / (1 - rr[i] * rr[i] + I * eta), Q;
        int l;
        st = iso_mount_transmissibility (m, ISO_MOUNT_Z, rr[i] * fz,
                                         ISO_MOUNT_HYSTERETIC, NULL, Qr, Qi);
        Q = Qr[2] + I * Qi[2];
        maxe = fmax (maxe, cabs (Q - T) / cabs (T));
        for (l = 0; l < 6; l++)
          if (l != 2)
            maxo = fmax (maxo, fabs (Qr[l]) + fabs (Qi[l]));
        iso_mount_point_motion (m->pts[0].pos, Qr, d_r);
        iso_mount_point_motion (m->pts[0].pos, Qi, d_i);
        maxp = fmax (maxp, cabs (d_r[2] + I * d_i[2] - T) / cabs (T));
      }
    tap_close (maxe, 0, 1e-12, "Z transmissibility = (1+i eta)/(1-r^2+i eta)");
    tap_close (maxo, 0, 1e-12, "no cross-axis response");
    tap_close (maxp, 0, 1e-12, "same transmissibility at the offset point");
  }
  /* viscous equivalent: c = m eta w_n, T = (k + i w c)/(k - m w^2 + i w c) */
  {
    double C[36], Qr[6], Qi[6], f = 1.37 * fz, w = 2 * M_PI * f;
    double k4 = 4 * kz, c = mass * eta * 2 * M_PI * fz;
    double complex T = (k4 + I * w * c) / (k4 - mass * w * w + I * w * c);
    iso_mount_viscous (m, &r, C);
    tap_close (C[6 * 2 + 2], c, 1e-10 * c, "viscous C_zz = m eta w_n");
    st = iso_mount_transmissibility (m, ISO_MOUNT_Z, f, ISO_MOUNT_VISCOUS, C,
                                     Qr, Qi);
    tap_close (cabs (Qr[2] + I * Qi[2] - T) / cabs (T), 0, 1e-12,
               "viscous transmissibility closed form");
  }

  /* at the natural frequency the viscous equivalent (c w_n = eta k) and
   * the hysteretic model give the same response */
  {
    double C[36], Qr[6], Qi[6], Vr[6], Vi[6];
    iso_mount_viscous (m, &r, C);
    iso_mount_transmissibility (m, ISO_MOUNT_Z, fz, ISO_MOUNT_HYSTERETIC,
                                NULL, Qr, Qi);
    iso_mount_transmissibility (m, ISO_MOUNT_Z, fz, ISO_MOUNT_VISCOUS, C, Vr,
                                Vi);
    tap_close (hypot (Qr[2] - Vr[2], Qi[2] - Vi[2]) / hypot (Qr[2], Qi[2]),
               0, 1e-12, "hysteretic = viscous equivalent at f_n (|T| = "
                         "%.4f)", hypot (Qr[2], Qi[2]));
  }

  /* PSD: log-log interpolation and its exact integral */
  {
    iso_mount_psd *p = iso_mount_psd_parse ("20:0.01,80:0.04,350:0.04,2000:0.007",
                                            err, sizeof err);
    double want, s1, s2;
    tap_ok (p != NULL, "PSD parse");
    if (p)
      {
        /* +3 dB/oct from 20 to 80: S = 0.01 (f/20)^1 */
        tap_close (iso_mount_psd_eval (p, 40), 0.02, 1e-15,
                   "log-log interpolation on a rising slope");
        tap_close (iso_mount_psd_eval (p, 10), 0, 0, "zero below the table");
        s1 = 0.01 / 20 * (80 * 80 - 20 * 20) / 2;
        s2 = 0.04 * 270;
        /* 350..2000 falls as 1/f exactly (0.04 * 350 / 2000 = 0.007) */
        want = sqrt (s1 + s2 + 0.04 * 350 * log (2000.0 / 350));
        tap_close (iso_mount_psd_grms (p), want, 1e-12 * want,
                   "PSD overall grms %.4f", want);
        iso_mount_psd_free (p);
      }
  }
  /* levels far apart (a subnormal one): S = 1e-310 (f/10)^b, b =
   * 310 ln 10 / ln 11, finite everywhere; the integral is
   * (S1 f1 - S0 f0) / (b + 1), almost all of it from the top end */
  {
    iso_mount_psd *p = iso_mount_psd_parse ("10:1e-310,110:1", err,
                                            sizeof err);
    tap_ok (p != NULL, "PSD with a subnormal level parses");
    if (p)
      {
        double b = 310 * log (10.0) / log (11.0);
        double want = 1e-310 * pow (6.0, b); /* at f = 60, = (6/11)^b */
        tap_close (iso_mount_psd_eval (p, 60), want, 1e-12 * want,
                   "PSD from 1e-310 to 1: S(60) = %.4g, finite", want);
        want = sqrt (110 / (b + 1));
        tap_close (iso_mount_psd_grms (p), want, 1e-12 * want,
                   "PSD from 1e-310 to 1: grms = sqrt(110 / (b + 1)) = %.6g",
                   want);
        iso_mount_psd_free (p);
      }
  }
  /* grms of the vertical response under a flat PSD: closed form */
  {
    double S0 = 0.04, f0 = 5, f1 = 2000, *f = NULL, *grms;
    size_t nf = 0;
    iso_mount_psd *p = iso_mount_psd_alloc (2);
    iso_mount_grid_params gp = iso_mount_grid_default ();
    double want;
    p->f[0] = f0;
    p->f[1] = f1;
    p->s[0] = p->s[1] = S0;
    st = iso_mount_grid (&r, p, f0, f1, &gp, &f, &nf);
    tap_ok (st == CONT_OK && nf > 100, "grid refined around the modes (%zu "
                                       "points)", nf);
    grms = malloc (3 * (m->npts + 1) * sizeof (double));
    st = iso_mount_random (m, ISO_MOUNT_Z, p, f, nf, NULL, grms);
    tap_ok (st == CONT_OK, "random");
    want = sqrt (S0 * fz * sdof_integral (f0 / fz, f1 / fz, eta));
    tap_diag ("grms %.10f closed form %.10f rel %.2e", grms[2], want,
              fabs (grms[2] - want) / want);
    tap_close (grms[2], want, 1e-4 * want,
               "C.G. z grms %.6f g = closed-form SDOF integral (1e-4)",
               want);
    tap_close (grms[3 + 2], want, 1e-4 * want, "point z grms equal");
    tap_close (grms[0] + grms[1], 0, 1e-12, "no x, y response");
    /* the integral itself against a brute-force quadrature */
    {
      double s = 0, h = 1e-4;
      size_t n = (size_t) ((f1 - f0) / fz / h), k;
      for (k = 0; k < n; k++)
        {
          double x = f0 / fz + (k + 0.5) * h;
          s += h * (1 + eta * eta)
               / ((1 - x * x) * (1 - x * x) + eta * eta);
        }
      s += 0; /* remaining sliver below h is negligible */
      tap_close (sdof_integral (f0 / fz, f1 / fz, eta), s, 1e-6 * s,
                 "closed-form |T|^2 integral vs midpoint rule");
    }
    free (grms);
    free (f);
    iso_mount_psd_free (p);
  }
  /* frequency tables k(f), eta(f): linear interpolation, clamped */
  {
    static const double ft[3] = { 5.0, 55.0, 300.0 };
    static const double kr[3] = { 1.0, 1.5, 2.0 }, er[3] = { 0.1, 0.15, 0.2 };
    double worst = 0, Kt[36];
    size_t q;
    for (q = 0; q < 4; q++)
      {
        iso_mount_isolator *s = &m->iso[q];
        int a;
        s->ntab = 2;
        s->tab_f = malloc (2 * sizeof (double));
        s->tab_k = malloc (6 * sizeof (double));
        s->tab_eta = malloc (6 * sizeof (double));
        s->tab_f[0] = 10;
        s->tab_f[1] = 100;
        for (a = 0; a < 3; a++)
          {
            s->tab_k[a] = s->k[a];
            s->tab_k[3 + a] = 2 * s->k[a];
            s->tab_eta[a] = 0.1;
            s->tab_eta[3 + a] = 0.2;
          }
      }
    for (i = 0; i < 3; i++)
      {
        double Qr[6], Qi[6], w = 2 * M_PI * ft[i];
        double complex kc = 4 * kz * kr[i] * (1 + I * er[i]);
        double complex T = kc / (kc - mass * w * w);
        iso_mount_transmissibility (m, ISO_MOUNT_Z, ft[i],
                                    ISO_MOUNT_HYSTERETIC, NULL, Qr, Qi);
        worst = fmax (worst, cabs (Qr[2] + I * Qi[2] - T) / cabs (T));
      }
    tap_close (worst, 0, 1e-12, "k(f), eta(f) tables: interpolated at 55 Hz, "
                                "clamped at 5 and 300 Hz");
    iso_mount_stiffness (m, -1, Kt, NULL);
    tap_close (Kt[6 * 2 + 2], 4 * kz, 1e-9, "nominal K ignores the tables");
    {
      iso_mount *c = iso_mount_clone (m);
      double Qr[6], Qi[6], Qr2[6], Qi2[6];
      iso_mount_transmissibility (m, ISO_MOUNT_Z, 55, ISO_MOUNT_HYSTERETIC,
                                  NULL, Qr, Qi);
      iso_mount_transmissibility (c, ISO_MOUNT_Z, 55, ISO_MOUNT_HYSTERETIC,
                                  NULL, Qr2, Qi2);
      tap_ok (c && c->iso[1].ntab == 2 && c->iso[1].tab_k != m->iso[1].tab_k
                  && Qr[2] == Qr2[2] && Qi[2] == Qi2[2],
              "clone copies the tables");
      iso_mount_free (c);
    }
  }
  iso_mount_free (m);
  return tap_done ();
}
