/* isolators/mount6/mount6_nl.c -- the nonlinear six-DOF mount: an iso_mount whose
 * isolator axes may carry nonlinear elements, turned into an nsys (the
 * user-defined n-DOF system of nsys.h) in absolute coordinates.
 *
 * Kinematics of doc/models.md: the mount point of isolator i at a_i moves by
 * d_i = T(a_i) q, T(a) = [I3 | -[a]x]; along the principal axis n = R_i[:, j]
 * the relative displacement is r = n . (T_i q - e_base z) = w . q - n_b z
 * with w = T_i^T n, n_b = n . e_base (small rotations).  A linear axis
 * contributes k w w^T to K (and k n_b w to the base coupling), its loss
 * eta k w w^T to Hs (eta k n_b w to Hs_b) and its damper c w w^T to C
 * (c n_b w to c_b); a nonlinear element acts on r with the weights w.
 *
 * Part of isocont (libiso). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "elements.h"
#include "hb.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"
#include "nsys.h"

static const char axis_names[3] = { 'P', 'Q', 'R' };

iso_mount_nlfrf
iso_mount_nlfrf_default (void)
{
  iso_mount_nlfrf s;
  memset (&s, 0, sizeof s);
  s.base_axis = ISO_MOUNT_Z;
  s.base_amp = 1e-3;
  s.form = NSYS_SIN;
  s.out_point[0] = '\0';
  s.out_axis = ISO_MOUNT_Z;
  s.normalise = 1;
  s.harmonics = HB_ALL;
  s.range[0] = s.range[1] = 0.0;
  return s;
}

static int
is_spring_kind (int kind)
{
  return kind == NSYS_POLY_SPRING || kind == NSYS_HSLDS
         || kind == NSYS_JENKINS || kind == NSYS_HSLDS_SLIDER;
}

int
iso_mount_nl_has_spring (const iso_mount_isolator *s, int j)
{
  int l;
  if (!s || j < 0 || j > 2)
    return 0;
  for (l = 0; l < ISO_MOUNT_NL_PER_AXIS; l++)
    if (is_spring_kind (s->nl[j][l].kind))
      return 1;
  return 0;
}

/* g'(0) - lin = gamma (1 - delta) of the HSLDS law (elements.h); the same
 * for the exact and the Taylor forms. */
static double
hslds_slope0 (double gamma, double delta)
{
  double dg;
  elem_hslds (0.0, gamma, delta, 0, 0.0, &dg);
  return dg;
}

double
iso_mount_nl_tangent (const iso_mount_nl *e)
{
  size_t t;
  double kt = 0.0;
  if (!e)
    return NAN;
  switch (e->kind)
    {
    case NSYS_POLY_SPRING:
      for (t = 0; t < e->nterms && t < ISO_MOUNT_NL_MAXTERMS; t++)
        if (e->powers[t] == 1)
          kt += e->coef[t];
      return kt;
    case NSYS_HSLDS:
      return e->k
             * ((e->lin ? 1.0 : 0.0) + hslds_slope0 (e->gamma, e->delta));
    case NSYS_JENKINS:
      return e->k;
    case NSYS_HSLDS_SLIDER:
      return e->k * (1.0 + hslds_slope0 (e->gamma, e->delta));
    default:
      return 0.0;
    }
}

/* Position of the output point named 'name' ("" / "cg": the C.G.; a
 * point; else an isolator's mount point).  0 if found. */
static int
find_point (const iso_mount *m, const char *name, double a[3])
{
  size_t i;
  a[0] = a[1] = a[2] = 0.0;
  if (name[0] == '\0' || strcmp (name, "cg") == 0)
    return 0;
  for (i = 0; i < m->npts; i++)
    if (strcmp (m->pts[i].name, name) == 0)
      {
        memcpy (a, m->pts[i].pos, sizeof m->pts[i].pos);
        return 0;
      }
  for (i = 0; i < m->niso; i++)
    if (strcmp (m->iso[i].name, name) == 0)
      {
        memcpy (a, m->iso[i].pos, sizeof m->iso[i].pos);
        return 0;
      }
  return -1;
}

/* Fills nsys element E (w already allocated) from descriptor d. */
static int
fill_element (nsys_element *E, const iso_mount_nl *d, const double w[6],
              double wb, const char *iname, int axis, int slot, char *err,
              size_t errlen)
{
  size_t t;
  int st;
  if (slot == 0)
    snprintf (E->name, sizeof E->name, "isolator %.40s axis %c", iname,
              axis_names[axis]);
  else
    snprintf (E->name, sizeof E->name, "isolator %.40s axis %c #%d", iname,
              axis_names[axis], slot + 1);
  E->kind = d->kind;
  memcpy (E->w, w, 6 * sizeof (double));
  E->wb = wb;
  E->k = nsys_value_literal (d->k);
  E->a = nsys_value_literal (d->a);
  E->gamma = nsys_value_literal (d->gamma);
  E->delta = nsys_value_literal (d->delta);
  E->c = nsys_value_literal (d->c);
  E->fs = nsys_value_literal (d->fs);
  E->lin = d->lin;
  E->taylor = d->taylor;
  E->signed_powers = d->signed_powers;
  if (d->kind == NSYS_POLY_SPRING || d->kind == NSYS_POLY_DAMPER)
    {
      if (d->nterms == 0 || d->nterms > ISO_MOUNT_NL_MAXTERMS)
        {
          iso_mount_errf (err, errlen, "%s: a polynomial needs 1..%d terms "
                          "(got %zu)", E->name, ISO_MOUNT_NL_MAXTERMS,
                          d->nterms);
          return ISO_EPARAM;
        }
      st = nsys_element_poly (E, d->nterms);
      if (st != CONT_OK)
        return st;
      for (t = 0; t < d->nterms; t++)
        {
          E->powers[t] = d->powers[t];
          E->coef[t] = nsys_value_literal (d->coef[t]);
        }
    }
  return CONT_OK;
}

/* y += s * u u^T (6x6 row-major) */
static void
add_outer (double A[36], double s, const double u[6])
{
  int r, c;
  if (s == 0.0)
    return;
  for (r = 0; r < 6; r++)
    for (c = 0; c < 6; c++)
      A[6 * r + c] += s * u[r] * u[c];
}

static void
add_vec (double y[6], double s, const double u[6])
{
  int r;
  if (s == 0.0)
    return;
  for (r = 0; r < 6; r++)
    y[r] += s * u[r];
}

/* Default Omega range from the tangent natural frequencies (rad/s). */
static void
default_range (const iso_mount *m, double range[2])
{
  iso_mount_modal mod;
  char msg[256];
  range[0] = range[1] = 0.0;
  if (iso_mount_modal_err (m, &mod, msg, sizeof msg) == CONT_OK
      && mod.omega[0] > 0 && isfinite (mod.omega[5]))
    {
      range[0] = 0.5 * mod.omega[0];
      range[1] = 1.5 * mod.omega[5];
    }
}

/* Checks the frequency-response specification sp; aout = the position of
 * its output point. */
static int
check_spec (const iso_mount *m, const iso_mount_nlfrf *sp, double aout[3],
            char *err, size_t errlen)
{
  if (sp->base_axis < 0 || sp->base_axis > 2)
    {
      iso_mount_errf (err, errlen, "frf.base_axis must be x, y or z");
      return ISO_EPARAM;
    }
  if (!isfinite (sp->base_amp) || !(sp->base_amp > 0))
    {
      iso_mount_errf (err, errlen, "frf.base_amplitude must be > 0 m "
                      "(got %g)", sp->base_amp);
      return ISO_EPARAM;
    }
  if (sp->form != NSYS_COS && sp->form != NSYS_SIN)
    {
      iso_mount_errf (err, errlen, "frf.form must be cos or sin");
      return ISO_EPARAM;
    }
  if (sp->out_axis < 0 || sp->out_axis > 2)
    {
      iso_mount_errf (err, errlen, "frf.output.axis must be x, y or z");
      return ISO_EPARAM;
    }
  if (sp->harmonics != HB_ALL && sp->harmonics != HB_ODD)
    {
      iso_mount_errf (err, errlen, "frf.harmonics must be all or odd");
      return ISO_EPARAM;
    }
  if (!isfinite (sp->range[0]) || !isfinite (sp->range[1])
      || sp->range[0] < 0
      || (sp->range[1] != 0.0 && !(sp->range[1] > sp->range[0])))
    {
      iso_mount_errf (err, errlen, "frf.range must be 0 <= W0 < W1 "
                      "(rad/s)");
      return ISO_EPARAM;
    }
  if (find_point (m, sp->out_point, aout) != 0)
    {
      iso_mount_errf (err, errlen, "frf.output.point \"%s\" is not \"cg\", "
                      "a point or an isolator of the mount", sp->out_point);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* Checks isolator s for the nonlinear system (no tables, dampers >= 0,
 * known element kinds) and adds its number of elements to *nel. */
static int
check_nl_isolator (const iso_mount_isolator *s, size_t *nel, char *err,
                   size_t errlen)
{
  int j, l;
  if (s->ntab)
    {
      iso_mount_errf (err, errlen, "isolator \"%s\": frequency tables "
                      "are not supported by the nonlinear system "
                      "(harmonic balance needs frequency-independent "
                      "stiffness and loss factors)", s->name);
      return ISO_EPARAM;
    }
  for (j = 0; j < 3; j++)
    {
      if (!isfinite (s->c[j]) || s->c[j] < 0)
        {
          iso_mount_errf (err, errlen, "isolator \"%s\": damping[%c] "
                          "must be >= 0 N s/m (got %g)", s->name,
                          axis_names[j], s->c[j]);
          return ISO_EPARAM;
        }
      for (l = 0; l < ISO_MOUNT_NL_PER_AXIS; l++)
        {
          int kind = s->nl[j][l].kind;
          if (kind == 0)
            continue;
          if (kind < NSYS_POLY_SPRING || kind > NSYS_HSLDS_SLIDER)
            {
              iso_mount_errf (err, errlen, "isolator \"%s\" axis %c: "
                              "unknown nonlinear element kind %d",
                              s->name, axis_names[j], kind);
              return ISO_EPARAM;
            }
          (*nel)++;
        }
    }
  return CONT_OK;
}

/* Checks the mount (as iso_mount_validate, except that K may be singular
 * when nonlinear springs carry the load, e.g. exact QZS with zero tangent
 * stiffness, and the isolators as check_nl_isolator); *nel = the number of
 * nonlinear elements. */
static int
check_mount (const iso_mount *m, size_t *nel, char *err, size_t errlen)
{
  size_t i, idx;
  int j, st, what, any_spring = 0;
  char msg[400];
  *nel = 0;
  for (i = 0; i < m->niso; i++)
    for (j = 0; j < 3; j++)
      any_spring |= iso_mount_nl_has_spring (&m->iso[i], j);
  st = iso_mount_validate_where (m, msg, sizeof msg, &what, &idx);
  if (st != CONT_OK && !(what == ISO_MOUNT_WHERE_K && any_spring
                         && m->niso > 0))
    {
      iso_mount_errf (err, errlen, "%s", msg);
      return st;
    }
  for (i = 0; i < m->niso; i++)
    {
      st = check_nl_isolator (&m->iso[i], nel, err, errlen);
      if (st != CONT_OK)
        return st;
    }
  return CONT_OK;
}

/* A six-DOF nsys with nel elements, the mass of m, zero C, K, Hs and base
 * couplings, and the base motion of sp; NULL when out of memory. */
static nsys *
alloc_system (const iso_mount *m, const iso_mount_nlfrf *sp, size_t nel)
{
  nsys *S = nsys_alloc (6, nel, 0, 1);
  int j;
  if (!S)
    return NULL;
  if (!S->Hs)
    S->Hs = calloc (36, sizeof (double));
  if (!S->kb)
    S->kb = calloc (6, sizeof (double));
  if (!S->cb)
    S->cb = calloc (6, sizeof (double));
  if (!S->hb)
    S->hb = calloc (6, sizeof (double));
  if (!S->Hs || !S->kb || !S->cb || !S->hb || !S->w_out)
    {
      nsys_free (S);
      return NULL;
    }
  for (j = 0; j < 6; j++)
    snprintf (S->dof_names[j], NSYS_NAME_MAX, "%s", iso_mount_dof_name (j));
  iso_mount_mass (m, S->M);
  memset (S->C, 0, 36 * sizeof (double));
  memset (S->K, 0, 36 * sizeof (double));
  memset (S->Hs, 0, 36 * sizeof (double));
  memset (S->kb, 0, 6 * sizeof (double));
  memset (S->cb, 0, 6 * sizeof (double));
  memset (S->hb, 0, 6 * sizeof (double));
  S->rayleigh = 0;
  snprintf (S->param_names[0], NSYS_NAME_MAX, "Z");
  S->param_def[0] = sp->base_amp;
  S->has_base = 1;
  S->base_amp.v = sp->base_amp;
  S->base_amp.ip = 0;
  S->base_form = sp->form;
  S->nt_min = 0;
  return S;
}

/* Adds isolator s to S: the linear parts of its axes to K, Hs, C and the
 * base couplings, its nonlinear elements from S->elem[*ie] on (*ie
 * advanced past them). */
static int
add_isolator (nsys *S, const iso_mount_isolator *s, int base_axis,
              size_t *ie, char *err, size_t errlen)
{
  double T[18];
  int j, l, st;
  iso_mount_point_matrix (s->pos, T);
  for (j = 0; j < 3; j++)
    {
      double n[3], w[6], nb;
      int r, c;
      for (r = 0; r < 3; r++)
        n[r] = s->R[3 * r + j];
      for (c = 0; c < 6; c++)
        {
          w[c] = 0.0;
          for (r = 0; r < 3; r++)
            w[c] += T[6 * r + c] * n[r];
        }
      nb = n[base_axis];
      if (!iso_mount_nl_has_spring (s, j))
        {
          add_outer (S->K, s->k[j], w);
          add_vec (S->kb, s->k[j] * nb, w);
        }
      add_outer (S->Hs, s->eta[j] * s->k[j], w);
      add_vec (S->hb, s->eta[j] * s->k[j] * nb, w);
      add_outer (S->C, s->c[j], w);
      add_vec (S->cb, s->c[j] * nb, w);
      for (l = 0; l < ISO_MOUNT_NL_PER_AXIS; l++)
        {
          const iso_mount_nl *d = &s->nl[j][l];
          if (d->kind == 0)
            continue;
          st = fill_element (&S->elem[*ie], d, w, -nb, s->name, j, l, err,
                             errlen);
          if (st != CONT_OK)
            return st;
          if ((d->kind == NSYS_HSLDS && d->taylor == 0)
              || d->kind == NSYS_HSLDS_SLIDER)
            if (S->nt_min < 64)
              S->nt_min = 64; /* as the SDOF qzs model (aliasing) */
          (*ie)++;
        }
    }
  return CONT_OK;
}

/* Sets the output of S (point aout, axis, normalisation), the harmonics
 * and the Omega range of sp (default: from the modes of m). */
static void
set_output (nsys *S, const iso_mount *m, const iso_mount_nlfrf *sp,
            const double aout[3])
{
  double T[18];
  int j;
  iso_mount_point_matrix (aout, T);
  for (j = 0; j < 6; j++)
    S->w_out[j] = T[6 * sp->out_axis + j];
  S->wb_out = 0.0;
  S->normalise_base = sp->normalise ? 1 : 0;
  snprintf (S->out_name, sizeof S->out_name, "%.60s.%c",
            sp->out_point[0] ? sp->out_point : "cg", "xyz"[sp->out_axis]);
  S->harmonics = (unsigned) sp->harmonics;
  if (sp->range[1] > 0)
    {
      S->range[0] = sp->range[0];
      S->range[1] = sp->range[1];
    }
  else
    default_range (m, S->range);
}

/* The nsys of mount m with the frequency response spec (NULL: the
 * defaults), validated; *out owned by the caller. */
static int
build_nsys (const iso_mount *m, const iso_mount_nlfrf *spec, nsys **out,
            char *err, size_t errlen)
{
  iso_mount_nlfrf sp = spec ? *spec : iso_mount_nlfrf_default ();
  size_t i, nel = 0, ie = 0;
  int st;
  double aout[3];
  nsys *S;
  if (err && errlen)
    err[0] = '\0';
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  if (!m)
    {
      iso_mount_errf (err, errlen, "no mount model");
      return CONT_EINVAL;
    }
  if ((st = check_spec (m, &sp, aout, err, errlen)) != CONT_OK)
    return st;
  if ((st = check_mount (m, &nel, err, errlen)) != CONT_OK)
    return st;
  S = alloc_system (m, &sp, nel);
  if (!S)
    {
      iso_mount_errf (err, errlen, "out of memory");
      return CONT_ENOMEM;
    }
  for (i = 0; i < m->niso; i++)
    {
      st = add_isolator (S, &m->iso[i], sp.base_axis, &ie, err, errlen);
      if (st != CONT_OK)
        {
          nsys_free (S);
          if (st == CONT_ENOMEM)
            iso_mount_errf (err, errlen, "out of memory");
          return st;
        }
    }
  set_output (S, m, &sp, aout);
  st = nsys_validate (S, err, errlen);
  if (st != CONT_OK)
    {
      nsys_free (S);
      return st;
    }
  *out = S;
  return CONT_OK;
}

int
iso_mount_nsys (iso_mount *m, const iso_mount_nlfrf *spec, nsys **out)
{
  if (!m)
    {
      if (out)
        *out = NULL;
      return CONT_EINVAL;
    }
  m->message[0] = '\0';
  return build_nsys (m, spec, out, m->message, sizeof m->message);
}
