/* isolators/nsys/nsys_mtx.c -- Matrix Market matrices for system files.
 *
 * Part of isocont (libiso).  Reads a square real matrix in the Matrix
 * Market coordinate format as FE codes export them ("%%MatrixMarket
 * matrix coordinate real|integer general|symmetric", 1-based "i j value"
 * lines; repeated entries are summed, symmetric files give both
 * triangles) into a dense row-major array (doc/systems.md, "Matrices
 * from Matrix Market files").  Nothing here prints or aborts.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nsys.h"

#define MTX_LINE 1024

#define FAIL(...) (snprintf (err, errlen, __VA_ARGS__), ISO_EPARAM)

/* Lower-cases s in place. */
static void
mtx_lower (char *s)
{
  for (; *s; s++)
    *s = (char) tolower ((unsigned char) *s);
}

/* Parses the banner: *sym = 1 for symmetric, 0 for general. */
static int
mtx_banner (const char *path, char *line, int *sym, char *err,
            size_t errlen)
{
  char tag[32], obj[32], fmt[32], field[32], symm[32];
  mtx_lower (line);
  if (sscanf (line, "%31s %31s %31s %31s %31s", tag, obj, fmt, field, symm)
          != 5
      || strcmp (tag, "%%matrixmarket") != 0 || strcmp (obj, "matrix") != 0)
    return FAIL ("%s: not a Matrix Market file (the first line must be "
                 "\"%%%%MatrixMarket matrix coordinate real general\")",
                 path);
  if (strcmp (fmt, "coordinate") != 0)
    return FAIL ("%s: format '%s' is not supported (coordinate only)", path,
                 fmt);
  if (strcmp (field, "real") != 0 && strcmp (field, "integer") != 0)
    return FAIL ("%s: field '%s' is not supported (real or integer)", path,
                 field);
  if (strcmp (symm, "general") == 0)
    *sym = 0;
  else if (strcmp (symm, "symmetric") == 0)
    *sym = 1;
  else
    return FAIL ("%s: symmetry '%s' is not supported (general or "
                 "symmetric)", path, symm);
  return CONT_OK;
}

/* Reads the entries after the size line into A (n x n, zeroed). */
static int
mtx_entries (FILE *fp, const char *path, size_t n, size_t nnz, int sym,
             double *A, char *err, size_t errlen)
{
  char line[MTX_LINE];
  size_t k = 0;
  long lineno = 0;
  while (k < nnz && fgets (line, sizeof line, fp) != NULL)
    {
      long i, j;
      double v;
      char *e1, *e2, *e3;
      lineno++;
      if (line[0] == '%' || strspn (line, " \t\r\n") == strlen (line))
        continue;
      i = strtol (line, &e1, 10);
      j = strtol (e1, &e2, 10);
      v = strtod (e2, &e3);
      if (e1 == line || e2 == e1 || e3 == e2)
        return FAIL ("%s: entry %zu: expected \"row column value\"", path,
                     k + 1);
      if (i < 1 || j < 1 || (size_t) i > n || (size_t) j > n)
        return FAIL ("%s: entry %zu: index (%ld, %ld) outside 1..%zu", path,
                     k + 1, i, j, n);
      if (!isfinite (v))
        return FAIL ("%s: entry %zu (%ld, %ld) is not finite", path, k + 1,
                     i, j);
      A[(size_t) (i - 1) * n + (size_t) (j - 1)] += v;
      if (sym && i != j)
        A[(size_t) (j - 1) * n + (size_t) (i - 1)] += v;
      k++;
    }
  if (k < nnz)
    return FAIL ("%s: %zu entries announced, %zu found", path, nnz, k);
  return CONT_OK;
}

int
nsys_mtx_read (const char *path, size_t n, double *A, char *err,
               size_t errlen)
{
  char line[MTX_LINE];
  FILE *fp;
  int sym = 0, st;
  unsigned long rows, cols, nnz;
  size_t i;
  if (err == NULL)
    errlen = 0;
  if (path == NULL || A == NULL || n == 0)
    return CONT_EINVAL;
  fp = fopen (path, "r");
  if (fp == NULL)
    return FAIL ("%s: cannot open the Matrix Market file", path);
  if (fgets (line, sizeof line, fp) == NULL)
    {
      fclose (fp);
      return FAIL ("%s: empty file", path);
    }
  st = mtx_banner (path, line, &sym, err, errlen);
  while (st == CONT_OK)
    {
      if (fgets (line, sizeof line, fp) == NULL)
        {
          st = FAIL ("%s: no size line", path);
          break;
        }
      if (line[0] == '%' || strspn (line, " \t\r\n") == strlen (line))
        continue;
      if (sscanf (line, "%lu %lu %lu", &rows, &cols, &nnz) != 3)
        st = FAIL ("%s: expected the size line \"rows columns entries\"",
                   path);
      else if (rows != n || cols != n)
        st = FAIL ("%s: the matrix is %lu x %lu, the system has %zu DOFs",
                   path, rows, cols, n);
      else if (nnz > (unsigned long) n * n)
        st = FAIL ("%s: %lu entries for a %zu x %zu matrix", path, nnz, n,
                   n);
      break;
    }
  if (st == CONT_OK)
    {
      for (i = 0; i < n * n; i++)
        A[i] = 0.0;
      st = mtx_entries (fp, path, n, (size_t) nnz, sym, A, err, errlen);
    }
  fclose (fp);
  return st;
}
