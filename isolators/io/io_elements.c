/* isolators/io/io_elements.c -- the table of nonlinear element forms and
 * their reader, shared by the system-file and mount-file readers (see
 * io_elements.h; the laws are nsys.h's).
 * Part of isocont (libiso). */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "cont.h"
#include "iso.h"
#include "io_elements.h"
#include "iso_io.h"

/* Largest power of a polynomial element (as nsys_validate). */
#define ELEM_MAX_POWER 64
/* 1 + gamma (1 - delta) may be this much below 0 before a slider's spring
 * counts as bistable (the tolerance of nsys_validate) */
#define ELEM_BISTABLE_TOL 1e-12

/* How a key's value is read. */
enum
{
  EK_SCALAR, /* nsys_value: number or parameter name            */
  EK_POLY,   /* {"POWER": coefficient, ...}                      */
  EK_BOOL,   /* true / false (or 1 / 0), an int field            */
  EK_TAYLOR, /* 0 or an odd order 1..15, an int field            */
  EK_SIDES   /* "both", "positive" or "negative", an int field    */
};

/* Range of a scalar. */
enum
{
  ER_ANY,
  ER_POS,    /* > 0  */
  ER_NONNEG, /* >= 0 */
  ER_GT1     /* > 1  */
};

typedef struct
{
  const char *key;
  int how;          /* EK_*                                          */
  size_t off;       /* offset of the field in nsys_element           */
  int range;        /* ER_* (scalars)                                */
  const char *need; /* required: what it is (for "missing"); NULL: optional */
} elem_key;

#define ELEM_KEYS 6

typedef struct
{
  const char *name;
  int kind;
  elem_key keys[ELEM_KEYS + 1]; /* ended by key == NULL */
} elem_type;

#define OFF(f) offsetof (nsys_element, f)
#define K_COEF { "coefficients", EK_POLY, 0, ER_ANY, \
                 "{\"power\": coefficient, ...}" }
#define K_SIGNED { "signed", EK_BOOL, OFF (signed_powers), ER_ANY, NULL }
#define K_K { "k", EK_SCALAR, OFF (k), ER_POS, NULL }
#define K_A { "a", EK_SCALAR, OFF (a), ER_POS, NULL }
#define K_GAMMA { "gamma", EK_SCALAR, OFF (gamma), ER_NONNEG, \
                  "the stiffness ratio of the horizontal springs" }
#define K_DELTA { "delta", EK_SCALAR, OFF (delta), ER_GT1, \
                  "L0 / a of the horizontal springs, > 1" }
#define K_FS { "fs", EK_SCALAR, OFF (fs), ER_POS, "the slip force, > 0" }
#define K_LINEAR { "linear", EK_BOOL, OFF (lin), ER_ANY, NULL }
#define K_TAYLOR { "taylor", EK_TAYLOR, OFF (taylor), ER_ANY, NULL }
#define K_END { NULL, 0, 0, 0, NULL }

/* Every element form: type names, their keys in the order they are read
 * and listed, required or optional, and their ranges. */
static const elem_type types[] = {
  { "polynomial_spring", NSYS_POLY_SPRING, { K_COEF, K_END } },
  { "polynomial_damper", NSYS_POLY_DAMPER, { K_COEF, K_SIGNED, K_END } },
  { "hslds", NSYS_HSLDS,
    { K_K, K_A, K_GAMMA, K_DELTA, K_LINEAR, K_TAYLOR, K_END } },
  { "qzs", NSYS_HSLDS,
    { K_K, K_A, K_GAMMA, K_DELTA, K_LINEAR, K_TAYLOR, K_END } },
  { "geometric_damper", NSYS_GEOM_DAMPER,
    { { "c", EK_SCALAR, OFF (c), ER_NONNEG,
        "the damping coefficient of each horizontal damper" },
      K_A, K_END } },
  { "jenkins", NSYS_JENKINS,
    { { "k", EK_SCALAR, OFF (k), ER_POS,
        "the stiffness of the spring in series with the slider" },
      K_FS, K_END } },
  { "hslds_slider", NSYS_HSLDS_SLIDER,
    { K_K, K_A, K_GAMMA, K_DELTA, K_FS, K_END } },
  { "contact", NSYS_CONTACT,
    { { "k", EK_SCALAR, OFF (k), ER_NONNEG,
        "the contact (penalty) stiffness, >= 0" },
      { "gap", EK_SCALAR, OFF (gap), ER_NONNEG, NULL },
      { "c", EK_SCALAR, OFF (c), ER_NONNEG, NULL },
      { "sides", EK_SIDES, OFF (sides), ER_ANY, NULL }, K_END } },
};
#define NTYPES (sizeof types / sizeof types[0])

static const elem_type *type_of (int kind);

const char *
iso_elem_type_name (int kind)
{
  const elem_type *T = type_of (kind);
  return T != NULL ? T->name : NULL;
}

int
iso_elem_is_comment (const char *key)
{
  return strcmp (key, "comment") == 0 || strcmp (key, "_comment") == 0;
}

/* Appends s to the list buf (used bytes in *used), ", " separated. */
static void
list_add (char *buf, size_t len, size_t *used, const char *sep,
          const char *s)
{
  int w;
  if (*used >= len)
    return;
  w = snprintf (buf + *used, len - *used, "%s%s", *used ? sep : "", s);
  if (w > 0)
    *used += (size_t) w;
}

/* "polynomial_spring, ..., jenkins or hslds_slider" */
static const char *
type_list (char *buf, size_t len)
{
  size_t i, used = 0;
  buf[0] = '\0';
  for (i = 0; i < NTYPES; i++)
    list_add (buf, len, &used, i + 1 == NTYPES ? " or " : ", ",
              types[i].name);
  return buf;
}

int
iso_elem_value (iso_elem_rd *r, const json_t *v, nsys_value *x)
{
  const nsys *S = r->S;
  if (json_is_number (v))
    {
      x->ip = -1;
      x->v = json_number_value (v);
      if (!isfinite (x->v))
        return iso_elem_fail (r, 0, "must be finite");
      return CONT_OK;
    }
  if (json_is_string (v))
    {
      const char *name = json_string_value (v);
      char list[300];
      size_t i, used = 0;
      if (S == NULL)
        return iso_elem_fail (r, 0, "'%s' is not a number (a mount file "
                                    "declares no parameters)", name);
      for (i = 0; i < S->nparams; i++)
        if (strcmp (S->param_names[i], name) == 0)
          {
            x->ip = (int) i;
            x->v = S->param_def[i];
            return CONT_OK;
          }
      if (S->nparams == 0)
        return iso_elem_fail (r, 0, "'%s' is not a parameter (no "
                                    "\"parameters\" are declared)", name);
      list[0] = '\0';
      for (i = 0; i < S->nparams; i++)
        list_add (list, sizeof list, &used, ", ", S->param_names[i]);
      return iso_elem_fail (r, 0, "'%s' is not a declared parameter "
                                  "(declared: %s)", name, list);
    }
  return iso_elem_fail (r, 0, "expected a number or a parameter name");
}

static const elem_type *
find_type (const char *name)
{
  size_t i;
  for (i = 0; i < NTYPES; i++)
    if (strcmp (types[i].name, name) == 0)
      return &types[i];
  return NULL;
}

static const elem_type *
type_of (int kind)
{
  size_t i;
  for (i = 0; i < NTYPES; i++)
    if (types[i].kind == kind)
      return &types[i];
  return NULL;
}

/* No control characters, quotes or backslashes (names go into CSV
 * headers and JSON summaries). */
int
iso_elem_printable (const char *s)
{
  for (; *s; s++)
    if ((unsigned char) *s < 0x20 || *s == '"' || *s == '\\' || *s == 0x7f)
      return 0;
  return 1;
}

/* Every key of v is the type's, "type", "name", a comment or a place. */
static int
check_keys (iso_elem_rd *r, const json_t *v, const elem_type *T)
{
  const char *key;
  json_t *x;
  json_object_foreach ((json_t *) v, key, x)
  {
    size_t i;
    int ok = iso_elem_is_comment (key) || strcmp (key, "type") == 0
             || strcmp (key, "name") == 0;
    for (i = 0; !ok && r->place && r->place[i]; i++)
      ok = strcmp (key, r->place[i]) == 0;
    for (i = 0; !ok && T->keys[i].key; i++)
      ok = strcmp (key, T->keys[i].key) == 0;
    if (!ok)
      {
        char list[400];
        size_t used = 0;
        list[0] = '\0';
        list_add (list, sizeof list, &used, ", ", "type");
        list_add (list, sizeof list, &used, ", ", "name");
        for (i = 0; r->place && r->place[i]; i++)
          list_add (list, sizeof list, &used, ", ", r->place[i]);
        for (i = 0; T->keys[i].key; i++)
          list_add (list, sizeof list, &used, ", ", T->keys[i].key);
        iso_json_push_key (r->pos, key);
        return iso_elem_fail (r, 1, "unknown key (expected one of: %s)",
                              list);
      }
  }
  return CONT_OK;
}

int
iso_elem_begin (iso_elem_rd *r, const json_t *v, nsys_element *e)
{
  const json_t *t, *x;
  const elem_type *T;
  char list[200];
  int st;
  if (!json_is_object (v))
    return iso_elem_fail (r, 0, "expected an element object {\"type\": "
                                "..., ...}");
  t = json_object_get (v, "type");
  iso_json_push_key (r->pos, "type");
  if (!t)
    return iso_elem_fail (r, 0, "missing \"type\" (%s)",
                          type_list (list, sizeof list));
  if (!json_is_string (t))
    return iso_elem_fail (r, 0, "expected a string");
  T = find_type (json_string_value (t));
  if (!T)
    return iso_elem_fail (r, 0, "unknown element type '%s' (%s)",
                          json_string_value (t),
                          type_list (list, sizeof list));
  iso_json_pop (r->pos);
  e->kind = T->kind;
  st = check_keys (r, v, T);
  if (st)
    return st;
  if ((x = json_object_get (v, "name")))
    {
      iso_json_push_key (r->pos, "name");
      if (!json_is_string (x) || json_string_length (x) == 0
          || json_string_length (x) >= NSYS_NAME_MAX
          || !iso_elem_printable (json_string_value (x)))
        return iso_elem_fail (r, 0, "expected a name (1 to %d characters, "
                                    "no quotes or control characters)",
                              NSYS_NAME_MAX - 1);
      snprintf (e->name, sizeof e->name, "%s", json_string_value (x));
      iso_json_pop (r->pos);
    }
  return CONT_OK;
}

/* {"POWER": coefficient, ...} (path of v pushed). */
static int
read_poly (iso_elem_rd *r, const json_t *v, nsys_element *e)
{
  const char *key;
  json_t *x;
  size_t n = 0, j = 0;
  int st;
  if (!json_is_object (v))
    return iso_elem_fail (r, 0, "expected an object {\"power\": "
                                "coefficient, ...}");
  json_object_foreach ((json_t *) v, key, x)
  {
    if (!iso_elem_is_comment (key))
      n++;
  }
  if (n == 0)
    return iso_elem_fail (r, 0, "needs at least one term");
  if (r->max_terms && n > r->max_terms)
    return iso_elem_fail (r, 0, "at most %zu terms (the limit of an "
                                "element on a mount axis)", r->max_terms);
  st = nsys_element_poly (e, n);
  if (st)
    return st == CONT_ENOMEM ? CONT_ENOMEM
                             : iso_elem_fail (r, 0, "cannot allocate");
  json_object_foreach ((json_t *) v, key, x)
  {
    const char *p;
    long pw = 0;
    size_t i;
    if (iso_elem_is_comment (key))
      continue;
    iso_json_push_key (r->pos, key);
    for (p = key; *p >= '0' && *p <= '9'; p++)
      if (pw <= ELEM_MAX_POWER)
        pw = 10 * pw + (*p - '0');
    if (*key == '\0' || *p != '\0' || pw > ELEM_MAX_POWER)
      return iso_elem_fail (r, 1, "a power must be an integer from 0 to %d",
                            ELEM_MAX_POWER);
    for (i = 0; i < j; i++)
      if (e->powers[i] == (int) pw)
        return iso_elem_fail (r, 1, "power %ld is given twice", pw);
    e->powers[j] = (int) pw;
    st = iso_elem_value (r, x, &e->coef[j]);
    if (st)
      return st;
    iso_json_pop (r->pos);
    j++;
  }
  return CONT_OK;
}

/* 0 or an odd order 1..15 (an integral number; path of v pushed). */
static int
read_taylor (iso_elem_rd *r, const json_t *v, int *n)
{
  double d;
  if (!json_is_number (v))
    return iso_elem_fail (r, 0, "expected an integer from 0 to 15");
  d = json_number_value (v);
  if (!(d == floor (d)) || d < 0 || d > 15)
    return iso_elem_fail (r, 0, "expected an integer from 0 to 15");
  if (d != 0 && fmod (d, 2) == 0)
    return iso_elem_fail (r, 0, "the Taylor order must be odd (1, 3, ..., "
                                "15) or 0 for the exact law");
  *n = (int) d;
  return CONT_OK;
}

/* One key's value (path of v pushed). */
static int
read_key (iso_elem_rd *r, const elem_key *k, const json_t *v,
          nsys_element *e)
{
  char *field = (char *) e + k->off;
  switch (k->how)
    {
    case EK_SCALAR:
      return iso_elem_value (r, v, (nsys_value *) (void *) field);
    case EK_POLY:
      return read_poly (r, v, e);
    case EK_BOOL:
      if (json_is_boolean (v))
        *(int *) (void *) field = json_is_true (v) ? 1 : 0;
      else if (json_is_integer (v)
               && (json_integer_value (v) == 0
                   || json_integer_value (v) == 1))
        *(int *) (void *) field = (int) json_integer_value (v);
      else
        return iso_elem_fail (r, 0, "expected true or false");
      return CONT_OK;
    case EK_TAYLOR:
      return read_taylor (r, v, (int *) (void *) field);
    case EK_SIDES:
      {
        static const char *const names[] = { "both", "positive",
                                             "negative" };
        int i;
        for (i = 0; i < 3 && json_is_string (v); i++)
          if (strcmp (json_string_value (v), names[i]) == 0)
            {
              /* NSYS_SIDES_BOTH, _POS, _NEG in this order */
              *(int *) (void *) field = i;
              return CONT_OK;
            }
        return iso_elem_fail (r, 0, "expected \"both\", \"positive\" "
                                    "(a stop at r = gap) or \"negative\" "
                                    "(a stop at r = -gap)");
      }
    default:
      return CONT_OK;
    }
}

/* The range of scalar key k at its value (for a parameter, at its
 * default), located at the key (at the element when it is absent). */
static int
check_range (iso_elem_rd *r, const json_t *v, const elem_key *k,
             const nsys_element *e)
{
  static const char *const rule[] = { "", "> 0", ">= 0", "> 1" };
  const nsys_value *x = (const nsys_value *) (const void *)
                        ((const char *) e + k->off);
  double d = x->v;
  char src[NSYS_NAME_MAX + 20] = "";
  int bad;
  switch (k->range)
    {
    case ER_POS:
      bad = !(d > 0);
      break;
    case ER_NONNEG:
      bad = !(d >= 0);
      break;
    case ER_GT1:
      bad = !(d > 1);
      break;
    default:
      bad = 0;
      break;
    }
  if (!bad)
    return CONT_OK;
  if (x->ip >= 0 && r->S)
    snprintf (src, sizeof src, " (parameter '%s')",
              r->S->param_names[x->ip]);
  if (json_object_get (v, k->key))
    iso_json_push_key (r->pos, k->key);
  return iso_elem_fail (r, 0, "%s = %g%s must be %s", k->key, d, src,
                        rule[k->range]);
}

int
iso_elem_law (iso_elem_rd *r, const json_t *v, nsys_element *e)
{
  const elem_type *T = type_of (e->kind);
  const nsys_value zero = { 0.0, -1 };
  size_t i;
  int st;
  if (T == NULL)
    return iso_elem_fail (r, 0, "unknown element kind %d", e->kind);
  e->k = e->a = e->gamma = e->delta = e->c = e->fs = e->gap = zero;
  e->k.v = 1.0;
  e->a.v = 1.0;
  e->lin = 1;
  e->taylor = 0;
  e->signed_powers = 0;
  e->sides = NSYS_SIDES_BOTH;
  for (i = 0; T->keys[i].key; i++)
    {
      const json_t *x = json_object_get (v, T->keys[i].key);
      if (!x)
        {
          if (T->keys[i].need)
            return iso_elem_fail (r, 0, "missing \"%s\" (%s)",
                                  T->keys[i].key, T->keys[i].need);
          continue;
        }
      iso_json_push_key (r->pos, T->keys[i].key);
      st = read_key (r, &T->keys[i], x, e);
      if (st)
        return st;
      iso_json_pop (r->pos);
    }
  for (i = 0; T->keys[i].key; i++)
    if (T->keys[i].how == EK_SCALAR
        && (st = check_range (r, v, &T->keys[i], e)))
      return st;
  if (e->kind == NSYS_HSLDS_SLIDER
      && 1.0 + e->gamma.v * (1.0 - e->delta.v) < -ELEM_BISTABLE_TOL)
    return iso_elem_fail (r, 0, "gamma = %g with delta = %g is bistable "
                                "(1 + gamma (1 - delta) = %g < 0; the "
                                "slider needs a monotone spring)",
                          e->gamma.v, e->delta.v,
                          1.0 + e->gamma.v * (1.0 - e->delta.v));
  return CONT_OK;
}
