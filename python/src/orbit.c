/* python/src/orbit.c -- isocont.orbit: the periodic solutions at one
 * frequency, reconstructed over a period from their harmonics
 * (iso_orbit_find, iso_orbit_time_of; doc/methods.md, "Orbits at one
 * frequency"), as "isocont orbit MODEL --omega W --branch B".
 *
 * Part of isocont.  The defaults are the CLI's: the model's range widened
 * to [W/2, 3W/2] around omega, 256 samples (at least 2 H + 1), the system
 * file's scales.  Each solution comes back as a dict {index, A1, xmax,
 * stable, t, theta, dofs {NAME: {q, v, f}}} of numpy arrays, the DOF names
 * those of the CLI's JSON ("q" for a one-DOF model). */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "iso_cont.h"
#include "iso.h"
#include "nsys.h"
#include "out.h"

/* Component i (0 q, 1 v, 2 f) of DOF d of o as a float64 array. */
static PyObject *
orbit_column (const iso_orbit_time *o, size_t d, int what)
{
  const double *src = what == 0 ? o->q : what == 1 ? o->v : o->f;
  npy_intp dim = (npy_intp) o->nt;
  PyObject *a = PyArray_SimpleNew (1, &dim, NPY_FLOAT64);
  size_t j;
  if (a == NULL)
    return NULL;
  for (j = 0; j < o->nt; j++)
    ((double *) PyArray_DATA ((PyArrayObject *) a))[j] = src[j * o->ndof + d];
  return a;
}

/* Solution k of s over one period as a dict, or NULL with an exception. */
static PyObject *
orbit_solution (const iso_model *m, const iso_orbit_set *s, size_t k,
                size_t npts)
{
  iso_orbit_time *o = NULL;
  const nsys *S = nsys_of_type (iso_model_type_of (m));
  PyObject *d = NULL, *dofs;
  size_t i;
  int st = iso_orbit_time_of (m, s, k, npts, &o);
  char b[32];
  if (st != CONT_OK || o == NULL)
    {
      PyErr_Format (PyExc_RuntimeError, "orbit: %s", iso_strerror (st));
      iso_orbit_time_free (o);
      return NULL;
    }
  dofs = PyDict_New ();
  for (i = 0; dofs != NULL && i < o->ndof; i++)
    {
      const char *name = S ? S->dof_names[i] : o->ndof == 1 ? "q" : b;
      PyObject *e;
      if (S == NULL && o->ndof > 1)
        snprintf (b, sizeof b, "%zu", i);
      e = Py_BuildValue ("{s:N,s:N,s:N}", "q", orbit_column (o, i, 0), "v",
                         orbit_column (o, i, 1), "f", orbit_column (o, i, 2));
      if (e == NULL || PyDict_SetItemString (dofs, name, e) != 0)
        Py_CLEAR (dofs);
      Py_XDECREF (e);
    }
  if (dofs != NULL)
    d = Py_BuildValue ("{s:n,s:d,s:d,s:O,s:N,s:N,s:N}", "index",
                       (Py_ssize_t) k, "A1", s->A1[k], "xmax", s->xmax[k],
                       "stable", s->stable[k] < 0 ? Py_None
                                 : s->stable[k] ? Py_True : Py_False,
                       "t", isopy_darray (o->t, o->nt), "theta",
                       isopy_darray (o->theta, o->nt), "dofs", dofs);
  iso_orbit_time_free (o);
  return d;
}

/* The dict of the orbits of s selected by branch (0 all, 1 upper, 2
 * lower). */
static PyObject *
orbit_dict (const iso_model *m, const iso_orbit_set *s, int branch,
            size_t npts)
{
  PyObject *list = PyList_New (0), *d;
  size_t k;
  for (k = 0; list != NULL && k < s->nsol; k++)
    {
      PyObject *so;
      if ((branch == 1 && k != s->nsol - 1) || (branch == 2 && k != 0))
        continue;
      so = orbit_solution (m, s, k, npts);
      if (so == NULL || PyList_Append (list, so) != 0)
        Py_CLEAR (list);
      Py_XDECREF (so);
    }
  if (list == NULL)
    return NULL;
  d = Py_BuildValue ("{s:s,s:d,s:n,s:n,s:N,s:s,s:s}", "model",
                     iso_model_type_of (m)->name, "Omega", s->omega,
                     "harmonics", (Py_ssize_t) s->nh, "nsolutions",
                     (Py_ssize_t) s->nsol, "solutions", list, "status",
                     s->status == CONT_OK ? "ok" : iso_strerror (s->status),
                     "message", s->message);
  return d;
}

PyObject *
isopy_orbit (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "settings", "omega", "branch",
                            "harmonics", "points", NULL };
  const char *name = NULL, *file = NULL, *branch = "upper";
  PyObject *setl, *d = NULL;
  Py_ssize_t nh = 0, npts = 256;
  double omega = NAN;
  iso_frf_params par = iso_frf_params_default ();
  iso_orbit_set *s = NULL;
  iso_model_type *owned = NULL;
  const iso_model_type *T;
  iso_model *m = NULL;
  isopy_settings set;
  int br, st;
  (void) self;
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzO!d|snn", kwlist, &name,
                                    &file, &PyList_Type, &setl, &omega,
                                    &branch, &nh, &npts))
    return NULL;
  br = strcmp (branch, "all") == 0 ? 0 : strcmp (branch, "upper") == 0 ? 1
       : strcmp (branch, "lower") == 0 ? 2 : -1;
  if (br < 0 || !(omega > 0) || !isfinite (omega) || nh < 0 || npts < 8)
    {
      PyErr_Format (isopy_error, "orbit: need omega > 0 (%g), branch upper, "
                    "lower or all ('%s'), harmonics >= 1 (%zd; 0: the "
                    "default) and points >= 8 (%zd)", omega, branch, nh, npts);
      return NULL;
    }
  if (nh > 0)
    par.nh = (size_t) nh;
  if ((size_t) npts < 2 * par.nh + 1)
    npts = (Py_ssize_t) (2 * par.nh + 1);
  if (isopy_settings_from (setl, &set) != 0)
    return NULL;
  T = isopy_model_type (name, file, NULL, &owned);
  if (T == NULL || (m = isopy_model_build (T, &set)) == NULL)
    goto out;
  cli_model_range (iso_model_type_of (m), &par.omega_start, &par.omega_end);
  par.omega_start = fmin (par.omega_start, 0.5 * omega);
  par.omega_end = fmax (par.omega_end, 1.5 * omega);
  (void) cli_system_scale (m, &par, NULL, NULL);
  Py_BEGIN_ALLOW_THREADS
  st = iso_orbit_find (m, &par, omega, &s);
  Py_END_ALLOW_THREADS
  if (s == NULL || s->nsol == 0)
    {
      PyErr_Format (isopy_error, "orbit: no periodic solution found at Omega "
                    "= %g%s%s", omega, s && s->message[0] ? ": " : "",
                    s ? s->message : iso_strerror (st));
      goto out;
    }
  d = orbit_dict (m, s, br, (size_t) npts);
out:
  iso_orbit_set_free (s);
  iso_model_free (m);
  nsys_model_type_free (owned);
  isopy_settings_free (&set);
  return d;
}
