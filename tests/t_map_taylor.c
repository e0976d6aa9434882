/* tests/t_map_taylor.c -- Taylor-series validity maps: thesis Tables 3-2, 3-3, 3-4 (single harmonic), the analytic
 * threshold of the cubic model, and identical results for 1 and 2 OpenMP
 * threads.
 *
 * Part of isocont.  Licence: GPL (as GSL).
 *
 * References: the thesis tables (reference/000_..., lines ~1206-1240) with
 * the four corrected cells of doc/validation.md; the closed-form threshold
 * Zhat* = 2 xi / sqrt(3 gamma delta / 8) (doc/methods.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include "iso_map.h"
#include "tap.h"

#define UNB (-1.0)  /* thesis "> 100": must come out unbounded  */
#define ZERO (-2.0) /* thesis "~0": must be below 0.05 %         */

typedef struct
{
  int order;
  size_t nz;
  double zhat[5];
  /* [iz][ixi]; a value > 0 is a printed number with 'dec' decimals */
  double E[5][4];
  int dec[5][4];
  /* 1 where doc/validation.md corrects the value (compare to 10 %) */
  int corrected[5][4];
} thesis_table;

static const double xis[4] = { 0.015, 0.017, 0.02, 0.022 };

static const thesis_table tables[3] = {
  { 3, 4, { 0.030, 0.034, 0.036, 0.040 },
    { { 0.0560, 0.0036, ZERO, ZERO },
      { 5.548, 0.071, 0.001, ZERO },
      { UNB, 0.287, 0.009, ZERO },
      { UNB, UNB, 0.1, 0.014 } },
    { { 4, 4, 0, 0 }, { 3, 3, 3, 0 }, { 0, 3, 3, 0 }, { 0, 0, 1, 3 } },
    { { 1, 1, 0, 0 }, { 0 }, { 0 }, { 0 } } },
  { 5, 5, { 0.030, 0.035, 0.040, 0.060, 0.080 },
    { { ZERO, ZERO, ZERO, ZERO },
      { 1.27, ZERO, ZERO, ZERO },
      { 15.37, 2.18, ZERO, ZERO },
      { 46.69, 38.59, 26.07, 17.51 },
      { 61.15, 55.41, 46.57, 40.52 } },
    { { 0 }, { 2, 0, 0, 0 }, { 2, 2, 0, 0 }, { 2, 2, 2, 2 }, { 2, 2, 2, 2 } },
    { { 0 } } },
  { 7, 5, { 0.030, 0.035, 0.043, 0.045, 0.055 },
    { { ZERO, ZERO, ZERO, ZERO },
      { 0.0472, ZERO, ZERO, ZERO },
      { UNB, 4.87, ZERO, ZERO },
      { UNB, UNB, 0.0002, ZERO },
      { UNB, UNB, UNB, 3.25 } },
    { { 0 }, { 4, 0, 0, 0 }, { 0, 2, 0, 0 }, { 0, 0, 4, 0 }, { 0, 0, 0, 2 } },
    { { 0 }, { 1, 0, 0, 0 }, { 0 }, { 0, 0, 1, 0 }, { 0 } } },
};

/* Tolerance for a printed number: two units of its last digit (the thesis
 * mixes rounding and truncation, and its peaks come from a continuation of
 * finite resolution; measured worst case: 1.8 units, Table 3-2 5.548). */
static double
printed_tol (int dec)
{
  return 2.0 * pow (10.0, -dec);
}

static void
check_table (const thesis_table *T, double *seconds)
{
  iso_map_taylor_spec sp;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_result *r = NULL;
  char err[256];
  int st, ok_all = 1;
  size_t iz, ix;
  memset (&sp, 0, sizeof sp);
  sp.model = "qzs";
  sp.norders = 1;
  sp.orders = &T->order;
  sp.nxi = 4;
  sp.xi = xis;
  sp.nzhat = T->nz;
  sp.zhat = T->zhat;
  st = iso_map_taylor (&sp, &par, NULL, NULL, &r, err, sizeof err);
  tap_ok (st == CONT_OK && r != NULL, "order %d table computed (%s)", T->order,
          st == CONT_OK ? "ok" : r ? iso_map_taylor_message (r) : err);
  if (r == NULL)
    return;
  *seconds += r->time_s;
  for (iz = 0; iz < T->nz; iz++)
    for (ix = 0; ix < 4; ix++)
      {
        const iso_map_cell *c = &r->cells[ix * T->nz + iz];
        double want = T->E[iz][ix], got = c->E[0];
        int ok;
        if (fabs (c->xi - xis[ix]) > 1e-15 || fabs (c->Zhat - T->zhat[iz]) > 1e-15)
          ok_all = 0;
        if (want == UNB)
          ok = tap_ok (c->order[0].unbounded && c->order[0].status == CONT_OK,
                       "order %d, xi %.3f, Zhat %.3f: unbounded (thesis > 100)",
                       T->order, xis[ix], T->zhat[iz]);
        else if (want == ZERO)
          ok = tap_ok (isfinite (got) && got < 0.05,
                       "order %d, xi %.3f, Zhat %.3f: E = %.2e < 0.05 (thesis ~0)",
                       T->order, xis[ix], T->zhat[iz], got);
        else if (T->corrected[iz][ix])
          ok = tap_close (got, want, 0.1 * want,
                          "order %d, xi %.3f, Zhat %.3f: E = %.4f vs doc/validation.md "
                          "corrected %g (10 %%)",
                          T->order, xis[ix], T->zhat[iz], got, want);
        else
          ok = tap_close (got, want, printed_tol (T->dec[iz][ix]),
                          "order %d, xi %.3f, Zhat %.3f: E = %.5f vs thesis %g",
                          T->order, xis[ix], T->zhat[iz], got, want);
        if (!ok)
          tap_diag ("exact Tmax %.10g at %.6g (%d), taylor Tmax %.10g at %.6g "
                    "(exact %d unbounded %d status %d)",
                    c->exact.Tmax, c->exact.Omega, c->exact.exact,
                    c->order[0].Tmax, c->order[0].Omega, c->order[0].exact,
                    c->order[0].unbounded, c->order[0].status);
      }
  tap_ok (ok_all, "order %d: cell layout (Zhat fastest, then xi)", T->order);
  iso_map_taylor_free (r);
}

/* Bounded/unbounded classification of the cubic model at one Zhat. */
static int
cubic_unbounded (double xi, double zhat, int *status)
{
  static const int three = 3;
  iso_map_taylor_spec sp;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_result *r = NULL;
  char err[256];
  int u;
  memset (&sp, 0, sizeof sp);
  sp.norders = 1;
  sp.orders = &three;
  sp.nxi = 1;
  sp.xi = &xi;
  sp.nzhat = 1;
  sp.zhat = &zhat;
  sp.threads = 1;
  *status = iso_map_taylor (&sp, &par, NULL, NULL, &r, err, sizeof err);
  u = r ? r->cells[0].order[0].unbounded : -1;
  iso_map_taylor_free (r);
  return u;
}

static void
check_threshold (double xi)
{
  double zs = iso_map_cubic_threshold (2.0, 1.0, xi);
  double lo = 0.98 * zs, hi = 1.02 * zs;
  int st, ulo, uhi, it, bad = 0;
  ulo = cubic_unbounded (xi, lo, &st);
  bad |= (st != CONT_OK);
  uhi = cubic_unbounded (xi, hi, &st);
  bad |= (st != CONT_OK);
  tap_ok (ulo == 0 && uhi == 1 && !bad,
          "cubic, xi %.3f: bounded at 0.98 Zhat*, unbounded at 1.02 Zhat*",
          xi);
  for (it = 0; it < 18; it++)
    {
      double mid = 0.5 * (lo + hi);
      int u = cubic_unbounded (xi, mid, &st);
      bad |= (st != CONT_OK || u < 0);
      if (u == 1)
        hi = mid;
      else
        lo = mid;
    }
  tap_close (0.5 * (lo + hi) / zs, 1.0, 1e-4,
             "cubic, xi %.3f: transition at Zhat = %.8f vs Zhat* = %.8f "
             "(rel. 1e-4)",
             xi, 0.5 * (lo + hi), zs);
  tap_ok (!bad, "cubic, xi %.3f: all bisection traces succeeded", xi);
}

static void
check_threads (void)
{
  static const int orders[3] = { 3, 5, 7 };
  static const double zh[3] = { 0.033, 0.041, 0.05 }, xv[2] = { 0.016, 0.021 };
  iso_map_taylor_spec sp;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_result *r1 = NULL, *r2 = NULL;
  char err[256];
  int st1, st2, same = 1;
  size_t i, np;
  memset (&sp, 0, sizeof sp);
  sp.norders = 3;
  sp.orders = orders;
  sp.nxi = 2;
  sp.xi = xv;
  sp.nzhat = 3;
  sp.zhat = zh;
  sp.threads = 1;
  st1 = iso_map_taylor (&sp, &par, NULL, NULL, &r1, err, sizeof err);
  sp.threads = 2;
  st2 = iso_map_taylor (&sp, &par, NULL, NULL, &r2, err, sizeof err);
  tap_ok (st1 == CONT_OK && st2 == CONT_OK, "thread test maps computed");
  if (r1 && r2)
    {
      double b1[64], b2[64];
      np = iso_map_taylor_packsize (r1);
      for (i = 0; i < r1->ncells && np <= 64; i++)
        {
          iso_map_taylor_pack (r1, i, b1);
          iso_map_taylor_pack (r2, i, b2);
          if (memcmp (b1, b2, np * sizeof b1[0]) != 0)
            same = 0;
        }
      tap_ok (same && np <= 64,
              "1 and 2 threads: identical cells (bitwise, %zu cells, %d "
              "threads used)",
              r1->ncells, r2->threads);
      /* pack / unpack round trip */
      iso_map_taylor_pack (r1, 1, b1);
      iso_map_taylor_unpack (r2, 0, b1);
      iso_map_taylor_pack (r2, 0, b2);
      tap_ok (memcmp (b1, b2, np * sizeof b1[0]) == 0,
              "pack/unpack round trip");
    }
  iso_map_taylor_free (r1);
  iso_map_taylor_free (r2);
}

static void
check_errors (void)
{
  static const int bad_order = 4, three = 3;
  iso_map_taylor_spec sp;
  iso_map_taylor_result *r = NULL;
  char err[256];
  int st;
  memset (&sp, 0, sizeof sp);
  sp.norders = 1;
  sp.orders = &bad_order;
  st = iso_map_taylor_alloc (&sp, &r, err, sizeof err);
  tap_ok (st != CONT_OK && r == NULL && strstr (err, "taylor") != NULL,
          "even Taylor order rejected (%s)", err);
  sp.orders = &three;
  sp.model = "no-such-model";
  st = iso_map_taylor_alloc (&sp, &r, err, sizeof err);
  tap_ok (st != CONT_OK && r == NULL, "unknown model rejected (%s)", err);
  sp.model = "duffing";
  st = iso_map_taylor_alloc (&sp, &r, err, sizeof err);
  tap_ok (st != CONT_OK && r == NULL, "model without taylor rejected (%s)",
          err);
  tap_ok (iso_map_tracer_alloc (NULL, NULL, &st) == NULL && st == CONT_EINVAL,
          "tracer without model: CONT_EINVAL");
}

/* Cells 1 and 3 of four are invalid (Zhat <= 0): on 1 and 2 threads the
 * map reports cell 1, the failure of lowest index, in its message. */
static void
check_first_error (void)
{
  static const int three = 3;
  static const double zh[4] = { 0.03, -0.01, 0.035, -0.02 };
  double xi = 0.02;
  iso_map_taylor_spec sp;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_result *r;
  char err[256] = "";
  int t, st;
  memset (&sp, 0, sizeof sp);
  sp.norders = 1;
  sp.orders = &three;
  sp.nxi = 1;
  sp.xi = &xi;
  sp.nzhat = 4;
  sp.zhat = zh;
  for (t = 1; t <= 2; t++)
    {
      r = NULL;
      sp.threads = t;
      st = iso_map_taylor (&sp, &par, NULL, NULL, &r, err, sizeof err);
      tap_ok (st == ISO_EPARAM && r != NULL && r->nfailed == 2
                  && strncmp (iso_map_taylor_message (r), "cell 1 ", 7) == 0
                  && err[0] == '\0',
              "%d thread(s): two failed cells, the message names cell 1 and "
              "stays in the result (%s)", t, r ? iso_map_taylor_message (r)
                                                : "no result");
      iso_map_taylor_free (r);
    }
  tap_ok (iso_map_taylor_message (NULL)[0] != '\0',
          "iso_map_taylor_message (NULL) is a message");
}

int
main (void)
{
  double secs = 0.0;
  int t;
  for (t = 0; t < 3; t++)
    check_table (&tables[t], &secs);
  tap_diag ("three thesis tables: %.3f s", secs);
  check_threshold (0.015);
  check_threshold (0.022);
  check_threads ();
  check_errors ();
  check_first_error ();
  return tap_done ();
}
