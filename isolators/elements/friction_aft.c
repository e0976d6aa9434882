/* isolators/elements/friction_aft.c -- the dry-friction spring-slider
 * element: series spring, yield deflection, hysteretic AFT with exact
 * Jacobian.
 *
 * Part of isocont.  See elements.h for the equations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- The series spring ---------------------------------------------- */

double
fric_g (const fric_elem *el, double e, double *dg)
{
  if (el->kind == FRIC_LINEAR)
    {
      if (dg)
        *dg = el->k;
      return el->k * e;
    }
  else
    {
      double d, g = e + elem_hslds_div (el->gamma, el->delta, e, &d);
      if (dg)
        *dg = 1.0 + d;
      return g;
    }
}

int
fric_elem_init (fric_elem *el, int kind, double k, double gamma, double delta,
                double fs)
{
  memset (el, 0, sizeof *el);
  el->kind = kind;
  el->k = k;
  el->gamma = gamma;
  el->delta = delta;
  el->fs = fs;
  if (!(fs > 0) || !isfinite (fs))
    return 1;
  if (kind == FRIC_LINEAR)
    {
      if (!(k > 0) || !isfinite (k))
        return 1;
      el->y = fs / k;
      return 0;
    }
  if (kind != FRIC_QZS || !isfinite (gamma) || !isfinite (delta)
      || !(gamma >= 0) || 1.0 + gamma * (1.0 - delta) < 0)
    return 1;
  {
    /* g is odd and increasing: bracket the root of g(e) = fs, then
     * safeguarded Newton. */
    double lo = 0.0, hi = 1.0, e, gv, dg;
    int it;
    while (fric_g (el, hi, NULL) < fs)
      {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e12)
          return 1;
      }
    e = 0.5 * (lo + hi);
    for (it = 0; it < 200; it++)
      {
        double en;
        gv = fric_g (el, e, &dg) - fs;
        if (gv > 0)
          hi = e;
        else
          lo = e;
        en = (dg > 0) ? e - gv / dg : 0.5 * (lo + hi);
        if (!(en > lo && en < hi))
          en = 0.5 * (lo + hi);
        if (fabs (en - e) <= 1e-16 * (1.0 + e))
          {
            e = en;
            break;
          }
        e = en;
      }
    el->y = e;
  }
  return 0;
}

/* ---- Cubic Hermite cell ---------------------------------------------- */

/* Basis of H(t) = b0 u0 + b1 d0 + b2 u1 + b3 d1 on t in [0, 1] (d = h u'),
 * with first and second t-derivatives. */
static void
herm (double t, double b[4], double db[4], double ddb[4])
{
  double t2 = t * t, t3 = t2 * t;
  b[0] = 2 * t3 - 3 * t2 + 1;
  b[1] = t3 - 2 * t2 + t;
  b[2] = -2 * t3 + 3 * t2;
  b[3] = t3 - t2;
  if (db)
    {
      db[0] = 6 * t2 - 6 * t;
      db[1] = 3 * t2 - 4 * t + 1;
      db[2] = -6 * t2 + 6 * t;
      db[3] = 3 * t2 - 2 * t;
    }
  if (ddb)
    {
      ddb[0] = 12 * t - 6;
      ddb[1] = 6 * t - 4;
      ddb[2] = -12 * t + 6;
      ddb[3] = 6 * t - 2;
    }
}

static double
hval (const double P[4], double t, double *dH)
{
  double b[4], db[4];
  herm (t, b, db, NULL);
  if (dH)
    *dH = db[0] * P[0] + db[1] * P[1] + db[2] * P[2] + db[3] * P[3];
  return b[0] * P[0] + b[1] * P[1] + b[2] * P[2] + b[3] * P[3];
}

/* Interior critical points of H (roots of H' in (0, 1)), sorted; returns
 * how many (0..2). */
static int
herm_crit (const double P[4], double r[2])
{
  double A = 6 * P[0] + 3 * P[1] - 6 * P[2] + 3 * P[3];
  double B = -6 * P[0] - 4 * P[1] + 6 * P[2] - 2 * P[3];
  double C = P[1];
  double scale = fabs (A) + fabs (B) + fabs (C), x[2];
  int n = 0, k, m = 0;
  if (scale == 0)
    return 0;
  if (fabs (A) <= 1e-14 * scale)
    {
      if (B != 0)
        x[n++] = -C / B;
    }
  else
    {
      double disc = B * B - 4 * A * C;
      if (disc >= 0)
        {
          double q = -0.5 * (B + (B >= 0 ? 1.0 : -1.0) * sqrt (disc));
          x[n++] = q / A;
          if (q != 0)
            x[n++] = C / q;
        }
    }
  for (k = 0; k < n; k++)
    if (x[k] > 0 && x[k] < 1)
      r[m++] = x[k];
  if (m == 2 && r[0] > r[1])
    {
      double t = r[0];
      r[0] = r[1];
      r[1] = t;
    }
  return m;
}

/* Root of H(t) = c on the monotone piece [ta, tb] (bracketed). */
static double
herm_root (const double P[4], double c, double ta, double tb)
{
  double lo = ta, hi = tb, flo = hval (P, ta, NULL) - c;
  double fhi = hval (P, tb, NULL) - c, t;
  int it;
  if (flo == 0)
    return ta;
  if (fhi == 0)
    return tb;
  t = lo - flo * (hi - lo) / (fhi - flo);
  for (it = 0; it < 100; it++)
    {
      double dH, fv = hval (P, t, &dH) - c, tn;
      if (fv == 0)
        return t;
      if ((fv > 0) == (flo > 0))
        lo = t, flo = fv;
      else
        hi = t;
      tn = (dH != 0) ? t - fv / dH : 0.5 * (lo + hi);
      if (!(tn > lo && tn < hi))
        tn = 0.5 * (lo + hi);
      if (fabs (tn - t) <= 1e-16)
        return tn;
      t = tn;
      if (hi - lo <= 1e-16)
        break;
    }
  return t;
}

/* ---- Hysteretic AFT -------------------------------------------------- */

/* Dependency of the slider offset s on one cell's Hermite data. */
typedef struct
{
  int has;
  size_t cell;
  double w[4];
} sdep;

typedef struct
{
  size_t nt;
  double hd;      /* d = hd * ud: h * ud_scale */
  double *du, *dud;          /* dense rows (NULL: none)  */
  const fric_proj *pr;       /* projected rows (npr)     */
  size_t npr;
} jacacc;

/* Adds scale * (w0 du_m + w1 dd_m + w2 du_m1 + w3 dd_m1) to the
 * projected row 'row' of every projection (d = hd ud). */
static void
acc_proj (const jacacc *A, size_t row, size_t m, size_t m1,
          const double w[4], double scale)
{
  size_t k, c;
  for (k = 0; k < A->npr; k++)
    {
      const fric_proj *P = &A->pr[k];
      size_t nc = P->nc;
      double *g = P->g + row * nc;
      double a0 = scale * w[0], a1 = scale * w[1] * A->hd;
      double a2 = scale * w[2], a3 = scale * w[3] * A->hd;
      if (P->bu != NULL)
        {
          const double *u0 = P->bu + m * nc, *u1 = P->bu + m1 * nc;
          for (c = 0; c < nc; c++)
            g[c] += a0 * u0[c] + a2 * u1[c];
        }
      if (P->bd != NULL)
        {
          const double *d0 = P->bd + m * nc, *d1 = P->bd + m1 * nc;
          for (c = 0; c < nc; c++)
            g[c] += a1 * d0[c] + a3 * d1[c];
        }
    }
}

/* Adds scale * d(H-combination w of cell m)/d(u, ud) to row 'row'. */
static void
acc_cell (const jacacc *A, size_t row, size_t m, const double w[4],
          double scale)
{
  size_t nt = A->nt, m1 = (m + 1) % nt;
  if (A->npr > 0)
    acc_proj (A, row, m, m1, w, scale);
  if (A->du == NULL)
    return;
  A->du[row * nt + m] += scale * w[0];
  A->dud[row * nt + m] += scale * w[1] * A->hd;
  A->du[row * nt + m1] += scale * w[2];
  A->dud[row * nt + m1] += scale * w[3] * A->hd;
}

/* Adds scale * d u_m / d(u, ud) (the sample itself) to row 'row'. */
static void
acc_sample (const jacacc *A, size_t row, size_t m, double scale)
{
  static const double w[4] = { 1.0, 0.0, 0.0, 0.0 };
  if (A->npr > 0)
    acc_proj (A, row, m, m, w, scale);
  if (A->du != NULL)
    A->du[row * A->nt + m] += scale;
}

/* Kink correction of a slip onset at ts in cell j (data P), sign sig,
 * slider dependency sd (see elements.h). */
static void
kink (const fric_elem *el, size_t nt, size_t j, const double P[4], double ts,
      int sig, const sdep *sd, double f[], const jacacc *A)
{
  double h = 2.0 * M_PI / nt, b[4], db[4], ddb[4], Hp = 0, Hpp = 0, gp;
  double J, al = ts, B2 = al * al - al + 1.0 / 6.0, dB2 = 2 * al - 1;
  size_t j1 = (j + 1) % nt;
  int i;
  herm (ts, b, db, ddb);
  for (i = 0; i < 4; i++)
    {
      Hp += db[i] * P[i];
      Hpp += ddb[i] * P[i];
    }
  fric_g (el, sig * el->y, &gp);
  J = -gp * Hp / h;
  f[j] += 0.5 * h * J * B2 * (1 - al);
  f[j1] += 0.5 * h * J * B2 * al;
  if (A == NULL || Hp == 0)
    return;
  {
    /* directions: the four Hermite data of the cell, then s */
    double dts[5], dJ[5], d0[5], d1[5];
    for (i = 0; i < 4; i++)
      {
        dts[i] = -b[i] / Hp;
        dJ[i] = -gp / h * (db[i] + Hpp * dts[i]);
      }
    dts[4] = 1.0 / Hp;
    dJ[4] = -gp / h * Hpp * dts[4];
    for (i = 0; i < 5; i++)
      {
        d0[i] = 0.5 * h * (dJ[i] * B2 * (1 - al)
                           + J * (dB2 * (1 - al) - B2) * dts[i]);
        d1[i] = 0.5 * h * (dJ[i] * B2 * al + J * (dB2 * al + B2) * dts[i]);
      }
    {
      double w0[4], w1[4];
      for (i = 0; i < 4; i++)
        {
          w0[i] = d0[i];
          w1[i] = d1[i];
        }
      acc_cell (A, j, j, w0, 1.0);
      acc_cell (A, j1, j, w1, 1.0);
    }
    if (sd->has)
      {
        acc_cell (A, j, sd->cell, sd->w, d0[4]);
        acc_cell (A, j1, sd->cell, sd->w, d1[4]);
      }
  }
}

/* The sample loop of fric_aft and fric_aft_proj: Jacobian rows into Ap
 * (NULL: none). */
static void
aft_run (const fric_elem *el, size_t nt, const double u[], const double ud[],
         double ud_scale, int correct, double f[], const jacacc *Ap,
         int *mode0, double *e0)
{
  double h = 2.0 * M_PI / nt, y = el->y, s, u0 = u[0];
  int mode = FRIC_STUCK;
  sdep sd;
  size_t c;
  memset (f, 0, nt * sizeof f[0]);
  /* stuck start, centred slider */
  sd.has = 0;
  sd.cell = 0;
  sd.w[0] = 1, sd.w[1] = sd.w[2] = sd.w[3] = 0;
  if (u0 > y)
    s = u0 - y, sd.has = 1;
  else if (u0 < -y)
    s = u0 + y, sd.has = 1;
  else
    s = 0.0;
  for (c = 0; c < 2 * nt; c++)
    {
      size_t j = c % nt, j1 = (j + 1) % nt;
      double P[4], tk[4];
      int nc, k, npiece;
      P[0] = u[j];
      P[1] = h * ud_scale * ud[j];
      P[2] = u[j1];
      P[3] = h * ud_scale * ud[j1];
      tk[0] = 0.0;
      nc = herm_crit (P, tk + 1);
      tk[nc + 1] = 1.0;
      npiece = nc + 1;
      for (k = 0; k < npiece; k++)
        {
          double ta = tk[k], tb = tk[k + 1], slope, eb, target;
          int dir, sig;
          hval (P, 0.5 * (ta + tb), &slope);
          if (slope == 0)
            continue;
          dir = slope > 0 ? 1 : -1;
          if ((mode == FRIC_SLIP_POS && dir < 0)
              || (mode == FRIC_SLIP_NEG && dir > 0))
            {
              double b[4];
              herm (ta, b, NULL, NULL);
              s = b[0] * P[0] + b[1] * P[1] + b[2] * P[2] + b[3] * P[3]
                  - (mode == FRIC_SLIP_POS ? y : -y);
              sd.has = 1;
              sd.cell = j;
              memcpy (sd.w, b, sizeof b);
              mode = FRIC_STUCK;
            }
          if (mode != FRIC_STUCK)
            continue;
          eb = hval (P, tb, NULL) - s;
          if (dir > 0 && eb > y)
            sig = 1;
          else if (dir < 0 && eb < -y)
            sig = -1;
          else
            continue;
          target = s + sig * y;
          {
            double ts = herm_root (P, target, ta, tb);
            if (c >= nt && correct)
              kink (el, nt, j, P, ts, sig, &sd, f, Ap);
          }
          mode = sig > 0 ? FRIC_SLIP_POS : FRIC_SLIP_NEG;
        }
      if (c + 1 >= nt && c + 2 <= 2 * nt)
        {
          /* value at sample j1 of the steady period */
          if (mode == FRIC_STUCK)
            {
              double dg, e = u[j1] - s;
              f[j1] += fric_g (el, e, &dg);
              if (Ap)
                {
                  acc_sample (Ap, j1, j1, dg);
                  if (sd.has)
                    acc_cell (Ap, j1, sd.cell, sd.w, -dg);
                }
              if (c + 1 == nt && e0)
                *e0 = e;
            }
          else
            {
              f[j1] += (mode == FRIC_SLIP_POS ? 1 : -1) * el->fs;
              if (c + 1 == nt && e0)
                *e0 = (mode == FRIC_SLIP_POS ? 1 : -1) * y;
            }
          if (c + 1 == nt && mode0)
            *mode0 = mode;
        }
    }
}

int
fric_aft (const fric_elem *el, size_t nt, const double u[], const double ud[],
          double ud_scale, int correct, double f[], double df_du[],
          double df_dud[], int *mode0, double *e0)
{
  jacacc A;
  A.nt = nt;
  A.hd = 2.0 * M_PI / nt * ud_scale;
  A.du = df_du;
  A.dud = df_dud;
  A.pr = NULL;
  A.npr = 0;
  aft_run (el, nt, u, ud, ud_scale, correct, f,
           (df_du != NULL && df_dud != NULL) ? &A : NULL, mode0, e0);
  return 0;
}

int
fric_aft_proj (const fric_elem *el, size_t nt, const double u[],
               const double ud[], double ud_scale, int correct, double f[],
               const fric_proj pr[], size_t npr, int *mode0, double *e0)
{
  jacacc A;
  A.nt = nt;
  A.hd = 2.0 * M_PI / nt * ud_scale;
  A.du = NULL;
  A.dud = NULL;
  A.pr = pr;
  A.npr = pr != NULL ? npr : 0;
  aft_run (el, nt, u, ud, ud_scale, correct, f, A.npr > 0 ? &A : NULL,
           mode0, e0);
  return 0;
}
