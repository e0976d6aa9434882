/* tests/t_mount_modal.c -- six-DOF mount: the thesis's
 * Table 2-4 natural frequencies of the Tables 2-1..2-3 system (file and
 * programmatic model), mass normalisation, eigen-residual, effective
 * masses, and the elastic centre of identical isotropic mounts (the
 * centroid of their positions, an independent closed form). */
#include <math.h>
#include <stdio.h>
#include <string.h>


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

static const double table24[6] = { 10.474, 11.401, 13.98252, 24.078,
                                   24.799, 25.080 };

static iso_mount *
thesis_model (void)
{
  static const double pos[4][3] = { { -0.1287, 0.1011, 0.0732 },
                                    { 0.1213, 0.1011, 0.0732 },
                                    { -0.1287, -0.0989, 0.0732 },
                                    { 0.1213, -0.0989, 0.0732 } };
  iso_mount *m = iso_mount_alloc (4, 0);
  size_t i;
  int a;
  m->mass = 62.1886;
  m->inertia[0] = 0.3483;
  m->inertia[1] = 0.4644;
  m->inertia[2] = 0.5319;
  m->inertia[3] = -0.0041;
  m->inertia[4] = 0.0054;
  m->inertia[5] = 0.0043;
  for (i = 0; i < 4; i++)
    for (a = 0; a < 3; a++)
      {
        m->iso[i].pos[a] = pos[i][a];
        m->iso[i].k[a] = 120000;
        m->iso[i].eta[a] = 0.1;
      }
  return m;
}

int
main (void)
{
  char err[512];
  iso_mount *m = NULL, *p;
  iso_mount_modal r, rp;
  double M[36], K[36];
  int st, j, i, d;

  st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &m, err,
                            sizeof err);
  if (!tap_ok (st == CONT_OK, "read examples/mount/thesis_table2.json"))
    {
      tap_diag ("%s", err);
      return tap_done ();
    }
  st = iso_mount_modal_solve (m, &r);
  tap_ok (st == CONT_OK, "modal solve");
  for (j = 0; j < 6; j++)
    tap_close (r.freq_hz[j], table24[j], 1e-4 * table24[j],
               "Table 2-4 mode %d: %.5f Hz (thesis %.5f, 0.01 %%)", j + 1,
               r.freq_hz[j], table24[j]);
  tap_close (r.freq_hz[2], sqrt (4 * 120000 / 62.1886) / (2 * M_PI),
             1e-9 * r.freq_hz[2],
             "mode 3 is the vertical sqrt(4k/m)/2pi (doc/errata.md)");

  p = thesis_model ();
  st = iso_mount_modal_solve (p, &rp);
  tap_ok (st == CONT_OK, "programmatic model solves");
  {
    double dmax = 0;
    for (j = 0; j < 6; j++)
      dmax = fmax (dmax, fabs (rp.freq_hz[j] - r.freq_hz[j]));
    tap_close (dmax, 0, 1e-12, "file and programmatic model agree");
  }

  /* mass normalisation and eigen-residual */
  iso_mount_mass (m, M);
  iso_mount_stiffness (m, -1, K, NULL);
  {
    double worst = 0, res = 0;
    for (i = 0; i < 6; i++)
      for (j = 0; j < 6; j++)
        {
          double s = 0;
          int l, q;
          for (l = 0; l < 6; l++)
            for (q = 0; q < 6; q++)
              s += r.phi[6 * l + i] * M[6 * l + q] * r.phi[6 * q + j];
          worst = fmax (worst, fabs (s - (i == j)));
        }
    tap_close (worst, 0, 1e-12, "Phi^T M Phi = I");
    for (j = 0; j < 6; j++)
      for (i = 0; i < 6; i++)
        {
          double s = 0;
          int l;
          for (l = 0; l < 6; l++)
            s += (K[6 * i + l] - r.omega[j] * r.omega[j] * M[6 * i + l])
                 * r.phi[6 * l + j];
          res = fmax (res, fabs (s) / (K[0] * 1e-2));
        }
    tap_close (res, 0, 1e-10, "K phi = w^2 M phi (scaled residual)");
  }
  for (d = 0; d < 6; d++)
    {
      double s = 0;
      for (j = 0; j < 6; j++)
        s += r.eff_mass[6 * j + d];
      tap_close (s, M[6 * d + d], 1e-10 * M[6 * d + d],
                 "effective masses of DOF %d sum to M[%d][%d]", d, d, d);
    }
  for (j = 0; j < 6; j++)
    tap_close (r.eta[j], 0.1, 1e-12, "modal loss factor of mode %d", j + 1);

  /* identical isotropic mounts: elastic centre = centroid of positions */
  {
    double c[3] = { 0, 0, 0 };
    size_t k;
    for (k = 0; k < 4; k++)
      for (i = 0; i < 3; i++)
        c[i] += 0.25 * m->iso[k].pos[i];
    for (i = 0; i < 3; i++)
      tap_close (r.elastic_centre[i], c[i], 1e-12,
                 "elastic centre[%d] = centroid %.4f m", i, c[i]);
    tap_close (r.coupling, 0, 1e-12, "no coupling about the elastic centre");
    tap_ok (r.coupling_cg > 0.1, "coupled about the C.G. (%.3f)",
            r.coupling_cg);
  }
  iso_mount_free (m);
  iso_mount_free (p);
  return tap_done ();
}
