/* isolators/io/io_elements.h -- internal (not installed): the one table of
 * nonlinear element forms read by both JSON readers, the system-file
 * reader (an element of "elements") and the mount-file reader (an
 * element on an isolator axis of "nonlinear").
 *
 * Part of isocont (libiso).  An element object is {"type": T, "name": N,
 * KEY: value, ...}; the table (io_elements.c) lists for each type its
 * keys, which of them are required, their defaults and their ranges, and
 * every message about an element comes from here.  Where the element
 * acts ("between" / "weights" in a system file, the isolator axis in a
 * mount file) is the reader's: it passes the names of those keys so that
 * they are allowed.  A scalar is a number or the name of a declared
 * parameter; a mount file declares no parameters, so there it must be a
 * number (doc/mount-nonlinear.md).  Ranges are checked at the value (for
 * a parameter, at its default): k > 0, a > 0, gamma >= 0, delta > 1,
 * c >= 0, fs > 0, a spring-slider not bistable; the rest is
 * nsys_validate's.
 */
#ifndef ISO_IO_ELEMENTS_H
#define ISO_IO_ELEMENTS_H

#include <stddef.h>

#include <jansson.h>

#include "json_pos.h"
#include "nsys.h"

/* What an element reader reads against. */
typedef struct
{
  iso_json_pos *pos;  /* position of the element (borrowed)              */
  char *err;          /* message buffer (borrowed)                       */
  size_t errlen;
  const nsys *S;      /* declared parameters, or NULL: none (mount file) */
  size_t max_terms;   /* most polynomial terms, 0: no limit              */
  const char *const *place; /* NULL-terminated keys of the reader that
                               say where the element acts, or NULL       */
} iso_elem_rd;

/* Writes the message at the current path of r (at its last key when
 * at_key) and returns ISO_EPARAM. */
#define iso_elem_fail(r, at_key, ...) \
  iso_json_fail ((r)->pos, (at_key), (r)->err, (r)->errlen, __VA_ARGS__)

/* 1 for "comment" and "_comment" (allowed, and ignored, in every
 * object). */
int iso_elem_is_comment (const char *key);

/* 1 if s has no control characters, quotes or backslashes (names go
 * into CSV headers and JSON summaries). */
int iso_elem_printable (const char *s);

/* A number, or a string naming a declared parameter of r->S (its
 * default in x->v); the path of v is pushed.  ISO_EPARAM otherwise. */
int iso_elem_value (iso_elem_rd *r, const json_t *v, nsys_value *x);

/* Starts element object v (its path pushed): checks that it is an
 * object, reads "type" into e->kind, refuses keys that are neither the
 * type's, "type", "name", a comment nor in r->place, and copies a valid
 * "name" into e->name (left as it is when absent). */
int iso_elem_begin (iso_elem_rd *r, const json_t *v, nsys_element *e);

/* Reads the law of element object v (after iso_elem_begin): the type's
 * keys with their defaults (k = a = 1, linear, exact law, unsigned,
 * other scalars 0 literals), the polynomial terms (e->powers / e->coef
 * allocated by nsys_element_poly) and the range checks.  CONT_OK,
 * ISO_EPARAM or CONT_ENOMEM. */
int iso_elem_law (iso_elem_rd *r, const json_t *v, nsys_element *e);

#endif /* ISO_IO_ELEMENTS_H */
