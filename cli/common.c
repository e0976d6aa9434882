/* cli/common.c -- helpers shared by the isocont subcommands: arguments,
 * the SIGINT/SIGTERM flag polled by the long runs, and the cli_* wrappers
 * of the atomic output files (atomic.h).
 *
 * The interrupt flag is the one global of the program (the libraries have
 * none): the signal handler only sets a volatile sig_atomic_t. */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>
#include <jansson.h>
#include "cli.h"
#include "args.h"
#include "out.h"

const char *
cli_optval (int argc, char **argv, int *i, const char *opt, int *missing)
{
  size_t len = strlen (opt);
  const char *a = argv[*i];
  if (strncmp (a, opt, len) != 0)
    return NULL;
  if (a[len] == '=')
    return a + len + 1;
  if (a[len] != '\0')
    return NULL;
  if (*i + 1 >= argc)
    {
      *missing = 1;
      return NULL;
    }
  (*i)++;
  return argv[*i];
}

int
cli_parse_double (const char *s, const char *what, double *v)
{
  char *end;
  const char *why;
  errno = 0;
  *v = strtod (s, &end);
  why = cli_number_why (s, end, errno, *v);
  if (why != NULL)
    {
      fprintf (stderr, "isocont: %s: '%s' %s\n", what, s, why);
      return -1;
    }
  return 0;
}

const char *
cli_number_why (const char *s, const char *end, int err, double v)
{
  if (end == s || *end != '\0')
    return "is not a number";
  if (!isfinite (v))
    return "is not a finite number";
  if (err == ERANGE && fabs (v) < 1.0)
    return "is too small to be represented in full precision (below "
           "2.2e-308 in magnitude; write 0 for zero)";
  if (err == ERANGE)
    return "is too large (beyond 1.8e308 in magnitude)";
  return NULL;
}

int
cli_parse_size (const char *s, const char *what, size_t *v)
{
  char *end;
  unsigned long long u;
  if (*s == '-' || *s == '+' || *s == '\0')
    {
      fprintf (stderr, "isocont: %s: '%s' is not a non-negative integer\n",
               what, s);
      return -1;
    }
  errno = 0;
  u = strtoull (s, &end, 10);
  if (*end != '\0' || errno == ERANGE || u > 100000000ull)
    {
      fprintf (stderr, "isocont: %s: '%s' is not a non-negative integer "
               "(at most 1e8)\n", what, s);
      return -1;
    }
  *v = (size_t) u;
  return 0;
}

int
cli_parse_range (const char *s, double *w0, double *w1)
{
  const char *colon = strchr (s, ':');
  char buf[128];
  size_t len;
  if (colon == NULL || (len = (size_t) (colon - s)) >= sizeof buf)
    {
      fprintf (stderr, "isocont: --range: expected W0:W1, got '%s'\n", s);
      return -1;
    }
  memcpy (buf, s, len);
  buf[len] = '\0';
  if (cli_parse_double (buf, "--range W0", w0) != 0
      || cli_parse_double (colon + 1, "--range W1", w1) != 0)
    return -1;
  if (*w0 < 0 || !(*w0 < *w1))
    {
      fprintf (stderr, "isocont: --range: need 0 <= W0 < W1, got %g:%g\n",
               *w0, *w1);
      return -1;
    }
  return 0;
}

/* "W0:W1" with 0 < W0 < W1; messages start "isocont CMD: ". */
static int
omega_range (const char *cmd, const char *s, double *w0, double *w1)
{
  double a, b;
  if (cli_parse_range (s, &a, &b) != 0)
    return -1;
  if (!(a > 0))
    {
      fprintf (stderr, "isocont%s%s: --range: the Omega range must start "
               "above 0 (W0 > 0: at Omega = 0 there is no vibration, only "
               "the static deflection), got %s\n", cmd ? " " : "",
               cmd ? cmd : "", s);
      return -1;
    }
  *w0 = a;
  *w1 = b;
  return 0;
}

int
cli_parse_omega_range (const char *s, double *w0, double *w1)
{
  return omega_range (NULL, s, w0, w1);
}

int
cli_opt_omega_range (const struct cli_args *A, const struct cli_opt *o,
                     const char *val, const char *word)
{
  const cli_omega_range *R = o->dst;
  (void) word;
  if (strcmp (val, "auto") == 0)
    {
      if (R->is_auto == NULL)
        {
          fprintf (stderr, "isocont %s: --range auto is not available for "
                   "this command; give W0:W1 (W0 > 0)\n", A->cmd);
          return CLI_EUSAGE;
        }
      *R->is_auto = 1;
      return CLI_OK;
    }
  if (R->is_auto)
    *R->is_auto = 0;
  return omega_range (A->cmd, val, R->w0, R->w1) == 0 ? CLI_OK : CLI_EUSAGE;
}

int
cli_model_range (const iso_model_type *T, double *w0, double *w1)
{
  if (T == NULL || !(T->default_range[1] > T->default_range[0])
      || !(T->default_range[0] > 0))
    return 0;
  *w0 = T->default_range[0];
  *w1 = T->default_range[1];
  return 1;
}

int
cli_parent_dir_ok (const char *path, char *err, size_t errlen)
{
  const char *slash = strrchr (path, '/');
  char dir[4096];
  size_t len;
  struct stat sb;
  if (slash == NULL || slash == path)
    return 0;
  len = (size_t) (slash - path);
  if (len >= sizeof dir)
    len = sizeof dir - 1;
  memcpy (dir, path, len);
  dir[len] = '\0';
  if (stat (dir, &sb) == 0 && S_ISDIR (sb.st_mode))
    return 0;
  if (err != NULL && errlen > 0)
    snprintf (err, errlen, "the directory '%s' does not exist (isocont "
              "creates none; make it first)", dir);
  return -1;
}

int
cli_ensure_dir (const char *path)
{
  const char *slash = strrchr (path, '/');
  char dir[4096];
  size_t len;
  struct stat sb;
  if (slash == NULL || slash == path)
    return 0;
  len = (size_t) (slash - path);
  if (len >= sizeof dir)
    return -1;
  memcpy (dir, path, len);
  dir[len] = '\0';
  if (stat (dir, &sb) == 0)
    return S_ISDIR (sb.st_mode) ? 0 : -1;
  return mkdir (dir, 0777) == 0 ? 0 : -1;
}


/* ---- SIGINT / SIGTERM -------------------------------------------------- */

static volatile sig_atomic_t cli_signal_caught = 0;

static void
cli_on_signal (int sig)
{
  cli_signal_caught = sig;
}

int
cli_signals_install (void)
{
  static const int sigs[2] = { SIGINT, SIGTERM };
  struct sigaction sa;
  int i;
  memset (&sa, 0, sizeof sa);
  sa.sa_handler = cli_on_signal;
  sigemptyset (&sa.sa_mask);
  /* one-shot: a second ^C takes the default action and kills at once */
  sa.sa_flags = (int) SA_RESETHAND;
  for (i = 0; i < 2; i++)
    {
      struct sigaction old;
      /* a signal ignored on entry (nohup, a background job of a
       * non-interactive shell) stays ignored, as the convention is */
      if (sigaction (sigs[i], NULL, &old) != 0)
        return -1;
      if (old.sa_handler == SIG_IGN)
        continue;
      if (sigaction (sigs[i], &sa, NULL) != 0)
        return -1;
    }
  return 0;
}

int
cli_interrupted (void)
{
  return (int) cli_signal_caught;
}

int
cli_interrupt_status (void)
{
  int sig = (int) cli_signal_caught;
  return sig ? 128 + sig : CLI_OK;
}

int
cli_stdout_status (const char *cmd, int ret)
{
  int e = 0, bad = 0;
  errno = 0;
  if (fflush (stdout) != 0)
    bad = 1, e = errno;
  if (ferror (stdout))
    bad = 1;
  if (!bad)
    return ret;
  fprintf (stderr, "isocont%s%s: error writing to stdout: %s\n",
           cmd ? " " : "", cmd ? cmd : "", strerror (e ? e : EIO));
  clearerr (stdout);
  return ret == CLI_EUSAGE ? ret : CLI_EIO;
}

int
cli_interrupt_exit (const char *cmd, size_t npoints, const char *what)
{
  fprintf (stderr, "isocont %s: interrupted by signal, wrote %zu %s\n", cmd,
           npoints, what ? what : "points");
  return cli_interrupt_status ();
}

int
cli_progress_stop (void)
{
  return cli_signal_caught != 0;
}

/* ---- progress ---------------------------------------------------------- */

int
cli_progress_forced (void)
{
  const char *e = getenv ("ISOCONT_PROGRESS");
  return e != NULL && strcmp (e, "1") == 0;
}

int
cli_progress_wanted (int quiet)
{
  return !quiet && (isatty (2) || cli_progress_forced ());
}

void
cli_progress_line (const char *what, double done, double total,
                   const char *unit, const char *extra, double elapsed)
{
  int tty = isatty (2);
  double f = total > 0 ? done / total : 0.0;
  char left[64];
  if (f > 1.0)
    f = 1.0;
  if (f > 0.0 && elapsed > 0.0)
    snprintf (left, sizeof left, "about %.0f s left",
              elapsed / f * (1.0 - f));
  else
    snprintf (left, sizeof left, "time left unknown");
  fprintf (stderr, "%s  %s: %.4g / %.4g %s (%.0f %%)%s%s, %.1f s elapsed, "
           "%s%s", tty ? "\r" : "", what, done, total, unit, 100.0 * f,
           extra != NULL ? ", " : "", extra != NULL ? extra : "", elapsed,
           left, tty ? "   " : "\n");
  fflush (stderr);
}

double
cli_progress_clock (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

void
cli_progress_clear (void)
{
  if (isatty (2))
    fprintf (stderr, "\r%100s\r", "");
}

/* ---- output safety: the cli_* wrappers of atomic.h ------------------- */

FILE *
cli_open_atomic (const char *path, cli_atomic *a, char *err, size_t errlen)
{
  return atomic_open (path, a, err, errlen);
}

int
cli_commit_atomic (cli_atomic *a, int ok)
{
  return atomic_commit (a, ok);
}

int
cli_json_write (json_t *root, const char *path, size_t flags, char *err,
                size_t errlen)
{
  return atomic_json_write (root, path, flags, err, errlen);
}

int
cli_json_save (json_t *root, const char *path, size_t flags, char *err,
               size_t errlen)
{
  int st = cli_json_write (root, path, flags, err, errlen);
  json_decref (root);
  return st == 0 ? 0 : -1;
}

int
cli_plot_finish (cli_atomic *a, const char *script, const char *image,
                 int *rendered, char *err, size_t errlen)
{
  if (cli_commit_atomic (a, 1) != 0)
    {
      snprintf (err, errlen, "%s", a->err);
      return -1;
    }
  return cli_gnuplot_render (script, image, rendered, err, errlen) == 0 ? 0
                                                                        : -1;
}

void
cli_gnuplot_output (FILE *fp, const char *image)
{
  atomic_gp_output (fp, image);
}

int
cli_gnuplot_available (void)
{
  return atomic_gp_available ();
}

int
cli_gnuplot_render (const char *script, const char *image, int *rendered,
                    char *err, size_t errlen)
{
  return atomic_gp_render (script, image, rendered, err, errlen);
}
