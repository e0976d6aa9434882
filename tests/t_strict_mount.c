/* tests/t_strict_mount.c -- mount files are read strictly: an unknown key
 * at any level (top level, body, inertia, isolator, orientation, table,
 * points, nonlinear axes, the frf block and its output) is an error that
 * names the key, its path (with the isolator or point index) and the
 * nearest valid key; "comment" / "_comment" are accepted everywhere; the
 * example mount files still load. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "nsys.h"
#include "tap.h"

#ifndef MOUNT_EXAMPLES
#define MOUNT_EXAMPLES "examples/mount"
#endif

/* A valid mount file with the frf block; %s markers are replaced by the
 * extra text of a case (one per object, empty by default). */
#define TOP "{%s\"body\": {%s\"mass\": 12.5, \"inertia\": {%s\"Ixx\": 0.21, " \
            "\"Iyy\": 0.25, \"Izz\": 0.3}},\n"
#define ISOS \
  " \"isolators\": [\n" \
  "  {\"name\": \"a\", \"position\": [0.1, 0.1, 0], \"stiffness\": 9e4},\n" \
  "  {\"name\": \"b\", \"position\": [-0.1, 0.1, 0], \"stiffness\": 9e4},\n" \
  "  {\"name\": \"c\", \"position\": [0.1, -0.1, 0], \"stiffness\": 9e4},\n" \
  "  {%s\"name\": \"d\", \"position\": [-0.1, -0.1, 0], \"stiffness\": 9e4,\n" \
  "   \"orientation\": {%s\"zyx_deg\": [10, 20, 30]},\n" \
  "   \"table\": {%s\"freq_hz\": [1, 100], \"stiffness\": [9e4, 1e5]},\n" \
  "   \"nonlinear\": {%s\"R\": {\"type\": \"polynomial_damper\", " \
  "\"coefficients\": {\"3\": 1}}}}],\n"
#define PTS " \"points\": [{%s\"name\": \"P\", \"position\": [0.1, 0, 0]}],\n"
#define FRF " \"frf\": {%s\"base_amplitude\": 0.001, \"output\": {%s\"point\": " \
            "\"P\", \"axis\": \"z\"}}}\n"

/* Number of %s slots and the path each one lies in. */
#define NSLOT 10

static char *
build (int slot, const char *extra)
{
  const char *e[NSLOT];
  char *s = malloc (4096);
  int i;
  for (i = 0; i < NSLOT; i++)
    e[i] = i == slot ? extra : "";
  snprintf (s, 4096, TOP ISOS PTS FRF, e[0], e[1], e[2], e[3], e[4], e[5],
            e[6], e[7], e[8], e[9]);
  return s;
}

/* Case: slot, the key inserted there and the fragments of the message. */
typedef struct
{
  int slot;
  const char *extra, *path, *sugg;
} bad_case;

static const bad_case bad[] = {
  { 0, "\"isolaters\": 1, ", "key 'isolaters'", "did you mean 'isolators'?" },
  { 1, "\"mas\": 1, ", "key 'body.mas'", "did you mean 'mass'?" },
  { 2, "\"Ixz_\": 1, ", "key 'body.inertia.Ixz_'", "did you mean 'Ixz'?" },
  { 3, "\"loss_factr\": 0.1, ", "key 'isolators[3].loss_factr'",
    "did you mean 'loss_factor'?" },
  { 3, "\"dampnig\": 1, ", "key 'isolators[3].dampnig'",
    "did you mean 'damping'?" },
  { 4, "\"zyx\": 1, ", "key 'isolators[3].orientation.zyx'", NULL },
  { 5, "\"frq_hz\": 1, ", "key 'isolators[3].table.frq_hz'",
    "did you mean 'freq_hz'?" },
  { 5, "\"lossfactor\": 1, ", "key 'isolators[3].table.lossfactor'",
    "did you mean 'loss_factor'?" },
  { 6, "\"Z\": 1, ", "key 'isolators[3].nonlinear.Z'", "principal axis" },
  { 7, "\"positon\": 1, ", "key 'points[0].positon'",
    "did you mean 'position'?" },
  { 8, "\"base_amplitde\": 1, ", "key 'frf.base_amplitde'",
    "did you mean 'base_amplitude'?" },
  { 9, "\"axes\": 1, ", "key 'frf.output.axes'", "did you mean 'axis'?" },
};

/* Removes the isolator table of text (the nonlinear system takes no
 * frequency tables) unless slot is inside it. */
static void
drop_table (char *text, int slot)
{
  char *a = strstr (text, "   \"table\"");
  char *b = a ? strstr (a, "},\n") : NULL;
  if (slot != 5 && a && b)
    memmove (a, b + 3, strlen (b + 3) + 1);
}

static void
expect_bad (const bad_case *b)
{
  char err[700] = "";
  iso_mount *m = (iso_mount *) 1;
  nsys *S = (nsys *) 1;
  char *text = build (b->slot, b->extra);
  int st = iso_mount_read_string (text, "m.json", &m, err, sizeof err);
  int ok = st == ISO_EPARAM && m == NULL && strstr (err, b->path)
           && strstr (err, "unknown") && (!b->sugg || strstr (err, b->sugg))
           && strncmp (err, "m.json:", 7) == 0;
  tap_ok (ok, "linear reader refuses %s -> \"%s\"", b->extra, err);
  err[0] = '\0';
  st = iso_mount_nsys_read_string (text, "m.json", &S, err, sizeof err);
  ok = st == ISO_EPARAM && S == NULL && strstr (err, b->path)
       && (!b->sugg || strstr (err, b->sugg));
  tap_ok (ok, "nonlinear reader refuses %s -> \"%s\"", b->extra, err);
  free (text);
}

int
main (void)
{
  static const char *const examples[] = { "imu_4mount.json",
                                          "thesis_table2.json",
                                          "thesis_nonlinear.json" };
  char err[700];
  size_t i;
  int slot;

  for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
    expect_bad (&bad[i]);

  /* comments are accepted in every object (and change nothing) */
  for (slot = 0; slot < NSLOT; slot++)
    {
      iso_mount *m = NULL;
      nsys *S = NULL;
      char *text = build (slot, "\"comment\": \"x\", \"_comment\": [1], ");
      int st = iso_mount_read_string (text, "m.json", &m, err, sizeof err);
      tap_ok (st == CONT_OK && m, "comment in slot %d: linear reader accepts "
              "(%s)", slot, st ? err : "ok");
      iso_mount_free (m);
      if (slot == 5) /* a comment in the table: no nonlinear reading */
        {
          free (text);
          text = build (6, "\"comment\": \"x\", ");
        }
      drop_table (text, -1);
      st = iso_mount_nsys_read_string (text, "m.json", &S, err, sizeof err);
      tap_ok (st == CONT_OK && S, "comment in slot %d: nonlinear reader "
              "accepts (%s)", slot, st ? err : "ok");
      nsys_free (S);
      free (text);
    }

  for (i = 0; i < 3; i++)
    {
      char path[1024];
      iso_mount *m = NULL;
      int st;
      snprintf (path, sizeof path, "%s/%s", MOUNT_EXAMPLES, examples[i]);
      st = iso_mount_read_file (path, &m, err, sizeof err);
      tap_ok (st == CONT_OK && m, "example %s loads (%s)", examples[i],
              st ? err : "ok");
      iso_mount_free (m);
    }

  /* the loss factor the misspelt key stood for is not silently 0: with the
   * right key it is read */
  {
    iso_mount *m = NULL;
    char *text = build (3, "\"loss_factor\": 0.1, ");
    int st = iso_mount_read_string (text, "m.json", &m, err, sizeof err);
    tap_ok (st == CONT_OK && m && m->iso[3].eta[0] == 0.1,
            "the right key sets the loss factor (%s)", st ? err : "ok");
    iso_mount_free (m);
    free (text);
  }
  return tap_done ();
}
