/* cli/cmd_models.c -- "isocont models": every model with its dimensionless
 * groups, physical parameters, options (units, defaults) and presets. */
#include <math.h>
#include <stdio.h>
#include <string.h>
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
        printf ("    %-10s %-9s default %-10s %s\n", p->name, p->unit, def,
                p->doc);
      }
}

static void
print_model (const iso_model_type *T)
{
  size_t i;
  printf ("%s\n  %s\n", T->name, T->doc);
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
  if (T->npresets > 0)
    {
      printf ("  presets:\n");
      for (i = 0; i < T->npresets; i++)
        printf ("    %-12s %s\n    %-12s (%s)\n", T->presets[i].name,
                T->presets[i].doc, "", T->presets[i].settings);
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
          fprintf (stderr, "isocont models: unknown model '%s'\n", argv[a]);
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
