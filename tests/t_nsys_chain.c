/* tests/t_nsys_chain.c -- the two-mass chain of the
 * issue (M = diag(1, 0.5), C and K as in the example, a cubic coupling
 * spring 0.5 (x2 - x1)^3, force F cos on x2, output x2; F = 0.02 so that
 * both peaks bend over with folds while H = 5 is still converged -- at
 * the example's F = 0.05 the first peak's x2 amplitude is 4.2 and H = 5
 * differs from H = 9 by 2e-4 in its Omega):
 *   - both resonance peaks, all folds and the unstable ranges agree
 *     between H = 5 and H = 9 (Omega to 1e-5 relative, A1 to 1e-4);
 *   - time integration (td_steady via iso_model_integrate) started from
 *     the H = 9 solution at stable points returns its harmonics to 1e-5;
 *   - Hill's leading exponent equals the monodromy one (flq_monodromy)
 *     to 1e-5 at points of the branch, stable and unstable;
 *   - per-DOF amplitudes: the output DOF's equals A1.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tap.h"
#include "flq.h"
#include "iso.h"
#include "iso_frf.h"
#include "nsys.h"

#define W0 0.3
#define W1 2.5

static nsys *
make_chain (void)
{
  static const double M[4] = { 1, 0, 0, 0.5 }, C[4] = { 0.03, -0.01, -0.01,
                                                         0.01 },
                      K[4] = { 1.8, -0.8, -0.8, 0.8 };
  nsys *S = nsys_alloc (2, 1, 1, 2);
  nsys_element *e;
  if (S == NULL)
    return NULL;
  strcpy (S->dof_names[0], "x1");
  strcpy (S->dof_names[1], "x2");
  strcpy (S->param_names[0], "k3");
  S->param_def[0] = 0.5;
  strcpy (S->param_names[1], "F");
  S->param_def[1] = 0.02;
  memcpy (S->M, M, sizeof M);
  memcpy (S->C, C, sizeof C);
  memcpy (S->K, K, sizeof K);
  e = &S->elem[0];
  strcpy (e->name, "coupling");
  e->kind = NSYS_POLY_SPRING;
  e->w[0] = -1.0;
  e->w[1] = 1.0;
  if (nsys_element_poly (e, 1) != CONT_OK)
    {
      nsys_free (S);
      return NULL;
    }
  e->powers[0] = 3;
  e->coef[0].ip = 0;
  S->force[0].dof = 1;
  S->force[0].amp.ip = 1;
  S->force[0].form = NSYS_COS;
  S->w_out[1] = 1.0;
  strcpy (S->out_name, "x2");
  S->harmonics = HB_ODD;
  S->range[0] = W0;
  S->range[1] = W1;
  return S;
}

static iso_frf_result *
trace (iso_model *m, size_t nh, iso_frf **fo)
{
  iso_frf_params fp = iso_frf_params_default ();
  iso_frf_result *r = NULL;
  iso_frf *f;
  int st;
  fp.nh = nh;
  fp.omega_start = W0;
  fp.omega_end = W1;
  fp.store_coeffs = 1;
  fp.cont.ds_max = 0.05;
  f = iso_frf_alloc (m, &fp, &st);
  if (f == NULL)
    return NULL;
  st = iso_frf_trace (f, NULL, NULL, NULL, NULL, &r);
  if (st != CONT_OK && r != NULL)
    tap_diag ("H = %zu: trace stopped: %s", nh, r->message);
  *fo = f;
  return r;
}

static int
rel (double a, double b, double tol)
{
  return isfinite (a) && isfinite (b) && fabs (a - b) <= tol * fabs (b);
}

int
main (void)
{
  char err[256];
  nsys *S = make_chain ();
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *m = T ? iso_model_alloc (T) : NULL;
  iso_frf *f5 = NULL, *f9 = NULL;
  iso_frf_result *r5 = NULL, *r9 = NULL;
  size_t i, j;

  if (!tap_ok (m != NULL && iso_model_build (m) == CONT_OK,
               "two-mass chain builds (%s)", m ? iso_model_errmsg (m) : err))
    return tap_done ();
  tap_ok (T->default_flags == HB_ODD && T->default_range[0] == W0
              && T->base_excited == 0,
          "type: odd harmonics, default range, force-excited");
  r5 = trace (m, 5, &f5);
  r9 = trace (m, 9, &f9);
  if (!tap_ok (r5 && r9 && r5->status == CONT_OK && r9->status == CONT_OK,
               "H = 5 and H = 9 traces cover [%g, %g] (%zu, %zu points)", W0,
               W1, r5 ? r5->npoints : 0, r9 ? r9->npoints : 0))
    goto done;

  /* ---- peaks ---- */
  tap_ok (r5->nmaxima >= 2 && r9->nmaxima == r5->nmaxima,
          "both resonance peaks located (H=5: %zu maxima, H=9: %zu)",
          r5->nmaxima, r9->nmaxima);
  for (i = 0; i < r9->nmaxima && i < r5->nmaxima; i++)
    tap_ok (rel (r5->maxima[i].omega, r9->maxima[i].omega, 1e-5)
                && rel (r5->maxima[i].A1, r9->maxima[i].A1, 1e-4),
            "peak %zu: Omega %.8f A1 %.8f (H=9) vs %.8f %.8f (H=5)", i + 1,
            r9->maxima[i].omega, r9->maxima[i].A1, r5->maxima[i].omega,
            r5->maxima[i].A1);
  /* ---- folds ---- */
  tap_ok (r9->nfolds >= 2 && r5->nfolds == r9->nfolds,
          "folds: %zu at H=9, %zu at H=5", r9->nfolds, r5->nfolds);
  for (i = 0; i < r9->nfolds && i < r5->nfolds; i++)
    tap_ok (rel (r5->folds[i].omega, r9->folds[i].omega, 1e-5)
                && rel (r5->folds[i].A1, r9->folds[i].A1, 1e-4),
            "fold %zu: Omega %.8f A1 %.8f (H=9) vs %.8f %.8f (H=5)", i + 1,
            r9->folds[i].omega, r9->folds[i].A1, r5->folds[i].omega,
            r5->folds[i].A1);
  /* ---- unstable ranges ---- */
  tap_ok (r9->nunstable >= 1 && r5->nunstable == r9->nunstable,
          "unstable ranges: %zu at H=9, %zu at H=5", r9->nunstable,
          r5->nunstable);
  for (i = 0; i < r9->nunstable && i < r5->nunstable; i++)
    tap_ok (rel (r5->unstable[2 * i], r9->unstable[2 * i], 1e-5)
                && rel (r5->unstable[2 * i + 1], r9->unstable[2 * i + 1],
                        1e-5),
            "unstable range %zu: [%.8f, %.8f] (H=9) vs [%.8f, %.8f]", i + 1,
            r9->unstable[2 * i], r9->unstable[2 * i + 1], r5->unstable[2 * i],
            r5->unstable[2 * i + 1]);

  /* ---- time integration at stable points of the H = 9 branch ---- */
  {
    const hb_plan *hp = iso_frf_plan (f9);
    size_t n = r9->ncoef, nchk = 0, want = 8, step = r9->npoints / want;
    double worst = 0.0, *X = malloc (n * sizeof *X), p[3], y[4], q[2],
           dq[2];
    int ok = X != NULL;
    p[1] = iso_model_p (m)[1];
    p[2] = iso_model_p (m)[2];
    for (i = step / 2; ok && i < r9->npoints && nchk < want; i += step)
      {
        const double *Xh = r9->X + i * n;
        int st;
        if (r9->stable[i] != 1)
          continue;
        p[0] = r9->omega[i];
        hb_eval (hp, Xh, 0.0, q, dq);
        y[0] = q[0];
        y[1] = q[1];
        y[2] = dq[0] * p[0];
        y[3] = dq[1] * p[0];
        st = iso_model_integrate (m, p, hp, y, X);
        if (st != CONT_OK)
          {
            ok = 0;
            tap_diag ("integration at Omega %.4f: %s", p[0],
                      cont_strerror (st));
            break;
          }
        for (j = 0; j < n; j++)
          if (fabs (X[j] - Xh[j]) > worst)
            worst = fabs (X[j] - Xh[j]);
        nchk++;
      }
    tap_ok (ok && nchk >= 5 && worst <= 1e-5,
            "td_steady from the H=9 solution at %zu stable points returns "
            "its harmonics (max diff %.2e)", nchk, worst);
    free (X);
  }

  /* ---- Hill vs monodromy ---- */
  {
    hb_model *hm = iso_frf_hb_model (f9);
    flq_workspace *w = flq_workspace_alloc (2, 9, NULL);
    size_t n = r9->ncoef, nchk = 0, nun = 0;
    double worst = 0.0, p[3];
    flq_result rh, rm;
    int ok = w != NULL;
    p[1] = iso_model_p (m)[1];
    p[2] = iso_model_p (m)[2];
    for (i = 0; ok && i < r9->npoints; i += 3)
      {
        double mh;
        p[0] = r9->omega[i];
        if (flq_hill_model (w, hm, r9->X + i * n, p, FLQ_IMAG, 1e-9, &rh)
            != CONT_OK)
          {
            ok = 0;
            break;
          }
        mh = rh.max_re;
        if (flq_monodromy (w, hm, r9->X + i * n, p, 1e-11, 1e-9, &rm)
            != CONT_OK)
          {
            ok = 0;
            break;
          }
        if (fabs (mh - rm.max_re) > worst)
          worst = fabs (mh - rm.max_re);
        nun += mh > 1e-9;
        nchk++;
      }
    tap_ok (ok && nchk > 10 && nun > 0 && worst <= 1e-5,
            "Hill = monodromy leading exponent at %zu points (%zu unstable; "
            "max diff %.2e)", nchk, nun, worst);
    flq_workspace_free (w);
  }

  /* ---- per-DOF amplitudes ---- */
  {
    double amp[2], ph[2];
    size_t k = r9->maxima[0].index;
    int st = nsys_dof_amplitudes (m, iso_frf_plan (f9), r9->X + k * r9->ncoef,
                                  amp, ph);
    tap_ok (st == CONT_OK && fabs (amp[1] - r9->A1[k]) < 1e-14
                && fabs (remainder (ph[1] - r9->phase_deg[k], 360.0)) < 1e-9
                && amp[0] > 0,
            "per-DOF amplitudes at peak 1: x1 %.6f, x2 %.6f = A1 %.6f (same phase)", amp[0],
            amp[1], r9->A1[k]);
  }
done:
  tap_diag ("CPU %.2f s", (double) clock () / CLOCKS_PER_SEC);
  iso_frf_result_free (r5);
  iso_frf_result_free (r9);
  iso_frf_free (f5);
  iso_frf_free (f9);
  iso_model_free (m);
  nsys_model_type_free (T);
  nsys_free (S);
  return tap_done ();
}
