/* isolators/analysis/iso_cells.c -- the OpenMP driver of independent grid
 * cells (see iso_cells.h) and the cell indexing of iso_map.h.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "iso_cells.h"

double
iso_map_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

iso_model *
iso_cells_model_new (const iso_model_type *T, const char *name, char *err,
                     size_t errlen)
{
  iso_model *m;
  if (T == NULL)
    {
      snprintf (err, errlen, "unknown model '%s'", name ? name : "");
      return NULL;
    }
  m = iso_model_alloc (T);
  if (m == NULL)
    snprintf (err, errlen, "out of memory");
  return m;
}

iso_model *
iso_cells_model_build (iso_model *m, char *err, size_t errlen)
{
  if (iso_model_build (m) == CONT_OK)
    return m;
  snprintf (err, errlen, "%s", iso_model_errmsg (m));
  iso_model_free (m);
  return NULL;
}

const char *
iso_cells_set_reason (int st)
{
  return st == ISO_EUNKNOWN ? "unknown parameter" : "invalid value";
}

int
iso_map_threads (int threads)
{
#ifdef _OPENMP
  return threads > 0 ? threads : omp_get_max_threads ();
#else
  (void) threads;
  return 1;
#endif
}

size_t
iso_map_cells_count (size_t ncells, size_t first, size_t stride)
{
  if (stride == 0)
    stride = 1;
  return (first < ncells) ? (ncells - first + stride - 1) / stride : 0;
}

size_t
iso_map_cell_index (size_t first, size_t stride, size_t k)
{
  return first + k * (stride ? stride : 1);
}

/* Books a finished cell (called inside the critical section): counts a
 * failure, keeps the failure of the lowest index, then reports progress
 * unless a stop was already asked for.  Returns 1 when the progress
 * callback asks to stop. */
static int
cells_book (iso_map_progress_fn progress, void *progress_data,
            iso_cells_out *out, size_t i, int cs, const char *msg,
            size_t done, size_t nsel, int stopped)
{
  if (cs != CONT_OK)
    {
      out->nfailed++;
      if (out->status == CONT_OK || i < out->cell)
        {
          out->status = cs;
          out->cell = i;
          snprintf (out->msg, sizeof out->msg, "%s", msg);
        }
    }
  return !stopped && progress && progress (done, nsel, progress_data);
}

int
iso_cells_run (const iso_cells_type *T, void *data, size_t ncells,
               size_t first, size_t stride, int threads,
               iso_map_progress_fn progress, void *progress_data,
               iso_cells_out *out)
{
  size_t nsel = iso_map_cells_count (ncells, first, stride), done = 0;
  long c, nsel_l = (long) nsel;
  int stop = 0, nthr = iso_map_threads (threads);
  double t0 = iso_map_now ();
  out->status = CONT_OK;
  out->cell = ncells;
  out->msg[0] = '\0';
  out->nfailed = 0;
  out->threads = nthr;
#ifdef _OPENMP
#pragma omp parallel num_threads(nthr) default(shared) private(c)
#endif
  {
    char amsg[256] = "", msg[256];
    int ws_st = CONT_OK;
    void *ws = T->ws_alloc (data, &ws_st, amsg, sizeof amsg);
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (c = 0; c < nsel_l; c++)
      {
        size_t i = iso_map_cell_index (first, stride, (size_t) c);
        int cs, halt;
#ifdef _OPENMP
#pragma omp atomic read
#endif
        halt = stop;
        if (halt)
          continue;
        msg[0] = '\0';
        if (ws == NULL)
          {
            cs = (ws_st == CONT_OK) ? CONT_ENOMEM : ws_st;
            snprintf (msg, sizeof msg, "%s", amsg);
            T->fail (i, cs, data);
          }
        else
          cs = T->cell (ws, i, data, msg, sizeof msg);
#ifdef _OPENMP
#pragma omp critical(iso_cells_book)
#endif
        {
          done++;
          if (cells_book (progress, progress_data, out, i, cs, msg, done,
                          nsel, stop))
            {
#ifdef _OPENMP
#pragma omp atomic write
#endif
              stop = 1;
            }
        }
      }
    T->ws_free (ws);
  }
  if (stop && out->status == CONT_OK)
    out->status = CONT_ESTOPPED;
  out->time_s = iso_map_now () - t0;
  return out->status;
}

int
iso_cells_report (const iso_cells_out *out, size_t ncells, int *threads,
                  size_t *nfailed, double *time_s, char *message, size_t len)
{
  *threads = out->threads;
  *nfailed = out->nfailed;
  *time_s = out->time_s;
  if (out->status == CONT_ESTOPPED && out->cell == ncells)
    snprintf (message, len, "stopped by request");
  return out->status != CONT_OK && out->cell < ncells;
}
