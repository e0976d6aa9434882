/* tests/t_nsys_json.c -- the system-file reader (nsys_read_file /
 * nsys_read_string, doc/systems.md): every key lands in the right nsys
 * field, parameter references, every class of error names the right
 * FILE:LINE:COL and key path, a round trip through an independent writer
 * reproduces every field, and the example files of the built-in SDOF
 * models reproduce their FRFs.  TAP.
 *
 * The expected line:column of each error is counted by hand from the
 * text written here (1-based, the first character of the offending
 * value, or of its key for unknown keys). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "iso.h"
#include "iso_io.h"
#include "iso_frf.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

#ifndef SYSTEM_EXAMPLES
#define SYSTEM_EXAMPLES "examples/systems"
#endif
#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif

static nsys *
read_example (const char *name)
{
  char path[512], err[600];
  nsys *S = NULL;
  int st;
  snprintf (path, sizeof path, "%s/%s", SYSTEM_EXAMPLES, name);
  st = nsys_read_file (path, &S, err, sizeof err);
  tap_ok (st == CONT_OK && S != NULL, "%s reads (%s)", name,
          st ? err : "ok");
  return st == CONT_OK ? S : NULL;
}

static int
vec_eq (const double *a, const double *b, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++)
    if (a[i] != b[i])
      return 0;
  return 1;
}

static int
val_eq (nsys_value a, double v, int ip)
{
  return ip >= 0 ? a.ip == ip : (a.ip < 0 && a.v == v);
}

/* ---- expected errors ---------------------------------------------------- */

/* Reads text; the error must be ISO_EPARAM, start with want_prefix
 * ("src:L:C: key PATH:") and contain want_msg. */
static void
expect_error (const char *name, const char *text, const char *want_prefix,
              const char *want_msg)
{
  char err[600];
  nsys *S = (nsys *) 1;
  int st = nsys_read_string (text, "sys.json", &S, err, sizeof err);
  int ok = st == ISO_EPARAM && S == NULL
           && strncmp (err, want_prefix, strlen (want_prefix)) == 0
           && strstr (err, want_msg) != NULL;
  tap_ok (ok, "error: %s -> %s", name, want_prefix);
  if (st == CONT_OK)
    nsys_free (S);
  if (!ok)
    tap_diag ("status %d, got '%s', want '%s ... %s'", st, err, want_prefix,
              want_msg);
}

static nsys *
read_ok (const char *name, const char *text)
{
  char err[600];
  nsys *S = NULL;
  int st = nsys_read_string (text, "sys.json", &S, err, sizeof err);
  tap_ok (st == CONT_OK && S != NULL, "%s reads (%s)", name, st ? err : "ok");
  return st == CONT_OK ? S : NULL;
}

/* ---- an independent writer, for the round trip -------------------------- */

typedef struct
{
  char *buf;
  size_t len, cap;
} sbuf;

#if defined(__GNUC__)
__attribute__ ((format (printf, 2, 3)))
#endif
static void
put (sbuf *b, const char *fmt, ...)
{
  va_list ap;
  int n;
  for (;;)
    {
      va_start (ap, fmt);
      n = vsnprintf (b->buf + b->len, b->cap - b->len, fmt, ap);
      va_end (ap);
      if (n >= 0 && (size_t) n < b->cap - b->len)
        break;
      b->cap = 2 * b->cap + (size_t) n + 64;
      b->buf = realloc (b->buf, b->cap);
      if (!b->buf)
        abort ();
    }
  b->len += (size_t) n;
}

static void
put_value (sbuf *b, const nsys *S, nsys_value v)
{
  if (v.ip >= 0)
    put (b, "\"%s\"", S->param_names[v.ip]);
  else
    put (b, "%.17g", v.v);
}

static void
put_matrix (sbuf *b, const double *A, size_t n)
{
  size_t i, j;
  put (b, "[");
  for (i = 0; i < n; i++)
    {
      put (b, "%s[", i ? ", " : "");
      for (j = 0; j < n; j++)
        put (b, "%s%.17g", j ? ", " : "", A[i * n + j]);
      put (b, "]");
    }
  put (b, "]");
}

static void
put_weights (sbuf *b, const nsys *S, const double *w, double wb)
{
  size_t i;
  put (b, "{");
  for (i = 0; i < S->ndof; i++)
    put (b, "%s\"%s\": %.17g", i ? ", " : "", S->dof_names[i], w[i]);
  if (wb != 0.0)
    put (b, ", \"base\": %.17g", wb);
  put (b, "}");
}

static char *
write_system (const nsys *S)
{
  static const char *const types[] = { "", "polynomial_spring",
    "polynomial_damper", "hslds", "geometric_damper", "jenkins",
    "hslds_slider" };
  sbuf b = { NULL, 0, 0 };
  size_t i, j;
  b.cap = 1024;
  b.buf = malloc (b.cap);
  put (&b, "{\"dofs\": [");
  for (i = 0; i < S->ndof; i++)
    put (&b, "%s\"%s\"", i ? ", " : "", S->dof_names[i]);
  put (&b, "],\n\"parameters\": {");
  for (i = 0; i < S->nparams; i++)
    put (&b, "%s\"%s\": %.17g", i ? ", " : "", S->param_names[i],
         S->param_def[i]);
  put (&b, "},\n\"M\": ");
  put_matrix (&b, S->M, S->ndof);
  put (&b, ",\n\"K\": ");
  put_matrix (&b, S->K, S->ndof);
  put (&b, ",\n\"C\": ");
  if (S->rayleigh)
    {
      put (&b, "{\"rayleigh\": [");
      put_value (&b, S, S->alpha);
      put (&b, ", ");
      put_value (&b, S, S->beta);
      put (&b, "]}");
    }
  else
    put_matrix (&b, S->C, S->ndof);
  if (S->Hs)
    {
      put (&b, ",\n\"H\": ");
      put_matrix (&b, S->Hs, S->ndof);
    }
  put (&b, ",\n\"elements\": [");
  for (i = 0; i < S->nelem; i++)
    {
      const nsys_element *e = &S->elem[i];
      put (&b, "%s\n {\"type\": \"%s\", \"name\": \"%s\", \"weights\": ",
           i ? "," : "", types[e->kind], e->name);
      put_weights (&b, S, e->w, e->wb);
      switch (e->kind)
        {
        case NSYS_POLY_SPRING:
        case NSYS_POLY_DAMPER:
          put (&b, ", \"coefficients\": {");
          for (j = 0; j < e->nterms; j++)
            {
              put (&b, "%s\"%d\": ", j ? ", " : "", e->powers[j]);
              put_value (&b, S, e->coef[j]);
            }
          put (&b, "}");
          if (e->kind == NSYS_POLY_DAMPER)
            put (&b, ", \"signed\": %s", e->signed_powers ? "true" : "false");
          break;
        case NSYS_HSLDS:
        case NSYS_HSLDS_SLIDER:
          put (&b, ", \"k\": ");
          put_value (&b, S, e->k);
          put (&b, ", \"a\": ");
          put_value (&b, S, e->a);
          put (&b, ", \"gamma\": ");
          put_value (&b, S, e->gamma);
          put (&b, ", \"delta\": ");
          put_value (&b, S, e->delta);
          if (e->kind == NSYS_HSLDS)
            put (&b, ", \"linear\": %s, \"taylor\": %d",
                 e->lin ? "true" : "false", e->taylor);
          else
            {
              put (&b, ", \"fs\": ");
              put_value (&b, S, e->fs);
            }
          break;
        case NSYS_GEOM_DAMPER:
          put (&b, ", \"c\": ");
          put_value (&b, S, e->c);
          put (&b, ", \"a\": ");
          put_value (&b, S, e->a);
          break;
        case NSYS_JENKINS:
          put (&b, ", \"k\": ");
          put_value (&b, S, e->k);
          put (&b, ", \"fs\": ");
          put_value (&b, S, e->fs);
          break;
        default:
          break;
        }
      put (&b, "}");
    }
  put (&b, "],\n\"forcing\": [");
  for (i = 0; i < S->nforce; i++)
    {
      const nsys_force *f = &S->force[i];
      put (&b, "%s{\"dof\": \"%s\", \"amplitude\": ", i ? ", " : "",
           S->dof_names[f->dof]);
      put_value (&b, S, f->amp);
      put (&b, ", \"form\": \"%s\", \"omega_power\": %d}",
           f->form == NSYS_SIN ? "sin" : "cos", f->omega_power);
    }
  put (&b, "]");
  if (S->has_base)
    {
      put (&b, ",\n\"base\": {\"amplitude\": ");
      put_value (&b, S, S->base_amp);
      put (&b, ", \"form\": \"%s\", \"stiffness\": ",
           S->base_form == NSYS_SIN ? "sin" : "cos");
      put_weights (&b, S, S->kb, 0.0);
      put (&b, ", \"damping\": ");
      put_weights (&b, S, S->cb, 0.0);
      put (&b, ", \"loss\": ");
      put_weights (&b, S, S->hb, 0.0);
      put (&b, "}");
    }
  put (&b, ",\n\"output\": {\"weights\": ");
  put_weights (&b, S, S->w_out, S->wb_out);
  put (&b, ", \"normalise\": \"%s\", \"name\": \"%s\"}",
       S->normalise_base ? "base" : "none", S->out_name);
  put (&b, ",\n\"harmonics\": \"%s\", \"nt_min\": %zu",
       S->harmonics == HB_ODD ? "odd" : "all", S->nt_min);
  if (S->range[1] > S->range[0])
    put (&b, ", \"range\": [%.17g, %.17g]", S->range[0], S->range[1]);
  put (&b, "}\n");
  return b.buf;
}

static int
values_same (nsys_value a, nsys_value b)
{
  return a.ip == b.ip && (a.ip >= 0 || a.v == b.v);
}

/* Every field of A and B equal (names, matrices, elements, ...). */
static int
systems_same (const nsys *A, const nsys *B, char *why, size_t len)
{
  size_t n = A->ndof, i, j;
#define DIFF(cond, what)                                                    \
  do                                                                        \
    if (cond)                                                               \
      {                                                                     \
        snprintf (why, len, "%s", what);                                    \
        return 0;                                                           \
      }                                                                     \
  while (0)
  DIFF (A->ndof != B->ndof || A->nparams != B->nparams
        || A->nelem != B->nelem || A->nforce != B->nforce, "sizes");
  for (i = 0; i < n; i++)
    DIFF (strcmp (A->dof_names[i], B->dof_names[i]), "dof names");
  for (i = 0; i < A->nparams; i++)
    DIFF (strcmp (A->param_names[i], B->param_names[i])
          || A->param_def[i] != B->param_def[i], "parameters");
  DIFF (!vec_eq (A->M, B->M, n * n) || !vec_eq (A->K, B->K, n * n), "M, K");
  DIFF (A->rayleigh != B->rayleigh, "rayleigh");
  if (A->rayleigh)
    DIFF (!values_same (A->alpha, B->alpha)
          || !values_same (A->beta, B->beta), "alpha, beta");
  else
    DIFF (!vec_eq (A->C, B->C, n * n), "C");
  DIFF ((A->Hs == NULL) != (B->Hs == NULL)
        || (A->Hs && !vec_eq (A->Hs, B->Hs, n * n)), "H");
  for (i = 0; i < A->nelem; i++)
    {
      const nsys_element *a = &A->elem[i], *b = &B->elem[i];
      DIFF (a->kind != b->kind || strcmp (a->name, b->name)
            || !vec_eq (a->w, b->w, n) || a->wb != b->wb, "element kind, "
            "name or weights");
      if (a->kind == NSYS_POLY_SPRING || a->kind == NSYS_POLY_DAMPER)
        {
          DIFF (a->nterms != b->nterms, "nterms");
          for (j = 0; j < a->nterms; j++)
            DIFF (a->powers[j] != b->powers[j]
                  || !values_same (a->coef[j], b->coef[j]), "terms");
          DIFF (a->kind == NSYS_POLY_DAMPER
                && a->signed_powers != b->signed_powers, "signed");
        }
      else
        DIFF (!values_same (a->k, b->k) || !values_same (a->a, b->a)
              || !values_same (a->gamma, b->gamma)
              || !values_same (a->delta, b->delta)
              || !values_same (a->c, b->c) || !values_same (a->fs, b->fs)
              || (a->kind == NSYS_HSLDS
                  && (a->lin != b->lin || a->taylor != b->taylor)),
              "element scalars");
    }
  for (i = 0; i < A->nforce; i++)
    DIFF (A->force[i].dof != B->force[i].dof
          || !values_same (A->force[i].amp, B->force[i].amp)
          || A->force[i].form != B->force[i].form
          || A->force[i].omega_power != B->force[i].omega_power, "forcing");
  DIFF (A->has_base != B->has_base, "has_base");
  if (A->has_base)
    DIFF (!values_same (A->base_amp, B->base_amp)
          || A->base_form != B->base_form || !vec_eq (A->kb, B->kb, n)
          || !vec_eq (A->cb, B->cb, n) || !vec_eq (A->hb, B->hb, n), "base");
  DIFF (!vec_eq (A->w_out, B->w_out, n) || A->wb_out != B->wb_out
        || A->normalise_base != B->normalise_base
        || strcmp (A->out_name, B->out_name), "output");
  DIFF (A->harmonics != B->harmonics || A->nt_min != B->nt_min
        || A->range[0] != B->range[0] || A->range[1] != B->range[1],
        "options");
#undef DIFF
  return 1;
}

static void
round_trip (const char *name, const nsys *S)
{
  char *text, err[600], why[64] = "";
  nsys *T = NULL;
  int st;
  if (!S)
    {
      tap_skip (name, "the file did not read");
      return;
    }
  text = write_system (S);
  st = nsys_read_string (text, "round-trip", &T, err, sizeof err);
  tap_ok (st == CONT_OK && T && systems_same (S, T, why, sizeof why),
          "round trip of %s reproduces every field%s%s", name,
          why[0] ? ": differs in " : "", why);
  if (st)
    tap_diag ("%s\n%s", err, text);
  nsys_free (T);
  free (text);
}

/* ---- the examples ------------------------------------------------------- */

static void
test_examples (nsys *ex[4])
{
  nsys *S;
  /* two-mass chain (the shape) */
  ex[0] = S = read_example ("two_mass_cubic.json");
  if (S)
    {
      static const double M[4] = { 1, 0, 0, 0.5 }, C[4] = { 0.03, -0.01,
                                                            -0.01, 0.01 },
                          K[4] = { 1.8, -0.8, -0.8, 0.8 };
      tap_ok (S->ndof == 2 && strcmp (S->dof_names[0], "x1") == 0
              && strcmp (S->dof_names[1], "x2") == 0, "two-mass: dofs");
      tap_ok (vec_eq (S->M, M, 4) && vec_eq (S->C, C, 4) && vec_eq (S->K, K, 4)
              && !S->rayleigh && S->Hs == NULL, "two-mass: M, C, K, no H");
      tap_ok (S->nelem == 1 && S->elem[0].kind == NSYS_POLY_SPRING
              && S->elem[0].w[0] == -1 && S->elem[0].w[1] == 1
              && S->elem[0].wb == 0 && S->elem[0].nterms == 1
              && S->elem[0].powers[0] == 3
              && val_eq (S->elem[0].coef[0], 0.5, -1)
              && strcmp (S->elem[0].name, "coupling") == 0,
              "two-mass: cubic spring on x2 - x1, c3 = 0.5");
      tap_ok (S->nforce == 1 && S->force[0].dof == 1
              && val_eq (S->force[0].amp, 0.05, -1)
              && S->force[0].form == NSYS_COS && S->force[0].omega_power == 0
              && !S->has_base, "two-mass: force 0.05 cos on x2");
      tap_ok (S->w_out[0] == 0 && S->w_out[1] == 1 && S->wb_out == 0
              && !S->normalise_base && strcmp (S->out_name, "x2") == 0
              && S->harmonics == HB_ODD && S->range[0] == 0.3
              && S->range[1] == 2.5 && S->nparams == 0,
              "two-mass: output x2, odd harmonics, range");
    }
  ex[1] = S = read_example ("qzs_sdof.json");
  if (S)
    {
      const nsys_element *e = &S->elem[0];
      tap_ok (S->nparams == 3 && strcmp (S->param_names[0], "delta") == 0
              && strcmp (S->param_names[2], "Zhat") == 0
              && S->param_def[0] == 2.0 && S->param_def[1] == 1.0
              && S->param_def[2] == 0.03, "qzs: parameters in file order");
      tap_ok (S->M[0] == 1 && S->C[0] == 0.03 && S->K[0] == 0,
              "qzs: scalar M, C, K");
      tap_ok (S->nelem == 1 && e->kind == NSYS_HSLDS && e->w[0] == 1
              && e->wb == 0 && val_eq (e->k, 1, -1) && val_eq (e->a, 1, -1)
              && val_eq (e->gamma, 0, 1) && val_eq (e->delta, 0, 0)
              && e->lin == 1 && e->taylor == 0,
              "qzs: 'qzs' is the hslds law, gamma/delta parameters");
      tap_ok (S->nforce == 1 && val_eq (S->force[0].amp, 0, 2)
              && S->force[0].form == NSYS_SIN && S->force[0].omega_power == 2,
              "qzs: Omega^2 Zhat sin on u");
      tap_ok (S->has_base && val_eq (S->base_amp, 0, 2)
              && S->base_form == NSYS_SIN && S->kb[0] == 0 && S->cb[0] == 0
              && S->hb[0] == 0, "qzs: base Zhat sin, no coupling");
      tap_ok (S->w_out[0] == 1 && S->wb_out == 1 && S->normalise_base
              && strcmp (S->out_name, "x") == 0 && S->nt_min == 64
              && S->harmonics == HB_ODD,
              "qzs: output x = u + z normalised by Z (T_a), nt_min 64");
    }
  ex[2] = S = read_example ("friction2_sdof.json");
  if (S)
    {
      tap_ok (S->nelem == 2 && S->elem[0].kind == NSYS_HSLDS
              && S->elem[0].lin == 0 && val_eq (S->elem[0].gamma, 0.9, -1)
              && val_eq (S->elem[0].delta, 1.875, -1)
              && S->elem[1].kind == NSYS_JENKINS
              && val_eq (S->elem[1].k, 0.1, -1)
              && val_eq (S->elem[1].fs, 0, 1) && S->K[0] == 0.9
              && S->nt_min == 1024,
              "friction2: horizontal springs only, Jenkins k, fs = Fs_hat");
    }
  ex[3] = S = read_example ("duffing.json");
  if (S)
    {
      tap_ok (S->elem[0].kind == NSYS_POLY_SPRING
              && S->elem[0].powers[0] == 3 && val_eq (S->elem[0].coef[0], 0, 0)
              && strcmp (S->elem[0].name, "elements[0]") == 0
              && val_eq (S->force[0].amp, 0, 1) && S->C[0] == 0.02
              && S->K[0] == 1, "duffing: beta x^3, F cos, unnamed element");
    }
}

/* ---- every key ---------------------------------------------------------- */

static const char *all_keys =
  "{\"dofs\": [\"a\", \"b\", \"c\"],\n"
  " \"parameters\": {\"k3\": 0.7, \"Z\": 0.02, \"fs\": 0.3},\n"
  " \"M\": [1, 2, 3],\n"
  " \"C\": {\"rayleigh\": [0.01, \"k3\"]},\n"
  " \"K\": [[2, -1, 0], [-1, 2, -1], [0, -1, 1]],\n"
  " \"H\": 0.05,\n"
  " \"elements\": [\n"
  "  {\"type\": \"polynomial_spring\", \"between\": [\"a\", \"b\"],\n"
  "   \"coefficients\": {\"1\": 0.25, \"3\": \"k3\", \"5\": -0.1}},\n"
  "  {\"type\": \"polynomial_damper\", \"between\": [\"ground\", \"c\"],\n"
  "   \"coefficients\": {\"2\": 0.4}, \"signed\": true, \"name\": \"quad\"},\n"
  "  {\"type\": \"hslds\", \"between\": [\"base\", \"a\"], \"k\": 2, \"a\": 0.5,\n"
  "   \"gamma\": 0.8, \"delta\": 1.5, \"linear\": false, \"taylor\": 5},\n"
  "  {\"type\": \"geometric_damper\", \"weights\": {\"a\": 0.5, \"c\": -1.5,"
  " \"base\": 2},\n"
  "   \"c\": 0.05, \"a\": 0.3, \"comment\": \"a general combination\"},\n"
  "  {\"type\": \"jenkins\", \"between\": [\"b\", \"c\"], \"k\": 0.9, \"fs\": \"fs\"},\n"
  "  {\"type\": \"hslds_slider\", \"between\": [\"c\", \"ground\"], \"k\": 1.5,"
  " \"a\": 2,\n"
  "   \"gamma\": 0.5, \"delta\": 2, \"fs\": 0.4}],\n"
  " \"forcing\": [{\"dof\": \"b\", \"amplitude\": 0.3, \"form\": \"sin\","
  " \"omega_power\": 1},\n"
  "             {\"dof\": \"c\", \"amplitude\": \"Z\"}],\n"
  " \"base\": {\"amplitude\": \"Z\", \"form\": \"sin\", \"stiffness\": {\"a\": 3},\n"
  "          \"damping\": {\"a\": 0.1, \"b\": 0.2}, \"loss\": {\"c\": 0.01}},\n"
  " \"output\": {\"dof\": \"c\", \"relative_to_base\": true, \"normalise\": \"none\"},\n"
  " \"harmonics\": \"all\", \"nt_min\": 256, \"range\": [0.2, 4],\n"
  " \"comment\": \"x\", \"_comment\": {\"anything\": [1]}}\n";

static nsys *
test_all_keys (void)
{
  nsys *S = read_ok ("every key", all_keys);
  const nsys_element *e;
  size_t i;
  int ok;
  if (!S)
    return NULL;
  tap_ok (S->ndof == 3 && S->nparams == 3 && S->nelem == 6 && S->nforce == 2,
          "every key: sizes (3 dofs, 3 parameters, 6 elements, 2 forces)");
  tap_ok (S->M[0] == 1 && S->M[4] == 2 && S->M[8] == 3 && S->M[1] == 0
          && S->M[3] == 0, "M: array of the diagonal");
  tap_ok (S->rayleigh && val_eq (S->alpha, 0.01, -1) && val_eq (S->beta, 0, 0),
          "C: rayleigh [0.01, \"k3\"]");
  tap_ok (S->K[0] == 2 && S->K[1] == -1 && S->K[5] == -1 && S->K[8] == 1
          && S->K[2] == 0, "K: full matrix row-major");
  ok = S->Hs != NULL;
  for (i = 0; ok && i < 9; i++)
    ok = S->Hs[i] == (i % 4 == 0 ? 0.05 : 0.0);
  tap_ok (ok, "H: a number is that multiple of the identity");
  e = &S->elem[0];
  tap_ok (e->kind == NSYS_POLY_SPRING && e->nterms == 3
          && e->powers[0] == 1 && e->powers[1] == 3 && e->powers[2] == 5
          && val_eq (e->coef[0], 0.25, -1) && val_eq (e->coef[1], 0, 0)
          && val_eq (e->coef[2], -0.1, -1) && e->w[0] == -1 && e->w[1] == 1
          && e->w[2] == 0, "polynomial_spring: powers, coefficients, a->b");
  e = &S->elem[1];
  tap_ok (e->kind == NSYS_POLY_DAMPER && e->signed_powers == 1
          && e->nterms == 1 && e->powers[0] == 2
          && strcmp (e->name, "quad") == 0 && e->w[2] == 1 && e->w[0] == 0,
          "polynomial_damper: signed, name, ground->c");
  e = &S->elem[2];
  tap_ok (e->kind == NSYS_HSLDS && e->wb == -1 && e->w[0] == 1
          && val_eq (e->k, 2, -1) && val_eq (e->a, 0.5, -1)
          && val_eq (e->gamma, 0.8, -1) && val_eq (e->delta, 1.5, -1)
          && e->lin == 0 && e->taylor == 5,
          "hslds: base->a (wb = -1), k, a, gamma, delta, linear, taylor");
  e = &S->elem[3];
  tap_ok (e->kind == NSYS_GEOM_DAMPER && e->w[0] == 0.5 && e->w[1] == 0
          && e->w[2] == -1.5 && e->wb == 2 && val_eq (e->c, 0.05, -1)
          && val_eq (e->a, 0.3, -1),
          "geometric_damper: weights with base, c, a");
  e = &S->elem[4];
  tap_ok (e->kind == NSYS_JENKINS && e->w[1] == -1 && e->w[2] == 1
          && val_eq (e->k, 0.9, -1) && val_eq (e->fs, 0, 2),
          "jenkins: k, fs parameter");
  e = &S->elem[5];
  tap_ok (e->kind == NSYS_HSLDS_SLIDER && e->w[2] == -1 && e->wb == 0
          && val_eq (e->k, 1.5, -1) && val_eq (e->a, 2, -1)
          && val_eq (e->gamma, 0.5, -1) && val_eq (e->delta, 2, -1)
          && val_eq (e->fs, 0.4, -1),
          "hslds_slider: c->ground (w = -1), k, a, gamma, delta, fs");
  tap_ok (S->force[0].dof == 1 && val_eq (S->force[0].amp, 0.3, -1)
          && S->force[0].form == NSYS_SIN && S->force[0].omega_power == 1
          && S->force[1].dof == 2 && val_eq (S->force[1].amp, 0, 1)
          && S->force[1].form == NSYS_COS && S->force[1].omega_power == 0,
          "forcing: dof, amplitude, form, omega_power and their defaults");
  tap_ok (S->has_base && val_eq (S->base_amp, 0, 1) && S->base_form == NSYS_SIN
          && S->kb[0] == 3 && S->kb[1] == 0 && S->cb[0] == 0.1
          && S->cb[1] == 0.2 && S->hb[2] == 0.01 && S->hb[0] == 0,
          "base: amplitude, form, stiffness, damping, loss vectors");
  tap_ok (S->w_out[2] == 1 && S->w_out[0] == 0 && S->wb_out == -1
          && !S->normalise_base && strcmp (S->out_name, "c-base") == 0,
          "output: dof relative to the base, not normalised");
  tap_ok (S->harmonics == HB_ALL && S->nt_min == 256 && S->range[0] == 0.2
          && S->range[1] == 4, "harmonics, nt_min, range");
  return S;
}

static void
test_variants (void)
{
  nsys *S;
  S = read_ok ("dofs as a count",
               "{\"dofs\": 3, \"M\": 2, \"elements\": [{\"type\": "
               "\"polynomial_damper\", \"between\": [\"x1\", \"x3\"], "
               "\"coefficients\": {\"3\": 1}}], \"forcing\": [{\"dof\": "
               "\"x2\", \"amplitude\": 1}], \"output\": {\"weights\": {\"x1\":"
               " 1, \"x3\": -1}, \"name\": \"stroke\"}}");
  if (S)
    {
      tap_ok (S->ndof == 3 && strcmp (S->dof_names[2], "x3") == 0
              && S->M[0] == 2 && S->M[4] == 2 && S->M[1] == 0
              && S->C[0] == 0 && S->K[4] == 0 && S->Hs == NULL,
              "dofs: 3 -> x1..x3; M number = 2 I; C, K default 0; no H");
      tap_ok (S->elem[0].signed_powers == 0 && S->harmonics == HB_ALL
              && S->nt_min == 0 && S->range[1] == 0,
              "defaults: unsigned damper, all harmonics, no nt_min/range");
      tap_ok (S->w_out[0] == 1 && S->w_out[2] == -1 && S->wb_out == 0
              && strcmp (S->out_name, "stroke") == 0 && !S->normalise_base,
              "output weights with a name");
      nsys_free (S);
    }
  S = read_ok ("SDOF defaults",
               "{\"dofs\": [\"q\"], \"M\": [[1]], \"elements\": [{\"type\": "
               "\"hslds\", \"between\": [\"base\", \"q\"], \"gamma\": 1, "
               "\"delta\": 2}, {\"type\": \"geometric_damper\", \"between\":"
               " [\"base\", \"q\"], \"c\": 0.1}], \"base\": {\"amplitude\": "
               "0.1}}");
  if (S)
    {
      tap_ok (val_eq (S->elem[0].k, 1, -1) && val_eq (S->elem[0].a, 1, -1)
              && S->elem[0].lin == 1 && S->elem[0].taylor == 0
              && val_eq (S->elem[1].a, 1, -1) && S->elem[0].wb == -1,
              "hslds/geometric defaults: k = a = 1, linear, exact");
      tap_ok (S->w_out[0] == 1 && S->wb_out == 0 && S->normalise_base == 1
              && strcmp (S->out_name, "q") == 0 && S->base_form == NSYS_COS
              && S->nforce == 0,
              "SDOF: output defaults to the DOF, normalised by the base");
      nsys_free (S);
    }
}

/* ---- errors: line:col and key ------------------------------------------- */

static void
test_errors (void)
{
  char err[600];
  nsys *S = (nsys *) 1;
  int st;
  /* syntax (jansson's position: the offending token) */
  expect_error ("JSON syntax", "{\"dofs\": [\"x\"],\n \"M\": 1,,}\n",
                "sys.json:2:9: JSON syntax error:", "expected");
  expect_error ("duplicate key", "{\"dofs\": [\"x\"], \"M\": 1,\n \"M\": 2}",
                "sys.json:2:", "duplicate");
  expect_error ("not an object", "[1, 2]", "sys.json:1:1: ",
                "a system file is a JSON object");
  /* unknown keys, located at the key */
  expect_error ("unknown top-level key",
                "{\"dofs\": [\"x\"],\n \"M\": 1, \"Mass\": 2}",
                "sys.json:2:10: key Mass: ", "unknown key");
  expect_error ("misspelt top-level key: the nearest valid key",
                "{\"dofs\": [\"x\"],\n \"M\": 1, \"forcng\": []}",
                "sys.json:2:10: key forcng: ",
                "unknown key; did you mean 'forcing'?");
  expect_error ("unknown element key",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                "  {\"type\": \"jenkins\", \"between\": [\"ground\", \"x\"],\n"
                "   \"k\": 1, \"fs\": 1, \"slip\": 2}],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:3:21: key elements[0].slip: ",
                "unknown key (expected one of: type, name, between, "
                "weights, k, fs)");
  expect_error ("unknown key in output",
                "{\"dofs\": [\"x\"], \"M\": 1, \"base\": {\"amplitude\": 1},\n"
                " \"output\": {\"dof\": \"x\", \"normalize\": \"none\"}}",
                "sys.json:2:25: key output.normalize: ", "unknown key");
  /* the example of the issue brief: a coefficient of the wrong type */
  expect_error ("coefficient type",
                "{\"dofs\": [\"x1\", \"x2\"],\n"
                " \"M\": [[1, 0], [0, 0.5]],\n"
                " \"elements\": [{\"type\": \"polynomial_spring\", \"between\":"
                " [\"x1\", \"x2\"],\n"
                "   \"coefficients\": {\"3\": true}}],\n"
                " \"forcing\": [{\"dof\": \"x2\", \"amplitude\": 0.05}],\n"
                " \"output\": \"x2\"}\n",
                "sys.json:4:26: key elements[0].coefficients.\"3\": ",
                "expected a number or a parameter name");
  expect_error ("bad power",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [{\"type\": "
                "\"polynomial_spring\",\n \"between\": [\"ground\", \"x\"], "
                "\"coefficients\": {\"1\": 1, \"-3\": 1}}],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:2:55: key elements[0].coefficients.\"-3\": ",
                "a power must be an integer from 0 to 64");
  /* parameter references */
  expect_error ("undeclared parameter",
                "{\"dofs\": [\"x\"], \"M\": 1, \"parameters\": {\"F\": 1},\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": \"F0\"}]}",
                "sys.json:2:40: key forcing[0].amplitude: ",
                "'F0' is not a declared parameter (declared: F)");
  expect_error ("no parameters declared",
                "{\"dofs\": [\"x\"], \"M\": 1, \"C\": {\"rayleigh\": [0, \"b\"]},"
                "\n \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:1:47: key C.rayleigh[1]: ",
                "no \"parameters\" are declared");
  expect_error ("parameter default out of range",
                "{\"dofs\": [\"x\"], \"M\": 1, \"parameters\": {\"d\": 0.5},\n"
                " \"elements\": [{\"type\": \"qzs\", \"between\": [\"ground\", "
                "\"x\"],\n   \"gamma\": 1, \"delta\": \"d\"}],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:3:25: key elements[0].delta: ",
                "delta = 0.5 (parameter 'd') must be > 1");
  expect_error ("parameter name",
                "{\"dofs\": [\"x\"], \"M\": 1,\n \"parameters\": {\"2k\": 1}}",
                "sys.json:2:17: key parameters.\"2k\": ",
                "not a valid parameter name");
  expect_error ("Omega is not a parameter",
                "{\"dofs\": [\"x\"], \"M\": 1, \"parameters\": {\"Omega\": 1}}",
                "sys.json:1:40: key parameters.Omega: ",
                "'Omega' is the excitation frequency");
  expect_error ("parameter default not a number",
                "{\"dofs\": [\"x\"], \"M\": 1, \"parameters\": {\"k\": \"1\"}}",
                "sys.json:1:45: key parameters.k: ",
                "expected the default value (a number)");
  /* DOFs */
  expect_error ("unknown DOF in between",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"qzs\", \"between\": [\"ground\", \"y\"], "
                "\"gamma\": 1, \"delta\": 2}],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:2:40: key elements[0].between[1]: ",
                "'y' is not a DOF (see \"dofs\"), \"ground\" or \"base\"");
  expect_error ("base in between without base motion",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"qzs\", \"between\": [\"base\", \"x\"], "
                "\"gamma\": 1, \"delta\": 2}],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}]}",
                "sys.json:2:30: key elements[0].between[0]: ",
                "needs base motion");
  expect_error ("reserved DOF name",
                "{\"dofs\": [\"x\", \"ground\"], \"M\": 1}",
                "sys.json:1:16: key dofs[1]: ", "'ground' is reserved");
  expect_error ("DOF listed twice", "{\"dofs\": [\"x\", \"y\", \"x\"], \"M\": 1}",
                "sys.json:1:21: key dofs[2]: ", "DOF 'x' is listed twice");
  expect_error ("forcing on an unknown DOF",
                "{\"dofs\": [\"x\"], \"M\": 1,\n \"forcing\": [{\"dof\": 1,"
                " \"amplitude\": 1}]}",
                "sys.json:2:22: key forcing[0].dof: ",
                "expected a DOF name (a string)");
  expect_error ("base stiffness on an unknown DOF",
                "{\"dofs\": [\"x\"], \"M\": 1,\n \"base\": {\"amplitude\": 1, "
                "\"stiffness\": {\"z\": 2}}}",
                "sys.json:2:41: key base.stiffness.z: ", "'z' is not a DOF");
  /* shapes and missing keys */
  expect_error ("missing dofs", "{\"M\": 1}", "sys.json:1:1: ",
                "missing \"dofs\"");
  expect_error ("missing M", "{\"dofs\": [\"x\"],\n \"K\": 1}",
                "sys.json:1:1: ", "missing \"M\"");
  expect_error ("matrix row size",
                "{\"dofs\": [\"x\", \"y\"],\n \"M\": [[1, 0],\n       [0]]}",
                "sys.json:3:8: key M[1]: ", "expected a row of 2 numbers");
  expect_error ("matrix entry",
                "{\"dofs\": [\"x\", \"y\"], \"M\": 1,\n \"K\": [[1, 0], [0, "
                "\"k\"]]}", "sys.json:2:20: key K[1][1]: ",
                "expected a number");
  expect_error ("missing element parameter",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"hslds\", \"between\": [\"ground\", \"x\"], "
                "\"gamma\": 1}],\n \"forcing\": [{\"dof\": \"x\", "
                "\"amplitude\": 1}]}",
                "sys.json:2:2: key elements[0]: ", "missing \"delta\"");
  expect_error ("unknown element type",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"cubic\", \"between\": [\"ground\", \"x\"]}]}",
                "sys.json:2:11: key elements[0].type: ",
                "unknown element type 'cubic'");
  expect_error ("between and weights",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"jenkins\", \"between\": [\"ground\", \"x\"], "
                "\"weights\": {\"x\": 1},\n  \"k\": 1, \"fs\": 1}]}",
                "sys.json:2:50: key elements[0].weights: ",
                "either \"between\" or \"weights\"");
  expect_error ("even Taylor order",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"qzs\", \"between\": [\"ground\", \"x\"], "
                "\"gamma\": 1, \"delta\": 2,\n  \"taylor\": 4}]}",
                "sys.json:3:13: key elements[0].taylor: ", "must be odd");
  expect_error ("fs literal <= 0",
                "{\"dofs\": [\"x\"], \"M\": 1, \"elements\": [\n"
                " {\"type\": \"jenkins\", \"between\": [\"ground\", \"x\"], "
                "\"k\": 1,\n  \"fs\": -0.5}]}",
                "sys.json:3:9: key elements[0].fs: ", "fs = -0.5 must be > 0");
  expect_error ("form", "{\"dofs\": [\"x\"], \"M\": 1,\n \"forcing\": [{\"dof\":"
                " \"x\", \"amplitude\": 1, \"form\": \"cosine\"}]}",
                "sys.json:2:51: key forcing[0].form: ",
                "expected \"cos\" or \"sin\"");
  expect_error ("omega_power", "{\"dofs\": [\"x\"], \"M\": 1,\n \"forcing\": "
                "[{\"dof\": \"x\", \"amplitude\": 1, \"omega_power\": 3}]}",
                "sys.json:2:58: key forcing[0].omega_power: ",
                "expected an integer from 0 to 2");
  expect_error ("output missing for several DOFs",
                "{\"dofs\": [\"x\", \"y\"], \"M\": 1,\n \"forcing\": [{\"dof\": "
                "\"x\", \"amplitude\": 1}]}", "sys.json:1:1: ",
                "missing \"output\"");
  expect_error ("normalise without base",
                "{\"dofs\": [\"x\"], \"M\": 1, \"forcing\": [{\"dof\": \"x\", "
                "\"amplitude\": 1}],\n \"output\": {\"dof\": \"x\", "
                "\"normalise\": \"base\"}}",
                "sys.json:2:38: key output.normalise: ", "needs base motion");
  expect_error ("harmonics", "{\"dofs\": [\"x\"], \"M\": 1,\n \"harmonics\":"
                " \"even\"}", "sys.json:2:15: key harmonics: ",
                "expected \"all\" or \"odd\"");
  expect_error ("range", "{\"dofs\": [\"x\"], \"M\": 1,\n \"range\": [2, 1]}",
                "sys.json:2:11: key range: ", "needs 0 < W0 < W1");
  expect_error ("no excitation", "{\"dofs\": [\"x\"], \"M\": 1}",
                "sys.json:1:1: ", "no excitation");
  /* semantic errors of nsys_validate, located at what they name */
  expect_error ("M not positive definite (nsys_validate)",
                "{\"dofs\": [\"x\", \"y\"], \"M\": [[1, 2], [2, 1]],\n"
                " \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}], "
                "\"output\": \"x\"}", "sys.json:1:27: key M: ",
                "not positive definite");
  expect_error ("bistable slider (the element table, at the element)",
                "{\"dofs\": [\"x\"], \"M\": 1, \"forcing\": [{\"dof\": \"x\", "
                "\"amplitude\": 1}],\n \"elements\": [\n"
                "  {\"type\": \"hslds_slider\", \"name\": \"iso1\", "
                "\"between\": [\"ground\", \"x\"],\n"
                "   \"gamma\": 1, \"delta\": 5, \"fs\": 1}]}",
                "sys.json:3:3: key elements[0]: ",
                "gamma = 1 with delta = 5 is bistable");
  /* files */
  st = nsys_read_file ("/nonexistent/sys.json", &S, err, sizeof err);
  tap_ok (st != CONT_OK && S == NULL && strstr (err, "/nonexistent/sys.json")
          && strstr (err, "cannot open"),
          "missing file: error names the file (%s)", err);
  st = nsys_read_string (NULL, "x", &S, err, sizeof err);
  tap_ok (st == CONT_EINVAL && S == NULL, "NULL text: CONT_EINVAL");
  st = nsys_read_string ("{}", "x", NULL, err, sizeof err);
  tap_ok (st == CONT_EINVAL, "NULL out: CONT_EINVAL");
}

/* ---- mount files: read by the mount reader ------------------------------ */

static void
test_mount (void)
{
  char err[600], err2[600], why[64] = "";
  const char *path = MOUNT_EXAMPLES "/thesis_nonlinear.json";
  nsys *S = NULL, *R = NULL;
  int st = nsys_read_file (path, &S, err, sizeof err);
  int st2 = iso_mount_nsys_read_file (path, &R, err2, sizeof err2);
  tap_ok (st == CONT_OK && S && S->ndof == 6 && S->nelem == 4
          && S->has_base, "a mount file (\"isolators\") reads as a six-DOF "
          "system (%s)", st ? err : "6 DOFs, 4 elements, base motion");
  tap_ok (st == CONT_OK && st2 == CONT_OK
          && systems_same (S, R, why, sizeof why),
          "it is the system of iso_mount_nsys_read_file%s%s",
          why[0] ? ": differs in " : "", why);
  nsys_free (S);
  nsys_free (R);
  S = (nsys *) 1;
  st = nsys_read_string ("{\"isolators\": [],\n \"body\": {\"mass\": 1}}",
                         "mount.json", &S, err, sizeof err);
  tap_ok (st == ISO_EPARAM && S == NULL
          && strncmp (err, "mount.json:1:", 13) == 0
          && strstr (err, "isolators"),
          "a bad mount file: the mount reader's located error (%s)", err);
}

/* ---- the example files reproduce the built-in FRFs -------- */

static void
frf_compare (const char *file, const nsys *S, const char *builtin,
             const char *setting, double value, size_t nh, double w0,
             double w1)
{
  char err[512];
  iso_model_type *T = S ? nsys_model_type (S, err, sizeof err) : NULL;
  iso_model *ms = T ? iso_model_alloc (T) : NULL;
  iso_model *mb = iso_model_alloc (iso_model_lookup (builtin));
  iso_frf_params par = iso_frf_params_default ();
  iso_frf_result *rs = NULL, *rb = NULL;
  int st1 = -1, st2 = -1;
  size_t i;
  if (!T || !ms || !mb)
    {
      tap_ok (0, "%s: model type of the file (%s)", file, T ? "alloc" : err);
      iso_model_free (ms);
      iso_model_free (mb);
      nsys_model_type_free (T);
      return;
    }
  if (setting)
    {
      iso_model_set (ms, setting, value);
      iso_model_set (mb, setting, value);
    }
  par.nh = nh;
  if (w1 > w0)
    {
      /* the hysteretic models: fewer samples and no stability, the same
       * for both (the comparison is of the harmonic balance) */
      par.nt = 256;
      par.stability = ISO_FRF_STAB_NONE;
    }
  if (iso_model_build (ms) == CONT_OK && iso_model_build (mb) == CONT_OK)
    {
      par.omega_start = w1 > w0 ? w0 : T->default_range[0];
      par.omega_end = w1 > w0 ? w1 : T->default_range[1];
      st1 = iso_frf_run (ms, &par, NULL, NULL, &rs);
      st2 = iso_frf_run (mb, &par, NULL, NULL, &rb);
    }
  if (rs && rb)
    tap_diag ("%s: %zu points in %.3f s; built-in %s: %zu points in %.3f s",
              file, rs->npoints, rs->time_s, builtin, rb->npoints,
              rb->time_s);
  tap_ok (st1 == CONT_OK && st2 == CONT_OK && rs && rb,
          "%s and %s%s%s trace Omega %g..%g at H = %zu", file, builtin,
          setting ? " with " : "", setting ? setting : "", par.omega_start,
          par.omega_end, nh);
  if (rs && rb && rs->has_peak && rb->has_peak)
    {
      tap_close (rs->peak.A1, rb->peak.A1, 1e-9 * (1 + rb->peak.A1),
                 "%s: peak A1 = built-in %s's (%.10g) to 1e-9", file, builtin,
                 rb->peak.A1);
      tap_close (rs->peak.omega, rb->peak.omega, 1e-9,
                 "%s: peak Omega = built-in's (%.10g) to 1e-9", file,
                 rb->peak.omega);
      tap_ok (rs->nfolds == rb->nfolds, "%s: %zu folds like the built-in",
              file, rb->nfolds);
      for (i = 0; i < rs->nfolds && i < rb->nfolds; i++)
        tap_close (rs->folds[i].omega, rb->folds[i].omega, 1e-9,
                   "%s: fold %zu at Omega = %.10g to 1e-9", file, i,
                   rb->folds[i].omega);
    }
  else
    tap_ok (0, "%s: both FRFs have a peak", file);
  iso_frf_result_free (rs);
  iso_frf_result_free (rb);
  iso_model_free (ms);
  iso_model_free (mb);
  nsys_model_type_free (T);
}

int
main (void)
{
  nsys *ex[4] = { NULL, NULL, NULL, NULL }, *all;
  size_t i;
  static const char *const names[4] = { "two_mass_cubic.json",
    "qzs_sdof.json", "friction2_sdof.json", "duffing.json" };
  test_examples (ex);
  all = test_all_keys ();
  test_variants ();
  test_errors ();
  test_mount ();
  for (i = 0; i < 4; i++)
    round_trip (names[i], ex[i]);
  round_trip ("the every-key system", all);
  frf_compare ("duffing.json", ex[3], "duffing", NULL, 0, 5, 0, 0);
  frf_compare ("duffing.json", ex[3], "duffing", "F", 0.05, 3, 0, 0);
  frf_compare ("qzs_sdof.json", ex[1], "qzs", "delta", 1.9, 5, 0, 0);
  frf_compare ("qzs_sdof.json", ex[1], "qzs", "Zhat", 0.05, 3, 0, 0);
  /* the hysteretic AFT is the slow one: around the peak */
  frf_compare ("friction2_sdof.json", ex[2], "friction2", NULL, 0, 3, 0.3,
               0.5);
  for (i = 0; i < 4; i++)
    nsys_free (ex[i]);
  nsys_free (all);
  return tap_done ();
}
