/* cli/args.c -- the table-driven argument parser of the isocont
 * subcommands and its shared option handlers (args.h).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include <string.h>
#include "args.h"
#include "cli.h"
#include "hb.h"
#include "iso_frf.h"

const cli_choice cli_choice_hbset[] = {
  { "all", HB_ALL }, { "odd", HB_ODD }, { NULL, 0 }
};
const cli_choice cli_choice_stability[] = {
  { "hill", ISO_FRF_STAB_HILL },
  { "monodromy", ISO_FRF_STAB_MONODROMY },
  { "variational", ISO_FRF_STAB_VARIATIONAL },
  { "none", ISO_FRF_STAB_NONE },
  { "auto", ISO_FRF_STAB_AUTO },
  { NULL, 0 }
};
const cli_choice cli_choice_hill_none[] = {
  { "hill", ISO_FRF_STAB_HILL }, { "none", ISO_FRF_STAB_NONE }, { NULL, 0 }
};

void
cli_args_error (const cli_args *A, const char *msg, const char *val)
{
  fprintf (stderr, "isocont %s: ", A->cmd);
  fprintf (stderr, msg, val);
  fputc ('\n', stderr);
}

/* The entry of arg in the table: a flag spelt exactly, or a value option
 * "--opt VALUE" / "--opt=VALUE" (cli_optval; *a advances past VALUE). */
static const cli_opt *
find_in (const cli_opt *opt, size_t nopt, int argc, char **argv, int *a,
         const char **val, int *missing)
{
  size_t k;
  for (k = 0; k < nopt; k++)
    {
      const cli_opt *o = &opt[k];
      if (o->dst == NULL)
        continue; /* a group member not offered */
      if (o->flag)
        {
          if (strcmp (argv[*a], o->name) == 0
              || (o->alias && strcmp (argv[*a], o->alias) == 0))
            {
              *val = NULL;
              return o;
            }
        }
      else if ((*val = cli_optval (argc, argv, a, o->name, missing)))
        return o;
      else if (*missing)
        return NULL;
    }
  return NULL;
}

/* The entries of the option groups of A: g[0..2] the model group, g[3..6]
 * the outputs (dst NULL where not offered). */
static void
group_opts (const cli_args *A, cli_opt g[7])
{
  const cli_model_opts *m = A->model;
  const cli_out_opts *u = A->out;
  memset (g, 0, 7 * sizeof *g);
  g[0].name = "--model", g[0].fn = cli_opt_str;
  g[1].name = "--set", g[1].fn = cli_opt_set;
  g[2].name = "--preset", g[2].fn = cli_opt_preset;
  if (m)
    {
      g[0].dst = (void *) m->file;
      g[1].dst = g[2].dst = m->set;
      g[1].dst2 = g[2].dst2 = m->nset;
    }
  g[3].name = "--csv", g[3].fn = cli_opt_str;
  g[4].name = "--json", g[4].fn = cli_opt_str;
  g[5].name = "--plot", g[5].fn = cli_opt_str;
  g[6].name = "--quiet", g[6].alias = "-q", g[6].flag = 1;
  g[6].fn = cli_opt_flag;
  if (u)
    {
      g[3].dst = (void *) u->csv;
      g[4].dst = (void *) u->json;
      g[5].dst = (void *) u->plot;
      g[6].dst = u->quiet;
    }
}

/* The entry of arg among the command's options and its groups g. */
static const cli_opt *
find_opt (const cli_args *A, const cli_opt g[7], int argc, char **argv,
          int *a, const char **val, int *missing)
{
  const cli_opt *o = find_in (A->opt, A->nopt, argc, argv, a, val, missing);
  if (o == NULL && !*missing)
    o = find_in (g, 7, argc, argv, a, val, missing);
  return o;
}

/* The option of A (its table and groups) nearest to the misspelt arg
 * ("--opt" or "--opt=VALUE"), NULL if none is near (iso_suggest). */
static const char *
near_option (const cli_args *A, const char *arg)
{
  cli_opt g[7];
  const char *cand[128];
  char word[64];
  size_t n = 0, k, len = strcspn (arg, "=");
  if (len >= sizeof word)
    return NULL;
  memcpy (word, arg, len);
  word[len] = '\0';
  group_opts (A, g);
  for (k = 0; k < A->nopt && n < 120; k++)
    if (A->opt[k].dst != NULL)
      cand[n++] = A->opt[k].name;
  for (k = 0; k < 7; k++)
    if (g[k].dst != NULL)
      cand[n++] = g[k].name;
  cand[n++] = "--help";
  return iso_suggest (word, cand, n);
}

const char *
cli_near_model (const char *name)
{
  const char *cand[64];
  size_t n = 0, i;
  for (i = 0; i < iso_model_count () && n < 63; i++)
    cand[n++] = iso_model_nth (i)->name;
  cand[n++] = "system";
  return iso_suggest (name, cand, n);
}

/* An argument that is no option: a positional while there are slots. */
static int
positional (const cli_args *A, const char *arg, size_t *got)
{
  int optlike;
  const char *near;
  if (A->style & CLI_ARGS_NOPOS)
    {
      fprintf (stderr, "isocont %s: unknown argument '%s' (see isocont %s "
               "--help)\n", A->cmd, arg, A->cmd);
      return CLI_EUSAGE;
    }
  if (A->style & CLI_ARGS_TERSE)
    optlike = strncmp (arg, "--", 2) == 0 || A->npos == 0;
  else
    optlike = arg[0] == '-' && (arg[1] != '\0' || (A->style & CLI_ARGS_DASH));
  if (optlike)
    {
      near = near_option (A, arg);
      fprintf (stderr, "isocont %s: unknown option '%s'", A->cmd, arg);
      if (near != NULL)
        fprintf (stderr, " (did you mean '%s'?)", near);
      if (A->style & (CLI_ARGS_TERSE | CLI_ARGS_HINT))
        fprintf (stderr, " (see isocont %s --help)", A->cmd);
      fputc ('\n', stderr);
      return CLI_EUSAGE;
    }
  if (*got >= A->npos)
    {
      fprintf (stderr, "isocont %s: unexpected argument '%s'\n", A->cmd, arg);
      return CLI_EUSAGE;
    }
  A->pos[(*got)++] = arg;
  return CLI_OK;
}

int
cli_args_parse (const cli_args *A, int argc, char **argv)
{
  size_t got = 0;
  int a;
  cli_opt g[7];
  group_opts (A, g);
  for (a = 1; a < argc; a++)
    {
      const char *val = NULL;
      int missing = 0, st;
      const cli_opt *o;
      if (strcmp (argv[a], "--help") == 0 || strcmp (argv[a], "-h") == 0)
        {
          A->usage (stdout);
          return CLI_ARGS_HELP;
        }
      o = find_opt (A, g, argc, argv, &a, &val, &missing);
      if (missing)
        {
          if (A->style & CLI_ARGS_TERSE)
            fprintf (stderr, "isocont %s: missing value for '%s' (see isocont "
                     "%s --help)\n", A->cmd, argv[a], A->cmd);
          else
            fprintf (stderr, "isocont %s: %s needs a value\n", A->cmd,
                     argv[a]);
          return CLI_EUSAGE;
        }
      if (o == NULL)
        st = positional (A, argv[a], &got);
      else
        {
          if (o->seen)
            *o->seen = 1;
          st = o->fn (A, o, val, argv[a]);
        }
      if (st != CLI_OK)
        return st;
    }
  if (A->npos_got)
    *A->npos_got = got;
  return CLI_OK;
}

/* ---- handlers ----------------------------------------------------------- */

int
cli_opt_flag (const cli_args *A, const cli_opt *o, const char *val,
              const char *word)
{
  (void) A, (void) val, (void) word;
  *(int *) o->dst = 1;
  return CLI_OK;
}

int
cli_opt_str (const cli_args *A, const cli_opt *o, const char *val,
             const char *word)
{
  (void) A, (void) word;
  *(const char **) o->dst = val;
  return CLI_OK;
}

int
cli_opt_size (const cli_args *A, const cli_opt *o, const char *val,
              const char *word)
{
  size_t *v = o->dst;
  (void) word;
  if (cli_parse_size (val, o->name, v) != 0)
    return CLI_EUSAGE;
  if ((double) *v < o->lo || (o->hi > 0 && (double) *v > o->hi))
    {
      if (o->bad)
        cli_args_error (A, o->bad, val);
      else if (o->hi > 0)
        fprintf (stderr, "isocont %s: %s '%s': must be an integer from %.0f "
                 "to %.0f\n", A->cmd, o->name, val, o->lo, o->hi);
      else
        fprintf (stderr, "isocont %s: %s '%s': must be an integer of at "
                 "least %.0f\n", A->cmd, o->name, val, o->lo);
      return CLI_EUSAGE;
    }
  return CLI_OK;
}

int
cli_opt_double (const cli_args *A, const cli_opt *o, const char *val,
                const char *word)
{
  (void) A, (void) word;
  return cli_parse_double (val, o->name, o->dst) == 0 ? CLI_OK : CLI_EUSAGE;
}

int
cli_opt_positive (const cli_args *A, const cli_opt *o, const char *val,
                  const char *word)
{
  double *v = o->dst;
  (void) word;
  if (cli_parse_double (val, o->name, v) != 0)
    return CLI_EUSAGE;
  if (!(*v > o->lo))
    {
      if (o->bad)
        cli_args_error (A, o->bad, val);
      else
        fprintf (stderr, "isocont %s: %s '%s': must be greater than %g\n",
                 A->cmd, o->name, val, o->lo);
      return CLI_EUSAGE;
    }
  return CLI_OK;
}

int
cli_opt_range (const cli_args *A, const cli_opt *o, const char *val,
               const char *word)
{
  (void) A, (void) word;
  return cli_parse_range (val, o->dst, o->dst2) == 0 ? CLI_OK : CLI_EUSAGE;
}

static int
add_setting (const cli_opt *o, const char *val, int is_preset)
{
  cli_setting *set = o->dst;
  size_t *n = o->dst2;
  set[*n].is_preset = is_preset;
  set[(*n)++].arg = val;
  return CLI_OK;
}

int
cli_opt_set (const cli_args *A, const cli_opt *o, const char *val,
             const char *word)
{
  (void) A, (void) word;
  return add_setting (o, val, 0);
}

int
cli_opt_preset (const cli_args *A, const cli_opt *o, const char *val,
                const char *word)
{
  (void) A, (void) word;
  return add_setting (o, val, 1);
}

int
cli_opt_append (const cli_args *A, const cli_opt *o, const char *val,
                const char *word)
{
  const char **list = o->dst;
  size_t *n = o->dst2;
  (void) A, (void) word;
  list[(*n)++] = val;
  return CLI_OK;
}

int
cli_opt_image (const cli_args *A, const cli_opt *o, const char *val,
               const char *word)
{
  const char *dot = strrchr (val, '.');
  (void) word;
  if (dot == NULL || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0))
    {
      cli_args_error (A, o->bad, val);
      return CLI_EUSAGE;
    }
  *(const char **) o->dst = val;
  return CLI_OK;
}

int
cli_opt_choice (const cli_args *A, const cli_opt *o, const char *val,
                const char *word)
{
  const cli_choice *c;
  (void) word;
  for (c = o->dst2; c->name != NULL; c++)
    if (strcmp (val, c->name) == 0)
      {
        *(int *) o->dst = c->value;
        return CLI_OK;
      }
  cli_args_error (A, o->bad, val);
  return CLI_EUSAGE;
}
