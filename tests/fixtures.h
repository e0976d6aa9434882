/* tests/fixtures.h -- systems shared by several test programs (static
 * inline: a program uses what it needs, the rest costs nothing).
 *
 * The one-DOF oscillator with the damping ratio at p[1]:
 *   M = 1, C = 2 p[1], K = 1
 * and on it the Duffing oscillator of doc/models.md, in p = (Omega, zeta,
 * beta, F):
 *   x'' + 2 zeta x' + x + beta x^3 = F cos(Omega tau).
 * nsys helpers: a value that refers to parameter ip.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISOCONT_TESTS_FIXTURES_H
#define ISOCONT_TESTS_FIXTURES_H

#include <stddef.h>
#include "hb.h"

/* Parameters of the Duffing fixture. */
enum
{
  FX_OMEGA = 0,
  FX_ZETA,
  FX_BETA,
  FX_F,
  FX_DUFFING_NP
};

/* hb_mck_fn of the oscillator M = 1, C = 2 p[1], K = 1. */
static inline int
fx_osc_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
            double K[], void *params)
{
  (void) ndof, (void) np, (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[FX_ZETA];
  K[0] = 1.0;
  return 0;
}

/* hb_force_fn of the Duffing spring f = beta q^3 (df/dq = 3 beta q^2). */
static inline int
fx_duffing_force (size_t ndof, size_t nt, const double theta[],
                  const double q[], const double qd[], size_t np,
                  const double p[], double f[], double df_dq[],
                  double df_dqd[], void *params)
{
  size_t j;
  (void) ndof, (void) theta, (void) qd, (void) np, (void) df_dqd, (void) params;
  for (j = 0; j < nt; j++)
    {
      f[j] = p[FX_BETA] * q[j] * q[j] * q[j];
      if (df_dq)
        df_dq[j] = 3.0 * p[FX_BETA] * q[j] * q[j];
    }
  return 0;
}

/* hb_excite_fn: F cos(Omega tau). */
static inline int
fx_duffing_excite (const hb_plan *hp, double omega, size_t np,
                   const double p[], double Fex[], void *params)
{
  (void) omega, (void) np, (void) params;
  Fex[hb_plan_index (hp, 1, HB_COS, 0)] = p[FX_F];
  return 0;
}

/* The Duffing oscillator as an hb_system (pointwise force, local
 * Jacobian). */
static inline hb_system
fx_duffing_system (void)
{
  hb_system sys = { 0 };
  sys.ndof = 1;
  sys.np = FX_DUFFING_NP;
  sys.iomega = FX_OMEGA;
  sys.mck = fx_osc_mck;
  sys.force = fx_duffing_force;
  sys.force_jac = HB_JAC_LOCAL;
  sys.excite = fx_duffing_excite;
  return sys;
}

#ifdef ISO_NSYS_H
/* An nsys value that refers to parameter ip (the value field unused). */
static inline nsys_value
fx_nsys_param (int ip)
{
  nsys_value x;
  x.v = 0.0;
  x.ip = ip;
  return x;
}
#endif

#endif /* ISOCONT_TESTS_FIXTURES_H */
