/* libcont/td.c -- time-domain validation of harmonic-balance results.
 *
 * Part of isocont.  The first-order form of
 *     M q'' + C q' + K q + f_nl(theta, q, q') = f_ex(theta),  theta = omega tau,
 * y = (q, q'), y' = (q', M^-1 (f_ex - C q' - K q - f_nl)), is integrated
 * with GSL odeiv2 rk8pd under the standard error control (epsabs,
 * epsrel on y).  M is factorised once per call (LU); f_ex is
 * synthesised from the system's excitation coefficients on a plan (the
 * caller's for td_steady and td_sweep, a private HB_ALL plan with
 * harmonics up to TD_EXCITE_NH for td_integrate), summing only the
 * blocks that are not zero (one cosine for a harmonic force); f_nl is the
 * system's force called with nt = 1.  Time restarts at tau = 0 every
 * period (the equations are T-periodic), so long runs lose no phase.
 *
 * Steady state: after at least min_periods periods, the state at the end
 * of a period differs from the one a period earlier by at most
 * steady_tol (1 + |y|_inf) in the max norm.  One more period is then
 * sampled at 'samples' equidistant phases and its discrete Fourier
 * coefficients on the plan's harmonics are returned:
 *     X_0 = (1/N) sum q_j,  a_k = (2/N) sum q_j cos k theta_j,
 *     b_k = (2/N) sum q_j sin k theta_j.
 *
 * Allocation: each call allocates its stepper and scratch and frees them
 * before returning (the API has no workspace object).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <float.h>
#include <lapacke.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "td.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Highest excitation harmonic that td_integrate synthesises. */
#define TD_EXCITE_NH 8

/* Bound on the integration steps of one period. */
#define TD_MAXSTEPS_PERIOD 10000000

typedef struct
{
  const hb_system *sys;
  const double *p;
  double omega, T, h;
  const hb_plan *hp;
  size_t ndof;
  double *Fex;               /* excitation coefficients on hp, or NULL   */
  double *Minv, *C, *K;      /* ndof * ndof, row-major                   */
  double *fex, *f, *r;       /* ndof                                     */
  double *yprev;             /* 2 ndof                                   */
  size_t nact;               /* non-zero excitation blocks               */
  size_t *act_k, *act_off;   /* their harmonic and offset in Fex         */
  int *act_kind;             /* HB_MEAN, HB_COS or HB_SIN                */
  double *mem;
  gsl_odeiv2_step *step;
  gsl_odeiv2_control *ctrl;
  gsl_odeiv2_evolve *evolve;
  gsl_odeiv2_system ode;
  int cb_status;
} td_ctx;

td_params
td_params_default (void)
{
  td_params par;
  par.epsabs = 1e-12;
  par.epsrel = 1e-11;
  par.min_periods = 20;
  par.max_periods = 20000;
  par.steady_tol = 1e-9;
  par.samples = 256;
  return par;
}

static int
check_params (const td_params *par)
{
  if (!(par->epsabs >= 0.0) || !(par->epsrel >= 0.0)
      || !isfinite (par->epsabs) || !isfinite (par->epsrel)
      || !(par->epsabs + par->epsrel > 0.0))
    return CONT_EINVAL;
  if (par->max_periods == 0 || par->min_periods > par->max_periods)
    return CONT_EINVAL;
  if (!(par->steady_tol > 0.0) || !isfinite (par->steady_tol))
    return CONT_EINVAL;
  return CONT_OK;
}

static int
check_system (const hb_system *sys, const double p[])
{
  size_t i;
  if (sys == NULL || sys->mck == NULL || sys->ndof == 0
      || (sys->np > 0 && p == NULL))
    return CONT_EINVAL;
  if (sys->fdres != NULL
      || (sys->force != NULL && sys->force_jac == HB_JAC_DENSE))
    return CONT_ENOTSUP;
  for (i = 0; i < sys->np; i++)
    if (!isfinite (p[i]))
      return CONT_ENAN;
  return CONT_OK;
}

static int
td_rhs (double t, const double y[], double dydt[], void *params)
{
  td_ctx *c = params;
  const hb_system *sys = c->sys;
  const size_t n = c->ndof;
  double theta = c->omega * t;
  size_t i, l;

  memset (c->fex, 0, n * sizeof (double));
  for (i = 0; i < c->nact; i++)
    {
      const double *F = c->Fex + c->act_off[i];
      double e = c->act_kind[i] == HB_MEAN  ? 1.0
                 : c->act_kind[i] == HB_COS ? cos ((double) c->act_k[i] * theta)
                                            : sin ((double) c->act_k[i] * theta);
      for (l = 0; l < n; l++)
        c->fex[l] += e * F[l];
    }
  if (sys->force != NULL)
    {
      int st = sys->force (n, 1, &theta, y, y + n, sys->np, c->p, c->f, NULL,
                           NULL, sys->params);
      if (st != 0)
        {
          c->cb_status = st;
          return GSL_EBADFUNC;
        }
    }
  else
    memset (c->f, 0, n * sizeof (double));
  for (i = 0; i < n; i++)
    {
      double s = c->fex[i] - c->f[i];
      for (l = 0; l < n; l++)
        s -= c->C[i * n + l] * y[n + l] + c->K[i * n + l] * y[l];
      c->r[i] = s;
    }
  for (i = 0; i < n; i++)
    {
      double s = 0.0;
      for (l = 0; l < n; l++)
        s += c->Minv[i * n + l] * c->r[l];
      dydt[i] = y[n + i];
      dydt[n + i] = s;
    }
  return GSL_SUCCESS;
}

static void
ctx_free (td_ctx *c)
{
  if (c->evolve != NULL)
    gsl_odeiv2_evolve_free (c->evolve);
  if (c->ctrl != NULL)
    gsl_odeiv2_control_free (c->ctrl);
  if (c->step != NULL)
    gsl_odeiv2_step_free (c->step);
  free (c->mem);
  free (c->act_k);
  free (c->act_off);
  free (c->act_kind);
  memset (c, 0, sizeof *c);
}

/* Lists the blocks of c->Fex with a non-zero coefficient. */
static int
active_blocks (td_ctx *c)
{
  const hb_plan *hp = c->hp;
  const size_t n = c->ndof, nharm = hb_plan_nharm (hp);
  size_t j, i, m = 2 * nharm;
  c->act_k = calloc (m, sizeof (size_t));
  c->act_off = calloc (m, sizeof (size_t));
  c->act_kind = calloc (m, sizeof (int));
  if (c->act_k == NULL || c->act_off == NULL || c->act_kind == NULL)
    return CONT_ENOMEM;
  c->nact = 0;
  for (j = 0; j < nharm; j++)
    {
      size_t k = hb_plan_harmonic (hp, j);
      int kinds[2], nk, t;
      if (k == 0)
        kinds[0] = HB_MEAN, nk = 1;
      else
        kinds[0] = HB_COS, kinds[1] = HB_SIN, nk = 2;
      for (t = 0; t < nk; t++)
        {
          size_t off = hb_plan_index (hp, k, kinds[t], 0);
          int nz = 0;
          for (i = 0; i < n; i++)
            if (c->Fex[off + i] != 0.0)
              nz = 1;
          if (nz)
            {
              c->act_k[c->nact] = k;
              c->act_kind[c->nact] = kinds[t];
              c->act_off[c->nact] = off;
              c->nact++;
            }
        }
    }
  return CONT_OK;
}

/* Sets up c for sys at (p, omega) with excitation on hp (may be NULL only
 * if sys->excite is NULL). */
static int
ctx_init (td_ctx *c, const hb_system *sys, const double p[], double omega,
          const hb_plan *hp, const td_params *par)
{
  const size_t n = sys->ndof;
  size_t nx = hp != NULL ? hb_plan_size (hp) : 0, i, j;
  double *M, *lu, amax = 0.0, umin = HUGE_VAL;
  lapack_int *ipiv, info;
  int st;

  memset (c, 0, sizeof *c);
  c->sys = sys;
  c->p = p;
  c->omega = omega;
  c->T = 2.0 * M_PI / omega;
  c->h = c->T / 64.0;
  c->hp = hp;
  c->ndof = n;
  /* Minv, C, K, M, lu: 5 n^2; fex, f, r: 3 n; Fex: nx; ipiv: n ints;
   * yprev: 2 n. */
  c->mem = calloc (5 * n * n + 3 * n + nx + n + 2 * n, sizeof (double));
  if (c->mem == NULL)
    return CONT_ENOMEM;
  c->Minv = c->mem;
  c->C = c->Minv + n * n;
  c->K = c->C + n * n;
  M = c->K + n * n;
  lu = M + n * n;
  c->fex = lu + n * n;
  c->f = c->fex + n;
  c->r = c->f + n;
  ipiv = (lapack_int *) (c->r + n + nx);
  c->yprev = c->r + n + nx + n;
  c->Fex = (sys->excite != NULL) ? c->r + n : NULL;

  if (sys->mck (n, sys->np, p, M, c->C, c->K, sys->params) != 0)
    return CONT_EMODEL;
  for (i = 0; i < n * n; i++)
    if (!isfinite (M[i]) || !isfinite (c->C[i]) || !isfinite (c->K[i]))
      return CONT_ENAN;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      {
        lu[i + j * n] = M[i * n + j];
        amax = fmax (amax, fabs (M[i * n + j]));
        c->Minv[i * n + j] = (i == j) ? 1.0 : 0.0;
      }
  info = LAPACKE_dgetrf_work (LAPACK_COL_MAJOR, (lapack_int) n,
                              (lapack_int) n, lu, (lapack_int) n, ipiv);
  if (info < 0)
    return CONT_ELAPACK;
  if (info > 0 || amax == 0.0)
    return CONT_ESING;
  for (i = 0; i < n; i++)
    umin = fmin (umin, fabs (lu[i + i * n]));
  if (umin <= 16.0 * DBL_EPSILON * amax)
    return CONT_ESING;
  info = LAPACKE_dgetrs_work (LAPACK_COL_MAJOR, 'N', (lapack_int) n,
                              (lapack_int) n, lu, (lapack_int) n, ipiv,
                              c->Minv, (lapack_int) n);
  if (info != 0)
    return CONT_ELAPACK;
  for (i = 0; i < n; i++) /* column-major inverse -> row-major */
    for (j = i + 1; j < n; j++)
      {
        double tmp = c->Minv[i * n + j];
        c->Minv[i * n + j] = c->Minv[j * n + i];
        c->Minv[j * n + i] = tmp;
      }

  if (c->Fex != NULL)
    {
      memset (c->Fex, 0, nx * sizeof (double));
      if (sys->excite (hp, omega, sys->np, p, c->Fex, sys->params) != 0)
        return CONT_EMODEL;
      for (i = 0; i < nx; i++)
        if (!isfinite (c->Fex[i]))
          return CONT_ENAN;
      st = active_blocks (c);
      if (st != CONT_OK)
        return st;
    }

  c->step = gsl_odeiv2_step_alloc (gsl_odeiv2_step_rk8pd, 2 * n);
  c->ctrl = gsl_odeiv2_control_y_new (par->epsabs, par->epsrel);
  c->evolve = gsl_odeiv2_evolve_alloc (2 * n);
  if (c->step == NULL || c->ctrl == NULL || c->evolve == NULL)
    return CONT_ENOMEM;
  c->ode.function = td_rhs;
  c->ode.jacobian = NULL;
  c->ode.dimension = 2 * n;
  c->ode.params = c;
  return CONT_OK;
}

/* Integrates y from tau = t0 to t1 (0 <= t0 < t1 <= T). */
static int
advance (td_ctx *c, double y[], double t0, double t1)
{
  double t = t0;
  size_t nsteps = 0;
  while (t < t1)
    {
      int gs = gsl_odeiv2_evolve_apply (c->evolve, c->ctrl, c->step, &c->ode,
                                        &t, t1, &c->h, y);
      if (c->cb_status != 0 || gs == GSL_EBADFUNC)
        return CONT_EMODEL;
      if (gs != GSL_SUCCESS)
        return CONT_EGSL;
      if (++nsteps > TD_MAXSTEPS_PERIOD)
        return CONT_EMAXITER;
    }
  return CONT_OK;
}

static int
finite_state (const double y[], size_t m)
{
  size_t i;
  for (i = 0; i < m; i++)
    if (!isfinite (y[i]))
      return 0;
  return 1;
}

static int
run_periods (td_ctx *c, double y[], double periods)
{
  double whole = floor (periods), frac = periods - whole, k;
  int st;
  for (k = 0.0; k < whole; k += 1.0)
    {
      st = advance (c, y, 0.0, c->T);
      if (st != CONT_OK)
        return st;
      if (!finite_state (y, 2 * c->ndof))
        return CONT_ENAN;
    }
  if (frac > 0.0)
    {
      st = advance (c, y, 0.0, frac * c->T);
      if (st != CONT_OK)
        return st;
    }
  return finite_state (y, 2 * c->ndof) ? CONT_OK : CONT_ENAN;
}

int
td_integrate (const hb_system *sys, const double p[], double omega,
              double y[], double periods, const td_params *par)
{
  td_params def = td_params_default ();
  hb_plan *hp = NULL;
  td_ctx c;
  int st;

  if (par == NULL)
    par = &def;
  st = check_system (sys, p);
  if (st != CONT_OK)
    return st;
  if (y == NULL || !(omega > 0.0) || !isfinite (omega) || !(periods >= 0.0)
      || !isfinite (periods) || check_params (par) != CONT_OK)
    return CONT_EINVAL;
  if (!finite_state (y, 2 * sys->ndof))
    return CONT_ENAN;
  if (sys->excite != NULL)
    {
      hp = hb_plan_alloc (sys->ndof, TD_EXCITE_NH, 0, HB_ALL, &st);
      if (hp == NULL)
        return st < 0 ? st : CONT_ENOMEM;
    }
  st = ctx_init (&c, sys, p, omega, hp, par);
  if (st == CONT_OK)
    st = run_periods (&c, y, periods);
  ctx_free (&c);
  hb_plan_free (hp);
  return st;
}

/* The trajectory itself: from y at theta = 0, periods whole periods
 * sampled N times each; row j of out (2 ndof values) is the state at
 * t = j T / N, j = 0 .. periods N. */
int
td_record (const hb_system *sys, const double p[], double omega,
           double y[], size_t periods, size_t N, const td_params *par,
           double out[])
{
  td_params def = td_params_default ();
  hb_plan *hp = NULL;
  td_ctx c;
  size_t j, ny;
  int st;

  if (par == NULL)
    par = &def;
  st = check_system (sys, p);
  if (st != CONT_OK)
    return st;
  if (y == NULL || out == NULL || !(omega > 0.0) || !isfinite (omega)
      || N == 0 || periods == 0 || check_params (par) != CONT_OK)
    return CONT_EINVAL;
  ny = 2 * sys->ndof;
  if (!finite_state (y, ny))
    return CONT_ENAN;
  if (sys->excite != NULL)
    {
      hp = hb_plan_alloc (sys->ndof, TD_EXCITE_NH, 0, HB_ALL, &st);
      if (hp == NULL)
        return st < 0 ? st : CONT_ENOMEM;
    }
  st = ctx_init (&c, sys, p, omega, hp, par);
  memcpy (out, y, ny * sizeof (double));
  for (j = 0; st == CONT_OK && j < periods * N; j++)
    {
      /* theta restarts at 0 each period: the excitation is 2 pi periodic */
      double t0 = c.T * (double) (j % N) / (double) N;
      st = advance (&c, y, t0, t0 + c.T / (double) N);
      if (st == CONT_OK && !finite_state (y, ny))
        st = CONT_ENAN;
      if (st == CONT_OK)
        memcpy (out + (j + 1) * ny, y, ny * sizeof (double));
    }
  ctx_free (&c);
  hb_plan_free (hp);
  return st;
}

/* Samples one period from the state y at theta = 0 and writes its
 * coefficients on c->hp into X; y ends one period later. */
static int
record_period (td_ctx *c, double y[], size_t N, double X[])
{
  const hb_plan *hp = c->hp;
  const size_t n = c->ndof, nharm = hb_plan_nharm (hp);
  size_t j, jh, i;
  int st;

  memset (X, 0, hb_plan_size (hp) * sizeof (double));
  for (j = 0; j < N; j++)
    {
      double theta = 2.0 * M_PI * (double) j / (double) N;
      for (jh = 0; jh < nharm; jh++)
        {
          size_t k = hb_plan_harmonic (hp, jh);
          double ck = cos ((double) k * theta), sk = sin ((double) k * theta);
          for (i = 0; i < n; i++)
            {
              if (k == 0)
                X[hb_plan_index (hp, 0, HB_MEAN, i)] += y[i] / (double) N;
              else
                {
                  X[hb_plan_index (hp, k, HB_COS, i)]
                      += 2.0 * y[i] * ck / (double) N;
                  X[hb_plan_index (hp, k, HB_SIN, i)]
                      += 2.0 * y[i] * sk / (double) N;
                }
            }
        }
      st = advance (c, y, c->T * (double) j / (double) N,
                    c->T * (double) (j + 1) / (double) N);
      if (st != CONT_OK)
        return st;
    }
  return finite_state (y, 2 * n) ? CONT_OK : CONT_ENAN;
}

static int
check_plan (const hb_plan *hp, size_t ndof, size_t samples)
{
  if (hp == NULL || hb_plan_ndof (hp) != ndof)
    return CONT_EINVAL;
  if (samples < 2 * hb_plan_nh (hp) + 1)
    return CONT_EINVAL;
  return CONT_OK;
}

/* td_steady on an initialised context. */
static int
steady (td_ctx *c, double y[], const td_params *par, double X[],
        size_t *periods)
{
  const size_t m = 2 * c->ndof;
  double *yp = c->yprev;
  size_t k, i;
  int st, is_steady = 0;

  memcpy (yp, y, m * sizeof (double));
  for (k = 1; k <= par->max_periods; k++)
    {
      double d = 0.0, s = 0.0;
      st = run_periods (c, y, 1.0);
      if (st != CONT_OK)
        {
          if (periods != NULL)
            *periods = k;
          return st;
        }
      for (i = 0; i < m; i++)
        {
          d = fmax (d, fabs (y[i] - yp[i]));
          s = fmax (s, fabs (y[i]));
        }
      memcpy (yp, y, m * sizeof (double));
      if (k >= par->min_periods && d <= par->steady_tol * (1.0 + s))
        {
          is_steady = 1;
          break;
        }
    }
  if (!is_steady)
    k = par->max_periods;
  st = record_period (c, y, par->samples, X);
  if (periods != NULL)
    *periods = k + 1;
  if (st != CONT_OK)
    return st;
  return is_steady ? CONT_OK : CONT_EMAXITER;
}

int
td_steady (const hb_system *sys, const double p[], double omega,
           double y[], const hb_plan *hp, const td_params *par, double X[],
           size_t *periods)
{
  td_params def = td_params_default ();
  td_ctx c;
  int st;

  if (periods != NULL)
    *periods = 0;
  if (par == NULL)
    par = &def;
  st = check_system (sys, p);
  if (st != CONT_OK)
    return st;
  if (y == NULL || X == NULL || !(omega > 0.0) || !isfinite (omega)
      || check_params (par) != CONT_OK
      || check_plan (hp, sys->ndof, par->samples) != CONT_OK)
    return CONT_EINVAL;
  if (!finite_state (y, 2 * sys->ndof))
    return CONT_ENAN;
  st = ctx_init (&c, sys, p, omega, hp, par);
  if (st == CONT_OK)
    st = steady (&c, y, par, X, periods);
  ctx_free (&c);
  return st;
}

int
td_sweep (const hb_system *sys, const double p[], const double omega[],
          size_t nw, double y[], const hb_plan *hp, const td_params *par,
          double X[])
{
  td_params def = td_params_default ();
  double *pw;
  size_t j, n;
  int st;

  if (par == NULL)
    par = &def;
  st = check_system (sys, p);
  if (st != CONT_OK)
    return st;
  if (omega == NULL || nw == 0 || y == NULL || X == NULL
      || sys->iomega >= sys->np || check_params (par) != CONT_OK
      || check_plan (hp, sys->ndof, par->samples) != CONT_OK)
    return CONT_EINVAL;
  n = hb_plan_size (hp);
  pw = malloc (sys->np * sizeof (double));
  if (pw == NULL)
    return CONT_ENOMEM;
  memcpy (pw, p, sys->np * sizeof (double));
  for (j = 0; j < nw; j++)
    {
      pw[sys->iomega] = omega[j];
      st = td_steady (sys, pw, omega[j], y, hp, par, X + j * n, NULL);
      if (st != CONT_OK)
        break;
    }
  free (pw);
  return st;
}
