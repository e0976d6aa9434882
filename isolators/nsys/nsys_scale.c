/* isolators/nsys/nsys_scale.c -- the natural scales of an n-DOF system, for
 * continuation settings chosen from the problem (doc/systems.md,
 * "Automatic continuation scaling").
 *
 * Part of isocont (libiso).  nsys_scales_get (nsys.h):
 *
 *   w_ref = sqrt(W0 W1)            (W1 / 2 when W0 = 0)
 *   x_ref = 10 |Z|                 (base-excited: the response near
 *                                   resonance is several Z)
 *         = 10 max_i |Q_i(W0)|     (force-excited: Q the linear response
 *                                   of nsys_linear_guess at the range
 *                                   start, at w_ref if that is singular)
 *   f_ref = max_i M_ii w_ref^2 x_ref
 *   nt    = the next power of two >= 16 H, at least
 *           64 (hysteretic elements only; the file's nt_min
 *           is a floor)
 *
 * and the undamped natural frequencies of the system linearised at rest
 * (K + sum_e k_e w_e w_e^T, M; hysteretic elements stuck), for the
 * plausibility check "no natural frequency in the range".
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "nsys.h"
#include "nsys_internal.h"

/* AFT samples per harmonic of a hysteretic system: the stick/slip
 * transitions are kinks of the force, whose AFT error decays like
 * (H / nt)^2.  16 samples per highest harmonic (rounded up to a power of
 * two) leave the peak of examples/systems/two_mass_jenkins_si.json at
 * H 7 within 3.2e-7 of 1024 samples (64: 4e-5, 256: 8e-8; doc/systems.md,
 * "Automatic continuation scaling"). */
#define NSYS_SCALE_NT_PER_H 16
#define NSYS_SCALE_NT_LO 64
/* Systems larger than this get no modal analysis (dense n^3). */
#define NSYS_SCALE_MODES_MAX 400

size_t
nsys_hyst_nt (const nsys *S, size_t nh)
{
  size_t nt = NSYS_SCALE_NT_LO, cap;
  if (S == NULL || !nsys_has_hysteresis (S) || nh == 0)
    return 0;
  while (nt < NSYS_SCALE_NT_PER_H * nh && nt < ((size_t) 1 << 16))
    nt *= 2;
  cap = nsys_hyst_nt_default (S->ndof);
  if (nt > cap)
    nt = cap;
  while (nt < 2 * nh + 1)
    nt *= 2;
  if (nt < S->nt_min)
    nt = S->nt_min;
  return nt;
}

/* 10 max_i |Q_i(w)| of the linear response at w; NaN if it fails. */
static double
linear_xref (const nsys *S, const double p[], double w)
{
  int st;
  hb_plan *hp = hb_plan_alloc (S->ndof, 1, 4, HB_ALL, &st);
  double *X, *q, x = 0.0;
  size_t i, ic, is, np = 1 + S->nparams;
  if (hp == NULL)
    return NAN;
  X = malloc ((hb_plan_size (hp) + np) * sizeof *X);
  if (X == NULL)
    {
      hb_plan_free (hp);
      return NAN;
    }
  q = X + hb_plan_size (hp);
  memcpy (q, p, np * sizeof *q);
  q[0] = w;
  st = nsys_linear_guess (S, hp, q, X);
  ic = hb_plan_index (hp, 1, HB_COS, 0);
  is = hb_plan_index (hp, 1, HB_SIN, 0);
  for (i = 0; st == CONT_OK && i < S->ndof; i++)
    x = fmax (x, hypot (X[ic + i], X[is + i]));
  free (X);
  hb_plan_free (hp);
  return st == CONT_OK && x > 0 && isfinite (x) ? 10.0 * x : NAN;
}

/* The undamped natural frequencies (ascending, positive eigenvalues of
 * (K_l, M) only) into wn[0..*nw-1]; *nw = 0 if not computed. */
static void
natural_freqs (const nsys *S, const double p[], double *wn, size_t *nw)
{
  size_t n = S->ndof, i, l, ie;
  double *K, *M, *ev;
  *nw = 0;
  if (n > NSYS_SCALE_MODES_MAX)
    return;
  K = malloc ((2 * n * n + n) * sizeof *K);
  if (K == NULL)
    return;
  M = K + n * n;
  ev = M + n * n;
  memcpy (K, S->K, n * n * sizeof *K);
  memcpy (M, S->M, n * n * sizeof *M);
  for (ie = 0; ie < S->nelem; ie++)
    {
      const nsys_element *e = &S->elem[ie];
      double ke, ce;
      nsys_elem_tangent (e, p, &ke, &ce);
      for (i = 0; i < n; i++)
        for (l = 0; l < n; l++)
          K[i * n + l] += ke * e->w[i] * e->w[l];
    }
  if (LAPACKE_dsygv (LAPACK_ROW_MAJOR, 1, 'N', 'U', (lapack_int) n, K,
                     (lapack_int) n, M, (lapack_int) n, ev)
      == 0)
    for (i = 0; i < n; i++)
      if (ev[i] > 0 && isfinite (ev[i]))
        wn[(*nw)++] = sqrt (ev[i]);
  free (K);
}

int
nsys_scales_get (const nsys *S, const double p[], double w0, double w1,
                 size_t nh, nsys_scales *sc)
{
  double wn[NSYS_SCALE_MODES_MAX], mmax = 0.0;
  size_t i, nw;
  if (S == NULL || p == NULL || sc == NULL || !isfinite (w0)
      || !isfinite (w1) || !(w0 >= 0) || !(w1 > w0))
    return CONT_EINVAL;
  memset (sc, 0, sizeof *sc);
  sc->wref = w0 > 0 ? sqrt (w0 * w1) : 0.5 * w1;
  for (i = 0; i < S->ndof; i++)
    mmax = fmax (mmax, S->M[i * S->ndof + i]);
  if (S->has_base)
    sc->xref = 10 * fabs (nsys_value_eval (S->base_amp, p));
  else
    {
      sc->xref = w0 > 0 ? linear_xref (S, p, w0) : NAN;
      if (!isfinite (sc->xref))
        sc->xref = linear_xref (S, p, sc->wref);
    }
  sc->fref = mmax * sc->wref * sc->wref * sc->xref;
  sc->nt = nsys_hyst_nt (S, nh);
  natural_freqs (S, p, wn, &nw);
  sc->wn_min = nw > 0 ? wn[0] : NAN;
  sc->wn_max = nw > 0 ? wn[nw - 1] : NAN;
  sc->nmodes_in_range = 0;
  for (i = 0; i < nw; i++)
    sc->nmodes_in_range += wn[i] >= w0 && wn[i] <= w1;
  sc->nmodes = nw;
  if (!(sc->xref > 0) || !isfinite (sc->xref) || !(sc->fref > 0)
      || !isfinite (sc->fref))
    return ISO_EPARAM;
  if (S->has_base)
    sc->unit = sc->xref >= 0.1 && sc->xref <= 10 && sc->wref >= 0.1
               && sc->wref <= 10;
  else /* the displacement of a force-excited file is often small */
    sc->unit = sc->xref >= 1e-3 && sc->xref <= 1e3 && sc->wref >= 0.1
               && sc->wref <= 10;
  return CONT_OK;
}
