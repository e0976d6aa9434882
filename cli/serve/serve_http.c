/* cli/serve/serve_http.c -- the HTTP layer of isocont serve on
 * libmicrohttpd (doc/serve.md): one thread per connection (a request
 * that runs a job blocks only its own connection), bounded connections,
 * idle timeout, body size; the Host and Origin headers checked so only
 * the page itself (not another web site, not a rebinding DNS name) can
 * use a loopback server.  Every answer is JSON except the page. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <microhttpd.h>
#include "serve.h"

#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "unknown"
#endif

#if MHD_VERSION < 0x00097002
typedef int MHD_Result;
#else
typedef enum MHD_Result MHD_Result;
#endif

typedef struct
{
  char *body;
  size_t len;
  int too_big;
} upload;

static struct MHD_Daemon *daemon_;
static const serve_conf *conf_;
static int port_;
static int loopback_;

static MHD_Result
send_text (struct MHD_Connection *con, int code, const char *type,
           const char *text, size_t len)
{
  struct MHD_Response *r = MHD_create_response_from_buffer (
      len, (void *) text, MHD_RESPMEM_MUST_COPY);
  MHD_Result ret;
  if (r == NULL)
    return MHD_NO;
  MHD_add_response_header (r, "Content-Type", type);
  MHD_add_response_header (r, "Cache-Control", "no-store");
  MHD_add_response_header (r, "X-Content-Type-Options", "nosniff");
  MHD_add_response_header (r, "Content-Security-Policy",
                           "default-src 'self'; img-src 'self' data: blob:; "
                           "style-src 'self' 'unsafe-inline'; script-src "
                           "'self' 'unsafe-inline'; connect-src 'self'");
  ret = MHD_queue_response (con, (unsigned) code, r);
  MHD_destroy_response (r);
  return ret;
}

/* Sends o (stolen) as JSON. */
static MHD_Result
send_json (struct MHD_Connection *con, int code, json_t *o)
{
  char *s = o != NULL ? json_dumps (o, JSON_COMPACT) : NULL;
  MHD_Result r;
  json_decref (o);
  if (s == NULL)
    return send_text (con, 500, "application/json",
                      "{\"ok\":false,\"message\":\"out of memory\"}", 38);
  r = send_text (con, code, "application/json", s, strlen (s));
  free (s);
  return r;
}

static MHD_Result
send_error (struct MHD_Connection *con, int code, const char *fmt, ...)
{
  char msg[1024];
  va_list ap;
  va_start (ap, fmt);
  vsnprintf (msg, sizeof msg, fmt, ap);
  va_end (ap);
  return send_json (con, code, json_pack ("{s:b,s:i,s:s,s:s}", "ok", 0,
                                          "status", 1, "message", msg,
                                          "stderr", msg));
}

/* 1 if the Host (and Origin, when sent) name this server on loopback. */
static int
host_ok (struct MHD_Connection *con)
{
  const char *h = MHD_lookup_connection_value (con, MHD_HEADER_KIND,
                                               "Host");
  const char *o = MHD_lookup_connection_value (con, MHD_HEADER_KIND,
                                               "Origin");
  static const char *const names[] = { "127.0.0.1", "localhost", "[::1]" };
  size_t i;
  int hok = 0, ook = o == NULL;
  if (!loopback_)
    return 1;
  for (i = 0; i < 3; i++)
    {
      char want[64], origin[80];
      snprintf (want, sizeof want, "%s:%d", names[i], port_);
      snprintf (origin, sizeof origin, "http://%s", want);
      if (h != NULL && (strcmp (h, want) == 0 || strcmp (h, names[i]) == 0))
        hok = 1;
      if (o != NULL && strcmp (o, origin) == 0)
        ook = 1;
    }
  return hok && ook;
}

static json_t *
parse_body (const upload *u, char *msg, size_t len)
{
  json_error_t e;
  json_t *j = json_loadb (u->body != NULL ? u->body : "", u->len,
                          JSON_REJECT_DUPLICATES, &e);
  if (j == NULL)
    snprintf (msg, len, "isocont serve: the request body is not JSON: %s "
              "(line %d, column %d)", e.text, e.line, e.column);
  else if (!json_is_object (j))
    {
      snprintf (msg, len, "isocont serve: the request body must be a JSON "
                "object");
      json_decref (j);
      j = NULL;
    }
  return j;
}

static MHD_Result
do_post (struct MHD_Connection *con, const char *url, const upload *u)
{
  char msg[1200];
  json_t *req = parse_body (u, msg, sizeof msg), *o;
  int code = 200;
  if (req == NULL)
    return send_error (con, 400, "%s", msg);
  if (strcmp (url, "/api/run") == 0)
    o = serve_api_run (conf_, req, &code);
  else if (strcmp (url, "/api/cancel") == 0)
    {
      const char *slot = json_string_value (json_object_get (req, "slot"));
      int stop = json_is_true (json_object_get (req, "stop"));
      if (slot == NULL || strlen (slot) > SERVE_SLOTLEN)
        {
          json_decref (req);
          return send_error (con, 400, "isocont serve: cancel needs \"slot\" "
                             "(at most %d characters)", SERVE_SLOTLEN);
        }
      o = json_pack ("{s:b,s:b}", "ok", 1, "cancelled",
                     serve_job_cancel (slot, stop));
    }
  else if (strcmp (url, "/api/save") == 0)
    {
      const char *path = json_string_value (json_object_get (req, "path"));
      json_t *t = json_object_get (req, "text");
      json_t *chk;
      json_error_t e;
      if (!json_is_string (t) || path == NULL)
        {
          json_decref (req);
          return send_error (con, 400, "isocont serve: save needs \"path\" "
                             "and \"text\"");
        }
      chk = json_loads (json_string_value (t), 0, &e);
      if (chk == NULL)
        {
          json_decref (req);
          return send_error (con, 400, "isocont serve: not saved: the text is "
                             "not JSON: %s (line %d, column %d)", e.text,
                             e.line, e.column);
        }
      json_decref (chk);
      if (serve_file_save (conf_, path, json_string_value (t),
                           json_string_length (t), msg, sizeof msg) != 0)
        {
          json_decref (req);
          return send_error (con, 403, "isocont serve: not saved: %s", msg);
        }
      o = json_pack ("{s:b,s:s}", "ok", 1, "path", path);
    }
  else
    {
      json_decref (req);
      return send_error (con, 404, "isocont serve: no such API: %.100s", url);
    }
  json_decref (req);
  return send_json (con, code, o);
}

static MHD_Result
do_get (struct MHD_Connection *con, const char *url)
{
  if (strcmp (url, "/") == 0 || strcmp (url, "/index.html") == 0)
    return send_text (con, 200, "text/html; charset=utf-8",
                      (const char *) serve_page_html, serve_page_html_len);
  if (strcmp (url, "/api/health") == 0)
    return send_json (con, 200, json_pack ("{s:b,s:s}", "ok", 1, "version",
                                           PACKAGE_VERSION));
  if (strcmp (url, "/api/models") == 0)
    return send_json (con, 200, serve_models_json ());
  if (strcmp (url, "/api/files") == 0)
    return send_json (con, 200, serve_files_list (conf_));
  if (strcmp (url, "/api/file") == 0)
    {
      const char *p = MHD_lookup_connection_value (con, MHD_GET_ARGUMENT_KIND,
                                                   "path");
      char msg[600];
      size_t n = 0;
      char *t = p != NULL ? serve_file_read (conf_, p, &n, msg, sizeof msg)
                          : NULL;
      json_t *s;
      if (t == NULL)
        return send_error (con, p == NULL ? 400 : 403, "isocont serve: %s",
                           p == NULL ? "file needs ?path=" : msg);
      s = json_stringn (t, n);
      free (t);
      if (s == NULL)
        return send_error (con, 415, "isocont serve: %s is not UTF-8 text", p);
      return send_json (con, 200, json_pack ("{s:b,s:s,s:o}", "ok", 1, "path",
                                             p, "text", s));
    }
  if (strcmp (url, "/api/job") == 0)
    {
      const char *s = MHD_lookup_connection_value (con, MHD_GET_ARGUMENT_KIND,
                                                   "slot");
      if (s == NULL || strlen (s) > SERVE_SLOTLEN)
        return send_error (con, 400, "isocont serve: job needs ?slot=");
      return send_json (con, 200, serve_job_poll (s));
    }
  return send_error (con, 404, "isocont serve: not found: %.100s", url);
}

static MHD_Result
handler (void *cls, struct MHD_Connection *con, const char *url,
         const char *method, const char *version, const char *data,
         size_t *data_size, void **con_cls)
{
  upload *u = *con_cls;
  (void) cls;
  (void) version;
  if (u == NULL)
    {
      const char *cl = MHD_lookup_connection_value (con, MHD_HEADER_KIND,
                                                    "Content-Length");
      u = calloc (1, sizeof *u);
      if (u == NULL)
        return MHD_NO;
      *con_cls = u;
      if (!host_ok (con))
        return send_error (con, 403, "isocont serve: refused: the Host or "
                           "Origin header does not name this server");
      if (cl != NULL && strtod (cl, NULL) > SERVE_MAX_BODY)
        {
          u->too_big = 1;
          return send_error (con, 413, "isocont serve: request body larger "
                             "than %u bytes", SERVE_MAX_BODY);
        }
      return MHD_YES;
    }
  if (*data_size > 0)
    {
      if (!u->too_big && u->len + *data_size <= SERVE_MAX_BODY)
        {
          char *nb = realloc (u->body, u->len + *data_size + 1);
          if (nb == NULL)
            u->too_big = 1;
          else
            {
              u->body = nb;
              memcpy (u->body + u->len, data, *data_size);
              u->len += *data_size;
              u->body[u->len] = '\0';
            }
        }
      else if (!u->too_big)
        {
          u->too_big = 1;
          *data_size = 0;
          return send_error (con, 413, "isocont serve: request body larger "
                             "than %u bytes", SERVE_MAX_BODY);
        }
      *data_size = 0;
      return MHD_YES;
    }
  if (u->too_big)
    return send_error (con, 413, "isocont serve: request body larger than %u "
                       "bytes", SERVE_MAX_BODY);
  if (!conf_->quiet)
    fprintf (stderr, "isocont serve: %s %.200s\n", method, url);
  if (strcmp (method, "GET") == 0 || strcmp (method, "HEAD") == 0)
    return do_get (con, url);
  if (strcmp (method, "POST") == 0)
    return do_post (con, url, u);
  return send_error (con, 405, "isocont serve: method %.20s not allowed (GET, "
                     "POST)", method);
}

static void
completed (void *cls, struct MHD_Connection *con, void **con_cls,
           enum MHD_RequestTerminationCode toe)
{
  upload *u = *con_cls;
  (void) cls;
  (void) con;
  (void) toe;
  if (u != NULL)
    {
      free (u->body);
      free (u);
    }
  *con_cls = NULL;
}

int
serve_http_start (const serve_conf *c, const char *bind, int port,
                  int *bound_port, char *err, size_t errlen)
{
  struct sockaddr_in a4;
  struct sockaddr_in6 a6;
  struct sockaddr *sa;
  unsigned flags = MHD_USE_THREAD_PER_CONNECTION
                   | MHD_USE_INTERNAL_POLLING_THREAD;
  const union MHD_DaemonInfo *info;
  memset (&a4, 0, sizeof a4);
  memset (&a6, 0, sizeof a6);
  conf_ = c;
  if (inet_pton (AF_INET, bind, &a4.sin_addr) == 1)
    {
      a4.sin_family = AF_INET;
      a4.sin_port = htons ((unsigned short) port);
      sa = (struct sockaddr *) &a4;
      loopback_ = (ntohl (a4.sin_addr.s_addr) >> 24) == 127;
    }
  else if (inet_pton (AF_INET6, bind, &a6.sin6_addr) == 1)
    {
      a6.sin6_family = AF_INET6;
      a6.sin6_port = htons ((unsigned short) port);
      sa = (struct sockaddr *) &a6;
      flags |= MHD_USE_IPv6;
      loopback_ = IN6_IS_ADDR_LOOPBACK (&a6.sin6_addr);
    }
  else
    {
      snprintf (err, errlen, "--bind '%s': not an IPv4 or IPv6 address "
                "(e.g. 127.0.0.1)", bind);
      return -1;
    }
  daemon_ = MHD_start_daemon (
      flags, (unsigned short) port, NULL, NULL, &handler, NULL,
      MHD_OPTION_SOCK_ADDR, sa, MHD_OPTION_CONNECTION_LIMIT, (unsigned) 128,
      MHD_OPTION_CONNECTION_TIMEOUT, (unsigned) 10,
      MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t) 65536,
      MHD_OPTION_NOTIFY_COMPLETED, &completed, NULL, MHD_OPTION_END);
  if (daemon_ == NULL)
    {
      snprintf (err, errlen, "cannot listen on %s port %d (in use, or not "
                "allowed)", bind, port);
      return -1;
    }
  info = MHD_get_daemon_info (daemon_, MHD_DAEMON_INFO_BIND_PORT);
  port_ = info != NULL ? (int) info->port : port;
  *bound_port = port_;
  return 0;
}

void
serve_http_stop (void)
{
  if (daemon_ != NULL)
    MHD_stop_daemon (daemon_);
  daemon_ = NULL;
}
