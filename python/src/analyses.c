/* python/src/analyses.c -- system files, the six-DOF mount's modal analysis
 * and fold curves for isocont (doc/python.md).
 *
 * Part of isocont.  Each function calls the library routine the matching
 * CLI command calls (nsys_read_*, iso_mount_modal_solve, iso_map_folds)
 * with the CLI's defaults and returns its numbers as numpy arrays under
 * the JSON keys of that command. */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "iso_io.h"
#include "iso_map.h"
#include "mount6.h"
#include "nsys.h"
#include "out.h"

/* An n x n numpy array copied from the row-major v. */
static PyObject *
square (const double *v, size_t n)
{
  npy_intp dim[2];
  PyObject *a;
  dim[0] = dim[1] = (npy_intp) n;
  a = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  if (a != NULL && v != NULL)
    memcpy (PyArray_DATA ((PyArrayObject *) a), v, n * n * sizeof *v);
  return a;
}

/* A list of the n names of a table of fixed-size strings. */
static PyObject *
names_list (char (*names)[NSYS_NAME_MAX], size_t n)
{
  PyObject *l = PyList_New ((Py_ssize_t) n);
  size_t i;
  for (i = 0; l != NULL && i < n; i++)
    PyList_SetItem (l, (Py_ssize_t) i, PyUnicode_FromString (names[i]));
  return l;
}

PyObject *
isopy_system_info (PyObject *self, PyObject *args)
{
  const char *file = NULL, *text = NULL;
  char err[1024];
  nsys *S = NULL;
  PyObject *d;
  int st;
  (void) self;
  if (!PyArg_ParseTuple (args, "zz", &file, &text))
    return NULL;
  st = file != NULL ? nsys_read_file (file, &S, err, sizeof err)
                    : nsys_read_string (text ? text : "", "<dict>", &S, err,
                                        sizeof err);
  if (st != CONT_OK)
    {
      PyErr_SetString (isopy_error, err);
      return NULL;
    }
  d = Py_BuildValue ("{s:N,s:N,s:N,s:N,s:N,s:N,s:s,s:O,s:O,s:n,s:n}", "M",
                     square (S->M, S->ndof), "C", square (S->C, S->ndof), "K",
                     square (S->K, S->ndof), "dofs",
                     names_list (S->dof_names, S->ndof), "params",
                     names_list (S->param_names, S->nparams), "param_defaults",
                     isopy_darray (S->param_def, S->nparams), "output",
                     S->out_name, "rayleigh", S->rayleigh ? Py_True : Py_False,
                     "base", S->has_base ? Py_True : Py_False, "elements",
                     (Py_ssize_t) S->nelem, "forces", (Py_ssize_t) S->nforce);
  nsys_free (S);
  return d;
}

PyObject *
isopy_mount_modal (PyObject *self, PyObject *args)
{
  const char *file;
  char err[1024];
  iso_mount *m = NULL;
  iso_mount_modal r;
  double modes[36];
  int st, j, k;
  PyObject *d;
  npy_intp dim[2] = { 6, 6 };
  PyObject *ph, *ef, *em;
  (void) self;
  if (!PyArg_ParseTuple (args, "s", &file))
    return NULL;
  if (iso_mount_read_file (file, &m, err, sizeof err) != CONT_OK)
    {
      PyErr_SetString (isopy_error, err);
      return NULL;
    }
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      PyErr_SetString (st == ISO_EPARAM ? isopy_error : PyExc_RuntimeError,
                       iso_mount_message (m));
      iso_mount_free (m);
      return NULL;
    }
  iso_mount_free (m);
  for (j = 0; j < 6; j++) /* modes[j] = shape of mode j, as the CLI's JSON */
    for (k = 0; k < 6; k++)
      modes[6 * j + k] = r.phi[6 * k + j];
  ph = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  ef = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  em = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  if (ph == NULL || ef == NULL || em == NULL)
    {
      Py_XDECREF (ph);
      Py_XDECREF (ef);
      Py_XDECREF (em);
      return NULL;
    }
  memcpy (PyArray_DATA ((PyArrayObject *) ph), modes, sizeof modes);
  memcpy (PyArray_DATA ((PyArrayObject *) ef), r.eff_frac, sizeof r.eff_frac);
  memcpy (PyArray_DATA ((PyArrayObject *) em), r.eff_mass, sizeof r.eff_mass);
  d = Py_BuildValue ("{s:N,s:N,s:N,s:N,s:N,s:N,s:{s:N,s:d,s:d}}",
                     "frequencies_hz", isopy_darray (r.freq_hz, 6),
                     "omega_rad_s", isopy_darray (r.omega, 6), "modes", ph,
                     "effective_mass_fraction", ef, "effective_mass", em,
                     "loss_factors", isopy_darray (r.eta, 6),
                     "elastic_centre", "position",
                     isopy_darray (r.elastic_centre, 3), "coupling",
                     r.coupling, "coupling_at_cg", r.coupling_cg);
  return d;
}

static int
folds_progress (size_t done, size_t total, void *data)
{
  (void) done;
  (void) total;
  return isopy_run_poll (data);
}

/* One fold curve as a dict of arrays param, Omega, A1, cusp. */
static PyObject *
folds_curve (const iso_map_fold_point *p, size_t n, int status)
{
  double *v = PyMem_Malloc ((3 * n + 1) * sizeof *v);
  PyObject *d;
  size_t i;
  if (v == NULL)
    return PyErr_NoMemory ();
  for (i = 0; i < n; i++)
    {
      v[i] = p[i].param;
      v[n + i] = p[i].Omega;
      v[2 * n + i] = p[i].A1;
    }
  d = Py_BuildValue ("{s:N,s:N,s:N,s:s}", "param", isopy_darray (v, n),
                     "Omega", isopy_darray (v + n, n), "A1",
                     isopy_darray (v + 2 * n, n), "status",
                     iso_strerror (status));
  PyMem_Free (v);
  return d;
}

/* The result of iso_map_folds under the keys of "isocont folds --json". */
static PyObject *
folds_dict (const iso_map_folds_result *r, const char *model, size_t nh,
            int interrupted)
{
  PyObject *curves = PyList_New (0), *cusps, *d;
  size_t c;
  for (c = 0; curves != NULL && c < r->ncurves; c++)
    {
      PyObject *o = folds_curve (r->curves[c].points, r->curves[c].npoints,
                                 r->curves[c].status);
      if (o == NULL)
        {
          Py_DECREF (curves);
          return NULL;
        }
      PyList_Append (curves, o);
      Py_DECREF (o);
    }
  cusps = folds_curve (r->cusps, r->ncusps, CONT_OK);
  d = Py_BuildValue ("{s:s,s:s,s:(dd),s:d,s:n,s:n,s:N,s:N,s:s,s:d,s:s}",
                     "model", model, "param", r->param, "range", r->q0, r->q1,
                     "start", r->qstart, "harmonics", (Py_ssize_t) nh,
                     "folds_at_start", (Py_ssize_t) r->nfolds_start, "curves",
                     curves, "cusps", cusps, "note", r->note, "time_s",
                     r->time_s, "status",
                     interrupted ? "interrupted"
                     : r->status == CONT_OK ? "ok"
                                            : iso_strerror (r->status));
  return d;
}

PyObject *
isopy_folds (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "settings", "param", "q0", "q1",
                            "harmonics", "w0", "w1", "start", NULL };
  const char *name = NULL, *file = NULL, *param;
  PyObject *setl, *w0o = Py_None, *w1o = Py_None, *d = NULL;
  Py_ssize_t nh = 1;
  double q0, q1, qs = NAN;
  iso_map_folds_params par = iso_map_folds_params_default ();
  iso_map_folds_result *r = NULL;
  iso_model_type *owned = NULL;
  const iso_model_type *T;
  iso_model *m = NULL;
  isopy_settings s;
  isopy_run run;
  int st;
  (void) self;
  memset (&run, 0, sizeof run);
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzO!sdd|nOOd", kwlist, &name,
                                    &file, &PyList_Type, &setl, &param, &q0,
                                    &q1, &nh, &w0o, &w1o, &qs))
    return NULL;
  if (nh < 1 || !(q0 < q1))
    {
      PyErr_Format (isopy_error, nh < 1 ? "harmonics must be >= 1"
                                        : "range: need Q0 < Q1 (got %g:%g)",
                    q0, q1);
      return NULL;
    }
  if (isopy_settings_from (setl, &s) != 0)
    return NULL;
  T = isopy_model_type (name, file, NULL, &owned);
  if (T == NULL || (m = isopy_model_build (T, &s)) == NULL)
    goto out;
  par.map.nh = (size_t) nh;
  par.map.omega_start = 0.01;
  cli_model_range (T, &par.map.omega_start, &par.map.omega_end);
  if (w0o != Py_None)
    par.map.omega_start = PyFloat_AsDouble (w0o);
  if (w1o != Py_None)
    par.map.omega_end = PyFloat_AsDouble (w1o);
  if (PyErr_Occurred ())
    goto out;
  if (nsys_of_type (T) != NULL)
    {
      /* a system file: its range, samples and scales, as "isocont folds" */
      double xr, wr;
      if (w0o == Py_None && T->default_range[1] > T->default_range[0])
        {
          par.map.omega_start = T->default_range[0];
          par.map.omega_end = T->default_range[1];
        }
      par.map.frf.nh = par.map.nh;
      par.map.frf.omega_start = par.map.omega_start;
      par.map.frf.omega_end = par.map.omega_end;
      if (cli_system_scale (m, &par.map.frf, &xr, &wr))
        {
          par.ds *= xr;
          par.ds_max *= xr;
          par.map.eps_event *= xr;
        }
    }
  par.progress = folds_progress;
  par.progress_data = &run;
  isopy_run_begin (&run);
  st = iso_map_folds (m, param, q0, q1, qs,
                      &par, &r);
  isopy_run_end (&run);
  if (isopy_run_raise (&run))
    goto out;
  if (r == NULL || (st != CONT_OK && st != CONT_ESTOPPED && r->ncurves == 0
                    && (st == CONT_EINVAL || st == ISO_EPARAM
                        || st == ISO_EUNKNOWN)))
    {
      PyErr_SetString (isopy_error, r ? iso_map_folds_message (r)
                                      : iso_strerror (st));
      goto out;
    }
  d = folds_dict (r, T->name, par.map.nh, run.interrupted);
  if (d != NULL)
    PyDict_SetItemString (d, "interrupted",
                          run.interrupted ? Py_True : Py_False);
out:
  iso_map_folds_free (r);
  iso_model_free (m);
  nsys_model_type_free (owned);
  isopy_settings_free (&s);
  return d;
}
