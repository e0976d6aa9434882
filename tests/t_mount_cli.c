/* tests/t_mount_cli.c -- "isocont mount" end to end (cli/cmd_mount.c linked
 * in): the fixed JSON keys of each analysis, their values
 * against the library (and Table 2-4), CSV and plot files, and bad input
 * giving a non-zero status. */
#ifdef HAVE_CONFIG_H
#include <config.h>
#endif
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "cli.h"
#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "tap.h"

#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif
#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

#define THESIS MOUNT_EXAMPLES "/thesis_table2.json"
#define IMU MOUNT_EXAMPLES "/imu_4mount.json"

/* Runs cli_mount on a NULL-terminated argument list with stdout and
 * stderr silenced (they would mix with TAP). */
static int
run (const char *first, ...)
{
  char *argv[32];
  int argc = 0, rc, so, se, dn;
  va_list ap;
  const char *a = first;
  va_start (ap, first);
  while (a && argc < 31)
    {
      argv[argc++] = (char *) a;
      a = va_arg (ap, const char *);
    }
  va_end (ap);
  argv[argc] = NULL;
  fflush (stdout);
  fflush (stderr);
  so = dup (1);
  se = dup (2);
  dn = open ("/dev/null", O_WRONLY);
  dup2 (dn, 1);
  dup2 (dn, 2);
  rc = cli_mount (argc, argv);
  fflush (stdout);
  fflush (stderr);
  dup2 (so, 1);
  dup2 (se, 2);
  close (so);
  close (se);
  close (dn);
  return rc;
}

static json_t *
load (const char *path)
{
  json_error_t e;
  return json_load_file (path, 0, &e);
}

static int
exists (const char *path)
{
  return access (path, F_OK) == 0;
}

int
main (void)
{
  static const double t24[6] = { 10.474, 11.401, 13.98252, 24.078, 24.799,
                                 25.080 };
  char err[512];
  iso_mount *m = NULL;
  json_t *j;
  int rc, i;

  if (iso_mount_read_file (THESIS, &m, err, sizeof err) != CONT_OK)
    {
      tap_ok (0, "read %s: %s", THESIS, err);
      return tap_done ();
    }

  /* modal */
  rc = run ("mount", "modal", "--model", THESIS, "--json",
            "t_mount_cli.modal.json", "--csv", "t_mount_cli.modal.csv",
            NULL);
  tap_ok (rc == 0, "modal exits 0");
  j = load ("t_mount_cli.modal.json");
  tap_ok (j && json_array_size (json_object_get (j, "frequencies_hz")) == 6,
          "modal JSON has frequencies_hz[6]");
  for (i = 0; j && i < 6; i++)
    tap_close (json_number_value (
                   json_array_get (json_object_get (j, "frequencies_hz"),
                                   (size_t) i)),
               t24[i], 1e-4 * t24[i], "modal JSON mode %d = Table 2-4",
               i + 1);
  tap_ok (j && json_array_size (json_object_get (j, "modes")) == 6
              && json_array_size (json_array_get (json_object_get (j, "modes"),
                                                  0)) == 6,
          "modal JSON has modes[6][6]");
  json_decref (j);
  tap_ok (exists ("t_mount_cli.modal.csv"), "modal CSV written");

  /* static */
  rc = run ("mount", "static", "--model", THESIS, "--accel", "0.2,0,-1",
            "--json", "t_mount_cli.static.json", NULL);
  tap_ok (rc == 0, "static exits 0");
  j = load ("t_mount_cli.static.json");
  {
    double q[6], g[3] = { 0.2, 0, -1 }, d[3];
    const json_t *P = j ? json_object_get (json_object_get (j, "points"), "P")
                        : NULL;
    iso_mount_static (m, g, q);
    tap_ok (j && json_array_size (json_object_get (j, "cg")) == 6,
            "static JSON has cg[6]");
    tap_close (j ? json_number_value (json_array_get (json_object_get (j, "cg"),
                                                      2))
                 : NAN,
               q[2], 1e-9 * fabs (q[2]), "static cg z = library");
    iso_mount_point_motion (m->pts[0].pos, q, d);
    tap_close (P ? json_number_value (json_array_get (P, 0)) : NAN, d[0],
               1e-9 * fabs (d[0]) + 1e-15, "static points.P[0] = library");
  }
  json_decref (j);

  /* harmonic */
  rc = run ("mount", "harmonic", "--model", THESIS, "--axis", "Y", "--range",
            "2:200", "--json", "t_mount_cli.harm.json", "--csv",
            "t_mount_cli.harm.csv", "--plot", "t_mount_cli.harm.svg", NULL);
  tap_ok (rc == 0, "harmonic exits 0");
  j = load ("t_mount_cli.harm.json");
  {
    const json_t *P = j ? json_object_get (json_object_get (j, "points"), "P")
                        : NULL;
    const json_t *fr = json_object_get (P, "freq_hz");
    const json_t *mag = json_object_get (json_object_get (P, "y"), "mag");
    const json_t *ph = json_object_get (json_object_get (P, "x"), "phase_deg");
    size_t n = json_array_size (fr), k = n / 3;
    double Qr[6], Qi[6], dr[3], di[3], f;
    tap_ok (n > 100 && json_array_size (mag) == n && json_array_size (ph) == n,
            "harmonic JSON points.P.{freq_hz, y.mag, x.phase_deg} (%zu)", n);
    f = json_number_value (json_array_get (fr, k));
    iso_mount_transmissibility (m, ISO_MOUNT_Y, f, ISO_MOUNT_HYSTERETIC, NULL,
                                Qr, Qi);
    iso_mount_point_motion (m->pts[0].pos, Qr, dr);
    iso_mount_point_motion (m->pts[0].pos, Qi, di);
    tap_close (json_number_value (json_array_get (mag, k)),
               hypot (dr[1], di[1]), 1e-8 * hypot (dr[1], di[1]),
               "harmonic P y magnitude at %.4g Hz = library", f);
    tap_ok (json_object_get (json_object_get (j, "points"), "cg") != NULL,
            "harmonic JSON has the C.G.");
  }
  json_decref (j);
  tap_ok (exists ("t_mount_cli.harm.csv") && exists ("t_mount_cli.harm.gp"),
          "harmonic CSV and gnuplot script written");
  if (GNUPLOT_PATH[0])
    tap_ok (exists ("t_mount_cli.harm.svg"), "harmonic plot rendered");
  else
    tap_skip ("harmonic plot rendered", "gnuplot not found by configure");

  /* random */
  rc = run ("mount", "random", "--model", THESIS, "--axis", "Z", "--psd",
            "20:0.01,80:0.04,350:0.04,2000:0.007", "--json",
            "t_mount_cli.rand.json", NULL);
  tap_ok (rc == 0, "random exits 0");
  j = load ("t_mount_cli.rand.json");
  {
    const json_t *g = j ? json_object_get (j, "grms") : NULL;
    iso_mount_psd *p = iso_mount_psd_parse (
        "20:0.01,80:0.04,350:0.04,2000:0.007", err, sizeof err);
    iso_mount_modal r;
    double *f = NULL, grms[9];
    size_t nf;
    iso_mount_modal_solve (m, &r);
    iso_mount_grid (&r, p, 20, 2000, NULL, &f, &nf);
    iso_mount_random (m, ISO_MOUNT_Z, p, f, nf, NULL, grms);
    tap_close (json_number_value (
                   json_object_get (json_object_get (g, "corner"), "z")),
               grms[6 + 2], 1e-9 * grms[8], "random grms.corner.z = library "
                                            "(%.5g g)", grms[8]);
    tap_ok (json_object_get (json_object_get (g, "cg"), "x") != NULL,
            "random JSON has grms.cg.x");
    free (f);
    iso_mount_psd_free (p);
  }
  json_decref (j);

  /* shock */
  rc = run ("mount", "shock", "--model", THESIS, "--axis", "Z",
            "--amplitude", "20", "--duration", "0.011", "--json",
            "t_mount_cli.shock.json", "--csv", "t_mount_cli.shock.csv", NULL);
  tap_ok (rc == 0, "shock exits 0");
  j = load ("t_mount_cli.shock.json");
  {
    const json_t *cg = json_object_get (json_object_get (j, "peak_accel_g"),
                                        "cg");
    double z = json_number_value (json_object_get (cg, "z"));
    /* nearly vertical SDOF (mode 3 carries 99.7 % of z): the peak lies
     * between the undamped-SDOF residual bound and the pulse amplitude */
    tap_ok (cg && z > 5 && z < 20, "shock peak_accel_g.cg.z = %.4g g", z);
    tap_ok (json_object_get (json_object_get (j, "peak_accel_g"), "P")
                != NULL,
            "shock JSON has peak_accel_g.P");
  }
  json_decref (j);
  tap_ok (exists ("t_mount_cli.shock.csv")
              && exists ("t_mount_cli.shock_srs.csv"),
          "shock time history and SRS CSV written");

  /* bad input */
  tap_ok (run ("mount", NULL) == CLI_EUSAGE, "no analysis -> usage error");
  tap_ok (run ("mount", "bogus", "--model", THESIS, NULL) == CLI_EUSAGE,
          "unknown analysis");
  tap_ok (run ("mount", "modal", "--model", "/nonexistent.json", NULL)
              == CLI_EUSAGE,
          "missing model file");
  tap_ok (run ("mount", "harmonic", "--model", THESIS, "--axis", "W", NULL)
              == CLI_EUSAGE,
          "bad --axis");
  tap_ok (run ("mount", "random", "--model", THESIS, NULL) == CLI_EUSAGE,
          "random without --psd");
  tap_ok (run ("mount", "random", "--model", THESIS, "--psd", "20:0.1", NULL)
              == CLI_EUSAGE,
          "PSD with one breakpoint");
  tap_ok (run ("mount", "static", "--model", THESIS, "--accel", "1,2", NULL)
              == CLI_EUSAGE,
          "--accel with two values");
  tap_ok (run ("mount", "harmonic", "--model", THESIS, "--plot", "x.jpg",
               NULL) == CLI_EUSAGE,
          "--plot with an unsupported extension");
  tap_ok (run ("mount", "modal", "--model", THESIS, "--amplitude", "3", NULL)
              == CLI_EUSAGE,
          "an option of another analysis");
  tap_ok (run ("mount", "shock", "--model", THESIS, "--npoints", "1e9", NULL)
              == CLI_EUSAGE
              && run ("mount", "harmonic", "--model", THESIS, "--npoints",
                      "1", NULL) == CLI_EUSAGE,
          "--npoints outside 2..1e7 (the time samples / points per decade "
          "are bounded, no huge allocation)");
  tap_ok (run ("mount", "shock", "--help", NULL) == 0, "--help exits 0");

  iso_mount_free (m);
  {
    static const char *const tmp[] = {
      "t_mount_cli.modal.json", "t_mount_cli.modal.csv",
      "t_mount_cli.static.json", "t_mount_cli.harm.json",
      "t_mount_cli.harm.csv", "t_mount_cli.harm.gp", "t_mount_cli.harm.svg",
      "t_mount_cli.rand.json", "t_mount_cli.shock.json",
      "t_mount_cli.shock.csv", "t_mount_cli.shock_srs.csv"
    };
    size_t k;
    for (k = 0; k < sizeof tmp / sizeof tmp[0]; k++)
      remove (tmp[k]);
  }
  return tap_done ();
}
