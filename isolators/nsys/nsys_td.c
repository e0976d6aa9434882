/* isolators/nsys/nsys_td.c -- hybrid stick/slip time integration of n-DOF
 * systems with hysteretic elements.
 *
 * Part of isocont (libiso).  The generalisation of fric_td_steady
 * (elements.h) to an nsys with m Jenkins / HSLDS-slider elements:
 *
 *   M q'' = f_ex(t) + k_b z + c_b z' - C q' - K q - sum_e w_e f_e,
 *
 * smooth elements as in the HB force, hysteretic element k with slider
 * displacement s_k (file units) and spring deflection e_k = r_k - s_k:
 *   stuck (s_k' = 0, |e_k| < y_k):  f = fscale g(e_k / lscale),
 *   slipping (e_k = +-y_k):          f = +-fs,
 * y_k the yield deflection (elements.h, scaled as in the HB force).  The
 * hybrid integrator of elements.h (elem_hybrid: GSL odeiv2 rk8pd)
 * integrates (q, q'); after every step the mode conditions
 *   stuck:    |e_k| - y_k          (slip onset when it reaches 0 and r_k'
 *                                   moves further out),
 *   slipping: -sgn(slip) r_k'      (stick onset: slip velocity through 0)
 * are checked, the earliest violation located by Illinois regula falsi
 * on single steps from the step start, and the element that triggered it
 * switched (a stick onset keeps slipping when the stuck acceleration
 * r_k'' still points outwards: a touch of r_k' = 0).  Integration runs
 * period by period until the change of (q, q', e) per period, extrapolated
 * with the observed contraction, is below the tolerance; then one period
 * is sampled at the plan's phases and projected on its harmonics.
 *
 * State y = (q, q', s_1..s_m) (iso_model nstate = 2 ndof + m); y[0] NaN:
 * q, q' from the HB solution X at theta = 0 and s_k from the steady
 * deflection of the hysteretic AFT (fric_aft) at theta = 0.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "nsys.h"
#include "nsys_internal.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct
{
  const nsys *S;
  double *p;     /* copy of the parameter vector      */
  double Om;
  size_t n, m;   /* DOFs, hysteretic elements          */
  size_t *hix;   /* element index of hysteretic k      */
  fric_elem *fe; /* m                                  */
  double *ls, *fsc, *yld; /* scales, yield (file units)  */
  int *mode;     /* m: FRIC_STUCK / SLIP_POS / SLIP_NEG */
  double *s;     /* m: slider displacements            */
  double *L;     /* n*n Cholesky factor of M (lower)   */
  double *C;     /* n*n                                */
  double *F;     /* n scratch                          */
  double *dy;    /* 2n scratch (event switch)          */
} ntd;

/* r and r' of element e at state y (q, q') and time t. */
static void
elem_r (const ntd *c, const nsys_element *e, double t, const double y[],
        double *r, double *rd)
{
  size_t i;
  double z, dz;
  nsys_base_motion (c->S, c->p, c->Om * t, &z, &dz);
  *r = e->wb * z;
  *rd = e->wb * dz;
  for (i = 0; i < c->n; i++)
    if (e->w[i] != 0.0)
      {
        *r += e->w[i] * y[i];
        *rd += e->w[i] * y[c->n + i];
      }
}

static double
hyst_force (const ntd *c, size_t k, double r)
{
  if (c->mode[k] == FRIC_STUCK)
    return c->fsc[k] * fric_g (&c->fe[k], (r - c->s[k]) / c->ls[k], NULL);
  return (c->mode[k] == FRIC_SLIP_POS ? 1.0 : -1.0) * c->fsc[k] * c->fe[k].fs;
}

static int
ntd_rhs (double t, const double y[], double dy[], void *params)
{
  ntd *c = params;
  const nsys *S = c->S;
  size_t n = c->n, i, l, ie, k = 0;
  double *F = c->F;
  nsys_excitation_time (S, c->p, c->Om * t, F);
  for (i = 0; i < n; i++)
    for (l = 0; l < n; l++)
      F[i] -= c->C[i * n + l] * y[n + l] + S->K[i * n + l] * y[l];
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      double r, rd, f, d1, d2;
      elem_r (c, e, t, y, &r, &rd);
      if (nsys_elem_hysteretic (e))
        f = hyst_force (c, k++, r);
      else if (nsys_smooth_eval (e, c->p, r, rd, &f, &d1, &d2))
        return GSL_EBADFUNC;
      for (i = 0; i < n; i++)
        F[i] -= e->w[i] * f;
    }
  /* M a = F with M = L L^T */
  for (i = 0; i < n; i++)
    {
      double acc = F[i];
      for (l = 0; l < i; l++)
        acc -= c->L[i * n + l] * F[l];
      F[i] = acc / c->L[i * n + i];
    }
  for (i = n; i-- > 0;)
    {
      double acc = F[i];
      for (l = i + 1; l < n; l++)
        acc -= c->L[l * n + i] * F[l];
      F[i] = acc / c->L[i * n + i];
    }
  for (i = 0; i < n; i++)
    {
      dy[i] = y[n + i];
      dy[n + i] = F[i];
    }
  return GSL_SUCCESS;
}

/* sum |w_i q_i'| + |wb z'|: the scale of the rounding of r'. */
static double
vel_scale (const ntd *c, const nsys_element *e, double t, const double y[])
{
  size_t i;
  double z, dz, a;
  nsys_base_motion (c->S, c->p, c->Om * t, &z, &dz);
  a = fabs (e->wb * dz);
  for (i = 0; i < c->n; i++)
    a += fabs (e->w[i] * y[c->n + i]);
  return a;
}

/* Largest mode violation (> 0: some mode has ended) and its element. */
static double
ntd_phi (const ntd *c, double t, const double y[], size_t *kmax)
{
  const nsys *S = c->S;
  size_t ie, k = 0;
  double best = -INFINITY;
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      double r, rd, ph;
      if (!nsys_elem_hysteretic (e))
        continue;
      elem_r (c, e, t, y, &r, &rd);
      if (c->mode[k] == FRIC_STUCK)
        {
          double tol = 1e-12 * c->yld[k]
                       + 64 * DBL_EPSILON * (fabs (r) + fabs (c->s[k]));
          ph = fabs (r - c->s[k]) - c->yld[k] - tol;
        }
      else
        {
          /* less the rounding of r' (zeroed at stick onsets) */
          double tol = 64 * DBL_EPSILON * (vel_scale (c, e, t, y) + 1e-300);
          ph = -(c->mode[k] == FRIC_SLIP_POS ? 1.0 : -1.0) * rd - tol;
        }
      /* scale-free comparison between elements */
      ph /= c->yld[k] * (c->mode[k] == FRIC_STUCK ? 1.0 : c->Om);
      if (ph > best)
        {
          best = ph;
          if (kmax)
            *kmax = k;
        }
      k++;
    }
  return best;
}

/* ntd_phi as the integrator's mode condition. */
static double
ntd_phi_cb (void *ctx, double t, const double y[])
{
  return ntd_phi (ctx, t, y, NULL);
}

/* The mode change of the element that triggered the located event. */
static void
ntd_switch (void *ctx, double t, double yv[])
{
  ntd *c = ctx;
  size_t k = 0;
  const nsys_element *e;
  double r, rd;
  ntd_phi (c, t, yv, &k);
  e = &c->S->elem[c->hix[k]];
  elem_r (c, e, t, yv, &r, &rd);
  if (c->mode[k] == FRIC_STUCK)
    {
      int sig = r - c->s[k] > 0 ? 1 : -1;
      if (sig * rd >= 0)
        c->mode[k] = sig > 0 ? FRIC_SLIP_POS : FRIC_SLIP_NEG;
    }
  else
    {
      int sig = c->mode[k] == FRIC_SLIP_POS ? 1 : -1, m_old = c->mode[k];
      double s_old = c->s[k], rdd, z, dz, ww = 0.0;
      size_t i;
      /* stick onset: the slip velocity r' is zero by definition; remove
       * the location error by the least change of q' (as u' = 0 in
       * fric_td_steady), so that a touch does not re-trigger */
      for (i = 0; i < c->n; i++)
        ww += e->w[i] * e->w[i];
      for (i = 0; i < c->n; i++)
        yv[c->n + i] -= rd * e->w[i] / ww;
      c->s[k] = r - sig * c->yld[k];
      c->mode[k] = FRIC_STUCK;
      ntd_rhs (t, yv, c->dy, c);
      /* r'' = w . q'' + wb z'' (z'' = -Om^2 z) */
      nsys_base_motion (c->S, c->p, c->Om * t, &z, &dz);
      rdd = -e->wb * c->Om * c->Om * z;
      for (i = 0; i < c->n; i++)
        rdd += e->w[i] * c->dy[c->n + i];
      if (sig * rdd > 0)
        {
          c->mode[k] = m_old;
          c->s[k] = s_old;
        }
    }
}

/* Spring deflection of hysteretic element k at (t, y). */
static double
ntd_edef (void *ctx, double t, const double y[], size_t k)
{
  const ntd *c = ctx;
  double r, rd;
  if (c->mode[k] != FRIC_STUCK)
    return (c->mode[k] == FRIC_SLIP_POS ? 1.0 : -1.0) * c->yld[k];
  elem_r (c, &c->S->elem[c->hix[k]], t, y, &r, &rd);
  return r - c->s[k];
}

/* Slider displacements of the steady HB solution X at theta = 0. */
static int
state_from_hb (ntd *c, const hb_plan *hp, const double X[], double y[])
{
  size_t n = c->n, nt = hb_plan_nt (hp), j, i, k;
  double *q, *dq, *u, *ud, *f;
  int st;
  q = malloc ((2 * nt * n + 3 * nt) * sizeof *q);
  if (q == NULL)
    return CONT_ENOMEM;
  dq = q + nt * n;
  u = dq + nt * n;
  ud = u + nt;
  f = ud + nt;
  st = hb_to_time (hp, X, q, dq);
  if (st == CONT_OK)
    {
      for (i = 0; i < n; i++)
        {
          y[i] = q[i];
          y[n + i] = c->Om * dq[i];
        }
      for (k = 0; k < c->m; k++)
        {
          const nsys_element *e = &c->S->elem[c->hix[k]];
          int mode0 = FRIC_STUCK;
          double e0 = 0.0;
          for (j = 0; j < nt; j++)
            {
              /* theta_j = 2 pi j / nt: z and dz/dtheta */
              double z, dz, th = 2.0 * M_PI * (double) j / (double) nt;
              nsys_base_motion (c->S, c->p, th, &z, &dz);
              u[j] = e->wb * z;
              ud[j] = e->wb * dz / c->Om;
              for (i = 0; i < n; i++)
                {
                  u[j] += e->w[i] * q[j * n + i];
                  ud[j] += e->w[i] * dq[j * n + i];
                }
              u[j] /= c->ls[k];
              ud[j] /= c->ls[k];
            }
          fric_aft (&c->fe[k], nt, u, ud, 1.0, 0, f, NULL, NULL, &mode0, &e0);
          y[2 * n + k] = c->ls[k] * (u[0] - e0);
        }
    }
  free (q);
  return st;
}

/* Copies p, factors M = L L^T, forms C and the hysteretic elements of
 * c (its arrays allocated).  Returns CONT_OK, or CONT_EINVAL (M not
 * positive definite, an element outside its domain). */
static int
ntd_setup (ntd *c, const double p[])
{
  const nsys *S = c->S;
  size_t n = c->n, i, j, k, ie;
  memcpy (c->p, p, (1 + S->nparams) * sizeof *c->p);
  /* M = L L^T, C */
  memcpy (c->L, S->M, n * n * sizeof *c->L);
  for (i = 0; i < n; i++)
    for (j = 0; j <= i; j++)
      {
        double acc = c->L[i * n + j];
        for (k = 0; k < j; k++)
          acc -= c->L[i * n + k] * c->L[j * n + k];
        if (i == j)
          {
            if (!(acc > 0))
              return CONT_EINVAL;
            c->L[i * n + i] = sqrt (acc);
          }
        else
          c->L[i * n + j] = acc / c->L[j * n + j];
      }
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++)
      c->L[i * n + j] = 0.0;
  if (S->rayleigh)
    {
      double al = nsys_value_eval (S->alpha, p);
      double be = nsys_value_eval (S->beta, p);
      for (i = 0; i < n * n; i++)
        c->C[i] = al * S->M[i] + be * S->K[i];
    }
  else
    memcpy (c->C, S->C, n * n * sizeof *c->C);
  for (ie = 0, k = 0; ie < S->nelem; ie++)
    if (nsys_elem_hysteretic (&S->elem[ie]))
      {
        double jsc;
        c->hix[k] = ie;
        if (nsys_hyst_elem (&S->elem[ie], p, &c->fe[k], &c->ls[k],
                            &c->fsc[k], &jsc))
          return CONT_EINVAL;
        c->yld[k] = c->ls[k] * c->fe[k].y;
        k++;
      }
  return CONT_OK;
}

/* Initial modes and slider displacements from y = (q, q', s) at t = 0:
 * an element at (or, by rounding, beyond) its yield deflection slips if
 * it moves further out, else it is stuck with a clamped slider. */
static void
ntd_modes_init (ntd *c, const double y[])
{
  size_t k, N = 2 * c->n;
  for (k = 0; k < c->m; k++)
    {
      double r, rd, e;
      elem_r (c, &c->S->elem[c->hix[k]], 0.0, y, &r, &rd);
      e = r - y[N + k];
      c->mode[k] = FRIC_STUCK;
      c->s[k] = y[N + k];
      if (e >= c->yld[k] * (1.0 - 1e-12))
        {
          c->s[k] = r - c->yld[k];
          if (rd > 0)
            c->mode[k] = FRIC_SLIP_POS;
        }
      else if (e <= -c->yld[k] * (1.0 - 1e-12))
        {
          c->s[k] = r + c->yld[k];
          if (rd < 0)
            c->mode[k] = FRIC_SLIP_NEG;
        }
    }
}

int
nsys_td_integrate (const void *data, const double p[], const hb_plan *hp,
                   double y[], double X[])
{
  const nsys *S = data ? *(const nsys *const *) data : NULL;
  ntd ctx, *c = &ctx;
  elem_hybrid_problem pb;
  elem_hybrid *H = NULL;
  fric_td_params par = fric_td_params_default ();
  size_t n, m = 0, N, nt, i, k, np = 0, ie;
  double *qs = NULL;
  int st = CONT_OK, steady = 0;
  void *blk = NULL;
  if (S == NULL || p == NULL || hp == NULL || y == NULL || X == NULL
      || !(p[0] > 0) || hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  if (nsys_has_loss (S))
    return CONT_ENOTSUP;
  n = S->ndof;
  N = 2 * n;
  nt = hb_plan_nt (hp);
  for (ie = 0; ie < S->nelem; ie++)
    m += nsys_elem_hysteretic (&S->elem[ie]) != 0;
  memset (c, 0, sizeof *c);
  par.max_events = 1000000;
  c->S = S;
  c->Om = p[0];
  c->n = n;
  c->m = m;
  /* one block for all scratch */
  {
    size_t nd = (1 + S->nparams) + m * 4 + 2 * n * n + n + N + nt * n;
    blk = malloc (m * sizeof (fric_elem) + nd * sizeof (double)
                  + m * (sizeof (size_t) + sizeof (int)) + 1);
    if (blk == NULL)
      return CONT_ENOMEM;
    c->fe = blk;
    c->p = (double *) (c->fe + m);
    c->ls = c->p + 1 + S->nparams;
    c->fsc = c->ls + m;
    c->yld = c->fsc + m;
    c->s = c->yld + m;
    c->L = c->s + m;
    c->C = c->L + n * n;
    c->F = c->C + n * n;
    c->dy = c->F + n;
    qs = c->dy + N;
    c->hix = (size_t *) (qs + nt * n);
    c->mode = (int *) (c->hix + m);
  }
  st = ntd_setup (c, p);
  if (st != CONT_OK)
    goto done;
  if (isnan (y[0]))
    {
      st = state_from_hb (c, hp, X, y);
      if (st != CONT_OK)
        goto done;
    }
  for (i = 0; i < N + m; i++)
    if (!isfinite (y[i]))
      {
        st = CONT_EINVAL;
        goto done;
      }
  ntd_modes_init (c, y);
  /* (q, q') compared directly, the deflections e_k on the scales
   * y_k + |e_k| */
  pb.dim = N;
  pb.rhs = ntd_rhs;
  pb.phi = ntd_phi_cb;
  pb.event = ntd_switch;
  pb.m = m;
  pb.edef = ntd_edef;
  pb.eoff = c->yld;
  pb.ctx = c;
  H = elem_hybrid_alloc (&pb, &par, 2.0 * M_PI / c->Om);
  if (H == NULL)
    {
      st = CONT_ENOMEM;
      goto done;
    }
  st = elem_hybrid_steady (H, y, nt, n, qs, &steady, &np);
  if (st != CONT_OK)
    goto done;
  st = hb_from_time (hp, qs, X);
  if (st == CONT_OK && !steady)
    st = CONT_EMAXITER;
  for (k = 0; k < m; k++)
    {
      double r, rd, t = elem_hybrid_time (H);
      elem_r (c, &S->elem[c->hix[k]], t, y, &r, &rd);
      y[N + k] = r - ntd_edef (c, t, y, k);
    }
done:
  elem_hybrid_free (H);
  free (blk);
  return st;
}
