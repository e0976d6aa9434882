/* python/src/taylor.c -- isocont.taylor_map: validity maps of the Taylor
 * models (doc/methods.md) by iso_map_taylor, as "isocont taylor-map".
 *
 * Part of isocont.  The cells over the axes delta, gamma, xi, Zhat (each
 * a list, or the model's value) are computed with the GIL released; the
 * result has one entry per cell in numpy arrays, the keys of the CLI's
 * JSON cells flattened (exact Tmax and Omega, per order Tmax, Omega and
 * the error E in percent). */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "iso_map.h"
#include "out.h"

static int
tm_progress (size_t done, size_t total, void *data)
{
  (void) done;
  (void) total;
  return isopy_run_poll (data);
}

/* A float64 array of a Python sequence (None: NULL, *n = 0); the caller
 * frees *v with PyMem_Free.  0 or -1. */
static int
tm_axis (PyObject *o, const char *what, double **v, size_t *n)
{
  PyObject *s;
  Py_ssize_t i, k;
  *v = NULL;
  *n = 0;
  if (o == Py_None)
    return 0;
  s = PySequence_Fast (o, what);
  if (s == NULL)
    return -1;
  k = PySequence_Fast_GET_SIZE (s);
  *v = PyMem_Malloc (((size_t) k + 1) * sizeof **v);
  if (*v == NULL)
    {
      Py_DECREF (s);
      PyErr_NoMemory ();
      return -1;
    }
  for (i = 0; i < k; i++)
    (*v)[i] = PyFloat_AsDouble (PySequence_Fast_GET_ITEM (s, i));
  Py_DECREF (s);
  *n = (size_t) k;
  return PyErr_Occurred () ? -1 : 0;
}

/* The peak pk as (Tmax, Omega, located) with NaN when it failed or is
 * unbounded, into t[i], w[i], loc[i]; unb[i] = 1 when unbounded. */
static void
tm_peak (const iso_map_peak *pk, size_t i, double *t, double *w,
         signed char *loc, signed char *unb)
{
  int ok = pk->status == CONT_OK && !pk->unbounded;
  t[i] = ok ? pk->Tmax : NAN;
  w[i] = ok ? pk->Omega : NAN;
  loc[i] = (signed char) (ok && pk->exact);
  unb[i] = (signed char) (pk->status == CONT_OK && pk->unbounded);
}

/* New arrays: n float64 / int8. */
static PyObject *
dnew (npy_intp n1, npy_intp n2)
{
  npy_intp d[2] = { n1, n2 };
  return PyArray_ZEROS (n2 > 0 ? 2 : 1, d, NPY_DOUBLE, 0);
}

static PyObject *
bnew (npy_intp n1, npy_intp n2)
{
  npy_intp d[2] = { n1, n2 };
  return PyArray_ZEROS (n2 > 0 ? 2 : 1, d, NPY_INT8, 0);
}

#define DP(a) ((double *) PyArray_DATA ((PyArrayObject *) (a)))
#define BP(a) ((signed char *) PyArray_DATA ((PyArrayObject *) (a)))

/* The cells of r as arrays. */
static PyObject *
tm_dict (const iso_map_taylor_result *r, int status, int interrupted)
{
  npy_intp n = (npy_intp) r->ncells, no = (npy_intp) r->norders;
  PyObject *a[16], *orders, *d;
  size_t i, j, k;
  for (k = 0; k < 5; k++)
    a[k] = dnew (n, 0);          /* delta gamma xi Zhat Zhat_cubic */
  a[5] = dnew (n, 0);            /* exact Tmax */
  a[6] = dnew (n, 0);            /* exact Omega */
  a[7] = bnew (n, 0);            /* exact located */
  a[8] = bnew (n, 0);            /* exact unbounded */
  a[9] = dnew (n, no);           /* Tmax per order */
  a[10] = dnew (n, no);          /* Omega */
  a[11] = dnew (n, no);          /* E (%) */
  a[12] = bnew (n, no);          /* located */
  a[13] = bnew (n, no);          /* unbounded */
  orders = PyList_New (0);
  for (k = 0; k < 14; k++)
    if (a[k] == NULL)
      {
        for (j = 0; j < 14; j++)
          Py_XDECREF (a[j]);
        Py_XDECREF (orders);
        return NULL;
      }
  for (i = 0; i < r->ncells; i++)
    {
      const iso_map_cell *c = &r->cells[i];
      DP (a[0])[i] = c->delta;
      DP (a[1])[i] = c->gamma;
      DP (a[2])[i] = c->xi;
      DP (a[3])[i] = c->Zhat;
      DP (a[4])[i] = iso_map_cubic_threshold (c->delta, c->gamma, c->xi);
      tm_peak (&c->exact, i, DP (a[5]), DP (a[6]), BP (a[7]), BP (a[8]));
      for (j = 0; j < r->norders; j++)
        {
          size_t q = i * r->norders + j;
          tm_peak (&c->order[j], q, DP (a[9]), DP (a[10]), BP (a[12]),
                   BP (a[13]));
          DP (a[11])[q] = c->E[j];
        }
    }
  for (j = 0; j < r->norders; j++)
    {
      PyObject *o = PyLong_FromLong (r->orders[j]);
      PyList_Append (orders, o);
      Py_XDECREF (o);
    }
  d = Py_BuildValue (
      "{s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:s,"
      "s:n,s:d,s:i,s:O}",
      "delta", a[0], "gamma", a[1], "xi", a[2], "Zhat", a[3], "Zhat_cubic",
      a[4], "exact_Tmax", a[5], "exact_Omega", a[6], "exact_located", a[7],
      "exact_unbounded", a[8], "Tmax", a[9], "Omega", a[10], "E", a[11],
      "located", a[12], "unbounded", a[13], "orders", orders, "status",
      interrupted ? "interrupted"
      : status == CONT_OK ? "ok"
                          : iso_strerror (status),
      "cells", (Py_ssize_t) r->ncells, "time_s", r->time_s, "threads",
      r->threads, "interrupted", interrupted ? Py_True : Py_False);
  return d;
}

PyObject *
isopy_taylor_map (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "names", "values", "orders", "delta",
                            "gamma", "xi", "Zhat", "harmonics", "w0", "w1",
                            "threads", NULL };
  const char *model = "qzs";
  PyObject *names, *values, *ordo;
  PyObject *ax[4] = { Py_None, Py_None, Py_None, Py_None }, *w0o = Py_None, *w1o = Py_None;
  PyObject *d = NULL;
  Py_ssize_t nh = 1, threads = 0;
  iso_map_params par = iso_map_params_default ();
  iso_map_taylor_spec sp;
  iso_map_taylor_result *r = NULL;
  double *axes[4] = { NULL, NULL, NULL, NULL }, *sv = NULL, *ov = NULL;
  size_t naxes[4] = { 0, 0, 0, 0 }, nv = 0, no = 0, i;
  const char **sn = NULL;
  int *orders = NULL;
  char err[512];
  isopy_run run;
  int st;
  (void) self;
  memset (&run, 0, sizeof run);
  if (!PyArg_ParseTupleAndKeywords (args, kw, "sO!OO|OOOOnOOn", kwlist,
                                    &model, &PyList_Type, &names, &values,
                                    &ordo, &ax[0], &ax[1], &ax[2], &ax[3],
                                    &nh, &w0o, &w1o, &threads))
    return NULL;
  if (nh < 1 || threads < 0)
    {
      PyErr_SetString (isopy_error, "harmonics must be >= 1, threads >= 0");
      return NULL;
    }
  if (tm_axis (values, "values", &sv, &nv) != 0
      || tm_axis (ordo, "orders", &ov, &no) != 0)
    goto out;
  for (i = 0; i < 4; i++)
    if (tm_axis (ax[i], "axis", &axes[i], &naxes[i]) != 0)
      goto out;
  sn = PyMem_Calloc ((size_t) PyList_Size (names) + 1, sizeof *sn);
  orders = PyMem_Calloc (no + 1, sizeof *orders);
  if (sn == NULL || orders == NULL || (size_t) PyList_Size (names) != nv)
    {
      PyErr_SetString (PyExc_ValueError, "names and values differ");
      goto out;
    }
  for (i = 0; i < nv; i++)
    if ((sn[i] = PyUnicode_AsUTF8 (PyList_GetItem (names, (Py_ssize_t) i)))
        == NULL)
      goto out;
  for (i = 0; i < no; i++)
    orders[i] = (int) ov[i];
  par.nh = (size_t) nh;
  if (w0o == Py_None || w1o == Py_None)
    {
      const iso_model_type *T = iso_model_lookup (model);
      if (T != NULL)
        cli_model_range (T, &par.omega_start, &par.omega_end);
    }
  if (w0o != Py_None)
    par.omega_start = PyFloat_AsDouble (w0o);
  if (w1o != Py_None)
    par.omega_end = PyFloat_AsDouble (w1o);
  if (PyErr_Occurred ())
    goto out;
  memset (&sp, 0, sizeof sp);
  sp.model = model;
  sp.nset = nv;
  sp.set_names = sn;
  sp.set_values = sv;
  sp.norders = no;
  sp.orders = orders;
  sp.ndelta = naxes[0];
  sp.delta = axes[0];
  sp.ngamma = naxes[1];
  sp.gamma = axes[1];
  sp.nxi = naxes[2];
  sp.xi = axes[2];
  sp.nzhat = naxes[3];
  sp.zhat = axes[3];
  sp.threads = (int) threads;
  if (iso_map_taylor_alloc (&sp, &r, err, sizeof err) != CONT_OK)
    {
      PyErr_SetString (isopy_error, err);
      goto out;
    }
  isopy_run_begin (&run);
  st = iso_map_taylor_cells (&sp, &par, r, 0, 1, tm_progress, &run);
  isopy_run_end (&run);
  if (!isopy_run_raise (&run))
    d = tm_dict (r, st, run.interrupted);
out:
  iso_map_taylor_free (r);
  for (i = 0; i < 4; i++)
    PyMem_Free (axes[i]);
  PyMem_Free (sv);
  PyMem_Free (ov);
  PyMem_Free (sn);
  PyMem_Free (orders);
  return d;
}
