/* isolators/elements/friction_aft.c -- dry-friction elements: hysteretic AFT with
 * exact Jacobian, describing functions, hybrid stick/slip integration.
 *
 * Part of isocont.  See friction.h for the equations. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_ellint.h>
#include "cont.h"
#include "friction.h"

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
      double r2 = e * e + 1.0, r = sqrt (r2);
      if (dg)
        *dg = 1.0 + el->gamma * (1.0 - el->delta / (r2 * r));
      return e + el->gamma * (1.0 - el->delta / r) * e;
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
  double *du, *dud;
} jacacc;

/* Adds scale * d(H-combination w of cell m)/d(u, ud) to row 'row'. */
static void
acc_cell (const jacacc *A, size_t row, size_t m, const double w[4],
          double scale)
{
  size_t nt = A->nt, m1 = (m + 1) % nt;
  A->du[row * nt + m] += scale * w[0];
  A->dud[row * nt + m] += scale * w[1] * A->hd;
  A->du[row * nt + m1] += scale * w[2];
  A->dud[row * nt + m1] += scale * w[3] * A->hd;
}

/* Kink correction of a slip onset at ts in cell j (data P), sign sig,
 * slider dependency sd (see friction.h). */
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

int
fric_aft (const fric_elem *el, size_t nt, const double u[], const double ud[],
          double ud_scale, int correct, double f[], double df_du[],
          double df_dud[], int *mode0, double *e0)
{
  double h = 2.0 * M_PI / nt, y = el->y, s, u0 = u[0];
  int mode = FRIC_STUCK;
  sdep sd;
  jacacc A, *Ap = NULL;
  size_t c;
  memset (f, 0, nt * sizeof f[0]);
  A.nt = nt;
  A.hd = h * ud_scale;
  A.du = df_du;
  A.dud = df_dud;
  if (df_du != NULL && df_dud != NULL)
    Ap = &A;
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
                  df_du[j1 * nt + j1] += dg;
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
  return 0;
}

/* ---- Describing functions -------------------------------------------- */

/* Gauss-Legendre nodes and weights on [-1, 1] (n <= 64). */
#define FRIC_GL 48
static void
gl_rule (int n, double x[], double w[])
{
  int i, k;
  for (i = 0; i < (n + 1) / 2; i++)
    {
      double z = cos (M_PI * (i + 0.75) / (n + 0.5)), pp = 0, z1;
      int it;
      for (it = 0; it < 100; it++)
        {
          double p1 = 1.0, p2 = 0.0, p3;
          for (k = 1; k <= n; k++)
            {
              p3 = p2;
              p2 = p1;
              p1 = ((2.0 * k - 1.0) * z * p2 - (k - 1.0) * p3) / k;
            }
          pp = n * (z * p1 - p2) / (z * z - 1.0);
          z1 = z;
          z = z1 - p1 / pp;
          if (fabs (z - z1) <= 1e-15)
            break;
        }
      x[i] = -z;
      x[n - 1 - i] = z;
      w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
}

int
hslds_df (double gamma, double delta, double U, double *P, double *dP)
{
  double x[FRIC_GL], w[FRIC_GL];
  int i, need_gl = (dP != NULL) || U < 0.05;
  double Pv = 0, dPv = 0;
  if (U <= 0)
    {
      if (P)
        *P = 0;
      if (dP)
        *dP = gamma * (1.0 - delta);
      return 0;
    }
  if (need_gl)
    {
      /* (4/pi) int_0^{pi/2} ... : psi = pi/4 (1 + x) */
      gl_rule (FRIC_GL, x, w);
      for (i = 0; i < FRIC_GL; i++)
        {
          double psi = 0.25 * M_PI * (1.0 + x[i]), sn = sin (psi);
          double r2 = 1.0 + U * U * sn * sn, r = sqrt (r2);
          double wi = w[i] * 0.25 * M_PI * 4.0 / M_PI;
          Pv += wi * gamma * (1.0 - delta / r) * U * sn * sn;
          dPv += wi * gamma * (1.0 - delta / (r2 * r)) * sn * sn;
        }
    }
  if (U >= 0.05)
    {
      gsl_sf_result K, E;
      double k = U / sqrt (1.0 + U * U), q = sqrt (1.0 + U * U);
      /* K(k), E(k) are defined for k^2 < 1 only (GSL signals otherwise):
       * k rounds to 1 for U > ~1e8 and is NaN for U = inf */
      if (!(k * k < 1.0)
          || gsl_sf_ellint_Kcomp_e (k, GSL_PREC_DOUBLE, &K) != GSL_SUCCESS
          || gsl_sf_ellint_Ecomp_e (k, GSL_PREC_DOUBLE, &E) != GSL_SUCCESS)
        return 1;
      Pv = gamma * U
           + 4.0 * gamma * delta / M_PI * (K.val / (U * q) - q * E.val / U);
    }
  if (P)
    *P = Pv;
  if (dP)
    *dP = dPv;
  return 0;
}

int
fric_df (const fric_elem *el, double U, double *P, double *Q, double *dP,
         double *dQ)
{
  double y = el->y, fs = el->fs, Pv, Qv = 0, dPv, dQv = 0;
  if (U < 0)
    U = -U;
  if (U <= y)
    {
      if (el->kind == FRIC_LINEAR)
        Pv = el->k * U, dPv = el->k;
      else
        {
          double Ps, dPs;
          if (hslds_df (el->gamma, el->delta, U, &Ps, &dPs))
            return 1;
          Pv = U + Ps;
          dPv = 1.0 + dPs;
        }
    }
  else
    {
      double sn1 = 1.0 - 2.0 * y / U, psi1 = M_PI - asin (sn1);
      Qv = 4.0 * fs / M_PI * (1.0 - y / U);
      dQv = 4.0 * fs * y / (M_PI * U * U);
      if (el->kind == FRIC_LINEAR)
        {
          double th = psi1 - 0.5 * M_PI, st = sin (th), ct = cos (th);
          Pv = el->k * U / M_PI * (th - st * ct);
          dPv = el->k / M_PI * (th - st * ct) - 4.0 * el->k * y / (M_PI * U)
                                                    * st;
        }
      else
        {
          double x[FRIC_GL], w[FRIC_GL], I = 0, dI = 0;
          double a = 0.5 * M_PI, b = psi1, hw = 0.5 * (b - a);
          int i;
          gl_rule (FRIC_GL, x, w);
          for (i = 0; i < FRIC_GL; i++)
            {
              double psi = a + hw * (1.0 + x[i]), sn = sin (psi), dg;
              double gv = fric_g (el, y - U + U * sn, &dg);
              I += w[i] * hw * gv * sn;
              dI += w[i] * hw * dg * (sn - 1.0) * sn;
            }
          Pv = 2.0 / M_PI * (I - fs * cos (psi1));
          dPv = 2.0 / M_PI * dI;
        }
    }
  if (P)
    *P = Pv;
  if (Q)
    *Q = Qv;
  if (dP)
    *dP = dPv;
  if (dQ)
    *dQ = dQv;
  return 0;
}

/* ---- Hybrid stick/slip time integration ------------------------------ */

fric_td_params
fric_td_params_default (void)
{
  fric_td_params p;
  p.epsabs = 1e-12;
  p.epsrel = 1e-11;
  p.min_periods = 5;
  p.max_periods = 4000;
  p.steady_tol = 1e-9;
  p.event_tol = 1e-13;
  return p;
}

typedef struct
{
  const fric_sys *S;
  double Omega;
  int mode;
  double s;
} td_ctx;

static double
elem_force (const td_ctx *c, double u)
{
  if (c->mode == FRIC_STUCK)
    return fric_g (&c->S->el, u - c->s, NULL);
  return (c->mode == FRIC_SLIP_POS ? 1 : -1) * c->S->el.fs;
}

static int
td_rhs (double t, const double yv[], double dy[], void *params)
{
  const td_ctx *c = params;
  const fric_sys *S = c->S;
  double u = yv[0], v = yv[1], fsm = 0;
  if (S->has_s)
    fsm = S->gamma_s * (1.0 - S->delta_s / sqrt (u * u + 1.0)) * u;
  dy[0] = v;
  dy[1] = -2.0 * S->xi * v - S->klin * u - fsm - elem_force (c, u)
          + c->Omega * c->Omega * S->Zhat * sin (c->Omega * t);
  return GSL_SUCCESS;
}

/* Violation of the current mode (> 0: the mode has ended).  Stuck:
 * |f| - Fs, written as |e| - y (g is increasing) less a tolerance for the
 * rounding of e = u - s; slipping: minus the slip velocity sgn(s') u'. */
static double
td_phi (const td_ctx *c, const double yv[])
{
  if (c->mode == FRIC_STUCK)
    {
      double y = c->S->el.y, e = yv[0] - c->s;
      double tol = 1e-12 * y + 64 * DBL_EPSILON * (fabs (yv[0]) + fabs (c->s));
      return fabs (e) - y - tol;
    }
  return -(c->mode == FRIC_SLIP_POS ? 1 : -1) * yv[1];
}

typedef struct
{
  gsl_odeiv2_step *st;
  gsl_odeiv2_control *co;
  gsl_odeiv2_evolve *ev;
  gsl_odeiv2_system sys;
  td_ctx c;
  double t, h, hmax;
  double yv[2];
  fric_td_params par;
} td_run;

static void
td_switch (td_run *R)
{
  td_ctx *c = &R->c;
  double y = c->S->el.y;
  if (c->mode == FRIC_STUCK)
    {
      int sig = (R->yv[0] - c->s > 0) ? 1 : -1;
      if (sig * R->yv[1] >= 0)
        c->mode = sig > 0 ? FRIC_SLIP_POS : FRIC_SLIP_NEG;
    }
  else
    {
      /* stick onset: the slip velocity is zero by definition (removing the
       * location error avoids Zeno-like re-triggering); the element sticks
       * unless the stuck acceleration keeps it moving the same way (a
       * touch of u' = 0), in which case it goes on slipping */
      int sig = (c->mode == FRIC_SLIP_POS) ? 1 : -1;
      double dy[2], s_old = c->s;
      int m_old = c->mode;
      R->yv[1] = 0.0;
      c->s = R->yv[0] - sig * y;
      c->mode = FRIC_STUCK;
      td_rhs (R->t, R->yv, dy, c);
      if (sig * dy[1] > 0)
        {
          c->mode = m_old;
          c->s = s_old;
        }
    }
  gsl_odeiv2_evolve_reset (R->ev);
}

/* Advances to t_end, locating and applying every stick/slip event. */
static int
td_advance (td_run *R, double t_end)
{
  int guard = 0;
  while (R->t < t_end)
    {
      double t0 = R->t, y0[2], st;
      y0[0] = R->yv[0];
      y0[1] = R->yv[1];
      if (R->h > R->hmax)
        R->h = R->hmax;
      st = gsl_odeiv2_evolve_apply (R->ev, R->co, R->st, &R->sys, &R->t,
                                    t_end, &R->h, R->yv);
      if (st != GSL_SUCCESS)
        return CONT_EGSL;
      if (td_phi (&R->c, R->yv) > 0)
        {
          /* locate the event in (t0, t] by Illinois regula falsi, each trial
           * a single rk8pd step from (t0, y0) */
          double lo = 0, hi = R->t - t0, flo = td_phi (&R->c, y0);
          double fhi = td_phi (&R->c, R->yv), tm = hi, ym[2], yerr[2];
          int side = 0, it;
          if (flo > 0)
            flo = 0;
          ym[0] = R->yv[0];
          ym[1] = R->yv[1];
          for (it = 0; it < 200 && hi - lo > R->par.event_tol; it++)
            {
              double fm;
              tm = lo - flo * (hi - lo) / (fhi - flo);
              if (!(tm > lo && tm < hi))
                tm = 0.5 * (lo + hi);
              ym[0] = y0[0];
              ym[1] = y0[1];
              gsl_odeiv2_step_reset (R->st);
              if (gsl_odeiv2_step_apply (R->st, t0, tm, ym, yerr, NULL, NULL,
                                         &R->sys) != GSL_SUCCESS)
                return CONT_EGSL;
              fm = td_phi (&R->c, ym);
              if (fm > 0)
                {
                  hi = tm, fhi = fm;
                  if (side == 1)
                    flo *= 0.5;
                  side = 1;
                }
              else
                {
                  lo = tm, flo = fm;
                  if (side == -1)
                    fhi *= 0.5;
                  side = -1;
                }
            }
          R->t = t0 + tm;
          R->yv[0] = ym[0];
          R->yv[1] = ym[1];
          td_switch (R);
          if (++guard > 100000)
            return CONT_EMAXITER;
        }
    }
  return CONT_OK;
}

static double
td_edef (const td_run *R)
{
  const td_ctx *c = &R->c;
  if (c->mode == FRIC_STUCK)
    return R->yv[0] - c->s;
  return (c->mode == FRIC_SLIP_POS ? 1 : -1) * c->S->el.y;
}

int
fric_td_steady (const fric_sys *S, double Omega, double y[3],
                const hb_plan *hp, const fric_td_params *par, double X[],
                size_t *periods)
{
  td_run R;
  fric_td_params dp = fric_td_params_default ();
  size_t nt, j, np = 0;
  double T, *us, yield, e, dprev = 0;
  int st = CONT_OK, steady = 0;
  if (S == NULL || y == NULL || hp == NULL || X == NULL || !(Omega > 0)
      || hb_plan_ndof (hp) != 1)
    return CONT_EINVAL;
  if (par == NULL)
    par = &dp;
  /* GSL's error control signals negative tolerances */
  if (!(par->epsabs >= 0.0) || !(par->epsrel >= 0.0))
    return CONT_EINVAL;
  yield = S->el.y;
  nt = hb_plan_nt (hp);
  us = malloc (nt * sizeof *us);
  memset (&R, 0, sizeof R);
  R.par = *par;
  R.c.S = S;
  R.c.Omega = Omega;
  R.st = gsl_odeiv2_step_alloc (gsl_odeiv2_step_rk8pd, 2);
  R.co = gsl_odeiv2_control_standard_new (par->epsabs, par->epsrel, 1.0, 0.0);
  R.ev = gsl_odeiv2_evolve_alloc (2);
  if (us == NULL || R.st == NULL || R.co == NULL || R.ev == NULL)
    {
      st = CONT_ENOMEM;
      goto done;
    }
  R.sys.function = td_rhs;
  R.sys.jacobian = NULL;
  R.sys.dimension = 2;
  R.sys.params = &R.c;
  T = 2.0 * M_PI / Omega;
  R.hmax = T / 64.0;
  R.h = T / 256.0;
  R.yv[0] = y[0];
  R.yv[1] = y[1];
  /* initial mode from (u, u', s) */
  e = y[0] - y[2];
  R.c.mode = FRIC_STUCK;
  R.c.s = y[2];
  if (e >= yield * (1.0 - 1e-12))
    {
      R.c.s = y[0] - yield;
      if (y[1] > 0)
        R.c.mode = FRIC_SLIP_POS;
    }
  else if (e <= -yield * (1.0 - 1e-12))
    {
      R.c.s = y[0] + yield;
      if (y[1] < 0)
        R.c.mode = FRIC_SLIP_NEG;
    }
  while (!steady)
    {
      double z0[3], z1[3], d = 0, rho;
      int i;
      z0[0] = R.yv[0], z0[1] = R.yv[1], z0[2] = td_edef (&R);
      st = td_advance (&R, (np + 1) * T);
      if (st != CONT_OK)
        goto done;
      np++;
      z1[0] = R.yv[0], z1[1] = R.yv[1], z1[2] = td_edef (&R);
      for (i = 0; i < 3; i++)
        {
          double di = fabs (z1[i] - z0[i]) / (1.0 + fabs (z1[i]));
          if (di > d)
            d = di;
        }
      if (!isfinite (d))
        {
          st = CONT_ENAN;
          goto done;
        }
      /* remaining transient ~ d rho / (1 - rho), rho = contraction per
       * period estimated from two successive changes */
      rho = (dprev > 0) ? d / dprev : 1.0;
      dprev = d;
      if (np >= par->min_periods && rho < 0.99
          && d * rho / (1.0 - rho) <= par->steady_tol)
        steady = 1;
      else if (np >= par->min_periods && d <= 1e-3 * par->steady_tol)
        steady = 1;
      else if (np >= par->max_periods)
        break;
    }
  /* record one more period at the plan's phases */
  {
    double t0 = np * T;
    for (j = 0; j < nt; j++)
      {
        st = td_advance (&R, t0 + T * (double) j / (double) nt);
        if (st != CONT_OK)
          goto done;
        us[j] = R.yv[0];
      }
    st = td_advance (&R, t0 + T);
    if (st != CONT_OK)
      goto done;
    np++;
  }
  st = hb_from_time (hp, us, X);
  if (st == CONT_OK && !steady)
    st = CONT_EMAXITER;
  y[0] = R.yv[0];
  y[1] = R.yv[1];
  y[2] = R.yv[0] - td_edef (&R);
  if (periods)
    *periods = np;
done:
  free (us);
  if (R.ev)
    gsl_odeiv2_evolve_free (R.ev);
  if (R.co)
    gsl_odeiv2_control_free (R.co);
  if (R.st)
    gsl_odeiv2_step_free (R.st);
  return st;
}

int
fric_state_from_hb (const fric_sys *S, double Omega, const hb_plan *hp,
                    const double X[], double y[3])
{
  size_t nt;
  double *u, *du, *f, e0 = 0;
  int mode0 = FRIC_STUCK, st;
  if (S == NULL || hp == NULL || X == NULL || y == NULL
      || hb_plan_ndof (hp) != 1)
    return CONT_EINVAL;
  nt = hb_plan_nt (hp);
  u = malloc (3 * nt * sizeof *u);
  if (u == NULL)
    return CONT_ENOMEM;
  du = u + nt;
  f = du + nt;
  st = hb_to_time (hp, X, u, du);
  if (st == CONT_OK)
    {
      fric_aft (&S->el, nt, u, du, 1.0, 0, f, NULL, NULL, &mode0, &e0);
      y[0] = u[0];
      y[1] = Omega * du[0];
      y[2] = u[0] - e0;
    }
  free (u);
  return st;
}
