/* tests/t_map_sweep.c -- parallel parameter sweeps:
 * identical results for 1 and 2 OpenMP threads, the physical-parameter
 * (rebuild) path against the group path, and a cell against the
 * closed-form single-harmonic Duffing peak of doc/validation.md.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "iso_map.h"
#include "tap.h"

static iso_sweep_result *
run (const char *name, size_t nv, const double *v, const char *name2,
     size_t nv2, const double *v2, int threads, size_t nh, int *st)
{
  static const char *const base[] = { "zeta=0.01", "beta=1", "F=0.1" };
  const char *names[2];
  size_t nvals[2];
  const double *vals[2];
  iso_sweep_spec sp;
  iso_sweep_result *r = NULL;
  iso_frf_params par = iso_frf_params_default ();
  char err[256];
  names[0] = name;
  nvals[0] = nv;
  vals[0] = v;
  names[1] = name2;
  nvals[1] = nv2;
  vals[1] = v2;
  memset (&sp, 0, sizeof sp);
  sp.model = "duffing";
  sp.nset = 3;
  sp.set_args = base;
  sp.nparams = name2 ? 2 : 1;
  sp.names = names;
  sp.nvalues = nvals;
  sp.values = vals;
  sp.threads = threads;
  par.nh = nh;
  *st = iso_sweep_alloc (&sp, &r, err, sizeof err);
  if (*st != CONT_OK)
    {
      tap_diag ("alloc: %s", err);
      return NULL;
    }
  *st = iso_sweep_cells (&sp, &par, r, 0, 1, NULL, NULL);
  return r;
}

int
main (void)
{
  static const double zeta[3] = { 0.01, 0.02, 0.05 };
  static const double F[3] = { 0.05, 0.1, 0.15 };
  static const double beta[2] = { 0.5, 1.0 };
  iso_sweep_result *r1, *r2, *rg, *rp;
  int st1, st2, st, same = 1;
  size_t i;
  double b1[32], b2[32];

  r1 = run ("zeta", 3, zeta, "F", 3, F, 1, 3, &st1);
  r2 = run ("zeta", 3, zeta, "F", 3, F, 2, 3, &st2);
  tap_ok (r1 && r2 && st1 == CONT_OK && st2 == CONT_OK,
          "duffing zeta x F sweep (H = 3) on 1 and 2 threads");
  for (i = 0; r1 && r2 && i < r1->ncells; i++)
    {
      iso_sweep_pack (r1, i, b1);
      iso_sweep_pack (r2, i, b2);
      if (memcmp (b1, b2, iso_sweep_packsize () * sizeof b1[0]) != 0)
        same = 0;
    }
  tap_ok (r1 && r2 && same && r2->threads == 2,
          "1 and 2 threads: identical cells (bitwise)");
  tap_ok (r1 && fabs (r1->values[1 * 2 + 0] - 0.01) < 1e-15
              && fabs (r1->values[1 * 2 + 1] - 0.1) < 1e-15,
          "cell order: last parameter fastest");
  iso_sweep_free (r1);
  iso_sweep_free (r2);

  /* single harmonic, zeta = 0.01, F = 0.1: closed-form peak (doc/validation.md) */
  r1 = run ("zeta", 1, zeta, "F", 1, F + 1, 2, 1, &st);
  tap_ok (r1 && st == CONT_OK && r1->cells[0].exact,
          "H = 1 cell: peak located");
  if (r1)
    {
      tap_close (r1->cells[0].Tmax, 2.2683160298, 1e-8,
                 "H = 1 cell: peak %.10f vs closed form 2.2683160298",
                 r1->cells[0].Tmax);
      tap_close (r1->cells[0].Omega, 2.2042557040, 1e-7,
                 "H = 1 cell: at Omega %.10f vs 2.2042557040",
                 r1->cells[0].Omega);
      tap_ok (r1->cells[0].nfolds == 2, "H = 1 cell: two folds");
    }
  iso_sweep_free (r1);

  /* physical parameter (model rebuilt per cell) vs group (p vector) */
  rg = run ("beta", 2, beta, NULL, 0, NULL, 2, 1, &st1);
  rp = run ("k3", 2, beta, NULL, 0, NULL, 2, 1, &st2);
  tap_ok (rg && rp && st1 == CONT_OK && st2 == CONT_OK,
          "sweeps over beta (group) and k3 (physical, m = k = 1)");
  if (rg && rp)
    for (i = 0; i < 2; i++)
      tap_close (rp->cells[i].Tmax, rg->cells[i].Tmax,
                 1e-12 * rg->cells[i].Tmax,
                 "k3 = %g: same peak as beta = %g (%.10f)", beta[i], beta[i],
                 rp->cells[i].Tmax);
  iso_sweep_free (rg);
  iso_sweep_free (rp);

  rg = run ("nosuch", 2, beta, NULL, 0, NULL, 1, 1, &st);
  tap_ok (rg == NULL && st == ISO_EUNKNOWN, "unknown parameter: ISO_EUNKNOWN");

  /* the cell subsets of the *_cells functions (and of MPI ranks) */
  tap_ok (iso_map_cells_count (10, 3, 4) == 2
              && iso_map_cell_index (3, 4, 1) == 7
              && iso_map_cells_count (10, 0, 0) == 10
              && iso_map_cell_index (2, 0, 5) == 7
              && iso_map_cells_count (5, 5, 1) == 0,
          "cell subsets: count and index of first, first + stride, ...");
  r1 = run ("zeta", 2, zeta, NULL, 0, NULL, 2, 1, &st);
  tap_ok (r1 && st == CONT_OK && iso_sweep_message (r1)[0] == '\0'
              && iso_sweep_message (NULL)[0] != '\0',
          "iso_sweep_message: \"\" after a complete sweep");
  iso_sweep_free (r1);
  return tap_done ();
}
