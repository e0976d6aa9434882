/* cli/cmd_maps.h -- helpers shared by the map subcommands (taylor-map,
 * folds, sweep) of the isocont tool (private to cli/; defined in
 * cmd_taylor_map.c).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISOCONT_CLI_CMD_MAPS_H
#define ISOCONT_CLI_CMD_MAPS_H

#include <stddef.h>
#include <stdio.h>
#include "iso_map.h"

/* Parses "v1,v2,..." or "A:B:N" (N >= 1 points from A to B inclusive)
 * into a new array *v (caller frees) of *n finite values.  Returns 0, or -1
 * with a message on stderr naming 'what'. */
int cmap_parse_list (const char *s, const char *what, double **v, size_t *n);

/* Progress on stderr (cells done / total, rate, ETA) when it is a terminal;
 * pass a cmap_progress as the data of iso_map_progress_fn cmap_progress_fn. */
typedef struct
{
  int tty;
  double t0, last;
  const char *what;
} cmap_progress;
void cmap_progress_init (cmap_progress *p, const char *what, int quiet);
int cmap_progress_fn (size_t done, size_t total, void *data);
void cmap_progress_end (cmap_progress *p);

/* Script path beside an image: FILE.png -> FILE.gp (caller frees), NULL if
 * the extension is neither .png nor .svg (message on stderr). */
char *cmap_script_path (const char *image, int *svg);

/* Terminal lines for a png/svg image of width x height pixels. */
void cmap_terminal (FILE *fp, const char *image, int svg, int width,
                    int height);

/* ---- distributed runs (MPI, when configured and launched by mpirun) --- */

/* Starts MPI when the build has it and the process was started by mpirun
 * (OMPI_COMM_WORLD_SIZE or PMI_SIZE set); else rank 0 of 1. */
void cmap_mpi_begin (int *rank, int *size);
/* Gathers cells computed round-robin (cell i on rank i % size) into buf
 * (ncells * per doubles, complete on rank 0).  Returns 0 or -1. */
int cmap_mpi_gather (double buf[], size_t per, size_t ncells, int rank,
                     int size);
/* Sum of an integer flag over ranks (for exit statuses); returns v when
 * not distributed. */
int cmap_mpi_max (int v, int size);
void cmap_mpi_end (int size);

#endif /* ISOCONT_CLI_CMD_MAPS_H */
