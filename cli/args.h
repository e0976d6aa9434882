/* cli/args.h -- the table-driven argument parser of the isocont
 * subcommands (private to cli/; defined in args.c).
 *
 * A subcommand describes its options in a table of cli_opt (name, handler,
 * destination, bounds, message) and its positional arguments as slots;
 * cli_args_parse walks argv once, in order, and gives the messages every
 * subcommand shares ("isocont CMD: --opt needs a value", "unknown option",
 * "unexpected argument").  Values are "--opt VALUE" or "--opt=VALUE".
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISOCONT_CLI_ARGS_H
#define ISOCONT_CLI_ARGS_H

#include <stddef.h>
#include <stdio.h>
#include "out.h"

typedef struct cli_opt cli_opt;
typedef struct cli_args cli_args;

/* Handler of one option: val is its value (NULL for a flag), word the
 * argv word it came from (val itself, or "--opt=VALUE").  Returns 0, or
 * the exit status (CLI_EUSAGE, ...) after a message on stderr: the parse
 * stops there. */
typedef int (*cli_opt_fn) (const cli_args *A, const cli_opt *o,
                           const char *val, const char *word);

struct cli_opt
{
  const char *name;  /* "--csv" */
  const char *alias; /* a second spelling ("-q"), or NULL */
  int flag;          /* 1: takes no value */
  cli_opt_fn fn;     /* the handler (cli_opt_str, ... or the command's) */
  void *dst;         /* where the handler stores the value */
  void *dst2;        /* second destination (cli_opt_range: W1) */
  double lo, hi;     /* bounds of the number handlers (see each) */
  const char *bad;   /* message (after "isocont CMD: ") when the value is
                        out of bounds or not a choice; NULL: none printed */
  int *seen;         /* set to 1 when the option is given, or NULL */
};

/* Style of the shared messages. */
enum
{
  CLI_ARGS_HINT = 1,  /* "unknown option '%s' (see isocont CMD --help)" */
  CLI_ARGS_DASH = 2,  /* a lone "-" is an (unknown) option, not a positional */
  CLI_ARGS_TERSE = 4, /* "CMD: missing value for|unknown option '%s' (see
                         isocont CMD --help)"; options are the "--" words */
  CLI_ARGS_NOPOS = 8  /* no positionals: "unknown argument '%s' (see ...)" */
};

/* Option groups several subcommands share; a NULL member is not offered.
 * Model: --model FILE, --set NAME=VALUE, --preset NAME (the settings in
 * command-line order into set, room for argc).  Outputs: --csv FILE,
 * --json FILE|-, --plot FILE, --quiet / -q. */
typedef struct
{
  const char **file;
  cli_setting *set;
  size_t *nset;
} cli_model_opts;

typedef struct
{
  const char **csv, **json, **plot;
  int *quiet;
} cli_out_opts;

struct cli_args
{
  const char *cmd;          /* "frf": the messages say "isocont frf: " */
  void (*usage) (FILE *fp); /* printed on stdout for --help, -h */
  const cli_opt *opt;
  size_t nopt;
  const char **pos; /* slots of the positional arguments, in order */
  size_t npos;      /* how many there may be */
  size_t *npos_got; /* how many were given, or NULL */
  int style;        /* CLI_ARGS_* */
  const cli_model_opts *model; /* the model group, or NULL */
  const cli_out_opts *out;     /* the output group, or NULL */
};

#define CLI_ARGS_HELP (-1)

/* Parses argv[1..argc-1] by A.  Returns 0, CLI_ARGS_HELP when --help was
 * asked (the usage is printed on stdout), or the exit status after a
 * message on stderr (CLI_EUSAGE, or what a handler returned). */
int cli_args_parse (const cli_args *A, int argc, char **argv);

/* Prints "isocont CMD: MSG\n" (MSG a format with at most one %s, val). */
void cli_args_error (const cli_args *A, const char *msg, const char *val);

/* ---- handlers ----------------------------------------------------------- */

#define CLI_OPT_ARGS const cli_args *, const cli_opt *, const char *, \
  const char *
int cli_opt_flag (CLI_OPT_ARGS); /* int 1 */
int cli_opt_str (CLI_OPT_ARGS); /* const char * */
/* size_t (cli_parse_size); below lo, or above hi when hi > 0: o->bad */
int cli_opt_size (CLI_OPT_ARGS);
/* double (cli_parse_double), any finite value */
int cli_opt_double (CLI_OPT_ARGS);
/* double (cli_parse_double) > lo (o->bad otherwise) */
int cli_opt_positive (CLI_OPT_ARGS);
/* "W0:W1" (cli_parse_range) into dst, dst2 (double) */
int cli_opt_range (CLI_OPT_ARGS);
/* --set NAME=VALUE, --preset NAME appended to the cli_setting array dst
 * (room for argc of them) whose count is the size_t dst2 */
int cli_opt_set (CLI_OPT_ARGS);
int cli_opt_preset (CLI_OPT_ARGS);
/* appended to the const char * array dst (room for argc of them) whose
 * count is the size_t dst2 */
int cli_opt_append (CLI_OPT_ARGS);
/* a const char * (dst) that must end in .png or .svg (o->bad, %s = val) */
int cli_opt_image (CLI_OPT_ARGS);
/* one of the names of the cli_choice list dst2 (ended by a NULL name):
 * its value into int (dst); another word: o->bad (%s = val) */
int cli_opt_choice (CLI_OPT_ARGS);

/* The model name (built-in or "system") nearest to a misspelt one, for
 * "did you mean" (iso_suggest); NULL if none is near. */
const char *cli_near_model (const char *name);

typedef struct
{
  const char *name;
  int value;
} cli_choice;

/* --harmonic-set all|odd, --stability hill|monodromy|none, hill|none */
extern const cli_choice cli_choice_hbset[];
extern const cli_choice cli_choice_stability[];
extern const cli_choice cli_choice_hill_none[];

#endif /* ISOCONT_CLI_ARGS_H */
