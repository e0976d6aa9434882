/* tests/t_io_elements.c -- the one table of nonlinear element forms: every
 * form (every type, every way of giving its values: numbers, parameter
 * names, optional keys, comments) is fed to both readers, the system-file
 * reader (nsys_read_string, an element of "elements") and the mount-file
 * reader (iso_mount_read_string, an element on axis R of an isolator).
 * Both must accept the same forms with the same values and refuse the
 * same malformed forms with the same message at the same place in the
 * element.  The forms a mount cannot take (doc/mount-nonlinear.md) are
 * checked to be refused by it with their message: parameter names (a
 * mount file declares no parameters), more than ISO_MOUNT_NL_MAXTERMS
 * polynomial terms, and a spring whose small-amplitude stiffness is
 * negative. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

/* The element starts at column 1 of a line in both documents, so a
 * position inside it has the same column and the same line offset. */
#define SYS_HEAD                                                            \
  "{\"dofs\": [\"x\"], \"M\": 1, \"parameters\": {\"kp\": 3, \"dp\": 2.5},\n" \
  " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}],\n"                   \
  " \"elements\": [\n"
#define SYS_LINE 4 /* line of the element */
#define MOUNT_HEAD                                                          \
  "{\"body\": {\"mass\": 10, \"inertia\": {\"Ixx\": 1, \"Iyy\": 1, "        \
  "\"Izz\": 1, \"Ixy\": 0, \"Iyz\": 0, \"Ixz\": 0}},\n"                     \
  " \"isolators\": [\n"                                                     \
  "  {\"name\": \"A\", \"position\": [0.1, 0.1, 0], \"stiffness\": 1000,\n" \
  "   \"nonlinear\": {\"R\":\n"
#define MOUNT_LINE 5
#define MOUNT_TAIL                                                          \
  "}},\n"                                                                   \
  "  {\"name\": \"B\", \"position\": [-0.1, 0.1, 0], \"stiffness\": 1000},\n" \
  "  {\"name\": \"C\", \"position\": [0.1, -0.1, 0], \"stiffness\": 1000},\n" \
  "  {\"name\": \"D\", \"position\": [-0.1, -0.1, 0], \"stiffness\": 1000}]}\n"

/* An element: its keys without braces (wrapped as {KEYS} and, in a system
 * file, given "between"), or raw (the whole element text). */
typedef struct
{
  const char *keys;
  int raw;
} form;

static char *
sys_text (const form *f)
{
  static char buf[2048];
  if (f->raw)
    snprintf (buf, sizeof buf, SYS_HEAD "%s]}\n", f->keys);
  else
    snprintf (buf, sizeof buf,
              SYS_HEAD "{%s,\n  \"between\": [\"ground\", \"x\"]}]}\n",
              f->keys);
  return buf;
}

static char *
mount_text (const form *f)
{
  static char buf[2048];
  snprintf (buf, sizeof buf, MOUNT_HEAD "%s%s%s" MOUNT_TAIL,
            f->raw ? "" : "{", f->keys, f->raw ? "" : "}");
  return buf;
}

/* ---- comparing what both readers made --------------------------------- */

static int
same_values (const nsys_element *e, const iso_mount_nl *d, char *why,
             size_t len)
{
  size_t t;
  int kind = e->kind;
  if (kind != d->kind)
    return snprintf (why, len, "kind %d / %d", kind, d->kind), 0;
  if (kind == NSYS_POLY_SPRING || kind == NSYS_POLY_DAMPER)
    {
      if (e->nterms != d->nterms)
        return snprintf (why, len, "terms %zu / %zu", e->nterms, d->nterms),
               0;
      for (t = 0; t < e->nterms; t++)
        if (e->powers[t] != d->powers[t] || e->coef[t].ip >= 0
            || e->coef[t].v != d->coef[t])
          return snprintf (why, len, "term %zu", t), 0;
      if (e->signed_powers != d->signed_powers)
        return snprintf (why, len, "signed"), 0;
      return 1;
    }
  if (kind != NSYS_GEOM_DAMPER && e->k.v != d->k)
    return snprintf (why, len, "k %g / %g", e->k.v, d->k), 0;
  if (kind != NSYS_JENKINS && e->a.v != d->a)
    return snprintf (why, len, "a %g / %g", e->a.v, d->a), 0;
  if (e->gamma.v != d->gamma || e->delta.v != d->delta || e->c.v != d->c
      || e->fs.v != d->fs)
    return snprintf (why, len, "gamma, delta, c or fs"), 0;
  if (e->lin != d->lin || e->taylor != d->taylor)
    return snprintf (why, len, "linear %d / %d, taylor %d / %d", e->lin,
                     d->lin, e->taylor, d->taylor), 0;
  if (e->k.ip >= 0 || e->a.ip >= 0 || e->gamma.ip >= 0 || e->delta.ip >= 0
      || e->c.ip >= 0 || e->fs.ip >= 0)
    return snprintf (why, len, "a parameter reference"), 0;
  return 1;
}

/* Both read the form; the values agree. */
static void
accept_both (const form *f, const char *what)
{
  char err[600], err2[600], why[128] = "";
  nsys *S = NULL;
  iso_mount *m = NULL;
  int s1 = nsys_read_string (sys_text (f), "s", &S, err, sizeof err);
  int s2 = iso_mount_read_string (mount_text (f), "m", &m, err2, sizeof err2);
  int ok = s1 == CONT_OK && s2 == CONT_OK
           && same_values (&S->elem[0], &m->iso[0].nl[2][0], why, sizeof why);
  tap_ok (ok, "accepted by both, same values: %s", what);
  if (!ok)
    tap_diag ("system %d (%s), mount %d (%s), %s", s1, s1 ? err : "ok", s2,
              s2 ? err2 : "ok", why);
  nsys_free (S);
  iso_mount_free (m);
}

/* The position and text of a message "SRC:L:C: key PATH: MSG" relative to
 * the element: line offset from line0, column, the path after the
 * element's (keys unquoted) and the message, as "dL:C PATH: MSG". */
static void
relative (const char *err, int line0, const char *elem_path, char *out,
          size_t len)
{
  const char *p = strchr (err, ':'), *k, *msg;
  char path[256];
  size_t i, j = 0;
  int line = 0, col = 0;
  if (!p || sscanf (p + 1, "%d:%d", &line, &col) != 2
      || !(k = strstr (err, ": key ")))
    {
      snprintf (out, len, "unparsed: %s", err);
      return;
    }
  k += 6;
  msg = strstr (k, ": ");
  if (!msg)
    {
      snprintf (out, len, "unparsed: %s", err);
      return;
    }
  for (i = 0; k + i < msg && j + 1 < sizeof path; i++)
    if (k[i] != '"' && k[i] != '\'')
      path[j++] = k[i];
  path[j] = '\0';
  if (strncmp (path, elem_path, strlen (elem_path)) != 0)
    {
      snprintf (out, len, "outside the element: %s", err);
      return;
    }
  snprintf (out, len, "%d:%d %s: %s", line - line0, col,
            path + strlen (elem_path), msg + 2);
}

/* Removes the first occurrence of cut from s. */
static void
remove_text (char *s, const char *cut)
{
  char *p = strstr (s, cut);
  if (p)
    memmove (p, p + strlen (cut), strlen (p + strlen (cut)) + 1);
}

/* Both refuse the form, with the same message at the same place. */
static void
refuse_both (const form *f, const char *what)
{
  char err[600], err2[600], r1[700], r2[700];
  nsys *S = NULL;
  iso_mount *m = NULL;
  int s1 = nsys_read_string (sys_text (f), "s", &S, err, sizeof err);
  int s2 = iso_mount_read_string (mount_text (f), "m", &m, err2, sizeof err2);
  int ok;
  relative (err, SYS_LINE, "elements[0]", r1, sizeof r1);
  relative (err2, MOUNT_LINE, "isolators[0].nonlinear.R", r2, sizeof r2);
  /* where an element acts is the reader's: a system file also allows
   * "between" and "weights" */
  remove_text (r1, "between, weights, ");
  ok = s1 == ISO_EPARAM && s2 == ISO_EPARAM && strcmp (r1, r2) == 0;
  tap_ok (ok, "refused by both: %s -> %s", what, r2);
  if (!ok)
    tap_diag ("system %d '%s', mount %d '%s'", s1, err, s2, err2);
  nsys_free (S);
  iso_mount_free (m);
}

/* The system file accepts the form (with parameter ip at value v when
 * ip >= 0); the mount refuses it with a message containing want. */
static void
system_only (const form *f, const char *what, const char *want)
{
  char err[600], err2[600];
  nsys *S = NULL;
  iso_mount *m = NULL;
  int s1 = nsys_read_string (sys_text (f), "s", &S, err, sizeof err);
  int s2 = iso_mount_read_string (mount_text (f), "m", &m, err2, sizeof err2);
  int ok = s1 == CONT_OK && s2 == ISO_EPARAM && strstr (err2, want) != NULL;
  tap_ok (ok, "system file only: %s -> %s", what, s2 ? err2 : "accepted");
  if (!ok)
    tap_diag ("system %d (%s), mount %d", s1, s1 ? err : "ok", s2);
  nsys_free (S);
  iso_mount_free (m);
}

/* ---- the forms ---------------------------------------------------------- */

static const struct
{
  const char *what;
  form f;
} accepted[] = {
  { "polynomial_spring, one term",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 100}", 0 } },
  { "polynomial_spring, several terms, integer and real coefficients",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 100, "
      "\"3\": 2.5e4, \"0\": 0}", 0 } },
  { "polynomial_spring, eight terms (the mount limit)",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 1, "
      "\"2\": 2, \"3\": 3, \"4\": 4, \"5\": 5, \"6\": 6, \"7\": 7, \"9\": 9}",
      0 } },
  { "polynomial_spring, a comment among the coefficients",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"comment\": "
      "\"cubic\", \"1\": 10, \"3\": 1}", 0 } },
  { "polynomial_spring, power written with a leading zero",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"01\": 7}", 0 } },
  { "polynomial_spring, a name and comments",
    { "\"type\": \"polynomial_spring\", \"name\": \"s1\", \"comment\": "
      "\"a\", \"_comment\": \"b\", \"coefficients\": {\"1\": 3}", 0 } },
  { "polynomial_damper, unsigned by default",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"1\": 0.5}", 0 } },
  { "polynomial_damper, signed true",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"2\": 0.5}, "
      "\"signed\": true", 0 } },
  { "polynomial_damper, signed false",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"2\": 0.5}, "
      "\"signed\": false", 0 } },
  { "polynomial_damper, signed 1",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"3\": 0.1}, "
      "\"signed\": 1", 0 } },
  { "polynomial_damper, signed 0",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"3\": 0.1}, "
      "\"signed\": 0", 0 } },
  { "hslds, gamma and delta only (k = a = 1)",
    { "\"type\": \"hslds\", \"gamma\": 0.5, \"delta\": 1.5", 0 } },
  { "hslds, every key",
    { "\"type\": \"hslds\", \"k\": 4000, \"a\": 0.02, \"gamma\": 0.5, "
      "\"delta\": 1.5, \"linear\": true, \"taylor\": 0", 0 } },
  { "hslds, linear false (gamma 0: a mount needs a stiffness >= 0)",
    { "\"type\": \"hslds\", \"k\": 4000, \"a\": 0.02, \"gamma\": 0, "
      "\"delta\": 1.5, \"linear\": false", 0 } },
  { "hslds, linear 0",
    { "\"type\": \"hslds\", \"gamma\": 0, \"delta\": 1.5, \"linear\": 0",
      0 } },
  { "hslds, linear 1",
    { "\"type\": \"hslds\", \"gamma\": 0.5, \"delta\": 1.5, \"linear\": 1",
      0 } },
  { "hslds, Taylor order 3",
    { "\"type\": \"hslds\", \"k\": 10, \"a\": 0.1, \"gamma\": 0.5, "
      "\"delta\": 1.5, \"taylor\": 3", 0 } },
  { "hslds, Taylor order 15 written 15.0",
    { "\"type\": \"hslds\", \"gamma\": 0.5, \"delta\": 1.5, "
      "\"taylor\": 15.0", 0 } },
  { "hslds, gamma 0 (no horizontal springs)",
    { "\"type\": \"hslds\", \"gamma\": 0, \"delta\": 3", 0 } },
  { "qzs, the hslds law",
    { "\"type\": \"qzs\", \"k\": 4000, \"a\": 0.02, \"gamma\": 1, "
      "\"delta\": 2", 0 } },
  { "qzs, with its optional keys",
    { "\"type\": \"qzs\", \"gamma\": 0.7, \"delta\": 2, \"linear\": true, "
      "\"taylor\": 5, \"name\": \"iso\"", 0 } },
  { "geometric_damper, c only (a = 1)",
    { "\"type\": \"geometric_damper\", \"c\": 5", 0 } },
  { "geometric_damper, c and a",
    { "\"type\": \"geometric_damper\", \"c\": 5, \"a\": 0.02", 0 } },
  { "geometric_damper, c = 0",
    { "\"type\": \"geometric_damper\", \"c\": 0, \"a\": 0.02", 0 } },
  { "jenkins",
    { "\"type\": \"jenkins\", \"k\": 2000, \"fs\": 3", 0 } },
  { "jenkins, with a name",
    { "\"name\": \"friction\", \"type\": \"jenkins\", \"fs\": 0.5, "
      "\"k\": 1e5", 0 } },
  { "hslds_slider, every key",
    { "\"type\": \"hslds_slider\", \"k\": 4000, \"a\": 0.02, \"gamma\": 0.5, "
      "\"delta\": 1.5, \"fs\": 3", 0 } },
  { "hslds_slider, k and a by default",
    { "\"type\": \"hslds_slider\", \"gamma\": 0.5, \"delta\": 1.5, "
      "\"fs\": 0.1", 0 } },
  { "hslds_slider, exactly quasi-zero spring",
    { "\"type\": \"hslds_slider\", \"gamma\": 1, \"delta\": 2, \"fs\": 0.1",
      0 } },
};

static const struct
{
  const char *what;
  form f;
} refused[] = {
  { "not an object", { "5", 1 } },
  { "a string", { "\"jenkins\"", 1 } },
  { "missing type", { "\"k\": 1, \"fs\": 1", 0 } },
  { "type not a string", { "\"type\": 3", 0 } },
  { "unknown type", { "\"type\": \"cubic\"", 0 } },
  { "type in capitals", { "\"type\": \"Jenkins\", \"k\": 1, \"fs\": 1", 0 } },
  { "unknown key", { "\"type\": \"jenkins\", \"k\": 1, \"fs\": 1, "
                     "\"slip\": 2", 0 } },
  { "key of another type", { "\"type\": \"hslds_slider\", \"gamma\": 0.5, "
                             "\"delta\": 1.5, \"fs\": 1, \"taylor\": 3", 0 } },
  { "linear on a slider", { "\"type\": \"hslds_slider\", \"gamma\": 0.5, "
                            "\"delta\": 1.5, \"fs\": 1, \"linear\": true",
                            0 } },
  { "empty name", { "\"type\": \"jenkins\", \"name\": \"\", \"k\": 1, "
                    "\"fs\": 1", 0 } },
  { "name not a string", { "\"type\": \"jenkins\", \"name\": 5, \"k\": 1, "
                           "\"fs\": 1", 0 } },
  { "name with a quote", { "\"type\": \"jenkins\", \"name\": \"a\\\"b\", "
                           "\"k\": 1, \"fs\": 1", 0 } },
  { "missing coefficients", { "\"type\": \"polynomial_spring\"", 0 } },
  { "coefficients not an object",
    { "\"type\": \"polynomial_spring\", \"coefficients\": [1, 2]", 0 } },
  { "no terms", { "\"type\": \"polynomial_damper\", \"coefficients\": {}",
                  0 } },
  { "only a comment among the coefficients",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"comment\": "
      "\"none\"}", 0 } },
  { "power not a number",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"x\": 1}", 0 } },
  { "negative power",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 1, "
      "\"-3\": 1}", 0 } },
  { "power with a sign",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"+3\": 1}", 0 } },
  { "power over 64",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"65\": 1}",
      0 } },
  { "power given twice",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 1, "
      "\"01\": 2}", 0 } },
  { "coefficient not a number",
    { "\"type\": \"polynomial_spring\", \"coefficients\": {\"3\": true}",
      0 } },
  { "signed not a boolean",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"1\": 1}, "
      "\"signed\": \"yes\"", 0 } },
  { "signed 2",
    { "\"type\": \"polynomial_damper\", \"coefficients\": {\"1\": 1}, "
      "\"signed\": 2", 0 } },
  { "hslds without gamma", { "\"type\": \"hslds\", \"delta\": 1.5", 0 } },
  { "hslds without delta", { "\"type\": \"hslds\", \"gamma\": 1", 0 } },
  { "delta <= 1", { "\"type\": \"hslds\", \"gamma\": 1, \"delta\": 0.9",
                    0 } },
  { "gamma < 0", { "\"type\": \"qzs\", \"gamma\": -1, \"delta\": 1.5", 0 } },
  { "k = 0", { "\"type\": \"hslds\", \"k\": 0, \"gamma\": 1, \"delta\": 1.5",
               0 } },
  { "a < 0", { "\"type\": \"hslds\", \"a\": -0.1, \"gamma\": 1, "
               "\"delta\": 1.5", 0 } },
  { "k not a number", { "\"type\": \"hslds\", \"k\": [1], \"gamma\": 1, "
                        "\"delta\": 1.5", 0 } },
  { "linear not a boolean", { "\"type\": \"hslds\", \"gamma\": 1, "
                              "\"delta\": 1.5, \"linear\": \"no\"", 0 } },
  { "even Taylor order", { "\"type\": \"hslds\", \"gamma\": 1, "
                           "\"delta\": 1.5, \"taylor\": 4", 0 } },
  { "Taylor order 17", { "\"type\": \"hslds\", \"gamma\": 1, "
                         "\"delta\": 1.5, \"taylor\": 17", 0 } },
  { "fractional Taylor order", { "\"type\": \"hslds\", \"gamma\": 1, "
                                 "\"delta\": 1.5, \"taylor\": 2.5", 0 } },
  { "Taylor order as a string", { "\"type\": \"hslds\", \"gamma\": 1, "
                                  "\"delta\": 1.5, \"taylor\": \"3\"", 0 } },
  { "geometric_damper without c", { "\"type\": \"geometric_damper\", "
                                    "\"a\": 1", 0 } },
  { "c < 0", { "\"type\": \"geometric_damper\", \"c\": -1", 0 } },
  { "a = 0 of a damper", { "\"type\": \"geometric_damper\", \"c\": 1, "
                           "\"a\": 0", 0 } },
  { "jenkins without k", { "\"type\": \"jenkins\", \"fs\": 1", 0 } },
  { "jenkins without fs", { "\"type\": \"jenkins\", \"k\": 1", 0 } },
  { "fs = 0", { "\"type\": \"jenkins\", \"k\": 1, \"fs\": 0", 0 } },
  { "k < 0 of a jenkins element", { "\"type\": \"jenkins\", \"k\": -1, "
                                    "\"fs\": 1", 0 } },
  { "slider without fs", { "\"type\": \"hslds_slider\", \"gamma\": 0.5, "
                           "\"delta\": 1.5", 0 } },
  { "bistable slider", { "\"type\": \"hslds_slider\", \"k\": 1, \"a\": 0.1, "
                         "\"gamma\": 3, \"delta\": 2, \"fs\": 1", 0 } },
};

static void
test_parameters (void)
{
  static const struct
  {
    const char *what;
    form f;
  } forms[] = {
    { "a parameter as a coefficient",
      { "\"type\": \"polynomial_spring\", \"coefficients\": {\"1\": 10, "
        "\"3\": \"kp\"}", 0 } },
    { "a parameter as k", { "\"type\": \"jenkins\", \"k\": \"kp\", "
                            "\"fs\": 1", 0 } },
    { "parameters as gamma and delta",
      { "\"type\": \"hslds\", \"gamma\": \"kp\", \"delta\": \"dp\"", 0 } },
    { "a parameter as c", { "\"type\": \"geometric_damper\", \"c\": \"kp\"",
                            0 } },
    { "a parameter as fs",
      { "\"type\": \"hslds_slider\", \"gamma\": 0.5, \"delta\": 1.5, "
        "\"fs\": \"kp\"", 0 } },
  };
  size_t i;
  char err[600];
  nsys *S = NULL;
  int st;
  for (i = 0; i < sizeof forms / sizeof forms[0]; i++)
    system_only (&forms[i].f, forms[i].what,
                 "is not a number (a mount file declares no parameters)");
  /* the values of the system file refer to the parameters */
  st = nsys_read_string (sys_text (&forms[2].f), "s", &S, err, sizeof err);
  tap_ok (st == CONT_OK && S->elem[0].gamma.ip == 0
              && S->elem[0].gamma.v == 3 && S->elem[0].delta.ip == 1
              && S->elem[0].delta.v == 2.5 && S->elem[0].k.ip < 0
              && S->elem[0].k.v == 1,
          "system file: gamma = kp (3), delta = dp (2.5), k = 1 by default");
  nsys_free (S);
  S = NULL;
  {
    /* an undeclared name: the system file's message */
    form f = { "\"type\": \"jenkins\", \"k\": \"kq\", \"fs\": 1", 0 };
    st = nsys_read_string (sys_text (&f), "s", &S, err, sizeof err);
    tap_ok (st == ISO_EPARAM
                && strstr (err, "key elements[0].k: 'kq' is not a declared "
                                "parameter (declared: kp, dp)"),
            "system file: an undeclared parameter (%s)", err);
    nsys_free (S);
  }
}

static void
test_mount_limits (void)
{
  form nine = { "\"type\": \"polynomial_spring\", \"coefficients\": {"
                "\"1\": 1, \"2\": 2, \"3\": 3, \"4\": 4, \"5\": 5, \"6\": 6, "
                "\"7\": 7, \"8\": 8, \"9\": 9}", 0 };
  form bistable = { "\"type\": \"hslds\", \"k\": 10, \"gamma\": 3, "
                    "\"delta\": 2", 0 };
  char err[600];
  iso_mount *m = NULL;
  int st;
  system_only (&nine, "nine polynomial terms",
               "at most 8 terms (the limit of an element on a mount axis)");
  system_only (&bistable, "a bistable hslds spring",
               "a bistable spring cannot be linearised");
  {
    form nolin = { "\"type\": \"hslds\", \"gamma\": 0.5, \"delta\": 1.5, "
                   "\"linear\": false", 0 };
    system_only (&nolin, "hslds without its vertical spring (bistable)",
                 "a bistable spring cannot be linearised");
  }
  /* the tangent stiffness of the axis, for the linear analyses */
  {
    form f = { "\"type\": \"hslds\", \"k\": 4000, \"gamma\": 0.5, "
               "\"delta\": 1.5", 0 };
    st = iso_mount_read_string (mount_text (&f), "m", &m, err, sizeof err);
    tap_ok (st == CONT_OK && m->iso[0].k[2] == 4000 * (1 + 0.5 * (1 - 1.5))
                && m->iso[0].nl[2][0].a == 1,
            "mount: hslds tangent k (1 + gamma (1 - delta)) with a = 1 by "
            "default");
    iso_mount_free (m);
  }
}

int
main (void)
{
  size_t i;
  for (i = 0; i < sizeof accepted / sizeof accepted[0]; i++)
    accept_both (&accepted[i].f, accepted[i].what);
  for (i = 0; i < sizeof refused / sizeof refused[0]; i++)
    refuse_both (&refused[i].f, refused[i].what);
  test_parameters ();
  test_mount_limits ();
  return tap_done ();
}
