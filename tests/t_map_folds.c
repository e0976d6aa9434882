/* tests/t_map_folds.c -- fold (jump-region) maps.
 *
 * Part of isocont.  Licence: GPL (as GSL).
 *
 * References:
 *  - Duffing x'' + 2 zeta x' + x + beta x^3 = F cos(Omega t), H = 1: with
 *    u = A^2 and e = 1 - Omega^2 + (3/4) beta u the amplitude equation is
 *    G = u (e^2 + (2 zeta Omega)^2) - F^2 = 0; a fold has dG/du = 0, and
 *    the cusp (d2G/du2 = 0 too) is at e = -2 sqrt(3) zeta Omega, i.e.
 *    Omega_c = sqrt(3) zeta + sqrt(3 zeta^2 + 1), u_c = 16 sqrt(3) zeta
 *    Omega_c / (9 beta), F_c^2 = u_c ((e_c + 3/4 beta u_c)^2 + 4 zeta^2
 *    Omega_c^2);
 *  - QZS cubic (taylor = 3): the resonance fold escapes to Omega -> infinity
 *    at Zhat* = 2 xi / sqrt(3 gamma delta / 8) (doc/methods.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso_map.h"
#include "tap.h"

static iso_model *
make (const char *type, const char *const *set, size_t n)
{
  iso_model *m = iso_model_alloc (iso_model_lookup (type));
  size_t i;
  for (i = 0; m && i < n; i++)
    iso_model_set_str (m, set[i]);
  if (m && iso_model_build (m) != CONT_OK)
    {
      tap_diag ("build %s: %s", type, iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  return m;
}

static void
test_duffing (void)
{
  static const char *const set[] = { "zeta=0.05", "beta=1", "F=0.1" };
  const double zeta = 0.05, beta = 1.0;
  iso_model *m = make ("duffing", set, 3);
  iso_map_folds_params par = iso_map_folds_params_default ();
  iso_map_folds_result *r = NULL;
  double worstG = 0.0, worstD = 0.0, Wc, uc, ec, Fc;
  size_t i, np = 0;
  int st, lo_end = 0, hi_end = 0;
  par.map.omega_start = 0.5;
  par.map.omega_end = 3.0;
  st = iso_map_folds (m, "F", 0.001, 0.2, NAN, &par, &r);
  tap_ok (st == CONT_OK && r != NULL, "duffing: fold map computed (%s)",
          r ? r->message : "no result");
  if (r == NULL)
    {
      iso_model_free (m);
      return;
    }
  tap_ok (r->nfolds_start == 2, "duffing: two folds at F = 0.1 (got %zu)",
          r->nfolds_start);
  tap_ok (r->ncurves == 1, "duffing: both folds on one curve (got %zu)",
          r->ncurves);
  for (i = 0; r->ncurves > 0 && i < r->curves[0].npoints; i++)
    {
      const iso_map_fold_point *p = &r->curves[0].points[i];
      double W = p->Omega, u = p->A1 * p->A1, F = p->param;
      double e = 1.0 - W * W + 0.75 * beta * u, d2 = pow (2.0 * zeta * W, 2);
      double G = u * (e * e + d2) - F * F;
      double dG = e * e + d2 + 2.0 * u * e * 0.75 * beta;
      double sc = e * e + d2 + fabs (2.0 * u * e * 0.75 * beta);
      worstG = fmax (worstG, fabs (G) / (F * F));
      worstD = fmax (worstD, fabs (dG) / sc);
      np++;
      if (fabs (F - 0.2) < 1e-12 && i == 0)
        lo_end = 1;
      if (fabs (F - 0.2) < 1e-12 && i + 1 == r->curves[0].npoints)
        hi_end = 1;
    }
  tap_ok (np > 20, "duffing: fold curve traced (%zu points)", np);
  tap_ok (lo_end && hi_end, "duffing: both branches of the curve reach F = 0.2");
  tap_close (worstG, 0.0, 1e-8,
             "duffing: closed-form amplitude equation G = 0 on the curve (1e-8)");
  tap_close (worstD, 0.0, 1e-8,
             "duffing: closed-form fold condition dG/du = 0 on the curve (1e-8)");
  Wc = sqrt (3.0) * zeta + sqrt (3.0 * zeta * zeta + 1.0);
  uc = 16.0 * sqrt (3.0) * zeta * Wc / (9.0 * beta);
  ec = 1.0 - Wc * Wc;
  Fc = sqrt (uc * (pow (ec + 0.75 * beta * uc, 2) + 4.0 * zeta * zeta * Wc * Wc));
  tap_ok (r->ncusps == 1, "duffing: one cusp (got %zu)", r->ncusps);
  if (r->ncusps >= 1)
    {
      tap_close (r->cusps[0].param, Fc, 1e-7 * Fc,
                 "duffing: cusp F = %.10f vs closed form %.10f", r->cusps[0].param,
                 Fc);
      tap_close (r->cusps[0].Omega, Wc, 1e-6 * Wc,
                 "duffing: cusp Omega = %.10f vs closed form %.10f",
                 r->cusps[0].Omega, Wc);
      tap_close (r->cusps[0].A1, sqrt (uc), 1e-5 * sqrt (uc),
                 "duffing: cusp amplitude %.8f vs closed form %.8f",
                 r->cusps[0].A1, sqrt (uc));
    }
  iso_map_folds_free (r);
  iso_model_free (m);
}

static void
test_qzs (void)
{
  static const char *const cub[] = { "taylor=3", "Zhat=0.034", "xi=0.015" };
  static const char *const ex[] = { "taylor=0", "Zhat=0.034", "xi=0.015" };
  const double zs = iso_map_cubic_threshold (2.0, 1.0, 0.015);
  iso_model *m = make ("qzs", cub, 3);
  iso_map_folds_params par = iso_map_folds_params_default ();
  iso_map_folds_result *r = NULL;
  const iso_map_fold_point *last = NULL;
  size_t i, c;
  int st;
  par.map.omega_start = 0.01;
  st = iso_map_folds (m, "Zhat", 0.01, 0.05, NAN, &par, &r);
  tap_ok (st == CONT_OK && r && r->ncurves >= 1,
          "qzs cubic: fold map in Zhat computed (%s)", r ? r->message : "");
  /* the branch of the curve that escapes to large Omega */
  for (c = 0; r && c < r->ncurves; c++)
    for (i = 0; i < r->curves[c].npoints; i++)
      if (!last || r->curves[c].points[i].Omega > last->Omega)
        last = &r->curves[c].points[i];
  tap_ok (last && last->Omega >= 10.0,
          "qzs cubic: the resonance fold escapes to Omega = %.3g",
          last ? last->Omega : NAN);
  tap_close (last ? last->param / zs : NAN, 1.0, 1e-5,
             "qzs cubic: its asymptote Zhat = %.10f vs Zhat* = %.10f (rel. 1e-5)",
             last ? last->param : NAN, zs);
  tap_ok (r && r->ncusps == 1 && r->cusps[0].param < zs,
          "qzs cubic: one cusp, below Zhat* (the jump starts there)");
  iso_map_folds_free (r);
  iso_model_free (m);

  /* exact law: the resonance fold takes off (steepest dOmega/dZhat on the
   * upper fold curve) at the cubic threshold */
  m = make ("qzs", ex, 3);
  r = NULL;
  st = iso_map_folds (m, "Zhat", 0.01, 0.06, NAN, &par, &r);
  tap_ok (st == CONT_OK && r && r->ncurves == 1 && r->ncusps == 1,
          "qzs exact: one fold curve with one cusp (%s)", r ? r->message : "");
  if (r && r->ncurves == 1)
    {
      const iso_map_fold_curve *cv = &r->curves[0];
      double best = 0.0, zbest = NAN;
      for (i = 0; i + 1 < cv->npoints; i++)
        {
          const iso_map_fold_point *a = &cv->points[i], *b = &cv->points[i + 1];
          double dz = b->param - a->param, sl;
          if (fabs (dz) < 1e-12 || a->A1 < 1.5 || b->A1 < 1.5)
            continue; /* the upper (resonance) fold only */
          sl = (b->Omega - a->Omega) / dz;
          if (fabs (sl) > best)
            {
              best = fabs (sl);
              zbest = 0.5 * (a->param + b->param);
            }
        }
      tap_close (zbest / zs, 1.0, 0.03,
                 "qzs exact: resonance onset (steepest fold curve) at Zhat = "
                 "%.5f vs Zhat* = %.5f (3 %%)",
                 zbest, zs);
    }
  iso_map_folds_free (r);
  iso_model_free (m);
}

/* The progress hook: called with (0, 0) during the start FRF, then once per
 * fold-curve point with the budget; a nonzero return stops the map with
 * CONT_ESTOPPED and keeps the points traced. */
typedef struct
{
  size_t calls, frf_calls, last_done, last_total, stop_at;
} prog_rec;

static int
prog_stop (size_t done, size_t total, void *data)
{
  prog_rec *p = data;
  p->calls++;
  if (done == 0 && total == 0)
    p->frf_calls++;
  else
    {
      p->last_done = done;
      p->last_total = total;
    }
  return p->stop_at > 0 && done >= p->stop_at;
}

static int
prog_frf_stop (size_t done, size_t total, void *data)
{
  (void) done;
  (void) total;
  (void) data;
  return 1;
}

static void
test_progress (void)
{
  static const char *const set[] = { "zeta=0.05", "beta=1", "F=0.1" };
  iso_model *m = make ("duffing", set, 3);
  iso_map_folds_params par = iso_map_folds_params_default ();
  iso_map_folds_result *r = NULL;
  prog_rec pr;
  size_t c, npts = 0;
  int st;
  par.map.omega_start = 0.5;
  par.map.omega_end = 3.0;
  par.progress = prog_stop;
  par.progress_data = &pr;
  memset (&pr, 0, sizeof pr);
  st = iso_map_folds (m, "F", 0.001, 0.2, NAN, &par, &r);
  for (c = 0; r && c < r->ncurves; c++)
    npts += r->curves[c].npoints;
  tap_ok (st == CONT_OK && pr.frf_calls > 0 && pr.last_done + 1 == npts
          && pr.last_total == 2 * par.max_points * r->nfolds_start,
          "progress: called during the start FRF (%zu) and once per curve "
          "point (%zu + the start = %zu points, budget %zu)", pr.frf_calls,
          pr.last_done, npts, pr.last_total);
  iso_map_folds_free (r);
  memset (&pr, 0, sizeof pr);
  pr.stop_at = 10;
  st = iso_map_folds (m, "F", 0.001, 0.2, NAN, &par, &r);
  tap_ok (st == CONT_ESTOPPED && r && r->status == CONT_ESTOPPED
          && r->ncurves == 1 && r->curves[0].npoints == 11
          && r->curves[0].status == CONT_ESTOPPED
          && strstr (r->message, "stopped") != NULL,
          "progress: a nonzero return stops the map with CONT_ESTOPPED and "
          "keeps the 10 points + the start (%s; %zu points)",
          r ? r->message : "no result",
          r && r->ncurves ? r->curves[0].npoints : 0);
  iso_map_folds_free (r);
  /* a callback that stops at once: the start FRF ends, no curve */
  par.progress = prog_frf_stop;
  st = iso_map_folds (m, "F", 0.001, 0.2, NAN, &par, &r);
  tap_ok (st == CONT_ESTOPPED && r && r->ncurves == 0,
          "progress: stopping during the start FRF returns CONT_ESTOPPED "
          "with no curve (%s)", r ? r->message : "no result");
  iso_map_folds_free (r);
  iso_model_free (m);
}

static void
test_errors (void)
{
  static const char *const set[] = { "zeta=0.05" };
  iso_model *m = make ("duffing", set, 1);
  iso_map_folds_result *r = NULL;
  int st = iso_map_folds (m, "nosuch", 0.0, 1.0, NAN, NULL, &r);
  tap_ok (st == ISO_EUNKNOWN && r
              && strstr (iso_map_folds_message (r), "nosuch"),
          "unknown parameter: ISO_EUNKNOWN (%s)", iso_map_folds_message (r));
  iso_map_folds_free (r);
  st = iso_map_folds (m, "F", 1.0, 0.5, NAN, NULL, &r);
  tap_ok (st == CONT_EINVAL && r == NULL, "empty range: CONT_EINVAL");
  st = iso_map_folds (m, "F", 0.0, 0.5, 0.7, NULL, &r);
  tap_ok (st == CONT_EINVAL, "start outside the range: CONT_EINVAL");
  iso_map_folds_free (r);
  iso_model_free (m);
}

int
main (void)
{
  test_duffing ();
  test_qzs ();
  test_progress ();
  test_errors ();
  return tap_done ();
}
