/* isolators/mount6/mount6_shock.c -- six-DOF mount: viscous equivalent of the loss
 * factors, time integration of base-excited motion (GSL odeiv2), half-sine
 * pulse and its shock response spectrum (doc/models.md, Six-DOF mount).
 * Part of isocont (libiso). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* C = M Phi diag(2 zeta_n omega_n) Phi^T M, zeta_n = eta_n / 2 (for
 * mass-normalised Phi, Phi^T C Phi = diag(2 zeta_n omega_n)). */
void
iso_mount_viscous (const iso_mount *m, const iso_mount_modal *modal,
                   double C[36])
{
  double M[36], MP[36];
  int i, j, l;
  iso_mount_mass (m, M);
  for (i = 0; i < 6; i++)
    for (j = 0; j < 6; j++)
      {
        double s = 0;
        for (l = 0; l < 6; l++)
          s += M[6 * i + l] * modal->phi[6 * l + j];
        MP[6 * i + j] = s;
      }
  for (i = 0; i < 6; i++)
    for (j = 0; j < 6; j++)
      {
        double s = 0;
        for (l = 0; l < 6; l++)
          s += MP[6 * i + l] * modal->eta[l] * modal->omega[l]
               * MP[6 * j + l];
        C[6 * i + j] = s;
      }
}

iso_mount_ode_params
iso_mount_ode_default (void)
{
  iso_mount_ode_params op;
  op.epsabs = 1e-13;
  op.epsrel = 1e-10;
  op.h0 = 1e-6;
  return op;
}

typedef struct
{
  double MK[36]; /* M^-1 K */
  double MC[36]; /* M^-1 C */
  int axis;
  iso_mount_base_fn base;
  void *data;
} ode_data;

/* y = [u, v]:  u' = v,  v' = -M^-1 (C v + K u) - e_axis a_b(t). */
static int
ode_rhs (double t, const double y[], double dy[], void *params)
{
  const ode_data *d = params;
  int i, j;
  double ab = d->base (t, d->data);
  if (!isfinite (ab))
    return GSL_EBADFUNC;
  for (i = 0; i < 6; i++)
    {
      double s = 0;
      for (j = 0; j < 6; j++)
        s += d->MK[6 * i + j] * y[j] + d->MC[6 * i + j] * y[6 + j];
      dy[i] = y[6 + i];
      dy[6 + i] = -s - (i == d->axis ? ab : 0.0);
    }
  return GSL_SUCCESS;
}

static void
abs_accel (const ode_data *d, const double y[], double a[6])
{
  int i, j;
  for (i = 0; i < 6; i++)
    {
      double s = 0;
      for (j = 0; j < 6; j++)
        s += d->MK[6 * i + j] * y[j] + d->MC[6 * i + j] * y[6 + j];
      a[i] = -s;
    }
}

int
iso_mount_integrate (const iso_mount *m, const double C[36], int axis,
                     iso_mount_base_fn base, void *data, double t_break,
                     const double t[], size_t nt, double u[], double a[],
                     const iso_mount_ode_params *opp)
{
  iso_mount_ode_params op = opp ? *opp : iso_mount_ode_default ();
  ode_data d;
  double M[36], K[36], rhs[72], y[12], tc = 0.0;
  lapack_int ipiv[6], info;
  gsl_odeiv2_system sys;
  gsl_odeiv2_driver *drv;
  size_t k;
  int i, j, st = CONT_OK, broke;
  if (!m || !base || !t || axis < 0 || axis > 2 || !(op.epsabs >= 0)
      || !(op.epsrel >= 0) || !(op.h0 > 0))
    return CONT_EINVAL;
  for (k = 0; k < nt; k++)
    if (!(t[k] >= 0) || !isfinite (t[k]) || (k > 0 && !(t[k] >= t[k - 1])))
      return CONT_EINVAL;
  iso_mount_mass (m, M);
  iso_mount_stiffness (m, -1.0, K, NULL);
  /* [M^-1 K | M^-1 C] by one solve with 12 right-hand sides */
  for (i = 0; i < 6; i++)
    for (j = 0; j < 6; j++)
      {
        rhs[12 * i + j] = K[6 * i + j];
        rhs[12 * i + 6 + j] = C ? C[6 * i + j] : 0.0;
      }
  info = LAPACKE_dgesv (LAPACK_ROW_MAJOR, 6, 12, M, 6, ipiv, rhs, 12);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0)
    return CONT_ESING;
  for (i = 0; i < 6; i++)
    for (j = 0; j < 6; j++)
      {
        d.MK[6 * i + j] = rhs[12 * i + j];
        d.MC[6 * i + j] = rhs[12 * i + 6 + j];
      }
  d.axis = axis;
  d.base = base;
  d.data = data;
  sys.function = ode_rhs;
  sys.jacobian = NULL;
  sys.dimension = 12;
  sys.params = &d;
  drv = gsl_odeiv2_driver_alloc_y_new (&sys, gsl_odeiv2_step_rk8pd, op.h0,
                                       op.epsabs, op.epsrel);
  if (!drv)
    return CONT_ENOMEM;
  memset (y, 0, sizeof y);
  broke = !(t_break > 0);
  for (k = 0; k < nt; k++)
    {
      int gs;
      if (!broke && t_break <= t[k])
        {
          if (t_break > tc)
            {
              gs = gsl_odeiv2_driver_apply (drv, &tc, t_break, y);
              if (gs != GSL_SUCCESS)
                {
                  st = CONT_EGSL;
                  break;
                }
            }
          gsl_odeiv2_driver_reset (drv);
          broke = 1;
        }
      if (t[k] > tc)
        {
          gs = gsl_odeiv2_driver_apply (drv, &tc, t[k], y);
          if (gs != GSL_SUCCESS)
            {
              st = CONT_EGSL;
              break;
            }
        }
      if (u)
        memcpy (u + 6 * k, y, 6 * sizeof (double));
      if (a)
        abs_accel (&d, y, a + 6 * k);
    }
  gsl_odeiv2_driver_free (drv);
  return st;
}

double
iso_mount_halfsine_accel (double t, void *data)
{
  const iso_mount_halfsine *p = data;
  if (t < 0 || t > p->dur)
    return 0.0;
  return p->amp_g * ISO_MOUNT_G0 * sin (M_PI * t / p->dur);
}

typedef struct
{
  double w, zeta;
  const iso_mount_halfsine *pulse;
} srs_data;

/* z'' + 2 zeta w z' + w^2 z = -a_b(t) (relative coordinate). */
static int
srs_rhs (double t, const double y[], double dy[], void *params)
{
  const srs_data *d = params;
  dy[0] = y[1];
  dy[1] = -2 * d->zeta * d->w * y[1] - d->w * d->w * y[0]
          - iso_mount_halfsine_accel (t, (void *) d->pulse);
  return GSL_SUCCESS;
}

int
iso_mount_srs (const iso_mount_halfsine *pulse, double zeta,
               const double fn[], size_t n, double srs[],
               const iso_mount_ode_params *opp)
{
  iso_mount_ode_params op = opp ? *opp : iso_mount_ode_default ();
  size_t i;
  /* the tolerances and first step as GSL's driver requires them */
  if (!pulse || !(pulse->dur > 0) || !isfinite (pulse->amp_g)
      || !(zeta >= 0) || !fn || !srs || !(op.epsabs >= 0)
      || !(op.epsrel >= 0) || !(op.h0 > 0))
    return CONT_EINVAL;
  for (i = 0; i < n; i++)
    {
      srs_data d;
      gsl_odeiv2_system sys;
      gsl_odeiv2_driver *drv;
      double y[2] = { 0, 0 }, tc = 0, tend, dt, peak = 0, epsabs;
      size_t ns, k;
      if (!(fn[i] > 0) || !isfinite (fn[i]))
        return CONT_EINVAL;
      d.w = 2 * M_PI * fn[i];
      /* scale the absolute tolerance to the response level */
      epsabs = 1e-9 * fabs (pulse->amp_g) * ISO_MOUNT_G0 / (d.w * d.w)
               + op.epsabs;
      if (!(epsabs >= 0))
        return CONT_EINVAL; /* 0/0: fn so small that w^2 underflows */
      d.zeta = zeta;
      d.pulse = pulse;
      sys.function = srs_rhs;
      sys.jacobian = NULL;
      sys.dimension = 2;
      sys.params = &d;
      drv = gsl_odeiv2_driver_alloc_y_new (&sys, gsl_odeiv2_step_rk8pd, op.h0,
                                           epsabs, op.epsrel);
      if (!drv)
        return CONT_ENOMEM;
      tend = pulse->dur + 2.0 / fn[i];
      dt = fmin (pulse->dur, 1.0 / fn[i]) / 128.0;
      ns = (size_t) ceil (tend / dt);
      for (k = 1; k <= ns; k++)
        {
          double tk = (double) k * dt, acc;
          if (tc < pulse->dur && tk > pulse->dur)
            {
              if (gsl_odeiv2_driver_apply (drv, &tc, pulse->dur, y)
                  != GSL_SUCCESS)
                {
                  gsl_odeiv2_driver_free (drv);
                  return CONT_EGSL;
                }
              gsl_odeiv2_driver_reset (drv);
              acc = fabs (2 * zeta * d.w * y[1] + d.w * d.w * y[0]);
              if (acc > peak)
                peak = acc;
            }
          if (gsl_odeiv2_driver_apply (drv, &tc, tk, y) != GSL_SUCCESS)
            {
              gsl_odeiv2_driver_free (drv);
              return CONT_EGSL;
            }
          acc = fabs (2 * zeta * d.w * y[1] + d.w * d.w * y[0]);
          if (acc > peak)
            peak = acc;
        }
      gsl_odeiv2_driver_free (drv);
      srs[i] = peak / ISO_MOUNT_G0;
    }
  return CONT_OK;
}
