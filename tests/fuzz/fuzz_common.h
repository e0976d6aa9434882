/* tests/fuzz/fuzz_common.h -- helpers shared by the libFuzzer targets.
 *
 * Part of isocont.  The targets are built by tests/fuzz/build.sh with
 * clang -fsanitize=fuzzer,address,undefined straight from the library
 * sources ("make fuzz"); they are not part of "make check". */
#ifndef ISOCONT_FUZZ_COMMON_H
#define ISOCONT_FUZZ_COMMON_H

#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>

int LLVMFuzzerTestOneInput (const uint8_t *data, size_t size);
int LLVMFuzzerInitialize (int *argc, char ***argv);

/* Inputs longer than this are ignored (parsers are line based; this keeps
 * each run fast and the corpus small). */
#define FUZZ_MAX_INPUT 65536

/* NUL-terminated heap copy of data (embedded NULs kept: C parsers then see
 * a shorter string, which is what a C caller would pass). */
static inline char *
fuzz_strdup (const uint8_t *data, size_t size)
{
  char *s = malloc (size + 1);
  if (s == NULL)
    return NULL;
  memcpy (s, data, size);
  s[size] = '\0';
  return s;
}

/* Writes data to a private temporary file; returns its name (static
 * per-process buffer) or NULL. */
static inline const char *
fuzz_tmpfile (const uint8_t *data, size_t size)
{
  static char path[64];
  FILE *fp;
  if (path[0] == '\0')
    snprintf (path, sizeof path, "/tmp/isocont-fuzz-%ld.txt", (long) getpid ());
  fp = fopen (path, "wb");
  if (fp == NULL)
    return NULL;
  if (size > 0 && fwrite (data, 1, size, fp) != size)
    {
      fclose (fp);
      return NULL;
    }
  if (fclose (fp) != 0)
    return NULL;
  return path;
}

/* Splits s in place at '\n' into at most max pieces; returns the count. */
static inline size_t
fuzz_split_lines (char *s, char **out, size_t max)
{
  size_t n = 0;
  char *p = s;
  while (n < max && p != NULL)
    {
      char *e = strchr (p, '\n');
      if (e != NULL)
        *e = '\0';
      out[n++] = p;
      p = e ? e + 1 : NULL;
    }
  return n;
}

/* Called once.  GSL's default error handler stays: it aborts, so an input
 * that makes the library reach it is a crash the fuzzer reports (the
 * library never calls GSL with arguments GSL signals on). */
#define FUZZ_INIT_GSL()                                                     \
  int LLVMFuzzerInitialize (int *argc, char ***argv)                        \
  {                                                                         \
    (void) argc;                                                            \
    (void) argv;                                                            \
    return 0;                                                               \
  }

#endif /* ISOCONT_FUZZ_COMMON_H */
