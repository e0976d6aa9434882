/* tests/t_serve.c -- isocont serve under abuse and load (doc/serve.md,
 * "Safety"): 1000 malformed or hostile requests (bad JSON, huge numbers,
 * path traversal, oversized bodies, forbidden options and commands,
 * garbage HTTP, foreign Host/Origin, slow clients) each answered with a
 * refusal and the server still answering; 8 concurrent clients with
 * distinct designs each get their own result, equal to the CLI run
 * alone; a job cancelled (the server has one job place and does not
 * queue) frees its place, so the next request is served at once; SIGTERM
 * stops the server with status 143.  TAP; skipped when the binary was
 * built without libmicrohttpd. */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <math.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>
#include <jansson.h>
#include "tap.h"

static char isocont[4096];

/* Starts "isocont serve --port 0 --quiet ARGS" in dir; returns the pid
 * and the port it printed. */
static pid_t
start_server (const char *dir, const char *jobs, const char *wait,
              int *port)
{
  int p[2];
  pid_t pid;
  char line[512];
  FILE *fp;
  if (pipe (p) != 0)
    return -1;
  pid = fork ();
  if (pid == 0)
    {
      dup2 (p[1], 1);
      close (p[0]);
      if (chdir (dir) != 0)
        _exit (127);
      execl (isocont, isocont, "serve", "--port", "0", "--quiet", "--jobs",
             jobs, "--wait", wait, "--timeout", "60", (char *) NULL);
      _exit (127);
    }
  close (p[1]);
  fp = fdopen (p[0], "r");
  *port = 0;
  if (fp != NULL && fgets (line, sizeof line, fp) != NULL)
    {
      const char *c = strstr (line, "127.0.0.1:");
      if (c != NULL)
        *port = atoi (c + 10);
    }
  if (fp != NULL)
    fclose (fp);
  return pid;
}

static int
connect_to (int port)
{
  struct sockaddr_in a;
  struct timeval tv = { 60, 0 };
  int fd = socket (AF_INET, SOCK_STREAM, 0);
  memset (&a, 0, sizeof a);
  a.sin_family = AF_INET;
  a.sin_port = htons ((unsigned short) port);
  a.sin_addr.s_addr = htonl (INADDR_LOOPBACK);
  setsockopt (fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  if (connect (fd, (struct sockaddr *) &a, sizeof a) != 0)
    {
      close (fd);
      return -1;
    }
  return fd;
}

/* Sends raw bytes, reads the whole answer; returns the HTTP status (0:
 * no answer) and the body (malloc'd) in *body if body != NULL. */
static int
raw (int port, const char *req, size_t len, char **body)
{
  int fd = connect_to (port), code = 0;
  size_t n = 0, cap = 65536;
  char *b = malloc (cap + 1);
  ssize_t r;
  if (body != NULL)
    *body = NULL;
  if (fd < 0 || b == NULL)
    {
      free (b);
      if (fd >= 0)
        close (fd);
      return 0;
    }
  while (len > 0 && (r = send (fd, req, len, MSG_NOSIGNAL)) > 0)
    {
      req += r;
      len -= (size_t) r;
    }
  shutdown (fd, SHUT_WR);
  while ((r = recv (fd, b + n, cap - n, 0)) > 0)
    {
      n += (size_t) r;
      if (n == cap)
        {
          char *nb = realloc (b, 2 * cap + 1);
          if (nb == NULL)
            break;
          b = nb;
          cap *= 2;
        }
    }
  close (fd);
  b[n] = '\0';
  if (strncmp (b, "HTTP/1.", 7) == 0)
    code = atoi (b + 9);
  if (body != NULL)
    {
      char *s = strstr (b, "\r\n\r\n");
      *body = strdup (s != NULL ? s + 4 : "");
    }
  free (b);
  return code;
}

static int
post (int port, const char *path, const char *json, char **body)
{
  size_t n = strlen (json) + 256;
  char *req = malloc (n);
  int code;
  snprintf (req, n, "POST %s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Type: "
            "application/json\r\nContent-Length: %zu\r\nConnection: close\r\n"
            "\r\n%s", path, port, strlen (json), json);
  code = raw (port, req, strlen (req), body);
  free (req);
  return code;
}

static int
get (int port, const char *path, char **body)
{
  char req[1024];
  snprintf (req, sizeof req, "GET %s HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n"
            "Connection: close\r\n\r\n", path, port);
  return raw (port, req, strlen (req), body);
}

static int
healthy (int port)
{
  char *b = NULL;
  int ok = get (port, "/api/health", &b) == 200 && b != NULL
           && strstr (b, "\"ok\":true") != NULL;
  free (b);
  return ok;
}

/* ---- the hostile requests ---------------------------------------------- */

static const char *const bad_bodies[] = {
  "", "{", "}", "[]", "null", "42", "\"argv\"", "{\"argv\":", "{\"argv\":[}",
  "{\"argv\":\"frf\"}", "{\"argv\":[]}", "{\"argv\":[1,2]}",
  "{\"argv\":[\"rm\",\"-rf\",\"/\"]}", "{\"argv\":[\"serve\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--csv\",\"/etc/passwd\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--plot\",\"../x.png\"]}",
  "{\"argv\":[\"report\",\"--out\",\"/tmp/x\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--harmonics\",\"100000\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--samples\",\"1e300\"]}",
  "{\"argv\":[\"optimise\",\"qzs\",\"--maxeval\",\"99999999\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"../../etc/passwd\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"/etc/passwd\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"examples/../../../etc/passwd\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\".hidden.json\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"link.json\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"a b.json\"]}",
  "{\"argv\":[\"mount\",\"random\",\"--model\",\"m.json\",\"--psd\",\"../p.txt\"]}",
  "{\"argv\":[\"mount\",\"nuke\",\"--model\",\"m.json\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"@text\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--set\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"extra\"]}",
  "{\"argv\":[\"frf\",\"duffing\"],\"slot\":\"xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\"}",
  "{\"argv\":[\"frf\",\"duffing\"],\"argv\":[\"frf\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--set\",\"zeta=\\u0000\"]}",
  "\xff\xfe{\"argv\":[\"frf\"]}",
  "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[",
  "{\"argv\":[\"frf\",\"duffing\",\"--max-points\",\"1e9\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--model\",\"../x\"]}",
  "{\"argv\":[\"models\",\"--bogus\"]}",
};

/* Requests that reach the CLI, which refuses them with its message. */
static const char *const cli_bodies[] = {
  "{\"argv\":[\"frf\",\"duffing\",\"--set\",\"zeta=1e999\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--set\",\"zeta=-1e308\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--set\",\"F=nan\"]}",
  "{\"argv\":[\"frf\",\"nosuchmodel\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--range\",\"3:1\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--harmonics\",\"0\"]}",
  "{\"argv\":[\"frf\",\"duffing\",\"--harmonics\",\"-7\"]}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"@text\"],\"text\":\"{\\\"body\\\":\"}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"@text\"],\"text\":\"{\\\"body\\\":{\\\"mass\\\":1e400}}\"}",
  "{\"argv\":[\"mount\",\"modal\",\"--model\",\"m.json\"]}",
};

static const char *const bad_raw[] = {
  "GARBAGE\r\n\r\n", "GET\r\n\r\n", "GET / HTTP/9.9\r\n\r\n",
  "DELETE /api/run HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /../../etc/passwd HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /api/file?path=../../etc/passwd HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /api/file?path=%2Fetc%2Fpasswd HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /api/file?path=link.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /api/file HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET /api/job HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
  "GET / HTTP/1.1\r\nHost: evil.example:80\r\n\r\n",
  "POST /api/run HTTP/1.1\r\nHost: 127.0.0.1\r\nOrigin: http://evil.example\r\n"
  "Content-Length: 2\r\n\r\n{}",
  "POST /api/run HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 99999999999\r\n\r\n{",
  "POST /api/run HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -5\r\n\r\n{}",
  "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 45\r\n\r\n"
  "{\"path\":\"../escape.json\",\"text\":\"{}\"}       ",
  "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 37\r\n\r\n"
  "{\"path\":\"x.sh\",\"text\":\"#!/bin/sh\"}",
  "POST /api/cancel HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\n\r\n{}",
  "POST /api/nope HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\n\r\n{}",
};

/* One hostile request number i: 1 if it was refused (4xx, or 200 with
 * ok false from the CLI) and nothing else happened. */
static int
hostile (int port, int i, char *what, size_t wl)
{
  size_t nb = sizeof bad_bodies / sizeof bad_bodies[0];
  size_t nc = sizeof cli_bodies / sizeof cli_bodies[0];
  size_t nr = sizeof bad_raw / sizeof bad_raw[0];
  char *body = NULL;
  int code, k = i % 20, ok;
  if (k == 19 && (size_t) (i / 20) < 5 * nc)
    {
      /* reaches the CLI (about 50 of 1000) */
      const char *b = cli_bodies[(size_t) (i / 20) % nc];
      snprintf (what, wl, "CLI refusal %.60s", b);
      code = post (port, "/api/run", b, &body);
      ok = code == 200 && body != NULL && strstr (body, "\"ok\":false")
           && strstr (body, "\"status\":1");
    }
  else if (k == 18)
    {
      /* an oversized body: 2 MiB */
      size_t n = (size_t) 2 << 20;
      char *big = malloc (n + 1);
      memset (big, 'x', n);
      big[n] = '\0';
      snprintf (what, wl, "oversized body");
      code = post (port, "/api/run", big, &body);
      free (big);
      ok = code == 413 || code == 0; /* refused, or the connection cut */
    }
  else if (k >= 12)
    {
      const char *r = bad_raw[(size_t) i % nr];
      snprintf (what, wl, "raw %.50s", r);
      code = raw (port, r, strlen (r), &body);
      ok = code == 0 || (code >= 400 && code < 500) || code == 505;
    }
  else
    {
      const char *b = bad_bodies[(size_t) i % nb];
      snprintf (what, wl, "body %.60s", b);
      code = post (port, (i & 1) ? "/api/run" : "/api/save", b, &body);
      ok = code >= 400 && code < 500 && body != NULL
           && strstr (body, "\"ok\":false") != NULL;
    }
  if (!ok)
    tap_diag ("%s -> %d %.300s", what, code, body != NULL ? body : "");
  free (body);
  return ok;
}

/* ---- concurrent clients ------------------------------------------------- */

typedef struct
{
  int port, k;
  double peak, omega;
  char cmd[256];
  int ok;
} client;

static void *
client_run (void *arg)
{
  client *c = arg;
  char req[512], *body = NULL;
  json_t *j, *peak;
  snprintf (req, sizeof req, "{\"argv\":[\"frf\",\"duffing\",\"--set\","
            "\"F=%g\",\"--harmonics\",\"3\"],\"slot\":\"client%d\"}",
            0.02 * (c->k + 1), c->k);
  c->ok = post (c->port, "/api/run", req, &body) == 200;
  j = body != NULL ? json_loads (body, 0, NULL) : NULL;
  peak = json_object_get (json_object_get (j, "json"), "peak");
  c->peak = json_real_value (json_object_get (peak, "A1"));
  c->omega = json_real_value (json_object_get (peak, "Omega"));
  snprintf (c->cmd, sizeof c->cmd, "%s",
            json_string_value (json_object_get (j, "command"))
                ? json_string_value (json_object_get (j, "command"))
                : "");
  json_decref (j);
  free (body);
  return NULL;
}

/* The peak of the same design from the CLI alone. */
static double
cli_peak (int k)
{
  char cmd[4200], buf[65536];
  FILE *p;
  size_t n;
  json_t *j;
  double v;
  snprintf (cmd, sizeof cmd, "%s frf duffing --set F=%g --harmonics 3 "
            "--json - --quiet 2>/dev/null", isocont, 0.02 * (k + 1));
  p = popen (cmd, "r");
  if (p == NULL)
    return NAN;
  n = fread (buf, 1, sizeof buf - 1, p);
  pclose (p);
  buf[n] = '\0';
  j = json_loads (buf, 0, NULL);
  v = json_real_value (json_object_get (json_object_get (j, "peak"), "A1"));
  json_decref (j);
  return v;
}

/* ---- a cancelled job ----------------------------------------------------- */

typedef struct
{
  int port, code;
  char *body;
} longjob;

static void *
long_run (void *arg)
{
  longjob *l = arg;
  l->code = post (l->port, "/api/run",
                  "{\"argv\":[\"optimise\",\"friction2\",\"--preset\","
                  "\"table3-6\",\"--set\",\"Zhat=0.045\",\"--vars\",\"Fs:1:40\","
                  "\"--objective\",\"peak\",\"--harmonics\",\"5\","
                  "\"--maxeval\",\"5000\"],"
                  "\"slot\":\"long\"}", &l->body);
  return NULL;
}

int
main (void)
{
  const char *tb = getenv ("top_builddir");
  char dir[] = "/tmp/t_serve.XXXXXX", path[4200], what[256];
  int port = 0, i, refused = 0, alive = 1, status = 0, slow[20];
  pid_t pid;
  FILE *fp;
  snprintf (isocont, sizeof isocont, "%s/cli/isocont", tb ? tb : ".");
  if (realpath (isocont, path) != NULL)
    snprintf (isocont, sizeof isocont, "%.4000s", path);
  snprintf (path, sizeof path, "%s serve --help 2>&1 | grep -q 'Not built'",
            isocont);
  if (system (path) == 0)
    {
      tap_skip ("isocont serve", "built without libmicrohttpd "
                "(apt-get install libmicrohttpd-dev, then ./configure)");
      return tap_done ();
    }
  if (mkdtemp (dir) == NULL)
    return 99;
  /* the start directory: one mount file, a symbolic link out of it */
  snprintf (path, sizeof path, "%s/m.json", dir);
  fp = fopen (path, "w");
  fprintf (fp, "{\"body\": {\"mass\": 0}, \"isolators\": []}\n");
  fclose (fp);
  snprintf (path, sizeof path, "%s/link.json", dir);
  if (symlink ("/etc/passwd", path) != 0)
    tap_diag ("no symbolic link");

  pid = start_server (dir, "2", "30", &port);
  tap_ok (pid > 0 && port > 0, "serve --port 0 starts and prints its port (%d)",
          port);
  tap_ok (healthy (port), "GET /api/health answers");

  /* slow clients: 20 connections that send half a request and stall */
  for (i = 0; i < 20; i++)
    {
      slow[i] = connect_to (port);
      if (slow[i] >= 0)
        send (slow[i], "POST /api/run HTTP/1.1\r\nHost: 127.0.0.1\r\n"
              "Content-Length: 100\r\n\r\n{\"argv\":", 70, MSG_NOSIGNAL);
    }
  tap_ok (healthy (port), "20 stalled slow clients: the server still answers");

  for (i = 0; i < 1000; i++)
    {
      struct timeval t0, t1;
      double dt;
      gettimeofday (&t0, NULL);
      refused += hostile (port, i, what, sizeof what);
      gettimeofday (&t1, NULL);
      dt = (double) (t1.tv_sec - t0.tv_sec) + 1e-6 * (double) (t1.tv_usec - t0.tv_usec);
      if (dt > 0.5)
        tap_diag ("slow (%.2f s): %s", dt, what);
      if (i % 100 == 99 && !healthy (port))
        {
          alive = 0;
          tap_diag ("no answer after request %d (%s)", i, what);
          break;
        }
    }
  tap_ok (refused == 1000, "1000 malformed or hostile requests refused "
          "(%d of 1000 with the expected refusal)", refused);
  tap_ok (alive && healthy (port), "the server answers after them");
  for (i = 0; i < 20; i++)
    if (slow[i] >= 0)
      close (slow[i]);
  snprintf (path, sizeof path, "%s/../escape.json", dir);
  tap_ok (access (path, F_OK) != 0, "nothing written outside the start "
          "directory");
  {
    char *b = NULL;
    int code = get (port, "/api/file?path=link.json", &b);
    tap_ok (code == 403 && b != NULL && strstr (b, "root:") == NULL,
            "a symbolic link out of the start directory is not followed");
    free (b);
  }

  /* saving: a .json under the start directory, atomically */
  {
    char *b = NULL;
    int code = post (port, "/api/save", "{\"path\":\"saved.json\",\"text\":"
                     "\"{\\\"body\\\": {}}\"}", &b);
    snprintf (path, sizeof path, "%s/saved.json", dir);
    fp = fopen (path, "r");
    tap_ok (code == 200 && fp != NULL, "/api/save writes saved.json in the "
            "start directory (%d %.200s)", code, b ? b : "");
    if (fp != NULL)
      fclose (fp);
    free (b);
  }

  /* 8 concurrent clients */
  {
    client c[8];
    pthread_t th[8];
    int good = 0;
    for (i = 0; i < 8; i++)
      {
        memset (&c[i], 0, sizeof c[i]);
        c[i].port = port;
        c[i].k = i;
        pthread_create (&th[i], NULL, client_run, &c[i]);
      }
    for (i = 0; i < 8; i++)
      pthread_join (th[i], NULL);
    for (i = 0; i < 8; i++)
      {
        char want[64];
        double ref = cli_peak (i);
        snprintf (want, sizeof want, "--set F=%g ", 0.02 * (i + 1));
        if (c[i].ok && strstr (c[i].cmd, want) != NULL && isfinite (ref)
            && fabs (c[i].peak - ref) <= 1e-9 * ref)
          good++;
        else
          tap_diag ("client %d: ok %d, command '%s', peak %.12g, CLI alone "
                    "%.12g", i, c[i].ok, c[i].cmd, c[i].peak, ref);
      }
    tap_ok (good == 8, "8 concurrent clients: each its own design, the peak "
            "of the CLI run alone (%d of 8)", good);
    for (i = 1; i < 8; i++)
      if (!(c[i].peak > c[i - 1].peak))
        break;
    tap_ok (i == 8, "the peaks grow with the force F = 0.02 ... 0.16: no "
            "result crossed");
  }
  kill (pid, SIGTERM);
  waitpid (pid, &status, 0);
  tap_ok (WIFEXITED (status) && WEXITSTATUS (status) == 143,
          "SIGTERM stops the server (exit 143)");

  /* one job place, no queue: a cancelled job must free it at once */
  pid = start_server (dir, "1", "0", &port);
  {
    longjob l = { port, 0, NULL };
    pthread_t th;
    char *b = NULL;
    int running = 0, code, k;
    pthread_create (&th, NULL, long_run, &l);
    for (k = 0; k < 200 && !running; k++)
      {
        usleep (20000);
        if (get (port, "/api/job?slot=long", &b) == 200 && b != NULL
            && strstr (b, "\"running\":true") != NULL)
          running = 1;
        free (b);
        b = NULL;
      }
    tap_ok (running, "a long optimisation is running");
    code = post (port, "/api/run", "{\"argv\":[\"frf\",\"duffing\","
                 "\"--harmonics\",\"1\"],\"slot\":\"other\"}", &b);
    tap_ok (code == 503 && b && strstr (b, "busy"), "while it runs, the one "
            "job place is taken: another job is refused busy (%d)", code);
    free (b);
    b = NULL;
    code = post (port, "/api/cancel", "{\"slot\":\"long\"}", &b);
    tap_ok (code == 200 && b && strstr (b, "\"cancelled\":true"),
            "/api/cancel stops it");
    free (b);
    b = NULL;
    code = post (port, "/api/run", "{\"argv\":[\"frf\",\"duffing\","
                 "\"--harmonics\",\"1\"],\"slot\":\"other\"}", &b);
    tap_ok (code == 200 && b && strstr (b, "\"ok\":true"), "the request after "
            "the cancel is served at once (%d %.200s)", code, b ? b : "");
    free (b);
    pthread_join (th, NULL);
    tap_ok (l.code == 200 && l.body && strstr (l.body, "\"cancelled\":true"),
            "the cancelled request is answered as cancelled");
    free (l.body);
  }
  kill (pid, SIGTERM);
  waitpid (pid, &status, 0);
  snprintf (path, sizeof path, "rm -rf '%s'", dir);
  if (system (path) != 0)
    tap_diag ("could not remove %s", dir);
  return tap_done ();
}
