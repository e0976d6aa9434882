/* tests/fuzz/fuzz_identify_csv.c -- fuzzes the CSV measurement reader and
 * the identification of "isocont identify rubber" in-process: the input
 * is written to a temporary file and passed as --csv to cli_identify
 * (the reader is private to cli/cmd_identify.c).
 *
 * Contract checked: the exit status is one of the CLI codes (cli.h);
 * never a crash, leak, UB or hang.  Run with -close_fd_mask=3 (the
 * command prints its tables). */
#include "fuzz_common.h"
#include "cli.h"

FUZZ_INIT_GSL ()

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char a0[] = "identify", a1[] = "rubber", a2[] = "--csv", a4[] = "--csv";
  char *argv[7];
  const char *path;
  int argc = 4, st;
  if (size > FUZZ_MAX_INPUT || (path = fuzz_tmpfile (data, size)) == NULL)
    return 0;
  argv[0] = a0;
  argv[1] = a1;
  argv[2] = a2;
  argv[3] = (char *) path;
  if (size > 0 && (data[0] & 1))
    {
      argv[4] = a4; /* the same file twice: tests from two files */
      argv[5] = (char *) path;
      argc = 6;
    }
  argv[argc] = NULL;
  st = cli_identify (argc, argv);
  if (st != CLI_OK && st != CLI_EUSAGE && st != CLI_ENUMERIC && st != CLI_EIO)
    abort ();
  return 0;
}
