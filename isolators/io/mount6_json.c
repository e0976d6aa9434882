/* isolators/io/mount6_json.c -- six-DOF mount: reading the model from JSON
 * (jansson; iso_io.h).  Errors name the source, line, column and key path
 * ("key 'PATH'"); jansson reports positions of syntax errors, and the
 * scanner of json_pos.h finds the position of a key path for semantic
 * errors.  The nonlinear elements of the isolator axes are read with the
 * element table shared with system files (io_elements.h).
 * Part of isocont (libiso). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "mount6_internal.h"
#include "io_elements.h"
#include "json_pos.h"
#include "nsys.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct
{
  iso_json_pos pos; /* quoted style: "key 'PATH'" */
  char *err;
  size_t errlen;
} ctx;

/* The message at the current path; ISO_EPARAM. */
#define fail(c, ...) \
  iso_json_fail (&(c)->pos, 0, (c)->err, (c)->errlen, __VA_ARGS__)

#define push_key(c, k) iso_json_push_key (&(c)->pos, (k))
#define push_index(c, i) iso_json_push_index (&(c)->pos, (i))
#define pop(c) iso_json_pop (&(c)->pos)

/* Starts c over text. */
static void
ctx_init (ctx *c, const char *text, const char *source, char *err,
          size_t errlen)
{
  iso_json_pos_init (&c->pos, text, source);
  c->pos.quoted = 1;
  c->err = err;
  c->errlen = errlen;
}

/* ---- unknown keys ----------------------------------------------------- */

/* The keys of the top-level "frf" block (read_frf). */
#define FRF_KEYS \
  "base_axis base_amplitude form output normalise harmonics range range_hz"

/* 1 if key is one of the space-separated words of list. */
static int
key_in (const char *key, const char *list)
{
  size_t kl = strlen (key);
  const char *p = list;
  while (*p)
    {
      const char *e = strchr (p, ' ');
      size_t wl = e ? (size_t) (e - p) : strlen (p);
      if (wl == kl && strncmp (p, key, kl) == 0)
        return 1;
      if (!e)
        break;
      p = e + 1;
    }
  return 0;
}

/* Largest number of words in an allowed-key list. */
#define KEYS_MAX 16

/* Every key of the object o must be one of the space-separated words of
 * allowed, or "comment" / "_comment" (ignored, as in system files).  An
 * unknown key fails at the key, with the nearest allowed key (iso_suggest)
 * and the list; what (NULL: "key") names the kind of key in the
 * message. */
static int
check_keys_what (ctx *c, const json_t *o, const char *allowed,
                 const char *what)
{
  const char *key;
  const json_t *v;
  json_object_foreach ((json_t *) o, key, v)
  {
    char words[256];
    const char *cand[KEYS_MAX], *sug;
    size_t n = 0;
    char *p;
    (void) v;
    if (iso_elem_is_comment (key) || key_in (key, allowed))
      continue;
    snprintf (words, sizeof words, "%s", allowed);
    for (p = words; *p && n < KEYS_MAX;)
      {
        cand[n++] = p;
        p += strcspn (p, " ");
        if (*p)
          *p++ = '\0';
      }
    sug = iso_suggest (key, cand, n);
    push_key (c, key);
    if (sug)
      return iso_json_fail (&c->pos, 1, c->err, c->errlen,
                            "unknown %s '%s', did you mean '%s'? "
                            "(allowed: %s)",
                            what ? what : "key", key, sug, allowed);
    return iso_json_fail (&c->pos, 1, c->err, c->errlen,
                          "unknown %s '%s' (allowed: %s)",
                          what ? what : "key", key, allowed);
  }
  return CONT_OK;
}

static int
check_keys (ctx *c, const json_t *o, const char *allowed)
{
  return check_keys_what (c, o, allowed, NULL);
}

/* ---- typed getters (path already pushed) ------------------------------ */

static int
get_number (ctx *c, const json_t *v, double *x)
{
  if (!v)
    return fail (c, "missing (a number is required)");
  if (!json_is_number (v))
    return fail (c, "must be a number");
  *x = json_number_value (v);
  if (!isfinite (*x))
    return fail (c, "must be finite");
  return CONT_OK;
}

static int
get_vec3 (ctx *c, const json_t *v, double x[3])
{
  size_t i;
  if (!v)
    return fail (c, "missing (an array of 3 numbers is required)");
  if (!json_is_array (v) || json_array_size (v) != 3)
    return fail (c, "must be an array of 3 numbers");
  for (i = 0; i < 3; i++)
    {
      int st;
      push_index (c, i);
      st = get_number (c, json_array_get (v, i), &x[i]);
      pop (c);
      if (st)
        return st;
    }
  return CONT_OK;
}

/* A number (applied to all three axes) or an array of 3. */
static int
get_num_or_vec3 (ctx *c, const json_t *v, double x[3])
{
  if (v && json_is_number (v))
    {
      int st = get_number (c, v, &x[0]);
      x[1] = x[2] = x[0];
      return st;
    }
  if (v && !json_is_array (v))
    return fail (c, "must be a number or an array of 3 numbers");
  return get_vec3 (c, v, x);
}

static int
get_name (ctx *c, const json_t *v, char *name, size_t len)
{
  if (!v)
    return CONT_OK; /* default kept */
  if (json_is_string (v))
    {
      if (json_string_length (v) == 0 || json_string_length (v) >= len)
        return fail (c, "must be a non-empty string of at most %zu "
                        "characters", len - 1);
      snprintf (name, len, "%s", json_string_value (v));
      return CONT_OK;
    }
  if (json_is_integer (v))
    {
      snprintf (name, len, "%" JSON_INTEGER_FORMAT, json_integer_value (v));
      return CONT_OK;
    }
  return fail (c, "must be a string");
}

/* ---- the sections ----------------------------------------------------- */

static int
read_body (ctx *c, const json_t *root, iso_mount *m)
{
  static const char *const inames[6] = { "Ixx", "Iyy", "Izz",
                                         "Ixy", "Iyz", "Ixz" };
  const json_t *body, *in;
  int st, i;
  push_key (c, "body");
  body = json_object_get (root, "body");
  if (!body)
    return fail (c, "missing (an object with \"mass\" and \"inertia\" is "
                    "required)");
  if (!json_is_object (body))
    return fail (c, "must be an object");
  st = check_keys (c, body, "mass inertia");
  if (st)
    return st;
  push_key (c, "mass");
  st = get_number (c, json_object_get (body, "mass"), &m->mass);
  if (st)
    return st;
  if (!(m->mass > 0))
    return fail (c, "mass must be positive (got %g kg)", m->mass);
  pop (c);
  push_key (c, "inertia");
  in = json_object_get (body, "inertia");
  if (!in)
    return fail (c, "missing (an object with Ixx, Iyy, Izz[, Ixy, Iyz, "
                    "Ixz] in kg m^2 is required)");
  if (!json_is_object (in))
    return fail (c, "must be an object with Ixx, Iyy, Izz, Ixy, Iyz, Ixz");
  st = check_keys (c, in, "Ixx Iyy Izz Ixy Iyz Ixz");
  if (st)
    return st;
  for (i = 0; i < 6; i++)
    {
      const json_t *v = json_object_get (in, inames[i]);
      push_key (c, inames[i]);
      if (!v && i >= 3)
        m->inertia[i] = 0.0; /* products of inertia default to 0 */
      else
        {
          st = get_number (c, v, &m->inertia[i]);
          if (st)
            return st;
          if (i < 3 && !(m->inertia[i] > 0))
            return fail (c, "moment of inertia must be positive (got %g)",
                         m->inertia[i]);
        }
      pop (c);
    }
  pop (c);
  pop (c);
  return CONT_OK;
}

/* The table column key, a (one number or 3 per frequency; NULL: def at
 * every frequency), into the n x 3 dst; entries >= 0 (what: their name
 * in the message). */
static int
read_table_column (ctx *c, const char *key, const json_t *a, size_t n,
                   const double def[3], double *dst, const char *what)
{
  size_t j;
  int st;
  push_key (c, key);
  if (a && (!json_is_array (a) || json_array_size (a) != n))
    return fail (c, "must be an array with one entry per frequency (%zu)",
                 n);
  for (j = 0; j < n; j++)
    {
      if (!a)
        memcpy (dst + 3 * j, def, 3 * sizeof (double));
      else
        {
          push_index (c, j);
          st = get_num_or_vec3 (c, json_array_get (a, j), dst + 3 * j);
          if (st)
            return st;
          if (dst[3 * j] < 0 || dst[3 * j + 1] < 0 || dst[3 * j + 2] < 0)
            return fail (c, "%s must be >= 0", what);
          pop (c);
        }
    }
  pop (c);
  return CONT_OK;
}

static int
read_table (ctx *c, const json_t *t, iso_mount_isolator *s)
{
  const json_t *f, *k, *e;
  size_t n, j;
  int st;
  if (!json_is_object (t))
    return fail (c, "must be an object {\"freq_hz\", \"stiffness\", "
                    "\"loss_factor\"}");
  st = check_keys (c, t, "freq_hz stiffness loss_factor");
  if (st)
    return st;
  f = json_object_get (t, "freq_hz");
  k = json_object_get (t, "stiffness");
  e = json_object_get (t, "loss_factor");
  push_key (c, "freq_hz");
  if (!f || !json_is_array (f) || json_array_size (f) < 1)
    return fail (c, "%s", f ? "must be a non-empty array of frequencies "
                              "(Hz)"
                            : "missing (array of frequencies in Hz)");
  n = json_array_size (f);
  pop (c);
  s->tab_f = malloc (n * sizeof (double));
  s->tab_k = malloc (3 * n * sizeof (double));
  s->tab_eta = malloc (3 * n * sizeof (double));
  if (!s->tab_f || !s->tab_k || !s->tab_eta)
    return CONT_ENOMEM;
  s->ntab = n;
  push_key (c, "freq_hz");
  for (j = 0; j < n; j++)
    {
      push_index (c, j);
      st = get_number (c, json_array_get (f, j), &s->tab_f[j]);
      if (st)
        return st;
      if (s->tab_f[j] < 0 || (j > 0 && !(s->tab_f[j] > s->tab_f[j - 1])))
        return fail (c, "frequencies must be >= 0 and increasing");
      pop (c);
    }
  pop (c);
  st = read_table_column (c, "stiffness", k, n, s->k, s->tab_k,
                          "stiffness");
  if (st)
    return st;
  return read_table_column (c, "loss_factor", e, n, s->eta, s->tab_eta,
                            "loss factor");
}

static int
read_orientation (ctx *c, const json_t *o, double R[9])
{
  const json_t *zyx, *axes;
  int st;
  if (!json_is_object (o))
    return fail (c, "must be an object {\"zyx_deg\": [psi, theta, phi]} "
                    "or {\"axes\": [[P], [Q], [R]]}");
  st = check_keys (c, o, "zyx_deg axes");
  if (st)
    return st;
  zyx = json_object_get (o, "zyx_deg");
  axes = json_object_get (o, "axes");
  if (zyx && axes)
    return fail (c, "give either \"zyx_deg\" or \"axes\", not both");
  if (zyx)
    {
      double ang[3];
      push_key (c, "zyx_deg");
      st = get_vec3 (c, zyx, ang);
      if (st)
        return st;
      pop (c);
      iso_mount_rotation_zyx (ang[0], ang[1], ang[2], R);
      return CONT_OK;
    }
  if (axes)
    {
      size_t j;
      int r, q;
      push_key (c, "axes");
      if (!json_is_array (axes) || json_array_size (axes) != 3)
        return fail (c, "must be three unit vectors [[P], [Q], [R]]");
      for (j = 0; j < 3; j++)
        {
          double v[3], nv;
          push_index (c, j);
          st = get_vec3 (c, json_array_get (axes, j), v);
          if (st)
            return st;
          nv = sqrt (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          if (fabs (nv - 1) > 1e-6)
            return fail (c, "axis is not a unit vector (norm %g)", nv);
          for (r = 0; r < 3; r++)
            R[3 * r + (int) j] = v[r]; /* column j */
          pop (c);
        }
      for (r = 0; r < 3; r++)
        for (q = r + 1; q < 3; q++)
          {
            double d = R[r] * R[q] + R[3 + r] * R[3 + q]
                       + R[6 + r] * R[6 + q];
            if (fabs (d) > 1e-6)
              return fail (c, "axes %d and %d are not orthogonal (dot %g)",
                           r, q, d);
          }
      pop (c);
      return CONT_OK;
    }
  return fail (c, "needs \"zyx_deg\" or \"axes\"");
}

/* ---- nonlinear elements of an isolator axis ---------------------------- */

/* An element of the shared table (io_elements.h) on an isolator axis:
 * no parameters, at most ISO_MOUNT_NL_MAXTERMS terms, the axis says
 * where it acts; "name" is checked but not kept (the element is named
 * by its isolator and axis). */
static int
read_nl_element (ctx *c, const json_t *o, iso_mount_nl *d)
{
  iso_elem_rd er = { &c->pos, c->err, c->errlen, NULL,
                     ISO_MOUNT_NL_MAXTERMS, NULL };
  nsys_element e;
  size_t t;
  int st, kind;
  memset (&e, 0, sizeof e);
  st = iso_elem_begin (&er, o, &e);
  if (st == CONT_OK)
    st = iso_elem_law (&er, o, &e);
  memset (d, 0, sizeof *d);
  if (st == CONT_OK)
    {
      kind = e.kind;
      d->kind = kind;
      d->nterms = e.nterms;
      for (t = 0; t < e.nterms; t++)
        {
          d->powers[t] = e.powers[t];
          d->coef[t] = e.coef[t].v;
        }
      d->signed_powers = e.signed_powers;
      /* the scalars of the law; unused ones stay 0 */
      if (kind == NSYS_HSLDS || kind == NSYS_HSLDS_SLIDER
          || kind == NSYS_JENKINS)
        d->k = e.k.v;
      if (kind == NSYS_HSLDS || kind == NSYS_HSLDS_SLIDER
          || kind == NSYS_GEOM_DAMPER)
        d->a = e.a.v;
      d->gamma = e.gamma.v;
      d->delta = e.delta.v;
      d->c = e.c.v;
      d->fs = e.fs.v;
      d->lin = e.lin;
      d->taylor = e.taylor;
    }
  free (e.powers);
  free (e.coef);
  return st;
}

/* "nonlinear": {"P"|"Q"|"R": element | [element, ...]} */
static int
read_nonlinear (ctx *c, const json_t *o, iso_mount_isolator *s)
{
  static const char *const ax[3] = { "P", "Q", "R" };
  const json_t *v;
  int j, st;
  if (!json_is_object (o))
    return fail (c, "must be an object {\"P\"|\"Q\"|\"R\": element or "
                    "[elements]}");
  st = check_keys_what (c, o, "P Q R", "principal axis");
  if (st)
    return st;
  for (j = 0; j < 3; j++)
    {
      size_t n, l;
      v = json_object_get (o, ax[j]);
      if (!v)
        continue;
      push_key (c, ax[j]);
      if (json_is_array (v))
        {
          n = json_array_size (v);
          if (n == 0 || n > ISO_MOUNT_NL_PER_AXIS)
            return fail (c, "must hold 1..%d elements",
                         ISO_MOUNT_NL_PER_AXIS);
          for (l = 0; l < n; l++)
            {
              push_index (c, l);
              st = read_nl_element (c, json_array_get (v, l), &s->nl[j][l]);
              if (st)
                return st;
              pop (c);
            }
        }
      else
        {
          n = 1;
          st = read_nl_element (c, v, &s->nl[j][0]);
          if (st)
            return st;
        }
      if (iso_mount_nl_has_spring (s, j))
        {
          /* the linear analyses use the small-amplitude tangent of the
           * elements, which replace the axis's linear spring */
          s->k[j] = 0;
          for (l = 0; l < n; l++)
            s->k[j] += iso_mount_nl_tangent (&s->nl[j][l]);
        }
      if (!(s->k[j] >= 0))
        return fail (c, "the small-amplitude stiffness of this axis is "
                        "negative (%g N/m): a bistable spring cannot be "
                        "linearised about r = 0", s->k[j]);
      pop (c);
    }
  return CONT_OK;
}

static int
read_isolator (ctx *c, const json_t *v, iso_mount_isolator *s)
{
  const json_t *x;
  int st, a;
  if (!json_is_object (v))
    return fail (c, "each isolator must be an object");
  st = check_keys (c, v, "name position stiffness loss_factor orientation "
                         "table damping nonlinear");
  if (st)
    return st;
  push_key (c, "name");
  st = get_name (c, json_object_get (v, "name"), s->name, sizeof s->name);
  if (st)
    return st;
  pop (c);
  push_key (c, "position");
  st = get_vec3 (c, json_object_get (v, "position"), s->pos);
  if (st)
    return st;
  pop (c);
  push_key (c, "stiffness");
  st = get_num_or_vec3 (c, json_object_get (v, "stiffness"), s->k);
  if (st)
    return st;
  for (a = 0; a < 3; a++)
    if (s->k[a] < 0)
      return fail (c, "stiffness must be >= 0 N/m (got %g)", s->k[a]);
  pop (c);
  push_key (c, "loss_factor");
  x = json_object_get (v, "loss_factor");
  if (x)
    {
      st = get_num_or_vec3 (c, x, s->eta);
      if (st)
        return st;
      for (a = 0; a < 3; a++)
        if (s->eta[a] < 0)
          return fail (c, "loss factor must be >= 0 (got %g)", s->eta[a]);
    }
  pop (c);
  x = json_object_get (v, "orientation");
  if (x)
    {
      push_key (c, "orientation");
      st = read_orientation (c, x, s->R);
      if (st)
        return st;
      pop (c);
    }
  x = json_object_get (v, "table");
  if (x)
    {
      push_key (c, "table");
      st = read_table (c, x, s);
      if (st)
        return st;
      pop (c);
    }
  x = json_object_get (v, "damping");
  if (x)
    {
      push_key (c, "damping");
      st = get_num_or_vec3 (c, x, s->c);
      if (st)
        return st;
      for (a = 0; a < 3; a++)
        if (s->c[a] < 0)
          return fail (c, "viscous damping must be >= 0 N s/m (got %g)",
                       s->c[a]);
      pop (c);
    }
  x = json_object_get (v, "nonlinear");
  if (x)
    {
      push_key (c, "nonlinear");
      st = read_nonlinear (c, x, s);
      if (st)
        return st;
      pop (c);
    }
  return CONT_OK;
}

/* Reads the npts entries of "points" pts into m->pts. */
static int
read_points (ctx *c, const json_t *pts, size_t npts, iso_mount *m)
{
  size_t i;
  int st;
  push_key (c, "points");
  for (i = 0; i < npts; i++)
    {
      const json_t *p = json_array_get (pts, i);
      push_index (c, i);
      if (!json_is_object (p))
        return fail (c, "each point must be an object");
      st = check_keys (c, p, "name position");
      if (st)
        return st;
      push_key (c, "name");
      st = get_name (c, json_object_get (p, "name"), m->pts[i].name,
                     sizeof m->pts[i].name);
      if (st)
        return st;
      pop (c);
      push_key (c, "position");
      st = get_vec3 (c, json_object_get (p, "position"), m->pts[i].pos);
      if (st)
        return st;
      pop (c);
      pop (c);
    }
  pop (c);
  return CONT_OK;
}

/* The whole-model checks of m, a failure located at the part it
 * concerns. */
static int
check_mount (ctx *c, const iso_mount *m)
{
  char msg[400];
  size_t idx, ii;
  int st, what, any_spring = 0, j;
  st = iso_mount_validate_where (m, msg, sizeof msg, &what, &idx);
  if (st == CONT_OK)
    return CONT_OK;
  for (ii = 0; ii < m->niso; ii++)
    for (j = 0; j < 3; j++)
      any_spring |= iso_mount_nl_has_spring (&m->iso[ii], j);
  if (what == ISO_MOUNT_WHERE_K && any_spring)
    return CONT_OK; /* e.g. exact QZS: zero tangent stiffness; the
                       linear analyses refuse the singular K later */
  c->pos.depth = 0;
  switch (what)
    {
    case ISO_MOUNT_WHERE_MASS:
      push_key (c, "body");
      push_key (c, "mass");
      break;
    case ISO_MOUNT_WHERE_INERTIA:
      push_key (c, "body");
      push_key (c, "inertia");
      break;
    case ISO_MOUNT_WHERE_ISOLATOR:
      push_key (c, "isolators");
      push_index (c, idx);
      break;
    case ISO_MOUNT_WHERE_POINT:
      push_key (c, "points");
      push_index (c, idx);
      break;
    default:
      push_key (c, "isolators");
      break;
    }
  return fail (c, "%s", msg);
}

/* The keys of the "frf" block of root and of its "output" object, if
 * they are objects (read_frf reads the values; the linear analyses ignore
 * the block but refuse a misspelt key in it). */
static int
check_frf_keys (ctx *c, const json_t *root)
{
  const json_t *f = json_object_get (root, "frf"), *o;
  int st = CONT_OK;
  if (!json_is_object (f))
    return CONT_OK;
  push_key (c, "frf");
  st = check_keys (c, f, FRF_KEYS);
  o = json_object_get (f, "output");
  if (st == CONT_OK && json_is_object (o))
    {
      push_key (c, "output");
      st = check_keys (c, o, "point axis");
      pop (c);
    }
  pop (c);
  return st;
}

/* Reads the mount file root into *out (allocated on the way; the caller
 * frees it on an error) and checks the whole model. */
static int
read_all (ctx *c, const json_t *root, iso_mount **out)
{
  const json_t *isos, *pts;
  iso_mount *m;
  size_t i, npts;
  int st;
  if (!json_is_object (root))
    return fail (c, "the mount file must be a JSON object");
  st = check_keys (c, root, "body isolators points frf description");
  if (st)
    return st;
  push_key (c, "isolators");
  isos = json_object_get (root, "isolators");
  if (!isos)
    return fail (c, "missing (an array of isolators is required)");
  if (!json_is_array (isos) || json_array_size (isos) == 0)
    return fail (c, "must be a non-empty array of isolators");
  pop (c);
  pts = json_object_get (root, "points");
  if (pts && !json_is_array (pts))
    {
      push_key (c, "points");
      return fail (c, "must be an array of {\"name\", \"position\"}");
    }
  npts = pts ? json_array_size (pts) : 0;
  m = iso_mount_alloc (json_array_size (isos), npts);
  if (!m)
    return CONT_ENOMEM;
  *out = m;
  st = read_body (c, root, m);
  if (st)
    return st;
  push_key (c, "isolators");
  for (i = 0; i < m->niso; i++)
    {
      push_index (c, i);
      st = read_isolator (c, json_array_get (isos, i), &m->iso[i]);
      if (st)
        return st;
      pop (c);
    }
  pop (c);
  st = read_points (c, pts, npts, m);
  if (st)
    return st;
  st = check_frf_keys (c, root);
  if (st)
    return st;
  return check_mount (c, m);
}

/* Parses text and reads the mount into *m (ctx c set up for messages);
 * *root is the parsed document (json_decref) or NULL. */
static int
parse_mount (const char *text, const char *source, char *err,
             size_t errlen, ctx *c, json_t **root, iso_mount **m)
{
  *m = NULL;
  *root = NULL;
  if (!text)
    return CONT_EINVAL;
  *root = iso_json_parse (text, source, err, errlen);
  if (!*root)
    return ISO_EPARAM;
  ctx_init (c, text, source, err, errlen);
  return read_all (c, *root, m);
}

/* Reads the file path with the linear (nonlinear = 0: out is an
 * iso_mount **) or the nonlinear reader (1: an nsys **). */
static int
read_path (const char *path, int nonlinear, void *out, char *err,
           size_t errlen)
{
  char *buf;
  int st;
  if (!path)
    return CONT_EINVAL;
  st = iso_json_slurp (path, &buf, NULL, err, errlen);
  if (st)
    return st;
  st = nonlinear ? iso_mount_nsys_read_string (buf, path, (nsys **) out,
                                               err, errlen)
                 : iso_mount_read_string (buf, path, (iso_mount **) out, err,
                                          errlen);
  free (buf);
  return st;
}

int
iso_mount_read_string (const char *text, const char *source,
                       iso_mount **out, char *err, size_t errlen)
{
  json_t *root;
  ctx c;
  iso_mount *m;
  int st;
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  st = parse_mount (text, source, err, errlen, &c, &root, &m);
  json_decref (root);
  if (st != CONT_OK)
    {
      if (st == CONT_ENOMEM)
        iso_mount_errf (err, errlen, "out of memory");
      iso_mount_free (m);
      return st;
    }
  *out = m;
  return CONT_OK;
}

int
iso_mount_read_file (const char *path, iso_mount **out, char *err,
                     size_t errlen)
{
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  return read_path (path, 0, out, err, errlen);
}

/* ---- the "frf" block and the nonlinear system ---------------------------- */

static int
get_axis (ctx *c, const json_t *v, int *axis)
{
  const char *t;
  if (!v)
    return CONT_OK;
  if (!json_is_string (v))
    return fail (c, "must be \"x\", \"y\" or \"z\"");
  t = json_string_value (v);
  if ((t[0] == 'x' || t[0] == 'X') && !t[1])
    *axis = ISO_MOUNT_X;
  else if ((t[0] == 'y' || t[0] == 'Y') && !t[1])
    *axis = ISO_MOUNT_Y;
  else if ((t[0] == 'z' || t[0] == 'Z') && !t[1])
    *axis = ISO_MOUNT_Z;
  else
    return fail (c, "must be \"x\", \"y\" or \"z\" (got \"%s\")", t);
  return CONT_OK;
}

/* One of the two words a (*x = va) or b (*x = vb) in v (path pushed). */
static int
get_choice (ctx *c, const json_t *v, const char *a, int va, const char *b,
            int vb, int *x)
{
  if (json_is_string (v) && strcmp (json_string_value (v), a) == 0)
    *x = va;
  else if (json_is_string (v) && strcmp (json_string_value (v), b) == 0)
    *x = vb;
  else
    return fail (c, "must be \"%s\" or \"%s\"", a, b);
  return CONT_OK;
}

/* The frf block's "output" o: a point name or {"point", "axis"}; the point
 * must be "cg", a point or an isolator of m. */
static int
frf_output (ctx *c, const json_t *o, const iso_mount *m, iso_mount_nlfrf *sp)
{
  int st;
  push_key (c, "output");
  if (json_is_string (o))
    {
      st = get_name (c, o, sp->out_point, sizeof sp->out_point);
      if (st)
        return st;
    }
  else if (json_is_object (o))
    {
      st = check_keys (c, o, "point axis");
      if (st)
        return st;
      push_key (c, "point");
      st = get_name (c, json_object_get (o, "point"), sp->out_point,
                     sizeof sp->out_point);
      if (st)
        return st;
      pop (c);
      push_key (c, "axis");
      st = get_axis (c, json_object_get (o, "axis"), &sp->out_axis);
      if (st)
        return st;
      pop (c);
    }
  else
    return fail (c, "must be {\"point\": NAME | \"cg\", \"axis\": "
                    "\"x\"|\"y\"|\"z\"}");
  if (sp->out_point[0] && strcmp (sp->out_point, "cg") != 0)
    {
      size_t i;
      int found = 0;
      for (i = 0; i < m->npts; i++)
        found |= strcmp (m->pts[i].name, sp->out_point) == 0;
      for (i = 0; i < m->niso; i++)
        found |= strcmp (m->iso[i].name, sp->out_point) == 0;
      if (!found)
        {
          push_key (c, "point");
          return fail (c, "\"%s\" is not \"cg\", a point or an "
                          "isolator of the mount",
                       sp->out_point);
        }
    }
  pop (c);
  return CONT_OK;
}

/* The frf block f's "range_hz" (Hz) or "range" (rad/s), if either, into
 * sp->range (rad/s). */
static int
frf_range (ctx *c, const json_t *f, iso_mount_nlfrf *sp)
{
  const json_t *rh = json_object_get (f, "range_hz");
  const json_t *rr = json_object_get (f, "range");
  const json_t *r;
  double w[2];
  size_t i;
  int st;
  if (rh && rr)
    {
      push_key (c, "range");
      return fail (c, "give \"range_hz\" or \"range\", not both");
    }
  if (!rh && !rr)
    return CONT_OK;
  r = rh ? rh : rr;
  push_key (c, rh ? "range_hz" : "range");
  if (!json_is_array (r) || json_array_size (r) != 2)
    return fail (c, "must be [from, to]");
  for (i = 0; i < 2; i++)
    {
      push_index (c, i);
      st = get_number (c, json_array_get (r, i), &w[i]);
      if (st)
        return st;
      pop (c);
    }
  if (!(w[0] >= 0 && w[1] > w[0]))
    return fail (c, "must be 0 <= from < to");
  sp->range[0] = rh ? 2.0 * M_PI * w[0] : w[0];
  sp->range[1] = rh ? 2.0 * M_PI * w[1] : w[1];
  pop (c);
  return CONT_OK;
}

/* Reads the "frf" block of root (the base excitation, output and range of
 * the nonlinear FRF of mount m) into *sp. */
static int
read_frf (ctx *c, const json_t *root, const iso_mount *m,
          iso_mount_nlfrf *sp)
{
  const json_t *f, *v;
  int st;
  *sp = iso_mount_nlfrf_default ();
  c->pos.depth = 0;
  push_key (c, "frf");
  f = json_object_get (root, "frf");
  if (!f)
    return fail (c, "missing: a nonlinear FRF needs {\"base_amplitude\": Z "
                    "(m)[, \"base_axis\", \"form\", \"output\", "
                    "\"range_hz\"]}");
  if (!json_is_object (f))
    return fail (c, "must be an object");
  st = check_keys (c, f, FRF_KEYS);
  if (st)
    return st;
  push_key (c, "base_axis");
  st = get_axis (c, json_object_get (f, "base_axis"), &sp->base_axis);
  if (st)
    return st;
  pop (c);
  push_key (c, "base_amplitude");
  st = get_number (c, json_object_get (f, "base_amplitude"), &sp->base_amp);
  if (st)
    return st;
  if (!(sp->base_amp > 0))
    return fail (c, "must be > 0 m (got %g)", sp->base_amp);
  pop (c);
  v = json_object_get (f, "form");
  if (v)
    {
      push_key (c, "form");
      st = get_choice (c, v, "cos", NSYS_COS, "sin", NSYS_SIN, &sp->form);
      if (st)
        return st;
      pop (c);
    }
  v = json_object_get (f, "normalise");
  if (v)
    {
      push_key (c, "normalise");
      if (!json_is_boolean (v))
        return fail (c, "must be true or false");
      sp->normalise = json_is_true (v) ? 1 : 0;
      pop (c);
    }
  v = json_object_get (f, "harmonics");
  if (v)
    {
      push_key (c, "harmonics");
      st = get_choice (c, v, "all", HB_ALL, "odd", HB_ODD, &sp->harmonics);
      if (st)
        return st;
      pop (c);
    }
  v = json_object_get (f, "output");
  if (v)
    {
      st = frf_output (c, v, m, sp);
      if (st)
        return st;
    }
  st = frf_range (c, f, sp);
  if (st)
    return st;
  pop (c);
  return CONT_OK;
}

/* Fails with the message msg of iso_mount_nsys, located at the part it
 * concerns: the frf block, or the element "isolator NAME axis X" it
 * names. */
static int
fail_nsys (ctx *c, const iso_mount *m, const char *msg)
{
  const char *q = strstr (msg, "isolator ");
  char axkey[2] = "?";
  size_t i, best = (size_t) -1;
  c->pos.depth = 0;
  if (strncmp (msg, "frf", 3) == 0)
    push_key (c, "frf");
  else
    {
      push_key (c, "isolators");
      for (i = 0; q && i < m->niso; i++)
        {
          size_t nl = strlen (m->iso[i].name);
          if (strncmp (q + 9, m->iso[i].name, nl) == 0
              && strncmp (q + 9 + nl, " axis ", 6) == 0)
            best = i;
        }
      if (best != (size_t) -1)
        {
          const char *ax = q + 9 + strlen (m->iso[best].name) + 6;
          push_index (c, best);
          if (*ax == 'P' || *ax == 'Q' || *ax == 'R')
            {
              axkey[0] = *ax;
              push_key (c, "nonlinear");
              push_key (c, axkey);
            }
        }
    }
  return fail (c, "%s", msg);
}

int
iso_mount_nsys_read_string (const char *text, const char *source,
                            nsys **out, char *err, size_t errlen)
{
  json_t *root;
  ctx c;
  iso_mount *m;
  iso_mount_nlfrf sp;
  int st;
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  st = parse_mount (text, source, err, errlen, &c, &root, &m);
  if (st == CONT_OK && json_is_object (root))
    st = read_frf (&c, root, m, &sp);
  if (st == CONT_OK)
    {
      size_t i;
      for (i = 0; i < m->niso && st == CONT_OK; i++)
        if (m->iso[i].ntab)
          {
            c.pos.depth = 0;
            push_key (&c, "isolators");
            push_index (&c, i);
            push_key (&c, "table");
            st = fail (&c, "frequency tables are not supported by the "
                           "nonlinear system (harmonic balance needs "
                           "frequency-independent stiffness and loss "
                           "factors)");
          }
    }
  if (st == CONT_OK)
    {
      char msg[400];
      st = iso_mount_nsys (m, &sp, out);
      snprintf (msg, sizeof msg, "%s", iso_mount_message (m));
      if (st != CONT_OK && st != CONT_ENOMEM)
        st = fail_nsys (&c, m, msg);
    }
  json_decref (root);
  iso_mount_free (m);
  if (st != CONT_OK)
    {
      if (st == CONT_ENOMEM)
        iso_mount_errf (err, errlen, "out of memory");
      nsys_free (*out);
      *out = NULL;
      return st;
    }
  return CONT_OK;
}

int
iso_mount_nsys_read_file (const char *path, nsys **out, char *err,
                          size_t errlen)
{
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  return read_path (path, 1, out, err, errlen);
}
