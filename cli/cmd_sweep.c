/* cli/cmd_sweep.c -- placeholder (being written). */
#include <stdio.h>
#include "cli.h"
int
cli_sweep (int argc, char **argv)
{
  (void) argc;
  (void) argv;
  fprintf (stderr, "isocont sweep: not yet available\n");
  return CLI_EUSAGE;
}
