/* python/src/module.c -- the module isocont._isocont: its exception, the
 * run state (GIL, Ctrl-C), settings, models and isocont.models().
 *
 * Part of isocont (doc/python.md). */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#include "isopy.h"
#include <math.h>
#include <string.h>
#include <time.h>
#include <numpy/arrayobject.h>
#include <gsl/gsl_errno.h>
#include "iso_io.h"
#include "nsys.h"

PyObject *isopy_error = NULL;

static double
clock_s (void)
{
  struct timespec t;
  clock_gettime (CLOCK_MONOTONIC, &t);
  return (double) t.tv_sec + 1e-9 * (double) t.tv_nsec;
}

/* OpenBLAS (configure requires it): the library's matrices are small, for
 * which one BLAS thread is fastest, and the CLI runs with one; a run of
 * the binding does the same (the same sums, so the same last digits) and
 * gives the caller's setting back afterwards. */
void openblas_set_num_threads (int num_threads);
int openblas_get_num_threads (void);

void
isopy_run_begin (isopy_run *r)
{
  r->last_check = clock_s ();
  r->blas_threads = openblas_get_num_threads ();
  if (r->blas_threads != 1)
    openblas_set_num_threads (1);
  r->ts = PyEval_SaveThread ();
}

void
isopy_run_end (isopy_run *r)
{
  if (r->ts != NULL)
    PyEval_RestoreThread (r->ts);
  r->ts = NULL;
  if (r->blas_threads > 1)
    openblas_set_num_threads (r->blas_threads);
}

void
isopy_run_keep_error (isopy_run *r)
{
  if (r->etype == NULL)
    PyErr_Fetch (&r->etype, &r->evalue, &r->etb);
  else
    PyErr_Clear ();
}

int
isopy_run_raise (isopy_run *r)
{
  if (r->etype == NULL)
    return 0;
  PyErr_Restore (r->etype, r->evalue, r->etb);
  r->etype = r->evalue = r->etb = NULL;
  return 1;
}

int
isopy_run_poll (isopy_run *r)
{
  double t = clock_s ();
  int stop = 0;
  PyGILState_STATE g;
  if (r->interrupted || r->etype != NULL)
    return 1;
  if (t - r->last_check < 0.02)
    return 0;
  r->last_check = t;
  g = PyGILState_Ensure ();
  if (PyErr_CheckSignals () < 0)
    {
      stop = 1;
      if (PyErr_ExceptionMatches (PyExc_KeyboardInterrupt))
        {
          PyErr_Clear ();
          r->interrupted = 1;
        }
      else
        isopy_run_keep_error (r);
    }
  PyGILState_Release (g);
  return stop;
}

int
isopy_settings_from (PyObject *list, isopy_settings *s)
{
  Py_ssize_t i, n;
  memset (s, 0, sizeof *s);
  if (!PyList_Check (list))
    {
      PyErr_SetString (PyExc_TypeError, "settings: a list of (is_preset, "
                       "text) pairs");
      return -1;
    }
  n = PyList_Size (list);
  s->is_preset = PyMem_Calloc ((size_t) n + 1, sizeof *s->is_preset);
  s->arg = PyMem_Calloc ((size_t) n + 1, sizeof *s->arg);
  if (s->is_preset == NULL || s->arg == NULL)
    {
      isopy_settings_free (s);
      PyErr_NoMemory ();
      return -1;
    }
  for (i = 0; i < n; i++)
    {
      int pre;
      const char *txt;
      PyObject *it = PyList_GetItem (list, i);
      if (!PyArg_ParseTuple (it, "ps", &pre, &txt))
        {
          isopy_settings_free (s);
          return -1;
        }
      s->arg[i] = PyMem_Malloc (strlen (txt) + 1);
      if (s->arg[i] == NULL)
        {
          isopy_settings_free (s);
          PyErr_NoMemory ();
          return -1;
        }
      strcpy (s->arg[i], txt);
      s->is_preset[i] = pre;
      s->n = (size_t) i + 1;
    }
  return 0;
}

void
isopy_settings_free (isopy_settings *s)
{
  size_t i;
  if (s->arg != NULL)
    for (i = 0; i < s->n; i++)
      PyMem_Free (s->arg[i]);
  PyMem_Free (s->arg);
  PyMem_Free (s->is_preset);
  memset (s, 0, sizeof *s);
}

iso_model *
isopy_model_build (const iso_model_type *T, const isopy_settings *s)
{
  iso_model *m = iso_model_alloc (T);
  size_t i;
  int st = CONT_OK;
  if (m == NULL)
    {
      PyErr_NoMemory ();
      return NULL;
    }
  for (i = 0; i < s->n && st == CONT_OK; i++)
    st = s->is_preset[i] ? iso_model_preset (m, s->arg[i])
                         : iso_model_set_str (m, s->arg[i]);
  if (st == CONT_OK)
    st = iso_model_build (m);
  if (st != CONT_OK)
    {
      PyErr_SetString (isopy_error, iso_model_errmsg (m));
      iso_model_free (m);
      return NULL;
    }
  return m;
}

const iso_model_type *
isopy_model_type (const char *name, const char *file, const char *text,
                  iso_model_type **owned)
{
  const iso_model_type *T;
  char err[1024];
  nsys *S = NULL;
  int st;
  *owned = NULL;
  if (file != NULL || text != NULL)
    {
      st = file != NULL ? nsys_read_file (file, &S, err, sizeof err)
                        : nsys_read_string (text, "<dict>", &S, err,
                                            sizeof err);
      if (st != CONT_OK)
        {
          PyErr_SetString (isopy_error, err);
          return NULL;
        }
      *owned = nsys_model_type (S, err, sizeof err);
      nsys_free (S);
      if (*owned == NULL)
        PyErr_SetString (isopy_error, err);
      return *owned;
    }
  T = iso_model_lookup (name);
  if (T == NULL)
    {
      const char *cand[64];
      size_t i, n = iso_model_count ();
      const char *near;
      for (i = 0; i < n && i < 64; i++)
        cand[i] = iso_model_nth (i)->name;
      near = iso_suggest (name, cand, i);
      PyErr_Format (isopy_error, "unknown model '%s'%s%s%s (see "
                    "isocont.models())", name, near ? " (did you mean '" : "",
                    near ? near : "", near ? "'?)" : "");
    }
  return T;
}

PyObject *
isopy_darray (const double *v, size_t n)
{
  npy_intp dim = (npy_intp) n;
  PyObject *a = PyArray_SimpleNew (1, &dim, NPY_DOUBLE);
  if (a != NULL && n > 0 && v != NULL)
    memcpy (PyArray_DATA ((PyArrayObject *) a), v, n * sizeof *v);
  return a;
}

/* A number, or None if not finite. */
static PyObject *
num_or_none (double v)
{
  if (isfinite (v))
    return PyFloat_FromDouble (v);
  Py_RETURN_NONE;
}

/* One model type as a dict: name, doc, base_excited, params, presets,
 * default_range (or None). */
static PyObject *
type_dict (const iso_model_type *T)
{
  static const char *kinds[] = { "group", "physical", "option" };
  PyObject *params = PyList_New (0), *presets = PyList_New (0), *d;
  size_t i;
  for (i = 0; i < T->nparams; i++)
    {
      const iso_param_info *p = &T->params[i];
      PyObject *o = Py_BuildValue ("{s:s,s:s,s:s,s:N,s:s}", "name", p->name,
                                   "kind", kinds[p->kind % 3], "unit",
                                   p->unit ? p->unit : "1", "default",
                                   num_or_none (p->def), "doc",
                                   p->doc ? p->doc : "");
      PyList_Append (params, o);
      Py_XDECREF (o);
    }
  for (i = 0; i < T->npresets; i++)
    {
      const iso_preset *p = &T->presets[i];
      PyObject *o = Py_BuildValue ("{s:s,s:s,s:s}", "name", p->name, "doc",
                                   p->doc ? p->doc : "", "settings",
                                   p->settings);
      PyList_Append (presets, o);
      Py_XDECREF (o);
    }
  d = Py_BuildValue ("{s:s,s:s,s:O,s:N,s:N}", "name", T->name, "doc",
                     T->doc ? T->doc : "", "base_excited",
                     T->base_excited ? Py_True : Py_False, "params", params,
                     "presets", presets);
  if (d != NULL && T->default_range[1] > T->default_range[0])
    {
      PyObject *r = Py_BuildValue ("(dd)", T->default_range[0],
                                   T->default_range[1]);
      PyDict_SetItemString (d, "default_range", r);
      Py_XDECREF (r);
    }
  else if (d != NULL)
    PyDict_SetItemString (d, "default_range", Py_None);
  return d;
}

PyObject *
isopy_models (PyObject *self, PyObject *args)
{
  PyObject *out = PyList_New (0);
  size_t i;
  (void) self;
  (void) args;
  for (i = 0; out != NULL && i < iso_model_count (); i++)
    {
      PyObject *d = type_dict (iso_model_nth (i));
      if (d == NULL)
        {
          Py_DECREF (out);
          return NULL;
        }
      PyList_Append (out, d);
      Py_DECREF (d);
    }
  return out;
}

static PyMethodDef isopy_methods[] = {
  { "models", isopy_models, METH_NOARGS,
    "models() -> list of dicts: every model with its parameters, units, "
    "defaults and presets" },
  { "frf", (PyCFunction) (void (*) (void)) isopy_frf,
    METH_VARARGS | METH_KEYWORDS, "frf(...): see isocont.frf" },
  { "system_info", isopy_system_info, METH_VARARGS,
    "system_info(path, text): M, C, K and names of a system file" },
  { "folds", (PyCFunction) (void (*) (void)) isopy_folds,
    METH_VARARGS | METH_KEYWORDS, "folds(...): see isocont.folds" },
  { "cont", (PyCFunction) (void (*) (void)) isopy_cont,
    METH_VARARGS | METH_KEYWORDS,
    "cont(model, file, settings, param, q0, q1, omega, harmonics): see "
    "isocont.cont" },
  { "backbone", (PyCFunction) (void (*) (void)) isopy_backbone,
    METH_VARARGS | METH_KEYWORDS,
    "backbone(model, file, settings, mode, dof, a0, a1, harmonics): see "
    "isocont.backbone" },
  { "orbit", (PyCFunction) (void (*) (void)) isopy_orbit,
    METH_VARARGS | METH_KEYWORDS,
    "orbit(model, file, settings, omega, branch, harmonics, points): see "
    "isocont.orbit" },
  { "mount_modal", isopy_mount_modal, METH_VARARGS,
    "mount_modal(path): see isocont.mount" },
  { "mount_static", isopy_mount_static, METH_VARARGS,
    "mount_static(path, accel_g): see isocont.mount" },
  { "mount_harmonic", isopy_mount_harmonic, METH_VARARGS,
    "mount_harmonic(path, axis, f0, f1, npoints): see isocont.mount" },
  { "mount_random", isopy_mount_random, METH_VARARGS,
    "mount_random(path, psd, axis, f0, f1): see isocont.mount" },
  { "mount_shock", isopy_mount_shock, METH_VARARGS,
    "mount_shock(path, axis, amplitude_g, duration_s, time_s, zeta, "
    "npoints): see isocont.mount" },
  { "optimise", (PyCFunction) (void (*) (void)) isopy_optimise,
    METH_VARARGS | METH_KEYWORDS, "optimise(...): see isocont.optimise" },
  { "taylor_map", (PyCFunction) (void (*) (void)) isopy_taylor_map,
    METH_VARARGS | METH_KEYWORDS, "taylor_map(...): see isocont.taylor_map" },
  { NULL, NULL, 0, NULL }
};

static struct PyModuleDef isopy_module = {
  PyModuleDef_HEAD_INIT, "_isocont",
  "C extension of isocont (libiso, libopt); use the package isocont.", -1,
  isopy_methods, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__isocont (void);

PyMODINIT_FUNC
PyInit__isocont (void)
{
  PyObject *m;
  import_array ();
  gsl_set_error_handler_off ();
  m = PyModule_Create (&isopy_module);
  if (m == NULL)
    return NULL;
  isopy_error = PyErr_NewExceptionWithDoc (
      "isocont.Error",
      "An input isocont refuses (the library's message names the value).",
      PyExc_ValueError, NULL);
  if (isopy_error == NULL)
    return NULL;
  Py_INCREF (isopy_error);
  PyModule_AddObject (m, "Error", isopy_error);
  return m;
}
