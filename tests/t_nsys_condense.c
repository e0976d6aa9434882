/* tests/t_nsys_condense.c -- condensed systems (doc/methods.md,
 * "Condensation of the linear DOFs") against the full system:
 *   - a 16-DOF chain (grounded at both ends) with two cubic contacts (one
 *     to ground, one between neighbours) and the force on a linear DOF,
 *     Rayleigh damping and the same damping as a matrix: along the
 *     condensed FRF every DOF's harmonics, recovered, satisfy the FULL
 *     system's HB equations (residual <= 1e-10 of the force) and Newton on
 *     the full system moves them by <= 1e-10 (relative);
 *   - the condensed and full FRFs have the same peak and folds (1e-8) and
 *     the same unstable ranges (Hill on the reduced model against Hill on
 *     the full system, 1e-5);
 *   - the automatic rule, the refusals (loss matrix, non-modal damping,
 *     all DOFs nonlinear) with their messages.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "tap.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"

#define NDOF 16
#define W0 0.05
#define W1 0.5
#define NH 3

/* chain: unit masses, springs k between neighbours and to ground at both
 * ends; cubic contact to ground on DOF 8, cubic link between 11 and 12;
 * force F cos on DOF 15; output DOF 8.  damp_matrix: C given as the
 * matrix alpha M + beta K instead of Rayleigh. */
static nsys *
make_chain (int damp_matrix, int nmodes)
{
  nsys *S = nsys_alloc (NDOF, 2, 1, 1);
  size_t i, n = NDOF;
  const double k = 1.0, al = 0.002, be = 0.01;
  if (S == NULL)
    return NULL;
  for (i = 0; i < n; i++)
    {
      snprintf (S->dof_names[i], NSYS_NAME_MAX, "x%zu", i + 1);
      S->K[i * n + i] = 2 * k;
      if (i > 0)
        S->K[i * n + i - 1] = S->K[(i - 1) * n + i] = -k;
    }
  if (damp_matrix)
    for (i = 0; i < n * n; i++)
      S->C[i] = al * S->M[i] + be * S->K[i];
  else
    {
      S->rayleigh = 1;
      S->alpha = nsys_value_literal (al);
      S->beta = nsys_value_literal (be);
    }
  strcpy (S->param_names[0], "F");
  S->param_def[0] = 0.01;
  S->elem[0].kind = NSYS_POLY_SPRING;
  S->elem[0].w[7] = 1.0;
  S->elem[1].kind = NSYS_POLY_SPRING;
  S->elem[1].w[10] = -1.0;
  S->elem[1].w[11] = 1.0;
  for (i = 0; i < 2; i++)
    {
      if (nsys_element_poly (&S->elem[i], 1) != CONT_OK)
        return NULL;
      S->elem[i].powers[0] = 3;
      S->elem[i].coef[0] = nsys_value_literal (i == 0 ? 0.5 : 2.0);
    }
  S->force[0].dof = 14;
  S->force[0].amp.ip = 0;
  S->force[0].form = NSYS_COS;
  S->w_out[7] = 1.0;
  strcpy (S->out_name, "x8");
  S->harmonics = HB_ODD;
  S->cond_modes = (size_t) nmodes;
  return S;
}

static iso_frf_result *
trace (iso_model *m, int stab, iso_frf **fo)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  int st;
  fp.nh = NH;
  fp.omega_start = W0;
  fp.omega_end = W1;
  fp.store_coeffs = 1;
  fp.cont.ds_max = 0.05;
  fp.stability = stab;
  f = iso_frf_alloc (m, &fp, &st);
  if (f == NULL)
    {
      tap_diag ("iso_frf_alloc: %s", cont_strerror (st));
      return NULL;
    }
  st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  if (st != CONT_OK && r != NULL)
    tap_diag ("trace stopped: %s", r->message);
  *fo = f;
  return r;
}

static double
nrm (const double *x, size_t n)
{
  double s = 0.0;
  size_t i;
  for (i = 0; i < n; i++)
    s += x[i] * x[i];
  return sqrt (s);
}

/* Full-system residual and Newton correction of Xf at p (full model hm):
 * *res = |R(Xf)| / |F|, *dx = |X* - Xf| / |Xf| after 4 Newton steps. */
static int
full_check (hb_model *hm, double *Xf, const double p[], double *res,
            double *dx)
{
  size_t n = hb_plan_size (hb_model_plan (hm)), it, i;
  double *R = malloc (n * sizeof *R), *J = malloc (n * n * sizeof *J);
  double *X0 = malloc (n * sizeof *X0), *Z = calloc (n, sizeof *Z), f;
  lapack_int *piv = malloc (n * sizeof *piv);
  int st = CONT_ENOMEM;
  if (R == NULL || J == NULL || X0 == NULL || Z == NULL || piv == NULL)
    goto done;
  memcpy (X0, Xf, n * sizeof *X0);
  if ((st = hb_model_residual (hm, Z, p, R)) != CONT_OK)
    goto done;
  f = nrm (R, n); /* |R(0)| = |F_ex| for this system */
  if ((st = hb_model_residual (hm, Xf, p, R)) != CONT_OK)
    goto done;
  *res = nrm (R, n) / f;
  for (it = 0; it < 4; it++)
    {
      if ((st = hb_model_residual (hm, Xf, p, R)) != CONT_OK
          || (st = hb_model_jacobian (hm, Xf, p, 0, J, NULL)) != CONT_OK)
        goto done;
      if (LAPACKE_dgesv (LAPACK_ROW_MAJOR, (lapack_int) n, 1, J,
                         (lapack_int) n, piv, R, 1) != 0)
        {
          st = CONT_ESING;
          goto done;
        }
      for (i = 0; i < n; i++)
        Xf[i] -= R[i];
    }
  for (i = 0; i < n; i++)
    Z[i] = Xf[i] - X0[i];
  *dx = nrm (Z, n) / nrm (Xf, n);
done:
  free (R);
  free (J);
  free (X0);
  free (Z);
  free (piv);
  return st;
}

/* The exactness, FRF and stability checks for one damping form. */
static void
compare (int damp_matrix)
{
  const char *lab = damp_matrix ? "C matrix" : "Rayleigh";
  char err[256];
  nsys *S = make_chain (damp_matrix, 8);
  iso_model_type *Tf = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model_type *Tc = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *mf, *mc;
  iso_frf *ff = NULL, *fc = NULL;
  iso_frf_result *rf = NULL, *rc = NULL;
  size_t i;
  int st;
  if (!tap_ok (Tf && Tc, "%s: types (%s)", lab, err))
    return;
  st = nsys_model_type_condense (Tf, NSYS_COND_OFF, err, sizeof err);
  st |= nsys_model_type_condense (Tc, NSYS_COND_ON, err, sizeof err);
  tap_ok (st == CONT_OK && nsys_model_type_cond (Tf) == NULL
              && nsys_model_type_cond (Tc) != NULL
              && nsys_cond_nnl (nsys_model_type_cond (Tc)) == 3
              && nsys_cond_nmodes (nsys_model_type_cond (Tc))
                     == 8,
          "%s: condensed onto 3 nonlinear DOFs + 8 modes (%s)", lab,
          err);
  mf = iso_model_alloc (Tf);
  mc = iso_model_alloc (Tc);
  if (!tap_ok (mf && mc && iso_model_build (mf) == CONT_OK
                   && iso_model_build (mc) == CONT_OK,
               "%s: models build", lab))
    goto done;
  rf = trace (mf, ISO_FRF_STAB_VARIATIONAL, &ff);
  rc = trace (mc, ISO_FRF_STAB_HILL, &fc);
  if (!tap_ok (rf && rc && rf->status == CONT_OK && rc->status == CONT_OK,
               "%s: full and condensed FRFs traced (%zu, %zu points)", lab,
               rf ? rf->npoints : 0, rc ? rc->npoints : 0))
    goto done;
  tap_ok (rc->ncoef == hb_plan_size (iso_frf_plan (fc))
              && hb_plan_ndof (iso_frf_plan (fc)) == 3 + 8,
          "%s: the condensed unknowns are %zu per point (full: %zu)", lab,
          rc->ncoef, rf->ncoef);
  {
    hb_model *hm = iso_frf_hb_model (ff);
    const hb_plan *hpc = iso_frf_plan (fc);
    size_t nf = rf->ncoef, nchk = 0;
    double *Xf = calloc (nf, sizeof *Xf), p[2], wres = 0, wdx = 0, a1 = 0;
    nsys_cond *c = (nsys_cond *) nsys_model_type_cond (Tc);
    int ok = Xf != NULL;
    p[1] = iso_model_p (mc)[1];
    for (i = 0; ok && i < rc->npoints; i += rc->npoints / 12 + 1)
      {
        double res, dx;
        iso_output o;
        p[0] = rc->omega[i];
        ok = nsys_cond_expand (c, hpc, rc->X + i * rc->ncoef, p, Xf)
                 == CONT_OK
             && full_check (hm, Xf, p, &res, &dx) == CONT_OK;
        if (!ok)
          break;
        wres = fmax (wres, res);
        wdx = fmax (wdx, dx);
        /* A1 of the full solution against the condensed model's output */
        if (iso_model_output (mf, iso_frf_plan (ff), Xf, p, &o) == CONT_OK)
          a1 = fmax (a1, fabs (o.A1 - rc->A1[i]) / rc->A1[i]);
        nchk++;
      }
    tap_ok (ok && nchk >= 10 && wres <= 1e-10,
            "%s: every DOF's recovered harmonics solve the full system at "
            "%zu points (max |R| / |F| = %.2e)", lab, nchk, wres);
    tap_ok (ok && wdx <= 1e-10,
            "%s: Newton on the full system moves them by %.2e (relative)",
            lab, wdx);
    tap_ok (ok && a1 <= 1e-8, "%s: A1 of the full model at the recovered "
            "solution = the condensed output (max rel diff %.2e)", lab, a1);
    free (Xf);
  }
  tap_ok (rf->has_peak && rc->has_peak
              && fabs (rf->peak.omega - rc->peak.omega) <= 1e-8 * rf->peak.omega
              && fabs (rf->peak.A1 - rc->peak.A1) <= 1e-8 * rf->peak.A1,
          "%s: peak Omega %.10f A1 %.10f (full) vs %.10f %.10f", lab,
          rf->peak.omega, rf->peak.A1, rc->peak.omega, rc->peak.A1);
  tap_ok (rf->nfolds >= 2 && rf->nfolds == rc->nfolds,
          "%s: folds %zu (full) %zu (condensed)", lab, rf->nfolds,
          rc->nfolds);
  for (i = 0; i < rf->nfolds && i < rc->nfolds; i++)
    tap_ok (fabs (rf->folds[i].omega - rc->folds[i].omega)
                <= 1e-8 * rf->folds[i].omega
                && fabs (rf->folds[i].A1 - rc->folds[i].A1)
                       <= 1e-8 * rf->folds[i].A1,
            "%s: fold %zu at Omega %.10f (full) %.10f (condensed)", lab,
            i + 1, rf->folds[i].omega, rc->folds[i].omega);
  tap_ok (rf->nunstable >= 1 && rf->nunstable == rc->nunstable,
          "%s: unstable ranges %zu (full, variational) %zu (reduced, Hill)", lab,
          rf->nunstable, rc->nunstable);
  for (i = 0; i < rf->nunstable && i < rc->nunstable; i++)
    tap_ok (fabs (rf->unstable[2 * i] - rc->unstable[2 * i]) <= 1e-5
                && fabs (rf->unstable[2 * i + 1] - rc->unstable[2 * i + 1])
                       <= 1e-5,
            "%s: unstable [%.8f, %.8f] (full) vs [%.8f, %.8f]", lab,
            rf->unstable[2 * i], rf->unstable[2 * i + 1], rc->unstable[2 * i],
            rc->unstable[2 * i + 1]);
done:
  iso_frf_result_free (rf);
  iso_frf_result_free (rc);
  iso_frf_free (ff);
  iso_frf_free (fc);
  iso_model_free (mf);
  iso_model_free (mc);
  nsys_model_type_free (Tf);
  nsys_model_type_free (Tc);
  nsys_free (S);
}

int
main (void)
{
  char err[256];
  nsys *S;
  int st;
  compare (0);
  compare (1);

  /* the automatic rule */
  S = make_chain (0, 0);
  tap_ok (S && nsys_cond_pays (S) == 0,
          "auto: a 16-DOF system is solved in full (below %d DOFs)",
          NSYS_COND_AUTO_MIN);
  nsys_free (S);
  /* refusals */
  S = make_chain (1, 0);
  if (S != NULL)
    {
      nsys_cond *c;
      S->C[3 * NDOF + 5] += 0.01;
      S->C[5 * NDOF + 3] += 0.01;
      c = nsys_cond_alloc (S, 0, err, sizeof err, &st);
      tap_ok (c == NULL && st == ISO_EPARAM && strstr (err, "not modal"),
              "non-modal damping refused: %s", err);
      nsys_cond_free (c);
      S->Hs = calloc (NDOF * NDOF, sizeof *S->Hs);
      if (S->Hs)
        S->Hs[0] = 0.01;
      tap_ok (nsys_cond_applicable (S, err, sizeof err) == ISO_EPARAM
                  && strstr (err, "loss matrix"),
              "loss matrix refused: %s", err);
    }
  nsys_free (S);
  S = nsys_alloc (2, 1, 0, 0);
  if (S != NULL)
    {
      S->elem[0].kind = NSYS_POLY_SPRING;
      S->elem[0].w[0] = -1;
      S->elem[0].w[1] = 1;
      tap_ok (nsys_cond_applicable (S, err, sizeof err) == ISO_EPARAM
                  && strstr (err, "every DOF"),
              "nothing to condense refused: %s", err);
    }
  nsys_free (S);
  return tap_done ();
}
