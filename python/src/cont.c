/* python/src/cont.c -- isocont.cont and isocont.backbone: continuation of
 * the periodic response in a model parameter at fixed Omega (iso_cont_run;
 * doc/methods.md), as "isocont cont MODEL --param P --range Q0:Q1 --omega
 * W", and the backbone curves of iso_backbone_run ("isocont backbone").
 *
 * Part of isocont.  The defaults are the CLI's (iso_cont_params_default,
 * the system file's samples and scales by cli_system_samples); the points
 * come back as a dict "points" of numpy arrays under the keys of the
 * CLI's JSON points (param, Omega, A1, phase_deg, xmax, stable: 1, 0,
 * -1 = not computed) and the folds as a dict of arrays param, Omega, A1. */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "iso_cont.h"
#include "iso.h"
#include "nsys.h"
#include "out.h"

static int
cont_poll (size_t npoints, double q, double A1, void *data)
{
  (void) npoints;
  (void) q;
  (void) A1;
  return isopy_run_poll (data);
}

/* The n marks mk as a dict of arrays param, Omega, A1. */
static PyObject *
cont_marks (const iso_cont_result *r, const iso_frf_mark *mk, size_t n)
{
  double *v = PyMem_Malloc ((3 * n + 1) * sizeof *v);
  PyObject *d;
  size_t i;
  if (v == NULL)
    return PyErr_NoMemory ();
  for (i = 0; i < n; i++)
    {
      v[i] = mk[i].omega;
      v[n + i] = r->Omega[mk[i].index];
      v[2 * n + i] = mk[i].A1;
    }
  d = Py_BuildValue ("{s:N,s:N,s:N}", "param", isopy_darray (v, n), "Omega",
                     isopy_darray (v + n, n), "A1",
                     isopy_darray (v + 2 * n, n));
  PyMem_Free (v);
  return d;
}

/* The points and folds of r under the CLI's JSON keys. */
static PyObject *
cont_dict (const iso_cont_result *r, size_t nh, int interrupted)
{
  const iso_frf_result *b = r->branch;
  npy_intp dim = (npy_intp) b->npoints;
  PyObject *stable = PyArray_SimpleNew (1, &dim, NPY_INT8), *d;
  size_t i;
  if (stable == NULL)
    return NULL;
  for (i = 0; i < b->npoints; i++)
    ((signed char *) PyArray_DATA ((PyArrayObject *) stable))[i]
        = (signed char) b->stable[i];
  d = Py_BuildValue (
      "{s:s,s:n,s:n,s:{s:N,s:N,s:N,s:N,s:N,s:N},s:N,s:d,s:s,s:s}", "param",
      r->param, "harmonics", (Py_ssize_t) nh, "npoints",
      (Py_ssize_t) b->npoints, "points", "param",
      isopy_darray (b->omega, b->npoints), "Omega",
      isopy_darray (r->Omega, b->npoints), "A1",
      isopy_darray (b->A1, b->npoints), "phase_deg",
      isopy_darray (b->phase_deg, b->npoints), "xmax",
      isopy_darray (b->xmax, b->npoints), "stable", stable, "folds",
      cont_marks (r, b->folds, b->nfolds), "time_s", b->time_s, "status",
      interrupted ? "interrupted"
      : b->status == CONT_OK ? "ok"
                             : iso_strerror (b->status),
      "message", b->message);
  return d;
}

PyObject *
isopy_cont (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "settings", "param", "q0", "q1",
                            "omega", "harmonics", NULL };
  const char *name = NULL, *file = NULL, *param;
  PyObject *setl, *d = NULL;
  Py_ssize_t nh = 0;
  iso_cont_params par = iso_cont_params_default ();
  iso_cont_result *r = NULL;
  iso_model_type *owned = NULL;
  const iso_model_type *T;
  iso_model *m = NULL;
  isopy_settings s;
  isopy_run run;
  int st;
  (void) self;
  memset (&run, 0, sizeof run);
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzO!sddd|n", kwlist, &name,
                                    &file, &PyList_Type, &setl, &param,
                                    &par.q0, &par.q1, &par.omega, &nh))
    return NULL;
  if (nh < 0 || !(par.q0 < par.q1) || !isfinite (par.q0)
      || !isfinite (par.q1) || !(par.omega > 0) || !isfinite (par.omega))
    {
      PyErr_Format (isopy_error, "cont: need harmonics >= 1 (%zd; 0: the "
                    "default), a finite range Q0 < Q1 (%g:%g) and omega > 0 "
                    "(%g)", nh, par.q0, par.q1, par.omega);
      return NULL;
    }
  if (isopy_settings_from (setl, &s) != 0)
    return NULL;
  T = isopy_model_type (name, file, NULL, &owned);
  if (T == NULL || (m = isopy_model_build (T, &s)) == NULL)
    goto out;
  if (nh > 0)
    par.frf.nh = (size_t) nh;
  cli_system_samples (m, &par.frf);
  isopy_run_begin (&run);
  st = iso_cont_run (m, param, &par, cont_poll, &run, &r);
  isopy_run_end (&run);
  if (isopy_run_raise (&run))
    goto out;
  if (r == NULL || st == ISO_EUNKNOWN || st == CONT_ENOTSUP
      || (st == ISO_EPARAM && r->branch->npoints == 0))
    {
      PyErr_Format (isopy_error, "cont: %s",
                    r ? r->branch->message : iso_strerror (st));
      goto out;
    }
  d = cont_dict (r, par.frf.nh, run.interrupted);
  if (d != NULL)
    PyDict_SetItemString (d, "interrupted",
                          run.interrupted ? Py_True : Py_False);
out:
  iso_cont_result_free (r);
  iso_model_free (m);
  nsys_model_type_free (owned);
  isopy_settings_free (&s);
  return d;
}

/* The backbone curve (nonlinear mode) of "isocont backbone MODEL --mode N
 * --dof D --range A0:A1" (iso_backbone_run, doc/methods.md, "Backbone
 * curves and nonlinear modes"): the points as arrays under the keys of the
 * CLI's JSON points (Omega, A1, xmax, damping_ratio, amplitude, xi). */
PyObject *
isopy_backbone (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "settings", "mode", "dof", "a0",
                            "a1", "harmonics", NULL };
  const char *name = NULL, *file = NULL;
  PyObject *setl, *a0o = Py_None, *a1o = Py_None, *d = NULL;
  Py_ssize_t mode = 1, dof = 0, nh = 0;
  iso_backbone_params par = iso_backbone_params_default ();
  iso_backbone_result *r = NULL;
  iso_model_type *owned = NULL;
  const iso_model_type *T;
  iso_model *m = NULL;
  isopy_settings s;
  size_t n;
  int st;
  (void) self;
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzO!nnOOn", kwlist, &name,
                                    &file, &PyList_Type, &setl, &mode, &dof,
                                    &a0o, &a1o, &nh))
    return NULL;
  if (a0o != Py_None)
    par.a0 = PyFloat_AsDouble (a0o);
  if (a1o != Py_None)
    par.a1 = PyFloat_AsDouble (a1o);
  if (PyErr_Occurred ())
    return NULL;
  if (mode < 1 || dof < 0 || nh < 0 || !(par.a0 > 0) || !(par.a1 > par.a0)
      || !isfinite (par.a1))
    {
      PyErr_Format (isopy_error, "backbone: need mode >= 1 (%zd), dof >= 0 "
                    "(%zd), harmonics >= 1 (%zd; 0: the default) and a range "
                    "0 < A0 < A1 (%g:%g)", mode, dof, nh, par.a0, par.a1);
      return NULL;
    }
  if (isopy_settings_from (setl, &s) != 0)
    return NULL;
  T = isopy_model_type (name, file, NULL, &owned);
  if (T == NULL || (m = isopy_model_build (T, &s)) == NULL)
    goto out;
  if (nsys_of_type (T) != NULL && (a0o == Py_None || a1o == Py_None))
    {
      PyErr_SetString (isopy_error, "backbone: a system file needs range "
                       "(A0, A1) in its DOF's units");
      goto out;
    }
  par.mode = (size_t) mode;
  par.dof = (size_t) dof;
  if (nh > 0)
    par.nh = (size_t) nh;
  if (par.mode > iso_model_system (m)->ndof
      || par.dof >= iso_model_system (m)->ndof)
    {
      PyErr_Format (isopy_error, "backbone: mode %zd or dof %zd beyond the "
                    "model's %zu DOFs", mode, dof, iso_model_system (m)->ndof);
      goto out;
    }
  Py_BEGIN_ALLOW_THREADS
  st = iso_backbone_run (m, &par, &r);
  Py_END_ALLOW_THREADS
  if (r == NULL || (st == ISO_EPARAM && r->npoints == 0) || st == CONT_EINVAL)
    {
      PyErr_Format (isopy_error, "backbone: %s",
                    r ? r->message : iso_strerror (st));
      goto out;
    }
  n = r->npoints;
  d = Py_BuildValue (
      "{s:n,s:n,s:n,s:(dd),s:d,s:n,s:{s:N,s:N,s:N,s:N,s:N,s:N},s:d,s:s,"
      "s:s}", "mode", (Py_ssize_t) par.mode, "dof", (Py_ssize_t) par.dof,
      "harmonics", (Py_ssize_t) par.nh, "range", par.a0, par.a1,
      "omega_linear", r->omega_lin, "npoints", (Py_ssize_t) n, "points",
      "Omega", isopy_darray (r->Omega, n), "A1", isopy_darray (r->A1, n),
      "xmax", isopy_darray (r->xmax, n), "damping_ratio",
      isopy_darray (r->damping_ratio, n), "amplitude",
      isopy_darray (r->amp, n), "xi", isopy_darray (r->xi, n), "time_s",
      r->time_s, "status", r->status == CONT_OK ? "ok"
                                                : iso_strerror (r->status),
      "message", r->message);
out:
  iso_backbone_result_free (r);
  iso_model_free (m);
  nsys_model_type_free (owned);
  isopy_settings_free (&s);
  return d;
}
