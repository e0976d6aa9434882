/* isolators/mount6_json.c -- six-DOF mount: reading the model from JSON
 * (jansson).  Errors name the source, line, column and key path; jansson
 * reports positions of syntax errors, and a small scanner over the text
 * finds the position of a key path for semantic errors.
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
#include "mount6.h"
#include "mount6_internal.h"

#define MAXDEPTH 8

/* One element of a key path: object key (key != NULL) or array index. */
typedef struct
{
  const char *key;
  size_t index;
} path_elem;

typedef struct
{
  const char *text;
  const char *source;
  char *err;
  size_t errlen;
  path_elem path[MAXDEPTH];
  size_t depth;
} ctx;

/* ---- a minimal scanner to locate a key path in the text --------------- */

static const char *
skip_ws (const char *p)
{
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
    p++;
  return p;
}

static const char *
skip_string (const char *p)
{
  /* p at the opening quote */
  p++;
  while (*p && *p != '"')
    {
      if (*p == '\\' && p[1])
        p++;
      p++;
    }
  return *p ? p + 1 : p;
}

static const char *
skip_value (const char *p)
{
  p = skip_ws (p);
  if (*p == '"')
    return skip_string (p);
  if (*p == '{' || *p == '[')
    {
      int level = 0;
      while (*p)
        {
          if (*p == '"')
            {
              p = skip_string (p);
              continue;
            }
          if (*p == '{' || *p == '[')
            level++;
          else if (*p == '}' || *p == ']')
            {
              level--;
              if (level == 0)
                return p + 1;
            }
          p++;
        }
      return p;
    }
  while (*p && *p != ',' && *p != '}' && *p != ']' && *p != ' '
         && *p != '\n' && *p != '\r' && *p != '\t')
    p++;
  return p;
}

/* Position of the value at path[0..n-1]; if an element is missing, the
 * position of the deepest enclosing value that exists. */
static const char *
locate (const char *text, const path_elem *path, size_t n)
{
  const char *p = skip_ws (text);
  size_t i;
  for (i = 0; i < n; i++)
    {
      const char *start = p;
      if (path[i].key)
        {
          size_t klen = strlen (path[i].key);
          int found = 0;
          if (*p != '{')
            return start;
          p = skip_ws (p + 1);
          while (*p == '"')
            {
              const char *k0 = p + 1, *k1 = skip_string (p) - 1;
              int match = (size_t) (k1 - k0) == klen
                          && strncmp (k0, path[i].key, klen) == 0;
              p = skip_ws (k1 + 1);
              if (*p == ':')
                p = skip_ws (p + 1);
              if (match)
                {
                  found = 1;
                  break;
                }
              p = skip_ws (skip_value (p));
              if (*p == ',')
                p = skip_ws (p + 1);
            }
          if (!found)
            return start;
        }
      else
        {
          size_t j;
          if (*p != '[')
            return start;
          p = skip_ws (p + 1);
          for (j = 0; j < path[i].index; j++)
            {
              if (*p == ']' || !*p)
                return start;
              p = skip_ws (skip_value (p));
              if (*p == ',')
                p = skip_ws (p + 1);
            }
          if (*p == ']' || !*p)
            return start;
        }
    }
  return p;
}

static void
line_col (const char *text, const char *p, int *line, int *col)
{
  const char *c;
  *line = 1;
  *col = 1;
  for (c = text; c < p && *c; c++)
    {
      if (*c == '\n')
        {
          (*line)++;
          *col = 1;
        }
      else
        (*col)++;
    }
}

static void
path_string (const path_elem *path, size_t n, char *buf, size_t len)
{
  size_t i, used = 0;
  buf[0] = '\0';
  for (i = 0; i < n && used < len; i++)
    {
      int w;
      if (path[i].key)
        w = snprintf (buf + used, len - used, "%s%s", i ? "." : "",
                      path[i].key);
      else
        w = snprintf (buf + used, len - used, "[%zu]", path[i].index);
      if (w < 0)
        break;
      used += (size_t) w;
    }
  if (n == 0)
    snprintf (buf, len, "(top level)");
}

#if defined(__GNUC__)
__attribute__ ((format (printf, 2, 3)))
#endif
static int
fail (ctx *c, const char *fmt, ...)
{
  char msg[512], key[256];
  int line, col;
  va_list ap;
  va_start (ap, fmt);
  vsnprintf (msg, sizeof msg, fmt, ap);
  va_end (ap);
  line_col (c->text, locate (c->text, c->path, c->depth), &line, &col);
  path_string (c->path, c->depth, key, sizeof key);
  iso_mount_errf (c->err, c->errlen, "%s:%d:%d: key '%s': %s",
                  c->source ? c->source : "<json>", line, col, key, msg);
  return ISO_EPARAM;
}

static void
push_key (ctx *c, const char *key)
{
  if (c->depth < MAXDEPTH)
    {
      c->path[c->depth].key = key;
      c->path[c->depth].index = 0;
    }
  c->depth++;
}

static void
push_index (ctx *c, size_t i)
{
  if (c->depth < MAXDEPTH)
    {
      c->path[c->depth].key = NULL;
      c->path[c->depth].index = i;
    }
  c->depth++;
}

static void
pop (ctx *c)
{
  c->depth--;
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

static int
read_table (ctx *c, const json_t *t, iso_mount_isolator *s)
{
  const json_t *f, *k, *e;
  size_t n, j;
  int st;
  if (!json_is_object (t))
    return fail (c, "must be an object {\"freq_hz\", \"stiffness\", "
                    "\"loss_factor\"}");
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
  push_key (c, "stiffness");
  if (k && (!json_is_array (k) || json_array_size (k) != n))
    return fail (c, "must be an array with one entry per frequency (%zu)",
                 n);
  for (j = 0; j < n; j++)
    {
      if (!k)
        memcpy (s->tab_k + 3 * j, s->k, 3 * sizeof (double));
      else
        {
          push_index (c, j);
          st = get_num_or_vec3 (c, json_array_get (k, j), s->tab_k + 3 * j);
          if (st)
            return st;
          if (s->tab_k[3 * j] < 0 || s->tab_k[3 * j + 1] < 0
              || s->tab_k[3 * j + 2] < 0)
            return fail (c, "stiffness must be >= 0");
          pop (c);
        }
    }
  pop (c);
  push_key (c, "loss_factor");
  if (e && (!json_is_array (e) || json_array_size (e) != n))
    return fail (c, "must be an array with one entry per frequency (%zu)",
                 n);
  for (j = 0; j < n; j++)
    {
      if (!e)
        memcpy (s->tab_eta + 3 * j, s->eta, 3 * sizeof (double));
      else
        {
          push_index (c, j);
          st = get_num_or_vec3 (c, json_array_get (e, j),
                                s->tab_eta + 3 * j);
          if (st)
            return st;
          if (s->tab_eta[3 * j] < 0 || s->tab_eta[3 * j + 1] < 0
              || s->tab_eta[3 * j + 2] < 0)
            return fail (c, "loss factor must be >= 0");
          pop (c);
        }
    }
  pop (c);
  return CONT_OK;
}

static int
read_orientation (ctx *c, const json_t *o, double R[9])
{
  const json_t *zyx, *axes;
  int st;
  if (!json_is_object (o))
    return fail (c, "must be an object {\"zyx_deg\": [psi, theta, phi]} "
                    "or {\"axes\": [[P], [Q], [R]]}");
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

static int
read_isolator (ctx *c, const json_t *v, iso_mount_isolator *s)
{
  const json_t *x;
  int st, a;
  if (!json_is_object (v))
    return fail (c, "each isolator must be an object");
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
  return CONT_OK;
}

static int
read_all (ctx *c, const json_t *root, iso_mount **out)
{
  const json_t *isos, *pts;
  iso_mount *m;
  size_t i, npts;
  int st, what;
  if (!json_is_object (root))
    return fail (c, "the mount file must be a JSON object");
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
  push_key (c, "points");
  for (i = 0; i < npts; i++)
    {
      const json_t *p = json_array_get (pts, i);
      push_index (c, i);
      if (!json_is_object (p))
        return fail (c, "each point must be an object");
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
  /* whole-model checks, located at the part they concern */
  {
    char msg[400];
    size_t idx;
    st = iso_mount_validate_where (m, msg, sizeof msg, &what, &idx);
    if (st == CONT_OK)
      return CONT_OK;
    c->depth = 0;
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
}

int
iso_mount_read_string (const char *text, const char *source,
                       iso_mount **out, char *err, size_t errlen)
{
  json_error_t je;
  json_t *root;
  ctx c;
  iso_mount *m = NULL;
  int st;
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  if (!text)
    return CONT_EINVAL;
  root = json_loads (text, JSON_REJECT_DUPLICATES, &je);
  if (!root)
    {
      iso_mount_errf (err, errlen, "%s:%d:%d: JSON syntax error: %s",
                      source ? source : "<json>", je.line, je.column,
                      je.text);
      return ISO_EPARAM;
    }
  c.text = text;
  c.source = source;
  c.err = err;
  c.errlen = errlen;
  c.depth = 0;
  st = read_all (&c, root, &m);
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
  FILE *fp;
  char *buf = NULL;
  size_t len = 0, cap = 0;
  int st;
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  if (!path)
    return CONT_EINVAL;
  fp = fopen (path, "rb");
  if (!fp)
    {
      iso_mount_errf (err, errlen, "%s: cannot open: %s", path,
                      strerror (errno));
      return CONT_EINVAL;
    }
  for (;;)
    {
      size_t got;
      if (len + 4096 + 1 > cap)
        {
          size_t ncap = cap ? 2 * cap : 8192;
          char *nb = realloc (buf, ncap);
          if (!nb)
            {
              free (buf);
              fclose (fp);
              iso_mount_errf (err, errlen, "out of memory");
              return CONT_ENOMEM;
            }
          buf = nb;
          cap = ncap;
        }
      got = fread (buf + len, 1, 4096, fp);
      len += got;
      if (got < 4096)
        break;
    }
  if (ferror (fp))
    {
      free (buf);
      fclose (fp);
      iso_mount_errf (err, errlen, "%s: read error", path);
      return CONT_EINVAL;
    }
  fclose (fp);
  buf[len] = '\0';
  st = iso_mount_read_string (buf, path, out, err, errlen);
  free (buf);
  return st;
}
