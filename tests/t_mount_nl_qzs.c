/* tests/t_mount_nl_qzs.c -- a symmetric
 * six-DOF mount on four identical HSLDS (quasi-zero-stiffness) isolators.
 *
 * Body m = 20 kg with its C.G. centred over four isolators at (+-ax, +-b,
 * -h), h = 0, principal inertia Ixx = m b^2, Iyy = m ax^2 (so roll and
 * pitch have the vertical mode's variational equation and Hill stability
 * must equal the SDOF one).  Each isolator: exact HSLDS law on its
 * vertical axis R (k_v, a, gamma, delta, vertical spring included) with a
 * viscous damper c; lateral axes P, Q linear (3 k_v, loss 0.05, damper c).
 * Under vertical base motion z = Z sin(omega t) the mount decouples and
 * its vertical C.G. transmissibility equals the SDOF built-in model 'qzs'
 * (iso_frf_trace) of the equivalent isolator,
 *   Omega_sdof = omega / omega0,  omega0 = sqrt(4 k_v / m),  Zhat = Z / a,
 *   xi = 4 c / (2 sqrt(4 k_v m)),  same gamma, delta,
 * checked to 1e-8 at every point of the SDOF trace (solving the 6-DOF
 * system at the same frequency from the mapped SDOF coefficients), at
 * the peak and at both folds of an independent 6-DOF trace; lateral and
 * rocking DOFs stay < 1e-12; Hill stability agrees at every point.
 *
 * Then the isolators are shifted by dx along x (the C.G. is no longer
 * centred): vertical and pitch couple.  At small amplitude the peaks of
 * the nonlinear FRF are those of the linearised receptance (tangent
 * stiffness, exact complex solve) and lie near the coupled modal
 * frequencies (iso_mount_modal_solve); the peak moves away from the
 * decoupled one; at the nonlinear amplitude the pitch DOF responds and
 * Hill stability is computed at every point, with unstable ranges bounded
 * by the folds. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* the equivalent SDOF: delta, gamma, xi, Zhat (folds at Zhat = 0.05) */
static const double DELTA = 2.0, GAMMA = 0.8, XI = 0.02, ZHAT = 0.05;
/* the mount */
static const double MASS = 20.0, KV = 5000.0, ALEN = 0.05, AX = 0.15,
                    BY = 0.10;
#define NH 5
#define NT 64

void openblas_set_num_threads (int num_threads);

static double
omega0 (void)
{
  return sqrt (4 * KV / MASS);
}

static iso_mount *
qzs_mount (double dx, double eta_lat)
{
  static const double sx[4] = { 1, -1, 1, -1 }, sy[4] = { 1, 1, -1, -1 };
  iso_mount *m = iso_mount_alloc (4, 0);
  double c = XI * sqrt (4 * KV * MASS) / 2; /* per isolator */
  size_t i;
  if (!m)
    return NULL;
  m->mass = MASS;
  m->inertia[0] = MASS * BY * BY;
  m->inertia[1] = MASS * AX * AX;
  m->inertia[2] = 0.7;
  for (i = 0; i < 4; i++)
    {
      iso_mount_isolator *s = &m->iso[i];
      iso_mount_nl *e = &s->nl[2][0];
      snprintf (s->name, sizeof s->name, "%zu", i + 1);
      s->pos[0] = AX * sx[i] + dx;
      s->pos[1] = BY * sy[i];
      s->pos[2] = 0.0;
      s->k[0] = s->k[1] = 3 * KV;
      s->eta[0] = s->eta[1] = eta_lat;
      s->c[0] = s->c[1] = s->c[2] = c;
      e->kind = NSYS_HSLDS;
      e->k = KV;
      e->a = ALEN;
      e->gamma = GAMMA;
      e->delta = DELTA;
      e->lin = 1;
      e->taylor = 0;
      s->k[2] = iso_mount_nl_tangent (e);
    }
  return m;
}

typedef struct
{
  nsys *S;
  iso_model_type *T;
  iso_model *mod;
  iso_frf *f;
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
nl_make (nlsys *s, iso_mount *m, double Z, const iso_frf_params *par,
         char *err, size_t errlen)
{
  iso_mount_nlfrf sp = iso_mount_nlfrf_default ();
  int st;
  memset (s, 0, sizeof *s);
  sp.base_axis = ISO_MOUNT_Z;
  sp.base_amp = Z;
  sp.form = NSYS_SIN;
  sp.out_axis = ISO_MOUNT_Z;
  st = iso_mount_nsys (m, &sp, &s->S);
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
    snprintf (err, errlen, "iso_frf_alloc failed (%d)", st);
  return s->f ? CONT_OK : st;
}

static iso_frf_params
mount_params (double w0, double w1, int stab)
{
  iso_frf_params p = iso_frf_params_default ();
  p.nh = NH;
  p.nt = NT;
  p.flags = HB_ALL;
  p.omega_start = w0 * omega0 ();
  p.omega_end = w1 * omega0 ();
  p.stability = stab;
  p.store_coeffs = 1;
  iso_frf_params_scale (&p, ALEN, omega0 (), 4 * KV * ALEN);
  return p;
}

/* Linearised receptance of the system about q = 0 (element tangents):
 * (-w^2 M + i w C + K_t + i Hs) Q = k_b,t + i w c_b + i h_b; returns Q_z
 * of the C.G. (z component, per unit Z). */
static double
lin_tz (const nsys *S, double w)
{
  lapack_complex_double A[36], b[6];
  lapack_int ipiv[6];
  double Kt[36], kbt[6];
  size_t e, r, c;
  memcpy (Kt, S->K, sizeof Kt);
  memcpy (kbt, S->kb, sizeof kbt);
  for (e = 0; e < S->nelem; e++)
    {
      const nsys_element *E = &S->elem[e];
      double kt = E->k.v * (E->lin + E->gamma.v * (1 - E->delta.v));
      for (r = 0; r < 6; r++)
        {
          for (c = 0; c < 6; c++)
            Kt[6 * r + c] += kt * E->w[r] * E->w[c];
          kbt[r] -= kt * E->wb * E->w[r];
        }
    }
  for (r = 0; r < 6; r++)
    {
      for (c = 0; c < 6; c++)
        A[6 * r + c] = lapack_make_complex_double (
            Kt[6 * r + c] - w * w * S->M[6 * r + c],
            w * S->C[6 * r + c] + S->Hs[6 * r + c]);
      b[r] = lapack_make_complex_double (kbt[r], w * S->cb[r] + S->hb[r]);
    }
  if (LAPACKE_zgesv (LAPACK_ROW_MAJOR, 6, 1, A, 6, ipiv, b, 1) != 0)
    return NAN;
  return hypot (lapack_complex_double_real (b[2]),
                lapack_complex_double_imag (b[2]));
}

/* Local maxima of the linearised |Q_z| on [w0, w1] (golden refinement). */
static size_t
lin_peaks (const nsys *S, double w0, double w1, double pk[], size_t max)
{
  size_t n = 4000, i, np = 0;
  double h = (w1 - w0) / (double) n;
  for (i = 1; i < n && np < max; i++)
    {
      double a = w0 + (double) (i - 1) * h, b = w0 + (double) (i + 1) * h;
      double wm = w0 + (double) i * h;
      if (lin_tz (S, wm) > lin_tz (S, wm - h)
          && lin_tz (S, wm) >= lin_tz (S, wm + h))
        {
          const double g = 0.5 * (sqrt (5.0) - 1);
          int it;
          for (it = 0; it < 80; it++)
            {
              double x1 = b - g * (b - a), x2 = a + g * (b - a);
              if (lin_tz (S, x1) > lin_tz (S, x2))
                b = x2;
              else
                a = x1;
            }
          pk[np++] = 0.5 * (a + b);
        }
    }
  return np;
}

/* max over harmonics of |coefficient| of DOF l */
static double
dof_max (const hb_plan *hp, const double X[], size_t l)
{
  size_t n = hb_plan_size (hp), i;
  double v = 0;
  for (i = l; i < n; i += 6)
    v = fmax (v, fabs (X[i]));
  return v;
}

static double
dof_h1 (const hb_plan *hp, const double X[], size_t l)
{
  return hypot (X[hb_plan_index (hp, 1, HB_COS, l)],
                X[hb_plan_index (hp, 1, HB_SIN, l)]);
}

int
main (void)
{
  char err[512];
  const double w0 = omega0 (), Z = ZHAT * ALEN;
  iso_mount *m = NULL, *mc = NULL;
  iso_model *sd = NULL;
  iso_frf_params sp, mp;
  iso_frf_result *rs = NULL, *r6 = NULL;
  iso_frf *fs = NULL;
  nlsys s6;
  int st;
  double sym_peak_small = NAN;

  openblas_set_num_threads (1);
  memset (&s6, 0, sizeof s6);

  /* ---- the SDOF reference ------------------------------------------- */
  sd = iso_model_alloc (iso_model_lookup ("qzs"));
  iso_model_set (sd, "delta", DELTA);
  iso_model_set (sd, "gamma", GAMMA);
  iso_model_set (sd, "xi", XI);
  iso_model_set (sd, "Zhat", ZHAT);
  st = iso_model_build (sd);
  sp = iso_frf_params_default ();
  sp.nh = NH;
  sp.nt = NT;
  sp.flags = HB_ALL;
  sp.omega_start = 0.3;
  sp.omega_end = 1.2;
  sp.store_coeffs = 1;
  fs = st == CONT_OK ? iso_frf_alloc (sd, &sp, &st) : NULL;
  if (fs)
    st = iso_frf_trace (fs, iso_model_p (sd), NULL, NULL, NULL, &rs);
  if (!tap_ok (st == CONT_OK && rs && rs->nfolds == 2,
               "SDOF qzs FRF (delta %g, gamma %g, xi %g, Zhat %g): %zu "
               "points, 2 folds",
               DELTA, GAMMA, XI, ZHAT, rs ? rs->npoints : 0))
    {
      tap_diag ("status %d %s", st, rs ? rs->message : "");
      goto done;
    }

  /* ---- the symmetric mount: point by point --------------------------- */
  m = qzs_mount (0.0, 0.05);
  mp = mount_params (0.3, 1.2, ISO_FRF_STAB_HILL);
  st = nl_make (&s6, m, Z, &mp, err, sizeof err);
  if (!tap_ok (st == CONT_OK, "symmetric mount: nsys with 4 HSLDS elements "
               "built (%zu elements)", s6.S ? s6.S->nelem : 0))
    {
      tap_diag ("%s", err);
      goto done;
    }
  {
    const hb_plan *h6 = iso_frf_plan (s6.f), *h1 = iso_frf_plan (fs);
    size_t n6 = iso_frf_n (s6.f), n1 = iso_frf_n (fs), k, j;
    double *X = malloc (n6 * sizeof *X), p[2], ea = 0, eoff = 0;
    size_t nfail = 0, ndis = 0, nnear = 0, nfold = 0;
    p[1] = Z;
    for (k = 0; k < rs->npoints; k++)
      {
        const double *Xs = rs->X + k * n1;
        iso_output out;
        int stab = -1, near = 0;
        if (rs->event[k] == CONT_EV_FOLD)
          {
            nfold++; /* singular at fixed Omega: checked by the trace */
            continue;
          }
        for (j = 0; j < n6; j++)
          X[j] = 0;
        for (j = 0; j < n1; j++)
          {
            size_t harm, kind;
            /* the j-th coefficient of the SDOF plan: find its block */
            harm = (j == 0) ? 0 : (j + 1) / 2;
            kind = (j == 0) ? HB_MEAN : ((j % 2) ? HB_COS : HB_SIN);
            X[hb_plan_index (h6, harm, (int) kind, 2)]
                = ALEN * Xs[hb_plan_index (h1, harm, (int) kind, 0)];
          }
        X[hb_plan_index (h6, 1, HB_SIN, 2)] += Z;
        p[0] = rs->omega[k] * w0;
        st = iso_frf_solve (s6.f, p, X);
        if (st != CONT_OK
            || iso_frf_point (s6.f, X, p, &out, &stab) != CONT_OK)
          {
            tap_diag ("point %zu (Omega %.10f, event %d): status %d", k,
                      rs->omega[k], rs->event[k], st);
            nfail++;
            continue;
          }
        ea = fmax (ea, fabs (out.A1 - rs->A1[k]) / fmax (1, rs->A1[k]));
        for (j = 0; j < 6; j++)
          if (j != 2)
            eoff = fmax (eoff, dof_max (h6, X, j));
        for (j = 0; j < rs->nfolds; j++)
          near |= fabs (rs->omega[k] - rs->folds[j].omega) < 1e-3;
        if (stab != rs->stable[k])
          {
            if (near)
              nnear++;
            else
              ndis++;
          }
      }
    tap_ok (nfail == 0 && nfold == 2, "6-DOF solved at the %zu SDOF "
            "frequencies (%zu failures; the %zu fold points, singular at "
            "fixed Omega, are compared on the trace below)",
            rs->npoints - nfold, nfail, nfold);
    tap_close (ea, 0, 1e-8, "vertical T_a of the mount = SDOF T_a at every "
               "point (worst relative difference %.2g)", ea);
    tap_close (eoff, 0, 1e-12, "lateral and rocking DOFs stay 0 (max |coef| "
               "%.2g)", eoff);
    tap_ok (ndis == 0, "Hill stability of the 6-DOF mount = SDOF at every "
            "point (%zu disagreements; %zu within 1e-3 of a fold)", ndis,
            nnear);
    free (X);
  }

  /* ---- the symmetric mount: its own trace ---------------------------- */
  {
    double X0[6 * (2 * NH + 1)];
    size_t j;
    memset (X0, 0, sizeof X0);
    st = iso_frf_trace (s6.f, iso_model_p (s6.mod), NULL, NULL, NULL, &r6);
    (void) X0;
    if (!tap_ok (st == CONT_OK && r6 && r6->nfolds == 2 && r6->has_peak,
                 "6-DOF trace: %zu points, %zu folds, peak found",
                 r6 ? r6->npoints : 0, r6 ? r6->nfolds : 0))
      tap_diag ("status %d %s", st, r6 ? r6->message : "");
    else
      {
        tap_close (r6->peak.omega / w0, rs->peak.omega, 1e-8 * rs->peak.omega,
                   "peak Omega = omega / omega0 (%.10f)", rs->peak.omega);
        tap_close (r6->peak.A1, rs->peak.A1, 1e-8 * rs->peak.A1,
                   "peak T_a (%.10f)", rs->peak.A1);
        for (j = 0; j < 2; j++)
          {
            tap_close (r6->folds[j].omega / w0, rs->folds[j].omega,
                       1e-8 * rs->folds[j].omega,
                       "fold %zu Omega (%.10f)", j + 1, rs->folds[j].omega);
            tap_close (r6->folds[j].A1, rs->folds[j].A1,
                       1e-8 * rs->folds[j].A1, "fold %zu T_a (%.10f)", j + 1,
                       rs->folds[j].A1);
          }
        {
          const hb_plan *h6 = iso_frf_plan (s6.f);
          size_t n6 = iso_frf_n (s6.f), k, l, nst = 0;
          double eoff = 0;
          for (k = 0; k < r6->npoints; k++)
            {
              for (l = 0; l < 6; l++)
                if (l != 2)
                  eoff = fmax (eoff, dof_max (h6, r6->X + k * n6, l));
              nst += r6->stable[k] != -1;
            }
          tap_close (eoff, 0, 1e-12, "lateral and rocking DOFs 0 along the "
                     "6-DOF trace (max |coef| %.2g)", eoff);
          tap_ok (nst == r6->npoints, "Hill stability at every point of the "
                  "6-DOF trace (%zu of %zu)", nst, r6->npoints);
          tap_diag ("relative differences 6-DOF - SDOF: peak Omega %.2g, "
                    "T_a %.2g; folds Omega %.2g %.2g, T_a %.2g %.2g",
                    r6->peak.omega / w0 / rs->peak.omega - 1,
                    r6->peak.A1 / rs->peak.A1 - 1,
                    r6->folds[0].omega / w0 / rs->folds[0].omega - 1,
                    r6->folds[1].omega / w0 / rs->folds[1].omega - 1,
                    r6->folds[0].A1 / rs->folds[0].A1 - 1,
                    r6->folds[1].A1 / rs->folds[1].A1 - 1);
        }
        tap_ok (r6->nunstable == rs->nunstable, "same number of unstable "
                "ranges (%zu)", rs->nunstable);
        for (j = 0; j < r6->nunstable && j < rs->nunstable; j++)
          tap_close (r6->unstable[2 * j] / w0, rs->unstable[2 * j], 1e-6,
                     "unstable range %zu starts at %.8f", j + 1,
                     rs->unstable[2 * j]);
      }
  }
  nl_free (&s6);

  /* ---- offset C.G.: small amplitude vs the linearised receptance ------ */
  {
    const double dx = 0.04, zs = 0.002 * ALEN;
    double pl[8], psym[8], wc = NAN;
    size_t npl, nps, j, l;
    iso_mount_modal mod;
    iso_frf_params pp = mount_params (0.25, 0.7, ISO_FRF_STAB_NONE);
    iso_frf_result *rr = NULL;
    nlsys a;
    /* symmetric, small amplitude: one peak near sqrt(4 k_t / m) */
    st = nl_make (&a, m, zs, &pp, err, sizeof err);
    nps = st == CONT_OK ? lin_peaks (a.S, 0.25 * w0, 0.7 * w0, psym, 8) : 0;
    if (st == CONT_OK)
      st = iso_frf_trace (a.f, iso_model_p (a.mod), NULL, NULL, NULL, &rr);
    if (tap_ok (st == CONT_OK && rr && rr->has_peak && nps == 1,
                "symmetric, Zhat 0.002: one linear peak, traced peak found"))
      {
        sym_peak_small = rr->peak.omega;
        tap_close (rr->peak.omega / psym[0], 1, 2e-3, "symmetric: peak at "
                   "%.5f rad/s = linearised %.5f (sqrt(4 k_t/m) = %.5f)",
                   rr->peak.omega, psym[0],
                   sqrt (4 * iso_mount_nl_tangent (&m->iso[0].nl[2][0])
                         / MASS));
      }
    iso_frf_result_free (rr);
    rr = NULL;
    nl_free (&a);

    mc = qzs_mount (dx, 0.0); /* viscous only: monodromy applies */
    pp = mount_params (0.25, 0.8, ISO_FRF_STAB_NONE);
    st = nl_make (&a, mc, zs, &pp, err, sizeof err);
    npl = st == CONT_OK ? lin_peaks (a.S, 0.25 * w0, 0.8 * w0, pl, 8) : 0;
    if (iso_mount_modal_solve (mc, &mod) == CONT_OK)
      {
        double best = 0;
        for (j = 0; j < 6; j++)
          if (mod.eff_frac[6 * j + 2] > best && mod.omega[j] < 1.0 * w0)
            best = mod.eff_frac[6 * j + 2], wc = mod.omega[j];
        tap_diag ("offset C.G. (dx = %g m): tangent modal frequencies "
                  "%.4f %.4f %.4f %.4f %.4f %.4f rad/s",
                  dx, mod.omega[0], mod.omega[1], mod.omega[2], mod.omega[3],
                  mod.omega[4], mod.omega[5]);
      }
    if (st == CONT_OK)
      st = iso_frf_trace (a.f, iso_model_p (a.mod), NULL, NULL, NULL, &rr);
    if (tap_ok (st == CONT_OK && rr && rr->nmaxima >= 1 && npl >= 1,
                "offset C.G., Zhat 0.002: traced (%zu maxima; linearised "
                "peaks %zu)", rr ? rr->nmaxima : 0, npl))
      {
        double worst = 0;
        for (j = 0; j < rr->nmaxima; j++)
          {
            double d = HUGE_VAL;
            for (l = 0; l < npl; l++)
              d = fmin (d, fabs (rr->maxima[j].omega / pl[l] - 1));
            worst = fmax (worst, d);
            tap_diag ("coupled maximum %zu at %.5f rad/s (T_a %.4f)", j + 1,
                      rr->maxima[j].omega, rr->maxima[j].A1);
          }
        tap_close (worst, 0, 2e-3, "coupled maxima at the linearised "
                   "receptance peaks (worst relative offset %.2g)", worst);
        tap_close (rr->peak.omega / wc, 1, 0.03, "coupled peak %.4f rad/s "
                   "near the most vertical coupled mode %.4f rad/s",
                   rr->peak.omega, wc);
        tap_ok (fabs (rr->peak.omega / sym_peak_small - 1) > 0.05,
                "the peak moves: %.4f -> %.4f rad/s (%+.1f %%) with the "
                "C.G. offset",
                sym_peak_small, rr->peak.omega,
                100 * (rr->peak.omega / sym_peak_small - 1));
      }
    iso_frf_result_free (rr);
    nl_free (&a);
  }

  /* ---- offset C.G.: the nonlinear amplitude -------------------------- */
  {
    iso_frf_params pp = mount_params (0.3, 1.3, ISO_FRF_STAB_HILL);
    iso_frf_result *rr = NULL;
    nlsys a;
    st = nl_make (&a, mc, Z, &pp, err, sizeof err);
    if (st == CONT_OK)
      st = iso_frf_trace (a.f, iso_model_p (a.mod), NULL, NULL, NULL, &rr);
    if (tap_ok (st == CONT_OK && rr && rr->has_peak,
                "offset C.G., Zhat %g: traced, %zu points, %zu folds", ZHAT,
                rr ? rr->npoints : 0, rr ? rr->nfolds : 0))
      {
        const hb_plan *hp = iso_frf_plan (a.f);
        size_t n = iso_frf_n (a.f), k, j, nstab = 0, bad = 0;
        double rock = 0;
        for (k = 0; k < rr->npoints; k++)
          {
            const double *X = rr->X + k * n;
            double z1 = dof_h1 (hp, X, 2);
            if (z1 > 0)
              rock = fmax (rock, AX * dof_h1 (hp, X, 4) / z1);
            nstab += rr->stable[k] != -1;
          }
        tap_diag ("nonlinear peak: symmetric %.5f rad/s (T_a %.4f), offset "
                  "%.5f rad/s (T_a %.4f): moved %+.2f %%",
                  rs->peak.omega * w0, rs->peak.A1, rr->peak.omega,
                  rr->peak.A1,
                  100 * (rr->peak.omega / (rs->peak.omega * w0) - 1));
        tap_ok (fabs (rr->peak.omega / (rs->peak.omega * w0) - 1) > 0.01,
                "nonlinear peak moves with the C.G. offset");
        tap_ok (rock > 0.05, "pitch responds: max ax |beta_1| / |z_1| = "
                "%.3f", rock);
        tap_ok (nstab == rr->npoints, "Hill stability at every point (%zu "
                "of %zu)", nstab, rr->npoints);
        for (j = 0; j < rr->nunstable; j++)
          {
            size_t f;
            int lo = 0, hi = 0;
            for (f = 0; f < rr->nfolds; f++)
              {
                lo |= fabs (rr->unstable[2 * j] / rr->folds[f].omega - 1)
                      < 1e-6;
                hi |= fabs (rr->unstable[2 * j + 1] / rr->folds[f].omega - 1)
                      < 1e-6;
              }
            bad += !(lo && hi);
            tap_diag ("unstable %.5f .. %.5f rad/s", rr->unstable[2 * j],
                      rr->unstable[2 * j + 1]);
          }
        tap_ok (rr->nfolds >= 2 && rr->nunstable >= 1 && bad == 0,
                "unstable ranges are bounded by folds (%zu ranges, %zu "
                "not)", rr->nunstable, bad);
        /* Hill against the monodromy matrix (variational equations
         * integrated over one period) at every point of the trace */
        {
          iso_frf_params mp2 = pp;
          iso_frf *fm;
          size_t ndis = 0, nnear = 0, nerr = 0;
          mp2.stability = ISO_FRF_STAB_MONODROMY;
          fm = iso_frf_alloc (a.mod, &mp2, &st);
          if (tap_ok (fm != NULL, "monodromy cross-check available (no "
                      "loss matrix)"))
            {
              double p[2];
              p[1] = Z;
              for (k = 0; k < rr->npoints; k++)
                {
                  iso_output out;
                  int sm = -1, near = 0;
                  size_t f;
                  p[0] = rr->omega[k];
                  if (iso_frf_point (fm, rr->X + k * n, p, &out, &sm)
                      != CONT_OK)
                    {
                      nerr++;
                      continue;
                    }
                  for (f = 0; f < rr->nfolds; f++)
                    near |= fabs (rr->omega[k] / rr->folds[f].omega - 1)
                            < 1e-4;
                  if (sm != rr->stable[k])
                    {
                      if (near)
                        nnear++;
                      else
                        ndis++;
                    }
                }
              tap_ok (nerr == 0 && ndis == 0, "Hill = monodromy stability "
                      "at all %zu points of the coupled trace (%zu "
                      "disagreements, %zu within 1e-4 of a fold, %zu "
                      "errors)", rr->npoints, ndis, nnear, nerr);
            }
          iso_frf_free (fm);
        }
      }
    else
      tap_diag ("status %d %s %s", st, err, rr ? rr->message : "");
    iso_frf_result_free (rr);
    nl_free (&a);
  }

done:
  nl_free (&s6);
  iso_frf_result_free (r6);
  iso_frf_result_free (rs);
  iso_frf_free (fs);
  iso_model_free (sd);
  iso_mount_free (m);
  iso_mount_free (mc);
  return tap_done ();
}
