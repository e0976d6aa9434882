/* cli/serve/serve_main.c -- "isocont serve": options, the start
 * directory, the jobs' scratch directory, the HTTP daemon, and the wait
 * for Ctrl-C / SIGTERM (doc/serve.md).  Built only when configure found
 * libmicrohttpd; otherwise serve_stub.c says so. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "cli.h"
#include "out.h"
#include "serve.h"

static void
serve_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont serve [--port N] [--bind ADDRESS] [--jobs N] [--timeout S]\n"
"                     [--wait S] [--quiet]\n"
"\n"
"Serves the interactive designer (isolator FRF, six-DOF mount, optimiser,\n"
"report) as one self-contained page at http://ADDRESS:N/ with a JSON API\n"
"that runs the same commands as the CLI (doc/serve.md).  Files are read and\n"
"saved only under the directory it is started in.  Ctrl-C stops it.\n"
"\n"
"  --port N        TCP port (default 8080; 0: any free port, printed)\n"
"  --bind ADDRESS  address to listen on (default 127.0.0.1, loopback only;\n"
"                  another address lets other machines run jobs here)\n"
"  --jobs N        jobs computed at once (default 2; the others wait)\n"
"  --timeout S     seconds a job may run before it is stopped (default 120)\n"
"  --wait S        seconds a request waits for a job place before it is\n"
"                  answered 503 busy (default 30; 0: at once)\n"
"  --quiet         no request log on stderr\n");
}

/* Parses a bounded integer option value. */
static int
int_arg (const char *opt, const char *v, long lo, long hi, long *out)
{
  char *end;
  long x;
  if (v == NULL)
    {
      fprintf (stderr, "isocont serve: %s needs a value\n", opt);
      return -1;
    }
  x = strtol (v, &end, 10);
  if (end == v || *end != '\0' || x < lo || x > hi)
    {
      fprintf (stderr, "isocont serve: %s '%s': give an integer from %ld to "
               "%ld\n", opt, v, lo, hi);
      return -1;
    }
  *out = x;
  return 0;
}

static serve_conf conf;

int
cli_serve (int argc, char **argv)
{
  const char *bind = "127.0.0.1", *tmpdir = getenv ("TMPDIR");
  long port = 8080, jobs = 2, timeout = 120, wait = 30;
  int a, bound = 0;
  char err[512];
  ssize_t n;
  memset (&conf, 0, sizeof conf);
  for (a = 1; a < argc; a++)
    {
      const char *v = a + 1 < argc ? argv[a + 1] : NULL;
      if (strcmp (argv[a], "--help") == 0 || strcmp (argv[a], "-h") == 0)
        {
          serve_usage (stdout);
          return CLI_OK;
        }
      else if (strcmp (argv[a], "--port") == 0)
        {
          if (int_arg ("--port", v, 0, 65535, &port) != 0)
            return CLI_EUSAGE;
          a++;
        }
      else if (strcmp (argv[a], "--jobs") == 0)
        {
          if (int_arg ("--jobs", v, 1, 64, &jobs) != 0)
            return CLI_EUSAGE;
          a++;
        }
      else if (strcmp (argv[a], "--timeout") == 0)
        {
          if (int_arg ("--timeout", v, 1, 86400, &timeout) != 0)
            return CLI_EUSAGE;
          a++;
        }
      else if (strcmp (argv[a], "--wait") == 0)
        {
          if (int_arg ("--wait", v, 0, 3600, &wait) != 0)
            return CLI_EUSAGE;
          a++;
        }
      else if (strcmp (argv[a], "--bind") == 0)
        {
          if (v == NULL)
            {
              fprintf (stderr, "isocont serve: --bind needs an address\n");
              return CLI_EUSAGE;
            }
          bind = v;
          a++;
        }
      else if (strcmp (argv[a], "--quiet") == 0)
        conf.quiet = 1;
      else
        {
          fprintf (stderr, "isocont serve: unknown option '%s' (see isocont "
                   "serve --help)\n", argv[a]);
          return CLI_EUSAGE;
        }
    }
  if (realpath (".", conf.root) == NULL)
    {
      fprintf (stderr, "isocont serve: cannot resolve the start directory\n");
      return CLI_EIO;
    }
  n = readlink ("/proc/self/exe", conf.exe, sizeof conf.exe - 1);
  if (n <= 0)
    {
      fprintf (stderr, "isocont serve: cannot find its own binary "
               "(/proc/self/exe)\n");
      return CLI_EIO;
    }
  conf.exe[n] = '\0';
  snprintf (conf.tmp, sizeof conf.tmp, "%s/isocont-serve.XXXXXX",
            tmpdir != NULL && tmpdir[0] == '/' ? tmpdir : "/tmp");
  if (mkdtemp (conf.tmp) == NULL)
    {
      fprintf (stderr, "isocont serve: cannot create a scratch directory in "
               "%s\n", tmpdir != NULL ? tmpdir : "/tmp");
      return CLI_EIO;
    }
  conf.max_jobs = (int) jobs;
  conf.timeout = (double) timeout;
  conf.queue_wait = (double) wait;
  signal (SIGPIPE, SIG_IGN);
  serve_jobs_init (&conf);
  if (serve_http_start (&conf, bind, (int) port, &bound, err, sizeof err)
      != 0)
    {
      fprintf (stderr, "isocont serve: %s\n", err);
      rmdir (conf.tmp);
      return CLI_EUSAGE;
    }
  if (strncmp (bind, "127.", 4) != 0 && strcmp (bind, "::1") != 0)
    fprintf (stderr, "isocont serve: warning: listening on %s: anyone who "
             "reaches this address can run jobs and read the JSON and text "
             "files under %s\n", bind, conf.root);
  printf ("isocont serve: http://%s%s%s:%d/ (files under %s; Ctrl-C stops)\n",
          strchr (bind, ':') ? "[" : "", bind, strchr (bind, ':') ? "]" : "",
          bound, conf.root);
  fflush (stdout);
  while (!cli_interrupted ())
    {
      struct timespec ts = { 0, 100000000L };
      nanosleep (&ts, NULL);
    }
  serve_jobs_shutdown ();
  serve_http_stop ();
  rmdir (conf.tmp);
  fprintf (stderr, "isocont serve: stopped\n");
  return cli_interrupt_status ();
}
