/* cli/serve/serve_stub.c -- "isocont serve" in a build without
 * libmicrohttpd: says why it is missing and how to get it. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include "cli.h"

int
cli_serve (int argc, char **argv)
{
  (void) argc;
  (void) argv;
  fprintf (stderr, "isocont serve: not built: configure did not find "
           "libmicrohttpd (apt-get install libmicrohttpd-dev, then "
           "./configure && make)\n");
  return CLI_EUSAGE;
}
