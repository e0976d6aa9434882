/* tests/t_nsys_sdof.c -- n-DOF system descriptions
 * of the SDOF qzs (exact and Taylor), friction2 and duffing models
 * reproduce the built-in models' FRFs to 1e-9 (and friction1, for the
 * HSLDS spring-slider element).
 *
 * The systems are written in ABSOLUTE coordinates x with the base motion
 * z = Zhat sin(Omega t) entering through the relative coordinate r = x - z
 * of the elements and the base coupling k_b z + c_b z' of the linear
 * spring/damper to the base; A1 = |X1| / Zhat (normalise_base) is then
 * the absolute transmissibility of the built-in models (whose unknown is
 * u = x - z: x = u + Zhat sin, so the sin1 coefficient differs by Zhat).
 * Checks: peaks and folds located by both traces (same H, nt, harmonic
 * set, range) agree; at every 7th point of the built-in trace both models
 * are re-solved by Newton from the same start and A1 agrees; a parameter
 * changed with iso_model_set is equivalent and matters.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tap.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"
#include "fixtures.h"

#define TOL 1e-9

/* qzs in absolute coordinates.  Parameters delta, gamma, Zhat.
 * variant 0: exact law, lin = 1 (vertical spring inside the element), C
 *   and c_b for the damper;
 * variant n > 0: Taylor order n, lin = 0 with K = 1, k_b = 1, and the
 *   damper as a polynomial damper element on r. */
static nsys *
make_qzs (int variant, double xi)
{
  nsys *S = nsys_alloc (1, variant ? 2 : 1, 0, 3);
  nsys_element *e;
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x");
  strcpy (S->param_names[0], "delta");
  strcpy (S->param_names[1], "gamma");
  strcpy (S->param_names[2], "Zhat");
  S->param_def[0] = 2.0;
  S->param_def[1] = 1.0;
  S->param_def[2] = 0.03;
  S->M[0] = 1.0;
  e = &S->elem[0];
  strcpy (e->name, "hslds");
  e->kind = NSYS_HSLDS;
  e->w[0] = 1.0;
  e->wb = -1.0;
  e->k = nsys_value_literal (1.0);
  e->a = nsys_value_literal (1.0);
  e->delta = fx_nsys_param (0);
  e->gamma = fx_nsys_param (1);
  e->taylor = variant;
  if (variant == 0)
    {
      e->lin = 1;
      S->K[0] = 0.0;
      S->C[0] = 2.0 * xi;
      S->cb[0] = 2.0 * xi;
    }
  else
    {
      nsys_element *d = &S->elem[1];
      e->lin = 0;
      S->K[0] = 1.0;
      S->kb[0] = 1.0;
      S->C[0] = 0.0;
      strcpy (d->name, "damper");
      d->kind = NSYS_POLY_DAMPER;
      d->w[0] = 1.0;
      d->wb = -1.0;
      if (nsys_element_poly (d, 1) != CONT_OK)
        {
          nsys_free (S);
          return NULL;
        }
      d->powers[0] = 1;
      d->coef[0] = nsys_value_literal (2.0 * xi);
    }
  S->has_base = 1;
  S->base_amp = fx_nsys_param (2);
  S->base_form = NSYS_SIN;
  S->normalise_base = 1;
  S->w_out[0] = 1.0;
  strcpy (S->out_name, "x");
  S->harmonics = HB_ODD;
  return S;
}

/* friction2 (defaults: delta 1.875, gamma 0.9, kappa 0.1, xi 0.02, Zhat
 * 0.045, Fs_hat 0.00625) in absolute coordinates: HSLDS (lin = 0) and
 * Jenkins element (k = kappa, fs = Fs_hat) on r = x - z, linear spring
 * 1 - kappa and damper 2 xi to the base.  Parameters delta, gamma, Zhat,
 * Fs_hat. */
static nsys *
make_friction2 (void)
{
  nsys *S = nsys_alloc (1, 2, 0, 4);
  nsys_element *e, *j;
  const double kappa = 0.1, xi = 0.02;
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x");
  strcpy (S->param_names[0], "delta");
  strcpy (S->param_names[1], "gamma");
  strcpy (S->param_names[2], "Zhat");
  strcpy (S->param_names[3], "Fs_hat");
  S->param_def[0] = 1.875;
  S->param_def[1] = 0.9;
  S->param_def[2] = 0.045;
  S->param_def[3] = 0.00625;
  S->K[0] = 1.0 - kappa;
  S->kb[0] = 1.0 - kappa;
  S->C[0] = 2.0 * xi;
  S->cb[0] = 2.0 * xi;
  e = &S->elem[0];
  e->kind = NSYS_HSLDS;
  e->w[0] = 1.0;
  e->wb = -1.0;
  e->lin = 0;
  e->delta = fx_nsys_param (0);
  e->gamma = fx_nsys_param (1);
  j = &S->elem[1];
  strcpy (j->name, "jenkins");
  j->kind = NSYS_JENKINS;
  j->w[0] = 1.0;
  j->wb = -1.0;
  j->k = nsys_value_literal (kappa);
  j->fs = fx_nsys_param (3);
  S->has_base = 1;
  S->base_amp = fx_nsys_param (2);
  S->base_form = NSYS_SIN;
  S->normalise_base = 1;
  S->w_out[0] = 1.0;
  S->harmonics = HB_ODD;
  return S;
}

/* friction1 (defaults delta 2, gamma 1, xi 0.015, Zhat 0.035, Fs_hat
 * 0.0125) in file units x = a (x^): M = k, C = c_b = 2 xi k, HSLDS
 * spring-slider (k, a, fs = Fs_hat k a) on r = x - z, Z = Zhat a; divided
 * by k a this is the dimensionless friction1 equation.  Parameter gamma. */
static nsys *
make_friction1 (double k, double a)
{
  nsys *S = nsys_alloc (1, 1, 0, 1);
  nsys_element *e;
  const double xi = 0.015, Zhat = 0.035, Fs_hat = 0.0125;
  if (S == NULL)
    return NULL;
  strcpy (S->param_names[0], "gamma");
  S->param_def[0] = 1.0;
  S->M[0] = k;
  S->C[0] = S->cb[0] = 2.0 * xi * k;
  e = &S->elem[0];
  e->kind = NSYS_HSLDS_SLIDER;
  e->w[0] = 1.0;
  e->wb = -1.0;
  e->k = nsys_value_literal (k);
  e->a = nsys_value_literal (a);
  e->delta = nsys_value_literal (2.0);
  e->gamma = fx_nsys_param (0);
  e->fs = nsys_value_literal (Fs_hat * k * a);
  S->has_base = 1;
  S->base_amp = nsys_value_literal (Zhat * a);
  S->base_form = NSYS_SIN;
  S->normalise_base = 1;
  S->w_out[0] = 1.0;
  S->harmonics = HB_ODD;
  return S;
}

/* duffing (zeta 0.01, beta 1, F 0.1): M = 1, C = 2 zeta, K = 1, cubic
 * spring to ground, force F cos.  Parameters beta, F. */
static nsys *
make_duffing (void)
{
  nsys *S = nsys_alloc (1, 1, 1, 2);
  nsys_element *e;
  if (S == NULL)
    return NULL;
  strcpy (S->param_names[0], "beta");
  strcpy (S->param_names[1], "F");
  S->param_def[0] = 1.0;
  S->param_def[1] = 0.1;
  S->C[0] = 0.02;
  S->K[0] = 1.0;
  e = &S->elem[0];
  e->kind = NSYS_POLY_SPRING;
  e->w[0] = 1.0;
  if (nsys_element_poly (e, 1) != CONT_OK)
    {
      nsys_free (S);
      return NULL;
    }
  e->powers[0] = 3;
  e->coef[0] = fx_nsys_param (0);
  S->force[0].dof = 0;
  S->force[0].amp = fx_nsys_param (1);
  S->force[0].form = NSYS_COS;
  S->w_out[0] = 1.0;
  S->harmonics = HB_ODD;
  return S;
}

/* Builds type T with the settings "a=1,b=2" of list1 and list2 (either
 * may be NULL) and one more (name, v) if name != NULL. */
static iso_model *
build (const iso_model_type *T, const char *list1, const char *list2,
       const char *name, double v)
{
  iso_model *m = iso_model_alloc (T);
  const char *lists[2];
  int k, st = CONT_OK;
  lists[0] = list1;
  lists[1] = list2;
  if (m == NULL)
    return NULL;
  for (k = 0; k < 2; k++)
    {
      char buf[256], *tok, *save = NULL;
      if (lists[k] == NULL)
        continue;
      snprintf (buf, sizeof buf, "%s", lists[k]);
      for (tok = strtok_r (buf, ",", &save); tok && st == CONT_OK;
           tok = strtok_r (NULL, ",", &save))
        st = iso_model_set_str (m, tok);
    }
  if (st == CONT_OK && name != NULL)
    st = iso_model_set (m, name, v);
  if (st != CONT_OK || iso_model_build (m) != CONT_OK)
    {
      tap_diag ("build %s: %s", T->name, iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  return m;
}

static int
close_rel (double a, double b, double tol)
{
  return isfinite (a) && isfinite (b)
         && fabs (a - b) <= tol * (1.0 + fabs (b));
}

/* Compares the traces of the built-in model mb and the system model mn.
 * zb: p index of Zhat in mb (0: force-excited, no coordinate shift);
 * the system's coordinates are xscale (x^ + z^) (file units). */
static void
compare (const char *label, iso_model *mb, iso_model *mn, size_t nh,
         size_t nt, double w0, double w1, size_t zb, double *peak_omega,
         double xscale)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf *fb, *fn;
  iso_frf_result *rb = NULL, *rn = NULL;
  int st, stb, stn;
  size_t i, k, n, nchk = 0, nbad = 0;
  double worst = 0.0, *X = NULL, *Xn = NULL, *pb = NULL, *pn = NULL;
  fp.nh = nh;
  fp.nt = nt;
  fp.flags = HB_ODD;
  fp.omega_start = w0;
  fp.omega_end = w1;
  fp.store_coeffs = 1;
  fb = iso_frf_alloc (mb, &fp, &st);
  fn = iso_frf_alloc (mn, &fp, &st);
  if (!tap_ok (fb != NULL && fn != NULL, "%s: both traces allocate", label))
    goto done;
  /* the same Newton start: u = 0 of the built-in is x = z (scaled) */
  n = iso_frf_n (fn);
  X = calloc (n, sizeof *X);
  if (X == NULL)
    goto done;
  if (zb > 0)
    X[hb_plan_index (iso_frf_plan (fn), 1, HB_SIN, 0)]
        = xscale * iso_model_p (mb)[zb];
  stb = iso_frf_trace (fb, NULL, NULL, NULL, NULL, &rb);
  stn = iso_frf_trace (fn, NULL, X, NULL, NULL, &rn);
  free (X);
  X = NULL;
  if (!tap_ok (rb != NULL && rn != NULL && stb == CONT_OK && stn == CONT_OK,
               "%s: both traces cover [%g, %g] (%zu and %zu points)", label,
               w0, w1, rb ? rb->npoints : 0, rn ? rn->npoints : 0))
    goto done;
  tap_ok (rb->has_peak && rn->has_peak && rb->peak_exact && rn->peak_exact
              && close_rel (rn->peak.omega, rb->peak.omega, TOL)
              && close_rel (rn->peak.A1, rb->peak.A1, TOL),
          "%s: peak Omega %.10f A1 %.10f (built-in %.10f %.10f): diff "
          "%.2e %.2e", label, rn->peak.omega, rn->peak.A1, rb->peak.omega,
          rb->peak.A1, rn->peak.omega - rb->peak.omega,
          rn->peak.A1 - rb->peak.A1);
  if (peak_omega != NULL)
    *peak_omega = rn->peak.omega;
  {
    int ok = rn->nfolds == rb->nfolds;
    double dmax = 0.0;
    for (i = 0; ok && i < rn->nfolds; i++)
      {
        double d = fabs (rn->folds[i].omega - rb->folds[i].omega);
        double dA = fabs (rn->folds[i].A1 - rb->folds[i].A1);
        if (d > dmax)
          dmax = d;
        if (dA > dmax)
          dmax = dA;
        ok = close_rel (rn->folds[i].omega, rb->folds[i].omega, TOL)
             && close_rel (rn->folds[i].A1, rb->folds[i].A1, TOL);
      }
    tap_ok (ok, "%s: %zu folds (built-in %zu) at the same Omega and A1 "
            "(max diff %.2e)", label, rn->nfolds, rb->nfolds, dmax);
  }
  tap_ok (rn->nunstable == rb->nunstable,
          "%s: %zu unstable ranges (built-in %zu)", label, rn->nunstable,
          rb->nunstable);
  /* point by point: re-solve both from the built-in point */
  n = rb->ncoef;
  X = malloc (n * sizeof *X);
  Xn = malloc (n * sizeof *Xn);
  pb = malloc (iso_model_np (mb) * sizeof *pb);
  pn = malloc (iso_model_np (mn) * sizeof *pn);
  if (X == NULL || Xn == NULL || pb == NULL || pn == NULL)
    goto done;
  memcpy (pb, iso_model_p (mb), iso_model_np (mb) * sizeof *pb);
  memcpy (pn, iso_model_p (mn), iso_model_np (mn) * sizeof *pn);
  for (i = 0; i < rb->npoints; i += 7)
    {
      iso_output ob, on;
      size_t is = hb_plan_index (iso_frf_plan (fb), 1, HB_SIN, 0);
      memcpy (X, rb->X + i * n, n * sizeof *X);
      memcpy (Xn, X, n * sizeof *X);
      if (zb > 0)
        Xn[is] += pb[zb];
      for (k = 0; k < n; k++)
        Xn[k] *= xscale;
      pb[0] = pn[0] = rb->omega[i];
      if (iso_frf_solve (fb, pb, X) != CONT_OK
          || iso_frf_solve (fn, pn, Xn) != CONT_OK
          || iso_frf_point (fb, X, pb, &ob, NULL) != CONT_OK
          || iso_frf_point (fn, Xn, pn, &on, NULL) != CONT_OK)
        {
          nbad++;
          continue;
        }
      nchk++;
      if (!close_rel (on.A1, ob.A1, TOL)
          || !close_rel (on.phase_deg, ob.phase_deg, 1e-7))
        nbad++;
      if (fabs (on.A1 - ob.A1) / (1.0 + ob.A1) > worst)
        worst = fabs (on.A1 - ob.A1) / (1.0 + ob.A1);
    }
  tap_ok (nchk > 5 && nbad == 0,
          "%s: A1 and phase agree at %zu re-solved points (%zu bad; max "
          "rel diff %.2e)", label, nchk, nbad, worst);
done:
  free (X);
  free (Xn);
  free (pb);
  free (pn);
  iso_frf_result_free (rb);
  iso_frf_result_free (rn);
  iso_frf_free (fb);
  iso_frf_free (fn);
}

/* common: settings of both models; bonly: of the built-in only; then
 * the trace is repeated with setname = setval on both. */
static void
run_case (const char *label, const char *builtin, nsys *S,
          const char *common, const char *bonly, const char *setname,
          double setval, size_t nh, size_t nt, double w0, double w1,
          size_t zb, double xscale)
{
  char err[256], lab2[128];
  iso_model_type *T;
  const iso_model_type *TB = iso_model_lookup (builtin);
  iso_model *mb, *mn;
  double pk0 = NAN, pk1 = NAN;
  clock_t c0 = clock ();
  if (!tap_ok (S != NULL && nsys_validate (S, err, sizeof err) == CONT_OK,
               "%s: the system validates", label))
    return;
  T = nsys_model_type (S, err, sizeof err);
  nsys_free (S);
  if (!tap_ok (T != NULL, "%s: model type (%s)", label, T ? "ok" : err))
    return;
  mb = build (TB, common, bonly, NULL, 0);
  mn = build (T, common, NULL, NULL, 0);
  if (tap_ok (mb != NULL && mn != NULL, "%s: both models build", label))
    compare (label, mb, mn, nh, nt, w0, w1, zb, &pk0, xscale);
  iso_model_free (mb);
  iso_model_free (mn);
  /* a parameter changed by --set: equivalent, and it matters */
  snprintf (lab2, sizeof lab2, "%s, %s=%g", label, setname, setval);
  mb = build (TB, common, bonly, setname, setval);
  mn = build (T, common, NULL, setname, setval);
  if (tap_ok (mb != NULL && mn != NULL, "%s: both models build", lab2))
    compare (lab2, mb, mn, nh, nt, w0, w1, zb, &pk1, xscale);
  tap_ok (isfinite (pk0) && isfinite (pk1) && fabs (pk1 - pk0) > 1e-3,
          "%s: the setting moves the peak (%.6f -> %.6f)", label, pk0, pk1);
  iso_model_free (mb);
  iso_model_free (mn);
  nsys_model_type_free (T);
  tap_diag ("%s: %.2f s CPU", label, (double) (clock () - c0) / CLOCKS_PER_SEC);
}

int
main (void)
{

  /* qzs exact: delta 2, gamma 0.8 (HSLDS, hardening peak with folds),
   * xi 0.015, Zhat 0.03 */
  run_case ("qzs exact", "qzs", make_qzs (0, 0.015), "gamma=0.8", NULL,
            "gamma", 0.7, 5, 64, 0.05, 3.0, 4, 1.0);
  /* qzs Taylor order 3 (taylor is an option of the built-in model) */
  run_case ("qzs taylor 3", "qzs", make_qzs (3, 0.015), "gamma=0.8",
            "taylor=3", "delta", 2.1, 5, 64, 0.05, 3.0, 4, 1.0);
  /* friction2 defaults (thesis Table 3-6 groups) */
  run_case ("friction2", "friction2", make_friction2 (), NULL, NULL,
            "Fs_hat", 0.004, 3, 256, 0.1, 1.5, 5, 1.0);
  /* friction1 (delta 2, xi 0.015, Zhat 0.035, Fs_hat 0.0125; gamma 0.8:
   * at the QZS gamma = 1 the peak sits on a stick-slip corner and is only
   * a grid value, so traces with other steps differ) in file units with
   * k = 2, a = 0.5 (checks the slider's k a scaling) */
  run_case ("friction1 (k 2, a 0.5)", "friction1", make_friction1 (2.0, 0.5),
            "gamma=0.8", NULL, "gamma", 0.6, 3, 256, 0.05, 2.0, 4, 0.5);
  /* base-excited friction system from the linearised start guess: X = 0
   * (x = 0, the slider slipping at r = -z) fails to start friction1 at
   * gamma 0.6; nsys_linear_guess starts it */
  {
    char err[256];
    nsys *S = make_friction1 (2.0, 0.5);
    iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
    iso_model *m = build (T, "gamma=0.6", NULL, NULL, 0);
    iso_frf_params fp = iso_frf_params_default ();
    iso_frf *f;
    iso_frf_result *r = NULL;
    double *X = NULL, p[2];
    int st = -1;
    fp.nh = 3;
    fp.nt = 256;
    fp.omega_start = 0.05;
    fp.omega_end = 2.0;
    f = m ? iso_frf_alloc (m, &fp, NULL) : NULL;
    if (f != NULL && (X = calloc (iso_frf_n (f), sizeof *X)) != NULL)
      {
        memcpy (p, iso_model_p (m), sizeof p);
        p[0] = fp.omega_start;
        st = nsys_linear_guess (S, iso_frf_plan (f), p, X);
        if (st == CONT_OK)
          st = iso_frf_trace (f, NULL, X, NULL, NULL, &r);
      }
    tap_ok (st == CONT_OK && r != NULL && r->npoints > 20,
            "friction1 (gamma 0.6) system traced from nsys_linear_guess "
            "(%zu points)", r ? r->npoints : 0);
    free (X);
    iso_frf_result_free (r);
    iso_frf_free (f);
    iso_model_free (m);
    nsys_model_type_free (T);
    nsys_free (S);
  }
  /* duffing defaults zeta 0.01, beta 1, F 0.1 (folds) */
  run_case ("duffing", "duffing", make_duffing (), NULL, NULL, "beta", 0.5,
            5, 0, 0.5, 3.0, 0, 1.0);
  return tap_done ();
}
