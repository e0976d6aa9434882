/* cli/atomic.c -- atomic output files and gnuplot images rendered into a
 * temporary (see atomic.h).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <jansson.h>

#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

extern char **environ;

#include "atomic.h"

/* ---- atomic files ------------------------------------------------------ */

static char *
atomic_dupstr (const char *s)
{
  size_t n = strlen (s) + 1;
  char *d = malloc (n);
  if (d)
    memcpy (d, s, n);
  return d;
}

/* "DIR/NAME" + tail -> "DIR/.NAME" + tail + "XXXXXX" (NULL if no memory);
 * the CLI uses tail ".", giving DIR/.NAME.XXXXXX. */
static char *
atomic_temp_template (const char *path, const char *tail)
{
  const char *slash = strrchr (path, '/');
  size_t dlen = slash ? (size_t) (slash - path) + 1 : 0;
  size_t n = strlen (path) + strlen (tail) + 8;
  char *t = malloc (n + 1);
  if (t == NULL)
    return NULL;
  memcpy (t, path, dlen);
  t[dlen] = '.';
  strcpy (t + dlen + 1, path + dlen);
  strcat (t, tail);
  strcat (t, "XXXXXX");
  return t;
}

static mode_t
atomic_file_mode (void)
{
  mode_t um = umask (0);
  umask (um);
  return (mode_t) (0666 & ~um);
}

/* One step along a symbolic link: the target of the link p as a new
 * string (a relative target is taken from p's directory); NULL if p is
 * not a link (or on error). */
static char *
atomic_link_next (const char *p)
{
  char buf[4096], *next;
  const char *slash;
  ssize_t n;
  size_t dlen;
  struct stat lsb;
  if (lstat (p, &lsb) != 0 || !S_ISLNK (lsb.st_mode))
    return NULL;
  n = readlink (p, buf, sizeof buf - 1);
  if (n <= 0)
    return NULL;
  buf[n] = '\0';
  slash = strrchr (p, '/');
  dlen = (buf[0] != '/' && slash) ? (size_t) (slash - p) + 1 : 0;
  next = malloc (dlen + (size_t) n + 1);
  if (next == NULL)
    return NULL;
  memcpy (next, p, dlen);
  memcpy (next + dlen, buf, (size_t) n + 1);
  return next;
}

/* The file a chain of symbolic links (at most 16) ends at, as a new
 * string; NULL if path is not a link (or on error). */
static char *
atomic_resolve_link (const char *path)
{
  char *cur = NULL, *next;
  int depth;
  for (depth = 0;
       depth < 16 && (next = atomic_link_next (cur ? cur : path)) != NULL;
       depth++)
    {
      free (cur);
      cur = next;
    }
  return cur;
}

/* The descriptor a name of one of this process's open files stands for:
 * /dev/stdin, /dev/stdout, /dev/stderr (0, 1, 2), /dev/fd/N,
 * /proc/self/fd/N, /proc/thread-self/fd/N, /proc/PID/fd/N of our PID;
 * -1 for any other name. */
static int
atomic_fd_name (const char *p)
{
  static const char *const std[3] = { "/dev/stdin", "/dev/stdout",
                                      "/dev/stderr" };
  char own[64];
  const char *q = NULL;
  long fd = 0;
  int i;
  for (i = 0; i < 3; i++)
    if (strcmp (p, std[i]) == 0)
      return i;
  snprintf (own, sizeof own, "/proc/%ld/fd/", (long) getpid ());
  if (strncmp (p, "/dev/fd/", 8) == 0)
    q = p + 8;
  else if (strncmp (p, "/proc/self/fd/", 14) == 0)
    q = p + 14;
  else if (strncmp (p, "/proc/thread-self/fd/", 21) == 0)
    q = p + 21;
  else if (strncmp (p, own, strlen (own)) == 0)
    q = p + strlen (own);
  if (q == NULL || *q == '\0')
    return -1;
  for (; *q; q++)
    {
      if (*q < '0' || *q > '9' || fd > 1000000)
        return -1;
      fd = 10 * fd + (*q - '0');
    }
  return (int) fd;
}

/* The descriptor path names (atomic_fd_name), itself or through a chain of
 * symbolic links (at most 16); -1 if it names none. */
static int
atomic_stream_fd (const char *path)
{
  char *cur = NULL, *next;
  int depth, fd = atomic_fd_name (path);
  for (depth = 0; fd < 0 && depth < 16
                  && (next = atomic_link_next (cur ? cur : path)) != NULL;
       depth++)
    {
      free (cur);
      cur = next;
      fd = atomic_fd_name (cur);
    }
  free (cur);
  return fd;
}

/* Opens a stream on a copy of the open descriptor fd (in place: at the
 * descriptor's offset, appending if it was opened to append; never
 * truncated, never renamed over); stdout and stderr are flushed first so
 * the outputs keep their order.  NULL with a message in err. */
static FILE *
atomic_open_fd (const char *path, int fd, cli_atomic *a, char *err,
                size_t errlen)
{
  int d, fl;
  fflush (stdout);
  fflush (stderr);
  fl = fcntl (fd, F_GETFL);
  if (fl < 0 || (fl & O_ACCMODE) == O_RDONLY)
    {
      snprintf (err, errlen, "cannot write '%s': %s", path,
                fl < 0 ? strerror (errno) : "descriptor not open for writing");
      return NULL;
    }
  d = dup (fd);
  a->fp = d < 0 ? NULL : fdopen (d, "w");
  if (a->fp == NULL)
    {
      snprintf (err, errlen, "cannot write '%s': %s", path, strerror (errno));
      if (d >= 0)
        close (d);
      return NULL;
    }
  a->path = atomic_dupstr (path);
  a->direct = 1;
  return a->fp;
}

/* Creates the temporary beside path; returns the open descriptor and the
 * name in *tmp, or -1 (errno set). */
static int
atomic_make_temp (const char *path, const char *tail, char **tmp)
{
  int fd, e;
  *tmp = atomic_temp_template (path, tail);
  if (*tmp == NULL)
    {
      errno = ENOMEM;
      return -1;
    }
  fd = mkstemp (*tmp);
  if (fd < 0)
    {
      e = errno;
      free (*tmp);
      *tmp = NULL;
      errno = e;
      return -1;
    }
  /* like fopen "w": 0666 less the umask (mkstemp gives 0600) */
  (void) fchmod (fd, atomic_file_mode ());
  return fd;
}

FILE *
atomic_open (const char *path, cli_atomic *a, char *err, size_t errlen)
{
  int fd;
  memset (a, 0, sizeof *a);
  if (path == NULL || path[0] == '\0')
    {
      snprintf (err, errlen, "empty output file name");
      return NULL;
    }
  if (strcmp (path, "-") == 0)
    {
      a->fp = stdout;
      a->path = NULL;
      a->tmp = NULL;
      return stdout;
    }
  {
    /* a name of an open descriptor (/dev/stdout, /proc/self/fd/1, ...):
     * write through the descriptor, whatever file it is */
    int sfd = atomic_stream_fd (path);
    if (sfd >= 0)
      return atomic_open_fd (path, sfd, a, err, errlen);
  }
  {
    /* not a regular file (a device such as /dev/null, a FIFO): write it
     * directly, never rename over it */
    struct stat sb;
    if (stat (path, &sb) == 0 && !S_ISREG (sb.st_mode))
      {
        a->fp = fopen (path, "w");
        if (a->fp == NULL)
          {
            snprintf (err, errlen, "cannot write '%s': %s", path,
                      strerror (errno));
            return NULL;
          }
        a->path = atomic_dupstr (path);
        a->direct = 1;
        return a->fp;
      }
    /* a symbolic link: replace the file it points to, not the link */
    a->path = atomic_resolve_link (path);
  }
  if (a->path == NULL)
    a->path = atomic_dupstr (path);
  if (a->path == NULL)
    {
      snprintf (err, errlen, "out of memory");
      return NULL;
    }
  fd = atomic_make_temp (a->path, ".", &a->tmp);
  if (fd < 0)
    {
      snprintf (err, errlen, "cannot write '%s': %s", path, strerror (errno));
      free (a->path);
      a->path = NULL;
      return NULL;
    }
  a->fp = fdopen (fd, "w");
  if (a->fp == NULL)
    {
      snprintf (err, errlen, "cannot write '%s': %s", path, strerror (errno));
      close (fd);
      unlink (a->tmp);
      free (a->tmp);
      free (a->path);
      a->tmp = a->path = NULL;
      return NULL;
    }
  return a->fp;
}

int
atomic_commit (cli_atomic *a, int ok)
{
  int bad = 0, e = 0;
  if (a->fp == NULL)
    return -1;
  if (a->direct)
    {
      /* a device or FIFO written in place */
      if (fflush (a->fp) != 0 || ferror (a->fp))
        bad = 1, e = errno;
      if (fclose (a->fp) != 0 && !bad)
        bad = 1, e = errno;
      if (bad)
        snprintf (a->err, sizeof a->err, "error writing '%s': %s",
                  a->path ? a->path : "?", strerror (e ? e : EIO));
      a->fp = NULL;
      free (a->path);
      a->path = NULL;
      return (bad || !ok) ? -1 : 0;
    }
  if (a->tmp == NULL)
    {
      /* stdout: nothing to rename; report a write error */
      if (fflush (stdout) != 0 || ferror (stdout))
        {
          snprintf (a->err, sizeof a->err, "error writing to stdout: %s",
                    strerror (errno));
          bad = 1;
          clearerr (stdout); /* reported here, not again at the exit */
        }
      a->fp = NULL;
      return (bad || !ok) ? -1 : 0;
    }
  if (fflush (a->fp) != 0 || ferror (a->fp))
    bad = 1, e = errno;
  if (!bad && ok && fsync (fileno (a->fp)) != 0 && errno != EINVAL
      && errno != EROFS)
    bad = 1, e = errno;
  if (fclose (a->fp) != 0 && !bad)
    bad = 1, e = errno;
  a->fp = NULL;
  if (bad)
    snprintf (a->err, sizeof a->err, "error writing '%s': %s", a->path,
              strerror (e ? e : EIO));
  if (!bad && ok && rename (a->tmp, a->path) != 0)
    {
      snprintf (a->err, sizeof a->err, "cannot rename the temporary file onto "
                "'%s': %s", a->path, strerror (errno));
      bad = 1;
    }
  if (bad || !ok)
    unlink (a->tmp);
  free (a->tmp);
  free (a->path);
  a->tmp = a->path = NULL;
  return (bad || !ok) ? -1 : 0;
}

int
atomic_json_write (json_t *root, const char *path, size_t flags, char *err,
                size_t errlen)
{
  cli_atomic a;
  FILE *fp = atomic_open (path, &a, err, errlen);
  int st;
  if (fp == NULL)
    return -1;
  st = json_dumpf (root, fp, flags);
  if (st == 0 && fputc ('\n', fp) == EOF)
    st = -1;
  if (atomic_commit (&a, st == 0) != 0)
    {
      if (a.err[0])
        snprintf (err, errlen, "%s", a.err);
      else
        snprintf (err, errlen, "cannot write JSON to '%s'", path);
      return -1;
    }
  return 0;
}

/* ---- gnuplot ----------------------------------------------------------- */

/* s as a gnuplot single-quoted string ('' escapes ') into fp. */
static void
atomic_gp_quoted (FILE *fp, const char *s)
{
  fputc ('\'', fp);
  for (; *s; s++)
    {
      if (*s == '\'')
        fputc ('\'', fp);
      fputc (*s, fp);
    }
  fputc ('\'', fp);
}

void
atomic_gp_output (FILE *fp, const char *image)
{
  /* isocont renders into a temporary (isocont_output, given with -e) and
   * renames it; run by hand, the script writes the image itself */
  fprintf (fp, "if (exists(\"isocont_output\")) {\n"
               "  set output isocont_output\n} else {\n  set output ");
  atomic_gp_quoted (fp, image);
  fprintf (fp, "\n}\n");
}

int
atomic_gp_available (void)
{
  return GNUPLOT_PATH[0] != '\0' && access (GNUPLOT_PATH, X_OK) == 0;
}

/* 1 if path is written in place rather than renamed onto: a name of an
 * open descriptor or an existing file that is not a regular file. */
static int
atomic_in_place (const char *path)
{
  struct stat sb;
  return atomic_stream_fd (path) >= 0
         || (stat (path, &sb) == 0 && !S_ISREG (sb.st_mode));
}

/* Copies the file src into dst through atomic_open (in place for a
 * stream).  0 or -1 (message in err). */
static int
atomic_copy_into (const char *src, const char *dst, char *err, size_t errlen)
{
  char buf[65536];
  cli_atomic a;
  size_t n;
  int ok = 1;
  FILE *in = fopen (src, "rb"), *out;
  if (in == NULL)
    {
      snprintf (err, errlen, "cannot read the rendered image: %s",
                strerror (errno));
      return -1;
    }
  out = atomic_open (dst, &a, err, errlen);
  if (out == NULL)
    {
      fclose (in);
      return -1;
    }
  while (ok && (n = fread (buf, 1, sizeof buf, in)) > 0)
    ok = fwrite (buf, 1, n, out) == n;
  if (ferror (in))
    ok = 0;
  fclose (in);
  if (atomic_commit (&a, ok) != 0)
    {
      snprintf (err, errlen, "%s", a.err[0] ? a.err : "cannot write the image");
      return -1;
    }
  return 0;
}

int
atomic_gp_render (const char *script, const char *image, int *rendered,
                    char *err, size_t errlen)
{
  /* an image on a stream or device is rendered into a temporary of TMPDIR
   * and copied in place (never a temporary beside /dev/stdout renamed
   * over it) */
  const int inplace = atomic_in_place (image);
  const char *tdir = getenv ("TMPDIR");
  char tbase[4096];
  char *tmp = NULL, *def = NULL, *argv[5];
  size_t n, k = 0;
  pid_t pid;
  int fd, wst, ret = -1;
  *rendered = 0;
  if (!atomic_gp_available ())
    return 0;
  /* DIR/.NAME.png.XXXXXX: hidden, and no image extension */
  snprintf (tbase, sizeof tbase, "%s/isocont-image",
            tdir && tdir[0] ? tdir : "/tmp");
  fd = atomic_make_temp (inplace ? tbase : image, ".", &tmp);
  if (fd < 0)
    {
      snprintf (err, errlen, "cannot write '%s': %s", image, strerror (errno));
      return -1;
    }
  close (fd);
  n = 2 * strlen (tmp) + 32;
  def = malloc (n);
  if (def == NULL)
    {
      snprintf (err, errlen, "out of memory");
      goto done;
    }
  strcpy (def, "isocont_output='");
  k = strlen (def);
  for (const char *s = tmp; *s; s++)
    {
      if (*s == '\'')
        def[k++] = '\'';
      def[k++] = *s;
    }
  def[k++] = '\'';
  def[k] = '\0';
  argv[0] = (char *) "gnuplot";
  argv[1] = (char *) "-e";
  argv[2] = def;
  argv[3] = (char *) script;
  argv[4] = NULL;
  if (posix_spawn (&pid, GNUPLOT_PATH, NULL, NULL, argv, environ) != 0)
    {
      snprintf (err, errlen, "cannot run %s", GNUPLOT_PATH);
      goto done;
    }
  while (waitpid (pid, &wst, 0) < 0)
    if (errno != EINTR)
      {
        snprintf (err, errlen, "gnuplot failed on '%s'", script);
        goto done;
      }
  if (!WIFEXITED (wst) || WEXITSTATUS (wst) != 0)
    {
      snprintf (err, errlen, "gnuplot failed on '%s'", script);
      goto done;
    }
  {
    struct stat sb;
    if (stat (tmp, &sb) != 0 || sb.st_size == 0)
      {
        snprintf (err, errlen, "gnuplot wrote no image for '%s'", script);
        goto done;
      }
  }
  (void) chmod (tmp, atomic_file_mode ());
  if (inplace)
    {
      if (atomic_copy_into (tmp, image, err, errlen) != 0)
        goto done;
    }
  else if (rename (tmp, image) != 0)
    {
      snprintf (err, errlen, "cannot rename the temporary image onto '%s': %s",
                image, strerror (errno));
      goto done;
    }
  *rendered = 1;
  ret = 0;
done:
  if (ret != 0 || inplace)
    unlink (tmp);
  free (tmp);
  free (def);
  return ret;
}

