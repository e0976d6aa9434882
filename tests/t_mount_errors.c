/* tests/t_mount_errors.c -- six-DOF mount: bad mount
 * files give clear errors naming the problem, the key and its line and
 * column (missing keys, negative mass, non-positive-definite inertia,
 * singular K with a free direction, syntax errors, wrong types), and bad
 * PSD specifications are rejected. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "tap.h"

#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A valid file; each case replaces one marked line. */
static const char *const base[] = {
  "{\"body\": {\"mass\": 12.5,",                                   /* 1 */
  "          \"inertia\": {\"Ixx\": 0.21, \"Iyy\": 0.25, \"Izz\": 0.3,", /* 2 */
  "                      \"Ixy\": 0.01, \"Iyz\": 0, \"Ixz\": 0}},",   /* 3 */
  " \"isolators\": [",                                             /* 4 */
  "  {\"name\": \"a\", \"position\": [0.1, 0.1, 0], \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1},", /* 5 */
  "  {\"name\": \"b\", \"position\": [-0.1, 0.1, 0], \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1},", /* 6 */
  "  {\"name\": \"c\", \"position\": [0.1, -0.1, 0], \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1},", /* 7 */
  "  {\"name\": \"d\", \"position\": [-0.1, -0.1, 0], \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1,", /* 8 */
  "   \"orientation\": {\"zyx_deg\": [10, 20, 30]}}],",               /* 9 */
  " \"points\": [{\"name\": \"P\", \"position\": [0.15, -0.05, 0.08]}]}" /* 10 */
};
#define NLINES (sizeof base / sizeof base[0])

/* Builds the file with line 'lineno' (1-based) replaced by 'repl'. */
static char *
build (size_t lineno, const char *repl)
{
  size_t i, len = 1;
  char *s;
  for (i = 0; i < NLINES; i++)
    len += strlen (i + 1 == lineno ? repl : base[i]) + 1;
  s = malloc (len);
  s[0] = '\0';
  for (i = 0; i < NLINES; i++)
    {
      strcat (s, i + 1 == lineno ? repl : base[i]);
      strcat (s, "\n");
    }
  return s;
}

/* Expect an error whose message contains all the given fragments. */
static void
expect (const char *name, size_t lineno, const char *repl, const char *f1,
        const char *f2, const char *f3)
{
  char err[600] = "";
  iso_mount *m = (iso_mount *) 1;
  char *text = build (lineno, repl);
  int st = iso_mount_read_string (text, "bad.json", &m, err, sizeof err);
  int ok = st == ISO_EPARAM && m == NULL && strstr (err, f1)
           && (!f2 || strstr (err, f2)) && (!f3 || strstr (err, f3));
  tap_ok (ok, "%s -> \"%s\"", name, err);
  if (!ok)
    tap_diag ("status %d, wanted fragments \"%s\" \"%s\" \"%s\"", st, f1,
              f2 ? f2 : "", f3 ? f3 : "");
  free (text);
}

int
main (void)
{
  char err[600];
  iso_mount *m = NULL;
  char *text;
  int st;

  text = build (0, "");
  st = iso_mount_read_string (text, "good.json", &m, err, sizeof err);
  tap_ok (st == CONT_OK && m && m->niso == 4 && m->npts == 1,
          "the base file is valid");
  if (st == CONT_OK)
    tap_close (m->iso[3].R[6], -sin (20 * M_PI / 180), 1e-15,
               "orientation read");
  else
    tap_diag ("%s", err);
  iso_mount_free (m);
  free (text);

  /* a "comment" in place of the key: the key is missing (and the comment
   * is accepted) */
  expect ("missing body.mass", 1, "{\"body\": {\"comment\": 12.5,",
          "bad.json:1:10:", "body.mass", "missing");
  expect ("negative mass", 1, "{\"body\": {\"mass\": -12.5,",
          "bad.json:1:19:", "body.mass", "positive");
  expect ("missing inertia", 2,
          "          \"_comment\": {\"Ixx\": 0.21, \"Iyy\": 0.25, \"Izz\": 0.3,",
          "body.inertia", "missing", "bad.json:1:10:");
  expect ("inertia not positive definite", 3,
          "                      \"Ixy\": 0.3, \"Iyz\": 0, \"Ixz\": 0}},",
          "body.inertia", "not positive definite", "bad.json:2:22:");
  expect ("missing stiffness", 6,
          "  {\"name\": \"b\", \"position\": [-0.1, 0.1, 0], \"loss_factor\": 0.1},",
          "isolators[1].stiffness", "missing", "bad.json:6:3:");
  expect ("stiffness with two entries", 7,
          "  {\"name\": \"c\", \"position\": [0.1, -0.1, 0], \"stiffness\": [9e4, 9e4], \"loss_factor\": 0.1},",
          "isolators[2].stiffness", "3 numbers", "bad.json:7:58:");
  expect ("negative stiffness", 7,
          "  {\"name\": \"c\", \"position\": [0.1, -0.1, 0], \"stiffness\": [9e4, -9e4, 9e4], \"loss_factor\": 0.1},",
          "isolators[2].stiffness", ">= 0", NULL);
  expect ("position is a string", 5,
          "  {\"name\": \"a\", \"position\": \"here\", \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1},",
          "isolators[0].position", "array of 3", "bad.json:5:29:");
  expect ("non-orthogonal axes", 9,
          "   \"orientation\": {\"axes\": [[1, 0, 0], [0.6, 0.8, 0], [0, 0, 1]]}}],",
          "isolators[3].orientation", "not orthogonal", NULL);
  expect ("syntax error", 4, " \"isolators\": [,", "bad.json:4:", "syntax",
          NULL);
  expect ("missing isolators", 4, " \"comment\": [",
          "isolators", "missing", "bad.json:1:1:");
  /* singular K: only vertical stiffness -> free horizontal translation */
  {
    static const char *const rows[4] = {
      "  {\"name\": \"a\", \"position\": [0.1, 0.1, 0], \"stiffness\": [0, 0, 9e4]},",
      "  {\"name\": \"b\", \"position\": [-0.1, 0.1, 0], \"stiffness\": [0, 0, 9e4]},",
      "  {\"name\": \"c\", \"position\": [0.1, -0.1, 0], \"stiffness\": [0, 0, 9e4]},",
      "  {\"name\": \"d\", \"position\": [-0.1, -0.1, 0], \"stiffness\": [0, 0, 9e4]}]," };
    char buf[2048] = "";
    size_t i;
    strcat (buf, base[0]);
    strcat (buf, "\n");
    strcat (buf, base[1]);
    strcat (buf, "\n");
    strcat (buf, base[2]);
    strcat (buf, "\n");
    strcat (buf, base[3]);
    strcat (buf, "\n");
    for (i = 0; i < 4; i++)
      {
        strcat (buf, rows[i]);
        strcat (buf, "\n");
      }
    strcat (buf, base[9]);
    m = (iso_mount *) 1;
    st = iso_mount_read_string (buf, "free.json", &m, err, sizeof err);
    tap_ok (st == ISO_EPARAM && !m && strstr (err, "singular")
                && strstr (err, "free"),
            "vertical-only mounts: singular K with a free direction -> "
            "\"%s\"", err);
    tap_ok (strstr (err, "mostly x") || strstr (err, "mostly y")
                || strstr (err, "mostly gamma"),
            "the free direction is horizontal (x, y or rotation about Z)");
  }
  /* mounts at one point: free rotations */
  {
    iso_mount *p = iso_mount_alloc (2, 0);
    int a;
    p->mass = 3;
    p->inertia[0] = p->inertia[1] = p->inertia[2] = 0.01;
    for (a = 0; a < 3; a++)
      p->iso[0].k[a] = p->iso[1].k[a] = 1e4;
    st = iso_mount_validate (p);
    tap_ok (st == ISO_EPARAM && strstr (iso_mount_message (p), "singular"),
            "all mounts at the C.G.: rotation free -> \"%s\"",
            iso_mount_message (p));
    st = iso_mount_static (p, (const double[3]){ 0, 0, -1 },
                           (double[6]){ 0 });
    tap_ok (st == ISO_EPARAM, "static refuses a singular K");
    iso_mount_free (p);
  }
  /* tables and per-axis loss factors are read */
  {
    char path[512];
    snprintf (path, sizeof path, "%s/imu_4mount.json", MOUNT_EXAMPLES);
    st = iso_mount_read_file (path, &m, err, sizeof err);
    tap_ok (st == CONT_OK && m->iso[0].ntab == 5
                && m->iso[0].tab_k[3 * 1 + 2] == 180000
                && m->iso[0].tab_eta[3 * 4 + 1] == 0.21
                && m->iso[1].ntab == 0 && m->iso[2].eta[2] == 0.15,
            "imu_4mount.json: k(f), eta(f) table and per-axis loss factors");
    tap_close (st == CONT_OK ? m->iso[3].R[3] : NAN, -0.7071067811865476,
               1e-15, "orientation.axes: column P = first vector (P_y)");
    iso_mount_free (m);
    m = NULL;
  }
  expect ("table length mismatch", 9,
          "   \"table\": {\"freq_hz\": [10, 20], \"stiffness\": [9e4]}}],",
          "isolators[3].table.stiffness", "one entry per frequency",
          "bad.json:9:");
  expect ("table frequencies not increasing", 9,
          "   \"table\": {\"freq_hz\": [20, 10]}}],",
          "isolators[3].table.freq_hz[1]", "increasing", NULL);
  expect ("duplicate isolator name", 6,
          "  {\"name\": \"a\", \"position\": [-0.1, 0.1, 0], \"stiffness\": [9e4, 9e4, 9e4], \"loss_factor\": 0.1},",
          "isolators[1]", "used twice", "bad.json:6:3:");
  expect ("point named cg", 10,
          " \"points\": [{\"name\": \"cg\", \"position\": [0.15, -0.05, 0.08]}]}",
          "points[0]", "reserved", "bad.json:10:13:");
  /* file that does not exist */
  st = iso_mount_read_file ("/nonexistent/mount.json", &m, err, sizeof err);
  tap_ok (st != CONT_OK && m == NULL && strstr (err, "cannot open"),
          "missing file -> \"%s\"", err);
  /* PSD specifications */
  {
    iso_mount_psd *p;
    p = iso_mount_psd_parse ("20:0.01", err, sizeof err);
    tap_ok (!p && strstr (err, "two breakpoints"), "one breakpoint -> \"%s\"",
            err);
    p = iso_mount_psd_parse ("20:0.01,10:0.02", err, sizeof err);
    tap_ok (!p && strstr (err, "increase"), "decreasing f -> \"%s\"", err);
    p = iso_mount_psd_parse ("20:0.01,80:0", err, sizeof err);
    tap_ok (!p && strstr (err, "> 0"), "zero level -> \"%s\"", err);
    p = iso_mount_psd_parse ("20-0.01,80:1", err, sizeof err);
    tap_ok (!p && strstr (err, "FREQ:LEVEL"), "bad syntax -> \"%s\"", err);
    p = iso_mount_psd_read ("/nonexistent.psd", err, sizeof err);
    tap_ok (!p && strstr (err, "cannot open"), "missing PSD file");
  }
  return tap_done ();
}
