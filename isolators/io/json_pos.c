/* isolators/io/json_pos.c -- internal: locate a key path in JSON text for
 * "FILE:LINE:COL: key PATH: message" errors (see json_pos.h).
 * Also the parsing and file reading both JSON readers share.
 * Part of isocont (libiso). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "iso.h"
#include "json_pos.h"

void
iso_json_pos_init (iso_json_pos *c, const char *text, const char *source)
{
  c->text = text;
  c->source = source;
  c->depth = 0;
  c->quoted = 0;
}

void
iso_json_push_key (iso_json_pos *c, const char *key)
{
  if (c->depth < ISO_JSON_MAXDEPTH)
    {
      c->path[c->depth].key = key;
      c->path[c->depth].index = 0;
    }
  c->depth++;
}

void
iso_json_push_index (iso_json_pos *c, size_t index)
{
  if (c->depth < ISO_JSON_MAXDEPTH)
    {
      c->path[c->depth].key = NULL;
      c->path[c->depth].index = index;
    }
  c->depth++;
}

void
iso_json_pop (iso_json_pos *c)
{
  if (c->depth > 0)
    c->depth--;
}

/* ---- the scanner (the text is valid JSON: jansson parsed it) ---------- */

static const char *
skip_ws (const char *p)
{
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
    p++;
  return p;
}

/* p at the opening quote; returns the position after the closing one. */
static const char *
skip_string (const char *p)
{
  p++;
  while (*p && *p != '"')
    {
      if (*p == '\\' && p[1])
        p++;
      p++;
    }
  return *p ? p + 1 : p;
}

static const char *
skip_value (const char *p)
{
  p = skip_ws (p);
  if (*p == '"')
    return skip_string (p);
  if (*p == '{' || *p == '[')
    {
      long level = 0;
      while (*p)
        {
          if (*p == '"')
            {
              p = skip_string (p);
              continue;
            }
          if (*p == '{' || *p == '[')
            level++;
          else if (*p == '}' || *p == ']')
            {
              level--;
              if (level == 0)
                return p + 1;
            }
          p++;
        }
      return p;
    }
  while (*p && *p != ',' && *p != '}' && *p != ']' && *p != ' '
         && *p != '\n' && *p != '\r' && *p != '\t')
    p++;
  return p;
}

size_t
iso_json_locate (const char *text, const iso_json_elem *path, size_t n,
                 int at_key)
{
  const char *p, *keypos = NULL;
  size_t i;
  if (text == NULL)
    return 0;
  p = skip_ws (text);
  if (n > ISO_JSON_MAXDEPTH)
    n = ISO_JSON_MAXDEPTH;
  for (i = 0; i < n; i++)
    {
      const char *start = p;
      keypos = NULL;
      if (path[i].key)
        {
          size_t klen = strlen (path[i].key);
          int found = 0;
          if (*p != '{')
            return (size_t) (start - text);
          p = skip_ws (p + 1);
          while (*p == '"')
            {
              const char *q = p;
              const char *k0 = p + 1, *k1 = skip_string (p);
              int match;
              if (k1 > k0 && k1[-1] == '"')
                k1--;
              match = (size_t) (k1 - k0) == klen
                      && strncmp (k0, path[i].key, klen) == 0;
              p = skip_ws (*k1 ? k1 + 1 : k1);
              if (*p == ':')
                p = skip_ws (p + 1);
              if (match)
                {
                  found = 1;
                  keypos = q;
                  break;
                }
              p = skip_ws (skip_value (p));
              if (*p == ',')
                p = skip_ws (p + 1);
            }
          if (!found)
            return (size_t) (start - text);
        }
      else
        {
          size_t j;
          if (*p != '[')
            return (size_t) (start - text);
          p = skip_ws (p + 1);
          for (j = 0; j < path[i].index; j++)
            {
              if (*p == ']' || !*p)
                return (size_t) (start - text);
              p = skip_ws (skip_value (p));
              if (*p == ',')
                p = skip_ws (p + 1);
            }
          if (*p == ']' || !*p)
            return (size_t) (start - text);
        }
    }
  if (at_key && keypos)
    return (size_t) (keypos - text);
  return (size_t) (p - text);
}

void
iso_json_line_col (const char *text, size_t off, int *line, int *col)
{
  size_t i;
  *line = 1;
  *col = 1;
  if (text == NULL)
    return;
  for (i = 0; i < off && text[i]; i++)
    {
      unsigned char ch = (unsigned char) text[i];
      if (ch == '\n')
        {
          (*line)++;
          *col = 1;
        }
      else if ((ch & 0xC0) != 0x80)
        (*col)++;
    }
}

static int
is_ident (const char *s)
{
  const char *p;
  if (!((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || *s == '_'))
    return 0;
  for (p = s; *p; p++)
    if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z')
          || (*p >= '0' && *p <= '9') || *p == '_'))
      return 0;
  return 1;
}

/* The path as text, elements[0].coefficients."3" ("(top level)" for the
 * empty path); keys that are not identifiers in double quotes unless
 * plain. */
static void
path_text (const iso_json_elem *path, size_t n, int plain, char *buf,
           size_t len)
{
  size_t i, used = 0;
  if (buf == NULL || len == 0)
    return;
  buf[0] = '\0';
  if (n > ISO_JSON_MAXDEPTH)
    n = ISO_JSON_MAXDEPTH;
  if (n == 0)
    {
      snprintf (buf, len, "(top level)");
      return;
    }
  for (i = 0; i < n && used < len; i++)
    {
      int w;
      if (path[i].key)
        w = snprintf (buf + used, len - used,
                      plain || is_ident (path[i].key) ? "%s%s" : "%s\"%s\"",
                      i ? "." : "", path[i].key);
      else
        w = snprintf (buf + used, len - used, "[%zu]", path[i].index);
      if (w < 0)
        break;
      used += (size_t) w;
    }
}

void
iso_json_vmessage (const iso_json_pos *c, int at_key, char *err,
                   size_t errlen, const char *fmt, va_list ap)
{
  char msg[512], key[256];
  int line, col;
  size_t n;
  if (err == NULL || errlen == 0)
    return;
  vsnprintf (msg, sizeof msg, fmt, ap);
  n = c->depth < ISO_JSON_MAXDEPTH ? c->depth : ISO_JSON_MAXDEPTH;
  iso_json_line_col (c->text, iso_json_locate (c->text, c->path, n, at_key),
                     &line, &col);
  path_text (c->path, n, c->quoted, key, sizeof key);
  if (c->quoted)
    snprintf (err, errlen, "%s:%d:%d: key '%s': %s",
              c->source ? c->source : "<json>", line, col, key, msg);
  else if (n == 0)
    snprintf (err, errlen, "%s:%d:%d: %s", c->source ? c->source : "<json>",
              line, col, msg);
  else
    snprintf (err, errlen, "%s:%d:%d: key %s: %s",
              c->source ? c->source : "<json>", line, col, key, msg);
}

int
iso_json_fail (const iso_json_pos *c, int at_key, char *err, size_t errlen,
               const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  iso_json_vmessage (c, at_key, err, errlen, fmt, ap);
  va_end (ap);
  return ISO_EPARAM;
}

void
iso_json_errf (char *err, size_t errlen, const char *fmt, ...)
{
  va_list ap;
  if (err == NULL || errlen == 0)
    return;
  va_start (ap, fmt);
  vsnprintf (err, errlen, fmt, ap);
  va_end (ap);
}

json_t *
iso_json_parse (const char *text, const char *source, char *err,
                size_t errlen)
{
  json_error_t je;
  json_t *root = json_loads (text, JSON_REJECT_DUPLICATES, &je);
  if (!root)
    iso_json_errf (err, errlen, "%s:%d:%d: JSON syntax error: %s",
          source ? source : "<json>", je.line, je.column, je.text);
  return root;
}

int
iso_json_slurp (const char *path, char **text, size_t *len, char *err,
                size_t errlen)
{
  if (err != NULL && errlen > 0)
    err[0] = '\0';
  return iso_input_read (path, 0, text, len, err, errlen);
}
