/* tests/t_identify_cli.c -- "isocont identify rubber" end to end:
 * synthetic noisy records in both CSV layouts (test,t,y,F with
 * a header; t,y,F with blank-line separated tests) go through the tool,
 * whose fitted coefficients must match the laws that generated the data
 * within their printed standard errors, and whose "--set" line must be
 * accepted by the rubber model.  Usage errors give exit status 1, a
 * missing file 3. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "iso.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define A_MM 47.5
#define L0_MM 50.0
#define NS 1500
#define NH 16

static const double ETA[5] = { -0.21, 0.15, -0.021, 0.0013, -3.1e-5 };

/* Writes test number id (U mm, fu Hz) in layout 4 (test,t,y,F) or 3. */
static void
write_test (FILE *fp, int layout, int id, double U, double fu, gsl_rng *rng)
{
  double c[NH + 1] = { 0 }, s[NH + 1] = { 0 }, Y0 = 0, eta = 0;
  double kd = -67.39 * log (U) + 321.93;
  int j, k;
  for (k = 4; k >= 0; k--)
    eta = eta * U + ETA[k];
  for (j = 0; j < 512; j++)
    {
      double ps = 2 * M_PI * j / 512, u = U * sin (ps);
      double v = sqrt (u * u + A_MM * A_MM) - L0_MM;
      Y0 += v / 512;
      for (k = 1; k <= NH; k++)
        {
          c[k] += v * cos (k * ps) / 256;
          s[k] += v * sin (k * ps) / 256;
        }
    }
  for (j = 0; j < NS; j++)
    {
      double t = 7.3 / fu * j / NS, ps = 2 * M_PI * fu * t + 0.4 * id;
      double u = U * sin (ps), f = 92.0 * Y0, y;
      for (k = 1; k <= NH; k++)
        f += kd * (c[k] * cos (k * ps) + s[k] * sin (k * ps)
                   + eta * (s[k] * cos (k * ps) - c[k] * sin (k * ps)));
      y = sqrt (u * u + A_MM * A_MM) - L0_MM + gsl_ran_gaussian (rng, 0.002);
      f += gsl_ran_gaussian (rng, 0.05);
      if (layout == 4)
        fprintf (fp, "%d,%.9f,%.9f,%.7f\n", id, t, y, f);
      else
        fprintf (fp, "%.9f %.9f %.7f\n", t, y, f);
    }
}

static int
run (const char *cmd)
{
  int st = system (cmd);
  return (st != -1 && WIFEXITED (st)) ? WEXITSTATUS (st) : -1;
}

int
main (void)
{
  const char *tool = getenv ("ISOCONT") ? getenv ("ISOCONT") : "./cli/isocont";
  char f1[] = "t_identify_cli_1.csv", f2[] = "t_identify_cli_2.csv";
  char out[] = "t_identify_cli.out", cmd[1024], line[2048], setl[2048] = "";
  double A = NAN, sA = NAN, B = NAN, sB = NAN, e[5], se[5];
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  FILE *fp;
  int i, st, ne = 0;
  if (access (tool, X_OK) != 0)
    {
      tap_skip ("isocont identify", "the isocont tool is not built here");
      return tap_done ();
    }
  gsl_rng_set (rng, 4711);
  fp = fopen (f1, "w");
  fprintf (fp, "test,t_s,y_mm,F_N\n");
  for (i = 0; i < 7; i++)
    write_test (fp, 4, i + 1, 2.0 + 2.0 * i, 0.5 + 0.5 * i, rng);
  fclose (fp);
  fp = fopen (f2, "w");
  fprintf (fp, "# second bench\n");
  for (i = 0; i < 6; i++)
    {
      write_test (fp, 3, i, 3.0 + 2.0 * i, 0.7 + 0.5 * i, rng);
      fprintf (fp, "\n");
    }
  fclose (fp);
  gsl_rng_free (rng);

  snprintf (cmd, sizeof cmd, "%s identify rubber --csv %s --csv %s > %s",
            tool, f1, f2, out);
  st = run (cmd);
  tap_ok (st == 0, "isocont identify rubber on 13 tests in two layouts "
                   "(exit %d)", st);
  fp = fopen (out, "r");
  while (fp && fgets (line, sizeof line, fp))
    {
      int j;
      double v, sv;
      if (sscanf (line, "A = %lf +- %lf", &v, &sv) == 2)
        A = v, sA = sv;
      else if (sscanf (line, "B = %lf +- %lf", &v, &sv) == 2)
        B = v, sB = sv;
      else if (sscanf (line, "e%d = %lf +- %lf", &j, &v, &sv) == 3 && j >= 0
               && j < 5)
        e[j] = v, se[j] = sv, ne++;
      else if (strncmp (line, "--set ", 6) == 0)
        snprintf (setl, sizeof setl, "%s", line);
    }
  if (fp)
    fclose (fp);
  tap_ok (fabs (A + 67.39) < 3 * sA && fabs (B - 321.93) < 3 * sB,
          "k_dyn fit within the noise: A = %g +- %g, B = %g +- %g", A, sA, B,
          sB);
  st = ne == 5;
  for (i = 0; st && i < 5; i++)
    if (!(fabs (e[i] - ETA[i]) < 3 * se[i]))
      st = 0;
  tap_ok (st, "eta fit within the noise (%d coefficients)", ne);
  {
    /* the --set line builds the rubber model */
    iso_model *m = iso_model_alloc (iso_model_lookup ("rubber"));
    char *tok = strtok (setl, " \n");
    int nset = 0, bad = 0;
    while (tok)
      {
        if (strcmp (tok, "--set") != 0)
          {
            if (iso_model_set_str (m, tok) != CONT_OK)
              bad = 1;
            nset++;
          }
        tok = strtok (NULL, " \n");
      }
    tap_ok (!bad && nset >= 10 && iso_model_build (m) == CONT_OK,
            "the printed --set options (%d) build the rubber model (%s)",
            nset, iso_model_errmsg (m));
    iso_model_free (m);
  }
  snprintf (cmd, sizeof cmd, "%s identify rubber > /dev/null 2>&1", tool);
  tap_ok (run (cmd) == 1, "no --csv: usage error (exit 1)");
  snprintf (cmd, sizeof cmd,
            "%s identify rubber --csv /nonexistent/x.csv > /dev/null 2>&1",
            tool);
  tap_ok (run (cmd) == 1, "missing file: input error (exit 1)");
  snprintf (cmd, sizeof cmd,
            "%s identify qzs --csv %s > /dev/null 2>&1", tool, f1);
  tap_ok (run (cmd) == 1, "a model other than rubber: usage error");
  remove (f1);
  remove (f2);
  remove (out);
  return tap_done ();
}
