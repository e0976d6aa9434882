/* isolators/nsys/nsys_hyst.c -- the hysteretic elements of an n-DOF
 * system as frequency-domain terms, with their Jacobians built per
 * element in the harmonic basis.
 *
 * Part of isocont (libiso).  A hysteretic element e (Jenkins or HSLDS
 * slider) acts on the scalar r_e = w_e . q + wb_e z; its force depends
 * on the whole period of r_e, so it is a term of the residual in the
 * harmonic coefficients (hb_system.fdres):
 *
 *   R_c   = sum_i w_i X[c, i]                 (harmonics of w . q)
 *   r_j   = sum_c E[j, c] R_c + wb z(theta_j),
 *   r'_j  = Omega sum_c dE[j, c] R_c + wb z'(theta_j),
 *   f_j   = fsc f^(r_j / ls, r'_j / ls)       (fric_aft, elements.h)
 *   F[b, i] += w_i sum_j P[b, j] f_j,
 *
 * with E, dE, P the synthesis, derivative and projection matrices of the
 * plan's harmonics at its nt samples (doc/methods.md, "Harmonic
 * balance"), so that the residual is that of the former time-domain
 * force to rounding.  Its Jacobian is
 *
 *   dF[b, i] / dX[c, m] = w_i w_m jsc Je[b, c],
 *   Je = P (A E + Omega B dE),   A = d f^ / d u,  B = d f^ / d u',
 *
 * where A and B are never formed: fric_aft_proj propagates the rows of
 * the sample Jacobian, a few entries each (the sample itself and the
 * samples around the last stick onset), through its sample loop onto
 * the columns of E and Omega dE, so Je costs O(nt (2H + 1)) plus one
 * (2H + 1) x nt x (2H + 1) product (dgemm) per element and point,
 * instead of the (n nt)^2 dense chain rule.  The jsc = fsc / ls factor
 * is that of nsys_hyst_elem.  For Hill's matrices (hill_d1) the same
 * loop gives the velocity Galerkin matrix P B E, added to D1 with the
 * weights w w^T.
 *
 * Scratch is allocated per call (the callbacks have no object to keep
 * it in; a few (2H + 1) nt arrays, negligible next to the AFT loop).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

#include "nsys.h"
#include "nsys_internal.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Per-call scratch: the plan's basis at its samples and work arrays. */
typedef struct
{
  size_t nt, nb, nd, n;
  double *E, *dE, *P;   /* nt*nb, nt*nb, nb*nt (as hb_plan.c)        */
  double *bd;           /* nt*nb: Omega dE                           */
  double *G, *Gv;       /* nt*nb projected Jacobian rows             */
  double *Je;           /* nb*nb                                     */
  double *R, *r, *rd, *fe, *Fe, *zs, *dzs;
} hyst_ws;

static void
ws_free (hyst_ws *w)
{
  free (w->E);
  memset (w, 0, sizeof *w);
}

/* The basis of hp at its samples (the formulas of hb_plan.c: angle
 * 2 pi ((k j) mod nt) / nt, weights 1/nt for the mean, 2/nt else) and
 * the scratch.  Returns CONT_OK, CONT_ENOMEM or CONT_EINVAL. */
static int
ws_alloc (hyst_ws *w, const hb_plan *hp, double omega)
{
  size_t nt = hb_plan_nt (hp), nd = hb_plan_ndof (hp), n = hb_plan_size (hp);
  size_t nb = n / nd, nh = hb_plan_nharm (hp), jh, j, tot;
  double *m;
  memset (w, 0, sizeof *w);
  if (nt < 4 || nd == 0 || nb * nd != n)
    return CONT_EINVAL;
  tot = 6 * nt * nb + nb * nb + nb + 4 * nt + nb + 2 * nt + 2 * nt;
  m = malloc (tot * sizeof *m);
  if (m == NULL)
    return CONT_ENOMEM;
  w->nt = nt;
  w->nb = nb;
  w->nd = nd;
  w->n = n;
  w->E = m;
  w->dE = m + nt * nb;
  w->P = m + 2 * nt * nb;
  w->bd = m + 3 * nt * nb;
  w->G = m + 4 * nt * nb;
  w->Gv = m + 5 * nt * nb;
  w->Je = m + 6 * nt * nb;
  w->R = w->Je + nb * nb;
  w->r = w->R + nb;
  w->rd = w->r + nt;
  w->fe = w->rd + nt;
  w->zs = w->fe + nt;
  w->Fe = w->zs + nt;
  w->dzs = w->Fe + nb;
  {
    /* cos and sin of 2 pi m / nt, m < nt: the angles of hb_plan.c */
    double *ct = w->dzs + nt, *st = ct + nt;
    for (j = 0; j < nt; j++)
      {
        double ang = 2.0 * M_PI * (double) j / (double) nt;
        ct[j] = cos (ang);
        st[j] = sin (ang);
      }
  }
  for (jh = 0; jh < nh; jh++)
    {
      size_t k = hb_plan_harmonic (hp, jh), kind, nk = k == 0 ? 1 : 2;
      for (kind = 0; kind < nk; kind++)
        {
          int knd = k == 0 ? HB_MEAN : kind == 0 ? HB_COS : HB_SIN;
          size_t ix = hb_plan_index (hp, k, knd, 0), b;
          double kk = (double) k;
          if (ix == (size_t) -1)
            {
              ws_free (w);
              return CONT_EINVAL;
            }
          b = ix / nd;
          for (j = 0; j < nt; j++)
            {
              const double *ct = w->dzs + nt, *st = ct + nt;
              size_t a = (k * j) % nt;
              double e, de, wt;
              if (knd == HB_MEAN)
                e = 1.0, de = 0.0, wt = 1.0 / (double) nt;
              else if (knd == HB_COS)
                e = ct[a], de = -kk * st[a], wt = 2.0 / (double) nt;
              else
                e = st[a], de = kk * ct[a], wt = 2.0 / (double) nt;
              w->E[j * nb + b] = e;
              w->dE[j * nb + b] = de;
              w->bd[j * nb + b] = omega * de;
              w->P[b * nt + j] = wt * e;
            }
        }
    }
  return CONT_OK;
}

/* One hysteretic element: F += its force (F != NULL), J += its
 * Jacobian (J != NULL, n*n), D1 += its velocity Galerkin matrix (D1 !=
 * NULL, n*n).  Returns 0, 1 outside the domain. */
static int
hyst_one (const nsys_element *e, hyst_ws *w, const double X[], double omega,
          const double p[], double F[], double J[], double D1[])
{
  const double *wt = e->w;
  size_t nt = w->nt, nb = w->nb, nd = w->nd, n = w->n, j, c, i, m;
  fric_elem el;
  fric_proj pr[2];
  size_t npr = 0;
  double ls, fsc, jsc;
  int pass;
  if (nsys_hyst_elem (e, p, &el, &ls, &fsc, &jsc))
    return 1;
  for (c = 0; c < nb; c++)
    {
      double acc = 0.0;
      for (i = 0; i < nd; i++)
        if (wt[i] != 0.0)
          acc += wt[i] * X[c * nd + i];
      w->R[c] = acc;
    }
  for (j = 0; j < nt; j++)
    {
      double rr = e->wb * w->zs[j], vv = e->wb * w->dzs[j];
      const double *Ej = w->E + j * nb, *dEj = w->dE + j * nb;
      double sd = 0.0;
      for (c = 0; c < nb; c++)
        {
          rr += Ej[c] * w->R[c];
          sd += dEj[c] * w->R[c];
        }
      w->r[j] = rr / ls;
      w->rd[j] = (vv + omega * sd) / ls;
    }
  if (J != NULL)
    {
      memset (w->G, 0, nt * nb * sizeof *w->G);
      pr[npr].nc = nb;
      pr[npr].bu = w->E;
      pr[npr].bd = w->bd;
      pr[npr].g = w->G;
      npr++;
    }
  if (D1 != NULL)
    {
      memset (w->Gv, 0, nt * nb * sizeof *w->Gv);
      pr[npr].nc = nb;
      pr[npr].bu = NULL;
      pr[npr].bd = w->E;
      pr[npr].g = w->Gv;
      npr++;
    }
  fric_aft_proj (&el, nt, w->r, w->rd, 1.0 / omega, 1, w->fe, pr, npr, NULL,
                 NULL);
  for (j = 0; j < nt; j++)
    if (!isfinite (w->fe[j]))
      return 1;
  if (F != NULL)
    {
      cblas_dgemv (CblasRowMajor, CblasNoTrans, (int) nb, (int) nt, fsc,
                   w->P, (int) nt, w->fe, 1, 0.0, w->Fe, 1);
      for (c = 0; c < nb; c++)
        for (i = 0; i < nd; i++)
          if (wt[i] != 0.0)
            F[c * nd + i] += wt[i] * w->Fe[c];
    }
  for (pass = 0; pass < 2; pass++)
    {
      double *dst = pass == 0 ? J : D1;
      size_t b;
      if (dst == NULL)
        continue;
      /* Je = jsc P G: (2H + 1) x nt x (2H + 1) */
      cblas_dgemm (CblasRowMajor, CblasNoTrans, CblasNoTrans, (int) nb,
                   (int) nb, (int) nt, jsc, w->P, (int) nt,
                   pass == 0 ? w->G : w->Gv, (int) nb, 0.0, w->Je, (int) nb);
      for (i = 0; i < nd; i++)
        for (m = 0; m < nd; m++)
          {
            double ww = wt[i] * wt[m];
            if (ww == 0.0)
              continue;
            for (b = 0; b < nb; b++)
              {
                double *row = dst + (b * nd + i) * n + m;
                const double *Jb = w->Je + b * nb;
                for (c = 0; c < nb; c++)
                  row[c * nd] += ww * Jb[c];
              }
          }
    }
  return 0;
}

/* Every hysteretic element of S on plan hp at (X, omega, p): F, J, D1
 * as in hyst_one (added to).  Returns 0, 1 outside the domain,
 * CONT_ENOMEM or CONT_EINVAL. */
static int
hyst_all (const nsys *S, const hb_plan *hp, const double X[], double omega,
          const double p[], double F[], double J[], double D1[])
{
  hyst_ws w;
  size_t ie, j;
  int st;
  if (!(omega > 0) || !isfinite (omega))
    return 1; /* the hysteretic AFT needs a period of samples */
  st = ws_alloc (&w, hp, omega);
  if (st)
    return st == CONT_EINVAL ? CONT_ENOTSUP : st;
  for (j = 0; j < w.nt; j++)
    nsys_base_motion (S, p, 2.0 * M_PI * (double) j / (double) w.nt,
                      &w.zs[j], &w.dzs[j]);
  for (ie = 0; ie < S->nelem && st == 0; ie++)
    if (nsys_elem_hysteretic (&S->elem[ie]))
      st = hyst_one (&S->elem[ie], &w, X, omega, p, F, J, D1);
  ws_free (&w);
  return st;
}

int
nsys_hyst_fdres (const nsys *S, const hb_plan *hp, const double X[],
                 double omega, const double p[], double F[], double dF_dX[])
{
  return hyst_all (S, hp, X, omega, p, F, dF_dX, NULL);
}

int
nsys_hyst_hill_d1 (const nsys *S, const hb_plan *hpf, const double X[],
                   double omega, const double p[], double D1[])
{
  return hyst_all (S, hpf, X, omega, p, NULL, NULL, D1);
}
