/* isolators/analysis/iso_backbone.c -- backbone curves and nonlinear modes
 * by the extended periodic motion concept (iso_cont.h; doc/methods.md,
 * "Backbone curves and nonlinear modes").
 *
 * Part of isocont.  Unknowns z = (X, Omega, xi), n + 2 values; parameter
 * a = p_e[np] (the amplitude).  Equations
 *     R_free(X, Omega) + xi N(X, Omega) = 0          (n rows)
 *     X[b1(dof)] = 0,   X[a1(dof)] - a = 0           (2 rows)
 * with R_free the harmonic-balance residual of the system without its
 * excitation and N the harmonics of -M q' (harmonic k: cos rows -k Omega
 * M b_k, sin rows +k Omega M a_k). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include "iso_cont.h"

/* The frequency of the linearisation at rest (small, > 0: some models
 * refuse Omega = 0). */
#define BB_W_REST 1e-3

typedef struct
{
  hb_model *hm;
  const hb_plan *hp;
  size_t n, ndof, np, dof, ia, ib;
  double *M, *C, *K;   /* ndof^2 each, from the system's mck            */
  double *p;           /* model parameters (np), p[0] = Omega           */
  double *J, *dRdw, *N; /* scratch n^2, n, n                            */
} bb_ctx;

iso_backbone_params
iso_backbone_params_default (void)
{
  iso_backbone_params p;
  memset (&p, 0, sizeof p);
  p.nh = 7;
  p.flags = -1;
  p.mode = 1;
  p.a0 = 0.01;
  p.a1 = 1.0;
  p.cont = cont_params_default ();
  p.cont.ds = 0.02;
  p.cont.ds_min = 1e-10;
  p.cont.ds_max = 0.1;
  p.cont.max_points = 2000;
  return p;
}

void
iso_backbone_result_free (iso_backbone_result *r)
{
  if (r == NULL)
    return;
  free (r->Omega);
  free (r->amp);
  free (r->A1);
  free (r->xmax);
  free (r->xi);
  free (r->damping_ratio);
  free (r);
}

/* N(X, Omega): the harmonics of -M q'. */
static void
bb_damp (const bb_ctx *c, const double X[], double w, double N[])
{
  size_t j, i, l, nd = c->ndof;
  memset (N, 0, c->n * sizeof *N);
  for (j = 0; j < hb_plan_nharm (c->hp); j++)
    {
      size_t k = hb_plan_harmonic (c->hp, j), ic, is;
      if (k == 0)
        continue;
      ic = hb_plan_index (c->hp, k, HB_COS, 0);
      is = hb_plan_index (c->hp, k, HB_SIN, 0);
      for (i = 0; i < nd; i++)
        for (l = 0; l < nd; l++)
          {
            double mk = (double) k * w * c->M[i * nd + l];
            N[ic + i] -= mk * X[is + l];
            N[is + i] += mk * X[ic + l];
          }
    }
}

static int
bb_residual (size_t n, const double z[], size_t np, const double pe[],
             double r[], void *params)
{
  bb_ctx *c = params;
  size_t i, nx = c->n;
  int st;
  (void) n;
  (void) np;
  c->p[0] = z[nx];
  if (!(z[nx] > 0))
    return 1;
  st = hb_model_residual (c->hm, z, c->p, r);
  if (st != 0)
    return st;
  bb_damp (c, z, z[nx], c->N);
  for (i = 0; i < nx; i++)
    r[i] += z[nx + 1] * c->N[i];
  r[nx] = z[c->ib];
  r[nx + 1] = z[c->ia] - pe[c->np];
  return 0;
}

/* The Jacobian in z (dR/dX by the model, dR/dOmega by its central
 * differences, the rest exact) and in a. */
static int
bb_jacobian (size_t n, const double z[], size_t np, const double pe[],
             size_t ip, unsigned want, double dz[], double da[],
             unsigned *done, void *params)
{
  bb_ctx *c = params;
  size_t i, j, nx = c->n, N1 = nx + 2;
  double xi = z[nx + 1], w = z[nx];
  int st;
  (void) n;
  (void) np;
  (void) pe;
  (void) ip;
  if (done)
    *done = want & (CONT_WANT_DX | CONT_WANT_DP);
  if (want & CONT_WANT_DP)
    {
      memset (da, 0, N1 * sizeof *da);
      da[nx + 1] = -1.0;
    }
  if (!(want & CONT_WANT_DX))
    return 0;
  if (!(w > 0))
    return 1;
  c->p[0] = w;
  st = hb_model_jacobian (c->hm, z, c->p, 0, c->J, c->dRdw);
  if (st != 0)
    return st;
  memset (dz, 0, N1 * N1 * sizeof *dz);
  for (i = 0; i < nx; i++)
    for (j = 0; j < nx; j++)
      dz[i * N1 + j] = c->J[i * nx + j];
  /* xi N(X): linear in X; column j is xi N(e_j) */
  for (j = 0; j < nx; j++)
    {
      memset (c->J, 0, nx * sizeof *c->J); /* J is free scratch now */
      c->J[j] = 1.0;
      bb_damp (c, c->J, w, c->N);
      for (i = 0; i < nx; i++)
        dz[i * N1 + j] += xi * c->N[i];
    }
  bb_damp (c, z, w, c->N);
  for (i = 0; i < nx; i++)
    {
      dz[i * N1 + nx] = c->dRdw[i] + xi * c->N[i] / w;
      dz[i * N1 + nx + 1] = c->N[i];
    }
  dz[nx * N1 + c->ib] = 1.0;
  dz[(nx + 1) * N1 + c->ia] = 1.0;
  return 0;
}

/* Mode N of the linearisation at rest: K_eff = the harmonic-1 cosine
 * block of dR/dX at X = 0 (amp = 0; else the first-harmonic cosine of the
 * DOF at amp), Omega -> 0; K_eff phi = w^2 M phi.  Fills phi
 * (ndof, scaled to phi[dof] = 1) and *w.  Returns CONT_OK, ISO_EPARAM (no
 * positive stiffness, phi[dof] = 0) or an error. */
static int
bb_mode (bb_ctx *c, size_t mode, double amp, double phi[], double *w,
         char *msg, size_t len)
{
  size_t nd = c->ndof, i, l, ic = hb_plan_index (c->hp, 1, HB_COS, 0);
  gsl_matrix *A = gsl_matrix_alloc (nd, nd), *B = gsl_matrix_alloc (nd, nd);
  gsl_matrix *V = gsl_matrix_alloc (nd, nd);
  gsl_vector *e = gsl_vector_alloc (nd);
  gsl_eigen_gensymmv_workspace *ws = gsl_eigen_gensymmv_alloc (nd);
  double *x0 = calloc (c->n, sizeof *x0);
  int st = CONT_ENOMEM;
  if (!A || !B || !V || !e || !ws || !x0)
    goto out;
  x0[c->ia] = amp;
  c->p[0] = BB_W_REST;
  st = hb_model_jacobian (c->hm, x0, c->p, 0, c->J, NULL);
  if (st != 0)
    {
      snprintf (msg, len, "no Jacobian at rest: %s", iso_strerror (st));
      st = st < 0 ? st : CONT_EMODEL;
      goto out;
    }
  for (i = 0; i < nd; i++)
    for (l = 0; l < nd; l++)
      {
        /* cos block of harmonic 1: K_eff - Omega^2 M */
        gsl_matrix_set (A, i, l, 0.5 * (c->J[(ic + i) * c->n + ic + l]
                                        + c->J[(ic + l) * c->n + ic + i])
                                     + BB_W_REST * BB_W_REST
                                           * c->M[i * nd + l]);
        gsl_matrix_set (B, i, l, c->M[i * nd + l]);
      }
  st = CONT_EGSL;
  if (gsl_eigen_gensymmv (A, B, e, V, ws) != GSL_SUCCESS)
    goto out;
  gsl_eigen_gensymmv_sort (e, V, GSL_EIGEN_SORT_VAL_ASC);
  st = ISO_EPARAM;
  if (!(gsl_vector_get (e, mode - 1) > 0)
      || gsl_matrix_get (V, c->dof, mode - 1) == 0.0)
    {
      snprintf (msg, len, "mode %zu has no positive stiffness at rest, or "
                "does not move DOF %zu: no backbone from it", mode, c->dof);
      goto out;
    }
  *w = sqrt (gsl_vector_get (e, mode - 1));
  for (i = 0; i < nd; i++)
    phi[i] = gsl_matrix_get (V, i, mode - 1)
             / gsl_matrix_get (V, c->dof, mode - 1);
  st = CONT_OK;
out:
  gsl_matrix_free (A);
  gsl_matrix_free (B);
  gsl_matrix_free (V);
  gsl_vector_free (e);
  if (ws)
    gsl_eigen_gensymmv_free (ws);
  free (x0);
  return st;
}

/* The free system's HB model and the context.  Returns CONT_OK or why. */
static int
bb_open (bb_ctx *c, const iso_model *m, const iso_backbone_params *P)
{
  hb_system sys = *iso_model_system (m);
  const iso_model_type *T = iso_model_type_of (m);
  size_t nt = P->nt;
  unsigned fl = P->flags < 0 ? iso_model_flags (m) : (unsigned) P->flags;
  int st = CONT_OK;
  sys.excite = NULL; /* the free oscillation */
  if (nt == 0)
    {
      nt = 16;
      while (nt < 4 * P->nh + 1)
        nt *= 2;
      if (nt < T->default_nt_min)
        nt = T->default_nt_min;
    }
  c->hm = hb_model_alloc (&sys, P->nh, nt, fl, &st);
  if (c->hm == NULL)
    return st;
  c->hp = hb_model_plan (c->hm);
  c->n = hb_plan_size (c->hp);
  c->ndof = sys.ndof;
  c->np = iso_model_np (m);
  c->dof = P->dof;
  c->ia = hb_plan_index (c->hp, 1, HB_COS, P->dof);
  c->ib = hb_plan_index (c->hp, 1, HB_SIN, P->dof);
  c->M = calloc (3 * c->ndof * c->ndof, sizeof *c->M);
  c->p = calloc (c->np, sizeof *c->p);
  c->J = calloc (c->n * c->n, sizeof *c->J);
  c->dRdw = calloc (c->n, sizeof *c->dRdw);
  c->N = calloc (c->n, sizeof *c->N);
  if (!c->M || !c->p || !c->J || !c->dRdw || !c->N)
    return CONT_ENOMEM;
  c->C = c->M + c->ndof * c->ndof;
  c->K = c->C + c->ndof * c->ndof;
  memcpy (c->p, iso_model_p (m), c->np * sizeof *c->p);
  c->p[0] = 1.0;
  st = sys.mck (c->ndof, c->np, c->p, c->M, c->C, c->K, sys.params);
  return st == 0 ? CONT_OK : CONT_EMODEL;
}

static void
bb_close (bb_ctx *c)
{
  hb_model_free (c->hm);
  free (c->M);
  free (c->p);
  free (c->J);
  free (c->dRdw);
  free (c->N);
}

/* Appends the stepper's point.  Returns 0 or -1 (no memory). */
static int
bb_record (bb_ctx *c, const cont_stepper *s, iso_backbone_result *r,
           size_t *cap, double norm, double *q)
{
  const double *z = cont_stepper_x (s);
  size_t k = r->npoints, j, nt = hb_plan_nt (c->hp);
  double xm = 0;
  if (k == *cap)
    {
      size_t nc = *cap ? 2 * *cap : 256;
      double **f[6] = { &r->Omega, &r->amp, &r->A1, &r->xmax, &r->xi,
                        &r->damping_ratio };
      for (j = 0; j < 6; j++)
        {
          double *a = realloc (*f[j], nc * sizeof **f[j]);
          if (a == NULL)
            return -1;
          *f[j] = a;
        }
      *cap = nc;
    }
  hb_to_time (c->hp, z, q, NULL);
  for (j = 0; j < nt; j++)
    xm = fmax (xm, fabs (q[j * c->ndof + c->dof]));
  r->Omega[k] = z[c->n];
  r->amp[k] = hypot (z[c->ia], z[c->ib]);
  r->A1[k] = r->amp[k] / norm;
  r->xmax[k] = xm / norm;
  r->xi[k] = z[c->n + 1];
  r->damping_ratio[k] = z[c->n + 1] / (2.0 * z[c->n]);
  r->npoints++;
  return 0;
}

/* The start z at a0 on the mode: X = a0 phi cos, Omega = w, xi from the
 * modal viscous damping phi^T C phi / phi^T M phi. */
static void
bb_guess (const bb_ctx *c, const double phi[], double w, double a0,
          double z[])
{
  size_t i, l, nd = c->ndof;
  double pc = 0, pm = 0;
  memset (z, 0, (c->n + 2) * sizeof *z);
  for (i = 0; i < nd; i++)
    {
      z[hb_plan_index (c->hp, 1, HB_COS, i)] = a0 * phi[i];
      for (l = 0; l < nd; l++)
        {
          pc += phi[i] * c->C[i * nd + l] * phi[l];
          pm += phi[i] * c->M[i * nd + l] * phi[l];
        }
    }
  z[c->n] = w;
  z[c->n + 1] = pm > 0 ? pc / pm : 0.0;
}

/* Steps from the start to a1; points into r.  Returns the status. */
static int
bb_trace (bb_ctx *c, const iso_backbone_params *P, double norm,
          const double phi[], iso_backbone_result *r)
{
  cont_model cm;
  cont_params cp = P->cont;
  cont_stepper *s;
  double *z = calloc (c->n + 2 + c->np + 1 + hb_plan_nt (c->hp) * c->ndof,
                      sizeof *z);
  double *pe = z + c->n + 2, *q = pe + c->np + 1;
  size_t cap = 0;
  int st;
  if (z == NULL)
    return CONT_ENOMEM;
  memset (&cm, 0, sizeof cm);
  cm.n = c->n + 2;
  cm.np = c->np + 1;
  cm.residual = bb_residual;
  cm.jacobian = bb_jacobian;
  cm.params = c;
  cp.ip = c->np;
  cp.lambda_min = P->a0 * (1 - 1e-9);
  cp.lambda_max = P->a1;
  cp.lambda_scale = 1.0;
  cp.detect = 0;
  cp.stability = 0;
  memcpy (pe, c->p, c->np * sizeof *pe);
  pe[c->np] = P->a0;
  bb_guess (c, phi, r->omega_lin, P->a0, z);
  s = cont_stepper_alloc (&cm, &cp, &st);
  if (s == NULL)
    {
      free (z);
      return st;
    }
  st = cont_stepper_init (s, z, pe, +1);
  if (st != CONT_OK)
    snprintf (r->message, sizeof r->message, "no free oscillation at "
              "amplitude %g on mode %zu: %s (%s)", P->a0, P->mode,
              iso_strerror (st), cont_stepper_errmsg (s));
  else if (bb_record (c, s, r, &cap, norm, q) != 0)
    st = CONT_ENOMEM;
  while (st == CONT_OK)
    {
      int k = cont_step (s);
      if (k == CONT_DONE)
        {
          if (cont_stepper_lambda (s) < P->a1 * (1 - 1e-9))
            {
              st = CONT_EMAXITER;
              snprintf (r->message, sizeof r->message, "stopped at "
                        "amplitude %g before %g (point budget, or the "
                        "branch turned back)", cont_stepper_lambda (s),
                        P->a1);
            }
          break;
        }
      if (k < 0)
        {
          st = k;
          snprintf (r->message, sizeof r->message, "continuation stopped at "
                    "amplitude %.8g: %s (%s)", cont_stepper_lambda (s),
                    iso_strerror (k), cont_stepper_errmsg (s));
        }
      else if ((k == CONT_POINT || k == CONT_EVENT)
               && bb_record (c, s, r, &cap, norm, q) != 0)
        st = CONT_ENOMEM;
    }
  r->nfev = cont_stepper_nfev (s);
  r->njev = cont_stepper_njev (s);
  cont_stepper_free (s);
  free (z);
  return st;
}

int
iso_backbone_run (const iso_model *m, const iso_backbone_params *par,
                  iso_backbone_result **res)
{
  iso_backbone_params P = par ? *par : iso_backbone_params_default ();
  iso_backbone_result *r;
  bb_ctx c;
  struct timespec t0, t1;
  double *phi = NULL, norm = 1.0;
  size_t iz;
  int st;
  if (res == NULL)
    return CONT_EINVAL;
  *res = NULL;
  if (m == NULL || iso_model_system (m) == NULL || P.nh == 0 || P.mode == 0
      || P.mode > iso_model_system (m)->ndof
      || P.dof >= iso_model_system (m)->ndof || !(P.a0 > 0)
      || !(P.a1 > P.a0) || !isfinite (P.a1))
    return CONT_EINVAL;
  r = calloc (1, sizeof *r);
  if (r == NULL)
    return CONT_ENOMEM;
  *res = r;
  clock_gettime (CLOCK_MONOTONIC, &t0);
  memset (&c, 0, sizeof c);
  st = bb_open (&c, m, &P);
  iz = iso_model_pindex (m, "Zhat");
  if (iso_model_type_of (m)->base_excited && iz != (size_t) -1
      && iso_model_p (m)[iz] > 0)
    norm = iso_model_p (m)[iz];
  if (st == CONT_OK && (phi = calloc (c.ndof, sizeof *phi)) == NULL)
    st = CONT_ENOMEM;
  if (st == CONT_OK)
    st = bb_mode (&c, P.mode, 0.0, phi, &r->omega_lin, r->message,
                  sizeof r->message);
  if (st == ISO_EPARAM)
    {
      /* no stiffness at rest (an exact QZS spring): the linearisation at
       * the first amplitude starts the branch */
      st = bb_mode (&c, P.mode, P.a0, phi, &r->omega_lin, r->message,
                    sizeof r->message);
      if (st == CONT_OK)
        r->message[0] = '\0';
    }
  if (st == CONT_OK)
    st = bb_trace (&c, &P, norm, phi, r);
  if (st != CONT_OK && r->message[0] == '\0')
    snprintf (r->message, sizeof r->message, "%s", iso_strerror (st));
  r->status = st;
  bb_close (&c);
  free (phi);
  clock_gettime (CLOCK_MONOTONIC, &t1);
  r->time_s = (double) (t1.tv_sec - t0.tv_sec)
              + 1e-9 * (double) (t1.tv_nsec - t0.tv_nsec);
  return st;
}
