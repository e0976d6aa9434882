/* cli/serve/serve_job.c -- the jobs of isocont serve: each request's
 * command line runs as a child process of this binary, in its own scratch
 * directory, with bounded memory, time and output (doc/serve.md, "Jobs").
 * A slot names a client's job: a new job in the same slot (a slider moved
 * again) kills the running one at once, and /api/cancel stops it.  At
 * most max_jobs run together; a request waits (bounded) for a free one. */
#define _GNU_SOURCE /* pipe2 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>
#include "serve.h"

#define LIVE_MAX 20000 /* live history points kept per job */

typedef struct
{
  int used;
  char slot[SERVE_SLOTLEN + 1];
  unsigned long gen;  /* which job of the slot this is                  */
  unsigned long latest; /* the newest request of the slot: only it may
                           start; older waiting ones give up          */
  double latest_seq;    /* the client's sequence number of it (requests
                           on different connections may arrive out of
                           order: a lower number never supersedes)    */
  int running;
  int kill_sig;       /* 0, or the signal the waiter must send          */
  int cancelled;
  size_t nlive;
  double *live;       /* nlive pairs (index, objective)                 */
} slot_state;

static struct
{
  pthread_mutex_t mu;
  pthread_cond_t cv;
  const serve_conf *conf;
  int running;
  unsigned long counter;
  slot_state s[SERVE_MAX_SLOTS];
} J = { PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, NULL, 0, 0,
        { { 0, "", 0, 0, 0.0, 0, 0, 0, 0, NULL } } };

static double
now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

int
serve_jobs_init (const serve_conf *conf)
{
  J.conf = conf;
  return 0;
}

void
serve_jobs_shutdown (void)
{
  size_t i;
  pthread_mutex_lock (&J.mu);
  for (i = 0; i < SERVE_MAX_SLOTS; i++)
    if (J.s[i].running)
      J.s[i].kill_sig = SIGKILL;
  pthread_mutex_unlock (&J.mu);
}

/* The slot of that name (created if new; the least recently used idle
 * slot is reused when the table is full), or NULL; J.mu held. */
static slot_state *
slot_get (const char *name, int create)
{
  size_t i;
  slot_state *freeslot = NULL;
  for (i = 0; i < SERVE_MAX_SLOTS; i++)
    {
      if (J.s[i].used && strcmp (J.s[i].slot, name) == 0)
        return &J.s[i];
      if (!J.s[i].running
          && (freeslot == NULL || !J.s[i].used
              || (freeslot->used && J.s[i].gen < freeslot->gen)))
        freeslot = &J.s[i];
    }
  if (!create || freeslot == NULL)
    return NULL;
  free (freeslot->live);
  memset (freeslot, 0, sizeof *freeslot);
  freeslot->used = 1;
  snprintf (freeslot->slot, sizeof freeslot->slot, "%s", name);
  return freeslot;
}

/* Returns once the job has ended and its place is free (a request after
 * the cancel is served at once), or after 10 s (a stopped optimisation
 * finishes its evaluation first; the time bound still applies). */
int
serve_job_cancel (const char *slot, int stop)
{
  slot_state *s;
  int was = 0;
  unsigned long gen;
  struct timespec dl;
  clock_gettime (CLOCK_REALTIME, &dl);
  dl.tv_sec += 10;
  pthread_mutex_lock (&J.mu);
  s = slot_get (slot, 0);
  if (s != NULL && s->running)
    {
      s->kill_sig = stop ? SIGTERM : SIGKILL;
      s->cancelled = 1;
      was = 1;
      gen = s->gen;
      while (s->running && s->gen == gen)
        if (pthread_cond_timedwait (&J.cv, &J.mu, &dl) == ETIMEDOUT)
          break;
    }
  pthread_mutex_unlock (&J.mu);
  return was;
}

json_t *
serve_job_poll (const char *slot)
{
  json_t *o = json_object (), *h = json_array ();
  slot_state *s;
  size_t i;
  pthread_mutex_lock (&J.mu);
  s = slot_get (slot, 0);
  json_object_set_new (o, "running", json_boolean (s != NULL && s->running));
  if (s != NULL)
    for (i = 0; i < s->nlive; i++)
      json_array_append_new (h, json_pack ("[f,f]", s->live[2 * i],
                                           isfinite (s->live[2 * i + 1])
                                               ? s->live[2 * i + 1]
                                               : 0.0));
  pthread_mutex_unlock (&J.mu);
  json_object_set_new (o, "history", h);
  return o;
}

/* Appends a chunk to a growing buffer, keeping at most cap bytes. */
static void
buf_add (char **buf, size_t *len, size_t *cap, const char *d, size_t n,
         size_t limit)
{
  if (*len + n > limit)
    n = *len < limit ? limit - *len : 0;
  if (n == 0)
    return;
  if (*len + n + 1 > *cap)
    {
      size_t nc = (*len + n + 1) * 2;
      char *nb = realloc (*buf, nc);
      if (nb == NULL)
        return;
      *buf = nb;
      *cap = nc;
    }
  memcpy (*buf + *len, d, n);
  *len += n;
  (*buf)[*len] = '\0';
}

/* Parses the complete lines "index,objective,status" of the live history
 * in lb (consumed) into the slot (J.mu taken here). */
static void
live_lines (unsigned long gen, slot_state *s, char *lb, size_t *ll)
{
  char *p = lb, *nl;
  pthread_mutex_lock (&J.mu);
  while ((nl = memchr (p, '\n', (size_t) (lb + *ll - p))) != NULL)
    {
      double i, f;
      *nl = '\0';
      if (s->gen == gen && sscanf (p, "%lf,%lf", &i, &f) == 2
          && s->nlive < LIVE_MAX)
        {
          double *nb = realloc (s->live, (s->nlive + 1) * 2 * sizeof *nb);
          if (nb != NULL)
            {
              s->live = nb;
              s->live[2 * s->nlive] = i;
              s->live[2 * s->nlive + 1] = f;
              s->nlive++;
            }
        }
      p = nl + 1;
    }
  pthread_mutex_unlock (&J.mu);
  *ll = (size_t) (lb + *ll - p);
  memmove (lb, p, *ll);
}

/* Writes the request's files into dir; 0 or -1. */
static int
write_files (const char *dir, const char *const files[])
{
  size_t i;
  for (i = 0; files != NULL && files[i] != NULL; i += 2)
    {
      char path[4400];
      FILE *fp;
      size_t n = strlen (files[i + 1]);
      snprintf (path, sizeof path, "%s/%s", dir, files[i]);
      fp = fopen (path, "w");
      if (fp == NULL)
        return -1;
      if (fwrite (files[i + 1], 1, n, fp) != n)
        {
          fclose (fp);
          return -1;
        }
      if (fclose (fp) != 0)
        return -1;
    }
  return 0;
}

/* Takes a job place (waiting at most queue_wait s) and the slot; kills
 * the slot's running job.  Returns the slot or NULL (busy). */
static slot_state *
job_enter (const char *slot, double seq, unsigned long *gen,
           int *superseded)
{
  slot_state *s;
  struct timespec dl;
  double wait = J.conf->queue_wait;
  unsigned long me;
  clock_gettime (CLOCK_REALTIME, &dl);
  dl.tv_sec += (time_t) wait;
  pthread_mutex_lock (&J.mu);
  me = ++J.counter;
  s = slot_get (slot, 1);
  if (s != NULL && seq > 0 && seq < s->latest_seq)
    {
      *superseded = 1; /* a newer request of the slot came first */
      pthread_mutex_unlock (&J.mu);
      return NULL;
    }
  if (s != NULL)
    {
      s->latest = me;
      s->latest_seq = seq;
    }
  if (s != NULL && s->running)
    {
      s->kill_sig = SIGKILL; /* superseded: ends within a poll period */
      s->cancelled = 1;
      dl.tv_sec += 2;
    }
  while (s != NULL && (J.running >= J.conf->max_jobs || s->running))
    {
      if (pthread_cond_timedwait (&J.cv, &J.mu, &dl) == ETIMEDOUT)
        {
          s = NULL;
          break;
        }
      s = slot_get (slot, 0);
      if (s == NULL || s->latest != me)
        {
          /* a newer request of the slot came while this one waited */
          *superseded = 1;
          s = NULL;
          break;
        }
    }
  if (s != NULL)
    {
      J.running++;
      s->running = 1;
      s->kill_sig = 0;
      s->cancelled = 0;
      s->gen = *gen = me;
      s->nlive = 0;
    }
  pthread_mutex_unlock (&J.mu);
  return s;
}

static void
job_leave (slot_state *s, unsigned long gen, int *cancelled)
{
  pthread_mutex_lock (&J.mu);
  J.running--;
  if (s->gen == gen)
    {
      *cancelled = s->cancelled;
      s->running = 0;
    }
  pthread_cond_broadcast (&J.cv);
  pthread_mutex_unlock (&J.mu);
}

/* The child: pipes onto 1, 2 (and 3 for the live history), limits, the
 * scratch directory as working directory, then exec.  Only
 * async-signal-safe calls between fork and exec. */
static void
child (const char *dir, int out, int err, int live, char *const argv[],
       char *const envp[], const char *exe)
{
  struct rlimit rl;
  dup2 (out, 1);
  dup2 (err, 2);
  if (live >= 0)
    dup2 (live, 3);
#ifndef __SANITIZE_ADDRESS__ /* AddressSanitizer reserves terabytes */
  rl.rlim_cur = rl.rlim_max = (rlim_t) 2 << 30; /* 2 GiB of memory */
  setrlimit (RLIMIT_AS, &rl);
#endif
  rl.rlim_cur = rl.rlim_max = 64 << 20;         /* 64 MiB per file  */
  setrlimit (RLIMIT_FSIZE, &rl);
  if (chdir (dir) != 0)
    _exit (127);
  execve (exe, argv, envp);
  _exit (127);
}

/* Waits for the child, collecting its outputs, killing it on cancel or
 * at the time bound. */
static int
job_wait (pid_t pid, int fo, int fe, int fl, slot_state *s,
          unsigned long gen, serve_result *res)
{
  size_t olen = 0, ocap = 0, elen = 0, ecap = 0, ll = 0;
  char lb[8192];
  double t0 = now ();
  int status = 0, killed = 0, fds[3] = { fo, fe, fl };
  for (;;)
    {
      struct pollfd pf[3];
      int i, n = 0, sig;
      for (i = 0; i < 3; i++)
        if (fds[i] >= 0)
          {
            pf[n].fd = fds[i];
            pf[n].events = POLLIN;
            pf[n].revents = 0;
            n++;
          }
      if (n == 0)
        break;
      poll (pf, (nfds_t) n, 20);
      for (i = 0; i < n; i++)
        if (pf[i].revents & (POLLIN | POLLHUP | POLLERR))
          {
            char buf[16384];
            ssize_t r = read (pf[i].fd, buf, sizeof buf);
            int k = pf[i].fd == fo ? 0 : pf[i].fd == fe ? 1 : 2;
            if (r <= 0)
              {
                close (fds[k]);
                fds[k] = -1;
              }
            else if (k == 0)
              buf_add (&res->out, &olen, &ocap, buf, (size_t) r,
                       SERVE_MAX_OUT);
            else if (k == 1)
              buf_add (&res->err, &elen, &ecap, buf, (size_t) r,
                       SERVE_MAX_ERR);
            else
              {
                size_t m = (size_t) r;
                if (ll + m > sizeof lb)
                  ll = 0; /* a line longer than the buffer: dropped */
                if (m <= sizeof lb)
                  {
                    memcpy (lb + ll, buf, m);
                    ll += m;
                    live_lines (gen, s, lb, &ll);
                  }
              }
          }
      pthread_mutex_lock (&J.mu);
      sig = s->gen == gen ? s->kill_sig : SIGKILL;
      if (sig != 0 && s->gen == gen)
        s->kill_sig = 0;
      pthread_mutex_unlock (&J.mu);
      if (sig == 0 && now () - t0 > J.conf->timeout && killed == 0)
        {
          sig = SIGTERM;
          res->timed_out = 1;
        }
      if (sig == SIGTERM && killed == 0)
        killed = 1, kill (pid, SIGTERM);
      else if (sig == SIGKILL || (killed == 1 && now () - t0 > J.conf->timeout + 2))
        killed = 2, kill (pid, SIGKILL);
    }
  while (waitpid (pid, &status, 0) < 0 && errno == EINTR)
    ;
  res->time_s = now () - t0;
  if (WIFEXITED (status))
    return WEXITSTATUS (status);
  return 128 + (WIFSIGNALED (status) ? WTERMSIG (status) : 0);
}

int
serve_job_run (const char *slot, double seq, char *const argv[],
               const char *const files[], int live, serve_result *res)
{
  int po[2] = { -1, -1 }, pe[2] = { -1, -1 }, pl[2] = { -1, -1 };
  char **envp;
  char *args[SERVE_MAX_ARGS + 2];
  size_t i, ne = 0;
  slot_state *s;
  unsigned long gen = 0;
  int superseded = 0;
  pid_t pid;
  extern char **environ;
  memset (res, 0, sizeof *res);
  res->status = -1;
  snprintf (res->dir, sizeof res->dir, "%s/job.XXXXXX", J.conf->tmp);
  if (mkdtemp (res->dir) == NULL
      || write_files (res->dir, files) != 0)
    {
      res->err = strdup ("isocont serve: cannot write the job's scratch "
                         "directory");
      return -1;
    }
  /* the server's environment (library paths of an uninstalled build,
   * locale), without the progress and live-history settings it sets */
  for (i = 0; environ[i] != NULL; i++)
    ;
  envp = malloc ((i + 4) * sizeof *envp);
  if (envp == NULL)
    {
      res->err = strdup ("isocont serve: out of memory");
      return -1;
    }
  for (i = 0; environ[i] != NULL; i++)
    if (strncmp (environ[i], "ISOCONT_PROGRESS=", 17) != 0
        && strncmp (environ[i], "ISOCONT_LIVE_HISTORY=", 21) != 0)
      envp[ne++] = environ[i];
  envp[ne++] = (char *) "ISOCONT_PROGRESS=0";
  if (getenv ("OPENBLAS_NUM_THREADS") == NULL)
    envp[ne++] = (char *) "OPENBLAS_NUM_THREADS=1"; /* no BLAS thread pool
                                                      started per job */
  if (live)
    envp[ne++] = (char *) "ISOCONT_LIVE_HISTORY=3";
  envp[ne] = NULL;
  args[0] = (char *) "isocont";
  for (i = 0; argv[i] != NULL && i < SERVE_MAX_ARGS; i++)
    args[i + 1] = argv[i];
  args[i + 1] = NULL;
  s = job_enter (slot, seq, &gen, &superseded);
  if (s == NULL && superseded)
    {
      free (envp);
      res->cancelled = 1;
      res->out = strdup ("");
      res->err = strdup ("isocont serve: superseded by a newer request of "
                         "the same slot");
      return 0;
    }
  if (s == NULL)
    {
      free (envp);
      res->err = strdup ("isocont serve: busy: every job place is taken "
                         "(try again)");
      return -1;
    }
  if (pipe2 (po, O_CLOEXEC) != 0 || pipe2 (pe, O_CLOEXEC) != 0
      || (live && pipe2 (pl, O_CLOEXEC) != 0))
    pid = -1;
  else
    pid = fork ();
  if (pid == 0)
    child (res->dir, po[1], pe[1], live ? pl[1] : -1, args, envp,
           J.conf->exe);
  if (po[1] >= 0)
    close (po[1]);
  if (pe[1] >= 0)
    close (pe[1]);
  if (pl[1] >= 0)
    close (pl[1]);
  if (pid < 0)
    {
      int dummy = 0;
      if (po[0] >= 0)
        close (po[0]);
      if (pe[0] >= 0)
        close (pe[0]);
      if (pl[0] >= 0)
        close (pl[0]);
      job_leave (s, gen, &dummy);
      free (envp);
      res->err = strdup ("isocont serve: cannot start the job");
      return -1;
    }
  free (envp);
  res->status = job_wait (pid, po[0], pe[0], live ? pl[0] : -1, s, gen, res);
  job_leave (s, gen, &res->cancelled);
  if (res->out == NULL)
    res->out = strdup ("");
  if (res->err == NULL)
    res->err = strdup ("");
  return 0;
}

char *
serve_result_file (const serve_result *res, const char *name, size_t *len)
{
  char path[4400];
  FILE *fp;
  char *b;
  size_t n;
  snprintf (path, sizeof path, "%s/%s", res->dir, name);
  fp = fopen (path, "rb");
  if (fp == NULL)
    return NULL;
  b = malloc (SERVE_MAX_OUT + 1);
  if (b == NULL)
    {
      fclose (fp);
      return NULL;
    }
  n = fread (b, 1, SERVE_MAX_OUT, fp);
  fclose (fp);
  b[n] = '\0';
  if (len != NULL)
    *len = n;
  return b;
}

/* Removes a directory tree of the scratch area (no symlinks followed:
 * the jobs only write plain files and folders). */
static void
rm_tree (const char *path, int depth)
{
  DIR *d = opendir (path);
  struct dirent *e;
  if (d != NULL && depth < 8)
    {
      while ((e = readdir (d)) != NULL)
        {
          char sub[4400];
          struct stat st;
          if (strcmp (e->d_name, ".") == 0 || strcmp (e->d_name, "..") == 0)
            continue;
          snprintf (sub, sizeof sub, "%s/%s", path, e->d_name);
          if (lstat (sub, &st) == 0 && S_ISDIR (st.st_mode))
            rm_tree (sub, depth + 1);
          else
            unlink (sub);
        }
    }
  if (d != NULL)
    closedir (d);
  rmdir (path);
}

void
serve_result_clear (serve_result *res)
{
  free (res->out);
  free (res->err);
  res->out = res->err = NULL;
  if (res->dir[0] != '\0')
    rm_tree (res->dir, 0);
  res->dir[0] = '\0';
}
