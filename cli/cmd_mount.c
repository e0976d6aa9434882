/* cli/cmd_mount.c -- "isocont mount": six-DOF mount analyses (stub). */
#include <stdio.h>
#include <string.h>
#include "cli.h"

int
cli_mount (int argc, char **argv)
{
  (void) argv;
  if (argc < 2)
    {
      fprintf (stderr, "usage: isocont mount modal|static|harmonic|random|shock --model FILE [...]\n");
      return CLI_EUSAGE;
    }
  fprintf (stderr, "isocont mount: not implemented yet\n");
  return CLI_EUSAGE;
}
