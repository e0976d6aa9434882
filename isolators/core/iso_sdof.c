/* isolators/core/iso_sdof.c -- the shared pieces of the single-DOF
 * models (see iso_sdof.h; doc/models.md, "Conventions").
 *
 * Part of isocont.
 */
#include <math.h>
#include <string.h>

#include "iso_resolve.h"
#include "iso_sdof.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define ISO_SDOF_XMAX_SAMPLES 256
#define ISO_SDOF_XMAX_ITER 60

void
iso_sdof_mck_fill (double M[], double C[], double K[], double xi, double k)
{
  M[0] = 1.0;
  C[0] = 2.0 * xi;
  K[0] = k;
}

int
iso_sdof_mck_checked (size_t ndof, size_t np, size_t npmin,
                      const double p[], size_t ixi, double M[], double C[],
                      double K[])
{
  if (ndof != 1 || np < npmin)
    return CONT_EINVAL;
  iso_sdof_mck_fill (M, C, K, p[ixi], 1.0);
  return CONT_OK;
}

int
iso_sdof_unit_mck (size_t ndof, size_t np, const double p[], double M[],
                   double C[], double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  iso_sdof_mck_fill (M, C, K, p[1], 1.0);
  return 0;
}

int
iso_sdof_base_excite (const hb_plan *hp, double omega, double Zhat,
                      double Fex[])
{
  size_t ib = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ib == (size_t) -1)
    return -1;
  Fex[ib] = omega * omega * Zhat;
  return 0;
}

void
iso_sdof_system (hb_system *sys, size_t np, hb_mck_fn mck,
                 hb_excite_fn excite, void *params)
{
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = np;
  sys->iomega = 0;
  sys->mck = mck;
  sys->force = NULL;
  sys->force_jac = HB_JAC_NONE;
  sys->fdres = NULL;
  sys->fdres_jac = 0;
  sys->excite = excite;
  sys->params = params;
}

double
iso_sdof_omega0 (const iso_param_info *params, size_t n, size_t im,
                 size_t ik, size_t nset, const char *const names[],
                 const double values[])
{
  double v[ISO_SDOF_MAXTAB];
  if (n > ISO_SDOF_MAXTAB)
    return NAN;
  iso_param_values (params, n, nset, names, values, v);
  if (!(v[im] > 0.0) || !(v[ik] > 0.0))
    return NAN;
  return sqrt (v[ik] / v[im]);
}

/* x(theta) = u(theta) + zhat sin(theta) and its theta-derivative. */
static int
sdof_abs (const hb_plan *hp, const double X[], double zhat, double th,
          double *x, double *dx)
{
  double q, dq;
  int st = hb_eval (hp, X, th, &q, &dq);
  if (st != CONT_OK)
    return st;
  *x = q + zhat * sin (th);
  *dx = dq + zhat * cos (th);
  return CONT_OK;
}

int
iso_sdof_absmax (const hb_plan *hp, const double X[], double zhat,
                 int nsamp, int niter, double *xmax)
{
  double best = -1.0, tb = 0.0, h = 2.0 * M_PI / nsamp;
  double lo, hi, x, dx, xh, dxh, slo, shi;
  int i, st;
  for (i = 0; i < nsamp; i++)
    {
      double th = h * i;
      if ((st = sdof_abs (hp, X, zhat, th, &x, &dx)) != CONT_OK)
        return st;
      if (fabs (x) > best)
        {
          best = fabs (x);
          tb = th;
        }
    }
  lo = tb - h;
  hi = tb + h;
  if ((st = sdof_abs (hp, X, zhat, lo, &x, &dx)) != CONT_OK
      || (st = sdof_abs (hp, X, zhat, hi, &xh, &dxh)) != CONT_OK)
    return st;
  slo = x >= 0 ? dx : -dx;
  shi = xh >= 0 ? dxh : -dxh;
  if (slo > 0.0 && shi < 0.0)
    for (i = 0; i < niter; i++)
      {
        double mid = 0.5 * (lo + hi), sm;
        if ((st = sdof_abs (hp, X, zhat, mid, &x, &dx)) != CONT_OK)
          return st;
        if (fabs (x) > best)
          best = fabs (x);
        sm = x >= 0 ? dx : -dx;
        if (sm > 0.0)
          lo = mid;
        else
          hi = mid;
      }
  *xmax = best;
  return CONT_OK;
}

int
iso_sdof_output_base (const hb_plan *hp, const double X[], double zh,
                      iso_output *out)
{
  double a1, b1, x0;
  int st;
  if (!(zh > 0) || iso_sdof_harmonic1 (hp, X, &a1, &b1, &x0) != CONT_OK)
    return CONT_EINVAL;
  out->A1 = hypot (a1, b1 + zh) / zh;
  out->phase_deg = atan2 (a1, b1 + zh) * 180.0 / M_PI;
  out->Tr = hypot (a1, b1) / zh;
  out->mean = x0 / zh;
  st = iso_sdof_absmax (hp, X, zh, ISO_SDOF_XMAX_SAMPLES, ISO_SDOF_XMAX_ITER,
                        &out->xmax);
  if (st != CONT_OK)
    return st;
  out->xmax /= zh;
  return CONT_OK;
}
