/* isolators/core/iso_static.c -- the static equilibrium as the start of a
 * harmonic-balance solve (iso_static_guess, iso.h).
 *
 * Part of isocont.  On a plan with harmonic 0 the rows of the mean,
 *
 *   R_0(c0) = K c0 + (1/nt) sum_j f(q(theta_j)) - F_0 = 0,
 *
 * are solved for the means c0 (one per DOF), the other coefficients of
 * X held.  A model with a constant load (load deviation of the QZS
 * isolator, a constant term of a polynomial spring) has its mean far from
 * 0, and at X = 0 an exactly quasi-zero-stiffness spring has dR_0/dc0 = 0:
 * plain Newton from X = 0 cannot move.  The step solves
 *
 *   (dR_0/dc0 + mu I) d = -R_0,
 *
 * mu a stiffness: started at the largest diagonal entry of K, M Omega^2,
 * C Omega and dR_0/dc0 (so the first step at zero stiffness is the
 * relaxation d = -R_0 / mu along the load), divided by 10 after a step
 * that decreases max |R_0| and multiplied by 10 after one that does not;
 * as mu -> 0 it is Newton's method, with its quadratic convergence.
 * Where the mean block of dR/dX is then still singular (zero stiffness
 * at rest without a load), one step of the whole system with mu on the
 * mean diagonal moves the harmonics off zero (static_unstick).
 * doc/methods.md, "The harmonic set a model needs". */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "iso.h"

/* |R_0| below this fraction of the largest residual row: nothing to do. */
#define STATIC_NEGLIGIBLE 1e-12
/* converged: max |R_0| below this fraction of the start's residual */
#define STATIC_TOL 1e-12
#define STATIC_MAXIT 200
/* mu is kept in [STATIC_MU_MIN, STATIC_MU_MAX] times the stiffness scale */
#define STATIC_MU_MIN 1e-14
#define STATIC_MU_MAX 1e14
/* the mean block counts as singular with a pivot below this times the
 * stiffness scale */
#define STATIC_SINGULAR 1e-10

typedef struct
{
  hb_model *hm;
  const double *p;
  size_t n, nd;
  size_t *idx;        /* the mean of each DOF in X                    */
  double *R, *Rt, *J, *A, *b, *x, *xt;
} static_ws;

static void
ws_free (static_ws *w)
{
  free (w->idx);
  free (w->R);
  free (w->Rt);
  free (w->J);
  free (w->A);
  free (w->b);
  free (w->x);
  free (w->xt);
}

/* max |R_i| over the mean rows (mean = 1) or over the other rows
 * (mean = 0). */
static double
rows_max (const static_ws *w, const double R[], int mean)
{
  double m = 0.0;
  size_t i, k;
  if (mean)
    {
      for (k = 0; k < w->nd; k++)
        m = fmax (m, fabs (R[w->idx[k]]));
      return m;
    }
  for (i = 0; i < w->n; i++)
    {
      int is_mean = 0;
      for (k = 0; k < w->nd; k++)
        is_mean |= (w->idx[k] == i);
      if (!is_mean)
        m = fmax (m, fabs (R[i]));
    }
  return m;
}

/* Solves A d = b (nd x nd, row-major, overwritten; d into b) by Gaussian
 * elimination with partial pivoting.  Returns 0, or 1 if singular (a
 * pivot of magnitude <= tol). */
static int
solve_small (double *A, double *b, size_t nd, double tol)
{
  size_t i, j, k;
  for (k = 0; k < nd; k++)
    {
      size_t piv = k;
      for (i = k + 1; i < nd; i++)
        if (fabs (A[i * nd + k]) > fabs (A[piv * nd + k]))
          piv = i;
      if (!(fabs (A[piv * nd + k]) > tol))
        return 1;
      if (piv != k)
        {
          double t;
          for (j = 0; j < nd; j++)
            {
              t = A[k * nd + j];
              A[k * nd + j] = A[piv * nd + j];
              A[piv * nd + j] = t;
            }
          t = b[k];
          b[k] = b[piv];
          b[piv] = t;
        }
      for (i = k + 1; i < nd; i++)
        {
          double f = A[i * nd + k] / A[k * nd + k];
          for (j = k; j < nd; j++)
            A[i * nd + j] -= f * A[k * nd + j];
          b[i] -= f * b[k];
        }
    }
  for (k = nd; k-- > 0;)
    {
      double s = b[k];
      for (j = k + 1; j < nd; j++)
        s -= A[k * nd + j] * b[j];
      b[k] = s / A[k * nd + k];
    }
  for (k = 0; k < nd; k++)
    if (!isfinite (b[k]))
      return 1;
  return 0;
}

/* The stiffness scale of the step: the largest diagonal entry of K,
 * M Omega^2 and C Omega (the linear part, at p) and of dR_0/dc0 at the
 * start (in w->J); 1 if all vanish. */
static double
stiffness_scale (const static_ws *w)
{
  const hb_system *sys = hb_model_system (w->hm);
  size_t nd = w->nd, i;
  double s = 0.0, om = 0.0;
  double *M = malloc (3 * nd * nd * sizeof *M);
  for (i = 0; i < nd; i++)
    s = fmax (s, fabs (w->J[w->idx[i] * w->n + w->idx[i]]));
  if (sys->iomega < sys->np)
    om = fabs (w->p[sys->iomega]);
  if (M != NULL && sys->mck != NULL
      && sys->mck (nd, sys->np, w->p, M, M + nd * nd, M + 2 * nd * nd,
                   sys->params)
             == CONT_OK)
    for (i = 0; i < nd; i++)
      {
        size_t d = i * nd + i;
        s = fmax (s, fabs (M[2 * nd * nd + d]));
        s = fmax (s, fabs (M[d]) * om * om);
        s = fmax (s, fabs (M[nd * nd + d]) * om);
      }
  free (M);
  return (s > 0.0 && isfinite (s)) ? s : 1.0;
}

/* The regularised Newton iteration from w->x (residual in w->R).
 * Returns CONT_OK (converged, the means in w->x) or CONT_ENOCONV. */
static int
static_iterate (static_ws *w, double tol)
{
  size_t it, i, j, nd = w->nd, n = w->n;
  double r = rows_max (w, w->R, 1), scale, mu;
  int fresh = 1;
  if (hb_model_jacobian (w->hm, w->x, w->p, 0, w->J, NULL) != CONT_OK)
    return CONT_ENOCONV;
  scale = stiffness_scale (w);
  mu = scale;
  for (it = 0; it < STATIC_MAXIT && r > tol; it++)
    {
      double rt;
      if (!fresh
          && hb_model_jacobian (w->hm, w->x, w->p, 0, w->J, NULL) != CONT_OK)
        return CONT_ENOCONV;
      fresh = 1;
      for (i = 0; i < nd; i++)
        {
          for (j = 0; j < nd; j++)
            w->A[i * nd + j] = w->J[w->idx[i] * n + w->idx[j]];
          w->A[i * nd + i] += mu;
          w->b[i] = -w->R[w->idx[i]];
        }
      rt = HUGE_VAL;
      if (solve_small (w->A, w->b, nd, 0.0) == 0)
        {
          memcpy (w->xt, w->x, n * sizeof *w->xt);
          for (i = 0; i < nd; i++)
            w->xt[w->idx[i]] += w->b[i];
          if (hb_model_residual (w->hm, w->xt, w->p, w->Rt) == CONT_OK)
            rt = rows_max (w, w->Rt, 1);
        }
      if (isfinite (rt) && rt < r)
        {
          double *t = w->x;
          w->x = w->xt;
          w->xt = t;
          t = w->R;
          w->R = w->Rt;
          w->Rt = t;
          r = rt;
          fresh = 0;
          mu = (mu / 10.0 < STATIC_MU_MIN * scale) ? 0.0 : mu / 10.0;
        }
      else
        {
          mu = fmax (10.0 * mu, STATIC_MU_MIN * scale);
          if (mu > STATIC_MU_MAX * scale)
            return CONT_ENOCONV;
        }
    }
  return r <= tol ? CONT_OK : CONT_ENOCONV;
}

/* At w->x the mean block of dR/dX may be singular: zero stiffness at
 * rest (the exact QZS spring at X = 0 without a load, on all
 * harmonics), where Newton's method cannot start.  Then one step of the
 * whole system with mu = the stiffness scale on the mean diagonal,
 * (J + mu P_0) d = -R, moves the harmonics to the linearised response,
 * where the mean has stiffness; it is kept if it lowers max |R|.  Returns
 * 1 when w->x changed, else 0. */
static int
static_unstick (static_ws *w)
{
  size_t n = w->n, nd = w->nd, i, j;
  double scale, r, rt;
  double *A, *d;
  int moved = 0;
  if (hb_model_jacobian (w->hm, w->x, w->p, 0, w->J, NULL) != CONT_OK)
    return 0;
  scale = stiffness_scale (w);
  for (i = 0; i < nd; i++)
    for (j = 0; j < nd; j++)
      w->A[i * nd + j] = w->J[w->idx[i] * n + w->idx[j]];
  for (i = 0; i < nd; i++)
    w->b[i] = 0.0;
  if (solve_small (w->A, w->b, nd, STATIC_SINGULAR * scale) == 0)
    return 0; /* the mean has stiffness: Newton can start here */
  A = malloc (n * n * sizeof *A);
  d = malloc (n * sizeof *d);
  if (A != NULL && d != NULL)
    {
      memcpy (A, w->J, n * n * sizeof *A);
      for (i = 0; i < nd; i++)
        A[w->idx[i] * n + w->idx[i]] += scale;
      for (i = 0; i < n; i++)
        d[i] = -w->R[i];
      r = fmax (rows_max (w, w->R, 0), rows_max (w, w->R, 1));
      if (solve_small (A, d, n, 0.0) == 0)
        {
          for (i = 0; i < n; i++)
            w->xt[i] = w->x[i] + d[i];
          if (hb_model_residual (w->hm, w->xt, w->p, w->Rt) == CONT_OK)
            {
              rt = fmax (rows_max (w, w->Rt, 0), rows_max (w, w->Rt, 1));
              if (isfinite (rt) && rt < r)
                {
                  memcpy (w->x, w->xt, n * sizeof *w->x);
                  moved = 1;
                }
            }
        }
    }
  free (A);
  free (d);
  return moved;
}

int
iso_static_guess (hb_model *hm, const double p[], double X[])
{
  const hb_plan *hp;
  static_ws w;
  size_t i;
  double r0, rh;
  int st;
  if (hm == NULL || p == NULL || X == NULL)
    return CONT_EINVAL;
  hp = hb_model_plan (hm);
  if (hb_plan_index (hp, 0, HB_MEAN, 0) == (size_t) -1)
    return CONT_OK; /* no harmonic 0: nothing to solve */
  memset (&w, 0, sizeof w);
  w.hm = hm;
  w.p = p;
  w.n = hb_plan_size (hp);
  w.nd = hb_plan_ndof (hp);
  w.idx = malloc (w.nd * sizeof *w.idx);
  w.R = malloc (w.n * sizeof *w.R);
  w.Rt = malloc (w.n * sizeof *w.Rt);
  w.J = malloc (w.n * w.n * sizeof *w.J);
  w.A = malloc (w.nd * w.nd * sizeof *w.A);
  w.b = malloc (w.nd * sizeof *w.b);
  w.x = malloc (w.n * sizeof *w.x);
  w.xt = malloc (w.n * sizeof *w.xt);
  if (w.idx == NULL || w.R == NULL || w.Rt == NULL || w.J == NULL
      || w.A == NULL || w.b == NULL || w.x == NULL || w.xt == NULL)
    {
      ws_free (&w);
      return CONT_ENOMEM;
    }
  for (i = 0; i < w.nd; i++)
    w.idx[i] = hb_plan_index (hp, 0, HB_MEAN, i);
  memcpy (w.x, X, w.n * sizeof *X);
  st = hb_model_residual (hm, w.x, p, w.R);
  if (st != CONT_OK)
    {
      ws_free (&w);
      return st;
    }
  r0 = rows_max (&w, w.R, 1);
  rh = rows_max (&w, w.R, 0);
  if (!isfinite (r0) || !isfinite (rh))
    st = CONT_ENOCONV;
  else if (r0 > STATIC_NEGLIGIBLE * rh)
    st = static_iterate (&w, STATIC_TOL * fmax (r0, rh));
  if (st == CONT_OK)
    {
      static_unstick (&w);
      memcpy (X, w.x, w.n * sizeof *X);
    }
  ws_free (&w);
  return st;
}
