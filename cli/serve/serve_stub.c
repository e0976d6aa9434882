/* cli/serve/serve_stub.c -- "isocont serve" in a build without
 * libmicrohttpd: says why it is missing and how to get it. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include <string.h>
#include "cli.h"

int
cli_serve (int argc, char **argv)
{
  if (argc > 1 && strcmp (argv[1], "--help") == 0)
    {
      printf ("usage: isocont serve [--port N] [--bind ADDRESS]\n\n"
              "The interactive designer in the browser (doc/serve.md).\n"
              "Not built in this binary: configure did not find "
              "libmicrohttpd\n(apt-get install libmicrohttpd-dev, then "
              "./configure && make).\n");
      return CLI_OK;
    }
  fprintf (stderr, "isocont serve: not built: configure did not find "
           "libmicrohttpd (apt-get install libmicrohttpd-dev, then "
           "./configure && make)\n");
  return CLI_EUSAGE;
}
