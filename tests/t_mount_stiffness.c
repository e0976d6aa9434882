/* tests/t_mount_stiffness.c -- six-DOF mount: K is
 * symmetric positive semi-definite, equals sum T_i^T k_i T_i built here by
 * an independent routine (cross products and the elastic energy of each
 * spring), and its frequencies are invariant under a rigid rotation of
 * the whole layout (rotation built by Rodrigues' formula, not by the
 * library). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif

static void
cross (const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* V(q) = 1/2 sum_i sum_axes k_ia (p_ia . (t + theta x a_i))^2, so
 * K_jl = sum_i sum_a k_ia (p_ia . d_i(e_j)) (p_ia . d_i(e_l)). */
static void
independent_K (const iso_mount *m, int hyst, double K[36])
{
  size_t i;
  int j, l, ax;
  memset (K, 0, 36 * sizeof (double));
  for (i = 0; i < m->niso; i++)
    {
      const iso_mount_isolator *s = &m->iso[i];
      double g[6][3]; /* projections p_a . d(e_j) */
      for (j = 0; j < 6; j++)
        {
          double t[3] = { 0, 0, 0 }, th[3] = { 0, 0, 0 }, d[3];
          if (j < 3)
            t[j] = 1;
          else
            th[j - 3] = 1;
          cross (th, s->pos, d);
          d[0] += t[0];
          d[1] += t[1];
          d[2] += t[2];
          for (ax = 0; ax < 3; ax++)
            g[j][ax] = s->R[ax] * d[0] + s->R[3 + ax] * d[1]
                       + s->R[6 + ax] * d[2];
        }
      for (j = 0; j < 6; j++)
        for (l = 0; l < 6; l++)
          for (ax = 0; ax < 3; ax++)
            K[6 * j + l] += s->k[ax] * (hyst ? s->eta[ax] : 1.0) * g[j][ax]
                            * g[l][ax];
    }
}

/* Rodrigues: rotation by angle th about unit axis n. */
static void
rodrigues (const double n[3], double th, double Q[9])
{
  double c = cos (th), s = sin (th), v = 1 - c;
  Q[0] = c + n[0] * n[0] * v;
  Q[1] = n[0] * n[1] * v - n[2] * s;
  Q[2] = n[0] * n[2] * v + n[1] * s;
  Q[3] = n[1] * n[0] * v + n[2] * s;
  Q[4] = c + n[1] * n[1] * v;
  Q[5] = n[1] * n[2] * v - n[0] * s;
  Q[6] = n[2] * n[0] * v - n[1] * s;
  Q[7] = n[2] * n[1] * v + n[0] * s;
  Q[8] = c + n[2] * n[2] * v;
}

static void
matmul3 (const double A[9], const double B[9], double C[9])
{
  int i, j, l;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      {
        double s = 0;
        for (l = 0; l < 3; l++)
          s += A[3 * i + l] * B[3 * l + j];
        C[3 * i + j] = s;
      }
}

/* Rotate body, mounts and axes together by Q. */
static void
rotate_layout (iso_mount *m, const double Q[9])
{
  /* J' = Q J Q^T, J = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]] */
  double *In = m->inertia, J[9], T[9], Jr[9], Qt[9];
  size_t i;
  int r, c;
  J[0] = In[0];
  J[4] = In[1];
  J[8] = In[2];
  J[1] = J[3] = -In[3];
  J[5] = J[7] = -In[4];
  J[2] = J[6] = -In[5];
  for (r = 0; r < 3; r++)
    for (c = 0; c < 3; c++)
      Qt[3 * r + c] = Q[3 * c + r];
  matmul3 (Q, J, T);
  matmul3 (T, Qt, Jr);
  In[0] = Jr[0];
  In[1] = Jr[4];
  In[2] = Jr[8];
  In[3] = -Jr[1];
  In[4] = -Jr[5];
  In[5] = -Jr[2];
  for (i = 0; i < m->niso; i++)
    {
      double p[3], R2[9];
      for (r = 0; r < 3; r++)
        p[r] = Q[3 * r] * m->iso[i].pos[0] + Q[3 * r + 1] * m->iso[i].pos[1]
               + Q[3 * r + 2] * m->iso[i].pos[2];
      memcpy (m->iso[i].pos, p, sizeof p);
      matmul3 (Q, m->iso[i].R, R2);
      memcpy (m->iso[i].R, R2, sizeof R2);
    }
}

int
main (void)
{
  static const char *const files[2] = { "thesis_table2.json",
                                        "imu_4mount.json" };
  int fi;
  for (fi = 0; fi < 2; fi++)
    {
      char path[512], err[512];
      iso_mount *m = NULL, *rot;
      iso_mount_modal r0, r1;
      double K[36], H[36], Ki[36], Hi[36], w[6], A[36], Q[9];
      double n[3] = { 0.36, -0.48, 0.8 };
      double asym = 0, dk = 0, dh = 0, kmax = 0;
      int i, j, st;
      snprintf (path, sizeof path, "%s/%s", MOUNT_EXAMPLES, files[fi]);
      st = iso_mount_read_file (path, &m, err, sizeof err);
      if (!tap_ok (st == CONT_OK, "%s: read", files[fi]))
        {
          tap_diag ("%s", err);
          continue;
        }
      iso_mount_stiffness (m, -1, K, H);
      for (i = 0; i < 36; i++)
        kmax = fmax (kmax, fabs (K[i]));
      for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++)
          asym = fmax (asym, fabs (K[6 * i + j] - K[6 * j + i]));
      tap_close (asym / kmax, 0, 1e-15, "%s: K symmetric", files[fi]);
      memcpy (A, K, sizeof A);
      st = LAPACKE_dsyev (LAPACK_ROW_MAJOR, 'N', 'U', 6, A, 6, w);
      tap_ok (st == 0 && w[0] >= -1e-12 * w[5],
              "%s: K positive semi-definite (min eig %.3g, max %.3g)",
              files[fi], w[0], w[5]);
      independent_K (m, 0, Ki);
      independent_K (m, 1, Hi);
      for (i = 0; i < 36; i++)
        {
          dk = fmax (dk, fabs (K[i] - Ki[i]));
          dh = fmax (dh, fabs (H[i] - Hi[i]));
        }
      tap_close (dk / kmax, 0, 1e-14,
                 "%s: K = sum T^T k T (independent energy routine)",
                 files[fi]);
      tap_close (dh / kmax, 0, 1e-14,
                 "%s: H = sum T^T (eta k) T (independent energy routine)",
                 files[fi]);
      /* rigid rotation of the whole layout */
      st = iso_mount_modal_solve (m, &r0);
      tap_ok (st == CONT_OK, "%s: modal", files[fi]);
      rot = iso_mount_clone (m);
      rodrigues (n, 0.7, Q);
      rotate_layout (rot, Q);
      st = iso_mount_validate (rot);
      tap_ok (st == CONT_OK, "%s: rotated layout valid", files[fi]);
      st = iso_mount_modal_solve (rot, &r1);
      for (j = 0; j < 6; j++)
        tap_close (r1.freq_hz[j], r0.freq_hz[j], 1e-10 * r0.freq_hz[j],
                   "%s: rotated layout, mode %d %.6f Hz", files[fi], j + 1,
                   r0.freq_hz[j]);
      /* the rotated model's K is the rotated K: K' = S K S^T,
       * S = diag(Q, Q) */
      {
        double K1[36], S[36], SK[36], d = 0;
        int l;
        memset (S, 0, sizeof S);
        for (i = 0; i < 3; i++)
          for (j = 0; j < 3; j++)
            S[6 * i + j] = S[6 * (i + 3) + j + 3] = Q[3 * i + j];
        iso_mount_stiffness (rot, -1, K1, NULL);
        for (i = 0; i < 6; i++)
          for (j = 0; j < 6; j++)
            {
              double s = 0;
              for (l = 0; l < 6; l++)
                s += S[6 * i + l] * K[6 * l + j];
              SK[6 * i + j] = s;
            }
        for (i = 0; i < 6; i++)
          for (j = 0; j < 6; j++)
            {
              double s = 0;
              for (l = 0; l < 6; l++)
                s += SK[6 * i + l] * S[6 * j + l];
              d = fmax (d, fabs (s - K1[6 * i + j]));
            }
        tap_close (d / kmax, 0, 1e-13, "%s: K(rotated) = S K S^T",
                   files[fi]);
      }
      iso_mount_free (rot);
      iso_mount_free (m);
    }
  /* orientation conventions: R = Rz(psi) Ry(theta) Rx(phi) vs Rodrigues */
  {
    double R[9], Rz[9], Ry[9], Rx[9], T[9], Rr[9], d = 0;
    double ez[3] = { 0, 0, 1 }, ey[3] = { 0, 1, 0 }, ex[3] = { 1, 0, 0 };
    int i;
    iso_mount_rotation_zyx (30, -25, 70, R);
    rodrigues (ez, 30 * M_PI / 180, Rz);
    rodrigues (ey, -25 * M_PI / 180, Ry);
    rodrigues (ex, 70 * M_PI / 180, Rx);
    matmul3 (Rz, Ry, T);
    matmul3 (T, Rx, Rr);
    for (i = 0; i < 9; i++)
      d = fmax (d, fabs (R[i] - Rr[i]));
    tap_close (d, 0, 1e-15, "zyx_deg = Rz(psi) Ry(theta) Rx(phi)");
  }
  return tap_done ();
}
