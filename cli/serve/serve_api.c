/* cli/serve/serve_api.c -- POST /api/run of isocont serve: a client's
 * command line, checked against the table of the commands and options
 * the server runs (doc/serve.md, "The API"), with the job size bounded,
 * the output options added by the server (files in the job's scratch
 * directory) and the file options confined to the start directory; the
 * command runs as the CLI (serve_job.c) and its outputs come back as
 * JSON.  The CLI itself validates every value with its own messages. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "iso.h"
#include "serve.h"

/* One option a command accepts: name, 1 if it takes a value, the
 * largest integer value accepted (0: no bound of the server), 1 if the
 * value is a file under the start directory ("@text": the request's
 * text, written to the scratch directory). */
typedef struct
{
  const char *name;
  int value;
  long max;
  int file;
} opt_rule;

#define FRF_RULES                                                           \
  { "--set", 1, 0, 0 }, { "--preset", 1, 0, 0 }, { "--harmonics", 1, 25, 0 }, \
  { "--samples", 1, 1024, 0 }, { "--range", 1, 0, 0 },                      \
  { "--stability", 1, 0, 0 }, { "--model", 1, 0, 1 }

static const opt_rule frf_rules[] = {
  FRF_RULES, { "--harmonic-set", 1, 0, 0 }, { "--ds", 1, 0, 0 },
  { "--ds-max", 1, 0, 0 }, { "--max-points", 1, 20000, 0 },
  { "--hz", 0, 0, 0 }, { "--per-dof", 0, 0, 0 }, { "--coeffs", 0, 0, 0 },
  { NULL, 0, 0, 0 }
};
static const opt_rule cont_rules[] = {
  FRF_RULES, { "--param", 1, 0, 0 }, { "--omega", 1, 0, 0 },
  { "--hz", 1, 0, 0 }, { "--harmonic-set", 1, 0, 0 }, { "--ds", 1, 0, 0 },
  { "--ds-max", 1, 0, 0 }, { "--max-points", 1, 20000, 0 },
  { "--multipliers", 0, 0, 0 }, { "--coeffs", 0, 0, 0 }, { NULL, 0, 0, 0 }
};
static const opt_rule backbone_rules[] = {
  FRF_RULES, { "--mode", 1, 0, 0 }, { "--dof", 1, 0, 0 },
  { "--harmonic-set", 1, 0, 0 }, { "--ds", 1, 0, 0 },
  { "--max-points", 1, 20000, 0 }, { NULL, 0, 0, 0 }
};
static const opt_rule opt_rules[] = {
  FRF_RULES, { "--vars", 1, 0, 0 }, { "--objective", 1, 0, 0 },
  { "--constraint", 1, 0, 0 }, { "--algorithm", 1, 0, 0 },
  { "--local-algorithm", 1, 0, 0 }, { "--maxeval", 1, 5000, 0 },
  { "--multistart", 1, 16, 0 }, { "--xtol", 1, 0, 0 }, { "--seed", 1, 0, 0 },
  { "--on-failure", 1, 0, 0 }, { "--eval", 1, 0, 0 }, { "--Zhat", 1, 0, 0 },
  { "--x0", 1, 0, 0 }, { NULL, 0, 0, 0 }
};
static const opt_rule mount_rules[] = {
  { "--model", 1, 0, 1 }, { "--axis", 1, 0, 0 }, { "--range", 1, 0, 0 },
  { "--npoints", 1, 20000, 0 }, { "--psd", 1, 0, 2 }, { "--accel", 1, 0, 0 },
  { "--amplitude", 1, 0, 0 }, { "--duration", 1, 0, 0 },
  { "--time", 1, 0, 0 }, { "--zeta", 1, 0, 0 }, { "--hz", 0, 0, 0 },
  { NULL, 0, 0, 0 }
};
static const opt_rule report_rules[] = {
  FRF_RULES, { "--mount", 1, 0, 1 }, { "--no-frf", 0, 0, 0 },
  { "--title", 1, 0, 0 }, { "--axis", 1, 0, 0 }, { NULL, 0, 0, 0 }
};
static const opt_rule none_rules[] = { { NULL, 0, 0, 0 } };

/* The commands: name, the positional words it takes (0, 1: a model, 2: a
 * mount analysis), its options, the outputs the server adds, 1 for the
 * live history.  cont and backbone take their own options (the frf ones
 * and --param, --omega, --hz; --mode, --dof). */
static const struct
{
  const char *name;
  int positional;
  const opt_rule *rules;
  const char *const outputs[6];
  int live;
} commands[] = {
  { "frf", 1, frf_rules,
    { "--csv", "out.csv", "--json", "out.json", "--quiet", NULL }, 0 },
  { "cont", 1, cont_rules,
    { "--csv", "out.csv", "--json", "out.json", "--quiet", NULL }, 0 },
  { "backbone", 1, backbone_rules,
    { "--csv", "out.csv", "--json", "out.json", "--quiet", NULL }, 0 },
  { "optimise", 1, opt_rules,
    { "--json", "out.json", "--history", "history.csv", "--quiet", NULL }, 1 },
  { "mount", 2, mount_rules,
    { "--csv", "out.csv", "--json", "out.json", NULL, NULL }, 0 },
  { "report", 1, report_rules, { "--out", "report", NULL, NULL, NULL, NULL },
    0 },
  { "models", 1, none_rules, { NULL, NULL, NULL, NULL, NULL, NULL }, 0 },
};

static const char *const analyses[] = { "modal", "static", "harmonic",
                                        "random", "shock", NULL };

/* Appends word to the shell-quoted command line cmd (size len). */
static void
cmd_append (char *cmd, size_t len, const char *w)
{
  size_t n = strlen (cmd);
  const char *p;
  int plain = w[0] != '\0';
  for (p = w; *p != '\0'; p++)
    if (!strchr ("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                 "0123456789._/:=,+-@%", *p))
      plain = 0;
  if (n + 1 >= len)
    return;
  if (plain)
    snprintf (cmd + n, len - n, " %s", w);
  else
    {
      size_t k = n;
      cmd[k++] = ' ';
      cmd[k++] = '\'';
      for (p = w; *p != '\0' && k + 5 < len; p++)
        {
          if (*p == '\'')
            {
              memcpy (cmd + k, "'\\''", 4);
              k += 4;
            }
          else
            cmd[k++] = *p;
        }
      cmd[k++] = '\'';
      cmd[k] = '\0';
    }
}

static json_t *
fail (int *http, int code, const char *msg)
{
  *http = code;
  return json_pack ("{s:b,s:i,s:s,s:s}", "ok", 0, "status", 1, "message", msg,
                    "stderr", msg);
}

/* Checks an integer-valued option against the job-size bound. */
static int
check_bound (const opt_rule *r, const char *v, char *msg, size_t len)
{
  char *end;
  double x;
  if (r->max <= 0)
    return 0;
  x = strtod (v, &end);
  if (end != v && x > (double) r->max)
    {
      snprintf (msg, len, "isocont serve: %s %.40s: the server runs at most "
                "%ld (job size limit; run the CLI for more)", r->name, v,
                r->max);
      return -1;
    }
  return 0;
}

/* Inline base64 of the report's images (so the page opened from the
 * server is one self-contained document). */
static char *
b64 (const unsigned char *d, size_t n)
{
  static const char t[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                          "0123456789+/";
  char *o = malloc (4 * (n / 3 + 1) + 1), *p = o;
  size_t i;
  if (o == NULL)
    return NULL;
  for (i = 0; i + 2 < n; i += 3)
    {
      *p++ = t[d[i] >> 2];
      *p++ = t[((d[i] & 3) << 4) | (d[i + 1] >> 4)];
      *p++ = t[((d[i + 1] & 15) << 2) | (d[i + 2] >> 6)];
      *p++ = t[d[i + 2] & 63];
    }
  if (i < n)
    {
      *p++ = t[d[i] >> 2];
      if (i + 1 < n)
        {
          *p++ = t[((d[i] & 3) << 4) | (d[i + 1] >> 4)];
          *p++ = t[(d[i + 1] & 15) << 2];
        }
      else
        {
          *p++ = t[(d[i] & 3) << 4];
          *p++ = '=';
        }
      *p++ = '=';
    }
  *p = '\0';
  return o;
}

/* The report page with each src="NAME" of a file it wrote inlined as a
 * data: URI (new string). */
static json_t *
report_inline (const serve_result *res, const char *html)
{
  json_t *out;
  size_t cap = strlen (html) + 1, len = 0;
  char *o = malloc (cap), *tmp;
  const char *p = html, *q;
  if (o == NULL)
    return json_null ();
  while ((q = strstr (p, "src=\"")) != NULL)
    {
      const char *e = strchr (q + 5, '"');
      char name[256], rel[300];
      char *img = NULL, *enc = NULL;
      size_t n, ilen = 0, need;
      if (e == NULL)
        break;
      n = (size_t) (e - (q + 5));
      if (n > 0 && n < 200 && memchr (q + 5, '/', n) == NULL)
        {
          memcpy (name, q + 5, n);
          name[n] = '\0';
          snprintf (rel, sizeof rel, "report/%s", name);
          img = serve_result_file (res, rel, &ilen);
          if (img != NULL)
            enc = b64 ((const unsigned char *) img, ilen);
        }
      need = len + (size_t) (q - p) + 5 + (enc ? strlen (enc) + 30 : n) + 1;
      if (need + 1 > cap)
        {
          cap = 2 * need + (strlen (e) + 1);
          tmp = realloc (o, cap);
          if (tmp == NULL)
            break;
          o = tmp;
        }
      memcpy (o + len, p, (size_t) (q - p) + 5);
      len += (size_t) (q - p) + 5;
      if (enc != NULL)
        {
          const char *mime = strstr (name, ".svg") ? "image/svg+xml"
                                                   : "image/png";
          len += (size_t) sprintf (o + len, "data:%s;base64,%s", mime, enc);
        }
      else
        {
          memcpy (o + len, q + 5, n);
          len += n;
        }
      free (img);
      free (enc);
      p = e;
    }
  tmp = realloc (o, len + strlen (p) + 1);
  if (tmp == NULL)
    {
      free (o);
      return json_null ();
    }
  o = tmp;
  strcpy (o + len, p);
  out = json_string (o);
  free (o);
  return out != NULL ? out : json_null ();
}

/* The response for a finished job. */
static json_t *
result_json (const serve_result *res, const char *cmd, int live,
             int is_report)
{
  json_t *o = json_object ();
  char *f;
  const char *m = res->err;
  char first[1024];
  size_t k = 0;
  /* the first line of stderr that says something: the CLI's message */
  while (m != NULL && *m != '\0' && k == 0)
    {
      k = strcspn (m, "\n");
      if (strncmp (m, "  ", 2) == 0 || k == 0)
        {
          m += k + (m[k] == '\n');
          k = 0;
        }
    }
  snprintf (first, sizeof first, "%.*s", (int) (k < 1000 ? k : 1000),
            m != NULL ? m : "");
  if (first[0] == '\0' && res->cancelled)
    snprintf (first, sizeof first, "isocont serve: cancelled (a newer request "
              "of the same slot, or /api/cancel)");
  else if (first[0] == '\0' && res->timed_out)
    snprintf (first, sizeof first, "isocont serve: stopped at the time bound "
              "(--timeout)");
  json_object_set_new (o, "ok", json_boolean (res->status == 0));
  json_object_set_new (o, "status", json_integer (res->status));
  json_object_set_new (o, "message", json_string (first));
  json_object_set_new (o, "stderr", json_string (res->err ? res->err : ""));
  json_object_set_new (o, "stdout", json_string (res->out ? res->out : ""));
  json_object_set_new (o, "command", json_string (cmd));
  json_object_set_new (o, "cancelled", json_boolean (res->cancelled));
  json_object_set_new (o, "timed_out", json_boolean (res->timed_out));
  json_object_set_new (o, "time_s", json_real (res->time_s));
  if ((f = serve_result_file (res, "out.csv", NULL)) != NULL)
    json_object_set_new (o, "csv", json_string (f));
  free (f);
  f = NULL;
  if ((f = serve_result_file (res, "out.json", NULL)) != NULL)
    {
      json_t *j = json_loads (f, 0, NULL);
      json_object_set_new (o, "json", j != NULL ? j : json_null ());
      json_object_set_new (o, "json_text", json_string (f));
    }
  free (f);
  f = NULL;
  if (live && (f = serve_result_file (res, "history.csv", NULL)) != NULL)
    json_object_set_new (o, "history", json_string (f));
  free (f);
  f = NULL;
  if (is_report && (f = serve_result_file (res, "report/index.html", NULL))
                       != NULL)
    json_object_set_new (o, "html", report_inline (res, f));
  free (f);
  f = NULL;
  return o;
}

static const opt_rule *
rule_of (const opt_rule *rules, const char *w)
{
  size_t i;
  for (i = 0; rules[i].name != NULL; i++)
    if (strcmp (rules[i].name, w) == 0)
      return &rules[i];
  return NULL;
}

/* Checks the words of req's "argv" into words[] (static strings of req,
 * or copies kept in keep[] for the rewritten file paths) and the shown
 * command; returns the command's index or -1 with msg. */
static int
parse_argv (const serve_conf *c, json_t *av, const char *text_name,
            const char **words, size_t *nw, char **keep, size_t *nkeep,
            int *uses_text, char *cmd, size_t cmdlen, char *msg, size_t len)
{
  size_t i, n = json_array_size (av), k;
  int ci = -1, npos = 0;
  const char *w0;
  if (!json_is_array (av) || n == 0 || n > SERVE_MAX_ARGS)
    {
      snprintf (msg, len, "isocont serve: \"argv\" must be an array of 1 to "
                "%d strings (the command line after 'isocont')",
                SERVE_MAX_ARGS);
      return -1;
    }
  for (i = 0; i < n; i++)
    if (!json_is_string (json_array_get (av, i))
        || strlen (json_string_value (json_array_get (av, i)))
               > SERVE_MAX_ARGLEN)
      {
        snprintf (msg, len, "isocont serve: argv[%zu] must be a string of at "
                  "most %d characters", i, SERVE_MAX_ARGLEN);
        return -1;
      }
  w0 = json_string_value (json_array_get (av, 0));
  for (k = 0; k < sizeof commands / sizeof commands[0]; k++)
    if (strcmp (commands[k].name, w0) == 0
        || (strcmp (w0, "optimize") == 0 && strcmp (commands[k].name,
                                                    "optimise") == 0))
      ci = (int) k;
  if (ci < 0)
    {
      snprintf (msg, len, "isocont serve: the server does not run '%.60s' "
                "(it runs frf, optimise, mount, report, models)", w0);
      return -1;
    }
  snprintf (cmd, cmdlen, "isocont");
  words[(*nw)++] = commands[ci].name;
  cmd_append (cmd, cmdlen, commands[ci].name);
  for (i = 1; i < n; i++)
    {
      const char *w = json_string_value (json_array_get (av, i));
      const opt_rule *r = rule_of (commands[ci].rules, w);
      if (w[0] != '-' || strcmp (w, "-") == 0)
        {
          if (commands[ci].positional == 2 && npos == 0)
            {
              size_t a;
              for (a = 0; analyses[a] != NULL && strcmp (analyses[a], w); a++)
                ;
              if (analyses[a] == NULL)
                {
                  snprintf (msg, len, "isocont mount: unknown analysis "
                            "'%.60s' (modal, static, harmonic, random, "
                            "shock)", w);
                  return -1;
                }
            }
          else if (npos >= (strcmp (commands[ci].name, "models") == 0 ? 8
                                                                      : 1))
            {
              snprintf (msg, len, "isocont %s: unexpected argument '%.60s'",
                        commands[ci].name, w);
              return -1;
            }
          npos++;
          words[(*nw)++] = w;
          cmd_append (cmd, cmdlen, w);
          continue;
        }
      if (r == NULL)
        {
          snprintf (msg, len, "isocont serve: %s: option '%.60s' is not run "
                    "by the server (outputs are the server's; see "
                    "doc/serve.md)", commands[ci].name, w);
          return -1;
        }
      words[(*nw)++] = w;
      cmd_append (cmd, cmdlen, w);
      if (!r->value)
        continue;
      if (i + 1 >= n)
        {
          snprintf (msg, len, "isocont %s: %s needs a value",
                    commands[ci].name, w);
          return -1;
        }
      w = json_string_value (json_array_get (av, ++i));
      if (check_bound (r, w, msg, len) != 0)
        return -1;
      if (r->file == 1 || (r->file == 2 && strchr (w, ':') == NULL))
        {
          if (strcmp (w, "@text") == 0)
            {
              *uses_text = 1;
              words[(*nw)++] = "input.json";
              cmd_append (cmd, cmdlen, text_name);
              continue;
            }
          keep[*nkeep] = malloc (PATH_MAX);
          if (keep[*nkeep] == NULL
              || serve_path (c, w, 1, keep[*nkeep], PATH_MAX, msg, len) != 0)
            {
              char m2[1200];
              snprintf (m2, sizeof m2, "isocont %s: %s %.1000s",
                        commands[ci].name, r->name, msg);
              snprintf (msg, len, "%.900s", m2);
              free (keep[*nkeep]);
              return -1;
            }
          words[(*nw)++] = keep[(*nkeep)++];
          cmd_append (cmd, cmdlen, w);
          continue;
        }
      words[(*nw)++] = w;
      cmd_append (cmd, cmdlen, w);
    }
  return ci;
}

json_t *
serve_api_run (const serve_conf *c, json_t *req, int *http)
{
  const char *words[2 * SERVE_MAX_ARGS + 8];
  char *keep[SERVE_MAX_ARGS];
  size_t nw = 0, nkeep = 0, i;
  int uses_text = 0, ci;
  char cmd[8192], msg[1024];
  const char *slot = json_string_value (json_object_get (req, "slot"));
  const char *text = json_string_value (json_object_get (req, "text"));
  const char *tname = json_string_value (json_object_get (req, "text_name"));
  const char *files[3] = { NULL, NULL, NULL };
  serve_result res;
  json_t *out;
  if (!json_is_object (req))
    return fail (http, 400, "isocont serve: the request must be a JSON object");
  if (slot == NULL)
    slot = "default";
  if (strlen (slot) > SERVE_SLOTLEN)
    return fail (http, 400, "isocont serve: \"slot\" is at most 48 characters");
  ci = parse_argv (c, json_object_get (req, "argv"),
                   tname != NULL && strlen (tname) < 200 ? tname : "FILE.json",
                   words, &nw, keep, &nkeep, &uses_text, cmd, sizeof cmd, msg,
                   sizeof msg);
  if (ci < 0)
    {
      for (i = 0; i < nkeep; i++)
        free (keep[i]);
      return fail (http, 400, msg);
    }
  if (uses_text && text == NULL)
    {
      for (i = 0; i < nkeep; i++)
        free (keep[i]);
      return fail (http, 400, "isocont serve: \"@text\" given but the "
                   "request has no \"text\"");
    }
  for (i = 0; commands[ci].outputs[i] != NULL; i++)
    words[nw++] = commands[ci].outputs[i];
  words[nw] = NULL;
  if (uses_text)
    {
      files[0] = "input.json";
      files[1] = text;
    }
  if (serve_job_run (slot, json_number_value (json_object_get (req, "seq")),
                     (char *const *) words, uses_text ? files : NULL,
                     commands[ci].live, &res) != 0)
    {
      out = fail (http, 503, res.err != NULL ? res.err : "isocont serve: busy");
      serve_result_clear (&res);
    }
  else
    {
      *http = 200;
      out = result_json (&res, cmd, commands[ci].live,
                         strcmp (commands[ci].name, "report") == 0);
      serve_result_clear (&res);
    }
  for (i = 0; i < nkeep; i++)
    free (keep[i]);
  return out;
}
