/* isolators/io/nsys_json.c -- reading user-defined n-DOF systems from JSON
 * system files (doc/systems.md; jansson).
 *
 * Part of isocont (libiso).  jansson parses the text and reports the
 * position of syntax errors; the shape of every key is checked here and
 * every error names the source, line, column and key path through the
 * scanner of json_pos.h.  Unknown keys are errors ("comment" and
 * "_comment" are allowed, and ignored, in every object).  The semantics
 * of the values (M positive definite, element parameter ranges, ...) are
 * nsys_validate's; the checks repeated here only locate the literal or
 * parameter that fails in the file.  A file whose top level has
 * "isolators" is a six-DOF mount file: iso_mount_nsys_read_string reads
 * it (iso_io.h).  The elements are read with the element table shared
 * with mount files (io_elements.h).
 */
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
#include "io_elements.h"
#include "json_pos.h"
#include "mount6.h"
#include "nsys.h"

/* Largest number of DOFs (the matrices are dense). */
#define NSYS_JSON_MAX_DOF 4000

typedef struct
{
  iso_json_pos pos;
  char *err;
  size_t errlen;
  nsys *S;
} rd;

/* The message at the current path (fail_key: at its last key rather than
 * at its value); ISO_EPARAM. */
#define fail(r, ...) \
  iso_json_fail (&(r)->pos, 0, (r)->err, (r)->errlen, __VA_ARGS__)
#define fail_key(r, ...) \
  iso_json_fail (&(r)->pos, 1, (r)->err, (r)->errlen, __VA_ARGS__)
#define errf iso_json_errf

#define push_key(r, k) iso_json_push_key (&(r)->pos, (k))
#define push_index(r, i) iso_json_push_index (&(r)->pos, (i))
#define pop(r) iso_json_pop (&(r)->pos)

#define is_comment iso_elem_is_comment

/* Every key of obj must be in the NULL-terminated list (or a comment). */
static int
check_keys (rd *r, const json_t *obj, const char *const allowed[])
{
  const char *key;
  json_t *v;
  json_object_foreach ((json_t *) obj, key, v)
  {
    size_t i;
    int ok = is_comment (key);
    for (i = 0; !ok && allowed[i]; i++)
      ok = strcmp (key, allowed[i]) == 0;
    if (!ok)
      {
        char list[400];
        size_t used = 0, n = 0;
        const char *near;
        while (allowed[n] != NULL)
          n++;
        list[0] = '\0';
        for (i = 0; allowed[i] && used < sizeof list; i++)
          {
            int w = snprintf (list + used, sizeof list - used, "%s%s",
                              i ? ", " : "", allowed[i]);
            if (w < 0)
              break;
            used += (size_t) w;
          }
        near = iso_suggest (key, allowed, n);
        push_key (r, key);
        if (near != NULL)
          return fail_key (r, "unknown key; did you mean '%s'? (expected "
                           "one of: %s)", near, list);
        return fail_key (r, "unknown key (expected one of: %s)", list);
      }
  }
  return CONT_OK;
}

/* Names of DOFs, parameters and elements: 1..NSYS_NAME_MAX-1 characters
 * from [A-Za-z0-9_.]; parameters must not start with a digit or '.'. */
static int
name_ok (const char *s, int param)
{
  const char *p;
  size_t n = strlen (s);
  if (n == 0 || n >= NSYS_NAME_MAX)
    return 0;
  if (param && !((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z')
                 || s[0] == '_'))
    return 0;
  for (p = s; *p; p++)
    if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z')
          || (*p >= '0' && *p <= '9') || *p == '_' || *p == '.'))
      return 0;
  if (param && strchr (s, '.'))
    return 0;
  return 1;
}

#define printable iso_elem_printable

/* ---- typed getters (the value's path is pushed) ----------------------- */

static int
get_double (rd *r, const json_t *v, double *x)
{
  if (!json_is_number (v))
    return fail (r, "expected a number");
  *x = json_number_value (v);
  if (!isfinite (*x))
    return fail (r, "must be finite");
  return CONT_OK;
}

static int
get_int (rd *r, const json_t *v, long lo, long hi, long *x)
{
  json_int_t i;
  if (json_is_real (v))
    {
      double d = json_real_value (v);
      if (!(d == floor (d)) || d < (double) lo || d > (double) hi)
        return fail (r, "expected an integer from %ld to %ld", lo, hi);
      *x = (long) d;
      return CONT_OK;
    }
  if (!json_is_integer (v))
    return fail (r, "expected an integer from %ld to %ld", lo, hi);
  i = json_integer_value (v);
  if (i < lo || i > hi)
    return fail (r, "expected an integer from %ld to %ld (got %" JSON_INTEGER_FORMAT ")",
                 lo, hi, i);
  *x = (long) i;
  return CONT_OK;
}

static int
get_bool (rd *r, const json_t *v, int *b)
{
  if (!json_is_boolean (v))
    return fail (r, "expected true or false");
  *b = json_is_true (v) ? 1 : 0;
  return CONT_OK;
}

/* A number, or a string naming a declared parameter. */
static int
get_value (rd *r, const json_t *v, nsys_value *x)
{
  iso_elem_rd er = { &r->pos, r->err, r->errlen, r->S, 0, NULL };
  return iso_elem_value (&er, v, x);
}

/* Optional member key of obj read as a value (default kept if absent). */
static int
opt_value (rd *r, const json_t *obj, const char *key, nsys_value *x)
{
  const json_t *v = json_object_get (obj, key);
  int st;
  if (!v)
    return CONT_OK;
  push_key (r, key);
  st = get_value (r, v, x);
  if (st == CONT_OK)
    pop (r);
  return st;
}

/* Required member. */
static int
req_value (rd *r, const json_t *obj, const char *key, nsys_value *x,
           const char *what)
{
  if (!json_object_get (obj, key))
    return fail (r, "missing \"%s\" (%s)", key, what);
  return opt_value (r, obj, key, x);
}

/* "cos" | "sin". */
static int
get_form (rd *r, const json_t *v, int *form)
{
  const char *s = json_is_string (v) ? json_string_value (v) : NULL;
  if (s && strcmp (s, "cos") == 0)
    *form = NSYS_COS;
  else if (s && strcmp (s, "sin") == 0)
    *form = NSYS_SIN;
  else
    return fail (r, "expected \"cos\" or \"sin\"");
  return CONT_OK;
}

/* Index of DOF name s, or -1. */
static long
find_dof (const nsys *S, const char *s)
{
  size_t i;
  for (i = 0; i < S->ndof; i++)
    if (strcmp (S->dof_names[i], s) == 0)
      return (long) i;
  return -1;
}

static int
get_dof (rd *r, const json_t *v, size_t *dof)
{
  long i;
  if (!json_is_string (v))
    return fail (r, "expected a DOF name (a string)");
  i = find_dof (r->S, json_string_value (v));
  if (i < 0)
    return fail (r, "'%s' is not a DOF (see \"dofs\")", json_string_value (v));
  *dof = (size_t) i;
  return CONT_OK;
}

/* {"mtx": "FILE"}: the Matrix Market file FILE, relative to the
 * directory of the system file (doc/systems.md, "Matrices from Matrix
 * Market files"). */
static int
get_mtx (rd *r, const json_t *v, double *A)
{
  static const char *const keys[] = { "mtx", NULL };
  const json_t *f = json_object_get (v, "mtx");
  const char *src = r->pos.source, *name, *slash;
  char path[4096], msg[512];
  int st = check_keys (r, v, keys);
  if (st)
    return st;
  push_key (r, "mtx");
  if (!json_is_string (f) || json_string_value (f)[0] == '\0')
    return fail (r, "expected the name of a Matrix Market file");
  name = json_string_value (f);
  slash = (src != NULL && name[0] != '/') ? strrchr (src, '/') : NULL;
  if (slash != NULL)
    snprintf (path, sizeof path, "%.*s/%s", (int) (slash - src), src, name);
  else
    snprintf (path, sizeof path, "%s", name);
  st = nsys_mtx_read (path, r->S->ndof, A, msg, sizeof msg);
  if (st == ISO_EPARAM)
    return fail (r, "%s", msg);
  if (st)
    return st;
  pop (r);
  return CONT_OK;
}

/* ndof x ndof matrix: a number (times the identity), an array of ndof
 * numbers (the diagonal), an array of ndof rows of ndof numbers or
 * {"mtx": FILE}. */
static int
get_matrix (rd *r, const json_t *v, double *A)
{
  size_t n = r->S->ndof, i, j;
  int st;
  if (json_is_object (v) && json_object_get (v, "mtx"))
    return get_mtx (r, v, A);
  if (json_is_number (v))
    {
      double x;
      st = get_double (r, v, &x);
      if (st)
        return st;
      for (i = 0; i < n * n; i++)
        A[i] = 0.0;
      for (i = 0; i < n; i++)
        A[i * n + i] = x;
      return CONT_OK;
    }
  if (!json_is_array (v) || json_array_size (v) != n)
    return fail (r, "expected a %zu x %zu matrix (an array of %zu rows), an "
                    "array of %zu diagonal entries or a number", n, n, n, n);
  if (json_is_number (json_array_get (v, 0)))
    {
      for (i = 0; i < n * n; i++)
        A[i] = 0.0;
      for (i = 0; i < n; i++)
        {
          push_index (r, i);
          st = get_double (r, json_array_get (v, i), &A[i * n + i]);
          if (st)
            return st;
          pop (r);
        }
      return CONT_OK;
    }
  for (i = 0; i < n; i++)
    {
      const json_t *row = json_array_get (v, i);
      push_index (r, i);
      if (!json_is_array (row) || json_array_size (row) != n)
        return fail (r, "expected a row of %zu numbers", n);
      for (j = 0; j < n; j++)
        {
          push_index (r, j);
          st = get_double (r, json_array_get (row, j), &A[i * n + j]);
          if (st)
            return st;
          pop (r);
        }
      pop (r);
    }
  return CONT_OK;
}

/* {dof: number, ...} added into vec (ndof); "base" allowed when wb. */
static int
get_dof_map (rd *r, const json_t *v, double *vec, double *wb, int *any)
{
  const char *key;
  json_t *x;
  if (!json_is_object (v))
    return fail (r, "expected an object {\"DOF\": number, ...}");
  if (any)
    *any = 0;
  json_object_foreach ((json_t *) v, key, x)
  {
    long i;
    double d;
    int st;
    if (is_comment (key))
      continue;
    push_key (r, key);
    if (wb && strcmp (key, "base") == 0)
      {
        st = get_double (r, x, &d);
        if (st)
          return st;
        *wb = d;
        pop (r);
        continue;
      }
    i = find_dof (r->S, key);
    if (i < 0)
      return fail_key (r, "'%s' is not a DOF (see \"dofs\")%s", key,
                       wb ? " or \"base\"" : "");
    st = get_double (r, x, &d);
    if (st)
      return st;
    vec[i] = d;
    if (any && d != 0.0)
      *any = 1;
    pop (r);
  }
  return CONT_OK;
}

/* "weights" wv (the key's parent pushed): the DOF map of get_dof_map
 * into w and *wb, with at least one nonzero DOF weight and a "base"
 * weight only with base motion. */
static int
get_weights (rd *r, const json_t *wv, double *w, double *wb)
{
  int any = 0, st;
  push_key (r, "weights");
  st = get_dof_map (r, wv, w, wb, &any);
  if (st)
    return st;
  if (!any)
    return fail (r, "needs a nonzero weight on at least one DOF");
  if (*wb != 0.0 && !r->S->has_base)
    return fail (r, "a \"base\" weight needs base motion (a \"base\" "
                    "object at the top level)");
  pop (r);
  return CONT_OK;
}

/* ---- sections --------------------------------------------------------- */

static int
read_dofs (rd *r, const json_t *v, size_t *ndof, const json_t **names)
{
  size_t i, j;
  *names = NULL;
  push_key (r, "dofs");
  if (!v)
    return fail (r, "missing \"dofs\" (an array of DOF names, or their "
                    "number)");
  if (json_is_integer (v) || json_is_real (v))
    {
      long n;
      int st = get_int (r, v, 1, NSYS_JSON_MAX_DOF, &n);
      if (st)
        return st;
      *ndof = (size_t) n;
      pop (r);
      return CONT_OK;
    }
  if (!json_is_array (v) || json_array_size (v) == 0)
    return fail (r, "expected a non-empty array of DOF names");
  if (json_array_size (v) > NSYS_JSON_MAX_DOF)
    return fail (r, "at most %d DOFs", NSYS_JSON_MAX_DOF);
  for (i = 0; i < json_array_size (v); i++)
    {
      const json_t *s = json_array_get (v, i);
      const char *n;
      push_index (r, i);
      if (!json_is_string (s))
        return fail (r, "expected a DOF name (a string)");
      n = json_string_value (s);
      if (!name_ok (n, 0))
        return fail (r, "'%s' is not a valid name (1 to %d characters from "
                        "A-Z a-z 0-9 _ .)", n, NSYS_NAME_MAX - 1);
      if (strcmp (n, "ground") == 0 || strcmp (n, "base") == 0)
        return fail (r, "'%s' is reserved (\"between\" uses it for the "
                        "ground / the base motion)", n);
      for (j = 0; j < i; j++)
        if (strcmp (json_string_value (json_array_get (v, j)), n) == 0)
          return fail (r, "DOF '%s' is listed twice", n);
      pop (r);
    }
  *ndof = json_array_size (v);
  *names = v;
  pop (r);
  return CONT_OK;
}

static int
read_params (rd *r, const json_t *v, size_t *np)
{
  const char *key;
  json_t *x;
  size_t n = 0;
  *np = 0;
  if (!v)
    return CONT_OK;
  push_key (r, "parameters");
  if (!json_is_object (v))
    return fail (r, "expected an object {\"name\": default value, ...}");
  json_object_foreach ((json_t *) v, key, x)
  {
    if (is_comment (key))
      continue;
    push_key (r, key);
    if (!name_ok (key, 1))
      return fail_key (r, "'%s' is not a valid parameter name (a letter or "
                          "_, then letters, digits or _; at most %d)",
                       key, NSYS_NAME_MAX - 1);
    if (strcmp (key, "Omega") == 0)
      return fail_key (r, "'Omega' is the excitation frequency, not a "
                          "parameter");
    if (!json_is_number (x))
      return fail (r, "expected the default value (a number)");
    if (!isfinite (json_number_value (x)))
      return fail (r, "must be finite");
    pop (r);
    n++;
  }
  pop (r);
  *np = n;
  return CONT_OK;
}

static int
read_damping (rd *r, const json_t *v)
{
  nsys *S = r->S;
  push_key (r, "C");
  if (json_is_object (v) && !json_object_get (v, "mtx"))
    {
      static const char *const keys[] = { "rayleigh", NULL };
      const json_t *ab = json_object_get (v, "rayleigh");
      int st = check_keys (r, v, keys);
      if (st)
        return st;
      push_key (r, "rayleigh");
      if (!ab || !json_is_array (ab) || json_array_size (ab) != 2)
        return fail (r, "expected {\"rayleigh\": [alpha, beta]} (C = alpha "
                        "M + beta K)");
      push_index (r, 0);
      st = get_value (r, json_array_get (ab, 0), &S->alpha);
      if (st)
        return st;
      pop (r);
      push_index (r, 1);
      st = get_value (r, json_array_get (ab, 1), &S->beta);
      if (st)
        return st;
      pop (r);
      pop (r);
      S->rayleigh = 1;
    }
  else
    {
      int st = get_matrix (r, v, S->C);
      if (st)
        return st;
      S->rayleigh = 0;
    }
  pop (r);
  return CONT_OK;
}

static int
read_base (rd *r, const json_t *v)
{
  static const char *const keys[] = { "amplitude", "form", "stiffness",
                                      "damping", "loss", NULL };
  /* the DOF maps of the base coupling kb, cb, hb */
  static const char *const couplings[3] = { "stiffness", "damping", "loss" };
  nsys *S = r->S;
  double *vec[3];
  const json_t *x;
  size_t k;
  int st;
  if (!v)
    return CONT_OK;
  push_key (r, "base");
  if (!json_is_object (v))
    return fail (r, "expected an object {\"amplitude\", \"form\", "
                    "\"stiffness\", \"damping\", \"loss\"}");
  st = check_keys (r, v, keys);
  if (st)
    return st;
  st = req_value (r, v, "amplitude", &S->base_amp,
                  "the base displacement amplitude Z");
  if (st)
    return st;
  S->base_form = NSYS_COS;
  if ((x = json_object_get (v, "form")))
    {
      push_key (r, "form");
      st = get_form (r, x, &S->base_form);
      if (st)
        return st;
      pop (r);
    }
  vec[0] = S->kb;
  vec[1] = S->cb;
  vec[2] = S->hb;
  for (k = 0; k < 3; k++)
    if ((x = json_object_get (v, couplings[k])))
      {
        push_key (r, couplings[k]);
        st = get_dof_map (r, x, vec[k], NULL, NULL);
        if (st)
          return st;
        pop (r);
      }
  S->has_base = 1;
  pop (r);
  return CONT_OK;
}

/* "between": [A, B] -> r = q_B - q_A ("ground": 0, "base": z). */
static int
read_between (rd *r, const json_t *v, nsys_element *e)
{
  size_t s;
  int ndofs = 0;
  push_key (r, "between");
  if (!json_is_array (v) || json_array_size (v) != 2)
    return fail (r, "expected [A, B] (two DOF names, \"ground\" or \"base\"; "
                    "the element acts on q_B - q_A)");
  for (s = 0; s < 2; s++)
    {
      const json_t *x = json_array_get (v, s);
      double sign = s == 0 ? -1.0 : 1.0;
      const char *n;
      long i;
      push_index (r, s);
      if (!json_is_string (x))
        return fail (r, "expected a DOF name, \"ground\" or \"base\"");
      n = json_string_value (x);
      if (strcmp (n, "ground") == 0)
        ;
      else if (strcmp (n, "base") == 0)
        {
          if (!r->S->has_base)
            return fail (r, "\"base\" needs base motion (a \"base\" object "
                            "at the top level)");
          e->wb += sign;
        }
      else if ((i = find_dof (r->S, n)) >= 0)
        {
          e->w[i] += sign;
          ndofs++;
        }
      else
        return fail (r, "'%s' is not a DOF (see \"dofs\"), \"ground\" or "
                        "\"base\"", n);
      pop (r);
    }
  if (strcmp (json_string_value (json_array_get (v, 0)),
              json_string_value (json_array_get (v, 1))) == 0)
    return fail (r, "the two sides are the same");
  if (ndofs == 0)
    return fail (r, "at least one side must be a DOF");
  pop (r);
  return CONT_OK;
}

static int
read_element (rd *r, const json_t *v, size_t idx, nsys_element *e)
{
  static const char *const place[] = { "between", "weights", NULL };
  iso_elem_rd er = { &r->pos, r->err, r->errlen, r->S, 0, place };
  const nsys *S = r->S;
  const json_t *bw, *ww;
  int st;
  size_t i;

  snprintf (e->name, sizeof e->name, "elements[%zu]", idx);
  st = iso_elem_begin (&er, v, e);
  if (st)
    return st;
  for (i = 0; i < idx; i++)
    if (strcmp (S->elem[i].name, e->name) == 0)
      {
        push_key (r, "name");
        return fail (r, "element name '%s' is used twice", e->name);
      }

  /* where it acts */
  bw = json_object_get (v, "between");
  ww = json_object_get (v, "weights");
  if (bw && ww)
    {
      push_key (r, "weights");
      return fail_key (r, "give either \"between\" or \"weights\", not "
                          "both");
    }
  if (!bw && !ww)
    return fail (r, "missing \"between\": [A, B] (or \"weights\": {DOF: w, "
                    "..., \"base\": wb})");
  for (i = 0; i < S->ndof; i++)
    e->w[i] = 0.0;
  e->wb = 0.0;
  if (bw)
    {
      st = read_between (r, bw, e);
      if (st)
        return st;
    }
  else
    {
      st = get_weights (r, ww, e->w, &e->wb);
      if (st)
        return st;
    }
  return iso_elem_law (&er, v, e);
}

static int
read_forcing (rd *r, const json_t *v, size_t idx, nsys_force *f)
{
  static const char *const keys[] = { "dof", "amplitude", "form",
                                      "omega_power", NULL };
  const json_t *x;
  int st;
  (void) idx;
  f->amp.v = 0.0;
  f->amp.ip = -1;
  if (!json_is_object (v))
    return fail (r, "expected a force {\"dof\", \"amplitude\", \"form\", "
                    "\"omega_power\"}");
  st = check_keys (r, v, keys);
  if (st)
    return st;
  x = json_object_get (v, "dof");
  if (!x)
    return fail (r, "missing \"dof\" (the DOF the force acts on)");
  push_key (r, "dof");
  st = get_dof (r, x, &f->dof);
  if (st)
    return st;
  pop (r);
  st = req_value (r, v, "amplitude", &f->amp, "the force amplitude F");
  if (st)
    return st;
  f->form = NSYS_COS;
  if ((x = json_object_get (v, "form")))
    {
      push_key (r, "form");
      st = get_form (r, x, &f->form);
      if (st)
        return st;
      pop (r);
    }
  f->omega_power = 0;
  if ((x = json_object_get (v, "omega_power")))
    {
      long n;
      push_key (r, "omega_power");
      st = get_int (r, x, 0, 2, &n);
      if (st)
        return st;
      f->omega_power = (int) n;
      pop (r);
    }
  return CONT_OK;
}

/* The output when "output" is absent: the only DOF (an error if there
 * are more). */
static int
output_default (rd *r)
{
  nsys *S = r->S;
  if (S->ndof != 1)
    return fail (r, "missing \"output\" (the DOF, or {\"weights\": ...}, "
                    "whose first harmonic is A1)");
  S->w_out[0] = 1.0;
  snprintf (S->out_name, sizeof S->out_name, "%s", S->dof_names[0]);
  return CONT_OK;
}

/* The output's "dof" dv or "weights" wv (one of them given); rel: it is
 * relative to the base. */
static int
output_target (rd *r, const json_t *dv, const json_t *wv, int rel)
{
  nsys *S = r->S;
  int st;
  if (dv)
    {
      size_t d;
      push_key (r, "dof");
      st = get_dof (r, dv, &d);
      if (st)
        return st;
      S->w_out[d] = 1.0;
      snprintf (S->out_name, sizeof S->out_name, "%.*s%s",
                NSYS_NAME_MAX - 6, S->dof_names[d], rel ? "-base" : "");
      pop (r);
    }
  else
    {
      st = get_weights (r, wv, S->w_out, &S->wb_out);
      if (st)
        return st;
      if (S->wb_out != 0.0 && rel)
        {
          push_key (r, "weights");
          return fail (r, "give either a \"base\" weight or "
                          "\"relative_to_base\", not both");
        }
      snprintf (S->out_name, sizeof S->out_name, "combination");
    }
  return CONT_OK;
}

/* The output's "normalise" x: "base" or "none". */
static int
output_normalise (rd *r, const json_t *x)
{
  nsys *S = r->S;
  const char *s = json_is_string (x) ? json_string_value (x) : NULL;
  push_key (r, "normalise");
  if (s && strcmp (s, "base") == 0)
    {
      if (!S->has_base)
        return fail (r, "\"base\" needs base motion (a \"base\" object "
                        "at the top level)");
      S->normalise_base = 1;
    }
  else if (s && strcmp (s, "none") == 0)
    S->normalise_base = 0;
  else
    return fail (r, "expected \"base\" (A1 = |Y1| / Z) or \"none\"");
  pop (r);
  return CONT_OK;
}

/* The output's "name" x (replaces the name made from the DOF). */
static int
output_name (rd *r, const json_t *x)
{
  nsys *S = r->S;
  push_key (r, "name");
  if (!json_is_string (x) || json_string_length (x) == 0
      || json_string_length (x) >= NSYS_NAME_MAX
      || !printable (json_string_value (x))
      || strchr (json_string_value (x), ','))
    return fail (r, "expected a name (1 to %d characters, no quotes, "
                    "commas or control characters)", NSYS_NAME_MAX - 1);
  snprintf (S->out_name, sizeof S->out_name, "%s", json_string_value (x));
  pop (r);
  return CONT_OK;
}

/* Reads "output" v (NULL: absent): a DOF name or an object with "dof" or
 * "weights", "relative_to_base", "normalise" and "name". */
static int
read_output (rd *r, const json_t *v)
{
  static const char *const keys[] = { "dof", "weights", "relative_to_base",
                                      "normalise", "name", NULL };
  nsys *S = r->S;
  const json_t *x, *dv, *wv;
  size_t i;
  int st, rel = 0;
  for (i = 0; i < S->ndof; i++)
    S->w_out[i] = 0.0;
  S->wb_out = 0.0;
  S->normalise_base = S->has_base;
  if (!v)
    return output_default (r);
  push_key (r, "output");
  if (json_is_string (v))
    {
      size_t d;
      st = get_dof (r, v, &d);
      if (st)
        return st;
      S->w_out[d] = 1.0;
      snprintf (S->out_name, sizeof S->out_name, "%s", S->dof_names[d]);
      pop (r);
      return CONT_OK;
    }
  if (!json_is_object (v))
    return fail (r, "expected a DOF name or an object {\"dof\" or "
                    "\"weights\", \"relative_to_base\", \"normalise\", "
                    "\"name\"}");
  st = check_keys (r, v, keys);
  if (st)
    return st;
  dv = json_object_get (v, "dof");
  wv = json_object_get (v, "weights");
  if (dv && wv)
    {
      push_key (r, "weights");
      return fail_key (r, "give either \"dof\" or \"weights\", not both");
    }
  if (!dv && !wv)
    return fail (r, "needs \"dof\" or \"weights\"");
  if ((x = json_object_get (v, "relative_to_base")))
    {
      push_key (r, "relative_to_base");
      st = get_bool (r, x, &rel);
      if (st)
        return st;
      if (rel && !S->has_base)
        return fail (r, "needs base motion (a \"base\" object at the top "
                        "level)");
      pop (r);
    }
  st = output_target (r, dv, wv, rel);
  if (st)
    return st;
  if (rel)
    S->wb_out = -1.0;
  if ((x = json_object_get (v, "normalise")))
    {
      st = output_normalise (r, x);
      if (st)
        return st;
    }
  if ((x = json_object_get (v, "name")))
    {
      st = output_name (r, x);
      if (st)
        return st;
    }
  pop (r);
  return CONT_OK;
}

static int
read_options (rd *r, const json_t *root)
{
  nsys *S = r->S;
  const json_t *x;
  int st;
  S->harmonics = HB_ALL;
  if ((x = json_object_get (root, "harmonics")))
    {
      const char *s = json_is_string (x) ? json_string_value (x) : NULL;
      push_key (r, "harmonics");
      if (s && strcmp (s, "all") == 0)
        S->harmonics = HB_ALL;
      else if (s && strcmp (s, "odd") == 0)
        S->harmonics = HB_ODD;
      else
        return fail (r, "expected \"all\" or \"odd\"");
      pop (r);
    }
  if ((x = json_object_get (root, "condense")))
    {
      const char *s = json_is_string (x) ? json_string_value (x) : NULL;
      push_key (r, "condense");
      if (s && strcmp (s, "auto") == 0)
        S->condense = NSYS_COND_AUTO;
      else if (s && strcmp (s, "on") == 0)
        S->condense = NSYS_COND_ON;
      else if (s && strcmp (s, "off") == 0)
        S->condense = NSYS_COND_OFF;
      else
        return fail (r, "expected \"auto\", \"on\" or \"off\"");
      pop (r);
    }
  if ((x = json_object_get (root, "condense_modes")))
    {
      long n;
      push_key (r, "condense_modes");
      st = get_int (r, x, 1, 100000, &n);
      if (st)
        return st;
      S->cond_modes = (size_t) n;
      pop (r);
    }
  if ((x = json_object_get (root, "nt_min")))
    {
      long n;
      push_key (r, "nt_min");
      st = get_int (r, x, 0, 65536, &n);
      if (st)
        return st;
      S->nt_min = (size_t) n;
      pop (r);
    }
  if ((x = json_object_get (root, "range")))
    {
      double w[2];
      size_t i;
      push_key (r, "range");
      if (!json_is_array (x) || json_array_size (x) != 2)
        return fail (r, "expected [W0, W1] (Omega, rad per unit time)");
      for (i = 0; i < 2; i++)
        {
          push_index (r, i);
          st = get_double (r, json_array_get (x, i), &w[i]);
          if (st)
            return st;
          pop (r);
        }
      if (!(w[0] > 0 && w[0] < w[1]))
        return fail (r, "needs 0 < W0 < W1 (got [%g, %g])", w[0], w[1]);
      S->range[0] = w[0];
      S->range[1] = w[1];
      pop (r);
    }
  return CONT_OK;
}

/* Locates a message of nsys_validate: at the element, force or section
 * it names ("element 'NAME': ...", "force 2 on 'x': ...", "M: ..."),
 * else at the top level. */
static int
fail_validate (rd *r, const char *msg)
{
  static const struct
  {
    const char *prefix, *key, *sub;
  } secs[] = { { "M:", "M", NULL },
               { "K:", "K", NULL },
               { "C:", "C", NULL },
               { "Hs:", "H", NULL },
               { "base coupling kb", "base", "stiffness" },
               { "base coupling cb", "base", "damping" },
               { "base coupling hb", "base", "loss" },
               { "base", "base", NULL },
               { "output", "output", NULL },
               { "harmonics", "harmonics", NULL },
               { "range", "range", NULL },
               { "nt_min", "nt_min", NULL },
               { "parameter", "parameters", NULL },
               { "DOF", "dofs", NULL },
               { NULL, NULL, NULL } };
  size_t i;
  char q[NSYS_NAME_MAX + 16];
  r->pos.depth = 0;
  for (i = 0; i < r->S->nelem; i++)
    {
      snprintf (q, sizeof q, "element '%s'", r->S->elem[i].name);
      if (strstr (msg, q))
        {
          push_key (r, "elements");
          push_index (r, i);
          return fail (r, "%s", msg);
        }
    }
  if (strncmp (msg, "force ", 6) == 0)
    {
      unsigned long k = strtoul (msg + 6, NULL, 10);
      if (k >= 1 && k <= r->S->nforce)
        {
          push_key (r, "forcing");
          push_index (r, (size_t) (k - 1));
          return fail (r, "%s", msg);
        }
    }
  for (i = 0; secs[i].prefix; i++)
    if (strncmp (msg, secs[i].prefix, strlen (secs[i].prefix)) == 0)
      {
        push_key (r, secs[i].key);
        if (secs[i].sub)
          push_key (r, secs[i].sub);
        break;
      }
  return fail (r, "%s", msg);
}

/* The top-level values that size the system, read before it exists. */
typedef struct
{
  size_t ndof, np, nel, nf;
  const json_t *names, *pv, *ev, *fv;
} shape;

/* Checks the top-level keys and "description"; reads the DOFs, the
 * parameters and the lengths of "elements" and "forcing" into *sh. */
static int
read_shape (rd *r, const json_t *root, shape *sh)
{
  static const char *const keys[] = { "dofs", "M", "C", "K", "H",
    "parameters", "elements", "forcing", "base", "output", "harmonics",
    "nt_min", "range", "description", "condense", "condense_modes", NULL };
  const json_t *x;
  int st;

  sh->ndof = sh->np = sh->nel = sh->nf = 0;
  sh->names = sh->pv = sh->ev = sh->fv = NULL;
  st = check_keys (r, root, keys);
  if (st)
    return st;
  if ((x = json_object_get (root, "description")) && !json_is_string (x))
    {
      push_key (r, "description");
      return fail (r, "expected a string");
    }
  st = read_dofs (r, json_object_get (root, "dofs"), &sh->ndof, &sh->names);
  if (st)
    return st;
  sh->pv = json_object_get (root, "parameters");
  st = read_params (r, sh->pv, &sh->np);
  if (st)
    return st;
  sh->ev = json_object_get (root, "elements");
  if (sh->ev)
    {
      push_key (r, "elements");
      if (!json_is_array (sh->ev))
        return fail (r, "expected an array of elements");
      sh->nel = json_array_size (sh->ev);
      pop (r);
    }
  sh->fv = json_object_get (root, "forcing");
  if (sh->fv)
    {
      push_key (r, "forcing");
      if (!json_is_array (sh->fv))
        return fail (r, "expected an array of forces");
      sh->nf = json_array_size (sh->fv);
      pop (r);
    }
  return CONT_OK;
}

/* Allocates the system of shape sh into *out and r->S, with its base
 * and output vectors, DOF names and parameter names and defaults. */
static int
alloc_system (rd *r, const shape *sh, nsys **out)
{
  size_t ndof = sh->ndof, i;
  nsys *S = nsys_alloc (ndof, sh->nel, sh->nf, sh->np);
  if (!S)
    return CONT_ENOMEM;
  *out = S;
  r->S = S;
  if (!S->kb)
    S->kb = calloc (ndof, sizeof (double));
  if (!S->cb)
    S->cb = calloc (ndof, sizeof (double));
  if (!S->hb)
    S->hb = calloc (ndof, sizeof (double));
  if (!S->w_out)
    S->w_out = calloc (ndof, sizeof (double));
  if (!S->kb || !S->cb || !S->hb || !S->w_out)
    return CONT_ENOMEM;
  for (i = 0; i < ndof; i++)
    {
      if (sh->names)
        snprintf (S->dof_names[i], NSYS_NAME_MAX, "%s",
                  json_string_value (json_array_get (sh->names, i)));
      else
        snprintf (S->dof_names[i], NSYS_NAME_MAX, "x%zu", i + 1);
    }
  if (sh->np)
    {
      const char *key;
      json_t *v;
      i = 0;
      json_object_foreach ((json_t *) sh->pv, key, v)
      {
        if (is_comment (key))
          continue;
        snprintf (S->param_names[i], NSYS_NAME_MAX, "%s", key);
        S->param_def[i] = json_number_value (v);
        i++;
      }
    }
  return CONT_OK;
}

/* Diagonal masses that cannot be meant, in the file's units: outside
 * [NSYS_JSON_MASS_MIN, NSYS_JSON_MASS_MAX] the scaled equations overflow
 * or lose all precision (a subnormal mass makes M^-1 infinite). */
#define NSYS_JSON_MASS_MIN 1e-12
#define NSYS_JSON_MASS_MAX 1e9

/* The positive diagonal entries of S->M (read from v) lie in the range
 * above, the failure located at the entry (zero and negative ones are
 * left to the positive-definiteness check). */
static int
check_masses (rd *r, const json_t *v)
{
  const nsys *S = r->S;
  size_t n = S->ndof, i;
  for (i = 0; i < n; i++)
    {
      double d = S->M[i * n + i];
      if (!(d > 0) || (d >= NSYS_JSON_MASS_MIN && d <= NSYS_JSON_MASS_MAX))
        continue;
      if (json_is_array (v))
        {
          push_index (r, i);
          if (!json_is_number (json_array_get (v, 0)))
            push_index (r, i);
        }
      return fail (r, "mass of DOF '%s' is %g: a diagonal mass must lie in "
                      "[%g, %g] in the file's units (rescale the units: "
                      "doc/systems.md, \"Top level\")",
                   S->dof_names[i], d, NSYS_JSON_MASS_MIN,
                   NSYS_JSON_MASS_MAX);
    }
  return CONT_OK;
}

/* Reads the matrices "M" (required), "K", "C" and "H" (zero K and C,
 * no H, when absent). */
static int
read_matrices (rd *r, const json_t *root)
{
  nsys *S = r->S;
  size_t n2 = S->ndof * S->ndof, i;
  const json_t *x;
  int st;
  x = json_object_get (root, "M");
  push_key (r, "M");
  if (!x)
    return fail (r, "missing \"M\" (the mass matrix)");
  st = get_matrix (r, x, S->M);
  if (st == CONT_OK)
    st = check_masses (r, x);
  if (st)
    return st;
  pop (r);
  if ((x = json_object_get (root, "K")))
    {
      push_key (r, "K");
      st = get_matrix (r, x, S->K);
      if (st)
        return st;
      pop (r);
    }
  else
    for (i = 0; i < n2; i++)
      S->K[i] = 0.0;
  S->rayleigh = 0;
  S->alpha.v = S->beta.v = 0.0;
  S->alpha.ip = S->beta.ip = -1;
  if ((x = json_object_get (root, "C")))
    {
      st = read_damping (r, x);
      if (st)
        return st;
    }
  else
    for (i = 0; i < n2; i++)
      S->C[i] = 0.0;
  if ((x = json_object_get (root, "H")))
    {
      if (!S->Hs)
        S->Hs = malloc (n2 * sizeof (double));
      if (!S->Hs)
        return CONT_ENOMEM;
      push_key (r, "H");
      st = get_matrix (r, x, S->Hs);
      if (st)
        return st;
      pop (r);
    }
  return CONT_OK;
}

/* Reads the entries of the arrays "elements" and "forcing" of sh. */
static int
read_lists (rd *r, const shape *sh)
{
  nsys *S = r->S;
  size_t i;
  int st;
  push_key (r, "elements");
  for (i = 0; i < sh->nel; i++)
    {
      push_index (r, i);
      st = read_element (r, json_array_get (sh->ev, i), i, &S->elem[i]);
      if (st)
        return st;
      pop (r);
    }
  pop (r);
  push_key (r, "forcing");
  for (i = 0; i < sh->nf; i++)
    {
      push_index (r, i);
      st = read_forcing (r, json_array_get (sh->fv, i), i, &S->force[i]);
      if (st)
        return st;
      pop (r);
    }
  pop (r);
  return CONT_OK;
}

/* Reads the whole system file root into *out (allocated on the way;
 * the caller frees it on an error) and validates it. */
static int
read_system (rd *r, const json_t *root, nsys **out)
{
  shape sh;
  nsys *S;
  int st;

  st = read_shape (r, root, &sh);
  if (st)
    return st;
  st = alloc_system (r, &sh, out);
  if (st)
    return st;
  S = r->S;
  st = read_matrices (r, root);
  if (st)
    return st;

  /* base (before the elements and output that may refer to it) */
  S->has_base = 0;
  S->base_amp.v = 0.0;
  S->base_amp.ip = -1;
  S->base_form = NSYS_COS;
  st = read_base (r, json_object_get (root, "base"));
  if (st)
    return st;

  st = read_lists (r, &sh);
  if (st)
    return st;
  st = read_output (r, json_object_get (root, "output"));
  if (st)
    return st;
  st = read_options (r, root);
  if (st)
    return st;
  if (sh.nf == 0 && !S->has_base)
    return fail (r, "no excitation: give \"forcing\" or \"base\"");

  {
    char msg[400];
    msg[0] = '\0';
    st = nsys_validate (S, msg, sizeof msg);
    if (st == CONT_ENOMEM)
      return st;
    if (st != CONT_OK)
      return fail_validate (r, msg[0] ? msg : "invalid system");
  }
  return CONT_OK;
}

int
nsys_read_string (const char *text, const char *source, nsys **out,
                  char *err, size_t errlen)
{
  json_t *root;
  rd r;
  nsys *S = NULL;
  int st;
  if (err && errlen)
    err[0] = '\0';
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  if (!text)
    return CONT_EINVAL;
  root = iso_json_parse (text, source, err, errlen);
  if (!root)
    return ISO_EPARAM;
  iso_json_pos_init (&r.pos, text, source);
  r.err = err;
  r.errlen = errlen;
  r.S = NULL;
  if (!json_is_object (root))
    st = fail (&r, "a system file is a JSON object {\"dofs\", \"M\", "
                   "\"K\", ...}");
  else if (json_object_get (root, "isolators"))
    {
      /* a six-DOF mount file (iso_io.h): its own reader builds
       * the nonlinear system */
      json_decref (root);
      return iso_mount_nsys_read_string (text, source, out, err, errlen);
    }
  else
    st = read_system (&r, root, &S);
  json_decref (root);
  if (st != CONT_OK)
    {
      if (st == CONT_ENOMEM)
        errf (err, errlen, "%s: out of memory", source ? source : "<json>");
      else if (err && errlen && err[0] == '\0')
        errf (err, errlen, "%s: invalid system file (status %d)",
              source ? source : "<json>", st);
      nsys_free (S);
      return st;
    }
  *out = S;
  return CONT_OK;
}

int
nsys_read_file (const char *path, nsys **out, char *err, size_t errlen)
{
  char *buf;
  size_t len;
  int st;
  if (err && errlen)
    err[0] = '\0';
  if (!out)
    return CONT_EINVAL;
  *out = NULL;
  if (!path)
    return CONT_EINVAL;
  st = iso_json_slurp (path, &buf, &len, err, errlen);
  if (st)
    return st;
  if (strlen (buf) != len)
    {
      free (buf);
      errf (err, errlen, "%s: not a text file (contains a NUL byte)", path);
      return ISO_EPARAM;
    }
  st = nsys_read_string (buf, path, out, err, errlen);
  free (buf);
  return st;
}
