/* cli/cmd_models.c -- "isocont models": every model with its dimensionless
 * groups, physical parameters, options (units, defaults) and presets. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "args.h"
#include "cli.h"
#include "iso.h"

static void
models_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont models [MODEL...]\n"
"\n"
"Lists every model (or the named ones) with its dimensionless groups, its\n"
"physical (SI) parameters and options, with units, defaults and presets.\n"
"Any of them can be given to 'isocont frf MODEL --set NAME=VALUE'; a later\n"
"setting overrides an earlier one that fixes the same quantity.\n");
}

/* Line width the listing wraps at (whole words; a word longer than a
 * line stays whole), so no description runs off an 80-column terminal. */
#define MODELS_WIDTH 79

/* Prints text from column col (the cursor is there), wrapped at
 * MODELS_WIDTH with the continuation lines indented by indent columns,
 * then a newline. */
static void
put_wrapped (const char *text, size_t col, size_t indent)
{
  const char *s = text;
  size_t c = col, start = col;
  while (*s != '\0')
    {
      size_t n;
      while (*s == ' ')
        s++;
      n = strcspn (s, " ");
      if (n == 0)
        break;
      if (c > start && c + 1 + n > MODELS_WIDTH)
        {
          printf ("\n%*s", (int) indent, "");
          c = start = indent;
        }
      else if (c > start)
        {
          putchar (' ');
          c++;
        }
      printf ("%.*s", (int) n, s);
      c += n;
      s += n;
    }
  putchar ('\n');
}

/* Prints a preset's settings "(a=1,b=2,...)" from column indent, broken
 * after a comma where a line would pass MODELS_WIDTH (no spaces added, so
 * each line can be copied into --set). */
static void
put_settings (const char *set, size_t indent)
{
  const char *s = set;
  size_t c = indent + 1;
  printf ("%*s(", (int) indent, "");
  while (*s != '\0')
    {
      size_t n = strcspn (s, ",");
      int comma = s[n] == ',';
      if (c > indent + 1 && c + n + 2 > MODELS_WIDTH)
        {
          printf ("\n%*s", (int) indent + 1, "");
          c = indent + 1;
        }
      printf ("%.*s%s", (int) n, s, comma ? "," : "");
      c += n + (size_t) comma;
      s += n + (size_t) comma;
    }
  printf (")\n");
}

static void
print_kind (const iso_model_type *T, int kind, const char *title)
{
  size_t i;
  int any = 0;
  for (i = 0; i < T->nparams; i++)
    if (T->params[i].kind == kind)
      {
        const iso_param_info *p = &T->params[i];
        char def[32];
        if (!any)
          printf ("  %s:\n", title);
        any = 1;
        if (isnan (p->def))
          snprintf (def, sizeof def, "(derived)");
        else
          snprintf (def, sizeof def, "%g", p->def);
        printf ("    %-10s %-9s default %-10s ", p->name, p->unit, def);
        put_wrapped (p->doc, 44, 44);
      }
}

static void
print_model (const iso_model_type *T)
{
  size_t i;
  const char *alias, *param;
  printf ("%s\n  ", T->name);
  put_wrapped (T->doc, 2, 2);
  printf ("  A1 = %s; harmonic set %s by default\n",
          T->base_excited ? "absolute transmissibility T_a"
                          : "first-harmonic amplitude |x1|",
          T->default_flags == HB_ODD ? "odd" : "all");
  if (T->default_range[1] > T->default_range[0])
    printf ("  default Omega range of isocont frf: %g:%g\n",
            T->default_range[0], T->default_range[1]);
  print_kind (T, ISO_GROUP, "dimensionless groups (p[1..])");
  print_kind (T, ISO_PHYSICAL, "physical parameters (SI)");
  print_kind (T, ISO_OPTION, "options");
  for (i = 0; (alias = iso_model_type_alias (T, i, &param)) != NULL; i++)
    printf ("%s %s = %s", i == 0 ? "  aliases (other names accepted):\n   "
                                 : ",", alias, param);
  if (i > 0)
    printf ("\n");
  if (T->npresets > 0)
    {
      printf ("  presets:\n");
      for (i = 0; i < T->npresets; i++)
        {
          printf ("    %-12s ", T->presets[i].name);
          put_wrapped (T->presets[i].doc, 17, 17);
          put_settings (T->presets[i].settings, 17);
        }
    }
  printf ("\n");
}

int
cli_models (int argc, char **argv)
{
  int a, nnamed = 0;
  size_t i;
  for (a = 1; a < argc; a++)
    {
      if (strcmp (argv[a], "--help") == 0 || strcmp (argv[a], "-h") == 0)
        {
          models_usage (stdout);
          return CLI_OK;
        }
      if (argv[a][0] == '-')
        {
          fprintf (stderr, "isocont models: unknown option '%s'\n", argv[a]);
          return CLI_EUSAGE;
        }
      if (iso_model_lookup (argv[a]) == NULL)
        {
          const char *near = cli_near_model (argv[a]);
          fprintf (stderr, "isocont models: unknown model '%s'%s%s%s\n",
                   argv[a], near ? " (did you mean '" : "", near ? near : "",
                   near ? "'?)" : "");
          return CLI_EUSAGE;
        }
      nnamed++;
    }
  if (nnamed > 0)
    {
      for (a = 1; a < argc; a++)
        print_model (iso_model_lookup (argv[a]));
      return CLI_OK;
    }
  printf ("%zu models (isocont frf MODEL --set NAME=VALUE ...):\n\n",
          iso_model_count ());
  for (i = 0; i < iso_model_count (); i++)
    print_model (iso_model_nth (i));
  return CLI_OK;
}
