/* isolators/nsys/nsys_force.c -- the hb_system of a user-defined n-DOF system.
 *
 * Part of isocont (libiso).  Callbacks of nsys_hb_system (nsys.h), with
 * p = [Omega, params...] and time in the units of the system:
 *
 *   mck:    M, C (or alpha M + beta K), K.
 *   force:  for every element e and sample theta_j
 *             r_e = w_e . q_j + wb_e z(theta_j),
 *             r_e' = w_e . q_j' + wb_e z'(theta_j),
 *             f(theta_j) += w_e f_e(r_e, r_e'),
 *           smooth elements pointwise with analytic df/dq = w_e f_e,r w_e^T
 *           and df/dq' = w_e f_e,r' w_e^T (HB_JAC_LOCAL); with a Jenkins
 *           or HSLDS-slider element the whole period goes through the
 *           hysteretic AFT of elements.h (fric_aft), whose exact
 *           d f_j / d r_l, d f_j / d r'_l chain to q with the weights
 *           (HB_JAC_DENSE; smooth elements then fill the diagonal
 *           blocks).  The Jenkins element is fric_elem FRIC_LINEAR (k, y =
 *           fs / k) in file units; the HSLDS slider runs dimensionless,
 *           u = r / a, slip force fs / (k a), force k a f^(u), so
 *           df/dr = k df^/du.
 *   loss:   the loss matrix acts on harmonic k >= 1 of the complex
 *           amplitude Q = a - i b (x = a cos + b sin = Re(Q e^{i theta}))
 *           as i sgn(Omega) Hs Q, i.e. as the real series sgn(Omega) Hs
 *           (b cos - a sin), as in (-w^2 M + i w C + K + i Hs) Q = F.  It
 *           is the frequency-domain term (fdres, exact, constant
 *           Jacobian) on the cos/sin blocks of harmonic k >= 1
 *             F_c += s Hs b_k,  F_s -= s Hs a_k,  s = sgn(Omega)
 *           (0 on the mean), and hill_d1 adds the harmonic-wise
 *           equivalent viscous matrix Hs / (k |Omega|) to the cos-cos and
 *           sin-sin blocks of harmonic k of Hill's D1, so that J carries
 *           that matrix times i k Omega (= the fdres Jacobian): the
 *           perturbation sees a causal viscous damping on each harmonic
 *           (the term i Hs sgn(k) in J alone would give the non-causal
 *           block (s + ikW)^2 M + K + i Hs, with roots Re s > 0, i.e.
 *           spurious unstable Hill exponents).  Residual, Jacobian and
 *           Hill matrices equal those of the former period-wide
 *           operator on q' (f_Hs = Hs c * q', c(d) = sum_k 2 cos(k d) /
 *           (nt k |Omega|), dense Jacobian), which cost every mount with
 *           loss factors the dense AFT chain rule; the time-domain force
 *           is now LOCAL unless a hysteretic element exists.
 *   excite: forces F Omega^omega_power cos/sin(theta) and the base
 *           coupling k_b z + c_b z' + i Hs_b z (the last by the rule of
 *           the loss matrix, sgn(Omega) h_b (b_z cos - a_z sin), on the
 *           known z).
 *
 * Scratch: the hysteretic AFT needs per-period arrays (3 nt values per
 * element and, for the Jacobian, 2 nt^2); the callbacks have no object to
 * keep them in (the hb_system params are the borrowed system), so they
 * are allocated per call (a deviation from STYLE rule 3, negligible next
 * to the dense chain rule of hb_model).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nsys.h"
#include "nsys_internal.h"
#include "elements.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void
nsys_base_motion (const nsys *S, const double p[], double theta, double *z,
                  double *dz)
{
  double Z, W = p[0];
  *z = 0.0;
  *dz = 0.0;
  if (!S->has_base)
    return;
  Z = nsys_value_eval (S->base_amp, p);
  if (S->base_form == NSYS_COS)
    {
      *z = Z * cos (theta);
      *dz = -Z * W * sin (theta);
    }
  else
    {
      *z = Z * sin (theta);
      *dz = Z * W * cos (theta);
    }
}

static int
nsys_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
          double K[], void *params)
{
  const nsys *S = params;
  size_t n, i;
  if (S == NULL || ndof != S->ndof || np < 1 + S->nparams)
    return CONT_EINVAL;
  n = ndof * ndof;
  memcpy (M, S->M, n * sizeof *M);
  memcpy (K, S->K, n * sizeof *K);
  if (S->rayleigh)
    {
      double al = nsys_value_eval (S->alpha, p);
      double be = nsys_value_eval (S->beta, p);
      for (i = 0; i < n; i++)
        C[i] = al * S->M[i] + be * S->K[i];
    }
  else
    memcpy (C, S->C, n * sizeof *C);
  return 0;
}

int
nsys_smooth_eval (const nsys_element *e, const double p[], double r,
                  double v, double *f, double *dfr, double *dfv)
{
  size_t j;
  *f = *dfr = *dfv = 0.0;
  switch (e->kind)
    {
    case NSYS_POLY_SPRING:
      for (j = 0; j < e->nterms; j++)
        {
          double d;
          *f += elem_poly_spring_term (nsys_value_eval (e->coef[j], p),
                                       e->powers[j], r, &d);
          *dfr += d;
        }
      return 0;
    case NSYS_POLY_DAMPER:
      for (j = 0; j < e->nterms; j++)
        {
          double d;
          *f += elem_poly_damper_term (nsys_value_eval (e->coef[j], p),
                                       e->powers[j], e->signed_powers, v,
                                       &d);
          *dfv += d;
        }
      return 0;
    case NSYS_HSLDS:
      {
        /* f = k a g(r / a), df/dr = k g'(r / a) */
        double k = nsys_value_eval (e->k, p), a = nsys_value_eval (e->a, p);
        double gam = nsys_value_eval (e->gamma, p);
        double del = nsys_value_eval (e->delta, p), B, dB;
        if (!(a > 0) || (e->taylor - 1) / 2 > ELEM_TAYLOR_MAX / 2)
          return 1;
        B = elem_hslds (e->lin ? 1.0 : 0.0, gam, del, e->taylor, r / a, &dB);
        *f = k * a * B;
        *dfr = k * dB;
        return 0;
      }
    case NSYS_GEOM_DAMPER:
      {
        /* f = 2 c w(r / a) r', df/dr = (df/du) / a */
        double a = nsys_value_eval (e->a, p), c = nsys_value_eval (e->c, p);
        double dfu;
        if (!(a > 0))
          return 1;
        *f = elem_geom_damper (c, r / a, v, &dfu, dfv);
        *dfr = dfu / a;
        return 0;
      }
    case NSYS_CONTACT:
      {
        /* the sides enums of nsys.h and elements.h agree */
        double k = nsys_value_eval (e->k, p), c = nsys_value_eval (e->c, p);
        double g = nsys_value_eval (e->gap, p);
        if (!(k >= 0) || !(c >= 0) || !(g >= 0))
          return 1;
        *f = elem_contact (k, c, g, e->sides, r, v, dfr, dfv);
        return 0;
      }
    default:
      return 1;
    }
}

int
nsys_check_contact (const nsys_element *e, const double p[], const char *lab,
                    char *err, size_t errlen)
{
  double k = nsys_value_eval (e->k, p), c = nsys_value_eval (e->c, p);
  double g = nsys_value_eval (e->gap, p);
  const char *bad = NULL;
  double v = 0.0;
  if (!(k >= 0) || !isfinite (k))
    bad = "k", v = k;
  else if (!(c >= 0) || !isfinite (c))
    bad = "c", v = c;
  else if (!(g >= 0) || !isfinite (g))
    bad = "gap", v = g;
  if (bad != NULL)
    {
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "%s: %s = %g must be >= 0", lab, bad, v);
      return ISO_EPARAM;
    }
  if (e->sides != NSYS_SIDES_BOTH && e->sides != NSYS_SIDES_POS
      && e->sides != NSYS_SIDES_NEG)
    {
      if (err != NULL && errlen > 0)
        snprintf (err, errlen, "%s: sides = %d must be both (0), positive "
                               "(1) or negative (2)", lab, e->sides);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

int
nsys_hyst_elem (const nsys_element *e, const double p[], fric_elem *el,
                double *lscale, double *fscale, double *jscale)
{
  double k = nsys_value_eval (e->k, p), fs = nsys_value_eval (e->fs, p);
  if (e->kind == NSYS_JENKINS)
    {
      *lscale = *fscale = *jscale = 1.0;
      return fric_elem_init (el, FRIC_LINEAR, k, 0.0, 0.0, fs);
    }
  else
    {
      double a = nsys_value_eval (e->a, p);
      double gam = nsys_value_eval (e->gamma, p);
      double del = nsys_value_eval (e->delta, p);
      if (!(a > 0) || !(k > 0) || !(del > 1) || !(gam >= 0))
        return 1;
      *lscale = a;
      *fscale = k * a;
      *jscale = k;
      return fric_elem_init (el, FRIC_QZS, 1.0, gam, del, fs / (k * a));
    }
}

/* Adds the smooth element e with r, r' at the nt samples to f and, if
 * df_dq != NULL, its pointwise Jacobian w f_r w^T (and w f_r' w^T to
 * df_dqd) in the LOCAL layout.  Returns 0, or 1 outside the element's
 * domain. */
static int
smooth_contrib (const nsys_element *e, const double p[], size_t n,
                size_t nt, const double r[], const double rd[], double f[],
                double df_dq[], double df_dqd[])
{
  const double *w = e->w;
  size_t j, i, l;
  for (j = 0; j < nt; j++)
    {
      double fv, dfr, dfv;
      if (nsys_smooth_eval (e, p, r[j], rd[j], &fv, &dfr, &dfv))
        return 1;
      for (i = 0; i < n; i++)
        if (w[i] != 0.0)
          f[j * n + i] += w[i] * fv;
      if (df_dq == NULL)
        continue;
      for (i = 0; i < n; i++)
        for (l = 0; l < n; l++)
          {
            double ww = w[i] * w[l];
            size_t idx = (j * n + i) * n + l;
            if (ww == 0.0)
              continue;
            df_dq[idx] += ww * dfr;
            if (df_dqd != NULL)
              df_dqd[idx] += ww * dfv;
          }
    }
  return 0;
}

/* r_e, r_e' of element e at the nt samples of q, q' and the base motion
 * zs, dzs. */
static void
elem_coords (const nsys_element *e, size_t n, size_t nt, const double q[],
             const double qd[], const double zs[], const double dzs[],
             double r[], double rd[])
{
  const double *w = e->w;
  size_t j, i;
  for (j = 0; j < nt; j++)
    {
      double rr = e->wb * zs[j], vv = e->wb * dzs[j];
      for (i = 0; i < n; i++)
        if (w[i] != 0.0)
          {
            rr += w[i] * q[j * n + i];
            vv += w[i] * qd[j * n + i];
          }
      r[j] = rr;
      rd[j] = vv;
    }
}

static int
nsys_force_cb (size_t ndof, size_t nt, const double theta[], const double q[],
               const double qd[], size_t np, const double p[], double f[],
               double df_dq[], double df_dqd[], void *params)
{
  const nsys *S = params;
  size_t n, j, ie, N;
  int st = 0;
  double *work = NULL, *zs, *dzs, *r, *rd;
  (void) theta;
  if (S == NULL || ndof != S->ndof || np < 1 + S->nparams || nt == 0)
    return CONT_EINVAL;
  n = ndof;
  N = nt * n;
  memset (f, 0, N * sizeof *f);
  if (df_dq != NULL)
    {
      memset (df_dq, 0, N * n * sizeof *df_dq);
      if (df_dqd != NULL)
        memset (df_dqd, 0, N * n * sizeof *df_dqd);
    }
  work = malloc (4 * nt * sizeof *work);
  if (work == NULL)
    return CONT_ENOMEM;
  zs = work;
  dzs = work + nt;
  r = work + 2 * nt;
  rd = work + 3 * nt;
  for (j = 0; j < nt; j++)
    nsys_base_motion (S, p, theta[j], &zs[j], &dzs[j]);
  /* the smooth elements; the hysteretic ones are frequency-domain terms
   * (nsys_fd_cb) */
  for (ie = 0; ie < S->nelem && st == 0; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      if (nsys_elem_hysteretic (e))
        continue;
      elem_coords (e, n, nt, q, qd, zs, dzs, r, rd);
      st = smooth_contrib (e, p, n, nt, r, rd, f, df_dq, df_dqd);
    }
  free (work);
  return st;
}

void
nsys_excitation_time (const nsys *S, const double p[], double theta,
                      double fex[])
{
  size_t i, n = S->ndof;
  double Om = p[0], c = cos (theta), sn = sin (theta);
  for (i = 0; i < n; i++)
    fex[i] = 0.0;
  for (i = 0; i < S->nforce; i++)
    {
      const nsys_force *F = &S->force[i];
      double a
          = nsys_value_eval (F->amp, p) * elem_ipow (Om, F->omega_power);
      if (F->dof < n)
        fex[F->dof] += a * (F->form == NSYS_COS ? c : sn);
    }
  if (S->has_base)
    {
      double z, dz;
      nsys_base_motion (S, p, theta, &z, &dz);
      for (i = 0; i < n; i++)
        fex[i] += (S->kb ? S->kb[i] : 0.0) * z + (S->cb ? S->cb[i] : 0.0) * dz;
    }
}

static int
nsys_excite_cb (const hb_plan *hp, double omega, size_t np, const double p[],
                double Fex[], void *params)
{
  const nsys *S = params;
  size_t ic, is, i, nd;
  if (S == NULL || hp == NULL || np < 1 + S->nparams
      || hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  nd = S->ndof;
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  if (ic == (size_t) -1 || is == (size_t) -1)
    return CONT_EINVAL;
  for (i = 0; i < S->nforce; i++)
    {
      const nsys_force *F = &S->force[i];
      double a = nsys_value_eval (F->amp, p)
                 * elem_ipow (omega, F->omega_power);
      if (F->dof >= nd)
        return CONT_EINVAL;
      Fex[(F->form == NSYS_COS ? ic : is) + F->dof] += a;
    }
  if (S->has_base)
    {
      double Z = nsys_value_eval (S->base_amp, p);
      double s = omega > 0 ? 1.0 : omega < 0 ? -1.0 : 0.0;
      for (i = 0; i < nd; i++)
        {
          double kb = S->kb ? S->kb[i] : 0.0, cb = S->cb ? S->cb[i] : 0.0;
          double hb = S->hb ? S->hb[i] : 0.0;
          if (S->base_form == NSYS_COS)
            {
              /* z = Z cos: k_b Z cos - c_b Z w sin - s hb Z sin */
              Fex[ic + i] += kb * Z;
              Fex[is + i] += -cb * Z * omega - s * hb * Z;
            }
          else
            {
              /* z = Z sin: k_b Z sin + c_b Z w cos + s hb Z cos */
              Fex[is + i] += kb * Z;
              Fex[ic + i] += cb * Z * omega + s * hb * Z;
            }
        }
    }
  return 0;
}

/* The loss matrix as a frequency-domain term (see the header comment),
 * added to F: F_c(k) += s Hs b_k, F_s(k) -= s Hs a_k on harmonic k >= 1,
 * s = sgn(omega); dF_dX (n*n, may be NULL) += its constant matrix.  The
 * system has Hs. */
static int
nsys_loss_fdres (const hb_plan *hp, const double X[], double omega,
                 size_t np, const double p[], double F[], double dF_dX[],
                 void *params)
{
  const nsys *S = params;
  size_t n, nd, j, i, l, nh;
  double s;
  (void) p;
  if (S == NULL || hp == NULL || X == NULL || F == NULL
      || np < 1 + S->nparams || hb_plan_ndof (hp) != S->ndof
      || S->Hs == NULL)
    return CONT_EINVAL;
  if (!(omega != 0.0) || !isfinite (omega))
    return 1; /* sgn(Omega) undefined: outside the domain */
  n = hb_plan_size (hp);
  nd = S->ndof;
  nh = hb_plan_nharm (hp);
  s = omega > 0 ? 1.0 : -1.0;
  for (j = 0; j < nh; j++)
    {
      size_t k = hb_plan_harmonic (hp, j), ic, is;
      if (k == 0)
        continue;
      ic = hb_plan_index (hp, k, HB_COS, 0);
      is = hb_plan_index (hp, k, HB_SIN, 0);
      if (ic == (size_t) -1 || is == (size_t) -1)
        return CONT_EINVAL;
      for (i = 0; i < nd; i++)
        for (l = 0; l < nd; l++)
          {
            double h = s * S->Hs[i * nd + l];
            if (h == 0.0)
              continue;
            F[ic + i] += h * X[is + l];
            F[is + i] -= h * X[ic + l];
            if (dF_dX != NULL)
              {
                dF_dX[(ic + i) * n + is + l] += h;
                dF_dX[(is + i) * n + ic + l] -= h;
              }
          }
    }
  return 0;
}

/* Hill's D1 += Hs / (k |omega|) on the cos-cos and sin-sin blocks of
 * every harmonic k >= 1 of the full plan (the equivalent viscous matrix
 * of the loss term; see the header comment). */
static int
nsys_loss_hill_d1 (const hb_plan *hpf, const double X[], double omega,
                   size_t np, const double p[], double D1[], void *params)
{
  const nsys *S = params;
  size_t n, nd, j, i, l, nh;
  (void) X;
  (void) p;
  if (S == NULL || hpf == NULL || D1 == NULL || np < 1 + S->nparams
      || hb_plan_ndof (hpf) != S->ndof || S->Hs == NULL)
    return CONT_EINVAL;
  if (!(omega != 0.0) || !isfinite (omega))
    return 1;
  n = hb_plan_size (hpf);
  nd = S->ndof;
  nh = hb_plan_nharm (hpf);
  for (j = 0; j < nh; j++)
    {
      size_t k = hb_plan_harmonic (hpf, j), ic, is;
      double sc;
      if (k == 0)
        continue;
      ic = hb_plan_index (hpf, k, HB_COS, 0);
      is = hb_plan_index (hpf, k, HB_SIN, 0);
      if (ic == (size_t) -1 || is == (size_t) -1)
        return CONT_EINVAL;
      sc = 1.0 / ((double) k * fabs (omega));
      for (i = 0; i < nd; i++)
        for (l = 0; l < nd; l++)
          {
            double c = sc * S->Hs[i * nd + l];
            D1[(ic + i) * n + ic + l] += c;
            D1[(is + i) * n + is + l] += c;
          }
    }
  return 0;
}

/* The frequency-domain terms of S (fdres): the loss matrix and the
 * hysteretic elements (nsys_hyst.c), F and dF_dX zeroed first. */
static int
nsys_fd_cb (const hb_plan *hp, const double X[], double omega, size_t np,
            const double p[], double F[], double dF_dX[], void *params)
{
  const nsys *S = params;
  size_t n;
  int st = 0;
  if (S == NULL || hp == NULL || X == NULL || F == NULL
      || np < 1 + S->nparams || hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  n = hb_plan_size (hp);
  memset (F, 0, n * sizeof *F);
  if (dF_dX != NULL)
    memset (dF_dX, 0, n * n * sizeof *dF_dX);
  if (nsys_has_loss (S))
    st = nsys_loss_fdres (hp, X, omega, np, p, F, dF_dX, params);
  if (st == 0 && nsys_has_hysteresis (S))
    st = nsys_hyst_fdres (S, hp, X, omega, p, F, dF_dX);
  return st;
}

/* Hill's D1 terms of S (hill_d1): the loss matrix's equivalent viscous
 * matrix and the hysteretic elements' velocity Galerkin matrix. */
static int
nsys_d1_cb (const hb_plan *hpf, const double X[], double omega, size_t np,
            const double p[], double D1[], void *params)
{
  const nsys *S = params;
  int st = 0;
  if (S == NULL || hpf == NULL || X == NULL || D1 == NULL
      || np < 1 + S->nparams || hb_plan_ndof (hpf) != S->ndof)
    return CONT_EINVAL;
  if (nsys_has_loss (S))
    st = nsys_loss_hill_d1 (hpf, X, omega, np, p, D1, params);
  if (st == 0 && nsys_has_hysteresis (S))
    st = nsys_hyst_hill_d1 (S, hpf, X, omega, p, D1);
  return st;
}

int
nsys_hb_system (const nsys *S, hb_system *sys)
{
  size_t i;
  if (S == NULL || sys == NULL || S->ndof == 0)
    return CONT_EINVAL;
  memset (sys, 0, sizeof *sys);
  sys->ndof = S->ndof;
  sys->np = 1 + S->nparams;
  sys->iomega = 0;
  sys->mck = nsys_mck;
  for (i = 0; i < S->nelem; i++)
    if (!nsys_elem_hysteretic (&S->elem[i]))
      {
        sys->force = nsys_force_cb;
        sys->force_jac = HB_JAC_LOCAL;
      }
  if (nsys_has_loss (S) || nsys_has_hysteresis (S))
    {
      sys->fdres = nsys_fd_cb;
      sys->fdres_jac = 1;
      sys->hill_d1 = nsys_d1_cb;
    }
  sys->excite = nsys_excite_cb;
  sys->params = (void *) S;
  return CONT_OK;
}
