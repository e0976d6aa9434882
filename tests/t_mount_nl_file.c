/* tests/t_mount_nl_file.c -- the mount file syntax of the
 * nonlinear six-DOF mount ("damping", "nonlinear", "frf"): backwards
 * compatibility, the example file, every element type with its tangent
 * stiffness (closed forms), the kinematic weights against T(a)^T n, and
 * errors naming source:line:col and the key. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "hb.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define BODY                                                                 \
  "{\"body\": {\"mass\": 10, \"inertia\": {\"Ixx\": 0.1, \"Iyy\": 0.2, "   \
  "\"Izz\": 0.3}},\n"

/* A file with every element type. */
static const char *all_kinds =
    BODY
    " \"isolators\": [\n"
    "  {\"name\": \"A\", \"position\": [0.1, 0.1, -0.05], \"stiffness\": "
    "[1000, 2000, 3000],\n"
    "   \"loss_factor\": [0.1, 0.2, 0.3], \"damping\": [1, 2, 3],\n"
    "   \"orientation\": {\"zyx_deg\": [30, 0, 0]},\n"
    "   \"nonlinear\": {\"P\": {\"type\": \"jenkins\", \"k\": 1500, \"fs\": "
    "2},\n"
    "                 \"Q\": {\"type\": \"polynomial_spring\", "
    "\"coefficients\": {\"1\": 2500, \"3\": 1e7}},\n"
    "                 \"R\": [{\"type\": \"hslds\", \"k\": 4000, \"a\": 0.02, "
    "\"gamma\": 0.5, \"delta\": 1.5},\n"
    "                       {\"type\": \"geometric_damper\", \"c\": 5, \"a\": "
    "0.02}]}},\n"
    "  {\"name\": \"B\", \"position\": [-0.1, 0.1, -0.05], \"stiffness\": "
    "3000,\n"
    "   \"nonlinear\": {\"R\": {\"type\": \"hslds_slider\", \"k\": 4000, "
    "\"a\": 0.02, \"gamma\": 0.5, \"delta\": 1.5, \"fs\": 3},\n"
    "                 \"P\": {\"type\": \"polynomial_damper\", "
    "\"coefficients\": {\"2\": 0.5}, \"signed\": true}}},\n"
    "  {\"name\": \"C\", \"position\": [0.1, -0.1, -0.05], \"stiffness\": "
    "3000,\n"
    "   \"nonlinear\": {\"R\": {\"type\": \"qzs\", \"k\": 4000, \"a\": 0.02, "
    "\"gamma\": 2, \"delta\": 1.5, \"taylor\": 3}}},\n"
    "  {\"name\": \"D\", \"position\": [-0.1, -0.1, -0.05], \"stiffness\": "
    "3000}],\n"
    " \"points\": [{\"name\": \"top\", \"position\": [0, 0, 0.2]}],\n"
    " \"frf\": {\"base_axis\": \"x\", \"base_amplitude\": 0.001, \"form\": "
    "\"cos\", \"output\": {\"point\": \"top\", \"axis\": \"y\"},\n"
    "         \"normalise\": false, \"range\": [10, 100]}}\n";

/* Error cases: text with one fault, expected "line:col" and key. */
typedef struct
{
  const char *what;
  const char *text;
  const char *where; /* "<src>:L:C: key 'PATH'" prefix expected */
} err_case;

#define ISO1 "  {\"name\": \"A\", \"position\": [0, 0, 0], \"stiffness\": 1000,\n"
/* a mount with rotational stiffness (4 isolators on line 3), then the
 * fourth isolator's keys on line 4 */
#define ISO4                                                                 \
  "  {\"name\": \"A\", \"position\": [0.1, 0.1, 0], \"stiffness\": 1000}, "    \
  "{\"name\": \"B\", \"position\": [-0.1, 0.1, 0], \"stiffness\": 1000}, "     \
  "{\"name\": \"C\", \"position\": [0.1, -0.1, 0], \"stiffness\": 1000},\n"    \
  "  {\"name\": \"D\", \"position\": [-0.1, -0.1, 0], \"stiffness\": 1000,\n"

static const err_case errs[] = {
  { "unknown element type",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"R\": {\"type\": \"cubic\"}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:32: key 'isolators[0].nonlinear.R.type'" },
  { "delta <= 1",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"R\": {\"type\": \"hslds\", \"k\": 1, \"a\": 0.1, "
    "\"gamma\": 1,\n     \"delta\": 0.9}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:5:15: key 'isolators[0].nonlinear.R.delta'" },
  { "unknown key in an element",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"Q\": {\"type\": \"jenkins\", \"k\": 1, \"Fs\": "
    "1}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:51: key 'isolators[0].nonlinear.Q.Fs'" },
  { "unknown axis",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"Z\": {\"type\": \"jenkins\", \"k\": 1, \"fs\": "
    "1}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:18: key 'isolators[0].nonlinear.Z'" },
  { "bad power",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"P\": {\"type\": \"polynomial_spring\", "
    "\"coefficients\": {\"x\": 1}}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:70: key 'isolators[0].nonlinear.P.coefficients.x'" },
  { "negative damping",
    BODY " \"isolators\": [\n" ISO1 "   \"damping\": [1, -2, 0]}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:15: key 'isolators[0].damping'" },
  { "bistable slider",
    BODY " \"isolators\": [\n" ISO1
    "   \"nonlinear\": {\"R\": {\"type\": \"hslds_slider\", \"k\": 1, "
    "\"a\": 0.1, \"gamma\": 3, \"delta\": 2, \"fs\": 1}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:4:23: key 'isolators[0].nonlinear.R'" },
  { "missing frf",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}]}\n",
    "t:1:1: key 'frf'" },
  { "missing base amplitude",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}],\n"
    " \"frf\": {\"base_axis\": \"z\"}}\n",
    "t:6:9: key 'frf.base_amplitude'" },
  { "bad base axis",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}],\n"
    " \"frf\": {\"base_axis\": \"w\", \"base_amplitude\": 0.001}}\n",
    "t:6:23: key 'frf.base_axis'" },
  { "unknown output point",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}],\n"
    " \"frf\": {\"base_amplitude\": 0.001, \"output\": {\"point\": \"Q\"}}}\n",
    "t:6:55: key 'frf.output.point'" },
  { "unknown frf key",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}],\n"
    " \"frf\": {\"base_amplitude\": 0.001, \"amplitude\": 1}}\n",
    "t:6:35: key 'frf.amplitude'" },
  { "range_hz and range",
    BODY " \"isolators\": [\n" ISO4 "   \"damping\": 1}],\n"
    " \"frf\": {\"base_amplitude\": 0.001, \"range\": [1, 2], \"range_hz\": "
    "[1, 2]}}\n",
    "t:6:44: key 'frf.range'" },
  { "even power with odd harmonics (nsys_validate)",
    BODY " \"isolators\": [\n" ISO4
    "   \"nonlinear\": {\"Q\": {\"type\": \"polynomial_spring\", "
    "\"coefficients\": {\"1\": 1000, \"2\": 1}}}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001, \"harmonics\": \"odd\"}}\n",
    "t:5:23: key 'isolators[3].nonlinear.Q'" },
  { "frequency table",
    BODY " \"isolators\": [\n" ISO4
    "   \"table\": {\"freq_hz\": [1, 10], \"stiffness\": [1000, 2000]}}],\n"
    " \"frf\": {\"base_amplitude\": 0.001}}\n",
    "t:5:13: key 'isolators[3].table'" },
};

int
main (void)
{
  char err[600];
  iso_mount *m = NULL;
  nsys *S = NULL;
  int st;
  size_t i, j;


  /* 1. backwards compatibility: the linear example has no new data */
  st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &m, err,
                            sizeof err);
  if (tap_ok (st == CONT_OK, "linear example still reads"))
    {
      int none = 1;
      for (i = 0; i < m->niso; i++)
        for (j = 0; j < 3; j++)
          none &= m->iso[i].c[j] == 0 && m->iso[i].nl[j][0].kind == 0
                  && m->iso[i].k[j] == 120000;
      tap_ok (none, "no dampers, no elements, stiffness unchanged");
    }
  iso_mount_free (m);
  m = NULL;
  st = iso_mount_nsys_read_file (MOUNT_EXAMPLES "/thesis_table2.json", &S,
                                 err, sizeof err);
  tap_ok (st == ISO_EPARAM && strstr (err, "key 'frf'") != NULL,
          "the nonlinear reader wants an frf block (%s)", err);
  nsys_free (S);
  S = NULL;

  /* 2. the nonlinear example */
  st = iso_mount_read_file (MOUNT_EXAMPLES "/thesis_nonlinear.json", &m, err,
                            sizeof err);
  if (tap_ok (st == CONT_OK, "nonlinear example reads as a linear mount"))
    {
      double kt = 120000 * (1 + 0.7 * (1 - 2));
      int ok = 1;
      for (i = 0; i < m->niso; i++)
        ok &= m->iso[i].k[2] == kt && m->iso[i].k[0] == 120000
              && m->iso[i].c[2] == 40 && m->iso[i].c[0] == 0
              && m->iso[i].nl[2][0].kind == NSYS_HSLDS;
      tap_ok (ok, "vertical stiffness = HSLDS tangent k (1 + gamma (1 - "
              "delta)) = %g N/m for the linear analyses", kt);
    }
  iso_mount_free (m);
  m = NULL;
  st = iso_mount_nsys_read_file (MOUNT_EXAMPLES "/thesis_nonlinear.json", &S,
                                 err, sizeof err);
  if (tap_ok (st == CONT_OK && S, "nonlinear example builds an nsys"))
    {
      double e = 0;
      tap_ok (S->ndof == 6 && S->nelem == 4 && S->nparams == 1
                  && strcmp (S->param_names[0], "Z") == 0
                  && S->param_def[0] == 0.0005,
              "6 DOFs, 4 elements, parameter Z = 5e-4 m");
      tap_ok (S->K[6 * 2 + 2] == 0.0, "vertical spring replaced: K_zz = 0");
      tap_close (S->Hs[6 * 2 + 2], 4 * 0.05 * 36000, 1e-9,
                 "H_zz = 4 eta k_t (loss on the tangent)");
      tap_close (S->C[6 * 2 + 2], 160, 1e-12, "C_zz = 4 c");
      tap_close (S->range[0], 2 * M_PI * 3, 1e-12, "range_hz 3 -> rad/s");
      tap_ok (strcmp (S->out_name, "P.z") == 0 && S->normalise_base == 1
                  && S->base_form == NSYS_SIN,
              "output P.z, normalised, sin base");
      /* w of isolator 1's R axis: T(a)^T e_z = (0, 0, 1, a_y, -a_x, 0) */
      {
        const double a[3] = { -0.1287, 0.1011, 0.0732 };
        const double w[6] = { 0, 0, 1, a[1], -a[0], 0 };
        for (j = 0; j < 6; j++)
          e = fmax (e, fabs (S->elem[0].w[j] - w[j]));
        tap_close (e, 0, 1e-15, "element weights w = T(a)^T n");
        tap_ok (S->elem[0].wb == -1.0, "element base weight -n . e_z = -1");
      }
      /* output P: T(a_P)^T e_z */
      {
        const double a[3] = { 0.15, -0.05, 0.08 };
        const double w[6] = { 0, 0, 1, a[1], -a[0], 0 };
        e = 0;
        for (j = 0; j < 6; j++)
          e = fmax (e, fabs (S->w_out[j] - w[j]));
        tap_close (e, 0, 1e-15, "output weights T(a_P)^T e_z");
      }
    }
  nsys_free (S);
  S = NULL;

  /* 3. every element type */
  st = iso_mount_read_string (all_kinds, "all", &m, err, sizeof err);
  if (!tap_ok (st == CONT_OK, "file with every element type reads"))
    tap_diag ("%s", err);
  else
    {
      const iso_mount_isolator *A = &m->iso[0], *B = &m->iso[1],
                               *C = &m->iso[2];
      tap_close (A->k[0], 1500, 0, "jenkins tangent k (stuck)");
      tap_close (A->k[1], 2500, 0, "polynomial tangent: coefficient of r");
      tap_close (A->k[2], 4000 * (1 + 0.5 * (1 - 1.5)), 1e-12,
                 "hslds + geometric damper tangent k (1 + gamma (1 - "
                 "delta))");
      tap_close (B->k[2], 4000 * (1 + 0.5 * (1 - 1.5)), 1e-12,
                 "hslds_slider tangent");
      tap_close (B->k[0], 3000, 0, "a damper alone keeps the spring");
      tap_close (C->k[2], 4000 * (1 + 2 * (1 - 1.5)), 1e-12,
                 "qzs alias, Taylor 3: tangent 0 (quasi-zero stiffness)");
      tap_ok (A->c[0] == 1 && A->c[1] == 2 && A->c[2] == 3 && B->c[0] == 0,
              "damping per axis, default 0");
      tap_ok (A->nl[1][0].nterms == 2 && A->nl[1][0].coef[1] == 1e7
                  && A->nl[1][0].powers[1] == 3
                  && B->nl[0][0].signed_powers == 1
                  && C->nl[2][0].taylor == 3 && C->nl[2][0].lin == 1,
              "polynomial terms, signed damper, Taylor order, lin default");
    }
  iso_mount_free (m);
  m = NULL;
  st = iso_mount_nsys_read_string (all_kinds, "all", &S, err, sizeof err);
  if (!tap_ok (st == CONT_OK && S, "every element type builds an nsys"))
    tap_diag ("%s", err);
  else
    {
      static const int kinds[7]
          = { NSYS_JENKINS,      NSYS_POLY_SPRING, NSYS_HSLDS,
              NSYS_GEOM_DAMPER,  NSYS_POLY_DAMPER, NSYS_HSLDS_SLIDER,
              NSYS_HSLDS };
      int ok = S->nelem == 7;
      double R[9], e = 0;
      for (i = 0; ok && i < 7; i++)
        ok &= S->elem[i].kind == kinds[i];
      tap_ok (ok, "7 elements in isolator/axis/slot order (%zu)", S->nelem);
      /* isolator A axis P is rotated by 30 deg about z: n = (c, s, 0),
       * base along x: wb = -cos 30 */
      iso_mount_rotation_zyx (30, 0, 0, R);
      tap_close (S->elem[0].wb, -R[0], 1e-15, "base weight -n . e_x of a "
                 "rotated axis");
      {
        double T[18], w[6];
        const double a[3] = { 0.1, 0.1, -0.05 };
        int r, c;
        iso_mount_point_matrix (a, T);
        for (c = 0; c < 6; c++)
          {
            w[c] = 0;
            for (r = 0; r < 3; r++)
              w[c] += T[6 * r + c] * R[3 * r + 0];
            e = fmax (e, fabs (S->elem[0].w[c] - w[c]));
          }
        tap_close (e, 0, 1e-15, "weights T(a)^T n of the rotated axis");
      }
      /* A's P and Q axes and B's R axis are replaced, D's kept: K from
       * the remaining linear springs: the linear springs of A (none),
       * B (P: damper only -> spring kept, Q), C (P, Q), D (all) */
      {
        double Kl[36];
        iso_mount *mm = NULL;
        st = iso_mount_read_string (all_kinds, "all", &mm, err, sizeof err);
        if (st == CONT_OK)
          {
            /* zero the replaced axes and compare with iso_mount_stiffness */
            mm->iso[0].k[0] = mm->iso[0].k[1] = mm->iso[0].k[2] = 0;
            mm->iso[1].k[2] = 0;
            mm->iso[2].k[2] = 0;
            iso_mount_stiffness (mm, -1, Kl, NULL);
            e = 0;
            for (j = 0; j < 36; j++)
              e = fmax (e, fabs (S->K[j] - Kl[j]));
            tap_close (e, 0, 1e-9, "K of the linear axes = the linear "
                       "mount's K without the replaced springs");
          }
        iso_mount_free (mm);
      }
      tap_ok (S->normalise_base == 0 && S->base_form == NSYS_COS
                  && S->range[1] == 100 && strcmp (S->out_name, "top.y") == 0,
              "frf: not normalised, cos, range in rad/s, output top.y");
      tap_ok (nsys_validate (S, err, sizeof err) == CONT_OK,
              "the system validates");
    }
  nsys_free (S);
  S = NULL;

  /* 4. errors: source:line:col and the key */
  for (i = 0; i < sizeof errs / sizeof errs[0]; i++)
    {
      st = iso_mount_nsys_read_string (errs[i].text, "t", &S, err,
                                       sizeof err);
      if (!tap_ok (st == ISO_EPARAM && S == NULL
                       && strncmp (err, errs[i].where, strlen (errs[i].where))
                              == 0,
                   "error: %s -> %s", errs[i].what, errs[i].where))
        tap_diag ("status %d", st);
      tap_diag ("%s", err);
      nsys_free (S);
      S = NULL;
    }

  /* 5. C API: an exact QZS element (zero tangent) builds although the
   * linearised K is singular; the linear analyses refuse it */
  {
    iso_mount_nlfrf sp = iso_mount_nlfrf_default ();
    iso_mount *q = iso_mount_alloc (4, 0);
    static const double sx[4] = { 1, -1, 1, -1 }, sy[4] = { 1, 1, -1, -1 };
    iso_mount_modal mod;
    q->mass = 10;
    q->inertia[0] = 0.1;
    q->inertia[1] = 0.2;
    q->inertia[2] = 0.3;
    for (i = 0; i < 4; i++)
      {
        iso_mount_nl *e = &q->iso[i].nl[2][0];
        snprintf (q->iso[i].name, sizeof q->iso[i].name, "%zu", i);
        q->iso[i].pos[0] = 0.1 * sx[i];
        q->iso[i].pos[1] = 0.1 * sy[i];
        q->iso[i].k[0] = q->iso[i].k[1] = 1000;
        e->kind = NSYS_HSLDS;
        e->k = 1000;
        e->a = 0.05;
        e->delta = 2;
        e->gamma = 1; /* 1 + gamma (1 - delta) = 0 */
        e->lin = 1;
        q->iso[i].k[2] = iso_mount_nl_tangent (e);
      }
    tap_ok (q->iso[0].k[2] == 0, "exact QZS: zero tangent stiffness");
    st = iso_mount_nsys (q, &sp, &S);
    tap_ok (st == CONT_OK && S && S->range[1] == 0,
            "exact QZS mount builds an nsys (no default range: singular "
            "tangent)");
    nsys_free (S);
    S = NULL;
    st = iso_mount_modal_solve (q, &mod);
    tap_ok (st == ISO_EPARAM, "the linear modal analysis refuses it (%s)",
            iso_mount_message (q));
    sp.out_axis = 3;
    st = iso_mount_nsys (q, &sp, &S);
    tap_ok (st == ISO_EPARAM && S == NULL, "bad output axis refused (%s)",
            iso_mount_message (q));
    sp = iso_mount_nlfrf_default ();
    snprintf (sp.out_point, sizeof sp.out_point, "2");
    st = iso_mount_nsys (q, &sp, &S);
    tap_ok (st == CONT_OK, "an isolator name as output point");
    nsys_free (S);
    S = NULL;
    sp = iso_mount_nlfrf_default ();
    sp.base_amp = -1;
    st = iso_mount_nsys (q, &sp, &S);
    tap_ok (st == ISO_EPARAM, "negative base amplitude refused (%s)",
            iso_mount_message (q));
    sp = iso_mount_nlfrf_default ();
    q->iso[1].nl[2][0].delta = 0.5;
    st = iso_mount_nsys (q, &sp, &S);
    tap_ok (st == ISO_EPARAM
                && strstr (iso_mount_message (q), "isolator 1 axis R") != NULL,
            "element validation names the isolator and axis (%s)",
            iso_mount_message (q));
    nsys_free (S);
    S = NULL;
    tap_ok (iso_mount_nsys (NULL, &sp, &S) == CONT_EINVAL
                && iso_mount_nsys (q, &sp, NULL)
                       == CONT_EINVAL,
            "NULL arguments");
    iso_mount_free (q);
  }
  return tap_done ();
}
