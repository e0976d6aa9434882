/* tests/fuzz/fuzz_cli_args.c -- fuzzes the command-line value syntax:
 * the first input byte selects the parser, the rest is the argument.
 *   0: cli_parse_range   "W0:W1"                 (frf, folds, ... --range)
 *   1: cli_parse_size    integers                (--nh, --max-points, ...)
 *   2: cli_parse_double  numbers                 (--ds, --zhat, ...)
 *   3: cmap_parse_list   "A,B,C" or "A:B:N"      (taylor-map, sweep lists)
 *   4: isocont mount static   --accel GX,GY,GZ   (cli_mount in-process)
 *   5: isocont mount harmonic --range F0:F1 --axis A (second line)
 * The mount commands read the committed example model given by
 * FUZZ_MOUNT_MODEL (set by tests/fuzz/run.sh); without it selectors 4, 5
 * are skipped.  No output file options are ever passed.
 *
 * Contract checked: a parser returns 0 with finite, ordered values (as its
 * documentation says) or -1; a CLI call returns a CLI code. */
#include "fuzz_common.h"
#include <math.h>
#include "cli.h"
#include "out.h"
#include "cmd_maps.h"

FUZZ_INIT_GSL ()

static int
is_cli_code (int st)
{
  return st == CLI_OK || st == CLI_EUSAGE || st == CLI_ENUMERIC
         || st == CLI_EIO;
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char *s;
  int sel, st;
  if (size < 1 || size > 1024)
    return 0;
  sel = data[0] % 6;
  if ((s = fuzz_strdup (data + 1, size - 1)) == NULL)
    return 0;
  switch (sel)
    {
    case 0:
      {
        double w0, w1;
        if (cli_parse_range (s, &w0, &w1) == 0
            && !(isfinite (w0) && isfinite (w1) && w0 >= 0 && w0 < w1))
          abort ();
        break;
      }
    case 1:
      {
        size_t v;
        (void) cli_parse_size (s, "--fuzz", &v);
        break;
      }
    case 2:
      {
        double v;
        if (cli_parse_double (s, "--fuzz", &v) == 0 && !isfinite (v))
          abort ();
        break;
      }
    case 3:
      {
        double *v = NULL;
        size_t n = 0, i;
        if (cmap_parse_list (s, "--fuzz", &v, &n) == 0)
          {
            if (n < 1 || v == NULL)
              abort ();
            for (i = 0; i < n; i++)
              if (!isfinite (v[i]))
                abort ();
          }
        free (v);
        break;
      }
    default:
      {
        const char *model = getenv ("FUZZ_MOUNT_MODEL");
        char a0[] = "mount", a1s[] = "static", a1h[] = "harmonic",
             om[] = "--model", oa[] = "--accel", orr[] = "--range",
             ox[] = "--axis";
        char *argv[9], *line[2];
        int argc;
        if (model == NULL)
          break;
        argv[0] = a0;
        argv[2] = om;
        argv[3] = (char *) model;
        if (sel == 4)
          {
            argv[1] = a1s;
            argv[4] = oa;
            argv[5] = s;
            argc = 6;
          }
        else
          {
            size_t nl = fuzz_split_lines (s, line, 2);
            argv[1] = a1h;
            argv[4] = orr;
            argv[5] = line[0];
            argv[6] = ox;
            argv[7] = nl > 1 ? line[1] : line[0];
            argc = 8;
          }
        argv[argc] = NULL;
        st = cli_mount (argc, argv);
        if (!is_cli_code (st))
          abort ();
        break;
      }
    }
  free (s);
  return 0;
}
