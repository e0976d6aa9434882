/* isolators/core/iso_input.c -- reading an input file (system, mount, PSD,
 * CSV) whole, with a size bound, so that no input can make a reader loop
 * or allocate without end.
 *
 * Part of isocont.  Directories, character and block devices (/dev/zero,
 * /dev/random) and sockets are refused by their type before anything is
 * read; regular files larger than the bound by their size; pipes and FIFOs
 * (`--model <(generator)`) are read up to the bound.  A NUL byte ends the
 * read at once: no text input of isocont contains one.  The FIFO is opened
 * without blocking, so a FIFO nobody writes to reads as empty instead of
 * waiting for a writer. */
#define _POSIX_C_SOURCE 200809L /* fmemopen, fcntl */

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "iso.h"

static int
input_fail (char *err, size_t errlen, int st, const char *fmt, ...)
{
  va_list ap;
  if (err != NULL && errlen > 0)
    {
      va_start (ap, fmt);
      vsnprintf (err, errlen, fmt, ap);
      va_end (ap);
    }
  return st;
}

/* Opens path for reading after checking its type and size.  Returns the
 * descriptor, or -1 with the message in err. */
static int
input_open (const char *path, size_t max_bytes, char *err, size_t errlen)
{
  struct stat sb;
  int fd, fl;
  if (stat (path, &sb) != 0)
    return input_fail (err, errlen, -1, "%s: cannot open: %s", path,
                       strerror (errno));
  if (S_ISDIR (sb.st_mode))
    return input_fail (err, errlen, -1, "%s: is a directory, not a file",
                       path);
  if (!S_ISREG (sb.st_mode) && !S_ISFIFO (sb.st_mode))
    return input_fail (err, errlen, -1, "%s: is a device or socket, not a "
                       "file", path);
  if (S_ISREG (sb.st_mode) && (unsigned long long) sb.st_size > max_bytes)
    return input_fail (err, errlen, -1, "%s: %llu bytes is larger than the "
                       "%zu bytes an input file may have", path,
                       (unsigned long long) sb.st_size, max_bytes);
  fd = open (path, O_RDONLY | O_NONBLOCK);
  if (fd < 0)
    return input_fail (err, errlen, -1, "%s: cannot open: %s", path,
                       strerror (errno));
  fl = fcntl (fd, F_GETFL);
  if (fl == -1 || fcntl (fd, F_SETFL, fl & ~O_NONBLOCK) == -1)
    {
      close (fd);
      return input_fail (err, errlen, -1, "%s: cannot read: %s", path,
                         strerror (errno));
    }
  return fd;
}

/* Reads fd to its end into *buf (n bytes, NUL-terminated).  Returns
 * CONT_OK or the error with the message in err; *buf is freed on error. */
static int
input_slurp_fd (int fd, const char *path, size_t max_bytes, char **buf,
                size_t *n, char *err, size_t errlen)
{
  size_t cap = 0;
  *buf = NULL;
  *n = 0;
  for (;;)
    {
      ssize_t got;
      if (*n + 4096 + 1 > cap)
        {
          size_t ncap = cap ? 2 * cap : 8192;
          char *nb = realloc (*buf, ncap);
          if (nb == NULL)
            return input_fail (err, errlen, CONT_ENOMEM, "%s: out of memory",
                               path);
          *buf = nb;
          cap = ncap;
        }
      got = read (fd, *buf + *n, 4096);
      if (got < 0 && errno == EINTR)
        continue;
      if (got < 0)
        return input_fail (err, errlen, CONT_EINVAL, "%s: read error: %s",
                           path, strerror (errno));
      if (got == 0)
        break;
      if (memchr (*buf + *n, '\0', (size_t) got) != NULL)
        return input_fail (err, errlen, CONT_EINVAL, "%s: contains a NUL "
                           "byte: not a text file", path);
      *n += (size_t) got;
      if (*n > max_bytes)
        return input_fail (err, errlen, CONT_EINVAL, "%s: more than the %zu "
                           "bytes an input file may have", path, max_bytes);
    }
  (*buf)[*n] = '\0';
  return CONT_OK;
}

int
iso_input_read (const char *path, size_t max_bytes, char **text, size_t *len,
                char *err, size_t errlen)
{
  char *buf;
  size_t n;
  int fd, st;
  if (text == NULL)
    return CONT_EINVAL;
  *text = NULL;
  if (len != NULL)
    *len = 0;
  if (path == NULL || path[0] == '\0')
    return input_fail (err, errlen, CONT_EINVAL, "no file name given");
  if (max_bytes == 0)
    max_bytes = ISO_INPUT_MAX_BYTES;
  fd = input_open (path, max_bytes, err, errlen);
  if (fd < 0)
    return CONT_EINVAL;
  st = input_slurp_fd (fd, path, max_bytes, &buf, &n, err, errlen);
  close (fd);
  if (st != CONT_OK)
    {
      free (buf);
      return st;
    }
  *text = buf;
  if (len != NULL)
    *len = n;
  return CONT_OK;
}

FILE *
iso_input_open (const char *path, size_t max_bytes, char **buf, char *err,
                size_t errlen)
{
  size_t n;
  FILE *fp;
  if (buf == NULL)
    return NULL;
  if (iso_input_read (path, max_bytes, buf, &n, err, errlen) != CONT_OK)
    return NULL;
  fp = fmemopen (*buf, n, "r");
  if (fp == NULL)
    {
      input_fail (err, errlen, 0, "%s: cannot read: %s", path,
                  strerror (errno));
      free (*buf);
      *buf = NULL;
    }
  return fp;
}
