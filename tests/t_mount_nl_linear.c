/* tests/t_mount_nl_linear.c -- the six-DOF
 * mount of the thesis (Tables 2-1..2-3, loss factors 0.1, examples/mount/
 * thesis_table2.json) with only linear axes, built as an nsys
 * (iso_mount_nsys, absolute coordinates, hysteretic loss matrix Hs) and
 * solved by harmonic balance, reproduces the direct receptance solution
 * of the linear analysis (iso_mount_transmissibility, zgesv of
 *   (-w^2 M + K + i H) Q = (K + i H) e_base)
 * to 1e-8 in magnitude and phase: every base axis, the C.G., the points
 * P and corner and the mount point of isolator 1, along x, y, z, at 14
 * frequencies through the six resonances.  Also: an FRF traced by
 * continuation (Hill stability at every point: all stable), its A1 on
 * every point against |Q(omega)|, the sin form, and the mount file "frf"
 * block (iso_mount_nsys_read_string) giving the same system. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_io.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define ZAMP 1e-3

/* frequencies (Hz) around and between Table 2-4's 10.47 .. 25.08 Hz */
static const double freqs[] = { 2.0,  7.5,  10.4, 10.6, 11.4, 13.0, 14.0,
                                18.0, 24.0, 24.8, 25.1, 30.0, 45.0, 80.0 };
#define NF (sizeof freqs / sizeof freqs[0])

/* Complex first harmonic of y = w_out . q (y = Re(Y e^{i Omega t})). */
static double complex
first_harmonic (const hb_plan *hp, const nsys *S, const double X[])
{
  double a = 0, b = 0;
  size_t l;
  for (l = 0; l < 6; l++)
    {
      a += S->w_out[l] * X[hb_plan_index (hp, 1, HB_COS, l)];
      b += S->w_out[l] * X[hb_plan_index (hp, 1, HB_SIN, l)];
    }
  return a - I * b;
}

/* Linear reference: transmissibility of output point a along axis. */
static double complex
reference (const iso_mount *m, int base, const double a[3], int axis,
           double fhz)
{
  double Qr[6], Qi[6], T[18];
  double complex y = 0;
  int l;
  if (iso_mount_transmissibility (m, base, fhz, ISO_MOUNT_HYSTERETIC, NULL,
                                  Qr, Qi)
      != CONT_OK)
    return NAN;
  iso_mount_point_matrix (a, T);
  for (l = 0; l < 6; l++)
    y += T[6 * axis + l] * (Qr[l] + I * Qi[l]);
  return y;
}

/* Phase difference wrapped to (-180, 180] degrees. */
static double
dphase (double complex u, double complex v)
{
  double d = carg (u / v) * 180.0 / M_PI;
  return d;
}

typedef struct
{
  iso_model_type *T;
  iso_model *mod;
  iso_frf *f;
  nsys *S;
} nlsys;

static void
nl_free (nlsys *s)
{
  iso_frf_free (s->f);
  iso_model_free (s->mod);
  nsys_model_type_free (s->T);
  nsys_free (s->S);
  memset (s, 0, sizeof *s);
}

static int
nl_make (nlsys *s, iso_mount *m, const iso_mount_nlfrf *sp,
         const iso_frf_params *par, char *err, size_t errlen)
{
  int st;
  memset (s, 0, sizeof *s);
  st = iso_mount_nsys (m, sp, &s->S);
  if (st)
    {
      snprintf (err, errlen, "%s", iso_mount_message (m));
      return st;
    }
  s->T = nsys_model_type (s->S, err, errlen);
  if (!s->T)
    return CONT_EINVAL;
  s->mod = iso_model_alloc (s->T);
  if (!s->mod)
    return CONT_ENOMEM;
  st = iso_model_build (s->mod);
  if (st)
    {
      snprintf (err, errlen, "%s", iso_model_errmsg (s->mod));
      return st;
    }
  s->f = iso_frf_alloc (s->mod, par, &st);
  if (!s->f)
    snprintf (err, errlen, "iso_frf_alloc: %d", st);
  return s->f ? CONT_OK : st;
}

int
main (void)
{
  static const char *const pnames[4] = { "cg", "P", "corner", "1" };
  static const char axn[3] = { 'x', 'y', 'z' };
  char err[512];
  iso_mount *m = NULL;
  iso_frf_params par;
  int st, base, ip, ax;
  double worst_mag = 0, worst_ph = 0, worst_a1 = 0;

  st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &m, err,
                            sizeof err);
  if (!tap_ok (st == CONT_OK, "thesis mount file read"))
    {
      tap_diag ("%s", err);
      return tap_done ();
    }

  par = iso_frf_params_default ();
  par.nh = 3;
  par.flags = HB_ALL;
  par.stability = ISO_FRF_STAB_NONE;
  par.peaks = 0;
  iso_frf_params_scale (&par, ZAMP, 2 * M_PI * 15, 1.2e5 * ZAMP);

  /* 1. fixed-frequency HB solutions against the receptance solution */
  for (base = 0; base < 3; base++)
    for (ip = 0; ip < 4; ip++)
      for (ax = 0; ax < 3; ax++)
        {
          iso_mount_nlfrf sp = iso_mount_nlfrf_default ();
          nlsys s;
          double a[3] = { 0, 0, 0 }, emag = 0, eph = 0, ea1 = 0;
          double eph_out = 0;
          size_t k, n, i;
          double *X, *p;
          int ok = 1;
          sp.base_axis = base;
          sp.base_amp = ZAMP;
          sp.form = NSYS_COS;
          sp.out_axis = ax;
          snprintf (sp.out_point, sizeof sp.out_point, "%s", pnames[ip]);
          if (ip == 1 || ip == 2)
            memcpy (a, m->pts[ip - 1].pos, sizeof a);
          else if (ip == 3)
            memcpy (a, m->iso[0].pos, sizeof a);
          st = nl_make (&s, m, &sp, &par, err, sizeof err);
          if (st)
            {
              tap_ok (0, "base %c, %s.%c: system built", axn[base],
                      pnames[ip], axn[ax]);
              tap_diag ("%s", err);
              nl_free (&s);
              continue;
            }
          n = iso_frf_n (s.f);
          X = calloc (n, sizeof *X);
          p = malloc (iso_model_np (s.mod) * sizeof *p);
          memcpy (p, iso_model_p (s.mod), iso_model_np (s.mod) * sizeof *p);
          for (k = 0; k < NF && ok; k++)
            {
              double complex y, q;
              iso_output out;
              for (i = 0; i < n; i++)
                X[i] = 0;
              p[0] = 2 * M_PI * freqs[k];
              st = iso_frf_solve (s.f, p, X);
              if (st != CONT_OK
                  || iso_frf_point (s.f, X, p, &out, NULL) != CONT_OK)
                {
                  ok = 0;
                  break;
                }
              y = first_harmonic (iso_frf_plan (s.f), s.S, X) / ZAMP;
              q = reference (m, base, a, ax, freqs[k]);
              if (cabs (y - q) / fmax (1.0, cabs (q)) > emag)
                emag = cabs (y - q) / fmax (1.0, cabs (q));
              if (cabs (q) > 1e-6 && fabs (dphase (y, q)) > eph)
                eph = fabs (dphase (y, q));
              if (fabs (out.A1 - cabs (q)) / fmax (1.0, cabs (q)) > ea1)
                ea1 = fabs (out.A1 - cabs (q)) / fmax (1.0, cabs (q));
              if (cabs (q) > 1e-6)
                {
                  double d = out.phase_deg - carg (q) * 180.0 / M_PI;
                  d = fmod (d + 540.0, 360.0) - 180.0;
                  if (fabs (d) > eph_out)
                    eph_out = fabs (d);
                }
            }
          if (!tap_ok (ok, "base %c, %s.%c: HB solves at %zu frequencies",
                       axn[base], pnames[ip], axn[ax], (size_t) NF))
            tap_diag ("iso_frf_solve: %d %s", st, iso_frf_errmsg (s.f));
          tap_close (emag, 0, 1e-8, "base %c, %s.%c: complex Y1/Z = Q "
                     "(relative error %.2g)", axn[base], pnames[ip],
                     axn[ax], emag);
          tap_close (eph, 0, 1e-6, "base %c, %s.%c: phase (deg) of Y1 = "
                     "arg Q (error %.2g deg)", axn[base], pnames[ip],
                     axn[ax], eph);
          tap_close (ea1, 0, 1e-8, "base %c, %s.%c: model output A1 = |Q| "
                     "(error %.2g)", axn[base], pnames[ip], axn[ax], ea1);
          tap_close (eph_out, 0, 1e-6, "base %c, %s.%c: model output phase "
                     "= arg Q (error %.2g deg)", axn[base], pnames[ip],
                     axn[ax], eph_out);
          if (emag > worst_mag)
            worst_mag = emag;
          if (eph > worst_ph)
            worst_ph = eph;
          if (ea1 > worst_a1)
            worst_a1 = ea1;
          free (X);
          free (p);
          nl_free (&s);
        }
  tap_diag ("worst relative error of Y1/Z %.3g, of A1 %.3g, phase %.3g deg",
            worst_mag, worst_a1, worst_ph);

  /* 2. a traced FRF (continuation, Hill stability at every point) */
  {
    iso_mount_nlfrf sp = iso_mount_nlfrf_default ();
    iso_frf_params tp = iso_frf_params_default ();
    iso_frf_result *res = NULL;
    nlsys s;
    double e = 0, eph = 0, a[3];
    size_t k, nst = 0;
    memcpy (a, m->pts[0].pos, sizeof a);
    sp.base_axis = ISO_MOUNT_Z;
    sp.base_amp = ZAMP;
    sp.form = NSYS_SIN;
    snprintf (sp.out_point, sizeof sp.out_point, "P");
    sp.out_axis = ISO_MOUNT_Z;
    tp.nh = 3;
    tp.flags = HB_ALL;
    tp.omega_start = 2 * M_PI * 5;
    tp.omega_end = 2 * M_PI * 40;
    tp.stability = ISO_FRF_STAB_HILL;
    iso_frf_params_scale (&tp, ZAMP, 2 * M_PI * 15, 1.2e5 * ZAMP);
    st = nl_make (&s, m, &sp, &tp, err, sizeof err);
    if (st == CONT_OK)
      st = iso_frf_trace (s.f, iso_model_p (s.mod), NULL, NULL, NULL, &res);
    if (!tap_ok (st == CONT_OK && res && res->npoints > 20,
                 "traced FRF 5..40 Hz at P.z (base z, sin): %zu points",
                 res ? res->npoints : 0))
      tap_diag ("status %d: %s %s", st, err, res ? res->message : "");
    if (res)
      {
        for (k = 0; k < res->npoints; k++)
          {
            double complex qc = reference (m, ISO_MOUNT_Z, a, ISO_MOUNT_Z,
                                           res->omega[k] / (2 * M_PI));
            double q = cabs (qc);
            double d = res->phase_deg[k] - carg (qc) * 180.0 / M_PI;
            d = fmod (fmod (d + 180.0, 360.0) + 360.0, 360.0) - 180.0;
            eph = fmax (eph, fabs (d));
            if (fabs (res->A1[k] - q) / fmax (1.0, q) > e)
              e = fabs (res->A1[k] - q) / fmax (1.0, q);
            nst += res->stable[k] == 1;
          }
        tap_close (e, 0, 1e-8, "traced A1 = |Q(omega)| at every point "
                   "(worst relative error %.2g)", e);
        tap_close (eph, 0, 1e-6, "traced phase (sin base: relative to the "
                   "base motion) = arg Q (worst %.2g deg)", eph);
        tap_ok (nst == res->npoints, "Hill: every point of the damped "
                "linear mount stable (%zu of %zu)", nst, res->npoints);
        tap_ok (res->nfolds == 0, "no folds on a linear FRF");
      }
    iso_frf_result_free (res);
    nl_free (&s);
  }

  /* 3. the mount file with an "frf" block gives the same system */
  {
    static const char *text =
        "{\"body\": {\"mass\": 62.1886, \"inertia\": {\"Ixx\": 0.3483, "
        "\"Iyy\": 0.4644, \"Izz\": 0.5319, \"Ixy\": -0.0041, "
        "\"Iyz\": 0.0054, \"Ixz\": 0.0043}},\n"
        " \"isolators\": [\n"
        "  {\"name\": \"1\", \"position\": [-0.1287, 0.1011, 0.0732], "
        "\"stiffness\": 120000, \"loss_factor\": 0.1},\n"
        "  {\"name\": \"2\", \"position\": [0.1213, 0.1011, 0.0732], "
        "\"stiffness\": 120000, \"loss_factor\": 0.1},\n"
        "  {\"name\": \"3\", \"position\": [-0.1287, -0.0989, 0.0732], "
        "\"stiffness\": 120000, \"loss_factor\": 0.1},\n"
        "  {\"name\": \"4\", \"position\": [0.1213, -0.0989, 0.0732], "
        "\"stiffness\": 120000, \"loss_factor\": 0.1}],\n"
        " \"points\": [{\"name\": \"P\", \"position\": [0.15, -0.05, "
        "0.08]}],\n"
        " \"frf\": {\"base_axis\": \"y\", \"base_amplitude\": 0.001, "
        "\"form\": \"cos\", \"output\": {\"point\": \"P\", \"axis\": "
        "\"x\"}, \"range_hz\": [5, 40]}}\n";
    nsys *F = NULL, *C = NULL;
    iso_mount_nlfrf sp = iso_mount_nlfrf_default ();
    double d = 0;
    size_t i;
    st = iso_mount_nsys_read_string (text, "inline", &F, err, sizeof err);
    if (!tap_ok (st == CONT_OK && F, "mount file with frf block read"))
      tap_diag ("%s", err);
    sp.base_axis = ISO_MOUNT_Y;
    sp.base_amp = 1e-3;
    sp.form = NSYS_COS;
    snprintf (sp.out_point, sizeof sp.out_point, "P");
    sp.out_axis = ISO_MOUNT_X;
    st = iso_mount_nsys (m, &sp, &C);
    if (F && C)
      {
        for (i = 0; i < 36; i++)
          {
            d = fmax (d, fabs (F->K[i] - C->K[i]));
            d = fmax (d, fabs (F->M[i] - C->M[i]));
            d = fmax (d, fabs (F->Hs[i] - C->Hs[i]));
          }
        for (i = 0; i < 6; i++)
          d = fmax (d, fabs (F->kb[i] - C->kb[i]) + fabs (F->hb[i] - C->hb[i])
                           + fabs (F->w_out[i] - C->w_out[i]));
        tap_close (d, 0, 1e-9, "file and C API systems agree (K, M, Hs, "
                   "couplings, output)");
        tap_close (F->range[1], 2 * M_PI * 40, 1e-9, "range_hz -> rad/s");
        tap_ok (F->base_form == NSYS_COS && F->normalise_base == 1
                    && F->nelem == 0,
                "form cos, normalised, no elements");
        tap_ok (strcmp (F->out_name, "P.x") == 0, "output named P.x (%s)",
                F->out_name);
      }
    nsys_free (F);
    nsys_free (C);
  }

  iso_mount_free (m);
  return tap_done ();
}
