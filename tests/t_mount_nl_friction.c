/* tests/t_mount_nl_friction.c -- a symmetric six-DOF mount whose
 * isolators carry, on their vertical axis, an HSLDS spring in parallel with
 * a Jenkins element (spring kf + Coulomb slider fs: hysteretic, dense AFT
 * Jacobian), i.e. four "dry-friction isolators 2" (thesis §3.4).  Under
 * vertical base motion the mount decouples and its vertical C.G.
 * transmissibility equals the SDOF built-in model 'friction2' (Table 3-6
 * groups) of the equivalent isolator:
 *   k_ref = 4 (k + kf), omega0 = sqrt(k_ref / m), gamma_f2 = gamma k /
 *   (k + kf), kappa = kf / (k + kf), xi = 4 c / (2 sqrt(k_ref m)),
 *   Zhat = Z / a, Fs_hat = 4 fs / (k_ref a),
 * checked to 1e-8 on every second point of the SDOF trace (6-DOF solved at
 * the same frequency from the mapped SDOF coefficients, same nt = 128
 * samples), with the lateral and rocking DOFs at 0 and the same Hill
 * stability.  (At the model's default nt = 1024 the dense 6-DOF Jacobian
 * would need (6 nt)^2 doubles, 300 MB: the test sets nt.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

/* friction2 defaults (Table 3-6 groups) */
static const double DELTA = 1.875, GAMMA_F2 = 0.9, KAPPA = 0.1, XI = 0.02,
                    ZHAT = 0.045, FSHAT = 0.00625;
static const double MASS = 20.0, KREF_I = 5000.0, ALEN = 0.05, AX = 0.15,
                    BY = 0.10;
#define NH 5
#define NT 128

void openblas_set_num_threads (int num_threads);

int
main (void)
{
  static const double sx[4] = { 1, -1, 1, -1 }, sy[4] = { 1, 1, -1, -1 };
  const double kf = KAPPA * KREF_I, k = KREF_I - kf;
  const double w0 = sqrt (4 * KREF_I / MASS), Z = ZHAT * ALEN;
  char err[512];
  iso_mount *m = NULL;
  iso_model *sd = NULL, *mod = NULL;
  iso_model_type *T = NULL;
  iso_frf *fs = NULL, *f6 = NULL;
  iso_frf_result *rs = NULL;
  iso_frf_params par;
  iso_mount_nlfrf spec = iso_mount_nlfrf_default ();
  nsys *S = NULL;
  size_t i;
  int st;

  openblas_set_num_threads (1);

  /* the SDOF reference */
  sd = iso_model_alloc (iso_model_lookup ("friction2"));
  iso_model_set (sd, "delta", DELTA);
  iso_model_set (sd, "gamma", GAMMA_F2);
  iso_model_set (sd, "kappa", KAPPA);
  iso_model_set (sd, "xi", XI);
  iso_model_set (sd, "Zhat", ZHAT);
  iso_model_set (sd, "Fs_hat", FSHAT);
  st = iso_model_build (sd);
  par = iso_frf_params_default ();
  par.nh = NH;
  par.nt = NT;
  par.flags = HB_ODD;
  par.omega_start = 0.2;
  par.omega_end = 1.0;
  par.store_coeffs = 1;
  fs = st == CONT_OK ? iso_frf_alloc (sd, &par, &st) : NULL;
  if (fs)
    st = iso_frf_trace (fs, iso_model_p (sd), NULL, NULL, NULL, &rs);
  if (!tap_ok (st == CONT_OK && rs && rs->npoints > 10,
               "SDOF friction2 FRF (nt %d): %zu points, peak T_a %.4f at "
               "Omega %.4f",
               NT, rs ? rs->npoints : 0, rs ? rs->peak.A1 : NAN,
               rs ? rs->peak.omega : NAN))
    goto done;

  /* the mount */
  m = iso_mount_alloc (4, 0);
  m->mass = MASS;
  m->inertia[0] = MASS * BY * BY;
  m->inertia[1] = MASS * AX * AX;
  m->inertia[2] = 0.7;
  for (i = 0; i < 4; i++)
    {
      iso_mount_isolator *s = &m->iso[i];
      iso_mount_nl *h = &s->nl[2][0], *j = &s->nl[2][1];
      snprintf (s->name, sizeof s->name, "%zu", i + 1);
      s->pos[0] = AX * sx[i];
      s->pos[1] = BY * sy[i];
      s->k[0] = s->k[1] = 3 * KREF_I;
      s->eta[0] = s->eta[1] = 0.05;
      s->c[0] = s->c[1] = s->c[2] = XI * sqrt (4 * KREF_I * MASS) / 2;
      h->kind = NSYS_HSLDS;
      h->k = k;
      h->a = ALEN;
      h->gamma = GAMMA_F2 * KREF_I / k;
      h->delta = DELTA;
      h->lin = 1;
      j->kind = NSYS_JENKINS;
      j->k = kf;
      j->fs = FSHAT * KREF_I * ALEN;
      s->k[2] = iso_mount_nl_tangent (h) + iso_mount_nl_tangent (j);
    }
  spec.base_amp = Z;
  spec.harmonics = HB_ODD;
  st = iso_mount_nsys (m, &spec, &S);
  T = st == CONT_OK ? nsys_model_type (S, err, sizeof err) : NULL;
  mod = T ? iso_model_alloc (T) : NULL;
  st = mod ? iso_model_build (mod) : CONT_EINVAL;
  par.stability = ISO_FRF_STAB_HILL;
  f6 = st == CONT_OK ? iso_frf_alloc (mod, &par, &st) : NULL;
  if (!tap_ok (f6 != NULL, "mount with 4 HSLDS + 4 Jenkins elements: %zu "
               "unknowns", f6 ? iso_frf_n (f6) : 0))
    {
      tap_diag ("%s %s", err, mod ? iso_model_errmsg (mod) : "");
      goto done;
    }
  {
    const hb_plan *h6 = iso_frf_plan (f6), *h1 = iso_frf_plan (fs);
    size_t n6 = iso_frf_n (f6), n1 = iso_frf_n (fs), kk, j, l;
    size_t nsolved = 0, nfail = 0, ndis = 0, nfold = 0;
    double *X = malloc (n6 * sizeof *X), p[2], ea = 0, eoff = 0;
    p[1] = Z;
    for (kk = 0; kk < rs->npoints; kk += 2)
      {
        const double *Xs = rs->X + kk * n1;
        iso_output out;
        int stab = -1;
        if (rs->event[kk] == CONT_EV_FOLD)
          {
            nfold++;
            continue;
          }
        for (j = 0; j < n6; j++)
          X[j] = 0;
        for (j = 0; j < hb_plan_nharm (h1); j++)
          {
            size_t hk = hb_plan_harmonic (h1, j);
            X[hb_plan_index (h6, hk, HB_COS, 2)]
                = ALEN * Xs[hb_plan_index (h1, hk, HB_COS, 0)];
            X[hb_plan_index (h6, hk, HB_SIN, 2)]
                = ALEN * Xs[hb_plan_index (h1, hk, HB_SIN, 0)];
          }
        X[hb_plan_index (h6, 1, HB_SIN, 2)] += Z;
        p[0] = rs->omega[kk] * w0;
        st = iso_frf_solve (f6, p, X);
        if (st != CONT_OK
            || iso_frf_point (f6, X, p, &out, &stab) != CONT_OK)
          {
            tap_diag ("point %zu (Omega %.8f): status %d", kk, rs->omega[kk],
                      st);
            nfail++;
            continue;
          }
        nsolved++;
        ea = fmax (ea, fabs (out.A1 - rs->A1[kk]) / fmax (1, rs->A1[kk]));
        for (l = 0; l < 6; l++)
          if (l != 2)
            for (j = l; j < n6; j += 6)
              eoff = fmax (eoff, fabs (X[j]));
        ndis += stab != rs->stable[kk];
      }
    tap_ok (nfail == 0 && nsolved > 5, "6-DOF solved at %zu SDOF "
            "frequencies (%zu failures, %zu folds skipped)", nsolved, nfail,
            nfold);
    tap_close (ea, 0, 1e-8, "vertical T_a of the friction mount = SDOF "
               "friction2 T_a (worst relative difference %.2g)", ea);
    tap_close (eoff, 0, 1e-12, "lateral and rocking DOFs stay 0 (%.2g)",
               eoff);
    tap_ok (ndis == 0, "Hill stability agrees at every compared point (%zu "
            "disagreements)", ndis);
    free (X);
  }
done:
  iso_frf_free (f6);
  iso_model_free (mod);
  nsys_model_type_free (T);
  nsys_free (S);
  iso_mount_free (m);
  iso_frf_result_free (rs);
  iso_frf_free (fs);
  iso_model_free (sd);
  return tap_done ();
}
