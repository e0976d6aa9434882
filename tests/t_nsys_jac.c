/* tests/t_nsys_jac.c -- n-DOF systems: analytic Jacobians of
 * every element kind against central finite differences, the loss
 * operator against the closed-form harmonic term, validation messages
 * that name the element, the run-time type's error paths and the
 * "system" placeholder of the registry.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"
#include "fixtures.h"

/* Two DOFs (x1, x2), base motion Z = p "Z" in sin, parameter "g" (used
 * by the elements), linear springs to ground; one element of kind
 * 'kind' on r = x2 - x1 + 0.5 z (variant 0) or r = x1 - z (variant 1). */
static nsys *
make_one (int kind, int variant, int taylor, int sgn)
{
  nsys *S = nsys_alloc (2, 1, 1, 2);
  nsys_element *e;
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x1");
  strcpy (S->dof_names[1], "x2");
  strcpy (S->param_names[0], "Z");
  strcpy (S->param_names[1], "g");
  S->param_def[0] = 0.2;
  S->param_def[1] = 0.7;
  S->M[1] = S->M[2] = 0.1;
  S->K[0] = 1.0;
  S->K[3] = 1.3;
  S->C[0] = S->C[3] = 0.02;
  S->has_base = 1;
  S->base_amp = fx_nsys_param (0);
  S->kb[0] = 0.3;
  S->cb[0] = 0.01;
  S->force[0].dof = 1;
  S->force[0].amp = nsys_value_literal (0.05);
  S->w_out[1] = 1.0;
  e = &S->elem[0];
  snprintf (e->name, sizeof e->name, "kind%d", kind);
  e->kind = kind;
  if (variant == 0)
    {
      e->w[0] = -1.0;
      e->w[1] = 1.0;
      e->wb = 0.5;
    }
  else
    {
      e->w[0] = 1.0;
      e->wb = -1.0;
    }
  switch (kind)
    {
    case NSYS_POLY_SPRING:
    case NSYS_POLY_DAMPER:
      if (nsys_element_poly (e, 4) != CONT_OK)
        {
          nsys_free (S);
          return NULL;
        }
      e->powers[0] = kind == NSYS_POLY_SPRING ? 0 : 1;
      e->powers[1] = 2;
      e->powers[2] = 3;
      e->powers[3] = 5;
      e->coef[0] = nsys_value_literal (0.01);
      e->coef[1] = fx_nsys_param (1);
      e->coef[2] = nsys_value_literal (0.4);
      e->coef[3] = nsys_value_literal (-0.05);
      e->signed_powers = sgn;
      break;
    case NSYS_HSLDS:
      e->k = nsys_value_literal (1.2);
      e->a = nsys_value_literal (0.8);
      e->gamma = fx_nsys_param (1);
      e->delta = nsys_value_literal (1.9);
      e->lin = variant == 0;
      e->taylor = taylor;
      break;
    case NSYS_GEOM_DAMPER:
      e->a = nsys_value_literal (0.6);
      e->c = fx_nsys_param (1);
      break;
    case NSYS_JENKINS:
      e->k = fx_nsys_param (1);
      e->fs = nsys_value_literal (0.05);
      break;
    case NSYS_HSLDS_SLIDER:
      e->k = nsys_value_literal (1.5);
      e->a = nsys_value_literal (0.5);
      e->gamma = fx_nsys_param (1);
      e->delta = nsys_value_literal (2.0);
      e->fs = nsys_value_literal (0.1);
      break;
    case NSYS_CONTACT:
      e->k = nsys_value_literal (1.5);
      e->c = fx_nsys_param (1);
      e->gap = nsys_value_literal (0.05);
      e->sides = variant == 0 ? NSYS_SIDES_BOTH : NSYS_SIDES_POS;
      break;
    default:
      break;
    }
  return S;
}

/* max |J_an - J_fd| / (1 + |J_fd|) at a fixed X with all harmonics. */
static double
jac_err (const nsys *S, size_t nh, size_t nt, double Omega, int *status)
{
  hb_system sys;
  hb_model *hm;
  cont_model cm;
  double *X, p[3], err = NAN;
  size_t n, i;
  *status = nsys_hb_system (S, &sys);
  if (*status != CONT_OK)
    return NAN;
  hm = hb_model_alloc (&sys, nh, nt, HB_ALL, status);
  if (hm == NULL)
    return NAN;
  n = hb_plan_size (hb_model_plan (hm));
  X = malloc (n * sizeof *X);
  if (X == NULL)
    {
      hb_model_free (hm);
      *status = CONT_ENOMEM;
      return NAN;
    }
  /* deterministic "random" coefficients decaying with the harmonic */
  for (i = 0; i < n; i++)
    X[i] = 0.3 * sin (1.7 * (double) i + 0.4) / (1.0 + (double) (i / 4));
  p[0] = Omega;
  p[1] = S->param_def[0];
  p[2] = S->param_def[1];
  hb_model_cont (hm, &cm);
  *status = cont_check_jacobian (&cm, X, p, 0, &err);
  free (X);
  hb_model_free (hm);
  return err;
}

static void
check_jacobians (void)
{
  static const struct
  {
    int kind, variant, taylor, sgn;
    size_t nt;
    double tol;
    const char *what;
  } cs[] = {
    { NSYS_POLY_SPRING, 0, 0, 0, 32, 1e-7, "polynomial spring (powers 0,2,3,5)" },
    { NSYS_POLY_SPRING, 1, 0, 0, 32, 1e-7, "polynomial spring to the base" },
    { NSYS_POLY_DAMPER, 0, 0, 0, 32, 1e-7, "polynomial damper (powers 1,2,3,5)" },
    { NSYS_POLY_DAMPER, 0, 0, 1, 32, 1e-6, "signed polynomial damper |v|^(p-1) v" },
    { NSYS_HSLDS, 0, 0, 0, 64, 1e-7, "HSLDS exact with the vertical spring" },
    { NSYS_HSLDS, 1, 0, 0, 64, 1e-7, "HSLDS exact, horizontal springs only" },
    { NSYS_HSLDS, 1, 5, 0, 64, 1e-7, "HSLDS Taylor order 5" },
    { NSYS_GEOM_DAMPER, 0, 0, 0, 64, 1e-7, "geometric damper" },
    { NSYS_JENKINS, 0, 0, 0, 256, 1e-5, "Jenkins element (per-element AFT)" },
    { NSYS_JENKINS, 1, 0, 0, 256, 1e-5, "Jenkins element to the base (one-DOF path)" },
    { NSYS_HSLDS_SLIDER, 0, 0, 0, 256, 1e-5, "HSLDS spring + slider (per-element AFT)" },
    { NSYS_CONTACT, 0, 0, 0, 64, 1e-6, "contact, both sides, with damping" },
    { NSYS_CONTACT, 1, 0, 0, 64, 1e-6, "contact, one side, to the base" },
  };
  size_t c;
  for (c = 0; c < sizeof cs / sizeof cs[0]; c++)
    {
      nsys *S = make_one (cs[c].kind, cs[c].variant, cs[c].taylor, cs[c].sgn);
      char err[256];
      int st = -1;
      double e = NAN;
      if (S != NULL && nsys_validate (S, err, sizeof err) == CONT_OK)
        e = jac_err (S, 3, cs[c].nt, 0.8, &st);
      else if (S != NULL)
        tap_diag ("%s", err);
      tap_ok (st == CONT_OK && e < cs[c].tol,
              "Jacobian vs finite differences: %s (max rel err %.2e)",
              cs[c].what, e);
      nsys_free (S);
    }
  /* all kinds at once, plus a loss matrix (dense) */
  {
    nsys *S = nsys_alloc (3, 6, 0, 1);
    int k, st = -1;
    double e = NAN;
    char err[256];
    if (S != NULL)
      {
        strcpy (S->param_names[0], "Z");
        S->param_def[0] = 0.1;
        S->has_base = 1;
        S->base_amp = fx_nsys_param (0);
        S->K[0] = S->K[4] = S->K[8] = 1.0;
        S->w_out[2] = 1.0;
        S->Hs = calloc (9, sizeof *S->Hs);
        if (S->Hs != NULL)
          {
            S->Hs[0] = 0.05;
            S->Hs[1] = S->Hs[3] = -0.02;
            S->Hs[4] = 0.04;
          }
        for (k = 0; k < 6; k++)
          {
            nsys_element *e1 = &S->elem[k];
            e1->kind = k + 1;
            e1->w[k % 3] = 1.0;
            e1->w[(k + 1) % 3] = -0.7;
            e1->wb = k % 2 ? 0.0 : -0.3;
            e1->k = nsys_value_literal (0.9);
            e1->a = nsys_value_literal (0.7);
            e1->gamma = nsys_value_literal (0.5);
            e1->delta = nsys_value_literal (1.8);
            e1->c = nsys_value_literal (0.03);
            e1->fs = nsys_value_literal (0.04);
            if (k < 2 && nsys_element_poly (e1, 2) == CONT_OK)
              {
                e1->powers[0] = 1;
                e1->powers[1] = 3;
                e1->coef[0] = nsys_value_literal (0.1);
                e1->coef[1] = nsys_value_literal (0.2);
              }
          }
        if (nsys_validate (S, err, sizeof err) == CONT_OK)
          {
            hb_system sys;
            double p[2] = { 0.8, 0.1 }, *X;
            hb_model *hm;
            cont_model cm;
            nsys_hb_system (S, &sys);
            hm = hb_model_alloc (&sys, 3, 128, HB_ALL, &st);
            X = hm ? calloc (hb_plan_size (hb_model_plan (hm)), sizeof *X)
                   : NULL;
            if (X != NULL)
              {
                size_t i, n = hb_plan_size (hb_model_plan (hm));
                for (i = 0; i < n; i++)
                  X[i] = 0.2 * cos (0.9 * (double) i) / (1.0 + (double) (i / 6));
                hb_model_cont (hm, &cm);
                st = cont_check_jacobian (&cm, X, p, 0, &e);
                tap_ok (sys.force_jac == HB_JAC_LOCAL && sys.fdres != NULL
                            && sys.fdres_jac && sys.hill_d1 != NULL,
                        "all kinds + Hs: smooth elements LOCAL, hysteretic "
                        "elements and Hs frequency-domain terms");
              }
            free (X);
            hb_model_free (hm);
          }
        else
          tap_diag ("%s", err);
      }
    tap_ok (st == CONT_OK && e < 1e-5,
            "Jacobian vs finite differences: all six kinds on 3 DOFs with "
            "base terms and a loss matrix (max rel err %.2e)", e);
    nsys_free (S);
  }
}

/* The loss operator equals the closed form sgn(Omega) Hs (b cos - a sin)
 * harmonic by harmonic (residual of a system with M = 0-like data: we
 * compare R(X) with and without Hs). */
static void
check_loss (void)
{
  nsys *S = nsys_alloc (2, 0, 0, 0), *S0;
  hb_system s1, s0;
  hb_model *h1 = NULL, *h0 = NULL;
  double X[2 * 9], R1[2 * 9], R0[2 * 9], p[1], worst = 0.0;
  size_t i, k, ic, is;
  int st;
  if (S == NULL)
    return;
  S->K[0] = S->K[3] = 1.0;
  S->w_out[0] = 1.0;
  S->Hs = calloc (4, sizeof *S->Hs);
  if (S->Hs == NULL)
    {
      nsys_free (S);
      return;
    }
  S->Hs[0] = 0.3;
  S->Hs[1] = 0.1;
  S->Hs[2] = -0.2;
  S->Hs[3] = 0.5;
  S0 = nsys_copy (S);
  if (S0 != NULL)
    {
      free (S0->Hs);
      S0->Hs = NULL;
    }
  tap_ok (S0 != NULL && S0->ndof == 2 && S0->K[3] == 1.0,
          "nsys_copy copies the system");
  for (k = 0; k < 2 && S0 != NULL; k++)
    {
      double Om = k == 0 ? 0.7 : -0.7;
      nsys_hb_system (S, &s1);
      nsys_hb_system (S0, &s0);
      h1 = hb_model_alloc (&s1, 4, 16, HB_ALL, &st);
      h0 = hb_model_alloc (&s0, 4, 16, HB_ALL, &st);
      if (h1 == NULL || h0 == NULL)
        break;
      for (i = 0; i < 18; i++)
        X[i] = sin (2.3 * (double) i + 1.0);
      p[0] = Om;
      if (hb_model_residual (h1, X, p, R1) != 0
          || hb_model_residual (h0, X, p, R0) != 0)
        {
          worst = INFINITY;
          break;
        }
      for (i = 1; i <= 4; i++)
        {
          size_t a, l;
          ic = hb_plan_index (hb_model_plan (h1), i, HB_COS, 0);
          is = hb_plan_index (hb_model_plan (h1), i, HB_SIN, 0);
          for (a = 0; a < 2; a++)
            {
              double fc = 0, fs = 0, s = Om > 0 ? 1 : -1;
              for (l = 0; l < 2; l++)
                {
                  fc += s * S->Hs[a * 2 + l] * X[is + l];
                  fs -= s * S->Hs[a * 2 + l] * X[ic + l];
                }
              if (fabs (R1[ic + a] - R0[ic + a] - fc) > worst)
                worst = fabs (R1[ic + a] - R0[ic + a] - fc);
              if (fabs (R1[is + a] - R0[is + a] - fs) > worst)
                worst = fabs (R1[is + a] - R0[is + a] - fs);
            }
        }
      if (fabs (R1[0] - R0[0]) > worst)
        worst = fabs (R1[0] - R0[0]);
      hb_model_free (h1);
      hb_model_free (h0);
      h1 = h0 = NULL;
    }
  hb_model_free (h1);
  hb_model_free (h0);
  tap_ok (worst < 1e-13,
          "loss operator = sgn(Omega) Hs (b cos - a sin) on harmonics 1..4, "
          "0 on the mean, both signs of Omega (max diff %.2e)", worst);
  nsys_free (S);
  nsys_free (S0);
}

static int
msg_has (const char *msg, const char *what)
{
  return strstr (msg, what) != NULL;
}

static void
check_validation (void)
{
  char err[256];
  nsys *S;
  int st;

  S = make_one (NSYS_HSLDS, 0, 0, 0);
  strcpy (S->elem[0].name, "spring1");
  S->elem[0].delta = nsys_value_literal (0.9);
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "element 'spring1'")
              && msg_has (err, "delta = 0.9 must be > 1"),
          "validate: HSLDS delta <= 1 names the element (%s)", err);
  S->elem[0].delta = nsys_value_literal (1.5);
  S->elem[0].taylor = 4;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "spring1")
              && msg_has (err, "taylor"),
          "validate: even Taylor order (%s)", err);
  S->elem[0].taylor = 0;
  S->elem[0].name[0] = '\0';
  S->elem[0].a = nsys_value_literal (-1);
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "element 1") && msg_has (err, "a = -1"),
          "validate: unnamed element is 'element 1' (%s)", err);
  nsys_free (S);

  S = make_one (NSYS_JENKINS, 0, 0, 0);
  S->elem[0].fs = nsys_value_literal (0.0);
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "kind5") && msg_has (err, "fs"),
          "validate: Jenkins fs <= 0 (%s)", err);
  nsys_free (S);

  S = make_one (NSYS_HSLDS_SLIDER, 0, 0, 0);
  S->param_def[1] = 1.5; /* gamma: 1 + 1.5 (1 - 2) < 0 */
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "kind6")
              && msg_has (err, "bistable"),
          "validate: bistable HSLDS slider (%s)", err);
  nsys_free (S);

  S = make_one (NSYS_POLY_SPRING, 0, 0, 0);
  S->harmonics = HB_ODD;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "kind1")
              && msg_has (err, "power 0"),
          "validate: odd harmonics with an even power (%s)", err);
  S->harmonics = HB_ALL;
  S->elem[0].powers[2] = -1;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "power -1"),
          "validate: negative power (%s)", err);
  S->elem[0].powers[2] = 3;
  S->elem[0].coef[1] = fx_nsys_param (7);
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "kind1")
              && msg_has (err, "names no parameter"),
          "validate: coefficient naming no parameter (%s)", err);
  S->elem[0].coef[1] = fx_nsys_param (1);
  S->elem[0].kind = 0;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "unset kind"),
          "validate: unset element kind (%s)", err);
  S->elem[0].kind = NSYS_POLY_SPRING;
  S->elem[0].w[0] = S->elem[0].w[1] = 0.0;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "acts on no DOF"),
          "validate: element on nothing (%s)", err);
  S->elem[0].w[1] = 1.0;
  S->M[1] = S->M[2] = 2.0;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "M: not positive definite"),
          "validate: M not positive definite (%s)", err);
  S->M[1] = 0.3;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "M: not symmetric"),
          "validate: M not symmetric (%s)", err);
  S->M[1] = S->M[2] = 0.1;
  S->force[0].dof = 5;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "force 1"),
          "validate: force on a missing DOF (%s)", err);
  S->force[0].dof = 1;
  S->has_base = 0;
  S->normalise_base = 1;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "base"),
          "validate: normalised by a missing base motion (%s)", err);
  S->has_base = 1;
  S->range[0] = 2;
  S->range[1] = 1;
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "range"),
          "validate: inverted default range (%s)", err);
  S->range[0] = S->range[1] = 0;
  strcpy (S->param_names[1], "Z");
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && msg_has (err, "declared twice"),
          "validate: duplicate parameter name (%s)", err);
  strcpy (S->param_names[1], "g");
  st = nsys_validate (S, err, sizeof err);
  tap_ok (st == CONT_OK, "validate: the repaired system passes (%s)", err);

  /* the run-time type: --set re-validates, unknown names, placeholder */
  {
    iso_model_type *T = nsys_model_type (S, err, sizeof err);
    iso_model *m = T ? iso_model_alloc (T) : NULL;
    const iso_model_type *P = iso_model_lookup ("system");
    tap_ok (T != NULL && nsys_of_type (T) != NULL
                && nsys_of_type (iso_model_lookup ("qzs")) == NULL
                && nsys_of_type (NULL) == NULL,
            "nsys_of_type: the system of a system type, NULL otherwise");
    tap_ok (T != NULL && strcmp (T->name, "system") == 0 && T->ngroups == 2
                && strcmp (T->params[1].name, "g") == 0
                && T->params[1].def == 0.7 && T->resolve == NULL
                && T->resolve_t != NULL,
            "type: name 'system', groups = the parameters with defaults");
    tap_ok (m != NULL && iso_model_set (m, "nope", 1.0) == ISO_EUNKNOWN,
            "type: unknown parameter rejected by iso_model_set");
    tap_ok (m != NULL && iso_model_set (m, "g", -3.0) == CONT_OK
                && iso_model_build (m) == CONT_OK,
            "type: g = -3 is fine for a polynomial coefficient");
    nsys_model_type_free (T);
    iso_model_free (m);
    S->elem[0].kind = NSYS_HSLDS;
    S->elem[0].gamma = fx_nsys_param (1);
    S->elem[0].k = S->elem[0].a = nsys_value_literal (1.0);
    S->elem[0].delta = nsys_value_literal (2.0);
    T = nsys_model_type (S, err, sizeof err);
    m = T ? iso_model_alloc (T) : NULL;
    st = m ? iso_model_set (m, "g", -0.5) : -1;
    st = st == CONT_OK ? iso_model_build (m) : st;
    tap_ok (st == ISO_EPARAM
                && msg_has (iso_model_errmsg (m), "element 'kind1'")
                && msg_has (iso_model_errmsg (m), "gamma = -0.5"),
            "type: --set g=-0.5 fails naming the element (%s)",
            m ? iso_model_errmsg (m) : "");
    iso_model_free (m);
    nsys_model_type_free (T);
    m = P ? iso_model_alloc (P) : NULL;
    st = m ? iso_model_build (m) : -1;
    tap_ok (P != NULL && st == ISO_EPARAM
                && strcmp (iso_model_errmsg (m), "model 'system' needs a "
                           "system file: --model FILE.json") == 0,
            "registry: placeholder 'system' asks for a system file (%s)",
            m ? iso_model_errmsg (m) : "");
    iso_model_free (m);
  }
  nsys_free (S);

  /* systems with a loss matrix are not time-integrated */
  {
    nsys *H = make_one (NSYS_JENKINS, 0, 0, 0);
    if (H != NULL && (H->Hs = calloc (4, sizeof *H->Hs)) != NULL)
      H->Hs[0] = 0.01;
    iso_model_type *T = H ? nsys_model_type (H, err, sizeof err) : NULL;
    iso_model *m = T ? iso_model_alloc (T) : NULL;
    iso_frf_params fp = iso_frf_params_default ();
    iso_frf *f;
    double y[4] = { 0, 0, 0, 0 }, *X;
    fp.nh = 3;
    st = m ? iso_model_build (m) : -1;
    f = st == CONT_OK ? iso_frf_alloc (m, &fp, &st) : NULL;
    X = f ? calloc (iso_frf_n (f), sizeof *X) : NULL;
    st = X ? iso_model_integrate (m, iso_model_p (m), iso_frf_plan (f), y, X)
           : -1;
    tap_ok (st == CONT_ENOTSUP && T->default_nt_min >= 1024,
            "hysteretic system with loss: integrate is CONT_ENOTSUP, nt_min "
            "%zu", T ? T->default_nt_min : 0);
    free (X);
    iso_frf_free (f);
    iso_model_free (m);
    nsys_model_type_free (T);
    nsys_free (H);
  }
  nsys_free (NULL);
  nsys_model_type_free (NULL);
  tap_ok (nsys_alloc (0, 1, 1, 1) == NULL, "nsys_alloc (0 DOF) is NULL");
  tap_ok (nsys_validate (NULL, err, sizeof err) == ISO_EPARAM,
          "validate (NULL) is ISO_EPARAM");
}

int
main (void)
{
  check_jacobians ();
  check_loss ();
  check_validation ();
  return tap_done ();
}
