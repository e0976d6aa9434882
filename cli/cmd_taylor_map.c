/* cli/cmd_taylor_map.c -- "isocont taylor-map": Taylor-series validity maps
 * (doc/methods.md), and the helpers shared by the map subcommands
 * (cmd_maps.h: lists, progress, gnuplot, MPI).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#define _POSIX_C_SOURCE 200809L
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_errno.h>
#include <jansson.h>
#ifdef HAVE_MPI
#include <mpi.h>
#endif
#include "args.h"
#include "cli.h"
#include "cmd_maps.h"
#include "out.h"

/* ---- shared helpers (cmd_maps.h) ----------------------------------------- */

static double
cmap_wall (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static int
parse_num (const char *s, size_t len, double *v)
{
  char buf[64], *end;
  if (len == 0 || len >= sizeof buf)
    return -1;
  memcpy (buf, s, len);
  buf[len] = '\0';
  errno = 0;
  *v = strtod (buf, &end);
  return (end == buf || *end != '\0' || errno == ERANGE || !isfinite (*v))
             ? -1
             : 0;
}

int
cmap_parse_list (const char *s, const char *what, double **v, size_t *n)
{
  const char *c1 = strchr (s, ':');
  size_t cnt = 1, i;
  *v = NULL;
  *n = 0;
  if (c1 != NULL)
    {
      const char *c2 = strchr (c1 + 1, ':');
      double a, b, dn;
      if (c2 == NULL || parse_num (s, (size_t) (c1 - s), &a)
          || parse_num (c1 + 1, (size_t) (c2 - c1 - 1), &b)
          || parse_num (c2 + 1, strlen (c2 + 1), &dn) || dn < 1
          || dn != floor (dn) || dn > 1e6)
        {
          fprintf (stderr, "isocont: %s: expected LIST or A:B:N (N >= 1 "
                   "points), got '%s'\n", what, s);
          return -1;
        }
      cnt = (size_t) dn;
      *v = malloc (cnt * sizeof **v);
      if (*v == NULL)
        return -1;
      for (i = 0; i < cnt; i++)
        (*v)[i] = cnt == 1 ? a : a + (b - a) * (double) i / (double) (cnt - 1);
      *n = cnt;
      return 0;
    }
  for (i = 0; s[i]; i++)
    if (s[i] == ',')
      cnt++;
  *v = malloc (cnt * sizeof **v);
  if (*v == NULL)
    return -1;
  for (i = 0; i < cnt; i++)
    {
      const char *e = strchr (s, ',');
      size_t len = e ? (size_t) (e - s) : strlen (s);
      if (parse_num (s, len, &(*v)[i]))
        {
          fprintf (stderr, "isocont: %s: '%.*s' is not a finite number\n",
                   what, (int) len, s);
          free (*v);
          *v = NULL;
          return -1;
        }
      s += len + (e ? 1 : 0);
    }
  *n = cnt;
  return 0;
}

void
cmap_progress_init (cmap_progress *p, const char *what, int quiet)
{
  p->tty = cli_progress_wanted (quiet);
  p->t0 = p->last = cmap_wall ();
  p->what = what;
}

int
cmap_progress_fn (size_t done, size_t total, void *data)
{
  cmap_progress *p = data;
  double t = cmap_wall ();
  if (p->tty && (t - p->last > 0.25 || done == total))
    {
      char extra[48];
      snprintf (extra, sizeof extra, "%.1f cells/s",
                (double) done / fmax (t - p->t0, 1e-9));
      cli_progress_line (p->what, (double) done, (double) total, "cells",
                         extra, t - p->t0);
      p->last = t;
    }
  return cli_progress_stop (); /* SIGINT/SIGTERM: stop after this cell */
}

void
cmap_progress_end (cmap_progress *p)
{
  if (p->tty && p->last > p->t0)
    cli_progress_clear ();
}

char *
cmap_script_path (const char *image, int *svg)
{
  const char *dot = strrchr (image, '.');
  size_t len = strlen (image);
  char *s;
  if (dot == NULL || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0))
    {
      fprintf (stderr, "isocont: --plot: '%s' must end in .png or .svg\n",
               image);
      return NULL;
    }
  *svg = strcmp (dot, ".svg") == 0;
  s = malloc (len + 1);
  if (s == NULL)
    return NULL;
  memcpy (s, image, len + 1);
  strcpy (s + (dot - image), ".gp");
  return s;
}

void
cmap_terminal (FILE *fp, const char *image, int svg, int width, int height)
{
  if (svg)
    fprintf (fp, "set terminal svg size %d,%d dynamic enhanced font "
             "'Sans,12'\n", width, height);
  else
    fprintf (fp, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
             "  set terminal pngcairo size %d,%d enhanced font 'Sans,11'\n"
             "} else {\n  set terminal png size %d,%d\n}\n",
             width, height, width, height);
  cli_gnuplot_output (fp, image);
}

void
cmap_mpi_begin (int *rank, int *size)
{
  *rank = 0;
  *size = 1;
#ifdef HAVE_MPI
  if (getenv ("OMPI_COMM_WORLD_SIZE") || getenv ("PMI_SIZE"))
    {
      int inited = 0;
      MPI_Initialized (&inited);
      if (!inited && MPI_Init (NULL, NULL) != MPI_SUCCESS)
        return;
      MPI_Comm_rank (MPI_COMM_WORLD, rank);
      MPI_Comm_size (MPI_COMM_WORLD, size);
      if (*size == 1)
        {
          MPI_Finalize ();
          *size = 1;
        }
    }
#endif
}

int
cmap_mpi_gather (double buf[], size_t per, size_t ncells, int rank, int size)
{
#ifdef HAVE_MPI
  size_t mine = 0, i, k;
  int r, ok = 0;
  double *send, *recv = NULL;
  int *counts = NULL, *displs = NULL;
  if (size <= 1)
    return 0;
  mine = iso_map_cells_count (ncells, (size_t) rank, (size_t) size);
  send = malloc ((mine ? mine : 1) * per * sizeof *send);
  if (rank == 0)
    {
      counts = malloc ((size_t) size * sizeof *counts);
      displs = malloc ((size_t) size * sizeof *displs);
      recv = malloc ((ncells ? ncells : 1) * per * sizeof *recv);
    }
  if (send == NULL || (rank == 0 && (!counts || !displs || !recv)))
    ok = -1;
  if (ok == 0)
    {
      for (k = 0; k < mine; k++)
        memcpy (send + k * per,
                buf + iso_map_cell_index ((size_t) rank, (size_t) size, k)
                          * per,
                per * sizeof *buf);
      if (rank == 0)
        {
          int off = 0;
          for (r = 0; r < size; r++)
            {
              size_t c = iso_map_cells_count (ncells, (size_t) r,
                                              (size_t) size);
              counts[r] = (int) (c * per);
              displs[r] = off;
              off += counts[r];
            }
        }
      if (MPI_Gatherv (send, (int) (mine * per), MPI_DOUBLE, recv, counts,
                       displs, MPI_DOUBLE, 0, MPI_COMM_WORLD)
          != MPI_SUCCESS)
        ok = -1;
      else if (rank == 0)
        for (r = 0; r < size; r++)
          for (k = 0; k < iso_map_cells_count (ncells, (size_t) r, (size_t) size);
               k++)
            {
              i = iso_map_cell_index ((size_t) r, (size_t) size, k);
              memcpy (buf + i * per, recv + (size_t) displs[r] + k * per,
                      per * sizeof *buf);
            }
    }
  free (send);
  free (recv);
  free (counts);
  free (displs);
  return ok;
#else
  (void) buf;
  (void) per;
  (void) ncells;
  (void) rank;
  (void) size;
  return 0;
#endif
}

int
cmap_mpi_max (int v, int size)
{
#ifdef HAVE_MPI
  int out = v;
  if (size > 1
      && MPI_Allreduce (&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD)
             == MPI_SUCCESS)
    return out;
#else
  (void) size;
#endif
  return v;
}

void
cmap_mpi_end (int size)
{
#ifdef HAVE_MPI
  if (size > 1)
    MPI_Finalize ();
#else
  (void) size;
#endif
}

/* ---- taylor-map ------------------------------------------------------------ */

static void
tm_usage (FILE *fp)
{
  fprintf (fp,
"usage: isocont taylor-map [--model qzs] [--orders 3,5,7] [--Zhat LIST|A:B:N]\n"
"         [--xi LIST|A:B:N] [--delta LIST|A:B:N] [--gamma LIST|A:B:N]\n"
"         [--set NAME=VALUE] [--preset NAME] [--harmonics H] [--range W0:W1]\n"
"         [--csv FILE] [--json FILE|-] [--plot FILE.png|.svg] [--threads N]\n"
"\n"
"Validity of the Taylor models of a spring (doc/methods.md).  For every grid\n"
"cell the exact model's main-branch peak T_max (continued from Omega = W0 ~ 0,\n"
"folds passed, unstable parts included, the peak located exactly by the event\n"
"dT_a/ds = 0) and, per order n, E_n = 100 |max T_n - max T_exact| / max T_exact,\n"
"or 'unbounded' when the Taylor branch grows without bound in the Omega range\n"
"(printed '> 100' as in the thesis).  Tables in the thesis's layout go to\n"
"stdout (rows Zhat, columns xi, one table per order and (delta, gamma)).\n"
"\n"
"  --model NAME        model with an exact law and option taylor (default qzs)\n"
"  --orders LIST       Taylor orders (odd; default 3,5,7)\n"
"  --Zhat, --xi, --delta, --gamma LIST|A:B:N   grid axes (default: the\n"
"                      model's value; A:B:N = N points from A to B)\n"
"  --set NAME=VALUE, --preset NAME   model settings (applied in order)\n"
"  --harmonics H       harmonics (default 1, as the thesis tables)\n"
"  --range W0:W1       Omega range of the main branch, W0 > 0 (default: the\n"
"                      model's range, see isocont models)\n"
"  --csv FILE          one row per cell\n"
"  --json FILE|-       JSON ('-' = stdout, then no table)\n"
"  --plot FILE         heat map of E_n (log colour), one panel per order, the\n"
"                      unbounded cells marked and the cubic threshold\n"
"                      Zhat = 2 xi / sqrt(3 gamma delta / 8) drawn\n"
"  --threads N         OpenMP threads (default: all)\n"
"  --quiet             no table, no progress\n"
"\n"
"Example (thesis Table 3-2):\n"
"  isocont taylor-map --orders 3 --Zhat 0.030,0.034,0.036,0.040 \\\n"
"      --xi 0.015,0.017,0.02,0.022 --harmonics 1\n"
"With an MPI build, 'mpirun -np R isocont taylor-map ...' distributes the cells\n"
"over the ranks; rank 0 writes the (identical) output.\n"
"Exit status: 0 ok, 1 bad input, 2 some cell failed, 3 I/O error, 130/143\n"
"interrupted by SIGINT/SIGTERM: the cells running are finished, the others\n"
"are left out (status -6 in the CSV, JSON \"status\": \"interrupted\"), and\n"
"the files are written.  Files go to a temporary .NAME.XXXXXX beside them\n"
"and are renamed when complete: no truncated file is ever left.\n");
}

/* E_n as printed in the tables. */
static void
fmt_E (const iso_map_cell *c, size_t j, char *buf, size_t len)
{
  if (c->exact.status == ISO_EPARAM)
    snprintf (buf, len, "invalid");
  else if (c->exact.status != CONT_OK || c->order[j].status != CONT_OK)
    snprintf (buf, len, "failed");
  else if (c->order[j].unbounded)
    snprintf (buf, len, "> 100");
  else if (c->exact.unbounded)
    snprintf (buf, len, "exact?");
  else if (c->E[j] < 1e-4)
    snprintf (buf, len, "~0");
  else if (c->E[j] < 0.01)
    snprintf (buf, len, "%.4f", c->E[j]);
  else
    snprintf (buf, len, "%.4g", c->E[j]);
}

static const char *
ordinal (int n)
{
  int m = n % 100;
  if (m >= 11 && m <= 13)
    return "th";
  switch (n % 10)
    {
    case 1: return "st";
    case 2: return "nd";
    case 3: return "rd";
    default: return "th";
    }
}

/* Axis value accessor: a = 0 delta, 1 gamma, 2 xi, 3 Zhat. */
static size_t
axis_len (const iso_map_taylor_result *r, int a)
{
  return a == 0 ? r->ndelta : a == 1 ? r->ngamma : a == 2 ? r->nxi : r->nzhat;
}

static double
axis_val (const iso_map_taylor_result *r, int a, size_t i)
{
  return a == 0 ? r->delta[i] : a == 1 ? r->gamma[i] : a == 2 ? r->xi[i]
                                                             : r->zhat[i];
}

static const char *const axis_label[4] = { "delta", "gamma", "xi", "Zhat" };

static size_t
cell_index (const iso_map_taylor_result *r, const size_t ix[4])
{
  return ((ix[0] * r->ngamma + ix[1]) * r->nxi + ix[2]) * r->nzhat + ix[3];
}

/* Row and column axes of the tables / plot. */
static void
table_axes (const iso_map_taylor_result *r, int *row, int *col)
{
  *col = (r->nxi > 1 || r->ngamma <= 1) ? 2 : 1;
  *row = (r->nzhat > 1 || r->ndelta <= 1) ? 3 : 0;
}

static void
print_tables (FILE *fp, const iso_map_taylor_result *r, size_t nh,
              double w0, double w1)
{
  int row, col, a;
  size_t j, ir, ic, k, nother = 1, o;
  int other[2], no = 0;
  table_axes (r, &row, &col);
  for (a = 0; a < 4; a++)
    if (a != row && a != col)
      {
        other[no++] = a;
        nother *= axis_len (r, a);
      }
  for (j = 0; j < r->norders; j++)
    for (o = 0; o < nother; o++)
      {
        size_t ix[4], oi[2];
        char buf[32];
        oi[0] = o / axis_len (r, other[1]);
        oi[1] = o % axis_len (r, other[1]);
        fprintf (fp, "\nError Values of %d%s Order Taylor Series Expansion "
                 "(H = %zu, Omega %g:%g", r->orders[j], ordinal (r->orders[j]),
                 nh, w0, w1);
        for (k = 0; k < 2; k++)
          fprintf (fp, ", %s = %g", axis_label[other[k]],
                   axis_val (r, other[k], oi[k]));
        fprintf (fp, ")\n\n%-14s", "Error [%]");
        for (ic = 0; ic < axis_len (r, col); ic++)
          {
            snprintf (buf, sizeof buf, "%s = %g", axis_label[col],
                      axis_val (r, col, ic));
            fprintf (fp, "  %-13s", buf);
          }
        fprintf (fp, "\n");
        for (ir = 0; ir < axis_len (r, row); ir++)
          {
            snprintf (buf, sizeof buf, "%s = %.3f", axis_label[row],
                      axis_val (r, row, ir));
            fprintf (fp, "%-14s", buf);
            for (ic = 0; ic < axis_len (r, col); ic++)
              {
                ix[row] = ir;
                ix[col] = ic;
                ix[other[0]] = oi[0];
                ix[other[1]] = oi[1];
                fmt_E (&r->cells[cell_index (r, ix)], j, buf, sizeof buf);
                fprintf (fp, "  %-13s", buf);
              }
            fprintf (fp, "\n");
          }
      }
  fprintf (fp, "\n> 100: the Taylor branch grows without bound in the Omega "
           "range (unbounded); ~0: E < 1e-4 %%; invalid: parameters rejected by "
           "the model (e.g. bistable)\n");
}

static int
write_csv (const char *path, const iso_map_taylor_result *r, char *err,
           size_t errlen)
{
  cli_atomic a;
  FILE *fp = cli_open_atomic (path, &a, err, errlen);
  size_t i, j;
  if (fp == NULL)
    return -1;
  fprintf (fp, "delta,gamma,xi,Zhat,Tmax_exact,Omega_exact,status_exact");
  for (j = 0; j < r->norders; j++)
    fprintf (fp, ",Tmax_%d,Omega_%d,E_%d,unbounded_%d", r->orders[j],
             r->orders[j], r->orders[j], r->orders[j]);
  fprintf (fp, "\n");
  for (i = 0; i < r->ncells; i++)
    {
      const iso_map_cell *c = &r->cells[i];
      fprintf (fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d", c->delta,
               c->gamma, c->xi, c->Zhat, c->exact.Tmax, c->exact.Omega,
               c->exact.status);
      for (j = 0; j < r->norders; j++)
        fprintf (fp, ",%.10g,%.10g,%.10g,%d", c->order[j].Tmax,
                 c->order[j].Omega, c->E[j], c->order[j].unbounded);
      fprintf (fp, "\n");
    }
  if (cli_commit_atomic (&a, 1) != 0)
    {
      snprintf (err, errlen, "%s", a.err);
      return -1;
    }
  return 0;
}

/* Cells computed (not left at CONT_ESTOPPED by an interruption). */
static size_t
cells_done (const iso_map_taylor_result *r)
{
  size_t i, n = 0;
  for (i = 0; i < r->ncells; i++)
    n += r->cells[i].exact.status != CONT_ESTOPPED;
  return n;
}

/* JSON number, null if not finite. */
static json_t *
jnum (double v)
{
  return isfinite (v) ? json_real (v) : json_null ();
}

static json_t *
peak_json (const iso_map_peak *pk, double E, int with_E)
{
  json_t *o = json_object ();
  if (pk->status != CONT_OK)
    {
      json_object_set_new (o, "failed", json_true ());
      json_object_set_new (o, "status", json_string (iso_strerror (pk->status)));
      return o;
    }
  if (pk->unbounded)
    {
      json_object_set_new (o, "unbounded", json_true ());
      return o;
    }
  json_object_set_new (o, "Tmax", jnum (pk->Tmax));
  json_object_set_new (o, "Omega", jnum (pk->Omega));
  if (with_E)
    json_object_set_new (o, "E", jnum (E));
  json_object_set_new (o, "located", json_boolean (pk->exact));
  return o;
}

static int
write_json (const char *path, const iso_map_taylor_result *r,
            const char *model, size_t nh, double w0, double w1, int ranks,
            int status, char *err, size_t errlen)
{
  json_t *root = json_object (), *cells = json_array (), *ord = json_array ();
  json_t *run = json_object ();
  size_t i, j;
  for (j = 0; j < r->norders; j++)
    json_array_append_new (ord, json_integer (r->orders[j]));
  json_object_set_new (root, "model", json_string (model));
  json_object_set_new (root, "harmonics", json_integer ((json_int_t) nh));
  json_object_set_new (root, "range", json_pack ("[f, f]", w0, w1));
  json_object_set_new (root, "orders", ord);
  json_object_set_new (root, "status",
                       json_string (cli_interrupted () ? "interrupted"
                                    : status == CONT_OK
                                        ? "ok"
                                        : iso_strerror (status)));
  json_object_set_new (root, "cells_done",
                       json_integer ((json_int_t) cells_done (r)));
  for (i = 0; i < r->ncells; i++)
    {
      const iso_map_cell *c = &r->cells[i];
      json_t *o = json_object (), *os = json_object ();
      json_object_set_new (o, "delta", jnum (c->delta));
      json_object_set_new (o, "gamma", jnum (c->gamma));
      json_object_set_new (o, "xi", jnum (c->xi));
      json_object_set_new (o, "Zhat", jnum (c->Zhat));
      json_object_set_new (o, "Zhat_cubic",
                           jnum (iso_map_cubic_threshold (c->delta, c->gamma,
                                                          c->xi)));
      json_object_set_new (o, "exact", peak_json (&c->exact, NAN, 0));
      for (j = 0; j < r->norders; j++)
        {
          char key[16];
          snprintf (key, sizeof key, "%d", r->orders[j]);
          json_object_set_new (os, key, peak_json (&c->order[j], c->E[j], 1));
        }
      json_object_set_new (o, "orders", os);
      json_array_append_new (cells, o);
    }
  json_object_set_new (root, "cells", cells);
  json_object_set_new (run, "threads", json_integer (r->threads));
  json_object_set_new (run, "ranks", json_integer (ranks));
  json_object_set_new (run, "time_s", json_real (r->time_s));
  json_object_set_new (root, "run", run);
  return cli_json_save (root, path, JSON_INDENT (1) | JSON_REAL_PRECISION (12), err,
                        errlen);
}

/* Half-width of the cell around axis value i (for boxxy). */
static void
half_widths (const iso_map_taylor_result *r, int a, size_t i, double *lo,
             double *hi)
{
  size_t n = axis_len (r, a);
  double v = axis_val (r, a, i), dl, dh;
  if (n == 1)
    {
      *lo = v * 0.95;
      *hi = v * 1.05;
      return;
    }
  dl = i > 0 ? 0.5 * (v - axis_val (r, a, i - 1))
             : 0.5 * (axis_val (r, a, 1) - v);
  dh = i + 1 < n ? 0.5 * (axis_val (r, a, i + 1) - v)
                 : 0.5 * (v - axis_val (r, a, n - 2));
  *lo = v - fabs (dl);
  *hi = v + fabs (dh);
}

static int
write_plot (const char *image, const iso_map_taylor_result *r, char *err,
            size_t errlen)
{
  int svg, rendered, row, col, st;
  char *script = cmap_script_path (image, &svg);
  cli_atomic a;
  FILE *fp;
  size_t j, i;
  if (script == NULL)
    {
      snprintf (err, errlen, "bad --plot name");
      return -1;
    }
  table_axes (r, &row, &col);
  fp = cli_open_atomic (script, &a, err, errlen);
  if (fp == NULL)
    {
      free (script);
      return -1;
    }
  fprintf (fp, "# isocont taylor-map: E_n heat map (gnuplot %s)\n", script);
  cmap_terminal (fp, image, svg, 420 * (int) r->norders + 120, 480);
  for (j = 0; j < r->norders; j++)
    {
      fprintf (fp, "$E%zu << EOD\n", j);
      for (i = 0; i < r->ncells; i++)
        {
          const iso_map_cell *c = &r->cells[i];
          size_t ix[4], rest = i;
          double xl, xh, yl, yh, e;
          ix[3] = rest % r->nzhat, rest /= r->nzhat;
          ix[2] = rest % r->nxi, rest /= r->nxi;
          ix[1] = rest % r->ngamma, ix[0] = rest / r->ngamma;
          if (!isfinite (c->E[j]))
            continue;
          half_widths (r, col, ix[col], &xl, &xh);
          half_widths (r, row, ix[row], &yl, &yh);
          e = fmax (c->E[j], 1e-6);
          fprintf (fp, "%.8g %.8g %.8g %.8g %.8g %.8g %.6g\n",
                   axis_val (r, col, ix[col]), axis_val (r, row, ix[row]), xl,
                   xh, yl, yh, e);
        }
      fprintf (fp, "EOD\n$U%zu << EOD\n", j);
      for (i = 0; i < r->ncells; i++)
        {
          const iso_map_cell *c = &r->cells[i];
          size_t ix[4], rest = i;
          ix[3] = rest % r->nzhat, rest /= r->nzhat;
          ix[2] = rest % r->nxi, rest /= r->nxi;
          ix[1] = rest % r->ngamma, ix[0] = rest / r->ngamma;
          if (c->order[j].unbounded)
            fprintf (fp, "%.8g %.8g\n", axis_val (r, col, ix[col]),
                     axis_val (r, row, ix[row]));
        }
      fprintf (fp, "NaN NaN\nEOD\n");
    }
  fprintf (fp, "set multiplot layout 1,%zu title 'Taylor-model error E_n "
           "[%%] (log colour); x: unbounded'\n", r->norders);
  fprintf (fp, "set logscale cb\nset cbrange [1e-6:1e3]\nset format cb "
           "'10^{%%L}'\nset palette rgb 33,13,10\nset xlabel '%s (1)'\nset "
           "ylabel '%s (1)'\nset key bottom right opaque\n",
           col == 2 ? "{/Symbol x}" : axis_label[col],
           row == 3 ? "Z/a" : axis_label[row]);
  {
    double xl, xh, yl, yh, d;
    half_widths (r, col, 0, &xl, &d);
    half_widths (r, col, axis_len (r, col) - 1, &d, &xh);
    half_widths (r, row, 0, &yl, &d);
    half_widths (r, row, axis_len (r, row) - 1, &d, &yh);
    fprintf (fp, "set xrange [%.8g:%.8g]\nset yrange [%.8g:%.8g]\n"
             "set xtics rotate by 45 right\nset samples 400\n",
             fmin (xl, xh), fmax (xl, xh), fmin (yl, yh), fmax (yl, yh));
  }
  if (col == 2 && row == 3)
    fprintf (fp, "zs(x) = 2.0*x/sqrt(3.0*%.10g*%.10g/8.0)\n", r->gamma[0],
             r->delta[0]);
  else if (col == 1 && row == 0)
    fprintf (fp, "zs(x) = 32.0*%.10g**2/(3.0*%.10g**2*x)\n", r->xi[0],
             r->zhat[0]);
  for (j = 0; j < r->norders; j++)
    {
      fprintf (fp, "set title 'order %d'\n", r->orders[j]);
      fprintf (fp, "plot $E%zu using 1:2:3:4:5:6:7 with boxxy fs solid "
               "noborder lc palette notitle, $U%zu using 1:2 with points pt 2 "
               "lc rgb 'black' title 'unbounded'",
               j, j);
      if ((col == 2 && row == 3) || (col == 1 && row == 0))
        fprintf (fp, ", zs(x) with lines lw 2 dt 2 lc rgb 'black' title "
                 "'Z* = 2{/Symbol x}/sqrt(3{/Symbol gd}/8)'");
      fprintf (fp, "\n");
    }
  fprintf (fp, "unset multiplot\n");
  st = cli_plot_finish (&a, script, image, &rendered, err, errlen);
  free (script);
  return st;
}

/* Appends the settings of preset 'name' of model type T to the lists. */
static int
add_preset (const iso_model_type *T, const char *name, const char ***names,
            double **values, size_t *n, char ***owned, size_t *nowned)
{
  size_t i;
  for (i = 0; i < T->npresets; i++)
    if (strcmp (T->presets[i].name, name) == 0)
      {
        const char *s = T->presets[i].settings;
        while (*s)
          {
            const char *e = strchr (s, ','), *eq;
            size_t len = e ? (size_t) (e - s) : strlen (s);
            char *nm;
            double v;
            eq = memchr (s, '=', len);
            if (eq == NULL || parse_num (eq + 1, len - (size_t) (eq - s) - 1, &v))
              return -1;
            nm = malloc ((size_t) (eq - s) + 1);
            if (nm == NULL)
              return -1;
            memcpy (nm, s, (size_t) (eq - s));
            nm[eq - s] = '\0';
            (*owned)[(*nowned)++] = nm;
            (*names)[*n] = nm;
            (*values)[(*n)++] = v;
            s += len + (e ? 1 : 0);
          }
        return 0;
      }
  fprintf (stderr, "isocont taylor-map: model '%s' has no preset '%s'\n",
           T->name, name);
  return -1;
}

/* What the options of taylor-map fill (room for argc * 64 settings). */
typedef struct
{
  const char **model;
  const char **snames; /* settings NAME=VALUE, presets expanded */
  double *svalues;
  size_t *nset;
  char **owned; /* strings allocated here */
  size_t *nowned;
  int **orders;
  size_t *norders;
} tm_lists;

/* --orders LIST: odd orders >= 1 */
static int
opt_orders (const cli_args *A, const cli_opt *o, const char *v,
            const char *word)
{
  tm_lists *L = o->dst;
  double *ov;
  size_t k;
  int *orders;
  (void) A, (void) word;
  if (cmap_parse_list (v, "--orders", &ov, L->norders) != 0)
    return CLI_EUSAGE;
  free (*L->orders);
  orders = *L->orders = malloc (*L->norders * sizeof *orders);
  for (k = 0; orders && k < *L->norders; k++)
    {
      orders[k] = (int) ov[k];
      if ((double) orders[k] != ov[k] || orders[k] < 1 || orders[k] % 2 == 0)
        {
          fprintf (stderr, "isocont taylor-map: --orders: %g is not "
                   "an odd order >= 1\n", ov[k]);
          free (ov);
          return CLI_EUSAGE;
        }
    }
  free (ov);
  return CLI_OK;
}

/* --delta, --gamma, --xi, --Zhat LIST: the values of one map axis (dst,
 * count dst2); the messages name the argument word as given */
static int
opt_axis (const cli_args *A, const cli_opt *o, const char *v,
          const char *word)
{
  double **ax = o->dst;
  (void) A;
  free (*ax);
  return cmap_parse_list (v, word, ax, o->dst2) == 0 ? CLI_OK : CLI_EUSAGE;
}

static int
opt_set (const cli_args *A, const cli_opt *o, const char *v, const char *word)
{
  tm_lists *L = o->dst;
  const char *eq = strchr (v, '=');
  double x;
  char *nm;
  (void) word;
  if (eq == NULL || eq == v || parse_num (eq + 1, strlen (eq + 1), &x))
    {
      cli_args_error (A, "--set: expected NAME=VALUE, got '%s'", v);
      return CLI_EUSAGE;
    }
  nm = malloc ((size_t) (eq - v) + 1);
  if (nm == NULL)
    return CLI_EUSAGE;
  memcpy (nm, v, (size_t) (eq - v));
  nm[eq - v] = '\0';
  L->owned[(*L->nowned)++] = nm;
  L->snames[*L->nset] = nm;
  L->svalues[(*L->nset)++] = x;
  return CLI_OK;
}

static int
opt_preset (const cli_args *A, const cli_opt *o, const char *v,
            const char *word)
{
  tm_lists *L = o->dst;
  const iso_model_type *T = iso_model_lookup (*L->model);
  (void) word;
  if (T == NULL)
    {
      cli_args_error (A, "unknown model '%s' (give --model before --preset)",
                      *L->model);
      return CLI_EUSAGE;
    }
  if (add_preset (T, v, &L->snames, &L->svalues, L->nset, &L->owned,
                  L->nowned))
    return CLI_EUSAGE;
  return CLI_OK;
}

int
cli_taylor_map (int argc, char **argv)
{
  const char *model = "qzs", *csv = NULL, *json = NULL, *plot = NULL;
  const char **snames = NULL;
  double *svalues = NULL, *axes[4] = { NULL, NULL, NULL, NULL };
  size_t naxes[4] = { 0, 0, 0, 0 }, nset = 0, nowned = 0, i;
  char **owned = NULL;
  int *orders = NULL, quiet = 0, threads = 0, ret = CLI_OK, rank, size;
  size_t norders = 0;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_spec sp;
  iso_map_taylor_result *r = NULL;
  cmap_progress prog;
  char err[512];
  int st, range_set = 0;

  gsl_set_error_handler_off ();
  /* settings: at most argc of them, each preset at most 64 entries */
  snames = calloc ((size_t) argc * 64 + 1, sizeof *snames);
  svalues = calloc ((size_t) argc * 64 + 1, sizeof *svalues);
  owned = calloc ((size_t) argc * 64 + 1, sizeof *owned);
  if (!snames || !svalues || !owned)
    {
      ret = CLI_EUSAGE;
      goto out;
    }
  {
    tm_lists L = { &model, snames, svalues, &nset, owned, &nowned, &orders,
                   &norders };
    size_t nthreads = 0;
    cli_omega_range R = { &par.omega_start, &par.omega_end, NULL };
    const cli_opt opt[] = {
      { "--orders", NULL, 0, opt_orders, &L, NULL, 0, 0, NULL, NULL },
      { "--delta", NULL, 0, opt_axis, &axes[0], &naxes[0], 0, 0, NULL, NULL },
      { "--gamma", NULL, 0, opt_axis, &axes[1], &naxes[1], 0, 0, NULL, NULL },
      { "--xi", NULL, 0, opt_axis, &axes[2], &naxes[2], 0, 0, NULL, NULL },
      { "--Zhat", NULL, 0, opt_axis, &axes[3], &naxes[3], 0, 0, NULL, NULL },
      { "--set", NULL, 0, opt_set, &L, NULL, 0, 0, NULL, NULL },
      { "--preset", NULL, 0, opt_preset, &L, NULL, 0, 0, NULL, NULL },
      { "--harmonics", NULL, 0, cli_opt_size, &par.nh, NULL, 1,
        CLI_MAX_HARMONICS, NULL,
        NULL },
      { "--range", NULL, 0, cli_opt_omega_range, &R, NULL, 0, 0, NULL,
        &range_set },
      { "--threads", NULL, 0, cli_opt_size, &nthreads, NULL, 0, 1024, NULL,
        NULL }
    };
    const cli_model_opts M = { &model, NULL, NULL };
    const cli_out_opts O = { &csv, &json, &plot, &quiet };
    const cli_args A = { "taylor-map", tm_usage, opt,
                         sizeof opt / sizeof opt[0], NULL, 0, NULL,
                         CLI_ARGS_NOPOS,
                         &M, &O };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      goto out;
    if (st != CLI_OK)
      goto usage_err;
    threads = (int) nthreads;
  }
  if (orders == NULL)
    {
      static const int def[3] = { 3, 5, 7 };
      norders = 3;
      orders = malloc (3 * sizeof *orders);
      if (orders == NULL)
        goto usage_err;
      memcpy (orders, def, sizeof def);
    }
  if (!range_set) /* the model's range: its resonance */
    cli_model_range (iso_model_lookup (model), &par.omega_start,
                     &par.omega_end);
  memset (&sp, 0, sizeof sp);
  sp.model = model;
  sp.nset = nset;
  sp.set_names = snames;
  sp.set_values = svalues;
  sp.norders = norders;
  sp.orders = orders;
  sp.ndelta = naxes[0];
  sp.delta = axes[0];
  sp.ngamma = naxes[1];
  sp.gamma = axes[1];
  sp.nxi = naxes[2];
  sp.xi = axes[2];
  sp.nzhat = naxes[3];
  sp.zhat = axes[3];
  sp.threads = threads;
  st = iso_map_taylor_alloc (&sp, &r, err, sizeof err);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont taylor-map: %s\n", err);
      goto usage_err;
    }
  cmap_mpi_begin (&rank, &size);
  cmap_progress_init (&prog, "taylor-map", quiet || rank != 0);
  st = iso_map_taylor_cells (&sp, &par, r, (size_t) rank, (size_t) size,
                             cmap_progress_fn, &prog);
  cmap_progress_end (&prog);
  if (size > 1)
    {
      size_t per = iso_map_taylor_packsize (r);
      double *buf = calloc (r->ncells * per + 1, sizeof *buf);
      double tmax = r->time_s;
      if (buf == NULL)
        st = CONT_ENOMEM;
      else
        {
          size_t k, n = iso_map_cells_count (r->ncells, (size_t) rank,
                                             (size_t) size);
          for (k = 0; k < n; k++)
            {
              i = iso_map_cell_index ((size_t) rank, (size_t) size, k);
              iso_map_taylor_pack (r, i, buf + i * per);
            }
          if (cmap_mpi_gather (buf, per, r->ncells, rank, size) != 0)
            st = CONT_ENOMEM;
          else if (rank == 0)
            for (i = 0; i < r->ncells; i++)
              iso_map_taylor_unpack (r, i, buf + i * per);
          free (buf);
        }
      r->time_s = tmax;
      st = cmap_mpi_max (st == CONT_OK ? 0 : 1, size) ? CONT_ENOCONV : CONT_OK;
      if (rank == 0 && st != CONT_OK && r->message[0] == '\0')
        snprintf (r->message, sizeof r->message, "a cell failed on some rank");
    }
  if (rank == 0)
    {
      if (cli_interrupted ())
        ret = CLI_EINTR; /* exact code (130/143) below */
      else if (st != CONT_OK)
        {
          fprintf (stderr, "isocont taylor-map: %zu cell(s) failed: %s\n",
                   r->nfailed, iso_map_taylor_message (r));
          ret = CLI_ENUMERIC;
        }
      if (!quiet && !(json && strcmp (json, "-") == 0))
        {
          print_tables (stdout, r, par.nh, par.omega_start, par.omega_end);
          printf ("%zu cells x %zu orders in %.3f s (%d thread%s%s)\n",
                  r->ncells, r->norders, r->time_s, r->threads,
                  r->threads == 1 ? "" : "s", size > 1 ? ", MPI" : "");
        }
      err[0] = '\0';
      if (csv && (cli_parent_dir_ok (csv, err, sizeof err) != 0
                  || write_csv (csv, r, err, sizeof err) != 0))
        {
          fprintf (stderr, "isocont taylor-map: cannot write %s%s%s\n", csv,
                   err[0] ? ": " : "", err);
          ret = CLI_EIO;
        }
      err[0] = '\0';
      if (json && ((strcmp (json, "-") != 0 && cli_parent_dir_ok (json, err, sizeof err) != 0)
                   || write_json (json, r, model, par.nh, par.omega_start,
                                  par.omega_end, size, st, err, sizeof err)
                          != 0))
        {
          fprintf (stderr, "isocont taylor-map: cannot write %s%s%s\n", json,
                   err[0] ? ": " : "", err);
          ret = CLI_EIO;
        }
      err[0] = '\0';
      if (plot && (cli_parent_dir_ok (plot, err, sizeof err) != 0
                   || write_plot (plot, r, err, sizeof err) != 0))
        {
          fprintf (stderr, "isocont taylor-map: cannot write %s%s%s\n", plot,
                   err[0] ? ": " : "", err);
          ret = CLI_EIO;
        }
      if (ret == CLI_EINTR)
        ret = cli_interrupt_exit ("taylor-map", cells_done (r), "cells");
    }
  cmap_mpi_end (size);
  goto out;
usage_err:
  ret = CLI_EUSAGE;
out:
  iso_map_taylor_free (r);
  for (i = 0; i < nowned; i++)
    free (owned[i]);
  free (owned);
  free ((void *) snames);
  free (svalues);
  free (orders);
  for (i = 0; i < 4; i++)
    free (axes[i]);
  return ret;
}
