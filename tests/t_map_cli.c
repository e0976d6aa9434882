/* tests/t_map_cli.c -- the CLI contracts of taylor-map, folds and sweep:
 * one command per thesis table, the thesis layout on stdout, the
 * JSON keys, exit statuses.  Runs ./cli/isocont from the build directory.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <jansson.h>
#include "tap.h"

static int
run (const char *args)
{
  char cmd[1024];
  int st;
  snprintf (cmd, sizeof cmd, "./cli/isocont %s", args);
  st = system (cmd);
  return (st >= 0 && (st & 0x7f) == 0) ? (st >> 8) & 0xff : -1;
}

static int
file_has (const char *path, const char *text)
{
  FILE *fp = fopen (path, "r");
  char line[1024];
  int found = 0;
  if (fp == NULL)
    return 0;
  while (!found && fgets (line, sizeof line, fp))
    if (strstr (line, text))
      found = 1;
  fclose (fp);
  return found;
}

static double
num (json_t *o, const char *key)
{
  json_t *v = json_object_get (o, key);
  return json_is_number (v) ? json_number_value (v) : NAN;
}

static void
test_taylor (void)
{
  json_error_t je;
  json_t *root, *cells;
  size_t i, n = 0;
  int st, keys = 1, found = 0, unb = 0;
  st = run ("taylor-map --orders 3 --Zhat 0.030,0.034,0.036,0.040 "
            "--xi 0.015,0.017,0.02,0.022 --harmonics 1 --json "
            "t_map_cli_t32.json > t_map_cli_t32.txt");
  tap_ok (st == 0, "taylor-map Table 3-2: exit 0 (got %d)", st);
  tap_ok (file_has ("t_map_cli_t32.txt",
                    "Error Values of 3rd Order Taylor Series Expansion")
              && file_has ("t_map_cli_t32.txt", "Zhat = 0.034    5.546"),
          "taylor-map: thesis layout on stdout (rows Zhat, columns xi)");
  tap_ok (file_has ("t_map_cli_t32.txt", "> 100"),
          "taylor-map: unbounded cells printed as '> 100'");
  root = json_load_file ("t_map_cli_t32.json", 0, &je);
  cells = root ? json_object_get (root, "cells") : NULL;
  tap_ok (json_is_array (cells) && json_array_size (cells) == 16,
          "taylor-map JSON: 16 cells");
  for (i = 0; cells && i < json_array_size (cells); i++)
    {
      json_t *c = json_array_get (cells, i);
      json_t *ex = json_object_get (c, "exact");
      json_t *o3 = json_object_get (json_object_get (c, "orders"), "3");
      if (!isfinite (num (c, "delta")) || !isfinite (num (c, "gamma"))
          || !isfinite (num (c, "xi")) || !isfinite (num (c, "Zhat"))
          || !isfinite (num (ex, "Tmax")) || !isfinite (num (ex, "Omega"))
          || o3 == NULL)
        keys = 0;
      if (json_is_true (json_object_get (o3, "unbounded")))
        unb++;
      else if (!isfinite (num (o3, "Tmax")) || !isfinite (num (o3, "Omega"))
               || !isfinite (num (o3, "E")))
        keys = 0;
      if (fabs (num (c, "xi") - 0.015) < 1e-12
          && fabs (num (c, "Zhat") - 0.034) < 1e-12
          && fabs (num (o3, "E") - 5.546) < 1e-3)
        found = 1;
      n++;
    }
  tap_ok (keys && n == 16, "taylor-map JSON: keys delta, gamma, xi, Zhat, "
          "exact{Tmax, Omega}, orders{\"3\": {Tmax, Omega, E} | {unbounded}}");
  tap_ok (unb == 3, "taylor-map JSON: three unbounded cells (got %d)", unb);
  tap_ok (found, "taylor-map JSON: E_3(xi 0.015, Zhat 0.034) = 5.546");
  json_decref (root);
  remove ("t_map_cli_t32.json");
  remove ("t_map_cli_t32.txt");
  st = run ("taylor-map --orders 4 --quiet 2> /dev/null");
  tap_ok (st == 1, "taylor-map --orders 4: usage error (exit %d)", st);
  st = run ("taylor-map --Zhat 1:2 --quiet 2> /dev/null");
  tap_ok (st == 1, "taylor-map --Zhat 1:2 (no N): usage error (exit %d)", st);
}

static void
test_folds (void)
{
  json_error_t je;
  json_t *root, *curves, *cusps, *p0;
  int st = run ("folds duffing --set zeta=0.05 --param F --range 0.001:0.2 "
                "--quiet --json t_map_cli_folds.json");
  double Wc = sqrt (3.0) * 0.05 + sqrt (3.0 * 0.0025 + 1.0);
  tap_ok (st == 0, "folds duffing: exit 0 (got %d)", st);
  root = json_load_file ("t_map_cli_folds.json", 0, &je);
  curves = root ? json_object_get (root, "curves") : NULL;
  cusps = root ? json_object_get (root, "cusps") : NULL;
  p0 = json_array_get (json_object_get (json_array_get (curves, 0), "points"),
                       0);
  tap_ok (json_is_array (curves) && json_array_size (curves) == 1
              && isfinite (num (p0, "param")) && isfinite (num (p0, "Omega"))
              && isfinite (num (p0, "A1")),
          "folds JSON: curves[].points[] with param, Omega, A1");
  tap_ok (json_is_array (cusps) && json_array_size (cusps) == 1
              && fabs (num (json_array_get (cusps, 0), "Omega") - Wc) < 1e-6,
          "folds JSON: one cusp at the closed-form Omega %.8f", Wc);
  json_decref (root);
  remove ("t_map_cli_folds.json");
  st = run ("folds duffing --param nosuch --range 0:1 --quiet 2> /dev/null");
  tap_ok (st == 1, "folds with an unknown parameter: exit 1 (got %d)", st);
}

static void
test_sweep (void)
{
  json_error_t je;
  json_t *root, *cells;
  int st = run ("sweep duffing --param zeta=0.01,0.05 --param F=0.05:0.15:3 "
                "--harmonics 1 --quiet --json t_map_cli_sweep.json");
  tap_ok (st == 0, "sweep duffing: exit 0 (got %d)", st);
  root = json_load_file ("t_map_cli_sweep.json", 0, &je);
  cells = root ? json_object_get (root, "cells") : NULL;
  tap_ok (json_is_array (cells) && json_array_size (cells) == 6
              && fabs (num (json_object_get (json_array_get (cells, 4),
                                             "values"), "F") - 0.1) < 1e-12
              && isfinite (num (json_array_get (cells, 4), "Tmax")),
          "sweep JSON: 2 x 3 cells, values and peaks");
  json_decref (root);
  remove ("t_map_cli_sweep.json");
  st = run ("sweep duffing --quiet 2> /dev/null");
  tap_ok (st == 1, "sweep without --param: exit 1 (got %d)", st);
}

int
main (void)
{
  test_taylor ();
  test_folds ();
  test_sweep ();
  return tap_done ();
}
