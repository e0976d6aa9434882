/* cli/serve/serve.h -- "isocont serve": the local design server
 * (doc/serve.md).  Internal to the tool: the HTTP layer (serve_http.c)
 * validates each request (serve_api.c, serve_files.c), then runs the very
 * command line the CLI would run as a child process of this binary
 * (serve_job.c), bounded in time and memory and cancellable, so every
 * result and every error message is the CLI's own and a job that fails
 * in any way never stops the server. */
#ifndef ISOCONT_SERVE_H
#define ISOCONT_SERVE_H

#include <stddef.h>
#include <jansson.h>

/* Limits of one request and one job (doc/serve.md, "Limits"). */
#define SERVE_MAX_BODY (1u << 20)     /* request body, bytes              */
#define SERVE_MAX_ARGS 64             /* words of one command line        */
#define SERVE_MAX_ARGLEN 512          /* characters of one word           */
#define SERVE_MAX_OUT (16u << 20)     /* stdout + files read back, bytes  */
#define SERVE_MAX_ERR (64u << 10)     /* stderr kept, bytes               */
#define SERVE_MAX_SLOTS 64            /* jobs known at once               */
#define SERVE_SLOTLEN 48              /* characters of a slot name        */

/* Server-wide settings, fixed after start (read by every thread). */
typedef struct
{
  char root[4096];   /* the start directory (realpath): no file outside  */
  char exe[4096];    /* this binary (/proc/self/exe), run for each job   */
  char tmp[4096];    /* private scratch directory of the jobs            */
  int max_jobs;      /* jobs running at once (the others wait)           */
  double timeout;    /* seconds a job may run                            */
  double queue_wait; /* seconds a request waits for a free job           */
  int quiet;         /* no request log on stderr                         */
} serve_conf;

/* ---- jobs (serve_job.c) ----------------------------------------------- */

/* What a finished job left. */
typedef struct
{
  int status;        /* exit status of the command (0 ok, 1 input error,
                        2 numerical, 3 I/O, 130/143 stopped), or -1: the
                        server could not run it (message in err)        */
  int cancelled;     /* 1: superseded or stopped by a client            */
  int timed_out;     /* 1: killed at the time bound                     */
  char *out;         /* stdout (NUL-terminated, malloc'd)               */
  char *err;         /* stderr (NUL-terminated, malloc'd)               */
  double time_s;     /* wall time                                       */
  char dir[4200];    /* the job's scratch directory (removed by
                        serve_result_clear)                             */
} serve_result;

int serve_jobs_init (const serve_conf *conf);
void serve_jobs_shutdown (void);

/* Runs argv (argv[0] = the subcommand, NULL-terminated) as a child of
 * this binary in a new scratch directory, under slot (a client's name for
 * its job; a new job in a busy slot cancels the running one; seq > 0 is
 * the client's sequence number of the request in the slot: a request
 * with a lower number than one already seen is superseded at once).  When live
 * is set the child's live history (ISOCONT_LIVE_HISTORY) is collected for
 * serve_job_poll.  files: name/content pairs written into the scratch
 * directory before the start (NULL-terminated; may be NULL).  Blocks
 * until the child ends; fills res.  Returns 0, or -1 when the job could
 * not start (busy, no memory; message in res->err). */
int serve_job_run (const char *slot, double seq, char *const argv[],
                   const char *const files[], int live, serve_result *res);

/* Cancels the job of slot: stop = 1 sends SIGTERM (the CLI writes what
 * it finished), 0 SIGKILL.  Returns 1 if a job was running, else 0. */
int serve_job_cancel (const char *slot, int stop);

/* The state of slot's job as JSON {running, history: [[i, f], ...]}
 * (new reference). */
json_t *serve_job_poll (const char *slot);

/* Reads file name of the result's scratch directory (at most
 * SERVE_MAX_OUT bytes; malloc'd, NUL-terminated) or NULL. */
char *serve_result_file (const serve_result *res, const char *name,
                         size_t *len);
/* Frees res's buffers and removes its scratch directory. */
void serve_result_clear (serve_result *res);

/* ---- files (serve_files.c) -------------------------------------------- */

/* Checks a client's path relative to the start directory: no absolute
 * path, no "..", no hidden or option-like component, plain characters.
 * For reading (must_exist) the resolved path must be a regular file
 * inside the root.  Writes the absolute path to abs (size len).  Returns
 * 0 or -1 with the reason in err (size errlen). */
int serve_path (const serve_conf *c, const char *rel, int must_exist,
                char *abs, size_t len, char *err, size_t errlen);
/* The JSON and text files under the root (depth 4, at most 500), as a
 * JSON array of relative paths (new reference). */
json_t *serve_files_list (const serve_conf *c);
/* Reads a file (at most SERVE_MAX_BODY bytes) or NULL with err. */
char *serve_file_read (const serve_conf *c, const char *rel, size_t *len,
                       char *err, size_t errlen);
/* Writes text to rel (a .json file in an existing folder under the root)
 * atomically.  Returns 0 or -1 with err. */
int serve_file_save (const serve_conf *c, const char *rel, const char *text,
                     size_t len, char *err, size_t errlen);

/* ---- the API (serve_api.c, serve_models.c) ---------------------------- */

/* Handles POST /api/run {"argv": [...], "slot": S, "text": T}: validates
 * the command line, runs it, returns the response object (new reference)
 * and sets *http to the HTTP status. */
json_t *serve_api_run (const serve_conf *c, json_t *req, int *http);
/* The model table: every model's groups, SI parameters and options with
 * units, defaults and slider ranges, presets (new reference). */
json_t *serve_models_json (void);

/* ---- the page (serve_assets.c, generated from page.html/css/js) ------- */
extern const unsigned char serve_page_html[];
extern const size_t serve_page_html_len;

int serve_http_start (const serve_conf *c, const char *bind, int port,
                      int *bound_port, char *err, size_t errlen);
void serve_http_stop (void);

#endif /* ISOCONT_SERVE_H */
