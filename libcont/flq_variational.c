/* libcont/flq_variational.c -- Floquet multipliers from the monodromy of
 * the variational equation, integrated with a fixed-step RK4.
 *
 * Part of isocont (doc/methods.md, "Stability from the variational
 * equation").  Along the harmonic-balance orbit q(theta), theta =
 * omega tau, the linearised equation
 *
 *     y' = A(tau) y,  A = [[0, I], [-M^-1 Kt(tau), -M^-1 Ct(tau)]],
 *     Kt = K + df/dq(tau),  Ct = C + df/dq'(tau),
 *
 * is integrated from Y(0) = I over one period T = 2 pi / omega by the
 * classical fourth-order Runge-Kutta scheme with N equal steps h = T / N.
 * df/dq and df/dq' are the system's pointwise (HB_JAC_LOCAL) tangent at
 * the nodes t_k and t_k + h / 2: the force evaluated on the orbit there
 * (one DOF), or, from FLQ_VAR_INTERP_MIN DOFs on, the trigonometric
 * interpolant of the tangent's values at the AFT's nt samples (one force
 * call per sample, not per node; exact for polynomial forces with the
 * alias-free nt).  When those samples half a period apart agree, A(tau)
 * is T/2-periodic: Y(T/2) is integrated and Y(T) = Y(T/2)^2, whose
 * eigenvalues are the squares of Y(T/2)'s.  The step count is
 *
 *     N = max(ns, ceil(T rho / FLQ_VAR_HRHO), ceil(4 pi kb / FLQ_VAR_HRHO)),
 *     rho = c / 2 + sqrt(c^2 / 4 + k),
 *
 * with k and c the largest infinity norms of M^-1 Kt and M^-1 Ct over ns
 * equidistant samples (ns the alias-free sample count of the orbit's
 * significant harmonics, at most the plan's nt): rho bounds |lambda| of
 * every eigenvalue of A(tau) (|lambda|^2 <= c |lambda| + k), so
 * h |lambda| <= FLQ_VAR_HRHO; kb is the orbit's band (its highest harmonic
 * above FLQ_VAR_BAND of its largest coefficient), so that the harmonics of
 * A(tau), up to about 2 kb, are resolved as finely (h 2 kb omega <=
 * FLQ_VAR_HRHO).  h |lambda| is then inside
 * RK4's stability interval (2.8 on the imaginary axis) with a relative
 * amplitude error of (h |lambda|)^6 / 144 a step.  The multipliers are the
 * eigenvalues of Y(T) (dgeev), the exponents log(mu) / T.  Cost: 4 N
 * products of an ndof x 2 ndof by a 2 ndof x 2 ndof matrix (dgemm), i.e.
 * 32 N ndof^3 flops, independent of the harmonic count.
 */
#include <cblas.h>
#include <math.h>
#include <string.h>
#include "flq_internal.h"

/* The tangent rows G = [M^-1 Kt | M^-1 Ct] (ndof x 2 ndof, row-major)
 * at the nb equidistant phases th[0..nb-1] into g (nb blocks; cos and sin
 * of the phases by rotation, good to rounding over a chunk of at most 256
 * phases), with one call of the
 * force for all of them.  Returns CONT_OK, CONT_EMODEL or CONT_ENAN. */
static int
tangent_rows (flq_workspace *w, size_t nb, const double th[], double g[])
{
  const hb_system *sys = w->sys;
  const size_t n = w->ndof, n2 = 2 * n, nn = n * n;
  size_t j, r, c;
  /* equidistant phases: cos, sin by rotation from th[0] */
  double cj = cos (th[0]), sj = sin (th[0]);
  double cd = nb > 1 ? cos (th[1] - th[0]) : 1.0;
  double sd = nb > 1 ? sin (th[1] - th[0]) : 0.0;
  for (j = 0; j < nb; j++)
    {
      double cn = cj * cd - sj * sd;
      flq_orbit_eval_cs (w, cj, sj);
      sj = sj * cd + cj * sd;
      cj = cn;
      for (r = 0; r < n; r++)
        {
          w->bq[j * n + r] = w->q[r];
          w->bqd[j * n + r] = w->omega * w->dq[r];
        }
    }
  memset (w->bkq, 0, nb * nn * sizeof (double));
  memset (w->bkqd, 0, nb * nn * sizeof (double));
  w->cb_status = sys->force == NULL
                     ? 0
                     : sys->force (n, nb, th, w->bq, w->bqd, sys->np, w->p,
                                   w->bf, w->bkq, w->bkqd, sys->params);
  if (w->cb_status != 0)
    return CONT_EMODEL;
  for (j = 0; j < nb; j++)
    {
      double *gj = g + j * n * n2;
      const double *kq = w->bkq + j * nn, *kqd = w->bkqd + j * nn;
      for (r = 0; r < n; r++)
        for (c = 0; c < n; c++)
          {
            gj[r * n2 + c] = w->Km[r * n + c] + kq[r * n + c];
            gj[r * n2 + n + c] = w->Cm[r * n + c] + kqd[r * n + c];
          }
      if (!w->mdiag)
        {
          /* gj = Minv [Kt Ct] (Minv row-major), through w->vg */
          memcpy (w->vg, gj, n * n2 * sizeof (double));
          cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) n,
                       (int) n2, (int) n, 1.0, w->Minv, (int) n, w->vg,
                       (int) n2, 0.0, gj, (int) n2);
        }
      else
        for (r = 0; r < n; r++)
          for (c = 0; c < n2; c++)
            gj[r * n2 + c] *= w->Minv[r * n + r];
    }
  for (r = 0; r < nb * n * n2; r++)
    if (!isfinite (g[r]))
      return CONT_ENAN;
  return CONT_OK;
}

/* dY = A Y for the tangent rows g: the top half of dY is the bottom half
 * of Y, the bottom half -G Y (all 2 ndof x 2 ndof, row-major). */
static void
apply_a (size_t n, const double g[], const double y[], double dy[])
{
  const size_t n2 = 2 * n;
  size_t r, c, l;
  memcpy (dy, y + n * n2, n * n2 * sizeof (double));
  if (n > FLQ_VAR_SMALL)
    {
      cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) n,
                   (int) n2, (int) n2, -1.0, g, (int) n2, y, (int) n2, 0.0,
                   dy + n * n2, (int) n2);
      return;
    }
  for (r = 0; r < n; r++) /* small: a loop beats the call overhead */
    for (c = 0; c < n2; c++)
      {
        double sum = 0.0;
        for (l = 0; l < n2; l++)
          sum += g[r * n2 + l] * y[l * n2 + c];
        dy[(n + r) * n2 + c] = -sum;
      }
}

/* The largest row sums k, c of |M^-1 Kt| and |M^-1 Ct| over the nb
 * blocks of tangent rows g, folded into *kmax, *cmax. */
static void
row_bound (size_t n, size_t nb, const double g[], double *kmax,
           double *cmax)
{
  const size_t n2 = 2 * n;
  size_t j, c;
  for (j = 0; j < nb * n; j++)
    {
      const double *row = g + j * n2;
      double sk = 0.0, sc = 0.0;
      for (c = 0; c < n; c++)
        {
          sk += fabs (row[c]);
          sc += fabs (row[n + c]);
        }
      *kmax = fmax (*kmax, sk);
      *cmax = fmax (*cmax, sc);
    }
}

/* The fit's basis for nt samples theta_j = 2 pi j / nt into w->vfit
 * (nt x nt, row-major; row 0 the mean, rows 2 k - 1 and 2 k the cosine
 * and sine coefficients of harmonic k < nt / 2, row nt - 1 the cosine of
 * nt / 2): the coefficients of the trigonometric interpolant are
 * vfit . (samples). */
static void
fit_basis (flq_workspace *w, size_t nt)
{
  size_t r, j, k;
  if (w->vfit_nt == nt)
    return;
  for (j = 0; j < nt; j++)
    {
      w->vfit[j] = 1.0 / (double) nt;
      w->vfit[(nt - 1) * nt + j] = (j % 2 ? -1.0 : 1.0) / (double) nt;
    }
  for (k = 1; 2 * k < nt; k++)
    for (j = 0; j < nt; j++)
      {
        double a = 2.0 * M_PI * (double) ((k * j) % nt) / (double) nt;
        w->vfit[(2 * k - 1) * nt + j] = 2.0 * cos (a) / (double) nt;
        w->vfit[2 * k * nt + j] = 2.0 * sin (a) / (double) nt;
      }
  for (r = 0; r < nt * nt; r++)
    if (fabs (w->vfit[r]) < 1e-17)
      w->vfit[r] = 0.0;
  w->vfit_nt = nt;
}

/* The tangent rows at the nt AFT samples theta_j = 2 pi j / nt into
 * w->vs, the entries that vary over them (w->vidx, w->nvar), the mean
 * (w->vmean), and the Fourier coefficients of the varying entries
 * (w->vcoef, w->vncol rows in use); *half = 1 if the samples half a
 * period apart agree (A(tau) is then T/2-periodic and its odd harmonics
 * are dropped).  Returns CONT_OK, CONT_EMODEL or CONT_ENAN. */
static int
fit_tangents (flq_workspace *w, size_t nt, int *half)
{
  const size_t n = w->ndof, e = 2 * n * n, K = nt / 2;
  double gmax = 0.0, cmax = 0.0;
  size_t j0, j, c, v, k, kc = 0;
  int st;
  for (j0 = 0; j0 < nt; j0 += w->nbmax)
    {
      size_t nb = nt - j0 < w->nbmax ? nt - j0 : w->nbmax;
      for (j = 0; j < nb; j++)
        w->bth[j] = 2.0 * M_PI * (double) (j0 + j) / (double) nt;
      if ((st = tangent_rows (w, nb, w->bth, w->vs + j0 * e)) != CONT_OK)
        return st;
    }
  for (j = 0; j < nt * e; j++)
    gmax = fmax (gmax, fabs (w->vs[j]));
  *half = 1;
  w->nvar = 0;
  for (c = 0; c < e; c++)
    {
      double sum = 0.0, dev = 0.0;
      for (j = 0; j < nt; j++)
        {
          sum += w->vs[j * e + c];
          dev = fmax (dev, fabs (w->vs[j * e + c] - w->vs[c]));
          if (j < K && fabs (w->vs[j * e + c] - w->vs[(j + K) * e + c])
                           > FLQ_VAR_SYM_TOL * gmax)
            *half = 0;
        }
      w->vmean[c] = dev > 0.0 ? sum / (double) nt : w->vs[c];
      if (dev > 0.0)
        w->vidx[w->nvar++] = c;
    }
  for (j = 0; j < nt; j++)
    for (v = 0; v < w->nvar; v++)
      w->vsv[j * w->nvar + v] = w->vs[j * e + w->vidx[v]];
  fit_basis (w, nt);
  w->vncol = 1;
  if (w->nvar == 0)
    return CONT_OK;
  cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nt,
               (int) w->nvar, (int) nt, 1.0, w->vfit, (int) nt, w->vsv,
               (int) w->nvar, 0.0, w->vcoef, (int) w->nvar);
  for (j = 0; j < nt * w->nvar; j++)
    cmax = fmax (cmax, fabs (w->vcoef[j]));
  for (j = 1; j < nt; j++)
    {
      k = j == nt - 1 ? K : (j + 1) / 2;
      for (v = 0; v < w->nvar; v++)
        {
          double *a = &w->vcoef[j * w->nvar + v];
          if (*half && k % 2 == 1)
            *a = 0.0; /* T/2-periodic: even harmonics only */
          if (fabs (*a) > FLQ_VAR_NEGLIGIBLE * cmax && k > kc)
            kc = k;
        }
    }
  w->vncol = kc == K ? nt : 2 * kc + 1;
  return CONT_OK;
}

/* The tangent rows at the nb phases th0 + j dth from the interpolant of
 * fit_tangents into g (nb blocks).  Returns CONT_OK. */
static int
interp_rows (flq_workspace *w, size_t nb, double th0, double dth, double g[])
{
  const size_t e = 2 * w->ndof * w->ndof, nc = w->vncol, nv = w->nvar;
  size_t j, k, v;
  for (j = 0; j < nb; j++)
    {
      double th = th0 + dth * (double) j, c1 = cos (th), s1 = sin (th);
      double ck = 1.0, sk = 0.0, *row = w->vbas + j * nc;
      row[0] = 1.0;
      for (k = 1; 2 * k - 1 < nc; k++)
        {
          double cn = ck * c1 - sk * s1;
          sk = sk * c1 + ck * s1;
          ck = cn;
          row[2 * k - 1] = ck;
          if (2 * k < nc)
            row[2 * k] = sk;
        }
    }
  if (nv > 0)
    cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nb,
                 (int) nv, (int) nc, 1.0, w->vbas, (int) nc, w->vcoef,
                 (int) nv, 0.0, w->vval, (int) nv);
  for (j = 0; j < nb; j++)
    {
      double *gj = g + j * e;
      memcpy (gj, w->vmean, e * sizeof (double));
      for (v = 0; v < nv; v++)
        gj[w->vidx[v]] = w->vval[j * nv + v];
    }
  return CONT_OK;
}

/* The tangent rows at the nb phases th0 + j dth into g: interpolated
 * (w->vnt > 0) or from the force. */
static int
rows_at (flq_workspace *w, size_t nb, double th0, double dth, double g[])
{
  size_t j;
  if (w->vnt > 0)
    return interp_rows (w, nb, th0, dth, g);
  for (j = 0; j < nb; j++)
    w->bth[j] = th0 + dth * (double) j;
  return tangent_rows (w, nb, w->bth, g);
}

/* The bound rho on |lambda(A)| over nt equidistant samples; *half = 1
 * if they fit in one chunk, nt is even and the samples half a period
 * apart agree (A(tau) T/2-periodic), else 0. */
static int
spectral_bound (flq_workspace *w, size_t nt, double *rho, int *half)
{
  const size_t e = 2 * w->ndof * w->ndof;
  double kmax = 0.0, cmax = 0.0, gmax = 0.0;
  size_t j0, j;
  *half = nt <= w->nbmax && nt % 2 == 0;
  for (j0 = 0; j0 < nt; j0 += w->nbmax)
    {
      size_t nb = nt - j0 < w->nbmax ? nt - j0 : w->nbmax;
      int st;
      for (j = 0; j < nb; j++)
        w->bth[j] = 2.0 * M_PI * (double) (j0 + j) / (double) nt;
      if ((st = tangent_rows (w, nb, w->bth, w->bg)) != CONT_OK)
        return st;
      row_bound (w->ndof, nb, w->bg, &kmax, &cmax);
    }
  for (j = 0; *half && j < nt * e; j++)
    gmax = fmax (gmax, fabs (w->bg[j]));
  for (j = 0; *half && j < nt * e / 2; j++)
    if (fabs (w->bg[j] - w->bg[j + nt * e / 2]) > FLQ_VAR_SYM_TOL * gmax)
      *half = 0;
  *rho = 0.5 * cmax + sqrt (0.25 * cmax * cmax + kmax);
  return CONT_OK;
}

/* The tangent rows at node i of the 2 N nodes t = i h / 2 (i odd or
 * even, requested in increasing order, i >= 1): from the chunk in w->bg,
 * refilled from node i on when i lies beyond it (chunks start at odd
 * nodes and hold an even count, so a step's nodes 2 s + 1 and 2 s + 2
 * share a chunk).  NULL on error (*st says why). */
static const double *
node_rows (flq_workspace *w, size_t i, size_t N, double dth, int *st)
{
  const size_t blk = 2 * w->ndof * w->ndof;
  if (i >= w->bbase + w->bcount || i < w->bbase)
    {
      size_t nb = 2 * N + 1 - i;
      if (nb > w->nbmax)
        nb = w->nbmax;
      w->bbase = i;
      w->bcount = nb;
      if ((*st = rows_at (w, nb, 0.5 * dth * (double) i, 0.5 * dth, w->bg))
          != CONT_OK)
        return NULL;
    }
  return w->bg + (i - w->bbase) * blk;
}

/* dY = A Y for one DOF: g = (Kt / M, Ct / M), Y 2 x 2 row-major. */
static void
apply_a1 (const double g[], const double y[], double dy[])
{
  dy[0] = y[2];
  dy[1] = y[3];
  dy[2] = -(g[0] * y[0] + g[1] * y[2]);
  dy[3] = -(g[0] * y[1] + g[1] * y[3]);
}

/* rk4_period for one DOF, the products written out. */
static int
rk4_period1 (flq_workspace *w, size_t N, double T)
{
  const double h = T / (double) N, dth = w->omega * h;
  double y[4] = { 1.0, 0.0, 0.0, 1.0 }, k1[4], k2[4], k3[4], k4[4], yt[4];
  double g0[2];
  size_t s, i;
  int st = CONT_OK;
  if ((st = rows_at (w, 1, 0.0, 0.0, w->vg0)) != CONT_OK)
    return st;
  g0[0] = w->vg0[0];
  g0[1] = w->vg0[1];
  w->bbase = w->bcount = 0;
  for (s = 0; s < N; s++)
    {
      const double *gh = node_rows (w, 2 * s + 1, N, dth, &st), *g1;
      if (gh == NULL || (g1 = node_rows (w, 2 * s + 2, N, dth, &st)) == NULL)
        return st;
      apply_a1 (g0, y, k1);
      for (i = 0; i < 4; i++)
        yt[i] = y[i] + 0.5 * h * k1[i];
      apply_a1 (gh, yt, k2);
      for (i = 0; i < 4; i++)
        yt[i] = y[i] + 0.5 * h * k2[i];
      apply_a1 (gh, yt, k3);
      for (i = 0; i < 4; i++)
        yt[i] = y[i] + h * k3[i];
      apply_a1 (g1, yt, k4);
      for (i = 0; i < 4; i++)
        y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
      g0[0] = g1[0];
      g0[1] = g1[1];
    }
  for (i = 0; i < 4; i++)
    if (!isfinite (y[i]))
      return CONT_ENAN;
  memcpy (w->y, y, sizeof y);
  return CONT_OK;
}

/* Y(T) (T the span integrated) by N RK4 steps into w->y; w->vg0 holds the tangent rows at the
 * step's start (node 0 = node 2 N by periodicity, then the previous
 * step's end). */
static int
rk4_period (flq_workspace *w, size_t N, double T)
{
  const size_t n = w->ndof, m2 = 2 * n, m = m2 * m2;
  const double h = T / (double) N, dth = w->omega * h;
  double *y = w->y, *k1 = w->rk, *k2 = k1 + m, *k3 = k2 + m, *k4 = k3 + m;
  double *yt = k4 + m;
  size_t s, i;
  int st = CONT_OK;
  memset (y, 0, m * sizeof (double));
  for (i = 0; i < m2; i++)
    y[i * m2 + i] = 1.0;
  if ((st = rows_at (w, 1, 0.0, 0.0, w->vg0)) != CONT_OK)
    return st;
  w->bbase = w->bcount = 0;
  for (s = 0; s < N; s++)
    {
      const double *gh = node_rows (w, 2 * s + 1, N, dth, &st), *g1;
      if (gh == NULL || (g1 = node_rows (w, 2 * s + 2, N, dth, &st)) == NULL)
        return st;
      apply_a (n, w->vg0, y, k1);
      for (i = 0; i < m; i++)
        yt[i] = y[i] + 0.5 * h * k1[i];
      apply_a (n, gh, yt, k2);
      for (i = 0; i < m; i++)
        yt[i] = y[i] + 0.5 * h * k2[i];
      apply_a (n, gh, yt, k3);
      for (i = 0; i < m; i++)
        yt[i] = y[i] + h * k3[i];
      apply_a (n, g1, yt, k4);
      for (i = 0; i < m; i++)
        y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
      memcpy (w->vg0, g1, n * m2 * sizeof (double));
    }
  for (i = 0; i < m; i++)
    if (!isfinite (y[i]))
      return CONT_ENAN;
  return CONT_OK;
}

/* Drops the orbit's trailing harmonics whose coefficients are all below
 * FLQ_VAR_NEGLIGIBLE max |X| (they change q by rounding only) and returns
 * the sample count for the rest: the next power of two >= 4 k + 1 for the
 * highest harmonic k kept, at least 16, at most nt. */
static size_t
significant_harmonics (flq_workspace *w, size_t nx, size_t nt)
{
  const size_t n = w->ndof;
  double xmax = 0.0;
  size_t i, j, kmax = 1, ns = 16;
  for (i = 0; i < nx; i++)
    xmax = fmax (xmax, fabs (w->X[i]));
  while (w->nhk > 1)
    {
      int keep = 0;
      j = w->nhk - 1;
      for (i = 0; i < n; i++)
        if (fabs (w->X[w->hcos[j] + i]) > FLQ_VAR_NEGLIGIBLE * xmax
            || fabs (w->X[w->hsin[j] + i]) > FLQ_VAR_NEGLIGIBLE * xmax)
          keep = 1;
      if (keep)
        break;
      w->nhk--;
    }
  if (w->nhk > 0)
    kmax = w->hk[w->nhk - 1];
  while (ns < 4 * kmax + 1)
    ns *= 2;
  return ns < nt ? ns : nt;
}

/* The orbit's band: its highest harmonic with a coefficient above
 * FLQ_VAR_BAND max |X| (1 if none). */
static size_t
orbit_band (const flq_workspace *w)
{
  const size_t n = w->ndof;
  double xmax = 0.0;
  size_t i, j, kb = 1;
  for (j = 0; j < w->nhk; j++)
    for (i = 0; i < n; i++)
      xmax = fmax (xmax, fmax (fabs (w->X[w->hcos[j] + i]),
                               fabs (w->X[w->hsin[j] + i])));
  for (j = 0; j < w->nhk; j++)
    for (i = 0; i < n; i++)
      if (fabs (w->X[w->hcos[j] + i]) > FLQ_VAR_BAND * xmax
          || fabs (w->X[w->hsin[j] + i]) > FLQ_VAR_BAND * xmax)
        kb = w->hk[j];
  return kb;
}

/* Checks the arguments and sets up the context of (X, p) in w: the
 * linear part, the orbit's layout.  Returns CONT_OK or the error of
 * flq_variational. */
static int
var_setup (flq_workspace *w, hb_model *hm, const double X[],
           const double p[])
{
  const hb_system *sys;
  const hb_plan *hp;
  size_t i;
  int st;

  if (w == NULL || hm == NULL || X == NULL || p == NULL)
    return CONT_EINVAL;
  sys = hb_model_system (hm);
  hp = hb_model_plan (hm);
  if (sys == NULL || hp == NULL || sys->mck == NULL || sys->ndof != w->ndof
      || hb_plan_ndof (hp) != w->ndof || sys->iomega >= sys->np)
    return CONT_EINVAL;
  if (sys->fdres != NULL
      || (sys->force != NULL && sys->force_jac != HB_JAC_LOCAL))
    return CONT_ENOTSUP;
  for (i = 0; i < sys->np; i++)
    if (!isfinite (p[i]))
      return CONT_ENAN;
  for (i = 0; i < hb_plan_size (hp); i++)
    if (!isfinite (X[i]))
      return CONT_ENAN;
  if (!(p[sys->iomega] > 0.0))
    return CONT_EINVAL;
  if ((st = flq_linear_part (w, sys, p)) != CONT_OK)
    return st;
  w->mdiag = 1;
  for (i = 0; i < w->ndof * w->ndof; i++)
    if (i / w->ndof != i % w->ndof && w->Minv[i] != 0.0)
      w->mdiag = 0;
  w->sys = sys;
  w->hp = hp;
  flq_orbit_layout (w, hp);
  w->X = X;
  w->p = p;
  w->omega = p[sys->iomega];
  return CONT_OK;
}

/* The step count *N over the span integrated, one period or, if *half,
 * half of one (A(tau) T/2-periodic); the tangent interpolated from the
 * AFT's nt samples when the workspace allows it (w->vnt = nt), else
 * evaluated at every node (w->vnt = 0). */
static int
var_prepare (flq_workspace *w, hb_model *hm, const double X[],
             const double p[], size_t *N, int *half)
{
  size_t ns, nt;
  double T, rho = 0.0, Nd;
  int st;

  *half = 0;
  if ((st = var_setup (w, hm, X, p)) != CONT_OK)
    return st;
  T = 2.0 * M_PI / w->omega;
  nt = hb_plan_nt (w->hp);
  ns = significant_harmonics (w, hb_plan_size (w->hp), nt);
  w->vnt = 0;
  if (w->vcap >= nt && nt >= 4 && nt % 2 == 0)
    {
      double kmax = 0.0, cmax = 0.0;
      if ((st = fit_tangents (w, nt, half)) != CONT_OK)
        return st;
      w->vnt = nt;
      row_bound (w->ndof, nt, w->vs, &kmax, &cmax);
      rho = 0.5 * cmax + sqrt (0.25 * cmax * cmax + kmax);
    }
  else if ((st = spectral_bound (w, ns, &rho, half)) != CONT_OK)
    return st;
  /* the stiffness: h rho <= FLQ_VAR_HRHO; the time variation of A, whose
   * harmonics reach about twice the orbit's band kb: h 2 kb omega <=
   * FLQ_VAR_HRHO too */
  Nd = fmax (ceil (T * rho / FLQ_VAR_HRHO),
             ceil (4.0 * M_PI * (double) orbit_band (w) / FLQ_VAR_HRHO));
  if (!(Nd <= (double) FLQ_MONO_MAXSTEPS))
    return CONT_EMAXITER;
  *N = (size_t) Nd > ns ? (size_t) Nd : ns;
  if (*half)
    *N = (*N + 1) / 2;
  return CONT_OK;
}

int
flq_variational_steps (flq_workspace *w, hb_model *hm, const double X[],
                       const double p[], size_t *nsteps)
{
  int half;
  if (nsteps == NULL)
    return CONT_EINVAL;
  return var_prepare (w, hm, X, p, nsteps, &half);
}

int
flq_variational (flq_workspace *w, hb_model *hm, const double X[],
                 const double p[], double tol, flq_result *res)
{
  size_t N = 0;
  double T;
  int st, half = 0;
  if (res == NULL || !(tol >= 0.0) || !isfinite (tol) || w == NULL)
    return CONT_EINVAL;
  w->cb_status = 0;
  st = var_prepare (w, hm, X, p, &N, &half);
  if (st != CONT_OK)
    return st;
  T = 2.0 * M_PI / w->omega;
  st = w->ndof == 1 ? rk4_period1 (w, N, half ? 0.5 * T : T)
                    : rk4_period (w, N, half ? 0.5 * T : T);
  if (st != CONT_OK)
    return st;
  return half ? flq_monodromy_finish_half (w, T, tol, res)
              : flq_monodromy_finish (w, T, tol, res);
}
