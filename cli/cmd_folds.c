/* cli/cmd_folds.c -- placeholder (being written). */
#include <stdio.h>
#include "cli.h"
int
cli_folds (int argc, char **argv)
{
  (void) argc;
  (void) argv;
  fprintf (stderr, "isocont folds: not yet available\n");
  return CLI_EUSAGE;
}
