/* python/src/optimise.c -- isocont.optimise: design optimisation by libopt
 * (NLopt over FRF measures, doc/methods.md) as "isocont optimise".
 *
 * Part of isocont.  The problem is set up in the CLI's order (model type,
 * default range, system scaling, settings and presets, variables,
 * objective, constraints, levels, start) and solved with the GIL
 * released; the result dict has the keys of the CLI's JSON, the history
 * of the evaluations and the optimum's FRF as numpy arrays. */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "nsys.h"
#include "opt.h"
#include "out.h"

static int
opt_poll (void *data)
{
  return isopy_run_poll (data);
}

/* d[k] = v, v a new reference (or NULL, then an error is set). */
static void
put (PyObject *d, const char *k, PyObject *v)
{
  if (v == NULL)
    return;
  PyDict_SetItemString (d, k, v);
  Py_DECREF (v);
}

/* A number, or None if not finite. */
static PyObject *
fnum (double v)
{
  if (isfinite (v))
    return PyFloat_FromDouble (v);
  Py_RETURN_NONE;
}

/* The history: evaluation designs (n x nvar), objectives, statuses. */
static PyObject *
opt_history (const opt_problem *op)
{
  size_t n = opt_problem_nhistory (op), nv = opt_problem_nvar (op), i, j;
  npy_intp dim[2];
  PyObject *x, *f;
  dim[0] = (npy_intp) n;
  dim[1] = (npy_intp) nv;
  x = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  f = PyArray_ZEROS (1, dim, NPY_DOUBLE, 0);
  if (x == NULL || f == NULL)
    {
      Py_XDECREF (x);
      Py_XDECREF (f);
      return NULL;
    }
  for (i = 0; i < n; i++)
    {
      const opt_record *h = opt_problem_history (op, i);
      for (j = 0; j < nv; j++)
        ((double *) PyArray_DATA ((PyArrayObject *) x))[i * nv + j] = h->x[j];
      ((double *) PyArray_DATA ((PyArrayObject *) f))[i] = h->objective;
    }
  return Py_BuildValue ("{s:N,s:N}", "x", x, "objective", f);
}

/* The result under the keys of "isocont optimise --json". */
static PyObject *
opt_dict (const opt_problem *op, const char *algname, const char *file,
          int interrupted)
{
  const opt_result *r = opt_problem_result (op);
  const iso_frf_result *fr = opt_problem_best_frf (op);
  const iso_model *m = opt_problem_model (op);
  PyObject *d = PyDict_New (), *design = PyDict_New (), *g = PyDict_New ();
  PyObject *cons = PyList_New (0);
  size_t i;
  for (i = 0; i < opt_problem_nvar (op); i++)
    put (design, opt_problem_var_name (op, i),
                          fnum (r->x[i]));
  if (opt_problem_best_p (op))
    {
      const char *const *pn = iso_model_pnames (m);
      for (i = 1; i < iso_model_np (m); i++)
        put (g, pn[i], fnum (opt_problem_best_p (op)[i]));
    }
  for (i = 0; i < opt_problem_ncons (op); i++)
    {
      PyObject *c = Py_BuildValue ("{s:s,s:N,s:O}", "spec",
                                   opt_problem_cons_spec (op, i), "value",
                                   fnum (r->c[i]), "satisfied",
                                   r->satisfied[i] ? Py_True : Py_False);
      PyList_Append (cons, c);
      Py_XDECREF (c);
    }
  put (d, "model",
                        PyUnicode_FromString (iso_model_type_of (m)->name));
  if (file != NULL)
    put (d, "model_file", PyUnicode_FromString (file));
  put (d, "algorithm", PyUnicode_FromString (algname));
  put (d, "design", design);
  put (d, "groups", g);
  put (d, "objective_spec",
                        PyUnicode_FromString (opt_problem_objective_spec (op)));
  put (d, "objective", fnum (r->objective));
  put (d, "objective_optimiser", fnum (r->objective_opt));
  put (d, "constraints", cons);
  put (d, "evaluations", PyLong_FromSize_t (r->evaluations));
  put (d, "failed_evaluations", PyLong_FromSize_t (r->failed));
  put (d, "traces", PyLong_FromSize_t (r->traces));
  put (d, "direct_solves", PyLong_FromSize_t (r->direct));
  put (d, "status", PyUnicode_FromString (
                                         interrupted ? "interrupted"
                                                     : r->status_text));
  put (d, "status_text", PyUnicode_FromString (r->status_text));
  put (d, "nlopt_result", PyLong_FromLong ((long) r->status));
  put (d, "verified", PyBool_FromLong (r->verified));
  put (d, "time_s", PyFloat_FromDouble (r->time_s));
  if (fr != NULL && fr->has_peak)
    {
      PyObject *pk = Py_BuildValue (
          "{s:N,s:N,s:O,s:O,s:O}", "Omega", fnum (fr->peak.omega), "A1",
          fnum (fr->peak.A1), "stable",
          fr->peak.stable < 0 ? Py_None
                              : fr->peak.stable ? Py_True : Py_False,
          "exact", fr->peak_exact ? Py_True : Py_False, "at_range_end",
          fr->peak_at_range_end ? Py_True : Py_False);
      put (d, "peak", pk);
      put (d, "folds", PyLong_FromSize_t (fr->nfolds));
      put (d, "Omega", isopy_darray (fr->omega, fr->npoints));
      put (d, "A1", isopy_darray (fr->A1, fr->npoints));
    }
  put (d, "history", opt_history (op));
  put (d, "interrupted", PyBool_FromLong (interrupted));
  if (PyErr_Occurred ())
    {
      Py_DECREF (d);
      return NULL;
    }
  return d;
}

/* The floats of a Python sequence (None: *n = 0) into v[0..cap-1]. */
static int
opt_list (PyObject *o, const char *what, double v[], size_t cap, size_t *n)
{
  Py_ssize_t i, k;
  PyObject *s;
  *n = 0;
  if (o == Py_None)
    return 0;
  s = PySequence_Fast (o, what);
  if (s == NULL)
    return -1;
  k = PySequence_Fast_GET_SIZE (s);
  if ((size_t) k > cap)
    {
      Py_DECREF (s);
      PyErr_Format (isopy_error, "%s: at most %zu values", what, cap);
      return -1;
    }
  for (i = 0; i < k; i++)
    v[i] = PyFloat_AsDouble (PySequence_Fast_GET_ITEM (s, i));
  Py_DECREF (s);
  *n = (size_t) k;
  return PyErr_Occurred () ? -1 : 0;
}

/* The problem's settings, variables, objective, constraints and levels;
 * 0 or -1 with isocont.Error (opt_problem_errmsg). */
static int
opt_setup (opt_problem *op, const isopy_settings *s, const char *vars,
           const char *objective, PyObject *cons, const double zl[],
           size_t nz)
{
  size_t i;
  int st = CONT_OK;
  Py_ssize_t k;
  for (i = 0; i < s->n && st == CONT_OK; i++)
    st = s->is_preset[i] ? opt_problem_preset (op, s->arg[i])
                         : opt_problem_set (op, s->arg[i]);
  if (st == CONT_OK)
    st = opt_problem_add_vars (op, vars);
  if (st == CONT_OK)
    st = opt_problem_set_objective (op, objective);
  for (k = 0; st == CONT_OK && k < PyList_Size (cons); k++)
    {
      const char *c = PyUnicode_AsUTF8 (PyList_GetItem (cons, k));
      if (c == NULL)
        return -1;
      st = opt_problem_add_constraint (op, c);
    }
  if (st == CONT_OK && nz > 0)
    st = opt_problem_set_levels (op, nz, zl);
  if (st != CONT_OK)
    {
      PyErr_SetString (isopy_error, opt_problem_errmsg (op));
      return -1;
    }
  return 0;
}

PyObject *
isopy_optimise (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "settings", "vars", "objective",
                            "constraints", "harmonics", "w0", "w1",
                            "algorithm", "x0", "levels", "multistart",
                            "seed", "maxeval", "samples", NULL };
  const char *name = NULL, *file = NULL, *vars, *objective;
  const char *algname = "LN_COBYLA";
  PyObject *setl, *cons, *w0o = Py_None, *w1o = Py_None, *x0o = Py_None;
  PyObject *zo = Py_None, *d = NULL;
  Py_ssize_t nh = 7, multistart = 1, maxeval = 0, nt = 0;
  unsigned long seed = 0;
  double x0[64], zl[64];
  size_t nx0 = 0, nz = 0;
  opt_params par = opt_params_default ();
  iso_model_type *owned = NULL;
  const iso_model_type *T;
  opt_problem *op = NULL;
  isopy_settings s;
  isopy_run run;
  int st;
  (void) self;
  memset (&run, 0, sizeof run);
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzO!ssO!|nOOsOOnknn", kwlist,
                                    &name, &file, &PyList_Type, &setl, &vars,
                                    &objective, &PyList_Type, &cons, &nh,
                                    &w0o, &w1o, &algname, &x0o, &zo,
                                    &multistart, &seed, &maxeval, &nt))
    return NULL;
  par.algorithm = nlopt_algorithm_from_string (algname);
  if ((int) par.algorithm < 0 || nh < 1 || multistart < 1 || maxeval < 0
      || nt < 0)
    {
      PyErr_Format (isopy_error, (int) par.algorithm < 0
                    ? "unknown NLopt algorithm '%s'"
                    : "harmonics and multistart must be >= 1, maxeval and "
                      "samples >= 0 (%s)", algname);
      return NULL;
    }
  if (opt_list (x0o, "x0", x0, 64, &nx0) != 0
      || opt_list (zo, "levels", zl, 64, &nz) != 0)
    return NULL;
  par.frf.stability = ISO_FRF_STAB_NONE;
  par.frf.nh = (size_t) nh;
  par.frf.nt = (size_t) nt;
  par.multistart = (size_t) multistart;
  par.seed = seed;
  par.maxeval = (int) maxeval;
  par.stop = opt_poll;
  par.stop_data = &run;
  if (isopy_settings_from (setl, &s) != 0)
    return NULL;
  T = isopy_model_type (name, file, NULL, &owned);
  if (T == NULL)
    goto out;
  if (w0o == Py_None || w1o == Py_None)
    cli_model_range (T, &par.frf.omega_start, &par.frf.omega_end);
  if (w0o != Py_None)
    par.frf.omega_start = PyFloat_AsDouble (w0o);
  if (w1o != Py_None)
    par.frf.omega_end = PyFloat_AsDouble (w1o);
  if (PyErr_Occurred ())
    goto out;
  {
    cli_setting *cs = PyMem_Calloc (s.n + 1, sizeof *cs);
    size_t i;
    for (i = 0; cs != NULL && i < s.n; i++)
      {
        cs[i].is_preset = s.is_preset[i];
        cs[i].arg = s.arg[i];
      }
    if (cs != NULL)
      cli_system_scale_type (T, cs, s.n, &par.frf, NULL, NULL);
    PyMem_Free (cs);
  }
  op = opt_problem_alloc (T, &par, &st);
  if (op == NULL)
    {
      PyErr_Format (isopy_error, "optimise: %s", opt_strerror (st));
      goto out;
    }
  if (opt_setup (op, &s, vars, objective, cons, zl, nz) != 0)
    goto out;
  if (x0o != Py_None && nx0 != opt_problem_nvar (op))
    {
      PyErr_Format (isopy_error, "x0: %zu values for %zu design variables",
                    nx0, opt_problem_nvar (op));
      goto out;
    }
  isopy_run_begin (&run);
  st = opt_problem_solve (op, x0o != Py_None ? x0 : NULL);
  isopy_run_end (&run);
  if (isopy_run_raise (&run))
    goto out;
  if (opt_problem_result (op) == NULL)
    {
      PyErr_SetString (st == CONT_ENOMEM ? PyExc_MemoryError : isopy_error,
                       opt_problem_errmsg (op));
      goto out;
    }
  d = opt_dict (op, algname, file, run.interrupted);
  if (d != NULL)
    put (d, "status_code", PyLong_FromLong (st));
out:
  opt_problem_free (op);
  nsys_model_type_free (owned);
  isopy_settings_free (&s);
  return d;
}
