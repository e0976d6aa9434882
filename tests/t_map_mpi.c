/* tests/t_map_mpi.c -- the MPI build of the map commands:
 * "mpirun -np 2 isocont taylor-map / sweep" must write the same JSON as the
 * serial run, apart from the run-time lines (time_s, threads, ranks).
 * Skipped (TAP # SKIP) unless configured with --with-mpi.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tap.h"

#ifdef HAVE_MPI
#ifndef MPIRUN_PATH
#define MPIRUN_PATH "mpirun"
#endif

/* Compares two text files line by line, ignoring run-time lines.  Returns
 * the number of compared lines, or -1 if they differ / cannot be read. */
static long
same_json (const char *a, const char *b)
{
  FILE *fa = fopen (a, "r"), *fb = fopen (b, "r");
  char la[4096], lb[4096];
  long n = 0;
  int ok = (fa && fb);
  while (ok)
    {
      char *ra, *rb;
      do
        ra = fgets (la, sizeof la, fa);
      while (ra && (strstr (la, "time_s") || strstr (la, "threads")
                    || strstr (la, "ranks")));
      do
        rb = fgets (lb, sizeof lb, fb);
      while (rb && (strstr (lb, "time_s") || strstr (lb, "threads")
                    || strstr (lb, "ranks")));
      if (!ra || !rb)
        {
          ok = (!ra && !rb);
          break;
        }
      if (strcmp (la, lb) != 0)
        {
          tap_diag ("differ: %s vs %s", la, lb);
          ok = 0;
        }
      n++;
    }
  if (fa)
    fclose (fa);
  if (fb)
    fclose (fb);
  return ok ? n : -1;
}

#define MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " \
                "OMPI_MCA_rmaps_base_oversubscribe=1 "

static void
check (const char *name, const char *args)
{
  char cmd[2048], fs[256], fm[256];
  int s1, s2;
  long n;
  snprintf (fs, sizeof fs, "t_map_mpi_%s_serial.json", name);
  snprintf (fm, sizeof fm, "t_map_mpi_%s_mpi.json", name);
  snprintf (cmd, sizeof cmd, "./cli/isocont %s --quiet --json %s", args, fs);
  s1 = system (cmd);
  snprintf (cmd, sizeof cmd,
            MPI_ENV "%s -np 2 --oversubscribe ./cli/isocont %s --quiet "
            "--json %s", MPIRUN_PATH, args, fm);
  s2 = system (cmd);
  tap_ok (s1 == 0 && s2 == 0, "%s: serial and mpirun -np 2 runs succeed "
          "(%d, %d)", name, s1, s2);
  n = same_json (fs, fm);
  tap_ok (n > 10, "%s: MPI output identical to the serial one (%ld lines)",
          name, n);
  remove (fs);
  remove (fm);
}
#endif

int
main (void)
{
#ifdef HAVE_MPI
  check ("taylor", "taylor-map --orders 3,7 --Zhat 0.030,0.036,0.045 "
         "--xi 0.015,0.017,0.02");
  check ("sweep", "sweep duffing --param zeta=0.01,0.05 --param "
         "F=0.05,0.1,0.15 --harmonics 3");
#else
  tap_skip ("MPI taylor-map and sweep vs serial",
            "MPI not configured (./configure --with-mpi)");
#endif
  return tap_done ();
}
