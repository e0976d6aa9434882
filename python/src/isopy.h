/* python/src/isopy.h -- internals of the CPython extension isocont._isocont.
 *
 * Part of isocont.  The extension is a thin layer over libiso and libopt
 * (doc/python.md, "How the binding is built"): it converts Python values
 * to the library's settings, runs the computation with the GIL released
 * and returns dicts of numpy arrays that the pure-Python package
 * (python/isocont/__init__.py) wraps in result classes. */
#ifndef ISOCONT_PY_ISOPY_H
#define ISOCONT_PY_ISOPY_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stddef.h>
#include "iso.h"
#include "iso_frf.h"

/* isocont.Error (a ValueError): every input the library refuses. */
extern PyObject *isopy_error;

/* The run state shared by the progress and force callbacks of one
 * computation: the thread state saved while the GIL is released, whether
 * Ctrl-C stopped it, and an exception raised by a Python callback. */
typedef struct
{
  PyThreadState *ts;  /* non-NULL while the GIL is released            */
  int interrupted;    /* 1: KeyboardInterrupt arrived, the run stopped */
  PyObject *etype, *evalue, *etb; /* a callback's exception (or NULL)  */
  double last_check;  /* clock of the last signal check (s)            */
  int blas_threads;   /* the caller's OpenBLAS threads, restored       */
} isopy_run;

/* Releases the GIL for a computation (Py_BEGIN_ALLOW_THREADS). */
void isopy_run_begin (isopy_run *r);
/* Takes the GIL back (Py_END_ALLOW_THREADS). */
void isopy_run_end (isopy_run *r);
/* From a library callback with the GIL released: every 20 ms takes the
 * GIL and runs the Python signal handlers; returns 1 (stop the run) when
 * one raised (KeyboardInterrupt: r->interrupted = 1), else 0. */
int isopy_run_poll (isopy_run *r);
/* Stores the pending Python exception in r (the GIL held). */
void isopy_run_keep_error (isopy_run *r);
/* Re-raises a stored callback exception; returns 1 if there was one. */
int isopy_run_raise (isopy_run *r);

/* The settings of a run: "NAME=VALUE" strings and presets, in order. */
typedef struct
{
  size_t n;
  int *is_preset;
  char **arg;
} isopy_settings;

/* Reads a Python list of (is_preset, text) pairs.  Returns 0, or -1 with
 * an exception set. */
int isopy_settings_from (PyObject *list, isopy_settings *s);
void isopy_settings_free (isopy_settings *s);

/* A model of type T with the settings applied in order and built.  NULL
 * with isocont.Error (the library's message) on failure. */
iso_model *isopy_model_build (const iso_model_type *T,
                              const isopy_settings *s);

/* The model type of a run: a registered name, a system file (path) or a
 * system text (JSON, source for messages).  *owned receives a run-time
 * type to release with nsys_model_type_free.  NULL with an exception. */
const iso_model_type *isopy_model_type (const char *name, const char *file,
                                        const char *text,
                                        iso_model_type **owned);

/* A numpy float64 array of n values copied from v (NULL: NaN-free
 * empty).  New reference or NULL. */
PyObject *isopy_darray (const double *v, size_t n);

/* ---- the functions of the module ---------------------------------- */
PyObject *isopy_models (PyObject *self, PyObject *args);
PyObject *isopy_frf (PyObject *self, PyObject *args, PyObject *kw);
PyObject *isopy_system_info (PyObject *self, PyObject *args);
PyObject *isopy_folds (PyObject *self, PyObject *args, PyObject *kw);
PyObject *isopy_cont (PyObject *self, PyObject *args, PyObject *kw);
PyObject *isopy_backbone (PyObject *self, PyObject *args, PyObject *kw);
/* isocont.orbit (orbit.c) */
PyObject *isopy_orbit (PyObject *self, PyObject *args, PyObject *kw);
PyObject *isopy_mount_modal (PyObject *self, PyObject *args);
PyObject *isopy_mount_static (PyObject *self, PyObject *args);
PyObject *isopy_mount_harmonic (PyObject *self, PyObject *args);
PyObject *isopy_mount_random (PyObject *self, PyObject *args);
PyObject *isopy_mount_shock (PyObject *self, PyObject *args);
PyObject *isopy_optimise (PyObject *self, PyObject *args, PyObject *kw);
PyObject *isopy_taylor_map (PyObject *self, PyObject *args, PyObject *kw);

/* The model type of a Python force f(x, xdot) (python/src/custom.c):
 * x'' + 2 zeta x' + x + f(x, x') = F cos(Omega tau), force-excited,
 * A1 = |x1|.  jac (or None) returns (df/dx, df/dxdot) at the samples;
 * without it libcont differentiates f by finite differences.  The type
 * borrows f and jac and uses run for their errors.  Release with
 * isopy_custom_type_free. */
iso_model_type *isopy_custom_type (PyObject *f, PyObject *jac,
                                   isopy_run *run);
void isopy_custom_type_free (iso_model_type *T);

#endif /* ISOCONT_PY_ISOPY_H */
