/* isolators/analysis/iso_cells.h -- the one driver of independent grid
 * cells shared by the Taylor map and the sweeps (not installed).
 *
 * Part of isocont.  Licence: GPL (as GSL).
 *
 * iso_cells_run computes the cells first, first + stride, ... below
 * ncells (iso_map_cells_count / iso_map_cell_index, the indexing the MPI
 * driver of cli/ distributes over ranks).  With OpenMP the cells run in
 * parallel with a static schedule, each thread with its own workspace;
 * every cell writes only its own result, so the results do not depend on
 * the thread count.  Of the failed cells the one with the lowest index is
 * reported (the same for any thread count). */
#ifndef ISO_CELLS_H
#define ISO_CELLS_H

#include <stddef.h>
#include "iso_map.h"

/* What a grid computation does per thread and per cell (a static method
 * table; data is the computation's own record). */
typedef struct
{
  /* Per-thread workspace: returns it, or NULL with *status and a message
   * in msg (len chars) when it cannot be made. */
  void *(*ws_alloc) (void *data, int *status, char *msg, size_t len);
  void (*ws_free) (void *ws); /* NULL-safe */
  /* Computes cell i with workspace ws and stores its result; returns its
   * status (CONT_OK or why it failed, with a message in msg). */
  int (*cell) (void *ws, size_t i, void *data, char *msg, size_t len);
  /* Records status as the result of cell i when the thread has no
   * workspace. */
  void (*fail) (size_t i, int status, void *data);
} iso_cells_type;

/* Outcome of iso_cells_run. */
typedef struct
{
  int status;     /* CONT_OK, the status of the reported failed cell, or
                     CONT_ESTOPPED (stopped by progress, no failure)     */
  size_t cell;    /* the reported failed cell (ncells if none)           */
  char msg[256];  /* its message ("" if none)                            */
  size_t nfailed; /* failed cells                                        */
  int threads;    /* threads used                                        */
  double time_s;  /* wall-clock time                                     */
} iso_cells_out;

/* Runs the cells first, first + stride, ... (stride 0 = 1) of ncells of
 * the computation T on data with 'threads' OpenMP threads (0 = runtime
 * default).  progress (optional, see iso_map.h) is called with
 * progress_data after every cell; cells still to run when it asks to stop
 * are left untouched.  Returns out->status. */
int iso_cells_run (const iso_cells_type *T, void *data, size_t ncells,
                   size_t first, size_t stride, int threads,
                   iso_map_progress_fn progress, void *progress_data,
                   iso_cells_out *out);

/* Copies the counters of out into a result's threads, nfailed and time_s,
 * and "stopped by request" into message (len chars) when the run stopped
 * without a failure.  Returns 1 when message is still to describe the
 * failed cell out->cell, else 0. */
int iso_cells_report (const iso_cells_out *out, size_t ncells, int *threads,
                      size_t *nfailed, double *time_s, char *message,
                      size_t len);

/* ---- the models of the cells ---- */

/* A new model of type T, or NULL with "unknown model 'name'" / "out of
 * memory" in err (errlen chars). */
iso_model *iso_cells_model_new (const iso_model_type *T, const char *name,
                                char *err, size_t errlen);

/* Builds m and returns it; on failure frees m and returns NULL with the
 * model's message in err. */
iso_model *iso_cells_model_build (iso_model *m, char *err, size_t errlen);

/* Why iso_model_set returned st: "unknown parameter" or "invalid value". */
const char *iso_cells_set_reason (int st);

/* Monotonic wall-clock time in seconds. */
double iso_map_now (void);

#endif /* ISO_CELLS_H */
