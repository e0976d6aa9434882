/* cli/serve/serve_files.c -- the files isocont serve may touch: only
 * under the directory it was started in (doc/serve.md, "Safety").  A
 * client's path is relative, made of plain names (letters, digits, '.',
 * '_', '-', no leading '.' or '-'), and resolves (symbolic links
 * followed) inside that directory; files are saved atomically. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "serve.h"

/* 1 if resolved lies inside root (or is root). */
static int
inside (const char *root, const char *resolved)
{
  size_t n = strlen (root);
  return strncmp (resolved, root, n) == 0
         && (resolved[n] == '/' || resolved[n] == '\0');
}

int
serve_path (const serve_conf *c, const char *rel, int must_exist, char *abs,
            size_t len, char *err, size_t errlen)
{
  const char *p;
  char joined[8300], res[PATH_MAX];
  size_t n = rel != NULL ? strlen (rel) : 0;
  if (n == 0 || n > 255)
    {
      snprintf (err, errlen, "path: give a file name of 1 to 255 characters");
      return -1;
    }
  if (rel[0] == '/')
    {
      snprintf (err, errlen, "path '%.100s': absolute paths are refused "
                "(the server only touches files under its start directory)",
                rel);
      return -1;
    }
  for (p = rel; *p != '\0'; p++)
    if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z')
          || (*p >= '0' && *p <= '9') || *p == '.' || *p == '_' || *p == '-'
          || *p == '/'))
      {
        snprintf (err, errlen, "path '%.100s': only letters, digits, '.', "
                  "'_', '-' and '/' are accepted", rel);
        return -1;
      }
  for (p = rel; *p != '\0';)
    {
      size_t k = strcspn (p, "/");
      if (k == 0 || p[0] == '.' || p[0] == '-')
        {
          snprintf (err, errlen, "path '%.100s': empty, hidden, '..' or "
                    "option-like components are refused (no file outside "
                    "the start directory)", rel);
          return -1;
        }
      p += k;
      if (*p == '/')
        p++;
    }
  snprintf (joined, sizeof joined, "%s/%s", c->root, rel);
  if (must_exist)
    {
      struct stat st;
      if (realpath (joined, res) == NULL)
        {
          snprintf (err, errlen, "path '%.100s': %s", rel, strerror (errno));
          return -1;
        }
      if (!inside (c->root, res))
        {
          snprintf (err, errlen, "path '%.100s': resolves outside the start "
                    "directory", rel);
          return -1;
        }
      if (stat (res, &st) != 0 || !S_ISREG (st.st_mode))
        {
          snprintf (err, errlen, "path '%.100s': not a regular file", rel);
          return -1;
        }
      snprintf (abs, len, "%s", res);
      return 0;
    }
  snprintf (abs, len, "%s", joined);
  return 0;
}

static int
listed (const char *name)
{
  size_t n = strlen (name);
  return (n > 5 && strcmp (name + n - 5, ".json") == 0)
         || (n > 4 && strcmp (name + n - 4, ".txt") == 0);
}

static void
list_dir (const serve_conf *c, const char *rel, int depth, json_t *out)
{
  char path[8300];
  DIR *d;
  struct dirent *e;
  snprintf (path, sizeof path, "%s%s%s", c->root, rel[0] ? "/" : "", rel);
  d = opendir (path);
  if (d == NULL)
    return;
  while ((e = readdir (d)) != NULL && json_array_size (out) < 500)
    {
      char sub[4096], full[8300];
      struct stat st;
      if (e->d_name[0] == '.' || e->d_name[0] == '-'
          || strcmp (e->d_name, "node_modules") == 0)
        continue;
      if (snprintf (sub, sizeof sub, "%s%s%s", rel, rel[0] ? "/" : "",
                    e->d_name) >= (int) sizeof sub
          || snprintf (full, sizeof full, "%s/%s", c->root, sub)
                 >= (int) sizeof full)
        continue;
      if (lstat (full, &st) != 0)
        continue;
      if (S_ISDIR (st.st_mode) && depth < 4)
        list_dir (c, sub, depth + 1, out);
      else if (S_ISREG (st.st_mode) && listed (e->d_name))
        {
          char abs[PATH_MAX], msg[256];
          if (serve_path (c, sub, 1, abs, sizeof abs, msg, sizeof msg) == 0)
            json_array_append_new (out, json_string (sub));
        }
    }
  closedir (d);
}

json_t *
serve_files_list (const serve_conf *c)
{
  json_t *a = json_array ();
  list_dir (c, "", 0, a);
  return a;
}

char *
serve_file_read (const serve_conf *c, const char *rel, size_t *len,
                 char *err, size_t errlen)
{
  char abs[PATH_MAX];
  FILE *fp;
  char *b;
  size_t n;
  if (serve_path (c, rel, 1, abs, sizeof abs, err, errlen) != 0)
    return NULL;
  fp = fopen (abs, "rb");
  if (fp == NULL)
    {
      snprintf (err, errlen, "path '%.100s': %s", rel, strerror (errno));
      return NULL;
    }
  b = malloc (SERVE_MAX_BODY + 1);
  if (b == NULL)
    {
      fclose (fp);
      snprintf (err, errlen, "out of memory");
      return NULL;
    }
  n = fread (b, 1, SERVE_MAX_BODY + 1, fp);
  fclose (fp);
  if (n > SERVE_MAX_BODY)
    {
      free (b);
      snprintf (err, errlen, "path '%.100s': larger than %u bytes", rel,
                SERVE_MAX_BODY);
      return NULL;
    }
  b[n] = '\0';
  if (len != NULL)
    *len = n;
  return b;
}

int
serve_file_save (const serve_conf *c, const char *rel, const char *text,
                 size_t len, char *err, size_t errlen)
{
  char abs[PATH_MAX], dir[PATH_MAX], rdir[PATH_MAX], tmp[PATH_MAX + 32];
  char *slash;
  size_t n = rel != NULL ? strlen (rel) : 0;
  int fd;
  struct stat st;
  if (serve_path (c, rel, 0, abs, sizeof abs, err, errlen) != 0)
    return -1;
  if (n < 6 || strcmp (rel + n - 5, ".json") != 0)
    {
      snprintf (err, errlen, "path '%.100s': only .json files are saved",
                rel);
      return -1;
    }
  snprintf (dir, sizeof dir, "%s", abs);
  slash = strrchr (dir, '/');
  *slash = '\0';
  if (realpath (dir, rdir) == NULL || !inside (c->root, rdir))
    {
      snprintf (err, errlen, "path '%.100s': its folder does not exist under "
                "the start directory", rel);
      return -1;
    }
  if (lstat (abs, &st) == 0 && !S_ISREG (st.st_mode))
    {
      snprintf (err, errlen, "path '%.100s': exists and is not a regular "
                "file", rel);
      return -1;
    }
  snprintf (tmp, sizeof tmp, "%s/.serve.XXXXXX", rdir);
  fd = mkstemp (tmp);
  if (fd < 0)
    {
      snprintf (err, errlen, "path '%.100s': %s", rel, strerror (errno));
      return -1;
    }
  if (write (fd, text, len) != (ssize_t) len || fsync (fd) != 0
      || close (fd) != 0)
    {
      snprintf (err, errlen, "path '%.100s': write failed: %s", rel,
                strerror (errno));
      unlink (tmp);
      return -1;
    }
  chmod (tmp, 0644);
  if (rename (tmp, abs) != 0)
    {
      snprintf (err, errlen, "path '%.100s': %s", rel, strerror (errno));
      unlink (tmp);
      return -1;
    }
  return 0;
}
