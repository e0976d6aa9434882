/* tests/t_nsys_td.c -- hybrid stick/slip time integration of n-DOF
 * systems with hysteretic elements (isolators/nsys/nsys_td.c):
 *   - the friction2 system (absolute coordinates, Jenkins element on
 *     x - z) integrated from its HB solution equals the built-in
 *     friction2 integrator (fric_td_steady, relative coordinates) to 1e-8;
 *   - a two-mass system with a Jenkins element between the masses and an
 *     HSLDS spring-slider to the base: the steady state reached from the
 *     HB solution reproduces the HB first harmonics (H = 15, nt = 1024)
 *     to the HB truncation level, and from rest (y = 0) the same state.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"

/* friction2 defaults in absolute coordinates (as t_nsys_sdof). */
static nsys *
make_friction2 (void)
{
  nsys *S = nsys_alloc (1, 2, 0, 0);
  const double kappa = 0.1, xi = 0.02;
  if (S == NULL)
    return NULL;
  S->K[0] = S->kb[0] = 1.0 - kappa;
  S->C[0] = S->cb[0] = 2.0 * xi;
  S->elem[0].kind = NSYS_HSLDS;
  S->elem[0].w[0] = 1.0;
  S->elem[0].wb = -1.0;
  S->elem[0].lin = 0;
  S->elem[0].delta = nsys_value_literal (1.875);
  S->elem[0].gamma = nsys_value_literal (0.9);
  S->elem[1].kind = NSYS_JENKINS;
  S->elem[1].w[0] = 1.0;
  S->elem[1].wb = -1.0;
  S->elem[1].k = nsys_value_literal (kappa);
  S->elem[1].fs = nsys_value_literal (0.00625);
  S->has_base = 1;
  S->base_amp = nsys_value_literal (0.045);
  S->normalise_base = 1;
  S->w_out[0] = 1.0;
  S->harmonics = HB_ODD;
  return S;
}

/* x1 on the base through k = 1, c = 0.03 and an HSLDS spring-slider
 * (k 0.5, a 1, gamma 0.6, delta 1.5, fs 0.02); x2 (mass 0.5) on x1
 * through k = 0.6, c = 0.01 and a Jenkins element (k 0.3, fs 0.01). */
static nsys *
make_two (void)
{
  nsys *S = nsys_alloc (2, 2, 0, 0);
  nsys_element *e;
  if (S == NULL)
    return NULL;
  S->M[3] = 0.5;
  S->K[0] = 1.6;
  S->K[1] = S->K[2] = -0.6;
  S->K[3] = 0.6;
  S->C[0] = 0.04;
  S->C[1] = S->C[2] = -0.01;
  S->C[3] = 0.01;
  S->kb[0] = 1.0;
  S->cb[0] = 0.03;
  e = &S->elem[0];
  strcpy (e->name, "slider");
  e->kind = NSYS_HSLDS_SLIDER;
  e->w[0] = 1.0;
  e->wb = -1.0;
  e->k = nsys_value_literal (0.5);
  e->a = nsys_value_literal (1.0);
  e->gamma = nsys_value_literal (0.6);
  e->delta = nsys_value_literal (1.5);
  e->fs = nsys_value_literal (0.02);
  e = &S->elem[1];
  strcpy (e->name, "jenkins");
  e->kind = NSYS_JENKINS;
  e->w[0] = -1.0;
  e->w[1] = 1.0;
  e->k = nsys_value_literal (0.3);
  e->fs = nsys_value_literal (0.01);
  S->has_base = 1;
  S->base_amp = nsys_value_literal (0.1);
  S->normalise_base = 1;
  S->w_out[1] = 1.0;
  S->harmonics = HB_ODD;
  return S;
}

static iso_model *
build (const iso_model_type *T)
{
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  if (m != NULL && iso_model_build (m) != CONT_OK)
    {
      tap_diag ("%s", iso_model_errmsg (m));
      iso_model_free (m);
      m = NULL;
    }
  return m;
}

static void
check_friction2 (void)
{
  char err[256];
  nsys *S = make_friction2 ();
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *mn = build (T), *mb = build (iso_model_lookup ("friction2"));
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf *fn = NULL, *fb = NULL;
  static const double ws[] = { 0.25, 0.38, 0.405, 0.5, 0.9 };
  size_t k, i, n, nok = 0;
  double worst = 0.0, *Xb = NULL, *Xn = NULL, *Tb = NULL, *Tn = NULL;
  nsys_free (S);
  fp.nh = 5;
  fp.nt = 512;
  if (!tap_ok (mn && mb && T->nstate == 3 && T->integrate != NULL,
               "friction2 system: type with a hybrid integrator (nstate %zu)",
               T ? T->nstate : 0))
    goto done;
  fn = iso_frf_alloc (mn, &fp, NULL);
  fb = iso_frf_alloc (mb, &fp, NULL);
  if (fn == NULL || fb == NULL)
    goto done;
  n = iso_frf_n (fb);
  Xb = calloc (4 * n, sizeof *Xb);
  if (Xb == NULL)
    goto done;
  Xn = Xb + n;
  Tb = Xn + n;
  Tn = Tb + n;
  for (k = 0; k < sizeof ws / sizeof ws[0]; k++)
    {
      double pb[7], pn[1], yb[3] = { NAN, 0, 0 }, yn[3] = { NAN, 0, 0 };
      size_t is = hb_plan_index (iso_frf_plan (fb), 1, HB_SIN, 0);
      int s1, s2;
      memcpy (pb, iso_model_p (mb), sizeof pb);
      pb[0] = pn[0] = ws[k];
      if (k == 0)
        memset (Xb, 0, n * sizeof *Xb);
      if (iso_frf_solve (fb, pb, Xb) != CONT_OK)
        continue;
      memcpy (Xn, Xb, n * sizeof *Xn);
      Xn[is] += 0.045;
      if (iso_frf_solve (fn, pn, Xn) != CONT_OK)
        continue;
      memcpy (Tb, Xb, n * sizeof *Tb);
      memcpy (Tn, Xn, n * sizeof *Tn);
      s1 = iso_model_integrate (mb, pb, iso_frf_plan (fb), yb, Tb);
      s2 = iso_model_integrate (mn, pn, iso_frf_plan (fn), yn, Tn);
      if (s1 != CONT_OK || s2 != CONT_OK)
        {
          tap_diag ("Omega %g: %s / %s", ws[k], cont_strerror (s1),
                    cont_strerror (s2));
          continue;
        }
      Tb[is] += 0.045;
      for (i = 0; i < n; i++)
        if (fabs (Tn[i] - Tb[i]) > worst)
          worst = fabs (Tn[i] - Tb[i]);
      nok++;
    }
  tap_ok (nok == sizeof ws / sizeof ws[0] && worst < 1e-8,
          "friction2: n-DOF hybrid integrator = built-in fric_td_steady at "
          "%zu Omega (max coefficient diff %.2e)", nok, worst);
done:
  free (Xb);
  iso_frf_free (fn);
  iso_frf_free (fb);
  iso_model_free (mn);
  iso_model_free (mb);
  nsys_model_type_free (T);
}

static void
check_two (void)
{
  char err[256];
  nsys *S = make_two ();
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *m = build (T);
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf *f = NULL;
  static const double ws[] = { 0.4, 0.7, 0.9, 1.3, 1.8 };
  size_t k, n, nok = 0, nrest = 0;
  double worst = 0.0, worst_rest = 0.0, *X = NULL, *Xt = NULL;
  nsys_free (S);
  fp.nh = 15;
  fp.nt = 1024;
  if (!tap_ok (m != NULL && T->nstate == 6,
               "two-mass friction system builds (nstate %zu)",
               T ? T->nstate : 0))
    goto done;
  f = iso_frf_alloc (m, &fp, NULL);
  n = f ? iso_frf_n (f) : 0;
  X = calloc (2 * n + 1, sizeof *X);
  if (f == NULL || X == NULL)
    goto done;
  Xt = X + n;
  for (k = 0; k < sizeof ws / sizeof ws[0]; k++)
    {
      double p[1], y[6] = { NAN, 0, 0, 0, 0, 0 }, y0[6] = { 0 };
      iso_output oh, ot;
      int st;
      p[0] = ws[k];
      /* x = z start (rigid motion with the base) */
      if (k == 0)
        X[hb_plan_index (iso_frf_plan (f), 1, HB_SIN, 0)] = 0.1,
        X[hb_plan_index (iso_frf_plan (f), 1, HB_SIN, 1)] = 0.1;
      if (iso_frf_solve (f, p, X) != CONT_OK
          || iso_frf_point (f, X, p, &oh, NULL) != CONT_OK)
        continue;
      memcpy (Xt, X, n * sizeof *Xt);
      st = iso_model_integrate (m, p, iso_frf_plan (f), y, Xt);
      if (st != CONT_OK || iso_frf_point (f, Xt, p, &ot, NULL) != CONT_OK)
        {
          tap_diag ("Omega %g: %s", ws[k], cont_strerror (st));
          continue;
        }
      if (fabs (ot.A1 - oh.A1) / oh.A1 > worst)
        worst = fabs (ot.A1 - oh.A1) / oh.A1;
      tap_diag ("Omega %.2f: A1 HB %.8f time %.8f", ws[k], oh.A1, ot.A1);
      nok++;
      /* from rest: the same steady state (unique for these parameters) */
      if (k == 1 || k == 3)
        {
          iso_output o0;
          st = iso_model_integrate (m, p, iso_frf_plan (f), y0, Xt);
          if (st == CONT_OK && iso_frf_point (f, Xt, p, &o0, NULL) == CONT_OK)
            {
              nrest++;
              if (fabs (o0.A1 - ot.A1) / ot.A1 > worst_rest)
                worst_rest = fabs (o0.A1 - ot.A1) / ot.A1;
            }
        }
    }
  tap_ok (nok == sizeof ws / sizeof ws[0] && worst < 2e-4,
          "two-mass Jenkins + HSLDS slider: time integration = HB (H 15, nt "
          "1024) at %zu Omega (max rel A1 diff %.2e)", nok, worst);
  tap_ok (nrest == 2 && worst_rest < 1e-7,
          "two-mass: from rest the same steady state (max rel diff %.2e)",
          worst_rest);
done:
  free (X);
  iso_frf_free (f);
  iso_model_free (m);
  nsys_model_type_free (T);
}

int
main (void)
{
  check_friction2 ();
  check_two ();
  return tap_done ();
}
